"""Rendering from Python: the same bits as `focal render`, the GIL released, Ctrl-C, progress,
caches, errors."""

import json
import os
import signal
import subprocess
import sys
import threading
import time

import matplotlib.image
import numpy as np
import pytest

import focal
from conftest import ball, ball_scene


def png_codes(path):
    """The 8-bit codes of a PNG (matplotlib reads them as code / 255)."""
    return np.round(matplotlib.image.imread(str(path)) * 255).astype(np.uint8)


def test_images_are_float32_hw4(small_demo):
    image = focal.render(small_demo)
    assert image.dtype == np.float32 and image.shape == (40, 48, 4)
    assert image.flags["C_CONTIGUOUS"] and image.flags["WRITEABLE"]
    rgba = focal.to_srgb8(image, scene=small_demo)
    assert rgba.dtype == np.uint8 and rgba.shape == (40, 48, 4)


@pytest.mark.parametrize(
    "renderer, extra, kwargs",
    [
        ("cpu", [], {}),
        ("reference", ["--lens-samples", "4"], {"lens_samples": 4}),
        ("reference", ["--lens-samples", "32", "--lens-noise", "0.01"], {"lens_samples": 32, "lens_noise": 0.01}),
    ],
)
def test_python_render_equals_focal_render_bit_for_bit(tmp_path, cli, small_demo, renderer, extra, kwargs):
    scene_path = tmp_path / "scene.json"
    small_demo.save(scene_path)
    cli("render", scene_path, "--renderer", renderer, *extra, "-q", "-o", tmp_path / "cli.png")
    cli("render", scene_path, "--renderer", renderer, *extra, "-q", "-o", tmp_path / "cli.exr")
    scene = focal.Scene(scene_path)
    image = focal.render(scene, renderer=renderer, **kwargs)
    assert np.array_equal(focal.to_srgb8(image, scene=scene), png_codes(tmp_path / "cli.png"))
    assert np.array_equal(focal.finish(image, scene), focal.read_image(tmp_path / "cli.exr"))


def test_a_numpy_volume_renders_as_the_same_volume_from_a_file(tmp_path, cli):
    nib = pytest.importorskip("nibabel")
    array = ball(24, np.float32)
    nib.save(nib.Nifti1Image(array.T, np.diag([1.0, 1.0, 1.0, 1.0])), str(tmp_path / "ball.nii"))
    scene = ball_scene()
    scene.volume.path = str(tmp_path / "ball.nii")
    scene.save(tmp_path / "scene.json")
    cli("render", tmp_path / "scene.json", "-q", "-o", tmp_path / "cli.png")
    image = focal.render(scene, focal.Volume(array))
    assert np.array_equal(focal.to_srgb8(image, scene=scene), png_codes(tmp_path / "cli.png"))


def test_pick_focus_equals_focus_pixel(tmp_path, cli, small_demo):
    small_demo.save(tmp_path / "scene.json")
    cli("render", tmp_path / "scene.json", "--focus-pixel", "20,25", "-q", "-o", tmp_path / "cli.png")
    volume = focal.demo_volume()
    point = focal.pick_focus(small_demo, volume, 20, 25)
    assert point is not None and len(point) == 3
    small_demo.dof.focus = point
    image = focal.render(small_demo, volume)
    assert np.array_equal(focal.to_srgb8(image, scene=small_demo), png_codes(tmp_path / "cli.png"))
    assert focal.pick_focus(small_demo, volume, 0, 0) is None, "the corner's ray misses everything"


def test_render_errors_are_the_clis(tmp_path, cli):
    scene = {"volume": {"demo": True}, "camera": {"eye": [0, 0, 500], "target": [0, 0, 0]}}
    scene["dof"] = {"enabled": True, "R": 0.1, "focus": [0, 0, 1000]}  # behind the camera
    (tmp_path / "scene.json").write_text(json.dumps(scene))
    stderr = cli("render", tmp_path / "scene.json", "-o", tmp_path / "x.png", check=False).stderr.strip()
    with pytest.raises(focal.InputError) as error:
        focal.render(scene)
    assert "behind the camera" in str(error.value)
    assert str(error.value) == stderr.removeprefix("focal: error: ")


def test_a_negative_lens_noise_is_an_input_error(small_demo):
    with pytest.raises(focal.InputError, match=r"render.lens_noise: must be >= 0, got -1"):
        focal.render(small_demo, renderer="reference", lens_noise=-1)


def test_renderer_names_are_checked():
    with pytest.raises(focal.InputError, match=r'render.renderer: unknown renderer "vulkan"'):
        focal.Renderer("vulkan")
    unknown = r'renderer: unknown renderer "vulkan" \(expected one of cpu, gl, reference\)'
    with pytest.raises(focal.InputError, match=unknown):
        focal.render(focal.Scene.demo(), renderer="vulkan")
    assert focal.renderer_names() == ["cpu", "gl", "reference"]


def test_the_old_backend_spelling_is_a_clear_error(small_demo):
    # renderer= is the one name; backend= (with renderer="slice") is gone
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'backend'.*use renderer="):
        focal.render(small_demo, backend="cpu", renderer="slice")
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'backend'.*use renderer="):
        focal.render(small_demo, backend="gl")
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'backend'.*use renderer="):
        focal.Renderer(backend="cpu")
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'colour'"):
        focal.render(small_demo, colour="red")
    with pytest.raises(focal.InputError, match=r'unknown renderer "slice"'):
        focal.render(small_demo, renderer="slice")


def test_an_old_scene_file_with_backend_and_renderer_slice_still_reads(tmp_path, small_demo):
    # the scene reader's migration: the one place the older spelling still reads
    expected = focal.render(small_demo, renderer="cpu")
    old = small_demo.to_dict()
    old["render"]["backend"] = "cpu"
    old["render"]["renderer"] = "slice"
    path = tmp_path / "old.json"
    path.write_text(json.dumps(old))
    scene = focal.Scene(str(path))
    assert scene["render.renderer"] == "cpu"
    assert np.array_equal(focal.render(scene), expected)


def test_a_renderer_object_follows_focus_and_volume_changes():
    array = ball(24, np.float32)
    volume = focal.Volume(array)
    scene = ball_scene()
    scene.dof = {"enabled": True, "R": 0.05, "mode": "calibrated"}
    renderer = focal.Renderer("cpu")
    for z in (6.0, 12.0, 18.0):
        scene.dof.focus = (12.0, 12.0, z)
        assert np.array_equal(renderer.render(scene, volume), focal.render(scene, volume))
    before = renderer.render(scene, volume)
    array[:, :, :12] = 0  # half the ball goes, in place
    volume.modified()
    after = renderer.render(scene, volume)
    assert not np.array_equal(before, after), "the renderer's caches followed modified()"
    assert np.array_equal(after, focal.Renderer("cpu").render(scene, volume))
    assert renderer.last_stats["renderer"] == "cpu" and renderer.last_stats["slices"] > 0
    assert renderer.last_stats["lens_samples"] == 0.0


def test_the_references_stats_give_its_mean_lens_samples(small_demo):
    renderer = focal.Renderer("reference")
    scene = small_demo.copy()
    scene.update({"dof.enabled": True, "dof.R": 0.05, "render.lens_samples": 32})
    renderer.render(scene)
    assert renderer.last_stats["lens_samples"] == 36.0, "a 6 x 6 grid for 32 samples"
    scene.update({"render.lens_noise": 0.02})
    renderer.render(scene)
    assert 8.0 <= renderer.last_stats["lens_samples"] < 32.0


def slow_reference_scene(size, samples):
    scene = focal.Scene.demo()
    scene.update({"render.width": size, "render.height": size, "render.lens_samples": samples})
    return scene


def test_the_gil_is_released_while_rendering():
    scene = slow_reference_scene(64, 32)
    volume = focal.demo_volume(64)
    ticks, stop = [], threading.Event()

    def count():
        n = 0
        while not stop.is_set():
            n += 1
            if n % 100 == 0:
                ticks.append(time.perf_counter())

    heard = []
    worker = threading.Thread(target=count)
    worker.start()
    try:
        focal.render(scene, volume, renderer="reference", progress=lambda f: heard.append(time.perf_counter()))
    finally:
        stop.set()
        worker.join()
    first, last = heard[0], heard[-1]
    assert len(heard) > 2
    assert any(first < t < last for t in ticks), "the other thread ran while the renderer drew"


def test_ctrl_c_interrupts_a_reference_render():
    scene = slow_reference_scene(256, 256)  # minutes if it ran to the end
    fractions = []

    def progress(fraction):
        if not fractions:
            os.kill(os.getpid(), signal.SIGINT)  # Ctrl-C, while the render runs
        fractions.append(fraction)

    with pytest.raises(KeyboardInterrupt):
        focal.render(scene, renderer="reference", progress=progress)
    assert fractions and fractions[-1] < 0.5, "stopped soon after the signal"
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler, "Python's handler is back"
    assert focal.render(slow_reference_scene(8, 2), renderer="reference").shape == (8, 8, 4)


def test_an_exception_in_progress_stops_the_render():
    def progress(fraction):
        raise RuntimeError(f"stop at {fraction}")

    with pytest.raises(RuntimeError, match="stop at"):
        focal.render(slow_reference_scene(64, 16), renderer="reference", progress=progress)


def test_threads_do_not_change_the_image(small_demo):
    before = focal.thread_count()
    try:
        one = focal.render(small_demo, threads=1)
        assert focal.thread_count() == 1
        two = focal.render(small_demo, threads=2)
    finally:
        focal.set_threads(0)
    assert np.array_equal(one, two)
    assert focal.thread_count() == before


def test_renders_in_two_threads_at_once_match(small_demo):
    volume = focal.demo_volume()
    expected = focal.render(small_demo, volume)
    results = [None, None]

    def run(i):
        results[i] = focal.render(small_demo, volume)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(r, expected) for r in results)


def test_a_scene_without_volume_needs_one():
    with pytest.raises(focal.InputError, match="names no volume"):
        focal.render(focal.Scene())


def test_clamped_parameters_warn_as_the_cli_does(tmp_path, cli, small_demo):
    small_demo.update({"dof.R": 50.0, "dof.mode": "paper"})  # a circle of confusion wider than the image
    small_demo.save(tmp_path / "scene.json")
    stderr = cli("render", tmp_path / "scene.json", "-q", "-o", tmp_path / "x.png").stderr
    with pytest.warns(focal.RenderWarning) as heard:
        focal.render(small_demo)
    assert heard[0].filename == __file__, "the warning points at the caller"
    assert f"focal: warning: {heard[0].message}" in stderr.splitlines()


def test_ctrl_c_from_outside_interrupts_a_reference_render(tmp_path):
    script = tmp_path / "long_render.py"
    script.write_text(
        "import sys, focal\n"
        "scene = focal.Scene.demo()\n"
        "scene.update({'render.width': 256, 'render.height': 256, 'render.lens_samples': 256})\n"
        "heard = []\n"
        "def progress(f):\n"
        "    if not heard: print('rendering', flush=True)\n"
        "    heard.append(f)\n"
        "try:\n"
        "    focal.render(scene, renderer='reference', progress=progress)\n"
        "except KeyboardInterrupt:\n"
        "    print(f'interrupted at {heard[-1]:.2f}', flush=True)\n"
        "    sys.exit(130)\n"
    )
    child = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "rendering"
        child.send_signal(signal.SIGINT)  # as the terminal does on Ctrl-C
        out, _ = child.communicate(timeout=120)
    finally:
        child.kill()
    assert child.returncode == 130
    assert out.startswith("interrupted at 0.")

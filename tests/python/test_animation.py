"""Animations from Python: the frames of `focal animate` bit for bit, the file's frame count
and rate, the CLI's errors, output files."""

import filecmp
import json
import os
import shutil

import matplotlib.image
import numpy as np
import pytest

import focal

SIZE = 48


def png_codes(path):
    """The 8-bit codes of a PNG (matplotlib reads them as code / 255)."""
    return np.round(matplotlib.image.imread(str(path)) * 255).astype(np.uint8)


def demo_pull(source_dir):
    """scenes/demo-focus-pull.json as a dict."""
    with open(os.path.join(source_dir, "scenes", "demo-focus-pull.json")) as f:
        return json.load(f)


@pytest.fixture
def small_pull(tmp_path, source_dir):
    """The demo focus pull, its scene the demo's by absolute path; its pixel keys are points of
    the demo's 512 x 512 image, picked at the same image points of SIZE x SIZE frames."""
    anim = demo_pull(source_dir)
    anim["scene"] = os.path.abspath(os.path.join(source_dir, "scenes", "demo.json"))
    path = tmp_path / "pull.json"
    path.write_text(json.dumps(anim))
    return path


def small(path):
    animation = focal.Animation(path)
    animation.set("render.width", SIZE)
    animation.set("render.height", SIZE)
    return animation


def test_frames_equal_focal_animate_bit_for_bit(tmp_path, cli, small_pull):
    cli("animate", small_pull, "--size", SIZE, "-q", "-o", tmp_path / "cli" / "%04d.exr")
    cli("animate", small_pull, "--size", SIZE, "-q", "-o", tmp_path / "cli" / "%04d.png")
    animation = small(small_pull)
    images = list(focal.animate(animation))
    assert len(images) == animation.frame_count == 49
    for frame, image in enumerate(images):
        assert image.dtype == np.float32 and image.shape == (SIZE, SIZE, 4)
        scene = animation.scene(frame)
        exr = focal.read_image(tmp_path / "cli" / f"{frame:04d}.exr")
        assert np.array_equal(focal.finish(image, scene), exr), f"frame {frame}"
        png = png_codes(tmp_path / "cli" / f"{frame:04d}.png")
        assert np.array_equal(focal.to_srgb8(image, scene=scene), png), f"frame {frame}"
    assert not np.array_equal(images[0], images[-1]), "the focus moved"


def test_output_writes_the_files_of_focal_animate(tmp_path, cli, small_pull):
    cli("animate", small_pull, "--size", SIZE, "--frames", "10:12", "-q", "-o", tmp_path / "cli" / "%04d.png")
    renderer = focal.Renderer("cpu")
    heard = []
    output = tmp_path / "py" / "%04d.png"
    frames = focal.animate(small(small_pull), renderer=renderer, frames=range(10, 13), output=output, progress=heard.append)
    assert len(list(frames)) == 3
    assert sorted(os.listdir(tmp_path / "py")) == ["0010.png", "0011.png", "0012.png"]
    for name in os.listdir(tmp_path / "py"):
        assert filecmp.cmp(tmp_path / "py" / name, tmp_path / "cli" / name, shallow=False), name
    assert heard == pytest.approx([1 / 3, 2 / 3, 1.0])
    assert renderer.last_stats["renderer"] == "cpu"


def test_video_output(tmp_path, small_pull):
    if shutil.which(os.environ.get("FOCAL_FFMPEG", "ffmpeg")) is None:
        pytest.skip("no ffmpeg")
    frames = focal.animate(small(small_pull), frames=slice(0, 4), output=tmp_path / "pull.mp4")
    next(frames)
    frames.close()  # stopped early: no video
    assert not (tmp_path / "pull.mp4").exists()
    assert len(list(focal.animate(small(small_pull), frames=slice(0, 4), output=tmp_path / "pull.mp4"))) == 4
    assert (tmp_path / "pull.mp4").stat().st_size > 0


def test_frame_count_and_fps_are_the_files(source_dir):
    animation = focal.Animation(os.path.join(source_dir, "scenes", "demo-focus-pull.json"))
    assert animation.fps == 24 and animation.frame_count == 49 and len(animation) == 49
    assert animation.duration == 2 and animation.tracks == ["dof.focus"]
    inline = focal.Animation({"scene": {"volume": {"demo": True}}, "fps": 10, "frames": 5})
    assert inline.fps == 10 and inline.frame_count == 5 and inline.source == "animation"


def test_frame_scenes_follow_the_tracks():
    animation = focal.Animation(
        {
            "scene": {"volume": {"demo": True}, "render": {"width": 16, "height": 16}},
            "fps": 4,
            "tracks": [{"key": "dof.R", "keys": [{"time": 0, "value": 0.0}, {"time": 1, "value": 0.1}]}],
        }
    )
    assert animation.frame_count == 5
    assert [animation.scene(f).dof.R for f in (0, 2, 4)] == pytest.approx([0.0, 0.05, 0.1])
    assert animation.base_scene.dof.R == animation.scene(0).dof.R
    with pytest.raises(IndexError):
        animation.scene(5)


def test_bad_animation_files_raise_the_clis_errors(tmp_path, cli, source_dir):
    anim = demo_pull(source_dir)
    anim["scene"] = os.path.abspath(os.path.join(source_dir, "scenes", "demo.json"))
    anim["tracks"][0]["keys"][1]["time"] = 0  # not after the first key
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(anim))
    stderr = cli("animate", bad, "-o", tmp_path / "x" / "%04d.png", check=False).stderr.strip()
    with pytest.raises(focal.InputError) as error:
        focal.Animation(bad)
    assert "tracks[0].keys[1].time: must be greater than the previous key's time" in str(error.value)
    assert str(error.value) == stderr.removeprefix("focal: error: ")
    assert error.value.source == str(bad) and error.value.location == "tracks[0].keys[1].time"
    with pytest.raises(focal.InputError, match=r"^animation:tracks\[0\].keys\[1\].time: "):
        focal.Animation(anim)


def test_focus_errors_are_the_clis(tmp_path, cli, small_pull):
    # a pixel key beyond the demo's 512 x 512 image, at any frame size
    anim = json.loads(small_pull.read_text())
    anim["tracks"][0]["keys"][0]["value"]["pixel"] = [600, 300]
    path = tmp_path / "outside.json"
    path.write_text(json.dumps(anim))
    stderr = cli("animate", path, "--size", SIZE, "-o", tmp_path / "x" / "%04d.png", check=False).stderr.strip()
    with pytest.raises(focal.InputError) as error:
        focal.animate(small(path))
    assert "pixel 600,300 is outside the base scene's 512x512 image" in str(error.value)
    assert str(error.value) == stderr.removeprefix("focal: error: ")


def test_arguments_are_checked_before_the_first_frame(tmp_path, small_pull):
    animation = small(small_pull)
    with pytest.raises(focal.InputError, match=r"^animate\(\):frames: frame 49 is not within 0:48"):
        focal.animate(animation, frames=[0, 49])
    with pytest.raises(focal.InputError, match=r"^animate\(\):output: .*image sequences are .png or .exr"):
        focal.animate(animation, output=tmp_path / "%04d.jpg")
    with pytest.raises(focal.InputError, match=r"^animate\(\):output: .*neither a video"):
        focal.animate(animation, output=tmp_path / "frames.png")
    with pytest.raises(focal.InputError, match="unknown renderer"):
        focal.animate(animation, renderer="vulkan")
    with pytest.raises(focal.InputError, match=r"render.width"):
        animation.set("render.width", -1)
    assert animation.base_scene.render.width == SIZE, "a rejected set() changes nothing"

"""Scenes fitted to their volume: a scene without a camera sees its volume wherever it lies,
and focal.Scene.for_volume is the scene `focal render VOLUME` renders."""

import numpy as np

import focal
from conftest import ball

TF = {"points": [{"value": 0.4, "alpha": 0}, {"value": 0.6, "alpha": 1}], "reference_length": 1}


def write_nrrd(path, array):
    """A raw little-endian float32 NRRD of a (z, y, x) array, unit spacing."""
    nz, ny, nx = array.shape
    header = (
        "NRRD0004\ntype: float\ndimension: 3\n"
        f"sizes: {nx} {ny} {nz}\nspacings: 1 1 1\nencoding: raw\nendian: little\n\n"
    )
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(np.ascontiguousarray(array, dtype="<f4").tobytes())


def alpha_centroid(image):
    alpha = image[..., 3]
    ys, xs = np.mgrid[0 : alpha.shape[0], 0 : alpha.shape[1]]
    mass = alpha.sum()
    return mass, (xs * alpha).sum() / mass, (ys * alpha).sum() / mass


def test_a_scene_without_a_camera_is_fitted_to_its_volume():
    # a ball far from the origin: the explicit default eye (0, 0, 1) would see none of it
    volume = focal.Volume(ball(24), spacing=(2, 2, 2), origin=(300, -200, 50))
    scene = focal.Scene({"transfer_function": TF, "render": {"width": 48, "height": 48}})
    assert scene.to_dict()["camera"]["view"] == "anterior"
    mass, x, y = alpha_centroid(focal.render(scene, volume))
    assert mass > 0.05 * 48 * 48, "the ball fills a good part of the image"
    assert abs(x - 23.5) < 1.0 and abs(y - 23.5) < 1.0, "centred on the volume"
    # an explicit camera stays where it is given
    scene.camera.eye = [0, 0, 1]
    assert alpha_centroid(focal.render(scene, volume))[0] == 0


def test_for_volume_is_the_scene_focal_render_uses(tmp_path, cli):
    path = tmp_path / "ball.nrrd"
    write_nrrd(path, ball(24))
    cli("render", path, "-q", "--save-scene", tmp_path / "cli.json", "-o", tmp_path / "cli.png")
    ours, theirs = focal.Scene.for_volume(str(path)).to_dict(), focal.Scene(tmp_path / "cli.json").to_dict()
    for section in ("transfer_function", "shading", "camera", "dof", "render"):
        assert ours[section] == theirs[section], section
    assert ours["dof"]["enabled"] and ours["dof"]["mode"] == "calibrated" and ours["dof"]["R"] > 0
    # focused where the centre pixel's ray reaches opacity 0.5: on the ball's front
    volume = focal.read_volume(path)
    scene = focal.Scene.for_volume(volume)
    focus = np.array(scene.dof.focus)
    scene.dof.focus = None
    assert np.allclose(focus, focal.pick_focus(scene, volume, 256, 256))
    assert np.linalg.norm(focus - np.array([11.5, 11.5, 11.5])) < 8 + 1.5


def test_for_volume_takes_an_array_or_the_demo():
    scene = focal.Scene.for_volume(ball(16))
    assert scene.dof.enabled and scene.dof.R > 0 and scene.dof.focus is not None
    assert "volume" not in scene.to_dict(), "an array names no file"
    assert "volume" not in focal.Scene.for_volume(focal.demo_volume(32)).to_dict()

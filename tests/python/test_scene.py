"""focal.Scene: dicts, JSON and files both ways, attribute access, the CLI's error messages."""

import json

import pytest

import focal


def test_defaults_round_trip_through_dict_and_json():
    scene = focal.Scene()
    assert focal.Scene(scene.to_dict()) == scene
    assert focal.Scene(scene.to_json()) == scene
    assert json.loads(scene.to_json())["render"]["width"] == 512


def test_a_dict_sets_keys_of_every_section():
    scene = focal.Scene(
        {
            "volume": {"demo": True},
            "camera": {"view": "left", "fov_y": 20},
            "dof": {"enabled": True, "mode": "paper", "R": 0.1, "grid": 3},
            "render": {"width": 64, "height": 32, "background": [1, 1, 1]},
        }
    )
    d = scene.to_dict()
    assert d["camera"] == {"view": "left", "fov_y": 20.0}
    assert d["dof"]["grid"] == 3 and d["dof"]["mode"] == "paper"
    assert d["render"]["background"] == [1.0, 1.0, 1.0, 1.0]


def test_attribute_access_reads_and_writes_keys():
    scene = focal.Scene.demo()
    scene.dof.R = 0.25
    scene.render.width = 100
    scene.camera.fov_y = 45
    assert scene.dof.R == 0.25 and scene["dof.R"] == 0.25
    assert scene.render.width == 100
    assert scene.to_dict()["camera"]["fov_y"] == 45.0
    assert "R" in dir(scene.dof)


def test_key_paths_reach_array_elements():
    scene = focal.Scene({"camera": {"eye": [0, 0, 5]}})
    scene["camera.eye[2]"] = 9
    assert scene["camera.eye"] == [0.0, 0.0, 9.0]
    assert scene["camera.eye[2]"] == 9.0


def test_lens_keys_work_without_their_own_binding():
    scene = focal.Scene.demo()
    scene.dof.f_number = 2.8
    scene.dof.focal_length = 85
    d = scene.to_dict()["dof"]
    assert d["f_number"] == 2.8 and d["focal_length"] == 85.0
    assert "R" not in d, "f_number and R exclude each other: setting one drops the other"


def test_exclusive_keys_replace_each_other():
    scene = focal.Scene({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}})
    scene.camera.view = "left"
    assert "eye" not in scene.to_dict()["camera"]


def test_unset_keys_read_as_none_and_none_restores_defaults():
    scene = focal.Scene()
    assert scene.dof.focus is None
    scene.dof.focus = (1, 2, 3)
    assert scene.dof.focus == [1.0, 2.0, 3.0]
    scene.dof.focus = None
    assert scene.dof.focus is None


def test_unknown_keys_are_errors_on_read_and_write():
    scene = focal.Scene()
    with pytest.raises(AttributeError, match="unknown key"):
        scene.dof.iris
    with pytest.raises(focal.InputError, match="unknown key"):
        scene.dof.iris = 1
    with pytest.raises(AttributeError):
        scene.lens = {}


def test_a_failed_change_leaves_the_scene_unchanged():
    scene = focal.Scene.demo()
    before = scene.to_dict()
    with pytest.raises(focal.InputError):
        scene.dof.R = -1
    with pytest.raises(focal.InputError):
        scene.update({"render.width": 10, "render.height": -5})
    assert scene.to_dict() == before


def test_numpy_values_are_accepted():
    np = pytest.importorskip("numpy")
    scene = focal.Scene()
    scene.dof.focus = np.array([1.0, 2.0, 3.0])
    scene.render.width = np.int64(64)
    assert scene.dof.focus == [1.0, 2.0, 3.0] and scene.render.width == 64


@pytest.mark.parametrize(
    "section, expected",
    [
        ({"dof": {"R": -1}}, "must be >= 0, got -1"),
        ({"dof": {"iris": 1}}, "unknown key"),
        ({"render": {"width": "512"}}, "expected an integer"),
        ({"dof": {"mode": "fast"}}, "expected one of paper, calibrated"),
        ({"render": {"renderer": "vulkan"}}, "unknown renderer"),
        ({"shading": {"occlusion_angle": 95}}, "shading.occlusion_angle: must be in (0, 90), got 95"),
        ({"shading": {"occlusion": "ambient"}}, "expected one of none, directional"),
        ({"shading": {"occlusion_light": [0, 1, 0]}}, "shading.occlusion_light: must point toward the viewer"),
    ],
)
def test_errors_are_the_clis_messages(tmp_path, cli, section, expected):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(section))
    stderr = cli("render", path, "-o", tmp_path / "x.png", check=False).stderr.strip()
    assert stderr.startswith("focal: error: ") and expected in stderr
    with pytest.raises(focal.InputError) as error:
        focal.Scene(str(path))
    assert str(error.value) == stderr.removeprefix("focal: error: ")
    assert error.value.source == str(path)
    # the same scene from a dict names "scene" instead of the file, with the same path and message
    with pytest.raises(focal.InputError) as from_dict:
        focal.Scene(section)
    assert str(from_dict.value) == "scene" + str(error.value)[len(str(path)) :]
    assert isinstance(from_dict.value, ValueError)


def test_json_syntax_errors_give_line_and_column():
    with pytest.raises(focal.InputError, match=r"scene:2:\d+: invalid JSON"):
        focal.Scene('{"dof":\n  {,}}')


def test_files_resolve_relative_volume_paths(tmp_path):
    (tmp_path / "s.json").write_text('{"volume": {"path": "ct.nrrd"}}')
    scene = focal.Scene.from_file(tmp_path / "s.json")
    assert scene.volume.path == str(tmp_path / "ct.nrrd")


def test_save_writes_what_from_file_reads(tmp_path):
    scene = focal.Scene.demo()
    scene.dof.grid = 5
    scene.save(tmp_path / "out.json")
    assert focal.Scene(tmp_path / "out.json") == scene


def test_copies_are_independent():
    scene = focal.Scene.demo()
    other = scene.copy()
    other.dof.R = 0.5
    assert scene.dof.R != 0.5

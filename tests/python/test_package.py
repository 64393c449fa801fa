"""The package as a newcomer meets it: its version, the configure step naming the interpreter
it took, and the build folder's focal-python launcher, which runs that interpreter whatever
python3 PATH finds first."""

import os
import re
import shutil
import subprocess

import pytest

import focal


def test_the_version_is_the_projects(source_dir):
    with open(os.path.join(source_dir, "CMakeLists.txt"), encoding="utf-8") as f:
        cmake = re.search(r"project\(focal VERSION ([0-9.]+)", f.read()).group(1)
    with open(os.path.join(source_dir, "pyproject.toml"), encoding="utf-8") as f:
        pyproject = re.search(r'^version = "([^"]+)"', f.read(), re.MULTILINE).group(1)
    assert focal.__version__ == cmake == pyproject


def test_the_launcher_imports_the_built_module_whatever_python3_comes_first(tmp_path):
    launcher = os.environ.get("FOCAL_PYTHON")
    assert launcher and os.access(launcher, os.X_OK), f"no executable focal-python: {launcher}"
    # a python3 without numpy first on PATH, as pyenv's or conda's often is, and no PYTHONPATH
    fake = tmp_path / "python3"
    fake.write_text("#!/bin/sh\necho 'not this python' >&2\nexit 3\n")
    fake.chmod(0o755)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PATH"] = f"{tmp_path}:{env.get('PATH', '')}"
    code = "import focal, numpy; print(focal.__version__); print(focal.__file__)"
    result = subprocess.run([launcher, "-c", code], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    version, path = result.stdout.split()
    assert version == focal.__version__
    assert os.path.dirname(path) == os.path.dirname(focal.__file__), "the build tree's package"


def test_configure_names_the_interpreter_taken_and_those_skipped(tmp_path, source_dir):
    # cmake/FocalPython.cmake alone, with a python3 that cannot import numpy first on PATH
    cmake = shutil.which("cmake")
    if cmake is None:
        pytest.skip("cmake is not on PATH")
    fake_dir = tmp_path / "bin"
    fake_dir.mkdir()
    fake = fake_dir / "python3"
    fake.write_text("#!/bin/sh\nexit 1\n")
    fake.chmod(0o755)
    project = tmp_path / "project"
    project.mkdir()
    (project / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.25)\nproject(find_python LANGUAGES CXX)\n"
        f'list(APPEND CMAKE_MODULE_PATH "{os.path.join(source_dir, "cmake")}")\n'
        "include(FocalPython)\nfocal_find_python()\n"
    )
    env = dict(os.environ, PATH=f"{fake_dir}:{os.environ.get('PATH', '')}")
    result = subprocess.run([cmake, "-S", project, "-B", tmp_path / "build"], env=env, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    line = next(text for text in result.stdout.splitlines() if text.startswith("-- focal: Python module for "))
    taken = line.removeprefix("-- focal: Python module for ").split(" (")[0]
    assert subprocess.run([taken, "-c", "import numpy"]).returncode == 0, "the interpreter taken imports numpy"
    assert "the first python3 on PATH that imports numpy" in line
    assert f"skipped {fake}: no numpy" in line

"""The package as a newcomer meets it: its version, and the build folder's focal-python
launcher, which runs the interpreter the module was built for whatever python3 PATH finds."""

import os
import re
import subprocess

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

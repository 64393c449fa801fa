"""Builds the focal Python package with the project's CMake build (docs/python.md).

`pip install --no-build-isolation .` runs it: CMake configures a build folder for the
interpreter running pip (FOCAL_BUILD_DIR, default build/pip; tests, benchmarks and the
viewer off), builds the extension target focal_python, and the wheel takes the extension
and the pure-Python files of python/focal.
"""

import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    """build_ext that runs CMake instead of compiling sources itself."""

    def build_extension(self, ext):
        build_dir = os.path.abspath(os.environ.get("FOCAL_BUILD_DIR", os.path.join(ROOT, "build", "pip")))
        configure = [
            "cmake", "-S", ROOT, "-B", build_dir, "-G", "Ninja",
            "-DCMAKE_BUILD_TYPE=Release",
            f"-DPython_EXECUTABLE={sys.executable}",
            "-DFOCAL_BUILD_PYTHON=ON",
        ]
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            configure += ["-DFOCAL_BUILD_TESTS=OFF", "-DFOCAL_BUILD_BENCH=OFF", "-DFOCAL_BUILD_VIEWER=OFF"]
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", build_dir, "--target", "focal_python"], check=True)
        built = glob.glob(os.path.join(build_dir, "python", "focal", "_core*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one focal/_core*.so in {build_dir}/python, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    packages=["focal"],
    package_dir={"": "python"},
    ext_modules=[Extension("focal._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)

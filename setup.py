"""Builds the extension _tutrace with the project's CMake (see pyproject.toml).

The build tree is build/pip in the repository (kept, so a second install only relinks),
or TUTRACE_BUILD_DIR when set (an existing tree is built, not reconfigured). Nothing is
downloaded: CMake finds the Debian packages the project builds with.
"""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
BUILD = pathlib.Path(os.environ.get("TUTRACE_BUILD_DIR") or ROOT / "build" / "pip")


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = BUILD
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                            "-DTUTRACE_BUILD_TESTS=OFF", "-DTUTRACE_BUILD_GUI=OFF", "-DTUTRACE_PYTHON=ON",
                            "-DPython3_EXECUTABLE=" + sys.executable], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(build), "--target", "tutrace_python", "-j", jobs], check=True)
        built = next((build / "python" / "tutrace").glob("_tutrace*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


# setuptools' own files go into the build tree too, none beside the sources.
(BUILD / "setuptools").mkdir(parents=True, exist_ok=True)
setup(ext_modules=[Extension("tutrace._tutrace", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": str(BUILD / "setuptools")}, "egg_info": {"egg_base": str(BUILD / "setuptools")}})

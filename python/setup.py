"""Builds cbfstl._core with the project's CMake (one source of truth for the build) and puts
it into the wheel next to the pure-Python files.

CBFSTL_CMAKE_BUILD_DIR: an existing, configured build directory to reuse (the tests point it
at theirs, so the install test does not compile the library again); default build/python-wheel
under the repository, configured here on first use (release, no tests, apps or examples).
CBFSTL_SETUP_BUILD_BASE: where setuptools keeps its own build/ and egg-info (default: beside
this file), so that concurrent installs (the tests) do not share them.
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(cbfstl VERSION (\d+\.\d+\.\d+)", text)
    if not match:
        raise RuntimeError("cannot find the project version in CMakeLists.txt")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = pathlib.Path(
            os.environ.get("CBFSTL_CMAKE_BUILD_DIR", ROOT / "build" / "python-wheel"))
        if not (build_dir / "CMakeCache.txt").exists():
            configure = [
                "cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                "-DCBFSTL_BUILD_TESTS=OFF", "-DCBFSTL_BUILD_APPS=OFF",
                "-DCBFSTL_BUILD_EXAMPLES=OFF", "-DCBFSTL_BUILD_PYTHON=ON",
                f"-DPython3_EXECUTABLE={sys.executable}",
            ]
            if shutil.which("ninja"):
                configure += ["-G", "Ninja"]
            if shutil.which("ccache"):
                configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
            subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", str(build_dir), "--target", "cbfstl_python",
                               "-j", str(os.cpu_count() or 2)])
        built = sorted((build_dir / "python" / "cbfstl").glob("_core*.so"))
        if not built:
            raise RuntimeError(f"{build_dir}: no cbfstl/_core*.so was built (is Python found?)")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


work = os.environ.get("CBFSTL_SETUP_BUILD_BASE")
options = {"build": {"build_base": work}, "egg_info": {"egg_base": work}} if work else {}

setup(
    version=project_version(),
    options=options,
    ext_modules=[Extension("cbfstl._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)

"""The two ways in: `pip install --no-build-isolation ./python` into a fresh venv made with
--system-site-packages (reusing this build directory, so nothing is compiled again), and
`cmake --install --component python` into a prefix. Each imports cbfstl from outside the
build tree and runs one controller step."""

import os
import pathlib
import subprocess
import sys

import pytest

BINARY_DIR = os.environ.get("CBFSTL_BINARY_DIR")
pytestmark = pytest.mark.skipif(not BINARY_DIR, reason="needs CBFSTL_BINARY_DIR (run by ctest)")

PROBE = ("import cbfstl, numpy; r = cbfstl.Controller(cbfstl.Omni3()).step(0.0, [0, 0, 0]); "
         "print(cbfstl.__file__, r.status)")


def clean_env():
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    return env


def test_pip_install_into_venv(tmp_path, source_dir):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = venv / "bin" / "python"
    env = clean_env()
    env["CBFSTL_CMAKE_BUILD_DIR"] = BINARY_DIR
    env["CBFSTL_SETUP_BUILD_BASE"] = str(tmp_path / "setup")
    (tmp_path / "setup").mkdir()
    subprocess.run([str(python), "-m", "pip", "install", "-q", "--no-build-isolation",
                    "--no-index", "--no-deps", str(source_dir / "python")],
                   check=True, env=env, cwd=tmp_path)
    out = subprocess.run([str(python), "-c", PROBE], check=True, env=clean_env(), cwd=tmp_path,
                         capture_output=True, text=True).stdout
    installed, status = out.split()
    assert pathlib.Path(installed).is_relative_to(venv) and status == "solved"
    # setuptools' scratch files went to the test's directory, not into the source tree.
    assert list((tmp_path / "setup").iterdir())


def test_cmake_install_component(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", BINARY_DIR, "--component", "python", "--prefix",
                    str(prefix)], check=True, capture_output=True)
    packages = list(prefix.glob("lib/python*/*-packages/cbfstl/__init__.py"))
    assert len(packages) == 1
    assert list(packages[0].parent.glob("_core*.so")) and (packages[0].parent / "__init__.pyi").exists()
    env = clean_env()
    env["PYTHONPATH"] = str(packages[0].parent.parent)
    out = subprocess.run([sys.executable, "-c", PROBE], check=True, env=env, cwd=tmp_path,
                         capture_output=True, text=True).stdout
    assert out.split()[0].startswith(str(prefix))

"""pip installs the package from the repository root, offline, with the system's toolchain."""

import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR


def test_pip_installs_into_a_target_folder(tmp_path):
    build = os.environ.get("TUTRACE_BUILD_DIR")
    if not build:
        pytest.skip("TUTRACE_BUILD_DIR (a configured build tree to reuse) is not set")
    target = tmp_path / "site"
    env = dict(os.environ, TUTRACE_BUILD_DIR=build)
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-deps", "--no-index", "-q",
                    "--target", str(target), str(SOURCE_DIR)], check=True, env=env)
    code = ("import numpy, tutrace; r = tutrace.trace(numpy.pad(numpy.ones((4, 20, 20), bool), 8)[2:-2]); "
            "assert tutrace.__file__.startswith(%r) and len(r.shapes) == 1" % str(target))
    env.pop("PYTHONPATH", None)
    subprocess.run([sys.executable, "-c", code], check=True, env=dict(env, PYTHONPATH=str(target)), cwd=tmp_path)
    assert (target / "tutrace" / "__init__.pyi").exists()

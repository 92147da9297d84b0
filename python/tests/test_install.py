"""cmake --install puts an importable package under the prefix given."""

import os
import pathlib
import subprocess

import pytest

from conftest import PYTHON, SOURCE_DIR

BUILD_DIR = pathlib.Path(os.environ.get("EHAGP_BUILD_DIR", SOURCE_DIR / "build" / "release"))


def test_install_under_a_prefix(tmp_path):
    if not (BUILD_DIR / "cmake_install.cmake").exists():
        pytest.fail(f"{BUILD_DIR}: not a configured build folder")
    p = subprocess.run(["cmake", "--install", str(BUILD_DIR), "--prefix", str(tmp_path), "--component", "python"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    site = next(tmp_path.glob("lib/python3*/site-packages"))
    assert {f.name for f in (site / "ehagp").iterdir()} >= {"__init__.py", "__init__.pyi", "_ehagp.pyi", "py.typed"}
    env = dict(os.environ, PYTHONPATH=str(site))
    p = subprocess.run([PYTHON, "-c", "import ehagp; print(ehagp.__file__); print(ehagp.params()['a0'] > 0)"],
                       env=env, capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines() == [str(site / "ehagp" / "__init__.py"), "True"]

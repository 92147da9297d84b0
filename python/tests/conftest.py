"""Shared fixtures: the CLI built beside the module (the independent side of most
comparisons), the source tree, and a helper to run it."""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("EHAGP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = pathlib.Path(os.environ.get("EHAGP_CLI", SOURCE_DIR / "build" / "release" / "bin" / "ehagp"))
PYTHON = "/usr/bin/python3"


@pytest.fixture(scope="session")
def source_dir() -> pathlib.Path:
    return SOURCE_DIR


@pytest.fixture(scope="session")
def cli():
    """cli(*args) -> CompletedProcess of the ehagp command line (text, no check)."""
    assert CLI.exists(), f"{CLI}: build the CLI first (cmake --build --preset release)"

    def call(*args, **kwargs):
        return subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, **kwargs)
    return call

"""The two Python examples run and do what they say."""

import os
import subprocess

from conftest import PYTHON


def run_example(source_dir, name, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([PYTHON, str(source_dir / "examples" / "python" / name), *map(str, args)], env=env,
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def test_reproduce_fig3(tmp_path, source_dir):
    out = run_example(source_dir, "reproduce_fig3.py", "--out", tmp_path)
    for f in ("fig3a_error.png", "fig3b_disturbance.png"):
        assert (tmp_path / f).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "SMC+GP  RMS e = 1.04 mm" in out  # the README's table


def test_gp_on_its_own(source_dir):
    out = run_example(source_dir, "gp_on_its_own.py", "--window", "30", "--steps", "80", "--queries", "10")
    assert "max |mean - sklearn|" in out and "us per pair" in out

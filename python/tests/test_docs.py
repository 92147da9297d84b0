"""docs/python.md's example block runs as printed and prints what the page says it prints
(issue 23 item 5): the block is taken from the page, run by Debian's interpreter in a
fresh folder that holds configs/ (its sweep writes out/ there), and its output compared
line by line with the block the page shows after it."""

import os
import re
import subprocess

from conftest import PYTHON, SOURCE_DIR


def blocks(text):
    return re.findall(r"```(\w*)\n(.*?)```", text, flags=re.S)


def test_the_python_md_block_prints_what_the_page_shows(tmp_path):
    found = blocks((SOURCE_DIR / "docs" / "python.md").read_text())
    i = next(k for k, (lang, _) in enumerate(found) if lang == "python")
    code, (lang, printed) = found[i][1], found[i + 1]
    assert lang == "" and "prints" in (SOURCE_DIR / "docs" / "python.md").read_text().split(code)[1][:200]
    (tmp_path / "configs").symlink_to(SOURCE_DIR / "configs")
    (tmp_path / "block.py").write_text(code)
    p = subprocess.run([PYTHON, "block.py"], cwd=tmp_path, capture_output=True, text=True, timeout=600,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stderr[-3000:]
    assert p.stdout.splitlines() == printed.splitlines()

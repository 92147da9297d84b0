"""examples/notebooks/paper_figures.ipynb executes headless (Debian's nbclient and the
ipykernel python3 kernel, which runs /usr/bin/python3): every cell without an error, each
of its five figures drawn, and its SMC+GP number the CLI's."""

import json
import re
import shutil

import nbformat
import pytest
from nbclient import NotebookClient

from conftest import SOURCE_DIR

NOTEBOOK = SOURCE_DIR / "examples" / "notebooks" / "paper_figures.ipynb"


def test_the_notebook_executes_and_draws_the_paper_figures(tmp_path, monkeypatch, cli):
    monkeypatch.delenv("MPLBACKEND", raising=False)  # the kernel's inline backend: figures become outputs
    monkeypatch.setenv("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # ipykernel's debugger note on frozen modules
    shutil.copy(NOTEBOOK, tmp_path / NOTEBOOK.name)
    (tmp_path / "configs").symlink_to(SOURCE_DIR / "configs")  # the notebook's ROOT: its study writes out/ here
    nb = nbformat.read(tmp_path / NOTEBOOK.name, as_version=4)
    NotebookClient(nb, timeout=900, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()

    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    images = [o for o in outputs if o.output_type == "display_data" and "image/png" in o.get("data", {})]
    assert len(images) == 5  # Fig. 2a, 2b, 3a, 3b and the noise study
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")

    p = cli("run", "--scenario", "cobem2019-tuned", "--controller", "smc-gp", "--out", tmp_path / "cli")
    assert p.returncode == 0, p.stderr
    rms = json.loads((tmp_path / "cli" / "metrics.json").read_text())["rms_error_m"]
    assert re.search(rf"SMC\+GP  RMS e = {1e3 * rms:.3f} mm", text), text
    assert (tmp_path / "out" / "notebook" / "noise" / "runs.csv").is_file()
    assert "runs that did not diverge: {'smc': 210, 'smc-gp': 210, 'smc-oracle': " in text  # the study's plot has data
    median = re.search(r"median RMS e \(mm\): (\{.*\})", text)
    assert median and set(eval(median.group(1))) == {"smc", "smc-gp", "smc-oracle"}
    assert eval(median.group(1))["smc-gp"] == pytest.approx(1e3 * rms, rel=0.05)

"""The column file of a figure script that ehagp starts before its runs (--columns-fd; written by
apps/ehagp/figure_columns.hpp, read by tools/run_logs.py read_column_file): the figures drawn from it are the bytes
of those drawn from the logs' CSVs, and a file that is not a column file is read as none (the CSVs then). The files
here are made by this test from the CSVs (Python's csv module, an empty cell as NaN) by the layout the header
documents; tests/integration/plot_test.cpp checks that ehagp's own file holds the values of its logs."""

import array
import csv
import math
import os
import pathlib
import shutil
import subprocess
import sys

TOOLS = pathlib.Path(__file__).resolve().parents[2] / "tools"
sys.path.insert(0, str(TOOLS))
import run_logs  # noqa: E402


def column_file(folders, change=None):
    """The column file of every run in folders (a list: the script's DIR arguments) from their log.csv; change(place,
    name, names, values) may alter a run's values (a flat list, row after row) before they are written."""
    head, body, names = ["ehagp figure columns 1"], b"", None
    for place, folder in enumerate(folders):
        for log in sorted(pathlib.Path(folder).glob("*/log.csv")):
            with open(log, newline="") as f:
                table = list(csv.reader(f))
            names = table[0][:-1]  # every column but flags
            values = [float(c) if c else math.nan for row in table[1:] for c in row[:-1]]
            if change:
                change(place, log.parent.name, names, values)
            head.append(f"{place} {len(table) - 1} {log.parent.name}")
            body += array.array("d", values).tobytes()
    return ("\n".join([head[0], ",".join(names), *head[1:]]) + "\n\n").encode() + body


def memfd(data):
    fd = os.memfd_create("test-columns", 0)
    os.pwrite(fd, data, 0)
    return fd


def draw(folders, columns=None):
    """plot_figures.py on the folders; with columns (a column file's bytes), as ehagp starts it: --wait-fd (the byte
    already written) and --columns-fd. The figures' bytes by path under the folders' parent."""
    args, fds = [sys.executable, str(TOOLS / "plot_figures.py"), *map(str, folders)], ()
    if columns is not None:
        read, write = os.pipe()
        os.write(write, b"1")
        os.close(write)
        fds = (read, memfd(columns))
        args += ["--wait-fd", str(fds[0]), "--columns-fd", str(fds[1])]
    try:
        r = subprocess.run(args, capture_output=True, text=True, timeout=300, pass_fds=fds)
    finally:
        for fd in fds:
            os.close(fd)
    assert r.returncode == 0, r.stderr
    root = pathlib.Path(folders[0]).parent
    return {p.relative_to(root): p.read_bytes() for p in sorted(root.glob("*/fig*.png"))}


def test_figures_from_the_column_file_are_the_bytes_of_those_from_the_logs(tmp_path, cli):
    """The literal scenario (its diverged runs, drawn with insets) and the tuned one (the baselines' empty d_hat
    cells: NaN) in one script, the file holding both folders' runs by place. A file with one value changed
    changes that figure: the script draws from the file, not from the CSVs."""
    for scenario, seconds, status in (("cobem2019", 5, 3), ("cobem2019-tuned", 4, 0)):
        r = cli("compare", "--scenario", scenario, "--set", f"simulation.duration_s={seconds}", "--no-figures",
                "--out", tmp_path / "logs" / scenario)
        assert r.returncode == status, r.stderr
    drawn = {}
    for how in ("csv", "file", "changed"):
        shutil.copytree(tmp_path / "logs", tmp_path / how)
        folders = [tmp_path / how / s for s in ("cobem2019", "cobem2019-tuned")]

        def nudge(place, name, names, values):
            if (place, name) == (1, "smc"):
                values[names.index("x")] += 1e-3  # 1 mm at t = 0 on the tuned SMC's position
        drawn[how] = draw(folders, None if how == "csv" else column_file(folders, nudge if how == "changed" else None))
    assert len(drawn["csv"]) == 2 * 4
    assert drawn["file"] == drawn["csv"]
    changed = [str(p) for p in drawn["csv"] if drawn["changed"][p] != drawn["csv"][p]]
    assert changed == ["cobem2019-tuned/fig2a_tracking.png"]


def test_a_file_that_is_not_a_column_file_is_none(tmp_path, cli):
    r = cli("compare", "--set", "simulation.duration_s=1", "--controllers", "smc,p-ff", "--no-figures",
            "--out", tmp_path / "c")
    assert r.returncode == 0, r.stderr
    good = column_file([tmp_path / "c"])
    fd = memfd(good)
    try:
        runs = run_logs.read_column_file(fd)
    finally:
        os.close(fd)
    assert sorted(runs) == [(0, "p-ff"), (0, "smc")]
    names, table = runs[(0, "p-ff")]
    assert names[:2] == ["t", "x"] and table.shape == (101, len(names))
    assert list(table[:3, 0]) == [0.0, 0.01, 0.02] and math.isnan(table[5, names.index("d_hat")])  # no GP: empty cells
    for bad in (b"", b"ehagp figure columns 2\n" + good.split(b"\n", 1)[1], b"not a column file\n\n", good[:-8],
                good + b"\0", good.replace(b"\n0 101 smc\n", b"\n0 x smc\n")):
        fd = memfd(bad)
        try:
            assert run_logs.read_column_file(fd) == {}, bad[:80]
        finally:
            os.close(fd)

"""The runs in folders written by `ehagp run` (DIR/log.csv) or `ehagp compare` (DIR/<controller>/log.csv), for the
figure scripts: each run's log columns (read with numpy.loadtxt and usecols, only the columns drawn, or taken from
the column file ehagp hands a script it started before its runs: read_column_file), its metrics.json, its
log.schema.json and a label.
"""
import functools
import json
import mmap
import os
import pathlib

import numpy as np

import record_schema  # tools/record_schema.py: the log.schema.json beside each log.csv


@functools.lru_cache(maxsize=None)
def controller_kinds():
    """name -> {label, color, description, reads, simulator_only}: the controller-kind table of the program
    (`ehagp schema --json`), in its order (compare's)."""
    return {k["name"]: k for k in record_schema.load()["controllers"]}


def kind_label(name):
    kind = controller_kinds().get(name)
    return kind["label"] if kind else name


def kind_style(name):
    """The line style of a kind in every figure: its table color; a simulator-only bound (the oracle) dashed."""
    kind = controller_kinds().get(name)
    if kind is None:
        return dict(color="k", lw=1.0)
    return dict(color=kind["color"], lw=0.9, ls="--") if kind["simulator_only"] else dict(color=kind["color"], lw=1.0)


class RunError(Exception):
    """A folder holds no run, or a log lacks a column: the message says which and what was expected."""


def _number_or_nan(cell):
    """A cell of a log.csv as a float: an empty cell (a value that was not finite, or a column the run's controller
    does not have) is NaN; anything else must be a number."""
    return float(cell) if cell else np.nan


def read_columns(csv, columns):
    """name -> float array for the named columns of a log.csv (its header row names them). A log with empty cells
    is read again with a converter that makes them NaN (numpy's C parser, about 3x faster than genfromtxt, and a
    cell that is not a number is still an error)."""
    csv = pathlib.Path(csv)
    try:
        with open(csv, encoding="utf-8") as f:
            head = f.readline().strip().split(",")
            if not f.readline().strip():
                raise RunError(f"{csv}: no data rows after the header: the run wrote no tick (give a run that ran)")
        missing = [c for c in columns if c not in head]
        if missing:
            raise RunError(f"{csv}: no column {', '.join(missing)} (it has {', '.join(head)})")
        index = [head.index(c) for c in columns]
        try:
            data = np.loadtxt(csv, delimiter=",", skiprows=1, usecols=index, ndmin=2, encoding="utf-8")
        except ValueError:
            data = np.loadtxt(csv, delimiter=",", skiprows=1, usecols=index, ndmin=2, encoding="utf-8",
                              converters=_number_or_nan)
    except UnicodeDecodeError as e:
        raise RunError(f"{csv}: not UTF-8 text at byte {e.start}: a log.csv of ehagp is ASCII CSV") from None
    except ValueError as e:
        raise RunError(f"{csv}: not a log of numbers ({e}): give the log.csv of `ehagp run`") from None
    if data.shape[0] == 0 or data.shape[1] != len(columns):
        raise RunError(f"{csv}: no data rows with the columns {', '.join(columns)}")
    return {c: data[:, i] for i, c in enumerate(columns)}


COLUMN_FILE = b"ehagp figure columns 1"  # the first line of a column file (apps/ehagp/figure_columns.hpp)


def read_column_file(fd):
    """The runs' values in the file fd that ehagp filled before telling the script to draw (apps/ehagp/
    figure_columns.hpp: every log column but flags, a cell that is empty in log.csv as NaN): {(place of the DIR
    argument, run name): (column names, rows x columns array)}. An empty file, or one whose head or size is not that
    of such a file, gives {}: every log is then read from its CSV, as without the file."""
    size = os.fstat(fd).st_size
    if size == 0:
        return {}
    data = mmap.mmap(fd, size, access=mmap.ACCESS_READ)  # the values are not copied: the arrays view these pages
    end = data.find(b"\n\n")
    lines = data[:end].decode("ascii", "replace").split("\n") if end > 0 else []
    if len(lines) < 2 or lines[0] != COLUMN_FILE.decode():
        return {}
    names = lines[1].split(",")
    runs, at = {}, end + 2
    try:
        for line in lines[2:]:
            place, rows, name = line.split(" ", 2)
            count = int(rows) * len(names)
            runs[(int(place), name)] = (names, np.frombuffer(data, np.float64, count, at).reshape(-1, len(names)))
            at += 8 * count
    except ValueError:  # a line that is not "DIR ROWS NAME", or values past the file's end
        return {}
    return runs if at == len(data) else {}


def fed_columns(folder, fed, columns):
    """name -> array for the columns of fed, (names, rows x columns) from read_column_file: what read_columns reads
    from that run's log.csv, in the same layout (a rows x len(columns) array, one column a view of it)."""
    names, table = fed
    csv = pathlib.Path(folder) / "log.csv"
    missing = [c for c in columns if c not in names]
    if missing:
        raise RunError(f"{csv}: no column {', '.join(missing)} (it has {', '.join(names)})")
    if table.shape[0] == 0:
        raise RunError(f"{csv}: no data rows after the header: the run wrote no tick (give a run that ran)")
    data = table[:, [names.index(c) for c in columns]]
    return {c: data[:, i] for i, c in enumerate(columns)}


def read_metrics(path):
    """metrics.json as a dict ({} when there is none); RunError when it is not a JSON object of UTF-8 text."""
    path = pathlib.Path(path)
    if not path.is_file():
        return {}
    try:
        metrics = json.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError as e:
        raise RunError(f"{path}: not UTF-8 text at byte {e.start}: give the metrics.json of `ehagp run`") from None
    except json.JSONDecodeError as e:
        raise RunError(f"{path}:{e.lineno}: not JSON ({e.msg}): give the metrics.json of `ehagp run`") from None
    if not isinstance(metrics, dict):
        raise RunError(f"{path}: not a JSON object: give the metrics.json of `ehagp run`")
    if metrics.get("diverged") and not isinstance(metrics.get("diverged_time_s"), (int, float)):
        raise RunError(f"{path}: diverged without a numeric diverged_time_s: give the metrics.json of `ehagp run`")
    return metrics


def diverged(run):
    return bool(run["metrics"].get("diverged"))


def readable(run):
    """Rows of a run to scale the axes on: all of them, or for a diverged run those before 80 % of its duration."""
    t = run["log"]["t"]
    return t <= 0.8 * run["metrics"]["diverged_time_s"] if diverged(run) else np.ones_like(t, dtype=bool)


def load_run(folder, columns, label=None, fed=None):
    """The run in folder (log.csv, metrics.json, log.schema.json): a dict with folder, name (its controller), label,
    log (the columns), fields (the log schema, name -> field, or None) and metrics. fed: the run's values from
    read_column_file, taken instead of reading log.csv."""
    folder = pathlib.Path(folder)
    csv = folder / "log.csv"
    metrics = read_metrics(folder / "metrics.json")
    name = str(metrics.get("controller") or folder.name)
    label = label or kind_label(name)
    if metrics.get("diverged"):
        label += f"\n(diverged at t = {metrics['diverged_time_s']:.2f} s)"
    log = read_columns(csv, columns) if fed is None else fed_columns(folder, fed, columns)
    try:
        fields = record_schema.log_fields(csv)
    except (UnicodeDecodeError, ValueError, KeyError, TypeError) as e:  # JSONDecodeError is a ValueError
        raise RunError(f"{csv.with_name('log.schema.json')}: not the log schema of `ehagp run` ({e})") from None
    return dict(folder=folder, name=name, label=label, log=log, fields=fields, metrics=metrics)


def run_folders(folder):
    """The run folders in folder: itself when it holds log.csv (a `run`), else its <controller>/ subfolders that
    hold one (a `compare`, in compare's order); RunError when there is neither."""
    folder = pathlib.Path(folder)
    if (folder / "log.csv").is_file():
        return [folder]
    found = [folder / c for c in controller_kinds() if (folder / c / "log.csv").is_file()]
    if not found:
        raise RunError(f"{folder}: no log.csv and no {{{','.join(controller_kinds())}}}/log.csv: give the folder of `ehagp run` "
                       "or `ehagp compare`")
    return found

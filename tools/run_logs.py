"""The runs in folders written by `ehagp run` (DIR/log.csv) or `ehagp compare` (DIR/<controller>/log.csv), for the
figure scripts: each run's log columns (read with numpy.loadtxt and usecols, only the columns drawn), its metrics.json,
its log.schema.json and a label.
"""
import functools
import json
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


def read_columns(csv, columns):
    """name -> float array for the named columns of a log.csv (its header row names them). A log with empty cells
    (a value that was not finite) is read again by genfromtxt, which makes them NaN."""
    csv = pathlib.Path(csv)
    with open(csv) as f:
        head = f.readline().strip().split(",")
    missing = [c for c in columns if c not in head]
    if missing:
        raise RunError(f"{csv}: no column {', '.join(missing)} (it has {', '.join(head)})")
    index = [head.index(c) for c in columns]
    try:
        data = np.loadtxt(csv, delimiter=",", skiprows=1, usecols=index, ndmin=2)
    except ValueError:
        data = np.atleast_2d(np.genfromtxt(csv, delimiter=",", skip_header=1, usecols=index))
    return {c: data[:, i] for i, c in enumerate(columns)}


def diverged(run):
    return bool(run["metrics"].get("diverged"))


def readable(run):
    """Rows of a run to scale the axes on: all of them, or for a diverged run those before 80 % of its duration."""
    t = run["log"]["t"]
    return t <= 0.8 * run["metrics"]["diverged_time_s"] if diverged(run) else np.ones_like(t, dtype=bool)


def load_run(folder, columns, label=None):
    """The run in folder (log.csv, metrics.json, log.schema.json): a dict with folder, name (its controller), label,
    log (the columns), fields (the log schema, name -> field, or None) and metrics."""
    folder = pathlib.Path(folder)
    csv = folder / "log.csv"
    metrics_file = folder / "metrics.json"
    metrics = json.loads(metrics_file.read_text()) if metrics_file.is_file() else {}
    name = metrics.get("controller") or folder.name
    label = label or kind_label(name)
    if metrics.get("diverged"):
        label += f"\n(diverged at t = {metrics['diverged_time_s']:.2f} s)"
    return dict(folder=folder, name=name, label=label, log=read_columns(csv, columns),
                fields=record_schema.log_fields(csv), metrics=metrics)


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

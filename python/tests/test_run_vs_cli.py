"""ehagp.run equals `ehagp run` for every built-in scenario: the same metrics.json
values and the same log.csv columns, bit for bit (the CLI writes the shortest
text that reads back as the same double)."""

import json

import numpy as np
import pytest

import ehagp

SCENARIOS = ehagp.scenario_names()


def read_log_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in f]
    columns = {}
    for j, name in enumerate(header):
        columns[name] = np.array([float(r[j]) if r[j] != "" else np.nan for r in rows])
    return header, columns


def test_the_builtin_scenarios_are_the_cli_ones(cli):
    listed = cli("run", "--scenario", "no-such-scenario").stderr  # the CLI names every built-in one
    assert len(SCENARIOS) >= 4
    assert all(f"{name}" in listed for name in SCENARIOS)
    assert ", ".join(SCENARIOS) in listed


@pytest.mark.parametrize("name", SCENARIOS)
@pytest.mark.parametrize("controller", ["smc", "smc-gp"])
def test_run_equals_cli(tmp_path, cli, name, controller):
    p = cli("run", "--scenario", name, "--controller", controller, "--out", tmp_path)
    expected = json.loads((tmp_path / "metrics.json").read_text())
    assert p.returncode == (3 if expected["diverged"] else 0), p.stderr  # 3: a run that crossed a bound
    header, log = read_log_csv(tmp_path / "log.csv")

    r = ehagp.run(ehagp.scenario(name), controller)
    got = dict(r.metrics)
    assert got.pop("wall_time_s") > 0 and expected.pop("wall_time_s") > 0
    assert got == expected
    assert ehagp.log_columns() == header
    assert list(r.columns) == header
    for column in header:
        a = r.columns[column]
        assert a.shape == log[column].shape, column
        assert np.array_equal(a.astype(float), log[column], equal_nan=True), column
    assert r.u.dtype == np.float64 and r.flags.dtype == np.uint32


def test_columns_are_views_of_one_buffer_each():
    r = ehagp.run(ehagp.scenario("cobem2019-tuned", **{"simulation.duration_s": 2.0}))
    u = r.u
    assert u.base is not None and not u.flags.owndata  # wraps the C++ vector: no second copy
    assert len(u) == 201


def test_compare_runs_each_controller():
    s = ehagp.scenario("cobem2019-tuned", simulation__duration_s=5.0)
    runs = ehagp.compare(s)  # the CLI's default: every kind but the simulator-only oracle
    assert list(runs) == ["smc", "smc-gp", "p-ff", "pid-ff"]
    assert [r.metrics["controller"] for r in runs.values()] == list(runs)
    assert runs["smc-gp"].metrics["rms_error_m"] < runs["smc"].metrics["rms_error_m"]
    paper = ehagp.compare(s, controllers=("smc", "smc-gp", "smc-oracle"))
    assert list(paper) == ["smc", "smc-gp", "smc-oracle"]


def test_readme_number(source_dir):
    """The README shows what this prints."""
    rms = ehagp.run(ehagp.scenario("cobem2019-tuned")).metrics["rms_error_m"]
    assert repr(rms) in (source_dir / "README.md").read_text()


def test_result_columns_are_in_dir_and_tab_completion():
    import rlcompleter
    r = ehagp.run("cobem2019-tuned", simulation__duration_s=0.5)
    names = set(dir(r))
    assert set(ehagp.log_columns()) <= names and {"metrics", "columns", "to_pandas"} <= names
    assert set(ehagp.log_columns()) <= set(dir(r.columns))
    completer = rlcompleter.Completer({"r": r})
    assert completer.complete("r.d_h", 0) == "r.d_hat"
    assert completer.complete("r.columns.sigma", 0) == "r.columns.sigma_d"
    x = ehagp.simulate([0.0, 0.01], [1.0, 1.0])
    assert {"t", "x", "xdot", "PL", "xv"} <= set(dir(x))

"""ehagp.sweep equals `ehagp sweep`: on this machine's threads, and on a Dask
LocalCluster of 2 worker processes (loopback only), row for row; resumable."""

import array
import csv
import json
import re
import shutil
import struct

import pytest

import ehagp

SPEC = """
[sweep]
name = "pytest-sweep"
description = "a small grid x Monte Carlo study for the Python tests"
base = "cobem2019-tuned"
controllers = ["smc", "smc-gp"]
seed = 42
samples = 4

[set]
simulation.duration_s = 4.0

[grid]
gp.window = [5, 10]

[random]
plant.load_mass_kg = { dist = "uniform", low = 0.8, high = 1.2, relative = true }
sensor.noise_std_m = { dist = "uniform", low = 0.0, high = 2e-6 }
sensor.seed = { dist = "integer", low = 1, high = 1000000000 }
"""
RUNS = 2 * 2 * 4


def read_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    wall = rows[0].index("wall_time_s")
    # runs.csv is append-only: rows in the order the runs finished; compare them by run index.
    rows[1:] = sorted(rows[1:], key=lambda r: int(r[0]))
    return [r[:wall] + r[wall + 1:] for r in rows]


def without_wall_times(summary_path):
    def strip(obj):
        if isinstance(obj, dict):
            return {k: strip(v) for k, v in obj.items() if v != "wall_time_s" and k != "wall_time_s"}
        if isinstance(obj, list):
            return [strip(v) for v in obj if not (isinstance(v, dict) and v.get("metric") == "wall_time_s")]
        return obj
    return strip(json.loads(summary_path.read_text()))


@pytest.fixture(scope="module")
def spec_and_cli_out(tmp_path_factory, cli):
    d = tmp_path_factory.mktemp("sweep")
    spec = d / "spec.toml"
    spec.write_text(SPEC)
    p = cli("sweep", spec, "--jobs", "2", "--quiet", "--out", d / "cli")
    assert p.returncode == 0, p.stderr
    rows = read_rows(d / "cli" / "runs.csv")
    assert len(rows) == RUNS + 1
    return spec, d / "cli"


def assert_same_as_cli(out, cli_out):
    assert read_rows(out / "runs.csv") == read_rows(cli_out / "runs.csv")
    assert without_wall_times(out / "summary.json") == without_wall_times(cli_out / "summary.json")


def test_local_threads_equal_cli(tmp_path, spec_and_cli_out):
    spec, cli_out = spec_and_cli_out
    seen = []
    r = ehagp.sweep(spec, jobs=2, out=tmp_path / "py", progress=lambda done, total, t: seen.append((done, total)))
    assert_same_as_cli(tmp_path / "py", cli_out)
    assert r.ran == RUNS and len(r.rows) == RUNS
    assert seen and seen[-1] == (RUNS, RUNS)
    assert "runs" not in vars(r)  # made when first read: a caller of the files or .rows only does not pay for it
    runs = r.runs
    assert list(runs["index"]) == list(range(RUNS))
    assert float(runs["rms_error_m"][0]) > 0


def test_dask_local_cluster_equals_cli_and_resumes(tmp_path, spec_and_cli_out):
    distributed = pytest.importorskip("distributed")
    spec, cli_out = spec_and_cli_out
    # Half the runs already done (as an interrupted sweep leaves them): the cluster runs the rest.
    resumed = tmp_path / "dask"
    resumed.mkdir()
    lines = (cli_out / "runs.csv").read_text().splitlines(keepends=True)
    (resumed / "runs.csv").write_text("".join(lines[:1 + RUNS // 2]))
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        progress = []
        r = ehagp.sweep(spec, client=client, out=resumed, progress=lambda d, t, e: progress.append(d))
        assert r.resumed == RUNS // 2 and r.ran == RUNS - RUNS // 2
        assert progress[-1] == RUNS - RUNS // 2
        assert_same_as_cli(resumed, cli_out)
        fresh = tmp_path / "dask-fresh"
        r = ehagp.sweep(spec, client=client, out=fresh)
        assert r.ran == RUNS
        assert_same_as_cli(fresh, cli_out)
        again = ehagp.sweep(spec, client=client, out=fresh)
        assert again.ran == 0 and again.resumed == RUNS


def test_bad_spec_is_the_cli_message(tmp_path, cli):
    bad = tmp_path / "bad.toml"
    bad.write_text(SPEC.replace('dist = "uniform", low = 0.8', 'dist = "gauss", low = 0.8'))
    p = cli("sweep", bad, "--out", tmp_path / "o")
    assert p.returncode == 2
    with pytest.raises(ValueError) as e:
        ehagp.sweep(bad, out=tmp_path / "o2")
    assert str(e.value) in p.stderr
    shutil.rmtree(tmp_path / "o2", ignore_errors=True)


def test_dask_batches_the_runs_and_streams_rows_in_the_plans_order(tmp_path, spec_and_cli_out):
    """Issue 25 item 2: tasks hold several runs (their sizes: test_dask_sweep.py), and runs.csv grows in the
    plan's order while the sweep runs (each progress call sees a prefix of it). The cluster runs under
    ehagp.dask_throughput_settings(), which reach its workers and change nothing of the files."""
    distributed = pytest.importorskip("distributed")
    dask = pytest.importorskip("dask")

    spec, cli_out = spec_and_cli_out
    out = tmp_path / "batched"
    seen = []

    def progress(done, total, elapsed):
        with open(out / "runs.csv", newline="") as f:
            indices = [int(r[0]) for r in list(csv.reader(f))[1:]]
        seen.append((done, indices))

    settings = ehagp.dask_throughput_settings()
    assert settings["distributed.worker.profile.enabled"] is False
    with dask.config.set(settings), distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        on_workers = client.run(lambda: {k: dask.config.get(k) for k in settings})
        assert list(on_workers.values()) == [settings, settings]
        r = ehagp.sweep(spec, client=client, out=out, progress=progress)
        # Dask records the code that submits each task for its dashboard (inspect.getsource: 25-35 ms on a process's
        # first task); for ehagp's own submit it records none (_dask_sweep.NO_SUBMITTING_CODE).
        codes = client.run_on_scheduler(lambda dask_scheduler: [sorted(c.code) for c in dask_scheduler.computations])
        assert codes and all(c == ["<Code not available>"] for c in codes), codes
    assert r.ran == RUNS
    assert_same_as_cli(out, cli_out)
    steps = [b[0] - a[0] for a, b in zip([(0, [])] + seen, seen)]
    assert sum(steps) == RUNS and max(steps) > 1, steps  # some task ran more than one run
    assert len(seen) < RUNS
    for _, indices in seen:
        assert indices == list(range(len(indices))), indices  # a prefix of the plan, in order



def pack(rows):
    """The packed form of run_batch and record_batch written from its description (python/src/packed_rows.hpp):
    per row its field count, per field its byte length and its bytes, counts and lengths little-endian uint32."""
    out = bytearray()
    for row in rows:
        out += struct.pack("<I", len(row))
        for field in row:
            data = field.encode()
            out += struct.pack("<I", len(data)) + data
    return bytes(out)


def unpack(packed):
    rows, at = [], 0
    while at < len(packed):
        (fields,), at = struct.unpack_from("<I", packed, at), at + 4
        row = []
        for _ in range(fields):
            (length,), at = struct.unpack_from("<I", packed, at), at + 4
            row.append(packed[at:at + length].decode())
            at += length
        rows.append(row)
    return rows


def small_plan(spec):
    text = spec.read_bytes()
    return ehagp._ehagp.SweepPlan(text, str(spec), str(spec.parent), [], "1/1")


def test_run_batch_packs_the_cli_rows(spec_and_cli_out):
    """A Dask task's rows travel as one bytes object; decoded by the description, they are the CLI's rows."""
    spec, cli_out = spec_and_cli_out
    plan = small_plan(spec)
    packed = plan.run_batch(array.array("Q", [3, 0, 7]))  # any sequence of positions, in that order
    assert isinstance(packed, bytes)
    with open(cli_out / "runs.csv", newline="") as f:
        by_index = {int(r[0]): r for r in list(csv.reader(f))[1:]}
    wall = plan.header.index("wall_time_s")
    got = unpack(packed)
    assert [r[:wall] + r[wall + 1:] for r in got] == [by_index[k][:wall] + by_index[k][wall + 1:] for k in (3, 0, 7)]


def test_record_batch_writes_each_packed_field_as_it_is(tmp_path, spec_and_cli_out):
    spec, _ = spec_and_cli_out
    plan = small_plan(spec)
    width = len(plan.header)
    odd = ["a,b", 'say "x"', "two\nlines", "", "µ-Δ ✓"]
    rows = [[str(k)] + odd + ["f%d" % j for j in range(width - 1 - len(odd))] for k in (5, 2)]
    journal = ehagp._ehagp.SweepJournal(plan, str(tmp_path / "j"))
    assert journal.record_batch(pack(rows)) == 2
    del journal  # releases the folder's lock
    with open(tmp_path / "j" / "runs.csv", newline="") as f:
        assert list(csv.reader(f))[1:] == rows  # in the order recorded, every byte of every field


def test_record_batch_refuses_bytes_that_end_early_and_records_nothing(tmp_path, spec_and_cli_out):
    spec, _ = spec_and_cli_out
    plan = small_plan(spec)
    good = pack([["0"] + ["x"] * (len(plan.header) - 1)])
    journal = ehagp._ehagp.SweepJournal(plan, str(tmp_path / "j"))
    last = f"field {len(plan.header) - 1} of row 0 runs past"
    for cut, where in ((len(good) + 2, "row 1 (its field count)"), (len(good) - 1, last)):
        with pytest.raises(ValueError, match=re.escape(where)) as e:
            journal.record_batch((good + good)[:cut])
        assert "SweepPlan.run_batch's bytes unchanged" in str(e.value)
    with pytest.raises(ValueError, match=re.escape("row 0 (its field length)")):
        journal.record_batch(struct.pack("<I", 2))
    del journal
    assert (tmp_path / "j" / "runs.csv").read_text().count("\n") == 1  # the header only: nothing recorded

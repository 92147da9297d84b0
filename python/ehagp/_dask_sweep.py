"""ehagp.sweep(spec, client=...) on a Dask cluster: the runs of the plan in batches, one task per batch.

Every worker rebuilds the same plan from the spec's text (cached per process),
so run k has the same scenario and seed as in `ehagp sweep`. A task runs a
contiguous batch of the pending runs and returns their rows and its run time.
The first batches, sent before any time is known, are sized from the plan:
1/FIRST_SHARE of a worker thread's share of the pending runs (2 000 runs on
two threads: 31 each; 64 runs: one), so that a large plan does not start
with a round trip per run; from the measured time per run the next ones hold
about TASK_SECONDS of work (a run of 10 ms goes in batches of ~100, a run of a
minute alone), but at most half a worker thread's share of what is left
(guided self-scheduling: the batches shrink as the plan ends, so that no worker
idles while another finishes a long one) and at least TAIL_SECONDS of work (the
last batches end at most that far apart, and the tail is not a round trip per
run or two). 2 000 runs of 1 ms on two threads went in 52 tasks (a quarter of
the share, no least size: the last 15 of 1 to 5 runs) and now go in about 20,
with a third less of the driver's CPU (docs/benchmarks.md, round four).
A worker runs a whole batch in one call into C++ (SweepPlan.run_batch: one thread handoff per batch), whose
rows come back packed in one bytes object (not 31 str a row to make, pickle and unpickle), recorded by
SweepJournal.record_batch.
At most three batches per worker thread are in flight (one running, two queued,
so a slow round trip to the driver leaves no worker idle), so a long plan does
not sit in the scheduler; each result comes back with its completion
(as_completed with_results), not through a second round trip.
The driver appends the rows to OUT/runs.csv in the plan's order as the batches
arrive (an interruption records every row that arrived, in or out of order,
and a rerun skips them), and at the end writes runs.csv sorted and
summary.json, through the same C++ code as the CLI.
"""

from __future__ import annotations

import array
import functools
import math
import time

from . import _ehagp

TASK_SECONDS = 1.0  # the work of one task once the time per run is known: a round trip of 5-50 ms (a loaded machine) is 1-5 %
TAIL_SECONDS = 0.05  # the least work of a task once the time per run is known: a round trip costs 5-50 ms
SHARE_PARTS = 2  # a task once the time per run is known: at most 1/SHARE_PARTS of a thread's share of what is left
FIRST_SHARE = 32  # a first batch (no time per run known yet) is 1/32 of a thread's share of the plan
IN_FLIGHT_PER_THREAD = 3  # batches submitted ahead per worker thread: one running, two queued (a slow round trip hidden)

# Dask's own timers that a cluster runs on every process whatever it computes (ehagp.dask_throughput_settings()
# hands a copy to the user, who sets them before the cluster starts). An idle LocalCluster of 2 workers takes
# 0.16 CPU-seconds a second with Dask's defaults (a tenth of the two cores a sweep of short runs needs), 0.02 with
# these (docs/benchmarks.md, round six). Nothing of a sweep's result depends on them.
THROUGHPUT_SETTINGS = {
    "distributed.worker.profile.enabled": False,  # the statistical profiler: every thread's stack every 10 ms
    "distributed.admin.tick.interval": "1s",  # the event loop's watchdog, 20 ms: only its "blocked for" warning
    "distributed.worker.memory.monitor-interval": "1s",  # 100 ms: the memory limits are still enforced, each second
    "distributed.admin.system-monitor.interval": "5s",  # 500 ms: the dashboard's CPU and memory plots
}


# Dask's client records for its dashboard the source of the code that calls each submit: inspect.getsource of the
# first frame outside dask and distributed, here the submit() below, which tells a dashboard's reader nothing. It
# cost 25-35 ms before a process's first task could go (inspect resolved the paths of all ~1 000 modules once)
# and ~0.1 ms a task after it (docs/benchmarks.md, round eight). Matching every module, it records
# "<Code not available>" at once.
NO_SUBMITTING_CODE = {"distributed.diagnostics.computations.ignore-modules": [".*"]}


@functools.lru_cache(maxsize=8)
def _plan(key):
    text, source, base_dir, sets, shard = key
    return _ehagp.SweepPlan(text, source, base_dir, list(sets), shard)


def _run_batch(key, positions: array.array, keep_logs_dir: str) -> tuple[bytes, float]:
    """On a worker: the runs.csv rows of those runs of the plan, packed in one bytes object (one call into C++
    for the whole batch; an interruption keeps the rows finished before it), and the seconds they took."""
    plan = _plan(key)
    start = time.perf_counter()
    rows = plan.run_batch(positions, keep_logs_dir)
    return rows, time.perf_counter() - start


class _Batcher:
    """Cuts the pending positions into contiguous batches sized by the measured seconds per run."""

    def __init__(self, pending: list[int], threads: int):
        self.pending = pending
        self.next = 0
        self.threads = max(1, threads)
        self.runs_timed = 0
        self.seconds = 0.0

    def measured(self, runs: int, seconds: float) -> None:
        self.runs_timed += runs
        self.seconds += seconds

    def take(self) -> list[int]:
        left = len(self.pending) - self.next
        if left <= 0:
            return []
        if self.runs_timed == 0:
            size = max(1, len(self.pending) // (FIRST_SHARE * self.threads))
        else:
            per_run = max(self.seconds / self.runs_timed, 1e-6)
            share = math.ceil(left / (SHARE_PARTS * self.threads))
            size = max(1, math.floor(TAIL_SECONDS / per_run), min(math.floor(TASK_SECONDS / per_run), share))
        batch = self.pending[self.next:self.next + size]
        self.next += len(batch)
        return batch


def run_on_dask(key, plan, out_dir: str, client, keep_logs: bool, progress) -> dict:
    import dask
    from distributed import as_completed

    journal = _ehagp.SweepJournal(plan, out_dir)
    pending = list(journal.pending)
    logs_dir = out_dir if keep_logs else ""
    threads = sum(client.nthreads().values()) or 1
    batcher = _Batcher(pending, threads)
    start = time.monotonic()
    order = {}  # future -> its batch's number, in the plan's order
    arrived = {}  # batch number -> its packed rows, until every earlier batch has arrived
    written = 0  # batches recorded so far (all of 0 .. written - 1)
    done_runs = 0
    submitted = 0

    def submit():
        nonlocal submitted
        batch = batcher.take()
        if not batch:
            return None
        # The positions as one array: Dask walks a list's every element on both sides to look for futures in it.
        with dask.config.set(NO_SUBMITTING_CODE):
            future = client.submit(_run_batch, key, array.array("Q", batch), logs_dir, pure=False)
        order[future] = (submitted, len(batch))
        submitted += 1
        return future

    first = [f for f in (submit() for _ in range(IN_FLIGHT_PER_THREAD * threads)) if f is not None]
    stream = as_completed(first, with_results=True)  # each result fetched as its task ends, not by a result() call
    try:
        for future, (rows, seconds) in stream:
            number, size = order.pop(future)
            batcher.measured(size, seconds)
            arrived[number] = rows
            while written in arrived:
                journal.record_batch(arrived.pop(written))
                written += 1
            done_runs += size
            if progress is not None:
                progress(done_runs, len(pending), time.monotonic() - start)
            following = submit()
            if following is not None:
                stream.add(following)
    except BaseException:
        client.cancel(list(order))
        for number in sorted(arrived):  # rows that came back out of order are kept too; a rerun resumes
            journal.record_batch(arrived[number])
        raise
    report = journal.finish()
    report["ran"] = len(report["rows"]) - journal.resumed
    report["resumed"] = journal.resumed
    return report

"""ehagp.sweep(spec, client=...) on a Dask cluster: one task per run of the plan.

Every worker rebuilds the same plan from the spec's text (cached per process),
so run k has the same scenario and seed as in `ehagp sweep`; the driver appends
each finished row to OUT/runs.csv at once (an interruption keeps them, a rerun
skips them) and at the end writes runs.csv sorted and summary.json, through the
same C++ code as the CLI.
"""

from __future__ import annotations

import functools
import time

from . import _ehagp


@functools.lru_cache(maxsize=8)
def _plan(key):
    text, source, base_dir, sets, shard = key
    return _ehagp.SweepPlan(text, source, base_dir, list(sets), shard)


def _run_task(key, position: int, keep_logs_dir: str) -> list[str]:
    """On a worker: the runs.csv row of run `position` of the plan."""
    return _plan(key).run(position, keep_logs_dir)


def run_on_dask(key, plan, out_dir: str, client, keep_logs: bool, progress) -> dict:
    from distributed import as_completed

    journal = _ehagp.SweepJournal(plan, out_dir)
    pending = journal.pending
    logs_dir = out_dir if keep_logs else ""
    start = time.monotonic()
    futures = [client.submit(_run_task, key, k, logs_dir, pure=False) for k in pending]
    try:
        for done, future in enumerate(as_completed(futures), start=1):
            row = future.result()
            if row:
                journal.record(row)
            if progress is not None:
                progress(done, len(pending), time.monotonic() - start)
    except BaseException:
        client.cancel(futures)  # rows recorded so far stay in runs.csv; a rerun resumes
        raise
    report = journal.finish()
    report["ran"] = len(report["rows"]) - journal.resumed
    report["resumed"] = journal.resumed
    return report

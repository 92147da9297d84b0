"""The batch sizes of a Dask sweep (ehagp/_dask_sweep.py, _Batcher), without a cluster: the first batches, before
any time per run is known, from the plan's size; then TASK_SECONDS of work, at most half a thread's share of what
is left, at least TAIL_SECONDS of work and one run. The sweep on a LocalCluster against the CLI: test_sweep.py."""

import math

from ehagp import _dask_sweep


def take_all(b):
    batches = []
    while batch := b.take():
        batches.append(batch)
    return batches


def test_first_batches_are_a_share_of_the_plan():
    b = _dask_sweep._Batcher(list(range(2000)), threads=2)
    first = [b.take() for _ in range(6)]  # what run_on_dask submits before the first result
    assert first[0] == list(range(31)) and all(len(x) == 31 for x in first)  # 2000 // (32 * 2)
    assert sum(first, []) == list(range(6 * 31))  # contiguous, in the plan's order
    small = _dask_sweep._Batcher(list(range(64)), threads=2)
    assert small.take() == [0]  # 64 runs: one at a time until a time is known
    resumed = _dask_sweep._Batcher([5, 9, 11], threads=4)  # a resumed plan: only its pending positions
    assert take_all(resumed) == [[5], [9], [11]]


def test_then_task_seconds_of_work_capped_by_what_is_left():
    b = _dask_sweep._Batcher(list(range(1000)), threads=2)
    assert b.take() == list(range(15))  # 1000 // (32 * 2)
    b.measured(15, 0.015)  # 1 ms a run: TASK_SECONDS of it is more than half a thread's share of 985
    assert len(b.take()) == min(round(_dask_sweep.TASK_SECONDS / 0.001), math.ceil(985 / 4))
    rest = take_all(b)
    assert all(len(x) >= 1 for x in rest)
    assert sum(rest, []) == list(range(15 + min(1000, math.ceil(985 / 4)), 1000))  # every run once, in order
    slow = _dask_sweep._Batcher(list(range(1000)), threads=2)
    slow.take()
    slow.measured(15, 15 * 60.0)  # a minute a run: one at a time
    assert slow.take() == [15]


def test_the_tail_is_tail_seconds_of_work_a_task_not_a_run_or_two():
    """Guided self-scheduling: each batch half a thread's share of what is left, so they shrink as the plan ends, but
    none below TAIL_SECONDS of work (the last takes what remains). 2 000 runs of 1 ms on two threads: 6 first batches
    of 31, then 454, 340, 255, ... 60, then 50s (by hand: ceil(left / 4), at least 0.05 s / 1 ms)."""
    b = _dask_sweep._Batcher(list(range(2000)), threads=2)
    first = [b.take() for _ in range(6)]
    b.measured(31, 0.031)
    rest = take_all(b)
    sizes = [len(x) for x in rest]
    assert sizes[:3] == [454, 340, 255]
    least = round(_dask_sweep.TAIL_SECONDS / 0.001)
    assert least == 50 and all(n >= least for n in sizes[:-1]) and sizes[-1] <= least
    assert sizes == sorted(sizes, reverse=True)
    assert sum(first + rest, []) == list(range(2000))
    assert len(first + rest) <= 20  # 52 with a quarter of the share and no least size

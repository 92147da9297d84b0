"""SmcController stepped from Python against ehagp.simulate's plant gives the
trajectory of ehagp.run: the closed loop closed in Python, tick by tick."""

import math

import numpy as np
import pytest

import ehagp


def test_python_closed_loop_equals_run():
    s = ehagp.scenario("cobem2019-tuned", simulation__duration_s=2.0)
    ref = ehagp.run(s)
    tc = 1.0 / s.get("simulation.control_rate_hz")
    ticks = len(ref.t)
    controller = ehagp.SmcController(s)
    t = np.arange(ticks) * tc
    u = np.zeros(ticks)
    x = np.zeros(ticks)
    for k in range(ticks):
        if k > 0:
            # The plant from rest with the voltages applied so far, each held one period (open-loop replay).
            x[k] = ehagp.simulate(t[:k + 1], u[:k + 1], plant=s).x[-1]
        out = controller.step(t[k], x[k])  # no sensor noise in this scenario: y = x
        u[k] = out.u
    # Bit for bit: the same RK4 steps on the same grid, the same controller arithmetic.
    assert np.array_equal(t, ref.t)
    assert np.array_equal(x, ref.x)
    assert np.array_equal(u, ref.u)


def test_step_output_and_reset():
    c = ehagp.SmcController("cobem2019-tuned")
    first = [c.step(0.01 * k, 0.0).u for k in range(5)]
    out = c.step(0.05, 1e-4)
    assert len(out.x_hat) == 3 and out.sigma_d >= 0 and out.phi > 0
    assert c.gp_size > 0
    c.reset()
    assert c.gp_size == 0
    assert [c.step(0.01 * k, 0.0).u for k in range(5)] == first


def test_any_kind_steps_alone_and_a_bad_sample_closes_the_valve():
    """ehagp.Controller(s, kind=...) is the C++ make_controller: every rig kind steps; the oracle is refused;
    a non-finite y gives u = 0 V with flag 32 (kFlagBadSample) for every kind, and the next sample goes on."""
    s = ehagp.scenario("cobem2019-1khz-noisy")
    kinds = [k["name"] for k in ehagp.controller_kinds()]
    assert kinds == ehagp.controller_names()
    for k in ehagp.controller_kinds():
        if k["simulator_only"]:
            with pytest.raises(ValueError, match="oracle"):
                ehagp.Controller(s, kind=k["name"])
            continue
        c = ehagp.Controller(s, kind=k["name"])
        assert math.isfinite(c.step(0.0, 0.0).u)
        bad = c.step(0.001, float("nan"))
        assert bad.u == 0.0 and bad.flags & 32
        assert math.isfinite(c.step(0.002, 0.0).u)
    smc = ehagp.SmcController(s)
    assert smc.step(0.0, float("inf")).flags & 32

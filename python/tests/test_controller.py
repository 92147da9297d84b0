"""SmcController stepped from Python against ehagp.simulate's plant gives the
trajectory of ehagp.run: the closed loop closed in Python, tick by tick."""

import numpy as np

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

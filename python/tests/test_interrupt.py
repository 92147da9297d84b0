"""Long calls release the GIL and stop on Ctrl-C with KeyboardInterrupt."""

import signal
import subprocess
import threading
import time

import ehagp
from conftest import PYTHON

def interrupted(setup, call, after=""):
    """Runs `setup`, then `call` (minutes of work) in a child interpreter, sends it SIGINT
    0.3 s into the call, and returns its output once KeyboardInterrupt has ended the call
    and `after` has run; fails unless that took under 5 s."""
    code = f"""
import sys, time
import numpy as np
import ehagp
{setup}
print("ready", flush=True)
t0 = time.monotonic()
try:
    {call}
except KeyboardInterrupt:
    print(f"interrupted after {{time.monotonic() - t0:.2f}} s", flush=True)
    {after}
    sys.exit(3)
"""
    p = subprocess.Popen([PYTHON, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "ready"
        time.sleep(0.3)
        start = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=30)
    finally:
        p.kill()
    assert p.returncode == 3, out
    assert "interrupted after" in out
    assert time.monotonic() - start < 5.0
    return out


def test_ctrl_c_stops_a_long_run():
    interrupted('s = ehagp.scenario("cobem2019-tuned", simulation__duration_s=1e5)', "ehagp.run(s)")


def test_the_gil_is_released_during_a_run():
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.001)
    t = threading.Thread(target=count)
    t.start()
    try:
        ehagp.run(ehagp.scenario("cobem2019-tuned", simulation__duration_s=2000.0))
    finally:
        stop.set()
        t.join()
    assert len(ticks) > 3  # the other thread ran while the C++ loop did


def test_ctrl_c_stops_a_long_predict():
    out = interrupted("gp = ehagp.OnlineGp(1, 500, (0.1, 1.0, 0.3))\n"
                      "for x in np.linspace(0.0, 50.0, 500):\n"
                      "    gp.add([x], float(np.sin(x)))\n"
                      "X = np.linspace(0.0, 50.0, 2_000_000).reshape(-1, 1)",
                      "gp.predict(X)",
                      after="print(gp.predict([[1.0]])[0][0] == gp.predict([[1.0]])[0][0], flush=True)")
    assert out.splitlines()[-1] == "True"  # the GP is usable afterwards

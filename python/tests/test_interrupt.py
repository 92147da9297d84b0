"""Long calls release the GIL and stop on Ctrl-C with KeyboardInterrupt."""

import signal
import subprocess
import threading
import time

import ehagp
from conftest import PYTHON

LONG_RUN = """
import sys, time, ehagp
s = ehagp.scenario("cobem2019-tuned", simulation__duration_s=1e5)  # minutes of work
print("ready", flush=True)
t0 = time.monotonic()
try:
    ehagp.run(s)
except KeyboardInterrupt:
    print(f"interrupted after {time.monotonic() - t0:.2f} s", flush=True)
    sys.exit(3)
"""


def test_ctrl_c_stops_a_long_run():
    p = subprocess.Popen([PYTHON, "-c", LONG_RUN], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.3)
    start = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=30)
    assert p.returncode == 3, out
    assert "interrupted after" in out
    assert time.monotonic() - start < 5.0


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


LONG_PREDICT = """
import sys, time
import numpy as np
import ehagp
gp = ehagp.OnlineGp(1, 500, (0.1, 1.0, 0.3))
for x in np.linspace(0.0, 50.0, 500):
    gp.add([x], float(np.sin(x)))
X = np.linspace(0.0, 50.0, 2_000_000).reshape(-1, 1)  # minutes of work
print("ready", flush=True)
t0 = time.monotonic()
try:
    gp.predict(X)
except KeyboardInterrupt:
    print(f"interrupted after {time.monotonic() - t0:.2f} s", flush=True)
    print(gp.predict([[1.0]])[0][0] == gp.predict([[1.0]])[0][0], flush=True)  # usable afterwards
    sys.exit(3)
"""


def test_ctrl_c_stops_a_long_predict():
    p = subprocess.Popen([PYTHON, "-c", LONG_PREDICT], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "ready"
        time.sleep(0.5)
        start = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=30)
    finally:
        p.kill()
    assert p.returncode == 3, out
    assert out.splitlines()[-2:] == [out.splitlines()[-2], "True"] and "interrupted after" in out
    assert time.monotonic() - start < 5.0

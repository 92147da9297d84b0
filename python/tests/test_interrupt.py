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

"""OnlineGp shared by Python threads (issue 24 item 1): predict() releases the GIL, so
threads really run at once; every call on one GP is serialized in the binding.

Each scenario runs in a child interpreter, so a corruption that kills the process
fails the test instead of pytest. The oracle of every threaded prediction is the
same GP queried from one thread before the threads start."""

import subprocess
import textwrap

from conftest import PYTHON

PREAMBLE = """
import sys, threading
import numpy as np
import ehagp

def make_gp(pairs, window=60):
    gp = ehagp.OnlineGp(2, window, (0.2, 1.5, [0.7, 1.3]))
    rng = np.random.default_rng(3)
    X = rng.uniform(-2, 2, size=(pairs, 2))
    for x in X:
        assert gp.add(x, float(np.sin(x).sum())).startswith("added")
    return gp

def run_threads(targets):
    errors = []
    def guard(f):
        try:
            f()
        except BaseException as e:  # reported by the main thread
            errors.append(repr(e))
    threads = [threading.Thread(target=guard, args=(f,)) for f in targets]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return errors
"""

PREDICT_ONLY = PREAMBLE + """
gp = make_gp(60)
rng = np.random.default_rng(5)
queries = [rng.uniform(-2.5, 2.5, size=(200, 2)) for _ in range(4)]
expected = [gp.predict(q) for q in queries]
wrong = []
def predictor(j):
    def f():
        for k in range(150):
            i = (j + k) % len(queries)
            mean, std = gp.predict(queries[i])
            if not (np.array_equal(mean, expected[i][0]) and np.array_equal(std, expected[i][1])):
                wrong.append((j, k))
    return f
errors = run_threads([predictor(j) for j in range(4)])
print(f"errors={errors} wrong={len(wrong)} drift={gp.check_consistency():.3g}")
sys.exit(0 if not errors and not wrong and gp.check_consistency() < 1e-10 else 1)
"""

ADD_AND_PREDICT = PREAMBLE + """
gp = make_gp(20, window=40)
rng = np.random.default_rng(9)
X = rng.uniform(-2, 2, size=(500, 2))
q = rng.uniform(-2.5, 2.5, size=(400, 2))
bad, added, predicting = [], [], [2]
def adder():  # adds while the predictors run, at least 100 pairs
    while predicting[0] > 0 or len(added) < 100:
        x = X[len(added) % len(X)]
        r = gp.add(x, float(np.sin(x).sum()))
        if not r.startswith("added"):
            bad.append(r)
        added.append(x)
def predictor():
    try:
        for _ in range(200):
            mean, std = gp.predict(q)
            if not (np.isfinite(mean).all() and np.isfinite(std).all()):
                bad.append("non-finite prediction")
            gp.size, gp.diagnostics
    finally:
        predicting[0] -= 1
errors = run_threads([adder, predictor, predictor])
drift = gp.check_consistency()
# The oracle: the last 40 pairs added to a fresh GP from one thread.
fresh = ehagp.OnlineGp(2, 40, (0.2, 1.5, [0.7, 1.3]))
for x in added[-40:]:
    fresh.add(x, float(np.sin(x).sum()))
mean, std = gp.predict(q)
ref_mean, ref_std = fresh.predict(q)
close = np.allclose(mean, ref_mean, rtol=0, atol=1e-9) and np.allclose(std, ref_std, rtol=0, atol=1e-9)
print(f"errors={errors} bad={bad[:3]} added={len(added)} drift={drift:.3g} size={gp.size} close={close}")
sys.exit(0 if not errors and not bad and drift < 1e-9 and gp.size == 40 and close else 1)
"""


def run_child(code):
    return subprocess.run([PYTHON, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=300)


def test_concurrent_predicts_return_the_single_thread_values():
    p = run_child(PREDICT_ONLY)
    assert p.returncode == 0, (p.returncode, p.stdout, p.stderr[-2000:])


def test_add_and_predicts_from_three_threads_keep_the_gp_consistent():
    for _ in range(3):  # the corruption was not every time
        p = run_child(ADD_AND_PREDICT)
        assert p.returncode == 0, (p.returncode, p.stdout, p.stderr[-2000:])

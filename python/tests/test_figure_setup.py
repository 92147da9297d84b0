"""tools/figure_setup.py, the figure saver of every ehagp figure script (issue 24 item 11, issue 25 item 1):
round two's output rule on the Python side (a symbolic link is written through, never replaced; a FIFO or a
character device is written in place; a directory is refused with exit 2), no .partial left by SIGTERM, SIGHUP or
Ctrl-C in the middle of a save (exit 130), and the same bytes from the same figure."""
import json
import os
import pathlib
import shutil
import signal
import stat
import subprocess
import sys
import threading
import time

import pytest

TOOLS = pathlib.Path(__file__).resolve().parents[2] / "tools"
pytest.importorskip("matplotlib")

# A figure script in miniature: one line plot saved to argv[1]; with argv[2] = a signal name, the figure's drawing
# sends that signal to its own process, so it arrives in the middle of savefig, as a Ctrl-C or a kill would.
SCRIPT = f"""
import os, signal, sys
sys.path.insert(0, {str(TOOLS)!r})
import figure_setup
from figure_setup import figure, save
from matplotlib.artist import Artist

class Kill(Artist):
    def draw(self, renderer):
        os.kill(os.getpid(), getattr(signal, sys.argv[2]))

def main():
    fig = figure(3.0, 2.0, left=0.5, right=0.1, bottom=0.4, top=0.1)
    ax = fig.subplots()
    ax.plot([0, 1, 2], [0, 1, 4])
    if len(sys.argv) > 2:
        ax.add_artist(Kill())
    save(fig, sys.argv[1])
    return 0

figure_setup.run(main)
"""


def draw(tmp_path, out, interrupt=None, timeout=60):
    script = tmp_path / "draw.py"
    script.write_text(SCRIPT)
    args = [sys.executable, str(script), str(out)] + ([interrupt] if interrupt else [])
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout)


@pytest.mark.parametrize("suffix", [".png", ".pdf"])
def test_the_same_figure_gives_the_same_bytes(tmp_path, suffix):
    a, b = tmp_path / f"a{suffix}", tmp_path / f"b{suffix}"
    assert draw(tmp_path, a).returncode == 0
    assert draw(tmp_path, b).returncode == 0
    assert a.read_bytes() == b.read_bytes()
    assert a.read_bytes()[:4] == (b"\x89PNG" if suffix == ".png" else b"%PDF")


def test_a_symlink_is_written_through_not_replaced(tmp_path):
    target = tmp_path / "real.png"
    target.write_bytes(b"old")
    link = tmp_path / "link.png"
    link.symlink_to("real.png")
    r = draw(tmp_path, link)
    assert r.returncode == 0, r.stderr
    assert link.is_symlink() and os.readlink(link) == "real.png"
    assert target.read_bytes()[:4] == b"\x89PNG"
    assert not list(tmp_path.glob("*.partial"))


def test_a_dangling_symlink_creates_its_target(tmp_path):
    link = tmp_path / "link.png"
    link.symlink_to("sub_target.png")
    assert draw(tmp_path, link).returncode == 0
    assert link.is_symlink() and (tmp_path / "sub_target.png").read_bytes()[:4] == b"\x89PNG"


def test_a_fifo_receives_the_figure_and_stays_a_fifo(tmp_path):
    fifo = tmp_path / "f.png"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_bytes()))
    reader.start()
    r = draw(tmp_path, fifo)
    reader.join(30)
    assert r.returncode == 0, r.stderr
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert received and received[0][:4] == b"\x89PNG"
    assert not (tmp_path / "f.png.partial").exists()


def test_dev_null_is_written_not_replaced(tmp_path):
    r = draw(tmp_path, "/dev/null")
    assert r.returncode == 0, r.stderr
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_a_directory_is_refused_with_exit_2(tmp_path):
    out = tmp_path / "d.png"
    out.mkdir()
    r = draw(tmp_path, out)
    assert r.returncode == 2
    assert "is a directory" in r.stderr and "Traceback" not in r.stderr
    assert out.is_dir() and not list(out.iterdir())


@pytest.mark.parametrize("sig", ["SIGTERM", "SIGHUP", "SIGINT"])
@pytest.mark.parametrize("suffix", [".png", ".pdf"])
def test_a_signal_during_the_save_leaves_nothing_and_exits_130(tmp_path, sig, suffix):
    out = tmp_path / f"plot{suffix}"
    r = draw(tmp_path, out, interrupt=sig)
    assert r.returncode == 130, r.stderr
    assert "interrupted" in r.stderr and "Traceback" not in r.stderr
    assert not out.exists()
    assert not list(tmp_path.glob("*.partial")), list(tmp_path.iterdir())


def test_a_signal_keeps_the_previous_figure(tmp_path):
    out = tmp_path / "plot.pdf"
    out.write_bytes(b"previous")
    assert draw(tmp_path, out, interrupt="SIGTERM").returncode == 130
    assert out.read_bytes() == b"previous"


def test_the_scripts_import_no_pyplot():
    code = (f"import sys; sys.path.insert(0, {str(TOOLS)!r}); sys.argv = ['x']; "
            "import plot_figures, plot_runs, plot_identify, plot_tune; "
            "print('matplotlib.pyplot' in sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "False"


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))


PARALLEL = f"""
import os, signal, sys, time
sys.path.insert(0, {str(TOOLS)!r})
import figure_setup
from figure_setup import figure, save
from matplotlib.artist import Artist

class Slow(Artist):
    def draw(self, renderer):
        time.sleep(30)

def one(path, slow=False, status=0):
    fig = figure(3.0, 2.0, left=0.5, right=0.1, bottom=0.4, top=0.1)
    ax = fig.subplots()
    ax.plot([0, 1, 2], [0, 1, 4])
    if slow:
        ax.add_artist(Slow())
    save(fig, path)
    return status

def interrupt_me():
    time.sleep(2)  # the copy is inside its save by now
    os.kill(os.getpid(), signal.SIGTERM)
    time.sleep(30)

mode, a, b = sys.argv[1:4]
if mode == "both":
    figure_setup.run(figure_setup.in_parallel, lambda: one(a), lambda: one(b, status=2))
elif mode == "killed":
    figure_setup.run(figure_setup.in_parallel, lambda: one(a), lambda: os.kill(os.getpid(), signal.SIGKILL))
else:
    figure_setup.run(figure_setup.in_parallel, interrupt_me, lambda: one(b, slow=True))
"""


def parallel(tmp_path, mode):
    script = tmp_path / "parallel.py"
    script.write_text(PARALLEL)
    return subprocess.run([sys.executable, str(script), mode, str(tmp_path / "a.png"), str(tmp_path / "b.pdf")],
                          capture_output=True, text=True, timeout=60)


def test_in_parallel_draws_both_and_returns_the_larger_status(tmp_path):
    r = parallel(tmp_path, "both")
    assert r.returncode == 2, r.stderr
    assert (tmp_path / "a.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "b.pdf").read_bytes()[:4] == b"%PDF"


def test_a_copy_killed_by_a_signal_fails_the_drawing(tmp_path):
    r = parallel(tmp_path, "killed")
    assert r.returncode == 128 + signal.SIGKILL, r.stderr  # not 0: its figures are missing
    assert (tmp_path / "a.png").read_bytes()[:4] == b"\x89PNG"


def test_a_signal_to_the_parent_ends_the_copy_and_leaves_no_partial(tmp_path):
    start = time.monotonic()
    r = parallel(tmp_path, "interrupt")
    assert r.returncode == 130, r.stderr
    assert time.monotonic() - start < 25  # the copy did not sleep out its 30 s
    assert not (tmp_path / "b.pdf").exists()
    assert not list(tmp_path.glob("*.partial")), list(tmp_path.iterdir())


DEAL = f"""
import json, sys
sys.path.insert(0, {str(TOOLS)!r})
import figure_setup
jobs = [(1.8, "a"), (1.0, "b"), (2.8, "c"), (3.4, "d"), (1.8, "e"), (1.0, "f")]
print(json.dumps([figure_setup.deal(jobs, 2), figure_setup.deal(jobs[:1], 4)]))
"""


def test_deal_gives_each_share_about_the_same_weight():
    r = subprocess.run([sys.executable, "-c", DEAL], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    shares, alone = json.loads(r.stdout)
    weight = {"a": 1.8, "b": 1.0, "c": 2.8, "d": 3.4, "e": 1.8, "f": 1.0}
    assert sorted(sum(shares, [])) == sorted(weight)  # every job once
    totals = sorted(sum(weight[n] for n in share) for share in shares)
    assert totals == pytest.approx([5.6, 6.2])  # by hand: d, e, b | c, a, f; the best split of 11.8
    assert all(share == sorted(share) for share in shares)  # each share in the given order
    assert alone == [["a"]]  # no empty share


def one_processor():
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})


def test_figures_shared_among_processes_are_the_bytes_of_one_process(tmp_path, cli):
    """plot_figures.py deals the figures of two compare folders among one process per processor; on one processor
    one process draws them all. The same files, byte for byte, either way."""
    if len(os.sched_getaffinity(0)) < 2:
        pytest.skip("one processor: there is nothing to share")
    for name, seconds in (("a", 12), ("b", 9)):  # different figures in each folder
        r = cli("compare", "--scenario", "cobem2019-tuned", "--set", f"simulation.duration_s={seconds}", "--no-figures",
                "--out", tmp_path / name)
        assert r.returncode == 0, r.stderr
    drawn = {}
    for how, preexec in (("shared", None), ("alone", one_processor)):
        out = [tmp_path / how / name for name in ("a", "b")]
        for o in out:
            shutil.copytree(tmp_path / o.name, o)
        args = [sys.executable, str(TOOLS / "plot_figures.py"), *map(str, out)]
        r = subprocess.run(args, capture_output=True, text=True, timeout=300, preexec_fn=preexec)
        assert r.returncode == 0, r.stderr
        drawn[how] = {p.relative_to(tmp_path / how): p.read_bytes() for o in out for p in sorted(o.glob("fig*"))}
    assert len(drawn["alone"]) == 2 * 4
    assert drawn["shared"] == drawn["alone"]


def wait_fd_draw(folder, write=None, close_early=True):
    """plot_figures.py folder --wait-fd R, the read end R of a pipe: write (bytes, or None) then the write end closed;
    the CompletedProcess-like (returncode, stderr)."""
    r, w = os.pipe()
    p = subprocess.Popen([sys.executable, str(TOOLS / "plot_figures.py"), str(folder), "--wait-fd", str(r)],
                         pass_fds=(r,), stderr=subprocess.PIPE, text=True)
    os.close(r)
    time.sleep(1.0)  # the script is importing or waiting by now: it must not have read the folder yet
    early = sorted(p.name for p in folder.glob("fig*"))
    if write:
        os.write(w, write)
    os.close(w)
    _, err = p.communicate(timeout=300)
    return p.returncode, err, early


def test_a_script_told_to_wait_draws_the_same_bytes_once_told(tmp_path, cli):
    """ehagp starts plot_figures.py --wait-fd before its runs and writes a byte once they are done: nothing is read or
    drawn before it, and the figures are those of a plain start, byte for byte."""
    r = cli("compare", "--scenario", "cobem2019-tuned", "--set", "simulation.duration_s=4", "--no-figures",
            "--out", tmp_path / "plain")
    assert r.returncode == 0, r.stderr
    shutil.copytree(tmp_path / "plain", tmp_path / "waited")
    plain = subprocess.run([sys.executable, str(TOOLS / "plot_figures.py"), str(tmp_path / "plain")],
                           capture_output=True, text=True, timeout=300)
    assert plain.returncode == 0, plain.stderr
    code, err, early = wait_fd_draw(tmp_path / "waited", write=b"1")
    assert code == 0, err
    assert early == []
    drawn = {p.name: p.read_bytes() for p in sorted((tmp_path / "waited").glob("fig*"))}
    assert len(drawn) == 4
    assert drawn == {p.name: p.read_bytes() for p in sorted((tmp_path / "plain").glob("fig*"))}


def test_a_script_whose_wait_ends_without_the_byte_draws_nothing_and_says_nothing(tmp_path):
    """The runs failed or were stopped: ehagp closes the pipe unwritten. The folder holds no logs at all here, which a
    plain start reports with exit status 2: the waiting script never looks."""
    (tmp_path / "empty").mkdir()
    code, err, _ = wait_fd_draw(tmp_path / "empty", write=None)
    assert code == 0, err
    assert err == ""
    assert not list((tmp_path / "empty").iterdir())


def _when(pid, stage):
    """Whether the process pid has reached stage: "importing" once numpy's core is mapped (matplotlib imports it, after
    figure_setup's first lines), "waiting" once it sleeps reading a pipe (--wait-fd's)."""
    if stage == "importing":
        return "_multiarray_umath" in pathlib.Path(f"/proc/{pid}/maps").read_text()
    return pathlib.Path(f"/proc/{pid}/wchan").read_text().endswith("pipe_read")


@pytest.mark.parametrize("sig", ["SIGINT", "SIGTERM", "SIGHUP"])
@pytest.mark.parametrize("stage", ["importing", "waiting"])
def test_a_signal_before_it_is_told_to_draw_ends_it_at_once_and_silently(tmp_path, stage, sig):
    """ehagp starts the script before its runs: a Ctrl-C during them reaches the script as it imports matplotlib or
    waits, and ehagp says it was interrupted. The script exits 130 without a word (a KeyboardInterrupt raised inside
    an import came out as a traceback, or as matplotlib's RuntimeError) and draws nothing."""
    r, w = os.pipe()
    p = subprocess.Popen([sys.executable, str(TOOLS / "plot_figures.py"), str(tmp_path), "--wait-fd", str(r)],
                         pass_fds=(r,), stderr=subprocess.PIPE, text=True)
    os.close(r)
    try:
        deadline = time.monotonic() + 60.0
        while not _when(p.pid, stage):
            assert p.poll() is None and time.monotonic() < deadline, f"the script never reached {stage}"
            time.sleep(0.001)
        p.send_signal(getattr(signal, sig))
        _, err = p.communicate(timeout=300)
    finally:
        os.close(w)
    assert p.returncode == 130, err
    assert err == ""
    assert not list(tmp_path.iterdir())


def test_a_wait_fd_that_is_not_open_is_an_error_naming_it(tmp_path):
    r = subprocess.run([sys.executable, str(TOOLS / "plot_figures.py"), str(tmp_path), "--wait-fd", "97"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2
    assert "--wait-fd 97: Bad file descriptor" in r.stderr and "Traceback" not in r.stderr


UNSKIPPED = f"""
import runpy, sys
import matplotlib.figure, matplotlib.backends.backend_agg, matplotlib.lines  # every Artist class made as matplotlib makes it
sys.path.insert(0, {str(TOOLS)!r})
assert "Properties" in matplotlib.lines.Line2D.set.__doc__
sys.argv = [{str(TOOLS / "plot_figures.py")!r}, *sys.argv[1:]]
runpy.run_path(sys.argv[0], run_name="__main__")
"""


def test_figures_are_the_same_bytes_with_the_property_docs_matplotlib_would_make(tmp_path, cli):
    """figure_setup skips the docstrings and set() signatures matplotlib makes for its Artist classes on import; a
    process that imported matplotlib before it has them all, and draws the same bytes."""
    r = cli("compare", "--scenario", "cobem2019", "--set", "simulation.duration_s=5", "--no-figures",
            "--out", tmp_path / "skipped")  # the literal scenario: a diverged run's inset and title too
    assert r.returncode == 3, r.stderr  # ehagp's status for a diverged run (SMC+GP, at 3.66 s), its outputs written
    shutil.copytree(tmp_path / "skipped", tmp_path / "made")
    probe = subprocess.run([sys.executable, "-c", f"import sys; sys.path.insert(0, {str(TOOLS)!r}); import figure_setup, "
                            "matplotlib.lines; print(repr(matplotlib.lines.Line2D.set.__doc__))"],
                           capture_output=True, text=True, timeout=120)
    assert probe.returncode == 0 and "Properties" not in probe.stdout, probe.stdout + probe.stderr
    skipped = subprocess.run([sys.executable, str(TOOLS / "plot_figures.py"), str(tmp_path / "skipped")],
                             capture_output=True, text=True, timeout=300)
    made = subprocess.run([sys.executable, "-c", UNSKIPPED, str(tmp_path / "made")],
                          capture_output=True, text=True, timeout=300)
    assert skipped.returncode == 0, skipped.stderr
    assert made.returncode == 0, made.stderr
    figures = {p.name: p.read_bytes() for p in sorted((tmp_path / "skipped").glob("fig*"))}
    assert len(figures) == 4
    assert figures == {p.name: p.read_bytes() for p in sorted((tmp_path / "made").glob("fig*"))}


UNSETTLED = f"""
import runpy, sys
sys.path.insert(0, {str(TOOLS)!r})
import figure_setup
figure_setup.settle_axes = lambda fig: None  # every tick located and every label placed by matplotlib at each draw
sys.argv = [{str(TOOLS / "plot_figures.py")!r}, *sys.argv[1:]]
runpy.run_path(sys.argv[0], run_name="__main__")
"""


def test_settled_axes_draw_the_same_bytes(tmp_path, cli):
    """plot_figures.py fixes each axis's ticks in view and an empty label's place once (figure_setup.settle_axes):
    the PNGs and PDFs are those matplotlib draws locating and placing them itself, on the literal scenario (a diverged
    run's inset on a log axis, panels sharing t) and the tuned one."""
    for scenario, seconds, status in (("cobem2019", 5, 3), ("cobem2019-tuned", 4, 0)):
        r = cli("compare", "--scenario", scenario, "--set", f"simulation.duration_s={seconds}", "--no-figures",
                "--out", tmp_path / "settled" / scenario)
        assert r.returncode == status, r.stderr
    shutil.copytree(tmp_path / "settled", tmp_path / "unsettled")
    folders = {how: [str(tmp_path / how / s) for s in ("cobem2019", "cobem2019-tuned")] for how in ("settled", "unsettled")}
    settled = subprocess.run([sys.executable, str(TOOLS / "plot_figures.py"), *folders["settled"], "--pdf"],
                             capture_output=True, text=True, timeout=300)
    unsettled = subprocess.run([sys.executable, "-c", UNSETTLED, *folders["unsettled"], "--pdf"],
                               capture_output=True, text=True, timeout=300)
    assert settled.returncode == 0, settled.stderr
    assert unsettled.returncode == 0, unsettled.stderr
    drawn = {how: {p.relative_to(tmp_path / how): p.read_bytes() for p in sorted((tmp_path / how).glob("*/fig*"))}
             for how in ("settled", "unsettled")}
    assert len(drawn["settled"]) == 2 * 4 * 2
    assert drawn["settled"] == drawn["unsettled"]


def test_reused_figures_draw_the_same_bytes(tmp_path, cli):
    """A process drawing the figures of several compare folders draws each kind in turn on the axes of its previous
    figure of that layout, emptied (figure_setup.reused): the PNGs and PDFs are those of a process per folder, with
    the literal scenario's insets (two diverged runs) before and after the tuned scenario's figures."""
    for scenario, seconds, status in (("cobem2019", 5, 3), ("cobem2019-tuned", 4, 0)):
        r = cli("compare", "--scenario", scenario, "--set", f"simulation.duration_s={seconds}", "--no-figures",
                "--out", tmp_path / "new" / scenario)
        assert r.returncode == status, r.stderr
    drawn = {}
    for how, order in (("new", None), ("literal first", ("cobem2019", "cobem2019-tuned")),
                       ("tuned first", ("cobem2019-tuned", "cobem2019"))):
        if order:
            shutil.copytree(tmp_path / "new", tmp_path / how)
        for folders in ([[s] for s in ("cobem2019", "cobem2019-tuned")] if order is None else [order]):
            r = subprocess.run([sys.executable, str(TOOLS / "plot_figures.py"), *(str(tmp_path / how / s) for s in folders),
                                "--pdf"], capture_output=True, text=True, timeout=300, preexec_fn=one_processor)
            assert r.returncode == 0, r.stderr
        drawn[how] = {p.relative_to(tmp_path / how): p.read_bytes() for p in sorted((tmp_path / how).glob("*/fig*"))}
    assert len(drawn["new"]) == 2 * 4 * 2
    assert drawn["literal first"] == drawn["new"]
    assert drawn["tuned first"] == drawn["new"]

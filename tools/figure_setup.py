"""What the figure scripts ehagp runs (plot_figures.py, plot_runs.py, plot_tune.py, plot_identify.py) share:
matplotlib's Agg canvas through the object-oriented API (no pyplot, no GUI backend is imported), the paper's style,
fixed margins (no tight_layout search, so a figure's layout costs nothing and two runs write the same bytes), y-limits
that ignore a blow-up, the save under round two's output rule, and the exit status 130 on SIGINT, SIGTERM or SIGHUP.

Importing it without matplotlib prints how to install it and exits with status 3 (NO_MATPLOTLIB), which ehagp
reports as "figures skipped", so ehagp starts no separate probe.
"""
import functools
import gc
import os
import signal
import stat
import sys

NO_MATPLOTLIB = 3  # apps/ehagp/figure_script.hpp, kFigureScriptNoMatplotlib
BAD_OUTPUT = 2  # an output path that cannot be a figure file (a directory, a socket): ehagp's bad-input status
INTERRUPTED = 130  # ehagp's kExitInterrupted


def _interrupt(signum, _frame):
    raise KeyboardInterrupt(signal.Signals(signum).name)


# ehagp forwards Ctrl-C (SIGINT), SIGTERM and SIGHUP to the script: each unwinds through save(), which removes its
# .partial, and run() turns it into exit status 130.
for _sig in (signal.SIGTERM, signal.SIGHUP):
    signal.signal(_sig, _interrupt)


try:
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
except ImportError:
    print(f"{os.path.basename(sys.argv[0])}: matplotlib is missing: apt-get install python3-matplotlib",
          file=sys.stderr)
    sys.exit(NO_MATPLOTLIB)
except KeyboardInterrupt:  # while loading, before any figure (ehagp starts a script before its runs): nothing to say
    os._exit(INTERRUPTED)
import numpy as np  # noqa: E402
from png_file import png_bytes  # noqa: E402

DPI = 200

matplotlib.rcParams.update({"font.size": 8, "axes.labelsize": 8, "legend.fontsize": 7, "xtick.labelsize": 7,
                            "ytick.labelsize": 7, "lines.linewidth": 1.0, "axes.linewidth": 0.6,
                            "legend.framealpha": 0.85, "axes.formatter.limits": (-3, 4), "pdf.fonttype": 3})
# No timestamp and no version string in a PDF (nor in a PNG: png_file.py writes none): the same data, the same bytes.
METADATA = {"CreationDate": None, "Producer": None, "Creator": None}


class OutputError(Exception):
    """An output path that cannot receive a figure; the message names it and says what is allowed."""


def figure(width, height, left, right, bottom, top, hspace=None, wspace=None):
    """A Figure of width x height inches on an Agg canvas, its subplot grid placed by fixed margins in inches
    (left, right, bottom, top) and gaps hspace/wspace (fractions of a panel, as matplotlib's subplots_adjust)."""
    fig = Figure(figsize=(width, height), dpi=DPI)
    FigureCanvasAgg(fig)
    fig.subplots_adjust(left=left / width, right=1.0 - right / width, bottom=bottom / height,
                        top=1.0 - top / height, hspace=hspace, wspace=wspace)
    return fig


def set_ylim(ax, arrays, pad=0.06):
    """y-limits spanning the finite values of the given arrays, padded; nothing if there are none."""
    values = np.concatenate([a[np.isfinite(a)] for a in arrays]) if arrays else np.empty(0)
    if not values.size:
        return
    lo, hi = values.min(), values.max()
    span = hi - lo if hi > lo else max(abs(hi), 1e-12)
    ax.set_ylim(lo - pad * span, hi + pad * span)


def _through_proc(path):
    p = os.path.normpath(path)
    return p.startswith("/proc/") or p.startswith("/dev/fd/")


def output_target(path):
    """(target, atomic) for an output path, the rule of src/io/atomic_file.cpp: symbolic links are followed (at most
    40) and the file they lead to is written, never the link replaced; a missing or regular file is written as
    TARGET.partial and renamed over TARGET (atomic); a FIFO, a character device (/dev/null) or a path through /proc
    or /dev/fd is written in place; a directory, a socket, a block device or a loop of links is an OutputError."""
    p = str(path)
    for _ in range(40):
        if _through_proc(p):
            return str(path), False
        try:
            if not stat.S_ISLNK(os.lstat(p).st_mode):
                break
        except FileNotFoundError:
            break
        link = os.readlink(p)
        p = link if os.path.isabs(link) else os.path.join(os.path.dirname(p), link)
    try:
        mode = os.stat(p).st_mode
    except FileNotFoundError:
        if os.path.islink(p):
            raise OutputError(f"{path}: is a loop of symbolic links: the output must be a file name") from None
        return p, True
    if stat.S_ISREG(mode):
        return p, True
    if stat.S_ISFIFO(mode) or stat.S_ISCHR(mode):
        return p, False
    if stat.S_ISDIR(mode):
        raise OutputError(f"{path}: is a directory: the output must be a file name")
    raise OutputError(f"{path}: is a socket, block device or other special file: the output must be a regular file, "
                      "a FIFO or a character device such as /dev/null")


def _png(fig, dpi):
    """The figure drawn on its Agg canvas at dpi, as PNG bytes (png_file.py: what savefig's PNG holds, faster)."""
    kept = fig.dpi
    fig.dpi = dpi
    try:
        fig.canvas.draw()
        return png_bytes(fig.canvas.buffer_rgba(), dpi)
    finally:
        fig.dpi = kept


def save(fig, *paths, dpi=DPI):
    """Writes the figure to each path, its format from the suffix (.pdf, else PNG: /dev/null has none), by
    output_target's rule: a killed or interrupted run never leaves a half-written figure or a .partial behind."""
    for path in paths:
        pdf = str(path).lower().endswith(".pdf")
        target, atomic = output_target(path)
        if pdf:
            def write(f):
                fig.savefig(f, dpi=dpi, format="pdf", metadata=METADATA)
        else:
            data = _png(fig, dpi)

            def write(f):
                f.write(data)
        if not atomic:
            with open(target, "ab") as f:
                write(f)
            continue
        partial = f"{target}.partial"
        try:
            with open(partial, "wb") as f:
                write(f)
            os.replace(partial, target)
        except BaseException:
            try:
                os.remove(partial)
            except FileNotFoundError:
                pass
            raise


def _copy(work):
    """In a forked copy: work()'s exit status (130 on an interruption, 2 on an OutputError), never returning into
    the caller's code."""
    try:
        status = work()
    except KeyboardInterrupt:
        status = INTERRUPTED
    except OutputError as e:
        print(f"{os.path.basename(sys.argv[0]).removesuffix('.py')}: {e}", file=sys.stderr)
        status = BAD_OUTPUT
    except BaseException:  # noqa: B036  (the copy must never return into the caller's code)
        import traceback
        traceback.print_exc()
        status = 1
    sys.stderr.flush()
    os._exit(status or 0)


def in_parallel(first, *others):
    """first() here and each of others in a forked copy of this process (its imports and data already loaded: no
    second start of matplotlib), all at the same time; the largest of their exit statuses (None counts as 0). An
    interruption here (SIGINT, SIGTERM, SIGHUP) is passed on to the copies, which unwind their saves the same way,
    and they are waited for."""
    pids = []
    if others:
        gc.freeze()  # the objects loaded so far stay out of the copies' collections: no copy-on-write of their pages
    try:
        for work in others:
            pid = os.fork()
            if pid == 0:
                _copy(work)
            pids.append(pid)
        status = first() or 0
        while pids:
            code = os.waitstatus_to_exitcode(os.waitpid(pids[0], 0)[1])
            status = max(status, code if code >= 0 else 128 - code)  # killed by signal N: 128 + N, as a shell says
            pids.pop(0)
    except BaseException:
        for pid in pids:
            os.kill(pid, signal.SIGTERM)
        while pids:
            try:
                os.waitpid(pids[0], 0)
            except KeyboardInterrupt:  # a second signal: keep waiting, the copies are ending
                continue
            except ChildProcessError:
                pass
            pids.pop(0)
        raise
    return status


def processes():
    """How many processes draw a command's figures: one per processor this process may run on."""
    return len(os.sched_getaffinity(0))


def deal(jobs, count):
    """jobs, (weight, work) pairs, dealt into count lists of about equal total weight: the heaviest first, each to
    the lightest list so far (longest processing time first); a list keeps its jobs in the given order."""
    shares = [[] for _ in range(max(1, count))]
    totals = [0.0] * len(shares)
    for i in sorted(range(len(jobs)), key=lambda i: -jobs[i][0]):
        k = totals.index(min(totals))
        shares[k].append(i)
        totals[k] += jobs[i][0]
    return [[jobs[i][1] for i in sorted(share)] for share in shares if share]


@functools.cache
def warm():
    """Loads what the first drawing of a process loads (the font, the mathtext parser), once: forked copies then share
    it instead of each loading its own, and a script started before its data (wait_for_go) loads it meanwhile."""
    fig = figure(1.0, 1.0, left=0.2, right=0.1, bottom=0.2, top=0.1)
    ax = fig.subplots()
    ax.plot([0.0, 1.0], [0.0, 1.0], label=r"$\hat d$")
    ax.set_ylabel(r"d (m/s$^3$)")
    ax.legend()
    fig.canvas.draw()


def wait_for_go(fd):
    """Waits for one byte on the inherited file descriptor fd, which ehagp writes when the runs whose figures this
    script draws are done (it starts the script first, so that matplotlib loads while they compute): True on the byte,
    False when fd reaches its end without one (the runs failed or were stopped: nothing to draw)."""
    with os.fdopen(fd, "rb", buffering=0) as f:  # OSError for a descriptor this process does not have
        return f.read(1) != b""


def draw_shared(jobs):
    """Each job's work() (an exit status or None) on up to processes() processes: this one and forked copies, the
    jobs dealt by weight; the largest status. Every job runs even after one returns a non-zero status."""
    def share(works):
        return lambda: max([work() or 0 for work in works])
    shares = deal(jobs, min(processes(), len(jobs)))
    if len(shares) > 1:
        warm()
    return in_parallel(*[share(works) for works in shares]) if jobs else 0


def run(main, *args):
    """Exits with main(*args)'s status, an interruption (SIGINT, SIGTERM, SIGHUP) as exit status 130 and an OutputError
    as its message and status 2. Every figure is written and closed by then: the exit skips the interpreter's teardown
    of matplotlib's objects (20-40 ms)."""
    name = os.path.basename(sys.argv[0]).removesuffix(".py")
    try:
        status = main(*args)
    except KeyboardInterrupt:
        print(f"{name}: interrupted; no partial figure is left", file=sys.stderr)
        status = INTERRUPTED
    except OutputError as e:
        print(f"{name}: {e}", file=sys.stderr)
        status = BAD_OUTPUT
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status or 0)

"""ehagp: sliding-mode control of an electrohydraulic actuator with online
Gaussian-process compensation (Baumann, Lima, Bessa, COBEM 2019), as a library.

Units are SI throughout: s, m, V, m/s^3 for the disturbance d.

    >>> import ehagp
    >>> r = ehagp.run(ehagp.scenario("cobem2019-tuned"))
    >>> r.metrics["rms_error_m"], r.t.shape, r.u[:3]

The same computations as the `ehagp` command line (same messages, same
metrics.json values, same log.csv columns); long calls release the GIL and
stop on Ctrl-C with KeyboardInterrupt.
"""

from __future__ import annotations

import functools
import json
import math
import numbers
import os
import sys
import tomllib
import warnings

try:
    import numpy as np

    from . import _ehagp
except ImportError as e:  # another interpreter than the one the module is built for
    raise ImportError(
        f"ehagp cannot load here ({e}): its compiled part is built for Debian's /usr/bin/python3 and its NumPy; "
        f"this is {sys.executable} (Python {sys.version.split()[0]}). Run it with /usr/bin/python3, or install it "
        "into a venv made with `/usr/bin/python3 -m venv --system-site-packages VENV` (pip install "
        "--no-build-isolation . there; docs/python.md)") from e

__all__ = [
    "Scenario", "scenario", "scenario_names", "controller_names", "run", "compare", "simulate", "params",
    "RunResult", "Columns", "Controller", "controller_kinds", "DivergedError", "SmcController", "ControlOutput",
    "OnlineGp", "fit_gp", "FitWarning", "sweep", "SweepResult", "dask_throughput_settings",
    "log_columns", "RunWarning", "envelope",
]

ControlOutput = _ehagp.ControlOutput


def scenario_names() -> list[str]:
    """The built-in scenario names (ehagp run --scenario NAME)."""
    return _ehagp.builtin_scenario_names()


def controller_names() -> list[str]:
    """The controller kinds' names (controller_kinds() describes each)."""
    return _ehagp.controller_names()


def log_columns() -> list[str]:
    """The columns of a run's log (log.csv), in order: t, x, ..., flags."""
    return _ehagp.log_columns()


def _toml_value(value) -> str:
    """A Python value as the TOML text of `--set section.key=VALUE`."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {type(value).__name__} {value!r} as a TOML value "
                    "(allowed: bool, int, float, str, or a list of them)")


def _assignments(overrides: dict) -> list[str]:
    """{"gp.window": 30} or {"gp__window": 30} -> ["gp.window=30"]."""
    return [f"{key.replace('__', '.')}={_toml_value(value)}" for key, value in overrides.items()]


class Scenario:
    """A scenario: plant, simulation, sensor, trajectory and controller settings.

    Build one with ehagp.scenario(). A Scenario is not changed in place: .set("gp.window", 30)
    and .update(...) return a new one with the change (the keys of `ehagp config --dump`),
    validated at once; a bad value raises ValueError naming the field, as the CLI's --set does.
    """

    __slots__ = ("_core",)

    def __init__(self, core=None):
        self._core = core if core is not None else _ehagp.Scenario()

    @property
    def name(self) -> str:
        """The name written into metrics.json."""
        return self._core.name

    @property
    def controller(self) -> str:
        """The controller kind selected (controller_names())."""
        return self._core.controller

    def set(self, key: str, value) -> "Scenario":
        """A new scenario with one field changed, e.g. s.set("gp.window", 30); s itself is unchanged.
        ValueError (the CLI's message) if invalid."""
        return self.update({key: value})

    def update(self, overrides: dict | None = None, **kwargs) -> "Scenario":
        """A new scenario with several fields changed together (validated once); keys "gp.window"
        or gp__window=30; this one is unchanged. ValueError (the CLI's message) if invalid."""
        s = self.copy()
        s._core.apply(_assignments({**(overrides or {}), **kwargs}))
        return s

    def get(self, key: str):
        """The value of a field, e.g. get("gp.window") -> 10 (as TOML reads it)."""
        section, _, field = key.partition(".")
        table = tomllib.loads(self.to_toml())
        try:
            return table[section][field]
        except KeyError:
            raise KeyError(f"{key}: no such field (the keys of ehagp config --dump)") from None

    def with_controller(self, controller: str) -> "Scenario":
        """A copy with the controller kind selected (controller_names())."""
        s = self.copy()
        s._core.select_controller(controller)
        return s

    def to_toml(self) -> str:
        """The full scenario as TOML (ehagp config --dump); loads back to the same values."""
        return self._core.to_toml()

    def copy(self) -> "Scenario":
        return Scenario(self._core.copy())

    def __reduce__(self):
        return (_scenario_from_core, (self._core,))

    def __repr__(self) -> str:
        return f"Scenario({self.name!r}, controller={self.controller!r})"


def _scenario_from_core(core) -> Scenario:
    return Scenario(core)


def scenario(name_or_path: str | os.PathLike | Scenario = "cobem2019-tuned", overrides: dict | None = None,
             **kwargs) -> Scenario:
    """A built-in scenario by name (see scenario_names()) or a scenario file (TOML), with overrides.

    scenario("cobem2019-tuned", **{"gp.window": 30}) or scenario("cobem2019-tuned", gp__window=30).
    Raises ValueError with the CLI's message for an unknown name or an invalid value.
    """
    if isinstance(name_or_path, Scenario):
        s = name_or_path.copy()
    else:
        s = Scenario(_ehagp.resolve_scenario(os.fspath(name_or_path)))
    if overrides or kwargs:
        s = s.update(overrides, **kwargs)
    return s


def _as_scenario(s) -> Scenario:
    return s if isinstance(s, Scenario) else scenario(s)


class Columns(dict):
    """A dict of NumPy columns that also reads as attributes (r.t, r.u)."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self):  # the columns too, for dir() and tab completion
        return sorted(set(super().__dir__()) | {k for k in self if k.isidentifier()})

    def to_pandas(self):
        """The columns as a pandas DataFrame (needs pandas)."""
        import pandas as pd
        return pd.DataFrame({k: v for k, v in self.items() if isinstance(v, np.ndarray) and v.ndim == 1})


class RunWarning(UserWarning):
    """A run whose reference exceeds the actuator's envelope, or that completed inaccurate,
    chattering or saturated (the CLI's warning lines; docs/reliability.md)."""


class RunResult:
    """One closed-loop run: .metrics (the dict of metrics.json, SI units), .status
    (metrics["status"]: "completed", "completed, chatters", "diverged at t = 3.66 s", ...),
    .warnings (the lines the CLI prints for it) and every log.csv column as a NumPy array:
    r.t (s), r.x (m), r.u (V), r.d_hat (m/s^3), ... (ehagp.log_columns()); r.columns holds them all."""

    def __init__(self, scenario: Scenario, metrics: dict, columns: dict, warnings_: list[str] | None = None):
        self.scenario = scenario
        self.metrics = metrics
        self.status = metrics["status"]
        self.warnings = list(warnings_ or [])
        self.columns = Columns(columns)

    def __getattr__(self, name):
        columns = self.__dict__.get("columns", {})
        if name in columns:
            return columns[name]
        raise AttributeError(name)

    def __dir__(self):  # the log columns too, for dir() and tab completion
        return sorted(set(super().__dir__()) | set(self.columns))

    def __getitem__(self, name):
        return self.columns[name]

    def to_pandas(self):
        """The log as a pandas DataFrame."""
        return self.columns.to_pandas()

    def __repr__(self) -> str:
        m = self.metrics
        return (f"RunResult({m['scenario']!r}, {m['controller']!r}, ticks={m['ticks']}, "
                f"rms_error_m={m['rms_error_m']!r}, status={m['status']!r})")


def run(scenario: Scenario | str = "cobem2019-tuned", controller: str | None = None, **overrides) -> RunResult:
    """One closed-loop run (ehagp run): the scenario with `controller` (a kind of
    controller_names(): smc, smc-gp, smc-oracle, p-ff, pid-ff; None: the scenario's own)
    and optional overrides (gp__window=30).

    Returns a RunResult: .metrics as in metrics.json (errors in m, voltages in V,
    d in m/s^3, wall_time_s in s), and the log columns as NumPy arrays (one row per
    controller tick, t in s). A run that diverges is returned with
    metrics["diverged"] True and its rows up to there. Each warning line of the CLI
    (a reference outside the envelope, a flagged status) is also issued as a RunWarning.
    Releases the GIL; Ctrl-C stops it with KeyboardInterrupt. ValueError for an invalid scenario.
    """
    s = _as_scenario(scenario)
    if overrides:
        s = s.update(overrides)
    if controller is not None:
        s = s.with_controller(controller)
    text, columns, lines = _ehagp.run(s._core)
    for line in lines:
        warnings.warn(line, RunWarning, stacklevel=2)
    return RunResult(s, json.loads(text), columns, lines)


def compare(scenario: Scenario | str = "cobem2019-tuned", controllers=None, **overrides) -> dict[str, RunResult]:
    """The same scenario under each controller (ehagp compare): {controller: RunResult}; controllers=None
    runs compare's default (every kind that is not simulator-only), e.g. ("smc", "smc-gp", "smc-oracle")
    for the paper's comparison."""
    if controllers is None:
        controllers = [k["name"] for k in _ehagp.controller_kinds() if not k["simulator_only"]]
    base = _as_scenario(scenario)
    if overrides:
        base = base.update(overrides)
    return {c: run(base, c) for c in controllers}


def envelope(scenario: Scenario | str = "cobem2019-1khz-noisy", controllers=None, controller_configs=None,
             **overrides) -> list[dict]:
    """The envelope study (ehagp envelope, docs/envelope.md): cosines at 10 % and 50 % of A_max(f),
    0.03-10 Hz, and two smoothed steps, placed on the scenario's plant and amplifier, each run with every
    controller (controllers=None: every kind of controller_names()). controller_configs={kind: path or
    Scenario} runs that kind with the file's controller (e.g. `ehagp tune --references envelope`'s output)
    on the study's plant (its own [plant] is not used), as --controller-config KIND=FILE.

    Returns one dict per point and controller with envelope.csv's columns: point, kind, frequency_hz,
    fraction, amplitude_m, amplitude_max_m, duration_s, controller, status, rms_error_second_half_m,
    relative_error (that over A), rms_error_m, max_abs_u_V, tv_u_V_per_s, saturated_share,
    reference_envelope_ratio, kappa_coverage, steady_mean_kappa (SI units; the last two None for a law
    without a switching gain). The runs' flags are in status, not issued as RunWarnings."""
    base = _as_scenario(scenario)
    if overrides:
        base = base.update(overrides)
    kinds = list(controllers) if controllers is not None else controller_names()
    studies = {}
    for kind, tuned in (controller_configs or {}).items():
        studies[kind] = _ehagp.with_controller_of(base._core, _as_scenario(tuned)._core, kind)
        if kind not in kinds:
            kinds.append(kind)
    grids = {kind: _ehagp.envelope_points(core) for kind, core in studies.items()}  # the same plant: the same grid
    rows = []
    for i, (point, at_point) in enumerate(_ehagp.envelope_points(base._core)):
        for kind in kinds:
            core = grids[kind][i][1] if kind in grids else at_point
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RunWarning)
                m = run(_scenario_from_core(core), kind).metrics
            row = dict(point)
            row["controller"] = kind
            for name in ("status", "rms_error_second_half_m", "rms_error_m", "max_abs_u_V", "tv_u_V_per_s",
                         "saturated_share", "reference_envelope_ratio", "kappa_coverage", "steady_mean_kappa"):
                row[name] = m[name]
            steady = m["rms_error_second_half_m"]
            row["relative_error"] = steady / point["amplitude_m"] if steady is not None else None
            rows.append(row)
    return rows


class DivergedError(RuntimeError):
    """A replay crossed a [divergence] bound (where `ehagp simulate` exits 3). The message is
    the CLI's; .columns holds every row computed, the last one the step that crossed it."""

    def __init__(self, message: str, columns: "Columns"):
        super().__init__(message)
        self.columns = columns


def simulate(t, u, plant: Scenario | str = "cobem2019") -> Columns:
    """Open-loop replay (ehagp simulate): u (V) held from each t (s) to the next, through the
    plant of a scenario at its simulation.sim_rate_hz, from rest at t[0].

    Returns Columns t (s), x (m), xdot (m/s), xddot (m/s^2), u (V), PL (Pa), xv (m),
    one row per plant step, and sqrt_clamps (count). The CLI's checks of U.csv, before
    anything runs: ValueError for a non-finite t or u, or times that do not increase.
    DivergedError (with the rows, .columns) when the plant crosses a [divergence] bound.
    """
    d = _ehagp.simulate(_as_scenario(plant)._core, np.asarray(t, dtype=float), np.asarray(u, dtype=float))
    diverged = d.pop("diverged")
    columns = Columns(d)
    if diverged is not None:
        raise DivergedError(diverged, columns)
    return columns


def params(plant: Scenario | str = "cobem2019") -> dict:
    """The plant's derived numbers (ehagp params --json): a0 (1/s^3), a1 (1/s^2), a2 (1/s),
    omega_h_hz (Hz), b_at_rest_left / b_at_rest_right (m/(s^3 V)), zeta_h, and the envelope at the
    scenario's amplifier limit u_max_V (10 V when it sets none): v_max_extend / v_max_retract (m/s),
    a_max (m/s^2), A_max_<f>hz (m, the feasible cosine amplitude at f; docs/envelope.md)."""
    return _ehagp.derived_quantities(_as_scenario(plant)._core)


class Controller(_ehagp.Controller):
    """Any controller kind alone, as on a rig (controller_kinds(): smc, smc-gp, p-ff, pid-ff; the
    simulator-only smc-oracle is refused): step(t, y) with the time (s) and the measured position (m)
    returns a ControlOutput (u in V, x_hat, flags; the sliding-mode columns s, d_hat, sigma_d, kappa,
    phi are NaN for the servo loops); reset() starts again. kind=None: the scenario's.
    """

    def __init__(self, scenario: Scenario | str = "cobem2019-tuned", kind: str | None = None):
        super().__init__(_as_scenario(scenario)._core, kind or "")


def controller_kinds() -> list[dict]:
    """The controller-kind table: name, description, reads (the fields it reads), simulator_only."""
    return _ehagp.controller_kinds()


class SmcController(_ehagp.SmcController):
    """The controller of Algorithm 1 alone, as on a rig: step(t, y) with the time (s) and the
    measured position (m) returns a ControlOutput (u in V, x_hat, s, d_hat, sigma_d, kappa, phi,
    flags); reset() starts again. Built from a scenario's controller, trajectory and control rate.
    """

    def __init__(self, scenario: Scenario | str = "cobem2019-tuned", controller: str | None = None):
        s = _as_scenario(scenario)
        if controller is not None:
            s = s.with_controller(controller)
        super().__init__(s._core)


def _hyper_fields(hyper) -> tuple[float, float, list[float]]:
    if isinstance(hyper, dict):
        return float(hyper["noise_std"]), float(hyper["signal_std"]), _as_list(hyper["lengthscales"])
    noise, signal, lengthscales = hyper
    return float(noise), float(signal), _as_list(lengthscales)


def _as_list(v) -> list[float]:
    return [float(x) for x in np.atleast_1d(np.asarray(v, dtype=float))]


class OnlineGp(_ehagp.OnlineGp):
    """The sliding-window GP of the controller (eqs. 7a, 7b) on its own.

    OnlineGp(dim, window, hyper, policy="fifo", prior_mean=0.0): hyper is
    {"noise_std", "signal_std", "lengthscales"} or a tuple (sigma_eps, sigma_f, gamma),
    gamma one value or one per input; policy fifo | keep-first | least-informative.
    add(x, y) with x of shape (dim,) -> "added" | "added-with-jitter" | "rejected-ill-conditioned"
    | "rejected-full" (ValueError for another shape or a non-finite x or y); predict(X) with X of
    shape (n, dim) -> (mean, std) arrays, std the latent (noise-free) std. Exact in O(N^2)
    per pair. ValueError for invalid hyperparameters or policy. Threads may share one GP:
    its calls are serialized (predict runs without the GIL; a long one stops on Ctrl-C).
    """

    def __init__(self, dim: int, window: int, hyper=(0.6, 3.0, 50.0), policy: str = "fifo",
                 prior_mean: float = 0.0):
        noise, signal, lengthscales = _hyper_fields(hyper)
        super().__init__(dim, window, noise, signal, lengthscales, policy, float(prior_mean))


def _log_text(log) -> tuple[str, str]:
    """(log.csv text, name for messages) from a path or a RunResult."""
    if isinstance(log, RunResult):
        names = log_columns()
        cols = [log.columns[n] for n in names]
        lines = [",".join(names)]
        for row in zip(*cols):
            lines.append(",".join("" if isinstance(v, float) and not math.isfinite(v) else repr(v)
                                  for v in (x.item() for x in row)))
        return "\n".join(lines) + "\n", "run result"
    path = os.fspath(log)
    try:
        with open(path, "rb") as f:
            return f.read().decode("utf-8", "replace"), path
    except OSError as e:
        raise ValueError(f"{path}: cannot read the log: {e.strerror}") from None


class FitWarning(UserWarning):
    """fit_gp's warnings, the text of `ehagp fit-gp`'s: the fit explains little (noise_std >=
    signal_std), with the held-input advice when the labels follow u[k-1]."""


def _run_gp_prior(log) -> tuple[str, float] | None:
    """The run's gp.prior_mean and b_hat, as `ehagp fit-gp` takes them: from a RunResult's
    scenario, or from the config.toml beside a log.csv (None when there is none)."""
    if isinstance(log, RunResult):
        s = log.scenario
    else:
        config = os.path.join(os.path.dirname(os.fspath(log)), "config.toml")
        if not os.path.isfile(config):
            return None
        s = scenario(config)
    return s.get("gp.prior_mean"), SmcController(s).b_hat




def _progress_printer(progress, line):
    """progress as given (a callable of done, total, elapsed_s), or for True a printer of
    line(done, total, elapsed_s) on stderr, rewritten in place; None for False or None."""
    if callable(progress):
        return progress
    if not progress:
        return None

    def show(done, total, elapsed_s):
        end = "\n" if done >= total else ""
        sys.stderr.write("\r" + line(done, total, elapsed_s) + "\033[K" + end)
        sys.stderr.flush()
    return show


def fit_gp(log, features=("s",), scales=None, max_points: int = 1000, restarts: int = 5, seed: int = 1,
           ard: bool = True, screening_points: int = 300, prior_mean: str | None = None, b_hat: float | None = None,
           progress=None) -> dict:
    """GP hyperparameters by maximum marginal likelihood over the pairs a run trained on
    (ehagp fit-gp): log is a log.csv path or a RunResult. Features are scaled by 1/std
    (or `scales`), at most max_points pairs evenly spaced in time are used.

    prior_mean and b_hat default, as the CLI's, to the run's: a RunResult's scenario, or the
    config.toml beside the log (else "zero"); "held-input" fits the targets label + b_hat u[k-1].
    A fit that explains little warns (FitWarning, the CLI's text). progress: True prints a line
    after each search, a callable gets (done, total, elapsed_s). Returns noise_std, signal_std,
    lengthscales (in scaled units), feature_scales, log_marginal_likelihood, converged, and the
    prior_mean and b_hat used. Ctrl-C: KeyboardInterrupt at the end of the search under way.
    """
    run_prior = _run_gp_prior(log) if prior_mean is None or b_hat is None else None
    if prior_mean is None:
        prior_mean = run_prior[0] if run_prior else "zero"
    if b_hat is None:
        b_hat = run_prior[1] if run_prior else 0.0
    if prior_mean not in ("zero", "held-input"):
        raise ValueError(f"prior_mean {prior_mean!r}: allowed zero | held-input")
    held = prior_mean == "held-input"
    if held and not (math.isfinite(b_hat) and b_hat != 0.0):
        raise ValueError("prior_mean held-input needs the run's b_hat (finite, non-zero): b_hat=, a RunResult, "
                         "or a config.toml beside the log")
    text, source = _log_text(log)
    fit = _ehagp.fit_gp_log(text, source, list(features), [] if scales is None else [float(s) for s in scales],
                            max_points, float(b_hat) if held else 0.0, ard, restarts, seed, screening_points,
                            _progress_printer(progress, lambda done, total, elapsed_s:
                                              f"fit_gp: {done} of {total} searches done, {elapsed_s:.1f} s"))
    explains_little, advice = fit.pop("warnings")
    if explains_little:
        warnings.warn("fit_gp: " + explains_little + (f"; {advice}" if advice else ""), FitWarning, stacklevel=2)
    fit["prior_mean"] = prior_mean
    fit["b_hat"] = float(b_hat)
    return fit


class SweepResult:
    """A finished sweep: .runs (runs.csv as columns: a pandas DataFrame if pandas is installed,
    else a dict of NumPy arrays), .summary (summary.json as a dict), .summary_markdown, .out_dir,
    .header and .rows (the text cells of runs.csv). .runs is made when first read (a sweep whose caller reads
    only the files or .rows does not import pandas or parse 2 000 rows: 0.03 s, 0.35 s with the import)."""

    def __init__(self, report: dict, out_dir: str):
        self.out_dir = out_dir
        self.header = report["header"]
        self.rows = report["rows"]
        self.summary = json.loads(report["summary_json"])
        self.summary_markdown = report["summary_markdown"]
        self.ran = report.get("ran")
        self.resumed = report.get("resumed")

    @functools.cached_property
    def runs(self):
        return _runs_columns(self.header, self.rows)

    def __repr__(self) -> str:
        return f"SweepResult({self.out_dir!r}, runs={len(self.rows)})"


def _runs_columns(header, rows):
    columns = {}
    for j, name in enumerate(header):
        cells = [r[j] for r in rows]
        try:
            columns[name] = np.array([float(c) if c != "" else np.nan for c in cells], dtype=float)
        except ValueError:
            columns[name] = np.array(cells, dtype=object)
    for name in ("index", "seed", "sqrt_clamps", "gp_repairs", "saturations", "ticks"):
        if name in columns and not np.isnan(columns[name]).any():
            columns[name] = columns[name].astype(np.int64) if name != "seed" else np.array(
                [int(r[header.index("seed")]) for r in rows], dtype=np.uint64)
    try:
        import pandas as pd
    except ImportError:
        return columns
    return pd.DataFrame(columns)


def dask_throughput_settings() -> dict:
    """Dask configuration for sweeps of many short runs: `with dask.config.set(ehagp.dask_throughput_settings()):`
    around starting the cluster (a LocalCluster, or the workers' dask.config elsewhere). It slows Dask's own
    timers (the worker profiler off; the event loop watchdog, the memory monitor and the system monitor each
    second or five), which on 2 cores cost a tenth of the CPU a sweep of 1 ms runs has. The memory limits are
    still enforced. The sweep's files are the same with or without it."""
    from ._dask_sweep import THROUGHPUT_SETTINGS
    return dict(THROUGHPUT_SETTINGS)


def sweep(spec: str | os.PathLike, jobs: int = 0, client=None, out: str | os.PathLike | None = None,
          sets=(), shard: str = "1/1", keep_logs: bool = False, progress=None) -> SweepResult:
    """A parameter sweep or Monte Carlo study (ehagp sweep SPEC.toml): writes OUT/runs.csv and
    OUT/summary.json (OUT defaults to out/sweeps/<spec name>) and returns them as a SweepResult.

    client=None runs on `jobs` threads of this machine (0: every core). client=a
    dask.distributed Client runs each run as a task on that cluster: the same plan and
    per-run seeds, so the files equal the CLI's (wall times aside) whatever the worker count.
    Either way it resumes: runs already in OUT/runs.csv are skipped. sets: extra
    "section.key=value" for every run (--set); shard "K/N" (--shard). progress: True
    prints a progress line, a callable gets (done, total, elapsed_s).
    """
    path = os.fspath(spec)
    try:
        with open(path, "rb") as f:
            text = f.read()
    except OSError:
        raise ValueError(f"{path}: cannot open the file: it must be a readable TOML sweep spec") from None
    base_dir = os.path.abspath(os.path.dirname(path) or ".")
    key = (text, path, base_dir, tuple(sets), shard)
    plan = _ehagp.SweepPlan(text, path, base_dir, list(sets), shard)
    out_dir = os.fspath(out) if out is not None else os.path.join("out", "sweeps", plan.name)
    show = _progress_printer(progress, _ehagp.progress_line)
    if client is None:
        report = _ehagp.run_sweep(plan, out_dir, jobs, keep_logs, show)
    else:
        from ._dask_sweep import run_on_dask
        report = run_on_dask(key, plan, out_dir, client, keep_logs, show)
    return SweepResult(report, out_dir)

"""What another code's result means: a history of a benchmark problem's deflection (``benchmark``)
scored against the reference of both models (``python -m appendage score PROBLEM RESULT.csv``).

The result is a CSV file with the header ``t_s,deflection_m`` (lines starting with # are
comments): time in s and the deflection in m, of the tip for a beam and of the midpoint for a
tether, covering the problem's whole run [0, t_end] with at least ``MIN_SAMPLES`` samples per
period of the fastest mode the initial condition starts (its bare frequency, Eq. 8c / 36c). It is
interpolated onto the reference's times by a cubic spline, and compared with each model there:
the largest and the RMS (over time) difference relative to the model's peak, and, separately,
the envelope and phase errors (``envelope_phase``; not measurable, n/a, where the deflection
passes zero or peaks fewer than twice, as in soft-fast). A model agrees with the result if the
largest error is within the tolerance plus the reference's uncertainty. Anything the scorer
cannot read or trust is a ``ValueError`` of one line (exit code 2 on the command line).
"""

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline

from .benchmark import MODELS, Problem, load, problem
from .envelopes import modal_frequency, peak_envelope, phase_average
from .studies.switches import zero_crossings

COLUMNS = ("t_s", "deflection_m")
"""The result file's header."""

MIN_SAMPLES = 8
"""Fewest samples accepted per period of the fastest mode the initial condition starts: a cubic
spline through 8 samples a period errs by about (2π/8)⁴/384 = 1e-3 of that mode's amplitude."""

TOLERANCE = 0.01
"""The default tolerance: the largest error, relative to the peak, that passes."""

RESOLUTION = 0.1
"""The result's own interpolation error (estimated by ``interpolation_error``) must stay below this
fraction of the tolerance."""

SCALE = 10**2.5
"""A result whose peak deflection, or whose last time against t_end, is off by more than this
factor is refused as being in the wrong unit (a factor of 10³: mm or ms)."""


def read_result(path):
    """(t, u): the columns of the result file ``path`` as float arrays (s, m), checked for the
    header ``t_s,deflection_m``, numbers, finiteness and strictly increasing times."""
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as error:
        raise ValueError(f"cannot read the result file {path}: {error.strerror}") from None
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a text file (CSV expected)") from None
    rows = [(k + 1, line) for k, line in enumerate(lines)
            if line.strip() and not line.lstrip().startswith("#")]
    if not rows:
        raise ValueError(f"{path}: no header; the first line must be {','.join(COLUMNS)}")
    header = [name.strip() for name in rows[0][1].split(",")]
    if header != list(COLUMNS):
        raise ValueError(f"{path}: the columns must be {','.join(COLUMNS)} (time in s, deflection "
                         f"in m), got {','.join(header)}")
    values = []
    for number, line in rows[1:]:
        fields = line.split(",")
        try:
            if len(fields) != 2:
                raise ValueError
            values.append([float(x) for x in fields])
        except ValueError:
            raise ValueError(f"{path}, line {number}: expected two numbers, got "
                             f"{line.strip()!r}") from None
    return check_result(np.array(values).reshape(-1, 2).T, where=str(path))


def check_result(columns, where="result"):
    """(t, u) as float arrays from ``columns`` (two sequences), or a ValueError: at least 3 rows,
    all finite, t strictly increasing."""
    try:
        t, u = (np.asarray(c, dtype=float) for c in columns)
    except (TypeError, ValueError):
        raise ValueError(f"{where}: expected two columns of numbers, t (s) and u (m)") from None
    if t.ndim != 1 or t.shape != u.shape or t.size < 3:
        raise ValueError(f"{where}: expected two columns of one length, at least 3 rows")
    for name, x in zip(COLUMNS, (t, u), strict=True):
        bad = np.nonzero(~np.isfinite(x))[0]
        if bad.size:
            raise ValueError(f"{where}: {name} is not a finite number in data row {bad[0] + 1} "
                             f"({x[bad[0]]})")
    step = np.nonzero(np.diff(t) <= 0)[0]
    if step.size:
        k = step[0]
        raise ValueError(f"{where}: t_s must increase strictly, but data row {k + 2} "
                         f"({t[k + 1]:g} s) follows {t[k]:g} s")
    return t, u


def _phase(case, t, mode):
    """The phase ∫ω dt (rad) of ``mode`` of ``case`` (a paper-model case: the bare frequency) at
    the times ``t`` (trapezoid rule)."""
    omega = modal_frequency(case, t, mode)[mode - 1]
    return np.concatenate([[0.0], np.cumsum((omega[1:] + omega[:-1]) / 2 * np.diff(t))])


def interpolation_error(t, u):
    """The error of a cubic spline through the result (``t``, ``u``) between its samples, relative
    to its peak, estimated from a spline through every other sample, at the others: that one errs
    about 2⁴ times more (the spline is of fourth order), so a sixteenth of its largest
    difference. Dimensionless."""
    halved = CubicSpline(t[::2], u[::2])(t[1::2]) - u[1::2]
    return float(np.abs(halved).max() / 16 / np.abs(u).max())


def check_span(p, ref, t, u, tolerance, where="result"):
    """Raise a ValueError unless the result (``t``, ``u``) is in s and m, covers [0, t_end] of
    problem ``p`` and resolves its oscillation: ``MIN_SAMPLES`` per period of the fastest mode the
    initial condition starts, and an ``interpolation_error`` below ``RESOLUTION`` × ``tolerance``.
    Returns the interpolation error."""
    case = p.case()
    t_end = case.t_end
    peak, expected = float(np.abs(u).max()), ref.peak("full")
    if not 1 / SCALE < peak / expected < SCALE:
        raise ValueError(f"{where}: deflection_m peaks at {peak:.3g}, {peak / expected:.2g} times "
                         f"the reference's {expected:.3g} m: is it in metres?")
    if t[-1] > SCALE * t_end:
        raise ValueError(f"{where}: t_s ends at {t[-1]:.6g}, {t[-1] / t_end:.2g} times the "
                         f"problem's t_end = {t_end:.6g} s: is it in seconds?")
    slack = 1e-9 * t_end
    if t[0] > slack or t[-1] < t_end - slack:
        raise ValueError(f"{where}: t_s covers [{t[0]:.6g}, {t[-1]:.6g}] s; the problem "
                         f"{p.name} runs over [0, {t_end:.6g}] s")
    inside = (t >= -slack) & (t <= t_end + slack)
    times = np.clip(t[inside], 0.0, t_end)
    turns = np.diff(_phase(case, times, case.n)) / (2 * np.pi)
    k = int(np.argmax(turns))
    if turns[k] > 1 / MIN_SAMPLES:
        raise ValueError(f"{where}: the samples do not resolve the oscillation: near t = "
                         f"{times[k]:.4g} s they take {1 / turns[k]:.2g} per period of mode "
                         f"{case.n}; at least {MIN_SAMPLES} are needed")
    error = interpolation_error(t, u)
    if error > RESOLUTION * tolerance:
        raise ValueError(f"{where}: the samples do not resolve the oscillation: a spline through "
                         f"them errs by about {error:.2g} of the peak between samples, above "
                         f"{RESOLUTION:g} × the tolerance {tolerance:g}; sample more densely")
    return error


@dataclass(frozen=True)
class ModelScore:
    """The result against one model, relative to the model's peak: ``largest`` and ``rms``
    errors; ``envelope`` (the largest change of the envelope, a fraction) and ``phase`` (the
    largest phase error, rad of mode 1, either sign), both averaged over 2π of mode 1's phase
    first (NaN where not measurable, ``envelope_phase``); the reference's ``uncertainty``;
    ``agrees`` (largest within the tolerance plus the uncertainty)."""

    largest: float
    rms: float
    envelope: float
    phase: float
    uncertainty: float
    agrees: bool


@dataclass(frozen=True)
class Score:
    """A result scored: the ``problem`` (its name), ``tolerance``, the ``model`` it must agree
    with to pass, ``models`` {model: ModelScore}, ``separation`` (the largest difference of the two
    models relative to the full model's peak), the result's ``samples`` and its estimated
    ``interpolation`` error (relative to the peak), and ``passed``."""

    problem: str
    tolerance: float
    model: str
    models: dict
    separation: float
    samples: int
    interpolation: float
    passed: bool

    @property
    def agrees_with(self):
        """The models the result agrees with (within the tolerance and the uncertainty)."""
        return [m for m, s in self.models.items() if s.agrees]


def envelope_phase(t, theta, u, reference):
    """(envelope error, phase error) of ``u`` against ``reference`` on the times ``t`` (s), with
    ``theta`` mode 1's bare phase there (rad): the phase error is Θ at each zero of ``u``
    (``studies.switches.zero_crossings``) minus Θ at the nearest zero of the reference, the
    envelope error ln(e/e_ref) of the peak envelopes (``envelopes.peak_envelope``) at the
    reference's peaks; each averaged over 2π of Θ (``envelopes.phase_average``), and its largest
    absolute value returned (the envelope's as a fraction, expm1)."""
    zeros = [np.interp(zero_crossings(t, x), t, theta) for x in (u, reference)]
    if min(len(z) for z in zeros) < 2:
        return np.nan, np.nan
    k = np.clip(np.searchsorted(zeros[1], zeros[0]), 1, len(zeros[1]) - 1)
    nearer = np.where(np.abs(zeros[0] - zeros[1][k - 1]) < np.abs(zeros[0] - zeros[1][k]), k - 1, k)
    drift = zeros[0] - zeros[1][nearer]
    at, order = np.unique(zeros[1][nearer], return_index=True)
    phase = phase_average(at, -drift[order]) if len(at) > 1 else -drift[order]
    peaks = [peak_envelope(t, x) for x in (u, reference)]
    if min(len(p[0]) for p in peaks) < 2:
        return np.nan, float(np.abs(phase).max())
    ratio = np.interp(peaks[1][0], peaks[0][0], np.log(peaks[0][1])) - np.log(peaks[1][1])
    envelope = phase_average(np.interp(peaks[1][0], t, theta), ratio)
    return float(np.abs(np.expm1(envelope)).max()), float(np.abs(phase).max())


def score(name, result, tolerance=TOLERANCE, model="full"):
    """Score ``result`` on the problem ``name`` (a name or a ``Problem``): ``result`` is a CSV
    file (``read_result``) or a pair (t, u) of arrays (s, m). Returns a ``Score``; it passes if
    the result agrees with ``model`` ("full" or "paper") within ``tolerance`` (relative to the
    peak, plus the reference's uncertainty)."""
    p = name if isinstance(name, Problem) else problem(name)
    if model not in MODELS:
        raise ValueError(f"model must be one of {', '.join(MODELS)}, got {model!r}")
    if not (isinstance(tolerance, (int, float)) and np.isfinite(tolerance) and tolerance > 0):
        raise ValueError(f"tolerance must be a finite number > 0, got {tolerance!r}")
    if isinstance(result, (str, Path)):
        t, u, where = *read_result(result), str(result)
    else:
        (t, u), where = check_result(result), "result"
    ref = load(p.name)
    interpolation = check_span(p, ref, t, u, tolerance, where)
    value = CubicSpline(t, u)(ref.t)
    theta = _phase(p.case(), ref.t, 1)
    duration = ref.t[-1] - ref.t[0]
    models = {}
    for m in MODELS:
        peak, d = ref.peak(m), value - ref.u[m]
        rms = np.sqrt(np.sum((d[1:] ** 2 + d[:-1] ** 2) / 2 * np.diff(ref.t)) / duration)
        envelope, phase = envelope_phase(ref.t, theta, value, ref.u[m])
        largest, uncertainty = float(np.abs(d).max() / peak), ref.relative_uncertainty(m)
        models[m] = ModelScore(largest, float(rms / peak), envelope, phase, uncertainty,
                               largest <= tolerance + uncertainty)
    separation = float(np.abs(ref.u["full"] - ref.u["paper"]).max() / ref.peak("full"))
    return Score(p.name, float(tolerance), model, models, separation, len(t), interpolation,
                 models[model].agrees)


def _figure(x, digits=2):
    return "n/a" if not np.isfinite(x) else f"{x:.{digits}g}"


def report(s):
    """The text of a ``Score``: a table of both models and the verdict, one line each."""
    p = problem(s.problem)
    lines = [f"{s.problem}: {p.title} ({p.case().system.observed_point})",
             f"result: {s.samples} samples; its own interpolation error about "
             f"{_figure(s.interpolation)} of its peak",
             f"{'model':<6} {'largest':>9} {'RMS':>9} {'envelope':>9} {'phase rad':>9} "
             f"{'ref. unc.':>9}"]
    for m, x in s.models.items():
        lines.append(f"{m:<6} {_figure(x.largest):>9} {_figure(x.rms):>9} "
                     f"{_figure(x.envelope):>9} {_figure(x.phase):>9} "
                     f"{_figure(x.uncertainty, 1):>9}")
    agree = s.agrees_with
    if s.separation <= s.tolerance:
        lines.append(f"the two models differ by {_figure(s.separation)} of the peak here, "
                     f"within the tolerance {s.tolerance:.3g}: this problem cannot tell them apart")
    lines.append(("agrees with the " + " and the ".join(agree) + " model" if agree else
                  "agrees with neither model") + f" within the tolerance {s.tolerance:.3g} "
                 "(errors relative to each model's peak)")
    lines.append(f"{'PASS' if s.passed else 'FAIL'} against the {s.model} model")
    return "\n".join(lines) + "\n"

"""The accuracy study of each case page: how far apart the numerical, exact uncoupled (Bessel) and
asymptotic solutions of a ``Comparison`` are (the errors Figs. 2-5 show), and the cross-checks of
the tools behind them (the Magnus integrator against DOP853, scipy's Bessel functions against
mpmath's).

The largest difference over the run, max |Δu| / peak, is bounded by 2 under a pure phase drift,
whatever the drift: ``end_changes`` therefore also splits each difference, at the end of the run,
into the change of the final peak of the tip deflection (the design number) and the phase and
amplitude of mode 1 (each solution's mode 1 matched by the exact uncoupled solution through its
state: Eqs. 15, 21, 31, 41)."""

from dataclasses import dataclass

import numpy as np

from ..analytical import osculating_constants, uncoupled
from ..cases import Solution
from ..comparison import dop853_agreement, first_time_above
from ..display import markdown_table
from ..figures import number, percent
from ..schedules import SquareLinear

MEANING = {"asymptotic - Bessel": "large-argument approximation",
           "Bessel - numerical": "neglected coupling",
           "asymptotic - numerical": "both"}
"""What each difference of ``Comparison.errors`` measures."""


@dataclass(frozen=True)
class ErrorSummary:
    """One difference of a ``Comparison`` relative to the numerical peak, on ``t`` (s):
    ``relative`` (its abs value / peak at each time), ``max`` and ``t_max`` (s), and ``first``:
    {level: the first time (s) it exceeds level, or None}."""

    label: str
    t: np.ndarray
    relative: np.ndarray
    max: float
    t_max: float
    first: dict


def error_summary(comparison, levels=(0.01, 0.10)):
    """{label: ErrorSummary} for the three differences of ``comparison.errors()`` on its
    ``t_sampled`` grid, relative to ``comparison.peak``, with the first times above each of
    ``levels`` (fractions of the peak)."""
    t = comparison.t_sampled
    summary = {}
    for label, error in comparison.errors().items():
        relative = error / comparison.peak
        k = int(np.argmax(relative))
        summary[label] = ErrorSummary(
            label, t, relative, float(relative[k]), float(t[k]),
            {level: first_time_above(t, relative, level) for level in levels})
    return summary


def error_table(summary, figure, when, ends=None):
    """The case pages' table of ``summary`` (from ``error_summary`` with levels 1 % and 10 %):
    a row per difference with what it measures, its largest value and when, and when it first
    exceeds each level; ``figure`` is the paper's figure number the 'both' row names, ``when``
    formats a time (s) or None. With ``ends`` (from ``end_changes``), each row also gives the
    change of the final peak and mode 1's phase and amplitude at the end of the run."""
    rows = []
    for label, s in summary.items():
        meaning = MEANING[label] + (f" (the paper's Fig. {figure})" if label.startswith("asym")
                                    and label.endswith("numerical") else "")
        row = [label, meaning, f"{percent(s.max, 2)} (at {s.t_max:.0f} s)"]
        if ends is not None:
            e = ends[label]
            row += [percent(e.peak, 2), number(e.phase, 3), percent(e.amplitude, 2)]
        rows.append(row + [when(s.first[level]) for level in sorted(s.first)])
    end_columns = ["final peak of $\\lvert u\\rvert$: change", "mode 1 at the end: phase (rad)",
                   "mode 1 at the end: amplitude"] if ends is not None else []
    return markdown_table(["difference", "what it measures", "max $\\lvert\\Delta u\\rvert$ / peak",
                           *end_columns, "first > 1 %", "first > 10 %"], rows)


def final_peak(t, deflection):
    """The final peak of a deflection: max abs(u) over the samples since its last change of sign
    (the whole run if it never changes sign), in the units of ``deflection``; abs(u(t_end)) if u
    is still growing at the end. ``t`` (s) increasing, both 1-D of one length >= 2."""
    t, u = np.asarray(t, dtype=float), np.asarray(deflection, dtype=float)
    if t.ndim != 1 or t.size < 2 or u.shape != t.shape or not np.all(np.isfinite(u)) \
            or np.any(np.diff(t) <= 0):
        raise ValueError("t must increase strictly and deflection be finite, 1-D arrays of one "
                         f"length >= 2; got shapes {t.shape} and {u.shape}")
    changes = np.flatnonzero(np.sign(u[1:]) * np.sign(u[:-1]) < 0)
    start = changes[-1] + 1 if changes.size else 0
    return float(np.abs(u[start:]).max())


def mode1_offset(case, solution):
    """(phase, amplitude) of mode 1 of ``solution`` relative to the exact uncoupled solution of
    ``case`` through its initial state, at each time: the phase offset (rad) and the amplitude
    ratio minus 1 of the uncoupled solution through the state at each time. For the Bessel
    cases ``analytical.osculating_constants``; for the square-linear law, the constants of Eq. 31,
    f_1 = e^(s/2) A cos(w s + Ψ) with s = ln L² and w = (D_11 - 1/4)^(1/2) (Eq. 30), matched to
    (f_1, df_1/ds = (L²/c) ḟ_1)."""
    if not isinstance(solution, Solution):
        raise ValueError(f"solution must be an appendage Solution, got {solution!r}")
    if not isinstance(case.schedule, SquareLinear):
        phase, ratio = osculating_constants(case, solution, 1)
        return phase, ratio - 1.0
    law, (A, B) = case.schedule, case.system.matrices(1)
    D11 = case.system.stiffness(law.L0, 1)[0] * law.L0**4 / law.c**2 - (A[0, 0] + B[0, 0]) / 4
    w = np.sqrt(D11 - 0.25)  # D_11 of Eq. 24, a constant
    length = law.length(solution.t)
    s = np.log(length**2)
    f, dfds = solution.f[0], length**2 / law.c * solution.fdot[0]
    g, dgds = np.exp(-s / 2) * f, np.exp(-s / 2) * (dfds - f / 2)
    K = (g - 1j * dgds / w) * np.exp(-1j * w * s)  # A e^(iΨ), constant on Eq. 31
    return np.unwrap(np.angle(K / K[0])), np.abs(K / K[0]) - 1.0


@dataclass(frozen=True)
class EndChange:
    """One difference 'a - b' of a ``Comparison`` at the end of the run: ``peak``, the final peak
    of abs(u) of a relative to b's, minus 1 (``final_peak``); ``phase``, mode 1's phase of a minus
    b's (rad), and ``amplitude``, its amplitude ratio minus 1, at t_end (``mode1_offset``: these
    include the oscillation that the other modes force in mode 1)."""

    peak: float
    phase: float
    amplitude: float


def end_changes(comparison):
    """{label: EndChange} for the three differences of ``comparison.errors()``. The exact
    uncoupled solution is evaluated (scipy's Bessel functions) on the dense grid of the other
    two."""
    case, t = comparison.case, comparison.t
    solutions = {"numerical": comparison.numerical, "asymptotic": comparison.asymptotic,
                 "Bessel": uncoupled(case, t, form="bessel")}
    peaks = {k: final_peak(t, s.deflection) for k, s in solutions.items()}
    mode1 = {k: [v[-1] for v in mode1_offset(case, s)] for k, s in solutions.items()}
    result = {}
    for label in MEANING:
        a, b = label.split(" - ")
        result[label] = EndChange(peaks[a] / peaks[b] - 1.0, mode1[a][0] - mode1[b][0],
                                  (1.0 + mode1[a][1]) / (1.0 + mode1[b][1]) - 1.0)
    return result


@dataclass(frozen=True)
class CrossChecks:
    """The tools behind a ``Comparison``, each as a fraction of the numerical peak:
    ``integrators``, max |Magnus - DOP853| over [0, ``stop``] s (both at rtol 1e-10), and
    ``bessel_libraries``, max |scipy - mpmath| of the exact uncoupled deflection at ``times``."""

    integrators: float
    stop: float
    bessel_libraries: float
    times: np.ndarray


def cross_checks(comparison, stop=None, every=10):
    """``CrossChecks`` of ``comparison``: Magnus against DOP853 over [0, ``stop``] (default the
    whole run; the beams' DOP853 runs are costly, so their pages check the first seconds, where the
    frequencies are highest), and its scipy Bessel values against mpmath's at every ``every``-th
    time of ``t_sampled``."""
    case = comparison.case
    stop = case.t_end if stop is None else float(stop)
    times = comparison.t_sampled[::every]
    exact = uncoupled(case, times, form="bessel", library="mpmath").deflection
    libraries = np.abs(comparison.on(comparison.bessel, times) - exact).max() / comparison.peak
    return CrossChecks(dop853_agreement(case, stop=stop), stop, float(libraries), times)

"""The accuracy study of each case page: how far apart the numerical, exact uncoupled (Bessel) and
asymptotic solutions of a ``Comparison`` are (the errors Figs. 2-5 show), and the cross-checks of
the tools behind them (the Magnus integrator against DOP853, scipy's Bessel functions against
mpmath's)."""

from dataclasses import dataclass

import numpy as np

from ..analytical import uncoupled
from ..comparison import dop853_agreement, first_time_above
from ..display import markdown_table
from ..figures import percent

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


def error_table(summary, figure, when):
    """The case pages' table of ``summary`` (from ``error_summary`` with levels 1 % and 10 %):
    a row per difference with what it measures, its largest value and when, and when it first
    exceeds each level; ``figure`` is the paper's figure number the 'both' row names, ``when``
    formats a time (s) or None."""
    rows = []
    for label, s in summary.items():
        meaning = MEANING[label] + (f" (the paper's Fig. {figure})" if label.startswith("asym")
                                    and label.endswith("numerical") else "")
        rows.append([label, meaning, f"{percent(s.max, 2)} (at {s.t_max:.0f} s)",
                     *(when(s.first[level]) for level in sorted(s.first))])
    return markdown_table(["difference", "what it measures", "max $\\lvert\\Delta u\\rvert$ / peak",
                           "first > 1 %", "first > 10 %"], rows)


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

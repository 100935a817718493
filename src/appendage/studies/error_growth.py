"""How fast the errors of Figs. 2-5 grow with the length: the exponent p of a log-log fit of the
running maximum of each difference of a ``Comparison`` against L, |Δu|_max(t) ∝ L(t)^p.

An error of first order in the small parameter 1/z_i (the relative deployment rate over the
instantaneous frequency) on a deflection of amplitude L^(1/2) (Eqs. 16b, 22b) grows as
L^(1/2) / z_i: as L^(3/2) for the uniform law (z_i = β_i/L, Eq. 15) and as L^(5/2) for the
exponential one (z_i = β_ie (L_i/L)², Eq. 21).
"""

import numpy as np


def growth_exponents(comparison, times=None, lengths=None):
    """{difference: p} for each difference of ``comparison.errors()`` (on ``t_sampled``): the
    slope of log(running max of |Δu|) against log L by least squares, over the samples with t in
    the closed interval ``times`` (s) and L in ``lengths`` (m) (each (low, high), default all).
    The running maximum, not the error itself, so that the oscillation of |Δu| does not enter."""
    t = comparison.t_sampled
    L = comparison.case.schedule.length(t)
    keep = np.ones(t.shape, dtype=bool)
    for name, values, window in (("times", t, times), ("lengths", L, lengths)):
        if window is None:
            continue
        low, high = (float(v) for v in window)
        if not low < high:
            raise ValueError(f"{name} must be an interval (low, high) with low < high, got "
                             f"{window!r}")
        keep &= (values >= low) & (values <= high)
    growth = {}
    for label, error in comparison.errors().items():
        running = np.maximum.accumulate(np.asarray(error, dtype=float))[keep]
        if keep.sum() < 2 or not np.all(running > 0):
            raise ValueError(f"the window must hold at least two samples at which the running max "
                             f"of {label!r} is > 0")
        growth[label] = float(np.polyfit(np.log(L[keep]), np.log(running), 1)[0])
    return growth

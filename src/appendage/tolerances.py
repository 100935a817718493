"""Tolerances from error estimates, for the assertions of the pages and the tests.

A check at round-off level passes when the difference is below a bound on the round-off of the
computation, never below a multiple of what one machine measured: another CPU, BLAS kernel or
thread count rounds differently (the README's contributing section).
"""

import numpy as np

EPS = float(np.finfo(float).eps)


def roundoff(scale, operations=1, margin=10.0):
    """A bound on the round-off of a result built from terms of size ``scale``: ``margin`` ×
    ``operations`` × eps × ``scale``.

    A sum or dot product of k terms errs by at most γ_k Σ|terms| with γ_k = k u / (1 − k u) and
    u = eps / 2 (Higham, *Accuracy and Stability of Numerical Algorithms*, 2002, Eq. 3.5); so
    ``operations`` is the number of terms accumulated (or the length of the longest chain of
    operations), ``scale`` the size of the largest terms (not of the result, which may cancel to
    zero), and ``margin`` (10 by default) covers the constants the estimate leaves out. A real
    error in a formula is of the size of ``scale`` itself, far above the bound.
    """
    scale, operations, margin = float(scale), float(operations), float(margin)
    if not (np.isfinite(scale) and scale >= 0):
        raise ValueError(f"scale must be a finite number >= 0, got {scale!r}")
    if not (np.isfinite(operations) and operations >= 1):
        raise ValueError(f"operations must be a finite number >= 1, got {operations!r}")
    if not (np.isfinite(margin) and margin >= 1):
        raise ValueError(f"margin must be a finite number >= 1, got {margin!r}")
    return margin * operations * EPS * scale

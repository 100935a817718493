"""How far the large-argument forms of Eqs. 16, 22 and 42 may be trusted: the error of the leading
Hankel term, its bound from DLMF 10.17.14, and the warning ``uncoupled`` gives when a run leaves
the region where it is small.

Every real solution of Bessel's equation is C_1 J_ν(z) + C_2 Y_ν(z) = Re(K H_ν^(1)(z)) with
K = C_1 - i C_2, and the paper's asymptotic forms replace H_ν^(1)(z) by its leading term
(2/πz)^(1/2) exp(i(z - νπ/2 - π/4)) (DLMF 10.17.5). The error that replacement makes in any such
solution, relative to its local envelope abs(K) abs(H_ν^(1)(z)), is at most

    ε(ν, z) = abs(H_ν^(1)(z) - (2/πz)^(1/2) exp(i(z - νπ/2 - π/4))) / abs(H_ν^(1)(z)),

and equals it for the worst phase of K: ``large_argument_error``. It depends on ν and z only, so
one map in the (ν, z) plane covers every case. ε = 0 at ν = 1/2 (J_1/2 and Y_1/2 are elementary).
DLMF 10.17.14 (with ℓ = 1 and the variation of 1/t along the path from z to i∞, which is 1/z for
real z > 0) bounds the relative error of the leading term by
2 abs(a_1(ν)) / z · exp(abs(ν² - 1/4) / z), a_1(ν) = (4ν² - 1)/8: ``dlmf_bound``.
"""

import numpy as np
from scipy.optimize import brentq
from scipy.special import hankel1e

ASYMPTOTIC_TOLERANCE = 0.10
"""``uncoupled(form="asymptotic")`` warns when ε(ν_i, z_i) exceeds this during the run (10 %)."""

_Z_SEARCH = np.geomspace(1e-6, 1e9, 301)


class AsymptoticValidityWarning(UserWarning):
    """The Bessel argument of some mode fell below the threshold ``threshold_argument`` during the
    run: there the large-argument (asymptotic) form is off by more than ``ASYMPTOTIC_TOLERANCE``
    of the mode's envelope. The message says which mode, when, and by how much."""


def large_argument_error(nu, z):
    """ε(ν, z) of the module docstring (dimensionless, 0.01 = 1 % of the envelope): the largest
    relative error of the leading large-argument term in a solution of Bessel's equation of order
    ``nu`` at argument ``z`` > 0, by scipy.special.hankel1e (H_ν^(1)(z) exp(-iz), so that the
    phase z is never rounded). Broadcasts ``nu`` against ``z``."""
    nu, z = np.broadcast_arrays(np.asarray(nu, dtype=float), np.asarray(z, dtype=float))
    if not (np.all(np.isfinite(nu)) and np.all(np.isfinite(z)) and np.all(z > 0)):
        raise ValueError("nu must be finite and z finite and > 0")
    exact = hankel1e(nu, z)
    leading = np.sqrt(2.0 / (np.pi * z)) * np.exp(-1j * (nu * np.pi / 2 + np.pi / 4))
    return np.abs(exact - leading) / np.abs(exact)


def dlmf_bound(nu, z):
    """The bound of DLMF 10.17.14 on ``large_argument_error`` (dimensionless):
    abs(4ν² - 1)/(4z) · exp(abs(ν² - 1/4)/z), for real ν and z > 0."""
    nu, z = np.asarray(nu, dtype=float), np.asarray(z, dtype=float)
    return np.abs(4.0 * nu**2 - 1.0) / (4.0 * z) * np.exp(np.abs(nu**2 - 0.25) / z)


def threshold_argument(nu, tolerance=ASYMPTOTIC_TOLERANCE):
    """The argument z* (dimensionless, a float) below which the large-argument form of order
    ``nu`` errs by more than ``tolerance`` (ε(ν, z*) = tolerance, the largest such z; 0 if ε
    never reaches it, as at ν = 1/2). Found by scipy.optimize.brentq in ln z, bracketed on a grid
    from 1e-6 to 1e9."""
    if not 0 < tolerance < 1:
        raise ValueError(f"tolerance must lie in (0, 1), got {tolerance!r}")
    excess = large_argument_error(nu, _Z_SEARCH) - tolerance
    above = np.flatnonzero(excess > 0)
    if above.size == 0:
        return 0.0
    k = above[-1]
    if k == len(_Z_SEARCH) - 1:
        raise ValueError(f"the large-argument form of order {nu:g} errs by more than "
                         f"{tolerance:g} up to z = {_Z_SEARCH[-1]:g}")
    root = brentq(lambda x: float(large_argument_error(nu, np.exp(x))) - tolerance,
                  np.log(_Z_SEARCH[k]), np.log(_Z_SEARCH[k + 1]), xtol=1e-12)
    return float(np.exp(root))

"""The Galerkin matrices re-derived: Eqs. 6a, 8a-8c (beam) and 36a, 36b (tether) by a quadrature
independent of the package's, and the size of the coupling they carry (text after Eq. 10).

``beam_checks`` and ``tether_checks`` evaluate the projections *before* any integration by parts
(A_ij = <φ̂_i, K φ̂_j>, -B_ij = <φ̂_i, (K² - K) φ̂_j> with K g = (1-ξ) g' - g/2 for the beam,
K_t g = (1-ξ) g' for the tether) on a composite Gauss-Legendre rule (``gauss_rule``, 20 panels of
40 nodes; the package's ``matrices`` uses one 400-node rule on the integrated-by-parts forms), and
return each difference from ``beam_matrices`` / ``tether_matrices`` (and from the shapes' own
identities) with the round-off bound it must stay below (``tolerances.roundoff``: 10 × terms
summed × eps × their size, ``term_size``). A wrong formula misses by the size of the terms.
``coupling_size`` measures the coupling the paper's closed forms neglect against the stiffness.
"""

from dataclasses import dataclass

import numpy as np

from .. import validation
from ..cases import Case
from ..matrices import _NODES as PACKAGE_NODES
from ..matrices import beam_matrices, tether_matrices
from ..shapes import MAX_MODES, cantilever_roots, cantilever_shape, string_shape
from ..tolerances import roundoff


def gauss_rule(panels, nodes=40):
    """A composite Gauss-Legendre rule on [0, 1]: ``panels`` equal panels of ``nodes`` nodes
    each, exact for polynomials of degree 2 ``nodes`` - 1 on every panel. Returns (x, w), two 1-D
    arrays of ``panels`` × ``nodes`` points and weights (dimensionless)."""
    panels = validation.count("panels", panels, 10_000)
    nodes = validation.count("nodes", nodes, 200)
    x, w = np.polynomial.legendre.leggauss(nodes)
    h = 1.0 / panels
    left = np.arange(panels)[:, None] * h
    return (left + h * (x + 1.0) / 2.0).ravel(), np.tile(w * h / 2.0, panels)


def shape_rows(n, xi, derivative=0, shape=cantilever_shape):
    """The shapes φ_1 .. φ_n (``shape``: ``cantilever_shape`` of Eq. 6a or ``string_shape`` of
    Eq. 34b) or their ``derivative``-th ξ-derivative at the points ``xi``. Returns an array
    (n, len(xi)), dimensionless."""
    n = validation.count("n", n, MAX_MODES)
    return np.array([shape(i, xi, derivative) for i in range(1, n + 1)])


def inner(left, right, w):
    """The matrix of <left_i, right_j> = ∫_0^1 left_i right_j dξ by the rule with weights ``w``
    (rows of ``left`` and ``right`` sampled at its nodes). Returns an array (len(left),
    len(right))."""
    return (left * w) @ right.T


def term_size(left, right, w):
    """The size of the terms of ``inner(left, right, w)``: the largest Σ_k abs(w_k left_ik
    right_jk), which bounds its round-off (the result itself may cancel to zero). Returns a
    float."""
    return float((np.abs(left * w) @ np.abs(right).T).max())


@dataclass(frozen=True)
class Check:
    """A difference at round-off level (``difference``) and the ``bound`` from the round-off
    estimate of its computation that it must stay below."""

    difference: float
    bound: float

    @property
    def holds(self):
        """True if the difference is below its bound."""
        return self.difference < self.bound


def _check(difference, bound):
    return Check(float(difference), float(bound))


def beam_checks(n=50, panels=20, nodes=40, matrices=beam_matrices):
    """The beam's Eqs. 6a, 8a-8c checked for ``n`` modes (Eq. 6a for 3), each as a ``Check``:

    ``textbook``: Eq. 6a in its cosh/sinh form (σ of Eq. 6b) against ``cantilever_shape``, on
    terms of size cosh λ_3; ``orthonormal``: max abs(<φ̂_i, φ̂_j> - δ_ij) on a 15-panel rule;
    ``ibp`` (absolute) and ``ibp_relative`` (to the largest entry): the two sides of the
    integration by parts from the projected B to Eq. 8b; ``A`` (absolute), ``B`` and
    ``B_relative``: the projections <φ̂_i, K φ̂_j> and -<φ̂_i, (K² - K) φ̂_j> against ``matrices(n)``
    (default ``beam_matrices``); ``fourth_derivative``: φ̂'''' = λ⁴ φ̂ and ``curvature``:
    <φ̂_i'', φ̂_j''> = λ_i⁴ δ_ij, relative to λ_n⁴ (Eq. 8c and the potential energy); ``G``:
    <K φ̂_i, K φ̂_j> = B - A (n = 6, a 10-panel rule of 30 nodes; Lagrange's equations); the
    package's matrices' ``A_skew`` (A + Aᵀ), ``A_diagonal`` and ``B_antisymmetric`` (B - Bᵀ - 2A)
    against the round-off of its 400-node rule; ``tips``: φ̂_i(1) = (-1)^(i+1) 2.
    Returns {name: Check}."""
    n = validation.count("n", n, MAX_MODES)
    checks = {}
    roots = cantilever_roots(3)
    x, w = gauss_rule(15, nodes)
    sigma = (np.cosh(roots) + np.cos(roots)) / (np.sinh(roots) + np.sin(roots))
    textbook = np.array([np.cosh(r * x) - np.cos(r * x) - s * (np.sinh(r * x) - np.sin(r * x))
                         for r, s in zip(roots, sigma, strict=True)])
    checks["textbook"] = _check(np.abs(textbook - shape_rows(3, x)).max(),
                                roundoff(np.cosh(roots[-1]), 4))
    phi = shape_rows(n, x)
    checks["orthonormal"] = _check(np.abs(inner(phi, phi, w) - np.eye(n)).max(),
                                   roundoff(1.0, len(w)))
    x, w = gauss_rule(panels, nodes)
    M = len(w)
    p0, p1, p2, p4 = (shape_rows(n, x, k) for k in (0, 1, 2, 4))
    Kp = (1 - x) * p1 - p0 / 2
    K2p = (1 - x) ** 2 * p2 - 2 * (1 - x) * p1 + p0 / 4
    left = inner(p0, (1 - x) ** 2 * p2, w)
    right = -inner(p1, (1 - x) ** 2 * p1, w) + 2 * inner(p0, (1 - x) * p1, w)
    A, B = matrices(n)
    size_ibp, size_A = term_size(p0, (1 - x) ** 2 * p2, w), term_size(p0, Kp, w)
    size_B = term_size(p0, K2p - Kp, w)
    ibp = np.abs(left - right).max()
    checks["ibp"] = _check(ibp, roundoff(size_ibp, M))
    checks["ibp_relative"] = _check(ibp / np.abs(left).max(),
                                    roundoff(size_ibp / np.abs(left).max(), M))
    checks["A"] = _check(np.abs(inner(p0, Kp, w) - A).max(), roundoff(size_A, M))
    B_diff = np.abs(-inner(p0, K2p - Kp, w) - B).max()
    checks["B"] = _check(B_diff, roundoff(size_B, M))
    checks["B_relative"] = _check(B_diff / np.abs(B).max(), roundoff(size_B / np.abs(B).max(), M))
    roots = cantilever_roots(n)
    # the shapes err as cos(λξ) with an argument of size λ_n (a relative eps in the argument);
    # the curvature sums M terms bounded by λ_n⁴ (Cauchy-Schwarz)
    checks["fourth_derivative"] = _check(
        np.abs(p4 - roots[:, None] ** 4 * p0).max() / roots[-1] ** 4, roundoff(roots[-1]))
    checks["curvature"] = _check(
        np.abs(inner(p2, p2, w) - np.diag(roots**4)).max() / roots[-1] ** 4,
        roundoff(1.0, M) + roundoff(roots[-1]))
    x6, w6 = gauss_rule(10, 30)
    q0, q1 = shape_rows(6, x6), shape_rows(6, x6, 1)
    Kq = (1 - x6) * q1 - q0 / 2
    A6, B6 = matrices(6)
    checks["G"] = _check(np.abs(inner(Kq, Kq, w6) - (B6 - A6)).max(),
                         roundoff(term_size(Kq, Kq, w6) + np.abs(B6).max(), len(w6)))
    checks["A_skew"] = _check(np.abs(A + A.T).max(), roundoff(size_A, PACKAGE_NODES))
    checks["A_diagonal"] = _check(np.abs(np.diag(A)).max(), roundoff(size_A, PACKAGE_NODES))
    checks["B_antisymmetric"] = _check(np.abs(B - B.T - 2 * A).max(),
                                       roundoff(size_B, PACKAGE_NODES))
    tips = shape_rows(n, np.array([1.0]))[:, 0]
    checks["tips"] = _check(np.abs(tips - 2.0 * (-1.0) ** np.arange(n)).max(),
                            roundoff(roots[-1], 4))
    return checks


def tether_checks(n=50, panels=20, nodes=40, matrices=tether_matrices):
    """The tether's Eqs. 36a, 36b checked for ``n`` modes, each as a ``Check``: ``tether``: the
    projections <φ_i, K_t φ_j> and -<φ_i, (K_t² - K_t) φ_j> (K_t g = (1-ξ) g') by quadrature
    against ``matrices(n)`` (default ``tether_matrices``), relative to the largest entry;
    ``tether_A_diagonal``: A_ii = 1/2; ``tether_B_diagonal``: B_ii = 1/2 + i²π²/3 (relative to
    B_nn); ``tether_skew``: A - I/2 skew-symmetric. Returns {name: Check}."""
    n = validation.count("n", n, MAX_MODES)
    x, w = gauss_rule(panels, nodes)
    s0, s1, s2 = (shape_rows(n, x, k, shape=string_shape) for k in (0, 1, 2))
    A, B = matrices(n)
    size_A = term_size(s0, (1 - x) * s1, w)
    size_B = term_size(s0, (1 - x) ** 2 * s2 - 2 * (1 - x) * s1, w)
    A_quad = inner(s0, (1 - x) * s1, w)
    B_quad = -inner(s0, (1 - x) ** 2 * s2 - 2 * (1 - x) * s1, w)
    relative = max(np.abs(A_quad - A).max() / np.abs(A).max(),
                   np.abs(B_quad - B).max() / np.abs(B).max())
    i = np.arange(1, n + 1)
    skew = A - np.eye(n) / 2
    return {
        "tether": _check(relative, roundoff(max(size_A / np.abs(A).max(),
                                                size_B / np.abs(B).max()), len(w))),
        "tether_A_diagonal": _check(np.abs(np.diag(A) - 0.5).max(),
                                    roundoff(size_A, PACKAGE_NODES)),
        "tether_B_diagonal": _check(np.abs(np.diag(B) - (0.5 + i**2 * np.pi**2 / 3)).max()
                                    / B[-1, -1], roundoff(size_B / B[-1, -1], PACKAGE_NODES)),
        "tether_skew": _check(np.abs(skew + skew.T).max(), roundoff(size_A, PACKAGE_NODES)),
    }


@dataclass(frozen=True)
class CouplingSize:
    """The coupling of Eq. 7 / Eq. 35 against the stiffness at time ``t`` (s), for a case at
    length ``length`` (m) and relative rate ``rate`` = L̇/L (1/s): ``stiffness`` Λ_ii = C_ii
    (1/s², (n,)); ``stiffness_coupling``, max over i ≠ j of (L̇/L)² abs(B_ij) / Λ_ii;
    ``gyroscopic``, max over i ≠ j of 2 abs(L̇/L) abs(A_ij) / ω_i (ω_i = Λ_ii^(1/2)); ``diagonal``,
    (L̇/L)² B_ii / Λ_ii (n,), the part the uncoupled solutions keep. Ratios dimensionless."""

    t: float
    length: float
    rate: float
    stiffness: np.ndarray
    stiffness_coupling: float
    gyroscopic: float
    diagonal: np.ndarray


def coupling_size(case, t, n=3):
    """How small the coupling the paper neglects is ("Λ [is] the dominant term, as L̇/L is
    normally small", text after Eq. 10), for ``case`` at time ``t`` (s) with ``n`` modes: the
    stiffness-like (L̇/L)² B and gyroscopic 2 (L̇/L) A off the diagonal, each against the stiffness
    of the mode it acts on. Returns a ``CouplingSize``."""
    if not isinstance(case, Case):
        raise ValueError(f"case must be an appendage Case, got {case!r}")
    n = validation.count("n", n, MAX_MODES)
    t = float(case.times(t)[0])
    length = float(case.schedule.length(t))
    rate = float(case.schedule.rate(t)) / length
    A, B = case.system.matrices(n)
    stiffness = case.system.stiffness(length, n)
    off = ~np.eye(n, dtype=bool)
    B_ratio = rate**2 * np.abs(B) / stiffness[:, None]
    A_ratio = 2 * abs(rate) * np.abs(A) / np.sqrt(stiffness)[:, None]
    return CouplingSize(t, length, rate, stiffness, float(B_ratio[off].max()),
                        float(A_ratio[off].max()), rate**2 * np.diag(B) / stiffness)

"""Galerkin matrices A and B of Eqs. 8a, 8b (beam) and 36a, 36b (tether) for any n ≤ 50, the
matrices of the axial force the systems' switches add to C (Eqs. 8c, 36c), the tip values of the
cantilever shapes that a tip body adds to Eq. 7, and the integrals of the beam's inertia load that
give its root loads."""

from functools import cache, lru_cache

import numpy as np
from scipy.special import roots_legendre

from . import validation
from .shapes import MAX_MODES, cantilever_shape, string_shape

_NODES = 400
"""Gauss-Legendre nodes on [0, 1]: enough to integrate products of the 50th modes (about 50
oscillations and boundary layers of width 1/λ_50 ≈ 0.006) to round-off."""


@lru_cache(maxsize=1)
def _gauss():
    # numpy's leggauss solves a dense 400 x 400 eigenproblem: seconds with threaded BLAS here
    x, w = roots_legendre(_NODES)
    return (x + 1.0) / 2.0, w / 2.0


@cache
def _table(shape, n, derivative):
    xi, _ = _gauss()
    return np.array([shape(i, xi, derivative) for i in range(1, n + 1)])


def _moment(left, right, power):
    """The matrix of ∫_0^1 (1 - ξ)^power left_i(ξ) right_j(ξ) dξ by Gauss-Legendre quadrature."""
    xi, w = _gauss()
    return (left * (w * (1.0 - xi) ** power)) @ right.T


@cache
def _beam(n):
    phi, dphi = _table(cantilever_shape, n, 0), _table(cantilever_shape, n, 1)
    eye = np.eye(n)
    A = _moment(phi, dphi, 1) - eye / 2.0
    B = A + _moment(dphi, dphi, 2) - eye / 4.0
    return A, B


@cache
def _tether(n):
    phi, dphi, ddphi = (_table(string_shape, n, k) for k in (0, 1, 2))
    A = _moment(phi, dphi, 1)
    B = 2.0 * A - _moment(phi, ddphi, 2)
    return A, B


@cache
def _beam_axial(n):
    dphi = _table(cantilever_shape, n, 1)
    return _moment(dphi, dphi, 1)


@cache
def _beam_tip(n):
    ends = np.array([[cantilever_shape(i, 1.0, d) for i in range(1, n + 1)] for d in (0, 1)])
    dphi = _table(cantilever_shape, n, 1)
    return ends[0], ends[1], _moment(dphi, dphi, 0)


@cache
def _beam_loads(n):
    xi, w = _gauss()
    phi, dphi, ddphi = (_table(cantilever_shape, n, k) for k in (0, 1, 2))
    once = (1.0 - xi) * dphi - phi / 2.0
    twice = (1.0 - xi) ** 2 * ddphi - 3.0 * (1.0 - xi) * dphi + 0.75 * phi
    operators = np.stack([phi, once, twice])
    return np.stack([operators @ w, operators @ (w * xi)])


@cache
def _tether_tension(n):
    dphi = _table(string_shape, n, 1)
    E = _moment(dphi, dphi, 1)
    return E, 2.0 * E - _moment(dphi, dphi, 2)  # 1 - ξ² = 2(1 - ξ) - (1 - ξ)²


def beam_matrices(n):
    """(A, B) of Eqs. 8a and 8b for the first ``n`` cantilever shapes: dimensionless n × n arrays.

    A_ij = ∫(1-ξ) φ̂_i φ̂_j' dξ - δ_ij/2 is skew-symmetric with A_ii = 0;
    B_ij = A_ij + ∫(1-ξ)² φ̂_i' φ̂_j' dξ - δ_ij/4.
    """
    n = validation.count("n", n, MAX_MODES)
    return tuple(M.copy() for M in _beam(n))


def tether_matrices(n):
    """(A, B) of Eqs. 36a and 36b for the first ``n`` string shapes √2 sin(iπξ): dimensionless
    n × n arrays.

    A_ij = ∫(1-ξ) φ_i φ_j' dξ, so A - I/2 is skew-symmetric and A_ii = 1/2;
    B_ij = 2 A_ij - ∫(1-ξ)² φ_i φ_j'' dξ, with B_ii = 1/2 + i²π²/3.
    """
    n = validation.count("n", n, MAX_MODES)
    return tuple(M.copy() for M in _tether(n))


def beam_axial_matrix(n):
    """E_ij = ∫(1-ξ) φ̂_i' φ̂_j' dξ (symmetric, positive definite), first ``n`` cantilever shapes.

    v of Eq. 1 adds -m L̇ ∫_0^L (Dv/Dt) dy to the kinetic energy (Eq. 3) at quadratic order, which is
    m L̈ ∫_0^L v dy up to a time derivative: the axial force N(y) = -m L̈ (L - y) (compression
    while L̈ > 0). Its Galerkin term in Eq. 7 is -(L̈/L) E f, i.e. A becomes A - E.
    """
    n = validation.count("n", n, MAX_MODES)
    return _beam_axial(n).copy()


def tether_tension_matrices(n):
    """(E, W) with E_ij = ∫(1-ξ) φ_i' φ_j' dξ and W_ij = ∫(1-ξ²) φ_i' φ_j' dξ for the first ``n``
    string shapes: Eq. 36c for tensions T ∝ 1 - ξ and T ∝ 1 - ξ² (integrated by parts,
    ∫φ_i(-Tφ_j'' - T'φ_j') dξ = ∫T φ_i' φ_j' dξ as φ_i(0) = φ_i(1) = 0).

    Both are symmetric; E_ii = i²π²/2, W_ii = 2i²π²/3 - 1/2.
    """
    n = validation.count("n", n, MAX_MODES)
    return tuple(M.copy() for M in _tether_tension(n))


def beam_tip_terms(n):
    """(b, c, S) for the first ``n`` cantilever shapes: b_i = φ̂_i(1) (±2), c_i = φ̂_i'(1), shape
    (n,) each, and S_ij = ∫ φ̂_i' φ̂_j' dξ (n × n, symmetric, positive definite); dimensionless.

    A tip body enters Eq. 7 through them (``Beam.tip_terms``): its displacement is
    u(L) = L^(-1/2) b·f, its rotation u_y(L) = L^(-3/2) c·f, and a uniform axial force N0 adds
    (N0 / m L²) S f to it (½ ∫ N0 u_y² dy = ½ (N0 / L²) f·S f)."""
    n = validation.count("n", n, MAX_MODES)
    return tuple(M.copy() for M in _beam_tip(n))


def beam_load_integrals(n):
    """The integrals of the inertia load of a deploying beam, shape (2, 3, n): entry [w, k, i] is
    ∫_0^1 ξ^w 𝒦_k φ̂_i dξ, with 𝒦_0 φ = φ, 𝒦_1 φ = (1-ξ) φ' - φ/2 and
    𝒦_2 φ = (1-ξ)² φ'' - 3(1-ξ) φ' + ¾ φ; dimensionless.

    The material points move axially at L̇ (Eq. 2), so their transverse acceleration is
    D²u = L^(-1/2) Σ_i [f̈_i φ̂_i + (2 (L̇/L) ḟ_i + (L̈/L) f_i) 𝒦_1 φ̂_i + (L̇/L)² f_i 𝒦_2 φ̂_i]
    (D = ∂_t + L̇ ∂_y; the model page derives it); w = 0 gives its resultant, w = 1 its moment
    about the root (``loads.root_loads``)."""
    n = validation.count("n", n, MAX_MODES)
    return _beam_loads(n).copy()

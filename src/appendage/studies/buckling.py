"""The buckling of an accelerating beam (the page "What the model leaves out").

Keeping v of Eq. 1 in the kinetic energy gives the beam the axial force N(y) = -m L̈ (L - y)
(``Beam.axial_force``): the Galerkin matrix E_ij = ∫_0^1 (1 - ξ) φ̂_i' φ̂_j' dξ of Eq. 7 with axial
inertia (``matrices.beam_axial_matrix``). Frozen at an instant, it is the compression of a
cantilever under the uniform axial load q = m L̈ per length, the column under its own weight
that Greenhill solved: it buckles at q L³ / EI = (9/4) j², j the first zero of J_(-1/3)
(``greenhill_load``). The Galerkin form gives the smallest μ with det(Λ L⁴ - μ E) = 0, Λ_ii =
λ_i⁴ (Eq. 6c), as the same load (``galerkin_load``). In the exponential deployment (Eq. 17)
L̈ = b² L, so q L³ / EI = m b² L⁴ / EI, and the beam buckles at the length of
``buckling_length``.
"""

import numpy as np
import scipy.linalg
import scipy.optimize
import scipy.special

from .. import validation
from ..matrices import beam_axial_matrix
from ..shapes import cantilever_roots, cantilever_shape


def greenhill_load():
    """(9/4) j², the critical q L³ / EI of a cantilever under its own uniform axial load q per
    length, j the first zero of J_(-1/3) (found by Brent's method to 1e-15; dimensionless)."""
    j = scipy.optimize.brentq(lambda z: scipy.special.jv(-1 / 3, z), 1.0, 3.0, xtol=1e-15)
    return 9 / 4 * j**2


def galerkin_load(n=20):
    """The smallest eigenvalue μ of Λ x = μ E x (Λ = diag(λ_i⁴), E = ``beam_axial_matrix(n)``):
    the critical q L³ / EI of Eq. 7's axial term with ``n`` modes. A Rayleigh-Ritz estimate: it
    falls towards ``greenhill_load`` as n grows (dimensionless)."""
    n = validation.count("n", n, 50)
    return float(scipy.linalg.eigh(np.diag(cantilever_roots(n) ** 4), beam_axial_matrix(n),
                                   eigvals_only=True)[0])


def buckling_length(beam, rate_constant, load=None):
    """The length (m) at which the exponential deployment L = L0 exp(b t) (Eq. 17, b =
    ``rate_constant`` in 1/s) buckles ``beam``: m b² L⁴ / EI = ``load`` (default
    ``greenhill_load()``)."""
    b = validation.nonzero("rate_constant", rate_constant, "a static beam has no axial force")
    load = greenhill_load() if load is None else validation.positive("load", load)
    return (load * beam.EI / (beam.m * b**2)) ** 0.25


def axial_matrix_by_lagrangian(n, nodes=40):
    """E_ij by the Lagrangian's route: m L̈ ∫_0^L v dy with v of Eq. 1 gives
    E_ij = ∫_0^1 ∫_0^ξ φ̂_i'(η) φ̂_j'(η) dη dξ, evaluated on the triangle 0 ≤ η ≤ ξ ≤ 1 by a
    ``nodes`` × ``nodes`` Gauss-Legendre product rule (η = ξ s), without the exchange of the order
    of integration that gives ``matrices.beam_axial_matrix``. Shape (n, n), dimensionless."""
    n = validation.count("n", n, 50)
    nodes = validation.count("nodes", nodes, 1000)
    x, w = scipy.special.roots_legendre(nodes)
    x, w = (x + 1) / 2, w / 2
    XI, S = np.meshgrid(x, x, indexing="ij")
    eta, weights = (XI * S).ravel(), (np.outer(w, w) * XI).ravel()
    dphi = np.array([cantilever_shape(i, eta, 1) for i in range(1, n + 1)])
    return (dphi * weights) @ dphi.T

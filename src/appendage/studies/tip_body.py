"""A body on the tip of the deploying beam (``Beam(tip_mass, tip_inertia)``): its terms in Eq. 7
derived with SymPy, the clamped beam's frequency equation with the body's boundary conditions
(mpmath), and how fast the Galerkin frequencies of the bare cantilever shapes approach it.

The body (mass M, rotary inertia J about the tip) rides on the tip y = L(t): it moves transversely
with d/dt[u(L(t), t)] = u_t + L̇ u_y and turns with u_y(L(t), t). With Eq. 5a,
u(L) = L^(-1/2) b·f and u_y(L) = L^(-3/2) c·f (b_i = φ̂_i(1), c_i = φ̂_i'(1)), and Lagrange's
equations give the matrices of ``Beam.tip_terms`` (``lagrange_residual`` checks them).

At a frozen length the exact modes satisfy, with ξ = y/L, ω² = λ⁴ EI/(mL⁴), μ = M/(mL) and
κ = J/(mL³): φ(0) = φ'(0) = 0 and, at the tip, φ''' = -μλ⁴ φ (EI u''' = -M ω² u, the body's
inertia force) and φ'' = +κλ⁴ φ' (EI u'' = +J ω² u_y: the body's inertia moment -J θ̈ bends the
end the way it turns). ``frequency_roots`` solves the 2 × 2 determinant that remains after the
clamp's conditions; for κ = 0 it is 1 + cos λ cosh λ + μλ (cos λ sinh λ - sin λ cosh λ) = 0.
"""

from dataclasses import dataclass

import mpmath
import numpy as np

from ..loads import curvature_loads, summed_loads
from ..systems import Beam


def lagrange_residual(axial_inertia=True):
    """Lagrange's equations of the tip body's kinetic energy (and, with ``axial_inertia``, of the
    work m L̈ ∫v dy of Eq. 1's shortening against the body's axial force, ½ M L̈ ∫u_y² dy) for two
    modes, minus the terms ``Beam.tip_terms`` claims, each divided by m: a SymPy 2-vector that
    simplifies to zero if the claimed matrices are right. b, c and S are general symbols."""
    import sympy as sp  # the book's environment has SymPy; the package does not need it
    t = sp.symbols("t", real=True)
    M, J, m = sp.symbols("M J m", positive=True)
    L = sp.Function("L", positive=True)(t)
    f = sp.Matrix([sp.Function(f"f_{k}")(t) for k in (1, 2)])
    b = sp.Matrix(sp.symbols("b_1 b_2", real=True))
    c = sp.Matrix(sp.symbols("c_1 c_2", real=True))
    s11, s12, s22 = sp.symbols("S_11 S_12 S_22", real=True)
    S = sp.Matrix([[s11, s12], [s12, s22]])
    tip = L ** sp.Rational(-1, 2) * (b.T * f)[0]         # u(L, t), Eqs. 5a, 6a
    turn = L ** sp.Rational(-3, 2) * (c.T * f)[0]        # u_y(L, t)
    lagrangian = (M * tip.diff(t) ** 2 + J * turn.diff(t) ** 2) / 2
    if axial_inertia:
        lagrangian += M * L.diff(t, 2) * L**-2 * (f.T * S * f)[0] / 2
    fdot = f.diff(t)
    euler = sp.Matrix([lagrangian.diff(fdot[i]).diff(t) - lagrangian.diff(f[i])
                       for i in range(2)]) / m
    mu, kappa, eps = M / (m * L), J / (m * L**3), L.diff(t) / L
    P, Q = mu * b * b.T, kappa * c * c.T
    mass, Gamma = P + Q, P + 3 * Q
    H = P / 2 + 3 * Q / 2 + (mu * S if axial_inertia else sp.zeros(2))
    W = 3 * P / 4 + 15 * Q / 4
    claimed = (mass * f.diff(t, 2) - eps * Gamma * fdot - L.diff(t, 2) / L * H * f
               + eps**2 * W * f)
    return (euler - claimed).applyfunc(lambda e: sp.simplify(sp.expand(e)))


def _determinant(lam, mu, kappa):
    """The tip conditions' determinant for φ = a (cosh λξ - cos λξ) + d (sinh λξ - sin λξ),
    which satisfies the clamp's; scaled by cosh² λ to stay O(1)."""
    ch, sh, co, si = mpmath.cosh(lam), mpmath.sinh(lam), mpmath.cos(lam), mpmath.sin(lam)
    first = (ch - co, sh - si)
    slope = (lam * (sh + si), lam * (ch - co))
    curvature = (lam**2 * (ch + co), lam**2 * (sh + si))
    third = (lam**3 * (sh - si), lam**3 * (ch + co))
    moment = [curvature[k] - kappa * lam**4 * slope[k] for k in (0, 1)]
    shear = [third[k] + mu * lam**4 * first[k] for k in (0, 1)]
    return (moment[0] * shear[1] - moment[1] * shear[0]) / ch**2


def frequency_roots(mu, kappa=0.0, count=1, digits=30):
    """The first ``count`` roots λ of the clamped beam's frequency equation with a tip body of
    mass ratio ``mu`` = M/(mL) and inertia ratio ``kappa`` = J/(mL³) (module docstring), by
    mpmath at ``digits`` digits: floats, shape (count,); ω = λ² (EI/mL⁴)^(1/2).

    Each root is bracketed by a sign change of the determinant on a grid of step 0.01 from 0.05
    and refined by mpmath.findroot (Anderson's bracketing method)."""
    with mpmath.workdps(digits):
        grid = np.arange(0.05, (count + 1) * np.pi, 0.01)
        values = [_determinant(mpmath.mpf(x), mu, kappa) for x in grid]
        roots = []
        for k in range(len(grid) - 1):
            if mpmath.sign(values[k]) != mpmath.sign(values[k + 1]):
                root = mpmath.findroot(lambda x: _determinant(x, mu, kappa),
                                       (grid[k], grid[k + 1]), solver="anderson")
                roots.append(float(root))
                if len(roots) == count:
                    break
    return np.array(roots)


def galerkin_roots(mu, kappa, n):
    """λ_i of the frozen-length Galerkin system of ``n`` bare cantilever shapes with the tip body
    (Λ v = ω² (I + 𝕄) v, 𝕄 of ``Beam.tip_terms``) for a unit beam (EI = m = L = 1): shape (n,),
    each an upper bound of the exact root (Rayleigh-Ritz)."""
    beam = Beam(1.0, 1.0, tip_mass=mu, tip_inertia=kappa)
    omega, _ = beam.frozen_modes(1.0, n)
    return np.sqrt(omega)


@dataclass(frozen=True)
class Convergence:
    """How the Galerkin frequency of the first mode approaches the exact one: ``modes`` (n),
    ``errors`` (relative error of ω_1 for each n), and ``needed``: {tolerance: the smallest n
    whose error and that of every larger n tried is below it, or None}."""

    modes: np.ndarray
    errors: np.ndarray
    needed: dict


def convergence(mu, kappa=0.0, modes=range(1, 51), tolerances=(1e-3, 1e-6)):
    """The ``Convergence`` of ω_1 for ``mu``, ``kappa`` against ``frequency_roots``."""
    exact = frequency_roots(mu, kappa)[0] ** 2
    modes = np.array(list(modes))
    errors = np.array([galerkin_roots(mu, kappa, n)[0] ** 2 / exact - 1.0 for n in modes])
    needed = {}
    for tolerance in tolerances:
        above = np.flatnonzero(errors >= tolerance)
        first = 0 if above.size == 0 else above[-1] + 1
        needed[tolerance] = int(modes[first]) if first < len(modes) else None
    return Convergence(modes, errors, needed)


def exact_root_loads(mu, kappa=0.0):
    """(M_root, V_root) per unit tip deflection of the first exact mode of a unit beam
    (EI = m = L = 1) vibrating at a frozen length: EI φ''(0) / φ(1) and -EI φ'''(0) / φ(1) for
    φ = (cosh λξ - cos λξ) + d (sinh λξ - sin λξ) satisfying the tip conditions (mpmath)."""
    with mpmath.workdps(30):
        lam = mpmath.mpf(frequency_roots(mu, kappa, digits=30)[0])
        lam = mpmath.findroot(lambda x: _determinant(x, mu, kappa), lam)
        ch, sh, co, si = mpmath.cosh(lam), mpmath.sinh(lam), mpmath.cos(lam), mpmath.sin(lam)
        # the shear condition fixes d: φ''' + μλ⁴ φ = 0 at ξ = 1
        d = -(lam**3 * (sh - si) + mu * lam**4 * (ch - co)) / (
            lam**3 * (ch + co) + mu * lam**4 * (sh - si))
        tip = (ch - co) + d * (sh - si)
        return float(2 * lam**2 / tip), float(-2 * d * lam**3 / tip)


def galerkin_root_loads(mu, kappa, n):
    """(summation, curvature): each (M_root, V_root) per unit tip deflection of the first frozen
    Galerkin mode of ``n`` shapes of a unit beam (EI = m = L = 1), f = v_1, f̈ = -ω_1² f
    (``loads.summed_loads``, ``loads.curvature_loads``)."""
    beam = Beam(1.0, 1.0, tip_mass=mu, tip_inertia=kappa)
    omega, V = beam.frozen_modes(1.0, n)
    f = V[:, 0]
    tip = beam.displacement(f, 1.0, 1.0)
    zero = np.zeros(n)
    summed = summed_loads(beam, 1.0, 0.0, 0.0, f, zero, -omega[0] ** 2 * f)
    curved = curvature_loads(beam, 1.0, f)
    return tuple(np.array(pair) / tip for pair in (summed, curved))

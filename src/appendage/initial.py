"""Modal initial conditions from what a designer knows, in metres: a tip (beam) or midpoint
(tether) deflection and velocity shared among the modes, or a deflected shape u(y, 0) and
velocity profile projected onto the shape functions of Eqs. 6a and 34b.

With u = L^e Σ f_i φ_i(ξ), ξ = y/L (e = -1/2 for a beam, Eq. 5a; e = 0 for a tether, Eq. 34a),
the material point at y moves out with the appendage at the axial speed L̇ (beam through its
clamp, tether off its reel), so its transverse velocity is the convective derivative of Eqs. 3
and 33, w = ∂u/∂t + L̇ ∂u/∂y = L^e [Σ ḟ_i φ_i + (L̇/L) Σ f_i (e φ_i + (1 - ξ) φ_i')]. At the tip
of a beam (ξ = 1, a material point) this is the rate of the tip deflection, L^e Σ (ḟ_i + e (L̇/L)
f_i) φ_i(1); the midpoint of a tether is not a material point, and there the velocity given is the
rate of change of the midpoint deflection u(L/2, t) that ``Solution.deflection`` reports.

The linear theory of the paper (Eqs. 3-8, 33-36) keeps only the terms of first order in the
slope ∂u/∂y: the curvature u'' stands for u''/(1 + u'²)^(3/2) and the transverse part of the
tension T u' for T u'/(1 + u'²)^(1/2), so it errs by about 1.5 u'² (beam) and u'²/2 (tether).
``largest_slope`` measures the slope of a state; ``MAX_SLOPE`` bounds what the command line
accepts as an initial state.
"""

import numbers

import numpy as np
from scipy.integrate import quad_vec

from . import validation
from .cases import MAX_INTEGRATED_MODES
from .schedules import Schedule
from .systems import System

MAX_SLOPE = 0.2
"""Largest slope abs(∂u/∂y) of an initial state that the linear theory can stand for: there its
curvature errs by 1 - (1 + 0.2²)^(-3/2) = 5.7 % (beam) and its tension's transverse part by 2 %
(tether). The paper's own beams start at 0.16 (a tip deflection of 12.5 % of the 2 m length), its
tether at 0.017. In the first mode of a beam this bounds the tip deflection at 0.2/1.3765 =
14.5 % of the length (φ̂_1'(1)/φ̂_1(1) = 1.3765); in the first mode of a tether, the midpoint
deflection at 0.2/π = 6.4 %."""

_SLOPE_POINTS = 401
"""Points ξ at which ``largest_slope`` looks for the steepest place (mode 20 has 20 half-waves:
20 points each, where the maximum on the grid is within 1.6 % of the true one)."""


def largest_slope(system, f, L):
    """The largest abs(∂u/∂y) over the appendage (dimensionless) for modal coordinates ``f`` of
    shape (n,) or (n, k) at lengths ``L`` (m; a number or shape (k,)): u = L^e Σ f_i φ_i(ξ), so
    ∂u/∂y = L^(e-1) Σ f_i φ_i'(ξ), maximised over 401 evenly spaced ξ in [0, 1]. Returns a float,
    or an array of shape (k,)."""
    f = np.asarray(f, dtype=float)
    xi = np.linspace(0.0, 1.0, _SLOPE_POINTS)
    slopes = np.array([system.shape(i, xi, derivative=1) for i in range(1, len(f) + 1)])
    steepest = np.abs(np.tensordot(slopes, f, axes=(0, 0))).max(axis=0)
    return steepest * np.asarray(L, dtype=float) ** (system.length_exponent - 1.0)


def _check(system, schedule):
    if not isinstance(system, System):
        raise ValueError(f"system must be a Beam, a Tether or another System, got {system!r}")
    if not isinstance(schedule, Schedule):
        raise ValueError(f"schedule must be a Uniform, Exponential or SquareLinear schedule, "
                         f"got {schedule!r}")
    L = schedule.L0
    return L, float(schedule.rate(0.0)) / L


def modes_from_deflection(system, schedule, deflection, velocity=0.0, mix=(1.0,), at=None):
    """Modal initial conditions (f0, fdot0) that give the point ξ = ``at`` (a fraction of the
    length, 0 < at ≤ 1; None: the observed point, tip of a beam, middle of a tether) the
    deflection ``deflection`` (m) and the velocity ``velocity`` (m/s) at t = 0, mode i
    contributing the share ``mix[i-1] / sum(mix)`` of each (``mix`` sets n, at most 20).

    The velocity is the rate of change of u(ξL, t) at that fixed ξ: at the observed point, the
    rate of change of ``Solution.deflection`` (the tip's transverse velocity for a beam, see the
    module docstring). A mode with a node at ``at`` cannot carry a share: a tether's even modes
    have one at the middle, so start them from another point (mode 2 of a tether from at = 0.25,
    its antinode) or with ``modes_from_shape``.

    Returns (f0, fdot0), arrays of shape (n,): m^(3/2) and m^(3/2)/s for a beam, m and m/s for a
    tether, ready for ``Case(system, schedule, f0, fdot0, t_end)``.
    """
    L, relative_rate = _check(system, schedule)
    xi = system.observed_xi if at is None else validation.positive("at", at)
    if xi > 1.0:
        raise ValueError(f"at must be a fraction of the length in (0, 1], got {xi:g}")
    deflection = validation.finite("deflection", deflection)
    velocity = validation.finite("velocity", velocity)
    mix = validation.finite_vector("mix", mix)
    validation.count("len(mix)", len(mix), MAX_INTEGRATED_MODES)
    if np.any(mix != 0):
        mix = mix / np.abs(mix).max()   # the shares are scale-free; this keeps the sum finite
    total = mix.sum()
    if total == 0:
        raise ValueError(f"mix must have a nonzero sum (the shares are mix / sum(mix)), got "
                         f"{mix.tolist()}")
    n = len(mix)
    # u(ξL) = Σ c_i f_i with c_i = L^e φ_i(ξ): one unit of each modal coordinate
    c = system.displacement(np.eye(n), L, xi)
    node = (np.abs(c) < 1e-9 * L**system.length_exponent) & (mix != 0)
    if np.any(node):
        modes = ", ".join(str(i + 1) for i in np.flatnonzero(node))
        raise ValueError(f"mix must be 0 for mode(s) {modes}: they have a node at xi = at = "
                         f"{xi:g}, so they cannot carry a share of its deflection; give the "
                         f"deflection at another point (at, a fraction of the length in (0, 1])")
    share = np.divide(mix / total, c, out=np.zeros(n), where=mix != 0)
    f0 = deflection * share
    fdot0 = velocity * share - system.length_exponent * relative_rate * f0 + 0.0
    return f0, fdot0


def _callable(name, function, L):
    if not callable(function):
        raise ValueError(f"{name} must be a function of y (m) in [0, L0 = {L:g}] m")

    def checked(y):
        value = np.asarray(function(y), dtype=float)
        if value.shape != np.shape(y) or not np.all(np.isfinite(value)):
            raise ValueError(f"{name}(y) must return a finite number for each y in "
                             f"[0, {L:g}] m, got {value!r} at y = {y!r}")
        return value

    return checked


def modes_from_shape(system, schedule, shape, velocity=None, n=3):
    """Modal initial conditions (f0, fdot0) of ``n`` modes (at most 20) from an initial shape
    u(y, 0) = ``shape(y)`` (m; y in m from the root, 0 ≤ y ≤ L0) and the transverse velocity of
    the material at y, ``velocity(y)`` (m/s; None: at rest), both functions of y.

    With u = L^e Σ f_i φ_i(ξ), ξ = y/L (e = -1/2 for a beam, 0 for a tether), and shape functions
    orthonormal on [0, 1] (Eqs. 6a, 34b), f_i = L^(-e) ∫ u φ_i dξ and, from the material
    (convective) velocity w = ∂u/∂t + L̇ ∂u/∂y of the module docstring,
    ḟ_i = L^(-e) ∫ w φ_i dξ - (L̇/L) (e f_i + Σ_j f_j ∫ (1 - ξ) φ_j' φ_i dξ): the least-squares
    fit of the n-mode series to the shape, exact for a shape that is such a series. The integrals
    are by scipy.integrate.quad_vec (the functions must be smooth and vectorised in y).

    Returns (f0, fdot0), arrays of shape (n,): m^(3/2) and m^(3/2)/s for a beam, m and m/s for a
    tether.
    """
    L, relative_rate = _check(system, schedule)
    if isinstance(n, bool) or not isinstance(n, numbers.Integral):
        raise ValueError(f"n must be an integer in [1, {MAX_INTEGRATED_MODES}], got {n!r}")
    n = validation.count("n", n, MAX_INTEGRATED_MODES)
    shape = _callable("shape", shape, L)
    velocity = (lambda y: 0.0 * np.asarray(y, dtype=float)) if velocity is None else velocity
    velocity = _callable("velocity", velocity, L)
    phi = system.shape
    modes = range(1, n + 1)

    def integrand(xi):
        values = np.array([phi(i, xi) for i in modes])
        slopes = np.array([phi(i, xi, derivative=1) for i in modes])
        y = np.array([xi * L])
        return np.concatenate([values * shape(y)[0], values * velocity(y)[0],
                               np.outer((1.0 - xi) * slopes, values).ravel()])

    integrals, _ = quad_vec(integrand, 0.0, 1.0, epsabs=1e-13, epsrel=1e-12, limit=400)
    scale = L ** -system.length_exponent
    f0 = scale * integrals[:n]
    convective = integrals[2 * n:].reshape(n, n)   # [j, i] = ∫ (1 - ξ) φ_j' φ_i dξ
    fdot0 = (scale * integrals[n:2 * n]
             - relative_rate * (system.length_exponent * f0 + f0 @ convective))
    return f0, fdot0


def deflection_rate(case):
    """The rate of change of ``Solution.deflection`` at t = 0 (m/s) from the case's modal initial
    conditions: d/dt [L^e Σ f_i φ_i(ξ)] = L^e Σ (ḟ_i + e (L̇/L) f_i) φ_i(ξ) at the observed ξ (the
    tip's transverse velocity of a beam, see the module docstring; the rate of the midpoint
    deflection of a tether)."""
    system = case.system
    L, relative_rate = _check(system, case.schedule)
    rates = case.fdot0 + system.length_exponent * relative_rate * case.f0
    return float(system.displacement(rates, L, system.observed_xi))

"""Modal initial conditions from metres (initial.py): modes_from_deflection and modes_from_shape
against independent references (the textbook shapes in mpmath, closed-form projections, and the
motion itself integrated by DOP853 and differentiated along material paths)."""

import math

import mpmath
import numpy as np
import pytest

import appendage as ap
from appendage.initial import deflection_rate

BEAM = ap.Beam(500.0, 0.5)
TETHER = ap.Tether(550.0, 8.3e-3, 1.16e-3)
UNIFORM = ap.Uniform(2.0, 28.0 / 300.0)          # the worked example: 2 m to 30 m in 300 s
SQUARE = ap.SquareLinear(2.0, 38.0)
RETRIEVAL = ap.Exponential(2e4, -3.5e-4)

DEFLECTION_CASES = {
    "beam uniform": (BEAM, UNIFORM, 0.1, 0.05, (2.0, -1.0, 0.5)),
    "beam uniform, one mode": (BEAM, UNIFORM, -0.02, 0.3, (1.0,)),
    "tether exponential retrieval": (TETHER, RETRIEVAL, 30.0, 0.2, (3.0, 0.0, 1.0)),
    "beam square-linear": (BEAM, SQUARE, -0.05, 0.3, (1.0, 1.0, 1.0, 0.25)),
}

# One-sided 7-point stencil for the first derivative at t = 0 from samples at t = k h,
# k = 0..6 (the derivative of the degree-6 interpolant; Fornberg 1988, table 3).
STENCIL = np.array([-49 / 20, 6, -15 / 2, 20 / 3, -15 / 4, 6 / 5, -1 / 6])
K = np.arange(7)


def rate_at_zero(samples, h):
    """d/dt at t = 0 of samples taken at t = k h, k = 0..6 (last axis)."""
    return np.asarray(samples) @ STENCIL / h


def test_stencil_weights():
    """Reference: the 7-point stencil differentiates t^p exactly for p ≤ 6 (p = 1 gives 1, the
    others 0), and misses t^7 by the known truncation, 7!/7 · h^6 at h = 1."""
    for p in range(7):
        assert math.isclose(STENCIL @ K.astype(float) ** p, float(p == 1), abs_tol=1e-12)
    assert math.isclose(STENCIL @ K.astype(float) ** 7, -math.factorial(7) / 7, rel_tol=1e-12)


def fastest_period(system, schedule, n):
    """2π/ω_n at t = 0 (s): ω_n = λ_n² (EI/m)^(1/2) / L0² (beam; λ_n the root of
    1 + cosh λ cos λ = 0 near (n - 1/2)π, written cos λ + 1/cosh λ = 0), nπ (3 ms Ω² / ρ L0)^(1/2)
    (tether, uniform tension 3 ms Ω² L)."""
    L0 = schedule.L0
    if isinstance(system, ap.Beam):
        lam = float(mpmath.findroot(lambda x: mpmath.cos(x) + 1 / mpmath.cosh(x),
                                    (n - 0.5) * mpmath.pi))
        omega = lam**2 * math.sqrt(system.EI / system.m) / L0**2
    else:
        omega = n * math.pi * math.sqrt(3 * system.ms * system.Omega**2 / (system.rho * L0))
    return 2 * math.pi / omega


def reference_shape(system, mp_cantilever, mp_string):
    """φ_i(ξ) as floats from the independent mpmath shapes of conftest (textbook Eq. 6a with σ
    of Eq. 6b; Eq. 34b)."""
    mp_shape = mp_cantilever if isinstance(system, ap.Beam) else mp_string

    def phi(i, xi, derivative=0):
        with mpmath.workdps(30):
            return np.array([float(mp_shape(i, x, derivative)) for x in np.atleast_1d(xi)])

    return phi


def integrate_tiny(system, schedule, f0, fdot0, h):
    """The coupled Eq. 7 / Eq. 35 from (f0, fdot0) by DOP853 (rtol 1e-12) at t = k h, k = 0..6."""
    case = ap.Case(system, schedule, f0, fdot0, 6 * h)
    return ap.integrate(case, K * h, method="DOP853", rtol=1e-12)


# --------------------------------------------------------------------------------------------
# modes_from_deflection


@pytest.mark.parametrize("name", DEFLECTION_CASES)
def test_deflection_round_trip_and_shares(name, mp_cantilever, mp_string):
    """Reference: u_obs = L0^e Σ f_i φ_i(ξ_obs) (Eqs. 5a, 34a) with φ_i(ξ_obs) from the textbook
    shapes in mpmath (conftest), ξ_obs = 1 (beam tip) or 1/2 (tether middle); each mode i must
    carry deflection · mix_i / sum(mix). Solution.of must report the deflection given at t = 0."""
    system, schedule, deflection, velocity, mix = DEFLECTION_CASES[name]
    f0, fdot0 = ap.modes_from_deflection(system, schedule, deflection, velocity, mix)
    n = len(mix)
    assert f0.shape == fdot0.shape == (n,)
    case = ap.Case(system, schedule, f0, fdot0, 1.0)
    reported = ap.Solution.of(case, np.array([0.0]), f0[:, None], fdot0[:, None]).deflection
    assert reported.shape == (1,)
    assert math.isclose(reported[0], deflection, rel_tol=1e-13)
    phi = reference_shape(system, mp_cantilever, mp_string)
    L0, e = schedule.L0, system.length_exponent
    per_mode = np.array([L0**e * f0[i] * phi(i + 1, system.observed_xi)[0] for i in range(n)])
    shares = deflection * np.asarray(mix) / sum(mix)
    np.testing.assert_allclose(per_mode, shares, rtol=0, atol=1e-13 * abs(deflection))
    assert np.all(f0[np.asarray(mix) == 0] == 0)


@pytest.mark.parametrize("name", DEFLECTION_CASES)
def test_deflection_velocity_by_direct_integration(name, mp_cantilever, mp_string):
    """Reference: the case from (f0, fdot0) integrated by DOP853 (rtol 1e-12) at t = k h, h = 1/200
    of the fastest period, the observed deflection (Solution.deflection: beam tip, tether middle)
    differentiated at t = 0 by the 7-point one-sided stencil; it must be the velocity given, and
    mode i's part of it, d/dt [L^e f_i φ_i(ξ_obs)] (φ_i(ξ_obs) from the mpmath shapes), must be
    velocity · mix_i / sum(mix)."""
    system, schedule, deflection, velocity, mix = DEFLECTION_CASES[name]
    f0, fdot0 = ap.modes_from_deflection(system, schedule, deflection, velocity, mix)
    n = len(mix)
    h = fastest_period(system, schedule, n) / 200
    solution = integrate_tiny(system, schedule, f0, fdot0, h)
    observed_rate = rate_at_zero(solution.deflection, h)
    assert math.isclose(observed_rate, velocity, rel_tol=1e-6)
    phi = reference_shape(system, mp_cantilever, mp_string)
    at_obs = np.array([phi(i + 1, system.observed_xi)[0] for i in range(n)])
    per_mode = solution.length**system.length_exponent * solution.f * at_obs[:, None]
    np.testing.assert_allclose(rate_at_zero(per_mode, h), velocity * np.asarray(mix) / sum(mix),
                               rtol=0, atol=1e-6 * abs(velocity))


@pytest.mark.parametrize("name", ap.CASE_NAMES)
def test_deflection_rate_by_direct_integration(name):
    """initial.deflection_rate of the paper's cases. Reference: the case integrated by DOP853
    (rtol 1e-12) at t = k h, h = 1/200 of the fastest period, its observed deflection differentiated
    at t = 0 by the 7-point stencil; and by hand, the paper's initial conditions (ḟ_i(0) = (V/L_i),
    b, c/2L_i² times f_io for the beams, c/2 for the tether) start the observed point moving at
    (L̇/2L) u for the beams (e = -1/2) and (c/2) u for the tether (e = 0)."""
    case = ap.paper_case(name)
    h = fastest_period(case.system, case.schedule, case.n) / 200
    solution = integrate_tiny(case.system, case.schedule, case.f0, case.fdot0, h)
    rate = deflection_rate(case)
    assert math.isclose(rate, rate_at_zero(solution.deflection, h), rel_tol=1e-6)
    u, L = solution.deflection[0], case.schedule.L0
    by_hand = 3.5e-4 / 2 * u if name == "tether" else 0.5 * float(case.schedule.rate(0.0)) / L * u
    assert math.isclose(rate, by_hand, rel_tol=1e-12)


def test_deflection_velocity_at_rest_tip_of_deploying_beam():
    """Reference: the integrated tip deflection (DOP853, 7-point stencil) of a deploying beam
    started by velocity=0 stays stationary at t = 0, although ḟ(0) ≠ 0: the tip deflection
    L^(-1/2) Σ f_i φ̂_i(1) would otherwise change as L grows (ḟ_i = -e (L̇/L) f_i = (L̇/2L) f_i)."""
    f0, fdot0 = ap.modes_from_deflection(BEAM, UNIFORM, 0.1, 0.0, (1.0, 0.5))
    relative_rate = UNIFORM.V / UNIFORM.L0
    np.testing.assert_allclose(fdot0, 0.5 * relative_rate * f0, rtol=1e-14)
    h = fastest_period(BEAM, UNIFORM, 2) / 200
    solution = integrate_tiny(BEAM, UNIFORM, f0, fdot0, h)
    # scale: what the tip velocity would be with ḟ = 0, -(L̇/2L) u_tip
    assert abs(rate_at_zero(solution.deflection, h)) < 1e-6 * 0.5 * relative_rate * 0.1


# --------------------------------------------------------------------------------------------
# modes_from_shape

SERIES_CASES = {
    "beam uniform, 3 modes": (BEAM, UNIFORM, [0.08, -0.01, 0.004], [0.02, 0.3, -0.5]),
    "beam square-linear, 5 modes": (BEAM, SQUARE, [0.05, 0.02, -0.003, 0.001, 4e-4],
                                    [-0.2, 0.1, 0.05, 0.0, -0.02]),
    "tether retrieval, 4 modes": (TETHER, RETRIEVAL, [40.0, -8.0, 3.0, 1.0],
                                  [0.05, -0.02, 0.01, 0.03]),
}


def material_velocity(system, schedule, f, fdot, y0, dt):
    """The transverse velocity (m/s) of the material at y0 (m, at t = 0) in the prescribed motion
    f(t) = f + ḟ t: d/dt u(y(t), t) with y(t) = y0 + L(t) - L0 (the material moves out at L̇),
    by the 7-point one-sided stencil on the side where y(t) stays in [0, L(t)]."""
    y0 = np.atleast_1d(np.asarray(y0, dtype=float))
    step = dt if float(schedule.rate(0.0)) > 0 else -dt
    samples = []
    for k in K:
        t = k * step
        L = float(schedule.length(t))
        xi = np.clip((y0 + L - schedule.L0) / L, 0.0, 1.0)
        samples.append(system.displacement(np.asarray(f) + np.asarray(fdot) * t, L, xi))
    return rate_at_zero(np.array(samples).T, step)


def series_functions(system, schedule, f, fdot):
    """shape(y) = u(y, 0) and velocity(y), the material velocity, of the exact n-mode motion
    f + ḟ t (differenced over 1e-3 of L0 / |L̇|)."""
    L0 = schedule.L0
    dt = 1e-3 * L0 / abs(float(schedule.rate(0.0)))

    def shape(y):
        return system.displacement(np.asarray(f, dtype=float), L0, np.clip(y / L0, 0.0, 1.0))

    def velocity(y):
        return material_velocity(system, schedule, f, fdot, y, dt)

    return shape, velocity


@pytest.mark.parametrize("name", SERIES_CASES)
def test_shape_exact_series_recovered(name):
    """Reference: a shape and velocity profile that are exactly the n-mode series of chosen
    (f, ḟ): u = L0^e Σ f_i φ_i(y/L0) and the material velocity of the motion f + ḟ t, by a 7-point
    difference along y(t) = y0 + L(t) - L0 (not the formula of initial.py). modes_from_shape must
    return (f, ḟ) to 1e-10."""
    system, schedule, f, fdot = SERIES_CASES[name]
    shape, velocity = series_functions(system, schedule, f, fdot)
    f0, fdot0 = ap.modes_from_shape(system, schedule, shape, velocity, n=len(f))
    scale = max(np.abs(fdot).max(), abs(float(schedule.rate(0.0))) / schedule.L0
                * np.abs(f).max())
    np.testing.assert_allclose(f0, f, rtol=0, atol=1e-10 * np.abs(f).max())
    np.testing.assert_allclose(fdot0, fdot, rtol=0, atol=1e-10 * scale)


def test_shape_exact_series_with_more_modes_than_it_has():
    """Reference: the 2-mode series of chosen f (as above) asked for n = 6: the orthonormality of
    Eq. 6a makes modes 3..6 exactly 0 (to 1e-10 of f), and at rest the first two f unchanged."""
    f = [0.05, -0.02]
    shape, _ = series_functions(BEAM, UNIFORM, f, [0.0, 0.0])
    f0, _ = ap.modes_from_shape(BEAM, UNIFORM, shape, n=6)
    np.testing.assert_allclose(f0, f + [0.0] * 4, rtol=0, atol=1e-11)


def test_shape_beam_tip_load_projection(mp_cantilever):
    """Reference: the static cantilever shape under a tip load, u = d ξ²(3 - ξ)/2 (ξ = y/L0,
    u(L0) = d), projected on the textbook shapes of Eq. 6a (cosh - cos - σ(sinh - sin), σ of
    Eq. 6b, conftest's mp_cantilever): f_i = L0^(1/2) ∫ u φ̂_i dξ by mpmath.quad at 30 digits."""
    d, L0, n = 0.1, UNIFORM.L0, 6
    f0, _ = ap.modes_from_shape(BEAM, UNIFORM, lambda y: d * (y / L0) ** 2 * (3 - y / L0) / 2,
                                n=n)
    with mpmath.workdps(30):
        reference = [float(mpmath.sqrt(L0) * mpmath.quad(
            lambda x, i=i: d * x**2 * (3 - x) / 2 * mp_cantilever(i, x), [0, 1])) for i in
            range(1, n + 1)]
    np.testing.assert_allclose(f0, reference, rtol=1e-10, atol=1e-13)


def test_shape_tether_parabola_projection():
    """Reference: u = 4 d ξ(1 - ξ) projected on √2 sin(iπξ) (Eq. 34b) in closed form,
    f_i = ∫ u √2 sin(iπξ) dξ = 16 √2 d / (iπ)³ for odd i, 0 for even i."""
    d, L0, n = 25.0, RETRIEVAL.L0, 7
    f0, _ = ap.modes_from_shape(TETHER, RETRIEVAL, lambda y: 4 * d * (y / L0) * (1 - y / L0),
                                n=n)
    i = np.arange(1, n + 1)
    reference = np.where(i % 2 == 1, 16 * math.sqrt(2) * d / (i * math.pi) ** 3, 0.0)
    np.testing.assert_allclose(f0, reference, rtol=0, atol=1e-12 * d)


def material_rates(system, schedule, f0, fdot0, y0, n_period):
    """The material velocity at y0 of the case from (f0, fdot0), by DOP853 (rtol 1e-12) at
    t = k h (h = 1/200 of the n_period-th mode's period) and the 7-point stencil along
    y(t) = y0 + L(t) - L0, with u from system.displacement(f(t), L(t), y(t)/L(t))."""
    h = fastest_period(system, schedule, n_period) / 200
    solution = integrate_tiny(system, schedule, f0, fdot0, h)
    y0 = np.asarray(y0, dtype=float)
    samples = []
    for k in K:
        L = solution.length[k]
        xi = np.clip((y0 + L - schedule.L0) / L, 0.0, 1.0)
        samples.append(system.displacement(solution.f[:, k], L, xi))
    return rate_at_zero(np.array(samples).T, h)


@pytest.mark.parametrize("name", ["beam uniform, 3 modes", "tether retrieval, 4 modes"])
def test_shape_velocity_is_material_velocity(name):
    """Reference: direct integration. The case from modes_from_shape's (f0, fdot0) integrated by
    DOP853 (rtol 1e-12) for tiny times, u(y(t), t) followed along material paths y(t) = y0 +
    L(t) - L0 and differentiated at t = 0 (7-point stencil): it must equal the velocity profile
    given, w(y0) = ∂u/∂t + L̇ ∂u/∂y, at several y0 (exact-series profile, built as above)."""
    system, schedule, f, fdot = SERIES_CASES[name]
    shape, velocity = series_functions(system, schedule, f, fdot)
    f0, fdot0 = ap.modes_from_shape(system, schedule, shape, velocity, n=len(f))
    y0 = schedule.L0 * np.array([0.1, 0.3, 0.5, 0.77, 1.0])
    given = velocity(y0)
    measured = material_rates(system, schedule, f0, fdot0, y0, len(f))
    np.testing.assert_allclose(measured, given, rtol=0, atol=1e-6 * np.abs(given).max())
    # the partial ∂u/∂t alone (ḟ without the convective term) would be far off
    partial = system.displacement(fdot0, schedule.L0, y0 / schedule.L0)
    assert np.abs(partial - given).max() > 1e-3 * np.abs(given).max()


def gauss(nodes=80):
    x, w = np.polynomial.legendre.leggauss(nodes)
    return (x + 1) / 2, w / 2


def test_shape_non_series_velocity_is_least_squares(mp_cantilever):
    """Reference: direct integration and mpmath. For the tip-load shape of a deploying beam with
    the non-series velocity profile w = v ξ² (ξ = y/L0), the material velocity of the 4-mode case
    (DOP853 + 7-point stencil along material paths, at 80 Gauss-Legendre nodes) must have the
    projections of w: ∫ w_case φ̂_i dξ = ∫ w φ̂_i dξ, the right side by mpmath.quad at 30 digits
    on the textbook Eq. 6a (conftest), the left by the 80-node rule with the same φ̂_i."""
    d, v, L0, n = 0.1, 0.04, UNIFORM.L0, 4
    f0, fdot0 = ap.modes_from_shape(BEAM, UNIFORM,
                                    lambda y: d * (y / L0) ** 2 * (3 - y / L0) / 2,
                                    lambda y: v * (y / L0) ** 2, n=n)
    xi, weights = gauss()
    measured = material_rates(BEAM, UNIFORM, f0, fdot0, xi * L0, n)
    with mpmath.workdps(30):
        phi = np.array([[float(mp_cantilever(i, x)) for x in xi] for i in range(1, n + 1)])
        reference = [float(mpmath.quad(lambda x, i=i: v * x**2 * mp_cantilever(i, x), [0, 1]))
                     for i in range(1, n + 1)]
    np.testing.assert_allclose(phi @ (weights * measured), reference, rtol=0, atol=1e-7 * v)


def test_shape_at_rest_on_deploying_beam():
    """Reference: direct integration. A 1-mode shape on a deploying beam at rest (velocity None):
    ḟ must be nonzero (mode 1's shape, carried out through the clamp at L̇, is not a mode of the
    longer beam), and the material velocity of the 20-mode case (DOP853 + 7-point stencil along
    material paths, 80 Gauss-Legendre nodes) must project to 0 on every φ̂_i (the least-squares
    fit of w = 0) and be ~0 pointwise: rms below 1 % and max below 3 % of L̇ max|∂u/∂y|. What is
    left is the part of L̇ ∂u/∂y outside the span of the 20 modes, largest near the clamp, where
    (1 - ξ) φ̂_1' does not meet φ̂'(0) = 0. With ḟ = 0 instead the rms is 10 times larger."""
    n, L0, V = 20, UNIFORM.L0, UNIFORM.V
    f = np.zeros(n)
    f[0] = 0.1
    shape, _ = series_functions(BEAM, UNIFORM, f[:1], [0.0])
    f0, fdot0 = ap.modes_from_shape(BEAM, UNIFORM, shape, None, n=n)
    np.testing.assert_allclose(f0, f, rtol=0, atol=1e-11)
    assert np.abs(fdot0).max() > 0.1 * V / L0 * 0.1
    xi, weights = gauss()
    slope = np.abs(ap.cantilever_shape(1, np.linspace(0, 1, 1001), 1)).max() * 0.1 / L0**1.5
    scale = V * slope    # L̇ max |∂u/∂y|, u = L0^(-1/2) 0.1 φ̂_1(y/L0)
    measured = material_rates(BEAM, UNIFORM, f0, fdot0, xi * L0, n)
    phi = np.array([ap.cantilever_shape(i, xi) for i in range(1, n + 1)])
    np.testing.assert_allclose(phi @ (weights * measured), 0.0, rtol=0, atol=1e-6 * scale)
    rms = math.sqrt(weights @ measured**2)
    assert rms < 0.01 * scale
    assert np.abs(measured).max() < 0.03 * scale
    naive = material_rates(BEAM, UNIFORM, f0, np.zeros(n), xi * L0, n)
    assert math.sqrt(weights @ naive**2) > 10 * rms


# --------------------------------------------------------------------------------------------
# error paths


def shape_ok(y):
    return 0.01 * y


@pytest.mark.parametrize("kwargs, match", [
    ({"mix": (1.0, -1.0)}, "mix must have a nonzero sum"),
    ({"mix": (0.0,)}, "mix must have a nonzero sum"),
    ({"mix": (1.0,) * 21}, r"len\(mix\) must be an integer in \[1, 20\]"),
    ({"mix": ()}, "mix must be a non-empty"),
    ({"mix": (1.0, float("nan"))}, "mix must be"),
    ({"deflection": float("nan")}, "deflection must be a finite"),
    ({"deflection": float("inf")}, "deflection must be a finite"),
    ({"velocity": float("-inf")}, "velocity must be a finite"),
    ({"system": "beam"}, "system must be a Beam, a Tether or another System"),
    ({"schedule": 2.0}, "schedule must be a Uniform"),
])
def test_deflection_errors(kwargs, match):
    """Reference: the documented input ranges; each ValueError names the parameter."""
    arguments = {"system": BEAM, "schedule": UNIFORM, "deflection": 0.1, "velocity": 0.0,
                 "mix": (1.0,), **kwargs}
    with pytest.raises(ValueError, match=match):
        ap.modes_from_deflection(**arguments)


@pytest.mark.parametrize("mix, modes", [((1.0, 1.0), "2"), ((1.0, 0.0, 1.0, 2.0), "4"),
                                        ((1.0, 1.0, 0.0, 1.0), "2, 4")])
def test_deflection_even_tether_mode_refused(mix, modes):
    """Reference: φ_i(1/2) = √2 sin(iπ/2) = 0 for even i (Eq. 34b): an even tether mode cannot
    carry a share of the midpoint deflection."""
    with pytest.raises(ValueError, match=rf"mix must be 0 for mode\(s\) {modes}:"):
        ap.modes_from_deflection(TETHER, RETRIEVAL, 10.0, 0.0, mix)


@pytest.mark.parametrize("kwargs, match", [
    ({"shape": 0.1}, "shape must be a function"),
    ({"shape": lambda y: np.nan * y}, r"shape\(y\) must return a finite number"),
    ({"shape": lambda y: np.where(y > 1.0, np.inf, 0.0)}, r"shape\(y\) must return a finite"),
    ({"velocity": "fast"}, "velocity must be a function"),
    ({"velocity": lambda y: np.nan * y}, r"velocity\(y\) must return a finite number"),
    ({"n": 0}, r"n must be an integer in \[1, 20\]"),
    ({"n": 21}, r"n must be an integer in \[1, 20\]"),
    ({"n": 2.5}, r"n must be an integer in \[1, 20\]"),
    ({"n": 3.0}, r"n must be an integer in \[1, 20\]"),
    ({"n": True}, r"n must be an integer in \[1, 20\]"),
    ({"system": None}, "system must be a Beam, a Tether or another System"),
    ({"schedule": None}, "schedule must be a Uniform"),
])
def test_shape_errors(kwargs, match):
    """Reference: the documented input ranges; each ValueError names the parameter."""
    arguments = {"system": BEAM, "schedule": UNIFORM, "shape": shape_ok, "velocity": None,
                 "n": 3, **kwargs}
    with pytest.raises(ValueError, match=match):
        ap.modes_from_shape(**arguments)


# --------------------------------------------------------------------------------------------
# a deflection at another point (at), and the slope of a state


@pytest.mark.parametrize("system, schedule, at, mix", [
    (TETHER, RETRIEVAL, 0.25, (0.0, 1.0)),        # mode 2 from its antinode
    (TETHER, RETRIEVAL, 0.3, (1.0, 2.0, -1.0)),
    (BEAM, UNIFORM, 0.5, (1.0, 1.0)),
    (BEAM, SQUARE, 0.8, (2.0, 0.0, 1.0)),
])
def test_a_deflection_and_velocity_at_a_point(system, schedule, at, mix, mp_cantilever,
                                              mp_string):
    """Reference: the mpmath shapes (conftest) at ξ = at, u(ξL) = L^e Σ f_i φ_i(ξ) (Eqs. 5a, 34a)
    carrying deflection · mix_i/sum(mix) per mode; and the case integrated by DOP853 (rtol
    1e-12), u(at·L, t) at that fixed ξ differentiated at t = 0 by the 7-point stencil: the
    velocity given."""
    deflection, velocity = 0.04, -0.3
    f0, fdot0 = ap.modes_from_deflection(system, schedule, deflection, velocity, mix, at=at)
    phi = reference_shape(system, mp_cantilever, mp_string)
    L0, e = schedule.L0, system.length_exponent
    per_mode = np.array([L0**e * f0[i] * phi(i + 1, at)[0] for i in range(len(mix))])
    np.testing.assert_allclose(per_mode, deflection * np.asarray(mix) / sum(mix), rtol=0,
                               atol=1e-13 * deflection)
    h = fastest_period(system, schedule, len(mix)) / 200
    solution = integrate_tiny(system, schedule, f0, fdot0, h)
    at_point = system.displacement(solution.f, solution.length, at)
    assert math.isclose(rate_at_zero(at_point, h), velocity, rel_tol=1e-6)


@pytest.mark.parametrize("at", [0.0, -0.1, 1.01, float("nan"), True])
def test_at_must_lie_on_the_appendage(at):
    with pytest.raises(ValueError, match="at"):
        ap.modes_from_deflection(BEAM, UNIFORM, 0.1, at=at)


def test_a_node_at_the_point_is_refused_naming_at():
    """Reference: √2 sin(2π · 1/2) = 0, mode 2 of a tether has a node at the middle."""
    with pytest.raises(ValueError, match=r"mode\(s\) 2.*node at xi = at = 0.5.*another point"):
        ap.modes_from_deflection(TETHER, RETRIEVAL, 1.0, mix=(1.0, 1.0))


@pytest.mark.parametrize("system, L", [(BEAM, 2.0), (TETHER, 2e4)])
def test_largest_slope_against_finite_differences(system, L):
    """Reference: numpy.gradient of u(y) = system.displacement on 20001 points, for three
    modal states at once (shape (n, 3)) and one (shape (n,))."""
    from appendage.initial import largest_slope

    f = np.array([[0.2, -0.01, 0.0], [0.03, 0.05, 1.0], [0.007, 0.0, -0.2]])
    if system is TETHER:
        f = f * 100.0
    y = np.linspace(0.0, L, 20001)
    reference = [np.abs(np.gradient(system.displacement(f[:, k], L, y / L), y)).max()
                 for k in range(3)]
    np.testing.assert_allclose(largest_slope(system, f, np.full(3, L)), reference, rtol=2e-3)
    assert largest_slope(system, f[:, 0], L) == pytest.approx(reference[0], rel=2e-3)

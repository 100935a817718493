"""The systems' switches: the axial force of an accelerating beam (v of Eq. 1 kept) and the
non-uniform tether tension (Eq. 36c with T(y) from axial equilibrium), by independent routes."""

import dataclasses

import mpmath
import numpy as np
import pytest
from scipy.integrate import quad as scipy_quad
from scipy.integrate import solve_ivp
from scipy.special import roots_legendre

import appendage as ap
from appendage.matrices import beam_axial_matrix, tether_tension_matrices
from conftest import quad, relative_error

BEAM = ap.paper_case("uniform").system
TETHER = ap.paper_case("tether").system
AXIAL_BEAM = ap.Beam(BEAM.EI, BEAM.m, axial_inertia=True)
SWITCHED_TETHERS = {"tether_weight": ap.Tether(550.0, 8.3e-3, 1.16e-3, tether_weight=True),
                    "axial_inertia": ap.Tether(550.0, 8.3e-3, 1.16e-3, axial_inertia=True),
                    "both": ap.Tether(550.0, 8.3e-3, 1.16e-3, True, True)}
ORBIT_TETHER = ap.Tether(550.0, 8.3e-3, 1.16e-3, orbit_stiffness=True)


def switched(case, system):
    """``case`` with ``system`` in place of its own."""
    return dataclasses.replace(case, system=system)


def gauss(count):
    """Gauss-Legendre nodes and weights on [0, 1]."""
    x, w = roots_legendre(count)
    return (x + 1) / 2, w / 2


NODES = 40
"""Gauss-Legendre nodes of the second routes: products of the first four shapes (e^(λξ)-sized
terms with λ ≤ 11, two oscillations) are integrated to round-off."""


def shape_table(shape, modes, x):
    """shape(i, x_k, d) as floats for d = 0, 1, 2, shape (3, modes, len(x)), at 20 digits."""
    with mpmath.workdps(20):
        return np.array([[[float(shape(i, xk, d)) for xk in x] for i in range(1, modes + 1)]
                         for d in (0, 1, 2)])


@pytest.fixture(scope="module")
def beam_table(mp_cantilever):
    """φ̂_i, φ̂_i', φ̂_i'' (i ≤ 3) of the textbook Eq. 6a (mpmath) at the Gauss-Legendre nodes."""
    return shape_table(mp_cantilever, 3, gauss(NODES)[0])


@pytest.fixture(scope="module")
def string_table(mp_string):
    """φ_i, φ_i', φ_i'' (i ≤ 4) of Eq. 34b (mpmath) at the Gauss-Legendre nodes."""
    return shape_table(mp_string, 4, gauss(NODES)[0])


@pytest.fixture(scope="module")
def beam_E(beam_table):
    """E_ij = ∫(1-ξ) φ̂_i' φ̂_j' dξ, i, j ≤ 3, by Gauss-Legendre of the mpmath shapes."""
    x, w = gauss(NODES)
    return (beam_table[1] * w * (1 - x)) @ beam_table[1].T


# (n, i, j), 1-based: diagonal and off-diagonal entries.
ENTRIES = [(8, 1, 1), (8, 8, 8), (8, 1, 8), (8, 8, 3), (3, 2, 3)]


@pytest.mark.parametrize(("n", "i", "j"), ENTRIES)
def test_beam_axial_matrix_matches_mpmath_quad(n, i, j, mp_cantilever):
    """Reference: mpmath.quad at 30 digits of ∫(1-ξ) φ̂_i' φ̂_j' dξ with the textbook shapes of
    Eq. 6a; error ≤ 1e-12 of the largest entry."""
    E = beam_axial_matrix(n)
    with mpmath.workdps(30):
        e = quad(lambda x: (1 - x) * mp_cantilever(i, x, 1) * mp_cantilever(j, x, 1))
    assert abs(E[i - 1, j - 1] - float(e)) <= 1e-12 * np.abs(E).max()


@pytest.mark.parametrize(("n", "i", "j"), ENTRIES)
def test_tether_tension_matrices_match_mpmath_quad(n, i, j, mp_string):
    """Reference: mpmath.quad at 30 digits of ∫(1-ξ) φ_i' φ_j' dξ and ∫(1-ξ²) φ_i' φ_j' dξ with
    φ_i = √2 sin(iπξ); error ≤ 1e-12 of the largest entry."""
    E, W = tether_tension_matrices(n)
    with mpmath.workdps(30):
        e = quad(lambda x: (1 - x) * mp_string(i, x, 1) * mp_string(j, x, 1))
        w = quad(lambda x: (1 - x**2) * mp_string(i, x, 1) * mp_string(j, x, 1))
    assert abs(E[i - 1, j - 1] - float(e)) <= 1e-12 * np.abs(E).max()
    assert abs(W[i - 1, j - 1] - float(w)) <= 1e-12 * np.abs(W).max()


def test_axial_matrix_properties():
    """Reference: E and W are symmetric, E is positive definite (a Gram matrix of φ̂_i' with the
    weight 1 - ξ > 0) and for the string, by u = 1 - ξ, cos²(iπ(1-u)) = cos²(iπu):
    E_ii = 2i²π²∫u cos²(iπu) du = i²π²/2, ∫u² φ_i'² = i²π²/3 + 1/2, W_ii = 2 E_ii - that."""
    E = beam_axial_matrix(20)
    np.testing.assert_allclose(E, E.T, rtol=0, atol=1e-12 * np.abs(E).max())
    assert np.linalg.eigvalsh(E).min() > 0
    Et, W = tether_tension_matrices(20)
    modes = np.arange(1, 21) * np.pi
    np.testing.assert_allclose(np.diag(Et), modes**2 / 2, rtol=1e-13)
    np.testing.assert_allclose(np.diag(W), 2 * modes**2 / 3 - 0.5, rtol=1e-13)
    for M in (Et, W):
        np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12 * np.abs(M).max())


def test_beam_axial_matrix_from_lagrangian_with_v(mp_cantilever, beam_E):
    """Second route, the energy: v of Eq. 1 with u = L^(-1/2) Σ f_i φ̂_i (Eq. 5a) gives
    m L̈ ∫_0^L v dy = (m L̈ / 2L) fᵀ V f, V_ij = ∫_0^1 ∫_0^ξ φ̂_i'(η) φ̂_j'(η) dη dξ, so Lagrange's
    equations gain +(L̈/L) V f: V must be E. V by Gauss-Legendre (30 × 30 nodes) on the triangle,
    η = ξ s, of the mpmath shapes; agreement to 1e-13 of max |E| (measured 5e-15; the package's
    E, 2.4e-14)."""
    x, w = gauss(30)
    xi, s = np.meshgrid(x, x, indexing="ij")
    eta, weight = (xi * s).ravel(), (np.outer(w, w) * xi).ravel()
    with mpmath.workdps(20):
        dphi = np.array([[float(mp_cantilever(i, e, 1)) for e in eta] for i in range(1, 4)])
    V = (dphi * weight) @ dphi.T
    assert np.abs(V - beam_E).max() < 1e-13 * np.abs(beam_E).max()
    assert np.abs(beam_axial_matrix(3) - beam_E).max() < 1e-13 * np.abs(beam_E).max()


def test_beam_axial_matrix_is_galerkin_of_axial_force(beam_table, beam_E):
    """Second route, the PDE: m D²u/Dt² + EI u'''' - (N u')' = 0 with N = -m L̈ (L - y), projected
    on φ_i = L^(-1/2) φ̂_i, adds (1/m L²) ∫φ̂_i (-(N φ̂_j')') dξ = -(L̈/L) G_ij with
    G_ij = -∫φ̂_i ((1-ξ) φ̂_j')' dξ (second derivatives, not integrated by parts) to C: G must be E,
    to 1e-12 (Gauss-Legendre of the mpmath shapes)."""
    x, w = gauss(NODES)
    phi, dphi, ddphi = beam_table
    G = -(phi * w) @ ((1 - x) * ddphi - dphi).T
    assert np.abs(G - beam_E).max() < 1e-12 * np.abs(beam_E).max()


def test_axial_force_is_compression_of_accelerating_deployment():
    """Reference: Newton on the deployed part beyond y, of mass m (L - y), moving axially with
    L̈ > 0: the part inside must push it with m L̈ (L - y), a compression N = -m L̈ (L - y); at the
    root the clamp's force m L̈ L; zero at the free tip; zero in the paper's model."""
    L, accel, xi = 100.0, 0.3, np.array([0.0, 0.25, 1.0])
    N = AXIAL_BEAM.axial_force(L, xi, accel)
    np.testing.assert_allclose(N, -BEAM.m * accel * L * (1 - xi), rtol=1e-15)
    assert N[0] < 0 and N[-1] == 0
    np.testing.assert_array_equal(BEAM.axial_force(L, xi, accel), 0.0)


def test_tether_tension_from_axial_equilibrium():
    """Second route for T(y): the subsatellite, ms L̈ = 3 ms Ω² L - T(L), and each tether element,
    ρ L̈ dη = 3ρΩ² η dη + dT, integrated from the tip by scipy.integrate.quad; the paper's T is
    3 ms Ω² L for every ξ and L̈. Signs: the weight pulls outward (more tension), retrieval at
    L̈ = c² L > 0 less."""
    ms, rho, omega = 550.0, 8.3e-3, 1.16e-3
    L, accel = 20_000.0, 3.5e-4**2 * 20_000.0
    for name, system in SWITCHED_TETHERS.items():
        weight = system.tether_weight
        inertia = accel if system.axial_inertia else 0.0
        for xi in (0.0, 0.3, 1.0):
            load, _ = scipy_quad(lambda eta, w=weight, a=inertia: rho * (3 * omega**2 * w * eta
                                                                        - a), xi * L, L)
            expected = ms * (3 * omega**2 * L - inertia) + load
            assert system.tension(L, xi, accel) == pytest.approx(expected, rel=1e-13), name
    assert SWITCHED_TETHERS["tether_weight"].tension(L, 0.0) > TETHER.tension(L)
    assert SWITCHED_TETHERS["axial_inertia"].tension(L, 0.0, accel) < TETHER.tension(L)
    np.testing.assert_array_equal(TETHER.tension(L, [0.0, 0.5], accel), 3 * ms * omega**2 * L)


@pytest.mark.parametrize("name", SWITCHED_TETHERS)
def test_tether_coefficients_are_eq_36c_with_non_uniform_tension(name, string_table):
    """Second route for the tether: Eq. 36c evaluated literally, C_ij = (1/ρL²) ∫φ_i (-T φ_j'' -
    T' φ_j') dξ with T' = dT/dξ (Gauss-Legendre of the mpmath shapes), the tension written
    from axial equilibrium,
    T = ms (3Ω²L - L̈) + ρ [3Ω² L² (1 - ξ²)/2 - L̈ L (1 - ξ)], each switch keeping its part.
    The switches' change of K must be minus the change of C from the uniform 3 ms Ω² L, at the
    start of the paper's retrieval, to 1e-12 of its largest entry (measured ≤ 4e-14)."""
    case = ap.paper_case("tether")
    system = SWITCHED_TETHERS[name]
    ms, rho, omega, n = 550.0, 8.3e-3, 1.16e-3, 4
    L = case.schedule.length(0.0)
    accel = case.schedule.acceleration(0.0) if system.axial_inertia else 0.0
    weight = 1.0 if system.tether_weight else 0.0

    x, w = gauss(NODES)
    # T - 3 ms Ω² L and its ξ-derivative
    T = -ms * accel + rho * (weight * 1.5 * omega**2 * L**2 * (1 - x**2) - accel * L * (1 - x))
    dT = rho * L * (accel - weight * 3 * omega**2 * L * x)
    phi, dphi, ddphi = string_table
    dC = (phi * w) @ (-T * ddphi - dT * dphi).T / (rho * L**2)
    K_paper, G_paper = TETHER.coefficients(n, case.schedule)(0.0)
    K, G = system.coefficients(n, case.schedule)(0.0)
    np.testing.assert_array_equal(G, G_paper)
    assert np.abs((K_paper - K) - dC).max() < 1e-12 * np.abs(dC).max()


def test_beam_coefficients_gain_the_axial_term():
    """Reference: Eq. 7 with A - E in place of A: K = (L̇/L)² B - (L̈/L)(A - E) - Λ for the
    exponential and square-linear laws (L̈ ≠ 0), G unchanged, to round-off."""
    E = beam_axial_matrix(5)
    for name in ("exponential", "square"):
        schedule = ap.paper_case(name).schedule
        for time in (0.0, 300.0):
            K, G = AXIAL_BEAM.coefficients(5, schedule)(time)
            K0, G0 = BEAM.coefficients(5, schedule)(time)
            _, _, accel = schedule.relative_rates(time)
            np.testing.assert_array_equal(G, G0)
            np.testing.assert_allclose(K - K0, accel * E, rtol=0,
                                       atol=1e-14 * np.abs(K0).max())


def test_energy_balance_with_axial_force(beam_E):
    """Second route along a solution: Lagrange's equations of ℒ/m = ½|ḟ|² + r ḟᵀA f
    + ½ r² fᵀ(B - A) f + ½ a fᵀE f - ½ fᵀΛf (Eqs. 3-5 with v of Eq. 1, r = L̇/L, a = L̈/L,
    A, B of Eqs. 8a, 8b, E from mpmath) keep the energy function h = ḟ·∂ℒ/∂ḟ - ℒ in balance,
    dh/dt = -∂ℒ/∂t. Along DOP853 (rtol 1e-12) of the square-linear law (ṙ = -2r², ȧ = -4ra,
    Λ̇ = -4rΛ) of a beam whose axial term is a third of its stiffness at the start, h(t) - h(0) and
    ∫ -∂ℒ/∂t dt (Simpson on 16001 points) agree to 1e-9 of max |h| (measured 7e-11, Simpson's
    error: 1.2e-9 on 8001 points); h without the v term misses by 0.2 of max |h|."""
    beam = ap.Beam(EI=1.0, m=1.0, axial_inertia=True)
    case = ap.Case(beam, ap.SquareLinear(1.0, 3.2), [1.0, 0.1, 0.01], [0.0, 0.0, 0.0], 10.0)
    t = np.linspace(0.0, 10.0, 16001)
    sol = ap.integrate(case, t, rtol=1e-12, atol=1e-14)
    A, B = ap.beam_matrices(3)
    k, _ = beam.stiffness_law(3)
    L, r, a = case.schedule.relative_rates(t)
    f, fd = sol.f, sol.fdot
    quadratic = lambda M, x, y: np.einsum("it,ij,jt->t", x, M, y)  # noqa: E731
    lam_f = k[:, None] / L**4 * f
    paper_h = (0.5 * (fd * fd).sum(0) - 0.5 * r**2 * quadratic(B - A, f, f)
               + 0.5 * (f * lam_f).sum(0))
    h = paper_h - 0.5 * a * quadratic(beam_E, f, f)
    dL_dt = (-2 * r**2 * quadratic(A, fd, f) - 2 * r**3 * quadratic(B - A, f, f)
             - 2 * r * a * quadratic(beam_E, f, f) + 2 * r * (f * lam_f).sum(0))
    dt = t[1] - t[0]
    simpson = np.concatenate([[0.0], np.cumsum((dL_dt[:-2:2] + 4 * dL_dt[1:-1:2] + dL_dt[2::2])
                                               * dt / 3)])
    assert np.abs(h[::2] - h[0] + simpson).max() < 1e-9 * np.abs(h).max()
    assert np.abs(paper_h[::2] - paper_h[0] + simpson).max() > 0.1 * np.abs(h).max()


def diagonal_ode(case, t):
    """(f, ḟ) by DOP853 (rtol 1e-12) of the uncoupled ODE f̈_i = K_ii f_i + G_ii ḟ_i, with K, G
    from ``case.system.coefficients`` (switches included): what the closed forms must solve."""
    n = case.n
    coefficients = case.system.coefficients(n, case.schedule)

    def rhs(time, y):
        K, G = coefficients(time)
        return np.concatenate([y[n:], np.diag(K) * y[:n] + np.diag(G) * y[n:]])

    scale = max(np.abs(case.f0).max(), np.abs(case.fdot0).max())
    result = solve_ivp(rhs, (0.0, t[-1]), np.concatenate([case.f0, case.fdot0]), method="DOP853",
                       t_eval=t, rtol=1e-12, atol=1e-14 * scale)
    assert result.success, result.message
    return result.y[:n], result.y[n:]


# Closed forms with switches on, and the windows over which they are checked: the exponential beam
# from L = 20 m, where z_i = β_ie τ_e falls from 48 to 0.6 (mode 1) in 300 s; the paper's square
# case over 10 s; the paper's tether retrieval over the whole 5000 s; a tether with its weight
# retrieved at c = 2.5e-3 1/s (c² > 6Ω² W_ii / (1 + 4h_i) for modes 1-3: real orders) for 500 s,
# and one with the orbit stiffness at the same rate (ν_i² = 1 + 4h_i - 4(Ω/c)² > 0).
SWITCHED_CLOSED_FORMS = {
    "exponential beam": (ap.Case(AXIAL_BEAM, ap.Exponential(20.0, 7.29e-3), [0.2, 0.03, 0.007],
                                 [0.0, 0.1, -0.05], 300.0), 300.0),
    "square beam": (switched(ap.paper_case("square"), AXIAL_BEAM), 10.0),
    "tether retrieval": (switched(ap.paper_case("tether"), SWITCHED_TETHERS["axial_inertia"]),
                         5000.0),
    "fast tether retrieval with weight": (
        ap.Case(SWITCHED_TETHERS["tether_weight"], ap.Exponential(20_000.0, -2.5e-3),
                [50.0, 10.0, 2.0], [0.0625, 0.0125, -0.0025], 500.0), 500.0),
    "fast tether retrieval with orbit stiffness": (
        ap.Case(ORBIT_TETHER, ap.Exponential(20_000.0, -2.5e-3),
                [50.0, 10.0, 2.0], [0.0625, 0.0125, -0.0025], 500.0), 500.0),
}


@pytest.mark.parametrize("name", SWITCHED_CLOSED_FORMS)
def test_switched_closed_forms_solve_the_switched_uncoupled_ode(name):
    """Reference: ``diagonal_ode`` (the diagonal of the switched Eq. 7 / 35), 41 times. The closed
    form with modified orders (exponential beam ν = (B_ii + E_ii)^½/2; square D_ii + E_ii/4;
    tether h_i + E_ii and 3Ω² - c²; tether weight ν² - 6(Ω/c)² W_ii; orbit stiffness
    ν² - 4(Ω/c)²) agrees to 1e-8 of each
    mode's peak (measured ≤ 1.2e-10); the paper's closed form misses the switched ODE by 0.27,
    0.13, 2.0 and 0.62 of the peak (tolerance 0.01)."""
    case, stop = SWITCHED_CLOSED_FORMS[name]
    t = np.linspace(0.0, stop, 41)
    f, fdot = diagonal_ode(case, t)
    solution = ap.uncoupled(case, t)
    assert np.all(relative_error(solution.f, f) < 1e-8)
    assert np.all(relative_error(solution.fdot, fdot) < 1e-8)
    paper_model = dataclasses.replace(case.system, **{
        name: False for name in case.system.switches})
    paper = ap.uncoupled(switched(case, paper_model), t)
    assert relative_error(paper.f, f).max() > 1e-2


def test_switched_bessel_orders(beam_E):
    """Reference: the orders written out. Exponential beam: ν_i = (B_ii + E_ii)^½ / 2 with E from
    mpmath. Tether, axial_inertia: ν_i = (1 + 4(i²π²/3 + i²π²/2))^½ and
    z_i = (2/c) iπ (ms (3Ω² - c²) / ρ L_o)^½ (L_o/L)^½."""
    case = switched(ap.paper_case("exponential"), AXIAL_BEAM)
    nu, _ = ap.bessel_arguments(case, [0.0])
    np.testing.assert_allclose(nu, np.sqrt(np.diag(ap.beam_matrices(3)[1]) + np.diag(beam_E)) / 2,
                               rtol=1e-13)
    case = switched(ap.paper_case("tether"), SWITCHED_TETHERS["axial_inertia"])
    t = np.array([0.0, 2500.0])
    nu, z = ap.bessel_arguments(case, t)
    i = np.arange(1, 4)
    ms, rho, omega, c, L0 = 550.0, 8.3e-3, 1.16e-3, 3.5e-4, 20_000.0
    np.testing.assert_allclose(nu, np.sqrt(1 + 4 * (i**2 * np.pi**2 / 3 + i**2 * np.pi**2 / 2)),
                               rtol=1e-13)
    kappa = 2 / c * i * np.pi * np.sqrt(ms * (3 * omega**2 - c**2) / (rho * L0))
    np.testing.assert_allclose(z, np.outer(kappa, np.exp(c * t / 2)), rtol=1e-12)


def test_square_exact_with_axial_inertia_matches_integration():
    """Reference: integrate (DOP853, rtol 1e-12) of the switched Eq. 7 over the first 10 s of the
    square case, 201 times: Eq. 29 with D + E/4 agrees to 1e-8 of each mode's peak (measured
    ≤ 2e-10); the paper's D misses by 0.13 (tolerance 0.01)."""
    case = switched(ap.paper_case("square"), AXIAL_BEAM)
    t = np.linspace(0.0, 10.0, 201)
    exact, numerical = ap.square_exact(case, t), ap.integrate(case, t, rtol=1e-12)
    assert np.all(relative_error(exact.f, numerical.f) < 1e-8)
    assert np.all(relative_error(exact.fdot, numerical.fdot) < 1e-8)
    paper = ap.square_exact(ap.paper_case("square"), t)
    assert relative_error(paper.f, numerical.f).max() > 1e-2


def test_uniform_beam_unchanged_by_axial_inertia():
    """Reference: the paper's model. L̈ = 0 in uniform deployment, so the axial force vanishes:
    integrate and both closed forms give bitwise the same numbers with the switch on."""
    case = ap.paper_case("uniform")
    on = switched(case, AXIAL_BEAM)
    t = np.linspace(0.0, 0.5, 11)
    for solve in (ap.integrate, ap.uncoupled,
                  lambda c, times: ap.uncoupled(c, times, form="asymptotic")):
        a, b = solve(case, t), solve(on, t)
        np.testing.assert_array_equal(a.f, b.f)
        np.testing.assert_array_equal(a.fdot, b.fdot)


@pytest.mark.parametrize("name", ap.CASE_NAMES)
def test_switches_off_are_the_paper_model(name):
    """Reference: Eq. 7 / Eq. 35 as printed, K = (L̇/L)² B - (L̈/L) A - diag(k/L^p),
    G = -2 (L̇/L) A, bitwise, at 5 times; the defaults are False and equal the explicit False."""
    case = ap.paper_case(name)
    system = case.system
    assert system.is_paper_model
    explicit = (ap.Tether(550.0, 8.3e-3, 1.16e-3, tether_weight=False, axial_inertia=False,
                          orbit_stiffness=False)
                if name == "tether" else ap.Beam(3798.0, 0.599, axial_inertia=False))
    assert system == explicit
    A, B = system.matrices(4)
    k, p = system.stiffness_law(4)
    coefficients = system.coefficients(4, case.schedule)
    for time in np.linspace(0.0, case.t_end, 5):
        L, rate, accel = case.schedule.relative_rates(time)
        K, G = coefficients(time)
        np.testing.assert_array_equal(K, rate**2 * B - accel * A - np.diag(k / L**p))
        np.testing.assert_array_equal(G, -2.0 * rate * A)


def test_stiffness_law_is_the_bare_law_with_switches():
    """Reference: the paper's bare diagonals k_i / L^p (Eqs. 8c, 36c with T = 3 ms Ω² L), which the
    switches leave unchanged."""
    for system in (*SWITCHED_TETHERS.values(), ORBIT_TETHER):
        for a, b in zip(system.stiffness_law(3), TETHER.stiffness_law(3), strict=True):
            np.testing.assert_array_equal(a, b)
    for a, b in zip(AXIAL_BEAM.stiffness_law(3), BEAM.stiffness_law(3), strict=True):
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("bad", [1, 0, 1.0, "True", None, [True]])
def test_bad_switch_values(bad):
    """Switches must be True or False: anything else is a ValueError naming the switch."""
    with pytest.raises(ValueError, match="axial_inertia"):
        ap.Beam(3798.0, 0.599, axial_inertia=bad)
    for name in ("tether_weight", "axial_inertia", "orbit_stiffness"):
        with pytest.raises(ValueError, match=name):
            ap.Tether(550.0, 8.3e-3, 1.16e-3, **{name: bad})
    assert ap.Beam(3798.0, 0.599, axial_inertia=np.True_).axial_inertia is True


@pytest.mark.parametrize("name", ["tether_weight", "both"])
def test_no_closed_form_with_tether_weight(name):
    """The tether's weight leaves no closed form: uncoupled and bessel_arguments say so, naming
    the switch and the imaginary order of Eq. 40a with the weight's stiffness (3Ω²/2) W_11,
    ν_1² = 1 + 4h_1 - 6 (Ω/c)² W_11 = 1 + 4π²/3 - 6 (Ω/c)² (2π²/3 - 1/2) (weight alone);
    integrate still solves the case."""
    case = switched(ap.paper_case("tether"), SWITCHED_TETHERS[name])
    if name == "tether_weight":
        order = 1 + 4 * np.pi**2 / 3 - 6 * (1.16e-3 / 3.5e-4) ** 2 * (2 * np.pi**2 / 3 - 0.5)
        with pytest.raises(ValueError, match=f"nu_1\\^2 = {order:.4g} "):
            ap.uncoupled(case, [0.0])
    for form in ("bessel", "asymptotic"):
        with pytest.raises(ValueError, match="tether_weight"):
            ap.uncoupled(case, [0.0, 1.0], form=form)
    with pytest.raises(ValueError, match="tether_weight"):
        ap.bessel_arguments(case, [0.0])
    assert np.all(np.isfinite(ap.integrate(case, np.linspace(0.0, 100.0, 11)).deflection))


def test_no_closed_form_with_orbit_stiffness():
    """The orbit stiffness Ω² on Table 2's retrieval makes the order of Eq. 40a imaginary,
    ν_1² = 1 + 4π²/3 - 4 (Ω/c)² (written out): uncoupled says so, naming the switch, where it
    would otherwise return the paper's form unchanged."""
    case = switched(ap.paper_case("tether"), ORBIT_TETHER)
    order = 1 + 4 * np.pi**2 / 3 - 4 * (1.16e-3 / 3.5e-4) ** 2
    with pytest.raises(ValueError, match=f"orbit_stiffness=True .* nu_1\\^2 = {order:.4g} "):
        ap.uncoupled(case, [0.0])
    assert not ap.closed_form(case).available


def test_no_closed_form_without_tension():
    """With axial_inertia, retrieval faster than c² = 3Ω² leaves no uniform tension
    ms (3Ω² - c²) L: a ValueError, not a NaN order."""
    case = ap.Case(SWITCHED_TETHERS["axial_inertia"], ap.Exponential(20_000.0, -2.1e-3),
                   [1.0], [0.0], 100.0)
    with pytest.raises(ValueError, match="axial_inertia"):
        ap.uncoupled(case, [0.0])


class _Frozen:
    """A length law held at ``L`` (L̇ = L̈ = 0): the frozen system of a given length."""

    def __init__(self, L):
        self.L = L

    def relative_rates(self, time):
        return self.L, 0.0, 0.0


@pytest.mark.parametrize("L", [3475.5, 20_000.0])
def test_orbit_stiffness_frozen_frequencies_are_omega_squared_plus_Omega_squared(L):
    """Reference: the closed form. At constant L, Eq. 35 with the out-of-plane gravity gradient
    (Hill's z̈ = -Ω² z on every element) is f̈ = -(ω_i² + Ω²) f, ω_i² = 3 ms Ω² i²π² / (ρ L):
    K is that diagonal to round-off (a few ulps of ω_5² ≈ 0.3 1/s²), G = 0; with the switch off,
    K is -ω_i² only."""
    ms, rho, omega, n = 550.0, 8.3e-3, 1.16e-3, 5
    i = np.arange(1, n + 1)
    omega_sq = 3 * ms * omega**2 * (i * np.pi) ** 2 / (rho * L)
    K, G = ORBIT_TETHER.coefficients(n, _Frozen(L))(0.0)
    np.testing.assert_allclose(K, -np.diag(omega_sq + omega**2), rtol=0, atol=8 * 2.2e-16
                               * omega_sq.max())
    np.testing.assert_array_equal(G, 0.0)
    K_paper, _ = TETHER.coefficients(n, _Frozen(L))(0.0)
    np.testing.assert_allclose(K - K_paper, -omega**2 * np.eye(n), rtol=0,
                               atol=8 * 2.2e-16 * omega_sq.max())
    assert not ORBIT_TETHER.is_paper_model
    np.testing.assert_array_equal(ORBIT_TETHER.tension(L, [0.0, 1.0]), TETHER.tension(L))


def test_orbit_stiffness_solve_matches_dop853_with_the_term_by_hand():
    """Reference: DOP853 (rtol 1e-11) of the paper's Eq. 35, coefficients of the paper's model,
    with -Ω² f added by hand, over the paper's retrieval (5000 s, 51 times): the package's
    solve (Magnus at rtol 1e-10) agrees to 1e-7 of the peak midpoint deflection (both errors
    ~1e-9 of it); the paper's model differs from it by more than 1 % of the peak."""
    paper = ap.paper_case("tether")
    case = switched(paper, ORBIT_TETHER)
    t = np.linspace(0.0, paper.t_end, 51)
    n, omega = paper.n, ORBIT_TETHER.Omega
    coefficients = TETHER.coefficients(n, paper.schedule)

    def rhs(time, y):
        K, G = coefficients(time)
        f, fdot = y[:n], y[n:]
        return np.concatenate([fdot, K @ f + G @ fdot - omega**2 * f])

    by_hand = solve_ivp(rhs, (0.0, paper.t_end), np.concatenate([paper.f0, paper.fdot0]),
                        method="DOP853", t_eval=t, rtol=1e-11, atol=1e-12)
    assert by_hand.success
    u_hand = np.sqrt(2) * np.sin(np.arange(1, n + 1) * np.pi / 2) @ by_hand.y[:n]
    ours = ap.integrate(case, t, rtol=1e-10)
    peak = np.abs(u_hand).max()
    assert np.abs(ours.deflection - u_hand).max() < 1e-7 * peak
    assert np.abs(ap.integrate(paper, t, rtol=1e-10).deflection - u_hand).max() > 1e-2 * peak

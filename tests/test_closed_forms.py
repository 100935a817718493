"""appendage.studies.closed_forms: the uncoupled equations in the form of Eq. 13 against the
paper's Eqs. 12, 19-20 and 40 written out by hand, against the time-domain uncoupled equation of
the model (an mpmath residual in t), and against the package's Bessel orders; the residual, the
Wronskians (DLMF 10.5.1, 10.5.2), the solution built from Eq. 14 (against ``uncoupled``) and the
fits of the Bessel pairs (against the elementary forms of order 1/2)."""

from dataclasses import replace

import mpmath
import numpy as np
import pytest
import sympy as sp

import appendage as ap
from appendage.studies import closed_forms
from appendage.tolerances import roundoff

CASES = ("uniform", "exponential", "tether")


@pytest.fixture(scope="module", params=CASES)
def case(request):
    return ap.paper_case(request.param)


def test_the_coefficients_are_the_papers_equations():
    # Eq. 12: f'' + (beta_i^2 / tau^4 - B_ii / tau^2) f = 0, beta_i^2 = EI lambda_i^4 / (m V^2)
    uniform = ap.paper_case("uniform")
    lam, (A, B) = ap.cantilever_roots(3), ap.beam_matrices(3)
    beta_sq = 3798.0 * lam**4 / (0.599 * 0.25**2)
    # Eqs. 19, 20: f'' + (1 - A_ii) f'/tau_e + [beta_ie^2 - (B_ii - A_ii) / (4 tau_e^2)] f = 0
    beta_e_sq = 3798.0 * lam**4 / (4 * 7.29e-3**2 * 0.599 * 2.0**4)
    # Eq. 40a over tau^2: f'' - f'/tau + (lambda_i^2 - 4 h_i / tau^2) f = 0, h_i = i^2 pi^2 / 3,
    # lambda_i = (2/c) i pi Omega (3 ms / rho L_o)^(1/2) (Eq. 40b)
    i = np.arange(1, 4)
    lam_t = 2 / 3.5e-4 * i * np.pi * 1.16e-3 * np.sqrt(3 * 550.0 / (8.3e-3 * 20_000.0))
    expected = {"uniform": (2 * np.diag(A), -np.diag(B), beta_sq, -1.0),
                "exponential": (1 - np.diag(A), -(np.diag(B) - np.diag(A)) / 4, beta_e_sq, 1.0),
                "tether": (-np.ones(3), -4 * i**2 * np.pi**2 / 3, lam_t**2, 1.0)}
    for name, (a, c, d, q) in expected.items():
        case = ap.paper_case(name)
        for mode in (1, 2, 3):
            eq = closed_forms.uncoupled_equation(case, mode)
            k = mode - 1
            assert eq.q == q and eq.mode == mode
            # a, c: round-off of the matrices (the tether's A_ii = 1/2, B_ii by quadrature)
            assert abs(eq.a - a[k]) < 1e-12 and abs(eq.c - c[k]) < 1e-12 * (1 + abs(c[k]))
            assert eq.d == pytest.approx(d[k], rel=1e-12)
    # the variable: tau = L (Eq. 11), tau_e = (L_i / L)^2 (Eq. 18), tau = (L_o / L)^(1/2) (Eq. 38)
    t = np.array([0.0, 100.0, 400.0])
    assert np.allclose(closed_forms.uncoupled_equation(uniform, 1).x(t), 2.0 + 0.25 * t, rtol=1e-15)
    exponential = ap.paper_case("exponential")
    assert np.allclose(closed_forms.uncoupled_equation(exponential, 2).x(t),
                       np.exp(-2 * 7.29e-3 * t), rtol=1e-13)
    tether = ap.paper_case("tether")
    assert np.allclose(closed_forms.uncoupled_equation(tether, 3).x(t), np.exp(3.5e-4 * t / 2),
                       rtol=1e-13)


def _time_residual(case, mode, t0):
    """|residual| / sum of |terms| of the uncoupled equation of the model in t at t0, for
    f(t) = y(x(t)) with y = x^alpha (J + 0.6 Y)(beta x^q) of Eq. 14: f'' + 2 r A_ii f'
    + [a A_ii - r^2 B_ii + k_i / L^p] f = 0 with r = L'/L, a = L''/L, the length laws written out
    here in mpmath (Eqs. 9, 17, 37)."""
    eq = closed_forms.uncoupled_equation(case, mode)
    i, s = mode - 1, case.schedule
    A, B = (mpmath.mpf(float(np.diag(m)[i])) for m in case.system.matrices(case.n))
    k, p = case.system.stiffness_law(case.n)
    k, p = mpmath.mpf(float(k[i])), p
    with mpmath.workdps(30):
        L0 = mpmath.mpf(s.L0)
        if isinstance(s, ap.Uniform):  # Eq. 9: L'/L = V/L, L'' = 0
            V = mpmath.mpf(s.V)

            def length(t):
                return L0 + V * t

            def rate(t):
                return V / length(t)

            def accel(t):
                return 0
        else:  # Eqs. 17, 37: L'/L = r, L''/L = r^2
            r = mpmath.mpf(s.rate_constant)

            def length(t):
                return L0 * mpmath.exp(r * t)

            def rate(t):
                return r

            def accel(t):
                return r**2
        power, scale = mpmath.mpf(eq.power), mpmath.mpf(float(eq.scale))
        alpha, beta, q, nu = (mpmath.mpf(float(v)) for v in (eq.alpha, eq.beta, eq.q, eq.nu))

        def f(t):
            x = scale * length(t) ** power
            z = beta * x**q
            return x**alpha * (mpmath.besselj(nu, z) + mpmath.mpf("0.6") * mpmath.bessely(nu, z))

        t0 = mpmath.mpf(t0)
        terms = [mpmath.diff(f, t0, 2), 2 * rate(t0) * A * mpmath.diff(f, t0, 1),
                 (accel(t0) * A - rate(t0) ** 2 * B + k / length(t0) ** p) * f(t0)]
        return float(abs(sum(terms)) / sum(abs(term) for term in terms))


def test_eq14_solves_the_models_uncoupled_equation_in_time(case):
    # an independent route: the Eq. 13 form, mapped back to t, must be the model's equation.
    # Its coefficients a, c, d are doubles of a few operations each, so the residual in t is
    # their round-off (a few eps of the terms; mpmath's own is ~1e-28); a wrong coefficient
    # leaves a residual of the order of the term it enters, 1e-4 or more
    for mode in (1, 2, 3):
        for t0 in (0.0, case.t_end / 2, case.t_end):
            assert _time_residual(case, mode, t0) < roundoff(1.0, 4)


def test_eq14_is_the_packages_closed_form(case):
    # analytical.bessel_arguments is the other implementation: same orders, same arguments
    t = np.linspace(0.0, case.t_end, 7)
    nu, z = ap.bessel_arguments(case, t)
    for mode in (1, 2, 3):
        eq = closed_forms.uncoupled_equation(case, mode)
        assert eq.nu == pytest.approx(nu[mode - 1], rel=1e-13)
        assert np.allclose(eq.beta * eq.x(t) ** eq.q, z[mode - 1], rtol=1e-12)


@pytest.mark.parametrize("name, system", [
    ("exponential", ap.Beam(3798.0, 0.599, axial_inertia=True)),
    ("tether", ap.Tether(550.0, 8.3e-3, 1.16e-3, axial_inertia=True))])
def test_the_switched_orders_agree_with_the_package(name, system):
    # the axial-inertia terms enter the Eq. 13 coefficients here and the orders of analytical.py
    # (its module docstring) there: two derivations of one order
    case = replace(ap.paper_case(name), system=system)
    nu, _ = ap.bessel_arguments(case, [0.0])
    assert [closed_forms.uncoupled_equation(case, i).nu for i in (1, 2, 3)] == pytest.approx(
        nu, rel=1e-12)


def test_the_residual_vanishes_for_the_bessel_solution_and_catches_a_wrong_one(case):
    nu, _ = ap.bessel_arguments(case, [0.0])
    times = [0.0, case.t_end / 2, case.t_end]
    for mode in (1, 2, 3):
        right = closed_forms.residual(case, mode, times)
        assert right.shape == (3,) and right.max() < 1e-25  # round-off of 30 digits
        # an order off by 0.01 (the uniform page's control), Eq. 21b's misprint B_ii / 4
        assert closed_forms.residual(case, mode, case.t_end, order=nu[mode - 1] + 0.01) > 1e-8
    # the tether page's control: J_nu(lambda tau) without the factor tau of Eq. 41
    if case.name == "tether":
        assert closed_forms.residual(case, 1, case.t_end, power=0) > 1e-5
    if case.name == "exponential":
        B = np.diag(ap.beam_matrices(3)[1])
        assert closed_forms.residual(case, 1, case.t_end, order=B[0] / 4) > 1e-2
    assert isinstance(closed_forms.residual(case, 1, 0.0), float)


def test_bad_input_is_refused():
    case = ap.paper_case("uniform")
    with pytest.raises(ValueError, match="mode must be an integer in \\[1, 3\\]"):
        closed_forms.uncoupled_equation(case, 4)
    with pytest.raises(ValueError, match="t must"):
        closed_forms.residual(case, 1, case.t_end + 1)
    with pytest.raises(ValueError, match="Eq. 13"):
        closed_forms.uncoupled_equation(ap.paper_case("square"), 1)
    weighted = replace(ap.paper_case("tether"), schedule=ap.Uniform(20_000.0, -1.0),
                       system=ap.Tether(550.0, 8.3e-3, 1.16e-3, tether_weight=True))
    with pytest.raises(ValueError, match="length-independent stiffness"):
        closed_forms.uncoupled_equation(weighted, 1)
    with pytest.raises(ValueError, match="orders must be 3 finite numbers"):
        closed_forms.bessel_solution(case, [0.0], orders=[1.0, 2.0])
    with pytest.raises(ValueError, match="second must be one of"):
        closed_forms.scaled_wronskian(0.5, second="J")


def test_the_eq14_route_reproduces_uncoupled(case):
    # two constructions of one solution: P Z_nu(kappa w) fitted in analytical.py, x^alpha
    # Z_nu(beta x^q) fitted here; the fit through z(0) ~ 1e3-1e5 rad of phase amplifies their
    # round-off to ~1e-12
    t = np.linspace(0.0, case.t_end, 9)
    exact = ap.uncoupled(case, t, form="bessel", library="mpmath")
    built = closed_forms.bessel_solution(case, t)
    assert np.abs(built.f - exact.f).max() < 1e-10 * np.abs(exact.f).max()
    assert np.abs(built.fdot - exact.fdot).max() < 1e-10 * np.abs(exact.fdot).max()
    assert np.array_equal(built.t, t)
    nu, _ = ap.bessel_arguments(case, [0.0])
    other = closed_forms.bessel_solution(case, t, orders=nu + 0.1)
    assert np.allclose(other.f[:, 0], case.f0, rtol=1e-12, atol=0)  # still fitted at t = 0
    assert np.abs(other.f - exact.f).max() > 1e-4 * np.abs(exact.f).max()


def test_the_wronskians_are_dlmfs():
    # DLMF 10.5.2: W[J, Y] = 2/(pi x); 10.5.1: W[J_nu, J_-nu] = -2 sin(nu pi)/(pi x)
    for order in (0.3553, 0.86896, 1.0109, 3.7663):
        for x in (0.7, 10.0, 80.0):
            assert abs(closed_forms.scaled_wronskian(order, "Y", x) - 1) < 1e-20
            assert abs(closed_forms.scaled_wronskian(order, "J-nu", x)
                       + np.sin(np.pi * order)) < 1e-14  # sin in doubles
    assert abs(closed_forms.scaled_wronskian(2.0, "J-nu")) < 1e-20  # dependent at integer order


def _half_order_condition(z):
    """cond of sqrt(pi z/2) [[J, Y], [J', Y']] for nu = 1/2 from J = s sin z, Y = -s cos z,
    s = (2/pi z)^(1/2) (DLMF 10.16.1), with numpy's cos and sin."""
    m = np.array([[np.sin(z), -np.cos(z)],
                  [np.cos(z) - np.sin(z) / (2 * z), np.sin(z) + np.cos(z) / (2 * z)]])
    return np.linalg.cond(m)


def test_the_pair_fits_against_order_one_half():
    for z0, z1 in ((30.0, 5.0), (4800.0, 0.86)):
        fits = closed_forms.pair_fit(0.5, z0, z1)
        # J_-1/2 = s cos z = -Y_1/2: the two pairs are one, up to a sign
        for fit in fits.values():
            assert fit.condition == pytest.approx(_half_order_condition(z0), rel=1e-9)
            assert fit.error < roundoff(fit.condition, 4)
    near = closed_forms.pair_fit(1.001, 300.0, 3.0)  # |sin nu pi| = 3.1e-3
    assert near["J-nu"].condition > 300 and near["Y"].condition < 1.1
    rows = closed_forms.pair_fits(ap.paper_case("exponential"))
    assert [r.mode for r in rows] == [1, 2, 3] and rows[1].J_minus_nu.condition > 50
    table = closed_forms.pair_table(rows).data
    assert table.count("< 10⁻¹²") == 6 and "| exponential | 2 | 1.01092 | 0.0343 |" in table


def test_the_symbolic_eq13_residual():
    x = sp.symbols("x", positive=True)
    nu, beta = sp.symbols("nu beta", positive=True)
    Z = Z0, Z1, Z2 = sp.symbols("Z0 Z1 Z2")
    # Bessel's equation itself (a = 1, b = 0, c = -nu^2, d = 1, q = 1): Z_nu(x) solves it,
    # a wrong order leaves (nu^2 - nu'^2) Z / x^2
    assert sp.simplify(closed_forms.eq13_residual(Z0, x, x, Z, nu, 1, 0, -nu**2, 1, 1, 1)) == 0
    wrong = closed_forms.eq13_residual(Z0, x, x, Z, nu, 1, 0, -(nu + 1) ** 2, 1, 1, 1)
    assert sp.simplify(wrong + (2 * nu + 1) * Z0 / x**2) == 0
    # Eq. 14 with numbers: a = 2, b = 3, p = 2, q = 1/2, c = -1, d = 5: alpha = -1/2,
    # gamma = 3/2, beta = 2 sqrt 5, nu^2 = (1 + 4) / (4 q^2) = 5
    a, b, p, q, c, d = 2, 3, 2, sp.Rational(1, 2), -1, 5
    y = x ** sp.Rational(-1, 2) * sp.exp(-sp.Rational(3, 2) * x**2) * Z0
    s = 2 * sp.sqrt(5) * x**q
    residual = closed_forms.eq13_residual(y, x, s, Z, sp.sqrt(5), a, b, c, d, p, q)
    assert sp.simplify(residual) == 0
    assert sp.simplify(closed_forms.eq13_residual(y, x, s, Z, 2, a, b, c, d, p, q)) != 0

"""Solvers (integrate, square_exact, uncoupled) against each other and against an independent
integration of the uncoupled ODE; the paper's cases and initial conditions."""

import warnings

import mpmath
import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid, solve_ivp

import appendage as ap
from conftest import CLOSED_FORM_CASES, relative_error

BEAM = ap.paper_case("uniform").system
TETHER = ap.paper_case("tether").system
BEAM_F0 = np.array([2e-1, 3e-2, 7e-3])

def uncoupled_ode(case, t):
    """(f, ḟ) at times t by DOP853 (rtol 1e-13) on the uncoupled ODE written from the diagonals,
    f̈_i + 2(L̇/L) A_ii ḟ_i + [(L̈/L) A_ii - (L̇/L)² B_ii + C_ii(L)] f_i = 0, from t = 0.

    The paper's exponential beam turns its third mode through ~8e4 rad, ~6e5 DOP853 steps at
    rtol 1e-13 (~100 s in solve_ivp). The ODE being linear, [0, t[-1]] is cut into segments of
    about 150 rad of the fastest mode (plus the output times); the 2×2 transition matrices of all
    segments and modes are integrated as one vector ODE in the local variable u ∈ [0, 1]
    (t = start + u width), then chained from the initial conditions. Fewer, longer segments take
    more steps; more, shorter ones make each step's BLAS calls slow; 50 or 300 rad per segment
    give the same result to 2e-11.
    """
    n, schedule = case.n, case.schedule
    A, B = case.system.matrices(n)
    a, b = np.diag(A)[:, None], np.diag(B)[:, None]
    grid = np.linspace(0.0, t[-1], 20001)
    omega = np.sqrt(case.system.stiffness(schedule.length(grid), n)).max(axis=0)
    phase = cumulative_trapezoid(omega, grid, initial=0.0)
    count = int(np.ceil(phase[-1] / 150.0))
    nodes = np.union1d(np.interp(np.linspace(0.0, phase[-1], count + 1), phase, grid), t)
    start, width = nodes[:-1], np.diff(nodes)
    shape = (2, 2, n, len(start))  # [f or ḟ, unit initial f or ḟ, mode, segment]

    def rhs(u, y):
        time = start + u * width
        L = schedule.length(time)
        rate, accel = schedule.rate(time) / L, schedule.acceleration(time) / L
        f, fdot = y.reshape(shape)
        fddot = -2 * rate * a * fdot - (accel * a - rate**2 * b + case.system.stiffness(L, n)) * f
        return (width * np.stack([fdot, fddot])).ravel()

    one, zero = np.ones(shape[2:]), np.zeros(shape[2:])
    w = np.sqrt(case.system.stiffness(schedule.length(start), n))
    y0 = np.stack([np.stack([one, zero]), np.stack([zero, one])])
    atol = 1e-16 * np.stack([np.stack([one, 1 / w]), np.stack([w, one])])
    result = solve_ivp(rhs, (0.0, 1.0), y0.ravel(), method="DOP853", rtol=1e-13,
                       atol=atol.ravel())
    assert result.success, result.message
    transitions = result.y[:, -1].reshape(shape)
    states = [np.stack([case.f0, case.fdot0])]
    for k in range(len(start)):
        states.append(np.einsum("rci,ci->ri", transitions[..., k], states[-1]))
    states = np.array(states)[np.searchsorted(nodes, t)]
    return states[:, 0].T, states[:, 1].T


@pytest.mark.parametrize("library", ["mpmath", "scipy"])
@pytest.mark.parametrize("name", CLOSED_FORM_CASES)
def test_uncoupled_bessel_solves_uncoupled_ode(name, library):
    """Reference: DOP853 (rtol 1e-13) on the uncoupled ODE built by the test from diag(A), diag(B)
    and system.stiffness (see ``uncoupled_ode``); 41 times over the whole run. Per mode, f and ḟ
    agree to 1e-8 of their peak (measured ≤ 9e-10, the exponential beam's third mode), with
    either library's Bessel functions."""
    case = CLOSED_FORM_CASES[name]
    t = np.linspace(0.0, case.t_end, 41)
    solution = ap.uncoupled(case, t, form="bessel", library=library)
    f, fdot = uncoupled_ode(case, t)
    assert np.all(relative_error(solution.f, f) < 1e-8)
    assert np.all(relative_error(solution.fdot, fdot) < 1e-8)


def test_bessel_arguments_match_paper():
    """Reference: the orders and arguments written from the paper. Uniform (Eq. 15):
    ν = (1 + 4B_ii)^½/2, z = β_i/L, β_i = (EIλ_i⁴/mV²)^½. Exponential (Eqs. 19-20): the Bessel
    equation τ²f'' + τf' + (β_ie²τ² - B_ii/4) f = 0 has ν² = B_ii/4 (Eq. 21b prints B_ii/4 for ν),
    z = β_ie (L_i/L)², β_ie² = EIλ_i⁴/(4b²mL_i⁴). Tether (Eqs. 40-41): ν = (1 + 4h_i)^½,
    h_i = i²π²/3, z = λ_i (L_o/L)^½, λ_i = (2/c) iπω (3m_s/ρL_o)^½."""
    lam4 = ap.cantilever_roots(3) ** 4
    B = np.diag(ap.beam_matrices(3)[1])
    i = np.arange(1, 4)
    cases = {name: ap.paper_case(name) for name in ("uniform", "exponential", "tether")}
    t = np.linspace(0.0, 500.0, 6)
    L = {name: case.schedule.length(t) for name, case in cases.items()}
    EI, m, V, b = 3798.0, 0.599, 0.25, 7.29e-3
    ms, rho, omega, c, L0 = 550.0, 8.3e-3, 1.16e-3, 3.5e-4, 20_000.0
    expected = {
        "uniform": (np.sqrt(1 + 4 * B) / 2,
                    np.outer(np.sqrt(EI * lam4 / (m * V**2)), 1 / L["uniform"])),
        "exponential": (np.sqrt(B) / 2, np.outer(np.sqrt(EI * lam4 / (4 * b**2 * m * 2.0**4)),
                                                 (2.0 / L["exponential"]) ** 2)),
        "tether": (np.sqrt(1 + 4 * i**2 * np.pi**2 / 3),
                   np.outer(2 / c * i * np.pi * omega * np.sqrt(3 * ms / (rho * L0)),
                            np.sqrt(L0 / L["tether"]))),
    }
    for name, case in cases.items():
        nu, z = ap.bessel_arguments(case, t)
        np.testing.assert_allclose(nu, expected[name][0], rtol=1e-13, err_msg=name)
        np.testing.assert_allclose(z, expected[name][1], rtol=1e-13, err_msg=name)


# Asymptotic-vs-Bessel tip (midpoint) deflection error, max over 201 times in a window relative to
# the window's peak |deflection|, measured at the start and at the end of each paper case:
#   uniform      first/last 10 s   5.6e-4 / 2.0e-2   (z_1 = β_1/L: 560 -> 249 over the first 10 s,
#                                                      7.5 at the end)
#   exponential  first/last 10 s   1.8e-6 / 1.4e-2   (z_1: 4800 -> 4149, 0.9 at the end)
#   tether       first/last 500 s  8.5e-3 / 7.1e-2   (z_1: 66 -> 157, but ν_1² = 14, ν_3² = 119:
#                                                      the start's phase offset, ~(4ν²-1)/8z,
#                                                      is fitted away and reappears as z grows)
# Tolerances are 3x these: start error < 3 x measured, end error within a factor 3 of measured.
ASYMPTOTIC = {"uniform": (10.0, 5.6e-4, 2.0e-2), "exponential": (10.0, 1.8e-6, 1.4e-2),
              "tether": (500.0, 8.5e-3, 7.1e-2)}


def asymptotic_error(case, lo, hi):
    t = np.linspace(lo, hi, 201)
    bessel = ap.uncoupled(case, t, form="bessel", library="mpmath").deflection
    with warnings.catch_warnings():  # the validity warning itself: test_asymptotics.py
        warnings.simplefilter("ignore", ap.AsymptoticValidityWarning)
        asymptotic = ap.uncoupled(case, t, form="asymptotic").deflection
    return relative_error(asymptotic, bessel)


@pytest.mark.parametrize("name", ASYMPTOTIC)
def test_asymptotic_approaches_bessel_at_large_argument(name):
    """Reference: the Bessel form (exact for the uncoupled ODE, checked above); the asymptotic form
    is its large-argument limit, accurate at the start, degrading by the end (table above)."""
    case = ap.paper_case(name)
    window, start_measured, end_measured = ASYMPTOTIC[name]
    start = asymptotic_error(case, 0.0, window)
    end = asymptotic_error(case, case.t_end - window, case.t_end)
    assert start < 3 * start_measured
    assert end_measured / 3 < end < 3 * end_measured
    assert end > start
    if name == "uniform":
        assert start < 1e-2


def test_asymptotic_is_bessel_for_square():
    """Reference: Eq. 31 is the exact solution of the uncoupled Eq. 30, so both forms coincide."""
    case = ap.paper_case("square")
    t = np.linspace(0.0, case.t_end, 101)
    bessel, asymptotic = (ap.uncoupled(case, t, form=form) for form in ("bessel", "asymptotic"))
    for field in ("f", "fdot", "deflection"):
        np.testing.assert_array_equal(getattr(asymptotic, field), getattr(bessel, field))


SQUARE_CASES = {
    "square deployment": ap.paper_case("square"),
    "square retraction": ap.Case(BEAM, ap.SquareLinear(150, -38), BEAM_F0,
                                 -38 / (2 * 150**2) * BEAM_F0, 500),
}


@pytest.mark.parametrize("name", SQUARE_CASES)
def test_square_exact_matches_integration(name):
    """Reference: integrate (DOP853, rtol 1e-12) of the coupled Eq. 7 at 2001 times; the
    deflection agrees to 1e-8 of its peak (measured 2e-11, 5e-11), f and ḟ to 1e-8 of each mode's
    peak (measured ≤ 2.4e-9, the retraction's third-mode ḟ)."""
    case = SQUARE_CASES[name]
    t = np.linspace(0.0, case.t_end, 2001)
    exact, numerical = ap.square_exact(case, t), ap.integrate(case, t, rtol=1e-12)
    assert np.abs(exact.deflection - numerical.deflection).max() < (
        1e-8 * np.abs(exact.deflection).max())
    assert np.all(relative_error(exact.f, numerical.f) < 1e-8)
    assert np.all(relative_error(exact.fdot, numerical.fdot) < 1e-8)


@pytest.mark.parametrize("method", ["RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA"])
def test_integrate_methods_match_square_exact(method):
    """Reference: square_exact (Eq. 29) over the first 2 s of the square case, ~390 rad of the
    third mode. At rtol 1e-8 the global error may reach rtol × radians ≈ 4e-6: tolerance 1e-5 of
    the peak (measured: Radau 5e-10, DOP853 2e-8, RK45 1.5e-7, RK23 1.2e-6, LSODA 1.5e-6,
    BDF 2.1e-6)."""
    case = ap.paper_case("square")
    t = np.linspace(0.0, 2.0, 201)
    exact, numerical = ap.square_exact(case, t), ap.integrate(case, t, method=method, rtol=1e-8)
    peak = np.abs(exact.deflection).max()
    assert np.abs(numerical.deflection - exact.deflection).max() < 1e-5 * peak
    assert np.abs(numerical.f - exact.f).max() < 1e-5 * np.abs(exact.f).max()


@pytest.fixture(scope="module")
def tip_shapes(mp_cantilever):
    """φ̂_i(1), i = 1..6, from the textbook form in mpmath."""
    with mpmath.workdps(30):
        return np.array([float(mp_cantilever(i, 1)) for i in range(1, 7)])


def test_integrate_padding(tip_shapes):
    """Reference: n = 3. Padding to n = 6 starts modes 4-6 at rest; over the first 0.5 s of the
    uniform case the coupling through A, B changes the first three modes' tip deflection by
    1.1e-6 of its peak (measured): tolerance 3e-6."""
    case = ap.paper_case("uniform")
    t = np.linspace(0.0, 0.5, 201)
    three, six = ap.integrate(case, t), ap.integrate(case, t, n=6)
    assert six.f.shape == six.fdot.shape == (6, len(t))
    np.testing.assert_array_equal(six.f[3:, 0], 0.0)
    np.testing.assert_array_equal(six.fdot[3:, 0], 0.0)
    first_three = tip_shapes[:3] @ six.f[:3] / np.sqrt(six.length)
    assert np.abs(first_three - three.deflection).max() < 3e-6 * np.abs(three.deflection).max()


def test_solution_fields_and_beam_deflection(tip_shapes):
    """Reference: the documented shapes, L from Eq. 9, and u(L, t) = L^(-1/2) Σ f_i φ̂_i(1)
    (Eqs. 5a, 6a) with φ̂_i(1) from the textbook form."""
    case = ap.paper_case("uniform")
    t = np.linspace(0.0, 0.5, 11)
    for solution in (ap.integrate(case, t, n=6), ap.uncoupled(case, t)):
        n = solution.f.shape[0]
        assert solution.t.shape == solution.length.shape == solution.deflection.shape == (11,)
        assert solution.f.shape == solution.fdot.shape == (n, 11)
        np.testing.assert_array_equal(solution.t, t)
        np.testing.assert_allclose(solution.length, 2.0 + 0.25 * t, rtol=1e-15)
        expected = tip_shapes[:n] @ solution.f / np.sqrt(solution.length)
        np.testing.assert_allclose(solution.deflection, expected, rtol=1e-13,
                                   atol=1e-13 * np.abs(expected).max())


def test_tether_deflection_is_midpoint():
    """Reference: u(L/2, t) = Σ f_i √2 sin(iπ/2) (Eqs. 34a, 34b)."""
    case = ap.paper_case("tether")
    t = np.linspace(0.0, 200.0, 11)
    solution = ap.integrate(case, t, n=5)
    weights = np.sqrt(2) * np.sin(np.arange(1, 6) * np.pi / 2)
    np.testing.assert_allclose(solution.deflection, weights @ solution.f, rtol=1e-13,
                               atol=1e-13 * np.abs(solution.f).max())


def test_paper_cases_match_text():
    """Reference: the paper's numbers: f_io and ḟ_i(0) from the text after Eqs. 16b, 22b, 32 and
    43; Tables 1 and 2 (parameters, deployment times, final lengths)."""
    beam_f0 = [2e-1, 3e-2, 7e-3]
    fdot0 = {"uniform": (0.25 / 2) * np.array(beam_f0),           # (V / L_i) f_io
             "exponential": 7.29e-3 * np.array(beam_f0),          # b f_io
             "square": 0.5 * (38 / 2**2) * np.array(beam_f0),     # ½ (c / L_i²) f_io
             "tether": 0.5 * 3.5e-4 * np.array([50.0, 10.0, 2.0])}  # ½ c f_io
    schedules = {"uniform": ap.Uniform(2, 0.25), "exponential": ap.Exponential(2, 7.29e-3),
                 "square": ap.SquareLinear(2, 38), "tether": ap.Exponential(20_000, -3.5e-4)}
    final_length = {"uniform": 150, "exponential": 150, "square": 150, "tether": 3475.5}
    for name in ap.CASE_NAMES:
        case = ap.paper_case(name)
        f0 = [50.0, 10.0, 2.0] if name == "tether" else beam_f0
        np.testing.assert_allclose(case.f0, f0, rtol=1e-15, err_msg=name)
        np.testing.assert_allclose(case.fdot0, fdot0[name], rtol=1e-15, err_msg=name)
        assert case.schedule == schedules[name]
        assert case.system == (ap.Tether(550, 8.3e-3, 1.16e-3) if name == "tether"
                               else ap.Beam(3798, 0.599))
        assert case.t_end == (5000 if name == "tether" else 592)
        # Table 2 rounds the final lengths: 149.7 m for the exponential case, 3475.6 m tether.
        assert abs(case.schedule.length(case.t_end) / final_length[name] - 1) < 3e-3, name
    assert ap.CASE_NAMES == ("uniform", "exponential", "square", "tether")


@pytest.mark.parametrize("name", ["uniform", "exponential", "tether"])
def test_osculating_constants(name):
    """The osculating constants of mode 1 do not move on the exact uncoupled solution (evaluated
    by the other route, uncoupled's fitted C_1, C_2), nor on twice it (K is linear in the state)."""
    from appendage.analytical import osculating_constants

    case = ap.paper_case(name)
    exact = ap.uncoupled(case, np.linspace(0.0, case.t_end, 201), library="scipy")
    phase, amplitude = osculating_constants(case, exact)
    assert np.abs(phase).max() < 1e-10 and np.abs(amplitude - 1).max() < 1e-10
    doubled = ap.Solution.of(case, exact.t, 2 * exact.f, 2 * exact.fdot)
    phase, amplitude = osculating_constants(case, doubled)
    assert np.abs(phase).max() < 1e-10 and np.abs(amplitude - 1).max() < 1e-10

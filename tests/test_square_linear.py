"""appendage.studies.square_linear: the eigenvalues of H against a direct DOP853 integration of
Eq. 7 over one period of each mode, a single mode against the closed form of Eq. 30's roots, the
readings of Eq. 29 against integrations of Eq. 7 and of the transposed system, the error
summaries against differences written out by hand, and the package's pieces that the study and
the page build on (the schedule's rates, D, H and the fit of Eq. 31) against the closed forms of
Eqs. 23, 24, 28 and 31 written out here; the tables by hand."""

from types import SimpleNamespace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import appendage as ap
from appendage.studies.square_linear import (
    READINGS,
    Eigenanalysis,
    Reading,
    constant_system,
    eigen_analysis,
    eigen_table,
    end_deflections,
    eq24_matrix,
    eq29_readings,
    eq30_table,
    exact_check,
    initial_table,
    reading_states,
    readings_table,
    uncoupled_error,
)
from appendage.tolerances import roundoff


@pytest.fixture(scope="module")
def case():
    return ap.paper_case("square")


def _eq7(case):
    """Eq. 7 for L² = L_i² + c t written out here: f'' = -2(L'/L) A f' - [(L''/L) A - (L'/L)² B
    + EI λ⁴ / (m L⁴)] f, with L'/L = c / 2L² and L''/L = -c² / 4L⁴ (Eq. 23)."""
    n, c, Li = case.n, case.schedule.c, case.schedule.L0
    A, B = ap.beam_matrices(n)
    k = case.system.EI * ap.cantilever_roots(n) ** 4 / case.system.m

    def rhs(t, y):
        L2 = Li**2 + c * t
        rate, accel = c / (2 * L2), -(c**2) / (4 * L2**2)
        f, fdot = y[:n], y[n:]
        return np.concatenate([fdot, -2 * rate * A @ fdot
                               - (accel * A - rate**2 * B + np.diag(k / L2**2)) @ f])

    return rhs


def _integrate(case, q, t0, t1):
    """q = (f, df/ds) at t0 carried to t1 by DOP853 through Eq. 7 (df/ds = (L²/c) f')."""
    n, c, Li = case.n, case.schedule.c, case.schedule.L0
    L2 = lambda t: Li**2 + c * t  # noqa: E731
    y0 = np.concatenate([q[:n], c / L2(t0) * q[n:]])
    y = solve_ivp(_eq7(case), (t0, t1), y0, method="DOP853", rtol=1e-12, atol=1e-14).y[:, -1]
    return np.concatenate([y[:n], L2(t1) / c * y[n:]])


def test_each_eigenpair_of_H_returns_after_one_period_of_eq7_grown_by_its_real_part(case):
    # a motion started on the real part of eigenvector v returns to it after Δs = 2π/|Im μ|,
    # grown by exp(Re μ Δs): Eq. 7 integrated in t, independent of D and H; the uncoupled
    # frequency instead of |Im μ| misses by |shift| 2π ≥ 7e-5, far above DOP853's 1e-9
    analysis = eigen_analysis(case)
    mu, V = np.linalg.eig(constant_system(case).H)
    c, Li = case.schedule.c, case.schedule.L0
    for k in range(case.n):
        v = V[:, np.argmin(np.abs(mu - (analysis.real[k] + 1j * analysis.frequency[k])))].real
        period = 2 * np.pi / analysis.frequency[k]
        q = _integrate(case, v, 0.0, Li**2 * np.expm1(period) / c)
        assert np.abs(q - np.exp(analysis.real[k] * period) * v).max() < 1e-7 * np.abs(v).max()
        assert abs(analysis.real[k] - 0.5) < 1e-9
    assert abs(analysis.trace - case.n) < 1e-9 and analysis.K_min > 0
    assert analysis.K_asymmetry < 1e-14


def test_a_single_mode_has_the_roots_of_eq30(case):
    # n = 1: no coupling, H = [[0, 1], [-D_11, 1]], roots 1/2 ± i (D_11 - 1/4)^(1/2) with
    # D_11 = (EI/mc²) λ_1⁴ - B_11/4 written out from the text after Eq. 30
    one = ap.Case(case.system, case.schedule, case.f0[:1], case.fdot0[:1], case.t_end)
    _, B = ap.beam_matrices(1)
    D11 = case.system.EI / (case.system.m * case.schedule.c**2) * ap.cantilever_roots(1)[0] ** 4 \
        - B[0, 0] / 4
    analysis = eigen_analysis(one)
    assert analysis.uncoupled[0] == pytest.approx(np.sqrt(D11 - 0.25), rel=1e-14)
    assert abs(analysis.shift[0]) < 1e-14 and abs(analysis.drift[0]) < 1e-12
    assert analysis.cycles[0] == pytest.approx(np.sqrt(D11 - 0.25) * 2 * np.log(75) / (2 * np.pi),
                                               rel=1e-12)   # L from 2 m to 150 m


def _D_by_hand(case):
    """D of Eq. 24 written out from the text: (EI/mc²) diag(λ_i⁴) - (A + B)/4."""
    A, B = ap.beam_matrices(case.n)
    lam4 = ap.cantilever_roots(case.n) ** 4
    return case.system.EI / (case.system.m * case.schedule.c**2) * np.diag(lam4) - (A + B) / 4


def test_the_schedule_has_the_rates_of_eq23(case):
    # L = (L_i² + c t)^(1/2) differentiated by hand: L' = c/(2L), L'' = -c²/(4L³), so
    # L'/L = c/(2L²) and L''/L = -c²/(4L⁴) (the text after Eq. 23); sizes ≤ c/(2L_i²) = 4.75/s
    # and c²/(4L_i⁴) = 22.6/s², so the bound 1e-15 1/s, 1/s² allows only round-off
    c, Li = case.schedule.c, case.schedule.L0
    t = np.array([0.0, 10.0, 100.0, case.t_end])
    L = np.sqrt(Li**2 + c * t)
    assert np.abs(case.schedule.length(t) - L).max() < 1e-13
    assert np.abs(case.schedule.rate(t) / L - c / (2 * L**2)).max() < 1e-15
    assert np.abs(case.schedule.acceleration(t) / L + c**2 / (4 * L**4)).max() < 1e-15


def test_D_and_H_are_those_of_eqs_24_and_28(case):
    n, system, D = case.n, constant_system(case), _D_by_hand(case)
    scale = np.abs(D).max()
    # D_ii of the text after Eq. 30, (EI/mc²) λ_i⁴ - B_ii/4 (A_ii = 0), on both routes to D
    for route in (system.D, eq24_matrix(case, case.schedule.L0)):
        assert np.abs(np.diag(route) - np.diag(D)).max() < 1e-14 * np.diag(D).max()
    assert np.abs(system.D - D).max() < 1e-14 * scale
    # Eq. 28: H = [[0, 1], [-D, 1 - A]] uses the D of Eq. 24
    A, _ = ap.beam_matrices(n)
    assert np.abs(system.H[n:, :n] + D).max() < 1e-14 * scale
    assert np.array_equal(system.H[:n, :n], np.zeros((n, n)))
    assert np.array_equal(system.H[:n, n:], np.eye(n))
    assert np.array_equal(system.H[n:, n:], np.eye(n) - A)
    # A_ii = 0 (Eq. 8a): quadrature on 400 nodes of terms up to 4 λ_n
    assert np.abs(np.diag(system.A)).max() < roundoff(4 * ap.cantilever_roots(n)[-1], 400)


def test_the_fit_of_eq31_is_its_zero_phase_form(case):
    # the text's ḟ_i(0) = (c/2L_i²) f_io starts Eq. 31 at zero phase:
    # f_i = f_io (L/L_i) cos[2 (D_ii - 1/4)^(1/2) ln(L/L_i)], D_ii written out
    t = np.linspace(0.0, case.t_end, 2001)
    fit = ap.uncoupled(case, t)
    ratio = case.schedule.length(t) / case.schedule.L0
    w = np.sqrt(np.diag(_D_by_hand(case)) - 0.25)
    f_zero = case.f0[:, None] * ratio * np.cos(2 * np.outer(w, np.log(ratio)))
    assert np.abs(fit.f - f_zero).max() < 1e-11 * np.abs(case.f0).max()


def test_D_is_the_same_at_every_length_and_from_the_stiffness_law(case):
    D = constant_system(case).D
    for L in (2.0, 20.0, 150.0):
        assert np.abs(eq24_matrix(case, L) - D).max() < 1e-13 * np.abs(D).max()
    # D - Dᵀ = -A (B - Bᵀ = 2A, A skew): a D built from A + Bᵀ would break it
    A, _ = ap.beam_matrices(case.n)
    assert np.abs(D - D.T + A).max() < 1e-12


@pytest.fixture(scope="module")
def short(case):
    """The paper's square case over its first 0.5 s, with Eq. 29 on 101 times."""
    short = ap.Case(case.system, case.schedule, case.f0, case.fdot0, 0.5)
    exact = ap.square_exact(short, np.linspace(0.0, 0.5, 101))
    return SimpleNamespace(case=short, exact=exact, peak=float(np.abs(exact.deflection).max()))


def test_the_readings_of_eq29(short):
    readings = eq29_readings(short, every=1)
    assert set(readings) == set(READINGS)
    # from s = 0 with the state continued back to s = 0: Eq. 29 from s_0 (square_exact's
    # eigen-decomposition, an independent route to expm)
    assert readings["origin"].error < 1e-10
    # the initial state put at s = 0 (L = 1 m): at t = 0 it is that state carried by Eq. 7 from
    # L = 1 m to L_i = 2 m, integrated here with DOP853
    case = short.case
    system = constant_system(case)
    q = _integrate(case, system.q_start, (1.0 - case.schedule.L0**2) / case.schedule.c, 0.0)
    u0 = case.system.displacement(q[:case.n], case.schedule.L0, 1.0)
    assert readings["start"].u0 == pytest.approx(float(u0), rel=1e-8)
    # the printed order starts from the initial state and solves dq/ds = Hᵀ q (DOP853 here)
    assert readings["printed"].u0 == pytest.approx(float(short.exact.deflection[0]), rel=1e-12)
    s = system.s_start + np.array([0.0, 0.01, 0.02])
    transposed = solve_ivp(lambda _, q: system.H.T @ q, (s[0], s[-1]), system.q_start,
                           method="DOP853", t_eval=s, rtol=1e-12, atol=1e-14).y
    assert np.abs(reading_states(system, s, "printed") - transposed).max() \
        < 1e-9 * np.abs(transposed).max()
    assert readings["printed"].error > 0.1 and readings["start"].error > 0.1
    with pytest.raises(ValueError, match="reading must be one of"):
        reading_states(system, s, "row")
    with pytest.raises(ValueError, match="every must be an integer"):
        eq29_readings(short, every=0)


def test_the_exact_check_finds_agreement_and_a_planted_error(short):
    # DOP853 at rtol 1e-12 is the independent reference; its global error is below 1000 rtol
    check = exact_check(short)
    assert check.error < 1e-9 and check.initial < 1e-12 and check.rtol == 1e-12
    off = SimpleNamespace(**vars(short))
    exact = short.exact
    off.exact = ap.Solution(exact.t, exact.f, exact.fdot, exact.length,
                            exact.deflection + 1e-6 * short.peak)
    assert exact_check(off).error > 0.9e-6


def test_the_uncoupled_error_by_stretches(case):
    # differences written out: relative 0, 0.02, 0.005, 0.15, 0.03 of the peak 2 at t = 0..4
    t = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    rel = np.array([0.0, 0.02, 0.005, 0.15, 0.03])
    comparison = SimpleNamespace(case=case, t=t, peak=2.0,
                                 asymptotic=SimpleNamespace(deflection=-2 * rel),
                                 numerical=SimpleNamespace(deflection=np.zeros(5)))
    error = uncoupled_error(comparison, [(0.0, 2.0), (2.0, 4.0)])
    s = error.summary
    assert (s.max, s.t_max, s.first) == (0.15, 3.0, {0.01: 1.0, 0.10: 3.0})
    assert error.stretches == {(0.0, 2.0): 0.02, (2.0, 4.0): 0.15}
    with pytest.raises(ValueError, match="stretches must be"):
        uncoupled_error(comparison, [(0.0, 600.0)])


def test_other_cases_are_refused():
    with pytest.raises(ValueError, match="case must be a Beam case with a SquareLinear"):
        constant_system(ap.paper_case("uniform"))
    with pytest.raises(ValueError, match="L must be a finite length"):
        eq24_matrix(ap.paper_case("square"), -1.0)


def test_the_tables_by_hand(case):
    rows = initial_table(case).data.splitlines()
    assert rows[2] == "| 1 | 2.000e-01 | 9.500e-01 | 9.500e-01 |"   # f_io 0.2, c/2L_i² = 4.75/s
    assert len(rows) == 2 + case.n
    three = np.array([0.5, 0.5, 0.5])
    analysis = Eigenanalysis(np.zeros(6), three + 1e-12, np.array([7.0, 46.0, 129.0]),
                             np.array([7.001, 46.0, 129.0]), np.array([-1.05e-4, 0.0, 9.35e-5]),
                             np.zeros(3), np.ones(3), 3.0, 0.0, 1.0)
    rows = eigen_table(analysis).data.splitlines()
    assert rows[2] == "| 1 | 0.50000000 | 7.000000 | 7.001000 | -1.05e-04 |"
    assert rows[4] == "| 3 | 0.50000000 | 129.000000 | 129.000000 | +9.35e-05 |"
    one = ap.Case(case.system, case.schedule, case.f0[:1], case.fdot0[:1], case.t_end)
    D11 = _D_by_hand(one)[0, 0]
    row = eq30_table(one).data.splitlines()[2].split(" | ")
    assert row[1:4] == ["1.875104", f"{ap.beam_matrices(1)[1][0, 0]:.6f}", f"{D11:.6e}"]
    assert row[5] == f"{np.sqrt(D11 - 0.25) * 2 * np.log(75.0) / (2 * np.pi):.2f} |"
    readings = {key: Reading(None, None, error, u0) for key, error, u0 in
                [("origin", 1e-13, 0.25), ("start", 2.61, -0.5), ("printed", 7.894, 0.25)]}
    rows = readings_table(readings).data.splitlines()
    assert rows[2].endswith("| < 10⁻¹¹ | +0.2500 m |") and rows[3].endswith("| 261 % | -0.5000 m |")
    assert rows[4].endswith("| 789 % | +0.2500 m |")


def test_the_error_table_and_the_end_deflections(case):
    t = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    rel = np.array([0.0, 0.02, 0.005, 0.15, 0.03])
    comparison = SimpleNamespace(case=case, t=t, peak=2.0,
                                 asymptotic=SimpleNamespace(deflection=-2 * rel),
                                 numerical=SimpleNamespace(deflection=np.zeros(5),
                                                           method="magnus"),
                                 exact=SimpleNamespace(deflection=np.full(5, 0.25)))
    rows = uncoupled_error(comparison, [(0.0, 2.0), (2.0, 4.0)]).table().data.splitlines()
    L3 = np.sqrt(case.schedule.L0**2 + case.schedule.c * 3.0)   # L at t_max = 3 s, Eq. 23
    assert rows[2] == f"| whole run | 15.000 % | 3.0 s (L = {L3:.1f} m) | 1.0 s | 3.0 s |"
    assert rows[3] == "| 0–2 s | 2.000 % |  |  |  |" and rows[4].startswith("| 2–4 s | 15.000 % |")
    exact = SimpleNamespace(rtol=1e-12, numerical=SimpleNamespace(deflection=np.full(5, 0.2)))
    end = end_deflections(comparison, exact)
    assert end.deflection == {"numerical": 0.0, "dop853": 0.2, "exact": 0.25, "eq31": -0.06}
    assert end.eq31_error == pytest.approx(0.31 / 2.0, rel=1e-15)
    assert (end.time, end.length) == (592.0, pytest.approx(150.0, rel=1e-15))
    rows = end.table().data.splitlines()
    assert rows[2] == "| numerical (Eq. 7, Magnus) | +0.000000 m |"
    assert rows[3] == "| numerical (Eq. 7, DOP853, rtol 1e-12) | +0.200000 m |"
    assert rows[5] == "| uncoupled (Eq. 31) | -0.060000 m |"

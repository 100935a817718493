"""appendage.studies.square_linear: the eigenvalues of H against a direct DOP853 integration of
Eq. 7 over one period of each mode, a single mode against the closed form of Eq. 30's roots, the
readings of Eq. 29 against integrations of Eq. 7 and of the transposed system, and the error
summaries against differences written out by hand."""

from types import SimpleNamespace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import appendage as ap
from appendage.studies.square_linear import (
    READINGS,
    constant_system,
    eigen_analysis,
    eq24_matrix,
    eq29_readings,
    exact_check,
    reading_states,
    uncoupled_error,
)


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

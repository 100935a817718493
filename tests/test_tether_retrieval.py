"""appendage.studies.tether_retrieval: the residual of Eq. 40a against an elementary solution of
order 1/2, Eq. 41 against J_1/2 and Y_1/2 in closed form, the Hankel phase shift and the modulus
against DLMF's expansions and Nicholson's integral (mpmath quadrature), the closed form of Eq. 42
against the package's own fit, the initial-velocity and mode studies against the linearity of
Eq. 35, the error summaries against differences written out by hand, the package's pieces the
study stands on (the stiffness law, λ_i and ν_i of Eq. 40b, the shapes at the midpoint) against
the paper's closed forms written out here, and the tables by hand."""

from dataclasses import replace
from types import SimpleNamespace

import mpmath
import numpy as np
import pytest

import appendage as ap
from appendage.studies.tether_retrieval import (
    InitialVelocity,
    asymptotic_closed_form,
    end_table,
    envelope_exponents,
    eq40a_residual,
    eq41,
    eq41_check,
    exponent_table,
    hankel_shift,
    hankel_table,
    initial_table,
    initial_velocity,
    late_amplitudes,
    modulus,
    retrieval_error,
    without_mode,
    without_tau,
)
from appendage.tolerances import roundoff

LAM = 65.65  # λ_1 of the paper's tether, about


@pytest.fixture(scope="module")
def case():
    return ap.paper_case("tether")


def test_the_stiffness_and_the_bessel_parameters_of_eqs_36c_40b(case):
    # C_ii = 3 m_s Ω² i²π² / (ρ L) (Eq. 36c with T = 3 m_s Ω² L, before Eq. 40a); λ_i =
    # (2/c) iπΩ (3 m_s / ρ L_o)^(1/2) (Eq. 40b); ν_i = (1 + 4 h_i)^(1/2), h_i = i²π²/3 (Eq. 41)
    ms, rho, Omega = case.system.ms, case.system.rho, case.system.Omega
    Lo, c, n = case.schedule.L0, -case.schedule.rate_constant, case.n
    L, i = np.array([Lo, 10_000.0, 3475.5]), np.arange(1, n + 1)
    C = 3 * ms * Omega**2 * (i[:, None] * np.pi) ** 2 / (rho * L)
    assert np.abs(case.system.stiffness(L, n) / C - 1).max() < 1e-14
    nu, z, _ = hankel_shift(case, [0.0, case.t_end])
    lam = 2 / c * i * np.pi * Omega * np.sqrt(3 * ms / (rho * Lo))
    assert np.abs(z[:, 0] / lam - 1).max() < 1e-12
    assert np.abs(nu / np.sqrt(1 + 4 * i**2 * np.pi**2 / 3) - 1).max() < 1e-12


def test_the_midpoint_sees_modes_1_and_3_only(short):
    # φ_i(1/2) = √2 sin(iπ/2): √2, 0, -√2, with the argument iπ/2 rounded by up to iπ eps/2
    weights = np.array([float(ap.string_shape(i, 0.5)) for i in (1, 2, 3)])
    assert abs(weights[1]) < roundoff(np.sqrt(2) * np.pi)
    assert np.allclose(weights[[0, 2]], [np.sqrt(2), -np.sqrt(2)], rtol=0,
                       atol=roundoff(np.sqrt(2) * 3 * np.pi))
    # so the numerical midpoint deflection is √2 (f_1 - f_3), to the round-off of |u| ≤ 100 m
    numerical = short.numerical
    assert np.abs(numerical.deflection - np.sqrt(2) * (numerical.f[0] - numerical.f[2])).max() \
        < 1e-12


def test_the_residual_of_eq40a_vanishes_on_an_elementary_solution():
    # h = -3/16 makes ν = (1 + 4h)^(1/2) = 1/2, and τ^(1/2) sin(λτ), τ^(1/2) cos(λτ) solve Eq. 40a
    # exactly (worked by hand: the τ^(1/2) terms cancel as -1/4 - 1/2 + 3/4); sin(λτ) does not
    h = mpmath.mpf(-3) / 16
    with mpmath.workdps(30):
        for tau in (1, "1.7", "2.4"):
            for f in (lambda x: mpmath.sqrt(x) * mpmath.sin(LAM * x),
                      lambda x: mpmath.sqrt(x) * mpmath.cos(LAM * x)):
                assert eq40a_residual(f, tau, LAM, h) < 1e-25
            assert eq40a_residual(lambda x: mpmath.sin(LAM * x), tau, LAM, h) > 1e-5
    with pytest.raises(ValueError, match="tau must be > 0"):
        eq40a_residual(mpmath.sin, 0, LAM, h)


def test_eq41_of_order_one_half_is_elementary():
    # J_1/2(x) = (2/πx)^(1/2) sin x, Y_1/2(x) = -(2/πx)^(1/2) cos x (DLMF 10.16.1)
    with mpmath.workdps(30):
        for tau in (mpmath.mpf(1), mpmath.mpf("2.3")):
            x = LAM * tau
            scale = mpmath.sqrt(2 / (mpmath.pi * x))
            expected = tau * scale * (mpmath.mpf("0.7") * mpmath.sin(x)
                                      + mpmath.mpf("0.3") * mpmath.cos(x))
            assert abs(eq41(tau, mpmath.mpf(1) / 2, LAM) - expected) < 1e-28
            assert abs(without_tau(tau, mpmath.mpf(1) / 2, LAM) - scale * mpmath.sin(x)) < 1e-28


def test_eq41_solves_eq40a_and_the_control_fails(case):
    for tether in (case, replace(case, system=ap.Tether(300.0, 5e-3, 1.1e-3))):
        check = eq41_check(tether)
        assert check.residual < 1e-25 and check.control > 1e-5 and len(check.taus) == 3
    with pytest.raises(ValueError, match="paper's model"):
        eq41_check(replace(case, system=ap.Tether(550.0, 8.3e-3, 1.16e-3, axial_inertia=True)))
    with pytest.raises(ValueError, match="case must be a Tether retrieved"):
        eq41_check(ap.paper_case("exponential"))


def test_the_hankel_shift_is_the_first_correction_of_the_phase(case):
    # the phase θ of J_ν + iY_ν (mpmath) is z - (ν/2 + 1/4)π + (μ - 1)/8z + (μ - 1)(μ - 25)/6(4z)³
    # + ..., μ = 4ν² (DLMF 10.18.18): the shift must match to within the next term
    nu, z, shift = hankel_shift(case, [0.0, case.t_end])
    for i in range(case.n):
        mu = 4 * nu[i] ** 2
        for k in range(2):
            x = z[i, k]
            theta = float(mpmath.atan2(mpmath.bessely(nu[i], x), mpmath.besselj(nu[i], x)))
            rest = (theta - x + (nu[i] / 2 + 0.25) * np.pi + np.pi) % (2 * np.pi) - np.pi
            next_term = (mu - 1) * (mu - 25) / (6 * (4 * x) ** 3)
            assert abs(rest - shift[i, k]) < 2 * abs(next_term) + 1e-12
            assert abs(rest - shift[i, k]) < 1e-3 * shift[i, k]


def test_the_modulus_against_closed_forms():
    # order 1/2: J² + Y² = 2/(πz) exactly; any order: Nicholson's integral (DLMF 10.9.30),
    # J_ν² + Y_ν² = (8/π²) ∫_0^∞ cosh(2νt) K_0(2z sinh t) dt, by mpmath quadrature (truncated
    # where the integrand has fallen below e^-50)
    with mpmath.workdps(30):
        assert abs(modulus(mpmath.mpf(1) / 2, 3.0) ** 2 - 2 / (3 * mpmath.pi)) < 1e-28
    nu, x = mpmath.mpf("3.7629"), mpmath.mpf("65.65")
    top = mpmath.asinh(30 / x)

    def integrand(t):
        return mpmath.cosh(2 * nu * t) * mpmath.besselk(0, 2 * x * mpmath.sinh(t))

    integral = mpmath.quad(integrand, [0, top / 4, top])
    assert abs(modulus(nu, x) / mpmath.sqrt(8 / mpmath.pi**2 * integral) - 1) < 1e-12
    with pytest.raises(ValueError, match="z must be > 0"):
        modulus(1, -1.0)


def test_the_envelope_exponents_against_the_expansion_of_the_modulus(case):
    # M_ν²(z) ~ (2/πz) [1 + (μ - 1)/2(2z)² + 3(μ - 1)(μ - 9)/8(2z)⁴] (DLMF 10.18.17), next
    # term below 1e-8 at the paper's arguments (z ≥ 65): p = 1 + ln(M(λτ_e)/M(λ)) / ln τ_e
    nu, z = ap.bessel_arguments(case, [0.0, case.t_end])
    tau_end = z[0, 1] / z[0, 0]

    def m2(order, x):
        mu = 4 * order**2
        return 2 / (np.pi * x) * (1 + (mu - 1) / (2 * (2 * x) ** 2)
                                  + 3 * (mu - 1) * (mu - 9) / (8 * (2 * x) ** 4))

    expected = 1 + 0.5 * np.log(m2(nu, z[:, 1]) / m2(nu, z[:, 0])) / np.log(tau_end)
    assert np.abs(envelope_exponents(case) - expected).max() < 1e-7


def test_the_closed_form_of_eq42_is_the_package_fit(case):
    # ap.uncoupled(form="asymptotic") fits D_i, Ψ_i numerically (analytical._cosine): the same
    # function for the text's c/2, the phase-free c/4 and an arbitrary ḟ(0)
    c = -case.schedule.rate_constant
    t = np.linspace(0.0, case.t_end, 201)
    for fdot0 in (case.fdot0, c / 4 * case.f0, np.array([0.3, -0.02, 0.004])):
        variant = replace(case, fdot0=fdot0)
        with pytest.warns(ap.AsymptoticValidityWarning):
            fitted = ap.uncoupled(variant, t, form="asymptotic").f
        assert np.abs(asymptotic_closed_form(variant, t) - fitted).max() < 1e-12 * 50
    # and it starts from the initial conditions: ḟ(0) by a second-order one-sided difference
    h = 1e-3
    f = asymptotic_closed_form(case, [0.0, h, 2 * h])
    assert np.allclose(f[:, 0], case.f0, rtol=1e-15)
    assert np.allclose((-3 * f[:, 0] + 4 * f[:, 1] - f[:, 2]) / (2 * h), case.fdot0, rtol=1e-6)


@pytest.fixture(scope="module")
def short(case):
    """The paper's tether over its first 500 s, compared on 2001 points."""
    with pytest.warns(ap.AsymptoticValidityWarning):
        return ap.compare(replace(case, t_end=500.0, name="short tether"), n_dense=2001,
                          n_sampled=31, n_window=11)


def _deflection(case, f0, fdot0, t):
    return ap.integrate(replace(case, f0=f0, fdot0=fdot0), t, method="DOP853",
                        rtol=1e-11).deflection


def test_the_initial_velocity_study_against_linearity(short):
    # Eq. 35 is linear: the change of the motion is the motion from f = 0, ḟ = (ratio - c/2) f_io
    case = short.case
    c = -case.schedule.rate_constant
    with pytest.warns(ap.AsymptoticValidityWarning):
        study = initial_velocity(short, c / 4)
    change = _deflection(case, 0 * case.f0, (c / 4 - c / 2) * case.f0, short.t)
    assert study.motion_change == pytest.approx(np.abs(change).max() / short.peak, rel=1e-5)
    assert np.array_equal(study.case.fdot0, c / 4 * case.f0)
    with pytest.warns(ap.AsymptoticValidityWarning):
        same = initial_velocity(short, c / 2)
    assert same.motion_change < 1e-7 and abs(same.error - same.reference_error) < 1e-7
    with pytest.raises(ValueError, match="ratio must be a finite number"):
        initial_velocity(short, np.nan)


def test_a_mode_removed_against_linearity(short):
    # the change is the motion of mode 2's initial conditions alone; mode 2 has no weight at the
    # midpoint, so the uncoupled solution does not change (to round-off of √2 sin π ≈ 2e-16)
    case = short.case
    only2 = np.array([0.0, 1.0, 0.0])
    change = _deflection(case, case.f0 * only2, case.fdot0 * only2, short.t)
    with pytest.warns(ap.AsymptoticValidityWarning):
        numerical, asymptotic = without_mode(short, 2)
    assert numerical == pytest.approx(np.abs(change).max() / short.peak, rel=1e-5)
    assert numerical > 1e-3 and asymptotic < 1e-12
    with pytest.warns(ap.AsymptoticValidityWarning):
        _, asymptotic_1 = without_mode(short, 1)
    assert asymptotic_1 > 0.1   # mode 1 is seen at the midpoint
    with pytest.raises(ValueError, match="mode must be an integer in"):
        without_mode(short, 4)


def _hand_made(case):
    # relative differences written out on t = 0..4 s (dense = sampled grid), peak 2
    t = np.arange(5.0)
    rel = {"asymptotic": np.array([0.0, 0.02, 0.005, 0.15, 0.03]),
           "bessel": np.array([0.0, 0.01, 0.0, 0.05, 0.0])}
    solutions = {k: SimpleNamespace(t=t, deflection=-2 * v) for k, v in rel.items()}
    numerical = SimpleNamespace(t=t, deflection=np.zeros(5))
    comparison = SimpleNamespace(case=replace(case, t_end=4.0), t=t, t_sampled=t, peak=2.0,
                                 numerical=numerical, bessel=solutions["bessel"],
                                 asymptotic=solutions["asymptotic"])
    asymptotic, bessel = comparison.asymptotic.deflection, comparison.bessel.deflection
    comparison.errors = lambda: {"asymptotic - Bessel": np.abs(asymptotic - bessel),
                                 "Bessel - numerical": np.abs(bessel),
                                 "asymptotic - numerical": np.abs(asymptotic)}
    return comparison


def test_the_retrieval_error_by_stretches(case):
    comparison = _hand_made(case)
    error = retrieval_error(comparison, [(0.0, 2.0), (2.0, 4.0)])
    assert (error.dense.max, error.dense.t_max, error.dense.first) == (0.15, 3.0,
                                                                     {0.01: 1.0, 0.10: 3.0})
    assert error.stretches[(0.0, 2.0)] == {"asymptotic - Bessel": 0.01, "Bessel - numerical": 0.01,
                                           "asymptotic - numerical": 0.02}
    assert error.stretches[(2.0, 4.0)]["asymptotic - numerical"] == 0.15
    with pytest.raises(ValueError, match="stretches must be"):
        retrieval_error(comparison, [(3.0, 2.0)])


def test_the_late_amplitudes(case):
    # from t = 2 s: numerical 0, Bessel 0.1, asymptotic 0.3 (twice the relative values above)
    comparison = _hand_made(case)
    comparison.numerical.deflection = np.array([0.0, 0.0, 1.0, -2.0, 1.0])
    amplitude, spread = late_amplitudes(comparison, 2.0)
    assert amplitude == {"numerical": 2.0, "Bessel": 0.1, "asymptotic": 0.3}
    assert spread == pytest.approx(1.9 / 2.0, rel=1e-15)
    with pytest.raises(ValueError, match="start must lie in"):
        late_amplitudes(comparison, 4.0)


def test_the_tables_by_hand(case):
    rows = initial_table(case).data.splitlines()
    assert rows[2] == "| 1 | 5.000e+01 | 8.750e-03 | 8.750e-03 |"   # c/2 = 1.75e-4 /s
    assert len(rows) == 2 + case.n
    nu, z, shift = hankel_shift(case, [0.0, case.t_end])
    header, _, first = hankel_table(case).data.splitlines()[:3]
    row = first.split(" | ")
    assert row[1:4] == [f"{z[0, 0]:.4f}", f"{np.pi**2 / 3:.4f}", f"{nu[0]:.4f}"]
    assert row[8] == f"{shift[0, 1]:.4f} |" and header.endswith("| shift at 5000 s (rad) |")
    rows = exponent_table([0.49924, 0.5], [3.76291, 7.3]).data.splitlines()
    assert rows[2:] == ["| 1 | 0.49924 | -2.76291 | 1 |", "| 2 | 0.50000 | -6.30000 | 1 |"]
    with pytest.raises(ValueError, match="one value per mode"):
        exponent_table([0.5], [3.7, 7.3])
    study = InitialVelocity(case, None, None, 0.1454, 0.1453, 0.008)
    rows = study.table("c/4", "c/2").data.splitlines()
    assert rows[2:] == ["| c/2 | 14.53 % |  |", "| c/4 | 14.54 % | 0.80 % |"]


def test_the_error_and_end_tables_by_hand(case):
    comparison = _hand_made(case)
    rows = retrieval_error(comparison, [(0.0, 2.0), (2.0, 4.0)]).table().data.splitlines()
    assert rows[0] == ("| largest / peak over | asymptotic - Bessel | Bessel - numerical "
                       "| asymptotic - numerical | first > 1 % | first > 10 % |")
    assert rows[2] == "| whole run (dense grid) |  |  | 15.00 % | 1 s | 3 s |"
    assert rows[3] == "| 0–2 s (5 points) | 1.00 % | 1.00 % | 2.00 % |  |  |"
    comparison.numerical.deflection = np.array([0.0, 0.0, 1.0, -2.0, 1.0])
    comparison.bessel.deflection = np.array([0.0, 0.02, 0.0, -0.1, 0.05])
    rows = end_table(comparison, 2.0).data.splitlines()
    # at t = 4 s: numerical 1, Bessel 0.05, asymptotic -0.06; peak 2; largest |u| from t = 2 s
    assert rows[2] == "| numerical (Eq. 35) | +1.0000 m | +0.00 % | 2.00 m |"
    assert rows[3] == "| exact uncoupled (Eq. 41) | +0.0500 m | -47.50 % | 0.10 m |"
    assert rows[4] == "| asymptotic (Eqs. 42-43) | -0.0600 m | -53.00 % | 0.30 m |"
    assert f"at 4 s, L = {20_000 * np.exp(-3.5e-4 * 4):.1f} m" in rows[0]   # Eq. 37

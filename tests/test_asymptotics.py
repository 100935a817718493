"""The large-argument form's error (asymptotics.py) against mpmath at 30 digits and DLMF 10.17, and
the AsymptoticValidityWarning of uncoupled(form="asymptotic") against an independent mpmath
evaluation of Eqs. 15 and 16 and of the orders and arguments of the paper's cases."""

import math
import re
import warnings

import mpmath
import numpy as np
import pytest

import appendage as ap
from appendage.asymptotics import ASYMPTOTIC_TOLERANCE, dlmf_bound

EPS = np.finfo(float).eps
NUS = np.linspace(0.0, 12.0, 25)                 # steps of 1/2, with ν = 1/2 itself
ZS = np.geomspace(0.05, 1e4, 40)


def mp_error(nu, z):
    """ε(ν, z) = |H_ν^(1)(z) - (2/πz)^(1/2) exp(i(z - νπ/2 - π/4))| / |H_ν^(1)(z)| (DLMF 10.17.5)
    by mpmath.hankel1 at 30 digits."""
    with mpmath.workdps(30):
        nu, z = mpmath.mpf(float(nu)), mpmath.mpf(float(z))
        exact = mpmath.hankel1(nu, z)
        leading = mpmath.sqrt(2 / (mpmath.pi * z)) * mpmath.expj(z - nu * mpmath.pi / 2
                                                                   - mpmath.pi / 4)
        return float(abs(exact - leading) / abs(exact))


@pytest.fixture(scope="module")
def mp_grid():
    return np.array([[mp_error(nu, z) for z in ZS] for nu in NUS])


# --------------------------------------------------------------------------------------------
# large_argument_error and dlmf_bound


def test_error_matches_mpmath(mp_grid):
    """Reference: mpmath.hankel1 and the leading term at 30 digits, ν in [0, 12] by 1/2, z in
    [0.05, 1e4]: to 1e-9 relative, with an absolute floor of max(1e-12, 4 ε_mach z). The floor is
    the rounding of the phase z - νπ/2 - π/4 in double precision (ε_mach z rad), which both
    H_ν^(1)(z) and the leading term carry and which does not cancel in their difference (at
    z = 1e4 the relative error of ε reaches ~4e-8, at z ≤ 1e3 it stays below 1e-9)."""
    computed = ap.large_argument_error(NUS[:, None], ZS[None, :])
    assert computed.shape == (len(NUS), len(ZS))
    floor = np.maximum(1e-12, 4 * EPS * ZS)
    np.testing.assert_array_less(np.abs(computed - mp_grid), 1e-9 * mp_grid + floor)
    moderate = (ZS <= 1e3) & ~np.isclose(NUS, 0.5)[:, None]
    np.testing.assert_allclose(computed[moderate], mp_grid[moderate], rtol=1e-9, atol=1e-13)


def test_error_vanishes_at_half_order():
    """Reference: J_1/2 and Y_1/2 are elementary (DLMF 10.16.1): H_1/2^(1)(z) is exactly its
    leading term, so ε(1/2, z) = 0; to 1e-14 for z ≤ 100 and to the phase rounding 4 ε_mach z
    beyond."""
    z = np.geomspace(0.05, 1e4, 200)
    error = ap.large_argument_error(0.5, z)
    assert np.all(error[z <= 100] <= 1e-14)
    assert np.all(error <= np.maximum(1e-14, 4 * EPS * z))


def test_dlmf_bound_closed_form():
    """Reference: DLMF 10.17.14 with ℓ = 1, a_1(ν) = (4ν² - 1)/8 (DLMF 10.17.1) and
    V_{z,i∞}(t^-1) = 1/z for real z > 0 (DLMF 10.17.15): 2|a_1|/z exp(|ν² - 1/4|/z), here at
    (0, 1): e^(1/4)/4; at (3, 2): (35/8) e^(35/8); at (1/2, z): 0."""
    assert math.isclose(dlmf_bound(0.0, 1.0), math.exp(0.25) / 4, rel_tol=1e-15)
    assert math.isclose(dlmf_bound(3.0, 2.0), 35 / 8 * math.exp(35 / 8), rel_tol=1e-15)
    assert dlmf_bound(0.5, 7.0) == 0.0


def test_error_below_dlmf_bound(mp_grid):
    """Reference: DLMF 10.17.14 bounds the relative remainder of the leading term; on the mpmath
    grid and by the package ε, ε ≤ bound wherever the bound is finite (at ν = 1/2, where the
    bound is 0, ε is round-off: slack 4 ε_mach max(z, 1))."""
    with np.errstate(over="ignore"):
        bound = dlmf_bound(NUS[:, None], ZS[None, :])
    finite = np.isfinite(bound)
    assert finite.sum() > 0.8 * bound.size
    slack = np.broadcast_to(4 * EPS * np.maximum(ZS, 1.0), bound.shape)
    for error in (mp_grid, ap.large_argument_error(NUS[:, None], ZS[None, :])):
        assert np.all(error[finite] <= bound[finite] + slack[finite])
    # the bound is not loose by orders of magnitude where it is small: within 4x of the mpmath ε
    tight = finite & (bound < 0.05)
    assert np.all(mp_grid[tight] >= bound[tight] / 4)


@pytest.mark.parametrize("nu", [0.0, 1.0, 2.08274714, 3.0, 7.5, 12.0])
def test_error_approaches_first_hankel_correction(nu):
    """Reference: the first correction of the Hankel expansion (DLMF 10.17.5, a_1 = (4ν² - 1)/8):
    H = lead (1 + i a_1/z + O(z^-2)), so ε → |4ν² - 1|/(8z): within 1e-3 relative at z = 1e3 and
    1e-5 at z = 1e4, the deviation O(z^-2)."""
    first = abs(4 * nu**2 - 1) / 8
    for z, tolerance in ((1e3, 1e-3), (1e4, 1e-5)):
        assert math.isclose(ap.large_argument_error(nu, z) * z / first, 1.0, rel_tol=tolerance)
        assert math.isclose(mp_error(nu, z) * z / first, 1.0, rel_tol=tolerance)


def test_error_input_checks():
    """Reference: ε is defined for finite ν and z > 0 (the docstring)."""
    for nu, z in ((1.0, 0.0), (1.0, -2.0), (np.nan, 1.0), (1.0, np.inf)):
        with pytest.raises(ValueError, match="z finite and > 0"):
            ap.large_argument_error(nu, z)


# --------------------------------------------------------------------------------------------
# threshold_argument

THRESHOLD_ORDERS = [0.0, 0.25, 0.75, 0.86895548, 1.0, 2.08274714, 3.76632272, 7.3, 12.0]


@pytest.mark.parametrize("tolerance", [0.1, 0.01, 1e-3])
@pytest.mark.parametrize("nu", THRESHOLD_ORDERS)
def test_threshold_is_the_largest_crossing(nu, tolerance):
    """Reference: mpmath at 30 digits. ε(ν, z*) = tolerance to 1e-9 relative (or, where
    z* > 1e4, to the phase-rounding floor 4 ε_mach z* of ε itself, see above); ε < tolerance on
    a grid of 30 arguments from z* (1 + 1e-6) to 1e3 z* (the largest crossing); ε > tolerance
    just below it, at z* (1 - 1e-6)."""
    z_star = ap.threshold_argument(nu, tolerance)
    assert z_star > 0
    rel_tol = max(1e-9, 4 * EPS * z_star / tolerance)
    assert math.isclose(mp_error(nu, z_star), tolerance, rel_tol=rel_tol)
    assert mp_error(nu, z_star * (1 - 1e-6)) > tolerance
    above = z_star * np.geomspace(1 + 1e-6, 1e3, 30)
    assert max(mp_error(nu, z) for z in above) < tolerance


def test_threshold_default_tolerance_is_ten_percent():
    """Reference: ASYMPTOTIC_TOLERANCE = 0.10 (the docstring), the default tolerance; ε by
    mpmath there."""
    assert ASYMPTOTIC_TOLERANCE == 0.10
    z_star = ap.threshold_argument(2.0)
    assert math.isclose(mp_error(2.0, z_star), 0.10, rel_tol=1e-9)


def test_threshold_zero_at_half_order():
    """Reference: ε(1/2, z) = 0 (DLMF 10.16.1): it never reaches any tolerance, z* = 0."""
    for tolerance in (0.5, 0.1, 1e-6):
        assert ap.threshold_argument(0.5, tolerance) == 0.0


@pytest.mark.parametrize("tolerance", [0.0, 1.0, -0.1, 1.5, float("nan")])
def test_threshold_tolerance_range(tolerance):
    """Reference: the documented range, tolerance in (0, 1)."""
    with pytest.raises(ValueError, match=r"tolerance must lie in \(0, 1\)"):
        ap.threshold_argument(1.0, tolerance)


# --------------------------------------------------------------------------------------------
# the AsymptoticValidityWarning of uncoupled(form="asymptotic")


def test_warning_class_exported():
    """Reference: the API (book/api.md): a UserWarning subclass, ap.AsymptoticValidityWarning."""
    from appendage import asymptotics
    assert ap.AsymptoticValidityWarning is asymptotics.AsymptoticValidityWarning
    assert issubclass(ap.AsymptoticValidityWarning, UserWarning)
    assert "AsymptoticValidityWarning" in ap.__all__


def run(case, t, form="asymptotic", library="mpmath"):
    """(solution, the AsymptoticValidityWarnings) of uncoupled(case, t, form)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        solution = ap.uncoupled(case, t, form=form, library=library)
    return solution, [w for w in caught if issubclass(w.category, ap.AsymptoticValidityWarning)]


def warned_modes(caught):
    """The mode numbers named by the warnings' messages."""
    return [int(m) for w in caught for m in re.findall(r"mode (\d+) \(order nu", str(w.message))]


@pytest.fixture(scope="module")
def beam_modes(mp_root, mp_cantilever):
    """λ_i, B_ii and the uniform-beam order ν_i = (1 + 4 B_ii)^(1/2) / 2 (Eq. 15) of modes 1..3,
    by mpmath at 30 digits: B_ii = A_ii + ∫(1 - ξ)² φ̂_i'² dξ - 1/4 (Eq. 8b) with
    A_ii = ∫(1 - ξ) φ̂_i φ̂_i' dξ - 1/2 = 0 (by parts and orthonormality), φ̂_i the textbook Eq. 6a
    of conftest."""
    lam, B = [], []
    with mpmath.workdps(30):
        for i in (1, 2, 3):
            lam.append(float(mp_root(i)))
            B.append(float(mpmath.quad(lambda x, i=i: (1 - x) ** 2 * mp_cantilever(i, x, 1) ** 2,
                                       [0, 0.5, 1]) - mpmath.mpf(1) / 4))
    lam, B = np.array(lam), np.array(B)
    return lam, B, np.sqrt(1 + 4 * B) / 2


def mp_threshold(nu, tolerance=0.1):
    """The largest z with ε(ν, z) = tolerance, ε by mpmath: the last sign change on a grid of
    z in [1e-2, 1e4], then mpmath.findroot (Anderson) in that bracket."""
    grid = np.geomspace(1e-2, 1e4, 160)
    excess = np.array([mp_error(nu, z) for z in grid]) - tolerance
    k = np.flatnonzero(excess > 0)[-1]
    with mpmath.workdps(30):
        root = mpmath.findroot(lambda z: mp_error(nu, z) - tolerance, (grid[k], grid[k + 1]),
                               solver="anderson")
    return float(root)


SOFT = ap.Beam(EI=1.0, m=1.0)


def soft_case(L0, V, z_end, f0, fdot0, lam1):
    """Beam(1, 1) deployed uniformly from L0 at V until mode 1's argument β_1/L reaches z_end,
    β_1 = λ_1² (EI/m)^(1/2) / V (Eq. 15)."""
    beta1 = lam1**2 / V
    return ap.Case(SOFT, ap.Uniform(L0, V), f0, fdot0, (beta1 / z_end - L0) / V)


def number(pattern, text):
    match = re.search(pattern, text)
    assert match, (pattern, text)
    return [float(g) for g in match.groups()]


def mp_uniform_forms(nu, beta, V, L, f0, fdot0):
    """Mode f(t) of the uncoupled uniform beam written out with mpmath: the Bessel form Eq. 15,
    L^(1/2) [C_1 J_ν(β/L) + C_2 Y_ν(β/L)], and the asymptotic Eq. 16, L [a cos(β/L) +
    b sin(β/L)] (= D L^(1/2) z^(-1/2) cos(z + Ψ) up to a constant), each fitted to f(0), ḟ(0)
    (dz/dt = -β V / L²)."""
    with mpmath.workdps(30):
        nu = mpmath.mpf(nu)
        L0 = mpmath.mpf(L[0])
        z0, dz0 = beta / L0, -beta * V / L0**2

        def bessel_row(Z):
            return [mpmath.sqrt(L0) * Z(nu, z0),
                    V / (2 * mpmath.sqrt(L0)) * Z(nu, z0)
                    + mpmath.sqrt(L0) * dz0 * Z(nu, z0, derivative=1)]

        J, Y = bessel_row(mpmath.besselj), bessel_row(mpmath.bessely)
        C = mpmath.lu_solve(mpmath.matrix([[J[0], Y[0]], [J[1], Y[1]]]), [f0, fdot0])
        row_c = [L0 * mpmath.cos(z0), V * mpmath.cos(z0) - L0 * mpmath.sin(z0) * dz0]
        row_s = [L0 * mpmath.sin(z0), V * mpmath.sin(z0) + L0 * mpmath.cos(z0) * dz0]
        ab = mpmath.lu_solve(mpmath.matrix([[row_c[0], row_s[0]], [row_c[1], row_s[1]]]),
                             [f0, fdot0])
        bessel, asymptotic = [], []
        for length in L:
            length = mpmath.mpf(length)
            z = beta / length
            bessel.append(float(mpmath.sqrt(length) * (C[0] * mpmath.besselj(nu, z)
                                                       + C[1] * mpmath.bessely(nu, z))))
            asymptotic.append(float(length * (ab[0] * mpmath.cos(z) + ab[1] * mpmath.sin(z))))
    return np.array(bessel), np.array(asymptotic)


def test_warning_triggered_and_reported(beam_modes):
    """Reference: mpmath throughout. Beam(1, 1), L0 = 10 m, V = 0.1 m/s, mode 1 only, deployed
    until z_1 = β_1/L = 0.9 (β_1 = λ_1² / V, λ_1 = 1.8751). Expected, independently: ν_1 from
    B_11 by mpmath.quad, z* as the largest root of the mpmath ε(ν_1, z) = 0.1, so the warning
    must name mode 1, z* and the grid times where β_1/L < z*, ε(ν_1, 0.9) by mpmath and the DLMF
    bound in closed form; and 'differs from the exact Bessel one by up to X %' must be
    max|Eq. 16 - Eq. 15| / max|Eq. 15|, both written out in mpmath and fitted to f(0), ḟ(0)."""
    lam, _, nu = beam_modes
    L0, V = 10.0, 0.1
    case = soft_case(L0, V, 0.9, [0.1], [0.1 * V / L0], lam[0])
    t = np.linspace(0.0, case.t_end, 301)
    _, caught = run(case, t)
    assert len(caught) == 1
    message = str(caught[0].message)
    assert warned_modes(caught) == [1]
    assert caught[0].filename == __file__     # stacklevel: the warning points at the caller
    beta1 = lam[0] ** 2 / V
    L = L0 + V * t
    z_star = mp_threshold(nu[0])
    nu_msg, z_star_msg, t_first, t_last = number(
        r"mode 1 \(order nu = ([\d.]+)\): z < z\* = ([\d.]+) for t in \[([\d.]+), ([\d.]+)\] s",
        message)
    assert math.isclose(nu_msg, nu[0], rel_tol=5e-4)
    assert math.isclose(z_star_msg, z_star, rel_tol=5e-3)
    below = t[beta1 / L < z_star]
    assert math.isclose(t_first, below[0], rel_tol=5e-4)
    assert math.isclose(t_last, below[-1], rel_tol=5e-4) and math.isclose(t_last, case.t_end,
                                                                           rel_tol=5e-4)
    L_first, L_last = number(r"\(L from ([\d.]+) to ([\d.]+) m\)", message)
    assert math.isclose(L_first, L0 + V * below[0], rel_tol=5e-4)
    assert math.isclose(L_last, beta1 / 0.9, rel_tol=5e-4)
    z_min, t_min = number(r"at its smallest, z = ([\d.]+) \(t = ([\d.]+) s\)", message)
    assert math.isclose(z_min, 0.9, rel_tol=5e-3) and math.isclose(t_min, case.t_end,
                                                                   rel_tol=5e-4)
    off, bound = number(r"off by ([\d.]+) % of the envelope \(DLMF 10.17.14 bound ([\d.]+) %\)",
                        message)
    assert math.isclose(off, 100 * mp_error(nu[0], 0.9), rel_tol=5e-3)
    closed = abs(4 * nu[0] ** 2 - 1) / (4 * 0.9) * math.exp(abs(nu[0] ** 2 - 0.25) / 0.9)
    assert math.isclose(bound, 100 * closed, rel_tol=5e-3)
    (run_error,) = number(r"differs from the exact Bessel one by up to ([\d.]+) % of this mode",
                          message)
    bessel, asymptotic = mp_uniform_forms(nu[0], beta1, V, L, 0.1, 0.1 * V / L0)
    reference = np.abs(asymptotic - bessel).max() / np.abs(bessel).max()
    assert math.isclose(run_error, 100 * reference, rel_tol=1e-2)
    assert message.endswith("Use form='bessel'.")


def test_warning_lists_every_started_mode_once(beam_modes):
    """Reference: the mpmath ε at each mode's smallest argument β_i/L_end (ν_i from mpmath B_ii,
    β_i = λ_i²/V): on the run above with three started modes, all three exceed 10 %; one warning
    names modes 1, 2, 3 in order."""
    lam, _, nu = beam_modes
    case = soft_case(10.0, 0.1, 0.9, [0.1, 0.01, 0.002], [0.0, 0.0, 0.0], lam[0])
    L_end = case.schedule.length(case.t_end)
    assert all(mp_error(nu[i], lam[i] ** 2 / 0.1 / L_end) > 0.1 for i in range(3))
    _, caught = run(case, np.linspace(0.0, case.t_end, 301))
    assert len(caught) == 1
    assert warned_modes(caught) == [1, 2, 3]


@pytest.fixture(scope="module")
def quiet_mode_one_case(beam_modes):
    """Beam(1, 1), L0 = 5 m, V = 0.1 m/s until z_1 = 3: by mpmath, mode 1 stays above its z*
    while modes 2 and 3 fall below theirs."""
    lam, _, nu = beam_modes
    case_of = lambda f0, fdot0: soft_case(5.0, 0.1, 3.0, f0, fdot0, lam[0])  # noqa: E731
    L_end = case_of([1.0], [0.0]).schedule.length(case_of([1.0], [0.0]).t_end)
    errors = [mp_error(nu[i], lam[i] ** 2 / 0.1 / L_end) for i in range(3)]
    assert errors[0] < 0.1 < min(errors[1:])
    return case_of


@pytest.mark.parametrize("f0, fdot0, expected", [
    ([0.07, 0.0, 0.0], [0.0, 0.0, 0.0], []),
    ([0.07, 0.0, 0.0], [0.001, 0.0, 0.0], []),
    ([0.07, 0.01, 0.0], [0.0, 0.0, 0.0], [2]),
    ([0.07, 0.0, 0.0], [0.0, 0.0, 1e-3], [3]),
    ([0.07, 0.01, 0.002], [0.0, 0.0, 0.0], [2, 3]),
])
def test_warning_only_for_started_modes(quiet_mode_one_case, f0, fdot0, expected):
    """Reference: a mode with f_i(0) = ḟ_i(0) = 0 stays 0 in the uncoupled solution (exactly, so
    its form cannot err); on the case above (mpmath: ε_1 < 10 % < ε_2, ε_3) only the started
    modes 2, 3 may be named, and mode 1 never."""
    case = quiet_mode_one_case(f0, fdot0)
    solution, caught = run(case, np.linspace(0.0, case.t_end, 201))
    assert warned_modes(caught) == expected
    assert len(caught) == (1 if expected else 0)
    for i in range(3):
        if f0[i] == 0 and fdot0[i] == 0:
            assert np.all(solution.f[i] == 0)


def worked_example_case():
    beam, schedule = ap.Beam(500.0, 0.5), ap.Uniform(2.0, 28.0 / 300.0)
    f0, fdot0 = ap.modes_from_deflection(beam, schedule, 0.1)
    return ap.Case(beam, schedule, f0, fdot0, 300.0)


def test_silent_on_worked_example(beam_modes):
    """Reference: the worked example (Beam(500, 0.5), L from 2 m to 30 m in 300 s, 0.1 m at the
    tip): mode 1's smallest argument λ_1² (EI/m)^(1/2) / (V L_end) ≈ 40 gives an mpmath ε below
    10 %; no warning."""
    lam, _, nu = beam_modes
    z_end = lam[0] ** 2 * math.sqrt(1000.0) / (28.0 / 300.0) / 30.0
    assert mp_error(nu[0], z_end) < 0.1
    _, caught = run(worked_example_case(), np.linspace(0.0, 300.0, 601))
    assert caught == []


@pytest.fixture(scope="module")
def paper_expectations(beam_modes):
    """The modes whose mpmath ε at the smallest Bessel argument of the paper's cases exceeds
    10 %, from the orders and arguments written out (Tables 1, 2): uniform beam ν_i of Eq. 15,
    z = β_i / L_end; exponential beam ν_i = B_ii^(1/2)/2, z = β_ie (L0/L_end)², β_ie =
    (EI λ_i⁴ / 4 b² m L0⁴)^(1/2) (Eq. 20); tether ν_i = (1 + 4 i²π²/3)^(1/2), z = λ_i at t = 0
    (L largest), λ_i = (2/c) iπΩ (3 ms / ρ L0)^(1/2) (Eq. 40b)."""
    lam, B, nu_uniform = beam_modes
    EI, m = 3798.0, 0.599
    z_uniform = lam**2 * math.sqrt(EI / m) / 0.25 / (2.0 + 0.25 * 592.0)
    b, L_end = 7.29e-3, 2.0 * math.exp(7.29e-3 * 592.0)
    z_exponential = np.sqrt(EI * lam**4 / (4 * b**2 * m * 2.0**4)) * (2.0 / L_end) ** 2
    i = np.arange(1, 4)
    nu_tether = np.sqrt(1 + 4 * i**2 * np.pi**2 / 3)
    z_tether = 2 / 3.5e-4 * i * np.pi * 1.16e-3 * np.sqrt(3 * 550.0 / (8.3e-3 * 2e4))
    orders = {"uniform": (nu_uniform, z_uniform), "exponential": (np.sqrt(B) / 2, z_exponential),
              "tether": (nu_tether, z_tether)}
    return {name: [k + 1 for k in range(3) if mp_error(nu[k], z[k]) > 0.1]
            for name, (nu, z) in orders.items()}


@pytest.mark.parametrize("name, modes", [("uniform", []), ("exponential", [3]),
                                         ("tether", [1, 2, 3])])
def test_paper_cases(name, modes, paper_expectations):
    """Reference: paper_expectations (mpmath ε at the independently computed ν_i and smallest
    z_i): the uniform case is silent, the exponential case warns for mode 3 only, the tether for
    modes 1, 2, 3."""
    assert paper_expectations[name] == modes
    case = ap.paper_case(name)
    _, caught = run(case, np.linspace(0.0, case.t_end, 1001))
    assert warned_modes(caught) == modes
    assert len(caught) == (1 if modes else 0)


def test_bessel_form_never_warns(beam_modes):
    """Reference: the warning concerns the large-argument form only (the uncoupled docstring):
    form='bessel' (scipy and mpmath) is silent on the cases where form='asymptotic' warns."""
    lam, _, _ = beam_modes
    soft = soft_case(10.0, 0.1, 0.9, [0.1, 0.01, 0.002], [0.0, 0.0, 0.0], lam[0])
    for case, t in ((soft, np.linspace(0.0, soft.t_end, 301)),
                    (ap.paper_case("tether"), np.linspace(0.0, 5000.0, 301)),
                    (ap.paper_case("exponential"), np.linspace(0.0, 592.0, 301))):
        assert run(case, t)[1] != []
        assert run(case, t, form="bessel", library="scipy")[1] == []
    assert run(soft, np.linspace(0.0, soft.t_end, 21), form="bessel", library="mpmath")[1] == []


def test_square_linear_never_warns():
    """Reference: Eq. 31 is the exact uncoupled solution of the square-linear case for both forms
    (no Bessel function, nothing to approximate): silent for the paper's case and for a soft
    beam, Beam(1, 1) with L² = 1 + 2t for 200 s (D_11 = λ_1⁴/c² - B_11/4 ≈ 2.96 > 1/4)."""
    cases = [ap.paper_case("square"),
             ap.Case(SOFT, ap.SquareLinear(1.0, 2.0), [0.1, 0.01, 0.002], [0.0, 0.0, 0.0], 200.0)]
    for case in cases:
        assert run(case, np.linspace(0.0, case.t_end, 401))[1] == []

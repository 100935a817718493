"""Amplitude envelopes (appendage.envelopes) against references with a known power of L: pure and
rippled power laws, WKB-shaped synthetic signals, the closed form Eq. 31 of the square case
(amplitude exactly ∝ L), the exact coupled solution Eq. 29, and Bessel solutions of the tether's
uncoupled mode equation (Eqs. 40a, 41) written here with scipy.special."""

import math

import mpmath
import numpy as np
import pytest
from scipy import special

import appendage as ap
from appendage.envelopes import fit_exponent, log_length_times, modal_amplitude, peak_envelope

BEAM = ap.Beam(3798.0, 0.599)                 # Table 1
TETHER = ap.Tether(550.0, 8.3e-3, 1.16e-3)    # Tables 1 and 2


@pytest.mark.parametrize("p", [-0.25, 0.5, 1.0, 2.5])
def test_fit_of_a_pure_power_law(p):
    """Reference: amplitude = 3 L^p exactly; slope p to round-off, no residual."""
    L = np.geomspace(2.0, 150.0, 50)
    fit = fit_exponent(L, 3.0 * L**p)
    assert abs(fit.exponent - p) < 1e-12
    assert abs(fit.intercept - math.log(3.0)) < 1e-11
    assert fit.stderr < 1e-6 and fit.max_deviation < 1e-12   # stderr: sqrt of round-off


def test_fit_of_a_rippled_power_law():
    """Reference: L^(1/2) (1 + 0.05 sin(40 ln L)), a ±5 % ripple over 10.8 ripple periods: the
    slope stays within 0.001 of 1/2 (measured 1e-5: the ripple averages out) and the largest
    deviation from the fitted line is the ripple itself, 0.05 ± 0.01."""
    L = np.geomspace(2.0, 150.0, 2001)
    fit = fit_exponent(L, L**0.5 * (1.0 + 0.05 * np.sin(40.0 * np.log(L))))
    assert abs(fit.exponent - 0.5) < 0.001
    assert 0.04 < fit.max_deviation < 0.06


def synthetic(case, p, t):
    """f = L^p cos θ with θ̇ = ω_1 = C_11(L)^(1/2) exactly, and its exact ḟ, for mode 1 of
    ``case`` (θ by cumulative trapezoid on a grid 20x finer than t)."""
    fine = np.linspace(t[0], t[-1], 20 * len(t) + 1)
    omega = np.sqrt(case.system.stiffness(case.schedule.length(fine), 1)[0])
    theta = np.interp(t, fine, np.concatenate([[0.0], np.cumsum(
        (omega[1:] + omega[:-1]) / 2 * np.diff(fine))]))
    L, Ldot = case.schedule.length(t), case.schedule.rate(t)
    w = np.sqrt(case.system.stiffness(L, 1)[0])
    f = L**p * np.cos(theta)
    fdot = p * L ** (p - 1) * Ldot * np.cos(theta) - L**p * w * np.sin(theta)
    return ap.Solution.of(case, t, f[None, :], fdot[None, :])


SYNTHETIC = [
    (ap.Case(BEAM, ap.Uniform(2.0, 0.25), [1.0], [0.0], 592.0), 1.0),
    (ap.Case(BEAM, ap.SquareLinear(150.0, -38.0), [1.0], [0.0], 592.0), 1.0),
    (ap.Case(TETHER, ap.Exponential(20_000.0, -3.5e-4), [1.0], [0.0], 5000.0), -0.25),
    (ap.Case(TETHER, ap.Exponential(3475.5, 3.5e-4), [1.0], [0.0], 5000.0), -0.25),
]


@pytest.mark.parametrize(("case", "p"), SYNTHETIC)
def test_adiabatic_amplitude_of_a_wkb_signal(case, p):
    """Reference: f = L^p cos θ, θ̇ = ω exactly. Then a² = L^(2p) [cos²θ + (η cos θ - sin θ)²]
    with η = p L̇/(L ω) = ± p · slowness, so |a / L^p - 1| ≤ |η| (1 + |η|) pointwise, and the
    fitted exponent is p within 0.01 (measured at most 0.0048: samples evenly spaced in t
    weigh the ripple unevenly)."""
    t = np.linspace(0.0, case.t_end, 4001)
    solution = synthetic(case, p, t)
    amplitude = modal_amplitude(case, solution)
    eta = abs(p) * amplitude.slowness[0]
    assert np.all(np.abs(amplitude.modal[0] / solution.length**p - 1) <= eta * (1 + eta) + 1e-12)
    assert abs(fit_exponent(solution.length, amplitude.modal[0]).exponent - p) < 0.01


def test_omega_and_slowness():
    """ω_i = λ_i² (EI/m)^(1/2) / L² (Eq. 8c) and slowness |L̇/L| / ω_i = V L / (λ_i² (EI/m)^(1/2))
    for the uniform beam; for the tether ω_i = iπΩ (3 m_s / ρ L)^(1/2) (T = 3 m_s Ω² L)."""
    case = ap.Case(BEAM, ap.Uniform(2.0, 0.25), [1.0, 0.0], [0.0, 0.0], 592.0)
    t = np.linspace(0.0, 592.0, 7)
    amplitude = modal_amplitude(case, ap.integrate(case, t, rtol=1e-6))
    lam2 = np.array([1.8751040687119611, 4.6940911329741745]) ** 2   # roots of Eq. 6c
    L = 2.0 + 0.25 * t
    omega = np.outer(lam2 * math.sqrt(3798.0 / 0.599), L**-2.0)
    assert np.allclose(amplitude.omega, omega, rtol=1e-12, atol=0)
    assert np.allclose(amplitude.slowness, 0.25 / L / omega, rtol=1e-12, atol=0)
    tether = ap.Case(TETHER, ap.Exponential(20_000.0, -3.5e-4), [1.0, 1.0], [0.0, 0.0], 5000.0)
    amplitude = modal_amplitude(tether, ap.integrate(tether, t * 5000 / 592, rtol=1e-6))
    L = amplitude.length
    omega = np.outer([math.pi, 2 * math.pi], 1.16e-3 * np.sqrt(3 * 550.0 / (8.3e-3 * L)))
    assert np.allclose(amplitude.omega, omega, rtol=1e-12, atol=0)
    assert np.allclose(amplitude.slowness, 3.5e-4 / omega, rtol=1e-12, atol=0)


def test_deflection_units():
    """Reference: the cantilever tip value |φ̂_i(1)| = 2 (orthonormal cantilever modes) with the
    L^(-1/2) of Eq. 6a; the string value |√2 sin(iπ/2)| = √2, 0, √2 at the midpoint (Eq. 34b)."""
    beam = ap.paper_case("square")
    t = np.linspace(0.0, 592.0, 11)
    amplitude = modal_amplitude(beam, ap.square_exact(beam, t))
    assert np.allclose(amplitude.deflection, 2.0 * amplitude.modal / np.sqrt(amplitude.length),
                       rtol=1e-12, atol=0)
    tether = ap.paper_case("tether")
    amplitude = modal_amplitude(tether, ap.integrate(tether, t * 5000 / 592, rtol=1e-6))
    factor = np.array([math.sqrt(2), 0.0, math.sqrt(2)])[:, None]
    assert np.allclose(amplitude.deflection, factor * amplitude.modal, rtol=1e-12, atol=1e-12)


def square_eq31(case, t):
    """Eq. 31 written out: f_i = L cos(2 w_i ln L + ψ_i), w_i = (D_ii - 1/4)^(1/2),
    D_ii = (EI/m c²) λ_i⁴ - B_ii/4, with ḟ_i by hand (L̇ = c / 2L). Returns (f, ḟ, w)."""
    c = case.schedule.c
    lam4 = ap.cantilever_roots(case.n) ** 4
    _, B = ap.beam_matrices(case.n)
    w = np.sqrt(3798.0 / 0.599 * lam4 / c**2 - np.diag(B) / 4 - 0.25)
    psi = np.array([0.3, 1.1, 2.0])[: case.n, None]
    L = case.schedule.length(t)
    phase = 2 * np.outer(w, np.log(L)) + psi
    Ldot = c / (2 * L)
    f = L * np.cos(phase)
    fdot = Ldot * np.cos(phase) - L * np.sin(phase) * 2 * np.outer(w, Ldot / L)
    return f, fdot, w


@pytest.mark.parametrize("c", [38.0, -38.0])
def test_eq31_solves_eq30_and_has_exponent_one_half(c):
    """Reference: Eq. 31, whose amplitude is exactly L (f) and L^(1/2) (u). First check by
    mpmath.diff that it solves the uncoupled Eq. 24, f̈ + (c²/L⁴) D_ii f = 0 (A_ii = 0), to a
    relative residual below 1e-8; then the fitted exponents are 1 and 1/2 within 0.0015 (measured
    5e-4 for mode 1, samples evenly spaced in ln L; a_i has
    a ripple of relative size ≤ slowness = c / (2 λ_i² (EI/m)^(1/2)) ≈ 0.07 for mode 1, periodic
    in ln L, which the fit averages over about ten periods)."""
    L0 = 2.0 if c > 0 else 150.0
    case = ap.Case(BEAM, ap.SquareLinear(L0, c), [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], 592.0)
    _, _, w = square_eq31(case, np.array([0.0]))
    lam4 = ap.cantilever_roots(3) ** 4
    D = 3798.0 / 0.599 * lam4 / c**2 - np.diag(ap.beam_matrices(3)[1]) / 4
    for i in range(3):
        def f(t, i=i):
            L = mpmath.sqrt(L0**2 + c * t)
            return L * mpmath.cos(2 * w[i] * mpmath.log(L) + [0.3, 1.1, 2.0][i])
        for t in (10.0, 300.0, 580.0):
            L = math.sqrt(L0**2 + c * t)
            residual = mpmath.diff(f, t, 2) + c**2 / L**4 * D[i] * f(t)
            assert abs(residual) < 1e-8 * c**2 / L**4 * D[i] * L
    L = np.geomspace(L0, math.sqrt(L0**2 + 592.0 * c), 4001)
    t = np.sort((L**2 - L0**2) / c)        # evenly spaced in ln L: each ripple weighs the same
    f, fdot, _ = square_eq31(case, t)
    amplitude = modal_amplitude(case, ap.Solution.of(case, t, f, fdot))
    for i in range(3):
        assert abs(fit_exponent(amplitude.length, amplitude.modal[i]).exponent - 1.0) < 0.0015
        assert abs(fit_exponent(amplitude.length, amplitude.deflection[i]).exponent - 0.5) < 0.0015


def test_exact_coupled_square_solution_has_exponent_one_half():
    """Reference: Eq. 29 (the exact solution of the coupled Eq. 24) for the paper's square case;
    the coupling leaves the fitted exponent of every mode's tip share within 0.003 of 1/2."""
    case = ap.paper_case("square")
    L = np.geomspace(2.0, 150.0, 2001)
    t = np.clip((L**2 - 4.0) / 38.0, 0.0, case.t_end)   # evenly spaced in ln L
    amplitude = modal_amplitude(case, ap.square_exact(case, t))
    for i in range(3):
        assert abs(fit_exponent(amplitude.length, amplitude.deflection[i]).exponent - 0.5) < 0.003


def tether_bessel(case, t, i, mix):
    """f_i = τ [J_ν(λ_i τ) + mix Y_ν(λ_i τ)] of Eq. 41, τ = (L_o/L)^(1/2) (Eq. 38), with λ_i and
    ν_i = (1 + 4 h_i)^(1/2), h_i = i²π²/3 (Eq. 40b), from the physical parameters; ḟ by the chain
    rule, dτ/dt = (c/2) τ (c < 0 deploys: Eq. 40a holds with λ_i² and |c|).
    Returns (f, ḟ, λ_i, ν_i, c)."""
    c, L0 = -case.schedule.rate_constant, case.schedule.L0
    lam = 2 / abs(c) * i * math.pi * 1.16e-3 * math.sqrt(3 * 550.0 / (8.3e-3 * L0))
    nu = math.sqrt(1 + 4 * i**2 * math.pi**2 / 3)
    tau = np.exp(c * t / 2)
    z = lam * tau
    Z = special.jv(nu, z) + mix * special.yv(nu, z)
    dZ = special.jvp(nu, z) + mix * special.yvp(nu, z)
    return tau * Z, c / 2 * tau * (Z + z * dZ), lam, nu, c


@pytest.mark.parametrize("schedule", [ap.Exponential(20_000.0, -3.5e-4),
                                      ap.Exponential(3475.5, 3.5e-4)])
@pytest.mark.parametrize(("i", "mix"), [(1, 0.0), (1, 0.7), (3, -1.3)])
def test_tether_bessel_solution_has_exponent_minus_one_quarter(schedule, i, mix):
    """Reference: the Bessel solution Eq. 41 (scipy.special), checked by mpmath.diff to solve the
    uncoupled mode equation of Eq. 35 with A_ii = 1/2, B_ii = 1/2 + i²π²/3 (relative residual
    < 1e-7). Its WKB amplitude has exponent -1/4 within 3e-4 (measured within 1.1e-4 for
    retrieval and deployment): the first-derivative term 2 (L̇/L) A_ii ḟ is what turns the
    ω^(-1/2) ∝ L^(1/4) of a plain oscillator into L^(-1/4)."""
    case = ap.Case(TETHER, schedule, [1.0] * 3, [0.0] * 3, 5000.0)
    _, _, lam, nu, c = tether_bessel(case, np.array([0.0]), i, mix)
    L0 = schedule.L0
    omega2 = (i * math.pi) ** 2 * 3 * 550.0 * 1.16e-3**2 / 8.3e-3
    B = 0.5 + i**2 * math.pi**2 / 3

    def f(t):
        tau = mpmath.exp(c * t / 2)
        return tau * (mpmath.besselj(nu, lam * tau) + mix * mpmath.bessely(nu, lam * tau))

    for t in (100.0, 2500.0, 4900.0):
        L = L0 * math.exp(-c * t)
        stiffness = omega2 / L + c**2 / 2 - c**2 * B
        residual = mpmath.diff(f, t, 2) - c * mpmath.diff(f, t) + stiffness * f(t)
        scale = omega2 / L * math.hypot(f(t), mpmath.diff(f, t) / math.sqrt(omega2 / L))
        assert abs(residual) < 1e-7 * scale
    t = np.linspace(0.0, 5000.0, 2001)
    fi, fdot, *_ = tether_bessel(case, t, i, mix)
    f_all = np.zeros((3, len(t)))
    fdot_all = np.zeros((3, len(t)))
    f_all[i - 1], fdot_all[i - 1] = fi, fdot
    amplitude = modal_amplitude(case, ap.Solution.of(case, t, f_all, fdot_all))
    fit = fit_exponent(amplitude.length, amplitude.modal[i - 1])
    assert abs(fit.exponent + 0.25) < 3e-4


@pytest.mark.parametrize("p", [0.5, -0.25])
def test_peak_envelope_of_a_power_law_oscillation(p):
    """Reference: u = L^p cos θ sampled 40 times a period (evenly in θ); one peak per half
    period, and the peaks' fitted exponent is p within 0.005."""
    case = SYNTHETIC[0][0] if p > 0 else SYNTHETIC[2][0]
    fine = np.linspace(0.0, case.t_end, 400_001)
    omega = np.sqrt(case.system.stiffness(case.schedule.length(fine), 1)[0])
    theta = np.concatenate([[0.0], np.cumsum((omega[1:] + omega[:-1]) / 2 * np.diff(fine))])
    half_periods = theta[-1] / math.pi
    dense = np.interp(np.linspace(0.0, theta[-1], int(20 * half_periods) + 1), theta, fine)
    solution = synthetic(case, p, np.unique(np.clip(dense, 0.0, case.t_end)))
    tp, up = peak_envelope(solution.t, solution.f[0])
    assert abs(len(tp) - half_periods) <= 2
    assert abs(fit_exponent(case.schedule.length(tp), up).exponent - p) < 0.005


BAD_FITS = [
    (([1.0, 2.0, 3.0], [1.0, 0.0, 2.0]), "^amplitude must"),
    (([1.0, -2.0, 3.0], [1.0, 1.0, 2.0]), "^length must"),
    (([1.0, 2.0, np.nan], [1.0, 1.0, 2.0]), "^length must"),
    (([1.0, 2.0, 3.0], [1.0, np.inf, 2.0]), "^amplitude must"),
    (([1.0, 2.0, 3.0], [1.0, 2.0]), "^amplitude must have the shape"),
    (([1.0, 2.0], [1.0, 2.0]), "^length must have at least 3"),
    (([2.0, 2.0, 2.0], [1.0, 2.0, 3.0]), "^length must take more than one value"),
    ((np.ones((3, 3)), np.ones((3, 3))), "^length must be a 1-D"),
    ((["a", "b", "c"], [1.0, 2.0, 3.0]), "^length must"),
]


@pytest.mark.parametrize(("args", "message"), BAD_FITS)
def test_fit_exponent_rejects_bad_input(args, message):
    with pytest.raises(ValueError, match=message):
        fit_exponent(*args)


def test_modal_amplitude_rejects_bad_input():
    case = ap.paper_case("square")
    solution = ap.square_exact(case, np.linspace(0.0, 10.0, 5))
    with pytest.raises(ValueError, match="^case must"):
        modal_amplitude("square", solution)
    with pytest.raises(ValueError, match="^solution must"):
        modal_amplitude(case, solution.f)
    bad = ap.Solution(t=solution.t, f=solution.f, fdot=solution.fdot[:, :3],
                      length=solution.length, deflection=solution.deflection)
    with pytest.raises(ValueError, match="^solution must have f and fdot"):
        modal_amplitude(case, bad)
    bad = ap.Solution(t=solution.t, f=solution.f, fdot=solution.fdot,
                      length=-solution.length, deflection=solution.deflection)
    with pytest.raises(ValueError, match="^solution.length must"):
        modal_amplitude(case, bad)


@pytest.mark.parametrize(("t", "u", "message"), [
    ([0.0, 1.0, 1.0, 2.0], [0.0, 1.0, 0.0, 1.0], "^t must be a strictly increasing"),
    ([0.0, 1.0], [0.0, 1.0], "^t must be a strictly increasing"),
    ([0.0, 1.0, 2.0], [0.0, 1.0], "^deflection must"),
    ([0.0, 1.0, 2.0], [0.0, np.nan, 1.0], "^deflection must"),
])
def test_peak_envelope_rejects_bad_input(t, u, message):
    with pytest.raises(ValueError, match=message):
        peak_envelope(t, u)


def test_cycle_means_of_a_sine_about_its_offset():
    """cycle_means: the per-cycle mean of 0.3 + sin over whole cycles is 0.3 (closed form), the
    unfinished last cycle is dropped, and so are cycles with too few points."""
    from appendage.envelopes import cycle_means

    t = np.linspace(0.0, 10.25, 4101)          # 10 whole cycles of period 1 and a quarter
    cycle_t, (mean,), inside = cycle_means(t, t, 0.3 + np.sin(2 * np.pi * t))
    assert len(mean) == 10 and np.allclose(mean, 0.3, atol=2e-3)
    assert np.allclose(cycle_t, np.arange(10) + 0.5, atol=2e-3)
    assert not inside[t >= 10].any()
    assert len(cycle_means(t, t, t, min_points=1000)[0]) == 0


@pytest.mark.parametrize("name", ["uniform", "exponential", "tether"])
def test_log_length_times_invert_the_length_law(name):
    # reference: the closed-form inverse of Eqs. 9 and 17, t = (L - L0)/V and ln(L/L0)/b
    case = ap.paper_case(name)
    times = log_length_times(case, 101)
    s = case.schedule
    lengths = np.geomspace(float(s.length(0.0)), float(s.length(case.t_end)), 101)
    exact = ((lengths - s.L0) / s.V if name == "uniform"
             else np.log(lengths / s.L0) / s.rate_constant)
    exact[-1] = case.t_end  # L(t_end) rounds; the grid ends at t_end by construction
    assert np.abs(times - exact).max() < 1e-6 * case.t_end
    with pytest.raises(ValueError, match="samples must be at least 2"):
        log_length_times(case, 1)

"""appendage.envelopes by a mode's phase (first written for the page "What the model leaves out",
book/assumptions.ipynb): a mode's frequency with the systems' switches
(``envelopes.modal_frequency``), its amplitude and accumulated phase
(``envelopes.modal_oscillation``) and a time grid evenly spaced in a mode's phase
(``envelopes.phase_times``) and a running mean over a span of phase (``envelopes.phase_average``),
against closed forms and the coefficients of Eq. 7 / Eq. 35."""

import numpy as np
import pytest

import appendage as ap
from appendage.envelopes import (
    modal_amplitude,
    modal_frequency,
    modal_oscillation,
    phase_average,
    phase_times,
)

BEAM = ap.Beam(3798.0, 0.599)                 # Table 1
TETHER = ap.Tether(550.0, 8.3e-3, 1.16e-3)    # Tables 1 and 2


def test_phase_of_a_harmonic_oscillation():
    """Reference: at a constant length f = cos(ωt + 0.3), ḟ = -ω sin(ωt + 0.3) exactly, over
    80 periods sampled at 1 rad of phase: θ = ωt + 0.3 to round-off (unwrapped, no 2π slips).
    (A schedule's rate must be nonzero: V = 1e-15 m/s moves L by 1e-13 m over the run, a change of
    ω far below round-off of the phase.)"""
    case = ap.Case(BEAM, ap.Uniform(5.0, 1e-15), [1.0], [0.0], 100.0)
    omega = float(np.sqrt(BEAM.stiffness(5.0, 1)[0]))
    t = np.linspace(0.0, 80 * 2 * np.pi / omega, 503)
    f, fdot = np.cos(omega * t + 0.3), -omega * np.sin(omega * t + 0.3)
    theta = modal_oscillation(case, ap.Solution.of(case, t, f[None, :], fdot[None, :])).phase
    assert theta.shape == (1, len(t))
    np.testing.assert_allclose(theta[0], omega * t + 0.3, rtol=0, atol=1e-10)


def test_phase_of_the_uniform_closed_form():
    """Reference: Eq. 16a, f_i = L D_i cos(β_i/L + Ψ_i) (``uncoupled``, form="asymptotic"), whose
    phase advances by β_i (1/L_i - 1/L), β_i = (EI λ_i⁴/m V²)^½, over the paper's uniform
    deployment. The measure departs from it by the ripple of (f, -ḟ/ω), at most
    arctan of the slowness |L̇/L|/ω_i (p_f = 1): the error stays below 1.05 × that bound at every
    sample (each mode), and the phase gained is 552 rad for mode 1."""
    case = ap.paper_case("uniform")
    t = phase_times(case, 4001, mode=3)
    solution = ap.uncoupled(case, t, form="asymptotic")
    theta = modal_oscillation(case, solution).phase
    L = solution.length
    beta = np.sqrt(BEAM.stiffness(1.0, 3)) / 0.25
    slowness = 0.25 / L / np.sqrt(BEAM.stiffness(L, 3))
    expected = np.outer(beta, 1 / L[0] - 1 / L)
    error = np.abs(theta - theta[:, :1] - expected)
    assert np.all(error <= 1.05 * (np.arctan(slowness) + np.arctan(slowness[:, :1])))
    assert abs(theta[0, -1] - theta[0, 0] - 552.3) < 0.1


@pytest.mark.parametrize("name", ap.CASE_NAMES)
def test_phase_times_are_evenly_spaced_in_phase(name):
    """Reference: the bare phase written out, √k_i ∫ L^(-p/2) dt in closed form: uniform
    (1/V)(1/L_i - 1/L), exponential (1 - (L_i/L)²)/(2b L_i²), square (1/c) ln(L²/L_i²),
    tether (2/c)(L_o^(-1/2))(e^(ct/2) - 1), p = 4 for the beams and 1 for the tether. At the
    returned times it is evenly spaced to 1e-6 of the total; the grid starts at 0, ends at t_end
    and increases strictly."""
    case = ap.paper_case(name)
    t = phase_times(case, 1001, mode=2)
    L = case.schedule.length(t)
    L0 = case.schedule.length(0.0)
    stretched = {
        "uniform": lambda: (1 / L0 - 1 / L) / 0.25,
        "exponential": lambda: (1 - (L0 / L) ** 2) / (2 * 7.29e-3 * L0**2),
        "square": lambda: np.log(L**2 / L0**2) / 38.0,
        "tether": lambda: 2 / 3.5e-4 * L0**-0.5 * (np.exp(3.5e-4 * t / 2) - 1),
    }[name]()
    k, _ = case.system.stiffness_law(2)
    phase = np.sqrt(k[1]) * stretched
    assert t[0] == 0.0 and t[-1] == case.t_end and np.all(np.diff(t) > 0)
    np.testing.assert_allclose(phase, np.linspace(0.0, phase[-1], len(t)), rtol=0,
                               atol=1e-6 * phase[-1])


@pytest.mark.parametrize(("kwargs", "message"), [
    (dict(samples=1), "samples"), (dict(samples=2.5), "samples"),
    (dict(samples=10, mode=0), "mode"), (dict(samples=10, fine=2), "fine"),
    (dict(samples=True), "samples")])
def test_phase_times_rejects_bad_input(kwargs, message):
    """Bad counts are ValueErrors that name the parameter; a non-case too."""
    with pytest.raises(ValueError, match=message):
        phase_times(ap.paper_case("tether"), **kwargs)
    with pytest.raises(ValueError, match="case"):
        phase_times("tether", 10)


def test_modal_oscillation_rejects_bad_input():
    """A solution that is not a Solution, or a case that is not a Case, is a ValueError."""
    case = ap.paper_case("tether")
    with pytest.raises(ValueError, match="solution"):
        modal_oscillation(case, np.zeros((3, 4)))
    with pytest.raises(ValueError, match="case"):
        modal_frequency("tether", [0.0])


SWITCHED = {
    "exponential beam": ap.Case(ap.Beam(3798.0, 0.599, axial_inertia=True),
                                ap.Exponential(2.0, 7.29e-3), [1.0, 0.1, 0.0], [0.0] * 3, 592.0),
    "square beam": ap.Case(ap.Beam(3798.0, 0.599, axial_inertia=True),
                           ap.SquareLinear(2.0, 38.0), [1.0, 0.1, 0.0], [0.0] * 3, 592.0),
    "tether, both switches": ap.Case(ap.Tether(550.0, 8.3e-3, 1.16e-3, True, True),
                                     ap.Exponential(20_000.0, -3.5e-4), [1.0, 0.1, 0.0],
                                     [0.0] * 3, 5000.0),
}


@pytest.mark.parametrize("name", SWITCHED)
def test_modal_frequency_is_the_stiffness_diagonal_of_the_coefficients(name):
    """Second route: Eq. 7 / Eq. 35 as the package integrates it, f̈ = K f + G ḟ
    (``system.coefficients``), has the stiffness diagonal
    ω_i² = -K_ii + (L̇/L)² B_ii - (L̈/L) A_ii (the terms that are not stiffness taken back out),
    at 7 times, to 1e-12 relative; the paper's model gives ``modal_amplitude``'s ω bitwise, and a
    switched model differs from it (by more than 1e-3 relative somewhere)."""
    case = SWITCHED[name]
    t = np.linspace(0.0, case.t_end, 7)
    coefficients = case.system.coefficients(3, case.schedule)
    A, B = case.system.matrices(3)
    expected = []
    for time in t:
        K, _ = coefficients(time)
        _, rate, accel = case.schedule.relative_rates(time)
        expected.append(-np.diag(K) + rate**2 * np.diag(B) - accel * np.diag(A))
    omega = modal_frequency(case, t)
    np.testing.assert_allclose(omega**2, np.array(expected).T, rtol=1e-12)
    paper = ap.Case(ap.paper_case("tether" if "tether" in name else "uniform").system,
                    case.schedule, case.f0, case.fdot0, case.t_end)
    solution = ap.Solution.of(paper, t, np.ones((3, 7)), np.ones((3, 7)))
    np.testing.assert_array_equal(modal_frequency(paper, t), modal_amplitude(paper, solution).omega)
    np.testing.assert_array_equal(modal_oscillation(paper, solution).amplitude,
                                  modal_amplitude(paper, solution).modal)
    assert np.abs(omega / modal_frequency(paper, t) - 1).max() > 1e-3


def test_modal_frequency_rejects_a_buckled_mode():
    """Reference: the exponential beam with axial inertia from 200 m, where the compression's
    diagonal b² E_11 exceeds Λ_11 = EI λ_1⁴ / m L⁴ (1.7 times): a ValueError, not a NaN."""
    case = ap.Case(ap.Beam(3798.0, 0.599, axial_inertia=True), ap.Exponential(200.0, 7.29e-3),
                   [1.0], [0.0], 10.0)
    with pytest.raises(ValueError, match="axial force"):
        modal_frequency(case, [0.0])


def uneven_phase():
    """θ from 0 to 200 rad on 6001 samples, unevenly spaced (steps 0.027 to 0.040 rad)."""
    u = np.linspace(0.0, 1.0, 6001)
    return 200.0 * (u + 0.1 * np.sin(2 * np.pi * u) / np.pi)


def test_phase_average_removes_the_ripple():
    """Reference: 0.3 + 0.01 θ + 0.05 sin θ + 0.02 sin 2θ averaged over 2π of θ is 0.3 + 0.01 θ
    wherever the window fits (θ in [π, 200 - π]); the trapezoid rule on this grid (≤ 0.04 rad
    steps) leaves under 1e-5 (measured 1e-7)."""
    theta = uneven_phase()
    values = 0.3 + 0.01 * theta + 0.05 * np.sin(theta) + 0.02 * np.sin(2 * theta)
    mean = phase_average(theta, values)
    inside = (theta >= np.pi) & (theta <= theta[-1] - np.pi)
    np.testing.assert_allclose(mean[inside], (0.3 + 0.01 * theta)[inside], rtol=0, atol=1e-5)


def test_phase_average_of_a_line_and_its_ends():
    """Reference: a line a + bθ is its own average inside (to round-off: the trapezoid rule is
    exact for it); at the ends the window is cut to [θ_0, θ_0 + π] and [θ_end - π, θ_end], whose
    means are a + b(θ_0 + π/2) and a + b(θ_end - π/2)."""
    theta = uneven_phase()
    mean = phase_average(theta, 2.0 - 0.5 * theta)
    inside = (theta >= np.pi) & (theta <= theta[-1] - np.pi)
    np.testing.assert_allclose(mean[inside], (2.0 - 0.5 * theta)[inside], rtol=1e-12)
    assert mean[0] == pytest.approx(2.0 - 0.5 * np.pi / 2, rel=1e-12)
    assert mean[-1] == pytest.approx(2.0 - 0.5 * (theta[-1] - np.pi / 2), rel=1e-12)


@pytest.mark.parametrize(("phase", "values", "span", "message"), [
    ([0.0, 1.0, 1.0], [1.0, 2.0, 3.0], 1.0, "phase"), ([0.0], [1.0], 1.0, "phase"),
    ([0.0, 1.0], [1.0, np.nan], 1.0, "values"), ([0.0, 1.0], [1.0], 1.0, "values"),
    ([0.0, 1.0], [1.0, 2.0], 0.0, "span"), ("ab", [1.0, 2.0], 1.0, "phase")])
def test_phase_average_rejects_bad_input(phase, values, span, message):
    """Bad input is a ValueError that names it."""
    with pytest.raises(ValueError, match=message):
        phase_average(phase, values, span)

"""Modal damping at the instantaneous frequency (``Beam(damping_ratio)``): the parameter's range,
the logarithmic decrement at a fixed length, and the damped adiabatic law of a slow deployment."""

import numpy as np
import pytest
from scipy.integrate import quad

import appendage as ap
from conftest import Fixed, action, peaks


@pytest.mark.parametrize("value", [-0.1, 1.0, 1.5, float("nan"), float("inf"), True, None])
def test_damping_ratio_is_checked(value):
    """A damping ratio outside [0, 1), or not a number, is refused, naming the range."""
    with pytest.raises(ValueError, match=r"damping_ratio must be a real number in \[0, 1\)"):
        ap.Beam(1.0, 1.0, damping_ratio=value)


@pytest.mark.parametrize("tip_mass", [0.0, 1.0])
def test_logarithmic_decrement_at_a_fixed_length(tip_mass):
    """Reference: the logarithmic decrement of a viscously damped oscillator, δ = 2πζ/√(1 - ζ²).
    A unit beam at a fixed length (DOP853, 3 shapes) started in its first frozen mode, with and
    without a tip mass (M = mL): δ over 10 periods, from the tip-deflection peaks, agrees to 1e-6
    relative (measured 1.8e-9 and 1.7e-9)."""
    zeta, n = 0.05, 3
    beam = ap.Beam(1.0, 1.0, tip_mass=tip_mass, damping_ratio=zeta)
    omega, V = beam.frozen_modes(1.0, n)
    period = 2 * np.pi / (omega[0] * np.sqrt(1 - zeta**2))
    t_end = 11.5 * period
    case = ap.Case(beam, Fixed(1.0), V[:, 0] * 1e-2, -zeta * omega[0] * V[:, 0] * 1e-2, t_end)
    t = np.linspace(0.0, t_end, 8001)
    u = ap.integrate(case, t, method="DOP853", rtol=1e-11).deflection
    top = peaks(t, u * np.sign(u[0]))
    measured = np.log(top[0] / top[10]) / 10
    assert abs(measured / (2 * np.pi * zeta / np.sqrt(1 - zeta**2)) - 1) < 1e-6


@pytest.mark.parametrize("tip_mass", [0.0, 1.0])
def test_damped_adiabatic_law(tip_mass):
    """Reference: a slowly varying, lightly damped oscillator keeps E/ω times
    exp(2 ∫ζ ω_1 dt) (the adiabatic law with the damping's decay; ω_1(L) from
    ``frozen_modes``, ∫ by scipy.integrate.quad). A unit beam deployed from 1 to 2 m at 4 mm/s
    with ζ = 0.002 (the action falls to 0.172 bare, 0.416 with M = m L0): within 1e-2 (measured
    8.4e-4 bare, 2.6e-3 with the tip mass)."""
    zeta, n = 0.002, 4
    beam = ap.Beam(1.0, 1.0, tip_mass=tip_mass, damping_ratio=zeta)
    schedule = ap.Uniform(1.0, 4e-3)
    _, V = beam.frozen_modes(1.0, n)
    case = ap.Case(beam, schedule, V[:, 0] * 1e-2, np.zeros(n), 250.0)
    t = np.linspace(0.0, 250.0, 101)
    J = action(beam, ap.integrate(case, t, method="magnus", rtol=1e-9))
    rate = lambda time: beam.frozen_modes(schedule.length(time), n)[0][0]  # noqa: E731
    decay = np.array([quad(rate, 0.0, time)[0] for time in t])
    assert np.abs(J / J[0] * np.exp(2 * zeta * decay) - 1).max() < 1e-2

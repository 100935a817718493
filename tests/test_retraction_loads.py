"""appendage.studies.retraction_loads: the vibration energy against quadrature of the deflection
over the beam and against the closed-form solution of a frozen length, the root moment it rests
on (``truncation.root_moment``) against
φ̂_i''(0) = 2 λ_i² and a finite difference of the deflection, and the laws L^(-2), L^(-3/2) of the
module docstring on the book's uniform retraction."""

from types import SimpleNamespace

import numpy as np
import pytest
from scipy.integrate import quad

import appendage as ap
from appendage.studies import amplitude_laws, retraction_loads, truncation

BEAM = ap.Beam(EI=3798.0, m=0.599)
F, FDOT, L = np.array([0.3, -0.05, 0.01]), np.array([0.02, 0.4, -0.3]), 7.3


def _state(f, fdot, length):
    return SimpleNamespace(f=np.asarray(f)[:, None], fdot=np.asarray(fdot)[:, None],
                           length=np.array([length]))


def _case(schedule):
    return ap.Case(BEAM, schedule, F, FDOT, 10.0)


def test_energy_against_quadrature_over_the_beam():
    """½ ∫ m u_t² dy + ½ ∫ EI u_yy² dy by scipy's quad over y, with u = L^(-1/2) Σ f_i φ̂_i(y/L)
    and u_yy = L^(-5/2) Σ f_i φ̂_i''(y/L) written out (no orthonormality, no λ⁴)."""
    def velocity(y):
        return sum(d * ap.cantilever_shape(i + 1, y / L) for i, d in enumerate(FDOT)) / L**0.5

    def curvature(y):
        return sum(f * ap.cantilever_shape(i + 1, y / L, 2) for i, f in enumerate(F)) / L**2.5

    kinetic = 0.5 * BEAM.m * quad(lambda y: velocity(y) ** 2, 0, L, epsabs=0, epsrel=1e-12)[0]
    bending = 0.5 * BEAM.EI * quad(lambda y: curvature(y) ** 2, 0, L, epsabs=0,
                                   epsrel=1e-12)[0]
    energy = retraction_loads.vibration_energy(_case(ap.Uniform(L, 1.0)), _state(F, FDOT, L))
    assert energy[0] == pytest.approx(kinetic + bending, rel=1e-9)


def test_energy_is_conserved_at_a_frozen_length():
    """A length that barely moves (V = 1e-9 m/s over 10 s): Eq. 7 integrated by DOP853 keeps
    E = ½ m Σ (ḟ_i(0)² + ω_i² f_i(0)²), the energy of the closed-form free vibration
    f_i = f_i(0) cos ω_i t + (ḟ_i(0)/ω_i) sin ω_i t, to the integrator's rtol."""
    case = _case(ap.Uniform(L, 1e-9))
    solution = ap.integrate(case, np.linspace(0.0, 10.0, 201), method="DOP853", rtol=1e-11,
                            atol=1e-14)
    omega2 = BEAM.EI * ap.cantilever_roots(3) ** 4 / (BEAM.m * L**4)
    closed = 0.5 * BEAM.m * (FDOT**2 + omega2 * F**2).sum()
    energy = retraction_loads.vibration_energy(case, solution)
    assert np.abs(energy / closed - 1).max() < 1e-7


def test_root_moment_against_the_root_curvature():
    """M = EI L^(-5/2) Σ 2 λ_i² f_i (φ̂_i''(0) = 2 λ_i² for Eq. 6a's shapes), and the same from a
    third-order one-sided finite difference of the deflection ``Beam.displacement`` at the root."""
    state = _state(F, FDOT, L)
    moment = truncation.root_moment(BEAM, state)[0]
    closed = BEAM.EI * L**-2.5 * (2 * ap.cantilever_roots(3) ** 2 * F).sum()
    assert moment == pytest.approx(closed, rel=1e-10)
    h = 1e-3
    u = [float(BEAM.displacement(F, L, k * h / L)) for k in range(4)]
    difference = (2 * u[0] - 5 * u[1] + 4 * u[2] - u[3]) / h**2
    assert moment == pytest.approx(BEAM.EI * difference, rel=1e-4)


def test_the_uniform_retraction_follows_the_adiabatic_laws():
    """The book's uniform retraction (150 m to 2 m in 592 s, 201 samples even in ln L): energy
    ∝ L^(-2) and root moment ∝ L^(-3/2) (module docstring) within 0.02 in the exponent; the tip
    amplitude falls about as L^(1/2) while the energy grows more than 10³ times."""
    case = amplitude_laws.runs()["uniform", "retraction"]
    loads = retraction_loads.loads(case, amplitude_laws.solve(case, samples=201))
    assert loads.length == pytest.approx((150.0, 2.0))
    assert loads.energy_fit.exponent == pytest.approx(-2.0, abs=0.02)
    assert loads.moment_fit.exponent == pytest.approx(-1.5, abs=0.02)
    assert loads.growth("tip") == pytest.approx((2 / 150) ** 0.5, rel=0.2)
    assert loads.growth("energy") > 1e3 and loads.growth("moment") > 300
    table = retraction_loads.loads_table({"uniform retraction": loads}).data.splitlines()
    assert table[2].startswith("| uniform retraction | 150 → 2.0 |")


def test_a_tether_is_refused():
    case = ap.paper_case("tether")
    with pytest.raises(ValueError, match="beam"):
        retraction_loads.vibration_energy(case, _state([1.0], [0.0], 2e4))

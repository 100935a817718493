"""The tether's scope (``studies.tether_scope``): the in-plane tilt, tension, libration and bow of
the paper's retrieval, and the out-of-plane orbit stiffness, each against an independent route."""

import matplotlib.pyplot as plt
import matplotlib.text
import numpy as np
import pytest
from scipy.integrate import quad, solve_bvp
from scipy.optimize import brentq

import appendage as ap
from appendage.studies import tether_scope as scope

CASE = ap.paper_case("tether")
MS, RHO, OMEGA, C, L0 = 550.0, 8.3e-3, 1.16e-3, 3.5e-4, 20_000.0   # Tables 1, 2


def torque_tilt(L, tether_mass):
    """The tilt θ at which the torques about the deployer balance for a chord held at θ̇ = 0,
    L̇ = -cL, written element by element: the Coriolis force 2ΩcL (per unit mass, along the track)
    and the gravity gradient's transverse part -3Ω² y sin θ cos θ on the subsatellite at y = L
    and (``tether_mass``) on each element ρ dy, integrated by scipy.integrate.quad; the root by
    brentq."""
    def torque(theta):
        per_mass = lambda y: y * (2 * OMEGA * C * L - 3 * OMEGA**2 * y * np.sin(theta)  # noqa: E731
                                  * np.cos(theta))
        rod = quad(lambda y: RHO * per_mass(y), 0.0, L)[0] if tether_mass else 0.0
        return MS * per_mass(L) + rod
    return brentq(torque, 0.0, np.pi / 4, xtol=1e-15)


@pytest.mark.parametrize("tether_mass", [False, True])
def test_tilt_is_the_torque_balance(tether_mass):
    """Reference: ``torque_tilt`` at L = 20 km and at the end of the run, to 1e-12 rad; the paper's
    mass model is ½ asin(4c/3Ω) = 0.20701 rad (11.861°, by hand: 4c/3Ω = 0.402299)."""
    t = np.array([0.0, CASE.t_end])
    expected = [torque_tilt(L, tether_mass) for L in CASE.schedule.length(t)]
    np.testing.assert_allclose(scope.tilt(CASE, t, tether_mass), expected, rtol=0, atol=1e-12)
    if not tether_mass:
        assert scope.tilt(CASE) == pytest.approx(0.5 * np.arcsin(0.402299), abs=1e-6)
        assert np.degrees(scope.tilt(CASE)) == pytest.approx(11.861, abs=1e-3)


def test_tilt_needs_a_slow_reeling():
    fast = ap.Case(CASE.system, ap.Exponential(L0, -1e-3), [1.0], [0.0], 100.0)
    with pytest.raises(ValueError, match="too fast"):
        scope.tilt(fast)
    with pytest.raises(ValueError, match="Tether"):
        scope.tilt(ap.paper_case("exponential"))


def test_tension_changes_are_the_radial_hill_equation():
    """Reference: the radial Hill equation of the subsatellite held at θ_e (``torque_tilt``),
    T = m_s (3Ω² L cos² θ_e - L̈), L̈ = c² L, against 3 m_s Ω² L; by hand -4.22 % and -3.03 %."""
    theta = torque_tilt(L0, False)
    T = MS * (3 * OMEGA**2 * L0 * np.cos(theta) ** 2 - C**2 * L0)
    tilt_part, reeling = scope.tension_changes(CASE)
    assert tilt_part + reeling == pytest.approx(T / (3 * MS * OMEGA**2 * L0) - 1, abs=1e-13)
    assert reeling == pytest.approx(-C**2 / (3 * OMEGA**2), rel=1e-13)
    assert tilt_part == pytest.approx(-0.0422, abs=5e-5) and reeling == pytest.approx(-0.0303,
                                                                                      abs=5e-5)


def test_tension_ratio_at_rest_and_at_the_tilt():
    """Property: at rest on the local vertical the ratio is 1 - c²/3Ω²; resting at the tilt it is
    1 + the sum of ``tension_changes`` (cos² θ_e - c²/3Ω²), to 1e-12."""
    t = np.linspace(0.0, 100.0, 3)
    vertical = scope.Libration(t=t, theta=np.zeros(3), theta_dot=np.zeros(3), length=t)
    np.testing.assert_allclose(scope.tension_ratio(CASE, vertical), 1 - C**2 / (3 * OMEGA**2),
                               rtol=1e-12)
    at_tilt = scope.libration(CASE, t, float(scope.tilt(CASE)))
    np.testing.assert_allclose(scope.tension_ratio(CASE, at_tilt),
                               1 + sum(scope.tension_changes(CASE)), rtol=1e-9)


def test_libration_rests_at_the_tilt():
    """Started at θ_e with θ̇ = 0, the libration stays there over the whole run (DOP853 at rtol
    1e-11: drift < 1e-8 rad); started 0.01 rad away it does not (control: > 0.01 rad)."""
    t = np.linspace(0.0, CASE.t_end, 101)
    theta_e = float(scope.tilt(CASE))
    assert np.abs(scope.libration(CASE, t, theta_e).theta - theta_e).max() < 1e-8
    assert np.abs(scope.libration(CASE, t, theta_e + 0.01).theta - theta_e).max() > 0.01


@pytest.mark.parametrize("offset", [1e-4, 1e-3])
def test_libration_growth_is_the_length_ratio(offset):
    """Reference: the linearised closed form e^(c t_end) = L_o / L(t_end) = 5.7546. The measured
    growth of the nonlinear libration differs by the nonlinearity, ~ offset (relative; measured
    0.9 offset): tolerance 3 offset, so both offsets pass only if the difference scales with it."""
    growth = scope.libration_growth(CASE, offset)
    expected = np.exp(C * CASE.t_end)
    assert expected == pytest.approx(L0 / float(CASE.schedule.length(CASE.t_end)), rel=1e-12)
    assert abs(growth / expected - 1) < 3 * offset


def test_libration_amplitude_is_invariant_without_reeling_growth():
    """Property: for a small libration the amplitude times e^(-c t) stays constant (it is exact for
    the linearised equation): within 5 offset over the run for offset 1e-4."""
    t = np.linspace(0.0, CASE.t_end, 51)
    run = scope.libration(CASE, t, float(scope.tilt(CASE)) + 1e-4)
    scaled = scope.libration_amplitude(CASE, run) * np.exp(-C * t)
    assert np.abs(scaled / scaled[0] - 1).max() < 5e-4


@pytest.mark.parametrize("L", [L0, 3475.5])
def test_coriolis_bow_matches_the_string_under_its_load(L):
    """Reference: solve_bvp of T u'' = -q(y), u(0) = u(L) = 0, T = 3 m_s Ω² L, with the in-plane
    transverse load on the chord held at the tilt of ``torque_tilt``: the Coriolis force of the
    reeling, 2ρΩcL, less the gravity gradient's 3ρΩ² y sin θ cos θ; the midpoint to 1e-6
    (relative; the collocation's tolerance 1e-8). At 20 km, by hand ρcL²/(24 m_s Ω) = 75.888 m."""
    theta = torque_tilt(L, False)
    T = 3 * MS * OMEGA**2 * L

    def load(y):
        return RHO * (2 * OMEGA * C * L - 3 * OMEGA**2 * y * np.sin(theta) * np.cos(theta))

    y = np.linspace(0.0, L, 101)
    run = solve_bvp(lambda s, u: np.vstack([u[1], -load(s) / T]),
                    lambda a, b: np.array([a[0], b[0]]), y, np.zeros((2, y.size)), tol=1e-8)
    assert run.success
    assert scope.coriolis_bow(CASE, L) == pytest.approx(float(run.sol(L / 2)[0]), rel=1e-6)
    if L == L0:
        assert scope.coriolis_bow(CASE) == pytest.approx(75.888, abs=1e-3)


def test_orbit_stiffness_effect_against_the_adiabatic_estimates():
    """References: the frozen change Ω²/ω_1² = ρL/(3 m_s π²) (closed form, 1e-12); mode 1's phase
    drift ∫(ω'_1 - ω_1) dt with ω'_1² = ω_1² + Ω² (quad), to 5 % (the coupling and the averaging
    of ``switches.split`` differ at that level; measured 1.4 %); the amplitude ratio of the
    adiabatic invariant a ∝ ω^(-1/2), ((1 + x_0)/(1 + x_end))^(1/4) - 1 = +0.21 %, to 2e-4
    (measured 2e-5)."""
    t = np.linspace(0.0, CASE.t_end, 4001)
    effect = scope.orbit_stiffness_effect(CASE, t)
    x = RHO * CASE.schedule.length([0.0, CASE.t_end]) / (3 * MS * np.pi**2)
    np.testing.assert_allclose(effect.frequency_change, x, rtol=1e-12)
    omega1 = lambda s: np.pi * OMEGA * np.sqrt(3 * MS / (RHO * float(CASE.schedule.length(s))))  # noqa: E731
    drift = quad(lambda s: np.sqrt(omega1(s) ** 2 + OMEGA**2) - omega1(s), 0.0, CASE.t_end)[0]
    assert abs(effect.phase) == pytest.approx(drift, rel=0.05)
    assert effect.amplitude == pytest.approx(((1 + x[0]) / (1 + x[1])) ** 0.25 - 1, abs=2e-4)
    assert 0.05 < effect.largest < 0.5 and abs(effect.late_peak) < 0.01
    with pytest.raises(ValueError, match="paper's model"):
        scope.orbit_stiffness_effect(ap.Case(ap.Tether(MS, RHO, OMEGA, orbit_stiffness=True),
                                             CASE.schedule, CASE.f0, CASE.fdot0, CASE.t_end), t)


def test_scope_table_rows():
    """Hand-computed values in the page's table: the tilt 11.9°, the tension -4.2 % and -3.0 %,
    the closed-form growth × 5.75 beside the one given, the bow 76 m, and the largest swing of
    the ``Libration`` given (here a hand-made one reaching 0.5 rad = 29°)."""
    t = np.array([0.0, 1.0])
    swing = scope.Libration(t=t, theta=np.array([0.0, -0.5]), theta_dot=np.zeros(2), length=t)
    table = scope.scope_table(CASE, 5.7494, swing).data
    for text in ("| 11.9° |", "| −4.2 % |", "| −3.0 % |", "| × 5.75 | × 5.75 |", "| 76 m |",
                 "largest 29°", "12.4° → 12.0°"):
        assert text in table, text


def test_libration_figure_reads_at_display_size():
    """The book's figure rules: at most 8.5 in wide, every text ≥ 9 pt, both axes labelled, one
    curve per run plus the tilt's line."""
    t = np.linspace(0.0, CASE.t_end, 11)
    runs = {"on the vertical": scope.libration(CASE, t, 0.0),
            "at the tilt": scope.libration(CASE, t, float(scope.tilt(CASE)))}
    fig = scope.libration_figure(CASE, runs)
    fig.canvas.draw()
    (ax,) = fig.axes
    assert fig.get_figwidth() <= 8.5 and ax.get_xlabel() and ax.get_ylabel()
    assert len(ax.get_lines()) == 3
    texts = [text for text in fig.findobj(matplotlib.text.Text) if text.get_text()]
    assert texts and min(text.get_fontsize() for text in texts) >= 9
    plt.close(fig)

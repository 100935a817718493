"""The study of the model's switches (``appendage.studies.switches``): the variants of the paper's
cases, the change of mode 1's frozen stiffness each term makes (against closed forms), the
largest difference of two deflections (a hand example), and the split of a difference into mode
1's envelope and phase from its extrema and zeros (against harmonic oscillations with a known
ratio and offset, a closed form far past the adiabatic bound, and zero with every switch off)."""

import dataclasses

import numpy as np
import pytest
from matplotlib.figure import Figure

import appendage as ap
from appendage.matrices import beam_axial_matrix
from appendage.studies import switches
from appendage.studies.switches import (
    CASES,
    FULLEST,
    Runs,
    effects,
    effects_table,
    frequency_changes,
    frequency_table,
    largest_difference,
    signed,
    split,
    with_switches,
)

BEAM = ap.Beam(3798.0, 0.599)                 # Table 1
TETHER = ap.Tether(550.0, 8.3e-3, 1.16e-3)    # Tables 1 and 2


def test_signed_has_a_sign_and_no_negative_zero():
    """Hand examples: a plus sign for positives, a true minus sign, and a value that rounds to zero
    printed without a sign (-0.0001 at 2 decimals is '0.00', not '−0.00')."""
    assert signed(0.25) == "+0.25"
    assert signed(-1.49) == "−1.49"
    assert signed(-0.0001) == "0.00" and signed(-0.0) == "0.00" and signed(0.004) == "0.00"
    assert signed(-53.5294, 3, " %") == "−53.529 %"


def test_with_switches_replaces_only_the_switches_named():
    """``with_switches`` is a ``dataclasses.replace`` of the system: the switches named change,
    the others and every other field of the case stay (same objects); the input is unchanged."""
    case = ap.Case(ap.Tether(550.0, 8.3e-3, 1.16e-3, tether_weight=True),
                   ap.Exponential(20_000.0, -3.5e-4), [1.0, 0.1], [0.0, 0.0], 100.0, name="t")
    both = with_switches(case, axial_inertia=True)
    assert both.system == ap.Tether(550.0, 8.3e-3, 1.16e-3, True, True)
    assert case.system.axial_inertia is False
    assert (both.schedule, both.t_end, both.name) == (case.schedule, case.t_end, case.name)
    np.testing.assert_array_equal(both.f0, case.f0)
    np.testing.assert_array_equal(both.fdot0, case.fdot0)
    assert with_switches(both, tether_weight=False).system == ap.Tether(550.0, 8.3e-3, 1.16e-3,
                                                                         axial_inertia=True)


def test_with_switches_rejects_bad_input():
    """A switch the system does not have, a non-bool value, or a non-case: ValueErrors that name
    them."""
    beam_case = ap.paper_case("uniform")
    with pytest.raises(ValueError, match="among axial_inertia for .*; got tether_weight"):
        with_switches(beam_case, tether_weight=True)
    with pytest.raises(ValueError, match="axial_inertia"):
        with_switches(beam_case, axial_inertia=1)
    with pytest.raises(ValueError, match="case"):
        with_switches(BEAM, axial_inertia=True)


def test_the_variants_of_each_case():
    """Every case has the paper's model (all switches off) and its variants; ``FULLEST`` has every
    switch of its system on, each single-term variant exactly one; the uniform extension's fullest
    model is the paper's own equations (``IDENTICAL``: the coefficients of Eq. 7 agree bitwise,
    because L̈ = 0)."""
    for name, variants in CASES.items():
        assert variants["paper"].system.is_paper_model
        flags = [f.name for f in dataclasses.fields(variants["paper"].system) if f.default is False]
        assert all(getattr(variants[FULLEST[name]].system, flag) for flag in flags)
        for label, kwargs in switches.SWITCHES[name].items():
            assert sum(getattr(variants[label].system, flag) for flag in flags) == len(kwargs)
            assert variants[label].schedule == variants["paper"].schedule
    uniform = CASES["uniform"]
    for time in np.linspace(0.0, uniform["paper"].t_end, 5):
        K, G = uniform["paper"].system.coefficients(8, uniform["paper"].schedule)(time)
        K2, G2 = uniform["axial inertia"].system.coefficients(8, uniform["paper"].schedule)(time)
        np.testing.assert_array_equal(K, K2)
        np.testing.assert_array_equal(G, G2)
    with pytest.raises(ValueError, match="name"):
        switches.variants("spinning")


def test_frequency_changes_match_the_closed_forms():
    """References, written out from the frozen stiffness of mode 1 (Eq. 8c, Eq. 36c with the
    tension of ``Tether.tension``):
    - uniform: L̈ = 0, no change (exactly);
    - square-linear: -(L̈/L) E_11 / Λ_11 = c² m E_11 / (4 EI λ_1⁴), the same at both ends;
    - exponential: -b² m E_11 L⁴ / (EI λ_1⁴), at 2 m and 150 m;
    - tether weight: (3Ω²/2) W_11 L / k_1 with W_11 = 2π²/3 - 1/2 (the page's sympy) and
      k_1 = 3 m_s Ω² π² / ρ, i.e. (2π²/3 - 1/2) ρ L / (2 m_s π²);
    - tether reeling: -(L̈/L)(E_11 + j_1/L) L / k_1 with E_11 = π²/2, j_1 = (m_s/ρ) π², L̈ = c² L,
      i.e. -c² (ρL/2 + m_s) / (3 m_s Ω²);
    - orbit stiffness: Ω² / k_1 L = ρL / (3 m_s π²);
    all to 1e-12 relative or 1e-14 absolute (the change is (ω'/ω)² - 1, whose round-off is some
    machine epsilons of the ratio, ~1); the combination "all" is not a single term and is left
    out."""
    changes = frequency_changes()
    assert set(changes) == {("uniform", "axial inertia"), ("exponential", "axial inertia"),
                            ("square", "axial inertia"), ("tether", "tether weight"),
                            ("tether", "axial inertia"), ("tether", "orbit stiffness")}
    assert np.all(changes["uniform", "axial inertia"] == 0.0)
    E11 = beam_axial_matrix(1)[0, 0]
    lam4 = ap.cantilever_roots(1)[0] ** 4
    square = CASES["square"]["paper"].schedule
    expected = square.c**2 * BEAM.m * E11 / (4 * BEAM.EI * lam4)
    close = dict(rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(changes["square", "axial inertia"], [expected] * 2, **close)
    exponential = CASES["exponential"]["paper"]
    L = exponential.schedule.length([0.0, exponential.t_end])
    expected = -exponential.schedule.rate_constant**2 * BEAM.m * E11 * L**4 / (BEAM.EI * lam4)
    np.testing.assert_allclose(changes["exponential", "axial inertia"], expected, **close)
    tether = CASES["tether"]["paper"]
    L = tether.schedule.length([0.0, tether.t_end])
    ms, rho, Omega, c = TETHER.ms, TETHER.rho, TETHER.Omega, tether.schedule.rate_constant
    weight = (2 * np.pi**2 / 3 - 0.5) * rho * L / (2 * ms * np.pi**2)
    np.testing.assert_allclose(changes["tether", "tether weight"], weight, **close)
    reeling = -(c**2) * (rho * L / 2 + ms) / (3 * ms * Omega**2)
    np.testing.assert_allclose(changes["tether", "axial inertia"], reeling, **close)
    np.testing.assert_allclose(changes["tether", "orbit stiffness"], rho * L / (3 * ms * np.pi**2),
                               **close)


def test_frequency_table_rows():
    """Hand example: a change of -0.535294 and +0.0072 prints as '−53.529 %' and '+0.720 %', the
    lengths of the run rounded to metres."""
    table = frequency_table({("exponential", "axial inertia"): np.array([-1e-9, -0.535294]),
                             ("square", "axial inertia"): np.array([0.0072, 0.0072])})
    lines = table.data.splitlines()
    assert lines[2] == "| exponential | axial inertia | 2 → 150 | 0.000 % | −53.529 % |"
    assert lines[3] == "| square-linear | axial inertia | 2 → 150 | +0.720 % | +0.720 % |"


def solution(case, t, f, fdot):
    return ap.Solution.of(case, t, np.atleast_2d(f), np.atleast_2d(fdot))


def deflection(u):
    """A solution with only a deflection u (m) at t = 0, 1, 2, ..."""
    n = len(u)
    return ap.Solution(np.arange(n, dtype=float), np.zeros((1, n)), np.zeros((1, n)), np.ones(n),
                       np.array(u, dtype=float))


def test_largest_difference_hand_example():
    """u = (0, 1, -2) against u_ref = (0, 2, -4): max |u - u_ref| = 2 over max |u_ref| = 4."""
    assert largest_difference(deflection([0, 1, -2]), deflection([0, 2, -4])) == 0.5
    assert largest_difference(deflection([0, 2, -4]), deflection([0, 2, -4])) == 0.0
    with pytest.raises(ValueError, match="times"):
        largest_difference(deflection([0, 1, -2]), deflection([0, 2]))


# at a (nearly) constant length: V = 1e-15 m/s moves L by 1e-13 m over the run
STEADY = ap.Case(BEAM, ap.Uniform(5.0, 1e-15), [1.0], [0.0], 100.0)
OMEGA = float(np.sqrt(BEAM.stiffness(5.0, 1)[0]))


def harmonic(ratio=1.0, offset=0.0, periods=40, samples=4001):
    """f = r cos(ωt + δ), ḟ = -rω sin(ωt + δ) exactly, at the steady length."""
    t = np.linspace(0.0, periods * 2 * np.pi / OMEGA, samples)
    return solution(STEADY, t, ratio * np.cos(OMEGA * t + offset),
                    -ratio * OMEGA * np.sin(OMEGA * t + offset))


def test_zero_crossings_and_extrema_hand_examples():
    """y = (1, -1, -3, 1): zeros at 0.5 and 2.75 (linear interpolation). f = cos t on a fine grid:
    extrema at kπ with abs f = 1 (the Hermite interpolant of (f, ḟ) is exact to O(h⁴))."""
    np.testing.assert_allclose(switches.zero_crossings([0, 1, 2, 3], [1, -1, -3, 1]),
                               [0.5, 2.75], rtol=0, atol=1e-15)
    t = np.linspace(0.0, 10.0, 1001)
    times, values = switches.extrema(t, np.cos(t), -np.sin(t))
    np.testing.assert_allclose(times, [0.0, np.pi, 2 * np.pi, 3 * np.pi], atol=1e-6)
    np.testing.assert_allclose(values, 1.0, atol=1e-9)


def test_split_of_a_known_ratio_and_offset():
    """Reference: f = r cos(ωt + δ) against f = cos(ωt): the envelope is ln r at every extremum
    and the phase δ at every zero (r = 1.03, δ = 0.4 rad), to the interpolation on 100 samples a
    period, ωh = 0.063: (ωh)³/12 = 2e-5 for a zero found by linear interpolation (where f'' = 0),
    (ωh)⁴/10 for the Hermite value of an extremum."""
    s = split(STEADY, harmonic(1.03, 0.4), STEADY, harmonic())
    omega_h = OMEGA * 40 * 2 * np.pi / OMEGA / 4000
    np.testing.assert_allclose(s.amplitude, np.log(1.03), rtol=0, atol=omega_h**4 / 10)
    np.testing.assert_allclose(s.phase, 0.4, rtol=0, atol=omega_h**3 / 12)
    assert len(s.phase) == 80 and s.zero_length == pytest.approx(5.0)


def test_split_is_exact_where_mode_1_is_not_adiabatic():
    """Reference, a closed form past the adiabatic bound: under L = 2 + 5t the slowness of mode 1,
    V L / √k_1, grows from 0.007 to 0.9 over 10 s. Against f = A cos Θ (Θ = ∫ω_1 dt, A = L^(1/2)),
    f = r A cos(Θ + δ) has its zeros where Θ + δ = π/2 + kπ whatever A is, so the phase is δ at
    every zero to the interpolation (1e-6). Its extrema sit on the same curve as those of A cos Θ,
    scaled by r, so the envelope is ln r up to the error of interpolating ln A linearly between
    extrema: (Δt)²/8 max|(ln A)''| over the largest spacing Δt of the paper's extrema, with
    (ln A)'' = -V²/(2L²). The split reaches the last zero of the run."""
    case = ap.Case(BEAM, ap.Uniform(2.0, 5.0), [1.0], [0.0], 10.0)
    t = np.linspace(0.0, 10.0, 200001)
    L = case.schedule.length(t)
    omega = np.sqrt(BEAM.stiffness(L, 1)[0])
    theta = np.concatenate([[0.0], np.cumsum((omega[1:] + omega[:-1]) / 2 * np.diff(t))])
    A, Adot = np.sqrt(L), 5.0 / (2 * np.sqrt(L))

    def signal(r, d):
        return solution(case, t, r * A * np.cos(theta + d),
                        r * (Adot * np.cos(theta + d) - A * omega * np.sin(theta + d)))

    slowness = 5.0 / L / omega
    assert slowness[-1] > 0.5
    s = split(case, signal(1.02, 0.3), case, signal(1.0, 0.0))
    np.testing.assert_allclose(s.phase, 0.3, rtol=0, atol=1e-6)
    peaks = switches.extrema(t, *signal(1.0, 0.0).f, *signal(1.0, 0.0).fdot)[0]
    bound = (np.diff(peaks) ** 2 / 8 * 25.0 / (2 * case.schedule.length(peaks[:-1]) ** 2)).max()
    np.testing.assert_allclose(s.amplitude, np.log(1.02), rtol=0, atol=bound)
    last_zero = switches.zero_crossings(t, A * np.cos(theta))[-1]
    assert s.t_phase[-1] == pytest.approx(last_zero) and slowness[t <= last_zero][-1] > 0.4


def test_split_with_the_same_model_is_zero():
    """The paper's square-linear case against itself (a real solution): amplitude and phase
    exactly zero."""
    case = dataclasses.replace(ap.paper_case("square"), t_end=30.0)
    t = np.linspace(0.0, 30.0, 3001)
    same = ap.integrate(case, t, method="magnus", rtol=1e-7)
    s = split(case, same, case, same)
    assert np.all(s.amplitude == 0.0) and np.all(s.phase == 0.0) and len(s.t_phase) > 10


def test_split_rejects_bad_input():
    """Other times, another length law, a non-solution, no zero: ValueErrors."""
    a, b = harmonic(), harmonic(samples=4000)
    with pytest.raises(ValueError, match="same times"):
        split(STEADY, a, STEADY, b)
    other = ap.Case(BEAM, ap.Uniform(5.0, 2e-15), [1.0], [0.0], 100.0)
    with pytest.raises(ValueError, match="length law"):
        split(other, a, STEADY, a)
    with pytest.raises(ValueError, match="paper_solution"):
        split(STEADY, a, STEADY, np.zeros((1, 4001)))
    short = harmonic(periods=0.2, samples=101)
    with pytest.raises(ValueError, match="pass zero"):
        split(STEADY, short, STEADY, short)


def test_saturation_of_a_pure_phase_drift():
    """Reference: cos(x + δ) - cos x = -2 sin(δ/2) sin(x + δ/2), whose largest value is
    2 abs(sin(δ/2)); checked on a fine grid for δ = 0.222 rad (22.1 %)."""
    x = np.linspace(0.0, 2 * np.pi, 200001)
    assert switches.saturation(0.222) == pytest.approx(np.abs(np.cos(x + 0.222) - np.cos(x)).max(),
                                                       abs=1e-9)
    assert switches.saturation(-np.pi) == pytest.approx(2.0)


@pytest.fixture(scope="module")
def switched_off():
    """``solve`` of a short square-linear run whose "axial inertia" variant has every switch off."""
    paper = dataclasses.replace(ap.paper_case("square"), t_end=30.0)
    cases = {"square": {"paper": paper, "axial inertia": with_switches(paper,
                                                                        axial_inertia=False)}}
    return switches.solve(cases=cases, modes=(4,), phase_samples=1001, log_samples=201)


def test_solve_runs_every_variant_on_the_merged_grid(switched_off):
    """The grid is the union of the phase grid and the log-length grid (which it contains); each
    variant is solved with n = 3, the paper's and the fullest also with each n of ``modes``, on
    that grid; peak is max |u|."""
    runs = switched_off
    assert isinstance(runs, Runs)
    t = runs.grids["square"]
    assert np.all(np.isin(runs.log_times["square"], t)) and np.all(np.diff(t) > 0)
    assert set(runs.solutions) == {("square", "paper", 3), ("square", "axial inertia", 3),
                                   ("square", "paper", 4), ("square", "axial inertia", 4)}
    for (_, _, n), s in runs.solutions.items():
        assert s.f.shape == (n, len(t))
    assert runs.peak("square") == np.abs(runs.solutions["square", "paper", 3].deflection).max()


def test_effects_with_every_switch_off_are_exactly_zero(switched_off):
    """Reference: a variant with every switch off is the paper's model, so every measure of its
    effect is exactly 0, and the table says so ('0 (exact)')."""
    e = effects(switched_off)["square", "axial inertia"]
    assert e.largest == 0.0 and e.end == 0.0
    assert np.all(e.amplitude == 0.0) and np.all(e.phase == 0.0)
    row = effects_table({("square", "axial inertia"): e}).data.splitlines()[2]
    assert row.startswith("| square-linear | axial inertia | 0 (exact) | 0 (exact) | 0.00 % "
                          "(0.00 %) | 0.000 (0.000) | ")


def test_effect_of_the_square_linear_axial_force_is_a_phase_drift(switched_off):
    """A property the paper's model cannot have: with the axial force, the square-linear case
    stiffens by a constant 0.72 % (``frequency_changes``), so mode 1's phase runs ahead by about
    (√1.0072 - 1) × the phase it turns through (within 2 %: the coupling of the modes adds
    0.6 % on the first 30 s), while its envelope stays (within 3e-3: the ripple of the weaker
    modes on the extrema of f_1)."""
    paper = switched_off.cases["square"]["paper"]
    axial = with_switches(paper, axial_inertia=True)
    t = switched_off.grids["square"]
    ours, theirs = (ap.integrate(c, t, n=3, method="magnus", rtol=1e-7) for c in (axial, paper))
    s = split(axial, ours, paper, theirs)
    turned = switches.modal_oscillation(paper, theirs).phase[0]
    expected = (np.sqrt(1 + frequency_changes()["square", "axial inertia"][0]) - 1) * (
        np.interp(s.t_phase[-1], t, turned) - turned[0])
    assert s.phase[-1] == pytest.approx(expected, rel=0.02)
    assert np.abs(s.amplitude).max() < 3e-3


def test_drift_figure_draws_each_effect():
    """The figure has the two panels, one curve per variant drawn: the split's phase at its zeros
    and 100 (e^amplitude - 1) at its extrema, against t / t_end."""
    t = np.linspace(0.0, 592.0, 5)
    e = switches.Effect(t_phase=t, phase=np.linspace(0, 1, 5), t_amplitude=t[:4],
                        amplitude=np.full(4, 0.01), zero_length=150.0, peak_length=100.0,
                        largest=0.1, end=0.05)
    fig = switches.drift_figure({("square", "axial inertia"): e},
                                curves=[("square", "axial inertia")])
    assert isinstance(fig, Figure)
    left, right = fig.axes
    np.testing.assert_array_equal(left.lines[0].get_xdata(), t / 592.0)
    np.testing.assert_array_equal(left.lines[0].get_ydata(), e.phase)
    np.testing.assert_array_equal(right.lines[0].get_xdata(), t[:4] / 592.0)
    np.testing.assert_allclose(right.lines[0].get_ydata(), 100 * np.expm1(0.01))

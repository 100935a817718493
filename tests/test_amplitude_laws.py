"""appendage.studies.amplitude_laws against independent references: synthetic amplitudes Q L^p
with a known p (with and without noise, piecewise, with the own frequency of a switched model
computed here from an mpmath quadrature), slowness and cycle counts in closed form for the
exponential beam, the exact coupled Eq. 29, the tether's uncoupled Bessel solution (Eq. 41) by
scipy.special, the diagonals of Eqs. 8a and 36a and the slowness of each closed form against its
Bessel argument worked out by hand, and hand-written tables."""

import math
import re
from functools import partial

import matplotlib
import mpmath
import numpy as np
import pytest
from scipy import special

import appendage as ap
from appendage.envelopes import (
    ExponentFit,
    ModalAmplitude,
    fit_exponent,
    log_length_times,
    modal_amplitude,
)
from appendage.studies import amplitude_laws as laws

matplotlib.use("Agg")

EI, M = 3798.0, 0.599                       # Table 1 beam
LAMBDA1 = 1.8751040687119611                # first root of Eq. 6c
K1 = EI * LAMBDA1**4 / M                    # Eq. 8c: ω_1² = K1 / L⁴
BEAM, TETHER = ap.Beam(EI, M), ap.Tether(550.0, 8.3e-3, 1.16e-3)


def synthetic(case, Q, omega=None):
    """A solution of ``case`` on its ln L grid (401 samples) whose modal amplitudes are exactly
    ``Q(L)`` (rows: modes): f = Q cos θ, ḟ = -Q ω sin θ with ω (default the paper's C_ii^(1/2))
    and any phase θ (here 40 radians per unit of ln L), so that (f² + (ḟ/ω)²)^(1/2) = Q."""
    t = log_length_times(case, 401)
    L = case.schedule.length(t)
    Q = np.atleast_2d(Q(L))
    w = np.sqrt(case.system.stiffness(L, len(Q))) if omega is None else omega(L)
    theta = 40.0 * np.log(L) + np.arange(len(Q))[:, None]
    return ap.Solution.of(case, t, Q * np.cos(theta), -Q * w * np.sin(theta))


UNIFORM = ap.Case(BEAM, ap.Uniform(2.0, 0.25), [1.0, 1.0], [0.0, 0.0], 592.0)
EXPONENTIAL = ap.Case(BEAM, ap.Exponential(2.0, 7.29e-3), [1.0], [0.0], 592.0)
RETRIEVAL = ap.Case(TETHER, ap.Exponential(20_000.0, -3.5e-4), [1.0] * 4, [0.0] * 4, 5000.0)


@pytest.mark.parametrize(("case", "p"), [(UNIFORM, 1.0), (RETRIEVAL, -0.25), (UNIFORM, 0.3)])
def test_exponent_of_a_pure_power_law(case, p):
    """Reference: Q = 3 L^p exactly; the share a_i |φ_i(ξ_obs)| ∝ L^(p + e) (e = -1/2 at a beam's
    tip, 0 at a tether's midpoint), fitted to round-off (1e-10: a 401-point regression of
    logarithms of size 10)."""
    fits = laws.fit_modes(case, synthetic(case, lambda L: 3.0 * np.outer(np.ones(case.n), L**p)))
    e = case.system.length_exponent
    assert [fit.mode for fit in fits] == list(range(1, case.n + 1))
    for fit in fits:
        assert abs(fit.whole.exponent - (p + e)) < 1e-10 and fit.whole.max_deviation < 1e-10


def test_exponent_of_a_noisy_power_law():
    """Reference: Q = L^(-1/4) exp(σ n_k), n_k standard normal (seeded), σ = 1 %: least squares
    on N points of spread s in ln L has standard error σ / (s N^(1/2)); the fit must land within
    four of them of -1/4 and report a standard error within 20 % of it."""
    rng = np.random.default_rng(7)
    noise = 0.01 * rng.standard_normal(401)
    solution = synthetic(RETRIEVAL, lambda L: np.outer(np.ones(4), L**-0.25 * np.exp(noise)))
    fit = laws.fit_modes(RETRIEVAL, solution)[0].whole
    expected = 0.01 / (np.std(np.log(solution.length)) * math.sqrt(401))
    assert abs(fit.exponent + 0.25) < 4 * expected
    assert 0.8 < fit.stderr / expected < 1.2


def test_the_window_keeps_only_its_samples():
    """Reference: Q ∝ L^0.2 below 40 m and ∝ L^1.3 above (continuous): a window L > 40 m fits
    1.3 - 1/2 to round-off, the whole run lies between; a window of fewer than ``min_points``
    samples gives no fit; a window that keeps every sample is not partial."""
    def Q(L):
        return np.where(L < 40.0, L**0.2, 40.0**-1.1 * L**1.3)[None, :].repeat(2, axis=0)

    solution = synthetic(UNIFORM, Q)
    fits = laws.fit_modes(UNIFORM, solution, window=lambda a: a.length > 40.0)
    assert abs(fits[0].window.exponent - 0.8) < 1e-10 and fits[0].partial
    assert -0.3 < fits[0].whole.exponent < 0.8 and fits[0].within is fits[0].window
    few = laws.fit_modes(UNIFORM, solution, window=lambda a: a.length > 149.0, min_points=10)
    assert few[0].window is None
    every = laws.fit_modes(UNIFORM, solution, window=lambda a: a.length > 0)
    assert not every[0].partial and every[0].within is every[0].whole


def test_the_adiabatic_window_is_the_slowness_threshold():
    """Reference: for the exponential beam the slowness of mode 1 is b L² / K1^(1/2) (Eq. 8c),
    so slowness < ε exactly where L < (ε K1^(1/2) / b)^(1/2): 62.1 m for ε = 0.1."""
    solution = synthetic(EXPONENTIAL, lambda L: L[None, :])
    amplitude = laws.envelope(EXPONENTIAL, solution)
    for threshold in (0.1, 0.05):
        L_c = math.sqrt(threshold * math.sqrt(K1) / 7.29e-3)
        mask = laws.adiabatic(amplitude, threshold)[0]
        clear = np.abs(solution.length / L_c - 1) > 1e-9
        assert np.array_equal(mask[clear], (solution.length < L_c)[clear])
    fit = laws.fit_modes(EXPONENTIAL, solution, window=partial(laws.adiabatic, threshold=0.05))[0]
    assert fit.partial and abs(fit.max_slowness - 7.29e-3 * solution.length[-1] ** 2
                               / math.sqrt(K1)) < 1e-12


def test_nodes_at_the_observed_point():
    """Reference: √2 sin(iπ/2) = 0 for even i (the tether's midpoint), and a cantilever's tip
    value ±2 never vanishes; the even modes are fitted on a_i (L^0), the odd on the share."""
    L = np.geomspace(3475.5, 20_000.0, 5)
    assert laws.nodes(RETRIEVAL, L, 4).tolist() == [False, True, False, True]
    assert not laws.nodes(UNIFORM, np.array([2.0, 150.0]), 6).any()
    fits = laws.fit_modes(RETRIEVAL, synthetic(RETRIEVAL, lambda L: np.outer(np.ones(4), L)))
    assert [fit.on_modal for fit in fits] == [False, True, False, True]
    assert all(abs(fit.whole.exponent - 1.0) < 1e-10 for fit in fits)


def test_a_switched_model_is_measured_with_its_own_frequency(mp_cantilever):
    """Reference: with the axial inertia of an exponential deployment (L̈ = b² L), mode 1's
    frequency is ω² = K1/L⁴ - b² E_11, E_11 = ∫(1-ξ) φ̂_1'² dξ by mpmath.quad of the textbook
    shape. An amplitude built on that ω is fitted exactly (Q = L); measured with the paper's bare
    ω instead it would ripple by 10 % and more."""
    with mpmath.workdps(20):
        E11 = float(mpmath.quad(lambda x: (1 - x) * mp_cantilever(1, x, 1) ** 2, [0, 0.5, 1]))
    b = 7.29e-3
    case = ap.Case(ap.Beam(EI, M, axial_inertia=True), ap.Exponential(2.0, b), [1.0], [0.0],
                   592.0)
    solution = synthetic(case, lambda L: L[None, :],
                         omega=lambda L: np.sqrt(K1 / L**4 - b**2 * E11)[None, :])
    fit = laws.fit_modes(case, solution)[0]
    assert abs(fit.whole.exponent - 0.5) < 1e-9 and fit.whole.max_deviation < 1e-9
    bare = fit_exponent(solution.length,
                        modal_amplitude(case, solution).deflection[0])
    assert bare.max_deviation > 0.1


def test_bad_windows_are_refused():
    solution = synthetic(UNIFORM, lambda L: np.outer([1.0, 1.0], L))
    with pytest.raises(ValueError, match="window must be a callable"):
        laws.fit_modes(UNIFORM, solution, window=0.1)
    with pytest.raises(ValueError, match="boolean array of shape"):
        laws.fit_modes(UNIFORM, solution, window=lambda a: a.slowness)
    with pytest.raises(ValueError, match="min_points"):
        laws.fit_modes(UNIFORM, solution, min_points=2)
    with pytest.raises(ValueError, match="mode"):
        laws.fit_modes(UNIFORM, solution, modes=[3])
    with pytest.raises(ValueError, match="threshold"):
        laws.adiabatic(laws.envelope(UNIFORM, solution), threshold=0)


def test_exponent_change_and_modal_exponents():
    """Reference: multiplying every amplitude by L^0.01 moves the modal exponents by exactly
    0.01; a solution compared with itself changes by nothing."""
    solution = synthetic(UNIFORM, lambda L: np.outer([1.0, 2.0], L))
    moved = synthetic(UNIFORM, lambda L: np.outer([1.0, 2.0], L**1.01))
    assert np.allclose(laws.modal_exponents(UNIFORM, solution), 1.0, rtol=0, atol=1e-10)
    assert np.allclose(laws.exponent_change(UNIFORM, solution, moved), 0.01, rtol=0, atol=1e-10)
    assert np.all(laws.exponent_change(UNIFORM, solution, solution) == 0)
    short = ap.Solution.of(UNIFORM, solution.t[:-1], solution.f[:, :-1], solution.fdot[:, :-1])
    with pytest.raises(ValueError, match="same times"):
        laws.exponent_change(UNIFORM, solution, short)


def test_tolerance_changes_against_eq29_and_a_tighter_rtol():
    """Reference: Eq. 29, the exact coupled solution of the square case, and the Magnus integrator
    at rtol 1e-10 (above the round-off floor of the exponential runs' phase, 1.9e-11). At rtol
    1e-9 the fitted exponents move by far less than 1e-6 (the page states < 1e-12 against Eq. 29
    and < 1e-6 against 1e-10); a solution whose amplitudes are off by a
    factor (L/L_0)^0.001 is caught by 0.001."""
    cases = laws.runs()
    keys = [("square", "deployment"), ("tether", "retrieval")]
    solutions = {key: laws.solve(cases[key], samples=201) for key in keys}
    changes = laws.tolerance_changes(cases, solutions, tight=keys[1:])
    assert list(changes) == ["square deployment, Eq. 29 exact", "tether retrieval, rtol 1e-10"]
    assert all(change.shape == (3,) and change.max() < 1e-6 for change in changes.values())
    run = solutions[keys[0]]
    off = (run.length / run.length[0]) ** 0.001
    wrong = {keys[0]: ap.Solution.of(cases[keys[0]], run.t, run.f * off, run.fdot * off)}
    change = laws.tolerance_changes(cases, wrong, tight=())["square deployment, Eq. 29 exact"]
    assert np.allclose(change, 0.001, rtol=1e-3)


def test_the_runs_start_the_paper_way():
    """Reference: the paper's initial rates, ḟ_i(0) = (L̇/L)(0) f_io for a beam (after Eqs. 16b,
    22b, 32) and (c/2) f_io = -(L̇/L)(0) f_io / 2 for the tether (after Eq. 43), read off the
    schedules; each converse retraces the lengths of its deployment."""
    cases = laws.runs()
    assert len(cases) == 8 and {d for _, d in cases} == {"deployment", "retraction", "retrieval"}
    for (name, _), case in cases.items():
        relative = case.schedule.rate(0.0) / case.schedule.length(0.0)
        factor = -relative / 2 if name == "tether" else relative
        assert np.allclose(case.fdot0, factor * case.f0, rtol=1e-12, atol=0)
    for name in ("uniform", "square"):
        up, down = cases[name, "deployment"], cases[name, "retraction"]
        ends = [c.schedule.length(np.array([0.0, c.t_end])) for c in (up, down)]
        assert np.allclose(ends[0], ends[1][::-1], rtol=1e-12)
    assert laws.runs() is not cases


def test_alone_keeps_one_mode():
    case = laws.alone(ap.paper_case("tether"), 2)
    assert case.f0.tolist() == [0.0, 10.0, 0.0] and case.fdot0[0] == case.fdot0[2] == 0.0
    with pytest.raises(ValueError, match="mode"):
        laws.alone(ap.paper_case("tether"), 4)


def tether_bessel_envelope(case, t, i):
    """The WKB amplitude of the uncoupled Eq. 41, f_i = τ J_ν(λ_i τ) (the combination with the
    paper's f_io, ḟ_io matters not for the exponent), with ν_i, λ_i of Eq. 40b, by scipy.special."""
    c, L0 = -case.schedule.rate_constant, case.schedule.L0
    lam = 2 / abs(c) * i * math.pi * 1.16e-3 * math.sqrt(3 * 550.0 / (8.3e-3 * L0))
    nu = math.sqrt(1 + 4 * i**2 * math.pi**2 / 3)
    tau = np.exp(c * t / 2)
    f = tau * special.jv(nu, lam * tau)
    fdot = c / 2 * tau * (special.jv(nu, lam * tau) + lam * tau * special.jvp(nu, lam * tau))
    omega = np.sqrt(TETHER.stiffness(case.schedule.length(t), i)[i - 1])
    return np.hypot(f, fdot / omega)


def test_single_mode_fits_follow_the_uncoupled_mode():
    """Reference: the uncoupled Bessel solution of each mode (Eq. 41, scipy) fitted on the same
    grid. A mode excited alone feeds the others little, so its exponent is that of its own
    uncoupled equation within 0.005 (the page measures all three within 0.002 of -1/4)."""
    case = ap.paper_case("tether")
    t = log_length_times(case, 201)
    fits = laws.single_mode_fits(case, t, rtol=1e-7)
    assert [fit.mode for fit in fits] == [1, 2, 3]
    for fit in fits:
        reference = fit_exponent(case.schedule.length(t), tether_bessel_envelope(case, t, fit.mode))
        assert abs(fit.whole.exponent - reference.exponent) < 0.005


def test_curvature_ratio_by_hand():
    """Reference: shares 1, 0.5, 0.1 m at frequencies 1, 2, 3 rad/s: (0.5·4 + 0.1·9) / 1 = 2.9."""
    amplitude = ModalAmplitude(t=np.zeros(1), length=np.ones(1), omega=np.array([[1.0], [2], [3]]),
                               slowness=np.zeros((3, 1)), modal=np.ones((3, 1)),
                               deflection=np.array([[1.0], [0.5], [0.1]]))
    assert abs(laws.curvature_ratio(amplitude) - 2.9) < 1e-15


def test_peaks_of_a_single_tether_mode_follow_the_wkb_law():
    """Reference: one mode alone obeys its uncoupled equation, whose WKB amplitude is L^(-1/4)
    (Eq. 42; test_envelopes checks the Bessel solution's exponent to 3e-4): the peaks of its
    midpoint deflection fit -1/4 within 0.005, with a peak of abs(u) every half period."""
    case = ap.Case(TETHER, ap.Exponential(20_000.0, -3.5e-4), [50.0], [3.5e-4 / 2 * 50.0],
                   5000.0)
    peak = laws.peak_fit(case, samples=4001, rtol=1e-7, n=1)
    assert abs(peak.fit.exponent + 0.25) < 0.005
    omega = np.sqrt(TETHER.stiffness(case.schedule.length(peak.t), 1)[0])
    spacing = np.diff(peak.t) * (omega[1:] + omega[:-1]) / 2
    assert np.allclose(spacing, np.pi, rtol=0.02)


def test_departure_from_a_law():
    """Reference: a = L^p (1 + 0.1 L) departs from L^p by ln((1 + 0.1 L)/(1 + 0.1 L_0))."""
    L = np.geomspace(2.0, 150.0, 7)
    a = np.vstack([L**0.5, L**0.5 * (1 + 0.1 * L)])
    D = laws.departure(L, a, 0.5)
    assert np.allclose(D[0], 0.0, rtol=0, atol=1e-15)
    assert np.allclose(D[1], np.log((1 + 0.1 * L) / 1.2), rtol=0, atol=1e-14)
    with pytest.raises(ValueError, match="shape"):
        laws.departure(L, a[:, :-1], 0.5)
    with pytest.raises(ValueError, match="> 0"):
        laws.departure(L, -a, 0.5)


@pytest.fixture(scope="module")
def exponential_breakdown():
    case = ap.paper_case("exponential")
    solution = laws.solve(case, samples=801, rtol=1e-7)
    return case, solution, laws.breakdown(case, solution, np.array([0.0, 300.0, case.t_end]))


def test_breakdown_of_the_exponential_deployment(exponential_breakdown):
    """Reference: slowness b L² / K1^(1/2) reaches 0.1 at L_c = (0.1 K1^(1/2) / b)^(1/2), the
    onset is the first sample past it; the cycles after it are ∫ω dt / 2π with ω = K1^(1/2) /
    (L_0² e^(2bt)), in closed form (trapezoid error below 1e-4 relative); the Bessel departure at
    the end is that of the uncoupled solution computed with scipy."""
    case, solution, out = exponential_breakdown
    b, L0 = 7.29e-3, 2.0
    L_c = math.sqrt(0.1 * math.sqrt(K1) / b)
    assert solution.length[out.onset - 1] < L_c <= out.length == solution.length[out.onset]
    assert out.time == solution.t[out.onset]
    exact = math.sqrt(K1) / (2 * math.pi * L0**2 * 2 * b) * (math.exp(-2 * b * out.time)
                                                             - math.exp(-2 * b * case.t_end))
    assert abs(out.cycles / exact - 1) < 1e-4
    bessel = ap.uncoupled(case, [0.0, case.t_end], library="scipy")
    a = modal_amplitude(case, bessel).modal
    assert np.allclose(out.bessel_departure[:, -1],
                       np.log(a[:, -1] / a[:, 0]) - np.log(bessel.length[-1] / L0), atol=1e-9)
    slowness, z, coupled, uncoupled = out.end
    assert slowness == out.amplitude.slowness[0, -1] and z == out.z[0, -1] == out.z[0].min()
    assert abs(slowness * z - 0.5) < 1e-12   # ε z = 1/2 for Eq. 21 (the page's first lines)
    assert coupled == out.departure[0, -1] and uncoupled == out.bessel_departure[0, -1]
    assert out.calm_departure == np.abs(out.departure[0, :out.onset]).max()
    assert out.summary().count("\n") == 5 and "tip share over L >= 62 m" in out.summary()
    # the table carries the summary's numbers, to the same digits
    table = out.table().data
    numbers = lambda text: re.findall(r"[-+]?\d+\.\d+", text)  # noqa: E731
    assert sorted(numbers(table)) == sorted(numbers(out.summary()))
    assert len(table.splitlines()) == 2 + 7


def test_a_mode_that_stays_adiabatic_has_no_breakdown():
    case = ap.paper_case("tether")
    solution = laws.solve(case, samples=101, rtol=1e-6)
    with pytest.raises(ValueError, match="never reaches"):
        laws.breakdown(case, solution, [0.0, case.t_end])


def _fit(mode, exponent, stderr=0.0001, dev=0.01, window=None, partial=False, slow=0.05,
         modal=False):
    return laws.ModeFit(mode, ExponentFit(exponent, stderr, 0.0, dev),
                        None if window is None else ExponentFit(window, 0, 0, 0), partial, slow,
                        modal)


def test_the_diagonals_the_laws_start_from():
    """Reference: Eq. 8a subtracts δ_ij/2, so the beam's A_ii = 0; Eq. 36a does not, and the
    tether's A_ii = ∫(1 - ξ) 2 sin(iπξ) iπ cos(iπξ) dξ = 1/2 (the page's sympy integral). The page
    printed the tether's to 9 decimals and the beam's below 1e-13."""
    assert np.abs(np.diag(ap.beam_matrices(3)[0])).max() < 1e-13
    assert np.abs(np.diag(ap.tether_matrices(3)[0]) - 0.5).max() < 5e-10


def test_the_slowness_is_a_constant_over_the_bessel_argument():
    """Reference, by hand: the uniform beam's ε = (V/L) / (λ²(EI/m)^(1/2)/L²) and z = λ²(EI/m)^(1/2)
    / (V L) (Eq. 15) give ε z = 1; the exponential beam's ε = b L² / (λ²(EI/m)^(1/2)) and z =
    λ²(EI/m)^(1/2) / (2 b L²) (Eq. 21) give 1/2; the tether's ε = c / ω_i with ω_i = λ_i c τ / 2
    and z = λ_i τ (Eq. 41) give 2, at every time and mode."""
    cases = laws.runs()
    for key, product in {("uniform", "deployment"): 1.0, ("exponential", "deployment"): 0.5,
                         ("tether", "retrieval"): 2.0}.items():
        case = cases[key]
        t = np.linspace(0.0, case.t_end, 51)
        solution = ap.Solution.of(case, t, np.ones((3, 51)), np.zeros((3, 51)))
        measured = laws.envelope(case, solution).slowness * ap.bessel_arguments(case, t)[1]
        assert np.abs(measured / product - 1).max() < 1e-12, key


def test_tables_by_hand():
    cases = {("tether", "retrieval"): ap.paper_case("tether")}
    fits = {("tether", "retrieval"): (_fit(1, -0.25161, window=-0.25, partial=True),
                                      _fit(2, -0.2474, modal=True))}
    table = laws.exponent_table(cases, fits, note="note").data
    assert laws.exponent_table(cases, fits).data.endswith(
        "\n\n\\* fitted on the modal amplitude $a_2$: the tether's mode 2 has a node at the "
        "midpoint.")
    assert "\n\n" not in laws.exponent_table(cases, {key: fits[key][:1] for key in fits}).data
    peak = laws.PeakFit(np.arange(30.0), np.ones(30), ExponentFit(-0.25123, 0.00021, 0.0, 0.0012))
    assert laws.peak_table({("tether", "retrieval"): peak}).data.splitlines()[2] == \
        "| tether retrieval | 30 | -0.2512 ± 0.0002 | 0.001 |"
    rows = table.splitlines()
    assert rows[2] == ("| tether | retrieval | 1 | −0.2516 ± 0.0001 | 0.010 | −0.2500 | 0.050 "
                       "| −0.25 |")
    assert rows[3] == "| tether | retrieval | 2 | −0.2474 ± 0.0001 * | 0.010 |  | 0.050 | −0.25 |"
    assert table.endswith("\n\nnote") and "($\\varepsilon_i < 0.1$)" in table
    single = laws.single_mode_table({"retrieval": (fits["tether", "retrieval"],
                                                   (_fit(1, -0.2508, dev=0.005),) * 2)}, "tether")
    assert "| retrieval | 1 | −0.2516 | 0.010 | −0.2508 | 0.005 |" in single.data
    case = ap.paper_case("uniform")
    t = np.array([0.0, 296.0, 592.0])
    runs = laws.runs_table({("uniform", "deployment"): case},
                           {("uniform", "deployment"): ap.Solution.of(case, t, np.ones((3, 3)),
                                                                      np.zeros((3, 3)))}).data
    assert "| uniform deployment | 2.0 | 150.0 | 592.0 | 0.250 |" in runs
    assert laws.exponents(fits).tolist() == [-0.25161, -0.2474]
    assert laws.exponents(fits, which="within").tolist() == [-0.25, -0.2474]
    assert laws.exponents(fits, mode=2).tolist() == [-0.2474]
    assert laws.span([-0.25161, -0.2474], 4) == "−0.2516 to −0.2474"


def test_the_figures_draw_the_laws(exponential_breakdown):
    """The log-log figure's dotted reference line has the paper's slope (1/2 for the beams,
    -1/4 for the tether); the validity figure draws the departure it is given."""
    cases = laws.runs()
    solutions = {key: synthetic(case, lambda L: np.outer(np.ones(3), L))
                 for key, case in cases.items()}
    fig = laws.loglog_figure(cases, solutions)
    slopes = []
    for ax in fig.axes:
        (line,) = [ln for ln in ax.get_lines() if ln.get_linestyle() == ":"]
        x, y = line.get_data()
        slopes.append(np.log(y[-1] / y[0]) / np.log(x[-1] / x[0]))
    assert np.allclose(slopes, [0.5, 0.5, 0.5, -0.25], atol=1e-12)
    assert fig.axes[3].get_ylabel() == "modal amplitude $a_i$ (m)"
    case, _, out = exponential_breakdown
    fits = {("exponential", "deployment"): (_fit(1, 0.5),)}
    fig = laws.validity_figure(out, fits, {})
    left = fig.axes[0].get_lines()[0]
    assert np.array_equal(left.get_ydata(), out.departure[0])
    assert "uncoupled Eq. 21" in fig.axes[0].get_lines()[1].get_label()
    matplotlib.pyplot.close("all")

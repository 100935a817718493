"""appendage.studies.large_argument: the modal amplitudes against the text's D_i = f_io/L_i
(Eqs. 16, 22) and the envelope of the asymptotic solution, the first-correction estimate against
the paper's Eq. 15 constants written out and against the measured error of a single mode (which
it must follow to first order), the crossings against the closed forms z = beta/L and
z = beta_e (L_i/L)^2."""

import numpy as np
import pytest

import appendage as ap
from appendage.figures import figure_problems
from appendage.studies import large_argument


@pytest.mark.parametrize("name", ["uniform", "exponential"])
def test_the_papers_modes_grow_as_L(name):
    # the paper's initial conditions start each mode at a crest: f_i = (L/L_i) f_io cos(...)
    # (Psi_i = -beta_i/L_i, D_i = f_io/L_i, text after Eqs. 16b and 22b)
    case = ap.paper_case(name)
    t = np.linspace(0.0, case.t_end, 11)
    L = case.schedule.length(t)
    assert np.allclose(large_argument.modal_amplitudes(case, t), np.outer(case.f0, L / 2.0),
                       rtol=1e-12, atol=0)


def test_the_amplitude_is_the_envelope_of_the_asymptotic_form():
    # any initial phase: |f_asymptotic| reaches the amplitude once a cycle and never exceeds it
    case = ap.Case(ap.Beam(3798.0, 0.599), ap.Uniform(2.0, 0.25), [0.1, -0.02], [0.7, 0.4], 200.0)
    t = np.linspace(0.0, 200.0, 200_001)
    f = ap.uncoupled(case, t, form="asymptotic").f
    ratio = np.abs(f) / large_argument.modal_amplitudes(case, t)
    assert ratio.max() < 1 + 1e-12 and ratio.max() > 1 - 1e-6
    assert np.all(large_argument.modal_amplitudes(case, [0.0])[:, 0] > np.abs(case.f0))


def test_the_estimate_is_the_hankel_correction_of_eq15():
    # L^(1/2) sum_i |D_i phi_i(1)| |mu_i(t) - mu_i(0)|, mu = (4 nu^2 - 1)/(8 z), z = beta_i / L,
    # beta_i = (EI lambda_i^4 / m V^2)^(1/2), nu_i = (1 + 4 B_ii)^(1/2) / 2: the uniform page
    case = ap.paper_case("uniform")
    t = np.linspace(0.0, 592.0, 301)
    L = 2.0 + 0.25 * t
    beta = np.sqrt(3798.0 * ap.cantilever_roots(3) ** 4 / (0.599 * 0.25**2))
    nu = np.sqrt(1 + 4 * np.diag(ap.beam_matrices(3)[1])) / 2
    mu = (4 * nu[:, None] ** 2 - 1) / 8 * L / beta[:, None]
    D_phi = case.f0 / 2.0 * 2.0  # D_i = f_io / L_i with L_i = 2 m, |phi_i(1)| = 2 at the tip
    expected = np.sqrt(L) * (np.abs(D_phi)[:, None] * np.abs(mu - mu[:, :1])).sum(axis=0)
    assert np.allclose(large_argument.hankel_estimate(case, t), expected, rtol=1e-12, atol=1e-15)
    assert np.allclose(large_argument.first_correction(case, t), mu, rtol=1e-12)


@pytest.mark.parametrize("name, mode", [("uniform", 1), ("uniform", 3), ("exponential", 2)])
def test_one_modes_error_follows_the_estimate(name, mode):
    # for a single mode the asymptotic form is off in phase by mu(t) - mu(0) to first order, so
    # max |u_asymptotic - u_Bessel| / estimate is 1 up to the neglected O(mu^2) ~ 1e-3, where the
    # argument is large (z > 10)
    paper = ap.paper_case(name)
    k = mode - 1
    f0, fdot0 = np.zeros(mode), np.zeros(mode)
    f0[k], fdot0[k] = paper.f0[k], paper.fdot0[k]
    case = ap.Case(paper.system, paper.schedule, f0, fdot0, paper.t_end)
    t = np.linspace(0.0, case.t_end, 20_001)
    error = np.abs(ap.uncoupled(case, t, form="asymptotic").deflection
                   - ap.uncoupled(case, t, form="bessel", library="scipy").deflection)
    estimate = large_argument.hankel_estimate(case, t)
    _, z = ap.bessel_arguments(case, t)
    where = (z[k] > 10) & (estimate > 1e-3 * estimate.max())
    assert np.max(error[where] / estimate[where]) == pytest.approx(1.0, abs=0.005)


def test_the_crossings_are_the_closed_forms():
    exponential = ap.paper_case("exponential")
    _, z0 = ap.bessel_arguments(exponential, [0.0])
    for level in (10.0, 1.0):
        # z = beta_e e^(-2 b t): t = ln(beta_e / z*) / (2 b), when it falls inside the run
        closed = np.log(z0[:, 0] / level) / (2 * 7.29e-3)
        found = large_argument.argument_crossings(exponential, level, samples=2001)
        for t_closed, t_found in zip(closed, found, strict=True):
            assert (t_found is None) == (t_closed > 592.0)
            assert t_found is None or abs(t_found - t_closed) < 1e-6
    uniform = ap.paper_case("uniform")
    _, z0 = ap.bessel_arguments(uniform, [0.0])
    # z = beta / L: L = beta / z*, t = (L - L_i) / V; mode 1 reaches z = 10 at L = 112 m
    found = large_argument.argument_crossings(uniform, 10.0, samples=501)
    assert found[0] == pytest.approx((z0[0, 0] * 2.0 / 10.0 - 2.0) / 0.25, abs=1e-6)
    assert found[1:] == [None, None]
    assert large_argument.argument_crossings(uniform, 1e6) == [0.0, 0.0, 0.0]
    with pytest.raises(ValueError, match="level must be a number > 0"):
        large_argument.argument_crossings(uniform, 0.0)


def test_the_figure_and_its_mark():
    case = ap.paper_case("exponential")
    fig = large_argument.arguments_figure(case, samples=2001)
    ax = fig.axes[0]
    # three modes, two level lines, the crossing dots (mode 1 at 10 and 1, mode 2 at 10)
    assert len([line for line in ax.lines if line.get_marker() == "o"]) == 3
    assert [t.get_text() for t in ax.texts] == ["423 s", "549 s", "581 s"]
    assert ax.get_yscale() == "log" and ax.get_ylim()[0] == 0.5
    large_argument.mark_time(ax, 581.4, "$z_1$ = 1")
    assert ax.texts[-1].get_text() == "$z_1$ = 1"
    assert not [p for p in figure_problems(fig) if "z_1" in p]  # no curve across the mark

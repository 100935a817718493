"""appendage.studies.accuracy: the error summary against errors computed here by hand on a
comparison with known differences, the cross-checks on the paper's tether case, the final peak
on hand examples, mode 1's offsets on Eq. 31 with constants written into it by hand, and the end
changes of the square-linear case against its exact Eq. 29."""

from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest

import appendage as ap
from appendage.figures import percent
from appendage.studies import square_linear
from appendage.studies.accuracy import (
    EndChange,
    cross_checks,
    end_changes,
    error_summary,
    error_table,
    final_peak,
    mode1_offset,
)

# the tether's asymptotic form is outside its range early in the run (the tether page says so)
pytestmark = pytest.mark.filterwarnings("ignore::appendage.AsymptoticValidityWarning")


def _comparison(errors, peak):
    t = np.linspace(0.0, 10.0, 11)
    return SimpleNamespace(t_sampled=t, peak=peak, errors=lambda: {k: np.asarray(v, float)
                                                                   for k, v in errors.items()})


def test_the_summary_finds_the_largest_error_and_the_first_crossings():
    # relative errors 0, 0.005, 0.02, ..., peak 2: written out, the answers are read off by eye
    rel = np.array([0, 0.005, 0.02, 0.08, 0.15, 0.12, 0.3, 0.05, 0, 0, 0])
    comparison = _comparison({"asymptotic - Bessel": 2 * rel, "Bessel - numerical": 0 * rel,
                              "asymptotic - numerical": 2 * rel[::-1]}, peak=2.0)
    summary = error_summary(comparison)
    first = summary["asymptotic - Bessel"]
    assert (first.max, first.t_max, first.first) == (0.3, 6.0, {0.01: 2.0, 0.10: 4.0})
    assert summary["Bessel - numerical"].first == {0.01: None, 0.10: None}
    assert summary["asymptotic - numerical"].t_max == 4.0
    table = error_table(summary, 2, lambda t: "never" if t is None else f"{t:.0f} s").data
    assert "| asymptotic - Bessel | large-argument approximation | 30.00 % (at 6 s) | 2 s | 4 s |"\
        in table
    assert "| both (the paper's Fig. 2) |" in table and "| never | never |" in table


@pytest.fixture(scope="module")
def tether_comparison():
    return ap.compare(ap.paper_case("tether"), n_dense=2001, n_sampled=31, n_window=11)


def test_the_tools_agree_on_the_tether(tether_comparison):
    # DOP853 at rtol 1e-10 and mpmath at 15 digits are the independent references; the Magnus
    # integrator's error is ~1e-9 of the peak, scipy's Bessel values agree with mpmath to 1e-12
    checks = cross_checks(tether_comparison, every=3)
    assert checks.integrators < 1e-7 and checks.stop == 5000.0
    assert checks.bessel_libraries < 1e-10 and len(checks.times) == 11


def test_a_wrong_bessel_value_is_caught(tether_comparison):
    # the check must fail when the comparison's Bessel solution is off by 1e-6 of the peak
    bessel = tether_comparison.bessel
    off = replace(bessel, deflection=bessel.deflection + 1e-6 * tether_comparison.peak)
    checks = cross_checks(replace(tether_comparison, bessel=off), stop=1.0, every=3)
    assert checks.bessel_libraries > 9e-7


def test_the_final_peak_is_the_largest_deflection_since_the_last_change_of_sign():
    # u = cos t, by hand: on [0, 7] the last change of sign is at 3π/2 and the crest at 2π
    # follows (1); on [0, 6] u is still rising at the end (cos 6); 1 + t never changes sign
    t = np.linspace(0.0, 7.0, 7001)
    assert final_peak(t, np.cos(t)) == pytest.approx(1.0, abs=1e-6)
    t6 = np.linspace(0.0, 6.0, 6001)
    assert final_peak(t6, -np.cos(t6)) == pytest.approx(np.cos(6.0), abs=1e-12)
    assert final_peak(t6, 1.0 + t6) == pytest.approx(7.0)
    with pytest.raises(ValueError, match="increase strictly"):
        final_peak(t6[::-1], np.cos(t6))


def _eq31_mode1(case, t, psi, amplitude):
    """Mode 1 of Eq. 31 with the constants (A, Ψ) = (amplitude(t), psi(t)) written into it in the
    osculating form (ḟ as if they were constant): the recovered offsets must be exactly these."""
    law, w = case.schedule, square_linear.eigen_analysis(case).uncoupled[0]  # (D_11 - 1/4)^(1/2)
    L = law.length(t)
    s = np.log(L**2)
    f = L * amplitude * np.cos(w * s + psi)  # e^(s/2) = L
    dfds = L * amplitude * (0.5 * np.cos(w * s + psi) - w * np.sin(w * s + psi))
    fdot = dfds * law.c / L**2
    return ap.Solution(t=t, f=f[None], fdot=fdot[None], length=L, deflection=2 * f / np.sqrt(L))


def test_mode_1_offsets_recover_the_constants_of_eq31():
    case = ap.paper_case("square")  # mode 1 only: a one-mode solution
    t = np.linspace(0.0, case.t_end, 4001)
    phase, amplitude = mode1_offset(case, _eq31_mode1(case, t, 0.3 + 0.1 * t / case.t_end,
                                                      0.2 * (1 + 0.05 * np.sin(t / 50))))
    assert np.abs(phase - 0.1 * t / case.t_end).max() < 1e-12
    assert np.abs(amplitude - 0.05 * np.sin(t / 50)).max() < 1e-12
    # the control: the package's own Eq. 31 has constant constants
    exact = ap.uncoupled(case, t, form="bessel")
    assert max(np.abs(v).max() for v in mode1_offset(case, exact)) < 1e-12


def test_mode_1_offsets_vanish_on_the_exact_uncoupled_bessel_solution():
    # the control of the osculating constants on Eq. 15: zero to round-off; a solution whose
    # mode 1 is scaled by 1.01 after the start must show an amplitude change of 1 %
    case = ap.paper_case("uniform")
    t = np.linspace(0.0, case.t_end, 3001)
    exact = ap.uncoupled(case, t)
    assert max(np.abs(v).max() for v in mode1_offset(case, exact)) < 1e-9
    scale = np.where(t > 0, 1.01, 1.0)
    jumped = replace(exact, f=exact.f * scale, fdot=exact.fdot * scale)
    phase, amplitude = mode1_offset(case, jumped)
    assert np.abs(amplitude[1:] - 0.01).max() < 1e-9 and np.abs(phase).max() < 1e-9


def test_the_end_changes_of_the_square_linear_case():
    # Eq. 31 is its own asymptotic form: that row is zero; the coupling row against the exact
    # coupled Eq. 29 (matrix exponential) in place of the integrator, to its error (rtol 1e-10)
    comparison = ap.compare(ap.paper_case("square"), n_dense=4001, n_sampled=101, n_window=11)
    ends = end_changes(comparison)
    assert ends["asymptotic - Bessel"] == EndChange(0.0, 0.0, 0.0)
    t = comparison.t
    exact = ap.square_exact(comparison.case, t)
    eq31 = ap.uncoupled(comparison.case, t)
    coupling = ends["Bessel - numerical"]
    assert coupling.peak == pytest.approx(
        final_peak(t, eq31.deflection) / final_peak(t, exact.deflection) - 1, abs=1e-7)
    assert coupling.phase == pytest.approx(-mode1_offset(comparison.case, exact)[0][-1], abs=1e-7)
    assert coupling == ends["asymptotic - numerical"]
    table = error_table(error_summary(comparison), 4, lambda time: "never", ends).data
    assert "| mode 1 at the end: phase (rad) |" in table and f"| {percent(coupling.peak, 2)} |" \
        in table

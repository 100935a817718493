"""appendage.studies.accuracy: the error summary against errors computed here by hand on a
comparison with known differences, and the cross-checks on the paper's tether case."""

from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest

import appendage as ap
from appendage.studies.accuracy import cross_checks, error_summary, error_table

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

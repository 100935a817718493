"""appendage.studies.error_growth: exponents of errors made here as exact powers of the length,
and of one that stops growing (the running maximum, not the error, is fitted)."""

from types import SimpleNamespace

import numpy as np
import pytest

import appendage as ap
from appendage.studies.error_growth import growth_exponents

CASE = ap.paper_case("uniform")  # L = 2 m + 0.25 m/s t: 2 m to 150 m in 592 s
T = np.linspace(0.0, 592.0, 301)
L = 2.0 + 0.25 * T


def _comparison(errors):
    return SimpleNamespace(case=CASE, t_sampled=T, errors=lambda: errors)


def test_powers_of_the_length_are_given_back():
    errors = {"asymptotic - Bessel": 1e-3 * L**1.5, "Bessel - numerical": 2e-5 * L**2.5,
              "asymptotic - numerical": 7e-4 * L**0.5 * (1 + 0.1 * np.sin(T) ** 2)}
    growth = growth_exponents(_comparison(errors), lengths=(20.0, 150.0))
    assert growth["asymptotic - Bessel"] == pytest.approx(1.5, abs=1e-12)
    assert growth["Bessel - numerical"] == pytest.approx(2.5, abs=1e-12)
    # an oscillating error: its running maximum still grows as L^(1/2), to the ripple's 10 %
    assert growth["asymptotic - numerical"] == pytest.approx(0.5, abs=0.05)
    assert growth_exponents(_comparison(errors), times=(150.0, 540.0))["Bessel - numerical"] \
        == pytest.approx(2.5, abs=1e-12)


def test_the_running_maximum_is_fitted():
    # an error that grows as L^2 to 60 m and then falls: its running maximum stays flat
    peak = np.where(L <= 60.0, L**2, 3600.0 * (60.0 / L))
    growth = growth_exponents(_comparison({"e": peak}), lengths=(70.0, 150.0))
    assert growth["e"] == pytest.approx(0.0, abs=1e-12)
    assert growth_exponents(_comparison({"e": peak}), lengths=(10.0, 50.0))["e"] \
        == pytest.approx(2.0, abs=1e-12)


def test_bad_windows_are_refused():
    comparison = _comparison({"e": L})
    with pytest.raises(ValueError, match="lengths must be an interval"):
        growth_exponents(comparison, lengths=(150.0, 20.0))
    with pytest.raises(ValueError, match="at least two samples"):
        growth_exponents(comparison, times=(600.0, 700.0))
    with pytest.raises(ValueError, match="at least two samples"):
        growth_exponents(_comparison({"e": 0 * L}))

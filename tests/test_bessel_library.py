"""uncoupled(..., library="scipy"): scipy.special's jv, yv against mpmath at 40 digits over every
order and argument the closed forms use, and the uncoupled solutions by both libraries."""

import mpmath
import numpy as np
import pytest
from scipy.special import jv, yv

import appendage as ap
from conftest import CLOSED_FORM_CASES

BESSEL_CASES = {name: case for name, case in CLOSED_FORM_CASES.items()
                if not isinstance(case.schedule, ap.SquareLinear)}
SWITCHED = {
    "exponential, axial inertia": ap.Case(ap.Beam(3798.0, 0.599, axial_inertia=True),
                                          ap.Exponential(2.0, 7.29e-3), [0.2, 0.03, 0.007],
                                          [0.0, 0.0, 0.0], 592.0),
    "tether, axial inertia": ap.Case(ap.Tether(550.0, 8.3e-3, 1.16e-3, axial_inertia=True),
                                     ap.Exponential(20_000.0, -3.5e-4), [50.0, 10.0, 2.0],
                                     [0.0, 0.0, 0.0], 5000.0),
}


@pytest.mark.parametrize("name", [*BESSEL_CASES, *SWITCHED])
def test_scipy_bessel_against_mpmath(name):
    """J_ν, Y_ν, J_(ν-1), Y_(ν-1) on 41 times of the run: |scipy - mpmath| ≤ 1e-12 of the
    envelope √(J_ν² + Y_ν²) at each argument (mpmath at 40 digits)."""
    case = {**BESSEL_CASES, **SWITCHED}[name]
    orders, arguments = ap.bessel_arguments(case, np.linspace(0.0, case.t_end, 41))
    with mpmath.workdps(40):
        for nu, z in zip(orders, arguments, strict=True):
            for x in z:
                exact = [float(f(mpmath.mpf(order), mpmath.mpf(x)))
                         for order in (nu, nu - 1) for f in (mpmath.besselj, mpmath.bessely)]
                fast = [jv(nu, x), yv(nu, x), jv(nu - 1, x), yv(nu - 1, x)]
                envelope = np.hypot(exact[0], exact[1])
                assert np.abs(np.subtract(fast, exact)).max() <= 1e-12 * envelope, (nu, x)


@pytest.mark.parametrize("name", list(BESSEL_CASES))
def test_uncoupled_by_both_libraries(name):
    case = BESSEL_CASES[name]
    t = np.linspace(0.0, case.t_end, 51)
    exact = ap.uncoupled(case, t, library="mpmath").deflection
    fast = ap.uncoupled(case, t).deflection   # scipy, the default
    assert np.abs(fast - exact).max() <= 1e-12 * np.abs(exact).max()


def test_unknown_library():
    with pytest.raises(ValueError, match="library"):
        ap.uncoupled(ap.paper_case("uniform"), [0.0], library="numpy")

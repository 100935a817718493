"""appendage.studies.cost ("Solving it fast"): the phase the fastest mode turns through against
its integral in closed form, the fitted order against exact power laws, and the tolerance ladder
against the Magnus integrator's order 4 (Iserles 2002) and DOP853's cost growing with n."""

import numpy as np
import pytest

import appendage as ap
from appendage.studies import cost


@pytest.mark.parametrize("name", ["uniform", "exponential"])
def test_fastest_phase_against_its_closed_form(name):
    """ω_n = √k_n / L² (Eq. 8c); ∫ω_n dt = (√k_n / V)(1/L_0 - 1/L_end) for L = L_0 + V t and
    (√k_n / 2b L_0²)(1 - e^(-2bT)) for L = L_0 e^(bt); the trapezoidal rule on 20,001 points adds
    (h²/12)(ω'(T) - ω'(0)) (Euler-Maclaurin), ω' = -2 ω L̇/L, to within O(h⁴)."""
    case = ap.paper_case(name)
    s, T = case.schedule, case.t_end
    h = T / 20_000
    for n in (3, 10):
        root_k = np.sqrt(case.system.stiffness_law(n)[0][-1])
        if name == "uniform":
            phase = root_k / s.V * (1 / s.L0 - 1 / float(s.length(T)))
        else:
            b = s.rate_constant
            phase = root_k / (2 * b * s.L0**2) * (1 - np.exp(-2 * b * T))
        slope = [-2 * root_k * float(s.rate(t)) / float(s.length(t)) ** 3 for t in (0.0, T)]
        omega0, computed = cost.fastest_phase(case, n)
        assert omega0 == pytest.approx(root_k / s.L0**2, rel=1e-14)
        assert computed == pytest.approx(phase + h**2 / 12 * (slope[1] - slope[0]), rel=1e-9)


def test_soft_beam():
    case = cost.soft_beam(4)
    assert case.n == 4 and np.array_equal(case.fdot0, 0.05 * case.f0)
    assert case.schedule.length(case.t_end) == pytest.approx(6.0, rel=1e-14)
    with pytest.raises(ValueError, match=r"^n must be an integer in \[1, 8\]"):
        cost.soft_beam(9)


def test_fitted_order_of_exact_power_laws():
    evaluations = np.array([100.0, 200.0, 400.0, 800.0])
    for p in (2.0, 4.0):
        assert cost.fitted_order(evaluations, 3.0 * evaluations**-p) == pytest.approx(p, rel=1e-12)
    ladder = cost.Ladder("x", np.array([1e-4, 1e-5, 1e-6]), np.array([10.0, 100.0, 200.0]),
                         np.array([5e-4, 1e-4, 1e-4 / 16]))
    assert ladder.order == pytest.approx(4.0, rel=1e-12)   # the first, crudest rung dropped
    assert ladder.worst == pytest.approx(10.0)   # 1e-4 / 1e-5


def test_tolerance_ladder_of_the_soft_beam():
    """The Magnus integrator's error falls as its evaluations to about the fourth power, within
    rtol of the peak; DOP853 spends more as rtol falls."""
    t = np.linspace(0.0, cost.SOFT_T_END, 201)
    ladders = cost.tolerance_ladder(cost.soft_beam(2), t, {
        "magnus": [1e-5, 1e-6, 1e-7, 1e-8, 1e-9], "DOP853": [1e-6, 1e-8]})
    magnus, dop = ladders["magnus"], ladders["DOP853"]
    assert 3.0 < magnus.order < 5.5, magnus
    assert magnus.worst < 2.0 and dop.worst < 20.0, (magnus.worst, dop.worst)
    assert np.all(np.diff(dop.evaluations) > 0) and np.all(np.diff(magnus.evaluations) >= 0)

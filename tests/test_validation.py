"""Bad input raises ValueError naming the offending parameter (reference: the documented ranges)."""

import math

import numpy as np
import pytest

import appendage as ap

BEAM = ap.Beam(3798, 0.599)
TETHER = ap.Tether(550, 8.3e-3, 1.16e-3)


def uniform_case():
    return ap.Case(BEAM, ap.Uniform(2, 0.25), [0.2], [0.025], 592)


def square_case():
    return ap.Case(BEAM, ap.SquareLinear(2, 38), [0.2], [0.95], 592)


BAD_COUNTS = [0, -1, 51, 2.5, True, "3", None]


@pytest.mark.parametrize("function", [ap.cantilever_roots, ap.beam_matrices, ap.tether_matrices])
@pytest.mark.parametrize("n", BAD_COUNTS)
def test_bad_mode_count(function, n):
    """Reference: n is an integer in [1, 50] (shapes.MAX_MODES); bools and floats are not."""
    with pytest.raises(ValueError, match=r"^n must be an integer in \[1, 50\]"):
        function(n)


@pytest.mark.parametrize("shape", [ap.cantilever_shape, ap.string_shape])
@pytest.mark.parametrize("i", [0, 51, 1.5, True])
def test_bad_mode_number(shape, i):
    """Reference: the mode number i is an integer in [1, 50]."""
    with pytest.raises(ValueError, match=r"^i must be an integer in \[1, 50\]"):
        shape(i, 0.5)


@pytest.mark.parametrize("shape", [ap.cantilever_shape, ap.string_shape])
@pytest.mark.parametrize("derivative", [5, -1, 1.5, True])
def test_bad_derivative(shape, derivative):
    """Reference: derivatives 0..4 are available."""
    with pytest.raises(ValueError, match="^derivative must be one of 0, 1, 2, 3, 4"):
        shape(1, 0.5, derivative)


@pytest.mark.parametrize("shape", [ap.cantilever_shape, ap.string_shape])
@pytest.mark.parametrize("xi", [-1e-9, 1.000001, [0.5, 2.0], math.nan, math.inf])
def test_bad_xi(shape, xi):
    """Reference: ξ = y/L lies in [0, 1]."""
    with pytest.raises(ValueError, match=r"^xi must lie in \[0, 1\]"):
        shape(1, xi)


@pytest.mark.parametrize(("make", "name"), [
    (lambda v: ap.Beam(v, 0.599), "EI"),
    (lambda v: ap.Beam(3798, v), "m"),
    (lambda v: ap.Tether(v, 8.3e-3, 1.16e-3), "ms"),
    (lambda v: ap.Tether(550, v, 1.16e-3), "rho"),
    (lambda v: ap.Tether(550, 8.3e-3, v), "Omega"),
    (lambda v: ap.Uniform(v, 0.25), "L0"),
    (lambda v: ap.Exponential(v, 7.29e-3), "L0"),
    (lambda v: ap.SquareLinear(v, 38), "L0"),
])
@pytest.mark.parametrize("value", [0, -1.0, math.nan, math.inf, True, "1"])
def test_parameters_must_be_positive(make, name, value):
    """Reference: stiffness, masses, orbital rate and initial length are finite and > 0."""
    with pytest.raises(ValueError, match=f"^{name} must be a (real|finite) number > 0"):
        make(value)


@pytest.mark.parametrize(("make", "name"), [
    (lambda v: ap.Uniform(2, v), "V"),
    (lambda v: ap.Exponential(2, v), "rate_constant"),
    (lambda v: ap.SquareLinear(2, v), "c"),
])
@pytest.mark.parametrize("value", [math.nan, -math.inf, None, 0, 0.0, -0.0])
def test_rates_must_be_finite_and_nonzero(make, name, value):
    """Reference: V, b (or -c) and c are finite reals of either sign, not 0 (a fixed length is not
    a deployment, and the closed forms divide by the rate)."""
    with pytest.raises(ValueError, match=f"^{name} must be a finite real number"):
        make(value)


@pytest.mark.parametrize(("schedule", "t_end", "zero"), [
    (ap.Uniform(2, -0.25), 10, "8"),
    (ap.SquareLinear(2, -1), 5, "4"),
    (ap.Uniform(2, -0.25), 8, "8"),
])
def test_case_length_reaches_zero(schedule, t_end, zero):
    """Reference: L = 2 - 0.25 t reaches 0 at t = 8 s; L² = 4 - t at t = 4 s (Eqs. 9, 23)."""
    with pytest.raises(ValueError, match=f"reaches zero length at t = {zero} s"):
        ap.Case(BEAM, schedule, [0.2], [0.0], t_end)


def test_case_length_stays_positive_just_before_zero():
    """Reference: L = 2 - 0.25 t > 0 on [0, 7.9] s, so the case is accepted."""
    case = ap.Case(BEAM, ap.Uniform(2, -0.25), [0.2], [0.0], 7.9)
    assert case.schedule.length(7.9) > 0


@pytest.mark.parametrize(("f0", "fdot0", "name"), [
    ([0.2, 0.03], [0.025], "fdot0 must have the length of f0"),
    ([0.2], [0.025, 0.0], "fdot0 must have the length of f0"),
    ([], [], "f0 must be a non-empty"),
    ([0.2, math.nan], [0.0, 0.0], "f0 must be a non-empty"),
    ([0.2], [math.nan], "fdot0 must be a non-empty"),
    ([[0.2]], [[0.0]], "f0 must be a non-empty"),
    ([0.1] * 21, [0.0] * 21, r"len\(f0\) must be an integer in \[1, 20\]"),
    ([1e300], [0.0], r"f0 must lie in \[-1e\+20, 1e\+20\]"),
    ([0.2], [-1e21], r"fdot0 must lie in \[-1e\+20, 1e\+20\]"),
])
def test_case_initial_conditions(f0, fdot0, name):
    """Reference: f0, fdot0 are equal-length, non-empty 1-D finite vectors of at most 20 modes."""
    with pytest.raises(ValueError, match=f"^{name}"):
        ap.Case(BEAM, ap.Uniform(2, 0.25), f0, fdot0, 592)


@pytest.mark.parametrize("t_end", [0, -1, math.nan])
def test_case_t_end(t_end):
    """Reference: t_end is finite and > 0."""
    with pytest.raises(ValueError, match="^t_end must be a finite number > 0"):
        ap.Case(BEAM, ap.Uniform(2, 0.25), [0.2], [0.0], t_end)


BAD_TIMES = [
    ([0.0, 600.0], r"^t must lie in \[0, t_end\]"),
    ([-1.0, 1.0], r"^t must lie in \[0, t_end\]"),
    ([0.0, 2.0, 1.0], "^t must be strictly increasing"),
    ([0.0, 1.0, 1.0], "^t must be strictly increasing"),
    ([0.0, math.nan], "^t must be a non-empty 1-D sequence of finite numbers"),
    ([], "^t must be a non-empty 1-D sequence of finite numbers"),
]
SOLVERS = [ap.integrate, ap.uncoupled, ap.square_exact]


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize(("t", "message"), BAD_TIMES)
def test_bad_times(solver, t, message):
    """Reference: output times are finite, strictly increasing, inside [0, t_end]."""
    with pytest.raises(ValueError, match=message):
        solver(square_case(), t)


def test_unknown_paper_case():
    """Reference: the paper has four cases (paper.CASE_NAMES)."""
    with pytest.raises(ValueError,
                       match="^name must be one of 'uniform', 'exponential', 'square', 'tether'"):
        ap.paper_case("linear")


def test_uncoupled_unknown_form():
    """Reference: the two forms, Bessel and asymptotic."""
    with pytest.raises(ValueError,
                       match="^form must be one of 'bessel', 'asymptotic'; got 'other'"):
        ap.uncoupled(uniform_case(), [0.0, 1.0], form="other")


@pytest.mark.parametrize("schedule", [ap.Uniform(2, 0.25), ap.SquareLinear(2, 38)])
def test_uncoupled_without_closed_form(schedule):
    """Reference: the paper's closed forms are for beams (uniform, exponential, square) and the
    exponentially moving tether only."""
    case = ap.Case(TETHER, schedule, [50.0], [0.0], 100)
    reason = f"the paper gives no closed form for a {schedule.law} tether"
    with pytest.raises(ValueError, match=f"^{reason}"):
        ap.uncoupled(case, [0.0, 1.0])
    form = ap.closed_form(case)
    assert not form.available and form.reason.startswith(reason) and form.forms == ()
    with pytest.raises(ValueError, match=f"^{reason}"):
        form.solve([0.0, 1.0])


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"n": 0}, r"^n must be an integer in \[1, 20\]"),
    ({"n": 21}, r"^n must be an integer in \[1, 20\]"),
    ({"n": 2.0}, r"^n must be an integer in \[1, 20\]"),
    ({"n": True}, r"^n must be an integer in \[1, 20\]"),
    ({"n": 2}, "^n must be at least the case's 3 modes"),
    ({"method": "Euler"}, "^method must be one of RK45, RK23, DOP853, Radau, BDF, LSODA"),
    ({"rtol": 0.0}, "^rtol must be a finite number > 0"),
    ({"rtol": -1e-8}, "^rtol must be a finite number > 0"),
    ({"rtol": 1e-15}, r"^rtol must lie in \[2.22e-14, 0.01\] for method='DOP853', got 1e-15"),
    ({"rtol": 1e-15, "method": "RK45"}, r"^rtol must lie in \[2.22e-14, 0.01\] for "
                                          "method='RK45'"),
    ({"rtol": 0.5}, r"^rtol must lie in \[2.22e-14, 0.01\]"),
    ({"rtol": 1e-14, "method": "magnus"}, r"^rtol must lie in \[1e-13, 0.01\] for "
                                           "method='magnus'"),
    ({"atol": 0.0}, "^atol must be a finite number > 0"),
])
def test_integrate_arguments(kwargs, message):
    """Reference: 1 <= case.n <= n <= 20, a solve_ivp method, rtol and atol > 0, rtol at least
    the 100 ε below which solve_ivp would raise it with a warning (and at most 1e-2)."""
    case = ap.Case(BEAM, ap.Uniform(2, 0.25), [0.2, 0.03, 0.007], [0.025, 0.0, 0.0], 592)
    with pytest.raises(ValueError, match=message):
        ap.integrate(case, [0.0, 1.0], **kwargs)


@pytest.mark.parametrize("case", [
    ap.Case(BEAM, ap.Uniform(2, 0.25), [0.2], [0.025], 592),
    ap.Case(BEAM, ap.Exponential(2, 7.29e-3), [0.2], [0.0], 592),
    ap.Case(TETHER, ap.SquareLinear(2, 38), [0.2], [0.0], 592),
])
def test_square_exact_needs_square_beam(case):
    """Reference: Eq. 29 holds only for a beam with L² = L_i² + ct (Eq. 23)."""
    with pytest.raises(ValueError, match="^square_exact needs a Beam case with a SquareLinear"):
        ap.square_exact(case, np.linspace(0, 1, 3))

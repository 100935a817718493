"""The diagnostics a Solution carries (method, rtol, steps, evaluations, status, message), against
independent counts: a counting wrapper around the coefficients (K, G) that the integrators
evaluate, solve_ivp's own nfev, njev and, with dense output, its step boundaries, and the
Magnus integrator's per-step callback; and their status and message for a success and for a
failure."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import appendage as ap
from appendage import magnus

CALLS = []
"""The times at which a ``CountingBeam`` evaluated its coefficients."""


class CountingBeam(ap.Beam):
    """A beam whose coefficient function records each evaluation in ``CALLS``."""

    def coefficients(self, n, schedule):
        inner = super().coefficients(n, schedule)

        def counted(time):
            CALLS.append(time)
            return inner(time)

        return counted


class UnstableBeam(ap.Beam):
    """f̈ = 10⁶ f: the solution grows as e^(1000 t) and overflows after about 0.7 s, where every
    integrator's step size collapses."""

    def coefficients(self, n, schedule):
        return lambda time: (1e6 * np.eye(n), np.zeros((n, n)))


CASE = ap.Case(CountingBeam(1.0, 1.0), ap.Exponential(2.0, 0.05), [0.2, 0.03], [0.01, 0.0],
               20.0)
T = np.linspace(0.0, 20.0, 41)
SOLVE_IVP = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


def _reference(method, rtol, dense_output=False):
    """solve_ivp run here on Eq. 7 of CASE, with the atol integrate uses (rtol times the largest
    initial value)."""
    coefficients = ap.Beam(1.0, 1.0).coefficients(2, CASE.schedule)

    def rhs(time, y):
        K, G = coefficients(time)
        return np.concatenate([y[2:], K @ y[:2] + G @ y[2:]])

    def jac(time, y):
        K, G = coefficients(time)
        return np.block([[np.zeros((2, 2)), np.eye(2)], [K, G]])

    extra = {"jac": jac} if method in ("Radau", "BDF", "LSODA") else {}
    return solve_ivp(rhs, (0.0, 20.0), np.concatenate([CASE.f0, CASE.fdot0]), method=method,
                     t_eval=T, rtol=rtol, atol=rtol * 0.2, dense_output=dense_output, **extra)


@pytest.mark.parametrize("method", SOLVE_IVP)
def test_solve_ivp_counts(method):
    CALLS.clear()
    solution = ap.integrate(CASE, T, method=method, rtol=1e-8)
    plain, dense = _reference(method, 1e-8), _reference(method, 1e-8, dense_output=True)
    assert solution.evaluations == len(CALLS) == plain.nfev + plain.njev
    assert solution.steps == len(dense.sol.ts) - 1
    assert (solution.method, solution.rtol) == (method, 1e-8)
    assert solution.status == 0 and solution.success and solution.message == plain.message
    np.testing.assert_array_equal(solution.f, plain.y[:2])


def test_magnus_counts():
    """Evaluations: four Gauss-Legendre nodes per step attempted and the end of each step that
    passes the first estimate (and the start of the first), counted by the wrapper; steps: the
    accepted steps, counted by the integrator's callback."""
    CALLS.clear()
    solution = ap.integrate(CASE, T, method="magnus", rtol=1e-9)
    evaluations = len(CALLS)
    accepted = []
    magnus.magnus(CASE, T, 2, 1e-9, reached=accepted.append)
    assert solution.evaluations == evaluations
    assert solution.steps == len(accepted) > 0
    assert evaluations >= 5 * len(accepted) + 1
    assert (solution.method, solution.rtol, solution.status, solution.success) == (
        "magnus", 1e-9, 0, True)
    assert "reached the end" in solution.message


def test_the_initial_time_alone_costs_nothing():
    solution = ap.integrate(CASE, [0.0], method="DOP853")
    assert (solution.steps, solution.evaluations, solution.status) == (0, 0, 0)


@pytest.mark.parametrize("method", ["DOP853", "magnus"])
def test_a_failure_carries_its_status_and_message(method):
    """The unstable beam on output times 0, 0.5 and 1 s: the integration fails between 0.5 and 1
    s; the error's solution holds the first two times, status -1, the integrator's message and
    what it spent."""
    case = ap.Case(UnstableBeam(1.0, 1.0), ap.Uniform(2.0, 0.1), [1.0], [0.0], 10.0)
    with np.errstate(all="ignore"), pytest.raises(ap.IntegrationError) as caught:
        ap.integrate(case, [0.0, 0.5, 1.0], method=method)
    error = caught.value
    assert isinstance(error, RuntimeError)
    partial = error.solution
    assert partial.status == -1 and partial.success is False
    assert partial.message and partial.message in str(error)
    if method == "DOP853":
        assert "Required step size is less than spacing between numbers" in partial.message
    else:
        assert "cannot meet rtol" in partial.message
    np.testing.assert_array_equal(partial.t, [0.0, 0.5])
    assert partial.f[0, 1] == pytest.approx(np.cosh(500.0), rel=1e-6)
    assert partial.steps > 0 and partial.evaluations > partial.steps


def test_magnus_gives_up_before_its_first_step(monkeypatch):
    """No frozen matrix accepted: no step is taken, the solution holds t = 0 alone."""
    monkeypatch.setattr(magnus, "MAX_CONDITION", 0.0)
    CALLS.clear()
    with pytest.raises(ap.IntegrationError, match="cannot meet rtol") as caught:
        ap.integrate(CASE, [0.0, 1.0], method="magnus")
    partial = caught.value.solution
    assert partial.status == -1 and partial.steps == 0 and partial.evaluations == len(CALLS)
    np.testing.assert_array_equal(partial.f[:, 0], CASE.f0)
    np.testing.assert_array_equal(partial.t, [0.0])


@pytest.mark.parametrize("solve", [
    lambda: ap.uncoupled(ap.paper_case("uniform"), [0.0, 1.0]),
    lambda: ap.uncoupled(ap.paper_case("square"), [0.0, 1.0], form="asymptotic"),
    lambda: ap.square_exact(ap.paper_case("square"), [0.0, 1.0]),
], ids=["bessel", "eq31", "eq29"])
def test_closed_forms_have_no_diagnostics(solve):
    solution = solve()
    assert all(getattr(solution, name) is None
               for name in ("method", "rtol", "steps", "evaluations", "status", "message",
                            "success"))

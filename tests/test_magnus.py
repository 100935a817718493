"""The modified Magnus integrator (integrate(..., method="magnus")): its Filon integrals against
brute-force quadrature, and its solutions against Eq. 29 (exact) and against DOP853 at rtol 1e-12
on cases whose frequencies keep DOP853 cheap (a soft beam, the paper's tether)."""

import mpmath
import numpy as np
import pytest
from scipy.special import roots_legendre

import appendage as ap
from appendage import magnus

SOFT = ap.Beam(EI=1.0, m=1.0)
"""A soft beam (ω_1 ≈ 0.9 rad/s at L = 2 m) on which DOP853 at rtol 1e-12 takes well under a
second, so it can serve as the reference."""


def soft_case(schedule, t_end, system=SOFT, n=4):
    return ap.Case(system, schedule, [0.2, 0.03, 0.007, 0.001][:n], [0.0, 0.01, 0.0, 0.0][:n],
                   t_end)


SOFT_CASES = {
    "uniform": soft_case(ap.Uniform(2.0, 0.1), 40.0),
    "uniform retraction": soft_case(ap.Uniform(6.0, -0.1), 40.0),
    "exponential": soft_case(ap.Exponential(2.0, 0.05), 22.0),
    "exponential, axial inertia": soft_case(ap.Exponential(2.0, 0.05), 22.0,
                                            ap.Beam(1.0, 1.0, axial_inertia=True)),
    "square-root": soft_case(ap.SquareLinear(2.0, 1.0), 32.0),
    "square-root, axial inertia": soft_case(ap.SquareLinear(2.0, 1.0), 32.0,
                                            ap.Beam(1.0, 1.0, axial_inertia=True)),
}


def relative(actual, reference):
    return np.abs(actual - reference).max() / np.abs(reference).max()


# Complex arguments of every regime of _moments: zero, tiny, |x| < 1, 1 ≤ |x| ≤ top, large.
ARGUMENTS = [0.0, 1e-9j, 0.3 + 0.4j, -0.2j, 2.5j, 0.1 - 3.7j, 7.0 + 11.0j, -2 + 18j, 64j,
             0.3 - 250j]


@pytest.mark.parametrize("top", [3, 16])
def test_moments_against_mpmath(top):
    """m_j(x) = ∫_0^1 u^j e^(xu) du against mpmath.quad (20 digits, split every 3 units of |x|),
    for the lowest, a middle and the highest j."""
    computed = magnus._moments(np.array(ARGUMENTS), top)
    with mpmath.workdps(20):
        for column, x in enumerate(ARGUMENTS):
            pieces = np.linspace(0, 1, int(abs(x) / 3) + 2)
            for j in sorted({0, 1, top // 2, top}):
                exact = mpmath.quad(lambda u, j=j, x=x: u**j * mpmath.exp(x * u), pieces)
                scale = max(1.0, abs(np.exp(x)))
                assert abs(complex(exact) - computed[j, column]) <= 2e-14 * scale, (x, j)


def _triangle_rule(count=120):
    """Nodes and weights of ∫_0^1 du1 ∫_0^u1 du2 (a Gauss-Legendre product rule, u2 = v u1)."""
    x, w = roots_legendre(count)
    x, w = (x + 1) / 2, w / 2
    u1, v = np.meshgrid(x, x, indexing="ij")
    return u1.ravel(), (v * u1).ravel(), (np.outer(w, w) * u1).ravel()


def test_omega2_against_quadrature():
    """Ω2 of _omega2 against brute-force quadrature of ½∫∫[R(u1), R(u2)] over the triangle, with
    θ_ab = λ_b - λ_a covering a repeated eigenvalue, a close pair (|θ| < 1/2) and far pairs."""
    lam = np.array([0.0, 0.2j, 3.1j, -6.0j + 0.05])
    theta = lam[None, :] - lam[:, None]
    rng = np.random.default_rng(1)
    D1 = rng.normal(size=(4, 4)) + 1j * rng.normal(size=(4, 4))
    computed = magnus._omega2(theta, D1, magnus._centred(theta))
    u1, u2, w = _triangle_rule()

    def R(u):
        return D1[None] * (u - 0.5)[:, None, None] * np.exp(theta[None] * u[:, None, None])

    commutator = R(u1) @ R(u2) - R(u2) @ R(u1)
    reference = 0.5 * np.tensordot(w, commutator, axes=1)
    assert np.abs(computed - reference).max() <= 1e-13 * np.abs(reference).max()


@pytest.mark.parametrize("name", ["tether", "exponential"])
def test_dense_output_at_the_step_end_is_the_step(name):
    """The dense output's partial Filon integrals at u = 1 reproduce the step's own Ω1 (computed by
    the other route, _centred), so the dense state at t_b is the step's end state."""
    case = ap.paper_case(name)
    problem = magnus._Problem(case, 3)
    q = problem.to_state(0.0, *case.initial_state())
    step = magnus._Step(problem, 0.0, case.t_end / 40, q)
    dense = step.dense(problem, np.array([step.t_b]))[0].real
    assert np.abs(dense - step.q_b).max() <= 1e-12 * np.abs(step.q_b).max()


def test_square_linear_against_eq29():
    """The paper's square-linear case over the whole run against Eq. 29 (its exact solution): the
    scaled equation has constant coefficients, so the method is exact up to round-off."""
    case = ap.paper_case("square")
    t = np.linspace(0.0, case.t_end, 2001)
    fast = ap.integrate(case, t, method="magnus", rtol=1e-8)
    assert relative(fast.deflection, ap.square_exact(case, t).deflection) < 1e-11


@pytest.mark.parametrize("name", list(SOFT_CASES))
def test_soft_beam_against_dop853(name):
    """Soft-beam deployments and retractions, with and without axial inertia, against DOP853 at
    rtol 1e-12: within 20 rtol of the peak at rtol 1e-9, at 301 outputs (dense output)."""
    case = SOFT_CASES[name]
    t = np.linspace(0.0, case.t_end, 301)
    reference = ap.integrate(case, t, rtol=1e-12)
    fast = ap.integrate(case, t, method="magnus", rtol=1e-9)
    assert relative(fast.deflection, reference.deflection) < 2e-8
    assert relative(fast.f, reference.f) < 2e-8


@pytest.mark.parametrize("switches", [{}, {"tether_weight": True},
                                      {"tether_weight": True, "axial_inertia": True}])
def test_tether_against_dop853(switches):
    """The paper's tether retrieval (Fig. 5), and with the fuller tension of T(y), against DOP853
    at rtol 1e-12, 20 001 outputs."""
    paper = ap.paper_case("tether")
    tether = ap.Tether(paper.system.ms, paper.system.rho, paper.system.Omega, **switches)
    case = ap.Case(tether, paper.schedule, paper.f0, paper.fdot0, paper.t_end)
    t = np.linspace(0.0, case.t_end, 20001)
    reference = ap.integrate(case, t, rtol=1e-12)
    for rtol in (1e-7, 1e-10):
        error = relative(ap.integrate(case, t, method="magnus", rtol=rtol).deflection,
                         reference.deflection)
        assert error < 20 * rtol


def test_steps_do_not_grow_with_the_mode_number():
    """The paper's exponential case: the step count at n = 20 (mode 20 is 300 times faster than
    mode 1) stays within 20 % of that at n = 3."""
    case = ap.paper_case("exponential")
    t = case.times(np.linspace(0.0, case.t_end, 101))
    steps = [ap.integrate(case, t, n=n, method="magnus", rtol=1e-7).steps for n in (3, 20)]
    assert steps[1] <= 1.2 * steps[0]


def test_a_mode_through_critical_damping():
    """An exponential deployment fast enough that mode 1 passes critical damping (the slow rate
    ε = bL² of the scaled equation crosses √k_1 = 3.5 at L ≈ 2.7 m for b = 0.5): against DOP853."""
    case = ap.Case(SOFT, ap.Exponential(2.0, 0.5), [0.1], [0.0], 4.0)
    k, _ = SOFT.stiffness_law(1)
    L = case.schedule.length(np.array([0.0, 4.0]))
    epsilon = 0.5 * L**2
    assert epsilon[0] < np.sqrt(k[0]) < epsilon[1]
    t = np.linspace(0.0, 4.0, 201)
    reference = ap.integrate(case, t, rtol=1e-12)
    f, _, _, _, failure = magnus.magnus(case, t, 1, 1e-9)   # integrate would hand it to DOP853
    assert failure is None and relative(f, reference.f) < 1e-7


def test_gives_up_with_a_clear_error(monkeypatch):
    """No frozen matrix accepted (every eigenbasis refused): the step shrinks, then a RuntimeError
    says that rtol cannot be met, and where."""
    monkeypatch.setattr(magnus, "MAX_CONDITION", 0.0)
    with pytest.raises(RuntimeError, match="cannot meet rtol"):
        ap.integrate(SOFT_CASES["uniform"], [0.0, 1.0], method="magnus")


@pytest.mark.parametrize("rtol", [1e-14, 0.5, -1.0])
def test_rtol_outside_its_range(rtol):
    with pytest.raises(ValueError, match="rtol"):
        ap.integrate(SOFT_CASES["uniform"], [0.0, 1.0], method="magnus", rtol=rtol)


def test_atol_is_refused():
    with pytest.raises(ValueError, match="atol"):
        ap.integrate(SOFT_CASES["uniform"], [0.0, 1.0], method="magnus", atol=1e-9)


def test_initial_time_only():
    case = SOFT_CASES["uniform"]
    solution = ap.integrate(case, [0.0], method="magnus")
    assert np.array_equal(solution.f[:, 0], case.f0)


def test_dop853_agreement_of_the_tether():
    """comparison.dop853_agreement, the case pages' check, on the paper's tether: the two
    integrators at rtol 1e-10 agree to 1e-8 of the peak, and a coarse Magnus run does not."""
    from appendage.comparison import dop853_agreement

    case = ap.paper_case("tether")
    assert dop853_agreement(case) < 1e-8
    assert dop853_agreement(case, rtol=1e-4) > 1e-6

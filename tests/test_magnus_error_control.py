"""Error control of integrate(..., method="magnus") on the cases where it once failed silently
(issue 18) and on a fixed-seed sample of the randomized differential test (appendage.fuzz): each
within 10 rtol of the peak deflection, or handed to DOP853, or warned. Each reference is an
independent computation, named in the test: DOP853 at rtol 1e-13 or the exact Bessel form."""

import warnings

import numpy as np
import pytest

import appendage as ap
from appendage import fuzz, numerical
from appendage.casefile import case_from_mapping
from appendage.magnus import ErrorControlWarning
from test_magnus import relative


def case_of(system, schedule, t_end, deflection, velocity, mix):
    f0, fdot0 = ap.modes_from_deflection(system, schedule, deflection, velocity, mix)
    return ap.Case(system, schedule, f0, fdot0, t_end)


FAST = {
    "exponential, 7 modes": case_of(
        ap.Beam(4.41845049907762, 0.4143882543191464),
        ap.Exponential(2.580238655715338, 0.9474568412440912), 3.9692369325330388,
        -0.007040096631654517, -0.02706769301891026,
        [-0.5289015188988211, 1.7469742647092918, -0.5052416444331893, 0.8090778417813836,
         -1.5473270305181217, -0.3319194891014686, 0.0]),
    "uniform, 3 modes": case_of(ap.Beam(500.0, 0.5), ap.Uniform(0.5, 19500.0), 1e-3, 0.1, 0.0,
                                [1.0, 0.5, 0.2]),
}
"""Deployments faster than the modes oscillate (abs(L̇/L)/ω_1 up to 1e3 and 3.5e3): the Magnus
integrator alone errs by 805 and 220 rtol there at rtol 1e-10."""

RETRACTION = case_of(ap.Beam(0.1, 10.0), ap.Uniform(1.0, -0.999 / 1000), 1000.0, 0.01, 0.0,
                     [1.0])
"""A thousandfold retraction over 5.6e4 periods (3.5e5 rad), n = 1: 1e5 rtol at rtol 1e-10 before
the fix."""


@pytest.mark.parametrize("name", list(FAST))
def test_fast_deployment_is_handed_to_dop853(name):
    """Reference: DOP853 at rtol 1e-13. The Magnus run says it handed over, and meets rtol."""
    case = FAST[name]
    t = np.linspace(0.0, case.t_end, 401)
    reference = ap.integrate(case, t, rtol=1e-13).deflection
    solution = ap.integrate(case, t, method="magnus")
    assert solution.message.startswith("DOP853 at rtol 1e-12 in place of method='magnus'")
    assert relative(solution.deflection, reference) <= 10 * solution.rtol


def test_long_retraction_against_bessel():
    """Reference: the exact Bessel form (Eq. 15, mpmath; n = 1, no coupling). Within 10 rtol at
    rtol 1e-6 and 1e-10; at 1e-12 the phase's round-off (ε Φ_1 = 7.8e-11) is above rtol, and
    the integrator warns."""
    t = np.linspace(0.0, RETRACTION.t_end, 1001)
    reference = ap.uncoupled(RETRACTION, t, form="bessel", library="mpmath").deflection
    for rtol in (1e-6, 1e-10):
        with warnings.catch_warnings():
            warnings.simplefilter("error", ErrorControlWarning)
            solution = ap.integrate(RETRACTION, t, method="magnus", rtol=rtol)
        assert relative(solution.deflection, reference) <= 10 * rtol, rtol
    with pytest.warns(ErrorControlWarning, match="round-off"):
        ap.integrate(RETRACTION, t, method="magnus", rtol=1e-12)


def test_a_last_step_of_rounding_size():
    """The step before the end once left t_end - t_a of the size of rounding, and the step
    control gave up there. Reference: DOP853 at rtol 1e-13."""
    case, settings = case_from_mapping({
        "beam": {"EI": 1.7843907647255944e+23, "m": 92.48955327069697},
        "deployment": {"law": "square-linear", "L0": 62144470.867657095,
                       "L_end": 53552397.35811582, "duration": 116.81057351402528},
        "initial": {"deflection": -0.021466157637700215, "velocity": 45.71543414377415},
        "solve": {"points": 101, "rtol": 1.3273131007878889e-05}}, where="test")
    t = np.linspace(0.0, case.t_end, settings.points)
    solution = ap.integrate(case, t, method="magnus", rtol=settings.rtol)
    reference = ap.integrate(case, t, rtol=1e-13).deflection
    assert solution.success and relative(solution.deflection, reference) <= 10 * settings.rtol


def test_too_long_to_hand_over_warns(monkeypatch):
    """A fast deployment whose phase exceeds FALLBACK_PHASE stays with Magnus, and warns."""
    monkeypatch.setattr(numerical, "FALLBACK_PHASE", 0.01)   # its phase: 0.2 rad
    case = FAST["uniform, 3 modes"]
    with pytest.warns(ErrorControlWarning, match="error control does not hold"):
        solution = ap.integrate(case, [0.0, case.t_end], method="magnus", rtol=1e-6)
    assert solution.message == numerical._SUCCESS


SAMPLE, TRIED = fuzz.draw_cases(20, seed=2026)
"""A fixed-seed sample of the randomized differential test."""


def test_the_sample_spans_the_ranges():
    """Both references, beams and tethers, all three laws, slowness over four decades."""
    kinds = {(d.reference, d.case.system.kind, d.case.schedule.law) for d in SAMPLE}
    assert {k[0] for k in kinds} == {"bessel", "dop853"}
    assert {k[1] for k in kinds} == {"beam", "tether"}
    assert {k[2] for k in kinds} == {"uniform", "exponential", "square-linear"}
    slowness = [d.slowness for d in SAMPLE]
    assert min(slowness) < 1e-2 and max(slowness) > 1


@pytest.mark.parametrize("index", range(len(SAMPLE)))
def test_fuzz_sample(index):
    """Reference: DOP853 at rtol 1e-13 (confirmed at 1e-12 within rtol/10) or the exact Bessel
    form. Within 10 rtol, or handed to DOP853 (and within 10 rtol), or warned."""
    outcome = fuzz.examine(SAMPLE[index])
    assert outcome.agreement <= SAMPLE[index].rtol / 10, "reference not confirmed"
    assert outcome.ratio <= 10 or outcome.warned, outcome

"""The cost study of "Solving it fast": what integrating the coupled Eq. 7 costs an explicit
stepper (DOP853) and the Magnus integrator, in evaluations of the coefficients (K, G).

An explicit method needs several steps per period of the fastest mode kept, so its cost follows
the phase ∫ω_n dt that mode turns through (ω_n from Eq. 8c: √(EI/m) λ_n² / L²); the Magnus
integrator's follows the slow terms alone. The test problem is a soft beam (EI = 1 N m²,
m = 1 kg/m) deployed exponentially (Eq. 17) from 2 m to 6 m at b = 0.05 1/s, cheap enough for
DOP853 at any n this study asks for."""

from dataclasses import dataclass

import numpy as np

from ..cases import Case
from ..numerical import integrate
from ..schedules import Exponential
from ..systems import Beam

SOFT_BEAM = Beam(EI=1.0, m=1.0)
"""The soft beam of the test problem: EI = 1 N m², m = 1 kg/m."""

SOFT_SCHEDULE = Exponential(2.0, 0.05)
"""Its deployment: L = 2 exp(0.05 t) m (Eq. 17)."""

SOFT_T_END = float(np.log(3.0) / 0.05)
"""The run (s): from 2 m to 6 m."""

SOFT_F0 = np.array([0.2, 0.03, 0.007, 0.002, 1e-3, 5e-4, 2e-4, 1e-4])
"""f_i(0) of the soft beam's modes (m^(3/2)): decreasing, as in the paper's cases."""


def soft_beam(n):
    """The test problem with ``n`` modes (1 to 8): f_i(0) = ``SOFT_F0[i-1]``, ḟ_i(0) = b f_i(0)
    as in the paper's exponential case (text after Eq. 22b). Returns a ``Case``."""
    if not 1 <= n <= len(SOFT_F0):
        raise ValueError(f"n must be an integer in [1, {len(SOFT_F0)}], got {n!r}")
    f0 = SOFT_F0[:n]
    return Case(SOFT_BEAM, SOFT_SCHEDULE, f0, SOFT_SCHEDULE.rate_constant * f0, SOFT_T_END)


def fastest_phase(case, n, samples=20_001):
    """(ω_n at t = 0 in rad/s, ∫ω_n dt over the run in rad) of mode ``n`` of ``case`` with the
    length frozen at each instant (ω_n² the n-th diagonal of C, Eq. 8c / 36c), the integral by the
    trapezoidal rule on ``samples`` evenly spaced times."""
    t = np.linspace(0.0, case.t_end, samples)
    omega = np.sqrt(case.system.stiffness(case.schedule.length(t), n)[-1])
    return float(omega[0]), float(np.sum((omega[1:] + omega[:-1]) / 2 * np.diff(t)))


@dataclass(frozen=True)
class Ladder:
    """One method over a ladder of tolerances: ``rtol`` asked for, the ``evaluations`` of (K, G)
    each run spent, and its ``errors``, the largest deflection error relative to the peak of the
    reference (arrays of the ladder's length)."""

    method: str
    rtol: np.ndarray
    evaluations: np.ndarray
    errors: np.ndarray

    @property
    def order(self):
        """The order p of error ∝ evaluations^(-p) fitted over the ladder but its first (crudest)
        rtol, where the error has not yet settled into its asymptotic law (dimensionless)."""
        return fitted_order(self.evaluations[1:], self.errors[1:])

    @property
    def worst(self):
        """The largest error relative to the rtol asked for, over the ladder (dimensionless)."""
        return float((self.errors / self.rtol).max())


def tolerance_ladder(case, t, ladders, reference_rtol=1e-13):
    """{method: Ladder} of ``case`` at the output times ``t`` for each method and its list of
    rtol in ``ladders``, the errors against DOP853 at ``reference_rtol``."""
    reference = integrate(case, t, method="DOP853", rtol=reference_rtol).deflection
    peak = np.abs(reference).max()
    result = {}
    for method, rtols in ladders.items():
        runs = [integrate(case, t, method=method, rtol=rtol) for rtol in rtols]
        result[method] = Ladder(method, np.array(rtols, dtype=float),
                                np.array([run.evaluations for run in runs]),
                                np.array([np.abs(run.deflection - reference).max() / peak
                                          for run in runs]))
    return result


def fitted_order(evaluations, errors):
    """The order p of error ∝ evaluations^(-p): returns minus the least-squares slope of
    log(errors) against log(evaluations) (dimensionless)."""
    return float(-np.polyfit(np.log(evaluations), np.log(errors), 1)[0])

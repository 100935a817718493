"""The coupled Eq. 7 (beam) / Eq. 35 (tether) integrated numerically, and Eq. 29 exactly."""

import warnings

import numpy as np
import scipy.integrate
from scipy.integrate import solve_ivp
from scipy.linalg import eig, solve

from . import validation
from .cases import IntegrationError, Solution
from .magnus import MAX_SLOWNESS, ErrorControlWarning, magnus, phase, slowness
from .progress import time_bar
from .schedules import SquareLinear
from .systems import Beam

SOLVE_IVP_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")
"""The methods of ``scipy.integrate.solve_ivp``."""

METHODS = (*SOLVE_IVP_METHODS, "magnus")
"""Every method of ``integrate``: solve_ivp's, and the modified Magnus integrator of magnus.py."""

MAGNUS_RTOL = (1e-13, 1e-2)
"""The rtol range of method="magnus" (below 1e-13 round-off in the eigenbases dominates)."""

SOLVE_IVP_RTOL = (100 * np.finfo(float).eps, 1e-2)
"""The rtol range of solve_ivp's methods: below 100 ε (2.2e-14) solve_ivp raises rtol to it with
a warning, so a smaller rtol would not be honoured."""

_IMPLICIT = ("Radau", "BDF", "LSODA")

FALLBACK_RTOL = 1e-2
"""DOP853 in place of method="magnus" runs at this fraction of the rtol asked (at least
``SOLVE_IVP_RTOL[0]``): its global error is 100-700 times its rtol on the paper's cases
(``benchmarks/integrators.py``)."""

FALLBACK_PHASE = 1e5
"""Largest phase Φ_n (rad) of the fastest mode over which method="magnus" falls back to DOP853
(at rtol 1e-12 it took 473 s for 3.5e5 rad, measured; beyond, the Magnus integrator is kept, with
a warning)."""


def rtol_range(method):
    """The (lowest, highest) rtol ``integrate`` accepts for ``method``."""
    return MAGNUS_RTOL if method == "magnus" else SOLVE_IVP_RTOL


def integrate(case, t, n=None, method="DOP853", rtol=1e-10, atol=None, progress=False):
    """Integrate the coupled Eq. 7 (beam) or Eq. 35 (tether).

    ``t`` are the output times (strictly increasing, in [0, case.t_end], s); the integration starts
    at t = 0. ``n`` modes (default the case's own), initial conditions padded with zeros.

    ``method``: one of ``scipy.integrate.solve_ivp``'s, with ``rtol`` in ``SOLVE_IVP_RTOL``
    ([2.2e-14, 1e-2]) and ``atol`` (in the units of f) defaulting to ``rtol`` times the largest
    initial modal coordinate or velocity; or ``"magnus"``, the frequency-independent modified
    Magnus integrator of ``appendage.magnus``, with ``rtol`` in ``MAGNUS_RTOL`` ([1e-13, 1e-2]),
    whose local error per step stays below ``rtol`` times the largest (√k-weighted) state so far;
    it takes no ``atol``. Where its slow terms are not slow (abs(L̇/L)/ω_1 above
    ``magnus.MAX_SLOWNESS`` = 1) it hands the case to DOP853 at ``FALLBACK_RTOL`` times rtol,
    and the message says so; a ``magnus.ErrorControlWarning`` where it cannot (a phase beyond
    ``FALLBACK_PHASE``) or where the round-off of the phase exceeds rtol. ``progress``: draw a
    progress bar on stderr if it is a terminal.

    Returns a ``Solution``: modal coordinates f (m^(3/2) for a beam, m for a tether) and ḟ (per
    second) at ``t``, the length L (m), the deflection (m) at the tip of a beam or the middle of a
    tether, and the diagnostics: ``method``, ``rtol``, ``steps`` (accepted steps), ``evaluations``
    of the coefficients (K, G) (solve_ivp's nfev plus njev, each evaluating them once; Magnus:
    four per step attempted, one more per step passing its first estimate), ``status`` 0 and
    ``message``. If the integrator fails, an
    ``IntegrationError`` (a RuntimeError) whose ``solution`` holds the output times reached,
    status -1 and the integrator's message.
    """
    t = case.times(t)
    f0, fdot0 = case.initial_state(n)
    n = len(f0)
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}; got {method!r}")
    rtol = validation.positive("rtol", rtol)
    low, high = rtol_range(method)
    if not low <= rtol <= high:
        raise ValueError(f"rtol must lie in [{low:.3g}, {high:g}] for method={method!r}, "
                         f"got {rtol:g}")
    if method == "magnus" and atol is not None:
        raise ValueError("atol is not used by method='magnus' (its error control is relative "
                         "to the largest state); leave it None")
    if t[-1] == 0.0:
        return Solution.of(case, t, f0[:, None], fdot0[:, None], evaluations=0, method=method,
                           rtol=rtol, steps=0, status=0, message=_SUCCESS)
    with time_bar(progress, t[-1], f"integrating ({method}, n = {n})") as reached:
        fallback = _fallback(case, t[-1], n, rtol) if method == "magnus" else None
        if fallback is not None:
            inner, note = fallback
            f, fdot, steps, evaluations, failure = _solve_ivp(case, t, f0, fdot0, "DOP853",
                                                              inner, None, reached)
        elif method == "magnus":
            f, fdot, steps, evaluations, failure = magnus(case, t, n, rtol, reached)
        else:
            f, fdot, steps, evaluations, failure = _solve_ivp(case, t, f0, fdot0, method, rtol,
                                                              atol, reached)
    diagnostics = dict(method=method, rtol=rtol, steps=steps, evaluations=evaluations)
    if failure is None:
        message = _SUCCESS if fallback is None else f"{note} {_SUCCESS}"
        return Solution.of(case, t, f, fdot, status=0, message=message, **diagnostics)
    reached_t = t[:f.shape[1]]
    finite = np.all(np.isfinite(f)) and np.all(np.isfinite(fdot))
    partial = Solution.of(case, reached_t, f, fdot, status=-1, message=failure,
                          **diagnostics) if finite else None
    prefix = "" if method == "magnus" else f"solve_ivp ({method}) failed: "
    raise IntegrationError(prefix + failure, partial)


_SUCCESS = "The solver successfully reached the end of the integration interval."
"""The message of a successful integration (solve_ivp's own)."""


def _fallback(case, t_end, n, rtol):
    """(DOP853's rtol, the note for the message) if method="magnus" should hand ``case`` to DOP853
    (its slowness above ``MAX_SLOWNESS``, its phase Φ_n within ``FALLBACK_PHASE``), else None;
    warns (``ErrorControlWarning``) if the slowness is too high and the phase too long."""
    sigma = slowness(case, t_end)
    if sigma <= MAX_SLOWNESS:
        return None
    turns = phase(case, t_end, n)
    if turns > FALLBACK_PHASE:
        warnings.warn(f"method='magnus': abs(L̇/L)/ω_1 reaches {sigma:.3g}, above "
                      f"{MAX_SLOWNESS:g}, where its error control does not hold, and mode {n} "
                      f"turns through {turns:.3g} rad, beyond the {FALLBACK_PHASE:g} over which "
                      f"it would hand over to DOP853: the error may exceed rtol",
                      ErrorControlWarning, stacklevel=3)
        return None
    inner = max(FALLBACK_RTOL * rtol, SOLVE_IVP_RTOL[0])
    return inner, (f"DOP853 at rtol {inner:.3g} in place of method='magnus': abs(L̇/L)/ω_1 "
                   f"reaches {sigma:.3g}, above {MAX_SLOWNESS:g}, where the Magnus integrator's "
                   f"error control does not hold.")


def _counting(base):
    """(a subclass of the solve_ivp method class ``base`` that counts its accepted steps, the
    list holding the count): OdeSolver.step calls ``_step_impl`` once per accepted step, after
    any rejected attempts, and returns its success."""
    accepted = [0]

    class Counting(base):
        def _step_impl(self):
            success, message = super()._step_impl()
            accepted[0] += bool(success)
            return success, message

    return Counting, accepted


def _solve_ivp(case, t, f0, fdot0, method, rtol, atol, reached):
    """(f, ḟ, steps, evaluations, failure) at ``t`` by ``scipy.integrate.solve_ivp``:
    evaluations are nfev + njev; failure is None or solve_ivp's message; ``reached(time)`` is told
    of each evaluation's time."""
    n = len(f0)
    scale = max(np.abs(f0).max(), np.abs(fdot0).max()) or 1.0
    atol = rtol * scale if atol is None else validation.positive("atol", atol)
    coefficients = case.system.coefficients(n, case.schedule)

    def jacobian(time, _state):
        K, G = coefficients(time)
        return np.block([[np.zeros((n, n)), np.eye(n)], [K, G]])

    def rhs(time, state):
        reached(time)
        K, G = coefficients(time)
        return np.concatenate([state[n:], K @ state[:n] + G @ state[n:]])

    extra = {"jac": jacobian} if method in _IMPLICIT else {}
    solver, accepted = _counting(getattr(scipy.integrate, method))
    result = solve_ivp(rhs, (0.0, t[-1]), np.concatenate([f0, fdot0]), method=solver, t_eval=t,
                       rtol=rtol, atol=atol, **extra)
    y = np.asarray(result.y, dtype=float).reshape(2 * n, -1)
    return (y[:n], y[n:], accepted[0], result.nfev + result.njev,
            None if result.success else result.message)


def square_linear_matrices(case):
    """(D, H) of a square-linear beam ``case``: the constant D = (EI/mc²) diag(λ⁴) - (A + B)/4
    of Eq. 24 (plus E/4 with ``axial_inertia``) and H = [[0, 1], [-D, 1 - A]] of Eq. 28, both
    dimensionless, n × n and 2n × 2n. The case must be a Beam under a SquareLinear schedule."""
    n, c = case.n, case.schedule.c
    A, B = case.system.matrices(n)
    E, _, _ = case.system.axial_force_terms(n)
    D = np.diag(case.system.stiffness(1.0, n)) / c**2 - (A + B) / 4.0 + E / 4.0
    eye = np.eye(n)
    return D, np.block([[np.zeros((n, n)), eye], [-D, eye - A]])


def square_exact(case, t):
    """Eq. 29: the exact solution of Eq. 24 (square-linear extension of a beam, all couplings kept).

    With s = ln L² (Eq. 27a) and q = (f, df/ds), dq/ds = H q (Eq. 28) with the constant
    H = [[0, 1], [-D, 1 - A]] and D = (EI/mc²) diag(λ⁴) - (A + B)/4, so that
    q(s) = exp(H (s - s_0)) q(s_0) with s_0 = ln L_i², not 0; df/ds = (L²/c) ḟ. The exponential
    is applied through the eigen-decomposition H = V diag(μ) V⁻¹ (as the paper suggests), once
    for all times. With ``axial_inertia`` (L̈/L = -c²/4L⁴ turns A into A - E in Eq. 7) the
    coefficients stay constant in s and D gains E/4, E = ``beam_axial_matrix(n)``.

    Returns a ``Solution`` at ``t`` (s): f in m^(3/2), ḟ in m^(3/2)/s, the tip deflection in m;
    the integrator's diagnostics None.
    """
    if not isinstance(case.system, Beam) or not isinstance(case.schedule, SquareLinear):
        raise ValueError("square_exact needs a Beam case with a SquareLinear schedule (Eq. 23)")
    if case.system.closed_form_obstacle:
        raise ValueError(case.system.closed_form_obstacle)
    t = case.times(t)
    f0, fdot0 = case.initial_state()
    n, c, L0 = case.n, case.schedule.c, case.schedule.L0
    _, H = square_linear_matrices(case)
    mu, V = eig(H)
    L = case.schedule.length(t)
    ds = np.log(L**2) - np.log(L0**2)
    modal = solve(V, np.concatenate([f0, L0**2 / c * fdot0]))
    q = (V @ (np.exp(np.outer(mu, ds)) * modal[:, None])).real
    return Solution.of(case, t, q[:n], q[n:] * c / L**2)

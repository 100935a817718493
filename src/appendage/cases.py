"""A problem to solve (``Case``: appendage, length law, modal initial conditions) and its answer
(``Solution``)."""

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from . import validation
from .loads import root_loads
from .schedules import Schedule
from .systems import System

MAX_INTEGRATED_MODES = 20
"""Largest number of modes the solvers accept."""

LENGTH_RANGE = (1e-6, 1e9)
"""The lengths (m) a case may pass through: from a micrometre to a million kilometres, so that
L, L̇ and L^-p stay finite in double precision."""

MAX_MODAL_VALUE = 1e20
"""Largest magnitude of f0 and fdot0 accepted: far beyond any deflection the linear theory
describes, and small enough that the solvers' arithmetic stays finite."""


@dataclass(frozen=True, eq=False)
class Case:
    """A deployment to solve: ``system`` moved by ``schedule`` over [0, ``t_end``] s from the modal
    initial conditions f_i(0) = ``f0[i-1]``, ḟ_i(0) = ``fdot0[i-1]``.

    Modal units: u = L^(-1/2) Σ f_i φ̂_i(y/L) for a beam (Eq. 5a), so f_i is in m^(3/2) and ḟ_i
    in m^(3/2)/s; u = Σ f_i √2 sin(iπ y/L) for a tether (Eq. 34a), so f_i is in m and ḟ_i in m/s.
    ``modes_from_deflection`` and ``modes_from_shape`` give them from a deflection in metres."""

    system: System
    schedule: Schedule
    f0: np.ndarray
    fdot0: np.ndarray
    t_end: float
    name: str = "custom"

    def __post_init__(self):
        if not isinstance(self.system, System):
            raise ValueError(f"system must be a Beam, a Tether or another System, got "
                             f"{self.system!r}")
        if not isinstance(self.schedule, Schedule):
            raise ValueError(f"schedule must be a Uniform, Exponential or SquareLinear schedule, "
                             f"got {self.schedule!r}")
        t_end = validation.positive("t_end", self.t_end)
        self.schedule.check_positive(t_end)
        with np.errstate(over="ignore"):
            ends = self.schedule.length(np.array([0.0, t_end]))
        low, high = LENGTH_RANGE
        if not np.all((ends >= low) & (ends <= high)):
            raise ValueError(f"the length must stay in [{low:g}, {high:g}] m, but "
                             f"{self.schedule!r} goes from {ends[0]:.4g} m to {ends[1]:.4g} m "
                             f"over [0, t_end = {t_end:g}] s")
        f0 = validation.finite_vector("f0", self.f0, MAX_MODAL_VALUE)
        fdot0 = validation.finite_vector("fdot0", self.fdot0, MAX_MODAL_VALUE)
        validation.count("len(f0)", len(f0), MAX_INTEGRATED_MODES)
        if len(fdot0) != len(f0):
            raise ValueError(f"fdot0 must have the length of f0 ({len(f0)}), got {len(fdot0)}")
        object.__setattr__(self, "f0", f0)
        object.__setattr__(self, "fdot0", fdot0)
        object.__setattr__(self, "t_end", t_end)

    @property
    def n(self):
        """The number of modes given initial conditions."""
        return len(self.f0)

    @property
    def started(self):
        """A boolean array of shape (n,): True for each mode with a nonzero f_i(0) or ḟ_i(0) (a
        mode at rest stays at rest in its uncoupled equation)."""
        return (self.f0 != 0) | (self.fdot0 != 0)

    def initial_state(self, n=None):
        """(f(0), ḟ(0)) for ``n`` modes, padded with zeros beyond the case's own n: arrays of
        shape (n,), m^(3/2) and m^(3/2)/s for a beam, m and m/s for a tether."""
        n = self.n if n is None else validation.count("n", n, MAX_INTEGRATED_MODES)
        if n < self.n:
            raise ValueError(f"n must be at least the case's {self.n} modes with initial "
                             f"conditions (and at most {MAX_INTEGRATED_MODES}), got {n}")
        pad = np.zeros(n - self.n)
        return np.concatenate([self.f0, pad]), np.concatenate([self.fdot0, pad])

    def times(self, t):
        """``t`` checked: strictly increasing, inside [0, t_end]. Returns it as a 1-D float array
        (s)."""
        return validation.times(t, self.t_end)


@dataclass(frozen=True, eq=False)
class Solution:
    """Modal coordinates ``f``, ``fdot`` (shape (n, len(t)); m^(3/2) and m^(3/2)/s for a beam, m
    and m/s for a tether) at times ``t`` (s), with the length L(t) (m) and the ``deflection``:
    tip u(L, t) of a beam, midpoint u(L/2, t) of a tether, in metres.

    The integrator's diagnostics, as scipy's ``OdeResult`` carries them (all None for a closed
    form): ``method`` and ``rtol`` asked for; ``steps``, the accepted steps; ``evaluations``, how
    many times the coefficients (K, G) of Eq. 7 / Eq. 35 were evaluated (rejected steps
    included); ``status``, 0 if the integrator reached the last output time and -1 if it failed
    (an ``IntegrationError`` then carries the solution up to there), and its ``message``.

    For a beam, the loads at its root by force summation, computed when first asked for:
    ``root_moment`` (N m) and ``root_shear`` (N), and ``root_loads(way)`` for either way
    (``appendage.loads``: conventions and formulas). They need the ``case`` (set by ``of``)."""

    t: np.ndarray
    f: np.ndarray
    fdot: np.ndarray
    length: np.ndarray
    deflection: np.ndarray
    evaluations: int | None = None
    method: str | None = None
    rtol: float | None = None
    steps: int | None = None
    status: int | None = None
    message: str | None = None
    case: Case | None = field(default=None, repr=False)

    @property
    def success(self):
        """True if the integrator reached the last output time (status 0), False if it failed;
        None for a closed form."""
        return None if self.status is None else self.status == 0

    @classmethod
    def of(cls, case, t, f, fdot, **diagnostics):
        """The solution of ``case`` with modal coordinates ``f``, ``fdot`` at times ``t``: returns a
        ``Solution`` with the length and deflection (m) computed from them, and the integrator's
        ``diagnostics`` (keywords ``evaluations``, ``method``, ``rtol``, ``steps``, ``status``,
        ``message``; None by default)."""
        validation.all_finite("f", f)
        validation.all_finite("fdot", fdot)
        length = case.schedule.length(t)
        deflection = case.system.displacement(f, length, case.system.observed_xi)
        return cls(t=t, f=f, fdot=fdot, length=length, deflection=deflection, case=case,
                   **diagnostics)

    def root_loads(self, way="summation"):
        """(M_root, V_root) in N m and N at each time of ``t``, by force summation
        (``way="summation"``) or from the curvature EI u_yy, -EI u_yyy at the root
        (``"curvature"``): ``loads.root_loads``. A ValueError unless the solution is of a beam
        case."""
        if self.case is None or self.case.system.kind != "beam":
            raise ValueError("root loads are defined for the solution of a beam case "
                             "(made by Solution.of)")
        return root_loads(self.case, self.t, self.f, self.fdot, way)

    @cached_property
    def _summed(self):
        return self.root_loads("summation")

    @property
    def root_moment(self):
        """The bending moment at the root by force summation, EI u_yy(0, t), in N m at each time of
        ``t``."""
        return self._summed[0]

    @property
    def root_shear(self):
        """The shear at the root by force summation, -EI u_yyy(0, t), in N at each time of ``t``."""
        return self._summed[1]


class IntegrationError(RuntimeError):
    """``integrate`` failed before the last output time: the message says why; ``solution`` is the
    ``Solution`` at the output times it reached (status -1, its ``message`` and the counts of
    steps and evaluations spent)."""

    def __init__(self, message, solution):
        super().__init__(message)
        self.solution = solution

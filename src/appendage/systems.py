"""The appendages: ``Beam(EI, m)`` (Eqs. 5-8) and ``Tether(ms, rho, Omega)`` (Eqs. 33-36), each
with switches that keep what the paper drops (all off: the paper's model)."""

from dataclasses import dataclass
from functools import lru_cache
from typing import ClassVar, Protocol, runtime_checkable

import numpy as np
from scipy.linalg import eigh

from . import validation
from .matrices import (
    beam_axial_matrix,
    beam_matrices,
    beam_tip_terms,
    tether_matrices,
    tether_tension_matrices,
)
from .schedules import Exponential, SquareLinear, Uniform
from .shapes import cantilever_roots, cantilever_shape, string_shape


@runtime_checkable
class System(Protocol):
    """What the solvers, figures and reports ask of an appendage: ``Beam`` and ``Tether``
    implement it, so no module needs a class's name.

    Facts (class attributes): ``kind`` (its word in text and case files: "beam", "tether"),
    ``parameters`` ({field: unit} of the numbers that define it), ``switches`` (its boolean
    fields that keep what the paper drops) and ``options`` ({field: unit} of its optional numbers,
    0 in the paper's model), ``observed_xi``, ``observed_place`` and
    ``observed_point`` (where and what ``Solution.deflection`` is), ``length_exponent`` (e in
    u = L^e Σ f_i φ_i), the paper's ``amplitude_exponent`` and its name ``amplitude_law``, the
    coupled ``equation_of_motion``'s number, and ``closed_forms``: for each length law (schedule
    class) with an uncoupled closed form, the numbers of its exact and approximate
    (large-argument) equations.

    Behaviour: ``matrices(n)``, ``stiffness_law(n)``, ``stiffness(L, n)``,
    ``coefficients(n, schedule)``, ``axial_force_terms(n)``, ``shape(i, xi, derivative)``,
    ``displacement(f, L, xi)``, ``is_paper_model``, ``closed_form_obstacle``."""

    kind: ClassVar[str]
    parameters: ClassVar[dict]
    switches: ClassVar[tuple]
    options: ClassVar[dict]
    observed_xi: ClassVar[float]
    observed_place: ClassVar[str]
    observed_point: ClassVar[str]
    length_exponent: ClassVar[float]
    amplitude_exponent: ClassVar[float]
    amplitude_law: ClassVar[str]
    equation_of_motion: ClassVar[str]
    closed_forms: ClassVar[dict]

    @property
    def is_paper_model(self) -> bool:
        """True if every switch is off (the paper's equations as printed)."""

    @property
    def closed_form_obstacle(self) -> str:
        """Returns why the uncoupled closed forms of ``closed_forms`` do not hold for this system
        (its parameters add terms they lack), or "" if they may."""

    def matrices(self, n):
        """(A, B) of the Galerkin equations for ``n`` modes: dimensionless n × n arrays."""

    def stiffness_law(self, n):
        """(k, p): the bare stiffness diagonal is k / L^p; returns k (n,) and the power p."""

    def stiffness(self, L, n):
        """The diagonal of C at length ``L`` (m), in 1/s², shape (n,) + shape of L."""

    def coefficients(self, n, schedule):
        """The function t -> (K, G) of f̈ = K f + G ḟ: n × n arrays, K in 1/s², G in 1/s."""

    def axial_force_terms(self, n):
        """(E, j, K0) that the switches add to C (all zero in the paper's model); returns
        three arrays."""

    def shape(self, i, xi, derivative=0):
        """The i-th shape function at ξ = y/L, or its ``derivative``-th ξ-derivative:
        dimensionless."""

    def displacement(self, f, L, xi):
        """u(ξL, t) (m) from the modal coordinates ``f`` of shape (n, ...) at length ``L``."""


def _switch(name, value):
    """Return ``value`` as a bool, or raise unless it is True or False."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def _stiffness(system, L, n):
    k, p = system.stiffness_law(n)
    return np.multiply.outer(k, np.asarray(L, dtype=float) ** -float(p))


def _coefficients(system, n, schedule):
    """The function t -> (K, G) with f̈ = K f + G ḟ (Eq. 7 / Eq. 35): G = -2(L̇/L) A,
    K = -[(L̈/L) A - (L̇/L)² B + C(L)], C = diag(k / L^p) (Eq. 8c / Eq. 36c with uniform T) plus,
    with a switch on, the axial-force terms of ``system.axial_force_terms``."""
    A, B = system.matrices(n)
    k, p = system.stiffness_law(n)
    kinematics = schedule.relative_rates
    if system.is_paper_model:

        def coefficients(time):
            L, rate, accel = kinematics(time)
            return rate**2 * B - accel * A - np.diag(k / L**p), -2.0 * rate * A

        return coefficients
    E, j, K0 = system.axial_force_terms(n)
    A_accel = A - E

    def switched(time):
        L, rate, accel = kinematics(time)
        return (rate**2 * B - accel * A_accel - np.diag((k - accel * j) / L**p) - K0,
                -2.0 * rate * A)

    return switched


@lru_cache(maxsize=32)
def _tip_parts(beam, n):
    """(M/m) b bᵀ, (J/m) c cᵀ and (M/m) S with ``axial_inertia`` (else zeros), in m and m³, for
    ``Beam.tip_terms`` (b, c, S of ``beam_tip_terms``); cached, as the integrators ask at every
    evaluation."""
    b, c, S = beam_tip_terms(n)
    mass = beam.tip_mass / beam.m
    axial = mass * S if beam.axial_inertia else np.zeros((n, n))
    return mass * np.outer(b, b), beam.tip_inertia / beam.m * np.outer(c, c), axial


@dataclass(frozen=True)
class Beam:
    """A cantilevered beam of bending stiffness ``EI`` (N m²) and mass per length ``m`` (kg/m).

    ``axial_inertia=True`` keeps v of Eq. 1 in the kinetic energy (Eq. 3) at quadratic order: the
    axial force N(y) = -m L̈ (L - y) that accelerating the deployed beam needs (``axial_force``).

    A tip body of mass ``tip_mass`` (M, kg) and rotary inertia ``tip_inertia`` (J, kg m², about
    the tip) rides on the tip y = L(t) (``tip_terms``); the cantilever shapes of Eq. 6a stay the
    admissible functions of Eq. 5a. ``damping_ratio`` ζ ∈ [0, 1) damps each frozen mode at its
    instantaneous frequency (``damping``). All three 0: Eq. 7 as before, the same arithmetic.
    """

    EI: float
    m: float
    axial_inertia: bool = False
    tip_mass: float = 0.0
    tip_inertia: float = 0.0
    damping_ratio: float = 0.0

    kind: ClassVar[str] = "beam"

    parameters: ClassVar[dict] = {"EI": "N m²", "m": "kg/m"}
    """The numbers that define a beam, with their units."""

    switches: ClassVar[tuple] = ("axial_inertia",)

    options: ClassVar[dict] = {"tip_mass": "kg", "tip_inertia": "kg m²", "damping_ratio": ""}
    """The optional numbers, with their units ("" dimensionless): 0 in the paper's model."""

    observed_xi: ClassVar[float] = 1.0
    """Where ``Solution.deflection`` is taken: the tip, ξ = y/L = 1."""

    observed_place: ClassVar[str] = "tip"

    observed_point: ClassVar[str] = "tip deflection u(L, t)"

    length_exponent: ClassVar[float] = -0.5
    """e in u = L^e Σ f_i φ̂_i(ξ) (Eq. 5a): f_i is in m^(1 - e) = m^(3/2)."""

    amplitude_exponent: ClassVar[float] = 0.5
    """The paper's law for the tip amplitude, ∝ L^(1/2) (Eqs. 16b, 22b, 32)."""

    amplitude_law: ClassVar[str] = "L^(1/2)"

    equation_of_motion: ClassVar[str] = "7"

    closed_forms: ClassVar[dict] = {Uniform: ("15", "16b"), Exponential: ("21", "22b"),
                                    SquareLinear: ("31", "32")}
    """(exact uncoupled, approximate deflection) equation numbers by length law."""

    def __post_init__(self):
        object.__setattr__(self, "EI", validation.positive("EI", self.EI))
        object.__setattr__(self, "m", validation.positive("m", self.m))
        object.__setattr__(self, "axial_inertia", _switch("axial_inertia", self.axial_inertia))
        object.__setattr__(self, "tip_mass", validation.nonnegative("tip_mass", self.tip_mass))
        object.__setattr__(self, "tip_inertia",
                           validation.nonnegative("tip_inertia", self.tip_inertia))
        object.__setattr__(self, "damping_ratio",
                           validation.fraction("damping_ratio", self.damping_ratio))

    @property
    def is_paper_model(self):
        """True if every switch is off and there is neither tip body nor damping (Eq. 7 as
        printed)."""
        return not (self.axial_inertia or self.has_tip_body or self.damping_ratio)

    @property
    def closed_form_obstacle(self):
        """Returns why the paper's uncoupled closed forms do not hold for this beam ("" if they
        may): a tip body or damping adds terms to Eq. 7 that they lack."""
        kept = [name for name in ("tip_mass", "tip_inertia", "damping_ratio")
                if getattr(self, name)]
        if not kept:
            return ""
        return (f"the paper's closed forms have no {', '.join(kept)} (nonzero here); "
                f"use integrate")

    @property
    def has_tip_body(self):
        """True if the tip carries a mass or a rotary inertia."""
        return self.tip_mass > 0 or self.tip_inertia > 0

    def tip_terms(self, n, L):
        """(𝕄, Γ, H, W, H_N) that a tip body adds to Eq. 7 at length ``L`` (m), n × n each:

            (I + 𝕄) f̈ + (L̇/L)(2A - Γ) ḟ + [(L̈/L)(A - E - H - H_N) - (L̇/L)² (B - W) + Λ] f = 0

        (E of ``axial_force_terms``), with μ = M/(mL), κ = J/(mL³), P = b bᵀ, Q = c cᵀ (b, c, S
        of ``beam_tip_terms``): 𝕄 = μP + κQ, Γ = μP + 3κQ, H = μP/2 + 3κQ/2,
        W = 3μP/4 + 15κQ/4, and H_N = μS with ``axial_inertia`` (the body's axial force -M L̈
        acting on the whole beam), else zero. Derivation (SymPy,
        ``studies.tip_body.lagrange_residual``): the body's kinetic energy
        ½ M [d/dt u(L(t), t)]² + ½ J [d/dt u_y(L(t), t)]², u(L) = L^(-1/2) b·f and
        u_y(L) = L^(-3/2) c·f by Eqs. 5a, 6a, put into Lagrange's equations; Γ is not skew: the
        body's share of the inertia falls as L grows. Dimensionless."""
        P, Q, S = _tip_parts(self, n)
        P, Q = P / L, Q / L**3
        return P + Q, P + 3.0 * Q, P / 2.0 + 1.5 * Q, 0.75 * P + 3.75 * Q, S / L

    def damping(self, L, n):
        """The matrix D(L) that ``damping_ratio`` ζ adds to Eq. 7, D ḟ on its left (1/s, n × n):
        2ζ diag(ω_i), ω_i = √k_i / L² (Eq. 8c), without a tip body; with one, the modal damping
        of the frozen-length system, (I + 𝕄) V diag(2ζω_i) Vᵀ (I + 𝕄), where Λ V =
        (I + 𝕄) V diag(ω_i²), Vᵀ (I + 𝕄) V = I, so that each frozen mode i gains 2ζω_i times its
        velocity. Zero for ζ = 0."""
        zeta = self.damping_ratio
        if not self.has_tip_body:
            return np.diag(2.0 * zeta * np.sqrt(self.stiffness(L, n)))
        omega, V = self.frozen_modes(L, n)
        modal = (np.eye(n) + self.tip_terms(n, L)[0]) @ V
        return (modal * (2.0 * zeta * omega)) @ modal.T

    def frozen_modes(self, L, n):
        """(ω, V): the frequencies (rad/s, ascending, shape (n,)) and modal vectors (n × n,
        Vᵀ (I + 𝕄) V = I) of Eq. 7 at the frozen length ``L`` (m) with ``n`` shapes:
        Λ V = (I + 𝕄) V diag(ω²), 𝕄 of ``tip_terms`` (zero without a tip body)."""
        omega2, V = eigh(np.diag(self.stiffness(L, n)), np.eye(n) + self.tip_terms(n, L)[0])
        return np.sqrt(omega2), V

    def matrices(self, n):
        """(A, B) of Eqs. 8a, 8b: dimensionless n × n arrays."""
        return beam_matrices(n)

    def axial_force_terms(self, n):
        """(E, j, K0): the switches add K0 - (L̈/L)(E + diag(j) / L⁴) to C of Eq. 7. With
        ``axial_inertia``, E = ``beam_axial_matrix(n)`` (from m L̈ ∫v dy, v of Eq. 1); j = K0 = 0.
        The tip body's axial force is not among them (``tip_terms``' H_N). Units: E
        dimensionless, j in m⁴, K0 in 1/s²."""
        E = beam_axial_matrix(n) if self.axial_inertia else np.zeros((n, n))
        return E, np.zeros(n), np.zeros((n, n))

    def axial_force(self, L, xi, acceleration):
        """N(ξL) (N, tension > 0) for length ``L`` and L̈ = ``acceleration``: -(m L (1 - ξ) + M) L̈
        with ``axial_inertia`` (compression while the deployment accelerates; M = ``tip_mass``),
        else 0."""
        scale = -self.m * acceleration if self.axial_inertia else 0.0
        force = scale * np.asarray(L, dtype=float) * (1.0 - np.asarray(xi, dtype=float))
        if self.axial_inertia and self.tip_mass:
            force = force - self.tip_mass * acceleration
        return force

    def coefficients(self, n, schedule):
        """The function t -> (K, G) of f̈ = K f + G ḟ (Eq. 7) for ``n`` modes under ``schedule``:
        n × n arrays, K in 1/s², G in 1/s. With a tip body or damping, Eq. 7 with
        ``tip_terms`` and ``damping`` solved for f̈; without, the arithmetic of Eq. 7 as it was."""
        if not (self.has_tip_body or self.damping_ratio):
            return _coefficients(self, n, schedule)
        A, B = self.matrices(n)
        E, _, _ = self.axial_force_terms(n)
        k, p = self.stiffness_law(n)
        eye = np.eye(n)

        def coefficients(time):
            L, rate, accel = schedule.relative_rates(time)
            mass, Gamma, H, W, axial = self.tip_terms(n, L)
            stiffness = accel * (A - E - H - axial) - rate**2 * (B - W) + np.diag(k / L**p)
            velocity = rate * (2.0 * A - Gamma)
            if self.damping_ratio:
                velocity = velocity + self.damping(L, n)
            solved = np.linalg.solve(eye + mass, np.hstack([stiffness, velocity]))
            return -solved[:, :n], -solved[:, n:]

        return coefficients

    def stiffness_law(self, n):
        """(k, p) with the diagonal of C = Λ (Eq. 8c) equal to k / L^p: k_i = EI λ_i⁴ / m, p = 4
        (the switches leave this bare law unchanged); k in m⁴/s²."""
        return self.EI * cantilever_roots(n) ** 4 / self.m, 4

    def stiffness(self, L, n):
        """The diagonal of C = Λ (Eq. 8c), EI λ_i⁴ / (m L⁴), in 1/s², shape (n,) + shape
        of L."""
        return _stiffness(self, L, n)

    def shape(self, i, xi, derivative=0):
        """φ̂_i(ξ) of Eq. 6a or its ``derivative``-th ξ-derivative (``cantilever_shape``):
        dimensionless."""
        return cantilever_shape(i, xi, derivative)

    def displacement(self, f, L, xi):
        """u(ξL, t) (m) = L^(-1/2) Σ f_i φ̂_i(ξ) (Eqs. 5a, 6a), modal coordinates f of shape
        (n, ...) in m^(3/2)."""
        shapes = np.array([cantilever_shape(i, xi) for i in range(1, len(f) + 1)])
        return np.tensordot(shapes, f, axes=(0, 0)) / np.sqrt(L)


@dataclass(frozen=True)
class Tether:
    """A tether of mass per length ``rho`` (kg/m) holding a subsatellite of mass ``ms`` (kg) in an
    orbit of angular velocity ``Omega`` (rad/s), under the uniform tension T = 3 ms Ω² L.

    The switches take T(y) from the axial equilibrium of the subsatellite and the tether beyond y
    (``tension``): ``tether_weight`` adds the gravity-gradient weight of the tether,
    ρ 3Ω² (L² - y²)/2; ``axial_inertia`` the reeling acceleration, -(ms + ρ (L - y)) L̈. Eq. 36c is
    then evaluated with the non-uniform T(ξ) and its T' term.

    Eq. 33 is the equation of the motion out of the orbit plane (in the plane, the Coriolis load of
    the reeling and the tilt of the tether enter as well). ``orbit_stiffness`` keeps the
    gravity-gradient restoring force that Eq. 33 drops there: Hill's (Clohessy-Wiltshire)
    out-of-plane equation z̈ = -Ω² z puts -ρ Ω² u on each unit length, Ω² f_i in Eq. 35 (the
    shapes are orthonormal), so every frozen frequency becomes ω_i² + Ω².
    """

    ms: float
    rho: float
    Omega: float
    tether_weight: bool = False
    axial_inertia: bool = False
    orbit_stiffness: bool = False

    kind: ClassVar[str] = "tether"

    parameters: ClassVar[dict] = {"ms": "kg", "rho": "kg/m", "Omega": "rad/s"}
    """The numbers that define a tether, with their units."""

    switches: ClassVar[tuple] = ("tether_weight", "axial_inertia", "orbit_stiffness")

    options: ClassVar[dict] = {}
    """No optional numbers."""

    observed_xi: ClassVar[float] = 0.5
    """Where ``Solution.deflection`` is taken: the midpoint, ξ = y/L = 1/2."""

    observed_place: ClassVar[str] = "midpoint"

    observed_point: ClassVar[str] = "midpoint deflection u(L/2, t)"

    length_exponent: ClassVar[float] = 0.0
    """e in u = L^e Σ f_i φ_i(ξ) (Eq. 34a): f_i is in m."""

    amplitude_exponent: ClassVar[float] = -0.25
    """The paper's law for the midpoint amplitude, ∝ L^(-1/4) (Eq. 43)."""

    amplitude_law: ClassVar[str] = "L^(-1/4)"

    equation_of_motion: ClassVar[str] = "35"

    closed_forms: ClassVar[dict] = {Exponential: ("41", "43")}
    """(exact uncoupled, approximate deflection) equation numbers by length law."""

    def __post_init__(self):
        object.__setattr__(self, "ms", validation.positive("ms", self.ms))
        object.__setattr__(self, "rho", validation.positive("rho", self.rho))
        object.__setattr__(self, "Omega", validation.positive("Omega", self.Omega))
        for name in self.switches:
            object.__setattr__(self, name, _switch(name, getattr(self, name)))

    @property
    def is_paper_model(self):
        """True if every switch is off (Eq. 35 with the uniform T of Eq. 40a)."""
        return not (self.tether_weight or self.axial_inertia or self.orbit_stiffness)

    closed_form_obstacle: ClassVar[str] = ""
    """The closed forms of Eq. 41 may hold whatever the switches (they say where they do not)."""

    def matrices(self, n):
        """(A, B) of Eqs. 36a, 36b: dimensionless n × n arrays."""
        return tether_matrices(n)

    def tension(self, L, xi=0.0, acceleration=0.0):
        """T at y = ξL (N) for length ``L`` and L̈ = ``acceleration``: 3 ms Ω² L (before Eq. 40a),
        with the switches T = ms (3Ω²L - L̈) + ρ [3Ω² L² (1 - ξ²)/2 - L̈ L (1 - ξ)], the part of
        each switch kept (``tether_weight``: the ρ 3Ω² term; ``axial_inertia``: the L̈ terms)."""
        L, xi = np.asarray(L, dtype=float), np.asarray(xi, dtype=float)
        T = 3.0 * self.ms * self.Omega**2 * L + 0.0 * xi
        if self.tether_weight:
            T = T + 1.5 * self.rho * self.Omega**2 * L**2 * (1.0 - xi**2)
        if self.axial_inertia:
            T = T - acceleration * (self.ms + self.rho * L * (1.0 - xi))
        return T

    def axial_force_terms(self, n):
        """(E, j, K0): the switches add K0 - (L̈/L)(E + diag(j) / L) to C of Eq. 35, Eq. 36c with
        T(ξ) of ``tension``. ``axial_inertia``: E of ``tether_tension_matrices`` (T ∝ 1 - ξ) and
        j_i = (ms/ρ) i²π² (uniform -ms L̈); ``tether_weight``: K0 = (3Ω²/2) W (T ∝ 1 - ξ²);
        ``orbit_stiffness`` adds Ω² I to K0 (the out-of-plane gravity gradient, -ρ Ω² u).
        Units: E dimensionless, j in m, K0 in 1/s²."""
        E, W = tether_tension_matrices(n)
        zero = np.zeros((n, n))
        if self.axial_inertia:
            j = self.ms / self.rho * (np.arange(1, n + 1) * np.pi) ** 2
        else:
            E, j = zero, np.zeros(n)
        K0 = 1.5 * self.Omega**2 * W if self.tether_weight else zero
        if self.orbit_stiffness:
            K0 = K0 + self.Omega**2 * np.eye(n)
        return E, j, K0

    def coefficients(self, n, schedule):
        """The function t -> (K, G) of f̈ = K f + G ḟ (Eq. 35) for ``n`` modes under ``schedule``:
        n × n arrays, K in 1/s², G in 1/s."""
        return _coefficients(self, n, schedule)

    def stiffness_law(self, n):
        """(k, p) with the diagonal of C (Eq. 36c, T = 3 ms Ω² L) equal to k / L^p:
        k_i = 3 ms Ω² i²π² / ρ, p = 1 (the switches leave this bare law unchanged);
        k in m/s²."""
        return 3.0 * self.ms * self.Omega**2 * (np.arange(1, n + 1) * np.pi) ** 2 / self.rho, 1

    def stiffness(self, L, n):
        """The diagonal of C (Eq. 36c with uniform T), T i²π² / (ρ L²), in 1/s², shape
        (n,) + shape of L."""
        return _stiffness(self, L, n)

    def shape(self, i, xi, derivative=0):
        """φ_i(ξ) = √2 sin(iπξ) of Eq. 34b or its ``derivative``-th ξ-derivative
        (``string_shape``): dimensionless."""
        return string_shape(i, xi, derivative)

    def displacement(self, f, L, xi):
        """u(ξL, t) (m) = Σ f_i √2 sin(iπξ) (Eqs. 34a, 34b), modal coordinates f of shape (n, ...)
        in m."""
        shapes = np.array([string_shape(i, xi) for i in range(1, len(f) + 1)])
        return np.tensordot(shapes, f, axes=(0, 0))

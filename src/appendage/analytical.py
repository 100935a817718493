"""The uncoupled closed forms of the paper: exact (Bessel functions, by scipy.special or mpmath)
and asymptotic (large-argument), with their constants fitted to the case's initial conditions;
``closed_form(case)`` says which the case has, or why it has none.

Neglecting the coupling (off-diagonal A, B), each modal coordinate obeys a scalar ODE whose exact
solution is a Bessel form f_i = P(t) [C_1 J_ν(z_i) + C_2 Y_ν(z_i)] with z_i = κ_i w(t):

=========================  ==========  ===============  ====================  =====================
case                       P(t)        w(t)             κ_i                   ν_i
=========================  ==========  ===============  ====================  =====================
uniform beam (Eq. 15)      L^(1/2)     1 / L            β_i (Eq. 15)          (1 + 4 B_ii)^(1/2) / 2
exponential beam (Eq. 21)  1           (L_i / L)²       β_ie (Eq. 20)         B_ii^(1/2) / 2
exponential tether (41)    τ           (L_o / L)^(1/2)  λ_i (Eq. 40b)         (1 + 4 h_i)^(1/2)
=========================  ==========  ===============  ====================  =====================

(Eq. 21b prints ν_i = B_ii / 4: the order solves ν² = B_ii / 4.) J_ν, Y_ν is used in place of the
paper's J_ν, J_(-ν), which are dependent for integer ν. The asymptotic forms (Eqs. 16, 22, 42) are
the large-argument limit f_i = D_i P z^(-1/2) cos(z + Ψ_i); the square-linear case has no Bessel
form: its uncoupled equation (Eq. 30) has constant coefficients in s = ln L², and Eq. 31,
f_i = L A_i cos(2 (D_ii - 1/4)^(1/2) ln L + Ψ_i), is exact for both forms.

The systems' switches add the diagonals of their axial-force terms (``system.axial_force_terms``;
E = ``beam_axial_matrix`` or the E of ``tether_tension_matrices``, E_ii = i²π²/2 for the tether):

- ``Beam(axial_inertia=True)``: uniform beam unchanged (L̈ = 0); exponential beam: the same Bessel
  form with ν_i = (B_ii + E_ii)^(1/2) / 2; square-linear beam: Eq. 31 with D_ii + E_ii / 4.
- ``Tether(axial_inertia=True)``, exponential law: L̈ = c² L keeps T(ξ) = ms (3Ω² - c²) L
  - ρ c² L² (1 - ξ), so Eq. 41 holds with λ_i of Eq. 40b for 3Ω² - c² in place of 3Ω² and
  h_i + E_ii = 5 i²π²/6 in place of h_i (the off-diagonal E couples at order c², as A and B do).
- ``Tether(tether_weight=True)``: its weight adds the L-independent stiffness (3Ω²/2) W_ii to
  Eq. 40a, a constant like the (L̇/L)² B_ii = c² B_ii already there, so Eq. 41 keeps its form
  with the order ν_i² = 1 + 4h_i - 6 (Ω/c)² W_ii (W_ii = 2i²π²/3 - 1/2). That order is
  imaginary for Table 2 (ν_1² = -387): no closed form (ValueError). It is real only for
  c² > 6Ω² W_ii / (1 + 4h_i) (→ 3Ω² for high modes), a retrieval so fast that its own inertia,
  ms c² L, would slacken the tether (``axial_inertia``).
- ``Tether(orbit_stiffness=True)``: the out-of-plane gravity gradient adds Ω² to K0_ii, so
  ν_i² = 1 + 4h_i - 4 (Ω/c)²: imaginary for Table 2 too (ν_1² ≈ -30), no closed form.
"""

import warnings
from dataclasses import dataclass, field

import mpmath
import numpy as np
from scipy.special import jv, jvp, yv, yvp

from .asymptotics import (
    ASYMPTOTIC_TOLERANCE,
    AsymptoticValidityWarning,
    dlmf_bound,
    large_argument_error,
    threshold_argument,
)
from .cases import Solution
from .progress import count_bar

FORMS = ("bessel", "asymptotic")

LIBRARIES = ("mpmath", "scipy")
"""How ``uncoupled`` evaluates J_ν, Y_ν."""


@dataclass(frozen=True)
class _BesselForm:
    """f_i(t) = P(t) Z_ν(κ w(t)) for each mode: orders ν (n,), scales κ (n,), and callables of t
    giving P, Ṗ, w, ẇ."""

    nu: np.ndarray
    kappa: np.ndarray
    P: object
    Pdot: object
    w: object
    wdot: object


def _uniform_beam(case, n):
    """Eq. 15: f_i = τ^(1/2) Z_ν(β_i/τ), τ = L, β_i = (EI λ_i⁴ / m V²)^(1/2),
    ν = (1 + 4B_ii)^(1/2) / 2; ``axial_inertia`` changes nothing, L̈ = 0."""
    _, B = case.system.matrices(n)
    k, _ = case.system.stiffness_law(n)
    s = case.schedule
    L = s.length
    return _BesselForm(nu=_order(1.0 + 4.0 * np.diag(B), "1 + 4 B_ii") / 2.0,
                       kappa=np.sqrt(k) / abs(s.V),
                       P=lambda t: np.sqrt(L(t)), Pdot=lambda t: s.V / (2.0 * np.sqrt(L(t))),
                       w=lambda t: 1.0 / L(t), wdot=lambda t: -s.V / L(t) ** 2)


def _exponential_beam(case, n):
    """Eq. 21: f_i = Z_ν(β_ie τ_e), τ_e = (L_i/L)², β_ie = (EI λ_i⁴ / 4 b² m L_i⁴)^(1/2) (Eq. 20),
    ν = (B_ii + E_ii)^(1/2) / 2 with E = 0 (the paper) or, with ``axial_inertia``, the axial
    matrix (L̈/L = b² turns -b² A into -b² (A - E) in Eq. 7)."""
    _, B = case.system.matrices(n)
    E, _, _ = case.system.axial_force_terms(n)
    k, _ = case.system.stiffness_law(n)
    s = case.schedule
    b, L0 = s.rate_constant, s.L0
    tau = lambda t: (L0 / s.length(t)) ** 2  # noqa: E731
    return _BesselForm(nu=_order(np.diag(B) + np.diag(E), "B_ii + E_ii") / 2.0,
                       kappa=np.sqrt(k) / (2.0 * abs(b) * L0**2),
                       P=lambda t: np.ones_like(np.asarray(t, dtype=float)),
                       Pdot=lambda t: np.zeros_like(np.asarray(t, dtype=float)),
                       w=tau, wdot=lambda t: -2.0 * b * tau(t))


def _exponential_tether(case, n):
    """Eq. 41: f_i = τ Z_ν(λ_i τ), τ = (L_o/L)^(1/2) (Eq. 38), λ_i = (2/c) iπΩ (3 ms / ρ L_o)^(1/2)
    (Eq. 40b), ν = (1 + 4 h_i)^(1/2) with h_i = B_ii - A_ii = i²π²/3; with ``axial_inertia``
    (L̈/L = c²), 3 ms Ω² - ms c² in λ_i and h_i + E_ii; with ``tether_weight`` or
    ``orbit_stiffness``, ν² less (4/c²) K0_ii (K0 of ``axial_force_terms``: (3Ω²/2) W_ii, Ω²; see
    the module docstring)."""
    A, B = case.system.matrices(n)
    E, j, K0 = case.system.axial_force_terms(n)
    s = case.schedule
    c, L0 = -s.rate_constant, s.L0
    order = 1.0 + 4.0 * (np.diag(B) - np.diag(A) + np.diag(E)) - 4.0 / c**2 * np.diag(K0)
    if np.any(order <= 0):
        bad = int(np.argmax(order <= 0))
        on = " and ".join(f"{name}=True" for name in ("tether_weight", "orbit_stiffness")
                          if getattr(case.system, name))
        raise ValueError(f"{on} leaves no closed form here: the length-independent stiffness "
                         f"K0_ii (tether weight (3 Omega^2 / 2) W_ii, orbit stiffness Omega^2) "
                         f"makes the Bessel order of Eq. 40a nu_{bad + 1}^2 = {order[bad]:.4g} "
                         f"< 0 (real only for a retrieval rate c^2 > 4 K0_ii / (1 + 4 h_i)); "
                         f"use integrate")
    k = case.system.stiffness_law(n)[0] - c**2 * j
    if np.any(k <= 0):
        raise ValueError(f"axial_inertia with c = {c:g} 1/s leaves no tension: the uniform part "
                         f"ms (3 Omega^2 - c^2) L of T must be > 0 (c^2 < 3 Omega^2)")
    tau = lambda t: np.sqrt(L0 / s.length(t))  # noqa: E731
    return _BesselForm(nu=_order(order, "1 + 4 h_i"),
                       kappa=2.0 * np.sqrt(k / L0) / abs(c),
                       P=tau, Pdot=lambda t: c / 2.0 * tau(t),
                       w=tau, wdot=lambda t: c / 2.0 * tau(t))


def _order(square, what):
    """The square root of ``square`` (the Bessel order, or twice it), which must be real."""
    if np.any(square <= 0):
        raise ValueError(f"{what} must be > 0 for a real Bessel order; got {square.min():g}")
    return np.sqrt(square)


@dataclass(frozen=True)
class _SquareForm:
    """Eq. 31: f_i = L A_i cos(2 ω_i ln L + Ψ_i), ω_i = (D_ii - 1/4)^(1/2) (n,)."""

    omega: np.ndarray


def _square_linear_beam(case, n):
    """Eq. 31's ω_i = (D_ii - 1/4)^(1/2), D_ii = (EI/mc²) λ_i⁴ - B_ii/4, plus E_ii/4 with
    ``axial_inertia`` (as in ``square_exact``)."""
    _, B = case.system.matrices(n)
    E, _, _ = case.system.axial_force_terms(n)
    k, _ = case.system.stiffness_law(n)
    D = k / case.schedule.c**2 - np.diag(B) / 4.0 + np.diag(E) / 4.0
    if np.any(D <= 0.25):
        raise ValueError(f"Eq. 31 oscillates only if D_ii > 1/4; got D_ii = {D.min():g}")
    return _SquareForm(np.sqrt(D - 0.25))


_FORMS = {"15": _uniform_beam, "21": _exponential_beam, "31": _square_linear_beam,
          "41": _exponential_tether}
"""The constants of each exact uncoupled form, by the paper's equation number (the systems'
``closed_forms`` say which equation a case has)."""


@dataclass(frozen=True)
class ClosedForm:
    """The uncoupled closed form of a case, as ``closed_form`` finds it: ``available``; the paper's
    equation numbers of the ``exact`` uncoupled solution and of the ``approximate`` deflection
    (Eqs. 15 and 16b, 21 and 22b, 31 and 32, 41 and 43); ``bessel``, True if the exact form is a
    Bessel form (Eqs. 15, 21, 41), False for the square-linear Eq. 31, which is elementary and
    exact, so that it is both forms at once; and ``reason``, why there is none (empty if
    available)."""

    case: object = field(repr=False)
    available: bool
    exact: str | None = None
    approximate: str | None = None
    bessel: bool = False
    reason: str = ""

    @property
    def forms(self):
        """The ``form`` values ``solve`` and ``uncoupled`` accept for the case: returns
        ("bessel", "asymptotic"), or () if there is no closed form."""
        return FORMS if self.available else ()

    def solve(self, t, form="bessel", library="scipy", progress=False):
        """``uncoupled(case, t, form, library, progress)``: returns its ``Solution``; a ValueError
        with ``reason`` if the case has no closed form."""
        if not self.available:
            raise ValueError(self.reason)
        return uncoupled(self.case, t, form=form, library=library, progress=progress)


def _constants(case):
    """(equation numbers, constants of the exact form) of ``case``, or a ValueError saying why it
    has none."""
    if case.system.closed_form_obstacle:
        raise ValueError(case.system.closed_form_obstacle)
    equations = case.system.closed_forms.get(type(case.schedule))
    if equations is None:
        laws = " or ".join(law.law for law in case.system.closed_forms)
        raise ValueError(f"the paper gives no closed form for a {case.schedule.law} "
                         f"{case.system.kind} (for a {case.system.kind}, only under the {laws} "
                         f"law); use integrate")
    if equations[0] not in _FORMS:
        raise ValueError(f"{case.system!r} declares Eq. {equations[0]}, which this module does "
                         f"not implement (it has Eqs. {', '.join(_FORMS)}); use integrate")
    return equations, _FORMS[equations[0]](case, case.n)


def closed_form(case):
    """The uncoupled closed form ``case`` has: returns a ``ClosedForm`` with the paper's equation
    numbers of its exact and approximate forms and ``solve(t, form)``, or, with ``available``
    False, the ``reason`` there is none (no closed form for the case's system and length law, or
    one the case's switches or parameters rule out)."""
    try:
        (exact, approximate), constants = _constants(case)
    except ValueError as error:
        return ClosedForm(case, False, reason=str(error))
    return ClosedForm(case, True, exact, approximate, bessel=isinstance(constants, _BesselForm))


def _bessel_form(case):
    """The ``_BesselForm`` of ``case``, or a ValueError if it has none."""
    (exact, _), constants = _constants(case)
    if not isinstance(constants, _BesselForm):
        raise ValueError(f"the {case.schedule.law} law has no Bessel form: its uncoupled "
                         f"Eq. {exact} is elementary and exact")
    return constants


def _bessel_values(form, i, z, library, advance=None):
    """Z = (J_ν(z), Y_ν(z)) and dZ/dz, shape (2, len(z)) each, by ``library``: mpmath (the exact
    evaluation the book reports) or scipy.special's jv, yv (agree with mpmath at 40 digits to
    1e-12 of the envelope √(J² + Y²) over every order and argument of the paper's cases:
    tests/test_bessel_library.py).

    dZ/dz = Z_(ν-1) - (ν/z) Z_ν (DLMF 10.6.2) costs two evaluations where mpmath's
    ``derivative=1`` costs three. ``advance(1)``, if given, is called after each point by mpmath.
    """
    z = np.asarray(z, dtype=float)
    if library == "scipy":
        values = np.array([jv(form.nu[i], z), yv(form.nu[i], z)])
        lower = np.array([jv(form.nu[i] - 1, z), yv(form.nu[i] - 1, z)])
    else:
        nu = mpmath.mpf(form.nu[i])
        values, lower = np.empty((2, len(z))), np.empty((2, len(z)))
        for k, x in enumerate(z):
            for row, bessel in enumerate((mpmath.besselj, mpmath.bessely)):
                values[row, k] = float(bessel(nu, x))
                lower[row, k] = float(bessel(nu - 1, x))
            if advance is not None:
                advance(1)
    return values, lower - form.nu[i] / z * values


def _bessel(case, t, form, library, advance=None):
    """Exact uncoupled solution: C_1, C_2 of each mode from f_i(0), ḟ_i(0); ``advance`` as in
    ``_bessel_values``."""
    f, fdot = np.empty((case.n, len(t))), np.empty((case.n, len(t)))
    P, Pdot, w, wdot = form.P(t), form.Pdot(t), form.w(t), form.wdot(t)
    P0, Pdot0, w0, wdot0 = (float(g(np.array([0.0]))[0]) for g in
                            (form.P, form.Pdot, form.w, form.wdot))
    for i in range(case.n):
        kappa = form.kappa[i]
        Z0, dZ0 = _bessel_values(form, i, [kappa * w0], library)
        # f = P Z, ḟ = Ṗ Z + P κ ẇ Z'
        system = np.array([P0 * Z0[:, 0], Pdot0 * Z0[:, 0] + P0 * kappa * wdot0 * dZ0[:, 0]])
        C = np.linalg.solve(system, [case.f0[i], case.fdot0[i]])
        Z, dZ = _bessel_values(form, i, kappa * w, library, advance)
        f[i] = P * (C @ Z)
        fdot[i] = Pdot * (C @ Z) + P * kappa * wdot * (C @ dZ)
    return f, fdot


def _cosine(case, t, amplitude, phase):
    """f_i = D_i Q(t) cos(θ_i(t) + Ψ_i), with D_i, Ψ_i fitted to f_i(0), ḟ_i(0).

    ``amplitude(t)`` gives (Q, Q̇) and ``phase(t)`` gives (θ, θ̇), shape (n, len(t)) each.
    """
    (Q, Qdot), (theta, thetadot) = amplitude(t), phase(t)
    (Q0, Qdot0), (theta0, thetadot0) = amplitude(np.array([0.0])), phase(np.array([0.0]))
    Q0, Qdot0, theta0, thetadot0 = (a[:, 0] for a in (Q0, Qdot0, theta0, thetadot0))
    # With X = D cos(θ0 + Ψ), Y = D sin(θ0 + Ψ): f(0) = Q0 X, ḟ(0) = Q̇0 X - Q0 θ̇0 Y.
    X = case.f0 / Q0
    Y = (Qdot0 * X - case.fdot0) / (Q0 * thetadot0)
    cos, sin = np.cos(theta - theta0[:, None]), np.sin(theta - theta0[:, None])
    g, gdot = X[:, None] * cos - Y[:, None] * sin, -(X[:, None] * sin + Y[:, None] * cos)
    return Q * g, Qdot * g + Q * thetadot * gdot


def _asymptotic(case, t, form):
    """Eqs. 16a, 22a, 42: the large-argument limit f_i = D_i P z^(-1/2) cos(z + Ψ_i)."""
    def amplitude(times):
        P, Pdot = form.P(times), form.Pdot(times)
        z, zdot = np.outer(form.kappa, form.w(times)), np.outer(form.kappa, form.wdot(times))
        return P / np.sqrt(z), Pdot / np.sqrt(z) - 0.5 * P * zdot / z**1.5

    def phase(times):
        return np.outer(form.kappa, form.w(times)), np.outer(form.kappa, form.wdot(times))

    return _cosine(case, t, amplitude, phase)


def _square(case, t, form):
    """Eq. 31: f_i = L A_i cos(2 (D_ii - 1/4)^(1/2) ln L + Ψ_is), ω_i of ``form``
    (``_square_linear_beam``)."""
    s = case.schedule

    def amplitude(times):
        L = s.length(times)
        return np.tile(L, (case.n, 1)), np.tile(s.rate(times), (case.n, 1))

    def phase(times):
        L = s.length(times)
        return 2.0 * np.outer(form.omega, np.log(L)), 2.0 * np.outer(form.omega, s.rate(times) / L)

    return _cosine(case, t, amplitude, phase)


def bessel_arguments(case, t):
    """(ν, z): the orders ν_i (n,) and arguments z_i(t) (n, len(t)) of the Bessel functions in the
    uncoupled closed form of ``case`` (β_i/L in Eq. 15, β_ie τ_e in Eq. 21, λ_i τ in Eq. 41).
    The asymptotic forms are accurate where z_i ≫ max(1, ν_i²). Both are dimensionless arrays."""
    form = _bessel_form(case)
    return form.nu.copy(), np.outer(form.kappa, form.w(case.times(t)))


def osculating_constants(case, solution, mode=1):
    """The uncoupled Bessel solution of ``mode`` (Eqs. 15, 21, 41) through the state of
    ``solution`` at each of its times: with f = C_1 y_1 + C_2 y_2 and ḟ likewise (y = P Z_ν(z)),
    K = C_1 - i C_2. Returns (phase offset arg K/K(0), unwrapped, in rad; amplitude ratio
    |K/K(0)|). Both are constant on the uncoupled solution itself; on the coupled one their drift
    is what the neglected coupling accumulates in that mode."""
    form = _bessel_form(case)
    i, t = mode - 1, solution.t
    nu, P, Pdot = form.nu[i], form.P(t), form.Pdot(t)
    z, dz = form.kappa[i] * form.w(t), form.kappa[i] * form.wdot(t)
    y1, y2 = P * jv(nu, z), P * yv(nu, z)
    d1 = Pdot * jv(nu, z) + P * jvp(nu, z) * dz
    d2 = Pdot * yv(nu, z) + P * yvp(nu, z) * dz
    f, fdot = solution.f[i], solution.fdot[i]
    wronskian = y1 * d2 - y2 * d1
    K = (f * d2 - fdot * y2) / wronskian - 1j * (fdot * y1 - f * d1) / wronskian
    return np.unwrap(np.angle(K / K[0])), np.abs(K / K[0])


def uncoupled(case, t, form="bessel", library="scipy", progress=False):
    """The paper's uncoupled solution of ``case`` at times ``t``.

    ``form="bessel"``: the exact solution of the uncoupled ODE (Eqs. 15, 21, 41 with J_ν, Y_ν;
    Eq. 31 for the square-linear case). ``form="asymptotic"``: the large-argument forms
    (Eqs. 16, 22, 42; Eq. 31 again for the square-linear case), with one
    ``AsymptoticValidityWarning`` naming each mode whose Bessel argument z falls during the run
    below ``asymptotics.threshold_argument``, where the form errs by more than 10 %, saying when
    and by how much. With a system's switches on, the orders the module docstring derives;
    ``Tether(tether_weight=True)`` or ``Tether(orbit_stiffness=True)`` has a closed form only for
    a very fast retrieval. A case
    without a closed form is a ValueError with ``closed_form(case).reason``.

    ``library``: how the Bessel functions are evaluated: "scipy" (scipy.special, the default:
    2,001 points in milliseconds, within 1e-12 of the envelope of mpmath's values on the paper's
    cases, tests/test_bessel_library.py) or "mpmath" (exact, about 1 ms a point; the book's pages
    pass it where they measure the asymptotic forms against the exact values). ``progress``: with
    mpmath, a progress bar counting the points, on stderr if it is a terminal (never in a
    notebook).

    Returns a ``Solution`` (modal coordinates in m^(3/2) for a beam, m for a tether; deflection in
    m; the integrator's diagnostics None).
    """
    if form not in FORMS:
        raise ValueError(f"form must be one of {', '.join(map(repr, FORMS))}; got {form!r}")
    if library not in LIBRARIES:
        raise ValueError(f"library must be one of {', '.join(map(repr, LIBRARIES))}; "
                         f"got {library!r}")
    t = case.times(t)
    _, constants = _constants(case)
    if isinstance(constants, _SquareForm):
        f, fdot = _square(case, t, constants)
    elif form == "bessel":
        bar = progress and library == "mpmath"
        with count_bar(bar, case.n * (len(t) + 1), "Bessel functions (mpmath)") as advance:
            f, fdot = _bessel(case, t, constants, library, advance if bar else None)
    else:
        f, fdot = _asymptotic(case, t, constants)
        invalid = _invalid_modes(case, t, constants, f)
        if invalid:
            warnings.warn(f"the large-argument (asymptotic) form errs by more than "
                          f"{100 * ASYMPTOTIC_TOLERANCE:g} % below z*: "
                          + "; ".join(invalid.values()) + ". Use form='bessel'.",
                          AsymptoticValidityWarning, stacklevel=2)
    return Solution.of(case, t, f, fdot)


def asymptotic_validity(case, t):
    """Where the large-argument (asymptotic) form of ``case`` fails over the times ``t`` (s): a
    dict {mode number: sentence} for each started mode whose Bessel argument falls below
    ``asymptotics.threshold_argument`` (where the form errs by more than 10 % of the envelope),
    saying when and by how much; empty if none does, or if the case has no Bessel form (the
    square-linear Eq. 31 is exact). The sentences of ``AsymptoticValidityWarning``."""
    if not closed_form(case).bessel:
        return {}
    t = case.times(t)
    form = _bessel_form(case)
    return _invalid_modes(case, t, form, _asymptotic(case, t, form)[0])


def _percent_bound(bound):
    """A bound as a percentage, or "above 1000 %" where it says nothing more."""
    return f"{100 * bound:.3g} %" if bound <= 10 else "above 1000 %"


def _invalid_modes(case, t, form, asymptotic):
    """The sentences of ``asymptotic_validity`` for the asymptotic solution f = ``asymptotic``:
    where (ε of asymptotics.py, exact, and its DLMF 10.17.14 bound) and what that did to this
    run (asymptotic - exact Bessel solution, by scipy.special, relative to the mode's peak)."""
    z = np.outer(form.kappa, form.w(t))
    worst = z.argmin(axis=1)
    z_min = z[np.arange(case.n), worst]
    invalid = np.flatnonzero((large_argument_error(form.nu, z_min) > ASYMPTOTIC_TOLERANCE)
                             & case.started)   # a mode at rest stays at rest: no error
    if invalid.size == 0:
        return {}
    exact, _ = _bessel(case, t, form, "scipy")
    length = case.schedule.length(t)
    sentences = {}
    for i in invalid:
        nu, k = form.nu[i], worst[i]
        z_star = threshold_argument(nu)
        below = np.flatnonzero(z[i] < z_star)
        first, last = below[0], below[-1]
        run = np.abs(asymptotic[i] - exact[i]).max() / max(np.abs(exact[i]).max(), 1e-300)
        sentences[int(i) + 1] = (
            f"mode {i + 1} (order nu = {nu:.4g}): z < z* = {z_star:.3g} for t in "
            f"[{t[first]:.4g}, {t[last]:.4g}] s (L from {length[first]:.4g} to "
            f"{length[last]:.4g} m); at its smallest, z = {z_min[i]:.3g} (t = {t[k]:.4g} s), the "
            f"large-argument form is off by {100 * large_argument_error(nu, z_min[i]):.3g} % of "
            f"the envelope (DLMF 10.17.14 bound {_percent_bound(dlmf_bound(nu, z_min[i]))}); over "
            f"this run the asymptotic solution differs from the exact Bessel one by up to "
            f"{100 * run:.3g} % of this mode's peak")
    return sentences

"""The loads at the root of a deploying beam, its bending moment and shear over time, two ways:
from the curvature of the Galerkin deflection (Eq. 5a) and by force summation of the inertia
loads beyond the root.

Conventions (N m, N): M_root = EI u_yy(0, t) and V_root = -EI u_yyy(0, t): a transverse load P at
the tip (in +x, the direction of u) gives V_root = P and M_root = P L. Force summation replaces
the curvature by the equilibrium of everything beyond the root under its d'Alembert loads: the
beam's -m D²u (D = ∂_t + L̇ ∂_y, the material points moving axially at L̇, Eq. 2) and the tip
body's -M d²u(L(t), t)/dt² and -J d²u_y(L(t), t)/dt²,

    V_root = -[∫_0^L m D²u dy + M ü_L],
    M_root = -[∫_0^L y m D²u dy + L M ü_L + J θ̈_L] + L̈ [∫_0^L m u dy + M u_L],

the last term only with ``axial_inertia`` (the axial force N = -(m (L - y) + M) L̈ acting through
the deflection). Both ways follow from the beam equation m D²u = -EI u'''' + (N u')' with the tip
conditions EI u''' - N u' = M ü_L, EI u'' = -J θ̈_L, integrated over [0, L] (weighted by y for
the moment). The Galerkin u misses the natural conditions at the tip, so its curvature converges
slowly in n; the integrals of the accelerations converge fast.

With ``damping_ratio`` the summation also carries the damping's share of the section loads (the
damping is taken as internal), the curvature only the elastic share."""

import numpy as np

from .matrices import beam_load_integrals, beam_tip_terms
from .shapes import cantilever_shape

WAYS = ("summation", "curvature")
"""How ``root_loads`` computes them."""


def accelerations(case, t, f, fdot):
    """f̈ at the times ``t`` from Eq. 7 with the case's coefficients: shape of ``f`` (n, len(t))."""
    coefficients = case.system.coefficients(len(f), case.schedule)
    out = np.empty_like(f)
    for k, time in enumerate(t):
        K, G = coefficients(time)
        out[:, k] = K @ f[:, k] + G @ fdot[:, k]
    return out


def root_loads(case, t, f, fdot, way="summation"):
    """(M_root, V_root) in N m and N at the times ``t`` (s) of the modal coordinates ``f``, ``fdot``
    (shape (n, len(t))) of a beam ``case``, computed ``way`` = "summation" (force summation, f̈
    from Eq. 7) or "curvature" (EI u_yy, -EI u_yyy at the root): arrays of shape (len(t),). See
    the module docstring for the conventions."""
    if way not in WAYS:
        raise ValueError(f"way must be one of {', '.join(WAYS)}; got {way!r}")
    L = case.schedule.length(t)
    if way == "curvature":
        return curvature_loads(case.system, L, f)
    return summed_loads(case.system, L, case.schedule.rate(t) / L,
                        case.schedule.acceleration(t) / L, f, fdot,
                        accelerations(case, t, f, fdot))


def curvature_loads(beam, L, f):
    """(EI u_yy, -EI u_yyy) at the root (N m, N) of ``beam`` at length ``L`` (m) with modal
    coordinates ``f`` (shape (n, ...)), from the second and third derivatives of Eq. 5a."""
    n = len(f)
    ends = np.array([[cantilever_shape(i, 0.0, d) for i in range(1, n + 1)] for d in (2, 3)])
    moment, third = np.tensordot(ends, f, axes=(1, 0))
    return beam.EI * moment / L**2.5, -beam.EI * third / L**3.5


def summed_loads(beam, L, rate, accel, f, fdot, fddot):
    """(M_root, V_root) (N m, N) of ``beam`` by force summation (module docstring) at length ``L``
    (m), L̇/L = ``rate`` (1/s), L̈/L = ``accel`` (1/s²), from f, ḟ, f̈ of shape (n, ...)."""
    n = len(f)
    loads = beam_load_integrals(n)
    b, c, _ = beam_tip_terms(n)
    convective = 2.0 * rate * fdot + accel * f
    inertia = [loads[w, 0] @ fddot + loads[w, 1] @ convective + rate**2 * (loads[w, 2] @ f)
               for w in (0, 1)]
    tip = b @ (fddot - rate * fdot - 0.5 * accel * f + 0.75 * rate**2 * f) / np.sqrt(L)
    turn = c @ (fddot - 3.0 * rate * fdot - 1.5 * accel * f + 3.75 * rate**2 * f) / L**1.5
    shear = -(beam.m * np.sqrt(L) * inertia[0] + beam.tip_mass * tip)
    moment = -(beam.m * L**1.5 * inertia[1] + L * beam.tip_mass * tip + beam.tip_inertia * turn)
    if beam.axial_inertia:
        moment = moment + accel * L * (beam.m * np.sqrt(L) * (loads[0, 0] @ f)
                                       + beam.tip_mass * (b @ f) / np.sqrt(L))
    return moment, shear

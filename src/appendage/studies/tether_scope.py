"""The tether's scope: what the tether equation (Eq. 33, discretised as Eqs. 34-36) describes and
what it leaves out, in the orbit plane and out of it (the page "Tether retrieval", its section
on the model's scope).

Eq. 33 is a string under tension with no force from the orbit. In Hill's (Clohessy-Wiltshire)
frame, x up the local vertical, y along the track, z out of the orbit plane,
ẍ - 2Ωẏ - 3Ω²x = a_x, ÿ + 2Ωẋ = a_y, z̈ + Ω²z = a_z. Out of the plane no Coriolis force acts and
the tether stays on the local vertical, so Eq. 33 is that motion with one term dropped: the
gravity gradient -ρΩ²u on each unit length (``Tether(orbit_stiffness=True)`` keeps it, every
frozen ω_i² gaining Ω²). In the plane the reeling meets the Coriolis force, and three effects
follow, for the paper's mass model (the subsatellite's: T = 3 m_s Ω² L is the tension of a tether
whose own mass the tension and the libration neglect):

- the libration of the subsatellite at angle θ from the local vertical, from the along-track
  Hill equation at x = L cos θ, y = L sin θ: θ̈ + 2(L̇/L)(θ̇ + Ω) + 3Ω² sin θ cos θ = 0. With the
  tether's mass as a rigid rod (I = m_s L² + ρL³/3, the reeled mass leaving at the deployer with
  no angular momentum) the 2 L̇/L becomes İ/I = (L̇/L)(2 + μ)/(1 + μ/3), μ = ρL/m_s.
  ``libration`` integrates it (DOP853);
- its equilibrium, a tilt sin 2θ_e = -(2/3)(İ/I)/Ω, ½ asin(4c/3Ω) for the paper's model under
  L = L_o e^(-ct) (``tilt``), which lowers the tension at the subsatellite,
  T = m_s L [3Ω² cos² θ_e - L̈/L], by sin² θ_e beside the reeling term c²/3Ω²
  (``tension_changes``);
- the libration about it is negatively damped, θ̈ - 2cθ̇ + 3Ω² cos 2θ_e δθ = 0 linearised: its
  amplitude grows as e^(ct) = L_o/L (``libration_growth`` measures it);
- on the tilted chord the tether's own elements feel the Coriolis load 2ρΩcL less the
  gravity gradient's transverse part 3ρΩ² y sin θ_e cos θ_e = 2ρΩc y, a load 2ρΩcL(1 - y/L)
  that bows the midpoint by ρcL²/(24 m_s Ω) under T = 3 m_s Ω² L (``coriolis_bow``).

``orbit_stiffness_effect`` measures what the out-of-plane term does to the paper's retrieval;
``scope_table`` and ``libration_figure`` present the in-plane numbers.
"""

from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np
from scipy.integrate import solve_ivp

from .. import validation
from ..cases import Solution
from ..display import markdown_table
from ..envelopes import modal_frequency
from ..figures import CYCLE, DPI, STYLE, percent
from ..numerical import integrate
from ..schedules import Exponential
from ..systems import Tether
from .switches import largest_difference, split, with_switches


def _check(case):
    if not (isinstance(case.system, Tether) and isinstance(case.schedule, Exponential)):
        raise ValueError("case must be a Tether under an exponential length law (Eq. 37), got "
                         f"{case.system!r} under {case.schedule!r}")


def _inertia_rate(case, L, tether_mass):
    """İ/I divided by L̇/L: 2 for the subsatellite alone, (2 + μ)/(1 + μ/3) with the tether."""
    if not tether_mass:
        return 2.0 + 0.0 * np.asarray(L, dtype=float)
    mu = case.system.rho * np.asarray(L, dtype=float) / case.system.ms
    return (2.0 + mu) / (1.0 + mu / 3.0)


def tilt(case, t=0.0, tether_mass=False):
    """The libration's equilibrium θ_e (rad) at time(s) ``t``: sin 2θ_e = -(2/3)(İ/I)/Ω, i.e.
    ½ asin(4c/3Ω) for the paper's mass model under L = L_o e^(-ct); positive (ahead of the local
    vertical in the sense of the orbit) during retrieval. ``tether_mass``: the tether counted as a
    rigid rod. A ValueError if the reeling is too fast for an equilibrium (|sin 2θ_e| > 1)."""
    _check(case)
    L = case.schedule.length(t)
    sine = -2.0 / 3.0 * _inertia_rate(case, L, tether_mass) * case.schedule.rate_constant \
        / case.system.Omega
    if np.any(np.abs(sine) > 1):
        raise ValueError(f"the length law's rate {case.schedule.rate_constant:g} 1/s is too fast "
                         "for a libration equilibrium: |rate| must be < 3 Omega / 4 (paper's "
                         "mass model)")
    return 0.5 * np.arcsin(sine)


def tension_changes(case):
    """(tilt, reeling): the relative changes of the tension at the subsatellite that the in-plane
    equilibrium brings against 3 m_s Ω² L, T/(3 m_s Ω² L) = 1 - sin² θ_e - (L̈/L)/(3Ω²): the
    tilt's -sin² θ_e and the reeling acceleration's -c²/(3Ω²) (the subsatellite's share of
    ``Tether(axial_inertia=True)``); floats, dimensionless."""
    theta = float(tilt(case))
    return -np.sin(theta) ** 2, -case.schedule.rate_constant**2 / (3.0 * case.system.Omega**2)


@dataclass(frozen=True, eq=False)
class Libration:
    """The libration angle ``theta`` (rad) and its rate ``theta_dot`` (rad/s) at times ``t`` (s),
    integrated by DOP853 (``libration``); ``length`` (m) is L(t)."""

    t: np.ndarray
    theta: np.ndarray
    theta_dot: np.ndarray
    length: np.ndarray


def libration(case, t, theta0, theta_dot0=0.0, tether_mass=False, rtol=1e-11):
    """Integrate θ̈ = -(İ/I)(θ̇ + Ω) - 3Ω² sin θ cos θ (the module docstring; İ/I = 2 L̇/L for
    the paper's mass model) from θ(0) = ``theta0``, θ̇(0) = ``theta_dot0`` on the times ``t``
    (s, from 0), by scipy's DOP853 at ``rtol`` (atol 1e-3 rtol rad)."""
    _check(case)
    t = case.times(t)
    theta0 = validation.finite("theta0", theta0)
    theta_dot0 = validation.finite("theta_dot0", theta_dot0)
    omega, rate = case.system.Omega, case.schedule.rate_constant

    def rhs(time, y):
        k = _inertia_rate(case, case.schedule.length(time), tether_mass)
        return [y[1], -k * rate * (y[1] + omega) - 1.5 * omega**2 * np.sin(2.0 * y[0])]

    run = solve_ivp(rhs, (0.0, float(t[-1])), [theta0, theta_dot0], method="DOP853", t_eval=t,
                    rtol=rtol, atol=1e-3 * rtol)
    if not run.success:
        raise RuntimeError(f"DOP853 failed on the libration: {run.message}")
    return Libration(t=t, theta=run.y[0], theta_dot=run.y[1], length=case.schedule.length(t))


def libration_amplitude(case, run):
    """The amplitude (rad) of a small libration about the paper model's θ_e along ``run``:
    [δ² + ((δ̇ + r δ)/ω_d)²]^(1/2), δ = θ - θ_e, r = L̇/L, ω_d² = 3Ω² cos 2θ_e - r², exactly
    constant times e^(-r t) for the linearised equation δ̈ + 2r δ̇ + 3Ω² cos 2θ_e δ = 0."""
    theta_e, rate = float(tilt(case)), case.schedule.rate_constant
    omega_d = np.sqrt(3.0 * case.system.Omega**2 * np.cos(2.0 * theta_e) - rate**2)
    delta = run.theta - theta_e
    return np.hypot(delta, (run.theta_dot + rate * delta) / omega_d)


def tension_ratio(case, run):
    """T / (3 m_s Ω² L) at the subsatellite along the ``Libration`` ``run`` (paper's mass model):
    [(θ̇ + Ω)² - Ω² + 3Ω² cos² θ - L̈/L] / 3Ω², the radial Hill equation (module docstring)."""
    _check(case)
    omega, rate = case.system.Omega, case.schedule.rate_constant
    return ((run.theta_dot + omega) ** 2 - omega**2 + 3.0 * omega**2 * np.cos(run.theta) ** 2
            - rate**2) / (3.0 * omega**2)


def libration_growth(case, offset=1e-3, samples=201):
    """The factor by which a small libration (θ(0) = θ_e + ``offset``, θ̇(0) = 0) grows over the
    run of ``case``, measured on the nonlinear libration (``libration``, paper's mass model):
    ``libration_amplitude`` at t_end over that at 0. The linearised closed form is
    e^(c t_end) = L_o / L(t_end)."""
    offset = validation.positive("offset", offset)
    t = np.linspace(0.0, case.t_end, validation.count("samples", samples, 10**6, 2))
    amplitude = libration_amplitude(case, libration(case, t, float(tilt(case)) + offset))
    return float(amplitude[-1] / amplitude[0])


def coriolis_bow(case, L=None):
    """The midpoint bow (m) of the tether in the orbit plane under the Coriolis load of the reeling
    on the tilted chord, 2ρΩ|L̇|(1 - y/L), and the paper's tension 3 m_s Ω² L:
    ρ|L̇/L| L² / (24 m_s Ω), at length(s) ``L`` (default: L at t = 0)."""
    _check(case)
    L = case.schedule.L0 if L is None else validation.positive("L", L)
    s = case.system
    return s.rho * abs(case.schedule.rate_constant) * np.asarray(L, dtype=float) ** 2 \
        / (24.0 * s.ms * s.Omega)


@dataclass(frozen=True, eq=False)
class OrbitStiffness:
    """The paper's model (``paper``) and the one with the out-of-plane gravity gradient
    (``stiff``), both ``Solution``s on the same times: ``frequency_change`` (ω'_1/ω_1)² - 1 at
    t = 0 and t_end (Ω²/ω_1²), ``largest`` the largest |Δu| over the peak of the paper's
    deflection, ``amplitude`` and ``phase`` mode 1's change at the end of the run (relative;
    rad; ``switches.split``), ``late_peak`` the change of the largest |u(L/2)| over the last
    ``late`` s (relative)."""

    paper: Solution
    stiff: Solution
    frequency_change: np.ndarray
    largest: float
    amplitude: float
    phase: float
    late_peak: float


def orbit_stiffness_effect(case, t, rtol=1e-10, late=1000.0):
    """``OrbitStiffness`` of ``case`` (a tether in the paper's model) on the times ``t``, both
    models solved by ``integrate`` (Magnus) at ``rtol``."""
    _check(case)
    if not case.system.is_paper_model:
        raise ValueError("case.system must be the paper's model (every switch off)")
    late = validation.positive("late", late)
    stiff_case = with_switches(case, orbit_stiffness=True)
    paper, stiff = (integrate(c, t, method="magnus", rtol=rtol) for c in (case, stiff_case))
    ends = [0.0, case.t_end]
    change = (modal_frequency(stiff_case, ends, 1)[0] / modal_frequency(case, ends, 1)[0]) ** 2 - 1
    drift = split(stiff_case, stiff, case, paper)
    window = paper.t >= paper.t[-1] - late
    peaks = [np.abs(s.deflection[window]).max() for s in (paper, stiff)]
    return OrbitStiffness(paper=paper, stiff=stiff, frequency_change=change,
                          largest=largest_difference(stiff, paper),
                          amplitude=float(np.expm1(drift.amplitude[-1])),
                          phase=float(drift.phase[-1]), late_peak=float(peaks[1] / peaks[0] - 1))


def scope_table(case, growth, swing):
    """The page's table of the in-plane effects on ``case``: each effect, its closed form, its value
    at the start of the run and, where an ODE gives it, the DOP853 measurement (``growth`` from
    ``libration_growth``; ``swing``, a ``Libration`` started at rest on the local vertical)."""
    theta = np.degrees(tilt(case, [0.0, case.t_end], tether_mass=True))
    tilt_part, reeling = tension_changes(case)
    L_end = float(case.schedule.length(case.t_end))
    rows = [
        ["tilt θₑ of the libration's equilibrium", "½ asin(4c/3Ω)",
         f"{np.degrees(float(tilt(case))):.1f}°",
         f"rests there (with the tether's mass: {theta[0]:.1f}° → {theta[1]:.1f}°)"],
        ["tension at the subsatellite, tilt", "−sin² θₑ", percent(tilt_part), ""],
        ["tension at the subsatellite, reeling", "−c²/3Ω²", percent(reeling), ""],
        ["growth of a small libration over the run", "e^(c t_end) = L_o/L",
         f"× {case.schedule.L0 / L_end:.2f}", f"× {growth:.2f}"],
        ["libration started at rest on the local vertical", "", "",
         f"largest {np.degrees(np.abs(swing.theta).max()):.0f}°"],
        ["midpoint bow by the Coriolis load", "ρcL²/(24 m_s Ω)",
         f"{coriolis_bow(case):.0f} m", f"{coriolis_bow(case, L_end):.1f} m at the end"],
    ]
    return markdown_table(["effect (in the orbit plane)", "closed form", "at 20 km",
                           "measured, or over the run"], rows)


def libration_figure(case, runs):
    """The page's figure: the libration angle θ (°) against t (s) for each ``Libration`` of
    ``runs`` ({label: run}), with the equilibrium tilt θₑ of the paper's mass model dotted."""
    with plt.rc_context(STYLE):
        return _draw_libration(case, runs)


def _draw_libration(case, runs):
    fig, ax = plt.subplots(figsize=(7.0, 3.4), layout="constrained", dpi=DPI)
    for (label, run), (color, style) in zip(runs.items(), CYCLE, strict=False):
        ax.plot(run.t, np.degrees(run.theta), color=color, linestyle=style, linewidth=1.4,
                label=label)
    ax.axhline(np.degrees(float(tilt(case))), color="0.4", linestyle=":", linewidth=1.0,
               label="equilibrium tilt $\\theta_e$")
    ax.set_xlabel("time $t$ (s)", fontsize=10)
    ax.set_ylabel("libration angle $\\theta$ (°)", fontsize=10)
    ax.tick_params(labelsize=10)
    fig.legend(loc="outside lower center", ncol=3, fontsize=10, frameon=False)
    return fig

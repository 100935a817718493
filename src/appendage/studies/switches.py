"""What the paper's model leaves out, measured with the systems' switches (the book's page "What
the model leaves out").

The paper drops three terms on the way to its equations of motion. For the beam, the axial
shortening v of Eq. 1 in the kinetic energy (Eq. 3): kept, it is the axial force
N = -m L̈ (L - y) of an accelerating deployment, the matrix E of ``Beam(..., axial_inertia=True)``
in Eq. 7. For the tether, the dependence of the tension on y in Eq. 36c (the paper takes
T = 3 m_s Ω² L, before Eq. 40a): its own weight in the gravity gradient
(``Tether(..., tether_weight=True)``) and the reeling acceleration
(``Tether(..., axial_inertia=True)``) in Eq. 35.

``CASES`` holds each of the paper's cases (Tables 1 and 2) with each switch alone and, for the
tether, with all of them (``FULLEST``: every switch of the system on). ``frequency_changes``
gives the change of mode 1's frozen stiffness each term makes; ``solve`` integrates every variant
on one grid per case (``Runs``); ``effects`` measures each effect on the deflection
(``largest_difference``, the measure of the case pages) and splits it into the drift of mode 1's
amplitude and phase (``split``), averaged over a period of mode 1.
"""

import dataclasses
from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from .. import validation
from ..cases import Case, Solution
from ..display import markdown_table
from ..envelopes import (
    log_length_times,
    modal_frequency,
    modal_oscillation,
    phase_average,
    phase_times,
)
from ..figures import CYCLE, DPI, number, percent, sci
from ..numerical import integrate
from ..paper import CASE_NAMES, paper_case

SWITCHES = {
    "uniform": {"axial inertia": dict(axial_inertia=True)},
    "exponential": {"axial inertia": dict(axial_inertia=True)},
    "square": {"axial inertia": dict(axial_inertia=True)},
    "tether": {"tether weight": dict(tether_weight=True),
               "axial inertia": dict(axial_inertia=True),
               "orbit stiffness": dict(orbit_stiffness=True),
               "all": dict(tether_weight=True, axial_inertia=True, orbit_stiffness=True)},
}
"""The variants of each paper case: {case name: {label: the switches it turns on}}."""

FULLEST = {name: list(variants)[-1] for name, variants in SWITCHES.items()}
"""The label of each case's variant with every switch of its system on."""

IDENTICAL = ("uniform",)
"""Cases whose fullest model is the paper's own equations (L̈ = 0, so the axial force vanishes):
``solve`` integrates their fullest model with n = 3 only (the page checks the equality
bitwise)."""

LABELS = {"uniform": "uniform", "exponential": "exponential", "square": "square-linear",
          "tether": "tether"}
"""Each case's name in the book's tables."""

RTOL = 1e-7
"""rtol of the Magnus integrator for every run (its error on these cases is under 1e-6 of the
peak, far under every difference the study reports)."""

ADIABATIC = 0.1
"""Slowness abs(L̇/L)/ω_1 below which mode 1's amplitude and phase are measured."""


def signed(x, digits=2, unit=""):
    """A signed decimal for a table or prose, with a true minus sign and no negative zero:
    0.25 as '+0.25', -1.49 as '−1.49', -0.0001 as '0.00' (``digits`` decimals, then ``unit``)."""
    text = f"{float(x):+.{digits}f}"
    if float(text) == 0:
        text = f"{0.0:.{digits}f}"
    return text.replace("-", "−") + unit


def with_switches(case, **switches):
    """``case`` with some of its system's switches set (``Beam``: axial_inertia; ``Tether``:
    tether_weight, axial_inertia), a ``dataclasses.replace`` of the system: the rest of the case
    (schedule, initial conditions, t_end, name) and the switches not named are kept."""
    if not isinstance(case, Case):
        raise ValueError(f"case must be an appendage Case, got {case!r}")
    allowed = [f.name for f in dataclasses.fields(case.system) if f.default is False]
    unknown = sorted(set(switches) - set(allowed))
    if unknown:
        raise ValueError(f"switches must be among {', '.join(allowed)} for "
                         f"{case.system!r}; got {', '.join(unknown)}")
    return dataclasses.replace(case, system=dataclasses.replace(case.system, **switches))


def variants(name):
    """{label: case}: the paper's case ``name`` ("paper") and each variant of ``SWITCHES``."""
    if name not in SWITCHES:
        raise ValueError(f"name must be one of {', '.join(SWITCHES)}, got {name!r}")
    paper = paper_case(name)
    return {"paper": paper, **{label: with_switches(paper, **kwargs)
                               for label, kwargs in SWITCHES[name].items()}}


CASES = {name: variants(name) for name in CASE_NAMES}
"""{case name: {label: case}} for the paper's four cases (``variants``)."""


def frequency_changes(cases=None):
    """{(case name, label): (ω'_1/ω_1)² - 1 at t = 0 and t = t_end} for each variant that turns on
    one term (not a combination): the relative change of mode 1's frozen stiffness, ω_1² = C_11
    plus the diagonal the switches add, K0_11 - (L̈/L)(E_11 + j_1/L^p)
    (``envelopes.modal_frequency``), against the paper's ω_1² = C_11 (Eq. 8c; Eq. 36c with
    T = 3 m_s Ω² L). Arrays of shape (2,), dimensionless."""
    cases = CASES if cases is None else cases
    changes = {}
    for name, family in cases.items():
        ends = [0.0, family["paper"].t_end]
        bare = modal_frequency(family["paper"], ends, 1)[0]
        for label, case in family.items():
            if label != "paper" and len(SWITCHES[name][label]) == 1:
                changes[name, label] = (modal_frequency(case, ends, 1)[0] / bare) ** 2 - 1
    return changes


def frequency_table(changes, cases=None):
    """The page's table of ``frequency_changes``: case, term, L at the ends, the change at each."""
    cases = CASES if cases is None else cases
    rows = []
    for (name, label), change in changes.items():
        case = cases[name][label]
        L = case.schedule.length([0.0, case.t_end])
        rows.append([LABELS[name], label, f"{L[0]:.0f} → {L[1]:.0f}",
                     signed(100 * change[0], 3, " %"), signed(100 * change[1], 3, " %")])
    return markdown_table(["case", "term", "L (m)", "change of ω₁² at the start", "at the end"],
                          rows)


@dataclass(frozen=True, eq=False)
class Runs:
    """Every variant of ``cases`` solved on one grid per case: ``grids`` {name: t (s)}, the union
    of ``phase_times`` (evenly spaced in mode 1's phase) and ``log_times`` (evenly spaced in ln L,
    for the exponent fits); ``solutions`` {(name, label, n): Solution} (Magnus at ``rtol``)."""

    cases: dict
    grids: dict
    log_times: dict
    solutions: dict
    rtol: float

    def peak(self, name, label="paper", n=3):
        """max |u| (m) of one solution."""
        return float(np.abs(self.solutions[name, label, n].deflection).max())


def solve(cases=None, modes=(4, 6, 8, 10, 20), rtol=RTOL, phase_samples=6001, log_samples=2001):
    """``Runs`` of ``cases`` (default ``CASES``): every variant with n = 3 (the paper's), and the
    paper's and the fullest model (``FULLEST``) with each n of ``modes`` too (the fullest only
    where it differs from the paper's, see ``IDENTICAL``), on the grid of ``phase_samples`` times
    evenly spaced in the bare phase of mode 1 and ``log_samples`` evenly spaced in ln L (merged;
    both grids of the paper's case)."""
    cases = CASES if cases is None else cases
    grids, log_times, solutions = {}, {}, {}
    for name, family in cases.items():
        log_times[name] = log_length_times(family["paper"], log_samples)
        t = grids[name] = np.union1d(phase_times(family["paper"], phase_samples),
                                     log_times[name])
        for label, case in family.items():
            solutions[name, label, 3] = integrate(case, t, n=3, method="magnus", rtol=rtol)
        for label in ("paper", FULLEST[name]) if name not in IDENTICAL else ("paper",):
            for n in modes:
                solutions[name, label, n] = integrate(family[label], t, n=n, method="magnus",
                                                      rtol=rtol)
    return Runs(cases, grids, log_times, solutions, rtol)


def largest_difference(solution, reference):
    """max_t |u - u_ref| / max_t |u_ref| of two solutions' deflections on the same times: the
    measure of the case pages (dimensionless)."""
    u, u_ref = (np.asarray(s.deflection, dtype=float) for s in (solution, reference))
    if u.shape != u_ref.shape:
        raise ValueError(f"solution and reference must share their times; got {u.shape} and "
                         f"{u_ref.shape} samples")
    return float(np.abs(u - u_ref).max()) / float(np.abs(u_ref).max())


@dataclass(frozen=True, eq=False)
class Split:
    """A fuller model against the paper's, mode 1 only, averaged over a period of mode 1 where the
    whole window fits: ``amplitude``, ln(a_1 / a_1 of the paper's model), and ``phase``,
    θ_1 - θ_1 of the paper's model (rad), at times ``t`` (s); ``whole``: whether mode 1 stays
    adiabatic to t_end, else ``stop_length`` (m) is L at the last adiabatic sample."""

    t: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    whole: bool
    stop_length: float


def split(case, solution, paper, paper_solution, adiabatic=ADIABATIC):
    """The difference of ``solution`` (of ``case``) from ``paper_solution`` (of ``paper``, the same
    length law on the same times) split into mode 1's amplitude and phase (``Split``).

    a_1 and θ_1 are those of ``envelopes.modal_oscillation``, each with the frequency ω_1 of its
    own model. Both are measured while mode 1 is adiabatic in both models, abs(L̇/L)/ω_1 <
    ``adiabatic``, up to the first sample where it is not; their ratio and difference are then
    averaged over 2π of mode 1's bare phase ∫ω_1 dt (``envelopes.phase_average``), which removes
    the ripple at θ_1, 2θ_1 and the beating of the weaker modes, and kept where the whole window
    fits (half a period from each end)."""
    for label, s in (("solution", solution), ("paper_solution", paper_solution)):
        if not isinstance(s, Solution):
            raise ValueError(f"{label} must be an appendage Solution, got {s!r}")
    t = np.asarray(paper_solution.t, dtype=float)
    if np.shape(solution.t) != t.shape or np.any(solution.t != t):
        raise ValueError("solution and paper_solution must be on the same times")
    if case.schedule != paper.schedule:
        raise ValueError("case and paper must share their length law")
    adiabatic = validation.positive("adiabatic", adiabatic)
    ours, theirs = modal_oscillation(case, solution), modal_oscillation(paper, paper_solution)
    rate = np.abs(paper.schedule.rate(t)) / ours.length
    calm = (rate / ours.omega[0] < adiabatic) & (rate / theirs.omega[0] < adiabatic)
    stop = len(t) if calm.all() else int(np.argmin(calm))
    if stop < 2:
        raise ValueError(f"mode 1 is not adiabatic (slowness < {adiabatic:g}) at the start")
    omega = modal_frequency(paper, t, 1)[0]
    bare = np.concatenate([[0.0], np.cumsum((omega[1:] + omega[:-1]) / 2 * np.diff(t))])[:stop]
    amplitude = phase_average(bare, np.log(ours.amplitude[0] / theirs.amplitude[0])[:stop])
    phase = phase_average(bare, (ours.phase[0] - theirs.phase[0])[:stop])
    full = (bare >= bare[0] + np.pi) & (bare <= bare[-1] - np.pi)
    return Split(t=t[:stop][full], amplitude=amplitude[full], phase=phase[full],
                 whole=stop == len(t), stop_length=float(ours.length[stop - 1]))


@dataclass(frozen=True, eq=False)
class Effect(Split):
    """A ``Split`` with the effect on the deflection, relative to the peak of the paper's model:
    ``largest`` over the run and ``end``, at t_end."""

    largest: float = 0.0
    end: float = 0.0


def effects(runs, adiabatic=ADIABATIC):
    """{(name, label): Effect} for every variant of ``runs`` against the paper's model, n = 3."""
    result = {}
    for name, family in runs.cases.items():
        paper = runs.solutions[name, "paper", 3]
        for label, case in family.items():
            if label == "paper":
                continue
            ours = runs.solutions[name, label, 3]
            s = split(case, ours, family["paper"], paper, adiabatic)
            end = abs(ours.deflection[-1] - paper.deflection[-1]) / runs.peak(name)
            result[name, label] = Effect(**vars(s), largest=largest_difference(ours, paper),
                                         end=end)
    return result


def effects_table(measured):
    """The page's table of ``effects``: the largest Δu and Δu at t_end (relative to the peak), Δa_1
    and Δθ_1 at the end of the measured stretch (the largest value on the way in brackets), and
    where that stretch ends."""
    rows = []
    for (name, label), e in measured.items():
        exact = e.largest == 0.0
        rows.append([
            LABELS[name], label, "0 (exact)" if exact else percent(e.largest, 1),
            "0 (exact)" if exact else percent(e.end, 1),
            signed(100 * np.expm1(e.amplitude[-1]), 2, " %")
            + f" ({percent(np.expm1(np.abs(e.amplitude).max()), 2)})",
            signed(e.phase[-1], 3) + f" ({np.abs(e.phase).max():.3f})",
            "t_end" if e.whole else f"{e.stop_length:.0f} m"])
    return markdown_table(["case", "effect", "largest Δu", "Δu at t_end", "Δa₁", "Δθ₁ (rad)",
                           "up to"], rows)


def turned(runs, name):
    """The phase (rad) mode 1 of the paper's model turns through over the run of case ``name``."""
    theta = modal_oscillation(runs.cases[name]["paper"], runs.solutions[name, "paper", 3]).phase
    return float(np.abs(theta[0, -1] - theta[0, 0]))


def quoted(runs, changes, measured):
    """The numbers the page's prose quotes from this study (``runs``, ``frequency_changes`` and
    ``effects``), formatted, by glue name (without the page's prefix)."""
    exp_, sq = measured["exponential", "axial inertia"], measured["square", "axial inertia"]
    weight, inertia, both = (measured["tether", k] for k in ("tether weight", "axial inertia",
                                                             "all"))
    tether = runs.cases["tether"]["paper"]
    text = {
        "rtol": sci(runs.rtol, 0), "adiabatic": f"{ADIABATIC:g}",
        "samples": f"{len(runs.grids['uniform'])}",
        "size_exp_end": percent(-changes["exponential", "axial inertia"][1], 0),
        "size_square": percent(changes["square", "axial inertia"][0], 2),
        "size_weight_start": percent(changes["tether", "tether weight"][0], 1),
        "size_weight_end": percent(changes["tether", "tether weight"][1], 1),
        "size_inertia_start": percent(-changes["tether", "axial inertia"][0], 1),
        "size_inertia_end": percent(-changes["tether", "axial inertia"][1], 1),
        # the subsatellite's share of the reeling term, c² / 3Ω² (j_1 / L against k_1 / L)
        "size_subsatellite": percent(tether.schedule.rate_constant**2
                                     / (3 * tether.system.Omega**2), 1),
        "exp_largest": percent(exp_.largest, 1),
        "exp_amplitude": signed(100 * np.expm1(exp_.amplitude[-1]), 2, " %"),
        "exp_phase": number(exp_.phase[-1], 2), "exp_stop": f"{exp_.stop_length:.0f}",
        "exp_end": percent(exp_.end, 1), "square_largest": percent(sq.largest, 0),
        "square_phase": signed(sq.phase[-1]),
        "square_amplitude": percent(np.expm1(np.abs(sq.amplitude).max()), 2),
        "weight_phase": signed(weight.phase[-1]), "inertia_phase": signed(inertia.phase[-1]),
        "all_phase": signed(both.phase[-1]), "all_phase_max": f"{np.abs(both.phase).max():.2f}",
        "weight_largest": percent(weight.largest, 0),
        "inertia_largest": percent(inertia.largest, 0),
        "inertia_amplitude": percent(np.expm1(np.abs(inertia.amplitude).max()), 2),
        "weight_amplitude": signed(100 * np.expm1(weight.amplitude[-1]), 1, " %"),
        "tether_total_phase": f"{turned(runs, 'tether'):.0f}",
        "square_total_phase": f"{turned(runs, 'square'):.0f}",
    }
    for name in runs.cases:
        if name not in IDENTICAL:
            text[f"effect_all_{name}"] = percent(measured[name, FULLEST[name]].largest, 0)
            text[f"effect_n20_{name}"] = percent(fullest_difference(runs, name), 1)
    return text


def fullest_difference(runs, name, n=20):
    """``largest_difference`` of the fullest model from the paper's, both with ``n`` modes."""
    return largest_difference(runs.solutions[name, FULLEST[name], n],
                              runs.solutions[name, "paper", n])


DRIFT_CURVES = (("exponential", "axial inertia"), ("square", "axial inertia"),
                ("tether", "tether weight"), ("tether", "axial inertia"), ("tether", "all"))
"""The variants the drift figure draws (the uniform extension's effect is zero)."""


def drift_figure(measured, cases=None, curves=DRIFT_CURVES):
    """The page's figure of ``effects``: (a) the phase drift Δθ_1 (rad) and (b) the amplitude change
    Δa_1 (%) of mode 1 against t / t_end, one curve per variant of ``curves``."""
    cases = CASES if cases is None else cases
    fig, (left, right) = plt.subplots(1, 2, figsize=(8.4, 3.8), layout="constrained", dpi=DPI)
    handles = []
    for (name, label), (color, style) in zip(curves, CYCLE, strict=False):
        e = measured[name, label]
        s = e.t / cases[name]["paper"].t_end
        left.plot(s, e.phase, color=color, linestyle=style, linewidth=1.4)
        right.plot(s, 100 * np.expm1(e.amplitude), color=color, linestyle=style, linewidth=1.4)
        handles.append(Line2D([], [], color=color, linestyle=style, linewidth=1.4,
                              label=f"{LABELS[name]}: {label}"))
    for ax, panel, what in ((left, "(a) phase", "phase drift of mode 1, Δθ₁ (rad)"),
                            (right, "(b) amplitude", "amplitude change of mode 1, Δa₁ (%)")):
        ax.set_xlabel("t / t_end (dimensionless)")
        ax.set_ylabel(what)
        ax.set_title(panel)
    fig.legend(handles=handles, loc="outside lower center", ncol=3)
    return fig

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
(``largest_difference``, the measure of the case pages) and splits it into the change of mode 1's
envelope and the drift of its phase (``split``, from the extrema and zeros of f_1, valid at any
slowness).
"""

import dataclasses
from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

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
"""Slowness abs(L̇/L)/ω_1 below which mode 1 counts as adiabatic (``switched_laws`` fits its
amplitude law there; ``split`` needs no such bound)."""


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


def zero_crossings(t, y):
    """The times (s) at which ``y`` changes sign between two samples, by linear interpolation,
    and those of the samples where it is exactly zero: 1-D array, increasing."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    k = np.nonzero(y[:-1] * y[1:] < 0)[0]
    crossed = t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])
    return np.sort(np.concatenate([crossed, t[y == 0]]))


def extrema(t, f, fdot):
    """(times (s), abs f there) at the zeros of ``fdot`` (the extrema of f): a sign change of ḟ
    located by linear interpolation and valued by the cubic Hermite interpolant of (f, ḟ) there,
    a sample with ḟ exactly zero taken as it is. Both 1-D arrays, in increasing time."""
    t, f, fdot = (np.asarray(x, dtype=float) for x in (t, f, fdot))
    k = np.nonzero(fdot[:-1] * fdot[1:] < 0)[0]
    s, h = -fdot[k] / (fdot[k + 1] - fdot[k]), t[k + 1] - t[k]
    value = ((2 * s**3 - 3 * s**2 + 1) * f[k] + (s**3 - 2 * s**2 + s) * h * fdot[k]
             + (3 * s**2 - 2 * s**3) * f[k + 1] + (s**3 - s**2) * h * fdot[k + 1])
    still = fdot == 0
    times = np.concatenate([t[k] + s * h, t[still]])
    order = np.argsort(times)
    return times[order], np.abs(np.concatenate([value, f[still]]))[order]


@dataclass(frozen=True, eq=False)
class Split:
    """A fuller model against the paper's, mode 1 only, read off the oscillation itself.

    ``phase`` (rad): the drift at each zero of f_1, Θ(t_k) - Θ(t'_k) for the k-th zero t_k of
    the paper's model and t'_k of the fuller one, Θ = ∫ω_1 dt the paper's bare phase of mode 1
    (positive: the fuller model runs ahead), at the paper's zeros ``t_phase`` (s).
    ``amplitude``: ln(e'/e) of the envelopes of abs f_1 (each model's extrema, interpolated
    linearly in ln between them) at the paper's extrema ``t_amplitude`` (s), up to the last
    extremum both models reach, averaged over 2π of Θ (``envelopes.phase_average``, the window
    cut at the ends), which removes the alternation of a maximum and a minimum that an offset
    of f_1 makes. ``zero_length``, ``peak_length``: L (m) at the last zero and
    the last extremum compared."""

    t_phase: np.ndarray
    phase: np.ndarray
    t_amplitude: np.ndarray
    amplitude: np.ndarray
    zero_length: float
    peak_length: float


def split(case, solution, paper, paper_solution):
    """The difference of ``solution`` (of ``case``) from ``paper_solution`` (of ``paper``, the same
    length law on the same times) split into mode 1's amplitude and phase (``Split``).

    Both are taken from the zeros and the extrema of f_1 (``zero_crossings``, ``extrema``), not
    from an adiabatic (WKB) amplitude: they need no frequency and hold at any slowness
    abs(L̇/L)/ω_1, as long as mode 1 oscillates (the k-th zero of one model is matched with the
    k-th of the other, which needs a drift under π). The phase is counted in radians of the
    paper's mode 1, Θ = ∫ω_1 dt. The envelopes of the two models are compared at the same times,
    so that a drift of phase on a growing or shrinking envelope does not read as a change of
    amplitude."""
    for label, s in (("solution", solution), ("paper_solution", paper_solution)):
        if not isinstance(s, Solution):
            raise ValueError(f"{label} must be an appendage Solution, got {s!r}")
    t = np.asarray(paper_solution.t, dtype=float)
    if np.shape(solution.t) != t.shape or np.any(solution.t != t):
        raise ValueError("solution and paper_solution must be on the same times")
    if case.schedule != paper.schedule:
        raise ValueError("case and paper must share their length law")
    zeros = [zero_crossings(t, s.f[0]) for s in (paper_solution, solution)]
    peaks = [extrema(t, s.f[0], s.fdot[0]) for s in (paper_solution, solution)]
    count = min(len(z) for z in zeros)
    if count < 1 or min(len(p[0]) for p in peaks) < 2:
        raise ValueError("mode 1 must pass zero and reach two extrema in both solutions")
    omega = modal_frequency(paper, t, 1)[0]
    bare = np.concatenate([[0.0], np.cumsum((omega[1:] + omega[:-1]) / 2 * np.diff(t))])
    theirs, ours = (np.interp(z[:count], t, bare) for z in zeros)
    first, last = max(p[0][0] for p in peaks), min(p[0][-1] for p in peaks)
    if last <= first:
        raise ValueError("the extrema of the two solutions must overlap in time")
    times = np.unique(np.concatenate([[first, last], peaks[0][0][(peaks[0][0] >= first)
                                                                 & (peaks[0][0] <= last)]]))
    envelope = [np.interp(times, p[0], np.log(p[1])) for p in peaks]
    # a maximum and a minimum of f_1 differ by its offset: average over 2π of Θ
    amplitude = phase_average(np.interp(times, t, bare), envelope[1] - envelope[0])
    length = paper.schedule.length
    return Split(t_phase=zeros[0][:count], phase=theirs - ours, t_amplitude=times,
                 amplitude=amplitude,
                 zero_length=float(length(zeros[0][count - 1])),
                 peak_length=float(length(last)))


@dataclass(frozen=True, eq=False)
class Effect(Split):
    """A ``Split`` with the effect on the deflection, relative to the peak of the paper's model:
    ``largest`` over the run and ``end``, at t_end (signed: u'(t_end) - u(t_end))."""

    largest: float = 0.0
    end: float = 0.0


def effects(runs):
    """{(name, label): Effect} for every variant of ``runs`` against the paper's model, n = 3."""
    result = {}
    for name, family in runs.cases.items():
        paper = runs.solutions[name, "paper", 3]
        for label, case in family.items():
            if label == "paper":
                continue
            ours = runs.solutions[name, label, 3]
            s = split(case, ours, family["paper"], paper)
            end = (ours.deflection[-1] - paper.deflection[-1]) / runs.peak(name)
            result[name, label] = Effect(**vars(s), largest=largest_difference(ours, paper),
                                         end=float(end))
    return result


def envelope_change(e):
    """The change of mode 1's envelope at the last extremum compared, as a fraction."""
    return float(np.expm1(e.amplitude[-1]))


def saturation(phase):
    """2 abs(sin(phase / 2)): the largest difference, relative to the peak, of two equal
    oscillations ``phase`` radians apart (the largest Δu of a pure phase drift)."""
    return float(2 * abs(np.sin(phase / 2)))


def effects_table(measured):
    """The page's table of ``effects``: the largest Δu and Δu at t_end (relative to the peak), the
    change of mode 1's envelope Δa_1 at the last extremum and its phase drift Δθ_1 at the last zero
    (the largest value on the way in brackets), and the lengths of that extremum and zero."""
    rows = []
    for (name, label), e in measured.items():
        exact = e.largest == 0.0
        rows.append([
            LABELS[name], label, "0 (exact)" if exact else percent(e.largest, 1),
            "0 (exact)" if exact else signed(100 * e.end, 1, " %"),
            signed(100 * envelope_change(e), 2, " %")
            + f" ({percent(np.expm1(np.abs(e.amplitude).max()), 2)})",
            signed(e.phase[-1], 3) + f" ({np.abs(e.phase).max():.3f})",
            f"{e.peak_length:.0f}, {e.zero_length:.0f}"])
    return markdown_table(["case", "effect", "largest Δu", "Δu at t_end", "envelope Δa₁",
                           "phase Δθ₁ (rad)", "L at the last peak, zero (m)"], rows)


def turned(runs, name):
    """The phase (rad) mode 1 of the paper's model turns through over the run of case ``name``."""
    theta = modal_oscillation(runs.cases[name]["paper"], runs.solutions[name, "paper", 3]).phase
    return float(np.abs(theta[0, -1] - theta[0, 0]))


def slow_length(runs, name, adiabatic=ADIABATIC):
    """L (m) at which mode 1's slowness abs(L̇/L)/ω_1 in the paper's model of case ``name`` first
    reaches ``adiabatic`` (interpolated on ``runs``' grid), or None if it never does."""
    case, t = runs.cases[name]["paper"], runs.grids[name]
    L = case.schedule.length(t)
    slowness = np.abs(case.schedule.rate(t)) / L / modal_frequency(case, t, 1)[0]
    above = np.nonzero(slowness >= adiabatic)[0]
    if not len(above):
        return None
    k = above[0]
    if k == 0:
        return float(L[0])
    return float(np.interp(adiabatic, slowness[k - 1:k + 1], L[k - 1:k + 1]))


def quoted(runs, changes, measured):
    """The numbers the page's prose quotes from this study (``runs``, ``frequency_changes`` and
    ``effects``), formatted, by glue name (without the page's prefix)."""
    exp_, sq = measured["exponential", "axial inertia"], measured["square", "axial inertia"]
    weight, inertia, orbit, both = (measured["tether", k] for k in
                                    ("tether weight", "axial inertia", "orbit stiffness", "all"))
    tether = runs.cases["tether"]["paper"]
    exp_paper, exp_axial = (runs.solutions["exponential", label, 3] for label in
                            ("paper", "axial inertia"))
    difference = exp_axial.deflection - exp_paper.deflection
    exponential, t = runs.cases["exponential"]["paper"], runs.grids["exponential"]
    omega = modal_frequency(exponential, t, 1)[0]
    bare = np.concatenate([[0.0], np.cumsum((omega[1:] + omega[:-1]) / 2 * np.diff(t))])
    after_zero = bare[-1] - np.interp(exp_.t_phase[-1], t, bare)
    text = {
        "rtol": sci(runs.rtol, 0), "adiabatic": f"{ADIABATIC:g}",
        "samples": f"{len(runs.grids['uniform'])}",
        "size_exp_end": percent(-changes["exponential", "axial inertia"][1], 0),
        "size_square": percent(changes["square", "axial inertia"][0], 2),
        "size_weight_start": percent(changes["tether", "tether weight"][0], 1),
        "size_weight_end": percent(changes["tether", "tether weight"][1], 1),
        "size_inertia_start": percent(-changes["tether", "axial inertia"][0], 1),
        "size_inertia_end": percent(-changes["tether", "axial inertia"][1], 1),
        "size_orbit_start": percent(changes["tether", "orbit stiffness"][0], 1),
        "size_orbit_end": percent(changes["tether", "orbit stiffness"][1], 2),
        # the subsatellite's share of the reeling term, c² / 3Ω² (j_1 / L against k_1 / L)
        "size_subsatellite": percent(tether.schedule.rate_constant**2
                                     / (3 * tether.system.Omega**2), 1),
        "exp_largest": percent(exp_.largest, 1),
        "exp_envelope": signed(100 * envelope_change(exp_), 1, " %"),
        "exp_phase": number(exp_.phase[-1], 2),
        "exp_peak_length": f"{exp_.peak_length:.0f}", "exp_zero_length": f"{exp_.zero_length:.0f}",
        "exp_end": signed(100 * exp_.end, 1, " %"),
        "exp_u_end_paper": f"{exp_paper.deflection[-1]:.3f}",
        "exp_u_end_axial": f"{exp_axial.deflection[-1]:.3f}",
        "exp_f1_end": signed(100 * (exp_axial.f[0, -1] / exp_paper.f[0, -1] - 1), 1, " %"),
        "exp_largest_length": f"{exp_paper.length[np.argmax(np.abs(difference))]:.0f}",
        "exp_slow_length": number(slow, 0) if (slow := slow_length(runs, "exponential"))
        else "never",
        "exp_after_zero": f"{after_zero:.1f}",
        "square_largest": percent(sq.largest, 1), "square_phase": signed(sq.phase[-1]),
        "square_saturation": percent(saturation(sq.phase[-1]), 1),
        "square_envelope": signed(100 * envelope_change(sq), 2, " %"),
        "square_amplitude": percent(np.expm1(np.abs(sq.amplitude).max()), 2),
        "weight_phase": signed(weight.phase[-1]), "inertia_phase": signed(inertia.phase[-1]),
        "all_phase": signed(both.phase[-1]), "all_phase_max": f"{np.abs(both.phase).max():.2f}",
        "orbit_phase": signed(orbit.phase[-1]), "orbit_largest": percent(orbit.largest, 0),
        "orbit_envelope": signed(100 * envelope_change(orbit), 1, " %"),
        "weight_largest": percent(weight.largest, 0),
        "inertia_largest": percent(inertia.largest, 0),
        "inertia_envelope": signed(100 * envelope_change(inertia), 1, " %"),
        "weight_envelope": signed(100 * envelope_change(weight), 1, " %"),
        "all_envelope": signed(100 * envelope_change(both), 1, " %"),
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
                ("tether", "tether weight"), ("tether", "axial inertia"),
                ("tether", "orbit stiffness"), ("tether", "all"))
"""The variants the drift figure draws (the uniform extension's effect is zero)."""


def drift_figure(measured, cases=None, curves=DRIFT_CURVES):
    """The page's figure of ``effects``: (a) the phase drift Δθ_1 (rad) and (b) the amplitude change
    Δa_1 (%) of mode 1 against t / t_end, one curve per variant of ``curves``."""
    cases = CASES if cases is None else cases
    fig, (left, right) = plt.subplots(1, 2, figsize=(8.4, 3.8), layout="constrained", dpi=DPI)
    handles = []
    for (name, label), (color, style) in zip(curves, CYCLE, strict=False):
        e = measured[name, label]
        t_end = cases[name]["paper"].t_end
        left.plot(e.t_phase / t_end, e.phase, color=color, linestyle=style, linewidth=1.4)
        right.plot(e.t_amplitude / t_end, 100 * np.expm1(e.amplitude), color=color,
                   linestyle=style, linewidth=1.4)
        handles.append(Line2D([], [], color=color, linestyle=style, linewidth=1.4,
                              label=f"{LABELS[name]}: {label}"))
    for ax, panel, what in (
            (left, "(a) phase", r"phase drift of mode 1, $\Delta\theta_1$ (rad)"),
            (right, "(b) envelope", r"envelope change of mode 1, $\Delta a_1$ (%)")):
        ax.set_xlabel("$t / t_{end}$ (dimensionless)")
        ax.set_ylabel(what)
        ax.set_title(panel)
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=10)
    return fig

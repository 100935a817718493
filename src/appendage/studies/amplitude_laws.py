"""The paper's amplitude laws on the numerical solutions of the coupled Eqs. 7 and 35: the tip
amplitude of a beam ∝ L^(1/2) (Eqs. 16b, 22b, 32) and the midpoint amplitude of a tether
∝ L^(-1/4) (Eqs. 42, 43), "and the converse during retraction" (abstract, conclusion).

The runs (``runs``): the paper's four cases and their converses, integrated on a grid evenly
spaced in ln L (``solve``). The fits (``fit_modes``): each mode's share of the observed deflection
against L, over the whole run and inside a window (``adiabatic``: slowness |L̇/L|/ω_i < 0.1, the
large Bessel arguments of Eqs. 15, 21, 41 under which the law is derived), with ω_i the case's own
frequency (``envelope``), so that a model with the systems' switches on is measured alike. The
checks: the fits against Eq. 29 and a tighter rtol (``tolerance_changes``), each tether mode
excited alone (``single_mode_fits``), the peaks of the deflection (``peak_fit``), and where the
law breaks down (``breakdown``). ``*_table`` and ``*_figure`` render them for the book's page.
"""

from dataclasses import dataclass, replace

import numpy as np
from IPython.display import Markdown

from .. import paper, validation
from ..analytical import bessel_arguments, uncoupled
from ..cases import Case, Solution
from ..display import markdown_table
from ..envelopes import (
    ExponentFit,
    fit_exponent,
    log_length_times,
    modal_amplitude,
    modal_frequency,
    peak_envelope,
)
from ..numerical import integrate, square_exact
from ..schedules import Exponential, SquareLinear, Uniform
from ..tolerances import roundoff

RTOL = 1e-9
"""The Magnus integrator's rtol for the runs (``tolerance_changes`` measures what it costs)."""

SAMPLES = 2001
"""Samples of a run, evenly spaced in ln L so that every factor of L weighs the same in a fit."""

ADIABATIC = 0.1
"""The slowness |L̇/L| / ω_i below which a mode is called adiabatic (``adiabatic``)."""

MIN_POINTS = 10
"""The fewest samples a window must keep for ``fit_modes`` to fit inside it."""

FONT = 9
"""The figures' smallest text (pt): 9 px or more at the book's 672-px column for figures up to
8.5 in wide."""

L_TOP = 150.0
"""The beams' final length (m), where their retractions start (Table 2)."""

TIGHT = (("exponential", "deployment"), ("exponential", "retraction"), ("tether", "retrieval"))
"""The runs ``tolerance_changes`` repeats at a tighter rtol (the square run has Eq. 29)."""


def runs():
    """The eight runs, {(case, direction): Case}: the paper's four cases (Tables 1, 2, n = 3) and
    their converses, each from the paper's f_io with ḟ_i(0) chosen the paper's way for the signed
    rate of the run: (L̇/L)(0) f_io for a beam, (c/2) f_io for the tether with c of Eq. 37 (< 0
    deploys). The beams retract from 150 m over the same 592 s, the tether deploys from 3475.5 m
    (the end of its retrieval) over 5000 s. Returns a new dict each call."""
    beam, f0, up = paper.BEAM, paper.BEAM_F0, paper.DEPLOY_TIME
    V, b, c = paper.V, paper.B, paper.C_SQUARE
    return {
        ("uniform", "deployment"): paper.paper_case("uniform"),
        ("uniform", "retraction"): Case(beam, Uniform(L_TOP, -V), f0, -V / L_TOP * f0, up,
                                        name="uniform retraction"),
        ("exponential", "deployment"): paper.paper_case("exponential"),
        ("exponential", "retraction"): Case(beam, Exponential(L_TOP, -b), f0, -b * f0, up,
                                            name="exponential retraction"),
        ("square", "deployment"): paper.paper_case("square"),
        ("square", "retraction"): Case(beam, SquareLinear(L_TOP, -c), f0,
                                       -c / (2 * L_TOP**2) * f0, up, name="square retraction"),
        ("tether", "retrieval"): paper.paper_case("tether"),
        ("tether", "deployment"): Case(paper.TETHER, Exponential(3475.5, paper.C_TETHER),
                                       paper.TETHER_F0, -paper.C_TETHER / 2 * paper.TETHER_F0,
                                       paper.RETRIEVAL_TIME, name="tether deployment"),
    }


def solve(case, samples=SAMPLES, rtol=RTOL, n=3):
    """The coupled Eq. 7 / Eq. 35 of ``case`` integrated by the Magnus integrator at ``rtol`` with
    ``n`` modes, sampled at ``samples`` times evenly spaced in ln L (``log_length_times``).
    Returns a ``Solution``."""
    return integrate(case, log_length_times(case, samples), n=n, method="magnus", rtol=rtol)


def envelope(case, solution):
    """The adiabatic amplitude of each mode (``envelopes.modal_amplitude``), with ω_i the
    frequency of the case's own model (``envelopes.modal_frequency``: the paper's C_ii^(1/2), plus
    the diagonal the systems' switches add), in a_i, in the slowness |L̇/L| / ω_i and in the
    deflection shares. In the paper's model it is ``modal_amplitude`` itself. Returns a
    ``ModalAmplitude`` (a_i in the units of f_i, shares in m, ω in rad/s)."""
    amplitude = modal_amplitude(case, solution)
    if case.system.is_paper_model:
        return amplitude
    f, fdot = np.asarray(solution.f, dtype=float), np.asarray(solution.fdot, dtype=float)
    omega = modal_frequency(case, solution.t, f.shape[0])
    modal = np.hypot(f, fdot / omega)
    slowness = np.abs(case.schedule.rate(solution.t) / amplitude.length) / omega
    return replace(amplitude, omega=omega, slowness=slowness, modal=modal,
                   deflection=modal * observed_shapes(case, amplitude.length, f.shape[0]))


def observed_shapes(case, length, n):
    """abs(φ_i(ξ_obs, L)) for modes 1..``n`` at the lengths ``length`` (m): the factor that turns
    the modal amplitude a_i into its share of ``Solution.deflection`` (2 L^(-1/2) at a beam's tip,
    abs(√2 sin(iπ/2)) at a tether's midpoint). Returns an array (n, len(length)), in m^(-1/2) for
    a beam, dimensionless for a tether."""
    length = np.asarray(length, dtype=float)
    ones = np.ones_like(length)
    return np.abs([case.system.displacement(np.outer(row, ones), length, case.system.observed_xi)
                   for row in np.eye(n)])


def nodes(case, length, n):
    """True for each of the modes 1..``n`` with a node at the observed point (the tether's even
    modes at its midpoint): abs(φ_i(ξ_obs)) at every length is at round-off level, below
    ``roundoff(iπ max_j abs(φ_j))`` (evaluating a sine at iπ/2 errs by about iπ eps). Returns a
    boolean array (n,)."""
    shapes = observed_shapes(case, length, n)
    scale = np.pi * np.arange(1, n + 1)[:, None] * shapes.max(axis=0)
    return np.all(shapes <= roundoff(1.0) * scale, axis=1)


def adiabatic(amplitude, threshold=ADIABATIC):
    """The window criterion of the law's derivation: True where mode i is adiabatic, slowness
    |L̇/L| / ω_i < ``threshold`` (``amplitude``: a ``ModalAmplitude``). Returns a boolean array of
    shape (n, len(t)). Another threshold: ``functools.partial(adiabatic, threshold=0.05)``."""
    threshold = validation.positive("threshold", threshold)
    return amplitude.slowness < threshold


@dataclass(frozen=True)
class ModeFit:
    """The power law of one mode's share of the observed deflection: ``whole`` over every sample,
    ``window`` inside the window (None if it keeps fewer than ``min_points`` samples),
    ``partial`` (the window leaves some samples out), ``max_slowness`` over the run, and
    ``on_modal``: the mode has a node at the observed point (``nodes``: the tether's even modes
    at its midpoint), so a_i L^e was fitted instead (e = ``length_exponent``: the same power of L
    as the share, without the shape's vanishing value there)."""

    mode: int
    whole: ExponentFit
    window: ExponentFit | None
    partial: bool
    max_slowness: float
    on_modal: bool

    @property
    def within(self):
        """The fit inside the window where it leaves samples out, else the whole run's: returns
        an ``ExponentFit`` (None if the window kept too few samples)."""
        return self.window if self.partial else self.whole


def fit_modes(case, solution, window=adiabatic, min_points=MIN_POINTS, modes=None):
    """The exponent p of u_i ∝ L^p for every mode of ``solution`` (a solution of ``case``): the
    least-squares slope of ln a_i |φ_i(ξ_obs, L)| (``envelope``, the mode's share of
    ``Solution.deflection``) against ln L (``fit_exponent``), over the whole run and over the
    samples where ``window(amplitude)`` is True; ``window`` takes a ``ModalAmplitude`` and returns
    a boolean array of shape (n, len(t)) or (len(t),) (default ``adiabatic``). The paper's law is
    ``case.system.amplitude_exponent`` (1/2 beam, -1/4 tether). The samples should be evenly
    spaced in ln L (``solve``). ``modes``: the mode numbers to fit (default all; a mode at rest
    has no amplitude to fit). Returns a tuple of ``ModeFit``, one per mode fitted, in order."""
    if not callable(window):
        raise ValueError(f"window must be a callable (amplitude -> boolean mask), got {window!r}")
    min_points = validation.count("min_points", min_points, 10**9, lower=3)
    amplitude = envelope(case, solution)
    n, samples = amplitude.modal.shape
    mask = np.asarray(window(amplitude))
    if mask.dtype != bool or mask.shape not in ((n, samples), (samples,)):
        raise ValueError(f"window must return a boolean array of shape {(n, samples)} or "
                         f"{(samples,)}, got {mask.dtype} {mask.shape}")
    mask = np.broadcast_to(mask, (n, samples))
    modes = range(1, n + 1) if modes is None else [validation.count("mode", m, n) for m in modes]
    power = amplitude.length ** case.system.length_exponent
    node = nodes(case, amplitude.length, n)
    fits = []
    for i in (m - 1 for m in modes):
        on_modal = bool(node[i])
        series = amplitude.modal[i] * power if on_modal else amplitude.deflection[i]
        inside = mask[i]
        fits.append(ModeFit(
            mode=i + 1, whole=fit_exponent(amplitude.length, series),
            window=(fit_exponent(amplitude.length[inside], series[inside])
                    if inside.sum() >= min_points else None),
            partial=not inside.all(), max_slowness=float(amplitude.slowness[i].max()),
            on_modal=on_modal))
    return tuple(fits)


def exponents(fits, keys=None, which="whole", mode=None):
    """The fitted exponents of ``fits`` ({key: sequence of ``ModeFit``}, as from ``fit_modes``
    for each run) for the runs ``keys`` (default all, in order), mode after mode: ``which`` is
    "whole" (the whole run), "window" or "within" (``ModeFit.within``); ``mode`` (1-based) keeps
    that mode only. Returns a dimensionless 1-D array."""
    if which not in ("whole", "window", "within"):
        raise ValueError(f"which must be 'whole', 'window' or 'within', got {which!r}")
    keys = list(fits) if keys is None else keys
    return np.array([getattr(fit, which).exponent for key in keys for fit in fits[key]
                     if mode is None or fit.mode == mode])


def modal_exponents(case, solution):
    """The whole-run exponent of each mode's modal amplitude a_i (``modal_amplitude``) against L,
    p_f of a_i ∝ L^(p_f) (1 for a beam, -1/4 for a tether). Returns a dimensionless array (n,)."""
    amplitude = modal_amplitude(case, solution)
    return np.array([fit_exponent(amplitude.length, a).exponent for a in amplitude.modal])


def exponent_change(case, solution, reference):
    """abs(change) of ``modal_exponents`` between ``solution`` and ``reference``, two solutions
    of ``case`` on the same times: how much a less accurate solution moves the fitted laws.
    Returns a dimensionless array (n,)."""
    if np.shape(solution.t) != np.shape(reference.t) or np.any(solution.t != reference.t):
        raise ValueError("solution and reference must be sampled at the same times")
    return np.abs(modal_exponents(case, reference) - modal_exponents(case, solution))


def tolerance_changes(cases, solutions, rtol=1e-10, tight=TIGHT, every=10):
    """How much the fitted exponents of the runs (``solutions``, from ``solve`` at ``RTOL``) owe
    to the integrator: {label: ``exponent_change`` (n,)} against Eq. 29 (``square_exact``, the
    exact coupled solution) for the square deployment at every ``every``-th sample (Eq. 29 costs
    a matrix exponential per time), and against the Magnus integrator at ``rtol`` for the runs
    ``tight``. ``cases``: {key: Case} as from ``runs``. Returns the dict (labels name the run and
    the reference)."""
    key = ("square", "deployment")
    square, run = cases[key], solutions[key]
    coarse = Solution.of(square, run.t[::every], run.f[:, ::every], run.fdot[:, ::every])
    changes = {"square deployment, Eq. 29 exact":
               exponent_change(square, coarse, square_exact(square, coarse.t))}
    for key in tight:
        reference = integrate(cases[key], solutions[key].t, n=solutions[key].f.shape[0],
                              method="magnus", rtol=rtol)
        changes[f"{' '.join(key)}, rtol {rtol:.0e}"] = exponent_change(cases[key], solutions[key],
                                                                       reference)
    return changes


def alone(case, mode):
    """``case`` with only ``mode`` (1-based) started: the other modes' f_i(0) and ḟ_i(0) set to
    zero. Returns a ``Case`` named "single mode"."""
    mode = validation.count("mode", mode, case.n)
    keep = np.arange(case.n) == mode - 1
    return Case(case.system, case.schedule, np.where(keep, case.f0, 0.0),
                np.where(keep, case.fdot0, 0.0), case.t_end, name="single mode")


def single_mode_fits(case, t, rtol=RTOL, n=3):
    """Each mode of ``case`` excited alone (``alone``), integrated by the Magnus integrator at
    ``rtol`` on the times ``t`` (s) and fitted over the whole run (``fit_modes``): what a mode's
    law is without the energy the others feed it through the coupling. Returns a tuple of
    ``ModeFit``, the i-th that of mode i in the run where it alone was started."""
    fits = []
    for mode in range(1, case.n + 1):
        single = alone(case, mode)
        solution = integrate(single, t, n=n, method="magnus", rtol=rtol)
        fits.append(fit_modes(single, solution, modes=[mode])[0])
    return tuple(fits)


def curvature_ratio(amplitude, sample=0):
    """Σ_{i>1} |u_i| ω_i² / (|u_1| ω_1²) at ``sample``: the other modes' share of the curvature
    ü of the observed deflection against mode 1's (``amplitude``: a ``ModalAmplitude``, |u_i| its
    deflection shares). Below 1, every local maximum of |u| is a crest of mode 1 and the peaks
    trace its envelope (``peak_fit``); above 1 they do not. Returns the dimensionless ratio."""
    curvature = amplitude.deflection[:, sample] * amplitude.omega[:, sample] ** 2
    return float(curvature[1:].sum() / curvature[0])


@dataclass(frozen=True)
class PeakFit:
    """The local maxima of abs(deflection), at ``t`` (s) with values ``peaks`` (m), and their
    power law in L, ``fit`` (an ``ExponentFit``)."""

    t: np.ndarray
    peaks: np.ndarray
    fit: ExponentFit


def peak_fit(case, samples=20_001, rtol=RTOL, n=3):
    """The amplitude law without a model of the modes: the coupled solution of ``case`` (Magnus,
    ``rtol``, ``n`` modes) at ``samples`` times evenly spaced in t, the local maxima of abs(u)
    (``peak_envelope``) and their fit against L (``fit_exponent``). It measures mode 1's law where
    mode 1 dominates the curvature (``curvature_ratio`` < 1). Returns a ``PeakFit``."""
    samples = validation.count("samples", samples, 10**8, lower=3)
    dense = integrate(case, np.linspace(0.0, case.t_end, samples), n=n, method="magnus",
                      rtol=rtol)
    t, peaks = peak_envelope(dense.t, dense.deflection)
    return PeakFit(t, peaks, fit_exponent(case.schedule.length(t), peaks))


def departure(length, amplitude, exponent):
    """ln(a/a(0)) - p ln(L/L(0)): how far ``amplitude`` (1-D, or (n, len(length)), > 0) has left
    the power law a ∝ L^p (p = ``exponent``) since the first sample; zero on the law. Returns a
    dimensionless array of the shape of ``amplitude``."""
    length = np.asarray(length, dtype=float)
    amplitude = np.asarray(amplitude, dtype=float)
    if amplitude.shape[-1:] != length.shape or length.ndim != 1:
        raise ValueError(f"amplitude must end in the shape of length {length.shape}, "
                         f"got {amplitude.shape}")
    if np.any(length <= 0) or np.any(amplitude <= 0):
        raise ValueError("length and amplitude must be > 0")
    exponent = validation.finite("exponent", exponent)
    return np.log(amplitude / amplitude[..., :1]) - exponent * np.log(length / length[0])


@dataclass(frozen=True, eq=False)
class Breakdown:
    """Where a mode of a run leaves the adiabatic regime, and what its law does after.

    ``case``: the run; ``amplitude``: its ``envelope``; ``departure`` (n, len(t)): each a_i
    from a_i ∝ L^(p_f) (``departure``); ``onset``: the first sample where the mode's slowness
    reaches the threshold, at ``time`` (s) and ``length`` (m); ``cycles``: the mode's cycles from
    there to the end, ∫ω dt / 2π; ``tail``: the fit of its deflection share over those samples;
    ``nu``, ``z``: the Bessel orders (n,) and arguments (n, len(t)) of the case's closed form
    (``bessel_arguments``); ``bessel`` and ``bessel_departure``: the same for the exact
    uncoupled solution (Eqs. 15, 21, 41, mpmath) at its own times."""

    case: Case
    mode: int
    amplitude: object
    departure: np.ndarray
    onset: int
    time: float
    length: float
    cycles: float
    tail: ExponentFit
    nu: np.ndarray
    z: np.ndarray
    bessel: object
    bessel_departure: np.ndarray

    @property
    def calm_departure(self):
        """max abs(departure) of the mode before the onset: how well it held the law while
        adiabatic (dimensionless)."""
        return float(np.abs(self.departure[self.mode - 1, :self.onset]).max())

    @property
    def tail_departure(self):
        """max abs(departure) of the mode from the onset on (dimensionless)."""
        return float(np.abs(self.departure[self.mode - 1, self.onset:]).max())

    @property
    def end(self):
        """At the last sample: (slowness, Bessel argument z, departure of the coupled solution,
        departure of the uncoupled one) of the mode, all dimensionless floats."""
        k = self.mode - 1
        return (float(self.amplitude.slowness[k, -1]), float(self.z[k, -1]),
                float(self.departure[k, -1]), float(self.bessel_departure[k, -1]))

    @property
    def others_end(self):
        """max abs(departure) at the last sample of the other modes, (coupled, uncoupled):
        dimensionless floats."""
        others = np.arange(len(self.departure)) != self.mode - 1
        return (float(np.abs(self.departure[others, -1]).max()),
                float(np.abs(self.bessel_departure[others, -1]).max()))

    def summary(self, threshold=ADIABATIC):
        """The account of the breakdown, in six lines of plain text (``threshold``: the slowness
        the onset was found at): the onset and the cycles left, the slowness and Bessel argument
        at the end, the departures there (coupled, uncoupled), the largest departures before and
        after the onset, the tail's exponent, and the other modes' departures at the end.
        Returns a str."""
        k, eps = self.mode - 1, f"{threshold:g}"
        D, Db, where = self.departure, self.bessel_departure, self.case.system.observed_point
        others = [j for j in range(len(D)) if j != k]
        numbers = ", ".join(str(j + 1) for j in others)
        return "\n".join([
            f"mode {self.mode} leaves eps < {eps} at L = {self.length:.1f} m (t = {self.time:.1f} "
            f"s); {self.cycles:.2f} cycles of mode {self.mode} remain",
            f"at the end (L = {self.amplitude.length[-1]:.1f} m): eps_{self.mode} = "
            f"{self.amplitude.slowness[k, -1]:.3f}, z_{self.mode} = {self.z[k, -1]:.3f} (order "
            f"nu_{self.mode} = {self.nu[k]:.3f})",
            f"departure of a_{self.mode} from the law at the end: coupled {D[k, -1]:+.3f}, "
            f"uncoupled Bessel {Db[k, -1]:+.3f}",
            f"largest |departure| of a_{self.mode} for eps < {eps}: {self.calm_departure:.3f}; "
            f"for eps >= {eps}: {self.tail_departure:.3f}",
            f"exponent of mode {self.mode}'s {where.split()[0]} share over L >= "
            f"{self.length:.0f} m: {self.tail.exponent:+.3f}",
            f"modes {numbers} at the end: coupled " + " ".join(f"{D[j, -1]:+.3f}" for j in others)
            + ", uncoupled " + " ".join(f"{Db[j, -1]:+.3f}" for j in others)])

    def table(self, threshold=ADIABATIC):
        """The account of ``summary`` as a table, a row per quantity, with the same numbers to
        the same digits. Returns the ``markdown_table``."""
        k, m, eps = self.mode - 1, self.mode, f"{threshold:g}"
        D, Db, where = self.departure, self.bessel_departure, self.case.system.observed_point
        others = [j for j in range(len(D)) if j != k]
        numbers = ", ".join(str(j + 1) for j in others)
        rows = [
            [rf"mode {m} leaves $\varepsilon_{m} < {eps}$ at",
             f"L = {self.length:.1f} m (t = {self.time:.1f} s)"],
            [f"cycles of mode {m} from there to the end", f"{self.cycles:.2f}"],
            [rf"at the end (L = {self.amplitude.length[-1]:.1f} m): $\varepsilon_{m}$, $z_{m}$ "
             rf"(order $\nu_{m}$)", f"{self.amplitude.slowness[k, -1]:.3f}, "
             f"{self.z[k, -1]:.3f} ({self.nu[k]:.3f})"],
            [f"departure of $a_{m}$ from the law at the end: coupled, uncoupled Bessel",
             f"{D[k, -1]:+.3f}, {Db[k, -1]:+.3f}"],
            [rf"largest $\lvert$departure$\rvert$ of $a_{m}$ for $\varepsilon_{m} < {eps}$; for "
             rf"$\varepsilon_{m} \ge {eps}$",
             f"{self.calm_departure:.3f}; {self.tail_departure:.3f}"],
            [f"exponent of mode {m}'s {where.split()[0]} share over L ≥ {self.length:.0f} m",
             f"{self.tail.exponent:+.3f}"],
            [f"modes {numbers} at the end: coupled; uncoupled",
             " ".join(f"{D[j, -1]:+.3f}" for j in others) + "; "
             + " ".join(f"{Db[j, -1]:+.3f}" for j in others)]]
        return markdown_table([f"where mode {m} leaves the law", "measured"], rows)


def breakdown(case, solution, bessel_times, mode=1, threshold=ADIABATIC):
    """Where ``mode`` of ``solution`` (of ``case``, which must have a Bessel closed form) leaves
    slowness < ``threshold`` and how far its amplitude then departs from the paper's law
    (a_i ∝ L^(p_f), p_f = amplitude_exponent - length_exponent), beside the exact uncoupled
    solution at ``bessel_times`` (s), which shows whether the departure is the mode's own small
    Bessel argument or the neglected coupling. A ValueError if the mode never leaves. Returns a
    ``Breakdown``."""
    mode = validation.count("mode", mode, solution.f.shape[0])
    threshold = validation.positive("threshold", threshold)
    amplitude = envelope(case, solution)
    leaves = amplitude.slowness[mode - 1] >= threshold
    if not leaves.any():
        raise ValueError(f"mode {mode} never reaches slowness {threshold:g}: there is no onset")
    onset = int(np.argmax(leaves))
    i, tail = mode - 1, slice(onset, None)
    power = case.system.amplitude_exponent - case.system.length_exponent
    cycles = np.trapezoid(amplitude.omega[i, tail], amplitude.t[tail]) / (2 * np.pi)
    nu, z = bessel_arguments(case, amplitude.t)
    bessel = modal_amplitude(case, uncoupled(case, bessel_times, form="bessel",
                                             library="mpmath"))
    return Breakdown(case=case, mode=mode, amplitude=amplitude,
                     departure=departure(amplitude.length, amplitude.modal, power), onset=onset,
                     time=float(amplitude.t[onset]), length=float(amplitude.length[onset]),
                     cycles=float(cycles),
                     tail=fit_exponent(amplitude.length[tail], amplitude.deflection[i, tail]),
                     nu=nu, z=z, bessel=bessel,
                     bessel_departure=departure(bessel.length, bessel.modal, power))


def span(values, digits=3):
    """The range of ``values`` for prose, with true minus signs: '0.498 to 0.501'. Returns a
    str."""
    values = np.asarray(values, dtype=float)
    return f"{values.min():.{digits}f} to {values.max():.{digits}f}".replace("-", "−")


def _signed(x, digits):
    return f"{x:+.{digits}f}".replace("-", "−")


def runs_table(cases, solutions):
    """The runs as a table: each run's first and last length, duration and largest abs(L̇) over
    its samples. ``cases`` and ``solutions``: dicts by (case, direction). Returns the
    ``markdown_table``."""
    rows = []
    for (name, direction), case in cases.items():
        solution = solutions[name, direction]
        rate = np.abs(case.schedule.rate(solution.t)).max()
        rows.append([f"{name} {direction}", f"{solution.length[0]:.1f}",
                     f"{solution.length[-1]:.1f}", f"{case.t_end:.1f}", f"{rate:.3f}"])
    return markdown_table(["run", "L(0) (m)", "L(end) (m)", "t_end (s)",
                           r"max $\lvert dL/dt\rvert$ (m/s)"], rows)


def exponent_table(cases, fits, note=None, threshold=ADIABATIC):
    """The fitted exponents as a table, a row per run and mode: the whole run's exponent ± its
    standard error (marked * where fitted on a_i L^e, ``ModeFit.on_modal``), its largest
    deviation, the exponent inside the window (blank where the window is the whole run; its
    ``threshold`` names the column), the largest slowness and the paper's law. ``fits``: {key:
    ``fit_modes``} for the ``cases`` {key: Case}; ``note`` follows the table (None: the one that
    says which modes the * marks and why, as "* fitted on the modal amplitude a₂: the
    tether's mode 2 has a node at the midpoint.", or none if no fit is marked). Returns an
    ``IPython.display.Markdown``."""
    rows, marked = [], {}
    for (name, direction), modes in fits.items():
        law = cases[name, direction].system.amplitude_exponent
        for fit in modes:
            window = _signed(fit.window.exponent, 4) if fit.partial else ""
            rows.append([name, direction, fit.mode, _signed(fit.whole.exponent, 4)
                         + f" ± {fit.whole.stderr:.4f}" + (" *" if fit.on_modal else ""),
                         f"{fit.whole.max_deviation:.3f}", window, f"{fit.max_slowness:.3f}",
                         _signed(law, 2)])
            if fit.on_modal:
                point = cases[name, direction].system.observed_point.split()[0]
                marked.setdefault((name, point), set()).add(fit.mode)
    if note is None:
        note = " ".join(_node_note(name, point, sorted(modes))
                        for (name, point), modes in marked.items())
    table = markdown_table(["case", "direction", "mode", "exponent (whole run)", "max dev",
                            rf"exponent ($\varepsilon_i < {threshold:g}$)",
                            r"max $\varepsilon_i$", "expected"], rows)
    return Markdown(table.data + (f"\n\n{note}" if note else ""))


def _node_note(name, point, modes):
    amplitudes = ", ".join(f"$a_{m}$" for m in modes)
    which = ", ".join(map(str, modes))
    nodes = "has a node" if len(modes) == 1 else "have nodes"
    return (rf"\* fitted on the modal amplitude{'s' if len(modes) > 1 else ''} {amplitudes}: the "
            f"{name}'s mode{'s' if len(modes) > 1 else ''} {which} {nodes} at the {point}.")


def peak_table(peaks):
    """The model-free fits (``peak_fit``) as a table: {(case, direction): ``PeakFit``}, a row per
    run with its number of peaks, the exponent ± its standard error (4 decimals) and the largest
    deviation (3 decimals). Returns the ``markdown_table``."""
    rows = [[" ".join(key), len(peak.t), f"{peak.fit.exponent:+.4f} ± {peak.fit.stderr:.4f}",
             f"{peak.fit.max_deviation:.3f}"] for key, peak in peaks.items()]
    return markdown_table(["run", "peaks of the deflection", "exponent", "max dev"], rows)


def single_mode_table(pairs, label="run"):
    """Each mode with all modes excited beside the mode alone: ``pairs`` {run label: (fits of the
    run, ``single_mode_fits`` of it)}, a row per mode with both whole-run exponents and largest
    deviations; ``label`` heads the first column. Returns the ``markdown_table``."""
    rows = [[run, both.mode, _signed(both.whole.exponent, 4), f"{both.whole.max_deviation:.3f}",
             _signed(one.whole.exponent, 4), f"{one.whole.max_deviation:.3f}"]
            for run, (coupled, single) in pairs.items()
            for both, one in zip(coupled, single, strict=True)]
    return markdown_table([label, "mode", "all modes excited", "max dev", "this mode alone",
                           "max dev"], rows)


_MARKERS = ["o", "s", "^"]
_STYLE = {"deployment": "-", "retraction": "--", "retrieval": "--"}


def _handle(**style):
    from matplotlib.lines import Line2D

    return Line2D([], [], **style)


def loglog_figure(cases, solutions):
    """The amplitudes of every run against L on log-log axes, a panel per case (both directions,
    deployment solid): each mode's deflection share (a_i L^e where a share vanishes), with the
    paper's law as a dotted reference slope above every mode-1 curve. ``cases``, ``solutions``:
    dicts by (case, direction) as from ``runs`` and ``solve``. Returns the matplotlib Figure."""
    import matplotlib.pyplot as plt

    from ..figures import CYCLE

    colours = [colour for colour, _ in CYCLE[:3]]
    names = list(dict.fromkeys(name for name, _ in cases))
    fig, axes = plt.subplots(2, 2, figsize=(8.0, 7.4), layout="constrained")
    for k, (ax, name) in enumerate(zip(axes.flat, names, strict=False)):
        keys = [key for key in cases if key[0] == name]
        amplitudes = {key: envelope(cases[key], solutions[key]) for key in keys}
        system = cases[keys[0]].system
        modal = any(nodes(cases[key], a.length, len(a.modal)).any()
                    for key, a in amplitudes.items())

        def series(a, modal=modal, system=system):
            return a.modal * a.length**system.length_exponent if modal else a.deflection

        for (_, direction), amplitude in amplitudes.items():
            for i in range(3):
                ax.loglog(amplitude.length, series(amplitude)[i], color=colours[i],
                          linestyle=_STYLE[direction], linewidth=1.1, marker=_MARKERS[i],
                          markevery=250, markersize=4, markerfacecolor="none")
        anchor = amplitudes[name, "deployment"]
        L_ref = np.geomspace(anchor.length.min(), anchor.length.max(), 3)
        slope = system.amplitude_exponent
        scale = 1.6 * max((series(a)[0] / a.length**slope).max() for a in amplitudes.values())
        ax.loglog(L_ref, scale * L_ref**slope, color="0.2", linestyle=":", linewidth=1.6)
        ax.set_xlabel("length L (m)")
        ax.set_ylabel("modal amplitude $a_i$ (m)" if modal else "tip share $2 a_i L^{-1/2}$ (m)")
        kind = "" if modal else " beam"
        ax.set_title(f"({'abcd'[k]}) {name}{kind}", loc="left")
    handles = [_handle(color=colours[i], marker=_MARKERS[i], markerfacecolor="none",
                       label=f"mode {i + 1}") for i in range(3)] + [
        _handle(color="black", linestyle="-", label="deployment"),
        _handle(color="black", linestyle="--", label="retraction / retrieval"),
        _handle(color="0.2", linestyle=":", linewidth=1.6,
                label="reference slope 1/2 (beam), −1/4 (tether)")]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=FONT)
    return fig


def validity_figure(broken, fits, single, title="(a) exponential deployment (Fig. 3 case)"):
    """Where the law holds: (a) the departures of ``broken`` (a ``Breakdown``) from the law, of
    the coupled solution (lines) and the exact uncoupled one (markers), with the onset dotted;
    (b) for every run and mode of ``fits`` ({(case, direction): ``fit_modes``}; tether runs are
    keyed "tether") and the modes excited alone (``single``: {key: ``single_mode_fits``}), the
    largest deviation about the fitted law against the largest slowness, with the ripple lines
    ε/2 (beam) and ε/8 (tether). Returns the matplotlib Figure."""
    import matplotlib.pyplot as plt

    from ..figures import CYCLE

    colours = [colour for colour, _ in CYCLE[:3]]
    system = broken.case.system
    exact = system.closed_forms[type(broken.case.schedule)][0]
    fig, (left, right) = plt.subplots(1, 2, figsize=(8.0, 5.4), layout="constrained")
    for i in range(3):
        left.semilogx(broken.amplitude.length, broken.departure[i], color=colours[i],
                      linewidth=1.1,
                      label=f"mode {i + 1}, coupled Eq. {system.equation_of_motion}")
        left.semilogx(broken.bessel.length, broken.bessel_departure[i], linestyle="none",
                      marker="osd"[i], markersize=4, markerfacecolor="none", color=colours[i],
                      label=f"mode {i + 1}, uncoupled Eq. {exact}")
    left.axvline(broken.length, color="0.3", linestyle=":", linewidth=1.0)
    left.annotate("$\\varepsilon_1 = 0.1$", (broken.length, 0.96),
                  xycoords=("data", "axes fraction"), xytext=(-3, 0), textcoords="offset points",
                  fontsize=FONT, va="top", ha="right")
    left.set_xlabel("length L (m)")
    left.set_ylabel("departure $\\ln(a_i/a_i(0)) - \\ln(L/L_i)$")
    left.set_title(title, loc="left")
    handles, labels = left.get_legend_handles_labels()
    points = [(fit, "s" if key[0] == "tether" else "o") for key, modes in fits.items()
              for fit in modes] + [(fit, "^") for modes in single.values() for fit in modes]
    for fit, marker in points:
        right.loglog(fit.max_slowness, fit.whole.max_deviation, linestyle="none", marker=marker,
                     color=colours[fit.mode - 1], markeredgecolor="black", markersize=6)
    eps = np.geomspace(2e-3, 1.0, 50)
    right.loglog(eps, eps / 2, color="0.2", linestyle="--", linewidth=1.0)
    right.loglog(eps, eps / 8, color="0.2", linestyle=":", linewidth=1.2)
    right.set_xlabel("largest slowness of the run $\\max\\,\\varepsilon_i$")
    right.set_ylabel("max $|\\ln a_i - $ fitted line$|$")
    right.set_title("(b) all runs: scatter about the fit", loc="left")
    extra = [_handle(linestyle="none", marker=marker, color=grey, markeredgecolor="black",
                     label=label) for marker, grey, label in
             (("o", "0.6", "beam runs"), ("s", "0.45", "tether runs"),
              ("^", "0.45", "tether, one mode excited"))]
    extra += [_handle(color="0.2", linestyle="--", label="ripple $\\varepsilon/2$ (beam)"),
              _handle(color="0.2", linestyle=":", label="ripple $\\varepsilon/8$ (tether)")]
    fig.legend(handles + extra, labels + [h.get_label() for h in extra],
               loc="outside lower center", ncol=3, fontsize=FONT)
    return fig

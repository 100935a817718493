"""A randomized differential test of the Magnus integrator (``integrate(..., method="magnus")``):
random valid cases, each solved by it and by an independent reference, and the achieved error of
the deflection relative to its peak, as a multiple of the rtol asked for.

A case is drawn by its slowness σ_0 = abs(L̇/L)/ω_1 at t = 0 (log-uniform in [1e-4, 10]) and
its phase, under any law, system and switch, with n = 1 to 8 modes, a random modal mix and rtol
log-uniform in [1e-10, 1e-5]; the length change that gives that phase follows from σ ∝ L^a along
the law, and the stiffness from σ_0. It is kept if it is valid as the command line judges it
(``casefile.check_limits``: slope, slowness ≤ 100, round-off of the phase), if its stiffness
stays positive (``modal_frequency``), if σ stays at most 10 over the run (a retraction takes
it below 1e-4 on the way to many periods), and by its reference:

- ``"dop853"``: DOP853 at rtol 1e-12 and 1e-13, the second the reference, the first its
  confirmation (agreement within a tenth of the rtol tested; a case whose references disagree
  more is excluded and counted); the phase of the fastest
  mode Φ_n = ∫ω_n dt is drawn log-uniform in [1, ``DOP853_PHASE``] rad (DOP853's cost);
- ``"bessel"``: the uniform beam of the paper's model at n = 1, where the uncoupled Eq. 15 is the
  exact solution (``uncoupled(form="bessel", library="mpmath")``); the periods Φ_1/2π of mode 1
  are drawn log-uniform in [0.1, ``BESSEL_PERIODS``].

``python -m appendage.fuzz`` (``make fuzz``) runs ``CASES`` cases and prints the distribution
(711 s of CPU on one core, measured).
"""

import argparse
import math
import time
import warnings
from dataclasses import dataclass

import numpy as np

from . import casefile
from .analytical import uncoupled
from .cases import Case, IntegrationError
from .envelopes import modal_frequency
from .initial import modes_from_deflection
from .numerical import integrate
from .schedules import Exponential, SquareLinear, Uniform
from .systems import Beam, Tether

SLOWNESS = (1e-4, 10.0)
"""The range of σ_0 = abs(L̇/L)/ω_1 (bare frequency) at t = 0, and the largest σ over the run."""

RTOL = (1e-10, 1e-5)
"""The range of the rtol asked of the Magnus integrator (log-uniform)."""

DOP853_PHASE = 3e3
"""Largest phase Φ_n (rad) of the fastest mode of a case with a DOP853 reference."""

BESSEL_PERIODS = 1e5
"""Most periods Φ_1/2π of a case with the exact Bessel reference."""

BESSEL_SHARE = 0.25
"""The share of the cases drawn with the exact Bessel reference."""

POINTS = 401
"""Evenly spaced output times of each case (the dense output is part of what is tested)."""

CASES = 600
"""Cases of the full run (``make fuzz``)."""

REFERENCE_RTOL = (1e-12, 1e-13)
"""The DOP853 reference and its confirmation."""

LAWS = (Uniform, Exponential, SquareLinear)


@dataclass(frozen=True, eq=False)
class Drawn:
    """A random case with the rtol to test it at, its reference kind (``"dop853"`` or
    ``"bessel"``), the largest slowness σ over the run and the periods Φ_1/2π of mode 1."""

    case: Case
    rtol: float
    reference: str
    slowness: float
    periods: float


def _log_uniform(rng, low, high):
    return float(math.exp(rng.uniform(math.log(low), math.log(high))))


def _schedule(law, L0, x, t_end):
    """The schedule of ``law`` from L0 to L0 e^x in ``t_end``, and its abs(L̇/L) at t = 0."""
    if law is Uniform:
        V = L0 * math.expm1(x) / t_end
        return Uniform(L0, V), abs(V) / L0
    if law is Exponential:
        return Exponential(L0, x / t_end), abs(x) / t_end
    c = L0**2 * math.expm1(2 * x) / t_end
    return SquareLinear(L0, c), abs(c) / (2 * L0**2)


def _system(rng, kind, root_k1, p):
    """A beam or tether with √k_1 = ``root_k1`` and random switches."""
    if kind == "beam":
        m = _log_uniform(rng, 0.1, 10.0)
        unit = Beam(1.0, 1.0).stiffness_law(1)[0][0]   # λ_1⁴
        return Beam(m * root_k1**2 / unit, m, axial_inertia=bool(rng.random() < 0.3))
    ms, rho = _log_uniform(rng, 1.0, 1e3), _log_uniform(rng, 1e-3, 1.0)
    unit = Tether(1.0, 1.0, 1.0).stiffness_law(1)[0][0]   # 3π²
    Omega = math.sqrt(root_k1**2 * rho / (unit * ms))
    switches = {name: bool(rng.random() < 0.3) for name in Tether.switches}
    return Tether(ms, rho, Omega, **switches)


_POWER = {Uniform: -1.0, Exponential: 0.0, SquareLinear: -2.0}
"""σ ∝ L^a along each law, a = p/2 + _POWER[law] (L̇/L ∝ L^-1, L^0, L^-2; ω_1 ∝ L^(-p/2))."""


def _log_length(a, phase, rng):
    """x = ln(L_end/L0) such that Φ_1 = ∫ dL / (σ L) with σ = σ_0 (L/L0)^a, that is
    (1 - e^(-ax))/a = ±``phase`` (= σ_0 Φ_1): a deployment or a retraction at random, the other if
    that one cannot reach it, or None if neither can."""
    for sign in rng.permutation([-1.0, 1.0]):
        target = sign * phase
        if a == 0:
            return target
        if 1 - a * target > 0:
            return -math.log1p(-a * target) / a
    return None


def draw(rng, bessel):
    """One random case (a ``Drawn``), or None if the draw is not valid (see the module docstring);
    ``bessel``: the uniform beam at n = 1 with the exact reference."""
    kind = "beam" if bessel or rng.random() < 0.6 else "tether"
    law = Uniform if bessel else LAWS[rng.integers(3)]
    n = 1 if bessel else int(rng.integers(1, 9))
    unit = (Beam(1.0, 1.0) if kind == "beam" else Tether(1.0, 1.0, 1.0)).stiffness_law(n)
    p, spread = unit[1], math.sqrt(unit[0][-1] / unit[0][0])
    sigma0 = _log_uniform(rng, *SLOWNESS)
    if bessel:
        phase = 2 * math.pi * _log_uniform(rng, 0.1, BESSEL_PERIODS)
    else:
        phase = _log_uniform(rng, 1.0, DOP853_PHASE) / spread
    x = _log_length(p / 2 + _POWER[law], sigma0 * phase, rng)
    if x is None or abs(x) > math.log(1e3):
        return None
    L0, t_end = _log_uniform(rng, 0.1, 100.0), _log_uniform(rng, 1e-2, 1e3)
    rtol = _log_uniform(rng, *RTOL)
    try:
        schedule, rate = _schedule(law, L0, x, t_end)
        system = _system(rng, kind, rate / sigma0 * L0 ** (p / 2), p)
        if bessel:
            system = Beam(system.EI, system.m)
        mix = rng.normal(size=n) * (rng.random(n) < 0.7)
        mix[0] = mix[0] or 1.0
        velocity = rng.normal() * rate / sigma0 * 0.01 * L0
        f0, fdot0 = modes_from_deflection(system, schedule, 0.01 * L0 * rng.uniform(-1, 1),
                                          velocity, mix, at=None if kind == "beam" else 0.3)
        case = Case(system, schedule, f0, fdot0, t_end)
        casefile.check_limits(case, casefile.Settings(method="magnus", rtol=rtol))
        modal_frequency(case, np.linspace(0.0, t_end, 201))
    except ValueError:
        return None
    k, _ = system.stiffness_law(n)
    ends = schedule.length(np.array([0.0, t_end]))
    rates = np.abs(schedule.rate(np.array([0.0, t_end])) / ends)
    slowness = rates * ends ** (p / 2) / math.sqrt(k[0])
    if slowness.max() > SLOWNESS[1]:
        return None
    periods = math.sqrt(k[0]) * abs(casefile.clock(schedule, t_end, p / 2)) / (2 * math.pi)
    return Drawn(case, rtol, "bessel" if bessel else "dop853", float(slowness.max()), periods)


def draw_cases(count, seed):
    """``count`` valid random cases from ``numpy.random.default_rng(seed)``, a share
    ``BESSEL_SHARE`` of them with the exact reference; returns (cases, draws tried)."""
    rng = np.random.default_rng(seed)
    cases, tried = [], 0
    while len(cases) < count:
        tried += 1
        drawn = draw(rng, bessel=rng.random() < BESSEL_SHARE)
        if drawn is not None:
            cases.append(drawn)
    return cases, tried


@dataclass(frozen=True)
class Outcome:
    """A case's result: ``ratio`` = max abs(u - u_ref) / max abs(u_ref) / rtol (None if the
    reference was not confirmed or the Magnus run raised), ``agreement`` of the two DOP853
    references relative to the peak (0 for Bessel), ``message`` of the Magnus solution (or its
    error), whether it ``warned`` (any warning) and the seconds of the Magnus run and of the
    reference."""

    drawn: Drawn
    ratio: float | None
    agreement: float
    message: str
    warned: bool
    seconds: float
    reference_seconds: float


def reference(drawn, t):
    """(deflection, agreement) of the independent solution of ``drawn`` at ``t``: Bessel (Eq. 15,
    mpmath) with agreement 0, or DOP853 at 1e-13 with its agreement with DOP853 at 1e-12
    relative to the peak."""
    if drawn.reference == "bessel":
        return uncoupled(drawn.case, t, form="bessel", library="mpmath").deflection, 0.0
    coarse, fine = (integrate(drawn.case, t, rtol=r).deflection for r in REFERENCE_RTOL)
    return fine, float(np.abs(coarse - fine).max() / np.abs(fine).max())


def examine(drawn, points=POINTS):
    """Solve ``drawn`` by the Magnus integrator and by its reference: returns an ``Outcome``."""
    t = np.linspace(0.0, drawn.case.t_end, points)
    start = time.process_time()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            solution = integrate(drawn.case, t, method="magnus", rtol=drawn.rtol)
            deflection, message = solution.deflection, solution.message
        except IntegrationError as error:
            deflection, message = None, str(error)
    seconds = time.process_time() - start
    u_ref, agreement = reference(drawn, t)
    reference_seconds = time.process_time() - start - seconds
    ratio = None
    if deflection is not None and agreement <= drawn.rtol / 10:
        ratio = float(np.abs(deflection - u_ref).max() / np.abs(u_ref).max() / drawn.rtol)
    return Outcome(drawn, ratio, agreement, message, bool(caught), seconds, reference_seconds)


def fallback(outcome):
    """True if ``integrate`` handed the case to DOP853 (its message says so)."""
    return outcome.message.startswith("DOP853")


def summary(outcomes, tried, seconds):
    """The distribution of the outcomes as lines of text: counts, quantiles of error / rtol
    overall and by slowness and by periods, the worst cases."""
    rated = [o for o in outcomes if o.ratio is not None]
    ratios = np.array([o.ratio for o in rated])
    lines = [f"{len(outcomes)} valid cases ({tried} drawn; the rest invalid or outside the "
             f"ranges), {seconds:.0f} s of CPU",
             f"references: {sum(o.drawn.reference == 'bessel' for o in outcomes)} exact Bessel "
             f"(uniform beam, n = 1), {sum(o.drawn.reference == 'dop853' for o in outcomes)} "
             f"DOP853; excluded, reference not confirmed: "
             f"{sum(o.agreement > o.drawn.rtol / 10 for o in outcomes)}",
             f"handed to DOP853: {sum(map(fallback, outcomes))}; warned: "
             f"{sum(o.warned for o in outcomes)}; raised: "
             f"{sum(o.message.startswith('method=') for o in outcomes)}"]
    if not rated:
        return lines
    quantiles = np.quantile(ratios, [0.5, 0.9, 0.99, 1.0])
    lines.append("error / rtol (max over the outputs of abs(u - u_ref), relative to the peak): "
                 + ", ".join(f"{name} {q:.3g}" for name, q in
                             zip(("median", "90 %", "99 %", "max"), quantiles, strict=True)))
    lines.append(f"above 1: {np.sum(ratios > 1)}, above 3: {np.sum(ratios > 3)}, above 10: "
                 f"{np.sum(ratios > 10)}")
    for label, key, edges in (("slowness", lambda o: o.drawn.slowness, [1e-4, 1e-2, 1, 10]),
                              ("periods", lambda o: o.drawn.periods, [0, 1, 100, 1e4, 1e5])):
        values = np.array([key(o) for o in rated])
        for low, high in zip(edges[:-1], edges[1:], strict=True):
            inside = ratios[(values >= low) & (values <= high)]
            if inside.size:
                lines.append(f"  {label} in [{low:g}, {high:g}]: {inside.size} cases, "
                             f"error / rtol median {np.median(inside):.2g}, max "
                             f"{inside.max():.3g}")
    lines.append("worst cases:")
    for o in sorted(rated, key=lambda o: -o.ratio)[:5]:
        d = o.drawn
        lines.append(f"  {o.ratio:.3g} rtol: {casefile.describe(d.case)}; n = {d.case.n}, "
                     f"rtol = {d.rtol:.3g}, slowness {d.slowness:.3g}, {d.periods:.3g} "
                     f"periods, {d.reference}{' (DOP853 in its place)' if fallback(o) else ''}")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=CASES)
    parser.add_argument("--seed", type=int, default=18)
    args = parser.parse_args()
    start = time.process_time()
    drawn, tried = draw_cases(args.cases, args.seed)
    outcomes = []
    for index, case in enumerate(drawn):
        outcomes.append(examine(case))
        if (index + 1) % 50 == 0:
            print(f"{index + 1} cases, {time.process_time() - start:.0f} s", flush=True)
    print("\n".join(summary(outcomes, tried, time.process_time() - start)))


if __name__ == "__main__":
    main()

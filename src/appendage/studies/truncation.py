"""How many modes the answers need: the truncation study of the page "What the model leaves out".

The paper integrates Eq. 7 (beam) and Eq. 35 (tether) with n = 3 modes (Figs. 2-5). Here each
model, the paper's and the fullest (every switch on, ``switches.FULLEST``), is solved with
n = 3, 4, 6, 8 and 10 modes and compared with its own solution for n = 20, the package's
largest (``cases.MAX_INTEGRATED_MODES``); the extra modes start at rest. The measure is the case
pages': the largest difference of the deflection over the run (and the difference at t_end),
relative to the peak of the n = 20 solution; ``needed`` gives the n from which it stays under a
level.
"""

from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from ..cases import MAX_INTEGRATED_MODES
from ..display import markdown_table
from ..figures import CYCLE, DPI, percent, sci
from ..loads import curvature_loads
from ..systems import Tether
from . import switches
from .switches import FULLEST, LABELS, signed

MODES = (3, 4, 6, 8, 10)
"""The truncations compared with ``REFERENCE``."""

REFERENCE = MAX_INTEGRATED_MODES
"""The number of modes of the reference solution (20)."""

LEVELS = (1e-2, 1e-3)
"""The levels (fractions of the peak) for which ``needed`` is reported."""

FLOOR = 1e-4
"""Differences under this are shown as a bound (``entry``), those above it to one significant
digit: at rtol 1e-7 a change of CPU, BLAS kernel or thread count moves them by up to 6e-8 of the
peak (the integrator's step-size decisions; measured under make portability's configurations),
so the digits shown are more than a thousand times their variation."""


def needed(values, level, modes=MODES):
    """The smallest n of ``modes`` from which on every one of ``values`` (one per n) is below
    ``level``, or the text '> n_max' if none is."""
    if len(values) != len(modes):
        raise ValueError(f"values must have one entry per mode count ({len(modes)}), "
                         f"got {len(values)}")
    ok = [n for k, n in enumerate(modes) if all(v < level for v in values[k:])]
    return ok[0] if ok else f"> {modes[-1]}"


def entry(x, floor=FLOOR):
    """A difference for the tables: '< 1e-04' under ``floor``, else one significant digit."""
    return f"< {floor:.0e}" if x < floor else f"{x:.0e}"


def root_moment(system, solution):
    """The root bending moment of a beam's Galerkin series, M(0, t) = EI ∂²u/∂y² at y = 0: with
    u = L^(-1/2) Σ f_i φ̂_i(y/L) (Eqs. 5a, 6a), M = EI L^(-5/2) Σ f_i φ̂_i''(0), in N m, at the
    solution's times (``loads.curvature_loads``)."""
    if not hasattr(system, "EI"):
        raise ValueError(f"system must be a Beam (a root bending moment needs EI), got "
                         f"{system!r}")
    return curvature_loads(system, np.asarray(solution.length, dtype=float),
                           np.asarray(solution.f, dtype=float))[0]


@dataclass(frozen=True)
class Truncation:
    """Each n of ``modes`` against the reference solution: ``largest`` max_t |u_n - u_ref| and
    ``end`` |u_n(t_end) - u_ref(t_end)|, both over max_t |u_ref|; ``u_end``, u_ref(t_end) (m);
    ``need``, ``needed`` for each of ``LEVELS``; for a beam, ``moment`` max_t |M_n - M_ref|
    over max_t |M_ref| of the root bending moment (``root_moment``; None for a tether)."""

    modes: tuple
    largest: list
    end: list
    u_end: float
    need: list
    moment: list | None = None


def errors(solutions, reference, levels=LEVELS, beam=None):
    """``Truncation`` of ``solutions`` {n: Solution} against ``reference`` (a Solution with more
    modes, on the same times); with ``beam`` (its ``Beam``), the root bending moment's too."""
    u_ref = np.asarray(reference.deflection, dtype=float)
    scale = np.abs(u_ref).max()
    modes = tuple(sorted(solutions))
    u = {n: np.asarray(solutions[n].deflection, dtype=float) for n in modes}
    if any(x.shape != u_ref.shape for x in u.values()):
        raise ValueError("every solution must be on the times of the reference")
    largest = [float(np.abs(u[n] - u_ref).max() / scale) for n in modes]
    end = [float(abs(u[n][-1] - u_ref[-1]) / scale) for n in modes]
    moment = None
    if beam is not None:
        M_ref = root_moment(beam, reference)
        moment = [float(np.abs(root_moment(beam, solutions[n]) - M_ref).max()
                        / np.abs(M_ref).max()) for n in modes]
    return Truncation(modes, largest, end, float(u_ref[-1]),
                      [needed(largest, level, modes) for level in levels], moment)


def study(runs, modes=MODES, reference=REFERENCE):
    """{(name, label): Truncation} of the paper's and the fullest model of every case of ``runs``
    (``switches.solve``; one entry where the two are the same equations)."""
    result = {}
    for name in runs.cases:
        for label in ("paper", FULLEST[name]):
            if (name, label, reference) in runs.solutions:
                system = runs.cases[name]["paper"].system  # the switches keep EI
                result[name, label] = errors(
                    {n: runs.solutions[name, label, n] for n in modes},
                    runs.solutions[name, label, reference],
                    beam=None if isinstance(system, Tether) else system)
    return result


def _model(name, label):
    if name in switches.IDENTICAL:
        return "both (identical)"
    return "paper's" if label == "paper" else "fullest"


def tables(result, reference=REFERENCE):
    """The page's three tables of ``study``: the largest difference of the deflection per n with
    the n each level needs, the same for the beams' root bending moment, and the difference at
    t_end with u_ref(t_end)."""
    modes = next(iter(result.values())).modes
    largest, moment, end = [], [], []
    for (name, label), s in result.items():
        largest.append([LABELS[name], _model(name, label), *(entry(x) for x in s.largest),
                        *(str(k) for k in s.need)])
        if s.moment is not None:
            moment.append([LABELS[name], _model(name, label), *(entry(x) for x in s.moment),
                           *(str(needed(s.moment, level, s.modes)) for level in LEVELS)])
        end.append([LABELS[name], _model(name, label), signed(s.u_end, 4),
                    *(entry(x) for x in s.end)])
    columns = [f"n = {n}" for n in modes]
    head = ["case", "model", *columns, "n for 1 %", "n for 0.1 %"]
    return (markdown_table(head, largest), markdown_table(head, moment),
            markdown_table(["case", "model", f"u(t_end), n = {reference} (m)", *columns], end))


def quoted(result, cases=None, reference=REFERENCE):
    """The numbers the page's prose quotes from this study, formatted, by glue name (without the
    page's prefix): the beams' and the tether's worst n = 3, the n each level needs, and the two
    reasons the tether converges slowly (the coupling |A_1j| and ω_10/ω_1)."""
    cases = switches.CASES if cases is None else cases
    tether = {key: isinstance(cases[key[0]]["paper"].system, Tether) for key in result}

    def over(group, pick):
        return [pick(s) for key, s in result.items() if tether[key] == group]

    text = {"n_reference": f"{reference}", "floor": sci(FLOOR, 0),
            "beam_n3_largest": percent(max(over(False, lambda s: s.largest[0])), 2),
            "tether_n3_largest": percent(max(over(True, lambda s: s.largest[0])), 1),
            "tether_n10_largest": percent(max(over(True, lambda s: s.largest[-1])), 2),
            "beam_need_01": ", ".join(sorted({str(k) for k in over(False, lambda s: s.need[1])})),
            "tether_need_1": ", ".join(sorted({str(k) for k in over(True, lambda s: s.need[0])})),
            "tether_need_01": ", ".join(sorted({str(k) for k in over(True, lambda s: s.need[1])})),
            "moment_need_01": str(max(needed(s.moment, LEVELS[1], s.modes)
                                      for s in over(False, lambda s: s)))}
    # the beam whose root moment converges most slowly, its moment and tip at n = 3 and 6
    slowest = max(over(False, lambda s: s), key=lambda s: s.moment[0])
    six = slowest.modes.index(6)
    text.update({"moment_n3": sci(slowest.moment[0], 1), "moment_n6": sci(slowest.moment[six], 1),
                 "tip_n6": sci(slowest.largest[six], 1)})
    for kind, name in (("beam", "uniform"), ("tether", "tether")):
        system = cases[name]["paper"].system
        A, _ = system.matrices(reference)
        text[f"A_{kind}"] = f"{abs(A[0, 1]):.2f} at j = 2 to {abs(A[0, 9]):.3f} at j = 10"
        omega = np.sqrt(system.stiffness(1.0, 10))
        text[f"omega_{kind}"] = f"{omega[9] / omega[0]:.0f}"
    return text


def figure(result, levels=LEVELS, floor=FLOOR):
    """The page's figure of ``study``: the largest difference against n on a log scale, one colour
    per case, the paper's model solid and filled, the fullest dashed and open, with the levels and
    the band under ``floor``."""
    fig, ax = plt.subplots(figsize=(8.4, 3.8), layout="constrained", dpi=DPI)
    names = list(dict.fromkeys(name for name, _ in result))
    handles = []
    for name, (color, _) in zip(names, CYCLE, strict=False):
        for (case, label), s in result.items():
            if case == name:
                paper = label == "paper"
                ax.semilogy(s.modes, np.maximum(s.largest, 1e-8), color=color,
                            linestyle="-" if paper else "--", marker="o" if paper else "s",
                            markerfacecolor=color if paper else "none", linewidth=1.3)
        handles.append(Line2D([], [], color=color, label=LABELS[name]))
    for level, style in zip(levels, (":", "-."), strict=True):
        ax.axhline(level, color="0.3", linestyle=style, linewidth=1.0)
        ax.text(9.0, level * 1.15, percent(level, 1), va="bottom", ha="center", fontsize=10)
    ax.axhspan(1e-8, floor, color="0.92", zorder=0)
    ax.set_ylim(1e-7, 0.1)
    ax.set_xticks(next(iter(result.values())).modes)
    ax.set_xlabel("number of modes n")
    ax.set_ylabel(r"largest $|u_n - u_{20}|$ / peak (dimensionless)")
    handles += [Line2D([], [], color="0.3", marker="o", linestyle="-", label="paper's model"),
                Line2D([], [], color="0.3", marker="s", markerfacecolor="none", linestyle="--",
                       label="fullest model")]
    fig.legend(handles=handles, loc="outside right center", fontsize=10)
    return fig

"""Where the large-argument (asymptotic) forms of Eqs. 16, 22 and 42 hold: when each mode's Bessel
argument z_i falls below a level, and the first-correction estimate of their error, the paper's
first reason for the growing discrepancy of Figs. 2 and 3 ("the argument ... decreases").

The Hankel expansion J_ν(z) = (2/πz)^(1/2) [cos ω - μ sin ω + O(z^-2)], ω = z - νπ/2 - π/4,
μ = (4ν² - 1)/(8z) (DLMF 10.17.3), makes μ, to first order, a phase error in radians of the
asymptotic form. Its constants are fitted at t = 0, so mode i is off in phase by about
μ_i(t) - μ_i(0), on its amplitude a_i(t) at the observed point; the sum over the modes,
Σ_i a_i |μ_i(t) - μ_i(0)|, is the expected size of |u_asymptotic - u_Bessel| (``hankel_estimate``).
"""

import matplotlib
import numpy as np
from matplotlib.ticker import FuncFormatter
from scipy.optimize import brentq

from ..analytical import bessel_arguments
from ..figures import CYCLE, STYLE, _length_ticks, detached_figure, place_clear
from .closed_forms import uncoupled_equation


def modal_amplitudes(case, t):
    """The amplitude of each modal coordinate f_i in the asymptotic form fitted to the initial
    conditions (Eqs. 16a, 22a, 42): a_i(t) = a_i(0) Q_i(t)/Q_i(0) with Q = x^α z^(-1/2) ∝
    x^(α - q/2) in the notation of Eqs. 13-14 (``closed_forms.uncoupled_equation``), and
    a_i(0)² = f_i(0)² + [(ḟ_i(0) - (Q̇/Q) f_i(0)) / ż_i]² at t = 0. For the paper's initial
    conditions a_i = (L/L_i) f_io (beams). Shape (n, len(t)), in the units of f."""
    t = case.times(t)
    amplitudes = np.empty((case.n, len(t)))
    for i in range(case.n):
        eq = uncoupled_equation(case, i + 1)
        exponent = eq.alpha - eq.q / 2
        x0, xdot0 = float(eq.x(0.0)), float(eq.xdot(0.0))
        zdot0 = eq.beta * eq.q * x0 ** (eq.q - 1) * xdot0
        sine = (case.fdot0[i] - exponent * xdot0 / x0 * case.f0[i]) / zdot0
        amplitudes[i] = np.hypot(case.f0[i], sine) * (eq.x(t) / x0) ** exponent
    return amplitudes


def first_correction(case, t):
    """μ_i(t) = (4ν_i² - 1)/(8 z_i(t)), the first Hankel correction of each mode (rad), shape
    (n, len(t))."""
    nu, z = bessel_arguments(case, t)
    return (4 * nu[:, None] ** 2 - 1) / (8 * z)


def hankel_estimate(case, t):
    """Σ_i a_i(t) |μ_i(t) - μ_i(0)|: the first-correction estimate (module docstring) of the
    difference between the asymptotic and the exact uncoupled deflection at the observed point
    (``system.observed_point``), in m, at times ``t`` (s). A guide only where the arguments
    z_i are large (z_i ≳ max(1, ν_i²))."""
    t = case.times(t)
    system = case.system
    weights = np.abs(system.displacement(np.eye(case.n), 1.0, system.observed_xi))
    scale = case.schedule.length(t) ** system.length_exponent
    mu, mu0 = first_correction(case, t), first_correction(case, [0.0])
    return scale * (weights[:, None] * modal_amplitudes(case, t) * np.abs(mu - mu0)).sum(axis=0)


def argument_crossings(case, level, samples=20_001):
    """The first time (s) each mode's Bessel argument z_i falls below ``level`` (> 0) during the
    run, or None: found on a grid of ``samples`` times and refined by Brent's method to 1e-9 s.
    A list with one entry per mode."""
    level = float(level)
    if not level > 0:
        raise ValueError(f"level must be a number > 0, got {level!r}")
    t = np.linspace(0.0, case.t_end, samples)
    _, z = bessel_arguments(case, t)
    crossings = []
    for i in range(case.n):
        below = np.flatnonzero(z[i] < level)
        if not below.size:
            crossings.append(None)
        elif below[0] == 0:
            crossings.append(0.0)
        else:
            k = below[0]
            crossings.append(float(brentq(
                lambda s, i=i: bessel_arguments(case, [s])[1][i, 0] - level, t[k - 1], t[k],
                xtol=1e-9)))
    return crossings


def mark_time(ax, time, label):
    """Mark ``time`` (s) on the axes ``ax`` of a figure against time, once its curves and limits
    are drawn: a dashed grey vertical line with ``label`` beside it, at the highest height (a
    fraction of the axes) where no curve crosses the label, left of the line or else right of it
    (``figures.place_clear``; the time a Bessel argument falls below 1, say)."""
    ax.axvline(time, color="0.5", linewidth=0.8, linestyle="--")
    heights = np.linspace(0.92, 0.08, 22)
    for side, offset, align in ((-1, -4, "right"), (1, 4, "left")):
        text = ax.annotate(label, (time, heights[0]), xycoords=("data", "axes fraction"),
                           xytext=(offset, 0), textcoords="offset points", ha=align,
                           va="center", fontsize=9, color="0.3")
        if place_clear(text, [(time, h) for h in heights]) or side > 0:
            return text
        text.remove()


def arguments_figure(case, levels=(10.0, 1.0), labels=None, ylim=None, length_ticks=None,
                     samples=20_001):
    """The Bessel arguments z_i(t) of ``case`` on a log axis, one line per mode (``labels``, by
    default "mode i: z_i"), grey lines at ``levels`` and a dot with its time where a mode first
    falls below one, and a top axis of the length (ticks at ``length_ticks`` m). Returns the
    matplotlib Figure."""
    t = np.linspace(0.0, case.t_end, samples)
    _, z = bessel_arguments(case, t)
    L = case.schedule.length(t)
    labels = labels or [f"mode {i + 1}: $z_{i + 1}$" for i in range(case.n)]
    with matplotlib.rc_context(STYLE):
        fig = detached_figure(7.0, 3.8)
        ax = fig.subplots()
        for i, (colour, style) in zip(range(case.n), CYCLE, strict=False):
            ax.semilogy(t, z[i], color=colour, linestyle=style, linewidth=1.4, label=labels[i])
        for level in levels:
            ax.axhline(level, color="0.6", linewidth=0.8)
        for level in levels:
            for crossing in argument_crossings(case, level, samples):
                if crossing is not None:
                    ax.plot(crossing, level, marker="o", color="black", markersize=4)
                    ax.annotate(f"{crossing:.0f} s", (crossing, level),
                                textcoords="offset points", xytext=(-34, -12), fontsize=9)
        ax.set_xlim(0, case.t_end)
        ax.set_ylim(*(ylim or (min(levels) / 2, 2.5 * z.max())))
        ax.set_xlabel("time t (s)")
        ax.set_ylabel("Bessel argument $z_i$")
        order = np.argsort(L)
        top = ax.secondary_xaxis("top", functions=(lambda s: np.interp(s, t, L),
                                                   lambda y: np.interp(y, L[order], t[order])))
        top.set_xticks(_length_ticks(t, L) if length_ticks is None else length_ticks)
        top.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        top.set_xlabel("length L (m)")
        fig.legend(loc="outside lower center", ncol=3, fontsize=9)
    return fig

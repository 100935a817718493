"""Figs. 2-5 of the paper regenerated from a ``Comparison``, and the book's other figures.

Numerical solutions are solid, analytical ones dashed (as in the paper's captions), in shades of
grey with distinct dash patterns so the figures read in grey-scale."""

import matplotlib.pyplot as plt
import numpy as np

PAPER_FIGURE = {"uniform": 2, "exponential": 3, "square": 4, "tether": 5}
"""The paper's figure number for each of its cases."""

_WHERE = {"Beam": "tip deflection u(L, t)", "Tether": "midpoint deflection u(L/2, t)"}
_STYLE = {
    "numerical": dict(color="black", linestyle="-", linewidth=1.0),
    "exact": dict(color="0.65", linestyle=(0, (6, 2, 1, 2)), linewidth=2.0),
    "bessel": dict(color="0.45", linestyle=(0, (1, 1)), linewidth=1.6),
    "asymptotic": dict(color="0.3", linestyle="--", linewidth=1.0),
}
_LABEL = {
    "numerical": "numerical, coupled Eq. {eq} (n = {n})",
    "exact": "exact Eq. 29 (coupled)",
    "bessel": "exact uncoupled (Bessel, mpmath)",
    "asymptotic": "asymptotic, Eq. {asym}",
}
_EQUATIONS = {"uniform": ("7", "16"), "exponential": ("7", "22"), "square": ("7", "31"),
              "tether": ("35", "42")}


def _length_law(schedule):
    kind = type(schedule).__name__
    if kind == "Uniform":
        return f"L = {schedule.L0:g} m + ({schedule.V:g} m/s) t"
    if kind == "Exponential":
        return f"L = {schedule.L0:g} m exp({schedule.rate_constant:g} t / s)"
    return f"L² = {schedule.L0**2:g} m² + ({schedule.c:g} m²/s) t"


def _system(system):
    if type(system).__name__ == "Beam":
        return f"EI = {system.EI:g} N m², m = {system.m:g} kg/m"
    return f"m_s = {system.ms:g} kg, ρ = {system.rho:g} kg/m, Ω = {system.Omega:g} rad/s"


def parameters(case):
    """A one-line statement of the parameters of ``case``, for captions."""
    return (f"{_system(case.system)}; {_length_law(case.schedule)} for {case.t_end:g} s; "
            f"n = {case.n}, f(0) = ({', '.join(f'{x:g}' for x in case.f0)}) "
            f"{'m^(3/2)' if type(case.system).__name__ == 'Beam' else 'm'}")


def _label(kind, comparison):
    eq, asym = _EQUATIONS.get(comparison.case.name, ("7", "—"))
    if kind == "bessel" and comparison.case.name == "square":
        return "uncoupled Eq. 31 (exact)"
    return _LABEL[kind].format(eq=eq, asym=asym, n=comparison.numerical.f.shape[0])


def deflection_axes(ax, comparison, kinds, window=None):
    """Plot the deflections of the solutions ``kinds`` of ``comparison`` against time on ``ax``,
    inside ``window`` = (start, stop) if given."""
    for kind in kinds:
        solution = getattr(comparison, kind)
        if solution is None:
            continue
        keep = (slice(None) if window is None
                else (solution.t >= window[0]) & (solution.t <= window[1]))
        ax.plot(solution.t[keep], solution.deflection[keep], label=_label(kind, comparison),
                **_STYLE[kind])
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(f"{_WHERE[type(comparison.case.system).__name__]} (m)")
    ax.legend(loc="best", fontsize="small")


def error_axes(ax, comparison):
    """Plot |Δ deflection| between the solutions of ``comparison`` against time, log scale."""
    styles = (dict(color="black", linestyle="-"), dict(color="0.45", linestyle="--"),
              dict(color="0.2", linestyle=":"))
    for (label, error), style in zip(comparison.errors().items(), styles, strict=True):
        ax.semilogy(comparison.t_sampled, np.maximum(error, 1e-16), label=label, linewidth=1.0,
                    **style)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("|Δ deflection| (m)")
    ax.legend(loc="best", fontsize="small")


def paper_figure(comparison):
    """The paper's figure for ``comparison.case``: (a) the deflection over the whole deployment,
    numerical solid and asymptotic dashed, as in the paper; (b) the zoom ``comparison.window``
    with the exact uncoupled solution added; (c) the errors between the three."""
    fig, (whole, start, errors) = plt.subplots(3, 1, figsize=(7.5, 9.0), layout="constrained")
    deflection_axes(whole, comparison, ["numerical", "asymptotic"])
    whole.set_title("(a) whole deployment" if comparison.case.name != "tether"
                    else "(a) whole retrieval", fontsize="medium")
    deflection_axes(start, comparison, ["numerical", "exact", "bessel", "asymptotic"],
                    window=comparison.window)
    start.set_title("(b) zoom: {:g} s to {:g} s".format(*comparison.window), fontsize="medium")
    error_axes(errors, comparison)
    errors.set_title("(c) differences between the solutions", fontsize="medium")
    name = comparison.case.name
    fig.suptitle(f"Fig. {PAPER_FIGURE[name]} of the paper regenerated: {name} case\n"
                 f"{parameters(comparison.case)}", fontsize="medium")
    return fig

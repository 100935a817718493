"""Figs. 2-5 at their landmarks: how far apart the solutions of a ``Comparison`` are in the window
the figure zooms into (the first second of the beams, where the paper's curves coincide), on the
dense grid the figure is drawn from, and their values at the end of the run and at the numerical
peak. (The errors over the whole run, on the coarser grid, are ``accuracy.error_summary``'s.)"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Landmarks:
    """``window`` (start, stop) s and ``window_difference``, max |Bessel - numerical| / peak in
    it; ``window_bound``, the power of ten just above that difference (the form a page prints it
    in: its digits depend on the integrator); ``dense_difference``, max |asymptotic - numerical| /
    peak on the dense grid ``comparison.t``; ``end``, {"numerical", "bessel", "asymptotic": the
    deflection (m) at t_end}; ``peak`` (m) and ``peak_time`` (s) of the numerical deflection."""

    window: tuple
    window_difference: float
    window_bound: float
    dense_difference: float
    end: dict
    peak: float
    peak_time: float


def landmarks(comparison):
    """The ``Landmarks`` of ``comparison``."""
    c = comparison
    inside = c.bessel.t[(c.bessel.t >= c.window[0]) & (c.bessel.t <= c.window[1])]
    if not inside.size:
        raise ValueError(f"the comparison's Bessel solution has no time in its window {c.window}")
    window = float(np.abs(c.on(c.bessel, inside) - c.on(c.numerical, inside)).max() / c.peak)
    bound = 10.0 ** np.ceil(np.log10(window)) if window > 0 else 0.0
    dense = float(np.abs(c.asymptotic.deflection - c.numerical.deflection).max() / c.peak)
    end = {name: float(getattr(c, name).deflection[-1])
           for name in ("numerical", "bessel", "asymptotic")}
    peak_time = float(c.numerical.t[np.argmax(np.abs(c.numerical.deflection))])
    return Landmarks(tuple(c.window), window, float(bound), dense, end, c.peak, peak_time)

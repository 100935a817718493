"""Does the neglected coupling accumulate? The phase and amplitude drift of one mode of the coupled
(numerical) solution from the exact uncoupled one (Eqs. 15, 21, 41), the test of the paper's
second reason for the growing discrepancy of Figs. 2 and 3 (the error of neglecting A and B
"accumulates over time").

At each time the numerical state (f_i, ḟ_i) of the mode is matched by the uncoupled solution
through it, f_i = C_1(t) y_1 + C_2(t) y_2 (``analytical.osculating_constants``): the argument of
K = C_1 - i C_2 relative to K(0) is the phase offset of the coupled motion from the uncoupled one,
|K/K(0)| its amplitude ratio. Both are constant on the uncoupled solution itself (the control). A
secular drift shows as a trend of their means over each cycle of the beat between the mode and
its neighbour (the oscillation the neighbour forces in it, ``envelopes.cycle_means``); a local
error as an oscillation about a fixed mean, of a size that follows the coupling strength
(L̇/L)/ω_i = 1/z_i.
"""

from dataclasses import dataclass

import matplotlib
import numpy as np

from ..analytical import bessel_arguments, osculating_constants
from ..envelopes import cycle_means
from ..figures import CYCLE, STYLE, detached_figure
from .large_argument import mark_time


@dataclass(frozen=True)
class PhaseDrift:
    """The drift of ``mode`` of a comparison's numerical solution from the exact uncoupled one,
averaged over the beat cycles with mode ``neighbour``.

    On the numerical grid ``t`` (s): ``phase`` (rad) and ``amplitude`` (ratio), and ``z``, the
    mode's Bessel argument (1/z is the coupling strength). Per complete beat cycle resolved by at
    least ``min_points`` points: ``cycle_t`` (mean time, s), ``cycle_phase`` and
    ``cycle_amplitude`` (means). ``inside``: the points of ``t`` in those cycles; ``swing``: the
    abs offset of ``phase`` from the cycle means there (rad).

    Verdicts: ``drift``, the largest abs cycle-mean phase (rad); ``largest_swing`` (rad);
    ``amplitude_drift``, the largest abs(cycle-mean amplitude ratio - 1); ``control``, the largest
    change of the constants on the exact uncoupled solution itself (round-off)."""

    mode: int
    neighbour: int
    t: np.ndarray
    phase: np.ndarray
    amplitude: np.ndarray
    z: np.ndarray
    cycle_t: np.ndarray
    cycle_phase: np.ndarray
    cycle_amplitude: np.ndarray
    inside: np.ndarray
    swing: np.ndarray
    drift: float
    largest_swing: float
    amplitude_drift: float
    control: float

    @property
    def cycles(self):
        """The number of beat cycles resolved and averaged over."""
        return len(self.cycle_t)

    def tracking(self, start, stop):
        """The largest swing × z (rad) at the times in (``start``, ``stop``] s: constant if the
        oscillation follows the coupling strength 1/z."""
        t = self.t[self.inside]
        keep = (t > start) & (t <= stop)
        if not keep.any():
            raise ValueError(f"no resolved point in ({start:g}, {stop:g}] s")
        return float((self.swing * self.z[self.inside])[keep].max())


def phase_drift(comparison, mode=1, neighbour=2, min_points=20):
    """The ``PhaseDrift`` of ``mode`` of ``comparison.numerical`` from its exact uncoupled
    solution, averaged over the cycles of the beat with mode ``neighbour`` (the phase difference
    of the two modes, θ_j - θ_i with θ = z(0) - z radians since t = 0); cycles resolved by fewer
    than ``min_points`` points of the numerical grid are left out. The control runs on
    ``comparison.bessel``."""
    case = comparison.case
    for name, value in (("mode", mode), ("neighbour", neighbour)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) \
                or not 1 <= value <= case.n:
            raise ValueError(f"{name} must be an integer in [1, {case.n}], got {value!r}")
    if neighbour == mode:
        raise ValueError(f"neighbour must be another mode than mode {mode}")
    t = comparison.numerical.t
    _, z = bessel_arguments(case, t)
    control_phase, control_amplitude = osculating_constants(case, comparison.bessel, mode)
    control = max(np.abs(control_phase).max(), np.abs(control_amplitude - 1).max())
    phase, amplitude = osculating_constants(case, comparison.numerical, mode)
    i, j = mode - 1, neighbour - 1
    beat = (z[j, 0] - z[j]) - (z[i, 0] - z[i])
    cycle_t, (cycle_phase, cycle_amplitude), inside = cycle_means(
        t, np.abs(beat) / (2 * np.pi), phase, amplitude, min_points=min_points)
    if not len(cycle_t):
        raise ValueError(f"no beat cycle is resolved by {min_points} points of the grid")
    swing = np.abs(phase - np.interp(t, cycle_t, cycle_phase))[inside]
    return PhaseDrift(mode, neighbour, t, phase, amplitude, z[i], cycle_t, cycle_phase,
                      cycle_amplitude, inside, swing, float(np.abs(cycle_phase).max()),
                      float(swing.max()), float(np.abs(cycle_amplitude - 1).max()), float(control))


def phase_figure(drift, envelope=None, mark=None):
    """The phase offset of ``drift`` (a ``PhaseDrift``) against time: thin, with its mean over each
    beat cycle thick; ``envelope`` k adds the lines ±k/z (dotted, the coupling strength), ``mark``
    = (time in s, label) a dashed vertical line so labelled. Returns the matplotlib Figure (not
    pyplot's: a notebook shows it only where it is displayed or glued)."""
    with matplotlib.rc_context(STYLE):
        fig = detached_figure(7.0, 3.4)
        ax = fig.subplots()
        ax.plot(drift.t, drift.phase, color=CYCLE[0][0], linestyle=CYCLE[0][1], linewidth=0.6,
                label=f"phase offset of mode {drift.mode}, numerical − exact Bessel")
        ax.plot(drift.cycle_t, drift.cycle_phase, color="black", linestyle="-", linewidth=1.8,
                label=f"its mean over each beat cycle of modes {drift.mode} and "
                      f"{drift.neighbour}")
        if envelope is not None:
            for sign in (1, -1):
                ax.plot(drift.t, sign * envelope / drift.z, color="0.4", linestyle=(0, (1, 1.5)),
                        linewidth=1.2,
                        label=f"± {envelope:.2f}/z{chr(0x2080 + drift.mode)}" if sign > 0
                        else None)
        ax.set_xlim(drift.t[0], drift.t[-1])
        ax.set_xlabel("time t (s)")
        ax.set_ylabel("phase offset (rad)")
        fig.legend(loc="outside lower center", ncol=2)
        if mark is not None:
            mark_time(ax, *mark)
    return fig

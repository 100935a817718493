"""The data of Figs. 2-5: one case's numerical, exact-uncoupled and asymptotic solutions on shared
time grids, and the errors between them."""

from dataclasses import dataclass

import numpy as np

from .analytical import uncoupled
from .cases import Case, Solution
from .numerical import integrate, square_exact
from .paper import FIGURES
from .schedules import SquareLinear


@dataclass(frozen=True, eq=False)
class Comparison:
    """Solutions of ``case``: ``numerical`` (coupled Eq. 7 / 35) and ``asymptotic`` on the dense
    grid ``t``; ``bessel`` (exact uncoupled closed form) on the coarser grid ``t_sampled`` plus a
    dense grid in the ``window`` (start, stop) that Figs. 2-5 zoom into; ``exact`` (Eq. 29,
    square-linear case only) on ``t``."""

    case: Case
    t: np.ndarray
    t_sampled: np.ndarray
    window: tuple
    numerical: Solution
    asymptotic: Solution
    bessel: Solution
    exact: Solution | None

    def on(self, solution, t):
        """The deflection (m) of ``solution`` at times ``t``, which must be on its grid."""
        index = np.searchsorted(solution.t, t)
        if not np.array_equal(solution.t[index], t):
            raise ValueError("t must be times of the solution's own grid")
        return solution.deflection[index]

    def errors(self):
        """abs(Δ deflection) on ``t_sampled`` (m): a dict of arrays keyed "asymptotic - Bessel",
        "Bessel - numerical" and "asymptotic - numerical"."""
        t = self.t_sampled
        num, bes, asy = (self.on(s, t) for s in (self.numerical, self.bessel, self.asymptotic))
        return {"asymptotic - Bessel": np.abs(asy - bes), "Bessel - numerical": np.abs(bes - num),
                "asymptotic - numerical": np.abs(asy - num)}

    @property
    def peak(self):
        """The largest abs(deflection) of the numerical solution (m), the scale of relative
        errors."""
        return float(np.abs(self.numerical.deflection).max())


def first_time_above(t, values, level):
    """The first time of the grid ``t`` at which ``values`` exceed ``level`` (None if never)."""
    above = np.flatnonzero(np.asarray(values) > level)
    return float(t[above[0]]) if above.size else None


def dop853_agreement(case, stop=None, rtol=1e-10, points=401):
    """max |magnus - DOP853| / max |DOP853| of the deflection of ``case`` over [0, ``stop``]
    (default the whole run), both integrators at ``rtol``: the check each case page makes of the
    fast integrator ``compare`` uses (a short ``stop`` keeps DOP853 affordable on the beams)."""
    t = np.linspace(0.0, case.t_end if stop is None else stop, points)
    reference = integrate(case, t, method="DOP853", rtol=rtol).deflection
    fast = integrate(case, t, method="magnus", rtol=rtol).deflection
    return float(np.abs(fast - reference).max() / np.abs(reference).max())


def nearest_index(times, values):
    """The index of the time of ``times`` (sorted, at least two) nearest to each of ``values``."""
    index = np.clip(np.searchsorted(times, values), 1, len(times) - 1)
    left_nearer = np.abs(times[index - 1] - values) <= np.abs(times[index] - values)
    return np.where(left_nearer, index - 1, index)


def _snap(values, targets, tolerance):
    """``values`` with each one within ``tolerance`` of a time of ``targets`` (sorted) replaced by
    that time: merged grids then hold no times a rounding error apart."""
    nearest = targets[nearest_index(targets, values)]
    return np.where(np.abs(values - nearest) <= tolerance, nearest, values)


def compare(case, n_dense=20_001, n_sampled=301, window=None, n_window=401, method="magnus",
            rtol=1e-10, library="scipy", progress=False):
    """Solve ``case`` every way the paper does, on the grids Figs. 2-5 are drawn on.

    The numerical solution is ``integrate(case, t, method=method, rtol=rtol)``: by default the
    Magnus integrator (global error ≈ 1e-9 of the peak on the paper's cases; each case page checks
    it against DOP853). The exact Bessel forms are evaluated by ``library`` (scipy.special by
    default: it agrees with mpmath at 40 digits to 1e-12 of the envelope, and each case page
    checks it against mpmath).

    ``window`` defaults to the zoom window of the paper's figure of the case
    (``paper.FIGURES[case.name].window``), or the first 1 % of the case for other cases.
    ``progress``: progress bars for the integration and, with ``library="mpmath"``, the Bessel
    functions (on a terminal only). Returns a ``Comparison``; deflections in m, times in s.
    """
    t_sampled = np.linspace(0.0, case.t_end, n_sampled)
    figure = FIGURES.get(case.name)
    start, stop = window or (figure.window if figure else (0.0, case.t_end / 100))
    tolerance = 1e-9 * case.t_end   # times closer than this are one time
    window = _snap(np.linspace(*case.times([start, stop]), n_window), t_sampled, tolerance)
    dense = _snap(np.linspace(0.0, case.t_end, n_dense), np.union1d(t_sampled, window),
                  tolerance)
    t = np.union1d(np.union1d(dense, t_sampled), window)
    exact = square_exact(case, t) if isinstance(case.schedule, SquareLinear) else None
    return Comparison(case=case, t=t, t_sampled=t_sampled, window=(start, stop),
                      numerical=integrate(case, t, method=method, rtol=rtol, progress=progress),
                      asymptotic=uncoupled(case, t, form="asymptotic"),
                      bessel=uncoupled(case, np.union1d(window, t_sampled), form="bessel",
                                       library=library, progress=progress),
                      exact=exact)

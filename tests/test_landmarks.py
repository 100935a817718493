"""appendage.studies.landmarks: on a comparison made here with known deflections."""

from types import SimpleNamespace

import numpy as np
import pytest

from appendage.studies.landmarks import landmarks


def _solution(t, u):
    return SimpleNamespace(t=t, deflection=u)


def _comparison(window=(0.0, 1.0)):
    t = np.linspace(0.0, 10.0, 1001)  # dense grid
    coarse = np.union1d(np.linspace(0.0, 10.0, 11), np.linspace(0.0, 1.0, 101))
    numerical = np.sin(3 * t) * (1 + 0.1 * t)  # peak |u| near t = 9.95
    bessel = np.sin(3 * coarse) * (1 + 0.1 * coarse) + 3.2e-5 * (coarse <= 1.0) * coarse
    asymptotic = numerical + 0.02 * np.cos(t)
    peak = float(np.abs(numerical).max())

    def on(solution, times):
        return solution.deflection[np.searchsorted(solution.t, times)]

    return SimpleNamespace(t=t, window=window, numerical=_solution(t, numerical),
                           bessel=_solution(coarse, bessel), asymptotic=_solution(t, asymptotic),
                           peak=peak, on=on)


def test_the_landmarks_of_a_known_comparison():
    c = _comparison()
    marks = landmarks(c)
    # the Bessel solution is off by 3.2e-5 t in the window, 3.2e-5 at its end
    assert marks.window_difference == pytest.approx(3.2e-5 / c.peak, rel=1e-9)
    assert marks.window_bound == 10.0 ** np.ceil(np.log10(3.2e-5 / c.peak))
    assert marks.dense_difference == pytest.approx(0.02 / c.peak, rel=1e-3)  # |cos t| = 1 at 0
    assert marks.end == {"numerical": c.numerical.deflection[-1],
                         "bessel": c.bessel.deflection[-1],
                         "asymptotic": c.asymptotic.deflection[-1]}
    assert marks.peak == c.peak
    assert marks.peak_time == c.t[np.argmax(np.abs(c.numerical.deflection))]
    assert marks.window == (0.0, 1.0)


def test_an_empty_window_is_refused():
    with pytest.raises(ValueError, match="no time in its window"):
        landmarks(_comparison(window=(10.5, 11.0)))

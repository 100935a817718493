"""appendage.studies.phase_drift: the drift of the exact uncoupled solution is zero, and solutions
made here by hand from the Bessel pair of Eq. 15 with a known phase and amplitude (a linear
drift; an oscillation of size k/z_1) give them back."""

from types import SimpleNamespace

import numpy as np
import pytest
from scipy.special import jv, jvp, yv, yvp

import appendage as ap
from appendage.studies.phase_drift import phase_drift, phase_figure

# a beam deployed from 100 m to 200 m so that modes 1 and 2 beat ~50 times in 100 s, each beat
# sampled ~160 times, its rate changing by less than 2 % within a beat
EI = 1.15e7
CASE = ap.Case(ap.Beam(EI=EI, m=1.0), ap.Uniform(L0=100.0, V=1.0), [0.2, 0.03], [0.0, 0.0],
               t_end=100.0)
T = np.linspace(0.0, 100.0, 8001)


def _pair(t):
    """(y_1, y_2) = L^(1/2) (J_nu, Y_nu)(beta/L) of mode 1 (Eq. 15, written out here: beta =
    (EI lambda^4 / m V^2)^(1/2), nu = (1 + 4 B_11)^(1/2) / 2) and their time derivatives."""
    L = 100.0 + t
    beta = np.sqrt(EI) * ap.cantilever_roots(1)[0] ** 2
    nu = np.sqrt(1 + 4 * ap.beam_matrices(1)[1][0, 0]) / 2
    z, zdot = beta / L, -beta / L**2
    y = [np.sqrt(L) * Z(nu, z) for Z in (jv, yv)]
    ydot = [0.5 / np.sqrt(L) * Z(nu, z) + np.sqrt(L) * dZ(nu, z) * zdot
            for Z, dZ in ((jv, jvp), (yv, yvp))]
    return y, ydot


def _comparison(phase, ratio):
    """A comparison whose 'numerical' mode 1 is C_1 y_1 + C_2 y_2 with C_1 - i C_2 =
    K0 ratio(t) exp(i phase(t)) (its osculating constants by construction), mode 2 at rest."""
    (y1, y2), (d1, d2) = _pair(T)
    K = (0.3 + 0.4j) * ratio * np.exp(1j * phase)
    C1, C2 = K.real, -K.imag
    f = np.array([C1 * y1 + C2 * y2, 0 * T])
    fdot = np.array([C1 * d1 + C2 * d2, 0 * T])
    exact = ap.uncoupled(CASE, T, form="bessel", library="scipy")
    return SimpleNamespace(case=CASE, numerical=ap.Solution.of(CASE, T, f, fdot), bessel=exact)


def test_the_exact_uncoupled_solution_does_not_drift():
    exact = ap.uncoupled(CASE, T, form="bessel", library="scipy")
    drift = phase_drift(SimpleNamespace(case=CASE, numerical=exact, bessel=exact))
    # constant constants to the round-off of scipy's Bessel values (~1e-15 of the envelope)
    assert drift.cycles > 15 and drift.control < 1e-10
    assert drift.drift < 1e-10 and drift.largest_swing < 1e-10 and drift.amplitude_drift < 1e-10


def test_a_linear_drift_is_given_back():
    k, eps = 1e-3, 2e-4  # rad/s and 1/s
    drift = phase_drift(_comparison(k * T, 1 + eps * T))
    # the mean of a linear function over a cycle's points is its value at their mean time
    assert np.allclose(drift.cycle_phase, k * drift.cycle_t, rtol=0, atol=1e-11)
    assert np.allclose(drift.cycle_amplitude, 1 + eps * drift.cycle_t, rtol=0, atol=1e-11)
    assert drift.drift == pytest.approx(k * drift.cycle_t.max(), abs=1e-11)
    assert drift.amplitude_drift == pytest.approx(eps * drift.cycle_t.max(), abs=1e-11)
    assert drift.control < 1e-10
    # about the cycle means (interpolated linearly, so exactly) the phase does not swing, except
    # before the first and after the last mean, where the interpolation holds the end value
    inside = drift.t[drift.inside]
    ends = max(drift.cycle_t[0] - inside[0], inside[-1] - drift.cycle_t[-1])
    assert drift.largest_swing == pytest.approx(k * ends, rel=1e-9)


def test_an_oscillation_with_the_coupling_strength_is_tracked():
    _, z = ap.bessel_arguments(CASE, T)
    beat = (z[1, 0] - z[1]) - (z[0, 0] - z[0])
    s = 0.2  # rad: the phase swings by s / z_1 about a fixed mean
    drift = phase_drift(_comparison(s * np.sin(beat) / z[0], np.ones_like(T)))
    # over each beat cycle the sine averages out to its sampling error, far below the swing
    assert drift.drift < 0.05 * drift.largest_swing
    # swing x z_1 is s wherever the sine peaks: to the sampling of the peak and the mean removed
    for start, stop in ((20.0, 50.0), (70.0, 100.0)):
        assert drift.tracking(start, stop) == pytest.approx(s, rel=0.03)
    with pytest.raises(ValueError, match="no resolved point"):
        drift.tracking(200.0, 300.0)


def test_the_control_and_bad_input():
    """The exact uncoupled solution against itself: its osculating constants are constant, so
    the control is at round-off (bound 1e-12, as the case pages assert)."""
    exact = ap.uncoupled(CASE, T, form="bessel", library="scipy")
    comparison = SimpleNamespace(case=CASE, numerical=exact, bessel=exact)
    assert phase_drift(comparison).control < 1e-12
    for kwargs, message in (({"mode": 3}, "mode must be an integer in \\[1, 2\\]"),
                            ({"neighbour": 1}, "neighbour must be another mode"),
                            ({"min_points": 10_000}, "no beat cycle is resolved")):
        with pytest.raises(ValueError, match=message):
            phase_drift(comparison, **kwargs)


def test_the_figure():
    drift = phase_drift(_comparison(1e-3 * T, np.ones_like(T)))
    plain = phase_figure(drift)
    assert len(plain.axes[0].lines) == 2 and plain.axes[0].get_ylabel() == "phase offset (rad)"
    marked = phase_figure(drift, envelope=0.17, mark=(50.0, "$z_1$ = 1"))
    labels = [text.get_text() for text in marked.legends[0].texts]
    assert labels[-1] == "± 0.17/z₁" and len(marked.axes[0].lines) == 5  # ±k/z and the mark
    assert [t.get_text() for t in marked.axes[0].texts] == ["$z_1$ = 1"]

"""Amplitude envelopes of solutions, to test the paper's laws u ∝ L^(1/2) (beam, Eqs. 16b, 22b, 32)
and u ∝ L^(-1/4) (tether, Eqs. 42, 43).

``modal_amplitude`` gives each mode's adiabatic (WKB) amplitude from f and ḟ, ``fit_exponent``
the power of L that fits an amplitude, ``peak_envelope`` the local maxima of a deflection (a
second estimate that needs no model of the modes). ``modal_oscillation`` gives each mode's
amplitude and accumulated phase with the frequency of the case's own model, switches included
(``modal_frequency``), to split the difference of two models into amplitude and phase;
``phase_times`` a time grid evenly spaced in a mode's phase, ``log_length_times`` one evenly
spaced in ln L.
"""

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh
from scipy.signal import find_peaks
from scipy.stats import linregress

from . import validation
from .cases import Case, Solution


@dataclass(frozen=True, eq=False)
class ModalAmplitude:
    """Per-mode envelopes of a solution, each of shape (n, len(t)) except ``t`` and ``length``.

    ``omega``: instantaneous frequency ω_i = C_ii(L)^(1/2) (rad/s); ``slowness``: the WKB small
    parameter abs(L̇/L) / ω_i; ``modal``: a_i = (f_i² + (ḟ_i/ω_i)²)^(1/2), in the units of f_i;
    ``deflection``: a_i abs(φ_i(ξ_obs, L)), the amplitude of mode i's share of
    ``Solution.deflection`` (tip of a beam, midpoint of a tether), m.
    """

    t: np.ndarray
    length: np.ndarray
    omega: np.ndarray
    slowness: np.ndarray
    modal: np.ndarray
    deflection: np.ndarray


@dataclass(frozen=True)
class ExponentFit:
    """A power law amplitude ≈ exp(intercept) L^exponent fitted in log-log: ``exponent`` with its
    standard error ``stderr``, and ``max_deviation`` = max abs(ln amplitude - fit) (the largest
    relative departure of the amplitude from the power law, to first order)."""

    exponent: float
    stderr: float
    intercept: float
    max_deviation: float


def modal_amplitude(case, solution):
    """The adiabatic amplitude of each mode of ``solution`` (a solution of ``case``).

    a_i(t) = (f_i² + (ḟ_i/ω_i)²)^(1/2) with ω_i(t)² = C_ii(L) (Eq. 8c for a beam, Eq. 36c with
    T = 3 m_s Ω² L for a tether). Why it is smooth: where ω_i changes little over a period
    (abs(L̇/L) ≪ ω_i, the large Bessel arguments of Eqs. 15, 21, 41), the WKB solution of the
    mode's equation (Eq. 7 or 35 without coupling) is f_i ≈ Q(t) cos θ(t) with θ̇ = ω_i and Q
    slowly varying, so ḟ_i ≈ -Q ω_i sin θ and a_i ≈ Q: the oscillation cancels and a_i follows
    the envelope (Q ∝ L in Eqs. 16a, 22a, 31; Q ∝ L^(-1/4) in Eq. 42), with a ripple of relative
    size of order abs(L̇/L) / ω_i (``slowness``).

    In deflection units the share of mode i at the observed point is a_i abs(φ_i(ξ, L)): for a
    beam a_i L^(-1/2) abs(φ̂_i(1)) (Eqs. 5a, 6a), for a tether a_i abs(√2 sin(iπ/2)) (Eqs. 34a,
    34b), which vanishes for even i (a node at the midpoint).

    With a tip body (``Beam.has_tip_body``) the shapes are coupled through its inertia, and the
    modes are the frozen ones (``Beam.frozen_modes``, ω_i, V, Vᵀ(I + 𝕄)V = I): at each time
    q = Vᵀ(I + 𝕄) f and q̇ = Vᵀ(I + 𝕄) ḟ (the frozen modal coordinates, dV/dt neglected as the
    WKB ripple is), a_i = (q_i² + (q̇_i/ω_i)²)^(1/2), and the share of mode i at the tip is
    a_i abs(u of the shape V_i).

    Returns a ``ModalAmplitude``: a_i in the units of f_i (m^(3/2) for a beam, m for a tether),
    the deflection amplitudes in m, ω_i in rad/s.
    """
    if not isinstance(case, Case):
        raise ValueError(f"case must be an appendage Case, got {case!r}")
    if not isinstance(solution, Solution):
        raise ValueError(f"solution must be an appendage Solution, got {solution!r}")
    f, fdot = np.asarray(solution.f, dtype=float), np.asarray(solution.fdot, dtype=float)
    length = np.asarray(solution.length, dtype=float)
    if f.ndim != 2 or fdot.shape != f.shape or length.shape != (f.shape[1],):
        raise ValueError("solution must have f and fdot of shape (n, len(t)) and length of "
                         f"shape (len(t),); got {f.shape}, {fdot.shape}, {length.shape}")
    if not np.all(np.isfinite(length)) or np.any(length <= 0):
        raise ValueError("solution.length must be finite and > 0")
    n = f.shape[0]
    if getattr(case.system, "has_tip_body", False):
        return _frozen_mode_amplitude(case, solution, f, fdot, length)
    omega = np.sqrt(case.system.stiffness(length, n))
    slowness = np.abs(case.schedule.rate(solution.t) / length) / omega
    modal = np.hypot(f, fdot / omega)
    unit = np.eye(n)
    shape = np.array([case.system.displacement(np.outer(unit[i], np.ones_like(length)), length,
                                               case.system.observed_xi) for i in range(n)])
    return ModalAmplitude(t=np.asarray(solution.t, dtype=float), length=length, omega=omega,
                          slowness=slowness, modal=modal, deflection=modal * np.abs(shape))


def _frozen_mode_amplitude(case, solution, f, fdot, length):
    """``modal_amplitude`` of a beam with a tip body, in its frozen modes at each time."""
    beam, n = case.system, f.shape[0]
    omega, modal, shape = (np.empty(f.shape) for _ in range(3))
    for k, L in enumerate(length):
        omega[:, k], V = beam.frozen_modes(L, n)
        project = V.T @ (np.eye(n) + beam.tip_terms(n, L)[0])
        modal[:, k] = np.hypot(project @ f[:, k], project @ fdot[:, k] / omega[:, k])
        shape[:, k] = np.abs(beam.displacement(V, L, beam.observed_xi))
    slowness = np.abs(case.schedule.rate(solution.t) / length) / omega
    return ModalAmplitude(t=np.asarray(solution.t, dtype=float), length=length, omega=omega,
                          slowness=slowness, modal=modal, deflection=modal * shape)


def _positive_vector(name, values):
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a 1-D array of finite numbers > 0") from None
    if array.ndim != 1 or not np.all(np.isfinite(array)) or np.any(array <= 0):
        raise ValueError(f"{name} must be a 1-D array of finite numbers > 0")
    return array


def fit_exponent(length, amplitude):
    """The least-squares slope of ln(amplitude) against ln(length): the p of amplitude ∝ L^p that
    the paper predicts as 1/2 for a beam's deflection (Eqs. 16b, 22b, 32) and -1/4 for a
    tether's (Eqs. 42, 43). Both arrays 1-D, equal length ≥ 3, finite and > 0. Returns an
    ``ExponentFit`` (the exponent is dimensionless)."""
    length = _positive_vector("length", length)
    amplitude = _positive_vector("amplitude", amplitude)
    if amplitude.shape != length.shape:
        raise ValueError(f"amplitude must have the shape of length {length.shape}, "
                         f"got {amplitude.shape}")
    if length.size < 3:
        raise ValueError(f"length must have at least 3 points, got {length.size}")
    x, y = np.log(length), np.log(amplitude)
    if np.ptp(x) == 0:
        raise ValueError("length must take more than one value")
    fit = linregress(x, y)
    deviation = np.abs(y - (fit.intercept + fit.slope * x)).max()
    return ExponentFit(exponent=float(fit.slope), stderr=float(fit.stderr),
                       intercept=float(fit.intercept), max_deviation=float(deviation))


def peak_envelope(t, deflection):
    """(t_k, abs(u(t_k))) at the local maxima of abs(deflection) (``scipy.signal.find_peaks``):
    the envelope of a deflection without any model of its modes, as two 1-D arrays in the units
    of ``t`` and ``deflection`` (s and m). The samples must resolve the oscillation (several
    points per period of the fastest mode that matters)."""
    try:
        t = np.asarray(t, dtype=float)
        u = np.asarray(deflection, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("t and deflection must be 1-D arrays of finite numbers") from None
    if t.ndim != 1 or t.size < 3 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise ValueError("t must be a strictly increasing 1-D array of at least 3 finite times")
    if u.shape != t.shape or not np.all(np.isfinite(u)):
        raise ValueError(f"deflection must be finite, of the shape of t {t.shape}")
    peaks, _ = find_peaks(np.abs(u))
    return t[peaks], np.abs(u[peaks])


@dataclass(frozen=True, eq=False)
class ModalOscillation:
    """Each mode of a solution as an oscillation Q_i cos θ_i, arrays of shape (n, len(t)) except
    ``t`` and ``length``: ``omega``, the instantaneous frequency of the case's own model
    (``modal_frequency``, rad/s); ``amplitude`` a_i = (f_i² + (ḟ_i/ω_i)²)^(1/2) (units of f_i);
    ``phase`` θ_i, the angle of (f_i, -ḟ_i/ω_i) unwrapped along t (rad)."""

    t: np.ndarray
    length: np.ndarray
    omega: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray


def modal_frequency(case, t, n=None):
    """ω_i(t) (rad/s), shape (n, len(t)), the frequency of mode i frozen at time t in the case's own
    model: ω_i² = C_ii(L) (Eq. 8c; Eq. 36c with T = 3 m_s Ω² L) plus the diagonal that the
    system's switches add to C, K0_ii - (L̈/L)(E_ii + j_i/L^p) (``axial_force_terms``; zero in
    the paper's model, where this is ``modal_amplitude``'s ω_i). ``n`` defaults to the case's.
    With a tip body (``Beam.has_tip_body``) the shapes are coupled through its inertia 𝕄, and ω_i
    are the frozen frequencies, ascending: Λ + K0 - (L̈/L)(E + j/L^p + H_N) with the mass matrix
    I + 𝕄 (``Beam.tip_terms``), solved by scipy.linalg.eigh at each time.
    A ValueError if some ω_i² ≤ 0 (an axial compression beyond the stiffness of that mode)."""
    if not isinstance(case, Case):
        raise ValueError(f"case must be an appendage Case, got {case!r}")
    n = case.n if n is None else validation.count("n", n, 50)
    t = case.times(t)
    L = case.schedule.length(t)
    if getattr(case.system, "has_tip_body", False):
        square = _tip_body_square(case, t, L, n)
    else:
        square = _diagonal_square(case, t, L, n)
    if np.any(square <= 0):
        raise ValueError(f"the frozen stiffness of a mode is <= 0 (min ω² = {square.min():.3g} "
                         "1/s²): the axial force exceeds it; there is no oscillation to measure")
    return np.sqrt(square)


def _diagonal_square(case, t, L, n):
    """ω_i² of ``modal_frequency`` without a tip body: the diagonal of the frozen stiffness."""
    square = case.system.stiffness(L, n)
    if not case.system.is_paper_model:
        E, j, K0 = case.system.axial_force_terms(n)
        _, p = case.system.stiffness_law(n)
        relative = case.schedule.acceleration(t) / L
        square = (square + np.diag(K0)[:, None] - np.outer(np.diag(E), relative)
                  - np.outer(j, relative / L**p))
    return square


def _tip_body_square(case, t, L, n):
    """ω_i² of ``modal_frequency`` with a tip body: the frozen eigenvalues, shape (n, len(t))."""
    E, j, K0 = case.system.axial_force_terms(n)
    _, p = case.system.stiffness_law(n)
    relative = case.schedule.acceleration(t) / L
    square = np.empty((n, len(t)))
    for k, (length, r) in enumerate(zip(L, relative, strict=True)):
        mass, *_, axial = case.system.tip_terms(n, length)
        stiffness = (np.diag(case.system.stiffness(length, n)) + K0
                     - r * (E + np.diag(j) / length**p + axial))
        square[:, k] = eigh(stiffness, np.eye(n) + mass, eigvals_only=True)
    return square


def modal_oscillation(case, solution):
    """Amplitude and accumulated phase of each mode of ``solution`` (a solution of ``case``).

    With f_i ≈ Q_i cos θ_i and ḟ_i ≈ -Q_i ω_i sin θ_i (WKB, as in ``modal_amplitude``), the point
    (f_i, -ḟ_i/ω_i) turns at the rate ω_i on a circle of radius Q_i: its radius is the amplitude,
    its angle, unwrapped along t (``numpy.unwrap``, starting in (-π, π]), the phase. ω_i is the
    frequency of the case's own model (``modal_frequency``), so that a model with a stiffer or
    softer mode is measured without the ripple that a wrong ω would leave. Two solutions on the
    same times then differ in amplitude by the ratio of their a_i and in phase by the difference
    of their θ_i. Unwrapping needs samples that advance each phase by less than π, e.g.
    ``phase_times`` with enough samples.

    Returns a ``ModalOscillation``: amplitudes in the units of f_i (m^(3/2) for a beam, m for a
    tether), phases in rad, ω_i in rad/s.
    """
    if not isinstance(solution, Solution):
        raise ValueError(f"solution must be an appendage Solution, got {solution!r}")
    f, fdot = np.asarray(solution.f, dtype=float), np.asarray(solution.fdot, dtype=float)
    if f.ndim != 2 or fdot.shape != f.shape or np.shape(solution.t) != (f.shape[1],):
        raise ValueError("solution must have f and fdot of shape (n, len(t)); got "
                         f"{f.shape}, {fdot.shape}, len(t) = {np.size(solution.t)}")
    omega = modal_frequency(case, solution.t, f.shape[0])
    return ModalOscillation(t=np.asarray(solution.t, dtype=float),
                            length=np.asarray(solution.length, dtype=float), omega=omega,
                            amplitude=np.hypot(f, fdot / omega),
                            phase=np.unwrap(np.arctan2(-fdot / omega, f), axis=1))

def log_length_times(case, samples, fine=200_001):
    """``samples`` times in [0, t_end] (first 0, last t_end) at which ln L(t) is evenly spaced:
    the grid on which the amplitude laws, powers of L, are fitted. L(t) is tabulated at ``fine``
    times evenly spaced in t and inverted by interpolation (L is monotonic under every length
    law). Returns the times (s), a 1-D array of ``samples`` entries."""
    if not isinstance(case, Case):
        raise ValueError(f"case must be an appendage Case, got {case!r}")
    samples = validation.count("samples", samples, 10**8)
    if samples < 2:
        raise ValueError(f"samples must be at least 2, got {samples}")
    fine = validation.count("fine", fine, 10**8)
    if fine < 3:
        raise ValueError(f"fine must be at least 3, got {fine}")
    t = np.linspace(0.0, case.t_end, fine)
    length = case.schedule.length(t)
    order = np.argsort(length)
    times = np.interp(np.geomspace(length[0], length[-1], samples), length[order], t[order])
    times[0], times[-1] = 0.0, case.t_end
    return times


def phase_times(case, samples, mode=1, fine=200_001):
    """``samples`` times in [0, t_end] (first 0, last t_end) at which the bare phase of ``mode``,
    ∫_0^t ω_i dt with ω_i = C_ii(L)^(1/2) (the paper's Eq. 8c or Eq. 36c with T = 3 m_s Ω² L), is
    evenly spaced: a grid on which every mode's phase advances by the same angle per sample
    (ω_j/ω_i is constant), dense where the appendage is short and stiff. The phase is integrated
    by the trapezoid rule on a fine grid (``fine`` points evenly spaced in t, and as many
    geometrically spaced towards each end, where ω changes fastest) and inverted by
    interpolation. Returns the times (s), a 1-D array of ``samples`` entries."""
    if not isinstance(case, Case):
        raise ValueError(f"case must be an appendage Case, got {case!r}")
    samples = validation.count("samples", samples, 10**8)
    if samples < 2:
        raise ValueError(f"samples must be at least 2, got {samples}")
    mode = validation.count("mode", mode, 50)
    fine = validation.count("fine", fine, 10**8)
    if fine < 3:
        raise ValueError(f"fine must be at least 3, got {fine}")
    ends = np.geomspace(1e-9 * case.t_end, case.t_end, fine)
    t = np.unique(np.concatenate([np.linspace(0.0, case.t_end, fine), ends, case.t_end - ends]))
    t = t[(t >= 0.0) & (t <= case.t_end)]
    omega = np.sqrt(case.system.stiffness(case.schedule.length(t), mode)[mode - 1])
    phase = np.concatenate([[0.0], np.cumsum((omega[1:] + omega[:-1]) / 2.0 * np.diff(t))])
    times = np.interp(np.linspace(0.0, phase[-1], samples), phase, t)
    times[0], times[-1] = 0.0, case.t_end
    return times


def phase_average(phase, values, span=2 * np.pi):
    """The running mean of ``values`` over a window of ``span`` radians of ``phase`` centred on
    each sample: ∫ values dθ over the window θ in [θ_k - span/2, θ_k + span/2] ∩ [θ_0, θ_end],
    divided by the window's width, by the trapezoid rule in θ (the samples need not be evenly
    spaced in θ). Near the ends the window is cut to the samples there are. With span = 2π of a
    mode's phase (``modal_oscillation``) it removes that mode's ripple at θ and 2θ from an
    amplitude ratio or a phase difference, keeping the slow part. ``phase`` must increase
    strictly; both 1-D arrays of one length ≥ 2. Returns the means, of the shape and in the units
    of ``values``."""
    try:
        theta = np.asarray(phase, dtype=float)
        y = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("phase and values must be 1-D arrays of finite numbers") from None
    if theta.ndim != 1 or theta.size < 2 or not np.all(np.isfinite(theta)) \
            or np.any(np.diff(theta) <= 0):
        raise ValueError("phase must be a strictly increasing 1-D array of at least 2 finite "
                         "numbers")
    if y.shape != theta.shape or not np.all(np.isfinite(y)):
        raise ValueError(f"values must be finite, of the shape of phase {theta.shape}")
    span = validation.positive("span", span)
    integral = np.concatenate([[0.0], np.cumsum((y[1:] + y[:-1]) / 2 * np.diff(theta))])
    low = np.clip(theta - span / 2, theta[0], theta[-1])
    high = np.clip(theta + span / 2, theta[0], theta[-1])
    # ∫ from θ_0 to x, linear between samples (exact for the trapezoid rule's interpolant)
    def primitive(x):
        k = np.clip(np.searchsorted(theta, x, side="right") - 1, 0, theta.size - 2)
        s = x - theta[k]
        slope = (y[k + 1] - y[k]) / (theta[k + 1] - theta[k])
        return integral[k] + y[k] * s + slope * s**2 / 2
    return (primitive(high) - primitive(low)) / (high - low)


def cycle_means(t, cycles, *values, min_points=20):
    """Means over each complete cycle: ``cycles`` (same shape as ``t``) counts cycles of some
    phase since t = 0 (phase / 2π); the last, unfinished cycle and cycles the grid resolves by
    fewer than ``min_points`` points are left out. Returns (mean time of each cycle, the means of
    each of ``values`` per cycle, the mask of the points of ``t`` inside the cycles kept)."""
    cycle = np.floor(cycles).astype(int)
    complete = cycle < cycle.max()
    count = np.bincount(cycle[complete])
    resolved = count >= min_points
    with np.errstate(invalid="ignore", divide="ignore"):
        means = [np.bincount(cycle[complete], weights=v[complete]) / count for v in (t, *values)]
    inside = complete & resolved[np.minimum(cycle, len(count) - 1)]
    return means[0][resolved], [m[resolved] for m in means[1:]], inside

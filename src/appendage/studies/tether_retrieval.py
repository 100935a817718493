"""The exponential retrieval of a tether, L = L_o e^(-ct) (Eqs. 37-43 and Fig. 5 of the paper): the
Bessel solution of the uncoupled Eq. 40a, its large-argument form, and what the text's choices of
initial velocity and observation point do to the comparison of Fig. 5.

In τ = (L_o/L)^(1/2) = e^(ct/2) (Eq. 38) the uncoupled Eq. 35 is Eq. 40a,
τ² f'' - τ f' + (λ_i² τ² - 4 h_i) f = 0, with λ_i = (2/c) iπΩ (3 m_s / ρ L_o)^(1/2) and
h_i = i²π²/3 (Eq. 40b); Eq. 41, f_i = τ [C_1 J_ν(λ_i τ) + C_2 Y_ν(λ_i τ)] with
ν_i = (1 + 4 h_i)^(1/2), solves it, and Eq. 42 replaces J_ν, Y_ν by their large-argument forms:
f_i = τ^(1/2) D_i cos(λ_i τ + Ψ_i).

    eq40a_residual        |Eq. 40a| / Σ |its terms| for a function of τ (mpmath derivatives)
    eq41, without_tau     Eq. 41 with constants C_1, C_2; the control J_ν(λτ) without the factor τ
    eq41_check            the largest residual of Eq. 41 in Eq. 40a and the smallest of the control
    hankel_shift          (4ν² - 1)/(8λτ): the phase the first neglected Hankel term shifts by
    modulus               M_ν(z) = (J_ν² + Y_ν²)^(1/2), the envelope of Eq. 41's Bessel functions
    envelope_exponents    the power p of τ by which the exact envelope τ M_ν(λτ) grows over a run
    asymptotic_closed_form  Eq. 42 with D_i, Ψ_i fitted to f_i(0), ḟ_i(0), in closed form
    initial_velocity      the text's ḟ(0) = (c/2) f(0) against another, e.g. the phase-free c/4
    without_mode          the midpoint deflection with one mode's initial conditions removed
    retrieval_error       asymptotic - numerical on the dense grid, and each difference by stretches
    late_amplitudes       the largest |u(L/2)| of each solution over the end of the run
    initial_table         the initial conditions as a table; hankel_table, exponent_table and
    end_table             the page's other tables (InitialVelocity, RetrievalError: their own)

(The generic residual of the Bessel closed forms of every case is ``closed_forms``'s; the checks
here are the tether's own.)
"""

from dataclasses import dataclass, replace
from functools import partial
from types import SimpleNamespace

import mpmath
import numpy as np

from ..analytical import bessel_arguments, uncoupled
from ..cases import Case
from ..display import markdown_table
from ..numerical import integrate
from ..schedules import Exponential
from ..systems import Tether
from .accuracy import error_summary


def _check(case, paper_model=False):
    if not (isinstance(case.system, Tether) and isinstance(case.schedule, Exponential)
            and case.schedule.rate_constant < 0):
        raise ValueError("case must be a Tether retrieved exponentially (an Exponential schedule "
                         f"with rate_constant < 0, Eq. 37), got {case.system!r} under "
                         f"{case.schedule!r}")
    if paper_model and not case.system.is_paper_model:
        raise ValueError("case.system must be the paper's model (every switch off): Eqs. 40-41 "
                         "hold for the uniform tension T = 3 ms Omega^2 L")


def _tau_end(case):
    return float(np.sqrt(case.schedule.L0 / case.schedule.length(case.t_end)))


def eq40a_residual(f, tau, lam, h):
    """The relative residual of Eq. 40a for the function ``f`` of τ (callable on mpmath numbers) at
    ``tau``: |τ² f'' - τ f' + (λ² τ² - 4h) f| / (|τ² f''| + |τ f'| + |(λ² τ² - 4h) f|), with
    f', f'' by ``mpmath.diff`` at the current mpmath precision. Of the order of that precision
    (10^-dps) for a solution, far larger for a function that is not one."""
    x, lam, h = mpmath.mpf(tau), mpmath.mpf(lam), mpmath.mpf(h)
    if not x > 0:
        raise ValueError(f"tau must be > 0 (tau = (L_o/L)^(1/2)), got {tau!r}")
    d0, d1, d2 = (mpmath.diff(f, x, k) for k in (0, 1, 2))
    terms = (x**2 * d2, -x * d1, (lam**2 * x**2 - 4 * h) * d0)
    return abs(sum(terms)) / sum(abs(term) for term in terms)


def eq41(tau, nu, lam, constants=("0.7", "-0.3")):
    """Eq. 41, τ [C_1 J_ν(λτ) + C_2 Y_ν(λτ)], by mpmath, with (C_1, C_2) = ``constants``."""
    z = mpmath.mpf(lam) * tau
    c1, c2 = (mpmath.mpf(k) for k in constants)
    return tau * (c1 * mpmath.besselj(nu, z) + c2 * mpmath.bessely(nu, z))


def without_tau(tau, nu, lam):
    """The control of ``eq41_check``: J_ν(λτ) alone, without the factor τ of Eq. 41."""
    return mpmath.besselj(nu, mpmath.mpf(lam) * tau)


@dataclass(frozen=True)
class Eq41Check:
    """Eq. 41 (``eq41``, constants 0.7 and -0.3) put into Eq. 40a for each mode at each of ``taus``:
    ``residual``, the largest relative residual (``eq40a_residual``), and ``control``, the
    smallest of J_ν(λτ) without the factor τ (``without_tau``), which must fail."""

    residual: float
    control: float
    taus: tuple


def eq41_check(case, taus=None, dps=30):
    """The ``Eq41Check`` of the paper's tether ``case`` at ``taus`` (default 1, 1.7 and τ at
    t_end), with ν_i = (1 + 4 h_i)^(1/2), h_i = i²π²/3 (Eq. 40b) computed in mpmath at ``dps``
    digits and λ_i from ``bessel_arguments``."""
    _check(case, paper_model=True)
    taus = (1, "1.7", _tau_end(case)) if taus is None else tuple(taus)
    _, z = bessel_arguments(case, [0.0])
    residuals, controls = [], []
    with mpmath.workdps(dps):
        for i in range(case.n):
            h = mpmath.mpf(i + 1) ** 2 * mpmath.pi**2 / 3
            nu, lam = mpmath.sqrt(1 + 4 * h), mpmath.mpf(z[i, 0])
            for x in (mpmath.mpf(x) for x in taus):
                residuals.append(eq40a_residual(partial(eq41, nu=nu, lam=lam), x, lam, h))
                controls.append(eq40a_residual(partial(without_tau, nu=nu, lam=lam), x, lam, h))
    return Eq41Check(float(max(residuals)), float(min(controls)), taus)


def hankel_shift(case, t):
    """(ν, z, shift): the orders ν_i (n,) and arguments z_i = λ_i τ (n, len(t)) of Eq. 41 at times
    ``t`` (s), and shift = (4ν² - 1)/(8z) (rad), the phase correction of the first neglected term
    of the Hankel expansion (DLMF 10.17.3; the phase of J_ν + iY_ν is
    z - (ν/2 + 1/4)π + shift + O(z⁻³), DLMF 10.18.18). Its change over a run is a phase error of
    Eq. 42 that no choice of D_i, Ψ_i removes."""
    _check(case)
    nu, z = bessel_arguments(case, t)
    return nu, z, (4 * nu**2 - 1)[:, None] / (8 * z)


def initial_table(case):
    """The modal initial conditions of the tether ``case``, a row per mode: f_io (m), ḟ_i(0) (m/s)
    and (c/2) f_io (m/s), the text's choice, each to 4 significant digits. Returns the
    ``markdown_table``."""
    _check(case)
    text = -case.schedule.rate_constant / 2 * case.f0
    rows = [[i + 1, *(f"{x:.3e}" for x in values)]
            for i, values in enumerate(zip(case.f0, case.fdot0, text, strict=True))]
    return markdown_table(["mode", "$f_{io}$ (m)", r"$\dot f_i(0)$ (m/s)", "$(c/2)f_{io}$ (m/s)"],
                          rows)


def hankel_table(case):
    """The Bessel functions of Eq. 41 over the run, a row per mode: λ_i and h_i = i²π²/3 (Eq. 40b),
    ν_i and ν_i², the arguments λ_i τ at the start and the end, and ``hankel_shift`` there (rad),
    to the digits of the page. Returns the ``markdown_table``."""
    nu, z, shift = hankel_shift(case, [0.0, case.t_end])
    h = np.arange(1, case.n + 1) ** 2 * np.pi**2 / 3
    end = f"{case.t_end:g} s"
    rows = [[i + 1, f"{z[i, 0]:.4f}", f"{h[i]:.4f}", f"{nu[i]:.4f}", f"{nu[i] ** 2:.3f}",
             f"{z[i, 0]:.3f}", f"{z[i, 1]:.3f}", f"{shift[i, 0]:.4f}", f"{shift[i, 1]:.4f}"]
            for i in range(case.n)]
    return markdown_table(["mode i", r"$\lambda_i$", "$h_i$", r"$\nu_i$", r"$\nu_i^2$",
                           r"$\lambda_i\tau(0)$", rf"$\lambda_i\tau$({end})", "shift at 0 s (rad)",
                           f"shift at {end} (rad)"], rows)


def modulus(nu, z):
    """M_ν(z) = (J_ν(z)² + Y_ν(z)²)^(1/2) by mpmath at its current precision (an mpf): the
    envelope of every C_1 J_ν + C_2 Y_ν of unit |C_1 - i C_2|, ~ (2/πz)^(1/2) for large z."""
    z = mpmath.mpf(z)
    if not z > 0:
        raise ValueError(f"z must be > 0, got {z!r}")
    return mpmath.sqrt(mpmath.besselj(nu, z) ** 2 + mpmath.bessely(nu, z) ** 2)


def envelope_exponents(case, dps=30):
    """The exponent p_i (n floats) with which the envelope τ M_ν(λ_i τ) of each mode's exact
    solution (Eq. 41) grows over the run of ``case``: p = ln[τ_e M_ν(λτ_e) / M_ν(λ)] / ln τ_e,
    τ_e = τ(t_end), τ(0) = 1; M by mpmath at ``dps`` digits. The large-argument form (Eq. 42) says
    1/2; (2/πλτ)^ν would give 1 - ν."""
    _check(case)
    nu, z = bessel_arguments(case, [0.0])
    tau_end = _tau_end(case)
    exponents = []
    with mpmath.workdps(dps):
        for order, lam in zip(nu, z[:, 0], strict=True):
            order, lam = mpmath.mpf(order), mpmath.mpf(lam)
            growth = tau_end * modulus(order, lam * tau_end) / modulus(order, lam)
            exponents.append(float(mpmath.log(growth) / mpmath.log(tau_end)))
    return np.array(exponents)


def exponent_table(exponents, nu):
    """The envelope's power of τ, a row per mode: ``exponents`` (``envelope_exponents``, 5
    decimals) against what Eq. 42 printed with (2/πλ_iτ)^ν_i would give, 1 - ν_i (``nu``, the
    orders), and what a prefactor (L_o/L)^(1/2) in Eq. 43 would give, 1. Returns the
    ``markdown_table``."""
    if np.shape(exponents) != np.shape(nu):
        raise ValueError(f"exponents and nu must have one value per mode, got shapes "
                         f"{np.shape(exponents)} and {np.shape(nu)}")
    rows = [[i + 1, f"{p:.5f}", f"{1 - v:.5f}", "1"]
            for i, (p, v) in enumerate(zip(exponents, nu, strict=True))]
    return markdown_table(["mode", r"exact envelope of Eq. 41, $\tau^p$: $p$",
                           r"with $(2/\pi\lambda_i\tau)^{\nu_i}$ in Eq. 42: $1 - \nu_i$",
                           r"with a prefactor $(L_o/L)^{1/2}$ in Eq. 43"], rows)


def asymptotic_closed_form(case, t):
    """Eq. 42 through the initial conditions in closed form: with θ_i = λ_i (τ - 1) and
    dτ/dt = (c/2) τ, f_i = τ^(1/2) [f_io cos θ_i + (ḟ_io - (c/4) f_io) / (λ_i c/2) sin θ_i]
    (shape (n, len(t)), m): f_io τ^(1/2) cos θ_i for ḟ_io = (c/4) f_io, with the extra
    sin θ_i / (2 λ_i) for the text's (c/2) f_io."""
    _check(case)
    c = -case.schedule.rate_constant
    _, z = bessel_arguments(case, [0.0])
    lam = z[:, :1]
    tau = np.exp(c * case.times(t) / 2)
    theta = lam * (tau - 1)
    sine = (case.fdot0 - c / 4 * case.f0)[:, None] / (lam * c / 2)
    return np.sqrt(tau) * (case.f0[:, None] * np.cos(theta) + sine * np.sin(theta))


@dataclass(frozen=True)
class InitialVelocity:
    """The ``comparison``'s case restarted with ḟ_i(0) = ``ratio`` f_io (``case``): its
    ``asymptotic`` and ``numerical`` (DOP853, rtol 1e-9) solutions on the comparison's dense grid;
    ``error``, max |asymptotic - numerical| / its own peak; ``reference_error``, the same for the
    comparison; ``motion_change``, max |its numerical - the comparison's| / the comparison's
    peak."""

    case: Case
    asymptotic: object
    numerical: object
    error: float
    reference_error: float
    motion_change: float

    def table(self, label, reference="the text's"):
        """The two initial velocities as a table: ``reference`` (the comparison's ḟ(0)) and
        ``label`` (this one's), each with max |asymptotic - numerical| / peak, and this one's
        change of the numerical midpoint deflection / the comparison's peak (2 decimals of a
        percent). Returns the ``markdown_table``."""
        return markdown_table(
            [r"$\dot f_i(0)$", r"max $\lvert$asymptotic - numerical$\rvert$ / peak",
             r"change of the numerical $u(L/2)$ / peak"],
            [[reference, f"{100 * self.reference_error:.2f} %", ""],
             [label, f"{100 * self.error:.2f} %", f"{100 * self.motion_change:.2f} %"]])


def initial_velocity(comparison, ratio, rtol=1e-9):
    """The ``InitialVelocity`` of the tether ``comparison`` for ḟ(0) = ``ratio`` f(0) (1/s), e.g.
    c/4, the phase-free choice for Eq. 42's amplitude τ^(1/2) (the text's c/2 is phase-free for
    a prefactor τ)."""
    case = comparison.case
    _check(case)
    ratio = float(ratio)
    if not np.isfinite(ratio):
        raise ValueError(f"ratio must be a finite number (1/s), got {ratio!r}")
    variant = replace(case, fdot0=ratio * case.f0, name=f"{case.name}, fdot = {ratio:g} f")
    t = comparison.t
    asymptotic = uncoupled(variant, t, form="asymptotic")
    numerical = integrate(variant, t, method="DOP853", rtol=rtol)
    reference = comparison.numerical.deflection
    return InitialVelocity(
        variant, asymptotic, numerical,
        float(np.abs(asymptotic.deflection - numerical.deflection).max()
              / np.abs(numerical.deflection).max()),
        float(np.abs(comparison.asymptotic.deflection - reference).max() / comparison.peak),
        float(np.abs(numerical.deflection - reference).max() / comparison.peak))


def without_mode(comparison, mode=2, rtol=1e-9):
    """(numerical, asymptotic): how much the midpoint deflection of the tether ``comparison``
    changes, max |Δu(L/2)| / peak over the dense grid, when ``mode`` starts at rest
    (f_mode(0) = ḟ_mode(0) = 0); numerical by DOP853 at ``rtol``. An even mode has no weight at
    the midpoint (φ_i(1/2) = √2 sin(iπ/2)), so the uncoupled solution does not change, and what
    the numerical one does is the coupling's."""
    case = comparison.case
    _check(case)
    if isinstance(mode, bool) or not isinstance(mode, (int, np.integer)) \
            or not 1 <= mode <= case.n:
        raise ValueError(f"mode must be an integer in [1, {case.n}], got {mode!r}")
    keep = np.arange(1, case.n + 1) != mode
    variant = replace(case, f0=case.f0 * keep, fdot0=case.fdot0 * keep,
                      name=f"{case.name}, f_{mode}(0) = 0")
    t = comparison.t
    numerical = integrate(variant, t, method="DOP853", rtol=rtol).deflection
    asymptotic = uncoupled(variant, t, form="asymptotic").deflection
    return (float(np.abs(numerical - comparison.numerical.deflection).max() / comparison.peak),
            float(np.abs(asymptotic - comparison.asymptotic.deflection).max() / comparison.peak))


@dataclass(frozen=True)
class RetrievalError:
    """``dense``: an ``accuracy.ErrorSummary`` of asymptotic - numerical on the comparison's dense
    grid (relative to the peak, first times above each level); ``stretches``:
    {(start, stop): {difference: its largest value / peak over start <= t <= stop}} for each
    difference of ``Comparison.errors`` on ``t_sampled``, of ``points`` times."""

    dense: object
    stretches: dict
    points: int

    def table(self):
        """The error as a table: a row for the whole run on the dense grid (the largest
        asymptotic - numerical and the first times above each level, whole seconds or 'never'),
        then a row per stretch with the largest of each difference on ``t_sampled`` (``points``
        times), 2 decimals of a percent. Returns the ``markdown_table``."""
        d, differences = self.dense, list(next(iter(self.stretches.values())))
        first = ["never" if d.first[k] is None else f"{d.first[k]:.0f} s" for k in d.first]
        rows = [["whole run (dense grid)",
                 *(f"{100 * d.max:.2f} %" if k == d.label else "" for k in differences),
                 *first]]
        rows += [[f"{lo:g}–{hi:g} s ({self.points} points)",
                  *(f"{100 * v:.2f} %" for v in maxima.values()), *([""] * len(first))]
                 for (lo, hi), maxima in self.stretches.items()]
        return markdown_table(["largest / peak over", *differences,
                               *(f"first > {100 * k:g} %" for k in d.first)], rows)


def retrieval_error(comparison, stretches, levels=(0.01, 0.10)):
    """The ``RetrievalError`` of a ``comparison``; ``stretches`` are (start, stop) pairs (s) within
    [0, t_end], ``levels`` fractions of the peak."""
    label = "asymptotic - numerical"
    difference = np.abs(comparison.asymptotic.deflection - comparison.numerical.deflection)
    dense = SimpleNamespace(t_sampled=comparison.t, peak=comparison.peak,
                            errors=lambda: {label: difference})
    sampled = error_summary(comparison, levels)
    maxima = {}
    for start, stop in stretches:
        if not 0 <= start < stop <= comparison.case.t_end:
            raise ValueError(f"stretches must be (start, stop) with 0 <= start < stop <= t_end = "
                             f"{comparison.case.t_end:g} s, got ({start!r}, {stop!r})")
        maxima[(start, stop)] = {key: float(s.relative[(s.t >= start) & (s.t <= stop)].max())
                                 for key, s in sampled.items()}
    return RetrievalError(error_summary(dense, levels)[label], maxima, len(comparison.t_sampled))


def late_amplitudes(comparison, start):
    """({solution: largest |deflection| over t >= ``start``} for "numerical", "Bessel" and
    "asymptotic", spread): spread is the largest |approximate - numerical| of those amplitudes
    relative to the numerical one. Amplitudes that agree while the deflections part mean a phase
    slip, not an error of amplitude."""
    if not 0 <= start < comparison.case.t_end:
        raise ValueError(f"start must lie in [0, t_end) = [0, {comparison.case.t_end:g}) s, "
                         f"got {start!r}")
    solutions = {"numerical": comparison.numerical, "Bessel": comparison.bessel,
                 "asymptotic": comparison.asymptotic}
    amplitude = {k: float(np.abs(s.deflection[s.t >= start]).max()) for k, s in solutions.items()}
    spread = max(abs(amplitude[k] - amplitude["numerical"]) for k in ("Bessel", "asymptotic"))
    return amplitude, spread / amplitude["numerical"]


_SOLUTIONS = {"numerical": "numerical (Eq. 35)", "Bessel": "exact uncoupled (Eq. 41)",
              "asymptotic": "asymptotic (Eqs. 42-43)"}


def end_table(comparison, start):
    """The midpoint deflection at the end of the run by each solution: u(L/2, t_end) (m, 4
    decimals), its difference from the numerical one / peak (2 decimals of a percent), and the
    largest abs(u(L/2)) over t >= ``start`` (``late_amplitudes``, m, 2 decimals). Returns the
    ``markdown_table``."""
    amplitude, _ = late_amplitudes(comparison, start)
    solutions = {"numerical": comparison.numerical, "Bessel": comparison.bessel,
                 "asymptotic": comparison.asymptotic}
    end = {k: float(s.deflection[-1]) for k, s in solutions.items()}
    case, peak = comparison.case, comparison.peak
    L_end = float(case.schedule.length(case.t_end))
    rows = [[_SOLUTIONS[k], f"{u:+.4f} m", f"{100 * (u - end['numerical']) / peak:+.2f} %",
             f"{amplitude[k]:.2f} m"] for k, u in end.items()]
    return markdown_table(["solution", f"$u(L/2)$ at {case.t_end:g} s, L = {L_end:.1f} m",
                           "minus numerical, / peak",
                           rf"largest $\lvert u(L/2)\rvert$, {start:g}–{case.t_end:g} s"], rows)

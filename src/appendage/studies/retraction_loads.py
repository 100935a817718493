"""What a beam's retraction does to its loads, the study behind the retraction paragraph of the
page "Amplitude laws". The paper's law (Eqs. 16b, 22b, 32) is about the tip deflection, u ∝ L^(1/2),
"and the converse during retraction" (abstract): a retracting beam's tip calms. Its loads do not.

With u = L^(-1/2) Σ f_i φ̂_i(y/L) (Eq. 5a), the shapes orthonormal on [0, 1] (Eq. 6a) and
∫_0^1 φ̂_i''² dξ = λ_i⁴ (Eq. 6c), the energy of the beam frozen at the length L with the modal
state (f, ḟ) is

    E = ½ ∫_0^L m u_t² dy + ½ ∫_0^L EI u_yy² dy = ½ m Σ_i (ḟ_i² + ω_i² f_i²),
    ω_i² = C_ii = EI λ_i⁴ / (m L⁴) (Eq. 8c)

(``vibration_energy``), and the bending moment at the root is M = EI u_yy(0, t)
= EI L^(-5/2) Σ_i f_i φ̂_i''(0) (``truncation.root_moment``), φ̂_i''(0) = 2 λ_i². While a mode
is adiabatic its amplitude a_i ∝ L (Eq. 16a), so E ∝ ω² a² ∝ L^(-2) and the root moment's amplitude
2 EI L^(-5/2) λ_i² a_i ∝ L^(-3/2): from 150 m to 2 m the energy grows about 75² and the moment
about 75^(3/2), while the tip amplitude 2 a_i L^(-1/2) falls as L^(1/2). ``loads`` measures the
three on a run, ``loads_table`` shows them.
"""

from dataclasses import dataclass

import numpy as np

from ..display import markdown_table
from ..envelopes import ExponentFit, fit_exponent
from ..figures import number, sci
from ..systems import Beam
from .amplitude_laws import envelope


def _beam(case):
    if not isinstance(case.system, Beam):
        raise ValueError(f"case must be a beam's (the loads of this study are a beam's), got "
                         f"{case.system!r}")
    return case.system


def vibration_energy(case, solution):
    """E(t) = ½ m Σ_i (ḟ_i² + ω_i² f_i²) (J) of the module docstring, ω_i² = C_ii(L) of the
    bending stiffness (Eq. 8c): the energy of the beam of ``case`` frozen at each length of
    ``solution`` with its modal state. Shape (len(t),)."""
    beam = _beam(case)
    f, fdot = np.asarray(solution.f, dtype=float), np.asarray(solution.fdot, dtype=float)
    stiffness = beam.stiffness(np.asarray(solution.length, dtype=float), f.shape[0])
    return 0.5 * beam.m * (fdot**2 + stiffness * f**2).sum(axis=0)


def _root_curvatures(beam, n):
    return np.array([beam.shape(i, 0.0, derivative=2) for i in range(1, n + 1)], dtype=float)


def root_moment_amplitude(case, solution):
    """EI L^(-5/2) Σ_i abs(φ̂_i''(0)) a_i (N m): the largest root moment the modes' adiabatic
    amplitudes a_i (``amplitude_laws.envelope``) can reach together at each length of
    ``solution``. Shape (len(t),)."""
    beam = _beam(case)
    amplitude = envelope(case, solution)
    curvature = np.abs(_root_curvatures(beam, amplitude.modal.shape[0]))
    return beam.EI * amplitude.length ** -2.5 * (curvature @ amplitude.modal)


@dataclass(frozen=True)
class Loads:
    """A run's loads at its first and last sample: ``length`` (m), ``tip`` (the sum of the modes'
    tip amplitudes, m), ``energy`` (``vibration_energy``, J) and ``moment``
    (``root_moment_amplitude``, N m), each a pair (start, end); and the power laws in L of the
    energy and the moment over the run (``ExponentFit``)."""

    length: tuple
    tip: tuple
    energy: tuple
    moment: tuple
    energy_fit: ExponentFit
    moment_fit: ExponentFit

    def growth(self, which):
        """End over start of "tip", "energy" or "moment" (dimensionless)."""
        start, end = getattr(self, which)
        return end / start


def loads(case, solution):
    """The ``Loads`` of the beam run ``solution`` of ``case`` (its samples should be evenly
    spaced in ln L, as ``amplitude_laws.solve`` gives them, for the fits)."""
    tip = envelope(case, solution).deflection.sum(axis=0)
    energy = vibration_energy(case, solution)
    moment = root_moment_amplitude(case, solution)
    L = np.asarray(solution.length, dtype=float)

    def ends(x):
        return float(x[0]), float(x[-1])

    return Loads(length=ends(L), tip=ends(tip), energy=ends(energy), moment=ends(moment),
                 energy_fit=fit_exponent(L, energy), moment_fit=fit_exponent(L, moment))


def loads_table(runs):
    """The page's table of ``runs`` ({label: ``Loads``}): a row per run with its lengths, the tip
    amplitude at the start and the end, and the growth (end over start) and fitted power of L of
    the energy and of the root moment. Returns the ``markdown_table``."""
    rows = [[label, f"{x.length[0]:.0f} → {x.length[1]:.1f}",
             f"{x.tip[0]:.3f} → {x.tip[1]:.4f}", sci(x.growth('energy'), 1),
             number(x.energy_fit.exponent, 2), f"{x.growth('moment'):.3g}",
             number(x.moment_fit.exponent, 2)] for label, x in runs.items()]
    return markdown_table(["run", "L (m)", "tip amplitude (m)", "energy, end / start",
                           "energy ∝ $L^p$, p =", "root moment, end / start",
                           "moment ∝ $L^p$, p ="], rows)

"""Do the paper's amplitude laws survive in the fuller models? The exponent fits of the page "What
the model leaves out".

The paper's laws: the beam's tip amplitude ∝ L^(1/2) (Eqs. 16b, 22b, 32), the tether's midpoint
amplitude ∝ L^(-1/4) (Eq. 43) (``System.amplitude_exponent``). As on the amplitude-law page, and
by its functions (``amplitude_laws.fit_modes``), each mode's share of the observed deflection
(a_i L^e where the mode has a node there, e = ``System.length_exponent``: u = L^e Σ f_i φ_i,
Eqs. 5a, 34a) is fitted as a power of L while the mode is adiabatic; a_i and the slowness use
the frequency ω_i of each model's own stiffness (``amplitude_laws.envelope``). The WKB
argument of that page predicts a_i ∝ L^(-A_ii) ω_i^(-1/2) for any slowly varying stiffness: fitted
over the same samples, with the fuller model's ω_i, it is the law to expect if the new terms
change nothing but the frequency.
"""

from dataclasses import dataclass

import numpy as np

from .. import validation
from ..display import markdown_table
from ..envelopes import fit_exponent
from ..figures import number
from ..systems import Tether
from .amplitude_laws import envelope, fit_modes
from .switches import ADIABATIC, FULLEST, LABELS, signed


@dataclass(frozen=True)
class Exponents:
    """Per mode (arrays of shape (n,)): ``fitted``, the exponent of a_i L^e against L, and
    ``predicted``, that of the WKB amplitude L^(e - A_ii) ω_i^(-1/2) on the same samples."""

    fitted: np.ndarray
    predicted: np.ndarray


def exponents(case, solution, at=None, adiabatic=ADIABATIC):
    """``Exponents`` of every mode of ``solution`` (of ``case``), fitted on the samples at the
    times ``at`` (default all; e.g. those evenly spaced in ln L) where the mode's slowness
    abs(L̇/L)/ω_i is under ``adiabatic``: ``amplitude_laws.fit_modes`` inside that window, and
    the WKB amplitude on the same samples."""
    t = np.asarray(solution.t, dtype=float)
    use = np.ones(t.shape, bool) if at is None else np.isin(t, at)
    adiabatic = validation.positive("adiabatic", adiabatic)
    amplitude = envelope(case, solution)
    calm = use & (amplitude.slowness < adiabatic)
    fits = fit_modes(case, solution, window=lambda _: calm, min_points=3)
    A_diag = np.diag(case.system.matrices(len(fits))[0])
    e, L = case.system.length_exponent, amplitude.length
    predicted = [fit_exponent(L[calm[i]], (L ** (e - A_diag[i]) * amplitude.omega[i] ** -0.5)
                              [calm[i]]).exponent for i in range(len(fits))]
    return Exponents(np.array([fit.window.exponent for fit in fits]), np.array(predicted))


def study(runs, adiabatic=ADIABATIC):
    """{name: {"paper": Exponents, "fullest": Exponents}} of every case of ``runs`` (n = 3, on the
    samples evenly spaced in ln L), and {label: Exponents} of every variant under the key
    ``"variants"`` of each name."""
    result = {}
    for name, variants in runs.cases.items():
        fits = {label: exponents(case, runs.solutions[name, label, 3], runs.log_times[name],
                                 adiabatic) for label, case in variants.items()}
        result[name] = {"paper": fits["paper"], "fullest": fits[FULLEST[name]],
                        "variants": fits}
    return result


def table(laws, cases):
    """The page's table of ``study``: per case and mode, the paper's law and the exponents of the
    paper's model, of the fullest model and of the WKB prediction with the fullest model."""
    rows = []
    for name, fits in laws.items():
        law = cases[name]["paper"].system.amplitude_exponent
        for i in range(len(fits["paper"].fitted)):
            rows.append([LABELS[name], f"{i + 1}", number(law, 2),
                         number(fits["paper"].fitted[i], 4), number(fits["fullest"].fitted[i], 4),
                         number(fits["fullest"].predicted[i], 4)])
    return markdown_table(["case", "mode", "paper's law", "paper's model", "fullest model",
                           "WKB, fullest model"], rows)


@dataclass(frozen=True)
class Shifts:
    """How far the fuller models move the laws (``shifts``): ``beam_full``, the beams' exponents
    in their fullest models (every beam case and mode in order), ``beam_shift``, the same minus the
    paper's model; for the tether (case ``tether``), ``tether_shift``, mode 1's fullest minus the
    paper's, ``weight_shift``, the same with the weight alone, and ``weight_amplitude``, the
    change of amplitude that shift accumulates over the run, ln(L_end / L_0) × weight_shift
    (dimensionless)."""

    beam_full: np.ndarray
    beam_shift: np.ndarray
    tether: str
    tether_shift: float
    weight_shift: float
    weight_amplitude: float


def shifts(laws, cases):
    """``Shifts`` of ``study``'s ``laws`` (``cases``: the variants, ``switches.CASES``)."""
    beams = [name for name in laws if not isinstance(cases[name]["paper"].system, Tether)]
    tether = next(name for name in laws if name not in beams)
    paper = laws[tether]["paper"].fitted[0]
    weight = laws[tether]["variants"]["tether weight"].fitted[0] - paper
    case = cases[tether]["paper"]
    L = case.schedule.length([0.0, case.t_end])
    return Shifts(
        beam_full=np.concatenate([laws[n]["fullest"].fitted for n in beams]),
        beam_shift=np.concatenate([laws[n]["fullest"].fitted - laws[n]["paper"].fitted
                                   for n in beams]),
        tether=tether, tether_shift=float(laws[tether]["fullest"].fitted[0] - paper),
        weight_shift=float(weight), weight_amplitude=float(weight * np.log(L[1] / L[0])))


def quoted(laws, cases):
    """The numbers the page's prose quotes from this study, formatted, by glue name (without the
    page's prefix)."""
    s = shifts(laws, cases)
    tether = laws[s.tether]
    return {"beam_full_range": f"{s.beam_full.min():.4f} to {s.beam_full.max():.4f}",
            "beam_shift": f"{np.abs(s.beam_shift).max():.4f}",
            "tether_full_mode1": number(tether["fullest"].fitted[0], 4),
            "tether_paper_mode1": number(tether["paper"].fitted[0], 4),
            "tether_wkb_mode1": number(tether["fullest"].predicted[0], 4),
            "tether_shift": number(s.tether_shift, 4),
            "weight_exponent_shift": number(s.weight_shift, 4),
            "weight_law_amplitude": signed(100 * s.weight_amplitude, 1, " %")}

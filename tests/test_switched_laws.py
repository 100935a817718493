"""The exponent fits of the fuller models (``appendage.studies.switched_laws``): against
oscillations built with a known power law of their amplitude, against the paper's laws (the WKB
prediction of the paper's model is the paper's law exactly), and hand examples of the table and
the shifts."""

import warnings

import numpy as np
import pytest

import appendage as ap
from appendage.envelopes import modal_oscillation
from appendage.studies import switched_laws
from appendage.studies.switched_laws import Exponents, exponents, shifts, table
from appendage.studies.switches import CASES, Runs

BEAM = ap.Beam(3798.0, 0.599)  # Table 1
# L from 2 m to 62 m: mode 1's slowness V L / √k_1 crosses 0.1 at L = 28 m
FAST = ap.Case(BEAM, ap.Uniform(2.0, 1.0), [1.0], [0.0], 60.0)


def power_oscillation(case, t, amplitude):
    """f_1 = a(L) cos θ, ḟ_1 = -a(L) ω_1 sin θ with θ = ∫ω_1 dt: the amplitude
    (f² + (ḟ/ω)²)^(1/2) of ``modal_oscillation`` is a(L) exactly."""
    L = case.schedule.length(t)
    omega = np.sqrt(case.system.stiffness(L, 1)[0])
    theta = np.concatenate([[0.0], np.cumsum((omega[1:] + omega[:-1]) / 2 * np.diff(t))])
    a = amplitude(L)
    return ap.Solution.of(case, t, (a * np.cos(theta))[None], (-a * omega * np.sin(theta))[None])


def test_fitted_exponent_of_a_known_power_law():
    """Reference: a_1 = L^1.2 gives the tip share a_1 L^(-1/2) ∝ L^0.7 exactly; only the adiabatic
    samples count, so a change of law beyond L = 28 m (where the slowness passes 0.1) does not
    move it (to 1e-10)."""
    t = np.linspace(0.0, FAST.t_end, 4001)
    kinked = power_oscillation(FAST, t, lambda L: np.where(L < 28.0, L**1.2,
                                                            28.0**1.2 * (L / 28.0) ** 3))
    assert exponents(FAST, kinked).fitted[0] == pytest.approx(0.7, abs=1e-10)
    with pytest.raises(ValueError, match="adiabatic"):
        exponents(FAST, kinked, adiabatic=-1.0)


def test_fit_uses_only_the_samples_at():
    """A change of law at L = 10 m, inside the adiabatic stretch: fitted on the times with L < 10 m
    the exponent is that of the first law (0.7), fitted on all samples it is not."""
    t = np.linspace(0.0, FAST.t_end, 4001)
    kinked = power_oscillation(FAST, t, lambda L: np.where(L < 10.0, L**1.2,
                                                            10.0**1.2 * (L / 10.0) ** 2))
    before = t[FAST.schedule.length(t) < 10.0]
    assert exponents(FAST, kinked, at=before).fitted[0] == pytest.approx(0.7, abs=1e-10)
    assert abs(exponents(FAST, kinked).fitted[0] - 0.7) > 0.1


@pytest.mark.parametrize("name", ["uniform", "tether"])
def test_the_wkb_prediction_of_the_paper_model_is_the_paper_law(name):
    """Reference: in the paper's model ω_i ∝ L^(-p/2) (p = 4 beam, 1 tether), so the WKB amplitude
    L^(e - A_ii) ω_i^(-1/2) is a pure power L^(e - A_ii + p/4): 1/2 for the beam (e = -1/2,
    A_ii = 0) and -1/4 for the tether (e = 0, A_ii = 1/2), the paper's laws
    (``amplitude_exponent``), to 1e-12 for every mode. The exponents fitted to the asymptotic
    closed forms (Eqs. 16, 42) lie within 0.01 of the law (their ripple)."""
    case = CASES[name]["paper"]
    t = np.linspace(0.0, case.t_end, 3001)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ap.AsymptoticValidityWarning)
        solution = ap.uncoupled(case, t, form="asymptotic")
    fits = exponents(case, solution)
    law = case.system.amplitude_exponent
    np.testing.assert_allclose(fits.predicted, law, rtol=0, atol=1e-12)
    np.testing.assert_allclose(fits.fitted, law, rtol=0, atol=0.01)


def test_the_wkb_prediction_with_the_tether_weight():
    """Second route: with the tether's weight ω_1 is ``modal_frequency``'s, and the predicted
    exponent is numpy's least-squares slope of ln(L^(-A_11) ω_1^(-1/2)) against ln L, written
    out (to 1e-12); it is steeper than the paper's -1/4 (the weight stiffens a long tether)."""
    case = CASES["tether"]["tether weight"]
    t = np.linspace(0.0, case.t_end, 2001)
    solution = ap.integrate(case, t, n=3, method="magnus", rtol=1e-7)
    L = solution.length
    omega = modal_oscillation(case, solution).omega[0]
    slope = np.polyfit(np.log(L), np.log(L**-0.5 * omega**-0.5), 1)[0]
    predicted = exponents(case, solution).predicted[0]
    assert predicted == pytest.approx(slope, abs=1e-12)
    assert predicted < -0.255


def e(*fitted):
    """Exponents fitted as given, predicted 0.001 above."""
    return Exponents(np.array(fitted), np.array(fitted) + 0.001)


def fake_laws():
    """Hand-made exponents: uniform, exponential, square (beams) and the tether's variants."""
    laws = {name: {"paper": e(0.5, 0.5, 0.5), "fullest": e(0.501, 0.4985, 0.5),
                   "variants": {}} for name in ("uniform", "exponential", "square")}
    laws["square"]["fullest"] = e(0.5, 0.5, 0.5025)
    laws["tether"] = {"paper": e(-0.25, -0.24, -0.23), "fullest": e(-0.26, -0.25, -0.24),
                      "variants": {"tether weight": e(-0.262, -0.25, -0.24)}}
    return laws


def test_shifts_hand_example():
    """The beams' fullest exponents and their shifts from the paper's model in order; the tether's
    mode-1 shift (-0.01); with the weight alone -0.012, times ln(L_end / L_0) = -c t_end = -1.75
    of the retrieval (Eq. 37) = +0.021."""
    s = shifts(fake_laws(), CASES)
    np.testing.assert_allclose(s.beam_full, [0.501, 0.4985, 0.5] * 2 + [0.5, 0.5, 0.5025])
    np.testing.assert_allclose(s.beam_shift, [0.001, -0.0015, 0.0] * 2 + [0.0, 0.0, 0.0025],
                               atol=1e-15)
    assert s.tether == "tether" and s.tether_shift == pytest.approx(-0.01)
    assert s.weight_shift == pytest.approx(-0.012)
    assert s.weight_amplitude == pytest.approx(-0.012 * -1.75, rel=1e-12)


def test_table_rows():
    """One row per case and mode with the paper's law of its system and four decimals."""
    rows = table(fake_laws(), CASES).data.splitlines()
    assert len(rows) == 2 + 4 * 3
    assert rows[2] == "| uniform | 1 | 0.50 | 0.5000 | 0.5010 | 0.5020 |"
    assert rows[-3] == "| tether | 1 | −0.25 | −0.2500 | −0.2600 | −0.2590 |"


def test_study_fits_every_variant(monkeypatch):
    """``study`` fits each variant's n = 3 solution on the log-length times of its case and names
    the paper's and the fullest."""
    calls = []
    monkeypatch.setattr(switched_laws, "exponents",
                        lambda case, solution, at, adiabatic: calls.append((case, solution, at))
                        or len(calls))
    runs = Runs(
        {"tether": CASES["tether"]}, {}, {"tether": "log times"},
        {("tether", label, 3): label for label in CASES["tether"]}, 1e-7)
    laws = switched_laws.study(runs)
    assert [c[1] for c in calls] == list(CASES["tether"])
    assert all(c[2] == "log times" and c[0] is CASES["tether"][c[1]] for c in calls)
    # the fits are numbered in call order: the paper's first, "all" (every switch) last
    assert list(CASES["tether"])[0] == "paper" and list(CASES["tether"])[-1] == "all"
    assert laws["tether"]["paper"] == 1 and laws["tether"]["fullest"] == len(CASES["tether"])

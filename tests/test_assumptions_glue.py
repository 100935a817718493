"""The numbers the page "What the model leaves out" (book/assumptions.ipynb) quotes: the studies'
``quoted`` give exactly the glue names its Markdown cites (with those its own code glues), and
their texts are the values they name, against hand examples and by reading them back."""

import dataclasses
import json
import re
from pathlib import Path

import numpy as np
import pytest

from appendage.studies import exudyn, switched_laws, switches, truncation

PAGE = Path(__file__).resolve().parents[1] / "book" / "assumptions.ipynb"
SHORT = {"uniform": 40.0, "exponential": 40.0, "square": 40.0, "tether": 2000.0}
"""Each case's run cut short (s), so the study's objects are real but cheap."""


@pytest.fixture(scope="module")
def page():
    """(the glue names the Markdown cites, the source of the code cells)."""
    cells = json.loads(PAGE.read_text())["cells"]
    markdown = "".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    code = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
    cited = set(re.findall(r"\{glue:\w+\}`assumptions_(\w+)`", markdown))
    cited |= set(re.findall(r"```\{glue:\w+\} assumptions_(\w+)", markdown))
    return cited, code


@pytest.fixture(scope="module")
def short():
    """(cases, runs, changes, effects) of the four cases cut short, with n = 3 and 20."""
    cases = {name: {label: dataclasses.replace(c, t_end=SHORT[name]) for label, c in v.items()}
             for name, v in switches.CASES.items()}
    runs = switches.solve(cases=cases, modes=(20,), phase_samples=1001, log_samples=401)
    return cases, runs, switches.frequency_changes(cases), switches.effects(runs)


def fits(*fitted):
    return switched_laws.Exponents(np.array(fitted), np.array(fitted) + 0.001)


LAWS = {name: {"paper": fits(0.5, 0.5, 0.5), "fullest": fits(0.501, 0.4985, 0.5), "variants": {}}
        for name in ("uniform", "exponential", "square")}
LAWS["square"]["fullest"] = fits(0.5, 0.5, 0.5025)
LAWS["tether"] = {"paper": fits(-0.25, -0.24, -0.23), "fullest": fits(-0.26, -0.25, -0.24),
                  "variants": {"tether weight": fits(-0.262, -0.25, -0.24)}}


def make(largest, need, moment=None):
    return truncation.Truncation(truncation.MODES, largest, [0.0] * 5, 1.0, need, moment)


def truncation_study():
    """Hand-made truncations: the beams 3.1e-3 at n = 3, the tether 2.6e-2 (3.2e-4 at n = 10);
    the beams' root moments 2e-4 and 8e-3 at n = 3 (the square-linear one 0.1 % from n = 6)."""
    return {("uniform", "paper"): make([1.4e-3, 2e-4, 1e-5, 1e-6, 1e-7], [3, 4],
                                       [2e-4, 7e-5, 2e-5, 7e-6, 3e-6]),
            ("square", "paper"): make([3.1e-3, 3e-4, 1.7e-5, 1e-6, 1e-7], [3, 4],
                                      [8e-3, 2.4e-3, 6.1e-4, 2.4e-4, 1.2e-4]),
            ("tether", "paper"): make([2.2e-2, 6e-3, 1.5e-3, 5e-4, 3e-4], [4, 8]),
            ("tether", "all"): make([2.6e-2, 6e-3, 1.7e-3, 6e-4, 3.2e-4], [4, "> 10"])}


def test_the_studies_quote_exactly_what_the_page_cites(page, short):
    """Every name a study quotes is cited by the page's Markdown, and every cited name is quoted
    by a study or glued by name in the page's own code (a typo in a key, a number dropped or one
    nobody cites, breaks it)."""
    cited, code = page
    cases, runs, changes, effects = short
    data = exudyn.load()
    quoted = {**switches.quoted(runs, changes, effects),
              **truncation.quoted(truncation_study(), cases),
              **switched_laws.quoted(LAWS, cases),
              **exudyn.quoted(data, exudyn.peer_check(data, modes=3))}
    assert set(quoted) <= cited, sorted(set(quoted) - cited)
    literal = {name for name in cited if f'"{name}"' in code or f'"assumptions_{name}"' in code}
    if 'f"closed_{name}"' in code:  # glued in a loop over the three moving cases
        literal |= {f"closed_{name}" for name in ("exponential", "square", "tether")}
    assert cited - set(quoted) - literal == set()


def value(text):
    """A quoted number read back: a true minus sign, ' %' as a hundredth."""
    scale = 0.01 if text.endswith(" %") else 1.0
    return scale * float(text.removesuffix(" %").replace("−", "-"))


def test_switches_quoted_values_read_back(short):
    """Each text read back is its quantity to the rounding shown: the tether's phases and
    deflection changes, the sizes, the subsatellite's share c² / 3Ω² = (3.5e-4)² / (3 (1.16e-3)²)
    = 3.0 % (Table 2)."""
    cases, runs, changes, effects = short
    q = switches.quoted(runs, changes, effects)
    weight, inertia, both = (effects["tether", k] for k in ("tether weight", "axial inertia",
                                                            "all"))
    assert value(q["weight_phase"]) == pytest.approx(weight.phase[-1], abs=0.005)
    assert value(q["inertia_phase"]) == pytest.approx(inertia.phase[-1], abs=0.005)
    assert value(q["all_phase_max"]) == pytest.approx(np.abs(both.phase).max(), abs=0.005)
    assert value(q["weight_largest"]) == pytest.approx(weight.largest, abs=0.005)
    assert value(q["effect_all_tether"]) == pytest.approx(both.largest, abs=0.005)
    assert value(q["size_weight_start"]) == pytest.approx(changes["tether", "tether weight"][0],
                                                          abs=5e-4)
    assert value(q["size_inertia_end"]) == pytest.approx(-changes["tether", "axial inertia"][1],
                                                         abs=5e-4)
    assert q["size_subsatellite"] == "3.0 %" and q["rtol"] == "1 × 10⁻⁷"
    assert q["samples"] == str(len(runs.grids["uniform"])) and q["adiabatic"] == "0.1"
    square = effects["square", "axial inertia"]
    assert value(q["square_saturation"]) == pytest.approx(
        2 * abs(np.sin(square.phase[-1] / 2)), abs=5e-4)
    assert value(q["all_envelope"]) == pytest.approx(np.expm1(both.amplitude[-1]), abs=5e-4)
    orbit = effects["tether", "orbit stiffness"]
    assert value(q["orbit_phase"]) == pytest.approx(orbit.phase[-1], abs=0.005)
    assert value(q["orbit_largest"]) == pytest.approx(orbit.largest, abs=0.005)
    # the orbit stiffness's share of ω_1² at the start, ρ L / (3 m_s π²) written out (Table 2)
    assert value(q["size_orbit_start"]) == pytest.approx(8.3e-3 * 20e3 / (3 * 550 * np.pi**2),
                                                         abs=5e-4)
    assert value(q["exp_end"]) == pytest.approx(effects["exponential", "axial inertia"].end,
                                                abs=5e-4)


def test_truncation_quoted_hand_example():
    """The worst n = 3 of the beams (0.31 %) and the tether (2.6 %), the tether's worst n = 10
    (0.03 %), the n for each level (each distinct value once), and the closed forms of the
    tether's spectrum: ω_10 / ω_1 = 10 (ω_i ∝ i) against (λ_10/λ_1)² = 253 for the beam
    (λ_10 ≈ 9.5π, λ_1 = 1.8751)."""
    q = truncation.quoted(truncation_study())
    assert (q["beam_n3_largest"], q["tether_n3_largest"], q["tether_n10_largest"]) == (
        "0.31 %", "2.6 %", "0.03 %")
    assert (q["beam_need_01"], q["tether_need_1"], q["tether_need_01"]) == ("4", "4", "8, > 10")
    assert q["omega_tether"] == "10" and q["omega_beam"] == f"{(9.5 * np.pi / 1.8751) ** 2:.0f}"
    assert q["n_reference"] == "20" and q["floor"] == "1 × 10⁻⁴"
    assert (q["moment_n3"], q["moment_n6"], q["tip_n6"], q["moment_need_01"]) == (
        "8.0 × 10⁻³", "6.1 × 10⁻⁴", "1.7 × 10⁻⁵", "6")
    assert re.fullmatch(r"\d\.\d\d at j = 2 to \d\.\d\d\d at j = 10", q["A_tether"])


def test_switched_laws_quoted_hand_example():
    """From the hand-made exponents: the beams' fullest range and largest shift, the tether's mode
    1 and its shifts, and -0.012 × ln(L_end/L_0) = -0.012 × -1.75 = +2.1 % of amplitude."""
    q = switched_laws.quoted(LAWS, switches.CASES)
    assert q == {"beam_full_range": "0.4985 to 0.5025", "beam_shift": "0.0025",
                 "tether_full_mode1": "−0.2600", "tether_paper_mode1": "−0.2500",
                 "tether_wkb_mode1": "−0.2590", "tether_shift": "−0.0100",
                 "weight_exponent_shift": "−0.0120", "weight_law_amplitude": "+2.1 %"}


def test_exudyn_quoted_against_the_file():
    """Reference: the data file read by hand (parameters, version, wall time in minutes, the
    exponential rates) and the checks' errors (the uniform run's and the extremes of the others)."""
    record = json.loads(exudyn.DATA_FILE.read_text())
    data = exudyn.load()
    checks = exudyn.peer_check(data, modes=3)
    q = exudyn.quoted(data, checks)
    p = record["parameters"]
    assert q["exudyn_version"] == record["versions"]["exudyn"]
    assert q["exudyn_meshes"] == ", ".join(f"1/{1 / h:.0f}" for h in p["meshes_h_m"])
    assert q["exudyn_wall"] == f"{record['wall_time_s'] / 60:.0f}"
    assert q["exudyn_rates"] == ", ".join(f"{c['schedule']['b']:g}" for c in
                                          record["cases"].values() if "b" in c["schedule"])
    assert (q["exudyn_EI"], q["exudyn_L0"], q["exudyn_Lend"]) == (
        f"{p['EI_N_m2']:g}", f"{p['L0_m']:g}", f"{p['L_end_m']:g}")
    moving = [c.error["paper"] for key, c in checks.items() if key != "uniform"]
    assert value(q["exudyn_paper_max"]) == pytest.approx(max(moving), abs=5e-4)
    assert value(q["exudyn_uniform"]) == pytest.approx(checks["uniform"].error["paper"], abs=5e-5)
    # the largest mesh uncertainty, relative to each run's peak with axial inertia
    assert value(q["exudyn_uncertainty_max"]) == pytest.approx(
        max(c.uncertainty for c in checks.values()), abs=5e-5)
    # Greenhill's length of the fastest run by hand: ((9/4) j² EI / (m b²))^(1/4), j = 1.8664
    # (the first zero of J_(-1/3)), EI = m = 1, b = 0.1: (7.8373 / 0.01)^(1/4) = 5.29 m
    assert q["exudyn_fastest_rate"] == "0.1" and q["exudyn_greenhill_length"] == "5.29"
    assert q["exudyn_cycles_min"] == f"{min(exudyn.cycles(data, k) for k in data.runs):.1f}"

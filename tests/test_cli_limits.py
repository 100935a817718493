"""What ``python -m appendage simulate`` refuses up front (casefile.check_limits), the deflection
given at a point other than the tip or the middle ([initial] at), and random case files: each
must run or end in one line with exit code 2, never a traceback, a NaN or a hang."""

import math
import subprocess
import sys
import warnings

import numpy as np
import pytest
from scipy.integrate import quad

from appendage.__main__ import _one_line, main
from appendage.casefile import (
    MAX_SLOWNESS,
    MAX_STEPPED_EVALUATIONS,
    ROUND_OFF,
    STEPPED_COST,
    case_from_mapping,
    clock,
)
from appendage.initial import MAX_SLOPE
from appendage.report import simulate, summary
from appendage.schedules import Exponential, SquareLinear, Uniform
from conftest import toml_text

LAMBDA = (1.87510407, 4.69409113, 7.85475744)
"""λ_1..3 of 1 + cosh λ cos λ = 0 (Eq. 6c), the standard cantilever roots."""

BEAM = {"beam": {"EI": 500.0, "m": 0.5},
        "deployment": {"law": "uniform", "L0": 2.0, "duration": 300.0, "L_end": 30.0},
        "initial": {"deflection": 0.1, "mix": [1.0, 0.0, 0.0]}}
"""examples/my_beam.toml."""


def _with(data, table, **keys):
    return {**data, table: {**data.get(table, {}), **keys}}


def _refusal(data):
    with pytest.raises(ValueError) as error:
        case_from_mapping(data)
    message = str(error.value)
    assert "\n" not in message
    return message


def _cantilever_tip_slope_ratio():
    """φ̂_1'(1)/φ̂_1(1) of the cantilever's first mode, by hand from φ = cosh - cos - s (sinh - sin),
    s = (cosh λ + cos λ)/(sinh λ + sin λ)."""
    lam = LAMBDA[0]
    s = (math.cosh(lam) + math.cos(lam)) / (math.sinh(lam) + math.sin(lam))
    value = math.cosh(lam) - math.cos(lam) - s * (math.sinh(lam) - math.sin(lam))
    slope = lam * (math.sinh(lam) + math.sin(lam) - s * (math.cosh(lam) - math.cos(lam)))
    return slope / value


# ---------------------------------------------------------------------------------------------
# the issue's cases, as processes


@pytest.mark.parametrize("table, key, value, words", [
    ("beam", "EI", 1e308, ["EI/m = 2e+308", "too stiff", "at most", "rtol"]),
    ("beam", "EI", 1e150, ["EI/m = 2e+150", "too stiff", "at most"]),
    ("beam", "m", 1e-300, ["EI/m = 5e+302", "too stiff", "at most"]),
    ("initial", "deflection", 50.0, ["slope", "at most 0.2"]),
])
def test_the_issues_cases_end_in_one_line_and_exit_2(tmp_path, table, key, value, words):
    """Reference: the command line's promise (its help): errors are one line on stderr, exit
    code 2. Before: EI = 1e308 printed a RuntimeWarning and 'array must not contain infs or
    NaNs'; 1e150 and m = 1e-300 advised method='DOP853'; 50 m of tip deflection ran."""
    path = tmp_path / "case.toml"
    path.write_text(toml_text(_with(BEAM, table, **{key: value})), encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "appendage", "simulate", str(path), "--out",
                          str(tmp_path / "out")], capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert len(run.stderr.splitlines()) == 1, run.stderr
    for word in words:
        assert word in run.stderr
    assert "method='" not in run.stderr
    assert not (tmp_path / "out").exists()


# ---------------------------------------------------------------------------------------------
# the bounds, by hand


@pytest.mark.parametrize("schedule, t_end", [
    (Uniform(2.0, 0.1), 300.0), (Uniform(30.0, -0.09), 300.0), (Exponential(2.0, 0.02), 200.0),
    (Exponential(2e4, -3.5e-4), 5000.0), (SquareLinear(2.0, 38.0), 300.0),
    (SquareLinear(150.0, -70.0), 300.0)])
@pytest.mark.parametrize("q", [2.0, 0.5])
def test_the_clock_is_the_integral_of_a_power_of_the_length(schedule, t_end, q):
    """Reference: scipy.integrate.quad of L(t)^(-q) over [0, t_end]."""
    reference, _ = quad(lambda t: float(schedule.length(t)) ** -q, 0.0, t_end, epsrel=1e-12,
                        limit=200)
    assert clock(schedule, t_end, q) == pytest.approx(reference, rel=1e-9)


def test_the_slope_bound_is_a_tip_deflection_of_14_5_percent_in_mode_1():
    """Reference, by hand: in mode 1 the slope is largest at the tip, φ̂_1'(1)/φ̂_1(1) = 1.3765
    times u/L, so MAX_SLOPE = 0.2 admits u up to 0.2/1.3765 L = 0.2906 m on the 2 m beam."""
    ratio = _cantilever_tip_slope_ratio()
    assert ratio == pytest.approx(1.3765, abs=1e-4)
    largest = MAX_SLOPE / ratio * 2.0
    case_from_mapping(_with(BEAM, "initial", deflection=0.995 * largest))
    message = _refusal(_with(BEAM, "initial", deflection=1.005 * largest))
    assert "slope of 0.201" in message and "at most 0.2" in message


def test_a_velocity_that_starts_too_large_a_vibration_is_refused():
    """Reference, by hand: from rest at u = 0, a tip velocity w in mode 1 starts a vibration of
    tip amplitude w/ω_1 (ω_1 = λ_1² √(EI/m)/L0² = 55.25 rad/s at 2 m); its slope is 1.3765 times
    that over L0, so w = 0.2 L0 ω_1/1.3765 is the largest velocity accepted."""
    omega = LAMBDA[0] ** 2 * math.sqrt(500.0 / 0.5) / 2.0**2
    largest = MAX_SLOPE * 2.0 * omega / _cantilever_tip_slope_ratio()
    case_from_mapping(_with(BEAM, "initial", deflection=0.0, velocity=0.99 * largest))
    message = _refusal(_with(BEAM, "initial", deflection=0.0, velocity=1.01 * largest))
    assert "velocity" in message and "at most 0.2" in message


def test_a_retraction_at_rest_starts_no_vibration():
    """Reference, by hand: at rest (velocity 0) the rate of the tip deflection is 0 whatever L̇
    (ḟ_i = -e (L̇/L) f_i, e = -1/2), so a retraction from rest starts no vibration to refuse.
    Here ḟ_1/ω_1 alone would be one: L̇/L = (28/300)/30 = 3.11e-3 1/s against ω_1 =
    λ_1² √(EI/m)/L² = 2.47e-3 rad/s (EI = 0.2 N m²), and the 4 m deflection's slope 1.3765 · 4/30 =
    0.184 times their ratio 1.26 exceeds 0.2."""
    data = {**BEAM, "beam": {"EI": 0.2, "m": 0.5},
            "deployment": {"law": "uniform", "L0": 30.0, "L_end": 2.0, "duration": 300.0},
            "initial": {"deflection": 4.0, "velocity": 0.0}}
    case, _ = case_from_mapping(data)
    assert case.fdot0[0] < 0


def test_too_soft_a_beam_is_refused_with_the_least_ei():
    """Reference, by hand: uniform deployment, L̇/L = V/L and ω_1 = λ_1² √(EI/m)/L², so the
    slowness V L/(λ_1² √(EI/m)) is largest at L = 30 m, and stays at most 100 for
    EI ≥ m (V · 30/(100 λ_1²))² = 1.577e-4 N m² (V = 28/300 m/s, m = 0.5 kg/m)."""
    least = 0.5 * (28 / 300 * 30.0 / (MAX_SLOWNESS * LAMBDA[0] ** 2)) ** 2
    case_from_mapping(_with(BEAM, "beam", EI=1.02 * least))
    message = _refusal(_with(BEAM, "beam", EI=0.98 * least))
    assert "too soft" in message and f"EI at least {least:.3g} N m²" in message


@pytest.mark.parametrize("method, rtol, limit", [
    ("magnus", 1e-10, 1e-10 / ROUND_OFF), ("magnus", 1e-6, 1e-6 / ROUND_OFF),
    ("DOP853", 1e-10, MAX_STEPPED_EVALUATIONS / STEPPED_COST["DOP853"][0]),
    ("RK23", 1e-6, MAX_STEPPED_EVALUATIONS / (STEPPED_COST["RK23"][0]
                                              * 1e-4 ** STEPPED_COST["RK23"][1]))])
def test_too_stiff_a_beam_is_refused_with_the_largest_ei(method, rtol, limit):
    """Reference, by hand: mode 3 turns through Φ = λ_3² √(EI/m) (1/L0 - 1/L1)/V over the uniform
    run; it may be at most rtol/ε (round-off), and for solve_ivp's methods the evaluations they
    spend, Φ times their cost per radian a (1e-10/rtol)^b, at most 4e5."""
    most = 0.5 * (limit / (LAMBDA[2] ** 2 * (1 / 2.0 - 1 / 30.0) / (28 / 300))) ** 2
    data = _with(BEAM, "solve", method=method, rtol=rtol)
    case_from_mapping(_with(data, "beam", EI=0.98 * most))
    message = _refusal(_with(data, "beam", EI=1.02 * most))
    assert "too stiff" in message and f"EI at most {most:.3g} N m²" in message
    assert ('method = "magnus"' in message) == (method != "magnus")


def test_the_cost_per_radian_of_dop853():
    """Reference: DOP853 (scipy) on the paper's square-linear case made 100 times softer, whose
    mode 3 turns through Φ_3 = λ_3² √(EI/m) (2/c) ln(L1/L0) = 112 rad: the evaluations it
    spends at rtol 1e-8 are Φ_3 times STEPPED_COST's rate there, within 30 % (the table's
    power law interpolates between its measurements at 1e-10 and 1e-6)."""
    import appendage as ap
    from appendage.cases import Case

    base = ap.paper_case("square")
    case = Case(ap.Beam(base.system.EI / 100, base.system.m), base.schedule, base.f0,
                base.fdot0, base.t_end)
    phase = LAMBDA[2] ** 2 * math.sqrt(case.system.EI / case.system.m) * 2 / 38.0 * math.log(75)
    spent = ap.integrate(case, np.linspace(0.0, case.t_end, 11), method="DOP853",
                         rtol=1e-8).evaluations
    per_radian, exponent = STEPPED_COST["DOP853"]
    assert spent == pytest.approx(phase * per_radian * 100.0**-exponent, rel=0.3)


def test_the_round_off_floor_is_measured_on_the_exact_solution():
    """Reference: Eq. 29 (square_exact), the exact solution of the paper's square-linear case
    made 1e8 times stiffer (Φ_3 = 1.1e7 rad): the numerical solution's error, against it, is
    of the order of ε Φ_3 (within 0.1-1 of it), the floor check_limits holds rtol to."""
    import appendage as ap
    from appendage.cases import Case

    base = ap.paper_case("square")
    case = Case(ap.Beam(base.system.EI * 1e8, base.system.m), base.schedule, base.f0,
                0 * base.f0, base.t_end)
    phase = LAMBDA[2] ** 2 * math.sqrt(case.system.EI / case.system.m) * 2 / 38.0 * math.log(75)
    t = np.linspace(0.0, case.t_end, 401)
    exact = ap.square_exact(case, t).deflection
    error = np.abs(ap.integrate(case, t, method="magnus", rtol=1e-10).deflection - exact).max()
    assert 0.1 * ROUND_OFF * phase < error / np.abs(exact).max() < ROUND_OFF * phase


def test_the_switches_frequencies_count_in_the_phase():
    """Reference, by hand: with tether_weight the tension 3 ms Ω² L gains 1.5 ρ Ω² L² (1 - ξ²),
    up to ρL/(2 ms) = 5e3 times more (ms = 1 kg, ρ = 0.1 kg/m, L = 1e5 m), so the frequencies
    rise about √5e3 = 70 times: the bare phase of mode 3, 3π √(3 ms Ω²/ρ) ∫ L^(-1/2) dt = 3.9e3
    rad over 2e7 s, passes DOP853's bound at rtol 1e-10 (4e5/34 = 1.2e4 rad), the weighted one
    does not, and the refusal names the switch, not a parameter range it cannot state."""
    data = {"tether": {"ms": 1.0, "rho": 0.1, "Omega": 1e-3},
            "deployment": {"law": "exponential", "L0": 1e5, "L_end": 5e4, "duration": 2e7},
            "initial": {"deflection": 10.0, "mix": [1.0, 0.0, 0.5]},
            "solve": {"method": "DOP853"}}
    case, _ = case_from_mapping(data)
    weighted = _with(data, "tether", tether_weight=True)
    message = _refusal(weighted)
    assert "(tether_weight on) is too stiff" in message and "times lower" in message


def test_a_deployment_past_zero_length_names_the_duration():
    """Reference, by hand: L = 30 - 0.2 t reaches zero at t = 150 s."""
    data = {**BEAM, "deployment": {"law": "uniform", "L0": 30.0, "V": -0.2, "duration": 300.0}}
    message = _refusal(data)
    assert message.startswith("[deployment]") and "duration must be below 150 s" in message
    assert "t_end" not in message


def test_api_advice_reads_as_the_case_files_key():
    """The magnus integrator's advice names a keyword argument; the command line names the key."""
    message = _one_line(RuntimeError("the step fell to 1e-9 s (...; try method='DOP853')"))
    assert 'set [solve] method = "DOP853" in the case file' in message
    assert "method='" not in message


# ---------------------------------------------------------------------------------------------
# [initial] at


def test_a_tethers_second_mode_starts_from_its_antinode():
    """Reference: u(ξL) = Σ f_i √2 sin(iπξ) (Eq. 34); with mix = [0, 1] the deflection 5 m at
    ξ = 1/4 is mode 2 alone, f_2 = 5/√2 (√2 sin(π/2) = √2); at the middle (its node) it is
    refused, naming at."""
    tether = {"tether": {"ms": 550.0, "rho": 8.3e-3, "Omega": 1.16e-3},
              "deployment": {"law": "exponential", "L0": 2e4, "L_end": 3.5e3, "duration": 5e3}}
    case, _ = case_from_mapping({**tether, "initial": {"deflection": 5.0, "at": 0.25,
                                                       "mix": [0.0, 1.0]}})
    np.testing.assert_allclose(case.f0, [0.0, 5.0 / math.sqrt(2)], rtol=1e-14, atol=1e-15)
    message = _refusal({**tether, "initial": {"deflection": 5.0, "mix": [0.0, 1.0]}})
    assert "node" in message and "at" in message and "modes_from_shape" not in message


def test_the_summary_of_a_tethers_second_mode_measures_it_at_its_antinodes():
    """Reference: mode 2 alone, 5 m at ξ = 1/4, has a node at the middle, where the summary
    would measure round-off; its amplitude at the antinodes starts at the 5 m given, and the
    initial midpoint deflection is 0 (√2 sin(π) = 0), not a round-off digit."""
    import re

    tether = {"tether": {"ms": 550.0, "rho": 8.3e-3, "Omega": 1.16e-3},
              "deployment": {"law": "exponential", "L0": 2e4, "L_end": 1e4, "duration": 2e3},
              "initial": {"deflection": 5.0, "at": 0.25, "mix": [0.0, 1.0]},
              "solve": {"points": 201}}
    case, s = case_from_mapping(tether)
    text = " ".join(summary(simulate(case, s.method, s.rtol, s.points)).split())
    assert "initial midpoint deflection 0 m;" in text
    found = re.search(r"amplitude of mode 2 at its antinodes \(a node at the midpoint\): "
                      r"([0-9.]+) m at L = 2e\+04 m", text)
    assert found and float(found.group(1)) == pytest.approx(5.0, rel=1e-3), text


def test_a_beam_deflection_at_its_middle():
    """Reference: appendage.shapes.cantilever_shape at ξ = 1/2 and u = L^(-1/2) Σ f_i φ̂_i
    (Eq. 5a): with mix = [1, 1] each mode carries half of the 0.05 m there."""
    from appendage.shapes import cantilever_shape

    case, _ = case_from_mapping(_with(BEAM, "initial", deflection=0.05, at=0.5, mix=[1.0, 1.0]))
    per_mode = case.f0 * np.array([cantilever_shape(i, 0.5) for i in (1, 2)]) / math.sqrt(2.0)
    np.testing.assert_allclose(per_mode, [0.025, 0.025], rtol=1e-13)


@pytest.mark.parametrize("at", [0.0, -0.5, 1.5, True, "tip"])
def test_at_outside_the_length_is_refused(at):
    message = _refusal(_with(BEAM, "initial", at=at))
    assert message.startswith("[initial]") and "at" in message


# ---------------------------------------------------------------------------------------------
# random files


def _random_case(rng):
    """A valid-looking case: every number within a few decades of a real appendage's."""
    def log_uniform(low, high):
        return float(10 ** rng.uniform(low, high))

    if rng.random() < 0.6:
        data = {"beam": {"EI": log_uniform(-2, 7), "m": log_uniform(-2, 2),
                         "axial_inertia": bool(rng.random() < 0.3)}}
        mix = [1.0] + [float(rng.choice([0.0, rng.uniform(-1, 1)])) for _ in range(2)]
    else:
        data = {"tether": {"ms": log_uniform(0, 4), "rho": log_uniform(-3, -1),
                           "Omega": log_uniform(-4, -2),
                           "tether_weight": bool(rng.random() < 0.3)}}
        mix = [1.0, 0.0, float(rng.uniform(-1, 1))]
    L0 = log_uniform(-1, 4)
    data["deployment"] = {"law": str(rng.choice(["uniform", "exponential", "square-linear"])),
                          "L0": L0, "L_end": L0 * log_uniform(-1.5, 1.5),
                          "duration": log_uniform(0, 4)}
    data["initial"] = {"deflection": L0 * log_uniform(-4, -0.5) * float(rng.choice([-1, 1])),
                       "velocity": float(rng.choice([0.0, log_uniform(-4, 0)])), "mix": mix}
    data["solve"] = {"points": 101, "rtol": log_uniform(-11, -4)}
    return data


def test_random_case_files_run_or_end_in_one_line(tmp_path, capsys):
    """Property: 40 seeded random files either run, with a summary free of nan and inf and no
    warning, or end in one line on stderr and exit code 2 (no traceback); in the seed range
    chosen both happen. (A hang would show as this test's time: each run takes seconds.)"""
    outcomes = []
    for seed in range(40):
        data = _random_case(np.random.default_rng(seed))
        path = tmp_path / f"case{seed}.toml"
        path.write_text(toml_text(data), encoding="utf-8")
        try:
            case, settings = case_from_mapping(data)
        except ValueError:
            code = main(["simulate", str(path), "--out", str(tmp_path / f"out{seed}")])
            err = capsys.readouterr().err
            assert code == 2 and len(err.splitlines()) == 1, (seed, err)
            assert not (tmp_path / f"out{seed}").exists()
            outcomes.append("refused")
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            try:
                text = summary(simulate(case, settings.method, settings.rtol, settings.points))
            except ValueError as error:   # refused by the report (no oscillation to measure)
                assert "\n" not in str(error)
                outcomes.append("refused")
                continue
        assert "nan" not in text.lower() and " inf" not in text.lower(), (seed, text)
        outcomes.append("ran")
    assert outcomes.count("ran") >= 10 and outcomes.count("refused") >= 5, outcomes

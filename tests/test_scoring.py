"""The scorer (appendage.scoring, python -m appendage score) on results with known faults, made
from the committed reference itself: the size of each fault is the expected score."""

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

import appendage as ap
from appendage import benchmark, scoring
from appendage.__main__ import main
from appendage.envelopes import modal_frequency
from appendage.studies import exudyn

NAME = "soft-fast"
REF = benchmark.load(NAME)
WAVY = "square"   # ten periods of mode 1, where envelope and phase are measurable
WAVY_REF = benchmark.load(WAVY)


def _write(path, t, u, header="t_s,deflection_m"):
    rows = "\n".join(f"{float(a)!r},{float(b)!r}" for a, b in zip(t, u, strict=True))
    path.write_text(f"# a result\n{header}\n{rows}\n")
    return path


def test_the_reference_itself_scores_zero():
    s = ap.score(NAME, (REF.t, REF.u["full"]))
    assert s.models["full"].largest < 1e-14 and s.models["full"].rms < 1e-14
    wavy = ap.score(WAVY, (WAVY_REF.t, WAVY_REF.u["full"])).models["full"]
    assert wavy.largest < 1e-14 and wavy.envelope < 1e-12 and wavy.phase < 1e-12
    # against the other model: the models' own difference
    assert s.models["paper"].largest * REF.peak("paper") == pytest.approx(
        np.abs(REF.u["full"] - REF.u["paper"]).max(), rel=1e-12)
    assert s.agrees_with == ["full"] and s.passed


def test_the_other_model_is_recognised():
    s = ap.score(NAME, (REF.t, REF.u["paper"]))
    assert s.agrees_with == ["paper"] and not s.passed
    assert ap.score(NAME, (REF.t, REF.u["paper"]), model="paper").passed


def test_an_amplitude_scale_is_an_envelope_error():
    t, u = WAVY_REF.t, WAVY_REF.u["full"]
    s = ap.score(WAVY, (t, 1.02 * u), tolerance=0.01)
    full = s.models["full"]
    assert full.largest == pytest.approx(0.02, rel=1e-9)
    assert full.envelope == pytest.approx(0.02, rel=1e-6)
    assert full.phase < 1e-9
    assert not s.passed and ap.score(WAVY, (t, 1.02 * u), tolerance=0.03).passed


def test_a_time_shift_is_a_phase_error():
    tau = 1e-3   # s: the result runs ahead by ω_1 τ
    t = WAVY_REF.t
    s = ap.score(WAVY, (t, CubicSpline(t, WAVY_REF.u["full"])(t + tau)))
    omega = modal_frequency(benchmark.problem(WAVY).case(), t, 1)[0]
    # the phase error lies between ω_1 τ at the end and at the start (ω_1 falls as L grows)
    assert omega[-1] * tau < s.models["full"].phase < omega[0] * tau
    assert s.models["full"].envelope < s.models["full"].phase


def test_soft_fast_has_no_measurable_phase():
    # mode 1 turns 0.6 of a period: the deflection passes zero fewer than twice
    s = ap.score(NAME, (REF.t, REF.u["full"]))
    assert np.isnan(s.models["full"].phase) and np.isnan(s.models["full"].envelope)
    assert "n/a" in scoring.report(s)


def test_noise_is_its_rms():
    sigma = 1e-3 * REF.peak("full")
    noise = np.random.default_rng(1).normal(0.0, sigma, REF.t.size)
    s = ap.score(NAME, (REF.t, REF.u["full"] + noise))
    # the time-weighted RMS of 2001 normal samples: within 10 % of σ (it is a weighted mean of
    # χ² variables with about 2000 degrees of freedom, a relative spread under 5 %)
    assert s.models["full"].rms == pytest.approx(1e-3, rel=0.1)
    assert 2.5e-3 < s.models["full"].largest < 6e-3
    assert s.passed


def test_a_coarse_sampling_is_refused():
    with pytest.raises(ValueError, match="do not resolve the oscillation"):
        ap.score(NAME, (REF.t[::200], REF.u["full"][::200]))


def test_exudyn_agrees_with_the_axial_inertia_model():
    # EXUDYN's finer Richardson extrapolation (validation/exudyn_deployment.json)
    run = exudyn.load().runs["exponential_0.1"]
    s = ap.score(NAME, (run.t, run.extrapolated[-1]))
    assert s.agrees_with == ["full"]
    assert s.models["full"].largest < 2e-3 < 0.1 < s.models["paper"].largest


def test_command_line_exit_codes(tmp_path, capsys):
    good = _write(tmp_path / "good.csv", REF.t, REF.u["full"])
    assert main(["score", NAME, str(good)]) == 0
    assert "PASS against the full model" in capsys.readouterr().out
    assert main(["score", NAME, str(good), "--model", "paper"]) == 1
    assert "FAIL against the paper model" in capsys.readouterr().out


@pytest.mark.parametrize(("fault", "message"), [
    ("missing", "the columns must be t_s,deflection_m"),
    ("misnamed", "the columns must be t_s,deflection_m"),
    ("decreasing", "t_s must increase strictly"),
    ("nan", "deflection_m is not a finite number in data row 5"),
    ("short", "t_s covers"),
    ("millimetres", "is it in metres?"),
    ("milliseconds", "is it in seconds?"),
    ("text", "expected two numbers"),
])
def test_bad_files_are_one_line_and_exit_2(tmp_path, capsys, fault, message):
    t, u, header = REF.t.copy(), REF.u["full"].copy(), "t_s,deflection_m"
    if fault == "missing":
        header = "t_s"
    elif fault == "misnamed":
        header = "time,deflection_m"
    elif fault == "decreasing":
        t[10], t[11] = t[11], t[10]
    elif fault == "nan":
        u[4] = np.nan
    elif fault == "short":
        t, u = t[: t.size // 2], u[: t.size // 2]
    elif fault == "millimetres":
        u = 1e3 * u
    elif fault == "milliseconds":
        t = 1e3 * t
    path = _write(tmp_path / "bad.csv", t, u, header)
    if fault == "text":
        path.write_text(path.read_text().replace(f"{float(t[3])!r},", "three,", 1))
    assert main(["score", NAME, str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("python -m appendage: error: ")
    assert message in err


def test_unknown_problem_exit_2(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_:   # argparse's choices, the house parser's one line
        main(["score", "tip-body", str(tmp_path / "x.csv")])
    assert exit_.value.code == 2 and capsys.readouterr().err.count("\n") == 1


def test_the_scorer_refuses_a_bad_tolerance():
    with pytest.raises(ValueError, match="tolerance must be"):
        scoring.score(NAME, (REF.t, REF.u["full"]), tolerance=-1.0)

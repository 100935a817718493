"""The loader of the EXUDYN peer check (``appendage.studies.exudyn``), used by the page "What the
model leaves out" and by ``validation/compare_models.py``: against the data file read by hand,
and the comparison with the two models against a direct DOP853 run of each."""

import json
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

import appendage as ap
from appendage.studies import exudyn

DATA = Path(__file__).resolve().parents[1] / "validation" / "exudyn_deployment.json"


@pytest.fixture(scope="module")
def record():
    return json.loads(DATA.read_text())


@pytest.fixture(scope="module")
def data():
    return exudyn.load()


def test_the_loader_reads_the_data_file(record, data):
    """Reference: the JSON read by hand. The default path is the data file; every run's times,
    meshes (h as floats, in the order of the parameters), extrapolations (coarser first),
    uncertainty and order are those of the file, bitwise; the parameters, versions, date and
    wall time too."""
    assert exudyn.DATA_FILE == DATA
    assert data.parameters == record["parameters"] and data.versions == record["versions"]
    assert data.date == record["date"] and data.wall_time == record["wall_time_s"]
    assert list(data.runs) == list(record["cases"])
    for key, entry in record["cases"].items():
        run = data.runs[key]
        np.testing.assert_array_equal(run.t, entry["t_s"])
        assert run.t_end == entry["t_end_s"] and run.order == entry["observed_order"]
        assert run.uncertainty == entry["mesh_uncertainty_m"]
        assert list(run.meshes) == record["parameters"]["meshes_h_m"]
        for h in record["parameters"]["meshes_h_m"]:
            np.testing.assert_array_equal(run.meshes[h], entry["tip_deflection_m"][f"{h:g}"])
        first, second = (np.array(u) for u in entry["extrapolated_m"].values())
        np.testing.assert_array_equal(run.extrapolated[0], first)
        np.testing.assert_array_equal(run.extrapolated[1], second)


def test_the_schedules_and_cases_of_the_data_file(record, data):
    """Reference: the schedules written out from each run's record (L = L0 + V t, L0 e^(bt),
    √(L0² + c t)); the case is the soft beam with f_1(0) = a and everything else at rest."""
    p = record["parameters"]
    for key, entry in record["cases"].items():
        s = entry["schedule"]
        if s["law"] == "Uniform":
            expected = ap.Uniform(s["L0"], s["V"])
        elif s["law"] == "Exponential":
            expected = ap.Exponential(s["L0"], s["b"])
        else:
            assert s["law"] == "SquareLinear"
            expected = ap.SquareLinear(s["L0"], s["c"])
        assert data.runs[key].schedule == expected
        for inertia in (False, True):
            case = data.case(key, axial_inertia=inertia)
            assert case.system == ap.Beam(p["EI_N_m2"], p["m_kg_per_m"], axial_inertia=inertia)
            assert case.schedule == expected and case.t_end == entry["t_end_s"]
            f0, fdot0 = case.initial_state(10)
            np.testing.assert_array_equal(f0, [p["amplitude_a"]] + [0.0] * 9)
            np.testing.assert_array_equal(fdot0, np.zeros(10))
    assert data.runs["uniform"].schedule.length(16.0) == pytest.approx(6.0)


def test_schedule_rejects_an_unknown_law():
    with pytest.raises(ValueError, match="law"):
        exudyn.schedule({"law": "Sinusoidal", "L0": 1.0})


def test_load_of_a_missing_file_says_how_to_make_it(tmp_path):
    with pytest.raises(FileNotFoundError, match="exudyn_deployment.py"):
        exudyn.load(tmp_path / "none.json")


@pytest.fixture(scope="module")
def checks(data):
    return exudyn.peer_check(data)


def test_peer_check_against_direct_dop853_runs(record, data, checks):
    """Reference: each model of the exponential run at b = 0.05 integrated with DOP853 at rtol
    1e-11 (n = 10) and compared with the file's finer extrapolation by hand, relative to the peak
    of the model with axial inertia: the errors of ``peer_check`` (Magnus at rtol 1e-7) agree to
    1e-5 (the integrators' error is 1e-7 of the peak; the errors themselves 1e-3 and 0.17)."""
    key = "exponential_0.05"
    entry = record["cases"][key]
    u = {inertia: ap.integrate(data.case(key, inertia), np.array(entry["t_s"]), n=10,
                               method="DOP853", rtol=1e-11).deflection for inertia in (False, True)}
    scale = np.abs(u[True]).max()
    second = np.array(list(entry["extrapolated_m"].values())[1])
    c = checks[key]
    assert c.error["axial inertia"] == pytest.approx(np.abs(second - u[True]).max() / scale,
                                                     abs=1e-5)
    assert c.error["paper"] == pytest.approx(np.abs(second - u[False]).max() / scale, abs=1e-5)
    assert c.uncertainty == pytest.approx(entry["mesh_uncertainty_m"] / scale, rel=1e-5)
    for h in record["parameters"]["meshes_h_m"]:
        mesh = np.array(entry["tip_deflection_m"][f"{h:g}"])
        assert c.mesh_error[h] == pytest.approx(np.abs(mesh - u[True]).max() / scale, abs=1e-5)


def test_moving_runs_and_labels(checks):
    """The runs whose deployment accelerates are all but the uniform one; the page's labels."""
    assert list(exudyn.moving(checks)) == ["exponential_0.02", "exponential_0.05",
                                           "exponential_0.1", "square_linear"]
    assert exudyn.label("exponential_0.05") == "exponential, b = 0.05"
    assert exudyn.label("square_linear") == "square linear"


def test_peer_table_and_figure(checks):
    """One table row per run; the figure's panel (a) draws the run where the paper's model is
    furthest from EXUDYN, panel (b) one curve and one star per run."""
    rows = exudyn.peer_table(checks).data.splitlines()
    assert len(rows) == 2 + len(checks) and rows[2].startswith("| uniform | ")
    fig = exudyn.figure(checks)
    assert isinstance(fig, Figure)
    left, right = fig.axes
    worst = max(exudyn.moving(checks).values(), key=lambda c: c.error["paper"])
    np.testing.assert_allclose(left.lines[0].get_ydata(), 1e3 * worst.models["axial inertia"])
    assert len(right.lines) == 2 * len(checks)


def test_exudyn_with_a_tip_mass_agrees_with_the_tip_body_terms():
    """Reference: EXUDYN (validation/exudyn_tip_mass.json), a 1 kg point mass on the free end of
    the same soft beam, uniform (L̈ = 0) and b = 0.05 exponential deployments, extrapolated to
    h -> 0. ``Beam(..., tip_mass=1, axial_inertia=True)`` (n = 10, DOP853) agrees within the mesh
    uncertainty (measured 0.0068 % and 0.034 % against 0.017 % and 0.060 %); without the body's
    share of the axial force the exponential run misses by 17 %, and the bare beam both by more
    than 100 %. The margin: the truncation at n = 10, 1e-4 of the peak (n = 10 against 14)."""
    data = exudyn.load(exudyn.TIP_DATA_FILE)
    assert data.parameters["tip_mass_kg"] == 1.0 and set(data.runs) == {"uniform",
                                                                       "exponential_0.05"}
    checks = exudyn.peer_check(data, modes=10, rtol=1e-10, method="DOP853")
    for key, check in checks.items():
        assert check.error["axial inertia"] < check.uncertainty + 1e-4, (key, check.error)
        bare = ap.integrate(ap.Case(ap.Beam(1.0, 1.0, axial_inertia=True), check.schedule,
                                    [data.parameters["amplitude_a"]], [0.0], check.t[-1]),
                            check.t, n=10)
        peak = np.abs(check.extrapolated).max()
        assert np.abs(bare.deflection - check.extrapolated).max() > peak, key
    assert checks["exponential_0.05"].error["paper"] > 0.1, "the body's axial force matters"

"""The EXUDYN peer check (validation/exudyn_deployment.py): one coarse run regenerated and compared
with the committed data file (slow), and the data file's own arithmetic (fast)."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from appendage.shapes import cantilever_roots
from appendage.studies import exudyn

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "validation" / "exudyn_deployment.py"
DATA = ROOT / "validation" / "exudyn_deployment.json"
CASE, MESH = "exponential_0.1", 0  # the shortest run (11 s of deployment, ~5 s CPU at h = 1/16 m)

# EXUDYN repeats itself bit for bit on one machine (two runs of the script: identical tips).
# Elsewhere, another libm or CPU rounds differently, and a Newton iteration may stop one step
# sooner or later: tightening the Newton tolerance from 1e-6 to 1e-8 moves the tip by 5e-8 of its
# peak. 1e-6 of the peak allows for that twenty times over, while a change of the model (mesh,
# step, stiffness, initial state) moves the tip by 1e-4 or more (the coarse mesh's own error is
# 2e-2, the extrapolations' mesh uncertainty 2e-3).
TOLERANCE = 1e-6


def stored():
    return json.loads(DATA.read_text())


@pytest.mark.slow
def test_a_coarse_run_reproduces_the_data_file(tmp_path):
    exudyn = pytest.importorskip(
        "exudyn", reason="exudyn is not installed (pip install -r environment.txt pins 1.13.6)")
    record = stored()
    output = tmp_path / "run.json"
    nice = ["nice", "-n", "10"] if shutil.which("nice") else []
    subprocess.run([*nice, sys.executable, str(SCRIPT), "--case", CASE, "--mesh", str(MESH),
                    "--output", str(output)], check=True, cwd=ROOT, capture_output=True)
    rerun = json.loads(output.read_text())
    assert rerun["parameters"] == record["parameters"], "the script's parameters have changed"
    assert rerun["versions"]["exudyn"] == exudyn.__version__ == record["versions"]["exudyn"]
    old, new = record["cases"][CASE], rerun["cases"][CASE]
    assert new["schedule"] == old["schedule"]
    np.testing.assert_array_equal(new["t_s"], old["t_s"])
    h = f"{record['parameters']['meshes_h_m'][MESH]:g}"
    tip, reference = np.array(new["tip_deflection_m"][h]), np.array(old["tip_deflection_m"][h])
    assert np.abs(tip - reference).max() <= TOLERANCE * np.abs(reference).max()


def test_the_data_file_is_complete_and_its_extrapolation_is_the_richardson_one():
    record = stored()
    assert record["complete"]
    assert DATA.stat().st_size < 1_500_000
    meshes = record["parameters"]["meshes_h_m"]
    assert meshes[1] == meshes[0] / 2 and meshes[2] == meshes[0] / 4
    for name, case in record["cases"].items():
        u = [np.array(case["tip_deflection_m"][f"{h:g}"]) for h in meshes]
        assert all(len(x) == len(case["t_s"]) == record["parameters"]["output_points"] for x in u)
        first, second = (np.array(x) for x in case["extrapolated_m"].values())
        np.testing.assert_allclose(first, 2 * u[1] - u[0], rtol=0, atol=1e-15)
        np.testing.assert_allclose(second, 2 * u[2] - u[1], rtol=0, atol=1e-15)
        assert case["mesh_uncertainty_m"] == pytest.approx(np.abs(second - first).max())
        # EXUDYN's error is first order in h (the clamp sits inside a cubic element).
        assert 0.7 < case["observed_order"] < 1.3, name
        # The extrapolations agree to a few tenths of a per cent of the peak.
        assert case["mesh_uncertainty_m"] < 0.01 * np.abs(second).max(), name


def test_cycles_of_mode_1_against_closed_forms():
    """Reference: with ω_1 = √k_1 / L² (k_1 = EI λ_1⁴ / m, Eq. 8c), ∫ω_1 dt is
    √k_1 (1/L_0 - 1/L_end) / V under L = L_0 + V t and √k_1 (1/L_0² - 1/L_end²) / (2b) under
    L = L_0 e^(bt); the trapezoid rule on 20001 times is within 1e-6 of them."""
    data = exudyn.load()
    p = data.parameters
    root_k = np.sqrt(p["EI_N_m2"] / p["m_kg_per_m"]) * cantilever_roots(1)[0] ** 2
    for key, run in data.runs.items():
        L0, L1 = run.schedule.length([0.0, run.t_end])
        if key == "uniform":
            expected = root_k * (1 / L0 - 1 / L1) / run.schedule.V
        elif key.startswith("exponential"):
            expected = root_k * (1 / L0**2 - 1 / L1**2) / (2 * run.schedule.rate_constant)
        else:
            continue
        assert exudyn.cycles(data, key) == pytest.approx(expected / (2 * np.pi), rel=1e-6), key

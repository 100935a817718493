"""The peer check of the deploying beam: EXUDYN's geometrically exact model against the paper's
Eq. 7 and against Eq. 7 with the axial force of the accelerating deployment (the page "What the
model leaves out", and ``validation/compare_models.py``).

``validation/exudyn_deployment.py`` pushes a soft beam of planar ANCF cable elements through a
sliding clamp along a prescribed L(t) (uniform, Eq. 9; exponential, Eq. 17; square-linear,
Eq. 23), from f_1(0) = a, every other f_i and every ḟ_i zero, on three meshes h, h/2, h/4, and
writes the tip deflection, its Richardson extrapolations 2u(h/2) - u(h) and 2u(h/4) - u(h/2) and
their largest difference (the mesh uncertainty) to ``validation/exudyn_deployment.json``.
``load`` reads that file (``PeerData``), ``PeerData.case`` gives the same deployment as a
``Case``, and ``peer_check`` compares the two models with the finer extrapolation.
``validation/exudyn_deployment.py --tip-mass`` writes the same for a beam with a point mass at its
tip (``TIP_DATA_FILE``, its ``tip_mass_kg`` among the parameters): the check of the tip body's
terms (``Beam(..., tip_mass)``), with and without the body's share of the axial force.
"""

import json
from dataclasses import dataclass
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from ..cases import Case
from ..display import markdown_table
from ..envelopes import modal_frequency
from ..figures import CYCLE, DPI, percent, sci
from ..numerical import integrate
from ..schedules import Exponential, SquareLinear, Uniform
from ..systems import Beam
from .buckling import buckling_length
from .switches import RTOL

DATA_FILE = Path(__file__).resolve().parents[3] / "validation" / "exudyn_deployment.json"
"""The data file that ``validation/exudyn_deployment.py`` writes (in the source tree)."""

TIP_DATA_FILE = DATA_FILE.with_name("exudyn_tip_mass.json")
"""The data file of the runs with a point mass at the tip (``--tip-mass``)."""

LAWS = {"Uniform": (Uniform, "V"), "Exponential": (Exponential, "b"),
        "SquareLinear": (SquareLinear, "c")}
"""The data file's length laws: its name of each, the schedule and the key of its parameter."""

MODELS = {"paper": False, "axial inertia": True}
"""The two models compared: label and ``Beam``'s axial_inertia."""


def schedule(description):
    """The schedule of a data file's ``schedule`` record: {"law": "Uniform", "L0": m, "V": m/s},
    {"law": "Exponential", "L0", "b": 1/s} or {"law": "SquareLinear", "L0", "c": m²/s}."""
    law = description.get("law")
    if law not in LAWS:
        raise ValueError(f"schedule law must be one of {', '.join(LAWS)}, got {law!r}")
    kind, key = LAWS[law]
    return kind(description["L0"], description[key])


@dataclass(frozen=True, eq=False)
class PeerRun:
    """One deployment of the data file: ``schedule``, ``t_end`` and the output times ``t`` (s),
    ``meshes`` {h (m): EXUDYN's tip deflection (m)}, ``extrapolated`` (the two Richardson
    extrapolations, coarser first, m), ``uncertainty`` (their largest difference, m) and the
    ``order`` of convergence observed on the three meshes."""

    schedule: object
    t_end: float
    t: np.ndarray
    meshes: dict
    extrapolated: list
    uncertainty: float
    order: float


@dataclass(frozen=True, eq=False)
class PeerData:
    """The data file: ``parameters`` (the beam, the initial amplitude, the meshes and step, as
    written), ``versions``, ``wall_time`` (s), ``date`` and ``runs`` {case key: PeerRun}."""

    parameters: dict
    versions: dict
    wall_time: float
    date: str
    runs: dict

    def beam(self, axial_inertia=False):
        """The soft beam of the data file, with or without the axial force, and with the file's
        tip mass (none in the first data file)."""
        p = self.parameters
        return Beam(p["EI_N_m2"], p["m_kg_per_m"], axial_inertia=axial_inertia,
                    tip_mass=p.get("tip_mass_kg", 0.0))

    def case(self, key, axial_inertia=False):
        """Run ``key`` as a ``Case``: EXUDYN's initial state, f_1(0) = a, the rest at rest."""
        run = self.runs[key]
        return Case(self.beam(axial_inertia), run.schedule, [self.parameters["amplitude_a"]],
                    [0.0], run.t_end)


def load(path=DATA_FILE):
    """The ``PeerData`` of the data file at ``path`` (a FileNotFoundError that says how to make it
    if there is none)."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"{path} is missing: run `python validation/exudyn_deployment.py`")
    record = json.loads(path.read_text())
    runs = {key: PeerRun(schedule=schedule(entry["schedule"]), t_end=entry["t_end_s"],
                         t=np.asarray(entry["t_s"]),
                         meshes={float(h): np.asarray(u)
                                 for h, u in entry["tip_deflection_m"].items()},
                         extrapolated=[np.asarray(u) for u in entry["extrapolated_m"].values()],
                         uncertainty=entry["mesh_uncertainty_m"], order=entry["observed_order"])
            for key, entry in record["cases"].items()}
    return PeerData(record["parameters"], record["versions"], record["wall_time_s"],
                    record["date"], runs)


@dataclass(frozen=True, eq=False)
class PeerCheck:
    """One run against the two models, relative to the peak of the model with axial inertia:
    ``models`` {label: tip deflection (m) at ``t``}, ``extrapolated`` (EXUDYN's finer
    extrapolation, m), ``error`` {label: max_t |extrapolated - model| / peak}, ``mesh_error``
    {h: max_t |u_h - model with axial inertia| / peak}, ``uncertainty`` (the mesh uncertainty /
    peak), the observed ``order`` and the run's ``schedule``."""

    t: np.ndarray
    models: dict
    extrapolated: np.ndarray
    error: dict
    mesh_error: dict
    uncertainty: float
    order: float
    schedule: object


def peer_check(data, modes=10, rtol=RTOL, method="magnus"):
    """{case key: PeerCheck} of every run of ``data`` against both models (``method`` at
    ``rtol``, ``modes`` modes)."""
    checks = {}
    for key, run in data.runs.items():
        models = {label: integrate(data.case(key, inertia), run.t, n=modes, method=method,
                                   rtol=rtol).deflection for label, inertia in MODELS.items()}
        scale = np.abs(models["axial inertia"]).max()
        checks[key] = PeerCheck(
            t=run.t, models=models, extrapolated=run.extrapolated[-1],
            error={label: float(np.abs(run.extrapolated[-1] - u).max() / scale)
                   for label, u in models.items()},
            mesh_error={h: float(np.abs(u - models["axial inertia"]).max() / scale)
                        for h, u in run.meshes.items()},
            uncertainty=run.uncertainty / scale, order=run.order, schedule=run.schedule)
    return checks


def label(key):
    """A run's key as the page names it: 'exponential_0.05' as 'exponential, b = 0.05'."""
    return key.replace("_", " ").replace("exponential ", "exponential, b = ")


def moving(checks):
    """The checks of the runs whose deployment accelerates or decelerates (L̈ ≠ 0: all but the
    uniform one), where the two models differ."""
    return {key: c for key, c in checks.items() if not isinstance(c.schedule, Uniform)}


def cycles(data, key):
    """The cycles of mode 1 at its bare frequency ω_1 = (EI λ_1⁴ / m L⁴)^(1/2) (Eq. 8c) in run
    ``key``: ∫ω_1 dt / 2π over [0, t_end] (trapezoid rule on 20001 times). The axial force
    lowers ω_1 below this, and past the buckling length of the fastest run it has none."""
    case = data.case(key)
    t = np.linspace(0.0, case.t_end, 20001)
    omega = modal_frequency(case, t, 1)[0]
    return float(np.sum((omega[1:] + omega[:-1]) / 2 * np.diff(t)) / (2 * np.pi))


def _share(x):
    return percent(x, 2 if x < 0.01 else 1)


def peer_table(checks):
    """The page's table of ``peer_check``: per run, EXUDYN against each model, the mesh
    uncertainty and the observed order."""
    rows = [[label(key), percent(c.error["axial inertia"], 2), _share(c.error["paper"]),
             percent(c.uncertainty, 2), f"{c.order:.2f}"] for key, c in checks.items()]
    return markdown_table(["case", "EXUDYN vs the model with axial inertia",
                           "EXUDYN vs the paper's model", "mesh uncertainty", "observed order"],
                          rows)


def quoted(data, checks):
    """The numbers the page's prose quotes from the data file and ``peer_check``, formatted, by
    glue name (without the page's prefix: 'exudyn_paper_min', ...): with the largest mesh
    uncertainty, the range of mode 1's ``cycles`` over the runs, and the Greenhill buckling
    length (``buckling.buckling_length``) of the fastest exponential run."""
    p, accelerated = data.parameters, moving(checks).values()
    uniform = next(c for c in checks.values() if isinstance(c.schedule, Uniform))
    paper = [c.error["paper"] for c in accelerated]
    text = {"paper_min": _share(min(paper)), "paper_max": _share(max(paper)),
            "uniform": _share(uniform.error["paper"]), "version": data.versions["exudyn"],
            "EI": f"{p['EI_N_m2']:g}", "m": f"{p['m_kg_per_m']:g}", "EA": sci(p["EA_N"], 0),
            "L0": f"{p['L0_m']:g}", "Lend": f"{p['L_end_m']:g}", "a": f"{p['amplitude_a']:g}",
            "meshes": ", ".join(f"1/{round(1 / h)}" for h in p["meshes_h_m"]),
            "step": f"{p['time_step_s']:g}", "wall": f"{data.wall_time / 60:.0f}",
            "rates": ", ".join(f"{run.schedule.rate_constant:g}" for run in data.runs.values()
                               if isinstance(run.schedule, Exponential)),
            "uncertainty_max": _share(max(c.uncertainty for c in checks.values()))}
    turns = [cycles(data, key) for key in data.runs]
    fastest = max(run.schedule.rate_constant for run in data.runs.values()
                   if isinstance(run.schedule, Exponential))
    text.update({"cycles_min": f"{min(turns):.1f}", "cycles_max": f"{max(turns):.1f}",
                 "fastest_rate": f"{fastest:g}",
                 "greenhill_length": f"{buckling_length(data.beam(), fastest):.2f}"})
    return {f"exudyn_{key}": value for key, value in text.items()}


def figure(checks):
    """The page's figure of ``peer_check``: (a) the tip deflection in the run where the two models
    differ most, EXUDYN's extrapolation (circles) on the model with axial inertia (solid) and the
    paper's (dashed); (b) per run, the largest difference of each mesh from the model with axial
    inertia against h, with the extrapolation as a star at h/2 of the finest."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(8.4, 3.8), layout="constrained", dpi=DPI)
    key, worst = max(moving(checks).items(), key=lambda item: item[1].error["paper"])
    for model, (color, style) in zip(("axial inertia", "paper"), CYCLE, strict=False):
        text = "model with axial inertia" if model == "axial inertia" else "paper's model"
        left.plot(worst.t, 1e3 * worst.models[model], color=color, linestyle=style, label=text)
    left.plot(worst.t[::5], 1e3 * worst.extrapolated[::5], linestyle="none", marker="o",
              markersize=3.5, markerfacecolor="none", color="black", label="EXUDYN, h → 0")
    left.set_title(f"(a) exponential, b = {key.split('_')[1]} s⁻¹")
    left.legend(loc="upper right", fontsize=9)
    for (name, c), (color, style) in zip(checks.items(), CYCLE, strict=False):
        h = np.array(sorted(c.mesh_error))
        right.loglog(h, [c.mesh_error[x] for x in h], color=color, linestyle=style, marker="o",
                     label=label(name))
        right.loglog(h[0] / 2, c.error["axial inertia"], marker="*", color=color, markersize=9,
                     linestyle="none")
    right.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=9, borderaxespad=0)
    right.set_xticks([h[0] / 2, *h], ["h → 0", *[f"1/{round(1 / x)}" for x in h]])
    right.minorticks_off()
    left.set_xlabel("time t (s)")
    left.set_ylabel("tip deflection u(L, t) (mm)")
    right.set_xlabel("element length h (m)")
    right.set_ylabel("largest |EXUDYN − model| / peak")
    right.set_title("(b) mesh convergence (stars: h → 0)")
    return fig

"""Benchmark problems for other codes, and their reference solutions (the page "Benchmarks for your
code"; ``python -m appendage score`` and ``scoring.py`` judge a result against them).

Each problem (``PROBLEMS``) is a case file in ``benchmark_data/problems/`` (the keys:
``appendage.casefile``; every number in SI units) solved in two models: ``"paper"``, the paper's
Eq. 7 / Eq. 35 (every switch off, as the file says), and ``"full"``, the book's fullest model of
the system (``Problem.full``: ``axial_inertia`` for a beam, ``studies.switches.FULLEST``'s three
switches for a tether). The switches could be written in a case file; the file holds the paper's
model and the problem the fuller one, so that one file defines the physics of both.

``reference`` solves a problem in both models on ``Problem.samples`` times evenly spaced in the
bare phase of mode 1 (``envelopes.phase_times``), with ``Problem.modes`` modes by the Magnus
integrator at ``RTOL``, and estimates the error of each value from three differences to other
solutions on the same times: with ``Problem.modes - EXTRA_MODES`` modes (truncation), at
``RTOL / 100`` (step control), and by an independent route, DOP853 at ``RTOL`` or, for a
square-linear beam, Eq. 29 exactly (``numerical.square_exact``). The uncertainty is ``MARGIN``
times the sum of their largest values. The cubic-spline interpolation error between the samples
(against a solution at the midpoints) is stated beside it. ``write`` and ``read`` keep a reference
as CSV (``t_s``, ``u_paper_m``, ``u_full_m``) with a commented JSON header; ``regenerate`` writes
every problem's file (``make benchmarks-data``).
"""

import json
import math
import platform
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy
from scipy.interpolate import CubicSpline

from .casefile import STEPPED_COST, clock, read_case
from .cases import Case
from .envelopes import phase_times
from .magnus import ErrorControlWarning
from .numerical import integrate, square_exact
from .schedules import SquareLinear
from .studies.switches import FULLEST, SWITCHES, with_switches

DATA = Path(__file__).resolve().parent / "benchmark_data"
"""The package's benchmark data: ``problems/NAME.toml`` and the references ``NAME.csv``."""

MODELS = ("paper", "full")
"""The two models of every problem."""

RTOL = 1e-10
"""rtol of the Magnus integrator for the references."""

EXTRA_MODES = 4
"""The truncation estimate compares ``Problem.modes`` with this many fewer modes."""

MARGIN = 2.0
"""The uncertainty is this multiple of the sum of the three differences, each an estimate of one
error of the reference: the truncation's an overestimate (the reference has the more modes), the
step control's the reference's own (against a solution at a hundredth of its rtol), the route's
both integrators' errors together; the margin covers what a difference of two solutions misses."""

DOP853_BUDGET = 4e5
"""Most evaluations spent on the DOP853 check (``casefile.STEPPED_COST``'s estimate, Φ_n times
its evaluations per radian); beyond it, about two minutes, the check is skipped and says so."""

BEAM_FULL = {"axial_inertia": True}
TETHER_FULL = SWITCHES["tether"][FULLEST["tether"]]


@dataclass(frozen=True)
class Problem:
    """One benchmark: its ``name`` (the case file's stem), a ``title``, what it ``exercises`` that
    the others do not, the ``full`` model's switches, the reference's ``modes`` and ``samples``,
    and the ``source`` of the data (the paper's table or another run)."""

    name: str
    title: str
    exercises: str
    full: dict
    modes: int
    samples: int
    source: str

    @property
    def path(self):
        """The problem's case file."""
        return DATA / "problems" / f"{self.name}.toml"

    @property
    def reference_path(self):
        """The reference's CSV file."""
        return DATA / f"{self.name}.csv"

    def case(self, model="paper"):
        """The problem as a ``Case`` in ``model`` ("paper" or "full")."""
        if model not in MODELS:
            raise ValueError(f"model must be one of {', '.join(MODELS)}, got {model!r}")
        case, _ = read_case(self.path)
        return case if model == "paper" else with_switches(case, **self.full)


PROBLEMS = {p.name: p for p in (
    Problem("uniform", "uniform extension of the paper's beam", "Table 2; L̈ = 0, the two models "
            "coincide", BEAM_FULL, 12, 4001, "the paper, Tables 1 and 2"),
    Problem("exponential", "exponential extension of the paper's beam", "Table 2; accelerating, "
            "the axial force a compression", BEAM_FULL, 12, 8001, "the paper, Tables 1 and 2"),
    Problem("square", "square-linear extension of the paper's beam", "Table 2; decelerating, "
            "Eq. 29 exact", BEAM_FULL, 12, 2001, "the paper, Tables 1 and 2"),
    Problem("tether", "exponential retrieval of the paper's tether", "Table 2; the tension's "
            "weight, reeling and orbit terms", TETHER_FULL, 20, 2001,
            "the paper, Tables 1 and 2"),
    Problem("soft-decelerating", "decelerating deployment of a soft beam", "the axial force a "
            "tension, felt by a soft beam", BEAM_FULL, 16, 2001,
            "EXUDYN's run square_linear (validation/)"),
    Problem("soft-fast", "fast exponential deployment of a soft beam", "abs(L̇/L)/ω₁ up to 1; "
            "past the buckling length", BEAM_FULL, 16, 2001,
            "EXUDYN's run exponential_0.1 (validation/)"),
    Problem("retraction", "exponential retraction of a soft beam", "a shortening beam, the "
            "axial force a compression", BEAM_FULL, 16, 2001, "new: appendage.benchmark"),
    Problem("tether-fast", "fast exponential retrieval of the paper's tether", "a reeling "
            "acceleration that lowers the tension by a quarter", TETHER_FULL, 20, 2001,
            "new: appendage.benchmark"),
    Problem("soft-tip-mass", "exponential deployment of a soft beam with a tip mass", "a tip "
            "body (M/(mL) 0.5 → 1/6) and its share of the axial force", BEAM_FULL, 16, 2001,
            "EXUDYN's run exponential_0.05 with a 1 kg tip mass (validation/)"),
)}
"""The benchmark problems by name."""


def problem(name):
    """The ``Problem`` called ``name`` (a ValueError naming the problems if there is none)."""
    if name not in PROBLEMS:
        raise ValueError(f"problem must be one of {', '.join(PROBLEMS)}, got {name!r}")
    return PROBLEMS[name]


@dataclass(frozen=True, eq=False)
class Reference:
    """A reference solution: times ``t`` (s), the deflection ``u`` {model: array (m)} (tip of a
    beam, midpoint of a tether) and the ``metadata`` of its header (units, models, n, rtol, the
    error estimates and ``uncertainty`` {model: m}, package version)."""

    t: np.ndarray
    u: dict
    metadata: dict

    def peak(self, model):
        """max |u| (m) of ``model``."""
        return float(np.abs(self.u[model]).max())

    def relative_uncertainty(self, model):
        """The uncertainty of ``model`` relative to its peak."""
        return self.metadata["uncertainty_m"][model] / self.peak(model)


def _dop853_evaluations(case, n):
    """casefile's estimate of DOP853's evaluations at ``RTOL`` for ``case`` with ``n`` modes: the
    bare phase of mode n times the evaluations per radian."""
    kappa, p = case.system.stiffness_law(n)
    phase = math.sqrt(kappa[-1]) * abs(clock(case.schedule, case.t_end, p / 2))
    per_radian, exponent = STEPPED_COST["DOP853"]
    return phase * per_radian * (1e-10 / RTOL) ** exponent


def _check(case, t, n):
    """(name, deflection) of the independent route: Eq. 29 for a square-linear beam, else DOP853
    if it fits ``DOP853_BUDGET``, else (reason, None)."""
    if isinstance(case.schedule, SquareLinear) and case.system.kind == "beam":
        padded = Case(case.system, case.schedule, *case.initial_state(n), case.t_end)
        return "Eq. 29 (square_exact)", square_exact(padded, t).deflection
    cost = _dop853_evaluations(case, n)
    if cost > DOP853_BUDGET:
        return f"none: DOP853 would need about {cost:.1g} evaluations", None
    return "DOP853", integrate(case, t, n=n, method="DOP853", rtol=RTOL).deflection


def _solve(case, t, n, rtol=RTOL):
    with warnings.catch_warnings():
        # at RTOL / 100 the phase's round-off (ε Φ_n: 5.2e-12 in `square`) may exceed the rtol
        # asked, and the integrator warns; it stays below RTOL, so the difference from the
        # reference still measures the reference's error
        warnings.simplefilter("ignore", ErrorControlWarning)
        return integrate(case, t, n=n, method="magnus", rtol=rtol).deflection


def reference(p):
    """The ``Reference`` of problem ``p`` (a ``Problem``), both models, with its error estimates
    (module docstring)."""
    paper = p.case("paper")
    t = phase_times(paper, p.samples)
    middle = (t[1:] + t[:-1]) / 2
    u, estimates, uncertainty, interpolation, checks = {}, {}, {}, {}, {}
    for model in MODELS:
        case = p.case(model)
        u[model] = _solve(case, t, p.modes)
        peak = float(np.abs(u[model]).max())
        check, checked = _check(case, t, p.modes)
        differences = {
            "truncation": np.abs(u[model] - _solve(case, t, p.modes - EXTRA_MODES)).max(),
            "rtol": np.abs(u[model] - _solve(case, t, p.modes, RTOL / 100)).max(),
            "route": 0.0 if checked is None else np.abs(u[model] - checked).max()}
        estimates[model] = {k: float(v) / peak for k, v in differences.items()}
        uncertainty[model] = MARGIN * float(sum(differences.values()))
        spline = CubicSpline(t, u[model])(middle)
        interpolation[model] = float(np.abs(spline - _solve(case, middle, p.modes)).max()) / peak
        checks[model] = check
    from . import __version__

    metadata = {
        "problem": p.name, "title": p.title, "exercises": p.exercises, "source": p.source,
        "case_file": f"problems/{p.name}.toml", "observed": paper.system.observed_point,
        "columns": {"t_s": "time, s", "u_paper_m": "deflection of the paper's model, m",
                    "u_full_m": "deflection of the full model, m"},
        "models": {"paper": "every switch off (Eq. 7 / Eq. 35)", "full": p.full},
        "method": "magnus", "rtol": RTOL, "modes": p.modes,
        "times": "evenly spaced in the bare phase of mode 1 (envelopes.phase_times)",
        "errors_relative_to_peak": estimates, "independent_route": checks,
        "margin": MARGIN, "uncertainty_m": uncertainty,
        "interpolation_error_relative_to_peak": interpolation,
        "versions": {"appendage": __version__, "numpy": np.__version__,
                     "scipy": scipy.__version__, "python": platform.python_version()}}
    return Reference(t, u, metadata)


def write(ref, path):
    """Write ``ref`` to ``path`` as CSV: one '# key: JSON' line per metadata entry, the header
    ``t_s,u_paper_m,u_full_m``, then one row per time: t to 17 significant digits (exactly), the
    deflections to 12 (a round-off of 5e-13 of each value)."""
    lines = [f"# {key}: {json.dumps(value, ensure_ascii=False)}"
             for key, value in ref.metadata.items()]
    lines.append("t_s,u_paper_m,u_full_m")
    lines += [f"{float(t)!r},{a:.12g},{b:.12g}"
              for t, a, b in zip(ref.t, ref.u["paper"], ref.u["full"], strict=True)]
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")


def read(path):
    """The ``Reference`` in the CSV file ``path`` (as ``write`` writes it)."""
    metadata, rows = {}, []
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        if line.startswith("# "):
            key, _, value = line[2:].partition(": ")
            metadata[key] = json.loads(value)
        elif line and not line.startswith("t_s"):
            rows.append([float(x) for x in line.split(",")])
    data = np.array(rows)
    return Reference(data[:, 0], {"paper": data[:, 1], "full": data[:, 2]}, metadata)


def load(name):
    """The committed reference of the problem ``name``."""
    return read(problem(name).reference_path)


def regenerate(names=None, directory=DATA):
    """Solve and write the references of ``names`` (default every problem) into ``directory``;
    returns the paths written."""
    paths = []
    for name in PROBLEMS if names is None else names:
        path = Path(directory) / f"{name}.csv"
        write(reference(problem(name)), path)
        paths.append(path)
    return paths

"""A user's own case from a TOML file (or a mapping of the same keys), for
``python -m appendage simulate CASE.toml``. Every key is checked; an unknown or missing key, or a
value out of range, is a ``ValueError`` naming it. The file, with units::

    [beam]                      # or [tether]: ms (kg), rho (kg/m), Omega (rad/s),
    EI = 500.0                  #   tether_weight, axial_inertia (true/false, default false)
    m = 0.5                     # beam: EI (N m²), m (kg/m), axial_inertia (default false)

    [deployment]
    law = "uniform"             # "uniform" (Eq. 9), "exponential" (17, 37), "square-linear" (23)
    L0 = 2.0                    # initial length, m
    duration = 300.0            # s
    L_end = 30.0                # final length, m; or the law's own constant instead:
                                #   V (m/s), rate_constant (1/s) or c (m²/s)

    [initial]                   # either a deflection in metres ...
    deflection = 0.1            # of the tip (beam) or the middle (tether) at t = 0, m
    velocity = 0.0              # its rate of change, m/s (default 0)
    mix = [1.0, 0.0, 0.0]       # each mode's share (default [1.0]); its length is the case's n
                                # ... or modal coordinates: f0 = [...], fdot0 = [...]
                                #   (m^(3/2) and m^(3/2)/s for a beam, m and m/s for a tether)

    [solve]                     # optional
    modes = 3                   # modes integrated (default: the case's n; at most 20)
    method = "magnus"           # or one of solve_ivp's (see integrate)
    rtol = 1e-10
    points = 20001              # output times of the CSV, evenly spaced over [0, duration]
"""

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import validation
from .cases import LENGTH_RANGE, MAX_INTEGRATED_MODES, Case
from .initial import modes_from_deflection
from .numerical import METHODS, rtol_range
from .schedules import Exponential, SquareLinear, Uniform
from .systems import Beam, Tether

LAWS = {law.law: (law.constant, law) for law in (Uniform, Exponential, SquareLinear)}
"""Each law's name in the file, its constant, and its schedule."""

SYSTEMS = {system.kind: (system, tuple(system.parameters), system.switches)
           for system in (Beam, Tether)}
"""Each system's table: its class, required numbers and optional switches."""

_CONSTANT_TEXT = {"V": ("V = ", "m/s"), "rate_constant": ("rate constant ", "1/s"),
                  "c": ("c = ", "m²/s")}
"""How ``describe`` names each law's constant, and its unit."""

MAX_POINTS = 1_000_001
"""Most output times accepted."""


@dataclass(frozen=True)
class Settings:
    """How to solve a case: ``method`` and ``rtol`` of ``integrate``, and ``points`` output times
    over [0, t_end]. (The modes integrated are the case's n: [solve] modes pads its initial
    conditions with zeros.)"""

    method: str = "magnus"
    rtol: float = 1e-10
    points: int = 20_001


def _table(data, key, where, required=True):
    value = data.get(key)
    if value is None:
        if required:
            raise ValueError(f"{where}: missing [{key}] table")
        return {}
    if not isinstance(value, dict):
        raise ValueError(f"{where}: {key} must be a table ([{key}])")
    return value


def _keys(table, name, allowed, required):
    unknown = sorted(set(table) - set(allowed))
    if unknown:
        raise ValueError(f"[{name}]: unknown key {unknown[0]!r}; allowed keys: "
                         f"{', '.join(allowed)}")
    missing = [k for k in required if k not in table]
    if missing:
        raise ValueError(f"[{name}]: missing key {missing[0]!r}")


def _system(data, where):
    present = [name for name in SYSTEMS if name in data]
    if len(present) != 1:
        raise ValueError(f"{where}: give exactly one of the tables [beam] or [tether], got "
                         f"{len(present)}")
    name = present[0]
    cls, numbers_, switches = SYSTEMS[name]
    table = _table(data, name, where)
    _keys(table, name, numbers_ + switches, numbers_)
    try:
        return cls(**table)
    except (TypeError, ValueError) as error:
        raise ValueError(f"[{name}]: {error}") from None


def _schedule(data, where):
    table = _table(data, "deployment", where)
    constants = tuple(constant for constant, _ in LAWS.values())
    _keys(table, "deployment", ("law", "L0", "duration", "L_end", *constants),
          ("law", "L0", "duration"))
    law = table["law"]
    if not isinstance(law, str) or law not in LAWS:
        raise ValueError(f"[deployment]: law must be one of {', '.join(map(repr, LAWS))}, "
                         f"got {law!r}")
    constant, cls = LAWS[law]
    other = [k for k in constants if k in table and k != constant]
    if other:
        raise ValueError(f"[deployment]: {other[0]} is not a constant of the {law} law "
                         f"(its constant is {constant})")
    if ("L_end" in table) == (constant in table):
        raise ValueError(f"[deployment]: give exactly one of L_end (m) or {constant} for the "
                         f"{law} law")
    L0 = validation.positive("[deployment] L0", table["L0"])
    duration = validation.positive("[deployment] duration", table["duration"])
    if "L_end" in table:
        L_end = validation.positive("[deployment] L_end", table["L_end"])
        if L_end == L0:
            raise ValueError("[deployment]: L_end must differ from L0 (a fixed length is not a "
                             "deployment)")
        constant_from_end = {"uniform": lambda: (L_end - L0) / duration,
                             "exponential": lambda: math.log(L_end / L0) / duration,
                             "square-linear": lambda: (L_end**2 - L0**2) / duration}[law]
        try:
            value = constant_from_end()
        except OverflowError:
            low, high = LENGTH_RANGE
            raise ValueError(f"[deployment]: L_end = {L_end:g} m is out of range (the length "
                             f"must stay in [{low:g}, {high:g}] m)") from None
    else:
        value = table[constant]
    try:
        return cls(L0, value), duration
    except ValueError as error:
        raise ValueError(f"[deployment]: {error}") from None


def _initial(data, system, schedule, where):
    table = _table(data, "initial", where)
    by_deflection = {"deflection", "velocity", "mix"}
    by_modes = {"f0", "fdot0"}
    _keys(table, "initial", ("deflection", "velocity", "mix", "f0", "fdot0"), ())
    if (set(table) & by_deflection) and (set(table) & by_modes):
        raise ValueError("[initial]: give either deflection (with velocity, mix) or f0 and "
                         "fdot0, not both")
    if set(table) & by_modes:
        _keys(table, "initial", ("f0", "fdot0"), ("f0", "fdot0"))
        return (validation.finite_vector("[initial] f0", table["f0"]),
                validation.finite_vector("[initial] fdot0", table["fdot0"]))
    _keys(table, "initial", ("deflection", "velocity", "mix"), ("deflection",))
    try:
        return modes_from_deflection(system, schedule, table["deflection"],
                                     table.get("velocity", 0.0), table.get("mix", (1.0,)))
    except ValueError as error:
        raise ValueError(f"[initial]: {error}") from None


def _settings(data, where):
    table = _table(data, "solve", where, required=False)
    _keys(table, "solve", ("modes", "method", "rtol", "points"), ())
    method = table.get("method", "magnus")
    if method not in METHODS:
        raise ValueError(f"[solve]: method must be one of {', '.join(METHODS)}, got {method!r}")
    modes = table.get("modes")
    if modes is not None:
        modes = validation.count("[solve] modes", modes, MAX_INTEGRATED_MODES)
    points = validation.count("[solve] points", table.get("points", 20_001), MAX_POINTS, lower=2)
    rtol = validation.positive("[solve] rtol", table.get("rtol", 1e-10))
    low, high = rtol_range(method)
    if not low <= rtol <= high:
        raise ValueError(f"[solve] rtol must lie in [{low:.3g}, {high:g}] for method "
                         f"{method!r}, got {rtol:g}")
    return modes, Settings(method=method, rtol=rtol, points=points)


def case_from_mapping(data, where="case"):
    """(Case, Settings) from a mapping with the tables of the module docstring; ``where`` names
    the source in error messages. The case's name is "custom"."""
    if not isinstance(data, dict):
        raise ValueError(f"{where}: expected a table of tables, got {type(data).__name__}")
    unknown = sorted(set(data) - {"beam", "tether", "deployment", "initial", "solve"})
    if unknown:
        raise ValueError(f"{where}: unknown table [{unknown[0]}]; allowed: [beam] or [tether], "
                         f"[deployment], [initial], [solve]")
    system = _system(data, where)
    schedule, duration = _schedule(data, where)
    f0, fdot0 = _initial(data, system, schedule, where)
    modes, settings = _settings(data, where)
    if modes is not None and modes < len(f0):
        raise ValueError(f"[solve] modes must be at least the {len(f0)} modes given initial "
                         f"conditions in [initial] (and at most {MAX_INTEGRATED_MODES}), got "
                         f"{modes}")
    try:
        case = Case(system, schedule, f0, fdot0, duration)
        f0, fdot0 = case.initial_state(modes)
    except ValueError as error:
        raise ValueError(f"{where}: {error}") from None
    return Case(system, schedule, f0, fdot0, duration), settings


def read_case(path):
    """(Case, Settings) from the TOML file ``path`` (see the module docstring): returns the case,
    in SI units, and how to solve it."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise ValueError(f"cannot read the case file {path}: {error.strerror}") from None
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a text file (UTF-8 TOML expected)") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ValueError(f"{path}: not valid TOML: {error}") from None
    return case_from_mapping(data, where=str(path))


def describe(case):
    """A one-line description of ``case``'s system and length law, with units."""
    system, s = case.system, case.schedule
    text = f"{system.kind} " + ", ".join(f"{name} = {getattr(system, name):g} {unit}"
                                         for name, unit in system.parameters.items())
    on = [name for name in system.switches if getattr(system, name)]
    text += f" ({', '.join(on)} on)" if on else " (the paper's model)"
    L = case.schedule.length(np.array([0.0, case.t_end]))
    label, unit = _CONSTANT_TEXT[s.constant]
    return (f"{text}; {s.law}, {label}{getattr(s, s.constant):.4g} {unit}: L = {L[0]:.4g} m to "
            f"{L[1]:.4g} m in {case.t_end:g} s")

"""Where the paper's large-argument (asymptotic) forms hold, the study of "Your own appendage": each
mode of a case on the map of ε(ν, z) (``appendage.asymptotics.large_argument_error``), and the
design rule that reads it off the design parameters.

The error of the asymptotic form is set by a mode's smallest Bessel argument, reached at the
longest length of the run L_max. There z_i = s_i / Π: a number s_i of the mode alone (λ_i² for a
beam, Eq. 6c; 2iπ for the tether) over a dimensionless group Π of the design parameters, one per
closed form:

- uniform beam (Eq. 15, z_i = β_i / L): Π = abs(V) L_max / (EI/m)^(1/2);
- exponential beam (Eq. 21, z_i = β_ie (L_i/L)², β_ie of Eq. 20):
  Π = 2 abs(b) L_max² / (EI/m)^(1/2);
- exponential tether (Eq. 41, z_i = λ_i (L_o/L)^(1/2), λ_i of Eq. 40b):
  Π = abs(c) (ρ L_max / 3 m_s)^(1/2) / Ω.

The orders ν_i of the paper's model do not depend on the parameters, so mode i's asymptotic form
stays within a tolerance wherever Π ≤ s_i / z*(ν_i, tolerance) (``threshold_argument``)."""

from dataclasses import dataclass

import numpy as np

from ..analytical import bessel_arguments, closed_form
from ..asymptotics import large_argument_error, threshold_argument
from ..display import markdown_table
from ..figures import percent
from ..shapes import cantilever_roots


@dataclass(frozen=True)
class ModeRange:
    """Mode ``mode`` of a case on the map: its order ``nu`` and its smallest and largest Bessel
    arguments ``z_min``, ``z_max`` over the run (dimensionless)."""

    mode: int
    nu: float
    z_min: float
    z_max: float

    @property
    def error(self):
        """ε(ν, z_min): the largest error of the asymptotic form over the run, relative to the
        envelope (dimensionless)."""
        return float(large_argument_error(self.nu, self.z_min))

    @property
    def threshold(self):
        """z* of this order, below which ε exceeds 10 % (dimensionless)."""
        return float(threshold_argument(self.nu))


def mode_ranges(case, samples=2001):
    """The ``ModeRange`` of each mode of ``case``, from its Bessel arguments at ``samples`` evenly
    spaced times of the run (``bessel_arguments``); a list, mode 1 first."""
    nu, z = bessel_arguments(case, np.linspace(0.0, case.t_end, samples))
    return [ModeRange(i + 1, float(v), float(row.min()), float(row.max()))
            for i, (v, row) in enumerate(zip(nu, z, strict=True))]


def validity_table(marked):
    """The table of ``marked`` ({label: ModeRanges}): a row per mode with its order, smallest and
    largest argument, ε at the smallest and z* (ε = 10 %). Returns IPython Markdown
    (``display.markdown_table``)."""
    rows = [[label, m.mode, f"{m.nu:.3f}", f"{m.z_min:.3g}", f"{m.z_max:.4g}", percent(m.error, 1),
             f"{m.threshold:.3g}"] for label, modes in marked.items() for m in modes]
    return markdown_table(["case", "mode", "ν", "smallest z", "largest z", "ε at smallest z",
                           "z* (ε = 10 %)"], rows)


def _longest(case):
    return float(case.schedule.length(np.array([0.0, case.t_end])).max())


def _uniform_beam(case):
    system = case.system
    return abs(case.schedule.V) * _longest(case) / np.sqrt(system.EI / system.m)


def _exponential_beam(case):
    system = case.system
    return (2 * abs(case.schedule.rate_constant) * _longest(case) ** 2
            / np.sqrt(system.EI / system.m))


def _exponential_tether(case):
    system = case.system
    return (abs(case.schedule.rate_constant)
            * np.sqrt(system.rho * _longest(case) / (3 * system.ms)) / system.Omega)


_GROUPS = {"15": _uniform_beam, "21": _exponential_beam, "41": _exponential_tether}
"""Π of the module docstring by the equation number of the case's exact closed form."""


def _form(case):
    form = closed_form(case)
    if form.exact not in _GROUPS:
        raise ValueError(f"the design rule needs a Bessel closed form (Eqs. 15, 21, 41): "
                         f"{form.reason or f'the case has Eq. {form.exact}'}")
    return form


def design_group(case):
    """Π of the module docstring for ``case`` (dimensionless); a ValueError for a case without a
    Bessel closed form."""
    return float(_GROUPS[_form(case).exact](case))


def mode_numbers(case):
    """s_i of the module docstring for the modes of ``case``: λ_i² (beam) or 2iπ (tether);
    returns a dimensionless array of shape (n,)."""
    if _form(case).exact == "41":
        return 2 * np.pi * np.arange(1, case.n + 1)
    return cantilever_roots(case.n) ** 2


def design_limits(case, tolerances=(0.01, 0.05, 0.10)):
    """The largest Π at which each mode's asymptotic form stays within each of ``tolerances``:
    s_i / z*(ν_i, tolerance), a dimensionless array of shape (n, len(tolerances)) (the orders
    ν_i are those of ``case``'s model)."""
    nu, _ = bessel_arguments(case, [0.0])
    return np.array([[s / threshold_argument(v, e) for e in tolerances]
                     for v, s in zip(nu, mode_numbers(case), strict=True)])


def rule_deviation(case, samples=2001):
    """max over the modes of abs(s_i / Π / z_i,min - 1), z_i,min the smallest argument of
    ``bessel_arguments`` over ``samples`` times of the run: how far the rule's smallest arguments
    are from the closed form's (round-off if the rule holds; dimensionless)."""
    _, z = bessel_arguments(case, np.linspace(0.0, case.t_end, samples))
    return float(np.abs(mode_numbers(case) / design_group(case) / z.min(axis=1) - 1).max())


def design_table(cases, tolerances=(0.01, 0.05, 0.10)):
    """The design rule's table for ``cases`` ({name: case}): a row per mode with the largest Π for
    each of ``tolerances`` (``design_limits``), and, on the first row of each law, its name and
    the case's own Π. Returns IPython Markdown (``display.markdown_table``)."""
    rows = []
    for case in cases.values():
        for i, limits in enumerate(design_limits(case, tolerances)):
            first = i == 0
            rows.append([f"{case.schedule.law} {case.system.kind}" if first else "", i + 1,
                         *(f"{x:.3g}" for x in limits),
                         f"{design_group(case):.3g}" if first else ""])
    return markdown_table(["law", "mode", *(f"Π ≤ ({100 * e:g} %)" for e in tolerances),
                           "Π of the paper's case"], rows)

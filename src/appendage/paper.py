"""The paper's facts in one place: its four cases (Tables 1 and 2 and the initial conditions stated
in the text) and its four figures (``FIGURES``: one ``PaperFigure`` record each)."""

from dataclasses import dataclass

import numpy as np

from .cases import Case
from .schedules import Exponential, SquareLinear, Uniform
from .systems import Beam, Tether

BEAM = Beam(EI=3798.0, m=0.599)
"""Table 1, beam type: bending stiffness 3798 N m², mass per length 0.599 kg/m."""

TETHER = Tether(ms=550.0, rho=8.3e-3, Omega=1.16e-3)
"""Table 1, tether type (550 kg, 8.3e-3 kg/m) and Table 2's orbital rate 1.16e-3 rad/s."""

BEAM_F0 = np.array([2e-1, 3e-2, 7e-3])
"""f_io of the beam cases (text after Eq. 16b), m^(3/2)."""

TETHER_F0 = np.array([50.0, 10.0, 2.0])
"""f_io of the tether case (text after Eq. 43), m."""

L_INITIAL = 2.0        # m, Table 2, all beam cases
DEPLOY_TIME = 592.0    # s, Table 2, all beam cases
V = 0.25               # m/s, Table 2, uniform extension
B = 7.29e-3            # 1/s, Table 2, exponential extension
C_SQUARE = 38.0        # m²/s, Table 2, square extension
L0_TETHER = 20_000.0   # m, Table 2, tether retrieval
C_TETHER = 3.5e-4      # 1/s, Table 2, tether retrieval (Eq. 37, c > 0 retrieves)
RETRIEVAL_TIME = 5000.0  # s, Table 2


def _uniform():
    # ḟ_i(0) = (V / L_i) f_io (text after Eq. 16b)
    return Case(BEAM, Uniform(L_INITIAL, V), BEAM_F0, V / L_INITIAL * BEAM_F0, DEPLOY_TIME,
                name="uniform")


def _exponential():
    # ḟ_i(0) = b f_io (text after Eq. 22b)
    return Case(BEAM, Exponential(L_INITIAL, B), BEAM_F0, B * BEAM_F0, DEPLOY_TIME,
                name="exponential")


def _square():
    # ḟ_i(0) = (c / 2 L_i²) f_io (text after Eq. 32)
    return Case(BEAM, SquareLinear(L_INITIAL, C_SQUARE), BEAM_F0,
                C_SQUARE / (2 * L_INITIAL**2) * BEAM_F0, DEPLOY_TIME, name="square")


def _tether():
    # ḟ_i(0) = (c / 2) f_io (text after Eq. 43); retrieval L = L_o exp(-c t), Eq. 37
    return Case(TETHER, Exponential(L0_TETHER, -C_TETHER), TETHER_F0, C_TETHER / 2 * TETHER_F0,
                RETRIEVAL_TIME, name="tether")


_CASES = {"uniform": _uniform, "exponential": _exponential, "square": _square, "tether": _tether}
CASE_NAMES = tuple(_CASES)
"""The names ``paper_case`` accepts (also ``appendage.CASE_NAMES``), in the order of the paper's
Figs. 2-5."""


def paper_case(name):
    """The paper's case ``name``: "uniform", "exponential", "square" or "tether". Returns a new
    ``Case`` (Tables 1, 2; f0 in m^(3/2) for the beams, m for the tether)."""
    if name not in _CASES:
        raise ValueError(f"name must be one of {', '.join(map(repr, CASE_NAMES))}; got {name!r}")
    return _CASES[name]()


@dataclass(frozen=True)
class PaperFigure:
    """One figure of the paper: its ``number``, the name of its ``case`` (``paper_case(case)``),
    its ``title`` (what it shows, for a figure's heading) and the time ``window`` (start, stop), in
    s, that the book's zoomed view of it shows."""

    number: int
    case: str
    title: str
    window: tuple


FIGURES = {figure.case: figure for figure in (
    PaperFigure(2, "uniform", "uniform extension of a beam", (0.0, 1.0)),
    PaperFigure(3, "exponential", "exponential extension of a beam", (0.0, 1.0)),
    PaperFigure(4, "square", "square-linear extension of a beam", (0.0, 1.0)),
    PaperFigure(5, "tether", "exponential retrieval of a tether", (4000.0, 5000.0)),
)}
"""The paper's Figs. 2-5 by case name, in the order of ``CASE_NAMES``. The zoom windows: a few
periods of the fastest mode of the beams at the start; for the tether, the end of the retrieval,
where the solutions part most."""

"""The paper's facts in appendage.paper: one record per figure (``FIGURES``) against the paper's
own numbering (Figs. 2-5 in the order of its cases) and against the cases the records name."""

import numpy as np
import pytest

import appendage as ap
from appendage.comparison import compare
from appendage.paper import FIGURES, PaperFigure


def test_one_record_per_figure_in_the_papers_order():
    """Reference: the paper's Figs. 2, 3, 4, 5 show its uniform, exponential, square-linear and
    tether cases, in that order."""
    assert list(FIGURES) == list(ap.CASE_NAMES)
    assert [figure.number for figure in FIGURES.values()] == [2, 3, 4, 5]
    assert all(isinstance(figure, PaperFigure) and figure.case == name
               for name, figure in FIGURES.items())


@pytest.mark.parametrize("name", ap.CASE_NAMES)
def test_each_record_describes_its_case(name):
    """The title names the case's system and length law (the systems' and schedules' own words),
    and the zoom window lies inside the run."""
    figure, case = FIGURES[name], ap.paper_case(name)
    assert case.system.kind in figure.title and case.schedule.law in figure.title
    start, stop = figure.window
    assert 0.0 <= start < stop <= case.t_end


@pytest.mark.filterwarnings("ignore::appendage.AsymptoticValidityWarning")
def test_compare_zooms_into_the_figures_window():
    case = ap.paper_case("tether")
    comparison = compare(case, n_dense=101, n_sampled=11, n_window=11)
    assert comparison.window == FIGURES["tether"].window
    window = comparison.bessel.t[(comparison.bessel.t >= 4000.0)]
    assert np.allclose(window, np.linspace(4000.0, 5000.0, 11))

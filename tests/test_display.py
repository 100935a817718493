"""appendage.display: tables and typeset lines against their text written out by hand."""

import pytest
import sympy as sp

from appendage.display import markdown_table, show_math


def test_a_table_is_its_header_a_rule_and_its_rows():
    table = markdown_table(["mode", "$\\nu_i$"], [[1, "0.869"], ["2", 2.08]])
    assert table.data == "| mode | $\\nu_i$ |\n| --- | --- |\n| 1 | 0.869 |\n| 2 | 2.08 |"


def test_a_table_without_rows_is_its_header():
    assert markdown_table(["a"], []).data == "| a |\n| --- |"


@pytest.mark.parametrize("rows, message", [([["1"]], "rows\\[0\\] has 1 cells; the header has 2"),
                                           ([["a|b", "c"]], "may not hold '\\|'")])
def test_a_malformed_row_is_refused(rows, message):
    with pytest.raises(ValueError, match=message):
        markdown_table(["x", "y"], rows)


def test_a_typeset_line_joins_latex_and_sympy(monkeypatch):
    shown = []
    monkeypatch.setattr("appendage.display.display", shown.append)
    x = sp.Symbol("x")
    show_math(r"\alpha =", x**2 / 2)
    assert shown[0].data == r"\alpha =\quad \frac{x^{2}}{2}"

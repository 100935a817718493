"""What a page displays besides figures: every table (``markdown_table``) and every typeset line
of a derivation (``show_math``)."""

from IPython.display import Markdown, Math, display


def markdown_table(header, rows):
    """A Markdown table (an ``IPython.display.Markdown``, which a page displays and Jupyter Book
    renders as a table) from ``header``, a sequence of column titles, and ``rows``, sequences of
    cell texts of the same length; cells may hold MyST Markdown and math (``$...$``)."""
    header = [str(h) for h in header]
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for k, row in enumerate(rows):
        row = [str(cell) for cell in row]
        if len(row) != len(header):
            raise ValueError(f"rows[{k}] has {len(row)} cells; the header has {len(header)}")
        if any("|" in cell or "\n" in cell for cell in row):
            raise ValueError(f"rows[{k}]: a cell may not hold '|' or a line break")
        lines.append("| " + " | ".join(row) + " |")
    return Markdown("\n".join(lines))


def show_math(*parts):
    """Display one typeset line joining ``parts`` with a space: a string is LaTeX, anything else
    (a SymPy expression) is typeset by ``sympy.latex``."""
    from sympy import latex

    display(Math(r"\quad ".join(p if isinstance(p, str) else latex(p) for p in parts)))

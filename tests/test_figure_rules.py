"""The check of the book's figure rules (appendage.figures.figure_problems, check_figure,
glue_figure, install_figure_check) on figures made bad on purpose, one rule each, and on a good
one. The references are hand computations: a text of s pt in a figure W inches wide after tight
cropping (plus 0.1 in of padding each side) shows at s·672/(72·W) px in the book's column."""

import json
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from appendage import figures
from appendage.figures import (
    DISPLAY_WIDTH,
    MIN_TEXT_PX,
    STYLE,
    check_figure,
    displayed_scale,
    figure_problems,
    install_figure_check,
    place_clear,
)

ROOT = Path(__file__).resolve().parents[1]


def _figure(width=6.0, height=3.0, xlabel="time t (s)", ylabel="$u_n - u_{20}$ (m)"):
    """A figure drawn as the book draws: ``STYLE``, constrained layout, one labelled panel."""
    with plt.rc_context(STYLE):
        fig = Figure(figsize=(width, height), layout="constrained", dpi=figures.DPI)
        ax = fig.subplots()
        x = np.linspace(0.0, 10.0, 201)
        ax.plot(x, np.sin(x), label="a sine")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        fig.legend(loc="outside lower center")
    return fig


def test_a_good_figure_passes():
    fig = _figure()
    assert figure_problems(fig) == []
    assert check_figure(fig) is fig


def test_the_scale_is_the_column_over_the_cropped_width():
    # hand computation: the scale is 672 / (72 (W_tight + 0.2)) px per pt
    fig = _figure(width=6.0)
    scale = displayed_scale(fig)   # draws the figure on an Agg canvas
    width = fig.get_tightbbox(fig.canvas.get_renderer()).width + 0.2
    assert 5.5 < width < 6.3, "constrained layout fills the figure"
    assert scale == pytest.approx(DISPLAY_WIDTH / (72 * width), rel=1e-12)
    small = _figure(width=1.5, height=1.2, xlabel="t", ylabel="u")
    scale = displayed_scale(small)
    w = small.get_tightbbox(small.canvas.get_renderer()).width + 0.2
    assert 300 * w < DISPLAY_WIDTH, "narrower than the column: shown at its own pixel width"
    assert scale == pytest.approx(300 / 72, rel=1e-12)


def test_a_wide_figure_shows_its_ticks_too_small():
    # 10 pt ticks in a ~12 in figure: 10 * 672 / (72 * 12.1) = 7.7 px < 9 px
    fig = _figure(width=12.0)
    problems = figure_problems(fig)
    assert any("shows at 7." in p and "below 9 px" in p for p in problems), problems
    with pytest.raises(ValueError, match=r"(?s)figure 'wide' breaks.*shows at 7\.\d px"):
        check_figure(fig, "'wide'")


def test_a_small_font_is_named():
    fig = _figure()
    fig.axes[0].text(1.0, -0.9, "a note", fontsize=5)
    assert 5 * displayed_scale(fig) < MIN_TEXT_PX, "5 pt at about 1.5 px/pt"
    problems = figure_problems(fig)
    assert any("'a note' shows at" in p for p in problems), problems


@pytest.mark.parametrize("label", ["u_n − u_20", "L^2 (m²)", r"\omega (rad/s)", "cost in $"])
def test_plain_text_that_looks_like_tex_is_refused(label):
    problems = figure_problems(_figure(ylabel=label))
    assert any("shows TeX as typed" in p and repr(label) in p for p in problems), problems


@pytest.mark.parametrize("label", ["$u_n - u_{20}$ (m)", "length L (m)", "L¹ᐟ² law",
                                   "cost in \\$ (USD)"])
def test_mathtext_and_unicode_pass(label):
    assert figure_problems(_figure(ylabel=label)) == []


def test_a_legend_over_the_curve_is_refused():
    fig = _figure()
    ax = fig.axes[0]
    ax.plot([0.0, 10.0], [0.0, 0.0], label="the axis line")
    ax.legend(loc="center")          # on the sine and the line through the middle
    problems = figure_problems(fig)
    assert any("is drawn across the legend" in p for p in problems), problems


def test_a_legend_in_an_empty_corner_passes():
    fig = _figure()
    ax = fig.axes[0]
    ax.set_ylim(-1.2, 4.0)           # the sine stays below 1: the upper part is empty
    ax.legend(loc="upper right")
    assert figure_problems(fig) == []


def test_place_clear_moves_a_label_off_the_curve():
    """Hand example: with y from -1.2 to 1.2 the sine's crest at x = π/2 is at 0.92 of the axes,
    where a label crosses it; at 0.6 of the axes (y = 0.24) the sine near π/2 is above 0.99, so
    the label is clear. place_clear takes the first clear position, and reports False when none
    is."""
    fig = _figure()
    ax = fig.axes[0]
    ax.set_ylim(-1.2, 1.2)
    text = ax.annotate("mark", (np.pi / 2, 0.92), xycoords=("data", "axes fraction"),
                       xytext=(0, 0), textcoords="offset points", ha="center", va="center",
                       fontsize=9)
    assert any("across the text 'mark'" in p for p in figure_problems(fig))
    assert place_clear(text, [(np.pi / 2, 0.92), (np.pi / 2, 0.6), (np.pi / 2, 0.3)])
    assert text.xy == (np.pi / 2, 0.6) and figure_problems(fig) == []
    assert not place_clear(text, [(np.pi / 2, 0.92)])


def test_markers_on_a_text_and_a_band_under_it_are_refused():
    fig = _figure()
    ax = fig.axes[0]
    ax.plot([5.0], [0.5], linestyle="none", marker="o", label="a marker")
    ax.text(5.0, 0.5, "here", ha="center", va="center")
    ax.fill_between([6.0, 9.0], [-0.2, -0.2], [0.2, 0.2], alpha=0.3)
    ax.text(7.5, 0.0, "inside the band", ha="center", va="center", fontsize=9)
    problems = figure_problems(fig)
    assert any("markers of the curve 'a marker' are drawn on the text 'here'" in p
               for p in problems), problems
    assert any("across the text 'inside the band'" in p for p in problems), problems


def test_a_panel_without_axis_labels_is_refused_unless_shared():
    with plt.rc_context(STYLE):
        fig = Figure(figsize=(6.0, 5.0), layout="constrained", dpi=figures.DPI)
        top, bottom = fig.subplots(2, sharex=True)
        for ax in (top, bottom):
            ax.plot([0, 1], [0, 1])
            ax.set_ylabel("u (m)")
        bottom.set_xlabel("t (s)")   # shared: labelled once, and top hides its tick labels
        assert figure_problems(fig) == []
        fig = Figure(figsize=(6.0, 5.0), layout="constrained", dpi=figures.DPI)
        top, bottom = fig.subplots(2)
        for ax in (top, bottom):
            ax.plot([0, 1], [0, 1])
        top.set_title("(a) first", loc="left")
        bottom.set_xlabel("t (s)")
        bottom.set_ylabel("u (m)")
    problems = figure_problems(fig)
    assert "the x axis of '(a) first' has no label" in problems
    assert "the y axis of '(a) first' has no label" in problems
    assert len(problems) == 2, problems


def test_a_figure_below_the_book_resolution_is_refused():
    fig = _figure()
    fig.set_dpi(100)
    assert any("drawn at 100 dpi" in p for p in figure_problems(fig))


class _Shell:
    """What install_figure_check needs of IPython: a display_formatter with format()."""

    class _Formatter:
        def format(self, obj, include=None, exclude=None):
            return ({"text/plain": repr(obj)}, {})

    def __init__(self):
        self.display_formatter = self._Formatter()


def test_the_installed_check_fails_the_display_of_a_bad_figure():
    shell = _Shell()
    assert install_figure_check(shell) and install_figure_check(shell), "idempotent"
    assert shell.display_formatter.format("a string")[0] == {"text/plain": "'a string'"}
    assert shell.display_formatter.format(_figure())[0]["text/plain"].startswith("<Figure")
    with pytest.raises(ValueError, match="shows TeX as typed"):
        shell.display_formatter.format(_figure(ylabel="u_n − u_20"))
    assert install_figure_check() is False, "outside IPython nothing is installed"


def test_glue_figure_checks_before_gluing(monkeypatch):
    glued = []
    monkeypatch.setattr("myst_nb.glue", lambda name, fig, display: glued.append((name, display)))
    with pytest.raises(ValueError, match="figure 'fig-bad'"):
        figures.glue_figure("fig-bad", _figure(ylabel="u_n"))
    assert glued == []
    figures.glue_figure("fig-good", _figure())
    assert glued == [("fig-good", False)]


def test_a_page_that_glues_a_bad_figure_fails_in_a_real_kernel():
    """What the book's execution and nbval do: a notebook run by nbclient. Importing
    appendage.figures installs the check; gluing a figure with a TeX-looking label then fails
    the cell, and a good figure glues as a PNG (a ``detached_figure`` on a page that has drawn
    nothing with pyplot: a bare matplotlib Figure there would glue as the text "<Figure ...>")."""
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    setup = ("from myst_nb import glue\n"
             "import appendage.figures\n"
             "def drawn(label):\n    fig = appendage.figures.detached_figure(4, 3)\n"
             "    ax = fig.subplots()\n"
             "    ax.plot([0, 1], [0, 1])\n    ax.set_xlabel('t (s)')\n"
             "    ax.set_ylabel(label)\n    return fig")
    cells = [setup, "glue('good', drawn('u (m)'), display=False)",
             "glue('bad', drawn('u_n (m)'), display=False)"]
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    with pytest.raises(nbclient.exceptions.CellExecutionError, match="shows TeX as typed"):
        nbclient.NotebookClient(nb, timeout=120, kernel_name="python3").execute()
    outputs = nb.cells[1].outputs
    assert [o["metadata"]["scrapbook"]["name"] for o in outputs] == ["good"], "it glued"
    assert "application/papermill.record/image/png" in outputs[0]["data"], "as an image"


def test_every_figure_the_pages_glue_is_an_image():
    """The committed pages: a figure glued without its PNG (a Figure the inline backend did not
    format) would show in the book as the text "<Figure size ...>"."""
    bare = []
    for page in sorted((ROOT / "book").glob("*.ipynb")):
        for cell in json.loads(page.read_text())["cells"]:
            for output in cell.get("outputs", []):
                data = output.get("data", {})
                text = "".join(data.get("application/papermill.record/text/plain", ""))
                if text.startswith("<Figure size") and not any(k.endswith("image/png")
                                                                for k in data):
                    bare.append((page.name, output["metadata"]["scrapbook"]["name"]))
    assert not bare, f"glued as text, not as an image: {bare}"

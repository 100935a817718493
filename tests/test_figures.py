"""The figures module and the command line that writes Figs. 2-5."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import appendage as ap
from appendage.__main__ import main
from appendage.comparison import compare, first_time_above
from appendage.figures import (
    DPI,
    above,
    below,
    dense_bins,
    differences_figure,
    figure_problems,
    moment,
    paper_figure,
    percent,
    save_figure,
    sci,
    zoom_figure,
)


@pytest.fixture(scope="module")
def tether_comparison():
    """The tether case on coarse grids: cheap, and every kind of solution is present. (Its
    asymptotic form fails the validity check: test_asymptotics.py.)"""
    with pytest.warns(ap.AsymptoticValidityWarning):
        return compare(ap.paper_case("tether"), n_dense=501, n_sampled=21, n_window=21)


@pytest.fixture(scope="module")
def square_comparison():
    """The square-linear case on coarse grids: its closed form is both 'Bessel' and 'asymptotic'."""
    return compare(ap.paper_case("square"), n_dense=2001, n_sampled=51, n_window=51)


def _texts_inside(fig):
    """Everything ``fig`` draws (titles, labels, ticks, legends) lies inside the figure: saved
    without bbox_inches="tight" (as the command line does), nothing is clipped."""
    fig.canvas.draw()
    drawn = fig.get_tightbbox(fig.canvas.get_renderer())
    width, height = fig.get_size_inches()
    assert drawn.x0 >= -0.01 and drawn.y0 >= -0.01, f"clipped at the left or bottom: {drawn}"
    assert drawn.x1 <= width + 0.01 and drawn.y1 <= height + 0.01, f"clipped: {drawn}"


def test_paper_figure_is_one_panel_as_the_paper_draws_it(tether_comparison):
    fig = paper_figure(tether_comparison)
    assert len(fig.axes) == 1, "the paper's figures have one panel"
    ax = fig.axes[0]
    assert ax.get_xlabel() == "time t (s)"
    assert ax.get_ylabel() == "midpoint deflection u(L/2, t) (m)"
    styles = {line.get_label(): line.get_linestyle() for line in ax.get_lines()}
    assert styles["numerical solution of the coupled Eq. 35 (n = 3)"] == "-", "numerical solid"
    assert styles["approximate solution, Eq. 43"] == "--", "approximate dashed"
    colours = {line.get_color() for line in ax.get_lines() if not line.get_label().startswith("_")}
    assert len(colours) == 2, "the two solutions have distinct colours"
    assert fig.dpi >= 200 and DPI >= 200


def test_titles_name_the_paper_figure_without_parameters_and_are_not_clipped(tether_comparison):
    fig = paper_figure(tether_comparison)
    title = fig.get_suptitle()
    assert "Fig. 5" in title and "regenerated" in title
    for parameter in ("550", "0.0083", "kg", "rad/s", "f(0)"):
        assert parameter not in title, f"parameters belong in the caption: {title}"
    _texts_inside(fig)
    assert paper_figure(tether_comparison, title=False).get_suptitle() == ""


def test_legends_sit_outside_the_data(tether_comparison):
    for fig in (paper_figure(tether_comparison),
                zoom_figure(tether_comparison, [(0.0, 1000.0), (4000.0, 5000.0)]),
                differences_figure(tether_comparison)):
        fig.canvas.draw()
        assert fig.legends, "a figure legend (outside the axes)"
        box = fig.legends[0].get_window_extent()
        for ax in fig.axes:
            if ax.get_label() == "<colorbar>":
                continue
            assert not box.overlaps(ax.get_window_extent()), "the legend overlaps the data"
        _texts_inside(fig)


def test_zoom_figure_draws_the_exact_bessel_form_as_markers(tether_comparison):
    fig = zoom_figure(tether_comparison, [(0.0, 1000.0), (4000.0, 5000.0)])
    assert len(fig.axes) == 2
    for ax in fig.axes:
        bessel = [line for line in ax.get_lines() if "Bessel" in line.get_label()]
        assert len(bessel) == 1 and bessel[0].get_linestyle() == "None"
        assert bessel[0].get_marker() == "o"


def test_differences_never_fall_to_the_axis_floor(tether_comparison):
    fig = differences_figure(tether_comparison, floor=1e-4)
    ax = fig.axes[0]
    assert ax.get_yscale() == "log" and ax.get_ylim()[0] == pytest.approx(1e-4)
    lines = [line for line in ax.get_lines() if line.get_label().startswith(("approx", "exact"))]
    assert len(lines) == 3
    for line in lines:
        y = np.asarray(line.get_ydata(), float)
        assert np.all(np.isnan(y) | (y >= 1e-4)), "nothing is drawn along the floor"


def test_a_zero_or_repeated_difference_is_not_drawn(square_comparison):
    c = square_comparison
    errors = c.errors()
    assert not errors["asymptotic - Bessel"].any(), "Eq. 31 is both forms"
    assert np.array_equal(errors["Bessel - numerical"], errors["asymptotic - numerical"])
    ax = differences_figure(c).axes[0]
    drawn = [line for line in ax.get_lines() if line.get_label().startswith(("approx", "exact"))]
    assert len(drawn) == 1, "one curve: the other two are zero or the same"
    zoom = zoom_figure(c, [(0.0, 1.0)])
    assert not [line for line in zoom.axes[0].get_lines() if "Bessel" in line.get_label()]


def test_dense_bins_marks_fast_swings_but_not_small_ripples():
    t = np.linspace(0.0, 100.0, 200_001)
    fast = np.where(t < 30, np.sin(2 * np.pi * 5 * t), np.sin(2 * np.pi * t / 40))
    ripple = 0.02 * np.sin(2 * np.pi * 5 * t)
    edges, dense, low, high = dense_bins(t, fast + ripple, bins=500)
    centre = (edges[:-1] + edges[1:]) / 2
    assert dense[centre < 29].all(), "a fast full-height oscillation is too dense to draw"
    assert not dense[centre > 31].any(), "a slow curve with a small fast ripple is drawable"
    assert np.all(low <= high)


def test_save_figure_writes_png_svg_pdf_at_the_book_resolution(tether_comparison, tmp_path):
    fig = paper_figure(tether_comparison)
    paths = save_figure(fig, tmp_path / "fig5")
    assert [p.suffix for p in paths] == [".png", ".svg", ".pdf"]
    png = paths[0].read_bytes()
    width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    assert (width, height) == (round(7.0 * DPI), round(3.6 * DPI))
    svg = paths[1].read_text()
    assert "<dc:date>" not in svg, "no creation date in the SVG: reproducible output"


def test_numbers_are_formatted_for_people():
    assert sci(1.8e-11) == "1.8 × 10⁻¹¹"
    assert sci(2.5e3, 2) == "2.50 × 10³"
    assert sci(-4e-5) == "−4.0 × 10⁻⁵"
    assert sci(0.0) == "0"
    assert percent(0.03541) == "3.5 %" and percent(-0.25, 0) == "−25 %"


def test_bounds_state_the_bound_and_refuse_a_value_beyond_it():
    # what a page prints for a round-off-level or adaptive quantity depends on the bound
    # alone, never on the value's digits
    assert below(4.3e-12, 1e-10) == below(1.1e-12, 1e-10) == "< 1e-10"
    assert below(3e-12, 1e-11, prose=True) == "less than 10⁻¹¹"
    assert below(2e-9, 3e-8, unit="m") == "< 3e-8 m"
    assert below(186, 250) == "< 250" and above(28547, 20_000, prose=True) == "more than 20,000"
    assert above(362, 300) == "> 300" and below(1.32, 1.5, prose=True) == "less than 1.5"
    for bad in (lambda: below(1e-10, 1e-10), lambda: below(float("nan"), 1.0),
                lambda: above(299, 300)):
        with pytest.raises(AssertionError, match="bound"):
            bad()


def test_command_line_rejects_a_directory_it_cannot_create(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["figures", "--out", "/proc/appendage-figures"])  # not even root can mkdir in /proc
    assert exit_.value.code == 2
    assert "cannot create the output directory" in capsys.readouterr().err


def test_command_line_rejects_a_path_that_is_a_file(tmp_path, capsys):
    target = tmp_path / "a-file"
    target.write_text("")
    with pytest.raises(SystemExit) as exit_:
        main(["figures", "--out", str(target / "figs")])
    assert exit_.value.code == 2
    assert "cannot create the output directory" in capsys.readouterr().err


def test_first_time_above_finds_the_first_crossing_or_none():
    t = [0.0, 1.0, 2.0, 3.0]
    assert first_time_above(t, [0.0, 0.5, 2.0, 0.1], 1.0) == 2.0
    assert first_time_above(t, [0.0, 0.5, 1.0, 0.1], 1.0) is None, "equal is not above"


def test_the_figures_command_writes_every_format(tmp_path, capsys):
    """python -m appendage figures: Figs. 2-5, each as PNG, SVG and PDF, one path a line; the
    validity warnings of the asymptotic forms as one stderr line each, for Figs. 3 and 5 only
    (reference: the case pages, where the exponential case's mode 3 and the tether's modes 1-3
    fall below the argument at which the large-argument form errs by 10 %)."""
    from appendage.__main__ import main

    assert main(["figures", "--out", str(tmp_path)]) == 0
    captured = capsys.readouterr()
    written = captured.out.split()
    expected = [str(tmp_path / f"fig{k}.{s}") for k in (2, 3, 4, 5) for s in ("png", "svg", "pdf")]
    assert written == expected
    notes = captured.err.splitlines()
    assert [line.split(":")[2].strip() for line in notes] == ["Fig. 3", "Fig. 5"], notes
    assert "mode 3" in notes[0] and "mode 1" not in notes[0] and "mode 1" in notes[1]
    assert all((tmp_path / p).stat().st_size > 10_000 for p in written)


def test_a_moment_names_the_time_and_the_length_there():
    # the uniform law: L(243 s) = 2 + 0.25 x 243 = 62.75 m, printed to the metre
    schedule = ap.paper_case("uniform").schedule
    assert moment(243.0, schedule) == "243 s (L = 63 m)"
    assert moment(53.25, digits=1) == "53.2 s" and moment(None, schedule) == "never"


def test_the_book_figures_need_no_closing():
    """series_figure, validity_figure and case_figure return figures pyplot no longer manages:
    a notebook shows them only where they are glued, and nothing is left open."""
    import matplotlib.pyplot as plt

    from appendage.figures import series_figure, validity_figure
    from appendage.studies.validity import mode_ranges

    before = plt.get_fignums()
    series = series_figure({"DOP853": ([1, 2, 4], [400, 900, 4000]),
                            "magnus": ([1, 2, 4], [300, 500, 550])},
                           "number of modes n", "evaluations of (K, G)", xticks=[1, 2, 4])
    marked = {"tether": mode_ranges(ap.paper_case("tether"), samples=21)}
    validity = validity_figure(marked)
    assert plt.get_fignums() == before
    ax = series.axes[0]
    assert [line.get_label() for line in ax.get_lines()] == ["DOP853", "magnus"]
    assert ax.get_yscale() == "log" and list(ax.get_xticks()) == [1, 2, 4]
    assert series.get_size_inches().tolist() == [6.4, 3.6] and series.dpi == DPI
    segments = [line for line in validity.axes[0].get_lines() if len(line.get_xdata()) == 2]
    assert len(segments) == 3, "one segment per mode"
    assert [tuple(line.get_xdata()) for line in segments] == [(m.z_min, m.z_max)
                                                               for m in marked["tether"]]
    _texts_inside(series)
    _texts_inside(validity)


def test_case_figure_needs_no_closing(square_comparison):
    import matplotlib.pyplot as plt

    from appendage.figures import case_figure

    before = plt.get_fignums()
    fig = case_figure(square_comparison)
    assert plt.get_fignums() == before and len(fig.axes) >= 2



FAST_CASE = {"beam": {"EI": 5e4, "m": 0.5},
             "deployment": {"law": "uniform", "L0": 0.5, "L_end": 3.0, "duration": 20.0},
             "initial": {"deflection": 0.01}}
"""A fast case (issue 15): mode 1 starts at 707.8 Hz and makes about 4000 periods in 20 s."""


@pytest.fixture(scope="module")
def fast_figure(tmp_path_factory):
    """The figure ``python -m appendage simulate`` writes for FAST_CASE, as report.write draws
    it (its save_figure replaced by one that keeps the figure), and the files it wrote."""
    from appendage import figures
    from appendage.casefile import case_from_mapping
    from appendage.report import simulate, write

    case, _ = case_from_mapping(FAST_CASE)
    kept = []
    save = figures.save_figure
    figures.save_figure = lambda fig, stem, formats: kept.append(fig) or []
    try:
        write(simulate(case, points=2001), tmp_path_factory.mktemp("fast"), "fast", ("png",))
    finally:
        figures.save_figure = save
    (fig,) = kept
    return fig


def _panel(fig, title):
    return next(ax for ax in fig.axes if ax.get_title(loc="left").startswith(title))


def test_the_fast_case_figure_names_the_case_and_zooms_into_its_first_and_last_periods(
        fast_figure):
    """Reference: mode 1 of the clamped beam, ω = λ₁² √(EI / (m L⁴)) with λ₁ = 1.8751040687
    (Eq. 6c): 707.83 Hz at L = 0.5 m and 19.662 Hz at L = 3 m; the zooms span 3 periods."""
    fig = fast_figure
    assert "EI = 50000 N m²" in fig.get_suptitle() and "0.5 m to 3 m in 20 s" in \
        fig.get_suptitle().replace("\n", " ")
    titles = [ax.get_title(loc="left") for ax in fig.axes]
    assert titles == ["(a) deflection", "(b) first periods", "(c) last periods",
                      "(d) differences"]
    hertz = [1.8751040687**2 * np.sqrt(5e4 / (0.5 * L**4)) / (2 * np.pi) for L in (0.5, 3.0)]
    assert _panel(fig, "(b)").get_xlim() == pytest.approx((0.0, 3 / hertz[0]), rel=1e-6)
    assert _panel(fig, "(c)").get_xlim() == pytest.approx((20.0 - 3 / hertz[1], 20.0),
                                                           rel=1e-6)
    assert figure_problems(fig) == []
    _texts_inside(fig)


def test_the_fast_case_figure_has_no_empty_panel_and_no_aliased_markers(fast_figure):
    """Every panel draws data (the differences below 0.01 % too: the axis reaches below them);
    the Bessel markers fall 8 to 16 a period of the zoomed oscillation and are left out of the
    whole run's panel, whose sampled times (0.2 s apart) fall less than one a period (at most
    0.051 s, at 19.66 Hz)."""
    fig = fast_figure
    for ax in fig.axes:
        data = [line for line in ax.get_lines() if not line.get_label().startswith("_")]
        low, high = ax.get_xlim()
        bottom, top = ax.get_ylim()
        shown = [np.count_nonzero((np.asarray(line.get_xdata()) >= low)
                                  & (np.asarray(line.get_ydata(), float) >= bottom)
                                  & (np.asarray(line.get_ydata(), float) <= top))
                 for line in data]
        assert max(shown, default=0) >= 2, f"{ax.get_title(loc='left')} draws no data"
    whole = _panel(fig, "(a)")
    assert not [line for line in whole.get_lines() if "Bessel" in line.get_label()]
    for title in ("(b)", "(c)"):
        (bessel,) = [line for line in _panel(fig, title).get_lines()
                     if "Bessel" in line.get_label()]
        assert bessel.get_marker() == "o" and bessel.get_linestyle() == "None"
        assert 8 * 3 <= len(bessel.get_xdata()) <= 16 * 3 + 1, "8 to 16 a period, 3 periods"
    assert "Bessel" in " ".join(t.get_text() for t in whole.get_legend().get_texts())


def test_the_shared_figures_pass_the_figure_rules(tether_comparison, square_comparison):
    from appendage.figures import case_figure, series_figure, solution_figure, validity_figure
    from appendage.studies.validity import mode_ranges

    c = tether_comparison
    for fig in (paper_figure(c), zoom_figure(c, [(0.0, 1000.0), (4000.0, 5000.0)]),
                differences_figure(c), case_figure(c), case_figure(square_comparison),
                solution_figure(c.case, c.numerical),
                series_figure({"a": ([1, 2, 4], [1, 3, 9]), "b": ([1, 2, 4], [2, 5, 6])},
                              "modes n", "evaluations"),
                validity_figure({"tether": mode_ranges(ap.paper_case("tether"), samples=21)})):
        assert figure_problems(fig) == [], fig

"""The figures module and the command line that writes Figs. 2-5."""

import matplotlib
import pytest

matplotlib.use("Agg")

import appendage as ap
from appendage.__main__ import main
from appendage.comparison import compare, first_time_above
from appendage.figures import PAPER_FIGURE, paper_figure


@pytest.fixture(scope="module")
def tether_comparison():
    """The tether case on coarse grids: cheap, and every kind of solution is present."""
    return compare(ap.paper_case("tether"), n_dense=501, n_sampled=21, n_window=21)


def test_paper_figure_names_the_paper_figure_and_labels_units(tether_comparison):
    fig = paper_figure(tether_comparison)
    title = fig._suptitle.get_text()
    assert "Fig. 5" in title
    for value in ("m_s = 550 kg", "ρ = 0.0083 kg/m", "Ω = 0.00116 rad/s", "20000 m",
                  "-0.00035", "for 5000 s", "n = 3", "f(0) = (50, 10, 2)"):
        assert value in title, f"the title should state {value}: {title}"
    for ax in fig.axes:
        assert ax.get_xlabel() == "time t (s)"
        assert ax.get_ylabel().endswith("(m)")
        assert ax.get_legend() is not None
    whole = fig.axes[0]
    styles = {line.get_label(): line.get_linestyle() for line in whole.get_lines()}
    assert styles["numerical, coupled Eq. 35 (n = 3)"] == "-", "numerical solid, as in the paper"
    assert styles["asymptotic, Eq. 42"] == "--", "analytical dashed, as in the paper"


def test_errors_are_differences_of_the_solutions(tether_comparison):
    c = tether_comparison
    errors = c.errors()
    t = c.t_sampled
    expected = abs(c.on(c.asymptotic, t) - c.on(c.numerical, t))
    assert (errors["asymptotic - numerical"] == expected).all()
    assert errors["asymptotic - Bessel"][0] < 1e-12 * c.peak, "both fitted to the same f(0)"


def test_on_rejects_times_off_the_grid(tether_comparison):
    with pytest.raises(ValueError, match="grid"):
        tether_comparison.on(tether_comparison.bessel, [1.2345])


def test_every_paper_case_has_a_figure_number():
    assert sorted(PAPER_FIGURE) == sorted(ap.CASE_NAMES)
    assert sorted(PAPER_FIGURE.values()) == [2, 3, 4, 5]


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

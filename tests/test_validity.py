"""appendage.studies.validity ("Your own appendage"): the modes' Bessel arguments against Eq. 15
written out here, the design group Π against its formulas evaluated by hand, the rule against the
closed forms' own smallest arguments on cases beyond the paper's, and the design limits against
the error of the large-argument form itself."""

import numpy as np
import pytest

import appendage as ap
from appendage.studies import validity

EXAMPLE = ap.Case(ap.Beam(500.0, 0.5), ap.Uniform(2.0, 28.0 / 300.0), [0.07, 0.0, 0.0],
                  [0.0016, 0.0, 0.0], 300.0)
"""The worked example of the own page: 2 m to 30 m in 300 s."""

OTHERS = {
    "beam uniform retraction": ap.Case(ap.Beam(3798.0, 0.599), ap.Uniform(150.0, -0.25),
                                       [0.2, 0.03], [0.0, 0.0], 500.0),
    "beam exponential retraction": ap.Case(ap.Beam(50.0, 0.2), ap.Exponential(40.0, -0.01),
                                           [0.2, 0.03, 0.01, 0.0], [0.0] * 4, 200.0),
    "tether deployment": ap.Case(ap.Tether(550.0, 8.3e-3, 1.16e-3), ap.Exponential(3475.5, 3.5e-4),
                                 [50.0, 10.0], [0.0, 0.0], 5000.0),
}


def test_mode_ranges_of_the_uniform_beam():
    """Eq. 15: z_i = β_i / L, β_i = λ_i² (EI/m)^(1/2) / V, largest at L = 2 m, smallest at 30 m;
    ν_i = (1 + 4 B_ii)^(1/2) / 2."""
    beta = ap.cantilever_roots(3) ** 2 * np.sqrt(500.0 / 0.5) / (28.0 / 300.0)
    _, B = ap.beam_matrices(3)
    for mode, b, nu in zip(validity.mode_ranges(EXAMPLE), beta, np.sqrt(1 + 4 * np.diag(B)) / 2,
                           strict=True):
        assert (mode.z_max, mode.z_min) == pytest.approx((b / 2.0, b / 30.0), rel=1e-12)
        assert mode.nu == pytest.approx(nu, rel=1e-12)


def test_design_group_by_hand():
    """Π of the module docstring with the numbers typed in: the worked example
    (28/300 m/s × 30 m / √1000), Table 2's exponential beam (2 × 7.29e-3 × L(592)² / √(3798/0.599))
    and tether (3.5e-4 × √(8.3e-3 × 20,000 / 1650) / 1.16e-3)."""
    assert validity.design_group(EXAMPLE) == pytest.approx(28 / 300 * 30 / np.sqrt(1000), 1e-12)
    L_end = 2.0 * np.exp(7.29e-3 * 592.0)
    assert validity.design_group(ap.paper_case("exponential")) == pytest.approx(
        2 * 7.29e-3 * L_end**2 / np.sqrt(3798.0 / 0.599), rel=1e-12)
    assert validity.design_group(ap.paper_case("tether")) == pytest.approx(
        3.5e-4 * np.sqrt(8.3e-3 * 20_000 / 1650) / 1.16e-3, rel=1e-12)


@pytest.mark.parametrize("case", [ap.paper_case("uniform"), ap.paper_case("exponential"),
                                  ap.paper_case("tether"), EXAMPLE, *OTHERS.values()],
                         ids=["uniform", "exponential", "tether", "example", *OTHERS])
def test_the_rule_gives_the_smallest_arguments(case):
    """s_i / Π is the smallest Bessel argument of each mode (``bessel_arguments``), to
    round-off, whichever way the length moves."""
    assert validity.rule_deviation(case) < 1e-12


def test_design_limits_are_where_the_error_reaches_the_tolerance():
    """At Π = the limit of mode i for a tolerance, its smallest argument s_i / Π is where
    ε(ν_i, z) equals that tolerance."""
    case = ap.paper_case("exponential")
    tolerances = (0.01, 0.05, 0.10)
    limits = validity.design_limits(case, tolerances)
    nu, _ = ap.bessel_arguments(case, [0.0])
    s = validity.mode_numbers(case)
    assert limits.shape == (3, 3)
    for i in range(3):
        for j, tolerance in enumerate(tolerances):
            error = ap.large_argument_error(nu[i], s[i] / limits[i, j])
            assert error == pytest.approx(tolerance, rel=1e-6)


def test_mode_range_error_and_threshold():
    mode = validity.mode_ranges(ap.paper_case("tether"))[0]
    assert mode.error == pytest.approx(float(ap.large_argument_error(mode.nu, mode.z_min)))
    assert ap.large_argument_error(mode.nu, mode.threshold) == pytest.approx(0.10, rel=1e-6)


def test_tables():
    marked = {"example": validity.mode_ranges(EXAMPLE)}
    lines = validity.validity_table(marked).data.splitlines()
    assert len(lines) == 2 + 3
    assert lines[2] == "| example | 1 | 0.869 | 39.7 | 595.6 | 0.6 % | 2.39 |"
    design = validity.design_table({"uniform": ap.paper_case("uniform")}).data.splitlines()
    assert design[0] == ("| law | mode | Π ≤ (1 %) | Π ≤ (5 %) | Π ≤ (10 %) "
                         "| Π of the paper's case |")
    assert design[2].startswith("| uniform beam | 1 |") and design[3].startswith("|  | 2 |")


def test_no_rule_without_a_bessel_form():
    with pytest.raises(ValueError, match="Eq. 31"):
        validity.design_group(ap.paper_case("square"))

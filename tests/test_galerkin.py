"""appendage.studies.galerkin against independent references: exact integrals of polynomials and
trigonometric products, the Hilbert matrix, the string shapes in closed form, deliberately wrong
matrices (the checks must fail on them), and the coupling ratios in the closed form of the uniform
extension, |B_ij| (L/β_i)² and 2|A_ij| L/β_i with β_i the Bessel scale of Eq. 15."""

import math

import numpy as np
import pytest

import appendage as ap
from appendage.studies import galerkin
from appendage.tolerances import roundoff

ROOTS = [1.8751040687119611, 4.6940911329741745, 7.8547574382376126]  # Eq. 6c, textbook values


@pytest.mark.parametrize(("panels", "nodes"), [(1, 40), (3, 40), (10, 30)])
def test_the_rule_is_exact_for_polynomials(panels, nodes):
    """Reference: ∫_0^1 ξ^k dξ = 1/(k + 1), exact for k ≤ 2 nodes - 1 on each panel, up to the
    round-off of k products at each node summed over the nodes (a node's rounding moves ξ^k by
    k eps relative)."""
    x, w = galerkin.gauss_rule(panels, nodes)
    assert x.shape == w.shape == (panels * nodes,) and np.all((x > 0) & (x < 1))
    for k in (0, 1, 7, 2 * nodes - 1):
        assert abs(np.sum(w * x**k) * (k + 1) - 1) < roundoff(1.0, (k + 1) * len(x))


def test_the_rule_integrates_oscillating_products():
    """Reference: ∫_0^1 2 sin²(50πξ) dξ = 1 and ∫_0^1 2 sin(49πξ) sin(50πξ) dξ = 0 (the products
    of the 50th string shapes), to round-off on 20 panels of 40 nodes."""
    x, w = galerkin.gauss_rule(20)
    assert abs(np.sum(w * 2 * np.sin(50 * np.pi * x) ** 2) - 1) < 1e-14
    assert abs(np.sum(w * 2 * np.sin(49 * np.pi * x) * np.sin(50 * np.pi * x))) < 1e-14


def test_bad_rules_are_refused():
    with pytest.raises(ValueError, match="panels"):
        galerkin.gauss_rule(0)
    with pytest.raises(ValueError, match="nodes"):
        galerkin.gauss_rule(2, 2.5)


def test_shape_rows_of_the_string():
    """Reference: φ_i = √2 sin(iπξ) (Eq. 34b) and φ_i'' = -√2 (iπ)² sin(iπξ), written out."""
    xi = np.linspace(0.0, 1.0, 9)
    i = np.arange(1, 5)[:, None]
    rows = galerkin.shape_rows(4, xi, shape=ap.string_shape)
    assert np.allclose(rows, math.sqrt(2) * np.sin(i * np.pi * xi), rtol=0, atol=1e-15)
    second = galerkin.shape_rows(4, xi, 2, shape=ap.string_shape)
    assert np.allclose(second, -math.sqrt(2) * (i * np.pi) ** 2 * np.sin(i * np.pi * xi), rtol=0,
                       atol=1e-12)
    assert galerkin.shape_rows(3, np.array([1.0]))[:, 0] == pytest.approx([2.0, -2.0, 2.0])


def test_inner_products_and_their_terms():
    """Reference: <ξ^i, ξ^j> on [0, 1] is the Hilbert matrix 1/(i + j + 1); for left = (1, -1),
    right = (1, 1) with weights 1/2 the product cancels to 0 but its terms have size 1."""
    x, w = galerkin.gauss_rule(2, 10)
    powers = np.array([x**k for k in range(4)])
    hilbert = 1.0 / (np.arange(4)[:, None] + np.arange(4)[None, :] + 1)
    assert np.allclose(galerkin.inner(powers, powers, w), hilbert, rtol=1e-14, atol=0)
    left, right, half = np.array([[1.0, -1.0]]), np.array([[1.0, 1.0]]), np.array([0.5, 0.5])
    assert galerkin.inner(left, right, half)[0, 0] == 0.0
    assert galerkin.term_size(left, right, half) == 1.0


def test_the_package_matrices_pass_every_check():
    """Reference: the projections before integration by parts, by the independent composite rule;
    every difference is below its round-off bound, for a beam and a tether of 12 modes."""
    checks = galerkin.beam_checks(n=12) | galerkin.tether_checks(n=12)
    failed = {name: check for name, check in checks.items() if not check.holds}
    assert not failed
    assert {"A", "B_relative", "G", "A_skew", "tips", "tether", "tether_skew"} <= set(checks)


@pytest.mark.parametrize(("wrong", "caught"), [
    (lambda A, B: (A.T, B), {"A", "B_antisymmetric", "G"}),          # the index order of Eq. 8a
    (lambda A, B: (A, B.T), {"B", "B_relative", "B_antisymmetric"}),
    (lambda A, B: (A, B + 1e-6 * np.abs(B).max() * np.eye(len(B))), {"B_relative"}),
    (lambda A, B: (A + 1e-9 * np.eye(len(A)), B), {"A", "A_diagonal"}),
])
def test_wrong_beam_matrices_are_caught(wrong, caught):
    """A transposed matrix (the classic slip) or an error of 1e-9 of the largest entry fails the
    checks that concern it."""
    checks = galerkin.beam_checks(n=8, matrices=lambda n: wrong(*ap.beam_matrices(n)))
    assert caught <= {name for name, check in checks.items() if not check.holds}


def test_wrong_tether_matrices_are_caught():
    """The tether's A transposed, or A_ii off by 1e-9, fails its checks."""
    def transposed(n):
        A, B = ap.tether_matrices(n)
        return A.T, B

    def shifted(n):
        A, B = ap.tether_matrices(n)
        return A + 1e-9 * np.eye(n), B

    assert not galerkin.tether_checks(n=8, matrices=transposed)["tether"].holds
    assert not galerkin.tether_checks(n=8, matrices=shifted)["tether_A_diagonal"].holds


def test_check_holds_below_its_bound():
    assert galerkin.Check(1e-13, 1e-12).holds and not galerkin.Check(1e-12, 1e-12).holds


def test_coupling_size_in_closed_form():
    """Reference: for the uniform extension (Eq. 9), (L̇/L)² |B_ij| / Λ_ii = |B_ij| (L/β_i)² and
    2 |L̇/L| |A_ij| / ω_i = 2 |A_ij| L / β_i with β_i = (EI λ_i⁴ / (m V²))^(1/2) (Eq. 15), from the
    textbook roots; the diagonal (L̇/L)² B_ii / Λ_ii = B_ii (L/β_i)²."""
    case = ap.paper_case("uniform")
    A, B = ap.beam_matrices(3)
    beta = np.sqrt(3798.0 * np.array(ROOTS) ** 4 / (0.599 * 0.25**2))
    off = ~np.eye(3, dtype=bool)
    for t in (0.0, 296.0, 592.0):
        size = galerkin.coupling_size(case, t)
        L = 2.0 + 0.25 * t
        assert size.length == L and abs(size.rate - 0.25 / L) < 1e-15
        assert abs(size.stiffness_coupling / (np.abs(B) * (L / beta[:, None]) ** 2)[off].max()
                   - 1) < 1e-12
        assert abs(size.gyroscopic / (2 * np.abs(A) * L / beta[:, None])[off].max() - 1) < 1e-12
        assert np.allclose(size.diagonal, np.diag(B) * (L / beta) ** 2, rtol=1e-12, atol=0)
    with pytest.raises(ValueError, match="t must lie"):
        galerkin.coupling_size(case, 600.0)
    with pytest.raises(ValueError, match="case"):
        galerkin.coupling_size("uniform", 0.0)

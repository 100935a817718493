"""Galerkin matrices of Eqs. 8a, 8b (beam) and 36a, 36b (tether) against independent references."""

import mpmath
import numpy as np
import pytest

import appendage as ap
from conftest import quad

# (n, i, j), 1-based: diagonal and off-diagonal entries, both orders of a pair.
ENTRIES = [(8, 1, 1), (8, 8, 8), (8, 1, 8), (8, 8, 1), (8, 8, 3), (8, 3, 8), (4, 2, 3), (2, 2, 1)]


def beam_entry(phi, i, j):
    """(A_ij, B_ij) of Eqs. 8a, 8b by quadrature of the shapes ``phi``."""
    delta = 1 if i == j else 0
    a = quad(lambda x: (1 - x) * phi(i, x) * phi(j, x, 1)) - mpmath.mpf(delta) / 2
    b = a + quad(lambda x: (1 - x) ** 2 * phi(i, x, 1) * phi(j, x, 1)) - mpmath.mpf(delta) / 4
    return a, b


def tether_entry(phi, i, j):
    """(A_ij, B_ij) of Eqs. 36a, 36b by quadrature of the shapes ``phi``."""
    a = quad(lambda x: (1 - x) * phi(i, x) * phi(j, x, 1))
    return a, 2 * a - quad(lambda x: (1 - x) ** 2 * phi(i, x) * phi(j, x, 2))


@pytest.mark.parametrize(("n", "i", "j"), ENTRIES)
def test_beam_entries_match_mpmath_quad(n, i, j, mp_cantilever):
    """Reference: mpmath.quad at 30 digits of Eqs. 8a, 8b with the textbook cosh/sinh shapes of
    Eq. 6a (σ of Eq. 6b, roots by mpmath.findroot); error ≤ 1e-12 of the largest entry."""
    A, B = ap.beam_matrices(n)
    with mpmath.workdps(30):
        a, b = beam_entry(mp_cantilever, i, j)
    assert abs(A[i - 1, j - 1] - float(a)) <= 1e-12 * np.abs(A).max()
    assert abs(B[i - 1, j - 1] - float(b)) <= 1e-12 * np.abs(B).max()


@pytest.mark.parametrize(("n", "i", "j"), ENTRIES)
def test_tether_entries_match_mpmath_quad(n, i, j, mp_string):
    """Reference: mpmath.quad at 30 digits of Eqs. 36a, 36b with φ_i = √2 sin(iπξ) in mpmath;
    error ≤ 1e-12 of the largest entry."""
    A, B = ap.tether_matrices(n)
    with mpmath.workdps(30):
        a, b = tether_entry(mp_string, i, j)
    assert abs(A[i - 1, j - 1] - float(a)) <= 1e-12 * np.abs(A).max()
    assert abs(B[i - 1, j - 1] - float(b)) <= 1e-12 * np.abs(B).max()


def test_beam_symmetries():
    """Reference: integration by parts. A_ij + A_ji = ∫(1-ξ)(φ̂_iφ̂_j)' dξ - δ_ij
    = [(1-ξ)φ̂_iφ̂_j]_0^1 + ∫φ̂_iφ̂_j dξ - δ_ij = 0 (φ̂_i(0) = 0, orthonormality): A is skew with a
    zero diagonal; B - A = ∫(1-ξ)²φ̂_i'φ̂_j' dξ - δ_ij/4 is symmetric."""
    A, B = ap.beam_matrices(50)
    scale = np.abs(A).max()
    np.testing.assert_allclose(A + A.T, 0, atol=1e-12 * scale)
    np.testing.assert_allclose(np.diag(A), 0, atol=1e-12 * scale)
    np.testing.assert_allclose(B - A, (B - A).T, atol=1e-12 * np.abs(B).max())


def test_tether_closed_form_diagonals():
    """Reference: closed forms for φ_i = √2 sin(iπξ).

    A_ii = ∫(1-ξ)φ_iφ_i' dξ = ½∫(1-ξ)(φ_i²)' dξ = ½[(1-ξ)φ_i²]_0^1 + ½∫φ_i² dξ = ½, since
    φ_i(0) = 0 and ∫φ_i² = 1. Likewise A_ij + A_ji = ∫φ_iφ_j dξ = δ_ij, so A - I/2 is skew.
    With φ_i'' = -i²π²φ_i and u = 1 - ξ, ∫(1-ξ)²φ_iφ_i'' dξ = -i²π² ∫u²(1 - cos 2iπu) du
    = -i²π² (1/3 - 2/(2iπ)²) = -i²π²/3 + 1/2, so B_ii = 2A_ii - (-i²π²/3 + 1/2) = 1/2 + i²π²/3.

    These hold exactly; the quadrature leaves round-off of its integrands, which are of size
    i π (about 7e-15 × max|A| measured for A_ii, 3e-14 relative for B_ii).
    """
    A, B = ap.tether_matrices(50)
    modes = np.arange(1, 51)
    scale = np.abs(A).max()
    np.testing.assert_allclose(np.diag(A), 0.5, rtol=0, atol=3e-14 * scale)
    skew = A - np.eye(50) / 2
    np.testing.assert_allclose(skew + skew.T, 0, atol=1e-12 * scale)
    np.testing.assert_allclose(np.diag(B), 0.5 + modes**2 * np.pi**2 / 3, rtol=1e-13, atol=0)


@pytest.mark.parametrize("matrices", [ap.beam_matrices, ap.tether_matrices])
def test_leading_block(matrices):
    """Reference: the Galerkin entries do not depend on n, so n = 3 is the leading block of
    n = 50."""
    for small, large in zip(matrices(3), matrices(50), strict=True):
        np.testing.assert_allclose(small, large[:3, :3], rtol=0, atol=1e-14 * np.abs(large).max())

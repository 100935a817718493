"""Shape functions and cantilever roots (Eqs. 6a-6c, 34b) against independent references."""

import mpmath
import numpy as np
import pytest

import appendage as ap

MODES = range(1, 51)


def gauss_600():
    """Gauss-Legendre nodes and weights on [0, 1], 600 nodes (matrices.py uses 400)."""
    x, w = np.polynomial.legendre.leggauss(600)
    return (x + 1) / 2, w / 2


def test_roots_match_mpmath_findroot(mp_root):
    """Reference: mpmath.findroot of 1 + cosh(x) cos(x) = 0 from (i - 1/2)π, ≥ 40 digits."""
    lam = ap.cantilever_roots(50)
    reference = np.array([float(mp_root(i)) for i in MODES])
    np.testing.assert_allclose(lam, reference, rtol=1e-13, atol=0)
    assert np.all(np.diff(lam) > 0)


def test_first_root_published_value():
    """Reference: λ_1 = 1.8751040687119611664 (Blevins, Formulas for Natural Frequency and Mode
    Shape, table 8-1)."""
    assert abs(ap.cantilever_roots(1)[0] - 1.8751040687119611664) < 1e-14


def test_cantilever_orthonormal():
    """Reference: ∫φ̂_iφ̂_j dξ = δ_ij by 600-node Gauss-Legendre (independent of the package's
    400-node rule)."""
    xi, w = gauss_600()
    phi = np.array([ap.cantilever_shape(i, xi) for i in MODES])
    gram = (phi * w) @ phi.T
    np.testing.assert_allclose(gram, np.eye(50), rtol=0, atol=1e-11)


def test_cantilever_tip_value():
    """Reference: |φ̂_i(1)| = 2 for the orthonormal cantilever modes."""
    tip = np.array([ap.cantilever_shape(i, 1.0) for i in MODES])
    np.testing.assert_allclose(np.abs(tip), 2.0, rtol=0, atol=1e-11)


def test_cantilever_boundary_conditions():
    """Reference: clamped root φ̂(0) = φ̂'(0) = 0, free tip φ̂''(1) = φ̂'''(1) = 0 (each derivative
    scaled by λ_i^k)."""
    lam = ap.cantilever_roots(50)
    for i, lam_i in zip(MODES, lam, strict=True):
        for xi, k in ((0.0, 0), (0.0, 1), (1.0, 2), (1.0, 3)):
            assert abs(ap.cantilever_shape(i, xi, k)) / lam_i**k < 1e-11, (i, xi, k)


def test_cantilever_fourth_derivative():
    """Reference: the beam equation of the cantilever mode, φ̂'''' = λ⁴ φ̂."""
    xi = np.linspace(0, 1, 101)
    lam = ap.cantilever_roots(50)
    for i, lam_i in zip(MODES, lam, strict=True):
        fourth = ap.cantilever_shape(i, xi, 4) / lam_i**4
        np.testing.assert_allclose(fourth, ap.cantilever_shape(i, xi), rtol=0, atol=1e-11)


@pytest.mark.parametrize("i", [1, 2, 5, 15, 30, 50])
def test_cantilever_matches_textbook_form(i, mp_cantilever):
    """Reference: the textbook cosh/sinh form of Eq. 6a with σ of Eq. 6b in mpmath, 50
    significant digits (plus guard digits for the e^λ cancellation), derivatives 0..4."""
    lam = ap.cantilever_roots(i)[-1]
    xis = [0.0, 0.1, 0.37, 0.5, 0.8, 0.99, 1.0]
    with mpmath.workdps(50):
        for k in range(5):
            reference = np.array([float(mp_cantilever(i, xi, k)) for xi in xis])
            np.testing.assert_allclose(ap.cantilever_shape(i, xis, k) / lam**k,
                                       reference / lam**k, rtol=0, atol=1e-10, err_msg=f"k={k}")


@pytest.mark.parametrize("i", [1, 2, 7, 50])
def test_string_shape(i):
    """Reference: φ_i = √2 sin(iπξ) and its derivatives written out."""
    xi = np.linspace(0, 1, 37)
    k = i * np.pi
    s, c = np.sqrt(2) * np.sin(k * xi), np.sqrt(2) * np.cos(k * xi)
    expected = [s, k * c, -k**2 * s, -k**3 * c, k**4 * s]
    for derivative, values in enumerate(expected):
        np.testing.assert_allclose(ap.string_shape(i, xi, derivative), values,
                                   rtol=0, atol=1e-12 * k**derivative)

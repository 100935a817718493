"""Shape functions: cantilever roots (Eq. 6c) and shapes (Eq. 6a), string shapes (Eq. 34b)."""

import numbers
from functools import cache

import numpy as np
from scipy.optimize import brentq

from . import validation

MAX_MODES = 50
"""Largest mode number the shape functions and the Galerkin matrices are checked for."""


def _check_xi(xi):
    xi = np.asarray(xi, dtype=float)
    if not np.all(np.isfinite(xi)) or np.any((xi < 0) | (xi > 1)):
        raise ValueError("xi must lie in [0, 1] (the nondimensional coordinate y/L)")
    return xi


def _check_derivative(derivative):
    if not isinstance(derivative, numbers.Integral) or isinstance(derivative, bool) \
            or derivative not in (0, 1, 2, 3, 4):
        raise ValueError(f"derivative must be one of 0, 1, 2, 3, 4, got {derivative!r}")
    return int(derivative)


@cache
def _root(i):
    # 1 + cosh(x) cos(x) = 0 is cos(x) + 1/cosh(x) = 0, whose i-th root lies in ((i-1)pi, i pi);
    # the second form stays O(1) where cosh overflows the first one's precision.
    return brentq(lambda x: np.cos(x) + 1.0 / np.cosh(x), (i - 1) * np.pi, i * np.pi,
                  xtol=1e-15, rtol=4 * np.finfo(float).eps)


def cantilever_roots(n):
    """The first ``n`` roots λ_1 < ... < λ_n of 1 + cosh λ cos λ = 0 (Eq. 6c), dimensionless,
    as an array of shape (n,)."""
    n = validation.count("n", n, MAX_MODES)
    return np.array([_root(i) for i in range(1, n + 1)])


def _coefficients(lam):
    """Coefficients of the decaying-exponential form of Eq. 6a.

    With E = exp(-λ), Eq. 6a is
        φ̂(ξ) = a e^{-λξ} + b e^{-λ(1-ξ)} - cos λξ + σ sin λξ,
    where σ = (1 + E² + 2E cos λ) / (1 - E² + 2E sin λ) is Eq. 6b's σ with its numerator and
    denominator divided by cosh λ,
    a = (1 + σ)/2 and b = (sin λ - cos λ - E) / (1 - E² + 2E sin λ) is (1 - σ) e^λ / 2.
    No term grows with λ, so the form keeps full precision for every mode (the textbook
    cosh/sinh form cancels e^λ-sized terms and loses all digits past about the 15th mode).
    """
    E = np.exp(-lam)
    den = 1.0 - E * E + 2.0 * E * np.sin(lam)
    sigma = (1.0 + E * E + 2.0 * E * np.cos(lam)) / den
    return (1.0 + sigma) / 2.0, (np.sin(lam) - np.cos(lam) - E) / den, sigma


def cantilever_shape(i, xi, derivative=0):
    """The cantilever shape function φ̂_i(ξ) of Eq. 6a, or its ``derivative``-th ξ-derivative.

    Orthonormal on [0, 1], φ̂_i(0) = φ̂_i'(0) = 0, φ̂_i''(1) = φ̂_i'''(1) = 0, abs(φ̂_i(1)) = 2.
    Dimensionless (ξ = y/L), of the shape of ``xi``.
    """
    i = validation.count("i", i, MAX_MODES)
    k = _check_derivative(derivative)
    xi = _check_xi(xi)
    lam = _root(i)
    a, b, sigma = _coefficients(lam)
    phase = lam * xi + k * np.pi / 2
    return lam**k * (a * (-1) ** k * np.exp(-lam * xi) + b * np.exp(-lam * (1.0 - xi))
                     - np.cos(phase) + sigma * np.sin(phase))


def string_shape(i, xi, derivative=0):
    """The string (tether) shape function φ_i(ξ) = √2 sin(iπξ) of Eq. 34b, or its derivative.
    Dimensionless (ξ = y/L), of the shape of ``xi``."""
    i = validation.count("i", i, MAX_MODES)
    k = _check_derivative(derivative)
    xi = _check_xi(xi)
    return np.sqrt(2.0) * (i * np.pi) ** k * np.sin(i * np.pi * xi + k * np.pi / 2)

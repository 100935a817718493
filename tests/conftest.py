"""What the tests share: independent mpmath references (cantilever roots of Eq. 6c and shape
functions of Eqs. 6a, 6b in the textbook cosh/sinh form and 34b, written without using the
package; ``quad``), the relative error the solver tests measure, the cases with a closed form, a
fixed-length schedule (``Fixed``), the adiabatic invariant of a beam's mode (``action``) and
refined peaks of a sampled signal (``peaks``).
Fixtures are found by name; the plain helpers are imported (``from conftest import quad``)."""

import math
from dataclasses import dataclass
from functools import cache

import mpmath
import numpy as np
import pytest

import appendage as ap
from appendage.schedules import Schedule


def quad(integrand):
    """∫_0^1 integrand dξ by mpmath.quad, the interval split in 8 for the oscillating products."""
    return mpmath.quad(integrand, mpmath.linspace(0, 1, 9))


def relative_error(actual, reference):
    """max_t |actual - reference| / max_t |reference|, per row (mode) of (n, len(t)) arrays."""
    return np.abs(actual - reference).max(axis=-1) / np.abs(reference).max(axis=-1)


_BEAM = ap.paper_case("uniform").system
_TETHER = ap.paper_case("tether").system
_BEAM_F0 = np.array([2e-1, 3e-2, 7e-3])

RETRACTIONS = {
    "beam uniform retraction": ap.Case(_BEAM, ap.Uniform(150, -0.25), _BEAM_F0,
                                       [0.0, 0.1, -0.05], 500),
    "beam exponential retraction": ap.Case(_BEAM, ap.Exponential(150, -7.29e-3), _BEAM_F0,
                                           [0.0, 0.1, -0.05], 500),
    "tether exponential deployment": ap.Case(_TETHER, ap.Exponential(3475.5, 3.5e-4),
                                             [50.0, 10.0, 2.0], [0.0, 0.01, -0.01], 5000),
}
"""Cases with a closed form beyond the paper's: retractions of the beam, deployment of the
tether."""

CLOSED_FORM_CASES = {**{name: ap.paper_case(name) for name in ap.CASE_NAMES}, **RETRACTIONS}
"""Every case whose uncoupled closed form the tests check: the paper's four and RETRACTIONS."""


def _guard_digits(lam):
    """Decimal digits lost where e^λ-sized terms cancel to O(1): about log10(cosh λ)."""
    return int(float(lam) / math.log(10)) + 2


@cache
def _mp_root(i):
    """The i-th root of 1 + cosh(x) cos(x) = 0 (Eq. 6c) by mpmath.findroot from (i - 1/2)π.

    At a fixed 40 digits the residual cannot resolve the root past the 18th mode: near the root
    1 + cosh x cos x changes by cosh x ≈ e^x / 2 per unit of x, so the working precision is
    40 digits plus log10(cosh x), and the residual must be below 1e-30 (tol bounds its square).
    """
    start = (i - mpmath.mpf(1) / 2) * mpmath.pi
    with mpmath.workdps(40 + _guard_digits(start)):
        return mpmath.findroot(lambda x: 1 + mpmath.cosh(x) * mpmath.cos(x), start,
                               tol=mpmath.mpf(10) ** -60)


# k-th derivatives of cos and sin, k = 0..4, written out.
_COS = (mpmath.cos, lambda x: -mpmath.sin(x), lambda x: -mpmath.cos(x), mpmath.sin, mpmath.cos)
_SIN = (mpmath.sin, mpmath.cos, lambda x: -mpmath.sin(x), lambda x: -mpmath.cos(x), mpmath.sin)


def _mp_cantilever(i, xi, derivative=0):
    """The textbook Eq. 6a, φ̂_i = cosh λξ - cos λξ - σ (sinh λξ - sin λξ) with σ of Eq. 6b, or its
    ``derivative``-th ξ-derivative, in mpmath with the current precision's worth of significant
    digits (the cancellation of the e^λ-sized hyperbolic terms is paid for by guard digits)."""
    k = derivative
    lam = _mp_root(i)
    with mpmath.extradps(_guard_digits(lam)):
        x = lam * mpmath.mpf(xi)
        sigma = (mpmath.cosh(lam) + mpmath.cos(lam)) / (mpmath.sinh(lam) + mpmath.sin(lam))
        cosh, sinh = (mpmath.cosh, mpmath.sinh) if k % 2 == 0 else (mpmath.sinh, mpmath.cosh)
        value = lam**k * (cosh(x) - _COS[k](x) - sigma * (sinh(x) - _SIN[k](x)))
    return +value


def _mp_string(i, xi, derivative=0):
    """Eq. 34b, φ_i = √2 sin(iπξ), or its ``derivative``-th ξ-derivative, in mpmath."""
    k = i * mpmath.pi
    return mpmath.sqrt(2) * k**derivative * _SIN[derivative](k * mpmath.mpf(xi))


@pytest.fixture(scope="session")
def mp_root():
    """λ_i of Eq. 6c as an mpf with at least 40 significant digits."""
    return _mp_root


@pytest.fixture(scope="session")
def mp_cantilever():
    """φ̂_i^(k)(ξ) of Eq. 6a in mpmath, textbook cosh/sinh form."""
    return _mp_cantilever


@pytest.fixture(scope="session")
def mp_string():
    """φ_i^(k)(ξ) of Eq. 34b in mpmath."""
    return _mp_string


@dataclass(frozen=True)
class Fixed(Schedule):
    """A constant length L0 (m): L̇ = L̈ = 0 (not a deployment; only for tests at rest)."""

    L0: float
    law = "fixed"
    constant = "L0"

    def _length(self, t):
        return np.full_like(np.asarray(t, dtype=float), self.L0)

    def _rate(self, t):
        return np.zeros_like(np.asarray(t, dtype=float))

    def _acceleration(self, t):
        return np.zeros_like(np.asarray(t, dtype=float))


def action(beam, solution, mode=0):
    """E_i/ω_i of the frozen mode ``mode`` of ``beam`` at each time of ``solution`` (the adiabatic
    invariant): q = Vᵀ(I + 𝕄) f, q̇ = Vᵀ(I + 𝕄) ḟ with V, ω of ``Beam.frozen_modes``."""
    out = []
    for k, L in enumerate(solution.length):
        omega, V = beam.frozen_modes(L, len(solution.f))
        mass = np.eye(len(V)) + beam.tip_terms(len(V), L)[0]
        q, qdot = (V.T @ mass @ x[:, k] for x in (solution.f, solution.fdot))
        out.append((qdot[mode] ** 2 + omega[mode] ** 2 * q[mode] ** 2) / (2 * omega[mode]))
    return np.array(out)


def peaks(t, u):
    """The local maxima of u(t), refined by a parabola through each sampled maximum and its
    neighbours: their values."""
    k = np.flatnonzero((u[1:-1] > u[:-2]) & (u[1:-1] >= u[2:])) + 1
    left, mid, right = u[k - 1], u[k], u[k + 1]
    return mid - (right - left) ** 2 / (8.0 * (left - 2.0 * mid + right))


def toml_text(tables):
    """A TOML text of {table: {key: value}} with str, bool, int, float and list values, for the
    case-file tests (no TOML writer is needed for these)."""

    def value(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return f'"{v}"'
        if isinstance(v, (list, tuple)):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return repr(float(v)) if not isinstance(v, int) else repr(v)

    return "".join(f"[{name}]\n" + "".join(f"{k} = {value(v)}\n" for k, v in body.items()) + "\n"
                   for name, body in tables.items())

"""The buckling of an accelerating beam (``appendage.studies.buckling``): Greenhill's load against
mpmath's zero of J_(-1/3) and the textbook value, the Galerkin load as a Rayleigh-Ritz estimate
that falls to it, the buckling length in closed form, and E by the Lagrangian's route against
mpmath quadrature of the single integral."""

import mpmath
import numpy as np
import pytest

import appendage as ap
from appendage.studies import buckling


def test_greenhill_load_against_mpmath():
    """Reference: j, the first zero of J_(-1/3), by mpmath.findroot at 30 digits from 1.9; (9/4) j²
    = 7.837 (Timoshenko & Gere, the heavy column: (qL³/EI)_cr = 7.837), to 1e-14."""
    with mpmath.workdps(30):
        j = mpmath.findroot(lambda z: mpmath.besselj(-mpmath.mpf(1) / 3, z), 1.9)
        expected = float(mpmath.mpf(9) / 4 * j**2)
    assert buckling.greenhill_load() == pytest.approx(expected, rel=1e-14)
    assert round(expected, 3) == 7.837


def test_galerkin_load_falls_to_greenhill():
    """A Rayleigh-Ritz property: the Galerkin load is an upper bound that does not rise with n
    (nested bases), and it reaches Greenhill's to 1e-6 at n = 20 (the page measures 4.5e-8); a
    one-mode estimate is Λ_11 / E_11 = λ_1⁴ / E_11 exactly."""
    greenhill = buckling.greenhill_load()
    loads = [buckling.galerkin_load(n) for n in (1, 2, 4, 8, 20)]
    assert all(a >= b * (1 - 1e-13) for a, b in zip(loads, loads[1:], strict=False))
    assert all(x >= greenhill * (1 - 1e-12) for x in loads)
    assert loads[-1] / greenhill - 1 < 1e-6
    E11 = ap.matrices.beam_axial_matrix(1)[0, 0]
    assert loads[0] == pytest.approx(ap.cantilever_roots(1)[0] ** 4 / E11, rel=1e-13)
    with pytest.raises(ValueError, match="n"):
        buckling.galerkin_load(0)


def test_buckling_length_closed_form():
    """Reference: m b² L⁴ / EI = load, so L_cr = (load EI / m b²)^(1/4): 174.9 m for the
    exponential deployment of Tables 1 and 2 (b = 7.29e-3 1/s), and a load of 1 at EI = m = b = 1
    is 1 m; b = 0 has no axial force (a ValueError)."""
    beam = ap.Beam(3798.0, 0.599)
    L = buckling.buckling_length(beam, 7.29e-3)
    assert beam.m * 7.29e-3**2 * L**4 / beam.EI == pytest.approx(buckling.greenhill_load(),
                                                                rel=1e-14)
    assert round(L, 1) == 174.9
    assert buckling.buckling_length(ap.Beam(1.0, 1.0), 1.0, load=1.0) == 1.0
    with pytest.raises(ValueError, match="rate_constant"):
        buckling.buckling_length(beam, 0.0)
    with pytest.raises(ValueError, match="load"):
        buckling.buckling_length(beam, 1.0, load=-1.0)


def test_axial_matrix_by_lagrangian_against_mpmath(mp_cantilever):
    """Reference: E_ij = ∫_0^1 (1 - ξ) φ̂_i' φ̂_j' dξ (the order of integration exchanged) by
    mpmath.quad of the textbook shapes at 20 digits, i, j ≤ 3: the double integral over the
    triangle agrees to 1e-13 of max |E|, and is symmetric; the package's E agrees with it."""
    with mpmath.workdps(20):
        reference = np.array([[float(mpmath.quad(
            lambda x, i=i, j=j: (1 - x) * mp_cantilever(i, x, 1) * mp_cantilever(j, x, 1),
            [0, 0.5, 1])) for j in range(1, 4)] for i in range(1, 4)])
    V = buckling.axial_matrix_by_lagrangian(3)
    assert np.abs(V - reference).max() < 1e-13 * np.abs(reference).max()
    assert np.abs(ap.matrices.beam_axial_matrix(3) - V).max() < 1e-13 * np.abs(V).max()
    with pytest.raises(ValueError, match="nodes"):
        buckling.axial_matrix_by_lagrangian(3, nodes=0)

"""The root loads of a beam (``Solution.root_moment``, ``root_shear``, ``root_loads``): force
summation of the inertia loads against the curvature of the Galerkin deflection, and both against
the exact mode of a beam with a tip mass."""

import numpy as np
import pytest

import appendage as ap
from appendage.studies import tip_body


def relative(value, reference):
    """|value / reference - 1|, elementwise."""
    return np.abs(np.asarray(value) / np.asarray(reference) - 1.0)


def test_bare_mode_is_exact_both_ways():
    """Reference: the cantilever's first mode (mpmath, ``exact_root_loads`` with μ = 0), which
    is the first shape itself: both ways exact to 1e-13 with one shape."""
    exact = tip_body.exact_root_loads(0.0)
    for way in tip_body.galerkin_root_loads(0.0, 0.0, 1):
        assert np.all(relative(way, exact) < 1e-13)


def test_summation_converges_faster_with_a_tip_mass():
    """Reference: the exact first mode of the clamped beam with a tip mass μ = 1 (mpmath):
    M_root and V_root per unit tip deflection. Measured relative errors, force summation against
    curvature: n = 4: 5.2e-4, 5.4e-4 against 9.0e-3, 0.11; n = 16: 8.3e-6, 8.8e-6 against
    6.1e-4, 2.9e-2. Both ways approach the exact values as n grows."""
    exact = tip_body.exact_root_loads(1.0)
    errors = {n: [relative(way, exact) for way in tip_body.galerkin_root_loads(1.0, 0.0, n)]
              for n in (4, 8, 16)}
    for n, (summed, curved) in errors.items():
        assert np.all(summed < curved / 10), n
    assert np.all(errors[4][0] < 1e-3) and np.all(errors[16][0] < 1e-5)
    assert np.all(errors[16][1] < errors[8][1]) and np.all(errors[8][1] < errors[4][1])


@pytest.mark.parametrize("name", ["uniform", "exponential"])
def test_both_ways_agree_during_a_deployment(name):
    """Reference: the curvature way, which has no convective term: during the paper's
    deployments (Magnus, first 60 s; the exponential one with ``axial_inertia``, L̈ ≠ 0) the
    difference of the two ways, relative to the peak, falls as n grows (measured: uniform
    1.5e-4, 1.7e-5, 2.1e-6 for the moment, 4.0e-4, 9.1e-5, 2.3e-5 for the shear at n = 3, 6, 12;
    exponential 1.1e-5, 1.2e-6, 1.6e-7 and 3.0e-5, 6.8e-6, 1.7e-6). A wrong convective term
    would leave a difference of its own size."""
    paper = ap.paper_case(name)
    beam = ap.Beam(paper.system.EI, paper.system.m, axial_inertia=name == "exponential")
    case = ap.Case(beam, paper.schedule, paper.f0, paper.fdot0, paper.t_end)
    t = np.linspace(0.0, 60.0, 241)
    differences = []
    for n in (3, 6, 12):
        solution = ap.integrate(case, t, n=n, method="magnus", rtol=1e-10)
        (m_sum, v_sum), (m_curve, v_curve) = (solution.root_loads(way)
                                              for way in ("summation", "curvature"))
        differences.append([np.abs(m_sum - m_curve).max() / np.abs(m_sum).max(),
                            np.abs(v_sum - v_curve).max() / np.abs(v_sum).max()])
        assert np.array_equal(solution.root_moment, m_sum)
        assert np.array_equal(solution.root_shear, v_sum)
    differences = np.array(differences)
    assert np.all(differences[1:] < differences[:-1] / 3)
    assert np.all(differences[-1] < 5e-5)


def test_root_loads_need_a_beam():
    """A tether's solution, or one made without its case, has no root loads (ValueError); an
    unknown way is refused."""
    tether = ap.paper_case("tether")
    solution = ap.integrate(tether, [0.0, 1.0])
    with pytest.raises(ValueError, match="beam"):
        solution.root_loads()
    beam = ap.integrate(ap.paper_case("uniform"), [0.0, 1.0])
    with pytest.raises(ValueError, match="way must be one of"):
        beam.root_loads("shear")

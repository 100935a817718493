"""The truncation study (``appendage.studies.truncation``): how far n modes are from n = 20,
against a direct DOP853 integration of Eq. 35 written out here, and the n each level needs (hand
examples)."""

import dataclasses

import numpy as np
import pytest
from matplotlib.figure import Figure
from scipy.integrate import solve_ivp

import appendage as ap
from appendage.studies import truncation
from appendage.studies.switches import Runs
from appendage.studies.truncation import entry, needed, study, tables

TETHER_CASE = dataclasses.replace(ap.paper_case("tether"), t_end=1500.0)  # Tables 1 and 2


def direct_deflection(case, t, n):
    """The midpoint deflection of the paper's Eq. 35 with n modes, by scipy's DOP853 at rtol 1e-11:
    f̈ = -2(L̇/L) A ḟ - [(L̈/L) A - (L̇/L)² B + diag(k_i / L)] f with k_i = 3 m_s Ω² i²π² / ρ
    and L = L0 e^(-ct) written out, u(L/2) = Σ f_i √2 sin(iπ/2); the initial state padded with
    zeros."""
    A, B = ap.tether_matrices(n)
    s = case.system
    k = 3 * s.ms * s.Omega**2 * (np.arange(1, n + 1) * np.pi) ** 2 / s.rho
    rate = case.schedule.rate_constant  # L̇/L = rate, L̈/L = rate²
    L0 = case.schedule.L0

    def rhs(time, y):
        f, fdot = y[:n], y[n:]
        L = L0 * np.exp(rate * time)
        return np.concatenate([fdot, -2 * rate * A @ fdot
                               - (rate**2 * A - rate**2 * B + np.diag(k / L)) @ f])

    y0 = np.zeros(2 * n)
    y0[:3], y0[n:n + 3] = case.f0, case.fdot0
    sol = solve_ivp(rhs, (0.0, case.t_end), y0, method="DOP853", t_eval=t, rtol=1e-11,
                    atol=1e-11 * np.abs(y0).max())
    return np.sqrt(2) * np.sin(np.arange(1, n + 1) * np.pi / 2) @ sol.y[:n]


def test_truncation_against_a_direct_dop853_run():
    """Reference: the tether retrieval's first 1500 s by DOP853 (``direct_deflection``) with
    n = 3, 4 and 8: the largest and final differences from n = 8, relative to its peak, agree
    with ``errors`` of Magnus solutions at rtol 1e-9 to 1e-6 (both integrators' errors are
    ~1e-8 of the peak, the differences themselves 1e-3 to 1e-2), and u_ref(t_end) too."""
    t = np.linspace(0.0, TETHER_CASE.t_end, 1501)
    direct = {n: direct_deflection(TETHER_CASE, t, n) for n in (3, 4, 8)}
    scale = np.abs(direct[8]).max()
    largest = [np.abs(direct[n] - direct[8]).max() / scale for n in (3, 4)]
    end = [abs(direct[n][-1] - direct[8][-1]) / scale for n in (3, 4)]
    magnus = {n: ap.integrate(TETHER_CASE, t, n=n, method="magnus", rtol=1e-9) for n in (3, 4, 8)}
    result = truncation.errors({3: magnus[3], 4: magnus[4]}, magnus[8])
    assert result.modes == (3, 4)
    np.testing.assert_allclose(result.largest, largest, rtol=0, atol=1e-6)
    np.testing.assert_allclose(result.end, end, rtol=0, atol=1e-6)
    assert result.u_end == pytest.approx(direct[8][-1], rel=1e-6)
    assert min(largest) > 1e-3  # the differences measured are far above the tolerance
    assert result.need == [needed(result.largest, level, (3, 4)) for level in truncation.LEVELS]


def test_needed_hand_examples():
    """The smallest n from which on every value is below the level: a value that rises again
    above it later moves the answer on; none below gives '> n_max'."""
    modes = (3, 4, 6, 8, 10)
    assert needed([0.02, 0.006, 0.0015, 5e-4, 3e-4], 1e-2, modes) == 4
    assert needed([0.02, 0.006, 0.0015, 5e-4, 3e-4], 1e-3, modes) == 8
    assert needed([0.001, 0.02, 0.0015, 5e-4, 3e-4], 1e-2, modes) == 6
    assert needed([0.005, 0.001, 1e-5, 1e-6, 1e-7], 1e-2, modes) == 3
    assert needed([0.5] * 5, 1e-2, modes) == "> 10"
    with pytest.raises(ValueError, match="values"):
        needed([0.1, 0.2], 1e-2, modes)


def test_entry_is_a_bound_under_the_floor():
    """Under 1e-4 the entry is the bound '< 1e-04'; above it, one significant digit."""
    assert entry(9.9e-5) == "< 1e-04"
    assert entry(1.04e-4) == "1e-04" and entry(0.0214) == "2e-02"


def deflection(u):
    """A one-mode solution at L = 1 m with f_1 = u_tip = u (the hand examples' only mode)."""
    n = len(u)
    u = np.array(u, dtype=float)
    return ap.Solution(np.arange(n, dtype=float), u[None, :], np.zeros((1, n)), np.ones(n), u)


def test_root_moment_against_a_finite_difference():
    """Reference: M(0) = EI d2u/dy2 at the root by the one-sided difference
    (2u_0 - 5u_1 + 4u_2 - u_3)/h^2 of the beam's own deflection u(xi L) (``Beam.displacement``,
    no second derivative of the shapes), h = 1e-3 L, for f = (1, -0.5, 0.2) at L = 4 m: its
    error is O(h^2) of the fourth derivative (under 1e-4 relative here); a tether is refused."""
    beam = ap.Beam(3798.0, 0.599)
    f, L = np.array([[1.0], [-0.5], [0.2]]), np.array([4.0])
    solution = ap.Solution(np.array([0.0]), f, np.zeros_like(f), L, np.zeros(1))
    h = 1e-3
    u = [beam.displacement(f, L, k * h)[0] for k in range(4)]
    expected = beam.EI * (2 * u[0] - 5 * u[1] + 4 * u[2] - u[3]) / (h * L[0]) ** 2
    assert truncation.root_moment(beam, solution)[0] == pytest.approx(expected, rel=1e-4)
    with pytest.raises(ValueError, match="Beam"):
        truncation.root_moment(ap.Tether(550.0, 8.3e-3, 1.16e-3), solution)


@pytest.fixture
def hand_study():
    """``study`` of hand-made runs: the uniform case (its fullest model is the paper's, one
    entry) and the tether (two), u_ref = (0, 4, -2) and u_n = u_ref + (0, e_n, 0)."""
    errors = {3: 0.02, 4: 0.006, 6: 1.4e-3, 8: 5e-4, 10: 3e-6}
    solutions = {}
    for name, label in (("uniform", "paper"), ("tether", "paper"), ("tether", "all")):
        solutions[name, label, 20] = deflection([0.0, 4.0, -2.0])
        for n, e in errors.items():
            solutions[name, label, n] = deflection([0.0, 4.0 + 4 * e, -2.0])
    cases = {"uniform": {"paper": ap.paper_case("uniform")},
             "tether": {"paper": ap.paper_case("tether")}}
    return study(Runs(cases, {}, {}, solutions, 1e-7))


def test_study_and_tables_hand_example(hand_study):
    """Reference: u_n - u_ref = 4 e_n at the peak 4, so the largest difference is e_n (to the
    round-off of 4 + 4 e_n - 4, a machine epsilon), the end's 0; the tables print the entries
    (a bound under 1e-4), the n for 1 % and 0.1 %, and u_ref(t_end) signed."""
    assert list(hand_study) == [("uniform", "paper"), ("tether", "paper"), ("tether", "all")]
    s = hand_study["tether", "all"]
    np.testing.assert_allclose(s.largest, [0.02, 0.006, 1.4e-3, 5e-4, 3e-6], rtol=0,
                               atol=1e-15)
    assert s.end == [0.0] * 5 and s.u_end == -2.0 and s.need == [4, 8]
    largest, moment, end = tables(hand_study)
    # the uniform beam's root moment: M is proportional to f_1, so it differs as the deflection
    np.testing.assert_allclose(hand_study["uniform", "paper"].moment, s.largest, rtol=0,
                               atol=1e-15)  # the round-off of 4 + 4 e_n - 4, as above
    assert hand_study["tether", "paper"].moment is None
    assert moment.data.splitlines()[2:] == ["| uniform | both (identical) | 2e-02 | 6e-03 "
                                            "| 1e-03 | 5e-04 | < 1e-04 | 4 | 8 |"]
    rows = largest.data.splitlines()
    assert rows[0] == ("| case | model | n = 3 | n = 4 | n = 6 | n = 8 | n = 10 | n for 1 % "
                       "| n for 0.1 % |")
    assert rows[2] == ("| uniform | both (identical) | 2e-02 | 6e-03 | 1e-03 | 5e-04 "
                       "| < 1e-04 | 4 | 8 |")
    assert rows[4].startswith("| tether | fullest |")
    with pytest.raises(ValueError, match="times"):
        truncation.errors({3: deflection([0.0, 1.0])}, deflection([0.0, 4.0, -2.0]))
    assert end.data.splitlines()[3] == ("| tether | paper's | −2.0000 | < 1e-04 | < 1e-04 "
                                        "| < 1e-04 | < 1e-04 | < 1e-04 |")


def test_figure_draws_each_model(hand_study):
    """One curve per entry of the study, its data max(largest, 1e-8) against n, then a line per
    level."""
    fig = truncation.figure(hand_study)
    assert isinstance(fig, Figure)
    curves = fig.axes[0].lines
    assert len(curves) == 3 + len(truncation.LEVELS)
    np.testing.assert_array_equal(curves[1].get_xdata(), (3, 4, 6, 8, 10))
    np.testing.assert_allclose(curves[1].get_ydata(), hand_study["tether", "paper"].largest)

"""The benchmark problems (appendage.benchmark): their case files against the paper's tables and
EXUDYN's runs, the committed references against a regeneration and against Eq. 29."""

import numpy as np
import pytest

import appendage as ap
from appendage import benchmark
from appendage.studies import exudyn


@pytest.mark.parametrize("name", ap.CASE_NAMES)
def test_paper_problems_are_the_paper_cases(name):
    # reference: paper.py's Tables 1 and 2 and the text's initial conditions
    case, expected = benchmark.problem(name).case(), ap.paper_case(name)
    assert case.system == expected.system
    assert case.schedule == expected.schedule
    assert case.t_end == expected.t_end
    np.testing.assert_array_equal(case.f0, expected.f0)
    np.testing.assert_allclose(case.fdot0, expected.fdot0, rtol=4e-16, atol=0)


@pytest.mark.parametrize(("name", "run"), [("soft-fast", "exponential_0.1"),
                                           ("soft-decelerating", "square_linear")])
def test_soft_problems_are_exudyn_runs(name, run):
    # reference: the deployments of validation/exudyn_deployment.json
    case, peer = benchmark.problem(name).case("full"), exudyn.load().case(run, True)
    assert case.system == peer.system
    np.testing.assert_allclose(case.schedule.length(peer.t_end), peer.schedule.length(peer.t_end),
                               rtol=1e-15)
    assert case.t_end == peer.t_end
    np.testing.assert_array_equal(case.f0, peer.f0)
    np.testing.assert_array_equal(case.fdot0, peer.fdot0)


def test_every_problem_has_a_reference_with_its_metadata():
    for name, p in benchmark.PROBLEMS.items():
        ref = benchmark.load(name)
        m = ref.metadata
        assert m["problem"] == name and m["modes"] == p.modes and m["rtol"] == benchmark.RTOL
        assert len(ref.t) == p.samples and ref.t[0] == 0 and ref.t[-1] == p.case().t_end
        assert set(m["uncertainty_m"]) == set(benchmark.MODELS)
        assert m["models"]["full"] == p.full
        for model in benchmark.MODELS:
            # the uncertainty is the margin times the three estimates
            estimates = sum(m["errors_relative_to_peak"][model].values())
            assert ref.relative_uncertainty(model) == pytest.approx(
                benchmark.MARGIN * estimates, rel=1e-9)


def test_square_reference_against_eq29():
    # reference: Eq. 29 (square_exact) with 20 modes, the package's most; the reference's 12
    # modes differ from it by truncation, which its uncertainty covers
    ref = benchmark.load("square")
    for model in benchmark.MODELS:
        case = benchmark.problem("square").case(model)
        padded = ap.Case(case.system, case.schedule, *case.initial_state(20), case.t_end)
        exact = ap.square_exact(padded, ref.t).deflection
        assert np.abs(exact - ref.u[model]).max() <= ref.metadata["uncertainty_m"][model]


def test_regenerating_one_problem_reproduces_it(tmp_path):
    # the square-linear problem, the cheapest (under a second)
    path, = benchmark.regenerate(["square"], tmp_path)
    new, old = benchmark.read(path), benchmark.load("square")
    np.testing.assert_array_equal(new.t, old.t)
    for model in benchmark.MODELS:
        assert np.abs(new.u[model] - old.u[model]).max() <= old.metadata["uncertainty_m"][model]


def test_write_then_read_keeps_the_values(tmp_path):
    ref = benchmark.load("soft-fast")
    benchmark.write(ref, tmp_path / "copy.csv")
    copy = benchmark.read(tmp_path / "copy.csv")
    assert copy.metadata == ref.metadata
    for model in benchmark.MODELS:   # 12 significant digits
        np.testing.assert_allclose(copy.u[model], ref.u[model], rtol=0,
                                   atol=1e-12 * ref.peak(model))


def test_unknown_problem_is_refused():
    with pytest.raises(ValueError, match="problem must be one of uniform"):
        benchmark.problem("tip-body")
    with pytest.raises(ValueError, match="model must be one of"):
        benchmark.problem("square").case("exact")


@pytest.mark.slow
@pytest.mark.parametrize("name", list(benchmark.PROBLEMS))
def test_regeneration_reproduces_every_reference(name, tmp_path):
    path, = benchmark.regenerate([name], tmp_path)
    new, old = benchmark.read(path), benchmark.load(name)
    for model in benchmark.MODELS:
        assert np.abs(new.u[model] - old.u[model]).max() <= old.metadata["uncertainty_m"][model]

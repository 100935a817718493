"""appendage.closed_form: which uncoupled closed form a case has, against the paper's equation
numbers (typed here from the paper: Eqs. 15/16b, 21/22b, 31/32, 41/43), and the reasons a case
has none (the paper's text: closed forms for the beam under all three laws and for the tether
under the exponential law only; the switches' conditions of appendage.analytical)."""

import numpy as np
import pytest

import appendage as ap

PAPER = {"uniform": ("15", "16b", True), "exponential": ("21", "22b", True),
         "square": ("31", "32", False), "tether": ("41", "43", True)}
"""(exact uncoupled, approximate deflection, whether the exact form has Bessel functions)."""

TETHER = ap.paper_case("tether").system


@pytest.mark.parametrize("name", ap.CASE_NAMES)
def test_the_papers_cases_have_the_papers_closed_forms(name):
    form = ap.closed_form(ap.paper_case(name))
    assert form.available and form.reason == ""
    assert (form.exact, form.approximate, form.bessel) == PAPER[name]
    assert form.forms == ("bessel", "asymptotic")


@pytest.mark.filterwarnings("ignore::appendage.AsymptoticValidityWarning")
@pytest.mark.parametrize("name", ap.CASE_NAMES)
def test_solve_is_uncoupled(name):
    case = ap.paper_case(name)
    t = np.linspace(0.0, case.t_end, 5)
    for form in ("bessel", "asymptotic"):
        solved = ap.closed_form(case).solve(t, form=form)
        assert np.array_equal(solved.f, ap.uncoupled(case, t, form=form).f)


@pytest.mark.parametrize(("schedule", "law"), [(ap.Uniform(20_000.0, -1.0), "uniform"),
                                               (ap.SquareLinear(20_000.0, -1e4), "square-linear")])
def test_no_closed_form_for_a_tether_but_the_exponential_law(schedule, law):
    case = ap.Case(TETHER, schedule, [1.0], [0.0], 100.0)
    form = ap.closed_form(case)
    assert not form.available and form.exact is None and form.approximate is None
    assert form.reason.startswith(f"the paper gives no closed form for a {law} tether")
    with pytest.raises(ValueError, match="no closed form"):
        form.solve([0.0])


def test_the_switches_can_rule_a_closed_form_out():
    """Tether(tether_weight=True) on Table 2's retrieval: the order of Eq. 41 is imaginary
    (appendage.analytical's docstring: ν_1² = -387), so there is no closed form, and the reason
    names the switch."""
    paper = ap.paper_case("tether")
    weighted = ap.Tether(550.0, 8.3e-3, 1.16e-3, tether_weight=True)
    form = ap.closed_form(ap.Case(weighted, paper.schedule, paper.f0, paper.fdot0, paper.t_end))
    assert not form.available and "tether_weight" in form.reason


@pytest.mark.parametrize("system", [ap.Beam(1.0, 1.0), TETHER])
def test_every_closed_form_a_system_declares_is_implemented(system):
    """The systems' ``closed_forms`` and the analytical module agree: each law a system declares a
    closed form for gives one, with the equations declared."""
    for law, (exact, approximate) in system.closed_forms.items():
        constant = {"V": 0.1, "rate_constant": -1e-4, "c": 1.0}[law.constant]
        case = ap.Case(system, law(20.0, constant), [1.0], [0.0], 10.0)
        form = ap.closed_form(case)
        assert form.available, form.reason
        assert (form.exact, form.approximate) == (exact, approximate)

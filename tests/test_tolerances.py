"""The round-off bound of appendage.tolerances against exact arithmetic (math.fsum, fractions)."""

import math
from fractions import Fraction

import numpy as np
import pytest

from appendage.tolerances import EPS, roundoff


def test_the_bound_holds_for_sums_and_dot_products_of_random_terms():
    # Reference: the exactly rounded sum (math.fsum) and the exact dot product (Fraction).
    # Terms of mixed sign cancel, so the bound scales with sum |terms|, not with the result.
    rng = np.random.default_rng(20261217)
    for k in (2, 10, 400, 10_000):
        x = rng.normal(size=k) * 10.0 ** rng.uniform(-3, 3, size=k)
        y = rng.normal(size=k)
        assert abs(float(np.sum(x)) - math.fsum(x)) < roundoff(np.abs(x).sum(), k, margin=1)
        exact = sum(Fraction(a) * Fraction(b) for a, b in zip(x, y, strict=True))
        error = abs(Fraction(float(x @ y)) - exact)
        assert error < Fraction(roundoff(np.abs(x) @ np.abs(y), k, margin=1))


def test_a_wrong_term_is_far_outside_the_bound():
    # A slip in a formula changes a result by the size of its terms: 1e-8 relative here, far
    # above the bound of a 400-term sum, which is 10 x 400 x eps = 8.9e-13 relative.
    terms = np.linspace(-1.0, 1.0, 400)
    assert roundoff(np.abs(terms).sum(), 400) == pytest.approx(4000 * EPS * np.abs(terms).sum())
    assert 1e-8 * np.abs(terms).sum() > 1e4 * roundoff(np.abs(terms).sum(), 400)


@pytest.mark.parametrize(("args", "name"), [
    ((-1.0,), "scale"), ((float("nan"),), "scale"), ((1.0, 0), "operations"),
    ((1.0, float("inf")), "operations"), ((1.0, 1, 0.5), "margin"),
])
def test_bad_arguments_are_refused_by_name(args, name):
    with pytest.raises(ValueError, match=name):
        roundoff(*args)

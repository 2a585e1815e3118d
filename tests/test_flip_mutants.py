"""Tests that kill the surviving mutants of ``riemann_tre.certify.flip`` (issue 19, part 4).

``benchmarks/mutation_score.py`` runs the one-token sampler over ``certify/flip.py`` (102
mutants); the mutants that survived the certify tests and change a value, or let invalid input
through, are killed here. Every known answer comes from outside ``riemann_tre``: exact
rational arithmetic (``fractions``), closed forms, or mpmath tanh-sinh quadrature of the
definitions of Sup. Sec. V (lemmas L1-L5 of ``flip``'s module docstring) in a private
``mpmath.MPContext`` (mpmath's global precision is never touched).
"""

from __future__ import annotations

from fractions import Fraction as Q

import pytest

from riemann_tre.certify import flip

# One key of each builder that must be a single point (``flip._point``), and an interval
# given for it: the statement is only defined for one value there.
POINT_KEYS = [
    ("monster_htilde", "u0"),
    ("monster_htilde", "K"),
    ("monster_htilde_full", "K"),
    ("monster_htilde_full", "beta_max"),
    ("monster_below_needs_small_ab", "b"),
    ("monster_below_needs_small_ab", "beta_hi"),
    ("monster_below_universal", "ab_min"),
    ("fig8_above_eps0", "b"),
    ("fig8_above_eps0", "c"),
]


@pytest.mark.parametrize(("claim", "key"), POINT_KEYS)
def test_a_point_key_given_as_an_interval_is_refused(claim, key):
    """flip.py ``_point`` (``if iv[0] != iv[1]: raise``): a region key that names one value
    of the statement (u0, K, beta_max, b, c, ab_min) refuses an interval with ValueError
    instead of silently using one of its ends."""
    with pytest.raises(ValueError, match="one point"):
        flip.FLIP_BUILDERS[claim]({key: (Q(1, 8), Q(1, 7))})


@pytest.mark.parametrize("claim", ["fig8_eps0", "sup5_ab_value"])
def test_a_printed_value_refuses_an_interval(claim):
    """flip.py ``_printed``: the printed-digit checks are statements at one point; an interval
    for ``printed`` is refused when the quantity is evaluated."""
    ineq = flip.FLIP_BUILDERS[claim]({"printed": (Q(1, 8), Q(1, 7))})
    chart = ineq.charts[0]
    with pytest.raises(ValueError, match="one point"):
        ineq.upper(chart.name, chart.domain)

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

import mpmath
import pytest

from riemann_tre.certify import flip

MP = mpmath.MPContext()
MP.dps = 30


def _i_by_quadrature(sign: int, rho: Q) -> mpmath.mpf:
    r"""L1's :math:`i_\pm(\rho) = I(u)/u`, :math:`I(u) = \int_{x_i}^u \sqrt{x/(x - \beta)}\,dx`
    (Sup. Sec. V) at u = 1 by tanh-sinh quadrature of the definition: for c > 0
    (``sign = 1``) :math:`\beta = -\rho`, :math:`x_i = 0`; for c < 0 :math:`\beta = x_i = \rho`
    (the integrable end singularity is tanh-sinh's case)."""
    r = MP.mpf(rho.numerator) / rho.denominator
    if sign > 0:
        return MP.quad(lambda x: MP.sqrt(x / (x + r)), [0, 1])
    return MP.quad(lambda x: MP.sqrt(x / (x - r)), [r, 1])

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


@pytest.mark.parametrize("rho", [Q(1, 50), Q(1, 3), Q(4, 5)])
@pytest.mark.parametrize(("claim", "rot", "osc"), [("monster_htilde", "rot", "osc"),
                                                   ("monster_htilde_full", "near_rot",
                                                    "near_osc")])
def test_the_rotating_and_oscillating_charts_bound_with_their_own_i(claim, rot, osc, rho):
    """flip.py ``near.upper(chart[5:], box)`` (``monster_htilde_full``'s near charts) and the
    charts of ``monster_htilde``: on a box with rho one point, ``upper + K = u_hi i(rho)
    sup|Q|`` (L1) with i = i_+ on the c > 0 chart and i_- on the c < 0 chart, the other two
    factors the same; so the ratio of the two charts' ``upper + K`` is i_+(rho)/i_-(rho), here
    against quadrature of I(u) (``chart[6:]`` gave the c > 0 chart i_-: ratio 1)."""
    ineq = flip.FLIP_BUILDERS[claim]({})
    K = Q(ineq.region["K"][0])
    box = {"a": (flip.SKATEBOARD[0],) * 2, "b": (flip.SKATEBOARD[1],) * 2,
           "u": (Q(0), Q(1, 4)), "rho": (rho, rho)}
    up_rot = ineq.upper(rot, box) + float(K)
    up_osc = ineq.upper(osc, box) + float(K)
    got = float((up_rot / up_osc).mid())
    want = float(_i_by_quadrature(1, rho) / _i_by_quadrature(-1, rho))
    assert want < 1 - 1e-3  # i_+ < i_-: the two charts' bounds differ
    assert got == pytest.approx(want, rel=1e-9)


def test_the_far_charts_refuse_a_body_without_g_ge_1():
    """flip.py ``if not (1 - 2 * b - b / a) > 0: return arb(0, "inf")``: the far charts of
    ``monster_htilde_full`` bound h~ by its monotonicity in u, which needs Q = (G - 1)/x >= 0,
    i.e. G'(0) = 1/2 - b - b/(2a) > 0. For a = 10, b = 3/5 (1 - 2b - b/a = -0.26 < 0 <
    2 - 2b - b/a) Q < 0 near x = 0, checked here from G's definition in mpmath; the bound has
    no ground there and ``upper`` must be infinite (``2 - 2 * b`` gave a finite bound)."""
    a, b = Q(10), Q(3, 5)
    A, B = MP.mpf(a.numerator) / a.denominator, MP.mpf(b.numerator) / b.denominator

    def q_def(x):  # (G(x) - 1)/x, G = (1 - bx)/sqrt((1 - x)(1 + eta x)), eta = b/a
        return ((1 - B * x) / MP.sqrt((1 - x) * (1 + B / A * x)) - 1) / x

    assert q_def(MP.mpf("0.001")) < 0
    ineq = flip.FLIP_BUILDERS["monster_htilde_full"]({"a": a, "b": b})
    box = {"a": (a, a), "b": (b, b), "u": (Q(1, 2), Q(3, 4)), "beta": (Q(0), Q(1, 8))}
    for chart in ("far_rot", "far_osc"):
        assert not ineq.upper(chart, box).is_finite()

"""Lemma L-h2 (paper_checks/claims_thresholds.py, docs/certify.md) machine-checked: for
0 < b < 1, a > 0 and 0 < u < 1, -(b + eta/2)(1 - u) <= h2(u) < 2 ln 2, where
h2(u) = int_u^1 (g(x) - 1)/x dx (Sup. Sec. III), g = (1 - bx)/sqrt((1 - x)(1 + eta x)), eta = b/a.

The proof's pointwise steps, each an identity or a sign that sympy decides here with free
positive symbols: (1) g sqrt(1 - x) = (1 - bx)/sqrt(1 + eta x) <= 1, so g <= (1 - x)^(-1/2)
and h2(u) <= int_0^1 ((1 - x)^(-1/2) - 1)/x dx (a positive integrand on a larger interval)
= 2 ln 2 (the integral by sympy); (2) (1 - x)^(-1/2) >= 1 and (1 + t)^(-1/2) >= 1 - t/2 for
t >= 0 (squaring where 1 - t/2 >= 0: 1 - (1 + t)(1 - t/2)^2 = t^2 (3 - t)/4 >= 0 for t <= 2),
so g >= (1 - bx)(1 - eta x/2) = 1 - (b + eta/2) x + b eta x^2/2 >= 1 - (b + eta/2) x, whence
(g - 1)/x >= -(b + eta/2) and h2(u) >= -(b + eta/2)(1 - u). The rest is the comparison of
integrals. A numerical test checks the conclusion by quadrature at random bodies.
"""

from __future__ import annotations

import random

import mpmath
import sympy as sp

from tests.helpers import sympy_sign

b, x, eta, t = sp.symbols("b x eta t", positive=True)
P, Q, T = sp.symbols("P Q T", positive=True)
ON_UNIT = {x: 1 / (1 + P), b: 1 / (1 + Q)}  # 0 < x < 1, 0 < b < 1
G = (1 - b * x) / sp.sqrt((1 - x) * (1 + eta * x))


def test_lh2_upper_by_sympy():
    """g sqrt(1 - x) = (1 - bx)/sqrt(1 + eta x), and 1 - (1 - bx)^2/(1 + eta x) > 0 on the
    unit interval (so the ratio is below 1); the majorant's integral is 2 ln 2."""
    assert sp.simplify(G * sp.sqrt(1 - x) - (1 - b * x) / sp.sqrt(1 + eta * x)) == 0
    assert sympy_sign((1 - (1 - b * x) ** 2 / (1 + eta * x)).subs(ON_UNIT)) == 1
    assert sympy_sign((1 - b * x).subs(ON_UNIT)) == 1
    integral = sp.integrate(((1 - x) ** sp.Rational(-1, 2) - 1) / x, (x, 0, 1))
    assert sp.simplify(integral - 2 * sp.log(2)) == 0


def test_lh2_lower_by_sympy():
    """(1 + t)^(-1/2) >= 1 - t/2 for 0 <= t <= 2 (t = 2/(1 + T)) by squaring, and trivially
    above 2; (1 - bx)(1 - eta x/2) - (1 - (b + eta/2) x) = b eta x^2/2 >= 0."""
    sq = 1 - (1 + t) * (1 - t / 2) ** 2
    assert sp.expand(sq - t**2 * (3 - t) / 4) == 0
    assert sympy_sign(sq.subs(t, 2 / (1 + T))) == 1
    assert sympy_sign((1 - t / 2).subs(t, 2 + T)) == -1
    prod = (1 - b * x) * (1 - eta * x / 2)
    assert sp.expand(prod - (1 - (b + eta / 2) * x) - b * eta * x**2 / 2) == 0
    # g >= (1 - bx)(1 + eta x)^(-1/2) because (1 - x)^(-1/2) >= 1 (its square 1/(1 - x)
    # exceeds 1) and 1 - bx > 0
    assert sympy_sign((1 / (1 - x) - 1).subs(ON_UNIT)) == 1


def test_lh2_conclusion_by_quadrature_at_random_bodies():
    """-(b + eta/2)(1 - u) <= h2(u) < 2 ln 2 by mpmath quadrature of the definition."""
    rng = random.Random(7)
    with mpmath.workdps(20):
        for _ in range(10):
            bv, ev = mpmath.mpf(rng.uniform(1e-3, 0.999)), mpmath.mpf(10 ** rng.uniform(-3, 2))
            u = mpmath.mpf(rng.uniform(1e-4, 0.99))

            def q(s, bv=bv, ev=ev):  # x = 1 - s^2 removes the end point singularity
                xx = 1 - s * s
                g = (1 - bv * xx) / (s * mpmath.sqrt(1 + ev * xx))
                return 2 * s * (g - 1) / xx

            h2 = mpmath.quad(q, [0, mpmath.sqrt(1 - u) / 2, mpmath.sqrt(1 - u)])
            assert -(bv + ev / 2) * (1 - u) <= h2 < 2 * mpmath.log(2), (bv, ev, u, h2)


def test_lh2_where_the_thresholds_use_it():
    """Each b cell of the thresholds atlas that lemma L-h2 decides (``statement_rows``): its
    condition b + b^2/(2 T) <= 2 ln 2 at the cell's largest b and its threshold T, checked here
    in exact rationals against 2 * 0.6931 < 2 ln 2 (ln 2 = 0.693147...), not by the code that
    chose T."""
    from fractions import Fraction
    from pathlib import Path

    from paper_checks.claims_thresholds import statement_rows

    folder = Path(__file__).resolve().parents[1] / "atlas" / "thresholds"
    _, rows, lemma_rows = statement_rows("sup3.h2_bound", folder)
    assert rows and lemma_rows  # the edge cell [0, 1/1000] is decided by the lemma
    for r in lemma_rows:
        bh, T = Fraction(r.b[1]), Fraction(r.threshold)
        assert bh + bh**2 / (2 * T) <= 2 * Fraction(6931, 10000), (r.b, r.threshold)

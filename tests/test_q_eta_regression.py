"""Regression of issue 19: ``tail.Q_eta`` had the numerator term ``x (b^2 + b eta)`` where the
definition gives ``x (b^2 + eta)``. The known answers here are the definitions themselves,
evaluated by mpmath quadrature at 40 digits: no code of ``riemann_tre`` computes them."""

from fractions import Fraction

import flint
import mpmath
import pytest

from riemann_tre.certify import tail
from riemann_tre.certify.boxes import exact
from riemann_tre.core.precision import working_prec


def g_def(x, b, eta):
    """g(x) = (1 - b x)/sqrt((1 - x)(1 + eta x)) (Sup. Sec. III, with b/a = eta)."""
    return (1 - b * x) / mpmath.sqrt((1 - x) * (1 + eta * x))


def h2_def(u, b, eta):
    """h2(u) = int_u^1 (g(x) - 1)/x dx (Sup. Sec. III), by tanh-sinh (x = 1 is an integrable
    end singularity, which tanh-sinh handles)."""
    return mpmath.quad(lambda x: (g_def(x, b, eta) - 1) / x, [u, (u + 1) / 2, 1])


@pytest.mark.parametrize("b, eta, x", [
    (Fraction(3, 50), Fraction(9, 2500000), Fraction(1, 2)),   # the point
    (Fraction(1, 100), Fraction(1), Fraction(2, 5)),
    (Fraction(1, 2), Fraction(1, 3), Fraction(9, 10)),
    (Fraction(99, 100), Fraction(7), Fraction(1, 1000)),
])
def test_Q_eta_contains_the_definition(b, eta, x):
    with mpmath.workdps(40):
        B, E, Xv = (mpmath.mpf(v.numerator) / v.denominator for v in (b, eta, x))
        true = (g_def(Xv, B, E) - 1) / Xv
    with working_prec(200):
        ball = tail.Q_eta(exact(x), exact(b), exact(eta))
        assert ball.rad() < 1e-40
        assert abs(ball - flint.arb(mpmath.nstr(true, 45))) < 1e-38


def test_h2_eta_contains_h2_at_an_inner_point():
    # the box: h2_eta(b = 1/100, eta = 1, u in [2/5, 1/2]) missed h2(0.475) = 0.620506
    with mpmath.workdps(30):
        true = h2_def(mpmath.mpf("0.475"), mpmath.mpf("0.01"), mpmath.mpf(1))
    assert abs(true - mpmath.mpf("0.620506")) < 1e-6
    with working_prec(64):
        ball = tail.h2_eta(exact(Fraction(1, 100)), exact(Fraction(1)), Fraction(2, 5),
                           Fraction(1, 2))
        assert ball.lower() <= flint.arb(mpmath.nstr(true, 25)) <= ball.upper()

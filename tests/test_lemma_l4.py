"""Lemma L4 (riemann_tre.certify.flip, docs/certify.md) machine-checked: for every body
(a > 0, 0 < b < 1), every c > 0 and every u <= min(|beta|, 1), sqrt(ab) F~(u) <= C*, where
F~(u) = int_0^u omega (Sup. Sec. V) and C* = int_0^1 dt/sqrt(t (1 - t^2)) = B(1/4, 1/2)/2.

The chain has four pointwise steps, each an identity or a sign that sympy decides here with every
parameter a free positive symbol (p = |beta| = c/b): (1) sqrt(ab) omega = g(x)/sqrt(x (x + p)),
g = (1 - bx)/sqrt((1 - x)(1 + bx/a)); (2) g <= (1 - x)^(-1/2); (3) for p <= 1 (then u <= p),
x = p t maps [0, u] into [0, 1] and dx/sqrt(x (x + p)(1 - x)) = dt/sqrt(t (t + 1)(1 - p t)) <=
dt/sqrt(t (1 - t^2)); (4) for p > 1 (then u <= 1), 1/sqrt(x (x + p)(1 - x)) < 1/sqrt(x (1 - x^2)).
The rest is the comparison of integrals of positive functions over nested intervals; C* =
B(1/4, 1/2)/2 is ``test_enclosure_identities.test_L4_c_star``. A numerical test checks the
lemma's conclusion by quadrature of the definition at random bodies.
"""

from __future__ import annotations

import random

import mpmath
import sympy as sp

from tests.helpers import sympy_sign

a, b, x, t, p = sp.symbols("a b x t p", positive=True)
P, Q, R = sp.symbols("P Q R", positive=True)  # x = 1/(1 + P), b = 1/(1 + Q) in (0, 1); R >= 0
ON_UNIT = {x: 1 / (1 + P), b: 1 / (1 + Q)}


def test_l4_step1_the_form_by_sympy():
    """sqrt(ab) omega = g(x)/sqrt(x (x + p)) at beta = -p (Eq. 3, alpha = -a/b): squares equal,
    both sides positive."""
    omega = (1 - b * x) / (b * sp.sqrt(x * (x + p) * (1 - x) * (x + a / b)))
    g = (1 - b * x) / sp.sqrt((1 - x) * (1 + b * x / a))
    assert sp.simplify(sp.factor((sp.sqrt(a * b) * omega) ** 2 / (g / sp.sqrt(x * (x + p))) ** 2)
                       ) == 1


def test_l4_step2_g_below_the_majorant_by_sympy():
    """g <= (1 - x)^(-1/2) iff (1 - bx)^2 <= 1 + bx/a (both sides positive); the difference is
    bx (1/a + 2 - bx), positive on 0 < x < 1, 0 < b < 1."""
    diff = (1 + b * x / a) - (1 - b * x) ** 2
    assert sp.expand(diff - b * x * (1 / a + 2 - b * x)) == 0
    assert sympy_sign(diff.subs(ON_UNIT)) == 1
    assert sympy_sign((1 - b * x).subs(ON_UNIT)) == 1  # so 1 - bx is the positive square root


def test_l4_step3_p_at_most_1_by_sympy():
    """p <= 1 (p = 1/(1 + R)): x = p t, dx = p dt, and the integrand becomes
    1/sqrt(t (t + 1)(1 - p t)) <= 1/sqrt(t (1 - t^2)) on 0 < t < 1, since (1 - p t) - (1 - t)
    = (1 - p) t >= 0 and (t + 1)(1 - t) = 1 - t^2."""
    xt = p * t
    lhs = p / sp.sqrt(xt * (xt + p) * (1 - xt))
    assert sp.simplify(sp.factor(lhs**2 * (t * (t + 1) * (1 - p * t)))) == 1
    on = {p: 1 / (1 + R), t: 1 / (1 + P)}
    assert sympy_sign(((1 - p * t) - (1 - t)).subs(on)) == 1
    assert sp.expand((t + 1) * (1 - t) - (1 - t**2)) == 0


def test_l4_step4_p_above_1_by_sympy():
    """p > 1 (p = 1 + R): x (x + p)(1 - x) - x (1 - x^2) = x (1 - x)(p - 1) > 0 on 0 < x < 1."""
    d = x * (x + p) * (1 - x) - x * (1 - x**2)
    assert sp.expand(d - x * (1 - x) * (p - 1)) == 0
    assert sympy_sign(d.subs({p: 1 + R, x: 1 / (1 + P)})) == 1


def test_l4_conclusion_by_quadrature_at_random_bodies():
    """sqrt(ab) F~(min(p, 1)) < C* by mpmath quadrature of the definition (Eq. 3) at random bodies
    with p = c/b on both sides of 1, against C* = B(1/4, 1/2)/2 from mpmath.beta."""
    rng = random.Random(4)
    with mpmath.workdps(20):
        c_star = mpmath.beta(0.25, 0.5) / 2
        for _ in range(8):
            A, Bv = mpmath.mpf(rng.uniform(0.05, 30)), mpmath.mpf(rng.uniform(0.01, 0.99))
            pv = mpmath.mpf(rng.choice([rng.uniform(1e-4, 1), rng.uniform(1, 20)]))
            u = min(pv, 1)

            def integrand(s, A=A, Bv=Bv, pv=pv):  # x = s^2, 1 - x singular only at u = 1
                xx = s * s
                return 2 * s * (1 - Bv * xx) / mpmath.sqrt(
                    xx * (xx + pv) * (1 - xx) * (1 + Bv * xx / A))

            val = mpmath.quad(integrand, [0, mpmath.sqrt(u) / 2, mpmath.sqrt(u)])
            assert val < c_star, (A, Bv, pv, val)

"""Lemma RB (docs/realbodies.md) machine-checked: at fixed a > 0, 0 < b < 1 and a fixed sign of
c, t = |c/b| -> F_{a,b,c}(t) = int_t^1 omega decreases strictly on (0, 1).

The proof has two pointwise steps, one per sign of c, and each is an identity or a sign that
sympy decides here with every parameter a free positive symbol (so a wrong factor, a lost
square root or a sign slip in the proof makes the test fail). The remaining steps are the
comparison of integrals of positive functions (a strictly smaller integrand on a smaller
interval has a strictly smaller integral), as for lemma L5 and the Krawczyk monotonicity of
``test_judge.py``. A numerical test ties the lemma to the library's F (Carlson, Eq. 5) at
random bodies, as an independent check that the statement itself is the one the atlas uses.
"""

from __future__ import annotations

import random

import sympy as sp

from tests.helpers import sympy_sign

# t = |c/b| in (0, 1) written t = 1 - r (r = 1 - t > 0), tau in (0, 1) written tau = 1/(1 + s)
a, b, r, s, x, t = sp.symbols("a b r s x t", positive=True)
alpha = -a / b  # the branch point alpha = -a/b < 0 (Eq. 3)


def _omega(x: sp.Expr, beta: sp.Expr) -> sp.Expr:
    """omega/dx of Eq. 3, the integrand of F(u) = int_u^1 omega."""
    return (1 - b * x) / (b * sp.sqrt(x * (x - beta) * (1 - x) * (x - alpha)))


def test_rb_c_negative_substitution_by_sympy():
    """c < 0 (beta = t > 0): x = t + (1 - t) tau maps tau in (0, 1) onto (t, 1) and
    omega dx = phi(x) dtau / (b sqrt(tau (1 - tau))) with phi(x) = (1 - bx)/sqrt(x (x - alpha)),
    free of t except through x; dx/dt = 1 - tau > 0; and (ln phi)' = -b/(1 - bx) - 1/(2x)
    - 1/(2(x - alpha)) < 0 on (0, 1) (each term negative: 1 - bx > 0, x > 0, x - alpha > 0).
    So each integrand value phi(x(t, tau)) strictly decreases in t: F(t) strictly decreases."""
    tt = 1 - r
    tau = 1 / (1 + s)
    X = tt + (1 - tt) * tau
    dx_dtau = sp.diff(X, s) / sp.diff(tau, s)
    lhs = _omega(X, tt) * dx_dtau
    phi = (1 - b * X) / sp.sqrt(X * (X - alpha))
    rhs = phi / (b * sp.sqrt(tau * (1 - tau)))
    # omega dx / (phi dtau / (b sqrt(tau(1 - tau)))) == 1 (both sides positive: compare squares)
    assert sp.simplify(sp.factor(lhs**2 / rhs**2)) == 1
    tsym, tau_sym = sp.symbols("t tau", positive=True)
    assert sp.simplify(sp.diff(tsym + (1 - tsym) * tau_sym, tsym) - (1 - tau_sym)) == 0
    # (ln phi)'(x) as the sum of three negative terms
    phix = (1 - b * x) / sp.sqrt(x * (x - alpha))
    dlog = sp.diff(sp.log(phix), x)
    three = -b / (1 - b * x) - 1 / (2 * x) - 1 / (2 * (x - alpha))
    assert sp.simplify(dlog - three) == 0
    # each term's sign on 0 < x < 1, 0 < b < 1: with x = 1/(1 + p), b = 1/(1 + q), p, q > 0
    p, q = sp.symbols("p q", positive=True)
    on = {x: 1 / (1 + p), b: 1 / (1 + q)}
    for term in (-b / (1 - b * x), -1 / (2 * x), -1 / (2 * (x - alpha))):
        assert sympy_sign(term.subs(on)) == -1


def test_rb_c_positive_by_sympy():
    """c > 0 (beta = -t): F(t) = int_t^1 I(x, t) dx, I = omega at beta = -t, positive on
    (t, 1), and dI/dt = -I/(2 (x + t)) < 0: on the shrinking interval (t, 1) the integrand
    strictly decreases in t, so F(t) strictly decreases."""
    I = _omega(x, -t)
    assert sp.simplify(sp.diff(I, t) + I / (2 * (x + t))) == 0
    p, q = sp.symbols("p q", positive=True)
    on = {x: 1 / (1 + p), b: 1 / (1 + q)}
    assert sympy_sign(I.subs(on)) == 1
    assert sympy_sign((-I / (2 * (x + t))).subs(on)) == -1


def test_rb_holds_for_the_library_F_at_random_bodies():
    """The statement itself on the library's F (Carlson form of Eq. 5, at 30 digits): along a
    ladder of t = |c/b| in (0, 1), F strictly decreases, for both signs of c, at random real and
    non-real bodies (0 < b < 1). A failure would mean the atlas's lemma is not about this F."""
    from fractions import Fraction

    from riemann_tre import Parameters
    from riemann_tre.integrals.carlson import F

    rng = random.Random(20261222)
    for _ in range(6):
        A = Fraction(rng.randint(1, 5000), 100)
        B = Fraction(rng.randint(1, 999), 1000)
        for sign in (-1, 1):
            ts = [Fraction(k, 8) for k in range(1, 8)]
            got = [F(Parameters(A, B, sign * B * tv), tv, dps=30) for tv in ts]
            for r1, r2 in zip(got, got[1:]):
                assert r1.value - r2.value > r1.error + r2.error, (A, B, sign, r1, r2)

r"""The paper's quantities, stated once from their definitions, as Arb enclosures.

This module is part of the independent checker's trusted base (:mod:`riemann_tre.judge`): it
imports python-flint and the standard library only, and shares no code with the prover
(:mod:`riemann_tre.certify`). Every function takes Arb balls and returns a ball that contains
the quantity **for every value of the arguments in their balls**; integrals are Arb's rigorous
``acb.integral`` of the integrand as printed, with the parameters as balls (the integrand's
square roots pass Arb's ``analytic`` flag, so that a branch cut near the path is never
crossed unnoticed).

Notation (main text Eq. (3), (5); Sup. Sec. III)
------------------------------------------------
With :math:`\alpha = -a/b`, :math:`\beta = -c/b` and :math:`\eta = b/a`,

.. math::

    \sqrt{ab}\,\omega = \frac{G(x)\,dx}{\sqrt{x(x-\beta)}},\qquad
    G(x) = \frac{1 - bx}{\sqrt{(1-x)(1+\eta x)}}

(:math:`\sqrt{ab}/(b\sqrt{x-\alpha}) = 1/\sqrt{1+\eta x}`), so that
:math:`S(u) = \sqrt{ab}\,F(u) = \int_u^1 G(x)\,dx/\sqrt{x(x-\beta)}` is finite at
:math:`a = \infty` (:math:`\eta = 0`), :math:`h = S + \ln u` (Eq. 5), :math:`h_2 = S|_{\beta=0}
+ \ln u = \int_u^1 (G - 1)\,dx/x` and :math:`h_1 = h - h_2`.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction

import flint

arb = flint.arb
acb = flint.acb

__all__ = ["G", "G_prime", "M", "Q", "S", "S_interval", "c_T", "corner_h1", "corner_h2", "exact",
           "h_prime", "hull", "integral01"]


def exact(q: Fraction | int) -> flint.arb:
    """The ball of the rational ``q`` (exact when dyadic, else one ulp wide)."""
    q = Fraction(q)
    return arb(q.numerator) / q.denominator


def hull(lo: Fraction, hi: Fraction) -> flint.arb:
    """A ball that contains the closed interval ``[lo, hi]``."""
    return exact(lo) if lo == hi else exact(lo).union(exact(hi))


def M(u0: flint.arb) -> flint.arb:
    r""":math:`M(u_0) = 2\ln(1+\sqrt2)/\sqrt{1-u_0} + 2\ln 2` (Sup. Sec. III)."""
    return 2 * (1 + arb(2).sqrt()).log() / (1 - u0).sqrt() + 2 * arb(2).log()


def c_T(a: flint.arb, b: flint.arb, u0: flint.arb) -> flint.arb:
    r"""Theorem 1's scale :math:`b\,e^{-2\pi\sqrt{ab} - M(u_0)}` (Eq. (condgamma))."""
    return b * (-2 * arb.pi() * (a * b).sqrt() - M(u0)).exp()


def G(x: flint.arb, b: flint.arb, eta: flint.arb) -> flint.arb:
    r""":math:`G(x) = (1 - bx)/\sqrt{(1-x)(1+\eta x)}`, the factor :math:`g` of Sup. Sec. III."""
    return (1 - b * x) / ((1 - x) * (1 + eta * x)).sqrt()


def G_prime(lo: Fraction, hi: Fraction, b: flint.arb, eta: flint.arb,
            pieces: int = 8) -> flint.arb:
    r"""A ball containing :math:`G'(x)` for every :math:`x \in [lo, hi]` (:math:`hi < 1`).

    By the mean value theorem it also contains :math:`(G(x) - G(y))/(x - y)` for
    :math:`x \ne y` in the interval, e.g. :math:`(G(x) - 1)/x = (G(x) - G(0))/x` when
    :math:`lo = 0`. The derivative is Arb's (a first-order Taylor series of the formula of
    :func:`G`), on ``pieces`` equal sub-intervals."""
    out = None
    for k in range(pieces):
        piece = hull(lo + (hi - lo) * k / pieces, lo + (hi - lo) * (k + 1) / pieces)
        x = flint.arb_series([piece, 1], prec=2)
        d = ((1 - b * x) / ((1 - x) * (1 + eta * x)).sqrt()).coeffs()[1]
        out = d if out is None else out.union(d)
    assert out is not None
    return out


def Q(x: flint.arb, b: flint.arb, eta: flint.arb) -> flint.arb:
    r""":math:`Q(x) = (G(x) - 1)/x = \frac{(1 - 2b - \eta) + x(b^2 + \eta)}{D(N + D)}`,
    :math:`N = 1 - bx`, :math:`D = \sqrt{(1-x)(1+\eta x)}`, from
    :math:`N^2 - D^2 = x(1 - 2b - \eta) + x^2(b^2 + \eta)` (sympy in
    ``tests/test_judge_steps.py``): no cancellation, continuous at :math:`x = 0` (where it is
    :math:`G'(0)`), for :math:`0 \le x < 1`."""
    N, D = 1 - b * x, ((1 - x) * (1 + eta * x)).sqrt()
    return ((1 - 2 * b - eta) + x * (b * b + eta)) / (D * (N + D))


def integral01(f: Callable[[flint.acb, bool], flint.acb]) -> flint.arb:
    """The real part of Arb's rigorous :math:`\\int_0^1 f`, ``f(t, analytic)`` as
    ``acb.integral`` wants it (a non-finite ball when Arb cannot bound it). The goal is 24
    bits short of the working precision: Arb stops subdividing there, where ball parameters
    keep the result wide anyway (the enclosure is rigorous whatever the goal)."""
    eps = arb(2) ** -(flint.ctx.prec - 24)
    return acb.integral(f, 0, 1, rel_tol=eps, abs_tol=eps, eval_limit=100_000).real


def S(u: flint.arb, b: flint.arb, eta: flint.arb, beta: flint.arb, *,
      u_minus_beta: flint.arb | None = None, lower: str = "u") -> flint.arb:
    r""":math:`S(u) = \sqrt{ab}\,F(u) = \int_u^1 \frac{G(x)\,dx}{\sqrt{x(x-\beta)}}` (Eq. 5).

    Substituting :math:`x = u + (1-u)\sin^2(\pi t/2)`, :math:`t \in [0, 1]`, gives
    :math:`dx/\sqrt{1-x} = \pi\sqrt{1-u}\,\sin(\pi t/2)\,dt` and
    :math:`x - u = (1-u)\sin^2(\pi t/2)`, so the integrand
    :math:`\pi\sqrt{1-u}\sin(\pi t/2)(1-bx)/\sqrt{x(x-\beta)(1+\eta x)}` is analytic at both
    ends. ``lower`` says what :math:`u` is:

    * ``"u"``: :math:`u > \max(0, \beta)`, with :math:`u - \beta` given as ``u_minus_beta``
      when it must not be formed by cancellation (:math:`x - \beta = (u - \beta) + (x - u)`);
    * ``"beta"``: :math:`u = \beta > 0` (a branch point; :math:`\sqrt{x - \beta} =
      \sqrt{1-u}\sin(\pi t/2)` cancels): integrand :math:`\pi(1-bx)/\sqrt{x(1+\eta x)}`;
    * ``"zero"``: :math:`u = 0 > \beta`: integrand :math:`\pi(1-bx)/\sqrt{(x-\beta)(1+\eta x)}`.
    """
    pi = arb.pi()
    if lower == "beta":
        u = beta
    elif lower == "zero":
        u = arb(0)
    w = (1 - u).sqrt()
    d0 = u - beta if u_minus_beta is None else u_minus_beta

    def f(t: flint.acb, analytic: bool) -> flint.acb:
        s = (pi * t / 2).sin()
        xu = (1 - u) * s * s
        x = u + xu
        one_b = 1 - b * x
        if lower == "beta":
            return pi * one_b / (x * (1 + eta * x)).sqrt(analytic=analytic)
        if lower == "zero":
            return pi * one_b / ((x - beta) * (1 + eta * x)).sqrt(analytic=analytic)
        return pi * w * s * one_b / (x * (d0 + xu) * (1 + eta * x)).sqrt(analytic=analytic)

    return integral01(f)


def h_prime(u: flint.arb, b: flint.arb, eta: flint.arb, beta: flint.arb,
            u_minus_beta: flint.arb | None = None) -> flint.arb:
    r""":math:`h'(u) = 1/u - G(u)/\sqrt{u(u-\beta)}` (Sup. Sec. III, the derivative of
    :math:`h = S + \ln u`: the integrand of :math:`S` at its lower end)."""
    d = u - beta if u_minus_beta is None else u_minus_beta
    return 1 / u - G(u, b, eta) / (u * d).sqrt()


def S_interval(lo: Fraction, hi: Fraction, b: flint.arb, eta: flint.arb, beta: flint.arb,
               *, plus_log: bool) -> flint.arb:
    r""":math:`S(u)` (or :math:`h(u) = S(u) + \ln u` with ``plus_log``) for every
    :math:`u \in [lo, hi]`, :math:`\max(0, \beta) < lo`.

    By the fundamental theorem of calculus, :math:`v(u) = v(hi) - \int_u^{hi} v'` with
    :math:`v' = -G/\sqrt{x(x-\beta)}` (:math:`+1/x` for :math:`h`), so
    :math:`v(u) \in v(hi) - [0, hi - lo]\cdot v'([lo, hi])` (mean value of an integral)."""
    H = exact(hi)
    val = S(H, b, eta, beta)
    xs = hull(lo, hi)
    dv = -G(xs, b, eta) / (xs * (xs - beta)).sqrt()
    if plus_log:
        val, dv = val + H.log(), dv + 1 / xs
    if lo == hi:
        return val
    return val - arb(0).union(exact(hi - lo)) * dv


def _E(beta_abs_max: flint.arb, X: flint.arb) -> flint.arb:
    r""":math:`|\beta|(1 + \ln(4X/|\beta|)/2)` at :math:`|\beta|_{max}` (0 when it is 0):
    the bound of :math:`|\int_u^X e|`, :math:`e = \sqrt{x/(x-\beta)} - 1`, of
    :func:`corner_h1`, increasing in :math:`|\beta| < 4eX`."""
    if beta_abs_max.is_zero():
        return arb(0)
    return beta_abs_max * (1 + (4 * X / beta_abs_max).log() / 2)


def corner_h2(X: Fraction, b: flint.arb, eta: flint.arb) -> flint.arb:
    r""":math:`h_2(u)` for every :math:`0 < u \le X`: :math:`h_2(u) = h_2(X) + \int_u^X Q`,
    :math:`Q = (G - 1)/x \in G'([0, X])` (mean value theorem, :math:`G(0) = 1`), so
    :math:`h_2(u) \in h_2(X) + [0, X]\cdot G'([0, X])`, with :math:`h_2(X) = S|_{\beta=0}(X)
    + \ln X`."""
    Xb = exact(X)
    h2X = S(Xb, b, eta, arb(0)) + Xb.log()
    return h2X + arb(0).union(Xb) * G_prime(Fraction(0), X, b, eta)


def corner_h1(X: Fraction, b: flint.arb, eta: flint.arb, beta: flint.arb,
              r: flint.arb) -> flint.arb:
    r""":math:`h_1(u)` for every :math:`|\beta| < u \le X` with :math:`\beta/u \in r`
    (:math:`|\beta|_{max} < X \le 1/2`; a non-finite ball otherwise).

    :math:`h_1 = \int_u^1 G\,d`, :math:`d = 1/\sqrt{x(x-\beta)} - 1/x`, split at :math:`X`
    with :math:`G = 1 + xQ`:

    * :math:`\int_X^1 G\,d = S(X) - S|_{\beta=0}(X)` (two Arb integrals);
    * :math:`\int_u^X d = [2\ln(\sqrt x + \sqrt{x-\beta}) - \ln x]_u^X
      = 2\ln(1 + \sqrt{1-\beta/X}) - 2\ln(1 + \sqrt{1 - \beta/u})`;
    * :math:`\int_u^X xQ\,d = \int_u^X Q\,e`, :math:`e = xd = \sqrt{x/(x-\beta)} - 1` of one
      sign, so it lies in :math:`G'([0, X])\cdot[-E, E]` with
      :math:`|\int_u^X e| \le E = |\beta|(1 + \ln(4X/|\beta|)/2)` (from the antiderivative
      :math:`\sqrt{x(x-\beta)} - x + \beta\ln(\sqrt x + \sqrt{x-\beta})` of :math:`e`).
    """
    Xb = exact(X)
    bmax = arb(abs(beta).upper())
    if not (bmax < Xb and X <= Fraction(1, 2)):
        return arb(0, "inf")
    far = S(Xb, b, eta, beta) - S(Xb, b, eta, arb(0))
    one_r = (1 - r).nonnegative_part()  # r = beta/u <= 1 on the domain
    near = 2 * (1 + (1 - beta / Xb).sqrt()).log() - 2 * (1 + one_r.sqrt()).log()
    E = _E(bmax, Xb)
    rest = G_prime(Fraction(0), X, b, eta) * arb(0, E.upper())
    return far + near + rest

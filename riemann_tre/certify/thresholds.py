r"""Theorem 1 and Sup. Sec. III on cells of :math:`(ab, b)`: the thresholds T(b) of issue 22.

"For ab large enough" made explicit needs each statement on a cell
:math:`\{(a, b) : ab \in [p_0, p_1],\ b \in [b_0, b_1]\}`, which is not a box in
:math:`(a, b)`. The claims here are those of :mod:`.inequalities` without the suffix ``_ab``
(``h_bound``, ``h1_bound``, ``h2_bound``, ``thm1_lower``, ``f_u0``, ``thm1_upper_corrected``),
written in the coordinates :math:`p = ab` and :math:`b` with the enclosures in
:math:`\eta = b/a` of :mod:`.tail`. Everything depends on :math:`(a, b, c)` through

.. math::

    \sqrt{ab} = \sqrt p, \qquad \eta = \frac ba = \frac{b^2}{p}, \qquad
    \beta = -\frac cb = -s\,e^{-2\pi\sqrt p - M(u_0)} \quad (s = c/c_T),

so the cell is a box of :math:`(p, b)` and :math:`s \in [-1, 1]` is Theorem 1's hypothesis;
a wide :math:`a = p/b` costs nothing (in :math:`(a, b)` the product :math:`\sqrt{ab}` of two
wide balls made the branch and bound refine :math:`b` to 1 %). Charts (``X``: the end of the
corner chart, a region key, default 1/10; the covering as in :mod:`.inequalities`: every
:math:`u \in\, ]|\beta|, u_0]` has :math:`u \ge X` or :math:`\rho = |\beta|/u \in [0, 1)`):

``h_bound_ab``, ``h1_bound_ab``
    ``far`` :math:`(p, b, s, u \in [X, u_0])` and ``corner`` :math:`(p, b, s, \rho)`:
    :func:`.tail.h_eta` and :func:`.tail.h_corner_eta`; for :math:`h_1` on ``far`` the explicit
    bound of ``h1_bound_tail`` (:mod:`.steps`), :math:`|h_1| \le \frac{|\beta|}{1-|\beta|/X}
    (\int_X^1 |g-1|x^{-2} + 1/X)`, and at a point the difference of the two Carlson forms.
``h2_bound_ab``
    ``u`` :math:`(p, b, u \in [0, u_0])`: :func:`.tail.h2_eta`.
``thm1_lower_ab``, ``f_u0_ab``, ``thm1_upper_corrected_ab``
    ``c`` :math:`(p, b, s)`: :math:`F = S/\sqrt p` at :math:`|\beta|`, :math:`u_0`,
    :math:`B = e^{-2\pi\sqrt p + M(u_0)}` (:math:`S = h - \ln u`), as the claims of
    :mod:`.inequalities` of the same name.

The independent checker states the same claims in :mod:`riemann_tre.judge.claims_ab`.

>>> ineq = BUILDERS["f_u0_ab"]({"ab": ("100", "300"), "b": ("1/10", "1/5")})
>>> [c.dims for c in ineq.charts]
[('ab', 'b', 's')]
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.certify import tail as tl
from riemann_tre.certify.inequalities import BoxT, Chart, Inequality, balls, parse_region

arb = flint.arb

__all__ = ["AB_CLAIMS", "BUILDERS", "CHARTED"]

#: The claims with a corner chart (region key ``X``).
CHARTED = ("h_bound_ab", "h1_bound_ab", "thm1_lower_ab")
#: The claims of this module.
AB_CLAIMS = ("h_bound_ab", "h1_bound_ab", "h2_bound_ab", "thm1_lower_ab", "f_u0_ab",
             "thm1_upper_corrected_ab")
ONE, ZERO = Fraction(1), Fraction(0)


def _region(region: Mapping[str, Any] | None, charted: bool) -> dict[str, tuple[Fraction,
                                                                                  Fraction]]:
    keys: dict[str, Any] = {"ab": ONE, "b": Fraction(1, 2), "u0": Fraction(1, 2)}
    if charted:
        keys["X"] = Fraction(1, 10)
    R = parse_region(region, keys)
    (p0, _), (b0, b1), (u0, u0_hi) = R["ab"], R["b"], R["u0"]
    if not (p0 > 0 and 0 < b0 and b1 < 1 and u0 == u0_hi and 0 < u0 < 1):
        raise ValueError("need ab > 0, 0 < b < 1 and one point 0 < u0 < 1")
    if charted and not (R["X"][0] == R["X"][1] and 0 < R["X"][0] <= u0):
        raise ValueError("X must be one point with 0 < X <= u0")
    return R


def _where(R: Mapping[str, tuple[Fraction, Fraction]]) -> str:
    return (f"every ab in [{R['ab'][0]}, {R['ab'][1]}] and b in [{R['b'][0]}, {R['b'][1]}] "
            f"(a = ab/b)")


def coordinates(B: Mapping[str, flint.arb], u0: flint.arb
                ) -> tuple[flint.arb, flint.arb, flint.arb]:
    r"""``(sqrt(p), eta, E)`` over the balls: :math:`\sqrt{ab}`, :math:`\eta = b^2/p` and
    :math:`E = c_T/b = e^{-2\pi\sqrt p - M(u_0)}` (so :math:`\beta = -sE`)."""
    p, b = B["ab"], B["b"]
    sp = p.sqrt()
    eta = (b * b / p).nonnegative_part()
    return sp, eta, (-2 * arb.pi() * sp - bx.M(u0)).exp()


def _h_claim(region: Mapping[str, Any] | None, part: str) -> Inequality:
    R = _region(region, True)
    X, u0q = R["X"][0], R["u0"][0]
    cell = {"ab": R["ab"], "b": R["b"], "s": (-ONE, ONE)}
    far = Chart("far", {**cell, "u": (X, u0q)},
                "a = ab/b, c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = u")
    corner = Chart("corner", {**cell, "rho": (ZERO, ONE)},
                   "a = ab/b, c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = |c/b|/rho, u <= X")
    u0, Xb = bx.ball(R["u0"]), bx.exact(X)
    bound = (bx.M(u0) if part == "h" else 2 * (1 + arb(2).sqrt()).log() / (1 - u0).sqrt())

    def value(chart: str, box: BoxT, point: bool) -> flint.arb:
        B = balls(box)
        sp, eta, E = coordinates(B, u0)
        b, beta = B["b"], -B["s"] * E
        if chart == "far":
            if part == "h":
                return tl.h_eta(b, eta, beta, B["u"])
            if point:  # h1 = S_c - S_0 at one point (both Carlson forms tight there)
                return tl.h_eta(b, eta, beta, B["u"]) - tl.h_eta(b, eta, arb(0), B["u"])
            bmax = arb(abs(beta).upper())
            if not bmax < Xb:
                return arb(0, "inf")
            v = bmax / (1 - bmax / Xb) * (tl.tail_bound_eta(b, eta, Xb) + 1 / Xb)
            return arb(0).union(v)  # |h1| <= v
        if point and not B["s"].is_zero() and not B["rho"].is_zero():
            s, rho = B["s"], B["rho"]
            u = abs(s) * E / rho
            if not u < u0:
                return arb(0, "inf")  # not a point of the domain: never a counterexample
            hv = tl.h_eta(b, eta, beta, u, u_minus_beta=E * (abs(s) / rho + s))
            return hv if part == "h" else hv - tl.h_eta(b, eta, arb(0), u)
        return tl.h_corner_eta(b, eta, beta, B["rho"], Xb, part=part)

    name = "h" if part == "h" else "h1"
    bound_s = "M(u0)" if part == "h" else "2 ln(1 + sqrt 2)/sqrt(1 - u0)"
    return Inequality(f"{name}_bound_ab", f"|{name}(u)| <= {bound_s} for |c/b| < u <= u0 and "
                      f"|c| <= b exp(-2 pi sqrt(ab) - M(u0)), {_where(R)} (Sup. Sec. III)",
                      f"|{name}(u)| - {bound_s}", R, (far, corner),
                      lambda ch, box: abs(value(ch, box, False)) - bound,
                      lambda ch, pt: abs(value(ch, pt, True)) - bound)


def _h_bound_ab(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h(u)| \le M(u_0)` on :math:`]|\beta|, u_0]`, :math:`|c| \le c_T`, on a cell
    of :math:`(ab, b)` (module docstring)."""
    return _h_claim(region, "h")


def _h1_bound_ab(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h_1(u)| \le 2\ln(1+\sqrt2)/\sqrt{1-u_0}` on :math:`]|\beta|, u_0]`,
    :math:`|c| \le c_T`, on a cell of :math:`(ab, b)` (module docstring)."""
    return _h_claim(region, "h1")


def _h2_bound_ab(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h_2(u)| \le 2\ln 2` on :math:`]0, u_0]` on a cell of :math:`(ab, b)`
    (:math:`h_2` does not depend on c; module docstring)."""
    R = _region(region, False)
    chart = Chart("u", {"ab": R["ab"], "b": R["b"], "u": (ZERO, R["u0"][0])},
                  "a = ab/b, u = u (any c)")
    u0 = bx.ball(R["u0"])

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        _, eta, _ = coordinates(B, u0)
        lo, hi = box["u"]
        return abs(tl.h2_eta(B["b"], eta, lo, hi)) - 2 * arb(2).log()

    return Inequality("h2_bound_ab", f"|h2(u)| <= 2 ln 2 for 0 < u <= u0, {_where(R)} "
                      "(Sup. Sec. III)", "|h2(u)| - 2 ln 2", R, (chart,), q, q)


def _c_chart(R: Mapping[str, tuple[Fraction, Fraction]]) -> Chart:
    return Chart("c", {"ab": R["ab"], "b": R["b"], "s": (-ONE, ONE)},
                 "a = ab/b, c = s*b*exp(-2*pi*sqrt(ab) - M(u0))")


def _thm1_lower_ab(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`u_S > |c/b|`, i.e. :math:`F(|\beta|) > 2\pi`, for :math:`0 < |c| \le c_T`, on a
    cell of :math:`(ab, b)`: :math:`q = -(h(|\beta|) + M(u_0) - \ln|s|)/\sqrt p` with
    :math:`h(|\beta|)` from the corner at :math:`\rho = 1` and, over a box,
    :math:`-\ln|s| \ge -\ln\max|s|` (as ``thm1_lower`` of :mod:`.inequalities`)."""
    R = _region(region, True)
    u0, Xb = bx.ball(R["u0"]), bx.exact(R["X"][0])

    def q(chart_name: str, box: BoxT, point: bool) -> flint.arb:
        smax = max(abs(box["s"][0]), abs(box["s"][1]))
        if smax == 0:
            return arb(-1)  # c = 0: u_S > 0 = |c/b| holds trivially
        B = balls(box)
        sp, eta, E = coordinates(B, u0)
        hb = tl.h_corner_eta(B["b"], eta, -B["s"] * E, arb(1), Xb)
        ln_s = abs(B["s"]).log() if point else bx.exact(smax).log()
        return -(hb + bx.M(u0) - ln_s) / sp

    return Inequality("thm1_lower_ab", "u_S > |c/b|, i.e. f(|beta|) > |beta| and eps_S > "
                      "arcsin sqrt|c/b|, for 0 < |c| <= b exp(-2 pi sqrt(ab) - M(u0)), "
                      f"{_where(R)} (Theorem 1; Proposition 1, existence)", "2 pi - F(|c/b|)",
                      R, (_c_chart(R),), lambda ch, box: q(ch, box, False),
                      lambda ch, pt: q(ch, pt, True))


def _f_u0_ab(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`f(u_0) < u_0 \iff F(u_0) < 2\pi` for :math:`|c| \le c_T`, on a cell of
    :math:`(ab, b)`: :math:`q = S(u_0)/\sqrt p - 2\pi`, :math:`S = h - \ln u`."""
    R = _region(region, False)
    u0 = bx.ball(R["u0"])

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        sp, eta, E = coordinates(B, u0)
        S = tl.h_eta(B["b"], eta, -B["s"] * E, u0) - u0.log()
        return S / sp - 2 * arb.pi()

    return Inequality("f_u0_ab", "f(u0) < u0, i.e. F(u0) < 2 pi, for |c| <= b exp(-2 pi "
                      f"sqrt(ab) - M(u0)), {_where(R)} (Proposition 1, existence)",
                      "F(u0) - 2 pi", R, (_c_chart(R),), q, q)


def _thm1_upper_corrected_ab(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`u_S < B = e^{-2\pi\sqrt{ab} + M(u_0)}`, i.e. :math:`F(B) < 2\pi` (:math:`F`
    decreasing), on a cell of :math:`(ab, b)`. Where :math:`B > 1` the bound holds
    (:math:`q = -2\pi`); where :math:`B < X = 1/10`, :math:`F(B) - 2\pi = (h(B) - M)/\sqrt p`
    with :math:`h(B)` from the corner at :math:`\rho = |\beta|/B = |s|e^{-2M}`; else the
    Carlson form at the ball of :math:`B` (where the ball straddles 1, at its lower end: F
    decreases; no lower bound there, so never a counterexample)."""
    R = _region(region, False)
    u0, Xb = bx.ball(R["u0"]), bx.exact(Fraction(1, 10))
    two_pi = 2 * arb.pi()

    def q(chart_name: str, box: BoxT, point: bool) -> flint.arb:
        B = balls(box)
        sp, eta, E = coordinates(B, u0)
        M = bx.M(u0)
        beta = -B["s"] * E
        u = (-2 * arb.pi() * sp + M).exp()
        if u > 1:
            return -two_pi
        if u < Xb:
            hB = tl.h_corner_eta(B["b"], eta, beta, abs(B["s"]) * (-2 * M).exp(), Xb)
            return (hB - M) / sp
        if not u < 1:
            if point:
                return arb(0, "inf")
            u = arb(u.lower())
        S = tl.h_eta(B["b"], eta, beta, u, u_minus_beta=u + B["s"] * E) - u.log()
        return S / sp - two_pi

    return Inequality("thm1_upper_corrected_ab", "u_S < exp(-2 pi sqrt(ab) + M(u0)), i.e. eps_S "
                      "< arcsin(exp(-pi sqrt(ab) + m/2)), for |c| < b exp(-2 pi sqrt(ab) - "
                      f"M(u0)), {_where(R)} (Proposition 1; Theorem 1 corrected)",
                      "F(exp(-2 pi sqrt(ab) + M(u0))) - 2 pi", R, (_c_chart(R),),
                      lambda ch, box: q(ch, box, False), lambda ch, pt: q(ch, pt, True))


BUILDERS: dict[str, Callable[[Mapping[str, Any] | None], Inequality]] = {
    "h_bound_ab": _h_bound_ab,
    "h1_bound_ab": _h1_bound_ab,
    "h2_bound_ab": _h2_bound_ab,
    "thm1_lower_ab": _thm1_lower_ab,
    "f_u0_ab": _f_u0_ab,
    "thm1_upper_corrected_ab": _thm1_upper_corrected_ab,
}

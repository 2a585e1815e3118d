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

``h_bound_tail_edge``, ``h1_bound_tail_edge``, ``h2_bound_tail_edge``
    The tails :math:`ab \ge T` of :mod:`.steps` (:math:`a = \infty` included) on b
    intervals that may end at 0 or 1 (``_tail``).

**The limits b -> 0 and b -> 1.** A b interval may end at 0 or at 1 (never a point there).
Every enclosure used is continuous in :math:`b \in [0, 1]` at fixed :math:`(p, s, u)`
(:math:`G = (1 - bx)/\sqrt{(1-x)(1+\eta x)}` with :math:`\eta = b^2/p`, the Carlson form of
:func:`.tail.h_eta`, the corner decomposition, which needs only :math:`0 \le 1 - bx \le 1`:
:func:`corner_enclosure`), so an upper bound of :math:`q` over a box with :math:`b \in
[0, 1/1000]` holds at every body with :math:`0 < b \le 1/1000` (and likewise at
:math:`b \to 1`). Where the statement's margin vanishes in the limit (:math:`|h_2| \le 2\ln
2` at :math:`b = \eta = 0`, :math:`u \to 0`: :math:`h_2 \to 2\ln 2 - 2b`) no box proof can
reach it.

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
    (p0, _), (u0, u0_hi) = R["ab"], R["u0"]
    if not (p0 > 0 and u0 == u0_hi and 0 < u0 < 1):
        raise ValueError("need ab > 0 and one point 0 < u0 < 1")
    _b_ok(R["b"])
    if charted and not (R["X"][0] == R["X"][1] and 0 < R["X"][0] <= u0):
        raise ValueError("X must be one point with 0 < X <= u0")
    return R


def _b_ok(b: tuple[Fraction, Fraction]) -> None:
    """``0 < b < 1``, or an interval with the end 0 or 1 (the limits b -> 0, b -> 1: every
    enclosure here is continuous there, and a box containing the limit bounds q at every
    body of it)."""
    b0, b1 = b
    if not (0 <= b0 and b1 <= 1 and (0 < b0 < 1 and 0 < b1 < 1 or b0 < b1)):
        raise ValueError("need 0 < b < 1 (b = 0 or 1 only as the end of an interval)")


def corner_enclosure(b: flint.arb, eta: flint.arb, beta: flint.arb, rho: flint.arb, X: flint.arb,
           part: str = "h") -> flint.arb:
    r""":func:`.tail.h_corner_eta` for :math:`0 \le b \le 1` (the chart's ``b`` lies in
    [0, 1]; :func:`.tail.h_corner_eta` asks for :math:`0 < b < 1`): the decomposition of
    :func:`.boxes.h_corner` needs only :math:`0 \le 1 - bx \le 1` on [0, 1] (the bound
    :func:`.tail.tail_bound_eta`) and :math:`|\beta| < X`; every piece is continuous at
    :math:`b = 0` and :math:`b = 1`."""
    if not (eta >= 0 and X > 0):
        return arb(0, "inf")
    bmax = arb(abs(beta).upper())
    if not bmax < X:
        return arb(0, "inf")
    zero = arb(0)
    Q = tl.Q_eta(zero.union(X), b, eta)
    return bx.corner_sum(beta, rho, X, Q, tl.h_eta(b, eta, zero, X),
                         tl.tail_bound_eta(b, eta, X), part)


def _where(R: Mapping[str, tuple[Fraction, Fraction]]) -> str:
    return (f"every ab in [{R['ab'][0]}, {R['ab'][1]}] and b in [{R['b'][0]}, {R['b'][1]}] "
            f"(a = ab/b)")


def cell_balls(box: BoxT) -> dict[str, flint.arb]:
    """The balls of a box, ``b`` intersected with [0, 1] (where the chart's b lies: the ball
    of [0, 1/1000] reaches below 0 by its rounding)."""
    B = balls(box)
    B["b"] = B["b"].intersection(arb(0).union(arb(1)))
    return B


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
        B = cell_balls(box)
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
        return corner_enclosure(b, eta, beta, B["rho"], Xb, part=part)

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
        B = cell_balls(box)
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
        B = cell_balls(box)
        sp, eta, E = coordinates(B, u0)
        hb = corner_enclosure(B["b"], eta, -B["s"] * E, arb(1), Xb)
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
        B = cell_balls(box)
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
        B = cell_balls(box)
        sp, eta, E = coordinates(B, u0)
        M = bx.M(u0)
        beta = -B["s"] * E
        u = (-2 * arb.pi() * sp + M).exp()
        if u > 1:
            return -two_pi
        if u < Xb:
            hB = corner_enclosure(B["b"], eta, beta, abs(B["s"]) * (-2 * M).exp(), Xb)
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


# ----------------------------------------------------------------------------------------
# The tail ab >= T on b intervals that may end at b = 0 or b = 1
# ----------------------------------------------------------------------------------------
def _tail(region: Mapping[str, Any] | None, part: str) -> Inequality:
    r"""The tails of ``h_bound_tail``, ``h1_bound_tail``, ``h2_bound_tail`` (:mod:`.steps`)
    for a b interval that may end at 0 or 1 (the limits :math:`b \to 0`, :math:`b \to 1`,
    :func:`corner`): charts :math:`(b, \eta \in [0, b_1^2/T], \beta \in [-B, B])` with
    :math:`B = 10^{-k} \ge e^{-2\pi\sqrt T - M(u_0)}` (:func:`.tail.beta_cap`), which contain
    every :math:`(a, c)` with :math:`ab \ge T` (:math:`a = \infty` included) and
    :math:`|c| \le c_T`, and ``u`` (:math:`[X, u_0]`) or :math:`\rho = |\beta|/u \in [0, 1]`
    for ``h``, ``h1``; ``u`` in :math:`[0, u_0]` for ``h2`` (any c)."""
    keys: dict[str, Any] = {"b": Fraction(1, 2), "ab_min": Fraction(1000), "u0": Fraction(1, 2),
                            "X": Fraction(1, 10)}
    if part == "h2":
        keys.pop("X")
    R = parse_region(region, keys)
    _b_ok(R["b"])
    for k in keys:
        if k != "b" and R[k][0] != R[k][1]:
            raise ValueError(f"{k} must be one point")
    T, u0q = R["ab_min"][0], R["u0"][0]
    if not (T > 0 and 0 < u0q < 1):
        raise ValueError("need ab_min > 0 and 0 < u0 < 1")
    dims = {"b": R["b"], "eta": (ZERO, R["b"][1] ** 2 / T)}
    u0 = bx.ball(R["u0"])
    b_txt = f"b in [{R['b'][0]}, {R['b'][1]}]"
    if part == "h2":
        chart = Chart("u", {**dims, "u": (ZERO, u0q)}, "a = b/eta, u = u (any c)")

        def q2(chart_name: str, box: BoxT) -> flint.arb:
            B = cell_balls(box)
            lo, hi = box["u"]
            return abs(tl.h2_eta(B["b"], B["eta"].nonnegative_part(), lo, hi)) - 2 * arb(2).log()

        return Inequality("h2_bound_tail_edge", f"|h2(u)| <= 2 ln 2 for 0 < u <= u0, every ab >= "
                          f"{T} (a = infinity included) and {b_txt}", "|h2(u)| - 2 ln 2", R,
                          (chart,), q2, q2)
    Bcap = tl.beta_cap(T, u0q)
    dims["beta"] = (-Bcap, Bcap)
    X = R["X"][0]
    far = Chart("far", {**dims, "u": (X, u0q)}, "a = b/eta, c = -b*beta, u = u")
    corner_chart = Chart("corner", {**dims, "rho": (ZERO, ONE)},
                         "a = b/eta, c = -b*beta, u = |beta|/rho, u <= X")
    Xb = bx.exact(X)
    bound = bx.M(u0) if part == "h" else 2 * (1 + arb(2).sqrt()).log() / (1 - u0).sqrt()

    def q(chart: str, box: BoxT) -> flint.arb:
        B = cell_balls(box)
        b, eta, beta = B["b"], B["eta"].nonnegative_part(), B["beta"]
        if chart == "far" and part == "h":
            return abs(tl.h_eta(b, eta, beta, B["u"])) - bound
        if chart == "far":  # the explicit bound of h1_bound_tail (module docstring)
            bmax = arb(abs(beta).upper())
            if not bmax < Xb:
                return arb(0, "inf")
            return bmax / (1 - bmax / Xb) * (tl.tail_bound_eta(b, eta, Xb) + 1 / Xb) - bound
        return abs(corner_enclosure(b, eta, beta, B["rho"], Xb, part=part)) - bound

    name = "h" if part == "h" else "h1"
    bound_s = "M(u0)" if part == "h" else "2 ln(1 + sqrt 2)/sqrt(1 - u0)"
    return Inequality(f"{name}_bound_tail_edge", f"|{name}(u)| <= {bound_s} for |c/b| < u <= u0, "
                      f"every ab >= {T} (a = infinity included), {b_txt} and |c/b| <= {Bcap} "
                      f"(which contains |c| <= b exp(-2 pi sqrt(ab) - M(u0)) for all those ab)",
                      f"|{name}(u)| - {bound_s}", R, (far, corner_chart), q, q)


def _h_bound_tail_edge(region: Mapping[str, Any] | None) -> Inequality:
    """``h_bound_tail`` on a b interval that may end at 0 or 1 (``_tail``)."""
    return _tail(region, "h")


def _h1_bound_tail_edge(region: Mapping[str, Any] | None) -> Inequality:
    """``h1_bound_tail`` on a b interval that may end at 0 or 1 (``_tail``)."""
    return _tail(region, "h1")


def _h2_bound_tail_edge(region: Mapping[str, Any] | None) -> Inequality:
    """``h2_bound_tail`` on a b interval that may end at 0 or 1 (``_tail``)."""
    return _tail(region, "h2")


BUILDERS: dict[str, Callable[[Mapping[str, Any] | None], Inequality]] = {
    "h_bound_tail_edge": _h_bound_tail_edge,
    "h1_bound_tail_edge": _h1_bound_tail_edge,
    "h2_bound_tail_edge": _h2_bound_tail_edge,
    "h_bound_ab": _h_bound_ab,
    "h1_bound_ab": _h1_bound_ab,
    "h2_bound_ab": _h2_bound_ab,
    "thm1_lower_ab": _thm1_lower_ab,
    "f_u0_ab": _f_u0_ab,
    "thm1_upper_corrected_ab": _thm1_upper_corrected_ab,
}

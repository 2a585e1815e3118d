r"""The checker's statements of Theorem 1 and Sup. Sec. III on cells of :math:`(ab, b)`.

The thresholds T(b) of issue 22 state the claims of :mod:`.claims_h` on a cell
:math:`\{ab \in [p_0, p_1],\ b \in [b_0, b_1]\}` (suffix ``_ab``: region and chart key ``ab``
for :math:`p = ab`, ``b``, ``s = c/c_T``) and the tails :math:`ab \ge T` on b intervals that
may end at 0 or 1 (suffix ``_tail_edge``). From the definitions (:mod:`.omega`) everything
depends on :math:`(a, b, c)` only through

.. math::

    \sqrt{ab} = \sqrt p, \qquad \eta = \frac ba = \frac{b^2}{p}, \qquad
    \beta = -\frac cb = -s\,e^{-2\pi\sqrt p - M(u_0)}

(:func:`.omega.c_T`), so each ``q`` is the one of :mod:`.claims_h` with these balls, and the
enclosures are those of :mod:`.claims_h` (:func:`.claims_h.h_interval`,
:func:`.claims_h.corner_h`, :func:`.claims_h.h2_interval`, :func:`.claims_h.h_at`). Charts and
their covering are those of :mod:`.claims_h` with :math:`p` for :math:`a`: ``far``
(:math:`u \in [X, u_0]`) and ``corner`` (:math:`\rho = |\beta|/u \in [0, 1]`) for h and h1,
``u`` (:math:`u \in [0, u_0]`) for h2, ``c`` (:math:`s \in [-1, 1]`) for the bounds on
:math:`u_S`; the tails in :math:`(b, \eta, \beta)` as :mod:`.claims_h`'s.

**b -> 0 and b -> 1.** ``b`` lies in ]0, 1[ or is an interval ending at 0 or 1. G, S and the
corner's pieces are continuous in :math:`b \in [0, 1]` at fixed :math:`(p, s, u)` (the corner
needs only :math:`0 \le 1 - bx \le 1`), so a bound over the closed box bounds every body in it.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction

import flint

from riemann_tre.judge import omega as om
from riemann_tre.judge.claims_h import (
    _h1_bound,
    _q,
    balls,
    beta_cap,
    corner_h,
    h2_interval,
    h_at,
    h_interval,
    where,
)
from riemann_tre.judge.spec import Box, Interval, Region, Spec, point_of, register

arb = flint.arb
ONE, ZERO = Fraction(1), Fraction(0)
UNIT = arb(0).union(arb(1))
CORNER_X_UPPER = Fraction(1, 10)  # thm1_upper_corrected: the corner below B = 1/10
Charts = dict[str, dict[str, Interval]]


def unit_balls(box: Box) -> dict[str, flint.arb]:
    """The balls of a box, ``b`` intersected with [0, 1], where every chart's b lies (the
    ball of [0, 1/1000] reaches below 0 by its rounding)."""
    B = balls(box)
    B["b"] = B["b"].intersection(UNIT)
    return B


def cell_balls(R: Region, B: dict[str, flint.arb]) -> tuple[flint.arb, flint.arb, flint.arb,
                                                            flint.arb]:
    r"""``(sqrt(p), eta, E, u0)``: :math:`\sqrt{ab}`, :math:`\eta = b^2/p`,
    :math:`E = c_T/b = e^{-2\pi\sqrt p - M(u_0)}` over the balls (:math:`\beta = -sE`)."""
    u0 = om.hull(*R["u0"])
    sp = B["ab"].sqrt()
    eta = (B["b"] * B["b"] / B["ab"]).nonnegative_part()
    return sp, eta, (-2 * arb.pi() * sp - om.M(u0)).exp(), u0


def _eta_beta(R: Region, B: dict[str, flint.arb]) -> tuple[flint.arb, flint.arb]:
    """``(eta, beta)`` on a cell (keys ab, b, s) or in a tail (keys b, eta, beta); beta is
    0 where the chart has no c (h2)."""
    if "eta" in B:
        return B["eta"].nonnegative_part(), B.get("beta", arb(0))
    _, eta, E, _ = cell_balls(R, B)
    return eta, (-B["s"] * E if "s" in B else arb(0))


def b_ok(b: Interval) -> None:
    """``0 < b < 1``, or an interval ending at 0 or 1 (module docstring)."""
    b0, b1 = b
    if not (0 <= b0 and b1 <= 1 and (0 < b0 < 1 and 0 < b1 < 1 or b0 < b1)):
        raise ValueError("need 0 < b < 1 (b = 0 or 1 only as the end of an interval)")


def _check(R: Region, charted: bool) -> None:
    u0 = point_of(R, "u0")
    b_ok(R["b"])
    if not (R["ab"][0] > 0 and 0 < u0 < 1):
        raise ValueError("need ab > 0, 0 < u0 < 1")
    if charted and not 0 < point_of(R, "X") <= u0:
        raise ValueError("need 0 < X <= u0")


def _cell(R: Region, charted: bool = False) -> dict[str, Interval]:
    _check(R, charted)
    return {"ab": R["ab"], "b": R["b"], "s": (-ONE, ONE)}


def _tail_dims(R: Region, with_beta: bool = True) -> dict[str, Interval]:
    r""":math:`(b, \eta \in [0, b_1^2/T], \beta \in [-B, B])`, :math:`B` the smallest power
    of ten :math:`\ge e^{-2\pi\sqrt T - M(u_0)}` (:func:`.claims_h.beta_cap`): every
    :math:`(a, c)` with :math:`ab \ge T` (:math:`a = \infty` included) and :math:`|c| \le
    c_T` has :math:`\eta = b^2/(ab) \le b_1^2/T` and :math:`|\beta| \le B`."""
    T, u0 = point_of(R, "ab_min"), point_of(R, "u0")
    b_ok(R["b"])
    if not (T > 0 and 0 < u0 < 1):
        raise ValueError("need ab_min > 0, 0 < u0 < 1")
    dims = {"b": R["b"], "eta": (ZERO, R["b"][1] ** 2 / T)}
    if with_beta:
        Bc = beta_cap(T, om.M(om.exact(u0)))
        dims["beta"] = (-Bc, Bc)
    return dims


def _far_corner(d: dict[str, Interval], R: Region) -> Charts:
    return {"far": {**d, "u": (point_of(R, "X"), point_of(R, "u0"))},
            "corner": {**d, "rho": (ZERO, ONE)}}


def d_of(lo: Fraction, hi: Fraction, beta: flint.arb) -> flint.arb:
    r""":math:`d(x) = 1/\sqrt{x(x-\beta)} - 1/x` (Sup. Sec. III) for every
    :math:`x \in [lo, hi]`, :math:`lo > \max(0, \beta)`, without cancellation:
    :math:`x - \sqrt{x(x-\beta)} = \sqrt x\,\beta/(\sqrt x + \sqrt{x-\beta})` gives
    :math:`d = \beta/D(x)`, :math:`D = x\sqrt{x-\beta}\,(\sqrt x + \sqrt{x-\beta})`.
    :math:`D` increases in :math:`x` for each :math:`\beta`, so it lies between its values at
    the two ends (a product of wide balls would not keep its sign)."""
    def D(x: flint.arb) -> flint.arb:
        rxb = (x - beta).sqrt()
        return x * rxb * (x.sqrt() + rxb)

    return beta / D(om.exact(lo)).union(D(om.exact(hi)))


def h1_far(lo: Fraction, hi: Fraction, b: flint.arb, eta: flint.arb,
           beta: flint.arb) -> flint.arb:
    r""":math:`h_1(u)` for every :math:`u \in [lo, hi]`: :math:`h_1' = -G\,d`, so
    :math:`h_1(u) \in h_1(hi) + [0, hi - lo]\cdot(G d)([lo, hi])` (as
    :func:`.claims_h.h1_interval`, with :func:`d_of` for d)."""
    Hi = om.exact(hi)
    v = om.S(Hi, b, eta, beta) - om.S(Hi, b, eta, arb(0))
    if lo == hi:
        return v
    return (v + arb(0).union(om.exact(hi - lo)) * om.G(om.hull(lo, hi), b, eta)
            * d_of(lo, hi, beta))


# ----------------------------------------------------------------------------------------
# |h| <= M(u0), |h1| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0), |h2| <= 2 ln 2: cells and tails
# ----------------------------------------------------------------------------------------
def _h_value(R: Region, chart: str, box: Box, part: str, at_point: bool) -> flint.arb:
    B = unit_balls(box)
    b, (eta, beta) = B["b"], _eta_beta(R, B)
    if chart == "far":
        lo, hi = box["u"]
        return (h1_far(lo, hi, b, eta, beta) if part == "h1"
                else h_interval(lo, hi, b, eta, beta))
    if at_point and "s" in B and not beta.is_zero() and not B["rho"].is_zero():
        # a point of a cell (the tails' points are claims_h's: the corner enclosure)
        babs = abs(beta)
        u = babs / B["rho"]
        if not (u <= om.hull(*R["u0"]) and u > babs):
            return arb(0, "inf")  # not a point of the domain: never a counterexample
        hv = h_at(u, b, eta, beta, babs * (1 / B["rho"] + (1 if beta < 0 else -1)))
        return hv - (om.S(u, b, eta, arb(0)) + u.log()) if part == "h1" else hv
    return corner_h(point_of(R, "X"), b, eta, beta, B["rho"], part)


def _cell_where(R: Region, keys: tuple[str, ...]) -> str:
    return f"every ab and b of the region (a = ab/b); {where(R, keys)}"


def _tail_edge_text(R: Region, what: str) -> str:
    Bc = beta_cap(point_of(R, "ab_min"), om.M(om.exact(point_of(R, "u0"))))
    return (f"{what}, every ab >= ab_min (a = infinity included) and every |c| <= b exp(-2 pi "
            f"sqrt(ab) - M(u0)) (contained in |c/b| <= {_q(Bc)}), every b of the region "
            f"(b = 0 and b = 1 as limits) (Sup. Sec. III); "
            + where(R, ("b", "ab_min", "u0", "X")))


def _register_h(part: str, lhs: str, lhs_tail: str, defn: str, ref: str, ref_tail: str) -> None:
    """The cell and tail-edge specs of one of |h| <= M(u0), |h1| <= 2 ln(1 + sqrt 2)/..."""
    def q(R: Region, ch: str, box: Box, at_point: bool = False) -> flint.arb:
        u0 = om.hull(*R["u0"])
        bound = _h1_bound(u0) if part == "h1" else om.M(u0)
        return abs(_h_value(R, ch, box, part, at_point)) - bound

    def point(R: Region, ch: str, pt: Box) -> flint.arb:
        return q(R, ch, pt, True)

    register(Spec(f"{part}_bound_ab", ref, lambda R: (
        f"{lhs} for |c/b| < u <= u0 and |c| <= b exp(-2 pi sqrt(ab) - M(u0)), {defn}, "
        + _cell_where(R, ("ab", "b", "u0", "X"))),
        lambda R: _far_corner(_cell(R, True), R), q, point))
    register(Spec(f"{part}_bound_tail_edge", ref_tail,
                  lambda R: _tail_edge_text(R, f"{lhs_tail} for |c/b| < u <= u0"),
                  lambda R: _far_corner(_tail_dims(R), R), q, point))


_register_h("h", "|h_{a,b,c}(u)| <= M(u0)", "|h(u)| <= M(u0)",
            "h = sqrt(ab) F(u) + ln u (Eq. (5), Sup. Sec. III)",
            "Sup. Sec. III, Eq. (5); Theorem 1 (for ab large enough)",
            "Theorem 1 (for ab large enough); Sup. Sec. III")
_register_h("h1", "|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0)",
            "|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0)", "h1 = h - h2 (Sup. Sec. III)",
            "Sup. Sec. III (for ab large enough)", "Sup. Sec. III (for ab large enough)")


def _h2_q(R: Region, ch: str, box: Box) -> flint.arb:
    B = unit_balls(box)
    lo, hi = box["u"]
    return abs(h2_interval(lo, hi, B["b"], _eta_beta(R, B)[0])) - 2 * arb(2).log()


def _h2_charts(R: Region) -> Charts:
    _check(R, False)
    return {"u": {"ab": R["ab"], "b": R["b"], "u": (ZERO, point_of(R, "u0"))}}


H2 = "|h2(u)| <= 2 ln 2 for 0 < u <= u0"
register(Spec(
    "h2_bound_ab", "Sup. Sec. III (for ab large enough)",
    lambda R: (f"{H2}, h2(u) = int_u^1 (g(x) - 1)/x dx (Sup. Sec. III), "
               + _cell_where(R, ("ab", "b", "u0"))),
    _h2_charts, _h2_q, _h2_q))
register(Spec(
    "h2_bound_tail_edge", "Sup. Sec. III (for ab large enough)",
    lambda R: (f"{H2}, every ab >= ab_min (a = infinity included) and every b of the region "
               f"(b = 0 and b = 1 as limits) (Sup. Sec. III); {where(R, ('b', 'ab_min', 'u0'))}"),
    lambda R: {"u": {**_tail_dims(R, with_beta=False), "u": (ZERO, point_of(R, "u0"))}},
    _h2_q, _h2_q))


# ----------------------------------------------------------------------------------------
# Theorem 1 / Proposition 1: u_S through F at explicit points (F decreases)
# ----------------------------------------------------------------------------------------
def _thm1_lower_q(R: Region, box: Box, at_point: bool) -> flint.arb:
    r""":math:`q = 2\pi - F(|\beta|) = -(h(|\beta|) + M(u_0) - \ln|s|)/\sqrt p`, from
    :math:`\ln|\beta| = \ln|s| - 2\pi\sqrt p - M(u_0)`; over a box :math:`-\ln|s| \ge
    -\ln\max|s|`; at :math:`c = 0` the statement :math:`u_S > 0` holds (q := -1)."""
    smax = max(abs(box["s"][0]), abs(box["s"][1]))
    if smax == 0:
        return arb(-1)
    B = unit_balls(box)
    sp, eta, E, u0 = cell_balls(R, B)
    beta = -B["s"] * E
    if at_point:  # u = |beta|: u - beta is 0 (c < 0, a branch point) or 2|beta| exactly
        babs = abs(beta)
        hb = h_at(babs, B["b"], eta, beta, arb(0) if beta > 0 else 2 * babs)
    else:
        hb = corner_h(point_of(R, "X"), B["b"], eta, beta, arb(1))
    return -(hb + om.M(u0) - om.exact(smax).log()) / sp


def _f_u0_q(R: Region, box: Box, at_point: bool) -> flint.arb:
    B = unit_balls(box)
    sp, eta, E, u0 = cell_balls(R, B)
    return om.S(u0, B["b"], eta, -B["s"] * E) / sp - 2 * arb.pi()


def _upper_q(R: Region, box: Box, lower_bound: bool) -> flint.arb:
    r""":math:`F(B) - 2\pi`, :math:`B = e^{-2\pi\sqrt p + M(u_0)}`; :math:`B - \beta = B +
    sE \ge 0`. Where :math:`B > 1` the bound :math:`u_S < B` holds (:math:`-2\pi`); over a box
    with :math:`B < 1/10`, :math:`F(B) - 2\pi = (h(B) - M)/\sqrt p` with :math:`h(B)` from the
    corner at :math:`\rho = |\beta|/B = |s|e^{-2M}`; otherwise :math:`S/\sqrt p - 2\pi` at the
    lower end of the ball of :math:`B` (F decreases; there is no lower bound from it, so at a
    point only where the ball of B lies below 1)."""
    Bl = unit_balls(box)
    sp, eta, E, u0 = cell_balls(R, Bl)
    M = om.M(u0)
    u = (-2 * arb.pi() * sp + M).exp()
    two_pi = 2 * arb.pi()
    if u > 1:
        return -two_pi
    beta = -Bl["s"] * E
    if not lower_bound and u < om.exact(CORNER_X_UPPER):
        hB = corner_h(CORNER_X_UPPER, Bl["b"], eta, beta, abs(Bl["s"]) * (-2 * M).exp())
        return (hB - M) / sp
    if not u < 1 or not lower_bound:
        if lower_bound:
            return arb(0, "inf")
        u = arb(u.lower())  # F decreases: F(min(B, 1)) <= F(lower end of the ball of B)
    return om.S(u, Bl["b"], eta, beta, u_minus_beta=u + Bl["s"] * E) / sp - two_pi


def _register_c(cid: str, ref: str, text: str, charted: bool,
                q: Callable[[Region, Box, bool], flint.arb]) -> None:
    keys = ("ab", "b", "u0", "X") if charted else ("ab", "b", "u0")
    register(Spec(cid, ref, lambda R: f"{text}, " + _cell_where(R, keys),
                  lambda R: {"c": _cell(R, charted)},
                  lambda R, ch, box: q(R, box, False), lambda R, ch, pt: q(R, pt, True)))


_register_c("thm1_lower_ab", "Theorem 1, Eq. (4); Proposition 1 (existence; for ab large enough)",
            "u_S > |c/b|, i.e. F(|c/b|) > 2 pi, f(|beta|) > |beta| and eps_S > arcsin "
            "sqrt|c/b|, for 0 < |c| <= b exp(-2 pi sqrt(ab) - M(u0)) (Theorem 1; "
            "Proposition 1, existence)", True, _thm1_lower_q)
_register_c("f_u0_ab", "Proposition 1 (existence; for ab large enough)",
            "f(u0) < u0, i.e. F(u0) < 2 pi, for |c| <= b exp(-2 pi sqrt(ab) - M(u0)) "
            "(Proposition 1, existence)", False, _f_u0_q)
_register_c("thm1_upper_corrected_ab", "Theorem 1, Eq. (4); Proposition 1 (for ab large enough)",
            "u_S < exp(-2 pi sqrt(ab) + M(u0)), i.e. F(exp(-2 pi sqrt(ab) + M(u0))) < 2 pi "
            "(Proposition 1; Theorem 1 corrected: eps_S < arcsin(exp(-pi sqrt(ab) + m/2))) "
            "for |c| <= b exp(-2 pi sqrt(ab) - M(u0))", False, _upper_q)

#: The claims this module states.
CLAIMS = ("h_bound_ab", "h1_bound_ab", "h2_bound_ab", "thm1_lower_ab", "f_u0_ab",
          "thm1_upper_corrected_ab", "h_bound_tail_edge", "h1_bound_tail_edge",
          "h2_bound_tail_edge")

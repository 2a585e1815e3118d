r"""The checker's statements of the Monster flip (main text Eq. (7), Sup. Sec. V) and Fig. 8.

From the definitions with :mod:`.omega`: :math:`\sqrt{ab}\,\omega = G\,dx/\sqrt{x(x-\beta)}`,
:math:`S(u) = \sqrt{ab}\int_u^1\omega`, :math:`x_i = 0` (c > 0) or :math:`\beta` (c < 0),
:math:`\sqrt{ab}\,\tilde F(u) = \sqrt{ab}\int_{x_i}^u\omega = S(x_i) - S(u)`, the two-branch
integral :math:`T(u) = \int_{x_i}^u dx/\sqrt{x(x-\beta)} = 2\,\mathrm{asinh}\sqrt{u/|\beta|}`
(c > 0) or :math:`2\,\mathrm{acosh}\sqrt{u/\beta}` (c < 0), :math:`\tilde h = \sqrt{ab}\,\tilde F
- T` (Sup. Sec. V), :math:`Q = (G-1)/x`, :math:`\rho = |\beta|/u`, :math:`\eta = b/a`. Closed
forms are proved by sympy in ``tests/test_judge_flip.py``.

**L1 (checked here).** :math:`\tilde h(u) = \int_{x_i}^u Q\,w`, :math:`w = \sqrt{x/(x-\beta)} > 0`:
:math:`|\tilde h(u)| \le \sup_{[0,u]}|Q|\,I(u)`, :math:`I = \int_{x_i}^u w = u\,i_\pm(\rho)`,
:math:`i_+ = \sqrt{1+\rho} - \rho\,\mathrm{asinh}\,\rho^{-1/2} \le 1` (:math:`w \le 1`),
:math:`i_- = \sqrt{1-\rho} + \rho\,\mathrm{acosh}\,\rho^{-1/2} \le 1 + f(\rho)`,
:math:`f = \rho\ln(2/\sqrt\rho)` increasing on [0, 1] (:math:`\mathrm{acosh}\,y \le \ln 2y`,
:math:`f' \ge \ln 2 - 1/2`). :math:`(1-bx)^2 - D^2 = x(1-2b-\eta) + x^2(b^2+\eta)`,
:math:`D = \sqrt{(1-x)(1+\eta x)}`, gives :math:`Q = (1-2b-\eta+(b^2+\eta)x)/(D(1-bx+D))`, and
:math:`Q \ge 0` when :math:`1-2b-\eta > 0` (Arb); then on :math:`u \in [u_1, u_2] \subset
[1/2, 1]`: :math:`0 \le \tilde h(u) \le \tilde h(1/2) + \sup w\,(h_2(1/2) - h_2(u_2))`,
:math:`h_2(v) = \int_v^1 Q = S|_{\beta=0}(v) + \ln v`.

**L2 (hand).** :math:`(\ln G)' = -\frac{b}{1-bx} + \frac1{2(1-x)} - \frac{\eta}{2(1+\eta x)}
\ge \kappa = \frac12 - \frac{b}{1-b} - \frac\eta2` on [0, 1) term by term: G increases when
:math:`\kappa > 0` (Arb).

**L3 (hand).** c > 0, :math:`p = c/b`. :math:`\tilde F` is continuous, strictly increasing,
:math:`\tilde F(0) = 0`: a flip with :math:`u < p \le 1` exists iff :math:`\tilde F(p) > 2\pi`;
:math:`\sqrt{ab}\,\tilde F(p) = \int_0^1 G(pt)\,dt/\sqrt{t(1+t)}` (x = pt) increases in p by L2.
For :math:`c \ge b`, :math:`u < 1 \le p`: :math:`\tilde F_c(u) < F_c(0) \le F_b(0) =
\tilde F_b(1)` (:math:`1/\sqrt{x + c/b}` decreases in c): the point p = 1 covers them.

L2 and L3 are no longer used: every claim below :math:`|\beta|` (``monster_no_below``,
``monster_below_small_ab``, ``monster_below_needs_small_ab``) uses L6 instead, which assumes no
monotonicity in p.

**L6 (checked here; the identities and signs by sympy in ``tests/test_monster_atlas.py``).**
:math:`\sqrt{ab}\,\tilde F(p) = \int_0^1 G(pt)\,dt/\sqrt{t(1+t)}`, G increasing in a and
decreasing in b, the bounds of :func:`k_bound`; for :math:`p \ge 1` (:math:`c \ge b`),
:math:`u < 1`: :math:`\sqrt{ab}\,\tilde F(u) < \int_0^1 G\,dx/\sqrt{x(x+p)} \le
\int_0^1 G\,dx/\sqrt{x(x+1)}` (chart ``c_ge_b``).

**L4 (hand).** :math:`G \le (1-x)^{-1/2}`, so for :math:`u < p \le 1`: :math:`\sqrt{ab}\,\tilde F(u)
\le \int_0^1 dt/\sqrt{t(1+t)(1-pt)} \le C_*`, and for p > 1, u < 1: :math:`\le \int_0^1
dx/\sqrt{x(x+1)(1-x)} = C_* = \int_0^1 dt/\sqrt{t(1-t^2)} = \pi\int_0^1 ds/\sqrt{1 +
\sin^2(\pi s/2)}` (Arb). :math:`C_* < 2\pi\sqrt{ab_{min}}` excludes a flip below
:math:`|\beta|` for every body with :math:`ab \ge ab_{min}`.

**L5 (hand).** :math:`\omega = (1-bx)\,dx/\sqrt{b\,x(x-\beta)(1-x)(a+bx)} > 0` decreases in a:
:math:`2\pi - F_a(u) \le 2\pi - F_{a_2}(u)` for :math:`a \le a_2`.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction

import flint

from riemann_tre.judge import omega as om
from riemann_tre.judge.claims_h import balls, where
from riemann_tre.judge.spec import Box, Interval, Region, Spec, point_of, register

arb = flint.arb
ZERO, ONE, HALF = Fraction(0), Fraction(1), Fraction(1, 2)
Charts = dict[str, dict[str, Interval]]


def _inf() -> flint.arb:
    return arb(0, "inf")  # no bound / not a point of the statement: never decides


def _body(R: Region, *keys: str) -> None:
    if "a" in keys and not R["a"][0] > 0:
        raise ValueError("need a > 0")
    if "b" in keys and not 0 < R["b"][0] <= R["b"][1] < 1:
        raise ValueError("need 0 < b < 1")


Q = om.Q  # (G - 1)/x without cancellation (lemma L1 of the steps, L1 of the flip)


def q_sup(u2: Fraction, b: flint.arb, eta: flint.arb, pieces: int = 16) -> flint.arb:
    r"""An upper bound of :math:`\sup_{[0, u_2]}|Q|` (L1; :math:`u_2 < 1`)."""
    best = arb(0)
    for k in range(pieces):
        best = best.max(arb(abs(Q(om.hull(u2 * k / pieces, u2 * (k + 1) / pieces), b, eta)
                                ).upper()))
    return best


def i_upper(osc: bool, r1: Fraction, r2: Fraction) -> flint.arb:
    r"""An upper bound of :math:`i_\pm(\rho)` on :math:`[r_1, r_2] \subset [0, 1]` (L1)."""
    R = om.hull(r1, r2)
    one_r = (1 - R).nonnegative_part().sqrt()
    if not osc:
        if r1 == 0:
            return arb(1)
        return arb(((1 + R).sqrt() - R * (1 / R.sqrt()).asinh()).upper()).min(arb(1))
    if r1 == 0:
        r = om.exact(r2)
        return arb((1 + (r * (2 / r.sqrt()).log() if r2 else arb(0))).upper())
    return arb((one_r + R * ((1 + one_r) / R.sqrt()).log()).upper())


def htilde_at(a: flint.arb, b: flint.arb, osc: bool, u: Fraction, p: Fraction) -> flint.arb:
    r""":math:`\tilde h(u) = S(x_i) - S(u) - T(u)` at :math:`c = \mp bp`,
    :math:`0 < p \le u \le 1` (the definition)."""
    eta, U, P = b / a, om.exact(u), om.exact(p)
    if osc:
        if u == p:
            return arb(0)
        return (om.S(P, b, eta, P, lower="beta") - om.S(U, b, eta, P, u_minus_beta=om.exact(u - p))
                - 2 * (U / P).sqrt().acosh())
    return (om.S(arb(0), b, eta, -P, lower="zero")
            - om.S(U, b, eta, -P, u_minus_beta=om.exact(u + p)) - 2 * (U / P).sqrt().asinh())


def _ab_eta(box: Box) -> tuple[flint.arb, flint.arb, flint.arb]:
    B = balls(box)
    return B["a"], B["b"], B["b"] / B["a"]


def _near(box: Box, osc: bool, at_point: bool) -> flint.arb:
    r""":math:`|\tilde h(u)|` (a point) or its bound (a box) in :math:`(u, \rho)`, L1."""
    a, b, eta = _ab_eta(box)
    (u1, u2), (r1, r2) = box["u"], box["rho"]
    if at_point:
        return _inf() if u1 == 0 or r1 == 0 else abs(htilde_at(a, b, osc, u1, r1 * u1))
    return arb(0) if u2 == 0 else q_sup(u2, b, eta) * om.exact(u2) * i_upper(osc, r1, r2)


def _far(box: Box, osc: bool, at_point: bool) -> flint.arb:
    r""":math:`|\tilde h(u)|` or its bound in :math:`(u, |\beta|)`, :math:`u \ge X = 1/2` (L1)."""
    a, b, eta = _ab_eta(box)
    (u1, u2), (p1, p2) = box["u"], box["beta"]
    if at_point:
        return _inf() if p1 == 0 else abs(htilde_at(a, b, osc, u1, p1))
    if not (1 - 2 * b - eta) > 0:
        return _inf()
    X = om.exact(HALF)
    hX = X * i_upper(osc, 2 * p1, 2 * p2) * q_sup(HALF, b, eta)
    w = 1 / (1 - om.exact(2 * p2)).sqrt() if osc else arb(1)
    h2_u2 = arb(0) if u2 == 1 else om.S(om.exact(u2), b, eta, arb(0)) + om.exact(u2).log()
    return hX + w * (om.S(X, b, eta, arb(0)) + X.log() - h2_u2)


def _ht_charts(R: Region) -> Charts:
    _body(R, "a", "b")
    u0 = point_of(R, "u0")
    point_of(R, "K")
    if not 0 < u0 < 1:
        raise ValueError("need 0 < u0 < 1")
    dom = {"a": R["a"], "b": R["b"], "u": (ZERO, u0), "rho": (ZERO, ONE)}
    return {"rot": dict(dom), "osc": dict(dom)}


def _ht_q(R: Region, ch: str, box: Box, at_point: bool) -> flint.arb:
    osc = ch.endswith("osc")
    v = _far(box, osc, at_point) if ch.startswith("far") else _near(box, osc, at_point)
    return v - om.exact(point_of(R, "K"))


_HT = ("|h~(u)| <= K for {dom}, h~ = sqrt(ab) F~(u) - T(u), F~(u) = int_{{x_i}}^u omega, x_i = 0 "
       "(c > 0) or |c/b| (c < 0), T(u) = int_{{x_i}}^u dx/sqrt(x(x - beta)) the two-branch "
       "integral (main text after Eq. (7); Sup. Sec. V); ")

register(Spec(
    "monster_htilde", "Sup. Sec. V; main text after Eq. (7)",
    lambda R: _HT.format(dom="|c/b| <= u <= u0 and every c != 0") + where(R, ("a", "b", "u0", "K")),
    _ht_charts, lambda R, ch, box: _ht_q(R, ch, box, False),
    lambda R, ch, pt: _ht_q(R, ch, pt, True), points=("u0", "K")))


def _htf_charts(R: Region) -> Charts:
    _body(R, "a", "b")
    point_of(R, "K")
    bmax = point_of(R, "beta_max")
    if not 0 < bmax < HALF:
        raise ValueError("need 0 < beta_max < 1/2")
    near = {"a": R["a"], "b": R["b"], "u": (ZERO, HALF), "rho": (ZERO, ONE)}
    far = {"a": R["a"], "b": R["b"], "u": (HALF, ONE), "beta": (ZERO, bmax)}
    return {"near_rot": near, "near_osc": dict(near), "far_rot": far, "far_osc": dict(far)}


register(Spec(
    "monster_htilde_full", "Sup. Sec. V (the whole interval |beta| <= u <= 1)",
    lambda R: (_HT.format(dom="|c/b| <= u <= 1 and every c != 0 with |c/b| <= beta_max")
               + where(R, ("a", "b", "beta_max", "K"))),
    _htf_charts, lambda R, ch, box: _ht_q(R, ch, box, False),
    lambda R, ch, pt: _ht_q(R, ch, pt, True), points=("K", "beta_max")))


# ----------------------------------------------------------------------------------------
# No Monster flip below |beta| (L2, L3) and the universal constant (L4)
# ----------------------------------------------------------------------------------------
def k_below(a: flint.arb, b: flint.arb, p: Fraction) -> flint.arb:
    r""":math:`\sqrt{ab}\,\tilde F(p) = S(0) - S(p)` at :math:`c = bp > 0`, :math:`0 < p \le 1`."""
    P, eta = om.exact(p), b / a
    return (om.S(arb(0), b, eta, -P, lower="zero")
            - om.S(P, b, eta, -P, u_minus_beta=om.exact(2 * p)))


def k_bound(a2: Fraction, b1: Fraction, p1: Fraction, p2: Fraction) -> flint.arb:
    r"""An upper bound of :math:`\sqrt{ab}\,\tilde F(p)` for every body with :math:`a \le a_2`,
    :math:`b \ge b_1` and every :math:`p \in [p_1, p_2] \subset [0, 1]`, :math:`c = bp` (L6).

    L6 (checked here; signs and identities by sympy in ``tests/test_monster_atlas.py``): with
    :math:`x = pt`, :math:`\sqrt{ab}\,\tilde F(p) = \int_0^1 G(pt)\,dt/\sqrt{t(1+t)}`; G
    increases in a and decreases in b, so the corner :math:`(a_2, b_1)` bounds it. Then the
    smaller of :math:`2\,\mathrm{asinh}(1)\sup_{[0,p_2]}G` (:math:`\int_0^1 dt/\sqrt{t(1+t)}
    = 2\,\mathrm{asinh}\,1`; :math:`p_2 < 1`) and :math:`S(0) - S(p_2) + (p_2 - p_1)(\sqrt2 -
    \mathrm{asinh}\,1)\max(0, -\inf_{[0,p_2]}G')` (:math:`G(p_2t) - G(pt) \ge (p_2 - p)t\inf
    G'`, :math:`\int_0^1 t\,dt/\sqrt{t(1+t)} = \sqrt2 - \mathrm{asinh}\,1`). :math:`\inf G'`:
    Arb's derivative on [0, min(p_2, 7/8)]; on [7/8, p_2] :math:`(\ln G)' \ge 4 - b/(1-b) -
    \eta/2` (the terms of :math:`(\ln G)' = -b/(1-bx) + 1/(2(1-x)) - \eta/(2(1+\eta x))` at
    their worst), so :math:`G' \ge 0` there when that is positive."""
    A, B = om.exact(a2), om.exact(b1)
    eta = B / A
    s = arb(1).asinh()
    out = _inf()
    if p2 < 1:
        gmax = arb(0)
        for k in range(8):
            gmax = gmax.max(arb(om.G(om.hull(p2 * k / 8, p2 * (k + 1) / 8), B, eta).upper()))
        out = 2 * s * gmax
    top = min(p2, Fraction(7, 8))
    dmin = arb(0)
    if top > 0:
        for k in range(16):
            d = om.G_prime(top * k / 16, top * (k + 1) / 16, B, eta, pieces=1)
            dmin = dmin.min(arb(d.lower()))
    if p2 > Fraction(7, 8) and not (4 - B / (1 - B) - eta / 2) > 0:
        return out
    if not dmin.is_finite():
        return out
    other = (k_below(A, B, p2) if p2 > 0 else 2 * (1 + arb(2).sqrt()).log()) \
        + om.exact(p2 - p1) * (arb(2).sqrt() - s) * (-dmin)
    if not out.is_finite() or other.upper() < out.upper():
        return other
    return out


def _y_range(R: Region) -> tuple[Fraction, Fraction | None]:
    """Only bodies with y_min <= b (a + 2) <= y_max are claimed (absent keys: no bound; the
    atlas gives a cell's y0 and y1)."""
    lo = point_of(R, "y_min") if "y_min" in R else ZERO
    hi = point_of(R, "y_max") if "y_max" in R else None
    if not (0 <= lo and (hi is None or lo <= hi)):
        raise ValueError("need 0 <= y_min <= y_max")
    return lo, hi


def _with_y(R: Region) -> str:
    """The words of the y restriction, when the region has one."""
    return " with y_min <= b (a + 2) <= y_max" if "y_min" in R or "y_max" in R else ""


def _claimed(R: Region, pt: Box) -> bool:
    lo, hi = _y_range(R)
    y = pt["b"][0] * (pt["a"][0] + 2)
    return lo <= y and (hi is None or y <= hi)


def _b_range(R: Region, box: Box) -> tuple[Fraction, Fraction] | None:
    r"""The b range of the claimed bodies of the box: :math:`b(a+2) \ge y_{min}` gives
    :math:`b \ge y_{min}/(a_2 + 2)`, :math:`b(a+2) \le y_{max}` gives :math:`b \le
    y_{max}/(a_1 + 2)`; ``None`` if no body of the box is claimed. q decreases in b (G
    decreases in b, :math:`\sqrt{ab}` increases), so the bound is taken at the lower end."""
    lo, hi = _y_range(R)
    b1 = max(box["b"][0], lo / (box["a"][1] + 2))
    b2 = box["b"][1] if hi is None else min(box["b"][1], hi / (box["a"][0] + 2))
    return (b1, b2) if b1 <= b2 else None


def _nb_q(R: Region, box: Box, at_point: bool) -> flint.arb:
    r"""q = :math:`\sqrt{ab}\tilde F(p) - 2\pi\sqrt{ab}` at a claimed body (-1 at the
    others); over a box :func:`k_bound` minus its smallest :math:`2\pi\sqrt{ab}`."""
    if at_point:
        if not _claimed(R, box):
            return arb(-1)
        B = balls(box)
        p = box["beta"][0]
        return _inf() if p == 0 else k_below(B["a"], B["b"], p) - 2 * arb.pi() * (
            B["a"] * B["b"]).sqrt()
    br = _b_range(R, box)
    if br is None:
        return arb(-1)
    lo = (om.exact(box["a"][0]) * om.exact(br[0])).sqrt()
    return k_bound(box["a"][1], br[0], *box["beta"]) - 2 * arb.pi() * lo


def _nb_charts(R: Region) -> Charts:
    _y_range(R)
    return _below_charts(R)


def _below_charts(R: Region) -> Charts:
    r"""``beta``: :math:`p = c/b \in [0, 1]`; ``c_ge_b``: the point p = 1, which bounds every
    :math:`c \ge b` (L6 v: for :math:`p \ge 1` and :math:`u < 1`, :math:`\sqrt{ab}\tilde F(u)
    < \int_0^1 G\,dx/\sqrt{x(x+p)} \le \int_0^1 G\,dx/\sqrt{x(x+1)}`)."""
    _body(R, "a", "b")
    return {"beta": {"a": R["a"], "b": R["b"], "beta": (ZERO, ONE)},
            "c_ge_b": {"a": R["a"], "b": R["b"], "beta": (ONE, ONE)}}


_NB = ("no Monster flip with u < |c/b| for {what}: sqrt(ab) F~(c/b) < 2 pi sqrt(ab), F~(u) = "
       "int_0^u omega (main text, Monster flip, last sentence; Sup. Sec. V, region u < |beta|); ")

register(Spec(
    "monster_no_below", "Main text (Monster flip); Sup. Sec. V",
    lambda R: _NB.format(what="any c > 0 and every body of the box" + _with_y(R) + " (0 < c/b "
                              "<= 1; c >= b by Lemma L6 v)")
    + where(R, ("a", "b", "y_min", "y_max")),
    _nb_charts, lambda R, ch, box: _nb_q(R, box, False), lambda R, ch, pt: _nb_q(R, pt, True)))


def _two_ln() -> flint.arb:
    return 2 * (1 + arb(2).sqrt()).log()  # 2 pi sqrt(ab) at ab = [ln(1 + sqrt 2)/pi]^2


def _ps_q(R: Region, box: Box, at_point: bool) -> flint.arb:
    r"""q = :math:`\sqrt{ab}\tilde F(p) - 2\pi\sqrt{ab}` for a body with :math:`2\pi\sqrt{ab}
    > 2\ln(1+\sqrt2)`, -1 for the others (the statement says nothing of them)."""
    two_pi = 2 * arb.pi()
    if at_point:
        if not _claimed(R, box):
            return arb(-1)
        B = balls(box)
        sab = two_pi * (B["a"] * B["b"]).sqrt()
        if sab < _two_ln():
            return arb(-1)
        if not sab > _two_ln() or box["beta"][0] == 0:
            return _inf()
        return k_below(B["a"], B["b"], box["beta"][0]) - sab
    br = _b_range(R, box)
    if br is None:
        return arb(-1)
    hi = two_pi * (om.exact(box["a"][1]) * om.exact(br[1])).sqrt()
    if not hi > _two_ln():
        return arb(-1)
    lo = two_pi * (om.exact(box["a"][0]) * om.exact(br[0])).sqrt()
    floor = lo if lo > _two_ln() else _two_ln()
    v = k_bound(box["a"][1], br[0], *box["beta"]) - floor
    return v.max(arb(-1))


register(Spec(
    "monster_below_small_ab", "Sup. Sec. V (ab <= [ln(1 + sqrt 2)]^2/pi^2), every body of a box",
    lambda R: ("a Monster flip with u < |c/b| requires ab <= [ln(1 + sqrt 2)]^2/pi^2 (Sup. Sec. "
               "V), i.e. " + _NB.format(what="any c > 0 and every body of the box with 2 pi "
                                        "sqrt(ab) > 2 ln(1 + sqrt 2)"
                                        + (" and" + _with_y(R)[5:] if _with_y(R) else "")
                                        + " (0 < c/b <= 1; c >= b by Lemma L6 v)")
               + where(R, ("a", "b", "y_min", "y_max"))),
    _nb_charts, lambda R, ch, box: _ps_q(R, box, False), lambda R, ch, pt: _ps_q(R, pt, True)))


def _sa_charts(R: Region) -> Charts:
    b, bh = point_of(R, "b"), point_of(R, "beta_hi")
    if not (0 < b < 1 and R["ab"][0] > 0 and 0 < bh <= 1):
        raise ValueError("need 0 < b < 1, ab > 0, 0 < beta_hi <= 1")
    return {"ab_beta": {"ab": R["ab"], "beta": (ZERO, bh)}}


def _sa_q(R: Region, box: Box, at_point: bool) -> flint.arb:
    r"""q at a point of :math:`(ab, p)`, :math:`a = ab/b`; over a box :func:`k_bound` at
    :math:`a_2 = ab_2/b` minus :math:`2\pi\sqrt{ab_1}` (L6)."""
    bq = point_of(R, "b")
    b = om.exact(bq)
    if at_point:
        ab = balls(box)["ab"]
        p = box["beta"][0]
        return _inf() if p == 0 else k_below(ab / b, b, p) - 2 * arb.pi() * ab.sqrt()
    ab1, ab2 = box["ab"]
    return k_bound(ab2 / bq, bq, *box["beta"]) - 2 * arb.pi() * om.exact(ab1).sqrt()


register(Spec(
    "monster_below_needs_small_ab", "Sup. Sec. V (ab <= [ln(1 + sqrt 2)]^2/pi^2)",
    lambda R: ("a Monster flip with u < |c/b| requires ab <= [ln(1 + sqrt 2)]^2/pi^2 (Sup. Sec. "
               "V), i.e. " + _NB.format(what="every c > 0 with c/b <= beta_hi (c >= b by Lemma "
                                        "L3 when beta_hi = 1), a = ab/b and every ab of the "
                                        "region") + where(R, ("b", "ab", "beta_hi"))),
    _sa_charts, lambda R, ch, box: _sa_q(R, box, False), lambda R, ch, pt: _sa_q(R, pt, True),
    points=("b", "beta_hi")))


def c_star() -> flint.arb:
    r""":math:`C_* = \pi\int_0^1 ds/\sqrt{1 + \sin^2(\pi s/2)}` (L4), by Arb's integral."""
    pi = arb.pi()
    return pi * om.integral01(lambda t, an: 1 / (1 + (pi * t / 2).sin() ** 2).sqrt(analytic=an))


def _univ_q(R: Region, ch: str, box: Box) -> flint.arb:
    return c_star() - 2 * arb.pi() * om.exact(point_of(box, "ab_min")).sqrt()


def _univ_charts(R: Region) -> Charts:
    m = point_of(R, "ab_min")
    if not m > 0:
        raise ValueError("need ab_min > 0")
    return {"ab": {"ab_min": (m, m)}}


register(Spec(
    "monster_below_universal", "Sup. Sec. V (corrected); main text (eps >= sqrt|beta|)",
    lambda R: ("for every body (a > 0, 0 < b < 1) with ab >= ab_min and every c > 0 there is no "
               "Monster flip with u < |c/b|, hence eps >= arcsin sqrt|c/b| >= sqrt|c/b|: sqrt(ab) "
               "F~(u) <= C* = int_0^1 dt/sqrt(t(1 - t^2)) < 2 pi sqrt(ab_min) (Lemma L4; main "
               f"text, Monster flip; Sup. Sec. V); {where(R, ('ab_min',))}"),
    _univ_charts, _univ_q, _univ_q, points=("ab_min",)))


# ----------------------------------------------------------------------------------------
# Fig. 8 (Sup. Sec. VI) and two printed constants
# ----------------------------------------------------------------------------------------
def _f8_charts(R: Region) -> Charts:
    b, c = point_of(R, "b"), point_of(R, "c")
    if not (0 < b < 1 and 0 < c < b and R["a"][0] >= 0):
        raise ValueError("need 0 < c < b < 1 and a >= 0")
    return {"a": {"a": R["a"], "b": R["b"], "c": R["c"]}}


def _f8_q(R: Region, box: Box, at_point: bool) -> flint.arb:
    r""":math:`2\pi - F_a(|c/b|)`, :math:`F = S/\sqrt{ab}`; over a box at its largest a (L5)."""
    a = box["a"][0] if at_point else box["a"][1]
    if a == 0:
        return _inf()
    A, b = om.exact(a), om.exact(point_of(box, "b"))
    u = om.exact(point_of(box, "c") / point_of(box, "b"))
    return 2 * arb.pi() - om.S(u, b, b / A, -u, u_minus_beta=2 * u) / (A * b).sqrt()


register(Spec(
    "fig8_above_eps0", "Sup. Sec. VI, Fig. 8",
    lambda R: ("eps > eps0 = arcsin sqrt|c/b|, i.e. u_S > |c/b|, i.e. F_a(|c/b|) > 2 pi (F = "
               "int_u^1 omega decreases in u, Eq. (5)), for every a of the region (a = 0 as the "
               f"limit) (Sup. Sec. VI, Fig. 8); {where(R, ('a', 'b', 'c'))}"),
    _f8_charts, lambda R, ch, box: _f8_q(R, box, False), lambda R, ch, pt: _f8_q(R, pt, True),
    points=("b", "c")))


def _printed(cid: str, keys: tuple[str, ...], value: Callable[[dict[str, flint.arb]], flint.arb],
             txt: str, ref: str) -> None:
    """A printed constant: q = |value - printed| - half (one point chart ``point``)."""
    def charts(R: Region) -> Charts:
        if set(R) != set(keys):
            raise ValueError(f"the region keys must be {keys}")
        return {"point": {k: (point_of(R, k), point_of(R, k)) for k in keys}}

    def q(R: Region, ch: str, box: Box) -> flint.arb:
        P = {k: om.exact(point_of(box, k)) for k in keys}
        return abs(value(P) - P["printed"]) - P["half"]

    register(Spec(cid, ref, lambda R: (f"|{txt} - printed| < half (the printed value to its "
                                       f"last digit; {ref}); {where(R, keys)}"),
                  charts, q, q, points=keys))


_printed("fig8_eps0", ("b", "c", "printed", "half"),
         lambda P: (P["c"] / P["b"]).sqrt().asin(), "eps0 = arcsin sqrt(c/b)",
         "Sup. Sec. VI, Fig. 8 caption")
_printed("sup5_ab_value", ("printed", "half"),
         lambda P: ((1 + arb(2).sqrt()).log() / arb.pi()) ** 2,
         "[ln(1 + sqrt 2)]^2/pi^2, the bound on ab", "Sup. Sec. V, 'of the order of 0.079'")

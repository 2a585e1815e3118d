r"""The Monster flip (main text Eq. (7), Sup. Sec. V) and Fig. 8 as certified inequalities.

The builders below are added to ``BUILDERS`` (merged by
:mod:`~riemann_tre.certify.registry`, so that ``prove``, ``verify`` and the checker know them).
Notation: :math:`\omega = g(x)\,dx / (\sqrt{ab}\sqrt{x(x-\beta)})` (Eq. 3 with
:math:`x - \alpha = (a/b)(1 + bx/a)`), :math:`g(x) = (1-bx)/\sqrt{(1-x)(1+bx/a)}`,
:math:`Q(x) = (g(x) - 1)/x` (:func:`.boxes.g_minus_1_over_x`),
:math:`\tilde F(u) = \int_{x_i}^u\omega`, :math:`x_i = 0` (:math:`c > 0`) or :math:`\beta`
(:math:`c < 0`).

Lemmas used by the enclosures (each proved here; the enclosures check their hypotheses in Arb)
----------------------------------------------------------------------------------------------
**(L1) the two-branch decomposition.** With the two-branch integral of Sup. Sec. V,
:math:`T(u) = \int_{x_i}^u \frac{dx}{\sqrt{x(x-\beta)}} = 2\,\mathrm{asinh}\sqrt{u/|\beta|}`
(:math:`c > 0`) or :math:`2\,\mathrm{acosh}\sqrt{u/\beta}` (:math:`c < 0`),

.. math::

    \sqrt{ab}\,\tilde F(u) = T(u) + \tilde h(u), \qquad
    \tilde h(u) = \int_{x_i}^u Q(x)\sqrt{\frac{x}{x-\beta}}\,dx
    \in [\min Q, \max Q]_{[0,u]}\cdot I(u),

:math:`I(u) = \int_{x_i}^u\sqrt{x/(x-\beta)}\,dx = u\,i_\pm(\rho)`, :math:`\rho = |\beta|/u`,
with :math:`i_+(\rho) = \sqrt{1+\rho} - \rho\,\mathrm{asinh}(1/\sqrt\rho)` for :math:`c > 0`
(:math:`i_+' = (1+\rho)^{-1/2} - \mathrm{asinh}(\rho^{-1/2}) < 0`, the first term being
:math:`\le 1 < \mathrm{asinh}(0.3^{-1/2})` for :math:`\rho \le 0.3` and
:math:`\le 1.3^{-1/2} < \mathrm{asinh}(1)` above: :math:`i_+` decreases, :math:`i_+ \le 1`)
and :math:`i_-(\rho) = \sqrt{1-\rho} + \rho\,\mathrm{acosh}(1/\sqrt\rho)` for :math:`c < 0`
(concave: :math:`i_-' = \mathrm{acosh}(\rho^{-1/2}) - (1-\rho)^{-1/2}` decreases; maximum 1.2
near :math:`\rho = 0.3`). Hence :math:`|\tilde h(u)| \le u\,i_\pm\,\sup_{[0,u]}|Q|`
**uniformly in c**: the main text's :math:`\tilde h = \sqrt{ab}\tilde F - \ln u` is this
:math:`\tilde h` plus :math:`T(u) - \ln u = \ln(4/|\beta|) + O(|\beta|/u)`, bounded in u for each
c but not uniformly as :math:`c \to 0`.

**(L2) g increasing.** :math:`(\ln g)' = -\frac{b}{1-bx} + \frac{1}{2(1-x)} - \frac{b}{2(a+bx)}
\ge \kappa_g = \frac12 - \frac{b}{1-b} - \frac{b}{2a}`: g increases on :math:`[0, 1)` when
:math:`\kappa_g > 0`; g also increases with a.

**(L3) below |beta|** (no claim uses L2 or L3 any more; L6 below replaced them). For
:math:`c > 0` and :math:`|\beta| \le 1`, :math:`x = |\beta|t`:
:math:`K(|\beta|) := \sqrt{ab}\,\tilde F(|\beta|) = \int_0^1\frac{g(|\beta|t)\,dt}{\sqrt{t(t+1)}}`,
increasing in :math:`|\beta|` and in a under (L2), with :math:`K(0^+) = 2\ln(1+\sqrt2)`.
:math:`\tilde F` increases, so a Monster flip with :math:`u < |\beta|` exists iff
:math:`K(|\beta|) > 2\pi\sqrt{ab}`. For :math:`c \ge b` (:math:`|\beta| \ge 1`) the whole
:math:`(0, 1)` lies below :math:`|\beta|` and :math:`\tilde F < F_c(0) \le F_b(0) =
K(1)/\sqrt{ab}` (:math:`F_c(0)` decreases in c), so the point :math:`|\beta| = 1` covers them.

**(L4) a universal bound.** :math:`g \le (1-x)^{-1/2}` (:math:`0 < b < 1`), so for every body,
every :math:`c > 0` and :math:`u \le \min(|\beta|, 1)`: :math:`\sqrt{ab}\,\tilde F(u) \le
\int_0^1\frac{dt}{\sqrt{t(1-t^2)}} = C_* = \tfrac12 B(\tfrac14, \tfrac12) = 2.62206`.

>>> from riemann_tre.certify.bnb import prove
>>> from riemann_tre.certify.registry import build
>>> prove(build("monster_no_below")).status            # the skate board: none below |beta|
'proved'
>>> p = prove(build("monster_no_below", {"a": "12.65", "b": "0.0012"}))  # Fig. 9's body
>>> p.status, p.counterexample.box["beta"][0]
('fails', Fraction(1, 2))

**(L6) below |beta|, over boxes of bodies (no monotonicity in |beta| assumed).** For
:math:`c = bp > 0`: (i) :math:`\omega > 0` on :math:`(0, 1)`, so :math:`\tilde F` increases
strictly and a flip with :math:`u < p \le 1` exists iff :math:`K(p) = \sqrt{ab}\tilde F(p) >
2\pi\sqrt{ab}`; (ii) :math:`x = pt`: :math:`K(p) = \int_0^1 g(pt)\,w(t)\,dt`,
:math:`w = 1/\sqrt{t(1+t)}`, :math:`\int_0^1 w = 2\,\mathrm{asinh}\,1`,
:math:`\int_0^1 t\,w = \sqrt2 - \mathrm{asinh}\,1`; (iii) :math:`\partial_a \ln g =
\frac{bx}{2a(a+bx)} \ge 0`, :math:`\partial_b \ln g = -\frac{x}{1-bx} - \frac{x}{2(a+bx)}
\le 0`: over a box of bodies :math:`g \le g|_{(a_{hi}, b_{lo})}` pointwise, so
:math:`K \le K|_{(a_{hi}, b_{lo})}`; (iv) at one body, for :math:`p \in [p_1, p_2]`:
:math:`K(p) \le 2\,\mathrm{asinh}(1)\max_{[0, p_2]} g` and :math:`K(p) \le K(p_2) +
(p_2 - p_1)(\sqrt2 - \mathrm{asinh}\,1)\max(0, -\inf_{[0, p_2]} g')` (:math:`g(p_2t) -
g(pt) \ge (p_2 - p)\,t\,\inf g'`), with :math:`(\ln g)' = -\frac{b}{1-bx} +
\frac{1}{2(1-x)} - \frac{b}{2(a+bx)}` bounded below on a piece term by term; (v) for
:math:`p \ge 1` (:math:`c \ge b`) the whole :math:`(0, 1)` lies below p and
:math:`\sqrt{ab}\tilde F_c(u) < \int_0^1 g(x)\,dx/\sqrt{x(x+p)} \le K(1)`
(:math:`1/\sqrt{x(x+p)}` decreases in p): the point p = 1 covers them. Every step is an
identity or a sign that sympy checks (``tests/test_monster_atlas.py``); none is assumed.

**(L5) monotone in a.** :math:`\partial\omega/\partial a = -\omega/(2(a + bx)) < 0`: F decreases
in a (and in u), so :math:`u_S(a)` decreases strictly and :math:`u_S > |\beta| \iff
F_a(|\beta|) > 2\pi`.
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.certify.inequalities import (
    BoxT,
    Chart,
    Inequality,
    parse_region,
)

arb = flint.arb

__all__ = ["AB_PRINTED", "BUILDERS", "C_STAR", "FLIP_BUILDERS", "K_below", "K_upper", "SKATEBOARD",
           "c_star", "g_prime_inf", "q_sup"]

#: The skate board of Sup. Sec. I (Table 1): a = 8.82, b = 0.078.
SKATEBOARD = (Fraction("8.82"), Fraction("0.078"))
#: The body of Fig. 9 (a = 12.65, b = 0.0012, ab < 0.079).
FIG9 = (Fraction("12.65"), Fraction("0.0012"))
C_STAR = "B(1/4, 1/2)/2"


def c_star() -> flint.arb:
    r""":math:`C_* = \int_0^1 dt/\sqrt{t(1-t^2)} = \tfrac12 B(\tfrac14,\tfrac12)` (L4)."""
    q, h = arb(1) / 4, arb(1) / 2
    return q.gamma() * h.gamma() / (3 * q).gamma() / 2


def q_sup(u_hi: flint.arb, a: flint.arb, b: flint.arb, pieces: int = 16) -> flint.arb:
    r"""An upper bound of :math:`\sup_{[0, u_{hi}]}|Q|`, the interval cut in ``pieces``."""
    best = arb(0)
    for k in range(pieces):
        piece = (u_hi * k / pieces).union(u_hi * (k + 1) / pieces)
        best = best.max(arb(abs(bx.g_minus_1_over_x(piece, a, b)).upper()))
    return best


def K_below(a: flint.arb, b: flint.arb, beta: Fraction) -> flint.arb:
    r""":math:`K(|\beta|) = \sqrt{ab}\,(F_c(0) - F_c(|\beta|))`, :math:`c = b|\beta|` (L6), at one
    exact :math:`|\beta| \in [0, 1]` (:math:`K(0) = 2\ln(1 + \sqrt2)`, the limit)."""
    if beta == 0:
        return 2 * (1 + arb(2).sqrt()).log()
    c = b * bx.exact(beta)
    u = bx.exact(beta)
    Fu = bx.F(a, b, c, u, u_minus_beta=bx.exact(2 * beta))
    return (a * b).sqrt() * (bx.F(a, b, c, arb(0)) - Fu)


#: The printed bound of Sup. Sec. V, :math:`ab \le [\ln(1+\sqrt2)/\pi]^2 = 0.0787`, as text
#: (irrational: the builders compare :math:`2\pi\sqrt{ab}` with :math:`2\ln(1+\sqrt2)`).
AB_PRINTED = "[ln(1 + sqrt 2)/pi]^2"


def g_prime_inf(a: Fraction, b: Fraction, x_hi: Fraction, pieces: int = 16) -> flint.arb:
    r"""A lower bound of :math:`\min(0, \inf_{[0, x_{hi}]} g')` at one body (L6 iv),
    :math:`0 \le x_{hi} \le 1`; an infinite ball when none is found.

    On each of ``pieces`` equal pieces :math:`[x_1, x_2]`, :math:`(\ln g)' \ge L =
    -\frac{b}{1 - bx_2} + \frac{1}{2(1 - x_1)} - \frac{b}{2(a + bx_1)}` (each term monotone
    in x; exact rationals); where :math:`L < 0`, :math:`g' = g\,(\ln g)' \ge g_{hi} L` with
    :math:`g_{hi} = (1 - bx_1)/\sqrt{(1 - x_2)(1 + bx_1/a)} \ge g` on the piece."""
    best = arb(0)
    for k in range(pieces):
        x1, x2 = x_hi * k / pieces, x_hi * (k + 1) / pieces
        L = -b / (1 - b * x2) + Fraction(1) / (2 * (1 - x1)) - b / (2 * (a + b * x1))
        if L >= 0:
            continue
        if x2 >= 1:
            return arb(0, "inf")
        g_hi = bx.exact(1 - b * x1) / (bx.exact((1 - x2) * (1 + b * x1 / a))).sqrt()
        best = best.min(g_hi * bx.exact(L))
    return best


def K_upper(a: tuple[Fraction, Fraction], b: tuple[Fraction, Fraction],
            p: tuple[Fraction, Fraction], pieces: int = 16) -> flint.arb:
    r"""An upper bound of :math:`K(p') = \sqrt{ab}\,\tilde F_c(p')`, :math:`c = bp'`, for
    every body with :math:`a \in [a_1, a_2]`, :math:`b \in [b_1, b_2]` and every
    :math:`p' \in [p_1, p_2] \subset [0, 1]` (L6): at the corner :math:`(a_2, b_1)` (iii), the
    smaller of :math:`2\,\mathrm{asinh}(1)\max_{[0,p_2]} g` (:math:`p_2 < 1`) and
    :math:`K(p_2) + (p_2 - p_1)(\sqrt2 - \mathrm{asinh}\,1)\max(0, -\inf g')` (iv), K by
    Carlson (:func:`K_below`). A ball whose upper end is the bound."""
    A, B = a[1], b[0]
    p1, p2 = p
    Ab, Bb = bx.exact(A), bx.exact(B)
    s = arb(1).asinh()
    cands = []
    if p2 < 1:
        gmax = arb(0)
        P2 = bx.exact(p2)
        for k in range(pieces):
            piece = (P2 * k / pieces).union(P2 * (k + 1) / pieces)
            gmax = gmax.max(arb(bx.g(piece, Ab, Bb).upper()))
        cands.append(2 * s * gmax)
    m = g_prime_inf(A, B, p2, pieces)
    if m.is_finite():
        slope = arb(0).max(-m)
        cands.append(K_below(Ab, Bb, p2) + bx.exact(p2 - p1) * (arb(2).sqrt() - s) * slope)
    ups = [c.upper() for c in cands if c.is_finite()]
    return arb(min(ups)) if ups else arb(0, "inf")


def _balls(box: BoxT) -> dict[str, flint.arb]:
    return {k: bx.ball(v) for k, v in box.items()}


def _point(iv: tuple[Fraction, Fraction]) -> Fraction:
    if iv[0] != iv[1]:
        raise ValueError("this region key must be one point")
    return iv[0]


# ----------------------------------------------------------------------------------------
# (L1) the bounded h~ of the two-branch decomposition
# ----------------------------------------------------------------------------------------
def _i_minus(r: Fraction) -> tuple[flint.arb, flint.arb]:
    """:math:`i_-(\rho)` and :math:`i_-'(\rho) = \\mathrm{acosh}(1/\\sqrt\rho) - 1/\\sqrt{1-\rho}`
    at one exact point of :math:`(0, 1)`."""
    R = bx.exact(r)
    ac = (1 / R.sqrt()).acosh()
    return (1 - R).sqrt() + R * ac, ac - 1 / (1 - R).sqrt()


def _i_upper(chart: str, r1: Fraction, r2: Fraction) -> flint.arb:
    """Upper bound of :math:`i_\\pm(\rho)` on :math:`[r_1, r_2]` (L1).

    :math:`i_+` decreases (:math:`i_+' = 1/\\sqrt{1+\rho} - \\mathrm{asinh}(1/\\sqrt\rho) < 0`):
    its value at :math:`r_1`. :math:`i_-` is concave (:math:`i_-'` decreases): its value at an
    end where it is monotone on the box, else the smaller of the two tangent lines at the ends
    (a concave function lies below its tangents); crude bound 2 on :math:`[0, 1]` (:math:`i_- \\le
    1 + \rho\\ln(2/\\sqrt\rho) \\le 1 + \\ln 2`)."""
    if chart == "rot":
        if r1 == 0:
            return arb(1)
        R = bx.exact(r1)
        return arb((((1 + R).sqrt()) - R * (1 / R.sqrt()).asinh()).upper())
    if r1 == r2:
        return arb(1) if r1 == 0 else arb(0) if r1 == 1 else arb(_i_minus(r1)[0].upper())
    cands = []
    if 0 < r2 < 1:
        i2, d2 = _i_minus(r2)
        if d2 >= 0:
            return arb(i2.upper())
        cands.append(i2 + d2 * (bx.exact(r1) - bx.exact(r2)))
    if 0 < r1 < 1:
        i1, d1 = _i_minus(r1)
        if d1 <= 0:
            return arb(i1.upper())
        cands.append(i1 + d1 * (bx.exact(r2) - bx.exact(r1)))
    if not cands:
        return arb(2)
    return min((arb(c.upper()) for c in cands), key=float)


def htilde_value(a: flint.arb, b: flint.arb, sign: int, u: Fraction, beta_abs: Fraction
                 ) -> flint.arb:
    r""":math:`\tilde h(u) = \sqrt{ab}(F(x_i) - F(u)) - T(u)` at one point, from its definition
    (Carlson forms, closed-form T), :math:`c = \pm b|\beta|`, :math:`0 < |\beta| \le u \le 1`."""
    U, bet = bx.exact(u), bx.exact(beta_abs)
    t = (U / bet).sqrt()
    if sign > 0:
        c = b * bet
        Fi = bx.F(a, b, c, arb(0))
        Fu = bx.F(a, b, c, U, u_minus_beta=bx.exact(u + beta_abs))
        T = 2 * t.asinh()
    else:
        c = -b * bet
        Fi = bx.F(a, b, c, bet, u_minus_beta=arb(0))
        Fu = bx.F(a, b, c, U, u_minus_beta=bx.exact(u - beta_abs))
        T = 2 * t.acosh() if u > beta_abs else arb(0)
    return (a * b).sqrt() * (Fi - Fu) - T


def _monster_htilde(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|\tilde h(u)| \le K` for :math:`|\beta| \le u \le u_0` and every :math:`c \ne 0`
    (Sup. Sec. V; main text after Eq. (7)), :math:`\tilde h = \sqrt{ab}\tilde F - T` (L1).

    Charts ``rot`` (:math:`c > 0`) and ``osc`` (:math:`c < 0`): :math:`(u, \rho)` with
    :math:`u \in [0, u_0]`, :math:`\rho = |\beta|/u \in [0, 1]` (:math:`|\beta| = \rho u`, so
    every c with :math:`|\beta| \le u` is covered, :math:`c \to 0` included). Upper bound:
    :math:`u_{hi}\, i_\pm\, \sup_{[0,u_{hi}]}|Q| - K` (L1); at a point with :math:`u\rho > 0`
    the value is computed from its definition, :math:`\sqrt{ab}(F(x_i) - F(u)) - T(u)`
    (Carlson), so a counterexample is a genuine one. Defaults: the skate board,
    :math:`u_0 = 1/2`, :math:`K = 1/4`.
    """
    R = parse_region(region, {"a": SKATEBOARD[0], "b": SKATEBOARD[1], "u0": Fraction(1, 2),
                              "K": Fraction(1, 4)})
    u0, K = _point(R["u0"]), _point(R["K"])
    if not 0 < u0 < 1:
        raise ValueError("u0 must be in (0, 1)")
    one = Fraction(1)
    dom = {"a": R["a"], "b": R["b"], "u": (Fraction(0), u0), "rho": (Fraction(0), one)}
    charts = (Chart("rot", dict(dom), "c = b*rho*u > 0, u = u (x_i = 0)"),
              Chart("osc", dict(dom), "c = -b*rho*u < 0, u = u (x_i = beta = rho*u)"))

    def upper(chart: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b = B["a"], B["b"]
        u2 = box["u"][1]
        if u2 == 0:
            return -bx.exact(K)
        U2 = bx.exact(u2)
        return q_sup(U2, a, b) * U2 * _i_upper(chart, *box["rho"]) - bx.exact(K)

    def value(chart: str, pt: BoxT) -> flint.arb:
        B = _balls(pt)
        u, rho = pt["u"][0], pt["rho"][0]
        return htilde_value(B["a"], B["b"], 1 if chart == "rot" else -1, u, rho * u)

    def at_point(chart: str, pt: BoxT) -> flint.arb:
        if pt["u"][0] == 0 or pt["rho"][0] == 0:
            return upper(chart, pt)  # a family of points (c = 0 or u = 0): the enclosure
        return abs(value(chart, pt)) - bx.exact(K)

    def phys(chart: str, pt: BoxT) -> dict[str, flint.arb]:
        B = _balls(pt)
        sgn = 1 if chart == "rot" else -1
        out = {"c": sgn * B["b"] * B["rho"] * B["u"], "u": B["u"]}
        if pt["u"][0] != 0 and pt["rho"][0] != 0:
            out["h~"] = value(chart, pt)
        return out

    return Inequality("monster_htilde", f"|h~(u)| <= K = {K} for |c/b| <= u <= u0 = {u0} and "
                      "every c != 0, h~ = sqrt(ab) F~(u) - T(u), T the two-branch integral "
                      "(Sup. Sec. V)", "|h~(u)| - K", R, charts, upper, at_point,
                      physical=phys)


def _monster_htilde_full(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|\tilde h(u)| \le K` on the whole stated interval :math:`|\beta| \le u \le 1`,
    for every c with :math:`|c/b| \le \beta_{max} < 1/2` (Sup. Sec. V).

    Charts ``near_rot``, ``near_osc``: as :func:`_monster_htilde` with :math:`u \in [0, X]`,
    :math:`X = 1/2` (every c with :math:`|\beta| \le u`). Charts ``far_rot``, ``far_osc``:
    :math:`(u, |\beta|) \in [X, 1] \times [0, \beta_{max}]`. When :math:`g \ge 1`
    (:math:`1 - 2b - b/a > 0`, certified), :math:`Q \ge 0`, so :math:`\tilde h \ge 0` increases
    in u and, for :math:`u \in [u_1, u_2] \subset [X, 1]`,
    :math:`\tilde h(u) \le \tilde h(X) + w\,(h_2(X) - h_2(u_2))` with
    :math:`\tilde h(X) \le X\,i_\pm(|\beta|/X)\sup_{[0,X]}Q` (L1),
    :math:`\int_X^{u}Q\,dx = h_2(X) - h_2(u)` (:math:`h_2 = h_{a,b,0}`, Sup. Sec. III) and
    :math:`w = \sup_{x \ge X}\sqrt{x/(x-\beta)}` = 1 (:math:`c > 0`) or
    :math:`(1 - \beta_{max}/X)^{-1/2}` (:math:`c < 0`). Defaults: the skate board, K = 2,
    :math:`\beta_{max} = 1/4`.
    """
    R = parse_region(region, {"a": SKATEBOARD[0], "b": SKATEBOARD[1], "K": Fraction(2),
                              "beta_max": Fraction(1, 4)})
    K, bmax = _point(R["K"]), _point(R["beta_max"])
    X = Fraction(1, 2)
    if not 0 < bmax < X:
        raise ValueError("beta_max must be in (0, 1/2)")
    near = _monster_htilde({"a": R["a"], "b": R["b"], "u0": X, "K": K})
    one = Fraction(1)
    fdom = {"a": R["a"], "b": R["b"], "u": (X, one), "beta": (Fraction(0), bmax)}
    charts = (Chart("near_rot", dict(near.chart("rot").domain), near.chart("rot").meaning),
              Chart("near_osc", dict(near.chart("osc").domain), near.chart("osc").meaning),
              Chart("far_rot", dict(fdom), "c = b*beta > 0, u = u"),
              Chart("far_osc", dict(fdom), "c = -b*beta < 0, u = u"))

    def upper(chart: str, box: BoxT) -> flint.arb:
        if chart.startswith("near_"):
            return near.upper(chart[5:], box)
        B = _balls(box)
        a, b = B["a"], B["b"]
        if not (1 - 2 * b - b / a) > 0:
            return arb(0, "inf")
        Xb = bx.exact(X)
        b1, b2 = box["beta"]
        sub = "rot" if chart == "far_rot" else "osc"
        hX = Xb * _i_upper(sub, b1 / X, b2 / X) * q_sup(Xb, a, b)
        w = arb(1) if sub == "rot" else 1 / (1 - bx.exact(b2 / X)).sqrt()
        u2 = box["u"][1]
        h2_u2 = arb(0) if u2 == 1 else bx.h(a, b, arb(0), bx.exact(u2))
        tail = bx.h(a, b, arb(0), Xb) - h2_u2
        return arb((hX + w * tail).upper()) - bx.exact(K)

    def at_point(chart: str, pt: BoxT) -> flint.arb:
        if chart.startswith("near_"):
            return near.at_point(chart[5:], pt)
        u, bet = pt["u"][0], pt["beta"][0]
        if bet == 0:
            return upper(chart, pt)
        B = _balls(pt)
        v = htilde_value(B["a"], B["b"], 1 if chart == "far_rot" else -1, u, bet)
        return abs(v) - bx.exact(K)

    def phys(chart: str, pt: BoxT) -> dict[str, flint.arb]:
        if chart.startswith("near_"):
            assert near.physical is not None
            return near.physical(chart[5:], pt)
        B = _balls(pt)
        sgn = 1 if chart == "far_rot" else -1
        out = {"c": sgn * B["b"] * B["beta"], "u": B["u"]}
        if pt["beta"][0] != 0:
            out["h~"] = htilde_value(B["a"], B["b"], sgn, pt["u"][0], pt["beta"][0])
        return out

    return Inequality("monster_htilde_full", f"|h~(u)| <= K = {K} for |c/b| <= u <= 1 and "
                      f"every c != 0 with |c/b| <= {bmax}, h~ = sqrt(ab) F~(u) - T(u) (Sup. "
                      "Sec. V, the whole stated interval)", "|h~(u)| - K", R, charts, upper,
                      at_point, physical=phys)


# ----------------------------------------------------------------------------------------
# (L6) no Monster flip below |beta|
# ----------------------------------------------------------------------------------------
def _b_eff(box: BoxT, y: tuple[Fraction, Fraction]) -> tuple[Fraction, Fraction] | None:
    r"""The b range of the claimed bodies of the box, :math:`y_{min} \le b(a + 2) \le
    y_{max}`: :math:`b \ge y_{min}/(a_2 + 2)` and :math:`b \le y_{max}/(a_1 + 2)` there;
    ``None`` when the box has no such body. The claims' q decreases in b (K does, L6 iii;
    :math:`2\pi\sqrt{ab}` increases), so the lower end bounds them."""
    b_lo = max(box["b"][0], y[0] / (box["a"][1] + 2))
    b_hi = min(box["b"][1], y[1] / (box["a"][0] + 2))
    return None if b_lo > b_hi else (b_lo, b_hi)


def _concerned(pt: BoxT, y: tuple[Fraction, Fraction]) -> bool:
    """Whether the exact body of a point has y_min <= b (a + 2) <= y_max."""
    return y[0] <= pt["b"][0] * (pt["a"][0] + 2) <= y[1]


def _below_region(region: Mapping[str, Any] | None
                  ) -> tuple[dict[str, tuple[Fraction, Fraction]], tuple[Fraction, Fraction]]:
    """The region and the claimed range of y = b (a + 2): the keys ``y_min``, ``y_max`` when
    given (the atlas gives both), else no restriction (then they are not in the region)."""
    given = dict(region or {})
    ys: dict[str, Any] = {k: given.pop(k) for k in ("y_min", "y_max") if k in given}
    R = parse_region(given, {"a": SKATEBOARD[0], "b": SKATEBOARD[1]})
    if not (R["a"][0] > 0 and 0 < R["b"][0] <= R["b"][1] < 1):
        raise ValueError("need a > 0 and 0 < b < 1")
    if ys:
        R.update(parse_region(ys, {"y_min": Fraction(0),
                                   "y_max": R["b"][1] * (R["a"][1] + 2)}))
    y = (_point(R.get("y_min", (Fraction(0), Fraction(0)))),
         _point(R.get("y_max", (R["b"][1] * (R["a"][1] + 2),) * 2)))
    if not 0 <= y[0] <= y[1]:
        raise ValueError("need 0 <= y_min <= y_max")
    return R, y


def _y_words(R: Mapping[str, tuple[Fraction, Fraction]], y: tuple[Fraction, Fraction]) -> str:
    return (f" with {y[0]} <= b (a + 2) <= {y[1]}" if "y_min" in R or "y_max" in R else "")


def _below_charts(R: Mapping[str, tuple[Fraction, Fraction]]) -> tuple[Chart, Chart]:
    r"""Chart ``beta`` (:math:`p = c/b \in [0, 1]`) and chart ``c_ge_b``, the point p = 1 that
    covers every :math:`c \ge b` (L6 v). ``c_ge_b`` repeats a face of ``beta`` (a chart may
    overlap another): its midpoint, p = 1, is where K is largest when g increases, so the
    search tests it at once."""
    one = Fraction(1)
    return (Chart("beta", {"a": R["a"], "b": R["b"], "beta": (Fraction(0), one)},
                  "c = b*beta > 0 (|c/b| = beta), 0 < c <= b"),
            Chart("c_ge_b", {"a": R["a"], "b": R["b"], "beta": (one, one)},
                  "every c >= b, bounded by c = b (L6 v)"))


def _monster_no_below(region: Mapping[str, Any] | None) -> Inequality:
    r"""No Monster flip with :math:`u < |\beta|` for any :math:`c > 0`, for every body of a box
    of :math:`(a, b)`: :math:`K(p) < 2\pi\sqrt{ab}` for :math:`p = c/b \in (0, 1]` (L6; the
    point :math:`p = 1` covers :math:`c \ge b`, L6 v).

    Charts ``beta``: :math:`(a, b, p)`, :math:`p = |\beta| = c/b \in [0, 1]`, and ``c_ge_b``
    (:math:`p = 1`, every :math:`c \ge b`; :func:`_below_charts`). Region key ``y_min``
    (default 0): only the bodies with :math:`b(a + 2) \ge y_{min}` are claimed (the atlas gives
    a cell's :math:`y_0`, so that a box that holds the cell claims no body below it; q = -1 at
    the others). Upper bound: :func:`K_upper` :math:`- 2\pi\sqrt{a_1 b_1}` with
    :math:`b_1` raised to :func:`_b_eff`; at a point the exact :math:`K(p) - 2\pi\sqrt{ab}`
    (Carlson; :math:`p = 0`, c = 0, is no point of the statement). Region key ``y_max``
    likewise (default: the box's largest :math:`b(a + 2)`, no restriction); the atlas gives
    the cell's :math:`y_1`, so that the claim is about the cell exactly. Default: the skate
    board.
    """
    R, yr = _below_region(region)
    charts = _below_charts(R)

    def upper(name: str, box: BoxT) -> flint.arb:
        bb = _b_eff(box, yr)
        if bb is None:
            return arb(-1)  # no body of the box is claimed
        sab = (bx.exact(box["a"][0]) * bx.exact(bb[0])).sqrt()
        return K_upper(box["a"], bb, box["beta"]) - 2 * arb.pi() * sab

    def at_point(name: str, pt: BoxT) -> flint.arb:
        if not _concerned(pt, yr):
            return arb(-1)
        if pt["beta"][0] == 0:
            return arb(0, "inf")
        B = _balls(pt)
        return K_below(B["a"], B["b"], pt["beta"][0]) - 2 * arb.pi() * (B["a"] * B["b"]).sqrt()

    def phys(name: str, pt: BoxT) -> dict[str, flint.arb]:
        B = _balls(pt)
        return {"c": B["b"] * B["beta"], "K(|beta|)": K_below(B["a"], B["b"], pt["beta"][0]),
                "2 pi sqrt(ab)": 2 * arb.pi() * (B["a"] * B["b"]).sqrt()}

    return Inequality("monster_no_below", "no Monster flip with u < |c/b| for any c > 0: "
                      "sqrt(ab) F~(|c/b|) < 2 pi sqrt(ab) for 0 < c/b <= 1 (c >= b included) "
                      f"for every body of the box{_y_words(R, yr)} (main text, last "
                      "sentence on the Monster flip; Sup. Sec. V)",
                      "sqrt(ab) F~(|c/b|) - 2 pi sqrt(ab)", R, charts, upper, at_point,
                      physical=phys)


def _monster_below_small_ab(region: Mapping[str, Any] | None) -> Inequality:
    r"""Sup. Sec. V's necessary condition over a box of bodies: a Monster flip with
    :math:`u < |\beta|` requires :math:`ab \le [\ln(1+\sqrt2)/\pi]^2`; i.e. for every body
    of the box with :math:`2\pi\sqrt{ab} > 2\ln(1+\sqrt2)` and every :math:`c > 0`,
    :math:`K(c/b) < 2\pi\sqrt{ab}` (vacuous for the other bodies).

    Charts as :func:`_monster_no_below`; :math:`q = K(p) - 2\pi\sqrt{ab}` at a body
    above the bound, :math:`q = -1` at one below it or on it. Upper bound: -1 when
    :math:`2\pi\sqrt{a_2b_2} \le 2\ln(1+\sqrt2)` (no body of the box is concerned), else
    :func:`K_upper` :math:`- \max(2\pi\sqrt{a_1b_1}, 2\ln(1+\sqrt2))` (the bodies concerned
    have :math:`2\pi\sqrt{ab} > 2\ln(1+\sqrt2)`), at least -1.
    """
    R, yr = _below_region(region)
    charts = _below_charts(R)

    def bound() -> flint.arb:
        return 2 * (1 + arb(2).sqrt()).log()

    def upper(name: str, box: BoxT) -> flint.arb:
        bb = _b_eff(box, yr)
        if bb is None:
            return arb(-1)
        top = 2 * arb.pi() * (bx.exact(box["a"][1]) * bx.exact(bb[1])).sqrt()
        if top < bound() or top == bound():
            return arb(-1)  # every claimed body of the box has ab <= the bound
        sab = (bx.exact(box["a"][0]) * bx.exact(bb[0])).sqrt()
        floor = arb((2 * arb.pi() * sab).lower()).max(arb(bound().lower()))
        return (K_upper(box["a"], bb, box["beta"]) - floor).max(arb(-1))

    def at_point(name: str, pt: BoxT) -> flint.arb:
        if not _concerned(pt, yr):
            return arb(-1)
        B = _balls(pt)
        two_pi_sab = 2 * arb.pi() * (B["a"] * B["b"]).sqrt()
        if two_pi_sab < bound():
            return arb(-1)
        if pt["beta"][0] == 0 or not two_pi_sab > bound():
            return arb(0, "inf")
        return K_below(B["a"], B["b"], pt["beta"][0]) - two_pi_sab

    def phys(name: str, pt: BoxT) -> dict[str, flint.arb]:
        B = _balls(pt)
        return {"c": B["b"] * B["beta"], "ab": B["a"] * B["b"],
                "K(|beta|)": K_below(B["a"], B["b"], pt["beta"][0]),
                "2 pi sqrt(ab)": 2 * arb.pi() * (B["a"] * B["b"]).sqrt()}

    return Inequality("monster_below_small_ab", "a Monster flip with u < |c/b| requires ab <= "
                      f"{AB_PRINTED} = 0.0787 (Sup. Sec. V): for every body of the box with ab "
                      f"above it{_y_words(R, yr)} and every c > 0, sqrt(ab) F~(|c/b|) "
                      "< 2 pi sqrt(ab)",
                      "sqrt(ab) F~(|c/b|) - 2 pi sqrt(ab) (ab above the bound; -1 below it)",
                      R, charts, upper, at_point, physical=phys)


def _monster_below_needs_small_ab(region: Mapping[str, Any] | None) -> Inequality:
    r"""Sup. Sec. V as printed: a Monster flip with :math:`u < |\beta|` requires
    :math:`ab \le [\ln(1+\sqrt2)/\pi]^2`; i.e. for :math:`ab > ` that bound, :math:`K(|\beta|)
    < 2\pi\sqrt{ab}` for every :math:`c > 0`.

    Chart ``ab_beta``: :math:`(ab, |\beta|) \in [ab_{lo}, ab_{hi}] \times [0, \beta_{hi}]`, b
    fixed, :math:`a = ab/b`. Upper bound: :func:`K_upper` over :math:`a \in [ab_1/b, ab_2/b]`
    minus :math:`2\pi\sqrt{ab_1}` (L6; it replaced L2-L3's "K increases in :math:`|\beta|` and
    in a"); at a point the exact value. Defaults: b of Fig. 9,
    :math:`ab \in [0.0788, 0.2]` (just above the bound 0.078708), :math:`\beta_{hi} = 1`.
    """
    R = parse_region(region, {"b": FIG9[1], "ab": (Fraction("0.0788"), Fraction(1, 5)),
                              "beta_hi": Fraction(1)})
    b_q = _point(R["b"])
    chart = Chart("ab_beta", {"ab": R["ab"], "beta": (Fraction(0), _point(R["beta_hi"]))},
                  f"a = ab/b, b = {b_q}, c = b*beta > 0")

    def q_at(ab: Fraction, ab_k: Fraction, beta: Fraction) -> flint.arb:
        b = bx.exact(b_q)
        a = bx.exact(ab_k / b_q)
        return K_below(a, b, beta) - 2 * arb.pi() * bx.exact(ab).sqrt()

    def upper(name: str, box: BoxT) -> flint.arb:
        ab1, ab2 = box["ab"]
        return (K_upper((ab1 / b_q, ab2 / b_q), (b_q, b_q), box["beta"])
                - 2 * arb.pi() * bx.exact(ab1).sqrt())

    def at_point(name: str, pt: BoxT) -> flint.arb:
        return q_at(pt["ab"][0], pt["ab"][0], pt["beta"][0])

    def phys(name: str, pt: BoxT) -> dict[str, flint.arb]:
        ab, be = pt["ab"][0], pt["beta"][0]
        return {"a": bx.exact(ab / b_q), "b": bx.exact(b_q), "c": bx.exact(b_q * be),
                "ab": bx.exact(ab)}

    return Inequality("monster_below_needs_small_ab", "a Monster flip with u < |c/b| requires "
                      "ab <= [ln(1 + sqrt 2)/pi]^2 = 0.0787 (Sup. Sec. V): for ab above it, "
                      "sqrt(ab) F~(|c/b|) < 2 pi sqrt(ab) for every c > 0",
                      "sqrt(ab) F~(|c/b|) - 2 pi sqrt(ab)", R, (chart,), upper, at_point,
                      physical=phys)


def _monster_below_universal(region: Mapping[str, Any] | None) -> Inequality:
    r"""For every body with :math:`ab \ge ab_{min}` and every :math:`c > 0`, no Monster flip
    with :math:`u < |\beta|`: :math:`C_* < 2\pi\sqrt{ab_{min}}` (L4; the sharp constant for
    all bodies at once is :math:`ab = (C_*/2\pi)^2 = 0.17415`). One point chart ``ab``."""
    R = parse_region(region, {"ab_min": Fraction(1)})
    m = _point(R["ab_min"])
    chart = Chart("ab", {"ab_min": (m, m)}, "every (a, b, c) with ab >= ab_min, 0 < b < 1, c > 0")

    def q(name: str, box: BoxT) -> flint.arb:
        return c_star() - 2 * arb.pi() * bx.exact(box["ab_min"][0]).sqrt()

    return Inequality("monster_below_universal", f"sqrt(ab) F~(u) <= C* = {C_STAR} < 2 pi "
                      f"sqrt(ab) for u < |c/b| and ab >= {m}: no Monster flip below |c/b| "
                      "(hence eps >= arcsin sqrt|c/b| >= sqrt|c/b|)", "C* - 2 pi sqrt(ab_min)",
                      R, (chart,), q, q)


# ----------------------------------------------------------------------------------------
# Fig. 8
# ----------------------------------------------------------------------------------------
FIG8 = {"b": Fraction("0.0629"), "c": Fraction("1e-9")}


def _fig8_above_eps0(region: Mapping[str, Any] | None) -> Inequality:
    r"""Fig. 8: :math:`\epsilon > \epsilon_0 = \arcsin\sqrt{|c/b|}` for :math:`a \le 120`
    (c = 1e-9, b = 0.0629), i.e. :math:`u_S > |\beta| \iff F_a(|\beta|) > 2\pi` (L5).

    Chart ``a`` :math:`\in [a_{lo}, a_{hi}]` (default :math:`[0, 120]`; :math:`a = 0` is the
    continuous limit, F being finite there for :math:`u = |\beta| > 0`). Upper bound:
    :math:`2\pi - \min F` over the a-box (Carlson form with ball a, monotone :math:`R_F, R_J`);
    L5 alone would reduce it to the point :math:`a_{hi}`.
    """
    R = parse_region(region, {**FIG8, "a": (Fraction(0), Fraction(120))})
    b_q, c_q = _point(R["b"]), _point(R["c"])
    if not (c_q > 0 and 0 < b_q < 1):
        raise ValueError("Fig. 8 is stated for c > 0, 0 < b < 1")
    chart = Chart("a", {"a": R["a"], "b": R["b"], "c": R["c"]}, "a = a, u = |c/b|")
    u = c_q / b_q

    def q(name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        Fv = bx.F(B["a"], B["b"], B["c"], bx.exact(u), u_minus_beta=bx.exact(2 * u))
        return 2 * arb.pi() - Fv

    return Inequality("fig8_above_eps0", f"eps > eps0 = arcsin sqrt|c/b|, i.e. F_a(|c/b|) > 2 pi, "
                      f"for a in [{R['a'][0]}, {R['a'][1]}], b = {b_q}, c = {c_q} (Sup. Sec. VI, "
                      "Fig. 8)", "2 pi - F_a(|c/b|)", R, (chart,), q, q)


def _printed(cid: str, statement: str, quantity: str, defaults: dict[str, Any],
             value: Any) -> Any:
    def builder(region: Mapping[str, Any] | None) -> Inequality:
        R = parse_region(region, defaults)
        chart = Chart("point", dict(R), "the stated parameters")

        def q(name: str, box: BoxT) -> flint.arb:
            P = {k: bx.exact(_point(v)) for k, v in box.items()}
            return abs(value(P) - P["printed"]) - P["half"]

        return Inequality(cid, statement, quantity, R, (chart,), q, q)

    return builder


def _eps0(P: Mapping[str, flint.arb]) -> flint.arb:
    return (P["c"] / P["b"]).sqrt().asin()


def _ab_bound(P: Mapping[str, flint.arb]) -> flint.arb:
    return ((1 + arb(2).sqrt()).log() / arb.pi()) ** 2


FLIP_BUILDERS = {
    "monster_htilde": _monster_htilde,
    "monster_htilde_full": _monster_htilde_full,
    "monster_no_below": _monster_no_below,
    "monster_below_needs_small_ab": _monster_below_needs_small_ab,
    "monster_below_small_ab": _monster_below_small_ab,
    "monster_below_universal": _monster_below_universal,
    "fig8_above_eps0": _fig8_above_eps0,
    "fig8_eps0": _printed("fig8_eps0", "eps0 = arcsin sqrt|c/b| = 1.26e-4 to the printed digits "
                          "for c = 1e-9, b = 0.0629 (Fig. 8 caption)",
                          "|eps0 - printed| - half a unit of the last printed digit",
                          {**FIG8, "printed": Fraction("1.26e-4"), "half": Fraction("5e-7")},
                          _eps0),
    "sup5_ab_value": _printed("sup5_ab_value", "[ln(1 + sqrt 2)]^2/pi^2 = 0.079 to the printed "
                              "digits (Sup. Sec. V)",
                              "|[ln(1 + sqrt 2)/pi]^2 - printed| - half a unit of the last "
                              "printed digit",
                              {"printed": Fraction("0.079"), "half": Fraction("0.0005")},
                              _ab_bound),
}
BUILDERS = FLIP_BUILDERS

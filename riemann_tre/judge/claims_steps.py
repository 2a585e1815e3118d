r"""The checker's statements of the supplement's proof steps (Sup. Sec. III and IV).

Each claim is written from the paper's definitions with :mod:`.omega`: :math:`g = G` with
:math:`\eta = b/a`, :math:`h'(u) = 1/u - G(u)/\sqrt{u(u-\beta)}`, :math:`h_1, h` as in
:mod:`.claims_h`. Coordinates: :math:`s = c/c_T`, :math:`c_T = b\varepsilon_T`,
:math:`\varepsilon_T = e^{-2\pi\sqrt{ab} - M(u_0)}`, so :math:`|\beta| = |s|\varepsilon_T`;
:math:`\tau \in [0, 1]` with :math:`u = L^{1-\tau}u_0^\tau` (:math:`L = |\beta|` or
:math:`\sqrt{|\beta|}`). Where a lemma's form is used on boxes, a point (a counterexample) is
also evaluated from the definition and the two enclosures intersected (``_meet``).
Lemmas (each proved by sympy in ``tests/test_judge_steps.py``):

(L1) :math:`Q(x) = \frac{G(x) - 1}{x} = \frac{N^2 - D^2}{xD(N + D)}
= \frac{(1 - 2b - \eta) + x(b^2 + \eta)}{D(N + D)}`, :math:`N = 1 - bx`,
:math:`D = \sqrt{(1-x)(1+\eta x)}`, as :math:`N^2 - D^2 = x(1 - 2b - \eta) + x^2(b^2 + \eta)`;
continuous at :math:`x = 0`, where it is :math:`G'(0)`.

(L2) :math:`\int dx/\sqrt{x(x+p)} = 2\ln(\sqrt x + \sqrt{x + p})` (:math:`p \ge 0`).

(L3) :math:`((1-x)^{-1/2} - 1)/x = 1/(\sqrt{1-x}(1 + \sqrt{1-x}))`.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction

import flint

from riemann_tre.judge import claims_h as jh
from riemann_tre.judge import omega as om
from riemann_tre.judge.spec import Box, Interval, Region, Spec, point_of, register

arb = flint.arb
ZERO, ONE = Fraction(0), Fraction(1)
RANGE = "c_T = b exp(-2 pi sqrt(ab) - M(u0))"
PROP1 = "Proposition 1, proof, c > 0 (Sup. Sec. III)"
AB = ("a", "b", "u0")
Charts = Callable[[Region], dict[str, dict[str, Interval]]]
Qf = Callable[[Region, str, Box], flint.arb]


Q = om.Q  # (G - 1)/x without cancellation (lemma L1 of the steps, L1 of the flip)


def _meet(x: flint.arb, y: flint.arb) -> flint.arb:
    """Two enclosures of one number: their intersection (non-finite if they are disjoint)."""
    return x.intersection(y) if x.overlaps(y) else arb(0, "inf")


def _eps_T(a: flint.arb, b: flint.arb, R: Region) -> flint.arb:
    return (-2 * arb.pi() * (a * b).sqrt() - om.M(om.hull(*R["u0"]))).exp()


def _ab(box: Box) -> tuple[dict[str, flint.arb], flint.arb, flint.arb, flint.arb]:
    B = jh.balls(box)
    return B, B["a"], B["b"], B["b"] / B["a"]


def _reg(cid: str, ref: str, text: str, keys: tuple[str, ...], charts: Charts, up: Qf,
         pt: Qf | None = None) -> None:
    """Register a spec whose statement is ``text (ref); region``."""
    register(Spec(cid, ref, lambda R: f"{text} ({ref}); {jh.where(R, keys)}", charts, up,
                  pt or up))


def _chart(var: str, end: str | None, name: str = "c") -> Charts:
    """One chart ``name`` in ``(a, b, var)``, ``var`` in ``[0, R[end]]`` (``[0, 1]``)."""
    return lambda R: {name: {"a": R["a"], "b": R["b"],
                             var: (ZERO, point_of(R, end) if end else ONE)}}


# Proposition 1's proof: h' on the log chart u = L^(1 - tau) u0^tau
def _log_charts(sign: int) -> Charts:
    return lambda R: {"log": {"a": R["a"], "b": R["b"], "tau": (ZERO, ONE), "s": (
        (-ONE, -point_of(R, "s_min")) if sign < 0 else (point_of(R, "s_min"), ONE))}}


def _log_q(kind: str) -> Qf:
    r"""``"neg"``: :math:`h' + 1/2` (:math:`c < 0`, :math:`L = \beta > 0`, :math:`u - \beta =
    \beta((u_0/\beta)^\tau - 1) \ge 0` without cancellation); ``"r"``: :math:`h' - r`,
    :math:`r = 1/u - 1/(\sqrt{u(u+|\beta|)}\sqrt{1-u})`; ``"sqrt"``: :math:`h'` (both
    :math:`c > 0`, :math:`u - \beta = u + |\beta|`, :math:`L = |\beta|`, resp.
    :math:`\sqrt{|\beta|}`)."""
    def q(R: Region, ch: str, box: Box) -> flint.arb:
        B, a, b, eta = _ab(box)
        eps = abs(B["s"]) * _eps_T(a, b, R)
        L = eps.sqrt() if kind == "sqrt" else eps
        grow = (B["tau"] * (om.hull(*R["u0"]) / L).log()).exp()  # (u0/L)^tau >= 1
        u = L * grow
        if kind == "neg":
            return om.h_prime(u, b, eta, eps, eps * (grow - 1).nonnegative_part()) + arb(1) / 2
        hp = om.h_prime(u, b, eta, -eps, u + eps)
        return hp if kind == "sqrt" else hp - 1 / u + 1 / ((u * (u + eps)).sqrt() * (1 - u).sqrt())
    return q


for _cid, _sg, _kind, _txt in (
        ("hprime_c_neg", -1, "neg", "h'(u) <= -1/2 for |c/b| < u < u0 and -c_T <= c <= "
                                    "-s_min c_T"),
        ("hprime_le_r", 1, "r", "h'(u) <= r(u) = 1/u - 1/(sqrt(u(u + |c/b|)) sqrt(1 - u)) for "
                                "|c/b| < u < u0 and s_min c_T <= c <= c_T"),
        ("hprime_nonpos_sqrt", 1, "sqrt", "h'(u) <= 0 for sqrt|c/b| <= u <= u0 and s_min c_T "
                                          "<= c <= c_T")):
    _reg(_cid, "Proposition 1, proof (Sup. Sec. III)",
         f"{_txt}, {RANGE}, h'(u) = 1/u - g(u)/sqrt(u(u + c/b))", (*AB, "s_min"),
         _log_charts(_sg), _log_q(_kind))


# The maximum u_m for c > 0: g' > 0, G'(|beta|) > 0, h'(u0) < 0, at (a, b) and in the tail
def _dlog_g(lo: Fraction, hi: Fraction, b: flint.arb, eta: flint.arb) -> flint.arb:
    """:math:`-G'(x)/G(x)` for every :math:`x \\in [lo, hi]` (:func:`.omega.G_prime`), where
    :math:`G > 0` is certain (then :math:`-G'/G < 0` iff :math:`G' > 0`)."""
    g = om.G(om.hull(lo, hi), b, eta)
    return -om.G_prime(lo, hi, b, eta) / g if g > 0 else arb(0, "inf")


def _h_beta(X: Fraction, b: flint.arb, eta: flint.arb, eps: flint.arb) -> flint.arb:
    r""":math:`h(|\beta|)` for :math:`c = b\varepsilon > 0`, every :math:`\varepsilon` of the
    ball: the corner at :math:`u = |\beta|`, :math:`r = \beta/u = -1` (:func:`.omega.corner_h1`,
    :func:`.omega.corner_h2`; :math:`u = |\beta|` closes the corner :math:`|\beta| < u \le X`,
    and :math:`h` is continuous there for :math:`c > 0`)."""
    return om.corner_h1(X, b, eta, -eps, arb(-1)) + om.corner_h2(X, b, eta)


def _gp_beta(m: flint.arb, hb: flint.arb, b: flint.arb, eta: flint.arb, eps: flint.arb,
             s_hi: flint.arb) -> flint.arb:
    r""":math:`-G'(|\beta|) \le 1 - e^{m + h(|\beta|)}k/s_{hi}`, :math:`k = 1 - G(|\beta|)/\sqrt2`
    (if :math:`k > 0`): with :math:`f = e^{-2\pi\sqrt{ab} + h}`, :math:`|\beta| =
    s e^{-2\pi\sqrt{ab} - m}`, :math:`G' = f h' - 1` and :math:`h'(|\beta|) = k/|\beta|` (as
    :math:`|\beta| - \beta = 2|\beta|`): :math:`f h' = e^{m + h}k/s` (sympy: tests)."""
    k = 1 - om.G(eps, b, eta) / arb(2).sqrt()
    return 1 - (m + hb).exp() * k / s_hi if k > 0 else arb(0, "inf")


def _gprime_q(R: Region, box: Box, at_point: bool) -> flint.arb:
    r""":math:`q = -G'(|\beta|)`; :math:`s = 0` (:math:`c = 0`) is no point of the statement
    (:math:`q := -1`); over a box :math:`1/s \ge 1/s_{hi}`; at a point also
    :math:`1 - f h'` from the definitions."""
    B, a, b, eta = _ab(box)
    lo, hi = box["s"]
    if hi == 0 or (at_point and lo == 0):
        return arb(-1)
    eps, m = B["s"] * _eps_T(a, b, R), om.M(om.hull(*R["u0"]))
    if not at_point:
        return _gp_beta(m, _h_beta(point_of(R, "X"), b, eta, eps), b, eta, eps, om.exact(hi))
    hb = jh.h_at(eps, b, eta, -eps, 2 * eps)
    f = (-2 * arb.pi() * (a * b).sqrt() + hb).exp()
    return _meet(1 - f * om.h_prime(eps, b, eta, -eps, 2 * eps),
                 _gp_beta(m, hb, b, eta, eps, om.exact(hi)))


_reg("g_increasing", PROP1, "g'(x) > 0 on [0, u0], g(x) = (1 - bx)/sqrt((1 - x)(1 + bx/a)), "
     "stated as -g'/g < 0", AB, _chart("x", "u0", "x"),
     lambda R, ch, box: _dlog_g(*box["x"], *_ab(box)[2:]))
_reg("Gprime_at_beta", PROP1, "G'(|c/b|) > 0, G(u) = f(u) - u, f(u) = exp(-2 pi sqrt(ab) + "
     f"h(u)), for 0 < c <= c_T, {RANGE}", (*AB, "X"), _chart("s", None),
     lambda R, ch, box: _gprime_q(R, box, False), lambda R, ch, pt: _gprime_q(R, pt, True))


def _hp_u0(R: Region, ch: str, box: Box) -> flint.arb:
    B, a, b, eta = _ab(box)
    return om.h_prime(om.hull(*R["u0"]), b, eta, -B["s"] * _eps_T(a, b, R))


_reg("hprime_at_u0", PROP1, f"h'(u0) < 0 (so G'(u0) < 0) for 0 <= c <= c_T, {RANGE}", AB,
     _chart("s", None), _hp_u0)


def _um_charts(R: Region) -> dict[str, dict[str, Interval]]:
    d = jh._tail_dims(R, with_beta=False)
    e = {**d, "eps": (ZERO, jh.beta_cap(point_of(R, "ab_min"), jh._tail_m(R)))}
    return {"g": {**d, "x": (ZERO, point_of(R, "u0"))}, "beta": e, "u0": dict(e)}


def _um_q(R: Region, ch: str, box: Box, at_point: bool) -> flint.arb:
    r"""In :math:`(b, \eta, \varepsilon = c/b)`: ``g`` :math:`-G'/G`; ``u0`` :math:`h'(u_0)`;
    ``beta`` :func:`_gp_beta` with :math:`s_{hi} = 1`, an upper bound of :math:`-G'(|\beta|)`
    for every :math:`a = b/\eta` and :math:`c = b\varepsilon` of the range (:math:`s \le 1`;
    :math:`m` = ``K`` if ``K > 0``, else :math:`M(u_0)`; :math:`\varepsilon = 0` is no point
    of it)."""
    Bl = jh.balls(box)
    b, eta = Bl["b"], Bl["eta"].nonnegative_part()
    if ch == "g":
        return _dlog_g(*box["x"], b, eta)
    eps = Bl["eps"].nonnegative_part()
    if ch == "u0":
        return om.h_prime(om.hull(*R["u0"]), b, eta, -eps)
    if box["eps"][1] == 0 or (at_point and box["eps"][0] == 0):
        return arb(-1)
    X = point_of(R, "X")
    hb = jh.h_at(eps, b, eta, -eps, 2 * eps) if at_point else _h_beta(X, b, eta, eps)
    return _gp_beta(jh._tail_m(R), hb, b, eta, eps, arb(1))


_reg("um_tail", "Proposition 1, proof, c > 0, for ab large enough (Sup. Sec. III)",
     "g' > 0 on [0, u0], G'(|c/b|) > 0 and h'(u0) < 0 for every ab >= ab_min (a = infinity "
     "included, eta = b/a in [0, b_max^2/ab_min]) and every 0 < c <= b exp(-2 pi sqrt(ab) - m), "
     "m = M(u0) (K if K > 0), every b of the region", ("b", "ab_min", "u0", "X", "K"),
     _um_charts, lambda R, ch, box: _um_q(R, ch, box, False),
     lambda R, ch, pt: _um_q(R, ch, pt, True))


# The c > 0 asymptotics h' ~ A = 1/u - 1/sqrt(u(u + |c/b|))
def _equiv_q(R: Region, box: Box, at_point: bool) -> flint.arb:
    r""":math:`h'(t)/A(t) - K` at :math:`t = \sqrt{|\beta|}`, :math:`c > 0`. With :math:`u = t`,
    :math:`|\beta| = t^2`: :math:`h'(t) = (1 - G(t)/\sqrt{1+t})/t`, :math:`A(t) = (1 -
    1/\sqrt{1+t})/t`, so :math:`h'/A = 1 - (G - 1)/(\sqrt{1+t} - 1) = 1 - Q(t)(1 + \sqrt{1+t})`
    (sympy: tests), continuous at :math:`t = 0`: the limit :math:`c \to 0^+` is
    :math:`1 - 2G'(0)`."""
    B, a, b, eta = _ab(box)
    t = (B["s"] * _eps_T(a, b, R)).nonnegative_part().sqrt()
    K = om.hull(*R["K"])
    lemma = 1 - Q(t, b, eta) * (1 + (1 + t).sqrt()) - K
    if at_point and box["s"][0] > 0:
        A = 1 / t - 1 / (t * (t + t * t)).sqrt()
        return _meet(om.h_prime(t, b, eta, -t * t, t + t * t) / A - K, lemma)
    return lemma


def _approx_q(R: Region, ch: str, box: Box) -> flint.arb:
    r""":math:`|Q(x)| - K`. Exactly :math:`h' - A = -(G - 1)/\sqrt{u(u+|\beta|)} =
    -Q(u)\sqrt{u/(u + |\beta|)}`, whose sup over :math:`c > 0` is :math:`|Q(u)|`
    (:math:`c \to 0^+`): the statement is :math:`|Q| \le K` on :math:`]0, u_0]`."""
    B, a, b, eta = _ab(box)
    return abs(Q(B["x"], b, eta)) - om.hull(*R["K"])


_reg("hprime_equiv_sqrt", PROP1, "h'(u)/(1/u - 1/sqrt(u(u + |c/b|))) <= K at u = sqrt|c/b|, "
     f"for 0 < c <= c_T ({RANGE}) and in the limit c -> 0+: the negation of 'h' is equivalent "
     "to 1/u - 1/sqrt(u(u + |c/b|)) on [|c/b|, sqrt|c/b|]'", (*AB, "K"), _chart("s", None),
     lambda R, ch, box: _equiv_q(R, box, False), lambda R, ch, pt: _equiv_q(R, pt, True))
_reg("hprime_minus_approx", "Proposition 1, proof, c > 0, corrected (Sup. Sec. III)",
     "|h'(u) - (1/u - 1/sqrt(u(u + |c/b|)))| <= K for every c > 0 and 0 < u <= u0, i.e. "
     "|(g(x) - 1)/x| <= K on ]0, u0]", (*AB, "K"), _chart("x", "u0", "x"), _approx_q)


# Sup. Sec. III: the step of the h1 bound and the majorant of h2
def _h1_step_charts(R: Region) -> dict[str, dict[str, Interval]]:
    m, X, u0 = point_of(R, "s_min"), point_of(R, "X"), point_of(R, "u0")
    return {n: {"a": R["a"], "b": R["b"], "s": s, "u": (X, u0)}
            for n, s in (("far", (m, ONE)), ("neg", (-ONE, -m)))}


def _h1_step_q(R: Region, ch: str, box: Box) -> flint.arb:
    r""":math:`|h_1(u)| - |\int_u^1 d|/\sqrt{1-u_0}`, :math:`d = 1/\sqrt{x(x-\beta)} - 1/x`,
    :math:`\int_u^1 d = 2\ln\frac{1 + \sqrt{1-\beta}}{1 + \sqrt{1 - \beta/u}}` (L2 with
    :math:`p = -\beta`, minus :math:`\int dx/x`), :math:`h_1` by :func:`.claims_h.h1_interval`."""
    B, a, b, eta = _ab(box)
    beta = -B["s"] * _eps_T(a, b, R)
    lo, hi = box["u"]
    d = 2 * ((1 + (1 - beta).sqrt()) / (1 + (1 - beta / om.hull(lo, hi)).sqrt())).log()
    return abs(jh.h1_interval(lo, hi, b, eta, beta)) - abs(d) / (1 - om.hull(*R["u0"])).sqrt()


_reg("h1_step", "Sup. Sec. III, step of the h1 bound",
     "|h1(u)| <= (1/sqrt(1 - u0)) |int_u^1 (1/sqrt(x(x - beta)) - 1/x) dx| for |c/b| < u <= u0 "
     f"and |c| <= c_T ({RANGE}), searched on X <= u <= u0 and s_min c_T <= |c| <= c_T",
     (*AB, "X", "s_min"), _h1_step_charts, _h1_step_q)


def _maj_charts(R: Region) -> dict[str, dict[str, Interval]]:
    d = {"b": R["b"], "theta": (ZERO, point_of(R, "theta_max"))}
    return {"near": {**d, "x": (ZERO, Fraction(1, 2))}, "far": {**d, "y": (ZERO, Fraction(3, 4))}}


def _maj_q(R: Region, ch: str, box: Box, at_point: bool) -> flint.arb:
    r"""The lower half :math:`1 - G - m \le 0`, :math:`m = (1-x)^{-1/2} - 1`, :math:`\eta =
    2(1-b)\theta`, scaled: ``near`` divided by :math:`x` (:math:`-Q - m/x`, L1 and L3;
    :math:`x = 0` the limit :math:`-G'(0) - 1/2`), ``far`` (:math:`x = 1 - y^2`) times
    :math:`y = \sqrt{1-x}`: :math:`2y - 1 - yG`, :math:`yG = (1 - bx)/\sqrt{1 + \eta x}`
    (:math:`y = 0` the limit :math:`x \to 1`)."""
    Bl = jh.balls(box)
    b, eta = Bl["b"], (2 * (1 - Bl["b"]) * Bl["theta"]).nonnegative_part()
    if ch == "near":
        x = Bl["x"]
        r = (1 - x).sqrt()
        lemma = -Q(x, b, eta) - 1 / (r * (1 + r))
        inner = box["x"][0] > 0
        return _meet((2 - om.G(x, b, eta) - 1 / r) / x, lemma) if at_point and inner else lemma
    y = Bl["y"]
    x = 1 - y * y
    lemma = 2 * y - 1 - (1 - b * x) / (1 + eta * x).sqrt()
    return _meet(y * (2 - om.G(x, b, eta)) - 1, lemma) if at_point and box["y"][0] > 0 else lemma


_reg("h2_majorant", "Sup. Sec. III, majorant of h2",
     "|g(x) - 1| = |1 - bx - sqrt((1-x)(1-x/alpha))|/sqrt((1-x)(1-x/alpha)) <= (1 - sqrt(1-x))"
     "/sqrt(1-x) on ]0, 1[ for every a >= b/(2(1-b) theta_max) (a = infinity included, theta = "
     "b/(2(1-b)a)); the half g - 1 <= (1-x)^(-1/2) - 1 holds as 1 - bx <= 1 <= sqrt(1 + bx/a), "
     "the half 1 - g <= (1-x)^(-1/2) - 1 is the inequality", ("b", "theta_max"), _maj_charts,
     lambda R, ch, box: _maj_q(R, ch, box, False), lambda R, ch, pt: _maj_q(R, ch, pt, True))


# Sup. Sec. IV: the Dzhanibekov h(c)
def _dzh_h(box: Box) -> flint.arb:
    r""":math:`h(c) = \sqrt{ab}F_c(0) - 2\ln\frac{\sqrt b + \sqrt{b + c}}{\sqrt c}` for every
    body and every :math:`c` of the box, :math:`\sqrt{ab}F_c(0) = S(0)` (:math:`\beta = -c/b
    < 0`).

    By L2 the logarithm is :math:`\int_0^1 dx/\sqrt{x(x+p)}`, :math:`p = c/b`, so
    :math:`h(c) = \int_0^1 (G - 1)\,w_p\,dx`, :math:`w_p = (x(x+p))^{-1/2} > 0`. Over the box:

    * :math:`G = (1 - bx)(1-x)^{-1/2}(1 + bx/a)^{-1/2}` decreases in :math:`b` and increases
      in :math:`a` at each :math:`x` (each factor is positive and monotone): between the
      :math:`G` of the corners :math:`(a_{lo}, b_{hi})` and :math:`(a_{hi}, b_{lo})`;
    * for one body, :math:`G - 1 = xQ` has the sign of :math:`A + Bx` (L1:
      :math:`A = 1 - 2b - \eta`, :math:`B = b^2 + \eta > 0`), so it is :math:`\le 0` on
      :math:`[0, s]` and :math:`\ge 0` on :math:`[s, 1)`, :math:`s = \max(0, -A/B)` (and
      :math:`s < 1`: :math:`A + B = (1 - b)^2 > 0`);
    * :math:`w_p` decreases in :math:`p`, and :math:`p \in [lo/b_{hi}, hi/b_{lo}]`.

    (The three monotonicities and :math:`A + B = (1 - b)^2`: sympy in
    ``tests/test_judge_steps.py``, ``test_dzh_box_monotonicities``.)

    So :math:`h \le J(a_{hi}, b_{lo}; p_{lo}, p_{hi})` and
    :math:`h \ge J(a_{lo}, b_{hi}; p_{hi}, p_{lo})`, where :math:`J(a, b; p_+, p_-) =
    \int_s^1 (G-1)w_{p_+} + \int_0^s (G-1)w_{p_-}` for the body :math:`(a, b)` (its
    :math:`s`). Each piece :math:`\int_u^1 (G - 1)w_p` is :math:`S(u) - 2\ln(1 + \sqrt{1+p})
    + 2\ln(\sqrt u + \sqrt{u + p})` (L2; :math:`S` an Arb integral at one body) for
    :math:`p > 0`, :math:`S|_{\beta=0}(u) + \ln u` for :math:`p = 0 < u`, and the limit
    :math:`h_2(0) = \int_0^1 (G - 1)/x` (:func:`.omega.corner_h2` at :math:`X = 2^{-40}`,
    whose ball holds every :math:`h_2(u)`, :math:`0 \le u \le X`) for :math:`p = u = 0`
    (:math:`c = 0` stands for :math:`c \to 0`, dominated convergence). At a point box both
    bounds are :math:`h(c)` itself."""
    lo, hi = box["c"]
    (a0, a1), (b0, b1) = box["a"], box["b"]
    if not (a0 > 0 and 0 < b0 and b1 < 1):
        return arb(0, "inf")
    p_lo, p_hi = lo / b1, hi / b0  # exact rationals

    def piece(a: Fraction, b: Fraction, u: Fraction, p: Fraction) -> flint.arb:
        B, eta = om.exact(b), om.exact(b / a)
        if p == 0:
            if u == 0:
                return om.corner_h2(Fraction(1, 2**40), B, eta)
            U = om.exact(u)
            return om.S(U, B, eta, arb(0)) + U.log()
        P = om.exact(p)
        if u == 0:
            S0 = om.S(arb(0), B, eta, -P, lower="zero")
            return S0 - 2 * (1 + (1 + P).sqrt()).log() + P.log()
        U = om.exact(u)
        return (om.S(U, B, eta, -P, u_minus_beta=U + P) - 2 * (1 + (1 + P).sqrt()).log()
                + 2 * (U.sqrt() + (U + P).sqrt()).log())

    def J(a: Fraction, b: Fraction, p_pos: Fraction, p_neg: Fraction) -> flint.arb:
        A = 1 - 2 * b - b / a
        if A >= 0:
            return piece(a, b, ZERO, p_pos)
        s = -A / (b * b + b / a)
        return piece(a, b, s, p_pos) + piece(a, b, ZERO, p_neg) - piece(a, b, s, p_neg)

    top, bot = J(a1, b0, p_lo, p_hi), J(a0, b1, p_hi, p_lo)
    if not (top.is_finite() and bot.is_finite()):
        return arb(0, "inf")
    return arb(bot.lower()).union(arb(top.upper()))


_reg("dzh_h_bound", "Sup. Sec. IV",
     "|h(c)| <= 2 ln 2 for 0 < c <= c_max, h(c) = sqrt(ab) Delta phi(c) - 2 ln((sqrt b + sqrt(b "
     "+ c))/sqrt c), Delta phi(c) = F_c(0) = int_0^1 omega (h without the printed extra factor "
     "1/sqrt(ab))", ("a", "b", "c_max"), _chart("c", "c_max"),
     lambda R, ch, box: abs(_dzh_h(box)) - 2 * arb(2).log())

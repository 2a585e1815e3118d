"""Every prover enclosure tied to its definition (issue 19, part 3).

:data:`DEFINITIONS` maps the qualified name of each enclosure function of
``riemann_tre.certify`` (``boxes``, ``tail``, ``um``, ``flip``) to a :class:`Definition`:

* ``evaluate(point) -> [(value, tol), ...]``: the defining quantity at one exact point,
  written from the paper with mpmath only (quadrature ``mpmath.quad`` for integrals, closed
  forms where the paper gives them, numerical differentiation for derivatives), at
  :data:`DPS` digits inside ``mpmath.workdps``. ``tol`` is an absolute error bound of the
  value (the quadrature's own error estimate, times a safety factor, plus rounding).
  **Nothing in the evaluators imports riemann_tre**;
* ``adaptors``: how to draw a box (hypothesis ``draw``), draw an exact point in it and call
  the enclosure on the box's balls (the only place riemann_tre is called, through its
  qualified name);
* ``side``: ``"both"`` (the ball must contain the value), ``"upper"`` (a one-sided upper
  bound: its upper end must be >= the value) or ``"lower"``.

Definitions (paper, Sup. Sec. III-V): :math:`g(x) = (1-bx)/\\sqrt{(1-x)(1+bx/a)}`,
:math:`\\eta = b/a`, :math:`Q = (g-1)/x`, :math:`\\omega = \\frac1b\\frac{(1-bx)\\,dx}
{\\sqrt{x(x-\\beta)(1-x)(x-\\alpha)}} = \\frac{g(x)\\,dx}{\\sqrt{ab}\\sqrt{x(x-\\beta)}}`,
:math:`F(u) = \\int_u^1\\omega`, :math:`h = \\sqrt{ab}F + \\ln u`,
:math:`h_2 = \\int_u^1 Q`, :math:`h_1 = h - h_2`, :math:`h' = 1/u - g(u)/\\sqrt{u(u-\\beta)}`,
:math:`M(u_0)`, :math:`c_T`, Carlson's :math:`R_F, R_J` by their defining integrals, the
Dzhanibekov :math:`h(c) = \\sqrt{ab}F_c(0) - 2\\ln\\frac{\\sqrt b + \\sqrt{b+c}}{\\sqrt c}`.

Quadrature: the integrands are made smooth by substitutions (no identity of the prover is
used): near the lower end :math:`t = 2\\ln(\\sqrt x + \\sqrt{x-\\beta})`, so that
:math:`dx/\\sqrt{x(x-\\beta)} = dt` (a log scale, the branch points :math:`0, \\beta` are
absorbed), near :math:`x = 1` :math:`x = 1 - y^2`; then Gauss-Legendre on pieces split
geometrically towards the remaining singularity.
"""

from __future__ import annotations

import importlib
import math
import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import flint
import mpmath

#: Digits of the definitions (the enclosures run at ``working_dps(ENCLOSURE_DPS)``).
DPS = 26
#: Digits asked of the enclosures (``riemann_tre.core.precision.working_dps`` adds guard digits).
ENCLOSURE_DPS = 15
#: Relative rounding allowance of a definition's value.
REL = mpmath.mpf(10) ** -(DPS - 6)

Point = dict[str, Any]
Value = list[tuple[Any, Any]]  # (value, absolute tolerance) per component

F1 = Fraction(1)
HALF = Fraction(1, 2)
TINY = Fraction(1, 10**30)


# ========================================================================================
# Point evaluators (mpmath only; no riemann_tre)
# ========================================================================================
def mp(q: Any) -> mpmath.mpf:
    """An exact rational (or mpf) as an mpf at the current precision."""
    if isinstance(q, Fraction):
        return mpmath.mpf(q.numerator) / q.denominator
    if isinstance(q, int):
        return mpmath.mpf(q)
    return mpmath.mpf(q)


def _quad(f: Callable[[Any], Any], pts: Sequence[Any]) -> tuple[Any, Any]:
    """Gauss-Legendre on consecutive pieces; (value, error estimate)."""
    total, err = mpmath.mpf(0), mpmath.mpf(0)
    for lo, hi in zip(pts[:-1], pts[1:], strict=True):
        if hi <= lo:
            continue
        v, e = mpmath.quad(f, [lo, hi], method="gauss-legendre", error=True, maxdegree=8)
        total += v
        err += e
    return total, err


def _result(v: Any, err: Any, scale: Any = 1) -> tuple[Any, Any]:
    tol = 10 * err + REL * (abs(v) + abs(mp(scale)))
    assert tol < mpmath.mpf(10) ** -18 * (1 + abs(v) + abs(mp(scale))), \
        f"definition not converged: value {v}, error {err}"
    return v, tol


def g_def(x: Any, b: Any, eta: Any) -> Any:
    r""":math:`g(x) = (1 - bx)/\sqrt{(1-x)(1+\eta x)}`, :math:`\eta = b/a` (Sup. Sec. III)."""
    x, b, eta = mp(x), mp(b), mp(eta)
    return (1 - b * x) / mpmath.sqrt((1 - x) * (1 + eta * x))


def Q_def(x: Fraction, b: Fraction, eta: Fraction) -> Any:
    """(g(x) - 1)/x, at x = 0 its limit g'(0) (numerical derivative of the definition)."""
    if x == 0:
        return mpmath.diff(lambda t: g_def(t, b, eta), 0)
    extra = 8 + max(0, int(-math.log10(float(x))))
    with mpmath.workdps(mpmath.mp.dps + extra):
        v = (g_def(x, b, eta) - 1) / mp(x)
    return +v


def _t_of(x: Any, x_minus_beta: Any) -> Any:
    return 2 * mpmath.log(mpmath.sqrt(mp(x)) + mpmath.sqrt(mp(x_minus_beta)))


def omega_integral(b: Fraction, eta: Fraction, beta: Any, lo: Any, hi: Any, lo_minus_beta: Any,
                   minus: bool = False) -> tuple[Any, Any]:
    r""":math:`\int_{lo}^{hi}(g(x) - [minus])\,dx/\sqrt{x(x-\beta)}` (= :math:`\sqrt{ab}`
    times the integral of :math:`\omega` when ``minus`` is false), with
    :math:`\max(0,\beta) \le lo \le hi \le 1`; ``lo_minus_beta`` is :math:`lo - \beta`, exact.
    Returns (value, error estimate)."""
    bb, ee, be = mp(b), mp(eta), mp(beta)
    lo_, hi_ = mp(lo), mp(hi)
    m = min(hi_, (lo_ + 1) / 2)
    total, err = mpmath.mpf(0), mpmath.mpf(0)
    sub = 1 if minus else 0
    if m > lo_:
        def ft(t: Any) -> Any:
            E = mpmath.exp(t / 2)
            x = ((E + be / E) / 2) ** 2
            return (1 - bb * x) / mpmath.sqrt((1 - x) * (1 + ee * x)) - sub

        if lo_ == 0 and be == 0:  # only with minus: the integrand (g - 1) ~ x = e^t/4
            t_lo = mpmath.log(4 * mpmath.mpf(10) ** -(DPS + 8))
        else:
            t_lo = _t_of(lo_, mp(lo_minus_beta))
        t_m = _t_of(m, m - be)
        t_1 = _t_of(1, 1 - be)
        d = t_1 - t_m
        pts = [t_m]
        k = 1
        while pts[-1] > t_lo:
            pts.append(max(t_lo, t_m - d * (2**k - 1)))
            k += 1
        v, e = _quad(ft, pts[::-1])
        total += v
        err += e
    if hi_ > m:
        def fy(y: Any) -> Any:
            x = 1 - y * y
            gy = (1 - bb * x) / mpmath.sqrt(1 + ee * x)  # g(x) * sqrt(1 - x)
            return 2 * (gy - sub * y) / mpmath.sqrt(x * (x - be))

        v, e = _quad(fy, [mpmath.sqrt(1 - hi_), mpmath.sqrt(1 - m)])
        total += v
        err += e
    return total, err


def h2_def(u: Any, b: Fraction, eta: Fraction) -> tuple[Any, Any]:
    r""":math:`h_2(u) = \int_u^1 (g - 1)/x\,dx` (Sup. Sec. III), :math:`x = 1 - y^2`."""
    if mp(u) == 1:
        return mpmath.mpf(0), mpmath.mpf(0)
    bb, ee = mp(b), mp(eta)

    def fy(y: Any) -> Any:
        with mpmath.workdps(mpmath.mp.dps + 12):  # (g - 1)/x near x = 0
            x = 1 - y * y
            gy = (1 - bb * x) / mpmath.sqrt(1 + ee * x)  # g(x) sqrt(1 - x)
            r = 2 * (gy - y) / x
        return +r

    return _quad(fy, [0, mpmath.sqrt(1 - mp(u))])


def h_def(b: Fraction, eta: Fraction, beta: Any, u: Any, u_minus_beta: Any) -> tuple[Any, Any]:
    r""":math:`h = \sqrt{ab}F(u) + \ln u` (Eq. 5)."""
    v, e = omega_integral(b, eta, beta, u, 1, u_minus_beta)
    return _result(v + mpmath.log(mp(u)), e, 1 + abs(mpmath.log(mp(u))))


def h1_def(b: Fraction, eta: Fraction, beta: Any, u: Any, u_minus_beta: Any) -> tuple[Any, Any]:
    r""":math:`h_1 = h - h_2` (Sup. Sec. III)."""
    v, e = omega_integral(b, eta, beta, u, 1, u_minus_beta)
    w, e2 = h2_def(u, b, eta)
    return _result(v + mpmath.log(mp(u)) - w, e + e2, 1 + abs(mpmath.log(mp(u))))


def hprime_def(b: Fraction, eta: Fraction, u: Any, u_minus_beta: Any) -> Any:
    r""":math:`h'(u) = 1/u - g(u)/\sqrt{u(u-\beta)}` (Sup. Sec. III)."""
    return 1 / mp(u) - g_def(u, b, eta) / mpmath.sqrt(mp(u) * mp(u_minus_beta))


def M_def(u0: Any) -> Any:
    r""":math:`M(u_0) = 2\ln(1+\sqrt2)/\sqrt{1-u_0} + 2\ln 2` (Sup. Sec. III)."""
    return 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(1 - mp(u0)) + 2 * mpmath.log(2)


def cT_def(a: Any, b: Any, u0: Any) -> Any:
    r""":math:`c_T = b\,e^{-2\pi\sqrt{ab} - M(u_0)}` (Theorem 1)."""
    return mp(b) * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(mp(a) * mp(b)) - M_def(u0))


def tail_def(b: Fraction, eta: Fraction, X: Fraction) -> tuple[Any, Any]:
    r""":math:`\int_X^1 |g(x) - 1|\,x^{-2}\,dx`: log scale on :math:`[X, 1/2]`,
    :math:`x = 1 - y^2` on :math:`[1/2, 1]`, split where :math:`g = 1`."""
    bb, ee = mp(b), mp(eta)
    # where g - 1 changes sign (a hint for the split, checked on the definition of g)
    cuts = []
    den = bb * bb + ee
    if den > 0:
        x0 = -(1 - 2 * bb - ee) / den
        if 0 < x0 < 1:
            assert abs(g_def(x0, b, eta) - 1) < mpmath.mpf(10) ** -10  # a hint only
            cuts.append(x0)

    def fs(s: Any) -> Any:
        x = mpmath.exp(s)
        return abs(Q_def_mp(x, bb, ee))

    def fy(y: Any) -> Any:
        x = 1 - y * y
        gy = (1 - bb * x) / mpmath.sqrt(1 + ee * x)
        return 2 * abs(gy - y) / (x * x)

    s_lo, s_h = mpmath.log(mp(X)), mpmath.log(mpmath.mpf(1) / 2)
    total, err = mpmath.mpf(0), mpmath.mpf(0)
    if s_h > s_lo:
        d = mpmath.log(2)
        pts = [s_h]
        k = 1
        while pts[-1] > s_lo:
            pts.append(max(s_lo, s_h - d * (2**k - 1)))
            k += 1
        pts = pts[::-1] + []
        pts = sorted(set(pts + [mpmath.log(c) for c in cuts if s_lo < mpmath.log(c) < s_h]))
        v, e = _quad(fs, pts)
        total, err = total + v, err + e
    y_lo, y_hi = mpmath.mpf(0), mpmath.sqrt(1 - max(mp(X), mpmath.mpf(1) / 2))
    ypts = sorted({y_lo, y_hi} | {mpmath.sqrt(1 - c) for c in cuts
                                  if y_lo < mpmath.sqrt(1 - c) < y_hi})
    v, e = _quad(fy, ypts)
    return _result(total + v, err + e)


def Q_def_mp(x: Any, bb: Any, ee: Any) -> Any:
    """(g(x) - 1)/x at an mpf x > 0 (extra digits against the cancellation)."""
    extra = 8 + max(0, int(-mpmath.log10(x)))
    with mpmath.workdps(mpmath.mp.dps + extra):
        r = ((1 - bb * x) / mpmath.sqrt((1 - x) * (1 + ee * x)) - 1) / x
    return +r


def _carlson_w_points(args: Sequence[Any]) -> tuple[Any, list[Any]]:
    W = 4 * max(args)
    pos = [v for v in args if v > 0]
    w = mpmath.sqrt(W)
    pts = [w]
    stop = mpmath.sqrt(min(pos)) / 8
    while pts[-1] > stop:
        pts.append(pts[-1] / 4)
    pts.append(mpmath.mpf(0))
    return W, pts[::-1]


def rf_def(x: Any, y: Any, z: Any) -> tuple[Any, Any]:
    r""":math:`R_F = \frac12\int_0^\infty dt/\sqrt{(t+x)(t+y)(t+z)}`: :math:`t = w^2` on
    :math:`[0, W]`, :math:`t = W/s^2` beyond."""
    xs = [mp(v) for v in (x, y, z)]
    W, pts = _carlson_w_points(xs)

    def fw(w: Any) -> Any:
        t = w * w
        return w / mpmath.sqrt((t + xs[0]) * (t + xs[1]) * (t + xs[2]))

    def fs(s: Any) -> Any:
        r = s * s / W
        return 1 / mpmath.sqrt(W * (1 + xs[0] * r) * (1 + xs[1] * r) * (1 + xs[2] * r))

    v1, e1 = _quad(fw, pts)
    v2, e2 = _quad(fs, [0, 1])
    return _result(v1 + v2, e1 + e2)


def rj_def(x: Any, y: Any, z: Any, p: Any) -> tuple[Any, Any]:
    r""":math:`R_J = \frac32\int_0^\infty dt/((t+p)\sqrt{(t+x)(t+y)(t+z)})` (as :func:`rf_def`)."""
    xs = [mp(v) for v in (x, y, z)]
    pp = mp(p)
    W, pts = _carlson_w_points(xs + [pp])

    def fw(w: Any) -> Any:
        t = w * w
        return 3 * w / ((t + pp) * mpmath.sqrt((t + xs[0]) * (t + xs[1]) * (t + xs[2])))

    def fs(s: Any) -> Any:
        r = s * s / W
        return 3 * s * s / (W * mpmath.sqrt(W) * (1 + pp * r)
                            * mpmath.sqrt((1 + xs[0] * r) * (1 + xs[1] * r) * (1 + xs[2] * r)))

    v1, e1 = _quad(fw, pts)
    v2, e2 = _quad(fs, [0, 1])
    return _result(v1 + v2, e1 + e2)


# ========================================================================================
# Boxes, points, calls (the only part that reaches riemann_tre, by qualified name)
# ========================================================================================
Box = dict[str, Any]


class Draw:
    """The source of randomness of the samplers: ``d(strategy)`` draws from one of the small
    strategies of :class:`st` with a ``random.Random`` seeded by hypothesis (one hypothesis
    draw per box: hypothesis' own strategies cost ~5 ms a box, too slow for 10^4 boxes)."""

    def __init__(self, seed: int) -> None:
        self.r = random.Random(seed)

    def __call__(self, strategy: Callable[[Draw], Any]) -> Any:
        return strategy(self)


class st:  # noqa: N801 -- used like ``hypothesis.strategies``
    """Minimal strategies over :class:`Draw`."""

    @staticmethod
    def integers(lo: int, hi: int) -> Callable[[Draw], int]:
        return lambda d: d.r.randint(lo, hi)

    @staticmethod
    def sampled_from(xs: Sequence[Any]) -> Callable[[Draw], Any]:
        xs = list(xs)
        return lambda d: d.r.choice(xs)

    @staticmethod
    def just(x: Any) -> Callable[[Draw], Any]:
        return lambda d: x

    @staticmethod
    def none() -> Callable[[Draw], Any]:
        return lambda d: None

    @staticmethod
    def one_of(*ss: Callable[[Draw], Any]) -> Callable[[Draw], Any]:
        return lambda d: d.r.choice(ss)(d)

    @staticmethod
    def fractions(min_value: Any, max_value: Any, max_denominator: int
                  ) -> Callable[[Draw], Fraction]:
        lo, hi = Fraction(min_value), Fraction(max_value)

        def draw(d: Draw) -> Fraction:
            if d.r.random() < 0.2:
                return d.r.choice([lo, hi])
            q = Fraction(d.r.randint(1, max_denominator))
            v = lo + (hi - lo) * Fraction(d.r.randint(0, int(q)), int(q))
            return min(hi, max(lo, v.limit_denominator(max_denominator)))

        return draw

    @staticmethod
    def composite(f: Callable[..., Any]) -> Callable[..., Callable[[Draw], Any]]:
        return lambda *a, **k: (lambda d: f(d, *a, **k))


def enclosure(qualname: str) -> Callable[..., Any]:
    mod, _, name = qualname.rpartition(".")
    return getattr(importlib.import_module(mod), name)


def exact_ball(q: Fraction) -> flint.arb:
    """A ball containing the rational q (own helper, not riemann_tre's ``exact``)."""
    return flint.arb(q.numerator) / q.denominator


def iv_ball(iv: tuple[Fraction, Fraction]) -> flint.arb:
    lo, hi = iv
    return exact_ball(lo) if lo == hi else exact_ball(lo).union(exact_ball(hi))


def _frac(v: float) -> Fraction:
    return Fraction(v)


@st.composite
def interval(draw: Any, lo: Fraction, hi: Fraction, edges: Sequence[Fraction] = (),
             log: bool = False, point: bool = True) -> tuple[Fraction, Fraction]:
    """A sub-interval of [lo, hi] with exact ends: a point, a narrow, a moderate or a wide one,
    centred uniformly, log-uniformly (``log``, lo > 0 or 0 treated as 1e-40) or on an edge."""
    where = draw(st.sampled_from(["uniform", "log", "edge"] if edges else ["uniform", "log"]))
    k = draw(st.integers(0, 2**24))
    if where == "edge":
        c = draw(st.sampled_from(list(edges)))
    elif where == "log" and (log or lo > 0):
        signs = [sg for sg in (1, -1) if sg * hi > 0 or sg * lo > 0]
        sg = draw(st.sampled_from(signs)) if signs else 1
        top = max(abs(lo), abs(hi))
        l0 = max(min(abs(lo), abs(hi)) if lo * hi > 0 else Fraction(0), Fraction(1, 10**40))
        lc = math.log(float(l0)) + (math.log(float(top)) - math.log(float(l0))) * k / 2**24
        c = min(hi, max(lo, sg * _frac(math.exp(lc)))) if top > 0 else lo
    else:
        c = lo + (hi - lo) * Fraction(k, 2**24)
    kinds = ["point", "narrow", "moderate", "wide"] if point else ["narrow", "moderate", "wide"]
    kind = draw(st.sampled_from(kinds))
    if kind == "point":
        return c, c
    if kind == "narrow":
        w = max(abs(c), Fraction(1, 10**6)) * Fraction(1, 2 ** draw(st.integers(20, 70)))
    elif kind == "moderate":
        w = (hi - lo) * Fraction(1, 2 ** draw(st.integers(4, 16)))
    else:
        w = (hi - lo) * Fraction(draw(st.integers(1, 8)), 8)
    side = draw(st.sampled_from([0, 1, 2]))
    l_, r_ = (c - w, c) if side == 0 else (c, c + w) if side == 1 else (c - w / 2, c + w / 2)
    l_, r_ = max(lo, l_), min(hi, r_)
    return (l_, r_) if l_ <= r_ else (c, c)


def pick(draw: Any, iv: tuple[Fraction, Fraction]) -> Fraction:
    """An exact random point of [lo, hi] (its ends included)."""
    lo, hi = iv
    if lo == hi:
        return lo
    k = draw(st.one_of(st.just(0), st.just(2**30), st.integers(0, 2**30), st.integers(0, 2**30)))
    return lo + (hi - lo) * Fraction(k, 2**30)


A_RANGE = (Fraction(1, 2), Fraction(10**6))
A_EDGES = (Fraction("12.54"), Fraction("8.82"), Fraction(1, 2), Fraction(10**6))
B_RANGE = (Fraction(1, 10**6), 1 - Fraction(1, 10**6))
B_EDGES = (Fraction(1, 10**6), 1 - Fraction(1, 10**6), Fraction("0.06"), Fraction(1, 2))
ETA_RANGE = (Fraction(0), Fraction(2))
ETA_EDGES = (Fraction(0), TINY, Fraction(1, 10**12), Fraction(1, 10**3))
X_EDGES = (Fraction(0), TINY, Fraction(1, 2**40), 1 - Fraction(1, 10**6))


def a_iv(draw: Any) -> tuple[Fraction, Fraction]:
    return draw(interval(*A_RANGE, A_EDGES, log=True))


def b_iv(draw: Any) -> tuple[Fraction, Fraction]:
    return draw(interval(*B_RANGE, B_EDGES, log=True))


def eta_iv(draw: Any) -> tuple[Fraction, Fraction]:
    return draw(interval(*ETA_RANGE, ETA_EDGES, log=True))


@dataclass(frozen=True)
class Adaptor:
    """One way of calling an enclosure: ``box(draw)`` draws a box (a dict of exact intervals
    and exact parameters), ``point(draw, box)`` an exact point of it (None: no valid point),
    ``call(box)`` the enclosure on the box (run inside ``working_dps``)."""

    label: str
    box: Callable[[Any], Box]
    point: Callable[[Any, Box], Point | None]
    call: Callable[[Box], Any]
    examples: int


@dataclass(frozen=True)
class Definition:
    qualname: str
    meaning: str
    evaluate: Callable[[Point], Value]
    adaptors: tuple[Adaptor, ...]
    side: str = "both"
    outputs: Callable[[Any], list[Any]] = field(default=lambda r: [r])


def _pt(draw: Any, box: Box, *names: str) -> Point:
    return {n: pick(draw, box[n]) for n in names}


def _balls(box: Box, *names: str) -> list[flint.arb]:
    return [iv_ball(box[n]) for n in names]


def _eta(p: Point) -> Fraction:
    return p["b"] / p["a"]


DEFINITIONS: dict[str, Definition] = {}


def register(d: Definition) -> None:
    assert d.qualname not in DEFINITIONS, d.qualname
    DEFINITIONS[d.qualname] = d


BX = "riemann_tre.certify.boxes."
TL = "riemann_tre.certify.tail."
UM = "riemann_tre.certify.um."
FL = "riemann_tre.certify.flip."


def _exact_value(v: Any) -> Value:
    return [(v, REL * (1 + abs(v)))]


# ---- coordinate maps as identities ----------------------------------------------------
register(Definition(
    BX + "ball", "the identity on [lo, hi]",
    lambda p: _exact_value(mp(p["x"])),
    (Adaptor("x", lambda d: {"x": d(interval(Fraction(-10**6), Fraction(10**6),
                                            (Fraction(0), TINY, Fraction(1, 3)), log=True))},
             lambda d, B: _pt(d, B, "x"), lambda B: enclosure(BX + "ball")(B["x"]), 600),)))
register(Definition(
    BX + "exact", "the identity at a rational",
    lambda p: _exact_value(mp(p["x"])),
    (Adaptor("x", lambda d: {"x": (lambda q: (q, q))(
        d(st.fractions(min_value=-10**6, max_value=10**6, max_denominator=10**40)))},
        lambda d, B: _pt(d, B, "x"), lambda B: enclosure(BX + "exact")(B["x"][0]), 600),)))


def _u_of_tau_def(p: Point) -> Value:
    tau, bet, u0 = mp(p["tau"]), mp(p["beta_abs"]), mp(p["u0"])
    lnu = (1 - tau) * mpmath.log(bet) + tau * mpmath.log(u0)
    u = mpmath.exp(lnu)
    return [(u, REL * u), (lnu, REL * (1 + abs(lnu))), (u / bet, REL * u / bet)]


def _u_of_tau_box(d: Any) -> Box:
    u0 = d(interval(Fraction(1, 100), 1 - Fraction(1, 10**6), (HALF,), point=True))
    bet = d(interval(TINY, u0[0], (TINY, Fraction(1, 10**12), u0[0]), log=True))
    return {"tau": d(interval(Fraction(0), F1, (Fraction(0), F1))), "beta_abs": bet, "u0": u0}


register(Definition(
    BX + "u_of_tau", "(u, ln u, u/|beta|), u = |beta|^(1-tau) u0^tau",
    _u_of_tau_def,
    (Adaptor("tau", _u_of_tau_box, lambda d, B: _pt(d, B, "tau", "beta_abs", "u0"),
             lambda B: enclosure(BX + "u_of_tau")(*_balls(B, "tau", "beta_abs", "u0")), 600),),
    outputs=lambda r: list(r)))

# ---- closed forms ------------------------------------------------------------------------
U0_RANGE = (Fraction(0), 1 - Fraction(1, 10**6))
U0_EDGES = (Fraction(0), HALF, 1 - Fraction(1, 10**6))

register(Definition(
    BX + "M", "M(u0) = 2 ln(1 + sqrt 2)/sqrt(1 - u0) + 2 ln 2",
    lambda p: _exact_value(M_def(p["u0"])),
    (Adaptor("u0", lambda d: {"u0": d(interval(*U0_RANGE, U0_EDGES))},
             lambda d, B: _pt(d, B, "u0"), lambda B: enclosure(BX + "M")(*_balls(B, "u0")),
             600),)))


def _cT_box(d: Any) -> Box:
    return {"a": a_iv(d), "b": b_iv(d), "u0": d(interval(*U0_RANGE, U0_EDGES))}


register(Definition(
    BX + "c_T", "c_T = b exp(-2 pi sqrt(ab) - M(u0))",
    lambda p: (lambda v: [(v, REL * v)])(cT_def(p["a"], p["b"], p["u0"])),
    (Adaptor("abu0", _cT_box, lambda d, B: _pt(d, B, "a", "b", "u0"),
             lambda B: enclosure(BX + "c_T")(*_balls(B, "a", "b", "u0")), 600),)))
register(Definition(
    BX + "c_of_s", "c = s c_T(a, b, u0)",
    lambda p: (lambda v: [(v, REL * abs(v) + mpmath.mpf(10) ** -300)])(
        mp(p["s"]) * cT_def(p["a"], p["b"], p["u0"])),
    (Adaptor("s", lambda d: {**_cT_box(d), "s": d(interval(-F1, F1, (Fraction(0), -F1, F1)))},
             lambda d, B: _pt(d, B, "s", "a", "b", "u0"),
             lambda B: enclosure(BX + "c_of_s")(*_balls(B, "s", "a", "b", "u0")), 600),)))


def _x_box(d: Any) -> tuple[Fraction, Fraction]:
    return d(interval(Fraction(0), 1 - Fraction(1, 10**6), X_EDGES, log=True))


def _g_val(p: Point) -> Value:
    eta = p["eta"] if "eta" in p else _eta(p)
    return _exact_value(g_def(p["x"], p["b"], eta))


def _Q_val(p: Point) -> Value:
    eta = p["eta"] if "eta" in p else _eta(p)
    return _exact_value(Q_def(p["x"], p["b"], eta))


def _xab_box(d: Any) -> Box:
    return {"x": _x_box(d), "a": a_iv(d), "b": b_iv(d)}


def _xbe_box(d: Any) -> Box:
    return {"x": _x_box(d), "b": b_iv(d), "eta": eta_iv(d)}


def _xab_adaptor(qual: str, n: int) -> Adaptor:
    return Adaptor("xab", _xab_box, lambda d, B: _pt(d, B, "x", "a", "b"),
                   lambda B: enclosure(qual)(*_balls(B, "x", "a", "b")), n)


register(Definition(BX + "g", "g(x) = (1 - bx)/sqrt((1-x)(1 + bx/a))", _g_val,
                    (_xab_adaptor(BX + "g", 800),)))
register(Definition(BX + "g_minus_1_over_x", "Q(x) = (g(x) - 1)/x (its limit at x = 0)",
                    _Q_val, (_xab_adaptor(BX + "g_minus_1_over_x", 800),)))
register(Definition(
    TL + "Q_eta", "Q(x) = (g(x) - 1)/x with b/a = eta (eta = 0 allowed)", _Q_val,
    (Adaptor("xbeta", _xbe_box, lambda d, B: _pt(d, B, "x", "b", "eta"),
             lambda B: enclosure(TL + "Q_eta")(*_balls(B, "x", "b", "eta")), 1000),)))


def _logder_val(p: Point) -> Value:
    eta = _eta(p)
    v = mpmath.diff(lambda t: mpmath.log(g_def(t, p["b"], eta)), mp(p["x"]))
    return [(v, REL * 100 * (1 + abs(v)))]


def _gprime_val(p: Point) -> Value:
    eta = _eta(p)
    v = mpmath.diff(lambda t: g_def(t, p["b"], eta), mp(p["x"]))
    return [(v, REL * 100 * (1 + abs(v)))]


register(Definition(UM + "g_log_derivative", "g'(x)/g(x) = d/dx ln g (mpmath.diff)",
                    _logder_val, (_xab_adaptor(UM + "g_log_derivative", 500),)))
register(Definition(UM + "gprime", "g'(x) (mpmath.diff of g)", _gprime_val,
                    (_xab_adaptor(UM + "gprime", 500),)))


def _s2_val(p: Point) -> Value:
    b, eta, eps = p["b"], _eta(p), mp(p["eps"])

    def hp(u: Any) -> Any:  # h'(u) = 1/u - g(u)/sqrt(u(u - beta)), beta = -eps
        return 1 / u - g_def(u, b, eta) / mpmath.sqrt(u * (u + eps))

    u = mp(p["u"])
    v = u * u * (mpmath.diff(hp, u) + hp(u) ** 2)
    return [(v, REL * 100 * (1 + abs(v)))]


def _s2_box(d: Any) -> Box:
    return {"a": a_iv(d), "b": b_iv(d),
            "eps": d(interval(Fraction(0), Fraction(1, 4), (Fraction(0), TINY), log=True)),
            "u": d(interval(Fraction(1, 10**8), 1 - Fraction(1, 10**6),
                            (Fraction(1, 10**8), 1 - Fraction(1, 10**6)), log=True))}


register(Definition(
    UM + "s2_hpp_hp2", "u^2 (h''(u) + h'(u)^2), c = b eps > 0, h' of Sup. Sec. III (diff)",
    _s2_val,
    (Adaptor("abepsu", _s2_box, lambda d, B: _pt(d, B, "a", "b", "eps", "u"),
             lambda B: enclosure(UM + "s2_hpp_hp2")(*_balls(B, "a", "b", "eps", "u")), 500),)))


# ---- h' ------------------------------------------------------------------------------------
@st.composite
def _c_box(draw: Any, b: tuple[Fraction, Fraction], sign: int | None = None
           ) -> tuple[Fraction, Fraction]:
    """A c interval with |c/b| <= 1/4 for every b of the box."""
    cap = b[0] / 4
    lo = Fraction(0) if sign == 1 else -cap
    hi = Fraction(0) if sign == -1 else cap
    edges = [v for v in (Fraction(0), b[0] * TINY, -b[0] * TINY, cap, -cap) if lo <= v <= hi]
    return draw(interval(lo, hi, edges, log=True))


def _beta_max(c: tuple[Fraction, Fraction], b: tuple[Fraction, Fraction]) -> Fraction:
    """max over the box of beta = -c/b, at least 0."""
    return max(Fraction(0), -c[0] / b[0]) if c[0] < 0 else Fraction(0)


def _abcu_box(d: Any, top: Fraction = F1) -> Box:
    a, b = a_iv(d), b_iv(d)
    c = d(_c_box(b))
    bm = _beta_max(c, b)
    lo = bm + max(bm, Fraction(1, 10**12)) * Fraction(1, 2 ** d(st.integers(0, 60)))
    u = d(interval(lo, top, (lo, top, 1 - Fraction(1, 10**6)), log=True))
    return {"a": a, "b": b, "c": c, "u": u}


def _abcu_point(d: Any, B: Box) -> Point:
    p = _pt(d, B, "a", "b", "c", "u")
    p["eta"] = _eta(p)
    p["beta"] = -p["c"] / p["b"]
    p["umb"] = p["u"] - p["beta"]
    return p


def _abcd_box(d: Any) -> Box:
    """(a, b, c <= 0, d = u - beta >= 0): u - beta passed as u_minus_beta."""
    a, b = a_iv(d), b_iv(d)
    c = d(_c_box(b, sign=-1))
    dlo = Fraction(0) if c[0] < 0 and c[1] < 0 else Fraction(1, 10**40)
    dd = d(interval(dlo, HALF, (dlo, TINY, Fraction(1, 10**12), HALF), log=True))
    return {"a": a, "b": b, "c": c, "d": dd}


def _abcd_point(d: Any, B: Box) -> Point:
    p = _pt(d, B, "a", "b", "c", "d")
    p["eta"] = _eta(p)
    p["beta"] = -p["c"] / p["b"]
    p["umb"] = p["d"]
    p["u"] = p["d"] + p["beta"]
    return p


def _u_ball_of_d(B: Box) -> tuple[flint.arb, flint.arb]:
    a, b, c, dd = _balls(B, "a", "b", "c", "d")
    return a, b, c, dd - c / b, dd


def _hprime_val(p: Point) -> Value:
    v = hprime_def(p["b"], p["eta"], p["u"], p["umb"])
    return [(v, REL * (abs(v) + 1 / mp(p["u"])))]


def _abcrho_box(d: Any) -> Box:
    a, b = a_iv(d), b_iv(d)
    c = d(_c_box(b))
    if c[0] <= 0 <= c[1]:
        c = (c[1], c[1]) if c[1] > 0 else (c[0], c[0])
    if c == (0, 0):
        c = (b[0] / 8, b[0] / 8)
    cabs_max = max(abs(c[0]), abs(c[1]))
    rlo = 2 * cabs_max / b[0]  # u = |beta|/rho <= 1/2
    top = F1 if c[0] > 0 else 1 - Fraction(1, 10**6)  # c < 0: u > beta (h' infinite at beta)
    rho = d(interval(rlo, top, (rlo, top, top - TINY), log=True))
    return {"a": a, "b": b, "c": c, "rho": rho}


def _abcrho_point(d: Any, B: Box) -> Point:
    p = _pt(d, B, "a", "b", "c", "rho")
    p["eta"] = _eta(p)
    p["beta"] = -p["c"] / p["b"]
    p["u"] = abs(p["beta"]) / p["rho"]
    p["umb"] = p["u"] - p["beta"]
    return p


def _hprime_rho_call(B: Box) -> Any:
    a, b, c, rho = _balls(B, "a", "b", "c", "rho")
    u = abs(c) / b / rho
    return enclosure(BX + "h_prime")(a, b, c, u, rho=rho)


register(Definition(
    BX + "h_prime", "h'(u) = 1/u - g(u)/sqrt(u(u - beta))", _hprime_val,
    (Adaptor("abcu", lambda d: _abcu_box(d, 1 - Fraction(1, 10**6)), _abcu_point,
             lambda B: enclosure(BX + "h_prime")(*_balls(B, "a", "b", "c", "u")), 400),
     Adaptor("abc_rho", _abcrho_box, _abcrho_point, _hprime_rho_call, 400))))


# ---- F, h (a coordinates) ----------------------------------------------------------------
def _F_val(p: Point) -> Value:
    v, e = omega_integral(p["b"], p["eta"], p["beta"], p["u"], F1, p["umb"])
    s = mpmath.sqrt(mp(p["a"]) * mp(p["b"]))
    v, tol = _result(v, e)
    return [(v / s, tol / s)]


def _h_val(p: Point) -> Value:
    return [h_def(p["b"], p["eta"], p["beta"], p["u"], p["umb"])]


def _F_call(qual: str, with_umb: bool, ln_u: bool = False) -> Callable[[Box], Any]:
    def call(B: Box) -> Any:
        f = enclosure(qual)
        if with_umb:
            a, b, c, u, umb = _u_ball_of_d(B)
            if ln_u:
                return f(a, b, c, u, ln_u=u.log(), u_minus_beta=umb)
            return f(a, b, c, u, u_minus_beta=umb) if qual.endswith(".h") else f(a, b, c, u, umb)
        return f(*_balls(B, "a", "b", "c", "u"))

    return call


register(Definition(
    BX + "F", "F(u) = int_u^1 omega (Eq. 5)", _F_val,
    (Adaptor("abcu", _abcu_box, _abcu_point, _F_call(BX + "F", False), 80),
     Adaptor("abc_umb", _abcd_box, _abcd_point, _F_call(BX + "F", True), 100))))
register(Definition(
    BX + "h", "h = sqrt(ab) F(u) + ln u (Eq. 5)", _h_val,
    (Adaptor("abcu", _abcu_box, _abcu_point, _F_call(BX + "h", False), 80),
     Adaptor("abc_umb", _abcd_box, _abcd_point, _F_call(BX + "h", True), 80),
     Adaptor("abc_umb_lnu", _abcd_box, _abcd_point, _F_call(BX + "h", True, True), 30))))


# ---- h in eta coordinates -----------------------------------------------------------------
def _bebu_box(d: Any) -> Box:
    b, eta = b_iv(d), eta_iv(d)
    beta = d(interval(-Fraction(1, 4), Fraction(1, 4), (Fraction(0), TINY, -TINY), log=True))
    bm = max(Fraction(0), beta[1])
    lo = bm + max(bm, Fraction(1, 10**12)) * Fraction(1, 2 ** d(st.integers(0, 60)))
    u = d(interval(lo, F1, (lo, F1), log=True))
    return {"b": b, "eta": eta, "beta": beta, "u": u}


def _bebu_point(d: Any, B: Box) -> Point:
    p = _pt(d, B, "b", "eta", "beta", "u")
    p["umb"] = p["u"] - p["beta"]
    return p


def _bebd_box(d: Any) -> Box:
    b, eta = b_iv(d), eta_iv(d)
    beta = d(interval(Fraction(0), Fraction(1, 4), (Fraction(0), TINY), log=True))
    dlo = Fraction(0) if beta[0] > 0 else Fraction(1, 10**40)
    dd = d(interval(dlo, HALF, (dlo, TINY, HALF), log=True))
    return {"b": b, "eta": eta, "beta": beta, "d": dd}


def _bebd_point(d: Any, B: Box) -> Point:
    p = _pt(d, B, "b", "eta", "beta", "d")
    p["umb"] = p["d"]
    p["u"] = p["d"] + p["beta"]
    return p


def _h_eta_call(with_umb: bool) -> Callable[[Box], Any]:
    def call(B: Box) -> Any:
        f = enclosure(TL + "h_eta")
        if with_umb:
            b, eta, beta, dd = _balls(B, "b", "eta", "beta", "d")
            return f(b, eta, beta, dd + beta, u_minus_beta=dd)
        return f(*_balls(B, "b", "eta", "beta", "u"))

    return call


register(Definition(
    TL + "h_eta", "h = sqrt(ab) F(u) + ln u in (b, eta = b/a, beta, u)", _h_val,
    (Adaptor("bebu", _bebu_box, _bebu_point, _h_eta_call(False), 80),
     Adaptor("bebd_umb", _bebd_box, _bebd_point, _h_eta_call(True), 100))))


# ---- h2 --------------------------------------------------------------------------------------
def _h2_val(p: Point) -> Value:
    eta = p["eta"] if "eta" in p else _eta(p)
    return [_result(*h2_def(p["u"], p["b"], eta))]


def _lohi(d: Any) -> tuple[Fraction, Fraction]:
    return d(interval(Fraction(0), F1, (Fraction(0), TINY, F1, 1 - Fraction(1, 10**6)),
                      log=True))


register(Definition(
    BX + "h2_enclosure", "h2(u) = int_u^1 (g - 1)/x dx, u in [lo, hi]", _h2_val,
    (Adaptor("ab_lohi", lambda d: {"a": a_iv(d), "b": b_iv(d), "u": _lohi(d)},
             lambda d, B: _pt(d, B, "a", "b", "u"),
             lambda B: enclosure(BX + "h2_enclosure")(*_balls(B, "a", "b"), *B["u"]), 250),)))
register(Definition(
    TL + "h2_eta", "h2(u) in (b, eta), u in [lo, hi]", _h2_val,
    (Adaptor("beta_lohi", lambda d: {"b": b_iv(d), "eta": eta_iv(d), "u": _lohi(d)},
             lambda d, B: _pt(d, B, "b", "eta", "u"),
             lambda B: enclosure(TL + "h2_eta")(*_balls(B, "b", "eta"), *B["u"]), 250),)))


# ---- Dzhanibekov h(c) ----------------------------------------------------------------------
def _dzh_val(p: Point) -> Value:
    b, eta, c = p["b"], _eta(p), p["c"]
    if c == 0:
        return [_result(*h2_def(Fraction(0), b, eta))]
    v, e = omega_integral(b, eta, -c / b, Fraction(0), F1, c / b)
    gc = 2 * mpmath.log((mpmath.sqrt(mp(b)) + mpmath.sqrt(mp(b) + mp(c))) / mpmath.sqrt(mp(c)))
    return [_result(v - gc, e, gc)]


def _dzh_box(d: Any, zero: bool = False) -> Box:
    """c in [lo, hi], 0 <= lo <= hi <= b/4; ``zero``: the point c = 0 (lo = hi = 0)."""
    a, b = a_iv(d), b_iv(d)
    cap = b[0] / 4
    c = d(interval(Fraction(0), cap, (Fraction(0), TINY, cap), log=True))
    if c == (0, 0) and not zero:
        c = (Fraction(0), TINY)
    return {"a": a, "b": b, "c": (Fraction(0), Fraction(0)) if zero else c}


def _dzh_atlas_box(d: Any) -> Box:
    """The atlas's boxes: small a too (a >= 1/50, where g - 1 changes sign: 1 - 2b - b/a < 0;
    below, eta = b/a > 50 and the quadrature of the definition does not converge), b up to
    999/1000, c in [0, 1/10] (the statement's range, p = c/b up to 100)."""
    a = d(interval(Fraction(1, 50), Fraction(20), (Fraction(1, 50), Fraction(1, 30)),
                   log=True))
    b = d(interval(Fraction(1, 1000), Fraction(999, 1000), (Fraction(1, 1000),
                                                             Fraction(1, 2)), log=True))
    c = d(interval(Fraction(0), Fraction(1, 10), (Fraction(0), Fraction(1, 10)), log=True))
    return {"a": a, "b": b, "c": c}


register(Definition(
    BX + "dzh_h", "Dzhanibekov h(c) = sqrt(ab) F_c(0) - 2 ln((sqrt b + sqrt(b + c))/sqrt c)",
    _dzh_val,
    (Adaptor("ab_c", _dzh_box, lambda d, B: _pt(d, B, "a", "b", "c"),
             lambda B: enclosure(BX + "dzh_h")(*_balls(B, "a", "b"), *B["c"]), 60),
     Adaptor("ab_c_zero", lambda d: _dzh_box(d, True), lambda d, B: _pt(d, B, "a", "b", "c"),
             lambda B: enclosure(BX + "dzh_h")(*_balls(B, "a", "b"), *B["c"]), 5),
     Adaptor("atlas", _dzh_atlas_box, lambda d, B: _pt(d, B, "a", "b", "c"),
             lambda B: enclosure(BX + "dzh_h")(*_balls(B, "a", "b"), *B["c"]), 60))))


# ---- tail bounds (one-sided) ---------------------------------------------------------------
def _tail_val(p: Point) -> Value:
    eta = p["eta"] if "eta" in p else _eta(p)
    return [tail_def(p["b"], eta, p["X"])]


X_TAIL = (Fraction(1, 2**40), HALF)
X_TAIL_EDGES = (Fraction(1, 2**40), HALF, Fraction(1, 4), Fraction(1, 1000))


def _X_iv(d: Any) -> tuple[Fraction, Fraction]:
    return d(interval(*X_TAIL, X_TAIL_EDGES, log=True))


register(Definition(
    BX + "tail_bound", "an upper bound of int_X^1 |g - 1|/x^2 dx", _tail_val,
    (Adaptor("abX", lambda d: {"a": a_iv(d), "b": b_iv(d), "X": _X_iv(d)},
             lambda d, B: _pt(d, B, "a", "b", "X"),
             lambda B: enclosure(BX + "tail_bound")(*_balls(B, "a", "b", "X")), 80),),
    side="upper"))
register(Definition(
    TL + "tail_bound_eta", "an upper bound of int_X^1 |g - 1|/x^2 dx in (b, eta)", _tail_val,
    (Adaptor("beX", lambda d: {"b": b_iv(d), "eta": eta_iv(d), "X": _X_iv(d)},
             lambda d, B: _pt(d, B, "b", "eta", "X"),
             lambda B: enclosure(TL + "tail_bound_eta")(*_balls(B, "b", "eta", "X")), 80),),
    side="upper"))


def _dyadic_call(B: Box) -> Any:
    b, eta, X = _balls(B, "b", "eta", "X")
    Qe = enclosure(TL + "Q_eta")
    return enclosure(BX + "dyadic_tail")(X, lambda piece: Qe(piece, b, eta))


register(Definition(
    BX + "dyadic_tail", "the tail bound from an enclosure of Q on the pieces (here Q_eta)",
    _tail_val,
    (Adaptor("beX", lambda d: {"b": b_iv(d), "eta": eta_iv(d), "X": _X_iv(d)},
             lambda d, B: _pt(d, B, "b", "eta", "X"), _dyadic_call, 60),),
    side="upper"))


# ---- corner enclosures ----------------------------------------------------------------------
CORNER_X = (Fraction(1, 2), Fraction(1, 4), Fraction(1, 16), Fraction(1, 2**20))


def _corner_value(p: Point) -> Value:
    f = h1_def if p["part"] == "h1" else h_def
    return [f(p["b"], p["eta"], p["beta"], p["u"], p["umb"])]


def _corner_point_rho(d: Any, B: Box, beta: Any, p: Point) -> Point | None:
    """u = |beta|/rho <= X with rho in its box; on beta = 0, rho = 0 and u free in (0, X]."""
    X = B["X"]
    if beta == 0:
        if B["rho"][0] != 0:
            return None
        p["rho"] = Fraction(0)
        p["u"] = pick(d, (X * Fraction(1, 10**20), X))
    else:
        rlo = max(mp(B["rho"][0]), abs(mp(beta)) / mp(X))
        if rlo > mp(B["rho"][1]):
            return None
        r = pick(d, B["rho"])
        p["rho"] = r if mp(r) >= rlo else B["rho"][1]
        p["u"] = abs(mp(beta)) / mp(p["rho"])
    p["beta"] = beta
    p["umb"] = mp(p["u"]) - mp(beta)
    return p


def _hcorner_box(d: Any) -> Box:
    a = d(interval(Fraction(1, 2), Fraction(10**4), A_EDGES[:3], log=True))
    b = d(interval(Fraction(1, 10**3), 1 - Fraction(1, 10**6), B_EDGES[1:], log=True))
    s = d(interval(-F1, F1, (Fraction(0), -F1, F1)))
    r0 = d(st.sampled_from([Fraction(0), Fraction(1, 10), HALF]))
    rho = d(interval(r0, F1, (r0, F1, 1 - TINY)))
    if s == (0, 0):
        rho = (Fraction(0), rho[1])
    return {"a": a, "b": b, "s": s, "rho": rho, "u0": d(st.sampled_from([HALF, Fraction(1, 4)])),
            "X": d(st.sampled_from(CORNER_X[:2])), "part": d(st.sampled_from(["h", "h1"]))}


def _hcorner_point(d: Any, B: Box) -> Point | None:
    p = _pt(d, B, "a", "b", "s")
    p.update(part=B["part"], eta=_eta(p))
    beta = -mp(p["s"]) * cT_def(p["a"], p["b"], B["u0"]) / mp(p["b"])
    return _corner_point_rho(d, B, beta if p["s"] != 0 else Fraction(0), p)


def _hcorner_call(B: Box) -> Any:
    a, b, s, rho = _balls(B, "a", "b", "s", "rho")
    return enclosure(BX + "h_corner")(a, b, s, rho, exact_ball(B["u0"]), exact_ball(B["X"]),
                                      part=B["part"])


def _corner_beta_box(d: Any, eta: bool) -> Box:
    X = d(st.sampled_from(CORNER_X))
    cap = X * Fraction(9, 10)
    beta = d(interval(-cap, cap, (Fraction(0), TINY, -TINY, cap, -cap), log=True))
    r0 = d(st.sampled_from([Fraction(0), Fraction(1, 10), Fraction(9, 10)]))
    rho = d(interval(r0, F1, (r0, F1, 1 - TINY)))
    if beta == (0, 0):
        rho = (Fraction(0), rho[1])
    B = {"b": b_iv(d), "beta": beta, "rho": rho, "X": X, "part": d(st.sampled_from(["h", "h1"]))}
    if eta:
        B["eta"] = eta_iv(d)
    else:
        B["a"] = a_iv(d)
    return B


def _corner_beta_point(d: Any, B: Box) -> Point | None:
    p = _pt(d, B, "b", "beta", *(["eta"] if "eta" in B else ["a"]))
    if "a" in p:
        p["eta"] = _eta(p)
    p["part"] = B["part"]
    return _corner_point_rho(d, B, p["beta"], p)


def _hcorner_beta_call(B: Box) -> Any:
    a, b, beta, rho = _balls(B, "a", "b", "beta", "rho")
    return enclosure(BX + "h_corner")(a, b, None, rho, flint.arb(HALF.numerator) / 2,
                                      exact_ball(B["X"]), beta=beta, part=B["part"])


def _hcorner_eta_call(B: Box) -> Any:
    b, eta, beta, rho = _balls(B, "b", "eta", "beta", "rho")
    return enclosure(TL + "h_corner_eta")(b, eta, beta, rho, exact_ball(B["X"]), part=B["part"])


def _corner_sum_call(B: Box) -> Any:
    """The pieces from the a chart, each a tested enclosure: Q on [0, X], h2(X), the tail."""
    a, b, beta, rho = _balls(B, "a", "b", "beta", "rho")
    X = exact_ball(B["X"])
    Q = enclosure(BX + "g_minus_1_over_x")(flint.arb(0).union(X), a, b)
    h2X = enclosure(BX + "h2_enclosure")(a, b, B["X"], B["X"])
    tail = enclosure(BX + "tail_bound")(a, b, X)
    return enclosure(BX + "corner_sum")(beta, rho, X, Q, h2X, tail, B["part"])


def _mono_box(d: Any) -> Box:
    """The corner at small a (large eta = b/a, where g <= 1 on [0, X] and the monotone form
    applies): a in [1e-5, 1/10], b up to 1/2 (real bodies near a -> 0), beta of either or no
    known sign (``sign``: the sign the chart's exact box tells)."""
    X = d(st.sampled_from([Fraction(1, 10), Fraction(1, 40), Fraction(1, 4)]))
    cap = X * Fraction(9, 10)
    beta = d(interval(-cap, cap, (Fraction(0), TINY, -TINY, cap, -cap), log=True))
    r0 = d(st.sampled_from([Fraction(0), Fraction(1, 10), Fraction(1, 2), Fraction(9, 10)]))
    rho = d(interval(r0, F1, (r0, F1, 1 - TINY)))
    if beta == (0, 0):
        rho = (Fraction(0), rho[1])
    sign = 1 if beta[0] >= 0 else (-1 if beta[1] <= 0 else 0)
    a = d(interval(Fraction(1, 10**5), Fraction(1, 10), (Fraction(1, 10**5), Fraction(1, 500)),
                   log=True))
    b = d(interval(Fraction(1, 100), HALF, (HALF, Fraction(1, 4)), log=True))
    return {"a": a, "b": b, "beta": beta, "rho": rho, "X": X, "sign": sign, "part": "h"}


def _mono_call(B: Box) -> Any:
    a, b, beta, rho = _balls(B, "a", "b", "beta", "rho")
    return enclosure(BX + "h_corner_mono")(a, b, beta, rho, B["X"], sign=B["sign"])


def _h2_zero_box(d: Any) -> Box:
    a = d(interval(Fraction(1, 10**5), Fraction(10), (Fraction(1, 10**5), Fraction(1, 500)),
                   log=True))
    return {"a": a, "b": b_iv(d)}


def _h2_zero_point(d: Any, B: Box) -> Point:
    p = _pt(d, B, "a", "b")
    p["eta"] = _eta(p)
    return p


register(Definition(
    BX + "h2_at_zero", "h2(0+) = int_0^1 (g - 1)/x dx", lambda p: [h2_def(0, p["b"], p["eta"])],
    (Adaptor("ab", _h2_zero_box, _h2_zero_point,
             lambda B: enclosure(BX + "h2_at_zero")(*_balls(B, "a", "b")), 60),)))
register(Definition(
    BX + "h_corner_mono", "h(u) at u = |beta|/rho <= X where g <= 1 on [0, X]", _corner_value,
    (Adaptor("small_a", _mono_box, _corner_beta_point, _mono_call, 80),)))
register(Definition(
    BX + "h_corner", "h(u) (or h1 = h - h2) at u = |beta|/rho <= X", _corner_value,
    (Adaptor("s_rho", _hcorner_box, _hcorner_point, _hcorner_call, 80),
     Adaptor("beta_rho", lambda d: _corner_beta_box(d, False), _corner_beta_point,
             _hcorner_beta_call, 80))))
register(Definition(
    TL + "h_corner_eta", "h(u) (or h1) at u = |beta|/rho <= X, in (b, eta, beta, rho)",
    _corner_value,
    (Adaptor("beta_rho", lambda d: _corner_beta_box(d, True), _corner_beta_point,
             _hcorner_eta_call, 100),)))
register(Definition(
    BX + "corner_sum", "h(u) (or h1) at u = |beta|/rho <= X, from enclosed pieces",
    _corner_value,
    (Adaptor("beta_rho", lambda d: _corner_beta_box(d, False), _corner_beta_point,
             _corner_sum_call, 60),)))


# ---- Carlson -----------------------------------------------------------------------------------
CARLSON_EDGES = (Fraction(0), TINY, Fraction(1, 10**10), F1, Fraction(2))


def _carlson_box(d: Any, n: int, zero_end: bool = False) -> Box:
    """Boxes of non-negative arguments, at most one of x, y, z vanishing. ``zero_end``: one
    argument's box is [0, hi], hi > 0 (whose ball, a union of 0 and hi, reaches below 0 by
    the 30-bit rounding of an Arb radius); otherwise every wide box has lo > 1e-6 (hi - lo)."""
    B = {k: d(interval(Fraction(0), Fraction(2), CARLSON_EDGES, log=True)) for k in "xyz"[:n]}
    if n == 4:
        B["p"] = d(interval(Fraction(1, 10**3), Fraction(2), (F1, Fraction(1, 10**3)), log=True))
    for k, (lo, hi) in B.items():
        if lo != hi and lo < (hi - lo) / 10**6:
            B[k] = ((hi - lo) / 10**6, hi)
    zeros = [k for k in "xyz" if B[k][0] == 0]
    for k in zeros[1:]:  # at most one argument may vanish
        B[k] = (Fraction(1, 10**6), max(B[k][1], Fraction(1, 10**6)))
    if zero_end:
        k = d(st.sampled_from("xyz"))
        B[k] = (Fraction(0), max(B[k][1], Fraction(1, 10**20)))
        for j in "xyz":
            if j != k and B[j][0] == 0:
                B[j] = (Fraction(1, 10**6), max(B[j][1], Fraction(1, 10**6)))
        B["zero"] = k  # the point takes this argument at 0, the end the ball misrepresents
    return B


def _carlson_point(d: Any, B: Box) -> Point:
    p = _pt(d, B, *(k for k in B if k != "zero"))
    if "zero" in B:
        p[B["zero"]] = Fraction(0)
    return p


register(Definition(
    BX + "rf_enclosure", "R_F = 1/2 int_0^inf dt/sqrt((t+x)(t+y)(t+z))",
    lambda p: [rf_def(p["x"], p["y"], p["z"])],
    (Adaptor("xyz", lambda d: _carlson_box(d, 3), _carlson_point,
             lambda B: enclosure(BX + "rf_enclosure")(*_balls(B, "x", "y", "z")), 40),
     Adaptor("xyz_zero_end", lambda d: _carlson_box(d, 3, True), _carlson_point,
             lambda B: enclosure(BX + "rf_enclosure")(*_balls(B, "x", "y", "z")), 20))))
register(Definition(
    BX + "rj_enclosure", "R_J = 3/2 int_0^inf dt/((t+p) sqrt((t+x)(t+y)(t+z)))",
    lambda p: [rj_def(p["x"], p["y"], p["z"], p["p"])],
    (Adaptor("xyzp", lambda d: _carlson_box(d, 4), _carlson_point,
             lambda B: enclosure(BX + "rj_enclosure")(*_balls(B, "x", "y", "z", "p")), 40),
     Adaptor("xyzp_zero_end", lambda d: _carlson_box(d, 4, True), _carlson_point,
             lambda B: enclosure(BX + "rj_enclosure")(*_balls(B, "x", "y", "z", "p")), 20))))


# ---- beta_cap (tail.py) ---------------------------------------------------------------------
def _beta_cap_val(p: Point) -> Value:
    m = mp(p["K"]) if p["K"] is not None else M_def(p["u0"])
    v = mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(mp(p["T"])) - m)
    return [(v, REL * v)]


def _beta_cap_box(d: Any) -> Box:
    T = d(st.fractions(min_value=Fraction(1, 100), max_value=10**5, max_denominator=1000))
    u0 = d(st.fractions(min_value=0, max_value=Fraction(99, 100), max_denominator=100))
    K = d(st.one_of(st.none(), st.fractions(min_value=Fraction(1, 10), max_value=10,
                                            max_denominator=100)))
    return {"T": (T, T), "u0": (u0, u0), "K": K}


register(Definition(
    TL + "beta_cap", "a rational B >= exp(-2 pi sqrt T - M(u0)) (or - K)", _beta_cap_val,
    (Adaptor("T_u0_K", _beta_cap_box,
             lambda d, B: {"T": B["T"][0], "u0": B["u0"][0], "K": B["K"]},
             lambda B: exact_ball(enclosure(TL + "beta_cap")(B["T"][0], B["u0"][0], B["K"])),
             200),),
    side="upper"))


# ---- flip.py ---------------------------------------------------------------------------------
def _c_star_val(p: Point) -> Value:
    """C* = int_0^1 dt/sqrt(t(1 - t^2)) (L4), by quadrature after t = s^2 and t = 1 - y^2."""
    v1, e1 = _quad(lambda s: 2 / mpmath.sqrt(1 - s**4), [0, mpmath.sqrt(mpmath.mpf(1) / 2)])
    v2, e2 = _quad(lambda y: 2 / mpmath.sqrt((1 - y * y) * (2 - y * y)),
                   [0, mpmath.sqrt(mpmath.mpf(1) / 2)])
    return [_result(v1 + v2, e1 + e2)]


register(Definition(
    FL + "c_star", "C* = int_0^1 dt/sqrt(t(1 - t^2)) (L4)", _c_star_val,
    (Adaptor("none", lambda d: {}, lambda d, B: {}, lambda B: enclosure(FL + "c_star")(), 1),)))


def _q_sup_val(p: Point) -> Value:
    """sup_[0, u_hi] |Q| >= |Q(x)| at the point x of [0, u_hi]."""
    v = abs(Q_def(p["x"], p["b"], _eta(p)))
    return [(v, REL * (1 + v))]


def _q_sup_box(d: Any) -> Box:
    return {"uhi": d(interval(Fraction(0), 1 - Fraction(1, 10**6), X_EDGES, log=True)),
            "a": a_iv(d), "b": b_iv(d), "pieces": d(st.sampled_from([1, 4, 16]))}


def _q_sup_point(d: Any, B: Box) -> Point:
    p = _pt(d, B, "uhi", "a", "b")
    p["x"] = pick(d, (Fraction(0), p["uhi"]))
    return p


register(Definition(
    FL + "q_sup", "an upper bound of sup_[0, u_hi] |Q|", _q_sup_val,
    (Adaptor("uab", _q_sup_box, _q_sup_point,
             lambda B: enclosure(FL + "q_sup")(*_balls(B, "uhi", "a", "b"), B["pieces"]), 400),),
    side="upper"))


def _K_below_val(p: Point) -> Value:
    """K(|beta|) = sqrt(ab) (F_c(0) - F_c(|beta|)) = sqrt(ab) int_0^|beta| omega, c = b|beta|;
    at |beta| = 0 the limit int_0^1 dt/sqrt(t(t + 1)) (x = |beta| t)."""
    bet = p["beta"]
    if bet == 0:
        v, e = _quad(lambda s: 2 / mpmath.sqrt(1 + s * s), [0, 1])  # t = s^2
        return [_result(v, e)]
    return [_result(*omega_integral(p["b"], _eta(p), -bet, Fraction(0), bet, bet))]


def _K_below_box(d: Any) -> Box:
    bet = d(interval(Fraction(0), F1, (Fraction(0), TINY, F1, 1 - Fraction(1, 10**6)),
                     log=True, point=True))
    return {"a": a_iv(d), "b": b_iv(d), "beta": (bet[0], bet[0])}


register(Definition(
    FL + "K_below", "K(|beta|) = sqrt(ab) (F_c(0) - F_c(|beta|)), c = b|beta| (L3)",
    _K_below_val,
    (Adaptor("ab_beta", _K_below_box, lambda d, B: {**_pt(d, B, "a", "b"),
                                                    "beta": B["beta"][0]},
             lambda B: enclosure(FL + "K_below")(*_balls(B, "a", "b"), B["beta"][0]), 80),)))


def _K_upper_box(d: Any) -> Box:
    p = d(interval(Fraction(0), F1, (Fraction(0), TINY, F1, 1 - Fraction(1, 10**6)), log=True))
    return {"a": a_iv(d), "b": b_iv(d), "beta": p}


def _K_upper_point(d: Any, B: Box) -> Point | None:
    pt = {**_pt(d, B, "a", "b"), "beta": pick(d, B["beta"])}
    return pt if pt["beta"] > 0 else None  # c = b beta > 0: p = 0 is no point of K


register(Definition(
    FL + "K_upper", "(L6) an upper bound of K(p) = sqrt(ab) F~_c(p), c = bp, over a box of "
    "(a, b, p)", _K_below_val,
    (Adaptor("ab_beta_box", _K_upper_box, _K_upper_point,
             lambda B: enclosure(FL + "K_upper")(B["a"], B["b"], B["beta"]), 60),),
    side="upper"))


def _gpi_val(p: Point) -> Value:
    """(L6 iv): min(0, g'(x)) at the point x of [0, x_hi] (numerical derivative of g)."""
    v = mpmath.diff(lambda t: g_def(t, p["b"], _eta(p)), mp(p["x"]))
    v = min(v, mpmath.mpf(0))
    return [(v, REL * 100 * (1 + abs(v)))]


def _gpi_box(d: Any) -> Box:
    a, b = a_iv(d), b_iv(d)
    return {"a": (a[0], a[0]), "b": (b[0], b[0]),
            "xhi": d(interval(Fraction(0), 1 - Fraction(1, 10**6), X_EDGES, point=True))}


register(Definition(
    FL + "g_prime_inf", "(L6 iv) a lower bound of min(0, g') on [0, x_hi] at one body", _gpi_val,
    (Adaptor("ab_x", _gpi_box,
             lambda d, B: {"a": B["a"][0], "b": B["b"][0], "x": pick(d, (Fraction(0),
                                                                          B["xhi"][1]))},
             lambda B: enclosure(FL + "g_prime_inf")(B["a"][0], B["b"][0], B["xhi"][1]), 200),),
    side="lower"))


def _htilde_val(p: Point) -> Value:
    """h~(u) = sqrt(ab)(F(x_i) - F(u)) - T(u) = int_{x_i}^u (g - 1) dx/sqrt(x(x - beta))
    (T = int_{x_i}^u dx/sqrt(x(x - beta)), L1), x_i = 0 (c > 0) or beta (c < 0)."""
    bet, u = p["beta_abs"], p["u"]
    if p["sign"] > 0:
        r = omega_integral(p["b"], _eta(p), -bet, Fraction(0), u, bet, minus=True)
    else:
        r = omega_integral(p["b"], _eta(p), bet, bet, u, Fraction(0), minus=True)
    return [_result(*r)]


def _htilde_box(d: Any) -> Box:
    u = d(interval(Fraction(1, 10**12), F1, (F1, HALF, Fraction(1, 10**12)), log=True,
                   point=True))[0]
    bet = d(interval(TINY, u, (TINY, u, u * (1 - Fraction(1, 10**6))), log=True, point=True))[0]
    return {"a": a_iv(d), "b": b_iv(d), "sign": d(st.sampled_from([1, -1])), "u": u, "beta": bet}


register(Definition(
    FL + "htilde_value", "h~(u) = sqrt(ab)(F(x_i) - F(u)) - T(u) (L1)", _htilde_val,
    (Adaptor("ab_u_beta", _htilde_box,
             lambda d, B: {**_pt(d, B, "a", "b"), "sign": B["sign"], "u": B["u"],
                           "beta_abs": B["beta"]},
             lambda B: enclosure(FL + "htilde_value")(*_balls(B, "a", "b"), B["sign"], B["u"],
                                                      B["beta"]), 80),)))


# ---- um.newton_u_m ------------------------------------------------------------------------
def _u_m_val(p: Point) -> Value:
    """u_m: the zero of G'(u) = exp(-2 pi sqrt(ab) + h(u)) h'(u) - 1 in ]|beta|, 1/2[ (Sup. Sec.
    III, c > 0), with h by quadrature and h' by its closed form; then u_m/|beta| and h'(u_m)."""
    a, b, c = p["a"], p["b"], p["c"]
    eta, eps = b / a, c / b
    sab = 2 * mpmath.pi * mpmath.sqrt(mp(a) * mp(b))

    def Gp(lnu: Any) -> Any:
        u = mpmath.exp(lnu)
        hv, _ = omega_integral(b, eta, -eps, u, F1, u + mp(eps))
        return mpmath.exp(-sab + hv + lnu) * hprime_def(b, eta, u, u + mp(eps)) - 1

    lo, hi = mpmath.log(mp(eps)) + mpmath.mpf(10) ** -6, mpmath.log(mpmath.mpf(1) / 2)
    with mpmath.workdps(12):  # bracket by bisection (G' > 0 before u_m, < 0 after)
        for _ in range(14):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if Gp(mid) > 0 else (lo, mid)
    r = mpmath.findroot(Gp, (mp(lo), mp(hi)), solver="secant",
                        tol=mpmath.mpf(10) ** -(2 * DPS - 10), maxsteps=50)
    um_ = mpmath.exp(r)
    hp = hprime_def(b, eta, um_, um_ + mp(eps))
    tol = mpmath.mpf(10) ** -(DPS - 12)
    return [(um_, tol * um_), (um_ / mp(eps), tol * um_ / mp(eps)), (hp, tol * abs(hp))]


register(Definition(
    UM + "newton_u_m", "u_m, u_m/|beta|, h'(u_m): the maximum of G = f - u (c > 0)", _u_m_val,
    (Adaptor("abc", lambda d: {"abc": d(st.sampled_from([
        ("12.54", "0.06", "1e-8"), ("12.54", "0.06", "1e-6"), ("8.82", "0.078", "1e-9"),
        ("100", "0.3", "1e-20")]))},
        lambda d, B: dict(zip("abc", map(Fraction, B["abc"]), strict=True)),
        lambda B: enclosure(UM + "newton_u_m")(*B["abc"]), 4),),
    outputs=lambda r: [r.ball, r.ratio_to_beta, r.hprime]))


# ========================================================================================
# Not enclosures
# ========================================================================================
EXEMPT: dict[str, str] = {
    BX + "frac": "parses an exact rational (no ball, no rounding)",
    BX + "to_fraction": "the exact value of an exact ball (no rounding; raises otherwise)",
    BX + "working_dps": "the precision context manager (re-exported), not a quantity",
    TL + "working_dps": "the precision context manager (re-exported), not a quantity",
    UM + "UmEnclosure": "the result record of newton_u_m (checked through newton_u_m)",
}

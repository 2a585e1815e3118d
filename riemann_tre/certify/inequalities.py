r"""The paper's inequalities as charts with enclosures: what :func:`~.bnb.prove` proves.

An :class:`Inequality` states :math:`q < 0` on a domain made of one or more **charts**. A chart
is a box of exact rationals in normalised coordinates (see :mod:`.boxes`) together with the
map from those coordinates to the physical :math:`(a, b, c, u)`; the charts of an inequality
cover its physical domain (said, with the reason, in each builder's docstring). Two functions
define it:

* ``upper(chart, box)``: a ball whose **upper end** bounds :math:`q` from above at every point
  of the box (a leaf is proved when this upper end is :math:`< 0`);
* ``at_point(chart, point)``: a ball that contains :math:`q` at one exact point (a certified
  counterexample when its lower end is :math:`> 0`).

Both are re-run by the independent checker (:mod:`.checker`) from the certificate alone. The
builders are registered in ``BUILDERS`` by claim id (:func:`ids` lists them);
:func:`build` makes an inequality from
a claim id and a region (exact rational intervals for ``a``, ``b`` and points for ``u0``, ...).

Claims (Sup. Sec. III unless said otherwise)
--------------------------------------------
``h_bound``
    :math:`|h_{a,b,c}(u)| \le M(u_0)` for :math:`|\beta| < u \le u_0`, :math:`|c| \le c_T`.
``hprime_c_neg``
    Proposition 1's step :math:`h'(u) \le -1/2` on :math:`]|c/b|, u_0[` for :math:`c < 0`.
``thm1_upper``
    Theorem 1's printed upper bound :math:`\epsilon_S < \arcsin e^{-\pi\sqrt{ab} - m/2}`.
``thm1_upper_corrected``
    Proposition 1's :math:`u_S < e^{-2\pi\sqrt{ab} + M(u_0)}`
    (:math:`\epsilon_S < \arcsin e^{-\pi\sqrt{ab} + m/2}`).
``thm1_lower``
    :math:`u_S > |c/b|`, i.e. :math:`f(|\beta|) > |\beta|` (the existence argument).
``f_u0``
    :math:`f(u_0) < u_0` (the second condition of the existence argument).
``hprime_le_r``, ``hprime_nonpos_sqrt``
    The :math:`c > 0` steps :math:`h' \le r` and ":math:`h' \le 0` for
    :math:`u \ge \sqrt{|c/b|}`".

Since :math:`F' = -\frac{1-bu}{b\sqrt{P(u)}} < 0` on :math:`]\max(0,\beta), 1[` for
:math:`0 < b < 1` (Eq. 3), :math:`F` is strictly decreasing: :math:`F(u) = 2\pi` has at most
one solution, and :math:`u_S < B \iff F(B) < 2\pi`. This turns the bounds on :math:`u_S`
into inequalities on :math:`F` at explicit points, with no root to locate.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.certify import tail as tl
from riemann_tre.certify import um

arb = flint.arb

Interval = tuple[Fraction, Fraction]
BoxT = Mapping[str, Interval]

__all__ = ["BUILDERS", "Chart", "Inequality", "build", "ids", "parse_region"]


@dataclass(frozen=True)
class Chart:
    """A box of normalised coordinates and the meaning of its map to :math:`(a, b, c, u)`."""

    name: str
    domain: dict[str, Interval]
    meaning: str

    @property
    def dims(self) -> tuple[str, ...]:
        return tuple(self.domain)


@dataclass(frozen=True)
class Inequality:
    """The statement :math:`q < 0` on the union of ``charts`` (see the module docstring)."""

    id: str
    statement: str
    quantity: str
    region: dict[str, Interval]
    charts: tuple[Chart, ...]
    upper: Callable[[str, BoxT], flint.arb] = field(repr=False, compare=False)
    at_point: Callable[[str, BoxT], flint.arb] = field(repr=False, compare=False)
    dps: int = 15
    #: ``physical(chart, point)``: the physical coordinates (c, u, ...) of a chart point, as
    #: balls (for reports; ``None`` when the chart point stands for a family of points).
    physical: Callable[[str, BoxT], dict[str, flint.arb]] | None = field(
        default=None, repr=False, compare=False)

    def chart(self, name: str) -> Chart:
        for c in self.charts:
            if c.name == name:
                return c
        raise KeyError(name)


def _iv(x: Any) -> Interval:
    if isinstance(x, tuple | list):
        lo, hi = bx.frac(x[0]), bx.frac(x[1])
    else:
        lo = hi = bx.frac(x)
    if lo > hi:
        raise ValueError(f"empty interval [{lo}, {hi}]")
    return lo, hi


def parse_region(region: Mapping[str, Any] | None, defaults: Mapping[str, Any]
                 ) -> dict[str, Interval]:
    """Exact intervals for every key of ``defaults``, overridden by ``region``.

    Values are a number / string (a point) or a pair ``(lo, hi)``; ``"lo:hi"`` strings are
    accepted too (the CLI's ``--region KEY=LO:HI``)."""
    out = {k: _iv(v) for k, v in defaults.items()}
    for k, v in (region or {}).items():
        if k not in out:
            raise KeyError(f"unknown region key {k!r}; known: {sorted(out)}")
        if isinstance(v, str) and ":" in v:
            v = tuple(v.split(":", 1))
        out[k] = _iv(v)
    return out


def _balls(box: BoxT) -> dict[str, flint.arb]:
    return {k: bx.ball(v) for k, v in box.items()}


def _physical(B: Mapping[str, flint.arb], region: Mapping[str, Interval]
              ) -> tuple[flint.arb, flint.arb, flint.arb]:
    """``a``, ``b`` (chart coordinates when the region gives them a width) and ``u0``."""
    u0 = bx.ball(region["u0"])
    return B["a"], B["b"], u0


def _ab_dims(region: Mapping[str, Interval]) -> dict[str, Interval]:
    return {"a": region["a"], "b": region["b"]}


RACKET_REGION = {"a": bx.RACKET[0], "b": bx.RACKET[1], "u0": Fraction(1, 2)}


# ----------------------------------------------------------------------------------------
# |h| <= M(u0)
# ----------------------------------------------------------------------------------------
def _h_bound(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h(u)| \le M(u_0)` on :math:`|\beta| < u \le u_0`, :math:`|c| \le c_T`.

    Charts (``X`` is a region key, default 1/10, with :math:`|\beta| < X \le u_0`):

    * ``far``: :math:`(a, b, s, u)`, :math:`s = c/c_T \in [-1, 1]`, :math:`u \in [X, u_0]`;
      enclosure :func:`.boxes.h` (Carlson form with monotone :math:`R_F, R_J`).
    * ``corner``: :math:`(a, b, s, \rho)`, :math:`\rho = |\beta|/u \in [0, 1]`, for the points
      with :math:`u \le X`; enclosure :func:`.boxes.h_corner`.

    Every physical point :math:`(a, b, c, u)` of the domain has :math:`u \ge X` (far) or
    :math:`u \le X` with :math:`\rho = |\beta|/u \in [0, 1)` (corner): the charts cover it.

    The region key ``c`` (a point or an interval of exact rationals) replaces the coordinate
    :math:`s` by :math:`c` itself (any :math:`c` with :math:`|c/b| < X`, not only Theorem 1's
    range). For one :math:`c \ne 0` and one :math:`b` (and no ``X`` given) there is a single
    chart ``far`` with :math:`u \in [|c/b|, u_0]` (exact rational ends; :math:`u - \beta` is
    formed exactly). The region key ``K`` (default: none) replaces :math:`M(u_0)` by ``K`` in the
    inequality (:math:`|h| \le K`), to measure how tight the bound is; :math:`c_T` keeps
    :math:`M(u_0)`.
    """
    R = parse_region(region, {**RACKET_REGION, "X": Fraction(1, 10), "K": Fraction(0),
                              "c": Fraction(0)})
    K = R.pop("K")[0]
    if region is not None and "K" in region:
        R["K"] = (K, K)
    c_iv = R.pop("c")
    use_c = region is not None and "c" in region
    if use_c:
        R["c"] = c_iv
    X = R["X"][0]
    if R["X"][0] != R["X"][1] or not (0 < X <= R["u0"][0]):
        raise ValueError("X must be one point with 0 < X <= u0")
    if R["u0"][0] != R["u0"][1]:
        raise ValueError("u0 must be one point")
    one = Fraction(1)
    cdim = {"c": c_iv} if use_c else {"s": (-one, one)}
    cmean = "c = c" if use_c else "c = s*b*exp(-2*pi*sqrt(ab) - M(u0))"
    far = Chart("far", {**_ab_dims(R), **cdim, "u": (X, R["u0"][0])}, f"{cmean}, u = u")
    corner = Chart("corner", {**_ab_dims(R), **cdim, "rho": (Fraction(0), one)},
                   f"{cmean}, u = |c/b|/rho, u <= X")
    charts: tuple[Chart, ...] = (far, corner)
    beta_exact: Fraction | None = None
    if (use_c and c_iv[0] == c_iv[1] != 0 and R["b"][0] == R["b"][1]
            and "X" not in (region or {})):
        beta_exact = -c_iv[0] / R["b"][0]
        if not abs(beta_exact) < R["u0"][0]:
            raise ValueError(f"|c/b| = {abs(beta_exact)} >= u0: the domain is empty")
        R.pop("X")
        far = Chart("far", {**_ab_dims(R), **cdim, "u": (abs(beta_exact), R["u0"][0])},
                    "c = c, u = u (from |c/b|)")
        charts = (far,)

    def bound(u0: flint.arb) -> flint.arb:
        return bx.exact(R["K"][0]) if "K" in R else bx.M(u0)

    def c_ball(B: Mapping[str, flint.arb], a: flint.arb, b: flint.arb, u0: flint.arb
               ) -> flint.arb:
        return B["c"] if use_c else bx.c_of_s(B["s"], a, b, u0)

    def q(chart: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        c = c_ball(B, a, b, u0)
        if chart == "far" and beta_exact is not None:
            lo, hi = box["u"]
            hv = bx.h(a, b, c, B["u"], u_minus_beta=bx.ball((lo - beta_exact, hi - beta_exact)))
        elif chart == "far":
            hv = bx.h(a, b, c, B["u"])
        else:
            hv = bx.h_corner(a, b, None, B["rho"], u0, bx.exact(X), beta=-c / b)
        return abs(hv) - bound(u0)

    def phys(chart: str, pt: BoxT) -> dict[str, flint.arb]:
        B = _balls(pt)
        a, b, u0 = _physical(B, R)
        c = c_ball(B, a, b, u0)
        if chart == "far":
            return {"c": c, "u": B["u"], "u - |c/b|": B["u"] - abs(c / b)}
        if c.is_zero() or B["rho"].is_zero():
            return {}
        beta_abs = abs(c / b)
        sgn = arb(1) if c > 0 else arb(-1)
        return {"c": c, "u": beta_abs / B["rho"], "u - beta": beta_abs * (1 / B["rho"] + sgn)}

    def at_point(chart: str, pt: BoxT) -> flint.arb:
        """Direct Carlson evaluation where the chart point is one physical point (tight);
        the corner enclosure where it stands for a family (c = 0 or rho = 0)."""
        P = phys(chart, pt)
        if chart == "far" or not P:
            return q(chart, pt)
        B = _balls(pt)
        a, b, u0 = _physical(B, R)
        if not (P["u"] < bx.ball(R["u0"])):
            return arb(0, "inf")  # not a point of the claim's domain: never a counterexample
        hv = bx.h(a, b, P["c"], P["u"], u_minus_beta=P["u - beta"])
        return abs(hv) - bound(u0)

    bound_s = f"K = {R['K'][0]}" if "K" in R else "M(u0)"
    crange = (f"c in [{c_iv[0]}, {c_iv[1]}]" if use_c
              else "|c| <= b exp(-2 pi sqrt(ab) - M(u0))")
    return Inequality("h_bound", f"|h_{{a,b,c}}(u)| <= {bound_s} for |c/b| < u <= u0 and "
                      f"{crange} (Sup. Sec. III, Eq. (5))",
                      f"|h(u)| - {bound_s.split(' =')[0]}", R, charts, q, at_point,
                      physical=phys)


# ----------------------------------------------------------------------------------------
# h'(u) <= -1/2 for c < 0 (Proposition 1's proof)
# ----------------------------------------------------------------------------------------
def _hprime_c_neg(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`h'(u) \le -\tfrac12` for :math:`u \in\, ]|c/b|, u_0[` and
    :math:`-c_T \le c < 0` (Proposition 1, case :math:`c \le 0`).

    One chart ``log``: :math:`(a, b, s, \tau)` with :math:`s = c/c_T \in [-1, -s_{min}]`
    (``s_min`` a region key, default :math:`10^{-3}`: the search region, inside the stated one)
    and :math:`u = |\beta|^{1-\tau}u_0^\tau`, :math:`\tau \in [0, 1]` (:func:`.boxes.u_of_tau`).
    """
    R = parse_region(region, {**RACKET_REGION, "s_min": Fraction(1, 1000)})
    one = Fraction(1)
    chart = Chart("log", {**_ab_dims(R), "s": (-one, -R["s_min"][0]), "tau": (Fraction(0), one)},
                  "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = |c/b|^(1 - tau) * u0^tau")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        c = bx.c_of_s(B["s"], a, b, u0)
        beta_abs = abs(c / b)
        u, _, rho_inv = bx.u_of_tau(B["tau"], beta_abs, u0)
        return bx.h_prime(a, b, c, u, rho=1 / rho_inv) + arb(1) / 2

    return Inequality("hprime_c_neg", "h'(u) <= -1/2 for u in ]|c/b|, u0[ and c < 0 in "
                      "Theorem 1's range (Proposition 1, proof, case c <= 0)",
                      "h'(u) + 1/2", R, (chart,), q, q, physical=_log_physical(R, False))


# ----------------------------------------------------------------------------------------
# Bounds on u_S through F at explicit points (F strictly decreasing)
# ----------------------------------------------------------------------------------------
def _s_chart(R: Mapping[str, Interval]) -> Chart:
    one = Fraction(1)
    return Chart("c", {**_ab_dims(R), "s": (-one, one)},
                 "c = s*b*exp(-2*pi*sqrt(ab) - M(u0))")


def _F_at(region: Mapping[str, Any] | None, cid: str, sign: int, statement: str, quantity: str
          ) -> Inequality:
    R = parse_region(region, RACKET_REGION)
    chart = _s_chart(R)
    two_pi = 2 * arb.pi()

    def q(chart_name: str, box: BoxT, upper: bool = True) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        c = bx.c_of_s(B["s"], a, b, u0)
        e = -2 * arb.pi() * (a * b).sqrt() + sign * bx.M(u0)
        # u = e^{e} >= |beta| (= at s = +-1 when sign = -1): u - beta = e^e + c/b >= 0
        u = e.exp()
        if u > 1:  # B > 1: u_S < 1 < B, and F(min(B, 1)) - 2 pi = F(1) - 2 pi = -2 pi
            return -two_pi
        if not u < 1:  # B straddles 1: F decreasing, so F(min(B, 1)) <= F(lower end of B)
            if not upper:
                return arb(0, "inf")  # no lower bound here: never a counterexample
            u = arb(u.lower())
        umb = u + c / b
        return bx.F(a, b, c, u, u_minus_beta=umb if sign > 0 else umb.nonnegative_part()) - two_pi

    def at_point(chart_name: str, box: BoxT) -> flint.arb:
        return q(chart_name, box, upper=False)

    return Inequality(cid, statement, quantity, R, (chart,), q, at_point)


def _thm1_upper(region: Mapping[str, Any] | None) -> Inequality:
    r"""Theorem 1 as printed: :math:`\epsilon_S < \arcsin e^{-\pi\sqrt{ab} - m/2}`, i.e.
    :math:`u_S = \sin^2\epsilon_S < B = e^{-2\pi\sqrt{ab} - M(u_0)}`, i.e. :math:`F(B) < 2\pi`
    (:math:`F` decreasing). Chart ``c``: :math:`s = c/c_T \in [-1, 1]`; :math:`B \ge |\beta|`."""
    return _F_at(region, "thm1_upper", -1,
                 "eps_S < arcsin(exp(-pi sqrt(ab) - m/2)) for |c| < b exp(-2 pi sqrt(ab) - m) "
                 "(Theorem 1, Eq. (4), upper bound as printed)",
                 "F(exp(-2 pi sqrt(ab) - M(u0))) - 2 pi")


def _thm1_upper_corrected(region: Mapping[str, Any] | None) -> Inequality:
    r"""Proposition 1's :math:`u_S < e^{-2\pi\sqrt{ab} + M(u_0)}` (the corrected Theorem 1:
    :math:`\epsilon_S < \arcsin e^{-\pi\sqrt{ab} + m/2}`), as :math:`F(e^{-2\pi\sqrt{ab}+M}) <
    2\pi`. Chart ``c`` as :func:`_thm1_upper`."""
    return _F_at(region, "thm1_upper_corrected", 1,
                 "u_S < exp(-2 pi sqrt(ab) + M(u0)), i.e. eps_S < arcsin(exp(-pi sqrt(ab) + m/2)) "
                 "for |c| < b exp(-2 pi sqrt(ab) - m) (Proposition 1; Theorem 1 corrected)",
                 "F(exp(-2 pi sqrt(ab) + M(u0))) - 2 pi")


def _f_u0(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`f(u_0) < u_0 \iff F(u_0) < 2\pi` on :math:`|c| \le c_T` (existence argument of
    Proposition 1). Chart ``c``."""
    R = parse_region(region, RACKET_REGION)
    two_pi = 2 * arb.pi()

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        return bx.F(a, b, bx.c_of_s(B["s"], a, b, u0), u0) - two_pi

    return Inequality("f_u0", "f(u0) < u0, i.e. F(u0) < 2 pi, for |c| <= b exp(-2 pi sqrt(ab) "
                      "- M(u0)) (Proposition 1, existence)", "F(u0) - 2 pi", R, (_s_chart(R),),
                      q, q)


def _thm1_lower(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`u_S > |c/b| \iff F(|\beta|) > 2\pi` (:math:`f(|\beta|) > |\beta|`), for
    :math:`0 < |c| \le c_T`: Theorem 1's lower bound :math:`\epsilon_S > \arcsin\sqrt{|c/b|}`.

    With :math:`|\beta| = |s|\,e^{-2\pi\sqrt{ab} - M(u_0)}`,
    :math:`F(|\beta|) - 2\pi = (h(|\beta|) + M(u_0) - \ln|s|)/\sqrt{ab}`, so
    :math:`q = -(h(|\beta|) + M(u_0) - \ln|s|)/\sqrt{ab}`, with :math:`h(|\beta|)` from
    :func:`.boxes.h_corner` at :math:`\rho = 1` (valid for every :math:`s`, also near 0) and
    :math:`-\ln|s| \ge -\ln\max|s| \ge 0`: ``upper`` uses only this lower bound on
    :math:`-\ln|s|` (at :math:`c = 0` the statement reads :math:`u_S > 0`, trivially true).
    """
    R = parse_region(region, {**RACKET_REGION, "X": Fraction(1, 10)})
    X = bx.exact(R["X"][0])

    def common(box: BoxT) -> tuple[flint.arb, flint.arb, flint.arb]:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        hb = bx.h_corner(a, b, B["s"], arb(1), u0, X)  # rho = 1: u = |beta|
        return hb + bx.M(u0), (a * b).sqrt(), B["s"]

    def upper(chart_name: str, box: BoxT) -> flint.arb:
        base, sab, s = common(box)
        smax = max(abs(box["s"][0]), abs(box["s"][1]))
        if smax == 0:
            return arb(-1)  # c = 0: u_S > 0 = |c/b| holds trivially (F(0+) = +infinity)
        return -(base - bx.exact(smax).log()) / sab

    def at_point(chart_name: str, box: BoxT) -> flint.arb:
        base, sab, s = common(box)
        if s.is_zero():
            return arb(-1)
        return -(base - abs(s).log()) / sab

    return Inequality("thm1_lower", "u_S > |c/b|, i.e. f(|beta|) > |beta| and eps_S > "
                      "arcsin sqrt|c/b|, for 0 < |c| <= b exp(-2 pi sqrt(ab) - M(u0)) "
                      "(Theorem 1; Proposition 1, existence)", "2 pi - F(|c/b|)", R,
                      (_s_chart(R),), upper, at_point)


# ----------------------------------------------------------------------------------------
# c > 0 steps of Proposition 1's proof
# ----------------------------------------------------------------------------------------
def _c_pos_chart(R: Mapping[str, Interval], start: str) -> Chart:
    one = Fraction(1)
    return Chart("log", {**_ab_dims(R), "s": (R["s_min"][0], one), "tau": (Fraction(0), one)},
                 f"c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = L^(1 - tau) * u0^tau, L = {start}")


def _log_physical(R: Mapping[str, Interval], sqrt_start: bool
                  ) -> Callable[[str, BoxT], dict[str, flint.arb]]:
    def phys(chart_name: str, pt: BoxT) -> dict[str, flint.arb]:
        B = _balls(pt)
        a, b, u0 = _physical(B, R)
        c = bx.c_of_s(B["s"], a, b, u0)
        L = abs(c / b).sqrt() if sqrt_start else abs(c / b)
        u, _, _ = bx.u_of_tau(B["tau"], L, u0)
        return {"c": c, "u": u}

    return phys


def _hprime_le_r(region: Mapping[str, Any] | None) -> Inequality:
    r"""Proposition 1, :math:`c > 0`: :math:`h'(u) \le r(u) = \frac1u -
    \frac{1}{\sqrt{u(u+|c/b|)}\sqrt{1-u}}` on :math:`]|c/b|, u_0[`, :math:`0 < c \le c_T`.

    Chart ``log``: :math:`s \in [s_{min}, 1]`, :math:`u = |\beta|^{1-\tau}u_0^\tau`.
    :math:`q = h' - r = \frac{1}{\sqrt{u(u+|\beta|)}}\big((1-u)^{-1/2} - g(u)\big)`."""
    R = parse_region(region, {**RACKET_REGION, "s_min": Fraction(1, 1000)})

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        c = bx.c_of_s(B["s"], a, b, u0)
        beta_abs = c / b
        u, _, rho_inv = bx.u_of_tau(B["tau"], beta_abs, u0)
        return (1 / (1 - u).sqrt() - bx.g(u, a, b)) / (u * (u + beta_abs)).sqrt()

    return Inequality("hprime_le_r", "h'(u) <= r(u) = 1/u - 1/(sqrt(u(u + |c/b|)) sqrt(1-u)) "
                      "on ]|c/b|, u0[ for 0 < c <= b exp(-2 pi sqrt(ab) - M(u0)) "
                      "(Proposition 1, proof, case c > 0)", "h'(u) - r(u)", R,
                      (_c_pos_chart(R, "|c/b|"),), q, q, physical=_log_physical(R, False))


def _hprime_nonpos_sqrt(region: Mapping[str, Any] | None) -> Inequality:
    r"""Proposition 1, :math:`c > 0`: ":math:`h' \le 0` if :math:`u \ge \sqrt{|c/b|}`", on
    :math:`[\sqrt{|c/b|}, u_0]`, :math:`0 < c \le c_T`.

    Chart ``log``: :math:`s \in [s_{min}, 1]`, :math:`u = \sqrt{|\beta|}^{1-\tau}u_0^\tau`;
    :math:`q = h'(u)`."""
    R = parse_region(region, {**RACKET_REGION, "s_min": Fraction(1, 1000)})

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        c = bx.c_of_s(B["s"], a, b, u0)
        u, _, _ = bx.u_of_tau(B["tau"], (c / b).sqrt(), u0)
        return bx.h_prime(a, b, c, u)

    return Inequality("hprime_nonpos_sqrt", "h'(u) <= 0 for sqrt|c/b| <= u <= u0 and 0 < c <= "
                      "b exp(-2 pi sqrt(ab) - M(u0)) (Proposition 1, proof, case c > 0)",
                      "h'(u)", R, (_c_pos_chart(R, "sqrt|c/b|"),), q, q,
                      physical=_log_physical(R, True))


# ----------------------------------------------------------------------------------------
# The two halves of the bound: |h1| and |h2|
# ----------------------------------------------------------------------------------------
def _h1_bound(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h_1(u)| \le 2\ln(1+\sqrt2)/\sqrt{1-u_0}` on :math:`]|\beta|, u_0]`,
    :math:`|c| \le c_T` (Sup. Sec. III).

    Charts as ``h_bound`` (``far``: :math:`h_1 = \sqrt{ab}(F_c - F_0)`, the two Carlson
    forms at :math:`c` and at 0; ``corner``: :func:`.boxes.h_corner` with ``part="h1"``)."""
    R = parse_region(region, {**RACKET_REGION, "X": Fraction(1, 10)})
    X = R["X"][0]
    one = Fraction(1)
    far = Chart("far", {**_ab_dims(R), "s": (-one, one), "u": (X, R["u0"][0])},
                "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = u")
    corner = Chart("corner", {**_ab_dims(R), "s": (-one, one), "rho": (Fraction(0), one)},
                   "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = |c/b|/rho, u <= X")

    def q(chart: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        bound = 2 * (1 + arb(2).sqrt()).log() / (1 - u0).sqrt()
        if chart == "far":
            c = bx.c_of_s(B["s"], a, b, u0)
            v = (a * b).sqrt() * (bx.F(a, b, c, B["u"]) - bx.F(a, b, arb(0), B["u"]))
        else:
            v = bx.h_corner(a, b, B["s"], B["rho"], u0, bx.exact(X), part="h1")
        return abs(v) - bound

    return Inequality("h1_bound", "|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0) for |c/b| < u <= u0 "
                      "and |c| <= b exp(-2 pi sqrt(ab) - M(u0)) (Sup. Sec. III)",
                      "|h1(u)| - 2 ln(1 + sqrt 2)/sqrt(1 - u0)", R, (far, corner), q, q)


def _h2_bound(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h_2(u)| \le 2\ln 2` on :math:`]0, u_0]` (hence on :math:`]|\beta|, u_0]` for
    every c: :math:`h_2` does not depend on c), Sup. Sec. III. One chart ``u``:
    :math:`u \in [0, u_0]` (:func:`.boxes.h2_enclosure`; :math:`u = 0` is the limit)."""
    R = parse_region(region, RACKET_REGION)
    chart = Chart("u", {**_ab_dims(R), "u": (Fraction(0), R["u0"][0])}, "u = u (any c)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        lo, hi = box["u"]
        return abs(bx.h2_enclosure(a, b, lo, hi)) - 2 * arb(2).log()

    return Inequality("h2_bound", "|h2(u)| <= 2 ln 2 for 0 < u <= u0 (Sup. Sec. III)",
                      "|h2(u)| - 2 ln 2", R, (chart,), q, q)


# ----------------------------------------------------------------------------------------
# Sup. Sec. IV: the Dzhanibekov h(c)
# ----------------------------------------------------------------------------------------
def _dzh_h_bound(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h(c)| \le 2\ln 2` for :math:`0 < c \le c_{max}` (Sup. Sec. IV), with the
    corrected definition :math:`h(c) = \sqrt{ab}\,\Delta\phi - g(c)` (the printed one has an
    extra :math:`1/\sqrt{ab}`). Defaults: the wing nut of the Dzhanibekov figure
    (:math:`a = 2.92`, :math:`b = 0.097`), :math:`c_{max} = 1/10`. One chart ``c``:
    :math:`c \in [0, c_{max}]` (:func:`.boxes.dzh_h`; :math:`c = 0` is the limit)."""
    R = parse_region(region, {"a": Fraction("2.92"), "b": Fraction("0.097"),
                              "c_max": Fraction(1, 10)})
    chart = Chart("c", {**_ab_dims(R), "c": (Fraction(0), R["c_max"][0])}, "c = c")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        lo, hi = box["c"]
        return abs(bx.dzh_h(B["a"], B["b"], lo, hi)) - 2 * arb(2).log()

    return Inequality("dzh_h_bound", "|h(c)| <= 2 ln 2 for 0 < c <= c_max, h(c) = sqrt(ab) "
                      "Delta phi(c) - 2 ln((sqrt b + sqrt(b + c))/sqrt c) (Sup. Sec. IV)",
                      "|h(c)| - 2 ln 2", R, (chart,), q, q)


# ----------------------------------------------------------------------------------------
# The tail ab >= T (a = infinity included) in the coordinate eta = b/a
# ----------------------------------------------------------------------------------------
def _tail_region(region: Mapping[str, Any] | None) -> tuple[dict[str, Interval], Fraction,
                                                             Fraction]:
    R = parse_region(region, {"b": Fraction(3, 50), "ab_min": Fraction(1000),
                              "u0": Fraction(1, 2), "X": Fraction(1, 10), "K": Fraction(0)})
    for k in ("ab_min", "u0", "X", "K"):
        if R[k][0] != R[k][1]:
            raise ValueError(f"{k} must be one point")
    (b_lo, b), T = R["b"], R["ab_min"][0]
    if not (0 < b_lo and b < 1 and T > 0):
        raise ValueError("need 0 < b < 1 and ab_min > 0")
    K, u0 = R["K"][0], R["u0"][0]
    if not (0 < u0 < 1 or (u0 == 1 and K > 0)) or K < 0:
        raise ValueError("need 0 < u0 < 1 (u0 = 1 only with K > 0) and K >= 0")
    # eta = b/a <= b^2/(ab) <= b_max^2/T: a box containing the tail of every b of the box
    return R, b * b / T, tl.beta_cap(T, u0, K if K > 0 else None)


def _h_bound_tail(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h(u)| \le M(u_0)` on :math:`|\beta| < u \le u_0` for **every**
    :math:`ab \ge T` (``ab_min``, default 1000) and :math:`b` in the box ``b``, in Theorem 1's
    :math:`c` range: the tail of the ab ladder, :math:`a = \infty` included (:mod:`.tail`).

    With the region key ``K > 0``: :math:`|h| \le K` instead, and the :math:`c` range
    :math:`|c| \le b e^{-2\pi\sqrt{ab} - K}` (``u0 = 1`` allowed). With :math:`K \le M(0^+)
    = 2\ln(1+\sqrt2) + 2\ln 2` and ``u0 = 1`` one proof serves **every**
    :math:`u_0 \in\, ]0, 1[`: :math:`M(u_0) > K` and Theorem 1's range for :math:`M(u_0)` lies
    inside the one for :math:`K`.

    Charts, with :math:`\eta = b/a \in [0, b^2/T]` and :math:`\beta \in [-B, B]`,
    :math:`B = 10^{-k} \ge e^{-2\pi\sqrt T - M(u_0)}` (:func:`.tail.beta_cap`), a box that
    contains every :math:`\beta = -c/b` with :math:`|c| \le b e^{-2\pi\sqrt{ab} - M(u_0)}`
    and :math:`ab \ge T`:

    * ``far``: :math:`u \in [X, u_0]`, enclosure :func:`.tail.h_eta`;
    * ``corner``: :math:`\rho = |\beta|/u \in [0, 1]` for :math:`u \le X`,
      enclosure :func:`.tail.h_corner_eta`.
    """
    R, eta_max, B = _tail_region(region)
    one, zero = Fraction(1), Fraction(0)
    dims = {"b": R["b"], "eta": (zero, eta_max), "beta": (-B, B)}
    far = Chart("far", {**dims, "u": (R["X"][0], R["u0"][0])},
                "a = b/eta, c = -b*beta, u = u")
    corner = Chart("corner", {**dims, "rho": (zero, one)},
                   "a = b/eta, c = -b*beta, u = |beta|/rho, u <= X")
    X = R["X"][0]

    def q(chart: str, box: BoxT) -> flint.arb:
        Bl = _balls(box)
        Bl["eta"] = Bl["eta"].nonnegative_part()  # eta >= 0 in the chart; only rounding dips
        u0 = bx.ball(R["u0"])
        if chart == "far":
            hv = tl.h_eta(Bl["b"], Bl["eta"], Bl["beta"], Bl["u"])
        else:
            hv = tl.h_corner_eta(Bl["b"], Bl["eta"], Bl["beta"], Bl["rho"], bx.exact(X))
        return abs(hv) - (bx.exact(R["K"][0]) if R["K"][0] > 0 else bx.M(u0))

    bnd = f"K = {R['K'][0]}" if R["K"][0] > 0 else "M(u0)"
    b_txt = (f"b = {R['b'][0]}" if R["b"][0] == R["b"][1]
             else f"b in [{R['b'][0]}, {R['b'][1]}]")
    return Inequality("h_bound_tail", f"|h(u)| <= {bnd} for |c/b| < u <= u0 = {R['u0'][0]}, "
                      f"every ab >= {R['ab_min'][0]} (a = infinity included) and {b_txt}, and "
                      f"|c/b| <= {B} (which contains the range |c| <= b exp(-2 pi sqrt(ab) - "
                      f"{bnd.split(' =')[0]}) for all those ab)", f"|h(u)| - {bnd.split(' =')[0]}",
                      R, (far, corner), q, q)


def _h2_bound_tail(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h_2(u)| \le 2\ln 2` on :math:`]0, u_0]` for every :math:`ab \ge T` at one
    :math:`b` (:math:`h_2` depends on :math:`a` only through :math:`\eta = b/a`). One chart
    ``u``: :math:`(b, \eta \in [0, b^2/T], u \in [0, u_0])`, enclosure :func:`.tail.h2_eta`."""
    R, eta_max, _ = _tail_region(region)
    zero = Fraction(0)
    chart = Chart("u", {"b": R["b"], "eta": (zero, eta_max), "u": (zero, R["u0"][0])},
                  "a = b/eta, u = u (any c)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        Bl = _balls(box)
        Bl["eta"] = Bl["eta"].nonnegative_part()  # eta >= 0 in the chart
        lo, hi = box["u"]
        return abs(tl.h2_eta(Bl["b"], Bl["eta"], lo, hi)) - 2 * arb(2).log()

    return Inequality("h2_bound_tail", f"|h2(u)| <= 2 ln 2 for 0 < u <= u0 and every ab >= "
                      f"{R['ab_min'][0]} (a = infinity included) at b = {R['b'][0]}",
                      "|h2(u)| - 2 ln 2", R, (chart,), q, q)


# ----------------------------------------------------------------------------------------
# c > 0: the maximum u_m of G = f - id (Proposition 1's proof; riemann_tre.certify.um)
# ----------------------------------------------------------------------------------------
def _g_increasing(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`g'(x) > 0` on :math:`[0, u_0]`, :math:`g = (1-bx)/\sqrt{(1-x)(1+bx/a)}`
    (c-independent), as :math:`q = -g'/g < 0` (:func:`.um.g_log_derivative`; :math:`g > 0`
    for :math:`0 < b < 1`). One chart ``x``."""
    R = parse_region(region, RACKET_REGION)
    chart = Chart("x", {**_ab_dims(R), "x": (Fraction(0), R["u0"][0])}, "x = x (any c)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        return -um.g_log_derivative(B["x"], B["a"], B["b"])

    return Inequality("g_increasing", "g'(x) > 0 on [0, u0], g(x) = (1-bx)/sqrt((1-x)(1+bx/a)) "
                      "(Proposition 1, proof, case c > 0: with it h'' + h'^2 < 0 where h' > 0)",
                      "-g'(x)/g(x)", R, (chart,), q, q)


def _Gprime_at_beta(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`G'(|\beta|) > 0` for :math:`0 < c \le c_T`, :math:`G = f - \mathrm{id}`:
    with :math:`|\beta| = s\,e^{-2\pi\sqrt{ab} - M(u_0)}`,
    :math:`G'(|\beta|) = \frac{e^{M(u_0) + h(|\beta|)}}{s}\big(1 - g(|\beta|)/\sqrt2\big) - 1`.

    One chart ``c``: :math:`s \in [0, 1]` (:math:`s = 0` as the limit); ``upper`` uses
    :math:`1/s \ge 1/s_{hi}` on the box, :math:`h(|\beta|)` from :func:`.boxes.h_corner` at
    :math:`\rho = 1`."""
    R = parse_region(region, {**RACKET_REGION, "X": Fraction(1, 10)})
    X = bx.exact(R["X"][0])
    chart = Chart("c", {**_ab_dims(R), "s": (Fraction(0), Fraction(1))},
                  "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = |c/b|")

    def val(box: BoxT, s_div: flint.arb) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        hb = bx.h_corner(a, b, B["s"], arb(1), u0, X)
        eps = bx.c_of_s(B["s"], a, b, u0) / b
        k = 1 - bx.g(eps, a, b) / arb(2).sqrt()
        if not k > 0:
            return arb(0, "inf")
        return 1 - (bx.M(u0) + hb).exp() * k / s_div

    def upper(chart_name: str, box: BoxT) -> flint.arb:
        return val(box, bx.exact(box["s"][1]))

    def at_point(chart_name: str, box: BoxT) -> flint.arb:
        if box["s"][0] == 0:
            return arb(-1)  # c = 0 is not a point of the statement (c > 0)
        return val(box, bx.exact(box["s"][0]))

    return Inequality("Gprime_at_beta", "G'(|c/b|) > 0, G(u) = exp(-2 pi sqrt(ab) + h(u)) - u, "
                      "for 0 < c <= b exp(-2 pi sqrt(ab) - M(u0)) (Proposition 1, proof, c > 0: "
                      "G increases from |c/b|)", "-G'(|c/b|)", R, (chart,), upper, at_point)


def _hprime_at_u0(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`h'(u_0) < 0` for :math:`0 \le c \le c_T` (so :math:`G'(u_0) < 0`). One chart
    ``c``: :math:`s \in [0, 1]`, :math:`h'(u_0) = (1 - g(u_0)/\sqrt{1 + |\beta|/u_0})/u_0`."""
    R = parse_region(region, RACKET_REGION)
    chart = Chart("c", {**_ab_dims(R), "s": (Fraction(0), Fraction(1))},
                  "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = u0")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        eps = bx.c_of_s(B["s"], a, b, u0) / b
        return (1 - bx.g(u0, a, b) / (1 + eps / u0).sqrt()) / u0

    return Inequality("hprime_at_u0", "h'(u0) < 0 for 0 <= c <= b exp(-2 pi sqrt(ab) - M(u0)) "
                      "(so G'(u0) < 0)", "h'(u0)", R, (chart,), q, q)


def _hprime_equiv_sqrt(region: Mapping[str, Any] | None) -> Inequality:
    r"""The ratio of :math:`h'` to the printed equivalent :math:`A(u) = 1/u -
    1/\sqrt{u(u+|\beta|)}` at the right end :math:`u = \sqrt{|\beta|}` of the interval of
    the statement, for :math:`0 < c \le c_T`: :math:`h'/A \le K` (``K``, default 1/2).

    With :math:`t = \sqrt{|\beta|}`: :math:`A(t) = 1/(\sqrt{1+t}(1+\sqrt{1+t}))` and
    :math:`h'(t) = A(t) - Q(t)/\sqrt{1+t}`, :math:`Q = (g-1)/x`
    (:func:`.boxes.g_minus_1_over_x`), so :math:`h'/A - 1 = -Q(t)(1+\sqrt{1+t})`: analytic
    at :math:`t = 0`. One chart ``c``: :math:`s \in [0, 1]` (:math:`s = 0`: the limit
    :math:`c \to 0^+`, where :math:`h'/A \to 1 - 2\kappa`, :math:`\kappa = 1/2 - b - b/(2a)`).
    """
    R = parse_region(region, {**RACKET_REGION, "K": Fraction(1, 2)})
    chart = Chart("c", {**_ab_dims(R), "s": (Fraction(0), Fraction(1))},
                  "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = sqrt(|c/b|)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        t = (bx.c_of_s(B["s"], a, b, u0) / b).nonnegative_part().sqrt()
        ratio = 1 - bx.g_minus_1_over_x(t, a, b) * (1 + (1 + t).sqrt())
        return ratio - bx.ball(R["K"])

    return Inequality("hprime_equiv_sqrt", f"h'(u)/(1/u - 1/sqrt(u(u + |c/b|))) <= {R['K'][0]} "
                      "at u = sqrt|c/b|, for 0 < c <= b exp(-2 pi sqrt(ab) - M(u0)) and in the "
                      "limit c -> 0+ (the negation of 'h' is equivalent to 1/u - 1/sqrt(u(u + "
                      "|c/b|)) on [|c/b|, sqrt|c/b|]')", "h'/A - K at u = sqrt|c/b|", R,
                      (chart,), q, q)


def _hprime_minus_approx(region: Mapping[str, Any] | None) -> Inequality:
    r"""The corrected asymptotics: :math:`|h'(u) - (1/u - 1/\sqrt{u(u+|\beta|)})| \le K`
    (``K``, default 3/4) for **every** :math:`c > 0` and :math:`0 < u \le u_0`.

    Exactly, :math:`h' - A = -Q(u)\sqrt{u/(u+|\beta|)}` with :math:`Q = (g-1)/x`, and
    :math:`\sqrt{u/(u+|\beta|)} < 1`, so it suffices that :math:`|Q| \le K` on
    :math:`[0, u_0]`: one chart ``x`` (c-independent), :math:`q = |Q(x)| - K`."""
    R = parse_region(region, {**RACKET_REGION, "K": Fraction(3, 4)})
    chart = Chart("x", {**_ab_dims(R), "x": (Fraction(0), R["u0"][0])}, "u = x (any c > 0)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        return abs(bx.g_minus_1_over_x(B["x"], B["a"], B["b"])) - bx.ball(R["K"])

    return Inequality("hprime_minus_approx", f"|h'(u) - (1/u - 1/sqrt(u(u + |c/b|)))| <= "
                      f"{R['K'][0]} for every c > 0 and 0 < u <= u0 (corrected form of the "
                      "c > 0 asymptotics)", "|(g(x) - 1)/x| - K", R, (chart,), q, q)


def _h1_step(region: Mapping[str, Any] | None) -> Inequality:
    r"""The step of the :math:`h_1` bound (Sup. Sec. III): :math:`|h_1(u)| \le
    \frac{1}{\sqrt{1-u_0}}\big|\int_u^1 d\big|`, :math:`d = 1/\sqrt{x(x-\beta)} - 1/x`,
    :math:`\int_u^1 d = 2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-\beta/u}}`, for
    :math:`|\beta| < u \le u_0`, :math:`|c| \le c_T`.

    Charts ``far`` / ``neg``: :math:`(a, b, s, u)`, :math:`s \in [s_{min}, 1]` /
    :math:`[-1, -s_{min}]`, :math:`u \in [X, u_0]` (``X`` default 1/10, ``s_min`` 1/1000): a
    search region inside the stated one (the corner :math:`u < X` and :math:`|s| < s_{min}`
    are not searched), so this builder can only disprove the statement on the whole domain.
    :math:`h_1 = \sqrt{ab}(F_c - F_0)`; evaluated at 30 digits (the difference is of the
    order of :math:`|\beta|`)."""
    R = parse_region(region, {**RACKET_REGION, "X": Fraction(1, 10),
                              "s_min": Fraction(1, 1000)})
    one, smin = Fraction(1), R["s_min"][0]
    far = Chart("far", {**_ab_dims(R), "s": (smin, one), "u": (R["X"][0], R["u0"][0])},
                "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)) > 0, u = u")
    neg = Chart("neg", {**_ab_dims(R), "s": (-one, -smin), "u": (R["X"][0], R["u0"][0])},
                "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)) < 0, u = u")

    def q(chart: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        a, b, u0 = _physical(B, R)
        c = bx.c_of_s(B["s"], a, b, u0)
        u = B["u"]
        h1 = (a * b).sqrt() * (bx.F(a, b, c, u) - bx.F(a, b, arb(0), u))
        beta = -c / b
        K = 2 * ((1 + (1 - beta).sqrt()) / (1 + (1 - beta / u).sqrt())).log()
        return abs(h1) - abs(K) / (1 - u0).sqrt()

    return Inequality("h1_step", "|h1(u)| <= (1/sqrt(1 - u0)) |int_u^1 (1/sqrt(x(x - beta)) - "
                      "1/x) dx| for |c/b| < u <= u0 and |c| <= b exp(-2 pi sqrt(ab) - M(u0)) "
                      "(Sup. Sec. III, step of the h1 bound)",
                      "|h1(u)| - |int_u^1 d|/sqrt(1 - u0)", R, (far, neg), q, q, dps=30)


def _h2_majorant(region: Mapping[str, Any] | None) -> Inequality:
    r"""The majorant of the :math:`h_2` bound (Sup. Sec. III),
    :math:`|g(x) - 1| \le (1 - \sqrt{1-x})/\sqrt{1-x}` on :math:`]0, 1[`, for
    :math:`a \ge a_{min}(b) = b/(2(1-b)\theta_{max})`.

    The upper half :math:`g - 1 \le (1-x)^{-1/2} - 1` is exact (:math:`1 - bx \le 1 \le
    \sqrt{1 + bx/a}`); the lower half :math:`1 - g \le (1-x)^{-1/2} - 1` is proved on two
    charts in :math:`(b, \theta)`, :math:`b/a = \eta = 2(1-b)\theta`,
    :math:`\theta \in [0, \theta_{max}]` (``theta_max`` default 10/11; :math:`\theta = 0` is
    :math:`a = \infty`; :math:`\theta = 1` is the exact threshold :math:`a = b/(2(1-b))`,
    where the two sides agree to first order at :math:`x = 0`):

    * ``near``: :math:`x \in [0, 1/2]`, divided by :math:`x`:
      :math:`q = -Q(x) - 1/(\sqrt{1-x}(1 + \sqrt{1-x}))`, :math:`Q = (g-1)/x`;
    * ``far``: :math:`y = \sqrt{1-x} \in [0, 3/4]` (:math:`x \ge 7/16`), multiplied by
      :math:`y`: :math:`q = 2y - 1 - y\,g`, :math:`y g = (1 - b(1-y^2))/\sqrt{1+\eta(1-y^2)}`.
    """
    R = parse_region(region, {"b": Fraction(3, 50), "theta_max": Fraction(10, 11)})
    zero = Fraction(0)
    dims = {"b": R["b"], "theta": (zero, R["theta_max"][0])}
    near = Chart("near", {**dims, "x": (zero, Fraction(1, 2))}, "a = b/(2(1-b) theta), x = x")
    far = Chart("far", {**dims, "y": (zero, Fraction(3, 4))},
                "a = b/(2(1-b) theta), x = 1 - y^2")

    def q(chart: str, box: BoxT) -> flint.arb:
        B = _balls(box)
        b = B["b"]
        eta = (2 * (1 - b) * B["theta"]).nonnegative_part()
        if chart == "near":
            x = B["x"]
            r = (1 - x).sqrt()
            return -tl.Q_eta(x, b, eta) - 1 / (r * (1 + r))
        y = B["y"]
        x1 = 1 - y * y
        return 2 * y - 1 - (1 - b * x1) / (1 + eta * x1).sqrt()

    return Inequality("h2_majorant", "|1 - bx - sqrt((1-x)(1-x/alpha))|/sqrt((1-x)(1-x/alpha)) <= "
                      "(1 - sqrt(1-x))/sqrt(1-x) on ]0, 1[ for a >= b/(2(1-b) theta_max) "
                      "(Sup. Sec. III, majorant of h2)", "1 - g(x) - ((1-x)^(-1/2) - 1), scaled",
                      R, (near, far), q, q)


def _h1_bound_tail(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h_1(u)| \le 2\ln(1+\sqrt2)/\sqrt{1-u_0}` on :math:`]|\beta|, u_0]` for every
    :math:`ab \ge T` and :math:`b` in the box ``b``, Theorem 1's :math:`c` range (the boxes
    of ``h_bound_tail``).

    * ``far`` (:math:`u \in [X, u_0]`): :math:`h_1 = \int_u^1 d\,g`, :math:`d` of one sign
      with :math:`|d| \le |\beta|/(x^2(1 - |\beta|/X))`, and :math:`g \le 1 + |g - 1|`, so
      :math:`|h_1| \le \frac{|\beta|}{1 - |\beta|/X}\big(\int_X^1 \frac{|g-1|}{x^2} +
      \frac1X\big)` (:func:`.tail.tail_bound_eta`): an explicit bound, no subtraction;
    * ``corner``: :func:`.tail.h_corner_eta` with ``part="h1"``.
    """
    R, eta_max, B = _tail_region(region)
    one, zero = Fraction(1), Fraction(0)
    dims = {"b": R["b"], "eta": (zero, eta_max), "beta": (-B, B)}
    far = Chart("far", {**dims, "u": (R["X"][0], R["u0"][0])}, "a = b/eta, c = -b*beta, u = u")
    corner = Chart("corner", {**dims, "rho": (zero, one)},
                   "a = b/eta, c = -b*beta, u = |beta|/rho, u <= X")
    X = bx.exact(R["X"][0])

    def q(chart: str, box: BoxT) -> flint.arb:
        Bl = _balls(box)
        Bl["eta"] = Bl["eta"].nonnegative_part()  # eta >= 0 in the chart
        u0 = bx.ball(R["u0"])
        bound = 2 * (1 + arb(2).sqrt()).log() / (1 - u0).sqrt()
        if chart == "far":
            bmax = arb(abs(Bl["beta"]).upper())
            if not (bmax < X):
                return arb(0, "inf")
            v = bmax / (1 - bmax / X) * (tl.tail_bound_eta(Bl["b"], Bl["eta"], X) + 1 / X)
            return v - bound
        hv = tl.h_corner_eta(Bl["b"], Bl["eta"], Bl["beta"], Bl["rho"], X, part="h1")
        return abs(hv) - bound

    return Inequality("h1_bound_tail", f"|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0) for |c/b| < u "
                      f"<= u0, every ab >= {R['ab_min'][0]} (a = infinity included), b in "
                      f"[{R['b'][0]}, {R['b'][1]}] and |c/b| <= {B}",
                      "|h1(u)| - 2 ln(1 + sqrt 2)/sqrt(1 - u0)", R, (far, corner), q, q)


def _um_tail(region: Mapping[str, Any] | None) -> Inequality:
    r"""The three inequalities behind the uniqueness of :math:`u_m` (:mod:`.um`) for **every**
    :math:`ab \ge T` and :math:`b` in the box ``b`` (default :math:`[1/1000, 49/100]`), and
    every :math:`0 < c \le b e^{-2\pi\sqrt{ab} - M(u_0)}` (boxes of ``h_bound_tail``,
    :math:`\varepsilon = |\beta| \in [0, B]`):

    * ``g``: :math:`q = -g'/g` on :math:`x \in [0, u_0]` (in :math:`(b, \eta)`);
    * ``beta``: :math:`q = 1 - e^{M(u_0) + h(\varepsilon)}(1 - g(\varepsilon)/\sqrt2)`, an
      upper bound of :math:`-G'(|\beta|)` since :math:`s = c/c_T \le 1`
      (:func:`.tail.h_corner_eta` at :math:`\rho = 1`);
    * ``u0``: :math:`q = h'(u_0) = (1 - g(u_0)/\sqrt{1 + \varepsilon/u_0})/u_0`.
    """
    reg = {"b": (Fraction(1, 1000), Fraction(49, 100)), **(region or {})}
    R, eta_max, B = _tail_region(reg)
    zero = Fraction(0)
    dims = {"b": R["b"], "eta": (zero, eta_max)}
    u0q = R["u0"][0]
    charts = (Chart("g", {**dims, "x": (zero, u0q)}, "a = b/eta, x = x"),
              Chart("beta", {**dims, "eps": (zero, B)}, "a = b/eta, c = b*eps, u = eps"),
              Chart("u0", {**dims, "eps": (zero, B)}, "a = b/eta, c = b*eps, u = u0"))
    X = bx.exact(R["X"][0])

    def g_eta(x: flint.arb, b: flint.arb, eta: flint.arb) -> flint.arb:
        return (1 - b * x) / ((1 - x) * (1 + eta * x)).sqrt()

    def q(chart: str, box: BoxT) -> flint.arb:
        Bl = _balls(box)
        b, eta = Bl["b"], Bl["eta"].nonnegative_part()
        u0 = bx.ball(R["u0"])
        if chart == "g":
            x = Bl["x"]
            return -(1 / (2 * (1 - x)) - b / (1 - b * x) - eta / (2 * (1 + eta * x)))
        eps = Bl["eps"].nonnegative_part()
        if chart == "beta":
            hb = tl.h_corner_eta(b, eta, -eps, arb(1), X)
            k = 1 - g_eta(eps, b, eta) / arb(2).sqrt()
            if not k > 0:
                return arb(0, "inf")
            return 1 - (bx.M(u0) + hb).exp() * k
        return (1 - g_eta(u0, b, eta) / (1 + eps / u0).sqrt()) / u0

    return Inequality("um_tail", f"g' > 0 on [0, u0], G'(|c/b|) > 0 and h'(u0) < 0 for every "
                      f"ab >= {R['ab_min'][0]} (a = infinity included), b in [{R['b'][0]}, "
                      f"{R['b'][1]}] and 0 < c/b <= {B} (the uniqueness of u_m, certify.um)",
                      "-g'/g, -G'(|c/b|), h'(u0)", R, charts, q, q)


BUILDERS: dict[str, Callable[[Mapping[str, Any] | None], Inequality]] = {
    "h_bound": _h_bound,
    "hprime_c_neg": _hprime_c_neg,
    "thm1_upper": _thm1_upper,
    "thm1_upper_corrected": _thm1_upper_corrected,
    "thm1_lower": _thm1_lower,
    "f_u0": _f_u0,
    "hprime_le_r": _hprime_le_r,
    "h1_bound": _h1_bound,
    "h2_bound": _h2_bound,
    "dzh_h_bound": _dzh_h_bound,
    "hprime_nonpos_sqrt": _hprime_nonpos_sqrt,
    "h_bound_tail": _h_bound_tail,
    "h2_bound_tail": _h2_bound_tail,
    "h1_bound_tail": _h1_bound_tail,
    "um_tail": _um_tail,
    "g_increasing": _g_increasing,
    "Gprime_at_beta": _Gprime_at_beta,
    "hprime_at_u0": _hprime_at_u0,
    "hprime_equiv_sqrt": _hprime_equiv_sqrt,
    "hprime_minus_approx": _hprime_minus_approx,
    "h1_step": _h1_step,
    "h2_majorant": _h2_majorant,
}


def _extensions() -> None:
    """Import the modules that add builders to :data:`BUILDERS` (:mod:`.flip`)."""
    from riemann_tre.certify import flip  # noqa: F401


def ids() -> list[str]:
    """The claim ids :func:`build` knows."""
    _extensions()
    return list(BUILDERS)


def build(claim_id: str, region: Mapping[str, Any] | None = None) -> Inequality:
    """The :class:`Inequality` of ``claim_id`` on ``region`` (defaults: the racket,
    :math:`u_0 = 1/2`).

    >>> ineq = build("h_bound")
    >>> [c.name for c in ineq.charts], ineq.region["a"]
    (['far', 'corner'], (Fraction(627, 50), Fraction(627, 50)))
    """
    _extensions()
    if claim_id not in BUILDERS:
        raise KeyError(f"unknown claim {claim_id!r}; known: {', '.join(BUILDERS)}")
    return BUILDERS[claim_id](region)

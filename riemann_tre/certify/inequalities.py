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

Both are re-run by the prover's re-evaluation (:mod:`.checker`, ``verify --fast``) from the
certificate alone; the independent checker (:mod:`riemann_tre.judge`) states them again. The
builders of this module are in ``BUILDERS`` by claim id; :func:`.registry.build` makes an
inequality from a claim id of any builder module and a region (exact rational intervals for
``a``, ``b`` and points for ``u0``, ...).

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

arb = flint.arb

Interval = tuple[Fraction, Fraction]
BoxT = Mapping[str, Interval]

__all__ = ["BUILDERS", "RACKET_REGION", "BoxT", "Chart", "Inequality", "Interval", "ab_dims",
           "balls", "parse_region", "physical"]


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


def balls(box: BoxT) -> dict[str, flint.arb]:
    return {k: bx.ball(v) for k, v in box.items()}


def physical(B: Mapping[str, flint.arb], region: Mapping[str, Interval]
              ) -> tuple[flint.arb, flint.arb, flint.arb]:
    """``a``, ``b`` (chart coordinates when the region gives them a width) and ``u0``."""
    u0 = bx.ball(region["u0"])
    return B["a"], B["b"], u0


def ab_dims(region: Mapping[str, Interval]) -> dict[str, Interval]:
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
      with :math:`u \le X`; enclosure :func:`.boxes.h_corner`, intersected with
      :func:`.boxes.h_corner_mono` where :math:`g \le 1` on :math:`[0, X]` (large
      :math:`\eta = b/a`, the bodies near :math:`a \to 0`).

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
    far = Chart("far", {**ab_dims(R), **cdim, "u": (X, R["u0"][0])}, f"{cmean}, u = u")
    corner = Chart("corner", {**ab_dims(R), **cdim, "rho": (Fraction(0), one)},
                   f"{cmean}, u = |c/b|/rho, u <= X")
    charts: tuple[Chart, ...] = (far, corner)
    beta_exact: Fraction | None = None
    if (use_c and c_iv[0] == c_iv[1] != 0 and R["b"][0] == R["b"][1]
            and "X" not in (region or {})):
        beta_exact = -c_iv[0] / R["b"][0]
        if not abs(beta_exact) < R["u0"][0]:
            raise ValueError(f"|c/b| = {abs(beta_exact)} >= u0: the domain is empty")
        R.pop("X")
        far = Chart("far", {**ab_dims(R), **cdim, "u": (abs(beta_exact), R["u0"][0])},
                    "c = c, u = u (from |c/b|)")
        charts = (far,)

    def bound(u0: flint.arb) -> flint.arb:
        return bx.exact(R["K"][0]) if "K" in R else bx.M(u0)

    def c_ball(B: Mapping[str, flint.arb], a: flint.arb, b: flint.arb, u0: flint.arb
               ) -> flint.arb:
        return B["c"] if use_c else bx.c_of_s(B["s"], a, b, u0)

    def q(chart: str, box: BoxT) -> flint.arb:
        B = balls(box)
        a, b, u0 = physical(B, R)
        c = c_ball(B, a, b, u0)
        if chart == "far" and beta_exact is not None:
            lo, hi = box["u"]
            hv = bx.h(a, b, c, B["u"], u_minus_beta=bx.ball((lo - beta_exact, hi - beta_exact)))
        elif chart == "far":
            hv = bx.h(a, b, c, B["u"])
        else:
            beta = -c / b
            hv = bx.h_corner(a, b, None, B["rho"], u0, bx.exact(X), beta=beta)
            # where g <= 1 on [0, X] (large eta = b/a, a -> 0) the monotone form is sharp
            clo, chi = box["c" if use_c else "s"]
            mono = bx.h_corner_mono(a, b, beta, B["rho"], X,
                                    sign=-1 if clo >= 0 else (1 if chi <= 0 else 0))
            if mono.is_finite():
                # two enclosures of the same values: disjoint would mean one is wrong
                hv = (mono.intersection(hv) if mono.overlaps(hv) else arb(0, "inf")) \
                    if hv.is_finite() else mono
        return abs(hv) - bound(u0)

    def phys(chart: str, pt: BoxT) -> dict[str, flint.arb]:
        B = balls(pt)
        a, b, u0 = physical(B, R)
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
        B = balls(pt)
        a, b, u0 = physical(B, R)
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
    chart = Chart("log", {**ab_dims(R), "s": (-one, -R["s_min"][0]), "tau": (Fraction(0), one)},
                  "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = |c/b|^(1 - tau) * u0^tau")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        a, b, u0 = physical(B, R)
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
    return Chart("c", {**ab_dims(R), "s": (-one, one)},
                 "c = s*b*exp(-2*pi*sqrt(ab) - M(u0))")


def _F_at(region: Mapping[str, Any] | None, cid: str, sign: int, statement: str, quantity: str
          ) -> Inequality:
    R = parse_region(region, RACKET_REGION)
    chart = _s_chart(R)
    two_pi = 2 * arb.pi()

    def q(chart_name: str, box: BoxT, upper: bool = True) -> flint.arb:
        B = balls(box)
        a, b, u0 = physical(B, R)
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
        B = balls(box)
        a, b, u0 = physical(B, R)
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
        B = balls(box)
        a, b, u0 = physical(B, R)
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
    return Chart("log", {**ab_dims(R), "s": (R["s_min"][0], one), "tau": (Fraction(0), one)},
                 f"c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = L^(1 - tau) * u0^tau, L = {start}")


def _log_physical(R: Mapping[str, Interval], sqrt_start: bool
                  ) -> Callable[[str, BoxT], dict[str, flint.arb]]:
    def phys(chart_name: str, pt: BoxT) -> dict[str, flint.arb]:
        B = balls(pt)
        a, b, u0 = physical(B, R)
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
        B = balls(box)
        a, b, u0 = physical(B, R)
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
        B = balls(box)
        a, b, u0 = physical(B, R)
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
    far = Chart("far", {**ab_dims(R), "s": (-one, one), "u": (X, R["u0"][0])},
                "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = u")
    corner = Chart("corner", {**ab_dims(R), "s": (-one, one), "rho": (Fraction(0), one)},
                   "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = |c/b|/rho, u <= X")

    def q(chart: str, box: BoxT) -> flint.arb:
        B = balls(box)
        a, b, u0 = physical(B, R)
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
    chart = Chart("u", {**ab_dims(R), "u": (Fraction(0), R["u0"][0])}, "u = u (any c)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        a, b, u0 = physical(B, R)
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
    chart = Chart("c", {**ab_dims(R), "c": (Fraction(0), R["c_max"][0])}, "c = c")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        lo, hi = box["c"]
        return abs(bx.dzh_h(B["a"], B["b"], lo, hi)) - 2 * arb(2).log()

    return Inequality("dzh_h_bound", "|h(c)| <= 2 ln 2 for 0 < c <= c_max, h(c) = sqrt(ab) "
                      "Delta phi(c) - 2 ln((sqrt b + sqrt(b + c))/sqrt c) (Sup. Sec. IV)",
                      "|h(c)| - 2 ln 2", R, (chart,), q, q)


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
}

r"""Krawczyk existence and uniqueness of the one-variable solutions of the paper, with certificates.

For a real function :math:`\Phi` on an interval :math:`X = [x_-, x_+]` of exact rationals, a
point :math:`m \in X`, any number :math:`y \ne 0` and an enclosure :math:`\Phi'(X)` of the
derivative over the whole interval, the **Krawczyk operator**

.. math::

    K(X) = m - y\,\Phi(m) + \big(1 - y\,\Phi'(X)\big)(X - m)

satisfies: :math:`K(X) \subset \operatorname{int} X` implies that :math:`\Phi` has exactly one
zero in :math:`X` (Krawczyk 1969; Moore, Kearfott and Cloud, *Introduction to Interval
Analysis*, SIAM 2009, Thm. 8.2). Every :math:`\Phi` below is moreover strictly monotone on its
whole domain (the reason is given with each problem), so that zero is the only one.

Problems (:data:`PROBLEMS`; :math:`\omega` is Eq. (3), :math:`F(u) = \int_u^1\omega` Eq. (5),
:math:`g(x) = (1-bx)/\sqrt{(1-x)(1+bx/a)}`, :math:`\beta = -c/b`):

``monster`` (variable :math:`u = \sin^2\epsilon`)
    The Monster flip, main text Eq. (7) / Sup. Eq. (monster), (monster2):
    :math:`\Phi(u) = \tilde F(u) - 2\pi = F(x_i) - F(u) - 2\pi`, :math:`x_i = 0` (c > 0) or
    :math:`\beta` (c < 0). :math:`\Phi'(u) = g(u)/(\sqrt{ab}\sqrt{u(u-\beta)}) > 0`.
``twist`` (variable :math:`u = \sin^2\epsilon_S`)
    Theorem 1: :math:`\Phi(u) = F(u) - 2\pi`, :math:`\Phi' = -g(u)/(\sqrt{ab}\sqrt{u(u-\beta)})
    < 0` (the interval-Newton version is :func:`~riemann_tre.certify.newton.newton_u_s`).
``dzhanibekov`` (variable :math:`c > 0`; parameter ``N``)
    The wing nut that turns ``N`` times about its intermediate axis before the flip
    (main text Eq. (6), Sup. Sec. IV): :math:`\Phi(c) = \Delta\phi(c) - 2\pi N`,
    :math:`\Delta\phi(c) = F_c(0) = \int_{-\pi/2}^{\pi/2}\frac{w(\psi)\,d\psi}{\sqrt{c +
    b\cos^2\psi}}`, :math:`w = (1 - b\cos^2\psi)/\sqrt{a + b\cos^2\psi}`. Then
    :math:`\Phi'(c) = -\frac12\int w\,(c + b\cos^2\psi)^{-3/2}d\psi \in -\tfrac12[w_-, w_+]
    \,J(c)` with :math:`w \in [w_-, w_+] = [(1-b)/\sqrt{a+b}, 1/\sqrt a]` (w decreases in
    :math:`\cos^2\psi`) and :math:`J(c) = \int_{-\pi/2}^{\pi/2}(c + b\cos^2\psi)^{-3/2}d\psi
    = 2E\big(\tfrac{b}{b+c}\big)/(c\sqrt{b+c})` (complete :math:`E(m)`, parameter
    convention), decreasing in :math:`c`: :math:`\Phi' < 0`.
``twist_a`` (variable :math:`a`; parameters ``b``, ``c > 0``, ``at`` = ``"0"`` or ``"beta"``)
    Fig. 8: :math:`\Phi(a) = F_a(u_\ast) - 2\pi` with :math:`u_\ast = 0` (the end of the curve
    :math:`\epsilon(a)`, where :math:`u_S = 0`) or :math:`u_\ast = |\beta|` (where
    :math:`\epsilon = \epsilon_0`). :math:`\partial\omega/\partial a = -\omega/(2(a + bx))`, so
    :math:`\Phi'(a) \in -F_a(u_\ast)\,[\frac{1}{2(a+b)}, \frac{1}{2a}] < 0`.

Parameters may be exact points or exact intervals (``"lo:hi"`` or ``(lo, hi)``): then
:math:`\Phi(m)` and :math:`\Phi'(X)` are enclosed over the whole parameter box, and
:math:`K(X) \subset \operatorname{int} X` proves, for **every** parameter of the box, exactly
one zero in :math:`X` (each point's Krawczyk image lies in the box's).

Certificates (format ``riemann_tre-krawczyk/1``) store the problem, its exact parameters, the
interval :math:`X`, :math:`y` (exact rational) and :math:`K(X)` rounded outward;
:func:`check` recomputes :math:`K(X)` from them (no search) and returns 0 when it stands, 3
when the recomputed :math:`K(X)` is not inside :math:`\operatorname{int} X` or not inside the
stored bounds, 2 when malformed. ``riemann-tre verify`` accepts them.

>>> sol = krawczyk("monster", {"a": "8.82", "b": "0.078", "c": "1/1000"})
>>> print(sol.ball.str(10, radius=False), sol.certificate().verify())
0.4608055013 0
>>> box = krawczyk("dzhanibekov", {"a": "2.91:2.93", "b": "0.097", "N": 1})  # a within 0.34 %
>>> print(box.ball.str(3), box.certificate().verify())  # c_1 for every a of the box
[0.040 +/- 6.58e-4] 0
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.core.errors import NoSolutionError, PrecisionError
from riemann_tre.core.precision import working_dps

arb = flint.arb
acb = flint.acb

FORMAT = "riemann_tre-krawczyk/1"
OK, LEAF_FAILS, MALFORMED = 0, 3, 2

__all__ = ["FORMAT", "PROBLEMS", "KrawczykSolution", "Problem", "check", "krawczyk",
           "krawczyk_operator"]


@dataclass(frozen=True)
class Problem:
    """:math:`\\Phi` and :math:`\\Phi'` as ball functions of the variable, for fixed exact
    parameters; ``guess`` is a float start for the Newton search (in ``log`` of the variable)."""

    name: str
    variable: str
    statement: str
    uniqueness: str
    phi: Callable[[flint.arb], flint.arb]
    dphi: Callable[[flint.arb], flint.arb]
    guess: Callable[[], float]
    lower: Fraction  # the variable's domain is (lower, upper)
    upper: Fraction | None


Interval = tuple[Fraction, Fraction]


def _iv(v: Any) -> Interval:
    """A parameter as an exact interval: a point, ``(lo, hi)`` or the text ``"lo:hi"``."""
    if isinstance(v, tuple | list):
        lo, hi = bx.frac(v[0]), bx.frac(v[1])
    elif isinstance(v, str) and ":" in v:
        lo, hi = (bx.frac(t) for t in v.split(":", 1))
    else:
        lo = hi = bx.frac(v)
    if lo > hi:
        raise ValueError(f"empty interval [{lo}, {hi}]")
    return lo, hi


def _params(raw: Mapping[str, Any]) -> dict[str, Interval]:
    return {k: _iv(v) for k, v in raw.items() if k != "at"}


def _mid(iv: Interval) -> Fraction:
    return (iv[0] + iv[1]) / 2


def _abc(P: Mapping[str, Interval]) -> tuple[flint.arb, flint.arb, flint.arb]:
    return bx.ball(P["a"]), bx.ball(P["b"]), bx.ball(P["c"])


def _beta_max(P: Mapping[str, Interval]) -> Fraction:
    """The largest :math:`\beta = -c/b` over the parameter box (:math:`b > 0`)."""
    c_lo = P["c"][0]
    return -c_lo / (P["b"][0] if c_lo < 0 else P["b"][1])


def _dF_du(a: flint.arb, b: flint.arb, c: flint.arb, U: flint.arb) -> flint.arb:
    r""":math:`\omega/du = g(u)/(\sqrt{ab}\sqrt{u(u - \beta)})` over the ball ``U``."""
    return bx.g(U, a, b) / ((a * b).sqrt() * (U * (U + c / b)).sqrt())


def _monster(raw: Mapping[str, Any]) -> Problem:
    P = _params(raw)
    a, b, c = _abc(P)
    if P["c"][0] <= 0 <= P["c"][1]:
        raise NoSolutionError("the Monster flip needs c != 0 on the whole parameter box (the "
                              "integral diverges on the separatrix c = 0)")
    rot = P["c"][0] > 0
    if rot:
        Fi = bx.F(a, b, c, arb(0))
    else:  # x_i = beta: F(beta) with u - beta = 0 exactly, for every c of the box
        Fi = bx.F(a, b, c, -c / b, u_minus_beta=arb(0))
    two_pi = 2 * arb.pi()

    def phi(U: flint.arb) -> flint.arb:
        return Fi - bx.F(a, b, c, U) - two_pi

    def guess() -> float:
        from riemann_tre.effects.monster import monster_flip
        from riemann_tre.geometry.params import Parameters

        sol = monster_flip(Parameters(*(_mid(P[k]) for k in "abc")), dps=20)
        return math.log(float(sol.u.value))

    return Problem("monster", "u", "tilde F(u) = F(x_i) - F(u) = 2 pi (main text Eq. (7), Sup. "
                   "Eq. (monster)/(monster2)), u = sin^2 eps",
                   "tilde F' = omega/du > 0 on (x_i, 1): tilde F is strictly increasing",
                   phi, lambda U: _dF_du(a, b, c, U), guess, max(Fraction(0), _beta_max(P)),
                   Fraction(1))


def _twist(raw: Mapping[str, Any]) -> Problem:
    P = _params(raw)
    a, b, c = _abc(P)
    two_pi = 2 * arb.pi()

    def guess() -> float:
        from riemann_tre.certify.newton import newton_u_s

        return math.log(float(newton_u_s(*(_mid(P[k]) for k in "abc")).ball.mid()))

    return Problem("twist", "u", "F(u) = 2 pi (Theorem 1), u = sin^2 eps_S",
                   "F' = -omega/du < 0 on (max(0, beta), 1): F is strictly decreasing",
                   lambda U: bx.F(a, b, c, U) - two_pi, lambda U: -_dF_du(a, b, c, U), guess,
                   max(Fraction(0), _beta_max(P)), Fraction(1))


def _J(b: flint.arb, c: flint.arb) -> flint.arb:
    r""":math:`J(c) = 2E(b/(b+c))/(c\sqrt{b+c})` at one point ``c`` (a ball)."""
    return 2 * acb(b / (b + c)).elliptic_e().real / (c * (b + c).sqrt())


def _dzhanibekov(raw: Mapping[str, Any]) -> Problem:
    P = _params(raw)
    a, b = bx.ball(P["a"]), bx.ball(P["b"])
    if P["N"][0] != P["N"][1] or P["N"][0].denominator != 1:
        raise ValueError("N must be one integer")
    N = int(P["N"][0])
    target = 2 * arb.pi() * N
    w = ((1 - b) / (a + b).sqrt()).union(1 / a.sqrt())

    def phi(C: flint.arb) -> flint.arb:
        return bx.F(a, b, C, arb(0)) - target

    def dphi(C: flint.arb) -> flint.arb:
        lo, hi = arb(C.lower()), arb(C.upper())
        if not lo > 0:
            return arb(0, "inf")
        return -w * _J(b, hi).union(_J(b, lo)) / 2

    def guess() -> float:  # F_c(0) ~ ln(16 b/c)/sqrt(ab) as c -> 0 (the pole): a start only
        A, B = float(_mid(P["a"])), float(_mid(P["b"]))
        return math.log(16 * B) - 2 * math.pi * N * math.sqrt(A * B)

    return Problem("dzhanibekov", "c", f"Delta phi(c) = F_c(0) = 2 pi N, N = {N} (turns about "
                   "the intermediate axis before the flip; main text Eq. (6))",
                   "d Delta phi/dc = -(1/2) int w (c + b cos^2)^(-3/2) dpsi < 0: Delta phi is "
                   "strictly decreasing in c > 0", phi, dphi, guess, Fraction(0), None)


def _twist_a(raw: Mapping[str, Any]) -> Problem:
    P = _params(raw)
    at = str(raw.get("at", "0"))
    if at not in ("0", "beta"):
        raise ValueError("at must be '0' or 'beta'")
    b, c = bx.ball(P["b"]), bx.ball(P["c"])
    if not P["c"][0] > 0:
        raise ValueError("twist_a is stated for c > 0 (Fig. 8)")
    U = arb(0) if at == "0" else c / b
    umb = None if at == "0" else 2 * c / b
    two_pi = 2 * arb.pi()

    def phi(A: flint.arb) -> flint.arb:
        return bx.F(A, b, c, U, u_minus_beta=umb) - two_pi

    def dphi(A: flint.arb) -> flint.arb:
        lo, hi = arb(A.lower()), arb(A.upper())
        if not lo > 0:
            return arb(0, "inf")
        fac = (1 / (2 * (hi + b))).union(1 / (2 * lo))
        return -bx.F(A, b, c, U, u_minus_beta=umb) * fac

    def guess() -> float:  # F(0) ~ (ln(4b/c) + 1.2)/sqrt(ab)
        B, C = float(_mid(P["b"])), float(_mid(P["c"]))
        return math.log(((math.log(4 * B / C) + 1.2) / (2 * math.pi)) ** 2 / B)

    where = "end of the curve eps(a), u_S = 0" if at == "0" else "point eps = eps0"
    return Problem("twist_a", "a", f"F_a({'0' if at == '0' else '|c/b|'}) = 2 pi for b = "
                   f"{_txt(P['b'])}, c = {_txt(P['c'])} (Fig. 8: the {where})",
                   "dF/da = -int omega/(2(a + bx)) < 0: F is strictly decreasing in a",
                   phi, dphi, guess, Fraction(0), None)


def _txt(iv: Interval) -> str:
    return str(iv[0]) if iv[0] == iv[1] else f"[{iv[0]}, {iv[1]}]"


#: The problems :func:`krawczyk` solves, by name: each maps its parameters to a :class:`Problem`.
PROBLEMS: dict[str, Callable[[Mapping[str, Any]], Problem]] = {
    "monster": _monster, "twist": _twist, "dzhanibekov": _dzhanibekov, "twist_a": _twist_a}


def krawczyk_operator(pb: Problem, X: tuple[Fraction, Fraction], y: Fraction) -> flint.arb:
    """:math:`K(X) = m - y\\Phi(m) + (1 - y\\Phi'(X))(X - m)`, ``m`` the exact midpoint."""
    lo, hi = X
    m = (lo + hi) / 2
    M, Y = bx.exact(m), bx.exact(y)
    Xb = bx.ball(X)
    return M - Y * pb.phi(M) + (1 - Y * pb.dphi(Xb)) * (Xb - M)


def _round(x: float) -> Fraction:
    """A short exact rational near ``x`` (12 significant digits)."""
    return Fraction(f"{x:.12e}")


@dataclass
class KrawczykSolution:
    """The unique zero of a problem: ``lo < x < hi`` (the Krawczyk image), ``ball`` = K(X)."""

    problem: str
    params: dict[str, Any]
    box: tuple[Fraction, Fraction]
    y: Fraction
    ball: flint.arb
    dps: int
    statement: str
    uniqueness: str

    @property
    def lo(self) -> Fraction:
        return bx.to_fraction(self.ball.lower())

    @property
    def hi(self) -> Fraction:
        return bx.to_fraction(self.ball.upper())

    def certificate(self) -> Any:
        from riemann_tre.certify.certificate import (
            Certificate,
            dec_down,
            dec_up,
            fraction_str,
            versions,
        )

        data = {"format": FORMAT, "problem": self.problem,
                "params": {k: (v if k == "at" else ":".join(fraction_str(q) for q in _iv(v))
                               if _iv(v)[0] != _iv(v)[1] else fraction_str(_iv(v)[0]))
                           for k, v in self.params.items()},
                "statement": self.statement, "uniqueness": self.uniqueness,
                "test": "K(X) = m - y Phi(m) + (1 - y Phi'(X))(X - m) lies in the interior of X "
                        "(Krawczyk): exactly one zero in X; unique on the domain by "
                        "monotonicity",
                "box": [fraction_str(self.box[0]), fraction_str(self.box[1])],
                "y": fraction_str(self.y), "K": [dec_down(self.ball), dec_up(self.ball)],
                "dps": self.dps, "verdict": "proved", "versions": versions()}
        # bound to the independent checker's statement of the problem on its params
        from riemann_tre.judge.krawczyk import statement_of

        data["prover_statement"], data["statement"] = self.statement, statement_of(data)
        return Certificate(data)


def krawczyk(problem: str, params: Mapping[str, Any], *, dps: int = 30, rel: str = "1e-10",
             guess: float | None = None) -> KrawczykSolution:
    r"""Existence and uniqueness of the zero of ``problem`` (:data:`PROBLEMS`) by Krawczyk.

    A Newton iteration in :math:`t = \ln x` on exact points gives :math:`\tilde x`; then
    :math:`X = \tilde x[1 - \delta, 1 + \delta]`, :math:`y = 1/\Phi'(\tilde x)` and
    :math:`K(X) \subset \operatorname{int} X` is checked in Arb (:math:`\delta` = ``rel``,
    widened by factors of 4 while below 1/2 if needed).

    Raises
    ------
    PrecisionError
        When :math:`K(X) \subset \operatorname{int} X` cannot be shown.

    Examples
    --------
    >>> s = krawczyk("dzhanibekov", {"a": "2.92", "b": "0.097", "N": 1})
    >>> print(s.ball.str(6, radius=False), s.certificate().verify())
    0.0400627 0
    """
    if problem not in PROBLEMS:
        raise KeyError(f"unknown problem {problem!r}; known: {', '.join(PROBLEMS)}")
    with working_dps(dps):
        pb = PROBLEMS[problem](params)
        t = pb.guess() if guess is None else guess
        for _ in range(60):
            x = _round(math.exp(t))
            X = bx.exact(x)
            f, d = pb.phi(X), pb.dphi(X)
            if not (f.is_finite() and d.is_finite()):
                raise PrecisionError(f"{problem}: Phi not finite at {float(x)}")
            step = float((f / (d * X)).mid())
            t -= max(-2.0, min(2.0, step))
            if abs(step) < 1e-14:
                break
        x = _round(math.exp(t))
        y = _round(1 / float(pb.dphi(bx.exact(x)).mid()))
        delta = Fraction(rel)
        while delta < Fraction(1, 2):
            box = (x * (1 - delta), x * (1 + delta))
            if box[0] > pb.lower and (pb.upper is None or box[1] < pb.upper):
                K = krawczyk_operator(pb, box, y)
                if K.lower() > bx.exact(box[0]) and K.upper() < bx.exact(box[1]):
                    return KrawczykSolution(problem, dict(params), box, y, K, dps,
                                            pb.statement, pb.uniqueness)
            delta *= 4
    raise PrecisionError(f"{problem}: the Krawczyk operator does not map X into its interior")


def check(data: Mapping[str, Any]) -> tuple[int, list[str]]:
    """Re-check a Krawczyk certificate: ``(code, messages)``, code 0 / 3 / 2 (module doc)."""
    try:
        if data.get("format") != FORMAT:
            return MALFORMED, [f"unknown format {data.get('format')!r}"]
        params = dict(data["params"])
        dps = int(data["dps"])
        with working_dps(dps):  # the problem's constants at the certificate's precision
            pb = PROBLEMS[data["problem"]](params)
        box = (Fraction(data["box"][0]), Fraction(data["box"][1]))
        y = Fraction(data["y"])
        k_lo, k_hi = Fraction(data["K"][0]), Fraction(data["K"][1])
    except (KeyError, TypeError, ValueError, ZeroDivisionError, IndexError) as exc:
        return MALFORMED, [f"unreadable certificate: {exc!r}"]
    if not (box[0] < box[1] and box[0] >= pb.lower
            and (pb.upper is None or box[1] <= pb.upper)):
        return MALFORMED, [f"the interval {data['box']} is empty or outside the domain"]
    with working_dps(dps):
        K = krawczyk_operator(pb, box, y)
        if not (K.is_finite() and K.lower() > bx.exact(box[0])
                and K.upper() < bx.exact(box[1])):
            return LEAF_FAILS, [f"K(X) = {K} is not inside the interior of X = {data['box']}"]
        if not (bx.to_fraction(K.lower()) >= k_lo and bx.to_fraction(K.upper()) <= k_hi):
            return LEAF_FAILS, [f"K(X) = {K} is not inside the stored [{k_lo}, {k_hi}]"]
    return OK, [f"K(X) inside int X: exactly one zero of {pb.statement} in {data['box']}; "
                f"{pb.uniqueness}"]


def check_json(text: str) -> tuple[int, list[str]]:
    """:func:`check` on JSON text (2 when it is not a JSON object)."""
    try:
        data = json.loads(text)
    except ValueError as exc:
        return MALFORMED, [f"not JSON: {exc}"]
    return check(data) if isinstance(data, dict) else (MALFORMED, ["not a JSON object"])

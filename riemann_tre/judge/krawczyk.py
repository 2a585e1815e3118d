r"""The checker's judgement of Krawczyk certificates (format ``riemann_tre-krawczyk/1``).

On :math:`X = [x_-, x_+]` (exact), m its midpoint, any y and a ball :math:`\Phi'(X)` of every
derivative on X: :math:`K(X) = m - y\Phi(m) + (1 - y\Phi'(X))(X - m) \subset
\operatorname{int} X` implies exactly one zero of :math:`\Phi` in X, and it lies in K(X)
(Moore, Kearfott and Cloud, *Introduction to Interval Analysis*, SIAM 2009, Thm. 8.2); with
parameter balls, for every parameter. :math:`\Phi, \Phi'` are written from the definitions
(:mod:`.omega`, :math:`\beta = -c/b`, :math:`\eta = b/a`); the certificate gives only the box,
y and the params (its K is compared). Uniqueness on the whole domain (hand proofs; the checker
checks a > 0, 0 < b < 1 and the sign of c on the parameter box):

* ``monster``: :math:`\Phi(u) = \tilde F(u) - 2\pi = (S(x_i) - S(u))/\sqrt{ab} - 2\pi` (Eq. (7),
  Sup. Sec. V), :math:`\Phi' = G(u)/(\sqrt{ab}\sqrt{u(u-\beta)}) > 0` (:math:`1 - bu > 0`).
* ``twist``: :math:`\Phi(u) = F(u) - 2\pi = S(u)/\sqrt{ab} - 2\pi` (Theorem 1), :math:`\Phi' =
  -G(u)/(\sqrt{ab}\sqrt{u(u-\beta)}) < 0`.
* ``dzhanibekov``: :math:`\Phi(c) = F_c(0) - 2\pi N = S(0)/\sqrt{ab} - 2\pi N` (Eq. (6), Sup.
  Sec. IV). Differentiating :math:`(x + c/b)^{-1/2}` under the integral (dominated for
  :math:`c \ge c_- > 0`), :math:`x = \sin^2(\pi t/2)`: :math:`\Phi'(c) = -\frac{\pi}{2b\sqrt{ab}}
  \int_0^1 \frac{(1-bx)\,dt}{\sqrt{1+\eta x}\,(x + c/b)^{3/2}}` (Arb, over the ball X). The
  integrand of :math:`F_c(0)` decreases strictly in c.
* ``twist_a``: :math:`\Phi(a) = F_a(u_*) - 2\pi`, :math:`u_* = 0` or c/b (Fig. 8, c > 0);
  :math:`\partial_a\omega = -\omega/(2(a+bx))`, :math:`\omega > 0`: :math:`\Phi'(a) \in
  -F_a(u_*)\,\{1/(2(a+bx))\}` (mean value), strictly decreasing (L5 of
  :mod:`riemann_tre.judge.claims_flip`).
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.judge import omega as om
from riemann_tre.judge.claims_h import where
from riemann_tre.judge.verify import FAILS, MALFORMED, OK, Verdict, precision

arb = flint.arb
PREC = 128
FORMAT = "riemann_tre-krawczyk/1"
KEYS = {"monster": ("a", "b", "c"), "twist": ("a", "b", "c"), "dzhanibekov": ("a", "b", "N"),
        "twist_a": ("b", "c", "at")}
Iv = tuple[Fraction, Fraction]
Fn = Callable[[Fraction, Fraction], flint.arb]

__all__ = ["check_krawczyk", "problem_of", "statement_of"]


def _frac(x: Any) -> Fraction:
    if not isinstance(x, str | int) or isinstance(x, bool):
        raise ValueError(f"an exact rational as a string was expected, got {x!r}")
    return Fraction(x)


def _iv(v: Any) -> Iv:
    lo, hi = (_frac(t) for t in v.split(":", 1)) if isinstance(v, str) and ":" in v else (
        _frac(v), _frac(v))
    if lo > hi:
        raise ValueError(f"empty interval {v!r}")
    return lo, hi


def problem_of(problem: str, raw: dict[str, Any]) -> tuple[str, str, Fraction, Fraction | None,
                                                           Fn, Fn]:
    r"""``(statement, uniqueness, lower, upper, phi, dphi)``: the domain is
    ``(lower, upper)``; ``phi(m, m)`` is :math:`\Phi(m)`, ``dphi(lo, hi)`` a ball containing
    :math:`\Phi'` on ``[lo, hi]`` (``ValueError`` for an unknown or ill-posed problem)."""
    if problem not in KEYS or set(raw) != set(KEYS[problem]):
        raise ValueError(f"unknown problem or parameters: {problem!r}, {sorted(raw)}")
    at = raw.get("at")
    P = {k: _iv(v) for k, v in raw.items() if k != "at"}
    if not 0 < P["b"][0] <= P["b"][1] < 1 or ("a" in P and not P["a"][0] > 0):
        raise ValueError("need a > 0 and 0 < b < 1 on the parameter box")
    B = {k: om.hull(*iv) for k, iv in P.items()}
    b, pi, two_pi, txt = B["b"], arb.pi(), 2 * arb.pi(), where(P, ("a", "b", "c", "N"))
    if problem == "twist_a":
        c = B["c"]
        if at not in ("0", "beta") or not P["c"][0] > 0 or (at == "beta"
                                                               and not P["c"][1] < P["b"][0]):
            raise ValueError("twist_a needs at = '0' or 'beta', c > 0 (and c < b at 'beta')")

        def F(A: flint.arb) -> flint.arb:
            u = arb(0) if at == "0" else c / b
            lower = "zero" if at == "0" else "u"
            return om.S(u, b, b / A, -c / b, lower=lower, u_minus_beta=2 * c / b) / (A * b).sqrt()

        def dphi_a(lo: Fraction, hi: Fraction) -> flint.arb:
            A = om.hull(lo, hi)
            return -F(A) / (2 * (A + b * arb(0).union(arb(1))))

        return (f"F_a({'0' if at == '0' else 'c/b'}) = 2 pi, F = int_u^1 omega (Eq. (5); Fig. 8, "
                f"Sup. Sec. VI), has exactly one solution a > 0 for every {txt}",
                "dF_a/da = -int omega/(2(a + bx)) < 0: F_a strictly decreases in a > 0",
                Fraction(0), None, lambda m, _: F(om.exact(m)) - two_pi, dphi_a)
    a = B["a"]
    eta, sab = b / a, (a * b).sqrt()
    if problem == "dzhanibekov":
        if P["N"][0] != P["N"][1] or P["N"][0].denominator != 1 or P["N"][0] < 1:
            raise ValueError("N must be one integer >= 1")
        N = int(P["N"][0])

        def dphi_c(lo: Fraction, hi: Fraction) -> flint.arb:
            d = om.hull(lo, hi) / b

            def f(t: flint.acb, an: bool) -> flint.acb:
                s = (pi * t / 2).sin()
                x = s * s
                return (1 - b * x) / ((1 + eta * x).sqrt(analytic=an)
                                      * (x + d) * (x + d).sqrt(analytic=an))
            return -pi * om.integral01(f) / (2 * b * sab)

        return (f"Delta phi(c) = F_c(0) = int_0^1 omega = 2 pi N (main text Eq. (6); Sup. Sec. "
                f"IV) has exactly one solution c > 0 for every {txt}",
                "the integrand of Delta phi decreases strictly in c: Delta phi strictly "
                "decreases in c > 0",
                Fraction(0), None,
                lambda m, _: om.S(arb(0), b, eta, -om.exact(m) / b, lower="zero") / sab
                - two_pi * N, dphi_c)
    c = B["c"]
    beta = -c / b
    c_lo, c_hi = P["c"]
    beta_max = -c_lo / (P["b"][0] if c_lo < 0 else P["b"][1])
    if problem == "monster":
        if c_lo <= 0 <= c_hi or not beta_max < 1:
            raise ValueError("the Monster flip needs c != 0 and c > -b on the parameter box")
        Si = (om.S(arb(0), b, eta, beta, lower="zero") if c_lo > 0
              else om.S(beta, b, eta, beta, lower="beta"))
    elif not beta_max < 1:
        raise ValueError("need c > -b on the parameter box")
    sign = 1 if problem == "monster" else -1

    def phi_u(m: Fraction, _: Fraction) -> flint.arb:
        Su = om.S(om.exact(m), b, eta, beta, u_minus_beta=om.exact(m) - beta)
        return (Si - Su if sign > 0 else Su) / sab - two_pi

    def dphi_u(lo: Fraction, hi: Fraction) -> flint.arb:
        X = om.hull(lo, hi)
        return sign * om.G(X, b, eta) / (sab * (X * (X - beta)).sqrt())

    if sign > 0:
        head = ("tilde F(u) = int_{x_i}^u omega = 2 pi, x_i = 0 (c > 0) or |c/b| (c < 0), u = "
                "sin^2 eps (main text Eq. (7); Sup. Sec. V, Eqs. (monster), (monster2)), has "
                "exactly one solution u in (x_i, 1)")
        uniq = "tilde F' = omega/du > 0: tilde F strictly increases on (x_i, 1)"
    else:
        head = ("F(u) = int_u^1 omega = 2 pi, u = sin^2 eps_S (Theorem 1, Eq. (5)), has "
                "exactly one solution u in (max(0, beta), 1)")
        uniq = "F' = -omega/du < 0: F strictly decreases on (max(0, beta), 1)"
    return (f"{head} for every {txt}", uniq, max(Fraction(0), beta_max), Fraction(1), phi_u,
            dphi_u)


def statement_of(data: dict[str, Any]) -> str:
    """The checker's statement of a Krawczyk certificate (from its problem and params)."""
    return problem_of(str(data["problem"]), dict(data["params"]))[0]


def check_krawczyk(data: Any) -> Verdict:
    """Judge a Krawczyk certificate: recompute :math:`K(X)` and test
    :math:`K(X) \\subset \\operatorname{int} X` (0 stands, 3 fails, 2 refused)."""
    v = Verdict(MALFORMED)
    try:
        if data.get("format") != FORMAT:
            v.lines.append(f"unknown format {data.get('format')!r}")
            return v
        v.claim, v.verdict = str(data["problem"]), str(data["verdict"])
        raw = dict(data["params"])
        v.region = {k: [str(val)] * 2 if k == "at" else [str(x) for x in _iv(val)]
                    for k, val in raw.items()}
        lo, hi = _frac(data["box"][0]), _frac(data["box"][1])
        y = _frac(data["y"])
        k_lo, k_hi = Fraction(str(data["K"][0])), Fraction(str(data["K"][1]))
        with precision(PREC):
            v.statement, uniq, dom_lo, dom_hi, phi, dphi = problem_of(v.claim, raw)
    except (KeyError, TypeError, ValueError, AttributeError, ZeroDivisionError,
            IndexError) as exc:
        v.lines.append(f"unreadable certificate or ill-posed problem: {exc!r}")
        return v
    if data.get("statement") != v.statement:
        v.lines.append(f"the certificate's statement is not the checker's: "
                       f"{data.get('statement')!r}")
        return v
    if v.verdict != "proved":
        v.lines.append(f"verdict {v.verdict!r}: a Krawczyk certificate only proves")
        return v
    if not (dom_lo < lo < hi and (dom_hi is None or hi < dom_hi)):
        v.lines.append(f"X = [{lo}, {hi}] is empty or not inside the domain ({dom_lo}, "
                       f"{dom_hi if dom_hi is not None else 'infinity'})")
        return v
    with precision(PREC):
        m = (lo + hi) / 2
        M, X = om.exact(m), om.hull(lo, hi)
        K = M - om.exact(y) * phi(m, m) + (1 - om.exact(y) * dphi(lo, hi)) * (X - M)
        stands = K.is_finite() and K.lower() > om.exact(lo) and K.upper() < om.exact(hi)
        root = ", ".join(e.str(20, radius=False) for e in (K.lower(), K.upper()))
    if not stands:
        v.code = FAILS
        v.lines.append(f"K(X) = {K.str(12)} is not inside the interior of X = [{lo}, {hi}]")
        return v
    if not (om.exact(k_lo) <= K.upper() and K.lower() <= om.exact(k_hi)):
        v.code = FAILS
        v.lines.append(f"the stored K = [{k_lo}, {k_hi}] misses the checker's K(X), which "
                       "holds the zero")
        return v
    v.code = OK
    v.lines += [f"K(X) lies in the interior of X = [{float(lo):.17g}, {float(hi):.17g}]: "
                f"exactly one zero in X, in [{root}] (the checker's K(X), 20 digits); "
                f"the stored K [{data['K'][0]}, {data['K'][1]}] meets it", f"unique on the "
                f"whole domain: {uniq}"]
    return v

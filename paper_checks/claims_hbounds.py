"""Sup. Sec. III: the bounds on h1, h2 and h = h1 + h2 (Eq. 5), and the steps of their proof.

"For ab large enough" is turned into a number with ``hfunction.scan.threshold_ab``: on the ladder
``AB`` for each b in ``BS``, with c inside Theorem 1's hypothesis (both signs, factor 1/10) and
c = 0, the smallest ab from which the bound holds at every larger ladder point.
"""

from __future__ import annotations

from fractions import Fraction

import mpmath

from riemann_tre import Parameters
from riemann_tre.claims import Verdict
from riemann_tre.core.precision import working_dps
from riemann_tre.hfunction.bounds import h2_majorant_check
from riemann_tre.hfunction.h import h1, kernel_integral
from riemann_tre.hfunction.scan import threshold_ab

from . import REGISTRY
from ._util import s
from .formulas import theorem_c

claim = REGISTRY.claim
U0 = Fraction(1, 2)
AB = ("0.001", "0.003", "0.01", "0.03", "0.1", "0.3", "1", "3", "10", "100")
BS = ("0.06", "0.5", "0.9")


def _families(b: str) -> list[tuple[str, object]]:
    return [("c = -c_h/10", theorem_c(b, U0, Fraction(1, 10), -1)),
            ("c = +c_h/10", theorem_c(b, U0, Fraction(1, 10), 1)),
            ("c = 0", lambda ab: 0)]


def _threshold_claim(which: str, bs: tuple[str, ...], ab: tuple[str, ...], grid: int) -> Verdict:
    rows, thresholds, worst = [], [], None
    for b in bs:
        for label, fam in _families(b):
            # keep the ladder points where the family is a trajectory (c < a = ab/b)
            ladder = [x for x in ab if Fraction(fam(x)) < Fraction(x) / Fraction(b)]  # type: ignore
            t = threshold_ab(b, fam, U0, which, ladder, dps=15, grid=grid)  # type: ignore
            thresholds.append(t.threshold)
            top = t.rows[-1]
            rows.append(f"b={b}, {label}: holds from ab = {t.threshold} (sup at ab={top.ab}: "
                        f"{s(top.sup, 6)} vs {s(top.bound, 6)})")
            fails = [r for r in t.rows if not r.holds]
            if fails:
                f = fails[-1]
                worst = f"b={b}, {label}, ab={f.ab}: sup = {s(f.sup, 6)} > {s(f.bound, 6)}"
    ok = all(th is not None for th in thresholds)
    return Verdict("evidence" if ok else "fails",
                   computed="; ".join(rows),
                   tolerance="sup located by grid + Brent at 15 digits, compared with the bound",
                   details=f"ab ladder {AB[:len(ab)] if ab == AB else ab}, u0 = 1/2. The bound "
                           f"holds 'for ab large enough' when a threshold exists on the ladder. "
                           f"Largest violation below the threshold: {worst or 'none'}.",
                   evidence={"thresholds": thresholds})


@claim("sup3.h_bound_M", "Sup. Sec. III and main text, Eq. (5)",
       "|h(u)| <= M(u0) = 2 ln(1 + sqrt 2)/sqrt(1 - u0) + 2 ln 2 on (|beta|, u0), for ab large "
       "enough (u0 = 1/2: m = 3.879).")
def h_bound(dps: int) -> Verdict:
    return _threshold_claim("h", BS, AB, 17)


@claim("sup3.h2_bound", "Sup. Sec. III",
       "|h2(u)| <= 2 ln 2 on (|beta|, u0), valid for ab large enough.")
def h2_bound(dps: int) -> Verdict:
    return _threshold_claim("h2", ("0.5",), ("0.01", "0.03", "0.1", "1", "10"), 9)


@claim("sup3.h1_bound", "Sup. Sec. III",
       "|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0) on (|beta|, u0).")
def h1_bound(dps: int) -> Verdict:
    return _threshold_claim("h1", ("0.06",), ("0.1", "1", "10"), 9)


@claim("sup3.h1_proof_step", "Sup. Sec. III, bound of h1",
       "Since (1 - bx)/sqrt((1-x)(1 + xa/b)) <= 1/sqrt(1 - u0) for x in ]0, u0], "
       "|h1(u)| <= (1/sqrt(1-u0)) int_u^1 |1/sqrt(x(x-beta)) - 1/x| dx.")
def h1_step(dps: int) -> Verdict:
    rows, ok = [], True
    for c in ("-0.001", "0.001", "-1e-8"):
        p = Parameters("12.54", "0.06", c)
        with working_dps(30, guard=0):
            lo = abs(p.beta)
        for frac in ("1.0000001", "2", "100"):
            with working_dps(30, guard=0):
                u = mpmath.nstr(lo * mpmath.mpf(frac), 25)
            if Fraction(u) >= U0:
                continue
            left = abs(h1(p, u, dps=15).value)
            right = abs(kernel_integral(p, u, dps=15).value) / mpmath.sqrt(1 - mpmath.mpf(1) / 2)
            ok &= bool(left <= right)
            rows.append(f"c={c}, u={s(u, 4)}: |h1| = {s(left, 6)} <= {s(right, 6)}")
    with working_dps(20, guard=0):
        # the majorant used is only valid for x <= u0: the integrand factor is unbounded at 1
        g = lambda x: (1 - mpmath.mpf("0.06") * x) / mpmath.sqrt(  # noqa: E731
            (1 - x) * (1 + x * mpmath.mpf("0.06") / mpmath.mpf("12.54")))
        g_near_1 = g(mpmath.mpf("0.9999"))
    return Verdict("evidence" if ok else "fails", computed="; ".join(rows),
                   tolerance="the inequality at 15 digits on the sampled u",
                   details=f"The inequality holds on the samples, but the argument does not "
                           f"prove it: the majorant 1/sqrt(1-u0) = {s(1 / mpmath.sqrt(0.5), 5)} "
                           f"is used on all of [u, 1], where the factor reaches "
                           f"{s(g_near_1, 5)} at x = 0.9999 (it is unbounded at x = 1). "
                           "Also '1 + xa/b' should read '1 + xb/a' (x - alpha = (a/b)(1 + bx/a)).",
                   corrected="A proven replacement is hfunction.bound_h1_corrected.")


@claim("sup3.h2_majorant", "Sup. Sec. III, bound of h2",
       "|1 - bx - sqrt((1-x)(1-x/alpha))|/sqrt((1-x)(1-x/alpha)) <= (1 - sqrt(1-x))/sqrt(1-x), "
       "valid for ab large enough.")
def h2_majorant(dps: int) -> Verdict:
    rows, consistent = [], True
    for b in ("0.06", "0.5", "0.9", "0.99"):
        bb = Fraction(b)
        a_min = bb / (2 * (1 - bb))  # the exact threshold in a (slope at x = 0)
        for a in (a_min * Fraction(9, 10), a_min * Fraction(11, 10), Fraction(10)):
            ok, x, phi = h2_majorant_check(Parameters(a, b, 0))
            consistent &= ok == (a >= a_min)
            rows.append(f"b={b}, a={float(a):.4g} (ab={float(a * bb):.4g}): {ok}")
    return Verdict("evidence" if consistent else "fails", computed="; ".join(rows),
                   tolerance="pointwise on a 20000-point grid in double precision",
                   details="The majorant holds exactly when a >= b/(2(1-b)), i.e. "
                           "ab >= b^2/(2(1-b)): for each fixed b this is 'ab large enough', but "
                           "the threshold is not uniform in b (it diverges as b -> 1; b = 0.99, "
                           "a = 10 fails at ab = 9.9).",
                   corrected="valid for a >= b/(2(1 - b)).")

"""Sup. Sec. III: the bounds on h1, h2 and h = h1 + h2 (Eq. 5), and the steps of their proof.

Each statement is judged by proof (:mod:`riemann_tre.certify`; the verdicts are built in
``claims_certified``): "for ab large enough" is a certified ladder of ab for b = 0.06 and
b = 1/2 plus the tail ab >= 1000 (a = infinity included) proved as one box in eta = b/a.
"""

from __future__ import annotations

from riemann_tre.claims import Verdict

from . import REGISTRY

claim = REGISTRY.claim


@claim("sup3.h_bound_M", "Sup. Sec. III and main text, Eq. (5)",
       "|h(u)| <= M(u0) = 2 ln(1 + sqrt 2)/sqrt(1 - u0) + 2 ln 2 on (|beta|, u0), for ab large "
       "enough (u0 = 1/2: m = 3.879).")
def h_bound(dps: int) -> Verdict:
    from .claims_certified import verdict_h_bound

    return verdict_h_bound()


@claim("sup3.h2_bound", "Sup. Sec. III",
       "|h2(u)| <= 2 ln 2 on (|beta|, u0), valid for ab large enough.")
def h2_bound(dps: int) -> Verdict:
    from .claims_certified import verdict_h2_bound

    return verdict_h2_bound()


@claim("sup3.h1_bound", "Sup. Sec. III",
       "|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0) on (|beta|, u0).")
def h1_bound(dps: int) -> Verdict:
    from .claims_certified import verdict_h1_bound

    return verdict_h1_bound()


@claim("sup3.h1_proof_step", "Sup. Sec. III, bound of h1",
       "Since (1 - bx)/sqrt((1-x)(1 + xa/b)) <= 1/sqrt(1 - u0) for x in ]0, u0], "
       "|h1(u)| <= (1/sqrt(1-u0)) int_u^1 |1/sqrt(x(x-beta)) - 1/x| dx.")
def h1_step(dps: int) -> Verdict:
    from .claims_certified import verdict_h1_step

    return verdict_h1_step()


@claim("sup3.h2_majorant", "Sup. Sec. III, bound of h2",
       "|1 - bx - sqrt((1-x)(1-x/alpha))|/sqrt((1-x)(1-x/alpha)) <= (1 - sqrt(1-x))/sqrt(1-x), "
       "valid for ab large enough.")
def h2_majorant(dps: int) -> Verdict:
    from .claims_certified import verdict_h2_majorant

    return verdict_h2_majorant()

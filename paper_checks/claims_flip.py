"""The Dzhanibekov effect: main text Eq. (6) (label eqdzh), Sup. Sec. IV and VI."""

from __future__ import annotations

import flint
import mpmath
import sympy as sp

from riemann_tre import Parameters
from riemann_tre.claims import Verdict, VerdictKind
from riemann_tre.core.precision import working_dps
from riemann_tre.effects.dzhanibekov import flip_precession, log_constant

from . import REGISTRY, printed
from . import symbolic as sym
from ._util import arb_of, ball, brief, est, jball, jnum, res
from .formulas import flip_approximation

claim = REGISTRY.claim
WING = (printed.FIG_DZH["a"], printed.FIG_DZH["b"])
C_LADDER = ("1e-1", "1e-2", "1e-4", "1e-6", "1e-8", "1e-12", "1e-16")


def _g(a: mpmath.mpf, b: mpmath.mpf, c: mpmath.mpf) -> mpmath.mpf:
    return 2 * mpmath.log((mpmath.sqrt(b) + mpmath.sqrt(b + c)) / mpmath.sqrt(c))


@claim("sup4.g_closed_form", "Sup. Sec. IV",
       "g(c) = int_0^1 dx/sqrt(x(x - beta)) = 2 ln((sqrt b + sqrt(b + c))/sqrt c).")
def g_closed(dps: int) -> Verdict:
    return brief(sym.check_dzhanibekov_g())


@claim("eq6.dzhanibekov_form", "Main text, Eq. (6); Sup. Sec. IV",
       "Delta phi = (1/sqrt(ab)) [h_{a,b}(c) - ln c] with h_{a,b} bounded as c -> 0.")
def form(dps: int) -> Verdict:
    rows, hs = [], []
    L = log_constant(*WING, dps=dps)
    for c in C_LADDER:
        p = Parameters(*WING, c)
        d = flip_precession(p, dps=dps)
        with working_dps(dps):
            h = p.sqrt_ab * d.value + mpmath.log(p.c)
            A, B, C = p.arb()
            h_ball = (A * B).sqrt() * arb_of(d) + C.log()  # the printed h, in Arb
        hs.append(h)
        rows.append(f"c={c}: h = {ball(h_ball, 10)}")
    with working_dps(dps):
        conv = abs(hs[-1] - L.value)
        ok = conv < mpmath.mpf("1e-12") and max(abs(x) for x in hs) < 10
    from .claims_certified import SUP4_BODIES, SUP4_SCOPE, eq7_bounded  # judged by proof

    g_ok = (sym.check_dzhanibekov_g().evidence or {}).get("outcome") == "proven"
    bc, cp = sp.symbols("b c", positive=True)
    shift = sp.expand_log(2 * sp.log((sp.sqrt(bc) + sp.sqrt(bc + cp)) / sp.sqrt(cp)) + sp.log(cp)
                          - 2 * sp.log(sp.sqrt(bc) + sp.sqrt(bc + cp)), force=False)
    id_ok = sp.simplify(shift) == 0
    proved, bounds, leaves = eq7_bounded()
    v: VerdictKind = ("proved" if ok and proved and g_ok and id_ok else
                      "evidence" if ok else "fails")
    return Verdict(v, computed="; ".join(bounds) + "; numerical cross-check (wing nut): "
                   + "; ".join(rows) + f"; limit L = ln(4b) + h0 = {res(L, dps)}",
                   digits=L.digits,
                   tolerance="certified: |h_IV| <= 2 ln 2 by Arb branch and bound on c in "
                             "[0, 1/10] (c = 0 as the limit, certificates re-checked), "
                             "2 ln(sqrt b + sqrt(b + c)) enclosed in Arb over the whole "
                             "interval, the identities by sympy",
                   details="h_6(c) = sqrt(ab) Delta phi + ln c (Eq. 6) and h_IV(c) = sqrt(ab) "
                           "Delta phi - g(c) (Sup. Sec. IV, as corrected in sup4.h_definition), "
                           "so h_6 = h_IV + g(c) + ln c = h_IV + 2 ln(sqrt b + sqrt(b + c)) "
                           f"(sup4.g_closed_form: {'proven' if g_ok else 'NOT proven'}; the "
                           f"last step by sympy: {'proven' if id_ok else 'NOT proven'}); with "
                           "the certified |h_IV| <= 2 ln 2 of sup4.h_bound this bounds h_6 on "
                           "(0, 1/10], i.e. 'bounded as c -> 0'. Proved for the bodies of "
                           "sup4.h_bound (the wing nut a = 2.92, b = 0.097 first); other bodies "
                           "are not covered. The ladder c = " + ", ".join(C_LADDER) + " shows "
                           "h_6 converging to the exact constant L (dzhanibekov.log_constant, "
                           "from the separatrix): a numerical cross-check, not part of the "
                           "proof.",
                   region={"c": ["0", "1/10"], "bodies": [f"{a},{b}" for a, b in SUP4_BODIES]},
                   leaves=leaves, evidence={"L": jnum(L.value, L.error, dps)}, scope=SUP4_SCOPE)


@claim("sup4.h_bound", "Sup. Sec. IV",
       "|h(c)| <= 2 ln 2 for ab large enough, where Delta phi = (1/sqrt(ab))[h(c) + g(c)].")
def h_bound(dps: int) -> Verdict:
    from .claims_certified import verdict_sup4  # judged by proof (certify)

    return verdict_sup4()


@claim("sup4.h_definition", "Sup. Sec. IV",
       "h(c) = (1/sqrt(ab)) int_0^1 (1/sqrt(x(x-beta))) ((1-bx)/sqrt((1-x)(1-x/alpha)) - 1) dx, "
       "so that Delta phi = (1/sqrt(ab)) [h(c) + g(c)] (as printed).")
def h_definition(dps: int) -> Verdict:
    p = Parameters(*WING, "1e-4")
    d = flip_precession(p, dps=dps)
    with working_dps(dps):
        a, b, c = p.a, p.b, p.c
        beta, alpha = p.beta, p.alpha

        def integrand(t: mpmath.mpf) -> mpmath.mpf:  # x = t^2 near 0, 1 - x = ... split below
            x = t * t
            return 2 * t / mpmath.sqrt(x * (x - beta)) * (
                (1 - b * x) / mpmath.sqrt((1 - x) * (1 - x / alpha)) - 1)

        q0, e0 = mpmath.quad(integrand, [0, mpmath.sqrt(mpmath.mpf(1) / 2)], error=True)
        q1, e1 = mpmath.quad(
            lambda v: 2 * v / mpmath.sqrt((1 - v * v) * (1 - v * v - beta)) * (
                (1 - b * (1 - v * v)) / (v * mpmath.sqrt(1 - (1 - v * v) / alpha)) - 1),
            [0, mpmath.sqrt(mpmath.mpf(1) / 2)], error=True)
        inner = q0 + q1
        # tanh-sinh's own error estimates (two levels), and the rounding at dps + 10 digits
        inner_err = e0 + e1 + abs(inner) * mpmath.mpf(10) ** (-dps - 8)
        h_printed = inner / p.sqrt_ab
        lhs = d.value
        rhs = (h_printed + _g(a, b, c)) / p.sqrt_ab
        rhs_fixed = (inner + _g(a, b, c)) / p.sqrt_ab
        rhs_err = inner_err / (p.sqrt_ab * p.sqrt_ab) + abs(rhs) * mpmath.mpf(10) ** (-dps - 8)
        fixed_err = inner_err / p.sqrt_ab + abs(rhs_fixed) * mpmath.mpf(10) ** (-dps - 8)
        ok = abs(lhs - rhs) < mpmath.mpf(10) ** (-dps // 2)
        fixed_ok = abs(lhs - rhs_fixed) < mpmath.mpf(10) ** (-dps // 2)
    return Verdict("evidence" if ok else "fails",
                   computed=f"Delta phi = {res(d)}; with the printed h: "
                            f"{est(rhs, rhs_err)}; without the factor 1/sqrt(ab) in h: "
                            f"{est(rhs_fixed, fixed_err)} (agrees: {fixed_ok})",
                   tolerance=f"{dps // 2} digits", details="Wing nut, c = 1e-4.",
                   corrected="h(c) = int_0^1 (1/sqrt(x(x-beta))) ((1-bx)/sqrt((1-x)(1-x/alpha))"
                             " - 1) dx, without the prefactor 1/sqrt(ab).")


@claim("sup6.dzhanibekov_approximation", "Sup. Sec. IV and VI, Eq. (phiapp), Dzhanibekov figure",
       "Delta phi ~ (1/sqrt(ab)) [2 ln 2 + ln(4b/c)] approximates Delta phi 'with a good "
       "accuracy' (a = 2.92, b = 0.097).")
def approximation(dps: int) -> Verdict:
    rows, rels = [], []
    L = log_constant(*WING, dps=dps)
    for c in C_LADDER:
        p = Parameters(*WING, c)
        d = flip_precession(p, dps=dps)
        approx = flip_approximation(p, dps=dps)
        with working_dps(dps):
            rel_ball = abs(arb_of(approx) - arb_of(d)) / arb_of(d)
            rels.append(rel_ball)
        rows.append(f"c={c}: exact {res(d, 8)}, approx {res(approx, 8)}, rel. err. "
                    f"{ball(rel_ball, 3)}")
    with working_dps(dps):
        p = Parameters(*WING, "1e-16")
        A, B, _ = p.arb()
        off_ball = ((4 * B).log() + 2 * flint.arb(2).log() - arb_of(L)) / (A * B).sqrt()
    return Verdict(
        "undecided", printed="'a good accuracy'",
        computed="; ".join(rows) + f"; asymptotic offset (approx - exact) = {ball(off_ball, 8)} "
                                 "rad",
        tolerance="none: the paper gives no scale for 'a good accuracy', so no threshold is "
                  "decided; the relative errors over c in [1e-16, 1e-1] and the asymptotic "
                  "offset are reported",
        details=f"The approximation replaces the exact constant L = {res(L)} by "
                f"ln(4b) + 2 ln 2; the error tends to a constant offset, so the relative error "
                "tends to 0 like 1/|ln c|.",
        corrected=f"Delta phi = (1/sqrt(ab)) [L - ln c] + O(c ln c) with L = {res(L)} "
                  "for a = 2.92, b = 0.097.",
        evidence={"max_relative_error": jball(max(rels, key=lambda r: r.mid()), 3),
                  "offset": jball(off_ball, 8)})

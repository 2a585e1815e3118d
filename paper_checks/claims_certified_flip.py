r"""Certified verdicts for the Monster flip (main text Eq. (7), Sup. Sec. V), Figs. 7 and 8 and
the Dzhanibekov solutions (:mod:`riemann_tre.certify.flip`, :mod:`riemann_tre.certify.krawczyk`).

Each claim proves its inequality by branch and bound over the whole region it states (or
finds a certified counterexample), or encloses a solution by Krawczyk's operator, re-checks
the certificate with the independent checker and, when ``RIEMANN_TRE_CERT_DIR`` is set
(``riemann-tre check --certify DIR``), writes it there. The analytic lemmas the enclosures rest
on (L1-L5) are proved in the docstring of :mod:`riemann_tre.certify.flip`. Every proof here
takes well under a second, so the default report runs them.

The functions ``rejudge_*`` are the certified verdicts of claims registered in
:mod:`paper_checks.claims_monster` (Sup. Sec. V's bound on ab); they are imported there at
call time.

Real bodies: :math:`b \le 1/(2 + a)` (the triangle inequality :math:`I_x \le I_y + I_z`). The
skate board (a = 8.82, b = 0.078 <= 1/10.82 = 0.0924), the bodies of Figs. 9 and 10 and the
wing nut are real; ab >= 1 is never a real body (ab < a/(2 + a) < 1).
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.certify.bnb import prove
from riemann_tre.certify.flip import FIG9, SKATEBOARD, c_star
from riemann_tre.certify.krawczyk import KrawczykSolution, krawczyk
from riemann_tre.certify.registry import build
from riemann_tre.claims import Verdict
from riemann_tre.core.precision import working_dps
from riemann_tre.judge import check

from . import REGISTRY, printed
from ._proofs import certified as _certified
from ._proofs import save_certificate
from ._util import ball, down, exact, frac, jball, jfrac, res
from .formulas import ab_bound_below

claim = REGISTRY.claim
arb = flint.arb

FIG10 = (Fraction(printed.FIG10["a"]), Fraction(printed.FIG10["b"]))
WING = (Fraction(printed.FIG_DZH["a"]), Fraction(printed.FIG_DZH["b"]))
RACKET = bx.RACKET


def _real(a: Fraction, b: Fraction) -> str:
    ok = b <= 1 / (2 + a)
    return (f"(a, b) = ({a}, {b}) is {'a real body' if ok else 'not a real body'} "
            f"(b {'<=' if ok else '>'} 1/(2 + a) = {frac(1 / (2 + a), 4)})")


def _cex(cex: dict[str, Any]) -> str:
    """A certified counterexample's point: the chart point (exact rationals) and the
    certificate's physical coordinates, which are Arb midpoints rounded to 12 digits without
    their radius (so: approximately)."""
    point = ", ".join(f"{k} = {v}" for k, v in cex["point"].items())
    phys = ", ".join(f"{k} ~ {v}" for k, v in (cex.get("physical") or {}).items())
    return f"{point} (chart {cex['chart']}; {phys})" if phys else point


def _kraw(problem: str, params: dict[str, Any], name: str) -> tuple[KrawczykSolution, int,
                                                                     str | None]:
    """Krawczyk, the certificate re-checked, saved when RIEMANN_TRE_CERT_DIR is set."""
    sol = krawczyk(problem, params)
    cert = sol.certificate()
    code = cert.verify()
    safe = "".join(ch if ch.isalnum() or ch in "._-" else "_" for ch in name)
    return sol, code, save_certificate(cert, f"{safe}.krawczyk.json")


def _paths(*ps: str | None) -> str | None:
    return ", ".join(p for p in ps if p) or None


KRAW_TOL = ("certified: Krawczyk's operator K(X) lies in the interior of X (Arb), so X holds "
            "exactly one zero; the zero is unique on the whole domain by strict monotonicity; "
            "the certificate is judged by the independent checker (riemann_tre.judge.krawczyk)")


# ----------------------------------------------------------------------------------------
# Item 1: the F~ decomposition and its bounded h~
# ----------------------------------------------------------------------------------------
@claim("cert.sup5_htilde_bound", "Sup. Sec. V; main text after Eq. (7)",
       "tilde F(u) = (1/sqrt(ab)) [T(u) + h~(u)], T(u) = int_{x_i}^u dx/sqrt(x(x - beta)) the "
       "two-branch integral, with h~ bounded on the stated interval |beta| < u < 1: for the skate "
       "board |h~(u)| <= 2 on |c/b| <= u <= 1 for every c with 0 < |c/b| <= 1/4 (certified).")
def htilde_bound(dps: int) -> Verdict:
    v = _certified("monster_htilde_full", None, "monster_htilde_full",
                   note="Lemma L1 of certify.flip: h~(u) = int Q(x) sqrt(x/(x - beta)) dx with "
                        "Q = (g - 1)/x >= 0, so 0 <= h~(u) <= u i(rho) sup_[0,u] Q uniformly in "
                        "c for u <= 1/2 (charts near_*, in (u, rho = |c/b|/u), c -> 0 "
                        "included), and h~(u) <= h~(1/2) + w (h2(1/2) - h2(u)) above (charts "
                        "far_*, in (u, |c/b|)). " + _real(*SKATEBOARD) + ".")
    runs = {}
    for cid, K in (("monster_htilde_full", "1.2"), ("monster_htilde", "0.45"),
                   ("monster_htilde", "0.3")):
        p = prove(build(cid, {"K": K}), max_leaves=2000)
        ok = p.status != "undecided" and check(p.certificate().data).code == 0
        cex = p.certificate().data["counterexample"] if ok and p.status == "fails" else None
        runs[(cid, K)] = (p.status if ok else "undecided", cex)
    (st_full, cex_full), (st_half, _), (st_low, cex_low) = runs.values()
    if (v.verdict == "proved" and st_half == "proved" and cex_full is not None
            and cex_low is not None):
        v.computed = (f"|h~| <= 2 proved on |c/b| <= u <= 1 ({v.leaves} leaves); |h~| <= 1.2 is "
                      f"false there (certified counterexample at {_cex(cex_full)}): "
                      f"sup |h~| in [1.20, 2]. On u <= 1/2 (every c != 0): |h~| <= 0.45 proved, "
                      f"|h~| <= 0.3 false (counterexample at {_cex(cex_low)}): sup in "
                      f"[0.30, 0.45]. {v.computed}")
        v.evidence = {"counterexamples": [cex_full, cex_low]}
    else:
        v.verdict = "undecided"
    v.details += (" The main text's form tilde F = (h~_main + ln u)/sqrt(ab) has h~_main = "
                  "h~ + T(u) - ln u = h~ + ln(4/|beta|) + O(|beta|/u) (c > 0): bounded in u for "
                  "each c, but not uniformly as c -> 0; the uniformly bounded part is this h~. "
                  "|c/b| <= 1/4 is a choice of the proof (the Monster flip needs |c/b| < 0.07 "
                  "for the skate board anyway: cert.monster_no_below_skateboard, Eq. (7)).")
    return v


# ----------------------------------------------------------------------------------------
# Item 2: Sec. V's bound on ab (re-judged claims of claims_monster)
# ----------------------------------------------------------------------------------------
def rejudge_ab_value(dps: int) -> Verdict:
    """``sup5.ab_bound_value``: the printed 0.079 is the two-digit rounding of the bound."""
    v = _certified("sup5_ab_value", None, "sup5_ab_value",
                   note="Criterion: 'of the order of 0.079' read as the printed two significant "
                        "digits, i.e. |bound - 0.079| < 0.0005 (Arb).")
    with working_dps(dps):
        val = ((1 + arb(2).sqrt()).log() / arb.pi()) ** 2
    v.printed = printed.AB_BOUND_MONSTER
    v.computed = f"[ln(1 + sqrt 2)/pi]^2 = {ball(val)}; {v.computed}"
    return v


def _c_star(dps: int = 20) -> tuple[str, str]:
    """C* = B(1/4, 1/2)/2 and (C*/(2 pi))^2, as printed (Arb, certify.flip.c_star)."""
    with working_dps(dps):
        C = c_star()
        return ball(C), ball((C / (2 * arb.pi())) ** 2, 8)


def corrected_below() -> str:
    """The corrected statement of Sup. Sec. V's bound (its constant enclosed in Arb)."""
    return ("A Monster flip with u < |c/b| (c > 0) exists iff 2 pi sqrt(ab) < K(|c/b|) "
                   "= sqrt(ab) tilde F(|c/b|) = int_0^1 g(|c/b| t) dt/sqrt(t(t + 1)) (|c/b| <= "
                   "1), with 2 ln(1 + sqrt 2) < K(|c/b|) <= 2 ln(1 + sqrt 2) + 0.533 |c/b| "
                   "sup_[0,|c/b|] (g - 1)/x when g >= 1 (1 - 2b - b/a >= 0). Hence ab <= "
                   "[ln(1 + sqrt 2)/pi]^2 is SUFFICIENT (then), and the necessary condition "
                   f"valid for every body and every c > 0 is ab < (C*/(2 pi))^2 = {_c_star()[1]}, "
                   "C* = B(1/4, 1/2)/2 (claim cert.monster_below_universal); the printed bound "
                   "is the limit |c/b| -> 0 of the sharp threshold.")


STEPS_BELOW = (
    "The argument of Sup. Sec. V step by step: (1) tilde F(u) ~ (1/sqrt(ab)) int_0^u dx/"
    "sqrt(x(x - beta)), 'replacing x by 0 except in sqrt(x(x - beta))': an approximation; "
    "exactly sqrt(ab) tilde F = T + h~ with 0 <= h~(u) <= 0.533 u sup Q for u <= |beta| when "
    "g >= 1 (lemma L1; claim cert.sup5_htilde_bound). (2) T(u) = 2 ln(sqrt(1 + u/|beta|) + "
    "sqrt(u/|beta|)): exact (claim sup5.two_branch_integral). (3) the equation becomes "
    "sqrt(1 + u/|beta|) + sqrt(u/|beta|) = e^(pi sqrt(ab)): only with the approximation (1). "
    "(4) for 0 < u < |beta| the left side is <= 1 + sqrt 2: exact. (5) 'hence ab <= [ln(1 + "
    "sqrt 2)]^2/pi^2': valid for the approximation only; the exact tilde F is LARGER (g >= 1), "
    "so the step is wrong as a necessary condition (the certified counterexample below) and "
    "right as a sufficient one.")


def rejudge_region_below(dps: int, thresholds: str = "") -> Verdict:
    """``sup5.region_below_needs_small_ab``: certified counterexample above the bound."""
    v = _certified("monster_below_needs_small_ab", None, "monster_below_needs_small_ab",
                   note="Region: b = 0.0012 (Fig. 9), ab in [0.0788, 0.2] (above the bound "
                        f"[ln(1 + sqrt 2)/pi]^2 = {res(ab_bound_below(dps=20), 7)}), c/b in "
                        "(0, 1]. Enclosure by lemma L6 of certify.flip (machine-checked; no "
                        "monotonicity of K in |c/b| assumed); the counterexample is an exact "
                        "Carlson evaluation. "
                        + _real(*FIG9) + ". " + STEPS_BELOW, corrected=corrected_below())
    small = prove(build("monster_below_needs_small_ab",
                        {"ab": ("0.07871", "0.07873"), "beta_hi": "1/500"}), max_leaves=500)
    if small.status == "fails" and check(small.certificate().data).code == 0:
        cex = small.certificate().data["counterexample"]
        v.computed = (f"{v.computed}. Also for small |c/b|: certified counterexample at "
                      f"{_cex(cex)} (ab in [0.07871, 0.07873], c/b <= 1/500)")
    if thresholds:
        v.computed = f"{v.computed}. Exact thresholds (bisection, Carlson): {thresholds}"
    v.printed = "ab <= [ln(1 + sqrt 2)]^2/pi^2 (of the order of 0.079)"  # as printed
    return v


def rejudge_no_region_below(dps: int) -> Verdict:
    """``main.monster_no_region_below``: the Fig. 9 body is a certified counterexample."""
    v = _certified("monster_no_below", {"a": str(FIG9[0]), "b": str(FIG9[1])},
                   "monster_no_below_fig9",
                   note="Region: every c > 0 (c/b in (0, 1]; c >= b covered by c/b = 1, lemma "
                        "L6 of certify.flip). " + _real(*FIG9) + ".",
                   corrected="MFE cannot be realized below |c/b| when 2 pi sqrt(ab) >= "
                             "K(min(|c/b|, 1)) (lemma L6): for every body with ab >= 0.17416 "
                             "(cert.monster_below_universal) and for the skate board "
                             "(cert.monster_no_below_skateboard); Sup. Sec. V itself uses such "
                             "solutions (Fig. 9, ab < 0.079).")
    sol, code, path = _kraw("monster", {"a": str(FIG9[0]), "b": str(FIG9[1]), "c": "1e-6"},
                            "monster_fig9")
    beta = Fraction("1e-6") / FIG9[1]
    below = sol.hi < beta
    if v.verdict == "fails" and code == 0 and below:
        v.computed = (f"{v.computed}. At the caption's c = 1e-6 (Fig. 9): the Monster flip "
                      f"u = sin^2 eps in {ball(sol.ball, 10)} < |c/b| = {frac(beta, 6)} "
                      f"(Krawczyk, unique)")
        v.certificate = _paths(v.certificate, path)
    return v


def rejudge_eps_ge_sqrt_beta(dps: int) -> Verdict:
    """``main.monster_eps_ge_sqrt_beta``: proved for every body with ab >= 1 (lemma L4)."""
    v = _certified("monster_below_universal", {"ab_min": "1"}, "monster_below_universal_ab1",
                   note="Lemma L4 of certify.flip: sqrt(ab) tilde F(u) <= C* = B(1/4, 1/2)/2 = "
                        f"{_c_star()[0]} for u < |c/b| (c > 0), for every body; so for ab >= 1 > "
                        "(C*/2 "
                        "pi)^2 no solution lies below |c/b|, u = sin^2 eps >= |c/b| and eps >= "
                        "arcsin sqrt|c/b| > sqrt|c/b|. For c < 0, u >= x_i = |c/b| always. The "
                        "whole domain: every a, 0 < b < 1 with ab >= 1, every c != 0 with a "
                        "solution. No real body has ab >= 1 (b <= 1/(2 + a)); the same proof "
                        "covers ab >= 0.17416 (cert.monster_below_universal), and the skate "
                        f"board (ab = {exact(SKATEBOARD[0] * SKATEBOARD[1])}).")
    if v.verdict == "proved":
        v.computed = ("no Monster flip below |c/b| for any body with ab >= 1 and any c > 0, so "
                      "u = sin^2 eps >= |c/b| and eps >= arcsin sqrt|c/b| > sqrt|c/b| (c < 0: "
                      f"u >= x_i = |c/b| by definition); {v.computed}")
    return v


@claim("sup5.eq_M", "Sup. Sec. V, Eq. (M)",
       "Starting from Delta phi = tilde F(u), tilde F(u) = exp(2 pi sqrt(ab) + h~(u)).")
def eq_m(dps: int) -> Verdict:
    a, b = SKATEBOARD
    sol, code, path = _kraw("monster", {"a": str(a), "b": str(b), "c": "1e-3"}, "eq_M_skate")
    with working_dps(dps):
        A, B = bx.exact(a), bx.exact(b)
        sab = (A * B).sqrt()
        two_pi = 2 * arb.pi()
        # at the solution tilde F(u) = 2 pi, so the main text's h~ = sqrt(ab) tilde F - ln u is
        # 2 pi sqrt(ab) - ln u there (u inside the Krawczyk ball, hence the ball for ln u)
        ht = two_pi * sab - sol.ball.log()
        rhs = (two_pi * sab + ht).exp()
    ok = code == 0 and (rhs - two_pi) > 0
    return Verdict(
        "fails" if ok else "undecided", printed="tilde F(u) = e^(2 pi sqrt(ab) + h~(u))",
        computed=f"skate board, c = 1e-3: the Monster flip u = {ball(sol.ball, 10)} (Krawczyk), "
                 f"tilde F(u) = 2 pi, h~(u) = sqrt(ab) tilde F - ln u = {ball(ht, 8)}, while "
                 f"e^(2 pi sqrt(ab) + h~) = {ball(rhs, 8)} != 2 pi (Arb)",
        tolerance="certified inequality of Arb balls at a certified solution",
        details="h~ as in the main text (tilde F = (h~ + ln u)/sqrt(ab)); the printed equation "
                f"puts tilde F where u belongs and has the wrong sign (u = {ball(sol.ball, 6)}).",
        corrected="u = exp(2 pi sqrt(ab) - h~(u)) at the solution (main-text h~), i.e. with "
                  "the two-branch form u = |beta| sinh^2(pi sqrt(ab) - h~_L1(u)/2) for c > 0 "
                  "(cosh^2 for c < 0), h~_L1 of lemma L1 (bounded uniformly in c).",
        evidence={"u": jball(sol.ball)}, certificate=path)


@claim("cert.monster_below_universal", "Sup. Sec. V (corrected necessary condition)",
       "For every body with ab >= 0.17416 and every c > 0 there is no Monster flip with "
       "u < |c/b|: sqrt(ab) tilde F(u) <= C* = B(1/4, 1/2)/2 < 2 pi sqrt(ab).")
def below_universal(dps: int) -> Verdict:
    v = _certified("monster_below_universal", {"ab_min": "0.17416"}, "monster_below_universal",
                   note="Lemma L4 of certify.flip (g <= (1 - x)^(-1/2)). The constant is sharp "
                        "for the lemma only: C* < 2 pi sqrt(0.1741) is false (certified), "
                        "which does not give a flip below |c/b| for such a body.")
    with working_dps(dps):
        C = c_star()
        v.computed = f"C* = {ball(C)}, (C*/2 pi)^2 = {ball((C / (2 * arb.pi())) ** 2, 8)}; " \
                     f"{v.computed}"
    return v


@claim("cert.monster_no_below_skateboard", "Main text, Monster flip (last sentence), skate board",
       "For the skate board (a = 8.82, b = 0.078) no Monster flip lies in the region u < |beta|, "
       "for any c > 0.")
def no_below_skate(dps: int) -> Verdict:
    v = _certified("monster_no_below", None, "monster_no_below_skateboard",
                   note="Lemma L6 of certify.flip (machine-checked: every step an identity or a "
                        "sign sympy proves, tests/test_monster_atlas.py); c/b in (0, 1], c >= b "
                        "by c/b = 1. " + _real(*SKATEBOARD) + ".")
    return v


# ----------------------------------------------------------------------------------------
# Item 4: Fig. 8
# ----------------------------------------------------------------------------------------
F8 = {"b": printed.FIG8["b"], "c": printed.FIG8["c"]}


def fig8_eps0(dps: int) -> Verdict:
    """fig8.eps0, certified: eps0 = arcsin sqrt|c/b| enclosed in Arb."""
    v = _certified("fig8_eps0", None, "fig8_eps0",
                   note="Criterion: the three printed digits, |eps0 - 1.26e-4| < 5e-7 (Arb).")
    with working_dps(dps):
        e0 = (bx.exact(Fraction(F8["c"])) / bx.exact(Fraction(F8["b"]))).sqrt().asin()
    v.printed = printed.FIG8["eps0"]
    v.computed = f"eps0 = {ball(e0)}; {v.computed}"
    return v


def fig8_above(dps: int) -> Verdict:
    """fig8.eps_above_eps0, certified by branch and bound on a in [0, 120]."""
    v = _certified("fig8_above_eps0", None, "fig8_above_eps0",
                   note="eps > eps0 iff u_S > |c/b| iff F_a(|c/b|) > 2 pi (F decreasing in u); "
                        "branch and bound on a in [0, 120] (a = 0 as the continuous limit). "
                        "Lemma L5 (F decreasing in a) gives the same from the point a = 120.")
    sol, code, path = _kraw("twist_a", {**F8, "at": "beta"}, "fig8_a_eps0")
    if code == 0 and v.verdict == "proved":
        v.computed = (f"{v.computed}. eps = eps0 exactly at a = {ball(sol.ball, 10)} (Krawczyk, "
                      f"unique): eps > eps0 holds on (0, {down(sol.lo, 6)}), beyond the "
                      f"printed 120")
        v.certificate = _paths(v.certificate, path)
        v.evidence = {"a_eps0": jball(sol.ball)}
    return v


def fig8_decrease(dps: int) -> Verdict:
    """fig8.decrease, certified: lemma L5 and the Krawczyk end point a*."""
    sol, code, path = _kraw("twist_a", {**F8, "at": "0"}, "fig8_a_end")
    ok = code == 0
    return Verdict(
        "proved" if ok else "undecided",
        computed=f"u_S(a) strictly decreasing on (0, a*) (lemma L5: F_a(u) decreasing in a and "
                 f"in u); u_S(a) -> 0, i.e. eps -> 0, as a -> a* = {ball(sol.ball, 10)} where "
                 f"F_a*(0) = 2 pi (Krawczyk, unique); for a >= a* no twist reaches 2 pi",
        tolerance=KRAW_TOL + "; the ordering is lemma L5 of certify.flip (exact)",
        details="For a1 < a2 < a*: F_a2(u_S(a1)) < F_a1(u_S(a1)) = 2 pi, so u_S(a2) < u_S(a1). "
                "The statement is true on the whole a-range where eps exists, and eps reaches 0 "
                "at the finite a* (not only as a -> infinity): the curve of Fig. 8 ends there.",
        region={"a": ["0", down(sol.lo, 10)], "b": [F8["b"]] * 2, "c": [F8["c"]] * 2},
        leaves=1, certificate=path, evidence={"a_end": jball(sol.ball)})


# ----------------------------------------------------------------------------------------
# Item 5: Krawczyk for the Monster-flip and Dzhanibekov solutions
# ----------------------------------------------------------------------------------------
@claim("cert.monster_flip_solutions", "Main text Eq. (7); Sup. Sec. V, Figs. 9 and 10",
       "The Monster-flip equation tilde F(sin^2 eps) = 2 pi has a unique solution eps (certified "
       "at the skate board's c = +-1e-3 and the captions' bodies of Figs. 9 and 10).")
def monster_solutions(dps: int) -> Verdict:
    cases = [(SKATEBOARD, "1e-3"), (SKATEBOARD, "-1e-3"), (FIG9, "1e-6"), (FIG10, "1e-6"),
             (FIG10, "-1e-6")]
    rows, paths, ok = [], [], True
    for (a, b), c in cases:
        sol, code, path = _kraw("monster", {"a": str(a), "b": str(b), "c": c},
                                f"monster_{a}_{b}_{c}")
        ok &= code == 0
        paths.append(path)
        beta = abs(Fraction(c) / b)
        region = "u < |c/b|" if sol.hi < beta else "u > |c/b|" if sol.lo > beta else "?"
        with working_dps(20):
            eps = sol.ball.sqrt().asin()
            deg = eps * 180 / arb.pi()
        rows.append(f"(a, b, c) = ({exact(a)}, {exact(b)}, {c}): u in {ball(sol.ball, 10)} "
                    f"({region}), eps = {ball(eps, 8)} rad = {ball(deg, 4)} deg")
    return Verdict("proved" if ok else "undecided", computed="; ".join(rows),
                   tolerance=KRAW_TOL,
                   details="tilde F' = omega/du > 0: the solution is unique on (x_i, 1). The "
                           "bodies are real: " + "; ".join(_real(*x) for x in (SKATEBOARD, FIG9,
                                                                              FIG10)) + ".",
                   region={"cases": [f"{a},{b},{c}" for (a, b), c in cases]},
                   scope="the five listed (a, b, c)",
                   leaves=len(cases), certificate=_paths(*paths))


@claim("cert.dzhanibekov_turns", "Main text Eq. (6), Sup. Sec. IV (wing nut)",
       "DE with many rotations about the intermediate axis is observed for a sufficiently small "
       "c > 0: Delta phi(c) = 2 pi N has a unique solution c_N for every N (certified for the "
       "wing nut, N = 1, 2, 5, 10), and N turns need c < c_N.")
def dzh_turns(dps: int) -> Verdict:
    rows, paths, ok, vals = [], [], True, {}
    a, b = WING
    for N in (1, 2, 5, 10):
        sol, code, path = _kraw("dzhanibekov", {"a": str(a), "b": str(b), "N": N},
                                f"dzhanibekov_N{N}")
        ok &= code == 0
        paths.append(path)
        with working_dps(20):  # Eq. (phiapp) inverted, in closed form (Arb)
            approx = 16 * bx.exact(b) * (-2 * arb.pi() * N * bx.exact(a * b).sqrt()).exp()
        vals[N] = jball(sol.ball)
        rows.append(f"N = {N}: c_N in {ball(sol.ball, 8)} (Eq. (phiapp) inverted: "
                    f"{ball(approx, 6)})")
    boxed, code, path = _kraw("dzhanibekov", {"a": "2.91:2.93", "b": str(b), "N": 1},
                              "dzhanibekov_N1_abox")
    ok &= code == 0
    paths.append(path)
    rows.append(f"for every a in [2.91, 2.93] (the wing nut's a +- 0.01): c_1 in "
                f"{ball(boxed.ball, 4)} (Krawczyk over the parameter box)")
    return Verdict("proved" if ok else "undecided", computed="; ".join(rows),
                   tolerance=KRAW_TOL,
                   details="Delta phi(c) strictly decreases in c > 0, so N complete turns before "
                           "the flip happen exactly for 0 < c < c_N. " + _real(a, b) + ".",
                   region={"a": [str(a)] * 2, "b": [str(b)] * 2, "N": ["1", "10"]},
                   scope="the wing nut, N = 1, 2, 5, 10 (the statement: every N)",
                   leaves=5, certificate=_paths(*paths), evidence={"c_N": vals})


# ----------------------------------------------------------------------------------------
# Item 3: "the Monster flip only in a very small band" (Fig. 7)
# ----------------------------------------------------------------------------------------
def _F_xi(A: flint.arb, B: flint.arb, c: Fraction, b: Fraction) -> flint.arb:
    C = bx.exact(c)
    if c > 0:
        return bx.F(A, B, C, arb(0))
    return bx.F(A, B, C, bx.exact(-c / b), u_minus_beta=arb(0))


def _F_U(A: flint.arb, B: flint.arb, c: Fraction, b: Fraction, U: Fraction) -> flint.arb:
    return bx.F(A, B, bx.exact(c), bx.exact(U), u_minus_beta=bx.exact(U + c / b))


def _edge(inside: Any, b: Fraction, sign: int) -> tuple[Fraction, Fraction] | None:
    """The largest |c| = b e^t (t in [-40, 0)) with ``inside(c)``, by bisection in t: the
    returned (inside, outside) pair has both signs certified (one crossing is assumed);
    ``None`` when not even |c| = b e^-40 is inside (an empty band)."""
    lo, hi = -40.0, math.log(0.999)

    def c_of(t: float) -> Fraction:
        return sign * b * Fraction(math.exp(t)).limit_denominator(10**24)

    if not inside(c_of(lo)):
        return None
    for _ in range(45):
        m = (lo + hi) / 2
        lo, hi = (m, hi) if inside(c_of(m)) else (lo, m)
    return c_of(lo), c_of(hi)


def band(a: Fraction, b: Fraction, twist: float) -> dict[str, Any]:
    r"""Edges of the c-bands where the Monster flip of Eq. (7) has
    :math:`|\Delta\psi| = 2\epsilon \le` ``twist`` (:math:`\tilde F(U) \ge 2\pi`,
    :math:`U = \sin^2(\mathrm{twist}/2)`), where a Monster flip / TRE solution exists
    (:math:`F(x_i) > 2\pi`), and where the TRE twist is within ``twist`` of :math:`\pi`
    (:math:`\epsilon_S \le \mathrm{twist}/2`)."""
    U = Fraction(math.sin(twist / 2) ** 2).limit_denominator(10**12)
    A, B = bx.exact(a), bx.exact(b)
    two_pi = 2 * arb.pi()

    def mfe(c: Fraction) -> bool:
        return bool(abs(c) / b < U and _F_xi(A, B, c, b) - _F_U(A, B, c, b, U) > two_pi)

    def exists(c: Fraction) -> bool:
        return bool(_F_xi(A, B, c, b) > two_pi)

    def tre(c: Fraction) -> bool:
        return bool(abs(c) / b < U and exists(c) and _F_U(A, B, c, b, U) < two_pi)

    out: dict[str, Any] = {"U": U}
    for key, f in (("mfe", mfe), ("exists", exists), ("tre", tre)):
        lo, hi = _edge(f, b, -1), _edge(f, b, 1)
        out[key] = None if lo is None or hi is None else (lo[0], hi[0])
    return out


def _band_text(iv: tuple[Fraction, Fraction] | None) -> tuple[str, Fraction]:
    """A band's certified inside ends (exact rationals, shown rounded, the rounding as the
    error; each edge lies within 1e-11 relative of them, the bisection's last bracket)."""
    if iv is None:
        return "no c (empty)", Fraction(0)
    return (f"c in ({frac(iv[0], 4)}, {frac(iv[1], 4)}) (width {frac(iv[1] - iv[0], 3)})",
            iv[1] - iv[0])


@claim("fig7.monster_band", "Sup. Sec. VI, text of Fig. 7",
       "MFE occurs only in a very small band around the separatrix, which shows the difficulty "
       "to realize the Monster flip (TRE can be achieved in a large area).")
def fig7_band(dps: int) -> Verdict:
    a, b = RACKET
    rows, ev = [], {}
    with working_dps(15):
        for name, tw in (("60 deg", math.pi / 3), ("30 deg", math.pi / 6),
                         ("10 deg", math.pi / 18)):
            r = band(a, b, tw)
            (mt, wm), (tt, wt) = _band_text(r["mfe"]), _band_text(r["tre"])
            ratio = f"ratio {frac(wm / wt, 3)}" if wt else "no TRE this close to pi"
            rows.append(f"|Delta psi| <= {name}: MFE for {mt}; TRE with |Delta psi| within "
                        f"{name} of pi for {tt}; {ratio}")
            ev[name] = {k: None if r[k] is None else [jfrac(x) for x in r[k]]
                        for k in ("mfe", "tre", "exists")}
            if name == "60 deg":
                r60 = r
    sol, code, _ = _kraw("dzhanibekov", {"a": str(a), "b": str(b), "N": 1}, "fig7_c_plus")
    w60, ex = r60["mfe"], r60["exists"]
    assert w60 is not None and ex is not None  # both bands contain c -> 0 (Eq. (7) diverges)
    with working_dps(15):  # Fig. 7's coordinates in Arb
        A, B = bx.exact(a), bx.exact(b)
        vsep = ((A + B) * B).sqrt() / (1 - B)
        dv = [((A + B) * (bx.exact(c) + B)).sqrt() / (1 - B) - vsep for c in w60]
    return Verdict(
        "undecided",
        computed="Fig. 7 body (racket a = 12.54, b = 0.06; c ranges over (-0.06, 12.54)). "
                 + "; ".join(rows)
                 + f". A solution of Eq. (7) (or of Theorem 1) exists for c in "
                   f"({frac(ex[0], 4)}, {frac(ex[1], 4)}); the "
                   f"upper end is c_+ = {ball(sol.ball, 8)} (Krawczyk: F_c(0) = 2 pi). In Fig. "
                   f"7's coordinates at psi0 = 0 the 60-degree MFE band is dpsi/dphi|0 in "
                   f"v_sep + ({ball(dv[0], 3)}, {ball(dv[1], 3)}), v_sep = {ball(vsep, 6)}",
        tolerance="none: 'very small' has no scale in the paper; the measured widths are "
                  "reported, with the TRE band for comparison",
        details="MFE read as in the main text: a complete turn (Delta phi = 2 pi) with a small "
                "change of psi: the solution eps of Eq. (7) with eps <= twist/2 (c > 0: psi goes "
                "from pi/2 - eps to pi/2 + eps, |Delta psi| = 2 eps; c < 0: psi stays within "
                "eps of pi/2 and returns), iff tilde F(U) >= 2 pi with U = sin^2(twist/2) "
                "(tilde F increasing); TRE with eps_S <= twist/2 iff "
                "F(x_i) > 2 pi >= F(U). Band edges by bisection in log|c|, each bracket "
                "certified by Arb signs (a single crossing is assumed). The MFE band shrinks "
                "like sin^2(twist/2) relative to the TRE band.",
        evidence=ev)

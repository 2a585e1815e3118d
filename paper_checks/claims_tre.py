"""Theorem 1, Proposition 1 and the statements around Fig. 8 (main text; Sup. Sec. III, VI)."""

from __future__ import annotations

import math
from collections import defaultdict
from fractions import Fraction

import flint
import mpmath

from riemann_tre.claims import Verdict, VerdictKind
from riemann_tre.core.precision import working_dps
from riemann_tre.effects.tre import TwistSolution

from . import REGISTRY, printed
from . import symbolic as sym
from ._util import agree_digits, arb_of, ball, brief, down, jball, res, up
from .formulas import bounds_at
from .grids import AB_LADDER, C_FACTORS, OUTSIDE_FACTORS, bodies, c_string, solve

claim = REGISTRY.claim
GRID_DPS = 20  # bounds are inequalities far from equality; 20 certified digits decide them


def _grid(
    factors: tuple[str, ...] = C_FACTORS,
) -> list[tuple[str, str, str, str, TwistSolution | None]]:
    out = []
    for b, ab, a in bodies():
        for f in factors:
            c = c_string(a, b, f)
            out.append((b, ab, a, c, solve(a, b, c, GRID_DPS)))
    return out


def _by_ab(key: str) -> tuple[list[str], dict[str, bool]]:
    per_ab: dict[str, bool] = defaultdict(lambda: True)
    for _b, ab, _a, _c, sol in _grid():
        ok = sol is not None and bounds_at(sol)[key].holds
        per_ab[ab] = per_ab[ab] and bool(ok)
    return list(AB_LADDER), per_ab


@claim("main.m_value", "Main text, before Theorem 1",
       "m = M(1/2) = 2 ln(1 + sqrt 2)/sqrt(1/2) + 2 ln 2 ~ 3.879.")
def m_value(dps: int) -> Verdict:
    from fractions import Fraction

    from riemann_tre.certify.boxes import M as M_ball
    from riemann_tre.certify.boxes import exact as exact_ball

    with working_dps(dps):
        m_ball = M_ball(exact_ball(Fraction(1, 2)))
        printed_m = Fraction(printed.M_HALF)
        half_ulp = Fraction(1, 2000)  # 4 significant digits: 3.879 +- 0.0005
        lo, hi = exact_ball(printed_m - half_ulp), exact_ball(printed_m + half_ulp)
        inside = bool(m_ball > lo and m_ball < hi)
        outside = bool(m_ball < lo or m_ball > hi)
    return Verdict("proved" if inside else "fails" if outside else "undecided",
                   printed=printed.M_HALF, computed=ball(m_ball, dps), digits=dps,
                   tolerance="exact (Arb enclosure): the ball of M(1/2) lies inside ]3.8785, "
                             "3.8795[, so M(1/2) rounds to the printed 3.879 at 4 significant "
                             "digits",
                   details="M(1/2) = 2 ln(1 + sqrt 2)/sqrt(1/2) + 2 ln 2 = 2 sqrt 2 ln(1 + "
                           "sqrt 2) + 2 ln 2 enclosed in Arb (certify.boxes.M); '~' read as "
                           "'rounds to', compared as printed.",
                   region={"u0": ["1/2", "1/2"]})


@claim("thm1.existence_uniqueness", "Main text, Theorem 1; Sup. Sec. III, Proposition 1",
       "For |c| < b exp(-2 pi sqrt(ab) - m) and ab large enough, Delta phi(eps) = 2 pi has a "
       "unique solution eps_S, with u_S = sin^2 eps_S in (|c/b|, u0).")
def existence(dps: int) -> Verdict:
    from .claims_certified import verdict_existence

    return verdict_existence()


@claim("thm1.lower_bound", "Main text, Theorem 1, Eq. (4)",
       "arcsin sqrt|c/b| < eps_S (as printed).")
def lower(dps: int) -> Verdict:
    from .claims_certified import verdict_lower

    return verdict_lower()


@claim("thm1.upper_bound", "Main text, Theorem 1, Eq. (4)",
       "eps_S < arcsin[exp(-pi sqrt(ab) - m/2)] (as printed).")
def upper(dps: int) -> Verdict:
    from .claims_certified import verdict_upper_printed

    return verdict_upper_printed()


@claim("prop1.bounds", "Sup. Sec. III, Proposition 1",
       "|c/b| < u_S < exp(-2 pi sqrt(ab) + M(u0)) (u0 = 1/2).")
def prop_bounds(dps: int) -> Verdict:
    from .claims_certified import verdict_prop_bounds

    return verdict_prop_bounds()


@claim("prop1.fixed_point_inequality", "Sup. Sec. III, proof of Proposition 1, (inequality)",
       "exp(-2 pi sqrt(ab) - M(u0)) < f(u) < exp(-2 pi sqrt(ab) + M(u0)); in particular u_S "
       "lies in that interval.")
def fixed_point(dps: int) -> Verdict:
    from .claims_certified import verdict_fixed_point

    return verdict_fixed_point()


@claim("prop1.proof_hprime_le_minus_half", "Sup. Sec. III, proof of Proposition 1 (c <= 0)",
       "For c <= 0, h'(u) <= (1/u)(1 - (1-bu)/sqrt((1-u)(1+ub/a))) <= t(u), hence h'(u) <= -1/2 "
       "on (|c/b|, u0).")
def hprime(dps: int) -> Verdict:
    from .claims_certified import verdict_hprime_le_minus_half

    return verdict_hprime_le_minus_half()


@claim("prop1.uniqueness", "Sup. Sec. III, Proposition 1 (uniqueness, c <= 0 and c > 0)",
       "The solution u_S of F(u) = 2 pi in (|c/b|, u0) is unique (c <= 0 and c > 0).")
def uniqueness(dps: int) -> Verdict:
    from .claims_certified import verdict_uniqueness

    return verdict_uniqueness()


def _ladder_rows() -> list[tuple[str, str, mpmath.mpf, mpmath.mpf, str, str]]:
    """(b, ab, eps_S, sin(eps_S) e^(pi sqrt ab)) at c = 0 on the ladder of ab, b = 0.06, 0.5,
    and the last two as printed with their errors (the body's a = ab/b exactly, as in
    :func:`~paper_checks.grids.bodies`)."""
    rows = []
    for bv in ("0.06", "0.5"):
        for ab in AB_LADDER:
            a = str(Fraction(ab) / Fraction(bv))  # "p/q": the body's ab is the ladder's
            sol = solve(a, bv, "0", GRID_DPS)
            assert sol is not None
            with working_dps(30, guard=0):
                e = sol.epsilon.value
                r = mpmath.sin(e) * mpmath.exp(mpmath.pi * mpmath.sqrt(mpmath.mpf(ab)))
                sab = (flint.arb(Fraction(ab).numerator) / Fraction(ab).denominator).sqrt()
                r_ball = arb_of(sol.epsilon).sin() * (flint.arb.pi() * sab).exp()
                rows.append((bv, ab, e, r, res(sol.epsilon, 6), ball(r_ball, 6)))
    return rows


#: b range of the certified tail behind thm1.limit (the tail proof is uniform in b there).
LIMIT_B = ("1/1000000000", "999999999/1000000000")


@claim("thm1.limit", "Main text, Theorem 1", "lim_{ab -> infinity} eps_S(a, b, c) = 0.")
def limit(dps: int) -> Verdict:
    from .claims_certified import exp_below, tail_proof

    st, n = tail_proof("h_bound_tail", {"b": LIMIT_B})
    below = exp_below("1000", Fraction(1, 2)) if st == "proved" else False
    rows, dec = _ladder_rows(), True
    for (b0, _, e0, *_), (b1, _, e1, *_) in zip(rows, rows[1:]):
        dec &= b0 != b1 or bool(e1 < e0)
    v: VerdictKind = ("proved" if st == "proved" and below and dec else
                      "evidence" if dec else "fails")
    return Verdict(v, computed=f"tail ab >= 1000 for every b in [1e-9, 1 - 1e-9] and Theorem 1's "
                   f"c range: |h| < M(1/2) {st} ({n} leaves), so sin eps_S < exp(-pi sqrt(ab) "
                   "+ M/2) -> 0; cross-check at c = 0 (eps_S on the ladder, strictly "
                   f"decreasing: {dec}): " + "; ".join(
                       f"b={b}, ab={ab}: {e}" for b, ab, _, _, e, _ in rows[-3:]),
                   tolerance="certified (the tail as one box in eta = b/a, b a box coordinate, "
                             "certificate re-checked)",
                   details="u_S = sin^2 eps_S = exp(-2 pi sqrt(ab) + h(u_S)) with |h| < M(1/2) on "
                           "]|c/b|, 1/2] for every ab >= 1000 (a = infinity included), every b in "
                           "[1e-9, 1 - 1e-9] and every c of Theorem 1's range "
                           "(certify.steps h_bound_tail), and f(1/2) < 1/2 there (certified), so "
                           "u_S < exp(-2 pi sqrt(ab) + M) (if u_S <= |c/b| it is below "
                           "exp(-2 pi sqrt(ab) - M) by Theorem 1's hypothesis) and eps_S < "
                           "arcsin exp(-pi sqrt(ab) + M/2) -> 0. b closer to 0 or 1 than "
                           "1e-9 is not covered (undecided there at 1e-30).",
                   region={"ab": ["1000", "inf"], "b": list(LIMIT_B), "c": "Theorem 1's range"},
                   leaves=n, scope="b in [1e-9, 1 - 1e-9]")


@claim("main.twist_defect_asymptotic", "Main text, after Theorem 1",
       "The twist defect approximately evolves as eps ~ exp(-sqrt(ab) Delta phi / 2) = "
       "exp(-pi sqrt(ab)) for a sufficiently asymmetric body (ab >> 1).")
def asymptotic(dps: int) -> Verdict:
    rows = _ladder_rows()
    from riemann_tre.effects.tre import M

    m = M("0.5", dps=30)
    with working_dps(30, guard=0):
        limits = {b: 2 * mpmath.exp(-mpmath.mpf(b)) for b in ("0.06", "0.5")}
        balls = {b: 2 * (-flint.arb(Fraction(b).numerator) / Fraction(b).denominator).exp()
                 for b in limits}
        shown = {b: ball(v, 6) for b, v in balls.items()}
        half_m = arb_of(m) / 2
        two_over_e = ball(2 / flint.arb(1).exp(), 4)
    text = "; ".join(f"b={b}, ab={ab}: sin(eps_S) e^(pi sqrt ab) = {r}"
                     for b, ab, _, _, _, r in rows if ab in ("1", "10", "100", "1000"))
    return Verdict("undecided", printed="eps ~ exp(-pi sqrt(ab))",
                   computed=text + "; limits 2 e^(-b) = " + ", ".join(
                       f"{shown[b]} (b = {b})" for b in limits),
                   tolerance="none: the paper does not say whether '~' (approximately) means a "
                             "ratio tending to 1, a bounded ratio or logarithmic equivalence; the "
                             "numbers are reported",
                   details="At c = 0, sin(eps_S) e^(pi sqrt ab) = e^(h(u_S)/2) tends to "
                           "e^(h2(0)/2) = 2 e^(-b) as a -> infinity (h2(0) = 2 ln 2 - 2b at "
                           "a = infinity, the closed form of h2, and h1 = 0 on the separatrix), "
                           "which the ladder meets to 4-6 digits at ab = 1000. So eps_S / "
                           "exp(-pi sqrt(ab)) tends to 2 e^(-b), not 1 (between 2/e = "
                           f"{two_over_e} and 2 for "
                           f"0 < b < 1); it stays within exp(+-M/2) = exp(+-{up(half_m, 4)}) "
                           "for every ab >= 1000 (thm1.limit's tail), and log eps_S / (-pi "
                           "sqrt ab) -> 1. Which of these the paper's '~' means decides the "
                           "verdict.",
                   corrected="At c = 0: eps_S = 2 e^(-b) e^(-pi sqrt(ab)) (1 + o(1)) as "
                             "a -> infinity (derived; the ladder agrees to 4-6 digits).",
                   evidence={"limits": {b: jball(v) for b, v in balls.items()}})


@claim("fig8.decrease", "Sup. Sec. VI, Fig. 8",
       "For c = 1e-9 and b = 0.0629, eps goes to zero when a increases.")
def fig8_decrease(dps: int) -> Verdict:
    from .claims_certified_flip import fig8_decrease as certified

    return certified(dps)


@claim("fig8.eps0", "Sup. Sec. VI, Fig. 8 caption",
       "c = 1e-9 and b = 0.0629 give eps0 = arcsin sqrt|c/b| = 1.26e-4.")
def fig8_eps0(dps: int) -> Verdict:
    from .claims_certified_flip import fig8_eps0 as certified

    return certified(dps)


@claim("fig8.eps_above_eps0", "Sup. Sec. VI, text of Fig. 8",
       "For c = 1e-9, b = 0.0629: eps > eps0 for a <= 120.")
def fig8_above(dps: int) -> Verdict:
    from .claims_certified_flip import fig8_above as certified

    return certified(dps)


_ = agree_digits, brief, OUTSIDE_FACTORS


@claim("sup3.h2_majorant_integral", "Sup. Sec. III",
       "int_u^1 (1 - sqrt(1-x))/(x sqrt(1-x)) dx = 2 ln(1 + sqrt(1-u)) <= 2 ln 2.")
def h2_majorant(dps: int) -> Verdict:
    return brief(sym.check_h2_majorant_integral())


@claim("sup3.h_prime_formula", "Sup. Sec. III",
       "h'(u) = 1/u - (1/sqrt(u(u + c/b))) (1 - bu)/sqrt((1-u)(1 + ub/a)).")
def h_prime_formula(dps: int) -> Verdict:
    return brief(sym.check_h_prime_formula())


@claim("sup3.t_function", "Sup. Sec. III, proof of Proposition 1",
       "t(u) = (1/u)(1 - (1-u)^(-1/2)) tends to -1/2 as u -> 0 and is strictly decreasing.")
def t_function(dps: int) -> Verdict:
    return brief(sym.check_t_limit_and_monotone())


@claim("sup3.r_equivalence", "Sup. Sec. III, proof of Proposition 1 (c > 0)",
       "r(u) = 1/u - 1/(sqrt(u(u + |c/b|)) sqrt(1-u)) satisfies r(u) <= 0 <=> "
       "u^2 + |c/b| u - |c/b| > 0 (as printed).")
def r_equivalence(dps: int) -> Verdict:
    v = brief(sym.check_r_sign_equivalence())
    if v.verdict == "fails":
        v.corrected = "r(u) <= 0 <=> u^2 + |c/b| u - |c/b| >= 0 (r < 0 <=> > 0)"
    return v


@claim("sup3.h1_intermediate_bound", "Sup. Sec. III (bound of h1)",
       "|int_u^1 (1/sqrt(x(x-beta)) - 1/x) dx| <= 2 ln((1 + sqrt(1+|beta|))/(1 + sqrt(1-|beta|))) "
       "<= 2 ln(1 + sqrt 2) for |beta| < u <= u0.")
def h1_intermediate(dps: int) -> Verdict:
    v = brief(sym.check_h1_intermediate_bound())
    if v.verdict == "fails":
        v.corrected = ("sup = 2 ln(1 + sqrt(1 - beta)) for beta > 0 and "
                       "2 ln((1 + sqrt 2)/(1 + sqrt(1 + |beta|))) for beta < 0; both are "
                       "below 2 ln(1 + sqrt 2), so the final bound survives.")
    return v


def _half_pi(x: float) -> str:
    """The odd multiple of pi/2 nearest to ``x``, as text (``-3 pi/2``, ``pi/2``)."""
    k = 2 * round(x / math.pi - 0.5) + 1
    return {1: "pi/2", -1: "-pi/2"}.get(k, f"{k} pi/2")


@claim("fig2.saddles_pi_apart", "Main text, Fig. 2",
       "In the reduced phase space two consecutive unstable fixed points are separated by pi "
       "(not 2 pi as for the pendulum); the separatrix c = 0 connects them.")
def saddles(dps: int) -> Verdict:
    import numpy as np

    from riemann_tre.mechanics.phase_space import fixed_points, separatrix

    a, b = printed.FIG2["a"], printed.FIG2["b"]
    fps = fixed_points(float(a), float(b), -2 * np.pi, 2 * np.pi)
    sad = [f.psi for f in fps if f.kind == "saddle"]
    gaps = np.diff(sad)
    v_end = separatrix(float(a), float(b), np.array(sad))
    ok = bool(np.allclose(gaps, np.pi, atol=1e-12) and np.allclose(v_end, 0, atol=1e-12))
    proof = sym.check_reduced_phase_space_saddles()
    # double-precision estimates: their distance to the proved positions pi/2 + k pi
    off = max(abs(Fraction(x) - Fraction(round(x / math.pi - 0.5) + Fraction(1, 2))
                  * Fraction(math.pi)) for x in sad) + Fraction(1, 10**15)  # pi as a double
    gap_off = max(abs(Fraction(float(g)) - Fraction(math.pi)) for g in gaps) + Fraction(1, 10**15)
    return Verdict(proof.verdict if ok else "fails", printed="pi",
                   computed=f"{proof.computed}; numerical cross-check (Fig. 2 body, double "
                            f"precision: estimates): saddles at "
                            f"{', '.join(_half_pi(x) for x in sad)} (doubles within {up(off)} of "
                            "these), "
                            f"gaps within {up(gap_off)} of pi, separatrix dpsi/dphi there "
                            f"at most {up(max(abs(Fraction(float(x))) for x in v_end))}",
                   tolerance="exact (symbolic); the cross-check in double precision (1e-12)",
                   details=proof.details[:1500] + " Cross-check: phase_space.fixed_points and "
                           "separatrix for the Fig. 2 body on psi in [-2 pi, 2 pi].",
                   region=proof.region)


@claim("sup6.symmetry_not_restrictive", "Main text before Eq. (2); Sup. Sec. VI, Fig. 7",
       "The symmetry hypothesis psi0 = -pi/2 + eps is not restrictive: a twist |Delta psi| = pi "
       "after Delta phi = 2 pi is reached from non-symmetric initial conditions too.")
def symmetry(dps: int) -> Verdict:
    import numpy as np

    from riemann_tre.mechanics.twist_map import twist_grid

    a, b = 12.54, 0.06
    rows, ok = [], True
    v = np.linspace(1e-4, 4.0, 40001)
    for name, psi0 in (("-pi/2 + 0.05", -np.pi / 2 + 0.05), ("-pi/2 + 0.3", -np.pi / 2 + 0.3),
                       ("-1", -1.0), ("-0.5", -0.5), ("0", 0.0)):
        d = np.abs(twist_grid(a, b, np.full_like(v, psi0), v)) - np.pi
        crossings = np.nonzero(np.sign(d[:-1]) * np.sign(d[1:]) < 0)[0]
        found = len(crossings) > 0
        ok &= found
        if found:
            i = crossings[0]
            # the grid points (doubles) rounded outwards
            rows.append(f"psi0 = {name}: |Delta psi| - pi changes sign at dpsi/dphi(0) in "
                        f"[{down(Fraction(float(v[i])), 5)}, {up(Fraction(float(v[i + 1])), 5)}]")
        else:
            rows.append(f"psi0 = {name}: no exact half-turn for dpsi/dphi(0) in (0, 4]")
    import sympy as sp

    from riemann_tre.certify.krawczyk import krawczyk
    from riemann_tre.symbolic.curve import a as sa
    from riemann_tre.symbolic.curve import b as sb
    from riemann_tre.symbolic.curve import c as sc
    from riemann_tre.symbolic.prover import prove_equal

    ps = sp.Symbol("psi", real=True)
    f = (1 - sb * sp.cos(ps) ** 2) / sp.sqrt((sa + sb * sp.cos(ps) ** 2) *
                                             (sc + sb * sp.cos(ps) ** 2))
    per = prove_equal(f.subs(ps, ps + sp.pi), f, label="f(psi + pi) = f(psi), f = dphi/dpsi")
    sol = krawczyk("dzhanibekov", {"a": "12.54", "b": "0.06", "N": 1}, dps=30)
    cert = sol.certificate().verify() == 0
    proved = ok and per.outcome == "proven" and cert
    return Verdict("proved" if proved else "evidence" if ok else "fails",
                   computed=f"{per.label}: {per.outcome}; c* with Delta phi(c*) = 2 pi: "
                            f"{ball(sol.ball)} (Krawczyk, certificate "
                            f"{'re-checked' if cert else 'REJECTED'}); numerical cross-check "
                            "(twist map, double precision: estimates): " + "; ".join(rows),
                   tolerance="exact: pi-periodicity by sympy, c* by a Krawczyk certificate; "
                             "the cross-check: a sign change of |Delta psi| - pi along the "
                             "initial rate",
                   details="Proof, racket (a = 12.54, b = 0.06): on a rotating trajectory "
                           "(c > 0) dphi/dpsi = f(psi) > 0 (Eq. 1), so a half-turn from any psi0 "
                           "takes Delta phi = int_{psi0}^{psi0 + pi} f = int_{-pi/2}^{pi/2} f "
                           "(f is pi-periodic), the Dzhanibekov Delta phi(c) of Eq. (6). At the "
                           "c* where that is 2 pi (Krawczyk: exists and is unique, Delta phi "
                           "decreasing in c) the trajectory from every psi0 with initial rate "
                           "dpsi/dphi = 1/f(psi0) turns psi by exactly pi in Delta phi = 2 pi: "
                           "every initial angle, not only psi0 = -pi/2 + eps. Cross-check: the "
                           "vectorised twist map (riemann_tre.mechanics.twist_map, double "
                           "precision, checked against DOP853 in its tests) finds the half-turn "
                           "at 5 initial angles among 40001 initial rates in [1e-4, 4].",
                   region={"body": "racket a = 12.54, b = 0.06", "psi0": "every angle"},
                   scope="the racket (a, b) = (12.54, 0.06)")


@claim("thm1.general_u0", "Main text after Theorem 1",
       "The statement holds for any u0 in ]0, 1[ with m replaced by M(u0).")
def general_u0(dps: int) -> Verdict:
    from .claims_certified import verdict_general_u0

    return verdict_general_u0()

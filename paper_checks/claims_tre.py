"""Theorem 1, Proposition 1 and the statements around Fig. 8 (main text; Sup. Sec. III, VI)."""

from __future__ import annotations

from collections import defaultdict

import mpmath

from riemann_tre import Parameters
from riemann_tre.claims import Verdict
from riemann_tre.core.errors import NoSolutionError
from riemann_tre.effects.tre import M, TwistSolution, twist_defect
from riemann_tre.hfunction.h import h_prime

from . import REGISTRY, printed
from . import symbolic as sym
from ._util import agree_digits, brief, s
from .formulas import bounds_at
from .grids import AB_LADDER, C_FACTORS, OUTSIDE_FACTORS, bodies, c_string, solve, threshold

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
    with mpmath.workdps(dps + 10):
        m = M("0.5", dps=mpmath.mp.dps).value
        ok = mpmath.nstr(m, 4) == printed.M_HALF
    return Verdict("evidence" if ok else "fails", printed=printed.M_HALF, computed=s(m, dps),
                   digits=dps, tolerance="the printed 4 significant digits")


@claim("thm1.existence_uniqueness", "Main text, Theorem 1; Sup. Sec. III, Proposition 1",
       "For |c| < b exp(-2 pi sqrt(ab) - m) and ab large enough, Delta phi(eps) = 2 pi has a "
       "unique solution eps_S, with u_S = sin^2 eps_S in (|c/b|, u0).")
def existence(dps: int) -> Verdict:
    rows: dict[str, bool] = defaultdict(lambda: True)
    missing = []
    for b, ab, _a, c, sol in _grid():
        ok = sol is not None and bounds_at(sol)["proposition1_interval"].holds
        rows[ab] = rows[ab] and ok
        if not ok:
            missing.append(f"(b={b}, ab={ab}, c={c})")
    thr = threshold([(ab, rows[ab]) for ab in AB_LADDER])
    return Verdict(
        "evidence" if thr is not None else "fails",
        computed=f"solution in (|c/b|, 1/2) for every grid point with ab >= {thr}",
        tolerance="certified root (Arb sign change); uniqueness from F' = -omega < 0",
        details=f"grid: b in {{0.06, 0.5, 0.9}}, ab in {AB_LADDER}, c/c_h in {C_FACTORS}. "
                "Uniqueness holds for every c with a solution because F is strictly decreasing "
                "on (max(0, beta), 1]. Failures below the threshold: "
                + (", ".join(missing[:6]) or "none"),
        evidence={"threshold_ab": thr})


@claim("thm1.lower_bound", "Main text, Theorem 1, Eq. (4)",
       "arcsin sqrt|c/b| < eps_S (as printed).")
def lower(dps: int) -> Verdict:
    ladder, ok = _by_ab("theorem1_lower")
    thr = threshold([(ab, ok[ab]) for ab in ladder])
    return Verdict("evidence" if thr is not None else "fails",
                   computed=f"holds on the grid for ab >= {thr}",
                   tolerance="exact comparison of certified values",
                   details="Grid of grids.py (inside the hypothesis).",
                   evidence={"threshold_ab": thr})


@claim("thm1.upper_bound", "Main text, Theorem 1, Eq. (4)",
       "eps_S < arcsin[exp(-pi sqrt(ab) - m/2)] (as printed).")
def upper(dps: int) -> Verdict:
    ladder, ok = _by_ab("theorem1_upper")
    thr = threshold([(ab, ok[ab]) for ab in ladder])
    # the ratio sin(eps_S) / exp(-pi sqrt(ab)) shows which sign of m/2 is right
    ratios = []
    for b, _ab, a, _c, sol in _grid(("0",)):
        if sol is not None:
            with mpmath.workdps(30):
                r = mpmath.sin(sol.epsilon.value) * mpmath.exp(mpmath.pi * mpmath.sqrt(
                    mpmath.mpf(a) * mpmath.mpf(b)))
            ratios.append(r)
    with mpmath.workdps(30):
        m = M("0.5", dps=mpmath.mp.dps).value
        lo, hi = min(ratios), max(ratios)
        corrected_ok = all(mpmath.exp(-m / 2) < r < mpmath.exp(m / 2) for r in ratios)
    symb = sym.check_theorem1_upper_bound()
    return Verdict(
        "fails" if thr is None else "evidence",
        printed="eps_S < arcsin exp(-pi sqrt(ab) - m/2)",
        computed=f"violated at every grid point (threshold: {thr}); sin(eps_S) e^(pi sqrt(ab)) "
                 f"ranges over [{s(lo, 5)}, {s(hi, 5)}] while e^(-m/2) = {s(mpmath.exp(-m/2), 5)}",
        tolerance="exact comparison of certified values",
        details="Proposition 1 gives u_S < exp(-2 pi sqrt(ab) + M), i.e. sin eps_S < "
                "exp(-pi sqrt(ab) + M/2): the sign of m/2 in Theorem 1 is inverted. "
                f"sympy: {symb.evidence['outcome']}. Corrected bound holds on the whole c = 0 "
                "column: "
                f"{corrected_ok}.",
        corrected="arcsin sqrt|c/b| < eps_S < arcsin[exp(-pi sqrt(ab) + m/2)]",
        evidence={"ratio_min": lo, "ratio_max": hi})


@claim("prop1.bounds", "Sup. Sec. III, Proposition 1",
       "|c/b| < u_S < exp(-2 pi sqrt(ab) + M(u0)) (u0 = 1/2).")
def prop_bounds(dps: int) -> Verdict:
    ladder, ok_lo = _by_ab("proposition1_lower")
    _, ok_hi = _by_ab("proposition1_upper")
    thr = threshold([(ab, ok_lo[ab] and ok_hi[ab]) for ab in ladder])
    return Verdict("evidence" if thr is not None else "fails",
                   computed=f"both bounds hold on the grid for ab >= {thr}",
                   tolerance="exact comparison of certified values",
                   details="Grid of grids.py.", evidence={"threshold_ab": thr})


@claim("prop1.fixed_point_inequality", "Sup. Sec. III, proof of Proposition 1, (inequality)",
       "exp(-2 pi sqrt(ab) - M(u0)) < f(u) < exp(-2 pi sqrt(ab) + M(u0)); in particular u_S "
       "lies in that interval.")
def fixed_point(dps: int) -> Verdict:
    worst_lo, worst_hi, bad = mpmath.inf, mpmath.inf, []
    for b, ab, a, c, sol in _grid():
        if sol is None:
            continue
        with mpmath.workdps(30):
            sab = mpmath.sqrt(mpmath.mpf(a) * mpmath.mpf(b))
            h = mpmath.log(sol.u.value) + 2 * mpmath.pi * sab  # u_S = f(u_S) = e^{-2pi sab + h}
            Mv = M("0.5", dps=mpmath.mp.dps).value
            worst_lo, worst_hi = min(worst_lo, h + Mv), min(worst_hi, Mv - h)
            if not -Mv < h < Mv:
                bad.append((b, ab, c))
    return Verdict("evidence" if not bad else "fails",
                   computed=f"h(u_S) = ln u_S + 2 pi sqrt(ab) in (-M, M): margins "
                            f"{s(worst_lo, 4)} (lower), {s(worst_hi, 4)} (upper)",
                   tolerance="exact comparison", details=f"violations: {bad[:5]}")


@claim("prop1.proof_hprime_le_minus_half", "Sup. Sec. III, proof of Proposition 1 (c <= 0)",
       "For c <= 0, h'(u) <= (1/u)(1 - (1-bu)/sqrt((1-u)(1+ub/a))) <= t(u), hence h'(u) <= -1/2 "
       "on (|c/b|, u0).")
def hprime(dps: int) -> Verdict:
    symb = sym.check_h_prime_t_bound()
    rows = []
    worst = None
    for a, b in (("12.54", "0.06"), ("200", "0.5"), ("2000", "0.5")):
        with mpmath.workdps(30):
            aa, bb = mpmath.mpf(a), mpmath.mpf(b)
            lim = bb - mpmath.mpf(1) / 2 + bb / (2 * aa)  # h'(0+) for c = 0 (exact limit)
            hp = h_prime(Parameters(a, b, 0), "1e-12", dps=30).value  # h' for c = 0
        rows.append(f"(a,b)=({a},{b}), c=0: h'(1e-12) = {s(hp, 8)} (limit b - 1/2 + b/2a = "
                    f"{s(lim, 8)})")
        worst = hp if worst is None else max(worst, hp)
    fails = worst is not None and worst > -mpmath.mpf(1) / 2
    return Verdict("fails" if fails or symb.verdict == "fails" else "evidence",
                   printed="h'(u) <= -1/2", computed="; ".join(rows),
                   tolerance="sign of h'(u) + 1/2 at 30 digits",
                   details=f"sympy on the middle inequality: {symb.evidence['outcome']}. The step "
                           "(1/u)(1 - K) <= t(u) is reversed: K < (1-u)^(-1/2). "
                           "Uniqueness survives: F is strictly decreasing (see "
                           "prop1.uniqueness).",
                   corrected="h'(u) <= b - 1/2 + b/(2a) + O(u) near 0; uniqueness follows from "
                             "F' = -omega < 0 instead.")


@claim("prop1.uniqueness", "Sup. Sec. III, Proposition 1 (uniqueness, c <= 0 and c > 0)",
       "The solution u_S of F(u) = 2 pi in (|c/b|, u0) is unique (c <= 0 and c > 0).")
def uniqueness(dps: int) -> Verdict:
    # F is strictly decreasing; check the sign of F' = -omega on a log grid of every body.
    worst = mpmath.inf
    from riemann_tre.core.numbers import arb_to_mpf
    from riemann_tre.core.precision import working_dps
    from riemann_tre.integrals.carlson import omega_density_arb

    count = 0
    for b, _ab, a, c, sol in _grid():
        if sol is None:
            continue
        p = Parameters(a, b, c)
        with working_dps(20):
            lo = max(abs(p.beta), mpmath.mpf(10) ** -300)
            for k in range(1, 40):
                u = lo * (mpmath.mpf("0.5") / lo) ** (mpmath.mpf(k) / 40)
                d = arb_to_mpf(omega_density_arb(p, u))[0]
                worst = min(worst, d)
                count += 1
    return Verdict("evidence" if worst > 0 else "fails",
                   computed=f"min of the omega density over {count} grid points: {s(worst, 5)} "
                            "> 0",
                   tolerance="positivity", details="F' = -(1-bu)/(b sqrt(P(u))) < 0 on "
                   "(max(0, beta), 1) since 1 - bu > 0 and P > 0 there: strict monotonicity "
                   "gives uniqueness directly.")


@claim("thm1.limit", "Main text, Theorem 1",
       "lim_{ab -> infinity} eps_S(a, b, c) = 0; the twist defect evolves as "
       "eps ~ exp(-sqrt(ab) Delta phi / 2) = exp(-pi sqrt(ab)).")
def limit(dps: int) -> Verdict:
    rows, ok = [], True
    for bv in ("0.06", "0.5"):
        prev = None
        for ab in AB_LADDER:
            with mpmath.workdps(40):
                a = mpmath.nstr(mpmath.mpf(ab) / mpmath.mpf(bv), 30)
            sol = solve(a, bv, "0", GRID_DPS)
            assert sol is not None
            with mpmath.workdps(30):
                e = sol.epsilon.value
                scaled = mpmath.sin(e) * mpmath.exp(mpmath.pi * mpmath.sqrt(mpmath.mpf(ab)))
            if prev is not None:
                ok &= e < prev
            prev = e
            rows.append(f"b={bv}, ab={ab}: eps_S = {s(e, 6)}, sin(eps_S) e^(pi sqrt ab) = "
                        f"{s(scaled, 6)}")
    return Verdict("evidence" if ok else "fails", computed="; ".join(rows[-4:]),
                   tolerance="strict decrease along the ladder; bounded scaled defect",
                   details="c = 0. " + " | ".join(rows))


@claim("fig8.decrease", "Sup. Sec. VI, Fig. 8",
       "For c = 1e-9 and b = 0.0629, eps goes to zero when a increases.")
def fig8_decrease(dps: int) -> Verdict:
    vals, none = [], []
    for a in ("10", "20", "40", "80", "120", "160", "200", "240"):
        try:
            sol = twist_defect(Parameters(a, printed.FIG8["b"], printed.FIG8["c"]), dps=GRID_DPS)
        except NoSolutionError:
            none.append(a)
            continue
        vals.append((a, sol.epsilon.value, sol.region))
    dec = all(x[1] > y[1] for x, y in zip(vals, vals[1:]))
    return Verdict("evidence" if dec else "fails",
                   computed=", ".join(f"a={a}: {s(e, 5)} ({r})" for a, e, r in vals)
                   + (f"; no solution at a = {', '.join(none)}" if none else ""),
                   tolerance="strict decrease of certified values",
                   details="For c > 0 the largest precession F(0) decreases like "
                           "ln(4b/c)/sqrt(ab); beyond some a no symmetric twist reaches 2 pi, "
                           "so the curve of Fig. 8 ends there.")


@claim("fig8.eps0", "Sup. Sec. VI, Fig. 8 caption",
       "c = 1e-9 and b = 0.0629 give eps0 = arcsin sqrt|c/b| = 1.26e-4.")
def fig8_eps0(dps: int) -> Verdict:
    with mpmath.workdps(dps + 10):
        e0 = mpmath.asin(mpmath.sqrt(mpmath.mpf(printed.FIG8["c"]) / mpmath.mpf(printed.FIG8["b"])))
    ok = mpmath.nstr(e0, 3) == mpmath.nstr(mpmath.mpf(printed.FIG8["eps0"]), 3)
    return Verdict("evidence" if ok else "fails", printed=printed.FIG8["eps0"], computed=s(e0, dps),
                   digits=dps, tolerance="the 3 printed significant digits")


@claim("fig8.eps_above_eps0", "Sup. Sec. VI, text of Fig. 8",
       "For c = 1e-9, b = 0.0629: eps > eps0 for a <= 120.")
def fig8_above(dps: int) -> Verdict:
    b, c = printed.FIG8["b"], printed.FIG8["c"]

    def margin(a: mpmath.mpf) -> mpmath.mpf:
        try:
            sol = twist_defect(Parameters(mpmath.nstr(a, 25), b, c), dps=GRID_DPS)
        except NoSolutionError:
            return mpmath.mpf(-1)  # no twist at all: certainly not eps > eps0
        with mpmath.workdps(30):
            return sol.u.value - mpmath.mpf(c) / mpmath.mpf(b)

    with mpmath.workdps(30):
        grid = [mpmath.mpf(x) for x in ("5", "10", "30", "60", "90", "120")]
        ok = all(margin(a) > 0 for a in grid)
        lo, hi = mpmath.mpf(120), mpmath.mpf(1000)
        if margin(hi) < 0 < margin(lo):
            for _ in range(40):
                mid = (lo + hi) / 2
                lo, hi = (mid, hi) if margin(mid) > 0 else (lo, mid)
            crossing = s((lo + hi) / 2, 8)
        else:
            crossing = "not in (120, 1000)"
    return Verdict("evidence" if ok else "fails", printed="eps > eps0 for a <= 120",
                   computed=f"eps > eps0 on a in {{5, ..., 120}}: {ok}; eps = eps0 at a = "
                            f"{crossing}",
                   tolerance="sign of the certified u_S - |c/b|",
                   details="Bisection on a of the region of the certified solution.",
                   evidence={"crossing_a": crossing})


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
    return Verdict("evidence" if ok else "fails", printed="pi",
                   computed=f"saddles at {[round(x, 6) for x in sad]}, gaps {gaps.tolist()}, "
                            f"separatrix dpsi/dphi there {v_end.tolist()}",
                   tolerance="1e-12 (double precision)",
                   details="Fixed points of Eq. (1): dpsi/dphi = 0 with c = 0 at "
                           "psi = pi/2 + k pi.")


@claim("sup6.symmetry_not_restrictive", "Main text before Eq. (2); Sup. Sec. VI, Fig. 7",
       "The symmetry hypothesis psi0 = -pi/2 + eps is not restrictive: a twist |Delta psi| = pi "
       "after Delta phi = 2 pi is reached from non-symmetric initial conditions too.")
def symmetry(dps: int) -> Verdict:
    import numpy as np

    from riemann_tre.mechanics.twist_map import twist_grid

    a, b = 12.54, 0.06
    rows, ok = [], True
    v = np.linspace(1e-4, 4.0, 40001)
    for psi0 in (-np.pi / 2 + 0.05, -np.pi / 2 + 0.3, -1.0, -0.5, 0.0):
        d = np.abs(twist_grid(a, b, np.full_like(v, psi0), v)) - np.pi
        crossings = np.nonzero(np.sign(d[:-1]) * np.sign(d[1:]) < 0)[0]
        found = len(crossings) > 0
        ok &= found
        if found:
            i = crossings[0]
            rows.append(f"psi0 = {psi0:.4f}: |Delta psi| - pi changes sign at dpsi/dphi(0) in "
                        f"[{v[i]:.5f}, {v[i + 1]:.5f}]")
        else:
            rows.append(f"psi0 = {psi0:.4f}: no exact half-turn for dpsi/dphi(0) in (0, 4]")
    return Verdict("evidence" if ok else "fails", computed="; ".join(rows),
                   tolerance="a sign change of |Delta psi| - pi along the initial rate (the twist"
                             " is continuous in it, so an exact half-turn exists in between)",
                   details="Racket (a = 12.54, b = 0.06), vectorised twist map"
                           " (riemann_tre.mechanics.twist_map,"
                           " checked against DOP853 in its tests).")


@claim("thm1.general_u0", "Main text after Theorem 1",
       "The statement holds for any u0 in ]0, 1[ with m replaced by M(u0).")
def general_u0(dps: int) -> Verdict:
    from paper_checks.formulas import paper_bounds

    rows, bad = [], []
    for u0 in ("0.1", "0.9"):
        for b, ab, a, c, sol in _grid():
            if sol is None:
                continue
            p = Parameters(a, b, c)
            with mpmath.workdps(30):
                bd = paper_bounds(p, sol.u.value, sol.epsilon.value, u0)
            if bd["proposition1_hypothesis"].holds:
                for key in ("proposition1_lower", "proposition1_upper", "proposition1_interval"):
                    if not bd[key].holds:
                        bad.append((u0, b, ab, key))
        rows.append(f"u0 = {u0}: {sum(1 for x in bad if x[0] == u0)} violations")
    worst = max((float(x[2]) for x in bad), default=None)
    thr = threshold([(ab, worst is None or float(ab) > worst) for ab in AB_LADDER])
    return Verdict("evidence" if thr is not None else "fails",
                   computed="; ".join(rows) + f"; all bounds hold for ab >= {thr}",
                   tolerance="exact comparison of certified values",
                   details="Proposition 1's bounds with M(u0) for u0 = 0.1 and 0.9 on the grid of "
                           "grids.py (points inside the hypothesis |c| < b e^{-2 pi sqrt(ab) - "
                           "M(u0)}); violations only below the threshold.",
                   evidence={"violations": bad[:10]})

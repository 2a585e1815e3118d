"""Main text from Eq. (2) to Eq. (5) and Sup. Sec. III: the surface, its cycles and residues."""

from __future__ import annotations

import mpmath

from riemann_tre import Parameters
from riemann_tre.claims import Verdict, VerdictKind
from riemann_tre.core.precision import working_dps
from riemann_tre.effects.deltaphi import delta_phi, delta_phi_eq2
from riemann_tre.geometry.cycles import delta_tilde
from riemann_tre.geometry.paths import Circle
from riemann_tre.integrals.monodromy import c_loop, c_loop_arb, u_loop, u_loop_arb
from riemann_tre.integrals.periods import chain_period, delta_period
from riemann_tre.integrals.quadrature import dx_over_x, integrate, omega
from riemann_tre.integrals.residues import residue_at_pole, residue_at_pole_exact

from . import REGISTRY
from . import symbolic as sym
from ._util import agree_digits, brief, est, pm, res, up

claim = REGISTRY.claim
RACKET = ("12.54", "0.06")


@claim("eq3.change_of_variables", "Main text, Eq. (2)-(3)",
       "With x = cos^2 psi, Delta phi(eps) of Eq. (2) equals int_{sin^2 eps}^1 omega.")
def eq2_eq3(dps: int) -> Verdict:
    cases = [(*RACKET, c, e) for c in ("-0.001", "0.001") for e in ("0.2", "0.6")] + [
        ("2.92", "0.0972", "0.01", "0.05"), ("1.11", "0.31", "-0.2", "1.2")]
    worst, rows = 10**9, []
    for a, b, c, e in cases:
        p = Parameters(a, b, c)
        x = delta_phi(p, e, dps=dps)
        y = delta_phi_eq2(p, e, dps=dps)
        d = agree_digits(x.value, y.value, cap=dps + 10)  # both at dps + 10 digits
        worst = min(worst, d)
        rows.append(f"(a,b,c,eps)=({a},{b},{c},{e}): {res(x)}, {d} digits")
    symb = sym.check_change_of_variables()
    ok = worst >= dps and symb.verdict == "proved"
    return Verdict("proved" if ok else "fails", computed="; ".join(rows), digits=worst,
                   tolerance="exact (symbolic): the sympy change of variables x = cos^2 psi "
                             f"(|dx/dpsi|, the integrand, parity, the limits); cross-checked to "
                             f"the requested {dps} digits by two independent methods (psi "
                             "quadrature of Eq. 2; Carlson/Arb for Eq. 3)",
                   region={"a": ["0", "inf"], "b": ["0", "inf"],
                           "c + b cos^2 psi": "> 0 on the path (real integrand of Eq. 2)",
                           "psi": ["-pi/2 + eps", "pi/2 - eps"]},
                   details=f"sympy: {symb.evidence['outcome']}. A proof, not a sample: the "
                           "integrand identity is reduced to 0 with a, b, t = tan psi, "
                           "w = c/b + cos^2 psi free positive symbols (symbolic."
                           "check_change_of_variables), which covers both signs of c. "
                           f"Numerical cross-check at {len(cases)} points (a, b, c, eps): "
                           "racket c = +-0.001, eps = 0.2, 0.6; wing nut; (1.11, 0.31, -0.2, 1.2).")


@claim("main.residue", "Main text, after Fig. 3",
       "In the limit c -> 0, beta and 0 merge into a pole of omega whose residue gives the "
       "logarithm: Res_{x=0} omega = 1/sqrt(ab).")
def residue(dps: int) -> Verdict:
    exact = residue_at_pole_exact()
    rows, worst = [], 10**9
    for a, b in (RACKET, ("2.92", "0.0972"), ("100", "0.5")):
        p = Parameters(a, b, 0)
        r = residue_at_pole(p, dps=dps)
        with working_dps(dps):
            ref = 1 / p.sqrt_ab
            d = agree_digits(mpmath.re(r.value), ref, cap=dps + 10)
            worst = min(worst, d)
        rows.append(f"(a,b)=({a},{b}): {res(r, 15, real=True)} vs 1/sqrt(ab), {d} digits")
    ok = str(exact) == "1/(sqrt(a)*sqrt(b))" and worst >= dps
    return Verdict("proved" if ok else "fails", printed="1/sqrt(ab)",
                   computed=f"sympy: {exact}; numeric: " + "; ".join(rows), digits=worst,
                   tolerance="exact (symbolic): sympy residue at x = 0 of omega at c = 0 with a, "
                             f"b free positive symbols; cross-checked to {dps} digits by the "
                             "circle integral (periodic trapezoid)",
                   region={"a": ["0", "inf"], "b": ["0", "inf"], "c": ["0", "0"]},
                   details="Upper sheet: the branch with sqrt((1-x)(x-alpha)) > 0 at 0. At c = 0, "
                           "beta = -c/b = 0 and omega = (1 - bx) dx/(b x sqrt((1-x)(x-alpha))) "
                           "has a simple pole at 0; its residue is computed exactly by sympy "
                           "for all a, b > 0 (a proof, not a sample). Numerical cross-check at "
                           "(a, b) = racket, wing nut, (100, 0.5).")


@claim("main.two_branch_antiderivative", "Main text, heuristic proof of Theorem 1",
       "int_u^1 dx/sqrt(x(x - beta)) = 2 ln(sqrt(x - beta) + sqrt(x)) |_{x=u}^1.")
def two_branch_antiderivative(dps: int) -> Verdict:
    return brief(sym.check_antiderivative())


@claim("main.two_branch_identity", "Main text and Sup. Sec. III",
       "int_u^1 [1/sqrt(x(x-beta)) - 1/x] dx = 2 ln((1 + sqrt(1-beta))/(1 + sqrt(1-beta/u))), "
       "a bounded function of u for |beta| < u < 1.")
def two_branch_identity(dps: int) -> Verdict:
    return brief(sym.check_two_branch_identity())


@claim("main.dx_over_x_period", "Main text, heuristic proof",
       "Using the pole at infinity, (1/(2 pi i)) int_delta dx/x = 1.")
def dx_over_x_period(dps: int) -> Verdict:
    import sympy as sp

    # dx/x has no square root: its integral over delta depends only on the projection of
    # delta to the x-plane, a counter-clockwise loop once round beta and 0 (and not round 1,
    # alpha). Poles of dx/x: x = 0 and x = infinity (t = 1/x: dx/x = -dt/t).
    xs, ts = sp.symbols("x t")
    res0 = sp.residue(1 / xs, xs, 0)
    res_inf = sp.residue(-1 / ts**2 * (1 / (1 / ts)), ts, 0)
    exact_ok = res0 == 1 and res_inf == -1 and res0 + res_inf == 0
    p = Parameters(*RACKET, "0.001")
    r = integrate(p, dx_over_x(), Circle(0, "0.5"), dps=dps)
    with working_dps(dps):
        v = r.value / (2j * mpmath.pi)
        d = agree_digits(mpmath.re(v), 1, cap=dps + 10)
        # r's error over 2 pi, and the rounding of the division at dps + 10 digits
        v_err = r.error / (2 * mpmath.pi) + abs(v) * mpmath.mpf(10) ** (-dps - 8)
    ok = exact_ok and d >= dps and abs(mpmath.im(v)) < mpmath.mpf(10) ** -dps
    return Verdict("proved" if ok else "fails", printed="1",
                   computed=(est if not r.rigorous else pm)(v, v_err, 15), digits=d,
                   evidence={"residue_0": str(res0), "residue_infinity": str(res_inf)},
                   tolerance="exact (symbolic): sympy residues of dx/x at 0 and at infinity; "
                             f"cross-checked to {dps} digits (tanh-sinh on the circle |x| = 1/2)",
                   region={"a": ["0", "inf"], "b": ["0", "inf"], "c": "any (dx/x does not "
                           "depend on a, b, c)"},
                   details="delta: counter-clockwise circle around beta and 0. A proof, not a "
                           "sample: dx/x is single-valued on the x-plane, so int_delta dx/x = "
                           f"2 pi i Res_0 = -2 pi i Res_inf (sympy: {res0} and {res_inf}) for "
                           "every a, b, c; the numerical circle integral at the racket (c = "
                           "0.001), printed above, is a cross-check.")


@claim("main.picard_lefschetz_u_loop", "Main text, after Fig. 3; Sup. Sec. III",
       "When x = u performs a loop along delta, gamma is deformed to itself plus delta "
       "(Picard-Lefschetz); F + k ln u with k = (1/(2 pi i)) int_delta omega is single-valued.")
def pl_u_loop(dps: int) -> Verdict:
    rows, worst, certified = [], 10**9, True
    for c, r in (("0.001", "0.3"), ("-0.001", "0.3"), ("1e-8", "0.01")):
        p = Parameters(*RACKET, c)
        out = u_loop(p, r, dps=dps)  # mpmath, sheet tracking: the cross-check
        jump = u_loop_arb(p, r, dps=dps)  # Arb, closed-form continuation: the enclosure
        per = delta_period(p, dps=dps)  # Arb, Carlson: rigorous
        with working_dps(dps):
            d = agree_digits(-out.jump, out.period, cap=dps + 10)
            lr = abs(out.log_return)
            lr_err = out.error + per.error  # the quadrature's estimate and k's bound
            tol = jump.error + per.error
            same = abs(jump.value + per.value) <= tol  # jump = -period within the enclosures
            other = abs(jump.value - per.value) > tol  # jump = +period excluded (certified)
        certified &= bool(same and other)
        worst = min(worst, d)
        rows.append(f"c={c}, r={r}: jump (Arb) = {res(jump)}, "
                    f"-period = {pm(-per.value, per.error)} (|jump + period| <= {up(tol)}, "
                    f"|jump - period| = {pm(abs(jump.value - per.value), tol, 4)}); "
                    f"sheet-tracking quadrature {d} digits, |F + k ln u return| = "
                    f"{est(lr, lr_err, 3)}")
    ok = worst >= dps - 2
    return Verdict("proved" if ok and certified else "evidence" if ok else "fails",
                   computed="; ".join(rows), digits=worst,
                   tolerance="exact: Cauchy's theorem (details); the orientation by Arb "
                             "enclosures (the jump meets minus the period and excludes plus "
                             f"it); the cross-check: {dps - 2} digits of the sheet-tracking "
                             "quadrature",
                   region={"bodies": "every a > 0, 0 < b < 1, c != 0",
                           "loop": "|x| = r, |beta| < r < min(1, |alpha|)",
                           "orientation checked": "racket, c = +-0.001 (r = 0.3), 1e-8 (r = 0.01)"},
                   details="F(u e^{2 pi i}) - F(u) = -int_delta omega for the counter-clockwise "
                           "delta, i.e. gamma -> gamma + delta with delta oriented clockwise "
                           "(the text does not fix the orientation). Proof: on |x| = r with "
                           "|beta| < r < min(1, |alpha|), sqrt(x(x - beta)) = x sqrt(1 - "
                           "beta/x) and sqrt((1-x)(x-alpha)) are holomorphic in the annulus "
                           "between the loop and the cut [beta, 0] (principal roots of numbers "
                           "of positive real part), so omega is single-valued there: the loop "
                           "is a closed cycle homologous to delta and, by Cauchy's theorem, the "
                           "jump -int_loop omega equals -int_delta omega exactly; then "
                           "F + k ln u returns, k = (1/(2 pi i)) int_delta omega. The numbers "
                           "fix the orientation: the certified jump (acb.integral of the "
                           "closed-form continuation, integrals.monodromy.u_loop_arb) lies "
                           "within the enclosures of -period and is separated from +period. "
                           "At 3 points (racket; c = +-0.001 with loop radius 0.3, c = 1e-8 with "
                           "radius 0.01).")


@claim("main.delta_tilde_zero", "Main text and Sup. Sec. III, Lemma",
       "For u < |beta| the cycle delta-tilde winds twice around x = 0 only and "
       "int_{delta-tilde} omega = 0.")
def delta_tilde_zero(dps: int) -> Verdict:
    rows, worst = [], mpmath.mpf(0)
    for a, b, c, u in ((*RACKET, "0.01", "0.05"), ("2.92", "0.0972", "0.05", "0.2")):
        p = Parameters(a, b, c)
        r = chain_period(p, delta_tilde(p, u), dps=dps)
        one = integrate(p, omega(p), Circle(0, u), dps=dps)
        with working_dps(dps):
            worst = max(worst, abs(r.value) / abs(one.value))
        two = (pm if r.rigorous else est)(abs(r.value), r.error, 3)
        rows.append(f"({a},{b},{c}), u={u}: two turns {two}, one turn "
                    f"{res(one, 10)} (ends on sheet {one.extra['end_sheet']})")
    ok = worst < mpmath.mpf(10) ** (-dps)
    proof = sym.check_delta_tilde_zero()
    v = proof.verdict if ok else "fails"  # the numbers can only refute the proof
    return Verdict(v, printed="0",
                   computed=f"{proof.computed}; numerical cross-check: " + "; ".join(rows),
                   tolerance="exact (symbolic) for the proof; the cross-check: |two-turn "
                             f"integral| < 1e-{dps} x |one-turn integral|",
                   details=proof.details[:1500] + " Cross-check by quadrature with sheet "
                           "tracking: one turn ends on the lower sheet (not closed); two turns "
                           "close, at 2 points (racket c = 0.01, u = 0.05; wing nut c = 0.05, "
                           "u = 0.2).", region=proof.region)


@claim("sup3.lemma", "Sup. Sec. III, Lemma",
       "For u < |beta| (c > 0), F(v^2) = k(v) is holomorphic on |v| < sqrt|beta|: no logarithmic "
       "jump, k(v e^{2 pi i}) = k(v), and k(0) = int_0^1 omega is finite.")
def lemma(dps: int) -> Verdict:
    p = Parameters(*RACKET, "0.01")
    rows, ok = [], True
    one = u_loop(p, "0.05", turns=1, dps=dps)
    two = u_loop(p, "0.05", turns=2, dps=dps)
    small = u_loop(p, "0.0005", turns=1, dps=dps)
    with working_dps(dps):
        ok &= agree_digits(one.jump, one.closed_form) >= dps - 2
        ok &= abs(two.jump) < mpmath.mpf(10) ** (-dps + 2)
        ratio = abs(small.jump) / abs(one.jump)
        ok &= ratio < mpmath.mpf("0.2")  # jump -> 0 like sqrt(r): no constant log jump
        # first order in the two relative errors, doubled (they are estimates, << 1)
        ratio_err = 2 * ratio * (small.error / abs(small.jump) + one.error / abs(one.jump))
    rows.append(f"one turn (r=0.05): jump {est(one.jump, one.error)} = 2(F(0) - F(r)) "
                f"{pm(one.closed_form, one.closed_form_error)}; two turns: "
                f"{est(abs(two.jump), two.error, 3)}; one turn at r = 0.0005: "
                f"{est(small.jump, small.error, 6)} (ratio {est(ratio, ratio_err, 4)}, "
                f"sqrt(1/100) = 0.1)")
    proof = sym.check_lemma_k_holomorphic()
    return Verdict(proof.verdict if ok else "fails",
                   computed=f"{proof.computed}; numerical cross-check (racket, c = 0.01 < b): "
                            + " ".join(rows),
                   tolerance="exact (symbolic); the cross-check: "
                             f"{dps - 2} digits against closed forms, the one-turn jump "
                             "shrinking like sqrt(r) (ratio < 0.2 for r / 100)",
                   details=proof.details[:1500] + " The cross-check: k(v) = F(v^2), v once "
                           "round <=> u twice round, which returns; at loop radii r = 0.05, "
                           "0.0005.",
                   corrected="For 0 < c <= b (|beta| <= 1) there is a holomorphic k on "
                             "|v| < sqrt|beta| with F(v^2) = k(v); for b < c < a the disc "
                             "contains the branch point v = 1 and no such k exists (on "
                             "|v| < min(sqrt|beta|, 1) it does).",
                   region={"c": ["0", "b"], "note": "the statement's c > 0 fails for b < c < a"})


@claim("main.period_limit", "Main text, after Fig. 3",
       "As c -> 0 the period int_delta omega tends to 2 pi i / sqrt(ab) (residue formula).")
def period_limit(dps: int) -> Verdict:
    from riemann_tre.integrals.periods import delta_period_uniform

    rows, rates = [], []
    for c in ("1e-2", "1e-4", "1e-8", "1e-16"):
        p = Parameters(*RACKET, c)
        per = delta_period(p, dps=dps)
        with working_dps(dps):
            lim = 2j * mpmath.pi / p.sqrt_ab
            diff = abs(per.value - lim)
            # the period's bound and the rounding of lim and |.| at dps + 10 digits
            diff_err = per.error + abs(lim) * mpmath.mpf(10) ** (-dps - 8)
            rates.append(diff / p.c)
            rate_err = diff_err / p.c + rates[-1] * mpmath.mpf(10) ** (-dps - 8)
        rows.append(f"c={c}: |diff| = {pm(diff, diff_err, 4)}, |diff|/c = "
                    f"{pm(rates[-1], rate_err, 6)}")
    with working_dps(30, guard=0):
        ok = abs(rates[-1] / rates[-2] - 1) < mpmath.mpf("1e-3") and rates[-1] < 100
    exact = residue_at_pole_exact()
    bounds, shrink = [], True
    for B in ("1e-4", "1e-8", "1e-16"):
        u = delta_period_uniform(*RACKET, B, dps=dps)
        with working_dps(dps):
            sup = abs(u.value - 2j * mpmath.pi / Parameters(*RACKET, 0).sqrt_ab) + u.error
            shrink &= bool(sup < 100 * mpmath.mpf(B))
            sup *= 1 + mpmath.mpf(10) ** (-dps - 8)  # the rounding at dps + 10 digits, upwards
            per_b = sup / mpmath.mpf(B) * (1 + mpmath.mpf(10) ** (-dps - 8))
        bounds.append(f"|c/b| <= {B}: sup |period - 2 pi i/sqrt(ab)| <= {up(sup)} "
                      f"({up(per_b, 4)} |c/b|)")
    proved = ok and shrink and str(exact) == "1/(sqrt(a)*sqrt(b))"
    return Verdict("proved" if proved else "evidence" if ok else "fails",
                   printed="2 pi i/sqrt(ab)",
                   computed=f"residue (sympy): {exact}; certified uniform bounds (racket): "
                            + "; ".join(bounds) + "; cross-check, Carlson closed form 2iS: "
                            + "; ".join(rows),
                   tolerance="exact: continuity and the residue theorem (details); the "
                             "uniform bounds are Arb enclosures over whole ranges of c, c = 0 "
                             "included",
                   details="On the fixed circle |x| = rho = min(1, |alpha|)/2, omega = (1 - bx) "
                           "dx/(b x sqrt(1 - beta/x) sqrt((1-x)(x-alpha))) is continuous in "
                           "(beta, x) for |beta| <= rho/2 (principal roots of numbers of "
                           "positive real part), so int_delta omega over that circle is "
                           "continuous in c at 0, where it is 2 pi i Res_{x=0} omega = 2 pi i/"
                           "sqrt(ab) (the residue by sympy for all a, b > 0, main.residue). "
                           "Hence the limit, for every body. The certified enclosures "
                           "(integrals.periods.delta_period_uniform: one acb.integral with beta "
                           "a ball) bound the approach on whole ranges of c for the racket: "
                           "linear in c, with constant below 27.",
                   region={"a": ["0", "inf"], "b": ["0", "1"], "c": "-> 0"})


@claim("ext.picard_lefschetz_c_loop", "Main text, Picard-Lefschetz (extension)",
       "Turning c once around 0 acts on the periods (delta, sigma) by an integer matrix given "
       "by the Picard-Lefschetz formula with the intersection numbers of the cycles.")
def pl_c_loop(dps: int) -> Verdict:
    import sympy as sp

    from riemann_tre.symbolic.prover import prove_equal

    sv, b0, tv, rv = sp.symbols("s beta0 t rho", real=True)
    turn = sp.exp(2 * sp.pi * sp.I * tv)
    ray = prove_equal((sv * turn) * (sv * turn - b0 * turn), sv * (sv - b0) * turn**2,
                      label="x(x - beta(t)) = s(s - beta0) e^{4 pi i t} on the ray "
                            "x = s e^{2 pi i t}")
    arc = prove_equal((rv * turn) ** 2 * (1 - b0 * turn / (rv * turn)),
                      rv * (rv - b0) * turn**2,
                      label="x^2 (1 - beta(t)/x) = rho(rho - beta0) e^{4 pi i t} at "
                            "x = rho e^{2 pi i t}")
    rows, ok = [ray.label + f": {ray.outcome}", arc.label + f": {arc.outcome}"], True
    certified = ray.outcome == arc.outcome == "proven"
    for c in ("0.001", "-0.001"):
        p = Parameters(*RACKET, c)
        out = c_loop(p, steps=8, dps=min(dps, 20))
        cert = c_loop_arb(p, dps=dps)
        ok &= out.matrix == out.predicted and out.residual < 1e-10
        certified &= cert.matrix == cert.predicted == out.matrix
        widths = [up(e.rad()) for e in cert.entries[1]]
        rows.append(f"c0={c}: certified M = {cert.matrix} (second row balls of radius "
                    f"{', '.join(widths)}), predicted {cert.predicted}, <sigma,delta> = "
                    f"{cert.intersection_sigma_delta}; step-by-step continuation (8 steps, 20 "
                    f"digits) M = {out.matrix}, residual {up(out.residual, 1)} (estimate), "
                    f"max step <= {up(out.max_step, 3)}")
    v: VerdictKind = "proved" if ok and certified else "evidence" if ok else "fails"
    return Verdict(v, computed="; ".join(rows),
                   tolerance="exact: the continuation in closed form (sympy identities) and "
                             "Cauchy's theorem; the entries also certified as Arb balls holding "
                             "exactly one integer (integrals.monodromy.c_loop_arb); the step-by-"
                             "step continuation within 1e-10 of integers",
                   region={"bodies": "every a > 0, 0 < b < 1 and 0 < |c| < b (|beta| < 1)",
                           "certified integers": "racket, c0 = +-0.001"},
                   details="A full turn of c is two half-twists of the merging pair beta, 0: "
                           "T^2(gamma) = gamma - 2 <gamma, delta> delta (Arnold-Gusein-Zade-"
                           "Varchenko sign (-1)^{n(n+1)/2} = -1 for curves). The paper's "
                           "'Var(gamma) = <gamma, delta> delta' carries the opposite sign in "
                           "this orientation convention. Proof: along the c-loop the "
                           "continuation is in closed form (the two identities above: the "
                           "square root on the deformed path of sigma is sqrt(s(s - beta0)) "
                           "e^{2 pi i t} on the ray and x sqrt(1 - beta(t)/x) on |x| = rho, "
                           "which agree where they meet and return to their start at t = 1), "
                           "so half of sigma at t = 1 is int_e^1 omega plus one clockwise turn "
                           "of |x| = rho: Pi_sigma(1) = Pi_sigma + 2J with J the certified "
                           "u-loop jump; delta continues to itself. The entries of M then solve "
                           "Pi(1) = M Pi(0) in Arb, each ball holding one integer. Judged on the "
                           "racket at c0 = +-0.001.")

"""The Monster flip: main text Eq. (7) (label monstereq) and Sup. Sec. V and VI."""

from __future__ import annotations

from fractions import Fraction

import mpmath

from riemann_tre import Parameters
from riemann_tre.claims import Verdict
from riemann_tre.core.precision import working_dps
from riemann_tre.effects.monster import monster_flip
from riemann_tre.integrals.carlson import BETA, F

from . import REGISTRY, printed
from . import symbolic as sym
from ._util import agree_digits, arb_of, ball, brief, est, exact, jball, pm, res
from .formulas import ab_bound_below, monster_approximation

claim = REGISTRY.claim
SKATE = ("8.82", "0.078")


def _eq8_psi(p: Parameters, eps: str, dps: int) -> mpmath.mpf:
    """Eq. (7) as printed: 2 int_{psi_i}^{pi/2 + eps} g(psi) dpsi, by quadrature in psi."""
    with working_dps(dps, guard=15):
        a, b, c = p.a, p.b, p.c
        psi_i = mpmath.pi / 2 + (mpmath.asin(mpmath.sqrt(-c / b)) if c < 0 else 0)
        psi_f = mpmath.pi / 2 + mpmath.mpf(eps)
        L = psi_f - psi_i

        def g(t: mpmath.mpf) -> mpmath.mpf:  # psi = psi_i + L t^2: flattens 1/sqrt at psi_i
            psi = psi_i + L * t * t
            cos2 = mpmath.cos(psi) ** 2
            if c < 0:  # c + b cos^2 psi_i = 0 exactly: keep only b (cos^2 psi - cos^2 psi_i)
                inner = -b * mpmath.sin(L * t * t) * mpmath.sin(2 * psi_i + L * t * t)
            else:
                inner = c + b * cos2
            return (1 - b * cos2) / mpmath.sqrt((a + b * cos2) * inner) * 2 * L * t

        return 2 * mpmath.quad(g, [0, mpmath.mpf(1) / 2, 1])


@claim("eq7.monster_integral", "Main text, Eq. (7)",
       "tilde Delta phi(eps) = 2 int_{psi_i}^{pi/2 + eps} (1 - b cos^2)/sqrt((a + b cos^2)"
       "(c + b cos^2)) dpsi equals int_{cos^2 psi_i}^{sin^2 eps} omega.")
def eq8(dps: int) -> Verdict:
    rows, worst = [], 10**9
    for c, eps in (("0.001", "0.3"), ("-0.001", "0.3"), ("0.01", "0.05")):
        p = Parameters(*SKATE, c)
        with working_dps(dps):
            u = mpmath.sin(mpmath.mpf(eps)) ** 2
        start = F(p, 0 if p.regime == "rotating" else BETA, dps=dps)
        end = F(p, u, dps=dps)
        with working_dps(dps):
            omega_int = start.value - end.value
            # both bounds, and the rounding of u and of the difference at dps + 10 digits
            omega_err = start.error + end.error + abs(omega_int) * mpmath.mpf(10) ** (-dps - 8)
        psi = _eq8_psi(p, eps, dps)
        d = agree_digits(psi, omega_int, cap=dps + 10)  # both at dps + 10 digits
        worst = min(worst, d)
        rows.append(f"c={c}, eps={eps}: {pm(omega_int, omega_err)} ({d} digits)")
    proof = sym.check_monster_change_of_variables()
    return Verdict(proof.verdict if worst >= dps else "fails",
                   computed=f"{proof.computed}; numerical cross-check: " + "; ".join(rows),
                   digits=worst,
                   tolerance=f"exact (symbolic); the cross-check: {dps} digits between psi "
                             "quadrature and Carlson/Arb",
                   details=proof.details[:1500] + " Cross-check on the skateboard, both signs "
                           "of c, at (c, eps) = (0.001, 0.3), (-0.001, 0.3), (0.01, 0.05).",
                   region=proof.region)


@claim("sup5.two_branch_integral", "Sup. Sec. V",
       "int_0^u dx/sqrt(x(x - beta)) = 2 ln(sqrt(1 + u/|beta|) + sqrt(u/|beta|)) (beta < 0).")
def two_branch(dps: int) -> Verdict:
    return brief(sym.check_monster_flip_integral())


@claim("sup5.ab_bound_value", "Sup. Sec. V",
       "The bound [ln(1 + sqrt 2)]^2/pi^2 on ab is of the order of 0.079.")
def ab_value(dps: int) -> Verdict:
    from .claims_certified_flip import rejudge_ab_value  # certified (Arb), at call time

    v = rejudge_ab_value(dps)
    v.details = f"ab_bound_below: {ab_bound_below(dps=dps)}. {v.details}"
    return v


def _threshold_ab(b: str, c_over_b: str) -> tuple[mpmath.mpf, mpmath.mpf]:
    """Largest ab for which a solution exists below |beta| (F(0) - F(|beta|) >= 2 pi), by
    bisection on the 20-digit values (their errors not used: an estimate), and the half
    width of the last bracket."""
    with working_dps(30, guard=0):
        bb = mpmath.mpf(b)

        def excess(ab: mpmath.mpf) -> mpmath.mpf:
            p = Parameters(mpmath.nstr(ab / bb, 25), b, mpmath.nstr(mpmath.mpf(c_over_b) * bb, 25))
            top = F(p, 0, dps=20).value
            mid = F(p, mpmath.nstr(mpmath.mpf(c_over_b), 25), dps=20).value
            return top - mid - 2 * mpmath.pi

        lo, hi = mpmath.mpf("0.01"), mpmath.mpf("0.5")
        for _ in range(45):
            m = (lo + hi) / 2
            lo, hi = (m, hi) if excess(m) > 0 else (lo, m)
        # the bracket, and a of the evaluated bodies rounded to 25 digits
        return (lo + hi) / 2, (hi - lo) / 2 + hi * mpmath.mpf(10) ** -24


@claim("sup5.region_below_needs_small_ab", "Sup. Sec. V",
       "A Monster flip with u < |beta| requires ab <= [ln(1 + sqrt 2)]^2/pi^2.")
def region_below(dps: int) -> Verdict:
    from .claims_certified_flip import rejudge_region_below  # certified, at call time

    bound = ab_bound_below(dps=20)
    rows = []
    for b in ("0.0012", "0.05"):
        for cb in ("1e-6", "1e-10"):
            t, t_err = _threshold_ab(b, cb)
            rows.append(f"b={b}, |beta|={cb}: {est(t, t_err, 8)} (bound {res(bound, 8)})")
    return rejudge_region_below(dps, thresholds="; ".join(rows))


@claim("main.monster_no_region_below", "Main text, Monster flip (last sentence)",
       "As illustrated in Sup. Sec. V, MFE cannot be realized in the second region u < |beta|.")
def no_region_below(dps: int) -> Verdict:
    from .claims_certified_flip import rejudge_no_region_below  # certified, at call time

    return rejudge_no_region_below(dps)


def _approx_ladder(a: str, b: str, cs: tuple[str, ...]) -> tuple[list[str], dict, set]:
    rows, regions, rels = [], set(), []
    for c in cs:
        sol = monster_flip(Parameters(a, b, c), dps=20)
        ap = monster_approximation(sol.params, sol.region, dps=20)
        with working_dps(20):
            rel_ball = abs(arb_of(ap) / arb_of(sol.epsilon) - 1)
            rels.append(rel_ball)
        regions.add(sol.region)
        rows.append(f"c={c}: eps = {res(sol.epsilon, 8)}, approx {res(ap, 8)} "
                    f"({ball(rel_ball, 3)})")
    return rows, jball(max(rels, key=lambda r: r.mid()), 3), regions


@claim("sup5.eps_approx_below", "Sup. Sec. V, Eq. (epsi1), Fig. 9",
       "In the region eps < eps0, eps ~ pi sqrt(ac) gives a very good estimate "
       "(a = 12.65, b = 0.0012).")
def approx_below(dps: int) -> Verdict:
    rows, worst, regions = _approx_ladder(printed.FIG9["a"], printed.FIG9["b"],
                                          ("1e-8", "1e-7", "1e-6", "1e-5"))
    return Verdict("undecided" if regions == {"u < |beta|"} else "fails",
                   computed="; ".join(rows),
                   tolerance="none: the paper gives no scale for 'a very good estimate'; the "
                             "relative errors are reported (fails only if a solution lies in "
                             "the other region)",
                   details=f"regions: {regions}. The leading correction is the factor "
                           "sinh(pi sqrt(ab))/(pi sqrt(ab)) from the exact two-branch integral.",
                   evidence={"max_relative_error": worst})


@claim("sup5.eps_approx_above", "Sup. Sec. V, Eq. (epsi2), Fig. 10; main text",
       "In the region eps > eps0 (u/|beta| >> 1), eps ~ (sqrt|beta|/2) exp(pi sqrt(ab)) gives a "
       "very good estimate (a = 8.82, b = 0.0078).")
def approx_above(dps: int) -> Verdict:
    rows, worst, regions = _approx_ladder(printed.FIG10["a"], printed.FIG10["b"],
                                          ("1e-6", "1e-7", "1e-8", "-1e-8", "-1e-6"))
    return Verdict("undecided" if regions == {"u > |beta|"} else "fails",
                   computed="; ".join(rows),
                   tolerance="none: the paper gives no scale for 'a very good estimate'; the "
                             "relative errors are reported (fails only if a solution lies in "
                             "the other region)", details=f"regions: {regions}",
                   evidence={"max_relative_error": worst})


@claim("main.skateboard_30_degrees", "Main text, Monster flip",
       "For an angle eps of 30 degrees this leads, for a standard skate board, to c ~ 1e-3.")
def skate30(dps: int) -> Verdict:
    target = mpmath.pi / 6
    found = {}
    brackets = {}
    for sign in (1, -1):
        with working_dps(30, guard=0):
            lo, hi = mpmath.mpf("1e-8"), mpmath.mpf("0.07")

            def eps(cm: mpmath.mpf, sign: int = sign) -> mpmath.mpf:
                return monster_flip(Parameters(*SKATE, mpmath.nstr(sign * cm, 20)),
                                    dps=20).epsilon.value

            for _ in range(60):
                m = mpmath.sqrt(lo * hi)
                lo, hi = (m, hi) if eps(m) < target else (lo, m)
            found[sign] = sign * mpmath.sqrt(lo * hi)
            # the last bracket (the 20-digit values decide each step, their errors unused)
            brackets[sign] = abs(found[sign]) * (hi / lo - 1) + hi * mpmath.mpf(10) ** -19
    with working_dps(30, guard=0):
        decades = {k: mpmath.log10(abs(c) / mpmath.mpf(printed.MONSTER_SKATE["c"]))
                   for k, c in found.items()}
        dec_err = {k: brackets[k] / (abs(c) * mpmath.log(10)) * 2 + mpmath.mpf(10) ** -28
                   for k, c in found.items()}
    return Verdict("undecided", printed="c ~ 1e-3",
                   computed=f"eps = 30 deg at c = {est(found[1], brackets[1], 6)} (c > 0) "
                            f"and c = {est(found[-1], brackets[-1], 6)} (c < 0): log10(|c|/"
                            f"1e-3) = {est(decades[1], dec_err[1], 3)} and "
                            f"{est(decades[-1], dec_err[-1], 3)}",
                   tolerance="none: '~' has no scale in the paper, so the numbers are reported "
                             "and no pass or fail is decided",
                   details="Bisection in c of the certified Monster-flip solution; skateboard "
                           "a = 8.82, b = 0.078, both signs of c in [1e-8, 0.07].")


@claim("main.skateboard_c_max", "Main text, Monster flip",
       "For a standard skate board the maximum value of c is of the order of 10.")
def cmax(dps: int) -> Verdict:
    return Verdict("undecided", printed="order of 10",
                   computed=f"c < a = {SKATE[0]} (the largest c of the skate board)",
                   tolerance="none: 'of the order of' has no scale in the paper, so the number "
                             "is reported and no pass or fail is decided",
                   details="c ranges over (-b, a) (Sup. Sec. II), so its supremum is a; at the "
                           "printed skateboard a = 8.82.")


@claim("main.monster_eps_ge_sqrt_beta", "Main text, Monster flip",
       "For a body with ab >= 1 the Monster flip is constrained by eps >= sqrt|beta|.")
def eps_ge(dps: int) -> Verdict:
    from .claims_certified_flip import rejudge_eps_ge_sqrt_beta  # certified, at call time

    return rejudge_eps_ge_sqrt_beta(dps)


@claim("fig9.ab", "Sup. Sec. VI, Fig. 9 caption", "a = 12.65 and b = 0.0012: ab < 0.079.")
def fig9_ab(dps: int) -> Verdict:
    ab = Fraction(printed.FIG9["a"]) * Fraction(printed.FIG9["b"])
    return Verdict("proved" if ab < Fraction("0.079") else "fails", printed="ab < 0.079",
                   computed=f"ab = {exact(ab)}", digits=None,
                   tolerance="exact (rational arithmetic on the printed decimals)",
                   region={"a": [printed.FIG9["a"]] * 2, "b": [printed.FIG9["b"]] * 2},
                   details="A proof, not a sample: the product of the caption's decimals is "
                           "compared exactly with 0.079.")


@claim("captions.fig10_b", "Sup. Sec. VI, Fig. 10 caption",
       "Fig. 10 (Monster flip, region eps > eps0) uses a = 8.82 and b = 0.0078.")
def fig10_b(dps: int) -> Verdict:
    skate_b = "0.078"
    ab_caption = Fraction(printed.FIG10["a"]) * Fraction(printed.FIG10["b"])  # exact
    ab_skate = Fraction(printed.FIG10["a"]) * Fraction(skate_b)
    return Verdict(
        "undecided", printed=f"a = {printed.FIG10['a']}, b = {printed.FIG10['b']}",
        computed=f"ab = {exact(ab_caption)} with the caption's b; the skate board of Table 1 "
                 f"(a = 8.82) has b = {skate_b}, ab = {exact(ab_skate)}",
        tolerance="a consistency question, not a number to match",
        details="a = 8.82 is the skate board's value, b is ten times smaller; the caption may be "
                "a typo for b = 0.078 or a deliberate choice. Both are computed here: the "
                "approximation of Eq. (epsi2) is checked with the caption's values "
                "(sup5.eps_approx_above).")

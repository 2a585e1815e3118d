"""Sup. Sec. I and II: the bodies of Table 1 and Euler's equations (Eq. 1)."""

from __future__ import annotations

from fractions import Fraction

import mpmath

from riemann_tre.claims import Verdict
from riemann_tre.mechanics import body as bodies
from riemann_tre.mechanics.body import ab_from_rounded_moments

from . import REGISTRY, printed
from ._util import brief, down, exact, frac, up

claim = REGISTRY.claim


@claim("table1.ab", "Sup. Sec. I, Table 1",
       "The column ab of Table 1 is the product of the printed a and b (two decimals).")
def table1_ab(dps: int) -> Verdict:
    rows, bad = [], []
    for key, row in printed.TABLE1.items():
        prod = row.ab()
        rounded = round(prod, 2)
        ok = rounded == Fraction(row.printed_ab)
        rows.append(f"{key}: {row.a} x {row.b} = {exact(prod)} -> {exact(rounded)} "
                    f"(printed {row.printed_ab})")
        if not ok:
            bad.append(key)
    return Verdict("fails" if bad else "proved", printed="; ".join(
        f"{k} {r.printed_ab}" for k, r in printed.TABLE1.items()),
        computed="; ".join(rows), digits=None,
        tolerance="exact (rational arithmetic): the product of the printed decimals, rounded "
                  "half-even to 2 decimals",
        region={"rows": list(printed.TABLE1)},
        details="Exact rational arithmetic on the printed strings (a proof, not a sample)." + (
            f" Mismatch: {bad}" if bad else ""))


@claim("table1.skateboard_moments", "Sup. Sec. I",
       "The skateboard moments I_x = 0.123, I_y = 0.113, I_z = 0.012 kg m^2 give the "
       "Table 1 values a = 8.82, b = 0.078.")
def skateboard_moments(dps: int) -> Verdict:
    sk = printed.skateboard_from_moments()
    a, b = sk.a, sk.b
    row = printed.TABLE1["skateboard"]
    ok_a = round(a, 2) == Fraction(row.a)
    ok_b = round(b, 3) == Fraction(row.b)
    rng = ab_from_rounded_moments(*printed.SKATEBOARD_MOMENTS)
    ranges = ", ".join(f"{k} in [{lo}, {hi}] = [{down(lo, 5)}, {up(hi, 5)}]"
                       for k, (lo, hi) in rng.items())  # exact, and rounded outwards
    half_a = (rng["a"][1] - rng["a"][0]) / 2
    return Verdict(
        "evidence" if ok_a and ok_b else "fails",
        printed=f"a = {row.a}, b = {row.b}",
        computed=f"a = I_y/I_z - 1 = {a} = {frac(a, 5)}, b = 1 - I_y/I_x = {b} = {frac(b, 3)}",
        tolerance="the printed number of decimals (a to 0.01, b to 0.001)",
        details=("From the printed moments as exact decimals. Intervals allowed by the "
                 f"rounding of the printed moments: {ranges}. The two-significant-digit I_z = "
                 f"0.012 leaves a uncertain by +/- {up(half_a, 2)} (half the interval), so "
                 "Table 1 is not reproduced by "
                 "the printed moments, though not excluded by them."),
        corrected=f"With the printed moments: a = {a} = {frac(a, 3)}, b = {b} = "
                  f"{frac(b, 3)}, ab = {a * b} = {frac(a * b, 2)}.",
    )


@claim("sup2.racket_parameters", "Sup. Sec. II vs Table 1",
       "For a standard tennis racket a = 12.53 and b = 0.063 (Sup. Sec. II), consistent with "
       "Table 1 (a = 12.54, b = 0.06, ab = 0.75).")
def racket_consistency(dps: int) -> Verdict:
    a2, b2 = Fraction(printed.SUP2_RACKET["a"]), Fraction(printed.SUP2_RACKET["b"])
    t = printed.TABLE1["racket"]
    ab2 = a2 * b2
    ok = round(ab2, 2) == Fraction(t.printed_ab) and round(a2, 2) == Fraction(t.a)
    return Verdict(
        "evidence" if ok else "fails",
        printed=f"Sup. II: a = {printed.SUP2_RACKET['a']}, b = {printed.SUP2_RACKET['b']}; "
                f"Table 1: a = {t.a}, b = {t.b}, ab = {t.printed_ab}",
        computed=f"Sup. II gives ab = {exact(ab2)}; Table 1 gives ab = {exact(t.ab())}",
        tolerance="the printed decimals",
        details=f"The two printed parameter sets for the racket differ in a by "
                f"{exact(Fraction(t.a) - a2)} and in ab by {exact(ab2 - t.ab())} (0.063 rounds "
                f"to 0.06, but 12.53 * 0.063 = {exact(ab2)}, 0.79 to two decimals, not 0.75).",
        corrected=f"Table 1 uses the rounded b = 0.06; with b = 0.063, ab = "
                  f"{exact(Fraction(t.a) * b2)} (0.79 to Table 1's two decimals).")


@claim("sup1.cuboid", "Sup. Sec. I",
       "For a homogeneous cuboid h < l < L: a = (L^2 - l^2)/(h^2 + l^2) and "
       "b = (l^2 - h^2)/(L^2 + l^2).")
def cuboid(dps: int) -> Verdict:
    import sympy as sp

    h, l, L, m = sp.symbols("h l L m", positive=True)
    Ix = m * (L**2 + l**2) / 12
    Iy = m * (L**2 + h**2) / 12
    Iz = m * (h**2 + l**2) / 12
    a_moments, b_moments = Iy / Iz - 1, 1 - Iy / Ix
    da = sp.simplify(a_moments - (L**2 - l**2) / (h**2 + l**2))
    db = sp.simplify(b_moments - (l**2 - h**2) / (L**2 + l**2))
    # and the library's route (from the moments) on a concrete cuboid
    cb = bodies.Body.from_cuboid("0.02", "0.15", "0.21")
    direct = (Fraction("0.21") ** 2 - Fraction("0.15") ** 2,
              Fraction("0.02") ** 2 + Fraction("0.15") ** 2)
    ok = da == 0 and db == 0 and cb.a == direct[0] / direct[1]
    return Verdict("proved" if ok else "fails", printed="a = (L^2-l^2)/(h^2+l^2), "
                   "b = (l^2-h^2)/(L^2+l^2)",
                   computed=f"sympy differences: {da}, {db}; book-like cuboid a = {cb.a}",
                   tolerance="exact (symbolic): sympy simplify of the differences to 0",
                   region={"h": ["0", "inf"], "l": ["0", "inf"], "L": ["0", "inf"],
                           "m": ["0", "inf"]},
                   details="A proof, not a sample: the moments of inertia of Sup. Sec. I "
                           "substituted into a = I_y/I_z - 1, b = 1 - I_y/I_x; sympy simplifies "
                           "both differences to 0 with h, l, L, m free positive symbols (so for "
                           "every cuboid, h < l < L included). The exact rational cuboid "
                           "(0.02, 0.15, 0.21) cross-checks the library's Body.from_cuboid.")


@claim("eq1.euler", "Sup. Sec. II, Eq. (1)",
       "From Euler's equations in (theta, phi, psi): dpsi/dphi = ± sqrt((a + b cos^2 psi)"
       "(c + b cos^2 psi))/(1 - b cos^2 psi), with c = a - sin^2 theta (a + b cos^2 psi).")
def eq1(dps: int) -> Verdict:
    from riemann_tre.mechanics.eq1 import derive_eq1

    from .symbolic import check_euler_reduction

    d = derive_eq1()
    sym = check_euler_reduction()
    v = brief(sym)
    if not d.verified:
        v.verdict = "undecided" if v.verdict == "proved" else v.verdict
    v.details = (f"Two independent sympy derivations: euler.derive_eq1 ({len(d.checks)} "
                 f"differences, all zero: {d.verified}) and symbolic.euler_reduction "
                 f"({sym.evidence['outcome']}). " + v.details[:600])
    return v


@claim("sup2.c_range", "Sup. Sec. II",
       "c = 2 I_y H / J^2 - 1 satisfies -b < c < a (c = -b, a only on the stable axes).")
def c_range(dps: int) -> Verdict:
    # c = a - sin^2 theta (a + b cos^2 psi): extreme values over theta, psi, exactly.
    import sympy as sp

    a, b = sp.symbols("a b", positive=True)
    s2, x = sp.symbols("s2 x", nonnegative=True)  # sin^2 theta, cos^2 psi in [0, 1]
    c = a - s2 * (a + b * x)
    cmin = sp.simplify(c.subs({s2: 1, x: 1}))
    cmax = sp.simplify(c.subs({s2: 0}))
    monotone = sp.simplify(sp.diff(c, s2)), sp.simplify(sp.diff(c, x))
    # the bounds as sums of terms that are >= 0 on s2, x in [0, 1], a, b > 0:
    # c + b = a (1 - s2) + b (1 - s2 x) vanishes only at s2 = x = 1 (J along x, cos psi = +-1);
    # a - c = s2 (a + b x) vanishes only at s2 = 0 (J along z).
    lower = sp.expand(c + b - (a * (1 - s2) + b * (1 - s2 * x)))
    upper = sp.expand(a - c - s2 * (a + b * x))
    ok = cmin == -b and cmax == a and lower == 0 and upper == 0
    # numeric spot check with the physics layer
    rk = printed.TABLE1["racket"].body()
    cs = [bodies.c_from_momentum(rk, J) for J in ((1, 0, 0), (0, 0, 1), (1, 1, 1))]
    return Verdict("proved" if ok else "fails", printed="-b < c < a",
                   computed=f"min c = {cmin} (J along x), max c = {cmax} (J along z); "
                            f"racket samples c = [{', '.join(exact(q) for q in cs)}]",
                   tolerance="exact (symbolic): sympy expansion of c + b and a - c into "
                             "sums of nonnegative terms",
                   region={"a": ["0", "inf"], "b": ["0", "inf"], "sin^2 theta": ["0", "1"],
                           "cos^2 psi": ["0", "1"]},
                   details="A proof, not a sample, for c = a - sin^2 theta (a + b cos^2 psi) "
                           "(the form of c in Eq. (1), proved in eq1.euler): c + b = "
                           "a (1 - sin^2 theta) + b (1 - sin^2 theta cos^2 psi) >= 0, zero only "
                           "for sin^2 theta = cos^2 psi = 1, and a - c = sin^2 theta (a + b "
                           f"cos^2 psi) >= 0, zero only for sin^2 theta = 0 (derivatives {monotone}"
                           "); the extremes are reached only for J along a principal axis.")


@claim("captions.wingnut_b", "Sup. Sec. VI, Dzhanibekov figure vs Table 1",
       "The wing nut of the Dzhanibekov figure (a = 2.92, b = 0.097) is the wing nut of Table 1 "
       "(a = 2.92, b = 0.0972).")
def wingnut_b(dps: int) -> Verdict:
    t = printed.TABLE1["wingnut"]
    same = Fraction(printed.FIG_DZH["b"]) == Fraction(t.b)
    rel = abs(Fraction(printed.FIG_DZH["b"]) / Fraction(t.b) - 1)
    return Verdict("evidence" if round(Fraction(t.b), 3) == Fraction(printed.FIG_DZH["b"])
                   else "fails", printed=f"caption b = {printed.FIG_DZH['b']}, Table 1 b = {t.b}",
                   computed=f"identical: {same}; relative difference {rel} = "
                            f"{frac(100 * rel, 3)} %",
                   tolerance="rounding of the Table 1 value to three decimals",
                   details="The caption uses b rounded to three decimals; the figures are "
                           "computed here with the caption's value. Judged on the two printed "
                           "decimals only: the rounding is exact rational arithmetic, but that "
                           "the caption and Table 1 mean the same body is a reading of the text, "
                           "which no computation can prove.")


_ = mpmath  # shared imports of the claim modules

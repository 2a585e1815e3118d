"""The Monster flip below |c/b| over boxes of bodies (issue 22, the real-body atlas).

(1) sympy proves every step of lemma L6 (``riemann_tre.certify.flip``) that the enclosures
``flip.K_upper`` (prover) and ``judge.claims_flip.k_bound`` (checker) rest on; (2) both bounds
against mpmath quadrature of the definition :math:`K(p) = \\sqrt{ab}\\int_0^p \\omega =
\\int_0^p g(x)\\,dx/\\sqrt{x(x+p)}`, including boxes where g decreases (the derivative term
decides there); (3) a known answer from an independent method: as :math:`a \\to \\infty`,
:math:`b \\to 0`, :math:`g \\to (1-x)^{-1/2}` and :math:`K(1) \\to \\int_0^1 dt/\\sqrt{t(1 -
t^2)} = B(1/4, 1/2)/2` (Euler's Beta function), and :math:`K(0^+) = 2\\,\\mathrm{asinh}\\,1`;
(4) the checker refuses a forged certificate; (5) atlas cells with known verdicts.
"""

from __future__ import annotations

import copy
from fractions import Fraction

import flint
import mpmath
import pytest
import sympy as sp

from riemann_tre.certify import flip
from riemann_tre.certify.bnb import prove
from riemann_tre.certify.registry import build
from riemann_tre.core.precision import working_dps
from riemann_tre.judge import check
from riemann_tre.judge import claims_flip as jf
from riemann_tre.judge import verify as V

F = Fraction
x, t, p, a, b = sp.symbols("x t p a b", positive=True)
G = (1 - b * x) / sp.sqrt((1 - x) * (1 + b * x / a))


# ---- (1) lemma L6, step by step ---------------------------------------------------------------
def test_L6_substitution_and_weights() -> None:
    """(ii) x = p t maps dx/sqrt(x(x + p)) to dt/sqrt(t(1 + t)); the two weights' integrals."""
    w = 1 / sp.sqrt(t * (1 + t))
    lhs = (1 / sp.sqrt(x * (x + p))).subs(x, p * t) * p  # dx = p dt
    assert sp.simplify(lhs - w) == 0
    # antiderivatives checked by differentiation (sympy's integrate is slow on these)
    W = 2 * sp.asinh(sp.sqrt(t))
    W1 = sp.sqrt(t * (1 + t)) - sp.asinh(sp.sqrt(t))
    assert sp.simplify(sp.diff(W, t) - w) == 0
    assert sp.simplify(sp.diff(W1, t) - t * w) == 0
    assert W.subs(t, 0) == 0 and W1.subs(t, 0) == 0
    assert sp.simplify(W.subs(t, 1) - 2 * sp.asinh(1)) == 0
    assert sp.simplify(W1.subs(t, 1) - (sp.sqrt(2) - sp.asinh(1))) == 0


def test_L6_g_increases_in_a_decreases_in_b() -> None:
    """(iii) d ln g/da = b x/(2a(a + bx)) >= 0 and d ln g/db = -x/(1 - bx) - x/(2(a + bx)) <= 0
    (0 < x < 1, 0 < b < 1, a > 0): the corner (a_hi, b_lo) bounds g over a box."""
    lg = sp.log(1 - b * x) - sp.log(1 - x) / 2 - sp.log(1 + b * x / a) / 2
    da = b * x / (2 * a * (a + b * x))
    db = -x / (1 - b * x) - x / (2 * (a + b * x))
    assert sp.simplify(sp.diff(lg, a) - da) == 0
    assert sp.simplify(sp.diff(lg, b) - db) == 0
    assert da.is_nonnegative  # every factor positive
    # db's two terms are negative where 1 - bx > 0 (0 < b < 1, 0 < x < 1): substitute
    # b = B/(1 + B), x = X/(1 + X) with B, X > 0
    B, X = sp.symbols("B X", positive=True)
    dbs = sp.factor(sp.together(db.subs({b: B / (1 + B), x: X / (1 + X)})))
    assert dbs.is_negative


def test_L6_log_derivative_and_its_term_bounds() -> None:
    """(iv) (ln g)' = -b/(1 - bx) + 1/(2(1 - x)) - b/(2(a + bx)), each term monotone in x as
    g_prime_inf bounds it (the first and the third increase their negative part)."""
    lg = sp.log(1 - b * x) - sp.log(1 - x) / 2 - sp.log(1 + b * x / a) / 2
    L = -b / (1 - b * x) + 1 / (2 * (1 - x)) - b / (2 * (a + b * x))
    assert sp.simplify(sp.diff(lg, x) - L) == 0
    assert sp.simplify(sp.diff(-b / (1 - b * x), x) + b**2 / (1 - b * x) ** 2) == 0  # < 0
    assert sp.simplify(sp.diff(1 / (2 * (1 - x)), x) - 1 / (2 * (1 - x) ** 2)) == 0  # > 0
    assert sp.simplify(sp.diff(-b / (2 * (a + b * x)), x) - b**2 / (2 * (a + b * x) ** 2)) == 0


def test_L6_c_at_least_b_is_covered_by_p_equal_1() -> None:
    """(v) 1/sqrt(x(x + p)) decreases in p (x > 0), and g > 0 on (0, 1): the integral over
    (0, 1) at p >= 1 is at most its value at p = 1. The judge's tail bound: on [7/8, 1),
    (ln G)' >= 1/(2(1 - 7/8)) - b/(1 - b) - eta/2 = 4 - b/(1 - b) - eta/2."""
    d = sp.diff(1 / sp.sqrt(x * (x + p)), p)
    assert sp.simplify(d + x / (2 * (x * (x + p)) ** sp.Rational(3, 2))) == 0
    assert (x / (2 * (x * (x + p)) ** sp.Rational(3, 2))).is_positive
    assert sp.Rational(1, 2) / (1 - sp.Rational(7, 8)) == 4


# ---- (2) the bounds against quadrature ---------------------------------------------------------
def K_quad(A: Fraction, B: Fraction, P: Fraction) -> mpmath.mpf:
    """K(p) = int_0^1 g(p t) dt/sqrt(t(1 + t)) by mpmath (t = s^2 removes 1/sqrt t; near
    t = 1 for p = 1 the substitution t = 1 - y^2)."""
    with mpmath.workdps(30):
        aa, bb, pp = (mpmath.mpf(q.numerator) / q.denominator for q in (A, B, P))

        def g(xx: mpmath.mpf) -> mpmath.mpf:
            return (1 - bb * xx) / mpmath.sqrt((1 - xx) * (1 + bb * xx / aa))

        def f(s: mpmath.mpf) -> mpmath.mpf:  # t = s^2, dt/sqrt(t) = 2 ds
            tt = s * s
            return 2 * g(pp * tt) / mpmath.sqrt(1 + tt)

        if P < 1:
            return mpmath.quad(f, [0, 0.5, 0.9, 0.99, 1])

        def f1(y: mpmath.mpf) -> mpmath.mpf:  # t = 1 - y^2 at p = 1: dt/sqrt(1 - t) = 2 dy
            tt = 1 - y * y
            return 2 * (1 - bb * tt) / mpmath.sqrt(tt * (1 + tt) * (1 + bb * tt / aa))

        y0 = mpmath.sqrt(mpmath.mpf(1) / 2)  # t = 1/2
        return mpmath.quad(f, [0, y0]) + mpmath.quad(f1, [0, y0])


BOXES = [  # (a, b, p): g increasing; g decreasing (small a); p up to 1; p near 0
    ((F(8), F(9)), (F(7, 100), F(8, 100)), (F(0), F(1))),
    ((F(1, 10), F(1, 10)), (F(1, 2), F(1, 2)), (F(1, 1000), F(1, 100))),
    ((F(1, 5), F(1, 4)), (F(2, 5), F(9, 20)), (F(1, 10), F(1, 5))),
    ((F(3), F(4)), (F(1, 10), F(1, 8)), (F(3, 4), F(1))),
    ((F(12), F(13)), (F(1, 1000), F(2, 1000)), (F(0), F(1, 2**20))),
]


@pytest.mark.parametrize("box", BOXES)
def test_K_bounds_contain_quadrature(box: tuple[tuple[Fraction, Fraction], ...]) -> None:
    """Both bounds lie above K at the box's corners and midpoints (quadrature), and the
    prover's is tight (within 1e-2 + 2 (p2 - p1) of the largest sampled K)."""
    (a1, a2), (b1, b2), (p1, p2) = box
    with working_dps(20):
        up = flip.K_upper((a1, a2), (b1, b2), (p1, p2))
        jup = jf.k_bound(a2, b1, p1, p2)
    best = mpmath.mpf(0)
    for A in (a1, a2, (a1 + a2) / 2):
        for B in (b1, b2, (b1 + b2) / 2):
            for P in (p1, p2, (p1 + p2) / 2):
                if P == 0:
                    continue
                k = K_quad(A, B, P)
                best = max(best, k)
                assert up.upper() >= k and jup.upper() >= k, (A, B, P, k, up, jup)
    assert float(up.upper()) < float(best) + 1e-2 + 2 * float(p2 - p1)


def test_derivative_term_decides_where_g_decreases() -> None:
    """a = 1/10, b = 1/2: g'(0) = (1 - 2b - b/a)/2 = -5/2 < 0, so K decreases at first; the
    bound on [1/1000, 1/100] must exceed K(1/1000) (a halved slope term would not)."""
    with working_dps(20):
        up = flip.K_upper((F(1, 10), F(1, 10)), (F(1, 2), F(1, 2)), (F(1, 1000), F(1, 100)))
        k2 = flip.K_below(flint.arb(1) / 10, flint.arb(1) / 2, F(1, 100))
    k1 = K_quad(F(1, 10), F(1, 2), F(1, 1000))
    assert up.upper() >= k1 > k2.upper()
    assert float(up.upper()) - float(k1) < 2e-3


# ---- (3) known answers -------------------------------------------------------------------------
def test_K_of_1_tends_to_the_beta_function_constant() -> None:
    """a = 10^6, b = 10^-6: g = (1 - x)^(-1/2) to 2e-6, so K(1) is within 1e-5 of
    C* = B(1/4, 1/2)/2 = 2.62206 (mpmath's Beta function: an independent closed form)."""
    cstar = mpmath.beta(0.25, 0.5) / 2
    box = ((F(10**6), F(10**6)), (F(1, 10**6), F(1, 10**6)), (F(1), F(1)))
    with working_dps(20):
        up = flip.K_upper(*box)
        jup = jf.k_bound(F(10**6), F(1, 10**6), F(1), F(1))
    for v in (up, jup):
        assert abs(float(v.upper()) - float(cstar)) < 1e-5


def test_K_near_zero_is_two_asinh_one() -> None:
    """K(0+) = int_0^1 dt/sqrt(t(1 + t)) = 2 asinh 1 = 2 ln(1 + sqrt 2) (g(0) = 1)."""
    with working_dps(20):
        up = flip.K_upper((F(12), F(12)), (F(3, 50), F(3, 50)), (F(0), F(1, 2**30)))
    assert abs(float(up.upper()) - 2 * float(mpmath.asinh(1))) < 1e-8


# ---- (4) the checker refuses forgeries ---------------------------------------------------------
def test_checker_refuses_a_forged_certificate() -> None:
    """The skate board's proof, re-labelled for Fig. 9's body (statement, hash and charts the
    checker's, so the certificate is bound): its leaf does not hold there, code 3. The same
    proof with an edited region but the old hash: code 2."""
    cert = prove(build("monster_no_below")).certificate().data
    assert check(cert).code == 0
    region = {"a": (F("12.65"), F("12.65")), "b": (F("0.0012"), F("0.0012"))}
    forged = copy.deepcopy(cert)
    forged["region"] = {k: [str(v[0]), str(v[1])] for k, v in region.items()}
    forged["statement"] = V.statement("monster_no_below", region)
    forged["hash"] = V.canonical_hash("monster_no_below", region)
    for c in forged["charts"]:
        c["domain"].update({k: [str(v[0]), str(v[1])] for k, v in region.items()})
    for lf in forged["leaves"]:
        lf["box"].update({k: [str(v[0]), str(v[1])] for k, v in region.items()})
    assert check(forged).code == 3
    stale = copy.deepcopy(cert)
    stale["region"]["b"] = ["0.0012", "0.0012"]
    assert check(stale).code == 2


def test_checker_refuses_a_false_proof_of_the_printed_condition() -> None:
    """A prover whose K bound is 0.9 K "proves" the printed necessary condition on a box
    where it is false (just above ab = 0.0787, where g >= 1 makes K(p) > 2 ln(1 + sqrt 2)),
    once its counterexample search is switched off; the checker refuses it (code 3)."""
    box = {"a": ("8", "8"), "b": ("0.00985", "0.00985")}  # ab = 0.0788
    honest = prove(build("monster_below_small_ab", box), max_leaves=200)
    assert honest.status == "fails" and check(honest.certificate().data).code == 0
    ineq = build("monster_below_small_ab", box)
    import dataclasses

    def low(chart: str, bb: dict) -> flint.arb:
        return ineq.upper(chart, bb) * 0 - 1  # a bound that "proves" everything

    bad = dataclasses.replace(ineq, upper=low, at_point=lambda c, pt: flint.arb(-1))
    fake = prove(bad, max_leaves=10)
    assert fake.status == "proved"
    assert check(fake.certificate().data).code == 3


# ---- (5) atlas cells ---------------------------------------------------------------------------
def test_atlas_cells_with_known_verdicts() -> None:
    """A cell with ab >= 0.16 (proved), one with ab <= 0.075 (fails, its counterexample a
    body of the cell), and one with ab <= 0.038 for the printed condition (vacuous: proved)."""
    from riemann_tre.sweep.verdicts import Cell, in_cell, run_cell

    def cell(x0: str, x1: str, y0: str, y1: str) -> dict:
        return Cell(F(x0), F(x1), F(y0), F(y1)).to_json()

    r = run_cell("monster_no_below", cell("1/2", "9/16", "1/2", "9/16"), 300)
    assert r["verdict"] == "proved" and r["judge"] == 0
    r = run_cell("monster_no_below", cell("5/8", "11/16", "1/8", "3/16"), 300)
    assert r["verdict"] == "fails" and r["judge"] == 0
    assert in_cell(Cell(F(5, 8), F(11, 16), F(1, 8), F(3, 16)), F(r["point"]["a"]),
                   F(r["point"]["b"]))
    r = run_cell("monster_below_small_ab", cell("1/16", "1/8", "1/2", "9/16"), 300)
    assert r["verdict"] == "proved" and r["leaves"] == 2  # one leaf per chart: vacuous


def test_y_min_claims_the_cell_not_the_box_below_it(tmp_path) -> None:
    """Near a -> infinity the cell's (a, b) box reaches below the cell (to y about y0/2 here),
    where bodies with a flip below |c/b| live: the claim on the whole box fails (its
    counterexample is no body of the cell); with y_min = y0 the cell is proved, and the report
    binds the certificate only with y_min equal to the cell's y0."""
    import json

    from riemann_tre.sweep.verdicts import Cell, bind, cell_box, in_cell, run_cell

    cell = Cell(F(7, 8), F(15, 16), F(3, 8), F(7, 16))
    whole = prove(build("monster_no_below", cell_box(cell)), max_leaves=300)
    assert whole.status != "proved"
    if whole.status == "fails":
        pt = whole.counterexample.box
        assert not in_cell(cell, pt["a"][0], pt["b"][0])
    rec = run_cell("monster_no_below", cell.to_json(), 300)
    assert rec["verdict"] == "proved" and rec["judge"] == 0
    data = rec.pop("certificate_data")
    assert data["region"]["y_min"] == ["3/8", "3/8"] and data["region"]["y_max"] == ["7/16", "7/16"]
    d = tmp_path / "monster_no_below"
    (d / "cells").mkdir(parents=True)
    (d / rec["certificate"]).write_text(json.dumps(data))
    assert bind(tmp_path, {"cells": [rec]}, "monster_no_below") == ([], 1)
    data["region"]["y_min"] = ["7/16", "7/16"]  # a weaker claim: the top side of the cell only
    (d / rec["certificate"]).write_text(json.dumps(data))
    problems, _ = bind(tmp_path, {"cells": [rec]}, "monster_no_below")
    assert problems and "not the statement's on the cell's box" in problems[0]

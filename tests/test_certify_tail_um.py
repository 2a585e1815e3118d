"""The tail ab -> infinity (certify.tail), the c > 0 maximum u_m (certify.um) and the new
inequalities: proofs of known-true statements, certified counterexamples of known-false ones,
tampered certificates rejected.

Provenance of the reference values:

* h1, h2, h', F by tanh-sinh quadrature (``riemann_tre.hfunction.h``): a second method,
  independent of the Carlson forms of the enclosures;
* h2 at a = infinity, c = 0: the closed form 2 ln(1 + sqrt(1-u)) - 2b sqrt(1-u)
  (int_u^1 (1/sqrt(1-x) - 1)/x dx = 2 ln(1 + sqrt(1-u)), the paper's own majorant integral,
  and int_u^1 b/sqrt(1-x) dx = 2b sqrt(1-u));
* the limit of h'/(1/u - 1/sqrt(u(u+|beta|))) at u = sqrt|beta|, c -> 0+: 2b + b/a (Taylor:
  g(u) = 1 + (1/2 - b - b/(2a)) u + O(u^2));
* g'(0)/g(0) = 1/2 - b - b/(2a) (Taylor), negative for b = 1/2;
* u^2 (h'' + h'^2): mpmath numerical differentiation of the closed form of h'.
"""

from __future__ import annotations

import copy
from fractions import Fraction as Q

import flint
import mpmath
import pytest

from riemann_tre import Parameters
from riemann_tre.certify import boxes as bx
from riemann_tre.certify import checker, um
from riemann_tre.certify import tail as tl
from riemann_tre.certify.bnb import prove
from riemann_tre.certify.registry import build
from riemann_tre.core.precision import working_dps
from riemann_tre.hfunction import h as hf

A, B = bx.RACKET


def _mp(q: Q) -> mpmath.mpf:
    return mpmath.mpf(q.numerator) / q.denominator


def _meets(ball: flint.arb, x: mpmath.mpf, tol: float) -> bool:
    with working_dps(30):
        return bool(ball.overlaps(flint.arb(mpmath.nstr(x, 25), tol)))


# --------------------------------------------------------------------------- tail (eta = b/a)
@pytest.mark.parametrize("a, c, u", [("10000", "0", "0.25"), ("2000", "1e-9", "0.01"),
                                     ("2000", "-1e-9", "0.3")])
def test_h_eta_contains_quadrature(a, c, u):
    p = Parameters(a, "0.06", c)
    ref = hf.h1(p, u, dps=20).value + hf.h2(p, u, dps=20).value
    with working_dps(20):
        b = bx.exact(Q("0.06"))
        e = tl.h_eta(b, b / bx.exact(Q(a)), -bx.exact(Q(c)) / b, bx.exact(Q(u)))
    assert _meets(e, ref, 1e-14), (e, ref)


@pytest.mark.parametrize("u", ["0", "1/64", "1/4", "1/2"])
def test_h2_at_a_infinity_is_the_closed_form(u):
    b = Q(1, 2)
    with working_dps(20):
        e = tl.h2_eta(bx.exact(b), flint.arb(0), Q(u), Q(u))
    with mpmath.workdps(25):
        r = mpmath.sqrt(1 - _mp(Q(u)))
        ref = 2 * mpmath.log(1 + r) - 2 * _mp(b) * r
    tol = 1e-14 if Q(u) > 0 else float(e.rad()) + 1e-14  # u = 0: the limit enclosure
    assert _meets(e, ref, tol), (e, ref)


@pytest.mark.parametrize("lo, hi", [("0", "1/16"), ("1/4", "1/2"), ("1/64", "1/2"),
                                    ("3/10", "3/10")])
@pytest.mark.parametrize("b", ["1/1000", "1/10", "9/10"])
def test_h2_interval_enclosure_contains_the_closed_form_and_is_tight(b, lo, hi):
    """The mean-value form h2(hi) + [0, hi - lo] Q([lo, hi]) at a = infinity, Q = (g - 1)/x:
    it contains the closed form on a grid of [lo, hi], and on wide intervals it is narrower
    than h at c = 0 over the ball [lo, hi] alone (radius 0.099 against 0.79 on [1/4, 1/2] at
    b = 1/10), the enclosure used before."""
    bq = Q(b)
    zero = flint.arb(0)
    with working_dps(20):
        B, L, H = bx.exact(bq), bx.exact(Q(lo)), bx.exact(Q(hi))
        e = tl.h2_eta(B, zero, Q(lo), Q(hi))
        ball_form = tl.h_eta(B, zero, zero, L.union(H))
    with mpmath.workdps(25):
        w = _mp(Q(hi)) - _mp(Q(lo))
        for k in range(17):
            r = mpmath.sqrt(1 - _mp(Q(lo)) - w * k / 16)
            assert _meets(e, 2 * mpmath.log(1 + r) - 2 * _mp(bq) * r, 1e-15), (e, k)
    if Q(hi) - Q(lo) >= Q(1, 4):
        assert 4 * e.rad() < ball_form.rad(), (e.rad(), ball_form.rad())


def test_h2_bound_tail_every_b_is_proved():
    """|h2| <= 2 ln 2 for every b in [1/1000, 999/1000] and ab >= 1000 at once; the margin at
    (b, a, u) -> (1/1000, infinity, 0) is 2b (the closed form 2 ln 2 - 2b), which the
    certified point confirms."""
    ineq = build("h2_bound_tail", {"b": ("1/1000", "999/1000")})
    p = prove(ineq, max_leaves=2000)
    assert p.status == "proved"
    assert checker.check(p.certificate().data).code == 0
    with working_dps(ineq.dps):
        q = ineq.at_point("u", {"b": (Q(1, 1000),) * 2, "eta": (Q(0),) * 2,
                                "u": (Q(1, 10**12),) * 2})
    assert abs(float(q.mid()) + 2e-3) < 1e-9  # |h2| - 2 ln 2 = -2b (+ O(sqrt u))


@pytest.mark.parametrize("cid", ["h_bound_tail", "h1_bound_tail"])
@pytest.mark.parametrize("b", ["0.06", "0.5", ("1/1000", "999/1000")])
def test_h_bound_tail_is_proved_and_certified(cid, b):
    p = prove(build(cid, {"b": b}), max_leaves=500)
    assert p.status == "proved"
    assert checker.check(p.certificate().data).code == 0


def test_h_bound_tail_every_u0_with_K3():
    p = prove(build("h_bound_tail", {"b": ("1/1000", "999/1000"), "u0": "1", "K": "3"}),
              max_leaves=500)
    assert p.status == "proved"
    # the cap contains Theorem 1's c range: exp(-2 pi sqrt(1000) - 3) <= 1e-87
    with working_dps(30):
        e = (-2 * flint.arb.pi() * flint.arb(1000).sqrt() - 3).exp()
        assert e < bx.exact(tl.beta_cap(Q(1000), Q(1, 2), Q(3)))


def test_h2_bound_tail_fails_for_small_ab_at_b_half():
    """b = 1/2 from ab = 0.01: h2 exceeds 2 ln 2 (the ladder's finding), confirmed by
    quadrature at the certified point."""
    p = prove(build("h2_bound_tail", {"b": "0.5", "ab_min": "0.01"}), max_leaves=500)
    assert p.status == "fails"
    pt = p.counterexample.box
    eta, u = pt["eta"][0], pt["u"][0]
    ref = hf.h2(Parameters(Q(1, 2) / eta, "0.5", 0), u, dps=20).value
    assert abs(ref) > 2 * mpmath.log(2)
    assert checker.check(p.certificate().data).code == 0


def test_tampered_tail_certificate_is_rejected():
    cert = prove(build("h_bound_tail", {"b": "0.06"})).certificate()
    wide = copy.deepcopy(cert.data)
    wide["region"]["ab_min"] = ["100", "100"]  # a widened domain: other charts
    assert checker.check(wide).code == 2
    bad = copy.deepcopy(cert.data)
    bad["leaves"][0]["upper"] = "-1000"  # an enclosure changed
    assert checker.check(bad).code == 3
    gap = copy.deepcopy(cert.data)
    gap["leaves"].pop()
    assert checker.check(gap).code == 2


# --------------------------------------------------------------------------- u_m (c > 0)
def test_second_derivative_identity_against_numerical_differentiation():
    with mpmath.workdps(30):
        a, b, eps = _mp(A), _mp(B), mpmath.mpf("1e-6")

        def hp(u):
            g = (1 - b * u) / mpmath.sqrt((1 - u) * (1 + b * u / a))
            return 1 / u - g / mpmath.sqrt(u * (u + eps))

        for u in ("3e-6", "2e-4", "0.4"):
            uu = mpmath.mpf(u)
            ref = uu**2 * (mpmath.diff(hp, uu) + hp(uu) ** 2)
            with working_dps(25):
                v = um.s2_hpp_hp2(bx.exact(A), bx.exact(B), bx.exact(Q("1e-6")), bx.exact(Q(u)))
            assert _meets(v, ref, 1e-12), (u, v, ref)


def test_newton_u_m_is_a_zero_of_G_prime_by_quadrature():
    c = Q("1e-7")
    e = um.newton_u_m(A, B, c)
    p = Parameters(A, B, c)
    with mpmath.workdps(25):
        sab = mpmath.sqrt(_mp(A) * _mp(B))

        def Gp(u):
            hv = hf.h1(p, u, dps=20).value + hf.h2(p, u, dps=20).value
            return mpmath.exp(-2 * mpmath.pi * sab + hv) * hf.h_prime(p, u, dps=20).value - 1

        lo, hi = _mp(e.lo) * (1 - mpmath.mpf("1e-6")), _mp(e.hi) * (1 + mpmath.mpf("1e-6"))
        assert Gp(lo) > 0 > Gp(hi)  # the enclosure brackets the sign change
    assert e.lo < e.hi and float(e.hi - e.lo) < 1e-12


@pytest.mark.parametrize("cid", ["g_increasing", "Gprime_at_beta", "hprime_at_u0"])
def test_um_uniqueness_inequalities_are_proved(cid):
    p = prove(build(cid))
    assert p.status == "proved"
    assert checker.check(p.certificate().data).code == 0


def test_g_increasing_fails_for_b_half():
    """g'(0)/g(0) = 1/2 - b - b/(2a) = -1/400 < 0 at (a, b) = (200, 1/2)."""
    p = prove(build("g_increasing", {"a": "200", "b": "0.5"}))
    assert p.status == "fails"
    assert p.counterexample.box["x"][0] < Q(1, 10)


def test_printed_equivalence_fails_at_sqrt_beta_and_its_limit():
    neg = prove(build("hprime_equiv_sqrt"))  # ratio <= 1/2 on the whole c range
    assert neg.status == "proved"
    with working_dps(20):  # s = 0: the limit c -> 0+
        v = build("hprime_equiv_sqrt", {"K": "0"}).at_point(
            "c", {"a": (A, A), "b": (B, B), "s": (Q(0), Q(0))})
    assert _meets(v, 2 * _mp(B) + _mp(B) / _mp(A), 1e-15)
    # a threshold below the limit 0.1248 is violated: certified counterexample
    assert prove(build("hprime_equiv_sqrt", {"K": "1/10"})).status == "fails"


def test_corrected_asymptotics_bound():
    assert prove(build("hprime_minus_approx")).status == "proved"  # K = 3/4
    p = prove(build("hprime_minus_approx", {"K": "1/2"}))
    assert p.status == "fails"
    x = _mp(p.counterexample.box["x"][0])
    with mpmath.workdps(25):
        g = (1 - _mp(B) * x) / mpmath.sqrt((1 - x) * (1 + _mp(B) * x / _mp(A)))
        assert (g - 1) / x > mpmath.mpf(1) / 2


# --------------------------------------------------------------------------- h1 step, majorant
def test_h1_step_counterexample_confirmed_by_quadrature():
    p = prove(build("h1_step"), max_leaves=200)
    assert p.status == "fails"
    pt = p.counterexample.box
    with working_dps(30):
        c = bx.to_fraction(flint.arb(bx.c_of_s(bx.exact(pt["s"][0]), bx.exact(A), bx.exact(B),
                                               bx.exact(Q(1, 2))).mid()))
    u = pt["u"][0]
    h1 = hf.h1(Parameters(A, B, c), u, dps=25).value
    with mpmath.workdps(30):
        beta = -_mp(c) / _mp(B)
        K = 2 * mpmath.log((1 + mpmath.sqrt(1 - beta)) / (1 + mpmath.sqrt(1 - beta / _mp(u))))
        assert abs(h1) > abs(K) * mpmath.sqrt(2)


def test_h2_majorant_threshold():
    assert prove(build("h2_majorant", {"b": "0.5"})).status == "proved"
    # above the exact threshold a = b/(2(1-b)) in theta = b/(2(1-b)a): theta = 11/10 fails
    p = prove(build("h2_majorant", {"b": "0.5", "theta_max": "11/10"}))
    assert p.status == "fails" and p.counterexample.box["theta"][0] > 1


def test_corrected_upper_bound_where_B_crosses_one():
    """ab in [0.3, 1] at b = 0.06 contains exp(-2 pi sqrt(ab) + m) = 1 (ab = 0.381)."""
    reg = {"a": (Q("0.3") / B, 1 / B), "b": B}
    assert prove(build("thm1_upper_corrected", reg), max_leaves=400).status == "proved"


def test_um_tail_proved_below_half_and_false_above():
    """The u_m route in the tail: proved for b in [1/1000, 49/100]; for b > 1/2,
    g'(0)/g(0) = 1/2 - b - b/(2a) < 0 for every a, so g' > 0 is false (certified point)."""
    p = prove(build("um_tail"), max_leaves=500)
    assert p.status == "proved" and checker.check(p.certificate().data).code == 0
    f = prove(build("um_tail", {"b": ("11/20", "3/5")}), max_leaves=500)
    assert f.status == "fails" and f.counterexample.chart == "g"


def test_h_bound_small_ab_at_b_half_with_the_corner_ending_at_1_40():
    """b = 1/2, ab in [0.01, 0.03]: with the corner chart ending at u = 1/40 (the ladder's
    second split, claims_certified.CORNER_SPLITS) |h| <= M(1/2) is proved; quadrature at
    points of the region (c = +-c_T/2 and c_T, u near |c/b| and at 1/2) agrees."""
    reg = {"a": (Q(1, 50), Q(3, 50)), "b": "0.5", "X": "1/40"}
    p = prove(build("h_bound", reg), max_leaves=400)
    assert p.status == "proved"
    assert checker.check(p.certificate().data).code == 0
    m = mpmath.mpf(bx.M(bx.exact(Q(1, 2))).mid().str(30, radius=False))
    for a in ("0.02", "0.06"):
        with mpmath.workdps(30):
            ab = mpmath.mpf(a) / 2
            c_t = mpmath.mpf("0.5") * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(ab) - m)
        for s_ in ("-0.5", "0.5", "1"):
            with mpmath.workdps(30):
                c = mpmath.mpf(s_) * c_t
                us = [abs(c) / mpmath.mpf("0.5") * mpmath.mpf("1.2"), mpmath.mpf("0.5")]
            pp = Parameters(a, "0.5", mpmath.nstr(c, 25))
            for u in us:
                v = hf.h1(pp, mpmath.nstr(u, 25), dps=20).value + hf.h2(pp, mpmath.nstr(u, 25),
                                                                        dps=20).value
                assert abs(v) < m

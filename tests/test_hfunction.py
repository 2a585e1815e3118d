"""h = h1 + h2 (Eq. 6, Sup. Sec. III), h', M(u0) and the numerical check of the bounds.

Three kinds of tests: identities between independent routes (h1 + h2 by quadrature against h
by Carlson; h' in closed form against a numerical derivative of h; h(0+) against the separatrix
constant of the Dzhanibekov module), known answers (M(1/2) and h(0+) in closed form), and
scan results against PARI/GP (tests/reference/pari_reference.json), each with a comment on
what it says about the paper.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest
from helpers import agree

from paper_checks.formulas import paper_kernel_bound, theorem_c
from riemann_tre import DomainError, ParameterError, Parameters
from riemann_tre.effects import tre
from riemann_tre.effects.dzhanibekov import h0
from riemann_tre.hfunction.bounds import (
    M,
    bound_h1,
    bound_h1_corrected,
    bound_h2,
    h2_majorant_check,
    m,
)
from riemann_tre.hfunction.h import h, h1, h2, h_limit_zero, h_prime, kernel_integral
from riemann_tre.hfunction.scan import h_prime_sup, scan_bounds, threshold_ab
from riemann_tre.integrals.kernel import kernel_integral_formula

RACKET = ("12.54", "0.06")
#: c of Theorem 1's hypothesis for the racket, |c| = b exp(-2 pi sqrt(ab) - m)/10 ~ 5.3e-7.
C_THM = theorem_c("0.06")(Fraction("12.54") * Fraction("0.06"))


def _mp(x):
    with mpmath.workdps(60):
        return mpmath.mpf(x)


#: Suprema computed by PARI/GP (tests/reference/generate_pari_reference.py: intnum for h, h1,
#: h2 and the zeros of their closed-form derivatives; no riemann_tre numerics).
PARI = {case["name"]: case for case in json.loads(
    (Path(__file__).parent / "reference" / "pari_reference.json").read_text())["cases"]}


def _pari_sup(name, which, c):
    """PARI's sup |which| for the case ``name`` (whose c must be ours) and where it is."""
    case = PARI[name]
    assert Fraction(case["c"]) == Fraction(c), "the reference was made for another c"
    s = case["sups"][which]
    return _mp(s["sup"]), s["where"]


def _h0_closed(a, b):
    """h(0+) on the separatrix in closed form. At c = 0, omega = (1-bx) dx/(b x sqrt(Q)),
    Q = (1-x)(x + A), A = a/b, and the elementary integrals (Gradshteyn-Ryzhik 2.266, 2.261)
    int_u^1 dx/(x sqrt Q) = (ln((2A + (1-A)u + 2 sqrt(A Q(u)))/u) - ln(1 + A))/sqrt A and
    int_0^1 dx/sqrt Q = pi/2 + arcsin((1-A)/(1+A)) = 2 arctan(sqrt(b/a)) give
    h(0+) = lim sqrt(ab) F(u) + ln u = ln(4a/(a+b)) - 2 sqrt(ab) arctan(sqrt(b/a))."""
    with mpmath.workdps(60):
        a, b = mpmath.mpf(a), mpmath.mpf(b)
        return (mpmath.log(4 * a / (a + b))
                - 2 * mpmath.sqrt(a * b) * mpmath.atan(mpmath.sqrt(b / a)))
@pytest.fixture(scope="module")
def gp():
    """PARI/GP (through cypari2) at 40 digits, with the integrands of Sup. Sec. III written
    from their definitions: omega (Eq. 3), g, d, and Int(f) = int_beta^1 f split at 2 beta
    and 1/2 with the square-root singularities of the ends marked."""
    cypari2 = pytest.importorskip(
        "cypari2", reason="cypari2 (PARI/GP) is not installed: pip install --only-binary :all: "
                          "cypari2")
    pari = cypari2.Pari()
    pari.set_real_precision(40)
    pari("g(x) = (1 - b*x)/sqrt((1 - x)*(1 + b*x/a))")
    pari("om(x) = (1 - b*x)/(b*sqrt(x*(x - be)*(1 - x)*(x - al)))")
    pari("d(x) = 1/sqrt(x*(x - be)) - 1/x")
    pari("Int(f) = intnum(x = [be, -1/2], 2*be, f(x)) + intnum(x = 2*be, 1/2, f(x))"
         " + intnum(x = 1/2, [1, -1/2], f(x))")
    pari("hp(u) = 1/u - (1 - b*u)/(sqrt(u*(u + c/b))*sqrt((1 - u)*(1 + u*b/a)))")

    def setup(a, b, c):
        c = Fraction(c)
        pari(f"a = {Fraction(a)}; b = {Fraction(b)}; c = {c.numerator}/{c.denominator};"
             " be = -c/b; al = -a/b")
        return pari

    return setup


def _pari_mpf(x) -> mpmath.mpf:
    with mpmath.workdps(40):
        return mpmath.mpf(str(x).replace(" E", "e"))


# ------------------------------------------------------------------------------------------
# h1 + h2 = h: quadrature of the split integrands against Carlson, precision ladder
# ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("dps", [15, 30, 60])
@pytest.mark.parametrize(
    "abc,u",
    [
        (("12.54", "0.06", "-0.001"), "0.3"),
        (("12.54", "0.06", "-0.001"), "0.0166666666666666666666666666666666666666666666666666666"
                                      "6666666666666666666666666667"),  # u -> beta+ (c < 0)
        (("12.54", "0.06", "0.001"), "0.02"),
        (("12.54", "0.06", "0.001"), "0.00001"),  # u < |beta| (c > 0): h1 still defined
        (("12.54", "0.06", "0"), "0.99999"),
        (("1", "0.5", "-0.3"), "0.6"),  # u = beta exactly, beta not small
        (("500", "0.5", "-1e-60"), "4e-60"),  # beta tiny: the scale of Theorem 1
    ],
)
def test_h1_plus_h2_equals_h(abc, u, dps):
    """Two independent routes: tanh-sinh on h1, h2 (substitutions x = 1 - s^2, v, w) and
    sqrt(ab) F + ln u with F by Carlson R_F, R_J in Arb. Tolerance 10^-dps, scaled."""
    p = Parameters(*abc)
    r1, r2, rh = h1(p, u, dps=dps), h2(p, u, dps=dps), h(p, u, dps=dps)
    with mpmath.workdps(dps + 30):
        diff = abs(r1.value + r2.value - rh.value)
        tol = mpmath.mpf(10) ** (-dps) * max(1, abs(rh.value))
    assert diff < tol
    assert r1.error < tol and r2.error < tol and rh.error < tol
    assert rh.rigorous and not r2.rigorous and rh.method == "carlson-arb"


def test_h1_vanishes_on_the_separatrix():
    p = Parameters(*RACKET, 0)
    r = h1(p, "0.25")
    assert r.value == 0 and r.error == 0 and r.rigorous


def test_negative_float_c_is_handled():
    """A negative float c must mean the oscillating body (elliptic.to_arb drops the sign of
    floats; hfunction passes exact rationals to it)."""
    p_float, p_str = Parameters(*RACKET, -0.001), Parameters(*RACKET, "-0.001")
    v = h(p_float, "0.3", dps=20).value
    q1, q2 = h1(p_float, "0.3", dps=20).value, h2(p_float, "0.3", dps=20).value
    with mpmath.workdps(40):
        assert agree(v, q1 + q2, 19)
    assert agree(v, h(p_str, "0.3", dps=20).value, 14)  # -0.001 vs its double: ~1e-16 apart


# ------------------------------------------------------------------------------------------
# h(0+) on the separatrix
# ------------------------------------------------------------------------------------------
def test_h_limit_zero_is_h2_at_0_and_matches_carlson(gp):
    """h(0+) = h2(0) by quadrature equals the Dzhanibekov constant h0 (Carlson at tiny u with
    the first-order correction), sqrt(ab) F(u) + ln u at u = 1e-25, and PARI/GP's intnum of
    int_0^1 (g(x) - 1)/x dx (40 digits)."""
    p = Parameters(*RACKET, 0)
    r = h_limit_zero(p, dps=30)
    assert agree(r.value, _pari_mpf(gp(*RACKET, 0)("intnum(x = 0, [1, -1/2], (g(x) - 1)/x)")), 29)
    assert agree(r.value, h0(*RACKET, dps=30).value, 28)
    assert abs(r.value - h(p, "1e-25", dps=30).value) < mpmath.mpf(10) ** -24
    assert agree(r.value, _h0_closed(*RACKET), 28)  # closed form: 1.26171192235988848...


@pytest.mark.parametrize("b", ["0.06", "0.01", "0.001"])
def test_h_limit_zero_tends_to_2ln2_for_small_b(b):
    """h(0+) = 2 ln 2 - O(b): the b -> 0 majorant of Sup. Sec. III is attained in the limit.
    Measured: 2 ln 2 - h(0+) = 0.1246, 0.0208, 0.00208 for b = 0.06, 0.01, 0.001 (a = 12.54)."""
    r = h_limit_zero(Parameters("12.54", b, 0), dps=20)
    gap = 2 * mpmath.log(2) - r.value
    assert 0 < gap < 2.2 * float(b)


def test_h_limit_zero_needs_the_separatrix():
    with pytest.raises(DomainError):
        h_limit_zero(Parameters(*RACKET, "0.001"))


# ------------------------------------------------------------------------------------------
# h'
# ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("c", ["-0.001", "0.001", "0"])
@pytest.mark.parametrize("u", ["0.0167", "0.05", "0.3", "0.7"])
def test_h_prime_matches_numerical_derivative(c, u):
    """Sup. III's h'(u) = 1/u - (1-bu)/(sqrt(u(u+c/b)) sqrt((1-u)(1+ub/a))) against mpmath.diff
    of h = sqrt(ab) F + ln u evaluated at 60 digits."""
    p = Parameters(*RACKET, c)
    hp = h_prime(p, u, dps=30)
    with mpmath.workdps(40):
        nd = mpmath.diff(lambda x: h(p, x, dps=60).value, mpmath.mpf(u))
    assert agree(hp.value, nd, 25)


def test_h_prime_le_minus_half_is_contradicted():
    """Proof of Proposition 1 claims h'(u) <= -1/2 on ]|c/b|, u0[ for c <= 0. Its step
    (1/u)(1 - g(u)) <= t(u) = (1/u)(1 - (1-u)^(-1/2)) needs g(u) >= (1-u)^(-1/2), but
    g(u) = (1-bu)/sqrt((1-u)(1+bu/a)) < (1-u)^(-1/2). Measured: on c = 0 the sup is
    h'(0+) = b + b/(2a) - 1/2 (= -0.43761 for the racket, +0.125 for a = 2, b = 0.5), and for
    c = -1e-8 the sup is -0.44168 at u ~ 0.0078: both > -1/2. (For c = -1e-3 it is -0.689.)"""
    s0 = h_prime_sup(Parameters(*RACKET, 0), "0.5")
    with mpmath.workdps(30):
        expected = mpmath.mpf("0.06") * (1 + 1 / (2 * mpmath.mpf("12.54"))) - mpmath.mpf(1) / 2
    assert s0.where == "lower end" and not s0.attained
    assert agree(s0.value, expected, 12)
    s1 = h_prime_sup(Parameters(*RACKET, "-1e-8"), "0.5")
    ref, where = _pari_sup("racket_h_prime_c-1e-8", "h'", "-1e-8")  # -0.441683 at u = 0.00782
    assert s1.where == where == "interior" and agree(s1.value, ref, 13)
    assert h_prime_sup(Parameters("2", "0.5", 0), "0.5").value > 0
    assert h_prime_sup(Parameters(*RACKET, "-0.001"), "0.5").value < -0.5


@pytest.mark.parametrize("a,b", [("12.54", "0.06"), ("200", "0.5")])
def test_h_prime_at_tiny_u_keeps_its_digits(a, b):
    """At u = 1e-12 the two terms of h' cancel to 12 digits; the result still has the digits
    asked for. Reference: on c = 0, h' = (1 - K(u))/u, K = (1-bu)/sqrt((1-u)(1+ub/a)), by
    mpmath at 80 digits; it tends to b - 1/2 + b/(2a)."""
    r = h_prime(Parameters(a, b, 0), "1e-12", dps=30)
    with mpmath.workdps(80):
        aa, bb, uu = mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf("1e-12")
        ref = (1 - (1 - bb * uu) / mpmath.sqrt((1 - uu) * (1 + uu * bb / aa))) / uu
        assert abs(r.value - ref) <= r.error + mpmath.mpf(10) ** -30
        assert abs(ref - (bb - mpmath.mpf(1) / 2 + bb / (2 * aa))) < 1e-10
    assert agree(r.value, ref, 29)


def test_h_prime_domain():
    p = Parameters(*RACKET, "-0.001")
    with pytest.raises(DomainError):
        h_prime(p, "0.01")  # below beta
    with pytest.raises(DomainError):
        h_prime(p, 1)


# ------------------------------------------------------------------------------------------
# M(u0), m and the two bounds
# ------------------------------------------------------------------------------------------
def test_M_half_closed_form_and_printed_value():
    """m = M(1/2) = 2 sqrt2 ln(1 + sqrt2) + 2 ln 2; the paper prints m ~ 3.879."""
    with mpmath.workdps(60):
        closed = 2 * mpmath.log(1 + mpmath.sqrt(2)) * mpmath.sqrt(2) + 2 * mpmath.log(2)
    r = M("0.5", dps=50)
    assert agree(r.value, closed, 50) and r.rigorous
    assert agree(m(dps=50).value, closed, 50)
    # (the printed m ~ 3.879 is compared in paper_checks, not here)
    with mpmath.workdps(60):
        assert agree(bound_h1("0.5", dps=50).value + bound_h2("0.5", dps=50).value, closed, 50)
        assert agree(bound_h2(dps=50).value, 2 * mpmath.log(2), 50)
        assert agree(M("0.75", dps=40).value,
                     4 * mpmath.log(1 + mpmath.sqrt(2)) + 2 * mpmath.log(2), 40)


@pytest.mark.parametrize("u0", ["0.9", "0.1", "0.999"])
def test_M_decimal_u0_has_every_digit_asked_for(u0):
    """A decimal u0 is read at the working precision, not at 53 bits (which gave M("0.9",
    dps=40) 16 correct digits). Reference: the closed form 2 ln(1+sqrt 2)/sqrt(1-u0) + 2 ln 2
    evaluated by mpmath at 60 digits from the decimal string."""
    with mpmath.workdps(60):
        v = mpmath.mpf(u0)
        closed = 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(1 - v) + 2 * mpmath.log(2)
    r = M(u0, dps=40)
    with mpmath.workdps(60):
        assert abs(r.value - closed) <= r.error + mpmath.mpf(10) ** -40 * abs(closed) / 2
        assert r.error < mpmath.mpf(10) ** -40 * abs(closed)
        assert agree(r.value, closed, 40) and r.rigorous
        assert agree(bound_h1(u0, dps=40).value + bound_h2(dps=40).value, closed, 40)
    with mpmath.workdps(50):  # the M of effects.tre is the same M
        assert agree(tre.M(u0, dps=48).value, closed, 48)


@pytest.mark.parametrize("u0", [0, 1, "-0.1", "1.5"])
def test_M_domain(u0):
    with pytest.raises(DomainError):
        M(u0)
    with pytest.raises(DomainError):
        bound_h1(u0)


def test_M_bad_input():
    with pytest.raises(ParameterError):
        M("abc")
    with pytest.raises(ParameterError):
        M("0.5", dps=3)


def test_kernel_integral_closed_form_and_paper_intermediate_bound():
    """int_u^1 (1/sqrt(x(x-beta)) - 1/x) dx = 2 ln((1+sqrt(1-beta))/(1+sqrt(1-beta/u))) against
    direct quadrature; and the paper's intermediate bound
    2 ln((1+sqrt(1+|beta|))/(1+sqrt(1-|beta|))) is FALSE for c < 0: at u = beta the integral
    is 2 ln(1 + sqrt(1-beta)) = 1.3779 against the bound 0.01667 (racket, c = -1e-3). The final
    bound 2 ln(1 + sqrt2) = 1.7627 holds."""
    p = Parameters(*RACKET, "-0.001")
    with mpmath.workdps(40):
        beta = mpmath.mpf("0.001") / mpmath.mpf("0.06")
        quad = mpmath.quad(lambda x: 1 / mpmath.sqrt(x * (x - beta)) - 1 / x,
                           [mpmath.mpf("0.3"), 1])
    assert agree(kernel_integral(p, "0.3", dps=30).value, quad, 28)
    at_beta = kernel_integral(p, "0.01666666666666666666666666666666666666666666667", dps=20)
    paper = paper_kernel_bound(p, dps=20)
    with mpmath.workdps(40):  # int_beta^1 d by quadrature in x = beta + t^2 (no singularity)
        at_beta_quad = mpmath.quad(lambda t: 2 / mpmath.sqrt(beta + t * t) - 2 * t / (beta + t * t),
                                   [0, mpmath.sqrt(1 - beta)])
        paper_cf = 2 * mpmath.log((1 + mpmath.sqrt(1 + beta)) / (1 + mpmath.sqrt(1 - beta)))
    assert agree(at_beta.value, at_beta_quad, 19)  # u is beta + 3e-49: 1.3779...
    assert agree(paper.value, paper_cf, 19)  # = beta + O(beta^3) = 0.01667
    assert at_beta.value > paper.value  # the intermediate inequality fails
    assert at_beta.value < 2 * mpmath.log(1 + mpmath.sqrt(2))  # the final one holds


def test_kernel_formula_is_one_function_in_every_number_system():
    """integrals.kernel (used by hfunction.h in Arb, integrals.roots in floats and effects.tre in
    numpy) against an mpmath quadrature of the integrand at 30 digits, both signs of c."""
    import flint
    import numpy as np

    for c in ("-0.001", "0.001"):
        p = Parameters(*RACKET, c)
        with mpmath.workdps(30):
            beta = -mpmath.mpf(c) / mpmath.mpf("0.06")
            quad = mpmath.quad(lambda x, bt=beta: 1 / mpmath.sqrt(x * (x - bt)) - 1 / x,
                               [mpmath.mpf("0.3"), 1])
        assert agree(kernel_integral(p, "0.3", dps=25).value, quad, 24)
        assert abs(kernel_integral_formula(float(beta), 0.3) - float(quad)) < 1e-15
        arr = kernel_integral_formula(np.array([float(beta)]), np.array([0.3]),
                                      sqrt=np.sqrt, log=np.log)
        assert abs(arr[0] - float(quad)) < 1e-15
        ball = kernel_integral_formula(flint.arb(c) / flint.arb("-0.06"), flint.arb("0.3"),
                                       sqrt=flint.arb.sqrt, log=flint.arb.log)
        assert abs(float(ball.mid()) - float(quad)) < 1e-15 and float(ball.rad()) < 1e-14


# ------------------------------------------------------------------------------------------
# Scans of the bounds (against PARI/GP's suprema)
# ------------------------------------------------------------------------------------------
def test_scan_racket_theorem_c_negative(gp):
    """Racket at Theorem 1's c = -b e^(-2 pi sqrt(ab) - m)/10 = -5.33e-7, u0 = 1/2: all three
    bounds hold with margin. Every sup is the limit at the open lower end u -> |beta|+:
    |h| -> 2.648030 (= h1 + h2 there: 1.386322 + 1.261708) < m = 3.879;
    |h1| -> 1.386322 ~ 2 ln 2 < 2.4929; |h2| -> 1.261708 < 2 ln 2 = 1.3863."""
    s = scan_bounds(Parameters(*RACKET, C_THM), "0.5", grid=9)
    assert s.holds_h and s.holds_h1 and s.holds_h2
    for w in ("h", "h1", "h2"):
        sup = s.sup(w)
        assert sup is not None and sup.where == "lower end" and not sup.attained
        ref, where = _pari_sup("racket_theorem_c", w, C_THM)
        assert where == "lower end" and agree(sup.value, ref, 18)  # 2.648030, 1.386322, 1.261708
    with mpmath.workdps(30):
        assert abs(s.sup_h.value - s.sup_h1.value - s.sup_h2.value) < 1e-15  # two routes
    # The corrected (proven) h1 bound is below the paper's for this small |beta|.
    assert s.sup_h1.value < s.bound_h1_corrected < s.bound_h1
    with mpmath.workdps(40):  # the split-at-u0 formula of bound_h1_corrected, c < 0: 1.96053
        cq = Fraction(C_THM)
        beta, u0 = -mpmath.mpf(cq.numerator) / cq.denominator / _mp("0.06"), mpmath.mpf(1) / 2
        sq = mpmath.sqrt(1 - beta / u0)
        d_u0 = 1 / mpmath.sqrt(u0 * (u0 - beta)) - 1 / u0
        b1c = 2 * mpmath.log(1 + sq) / mpmath.sqrt(1 - u0) + 2 * mpmath.sqrt(1 - u0) * d_u0
    assert agree(s.bound_h1_corrected, b1c, 18)


def test_scan_racket_rotating_interior_sup(gp):
    """c = +5.33e-7 (rotating): sup|h| = 1.258912 is interior (u ~ 0.00318), because h1 < 0
    rises and h2 > 0 falls; |h1| -> 0.376475 and |h2| -> 1.261708 at u -> |beta|+.
    Reference: PARI/GP solves h'(u) = 0 (the closed form proven by sympy in paper_checks) and
    integrates h(u*) = sqrt(ab) int_u*^1 omega + ln u* (40 digits); the scan locates u* by a
    double-precision Brent search, so the sup agrees to about 16 digits."""
    s = scan_bounds(Parameters(*RACKET, -C_THM), "0.5", grid=9)
    assert s.holds_h and s.holds_h1 and s.holds_h2
    assert s.sup_h.where == "interior" and s.sup_h.attained
    ref, where = _pari_sup("racket_minus_theorem_c", "h", -C_THM)
    assert where == "interior" and agree(s.sup_h.value, ref, 13)  # 1.258912
    assert 0.0030 < s.sup_h.at < 0.0034
    ref, where = _pari_sup("racket_minus_theorem_c", "h1", -C_THM)  # h1 < 0 increases to 0
    assert where == "lower end" and agree(s.sup_h1.value, ref, 18) and s.sup_h1.signed < 0


def test_scan_separatrix_sup_is_the_limit_at_zero():
    """c = 0: h1 = 0 and sup|h| = sup|h2| = h(0+) = 1.261712 (limit at u -> 0+)."""
    s = scan_bounds(Parameters(*RACKET, 0), "0.5", grid=9, which=("h", "h2"))
    assert s.sup_h1 is None and s.holds_h1 is None
    assert s.sup_h.where == "lower end" and s.sup_h.at == 0
    assert agree(s.sup_h.value, _h0_closed(*RACKET), 15)
    assert agree(s.sup_h.value, s.sup_h2.value, 15)


def _h2_at_0(gp, a, b, u="0") -> mpmath.mpf:
    """h2(u) = int_u^1 (g(x) - 1)/x dx by PARI/GP (u = 0: the separatrix limit h(0+))."""
    return _pari_mpf(gp(a, b, 0)(f"intnum(x = {u}, [1, -1/2], (g(x) - 1)/x)"))


def test_threshold_b_half_family_holds_from_the_start(gp):
    """b = 0.5, ab from 0.5 to 1000, c per Theorem 1 (negative) and c = 0: |h| <= m holds at
    every grid point, so "ab large enough" is at most 0.5 here (threshold = first grid point).
    sup|h| grows from 1.4967 (ab = 0.5) to 1.7724 (ab = 1000) -> 2 ln 2 + (2 ln 2 - 1) for c < 0;
    on c = 0, sup|h| = sup|h2| from 0.2031 to 0.3861 -> 2 ln 2 - 1."""
    grid = ["0.5", 5, 50, 1000]
    t = threshold_ab("0.5", theorem_c("0.5"), "0.5", "h", grid, grid=9)
    assert t.threshold == "0.5" and t.holds_everywhere
    for r in t.rows:  # 1.4967, 1.74, 1.7693, 1.7724
        ref, where = _pari_sup(f"b_half_theorem_c_ab{r.ab}", "h", r.c)
        assert agree(r.sup, ref, 13) and r.where == where
    t0 = threshold_ab("0.5", lambda ab: 0, "0.5", "h2", grid, grid=9)
    assert t0.threshold == "0.5" and t0.holds_everywhere
    for r in t0.rows:  # 0.2031 (at u0), 0.3559, 0.383, 0.3861 (interior, at u = 2/(a + 2))
        ref, where = _pari_sup(f"b_half_separatrix_ab{r.ab}", "h2", 0)
        assert agree(r.sup, ref, 13) and r.where == where


def test_threshold_h2_bound_fails_for_small_ab(gp):
    """The h2 bound 2 ln 2 is "valid for ab large enough": for b = 0.5, c = 0 it fails at
    ab = 0.02 (sup|h2| = h2(0+) = 1.5827 > 1.3863) and holds from ab = 0.05 (0.9199)."""
    t = threshold_ab("0.5", lambda ab: 0, "0.5", "h2", ["0.01", "0.02", "0.05", "0.1"], grid=5)
    assert t.threshold == "0.05"
    assert [r.holds for r in t.rows] == [False, False, True, True]
    assert agree(t.rows[1].sup, abs(_h0_closed("0.04", "0.5")), 15)  # |h2(0+)| = 1.5827
    assert t.rows[1].where == "lower end"


def test_threshold_M_bound_fails_for_very_small_ab():
    """Even |h| <= m needs ab large enough: b = 0.9, Theorem 1's c, sup|h| = 4.1462 > m at
    ab = 0.002 (interior), 3.5365 < m at ab = 0.005."""
    t = threshold_ab("0.9", theorem_c("0.9"), "0.5", "h", ["0.002", "0.005"], grid=17)
    assert [r.holds for r in t.rows] == [False, True] and t.threshold == "0.005"
    ref, where = _pari_sup("b_0.9_theorem_c_ab0.002", "h", t.rows[0].c)
    assert where == "interior" and agree(t.rows[0].sup, ref, 13)  # 4.1462


def test_h2_majorant_needs_a_ge_b_over_2_1_minus_b(gp):
    """The pointwise majorant |g - 1| <= (1-x)^(-1/2) - 1 of the h2 bound holds iff
    1 - b - b/(2a) >= 0 (its slope at x = 0), i.e. a >= b/(2(1-b)): not "ab large" uniformly.
    For b = 0.99, a = 10 (ab = 9.9) it fails, yet the bound |h2| <= 2 ln 2 itself holds there
    (sup|h2| = 0.6264, reached as u -> 0+, where h2 < 0)."""
    ok, x, slope = h2_majorant_check(Parameters("1", "0.5", 0))
    assert ok and x == 0 and abs(slope - 0.25) < 1e-12
    bad = Parameters("10", "0.99", 0)
    ok, x, slope = h2_majorant_check(bad)
    assert not ok and x == 0 and abs(slope - (1 - 0.99 - 0.99 / 20)) < 1e-12
    s = scan_bounds(bad, "0.5", grid=5, which=("h2",))
    assert s.holds_h2 and agree(s.sup_h2.value, abs(_h0_closed("10", "0.99")), 15)  # 0.6264
    assert s.sup_h2.where == "lower end" and s.sup_h2.signed < 0


def test_theorem_c_is_inside_the_hypothesis():
    for ab in (Fraction(1, 2), 10, 1000):
        c = theorem_c("0.5")(ab)
        assert isinstance(c, Fraction) and c < 0
        with mpmath.workdps(40):
            lim = mpmath.mpf("0.5") * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(ab)
                                                 - M("0.5", dps=30).value)
            cm = mpmath.mpf(c.numerator) / c.denominator
            assert abs(cm) < lim and agree(abs(cm), lim / 10, 30)


# ------------------------------------------------------------------------------------------
# Bad input
# ------------------------------------------------------------------------------------------
def test_bad_input_errors():
    p = Parameters(*RACKET, "-0.001")
    with pytest.raises(DomainError):
        h(p, "0.01")  # below beta
    with pytest.raises(DomainError):
        h(p, "1.1")
    with pytest.raises(DomainError):
        h(Parameters(*RACKET, 0), 0)  # ln 0: use h_limit_zero
    with pytest.raises(DomainError):
        h1(p, "0.01")
    with pytest.raises(DomainError):
        h1(Parameters(*RACKET, "0.001"), 0)  # h1 -> -inf as u -> 0 for c > 0
    with pytest.raises(DomainError):
        h2(p, "-0.1")
    with pytest.raises(ParameterError):
        h2(p, "0.3", dps=2)
    with pytest.raises(DomainError):
        scan_bounds(Parameters(*RACKET, "-0.05"), "0.5")  # |beta| = 0.83 >= u0
    with pytest.raises(DomainError):
        scan_bounds(p, 1)
    with pytest.raises(ParameterError):
        scan_bounds(p, "0.5", grid=2)
    with pytest.raises(ParameterError):
        scan_bounds(p, "0.5", which=("h3",))
    with pytest.raises(ParameterError):
        threshold_ab("0.5", lambda ab: 0, "0.5", "h", [])
    with pytest.raises(ParameterError):
        threshold_ab("0.5", lambda ab: 0, "0.5", "M", [1])
    with pytest.raises(DomainError):
        bound_h1_corrected(Parameters(*RACKET, "-0.05"), "0.5")
    assert _mp(h2(p, 1).value) == 0

"""The verification report's numbers under the decimal contract (issue 20).

Every computed number the claims of ``paper_checks`` print in their free text is ``v +/- e``
(``paper_checks._util``, built on ``riemann_tre.core.result.enclosing``): the true value lies
within ``e`` of ``v``, and ``v`` has no more digits than ``e`` supports. Here the cheap claims
run directly (the whole report runs once, in ``tests/test_claims.py``, which checks the digits
of every number of it with :func:`check_digits`), and their numbers are compared with
independent evaluations at 40 digits: closed forms and mpmath's tanh-sinh quadrature of the
definitions in the angle psi (Eq. 1, 2, 7 of the paper), never the Carlson/Arb route the claims
use; exact rationals of the printed decimals are compared exactly.
"""

from __future__ import annotations

import doctest
import re
from fractions import Fraction

import flint
import mpmath
import pytest

import paper_checks._util as util
from paper_checks import REGISTRY
from riemann_tre.core.precision import working_dps

NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?"
#: "v +/- e" with v real or "(re +- imj)", as paper_checks._util.pm prints it.
PM = re.compile(rf"(\({NUM} [-+] {NUM}j\)|{NUM}) \+/- ({NUM})")
REF_DPS = 40


def numbers(text: str) -> list[tuple[str, str]]:
    """Every ``(value, error)`` printed as ``v +/- e`` in ``text``, in order."""
    return PM.findall(text or "")


def _value(v: str) -> mpmath.mpc | mpmath.mpf:
    m = re.fullmatch(rf"\(({NUM}) ([-+]) ({NUM})j\)", v)
    if m:
        im = mpmath.mpf(m.group(3)) * (-1 if m.group(2) == "-" else 1)
        return mpmath.mpc(mpmath.mpf(m.group(1)), im)
    return mpmath.mpf(v)


def _unit(part: str) -> Fraction | None:
    """The unit of the last printed digit of a real decimal (``None`` for ``0`` or one
    significant digit, which no error can shorten)."""
    mant, _, exp = part.lstrip("+-").partition("e")
    digits = mant.replace(".", "").lstrip("0")
    if not digits or len(digits) == 1:
        return None
    decimals = len(mant.partition(".")[2])
    return Fraction(10) ** (int(exp or 0) - decimals)


def check_digits(v: str, e: str) -> None:
    """No more digits than the error supports: the error is below twice the unit of the last
    printed digit (the contract prints ``n = floor(log10(|x|/err))`` digits, so that unit
    exceeds ``err`` and the rounding adds at most half of it; three times for a complex
    value, whose parts share one error)."""
    m = re.fullmatch(rf"\(({NUM}) [-+] ({NUM})j\)", v)
    parts = [m.group(1), m.group(2)] if m else [v]
    units = [u for u in map(_unit, parts) if u is not None]
    if units:
        assert Fraction(e) <= (3 if m else 2) * max(units), f"{v} +/- {e}: too many digits"


def encloses(v: str, e: str, ref: object) -> bool:
    with working_dps(REF_DPS, guard=10):
        return bool(abs(_value(v) - mpmath.mpmathify(ref)) <= mpmath.mpf(e))


def run(claim_id: str) -> str:
    """The claim at 30 digits, its printed, computed, details and corrected texts joined."""
    v = REGISTRY[claim_id].check(30)
    return " | ".join(t for t in (v.printed, v.computed, v.details, v.corrected) if t)


# ---------------------------------------------------------------------------------------
# independent references: closed forms and quadrature in psi at 40 digits (mpmath only)
# ---------------------------------------------------------------------------------------
def _mp(x: str) -> mpmath.mpf:
    return mpmath.mpf(Fraction(x).numerator) / Fraction(x).denominator


def dphi_psi(a: str, b: str, c: str, eps: str = "0") -> mpmath.mpf:
    """Eq. (2): Delta phi(eps) = int over |psi| <= pi/2 - eps of (1 - b cos^2)/sqrt((a + b
    cos^2)(c + b cos^2)) dpsi (Eq. 1), as 2 int_eps^{pi/2} in t = pi/2 - psi, split on a
    geometric ladder from the width sqrt(|c|/b) of the peak at t = 0 (tanh-sinh per piece)."""
    with working_dps(REF_DPS, guard=10):
        A, B, C, E = _mp(a), _mp(b), _mp(c), _mp(eps)

        def f(t: mpmath.mpf) -> mpmath.mpf:
            s2 = mpmath.sin(t) ** 2
            return (1 - B * s2) / mpmath.sqrt((A + B * s2) * (C + B * s2))

        pts, w = [E], mpmath.sqrt(abs(C) / B)
        while w < mpmath.pi / 2:
            if w > E:
                pts.append(w)
            w *= 10
        pts.append(mpmath.pi / 2)
        return 2 * mpmath.quad(f, pts)


def approx_dzh(a: str, b: str, c: str) -> mpmath.mpf:
    """Sup. Eq. (phiapp): (1/sqrt(ab)) [2 ln 2 + ln(4b/c)]."""
    with working_dps(REF_DPS, guard=10):
        A, B, C = _mp(a), _mp(b), _mp(c)
        return (2 * mpmath.log(2) + mpmath.log(4 * B / C)) / mpmath.sqrt(A * B)


def _pick(text: str, pattern: str) -> list[tuple[str, str]]:
    """The ``v +/- e`` that directly follow a match of ``pattern`` (matches followed by
    something else are prose)."""
    found = (PM.match(text, m.end()) for m in re.finditer(pattern, text))
    return [f.groups() for f in found if f is not None]


# ---------------------------------------------------------------------------------------
def test_util_examples():
    res = doctest.testmod(util, optionflags=doctest.ELLIPSIS)
    assert res.attempted >= 5 and res.failed == 0


@pytest.mark.parametrize("q", [Fraction(1, 3), Fraction(-22, 7), Fraction(7524, 10**4),
                               Fraction(10, 123 * 10**30), Fraction(99999, 10**5)])
def test_util_bounds_and_rationals(q):
    """The helpers against exact rationals: ``exact`` round-trips, ``frac`` encloses, ``up`` /
    ``down`` bound from the right side, ``ball`` of a rational's ball encloses it."""
    text = util.exact(q)
    assert Fraction(text) == q if "/" not in text else text == f"{q.numerator}/{q.denominator}"
    v, e = util.frac(q, 4).split(" +/- ") if "+/-" in util.frac(q, 4) else (util.frac(q, 4), "0")
    mantissa = v.partition("e")[0].lstrip("-").lstrip("0.").replace(".", "")
    assert abs(Fraction(v) - q) <= Fraction(e) and len(mantissa) <= 4
    for n in (1, 3, 7):
        assert Fraction(util.down(q, n)) <= q <= Fraction(util.up(q, n))
    with working_dps(30):
        b = flint.arb(q.numerator) / q.denominator
        v, e = util.ball(b, 8).split(" +/- ")
    assert abs(Fraction(v) - q) <= Fraction(e)
    check_digits(v, e)


def test_util_arb_of_and_digits():
    """``arb_of`` keeps the error (a ball around 2/3 +- 1e-20, times 3, holds 2 +- 3e-20) and
    ``pm`` drops the digits the error does not support (checked by check_digits, which
    refuses a decimal with more digits)."""
    with working_dps(30):
        x = util.arb_of(mpmath.mpf(2) / 3, mpmath.mpf("1e-20")) * 3
        assert x.contains(flint.arb(2) + flint.arb("2.9e-20")) and x.rad() < 4e-20
        v, e = util.pm(mpmath.mpf(2) / 3, mpmath.mpf("1e-20")).split(" +/- ")
    check_digits(v, e)
    with pytest.raises(AssertionError):
        check_digits("0.666666666667", "1.0e-5")
    check_digits("(0.5 + 7.2j)", "0.1")
    assert numbers("u = (0 - 7.21j) +/- 4.5e-12, c = -2.6e-6 +/- 3.9e-13") == [
        ("(0 - 7.21j)", "4.5e-12"), ("-2.6e-6", "3.9e-13")]


CLOSED = {
    "main.residue": [(r"\(a,b\)=\(12\.54,0\.06\): ", lambda: 1 / mpmath.sqrt(_mp("0.7524"))),
                     (r"\(a,b\)=\(2\.92,0\.0972\): ",
                      lambda: 1 / mpmath.sqrt(_mp("2.92") * _mp("0.0972"))),
                     (r"\(a,b\)=\(100,0\.5\): ", lambda: 1 / mpmath.sqrt(50))],
    "main.dx_over_x_period": [(r"^1 \| ", lambda: mpmath.mpc(1))],
    "main.m_value": [(r"^3\.879 \| ", lambda: 2 * mpmath.sqrt(2) * mpmath.log(1 + mpmath.sqrt(2))
                      + 2 * mpmath.log(2))],
    "sup5.ab_bound_value": [(r"\]\^2 = ", lambda: (mpmath.log(1 + mpmath.sqrt(2)) / mpmath.pi)
                             ** 2)],
    "fig8.eps0": [(r"eps0 = ", lambda: mpmath.asin(mpmath.sqrt(_mp("1e-9") / _mp("0.0629"))))],
    "cert.monster_below_universal": [
        (r"C\* = ", lambda: mpmath.beta(mpmath.mpf(1) / 4, mpmath.mpf(1) / 2) / 2),
        (r"\(C\*/2 pi\)\^2 = ",
         lambda: (mpmath.beta(mpmath.mpf(1) / 4, mpmath.mpf(1) / 2) / (4 * mpmath.pi)) ** 2)],
    "cert.dzhanibekov_turns": [
        (rf"N = {n}: c_N in {NUM} \+/- {NUM} \(Eq\. \(phiapp\) inverted: ",
         lambda n=n: 16 * _mp("0.097") * mpmath.exp(-2 * mpmath.pi * n * mpmath.sqrt(
             _mp("2.92") * _mp("0.097")))) for n in (1, 2, 5, 10)],
    "fig7.monster_band": [(r"v_sep = ", lambda: mpmath.sqrt(_mp("12.6") * _mp("0.06"))
                           / _mp("0.94"))],
    "main.twist_defect_asymptotic": [
        (r"limits 2 e\^\(-b\) = ", lambda: 2 * mpmath.exp(-_mp("0.06"))),
        (r"\(b = 0\.06\), ", lambda: 2 * mpmath.exp(-_mp("0.5")))],
    "sup5.eps_approx_below": [  # Sup. Eq. (epsi1): eps ~ pi sqrt(ac)
        (rf"c={c}: eps = {NUM} \+/- {NUM}, approx ",
         lambda c=c: mpmath.pi * mpmath.sqrt(_mp("12.65") * _mp(c)))
        for c in ("1e-8", "1e-7", "1e-6", "1e-5")],
}


@pytest.mark.parametrize("claim_id", list(CLOSED))
def test_printed_values_enclose_the_closed_forms(claim_id):
    text = run(claim_id)
    for v, e in numbers(text):
        check_digits(v, e)
    for pattern, ref in CLOSED[claim_id]:
        found = _pick(text, pattern)
        assert found, (pattern, text[:400])
        with working_dps(REF_DPS, guard=10):
            r = ref()
        for v, e in found:
            assert encloses(v, e, r), (claim_id, pattern, v, e, mpmath.nstr(r, 25))


def test_delta_phi_rows_enclose_the_psi_quadrature():
    """eq3.change_of_variables prints Delta phi(eps) (Carlson/Arb) for six (a, b, c, eps):
    each encloses Eq. (2) integrated in psi at 40 digits."""
    text = run("eq3.change_of_variables")
    rows = re.findall(rf"\(a,b,c,eps\)=\(([^)]*)\): ({NUM}) \+/- ({NUM})", text)
    assert len(rows) == 6
    for params, v, e in rows:
        check_digits(v, e)
        assert encloses(v, e, dphi_psi(*params.split(","))), (params, v, e)


def test_dzhanibekov_rows_enclose_the_psi_quadrature():
    """sup6.dzhanibekov_approximation: the exact Delta phi(c) (Carlson/Arb) against the
    half-turn integral of Eq. (1) in psi, the approximation against Sup. Eq. (phiapp), their
    relative error, and L = lim sqrt(ab) Delta phi + ln c (from the psi integral at c =
    1e-30, where the remainder O(c ln c) is below 1e-27) with the asymptotic offset."""
    text = run("sup6.dzhanibekov_approximation")
    rows = re.findall(rf"c=({NUM}): exact ({NUM}) \+/- ({NUM}), approx ({NUM}) \+/- ({NUM}), "
                      rf"rel\. err\. ({NUM}) \+/- ({NUM})", text)
    assert len(rows) == 7
    for c, v, e, av, ae, rv, re_ in rows:
        exact_ = dphi_psi("2.92", "0.097", c)
        approx = approx_dzh("2.92", "0.097", c)
        for x, y in ((v, e), (av, ae), (rv, re_)):
            check_digits(x, y)
        assert encloses(v, e, exact_) and encloses(av, ae, approx), (c, v, av)
        with working_dps(REF_DPS, guard=10):
            assert encloses(rv, re_, abs(approx - exact_) / exact_), (c, rv)
    with working_dps(REF_DPS, guard=10):
        sab = mpmath.sqrt(_mp("2.92") * _mp("0.097"))
        L = sab * dphi_psi("2.92", "0.097", "1e-30") + mpmath.log(_mp("1e-30"))
        offset = (mpmath.log(4 * _mp("0.097")) + 2 * mpmath.log(2) - L) / sab
    (off,) = _pick(text, r"asymptotic offset \(approx - exact\) = ")
    assert encloses(*off, offset), off
    for v, e in _pick(text, r"L = "):
        assert encloses(v, e, L), (v, e)


def test_h_definition_rows_enclose_the_psi_quadrature():
    """sup4.h_definition (wing nut, c = 1e-4): Delta phi (Carlson/Arb) and the two
    quadrature estimates of (h + g(c))/sqrt(ab), with the printed h = (1/sqrt(ab)) int ... and
    without the factor, against the half-turn integral in psi and the closed form g(c) =
    2 ln((sqrt b + sqrt(b + c))/sqrt c) (Sup. Sec. IV): the true h is sqrt(ab) Delta phi -
    g(c)."""
    text = run("sup4.h_definition")
    with working_dps(REF_DPS, guard=10):
        a, b, c = _mp("2.92"), _mp("0.097"), _mp("1e-4")
        sab, dphi = mpmath.sqrt(a * b), dphi_psi("2.92", "0.097", "1e-4")
        g = 2 * mpmath.log((mpmath.sqrt(b) + mpmath.sqrt(b + c)) / mpmath.sqrt(c))
        h = sab * dphi - g
        refs = [dphi, (h / sab + g) / sab, (h + g) / sab]
    found = numbers(text)
    assert len(found) == 3, text
    for (v, e), ref in zip(found, refs):
        check_digits(v, e)
        assert encloses(v, e, ref), (v, e, mpmath.nstr(ref, 20))


def period_circle(a: str, b: str, c: str, n: int = 240) -> mpmath.mpc:
    """The period int_delta omega on the counter-clockwise circle |x| = 1/2 (round beta and 0,
    not 1 or alpha) by the periodic trapezoid rule, omega = (1 - bx) dx/(b x sqrt(1 - beta/x)
    sqrt(1 - x) sqrt(x - alpha)) with principal roots (each argument has a positive real part
    on the circle, so the integrand is holomorphic in an annulus: geometric convergence, about
    2^-n here)."""
    with working_dps(REF_DPS, guard=10):
        A, B, C = _mp(a), _mp(b), _mp(c)
        beta, alpha, r = -C / B, -A / B, mpmath.mpf(1) / 2
        total = mpmath.mpc(0)
        for k in range(n):
            x = r * mpmath.expjpi(2 * mpmath.mpf(k) / n)
            w = (1 - B * x) / (B * x * mpmath.sqrt(1 - beta / x) * mpmath.sqrt(1 - x)
                               * mpmath.sqrt(x - alpha))
            total += w * 1j * x  # dx = i x dtheta
        return total * 2 * mpmath.pi / n


def test_periods_enclose_the_circle_integral():
    """main.period_limit's |period - 2 pi i/sqrt(ab)| and its ratio to c against the period
    integrated on a circle by the trapezoid rule (the claim uses Carlson's form)."""
    text = run("main.period_limit")
    with working_dps(REF_DPS, guard=10):
        lim = 2j * mpmath.pi / mpmath.sqrt(_mp("12.54") * _mp("0.06"))
    rows = re.findall(rf"c=({NUM}): \|diff\| = ({NUM}) \+/- ({NUM}), \|diff\|/c = ({NUM}) "
                      rf"\+/- ({NUM})", text)
    assert len(rows) == 4
    for c, v, e, rv, re_ in rows:
        with working_dps(REF_DPS, guard=10):
            diff = abs(period_circle("12.54", "0.06", c) - lim)
            assert encloses(v, e, diff) and encloses(rv, re_, diff / _mp(c)), (c, v, rv, diff)


EXACT = {  # exact rationals of the printed decimals, printed exactly
    "table1.ab": [(rf"{k}: [\d.]+ x [\d.]+ = ([\d.]+) -> ", Fraction(a) * Fraction(b))
                  for k, a, b in (("racket", "12.54", "0.06"), ("book", "1.11", "0.31"),
                                  ("phone", "2.97", "0.198"), ("wingnut", "2.92", "0.0972"),
                                  ("skateboard", "8.82", "0.078"))],
    "sup2.racket_parameters": [(r"Sup\. II gives ab = ([\d.]+);", Fraction("12.53") * Fraction(
        "0.063")), (r"Table 1 gives ab = ([\d.]+)", Fraction("12.54") * Fraction("0.06"))],
    "captions.fig10_b": [(r"ab = ([\d.]+) with", Fraction("8.82") * Fraction("0.0078")),
                         (r"ab = ([\d.]+)$", Fraction("8.82") * Fraction("0.078"))],
    "fig9.ab": [(r"ab = ([\d.]+)", Fraction("12.65") * Fraction("0.0012"))],
}


@pytest.mark.parametrize("claim_id", list(EXACT))
def test_exact_rationals_are_printed_exactly(claim_id):
    v = REGISTRY[claim_id].check(30)
    for pattern, q in EXACT[claim_id]:
        (m,) = re.findall(pattern, v.computed)
        assert Fraction(m) == q, (claim_id, m, q)


def test_rounded_rationals_carry_their_rounding():
    """The skateboard's a = 101/12 and b = 10/123 (from the printed moments) are shown
    rounded, with the rounding as the error."""
    text = run("table1.skateboard_moments")
    found = numbers(text)
    assert len(found) >= 5
    refs = [Fraction(101, 12), Fraction(10, 123), Fraction(101, 12), Fraction(10, 123),
            Fraction(101, 12) * Fraction(10, 123)]
    for (v, e), q in zip(found, refs):
        check_digits(v, e)
        assert abs(Fraction(v) - q) <= Fraction(e), (v, e, q)

"""The numerical edges of Issue 11, one known answer each (the source of each answer is named)."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest

from riemann_tre.core.errors import DomainError, PrecisionError
from riemann_tre.core.precision import working_dps
from riemann_tre.core.result import Result
from riemann_tre.effects.deltaphi import check_eps_upper, delta_phi
from riemann_tre.effects.dzhanibekov import h0, log_constant
from riemann_tre.effects.tre import twist_defect
from riemann_tre.geometry.params import Parameters
from riemann_tre.geometry.paths import Segment
from riemann_tre.hfunction.h import h
from riemann_tre.integrals.carlson import BETA, F, omega_density_arb
from riemann_tre.integrals.quadrature import integrate, omega

OSC = Parameters("12.54", "0.06", "-0.001")
#: The eps of Issue 11: pi/2 - 1.0e-24 (to 67 digits)
EPS_ISSUE = "1.5707963267948966192313215916397514420985846996875529104874722961539"


def _close(r: Result, ref: Result) -> bool:
    with working_dps(2 * r.dps + 20):
        return abs(r.value - ref.value) <= r.error + ref.error


# --- 1. Delta phi next to pi/2 ---------------------------------------------------------------
def test_delta_phi_of_the_issue_gets_its_digits():
    r = delta_phi(OSC, EPS_ISSUE, dps=30)
    ref = delta_phi(OSC, EPS_ISSUE, dps=70)  # 2 dps + 10
    assert r.value != 0 and _close(r, ref)
    assert r.digits >= 25  # relative digits, not only the absolute tolerance


@pytest.mark.parametrize("k", [5, 17, 24, 40, 64, 65, 80])
def test_delta_phi_at_pi_over_2_minus_10_to_minus_k(k):
    with working_dps(120, guard=0):
        eps = mpmath.nstr(mpmath.pi / 2 - mpmath.mpf(10) ** -k, 110)
    r, ref = delta_phi(OSC, eps, dps=30), delta_phi(OSC, eps, dps=70)
    assert _close(r, ref)
    # the asymptote F(u) ~ 2 sqrt(1 - u) (1 - b) / (b sqrt((1 - beta)(1 - alpha))), 1 - u =
    # cos^2 eps ~ (pi/2 - eps)^2: Delta phi / 10^-k tends to 2 (1-b) / (b sqrt(...))
    with working_dps(40):
        lim = 2 * (1 - OSC.b) / (OSC.b * mpmath.sqrt((1 - OSC.beta) * (1 - OSC.alpha)))
        assert abs(ref.value / mpmath.mpf(10) ** -k / lim - 1) < 10 ** (-k + 2) + 1e-28


def test_eps_just_above_pi_over_2_is_refused():
    with working_dps(100, guard=0):
        above = mpmath.nstr(mpmath.pi / 2 + mpmath.mpf("5e-65"), 90)
    with pytest.raises(DomainError, match="above pi/2"):
        check_eps_upper(above)
    for dps in (15, 30, 80):
        with pytest.raises(DomainError):
            delta_phi(OSC, above, dps=dps)


# --- 2. the tanh-sinh path route ---------------------------------------------------------------
def test_path_integral_of_the_issue_is_right_or_refused():
    p = Parameters("2000", "0.95", "-1e-100")
    ref = F(p, "1e-99", dps=40)  # Carlson, rigorous
    try:
        r = integrate(p, omega(p), Segment("1e-99", 1), dps=30)
    except PrecisionError:
        return
    assert abs(r.value - ref.value) <= r.error + ref.error


def test_path_integral_next_to_beta_is_right_or_refused():
    # u = beta + 1e-21 at 20 digits: snapping u onto beta would move the integral by 6e-10
    p = Parameters(Fraction(1), Fraction(1, 10), Fraction(-9, 100))
    u = Fraction(9, 10) + Fraction(1, 10**21)
    ref = F(p, u, dps=40)
    try:
        r = integrate(p, omega(p), Segment(u, 1), dps=20)
    except PrecisionError:
        return
    assert abs(r.value - ref.value) <= r.error + ref.error


# --- 3. the Dzhanibekov constant ---------------------------------------------------------------
@pytest.mark.parametrize("a,b", [("2.92", "0.097"), ("0.001", "0.5"), ("1e-6", "0.99")])
def test_log_constant_error_covers_the_quadrature_value(a, b):
    L = log_constant(a, b, dps=20)
    with working_dps(40, guard=0):
        aa, bb = mpmath.mpf(a), mpmath.mpf(b)

        def g2t(t):  # 2 t g(x) at x = 1 - t^2, with sqrt(1 - x) = t (no division by t)
            x = 1 - t * t
            return 2 * ((1 - bb * x) / mpmath.sqrt(1 + bb * x / aa) - t) / x

        # independent: tanh-sinh on the integral of h0 (t^2 = 1 - x removes the end at 1)
        ref = mpmath.log(4 * bb) + mpmath.quad(g2t, [0, mpmath.mpf(1) / 2, 1])
        assert abs(L.value - ref) <= L.error + mpmath.mpf(10) ** -35
    assert L.rigorous and _close(h0(a, b, dps=20), h0(a, b, dps=50))


# --- 4. printing ---------------------------------------------------------------------------------
def test_result_prints_only_supported_digits_and_zero_parts():
    with working_dps(30):
        tiny = Result(mpmath.mpf("2.1804522020028925e-25"), mpmath.mpf("5e-31"), 30, "x")
        vanishing = Result(mpmath.mpc(2, "1e-45"), mpmath.mpf("1e-38"), 30, "x")
    assert str(tiny).startswith("2.1805e-25 ")  # log10(2.18e-25 / 5e-31) = 5.6: five digits
    assert str(vanishing).startswith("(2.00000000000000000000000000000 + 0j)")
    assert tiny.to_json()["value"] == "2.1805e-25"
    assert vanishing.to_json()["value"]["im"] == "0"
    r, ref = F(OSC, "0.3", dps=40), F(OSC, "0.3", dps=90)
    shown = str(r).split()[0]  # the 40 digits asked for, each of them right
    assert len(shown.replace(".", "")) == 40
    with working_dps(90):
        assert abs(mpmath.mpf(shown) - ref.value) <= mpmath.mpf(10) ** -39 / 2 + r.error


# --- 5. F next to 1, u = beta as a Fraction, twist next to |beta| --------------------------------
def test_F_next_to_1_is_computed():
    u = "0.99999999999999999999999999999999999999999999999999"  # 1 - 1e-50
    r, ref = F(OSC, u, dps=30), F(OSC, u, dps=70)
    assert r.value > 0 and _close(r, ref)
    # Delta phi at eps with cos^2 eps = 1e-50 is the same number (an independent route)
    with working_dps(120, guard=0):
        eps = mpmath.nstr(mpmath.acos(mpmath.mpf(10) ** -25), 110)
    assert _close(r, delta_phi(OSC, eps, dps=30))


@pytest.mark.parametrize("c", ["-0.001", "-1e-30", "-0.0599", "-0.059999999999", "-3e-7"])
def test_F_and_h_at_an_exact_fraction_equal_to_beta(c):
    p = Parameters("12.54", "0.06", c)
    beta = -Fraction(c) / Fraction("0.06")
    # reference: the sentinel BETA (q_beta = 0 exactly)
    assert _close(F(p, beta, dps=30), F(p, BETA, dps=30))
    hb = h(p, beta, dps=30)
    with working_dps(40):
        ref = mpmath.sqrt(p.a * p.b) * F(p, BETA, dps=40).value + mpmath.log(p.beta)
    assert abs(hb.value - ref) <= hb.error + mpmath.mpf(10) ** -38


def test_twist_defect_when_u_S_is_next_to_abs_beta():
    # a for which F(|beta|) = 2 pi to ~16 digits (b = 0.06, c = 0.001): u_S within 1e-15 of |beta|
    for a in ("10.376434488303504", "10.3764344883035", "10.376434488303506"):
        p = Parameters(a, "0.06", "0.001")
        s = twist_defect(p, dps=30)
        with working_dps(30):
            assert abs(s.u.value / p.beta + 1) < 1e-13
        f = F(p, s.u.value, dps=30)
        slope = abs(float(omega_density_arb(p, s.u.value).mid()))
        with working_dps(40):
            assert abs(f.value - 2 * mpmath.pi) <= f.error + 2 * slope * s.u.error + 1e-30


def test_delta_phi_with_c_next_to_minus_b():
    p = Parameters("1", "0.9", Fraction(-8999999999, 10**10))  # c = -b + 1e-10
    with working_dps(60, guard=0):
        eps = mpmath.nstr((mpmath.asin(mpmath.sqrt(p.beta)) + mpmath.pi / 2) / 2, 60)
    r, ref = delta_phi(p, eps, dps=20), delta_phi(p, eps, dps=50)
    assert _close(r, ref)


# --- 6. the twist next to c = -b: the solver climbs its precision ------------------------------
#: (a, b) with F(beta) -> pi (1 - b)/sqrt(b (a + b)) > 2 pi as c -> -b, so u_S exists, and
#: 1 - u_S ~ 0.1 (1 - beta) = 1.7 (b + c): within 1e-20 of c = -b, u_S is within 2e-20 of 1.
NEAR_MINUS_B = ("0.1", "0.06")


@pytest.mark.parametrize("k", [20, 21, 45, 55])
@pytest.mark.parametrize("dps", [15, 30])
def test_twist_within_10_to_minus_k_of_minus_b_agrees_with_2dps_plus_10(k, dps):
    # known answer: the same solver at 2 dps + 10 digits (whose error is ~10^-(dps+10) smaller)
    p = Parameters(*NEAR_MINUS_B, Fraction(-6, 100) + Fraction(1, 10**k))
    s, ref = twist_defect(p, dps=dps), twist_defect(p, dps=2 * dps + 10)
    assert s.epsilon.rigorous and s.epsilon.dps == dps
    with working_dps(2 * dps + 30):
        assert s.epsilon.error <= mpmath.mpf(10) ** -dps * s.epsilon.value  # the dps asked for
        assert abs(s.epsilon.value - ref.epsilon.value) <= s.epsilon.error + ref.epsilon.error
        assert abs(s.u.value - ref.u.value) <= s.u.error + ref.u.error
        assert 0 < 1 - s.u.value < 1 - p.beta  # u_S in (beta, 1), certified
    # and the digits printed at dps are those of the more precise run
    assert mpmath.nstr(s.epsilon.value, dps) == mpmath.nstr(ref.epsilon.value, dps)


def test_twist_error_meets_the_dps_where_it_used_not_to():
    # c = -b + 1e-10: at dps 15 the root enclosure gave eps_S an error 3.8e-13 (two digits
    # short, reported as if fine); now the solver climbs until the error is below 1e-15
    p = Parameters(*NEAR_MINUS_B, Fraction(-6, 100) + Fraction(1, 10**10))
    s = twist_defect(p, dps=15)
    assert s.epsilon.error <= mpmath.mpf(10) ** -15 * s.epsilon.value
    assert s.epsilon.extra["working_dps"] > 15


def test_twist_refuses_beyond_the_cap(monkeypatch):
    from riemann_tre.effects import tre

    monkeypatch.setattr(tre, "TWIST_MAX_EXTRA_DIGITS", 20)
    p = Parameters(*NEAR_MINUS_B, Fraction(-6, 100) + Fraction(1, 10**60))
    with pytest.raises(PrecisionError, match="up to 20 extra working digits"):
        twist_defect(p, dps=15)


# --- 7. a path end next to a branch point: carried exactly, or snapped with the bound ----------
#: beta = 9/10 exactly (a = 1, b = 1/10, c = -9/100), so that the end offsets are exact.
NEAR_BETA = Parameters(Fraction(1), Fraction(1, 10), Fraction(-9, 100))


@pytest.mark.parametrize("k", [4, 20, 40])
@pytest.mark.parametrize("dps", [15, 30])
def test_path_end_at_10_to_minus_dps_minus_k_from_beta_against_carlson(k, dps):
    # known answer: Carlson's F (R_F, R_J in Arb, rigorous) at the same exact u, 30 digits more.
    # k = 4, 20: carried exactly (not snapped: snapping would move the integral by ~10^-(dps/2+k/2)
    # relative); k = 40 (below 10^-(2 dps + 7) D): snapped, with its bound in the error
    u = Fraction(9, 10) * (1 + Fraction(1, 10 ** (dps + k)))
    r = integrate(NEAR_BETA, omega(NEAR_BETA), Segment(u, 1), dps=dps)
    ref = F(NEAR_BETA, u, dps=dps + 30)
    at_beta = F(NEAR_BETA, BETA, dps=dps + 30)
    with working_dps(dps + 40):
        assert abs(r.value - ref.value) <= r.error + ref.error
        assert r.error <= mpmath.mpf(10) ** -dps * abs(ref.value)
        if k < 40:  # the end is told from beta: the snapped value would be out of the error
            assert abs(at_beta.value - ref.value) > r.error + ref.error


@pytest.mark.parametrize("k", [4, 20])
def test_path_ends_next_to_zero_and_one_against_carlson(k):
    # c > 0: the domain of F reaches 0; an end 10^-(dps+k) from 0 and one as close to 1
    dps = 20
    p = Parameters("12.54", "0.06", "0.001")
    lo, hi = Fraction(1, 10 ** (dps + k)), 1 - Fraction(1, 10 ** (dps + k))
    r = integrate(p, omega(p), Segment(lo, hi), dps=dps)
    ref_lo, ref_hi = F(p, lo, dps=dps + 30), F(p, hi, dps=dps + 30)
    with working_dps(dps + 40):
        assert abs(r.value - (ref_lo.value - ref_hi.value)) <= r.error + ref_lo.error + ref_hi.error
        assert r.error <= mpmath.mpf(10) ** -dps * abs(ref_lo.value)

"""The core conventions, each defined once: number conversions, the ball -> Result check,
the named tolerances, alpha/beta and the regime in every number system, Result's display.

Known answers come from outside the code under test: the exact binary value of the double
nearest 0.1 (IEEE 754: 3602879701896397 / 2**55), exact rational arithmetic (``fractions``),
and the definitions of the tolerances in decimal digits.
"""

from __future__ import annotations

from fractions import Fraction

import flint
import mpmath
import numpy as np
import pytest

from riemann_tre.core.errors import ParameterError, PrecisionError
from riemann_tre.core.numbers import (
    arb_to_mpf,
    ball_meets_tolerance,
    ball_result,
    exact_float,
    mpf_to_arb,
    to_arb,
    to_mpf,
)
from riemann_tre.core.precision import (
    branch_clearance,
    loop_clearance,
    same_point_tolerance,
    working_dps,
)
from riemann_tre.core.result import Result, latex_number
from riemann_tre.geometry.params import Parameters, alpha_beta, regime_of

arb = flint.arb


# --- conversions -------------------------------------------------------------------------------
def test_decimal_strings_are_enclosed_exactly_and_floats_are_their_binary_value():
    with working_dps(30):
        ten_s = to_arb("0.1") * 10  # a ball around exactly 1
        ten_f = to_arb(0.1) * 10  # exactly 10 * 3602879701896397 / 2**55, not 1
        assert ten_s.contains(arb(1))
        assert not ten_f.contains(arb(1))
        # the double 0.1 is 3602879701896397 / 2**55 = 0.1000000000000000055511151231257827...
        assert to_arb(0.1) == arb(3602879701896397) / 2**55
        assert arb_to_mpf(to_arb(0.1))[0] == mpmath.mpf(3602879701896397) / 2**55


def test_fractions_and_signs_survive_the_conversions():
    with working_dps(30):
        assert (to_arb(Fraction(-1, 3)) * 3).contains(arb(-1))
        assert mpf_to_arb(mpmath.mpf("-1.5")) == arb("-1.5")  # man_exp drops the sign
        assert mpf_to_arb(mpmath.mpf(0)) == 0
        assert to_mpf(Fraction(1, 4)) == mpmath.mpf("0.25")


@pytest.mark.parametrize("bad", [True, 1j, "abc", "inf", mpmath.mpc(1, 1)])
def test_to_mpf_refuses_what_is_not_a_finite_real(bad):
    with pytest.raises(ParameterError):
        to_mpf(bad, "x")


def test_exact_float_only_where_float_and_mpf_agree():
    assert exact_float("1e-3") == 0.001
    assert exact_float(Fraction(1, 4)) == 0.25
    assert exact_float("0x10") is None  # mpmath does not read hex the way float does not
    assert exact_float(True) is None
    assert exact_float(object()) is None


# --- the one ball -> Result check --------------------------------------------------------------
def test_ball_result_accepts_radius_within_tolerance_absolute_or_relative():
    with working_dps(30):
        r = ball_result(arb(2).sqrt(), 30, "sqrt")
        assert r.rigorous and r.method == "sqrt"
        assert abs(r.value - mpmath.sqrt(2)) <= r.error
        # large values: the tolerance is relative, 10**-dps |mid|
        big = arb(10) ** 30 + arb(0, 10**10)
        assert ball_result(big, 19, "big").error > 0
        with pytest.raises(PrecisionError, match="exceeds the tolerance for 21 digits"):
            ball_result(big, 21, "big")


def test_ball_result_refuses_wide_or_infinite_balls():
    with working_dps(20):
        with pytest.raises(PrecisionError, match="exceeds"):
            ball_result(arb(1, 1e-10), 20, "wide")
        with pytest.raises(PrecisionError, match="not finite"):
            ball_result(arb(1) / 0, 20, "inf")
        assert not ball_meets_tolerance(arb(1, 1e-10), 20)
        assert ball_meets_tolerance(arb(1, 1e-10), 9)


# --- named tolerances --------------------------------------------------------------------------
def test_named_tolerances_are_what_their_names_say():
    with working_dps(20):  # 20 digits asked, 30 in force
        assert same_point_tolerance() == mpmath.mpf(10) ** -20
        assert branch_clearance() == mpmath.mpf(10) ** -10
    assert loop_clearance(15) == mpmath.mpf(10) ** -8  # floor(-15/2) = -8
    assert loop_clearance(16) == mpmath.mpf(10) ** -8


# --- alpha, beta and the regime, once ------------------------------------------------------------
def test_alpha_beta_agree_in_every_number_system():
    exact = alpha_beta(Fraction("12.54"), Fraction("0.06"), Fraction("-0.001"))
    assert exact == (Fraction(-209), Fraction(1, 60))
    p = Parameters("12.54", "0.06", "-0.001")
    with working_dps(30):
        al, be = alpha_beta(*p.arb())
        assert al.contains(arb(-209)) and (be * 60).contains(arb(1))
        assert abs(p.beta - mpmath.mpf(1) / 60) < mpmath.mpf(10) ** -35
        assert p.alpha == alpha_beta(p.a, p.b, p.c)[0]
    assert p.alpha_beta_float() == pytest.approx((-209.0, 1 / 60), rel=1e-15)
    a, b, c = np.array([12.54, 1.0]), np.array([0.06, 0.5]), np.array([-0.001, 0.25])
    al_v, be_v = alpha_beta(a, b, c)
    assert np.allclose(al_v, [-209.0, -2.0]) and np.allclose(be_v, [1 / 60, -0.5])


@pytest.mark.parametrize("c,regime", [("-1e-3", "oscillating"), ("0", "separatrix"),
                                      ("1e-70", "rotating"), (Fraction(-1, 10**70), "oscillating")])
def test_regime_of_the_exact_c(c, regime):
    assert Parameters("12.54", "0.06", c).regime == regime
    assert regime_of(to_mpf(c)) == regime
    assert regime_of(Fraction(c)) == regime


# --- Result display ------------------------------------------------------------------------------
def test_result_latex_writes_powers_of_ten():
    with working_dps(30):
        r = Result(mpmath.mpf(1) / 3 * mpmath.mpf(10) ** -5, mpmath.mpf("2.5e-40"), 30, "x")
        tex = r._repr_latex_()
    assert "e-" not in tex
    # the decimal contract: 30 digits of 3.3e-6 round by up to 1.7e-36, which the error shows
    assert tex.endswith(r"\pm 3.4 \times 10^{-36}$")
    assert r"3.33333333333333333333333333333 \times 10^{-6}" in tex
    assert latex_number(mpmath.mpf(12), 3) == "12.0"
    assert latex_number(mpmath.mpf("0.00125"), 3) == "0.00125"  # fixed down to 1e-4


def test_result_str_prints_the_digits_the_error_supports():
    with working_dps(30):
        r = Result(mpmath.pi, mpmath.mpf("1e-5"), 30, "estimate")
    # log10(pi / 1e-5) = 5.5: 5 digits; the error shown adds |3.1416 - pi| = 7.3e-6 (rounded up)
    assert str(r) == "3.1416 (+/- 1.8e-5, estimate)"
    assert r.digits == 5

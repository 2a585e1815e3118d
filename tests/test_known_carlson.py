r"""The Carlson layer (:mod:`riemann_tre.integrals.carlson`) against published values.

Known answers from outside the repository:

* **Carlson's table.** B. C. Carlson, "Numerical computation of real or complex elliptic
  integrals", Numer. Algorithms 10 (1995) 13-26 (arXiv:math/9409227), Sec. 3, prints test
  values of :math:`R_F`, :math:`R_J` and :math:`R_D` to 14 significant digits. They are copied
  below as printed (the same digits appear, attributed to that section, in the test suites of
  SciPy, GeographicLib and Hipparchus). A printed value is taken as correctly rounded, so a
  computed value must lie within half a unit of its last printed digit (times 1.01 for the
  binary rounding of our own comparison).
* **DLMF closed forms** (https://dlmf.nist.gov/19.20), compared at 60 digits:
  19.20.1 :math:`R_F(x,x,x) = x^{-1/2}`, :math:`R_F(0,y,y) = \pi/(2\sqrt y)`;
  19.20.2 :math:`R_F(0,1,2) = \Gamma(1/4)^2/(4\sqrt{2\pi})`;
  19.20.6 :math:`R_J(x,x,x,x) = x^{-3/2}`, :math:`R_J(x,y,z,z) = R_D(x,y,z)`;
  19.20.8 :math:`R_J(0,y,y,p) = 3\pi/(2(y\sqrt p + p\sqrt y))`;
  19.20.9 :math:`R_J(0,y,z,\sqrt{yz}) = \tfrac{3}{2\sqrt{yz}} R_F(0,y,z)`;
  19.20.22 :math:`R_D(0,2,1) = 3\,\Gamma(3/4)^2/\sqrt{2\pi}`.
  The right-hand sides are evaluated with mpmath's gamma and pi, not with any elliptic code.

What is tested: the wrappers ``rf_real``/``rj_real`` (the real parts of python-flint's
``acb.elliptic_rf``/``elliptic_rj``, which every incomplete :math:`F(u)` goes through), the
library's own AGM :func:`~riemann_tre.integrals.carlson.complete_rf_rj` (complete integrals,
:math:`x = 0`), the complex entries of the table on python-flint itself (the dependency the
layer trusts), and :math:`F(u)` (Eq. :eq:`F-carlson` of the module) at two parameter sets
chosen so that its Moebius reduction lands exactly on arguments of the table (up to the
homogeneity of DLMF 19.20.1/19.20.6), with the double-precision :func:`F_double` too.
"""

from __future__ import annotations

from decimal import Decimal
from fractions import Fraction

import flint
import mpmath
import pytest
from helpers import agree

from riemann_tre import Parameters
from riemann_tre.core.numbers import arb_to_mpf
from riemann_tre.core.precision import working_dps
from riemann_tre.integrals.carlson import F, F_double, complete_rf_rj, rf_real, rj_real

acb, arb = flint.acb, flint.arb

# ---------------------------------------------------------------------------------------------
# Carlson (1995), Sec. 3, as printed. Arguments are exact (complex written as (re, im)).
# ---------------------------------------------------------------------------------------------
I = (0, 1)
MI = (0, -1)
RF_TABLE = [  # (x, y, z), value
    ((1, 2, 0), "1.3110287771461"),
    ((I, MI, 0), "1.8540746773014"),
    (("0.5", 1, 0), "1.8540746773014"),
    (((-1, 1), I, 0), ("0.79612586584234", "-1.2138566698365")),
    ((2, 3, 4), "0.58408284167715"),
    ((I, MI, 2), "1.0441445654064"),
    (((-1, 1), I, (1, -1)), ("0.93912050218619", "-0.53296252018635")),
]
RJ_TABLE = [  # (x, y, z, p), value; p < 0: the Cauchy principal value
    ((0, 1, 2, 3), "0.77688623778582"),
    ((2, 3, 4, 5), "0.14297579667157"),
    ((2, 3, 4, (-1, 1)), ("0.13613945827771", "-0.38207561624427")),
    ((I, MI, 0, 2), "1.6490011662711"),
    (((-1, 1), (-1, -1), 1, 2), "0.94148358841220"),
    ((I, MI, 0, (1, -1)), ("1.8260115229009", "1.2290661908643")),
    (((-1, 1), (-1, -1), 1, (-3, 1)), ("-0.61127970812028", "-1.0684038390007")),
    (((-1, 1), (-2, -1), MI, (-1, 1)), ("1.8249027393704", "-1.2218475784827")),
    ((2, 3, 4, "-0.5"), "0.24723819703052"),
    ((2, 3, 4, -5), "-0.12711230042964"),
]
RD_TABLE = [  # (x, y, z), value
    ((0, 2, 1), "1.7972103521034"),
    ((2, 3, 4), "0.16510527294261"),
    ((I, MI, 2), "0.65933854154220"),
    ((0, I, MI), ("1.2708196271910", "2.7811120159521")),
    ((0, (-1, 1), I), ("-1.8577235439239", "-0.96193450888839")),
    (((-2, -1), MI, (-1, 1)), ("1.8249027393704", "-1.2218475784827")),
]


def _is_real(v):
    return not isinstance(v, tuple)


def _arb(v):
    return arb(str(v))


def _acb(v):
    return acb(_arb(v[0]), _arb(v[1])) if isinstance(v, tuple) else acb(_arb(v))


def _half_ulp(printed: str) -> Decimal:
    """Half a unit in the last printed digit of ``printed`` (with 1% slack)."""
    exp = Decimal(printed).as_tuple().exponent
    assert isinstance(exp, int)
    return Decimal("0.505") * Decimal(10) ** exp


def _close(got: flint.arb, printed: str) -> bool:
    """|got - printed| <= half a unit in the last printed place (got at 30+ digits)."""
    with mpmath.workdps(40):
        mid, rad = arb_to_mpf(got)
        return bool(abs(mid - mpmath.mpf(printed)) + rad <= mpmath.mpf(str(_half_ulp(printed))))


def _check(got: flint.acb | flint.arb, printed) -> None:
    if isinstance(got, flint.arb):
        assert _is_real(printed)
        assert _close(got, printed), (got, printed)
        return
    re, im = (printed, "0") if _is_real(printed) else printed
    assert _close(got.real, re), (got, printed)
    if _is_real(printed):
        assert got.imag.contains(0) or abs(got.imag) < arb("1e-25"), (got, printed)
    else:
        assert _close(got.imag, im), (got, printed)


def _real_args(args) -> bool:
    return all(_is_real(v) for v in args)


def _ids(table):
    return [str(args) for args, _ in table]


# ---------------------------------------------------------------------------------------------
# The table through the library's wrappers (real arguments) and through flint (all entries)
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("args,printed", [t for t in RF_TABLE if _real_args(t[0])],
                         ids=_ids([t for t in RF_TABLE if _real_args(t[0])]))
def test_rf_wrapper_matches_carlson_table(args, printed):
    with working_dps(30):
        _check(rf_real(*(_arb(v) for v in args)), printed)


@pytest.mark.parametrize("args,printed", [t for t in RJ_TABLE if _real_args(t[0])],
                         ids=_ids([t for t in RJ_TABLE if _real_args(t[0])]))
def test_rj_wrapper_matches_carlson_table(args, printed):
    """Includes Carlson's two Cauchy principal values (p = -0.5, -5): the real part of Arb's
    one-sided limit is the principal value, and ``rj_real`` returns that real part. (The library
    itself only calls R_J with p = 1.)"""
    with working_dps(30):
        _check(rj_real(*(_arb(v) for v in args)), printed)


@pytest.mark.parametrize("args,printed", [t for t in RD_TABLE if _real_args(t[0])],
                         ids=_ids([t for t in RD_TABLE if _real_args(t[0])]))
def test_rd_through_rj_wrapper_matches_carlson_table(args, printed):
    """R_D(x, y, z) = R_J(x, y, z, z) (DLMF 19.20.6): the library has no R_D of its own."""
    x, y, z = (_arb(v) for v in args)
    with working_dps(30):
        _check(rj_real(x, y, z, z), printed)


@pytest.mark.parametrize("fn,table", [("elliptic_rf", RF_TABLE), ("elliptic_rj", RJ_TABLE),
                                      ("elliptic_rd", RD_TABLE)])
def test_flint_carlson_functions_match_the_whole_table(fn, table):
    """Every entry, complex ones included, on python-flint's acb functions (which the Carlson
    layer calls); principal values (real p < 0) are the real part."""
    with working_dps(30):
        for args, printed in table:
            got = getattr(acb, fn)(*(_acb(v) for v in args))
            pv = fn == "elliptic_rj" and _real_args(args) and Fraction(str(args[3])) < 0
            _check(got.real if pv else got, printed)


@pytest.mark.parametrize("y,z,p,rf_printed,rj_printed", [
    (1, 2, 3, "1.3110287771461", "0.77688623778582"),  # R_F(1,2,0), R_J(0,1,2,3)
    (2, 1, 1, "1.3110287771461", "1.7972103521034"),   # R_J(0,2,1,1) = R_D(0,2,1)
    ("0.5", 1, 1, "1.8540746773014", None),            # R_F(0.5,1,0)
])
def test_complete_rf_rj_agm_matches_carlson_table(y, z, p, rf_printed, rj_printed):
    """The library's own AGM for R_F(0, y, z) and R_J(0, y, z, p) on the table's x = 0 entries."""
    with working_dps(30):
        got = complete_rf_rj(_arb(y), _arb(z), _arb(p))
        assert got is not None
        _check(got[0], rf_printed)
        if rj_printed is not None:
            _check(got[1], rj_printed)


# ---------------------------------------------------------------------------------------------
# DLMF 19.20 closed forms at 60 digits
# ---------------------------------------------------------------------------------------------
DPS = 60


def _mp(ball: flint.arb) -> mpmath.mpf:
    mid, rad = arb_to_mpf(ball)
    assert rad <= mpmath.mpf(10) ** (-DPS) * max(1, abs(mid))
    return mid


def test_dlmf_lemniscate_constants():
    """DLMF 19.20.2 and 19.20.22 (first and second lemniscate constants)."""
    with working_dps(DPS + 5):
        g14, g34, s2pi = mpmath.gamma(mpmath.mpf(1) / 4), mpmath.gamma(mpmath.mpf(3) / 4), \
            mpmath.sqrt(2 * mpmath.pi)
        rf012 = g14**2 / (4 * s2pi)
        rd021 = 3 * g34**2 / s2pi
        assert agree(_mp(rf_real(arb(0), arb(1), arb(2))), rf012, DPS)
        assert agree(_mp(rj_real(arb(0), arb(2), arb(1), arb(1))), rd021, DPS)
        rf, rj = complete_rf_rj(arb(1), arb(2), arb(1)) or (None, None)
        assert rf is not None and agree(_mp(rf), rf012, DPS)
        rf, rj = complete_rf_rj(arb(2), arb(1), arb(1)) or (None, None)
        assert rj is not None and agree(_mp(rj), rd021, DPS)


@pytest.mark.parametrize("x", ["0.3", "1", "7.25", "1e-8", "1e8"])
def test_dlmf_equal_arguments(x):
    """DLMF 19.20.1 R_F(x,x,x) = x^(-1/2) and 19.20.6 R_J(x,x,x,x) = x^(-3/2)."""
    with working_dps(DPS + 5):
        X = arb(x)
        xm = mpmath.mpf(x)
        assert agree(_mp(rf_real(X, X, X)), xm ** mpmath.mpf(-0.5), DPS)
        assert agree(_mp(rj_real(X, X, X, X)), xm ** mpmath.mpf(-1.5), DPS)


@pytest.mark.parametrize("y,p", [("1", "1"), ("0.25", "3"), ("5", "0.01"), ("1e-6", "1")])
def test_dlmf_complete_equal_pair(y, p):
    """DLMF 19.20.1 R_F(0,y,y) = pi/(2 sqrt y) and 19.20.8 R_J(0,y,y,p) =
    3 pi/(2 (y sqrt p + p sqrt y)), on the AGM and on the flint wrappers."""
    with working_dps(DPS + 5):
        Y, P = arb(y), arb(p)
        ym, pm = mpmath.mpf(y), mpmath.mpf(p)
        rf_cf = mpmath.pi / (2 * mpmath.sqrt(ym))
        rj_cf = 3 * mpmath.pi / (2 * (ym * mpmath.sqrt(pm) + pm * mpmath.sqrt(ym)))
        got = complete_rf_rj(Y, Y, P)
        assert got is not None
        assert agree(_mp(got[0]), rf_cf, DPS) and agree(_mp(got[1]), rj_cf, DPS)
        assert agree(_mp(rf_real(arb(0), Y, Y)), rf_cf, DPS)
        assert agree(_mp(rj_real(arb(0), Y, Y, P)), rj_cf, DPS)


@pytest.mark.parametrize("y,z", [("1", "2"), ("0.1", "9"), ("3", "1e-5")])
def test_dlmf_rj_at_sqrt_yz(y, z):
    """DLMF 19.20.9: R_J(0, y, z, sqrt(yz)) = 3/(2 sqrt(yz)) R_F(0, y, z), on the AGM."""
    with working_dps(DPS + 5):
        Y, Z = arb(y), arb(z)
        got = complete_rf_rj(Y, Z, (Y * Z).sqrt())
        assert got is not None
        s = mpmath.sqrt(mpmath.mpf(y) * mpmath.mpf(z))
        assert agree(_mp(got[1]), 3 / (2 * s) * _mp(got[0]), DPS - 2)


# ---------------------------------------------------------------------------------------------
# F(u) at parameters where its reduction lands on the table
# ---------------------------------------------------------------------------------------------
def _f_from_table(case: str) -> mpmath.mpf:
    r"""F(u) from Carlson's printed values, by hand from Eq. (F-carlson) of the module,
    F = C [2(1-b)/b R_F(q_0, q_beta, q_alpha) + (2/3)(1-u) R_J(q_0, q_beta, q_alpha, 1)],
    C = sqrt((1-u)/((1-beta)(1-alpha))), q_r = (u - r)/(1 - r).

    * ``rotating``: a = 1, b = 1/2, c = 1/4 (alpha = -2, beta = -1/2), u = 0: q = (0, 1/3,
      2/3), C = sqrt(2)/3, 2(1-b)/b = 2; homogeneity (lambda = 1/3) gives
      R_F(0,1/3,2/3) = sqrt3 R_F(1,2,0), R_J(0,1/3,2/3,1) = 3^(3/2) R_J(0,1,2,3), so
      F(0) = (2 sqrt6/3) (R_F(1,2,0) + R_J(0,1,2,3)).
    * ``oscillating``: a = b = 1/2, c = -1/6 (alpha = -1, beta = 1/3), u = 3/5: q = (3/5, 2/5,
      4/5), C = sqrt(3/10); with lambda = 1/5, R_F(2/5,3/5,4/5) = sqrt5 R_F(2,3,4) and
      R_J(.., 1) = 5^(3/2) R_J(2,3,4,5), so F(3/5) = sqrt(3/2) (2 R_F(2,3,4) + (4/3) R_J(2,3,4,5)).
    """
    mp = mpmath.mpf
    if case == "rotating":
        return 2 * mpmath.sqrt(6) / 3 * (mp("1.3110287771461") + mp("0.77688623778582"))
    rf234, rj2345 = mp("0.58408284167715"), mp("0.14297579667157")
    return mpmath.sqrt(mp(3) / 2) * (2 * rf234 + mp(4) / 3 * rj2345)


SPECIAL = {
    "rotating": (("1", "0.5", "0.25"), 0),
    "oscillating": ((Fraction(1, 2), Fraction(1, 2), Fraction(-1, 6)), "0.6"),
}


@pytest.mark.parametrize("case", sorted(SPECIAL))
def test_F_at_parameters_reducing_to_the_table(case):
    """F(u) (rigorous Arb, and scipy's double-precision F_double) against the value assembled
    from Carlson's printed R_F and R_J: agreement to the table's 13-14 digits (the hand
    assembly multiplies the printed values by factors of order 1, so 5e-14 relative)."""
    (a, b, c), u = SPECIAL[case]
    expected = _f_from_table(case)
    got = F(Parameters(a, b, c), u, dps=30)
    assert abs(got.value - expected) <= 5e-14 * expected
    dbl = float(F_double(float(a), float(b), float(c), float(Fraction(str(u)))))
    assert abs(dbl - float(expected)) <= 1e-13 * float(expected)

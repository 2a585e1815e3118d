r"""PARI/GP as a peer: F(u) and the periods of :math:`\omega` at 50 digits.

The GP code is tests/reference/tre_pari.gp (read here through cypari2; it also runs in ``gp``)
and uses nothing of riemann_tre and no Carlson function:

* :math:`F(u) = \int_u^1\omega` (Eqs. 2-3 of the paper) by ``intnum`` with the
  endpoint-singularity markers ``[1, -1/2]`` (and ``[u, -1/2]`` when ``u`` is the branch point
  :math:`\max(0, \beta)`), on a grid graded geometrically away from the lower end;
* the periods of :math:`dx/y` and :math:`x\,dx/y` on the Weierstrass model of
  :math:`y^2 = x(x-\beta)(1-x)(x-\alpha)` (``ellinit``, ``E.omega``, ``elleta``, ``ellzeta``,
  ``ellpointtoz``; the map :math:`x = \alpha\beta/T` is documented in the .gp file), and
  :math:`\oint\omega = \frac1b\oint dx/y - \oint x\,dx/y`.

:math:`x\,dx/y` has poles at the two points over :math:`x = \infty` (residues
:math:`\pm i`), so a lattice period of the compact curve fixes :math:`\oint\omega` only modulo
:math:`2\pi` (real): the Weierstrass periods are compared modulo :math:`2\pi\mathbb Z`.
For :math:`\delta` that ambiguity is real and the period :math:`2iS` is imaginary, so the
imaginary parts must agree exactly. The cycles are matched by geometry: under
:math:`x = \alpha\beta/T`, :math:`\sigma` (over :math:`[\max(0,\beta), 1]`, where
:math:`P > 0`) becomes the real lattice period and :math:`\delta` (around the gap between
:math:`\beta` and 0, where :math:`P < 0`) the imaginary one; each is oriented so that its
:math:`\oint dx/y` is positive (:math:`\sigma`) or positive imaginary (:math:`\delta`), as the
library's cycles are (upper sheet first, counter-clockwise).

Parameter sets: the racket (a, b) = (12.54, 0.06) with c = -0.001 and +0.001; a = 2000,
b = 0.95, c = -1e-8; a = 2.92, b = 0.0972, c = +1e-6 and -1e-6.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import mpmath
import pytest
from helpers import agree

from riemann_tre import Parameters
from riemann_tre.integrals.carlson import BETA, F
from riemann_tre.integrals.periods import delta_period, k_coefficient, sigma_period
from riemann_tre.integrals.quadrature import dx_over_y, integrate

cypari2 = pytest.importorskip(
    "cypari2", reason="cypari2 (PARI/GP) is not installed: pip install --only-binary :all: cypari2"
)

GP_FILE = Path(__file__).parent / "reference" / "tre_pari.gp"
DIGITS = 50
GP_DIGITS = 70  # PARI's working precision; intnum and the periods keep ~all of it
CASES = [
    ("12.54", "0.06", "-0.001"),
    ("12.54", "0.06", "0.001"),
    ("2000", "0.95", "-1e-8"),
    ("2.92", "0.0972", "1e-6"),
    ("2.92", "0.0972", "-1e-6"),
]
IDS = ["racket-", "racket+", "a2000-", "tbar+", "tbar-"]


@pytest.fixture(scope="module")
def gp():
    pari = cypari2.Pari()
    pari(f"default(realprecision, {GP_DIGITS})")
    pari(f'read("{GP_FILE.as_posix()}")')
    return pari


def _rat(s: str) -> str:
    f = Fraction(s)
    return f"({f.numerator}/{f.denominator})"


def _gp_args(a: str, b: str, c: str) -> tuple[str, str, str]:
    """(b, alpha, beta) as exact GP rationals."""
    B = _rat(b)
    return B, f"(-{_rat(a)}/{B})", f"(-{_rat(c)}/{B})"


def _mp(x) -> mpmath.mpc:
    """A PARI real or complex number as an mpmath number (at the caller's precision)."""
    re, im = (str(x.real()).replace(" E", "E"), str(x.imag()).replace(" E", "E"))
    return mpmath.mpc(mpmath.mpf(re), mpmath.mpf(im))


def _F_gp(gp, a, b, c, u: str) -> mpmath.mpf:
    """intnum's F(u); ``u = "lo"`` is the branch point max(0, beta) (marker [u, -1/2])."""
    B, al, be = _gp_args(a, b, c)
    lo = f"max(0, {be})"
    if u == "lo":
        got = gp(f"tre_F({B}, {al}, {be}, {lo}, 1, abs({be}))")
    else:
        U = _rat(u)
        got = gp(f"tre_F({B}, {al}, {be}, {U}, 0, {U} - {lo})")
    return _mp(got).real


def _periods_gp(gp, a, b, c) -> dict[str, list[mpmath.mpc]]:
    """{'sigma': [dx/y, x dx/y, omega], 'delta': [...]} oriented as described above."""
    rows = gp(f"tre_periods({', '.join(_gp_args(a, b, c))})")
    out = {}
    for row in rows:
        dxy, xdxy, om = (_mp(v) for v in row)
        if abs(dxy.imag) < mpmath.mpf(10) ** (-GP_DIGITS + 10) * abs(dxy):
            name, sign = "sigma", mpmath.sign(dxy.real)
        else:
            assert abs(dxy.real) < mpmath.mpf(10) ** (-GP_DIGITS + 10) * abs(dxy)
            name, sign = "delta", mpmath.sign(dxy.imag)
        out[name] = [sign * dxy, sign * xdxy, sign * om]
    assert set(out) == {"sigma", "delta"}, "PARI's lattice basis is not the rectangular one"
    return out


def _lower(p: Parameters):
    return 0 if p.regime == "rotating" else BETA


def _is_multiple_of_2pi(x) -> bool:
    k = x / (2 * mpmath.pi)
    return abs(k - mpmath.nint(k.real)) < mpmath.mpf(10) ** (-DIGITS)


def _u_values(c: str) -> list[str]:
    near = {"-0.001": "0.05", "0.001": "1e-4", "-1e-8": "1e-6", "1e-6": "1e-7", "-1e-6": "1e-4"}
    return ["lo", near[c], "0.3", "0.9"]


# ---------------------------------------------------------------------------------------------
# F(u): Carlson/Arb against intnum, and the returned error bounds the actual one
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("abc", CASES, ids=IDS)
def test_F_matches_pari_intnum(gp, abc):
    p = Parameters(*abc)
    for u in _u_values(abc[2]):
        with mpmath.workdps(GP_DIGITS):
            ref = _F_gp(gp, *abc, u)
            got = F(p, _lower(p) if u == "lo" else u, dps=DIGITS)
            assert agree(got.value, ref, DIGITS), (u, got.value, ref)
            # rigorous: the Arb radius covers the distance to PARI (whose own error ~ 1e-68)
            assert abs(got.value - ref) <= got.error + mpmath.mpf(10) ** (-GP_DIGITS + 5) * ref


# ---------------------------------------------------------------------------------------------
# The Weierstrass periods: first the map itself (PARI against PARI), then the library
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("abc", CASES, ids=IDS)
def test_weierstrass_map_against_intnum(gp, abc):
    """The documented map x = alpha beta / T: the lattice periods of dx/y and x dx/y are twice
    the real integrals over [max(0, beta), 1] and (times i) over the gap (the real period of
    x dx/y modulo 2 pi); omega's sigma period is 2 F(max(0, beta)) modulo 2 pi."""
    a, b, c = abc
    B, al, be = _gp_args(a, b, c)
    r1, r2 = (be, "0") if Fraction(c) > 0 else ("0", be)
    with mpmath.workdps(GP_DIGITS):
        per = _periods_gp(gp, *abc)
        for k in (0, 1):
            gap = _mp(gp(f"tre_gap({al}, {be}, {r1}, {r2}, {k})")).real
            assert agree(per["delta"][k].imag, 2 * gap, DIGITS + 10)
            seg = _mp(gp(f"tre_seg({al}, {be}, {k})")).real
            if k == 0:
                assert agree(per["sigma"][k].real, 2 * seg, DIGITS + 10)
            else:  # x dx/y is of the third kind: its lattice periods are fixed modulo 2 pi
                assert _is_multiple_of_2pi(per["sigma"][k].real - 2 * seg)
        assert _is_multiple_of_2pi(per["sigma"][2] - 2 * _F_gp(gp, *abc, "lo"))


@pytest.mark.parametrize("abc", CASES, ids=IDS)
def test_delta_period_matches_pari(gp, abc):
    """oint_delta omega = 2iS (Carlson half period) against PARI: equal imaginary parts to 50
    digits, and the real part of PARI's value is a multiple of 2 pi (a residue at infinity)."""
    p = Parameters(*abc)
    with mpmath.workdps(GP_DIGITS):
        ref = _periods_gp(gp, *abc)["delta"][2]
        got = delta_period(p, dps=DIGITS)
        assert got.value.real == 0
        assert agree(got.value.imag, ref.imag, DIGITS)
        assert abs(got.value.imag - ref.imag) <= got.error + mpmath.mpf(10) ** (-GP_DIGITS + 5)
        assert _is_multiple_of_2pi(ref.real)
        k = k_coefficient(p, dps=DIGITS)
        assert agree(k.value, ref.imag / (2 * mpmath.pi), DIGITS)


@pytest.mark.parametrize("abc", CASES, ids=IDS)
def test_sigma_period_matches_pari(gp, abc):
    """oint_sigma omega = 2F(max(0, beta)) against PARI's Weierstrass period: equal modulo 2 pi
    (to 50 digits)."""
    p = Parameters(*abc)
    with mpmath.workdps(GP_DIGITS):
        ref = _periods_gp(gp, *abc)["sigma"][2]
        got = sigma_period(p, dps=DIGITS)
        assert abs(ref.imag) < mpmath.mpf(10) ** (-GP_DIGITS + 10)
        assert _is_multiple_of_2pi(got.value - ref.real)


@pytest.mark.parametrize("abc", CASES[:2], ids=IDS[:2])
def test_dx_over_y_delta_period_by_path_matches_pari(gp, abc):
    """The library's path integration of dx/y (its sheet convention, no Carlson) around
    delta = |x| = 0.3 counter-clockwise on the upper sheet, against PARI's lattice period."""
    from riemann_tre.geometry.cycles import delta

    p = Parameters(*abc)
    with mpmath.workdps(GP_DIGITS):
        ref = _periods_gp(gp, *abc)["delta"][0]
        total = mpmath.mpc(0)
        for path, sheet in delta(p, "0.3").pieces:
            total += integrate(p, dx_over_y(), path, sheet, dps=30).value
        assert agree(total, ref, 28)


@pytest.mark.parametrize("abc,u", [(("1", "0.5", "0.25"), "lo"), (("0.5", "0.5", "-1/6"), "0.6")],
                         ids=["rotating", "oscillating"])
def test_F_at_the_carlson_table_parameters(gp, abc, u):
    """The two parameter sets of tests/test_known_carlson.py whose reduction lands on
    Carlson's table (F(0) and F(3/5)): at 50 digits against intnum."""
    p = Parameters(*(v if "/" not in v else Fraction(v) for v in abc))
    with mpmath.workdps(GP_DIGITS):
        ref = _F_gp(gp, *abc, u)
        assert agree(F(p, _lower(p) if u == "lo" else u, dps=DIGITS).value, ref, DIGITS)

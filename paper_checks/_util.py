"""Small helpers shared by the claim modules: the report's numbers under the decimal contract.

Every number the verification report prints in its free text goes through one of these
(issue 20, :func:`riemann_tre.core.result.enclosing`):

* :func:`pm`, :func:`res`, :func:`ball` -- a computed value with its error, ``v +/- e``: the
  digits the error supports (at most ``digits``) and an error, rounded up, that bounds the
  distance from the printed decimal to the true value, its rounding included;
* :func:`est` -- the same for a heuristic estimate (no rigorous error), marked ``(estimate)``;
* :func:`exact` -- an exact rational (a grid point, a parameter typed in the paper), printed
  exactly (a terminating decimal, else ``p/q``), :func:`frac` when it is shown rounded;
* :func:`up`, :func:`down` -- one end of a bound, rounded outwards (an upper bound never
  printed below the true one);
* :func:`jnum`, :func:`jball`, :func:`jfrac` -- the same for a verdict's machine-readable
  ``evidence``, as ``{"value": v, "error": e}``.

Values of the paper (``paper_checks.printed``) are its strings, printed as they stand.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import flint
import mpmath

from riemann_tre.core.precision import working_dps
from riemann_tre.core.result import (
    Result,
    decimal_up,
    enclosing,
    enclosing_string,
    exact_fraction_of,
)

from .symbolic import brief

__all__ = ["DIGITS", "agree_digits", "arb_of", "ball", "brief", "down", "est", "exact", "frac",
           "jball", "jfrac", "jnum", "pm", "res", "up"]

#: The most significant digits the report prints of one number (the error may allow fewer).
DIGITS = 12


def pm(x: Any, err: Any, digits: int = DIGITS) -> str:
    """``x`` with its absolute error ``err`` as ``"v +/- e"`` under the decimal contract
    (:func:`~riemann_tre.core.result.enclosing_string`): at most ``digits`` significant digits,
    only those ``err`` supports, and ``e`` (rounded up) bounds ``|v - x| + |err|``, so that the
    true value lies within ``e`` of ``v`` whenever it lies within ``err`` of ``x``.

    >>> pm(mpmath.mpf(2) / 3, mpmath.mpf("1e-10"), 6)
    '0.666667 +/- 3.4e-7'
    """
    v, e = enclosing_string(x, err, digits)
    return f"{v} +/- {e}"


def res(r: Result, digits: int = DIGITS, real: bool = False) -> str:
    """A :class:`~riemann_tre.core.result.Result` as :func:`pm` (at most ``min(digits,
    r.dps)`` digits; ``real``: its real part, whose error the modulus bound also bounds); an
    error that is not rigorous (a quadrature's estimate) is marked ``(estimate)``."""
    value = mpmath.re(r.value) if real else r.value
    out = pm(value, r.error, min(digits, r.dps))
    return out if r.rigorous else out + " (estimate)"


def est(x: Any, err: Any, digits: int = DIGITS) -> str:
    """A heuristic value: :func:`pm` with an *estimated* error (the difference of two
    independent evaluations, or a quadrature's own estimate), marked ``(estimate)``."""
    return pm(x, err, digits) + " (estimate)"


def _exact_mpf(x: flint.arb) -> mpmath.mpf:
    """The midpoint of a ball (a binary number) as an mpf, exactly (no rounding)."""
    m, e = x.man_exp()
    return mpmath.mp.make_mpf(mpmath.libmp.from_man_exp(int(m), int(e)))


def ball(x: flint.arb | flint.acb, digits: int = DIGITS) -> str:
    """An Arb ball as :func:`pm`: its midpoint and radius read exactly (a complex ball's
    radius bounds both parts).

    >>> ball(flint.arb(1) / 3, 5)
    '0.33333 +/- 3.4e-6'
    """
    if isinstance(x, flint.acb):
        mid = mpmath.mpc(_exact_mpf(x.real.mid()), _exact_mpf(x.imag.mid()))
        rad = max(_exact_mpf(x.real.rad()), _exact_mpf(x.imag.rad()))
        return pm(mid, rad, digits)
    if not x.is_finite():
        return f"{x} (not finite)"
    return pm(_exact_mpf(x.mid()), _exact_mpf(x.rad()), digits)


def jnum(x: Any, err: Any, digits: int = DIGITS) -> dict[str, Any]:
    """:func:`pm` for a verdict's machine-readable ``evidence``: ``{"value": v, "error": e}``
    (:func:`~riemann_tre.core.result.enclosing`; ``v`` a decimal string, or ``{"re", "im"}``).

    >>> jnum(mpmath.mpf(2) / 3, mpmath.mpf("1e-10"), 6)
    {'value': '0.666667', 'error': '3.4e-7'}
    """
    v, e = enclosing(x, err, digits)
    return {"value": v, "error": e}


def jball(x: flint.arb, digits: int = DIGITS) -> dict[str, Any]:
    """:func:`jnum` of an Arb ball (its exact midpoint and radius)."""
    return jnum(_exact_mpf(x.mid()), _exact_mpf(x.rad()), digits)


def jfrac(q: Any, digits: int = DIGITS) -> dict[str, Any]:
    """:func:`frac` for ``evidence``: ``{"value": v, "error": e}`` (``"0.0"`` when exact)."""
    q = Fraction(q)
    text = exact(q)
    if "/" not in text and len(text.lstrip("-").lstrip("0.").replace(".", "")) <= digits:
        return {"value": text, "error": "0.0"}
    r = _rounded(q, digits, "near")
    return {"value": _sci(r), "error": decimal_up(abs(r - q))}


def arb_of(x: Any, err: Any = 0) -> flint.arb:
    """A real ``x`` (mpf, decimal string, Fraction, :class:`Result`) with absolute error
    ``err`` as an Arb ball that contains every value within ``err`` of ``x`` (exact midpoint,
    radius rounded up), for the arithmetic of derived numbers; call it inside
    :func:`~riemann_tre.core.precision.working_dps`."""
    if isinstance(x, Result):
        x, err = x.value, x.error
    if isinstance(x, str):
        x = Fraction(x)
    q = Fraction(x) if isinstance(x, Fraction | int) else exact_fraction_of(x)
    mid = flint.arb(q.numerator) / q.denominator
    e = exact_fraction_of(abs(mpmath.mpmathify(err))) if not isinstance(err, Fraction) else err
    return mid + flint.arb(0, flint.arb(e.numerator) / e.denominator)


def exact(q: Any) -> str:
    """An exact rational (``Fraction``, ``int`` or decimal string) printed exactly: a
    terminating decimal, else ``p/q``.

    >>> exact(Fraction(7524, 10000)), exact(Fraction(101, 12)), exact("1e-3")
    ('0.7524', '101/12', '0.001')
    """
    q = Fraction(q)
    if q.denominator == 1:
        return str(q.numerator)
    d = q.denominator
    for f in (2, 5):
        while d % f == 0:
            d //= f
    if d != 1 or q.denominator > 10**40:
        return f"{q.numerator}/{q.denominator}"
    k = 0
    while (q * 10**k).denominator != 1:
        k += 1
    scaled = abs(q) * 10**k
    digits = str(scaled.numerator).rjust(k + 1, "0")
    return ("-" if q < 0 else "") + f"{digits[:-k]}.{digits[-k:]}"


def frac(q: Any, digits: int = 6) -> str:
    """An exact rational shown with ``digits`` significant digits: exactly when its
    terminating decimal is that short, else rounded to nearest as ``"v +/- e"``, ``e`` the
    rounding (rounded up).

    >>> frac(Fraction(1, 1200), 6), frac(Fraction(3, 4), 6), frac(Fraction(101, 12), 3)
    ('0.000833333 +/- 3.4e-10', '0.75', '8.42 +/- 3.4e-3')
    """
    q = Fraction(q)
    text = exact(q)
    if "/" not in text and len(text.lstrip("-").lstrip("0.").replace(".", "")) <= digits:
        return text
    r = _rounded(q, digits, "near")
    return f"{_sci(r)} +/- {decimal_up(abs(r - q))}"


def _exponent(q: Fraction) -> int:
    """The decimal exponent of ``q != 0``: ``10^e <= |q| < 10^(e+1)``."""
    a, e = abs(q), len(str(abs(q.numerator))) - len(str(q.denominator))
    while Fraction(10) ** e > a:
        e -= 1
    while Fraction(10) ** (e + 1) <= a:
        e += 1
    return e


def _rounded(q: Fraction, digits: int, mode: str) -> Fraction:
    """``q`` rounded to ``digits`` significant digits: ``"up"`` (towards +inf), ``"down"`` or
    ``"near"`` (half up)."""
    if q == 0:
        return q
    scale = Fraction(10) ** (_exponent(q) - digits + 1)
    n = q / scale
    if mode == "near":
        n += Fraction(1, 2)
    k = -(-n.numerator // n.denominator) if mode == "up" else n.numerator // n.denominator
    return k * scale


def _sci(r: Fraction) -> str:
    """A short exact decimal with the exponent rule of
    :func:`~riemann_tre.core.precision.decimal_string` (fixed for ``1e-4 <= |r| < 1e6``)."""
    if r == 0:
        return "0"
    e = _exponent(r)
    if -4 <= e < 6:
        return exact(r)
    return f"{exact(r / Fraction(10) ** e)}e{e:+d}"


def _round_to(q: Fraction, digits: int, upward: bool) -> str:
    """``q`` rounded up or down to ``digits`` significant digits, as :func:`_sci`."""
    return _sci(_rounded(q, digits, "up" if upward else "down"))


def _bound_fraction(x: Any, upper: bool) -> Fraction:
    if isinstance(x, flint.arb):
        end = x.upper() if upper else x.lower()
        return exact_fraction_of(_exact_mpf(end))
    return Fraction(x) if isinstance(x, Fraction | int | str) else exact_fraction_of(x)


def up(x: Any, digits: int = 2) -> str:
    """An upper bound printed rounded **up** to ``digits`` significant digits (of a ball:
    its upper end), so that the printed bound is never below the true one.

    >>> up(Fraction(1234, 10**6)), up(flint.arb(2).sqrt(), 4)
    ('0.0013', '1.415')
    """
    return _round_to(_bound_fraction(x, True), digits, True)


def down(x: Any, digits: int = 2) -> str:
    """A lower bound printed rounded **down** to ``digits`` significant digits (of a ball: its
    lower end)."""
    return _round_to(_bound_fraction(x, False), digits, False)


def agree_digits(x: Any, y: Any, cap: int = 1000) -> int:
    """Number of significant digits on which ``x`` and ``y`` agree, at most ``cap`` (the
    digits the two values were computed to: equal values agree to all of them, not more)."""
    with working_dps(1090):
        x, y = mpmath.mpmathify(x), mpmath.mpmathify(y)
        if x == y:
            return cap
        return min(cap, max(0, int(mpmath.floor(-mpmath.log10(abs(x - y) / abs(y))))))



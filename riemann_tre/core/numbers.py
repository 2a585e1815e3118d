r"""Conversions between the three number systems of the library, and THE ball check.

The library keeps parameters *exact* (``int``, decimal ``str``, ``Fraction``, ``float``,
mpmath numbers, as the user gave them) and converts them where they are used:

* :func:`to_mpf` -- an mpmath real at the current mpmath precision;
* :func:`to_arb` -- an Arb ball (python-flint) that *contains* the exact value (a decimal
  string such as ``"0.06"`` is enclosed exactly, not rounded to the nearest double);
* :func:`exact_float` -- ``float(x)`` for the inputs that ``to_mpf`` reads the same way;
* :func:`arb_to_mpf` -- the midpoint and radius of a ball as mpmath numbers.

:func:`ball_result` is the one place where an Arb enclosure becomes a
:class:`~riemann_tre.core.result.Result`: it
checks that the radius meets the tolerance of ``dps`` digits,
:math:`r \le 10^{-\mathrm{dps}}\max(1, |m|)` (absolute for small values, relative for large
ones), and raises :class:`~riemann_tre.core.errors.PrecisionError` otherwise.

Examples
--------
>>> import mpmath
>>> from riemann_tre.core.precision import working_dps
>>> with working_dps(20):
...     ball = to_arb("0.06")   # encloses 6/100 exactly
...     print(ball.contains(to_arb("0.06")), arb_to_mpf(ball)[0])
True 0.06
>>> with working_dps(20):
...     print(ball_result(to_arb(2).sqrt(), 20, "sqrt"))
1.4142135623730950488 (+/- 1.7e-21, sqrt)
"""

from __future__ import annotations

import math
import re
from fractions import Fraction
from typing import Any

import flint
import mpmath
from mpmath.libmp import from_man_exp

from riemann_tre.core.errors import ParameterError, PrecisionError
from riemann_tre.core.precision import working_prec
from riemann_tre.core.result import Result

arb = flint.arb

__all__ = [
    "Number",
    "arb_to_mpf",
    "ball_meets_tolerance",
    "ball_result",
    "exact_float",
    "exact_fraction",
    "mpf_to_arb",
    "pow10_neg",
    "remember",
    "to_arb",
    "to_mpf",
]

Number = int | float | str | Fraction | mpmath.mpf


def to_mpf(x: Any, name: str = "value") -> mpmath.mpf:
    """Convert an exact-ish input to an mpmath real at the current precision.

    Raises :class:`~riemann_tre.core.errors.ParameterError` (naming ``name``) for booleans, complex
    numbers, strings
    that are not numbers, and non-finite values.
    """
    if isinstance(x, bool):
        raise ParameterError(f"{name} must be a real number, got {x!r}")
    try:
        if isinstance(x, Fraction):
            return mpmath.mpf(x.numerator) / x.denominator
        if isinstance(x, mpmath.mpc) or isinstance(x, complex):
            raise ParameterError(f"{name} must be real, got {x!r}")
        v = mpmath.mpf(x)
    except (TypeError, ValueError) as exc:
        raise ParameterError(f"{name} must be a real number, got {x!r}") from exc
    if not mpmath.isfinite(v):
        raise ParameterError(f"{name} must be finite, got {x!r}")
    return v


def to_arb(x: Any) -> flint.arb:
    """An Arb ball containing the exact value of ``x`` (decimal strings are enclosed exactly).

    ``int``, ``str`` and ``Fraction`` are exact; floats and mpmath numbers are converted
    exactly from their binary value (a float is read at mpmath's precision first, which
    loses nothing at 53 bits or more).
    """
    if isinstance(x, flint.arb):
        return x
    if isinstance(x, str):
        key = (x, flint.ctx.prec)  # the ball depends on the precision it is read at
        got = _ARB_OF_STR.get(key)
        if got is None:
            got = remember(_ARB_OF_STR, key, arb(x.strip()))
        return got
    if isinstance(x, int):
        return arb(x)
    if hasattr(x, "numerator") and hasattr(x, "denominator") and not isinstance(x, float):
        return arb(int(x.numerator)) / int(x.denominator)
    return mpf_to_arb(to_mpf(x))


def mpf_to_arb(v: mpmath.mpf) -> flint.arb:
    """The exact ball (radius 0) of an mpmath real (``mpf.man_exp`` drops the sign, so this
    reads the raw tuple)."""
    sign, man, exp, _ = v._mpf_
    if not man:
        return arb(0)
    return arb((-int(man) if sign else int(man), int(exp)))


def arb_to_mpf(x: flint.arb) -> tuple[mpmath.mpf, mpmath.mpf]:
    """The midpoint and radius of a ball as mpmath numbers, rounded at mpmath's precision.

    Raises :class:`~riemann_tre.core.errors.PrecisionError` for a ball that is not finite (an
    enclosure that lost every digit, e.g. next to a branch point at too low a precision)."""
    if not x.is_finite():
        raise PrecisionError(f"an Arb enclosure is not finite ({x}): the precision used here "
                             "does not separate the quantity from its singularity")
    m, e = x.mid().man_exp()
    rm, re_ = x.rad().man_exp()
    # = mpmath.ldexp(int(m), int(e)) (round to nearest at the current precision), 3x cheaper
    pr = mpmath.mp._prec_rounding
    make = mpmath.mp.make_mpf
    return (make(from_man_exp(int(m), int(e), *pr)), make(from_man_exp(int(rm), int(re_), *pr)))


#: Decimal literals that ``float`` and ``mpmath.mpf`` read the same way.
_DECIMAL = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")


def exact_float(x: Any) -> float | None:
    """``float(x)`` for the inputs that :func:`to_mpf` reads the same way, else ``None``.

    For quick decisions in double precision that are then confirmed (or deferred to
    high precision) by the caller.

    >>> exact_float("1e-3"), exact_float("pi"), exact_float(True)
    (0.001, None, None)
    """
    if isinstance(x, str):
        got = _FLOAT_OF_STR.get(x, _MISSING)  # read once: the domain check runs at every call
        if got is _MISSING:
            got = remember(_FLOAT_OF_STR, x,
                           float(x) if _DECIMAL.fullmatch(x) is not None else None)
        return got  # type: ignore[return-value]
    if isinstance(x, bool):
        return None
    if isinstance(x, int | float | Fraction | mpmath.mpf):
        try:
            return float(x)
        except OverflowError:
            return None
    return None


_MISSING = object()
#: ``exact_float`` of the strings seen (by :func:`remember`).
_FLOAT_OF_STR: dict[str, float | None] = {}

#: The most entries a :func:`remember` cache keeps before it starts afresh.
CACHE_MAX = 512


def remember(cache: dict[Any, Any], key: Any, value: Any) -> Any:
    """Store ``value`` under ``key`` in a bounded cache (cleared when full); return ``value``."""
    if len(cache) >= CACHE_MAX:
        cache.clear()
    cache[key] = value
    return value


_POW10: dict[tuple[int, int], mpmath.mpf] = {}
#: ``to_arb`` of the strings seen, by ``(text, flint precision)`` (Arb balls are immutable).
_ARB_OF_STR: dict[tuple[str, int], flint.arb] = {}


#: Decimal exponents beyond which an input is not converted to an exact ``Fraction`` (the
#: integer ``10**e`` would take long to build); such inputs are far from 1 and from beta.
_EXACT_EXPONENT_MAX = 4000


def exact_fraction(x: Any) -> Fraction | None:
    """``x`` as an exact ``Fraction`` when it is an int, a ``Fraction``, a float or a plain
    decimal string of moderate exponent; ``None`` otherwise (mpmath numbers, ``"pi"``, ...)."""
    # text first: the parameters and u are read at every call, and the test against the
    # union below is slow for a str (Fraction is an abstract base class: __instancecheck__)
    if isinstance(x, str):
        if x in _FRACTION_OF_STR:  # parsed once
            return _FRACTION_OF_STR[x]
        m = _DECIMAL_EXP.fullmatch(x.strip())
        q = (None if m is None or abs(int(m.group(2) or 0)) > _EXACT_EXPONENT_MAX
             else Fraction(x.strip()))
        return remember(_FRACTION_OF_STR, x, q)
    if isinstance(x, bool):
        return None
    if isinstance(x, int | Fraction | float):
        return Fraction(x) if not isinstance(x, float) or math.isfinite(x) else None
    return None


#: ``exact_fraction`` of the strings seen (a ``Fraction`` is immutable), bounded by
#: :func:`remember`.
_FRACTION_OF_STR: dict[str, Fraction | None] = {}


_DECIMAL_EXP = re.compile(r"([+-]?(?:\d+\.?\d*|\.\d+))(?:[eE]([+-]?\d+))?")


def pow10_neg(dps: int) -> mpmath.mpf:
    """``mpmath.mpf(10) ** -dps`` at the current mpmath precision (cached: it is the tolerance
    of every result)."""
    key = (dps, mpmath.mp.prec)
    got = _POW10.get(key)
    if got is None:
        got = remember(_POW10, key, mpmath.mpf(10) ** (-dps))
    return got


def _man_exp4(ball: flint.arb) -> tuple[int, int, int, int]:
    """``(m, e, rm, re_)``: the midpoint ``m 2^e`` and radius ``rm 2^re_`` of a finite real
    ball as Python integers. The last ball decomposed is remembered (one slot, by identity;
    balls are immutable), so that :func:`ball_result` after :func:`ball_meets_tolerance` on
    the same ball, the usual sequence, decomposes it once."""
    global _LAST_PARTS
    last = _LAST_PARTS  # read once: another thread may replace the slot meanwhile
    if last[0] is ball:
        return last[1]
    fm, fe = ball.mid().man_exp()
    frm, fre = ball.rad().man_exp()
    parts = (int(fm), int(fe), int(frm), int(fre))
    _LAST_PARTS = (ball, parts)  # holding the ball keeps its id from being reused
    return parts


_LAST_PARTS: tuple[Any, tuple[int, int, int, int]] = (None, (0, 0, 0, 0))


def ball_meets_tolerance(ball: flint.arb, dps: int) -> bool:
    r"""Whether a ball is finite with radius :math:`\le 10^{-\mathrm{dps}}\max(1, |m|)`
    (compared at the current mpmath precision)."""
    if not ball.is_finite():
        return False
    # first by the binary exponents (a factor 2 to spare); a ball within a factor 4 of the
    # tolerance is decided at mpmath's precision as before
    m, e, rm, re_ = _man_exp4(ball)
    if _below_tolerance(m, e, rm, re_, dps, 0):
        return True
    mid, rad = arb_to_mpf(ball)
    return bool(rad <= pow10_neg(dps) * max(1, abs(mid)))


_arb_type = flint.arb


def ball_result(ball: flint.arb | flint.acb, dps: int, method: str,
                extra: dict[str, Any] | None = None) -> Result:
    r"""The :class:`~riemann_tre.core.result.Result` of an Arb enclosure: midpoint, radius (a
    rigorous error bound).

    Parameters
    ----------
    ball : flint.arb or flint.acb
        The enclosure, computed at the working precision of ``dps`` (a complex ball gives an
        ``mpc`` value whose error bounds the modulus of the difference).
    dps : int
        Digits asked for: the radius must satisfy :math:`r \le 10^{-\mathrm{dps}}\max(1,|m|)`.
    method : str
        Recorded in the result (and named in the error message).
    extra : dict, optional
        Method-specific details for ``Result.extra``.

    Raises
    ------
    PrecisionError
        When the ball is not finite or its radius exceeds the tolerance (digits were lost).
    """
    if not ball.is_finite():
        raise PrecisionError(f"{method}: the Arb enclosure is not finite")
    # The midpoint is kept with 32 guard bits beyond mpmath's precision, and the radius
    # covers its rounding (half an ulp <= |mid| 2^-bits) and its own rounding.
    bits = mpmath.mp.prec + 32
    if type(ball) is _arb_type:
        # the same numbers as the complex branch, in mpmath's low-level functions at ``bits``
        # (round to nearest, as mpmath's arithmetic at that precision): no precision block.
        # Inlined (this runs once per number the front door returns): the midpoint rounded
        # to nearest, the radius plus half an ulp of the midpoint (|mid| 2^-bits) plus its
        # own rounding (rad 2^(1-bits)), each sum rounded to nearest at ``bits``
        m, e, rm, re_ = _man_exp4(ball)
        mid_ = from_man_exp(m, e, bits, "n")
        rad_ = from_man_exp(rm, re_, bits, "n")
        rad_ = _radius_with_rounding(mid_, rad_, bits)
        mid, rad = _new(_mpf_type), _new(_mpf_type)
        mid._mpf_, rad._mpf_ = mid_, rad_
        if _below_tolerance(m, e, rm, re_, dps, bits):
            return Result(mid, rad, dps, method, True, extra or {})
    else:
        with working_prec(bits):  # a complex ball: |error| <= radius(re) + radius(im)
            (mre, rre), (mim, rim) = arb_to_mpf(ball.real), arb_to_mpf(ball.imag)
            mid, rad = mpmath.mpc(mre, mim), rre + rim
            rounding = mpmath.ldexp(abs(mre) + abs(mim), -bits)  # both parts' roundings
            rad += rounding + mpmath.ldexp(rad, 1 - bits)
    if rad > pow10_neg(dps) * max(1, abs(mid)):
        raise PrecisionError(
            f"{method}: Arb radius {mpmath.nstr(rad, 3)} exceeds the tolerance for {dps} digits"
        )
    return Result(mid, rad, dps, method, True, extra or {})


_new = object.__new__
_mpf_type = mpmath.mpf
_normalize = mpmath.libmp.libmpf.normalize


def _radius_with_rounding(mid_: tuple[Any, ...], rad_: tuple[Any, ...],
                          bits: int) -> tuple[Any, ...]:
    """``rad + (|mid| 2^-bits + rad 2^(1-bits))`` of two normalized mpf tuples (``rad >= 0``,
    both of at most ``bits`` bits), each sum rounded to nearest at ``bits`` bits: what
    ``mpf_add(rad, mpf_add(mpf_shift(mpf_abs(mid), -bits), mpf_shift(rad, 1 - bits), bits,
    "n"), bits, "n")`` returns. ``mpf_add`` is correctly rounded, and so is the exact integer
    sum normalized once by mpmath's ``normalize``: the same bits, without ``mpf_add``'s
    Python-level case analysis (this runs once per number the front door returns)."""
    _, mm, me, _ = mid_
    _, rm, re_, rbc = rad_
    # the inner sum |mid| 2^-bits + rad 2^(1-bits), exact, then rounded
    if mm and rm:
        xe, ye = me - bits, re_ + 1 - bits
        if xe >= ye:
            man, exp = (mm << (xe - ye)) + rm, ye
        else:
            man, exp = mm + (rm << (ye - xe)), xe
        _, im, ie, _ = _normalize(0, man, exp, man.bit_length(), bits, "n")
    elif mm:
        im, ie = mm, me - bits  # a single term of at most ``bits`` bits: exact
    elif rm:
        im, ie = rm, re_ + 1 - bits
    else:
        return rad_
    if not rm:
        return (0, im, ie, im.bit_length())
    # the outer sum rad + inner, exact, then rounded
    if re_ >= ie:
        man, exp = (rm << (re_ - ie)) + im, ie
    else:
        man, exp = rm + (im << (ie - re_)), re_
    return _normalize(0, man, exp, man.bit_length(), bits, "n")


#: An upper bound of :math:`\log_2 10 = 3.32192809\ldots`, so that :math:`10^{-d} \ge
#: 2^{-3.3219281 d}` (the exponent test of :func:`_below_tolerance` keeps a factor 2 to spare).
_LOG2_10_UP = 3.3219281
#: ``floor(-dps * _LOG2_10_UP) - 1`` by ``dps``: :math:`2^{t} \le 10^{-\mathrm{dps}}`.
_TOL_EXP: dict[int, int] = {}


def _below_tolerance(m: int, e: int, rm: int, re_: int, dps: int, bits: int) -> bool:
    r"""Whether a ball of midpoint ``m 2^e`` and radius ``rm 2^re_`` certainly meets the
    tolerance :math:`10^{-\mathrm{dps}}\max(1, |m|)` with a factor 2 to spare, from the binary
    exponents alone (integers: no arithmetic on numbers). With ``bits``, for
    :func:`ball_result`: the radius it forms (radius, half an ulp of the midpoint at ``bits``
    bits, the radius's own rounding: at most :math:`2r + |m| 2^{1-bits}`). ``False`` means
    "compare at mpmath's precision", never "misses"."""
    t_lo = _TOL_EXP.get(dps)  # 2^t_lo <= 10^-dps
    if t_lo is None:
        t_lo = remember(_TOL_EXP, dps, math.floor(-dps * _LOG2_10_UP) - 1)
    if m:
        mag = e + abs(m).bit_length()  # 2^(mag - 1) <= |mid| < 2^mag
        if mag > 1:
            t_lo += mag - 1  # 2^t_lo <= tolerance
        # half an ulp and the rounding of the radius: 2^(mag + 1 - bits), twice to spare
        if bits and mag + 3 - bits > t_lo:
            return False
    # 2 r < 2^(r_hi + 1) with radius < 2^r_hi, r_hi = re_ + bitlength(rm), twice to spare
    return not rm or re_ + rm.bit_length() + 3 <= t_lo

"""Numbers that carry their evidence: value, error bound or estimate, precision, method."""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import mpmath

from riemann_tre.core.precision import decimal_string, digits_from_error, working_dps


@dataclass(frozen=True, init=False)
class Result:
    """A computed number with its error.

    Attributes
    ----------
    value : mpmath.mpf or mpmath.mpc
        The value, at (at least) ``dps`` digits.
    error : mpmath.mpf
        Absolute error: a rigorous bound when ``rigorous`` is true (an Arb ball radius),
        otherwise an estimate (difference of two quadrature levels or two precisions).
    dps : int
        Digits requested by the caller; ``error`` is below ``10**-dps * max(1, |value|)``.
    method : str
        How the value was obtained (``"carlson-arb"``, ``"tanh-sinh"``, ...).
    rigorous : bool
        Whether ``error`` is a proven bound.
    extra : dict
        Method-specific details (node counts, second method's value, ...).
    """

    value: Any
    error: Any
    dps: int
    method: str
    rigorous: bool = False
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    def __init__(self, value: Any, error: Any, dps: int, method: str, rigorous: bool = False,
                 extra: dict[str, Any] | None = None) -> None:
        # the fields written straight into the instance dict: a frozen dataclass's own
        # __init__ calls object.__setattr__ once per field, which doubled the cost of a
        # Result next to a 15-digit evaluation (issue 23); ``extra`` defaults to a new dict
        d = self.__dict__
        d["value"] = value
        d["error"] = error
        d["dps"] = dps
        d["method"] = method
        d["rigorous"] = rigorous
        d["extra"] = {} if extra is None else extra

    @property
    def digits(self) -> int:
        """Correct significant digits implied by ``error`` (capped at ``dps``; all ``dps`` of
        them for an exact result, ``error == 0``)."""
        if mpmath.mpmathify(self.error) == 0:
            return self.dps
        return min(self.dps, digits_from_error(self.value, self.error))

    def __float__(self) -> float:
        return float(mpmath.re(self.value)) if isinstance(self.value, mpmath.mpc) else float(
            self.value
        )

    def __complex__(self) -> complex:
        return complex(self.value)

    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict under the decimal contract (:func:`enclosing`): the value as decimal
        strings with the digits the error supports (at most ``dps``), complex as ``{"re",
        "im"}``, and an ``error`` that bounds the distance from the printed decimal to the true
        value, its rounding included.

        >>> Result(mpmath.mpf(2) / 3, mpmath.mpf("2e-9"), 30, "example").to_json()["error"]
        '5.4e-9'
        """
        value, error = enclosing(self.value, self.error, self.dps)
        return {
            "value": value,
            "error": error,
            "dps": self.dps,
            "method": self.method,
            "rigorous": self.rigorous,
        }

    def __str__(self) -> str:
        """The value with the digits its error supports (at most ``dps``; a part no larger
        than the error prints as ``0``), an error that bounds the distance from that decimal to
        the true value (the rounding of the decimal and every part printed as ``0`` included:
        :func:`enclosing`), the method.

        >>> print(Result(mpmath.mpf(2) / 3, mpmath.mpf("2e-9"), 30, "example"))
        0.66666667 (+/- 5.4e-9, example)
        >>> print(Result(mpmath.mpf(1) / 8, mpmath.mpf(0), 40, "exact"))
        0.1250000000000000000000000000000000000000 (+/- 0.0, exact)
        >>> print(Result(mpmath.mpc("0.5", "3e-40"), mpmath.mpf("1e-35"), 30, "example"))
        (0.500000000000000000000000000000 + 0j) (+/- 1.1e-35, example)
        >>> print(Result(mpmath.mpf("2.18e-25"), mpmath.mpf("4e-31"), 30, "tiny"))
        2.1800e-25 (+/- 4.1e-31, tiny)
        """
        v, e = enclosing_string(self.value, self.error, self.dps)
        return f"{v} (+/- {e}, {self.method})"

    def __repr__(self) -> str:
        """The value and error of :func:`enclosing` (no decimal beyond what the error supports),
        with ``dps``, the method and whether the error is rigorous.

        >>> Result(mpmath.mpf(2) / 3, mpmath.mpf("2e-9"), 30, "example")
        Result('0.66666667', error='5.4e-9', dps=30, method='example', rigorous=False)
        """
        v, e = enclosing_string(self.value, self.error, self.dps)
        return (f"Result({v!r}, error={e!r}, dps={self.dps}, method={self.method!r}, "
                f"rigorous={self.rigorous})")

    def _repr_latex_(self) -> str:
        r"""LaTeX for Jupyter: the value and error of :func:`enclosing`, exponents as
        :math:`\times 10^{n}`.

        >>> from riemann_tre.core.precision import working_dps
        >>> with working_dps(30):
        ...     r = Result(mpmath.mpf(1) / 3, mpmath.mpf("1.5e-30"), 30, "example")
        >>> print(r._repr_latex_())
        $0.33333333333333333333333333333 \pm 4.9 \times 10^{-30}$
        """
        v, e = enclosing(self.value, self.error, self.dps)
        return f"${latex_printed(v)} \\pm {latex_decimal(e)}$"


def latex_decimal(s: str) -> str:
    r"""A printed decimal string in LaTeX: ``"1.5e-30"`` as ``1.5 \times 10^{-30}``.

    >>> latex_decimal("-2.0e+5"), latex_decimal("0.25")
    ('-2.0 \\times 10^{5}', '0.25')
    """
    if "e" not in s:
        return s
    mant, exp = s.split("e")
    return f"{mant} \\times 10^{{{int(exp)}}}"


def latex_printed(v: Any) -> str:
    r"""The printed value of :func:`enclosing` (a string, or ``{"re", "im"}``) in LaTeX."""
    if isinstance(v, dict):
        im = v["im"]
        sign = "-" if im.startswith("-") else "+"
        return f"{latex_decimal(v['re'])} {sign} {latex_decimal(im.lstrip('-'))}\\,i"
    return latex_decimal(v)


def latex_number(x: Any, n: int) -> str:
    r"""``x`` with ``n`` significant digits in LaTeX: ``1.5 \times 10^{-30}``, not ``1.5e-30``;
    a complex number as ``re + im\,i``.

    >>> latex_number(mpmath.mpc(1, "-2e-40"), 3)
    '1.0 - 2.0 \\times 10^{-40}\\,i'
    """
    x = mpmath.mpmathify(x)
    if isinstance(x, mpmath.mpc):
        re_, im = latex_number(x.real, n), latex_number(abs(x.imag), n)
        return f"{re_} {'-' if x.imag < 0 else '+'} {im}\\,i"
    s = mpmath.nstr(x, n, min_fixed=-4, max_fixed=6)  # the exponent rule of decimal_string
    if "e" not in s:
        return s
    mant, exp = s.split("e")
    return f"{mant} \\times 10^{{{int(exp)}}}"


def _part_string(x: Any, err: Any, dps: int) -> str:
    """One real part with the digits ``err`` supports (``"0"`` when ``|x| <= err``)."""
    if x == 0 or (err > 0 and abs(x) <= err):
        return "0"
    n = dps if err == 0 else max(1, min(dps, digits_from_error(x, err)))
    # fixed notation only while every integer digit is significant ("1.0201e+5", not "102010.")
    return mpmath.nstr(x, n, strip_zeros=False, min_fixed=-4, max_fixed=min(6, n))


def shown_error(x: Any, err: Any) -> Any:
    """The error that goes with :func:`~riemann_tre.core.result.supported_string`: ``err`` plus the
    size of every part
    printed as ``0`` (``|x| <= err``), so that the printed ball contains the true value."""
    x, err = mpmath.mpmathify(x), abs(mpmath.mpmathify(err))
    parts = (x.real, x.imag) if isinstance(x, mpmath.mpc) else (x,)
    return err + sum((abs(q) for q in parts if q != 0 and abs(q) <= err), mpmath.mpf(0))


def supported_string(x: Any, err: Any, dps: int) -> str:
    """``x`` with the significant digits the absolute error ``err`` supports, at most ``dps``
    (exponent rule of :func:`~riemann_tre.core.precision.decimal_string`); complex as
    ``(re + imj)``. A part no larger than ``err`` prints as ``0``; the error to show with it
    is then :func:`shown_error`.

    >>> supported_string(mpmath.mpf("0.123456789"), mpmath.mpf("1e-5"), 30)
    '0.1235'
    >>> supported_string(mpmath.mpf("3e-40"), mpmath.mpf("1e-35"), 30)
    '0'
    """
    x, err = mpmath.mpmathify(x), abs(mpmath.mpmathify(err))
    if isinstance(x, mpmath.mpc):
        re_, im = _part_string(x.real, err, dps), _part_string(abs(x.imag), err, dps)
        return f"({re_} {'-' if x.imag < 0 and im != '0' else '+'} {im}j)"
    return _part_string(x, err, dps)


def supported_json(x: Any, err: Any, dps: int) -> Any:
    """:func:`~riemann_tre.core.result.supported_string` for JSON: a complex as ``{"re": ..., "im":
    ...}``."""
    x, err = mpmath.mpmathify(x), abs(mpmath.mpmathify(err))
    if isinstance(x, mpmath.mpc):
        return {"re": _part_string(x.real, err, dps), "im": _part_string(x.imag, err, dps)}
    return _part_string(x, err, dps)


# ----------------------------------------------------------------------------------------
# The decimal contract (issue 20): a printed value with its printed error encloses the truth
# ----------------------------------------------------------------------------------------
def exact_fraction_of(x: Any) -> Fraction:
    """The exact rational value of a finite mpf (a binary number) or of a decimal string."""
    if isinstance(x, str):
        return Fraction(x)
    x = mpmath.mpmathify(x)
    if not mpmath.isfinite(x):
        raise ValueError(f"not a finite number: {x}")
    man, exp = x.man_exp  # the mantissa of mpmath's man_exp is unsigned
    q = Fraction(int(man)) * Fraction(2) ** int(exp)
    return -q if x < 0 else q


def decimal_up(q: Fraction, digits: int = 2) -> str:
    """``q >= 0`` rounded **up** to ``digits`` significant digits (``"0.0"`` for 0), so that
    the printed number is never below ``q``: ``decimal_up(Fraction(1234, 10**6))`` is
    ``"1.3e-3"``."""
    if q < 0:
        raise ValueError("an error bound is not negative")
    if q == 0:
        return "0.0"
    e = len(str(q.numerator)) - len(str(q.denominator))  # 10^e within a factor 10 of q
    while Fraction(10) ** e > q:
        e -= 1
    while Fraction(10) ** (e + 1) <= q:
        e += 1
    scale = Fraction(10) ** (e - digits + 1)
    n = -(-q // scale)  # ceil
    if len(str(n)) > digits:  # 9.99 -> 10.0: one more digit of exponent
        e, scale = e + 1, scale * 10
        n = -(-q // scale)
    t = str(n)
    return f"{t[0]}.{t[1:] or '0'}e{e:+d}" if e != 0 else f"{t[0]}.{t[1:] or '0'}"


def enclosing(x: Any, err: Any, dps: int) -> tuple[Any, str]:
    """The decimal contract: ``x`` printed with the digits ``err`` supports (at most ``dps``;
    :func:`supported_json`: a string, or ``{"re", "im"}`` for a complex) and an error string
    ``e`` such that ``|printed - x| + |err| <= e`` **exactly** (the rounding of the printed
    decimal included, computed in rationals, ``e`` rounded up): whenever the true value lies
    within ``err`` of ``x``, it lies within ``e`` of the printed decimal.

    >>> enclosing(mpmath.mpf("0.123456789"), mpmath.mpf("1e-5"), 30)
    ('0.1235', '5.4e-5')
    >>> enclosing(mpmath.mpf(1) / 3, mpmath.mpf(0), 5)
    ('0.33333', '3.4e-6')
    """
    printed = supported_json(x, err, dps)
    X = mpmath.mpmathify(x)
    parts = ((X.real, printed["re"]), (X.imag, printed["im"])) if isinstance(
        X, mpmath.mpc) else ((X, printed),)
    bound = exact_fraction_of(abs(mpmath.mpmathify(err)))
    for value, text in parts:
        bound += abs(Fraction(text) - exact_fraction_of(value))
    return printed, decimal_up(bound)


def enclosing_string(x: Any, err: Any, dps: int) -> tuple[str, str]:
    """:func:`enclosing` with a complex printed as ``(re + imj)``."""
    printed, e = enclosing(x, err, dps)
    if isinstance(printed, dict):
        im = printed["im"]
        sign = "-" if im.startswith("-") else "+"
        return f"({printed['re']} {sign} {im.lstrip('-')}j)", e
    return printed, e


def enclosing_all(xs: Any, err: Any, dps: int) -> tuple[list[Any], str]:
    """:func:`enclosing` of several values that share one error ``err``: their printed
    decimals and one error string that bounds the distance from each printed decimal to its
    true value (the largest of their :func:`enclosing` errors).

    >>> enclosing_all([mpmath.mpf(1) / 3, mpmath.mpf(2) / 3], mpmath.mpf("1e-6"), 30)
    (['0.33333', '0.66667'], '4.4e-6')
    """
    pairs = [enclosing(x, err, dps) for x in xs]
    return [v for v, _ in pairs], max_error(*(e for _, e in pairs))


def max_error(*errors: str) -> str:
    """The largest of printed error strings (compared exactly), as printed."""
    return max(errors, key=Fraction)


def fraction_enclosing(q: Any, dps: int) -> tuple[str, str]:
    """An exact rational ``q`` with ``dps`` significant digits (the exponent rule of
    :func:`~riemann_tre.core.precision.decimal_string`) and the error string, rounded up,
    that bounds its distance from ``q`` exactly (``"0.0"`` when the decimal is ``q``).

    >>> fraction_enclosing(Fraction(1, 3), 5), fraction_enclosing(Fraction(1254, 100), 5)
    (('0.33333', '3.4e-6'), ('12.540', '0.0'))
    """
    q = Fraction(q)
    with working_dps(dps, guard=20):  # the one precision context (lock included)
        text = decimal_string(mpmath.mpf(q.numerator) / q.denominator, dps)
    return text, decimal_up(abs(Fraction(text) - q))


def with_relative(err: Any, x: Any, digits: int) -> Any:
    """``|err|`` plus ``|x| 10^-digits``: the error of a value computed with ``digits``
    correct significant digits on top of a known error (the rounding of a working precision,
    or a value given without an error)."""
    x = mpmath.mpmathify(x)
    return abs(mpmath.mpmathify(err)) + abs(x) * mpmath.mpf(10) ** -digits


def json_number(x: Any, dps: int) -> Any:
    """A real as a decimal string, a complex as ``{"re": ..., "im": ...}``."""
    x = mpmath.mpmathify(x)
    if isinstance(x, mpmath.mpc):
        return {"re": decimal_string(x.real, dps), "im": decimal_string(x.imag, dps)}
    return decimal_string(x, dps)

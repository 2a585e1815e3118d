"""Small HTML tables for Jupyter, shared by every layer that shows a named result.

A named result of the library (:class:`~riemann_tre.integrals.monodromy.ULoop`,
:class:`~riemann_tre.integrals.residues.ResidueSum`, ...) and the front-door objects of
:mod:`riemann_tre.api` show themselves in a notebook through ``_repr_html_``: a two-column
table of labels and numbers built by :func:`html_table`. Numbers are formatted by
:func:`number` (short exact rationals as they are, long ones by :func:`short_text`, mpmath
numbers with :data:`SHOWN_DIGITS` significant digits); the objects themselves keep every digit.

:func:`exact_text` is the library's one text of an exact rational (a terminating decimal, else
``p/q``): the sweeps store it (``riemann_tre.sweep.exact``), the bodies pass it on
(``riemann_tre.mechanics.body``) and the tables show it when it is short.

Examples
--------
>>> print(html_table([("a", "12.54"), ("c", Fraction(-1, 1000))], caption="Surface"))
<table><caption>Surface</caption><tr><th style="text-align:left">a</th>...<code>-0.001</code>...
>>> number(Fraction(1, 60)), number(Fraction(-209)), number(Fraction(1, 8))
('1/60', '-209', '0.125')
>>> number(Fraction(12.54))  # the double nearest 12.54, exactly 12.5399999999999991473...
'12.54'
"""

from __future__ import annotations

import html
from collections.abc import Iterable
from fractions import Fraction
from typing import Any

import mpmath

from riemann_tre.core.result import Result, enclosing_string

__all__ = ["SHOWN_DIGITS", "exact_text", "html_table", "number", "result_rows", "short_text",
           "with_error"]

#: Significant digits shown in the HTML tables (the objects keep every digit).
SHOWN_DIGITS = 15


def number(x: Any, digits: int = SHOWN_DIGITS) -> str:
    """A number as a short string: an exact rational by :func:`short_text` (its exact text
    when that has at most ``digits`` significant digits, else the shortest correctly rounded
    decimal that round-trips to its double), mpmath numbers with ``digits`` significant
    digits, a float as Python prints it, a :class:`~riemann_tre.core.result.Result` as
    ``value +/- error``, ``None`` as ``-``.

    Examples
    --------
    >>> number(mpmath.mpf(2) / 3, 6), number(None), number(Fraction(5, 9))
    ('0.666667', '-', '5/9')
    """
    if isinstance(x, Result):
        return with_error(x.value, x.error, min(digits, x.dps))
    if x is None:
        return "-"
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, Fraction):
        return short_text(x, digits)
    if isinstance(x, int | str):
        return str(x)
    if isinstance(x, float):
        return repr(x)
    return str(mpmath.nstr(x, digits))


def with_error(x: Any, err: Any, digits: int = SHOWN_DIGITS) -> str:
    """``value ± error`` under the decimal contract
    (:func:`~riemann_tre.core.result.enclosing_string`): the digits the error supports (at
    most ``digits``) and an error that bounds the distance from the shown decimal to the true
    value, the rounding of the decimal included.

    >>> with_error(mpmath.mpf(2) / 3, mpmath.mpf("1e-10"), 15)
    '0.666666667 ± 4.4e-10'
    """
    v, e = enclosing_string(x, err, digits)
    return f"{v} \u00b1 {e}"


def exact_text(q: Fraction) -> str:
    """The exact text of a rational: its decimal when it has a finite one, else ``"p/q"``.

    The decimal is in fixed notation when the exponent ``e`` of its leading digit has
    ``-7 <= e < 21`` (``"0.06"``, ``"-0.0000001"``, ``"12.5"``), else
    as ``d.ddd`` times a power of ten without a ``+`` (``"1e-9"``, ``"1.25e21"``), without
    trailing zeros. ``Fraction(exact_text(q)) == q`` for every rational ``q``.

    This is the one place a rational becomes text: sweeps store it as the exact coordinate of a
    grid point (:func:`riemann_tre.sweep.exact.exact_text`), a body passes its ``a``, ``b`` and
    ``c`` on with it, and :func:`short_text` shows it when it is short.

    Examples
    --------
    >>> exact_text(Fraction(3, 50)), exact_text(Fraction(-1, 10**9)), exact_text(Fraction(1, 3))
    ('0.06', '-1e-9', '1/3')
    >>> exact_text(Fraction(-209)), exact_text(Fraction(125, 10**30)), exact_text(Fraction(0))
    ('-209', '1.25e-28', '0')
    """
    num, den = q.numerator, q.denominator
    d, twos, fives = den, 0, 0
    while d % 2 == 0:
        d, twos = d // 2, twos + 1
    while d % 5 == 0:
        d, fives = d // 5, fives + 1
    if d != 1:
        return f"{num}/{den}"
    k = max(twos, fives)  # q = m * 10^-k exactly
    m = abs(num) * 10**k // den
    if m == 0:
        return "0"
    while m % 10 == 0:
        m //= 10
        k -= 1
    s = str(m)
    n = len(s)
    e = n - 1 - k  # the exponent of the leading digit
    sign = "-" if num < 0 else ""
    if -7 <= e < 21:  # fixed notation
        if k <= 0:
            body = s + "0" * (-k)
        elif k >= n:
            body = "0." + "0" * (k - n) + s
        else:
            body = s[:n - k] + "." + s[n - k:]
    else:
        body = s[0] + ("." + s[1:] if n > 1 else "") + f"e{e}"
    return sign + body


def _rounded(q: Fraction, places: int) -> Fraction:
    """``q`` rounded to ``places`` significant decimal digits (half to even), exactly."""
    a = abs(q)
    e = len(str(a.numerator)) - len(str(a.denominator))  # then 10^e <= |q| < 10^(e+1):
    if Fraction(10) ** e > a:
        e -= 1
    scale = Fraction(10) ** (places - 1 - e)
    return Fraction(round(q * scale)) / scale


def short_text(q: Fraction, digits: int = SHOWN_DIGITS) -> str:
    """A rational for display: :func:`exact_text` when it is short, else the shortest correctly
    rounded decimal that round-trips to the double nearest ``q``.

    Short means a decimal of at most ``digits`` significant digits, or ``p/q`` with numerator
    and denominator of at most ``digits`` digits each (``1/60``). Otherwise (the exact rational
    of a float such as ``Fraction(0.06)``, or a 70-digit fraction computed from floats) the text
    is ``q`` rounded to the fewest significant digits (up to 40) whose decimal is read back by
    ``float()`` as the same double as ``q``: every digit shown is correct (it is ``q``
    correctly rounded) and ``float(text) == float(q)``. Outside the range of doubles ``q`` is
    rounded to ``digits`` significant digits. Only the text is short; the exact value stays in
    the object that shows it.

    Examples
    --------
    >>> short_text(Fraction(0.06)), short_text(Fraction(1, 60)), short_text(Fraction(1, 2**60))
    ('0.06', '1/60', '8.673617379884035e-19')
    >>> short_text(Fraction(-27224108463002140411662671001694203131590789,
    ...                     8503993298023658939989581792471565011910765051904))
    '-0.000003201332304592604'
    """
    text = exact_text(q)
    sig = text.lstrip("-").partition("e")[0].replace(".", "").strip("0")
    if "/" in text:
        if all(len(part.lstrip("-")) <= digits for part in text.split("/")):
            return text
    elif len(sig) <= digits:
        return text
    try:
        target: float | None = float(q)
    except OverflowError:
        target = None
    if target is None or target in (float("inf"), float("-inf")) or target == 0.0:
        return exact_text(_rounded(q, digits))
    for places in range(1, 41):
        r = _rounded(q, places)
        try:
            if float(r) == target:
                return exact_text(r)
        except OverflowError:  # rounded up past the largest double
            continue
    return exact_text(_rounded(q, 40))


def html_table(rows: Iterable[tuple[str, Any]], caption: str | None = None) -> str:
    """An HTML table of ``(label, value)`` rows; values that are not strings are formatted by
    :func:`number`; everything is escaped."""
    head = f"<caption>{html.escape(caption)}</caption>" if caption else ""
    body = "".join(
        f'<tr><th style="text-align:left">{html.escape(str(k))}</th>'
        f"<td><code>{html.escape(v if isinstance(v, str) else number(v))}</code></td></tr>"
        for k, v in rows
    )
    return f"<table>{head}{body}</table>"


def result_rows(label: str, r: Result) -> list[tuple[str, Any]]:
    """Table rows for one :class:`~riemann_tre.core.result.Result` under the decimal contract
    (:func:`~riemann_tre.core.result.enclosing_string`): the value with the digits its error
    supports (at most its ``dps``) and an error that bounds the distance from that decimal to
    the true value, its rounding included, with the kind of error and the method.

    The value used to be printed with all ``dps`` digits beside the ball's radius (issue 20):
    ``F(1/2)`` of the racket at 20 digits showed ``1.9520448444610298782`` with an error of
    ``2.72e-30``, 7.9e-21 from the true value.

    >>> from riemann_tre.core.precision import working_dps
    >>> with working_dps(20):
    ...     r = Result(mpmath.mpf(2) / 3, mpmath.mpf("1e-25"), 20, "example", True)
    >>> result_rows("x", r)
    [('x', '0.66666666666666666667'), ('x error', '3.4e-21 (rigorous bound, example)')]
    """
    kind = "rigorous bound" if r.rigorous else "estimate"
    v, e = enclosing_string(r.value, r.error, r.dps)
    return [(label, v), (f"{label} error", f"{e} ({kind}, {r.method})")]

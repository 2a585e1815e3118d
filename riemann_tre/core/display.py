"""Small HTML tables for Jupyter, shared by every layer that shows a named result.

A named result of the library (:class:`~riemann_tre.integrals.monodromy.ULoop`,
:class:`~riemann_tre.integrals.residues.ResidueSum`, ...) and the front-door objects of
:mod:`riemann_tre.api` show themselves in a notebook through ``_repr_html_``: a two-column
table of labels and numbers built by :func:`html_table`. Numbers are formatted by
:func:`number` (exact rationals as terminating decimals or ``p/q``, mpmath numbers with
:data:`SHOWN_DIGITS` significant digits); the objects themselves keep every digit.

Examples
--------
>>> print(html_table([("a", "12.54"), ("c", Fraction(-1, 1000))], caption="Surface"))
<table><caption>Surface</caption><tr><th style="text-align:left">a</th>...<code>-0.001</code>...
>>> number(Fraction(1, 60)), number(Fraction(-209)), number(Fraction(1, 8))
('1/60', '-209', '0.125')
"""

from __future__ import annotations

import html
from collections.abc import Iterable
from fractions import Fraction
from typing import Any

import mpmath

from riemann_tre.core.result import Result, enclosing_string

__all__ = ["SHOWN_DIGITS", "html_table", "number", "result_rows", "with_error"]

#: Significant digits shown in the HTML tables (the objects keep every digit).
SHOWN_DIGITS = 15


def number(x: Any, digits: int = SHOWN_DIGITS) -> str:
    """A number as a short string: exact rationals as decimals when they terminate (else
    ``p/q``), mpmath numbers with ``digits`` significant digits, a
    :class:`~riemann_tre.core.result.Result` as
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
        return _fraction(x)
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


def _fraction(q: Fraction) -> str:
    if q.denominator == 1:
        return str(q.numerator)
    d, twos, fives = q.denominator, 0, 0
    while d % 2 == 0:
        d, twos = d // 2, twos + 1
    while d % 5 == 0:
        d, fives = d // 5, fives + 1
    if d != 1 or max(twos, fives) > 30:
        return f"{q.numerator}/{q.denominator}"
    n = max(twos, fives)
    scaled = q * 10**n
    sign = "-" if scaled < 0 else ""
    digits = str(abs(scaled.numerator)).rjust(n + 1, "0")
    return f"{sign}{digits[:-n]}.{digits[-n:]}".rstrip("0").rstrip(".")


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
    """Table rows for one :class:`~riemann_tre.core.result.Result`: the value at its ``dps``
    digits, and its error
    (bound or estimate) with the method."""
    kind = "rigorous bound" if r.rigorous else "estimate"
    return [(label, mpmath.nstr(r.value, r.dps)),
            (f"{label} error", f"{mpmath.nstr(r.error, 3)} ({kind}, {r.method})")]

"""The exact coordinates of grid points as text, and back (no numpy: the CLI's parser and the
quantities import it).

A point's text is its decimal when it has a finite one (``"0.06"``, ``"-1e-9"``), else
``"p/q"`` (a linear axis's rational such as 1/3); :func:`number` turns it into what the
library's API takes exactly.
"""

from __future__ import annotations

from fractions import Fraction

__all__ = ["exact_text", "fraction", "number"]


def exact_text(q: Fraction) -> str:
    """The exact text of a rational: its decimal when it has a finite one (``"0.06"``,
    ``"1e-9"``, ``"12.5"``), else ``"p/q"``.

    >>> exact_text(Fraction(3, 50)), exact_text(Fraction(-1, 10**9)), exact_text(Fraction(1, 3))
    ('0.06', '-1e-9', '1/3')
    """
    num, den = q.numerator, q.denominator
    i = j = 0
    d = den
    while d % 2 == 0:
        d //= 2
        i += 1
    while d % 5 == 0:
        d //= 5
        j += 1
    if d != 1:
        return f"{num}/{den}"
    k = max(i, j)  # q = m * 10^-k exactly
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
    if -7 <= e < 21:  # fixed notation, as Python prints floats
        if k <= 0:
            body = s + "0" * (-k)
        elif k >= n:
            body = "0." + "0" * (k - n) + s
        else:
            body = s[:n - k] + "." + s[n - k:]
    else:
        body = s[0] + ("." + s[1:] if n > 1 else "") + f"e{e}"
    return sign + body


def number(text: str) -> str | Fraction:
    """The library's exact input for a point's text: a decimal string as it is, ``"p/q"`` as a
    ``Fraction`` (the API takes both exactly)."""
    return Fraction(text) if "/" in text else text


def fraction(text: str) -> Fraction:
    """The exact rational of a point's text."""
    return Fraction(text)

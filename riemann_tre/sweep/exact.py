"""The exact coordinates of grid points as text, and back (no numpy: the CLI's parser and the
quantities import it).

A point's text is its decimal when it has a finite one (``"0.06"``, ``"-1e-9"``), else
``"p/q"`` (a linear axis's rational such as 1/3); :func:`number` turns it into what the
library's API takes exactly.
"""

from __future__ import annotations

from fractions import Fraction

from riemann_tre.core.display import exact_text as _exact_text

__all__ = ["exact_text", "fraction", "number"]


def exact_text(q: Fraction) -> str:
    """The exact text of a rational: its decimal when it has a finite one (``"0.06"``,
    ``"1e-9"``, ``"12.5"``), else ``"p/q"`` (:func:`riemann_tre.core.display.exact_text`, the
    library's one text of a rational).

    >>> exact_text(Fraction(3, 50)), exact_text(Fraction(-1, 10**9)), exact_text(Fraction(1, 3))
    ('0.06', '-1e-9', '1/3')
    """
    return _exact_text(q)


def number(text: str) -> str | Fraction:
    """The library's exact input for a point's text: a decimal string as it is, ``"p/q"`` as a
    ``Fraction`` (the API takes both exactly)."""
    return Fraction(text) if "/" in text else text


def fraction(text: str) -> Fraction:
    """The exact rational of a point's text."""
    return Fraction(text)

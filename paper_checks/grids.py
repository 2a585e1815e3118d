r"""The documented parameter grids on which quantified statements are checked.

Theorem 1 and Proposition 1 say "for all c such that :math:`|c| < b e^{-2\pi\sqrt{ab} - m}`, for ab
large enough". They are checked on

* ``B_VALUES`` x ``AB_LADDER`` bodies (a = ab / b), and for each body
* c in ``{0, ±c_h/10, ±c_h 1e-6}`` with ``c_h = b exp(-2 pi sqrt(ab) - m)`` (inside the
  hypothesis), plus ``±10 c_h`` (outside it, to see what the hypothesis buys).

"ab large enough" is turned into a number: the smallest ab on the ladder from which the
statement holds at every larger ladder point.
"""

from __future__ import annotations

from collections.abc import Iterator
from fractions import Fraction
from functools import cache
from typing import Any

import mpmath

from riemann_tre import Parameters
from riemann_tre.core.errors import NoSolutionError
from riemann_tre.core.precision import working_dps
from riemann_tre.effects.tre import M, TwistSolution, twist_defect

B_VALUES = ("0.06", "0.5", "0.9")
AB_LADDER = ("0.1", "0.3", "0.75", "2", "5", "10", "30", "100", "300", "1000")
C_FACTORS = ("0", "0.1", "-0.1", "1e-6", "-1e-6")
OUTSIDE_FACTORS = ("10", "-10")


def c_hypothesis(a: str, b: str, dps: int = 30) -> mpmath.mpf:
    """:math:`c_h = b\\exp(-2\\pi\\sqrt{ab} - m)`, the bound of Theorem 1's hypothesis."""
    with working_dps(dps):
        aa, bb = (mpmath.mpf(q.numerator) / q.denominator for q in (Fraction(a), Fraction(b)))
        m = M("0.5", dps=mpmath.mp.dps).value
        return bb * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(aa * bb) - m)


def bodies() -> Iterator[tuple[str, str, str]]:
    """``(b, ab, a)`` over the grid, with ``a = ab / b`` exactly (``"p/q"`` or an integer), so
    that the body's ab is the ladder's value exactly."""
    for b in B_VALUES:
        for ab in AB_LADDER:
            yield b, ab, str(Fraction(ab) / Fraction(b))


def c_string(a: str, b: str, factor: str) -> str:
    if factor == "0":
        return "0"
    with working_dps(40):
        # the grid point is this 25-digit decimal exactly (c near factor * c_h)
        return mpmath.nstr(mpmath.mpf(factor) * c_hypothesis(a, b), 25)


@cache
def solve(a: str, b: str, c: str, dps: int) -> TwistSolution | None:
    """Cached symmetric twist solution (``None`` when none exists)."""
    try:
        return twist_defect(Parameters(a, b, c), dps=dps)
    except NoSolutionError:
        return None


def threshold(rows: list[tuple[Any, bool]]) -> Any:
    """Smallest key from which every later row holds (rows sorted by key); None if never."""
    best = None
    for key, ok in reversed(rows):
        if not ok:
            break
        best = key
    return best

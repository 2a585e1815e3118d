"""Small helpers shared by the claim modules."""

from __future__ import annotations

from typing import Any

import mpmath

from .symbolic import brief

__all__ = ["agree_digits", "brief", "s"]


def s(x: Any, n: int = 10) -> str:
    """A number as a short decimal string."""
    return mpmath.nstr(mpmath.mpmathify(x), n)


def agree_digits(x: Any, y: Any) -> int:
    """Number of significant digits on which ``x`` and ``y`` agree."""
    with mpmath.workdps(1100):
        x, y = mpmath.mpmathify(x), mpmath.mpmathify(y)
        if x == y:
            return 1000
        return max(0, int(mpmath.floor(-mpmath.log10(abs(x - y) / abs(y)))))

"""Comparisons done at high precision (values carry more digits than mpmath's default 15)."""

from __future__ import annotations

from typing import Any

import mpmath


def rel_diff(x: Any, y: Any, dps: int = 1100) -> Any:
    """|x - y| / max(|y|, tiny), computed at ``dps`` digits so that nothing rounds on the way."""
    with mpmath.workdps(dps):
        x, y = mpmath.mpmathify(x), mpmath.mpmathify(y)
        return abs(x - y) / max(abs(y), mpmath.mpf(10) ** (-dps))


def agree(x: Any, y: Any, digits: int) -> bool:
    """Whether x and y agree to ``digits`` significant digits."""
    return bool(rel_diff(x, y) < mpmath.mpf(10) ** (-digits))

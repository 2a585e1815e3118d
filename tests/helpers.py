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


def same_store(d1: Any, d2: Any) -> None:
    """Two sweep stores (xarray Datasets) hold the same points, column for column, bit for bit:
    texts, statuses, labels, messages, the float columns and every axis's exact text."""
    import numpy as np

    for v in ("text", "status", "label", "message"):
        assert (d1[v].values == d2[v].values).all(), v
    for v in ("value", "value_error", "error"):
        np.testing.assert_array_equal(d1[v].values, d2[v].values)
    for name in d1.dims:
        assert (d1[f"{name}_exact"].values == d2[f"{name}_exact"].values).all()

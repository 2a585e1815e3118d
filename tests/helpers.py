"""Comparisons done at high precision (values carry more digits than mpmath's default 15), and
the sign test of the sympy lemma proofs."""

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


def sympy_sign(expr: Any) -> int:
    """+1 or -1 when sympy proves the sign of ``expr`` (its numerator and denominator expanded,
    so that a sum of positive terms is seen as positive), 0 when it cannot: the lemma tests
    (``test_lemma_*.py``) substitute positive symbols for the domain and require +1 or -1."""
    import sympy as sp

    num, den = sp.fraction(sp.together(sp.simplify(expr)))
    num, den = sp.expand(num), sp.expand(den)
    if num.is_positive and den.is_positive or num.is_negative and den.is_negative:
        return 1
    if num.is_negative and den.is_positive or num.is_positive and den.is_negative:
        return -1
    return 0

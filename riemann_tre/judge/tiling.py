"""Exact tiling of a chart by leaves: the covering half of a proof, in rationals only.

Leaves are closed boxes inside the chart; if no two have a common interior point and their
volumes (in the chart's non-degenerate coordinates) add up to the chart's volume, their union
is the whole closed chart (a finite union of closed boxes is closed, and its complement in the
chart would be a non-empty open set of positive volume).
"""

from __future__ import annotations

from fractions import Fraction

from riemann_tre.judge.spec import Box

__all__ = ["inside", "tiling_gap"]


def inside(box: Box, dom: Box) -> bool:
    """``box`` has exactly the chart's coordinates and lies in it."""
    return set(box) == set(dom) and all(
        dom[k][0] <= box[k][0] <= box[k][1] <= dom[k][1] for k in dom)


def tiling_gap(leaves: list[Box], dom: Box) -> str | None:
    """``None`` when ``leaves`` tile ``dom``; else what is wrong."""
    wide = [k for k, (lo, hi) in dom.items() if hi > lo]
    for lf in leaves:
        if not inside(lf, dom):
            return f"a leaf lies outside its chart: {dict(lf)}"
        if any(lf[k][1] <= lf[k][0] for k in wide):
            return f"a leaf is flat in a coordinate of the chart: {dict(lf)}"
        if any(lf[k][0] != lf[k][1] for k in dom if k not in wide):
            return f"a leaf is wider than its chart: {dict(lf)}"

    def volume(b: Box) -> Fraction:
        v = Fraction(1)
        for k in wide:
            v *= b[k][1] - b[k][0]
        return v

    if sum((volume(lf) for lf in leaves), Fraction(0)) != volume(dom):
        return "the leaves' volumes do not add up to the chart's: a gap or an overlap"
    if wide:  # sweep along the first wide coordinate; compare only leaves that meet in it
        k0 = wide[0]
        order = sorted(leaves, key=lambda lf: lf[k0][0])
        for i, p in enumerate(order):
            for q in order[i + 1:]:
                if q[k0][0] >= p[k0][1]:
                    break
                if all(p[k][0] < q[k][1] and q[k][0] < p[k][1] for k in wide):
                    return f"two leaves overlap: {dict(p)} and {dict(q)}"
    elif len(leaves) != 1:
        return f"a point chart needs exactly one leaf, got {len(leaves)}"
    return None

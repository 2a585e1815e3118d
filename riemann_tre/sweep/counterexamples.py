r"""Where an atlas cell's counterexample is looked for, and what makes it one of the cell.

A ``fails`` verdict of :mod:`riemann_tre.sweep.verdicts` needs a certified point that is a body
of the cell (:func:`~riemann_tre.sweep.verdicts.in_cell`) and a motion of that body
(:func:`is_motion`: :math:`-b < c < a`, Eq. 1). The search of
:func:`riemann_tre.certify.bnb.prove` may end at a point of the cell's box outside the cell, or
at :math:`c \ge a`, and may miss a false region too thin for its midpoints; the functions here
try exact points instead: :func:`probe_points` (a statement's listed chart points) and
:func:`probe_corners` (a chart coordinate :math:`hi/2^k` at the cell's corners) before or after
the search, :func:`into_cell` and :func:`into_motion` after it. Each takes the first point where
the claim's ball of q is certainly positive (``_first_failing``); the checker judges the
resulting certificate as any other.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping
from fractions import Fraction
from typing import Any

from riemann_tre.sweep.verdicts import U0, Cell, Statement, _quarters, in_cell

__all__ = ["c_of_point", "into_cell", "into_motion", "is_motion", "probe_corners",
           "probe_points"]

Point = dict[str, tuple[Fraction, Fraction]]


def _body(x: Fraction, y: Fraction) -> tuple[Fraction, Fraction]:
    """The body :math:`(a, b)` at the normalised point :math:`(x, y)`: :math:`a = x/(1 - x)`,
    :math:`b = y/(a + 2)` (the inverse of :func:`~riemann_tre.sweep.verdicts.to_xy`)."""
    a = x / (1 - x)
    return a, y / (a + 2)


def _first_failing(ineq: Any, points: Iterable[tuple[str, Point]]) -> tuple[Any, int]:
    """The first ``(chart, point)`` where ``ineq``'s ball of q is certainly positive, as a
    counterexample :class:`~riemann_tre.certify.bnb.Leaf` (``None``: none), and the number of
    points evaluated."""
    from riemann_tre.certify.bnb import Leaf
    from riemann_tre.core.precision import working_dps

    n = 0
    for chart, pt in points:
        with working_dps(ineq.dps):
            val = ineq.at_point(chart, pt)
        n += 1
        if val > 0:
            return Leaf(chart, pt, val, "counterexample"), n
    return None, n


def _fails(ineq: Any, points: Iterable[tuple[str, Point]]) -> Any:
    """A ``fails`` :class:`~riemann_tre.certify.bnb.Proof` holding only the first failing
    point (``_first_failing``), or ``None``."""
    from riemann_tre.certify.bnb import Proof

    t0 = time.perf_counter()
    leaf, n = _first_failing(ineq, points)
    return None if leaf is None else Proof(ineq, "fails", [], leaf, time.perf_counter() - t0,
                                           n, 0)


def probe_points(st: Statement, box: Mapping[str, tuple[Fraction, Fraction]], cell: Cell
                 ) -> Any:
    """A ``fails`` proof from the statement's
    :attr:`~riemann_tre.sweep.verdicts.Statement.probes`: the first chart point,
    at the body of the cell's corner ``(x0, y1)`` (its smallest a, largest b/a) or at its
    centre, where the claim's ``at_point`` ball of q is certainly positive (``None``: none).
    The certificate then holds only that counterexample, which the checker judges alone."""
    if not st.probes:
        return None
    from riemann_tre.certify.registry import build

    def points() -> Iterable[tuple[str, Point]]:
        for x, y in ((cell.x0, cell.y1), ((cell.x0 + cell.x1) / 2, (cell.y0 + cell.y1) / 2)):
            a, b = _body(x, y)
            for p in st.probes:
                yield str(p["chart"]), {"a": (a, a), "b": (b, b), **{
                    k: (Fraction(v), Fraction(v)) for k, v in p.items() if k != "chart"}}

    return _fails(build(st.claim, {**box, **st.extra}), points())


def probe_corners(ineq: Any, cell: Cell, var: str, corners: int = 4) -> Any:
    r"""A counterexample at a corner of the cell, or ``None``: the first ``corners`` of the
    corner bodies :math:`(x_0, y_1), (x_0, y_0), (x_1, y_1), (x_1, y_0)`, the chart
    coordinate ``var`` at :math:`hi/2^k`, :math:`k = 1..60` (the other coordinates at their
    lower ends), the first point where the claim's ball of q is certainly positive, as a
    ``fails`` :class:`~riemann_tre.certify.bnb.Proof` (judged by the checker as any other).
    For ``dzh_h_bound`` the corner :math:`(x_0, y_1)`, i.e. :math:`(a_{lo}, b_{hi})`, has the
    smallest :math:`g` of the cell at every x (:func:`riemann_tre.certify.boxes.dzh_h`) and
    :math:`|h(c)|` is largest as :math:`c \to 0`: where the bound fails in a cell it fails
    there first, while the midpoints of the search's boxes reach small c only after many
    bisections."""
    def points() -> Iterable[tuple[str, Point]]:
        for ch in ineq.charts:
            if var not in ch.domain or not {"a", "b"} <= set(ch.domain):
                continue
            hi = ch.domain[var][1]
            for x, y in ((cell.x0, cell.y1), (cell.x0, cell.y0), (cell.x1, cell.y1),
                         (cell.x1, cell.y0))[:corners]:
                a, b = _body(x, y)
                for k in range(1, 61):
                    v = hi / 2**k
                    yield ch.name, {**{d: (lo, lo) for d, (lo, _) in ch.domain.items()},
                                    "a": (a, a), "b": (b, b), var: (v, v)}

    return _fails(ineq, points())


def into_cell(proof: Any, cell: Cell) -> None:
    """A counterexample of the box that is no body of the cell is moved, if it can be, to a
    body of the cell: the centre of the cell or of one of its quarters, with the other chart
    coordinates kept, where the claim's ball of q is certainly positive."""
    cex = proof.counterexample
    if in_cell(cell, cex.box["a"][0], cex.box["b"][0]):
        return
    points = []
    for c in [cell, *_quarters(cell)]:
        a, b = _body((c.x0 + c.x1) / 2, (c.y0 + c.y1) / 2)
        points.append((cex.chart, {**cex.box, "a": (a, a), "b": (b, b)}))
    leaf, _ = _first_failing(proof.inequality, points)
    if leaf is not None:
        proof.counterexample = leaf


def _first(v: Any) -> Fraction:
    """A point coordinate as stored (an exact pair ``(v, v)``, or its text) as a Fraction."""
    return Fraction(v[0] if isinstance(v, (list, tuple)) else v)


def c_of_point(pt: Mapping[str, Any]) -> Fraction | None:
    r"""The exact c of a claim's point whose chart gives it: ``c`` itself, or ``beta`` =
    :math:`p = c/b > 0` (the Monster-flip charts); ``None`` for the other charts (Theorem 1's
    :math:`s = c/c_T`, whose :math:`|c| \le c_T` is checked by :func:`is_motion`)."""
    if "c" in pt:
        return _first(pt["c"])
    if "beta" in pt:
        return _first(pt["b"]) * _first(pt["beta"])
    return None


def is_motion(pt: Mapping[str, Any]) -> bool:
    r"""Whether a counterexample point is a motion of its body: :math:`-b < c < a` (Eq. 1;
    :math:`c = a` and :math:`c = -b` are the rotations about the stable axes, :math:`c > a` is
    no state at all). For Theorem 1's charts (:math:`c = s\,c_T`, :math:`c_T = b\,e^{-2\pi
    \sqrt{ab} - M(1/2)} < b`) only :math:`s\,c_T < a` needs a check, in Arb."""
    a, b = _first(pt["a"]), _first(pt["b"])
    c = c_of_point(pt)
    if c is not None:
        return -b < c < a
    if "s" not in pt or _first(pt["s"]) <= 0:
        return True  # c = s c_T in [-c_T, 0], and c_T < b
    import flint

    from riemann_tre.certify.boxes import M, exact
    from riemann_tre.core.precision import working_dps

    with working_dps(30):
        A, B = exact(a), exact(b)
        cT = B * (-2 * flint.arb.pi() * (A * B).sqrt() - M(exact(U0))).exp()
        return bool(exact(_first(pt["s"])) * cT < A)


def into_motion(proof: Any) -> None:
    r"""A counterexample with :math:`c \ge a` (no motion of its body, :func:`is_motion`) is
    moved, if it can be, to :math:`c = c_{max}/2^k`, :math:`k = 1, \dots, 60`, with
    :math:`c_{max} = a` (the chart coordinate ``c``, or ``beta`` = c/b up to a/b), the body and
    the other coordinates kept, in the first chart that holds that point: the first where the
    claim's ball of q is certainly positive. (Where the statement fails near c -> 0, as the
    Dzhanibekov h does, this finds it; where it fails only at c >= a it does not, and the cell
    stays undecided.)"""
    pt = proof.counterexample.box
    var = "c" if "c" in pt else "beta" if "beta" in pt else None
    if is_motion(pt) or var is None:
        return
    a, b = pt["a"][0], pt["b"][0]
    top = a if var == "c" else a / b
    charts = [ch for ch in proof.inequality.charts if var in ch.domain
              and {"a", "b"} <= set(ch.domain)]

    def points() -> Iterable[tuple[str, Point]]:
        for k in range(1, 61):
            v = top / 2**k
            for ch in charts:
                lo, hi = ch.domain[var]
                if lo <= v <= hi:
                    yield ch.name, {**pt, var: (v, v)}

    leaf, _ = _first_failing(proof.inequality, points())
    if leaf is not None:
        proof.counterexample = leaf

r"""Cycles on the surface: chains of lifted paths, the cycles of Fig. 3, and intersections.

A :class:`Chain` is a list of (path, starting sheet) pieces; it is a *cycle* when it closes on
the surface (same point, same sheet). The cycles of the paper (Fig. 3):

* :func:`delta` -- the circle :math:`|x| = u` through :math:`x = u`, counter-clockwise on the
  upper sheet, around :math:`\beta` and 0 (for :math:`|\beta| < u < \min(1, |\alpha|)`). With the
  cuts of :mod:`riemann_tre.geometry.curve` it never leaves the upper sheet.
* :func:`delta_tilde` -- the same circle for :math:`u < |\beta|` (``c > 0``), around 0 only: one
  turn ends on the lower sheet, so the cycle winds twice.
* :func:`gamma` -- the path from ``u`` to the branch point 1 on the upper sheet (not closed).
* :func:`sigma` -- the real cycle over :math:`[\max(0,\beta), 1]`: along the segment on the upper
  sheet and back on the lower; its period is :math:`2 F(\max(0, \beta))`.

``(delta, sigma)`` is a basis of the first homology of the genus-1 curve; the intersection number
is computed from the geometry by :func:`intersection_number`: signed transversal crossings of
the two chains on the same sheet, the sign being that of :math:`\operatorname{Im}(\bar t_1 t_2)`
for the tangents (the complex orientation of each sheet).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mpmath

from riemann_tre.core.errors import DomainError
from riemann_tre.core.numbers import exact_fraction
from riemann_tre.core.precision import same_point_tolerance
from riemann_tre.geometry.curve import LOWER, UPPER
from riemann_tre.geometry.params import Parameters
from riemann_tre.geometry.paths import Arc, Circle, Path, Piece, Segment, as_path
from riemann_tre.geometry.sheets import sheet_pieces


@dataclass(frozen=True)
class Chain:
    """A chain of lifted paths: ``pieces = ((path, sheet), ...)``."""

    pieces: tuple[tuple[Path, int], ...]
    name: str = "chain"
    description: str = ""

    def sheeted(self, p: Parameters, beta: Any = None) -> list[Any]:
        """All parts on one sheet (see :func:`riemann_tre.geometry.sheets.sheet_pieces`)."""
        out = []
        for path, sheet in self.pieces:
            out.extend(sheet_pieces(p, path, sheet, beta))
        return out

    def is_closed(self, p: Parameters, beta: Any = None) -> bool:
        """Whether the chain ends where it starts, on the same sheet."""
        parts = self.sheeted(p, beta)
        first, last = parts[0], parts[-1]
        same_point = abs(first.piece.start_point - last.piece.end_point) < same_point_tolerance()
        branch_end = first.singular_start is not None
        return bool(same_point and (branch_end or first.sheet == last.sheet))


def _radius_check(p: Parameters, u: Any, name: str) -> Any:
    u = mpmath.mpf(u) if not isinstance(u, mpmath.mpf) else u
    lim = min(mpmath.mpf(1), abs(p.alpha))
    if not 0 < u < lim:
        raise DomainError(f"{name}: the radius u = {u} must satisfy 0 < u < min(1, |alpha|)")
    return u


def delta(p: Parameters, u: Any) -> Chain:
    r"""The cycle :math:`\delta`: :math:`|x| = u` counter-clockwise on the upper sheet.

    Raises :class:`~riemann_tre.core.errors.DomainError` unless :math:`|\beta| < u < \min(1,
    |\alpha|)`.
    """
    uu = _radius_check(p, mpmath.mpmathify(u), "delta")
    if not abs(p.beta) < uu:
        raise DomainError(
            f"delta must enclose beta and 0: need |beta| = {mpmath.nstr(abs(p.beta), 8)} < u, "
            f"got u = {u}"
        )
    return Chain(((as_path(Circle(0, u)), UPPER),), "delta",
                 "circle |x| = u around beta and 0, upper sheet, counter-clockwise")


def delta_tilde(p: Parameters, u: Any) -> Chain:
    r"""The cycle :math:`\tilde\delta`: :math:`|x| = u` twice round 0 only (``c > 0``)."""
    uu = _radius_check(p, mpmath.mpmathify(u), "delta-tilde")
    if p.regime != "rotating":
        raise DomainError("delta-tilde is defined for c > 0 (u < |beta| then lies in (0, 1))")
    if not uu < abs(p.beta):
        raise DomainError(
            f"delta-tilde must enclose 0 but not beta: need u < |beta| = "
            f"{mpmath.nstr(abs(p.beta), 8)}, got u = {u}"
        )
    return Chain(((as_path(Circle(0, u, turns=2)), UPPER),), "delta-tilde",
                 "circle |x| = u twice around 0 only, starting on the upper sheet")


def gamma(p: Parameters, u: Any) -> Chain:
    r"""The path :math:`\gamma` from ``u`` to the branch point 1 on the upper sheet."""
    return Chain(((as_path(Segment(u, 1)), UPPER),), "gamma", "segment [u, 1], upper sheet")


def sigma(p: Parameters) -> Chain:
    r"""The real cycle over :math:`[m_2, 1]`, :math:`m_2 = \max(0, \beta)` (not at ``c = 0``)."""
    if p.regime == "separatrix":
        raise DomainError("on the separatrix c = 0 the curve degenerates: no real cycle sigma")
    # beta exact when the inputs are: a rounded beta next to 1 (c -> -b) would move the end
    # by more than the integral's error (issue 11)
    fb, fc = exact_fraction(p.b_in), exact_fraction(p.c_in)
    beta = -fc / fb if fb is not None and fc is not None else p.beta
    m2_exact = 0 if p.regime == "rotating" else beta
    return Chain(
        ((as_path(Segment(m2_exact, 1)), UPPER), (as_path(Segment(1, m2_exact)), LOWER)),
        "sigma",
        "segment [max(0, beta), 1] on the upper sheet and back on the lower",
    )


def homology_basis(p: Parameters, u: Any | None = None) -> tuple[Chain, Chain]:
    r"""``(delta, sigma)``, with ``delta`` of radius ``u`` (default
    :func:`default_delta_radius`)."""
    if u is None:
        u = default_delta_radius(p)
    return delta(p, u), sigma(p)


def default_delta_radius(p: Parameters) -> Any:
    r"""A radius well inside the annulus :math:`|\beta| < |x| < \min(1, |\alpha|)`."""
    top = min(mpmath.mpf(1), abs(p.alpha))
    return mpmath.sqrt(abs(p.beta) * top) if p.beta != 0 else top / 2


# --- intersections ---------------------------------------------------------------------------
def _segment_params(seg: Segment, other: Piece) -> list[tuple[Any, Any]]:
    """Parameter pairs (t_seg, t_other) of transversal crossings of a segment with a piece."""
    z0, z1 = mpmath.mpmathify(seg.point(0)), mpmath.mpmathify(seg.point(1))
    d = z1 - z0
    w = mpmath.conj(d) / abs(d)
    # rotate so the segment is [0, |d|] on the real axis, then reuse real-axis crossings
    shifted = _shift(other, -z0).rotated(w)
    ts = shifted.real_axis_crossings(0, abs(d))
    out = []
    for t in ts:
        x = other.point(t)
        s = mpmath.re((x - z0) * mpmath.conj(d)) / abs(d) ** 2
        out.append((s, t))
    return out


def _shift(piece: Piece, dz: Any) -> Piece:
    if isinstance(piece, Segment):
        return Segment(mpmath.mpmathify(piece.point(0)) + dz, mpmath.mpmathify(piece.point(1)) + dz)
    if isinstance(piece, Arc):
        return Arc(mpmath.mpmathify(piece.center) + dz, piece.radius, piece.start, piece.stop)
    raise TypeError(piece)


_GENERIC_TURN = mpmath.mpf("0.1234567")


def _generic(p: Parameters, chain: Chain) -> Chain:
    """Restart a one-circle cycle at a generic angle, so no crossing sits at its end points."""
    if len(chain.pieces) != 1 or len(chain.pieces[0][0]) != 1:
        return chain
    path, sheet = chain.pieces[0]
    arc = path.pieces[0]
    if not isinstance(arc, Arc):
        return chain
    shift = _GENERIC_TURN
    lead = Arc(arc.center, arc.radius, arc.start, mpmath.mpmathify(arc.start) + shift)
    new_sheet = sheet_pieces(p, lead, sheet)[-1].sheet
    moved = Arc(arc.center, arc.radius, mpmath.mpmathify(arc.start) + shift,
                mpmath.mpmathify(arc.stop) + shift)
    return Chain(((as_path(moved), new_sheet),), chain.name, chain.description)


def intersection_number(p: Parameters, c1: Chain, c2: Chain) -> int:
    r"""The intersection number :math:`\langle c_1, c_2\rangle` from the geometry.

    Counts transversal crossings of the two chains at points where both lie on the same sheet,
    each with the sign of :math:`\operatorname{Im}(\overline{t_1}\, t_2)`. Pieces must be
    segments, or arcs crossing segments (enough for the cycles of this module).
    """
    total = 0
    for s1 in _generic(p, c1).sheeted(p):
        for s2 in _generic(p, c2).sheeted(p):
            if s1.sheet != s2.sheet:
                continue
            pairs: list[tuple[Any, Any]] = []
            if isinstance(s1.piece, Segment):
                pairs = _segment_params(s1.piece, s2.piece)
            elif isinstance(s2.piece, Segment):
                pairs = [(t, s) for s, t in _segment_params(s2.piece, s1.piece)]
            elif (isinstance(s1.piece, Arc) and isinstance(s2.piece, Arc)
                  and mpmath.mpmathify(s1.piece.center) == mpmath.mpmathify(s2.piece.center)
                  and mpmath.mpmathify(s1.piece.radius) == mpmath.mpmathify(s2.piece.radius)):
                continue  # arcs of one circle do not cross transversally
            else:
                raise NotImplementedError("intersection of two arcs of different circles")
            for t1, t2 in pairs:
                if not (0 < t1 < 1 and 0 < t2 < 1):
                    continue
                v = mpmath.im(mpmath.conj(s1.piece.derivative(t1)) * s2.piece.derivative(t2))
                total += 1 if v > 0 else -1
    return total

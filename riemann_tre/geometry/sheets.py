r"""Continuation of :math:`y = \sqrt{P(x)}` along paths, with sheet tracking.

A path on the surface is a path in the :math:`x`-plane plus the sheet it starts on. It is cut
at its crossings with the cuts of :mod:`riemann_tre.geometry.curve`; on each part :math:`y` is
``sheet * Y(x)`` with the fixed branch :math:`Y`, and the sheet flips at each crossing. This is
analytic continuation done exactly: no principal root of the whole quartic is taken inside an
integrand, and the sheet is known at every point.

:func:`continue_stepwise` does the same continuation the naive way (small steps, choosing the
root nearest the previous value); the tests use it as an independent check of the crossings.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mpmath

from riemann_tre.core.errors import BranchPointError, DomainError
from riemann_tre.core.precision import branch_clearance
from riemann_tre.geometry.curve import (
    BRANCH_KINDS,
    UPPER,
    finite_branch_points,
    principal_y,
    quartic,
)
from riemann_tre.geometry.params import Parameters
from riemann_tre.geometry.paths import Path, Piece, as_path


@dataclass(frozen=True)
class SheetedPiece:
    """A piece of path lying on one sheet, with its end points' singularity flags."""

    piece: Piece
    sheet: int
    singular_start: str | None = None  # kind of the branch point at the start, if any
    singular_end: str | None = None  # kind of the branch point at the end, if any


def _near_tolerance() -> Any:
    # Closer than this to a branch point, tanh-sinh cannot resolve the 1/sqrt singularity
    # at the working precision: refuse the path rather than return wrong digits.
    return branch_clearance()


def _cut_crossings(piece: Piece, p: Parameters, beta: Any) -> list[Any]:
    ts: list[Any] = []
    if beta != 0:
        w = mpmath.conj(beta) / abs(beta)  # rotates the cut [0, beta] onto [0, |beta|]
        ts += piece.rotated(w).real_axis_crossings(mpmath.mpf(0), abs(beta))
    ts += piece.real_axis_crossings(-mpmath.inf, p.alpha)
    ts += piece.real_axis_crossings(mpmath.mpf(1), mpmath.inf)
    return sorted(ts)


def sheet_pieces(
    p: Parameters, path: Path | Piece, sheet: int = UPPER, beta: Any = None, poles: tuple = ()
) -> list[SheetedPiece]:
    r"""Split ``path`` at its cut crossings and give each part its sheet.

    Parameters
    ----------
    p : Parameters
    path : Path or Piece
    sheet : {+1, -1}
        Sheet at the start of the path.
    beta : number, optional
        Override :math:`\beta` (complex during a loop of ``c``).
    poles : tuple
        Extra points the path must avoid (poles of a rational factor of the integrand).

    Raises
    ------
    BranchPointError
        If the path passes through, or too close to, a branch point or pole other than at an
        end point of the whole path.
    """
    beta = p.beta if beta is None else mpmath.mpmathify(beta)
    path = as_path(path)
    named = list(zip(BRANCH_KINDS, finite_branch_points(p, beta)))
    tol = _near_tolerance()
    if beta == 0:
        # Separatrix: beta and 0 have merged into a pole of omega, which no path may touch.
        named = [(k, v) for k, v in named if k not in ("beta", "zero")]
        poles = (*poles, mpmath.mpf(0))
    points = [v for _, v in named]
    for z in (path.start_point, path.end_point):
        if on_cut(p, z, beta) and _is_branch(z, named, tol) is None:
            raise DomainError(
                f"the path starts or ends at x = {mpmath.nstr(z, 8)}, inside a cut, where the "
                "sheet is ambiguous; start and end paths off the cuts (or at a branch point)"
            )
    out: list[SheetedPiece] = []
    n = len(path.pieces)
    for i, piece in enumerate(path.pieces):
        for e in [*points, *poles]:
            d = piece.distance_to(e)
            at_start = abs(piece.start_point - e) <= tol
            at_end = abs(piece.end_point - e) <= tol
            is_pole = any(e == q for q in poles)
            allowed = not is_pole and ((at_start and i == 0) or (at_end and i == n - 1))
            if d <= tol and not allowed:
                raise BranchPointError(
                    f"the path passes within {mpmath.nstr(d, 3)} of the branch point or pole "
                    f"x = {mpmath.nstr(e, 8)}; paths may end at a branch point but not pass "
                    "through one"
                )
        ts = _cut_crossings(piece, p, beta)
        parts = piece.split(ts) if ts else [piece]
        for j, part in enumerate(parts):
            out.append(
                SheetedPiece(
                    part,
                    sheet,
                    singular_start=(
                        _is_branch(part.start_point, named, tol) if i == j == 0 else None
                    ),
                    singular_end=(
                        _is_branch(part.end_point, named, tol)
                        if i == n - 1 and j == len(parts) - 1
                        else None
                    ),
                )
            )
            if j < len(parts) - 1:
                sheet = -sheet
    return out


def on_cut(p: Parameters, z: Any, beta: Any = None) -> bool:
    """Whether ``z`` lies on one of the cuts (end points included)."""
    beta = p.beta if beta is None else mpmath.mpmathify(beta)
    z = mpmath.mpc(z)
    tol = mpmath.mpf(10) ** (-(mpmath.mp.dps - 5))
    if abs(z.imag) <= tol and (z.real <= p.alpha or z.real >= 1):
        return True
    if beta == 0:
        return False
    w = z * mpmath.conj(beta) / abs(beta)  # rotate the cut [0, beta] onto [0, |beta|]
    return bool(abs(w.imag) <= tol * max(1, abs(z)) and 0 <= w.real <= abs(beta))


def _is_branch(z: Any, points: list[tuple[str, Any]], tol: Any) -> str | None:
    """The kind of the branch point nearest to ``z`` within ``tol`` (``None`` if none is):
    at ``|beta| < tol`` both 0 and beta are within it, and the end is the one it equals."""
    near = [(abs(z - e), kind) for kind, e in points if abs(z - e) <= tol]
    return min(near, key=lambda dk: dk[0])[1] if near else None


def end_sheet(p: Parameters, path: Path | Piece, sheet: int = UPPER, beta: Any = None) -> int:
    """The sheet on which ``path`` ends when it starts on ``sheet``."""
    return sheet_pieces(p, path, sheet, beta)[-1].sheet


def y_along(p: Parameters, piece: SheetedPiece, t: Any, beta: Any = None) -> Any:
    """The continued value of ``y`` at parameter ``t`` of a sheeted piece."""
    return piece.sheet * principal_y(p, piece.piece.point(t), beta)


def continue_stepwise(
    p: Parameters, path: Path | Piece, sheet: int = UPPER, steps: int = 400, beta: Any = None
) -> tuple[Any, int]:
    """Continue ``y`` by small steps, picking the root nearest the previous value.

    An independent (slow, naive) continuation used to check :func:`sheet_pieces`. Returns the
    final ``y`` and the sheet it lies on (compared with the fixed branch ``Y``).

    Raises
    ------
    DomainError
        If a step is too coarse to tell the two roots apart (refine ``steps``).
    """
    beta = p.beta if beta is None else mpmath.mpmathify(beta)
    path = as_path(path)
    x0 = path.start_point
    y = sheet * principal_y(p, x0, beta)
    for piece in path.pieces:
        for k in range(1, steps + 1):
            x = piece.point(mpmath.mpf(k) / steps)
            r = mpmath.sqrt(quartic(p, x, beta))
            d_plus, d_minus = abs(r - y), abs(r + y)
            if min(d_plus, d_minus) > mpmath.mpf("0.5") * abs(r) and abs(r) > 0:
                raise DomainError("continuation step too coarse near a branch point; refine")
            y = r if d_plus <= d_minus else -r
    Y_end = principal_y(p, path.end_point, beta)
    return y, (UPPER if abs(y - Y_end) <= abs(y + Y_end) else -UPPER)

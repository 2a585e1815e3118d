r"""Integration of forms along paths on the surface, at arbitrary precision.

A form is :math:`R(x)\,dx/y` or :math:`R(x)\,dx` with :math:`R` rational; :math:`\omega` is
:math:`R = (1 - b x)/b` over :math:`y`. The path is split into parts on one sheet
(:func:`riemann_tre.geometry.sheets.sheet_pieces`), and each part is integrated by tanh-sinh
quadrature in its own parameter.

An end at a branch point :math:`e` gives the integrable singularity
:math:`|x - e|^{-1/2}`. It is removed by a change of variables: :math:`t = \tau^2` (start),
:math:`t = 1 - (1-\tau)^2` (end), :math:`t = \sin^2(\pi\tau/2)` (both), after which the
integrand is analytic on :math:`[0, 1]` and tanh-sinh gets every digit. Without it, tanh-sinh on
the raw integrand loses about half of the digits (the rounding of :math:`1 - x` at the
endpoint) and its own error estimate does not show it.

An end *near* a branch point (within the branch clearance, but not at it) is carried exactly:
its offset :math:`v` from the branch point is formed from the end's data and the exact
parameters at as many digits as it takes, the vanishing factor of :math:`y` is formed as
:math:`v + \Delta`, and the knots are graded towards the branch point at distance :math:`|v|`.
Only an offset below :math:`10^{-2\,\mathrm{dps}-7}` of the scale is snapped onto the branch
point, with the bound of the moved piece added to the error (``_end_offset``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import mpmath

from riemann_tre.core.errors import PrecisionError
from riemann_tre.core.numbers import exact_fraction, pow10_neg
from riemann_tre.core.precision import GUARD_DIGITS, resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.curve import (
    BRANCH_KINDS,
    UPPER,
    finite_branch_points,
    omega_numerator,
    principal_y,
)
from riemann_tre.geometry.params import Parameters
from riemann_tre.geometry.paths import Arc, Path, Piece, Segment
from riemann_tre.geometry.sheets import SheetedPiece, sheet_pieces


@dataclass(frozen=True)
class Form:
    r"""A form :math:`R(x)\,dx/y` (``over_y=True``) or :math:`R(x)\,dx`.

    ``R`` is evaluated at the working precision; ``poles`` lists the finite poles of ``R`` that
    a path must avoid.
    """

    R: Callable[[Any], Any]
    over_y: bool = True
    poles: tuple[Any, ...] = field(default_factory=tuple)
    name: str = "form"


def omega(p: Parameters) -> Form:
    r""":math:`\omega = \frac{1}{b}\frac{1 - bx}{y}dx` (Eq. 4)."""
    return Form(lambda x: omega_numerator(p, x), True, (), "omega")


def dx_over_x() -> Form:
    r""":math:`dx/x`, whose integral :math:`-\int_u^1 dx/x = \ln u` is split off in Eq. (5)."""
    return Form(lambda x: 1 / x, False, (mpmath.mpf(0),), "dx/x")


def dx_over_y() -> Form:
    r""":math:`dx/y`, the first-kind differential (the time element of the body motion)."""
    return Form(lambda x: mpmath.mpf(1), True, (), "dx/y")


def _substitution(s0: bool, s1: bool) -> Callable[[Any], tuple[Any, Any, Any]]:
    """Map tau -> (t, 1 - t, dt/dtau), flattening square-root singularities at flagged ends.

    ``1 - t`` is returned computed from ``tau``, not from ``t``, so it keeps its digits near 1.
    """
    if s0 and s1:
        return lambda u: (mpmath.sin(mpmath.pi * u / 2) ** 2, mpmath.cos(mpmath.pi * u / 2) ** 2,
                          mpmath.pi / 2 * mpmath.sin(mpmath.pi * u))
    if s0:
        return lambda u: (u * u, 1 - u * u, 2 * u)
    if s1:
        return lambda u: (1 - (1 - u) ** 2, (1 - u) ** 2, 2 * (1 - u))
    return lambda u: (u, 1 - u, mpmath.mpf(1))


def _integrate_piece(
    p: Parameters, form: Form, sp: SheetedPiece, beta: Any, dps: int
) -> tuple[Any, Any, Any]:
    """One sheeted piece by tanh-sinh: ``(value, quadrature estimate, snapping bound)``."""
    piece = sp.piece
    others = [*finite_branch_points(p, beta), *form.poles]
    x_start, x_end = piece.start_point, piece.end_point
    e0, e1 = sp.singular_start, sp.singular_end
    sub = _substitution(e0 is not None, e1 is not None)
    length = _piece_length(piece)
    (v0, s0), (v1, s1) = (
        _end_offset(p, form, piece, at_start, kind, beta, dps, length) if kind is not None
        else (0, 0) for at_start, kind in ((True, e0), (False, e1)))

    def f(u: Any) -> Any:
        t, s, dt = sub(u)
        near = None
        if e0 is not None and (e1 is None or t <= s):
            d = piece.delta_start(t)
            x, near = x_start + d, (e0, v0 + d)
        elif e1 is not None:
            d = piece.delta_end(s)
            x, near = x_end + d, (e1, v1 + d)
        else:
            x = piece.point(t)
        val = form.R(x) * piece.derivative(t) * dt
        if form.over_y:
            val /= sp.sheet * principal_y(p, x, beta, near)
        return val

    # Several knots per turn for arcs: tanh-sinh likes intervals of modest curvature.
    knots = [mpmath.mpf(0), mpmath.mpf(1)]
    if isinstance(piece, Arc):
        n = max(1, int(mpmath.ceil(abs(piece.winding) * 4)))
        knots = [mpmath.mpf(k) / n for k in range(n + 1)]
    knots = _graded(knots, piece, e0, e1, others, sub, (abs(v0), abs(v1)))
    value, err = mpmath.quad(f, knots, method="tanh-sinh", error=True)
    return value, err, s0 + s1


def _piece_length(piece: Piece) -> Any:
    """The length of ``piece`` along itself: for an arc its arc length, not the distance of
    its ends (0 for a closed circle, which made the clearance ``D`` of :func:`_end_offset`
    vanish and divided by it: issue 20, a u-loop of radius 1e-300 ends at the branch point 0
    at both ends)."""
    if isinstance(piece, Arc):
        return abs(2 * mpmath.pi * mpmath.mpmathify(piece.radius) * piece.sweep)
    return abs(piece.end_point - piece.start_point)


def _end_offset(p: Parameters, form: Form, piece: Piece, at_start: bool, kind: str, beta: Any,
                dps: int, length: Any) -> tuple[Any, Any]:
    r"""The offset :math:`v = x_e - e` of a path end :math:`x_e` from the branch point
    :math:`e` it was matched with (within the branch clearance), and the error bound of
    taking it as :math:`e`: ``(v, 0)`` when the end is carried exactly, ``(0, bound)`` when it
    is snapped onto :math:`e`.

    :math:`v` is formed from the end's data and the exact parameters at more digits (doubling
    up to about :math:`3\,\mathrm{dps}`), so that an end at any distance :math:`d` is told from
    :math:`e`. Then

    * the end is *carried*: the integrand's vanishing factor is formed as :math:`v + \Delta`
      (:math:`\Delta` the exact offset along the piece), and the square-root substitution of
      the end, with knots graded towards :math:`e` at distance :math:`|v|`, keeps the integral
      analytic; or, when :math:`|v|` is below :math:`10^{-2\,\mathrm{dps}-7}D` (:math:`D` the
      smaller of the piece length and the distance to the next branch point),
    * it is *snapped* onto :math:`e` and the bound
      :math:`4\sqrt{|v|}\,|R(e)|/\sqrt{\prod_{o \ne e}|e-o|}` of
      :math:`\int_e^{e+v}R\,dx/y` (the first term of its expansion, doubled) is added to the
      error;
    * an end given as an mpmath number (rounded when the path was made, e.g. a chain built
      from ``p.beta``) within :math:`10^{-(\mathrm{dps}+G-3)}|e|` of :math:`e`, the rounding of
      the working precision :math:`\mathrm{dps}+G` (:data:`GUARD_DIGITS`), *is* that branch
      point: it is snapped without a bound. (Issue 11: ``u = 1e-99`` for
      :math:`eta = 1.05\cdot10^{-100}` was once integrated from :math:`eta`, 0.03 off.)
    """
    idx = BRANCH_KINDS.index(kind)
    work = mpmath.mp.dps
    pts = finite_branch_points(p, beta)
    e = pts[idx]
    D = min([abs(o - e) for i, o in enumerate(pts) if i != idx] + [length])
    g = abs(form.R(e))
    if form.over_y:
        prod = mpmath.fprod(abs(e - o) for i, o in enumerate(pts) if i != idx)
        g = g / mpmath.sqrt(prod)
    exact = piece.exact_end(at_start)
    if exact and kind in ("zero", "one") and isinstance(piece, Segment):
        datum = exact_fraction(piece.z0 if at_start else piece.z1)
        if datum is not None and datum == (0 if kind == "zero" else 1):
            return 0, 0  # the end is given as the branch point itself
    if not D > 0:
        raise PrecisionError(
            f"the path end next to the branch point {kind} = {mpmath.nstr(e, 8)} has no "
            "clearance from the rest of the path at this precision; try a higher dps")
    scale = max(abs(e), D)
    top = 3 * dps + 20 + max(0, int(mpmath.log10(scale / D)))
    W = work
    while True:
        with working_dps(W, guard=0):
            z = piece.start_point if at_start else piece.end_point
            v = z - finite_branch_points(p, beta)[idx]
            noise = (abs(z) + abs(e)) * mpmath.mpf(10) ** (3 - W)  # roundings of z and e
            vmax = abs(v) + noise
            if not exact and abs(v) <= abs(e) * pow10_neg(dps + GUARD_DIGITS - 3):
                return 0, 0  # an end rounded from the branch point at the working precision
            if vmax <= D * pow10_neg(2 * dps + 7):
                bound = 4 * mpmath.sqrt(vmax) * g if form.over_y else 2 * vmax * g
                return 0, +bound
            if abs(v) >= noise * mpmath.mpf(10) ** (dps + 5):
                return +v, 0
        if W >= top:
            raise PrecisionError(
                f"the path end x = {mpmath.nstr(z, 8)} next to the branch point {kind} = "
                f"{mpmath.nstr(e, 8)} cannot be told from it with {top} digits; try a higher "
                "dps")
        W = min(2 * W, top)


def _graded(knots: list[Any], piece: Piece, e0: Any, e1: Any, others: list[Any],
            sub: Callable[[Any], tuple[Any, Any, Any]],
            offsets: tuple[Any, Any] = (0, 0)) -> list[Any]:
    """Add knots graded geometrically towards a singular end that has another branch point
    nearby: the substitution brings that point to a distance ~ sqrt(r) of the end (r = its
    distance relative to the piece length), where tanh-sinh needs the interval split.
    ``offsets``: the distances of carried ends from their own branch point (0 when the end is
    the branch point)."""
    length = _piece_length(piece)
    extra: list[Any] = []
    for kind, e, at_start, off in ((e0, piece.start_point, True, offsets[0]),
                                   (e1, piece.end_point, False, offsets[1])):
        if kind is None:
            continue
        near = [abs(o - e) for o in others if abs(o - e) > abs(e) * mpmath.eps * 100]
        near += [off] if off else []
        if not near or length == 0:
            continue
        r = min(near) / length
        if r >= mpmath.mpf(1) / 4:
            continue
        tau = mpmath.sqrt(r) / 2 if (e0 is None or e1 is None) else mpmath.sqrt(r) / 4
        while tau < mpmath.mpf(1) / 4:
            extra.append(tau if at_start else 1 - tau)
            tau *= 2
    return sorted(set(knots) | set(extra))


def integrate(
    p: Parameters,
    form: Form,
    path: Path | Piece,
    sheet: int = UPPER,
    *,
    dps: int | None = None,
    beta: Any = None,
) -> Result:
    r"""Integrate ``form`` along ``path`` lifted to the surface from ``sheet``.

    Parameters
    ----------
    p : Parameters
    form : Form
        For instance :func:`omega` ``(p)``.
    path : Path or Piece
        May start and end at branch points; may not pass through one.
    sheet : {+1, -1}
        Sheet at the start (convention of :mod:`riemann_tre.geometry.curve`).
    dps : int, optional
        Digits wanted (default 30).
    beta : complex, optional
        Override :math:`\beta` (for loops of the parameter ``c``).

    Returns
    -------
    Result
        ``value`` (from the run at ``dps + 25`` digits), ``error``: an estimate, not a
        bound, made of the difference from an independent run at ``dps + 10`` digits (other
        tanh-sinh nodes) plus the second run's own estimate (10 times its level difference
        plus the rounding level); ``extra["end_sheet"]``.

    Raises
    ------
    BranchPointError
        For a path through a branch point or a pole of the form.
    PrecisionError
        If the error estimate (the two runs' difference included) is not below ``10**-dps``
        relative to the size of the parts: the value is refused rather than returned with an
        error that does not cover it.

    Examples
    --------
    >>> from riemann_tre.geometry.params import Parameters
    >>> from riemann_tre.geometry.paths import Segment
    >>> p = Parameters("12.54", "0.06", "-0.001")
    >>> r = integrate(p, omega(p), Segment("0.3", 1), dps=20)
    >>> print(mpmath.nstr(r.value, 20))  # the same F(0.3) as the Carlson closed form
    2.7075141973906628493
    """
    dps = resolve_dps(dps)
    first = _integrate_at(p, form, path, sheet, beta, dps, GUARD_DIGITS)
    second = _integrate_at(p, form, path, sheet, beta, dps, GUARD_DIGITS + SECOND_GUARD)
    with working_dps(dps):
        total, scale = second.total, max(first.scale, second.scale)
        # The two runs use different node sets (tanh-sinh's levels follow the precision), so
        # their difference is an independent check of the first run's digits; the second is
        # the more accurate one and the difference is charged to it in full.
        err = abs(first.total - total) + second.err
        tol = pow10_neg(dps) * max(scale, abs(total), pow10_neg(dps))
        if err > tol:
            raise PrecisionError(
                f"integral of {form.name}: the runs at {dps + GUARD_DIGITS} and "
                f"{dps + GUARD_DIGITS + SECOND_GUARD} digits give the error estimate "
                f"{mpmath.nstr(err, 3)}, which exceeds the tolerance {mpmath.nstr(tol, 3)} for "
                f"{dps} digits (a near-singularity tanh-sinh cannot resolve); try a higher dps"
            )
        return Result(+total, +err, dps, "tanh-sinh path integral", False,
                      {"end_sheet": second.end_sheet, "parts": second.parts,
                       "check": "two precisions"})


#: Extra digits of the second, independent run of :func:`integrate`.
SECOND_GUARD = 15


@dataclass(frozen=True)
class _Run:
    total: Any
    err: Any
    scale: Any
    end_sheet: int
    parts: int


def _integrate_at(p: Parameters, form: Form, path: Path | Piece, sheet: int, beta: Any,
                  dps: int, guard: int) -> _Run:
    """One tanh-sinh run of :func:`integrate` at ``dps + guard`` digits: the sum over the
    pieces, its estimate (10 times the level difference plus the rounding level) and the size
    of the parts."""
    with working_dps(dps, guard=guard) as work:
        b = None if beta is None else mpmath.mpmathify(beta)
        try:
            parts = sheet_pieces(p, path, sheet, b, poles=form.poles)
        except ZeroDivisionError:  # a piece of length 0 at the working precision
            raise PrecisionError(
                f"integral of {form.name}: a piece of the path is shorter than {work} digits "
                "resolve (its end points round to the same number); try a higher dps"
            ) from None
        total, err, scale = mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(0)
        for sp in parts:
            v, e, snapped = _integrate_piece(p, form, sp, b, dps)
            total += v
            err += 10 * e + snapped + abs(v) * mpmath.mpf(10) ** (-work + 2)
            scale += abs(v)
        return _Run(total, err, scale, parts[-1].sheet, len(parts))

r"""Where the bounds of Sup. Sec. III are tight: located suprema, scans, thresholds in ab.

:func:`scan_bounds` locates :math:`\sup|h|`, :math:`\sup|h_1|`, :math:`\sup|h_2|` over
:math:`]|\beta|, u_0[` (a log-spaced grid, then bounded Brent in :math:`\ln u`) and compares
them with the bounds of :mod:`riemann_tre.hfunction.bounds`; :func:`h_prime_sup` locates
:math:`\sup h'`; :func:`threshold_ab` turns "for :math:`ab` large enough" into a number on a
grid of :math:`ab`. Every function takes ``dps`` and defaults to the library's
:data:`~riemann_tre.core.precision.DEFAULT_DPS` (30 digits); a scan at fewer digits is faster
and enough to compare a sup with a bound to a few digits. Every function value is computed at
the digits asked for; the *location* of an interior supremum comes from a Brent search in
double precision (scipy), refined at the working precision by parabolic interpolation
(``_refine_max``), so an interior sup has the ``dps`` digits asked for as well (a sup at
an end of the interval is the limit there, computed at ``dps`` digits). Each sup carries an
error estimate (:attr:`Sup.error`) and each bound its rigorous error
(:attr:`BoundScan.bound_errors`). The sups are
located numerically, not certified: they support the comparison with a bound, not a proof.

What the numbers say (pinned in ``tests/test_hfunction.py``)
-------------------------------------------------------------
* The three bounds hold with margin in the regime of Theorem 1 (racket, :math:`u_0 = 1/2`,
  :math:`c = -b e^{-2\pi\sqrt{ab}-m}/10`: :math:`\sup|h| = 2.6480 < m = 3.879`), and for
  :math:`b = 1/2` at every :math:`ab \in [0.5, 1000]`. They fail only for small :math:`ab`
  (:math:`b = 1/2`: :math:`|h_2| \le 2\ln 2` from :math:`ab \approx 0.027`, :math:`|h| \le m`
  from :math:`ab \approx 0.001`).
* The proof has gaps the statements survive: :math:`g \le 1/\sqrt{1-u_0}` is used on
  :math:`[u, 1]` but holds only on :math:`[0, u_0]` (:func:`~.bounds.bound_h1_corrected`
  repairs it); the pointwise :math:`h_2` majorant needs :math:`a \ge b/(2(1-b))`
  (:func:`~.bounds.h2_majorant_check`), not ":math:`ab` large".
* Proposition 1's :math:`h' \le -1/2` for :math:`c \le 0` is false
  (:math:`h'(0^+) = b + b/(2a) - 1/2` on the separatrix, :func:`h_prime_sup`).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal, cast

import mpmath
from scipy.optimize import minimize_scalar

from riemann_tre.core.errors import DomainError, ParameterError, PrecisionError
from riemann_tre.core.numbers import arb_to_mpf, to_arb
from riemann_tre.core.precision import GUARD_DIGITS, resolve_dps, working_dps
from riemann_tre.geometry.params import Parameters, to_mpf
from riemann_tre.hfunction.bounds import M, bound_h1, bound_h1_corrected, bound_h2, check_u0
from riemann_tre.hfunction.h import (
    QuadConstants,
    exact,
    h1_single_pass,
    h2_single_pass,
    h_arb,
    h_arb_at_beta,
    h_prime_arb,
)

__all__ = ["BoundScan", "Sup", "Threshold", "ThresholdRow", "Which", "h_prime_sup",
           "scan_bounds", "threshold_ab"]

Which = Literal["h", "h1", "h2"]
_WHICH: tuple[Which, ...] = ("h", "h1", "h2")


# ----------------------------------------------------------------------------------------
# Locating suprema
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Sup:
    r"""The located supremum of :math:`|f|` (or of :math:`f`) over an open interval.

    Attributes
    ----------
    value : mpmath.mpf
        :math:`\sup|f|` (or :math:`\sup f` for :func:`h_prime_sup`).
    signed : mpmath.mpf
        :math:`f` at the point where the sup is reached.
    at : mpmath.mpf
        That point ``u`` (an endpoint when the sup is a limit there).
    where : str
        ``"interior"``, ``"lower end"`` or ``"upper end"``.
    attained : bool
        False when the sup is the limit at an open endpoint of the interval.
    evaluations : int
        Number of evaluations of ``f`` spent.
    error : mpmath.mpf or None
        An estimate of the error of ``value`` (not a bound: the sups are located
        numerically): the evaluation's own error at ``at`` plus, for an interior sup, the
        curvature times the squared uncertainty of the location; ``None`` when not known.
    """

    value: Any
    signed: Any
    at: Any
    where: str
    attained: bool
    evaluations: int
    error: Any = None

    def __str__(self) -> str:
        lim = "" if self.attained else " (limit, not attained)"
        return (f"{mpmath.nstr(self.value, 10)} at u = {mpmath.nstr(self.at, 8)} "
                f"[{self.where}{lim}]")


def _locate_sup(
    f: Callable[[Any], Any], lo: Any, hi: Any, n: int, *, lo_value: Any = None,
    tiny: Any = None, use_abs: bool = True, xatol: float = 1e-9,
) -> tuple[Sup, list[tuple[float, float]]]:
    """Log-spaced grid over ``[lo, hi]`` (``[tiny, hi]`` plus the limit ``lo_value`` at
    ``lo = 0``), then bounded Brent in ``ln u`` on the bracket around the best grid point.

    Both ends are open; the values there are the limits (``f`` is continuous up to them).
    """
    key = abs if use_abs else (lambda y: y)
    start = tiny if lo == 0 else lo
    lstart, lhi = mpmath.log(start), mpmath.log(hi)
    us = [mpmath.exp(lstart + (lhi - lstart) * i / (n - 1)) for i in range(n)]
    us[0], us[-1] = start, hi
    ys = [f(x) for x in us]
    count = n
    pts: list[tuple[Any, Any]] = list(zip(us, ys))
    if lo == 0:
        pts.insert(0, (mpmath.mpf(0), lo_value))
    samples = [(float(x), float(y)) for x, y in pts]
    i_best = max(range(len(pts)), key=lambda i: key(pts[i][1]))
    best_u, best_y = pts[i_best]
    # Bracket in ln u among the positive grid points around the best one.
    j = max(0, us.index(best_u)) if best_u != 0 else 0
    ja, jb = max(0, j - 1), min(n - 1, j + 1)
    la, lb = float(mpmath.log(us[ja])), float(mpmath.log(us[jb]))
    evals = [0]

    def obj(lu: float) -> float:
        evals[0] += 1
        y = f(mpmath.exp(mpmath.mpf(lu)))
        return -float(key(y))

    if lb > la:
        res = minimize_scalar(obj, bounds=(la, lb), method="bounded",
                              options={"xatol": xatol * max(1.0, abs(la), abs(lb))})
        count += evals[0]
        u_star = mpmath.exp(mpmath.mpf(res.x))
        if start < u_star < hi:
            y_star = f(u_star)
            count += 1
            if key(y_star) > key(best_y):
                best_u, best_y = u_star, y_star
    loc_err = None
    if start < best_u < hi:
        # Brent ran in double precision: refine the location at the working precision, so
        # that the sup has the digits asked for (issue 20: hbound --dps 40 gave 12 to 16).
        lo_l, hi_l = mpmath.log(us[ja]), mpmath.log(us[jb])
        best_u, best_y, loc_err, n_ref = _refine_max(f, key, best_u, best_y, lo_l, hi_l)
        count += n_ref
    if best_u == lo:
        where, attained = "lower end", False
    elif best_u == hi:
        where, attained = "upper end", False
    else:
        where, attained = "interior", True
    return Sup(key(best_y), best_y, best_u, where, attained, count, loc_err), samples


def _refine_max(f: Callable[[Any], Any], key: Callable[[Any], Any], u1: Any, y1: Any,
                lo_l: Any, hi_l: Any) -> tuple[Any, Any, Any, int]:
    r"""Successive parabolic interpolation in :math:`\ln u` at the working precision, from
    the double-precision location ``u1`` inside the bracket ``[lo_l, hi_l]`` (logarithms).

    The value at a maximum is stationary: a location good to half the working digits gives
    the value to all of them, and the parabola through three points converges superlinearly
    (order 1.32), so a few evaluations suffice at any precision. Returns the best point, its
    ``f``, the estimate :math:`A\,d^2` of the value's distance to the sup (``A`` the
    parabola's curvature, ``d`` the distance of the best point from the parabola's vertex)
    and the number of evaluations."""
    work = mpmath.mp.dps
    tol = mpmath.mpf(10) ** (-(work // 2) - 4)
    x1 = mpmath.log(u1)
    h = mpmath.mpf(10) ** -6 * max(1, abs(x1))
    x0, x2 = max(lo_l, x1 - h), min(hi_l, x1 + h)
    best = (x1, y1)
    f0, f1, f2 = key(f(mpmath.exp(x0))), key(y1), key(f(mpmath.exp(x2)))
    evals, err = 2, None
    for _ in range(60):
        if not (f1 >= f0 and f1 >= f2 and x0 < x1 < x2):
            break  # not a bracket of a maximum at this precision: keep what we have
        d01, d12 = (f1 - f0) / (x1 - x0), (f2 - f1) / (x2 - x1)
        curv = (d12 - d01) / (x2 - x0)  # half the second derivative (< 0 at a maximum)
        if not curv < 0:
            break
        xv = (x0 + x1) / 2 - d01 / (2 * curv)  # vertex of the parabola through the three
        err = abs(curv) * (xv - best[0]) ** 2
        if abs(xv - x1) <= tol * max(1, abs(x1)) or not x0 < xv < x2:
            break
        yv = f(mpmath.exp(xv))
        fv = key(yv)
        evals += 1
        if fv >= f1:
            if xv > x1:
                x0, f0, x1, f1 = x1, f1, xv, fv
            else:
                x2, f2, x1, f1 = x1, f1, xv, fv
            best = (xv, yv)
        elif xv > x1:
            x2, f2 = xv, fv
        else:
            x0, f0 = xv, fv
    u = u1 if best[0] == mpmath.log(u1) else mpmath.exp(best[0])
    return u, best[1], err, evals


@dataclass(frozen=True)
class BoundScan:
    r"""Suprema of :math:`|h|, |h_1|, |h_2|` over :math:`]|\beta|, u_0[` against the bounds.

    Attributes
    ----------
    params : Parameters
    u0 : Any
    interval : tuple
        ``(|beta|, u0)`` (``(0, u0)`` on the separatrix).
    dps : int
        Working digits of the scan (values are good to several digits less; see ``method``).
    sup_h, sup_h1, sup_h2 : Sup or None
        ``None`` for the functions not scanned.
    bound_h, bound_h1, bound_h2 : mpmath.mpf
        :math:`M(u_0)`, :math:`2\ln(1+\sqrt2)/\sqrt{1-u_0}`, :math:`2\ln 2`.
    bound_h1_corrected : mpmath.mpf
        :func:`bound_h1_corrected` (a proven bound on :math:`|h_1|`).
    holds_h, holds_h1, holds_h2 : bool or None
        ``sup <= bound``.
    method : dict
        How each function was evaluated.
    seconds : float
        Wall time of the scan.
    samples : dict
        ``which -> [(u, f(u)), ...]`` on the grid (floats), for plots.
    bound_errors : dict
        ``which -> `` the rigorous error of ``bound_h``, ``bound_h1``, ``bound_h2`` (closed
        forms in Arb at ``dps`` digits). Each sup carries its error estimate
        (:attr:`Sup.error`): every number of the scan has the digits its error supports,
        up to ``dps`` (issue 20: ``hbound --dps 40`` printed 12).
    """

    params: Parameters
    u0: Any
    interval: tuple[Any, Any]
    dps: int
    sup_h: Sup | None
    sup_h1: Sup | None
    sup_h2: Sup | None
    bound_h: Any
    bound_h1: Any
    bound_h2: Any
    bound_h1_corrected: Any
    holds_h: bool | None
    holds_h1: bool | None
    holds_h2: bool | None
    method: dict[str, str]
    seconds: float
    samples: dict[str, list[tuple[float, float]]] = field(default_factory=dict, repr=False)
    bound_errors: dict[str, Any] = field(default_factory=dict, repr=False)

    def sup(self, which: Which) -> Sup | None:
        return {"h": self.sup_h, "h1": self.sup_h1, "h2": self.sup_h2}[which]

    def bound(self, which: Which) -> Any:
        return {"h": self.bound_h, "h1": self.bound_h1, "h2": self.bound_h2}[which]

    def holds(self, which: Which) -> bool | None:
        return {"h": self.holds_h, "h1": self.holds_h1, "h2": self.holds_h2}[which]

    def summary(self) -> str:
        lines = [f"{self.params}, u0 = {self.u0}, interval ]{mpmath.nstr(self.interval[0], 5)}, "
                 f"{mpmath.nstr(self.interval[1], 5)}[, {self.seconds:.2f} s"]
        for w in _WHICH:
            s = self.sup(w)
            if s is not None:
                lines.append(f"  sup|{w}| = {s}  bound {mpmath.nstr(self.bound(w), 6)}"
                             f"  holds={self.holds(w)}")
        return "\n".join(lines)


def _check_which(which: Sequence[str]) -> tuple[Which, ...]:
    for w in which:
        if w not in _WHICH:
            raise ParameterError(f"which must be among 'h', 'h1', 'h2'; got {w!r}")
    return tuple(cast(Which, w) for w in which)


def scan_bounds(
    p: Parameters, u0: Any, *, dps: int | None = None, grid: int = 33,
    which: Sequence[Which] = ("h", "h1", "h2"),
) -> BoundScan:
    r"""Locate :math:`\sup|h|`, :math:`\sup|h_1|`, :math:`\sup|h_2|` over
    :math:`]|\beta|, u_0[` and compare them with :math:`M(u_0)`, :math:`2\ln(1+\sqrt2)/\sqrt{1-u_0}`
    and :math:`2\ln 2` (Sup. Sec. III).

    A log-spaced grid of ``grid`` points from :math:`|\beta|` to :math:`u_0` (from
    :math:`10^{-12}` on the separatrix, with the limit :math:`u \to 0^+` added), then a
    bounded Brent search in :math:`\ln u` on the bracket of the best grid point. The
    endpoint values are limits (the interval is open) and are reported as such. :math:`h` is
    evaluated by Carlson (:func:`~riemann_tre.integrals.carlson.F_arb`), :math:`h_1` and
    :math:`h_2` by their own quadrature
    at the working precision of ``dps`` digits, single pass.

    Parameters
    ----------
    p : Parameters
    u0 : number
        :math:`|\beta| < u_0 < 1`.
    dps : int, optional
        Working digits (default :data:`~riemann_tre.core.precision.DEFAULT_DPS`, 30).
    grid : int
        Number of grid points (>= 3).
    which : sequence of {"h", "h1", "h2"}

    Returns
    -------
    BoundScan

    Examples
    --------
    >>> s = scan_bounds(Parameters("12.54", "0.06", "-1e-8"), "0.5", grid=9, which=("h",))
    >>> s.holds_h, mpmath.nstr(s.sup_h.value, 6), s.sup_h.where
    (True, '2.64801', 'lower end')
    """
    dps = resolve_dps(dps)
    whiches = _check_which(which)
    if isinstance(grid, bool) or not isinstance(grid, int) or grid < 3:
        raise ParameterError(f"grid must be an integer >= 3, got {grid!r}")
    check_u0(u0)
    t0 = time.perf_counter()
    with working_dps(dps):
        u0m = to_mpf(u0, "u0")
        k = QuadConstants.of(p)
        lo = abs(k.beta)
        if lo >= u0m:
            raise DomainError(
                f"the interval ]|beta|, u0[ is empty: |beta| = {mpmath.nstr(lo, 8)} >= u0 = {u0}"
            )
        sep = p.regime == "separatrix"
        tiny = mpmath.mpf(10) ** -12
        sups: dict[str, Sup] = {}
        samples: dict[str, list[tuple[float, float]]] = {}
        methods: dict[str, str] = {}
        for w in whiches:
            errs: dict[Any, Any] = {}  # point -> the evaluation's own error
            if w == "h":
                def f(x: Any, kept: dict[Any, Any] = errs) -> Any:
                    ball = h_arb(p, x)
                    if not ball.is_finite():
                        raise PrecisionError("h: non-finite Arb ball in the scan")
                    return _kept(kept, x, arb_to_mpf(ball))
                lo_value = None
                if sep:
                    lo_value = _kept(errs, lo, h2_single_pass(k, mpmath.mpf(0)))
                elif p.regime == "oscillating":
                    lo_value = _kept(errs, lo, arb_to_mpf(h_arb_at_beta(p, dps)))
                methods[w] = "carlson-arb (h(0+) = h2(0) by quadrature on c = 0)"
                f_lo = f if lo_value is None or sep else _with_lo(f, lo, lo_value)
                s, smp = _locate_sup(f_lo, lo, u0m, grid, lo_value=lo_value, tiny=tiny)
            elif w == "h1":
                if sep:
                    zero = mpmath.mpf(0)
                    s = Sup(zero, zero, zero, "lower end", False, 0)
                    smp = []
                    methods[w] = "exact: h1 = 0 on c = 0"
                else:
                    def f1(x: Any, kept: dict[Any, Any] = errs) -> Any:
                        return _kept(kept, x, h1_single_pass(k, x))

                    s, smp = _locate_sup(f1, lo, u0m, grid)
                    methods[w] = f"tanh-sinh, single pass at {dps}+{GUARD_DIGITS} digits"
            else:
                def f2(x: Any, kept: dict[Any, Any] = errs) -> Any:
                    return _kept(kept, x, h2_single_pass(k, x))

                lo_value = f2(mpmath.mpf(0)) if sep else None
                s, smp = _locate_sup(f2, lo, u0m, grid, lo_value=lo_value, tiny=tiny)
                methods[w] = f"tanh-sinh, single pass at {dps}+{GUARD_DIGITS} digits"
            sups[w] = dataclasses.replace(s, error=_sup_error(p, k, w, s, dps, errs))
            samples[w] = smp
    bound_results = {"h": M(u0, dps=dps), "h1": bound_h1(u0, dps=dps),
                     "h2": bound_h2(u0, dps=dps)}
    bounds = {w: r.value for w, r in bound_results.items()}
    b1c = bound_h1_corrected(p, u0, dps=dps).value
    holds = {w: (bool(sups[w].value <= bounds[w]) if w in sups else None)
             for w in _WHICH}
    return BoundScan(
        p, u0, (lo, u0m), dps, sups.get("h"), sups.get("h1"), sups.get("h2"),
        bounds["h"], bounds["h1"], bounds["h2"], b1c, holds["h"], holds["h1"], holds["h2"],
        methods, time.perf_counter() - t0, samples,
        {w: r.error for w, r in bound_results.items()},
    )


def _kept(errs: dict[Any, Any], x: Any, value_error: tuple[Any, Any]) -> Any:
    """The value of ``(value, error)``, its error remembered in ``errs`` at ``x``."""
    errs[x] = value_error[1]
    return value_error[0]


def _sup_error(p: Parameters, k: QuadConstants, which: str, s: Sup, dps: int,
               errs: dict[Any, Any]) -> Any:
    """The error estimate of a located sup (:attr:`Sup.error`): the evaluation's own error at
    the point (Arb radius for ``h``, the single pass's estimate for ``h1``, ``h2``; kept in
    ``errs`` by the search) plus the location term of an interior sup."""
    at = s.at
    loc = s.error if s.error is not None else 0
    if at in errs:
        return abs(errs[at]) + loc
    if which == "h":
        if s.where == "lower end" and p.regime == "separatrix":
            ev = h2_single_pass(k, mpmath.mpf(0))[1]
        elif s.where == "lower end" and p.regime == "oscillating":
            ev = arb_to_mpf(h_arb_at_beta(p, dps))[1]
        else:
            ev = arb_to_mpf(h_arb(p, at))[1]
    elif which == "h1":
        ev = mpmath.mpf(0) if p.regime == "separatrix" else h1_single_pass(k, at)[1]
    else:
        ev = h2_single_pass(k, at)[1]
    return abs(ev) + loc


def _with_lo(f: Callable[[Any], Any], lo: Any, lo_value: Any) -> Callable[[Any], Any]:
    """``f`` with its value at the endpoint ``lo`` replaced by the accurate limit."""

    def g(x: Any) -> Any:
        return lo_value if x == lo else f(x)

    return g


def h_prime_sup(
    p: Parameters, u0: Any, *, dps: int | None = None, grid: int = 65,
) -> Sup:
    r""":math:`\sup h'` over :math:`]|\beta|, u_0[` (signed, not absolute), located as in
    :func:`scan_bounds`.

    The proof of Proposition 1 claims :math:`h' \le -1/2` there for :math:`c \le 0`; on the
    separatrix :math:`h'(0^+) = b + b/(2a) - 1/2 > -1/2`, and for small :math:`c < 0` the sup
    is close to that value.
    """
    dps = resolve_dps(dps)
    check_u0(u0)
    with working_dps(dps):
        u0m = to_mpf(u0, "u0")
        lo = abs(p.beta)
        if lo >= u0m:
            raise DomainError("the interval ]|beta|, u0[ is empty")

        def f(x: Any) -> Any:
            if x == lo and p.regime == "oscillating":
                return mpmath.ninf
            return arb_to_mpf(h_prime_arb(p, to_arb(x)))[0]

        lo_value = None
        if p.regime == "separatrix":
            lo_value = p.b + p.b / (2 * p.a) - mpmath.mpf(1) / 2
        s, _ = _locate_sup(f, lo, u0m, grid, lo_value=lo_value,
                           tiny=mpmath.mpf(10) ** -12, use_abs=False)
        return s




@dataclass(frozen=True)
class ThresholdRow:
    """One grid point of :func:`threshold_ab`."""

    ab: Any
    a: Any
    c: Any
    sup: Any
    bound: Any
    holds: bool
    where: str


@dataclass(frozen=True)
class Threshold:
    """Smallest ``ab`` of the grid from which the bound holds at every larger grid point.

    ``threshold`` is ``None`` when the bound fails at the largest grid point; ``rows`` is the
    evidence, one :class:`ThresholdRow` per grid point.
    """

    which: str
    b: Any
    u0: Any
    threshold: Any
    rows: list[ThresholdRow]
    seconds: float

    @property
    def holds_everywhere(self) -> bool:
        return all(r.holds for r in self.rows)




def threshold_ab(
    b: Any, c_of_ab: Callable[[Any], Any], u0: Any, which: Which, ab_grid: Sequence[Any],
    *, dps: int | None = None, grid: int = 25,
) -> Threshold:
    r"""Turn "for :math:`ab` large enough" into a number: for the family
    :math:`(a, b, c) = (ab/b,\, b,\, c(ab))` over ``ab_grid``, scan the bound ``which`` and
    return the smallest grid ``ab`` from which it holds at every larger grid point.

    Parameters
    ----------
    b : number
        Fixed :math:`0 < b < 1`; :math:`a = ab/b` exactly.
    c_of_ab : callable
        ``ab -> c`` (e.g. ``lambda ab: 0``, or a family inside Theorem 1's hypothesis).
    u0 : number
    which : {"h", "h1", "h2"}
    ab_grid : sequence of numbers (sorted increasingly here)
    dps, grid
        Passed to :func:`scan_bounds`.

    Returns
    -------
    Threshold
    """
    (w,) = _check_which([which])
    if len(ab_grid) == 0:
        raise ParameterError("ab_grid is empty")
    t0 = time.perf_counter()
    rows = []
    bq = exact(b)
    for ab in sorted(ab_grid, key=lambda v: exact(v)):
        abq = exact(ab)
        if abq <= 0:
            raise ParameterError(f"ab must be > 0, got {ab}")
        c = c_of_ab(ab)
        p = Parameters(abq / bq, b, c)
        s = scan_bounds(p, u0, dps=dps, grid=grid, which=(w,))
        sup = s.sup(w)
        assert sup is not None
        rows.append(ThresholdRow(ab, abq / bq, c, sup.value, s.bound(w), bool(s.holds(w)),
                                 sup.where))
    threshold = None
    for r in reversed(rows):
        if not r.holds:
            break
        threshold = r.ab
    return Threshold(w, b, u0, threshold, rows, time.perf_counter() - t0)

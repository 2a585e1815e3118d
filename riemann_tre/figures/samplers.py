r"""Samplers behind the effect figures: they call the solvers and return named samples.

Each ``*_curve`` function computes (it calls :mod:`riemann_tre.effects.tre`,
:mod:`riemann_tre.effects.dzhanibekov`, :mod:`riemann_tre.effects.monster`) and returns a frozen
dataclass that the renderers of :mod:`riemann_tre.figures.effects` only draw:

* :func:`twist_curve` -> :class:`TwistCurve`, the symmetric twist defect
  :math:`\epsilon_S(a)` at fixed ``b``, ``c`` (Theorem 1, Fig. 8);
* :func:`flip_curve` -> :class:`FlipCurve`, the Dzhanibekov precession :math:`\Delta\phi(c)`
  (Eq. 6);
* :func:`monster_curve` -> :class:`MonsterCurve`, the Monster-flip twist :math:`\epsilon(c)`
  (Eq. 7, Figs. 9 and 10).

The parameters are arguments (decimal strings, kept exact by
:class:`~riemann_tre.geometry.params.Parameters`), and so is an :class:`Approximation` to
draw next to the exact curve: the library knows no approximation of its own. The paper's
choices of both live in ``paper_checks.figures``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from riemann_tre.core.errors import DomainError, ParameterError
from riemann_tre.core.precision import working_dps
from riemann_tre.geometry.params import Parameters

__all__ = ["MAX_TURN", "Approximation", "FlipCurve", "MonsterCurve", "TwistCurve", "flip_curve",
           "monster_curve", "turning_angles", "twist_curve"]


@dataclass(frozen=True)
class Approximation:
    r"""An approximation to sample next to an exact curve, given by the caller.

    Attributes
    ----------
    value : callable
        ``value(p, solution, dps)`` -> a number or a :class:`~riemann_tre.core.result.Result`:
        the approximation at the :class:`~riemann_tre.geometry.params.Parameters` ``p`` of a
        sample, given the library's ``solution`` there (the ``Result`` of
        :func:`~riemann_tre.effects.dzhanibekov.flip_precession`, a
        :class:`~riemann_tre.effects.monster.MonsterSolution`).
    label : str
        Its legend (TeX allowed).
    labels : Mapping[str, str]
        For the Monster flip, the legend by region of the solution (``"u < |beta|"``,
        ``"u > |beta|"``); regions missing here use ``label``.

    Examples
    --------
    >>> import math
    >>> lin = Approximation(lambda p, sol, dps: math.log(1 / float(p.c)), r"$-\ln c$")
    >>> cur = flip_curve("2.92", "0.097", [1e-12, 1e-8], approximation=lin)
    >>> cur.approx.round(3).tolist(), cur.approx_label
    ([27.631, 18.421], '$-\\ln c$')
    """

    value: Callable[[Parameters, Any, int], Any]
    label: str = "approximation"
    labels: Mapping[str, str] = field(default_factory=dict)

    def at(self, p: Parameters, solution: Any, dps: int) -> float:
        """The value at one sample, as a float."""
        v = self.value(p, solution, dps)
        return float(getattr(v, "value", v))


def _dec(x: Any) -> str:
    """A float as the decimal string of its shortest repr (what
    :class:`~riemann_tre.geometry.params.Parameters` keeps)."""
    return repr(float(x))


def _crossing(a: np.ndarray, flag: np.ndarray, f: Any) -> float | None:
    """Root of ``f`` between the last sample with ``flag`` and the next one, if bracketed."""
    from scipy.optimize import brentq

    idx = np.flatnonzero(flag[:-1] & ~flag[1:])
    if idx.size == 0:
        return None
    lo, hi = float(a[idx[0]]), float(a[idx[0] + 1])
    flo, fhi = f(lo), f(hi)
    if not (np.isfinite(flo) and np.isfinite(fhi)) or flo * fhi > 0:
        return None
    return float(brentq(f, lo, hi, xtol=1e-12 * max(1.0, hi), rtol=1e-14))


# --- the twist defect against a -----------------------------------------------------------
@dataclass(frozen=True)
class TwistCurve:
    r"""Samples of the symmetric twist defect :math:`\epsilon_S(a)` at fixed ``b``, ``c``,
    from :func:`riemann_tre.effects.tre.twist_defect`.

    Attributes
    ----------
    b, c : str
        The fixed parameters, as given.
    a : ndarray
        Increasing sample values of ``a``.
    eps : ndarray
        :math:`\epsilon_S`; NaN where there is no solution
        (:class:`~riemann_tre.core.errors.NoSolutionError`).
    region : tuple of str
        ``"above |beta|"`` (Theorem 1's region), ``"below |beta|"``, ``"none"`` (no
        solution) or ``"switch"`` (the joining point ``(a_switch, eps0)``).
    eps0 : float
        :math:`\epsilon_0 = \arcsin\sqrt{|c/b|}`, Theorem 1's lower bound.
    a_switch : float or None
        For ``c > 0``: the ``a`` with :math:`F(|\beta|) = 2\pi`, where :math:`u_S` crosses
        :math:`|\beta|` (``None`` if not bracketed by the samples).
    a_max : float or None
        For ``c > 0``: the ``a`` with :math:`F(0) = 2\pi`, beyond which no symmetric twist
        exists (``None`` if not bracketed).
    """

    b: str
    c: str
    a: np.ndarray
    eps: np.ndarray
    region: tuple[str, ...]
    eps0: float
    a_switch: float | None
    a_max: float | None

    @property
    def solved(self) -> np.ndarray:
        """Mask of the samples that are solutions (``region`` above or below
        :math:`|\\beta|`; not ``"none"``, not the joining point)."""
        reg = np.array(self.region)
        return (reg == "above |beta|") | (reg == "below |beta|")

    def window(self) -> tuple[tuple[float, float], tuple[float, float]]:
        r"""The plotting window ``((a_lo, a_hi), (eps_lo, eps_hi))`` of Fig. 8 (``a`` linear,
        :math:`\epsilon` on a log scale): ``a`` over the samples, :math:`\epsilon` from
        :math:`\epsilon_0/40` to 2.5 times the largest sample. The sampler refines the curve
        in this window and :func:`riemann_tre.figures.effects.plot_twist_curve` draws it."""
        return _twist_window(self.a, self.eps, self.eps0)

    def branch(self, key: str) -> np.ndarray:
        """Mask of one drawn branch, ``"above |beta|"`` or ``"below |beta|"``, with the joining
        point (``"switch"``) that it shares with the other branch."""
        reg = np.array(self.region)
        if not np.any(reg == key):
            return np.zeros(reg.shape, dtype=bool)
        return (reg == key) | (reg == "switch")


#: Largest turning angle (degrees) between successive segments of the drawn Fig. 8 curve, in
#: the display coordinates of :meth:`TwistCurve.window` (see :func:`twist_curve`).
MAX_TURN = 5.0
#: Height / width of the axes that draw Fig. 8
#: (:func:`~riemann_tre.figures.effects.twist_curve_figure`): the turning angles are measured
#: with this aspect.
TWIST_ASPECT = 0.8


def _twist_window(a: np.ndarray, eps: np.ndarray,
                  eps0: float) -> tuple[tuple[float, float], tuple[float, float]]:
    fin = eps[np.isfinite(eps) & (eps > 0)]
    top = float(fin.max()) * 2.5 if fin.size else 1.0
    bottom = eps0 / 40 if eps0 > 0 else (float(fin.min()) / 3 if fin.size else 1e-6)
    return (float(a.min()), float(a.max())), (bottom, top)


def turning_angles(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Turning angles (degrees) of the polyline through the points ``(x, y)`` at its inner
    vertices: the angle between each segment and the next, 0 for a straight line.

    Examples
    --------
    >>> turning_angles(np.array([0.0, 1, 2, 2]), np.array([0.0, 0, 0, 1])).round(6).tolist()
    [0.0, 90.0]
    """
    dx, dy = np.diff(np.asarray(x, dtype=float)), np.diff(np.asarray(y, dtype=float))
    cross = dx[:-1] * dy[1:] - dy[:-1] * dx[1:]
    dot = dx[:-1] * dx[1:] + dy[:-1] * dy[1:]
    return np.degrees(np.abs(np.arctan2(cross, dot)))


def _display_xy(a: np.ndarray, eps: np.ndarray, window: Any,
                aspect: float) -> tuple[np.ndarray, np.ndarray]:
    """``(a, eps)`` in the unit box of ``window`` (``eps`` logarithmic), the height scaled by
    ``aspect``: the display coordinates of Fig. 8 up to one common factor."""
    (a0, a1), (e0, e1) = window
    with np.errstate(divide="ignore", invalid="ignore"):
        y = np.log(eps / e0) / np.log(e1 / e0)
    return (a - a0) / (a1 - a0), aspect * y


def _refine_twist(pts: dict[float, tuple[float, str]], b: str, c: str, dps: int, eps0: float,
                  max_turn: float, max_points: int, aspect: float) -> None:
    """Insert samples into ``pts`` (in place) where a drawn branch of Fig. 8 turns by more than
    ``max_turn`` degrees, until none does or ``max_points`` samples exist.

    A vertex whose turn is too large gets the midpoints (in ``a``) of both its segments;
    vertices below the window count too (the curve leaves the axes there, its direction does
    not). Segments shorter than ``1e-9`` of the window are not split.
    """
    keys = sorted(pts)
    a_all = np.array(keys)
    window = _twist_window(a_all, np.array([pts[k][0] for k in keys]), eps0)
    min_len = 1e-9 * (window[0][1] - window[0][0])
    while len(pts) < max_points:
        keys = sorted(pts)
        a = np.array(keys)
        eps = np.array([pts[k][0] for k in keys])
        reg = np.array([pts[k][1] for k in keys])
        new: set[float] = set()
        for key in ("above |beta|", "below |beta|"):
            idx = np.flatnonzero(((reg == key) | (reg == "switch")) & np.isfinite(eps)
                                 & (eps > 0))
            if idx.size < 3 or not np.any(reg == key):
                continue
            x, y = _display_xy(a[idx], eps[idx], window, aspect)
            for j in np.flatnonzero(turning_angles(x, y) > max_turn) + 1:
                for lo, hi in ((idx[j - 1], idx[j]), (idx[j], idx[j + 1])):
                    if a[hi] - a[lo] > min_len:
                        new.add(0.5 * (float(a[lo]) + float(a[hi])))
        new -= set(pts)
        if not new:
            return
        for x_new in sorted(new)[: max_points - len(pts)]:
            pts[x_new] = _twist_point(x_new, b, c, dps)


def _twist_point(a: float, b: str, c: str, dps: int) -> tuple[float, str]:
    from riemann_tre.core.errors import NoSolutionError
    from riemann_tre.effects.tre import twist_defect

    try:
        sol = twist_defect(Parameters(_dec(a), b, c), dps=dps)
    except NoSolutionError:
        return float("nan"), "none"
    return float(sol.epsilon.value), sol.region


def twist_curve(
    b: str,
    c: str,
    a_values: Sequence[float] | np.ndarray | None = None,
    *,
    n: int = 48,
    dps: int = 15,
    a_range: tuple[float, float] = (2.0, 200.0),
    max_turn: float | None = None,
    max_points: int | None = None,
    aspect: float = TWIST_ASPECT,
) -> TwistCurve:
    r"""Sample :math:`\epsilon_S(a)` at fixed ``b`` and ``c``.

    Each point is :func:`riemann_tre.effects.tre.twist_defect` at ``dps`` digits. For
    ``c > 0`` the two transitions are then located between the samples that bracket them,
    with the double precision :func:`riemann_tre.integrals.carlson.F_double` and Brent's
    method: :math:`F_{a,b,c}(|\beta|) = 2\pi` (``a_switch``: the solution passes below
    :math:`|\beta|`, leaving the region of Theorem 1) and :math:`F_{a,b,c}(0) = 2\pi`
    (``a_max``: beyond it :math:`\Delta\phi < 2\pi` for every :math:`\epsilon`). Three extra
    samples approach ``a_max`` (where :math:`\epsilon_S \to 0`), and the point
    ``(a_switch, eps0)``, where :math:`u_S = |\beta|` exactly, joins the two branches.

    Then the samples are refined where the drawn curve would show a kink: wherever a branch
    turns by more than ``max_turn`` degrees between successive segments, measured in the
    display coordinates of Fig. 8 (:meth:`TwistCurve.window`: ``a`` linear, :math:`\epsilon`
    logarithmic, height ``aspect`` times the width), both segments are halved, until no vertex
    turns by more or the curve has ``max_points`` samples. This matters at small ``a`` (steep
    on the log scale) and where :math:`\epsilon_S \to 0` at ``a_max``.

    Parameters
    ----------
    b, c : str
        Decimal strings (kept exact by :class:`~riemann_tre.geometry.params.Parameters`).
    a_values : sequence of float, optional
        Default: ``n`` points evenly spaced over ``a_range``.
    n : int
    dps : int
        Digits of each solution (15 is plenty for a picture).
    a_range : (float, float)
    max_turn : float, optional
        Largest turning angle in degrees. Default: :data:`MAX_TURN` for the default sampling
        (``a_values`` not given), no refinement of explicit ``a_values``.
    max_points : int, optional
        Cap on the number of samples after refinement (default ``4 * n``, and at least 3
        more than the initial samples).
    aspect : float
        Height / width of the axes the curve is measured in (default :data:`TWIST_ASPECT`,
        that of :func:`~riemann_tre.figures.effects.twist_curve_figure`).

    Examples
    --------
    >>> cur = twist_curve("0.0629", "1e-9", [5, 60])
    >>> cur.region, cur.a_switch is None
    (('above |beta|', 'above |beta|'), True)
    >>> bool(cur.eps[0] > cur.eps[1] > cur.eps0)  # eps_S decreases towards eps_0
    True
    """
    from riemann_tre.integrals.carlson import F_double

    default_grid = a_values is None
    if a_values is None:
        if not (isinstance(n, int) and n >= 3):
            raise ParameterError(f"n must be an integer >= 3, got {n!r}")
        a_values = np.linspace(a_range[0], a_range[1], n)
    a = np.unique(np.asarray(a_values, dtype=float))
    pts = {float(x): _twist_point(float(x), b, c, dps) for x in a}
    bf, cf = float(b), float(c)
    a_switch = a_max = None
    if cf > 0:
        reg = np.array([pts[float(x)][1] for x in a])

        def f_switch(x: float) -> float:
            return float(F_double(x, bf, cf, cf / bf)) - 2 * np.pi

        def f_max(x: float) -> float:
            return float(F_double(x, bf, cf, 0.0)) - 2 * np.pi

        a_switch = _crossing(a, reg == "above |beta|", f_switch)
        a_max = _crossing(a, reg != "none", f_max)
        if a_max is not None:
            prev = float(a[a < a_max].max())
            for frac in (0.5, 0.2, 0.05):
                x = a_max - frac * (a_max - prev)
                pts[x] = _twist_point(x, b, c, dps)
    eps0 = float(np.arcsin(np.sqrt(abs(cf) / bf)))
    if a_switch is not None:
        pts[a_switch] = (eps0, "switch")
    if max_turn is None and default_grid:
        max_turn = MAX_TURN
    if max_turn is not None:
        if not (isinstance(max_turn, (int, float)) and 0 < max_turn < 180):
            raise ParameterError(f"max_turn must be in (0, 180) degrees, got {max_turn!r}")
        cap = max(4 * len(a), len(pts) + 3) if max_points is None else int(max_points)
        _refine_twist(pts, b, c, dps, eps0, float(max_turn), cap, float(aspect))
    keys = sorted(pts)
    return TwistCurve(b, c, np.array(keys), np.array([pts[k][0] for k in keys]),
                      tuple(pts[k][1] for k in keys), eps0, a_switch, a_max)


# --- the Dzhanibekov precession against c -------------------------------------------------
@dataclass(frozen=True)
class FlipCurve:
    r"""Samples of the Dzhanibekov precession :math:`\Delta\phi(c) = F(0)` (Eq. 6) with the
    exact asymptote and, when one was given, an approximation.

    Attributes
    ----------
    a, b : str
    c : ndarray
        Increasing positive values of ``c``.
    dphi : ndarray
        :func:`riemann_tre.effects.dzhanibekov.flip_precession`.
    asymptote : ndarray
        :math:`\frac{1}{\sqrt{ab}}[L_{a,b} - \ln c]` with
        :math:`L_{a,b}` = :func:`riemann_tre.effects.dzhanibekov.log_constant`.
    L : float
    sqrt_ab : float
    approx : ndarray or None
        The :class:`Approximation` given to :func:`flip_curve` at each ``c`` (``None``
        without one).
    approx_label : str or None
        Its legend.
    """

    a: str
    b: str
    c: np.ndarray
    dphi: np.ndarray
    asymptote: np.ndarray
    L: float
    sqrt_ab: float
    approx: np.ndarray | None = None
    approx_label: str | None = None

    @property
    def offset(self) -> float:
        r"""The constant error of the approximation against the exact asymptote as
        :math:`c \to 0` (the median of approximation minus asymptote; NaN without an
        approximation)."""
        if self.approx is None:
            return float("nan")
        return float(np.median(self.approx - self.asymptote))


def flip_curve(a: str, b: str,
               c_values: Sequence[float] | np.ndarray | None = None,
               *, n: int = 40, dps: int = 15,
               c_range: tuple[float, float] = (1e-12, 1e-1),
               approximation: Approximation | None = None) -> FlipCurve:
    r"""Sample the Dzhanibekov precession :math:`\Delta\phi(c)` of the body ``(a, b)`` at
    ``c_values`` (default: ``n`` log-spaced values over ``c_range``), with the exact
    asymptote and the ``approximation``, if given (its ``value`` receives the ``Result`` of
    :func:`~riemann_tre.effects.dzhanibekov.flip_precession`).

    Examples
    --------
    >>> cur = flip_curve("2.92", "0.097", [1e-14, 1e-12])
    >>> bool(abs(cur.dphi[0] / cur.asymptote[0] - 1) < 1e-9)  # the asymptote is exact
    True
    """
    import mpmath

    from riemann_tre.effects.dzhanibekov import flip_precession, log_constant

    if c_values is None:
        if not (isinstance(n, int) and n >= 2):
            raise ParameterError(f"n must be an integer >= 2, got {n!r}")
        cs = np.logspace(np.log10(c_range[0]), np.log10(c_range[1]), n)
    else:
        cs = np.unique(np.asarray(c_values, dtype=float))
    if not np.all(cs > 0):
        raise DomainError("the Dzhanibekov flip needs rotating trajectories, c > 0")
    dphi, approx = [], []
    for cv in cs:
        p = Parameters(a, b, _dec(cv))
        r = flip_precession(p, dps=dps)
        dphi.append(float(r.value))
        if approximation is not None:
            approx.append(approximation.at(p, r, dps))
    L = float(log_constant(a, b, dps=dps).value)
    with working_dps(dps):
        sab = float(mpmath.sqrt(mpmath.mpf(a) * mpmath.mpf(b)))
    asym = (L - np.log(cs)) / sab
    if approximation is None:
        return FlipCurve(a, b, cs, np.array(dphi), asym, L, sab)
    return FlipCurve(a, b, cs, np.array(dphi), asym, L, sab, np.array(approx),
                     approximation.label)




# --- the Monster flip against c ---------------------------------------------------------
@dataclass(frozen=True)
class MonsterCurve:
    r"""Samples of the Monster-flip twist :math:`\epsilon(c)` (Eq. 7) with
    :math:`\epsilon_0 = \arcsin\sqrt{|c/b|}` and, when one was given, an approximation.

    Attributes
    ----------
    a, b : str
    c : ndarray
        Signed values of ``c`` (one sign per curve), increasing in :math:`|c|`.
    eps : ndarray
        :func:`riemann_tre.effects.monster.monster_flip` (NaN where no solution exists).
    eps0 : ndarray
    region : tuple of str
        ``"u < |beta|"``, ``"u > |beta|"`` or ``"none"``.
    c_limit : float or None
        The :math:`|c|` where :math:`F(x_i) = 2\pi` (beyond it no Monster flip exists), when
        bracketed by the samples.
    approx : ndarray or None
        The :class:`Approximation` given to :func:`monster_curve` at each solution (NaN where
        there is none; ``None`` without an approximation).
    approx_labels : Mapping[str, str]
        Its legend by region (:attr:`Approximation.labels`, else :attr:`Approximation.label`).
    """

    a: str
    b: str
    c: np.ndarray
    eps: np.ndarray
    eps0: np.ndarray
    region: tuple[str, ...]
    c_limit: float | None = None
    approx: np.ndarray | None = None
    approx_labels: Mapping[str, str] = field(default_factory=dict)

    @property
    def sign(self) -> int:
        return 1 if float(self.c[0]) > 0 else -1


def monster_curve(a: str, b: str, c_values: Sequence[float] | np.ndarray, *,
                  dps: int = 15, approximation: Approximation | None = None) -> MonsterCurve:
    r"""Sample :math:`\epsilon(c)` of the Monster flip for ``c`` of one sign,
    :math:`|c| < b` (so that :math:`|\beta| < 1` and :math:`\epsilon_0` exists), with the
    ``approximation``, if given (its ``value`` receives the
    :class:`~riemann_tre.effects.monster.MonsterSolution`)."""
    from riemann_tre.core.errors import NoSolutionError
    from riemann_tre.effects.monster import monster_flip
    from riemann_tre.integrals.carlson import F_double

    cs = np.asarray(c_values, dtype=float)
    cs = cs[np.argsort(np.abs(cs))]
    if cs.size == 0 or not (np.all(cs > 0) or np.all(cs < 0)):
        raise ParameterError("c_values must be non-empty and of one sign")
    bf = float(b)
    if np.any(np.abs(cs) >= bf):
        raise DomainError(f"|c| must stay below b = {b} (|beta| < 1, where eps0 exists)")
    eps, approx, region = [], [], []
    for cv in cs:
        p = Parameters(a, b, _dec(cv))
        try:
            sol = monster_flip(p, dps=dps)
        except NoSolutionError:
            eps.append(np.nan)
            approx.append(np.nan)
            region.append("none")
            continue
        eps.append(float(sol.epsilon.value))
        approx.append(approximation.at(p, sol, dps) if approximation is not None else np.nan)
        region.append(sol.region)
    eps0 = np.arcsin(np.sqrt(np.abs(cs) / bf))
    af, sgn = float(a), float(np.sign(cs[0]))

    def f_limit(x: float) -> float:  # F(x_i) - 2 pi at c = sgn * x (x_i = 0 or |beta|)
        return float(F_double(af, bf, sgn * x, 0.0 if sgn > 0 else x / bf)) - 2 * np.pi

    limit = _crossing(np.abs(cs), np.array(region) != "none", f_limit)
    if approximation is None:
        return MonsterCurve(a, b, cs, np.array(eps), eps0, tuple(region), limit)
    labels = {r: approximation.labels.get(r, approximation.label) for r in sorted(set(region))
              if r != "none"}
    return MonsterCurve(a, b, cs, np.array(eps), eps0, tuple(region), limit, np.array(approx),
                        labels)

r"""Publication figures in the style of the paper: pure renderers over the library.

Every ``plot_*`` function draws what the library computes (:mod:`riemann_tre.geometry.cycles`,
:mod:`riemann_tre.geometry.sheets`, :mod:`riemann_tre.mechanics.twist_map`) and does no numerics of
its own beyond
sampling; each takes ``ax=None`` (a new figure is made) and returns the ``Axes`` (or the
``Figure`` for the multi-panel figures). Nothing calls ``plt.show``; without a display the Agg
backend is selected. :func:`save_figure` writes byte-for-byte reproducible PNG, PDF and SVG.

Figures
-------
* Fig. 3 (the Riemann surface of :math:`\omega`): :func:`plot_riemann_surface`,
  :func:`plot_fig3`; companions :func:`plot_sheets_3d` and :func:`plot_domain_coloring`.
* Fig. 2 (reduced phase space): :func:`plot_phase_space`.
* Fig. 7 (twist map): :func:`plot_twist_map`, :func:`plot_fig7`.
* Fig. 8 (twist defect against a): :func:`twist_curve`, :func:`plot_twist_curve`,
  :func:`fig8`.
* The Dzhanibekov figure (Sup. Sec. VI): :func:`flip_curve`, :func:`plot_flip_curve`,
  :func:`fig_dzhanibekov`.
* Figs. 9 and 10 (Monster flip): :func:`monster_curve`, :func:`plot_monster_curves`,
  :func:`fig9`, :func:`fig10`.

The ``*_curve`` functions compute (they call :mod:`riemann_tre.effects.tre`,
:mod:`riemann_tre.effects.dzhanibekov`, :mod:`riemann_tre.effects.monster`); the ``plot_*``
functions only
draw; the ``fig*`` recipes combine the two with the captions' parameters and return a
``Figure``. :data:`FIGURES` maps the file names of ``riemann-tre figures`` to the recipes.

Notebook display: :class:`SurfaceView` (``_repr_png_`` of Fig. 3 for given ``p, u``),
:func:`show` (any figure as PNG, exactly once) and :func:`show_result` (a ``Result`` as an HTML
table).

The display coordinate of the :math:`x`-plane
---------------------------------------------
The branch points :math:`\alpha, \beta, 0, 1` span many scales (for the racket
:math:`\alpha \approx -209` while :math:`|\beta|` may be :math:`10^{-9}`), so the surface
pictures do *not* draw :math:`x` to scale. :class:`DisplayScale` maps the real axis by a
monotone (order-preserving) function: the landmarks (the branch points and the points
:math:`\pm u` where the cycle crosses the real axis) are placed one unit apart, and between
landmarks the map is a monotone cubic in :math:`\operatorname{asinh}(x/\xi)` (log-like away
from 0, linear near it). The imaginary part uses the odd part of the same map, so a circle
:math:`|x| = u` is drawn as a closed curve through the display images of :math:`\pm u` and
:math:`\pm iu`, enclosing exactly the branch points that the circle encloses. Which point lies
inside which curve, which cut a path crosses and on which sheet -- all the topology of Fig. 3 --
is kept; distances are not.

Every artist that a test or a user may want to find carries a ``gid``, e.g.
``"branch-point:alpha:upper"``, ``"cut:0-beta:lower"``, ``"cycle:delta:upper"``, ``"gamma"``,
``"u-marker"``, ``"pole"``, ``"sheet:upper"``, ``"twist-contours"``, ``"zoom-rectangle"``.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path as FilePath
from typing import Any, Literal

import matplotlib
import numpy as np

if (
    "matplotlib.pyplot" not in sys.modules
    and not os.environ.get("MPLBACKEND")
    and not os.environ.get("DISPLAY")
    and not os.environ.get("WAYLAND_DISPLAY")
    and "ipykernel" not in sys.modules
    and sys.platform.startswith("linux")
):
    matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Polygon, Rectangle  # noqa: E402

from riemann_tre.core.errors import DomainError, ParameterError  # noqa: E402
from riemann_tre.core.precision import working_dps  # noqa: E402
from riemann_tre.geometry.curve import LOWER, UPPER  # noqa: E402
from riemann_tre.geometry.cycles import Chain, delta, delta_tilde, gamma  # noqa: E402
from riemann_tre.geometry.params import Parameters  # noqa: E402
from riemann_tre.geometry.paths import Arc  # noqa: E402
from riemann_tre.mechanics.twist_map import phase_curve, separatrix_v, twist_grid  # noqa: E402

__all__ = [
    "FIGURES",
    "OKABE_ITO",
    "DisplayScale",
    "FigureView",
    "FlipCurve",
    "MonsterCurve",
    "ResultView",
    "SurfaceView",
    "TwistCurve",
    "fig2",
    "fig3",
    "fig3_3d",
    "fig3_domain",
    "fig7",
    "fig8",
    "fig9",
    "fig10",
    "fig_dzhanibekov",
    "figure_png",
    "flip_curve",
    "monster_curve",
    "paper_style",
    "plot_domain_coloring",
    "plot_fig3",
    "plot_fig7",
    "plot_flip_curve",
    "plot_monster_curves",
    "plot_phase_space",
    "plot_riemann_surface",
    "plot_sheets_3d",
    "plot_twist_curve",
    "plot_twist_map",
    "save_figure",
    "show",
    "show_result",
    "twist_curve",
]

#: The Okabe-Ito colour-blind-safe palette.
OKABE_ITO = {
    "black": "#000000",
    "orange": "#E69F00",
    "skyblue": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
}

_RED = OKABE_ITO["vermillion"]  # cycles (the paper's red) and the separatrix
_GREEN = OKABE_ITO["green"]  # the path gamma
_BLUE = OKABE_ITO["blue"]  # oscillating trajectories

#: rcParams of the publication look (mathtext in Computer Modern, legible sizes).
STYLE: dict[str, Any] = {
    "font.family": "serif",
    "font.serif": ["DejaVu Serif"],
    "mathtext.fontset": "cm",
    "font.size": 11,
    "axes.labelsize": 12,
    "axes.titlesize": 12,
    "legend.fontsize": 10,
    "xtick.labelsize": 10,
    "ytick.labelsize": 10,
    "axes.linewidth": 0.8,
    "lines.linewidth": 1.4,
    "savefig.bbox": "tight",
    "svg.hashsalt": "riemann_tre",
    "image.cmap": "cividis",
}


@contextmanager
def paper_style() -> Iterator[None]:
    """Context manager applying :data:`STYLE` (the renderers use it internally)."""
    with plt.rc_context(STYLE):  # type: ignore[arg-type]
        yield


def _new_axes(ax: Axes | None, figsize: tuple[float, float], **kw: Any) -> Axes:
    if ax is not None:
        return ax
    fig = plt.figure(figsize=figsize)
    return fig.add_subplot(1, 1, 1, **kw)


# ============================================================================================
# The display coordinate of the x-plane
# ============================================================================================
@dataclass(frozen=True)
class DisplayScale:
    r"""A monotone display coordinate :math:`D` of the real :math:`x` axis (see the module
    docstring).

    ``landmarks`` (increasing, distinct) are sent to ``0, 1, 2, ...``; between them :math:`D`
    is a monotone cubic (PCHIP) in :math:`\operatorname{asinh}(x/\xi)`, and beyond the ends it
    continues linearly with the end secant slopes. :meth:`im`, the odd part
    :math:`(D(y) - D(-y))/2`, displays imaginary parts.

    Examples
    --------
    >>> s = DisplayScale.from_points([-209.0, 0.0, 1e-9, 1.0])
    >>> [round(float(v), 6) for v in s(np.array([-209.0, 0.0, 1e-9, 1.0]))]
    [0.0, 1.0, 2.0, 3.0]
    >>> bool(np.all(np.diff(s(np.linspace(-300, 2, 1001))) > 0))  # monotone
    True
    """

    knots: tuple[float, ...]  # asinh(landmark / xi)
    xi: float
    center: float  # D(0)

    @classmethod
    def from_points(cls, landmarks: Sequence[float], xi: float | None = None) -> DisplayScale:
        pts = np.unique(np.asarray(landmarks, dtype=float))
        if pts.size < 2:
            raise ParameterError("a display scale needs at least two distinct landmarks")
        if xi is None:
            nz = np.abs(pts[pts != 0])
            xi = float(nz.min()) if nz.size else 1.0
        t = np.arcsinh(pts / xi)
        d0 = float(np.interp(0.0, t, np.arange(t.size))) if t[0] <= 0 <= t[-1] else 0.0
        return cls(tuple(float(v) for v in t), float(xi), d0)

    def _t(self, x: Any) -> np.ndarray:
        return np.arcsinh(np.asarray(x, dtype=float) / self.xi)

    @cached_property
    def _pchip(self) -> Any:
        from scipy.interpolate import PchipInterpolator

        k = np.asarray(self.knots)
        return PchipInterpolator(k, np.arange(k.size, dtype=float), extrapolate=False)

    @cached_property
    def _dpchip(self) -> Any:
        return self._pchip.derivative()

    @cached_property
    def _table(self) -> tuple[np.ndarray, np.ndarray]:
        k = np.asarray(self.knots)
        t = np.linspace(k[0], k[-1], 8001)
        return t, self._pchip(t)

    def _ends(self) -> tuple[float, float]:
        # continued linearly beyond the landmarks with the end secant slopes dD/dt
        k = np.asarray(self.knots)
        return 1.0 / float(k[1] - k[0]), 1.0 / float(k[-1] - k[-2])

    def __call__(self, x: Any) -> np.ndarray:
        """:math:`D(x)` for real ``x`` (vectorised)."""
        k = np.asarray(self.knots)
        t = self._t(x)
        s0, s1 = self._ends()
        inside = np.clip(t, k[0], k[-1])
        out = self._pchip(inside)
        out = np.where(t < k[0], (t - k[0]) * s0, out)
        return np.where(t > k[-1], (k.size - 1) + (t - k[-1]) * s1, out)

    def inverse(self, dd: Any) -> np.ndarray:
        """:math:`D^{-1}` (vectorised; a dense table inside the landmarks)."""
        k = np.asarray(self.knots)
        top = float(k.size - 1)
        dd = np.asarray(dd, dtype=float)
        s0, s1 = self._ends()
        tt, dt = self._table
        t = np.interp(dd, dt, tt)
        inside = (dd >= 0) & (dd <= top)
        if np.any(inside):  # polish the table look-up by Newton steps on the interpolant
            der = self._dpchip
            ti = t[inside]
            for _ in range(3):
                slope = der(ti)
                ti = np.clip(ti - (self._pchip(ti) - dd[inside]) / np.where(slope > 0, slope,
                                                                             np.inf),
                             k[0], k[-1])
            t = t.copy()
            t[inside] = ti
        t = np.where(dd < 0, k[0] + dd / s0, t)
        t = np.where(dd > top, k[-1] + (dd - top) / s1, t)
        return self.xi * np.sinh(t)

    def im(self, y: Any) -> np.ndarray:
        """Display of an imaginary part: the odd part of :math:`D`."""
        y = np.asarray(y, dtype=float)
        return 0.5 * (self(y) - self(-y))

    @cached_property
    def _im_table(self) -> tuple[np.ndarray, np.ndarray]:
        k = np.asarray(self.knots)
        t = np.linspace(0.0, max(abs(k[0]), abs(k[-1])) + 60.0, 20001)
        return self.im(self.xi * np.sinh(t)), t

    def im_inverse(self, e: Any) -> np.ndarray:
        """Inverse of :meth:`im` (a table of the monotone odd part, polished by Newton)."""
        e = np.asarray(e, dtype=float)
        ae = np.abs(e)
        tab_e, tab_t = self._im_table
        t = np.interp(ae, tab_e, tab_t)
        h = 1e-6
        for _ in range(3):
            f0 = self.im(self.xi * np.sinh(t)) - ae
            f1 = self.im(self.xi * np.sinh(t + h)) - ae
            slope = (f1 - f0) / h
            t = np.maximum(t - f0 / np.where(slope > 0, slope, np.inf), 0.0)
        return np.sign(e) * self.xi * np.sinh(t)

    def complex(self, z: Any) -> tuple[np.ndarray, np.ndarray]:
        """Display coordinates ``(D(Re z), im(Im z))`` of complex points."""
        z = np.asarray(z, dtype=complex)
        return self(z.real), self.im(z.imag)

    def to_x(self, dre: Any, dim: Any) -> np.ndarray:
        """The complex :math:`x` at display coordinates ``(dre, dim)``."""
        return self.inverse(dre) + 1j * self.im_inverse(dim)


# ============================================================================================
# Fig. 3: the two-sheet surface
# ============================================================================================
@dataclass(frozen=True)
class _Projector:
    """Affine 'perspective' of the two sheets on the page."""

    e_re: tuple[float, float]
    e_im: tuple[float, float]
    origin: dict[int, tuple[float, float]]

    def __call__(self, dre: Any, dim: Any, sheet: int) -> tuple[np.ndarray, np.ndarray]:
        o = self.origin[sheet]
        dre, dim = np.asarray(dre, dtype=float), np.asarray(dim, dtype=float)
        return (o[0] + dre * self.e_re[0] + dim * self.e_im[0],
                o[1] + dre * self.e_re[1] + dim * self.e_im[1])


_SHEET_NAME = {UPPER: "upper", LOWER: "lower"}
_BP_LABEL = {"alpha": r"$\alpha$", "beta": r"$\beta$", "zero": r"$0$", "one": r"$1$"}


def _as_complex(z: Any) -> complex:
    return complex(z)


def _sample_piece(piece: Any, n: int) -> np.ndarray:
    return np.array([_as_complex(z) for z in piece.sample(n)])


def _display_piece(piece: Any, scale: DisplayScale, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Display coordinates of a path piece.

    An arc centred on the real axis is drawn as the circle arc through the display images of
    its two real-axis points, at the same angles, so that it crosses the real axis (and the
    cuts) exactly where the true arc does and stays round; other pieces are mapped pointwise.
    """
    if isinstance(piece, Arc) and complex(piece.center).imag == 0:
        c0, rho = complex(piece.center).real, float(piece.radius)
        lo, hi = float(scale(c0 - rho)), float(scale(c0 + rho))
        turns = np.linspace(float(piece.start), float(piece.stop), n + 1)
        ang = 2 * np.pi * turns
        return 0.5 * (lo + hi) + 0.5 * (hi - lo) * np.cos(ang), 0.5 * (hi - lo) * np.sin(ang)
    return scale.complex(_sample_piece(piece, n))


def _cycle_for(p: Parameters, u: Any) -> tuple[Chain, str]:
    beta = float(p.beta)
    uf = float(u)
    if abs(beta) < uf:
        return delta(p, u), "delta"
    if p.regime == "rotating":
        return delta_tilde(p, u), "delta-tilde"
    raise DomainError(
        f"u = {u} lies inside the cut [0, beta] = [0, {beta:.6g}] of an oscillating trajectory; "
        "F(u) is real only for u > beta there (Fig. 3 needs u > |beta|, or u < |beta| with c > 0)"
    )


def plot_riemann_surface(
    p: Parameters,
    u: Any,
    ax: Axes | None = None,
    orientation: Literal["vertical", "horizontal"] = "vertical",
    *,
    title: str | None = None,
    show_values: bool = True,
    n_samples: int = 160,
) -> Axes:
    r"""Fig. 3: the two-sheet Riemann surface of :math:`\omega` (Eq. 4) with its branch points,
    cuts, the cycle :math:`\delta` or :math:`\tilde\delta` through ``u`` and the path
    :math:`\gamma` from ``u`` to 1.

    The two sheets are drawn as two planes in perspective (parallelograms), the upper sheet
    (:math:`y = Y`, :mod:`riemann_tre.geometry.curve`) in front. On each: the branch points
    :math:`\alpha, \beta, 0, 1` (black dots, or, on the separatrix :math:`c = 0`, the pole at
    0 where :math:`\beta` and 0 have merged), the cuts (the segment :math:`[0, \beta]` and the
    rays beyond :math:`\alpha` and 1; thick lines), and dashed connectors joining each cut's
    ends across the sheets (the gluing). The cycle is :math:`\delta` for :math:`|\beta| < u`
    (twist possible) and :math:`\tilde\delta` for :math:`u < |\beta|`, ``c > 0`` (twist
    impossible); each part is drawn on the sheet :func:`riemann_tre.geometry.sheets.sheet_pieces`
    assigns to it, with arrows for its orientation. The path :math:`\gamma` is green, ``u`` a
    cross.

    **Not to scale**: the real axis uses the monotone display coordinate
    :class:`DisplayScale` (landmarks one unit apart, asinh-like in between), so that all four
    branch points stay visible however close :math:`\beta` is to 0; the topology is exact.

    Parameters
    ----------
    p : Parameters
    u : number
        The point of :math:`\gamma` and the radius of the cycle, ``0 < u < 1``.
    ax : Axes, optional
    orientation : {"vertical", "horizontal"}
        ``"vertical"`` (default, as in the paper): the real axis upwards with :math:`\alpha`
        at the bottom, the sheets side by side (upper sheet on the left). ``"horizontal"``:
        the real axis to the right, the upper sheet above the lower.
    title : str, optional
    show_values : bool
        Annotate the parameters and the branch-point values.
    n_samples : int
        Points per drawn path piece.

    Returns
    -------
    Axes

    Raises
    ------
    DomainError
        ``u`` outside ``(0, 1)``, or ``u < beta`` on an oscillating trajectory.
    """
    if orientation not in ("vertical", "horizontal"):
        raise ParameterError(f"orientation must be 'vertical' or 'horizontal', got {orientation!r}")
    with paper_style():
        return _draw_surface(p, u, ax, orientation, title, show_values, n_samples)


def _draw_surface(p: Parameters, u: Any, ax: Axes | None, orientation: str,
                  title: str | None, show_values: bool, n_samples: int) -> Axes:
    with working_dps(30):
        uf = float(u)
        if not 0 < uf < 1:
            raise DomainError(f"u must satisfy 0 < u < 1, got u = {u}")
        alpha, beta = float(p.alpha), float(p.beta)
        chain, cname = _cycle_for(p, u)
        parts = chain.sheeted(p)
        gparts = gamma(p, u).sheeted(p)
        separatrix = p.regime == "separatrix"
        scale = DisplayScale.from_points([alpha, beta, 0.0, 1.0, -uf, uf])
        cyc = [(_display_piece(s.piece, scale, n_samples), s.sheet) for s in parts]
        gam = [(_display_piece(s.piece, scale, 8), s.sheet) for s in gparts]

    d_alpha, d_one = float(scale(alpha)), float(scale(1.0))
    d_lo, d_hi = d_alpha - 0.9, d_one + 0.9
    W = max(1.1, 0.62 * float(scale(uf) - scale(-uf)))
    if orientation == "vertical":
        e_re, e_im = (0.0, 1.0), (-0.62, -0.26)
        width = 2 * W * abs(e_im[0])
        origin = {UPPER: (0.0, 0.0), LOWER: (width + 0.9, 0.0)}
        figsize = (6.4, 0.62 * (d_hi - d_lo) + 2.2)
    else:
        e_re, e_im = (1.0, 0.0), (0.30, 0.40)
        height = 2 * W * e_im[1]
        origin = {UPPER: (0.0, height + 0.9), LOWER: (0.0, 0.0)}
        figsize = (0.85 * (d_hi - d_lo) + 2.0, 6.0)
    proj = _Projector(e_re, e_im, origin)
    ax = _new_axes(ax, figsize)
    z_sheet = {UPPER: 20, LOWER: 2}  # the upper sheet's layer is in front

    bps: list[tuple[str, float]] = [("alpha", alpha), ("one", 1.0)]
    bps += [] if separatrix else [("beta", beta), ("zero", 0.0)]

    for sheet in (LOWER, UPPER):
        z = z_sheet[sheet]
        name = _SHEET_NAME[sheet]
        corners = np.array([[d_lo, -W], [d_hi, -W], [d_hi, W], [d_lo, W]])
        X, Y = proj(corners[:, 0], corners[:, 1], sheet)
        face = "#F2F6FA" if sheet == UPPER else "#E9E9E9"
        poly = Polygon(np.column_stack([X, Y]), closed=True, facecolor=face, edgecolor="0.35",
                       linewidth=0.9, alpha=0.97, zorder=z)
        poly.set_gid(f"sheet:{name}")
        ax.add_patch(poly)
        # real axis
        X, Y = proj([d_lo, d_hi], [0, 0], sheet)
        ax.plot(X, Y, color="0.6", lw=0.6, zorder=z + 1)
        # cuts: [0, beta] and the rays beyond alpha and 1 (to the edge of the drawn sheet)
        cut_specs = [("ray-alpha", d_lo, d_alpha), ("ray-one", d_one, d_hi)]
        if not separatrix:
            cut_specs.append(("0-beta", float(scale(min(0.0, beta))),
                              float(scale(max(0.0, beta)))))
        for cid, a0, a1 in cut_specs:
            X, Y = proj([a0, a1], [0, 0], sheet)
            (ln,) = ax.plot(X, Y, color="k", lw=2.6, solid_capstyle="butt", zorder=z + 2)
            ln.set_gid(f"cut:{cid}:{name}")
        # sheet label, beyond the top end of the real axis
        if orientation == "vertical":
            lx, ly = proj(d_hi + 0.3, 0.0, sheet)
            ha, va = "center", "bottom"
        else:
            lx, ly = proj(d_lo - 0.15, 0.0, sheet)
            ha, va = "right", "center"
        label = ("upper sheet, $y = Y(x)$" if sheet == UPPER else "lower sheet, $y = -Y(x)$")
        t = ax.text(float(lx), float(ly), label, fontsize=10, color="0.2", zorder=z + 6,
                    ha=ha, va=va)
        t.set_gid(f"label:sheet:{name}")

    # dashed connectors: each cut's ends are glued across the sheets
    ends = [d_alpha, d_one] + ([] if separatrix else [float(scale(beta)), float(scale(0.0))])
    for k, dpos in enumerate(ends):
        X0, Y0 = proj(dpos, 0, UPPER)
        X1, Y1 = proj(dpos, 0, LOWER)
        (ln,) = ax.plot([float(X0), float(X1)], [float(Y0), float(Y1)], ls=(0, (3, 3)),
                        color="0.45", lw=0.8, zorder=z_sheet[LOWER] + 10)
        ln.set_gid(f"connector:{k}")

    # branch points, labels, pole
    for sheet in (LOWER, UPPER):
        z = z_sheet[sheet]
        name = _SHEET_NAME[sheet]
        for key, val in bps:
            X, Y = proj(scale(val), 0.0, sheet)
            (m,) = ax.plot([float(X)], [float(Y)], "o", color="k", ms=6.5, zorder=z + 5)
            m.set_gid(f"branch-point:{key}:{name}")
            off = _label_offset(orientation, sheet)
            t = ax.annotate(_BP_LABEL[key], (float(X), float(Y)), xytext=off,
                            textcoords="offset points", fontsize=13, zorder=z + 6,
                            ha="center", va="center")
            t.set_gid(f"label:{key}:{name}")
        if separatrix:
            X, Y = proj(scale(0.0), 0.0, sheet)
            (m,) = ax.plot([float(X)], [float(Y)], marker="*", color=OKABE_ITO["purple"], ms=13,
                           mec="k", mew=0.7, ls="none", zorder=z + 5)
            m.set_gid(f"pole:{name}")
            t = ax.annotate("pole", (float(X), float(Y)), xytext=(12, 8),
                            textcoords="offset points", fontsize=9, zorder=z + 6)
            t.set_gid(f"label:pole:{name}")

    # the cycle, part by part on its sheet
    cyc_label = r"$\delta$" if cname == "delta" else r"$\tilde{\delta}$"
    for j, ((dre, dim), sheet) in enumerate(cyc):
        name = _SHEET_NAME[sheet]
        X, Y = proj(dre, dim, sheet)
        (ln,) = ax.plot(X, Y, color=_RED, lw=2.0, zorder=z_sheet[sheet] + 3)
        ln.set_gid(f"cycle:{cname}:{name}:{j}")
        _arrow(ax, X, Y, _RED, z_sheet[sheet] + 3)
    # label the cycle at its point of largest Im x on the upper sheet
    up = [(dre, dim) for (dre, dim), s in cyc if s == UPPER]
    if up:
        dre = np.concatenate([d for d, _ in up])
        dim = np.concatenate([e for _, e in up])
        i = int(np.argmax(dim))
        X, Y = proj(dre[i], dim[i], UPPER)
        off = (-12, 0) if orientation == "vertical" else (0, 11)
        t = ax.annotate(cyc_label, (float(X), float(Y)), xytext=off,
                        textcoords="offset points", color=_RED, fontsize=14,
                        ha="center", va="center", zorder=z_sheet[UPPER] + 6)
        t.set_gid(f"label:{cname}")

    # gamma from u to 1, and u
    for (dre, dim), sheet in gam:
        X, Y = proj(dre, dim, sheet)
        (ln,) = ax.plot(X, Y, color=_GREEN, lw=3.0, zorder=z_sheet[sheet] + 4,
                        solid_capstyle="round")
        ln.set_gid("gamma")
        t = ax.annotate(r"$\gamma$", (0.5 * float(X[0] + X[-1]), 0.5 * float(Y[0] + Y[-1])),
                        xytext=(-10, 0) if orientation == "vertical" else (0, -11),
                        textcoords="offset points", color=_GREEN, fontsize=14,
                        zorder=z_sheet[sheet] + 6, ha="center", va="center")
        t.set_gid("label:gamma")
    X, Y = proj(scale(uf), 0.0, UPPER)
    (m,) = ax.plot([float(X)], [float(Y)], marker="x", color="k", ms=9, mew=2.2, ls="none",
                   zorder=z_sheet[UPPER] + 7)
    m.set_gid("u-marker")
    t = ax.annotate(r"$u$", (float(X), float(Y)),
                    xytext=(-11, 0) if orientation == "vertical" else (0, -12),
                    textcoords="offset points", fontsize=13, zorder=z_sheet[UPPER] + 7,
                    ha="center", va="center")
    t.set_gid("label:u")

    if show_values:
        cs = _num(p.c_in)
        txt = (rf"$a = {_num(p.a_in)},\ b = {_num(p.b_in)},\ c = {cs}$" + "\n"
               + rf"$\alpha = {_num(alpha)},\ \beta = {_num(beta)},\ u = {_num(uf)}$"
               + "\n(real axis on a monotone display scale, not to scale)")
        if orientation == "vertical":
            xt, yt = proj(d_lo - 0.05, 0.0, UPPER)
            xt2, _ = proj(d_lo, 0.0, LOWER)
            ax.text(0.5 * (float(xt) + float(xt2)), float(yt) - 1.0, txt, ha="center",
                    va="top", fontsize=10)
        else:
            xt, yt = proj(0.5 * (d_lo + d_hi), -W, LOWER)
            ax.text(float(xt), float(yt) - 0.35, txt, ha="center", va="top", fontsize=10)
    if title is not None:
        ax.set_title(title)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.autoscale_view()
    return ax


def _label_offset(orientation: str, sheet: int) -> tuple[float, float]:
    # on the side away from the dashed connectors (which leave the upper sheet from behind it)
    if orientation == "vertical":
        return (12.0, 0.0)
    return (0.0, 12.0) if sheet == UPPER else (0.0, -12.0)


def _arrow(ax: Axes, X: np.ndarray, Y: np.ndarray, color: str, z: float) -> None:
    n = len(X)
    if n < 4:
        return
    i = n // 2
    ax.annotate("", xy=(float(X[i + 1]), float(Y[i + 1])), xytext=(float(X[i - 1]),
                float(Y[i - 1])), arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.5,
                                              "mutation_scale": 16}, zorder=z)


def _num(x: Any) -> str:
    """A compact mathtext rendering of a number (``1.0e-09`` -> ``10^{-9}``)."""
    try:
        v = float(x)
    except (TypeError, ValueError):
        return str(x)
    if v == 0:
        return "0"
    av = abs(v)
    if 1e-3 <= av < 1e4:
        s = f"{v:.4g}"
        return s
    mant, exp = f"{v:.3e}".split("e")
    mant_f = float(mant)
    e = int(exp)
    if abs(abs(mant_f) - 1) < 1e-12:
        return ("-" if mant_f < 0 else "") + f"10^{{{e}}}"
    return f"{mant_f:.3g}" + r"\times 10^{" + str(e) + "}"


def plot_fig3(
    p_possible: Parameters,
    p_impossible: Parameters,
    u_possible: Any,
    u_impossible: Any,
    orientation: Literal["vertical", "horizontal"] = "vertical",
) -> Figure:
    r"""Fig. 3 with its two panels: the surface where the twist is possible
    (:math:`|\beta| < u`, the cycle :math:`\delta` around :math:`\beta` and 0, whose period is
    the residue :math:`2\pi i\,k` of Eq. (5)) and where it is impossible (:math:`u < |\beta|`,
    ``c > 0``, the cycle :math:`\tilde\delta` around 0 only, with zero period).

    Examples
    --------
    >>> from riemann_tre.geometry.params import Parameters
    >>> fig = plot_fig3(Parameters("12.54", "0.06", "-1e-3"), Parameters("12.54", "0.06",
    ...                 "0.01"), "0.3", "0.05")
    >>> len(fig.axes)
    2
    """
    with paper_style():
        if orientation == "vertical":
            fig, axes = plt.subplots(1, 2, figsize=(11.5, 8.6))
        else:
            fig, axes = plt.subplots(2, 1, figsize=(9.0, 10.5))
        plot_riemann_surface(p_possible, u_possible, axes[0], orientation,
                             title=r"twist possible: $|\beta| < u$, cycle $\delta$")
        plot_riemann_surface(p_impossible, u_impossible, axes[1], orientation,
                             title=r"twist impossible: $u < |\beta|$, cycle $\tilde{\delta}$")
        fig.tight_layout()
    return fig


# ============================================================================================
# Companions of Fig. 3: y over the x-plane
# ============================================================================================
def _y_grid(p: Parameters, scale: DisplayScale, dre: np.ndarray, dim: np.ndarray,
            sheet: int) -> np.ndarray:
    """Sample ``y = sheet * Y(x)`` (:func:`riemann_tre.geometry.curve.principal_y`) on a display
    grid.

    The upper-sheet branch is evaluated with numpy's principal square roots in exactly the
    factorisation of :func:`riemann_tre.geometry.curve.principal_y` (the tests check the
    agreement), so
    that grids of 10^5 points are cheap.
    """
    x = scale.to_x(dre, dim)
    alpha, beta = float(p.alpha), float(p.beta)
    with np.errstate(divide="ignore", invalid="ignore"):
        Y = x * np.sqrt(1 - beta / x) * np.sqrt(x - alpha) * np.sqrt(1 - x)
    return sheet * Y


def _display_grid(p: Parameters, n: int, W: float = 1.6) -> tuple[DisplayScale, np.ndarray,
                                                                   np.ndarray]:
    alpha, beta = float(p.alpha), float(p.beta)
    scale = DisplayScale.from_points([alpha, beta, 0.0, 1.0])
    d_lo, d_hi = float(scale(alpha)) - 0.8, float(scale(1.0)) + 0.8
    # half-integer offsets keep grid points off the real axis (the cuts)
    dre = np.linspace(d_lo, d_hi, n)
    dim = np.linspace(-W, W, n) + W / (2 * n)
    return scale, dre, dim


def plot_sheets_3d(
    p: Parameters,
    part: Literal["re", "im"] = "re",
    ax: Axes | None = None,
    *,
    n: int = 61,
) -> Axes:
    r"""Re or Im of :math:`y` over the :math:`x`-plane on both sheets (matplotlib 3D).

    The upper sheet carries :math:`Y(x)` and the lower :math:`-Y(x)` (convention of
    :mod:`riemann_tre.geometry.curve`); across a cut each surface continues into the other, which
    shows
    as a seam (drawn in black) along the cuts. The horizontal coordinates are the display
    coordinates of :class:`DisplayScale` (not to scale), the height is
    :math:`\operatorname{asinh}` of the value divided by its median size (sign kept).

    Returns
    -------
    Axes
        A 3D axes.
    """
    if part not in ("re", "im"):
        raise ParameterError(f"part must be 're' or 'im', got {part!r}")
    with paper_style():
        ax3: Any = ax
        if ax3 is None:
            fig = plt.figure(figsize=(7.5, 6.0))
            ax3 = fig.add_subplot(1, 1, 1, projection="3d")
        ax = ax3
        scale, dre, dim = _display_grid(p, n)
        R, I = np.meshgrid(dre, dim)
        Yu = _y_grid(p, scale, R, I, UPPER)
        val = Yu.real if part == "re" else Yu.imag
        s = float(np.nanmedian(np.abs(Yu))) or 1.0
        colors = {UPPER: OKABE_ITO["skyblue"], LOWER: OKABE_ITO["orange"]}
        for sheet in (UPPER, LOWER):
            Z = np.arcsinh(sheet * val / s)
            surf = ax3.plot_surface(R, I, Z, color=colors[sheet], alpha=0.75, linewidth=0,
                                   antialiased=True, rstride=1, cstride=1, shade=True)
            surf.set_gid(f"surface:{_SHEET_NAME[sheet]}")
        # seams along the cuts: the values there (limit from Im x > 0), on both sheets
        alpha, beta = float(p.alpha), float(p.beta)
        segs = [(dre[0], float(scale(alpha))), (float(scale(1.0)), dre[-1])]
        if beta != 0:
            segs.append((float(scale(min(0.0, beta))), float(scale(max(0.0, beta)))))
        for k, (a0, a1) in enumerate(segs):
            dd = np.linspace(a0, a1, 60)
            eps = np.full_like(dd, 1e-9)
            yv = _y_grid(p, scale, dd, eps, UPPER)
            v = yv.real if part == "re" else yv.imag
            for sheet in (UPPER, LOWER):
                (ln,) = ax3.plot(dd, np.zeros_like(dd), np.arcsinh(sheet * v / s), color="k",
                                lw=1.8, zorder=10)
                ln.set_gid(f"seam:{k}:{_SHEET_NAME[sheet]}")
        for key, val_x in [("alpha", alpha), ("beta", beta), ("zero", 0.0), ("one", 1.0)]:
            if key == "beta" and beta == 0:
                continue
            ax3.text(float(scale(val_x)), 0.0, 0.0, _BP_LABEL[key], fontsize=12, zorder=11)
        ax.set_xlabel(r"$\mathrm{Re}\,x$ (display)")
        ax.set_ylabel(r"$\mathrm{Im}\,x$ (display)")
        lab = r"\mathrm{Re}" if part == "re" else r"\mathrm{Im}"
        ax3.set_zlabel(rf"$\mathrm{{asinh}}({lab}\,y / {_num(s)})$")
        ax.set_title(rf"${lab}\,y$ on both sheets: upper (blue) $y = Y$, lower (orange) $y=-Y$")
    return ax


def plot_domain_coloring(
    p: Parameters,
    sheet: int = UPPER,
    ax: Axes | None = None,
    *,
    n: int = 300,
) -> Axes:
    r"""Domain colouring of :math:`y` on one sheet: hue = :math:`\arg y`, brightness from
    :math:`\log|y|` (smooth shading plus decade bands), over the display coordinates of
    :class:`DisplayScale`.

    Round a branch point :math:`e`, :math:`y \sim \sqrt{x - e}`: one turn of :math:`x` moves
    the hue by half a cycle, so the hue jumps by :math:`\pi` across the cut that issues from
    it (the sign of :math:`y` flips there). A cyclic hue map is not colour-blind safe; the
    brightness bands and the drawn cuts carry the structure independently.
    """
    from matplotlib.colors import hsv_to_rgb

    if sheet not in (UPPER, LOWER):
        raise ParameterError(f"sheet must be +1 (upper) or -1 (lower), got {sheet!r}")
    with paper_style():
        ax = _new_axes(ax, (7.5, 4.6))
        scale, dre, dim = _display_grid(p, n)
        R, I = np.meshgrid(dre, dim)
        y = _y_grid(p, scale, R, I, sheet)
        hue = (np.angle(y) / (2 * np.pi)) % 1.0
        ly = np.log10(np.abs(y) + 1e-300)
        smooth = 0.5 + np.arctan(ly - np.nanmedian(ly)) / np.pi  # log-modulus shading
        val = 0.45 + 0.4 * smooth + 0.15 * (ly - np.floor(ly))  # plus decade bands
        rgb = hsv_to_rgb(np.dstack([hue, np.full_like(hue, 0.85), val]))
        im = ax.imshow(rgb, origin="lower", extent=(dre[0], dre[-1], dim[0], dim[-1]),
                       aspect="auto", interpolation="nearest")
        im.set_gid(f"domain-coloring:{_SHEET_NAME[sheet]}")
        alpha, beta = float(p.alpha), float(p.beta)
        segs = [(dre[0], float(scale(alpha))), (float(scale(1.0)), dre[-1])]
        if beta != 0:
            segs.append((float(scale(min(0.0, beta))), float(scale(max(0.0, beta)))))
        for k, (a0, a1) in enumerate(segs):
            (ln,) = ax.plot([a0, a1], [0, 0], color="k", lw=2.4)
            ln.set_gid(f"cut:{k}")
        ticks, labels = [], []
        for key, val_x in [("alpha", alpha), ("beta", beta), ("zero", 0.0), ("one", 1.0)]:
            if key == "beta" and beta == 0:
                continue
            d = float(scale(val_x))
            (m,) = ax.plot([d], [0], "o", color="k", ms=5)
            m.set_gid(f"branch-point:{key}")
            ticks.append(d)
            labels.append(_BP_LABEL[key][:-1] + (rf" = {_num(val_x)}$" if key in ("alpha",
                                                                                 "beta") else "$"))
        order = np.argsort(ticks)
        ax.set_xticks(np.asarray(ticks)[order], np.asarray(labels, dtype=object)[order],
                      fontsize=9)
        ax.set_xlabel(r"$\mathrm{Re}\,x$ (monotone display scale)")
        ax.set_ylabel(r"$\mathrm{Im}\,x$ (display)")
        ax.set_title(("upper" if sheet == UPPER else "lower")
                     + r" sheet: hue $\arg y$, brightness $\log|y|$")
    return ax


# ============================================================================================
# Fig. 2: the reduced phase space
# ============================================================================================
def plot_phase_space(
    a: float = 12.0,
    b: float = 0.05,
    ax: Axes | None = None,
    *,
    n_oscillating: int = 5,
    n_rotating: int = 6,
    psi_range: tuple[float, float] = (-np.pi, np.pi),
    v_max: float | None = None,
) -> Axes:
    r"""Fig. 2: the reduced phase space :math:`(\psi, d\psi/d\phi)` of Eq. (1).

    Rotating trajectories (``c > 0``, black, both branches), oscillating ones
    (``-b < c < 0``, blue closed loops about :math:`\psi = k\pi`) and the separatrix
    (``c = 0``, red). Curves from :func:`riemann_tre.mechanics.twist_map.phase_curve`.

    Parameters
    ----------
    a, b : float
        Defaults 12 and 0.05 as in the paper's Fig. 2.
    n_oscillating, n_rotating : int
        Numbers of drawn trajectories of each kind (the amplitudes of the oscillations and
        the minimal speeds :math:`\sqrt{ac}` of the rotations are evenly spaced).
    """
    with paper_style():
        ax = _new_axes(ax, (7.0, 4.4))
        lo, hi = psi_range
        centers = np.pi * np.arange(np.floor(lo / np.pi), np.ceil(hi / np.pi) + 1)
        sep_top = float(separatrix_v(a, b, 0.0))
        vmax = 2.2 * sep_top if v_max is None else v_max
        first = True
        for k in range(1, n_oscillating + 1):
            psi_t = (np.pi / 2) * k / (n_oscillating + 1)  # turning point
            c = -b * np.cos(psi_t) ** 2
            for m in centers:
                psi, v = phase_curve(a, b, c, 300, center=float(m))
                (ln,) = ax.plot(psi, v, color=_BLUE, lw=1.1,
                                label="oscillating" if first else None)
                ln.set_gid("trajectory:oscillating")
                first = False
        first = True
        for k in range(1, n_rotating + 1):
            vmin = sep_top * 1.6 * k / n_rotating  # the speed at the saddles, sqrt(a c)
            c = vmin**2 / a
            if not c < a:
                continue
            psi, v = phase_curve(a, b, c, 600, center=0.5 * (lo + hi))
            for sgn in (1, -1):
                (ln,) = ax.plot(psi, sgn * v, color="k", lw=1.1,
                                label="rotating" if first else None)
                ln.set_gid("trajectory:rotating")
                first = False
        psi = np.linspace(lo, hi, 1201)
        vs = separatrix_v(a, b, psi)
        for sgn in (1, -1):
            (ln,) = ax.plot(psi, sgn * vs, color=_RED, lw=2.0,
                            label="separatrix $c=0$" if sgn == 1 else None)
            ln.set_gid("separatrix")
        ax.set_xlim(lo, hi)
        ax.set_ylim(-vmax, vmax)
        _pi_ticks(ax, lo, hi)
        ax.set_xlabel(r"$\psi$")
        ax.set_ylabel(r"$d\psi/d\phi$")
        ax.set_title(rf"reduced phase space, $a = {_num(a)}$, $b = {_num(b)}$")
        ax.legend(loc="upper right", framealpha=0.9)
    return ax


def _pi_ticks(ax: Axes, lo: float, hi: float, axis: str = "x") -> None:
    step = np.pi / 2
    ks = np.arange(np.ceil(lo / step - 1e-9), np.floor(hi / step + 1e-9) + 1).astype(int)
    if ks.size > 9 or ks.size < 2:
        return
    names = {0: "0", 1: r"\pi/2", -1: r"-\pi/2", 2: r"\pi", -2: r"-\pi"}
    labels = [f"${names[k]}$" if k in names else (rf"${k // 2}\pi$" if k % 2 == 0
                                                  else rf"${k}\pi/2$") for k in ks]
    if axis == "x":
        ax.set_xticks(ks * step, labels)
    else:
        ax.set_yticks(ks * step, labels)


# ============================================================================================
# Fig. 7: the twist map
# ============================================================================================
def plot_twist_map(
    a: float = 12.54,
    b: float = 0.06,
    ax: Axes | None = None,
    zoom: tuple[tuple[float, float], tuple[float, float]] | None = None,
    *,
    n: int = 400,
    levels: int = 16,
    psi_range: tuple[float, float] = (-np.pi, np.pi),
    v_range: tuple[float, float] = (0.0, 2.0),
    z_max: float | None = None,
    colorbar: bool = True,
    separatrix: bool = True,
) -> Axes:
    r"""Fig. 7: contours of the twist :math:`|\Delta\psi|` after :math:`\Delta\phi = 2\pi` over
    the initial conditions :math:`(\psi_0, d\psi/d\phi|_0)`, from
    :func:`riemann_tre.mechanics.twist_map.twist_grid` (racket parameters of Table S1 by default).

    Parameters
    ----------
    a, b : float
    ax : Axes, optional
    zoom : ((psi_lo, psi_hi), (v_lo, v_hi)), optional
        Draw only this window (the lower panel of Fig. 7); overrides the ranges.
    n : int
        Grid size ``n x n``.
    levels : int
        Number of filled contour bands: the boundaries are ``levels + 1`` equally spaced
        values on ``[0, z_max]`` (``z_max`` defaults to the maximum of the data, rounded up to
        a multiple of :math:`\pi/4`). The TRE level :math:`|\Delta\psi| = \pi` is drawn as
        a white line.
    psi_range, v_range : (float, float)
    colorbar : bool
    separatrix : bool
        Overlay the separatrix (thin red, dashed).

    Returns
    -------
    Axes
        The filled contour set has ``gid == "twist-contours"``.
    """
    if not (isinstance(levels, int | np.integer) and levels >= 1):
        raise ParameterError(f"levels must be a positive integer, got {levels!r}")
    if zoom is not None:
        psi_range, v_range = zoom
    with paper_style():
        ax = _new_axes(ax, (7.2, 4.8))
        psi = np.linspace(*psi_range, n)
        v = np.linspace(*v_range, n)
        P, V = np.meshgrid(psi, v)
        Z = twist_grid(a, b, P, V, absolute=True)
        top = float(np.nanmax(Z)) if z_max is None else float(z_max)
        if z_max is None:
            top = float(np.ceil(top / (np.pi / 4) - 1e-9) * (np.pi / 4))
        bounds = np.linspace(0.0, top, int(levels) + 1)
        cs = ax.contourf(P, V, Z, levels=bounds, cmap="cividis", extend="neither")
        cs.set_gid("twist-contours")
        if bounds[0] < np.pi < bounds[-1]:
            tre = ax.contour(P, V, Z, levels=[np.pi], colors="white", linewidths=1.3)
            tre.set_gid("tre-contour")
        if separatrix:
            vs = separatrix_v(a, b, psi)
            for sgn in (1, -1):
                (ln,) = ax.plot(psi, sgn * vs, color=_RED, lw=0.9, ls=(0, (4, 2)))
                ln.set_gid("separatrix")
        ax.set_xlim(*psi_range)
        ax.set_ylim(*v_range)
        _pi_ticks(ax, *psi_range)
        ax.set_xlabel(r"$\psi_0$")
        ax.set_ylabel(r"$d\psi/d\phi\,|_0$")
        if colorbar:
            cb = ax.figure.colorbar(cs, ax=ax, pad=0.02)
            cb.set_label(r"$|\Delta\psi|$ for $\Delta\phi = 2\pi$")
            ticks = np.arange(0, top + 1e-9, np.pi / 2)
            if 2 <= ticks.size <= 12:
                cb.set_ticks(ticks.tolist(), labels=[_pi_label(t) for t in ticks])
    return ax


def _pi_label(t: float) -> str:
    k = int(round(t / (np.pi / 2)))
    if k == 0:
        return "$0$"
    if k % 2 == 0:
        return r"$\pi$" if k == 2 else rf"${k // 2}\pi$"
    return r"$\pi/2$" if k == 1 else rf"${k}\pi/2$"


def plot_fig7(
    a: float = 12.54,
    b: float = 0.06,
    zoom: tuple[tuple[float, float], tuple[float, float]] | None = None,
    *,
    n: int = 400,
    levels: int = 16,
    **kw: Any,
) -> Figure:
    r"""Fig. 7 with its two panels: the twist map (upper) with a black rectangle marking the
    zoom (lower panel).

    ``zoom`` defaults to a window round the saddle :math:`\psi_0 = -\pi/2` and the separatrix
    where the Monster flip (small :math:`|\Delta\psi|`) and the TRE (:math:`\approx\pi`) meet.
    """
    if zoom is None:
        zoom = ((-np.pi / 2 - 0.45, -np.pi / 2 + 0.45), (0.0, 0.35))
    with paper_style():
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.2, 9.0))
        plot_twist_map(a, b, ax1, n=n, levels=levels, **kw)
        (p0, p1), (v0, v1) = zoom
        rect = Rectangle((p0, v0), p1 - p0, v1 - v0, fill=False, edgecolor="k", lw=1.6,
                         zorder=10)
        rect.set_gid("zoom-rectangle")
        ax1.add_patch(rect)
        ax1.set_title(rf"twist $|\Delta\psi|$, $a = {_num(a)}$, $b = {_num(b)}$")
        plot_twist_map(a, b, ax2, zoom=zoom, n=n, levels=levels, **kw)
        ax2.set_title("zoom of the black rectangle")
        fig.tight_layout()
    return fig


# ============================================================================================
# Saving
# ============================================================================================
def save_figure(fig: Figure, path: str | os.PathLike[str], *, dpi: int = 200,
                **kw: Any) -> FilePath:
    """Save ``fig`` reproducibly: the same figure gives the same bytes.

    The format follows the suffix. PNG is written without the ``Software`` tag, PDF without
    ``CreationDate`` and ``Producer``, SVG without ``Date`` and with a fixed
    ``svg.hashsalt`` (the ids of clip paths).

    Returns
    -------
    pathlib.Path
    """
    path = FilePath(path)
    fmt = path.suffix.lower().lstrip(".")
    meta: dict[str, Any]
    if fmt == "png":
        meta = {"Software": None}
    elif fmt == "pdf":
        meta = {"CreationDate": None, "Producer": None}
    elif fmt == "svg":
        meta = {"Date": None}
    else:
        meta = {}
    kw.setdefault("metadata", meta)
    kw.setdefault("bbox_inches", "tight")
    with plt.rc_context({"svg.hashsalt": "riemann_tre", "pdf.compression": 6}):
        fig.savefig(path, dpi=dpi, format=fmt or None, **kw)
    return path


# ============================================================================================
# Fig. 8: the twist defect against a (Sup. Sec. VI)
# ============================================================================================
def _dec(x: Any) -> str:
    """A float as the decimal string of its shortest repr (what :class:`Parameters` keeps)."""
    return repr(float(x))


def _sci(x: float, digits: int = 3) -> str:
    """Mathtext scientific notation, e.g. ``1.26\\times 10^{-4}``."""
    return _num(float(f"{x:.{digits}g}"))


@dataclass(frozen=True)
class TwistCurve:
    r"""Samples of the symmetric twist defect :math:`\epsilon_S(a)` at fixed ``b``, ``c``
    (Fig. 8), from :func:`riemann_tre.effects.tre.twist_defect`.

    Attributes
    ----------
    b, c : str
        The fixed parameters, as given.
    a : ndarray
        Increasing sample values of ``a``.
    eps : ndarray
        :math:`\epsilon_S`; NaN where there is no solution (:class:`NoSolutionError`).
    region : tuple of str
        ``"above |beta|"`` (Theorem 1's region), ``"below |beta|"`` or ``"none"``.
    upper : ndarray
        Theorem 1's upper bound as printed, :math:`\arcsin\exp(-\pi\sqrt{ab} - m/2)` (from
        :func:`riemann_tre.effects.tre.paper_bounds`; NaN where there is no solution).
    upper_corrected : ndarray
        The bound that Proposition 1 implies, :math:`\arcsin\sqrt{\min(1, e^{-2\pi\sqrt{ab}
        + m})} = \arcsin\min(1, e^{-\pi\sqrt{ab} + m/2})` (Proposition 1's
        :math:`u_S < e^{-2\pi\sqrt{ab} + M(1/2)}` from
        :func:`riemann_tre.effects.tre.paper_bounds`).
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
    upper: np.ndarray
    upper_corrected: np.ndarray
    eps0: float
    a_switch: float | None
    a_max: float | None


def _twist_point(a: float, b: str, c: str, dps: int) -> tuple[float, str, float, float]:
    from riemann_tre.core.errors import NoSolutionError
    from riemann_tre.effects.tre import twist_defect

    nan = float("nan")
    try:
        sol = twist_defect(Parameters(_dec(a), b, c), dps=dps)
    except NoSolutionError:
        return nan, "none", nan, nan
    u_hi = float(sol.bounds.proposition1_upper.bound)
    return (float(sol.epsilon.value), sol.region, float(sol.bounds.theorem1_upper.bound),
            float(np.arcsin(np.sqrt(min(1.0, u_hi)))))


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


def twist_curve(
    b: str = "0.0629",
    c: str = "1e-9",
    a_values: Sequence[float] | np.ndarray | None = None,
    *,
    n: int = 48,
    dps: int = 15,
    a_range: tuple[float, float] = (2.0, 200.0),
) -> TwistCurve:
    r"""Sample :math:`\epsilon_S(a)` for Fig. 8 (defaults: the caption's ``b = 0.0629``,
    ``c = 1e-9``).

    Each point is :func:`riemann_tre.effects.tre.twist_defect` at ``dps`` digits. For ``c > 0`` the
    two
    transitions are then located between the samples that bracket them, with the double
    precision :func:`riemann_tre.integrals.carlson.F_double` and Brent's method:
    :math:`F_{a,b,c}(|\beta|) = 2\pi` (``a_switch``: the solution passes below :math:`|\beta|`,
    leaving the region of Theorem 1) and :math:`F_{a,b,c}(0) = 2\pi` (``a_max``: beyond it
    :math:`\Delta\phi < 2\pi` for every :math:`\epsilon`). Three extra samples approach
    ``a_max`` (where :math:`\epsilon_S \to 0`), and the point ``(a_switch, eps0)``, where
    :math:`u_S = |\beta|` exactly, joins the two branches.

    Parameters
    ----------
    b, c : str
        Decimal strings (kept exact by :class:`Parameters`).
    a_values : sequence of float, optional
        Default: ``n`` points evenly spaced over ``a_range``.
    n : int
    dps : int
        Digits of each solution (15 is plenty for a picture).
    a_range : (float, float)
    """
    from riemann_tre.integrals.carlson import F_double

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
        pts[a_switch] = (eps0, "switch", float("nan"), float("nan"))
    keys = sorted(pts)
    return TwistCurve(
        b, c, np.array(keys), np.array([pts[k][0] for k in keys]),
        tuple(pts[k][1] for k in keys), np.array([pts[k][2] for k in keys]),
        np.array([pts[k][3] for k in keys]), eps0, a_switch, a_max,
    )


def plot_twist_curve(curve: TwistCurve, ax: Axes | None = None, *,
                     show_upper: bool = True) -> Axes:
    r"""Fig. 8: :math:`\epsilon_S` against :math:`a` (log scale), drawn from a
    :class:`TwistCurve`.

    The branch in Theorem 1's region (:math:`u_S > |\beta|`) is solid black; the branch below
    :math:`|\beta|` (``c > 0`` only, where :math:`F(v^2)` is holomorphic in :math:`v` and the
    theorem says nothing) is dashed vermillion; :math:`\epsilon_0 = \arcsin\sqrt{|c/b|}` is the
    blue line. Theorem 1's upper bound as printed (grey dotted) lies *below*
    :math:`\epsilon_S`; the bound Proposition 1 implies (grey dash-dot, the sign of
    :math:`m/2` reversed) holds. Beyond ``a_max`` no symmetric twist exists (grey band):
    :math:`\epsilon_S \to 0` there and the curve leaves the axes.

    gids: ``"eps:above"``, ``"eps:below"``, ``"eps0"``, ``"theorem1-upper"``,
    ``"proposition1-upper"``,
    ``"a-switch"``, ``"a-max"``, ``"no-solution"``.
    """
    with paper_style():
        ax = _new_axes(ax, (7.0, 4.6))
        reg = np.array(curve.region)
        branches: list[tuple[str, str, Any, str]] = [
            ("above |beta|", "k", "-", r"$\epsilon_S$, $u_S > |\beta|$ (Theorem 1 region)"),
            ("below |beta|", _RED, (0, (5, 2)),
             r"$\epsilon_S$, $u_S < |\beta|$ (no pole: outside Theorem 1)"),
        ]
        for key, colour, ls, label in branches:
            mask = (reg == key) | (reg == "switch")
            if not np.any(reg == key):
                continue
            (ln,) = ax.plot(curve.a[mask], curve.eps[mask], label=label, zorder=5,
                            color=colour, lw=1.7, ls=ls)
            ln.set_gid("eps:" + key.split()[0])
        ln0 = ax.axhline(curve.eps0, color=_BLUE, lw=1.3, zorder=4,
                         label=rf"$\epsilon_0 = \arcsin\sqrt{{|c/b|}} = {_sci(curve.eps0)}$")
        ln0.set_gid("eps0")
        if show_upper:
            ok = np.isfinite(curve.upper)
            (lu,) = ax.plot(curve.a[ok], curve.upper[ok], color="0.45", lw=1.1, ls=":",
                            zorder=3, label=r"Theorem 1 as printed: $\arcsin e^{-\pi\sqrt{ab}"
                            r" - m/2}$ (violated)")
            lu.set_gid("theorem1-upper")
            ok = np.isfinite(curve.upper_corrected)
            (lc,) = ax.plot(curve.a[ok], curve.upper_corrected[ok], color="0.45", lw=1.1,
                            ls="-.", zorder=3, label=r"Proposition 1: $\arcsin e^{-\pi\sqrt{ab}"
                            r" + m/2}$")
            lc.set_gid("proposition1-upper")
        lo_a, hi_a = float(curve.a.min()), float(curve.a.max())
        fin = curve.eps[np.isfinite(curve.eps) & (curve.eps > 0)]
        top = float(fin.max()) * 2.5 if fin.size else 1.0
        bottom = curve.eps0 / 40 if curve.eps0 > 0 else (float(fin.min()) / 3 if fin.size
                                                         else 1e-6)
        ax.set_yscale("log")
        ax.set_ylim(bottom, top)
        ax.set_xlim(lo_a, hi_a)
        if curve.a_switch is not None:
            vs = ax.axvline(curve.a_switch, color="0.3", lw=0.9, ls=(0, (1, 2)), zorder=2)
            vs.set_gid("a-switch")
            ax.annotate(rf"$a \approx {curve.a_switch:.1f}$:" + "\n" + r"$u_S = |\beta|$",
                        (curve.a_switch, top), xytext=(-4, -6), textcoords="offset points",
                        ha="right", va="top", fontsize=9)
        if curve.a_max is not None:
            vm = ax.axvline(curve.a_max, color="0.3", lw=0.9, ls="-.", zorder=2)
            vm.set_gid("a-max")
            band = ax.axvspan(curve.a_max, hi_a, color="0.88", zorder=0, lw=0)
            band.set_gid("no-solution")
            ax.annotate(rf"$a > {curve.a_max:.1f}$:" + "\n" + r"$F(0) < 2\pi$," + "\n"
                        + "no twist", (0.5 * (curve.a_max + hi_a), top), xytext=(0, -6),
                        textcoords="offset points", ha="center", va="top", fontsize=9)
        ax.set_xlabel(r"$a = I_y/I_z - 1$")
        ax.set_ylabel(r"twist defect $\epsilon_S$")
        ax.set_title(rf"$\epsilon_S(a)$ for $b = {curve.b}$, $c = {_num(float(curve.c))}$")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=9,
                  frameon=False)
    return ax


def fig8(*, n: int = 48, dps: int = 15, b: str = "0.0629", c: str = "1e-9",
         a_range: tuple[float, float] = (2.0, 200.0)) -> Figure:
    r"""Fig. 8 (Sup. Sec. VI): :math:`\epsilon_S(a)` in the TRE case, ``c = 1e-9``,
    ``b = 0.0629`` (:func:`twist_curve` then :func:`plot_twist_curve`).

    The caption's :math:`\epsilon_0 = 1.26\times 10^{-4}` and the text's
    ":math:`\epsilon > \epsilon_0` for :math:`a \le 120`" are visible; so is what the caption
    does not say: :math:`u_S` drops below :math:`|\beta|` at :math:`a \approx 143` and no
    symmetric twist exists beyond :math:`a \approx 171`.
    """
    with paper_style():
        fig, ax = plt.subplots(figsize=(8.0, 5.8))
        plot_twist_curve(twist_curve(b, c, n=n, dps=dps, a_range=a_range), ax)
        fig.tight_layout()
    return fig


# ============================================================================================
# The Dzhanibekov figure (Sup. Sec. IV and VI)
# ============================================================================================
@dataclass(frozen=True)
class FlipCurve:
    r"""Samples of the Dzhanibekov precession :math:`\Delta\phi(c) = F(0)` (Eq. 7) with the
    paper's approximation and the exact asymptote.

    Attributes
    ----------
    a, b : str
    c : ndarray
        Increasing positive values of ``c``.
    dphi : ndarray
        :func:`riemann_tre.effects.dzhanibekov.flip_precession`.
    approx : ndarray
        :func:`riemann_tre.effects.dzhanibekov.paper_approximation`,
        :math:`\frac{1}{\sqrt{ab}}[\ln(4b/c) + 2\ln 2]`.
    asymptote : ndarray
        :math:`\frac{1}{\sqrt{ab}}[L_{a,b} - \ln c]` with
        :math:`L_{a,b}` = :func:`riemann_tre.effects.dzhanibekov.log_constant`.
    L : float
    sqrt_ab : float
    """

    a: str
    b: str
    c: np.ndarray
    dphi: np.ndarray
    approx: np.ndarray
    asymptote: np.ndarray
    L: float
    sqrt_ab: float

    @property
    def offset(self) -> float:
        r"""The constant error of the approximation as :math:`c \to 0`:
        :math:`[\ln 4b + 2\ln 2 - L_{a,b}]/\sqrt{ab}` (approximation minus asymptote)."""
        return float(np.median(self.approx - self.asymptote))


def flip_curve(a: str = "2.92", b: str = "0.097",
               c_values: Sequence[float] | np.ndarray | None = None,
               *, n: int = 40, dps: int = 15,
               c_range: tuple[float, float] = (1e-12, 1e-1)) -> FlipCurve:
    r"""Sample the Dzhanibekov figure (defaults: the caption's wing nut ``a = 2.92``,
    ``b = 0.097``; ``n`` log-spaced ``c`` over ``c_range``)."""
    import mpmath

    from riemann_tre.effects.dzhanibekov import flip_precession, log_constant, paper_approximation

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
        dphi.append(float(flip_precession(p, dps=dps).value))
        approx.append(float(paper_approximation(p, dps=dps)))
    L = float(log_constant(a, b, dps=dps).value)
    with working_dps(dps):
        sab = float(mpmath.sqrt(mpmath.mpf(a) * mpmath.mpf(b)))
    asym = (L - np.log(cs)) / sab
    return FlipCurve(a, b, cs, np.array(dphi), np.array(approx), asym, L, sab)


def _rad_to_turns(y: Any) -> Any:
    return np.asarray(y, dtype=float) / (2 * np.pi)


def _turns_to_rad(t: Any) -> Any:
    return np.asarray(t, dtype=float) * (2 * np.pi)


def plot_flip_curve(curve: FlipCurve, ax: Axes | None = None,
                    residual_ax: Axes | None = None) -> Axes:
    r"""The Dzhanibekov figure: :math:`\Delta\phi` against ``c`` (log axis), exact (black), the
    paper's approximation (red) and the exact asymptote (dashed); a right axis counts the turns
    :math:`\Delta\phi/2\pi` before the flip. With ``residual_ax``, the two errors
    :math:`\text{approximation} - \Delta\phi` and :math:`\text{asymptote} - \Delta\phi` are drawn
    there: the first tends to the constant :attr:`FlipCurve.offset`, the second to 0.

    gids: ``"dphi"``, ``"approximation"``, ``"asymptote"``, ``"error:approximation"``,
    ``"error:asymptote"``.
    """
    with paper_style():
        ax = _new_axes(ax, (7.0, 4.6))
        (l1,) = ax.plot(curve.c, curve.dphi, color="k", lw=1.8, zorder=5,
                        label=r"$\Delta\phi = \int_0^1\omega$ (exact)")
        l1.set_gid("dphi")
        (l2,) = ax.plot(curve.c, curve.approx, color=_RED, lw=1.5, zorder=4,
                        label=r"paper: $[\ln(4b/c) + 2\ln 2]\,/\sqrt{ab}$")
        l2.set_gid("approximation")
        (l3,) = ax.plot(curve.c, curve.asymptote, color=_BLUE, lw=1.3, ls=(0, (5, 3)),
                        zorder=6, label=rf"exact asymptote $[L - \ln c]\,/\sqrt{{ab}}$, "
                        rf"$L = {curve.L:.4f}$")
        l3.set_gid("asymptote")
        ax.set_xscale("log")
        ax.set_xlim(float(curve.c.min()), float(curve.c.max()))
        ax.set_ylim(0, None)
        ax.set_ylabel(r"$\Delta\phi$ before the flip (rad)")
        sec = ax.secondary_yaxis("right", functions=(_rad_to_turns, _turns_to_rad))
        sec.set_ylabel(r"turns $\Delta\phi / 2\pi$")
        ax.set_title(rf"Dzhanibekov effect, $a = {curve.a}$, $b = {curve.b}$")
        ax.legend(loc="upper right", framealpha=0.92, fontsize=9)
        if residual_ax is None:
            ax.set_xlabel(r"$c = 2I_yH/J^2 - 1$")
        else:
            r = residual_ax
            (e1,) = r.plot(curve.c, curve.approx - curve.dphi, color=_RED, lw=1.5,
                           label="paper approximation")
            e1.set_gid("error:approximation")
            (e2,) = r.plot(curve.c, curve.asymptote - curve.dphi, color=_BLUE, lw=1.3,
                           ls=(0, (5, 3)), label="exact asymptote")
            e2.set_gid("error:asymptote")
            r.axhline(0, color="0.6", lw=0.7, zorder=0)
            r.axhline(curve.offset, color=_RED, lw=0.7, ls=":", zorder=0)
            r.annotate(rf"$[\ln 4b + 2\ln 2 - L]/\sqrt{{ab}} = {curve.offset:.3f}$",
                       (float(curve.c.min()), curve.offset), xytext=(6, -5),
                       textcoords="offset points", fontsize=9, color=_RED, va="top")
            r.set_xscale("log")
            r.set_xlim(ax.get_xlim())
            r.set_xlabel(r"$c = 2I_yH/J^2 - 1$")
            r.set_ylabel(r"error (rad)")
            r.legend(loc="center right", fontsize=9, framealpha=0.92)
    return ax


def fig_dzhanibekov(*, n: int = 40, dps: int = 15, a: str = "2.92", b: str = "0.097",
                    c_range: tuple[float, float] = (1e-12, 1e-1)) -> Figure:
    r"""The Dzhanibekov figure of Sup. Sec. VI (wing nut, ``a = 2.92``, ``b = 0.097``), with a
    lower panel of the errors (:func:`flip_curve` then :func:`plot_flip_curve`).

    The paper's approximation replaces :math:`h_0` by :math:`2\ln 2`; for the wing nut it is
    parallel to the exact curve but off by a constant :math:`\approx 0.42` rad, while the exact
    asymptote :math:`[L - \ln c]/\sqrt{ab}` converges to it.
    """
    with paper_style():
        fig, (ax, r) = plt.subplots(2, 1, figsize=(7.0, 6.2), sharex=True,
                                    gridspec_kw={"height_ratios": [3, 1.25]})
        plot_flip_curve(flip_curve(a, b, n=n, dps=dps, c_range=c_range), ax, r)
        fig.tight_layout()
    return fig


# ============================================================================================
# Figs. 9 and 10: the Monster flip (Sup. Sec. V and VI)
# ============================================================================================
@dataclass(frozen=True)
class MonsterCurve:
    r"""Samples of the Monster-flip twist :math:`\epsilon(c)` (Eq. 8) with the paper's
    approximation of its region and :math:`\epsilon_0 = \arcsin\sqrt{|c/b|}`.

    Attributes
    ----------
    a, b : str
    c : ndarray
        Signed values of ``c`` (one sign per curve), increasing in :math:`|c|`.
    eps : ndarray
        :func:`riemann_tre.effects.monster.monster_flip` (NaN where no solution exists).
    approx : ndarray
        ``MonsterSolution.approx``: :math:`\pi\sqrt{ac}` (region :math:`u < |\beta|`, Sup.
        Eq. epsi1) or :math:`\frac{\sqrt{|\beta|}}{2}e^{\pi\sqrt{ab}}` (:math:`u > |\beta|`,
        Sup. Eq. epsi2), whichever region the solution is in.
    eps0 : ndarray
    region : tuple of str
        ``"u < |beta|"``, ``"u > |beta|"`` or ``"none"``.
    c_limit : float or None
        The :math:`|c|` where :math:`F(x_i) = 2\pi` (beyond it no Monster flip exists), when
        bracketed by the samples.
    """

    a: str
    b: str
    c: np.ndarray
    eps: np.ndarray
    approx: np.ndarray
    eps0: np.ndarray
    region: tuple[str, ...]
    c_limit: float | None = None

    @property
    def sign(self) -> int:
        return 1 if float(self.c[0]) > 0 else -1


def monster_curve(a: str, b: str, c_values: Sequence[float] | np.ndarray, *,
                  dps: int = 15) -> MonsterCurve:
    r"""Sample :math:`\epsilon(c)` of the Monster flip for ``c`` of one sign,
    :math:`|c| < b` (so that :math:`|\beta| < 1` and :math:`\epsilon_0` exists)."""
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
        try:
            sol = monster_flip(Parameters(a, b, _dec(cv)), dps=dps)
        except NoSolutionError:
            eps.append(np.nan)
            approx.append(np.nan)
            region.append("none")
            continue
        eps.append(float(sol.epsilon.value))
        approx.append(float(sol.approx))
        region.append(sol.region)
    eps0 = np.arcsin(np.sqrt(np.abs(cs) / bf))
    af, sgn = float(a), float(np.sign(cs[0]))

    def f_limit(x: float) -> float:  # F(x_i) - 2 pi at c = sgn * x (x_i = 0 or |beta|)
        return float(F_double(af, bf, sgn * x, 0.0 if sgn > 0 else x / bf)) - 2 * np.pi

    limit = _crossing(np.abs(cs), np.array(region) != "none", f_limit)
    return MonsterCurve(a, b, cs, np.array(eps), np.array(approx), eps0, tuple(region), limit)


def plot_monster_curves(curves: Sequence[MonsterCurve], ax: Axes | None = None, *,
                        title: str | None = None) -> Axes:
    r"""Figs. 9 and 10: :math:`\epsilon` against :math:`|c|` (log-log) for one or two
    :class:`MonsterCurve` (``c > 0`` solid, ``c < 0`` dashed), the paper's approximation (red,
    Sup. Eq. epsi1 or epsi2 according to the region of each point) and
    :math:`\epsilon_0 = \arcsin\sqrt{|c|/b}` (blue), as in the captions.

    Where no solution exists (:math:`\tilde F(1) \le 2\pi`) a grey band is drawn.

    gids: ``"eps:c>0"``, ``"eps:c<0"``, ``"approx:c>0"``, ``"approx:c<0"``, ``"eps0"``,
    ``"no-solution"``.
    """
    with paper_style():
        ax = _new_axes(ax, (7.0, 4.6))
        formula = {"u < |beta|": r"$\pi\sqrt{ac}$",
                   "u > |beta|": r"$\sqrt{|\beta|}\,e^{\pi\sqrt{ab}}/2$"}
        for cur in curves:
            key = "c>0" if cur.sign > 0 else "c<0"
            sign_tex = "c > 0" if cur.sign > 0 else "c < 0"
            ls: Any = "-" if cur.sign > 0 else (0, (5, 2.5))
            x = np.abs(cur.c)
            regs = sorted({r for r in cur.region if r != "none"})
            where = ", ".join(r.replace("|beta|", r"|\beta|") for r in regs)
            (le,) = ax.plot(x, cur.eps, color="k", lw=1.7, ls=ls, zorder=5,
                            label=rf"$\epsilon$, ${sign_tex}$" + (f": ${where}$" if where else ""))
            le.set_gid(f"eps:{key}")
            lab = " / ".join(formula[r] for r in regs if r in formula)
            (la,) = ax.plot(x, cur.approx, color=_RED, lw=1.3, ls=ls, zorder=4,
                            label=f"approximation {lab}, ${sign_tex}$")
            la.set_gid(f"approx:{key}")
        gaps = [cur.c_limit if cur.c_limit is not None else
                float(np.abs(cur.c)[np.array(cur.region) == "none"].min())
                for cur in curves if "none" in cur.region]
        xs = np.concatenate([np.abs(cur.c) for cur in curves])
        if gaps:
            band = ax.axvspan(min(gaps), float(xs.max()), color="0.9", zorder=0, lw=0)
            band.set_gid("no-solution")
            ax.annotate(rf"$|c| > {_sci(min(gaps), 2)}$: no flip," + "\n"
                        + r"$F(x_i) \leq 2\pi$", (float(xs.max()), 0.04),
                        xycoords=("data", "axes fraction"), xytext=(-4, 0),
                        textcoords="offset points", fontsize=9, va="bottom", ha="right")
        ref = curves[0]
        (l0,) = ax.plot(np.abs(ref.c), ref.eps0, color=_BLUE, lw=1.5, zorder=3,
                        label=r"$\epsilon_0 = \arcsin\sqrt{|c|/b}$")
        l0.set_gid("eps0")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$|c|$")
        ax.set_ylabel(r"Monster-flip twist $\epsilon$")
        ax.set_xlim(float(xs.min()), float(xs.max()))
        ab = float(ref.a) * float(ref.b)
        ax.set_title(title if title is not None else
                     rf"$a = {ref.a}$, $b = {ref.b}$ ($ab = {ab:.3g}$)")
        ax.legend(loc="upper left", framealpha=0.92, fontsize=9)
    return ax


def fig9(*, n: int = 40, dps: int = 15, a: str = "12.65", b: str = "0.0012",
         c_min: float = 1e-8, c_max_over_b: float = 0.9) -> Figure:
    r"""Fig. 9 (Sup. Sec. VI): the Monster flip in the region :math:`\epsilon < \epsilon_0`,
    ``a = 12.65``, ``b = 0.0012`` (:math:`ab = 0.0152 < 0.079`), ``c > 0`` up to
    ``c_max_over_b * b`` (:math:`|\beta| < 1`), with :math:`\pi\sqrt{ac}` (Sup. Eq. epsi1)."""
    cs = np.logspace(np.log10(c_min), np.log10(c_max_over_b * float(b)), n)
    with paper_style():
        fig, ax = plt.subplots(figsize=(7.0, 4.6))
        plot_monster_curves([monster_curve(a, b, cs, dps=dps)], ax,
                            title=rf"Monster flip, $\epsilon < \epsilon_0$: $a = {a}$, "
                                  rf"$b = {b}$ ($ab = {float(a) * float(b):.3g} < 0.079$)")
        fig.tight_layout()
    return fig


def fig10(*, n: int = 30, dps: int = 15, a: str = "8.82",
          b_values: Sequence[str] = ("0.0078", "0.078"), c_min: float = 1e-10,
          c_max_over_b: float = 0.5) -> Figure:
    r"""Fig. 10 (Sup. Sec. VI): the Monster flip in the region :math:`\epsilon > \epsilon_0`
    with :math:`\frac{\sqrt{|\beta|}}{2}e^{\pi\sqrt{ab}}` (Sup. Eq. epsi2), ``a = 8.82``, both
    signs of ``c``, one panel per ``b``.

    The caption prints ``b = 0.0078``; then :math:`ab = 0.069 < 0.079` and for ``c > 0`` the
    solution lies in the *other* region (:math:`\epsilon < \epsilon_0`, left panel), only
    ``c < 0`` (where :math:`u > |\beta|` by construction) gives :math:`\epsilon > \epsilon_0`,
    and the approximation is about 16% off. The right panel uses the skateboard's
    ``b = 0.078`` (Table 1, Sup. Sec. II), where both signs lie above :math:`\epsilon_0` and the
    approximation agrees to about 1% for :math:`|c| \lesssim 10^{-4}` -- the caption's 0.0078
    is probably a misprint of 0.078.
    """
    bs = list(b_values)
    with paper_style():
        fig, axes = plt.subplots(1, len(bs), figsize=(6.4 * len(bs), 4.8), squeeze=False)
        for ax, b in zip(axes[0], bs):
            cs = np.logspace(np.log10(c_min), np.log10(c_max_over_b * float(b)), n)
            curves = [monster_curve(a, b, cs, dps=dps), monster_curve(a, b, -cs, dps=dps)]
            tag = " (caption)" if b == "0.0078" else (" (Table 1)" if b == "0.078" else "")
            plot_monster_curves(curves, ax, title=rf"$a = {a}$, $b = {b}${tag}, "
                                rf"$ab = {float(a) * float(b):.3g}$")
        fig.tight_layout()
    return fig


# ============================================================================================
# Recipes of the paper's figures (one Figure each) and notebook display helpers
# ============================================================================================
#: The two surfaces of Fig. 3 (racket of Table 1, b = 0.06): twist possible / impossible.
FIG3_POSSIBLE = (Parameters("12.54", "0.06", "-1e-3"), "0.3")
FIG3_IMPOSSIBLE = (Parameters("12.54", "0.06", "0.01"), "0.05")


def fig2(*, a: float = 12.0, b: float = 0.05) -> Figure:
    """Fig. 2: the reduced phase space (``a = 12``, ``b = 0.05`` as in the caption)."""
    return _figure_of(plot_phase_space(a, b))


def fig3(*, n_samples: int = 160) -> Figure:
    r"""Fig. 3: the Riemann surface of :math:`\omega`, twist possible (:math:`\delta`, ``c < 0``,
    ``u = 0.3``) and impossible (:math:`\tilde\delta`, ``c > 0``, ``u = 0.05``)."""
    (p1, u1), (p2, u2) = FIG3_POSSIBLE, FIG3_IMPOSSIBLE
    with paper_style():
        fig, axes = plt.subplots(1, 2, figsize=(11.5, 8.6))
        plot_riemann_surface(p1, u1, axes[0], title=r"twist possible: $|\beta| < u$, "
                             r"cycle $\delta$", n_samples=n_samples)
        plot_riemann_surface(p2, u2, axes[1], title=r"twist impossible: $u < |\beta|$, "
                             r"cycle $\tilde{\delta}$", n_samples=n_samples)
        fig.tight_layout()
    return fig


def fig3_3d(*, n: int = 61) -> Figure:
    r"""Companion of Fig. 3: :math:`\mathrm{Re}\,y` and :math:`\mathrm{Im}\,y` over the
    :math:`x`-plane on both sheets (the possible case of :func:`fig3`)."""
    p = FIG3_POSSIBLE[0]
    with paper_style():
        fig = plt.figure(figsize=(13.0, 5.6))
        for k, part in enumerate(("re", "im")):
            ax = fig.add_subplot(1, 2, k + 1, projection="3d")
            plot_sheets_3d(p, part, ax, n=n)  # type: ignore[arg-type]
            ax.set_title(("Re" if part == "re" else "Im") + r"$\,y$: upper sheet (blue), "
                         "lower (orange)", fontsize=11)
        fig.subplots_adjust(left=0.02, right=0.96, wspace=0.12)
    return fig


def fig3_domain(*, n: int = 300) -> Figure:
    r"""Companion of Fig. 3: domain colouring of :math:`y` on the upper and lower sheets
    (the impossible case of :func:`fig3`, :math:`\beta < 0`)."""
    p = FIG3_IMPOSSIBLE[0]
    with paper_style():
        fig, axes = plt.subplots(2, 1, figsize=(7.5, 8.4))
        plot_domain_coloring(p, UPPER, axes[0], n=n)
        plot_domain_coloring(p, LOWER, axes[1], n=n)
        fig.tight_layout()
    return fig


def fig7(*, n: int = 300, levels: int = 16) -> Figure:
    """Fig. 7: the twist map and its zoom (racket, ``a = 12.54``, ``b = 0.06``)."""
    return plot_fig7(n=n, levels=levels)


def _figure_of(ax: Axes) -> Figure:
    fig = ax.figure
    assert isinstance(fig, Figure)
    with paper_style():
        fig.tight_layout()
    return fig


#: name -> recipe returning a :class:`~matplotlib.figure.Figure` (the files written by
#: ``riemann-tre figures`` are named after the keys).
FIGURES: dict[str, Callable[..., Figure]] = {
    "fig2": fig2,
    "fig3": fig3,
    "fig3_3d": fig3_3d,
    "fig3_domain": fig3_domain,
    "fig7": fig7,
    "fig8": fig8,
    "fig_dzhanibekov": fig_dzhanibekov,
    "fig9": fig9,
    "fig10": fig10,
}


def figure_png(fig: Figure, *, dpi: int = 110) -> bytes:
    """PNG bytes of ``fig`` (deterministic, as :func:`save_figure`)."""
    import io

    buf = io.BytesIO()
    with plt.rc_context({"svg.hashsalt": "riemann_tre"}):
        fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None},
                    bbox_inches="tight")
    return buf.getvalue()


class FigureView:
    """A figure for rich display: Jupyter shows it through :meth:`_repr_png_`, once,
    whatever the matplotlib backend (the figure is detached from pyplot)."""

    def __init__(self, fig: Figure, dpi: int = 110) -> None:
        self.figure = fig
        self.dpi = dpi
        plt.close(fig)

    def _repr_png_(self) -> bytes:
        return figure_png(self.figure, dpi=self.dpi)

    def __repr__(self) -> str:
        return f"<FigureView of {self.figure!r}>"


def show(fig: Figure | Axes, dpi: int = 110) -> FigureView:
    """Wrap a figure (or the figure of an axes) for display in a notebook: the last expression
    of a cell ``show(fig)`` renders it as PNG, exactly once."""
    f = fig.figure if isinstance(fig, Axes) else fig
    assert isinstance(f, Figure)
    return FigureView(f, dpi)


class SurfaceView:
    r"""The Riemann surface of Fig. 3 for given parameters and ``u``, for rich display.

    ``SurfaceView(p, u)`` as the last expression of a notebook cell shows
    :func:`plot_riemann_surface` (``_repr_png_``); :meth:`figure` returns a fresh Figure.

    Examples
    --------
    >>> v = SurfaceView(Parameters("12.54", "0.06", "-1e-3"), "0.3")
    >>> v._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
    True
    """

    def __init__(self, p: Parameters, u: Any, *,
                 orientation: Literal["vertical", "horizontal"] = "horizontal",
                 dpi: int = 90) -> None:
        self.params = p
        self.u = u
        self.orientation: Literal["vertical", "horizontal"] = orientation
        self.dpi = dpi

    def figure(self) -> Figure:
        ax = plot_riemann_surface(self.params, self.u, orientation=self.orientation)
        return _figure_of(ax)

    def _repr_png_(self) -> bytes:
        fig = self.figure()
        try:
            return figure_png(fig, dpi=self.dpi)
        finally:
            plt.close(fig)

    def __repr__(self) -> str:
        return f"SurfaceView({self.params}, u={self.u})"


class ResultView:
    """HTML display of a :class:`~riemann_tre.core.result.Result` (value, error, digits, method)."""

    def __init__(self, result: Any, label: str | None = None) -> None:
        self.result = result
        self.label = label

    def _repr_html_(self) -> str:
        import html

        import mpmath

        r = self.result
        kind = "rigorous bound" if r.rigorous else "estimate"
        rows = [("value", mpmath.nstr(r.value, r.dps)), ("error", f"{mpmath.nstr(r.error, 3)}"
                                                         f" ({kind})"),
                ("digits", str(r.digits)), ("method", r.method)]
        head = f"<caption>{html.escape(self.label)}</caption>" if self.label else ""
        body = "".join(f"<tr><th style='text-align:left'>{k}</th><td><code>{html.escape(v)}"
                       f"</code></td></tr>" for k, v in rows)
        return f"<table>{head}{body}</table>"

    def __repr__(self) -> str:
        return (f"{self.label}: " if self.label else "") + str(self.result)


def show_result(result: Any, label: str | None = None) -> ResultView:
    """Wrap a :class:`~riemann_tre.core.result.Result` for an HTML table in a notebook."""
    return ResultView(result, label)

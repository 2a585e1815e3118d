r"""Pictures of the Riemann surface of :math:`\omega` (Fig. 3); its companions (maps of
:math:`y` over the :math:`x`-plane) are in :mod:`riemann_tre.figures.maps`.

* :func:`plot_riemann_surface`: the two sheets in perspective with the branch points, the cuts,
  the cycle :math:`\delta` or :math:`\tilde\delta` through ``u`` and the path :math:`\gamma`;
  :func:`surface_figure`: the two panels of Fig. 3 (twist possible / impossible).

They use the sheet and cut convention of :mod:`riemann_tre.geometry.curve`
(:func:`~riemann_tre.geometry.curve.principal_y_array`,
:func:`~riemann_tre.geometry.curve.cuts`) and the monotone display coordinate
:class:`~riemann_tre.figures.display.DisplayScale` (not to scale; the topology is exact).

Every artist that a test or a user may want to find carries a ``gid``, e.g.
``"branch-point:alpha:upper"``, ``"cut:0-beta:lower"``, ``"cycle:delta:upper:0"``,
``"gamma"``, ``"u-marker"``, ``"pole:upper"``, ``"sheet:upper"``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Polygon
from matplotlib.transforms import Bbox

from riemann_tre.core.errors import DomainError, ParameterError
from riemann_tre.core.precision import working_dps
from riemann_tre.figures.display import BRANCH_LABELS, SHEET_NAMES, DisplayScale, cut_spans
from riemann_tre.figures.style import (
    BLUE,
    COLUMN,
    FULL,
    OKABE_ITO,
    RED,
    label_panels,
    new_axes,
    new_figure,
    paper_style,
    tex_number,
)
from riemann_tre.geometry.curve import LOWER, UPPER
from riemann_tre.geometry.cycles import Chain, delta, delta_tilde, gamma
from riemann_tre.geometry.params import Parameters
from riemann_tre.geometry.paths import Arc

__all__ = ["plot_riemann_surface", "surface_figure"]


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


_SHEET_NAME = SHEET_NAMES
_FACE = {UPPER: "#F2F6FA", LOWER: "#E9E9E9"}
_BP_LABEL = BRANCH_LABELS


def _as_complex(z: Any) -> complex:
    return complex(z)


def _sample_piece(piece: Any, n: int) -> np.ndarray:
    return np.array([_as_complex(z) for z in piece.sample(n)])


def _display_piece(piece: Any, scale: DisplayScale, n: int,
                   stretch: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Display coordinates of a path piece.

    An arc centred on the real axis is drawn as the arc of the ellipse through the display
    images of its two real-axis points, at the same angles, its imaginary semi-axis
    ``stretch`` times its real one, so that it crosses the real axis (and the cuts) exactly
    where the true arc does; other pieces are mapped pointwise (imaginary parts times
    ``stretch``).
    """
    if isinstance(piece, Arc) and complex(piece.center).imag == 0:
        c0, rho = complex(piece.center).real, float(piece.radius)
        lo, hi = float(scale(c0 - rho)), float(scale(c0 + rho))
        turns = np.linspace(float(piece.start), float(piece.stop), n + 1)
        ang = 2 * np.pi * turns
        return (0.5 * (lo + hi) + 0.5 * (hi - lo) * np.cos(ang),
                stretch * 0.5 * (hi - lo) * np.sin(ang))
    dre, dim = scale.complex(_sample_piece(piece, n))
    return dre, stretch * dim


def _scale_of(p: Parameters, u: Any) -> DisplayScale:
    """The display scale of a surface picture: landmarks alpha, beta, 0, 1 and -u, u."""
    uf = float(u)
    return DisplayScale.from_points([float(p.alpha), float(p.beta), 0.0, 1.0, -uf, uf])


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
    half_width: float | None = None,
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
    :class:`~riemann_tre.figures.display.DisplayScale` (landmarks one unit apart, asinh-like in
    between), so that all four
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
    half_width : float, optional
        Half the width of the drawn sheets in display units (default: room for the cycle and
        its label); :func:`surface_figure` gives both panels the same.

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
        own = ax is None
        ax = _draw_surface(p, u, ax, orientation, title, show_values, n_samples, half_width)
        if own:
            _fit_height(ax)
        return ax


def _fit_height(ax: Axes) -> None:
    """Make a picture's own figure as tall as its contents at its width (the sheets are drawn
    to scale with equal aspect, so their height follows from the width; no empty bands)."""
    fig = ax.figure
    assert isinstance(fig, Figure)
    fig.draw_without_rendering()
    canvas: Any = fig.canvas
    bb = ax.get_tightbbox(canvas.get_renderer())
    if bb is None:
        return
    fig.set_figheight(bb.height / fig.dpi + 0.12)


#: How much taller than round the cycle is drawn (its imaginary extent, in display units, over
#: its real one) in each layout: the horizontal layout's perspective squashes the imaginary
#: direction to 0.4, and the labels of the branch points inside the cycle need room there.
_LOOP_STRETCH = {"vertical": 1.0, "horizontal": 1.6}


def _natural_half_width(scale: DisplayScale, u: float, orientation: str = "vertical") -> float:
    # room for the cycle and its label
    stretch = _LOOP_STRETCH[orientation]
    return max(1.7, 0.85 * float(scale(u) - scale(-u))) * (1 + stretch) / 2


def _draw_surface(p: Parameters, u: Any, ax: Axes | None, orientation: str,
                  title: str | None, show_values: bool, n_samples: int,
                  half_width: float | None) -> Axes:
    with working_dps(30):
        uf = float(u)
        if not 0 < uf < 1:
            raise DomainError(f"u must satisfy 0 < u < 1, got u = {u}")
        alpha, beta = float(p.alpha), float(p.beta)
        chain, cname = _cycle_for(p, u)
        parts = chain.sheeted(p)
        gparts = gamma(p, u).sheeted(p)
        separatrix = p.regime == "separatrix"
        scale = _scale_of(p, u)
        stretch = _LOOP_STRETCH[orientation]
        cyc = [(_display_piece(s.piece, scale, n_samples, stretch), s.sheet) for s in parts]
        gam = [(_display_piece(s.piece, scale, 8, stretch), s.sheet) for s in gparts]

    d_alpha, d_one = float(scale(alpha)), float(scale(1.0))
    d_lo, d_hi = d_alpha - 0.9, d_one + 0.9
    W = (_natural_half_width(scale, uf, orientation) if half_width is None
         else float(half_width))
    if orientation == "vertical":
        e_re, e_im = (0.0, 1.0), (-0.62, -0.26)
        width = 2 * W * abs(e_im[0])
        origin = {UPPER: (0.0, 0.0), LOWER: (width + 0.9, 0.0)}
        figsize = (COLUMN, 0.36 * (d_hi - d_lo) + 1.3)
    else:
        e_re, e_im = (1.0, 0.0), (0.30, 0.40)
        height = 2 * W * e_im[1]
        origin = {UPPER: (0.0, height + 0.9), LOWER: (0.0, 0.0)}
        figsize = (COLUMN, 0.42 * (2 * W * e_im[1] * 2 + 0.9) + 1.2)
    proj = _Projector(e_re, e_im, origin)
    ax = new_axes(ax, figsize)
    z_sheet = {UPPER: 20, LOWER: 2}  # the upper sheet's layer is in front
    placer = _LabelPlacer()
    ax.add_artist(placer)
    vertical = orientation == "vertical"

    bps: list[tuple[str, float]] = [("alpha", alpha), ("one", 1.0)]
    bps += [] if separatrix else [("beta", beta), ("zero", 0.0)]

    for sheet in (LOWER, UPPER):
        z = z_sheet[sheet]
        name = _SHEET_NAME[sheet]
        corners = np.array([[d_lo, -W], [d_hi, -W], [d_hi, W], [d_lo, W]])
        X, Y = proj(corners[:, 0], corners[:, 1], sheet)
        face = _FACE[sheet]
        poly = Polygon(np.column_stack([X, Y]), closed=True, facecolor=face, edgecolor="0.35",
                       linewidth=0.9, alpha=0.97, zorder=z)
        poly.set_gid(f"sheet:{name}")
        ax.add_patch(poly)
        placer.sheets[sheet] = poly
        # real axis
        X, Y = proj([d_lo, d_hi], [0, 0], sheet)
        ax.plot(X, Y, color="0.6", lw=0.6, zorder=z + 1)
        # cuts: [0, beta] and the rays beyond alpha and 1 (to the edge of the drawn sheet)
        for cid, a0, a1 in cut_spans(p, scale, d_lo, d_hi):
            X, Y = proj([a0, a1], [0, 0], sheet)
            (ln,) = ax.plot(X, Y, color="k", lw=2.6, solid_capstyle="butt", zorder=z + 2)
            ln.set_gid(f"cut:{cid}:{name}")
            placer.obstacles.append(ln)
        # sheet label, beyond the top end of the real axis
        if orientation == "vertical":
            lx, ly = proj(d_hi + 0.3, 0.0, sheet)
            ha, va = "center", "bottom"
        else:
            lx, ly = proj(d_lo - 0.15, 0.0, sheet)
            ha, va = "right", "center"
        # two short lines: the label stays narrower than the sheet, whatever (a, b, c)
        label = ("upper sheet\n$y = Y(x)$" if sheet == UPPER else "lower sheet\n$y = -Y(x)$")
        t = ax.text(float(lx), float(ly), label, fontsize=7, color="0.2", zorder=z + 6,
                    ha=ha, va=va, multialignment="center", linespacing=1.1)
        t.set_gid(f"label:sheet:{name}")
        placer.obstacles.append(t)

    # dashed connectors: each cut's ends are glued across the sheets
    ends = [d_alpha, d_one] + ([] if separatrix else [float(scale(beta)), float(scale(0.0))])
    for k, dpos in enumerate(ends):
        X0, Y0 = proj(dpos, 0, UPPER)
        X1, Y1 = proj(dpos, 0, LOWER)
        (ln,) = ax.plot([float(X0), float(X1)], [float(Y0), float(Y1)], ls=(0, (3, 3)),
                        color="0.45", lw=0.8, zorder=z_sheet[LOWER] + 10)
        ln.set_gid(f"connector:{k}")
        placer.obstacles.append(ln)

    # branch points, labels, pole
    for sheet in (LOWER, UPPER):
        z = z_sheet[sheet]
        name = _SHEET_NAME[sheet]
        for key, val in bps:
            X, Y = proj(scale(val), 0.0, sheet)
            (m,) = ax.plot([float(X)], [float(Y)], "o", color="k", ms=4, zorder=z + 5)
            m.set_gid(f"branch-point:{key}:{name}")
            placer.obstacles.append(m)
            off = _label_offset(orientation, sheet)
            t = ax.annotate(_BP_LABEL[key], (float(X), float(Y)), xytext=off,
                            textcoords="offset points", fontsize=9, zorder=z + 6,
                            ha="center", va="center", bbox=_label_box(sheet))
            t.set_gid(f"label:{key}:{name}")
            placer.add(t, sheet, [((float(X), float(Y)), o)
                                  for o in _around(off, vertical, along=False)], rank=2)
        if separatrix:
            X, Y = proj(scale(0.0), 0.0, sheet)
            (m,) = ax.plot([float(X)], [float(Y)], marker="*", color=OKABE_ITO["purple"], ms=8,
                           mec="k", mew=0.5, ls="none", zorder=z + 5)
            m.set_gid(f"pole:{name}")
            placer.obstacles.append(m)
            t = ax.annotate("pole", (float(X), float(Y)), xytext=(10, 6),
                            textcoords="offset points", fontsize=7, zorder=z + 6,
                            ha="center", va="center", bbox=_label_box(sheet))
            t.set_gid(f"label:pole:{name}")
            placer.add(t, sheet, [((float(X), float(Y)), (sx * 11.0, sy * 7.0))
                                  for sx in (1, -1) for sy in (1, -1)], rank=3)

    # the cycle, part by part on its sheet: solid on the upper sheet, dashed on the lower, a
    # ring where it changes sheet (on a cut)
    cyc_label = r"$\delta$" if cname == "delta" else r"$\widetilde{\delta}$"
    for j, ((dre, dim), sheet) in enumerate(cyc):
        name = _SHEET_NAME[sheet]
        X, Y = proj(dre, dim, sheet)
        (ln,) = ax.plot(X, Y, color=RED, lw=1.4, zorder=z_sheet[sheet] + 3,
                        ls="-" if sheet == UPPER else (0, (3, 1.5)))
        ln.set_gid(f"cycle:{cname}:{name}:{j}")
        placer.obstacles.append(ln)
        arrow = _arrow(ax, X, Y, RED, z_sheet[sheet] + 3)
        if arrow is not None:
            placer.obstacles.append(arrow)
        if j > 0 and cyc[j - 1][1] != sheet:  # the change of sheet, marked on both sheets
            for sh in (UPPER, LOWER):
                Xc, Yc = proj(dre[0], dim[0], sh)
                (mk,) = ax.plot([float(Xc)], [float(Yc)], "o", mfc="white", mec=RED, mew=1.0,
                                ms=4.5, zorder=z_sheet[sh] + 5)
                mk.set_gid(f"sheet-change:{_SHEET_NAME[sh]}:{j}")
                placer.obstacles.append(mk)
    # label the cycle at its point of largest Im x on each sheet it visits
    for sheet in (UPPER, LOWER):
        on = [(dre, dim) for (dre, dim), s in cyc if s == sheet]
        if not on:
            continue
        dre = np.concatenate([d for d, _ in on])
        dim = np.concatenate([e for _, e in on])
        # horizontal: the lower sheet's far side lies under the upper sheet, so its label
        # goes at the left end of the loop (smallest Re x), to the left
        near = orientation == "horizontal" and sheet == LOWER
        i = int(np.argmin(dre) if near else np.argmax(dim))
        X, Y = proj(dre[i], dim[i], sheet)
        off = (-9, 0) if orientation == "vertical" else ((-7, 0) if near else (0, 8))
        t = ax.annotate(cyc_label, (float(X), float(Y)), xytext=off,
                        textcoords="offset points", color=RED, fontsize=10,
                        ha="center", va="center", zorder=z_sheet[sheet] + 6)
        t.set_gid(f"label:{cname}" + ("" if sheet == UPPER else ":lower"))
        # elsewhere on the loop if that place is taken: its extreme points, outwards
        Xs, Ys = proj(dre, dim, sheet)
        cx, cy = float(np.mean(Xs)), float(np.mean(Ys))
        spots = [(float(X), float(Y))] + [(float(Xs[k]), float(Ys[k])) for k in
                                          (int(np.argmax(Ys)), int(np.argmin(Ys)),
                                           int(np.argmin(Xs)), int(np.argmax(Xs)))]
        cands: list[Any] = [((float(X), float(Y)), off)]
        for r in (8.0, 11.0):
            for sx, sy in spots:
                vx, vy = sx - cx, sy - cy
                nv = float(np.hypot(vx, vy)) or 1.0
                cands.append(((sx, sy), (r * vx / nv, r * vy / nv)))
        placer.add(t, sheet, cands, rank=0)

    # gamma from u to 1, and u
    for (dre, dim), sheet in gam:
        X, Y = proj(dre, dim, sheet)
        (ln,) = ax.plot(X, Y, color=BLUE, lw=2.4, zorder=z_sheet[sheet] + 4,
                        solid_capstyle="round")
        ln.set_gid("gamma")
        placer.obstacles.append(ln)
        mid = (0.5 * float(X[0] + X[-1]), 0.5 * float(Y[0] + Y[-1]))
        off = (-8.0, 0.0) if vertical else (0.0, -8.0)
        t = ax.annotate(r"$\gamma$", mid, xytext=off,
                        textcoords="offset points", color="k", fontsize=10,
                        zorder=z_sheet[sheet] + 6, ha="center", va="center")
        t.set_gid("label:gamma")
        placer.add(t, sheet, [(mid, o) for o in _around(off, vertical, along=False)], rank=1)
    X, Y = proj(scale(uf), 0.0, UPPER)
    (m,) = ax.plot([float(X)], [float(Y)], marker="x", color="k", ms=6, mew=1.5, ls="none",
                   zorder=z_sheet[UPPER] + 7)
    m.set_gid("u-marker")
    placer.obstacles.append(m)
    off = (-8.0, 0.0) if vertical else (0.0, -9.0)
    t = ax.annotate(r"$u$", (float(X), float(Y)), xytext=off,
                    textcoords="offset points", fontsize=9, zorder=z_sheet[UPPER] + 7,
                    ha="center", va="center")
    t.set_gid("label:u")
    placer.add(t, UPPER, [((float(X), float(Y)), o)
                          for o in _around(off, vertical, along=False)], rank=1)

    if show_values:
        tn = tex_number
        txt = (rf"$a = {tn(p.a_in)},\ b = {tn(p.b_in)},\ c = {tn(p.c_in)}$" + "\n"
               + rf"$\alpha = {tn(alpha)},\ \beta = {tn(beta)},\ u = {tn(uf)}$"
               + "\n(real axis on a monotone display scale, not to scale)")
        # a footer under the axes, at the same height in every panel
        t = ax.annotate(txt, (0.5, 0.0), xycoords="axes fraction", xytext=(0, -2),
                        textcoords="offset points", ha="center", va="top", fontsize=7,
                        linespacing=1.25, annotation_clip=False)
        t.set_gid("footer")
        placer.obstacles.append(t)
    if title is not None:
        ax.set_title(title)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.autoscale_view()
    return ax


def _label_box(sheet: int) -> dict[str, Any]:
    """A box in the sheet's own colour behind a label: no edge or cut runs through it."""
    return {"boxstyle": "round,pad=0.08", "fc": _FACE[sheet], "ec": "none", "alpha": 0.9}


def _label_offset(orientation: str, sheet: int) -> tuple[float, float]:
    # on the side away from the dashed connectors (which leave the upper sheet from behind it)
    if orientation == "vertical":
        return (9.0, 0.0)
    return (0.0, 9.0) if sheet == UPPER else (0.0, -9.0)


def _arrow(ax: Axes, X: np.ndarray, Y: np.ndarray, color: str, z: float) -> Any:
    n = len(X)
    if n < 4:
        return None
    i = n // 2
    a = ax.annotate("", xy=(float(X[i + 1]), float(Y[i + 1])), xytext=(float(X[i - 1]),
                    float(Y[i - 1])), arrowprops={"arrowstyle": "-|>", "color": color,
                                                  "lw": 1.0, "mutation_scale": 9}, zorder=z)
    a.set_gid("cycle-arrow")
    return a


def _around(off: tuple[float, float], vertical: bool, *, along: bool) -> list[tuple[float,
                                                                                    float]]:
    """Offsets (points) to try for a label whose preferred offset is ``off``: that one, the
    opposite side, then the diagonals and farther out, never along the real axis (the cuts
    and the other branch points lie there) unless ``along``."""
    r = float(np.hypot(*off)) or 9.0
    ux, uy = off[0] / r, off[1] / r  # across the axis
    ax_dir = (0.0, 1.0) if vertical else (1.0, 0.0)  # along the axis
    out: list[tuple[float, float]] = []
    for rr in (r, r + 4.0, r + 8.0):
        for side in (1.0, -1.0):
            out.append((side * ux * rr, side * uy * rr))
        for side in (1.0, -1.0):
            for slide in (1.0, -1.0):
                out.append((side * ux * rr * 0.8 + slide * ax_dir[0] * rr * 0.8,
                            side * uy * rr * 0.8 + slide * ax_dir[1] * rr * 0.8))
        if along:
            out += [(ax_dir[0] * rr, ax_dir[1] * rr), (-ax_dir[0] * rr, -ax_dir[1] * rr)]
    return out


class _LabelPlacer(Artist):
    """Places the labels of one surface picture where nothing else is drawn, at draw time.

    Each label has candidate places (an anchor in data coordinates and an offset in points,
    the preferred first). At every draw whose transform differs from the last, the labels are
    placed in the order of their ``rank``: a place is taken when the label's box (its text's
    box, padded by its background box and 1 pt) lies wholly on its sheet and meets none of
    the obstacles drawn above that sheet (curves and markers: the cycle and its arrows, the
    cuts, gamma, the connectors, the branch points, the sheet-change rings, the ``u`` cross,
    texts) nor a label placed before; when no place is free, the one meeting the fewest.
    The renderer's own boxes and matplotlib's path-box intersection decide.
    """

    def __init__(self) -> None:
        super().__init__()
        self.set_in_layout(False)
        self.set_zorder(-1e9)  # drawn first: the labels are in place when they are drawn
        self.sheets: dict[int, Any] = {}
        self.obstacles: list[Any] = []
        self._labels: list[tuple[int, Any, int, list[Any]]] = []
        self._key: Any = None

    def add(self, text: Any, sheet: int, candidates: list[Any], *, rank: int) -> None:
        self._labels.append((rank, text, sheet, candidates))

    def get_window_extent(self, renderer: Any = None) -> Bbox:
        return Bbox.null()

    def draw(self, renderer: Any) -> None:
        if self.get_visible():
            self.place(renderer)

    def place(self, renderer: Any) -> None:
        ax = self.axes
        if ax is None or not self._labels:
            return
        key = (ax.transData.get_matrix().tobytes(), renderer.points_to_pixels(1.0),
               ax.bbox.bounds)
        if key == self._key:
            return
        self._key = key
        pad = renderer.points_to_pixels(1.0)
        sheet_paths = {sh: poly.get_transform().transform_path(poly.get_path())
                       for sh, poly in self.sheets.items()}
        obstacles = [(o.get_zorder(), self._shape(o, renderer)) for o in self.obstacles]
        placed: list[Bbox] = []
        for _, text, sheet, cands in sorted(self._labels, key=lambda item: item[0]):
            floor = self.sheets[sheet].get_zorder() if sheet in self.sheets else -np.inf
            best, best_hits = None, np.inf
            for xy, off in cands:
                text.xy, text.xyann = xy, off
                box = self._box(text, renderer, pad)
                hits = sum(self._meets(shape, box) for z, shape in obstacles if z > floor)
                hits += sum(box.overlaps(b) for b in placed)
                if sheet in sheet_paths:
                    corners = [[box.x0, box.y0], [box.x1, box.y0], [box.x0, box.y1],
                               [box.x1, box.y1]]
                    hits += int(4 - sheet_paths[sheet].contains_points(corners).sum())
                if hits < best_hits:
                    best, best_hits = (xy, off), hits
                if hits == 0:
                    break
            assert best is not None
            text.xy, text.xyann = best
            placed.append(self._box(text, renderer, pad))

    @staticmethod
    def _box(text: Any, renderer: Any, pad: float) -> Bbox:
        bb = text.get_window_extent(renderer)
        patch = text.get_bbox_patch()
        extra = pad + (renderer.points_to_pixels(0.08 * text.get_fontsize())
                       if patch is not None else 0.0)
        return Bbox.from_extents(bb.x0 - extra, bb.y0 - extra, bb.x1 + extra, bb.y1 + extra)

    @staticmethod
    def _shape(artist: Any, renderer: Any) -> Any:
        from matplotlib.lines import Line2D

        if isinstance(artist, Line2D):
            path = artist.get_transform().transform_path(artist.get_path())
            if artist.get_marker() not in (None, "None", "none", ""):
                half = renderer.points_to_pixels(artist.get_markersize()) / 2
                x, y = (float(v) for v in np.asarray(path.vertices)[0])
                return Bbox.from_extents(x - half, y - half, x + half, y + half)
            return (path, renderer.points_to_pixels(artist.get_linewidth()) / 2)
        return artist.get_window_extent(renderer)

    @staticmethod
    def _meets(shape: Any, box: Bbox) -> bool:
        if isinstance(shape, Bbox):
            return bool(shape.overlaps(box))
        path, half = shape
        grown = Bbox.from_extents(box.x0 - half, box.y0 - half, box.x1 + half, box.y1 + half)
        return bool(path.intersects_bbox(grown, filled=False))


def surface_figure(
    p_possible: Parameters,
    p_impossible: Parameters,
    u_possible: Any,
    u_impossible: Any,
    orientation: Literal["vertical", "horizontal"] = "vertical",
    *,
    n_samples: int = 160,
) -> Figure:
    r"""The two panels of Fig. 3: the surface where the twist is possible
    (:math:`|\beta| < u`, the cycle :math:`\delta` around :math:`\beta` and 0, whose period is
    the residue :math:`2\pi i\,k` of Eq. (5)) and where it is impossible (:math:`u < |\beta|`,
    ``c > 0``, the cycle :math:`\tilde\delta` around 0 only, with zero period), each drawn by
    :func:`plot_riemann_surface`.

    Examples
    --------
    >>> from riemann_tre.geometry.params import Parameters
    >>> fig = surface_figure(Parameters("12.54", "0.06", "-1e-3"), Parameters("12.54", "0.06",
    ...                      "0.01"), "0.3", "0.05", n_samples=20)
    >>> for ax in fig.axes:
    ...     print(ax.get_title(loc="left"))
    (a)  twist possible: $|\beta| < u$, cycle $\delta$
    (b)  twist impossible: $u < |\beta|$, cycle $\widetilde{\delta}$
    """
    with paper_style():
        if orientation == "vertical":
            fig = new_figure((FULL, 4.6))
            axes = fig.subplots(1, 2)
        else:
            fig = new_figure((COLUMN, 5.6))
            axes = fig.subplots(2, 1)
        W = max(_natural_half_width(_scale_of(p, u), float(u), orientation)
                for p, u in ((p_possible, u_possible), (p_impossible, u_impossible)))
        plot_riemann_surface(p_possible, u_possible, axes[0], orientation,
                             title=r"twist possible: $|\beta| < u$, cycle $\delta$",
                             n_samples=n_samples, half_width=W)
        plot_riemann_surface(p_impossible, u_impossible, axes[1], orientation,
                             title=r"twist impossible: $u < |\beta|$, cycle $\widetilde{\delta}$",
                             n_samples=n_samples, half_width=W)
        _same_scale(axes)
        label_panels(axes)
    return fig


def _same_scale(axes: Any) -> None:
    """Give the panels the same data spans (centred on their own pictures), so that the sheets
    are drawn at the same size in each."""
    boxes = [ax.dataLim for ax in axes]
    w = max(b.width for b in boxes) * 1.04
    h = max(b.height for b in boxes) * 1.04
    for ax, b in zip(axes, boxes):
        ax.set_xlim(b.x0 + b.width / 2 - w / 2, b.x0 + b.width / 2 + w / 2)
        ax.set_ylim(b.y0 + b.height / 2 - h / 2, b.y0 + b.height / 2 + h / 2)

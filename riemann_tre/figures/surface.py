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
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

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
        return _draw_surface(p, u, ax, orientation, title, show_values, n_samples, half_width)


def _natural_half_width(scale: DisplayScale, u: float) -> float:
    return max(1.7, 0.85 * float(scale(u) - scale(-u)))  # room for the cycle's label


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
        cyc = [(_display_piece(s.piece, scale, n_samples), s.sheet) for s in parts]
        gam = [(_display_piece(s.piece, scale, 8), s.sheet) for s in gparts]

    d_alpha, d_one = float(scale(alpha)), float(scale(1.0))
    d_lo, d_hi = d_alpha - 0.9, d_one + 0.9
    W = _natural_half_width(scale, uf) if half_width is None else float(half_width)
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
        # real axis
        X, Y = proj([d_lo, d_hi], [0, 0], sheet)
        ax.plot(X, Y, color="0.6", lw=0.6, zorder=z + 1)
        # cuts: [0, beta] and the rays beyond alpha and 1 (to the edge of the drawn sheet)
        for cid, a0, a1 in cut_spans(p, scale, d_lo, d_hi):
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
        # two short lines: the label stays narrower than the sheet, whatever (a, b, c)
        label = ("upper sheet\n$y = Y(x)$" if sheet == UPPER else "lower sheet\n$y = -Y(x)$")
        t = ax.text(float(lx), float(ly), label, fontsize=7, color="0.2", zorder=z + 6,
                    ha=ha, va=va, multialignment="center", linespacing=1.1)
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
            (m,) = ax.plot([float(X)], [float(Y)], "o", color="k", ms=4, zorder=z + 5)
            m.set_gid(f"branch-point:{key}:{name}")
            off = _label_offset(orientation, sheet)
            t = ax.annotate(_BP_LABEL[key], (float(X), float(Y)), xytext=off,
                            textcoords="offset points", fontsize=9, zorder=z + 6,
                            ha="center", va="center", bbox=_label_box(sheet))
            t.set_gid(f"label:{key}:{name}")
        if separatrix:
            X, Y = proj(scale(0.0), 0.0, sheet)
            (m,) = ax.plot([float(X)], [float(Y)], marker="*", color=OKABE_ITO["purple"], ms=8,
                           mec="k", mew=0.5, ls="none", zorder=z + 5)
            m.set_gid(f"pole:{name}")
            t = ax.annotate("pole", (float(X), float(Y)), xytext=(8, 5),
                            textcoords="offset points", fontsize=7, zorder=z + 6,
                            bbox=_label_box(sheet))
            t.set_gid(f"label:pole:{name}")

    # the cycle, part by part on its sheet: solid on the upper sheet, dashed on the lower, a
    # ring where it changes sheet (on a cut)
    cyc_label = r"$\delta$" if cname == "delta" else r"$\widetilde{\delta}$"
    for j, ((dre, dim), sheet) in enumerate(cyc):
        name = _SHEET_NAME[sheet]
        X, Y = proj(dre, dim, sheet)
        (ln,) = ax.plot(X, Y, color=RED, lw=1.4, zorder=z_sheet[sheet] + 3,
                        ls="-" if sheet == UPPER else (0, (3, 1.5)))
        ln.set_gid(f"cycle:{cname}:{name}:{j}")
        _arrow(ax, X, Y, RED, z_sheet[sheet] + 3)
        if j > 0 and cyc[j - 1][1] != sheet:  # the change of sheet, marked on both sheets
            for sh in (UPPER, LOWER):
                Xc, Yc = proj(dre[0], dim[0], sh)
                (mk,) = ax.plot([float(Xc)], [float(Yc)], "o", mfc="white", mec=RED, mew=1.0,
                                ms=4.5, zorder=z_sheet[sh] + 5)
                mk.set_gid(f"sheet-change:{_SHEET_NAME[sh]}:{j}")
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

    # gamma from u to 1, and u
    for (dre, dim), sheet in gam:
        X, Y = proj(dre, dim, sheet)
        (ln,) = ax.plot(X, Y, color=BLUE, lw=2.4, zorder=z_sheet[sheet] + 4,
                        solid_capstyle="round")
        ln.set_gid("gamma")
        t = ax.annotate(r"$\gamma$", (0.5 * float(X[0] + X[-1]), 0.5 * float(Y[0] + Y[-1])),
                        xytext=(-8, 0) if orientation == "vertical" else (0, -8),
                        textcoords="offset points", color="k", fontsize=10,
                        zorder=z_sheet[sheet] + 6, ha="center", va="center")
        t.set_gid("label:gamma")
    X, Y = proj(scale(uf), 0.0, UPPER)
    (m,) = ax.plot([float(X)], [float(Y)], marker="x", color="k", ms=6, mew=1.5, ls="none",
                   zorder=z_sheet[UPPER] + 7)
    m.set_gid("u-marker")
    t = ax.annotate(r"$u$", (float(X), float(Y)),
                    xytext=(-8, 0) if orientation == "vertical" else (0, -9),
                    textcoords="offset points", fontsize=9, zorder=z_sheet[UPPER] + 7,
                    ha="center", va="center")
    t.set_gid("label:u")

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


def _arrow(ax: Axes, X: np.ndarray, Y: np.ndarray, color: str, z: float) -> None:
    n = len(X)
    if n < 4:
        return
    i = n // 2
    ax.annotate("", xy=(float(X[i + 1]), float(Y[i + 1])), xytext=(float(X[i - 1]),
                float(Y[i - 1])), arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.0,
                                              "mutation_scale": 9}, zorder=z)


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
        W = max(_natural_half_width(_scale_of(p, u), float(u))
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

r"""Maps of :math:`y` over the :math:`x`-plane, companions of Fig. 3: Re or Im of :math:`y` on
both sheets in 3D (:func:`plot_sheets_3d`, :func:`sheets_3d_figure`) and the domain colouring
of one sheet (:func:`plot_domain_coloring`, :func:`domain_coloring_figure`).

The values come from :func:`riemann_tre.geometry.curve.principal_y_array` (the one sheet
convention) on grids of the monotone display coordinate
:class:`~riemann_tre.figures.display.DisplayScale`; the ticks give real coordinates.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from riemann_tre.core.errors import ParameterError
from riemann_tre.figures.display import BRANCH_LABELS, SHEET_NAMES, DisplayScale, cut_spans
from riemann_tre.figures.style import (
    COLUMN,
    FULL,
    OKABE_ITO,
    label_panels,
    new_figure,
    paper_style,
    tex_number,
)
from riemann_tre.geometry.curve import LOWER, UPPER, cuts, principal_y_array
from riemann_tre.geometry.params import Parameters

__all__ = ["conformal_xi", "domain_coloring_figure", "plot_domain_coloring", "plot_sheets_3d",
           "sheet_values", "sheets_3d_figure"]

_SHEET_NAME = SHEET_NAMES
_BP_LABEL = BRANCH_LABELS
#: The sheets' colours in the 3-d maps: orange and blue, told apart in colour and in grey
#: (L* 74 and 46).
_SHEET_COLOUR = {UPPER: OKABE_ITO["orange"], LOWER: OKABE_ITO["blue"]}


def sheet_values(p: Parameters, scale: DisplayScale, dre: Any, dim: Any,
                 sheet: int) -> np.ndarray:
    """``y = sheet * Y(x)`` at the display coordinates ``(dre, dim)`` of ``scale``
    (:func:`riemann_tre.geometry.curve.principal_y_array`: the one sheet convention)."""
    return sheet * principal_y_array(p, scale.to_x(dre, dim))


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
    coordinates of :class:`~riemann_tre.figures.display.DisplayScale` (not to scale), the height is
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
            ax3 = new_figure((COLUMN, 3.0)).add_subplot(1, 1, 1, projection="3d")
        ax = ax3
        scale, dre, dim = _display_grid(p, n)
        R, I = np.meshgrid(dre, dim)
        Yu = sheet_values(p, scale, R, I, UPPER)
        val = Yu.real if part == "re" else Yu.imag
        s = float(np.nanmedian(np.abs(Yu))) or 1.0
        for sheet in (UPPER, LOWER):
            Z = np.arcsinh(sheet * val / s)
            # translucent, so that neither sheet hides the other; distinct in grey too
            # flat colours: the two sheets keep their own grey levels (L* 70 and 46)
            surf = ax3.plot_surface(R, I, Z, color=_SHEET_COLOUR[sheet], alpha=0.55,
                                    linewidth=0, antialiased=True, rstride=1, cstride=1,
                                    shade=False)
            surf.set_gid(f"surface:{_SHEET_NAME[sheet]}")
        # seams along the cuts: the values there (limit from Im x > 0), on both sheets
        spans = cut_spans(p, scale, float(dre[0]), float(dre[-1]))
        for k, (_, a0, a1) in enumerate(spans):
            dd = np.linspace(a0, a1, 60)
            eps = np.full_like(dd, 1e-9)
            yv = sheet_values(p, scale, dd, eps, UPPER)
            v = yv.real if part == "re" else yv.imag
            for sheet in (UPPER, LOWER):
                (ln,) = ax3.plot(dd, np.zeros_like(dd), np.arcsinh(sheet * v / s), color="k",
                                 lw=1.2, zorder=10)
                ln.set_gid(f"seam:{k}:{_SHEET_NAME[sheet]}")
        # the branch points are named by the ticks of Re x (no labels in the scene, where the
        # seams would cross them)
        _real_ticks(ax3, p, scale, (float(dim[0]), float(dim[-1])), labels=False)
        ax3.tick_params(labelsize=7, pad=0)
        ax3.set_xlabel(r"$\mathrm{Re}\,x$", fontsize=8, labelpad=-4)
        ax3.set_ylabel(r"$\mathrm{Im}\,x$", fontsize=8, labelpad=-4)
        lab = r"\mathrm{Re}" if part == "re" else r"\mathrm{Im}"
        ax3.set_zlabel(rf"$\mathrm{{asinh}}({lab}\,y\,/\,{tex_number(s)})$", fontsize=8,
                       labelpad=-2)
        ax3.set_title(rf"${lab}\,y$ on both sheets", fontsize=8)
    return ax


def plot_domain_coloring(
    p: Parameters,
    sheet: int = UPPER,
    ax: Axes | None = None,
    *,
    n: int = 300,
    key_ax: Axes | None = None,
) -> Axes:
    r"""Domain colouring of :math:`y` on one sheet: hue = :math:`\arg y`, brightness a smooth
    function of :math:`\log|y|` (no bands that could be mistaken for cuts), with a colour-wheel
    key and a brightness key beside the picture, over the conformal display
    :math:`x = \xi\sinh w` (:func:`conformal_xi`; :math:`|\mathrm{Im}\,w| < 1.45 < \pi/2`):
    every branch point keeps a round neighbourhood, so the colours have no sharp edges where
    there is no cut (with separate scales for Re and Im, the real axis compressed a
    hundredfold near :math:`\alpha` drew the turn of :math:`\arg y` round :math:`\alpha` as a
    vertical edge). The real axis of :math:`w` is the real axis of :math:`x` (the cuts
    lie on it), a vertical line of :math:`w` an ellipse round 0, and the top and bottom edges
    are the imaginary axis beyond :math:`\pm i\xi` (no cut there).

    Round a branch point :math:`e`, :math:`y \sim \sqrt{x - e}`: one turn of :math:`x` moves
    the hue by half a cycle, so the hue jumps by :math:`\pi` across the cut that issues from
    it (the sign of :math:`y` flips there). A cyclic hue map is not colour-blind safe; the
    drawn cuts carry the structure independently.
    """
    from matplotlib.colors import hsv_to_rgb

    if sheet not in (UPPER, LOWER):
        raise ParameterError(f"sheet must be +1 (upper) or -1 (lower), got {sheet!r}")
    with paper_style():
        if ax is None:
            fig = new_figure((COLUMN, 2.4))
            ax, key_ax = fig.subplots(1, 2, width_ratios=[3.3, 1])
        alpha, beta = float(p.alpha), float(p.beta)
        xi = conformal_xi(p)
        t = {key: float(np.arcsinh(v / xi)) for key, v in
             (("alpha", alpha), ("beta", beta), ("zero", 0.0), ("one", 1.0))}
        tre = np.linspace(t["alpha"] - 1.0, t["one"] + 1.0, n)
        tim = np.linspace(-1.45, 1.45, n) + 1.45 / n  # off the real axis (the cuts)
        W = tre[None, :] + 1j * tim[:, None]
        y = sheet * principal_y_array(p, xi * np.sinh(W))
        hue = (np.angle(y) / (2 * np.pi)) % 1.0
        ly = np.log10(np.abs(y) + 1e-300)
        med = float(np.nanmedian(ly))
        rgb = hsv_to_rgb(np.dstack([hue, np.full_like(hue, 0.85), _brightness(ly - med)]))
        im = ax.imshow(rgb, origin="lower", extent=(tre[0], tre[-1], tim[0], tim[-1]),
                       aspect="auto", interpolation="nearest")
        im.set_gid(f"domain-coloring:{_SHEET_NAME[sheet]}")
        for k, (e0, e1) in enumerate(cuts(p)):
            lo, hi = sorted((float(e0), float(e1)))
            if lo == hi:
                continue
            a0 = tre[0] if lo == -np.inf else float(np.arcsinh(lo / xi))
            a1 = tre[-1] if hi == np.inf else float(np.arcsinh(hi / xi))
            (ln,) = ax.plot([a0, a1], [0, 0], color="k", lw=1.8)
            ln.set_gid(f"cut:{k}")
        names = []
        for key in ("alpha", "beta", "zero", "one"):
            if key == "beta" and beta == 0:
                continue
            (m,) = ax.plot([t[key]], [0], "o", color="k", ms=3.5)
            m.set_gid(f"branch-point:{key}")
            names.append(key)
        ticks = [(t[k], _BP_LABEL[k]) for k in names]  # their values are in the title
        if "beta" in names and abs(t["beta"] - t["zero"]) < 0.6:  # one tick for the pair
            ticks = [(t[k], lab) for k, (_, lab) in zip(names, ticks) if k != "beta"]
            ticks = [(v, r"$\beta, 0$" if lab == "$0$" else lab) for v, lab in ticks]
        ax.set_xticks([v for v, _ in ticks], [lab for _, lab in ticks])
        ax.set_yticks([-np.pi / 4, 0.0, np.pi / 4], [r"$-\pi/4$", "$0$", r"$\pi/4$"])
        ax.set_xlim(tre[0], tre[-1])
        ax.tick_params(labelsize=7)
        ax.set_xlabel(r"$\mathrm{Re}\,w$, $x = \xi\sinh w$ (conformal, not to scale)",
                      fontsize=8)
        ax.set_ylabel(r"$\mathrm{Im}\,w$", fontsize=8)
        tn = tex_number
        ax.set_title(("upper" if sheet == UPPER else "lower")
                     + rf" sheet, $a = {tn(p.a_in)}$, $b = {tn(p.b_in)}$, $c = {tn(p.c_in)}$;"
                     + "\n" + rf"$\alpha = {tn(alpha)}$, $\beta = {tn(beta)}$, "
                     + rf"$\xi = {tn(xi)}$", fontsize=8)
        if key_ax is None:  # beside the picture
            key_ax = ax.inset_axes((1.04, 0.0, 0.3, 1.0))
        key_ax.set_axis_off()
        key_ax.set_gid("keys")
        _hue_key(key_ax)
        _brightness_key(key_ax, med)
    return ax


def conformal_xi(p: Parameters) -> float:
    r"""The length :math:`\xi` of the domain colouring's display :math:`x = \xi\sinh w`: the
    smallest nonzero :math:`|\beta|` or 1, but at least :math:`10^{-6}` (so that
    :math:`\alpha` and 1 stay within a few dozen units of 0)."""
    beta = abs(float(p.beta))
    return max(1e-6, min(1.0, beta)) if beta > 0 else 0.05


def _brightness(rel_log: Any) -> Any:
    r"""HSV value of the domain colouring: a smooth increasing function of
    :math:`\log_{10}|y|` relative to its median (no bands that could be mistaken for cuts)."""
    return 0.45 + 0.5 * (0.5 + np.arctan(rel_log) / np.pi)


def _real_ticks(ax: Any, p: Parameters, scale: DisplayScale, im_range: tuple[float, float],
                *, labels: bool = True) -> None:
    """Ticks in real coordinates on display axes: the branch points on the Re axis (named,
    with the values of alpha and beta) and round values of Im x."""
    alpha, beta = float(p.alpha), float(p.beta)
    ticks, names = [], []
    for key, val_x in [("alpha", alpha), ("beta", beta), ("zero", 0.0), ("one", 1.0)]:
        if key == "beta" and beta == 0:
            continue
        ticks.append(float(scale(val_x)))
        names.append(_BP_LABEL[key][:-1] + (rf"{{=}}{tex_number(val_x)}$"
                                            if labels and key in ("alpha", "beta") else "$"))
    order = np.argsort(ticks)
    ax.set_xticks(np.asarray(ticks)[order], list(np.asarray(names, dtype=object)[order]))
    lo, hi = im_range
    vals = [v for v in (0.01, 0.1, 1.0, 10.0, 100.0) if lo < float(scale.im(v)) < hi]
    vals = vals[-2:] if labels else vals[-1:]
    yt = [-v for v in vals[::-1]] + [0.0] + vals
    ax.set_yticks([float(scale.im(v)) for v in yt], [f"${tex_number(v)}$" for v in yt])


def _hue_key(ax: Axes) -> None:
    """A colour-wheel key of arg y in the upper half of the key axes ``ax``, its labels
    outside the wheel."""
    from matplotlib.colors import hsv_to_rgb

    key = ax.inset_axes((0.22, 0.45, 0.56, 0.36), projection="polar")
    th = np.linspace(0, 2 * np.pi, 181)
    r = np.linspace(0.55, 1.0, 3)
    T, Rr = np.meshgrid(th, r)
    hue = (T / (2 * np.pi)) % 1.0
    rgb = hsv_to_rgb(np.dstack([hue, np.full_like(hue, 0.85), np.full_like(hue, 0.9)]))
    key.pcolormesh(T, Rr, rgb[:-1, :-1], shading="flat")
    key.set_ylim(0, 1)
    key.set_xticks([0, np.pi / 2, np.pi, 3 * np.pi / 2],
                   ["$0$", r"$\pi/2$", r"$\pi$", r"$-\pi/2$"], fontsize=7)
    key.tick_params(pad=1)
    key.set_yticks([])
    key.grid(False)
    key.set_gid("hue-key")
    key.set_title(r"$\arg y$", fontsize=7, pad=9)


def _brightness_key(ax: Axes, med: float) -> None:
    r"""A key of the brightness in the lower part of the key axes ``ax``: grey levels against
    :math:`|y|` relative to its median :math:`10^{\mathrm{med}}`."""
    from matplotlib.colors import hsv_to_rgb

    key = ax.inset_axes((0.08, 0.1, 0.84, 0.08))
    rel = np.linspace(-3, 3, 121)
    val = _brightness(rel)
    rgb = hsv_to_rgb(np.dstack([np.zeros((1, rel.size)), np.zeros((1, rel.size)),
                                val[None, :]]))
    key.imshow(rgb, extent=(rel[0], rel[-1], 0, 1), aspect="auto", origin="lower")
    key.set_yticks([])
    key.set_xticks([-2, 0, 2], ["$10^{-2}$", "$1$", "$10^{2}$"], fontsize=7)
    key.tick_params(pad=1, length=2)
    key.set_title(r"$|y|\,/\,10^{" + f"{med:.1f}" + "}$", fontsize=7, pad=2)
    key.set_gid("brightness-key")


def sheets_3d_figure(p: Parameters, *, n: int = 61) -> Figure:
    r""":math:`\mathrm{Re}\,y` and :math:`\mathrm{Im}\,y` over the :math:`x`-plane on both
    sheets, side by side (:func:`plot_sheets_3d`, an ``n x n`` grid each)."""
    with paper_style():
        fig = new_figure((FULL, 3.45))
        engine: Any = fig.get_layout_engine()
        engine.set(wspace=0.0, w_pad=0.0)  # no empty gap between the panels
        axes = [fig.add_subplot(1, 2, k + 1, projection="3d") for k in range(2)]
        for ax, part in zip(axes, ("re", "im")):
            plot_sheets_3d(p, part, ax, n=n)  # type: ignore[arg-type]
        tn = tex_number
        fig.suptitle(rf"$y$ over the $x$-plane, $a = {tn(p.a_in)}$, $b = {tn(p.b_in)}$, "
                     rf"$c = {tn(p.c_in)}$ (Re $x$ on a monotone scale; heights asinh-scaled)",
                     fontsize=8)
        label_panels(axes)
        _sheets_legend(fig)
    return fig


def _sheets_legend(fig: Figure) -> None:
    """What every surface and curve of the 3-d maps is, under the panels."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles = [Patch(facecolor=_SHEET_COLOUR[UPPER], alpha=0.55, label="upper sheet, $y = Y$"),
               Patch(facecolor=_SHEET_COLOUR[LOWER], alpha=0.55,
                     label="lower sheet, $y = -Y$"),
               Line2D([], [], color="k", lw=1.2,
                      label="seams: the values on the cuts, where the sheets join")]
    leg = fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=7,
                     frameon=False)
    leg.set_gid("sheets-legend")


def domain_coloring_figure(p: Parameters, *, n: int = 300) -> Figure:
    r"""Domain colouring of :math:`y` on the upper and lower sheets, one above the other
    (:func:`plot_domain_coloring`, an ``n x n`` grid each)."""
    with paper_style():
        fig = new_figure((COLUMN, 4.8))
        grid = fig.subplots(2, 2, width_ratios=[3.3, 1])
        plot_domain_coloring(p, UPPER, grid[0][0], n=n, key_ax=grid[0][1])
        plot_domain_coloring(p, LOWER, grid[1][0], n=n, key_ax=grid[1][1])
        label_panels([grid[0][0], grid[1][0]])
    return fig

r"""Pictures of the Riemann surface of :math:`\omega` (Fig. 3) and its companions.

* :func:`plot_riemann_surface`: the two sheets in perspective with the branch points, the cuts,
  the cycle :math:`\delta` or :math:`\tilde\delta` through ``u`` and the path :math:`\gamma`;
  :func:`surface_figure`: the two panels of Fig. 3 (twist possible / impossible).
* :func:`plot_sheets_3d` and :func:`sheets_3d_figure`: Re or Im of :math:`y` over the
  :math:`x`-plane on both sheets.
* :func:`plot_domain_coloring` and :func:`domain_coloring_figure`: the phase of :math:`y` on
  one sheet.

All of them use the sheet and cut convention of :mod:`riemann_tre.geometry.curve`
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

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from riemann_tre.core.errors import DomainError, ParameterError
from riemann_tre.core.precision import working_dps
from riemann_tre.figures.display import DisplayScale
from riemann_tre.figures.style import GREEN, OKABE_ITO, RED, new_axes, paper_style, tex_number
from riemann_tre.geometry.curve import LOWER, UPPER, cuts, principal_y_array
from riemann_tre.geometry.cycles import Chain, delta, delta_tilde, gamma
from riemann_tre.geometry.params import Parameters
from riemann_tre.geometry.paths import Arc

__all__ = [
    "domain_coloring_figure",
    "plot_domain_coloring",
    "plot_riemann_surface",
    "plot_sheets_3d",
    "sheet_values",
    "sheets_3d_figure",
    "surface_figure",
]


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
    ax = new_axes(ax, figsize)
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
        for cid, a0, a1 in _cut_spans(p, scale, d_lo, d_hi):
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
        (ln,) = ax.plot(X, Y, color=RED, lw=2.0, zorder=z_sheet[sheet] + 3)
        ln.set_gid(f"cycle:{cname}:{name}:{j}")
        _arrow(ax, X, Y, RED, z_sheet[sheet] + 3)
    # label the cycle at its point of largest Im x on the upper sheet
    up = [(dre, dim) for (dre, dim), s in cyc if s == UPPER]
    if up:
        dre = np.concatenate([d for d, _ in up])
        dim = np.concatenate([e for _, e in up])
        i = int(np.argmax(dim))
        X, Y = proj(dre[i], dim[i], UPPER)
        off = (-12, 0) if orientation == "vertical" else (0, 11)
        t = ax.annotate(cyc_label, (float(X), float(Y)), xytext=off,
                        textcoords="offset points", color=RED, fontsize=14,
                        ha="center", va="center", zorder=z_sheet[UPPER] + 6)
        t.set_gid(f"label:{cname}")

    # gamma from u to 1, and u
    for (dre, dim), sheet in gam:
        X, Y = proj(dre, dim, sheet)
        (ln,) = ax.plot(X, Y, color=GREEN, lw=3.0, zorder=z_sheet[sheet] + 4,
                        solid_capstyle="round")
        ln.set_gid("gamma")
        t = ax.annotate(r"$\gamma$", (0.5 * float(X[0] + X[-1]), 0.5 * float(Y[0] + Y[-1])),
                        xytext=(-10, 0) if orientation == "vertical" else (0, -11),
                        textcoords="offset points", color=GREEN, fontsize=14,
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
        tn = tex_number
        txt = (rf"$a = {tn(p.a_in)},\ b = {tn(p.b_in)},\ c = {tn(p.c_in)}$" + "\n"
               + rf"$\alpha = {tn(alpha)},\ \beta = {tn(beta)},\ u = {tn(uf)}$"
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
    >>> [ax.get_title() for ax in fig.axes]  # doctest: +NORMALIZE_WHITESPACE
    ['twist possible: $|\\beta| < u$, cycle $\\delta$',
     'twist impossible: $u < |\\beta|$, cycle $\\tilde{\\delta}$']
    """
    with paper_style():
        if orientation == "vertical":
            fig, axes = plt.subplots(1, 2, figsize=(11.5, 8.6))
        else:
            fig, axes = plt.subplots(2, 1, figsize=(9.0, 10.5))
        plot_riemann_surface(p_possible, u_possible, axes[0], orientation,
                             title=r"twist possible: $|\beta| < u$, cycle $\delta$",
                             n_samples=n_samples)
        plot_riemann_surface(p_impossible, u_impossible, axes[1], orientation,
                             title=r"twist impossible: $u < |\beta|$, cycle $\tilde{\delta}$",
                             n_samples=n_samples)
        fig.tight_layout()
    return fig


def sheet_values(p: Parameters, scale: DisplayScale, dre: Any, dim: Any,
                 sheet: int) -> np.ndarray:
    """``y = sheet * Y(x)`` at the display coordinates ``(dre, dim)`` of ``scale``
    (:func:`riemann_tre.geometry.curve.principal_y_array`: the one sheet convention)."""
    return sheet * principal_y_array(p, scale.to_x(dre, dim))


def _cut_spans(p: Parameters, scale: DisplayScale, lo: float, hi: float
               ) -> list[tuple[str, float, float]]:
    """The cuts of :func:`riemann_tre.geometry.curve.cuts` as display intervals of the real
    axis, clipped to ``[lo, hi]`` (rays run to the edge), named ``0-beta``, ``ray-alpha``,
    ``ray-one``; the segment :math:`[0, \\beta]` is left out when it is a point (``c = 0``)."""
    names = ("0-beta", "ray-alpha", "ray-one")
    out = []
    for name, (e0, e1) in zip(names, cuts(p)):
        x0, x1 = sorted((float(e0), float(e1)))
        if x0 == x1:
            continue
        out.append((name, lo if x0 == -np.inf else float(scale(x0)),
                    hi if x1 == np.inf else float(scale(x1))))
    order = ("ray-alpha", "ray-one", "0-beta")  # the drawing order
    return sorted(out, key=lambda span: order.index(span[0]))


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
        Yu = sheet_values(p, scale, R, I, UPPER)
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
        spans = _cut_spans(p, scale, float(dre[0]), float(dre[-1]))
        for k, (_, a0, a1) in enumerate(spans):
            dd = np.linspace(a0, a1, 60)
            eps = np.full_like(dd, 1e-9)
            yv = sheet_values(p, scale, dd, eps, UPPER)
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
        ax3.set_zlabel(rf"$\mathrm{{asinh}}({lab}\,y / {tex_number(s)})$")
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
        ax = new_axes(ax, (7.5, 4.6))
        scale, dre, dim = _display_grid(p, n)
        R, I = np.meshgrid(dre, dim)
        y = sheet_values(p, scale, R, I, sheet)
        hue = (np.angle(y) / (2 * np.pi)) % 1.0
        ly = np.log10(np.abs(y) + 1e-300)
        smooth = 0.5 + np.arctan(ly - np.nanmedian(ly)) / np.pi  # log-modulus shading
        val = 0.45 + 0.4 * smooth + 0.15 * (ly - np.floor(ly))  # plus decade bands
        rgb = hsv_to_rgb(np.dstack([hue, np.full_like(hue, 0.85), val]))
        im = ax.imshow(rgb, origin="lower", extent=(dre[0], dre[-1], dim[0], dim[-1]),
                       aspect="auto", interpolation="nearest")
        im.set_gid(f"domain-coloring:{_SHEET_NAME[sheet]}")
        alpha, beta = float(p.alpha), float(p.beta)
        spans = _cut_spans(p, scale, float(dre[0]), float(dre[-1]))
        for k, (_, a0, a1) in enumerate(spans):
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
            labels.append(_BP_LABEL[key][:-1] + (rf" = {tex_number(val_x)}$" if key in ("alpha",
                                                                                 "beta") else "$"))
        order = np.argsort(ticks)
        ax.set_xticks(np.asarray(ticks)[order], np.asarray(labels, dtype=object)[order],
                      fontsize=9)
        ax.set_xlabel(r"$\mathrm{Re}\,x$ (monotone display scale)")
        ax.set_ylabel(r"$\mathrm{Im}\,x$ (display)")
        ax.set_title(("upper" if sheet == UPPER else "lower")
                     + r" sheet: hue $\arg y$, brightness $\log|y|$")
    return ax



def sheets_3d_figure(p: Parameters, *, n: int = 61) -> Figure:
    r""":math:`\mathrm{Re}\,y` and :math:`\mathrm{Im}\,y` over the :math:`x`-plane on both
    sheets, side by side (:func:`plot_sheets_3d`, an ``n x n`` grid each)."""
    with paper_style():
        fig = plt.figure(figsize=(13.0, 5.6))
        for k, part in enumerate(("re", "im")):
            ax = fig.add_subplot(1, 2, k + 1, projection="3d")
            plot_sheets_3d(p, part, ax, n=n)  # type: ignore[arg-type]
            ax.set_title(("Re" if part == "re" else "Im") + r"$\,y$: upper sheet (blue), "
                         "lower (orange)", fontsize=11)
        fig.subplots_adjust(left=0.02, right=0.96, wspace=0.12)
    return fig


def domain_coloring_figure(p: Parameters, *, n: int = 300) -> Figure:
    r"""Domain colouring of :math:`y` on the upper and lower sheets, one above the other
    (:func:`plot_domain_coloring`, an ``n x n`` grid each)."""
    with paper_style():
        fig, axes = plt.subplots(2, 1, figsize=(7.5, 8.4))
        plot_domain_coloring(p, UPPER, axes[0], n=n)
        plot_domain_coloring(p, LOWER, axes[1], n=n)
        fig.tight_layout()
    return fig

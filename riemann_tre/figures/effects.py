r"""Plots of the three effects against the body (Figs. 8, 9, 10 and the Dzhanibekov figure of
the supplement).

Renderers only: the numbers come from the samples of :mod:`riemann_tre.figures.samplers`. Each
``plot_*`` function takes ``ax=None`` (a new figure is made) and returns the ``Axes``; each
``*_figure`` function lays out a whole figure and returns the ``Figure`` (the paper's captions are
in ``paper_checks.figures``).

* Twist defect against :math:`a`: :func:`plot_twist_curve`, :func:`twist_curve_figure`, with
  optional :class:`ReferenceCurve` overlays (bounds to compare with).
* Dzhanibekov precession: :func:`plot_flip_curve`, :func:`flip_curve_figure`.
* Monster flip: :func:`plot_monster_curves`, :func:`monster_figure`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from riemann_tre.core.errors import ParameterError
from riemann_tre.figures.samplers import FlipCurve, MonsterCurve, TwistCurve
from riemann_tre.figures.style import (
    BLUE,
    COLUMN,
    FULL,
    RED,
    label_panels,
    new_axes,
    new_figure,
    paper_style,
    tex_number,
    tex_sci,
)

__all__ = [
    "ReferenceCurve",
    "flip_curve_figure",
    "monster_figure",
    "plot_flip_curve",
    "plot_monster_curves",
    "plot_twist_curve",
    "twist_curve_figure",
]


# --- the twist defect against a ------------------------------------------------------------
@dataclass(frozen=True)
class ReferenceCurve:
    """A curve drawn for comparison (e.g. a bound) over a sampled figure: thin, grey, in its
    own line style, with a legend ``label`` and a ``gid``."""

    x: np.ndarray
    y: np.ndarray
    label: str
    gid: str
    linestyle: Any = ":"


def plot_twist_curve(curve: TwistCurve, ax: Axes | None = None, *,
                     references: Sequence[ReferenceCurve] = ()) -> Axes:
    r"""Fig. 8: :math:`\epsilon_S` against :math:`a` (log scale), drawn from a
    :class:`~riemann_tre.figures.samplers.TwistCurve`.

    The branch in Theorem 1's region (:math:`u_S > |\beta|`) is solid black; the branch below
    :math:`|\beta|` (``c > 0`` only, where :math:`F(v^2)` is holomorphic in :math:`v` and the
    theorem says nothing) is dashed vermillion; :math:`\epsilon_0 = \arcsin\sqrt{|c/b|}` is the
    blue line; each of ``references`` (bounds to compare with) is a thin grey line, in its own
    line style (the vertical markers of ``a_switch`` and ``a_max`` are thin solid lines, so no
    marker reuses a bound's style); a bound that saturates at :math:`\pi/2` says so in its
    legend entry, with the range of ``a`` where it does. Beyond
    ``a_max`` no symmetric twist exists (grey band): :math:`\epsilon_S \to 0` there and the
    curve leaves the axes.

    gids: ``"eps:above"``, ``"eps:below"``, ``"eps0"``, ``"a-switch"``, ``"a-max"``,
    ``"no-solution"`` and the ``gid`` of each reference.
    """
    with paper_style():
        ax = new_axes(ax, (COLUMN, 3.6))
        reg = np.array(curve.region)
        branches: list[tuple[str, str, Any, str]] = [
            ("above |beta|", "k", "-", r"$\epsilon_S$, $u_S > |\beta|$ (Theorem 1 region)"),
            ("below |beta|", RED, (0, (5, 2)),
             r"$\epsilon_S$, $u_S < |\beta|$ (no pole: outside Theorem 1)"),
        ]
        for key, colour, ls, label in branches:
            mask = (reg == key) | (reg == "switch")
            if not np.any(reg == key):
                continue
            (ln,) = ax.plot(curve.a[mask], curve.eps[mask], label=label, zorder=5,
                            color=colour, lw=1.4, ls=ls)
            ln.set_gid("eps:" + key.split()[0])
        ln0 = ax.axhline(curve.eps0, color=BLUE, lw=1.4, zorder=4,
                         label=rf"$\epsilon_0 = \arcsin\sqrt{{|c/b|}} = {tex_sci(curve.eps0)}$")
        ln0.set_gid("eps0")
        for ref in references:
            ok = np.isfinite(ref.y)
            (lr,) = ax.plot(ref.x[ok], ref.y[ok], color="0.45", lw=1.1, ls=ref.linestyle,
                            zorder=3, label=ref.label + _saturation(ref))
            lr.set_gid(ref.gid)
        (lo_a, hi_a), (bottom, top) = curve.window()
        ax.set_yscale("log")
        ax.set_ylim(bottom, top)
        ax.set_xlim(lo_a, hi_a)
        if curve.a_switch is not None:
            # thin solid marker lines: the dotted and dash-dot styles belong to the bounds
            vs = ax.axvline(curve.a_switch, color="0.3", lw=0.6, zorder=2)
            vs.set_gid("a-switch")
            ax.annotate(rf"$a \approx {curve.a_switch:.1f}$:" + "\n" + r"$u_S = |\beta|$",
                        (curve.a_switch, top), xytext=(-3, -4), textcoords="offset points",
                        ha="right", va="top", fontsize=7)
        if curve.a_max is not None:
            vm = ax.axvline(curve.a_max, color="0.3", lw=0.6, zorder=2)
            vm.set_gid("a-max")
            band = ax.axvspan(curve.a_max, hi_a, color="0.88", zorder=0, lw=0)
            band.set_gid("no-solution")
            ax.annotate(rf"$a > {curve.a_max:.1f}$:" + "\n" + r"$F(0) < 2\pi$," + "\n"
                        + "no twist", (0.5 * (curve.a_max + hi_a), top), xytext=(0, -4),
                        textcoords="offset points", ha="center", va="top", fontsize=7)
        ax.set_xlabel(r"$a = I_y/I_z - 1$")
        ax.set_ylabel(r"twist defect $\epsilon_S$")
        ax.set_title(rf"$\epsilon_S(a)$ for $b = {curve.b}$, $c = {tex_number(float(curve.c))}$")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=1, fontsize=7,
                  frameon=False)
    return ax


def _saturation(ref: ReferenceCurve) -> str:
    r"""Legend suffix for a bound on :math:`\epsilon` that reaches :math:`\pi/2`: an
    :math:`\arcsin` whose argument is at least 1 there, so it bounds nothing (and lies above
    the axes)."""
    sat = np.isfinite(ref.y) & (ref.y >= np.pi / 2 * (1 - 1e-12))
    if not np.any(sat):
        return ""
    return "\n" + rf"(saturated: $= \pi/2$, no bound, for $a \leq {float(ref.x[sat].max()):.0f}$)"


def twist_curve_figure(curve: TwistCurve, *,
                       references: Sequence[ReferenceCurve] = ()) -> Figure:
    r""":func:`plot_twist_curve` as one figure.

    Examples
    --------
    >>> from riemann_tre.figures.samplers import twist_curve
    >>> fig = twist_curve_figure(twist_curve("0.0629", "1e-9", [5, 60, 120]))
    >>> fig.axes[0].get_yscale()
    'log'
    """
    with paper_style():
        fig = new_figure((COLUMN, 3.9))
        plot_twist_curve(curve, fig.add_subplot(1, 1, 1), references=references)
    return fig


# --- the Dzhanibekov precession -------------------------------------------------------------
def _rad_to_turns(y: Any) -> Any:
    return np.asarray(y, dtype=float) / (2 * np.pi)


def _turns_to_rad(t: Any) -> Any:
    return np.asarray(t, dtype=float) * (2 * np.pi)


def plot_flip_curve(curve: FlipCurve, ax: Axes | None = None,
                    residual_ax: Axes | None = None) -> Axes:
    r"""The Dzhanibekov figure: :math:`\Delta\phi` against ``c`` (log axis), exact (black), the
    approximation of the curve if it has one (red, labelled
    :attr:`~riemann_tre.figures.samplers.FlipCurve.approx_label`) and the exact asymptote
    (dashed); a right axis counts the turns :math:`\Delta\phi/2\pi` before the flip. With
    ``residual_ax``, the errors :math:`\text{approximation} - \Delta\phi` and
    :math:`\text{asymptote} - \Delta\phi` are drawn there: the first tends to the constant
    :attr:`~riemann_tre.figures.samplers.FlipCurve.offset`, the second to 0.

    gids: ``"dphi"``, ``"approximation"``, ``"asymptote"``, ``"error:approximation"``,
    ``"error:asymptote"``.
    """
    with paper_style():
        ax = new_axes(ax, (COLUMN, 2.6))
        (l1,) = ax.plot(curve.c, curve.dphi, color="k", lw=1.4, zorder=5,
                        label=r"$\Delta\phi = \int_0^1\omega$ (exact)")
        l1.set_gid("dphi")
        if curve.approx is not None:
            (l2,) = ax.plot(curve.c, curve.approx, color=RED, lw=1.2, zorder=4,
                            ls=(0, (1.5, 1)), label=curve.approx_label or "approximation")
            l2.set_gid("approximation")
        (l3,) = ax.plot(curve.c, curve.asymptote, color=BLUE, lw=1.2, ls=(0, (5, 3)),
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
        ax.legend(loc="upper right", framealpha=0.92, fontsize=7)
        if residual_ax is None:
            ax.set_xlabel(r"$c = 2I_yH/J^2 - 1$")
        else:
            r = residual_ax
            if curve.approx is not None:
                (e1,) = r.plot(curve.c, curve.approx - curve.dphi, color=RED, lw=1.2,
                               ls=(0, (1.5, 1)), label="approximation")
                e1.set_gid("error:approximation")
            (e2,) = r.plot(curve.c, curve.asymptote - curve.dphi, color=BLUE, lw=1.2,
                           ls=(0, (5, 3)), label="exact asymptote")
            e2.set_gid("error:asymptote")
            r.axhline(0, color="0.6", lw=0.7, zorder=0)
            if curve.approx is not None:
                r.axhline(curve.offset, color=RED, lw=0.7, ls=":", zorder=0)
                r.annotate(rf"approximation $-$ asymptote $\to {curve.offset:.3f}$",
                           (float(curve.c.min()), curve.offset), xytext=(6, -5),
                           textcoords="offset points", fontsize=7, color="k", va="top")
            r.set_xscale("log")
            r.set_xlim(ax.get_xlim())
            r.set_xlabel(r"$c = 2I_yH/J^2 - 1$")
            r.set_ylabel(r"error (rad)")
            r.legend(loc="center right", fontsize=7, framealpha=0.92)
    return ax


def flip_curve_figure(curve: FlipCurve) -> Figure:
    r""":func:`plot_flip_curve` with a lower panel of the errors of the approximation and of
    the asymptote, as one figure.

    Examples
    --------
    >>> from riemann_tre.figures.samplers import flip_curve
    >>> fig = flip_curve_figure(flip_curve("2.92", "0.097", n=4))
    >>> [ax.get_ylabel() for ax in fig.axes]  # the curve (turns on its right) and the errors
    ['$\\Delta\\phi$ before the flip (rad)', 'error (rad)']
    """
    with paper_style():
        fig = new_figure((COLUMN, 3.9))
        ax, r = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [3, 1.3]})
        plot_flip_curve(curve, ax, r)
        label_panels([ax, r])
    return fig


# --- the Monster flip -----------------------------------------------------------------------
def plot_monster_curves(curves: Sequence[MonsterCurve], ax: Axes | None = None, *,
                        title: str | None = None, ratio_ax: Axes | None = None) -> Axes:
    r"""Figs. 9 and 10: :math:`\epsilon` against :math:`|c|` (log-log) for one or two
    :class:`~riemann_tre.figures.samplers.MonsterCurve` (``c > 0`` solid, ``c < 0`` dashed), the
    approximation of each curve that has one (red, labelled by the regions of its points,
    :attr:`~riemann_tre.figures.samplers.MonsterCurve.approx_labels`) and
    :math:`\epsilon_0 = \arcsin\sqrt{|c|/b}` (blue), as in the captions.

    Where no solution exists (:math:`\tilde F(1) \le 2\pi`) a grey band is drawn. With
    ``ratio_ax``, the ratio approximation / :math:`\epsilon` is drawn there (1 is exact), so that
    the approximation is not hidden under the exact curve.

    gids: ``"eps:c>0"``, ``"eps:c<0"``, ``"approx:c>0"``, ``"approx:c<0"``, ``"eps0"``,
    ``"no-solution"``, ``"ratio:c>0"``, ``"ratio:c<0"``.
    """
    with paper_style():
        ax = new_axes(ax, (COLUMN, 2.6))
        drawn: dict[str, list[tuple[Any, np.ndarray, np.ndarray]]] = {"eps": [], "approx": []}
        for cur in curves:
            key = "c>0" if cur.sign > 0 else "c<0"
            sign_tex = "c > 0" if cur.sign > 0 else "c < 0"
            ls: Any = "-" if cur.sign > 0 else (0, (5, 2.5))
            x = np.abs(cur.c)
            regs = sorted({r for r in cur.region if r != "none"})
            where = ", ".join(r.replace("|beta|", r"|\beta|") for r in regs)
            (le,) = ax.plot(x, cur.eps, color="k", lw=1.4, ls=ls, zorder=5,
                            label=rf"$\epsilon$, ${sign_tex}$" + (f": ${where}$" if where else ""))
            le.set_gid(f"eps:{key}")
            drawn["eps"].append((le, x, np.asarray(cur.eps, dtype=float)))
            if cur.approx is None:
                continue
            lab = " / ".join(cur.approx_labels[r] for r in regs if r in cur.approx_labels)
            (la,) = ax.plot(x, cur.approx, color=RED, lw=1.1, ls=ls, zorder=4,
                            label=f"approximation {lab}, ${sign_tex}$")
            la.set_gid(f"approx:{key}")
            drawn["approx"].append((la, x, np.asarray(cur.approx, dtype=float)))
            if ratio_ax is not None:
                with np.errstate(invalid="ignore", divide="ignore"):
                    ratio = cur.approx / cur.eps
                (lr,) = ratio_ax.plot(x, ratio, color=RED, lw=1.1, ls=ls,
                                      label=f"${sign_tex}$")
                lr.set_gid(f"ratio:{key}")
        for group in drawn.values():  # curves that coincide get one legend entry
            _merge_coinciding(group)
        gaps = [cur.c_limit if cur.c_limit is not None else
                float(np.abs(cur.c)[np.array(cur.region) == "none"].min())
                for cur in curves if "none" in cur.region]
        xs = np.concatenate([np.abs(cur.c) for cur in curves])
        if gaps:
            band = ax.axvspan(min(gaps), float(xs.max()), color="0.9", zorder=0, lw=0)
            band.set_gid("no-solution")
            ax.annotate(rf"$|c| > {tex_sci(min(gaps), 2)}$: no flip," + "\n"
                        + r"$F(x_i) \leq 2\pi$", (float(xs.max()), 0.04),
                        xycoords=("data", "axes fraction"), xytext=(-4, 0),
                        textcoords="offset points", fontsize=7, va="bottom", ha="right")
        ref = curves[0]
        (l0,) = ax.plot(np.abs(ref.c), ref.eps0, color=BLUE, lw=1.4, zorder=3, ls=(0, (1, 1)),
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
        if ratio_ax is None:
            ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), fontsize=7,
                      frameon=False)
        else:
            r = ratio_ax
            r.axhline(1.0, color="0.6", lw=0.6, zorder=0)
            if gaps:
                r.axvspan(min(gaps), float(xs.max()), color="0.9", zorder=0, lw=0)
            r.set_xscale("log")
            r.set_xlim(ax.get_xlim())
            r.set_xlabel(r"$|c|$")
            # the red lines are the approximations' (solid c > 0, dashed c < 0): one legend,
            # under the ratio panel, off every curve
            r.set_ylabel(r"approx. / $\epsilon$")
            handles, labels = ax.get_legend_handles_labels()
            leg = r.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.42),
                           fontsize=7, frameon=False)
            leg.set_gid("legend")
            ax.set_xlabel("")
    return ax


def _merge_coinciding(group: list[tuple[Any, np.ndarray, np.ndarray]]) -> None:
    """One legend entry for two curves drawn on top of each other (log axes: within 5 %
    everywhere, under 1 pt at the printed size, less than the line width): the first's label
    says both signs, the second's is removed."""
    if len(group) != 2:
        return
    (l1, x1, y1), (l2, x2, y2) = group
    if x1.shape != x2.shape or not np.allclose(x1, x2):
        return
    ok = np.isfinite(y1) & np.isfinite(y2) & (y1 > 0) & (y2 > 0)
    if not np.any(ok) or np.max(np.abs(np.log(y1[ok] / y2[ok]))) > 0.05:
        return
    if np.any(np.isfinite(y1) != np.isfinite(y2)):
        return
    l1.set_label(l1.get_label().replace("$c > 0$", r"$c \gtrless 0$ (coincide)")
                 .replace("$c < 0$", r"$c \gtrless 0$ (coincide)"))
    l2.set_label("_" + l2.get_label())


def monster_figure(panels: Sequence[Sequence[MonsterCurve]], titles: Sequence[str | None],
                   *, figsize: tuple[float, float] | None = None) -> Figure:
    r"""One panel of :func:`plot_monster_curves` per entry of ``panels`` (side by side), with
    the given ``titles`` (``None``: the default title of :func:`plot_monster_curves`).

    Under each panel a smaller one shows the ratio approximation / :math:`\epsilon`, and
    under that the panel's legend (off the curves; curves drawn on top of each other share one
    entry). The
    axes are labelled (a), (b), ... row by row. ``figsize`` defaults to one column (3.4 in)
    for one panel and the full width (7.0 in) for more.

    Examples
    --------
    >>> from riemann_tre.figures.samplers import monster_curve
    >>> cur = monster_curve("12.65", "0.0012", [1e-8, 1e-6])
    >>> fig = monster_figure([[cur]], ["Monster flip"])
    >>> [ax.get_title(loc="left") for ax in fig.axes]
    ['(a)  Monster flip', '(b)']
    """
    if len(panels) != len(titles) or not panels:
        raise ParameterError("monster_figure needs one title per panel and at least one panel")
    # room under the ratio panels for the legend
    size = figsize if figsize is not None else ((COLUMN if len(panels) == 1 else FULL), 4.9)
    with paper_style():
        fig = new_figure(size)
        axes = fig.subplots(2, len(panels), squeeze=False, sharex="col",
                            gridspec_kw={"height_ratios": [3, 1.3]})
        for k, (curves, title) in enumerate(zip(panels, titles)):
            plot_monster_curves(curves, axes[0][k], title=title, ratio_ax=axes[1][k])
        label_panels(list(axes[0]) + list(axes[1]))
    return fig

r"""Plots of the dynamics: the reduced phase space and the twist map (Figs. 2 and 7); the
effects against the body are drawn by :mod:`riemann_tre.figures.effects`.

Renderers only: the numbers come from :mod:`riemann_tre.mechanics.twist_map` (phase curves,
separatrix, twist grid). Each ``plot_*`` function takes ``ax=None`` (a new figure is made) and
returns the ``Axes``; each ``*_figure`` function lays out a whole figure and returns the
``Figure``. Every parameter is an argument (the paper's captions are in ``paper_checks.figures``).

* Reduced phase space (Eq. 1): :func:`plot_phase_space`, :func:`phase_space_figure`.
* Twist map: :func:`plot_twist_map`, :func:`twist_map_figure` (with a zoom panel).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib import patheffects
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from riemann_tre.core.errors import ParameterError
from riemann_tre.figures.style import (
    BLUE,
    COLUMN,
    RED,
    figure_of,
    label_panels,
    new_axes,
    new_figure,
    paper_style,
    pi_label,
    pi_ticks,
    tex_number,
)
from riemann_tre.mechanics.twist_map import phase_curve, separatrix_v, twist_grid

__all__ = [
    "phase_space_figure",
    "plot_phase_space",
    "plot_twist_map",
    "twist_levels_top",
    "twist_map_figure",
]


# --- the reduced phase space ----------------------------------------------------------------
def plot_phase_space(
    a: float,
    b: float,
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
        The body (Eq. 1); Fig. 2 of the paper draws ``a = 12``, ``b = 0.05``.
    n_oscillating, n_rotating : int
        Numbers of drawn trajectories of each kind (the amplitudes of the oscillations and
        the minimal speeds :math:`\sqrt{ac}` of the rotations are evenly spaced).
    """
    with paper_style():
        ax = new_axes(ax, (COLUMN, 2.5))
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
                (ln,) = ax.plot(psi, v, color=BLUE, lw=0.9, ls=(0, (3.5, 1.5)),
                                label="oscillating, $c < 0$" if first else None)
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
                (ln,) = ax.plot(psi, sgn * v, color="k", lw=0.8,
                                label="rotating, $c > 0$" if first else None)
                ln.set_gid("trajectory:rotating")
                first = False
        psi = np.linspace(lo, hi, 1201)
        vs = separatrix_v(a, b, psi)
        for sgn in (1, -1):
            (ln,) = ax.plot(psi, sgn * vs, color=RED, lw=1.6,
                            label="separatrix, $c=0$" if sgn == 1 else None)
            ln.set_gid("separatrix")
        ax.set_xlim(lo, hi)
        ax.set_ylim(-vmax, vmax)
        pi_ticks(ax, lo, hi)
        ax.set_xlabel(r"$\psi$")
        ax.set_ylabel(r"$d\psi/d\phi$")
        ax.set_title(rf"reduced phase space, $a = {tex_number(a)}$, $b = {tex_number(b)}$")
        ax.legend(loc="upper right", framealpha=0.9, fontsize=7)
    return ax




def phase_space_figure(a: float, b: float, **kw: Any) -> Figure:
    """The reduced phase space of ``(a, b)`` as one figure (:func:`plot_phase_space`)."""
    return figure_of(plot_phase_space(a, b, **kw))


# --- the twist map --------------------------------------------------------------------------
#: The separatrix over the twist map: the dashed vermillion line (L* 54) on a black casing,
#: visible in grey on light and dark bands alike.
SEPARATRIX_CASING = [patheffects.Stroke(linewidth=2.1, foreground="k"), patheffects.Normal()]

def plot_twist_map(
    a: float,
    b: float,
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
    :func:`riemann_tre.mechanics.twist_map.twist_grid`.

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
        values on ``[0, z_max]``; ``z_max`` defaults to :func:`twist_levels_top`, which makes
        :math:`\pi` (the TRE level, also drawn as a white line) a band edge. The separatrix
        is dashed vermillion on a black casing (:data:`SEPARATRIX_CASING`), so that it shows
        in grey on every band.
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
        ax = new_axes(ax, (COLUMN, 2.5))
        psi = np.linspace(*psi_range, n)
        v = np.linspace(*v_range, n)
        P, V = np.meshgrid(psi, v)
        Z = twist_grid(a, b, P, V, absolute=True)
        zmax = float(np.nanmax(Z))
        top = twist_levels_top(zmax, int(levels)) if z_max is None else float(z_max)
        bounds = np.linspace(0.0, top, int(levels) + 1)
        cs = ax.contourf(P, V, Z, levels=bounds, cmap="cividis",
                         extend="max" if zmax > top else "neither")
        cs.set_gid("twist-contours")
        if bounds[0] < np.pi < bounds[-1]:
            tre = ax.contour(P, V, Z, levels=[np.pi], colors="white", linewidths=1.1)
            tre.set_gid("tre-contour")
        if separatrix:
            vs = separatrix_v(a, b, psi)
            for sgn in (1, -1):
                (ln,) = ax.plot(psi, sgn * vs, color=RED, lw=0.9, ls=(0, (4, 2)),
                                path_effects=SEPARATRIX_CASING)
                ln.set_gid("separatrix")
        ax.set_xlim(*psi_range)
        ax.set_ylim(*v_range)
        pi_ticks(ax, *psi_range)
        ax.set_xlabel(r"$\psi_0$")
        ax.set_ylabel(r"$d\psi/d\phi\,|_0$")
        if colorbar:
            _twist_colorbar(cs, ax, top)
    return ax


def twist_levels_top(zmax: float, levels: int) -> float:
    r"""The top of ``levels`` equal bands over ``[0, top]`` that cover ``[0, zmax]`` with
    :math:`\pi` a band edge: :math:`\pi` is the ``j``-th of the ``levels`` edges,
    ``top = levels * pi / j`` with ``j = floor(levels * pi / zmax)`` (at least 1; with fewer
    than ``zmax / pi`` bands the top is ``levels * pi`` and the bands above it extend).

    Examples
    --------
    >>> round(twist_levels_top(4.3 * np.pi, 16) / np.pi, 6)  # 16 bands of pi/3
    5.333333
    """
    j = max(1, int(np.floor(levels * np.pi / zmax + 1e-9))) if zmax > 0 else levels
    return float(levels * np.pi / j)


def _twist_colorbar(cs: Any, ax: Any, top: float) -> None:
    fig = ax[0].figure if isinstance(ax, list | tuple) else ax.figure
    cb = fig.colorbar(cs, ax=ax, pad=0.02)
    cb.set_label(r"$|\Delta\psi|$ for $\Delta\phi = 2\pi$")
    # ticks on band edges: multiples of pi/2 when those are edges, else of pi
    edges = np.asarray(cs.levels)
    width = float(edges[1] - edges[0]) if edges.size > 1 else top
    step = np.pi / 2 if abs((np.pi / 2) / width - round((np.pi / 2) / width)) < 1e-6 \
        else np.pi
    ticks = np.arange(0, top + 1e-9, step)
    while ticks.size > 12:
        step *= 2
        ticks = np.arange(0, top + 1e-9, step)
    if ticks.size >= 2:
        cb.set_ticks(ticks.tolist(), labels=[pi_label(t) for t in ticks])


def _twist_legend(ax: Axes, separatrix: bool) -> None:
    """Explain the white TRE line (and the dashed separatrix) in a legend on a grey ground,
    where a white line shows."""
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color="white", lw=1.1, label=r"$|\Delta\psi| = \pi$ (TRE)")]
    if separatrix:
        handles.append(Line2D([], [], color=RED, lw=0.9, ls=(0, (4, 2)), label="separatrix",
                              path_effects=SEPARATRIX_CASING))
    leg = ax.legend(handles=handles, loc="upper right", fontsize=7, facecolor="0.45",
                    edgecolor="0.3", framealpha=1.0, labelcolor="white")
    leg.set_gid("twist-legend")


def twist_map_figure(
    a: float,
    b: float,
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
    kw.pop("colorbar", None)
    with paper_style():
        fig = new_figure((COLUMN, 5.0))
        ax1, ax2 = fig.subplots(2, 1)
        plot_twist_map(a, b, ax1, n=n, levels=levels, colorbar=False, **kw)
        cs = next(c for c in ax1.findobj() if c.get_gid() == "twist-contours")
        top = float(cs.levels[-1])
        (p0, p1), (v0, v1) = zoom
        rect = Rectangle((p0, v0), p1 - p0, v1 - v0, fill=False, edgecolor="k", lw=1.4,
                         zorder=10)
        rect.set_gid("zoom-rectangle")
        ax1.add_patch(rect)
        ax1.set_title(rf"twist $|\Delta\psi|$, $a = {tex_number(a)}$, $b = {tex_number(b)}$")
        _twist_legend(ax1, kw.get("separatrix", True))
        # the zoom on the same colour scale, framed like the rectangle that marks it
        plot_twist_map(a, b, ax2, zoom=zoom, n=n, levels=levels, z_max=top, colorbar=False,
                       **kw)
        for sp in ax2.spines.values():
            sp.set_linewidth(1.4)
            sp.set_edgecolor("k")
        ax2.set_title("zoom of the rectangle, same colours")
        _twist_colorbar(cs, [ax1, ax2], top)
        label_panels([ax1, ax2])
    return fig

"""The one door from the front-door objects to the figure renderers.

:class:`~riemann_tre.api.surface.Surface`, its cycles and the notebooks draw through this
module; it imports the renderers of :mod:`riemann_tre.figures` from their modules
(:mod:`~riemann_tre.figures.surface`, :mod:`~riemann_tre.figures.maps`,
:mod:`~riemann_tre.figures.samplers`, :mod:`~riemann_tre.figures.dynamics`,
:mod:`~riemann_tre.figures.effects`,
:mod:`~riemann_tre.figures.style`, :mod:`~riemann_tre.figures.views`). Importing it imports
matplotlib; :mod:`riemann_tre.api` itself imports it only when a method draws.

The renderers draw what the library computes and return matplotlib ``Axes`` or ``Figure``
objects; :func:`show` wraps a figure for display in a notebook (PNG, exactly once). The
paper's own figure recipes (the captions' parameters) are not here: they are
``paper_checks.figures.FIGURES``. For other parameters a notebook samples the solvers
(:func:`~riemann_tre.figures.samplers.twist_curve`,
:func:`~riemann_tre.figures.samplers.flip_curve`,
:func:`~riemann_tre.figures.samplers.monster_curve`) and draws the samples
(:func:`~riemann_tre.figures.effects.twist_curve_figure`,
:func:`~riemann_tre.figures.effects.flip_curve_figure`,
:func:`~riemann_tre.figures.effects.monster_figure`, or the
``plot_*`` functions on its own axes).

Examples
--------
>>> from riemann_tre import Surface
>>> fig = sheets_3d(Surface("12.54", "0.06", "-1e-3").params, n=9)
>>> len(fig.axes), png(fig, dpi=20)[:4]
(2, b'\\x89PNG')
>>> close(fig)
"""

from __future__ import annotations

from typing import Any, Literal

import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from riemann_tre.figures.dynamics import (
    phase_space_figure,
    plot_phase_space,
    plot_twist_map,
    twist_map_figure,
)
from riemann_tre.figures.effects import (
    flip_curve_figure,
    monster_figure,
    plot_flip_curve,
    plot_monster_curves,
    plot_twist_curve,
    twist_curve_figure,
)
from riemann_tre.figures.maps import domain_coloring_figure, sheets_3d_figure
from riemann_tre.figures.samplers import flip_curve, monster_curve, twist_curve
from riemann_tre.figures.style import figure_png, paper_style
from riemann_tre.figures.surface import plot_riemann_surface
from riemann_tre.figures.views import FigureView
from riemann_tre.figures.views import show as _show
from riemann_tre.geometry.params import Parameters

__all__ = ["close", "domain_coloring", "figure_of", "flip_curve", "flip_curve_figure",
           "monster_curve", "monster_figure", "phase_space", "phase_space_figure",
           "plot_flip_curve", "plot_monster_curves", "plot_phase_space", "plot_twist_curve",
           "plot_twist_map", "png", "sheets_3d", "show", "style", "surface", "throw_gif",
           "twist_curve", "twist_curve_figure", "twist_map_figure"]

Orientation = Literal["vertical", "horizontal"]


def surface(p: Parameters, u: Any, ax: Axes | None = None,
            orientation: Orientation = "horizontal", **kw: Any) -> Axes:
    r"""Fig. 3 for ``p``: both sheets, branch points, cuts, the cycle :math:`\delta` (or
    :math:`\tilde\delta`) through ``u`` and the path :math:`\gamma` from ``u`` to 1, not to
    scale (:func:`riemann_tre.figures.surface.plot_riemann_surface`)."""
    return plot_riemann_surface(p, u, ax, orientation, **kw)


def sheets_3d(p: Parameters, n: int = 61) -> Figure:
    r""":math:`\mathrm{Re}\,y` and :math:`\mathrm{Im}\,y` over the :math:`x`-plane on both
    sheets, two 3-d panels (:func:`riemann_tre.figures.maps.sheets_3d_figure`)."""
    return sheets_3d_figure(p, n=n)


def domain_coloring(p: Parameters, n: int = 300) -> Figure:
    """Domain colouring of ``y`` on the upper and the lower sheet, two panels
    (:func:`riemann_tre.figures.maps.domain_coloring_figure`)."""
    return domain_coloring_figure(p, n=n)


def phase_space(a: Any, b: Any, ax: Axes | None = None, **kw: Any) -> Axes:
    r"""The reduced phase space :math:`(\psi, d\psi/d\phi)` of a body, Fig. 2 style
    (:func:`riemann_tre.figures.dynamics.plot_phase_space`; ``a``, ``b`` as floats)."""
    return plot_phase_space(float(a), float(b), ax, **kw)


def style() -> Any:
    """The paper's matplotlib style, as a context manager
    (:func:`riemann_tre.figures.style.paper_style`)."""
    return paper_style()


def figure_of(obj: Axes | Figure) -> Figure:
    """The ``Figure`` of an ``Axes``, or the figure itself (its layout engine, the
    constrained layout of the renderers, is left as it is)."""
    fig = obj if isinstance(obj, Figure) else obj.figure
    assert isinstance(fig, Figure)
    return fig


def png(fig: Figure, dpi: int = 110) -> bytes:
    """Deterministic PNG bytes of ``fig`` (:func:`riemann_tre.figures.style.figure_png`)."""
    return figure_png(fig, dpi=dpi)


def close(fig: Figure) -> None:
    """Release ``fig`` from pyplot."""
    plt.close(fig)


def show(fig: Axes | Figure, dpi: int = 110) -> FigureView:
    """Wrap a figure (or the figure of an axes) for a notebook: shown once, as PNG
    (:func:`riemann_tre.figures.views.show`)."""
    return _show(figure_of(fig), dpi)


def throw_gif(body: Any, out: Any, **kw: Any) -> Any:
    r"""Write the GIF of the tennis racket effect for ``body`` (a
    :class:`~riemann_tre.api.body.Body`, whose state gives ``c`` unless ``c=`` is passed, or
    ``(a, b, c)``) to ``out`` and return
    its path (:func:`riemann_tre.figures.animation.animate`; keywords as there, e.g.
    ``frames``, ``fps``, ``dpi``, ``size``)."""
    from riemann_tre.figures.animation import animate

    rigid = getattr(body, "rigid", None)
    if rigid is not None:  # a front-door Body: its mechanics body and the c of its state
        if "c" not in kw and body.c is not None:
            kw["c"] = body.c
        body = rigid
    return animate(body, out, **kw)

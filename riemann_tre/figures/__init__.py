r"""Figures in the paper's style, notebook views and the animation.

Pure renderers over the library: the numbers come from :mod:`riemann_tre.geometry`,
:mod:`riemann_tre.mechanics` and :mod:`riemann_tre.effects`; every parameter is an argument
(the paper's choices, its captions and the file names of ``riemann-tre figures`` are in
``paper_checks.figures``). Nothing calls ``plt.show``; without a display the Agg backend is
selected (by :mod:`~riemann_tre.figures.style`, imported first).

Modules
-------
style
    Palette, the paper style (``plt.style.use("riemann_tre.paper")``,
    :func:`~riemann_tre.figures.style.paper_style`,
    :class:`~riemann_tre.figures.style.PaperFigure`), deterministic
    :func:`~riemann_tre.figures.style.save_figure`, labels.
display
    :class:`~riemann_tre.figures.display.DisplayScale`, the monotone display coordinate of the
    :math:`x`-plane.
surface
    Fig. 3 (:func:`~riemann_tre.figures.surface.plot_riemann_surface`,
    :func:`~riemann_tre.figures.surface.surface_figure`).
maps
    Its companions: :math:`y` over the :math:`x`-plane
    (:func:`~riemann_tre.figures.maps.plot_sheets_3d`,
    :func:`~riemann_tre.figures.maps.plot_domain_coloring`).
samplers
    :func:`~riemann_tre.figures.samplers.twist_curve`,
    :func:`~riemann_tre.figures.samplers.flip_curve`,
    :func:`~riemann_tre.figures.samplers.monster_curve`: the solvers sampled for a
    figure.
dynamics
    Phase space, twist map, twist defect, Dzhanibekov and Monster-flip plots.
views
    :func:`~riemann_tre.figures.views.show`, :class:`~riemann_tre.figures.views.SurfaceView`,
    :func:`~riemann_tre.figures.views.show_result` for notebooks.
animation
    The GIF of the tennis racket effect (imported on demand: ``riemann_tre.figures.animation``).
"""

from riemann_tre.figures.style import (  # isort: skip  (first: it selects the backend)
    BLUE,
    COLUMN,
    FULL,
    GREY_MARGIN,
    MIN_FONT,
    OKABE_ITO,
    RED,
    STYLE,
    STYLE_NAME,
    PaperFigure,
    figure_png,
    label_panels,
    lightness,
    paper_style,
    save_figure,
)
from riemann_tre.figures.display import DisplayScale
from riemann_tre.figures.dynamics import (
    phase_space_figure,
    plot_phase_space,
    plot_twist_map,
    twist_map_figure,
)
from riemann_tre.figures.effects import (
    ReferenceCurve,
    flip_curve_figure,
    monster_figure,
    plot_flip_curve,
    plot_monster_curves,
    plot_twist_curve,
    twist_curve_figure,
)
from riemann_tre.figures.maps import (
    domain_coloring_figure,
    plot_domain_coloring,
    plot_sheets_3d,
    sheets_3d_figure,
)
from riemann_tre.figures.samplers import (
    FlipCurve,
    MonsterCurve,
    TwistCurve,
    flip_curve,
    monster_curve,
    twist_curve,
)
from riemann_tre.figures.surface import plot_riemann_surface, surface_figure
from riemann_tre.figures.views import FigureView, ResultView, SurfaceView, show, show_result

__all__ = [
    "BLUE",
    "COLUMN",
    "FULL",
    "GREY_MARGIN",
    "MIN_FONT",
    "label_panels",
    "lightness",
    "OKABE_ITO",
    "PaperFigure",
    "RED",
    "STYLE",
    "STYLE_NAME",
    "DisplayScale",
    "FigureView",
    "FlipCurve",
    "MonsterCurve",
    "ReferenceCurve",
    "ResultView",
    "SurfaceView",
    "TwistCurve",
    "domain_coloring_figure",
    "figure_png",
    "flip_curve",
    "flip_curve_figure",
    "monster_curve",
    "monster_figure",
    "paper_style",
    "phase_space_figure",
    "plot_domain_coloring",
    "plot_flip_curve",
    "plot_monster_curves",
    "plot_phase_space",
    "plot_riemann_surface",
    "plot_sheets_3d",
    "plot_twist_curve",
    "plot_twist_map",
    "save_figure",
    "sheets_3d_figure",
    "show",
    "show_result",
    "surface_figure",
    "twist_curve",
    "twist_curve_figure",
    "twist_map_figure",
]

r"""Notebook views: objects that Jupyter displays through their rich reprs.

* :func:`show` / :class:`FigureView`: any figure as PNG, exactly once (detached from pyplot).
* :class:`SurfaceView`: the Riemann surface of Fig. 3 for given parameters and ``u``.
* :func:`show_result` / :class:`ResultView`: a :class:`~riemann_tre.core.result.Result` as an
  HTML table.
"""

from __future__ import annotations

from typing import Any, Literal

import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from riemann_tre.figures.style import figure_of, figure_png
from riemann_tre.figures.surface import plot_riemann_surface
from riemann_tre.geometry.params import Parameters

__all__ = ["FigureView", "ResultView", "SurfaceView", "show", "show_result"]


class FigureView:
    """A figure for rich display: Jupyter shows it through ``_repr_png_``, once,
    whatever the matplotlib backend (the figure is detached from pyplot)."""

    def __init__(self, fig: Figure, dpi: int = 110) -> None:
        self.figure = fig
        self.dpi = dpi
        plt.close(fig)

    def _repr_png_(self) -> bytes:
        return figure_png(self.figure, dpi=self.dpi)

    def savefig(self, path: Any, **kw: Any) -> None:
        """Save the figure (:meth:`matplotlib.figure.Figure.savefig`: any format, any
        ``dpi``; a figure of :mod:`riemann_tre.figures` saves in the paper style)."""
        self.figure.savefig(path, **kw)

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
    :func:`~riemann_tre.figures.surface.plot_riemann_surface` (``_repr_png_``); :meth:`figure`
    returns a fresh Figure (a :class:`~riemann_tre.figures.style.PaperFigure`) and
    :meth:`savefig` saves one, at any ``dpi``, in the paper style.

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
        return figure_of(ax)

    def _repr_png_(self) -> bytes:
        fig = self.figure()
        try:
            return figure_png(fig, dpi=self.dpi)
        finally:
            plt.close(fig)

    def savefig(self, path: Any, **kw: Any) -> None:
        """Draw the surface and save it (:meth:`matplotlib.figure.Figure.savefig`: any format,
        any ``dpi``, 300 by default, in the paper style); the figure is closed after."""
        fig = self.figure()
        try:
            fig.savefig(path, **kw)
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

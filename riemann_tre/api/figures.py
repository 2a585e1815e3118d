"""The one door from the front-door objects to the figure renderers.

:class:`~riemann_tre.api.surface.Surface`, the cycles and the notebooks draw through the
functions of this module only; it is the single place that knows where the renderers live in
:mod:`riemann_tre.figures`. Every function imports matplotlib (through the renderers) when it
is called, never at import time.

The renderers draw what the library computes and return matplotlib ``Axes`` or ``Figure``
objects; :func:`show` wraps a figure for display in a notebook (PNG, exactly once). The
paper's own figure recipes (caption parameters) are not here: they belong to ``paper_checks``;
a notebook that redraws a figure of the paper passes the caption's numbers to the samplers
(:func:`twist_curve`, :func:`flip_curve`, :func:`monster_curve`) and renderers below.

:func:`_renderer` finds a renderer by name in the modules of :mod:`riemann_tre.figures`
(``surface``, ``samplers``, ``dynamics``, ``style``, ``views``, or the single ``plotting``
module they are being split from), so this door keeps working while that package is
reorganised; the public names it looks up are the same in every layout.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, Literal

from riemann_tre.api._locate import locate
from riemann_tre.geometry.params import Parameters

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

Orientation = Literal["vertical", "horizontal"]

_HOMES = [f"riemann_tre.figures.{m}"
          for m in ("surface", "samplers", "dynamics", "style", "views", "plotting")]


def _renderer(name: str) -> Callable[..., Any]:
    """The public renderer ``name`` of :mod:`riemann_tre.figures`, wherever it lives
    (:func:`riemann_tre.api._locate.locate`)."""
    return locate(name, _HOMES)


def surface(p: Parameters, u: Any, ax: Axes | None = None,
            orientation: Orientation = "horizontal", **kw: Any) -> Axes:
    r"""Fig. 3 for ``p``: both sheets, branch points, cuts, the cycle :math:`\delta` (or
    :math:`\tilde\delta`) through ``u`` and the path :math:`\gamma` from ``u`` to 1 (not to
    scale; see :class:`riemann_tre.figures.plotting.DisplayScale`)."""
    return _renderer("plot_riemann_surface")(p, u, ax, orientation, **kw)


def sheets_3d(p: Parameters, n: int = 61) -> Figure:
    r""":math:`\mathrm{Re}\,y` and :math:`\mathrm{Im}\,y` over the :math:`x`-plane on both
    sheets (two 3-d panels)."""
    import matplotlib.pyplot as plt

    plot = _renderer("plot_sheets_3d")
    with style():
        fig = plt.figure(figsize=(13.0, 5.6))
        for k, part in enumerate(("re", "im")):
            ax = fig.add_subplot(1, 2, k + 1, projection="3d")
            plot(p, part, ax, n=n)
            ax.set_title(("Re" if part == "re" else "Im") + r"$\,y$: upper sheet (blue), "
                         "lower (orange)", fontsize=11)
        fig.subplots_adjust(left=0.02, right=0.96, wspace=0.12)
    return fig


def domain_coloring(p: Parameters, n: int = 300) -> Figure:
    """Domain colouring of ``y`` on the upper and the lower sheet (two panels)."""
    import matplotlib.pyplot as plt

    from riemann_tre.geometry.curve import LOWER, UPPER

    plot = _renderer("plot_domain_coloring")
    with style():
        fig, axes = plt.subplots(2, 1, figsize=(7.5, 8.4))
        plot(p, UPPER, axes[0], n=n)
        plot(p, LOWER, axes[1], n=n)
        fig.tight_layout()
    return fig


def phase_space(a: Any, b: Any, ax: Axes | None = None, **kw: Any) -> Axes:
    """The reduced phase space :math:`(\\psi, \\cos\\theta)` of a body (Fig. 2 style)."""
    return _renderer("plot_phase_space")(a, b, ax, **kw)


def twist_curve(b: Any, c: Any, **kw: Any) -> Any:
    r""":math:`\epsilon_S(a)` over a range of ``a`` (computed), for :func:`plot_twist_curve`."""
    return _renderer("twist_curve")(b, c, **kw)


def plot_twist_curve(curve: Any, ax: Axes | None = None, **kw: Any) -> Axes:
    return _renderer("plot_twist_curve")(curve, ax, **kw)


def flip_curve(a: Any, b: Any, **kw: Any) -> Any:
    r"""The Dzhanibekov precession :math:`\Delta\phi(c)` over a range of ``c`` (computed)."""
    return _renderer("flip_curve")(a, b, **kw)


def plot_flip_curve(curve: Any, ax: Axes | None = None, residual_ax: Axes | None = None,
                    **kw: Any) -> Axes:
    return _renderer("plot_flip_curve")(curve, ax, residual_ax, **kw)


def monster_curve(a: Any, b: Any, c_values: Sequence[float], **kw: Any) -> Any:
    r"""The Monster-flip twist :math:`\epsilon(c)` over given ``c`` values (computed)."""
    return _renderer("monster_curve")(a, b, c_values, **kw)


def plot_monster_curves(curves: Sequence[Any], ax: Axes | None = None, **kw: Any) -> Axes:
    return _renderer("plot_monster_curves")(curves, ax, **kw)


def style() -> Any:
    """The paper's matplotlib style, as a context manager."""
    return _renderer("paper_style")()


def figure_of(ax: Any) -> Figure:
    """The ``Figure`` of an ``Axes`` (laid out), or the figure itself."""
    from matplotlib.figure import Figure

    if isinstance(ax, Figure):
        return ax
    fig = ax.figure
    assert isinstance(fig, Figure)
    with style():
        fig.tight_layout()
    return fig


def png(fig: Figure, dpi: int = 110) -> bytes:
    """Deterministic PNG bytes of ``fig``."""
    return _renderer("figure_png")(fig, dpi=dpi)


def close(fig: Figure) -> None:
    import matplotlib.pyplot as plt

    plt.close(fig)


def show(fig: Any, dpi: int = 110) -> Any:
    """Wrap a figure (or the figure of an axes) for a notebook: shown once, as PNG."""
    return _renderer("show")(figure_of(fig), dpi)

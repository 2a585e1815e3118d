r"""The look of every figure: palette, rcParams, number formatting and deterministic saving.

Importing this module selects matplotlib's non-interactive Agg backend when there is no display
(and no notebook kernel, and no explicit ``MPLBACKEND``), so that the renderers never open a
window; nothing in :mod:`riemann_tre.figures` calls ``plt.show``.

* :data:`OKABE_ITO`, the colour-blind-safe palette, and two roles besides black: :data:`RED`
  (cycles, separatrix, the paper's approximations) and :data:`BLUE` (sky blue: the path
  :math:`\gamma`, oscillating trajectories, :math:`\epsilon_0`, asymptotes). Their CIE
  lightness :math:`L^*` (:func:`lightness`) is 54 and 70, black's 0: any two curves a caption
  tells apart differ by at least :data:`GREY_MARGIN` in grey.
* :data:`STYLE` and :func:`paper_style`, the rcParams every renderer draws under, read from the
  matplotlib style shipped with the package (``plt.style.use("riemann_tre.paper")``,
  :data:`STYLE_NAME`): journal sizes (:data:`COLUMN` = 3.4 in, :data:`FULL` = 7.0 in wide),
  text of at least :data:`MIN_FONT` = 7 pt, one font family (STIX) for text and mathematics,
  TrueType (Type 42) fonts in PDF and text kept as text in SVG.
* :class:`PaperFigure`, the figure every figure function returns: it draws and saves itself in
  that style, so that a plain ``fig.savefig(...)`` gives the journal result.
* :func:`save_figure` and :func:`figure_png`: the same figure gives the same bytes, at the size
  it was drawn (no tight bounding box; the layout is matplotlib's constrained layout).
* :func:`tex_number`, :func:`pi_ticks`, :func:`pi_label`, :func:`label_panels`: labels.
"""

from __future__ import annotations

import io
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path as FilePath
from typing import Any

import matplotlib
import numpy as np

if (
    "matplotlib.pyplot" not in sys.modules
    and not os.environ.get("MPLBACKEND")
    and not os.environ.get("DISPLAY")
    and not os.environ.get("WAYLAND_DISPLAY")
    and "ipykernel" not in sys.modules
    and sys.platform.startswith("linux")
):
    matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

__all__ = [
    "BLUE",
    "COLUMN",
    "FULL",
    "GREY_MARGIN",
    "MIN_FONT",
    "OKABE_ITO",
    "PaperFigure",
    "RED",
    "STYLE",
    "STYLE_NAME",
    "figure_png",
    "label_panels",
    "lightness",
    "paper_style",
    "pi_label",
    "pi_ticks",
    "save_figure",
    "tex_number",
]

#: The Okabe-Ito colour-blind-safe palette.
OKABE_ITO = {
    "black": "#000000",
    "orange": "#E69F00",
    "skyblue": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
}

RED = OKABE_ITO["vermillion"]  #: cycles (the paper's red), the separatrix, approximations
BLUE = OKABE_ITO["skyblue"]  #: gamma, oscillating trajectories, eps_0, asymptotes

#: Journal widths in inches: one column and the full page.
COLUMN, FULL = 3.4, 7.0
#: The smallest text size (points) at the printed size.
MIN_FONT = 7.0
#: The least difference of CIE lightness L* between curves a caption tells apart.
GREY_MARGIN = 15.0

#: The name of the paper style for :func:`matplotlib.pyplot.style.use`: the file
#: ``riemann_tre/paper.mplstyle`` of the installed package (matplotlib resolves a dotted style
#: name ``package.style`` to ``package/style.mplstyle``).
STYLE_NAME = "riemann_tre.paper"


def _style_file() -> Any:
    from importlib.resources import files

    return files("riemann_tre") / "paper.mplstyle"


#: rcParams of the publication look, read from the style file :data:`STYLE_NAME` (one
#: definition): one family (STIX) for text and mathematics, sizes in points at the printed
#: size, one column wide by default, TrueType (Type 42) fonts in PDF, text as text in SVG,
#: the page the size of the figure.
STYLE: dict[str, Any] = {
    k: v for k, v in matplotlib.rc_params_from_file(str(_style_file()),
                                                    use_default_template=False).items()}


@contextmanager
def paper_style() -> Iterator[None]:
    """Context manager applying :data:`STYLE`, the paper style (every figure function draws
    inside it; the same as ``plt.style.context("riemann_tre.paper")``).

    Examples
    --------
    >>> with paper_style():
    ...     print(matplotlib.rcParams["pdf.fonttype"], matplotlib.rcParams["font.serif"])
    42 ['STIXGeneral']
    """
    with plt.rc_context(STYLE):  # type: ignore[arg-type]
        yield


class PaperFigure(Figure):
    """A :class:`~matplotlib.figure.Figure` that draws and saves itself in the paper style
    (:func:`paper_style`), whatever the rcParams of the moment: a plain ``fig.savefig(path)``
    (any format, any ``dpi``) gives the journal result -- Type 42 fonts, STIX for text and
    mathematics, the journal sizes -- and the ticks and labels that matplotlib makes at draw
    time follow the style too. Every figure function of :mod:`riemann_tre.figures` returns
    one.

    Examples
    --------
    >>> fig = new_figure((COLUMN, 2.0))
    >>> isinstance(fig, PaperFigure), fig.get_size_inches().tolist()
    (True, [3.4, 2.0])
    >>> plt.close(fig)
    """

    def set(self, **kwargs: Any) -> Any:
        """Set several properties at once (:meth:`matplotlib.artist.Artist.set`)."""
        return Figure.set(self, **kwargs)

    def draw(self, renderer: Any) -> None:
        """Draw the figure in the paper style (:meth:`matplotlib.figure.Figure.draw`)."""
        with paper_style():
            super().draw(renderer)

    def savefig(self, fname: Any, *args: Any, **kwargs: Any) -> None:
        """Save the figure in the paper style (:meth:`matplotlib.figure.Figure.savefig`; the
        arguments as there: any format, any ``dpi``, 300 by default)."""
        with paper_style():
            super().savefig(fname, *args, **kwargs)


def new_figure(figsize: tuple[float, float], **kw: Any) -> Figure:
    """A new :class:`PaperFigure` of ``figsize`` inches with the constrained layout (call
    inside :func:`paper_style`)."""
    kw.setdefault("FigureClass", PaperFigure)
    return plt.figure(figsize=figsize, layout="constrained", **kw)


def new_axes(ax: Axes | None, figsize: tuple[float, float], **kw: Any) -> Axes:
    """``ax`` itself, or the single axes of a new figure of size ``figsize`` (inches)."""
    if ax is not None:
        return ax
    return new_figure(figsize).add_subplot(1, 1, 1, **kw)


def figure_of(ax: Axes) -> Figure:
    """The figure of ``ax``."""
    fig = ax.figure
    assert isinstance(fig, Figure)
    return fig


def label_panels(axes: Any, *, start: str = "a") -> None:
    """Put ``(a)``, ``(b)``, ... in front of each panel's title, left-aligned (so that the
    label and the title cannot collide, and the constrained layout keeps both clear of the
    rest); the title text gets the ``gid`` ``"panel-label:a"``, ...

    Examples
    --------
    >>> fig, axes = plt.subplots(1, 2)
    >>> _ = axes[0].set_title("first")
    >>> label_panels(axes)
    >>> [ax.get_title(loc="left") for ax in axes], axes[0].get_title()
    (['(a)  first', '(b)'], '')
    >>> plt.close(fig)
    """
    for k, ax in enumerate(axes):
        letter = chr(ord(start) + k)
        title = ax.get_title()
        ax.set_title("")
        t = ax.set_title(f"({letter})" + (f"  {title}" if title else ""), loc="left")
        t.set_gid(f"panel-label:{letter}")


def lightness(colour: Any) -> float:
    """CIE :math:`L^*` (0 black, 100 white) of a colour: its grey level in print.

    Examples
    --------
    >>> [round(lightness(OKABE_ITO[k])) for k in ("black", "vermillion", "skyblue")]
    [0, 54, 70]
    """
    from matplotlib.colors import to_rgb

    rgb = np.asarray(to_rgb(colour))
    lin = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    y = float(lin @ np.array([0.2126, 0.7152, 0.0722]))
    return 116 * y ** (1 / 3) - 16 if y > 216 / 24389 else 24389 / 27 * y


# --- saving -------------------------------------------------------------------------------
def save_figure(fig: Figure, path: str | os.PathLike[str], *, dpi: int = 200,
                **kw: Any) -> FilePath:
    """Save ``fig`` reproducibly: the same figure gives the same bytes.

    The format follows the suffix. PNG is written without the ``Software`` tag, PDF without
    ``CreationDate`` and ``Producer``, SVG without ``Date`` and with a fixed
    ``svg.hashsalt`` (the ids of clip paths). The page is the figure's size (no tight
    bounding box, unless ``bbox_inches="tight"`` is passed); fonts are embedded as TrueType
    in PDF and text stays text in SVG.

    Returns
    -------
    pathlib.Path
    """
    path = FilePath(path)
    fmt = path.suffix.lower().lstrip(".")
    meta: dict[str, Any]
    if fmt == "png":
        meta = {"Software": None}
    elif fmt == "pdf":
        meta = {"CreationDate": None, "Producer": None}
    elif fmt == "svg":
        meta = {"Date": None}
    else:
        meta = {}
    kw.setdefault("metadata", meta)
    freeze_layout(fig)
    # drawn in the paper style: ticks and labels that matplotlib makes at draw time follow it
    with paper_style(), plt.rc_context({"pdf.compression": 6}):
        fig.savefig(path, dpi=dpi, format=fmt or None, **kw)
    return path


def freeze_layout(fig: Figure) -> None:
    """Run the figure's layout engine once (in the paper style) and keep the result: every
    later save draws the same positions, so that the same figure gives the same bytes (the
    constrained layout would otherwise move the axes a little at each draw)."""
    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    engine = fig.get_layout_engine()
    if engine is None or isinstance(engine, PlaceHolderLayoutEngine):
        return
    with paper_style():
        fig.draw_without_rendering()
    fig.set_layout_engine("none")


def figure_png(fig: Figure, *, dpi: int = 110) -> bytes:
    """PNG bytes of ``fig`` (deterministic, as :func:`save_figure`)."""
    buf = io.BytesIO()
    freeze_layout(fig)
    with paper_style():
        fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None})
    return buf.getvalue()


# --- labels -------------------------------------------------------------------------------
def tex_number(x: Any) -> str:
    r"""A compact mathtext rendering of a number.

    Examples
    --------
    >>> tex_number(1e-9), tex_number(12.54), tex_number("-1.26e-4"), tex_number(0)
    ('10^{-9}', '12.54', '-1.26\\times 10^{-4}', '0')
    >>> tex_number("x")
    'x'
    """
    try:
        v = float(x)
    except (TypeError, ValueError):
        return str(x)
    if v == 0:
        return "0"
    av = abs(v)
    if 1e-3 <= av < 1e4:
        s = f"{v:.4g}"
        return s
    mant, exp = f"{v:.3e}".split("e")
    mant_f = float(mant)
    e = int(exp)
    if abs(abs(mant_f) - 1) < 1e-12:
        return ("-" if mant_f < 0 else "") + f"10^{{{e}}}"
    return f"{mant_f:.3g}" + r"\times 10^{" + str(e) + "}"


def tex_sci(x: float, digits: int = 3) -> str:
    r"""``x`` rounded to ``digits`` significant digits, by :func:`tex_number`
    (``1.26\times 10^{-4}``)."""
    return tex_number(float(f"{x:.{digits}g}"))


def pi_ticks(ax: Axes, lo: float, hi: float, axis: str = "x") -> None:
    r"""Ticks at the multiples of :math:`\pi/2` in ``[lo, hi]`` labelled
    :math:`-\pi, -\pi/2, 0, \dots`; on a narrow range (fewer than 2 such multiples) the step is
    halved until at least 2 ticks fit (:math:`\pi/4`, :math:`\pi/8`, ...). Nothing changes when
    more than 9 would be drawn.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> pi_ticks(ax, -np.pi / 2 - 0.45, -np.pi / 2 + 0.45)
    >>> [t.get_text() for t in ax.get_xticklabels()]
    ['$-5\\pi/8$', '$-\\pi/2$', '$-3\\pi/8$']
    >>> plt.close(fig)
    """
    den = 2
    while True:
        step = np.pi / den
        ks = np.arange(np.ceil(lo / step - 1e-9), np.floor(hi / step + 1e-9) + 1).astype(int)
        if ks.size >= 2 or den >= 64:
            break
        den *= 2
    if ks.size > 9 or ks.size < 2:
        return
    labels = [_pi_fraction(int(k), den) for k in ks]
    if axis == "x":
        ax.set_xticks(ks * step, labels)
    else:
        ax.set_yticks(ks * step, labels)


def _pi_fraction(k: int, den: int) -> str:
    from math import gcd

    if k == 0:
        return "$0$"
    g = gcd(abs(k), den)
    num, d = k // g, den // g
    sign = "-" if num < 0 else ""
    top = r"\pi" if abs(num) == 1 else rf"{abs(num)}\pi"
    return f"${sign}{top}$" if d == 1 else f"${sign}{top}/{d}$"


def pi_label(t: float) -> str:
    r"""The mathtext label of the multiple of :math:`\pi/2` nearest ``t``.

    Examples
    --------
    >>> [pi_label(k * np.pi / 2) for k in range(5)]
    ['$0$', '$\\pi/2$', '$\\pi$', '$3\\pi/2$', '$2\\pi$']
    """
    k = int(round(t / (np.pi / 2)))
    if k == 0:
        return "$0$"
    if k % 2 == 0:
        return r"$\pi$" if k == 2 else rf"${k // 2}\pi$"
    return r"$\pi/2$" if k == 1 else rf"${k}\pi/2$"

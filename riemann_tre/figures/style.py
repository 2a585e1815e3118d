r"""The look of every figure: palette, rcParams, number formatting and deterministic saving.

Importing this module selects matplotlib's non-interactive Agg backend when there is no display
(and no notebook kernel, and no explicit ``MPLBACKEND``), so that the renderers never open a
window; nothing in :mod:`riemann_tre.figures` calls ``plt.show``.

* :data:`OKABE_ITO`, the colour-blind-safe palette, and the three roles :data:`RED` (cycles,
  separatrix, the paper's approximations), :data:`GREEN` (the path :math:`\gamma`) and
  :data:`BLUE` (oscillating trajectories, :math:`\epsilon_0`).
* :data:`STYLE` and :func:`paper_style`, the rcParams every renderer draws under.
* :func:`save_figure` and :func:`figure_png`: the same figure gives the same bytes.
* :func:`tex_number`, :func:`pi_ticks`, :func:`pi_label`: mathtext labels.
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
    "GREEN",
    "OKABE_ITO",
    "RED",
    "STYLE",
    "figure_png",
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
GREEN = OKABE_ITO["green"]  #: the path gamma
BLUE = OKABE_ITO["blue"]  #: oscillating trajectories, eps_0

#: rcParams of the publication look (mathtext in Computer Modern, legible sizes).
STYLE: dict[str, Any] = {
    "font.family": "serif",
    "font.serif": ["DejaVu Serif"],
    "mathtext.fontset": "cm",
    "font.size": 11,
    "axes.labelsize": 12,
    "axes.titlesize": 12,
    "legend.fontsize": 10,
    "xtick.labelsize": 10,
    "ytick.labelsize": 10,
    "axes.linewidth": 0.8,
    "lines.linewidth": 1.4,
    "savefig.bbox": "tight",
    "svg.hashsalt": "riemann_tre",
    "image.cmap": "cividis",
}


@contextmanager
def paper_style() -> Iterator[None]:
    """Context manager applying :data:`STYLE` (the renderers use it internally)."""
    with plt.rc_context(STYLE):  # type: ignore[arg-type]
        yield


def new_axes(ax: Axes | None, figsize: tuple[float, float], **kw: Any) -> Axes:
    """``ax`` itself, or the single axes of a new figure of size ``figsize`` (inches)."""
    if ax is not None:
        return ax
    fig = plt.figure(figsize=figsize)
    return fig.add_subplot(1, 1, 1, **kw)


def figure_of(ax: Axes) -> Figure:
    """The figure of ``ax``, laid out tightly in the paper style."""
    fig = ax.figure
    assert isinstance(fig, Figure)
    with paper_style():
        fig.tight_layout()
    return fig


# --- saving -------------------------------------------------------------------------------
def save_figure(fig: Figure, path: str | os.PathLike[str], *, dpi: int = 200,
                **kw: Any) -> FilePath:
    """Save ``fig`` reproducibly: the same figure gives the same bytes.

    The format follows the suffix. PNG is written without the ``Software`` tag, PDF without
    ``CreationDate`` and ``Producer``, SVG without ``Date`` and with a fixed
    ``svg.hashsalt`` (the ids of clip paths).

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
    kw.setdefault("bbox_inches", "tight")
    with plt.rc_context({"svg.hashsalt": "riemann_tre", "pdf.compression": 6}):
        fig.savefig(path, dpi=dpi, format=fmt or None, **kw)
    return path


def figure_png(fig: Figure, *, dpi: int = 110) -> bytes:
    """PNG bytes of ``fig`` (deterministic, as :func:`save_figure`)."""
    buf = io.BytesIO()
    with plt.rc_context({"svg.hashsalt": "riemann_tre"}):
        fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None},
                    bbox_inches="tight")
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
    r"""Ticks at the multiples of :math:`\pi/2` in ``[lo, hi]`` labelled ``-\pi, -\pi/2, 0,
    ...`` (nothing is changed when fewer than 2 or more than 9 would be drawn)."""
    step = np.pi / 2
    ks = np.arange(np.ceil(lo / step - 1e-9), np.floor(hi / step + 1e-9) + 1).astype(int)
    if ks.size > 9 or ks.size < 2:
        return
    names = {0: "0", 1: r"\pi/2", -1: r"-\pi/2", 2: r"\pi", -2: r"-\pi"}
    labels = [f"${names[k]}$" if k in names else (rf"${k // 2}\pi$" if k % 2 == 0
                                                  else rf"${k}\pi/2$") for k in ks]
    if axis == "x":
        ax.set_xticks(ks * step, labels)
    else:
        ax.set_yticks(ks * step, labels)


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

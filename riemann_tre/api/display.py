"""Pictures for Jupyter: the PNG side of the front-door objects' rich display.

Every object of :mod:`riemann_tre.api` shows itself in a notebook through ``_repr_html_`` (a
table of its numbers, built by :func:`riemann_tre.core.display.html_table`, the helper the
library's named results share) and, where a picture exists, ``_repr_png_``. This module holds
the PNG rendering: matplotlib is imported only when a picture is actually asked for, so
``import riemann_tre`` stays light.
"""

from __future__ import annotations

from typing import Any


def png_of(draw: Any, dpi: int = 90) -> bytes:
    """PNG bytes of the figure returned by ``draw()`` (closed afterwards)."""
    from riemann_tre.api import figures

    fig = draw()
    try:
        return figures.png(fig, dpi=dpi)
    finally:
        figures.close(fig)


class Picture:
    """A picture for a notebook: ``draw()`` makes a matplotlib figure when the notebook asks
    for the PNG (``_repr_png_``), not before; the figure is closed after rendering."""

    __slots__ = ("draw", "dpi", "label")

    def __init__(self, draw: Any, dpi: int = 80, label: str = "picture") -> None:
        self.draw = draw
        self.dpi = dpi
        self.label = label

    def _repr_png_(self) -> bytes:
        return png_of(self.draw, self.dpi)

    def __repr__(self) -> str:
        return f"<Picture: {self.label}>"

r"""The certified verdict maps of the real-body atlas, in the paper's style, for notebooks.

The atlas itself (cells, certificates, the index) is :mod:`riemann_tre.sweep.verdicts`; the
map is drawn there with matplotlib directly, as every atlas of the sweep layer is (the sweep
layer, below this one, may not import :mod:`riemann_tre.figures`, and ``riemann-tre atlas
verdicts`` lives in it). :func:`verdict_map` draws the same map from a folder inside the paper
style (:func:`~riemann_tre.figures.style.paper_style`) and returns a
:class:`~riemann_tre.figures.style.PaperFigure`.

>>> import tempfile
>>> verdict_map(tempfile.mkdtemp(), "h_bound")  # doctest: +IGNORE_EXCEPTION_DETAIL
Traceback (most recent call last):
ParameterError: no atlas of 'h_bound' in ...
"""

from __future__ import annotations

import os
from typing import Any

from riemann_tre.figures.style import FULL, new_figure, paper_style

__all__ = ["verdict_map", "verdict_summary"]


def verdict_map(folder: str | os.PathLike[str] | None, statement: str, *,
                c_slice: Any = "1/2", bodies: Any = None) -> Any:
    r"""The verdict map of ``statement`` from the atlas ``folder`` (``None``: the environment
    variable ``RIEMANN_TRE_ATLAS_DIR`` or ``atlas/``): the cells over the normalised square
    :math:`x = a/(1 + a)`, :math:`y = b(a + 2)`, over :math:`(a, b)` with the real-body boundary
    :math:`b = 1/(a + 2)`, and the stated :math:`c` range along the slice ``y = c_slice``;
    proved light grey, fails dark grey hatched ``////``, undecided white hatched ``xx``;
    the bodies of Table 1 (entry-point group ``riemann_tre.bodies``) marked.

    Raises
    ------
    ParameterError
        The folder holds no atlas of ``statement``.
    """
    from fractions import Fraction

    from riemann_tre.core.errors import ParameterError
    from riemann_tre.sweep.verdict_maps import draw_verdicts
    from riemann_tre.sweep.verdicts import DEFAULT_DIR, STATEMENTS, load_index

    index = load_index(folder, statement)
    if index is None:
        raise ParameterError(f"no atlas of {statement!r} in {folder or DEFAULT_DIR}")
    n = 3 if STATEMENTS[statement].has_c else 2  # the Monster flip's c > 0: no c slice
    with paper_style():
        fig = new_figure((FULL, 2.6))
        axes = [fig.add_subplot(1, n, k) for k in range(1, n + 1)]
        draw_verdicts(index, axes=axes, bodies=bodies, c_slice=Fraction(c_slice))
    return fig


def verdict_summary(folder: str | os.PathLike[str] | None, statement: str) -> dict[str, Any]:
    """The areas and counts of the verdicts (:func:`riemann_tre.sweep.verdicts.summary`)."""
    from riemann_tre.core.errors import ParameterError
    from riemann_tre.sweep.verdicts import load_index, summary

    index = load_index(folder, statement)
    if index is None:
        raise ParameterError(f"no atlas of {statement!r} in {folder}")
    return summary(index)

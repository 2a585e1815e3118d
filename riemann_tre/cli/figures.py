"""Sub-commands ``figures`` and ``animate`` of ``riemann-tre`` (registered on import by
:mod:`.cli`).

``riemann-tre figures [--out DIR] [--select NAME[,NAME...]] [--format png|pdf|svg]`` writes one
file per figure of :data:`paper_checks.figures.FIGURES` (``fig2.png``, ``fig3.png``, ...,
``fig10.png``) and prints the paths (``--json``: ``{"files": [...]}``).
``riemann-tre animate [--body NAME] [--out FILE]`` writes the GIF of
:func:`riemann_tre.figures.animation.animate`.
"""

from __future__ import annotations

import argparse
import inspect
from typing import Any

from riemann_tre.cli.main import _number, command

FORMATS = ("png", "pdf", "svg")


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {v}")
    return v


def selected_names(select: str | None) -> list[str]:
    """The figure names chosen by ``--select`` (comma-separated; all when ``None``).

    Raises
    ------
    ParameterError
        An unknown name; the message lists the allowed ones.
    """
    from paper_checks.figures import FIGURES  # transitional: the CLI branch moves this
    from riemann_tre.core.errors import ParameterError

    if select is None:
        return list(FIGURES)
    names = [s.strip() for s in select.split(",") if s.strip()]
    bad = [s for s in names if s not in FIGURES]
    if bad or not names:
        raise ParameterError(
            f"unknown figure {', '.join(map(repr, bad)) or repr(select)}; allowed: "
            f"{', '.join(FIGURES)}"
        )
    return list(dict.fromkeys(names))


# --- figures --------------------------------------------------------------------------------
@command("figures", "write the paper's figures (Fig. 2, 3, 7, 8, Dzhanibekov, 9, 10) to files")
def _cmd_figures(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("--out", default="figures", help="output directory (default: figures)")
    sp.add_argument("--select", metavar="NAME", help="comma-separated figure names (default: "
                    "all of fig2, fig3, fig3_3d, fig3_domain, fig7, fig8, fig_dzhanibekov, fig9, "
                    "fig10)")
    sp.add_argument("--format", choices=FORMATS, default="png", help="file format (png)")
    sp.add_argument("--dpi", type=_positive_int, default=200, help="raster resolution (200)")


def _run_figures(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    import os

    import matplotlib.pyplot as plt

    from paper_checks.figures import FIGURES  # transitional: the CLI branch moves this
    from riemann_tre.figures.style import save_figure

    names = selected_names(ns.select)
    os.makedirs(ns.out, exist_ok=True)
    files = []
    for name in names:
        recipe = FIGURES[name]
        kw = {"dps": ns.dps} if "dps" in inspect.signature(recipe).parameters else {}
        fig = recipe(**kw)
        try:
            path = save_figure(fig, os.path.join(ns.out, f"{name}.{ns.format}"), dpi=ns.dpi)
        finally:
            plt.close(fig)
        files.append(str(path))
    return {"files": files}, "\n".join(files)


_cmd_figures.run = _run_figures  # type: ignore[attr-defined]


# --- animate --------------------------------------------------------------------------------
@command("animate", "a GIF of the tennis racket effect (a body thrown about its y-axis)")
def _cmd_animate(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("--body", default="racket",
                    help="racket (default), book, phone, wingnut or skateboard (Table 1)")
    sp.add_argument("--out", default="tre.gif", help="output GIF (default: tre.gif)")
    sp.add_argument("--frames", type=_positive_int, default=60, help="number of frames (60)")
    sp.add_argument("--fps", type=_positive_int, default=20, help="frames per second (20)")
    sp.add_argument("--c", type=_number, default="0",
                    help="trajectory c = 2 I_y H / J^2 - 1 (default 0, the separatrix)")


def _run_animate(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from riemann_tre.core.errors import ParameterError
    from riemann_tre.figures.animation import animate
    from riemann_tre.mechanics.body import body as named_body

    if ns.frames < 2:
        raise ParameterError(f"--frames must be at least 2, got {ns.frames}")
    path = animate(named_body(ns.body), ns.out, frames=ns.frames, fps=ns.fps, c=ns.c,
                   dps=ns.dps)
    return {"files": [str(path)], "body": ns.body, "frames": ns.frames, "fps": ns.fps,
            "c": ns.c}, str(path)


_cmd_animate.run = _run_animate  # type: ignore[attr-defined]

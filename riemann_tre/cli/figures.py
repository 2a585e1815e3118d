"""Sub-command ``animate`` of ``riemann-tre`` (registered on import).

``riemann-tre animate [--body NAME] [--out FILE]`` writes the GIF of
:func:`riemann_tre.figures.animation.animate`; ``NAME`` is a named body of an installed
catalogue (entry-point group ``riemann_tre.bodies``, see
:func:`riemann_tre.mechanics.body.body`). The paper's figures (``riemann-tre figures``) are a
plug-in command of ``paper_checks``.
"""

from __future__ import annotations

import argparse
import os

from riemann_tre.cli.options import bounded_int, limit_help, number
from riemann_tre.cli.registry import Output, command


def writable_file(path: str) -> str:
    """``path`` if its folder exists (or can be made) and can be written; else ``OSError``."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    if not os.access(folder, os.W_OK):
        raise PermissionError(13, "cannot write into the folder", folder)
    return path


def _args_animate(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("--body", default="racket",
                    help="a named body (default racket; with paper_checks: racket, book, phone, "
                         "wingnut or skateboard of Table 1)")
    sp.add_argument("--out", default="tre.gif", help="output GIF (default: tre.gif)")
    sp.add_argument("--frames", type=bounded_int("--frames"), default=60, metavar="N",
                    help=limit_help("--frames", "number of frames (default 60)"))
    sp.add_argument("--fps", type=bounded_int("--fps"), default=20, metavar="N",
                    help=limit_help("--fps", "frames per second (default 20)"))
    sp.add_argument("--c", type=number, default="0", metavar="C",
                    help="trajectory c = 2 I_y H / J^2 - 1 (default 0, the separatrix)")


@command("animate", "a GIF of the tennis racket effect (a body thrown about its y-axis)",
         args=_args_animate)
def run_animate(ns: argparse.Namespace) -> Output:
    from riemann_tre.figures.animation import animate
    from riemann_tre.mechanics.body import body

    bd = body(ns.body)
    writable_file(ns.out)
    path = animate(bd, ns.out, frames=ns.frames, fps=ns.fps, c=ns.c, dps=ns.dps)
    return Output({"files": [str(path)], "body": ns.body, "frames": ns.frames, "fps": ns.fps,
                   "c": ns.c}, str(path))

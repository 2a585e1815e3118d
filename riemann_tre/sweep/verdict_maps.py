r"""The maps of the real-body atlas: the certified verdicts over :math:`(a, b)` and the boundary.

matplotlib directly, as the other atlases of the sweep layer (which does not import
:mod:`riemann_tre.figures`; :func:`riemann_tre.figures.verdicts.verdict_map` is the same map in
the paper's style for notebooks). :func:`draw_verdicts` draws one statement's cells (proved
light grey, fails dark grey hatched, undecided white cross-hatched: readable in grey) over the
normalised square and over :math:`(a, b)` with the real-body boundary :math:`b = 1/(a + 2)` and
Table 1's bodies, and the statement's :math:`c` range along a slice; :func:`draw_boundary` the
band of :mod:`.boundary` along a slice.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from fractions import Fraction
from typing import Any

from riemann_tre.core.errors import ParameterError
from riemann_tre.sweep.boundary import BOUNDARY, SIGNS
from riemann_tre.sweep.verdicts import (
    DEFAULT_DIR,
    STATEMENTS,
    U0,
    Cell,
    Statement,
    _q,
    load_index,
    to_xy,
)

__all__ = ["LOOK", "draw_boundary", "draw_folder", "draw_verdicts", "table1_bodies"]

#: Grey levels and hatches of the verdicts: readable in grey and in colour-blind vision.
LOOK: dict[str, dict[str, Any]] = {"proved": {"facecolor": "0.82", "hatch": None},
        "fails": {"facecolor": "0.35", "hatch": "////"},
        "undecided": {"facecolor": "white", "hatch": "xx"}}


def table1_bodies() -> list[tuple[str, Fraction, Fraction]]:
    """The named bodies of the installed catalogues (entry-point group ``riemann_tre.bodies``:
    Table 1's with ``paper_checks``), as ``(name, a, b)``; none without a catalogue."""
    from riemann_tre.mechanics.body import body, body_names

    out = []
    for n in body_names():
        bd = body(n)
        out.append((n, Fraction(bd.a), Fraction(bd.b)))
    return out


def _cell_ab_polygon(r: Mapping[str, Any], n: int = 12) -> list[tuple[float, float]]:
    """The cell as a polygon in (a, b): vertical sides a = a0, a1 and the curves
    b = y/(a + 2) for y = y0, y1 (sampled at ``n`` points of x)."""
    c = Cell.from_json(r)
    xs = [c.x0 + (c.x1 - c.x0) * k / n for k in range(n + 1)]
    a = [float(x / (1 - x)) if x < 1 else float("inf") for x in xs]
    lower = [(ai, float(c.y0) / (ai + 2)) for ai in a]
    upper = [(ai, float(c.y1) / (ai + 2)) for ai in reversed(a)]
    return lower + upper


def draw_verdicts(index: Mapping[str, Any], *, axes: Any = None, bodies: Any = None,
                  c_slice: Any = Fraction(1, 2)) -> Any:
    r"""Draw the verdict map of an index on three axes (two for a statement without a
    :math:`c` range of its own, such as the Monster flip's every :math:`c > 0`; created when
    ``axes`` is ``None``): the cells in the normalised square :math:`(x, y)`, the same cells
    over :math:`(a, b)` (log axes, the real-body boundary :math:`b = 1/(a + 2)`), and, for a
    statement with :math:`c`, its certified :math:`c` range :math:`|c| \le c_T(a, b)` along the
    slice :math:`y = b(a + 2) =` ``c_slice``, shaded by the verdict of the cells the slice
    crosses. Bodies (``None``: :func:`table1_bodies`) are marked and named; the statement in
    full, wrapped, is the title. Returns the figure."""
    import textwrap

    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch, Polygon, Rectangle

    st = STATEMENTS[index["config"]["statement"]]
    title = textwrap.wrap(f"{st.id}: {st.says}", 150 if st.has_c else 100)
    if axes is None:
        n = 3 if st.has_c else 2
        fig, axes = plt.subplots(1, n, figsize=(11 if st.has_c else 7.6, 3.6 + 0.12 * len(
            title)))  # a fixed layout: constrained layout moves with the labels
        fig.subplots_adjust(left=0.06 * 3 / n, right=0.985, bottom=0.14,
                            top=0.85 - 0.035 * (len(title) - 1), wspace=0.3)
    ax_xy, ax_ab = axes[0], axes[1]
    fig = ax_xy.figure
    bodies = table1_bodies() if bodies is None else bodies
    for r in index["cells"]:
        c = Cell.from_json(r)
        look = LOOK[r["verdict"]]
        kw = {"facecolor": look["facecolor"], "hatch": look["hatch"], "edgecolor": "0.5",
              "linewidth": 0.15}
        ax_xy.add_patch(Rectangle((float(c.x0), float(c.y0)), float(c.x1 - c.x0),
                                  float(c.y1 - c.y0), **kw))
        if c.x1 < 1 and c.x0 > 0 and c.y0 > 0:
            ax_ab.add_patch(Polygon(_cell_ab_polygon(r), closed=True, **kw))
    ax_xy.set_xlim(0, 1)
    ax_xy.set_ylim(0, 1.0)
    ax_xy.set_xlabel(r"$x = a/(1 + a)$")
    ax_xy.set_ylabel(r"$y = b\,(a + 2)$")
    ax_xy.set_title("normalised domain ($y = 1$: $b = 1/(a+2)$)", fontsize=9)
    import numpy as np

    aa = np.logspace(-3, 4, 400)
    ax_ab.plot(aa, 1 / (aa + 2), color="k", lw=1.0, label=r"$b = 1/(a + 2)$")
    ax_ab.set_xscale("log")
    ax_ab.set_yscale("log")
    ax_ab.set_xlim(1e-3, 1e4)
    ax_ab.set_ylim(1e-5, 0.7)
    ax_ab.set_xlabel("$a$")
    ax_ab.set_ylabel("$b$")
    ax_ab.set_title("over $(a, b)$: real bodies below the line", fontsize=9)
    for name, a, b in bodies:
        x, y = to_xy(a, b)
        for ax, (px, py) in ((ax_xy, (float(x), float(y))), (ax_ab, (float(a), float(b)))):
            ax.plot([px], [py], marker="o", ms=4, mfc="white", mec="k", mew=1.0, ls="none")
            ax.annotate(name, (px, py), xytext=(3, 3), textcoords="offset points", fontsize=7)
    if st.claim.startswith("monster"):
        # the curves ab = const of Sec. V: the printed bound and lemma L4's (C*/2 pi)^2
        import math

        xs = np.linspace(0.02, 0.999, 300)
        printed = (math.log(1 + math.sqrt(2)) / math.pi) ** 2
        c_star = math.gamma(0.25) * math.gamma(0.5) / math.gamma(0.75) / 2
        for k, ls, lab in ((printed, "--", f"$ab = {printed:.4f}$ (printed)"),
                           ((c_star / (2 * math.pi)) ** 2, ":",
                            f"$ab = {(c_star / (2 * math.pi)) ** 2:.4f}$ ($(C_*/2\\pi)^2$)")):
            ax_xy.plot(xs, k * (2 - xs) / xs, color="k", lw=0.9, ls=ls, label=lab)
            ax_ab.plot(aa, k / aa, color="k", lw=0.9, ls=ls)
        ax_xy.legend(fontsize=6, loc="lower right")
    handles = [Patch(facecolor=LOOK[k]["facecolor"], hatch=LOOK[k]["hatch"], edgecolor="0.3",
                     label=k) for k in ("proved", "fails", "undecided")]
    ax_ab.legend(handles=handles + ax_ab.get_lines()[:1], fontsize=7, loc="lower left")
    if len(axes) > 2:
        _draw_c_slice(axes[2], index, st, Fraction(c_slice))
    fig.suptitle("\n".join(title), fontsize=8)
    return fig


def _draw_c_slice(ax: Any, index: Mapping[str, Any], st: Statement, y: Fraction) -> None:
    """The stated c range along the slice y = b(a + 2) = ``y``: each cell the slice crosses
    as the band of its a range, in s = c/c_T(a, b) in [-1, 1] (c in [0, c_max] for the
    Dzhanibekov statement), shaded by its verdict."""
    from matplotlib.patches import Rectangle

    if not st.has_c:
        ax.set_axis_off()
        return
    dzh = st.claim == "dzh_h_bound"
    lo, hi = (0.0, float(Fraction(st.extra["c_max"]))) if dzh else (-1.0, 1.0)
    for r in index["cells"]:
        c = Cell.from_json(r)
        if not (c.y0 <= y <= c.y1) or c.x0 == 0 or c.x1 == 1:
            continue
        a0, a1 = float(c.x0 / (1 - c.x0)), float(c.x1 / (1 - c.x1))
        look = LOOK[r["verdict"]]
        ax.add_patch(Rectangle((a0, lo), a1 - a0, hi - lo, facecolor=look["facecolor"],
                               hatch=look["hatch"], edgecolor="0.5", linewidth=0.15))
    ax.set_xscale("log")
    ax.set_xlim(1e-3, 1e4)
    ax.set_ylim(lo, hi)
    ax.set_xlabel(f"$a$ (slice $b(a+2) = {_q(y)}$)")
    ax.set_ylabel("$c$" if dzh else "$s = c/c_T(a, b)$")
    ax.set_title("the stated $c$ range: " + ("$0 < c \\leq c_{max}$" if dzh else
                                             "$|c| \\leq c_T = b e^{-2\\pi\\sqrt{ab} - m}$"),
                 fontsize=9)


def draw_folder(folder: str | os.PathLike[str] | None, statement: str, out: str | None = None,
                dpi: int = 200, **kw: Any) -> Any:
    """:func:`draw_verdicts` of the statement's index in ``folder``, saved to ``out`` if
    given (``ParameterError`` when the folder holds no such atlas)."""
    index = load_index(folder, statement)
    if index is None:
        raise ParameterError(f"no atlas of {statement!r} in {folder or DEFAULT_DIR}; run "
                             f"riemann-tre atlas verdicts --statement {statement} first")
    fig = draw_boundary(index, **kw) if statement == BOUNDARY else draw_verdicts(index, **kw)
    if out is not None:
        try:
            fig.savefig(out, dpi=dpi, metadata={"Software": None} if out.endswith(".png")
                        else None)
        except OSError as exc:
            raise ParameterError(f"cannot write {out}: {exc.strerror}") from None
    return fig


def draw_boundary(index: Mapping[str, Any], *, axes: Any = None, y_slice: Any = "1/2") -> Any:
    r"""The certified boundary along the slice :math:`y = b(a + 2) =` ``y_slice``: for each
    sign of :math:`c`, the band :math:`[t_{lo}, t_{hi}]` of :math:`|c/b|` that holds the
    boundary :math:`F(|c/b|) = 2\pi` over each cell the slice crosses (the twist exists below
    the band, not above it), and Theorem 1's range :math:`|c/b| \le e^{-2\pi\sqrt{ab} - m}`."""
    import math

    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    y = Fraction(y_slice)
    if axes is None:
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
        fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.86, wspace=0.25)
    fig = axes[0].figure
    m = 2 * math.log(1 + math.sqrt(2)) / math.sqrt(1 - float(U0)) + 2 * math.log(2)
    for ax, name in zip(axes, SIGNS):
        for r in index["cells"]:
            c = Cell.from_json(r)
            if not (c.y0 <= y <= c.y1):
                continue
            a0, a1 = float(c.x0 / (1 - c.x0)), float(c.x1 / (1 - c.x1))
            s = r[name]
            lo = float(Fraction(s["t_lo"])) if s["t_lo"] else 1e-7
            hi = float(Fraction(s["t_hi"])) if s["t_hi"] else 1.0
            ax.add_patch(Rectangle((a0, 1e-7), a1 - a0, lo - 1e-7, facecolor=LOOK["proved"][
                "facecolor"], edgecolor="0.5", linewidth=0.2))
            ax.add_patch(Rectangle((a0, lo), a1 - a0, hi - lo, facecolor="white",
                                   hatch="xx", edgecolor="0.5", linewidth=0.2))
            if s["t_hi"]:
                ax.add_patch(Rectangle((a0, hi), a1 - a0, 1 - hi, facecolor=LOOK["fails"][
                    "facecolor"], hatch="////", edgecolor="0.5", linewidth=0.2))
        aa = [10 ** (k / 20) for k in range(-40, 81)]
        ax.plot(aa, [math.exp(-2 * math.pi * math.sqrt(ai * float(y) / (ai + 2)) - m)
                     for ai in aa], color="k", lw=1.0, ls="--", label="Theorem 1's $|c| = c_T$")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(1e-2, 1e4)
        ax.set_ylim(1e-7, 1)
        ax.set_xlabel(f"$a$ (slice $b(a+2) = {_q(y)}$)")
        ax.set_ylabel("$|c/b|$")
        ax.set_title(f"${name[0]} {name[1:]}$: twist exists (light) / not (dark)", fontsize=9)
        ax.legend(fontsize=7, loc="lower left")
    return fig

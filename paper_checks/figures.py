r"""The paper's figures: the recipes that call :mod:`riemann_tre.figures` with the captions'
parameters, the notes on what the captions get wrong, and :data:`~paper_checks.figures.FIGURES`.

The library draws for any parameters; what is the paper's -- which body, which ``c``, the
caption's misprint of ``b`` in Fig. 10, Theorem 1's upper bound *as printed* drawn over Fig. 8,
the approximations drawn in the Dzhanibekov figure and Figs. 9, 10 (:data:`FLIP_APPROXIMATION`,
:data:`MONSTER_APPROXIMATION`, from :mod:`paper_checks.formulas`) -- is here.
``riemann-tre figures`` writes one file per key of :data:`FIGURES`.

Recipes
-------
========================  ================================================================
``fig1``                  the racket and its body axes (Fig. 1)
``fig_bodies``            racket, wing nut and skateboard of Table 1 with their axes
``fig_flip_sequence``     six frames of the racket's throw on the separatrix (the animation)
``fig_euler_angles``      the Euler angles of Sup. Sec. II
``fig2``                  reduced phase space, ``a = 12``, ``b = 0.05`` (Fig. 2 caption)
``fig3``                  Riemann surface, racket of Table 1: twist possible / impossible
``fig3_3d``               companion of Fig. 3: Re and Im of ``y`` on both sheets
``fig3_domain``           companion of Fig. 3: domain colouring on both sheets
``fig7``                  twist map of the racket and its zoom
``fig8``                  :math:`\epsilon_S(a)`, ``b = 0.0629``, ``c = 1e-9`` (Fig. 8 caption)
``fig_dzhanibekov``       Dzhanibekov precession, wing nut ``a = 2.92``, ``b = 0.097``
``fig9``                  Monster flip, ``a = 12.65``, ``b = 0.0012`` (Fig. 9 caption)
``fig10``                 Monster flip, ``a = 8.82``, ``b = 0.0078`` (caption) and 0.078
========================  ================================================================
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from paper_checks.formulas import (
    MONSTER_FORMULAS,
    flip_approximation,
    monster_approximation,
    paper_bounds,
)
from paper_checks.printed import FIG2, FIG8, FIG9, FIG10, FIG_DZH
from riemann_tre.figures import (
    ReferenceCurve,
    TwistCurve,
    domain_coloring_figure,
    flip_curve,
    flip_curve_figure,
    monster_curve,
    monster_figure,
    phase_space_figure,
    sheets_3d_figure,
    surface_figure,
    twist_curve,
    twist_curve_figure,
    twist_map_figure,
)
from riemann_tre.figures.animation import body_figure, euler_angles_figure, flip_sequence_figure
from riemann_tre.figures.samplers import Approximation
from riemann_tre.geometry.params import Parameters
from riemann_tre.mechanics.body import Body

__all__ = ["BODIES", "FIG3_IMPOSSIBLE", "FIG3_POSSIBLE", "FIG7", "FIG10_B_VALUES", "FIGURES",
           "FLIP_APPROXIMATION", "MONSTER_APPROXIMATION",
           "fig1", "fig2", "fig3", "fig3_3d", "fig3_domain", "fig7", "fig8", "fig9", "fig10",
           "fig_bodies", "fig_dzhanibekov", "fig_flip_sequence", "printed_bounds"]

#: The racket of Table 1 (a = 12.54, b = 0.06), the body of Figs. 3 and 7.
RACKET = ("12.54", "0.06")
#: Fig. 3 (a schematic in the paper; our choice): the twist is possible for an oscillating
#: trajectory of the racket, c = -1e-3, through u = 0.3 > :math:`|\beta|` = 1/60 (cycle delta) ...
FIG3_POSSIBLE = (Parameters(*RACKET, "-1e-3"), "0.3")
#: ... and impossible for a rotating one, c = 0.01, through u = 0.05 < :math:`|\beta|` = 1/6 (cycle
#: delta-tilde).
FIG3_IMPOSSIBLE = (Parameters(*RACKET, "0.01"), "0.05")
#: Fig. 7: the racket's (a, b).
FIG7 = {"a": RACKET[0], "b": RACKET[1]}
#: Fig. 10: the caption's b = 0.0078 and the skateboard's b = 0.078 of Table 1 (Sup. Sec. II),
#: with the tag shown in each panel's title. With the caption's value ab = 0.069 < 0.079 and for
#: c > 0 the solution lies in the *other* region (eps < eps0), only c < 0 gives eps > eps0, and
#: the approximation is about 16% off; with 0.078 both signs lie above eps0 and the
#: approximation agrees to about 1% for :math:`|c| \lesssim 10^{-4}` -- the caption's 0.0078 is
#: probably a misprint of 0.078.
FIG10_B_VALUES = ((FIG10["b"], " (caption)"), ("0.078", " (Table 1)"))


#: The Dzhanibekov figure's approximation (Sup. Eq. phiapp,
#: :func:`paper_checks.formulas.flip_approximation`).
FLIP_APPROXIMATION = Approximation(lambda p, sol, dps: flip_approximation(p, dps=dps),
                                   r"paper: $[\ln(4b/c) + 2\ln 2]\,/\sqrt{ab}$")
#: The approximation of Figs. 9 and 10 in the region of each solution (Sup. Eqs. epsi1, epsi2,
#: :func:`paper_checks.formulas.monster_approximation`).
MONSTER_APPROXIMATION = Approximation(
    lambda p, sol, dps: monster_approximation(p, sol.region, dps=dps), "approximation",
    {region: tex for region, (_, tex) in MONSTER_FORMULAS.items()})


def _table1_body(key: str, a: str, b: str) -> Body:
    return Body.from_ab(a, b, name=key)


#: Rows of Table 1 drawn as bodies: (key, a, b, shape, title).
BODIES = (("racket", RACKET[0], RACKET[1], "racket", "racket"),
          ("wingnut", "2.92", "0.0972", "box", "wing nut (cuboid of its moments)"),
          ("skateboard", "8.82", "0.078", "box", "skateboard (cuboid of its moments)"))


def fig1() -> Figure:
    """Fig. 1: the tennis racket with its body axes (``a``, ``b`` of Table 1)."""
    key, a, b, shape, title = BODIES[0]
    return body_figure([(_table1_body(key, a, b), shape)], [title])


def fig_bodies() -> Figure:
    """The bodies of Table 1 that the paper discusses, with their body axes."""
    return body_figure([(_table1_body(k, a, b), sh) for k, a, b, sh, _ in BODIES],
                       [t for *_, t in BODIES])


def fig_flip_sequence(*, dps: int = 15) -> Figure:
    r"""The racket's throw on the separatrix ``c = 0`` in six frames (:math:`\Delta\phi` from 0
    to :math:`2\pi`; the head turns by :math:`\pi - 2\epsilon_S`)."""
    key, a, b, _, _ = BODIES[0]
    return flip_sequence_figure(_table1_body(key, a, b), "0", dps=dps)


def fig2() -> Figure:
    """Fig. 2: the reduced phase space (``a = 12``, ``b = 0.05`` as in the caption)."""
    return phase_space_figure(float(FIG2["a"]), float(FIG2["b"]))


def fig3(*, n_samples: int = 160) -> Figure:
    r"""Fig. 3: the Riemann surface of :math:`\omega`, twist possible (:math:`\delta`,
    ``c < 0``, ``u = 0.3``) and impossible (:math:`\tilde\delta`, ``c > 0``, ``u = 0.05``)."""
    (p1, u1), (p2, u2) = FIG3_POSSIBLE, FIG3_IMPOSSIBLE
    return surface_figure(p1, p2, u1, u2, n_samples=n_samples)


def fig3_3d(*, n: int = 61) -> Figure:
    r"""Companion of Fig. 3: :math:`\mathrm{Re}\,y` and :math:`\mathrm{Im}\,y` over the
    :math:`x`-plane on both sheets (the possible case of :func:`fig3`)."""
    return sheets_3d_figure(FIG3_POSSIBLE[0], n=n)


def fig3_domain(*, n: int = 300) -> Figure:
    r"""Companion of Fig. 3: domain colouring of :math:`y` on the upper and lower sheets
    (the impossible case of :func:`fig3`, :math:`\beta < 0`)."""
    return domain_coloring_figure(FIG3_IMPOSSIBLE[0], n=n)


def fig7(*, n: int = 300, levels: int = 16) -> Figure:
    """Fig. 7: the twist map and its zoom (racket, ``a = 12.54``, ``b = 0.06``)."""
    return twist_map_figure(float(FIG7["a"]), float(FIG7["b"]), n=n, levels=levels)


def printed_bounds(curve: TwistCurve, *, dps: int = 15) -> tuple[ReferenceCurve, ReferenceCurve]:
    r"""Theorem 1's upper bound as printed and the bound that Proposition 1 implies, sampled
    at the solutions of ``curve`` (NaN elsewhere), as overlays for Fig. 8.

    * Theorem 1 as printed: :math:`\epsilon_S < \arcsin\exp(-\pi\sqrt{ab} - m/2)`; it lies
      *below* :math:`\epsilon_S` (violated).
    * Proposition 1's :math:`u_S < e^{-2\pi\sqrt{ab} + M(1/2)}`, i.e.
      :math:`\epsilon_S < \arcsin\min(1, e^{-\pi\sqrt{ab} + m/2})` (the sign of :math:`m/2`
      reversed); it holds.

    Both from :func:`paper_checks.formulas.paper_bounds` at ``dps`` digits.
    """
    th1 = np.full(curve.a.shape, np.nan)
    prop = np.full(curve.a.shape, np.nan)
    for i in np.flatnonzero(curve.solved):
        p = Parameters(repr(float(curve.a[i])), curve.b, curve.c)
        bounds = paper_bounds(p, 0, 0, dps=dps)
        th1[i] = float(bounds.theorem1_upper.bound)
        prop[i] = float(np.arcsin(np.sqrt(min(1.0, float(bounds.proposition1_upper.bound)))))
    return (ReferenceCurve(curve.a, th1, r"Theorem 1 as printed: $\arcsin e^{-\pi\sqrt{ab}"
                           r" - m/2}$ (violated)", "theorem1-upper", ":"),
            ReferenceCurve(curve.a, prop, r"Proposition 1: $\arcsin e^{-\pi\sqrt{ab} + m/2}$",
                           "proposition1-upper", "-."))


def fig8(*, n: int = 96, dps: int = 15, a_range: tuple[float, float] = (2.0, 200.0)) -> Figure:
    r"""Fig. 8 (Sup. Sec. VI): :math:`\epsilon_S(a)` in the TRE case, ``c = 1e-9``,
    ``b = 0.0629``, with the bounds of :func:`printed_bounds`.

    The caption's :math:`\epsilon_0 = 1.26\times 10^{-4}` and the text's
    ":math:`\epsilon > \epsilon_0` for :math:`a \le 120`" are visible; so is what the caption
    does not say: :math:`u_S` drops below :math:`|\beta|` at :math:`a \approx 143` and no
    symmetric twist exists beyond :math:`a \approx 171`. Proposition 1's bound is
    :math:`\arcsin` of a number that exceeds 1 for small :math:`a`: there it saturates at
    :math:`\pi/2` (said on the figure when it happens inside the axes).
    """
    curve = twist_curve(FIG8["b"], FIG8["c"], n=n, dps=dps, a_range=a_range)
    refs = printed_bounds(curve, dps=dps)
    fig = twist_curve_figure(curve, references=refs)
    _note_saturation(fig.axes[0], refs[1])
    return fig


def _note_saturation(ax: Any, ref: ReferenceCurve) -> None:
    """Say where Proposition 1's bound is pi/2 (its argument exceeds 1)."""
    sat = np.isfinite(ref.y) & (ref.y >= np.pi / 2 * (1 - 1e-12))
    lo, hi = ax.get_ylim()
    if not np.any(sat) or not lo < np.pi / 2 < hi:
        return
    a_end = float(ref.x[sat].max())
    t = ax.annotate(r"Prop. 1 bound $= \pi/2$ (saturated)" + "\n" + rf"for $a \leq {a_end:.0f}$",
                    (a_end, np.pi / 2), xytext=(4, -3), textcoords="offset points",
                    fontsize=7, va="top", ha="left", color="0.3")
    t.set_gid("saturation-note")


def fig_dzhanibekov(*, n: int = 40, dps: int = 15,
                    c_range: tuple[float, float] = (1e-12, 1e-1)) -> Figure:
    r"""The Dzhanibekov figure of Sup. Sec. VI (wing nut, ``a = 2.92``, ``b = 0.097``), with a
    lower panel of the errors.

    The paper's approximation replaces :math:`h_0` by :math:`2\ln 2`; for the wing nut it is
    parallel to the exact curve but off by a constant :math:`\approx 0.42` rad, while the exact
    asymptote :math:`[L - \ln c]/\sqrt{ab}` converges to it.
    """
    return flip_curve_figure(flip_curve(FIG_DZH["a"], FIG_DZH["b"], n=n, dps=dps,
                                        c_range=c_range, approximation=FLIP_APPROXIMATION))


def fig9(*, n: int = 40, dps: int = 15, c_min: float = 1e-8,
         c_max_over_b: float = 0.9) -> Figure:
    r"""Fig. 9 (Sup. Sec. VI): the Monster flip in the region :math:`\epsilon < \epsilon_0`,
    ``a = 12.65``, ``b = 0.0012`` (:math:`ab = 0.0152 < 0.079`), ``c > 0`` up to
    ``c_max_over_b * b`` (:math:`|\beta| < 1`), with :math:`\pi\sqrt{ac}` (Sup. Eq. epsi1)."""
    a, b = FIG9["a"], FIG9["b"]
    cs = np.logspace(np.log10(c_min), np.log10(c_max_over_b * float(b)), n)
    title = (rf"$\epsilon < \epsilon_0$: $a = {a}$, $b = {b}$, "
             rf"$ab = {float(a) * float(b):.3g} < 0.079$")
    return monster_figure([[monster_curve(a, b, cs, dps=dps,
                                          approximation=MONSTER_APPROXIMATION)]], [title])


def fig10(*, n: int = 30, dps: int = 15, c_min: float = 1e-10, c_max_over_b: float = 0.5,
          b_values: Sequence[tuple[str, str]] = FIG10_B_VALUES) -> Figure:
    r"""Fig. 10 (Sup. Sec. VI): the Monster flip in the region :math:`\epsilon > \epsilon_0`
    with :math:`\frac{\sqrt{|\beta|}}{2}e^{\pi\sqrt{ab}}` (Sup. Eq. epsi2), ``a = 8.82``, both
    signs of ``c``, one panel per ``b`` of :data:`FIG10_B_VALUES` (``(b, tag)`` pairs; see
    there for the caption's misprint)."""
    a = FIG10["a"]
    panels, titles = [], []
    for b, tag in b_values:
        cs = np.logspace(np.log10(c_min), np.log10(c_max_over_b * float(b)), n)
        panels.append([monster_curve(a, b, cs, dps=dps, approximation=MONSTER_APPROXIMATION),
                       monster_curve(a, b, -cs, dps=dps, approximation=MONSTER_APPROXIMATION)])
        titles.append(rf"$a = {a}$, $b = {b}${tag}, $ab = {float(a) * float(b):.3g}$")
    return monster_figure(panels, titles)


#: name -> recipe returning a :class:`~matplotlib.figure.Figure` (the files written by
#: ``riemann-tre figures`` are named after the keys).
FIGURES: dict[str, Callable[..., Figure]] = {
    "fig1": fig1,
    "fig_bodies": fig_bodies,
    "fig_flip_sequence": fig_flip_sequence,
    "fig_euler_angles": euler_angles_figure,
    "fig2": fig2,
    "fig3": fig3,
    "fig3_3d": fig3_3d,
    "fig3_domain": fig3_domain,
    "fig7": fig7,
    "fig8": fig8,
    "fig_dzhanibekov": fig_dzhanibekov,
    "fig9": fig9,
    "fig10": fig10,
}

r"""What installed packages say about a solution of an effect: bounds it is claimed to
satisfy, an approximation of it -- supplied by plug-ins, never by the library.

The library computes the twist defect :math:`\epsilon_S`
(:func:`riemann_tre.effects.tre.twist_defect`), the Dzhanibekov precession
(:func:`riemann_tre.effects.dzhanibekov.flip_precession`) and the Monster flip
(:func:`riemann_tre.effects.monster.monster_flip`). What a text claims about them (a paper's
bounds as printed, its closed-form approximations) is not library mathematics: a package
contributes it through the entry-point group :data:`GROUP`, one entry point per effect,
named after the effect (``twist``, ``flip`` or ``monster``, optionally followed by
``.label`` so that one package may register several)::

    [project.entry-points."riemann_tre.annotations"]
    twist = "paper_checks.cli:twist_annotation"

Each entry point loads to a callable ``(p, solution, dps) -> Annotation`` that receives the
:class:`~riemann_tre.geometry.params.Parameters`, the library's solution (a
:class:`~riemann_tre.effects.tre.TwistSolution`, the :class:`~riemann_tre.core.result.Result`
of :func:`~riemann_tre.effects.dzhanibekov.flip_precession`, or a
:class:`~riemann_tre.effects.monster.MonsterSolution`) and the digits asked for.
:func:`annotate` calls every installed plug-in of an effect in name order and merges their
answers; ``riemann-tre twist | flip | monster`` print them (``bounds`` before ``evidence``,
``approx`` after the error and ``approx_formula`` at the end of the output), and the
:mod:`riemann_tre.api` results show them as rows of their tables. Without a plug-in the
commands print the library's numbers only.

Examples
--------
A plug-in is any callable; here one that bounds the Dzhanibekov precession by 100 rad:

>>> from riemann_tre.geometry.params import Parameters
>>> from riemann_tre.effects.dzhanibekov import flip_precession
>>> p = Parameters("2.92", "0.097", "1e-8")
>>> sol = flip_precession(p, dps=15)
>>> def below_100(p, sol, dps):
...     return Annotation(bounds={"small": Check("Delta phi < 100", sol.value < 100,
...                                              sol.value, 100)})
>>> ann = merge([below_100(p, sol, 15)])
>>> ann.bounds["small"].holds, ann.approx is None
(True, True)
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

#: The entry-point group of the annotations (see the module docstring).
GROUP = "riemann_tre.annotations"

#: The effects a plug-in may annotate (the first part of an entry point's name).
EFFECTS = ("twist", "flip", "monster")


@dataclass(frozen=True)
class Check:
    """An inequality evaluated at a solution: ``statement``, whether it ``holds``, and the
    ``value`` compared with the ``bound``."""

    statement: str
    holds: bool
    value: Any
    bound: Any


@dataclass(frozen=True)
class Annotation:
    """What one plug-in (or all of them, :func:`merge`) says about a solution.

    Attributes
    ----------
    bounds : Mapping[str, Check]
        Named inequalities evaluated at the solution, in the order to show them.
    approx : Result or number, optional
        An approximation of the solution's main value (:math:`\\Delta\\phi` of the flip, the
        twist of the Monster flip), in the same units.
    approx_formula : str, optional
        The approximation's formula in words, with its source.
    """

    bounds: Mapping[str, Check] = field(default_factory=dict)
    approx: Any = None
    approx_formula: str | None = None


def merge(annotations: Iterable[Annotation]) -> Annotation:
    """One :class:`Annotation` from several, in order: the bounds are joined (a later name
    replaces an earlier one), and the last approximation given is kept."""
    bounds: dict[str, Check] = {}
    approx, formula = None, None
    for ann in annotations:
        bounds.update(ann.bounds)
        if ann.approx is not None:
            approx, formula = ann.approx, ann.approx_formula
    return Annotation(bounds, approx, formula)


def plugins(effect: str) -> list[Callable[..., Annotation]]:
    """The installed plug-ins of ``effect`` (one of :data:`EFFECTS`), loaded, in name order."""
    from importlib.metadata import entry_points

    if effect not in EFFECTS:
        raise ValueError(f"unknown effect {effect!r}; allowed: {', '.join(EFFECTS)}")
    eps = [ep for ep in entry_points(group=GROUP) if ep.name.split(".")[0] == effect]
    return [ep.load() for ep in sorted(eps, key=lambda e: e.name)]


def annotate(effect: str, p: Any, solution: Any, dps: int) -> Annotation:
    """What every installed plug-in of ``effect`` says about ``solution`` (:func:`merge`); an
    empty :class:`Annotation` when none is installed."""
    return merge(f(p, solution, dps) for f in plugins(effect))


__all__ = ["EFFECTS", "GROUP", "Annotation", "Check", "annotate", "merge", "plugins"]

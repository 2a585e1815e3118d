r"""The claims the prover knows: every builder module's ``BUILDERS``, by claim id.

A builder module (:mod:`.inequalities` for Sup. Sec. III and Theorem 1, :mod:`.flip` for the
Monster flip and Fig. 8, :mod:`.steps` for the supplement's proof steps) holds a dictionary
``BUILDERS`` of functions ``region -> Inequality``; this module, above all of them, merges
them in the order of :data:`BUILDER_MODULES`, so that no builder module needs another (a new
family of claims is a new module, imported and listed here).

>>> ineq = build("h_bound")
>>> [c.name for c in ineq.charts], ineq.region["a"]
(['far', 'corner'], (Fraction(627, 50), Fraction(627, 50)))
>>> "monster_no_below" in ids() and "h2_majorant" in ids()
True
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import ModuleType
from typing import Any

from riemann_tre.certify import flip, inequalities, realbodies, steps, thresholds
from riemann_tre.certify.inequalities import Inequality

#: The modules of :mod:`riemann_tre.certify` whose ``BUILDERS`` the registry merges (imported
#: above, so that the import contract of ``pyproject.toml`` sees the registry above them).
BUILDER_MODULES: tuple[ModuleType, ...] = (inequalities, flip, steps, realbodies, thresholds)

Builder = Callable[[Mapping[str, Any] | None], Inequality]

__all__ = ["BUILDER_MODULES", "build", "builders", "ids"]


def builders() -> dict[str, Builder]:
    """Every claim id and its builder (a claim id defined twice is an error)."""
    out: dict[str, Builder] = {}
    for mod in BUILDER_MODULES:
        for cid, fn in mod.BUILDERS.items():
            if cid in out:
                raise RuntimeError(f"claim {cid!r} is built by two modules (the second: "
                                   f"{mod.__name__})")
            out[cid] = fn
    return out


def ids() -> list[str]:
    """The claim ids :func:`build` knows."""
    return list(builders())


def build(claim_id: str, region: Mapping[str, Any] | None = None) -> Inequality:
    """The :class:`~.inequalities.Inequality` of ``claim_id`` on ``region`` (defaults: the
    racket, :math:`u_0 = 1/2`)."""
    known = builders()
    if claim_id not in known:
        raise KeyError(f"unknown claim {claim_id!r}; known: {', '.join(known)}")
    return known[claim_id](region)

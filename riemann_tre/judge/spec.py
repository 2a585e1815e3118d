"""What the checker knows of a claim: its statement, its charts and q on a box or at a point.

A :class:`Spec` is written in the checker's own modules from the paper's definitions
(:mod:`.omega`); the prover's builders are never consulted. ``charts(region)`` returns the
charts that cover the claim's domain on ``region`` (the covering argument is in each spec's
docstring), ``upper(region, chart, box)`` a ball whose upper end bounds ``q`` at every point of
the box, ``point(region, chart, pt)`` a ball containing ``q`` at one exact point. The claim is
``q < 0`` on every chart.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from fractions import Fraction

import flint

Interval = tuple[Fraction, Fraction]
Box = Mapping[str, Interval]
Region = Mapping[str, Interval]

__all__ = ["SPECS", "Box", "Interval", "Region", "Spec", "point_of", "register"]


@dataclass(frozen=True)
class Spec:
    """One claim as the checker states it (see the module docstring)."""

    claim: str
    reference: str
    statement: Callable[[Region], str]
    charts: Callable[[Region], dict[str, dict[str, Interval]]]
    upper: Callable[[Region, str, Box], flint.arb]
    point: Callable[[Region, str, Box], flint.arb]
    #: region keys that must be single points (the others may be intervals)
    points: tuple[str, ...] = ()


SPECS: dict[str, Spec] = {}


def register(spec: Spec) -> Spec:
    """Add ``spec`` to ``SPECS`` (one spec per claim id)."""
    if spec.claim in SPECS:
        raise ValueError(f"two specs for {spec.claim!r}")
    SPECS[spec.claim] = spec
    return spec


def point_of(region: Region, key: str) -> Fraction:
    """The value of a region key that must be one point (``ValueError`` otherwise)."""
    lo, hi = region[key]
    if lo != hi:
        raise ValueError(f"{key} must be one point, got [{lo}, {hi}]")
    return lo


from riemann_tre.judge import claims_realbodies  # noqa: E402, F401  (the real-body atlas)

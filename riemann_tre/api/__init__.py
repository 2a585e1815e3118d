"""The front door: :class:`~riemann_tre.api.surface.Surface` and
:class:`~riemann_tre.api.body.Body`, thin objects over the library.

``riemann_tre.api`` sits above every mathematical layer (geometry, integrals, hfunction,
effects, mechanics) and the figures; it computes nothing of its own. Each method calls one
public function of those layers (imported when the method runs, so that importing the package
stays light) and returns a :class:`~riemann_tre.core.result.Result` or a named dataclass that
shows itself in Jupyter. The library's own named results are returned as they are
(:class:`~riemann_tre.integrals.residues.ResidueSum`,
:class:`~riemann_tre.integrals.monodromy.ULoop`, :class:`~riemann_tre.integrals.monodromy.CLoop`
are re-exported here); the effects' solutions are wrapped for display
(:class:`~riemann_tre.api.results.Twist`, :class:`~riemann_tre.api.results.MonsterFlip`,
:class:`~riemann_tre.api.results.Flip`).
:mod:`riemann_tre.api.figures` is the one place that reaches the renderers of
:mod:`riemann_tre.figures`.
"""

from __future__ import annotations

from riemann_tre.api.body import Body
from riemann_tre.api.cycles import Cycle
from riemann_tre.api.results import Flip, MonsterFlip, Twist
from riemann_tre.api.surface import BranchPoints, Cut, Surface
from riemann_tre.integrals.monodromy import CLoop, ULoop
from riemann_tre.integrals.residues import ResidueSum

__all__ = ["Body", "BranchPoints", "CLoop", "Cut", "Cycle", "Flip", "MonsterFlip", "ResidueSum",
           "Surface", "Twist", "ULoop"]

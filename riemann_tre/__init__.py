"""riemann_tre: the complex geometry of the tennis racket effect.

Implements and checks "Geometric Origin of the Tennis Racket Effect" (Mardesic, Van Damme,
Gutierrez Guillen, Sugny): the free rigid body, the two-sheet Riemann surface of the form
omega, its integrals and periods at arbitrary precision, the Picard-Lefschetz monodromy, the
h-function bounds and the three effects. See ``docs/architecture.md`` for the layout.
"""

from __future__ import annotations

from riemann_tre.core.errors import (
    BranchPointError,
    ConvergenceError,
    DomainError,
    NoSolutionError,
    ParameterError,
    PrecisionError,
    RiemannTREError,
)
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters

__version__ = "0.1.0"

__all__ = [
    "BranchPointError",
    "ConvergenceError",
    "DomainError",
    "NoSolutionError",
    "ParameterError",
    "Parameters",
    "PrecisionError",
    "Result",
    "RiemannTREError",
    "__version__",
]

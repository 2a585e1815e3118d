"""riemann_tre: the complex geometry of the tennis racket effect.

Implements and checks "Geometric Origin of the Tennis Racket Effect" (Mardesic, Van Damme,
Gutierrez Guillen, Sugny): the free rigid body, the two-sheet Riemann surface of the form
omega, its integrals and periods at arbitrary precision, the Picard-Lefschetz monodromy, the
h-function bounds and the three effects. See ``docs/architecture.md`` for the layout.

The front door is :class:`~riemann_tre.api.surface.Surface` (the Riemann surface of omega
for one ``(a, b, c)``) and :class:`~riemann_tre.api.body.Body` (moments of inertia and a state,
whose ``.surface()`` is a Surface):

>>> from riemann_tre import Surface
>>> s = Surface("12.54", "0.06", "-1e-3")
>>> s.regime, s.beta
('oscillating', Fraction(1, 60))
"""

import types as _types
import typing as _typing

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

if _typing.TYPE_CHECKING:
    from riemann_tre.api import Body, Surface
    from riemann_tre.sweep.store import open_sweep

__version__ = "0.1.0"

#: Names served on first use from :mod:`riemann_tre.api` (so ``import riemann_tre`` loads only
#: the core, and ``from riemann_tre import Surface`` the front door without any numerics).
_LAZY = ("Body", "Surface")


def __getattr__(name: str) -> object:
    if name in _LAZY:
        from riemann_tre import api

        value = getattr(api, name)
        globals()[name] = value
        return value
    if name == "open_sweep":  # a sweep store as an xarray Dataset (xarray loads with it)
        from riemann_tre.sweep.store import open_sweep

        globals()[name] = open_sweep
        return open_sweep
    raise AttributeError(f"module 'riemann_tre' has no attribute {name!r}")


def __dir__() -> list[str]:
    """The public names (``__all__``) and the subpackages already imported; not the helpers
    of this module (``types``, ``typing``) or its private names."""
    loaded = {name for name, value in globals().items()
              if isinstance(value, _types.ModuleType) and value.__name__ == f"{__name__}.{name}"}
    return sorted(set(__all__) | loaded)


__all__ = [
    "Body",
    "BranchPointError",
    "ConvergenceError",
    "DomainError",
    "NoSolutionError",
    "ParameterError",
    "Parameters",
    "PrecisionError",
    "Result",
    "RiemannTREError",
    "Surface",
    "__version__",
    "open_sweep",
]

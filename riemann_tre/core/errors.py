"""The exception hierarchy.

Every error the library raises on purpose derives from :class:`RiemannTREError`; its message
names the offending value and what is allowed, so the CLI can print it as one line.
"""

from __future__ import annotations


class RiemannTREError(Exception):
    """Base class of all deliberate errors of riemann_tre."""


class ParameterError(RiemannTREError, ValueError):
    """A parameter is outside its allowed range (for instance ``c`` outside ``(-b, a)``)."""


class DomainError(RiemannTREError, ValueError):
    """A point or path is outside the domain where the requested quantity is defined."""


class BranchPointError(DomainError):
    """A path passes through (or numerically too close to) a branch point or a pole."""


class NoSolutionError(RiemannTREError, ValueError):
    """An equation such as ``Delta phi(eps) = 2 pi`` has no solution for these parameters."""


class ConvergenceError(RiemannTREError, ArithmeticError):
    """A quadrature or root finder did not reach the requested tolerance."""


class PrecisionError(RiemannTREError, ArithmeticError):
    """The error estimate is not below the requested tolerance (digits were lost)."""

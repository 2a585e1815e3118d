"""Numbers that carry their evidence: value, error bound or estimate, precision, method."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import mpmath

from riemann_tre.core.precision import decimal_string, digits_from_error


@dataclass(frozen=True)
class Result:
    """A computed number with its error.

    Attributes
    ----------
    value : mpmath.mpf or mpmath.mpc
        The value, at (at least) ``dps`` digits.
    error : mpmath.mpf
        Absolute error: a rigorous bound when ``rigorous`` is true (an Arb ball radius),
        otherwise an estimate (difference of two quadrature levels or two precisions).
    dps : int
        Digits requested by the caller; ``error`` is below ``10**-dps * max(1, |value|)``.
    method : str
        How the value was obtained (``"carlson-arb"``, ``"tanh-sinh"``, ...).
    rigorous : bool
        Whether ``error`` is a proven bound.
    extra : dict
        Method-specific details (node counts, second method's value, ...).
    """

    value: Any
    error: Any
    dps: int
    method: str
    rigorous: bool = False
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    @property
    def digits(self) -> int:
        """Correct significant digits implied by ``error`` (capped at ``dps``)."""
        return min(self.dps, digits_from_error(self.value, self.error))

    def __float__(self) -> float:
        return float(mpmath.re(self.value)) if isinstance(self.value, mpmath.mpc) else float(
            self.value
        )

    def __complex__(self) -> complex:
        return complex(self.value)

    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict: decimal strings with ``dps`` digits; complex as ``{"re", "im"}``."""
        return {
            "value": json_number(self.value, self.dps),
            "error": decimal_string(self.error, 3),
            "dps": self.dps,
            "method": self.method,
            "rigorous": self.rigorous,
        }

    def __str__(self) -> str:
        v, e = mpmath.nstr(self.value, self.dps), mpmath.nstr(self.error, 3)
        return f"{v} (+/- {e}, {self.method})"

    def _repr_latex_(self) -> str:
        return f"${mpmath.nstr(self.value, self.dps)} \\pm {mpmath.nstr(self.error, 2)}$"


def json_number(x: Any, dps: int) -> Any:
    """A real as a decimal string, a complex as ``{"re": ..., "im": ...}``."""
    x = mpmath.mpmathify(x)
    if isinstance(x, mpmath.mpc):
        return {"re": decimal_string(x.real, dps), "im": decimal_string(x.imag, dps)}
    return decimal_string(x, dps)

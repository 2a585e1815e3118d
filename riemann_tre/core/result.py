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
        """The value at its correct :attr:`digits` (at least one), the error, the method.

        >>> print(Result(mpmath.mpf(2) / 3, mpmath.mpf("2e-9"), 30, "example"))
        0.66666667 (+/- 2.0e-9, example)
        """
        v, e = mpmath.nstr(self.value, max(1, self.digits)), mpmath.nstr(self.error, 3)
        return f"{v} (+/- {e}, {self.method})"

    def _repr_latex_(self) -> str:
        r"""LaTeX for Jupyter: the value at its :attr:`digits`, exponents as
        :math:`\times 10^{n}`.

        >>> from riemann_tre.core.precision import working_dps
        >>> with working_dps(30):
        ...     r = Result(mpmath.mpf(1) / 3, mpmath.mpf("1.5e-30"), 30, "example")
        >>> print(r._repr_latex_())
        $0.33333333333333333333333333333 \pm 1.5 \times 10^{-30}$
        """
        v = latex_number(self.value, max(1, self.digits))
        return f"${v} \\pm {latex_number(self.error, 2)}$"


def latex_number(x: Any, n: int) -> str:
    r"""``x`` with ``n`` significant digits in LaTeX: ``1.5 \times 10^{-30}``, not ``1.5e-30``;
    a complex number as ``re + im\,i``.

    >>> latex_number(mpmath.mpc(1, "-2e-40"), 3)
    '1.0 - 2.0 \\times 10^{-40}\\,i'
    """
    x = mpmath.mpmathify(x)
    if isinstance(x, mpmath.mpc):
        re_, im = latex_number(x.real, n), latex_number(abs(x.imag), n)
        return f"{re_} {'-' if x.imag < 0 else '+'} {im}\\,i"
    s = mpmath.nstr(x, n, min_fixed=-4, max_fixed=6)  # the exponent rule of decimal_string
    if "e" not in s:
        return s
    mant, exp = s.split("e")
    return f"{mant} \\times 10^{{{int(exp)}}}"


def json_number(x: Any, dps: int) -> Any:
    """A real as a decimal string, a complex as ``{"re": ..., "im": ...}``."""
    x = mpmath.mpmathify(x)
    if isinstance(x, mpmath.mpc):
        return {"re": decimal_string(x.real, dps), "im": decimal_string(x.imag, dps)}
    return decimal_string(x, dps)

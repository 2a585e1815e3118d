r"""The parameters :math:`(a, b, c)` of Eq. (1) and the branch points of :math:`\omega`.

.. math::

    a = \frac{I_y}{I_z} - 1, \qquad b = 1 - \frac{I_y}{I_x}, \qquad
    c = \frac{2 I_y H}{J^2} - 1, \qquad a > 0,\; 0 < b < 1,\; -b < c < a,

and :math:`\alpha = -a/b`, :math:`\beta = -c/b` (Eq. 4). ``c < 0`` is an oscillating
trajectory, ``c > 0`` a rotating one, ``c = 0`` the separatrix.

Parameters are stored exactly as given (``int``, ``str``, ``Fraction``, ``float``, mpmath
number) and converted at the precision in force when they are read, so ``"12.54"`` means
12.54 to every precision rather than the double nearest to it.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Literal

import mpmath

from riemann_tre.core.errors import ParameterError

Number = int | float | str | Fraction | mpmath.mpf
Regime = Literal["oscillating", "separatrix", "rotating"]


def to_mpf(x: Any, name: str = "value") -> mpmath.mpf:
    """Convert an exact-ish input to an mpmath real at the current precision."""
    if isinstance(x, bool):
        raise ParameterError(f"{name} must be a real number, got {x!r}")
    try:
        if isinstance(x, Fraction):
            return mpmath.mpf(x.numerator) / x.denominator
        if isinstance(x, mpmath.mpc) or isinstance(x, complex):
            raise ParameterError(f"{name} must be real, got {x!r}")
        v = mpmath.mpf(x)
    except (TypeError, ValueError) as exc:
        raise ParameterError(f"{name} must be a real number, got {x!r}") from exc
    if not mpmath.isfinite(v):
        raise ParameterError(f"{name} must be finite, got {x!r}")
    return v


def _check_number(x: Any, name: str) -> Any:
    # Validate once at high precision so that string inputs are compared exactly enough.
    with mpmath.workdps(60):
        to_mpf(x, name)
    return x


@dataclass(frozen=True)
class Parameters:
    r"""Validated :math:`(a, b, c)` with :math:`a > 0`, :math:`0 < b < 1`, :math:`-b < c < a`.

    Examples
    --------
    >>> p = Parameters("12.54", "0.06", "-1e-3")
    >>> p.regime
    'oscillating'
    >>> import mpmath
    >>> with mpmath.workdps(20):
    ...     print(p.alpha, p.beta)
    -209.0 0.016666666666666666667
    """

    a_in: Any
    b_in: Any
    c_in: Any = 0

    def __post_init__(self) -> None:
        for name, v in (("a", self.a_in), ("b", self.b_in), ("c", self.c_in)):
            _check_number(v, name)
        with mpmath.workdps(60):
            a, b, c = self.a, self.b, self.c
            if not a > 0:
                raise ParameterError(f"a must be > 0 (a = I_y/I_z - 1), got a = {self.a_in}")
            if not 0 < b < 1:
                raise ParameterError(
                    f"b must satisfy 0 < b < 1 (b = 1 - I_y/I_x), got b = {self.b_in}"
                )
            if not -b < c < a:
                raise ParameterError(
                    f"c must satisfy -b < c < a = (-{self.b_in}, {self.a_in}), got c = {self.c_in}"
                )

    # Values at the current mpmath precision -------------------------------------------
    @property
    def a(self) -> mpmath.mpf:
        return to_mpf(self.a_in, "a")

    @property
    def b(self) -> mpmath.mpf:
        return to_mpf(self.b_in, "b")

    @property
    def c(self) -> mpmath.mpf:
        return to_mpf(self.c_in, "c")

    @property
    def alpha(self) -> mpmath.mpf:
        r""":math:`\alpha = -a/b`, the branch point far to the left."""
        return -self.a / self.b

    @property
    def beta(self) -> mpmath.mpf:
        r""":math:`\beta = -c/b`, the branch point that meets 0 on the separatrix."""
        return -self.c / self.b

    @property
    def ab(self) -> mpmath.mpf:
        return self.a * self.b

    @property
    def sqrt_ab(self) -> mpmath.mpf:
        return mpmath.sqrt(self.a * self.b)

    @property
    def regime(self) -> Regime:
        with mpmath.workdps(60):
            c = self.c
        if c < 0:
            return "oscillating"
        if c > 0:
            return "rotating"
        return "separatrix"

    def branch_points(self) -> tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf, mpmath.mpf]:
        r"""The four finite branch points in increasing order: :math:`\alpha < m_1 \le m_2 < 1`.

        :math:`(m_1, m_2) = (\beta, 0)` for ``c > 0`` and :math:`(0, \beta)` for ``c < 0``.
        """
        beta = self.beta
        return (self.alpha, min(beta, mpmath.mpf(0)), max(beta, mpmath.mpf(0)), mpmath.mpf(1))

    def with_c(self, c: Any) -> Parameters:
        """The same body (a, b) on another trajectory ``c``."""
        return Parameters(self.a_in, self.b_in, c)

    def __str__(self) -> str:
        return f"Parameters(a={self.a_in}, b={self.b_in}, c={self.c_in})"

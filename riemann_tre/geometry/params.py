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
from typing import TYPE_CHECKING, Any, Literal

import mpmath

from riemann_tre.core.errors import ParameterError
from riemann_tre.core.numbers import Number, exact_float, to_arb, to_mpf
from riemann_tre.core.precision import VALIDATION_DPS, working_dps

if TYPE_CHECKING:
    import flint

Regime = Literal["oscillating", "separatrix", "rotating"]

__all__ = ["Number", "Parameters", "Regime", "alpha_beta", "regime_of", "to_mpf"]


def alpha_beta(a: Any, b: Any, c: Any) -> tuple[Any, Any]:
    r""":math:`(\alpha, \beta) = (-a/b, -c/b)` (Eq. 4) in the number system of the inputs.

    The one definition of the two branch points, for every number system the library uses:
    mpmath reals, Arb balls, floats, numpy arrays (elementwise) or fractions.

    >>> from fractions import Fraction
    >>> alpha_beta(Fraction(1254, 100), Fraction(6, 100), Fraction(-1, 1000))
    (Fraction(-209, 1), Fraction(1, 60))
    >>> alpha_beta(12.54, 0.06, 0.001)
    (-209.0, -0.016666666666666666)
    """
    return -a / b, -c / b


def regime_of(c: Any) -> Regime:
    """The regime from the sign of ``c`` (any ordered number: float, mpf, Fraction, exact
    Arb ball): ``c < 0`` oscillating, ``c > 0`` rotating, ``c = 0`` the separatrix.

    >>> regime_of(-1e-3), regime_of(0), regime_of(2)
    ('oscillating', 'separatrix', 'rotating')
    """
    if c < 0:
        return "oscillating"
    if c > 0:
        return "rotating"
    return "separatrix"


def _check_number(x: Any, name: str) -> Any:
    # Validate once at high precision so that string inputs are compared exactly enough.
    with working_dps(VALIDATION_DPS, guard=0):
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
    >>> from riemann_tre.core.precision import working_dps
    >>> with working_dps(20, guard=0):
    ...     print(p.alpha, p.beta)
    -209.0 0.016666666666666666667
    """

    a_in: Any
    b_in: Any
    c_in: Any = 0

    def __post_init__(self) -> None:
        for name, v in (("a", self.a_in), ("b", self.b_in), ("c", self.c_in)):
            _check_number(v, name)
        with working_dps(VALIDATION_DPS, guard=0):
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
        r""":math:`\alpha = -a/b`, the branch point far to the left
        (:func:`~riemann_tre.geometry.params.alpha_beta`)."""
        return alpha_beta(self.a, self.b, self.c)[0]

    @property
    def beta(self) -> mpmath.mpf:
        r""":math:`\beta = -c/b`, the branch point that meets 0 on the separatrix
        (:func:`~riemann_tre.geometry.params.alpha_beta`)."""
        return -self.c / self.b  # = alpha_beta(a, b, c)[1], without converting a

    # The same in the other number systems --------------------------------------------
    def arb(self) -> tuple[flint.arb, flint.arb, flint.arb]:
        """``(a, b, c)`` as Arb balls enclosing the exact inputs (at flint's precision)."""
        return to_arb(self.a_in), to_arb(self.b_in), to_arb(self.c_in)

    def floats(self) -> tuple[float, float, float]:
        """``(a, b, c)`` as the nearest doubles (decimal strings read as ``float`` reads them)."""
        out = []
        for v in (self.a_in, self.b_in, self.c_in):
            f = exact_float(v)
            out.append(float(v) if f is None else f)
        return out[0], out[1], out[2]

    def alpha_beta_float(self) -> tuple[float, float]:
        r""":math:`(\alpha, \beta)` in double precision
        (:func:`~riemann_tre.geometry.params.alpha_beta` of :meth:`floats`)."""
        a, b, c = self.floats()
        return alpha_beta(a, b, c)

    @property
    def ab(self) -> mpmath.mpf:
        return self.a * self.b

    @property
    def sqrt_ab(self) -> mpmath.mpf:
        return mpmath.sqrt(self.a * self.b)

    @property
    def regime(self) -> Regime:
        """:func:`~riemann_tre.geometry.params.regime_of` the exact ``c`` (compared at
        ``VALIDATION_DPS`` digits)."""
        with working_dps(VALIDATION_DPS, guard=0):
            c = self.c
        return regime_of(c)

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

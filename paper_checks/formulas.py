r"""The paper's formulas as printed, evaluated rigorously, for the claims to test.

These are statements of the paper, not library mathematics: :func:`theorem_c` builds the
family of :math:`c` inside the hypothesis of Theorem 1 / Proposition 1 and
:func:`paper_kernel_bound` is the intermediate bound printed in Sup. Sec. III (which is false
for :math:`c < 0`). The claims of :mod:`paper_checks.claims_hbounds` import them from here.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any

import mpmath

from riemann_tre.core.errors import DomainError, ParameterError
from riemann_tre.core.numbers import ball_result
from riemann_tre.core.precision import resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters, to_mpf
from riemann_tre.hfunction.bounds import M
from riemann_tre.hfunction.h import exact
from riemann_tre.integrals.carlson import params_arb

__all__ = ["paper_kernel_bound", "theorem_c"]


def theorem_c(b: Any, u0: Any = Fraction(1, 2), factor: Any = Fraction(1, 10),
              sign: int = -1) -> Callable[[Any], Any]:
    r"""The family :math:`c(ab) = \mathrm{sign}\cdot\mathrm{factor}\cdot b\,
    e^{-2\pi\sqrt{ab} - M(u_0)}` inside the hypothesis :math:`|c| < b e^{-2\pi\sqrt{ab}-M(u_0)}`
    of Theorem 1 / Proposition 1 (``factor < 1``).

    The returned callable takes :math:`ab` and returns ``c`` as an exact ``Fraction`` (the
    binary value of a 40-digit evaluation), so that every later computation sees the same ``c``.

    Examples
    --------
    >>> c = theorem_c("0.06")(Fraction("0.7524"))
    >>> float(c)
    -5.327100765448386e-07
    """
    if sign not in (-1, 1):
        raise ParameterError("sign must be -1 or 1")
    Mu0 = M(u0, dps=40).value

    def c_of_ab(ab: Any) -> Any:
        with working_dps(40):
            ab_m, b_m = to_mpf(ab, "ab"), to_mpf(b, "b")
            c = sign * to_mpf(factor) * b_m * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(ab_m) - Mu0)
            return exact(c)

    return c_of_ab


def paper_kernel_bound(p: Parameters, *, dps: int | None = None) -> Result:
    r"""The paper's intermediate bound
    :math:`2\ln\frac{1+\sqrt{1+|\beta|}}{1+\sqrt{1-|\beta|}}` on :math:`|\int_u^1 d|`
    (Sup. Sec. III, before :math:`\le 2\ln(1+\sqrt2)`), as printed.

    For :math:`c < 0` it is :math:`O(\beta)` while :math:`\int_\beta^1 d = 2\ln(1+\sqrt{1-\beta})
    \to 2\ln 2`: this intermediate inequality is false (the final :math:`2\ln(1+\sqrt2)` is true).

    Examples
    --------
    >>> mpmath.nstr(paper_kernel_bound(Parameters("12.54", "0.06", "-0.001"), dps=15).value, 15)
    '0.0166676312994523'
    """
    dps = resolve_dps(dps)
    with working_dps(dps):
        a, b, c = params_arb(p)
        ab = abs(c / b)
        if ab > 1:
            raise DomainError("|beta| > 1")
        ball = 2 * ((1 + (1 + ab).sqrt()) / (1 + (1 - ab).sqrt())).log()
        return ball_result(ball, dps, "closed-form")

r"""Interval Newton for :math:`u_S` (Proposition 1).

:func:`newton_u_s` encloses the solution :math:`u_S` of :math:`F(u) = 2\pi` by the interval
Newton operator :math:`N(U) = m - \Phi(m)/\Phi'(U)`: :math:`N(U) \subset \mathrm{int}\,U`
proves that :math:`U` holds exactly one root; since :math:`F` is strictly decreasing on its
whole domain (:math:`F' < 0`, Eq. 3), that root is the only one. (Krawczyk's operator, with
certificates, is :mod:`~riemann_tre.certify.krawczyk`; it takes its starting guess from here.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.core.errors import PrecisionError
from riemann_tre.core.precision import working_dps

arb = flint.arb

__all__ = ["UsEnclosure", "newton_u_s"]


@dataclass(frozen=True)
class UsEnclosure:
    r"""A certified enclosure of :math:`u_S`: ``lo < u_S < hi``, unique in the whole domain."""

    lo: Fraction
    hi: Fraction
    ball: flint.arb
    iterations: int


def newton_u_s(a: Any, b: Any, c: Any, *, dps: int = 20, rel: str = "1e-6") -> UsEnclosure:
    r"""Existence and uniqueness of :math:`u_S` (:math:`F_{a,b,c}(u_S) = 2\pi`) by interval Newton.

    A floating fixed-point iteration :math:`t \leftarrow -2\pi\sqrt{ab} + h(e^t)` (the map
    :math:`f` of Proposition 1 in :math:`t = \ln u`) gives an approximation :math:`\tilde u`;
    on :math:`U = \tilde u\,[1 - \delta, 1 + \delta]` the operator
    :math:`N(U) = \tilde u - (F(\tilde u) - 2\pi)/F'(U)` with
    :math:`F'(U) \ni -(1-bu)/(b\sqrt{u(u-\beta)(1-u)(u-\alpha)})` is evaluated in Arb;
    :math:`N(U) \subset \mathrm{int}\,U` proves a root in :math:`U`, unique in :math:`U`, and
    unique on the whole domain since :math:`F` is strictly decreasing.

    Parameters
    ----------
    a, b, c : exact rationals (int, Fraction or decimal string)
    dps : int
    rel : str
        The relative half-width :math:`\delta` of :math:`U`.

    Raises
    ------
    PrecisionError
        When the inclusion :math:`N(U) \subset \mathrm{int}\,U` cannot be shown.

    Examples
    --------
    >>> e = newton_u_s("12.54", "0.06", "-1e-6")
    >>> print(e.ball.str(12, radius=False), e.lo < e.hi)
    0.0150789652083 True
    """
    A, B, C = (bx.exact(bx.frac(v)) for v in (a, b, c))
    with working_dps(dps):
        beta = -C / B
        alpha = -A / B
        sab = (A * B).sqrt()
        two_pi = 2 * arb.pi()
        lo_dom = max(0.0, float(beta.mid()))
        t = float((-two_pi * sab).mid())
        for _ in range(60):
            u = max(math.exp(t), lo_dom * (1 + 1e-12) + 1e-300)
            hv = bx.h(A, B, C, arb(u))
            t_new = float((-two_pi * sab + hv).mid())
            if abs(t_new - t) < 1e-13:
                t = t_new
                break
            t = t_new
        ut = bx.exact(Fraction(math.exp(t)))
        d = bx.exact(bx.frac(rel))
        U = (ut * (1 - d)).union(ut * (1 + d))
        if not (U - beta > 0):
            raise PrecisionError("u_S: the Newton box reaches the branch point beta")
        for it in range(1, 8):
            P = U * (U - beta) * (1 - U) * (U - alpha)
            dF = -(1 - B * U) / (B * P.sqrt())
            m = arb(U.mid())
            N = m - (bx.F(A, B, C, m) - two_pi) / dF
            if N.lower() > U.lower() and N.upper() < U.upper():
                return UsEnclosure(bx.to_fraction(N.lower()), bx.to_fraction(N.upper()), N, it)
            U = U.intersection(N) if U.overlaps(N) else N
        raise PrecisionError("u_S: interval Newton did not contract; widen rel or raise dps")

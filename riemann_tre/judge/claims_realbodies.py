r"""The checker's statement of where the TRE twist exists: :math:`F(|c/b|)` against
:math:`2\pi` at one :math:`\beta = -c/b` over a box of bodies (issue 22, the real-body atlas).

``tre_boundary``: region ``a``, ``b`` (exact intervals, :math:`a > 0`, :math:`0 < b < 1`),
``beta`` (a point, :math:`0 < |\beta| < 1`) and ``side`` (1 or -1); one chart ``ab`` (the box
itself); :math:`q = \mathrm{side}\cdot(2\pi - F_{a,b,c}(|\beta|))`, :math:`c = -b\beta`, with
:math:`F = S/\sqrt{ab}` and :math:`S` the integral of Eq. (5) from its definition
(:func:`.omega.S`): for :math:`\beta > 0` from the branch point :math:`u = \beta`
(``lower="beta"``), for :math:`\beta < 0` from :math:`u = |\beta|` with
:math:`u - \beta = 2|\beta|` exactly.
"""

from __future__ import annotations

from fractions import Fraction

import flint

from riemann_tre.judge import omega as om
from riemann_tre.judge.claims_h import balls, where
from riemann_tre.judge.spec import Box, Interval, Region, Spec, point_of, register

arb = flint.arb


def _check(R: Region) -> tuple[Fraction, Fraction]:
    beta, side = point_of(R, "beta"), point_of(R, "side")
    if not (beta != 0 and abs(beta) < 1 and side in (1, -1) and R["a"][0] > 0
            and 0 < R["b"][0] and R["b"][1] < 1):
        raise ValueError("need a > 0, 0 < b < 1, 0 < |beta| < 1, side = 1 or -1")
    return beta, side


def _charts(R: Region) -> dict[str, dict[str, Interval]]:
    _check(R)
    return {"ab": {"a": R["a"], "b": R["b"]}}


def F_at_beta(a: flint.arb, b: flint.arb, beta: Fraction) -> flint.arb:
    r""":math:`F_{a,b,c}(|\beta|)`, :math:`c = -b\beta`, for every :math:`(a, b)` in the balls."""
    be = om.exact(beta)
    if beta > 0:
        S = om.S(be, b, b / a, be, lower="beta")
    else:
        S = om.S(abs(be), b, b / a, be, u_minus_beta=2 * abs(be))
    return S / (a * b).sqrt()


def _q(R: Region, chart: str, box: Box) -> flint.arb:
    beta, side = _check(R)
    B = balls(box)
    return int(side) * (2 * arb.pi() - F_at_beta(B["a"], B["b"], beta))


def _statement(R: Region) -> str:
    beta, side = _check(R)
    what = ("F(|c/b|) > 2 pi: Delta phi(eps) = 2 pi has a solution with u_S = sin^2 eps_S > "
            "|c/b| (the only one, F decreasing)" if side == 1 else
            "F(|c/b|) < 2 pi: no solution with u_S > |c/b|")
    return (f"{what}, at c = -b beta, F(u) = int_u^1 omega (Eq. 3), for every (a, b) of the box; "
            f"{where(R, ('a', 'b', 'beta', 'side'))}")


register(Spec("tre_boundary", "Theorem 1; Eq. (3) (the real-body atlas)", _statement, _charts,
              _q, _q, points=("beta", "side")))

r"""Where the TRE twist exists: the boundary :math:`F(|c/b|) = 2\pi` over boxes of bodies.

For :math:`0 < b < 1` the function :math:`F = \int_u^1\omega` (Eq. 3) decreases strictly on
:math:`]\max(0, \beta), 1[` from :math:`F(\max(0,\beta))` to :math:`F(1) = 0`, so the equation
:math:`F(u) = 2\pi` has a solution :math:`u_S > |c/b|` (Theorem 1's lower bound, and then it
is the only solution) **iff** :math:`F(|c/b|) > 2\pi`. At fixed :math:`(a, b)` and fixed sign
of :math:`c`, :math:`t = |c/b| \mapsto F_{a,b,c}(t)` decreases strictly (lemma RB of
``docs/realbodies.md``: for :math:`c < 0` substitute :math:`x = t + (1 - t)\tau`, the integrand
:math:`(1 - bx)/\sqrt{x(x - \alpha)}` decreases in :math:`x`; for :math:`c > 0` the integrand
:math:`(1-bx)/\sqrt{x(x + t)(1 - x)(x - \alpha)}` decreases in :math:`t` and the interval
shrinks), so for each sign there is one threshold :math:`t_*(a, b) \in (0, 1]`: the twist
exists for :math:`|c/b| < t_*` and not for :math:`|c/b| \ge t_*`. Proving
:math:`F(t) > 2\pi` at one :math:`t` over a box of bodies puts :math:`t_* > t` for all of them;
proving :math:`F(t) < 2\pi` puts :math:`t_* < t`.

``tre_boundary``
    :math:`\mathrm{side}\cdot(2\pi - F_{a,b,c}(|\beta|)) < 0` with :math:`c = -b\beta` at one
    exact :math:`\beta \ne 0`, :math:`|\beta| < 1` (region key ``beta``), ``side`` = 1 (the
    twist exists: :math:`F(|\beta|) > 2\pi`) or -1 (it does not: :math:`F(|\beta|) < 2\pi`), on
    a box of :math:`(a, b)`. One chart ``ab``; :math:`u = |\beta|` is exact, and
    :math:`u - \beta` is exactly :math:`0` (:math:`\beta > 0`) or :math:`2|\beta|`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.certify.inequalities import BoxT, Chart, Inequality, balls, parse_region

arb = flint.arb

__all__ = ["BUILDERS"]


def _tre_boundary(region: Mapping[str, Any] | None) -> Inequality:
    r"""``side * (2 pi - F(|beta|)) < 0`` at ``c = -b beta`` over a box of ``(a, b)`` (module
    docstring)."""
    R = parse_region(region, {"a": bx.RACKET[0], "b": bx.RACKET[1], "beta": Fraction(-1, 100),
                              "side": 1})
    beta, side = R["beta"][0], R["side"][0]
    if R["beta"][0] != R["beta"][1] or R["side"][0] != R["side"][1]:
        raise ValueError("beta and side must be points")
    if not (beta != 0 and abs(beta) < 1 and side in (1, -1)):
        raise ValueError("need beta != 0, |beta| < 1 and side = 1 or -1")
    if not (R["a"][0] > 0 and 0 < R["b"][0] <= R["b"][1] < 1):
        raise ValueError("need a > 0 and 0 < b < 1")
    chart = Chart("ab", {"a": R["a"], "b": R["b"]}, f"c = -b*beta, u = |beta|, beta = {beta}")
    two_pi = 2 * arb.pi()

    def q(name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        a, b = B["a"], B["b"]
        be = bx.exact(beta)
        u = abs(be)
        umb = arb(0) if beta > 0 else 2 * u
        Fv = bx.F(a, b, -b * be, u, u_minus_beta=umb)
        if not Fv.is_finite():
            return arb(0, "inf")
        return int(side) * (two_pi - Fv)

    what = ("F(|c/b|) > 2 pi (the twist eps_S exists, unique, with u_S > |c/b|)" if side == 1
            else "F(|c/b|) < 2 pi (no solution u_S > |c/b|)")
    return Inequality("tre_boundary", f"{what} at c = -b beta, beta = {beta}, for the bodies of "
                      "the box (Eq. 3; Theorem 1)", f"{side} * (2 pi - F(|beta|))", R, (chart,),
                      q, q)


BUILDERS: dict[str, Callable[[Mapping[str, Any] | None], Inequality]] = {
    "tre_boundary": _tre_boundary,
}

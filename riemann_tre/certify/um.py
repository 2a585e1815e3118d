r"""The :math:`c > 0` steps of Proposition 1's proof (Sup. Sec. III): the maximum :math:`u_m`.

For :math:`c > 0` (:math:`\beta = -c/b < 0`, :math:`\varepsilon = |\beta|`) the proof studies
:math:`G(u) = f(u) - u`, :math:`f(u) = e^{-2\pi\sqrt{ab} + h(u)}` (the paper calls it
:math:`g`; here :math:`g` is the integrand factor
:math:`g(x) = (1-bx)/\sqrt{(1-x)(1+bx/a)}` of :mod:`.boxes`). With
:math:`\rho = \varepsilon/u` and :math:`w = g(u)(1+\rho)^{-1/2}`,

.. math::

    u\,h'(u) = 1 - w, \qquad
    u^2\big(h'' + h'^2\big) = -(1-w)\,w - \frac{u\,g'(u)}{\sqrt{1+\rho}}
                              - \frac{g\,\rho}{2(1+\rho)^{3/2}},

(differentiate :math:`h' = (1-w)/u` with :math:`\rho' = -\rho/u`). Hence, wherever
:math:`h' > 0` (:math:`0 < w < 1`) and :math:`g' \ge 0`, :math:`h'' + h'^2 < 0`, and
:math:`G'' = f\,(h'' + h'^2) < 0`; where :math:`h' \le 0`, :math:`G' = f h' - 1 \le -1`.
So :math:`G'` is strictly decreasing on every interval where it is :math:`> -1`, and

* :math:`g' > 0` on :math:`[0, u_0]` (``g_increasing``),
* :math:`G'(|\beta|) > 0` (``Gprime_at_beta``) and
* :math:`h'(u_0) < 0` (``hprime_at_u0``)

give a **unique** zero :math:`u_m` of :math:`G'` in :math:`]|\beta|, u_0[`, with :math:`G' > 0`
before it and :math:`G' < 0` after it (if :math:`G'(u) \le 0` then :math:`G' < 0` on
:math:`]u, u_0]`: on the component of :math:`\{h' > 0\}` containing :math:`u` by the strict
decrease, at its right end :math:`G' = -1`, and every later component starts from
:math:`-1` and decreases). The three inequalities are proved for every :math:`c` with
:math:`0 < c \le c_T` by :func:`~.bnb.prove` (builders of :mod:`.inequalities`).

:func:`newton_u_m` encloses :math:`u_m` at one :math:`c` by interval Newton on :math:`G'`.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.core.errors import PrecisionError
from riemann_tre.core.precision import working_dps

arb = flint.arb

__all__ = ["UmEnclosure", "g_log_derivative", "gprime", "newton_u_m", "s2_hpp_hp2"]


def g_log_derivative(x: flint.arb, a: flint.arb, b: flint.arb) -> flint.arb:
    r""":math:`g'(x)/g(x) = \frac{1}{2(1-x)} - \frac{b}{1-bx} - \frac{b/a}{2(1+bx/a)}`."""
    eta = b / a
    return 1 / (2 * (1 - x)) - b / (1 - b * x) - eta / (2 * (1 + eta * x))


def gprime(x: flint.arb, a: flint.arb, b: flint.arb) -> flint.arb:
    r""":math:`g'(x)` (:func:`.boxes.g` times :func:`g_log_derivative`)."""
    return bx.g(x, a, b) * g_log_derivative(x, a, b)


def s2_hpp_hp2(a: flint.arb, b: flint.arb, eps: flint.arb, u: flint.arb) -> flint.arb:
    r""":math:`u^2(h''(u) + h'(u)^2)` for :math:`c = b\varepsilon > 0`, by the formula of the
    module docstring (no cancellation)."""
    rho = eps / u
    gu = bx.g(u, a, b)
    sq = (1 + rho).sqrt()
    w = gu / sq
    return -(1 - w) * w - u * gprime(u, a, b) / sq - gu * rho / (2 * sq * (1 + rho))


@dataclass(frozen=True)
class UmEnclosure:
    r"""A certified enclosure ``lo < u_m < hi`` of the zero of :math:`G'`, and of
    :math:`u_m/|\beta|` and :math:`h'(u_m)`."""

    lo: Fraction
    hi: Fraction
    ball: flint.arb
    ratio_to_beta: flint.arb
    hprime: flint.arb
    iterations: int


def newton_u_m(a: Any, b: Any, c: Any, *, dps: int = 20, rel: str = "1e-6") -> UmEnclosure:
    r"""The zero :math:`u_m` of :math:`G'(u) = e^{-2\pi\sqrt{ab} + h(u)}h'(u) - 1` for one
    :math:`c > 0`, by interval Newton: :math:`N(U) = m - G'(m)/G''(U) \subset \mathrm{int}\,U`
    proves one zero in :math:`U` (unique there: :math:`G'' \ne 0` on :math:`U`), with
    :math:`G'' = f\,(h'' + h'^2)` (:func:`s2_hpp_hp2`) and :math:`h` on the ball :math:`U`
    from the Carlson form (:func:`.boxes.h`). Uniqueness on all of :math:`]|\beta|, u_0[` is
    the claim proved by the three inequalities of the module docstring.

    Examples
    --------
    >>> e = newton_u_m("12.54", "0.06", "1e-8")
    >>> print(e.ball.str(8, radius=False), e.ratio_to_beta.str(5, radius=False))
    3.5334725e-5 212.01
    """
    A, B, C = (bx.exact(bx.frac(v)) for v in (a, b, c))
    if not C > 0:
        raise ValueError("u_m is defined for c > 0")
    with working_dps(dps):
        eps = C / B
        sab2 = 2 * arb.pi() * (A * B).sqrt()

        def Gp(u: flint.arb) -> flint.arb:
            hv = bx.h(A, B, C, u, u_minus_beta=u + eps)
            hp = (1 - bx.g(u, A, B) / (1 + eps / u).sqrt()) / u
            return (-sab2 + hv).exp() * hp - 1

        # bisection on the sign of G' in log u between |beta| and 1/2 (floats guide only)
        import math

        lo_f, hi_f = math.log(float(eps.mid())), math.log(0.5)
        for _ in range(200):
            mid = 0.5 * (lo_f + hi_f)
            if Gp(arb(math.exp(mid))) > 0:
                lo_f = mid
            else:
                hi_f = mid
            if hi_f - lo_f < 1e-14:
                break
        ut = bx.exact(Fraction(math.exp(0.5 * (lo_f + hi_f))))
        d = bx.exact(bx.frac(rel))
        U = (ut * (1 - d)).union(ut * (1 + d))
        for it in range(1, 8):
            hU = bx.h(A, B, C, U, u_minus_beta=U + eps)
            dG = (-sab2 + hU).exp() * s2_hpp_hp2(A, B, eps, U) / (U * U)
            m = arb(U.mid())
            N = m - Gp(m) / dG
            if N.lower() > U.lower() and N.upper() < U.upper():
                hp = (1 - bx.g(N, A, B) / (1 + eps / N).sqrt()) / N
                return UmEnclosure(bx.to_fraction(N.lower()), bx.to_fraction(N.upper()), N,
                                   N / eps, hp, it)
            U = U.intersection(N) if U.overlaps(N) else N
    raise PrecisionError("u_m: interval Newton did not contract; widen rel or raise dps")

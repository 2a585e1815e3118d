r"""The kernel integral of the heuristic proof of Theorem 1, in any number system, and the
closed-form bounds of Sup. Sec. III built on it.

With :math:`d(x) = 1/\sqrt{x(x-\beta)} - 1/x` (the difference of the two-branch density and
its :math:`c = 0` limit; main text before Eq. (5), Sup. Sec. III),

.. math:: K(u) = \int_u^1 d(x)\,dx = 2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-\beta/u}},
          \qquad u \ge \max(0, \beta),\ u > 0 .

It is written once here and used by every module that needs it, in its own number system:
floats (``math``, the default), numpy arrays (``sqrt=np.sqrt, log=np.log``), Arb balls
(``sqrt=flint.arb.sqrt, log=flint.arb.log``) or sympy (``sqrt=sp.sqrt, log=sp.log``). The
caller passes :math:`w = \sqrt{1-\beta/u}` to :func:`kernel_integral_of_root` when it has a
better way to compute it (from :math:`\ln u`, or as a ball straddling 0 at :math:`u = \beta`);
:func:`kernel_integral_formula` takes :math:`u` itself.

Bounding :math:`|K| \le 2\ln(1+\sqrt2)` and the other factor of :math:`h_1` by
:math:`1/\sqrt{1-u_0}`, and :math:`h_2` by :math:`2\ln 2`, Sup. Sec. III gets
:math:`|h| \le M(u_0) = 2\ln(1+\sqrt2)/\sqrt{1-u_0} + 2\ln 2`. :func:`bound_h1_arb`,
:func:`bound_h2_arb` and :func:`M_arb` are these as balls at the current flint precision, used by
:mod:`riemann_tre.hfunction.bounds` (as Results) and :mod:`riemann_tre.effects.tre` alike.

Examples
--------
>>> round(kernel_integral_formula(0.001 / 0.06, 0.3), 12)  # beta = -c/b, c = -0.001
0.019989116843
>>> round(kernel_integral_of_root(0.25, 0.0), 12)  # u = beta: 2 ln(1 + sqrt(1 - beta))
1.24762143273
>>> import flint
>>> kernel_integral_formula(flint.arb(1) / 4, flint.arb(1) / 2,
...                         sqrt=flint.arb.sqrt, log=flint.arb.log)
[0.17802143925060...]
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import flint

from riemann_tre.core.numbers import to_arb

__all__ = ["M_arb", "bound_h1_arb", "bound_h2_arb", "kernel_integral_formula",
           "kernel_integral_of_root"]


def kernel_integral_of_root(beta: Any, w: Any, *, sqrt: Callable[[Any], Any] = math.sqrt,
                            log: Callable[[Any], Any] = math.log) -> Any:
    r""":math:`2\ln\frac{1+\sqrt{1-\beta}}{1+w}` with :math:`w = \sqrt{1-\beta/u}` given.

    Parameters
    ----------
    beta : number, array or ball
        :math:`\beta = -c/b`.
    w : same kind
        :math:`\sqrt{1-\beta/u}` (``0`` at :math:`u = \beta`).
    sqrt, log : callables
        The square root and logarithm of the number system (default ``math``).
    """
    return 2 * log((1 + sqrt(1 - beta)) / (1 + w))


def kernel_integral_formula(beta: Any, u: Any, *, sqrt: Callable[[Any], Any] = math.sqrt,
                            log: Callable[[Any], Any] = math.log) -> Any:
    r""":math:`K(u) = 2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-\beta/u}}` (see the module).

    Parameters
    ----------
    beta, u : numbers, arrays, balls or sympy expressions
    sqrt, log : callables
        As in :func:`kernel_integral_of_root`.
    """
    return kernel_integral_of_root(beta, sqrt(1 - beta / u), sqrt=sqrt, log=log)


# ----------------------------------------------------------------------------------------
# The closed-form bounds of Sup. Sec. III built on it, as Arb balls
# ----------------------------------------------------------------------------------------
def bound_h1_arb(u0: Any) -> flint.arb:
    r""":math:`2\ln(1+\sqrt2)/\sqrt{1-u_0}` as a ball at the current flint precision."""
    two = flint.arb(2)
    return 2 * (1 + two.sqrt()).log() / (1 - to_arb(u0)).sqrt()


def bound_h2_arb() -> flint.arb:
    r""":math:`2\ln 2` as a ball at the current flint precision."""
    return 2 * flint.arb(2).log()


_M_ARB: dict[tuple[Any, ...], flint.arb] = {}


def M_arb(u0: Any) -> flint.arb:
    r""":math:`M(u_0)` as a ball at the current flint precision (remembered per ``u0`` and
    precision; ``u0`` is not validated here, see :func:`riemann_tre.hfunction.bounds.M`)."""
    try:
        key: tuple[Any, ...] | None = (type(u0), u0, flint.ctx.prec)
        got = _M_ARB.get(key)  # type: ignore[arg-type]
    except TypeError:  # an unhashable u0
        key, got = None, None
    if got is None:
        got = bound_h1_arb(u0) + bound_h2_arb()
        if key is not None:
            if len(_M_ARB) > 256:
                _M_ARB.clear()
            _M_ARB[key] = got
    return got

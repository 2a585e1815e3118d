r"""The curve and the form :math:`\omega` of Eq. (3) in sympy symbols.

The parameters follow the library's convention (:mod:`riemann_tre.geometry.params`):
:math:`a > 0`, :math:`0 < b < 1`, :math:`c` real, :math:`\alpha = -a/b`, :math:`\beta = -c/b`,
and (Eq. 3)

.. math:: \omega = \frac1b\,\frac{1-bx}{\sqrt{x(x-\beta)(1-x)(x-\alpha)}}\,dx .

The symbols carry sympy assumptions (``a, b`` positive, ``c, x, u, beta`` real) so that exact
reductions respect the domain.

Examples
--------
>>> omega_density(x).subs({a: 12, b: sp.Rational(1, 2), c: 0, x: sp.Rational(1, 4)})
28*sqrt(291)/291
>>> ALPHA, BETA
(-a/b, -c/b)
"""

from __future__ import annotations

import sympy as sp

__all__ = ["ALPHA", "BETA", "a", "b", "beta", "c", "omega_density", "quartic", "u", "x"]

a, b = sp.symbols("a b", positive=True)
c = sp.Symbol("c", real=True)
x = sp.Symbol("x", real=True)
u = sp.Symbol("u", real=True)
beta = sp.Symbol("beta", real=True)

#: :math:`\alpha = -a/b` in the body parameters.
ALPHA = -a / b
#: :math:`\beta = -c/b` in the body parameters.
BETA = -c / b


def quartic(var: sp.Expr = x, alpha: sp.Expr = ALPHA, beta_: sp.Expr = BETA) -> sp.Expr:
    r"""The quartic :math:`P(x) = x(x-\beta)(1-x)(x-\alpha)` of the curve :math:`y^2 = P(x)`.

    >>> sp.factor(quartic().subs(c, 0))
    -x**2*(a + b*x)*(x - 1)/b
    """
    return var * (var - beta_) * (1 - var) * (var - alpha)


def omega_density(var: sp.Expr, alpha: sp.Expr = ALPHA, beta_: sp.Expr = BETA) -> sp.Expr:
    r"""The density of :math:`\omega` (Eq. 3) at ``var``:
    :math:`(1/b)(1-bx)/\sqrt{x(x-\beta)(1-x)(x-\alpha)}`.

    Parameters
    ----------
    var : sympy expression
        The point :math:`x`.
    alpha, beta_ : sympy expressions, optional
        The branch points :math:`\alpha`, :math:`\beta` (default :data:`ALPHA`,
        :data:`~riemann_tre.symbolic.curve.BETA`).

    Returns
    -------
    sympy.Expr
    """
    return (1 / b) * (1 - b * var) / sp.sqrt(quartic(var, alpha, beta_))

r"""The curve :math:`y^2 = P(x)` of the form :math:`\omega` (Eq. 4) and its sheet convention.

.. math::

    P(x) = x\,(x-\beta)\,(1-x)\,(x-\alpha), \qquad
    \omega = \frac{1}{b}\,\frac{1 - b x}{y}\,dx .

Sheet convention (stated once, applied by :func:`principal_y`)
----------------------------------------------------------------
The cuts are

* the segment between :math:`0` and :math:`\beta` (it shrinks to the pole as :math:`c \to 0`),
* the ray :math:`(-\infty, \alpha]` and the ray :math:`[1, +\infty)` (joined through
  :math:`x = \infty`, which is not a branch point: :math:`\deg P = 4`).

Off the cuts the *upper sheet* carries the single-valued branch

.. math::

    Y(x) = x\sqrt{1 - \beta/x}\;\sqrt{x - \alpha}\;\sqrt{1 - x}

with principal square roots: :math:`\sqrt{1-\beta/x}` has its cut exactly on the segment
:math:`[0, \beta]` (also for complex :math:`\beta`), :math:`\sqrt{x-\alpha}` on
:math:`(-\infty, \alpha]`, :math:`\sqrt{1-x}` on :math:`[1, \infty)`. On the real interval
:math:`(\max(0, \beta), 1)`, where the paper integrates, :math:`Y > 0`. The lower sheet carries
:math:`-Y`. A path changes sheet each time it crosses a cut (:mod:`riemann_tre.geometry.sheets`).

With this choice the cycle :math:`\delta` (a circle around :math:`\beta` and :math:`0`) lies on
one sheet, as in Fig. 3, and :math:`\tilde\delta` (a circle around 0 only) changes sheet once per
turn.
"""

from __future__ import annotations

from typing import Any

import mpmath

from riemann_tre.geometry.params import Parameters, alpha_beta

#: Sheet labels: +1 upper (y = Y), -1 lower (y = -Y).
UPPER, LOWER = 1, -1


def quartic(p: Parameters, x: Any, beta: Any = None) -> Any:
    r""":math:`P(x) = x (x - \beta)(1 - x)(x - \alpha)` at the current precision.

    ``beta`` may be given explicitly (complex during a loop of the parameter ``c``).
    """
    beta = p.beta if beta is None else beta
    return x * (x - beta) * (1 - x) * (x - p.alpha)


def principal_y(
    p: Parameters, x: Any, beta: Any = None, near: tuple[Any, Any] | None = None
) -> Any:
    """The upper-sheet branch :math:`Y(x)` of the module docstring (not on a cut).

    ``near = (kind, d)`` gives the exact offset ``d = x - e`` from the branch point ``e`` named
    by ``kind`` (one of :data:`BRANCH_KINDS`): the factor that vanishes at ``e`` is then formed
    from ``d`` rather than from the rounded ``x - e``, which keeps every digit at the
    integrable endpoint singularities. (A name, not a value: quadrature raises the precision
    internally, and a value comparison would then silently fail.)
    """
    beta = p.beta if beta is None else beta
    alpha = p.alpha
    x = mpmath.mpmathify(x)
    f0, fb, fa, f1 = x, x - beta, x - alpha, 1 - x
    if near is not None:
        kind, d = near
        if kind == "zero":
            f0 = d
        elif kind == "beta":
            fb = d
        elif kind == "alpha":
            fa = d
        elif kind == "one":
            f1 = -d
        else:
            raise ValueError(f"unknown branch point kind {kind!r}")
    return f0 * mpmath.sqrt(fb / f0) * mpmath.sqrt(fa) * mpmath.sqrt(f1)


def lift(p: Parameters, x: Any, sheet: int = UPPER, beta: Any = None) -> Any:
    """The value of ``y`` over ``x`` on ``sheet`` (``+1`` upper, ``-1`` lower)."""
    if sheet not in (UPPER, LOWER):
        raise ValueError(f"sheet must be +1 (upper) or -1 (lower), got {sheet!r}")
    return sheet * principal_y(p, x, beta)


def omega_numerator(p: Parameters, x: Any) -> Any:
    r"""The numerator :math:`(1 - b x)/b` of :math:`\omega = \frac{(1 - bx)}{b}\frac{dx}{y}`."""
    b = p.b
    return (1 - b * x) / b


#: Names of the finite branch points, in the order of :func:`finite_branch_points`.
BRANCH_KINDS = ("alpha", "beta", "zero", "one")


def finite_branch_points(p: Parameters, beta: Any = None) -> list[Any]:
    r"""The four finite branch points :math:`\alpha, \beta, 0, 1` (in this order)."""
    beta = p.beta if beta is None else beta
    return [p.alpha, beta, mpmath.mpf(0), mpmath.mpf(1)]


def cuts(p: Parameters, beta: Any = None) -> list[tuple[Any, Any]]:
    r"""The cuts as pairs of end points; ``mpmath.inf`` marks a ray to infinity."""
    beta = p.beta if beta is None else beta
    return [(mpmath.mpf(0), beta), (-mpmath.inf, p.alpha), (mpmath.mpf(1), mpmath.inf)]


def sympy_curve() -> dict[str, Any]:
    """Exact (sympy) representation: symbols, ``P(x)`` and the form's coefficient ``(1-bx)/b``."""
    import sympy as sp

    x = sp.Symbol("x")
    a, b = sp.symbols("a b", positive=True)
    c = sp.Symbol("c", real=True)
    alpha, beta = alpha_beta(a, b, c)
    P = x * (x - beta) * (1 - x) * (x - alpha)
    return {"x": x, "a": a, "b": b, "c": c, "alpha": alpha, "beta": beta, "P": P,
            "omega_coefficient": (1 - b * x) / b}


def principal_y_array(p: Parameters, x: Any, beta: Any = None) -> Any:
    r"""The upper-sheet branch :math:`Y(x)` of :func:`principal_y`, vectorised in numpy double
    precision (for pictures: grids of :math:`10^5` points).

    The same factorisation :math:`x\sqrt{1 - \beta/x}\,\sqrt{x - \alpha}\,\sqrt{1 - x}` with
    numpy's principal square roots, so the cuts and the sheet are those of the module
    docstring; off the cuts it agrees with :func:`principal_y` to rounding. On a cut the value
    is one of the two limits, and at :math:`x = 0` it is NaN.

    Parameters
    ----------
    p : Parameters
    x : array_like of complex
    beta : complex, optional
        Replaces :math:`\beta` (as in :func:`principal_y`).

    Returns
    -------
    numpy.ndarray of complex

    Examples
    --------
    >>> import numpy as np
    >>> p = Parameters("12.54", "0.06", "-1e-3")
    >>> y = principal_y_array(p, np.array([0.5, 0.3 + 0.2j]))
    >>> bool(y[0].real > 0 and abs(y[0].imag) == 0)  # Y > 0 on (max(0, beta), 1)
    True
    >>> bool(abs(complex(principal_y(p, mpmath.mpc(0.3, 0.2))) - y[1]) < 1e-14)
    True
    """
    import numpy as np

    z = np.asarray(x, dtype=complex)
    alpha = float(p.alpha)
    bb: Any = p.beta if beta is None else beta
    bb = complex(bb)
    bv: Any = bb.real if bb.imag == 0 else bb
    with np.errstate(divide="ignore", invalid="ignore"):
        return z * np.sqrt(1 - bv / z) * np.sqrt(z - alpha) * np.sqrt(1 - z)

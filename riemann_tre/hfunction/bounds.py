r"""The bounds of Sup. Sec. III on :math:`h = h_1 + h_2` (Eq. 5), rigorous (Arb).

.. math::

    |h_1| \le \frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}}, \qquad |h_2| \le 2\ln 2, \qquad
    |h| \le M(u_0) = \frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}} + 2\ln 2, \qquad m = M(1/2) \simeq 3.879,

claimed on :math:`|\beta| < u \le u_0`. Each is written once, as a ball at the current
precision (:func:`~riemann_tre.integrals.kernel.bound_h1_arb`,
:func:`~riemann_tre.integrals.kernel.bound_h2_arb`, :func:`~riemann_tre.integrals.kernel.M_arb`,
in the integrals layer so that :mod:`riemann_tre.effects` uses the same), and returned as a
:class:`~riemann_tre.core.result.Result` by :func:`bound_h1`, :func:`bound_h2`, :func:`M`.
``u0`` is converted at the working precision (an ``int``, ``Fraction`` or ``float`` exactly,
a decimal string to a ball of radius below :math:`10^{-\mathrm{dps}}`), so every digit asked
for is correct:

>>> r = M("0.9", dps=40)
>>> mpmath.nstr(r.value, 40), r.error < mpmath.mpf(10) ** -40
('6.960590370108634594685896436342334063698', True)

:func:`bound_h1_corrected` is a proven replacement of the :math:`h_1` bound (whose published
proof has a gap) and :func:`h2_majorant_check` tests the pointwise majorant behind the
:math:`h_2` bound. The suprema themselves are located by :mod:`riemann_tre.hfunction.scan`.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any

import flint
import mpmath
import numpy as np

from riemann_tre.core.errors import DomainError
from riemann_tre.core.numbers import ball_result, to_arb
from riemann_tre.core.precision import resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters, to_mpf
from riemann_tre.integrals.carlson import params_arb
from riemann_tre.integrals.kernel import M_arb, bound_h1_arb, bound_h2_arb

__all__ = [
    "M",
    "ball_result",
    "bound_h1",
    "bound_h1_corrected",
    "bound_h2",
    "check_u0",
    "h2_majorant_check",
    "m",
]


def check_u0(u0: Any) -> None:
    """Raise :class:`~riemann_tre.core.errors.DomainError` unless :math:`0 < u_0 < 1`.

    >>> check_u0("1.5")
    Traceback (most recent call last):
    ...
    riemann_tre.core.errors.DomainError: u0 must lie in the open interval ]0, 1[, got u0 = 1.5
    """
    with working_dps(30):
        v = to_mpf(u0, "u0")
    if not 0 < v < 1:
        raise DomainError(f"u0 must lie in the open interval ]0, 1[, got u0 = {u0}")


def _closed_form(ball: Callable[[], flint.arb], u0: Any, dps: int | None) -> Result:
    """``ball()`` at ``dps`` digits as a rigorous Result, after validating ``u0`` (if given)."""
    dps = resolve_dps(dps)
    if u0 is not None:
        check_u0(u0)
    with working_dps(dps):
        return ball_result(ball(), dps, "closed-form")


def bound_h1(u0: Any, *, dps: int | None = None) -> Result:
    r"""The bound on :math:`h_1` of Sup. Sec. III: :math:`\frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}}`.

    Arguments, result and errors as for :func:`M`.

    Examples
    --------
    >>> mpmath.nstr(bound_h1("0.5", dps=10).value, 10)
    '2.492900961'
    """
    return _closed_form(lambda: bound_h1_arb(u0), u0, dps)


def bound_h2(u0: Any = None, *, dps: int | None = None) -> Result:
    r"""The bound on :math:`h_2` of Sup. Sec. III: :math:`2\ln 2` (independent of :math:`u_0`).

    ``u0``, when given, is only validated (so that all three bounds take the same arguments).

    Examples
    --------
    >>> mpmath.nstr(bound_h2(dps=10).value, 10)
    '1.386294361'
    """
    return _closed_form(bound_h2_arb, u0, dps)


def M(u0: Any, *, dps: int | None = None) -> Result:
    r""":math:`M(u_0) = \frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}} + 2\ln 2` for :math:`u_0\in\,]0,1[`.

    The bound on :math:`|h_{a,b,c}|` on :math:`]|\beta|, u_0]` of Sup. Sec. III, used in
    Theorem 1 (with :math:`u_0 = 1/2`, :math:`m = M(1/2) \simeq 3.879`).

    Parameters
    ----------
    u0 : number
        Exact (``int``, ``Fraction``, ``float``) or a decimal string, read at the working
        precision.
    dps : int, optional
        Digits (default :data:`~riemann_tre.core.precision.DEFAULT_DPS`).

    Returns
    -------
    Result
        Rigorous (Arb), ``method="closed-form"``.

    Raises
    ------
    DomainError
        Unless :math:`0 < u_0 < 1`.

    Examples
    --------
    >>> mpmath.nstr(M("0.5", dps=12).value, 12)
    '3.87919532168'
    """
    return _closed_form(lambda: M_arb(u0), u0, dps)


def m(*, dps: int | None = None) -> Result:
    r""":math:`m = M(1/2) = 2\sqrt2\ln(1+\sqrt2) + 2\ln 2 \simeq 3.879` (Theorem 1).

    Examples
    --------
    >>> mpmath.nstr(m(dps=10).value, 4)
    '3.879'
    """
    return M(Fraction(1, 2), dps=dps)


def bound_h1_corrected(p: Parameters, u0: Any, *, dps: int | None = None) -> Result:
    r"""A proven bound on :math:`\sup_{]|\beta|, u_0]}|h_1|` that closes the gap of Sup. Sec. III.

    The paper bounds :math:`g(x) \le 1/\sqrt{1-u_0}` on the whole of :math:`[u, 1]`, but this
    holds only for :math:`x \le u_0` (:math:`g \to \infty` at :math:`x = 1`). Splitting at
    :math:`u_0` and using :math:`g(x) \le 1/\sqrt{1-x}` and that :math:`|d|` decreases on
    :math:`[u_0, 1]`:

    .. math::

        |h_1(u)| \le \frac{1}{\sqrt{1-u_0}}\sup_{u}\Big|\int_u^{u_0} d\Big|
            + 2\sqrt{1-u_0}\,|d(u_0)|, \qquad
        \sup_u\Big|\int_u^{u_0} d\Big| =
        \begin{cases} 2\ln(1+\sqrt{1-\beta/u_0}), & c < 0,\\
        2\ln\frac{1+\sqrt2}{1+\sqrt{1-\beta/u_0}}, & c > 0. \end{cases}

    Both terms are below the paper's :math:`2\ln(1+\sqrt2)/\sqrt{1-u_0}` for small
    :math:`|\beta|`, so the paper's :math:`h_1` bound is true in the regime of Theorem 1 even
    though its proof is not.
    """
    dps = resolve_dps(dps)
    check_u0(u0)
    with working_dps(dps):
        u0b = to_arb(u0)
        a, b, c = params_arb(p)
        beta = -c / b
        if p.regime == "separatrix":
            return Result(mpmath.mpf(0), mpmath.mpf(0), dps, "h1 = 0 on c = 0", True)
        if abs(beta) >= u0b:
            raise DomainError("the interval ]|beta|, u0[ is empty")
        sq = (1 - beta / u0b).sqrt()
        if p.regime == "oscillating":
            head = 2 * (1 + sq).log()
        else:
            head = 2 * ((1 + flint.arb(2).sqrt()) / (1 + sq)).log()
        d_u0 = abs((1 / sq - 1) / u0b)
        ball = head / (1 - u0b).sqrt() + 2 * (1 - u0b).sqrt() * d_u0
        return ball_result(ball, dps, "closed-form (split at u0)")


def h2_majorant_check(p: Parameters, n: int = 20001) -> tuple[bool, float, float]:
    r"""Check, on a grid in double precision, the pointwise majorant of the :math:`h_2` bound:

    .. math::

        \Big|\frac{1-bx}{\sqrt{(1-x)(1+bx/a)}} - 1\Big| \le \frac{1}{\sqrt{1-x}} - 1,
        \qquad 0 < x < 1,

    (Sup. Sec. III, "valid for :math:`ab` large enough"). The upper side always holds; the lower
    side is :math:`\varphi(x) = \frac{1-bx}{\sqrt{1+bx/a}} + 1 - 2\sqrt{1-x} \ge 0`, whose slope
    at 0 is :math:`1 - b - b/(2a)`: it fails near 0 whenever :math:`b(1 + 1/(2a)) > 1`.

    Numerically the minimum of :math:`\varphi(x)/x` is at :math:`x = 0`, so the majorant holds
    exactly when :math:`a \ge b/(2(1-b))`, i.e. :math:`ab \ge b^2/(2(1-b))`: a condition on
    :math:`a` for fixed :math:`b` that grows without bound as :math:`b \to 1`.

    Returns
    -------
    (holds, x_worst, min_phi_scaled)
        ``min_phi_scaled`` is :math:`\min_{[0,1]} \varphi(x)/x` (value :math:`1 - b - b/(2a)` at
        0; negative when the majorant fails).
    """
    with working_dps(20):
        a, b = float(p.a), float(p.b)
    x = np.concatenate([[0.0], np.geomspace(1e-12, 1e-3, 200), np.linspace(1e-3, 1.0, n)])
    # phi(x)/x without cancellation: 2/(1 + sqrt(1-x)) + (b^2 x - 2b - b/a) / (S (1 - bx + S)).
    S = np.sqrt(1 + b * x / a)
    scaled = 2 / (1 + np.sqrt(1 - x)) + (b * b * x - 2 * b - b / a) / (S * (1 - b * x + S))
    i = int(np.argmin(scaled))
    return bool(scaled[i] >= 0), float(x[i]), float(scaled[i])

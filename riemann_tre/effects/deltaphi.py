r"""The precession :math:`\Delta\phi(\epsilon)` of the symmetric twist (Eq. 2 and Eq. 3).

.. math::

    \Delta\phi(\epsilon) = \int_{-\pi/2+\epsilon}^{\pi/2-\epsilon}
        \frac{1 - b\cos^2\psi}{\sqrt{(a + b\cos^2\psi)(c + b\cos^2\psi)}}\,d\psi
    \;=\; F_{a,b,c}(\sin^2\epsilon) = \int_{\sin^2\epsilon}^1\omega .

:func:`delta_phi` uses the right-hand side (Carlson, rigorous); :func:`delta_phi_eq2` the
left-hand side by quadrature in :math:`\psi`, an independent route used to check Eq. (3).
"""

from __future__ import annotations

import math
from typing import Any

import flint
import mpmath

from riemann_tre.core.errors import DomainError, PrecisionError
from riemann_tre.core.numbers import (
    arb_to_mpf,
    ball_result,
    exact_float,
    exact_fraction,
    to_arb,
    to_mpf,
)
from riemann_tre.core.precision import (
    GUARD_DIGITS,
    VALIDATION_DPS,
    resolve_dps,
    working_dps,
    working_prec,
)
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals.carlson import (
    F_ball,
    carlson_constants,
    check_u,
    domain_info,
    regime,
)


def _u_of_eps(p: Parameters, eps: Any) -> Any:
    """``sin^2 eps`` at the current mpmath precision (for the domain check; ``eps`` is
    already known to be at most pi/2)."""
    e = to_mpf(eps, "eps")
    if e < 0:
        raise DomainError(f"eps = {eps} is outside [0, pi/2]")
    return mpmath.sin(min(e, mpmath.pi / 2)) ** 2


def eps_ball(eps: Any) -> flint.arb:
    """An Arb ball that contains the exact ``eps`` (a decimal string, ``Fraction`` or ``int``
    exactly; a float or mpmath number from its binary value)."""
    fe = exact_fraction(eps)
    return to_arb(eps if fe is None else fe)


#: Binary precisions at which ``eps <= pi/2`` is decided (an exact input differs from the
#: irrational pi/2; a decimal of n digits by about 10^-n or more).
_UPPER_PRECS = (128, 512, 2048, 8192, 32768)


def check_eps_upper(eps: Any) -> None:
    r"""Raise :class:`~riemann_tre.core.errors.DomainError` unless :math:`0 \le \epsilon \le
    \pi/2`, decided in Arb
    from the exact input (so that ``pi/2 + 5e-65`` is refused at any ``dps``).

    >>> above = "1.57079632679489661923132169163975144209858469968755291048747229616"
    >>> check_eps_upper(above)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    riemann_tre.core.errors.DomainError: eps = 1.5707963...229616 is above pi/2
    """
    with working_dps(VALIDATION_DPS, guard=0):
        if to_mpf(eps, "eps") < 0:
            raise DomainError(f"eps = {eps} is outside [0, pi/2]")
    for bits in _UPPER_PRECS:
        with working_prec(bits):
            gap = flint.arb.pi() / 2 - eps_ball(eps)
            if gap > 0:
                return
            if gap < 0:
                raise DomainError(f"eps = {eps} is above pi/2")
    raise DomainError(f"eps = {eps} cannot be separated from pi/2 at {bits} bits")


def _eps_clearly_inside(p: Parameters, eps: Any) -> bool:
    """True when ``eps`` is certainly inside the domain (a float test with a margin of 1e-9,
    far above rounding); False means "decide at 60 digits", never "outside"."""
    fe = exact_float(eps)
    if fe is None:
        return False
    lo = domain_info(p).lo_float  # above max(0, beta) by a relative 1e-9
    if lo >= 1:  # c within 1e-9 of -b: the lower end is next to pi/2, decide at 60 digits
        return False
    return (math.asin(math.sqrt(lo)) if lo > 0 else 0.0) < fe < 1.5707963


def check_eps(p: Parameters, eps: Any) -> None:
    """Raise unless ``sin^2 eps`` lies in the real domain of ``F`` (oscillating: ``>= |beta|``)
    and ``eps <= pi/2`` (decided exactly: :func:`check_eps_upper`)."""
    if _eps_clearly_inside(p, eps):
        return
    check_eps_upper(eps)
    with working_dps(VALIDATION_DPS, guard=0):
        u = _u_of_eps(p, eps)
        try:
            check_u(p, u)
        except DomainError:
            lo = mpmath.asin(mpmath.sqrt(max(p.beta, 0)))
            raise DomainError(
                f"eps = {eps} is outside the domain of Delta phi: need "
                f"{mpmath.nstr(lo, 8)} = arcsin(sqrt(max(0, beta))) <= eps <= pi/2"
                + (" and eps > 0 on the separatrix" if regime(p) == "separatrix" else "")
            ) from None


def delta_phi_ball(p: Parameters, eps: Any) -> flint.arb:
    r""":math:`F(\sin^2\epsilon)` as a ball at the current precision, with :math:`\epsilon`
    carried as a ball: :math:`u = \sin^2\epsilon` and :math:`1 - u = \cos^2\epsilon` are
    Arb functions of the ball, so the rounding of the input is inside the result and
    :math:`1 - u` keeps its relative precision next to :math:`\epsilon = \pi/2`."""
    e = eps_ball(eps)
    s, c = e.sin(), e.cos()
    return F_ball(carlson_constants(p), s * s, False, c * c)


def delta_phi(p: Parameters, eps: Any, *, dps: int | None = None) -> Result:
    r""":math:`\Delta\phi_{a,b,c}(\epsilon) = F(\sin^2\epsilon)` (Eq. 3), rigorous (Arb).

    The input ``eps`` is enclosed exactly and carried as a ball (:func:`delta_phi_ball`), so
    the returned error bounds the whole error, the rounding of ``sin^2 eps`` included; a ball
    that is not tight enough is recomputed at a higher precision.

    Examples
    --------
    >>> from riemann_tre.geometry.params import Parameters
    >>> r = delta_phi(Parameters("12.54", "0.06", "0.001"), "0.01", dps=20)
    >>> print(mpmath.nstr(r.value, 20))
    7.5748676082294575215

    Next to :math:`\pi/2` the value is tiny and still gets its digits (Issue 11):

    >>> e = "1.5707963267948966192313215916397514420985846996875529104874722961539"
    >>> print(delta_phi(Parameters("12.54", "0.06", "-0.001"), e, dps=20))
    2.1804522020028925290e-25 (+/- 1.7e-45, carlson-arb)
    """
    dps = resolve_dps(dps)
    check_eps(p, eps)
    ball = None
    for extra in (0, dps + 10, 3 * dps + 30):
        with working_dps(dps + extra):
            ball = delta_phi_ball(p, eps)
            # aim at dps significant digits (a tiny value next to pi/2 would otherwise get
            # only the absolute tolerance); settle for the absolute one at the last rung
            if ball.is_finite() and ball.rad() <= abs(ball.mid()) * flint.arb(10) ** -dps:
                break
    assert ball is not None
    with working_dps(dps):
        r = ball_result(ball, dps, "carlson-arb")
        u = arb_to_mpf(ball_u(eps))[0]
    return Result(r.value, r.error, dps, r.method, True, {"u": u})


def ball_u(eps: Any) -> flint.arb:
    r""":math:`u = \sin^2\epsilon` as a ball (at the current precision)."""
    return eps_ball(eps).sin() ** 2


def delta_phi_eq2(p: Parameters, eps: Any, *, dps: int | None = None) -> Result:
    r"""Eq. (2) as printed, by tanh-sinh quadrature in :math:`\psi` (independent of Eq. 3).

    The integrand is even in :math:`\psi`; near :math:`\psi_e = \pi/2 - \epsilon` it has an
    inverse square-root singularity when :math:`c + b\cos^2\psi_e = 0`, removed by
    :math:`\psi = \psi_e (1 - (1 - \tau)^2)`. The error is the difference of two precisions.
    """
    dps = resolve_dps(dps)
    check_eps(p, eps)

    def run(extra: int) -> Any:
        with working_dps(dps, guard=GUARD_DIGITS + extra):
            a, b, c = p.a, p.b, p.c
            psi_e = mpmath.pi / 2 - to_mpf(eps, "eps")

            def g(tau: Any) -> Any:
                s = 1 - tau
                psi = psi_e * (1 - s * s)
                cos2 = mpmath.cos(psi) ** 2
                # c + b cos^2 psi without cancellation near the end:
                # cos^2 psi - cos^2 psi_e = sin(psi_e - psi) sin(psi_e + psi)
                d = mpmath.sin(psi_e * s * s) * mpmath.sin(psi_e * (2 - s * s))
                inner = c + b * mpmath.cos(psi_e) ** 2 + b * d
                return ((1 - b * cos2) / mpmath.sqrt((a + b * cos2) * inner)
                        * psi_e * 2 * s)

            return 2 * mpmath.quad(g, [0, 1], method="tanh-sinh")

    v1, v2 = run(0), run(10)
    with working_dps(dps):
        err = abs(v1 - v2)
        if err > mpmath.mpf(10) ** (-dps) * abs(v2):
            raise PrecisionError(f"Eq. (2) quadrature: two precisions differ by {err}")
        return Result(+v2, err, dps, "tanh-sinh in psi (Eq. 2)", False)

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

import mpmath

from riemann_tre.core.errors import DomainError, PrecisionError
from riemann_tre.core.numbers import exact_float, to_mpf
from riemann_tre.core.precision import GUARD_DIGITS, VALIDATION_DPS, resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals.carlson import F, check_u, domain_info, regime


def _u_of_eps(p: Parameters, eps: Any) -> Any:
    e = to_mpf(eps, "eps")
    if not 0 <= e <= mpmath.pi / 2:
        raise DomainError(f"eps = {eps} is outside [0, pi/2]")
    return mpmath.sin(e) ** 2


def _eps_clearly_inside(p: Parameters, eps: Any) -> bool:
    """True when ``eps`` is certainly inside the domain (a float test with a margin of 1e-9,
    far above rounding); False means "decide at 60 digits", never "outside"."""
    fe = exact_float(eps)
    if fe is None:
        return False
    lo = domain_info(p).lo_float  # above max(0, beta) by a relative 1e-9
    if lo >= 1:  # c within 1e-9 of -b: no float margin left
        return False
    return (math.asin(math.sqrt(lo)) if lo > 0 else 0.0) < fe < 1.5707963


def check_eps(p: Parameters, eps: Any) -> None:
    """Raise unless ``sin^2 eps`` lies in the real domain of ``F`` (oscillating: ``>= |beta|``)."""
    if _eps_clearly_inside(p, eps):
        return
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


def delta_phi(p: Parameters, eps: Any, *, dps: int | None = None) -> Result:
    r""":math:`\Delta\phi_{a,b,c}(\epsilon) = F(\sin^2\epsilon)` (Eq. 3), rigorous (Arb).

    Examples
    --------
    >>> from riemann_tre.geometry.params import Parameters
    >>> r = delta_phi(Parameters("12.54", "0.06", "0.001"), "0.01", dps=20)
    >>> print(mpmath.nstr(r.value, 20))
    7.5748676082294575215
    """
    dps = resolve_dps(dps)
    check_eps(p, eps)
    with working_dps(dps):
        u = _u_of_eps(p, eps)
    # F recomputes at its own working precision; pass u with the guard digits it was made with.
    r = F(p, u, dps=dps)
    return Result(r.value, r.error, dps, r.method, False, {"u": u})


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

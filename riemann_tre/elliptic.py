r"""Closed forms of the integrals of :math:`\omega` through Carlson's :math:`R_F` and :math:`R_J`.

Reduction of :math:`F(u) = \int_u^1 \omega` (Eq. 5)
-----------------------------------------------------
The Moebius map :math:`x = (u + s)/(1 + s)` sends :math:`s \in [0, \infty)` onto
:math:`x \in [u, 1)`. With :math:`q_r = (u - r)/(1 - r)` for the three other branch points
:math:`r \in \{0, \beta, \alpha\}`,

.. math::

    1 - x = \frac{1-u}{1+s},\qquad x - r = (1 - r)\frac{s + q_r}{1 + s},\qquad
    \frac{dx}{y} = C\,\frac{ds}{\sqrt{(s+q_0)(s+q_\beta)(s+q_\alpha)}},\quad
    C = \sqrt{\frac{1-u}{(1-\beta)(1-\alpha)}},

and :math:`x = 1 - (1-u)/(1+s)`. With
:math:`R_F(x,y,z) = \tfrac12\int_0^\infty \frac{dt}{\sqrt{(t+x)(t+y)(t+z)}}` and
:math:`R_J(x,y,z,p) = \tfrac32\int_0^\infty \frac{dt}{(t+p)\sqrt{(t+x)(t+y)(t+z)}}`:

.. math::
    :label: F-carlson

    F(u) = C\left[\frac{2(1-b)}{b} R_F(q_0, q_\beta, q_\alpha)
                 + \frac{2}{3}(1-u)\, R_J(q_0, q_\beta, q_\alpha, 1)\right].

Half period over the gap between :math:`\beta` and 0
-----------------------------------------------------
For adjacent roots :math:`r_1 < r_2` (:math:`\{r_1, r_2\} = \{0, \beta\}`) the map
:math:`x = (r_1 + r_2 s)/(1+s)` gives, with :math:`D = \sqrt{(1-r_2)(r_2-\alpha)}`,
:math:`p_\alpha = (r_1-\alpha)/(r_2-\alpha)`, :math:`p_1 = (1-r_1)/(1-r_2)`,

.. math::
    :label: S-carlson

    S = \int_{r_1}^{r_2}\frac{1}{b}\frac{1-bx}{\sqrt{|P(x)|}}dx
      = \frac{2(1 - b r_2)}{b D} R_F(0, p_\alpha, p_1)
        + \frac{2(r_2 - r_1)}{3 D} R_J(0, p_\alpha, p_1, 1),

which tends to :math:`\pi/\sqrt{ab}` as :math:`c \to 0` (:math:`R_F(0,1,1) = \pi/2`).

The arbitrary-precision evaluation runs in Arb balls (python-flint) from the exact decimal
inputs, so the returned error is a rigorous bound. :func:`F_double` evaluates
:eq:`F-carlson` with scipy over numpy arrays.
"""

from __future__ import annotations

from typing import Any

import flint
import mpmath
import numpy as np

from ._precision import resolve_dps, working_dps
from .errors import DomainError, PrecisionError
from .params import Parameters, to_mpf
from .result import Result

arb = flint.arb
acb = flint.acb


def to_arb(x: Any) -> flint.arb:
    """An Arb ball containing the exact value of ``x`` (decimal strings are enclosed exactly)."""
    if isinstance(x, flint.arb):
        return x
    if isinstance(x, str):
        return arb(x.strip())
    if isinstance(x, int):
        return arb(x)
    if hasattr(x, "numerator") and hasattr(x, "denominator") and not isinstance(x, float):
        return arb(int(x.numerator)) / int(x.denominator)
    return _mpf_to_arb(to_mpf(x))


def _mpf_to_arb(v: mpmath.mpf) -> flint.arb:
    """Exact conversion (``mpf.man_exp`` drops the sign, so read the raw tuple)."""
    sign, man, exp, _ = v._mpf_
    if not man:
        return arb(0)
    return arb((-int(man) if sign else int(man), int(exp)))


def arb_to_mpf(x: flint.arb) -> tuple[mpmath.mpf, mpmath.mpf]:
    """The midpoint and radius of a ball as mpmath numbers."""
    m, e = x.mid().man_exp()
    rm, re_ = x.rad().man_exp()
    return mpmath.ldexp(int(m), int(e)), mpmath.ldexp(int(rm), int(re_))


def _rf(x: flint.arb, y: flint.arb, z: flint.arb) -> flint.arb:
    return acb.elliptic_rf(acb(x), acb(y), acb(z)).real


def _rj(x: flint.arb, y: flint.arb, z: flint.arb, p: flint.arb) -> flint.arb:
    return acb.elliptic_rj(acb(x), acb(y), acb(z), acb(p)).real


def params_arb(p: Parameters) -> tuple[flint.arb, flint.arb, flint.arb]:
    """``(a, b, c)`` as Arb balls from the exact inputs."""
    return to_arb(p.a_in), to_arb(p.b_in), to_arb(p.c_in)


#: Pass as ``u`` to mean exactly :math:`u = \beta` (then :math:`q_\beta = 0` exactly; a ball
#: around :math:`\beta` would lose half its digits to the square-root singularity there).
BETA = "beta"


def F_arb(p: Parameters, u: Any) -> flint.arb:
    """:math:`F(u)` as an Arb ball at the current flint precision (Eq. :eq:`F-carlson`).

    ``u`` may be :data:`BETA` for the complete integral from the branch point :math:`\beta`.
    """
    a, b, c = params_arb(p)
    alpha, beta = -a / b, -c / b
    at_beta = isinstance(u, str) and u == BETA
    u = beta if at_beta else to_arb(u)
    one_u = 1 - u
    q0, qa = u, (u - alpha) / (1 - alpha)
    qb = arb(0) if at_beta else (u - beta) / (1 - beta)
    C = (one_u / ((1 - beta) * (1 - alpha))).sqrt()
    return C * (2 * (1 - b) / b * _rf(q0, qb, qa) + 2 * one_u / 3 * _rj(q0, qb, qa, arb(1)))


def omega_density_arb(p: Parameters, u: Any) -> flint.arb:
    r"""The density :math:`(1 - bu)/(b\sqrt{P(u)})` of :math:`\omega` at real ``u`` in the
    interval where :math:`P > 0`; :math:`F'(u) = -` this."""
    a, b, c = params_arb(p)
    u = to_arb(u)
    alpha, beta = -a / b, -c / b
    P = u * (u - beta) * (1 - u) * (u - alpha)
    return (1 - b * u) / (b * P.sqrt())


def gap_half_period_arb(p: Parameters) -> flint.arb:
    """The half period :math:`S` over the gap between :math:`\\beta` and 0 (Eq. :eq:`S-carlson`)."""
    a, b, c = params_arb(p)
    alpha, beta = -a / b, -c / b
    zero = arb(0)
    r1, r2 = (beta, zero) if p.regime == "rotating" else (zero, beta)
    D = ((1 - r2) * (r2 - alpha)).sqrt()
    pa, p1 = (r1 - alpha) / (r2 - alpha), (1 - r1) / (1 - r2)
    return (2 * (1 - b * r2) / (b * D) * _rf(zero, pa, p1)
            + 2 * (r2 - r1) / (3 * D) * _rj(zero, pa, p1, arb(1)))


def _lower_end(p: Parameters) -> mpmath.mpf:
    return max(mpmath.mpf(0), p.beta)


def check_u(p: Parameters, u: Any) -> None:
    """Raise :class:`DomainError` unless ``max(0, beta) <= u <= 1`` (``u > 0`` when ``c = 0``)."""
    if isinstance(u, str) and u == BETA:
        if p.regime == "separatrix":
            raise DomainError("u = beta = 0 is the pole of omega on the separatrix")
        return
    with mpmath.workdps(60):
        uu = to_mpf(u, "u")
        lo = _lower_end(p)
        ok = lo <= uu <= 1 and not (p.regime == "separatrix" and uu == 0)
    if not ok:
        lo_s = "0" if p.regime != "oscillating" else f"|beta| = {mpmath.nstr(lo, 8)}"
        raise DomainError(
            f"u = {u} is outside the real domain of F: need {lo_s} <= u <= 1"
            + (" and u > 0 on the separatrix c = 0" if p.regime == "separatrix" else "")
        )


def _ball_result(ball: flint.arb, dps: int, method: str) -> Result:
    mid, rad = arb_to_mpf(ball)
    if not ball.is_finite():
        raise PrecisionError(f"{method}: the Arb enclosure is not finite")
    tol = mpmath.mpf(10) ** (-dps) * max(1, abs(mid))
    if rad > tol:
        raise PrecisionError(
            f"{method}: Arb radius {mpmath.nstr(rad, 3)} exceeds the tolerance for {dps} digits"
        )
    return Result(mid, rad, dps, method, True)


def F(p: Parameters, u: Any, *, dps: int | None = None) -> Result:
    r""":math:`F_{a,b,c}(u) = \int_u^1 \omega` for real ``u`` (Eq. 5), rigorous.

    Parameters
    ----------
    p : Parameters
    u : number or BETA
        ``max(0, beta) <= u <= 1``; exact decimal strings are honoured; :data:`BETA` means
        the branch point :math:`\beta` itself (the complete integral).
    dps : int, optional

    Returns
    -------
    Result
        ``value`` with a rigorous ``error`` (Arb radius), ``method="carlson-arb"``.

    Examples
    --------
    >>> from riemann_tre.params import Parameters
    >>> print(F(Parameters("12.54", "0.06", "-0.001"), "0.3", dps=20).value)
    2.7075141973906628493
    """
    dps = resolve_dps(dps)
    check_u(p, u)
    with working_dps(dps):
        return _ball_result(F_arb(p, u), dps, "carlson-arb")


def gap_half_period(p: Parameters, *, dps: int | None = None) -> Result:
    r"""The half period :math:`S` over the gap between :math:`\beta` and 0, rigorous.

    Also defined at :math:`c = 0`, where it is :math:`\pi/\sqrt{ab}` (the residue limit).
    """
    dps = resolve_dps(dps)
    with working_dps(dps):
        return _ball_result(gap_half_period_arb(p), dps, "carlson-arb")


def F_double(a: Any, b: Any, c: Any, u: Any) -> np.ndarray:
    """Vectorised double-precision :math:`F(u)` (Eq. :eq:`F-carlson`) with scipy's Carlson
    functions; arguments broadcast as numpy arrays. No domain checks: NaN outside."""
    from scipy.special import elliprf, elliprj

    a, b, c, u = (np.asarray(v, dtype=float) for v in (a, b, c, u))
    alpha, beta = -a / b, -c / b
    q0, qb, qa = u, (u - beta) / (1 - beta), (u - alpha) / (1 - alpha)
    with np.errstate(invalid="ignore", divide="ignore"):
        C = np.sqrt((1 - u) / ((1 - beta) * (1 - alpha)))
        return C * (2 * (1 - b) / b * elliprf(q0, qb, qa)
                    + 2 * (1 - u) / 3 * elliprj(q0, qb, qa, 1.0))



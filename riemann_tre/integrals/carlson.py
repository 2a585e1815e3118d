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
inputs, so the returned error is a rigorous bound. Complete integrals (:math:`S`, and
:math:`F` from a branch point: :math:`F(\beta)`, :math:`F(0)` for ``c > 0``) use one
arithmetic-geometric mean for both :math:`R_F` and :math:`R_J` (:func:`complete_rf_rj`).
:func:`F_double` evaluates :eq:`F-carlson` with scipy over numpy arrays.
"""

from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING, Any

import flint
import mpmath

from riemann_tre.core.errors import DomainError, PrecisionError
from riemann_tre.core.numbers import (
    ball_meets_tolerance,
    ball_result,
    exact_float,
    exact_fraction,
    mpf_to_arb,
    to_arb,
    to_mpf,
)
from riemann_tre.core.precision import VALIDATION_DPS, resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters, alpha_beta
from riemann_tre.integrals import agm as _agm
from riemann_tre.integrals.constants import (
    CarlsonConstants,
    _cached,
    carlson_constants,
    density_ball,
    params_arb,
)

if TYPE_CHECKING:  # numpy is imported by the double-precision functions only (CLI start-up)
    import numpy as np

arb = flint.arb
acb = flint.acb


def rf_real(x: flint.arb, y: flint.arb, z: flint.arb) -> flint.arb:
    """Carlson's :math:`R_F(x, y, z)` of real balls (Arb's complex function, real part)."""
    return acb.elliptic_rf(acb(x), acb(y), acb(z)).real


def rj_real(x: flint.arb, y: flint.arb, z: flint.arb, p: flint.arb) -> flint.arb:
    """Carlson's :math:`R_J(x, y, z, p)` of real balls (Arb's complex function, real part)."""
    return acb.elliptic_rj(acb(x), acb(y), acb(z), acb(p)).real



#: Pass as ``u`` to mean exactly :math:`u = \beta` (then :math:`q_\beta = 0` exactly; a ball
#: around :math:`\beta` would lose half its digits to the square-root singularity there).
BETA = "beta"


def F_arb(p: Parameters, u: Any) -> flint.arb:
    r""":math:`F(u)` as an Arb ball at the current flint precision (Eq. :eq:`F-carlson`).

    ``u`` may be :data:`BETA` for the complete integral from the branch point :math:`\beta`.
    """
    k = carlson_constants(p)
    at_beta = (isinstance(u, str) and u == BETA) or _exactly_beta(p, u)
    if at_beta:
        return F_ball(k, k.beta, True)
    ub, one_u = u_balls(u)
    return F_ball(k, ub, False, one_u)




def u_balls(u: Any) -> tuple[flint.arb, flint.arb]:
    r"""``(u, 1 - u)`` as Arb balls at the current precision, ``1 - u`` formed exactly
    (from a ``Fraction``) when ``u`` is exact: a decimal ``u = 0.99...9`` with more nines than
    the working digits is a ball that contains 1, and ``1 - u`` formed from it would contain
    negative numbers (the square root of :eq:`F-carlson` is then not finite)."""
    # an mpmath number with more digits than the working precision (a root found at more
    # digits) is taken exactly, not rounded: F's error then covers the u it was given
    ub = mpf_to_arb(u) if isinstance(u, mpmath.mpf) else to_arb(u)
    one_u = 1 - ub
    if isinstance(u, flint.arb) or one_u.rel_accuracy_bits() >= flint.ctx.prec - 8:
        return ub, one_u  # no cancellation (or nothing more is known than the ball)
    fu = exact_fraction(u)
    return (ub, one_u) if fu is None else (ub, to_arb(1 - fu))


def _exactly_beta(p: Parameters, u: Any) -> bool:
    r"""Whether an exact ``u`` (``Fraction``, int, decimal string) equals
    :math:`\beta = -c/b` exactly, for exact ``b, c`` (the oscillating lower end)."""
    if not isinstance(u, Fraction | str | int):
        return False
    info = domain_info(p)
    if info.beta_exact is None:  # not oscillating, or b, c not exact
        return False
    fu = exact_fraction(u)
    return fu is not None and fu == info.beta_exact


_ONE = acb(1)


def F_ball(k: CarlsonConstants, u: flint.arb, at_beta: bool = False,
           one_u: flint.arb | None = None) -> flint.arb:
    r"""Eq. :eq:`F-carlson` at the ball ``u`` (``at_beta``: ``u`` is beta, ``q_beta = 0``).

    ``one_u``, when given, is a ball of ``1 - u`` formed without cancellation (for instance
    :math:`\cos^2\epsilon` for :math:`u = \sin^2\epsilon`); it must contain the same
    numbers as ``1 - u``.
    From a branch point (``u = beta`` or an exact ``u = 0``) the integral is complete and
    :func:`complete_rf_rj` (one AGM iteration) replaces Carlson's duplication."""
    if one_u is None:
        one_u = 1 - u
    qa = (u - k.alpha) / k.one_alpha
    C = (one_u / k.prod).sqrt()
    if at_beta or u.is_zero():
        # R_F(q0, 0, qa) with q0 = beta, or R_F(0, qb, qa) at u = 0 (symmetric functions)
        y = u if at_beta else (u - k.beta) / k.one_beta
        got = complete_rf_rj(y, qa, arb(1))
        if got is not None:
            return C * (k.k1 * got[0] + 2 * one_u / 3 * got[1])
    if not at_beta and flint.ctx.prec >= _agm.CROSSOVER_BITS:
        # quadratic convergence; the Landen route declines (None) where it cannot start, e.g.
        # a ball u that contains 1, and Carlson's form with the exact 1 - u takes over
        ball = _agm.F_ball(k, u)
        if ball is not None:
            return ball
    q0, qb = acb(u), acb(0) if at_beta else acb((u - k.beta) / k.one_beta)
    return C * (k.k1 * acb.elliptic_rf(q0, qb, acb(qa)).real
                + 2 * one_u / 3 * acb.elliptic_rj(q0, qb, acb(qa), _ONE).real)


def complete_rf_rj(y: flint.arb, z: flint.arb, p: flint.arb
                   ) -> tuple[flint.arb, flint.arb] | None:
    r"""The complete Carlson integrals :math:`R_F(0, y, z)` and :math:`R_J(0, y, z, p)` by one
    arithmetic-geometric mean, rigorously; ``None`` unless ``y, z, p > 0`` for certain.

    With :math:`a_0 = \sqrt z`, :math:`g_0 = \sqrt y`, :math:`p_0 = \sqrt p`, :math:`Q_0 = 1`
    and (DLMF 19.8.6-19.8.8, homogeneous form)

    .. math::

        a_{n+1} = \tfrac12(a_n + g_n),\quad g_{n+1} = \sqrt{a_ng_n},\quad
        p_{n+1} = \frac{p_n^2 + a_ng_n}{2p_n},\quad
        \varepsilon_n = \frac{p_n^2 - a_ng_n}{p_n^2 + a_ng_n},\quad
        Q_{n+1} = \tfrac12 Q_n\varepsilon_n,

    :math:`R_F(0,y,z) = \pi/(2M)` and :math:`R_J(0,y,z,p) = 3\pi\sum_n Q_n/(4pM)`,
    :math:`M = \lim a_n = \lim g_n`. Both converge quadratically: about 12 steps at 1000
    digits, where this is 20-30 times faster than Arb's :math:`R_J`. Enclosures:
    :math:`g_n \le M \le a_n` (:math:`n \ge 1`), and since :math:`|\varepsilon_n| < 1`
    (all :math:`p_n, a_ng_n > 0`), :math:`|Q_{n+1}| \le |Q_n|/2`, so the tail of the sum is
    at most the last term.
    """
    if not (y > 0 and z > 0 and p > 0):
        return None
    tol = arb((1, -flint.ctx.prec))
    a, g, pn = z.sqrt(), y.sqrt(), p.sqrt()
    Q, S = arb(1), arb(1)
    for _ in range(4 * flint.ctx.prec.bit_length() + 64):
        ag = a * g
        p2 = pn * pn
        den = p2 + ag
        Q = Q * ((p2 - ag) / den) / 2
        pn = den / (2 * pn)
        S = S + Q
        a, g = (a + g) / 2, ag.sqrt()
        if abs((a - g).mid()) <= tol * a.mid() and abs(Q.mid()) <= tol * abs(S.mid()):
            break
    else:
        return None
    M = a.union(g)
    pi = arb.pi()
    return pi / (2 * M), 3 * pi * (S + arb(0, abs(Q).upper())) / (4 * p * M)


def omega_density_arb(p: Parameters, u: Any) -> flint.arb:
    r"""The density :math:`(1 - bu)/(b\sqrt{P(u)})` of :math:`\omega` at real ``u`` in the
    interval where :math:`P > 0`; :math:`F'(u) = -` this."""
    return density_ball(carlson_constants(p), to_arb(u))


def gap_half_period_arb(p: Parameters) -> flint.arb:
    """The half period :math:`S` over the gap between :math:`\\beta` and 0 (Eq. :eq:`S-carlson`)."""
    k = carlson_constants(p)
    b, alpha, beta = k.b, k.alpha, k.beta
    zero = arb(0)
    r1, r2 = (beta, zero) if regime(p) == "rotating" else (zero, beta)
    D = ((1 - r2) * (r2 - alpha)).sqrt()
    pa, p1 = (r1 - alpha) / (r2 - alpha), (1 - r1) / (1 - r2)
    got = complete_rf_rj(pa, p1, arb(1))
    rf, rj = got if got is not None else (rf_real(zero, pa, p1), rj_real(zero, pa, p1, arb(1)))
    return 2 * (1 - b * r2) / (b * D) * rf + 2 * (r2 - r1) / (3 * D) * rj


def _lower_end(p: Parameters) -> mpmath.mpf:
    return max(mpmath.mpf(0), p.beta)


class DomainInfo:
    """Precision-independent facts about ``p``, computed once at
    :data:`~riemann_tre.core.precision.VALIDATION_DPS` digits: its regime, the lower end
    ``lo = max(0, beta)`` of the real domain of F, and a float just above ``lo``."""

    __slots__ = ("regime", "lo", "lo_float", "beta_exact")

    def __init__(self, p: Parameters) -> None:
        with working_dps(VALIDATION_DPS, guard=0):
            self.regime = p.regime
            self.lo = _lower_end(p)
        # a float strictly above the lower end (0.0 when the lower end is 0; kept away from
        # the subnormal range, where float() loses its relative accuracy)
        self.lo_float = max(float(self.lo) * (1 + 1e-9), 1e-290) if self.lo > 0 else 0.0
        # beta = -c/b as an exact Fraction for the oscillating regime with exact b, c (else
        # None): the exact test u == beta of F, once per parameters, not per call
        fb, fc = exact_fraction(p.b_in), exact_fraction(p.c_in)
        self.beta_exact = (-fc / fb if self.regime == "oscillating" and fb is not None
                           and fc is not None else None)


_INFO: dict[Any, DomainInfo] = {}


def domain_info(p: Parameters) -> DomainInfo:
    """:class:`DomainInfo` of ``p``, cached per exact inputs."""
    got: DomainInfo = _cached(_INFO, p, DomainInfo)
    return got


def regime(p: Parameters) -> str:
    """``p.regime``, cached (the property converts ``c`` at
    :data:`~riemann_tre.core.precision.VALIDATION_DPS` digits at every call)."""
    return domain_info(p).regime


def _clearly_inside(info: DomainInfo, u: Any) -> bool:
    """True when ``u`` is certainly in ``(max(0, beta), 1)`` (a float test with a margin far
    above rounding); False means "decide at 60 digits", never "outside"."""
    if isinstance(u, int) and not isinstance(u, bool):
        return u == 1 or (u == 0 and info.regime == "rotating")
    fu = exact_float(u)
    # float() rounds monotonically: fu > lo_float >= lo(1 + 1e-9) > lo and fu < 1 imply u < 1
    return fu is not None and info.lo_float < fu < 1.0


def _exact_lower_end(p: Parameters, info: DomainInfo) -> Fraction | None:
    """``max(0, beta)`` as a ``Fraction`` when ``b`` and ``c`` are exact, else ``None``."""
    if info.regime != "oscillating":
        return Fraction(0)
    fb, fc = exact_fraction(p.b_in), exact_fraction(p.c_in)
    return None if fb is None or fc is None else -fc / fb


def check_u(p: Parameters, u: Any) -> None:
    """Raise :class:`~riemann_tre.core.errors.DomainError` unless ``max(0, beta) <= u <= 1`` (``u >
    0`` when ``c = 0``)."""
    if isinstance(u, str) and u == BETA:
        if regime(p) == "separatrix":
            raise DomainError("u = beta = 0 is the pole of omega on the separatrix")
        return
    info = domain_info(p)
    if _clearly_inside(info, u):
        return
    fu, lo_exact = exact_fraction(u), _exact_lower_end(p, info)
    if fu is not None and lo_exact is not None:  # decided exactly: u may be beta + 1e-70
        ok = lo_exact <= fu <= 1 and not (info.regime == "separatrix" and fu == 0)
    else:
        with working_dps(VALIDATION_DPS, guard=0):
            uu = to_mpf(u, "u")
            ok = info.lo <= uu <= 1 and not (info.regime == "separatrix" and uu == 0)
    if not ok:
        lo = info.lo
        lo_s = "0" if info.regime != "oscillating" else f"|beta| = {mpmath.nstr(lo, 8)}"
        raise DomainError(
            f"u = {u} is outside the real domain of F: need {lo_s} <= u <= 1"
            + (" and u > 0 on the separatrix c = 0" if info.regime == "separatrix" else "")
        )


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
    >>> from riemann_tre.geometry.params import Parameters
    >>> r = F(Parameters("12.54", "0.06", "-0.001"), "0.3", dps=20)
    >>> print(mpmath.nstr(r.value, 20), r.rigorous)
    2.7075141973906628493 True
    """
    dps = resolve_dps(dps)
    check_u(p, u)
    with working_dps(dps):
        ball = F_arb(p, u)
        if ball_meets_tolerance(ball, dps):
            return ball_result(ball, dps, "carlson-arb")
    # next to beta (or 1) the arguments of R_F, R_J cancel and cost digits: climb
    for extra in (dps + 10, 3 * dps + 40):
        with working_dps(dps + extra):
            ball = F_arb(p, u)
            if ball_meets_tolerance(ball, dps):
                break
    with working_dps(dps):
        return ball_result(ball, dps, "carlson-arb")


def F_landen(p: Parameters, u: Any, *, dps: int | None = None) -> Result:
    r""":math:`F(u) = \int_u^1\omega` (Eq. 5) by the ascending Landen sequence, rigorous.

    The same integral as :func:`F` (which switches to this route above
    :data:`.agm.CROSSOVER_BITS`), for real ``max(0, beta) < u < 1``: :func:`.agm.F_ball` alone,
    for comparisons of the two routes.

    Returns
    -------
    Result
        ``method="landen-arb"``, ``error`` the Arb radius.

    Raises
    ------
    PrecisionError
        When the sequence cannot start (``u`` at 1 or at the lower end: use
        :func:`F`).

    Examples
    --------
    >>> import mpmath
    >>> from riemann_tre.geometry.params import Parameters
    >>> r = F_landen(Parameters("12.54", "0.06", "-0.001"), "0.3", dps=20)
    >>> print(mpmath.nstr(r.value, 20), r.rigorous)
    2.7075141973906628493 True
    """
    dps = resolve_dps(dps)
    check_u(p, u)
    with working_dps(dps):
        ball = _agm.F_ball(carlson_constants(p), to_arb(u))
        if ball is None:
            raise PrecisionError(f"landen: the sequence cannot start at u = {u}")
        return ball_result(ball, dps, "landen-arb")


def gap_half_period(p: Parameters, *, dps: int | None = None) -> Result:
    r"""The half period :math:`S` over the gap between :math:`\beta` and 0, rigorous.

    Also defined at :math:`c = 0`, where it is :math:`\pi/\sqrt{ab}` (the residue limit).
    """
    dps = resolve_dps(dps)
    for extra in (0, dps + 10, 3 * dps + 40):  # c next to -b or 0 cancels: climb
        with working_dps(dps + extra):
            ball = gap_half_period_arb(p)
            if ball_meets_tolerance(ball, dps):
                break
    with working_dps(dps):
        return ball_result(ball, dps, "carlson-arb")


def F_double(a: Any, b: Any, c: Any, u: Any) -> np.ndarray:
    """Vectorised double-precision :math:`F(u)` (Eq. :eq:`F-carlson`) with scipy's Carlson
    functions; arguments broadcast as numpy arrays. No domain checks: NaN outside."""
    import numpy as np
    from scipy.special import elliprf, elliprj

    a, b, c, u = (np.asarray(v, dtype=float) for v in (a, b, c, u))
    alpha, beta = alpha_beta(a, b, c)
    q0, qb, qa = u, (u - beta) / (1 - beta), (u - alpha) / (1 - alpha)
    with np.errstate(invalid="ignore", divide="ignore"):
        C = np.sqrt((1 - u) / ((1 - beta) * (1 - alpha)))
        return C * (2 * (1 - b) / b * elliprf(q0, qb, qa)
                    + 2 * (1 - u) / 3 * elliprj(q0, qb, qa, 1.0))




def delta_phi_double(a: Any, b: Any, c: Any, eps: Any) -> np.ndarray:
    r"""Vectorised double-precision :math:`\Delta\phi(\epsilon) = F(\sin^2\epsilon)` (Eq. 3).

    Arguments broadcast as numpy arrays (as :func:`F_double`). NaN where
    :math:`\epsilon` is outside the domain of :func:`riemann_tre.effects.deltaphi.delta_phi`:
    :math:`\arcsin\sqrt{\max(0,\beta)} \le \epsilon \le \pi/2`, and :math:`\epsilon > 0` on the
    separatrix.

    Examples
    --------
    >>> import numpy as np
    >>> print(np.round(delta_phi_double(12.54, 0.06, 0.001, [0.01, 0.1]), 8))
    [7.57486761 6.11009355]
    """
    import numpy as np

    a, b, c, eps = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a, b, c, eps)))
    u = np.sin(eps) ** 2
    beta = alpha_beta(a, b, c)[1]
    ok = (eps >= 0) & (eps <= np.pi / 2) & (u >= np.maximum(beta, 0)) & ~((c == 0) & (u == 0))
    out = np.full(u.shape, np.nan)
    if ok.any():
        out[ok] = F_double(a[ok], b[ok], c[ok], u[ok])
    return out if out.ndim else out[()]


__all__ = [
    "BETA", "CarlsonConstants", "DomainInfo", "F", "F_arb", "F_ball", "F_double",
    "carlson_constants", "check_u", "complete_rf_rj", "delta_phi_double", "domain_info",
    "rf_real", "rj_real",
    "gap_half_period", "gap_half_period_arb", "omega_density_arb", "params_arb", "regime",
]

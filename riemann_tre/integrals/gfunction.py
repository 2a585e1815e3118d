r"""The function whose root the solvers find, :math:`G(t) = F(u(t)) - y`, with its derivatives.

:math:`u(t) = e^t` (``log``: above :math:`|\beta|`) or :math:`u(t) = t^2` (``sqrt``: below
:math:`|\beta|`, ``c > 0``), Sec. :mod:`riemann_tre.integrals.roots`. :math:`F` needs an
elliptic integral, but :math:`G'` and :math:`G''/G'` are algebraic: with
:math:`Q = (u-\beta)(1-u)(u-\alpha)` (so :math:`P(u) = uQ`, Eq. 4) and
:math:`F'(u) = -(1-bu)/(b\sqrt{P(u)})` (Eq. 5),

.. math::

    \log:\ G' = -\frac{1-bu}{b}\sqrt{u/Q},\quad
    \frac{G''}{G'} = 1 - \frac{bu}{1-bu} - \frac12\Big(1 + \frac{u}{u-\beta}
    - \frac{u}{1-u} + \frac{u}{u-\alpha}\Big);\qquad
    \mathrm{sqrt}:\ G' = -\frac{2(1-bu)}{b\sqrt Q},\quad
    \frac{G''}{G'} = 2v\Big(-\frac{b}{1-bu} - \frac12\Big(\frac1{u-\beta}
    - \frac1{1-u} + \frac1{u-\alpha}\Big)\Big).

:func:`g_slope` and :func:`g_ratio` write these once for every number system (floats, Arb
balls, Arb power series, numpy arrays). :class:`DoubleG` is :math:`G` in double precision for
one parameter set (the start of the certified root finder); :func:`G_vectorised` the same
over numpy arrays (the sweeps of :func:`riemann_tre.effects.tre.twist_defect_double`). Below
:data:`TINY_U` both use the asymptotic form of :math:`F` (:func:`F_asymptotic_vectorised`).

Examples
--------
>>> from riemann_tre.geometry.params import Parameters
>>> G = DoubleG(Parameters("12.54", "0.06", "-0.001"), 2 * math.pi, "log")
>>> g, slope, ratio = G(math.log(0.03))   # G = F(u) - 2 pi in t = ln u, and G'(t)
>>> print(f"{g:.6f} {slope:.6f}")
-0.362761 -1.752538

One Newton step ``t - G/G'`` from there lands near the root, :math:`u_S = \sin^2\epsilon_S`
with :math:`\epsilon_S = 0.15793656` (``riemann-tre twist --a 12.54 --b 0.06 --c -0.001``):

>>> print(f"{math.exp(math.log(0.03) - g / slope):.4f}")
0.0244
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import flint
import mpmath

from riemann_tre.core.precision import working_dps, working_prec
from riemann_tre.geometry.params import Parameters, alpha_beta
from riemann_tre.integrals.carlson import F_ball, carlson_constants
from riemann_tre.integrals.kernel import kernel_integral_of_root

if TYPE_CHECKING:
    import numpy as np

__all__ = ["DoubleG", "F_asymptotic_vectorised", "F_vectorised", "FastPathDeferred",
           "G_vectorised", "TINY_T", "TINY_U", "g_ratio", "g_slope"]

#: Below this ``u`` (``ln u < TINY_T``) scipy's Carlson functions lose digits (products of
#: the arguments underflow) and the double-precision start uses the asymptotic form of F,
#: whose neglected terms are ``O(u + |beta| ln u)``.
TINY_U = 1e-100
TINY_T = math.log(TINY_U)


class FastPathDeferred(Exception):
    """A double-precision shortcut cannot decide; the caller defers to its reference path."""


def g_slope(u: Any, Q: Any, b: Any, log: bool, sqrt: Callable[[Any], Any]) -> Any:
    r""":math:`G'(t)` at :math:`u = u(t)` (module docstring), in the number system of ``u``
    (``sqrt``: that system's square root)."""
    one_bu = 1 - b * u
    if log:
        return -one_bu / b * sqrt(u / Q)
    return -2 * one_bu / (b * sqrt(Q))


def g_ratio(t: Any, u: Any, b: Any, alpha: Any, beta: Any, log: bool) -> Any:
    r""":math:`G''(t)/G'(t)` at :math:`u = u(t)` (module docstring), in any number system."""
    one_bu = 1 - b * u
    if log:
        return 1 - u * b / one_bu - (1 + u / (u - beta) - u / (1 - u) + u / (u - alpha)) / 2
    return 2 * t * (-b / one_bu - (1 / (u - beta) - 1 / (1 - u) + 1 / (u - alpha)) / 2)


class DoubleG:
    r""":math:`G(t) = F(u(t)) - y` in double precision, with :math:`G'` and :math:`G''/G'`.

    :math:`F` comes from scipy's Carlson functions when scipy is already imported (a few
    microseconds) and otherwise from Arb at 53 bits (tens of microseconds, but no 0.3 s
    import of scipy in a command-line call). Below :data:`TINY_U`, where scipy loses
    digits and ``u`` eventually underflows, it is the asymptotic form
    :math:`F = (h_0 + K(u) - \ln u)/\sqrt{ab}` with
    :math:`K(u) = 2\ln\frac{1 + \sqrt{1-\beta}}{1 + \sqrt{1 - \beta/u}}` (the kernel integral
    of :mod:`riemann_tre.hfunction.h`; the neglected terms are :math:`O(u + |\beta|\ln u)`).
    Only the *start* of the iteration depends on which one is used.
    """

    def __init__(self, p: Parameters, y: float, variable: str) -> None:
        self.p, self.y, self.log = p, y, variable == "log"
        self.a, self.b, self.c = p.floats()
        if not all(math.isfinite(v) for v in (self.a, self.b, self.c)) or self.b <= 0:
            raise FastPathDeferred("parameters out of double range")
        self.alpha, self.beta = alpha_beta(self.a, self.b, self.c)
        self.sqrt_ab = math.sqrt(self.a * self.b)
        special = sys.modules.get("scipy.special")
        self._rf = getattr(special, "elliprf", None)
        self._rj = getattr(special, "elliprj", None)
        self._h0: float | None = None
        self._ln_abs_beta: float | None = None
        self.evaluations = 0

    @property
    def ln_abs_beta(self) -> float:
        """:math:`\\ln|\\beta|` from the exact inputs (``-inf`` on the separatrix)."""
        if self._ln_abs_beta is None:
            if self.c != 0:
                self._ln_abs_beta = math.log(abs(self.beta))
            else:
                with working_dps(20, guard=0):
                    beta = self.p.beta
                    self._ln_abs_beta = float(mpmath.log(abs(beta))) if beta else -math.inf
        return self._ln_abs_beta

    def F(self, u: float) -> float:
        """:math:`F(u)` in double precision (Eq. :eq:`F-carlson` of
        :mod:`riemann_tre.integrals.carlson`; the asymptotic form below :data:`TINY_U`)."""
        if u < TINY_U:
            return self._F_asym(u)[0]
        self.evaluations += 1
        if self._rf is not None and self._rj is not None:
            alpha, beta, b = self.alpha, self.beta, self.b
            q0, qb, qa = u, (u - beta) / (1 - beta), (u - alpha) / (1 - alpha)
            C = math.sqrt((1 - u) / ((1 - beta) * (1 - alpha)))
            return C * (2 * (1 - b) / b * float(self._rf(q0, qb, qa))
                        + 2 * (1 - u) / 3 * float(self._rj(q0, qb, qa, 1.0)))
        with working_prec(53):
            ball = F_ball(carlson_constants(self.p), flint.arb(u))
        return float(ball.mid())

    def h0(self) -> float:
        r""":math:`h(0^+) = \lim_{u \to 0} [\sqrt{ab} F_{a,b,0}(u) + \ln u]`, in double."""
        if self._h0 is None:
            u = 1e-30
            sep = DoubleG(Parameters(self.p.a_in, self.p.b_in, 0), 0.0, "log")
            self._h0 = self.sqrt_ab * sep.F(u) + math.log(u)
        return self._h0

    def _F_asym(self, u: float, t: float | None = None) -> tuple[float, float]:
        r"""The asymptotic :math:`F` and :math:`dF/d\ln u` for tiny ``u >= |beta|`` (``t``:
        :math:`\ln u`, for ``u`` below the double range; ``u = 0``: the limit, c > 0)."""
        beta, lb = self.beta, self.ln_abs_beta
        if t is None:
            if u == 0:  # K(u) - ln u -> 2 ln(1 + sqrt(1 - beta)) - ln|beta| (rotating)
                v = (self.h0() + 2 * math.log(1 + math.sqrt(1 - beta)) - lb) / self.sqrt_ab
                return (v if lb > -math.inf else math.inf), 0.0
            t = math.log(u)
        r = 0.0 if lb == -math.inf else math.copysign(math.exp(lb - t), beta)
        if r > 1:
            return math.nan, math.nan
        w = math.sqrt(1 - r)
        K = kernel_integral_of_root(beta, w)
        dK = -r / (w * (1 + w)) if w > 0 else -math.inf
        return (self.h0() + K - t) / self.sqrt_ab, (dK - 1) / self.sqrt_ab

    def __call__(self, t: float) -> tuple[float, float, float]:
        """``(G, G', G''/G')`` at ``t``; NaN outside the domain."""
        b, alpha, beta = self.b, self.alpha, self.beta
        nan = (math.nan, math.nan, math.nan)
        if self.log:
            if t < TINY_T:  # the asymptotic form
                Fa, dFa = self._F_asym(0.0, t)
                return Fa - self.y, dFa, 0.0
            u = math.exp(t)
        else:
            u = t * t
        Q = (u - beta) * (1 - u) * (u - alpha)
        if not (Q > 0 and 0 <= u < 1):
            return nan
        g = self.F(u) - self.y
        return g, g_slope(u, Q, b, self.log, math.sqrt), g_ratio(t, u, b, alpha, beta, self.log)


def F_asymptotic_vectorised(a: np.ndarray, b: np.ndarray, c: np.ndarray, t: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
    r""":math:`F \simeq (h_0 + K(u) - \ln u)/\sqrt{ab}` and its ``t``-derivative at
    :math:`t = \ln u` for :math:`|\beta| \le u < 10^{-100}` (as
    ``DoubleG._F_asym``); ``t = -inf`` gives the limit ``u ->
    0``."""
    import numpy as np

    from riemann_tre.integrals.carlson import F_double

    sab = np.sqrt(a * b)
    h0 = sab * F_double(a, b, 0.0, 1e-30) + np.log(1e-30)
    beta = alpha_beta(a, b, c)[1]
    lb = np.log(np.abs(beta))
    r = np.where(beta == 0, 0.0, np.sign(beta) * np.exp(lb - t))
    w = np.sqrt(1 - r)
    Kt = kernel_integral_of_root(beta, w, sqrt=np.sqrt, log=np.log) - t
    # u -> 0 (c > 0): K - ln u -> 2 ln(1 + sqrt(1 - beta)) - ln|beta|
    Kt = np.where(np.isneginf(t), 2 * np.log(1 + np.sqrt(1 - beta)) - lb, Kt)
    return (h0 + Kt) / sab, (-r / (w * (1 + w)) - 1) / sab


def F_vectorised(a: np.ndarray, b: np.ndarray, c: np.ndarray, u: np.ndarray) -> np.ndarray:
    """:func:`riemann_tre.integrals.carlson.F_double`, with the asymptotic form below ``1e-100``."""
    import numpy as np

    from riemann_tre.integrals.carlson import F_double

    out = F_double(a, b, c, u)
    k = np.flatnonzero(u < TINY_U)
    if k.size:
        out[k] = F_asymptotic_vectorised(a[k], b[k], c[k], np.log(u[k]))[0]
    return out


def G_vectorised(a: np.ndarray, b: np.ndarray, c: np.ndarray, t: np.ndarray, log: bool
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""``(G, G', G''/G')`` of :math:`G(t) = F(u(t)) - 2\pi` over arrays (as
    :class:`DoubleG`, with the asymptotic form below ``u = 1e-100``)."""
    import numpy as np

    from riemann_tre.integrals.carlson import F_double

    alpha, beta = alpha_beta(a, b, c)
    if log:
        asym = t < TINY_T
        u = np.exp(np.where(asym, 0.5, t))
    else:
        u = t * t
    Q = (u - beta) * (1 - u) * (u - alpha)
    g = F_double(a, b, c, u) - 2 * np.pi
    d1, R = g_slope(u, Q, b, log, np.sqrt), g_ratio(t, u, b, alpha, beta, log)
    if log:
        k = np.flatnonzero(asym)
        if k.size:
            Fa, dFa = F_asymptotic_vectorised(a[k], b[k], c[k], t[k])
            g[k], d1[k], R[k] = Fa - 2 * np.pi, dFa, 0.0
    return g, d1, R

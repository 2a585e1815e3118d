r"""Certified solutions of :math:`F(u) = y` on the real interval (used by all three effects).

:math:`F(u) = \int_u^1\omega` is strictly decreasing on :math:`(\max(0,\beta), 1]` (its
derivative is minus the density of :math:`\omega`, positive there), so a solution is unique
whenever it exists. It is found by safeguarded iteration with precision doubling, in the
variable that makes :math:`F` smooth:

* :math:`s = \ln u` above :math:`|\beta|` (where :math:`F \approx -\ln u/\sqrt{ab}`, Eq. 5),
* :math:`v = \sqrt{u}` below :math:`|\beta|` for ``c > 0`` (where :math:`F(v^2)` is holomorphic
  in ``v``, Lemma of Sup. Sec. III).

The answer is then *certified*: Arb proves that a small interval around it contains the
root, so the returned error is a rigorous enclosure radius.

Fast path (:func:`solve_F_fast`)
--------------------------------
Every evaluation of :math:`F` costs a Carlson :math:`R_J` (milliseconds at 1000 digits),
while :math:`G(t) = F(u(t)) - y` has algebraic derivatives :math:`G'`, :math:`G''` (no
elliptic integral). So

1. a double-precision safeguarded Halley iteration gives 13-15 digits (scipy's Carlson
   functions when scipy is loaded, Arb at 53 bits otherwise; the asymptotic
   :math:`F \simeq (h_0 + K(u) - \ln u)/\sqrt{ab}` where ``u`` underflows);
2. Halley steps (cubic: the digits triple) on a ladder of precisions chosen backwards from
   the answer, one :math:`F` per rung;
3. at the working precision one more :math:`F`, a Halley step, and an interval Newton
   certificate whose enclosure is cubic in the distance of the start (quintic, with the
   third and fourth derivatives from Arb power series, when that saves a rung): Taylor's
   theorem :math:`G(t_n) \in G(t_m) + G'(t_m)x + \tfrac12 G''(T)x^2` and
   :math:`N = t_n - G(t_n)/G'(T') \subseteq T'`, which proves that :math:`T'` holds the
   (unique) root and that the root lies in :math:`N`.

For 50 digits this is a single evaluation of :math:`F` (at 60 digits) after the double start,
for 1000 digits four (at about 30, 75, 210 and 1010 digits). Whenever anything is not as
expected (a step leaves the bracket, the certificate fails three times, the inputs do not fit
a double) the fast path defers to the original iteration (``_solve_reference``), which
gives the same result more slowly; a fast answer is never an uncertified one.

Examples
--------
Where does the precession :math:`F(u) = \int_u^1\omega` of the racket (``c = 0.001``) equal 2?
The answer comes with a certified enclosure, and :math:`F` there is 2 within its own error:

>>> import mpmath
>>> from riemann_tre.geometry.params import Parameters
>>> from riemann_tre.integrals.carlson import F
>>> p = Parameters("12.54", "0.06", "0.001")
>>> root = solve_F(p, "2", "0.0166666666666667", "1", "log", dps=20)
>>> print(root.u)
0.47149748605717689424 (+/- 1.7e-21, newton in log, arb-certified)
>>> print(mpmath.nstr(F(p, root.u.value, dps=20).value, 20))
2.0
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import flint
import mpmath

from riemann_tre.core.errors import ConvergenceError, NoSolutionError, PrecisionError
from riemann_tre.core.numbers import arb_to_mpf, pow10_neg, to_arb
from riemann_tre.core.precision import (
    GUARD_DIGITS,
    dps_to_bits,
    resolve_dps,
    working_dps,
    working_prec,
)
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals.carlson import (
    CarlsonConstants,
    F_arb,
    F_ball,
    carlson_constants,
    omega_density_arb,
)
from riemann_tre.integrals.gfunction import DoubleG, FastPathDeferred, g_ratio, g_slope

if TYPE_CHECKING:
    import numpy as np


@dataclass(frozen=True)
class Root:
    """A certified root ``u`` of ``F(u) = y``: ``u`` lies in ``[u - error, u + error]``."""

    u: Result
    variable: str  # "log" or "sqrt"
    iterations: int
    bracket: tuple[Any, Any]


def twist_angle(root: Root, dps: int) -> Result:
    r""":math:`\epsilon = \arcsin\sqrt u` of a certified root :math:`u = \sin^2\epsilon`
    (Eq. 3), with the enclosure radius propagated by
    :math:`d\epsilon/du = 1/(2\sqrt{u(1-u)})` (inflated by :math:`10^{-5}` relative, far above
    the second-order term for the tiny radii of a certified root)."""
    with working_dps(dps):
        u = root.u.value
        eps = mpmath.asin(mpmath.sqrt(u))
        err = root.u.error / (2 * mpmath.sqrt(u * (1 - u))) * (1 + mpmath.mpf(10) ** -5)
        return Result(eps, err, dps, root.u.method, True)


def _F_minus(p: Parameters, y: flint.arb, u: Any) -> flint.arb:
    return F_arb(p, u) - y


def _mid(x: flint.arb) -> mpmath.mpf:
    if not x.is_finite():  # the working precision cannot resolve F here
        raise PrecisionError("the Arb enclosure of F is not finite at this working precision")
    return arb_to_mpf(x)[0]


def solve_F(
    p: Parameters, y: Any, lo: Any, hi: Any, variable: str, *, dps: int | None = None,
    start_dps: int | None = None,
) -> Root:
    r"""Solve :math:`F(u) = y` for ``u`` in ``(lo, hi)``, with :math:`F(lo) > y > F(hi)`.

    Parameters
    ----------
    p : Parameters
    y : number, or a callable returning a flint.arb at the current precision
        The target (``2 pi`` for the TRE: pass ``lambda: 2 * flint.arb.pi()``).
    lo, hi : numbers
        A bracket (``lo`` may be 0 with ``variable="sqrt"``, or a tiny number with "log").
    variable : {"log", "sqrt"}
        Iteration variable, ``s = ln u`` or ``v = sqrt(u)``.
    dps : int, optional
    start_dps : int, optional
        Fewest digits of the reference iteration (default: 20 for its safeguarded start, then
        15, 30, ... as Newton doubles them); a root within :math:`10^{-k}` of 1 needs about
        ``k + 10``.

    Returns
    -------
    Root
        ``u`` with a rigorous enclosure radius (at most ``|u| 10**-dps``; normally exactly
        ``|u| 10**-(dps+2)``) and the certified bracket ``(u - error, u + error)``.

    Raises
    ------
    NoSolutionError
        If the bracket does not contain a sign change.
    """
    dps = resolve_dps(dps)
    if variable not in ("log", "sqrt"):
        raise ValueError("variable must be 'log' or 'sqrt'")
    root = solve_F_fast(p, y, lo, hi, variable, dps)
    if root is not None:
        return root
    return _solve_reference(p, y, lo, hi, variable, dps, start_dps)


# ----------------------------------------------------------------------------------------
# The fast path
# ----------------------------------------------------------------------------------------
_LOG10_2 = math.log10(2.0)
#: Decimal digits the error model of a Halley step gives away (e -> 10 e^3 / ell^2).
_HALLEY_LOSS = 1.0
#: Guard digits of every rung beyond the accuracy it has to deliver.
_RUNG_GUARD = 4.0
#: Double-precision iterations stop after a step below this (relative to the scale): the
#: error is then about its cube, at the rounding level.
_DOUBLE_STOP = 1e-5


def _pick(cond: bool, a: float, b: float) -> float:
    return a if cond else b


def halley_step(t: Any, g: Any, d1: Any, R: Any, lo: Any, hi: Any,
                where: Callable[[Any, Any, Any], Any] = _pick,
                isfinite: Callable[[Any], Any] = math.isfinite) -> Any:
    r"""The safeguarded Halley step of both drivers, for floats (the defaults) or numpy arrays
    (``where=np.where, isfinite=np.isfinite``).

    With :math:`x_N = -G/G'` the Halley iterate is :math:`t + x_N/(1 + \tfrac12 x_N G''/G')`;
    it falls back to the Newton step :math:`t + x_N` where the denominator is below 1/2 or
    :math:`G''/G'` is not finite, and to the midpoint of the bracket ``(lo, hi)`` wherever the
    step would leave it.
    """
    xn = -g / d1
    den = 1 + 0.5 * xn * R
    ok = isfinite(R) & (den > 0.5)
    tn = t + where(ok, xn / where(ok, den, 1.0), xn)
    return where((tn > lo) & (tn < hi), tn, 0.5 * (lo + hi))


def halley_double(G: DoubleG, t_lo: float, t_hi: float, t0: float | None,
                   scale: float) -> tuple[float, float, float]:
    """Safeguarded Halley iteration for the decreasing ``G`` on ``(t_lo, t_hi)`` in double.

    The scalar driver of :func:`halley_step` (no numpy: it starts every certified root of a
    command-line call, which does not import numpy). A bisection replaces every step that
    would leave the bracket, and the bracket shrinks with every sign seen, so the iterate
    never leaves the admissible interval. Returns ``(t, G'(t), |last step|)``.
    """
    if not (math.isfinite(t_lo) and math.isfinite(t_hi) and t_lo < t_hi):
        raise FastPathDeferred("no finite double-precision bracket")
    t = t0 if t0 is not None and t_lo < t0 < t_hi else 0.5 * (t_lo + t_hi)
    for _ in range(200):
        g, d1, R = G(t)
        if not (math.isfinite(g) and math.isfinite(d1) and d1 < 0):
            raise FastPathDeferred("double-precision G is not finite")
        if g > 0:
            t_lo = t
        elif g < 0:
            t_hi = t
        else:
            return t, d1, 0.0
        tn = halley_step(t, g, d1, R, t_lo, t_hi)
        step, t = abs(tn - t), tn
        if step <= _DOUBLE_STOP * scale:
            return t, d1, step
        if t_hi - t_lo <= 1e-15 * max(scale, abs(t)):
            raise FastPathDeferred("double-precision bracket collapsed: no root inside?")
    raise FastPathDeferred("double-precision iteration did not converge")


def halley_vectorised(a: np.ndarray, b: np.ndarray, c: np.ndarray, lo: np.ndarray,
                      hi: np.ndarray, t: np.ndarray, log: bool, scale: np.ndarray) -> np.ndarray:
    r"""Vectorised safeguarded Halley iteration for :math:`G(t) = F(u(t)) - 2\pi` (decreasing)
    on ``(lo, hi)``, one parameter set ``(a, b, c)`` per element: the array driver of
    :func:`halley_step`, bisection wherever a step would leave the (shrinking) bracket, as
    :func:`halley_double`. NaN where it fails.

    ``G`` is :func:`riemann_tre.integrals.gfunction.G_vectorised`; ``scale``: the size of
    ``t`` against which the stopping step ``1e-9 scale`` counts.
    """
    import numpy as np

    from riemann_tre.integrals.gfunction import G_vectorised

    lo, hi, t = lo.copy(), hi.copy(), t.copy()
    active = np.ones(t.shape, dtype=bool)
    for _ in range(200):
        k = np.flatnonzero(active)
        if k.size == 0:
            break
        tk = t[k]
        g, d1, R = G_vectorised(a[k], b[k], c[k], tk, log)
        bad = ~(np.isfinite(g) & np.isfinite(d1) & (d1 < 0))
        lo[k] = np.where(g > 0, tk, lo[k])
        hi[k] = np.where(g < 0, tk, hi[k])
        tn = halley_step(tk, g, d1, R, lo[k], hi[k], np.where, np.isfinite)
        step = np.abs(tn - tk)
        t[k] = np.where(g == 0, tk, tn)
        done = (g == 0) | (step <= 1e-9 * scale[k])
        t[k[bad]] = np.nan
        collapsed = (hi[k] - lo[k]) <= 1e-15 * np.maximum(scale[k], np.abs(tn))
        t[k[collapsed & ~done]] = np.nan  # the bracket shrank to a point: no root inside
        active[k[done | bad | collapsed]] = False
    t[active] = np.nan
    return t


def _dG_ball(k: CarlsonConstants, t: flint.arb, u: flint.arb, log: bool
             ) -> tuple[flint.arb, flint.arb]:
    """``(G'(t), G''(t)/G'(t))`` at the ball ``t`` (``u = u(t)``): algebraic, no integral.

    ``log``: :math:`G' = -\\frac{1-bu}{b}\\sqrt{u/Q}`,
    :math:`G''/G' = 1 - \\frac{bu}{1-bu} - \\frac12(1 + \\frac{u}{u-\\beta} - \\frac{u}{1-u}
    + \\frac{u}{u-\\alpha})`; ``sqrt``: :math:`G' = -\\frac{2(1-bu)}{b\\sqrt Q}`,
    :math:`G''/G' = 2v(-\\frac{b}{1-bu} - \\frac12(\\frac1{u-\\beta} - \\frac1{1-u}
    + \\frac1{u-\\alpha}))`, with :math:`Q = (u-\\beta)(1-u)(u-\\alpha)`.
    """
    b, alpha, beta = k.b, k.alpha, k.beta
    Q = (u - beta) * (1 - u) * (u - alpha)
    return g_slope(u, Q, b, log, _ball_sqrt), g_ratio(t, u, b, alpha, beta, log)


def _ball_sqrt(x: Any) -> Any:
    return x.sqrt()


def _G_ball(k: CarlsonConstants, y: flint.arb, t: flint.arb, log: bool
            ) -> tuple[flint.arb, flint.arb, flint.arb]:
    """``(G(t), G'(t), G''(t)/G'(t))`` as balls at the current precision (one F)."""
    u = t.exp() if log else t * t
    return (F_ball(k, u) - y, *_dG_ball(k, t, u, log))


def _halley_point(tm: flint.arb, g: flint.arb, d1: flint.arb, R: flint.arb) -> flint.arb:
    """The Halley iterate from ``tm`` as an exact point (the midpoint of the ball)."""
    xn = -g / d1
    return (tm + xn / (1 + xn * R / 2)).mid()


def _bits(digits: float) -> int:
    return math.ceil(digits / _LOG10_2) + 8


def _log10_abs(x: flint.arb) -> float:
    """An upper bound of :math:`\\log_{10}|x|` (``-inf`` for an exact zero)."""
    m, e = abs(x).upper().mid().man_exp()
    mi = int(m)
    return -math.inf if mi == 0 else (int(e) + mi.bit_length()) * _LOG10_2


def _pow10_ball(log10: float) -> flint.arb:
    """An exact power of two at least ``10**log10``."""
    return flint.arb((1, math.ceil(log10 / _LOG10_2)))


def solve_F_fast(p: Parameters, y: Any, lo: Any, hi: Any, variable: str, dps: int,
                t_start: float | None = None) -> Root | None:
    """The certified root of :math:`F(u) = y` on ``(lo, hi)`` (module docstring), or
    ``None`` to defer to ``_solve_reference``. ``t_start``: a double-precision guess."""
    log = variable == "log"
    W = dps_to_bits(dps + GUARD_DIGITS)  # the precision of working_dps(dps)
    try:
        with working_prec(W):
            yb = y() if callable(y) else to_arb(y)
            lo_b, hi_b = to_arb(lo), to_arb(hi)
            if log:
                if not lo_b > 0:
                    return None
                t_lo: flint.arb = lo_b.log()
            else:
                t_lo = lo_b.sqrt() if lo_b > 0 else flint.arb(0)
            t_hi = hi_b.log() if log else hi_b.sqrt()
            if not (yb.is_finite() and t_lo.is_finite() and t_hi.is_finite()):
                return None
            yf, t_lo_f, t_hi_f = float(yb.mid()), float(t_lo.mid()), float(t_hi.mid())
        G = DoubleG(p, yf, variable)
        if log:
            t0 = t_start if t_start is not None else 1.386 - G.sqrt_ab * yf  # F ~ (h - s)/sqrt(ab)
            t, d1, last = halley_double(G, t_lo_f, t_hi_f, t0, 1.0)
            # distance to the nearest singularity (u = 1, u = beta) and the need, in t = ln u
            ell = min(1.0, abs(t), abs(t - G.ln_abs_beta))
            log10_need = -(dps + 4.0)
        else:
            t, d1, last = halley_double(G, t_lo_f, t_hi_f, t_start, t_hi_f)
            ell = min(math.sqrt(abs(G.beta)) if G.beta else 1.0, 1 - t)
            log10_need = math.log10(t) - (dps + 4.0) - _LOG10_2
        ell = max(ell, 1e-300)
        # the size against which rounding errors in t count (F carries |y| + 1)
        amp = max(abs(t), (abs(yf) + 1) / abs(d1), 1.0 if log else 0.0, 1e-300)
        log10_e0 = math.log10(max(2e-15 * amp, 10 * last**3 / ell**2, 1e-300))
        evaluations = G.evaluations
        # the ladder, backwards from the need: the certificate multiplies the digits (relative
        # to ell) by three (closed form) or five (with power series), each Halley rung by three
        L = math.log10(ell) - log10_e0
        if L < 3:
            raise FastPathDeferred("the double-precision start is too poor")
        L_need = math.log10(ell) - log10_need + _HALLEY_LOSS
        order = 3 if L >= L_need / 3 else 5
        req = L_need / order
        reqs: list[float] = []
        while req > L and len(reqs) < 40:
            reqs.append(req)
            req = (req + _HALLEY_LOSS) / 3
        extra = math.log10(amp) - math.log10(ell) + _RUNG_GUARD
        with working_prec(W):
            tm = flint.arb(t)
        for rung in reversed(reqs):
            with working_prec(min(W, math.ceil((rung + extra) / _LOG10_2) + 8)):
                g, d1b, R = _G_ball(carlson_constants(p), yb, tm, log)
                evaluations += 1
                tn = _halley_point(tm, g, d1b, R)
                if not (tn.is_finite() and t_lo < tn < t_hi):
                    raise FastPathDeferred("a rung left the bracket")
                tm = tn
            # cubic convergence, up to what the rung's precision can carry
            L = min(3 * L - _HALLEY_LOSS, rung + _RUNG_GUARD - 1)
        return _certify(p, yb, tm, math.log10(ell) - L, ell, t_lo, t_hi, log, variable, dps,
                        W, evaluations, order, log10_need)
    except (FastPathDeferred, ValueError, ZeroDivisionError, OverflowError):
        return None


def _series_dG(k: CarlsonConstants, t0: flint.arb, n: int, log: bool) -> list[flint.arb]:
    """The Taylor coefficients of :math:`G'(t_0 + x)` up to :math:`x^{n-1}` (Arb power
    series of the algebraic :math:`G'`; for a ball ``t0`` each coefficient encloses the
    coefficients at all points of the ball)."""
    X = flint.arb_series([t0, 1], prec=n)
    U = X.exp() if log else X * X
    Q = (U - k.beta) * (1 - U) * (U - k.alpha)
    c = g_slope(U, Q, k.b, log, _ball_sqrt).coeffs()
    return c + [flint.arb(0)] * (n - len(c))


def _certify(p: Parameters, yb: flint.arb, tm: flint.arb, log10_err: float, ell: float,
             t_lo: flint.arb, t_hi: flint.arb, log: bool, variable: str, dps: int, W: int,
             evaluations: int, order: int, log10_need: float) -> Root | None:
    r"""Step 3 of the fast path (at most three attempts, each one step closer).

    With :math:`c_j = G^{(j+1)}(t_m)/j!` and :math:`T = [t_m \pm r]`, Taylor's theorem gives,
    for :math:`t_m + x \in T`,

    * ``order=3``: :math:`G(t_m + x) \in g_0 + c_0x + \tfrac12 G''(T)x^2`, with :math:`G''`
      over :math:`T` in closed form;
    * ``order=5``: :math:`G(t_m + x) \in g_0 + c_0x + \tfrac12 c_1x^2 + \tfrac13 c_2x^3
      + \tfrac14 C_3(T)x^4`, where :math:`C_3(T)` encloses :math:`G^{(4)}/3!` over :math:`T`;
      :math:`c_2` and :math:`C_3` only enter multiplied by :math:`r^3`, :math:`r^4` and are
      Arb power series at the few bits they need.

    :math:`g_0` (the one :math:`F`), :math:`c_0` and :math:`c_1` are computed at the working
    precision. The width of the enclosure of :math:`G(t_n)` at the root :math:`t_n` of the
    model is then :math:`O(r^{order})`, and the interval Newton test on a ball :math:`T'` of
    about that radius proves the root.
    """
    for _ in range(3):
        log10_r = log10_err + 1  # r >= 10 x the estimated distance to the root
        with working_prec(W):
            k = carlson_constants(p)
            r = _pow10_ball(log10_r)
            T = flint.arb(tm, r)
            g0, c0, R = _G_ball(k, yb, tm, log)
            evaluations += 1
            tn = _halley_point(tm, g0, c0, R)
            if order == 3:
                d1T, RT = _dG_ball(k, T, T.exp() if log else T * T, log)
                m1, m2, m3 = d1T * RT / 2, flint.arb(0), flint.arb(0)
        if order != 3:
            # c_j x^(j+1) / c_0 is about ell (r / ell)^(j+1): the digits each needs
            lr = log10_r - math.log10(ell)
            bits_c2 = min(W, max(64, _bits(math.log10(ell) + 3 * lr - log10_need + 4)))
            bits_c3 = min(W, max(64, _bits(math.log10(ell) + 4 * lr - log10_need + 4)))
            with working_prec(bits_c2):
                c2 = _series_dG(carlson_constants(p), tm, 3, log)[2]
            with working_prec(bits_c3):
                C3 = _series_dG(carlson_constants(p), T, 4, log)[3]
        with working_prec(W):
            if order != 3:
                m1, m2, m3 = c0 * R / 2, c2 / 3, C3 / 4
                for _ in range(2):  # Newton on the quartic model from the Halley point
                    x = tn - tm
                    val = g0 + x * (c0 + x * (m1 + x * (m2 + x * m3)))
                    der = c0 + x * (2 * m1 + x * (3 * m2 + x * 4 * m3))
                    tn = (tn - val / der).mid()
            x = tn - tm  # a ball if the subtraction rounded: the model covers all of it
            if abs(x) < r:
                Gn = g0 + x * (c0 + x * (m1 + x * (m2 + x * m3)))
                T1 = flint.arb(tn, 4 * (abs(Gn) / abs(c0)).upper())
                u1 = T1.exp() if log else T1 * T1
                N = tn - Gn / _dG_ball(k, T1, u1, log)[0]
                if (N.is_finite() and N.lower() >= T1.lower() and N.upper() <= T1.upper()
                        and t_lo < N < t_hi):
                    return _root(N, log, variable, dps, evaluations)
            # not certified: retry from tn (its error is about |x|^order / ell^(order-1), or
            # the rounding)
            tm = tn
            log10_err = max(order * _log10_abs(x) - (order - 1) * math.log10(ell) + 1,
                            _log10_abs(g0.rad() / abs(c0)) + 1, -(W + 8) * _LOG10_2)
    return None


def _root(N: flint.arb, log: bool, variable: str, dps: int, evaluations: int) -> Root | None:
    """The :class:`Root` from the certified enclosure ``N`` of the root in the variable.

    The error is ``|u| 10**-(dps+2)`` (as with the reference iteration, whose bracket has
    that half width) unless the enclosure is wider."""
    with working_dps(dps):
        U = N.exp() if log else N * N
        if not U > 0:
            return None
        u, rad = arb_to_mpf(U)
        delta = u * pow10_neg(dps + 2)
        if 2 * rad > delta:
            delta = 2 * rad
            if delta > u * pow10_neg(dps):
                return None
        return Root(Result(u, delta, dps, f"newton in {variable}, arb-certified", True,
                           {"iterations": evaluations}), variable, evaluations,
                    (u - delta, u + delta))


# ----------------------------------------------------------------------------------------
# The reference iteration
# ----------------------------------------------------------------------------------------
def _solve_reference(p: Parameters, y: Any, lo: Any, hi: Any, variable: str, dps: int,
                     start_dps: int | None = None) -> Root:
    r"""The original iteration (bisection-safeguarded Newton from the middle of the bracket at
    20 digits, precision doubling, certification by the sign of F at both ends of a small
    interval). Used when the fast path defers; same results, several times slower.

    The arguments, the result and the errors are those of :func:`solve_F` (``variable`` is
    the Newton variable here).
    """
    to_u: Callable[[Any], Any]
    if variable == "log":
        to_u, from_u = mpmath.exp, mpmath.log

        def du(t: Any, u: Any) -> Any:
            return u
    elif variable == "sqrt":
        to_u, from_u = (lambda t: t * t), mpmath.sqrt

        def du(t: Any, u: Any) -> Any:
            return 2 * t
    else:
        raise ValueError("variable must be 'log' or 'sqrt'")

    def target() -> flint.arb:  # the target at the current precision
        return y() if callable(y) else to_arb(y)

    def G(t: Any) -> Any:
        return _mid(_F_minus(p, target(), to_u(t)))

    def dG(t: Any) -> Any:
        u = to_u(t)
        return -_mid(omega_density_arb(p, u)) * du(t, u)

    iterations = 0
    least = 0 if start_dps is None else start_dps  # a root next to 1 (c next to -b)
    with working_dps(max(20, least)):
        t_lo, t_hi = from_u(mpmath.mpmathify(lo)), from_u(mpmath.mpmathify(hi))
        if G(t_lo) <= 0 or G(t_hi) >= 0:
            raise NoSolutionError("F(u) - y has no sign change on the bracket")
        t = (t_lo + t_hi) / 2
        # Safeguarded Newton at low precision: bisection whenever Newton leaves the bracket.
        for _ in range(400):
            iterations += 1
            g = G(t)
            if g > 0:
                t_lo = t
            else:
                t_hi = t
            d = dG(t)
            step_ok = d != 0 and mpmath.isfinite(d)
            nt = t - g / d if step_ok else None
            if nt is None or not (t_lo < nt < t_hi):
                nt = (t_lo + t_hi) / 2
            if abs(nt - t) <= mpmath.mpf(10) ** -15 * max(1, abs(t)):
                t = nt
                break
            t = nt
        else:
            raise ConvergenceError("safeguarded Newton did not converge at 20 digits")
    # Precision doubling: Newton's quadratic convergence doubles the digits per step.
    digits = 15
    while True:
        digits = min(2 * digits, dps)
        with working_dps(max(digits, least)):
            for _ in range(3):
                iterations += 1
                step = G(t) / dG(t)
                t = t - step
                if abs(step) <= mpmath.mpf(10) ** (-digits - 2) * max(1, abs(t)):
                    break
        if digits == dps:
            break
    # Certification in Arb: F(u_lo) - y > 0 > F(u_hi) - y encloses the root.
    with working_dps(dps) as work:
        u = to_u(t)
        yb = target()
        delta = abs(u) * mpmath.mpf(10) ** (-dps - 2)
        for _ in range(6):
            a_, b_ = u - delta, u + delta
            left, right = _F_minus(p, yb, a_), _F_minus(p, yb, b_)
            if left > 0 and right < 0:
                break
            delta *= 10
        else:
            raise PrecisionError(
                f"could not certify the root of F(u) = y to {dps} digits at {work} working digits"
            )
        if delta > abs(u) * mpmath.mpf(10) ** (-dps):
            raise PrecisionError(f"root enclosure {delta} too wide for {dps} digits")
        return Root(Result(u, delta, dps, f"newton in {variable}, arb-certified", True,
                           {"iterations": iterations}), variable, iterations, (a_, b_))

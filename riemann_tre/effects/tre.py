r"""The tennis racket effect: the symmetric twist defect :math:`\epsilon_S` (Theorem 1,
Proposition 1, Eq. 2-3).

:math:`\epsilon_S` solves :math:`\Delta\phi_{a,b,c}(\epsilon) = F(\sin^2\epsilon) = 2\pi`.
Because :math:`F` is strictly decreasing on :math:`(\max(0, \beta), 1]`, a solution exists iff
:math:`F(\max(0,\beta)) > 2\pi` (always for ``c = 0``, where :math:`F(0^+) = +\infty`) and is
then unique. For ``c > 0`` it may lie above :math:`|\beta|` (the region of Theorem 1, where the
pole governs :math:`F`) or below it (where :math:`F(v^2)` is holomorphic in ``v`` and the
theorem says nothing).

What a text claims about :math:`\epsilon_S` (the bounds of Theorem 1 and Proposition 1 as
printed) is not computed here: plug-ins supply it (:mod:`riemann_tre.effects.annotations`;
``paper_checks.formulas`` evaluates the paper's).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import flint
import mpmath

from riemann_tre.core.errors import NoSolutionError, PrecisionError
from riemann_tre.core.numbers import arb_to_mpf, ball_result, pow10_neg, to_arb
from riemann_tre.core.precision import VALIDATION_DPS, resolve_dps, working_dps, working_prec
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters, alpha_beta
from riemann_tre.integrals.carlson import BETA, F_arb, carlson_constants, regime
from riemann_tre.integrals.constants import _cached
from riemann_tre.integrals.gfunction import DoubleG, FastPathDeferred
from riemann_tre.integrals.kernel import M_arb as _M_arb
from riemann_tre.integrals.roots import Root, solve_F, solve_F_fast, twist_angle

if TYPE_CHECKING:
    import numpy as np

def M(u0: Any = "0.5", *, dps: int | None = None) -> Result:
    r""":math:`M(u_0) = \frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}} + 2\ln 2` (main text, before Th. 1),
    rigorous (Arb, from the exact ``u0``).

    >>> print(M("0.5", dps=15))   # m = 2 sqrt2 ln(1 + sqrt2) + 2 ln 2, printed as 3.879
    3.87919532168081 (+/- 2.7e-15, closed form, arb)
    """
    dps = resolve_dps(dps)
    with working_dps(dps):
        return ball_result(_M_arb(u0), dps, "closed form, arb")


def _two_pi() -> flint.arb:
    return 2 * flint.arb.pi()


@dataclass(frozen=True)
class TwistSolution:
    r"""The symmetric TRE solution: :math:`\epsilon_S`, :math:`u_S = \sin^2\epsilon_S`, the
    region of :math:`u_S` and the evidence of existence and uniqueness."""

    params: Parameters
    epsilon: Result
    u: Result
    region: str  # "above |beta|" (Theorem 1's region) or "below |beta|"
    evidence: dict[str, Any] = field(default_factory=dict)

    def to_json(self, dps: int) -> dict[str, Any]:
        """JSON-ready dict under the decimal contract
        (:func:`~riemann_tre.core.result.enclosing`): ``epsilon`` and ``u`` with the digits
        their errors support (at most ``dps``), each error bounding the distance from the
        printed decimal to the true value, its rounding included."""
        from riemann_tre.core.result import enclosing, json_number

        eps, eps_err = enclosing(self.epsilon.value, self.epsilon.error, dps)
        u, u_err = enclosing(self.u.value, self.u.error, dps)
        return {
            "epsilon": eps,
            "epsilon_error": eps_err,
            "u": u,
            "u_error": u_err,
            "region": self.region,
            "evidence": {k: (json_number(v, 12) if isinstance(v, mpmath.mpf) else v)
                         for k, v in self.evidence.items()},
            "dps": dps,
        }


def twist_defect(p: Parameters, *, dps: int | None = None) -> TwistSolution:
    r"""The symmetric twist defect :math:`\epsilon_S` with :math:`\Delta\phi(\epsilon_S) = 2\pi`.

    Parameters
    ----------
    p : Parameters
    dps : int, optional
        Digits of :math:`\epsilon_S` (relative: the precision follows the size of the answer,
        so :math:`\epsilon_S \approx 10^{-137}` still gets ``dps`` significant digits).

    Raises
    ------
    NoSolutionError
        When :math:`F(\max(0,\beta)) \le 2\pi`: even the largest twist leaves the handle short of
        a full turn.

    Examples
    --------
    >>> from riemann_tre.geometry.params import Parameters, alpha_beta
    >>> s = twist_defect(Parameters("20", "0.5", "-1e-12"), dps=20)
    >>> print(mpmath.nstr(s.epsilon.value, 15))
    5.83217712202431e-5
    """
    dps = resolve_dps(dps)
    root, region, eps_r = _solve_to_dps(p, dps)
    return TwistSolution(p, eps_r, root.u, region,
                         {"F(max(0,beta)) > 2 pi": True, "monotone": "F' = -omega < 0 on the "
                          "interval, so the solution is unique", "iterations": root.iterations})


#: Most digits :func:`twist_defect` adds to the working precision of the root finder before
#: it refuses (``_solve_to_dps``). Next to ``c = -b`` the root :math:`u_S` lies between
#: :math:`\beta` and 1 with :math:`1 - u_S \approx 10^{-k}`: the certified enclosure of
#: :math:`u_S` must be narrower than :math:`1 - u_S`, and :math:`\epsilon_S` near
#: :math:`\pi/2` amplifies its radius by :math:`1/(2\sqrt{1 - u_S})`, so about ``k + 2``
#: extra digits are needed.
TWIST_MAX_EXTRA_DIGITS = 200


def _solve_to_dps(p: Parameters, dps: int) -> tuple[Root, str, Result]:
    r"""The certified root :math:`u_S`, its region and :math:`\epsilon_S` with a relative
    error of at most :math:`10^{-\mathrm{dps}}`.

    The root finder runs at ``dps`` digits; when it cannot certify the root there
    (:class:`PrecisionError`: an enclosure of :math:`F` that is not finite, or a bracket
    wider than :math:`1 - u_S`) or the error of :math:`\epsilon_S` misses the tolerance,
    it runs again with more digits: as many as the error is short of, at least 20 and at least
    twice the previous addition, up to :data:`TWIST_MAX_EXTRA_DIGITS`; then the last
    :class:`PrecisionError` is raised, with the limit in its message.
    """
    extra = 0
    while True:
        work = dps + extra
        short = 0
        try:
            fast = _twist_fast(p, work)
            root, region = fast if fast is not None else _twist_reference(p, work, extra)
            eps_r = twist_angle(root, work)
        except PrecisionError as exc:
            last: PrecisionError | None = exc
        else:
            last = None
            if extra == 0 and _clearly_within(eps_r.error, eps_r.value, dps):
                return root, region, eps_r
            with working_dps(dps):
                tol = pow10_neg(dps) * abs(eps_r.value)
                if eps_r.error <= tol:
                    if extra == 0:
                        return root, region, eps_r
                    info = {"working_dps": work}
                    u = replace(root.u, dps=dps, extra={**root.u.extra, **info})
                    return (replace(root, u=u), region,
                            replace(eps_r, dps=dps, extra={**eps_r.extra, **info}))
                short = int(mpmath.ceil(mpmath.log10(eps_r.error / tol))) + 2
        if extra >= TWIST_MAX_EXTRA_DIGITS:
            why = str(last) if last is not None else (
                f"the error {mpmath.nstr(eps_r.error, 3)} of eps_S misses 10^-{dps} relative")
            raise PrecisionError(
                f"twist: no certified eps_S to {dps} digits with up to "
                f"{TWIST_MAX_EXTRA_DIGITS} extra working digits (c next to -b puts u_S next "
                f"to 1): {why}")
        extra = min(TWIST_MAX_EXTRA_DIGITS, max(extra + short, 2 * extra, 20))


def _clearly_within(error: Any, value: Any, dps: int) -> bool:
    r"""Whether ``error <= 10^-dps |value|`` holds with a factor 4 to spare, from the binary
    exponents of the two mpf numbers alone (the certified root's error is about
    :math:`10^{-(\mathrm{dps}+2)}` relative); ``False`` means "compare at mpmath's precision"."""
    _, em, ee, ebc = error._mpf_
    if not em:
        return True
    _, vm, ve, vbc = value._mpf_
    if not vm:
        return False
    # error < 2^(ee + ebc), |value| >= 2^(ve + vbc - 1), 10^-dps >= 2^(floor(-3.3219281 dps) - 1)
    return ee + ebc + 2 <= ve + vbc - 1 + math.floor(-3.3219281 * dps) - 1


def _twist_reference(p: Parameters, dps: int, extra: int = 0) -> tuple[Root, str]:
    """The original solution: existence and region decided in Arb at 20 digits (``20 +
    extra`` in the climb of ``_solve_to_dps``), then
    :func:`riemann_tre.integrals.roots.solve_F`. Raises :class:`NoSolutionError`."""
    start = 20 + extra
    least = start if extra else None  # the reference iteration's own default without a climb
    with working_dps(start):
        beta = p.beta
        absb = abs(beta)
        Fmax_ball = (F_arb(p, 0 if p.regime == "rotating" else BETA)
                     if p.regime != "separatrix" else None)
        two_pi = _two_pi()
        if Fmax_ball is not None and not Fmax_ball > two_pi:
            fm = arb_to_mpf(Fmax_ball)[0]
            raise NoSolutionError(
                f"no symmetric twist: Delta phi is at most F(max(0, beta)) = {mpmath.nstr(fm, 8)}"
                f" <= 2 pi for a = {p.a_in}, b = {p.b_in}, c = {p.c_in}"
            )
        above = True
        if p.regime == "rotating":  # F(|beta|) > 2 pi; for |beta| >= 1 all of (0, 1) is below
            above = absb < 1 and _above_abs_beta(p)
        if above:
            lo = absb * (1 + mpmath.mpf(10) ** -15) if p.regime != "separatrix" else None
            if p.regime == "rotating":
                # F(|beta|) > 2 pi is proven and F is defined below |beta| (c > 0): start the
                # bracket just below it, u_S may lie within 1e-15 of |beta| (Issue 11)
                lo = absb * (1 - mpmath.mpf(10) ** -15)
            elif p.regime == "oscillating":
                lo = _above_beta(p, two_pi, extra)
            if lo is None or lo == 0:
                lo = mpmath.exp(-4 * mpmath.pi * p.sqrt_ab - 50)
                while not F_arb(p, lo) > two_pi:
                    lo = lo**2
            root = solve_F(p, _two_pi, lo, 1, "log", dps=dps, start_dps=least)
            region = "above |beta|"
        else:
            root = solve_F(p, _two_pi, 0, min(absb, mpmath.mpf(1)), "sqrt", dps=dps,
                           start_dps=least)
            region = "below |beta|"
    return root, region


def _above_beta(p: Parameters, two_pi: flint.arb, extra: int = 0) -> mpmath.mpf:
    r"""A lower end of the bracket for ``c < 0``: :math:`\beta + (1 - \beta)10^{-k}` at 60
    digits (``60 + extra`` in the climb of ``_solve_to_dps``; so that it stays inside
    :math:`(\beta, 1)` when :math:`\beta` is next to 1), with ``k = 15, 30, 45`` until
    :math:`F > 2\pi` there for certain."""
    for k in (15, 30, 45):
        with working_dps(VALIDATION_DPS + extra):
            beta = p.beta
            lo = beta + min(beta, 1 - beta) * mpmath.mpf(10) ** -k
            if not lo < 1:
                break
            if F_arb(p, lo) > two_pi:
                return lo
    raise PrecisionError(
        f"twist: u_S lies within 1e-45 of beta = {mpmath.nstr(p.beta, 8)} or beta is too close "
        "to 1 to bracket the root; try other parameters"
    )


def _above_abs_beta(p: Parameters) -> bool:
    r"""Whether :math:`F(|\beta|) > 2\pi` for ``c > 0`` (then :math:`u_S > |\beta|`), decided
    in Arb at 20 digits and, when the ball contains :math:`2\pi`, at higher precisions (the
    root then lies next to :math:`|\beta|`); at the end a tie counts as "below"."""
    for dps in (20, 60, 200):
        with working_dps(dps):
            fb = F_arb(p, to_arb(p.c_in) / to_arb(p.b_in)) - _two_pi()
            if fb > 0:
                return True
            if fb < 0:
                return False
    return False


def _bracket_end(p: Parameters, above: bool) -> flint.arb:
    r"""The end of the fast path's bracket at :math:`|\beta|` (just above it when the root
    lies above), or :math:`e^{-4\pi\sqrt{ab} - 50}` on the separatrix, a ball at 64 bits."""
    with working_prec(64):
        k = carlson_constants(p)
        if regime(p) == "separatrix":
            return (-4 * flint.arb.pi() * (k.a * k.b).sqrt() - 50).exp()
        lo = abs(k.beta)
        return lo * (1 + flint.arb(2) ** -50) if above else lo  # as the reference


#: :func:`_bracket_end` per exact parameters and region (Arb balls are immutable).
_BRACKET_ENDS: dict[Any, flint.arb] = {}


def _twist_fast(p: Parameters, dps: int) -> tuple[Root, str] | None:
    r"""The region from double precision and a certified root (:func:`roots.solve_F_fast`).

    ``None`` whenever the double-precision decision is not clear-cut or the fast root finder
    defers; then :func:`_twist_reference` decides (and raises when there is no solution). A
    certified root in the bracket proves existence and region by itself: :math:`F`
    decreases, so :math:`F(u_S) = 2\pi` with :math:`u_S > |\beta|` means
    :math:`F(|\beta|) > 2\pi`, and :math:`u_S > \max(0, \beta)` means
    :math:`F(\max(0, \beta)) > 2\pi`.
    """
    reg = regime(p)
    above = True
    if reg == "rotating":  # the region needs F(|beta|) in double; else the root finder's own
        try:               # DoubleG (which defers as this one would) is the only one built
            G = DoubleG(p, 2 * math.pi, "log")
            if abs(G.beta) >= 1:
                above = False  # c >= b: the whole interval (0, 1) lies below |beta|
            else:
                Fb = G.F(abs(G.beta))
                if not (math.isfinite(Fb) and abs(Fb - 2 * math.pi) > 1e-6):
                    return None
                above = Fb > 2 * math.pi
        except (FastPathDeferred, ValueError, ZeroDivisionError, OverflowError):
            return None
    lo = _cached(_BRACKET_ENDS, p, lambda q: _bracket_end(q, above), above)
    if above:
        root = solve_F_fast(p, _two_pi, lo, 1, "log", dps)
        return None if root is None else (root, "above |beta|")
    hi = lo if lo < 1 else flint.arb(1)
    root = solve_F_fast(p, _two_pi, 0, hi, "sqrt", dps)
    return None if root is None else (root, "below |beta|")


# ----------------------------------------------------------------------------------------
# Vectorised double precision (plots and sweeps)
# ----------------------------------------------------------------------------------------
def twist_defect_double(a: Any, b: Any, c: Any) -> np.ndarray:
    r"""Vectorised double-precision :math:`\epsilon_S` (:math:`\Delta\phi(\epsilon_S) = 2\pi`).

    Arguments broadcast as numpy arrays. The same regions as :func:`twist_defect`: above
    :math:`|\beta|` a safeguarded Halley iteration in :math:`\ln u` on
    :func:`riemann_tre.integrals.carlson.F_double` (its asymptotic form where ``u`` underflows, so
    :math:`\epsilon_S \approx 10^{-300}` is still found), below :math:`|\beta|` in
    :math:`\sqrt u`. NaN where there is no solution (:math:`F(\max(0,\beta)) \le 2\pi`) or
    the parameters are not admissible. Agrees with :func:`twist_defect` to about
    :math:`10^{-15}\sqrt{ab}` relative (``tests/test_fast_paths.py``).

    Examples
    --------
    >>> print(f"{float(twist_defect_double(20, 0.5, -1e-12)):.12e}")
    5.832177122024e-05
    >>> twist_defect_double([12.54, 1.0, 1.0], [0.06, 0.06, 0.5], [-1e-3, 0.05, 0.4])
    array([0.15793656, 0.55701666,        nan])
    """
    import numpy as np

    from riemann_tre.integrals.gfunction import F_vectorised
    from riemann_tre.integrals.roots import halley_vectorised

    a, b, c = (np.array(v, dtype=float) for v in np.broadcast_arrays(a, b, c))
    shape = a.shape
    a, b, c = a.ravel(), b.ravel(), c.ravel()
    out = np.full(a.shape, np.nan)
    with np.errstate(all="ignore"):
        ok = (a > 0) & (b > 0) & (b < 1) & (c > -b) & (c < a)
        beta = alpha_beta(a, b, c)[1]
        absb = np.abs(beta)
        two_pi = 2 * np.pi
        osc, rot, sep = ok & (c < 0), ok & (c > 0), ok & (c == 0)
        F_lo = F_vectorised(a, b, c, np.where(osc, beta, 0.0))
        F_absb = F_vectorised(a, b, c, absb)
        exists = sep | ((osc | rot) & (F_lo > two_pi))
        below = exists & rot & ~(F_absb > two_pi)
        above = exists & ~below
        sab = np.sqrt(a * b)
        k = np.flatnonzero(above)
        if k.size:
            lo = np.where(sep[k], -4 * np.pi * sab[k] - 50, np.log(absb[k]) + 1e-15)
            hi = np.zeros(k.size)
            t0 = np.clip(1.386 - two_pi * sab[k], lo, hi)
            t0 = np.where((t0 > lo) & (t0 < hi), t0, 0.5 * (lo + hi))
            t = halley_vectorised(a[k], b[k], c[k], lo, hi, t0, True, np.ones(k.size))
            out[k] = np.arcsin(np.exp(t / 2))
        k = np.flatnonzero(below)
        if k.size:
            hi = np.sqrt(absb[k])
            lo = np.zeros(k.size)
            v = halley_vectorised(a[k], b[k], c[k], lo, hi, 0.5 * hi, False, hi)
            out[k] = np.arcsin(v)
    out = out.reshape(shape)
    return out if out.ndim else out[()]


__all__ = ["M", "TwistSolution", "twist_defect", "twist_defect_double"]

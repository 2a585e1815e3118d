r"""Certified solutions of :math:`F(u) = y` on the real interval (used by all three effects).

:math:`F(u) = \int_u^1\omega` is strictly decreasing on :math:`(\max(0,\beta), 1]` (its
derivative is minus the density of :math:`\omega`, positive there), so a solution is unique
whenever it exists. It is found by safeguarded Newton iteration with precision doubling, in the
variable that makes :math:`F` smooth:

* :math:`s = \ln u` above :math:`|\beta|` (where :math:`F \approx -\ln u/\sqrt{ab}`, Eq. 5),
* :math:`v = \sqrt{u}` below :math:`|\beta|` for ``c > 0`` (where :math:`F(v^2)` is holomorphic
  in ``v``, Lemma of Sup. Sec. III).

The answer is then *certified*: Arb evaluates :math:`F` at both ends of a small interval around
it and checks the sign change, so the returned error is a rigorous enclosure radius.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import flint
import mpmath

from ._precision import resolve_dps, working_dps
from .elliptic import F_arb, arb_to_mpf, omega_density_arb, to_arb
from .errors import ConvergenceError, NoSolutionError, PrecisionError
from .params import Parameters
from .result import Result


@dataclass(frozen=True)
class Root:
    """A certified root ``u`` of ``F(u) = y``: ``u`` lies in ``[u - error, u + error]``."""

    u: Result
    variable: str  # "log" or "sqrt"
    iterations: int
    bracket: tuple[Any, Any]


def _F_minus(p: Parameters, y: flint.arb, u: Any) -> flint.arb:
    return F_arb(p, u) - y


def _mid(x: flint.arb) -> mpmath.mpf:
    return arb_to_mpf(x)[0]


def solve_F(
    p: Parameters, y: Any, lo: Any, hi: Any, variable: str, *, dps: int | None = None
) -> Root:
    r"""Solve :math:`F(u) = y` for ``u`` in ``(lo, hi)``, with :math:`F(lo) > y > F(hi)`.

    Parameters
    ----------
    y : number, or a callable returning a flint.arb at the current precision
        The target (``2 pi`` for the TRE: pass ``lambda: 2 * flint.arb.pi()``).
    lo, hi : numbers
        A bracket (``lo`` may be 0 with ``variable="sqrt"``, or a tiny number with "log").
    variable : {"log", "sqrt"}
        Newton variable, ``s = ln u`` or ``v = sqrt(u)``.

    Raises
    ------
    NoSolutionError
        If the bracket does not contain a sign change.
    """
    dps = resolve_dps(dps)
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
    with working_dps(20):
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
        with working_dps(digits):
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

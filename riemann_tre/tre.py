r"""The tennis racket effect: the symmetric twist defect :math:`\epsilon_S` (Theorem 1,
Proposition 1, Eq. 2-3).

:math:`\epsilon_S` solves :math:`\Delta\phi_{a,b,c}(\epsilon) = F(\sin^2\epsilon) = 2\pi`.
Because :math:`F` is strictly decreasing on :math:`(\max(0, \beta), 1]`, a solution exists iff
:math:`F(\max(0,\beta)) > 2\pi` (always for ``c = 0``, where :math:`F(0^+) = +\infty`) and is
then unique. For ``c > 0`` it may lie above :math:`|\beta|` (the region of Theorem 1, where the
pole governs :math:`F`) or below it (where :math:`F(v^2)` is holomorphic in ``v`` and the
theorem says nothing).

The bounds of the paper, *exactly as printed*, are reported next to the solution:

* Theorem 1: :math:`\arcsin\sqrt{|c/b|} < \epsilon_S < \arcsin\exp(-\pi\sqrt{ab} - m/2)`,
  under :math:`|c| < b\exp(-2\pi\sqrt{ab} - m)`, :math:`m = M(1/2)`;
* Proposition 1: :math:`|c/b| < u_S < \exp(-2\pi\sqrt{ab} + M(u_0))`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import flint
import mpmath

from ._precision import resolve_dps, working_dps
from .elliptic import BETA, F, F_arb, arb_to_mpf, to_arb
from .errors import NoSolutionError
from .params import Parameters
from .result import Result
from .roots import solve_F


def M(u0: Any = "0.5") -> mpmath.mpf:
    r""":math:`M(u_0) = \frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}} + 2\ln 2` (main text, before Th. 1)."""
    u0 = mpmath.mpmathify(u0)
    return 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(1 - u0) + 2 * mpmath.log(2)


def _two_pi() -> flint.arb:
    return 2 * flint.arb.pi()


@dataclass(frozen=True)
class TwistSolution:
    """The symmetric TRE solution and the paper's bounds evaluated at it."""

    params: Parameters
    epsilon: Result
    u: Result
    region: str  # "above |beta|" (Theorem 1's region) or "below |beta|"
    bounds: dict[str, dict[str, Any]] = field(default_factory=dict)
    evidence: dict[str, Any] = field(default_factory=dict)

    def to_json(self, dps: int) -> dict[str, Any]:
        from .result import json_number

        return {
            "epsilon": json_number(self.epsilon.value, dps),
            "epsilon_error": mpmath.nstr(self.epsilon.error, 3),
            "u": json_number(self.u.value, dps),
            "u_error": mpmath.nstr(self.u.error, 3),
            "region": self.region,
            "bounds": {k: {kk: (json_number(vv, 12) if isinstance(vv, mpmath.mpf) else vv)
                           for kk, vv in v.items()} for k, v in self.bounds.items()},
            "evidence": {k: (json_number(v, 12) if isinstance(v, mpmath.mpf) else v)
                         for k, v in self.evidence.items()},
            "dps": dps,
        }


def twist_defect(p: Parameters, *, dps: int | None = None, u0: Any = "0.5") -> TwistSolution:
    r"""The symmetric twist defect :math:`\epsilon_S` with :math:`\Delta\phi(\epsilon_S) = 2\pi`.

    Parameters
    ----------
    p : Parameters
    dps : int, optional
        Digits of :math:`\epsilon_S` (relative: the precision follows the size of the answer,
        so :math:`\epsilon_S \approx 10^{-137}` still gets ``dps`` significant digits).
    u0 : number
        The :math:`u_0` of Proposition 1 (default 1/2, as in Theorem 1).

    Raises
    ------
    NoSolutionError
        When :math:`F(\max(0,\beta)) \le 2\pi`: even the largest twist leaves the handle short of
        a full turn.

    Examples
    --------
    >>> from riemann_tre.params import Parameters
    >>> s = twist_defect(Parameters("20", "0.5", "-1e-12"), dps=20)
    >>> print(mpmath.nstr(s.epsilon.value, 15))
    5.83217712202431e-5
    """
    dps = resolve_dps(dps)
    with working_dps(20):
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
        if p.regime == "rotating":
            above = F_arb(p, to_arb(p.c_in) / to_arb(p.b_in)) > two_pi  # F(|beta|) > 2 pi
        if above:
            lo = absb * (1 + mpmath.mpf(10) ** -15) if p.regime != "separatrix" else None
            if lo is None or lo == 0:
                lo = mpmath.exp(-4 * mpmath.pi * p.sqrt_ab - 50)
                while not F_arb(p, lo) > two_pi:
                    lo = lo**2
            root = solve_F(p, _two_pi, lo, 1, "log", dps=dps)
            region = "above |beta|"
        else:
            root = solve_F(p, _two_pi, 0, absb, "sqrt", dps=dps)
            region = "below |beta|"
    with working_dps(dps):
        u = root.u.value
        eps = mpmath.asin(mpmath.sqrt(u))
        # d eps / d u = 1 / (2 sqrt(u (1 - u))): propagate the enclosure radius
        eps_err = root.u.error / (2 * mpmath.sqrt(u * (1 - u))) * (1 + mpmath.mpf(10) ** -5)
        eps_r = Result(eps, eps_err, dps, root.u.method, True)
        bounds = paper_bounds(p, u, eps, u0)
    return TwistSolution(p, eps_r, root.u, region, bounds,
                         {"F(max(0,beta)) > 2 pi": True, "monotone": "F' = -omega < 0 on the "
                          "interval, so the solution is unique", "iterations": root.iterations})


def paper_bounds(p: Parameters, u: Any, eps: Any, u0: Any = "0.5") -> dict[str, dict[str, Any]]:
    """Each bound of Theorem 1 and Proposition 1, as printed, evaluated at a solution."""
    sab = p.sqrt_ab
    absc_b = abs(p.c) / p.b
    m_half = M("0.5")
    Mu0 = M(u0)
    th1_upper = mpmath.asin(mpmath.exp(-mpmath.pi * sab - m_half / 2))
    th1_lower = mpmath.asin(mpmath.sqrt(absc_b))
    hyp = abs(p.c) < p.b * mpmath.exp(-2 * mpmath.pi * sab - m_half)
    prop_hyp = abs(p.c) < p.b * mpmath.exp(-2 * mpmath.pi * sab - Mu0)
    prop_upper = mpmath.exp(-2 * mpmath.pi * sab + Mu0)
    return {
        "theorem1_hypothesis": {"statement": "|c| < b exp(-2 pi sqrt(ab) - m)", "holds": hyp,
                                "value": abs(p.c), "bound": p.b * mpmath.exp(-2 * mpmath.pi * sab
                                                                              - m_half)},
        "theorem1_lower": {"statement": "arcsin sqrt|c/b| < eps_S", "holds": th1_lower < eps,
                           "value": eps, "bound": th1_lower},
        "theorem1_upper": {"statement": "eps_S < arcsin exp(-pi sqrt(ab) - m/2)",
                           "holds": eps < th1_upper, "value": eps, "bound": th1_upper},
        "proposition1_hypothesis": {"statement": "|c| < b exp(-2 pi sqrt(ab) - M(u0))",
                                    "holds": prop_hyp, "value": abs(p.c),
                                    "bound": p.b * mpmath.exp(-2 * mpmath.pi * sab - Mu0)},
        "proposition1_lower": {"statement": "|c/b| < u_S", "holds": absc_b < u,
                               "value": u, "bound": absc_b},
        "proposition1_upper": {"statement": "u_S < exp(-2 pi sqrt(ab) + M(u0))",
                               "holds": u < prop_upper, "value": u, "bound": prop_upper},
        "proposition1_interval": {"statement": "u_S in (|c/b|, u0)", "holds":
                                  absc_b < u < mpmath.mpmathify(u0), "value": u,
                                  "bound": mpmath.mpmathify(u0)},
    }


def delta_phi_at(p: Parameters, eps: Any, *, dps: int | None = None) -> Result:
    """:math:`\\Delta\\phi(\\epsilon) = F(\\sin^2\\epsilon)` (re-exported for convenience)."""
    from .deltaphi import delta_phi

    return delta_phi(p, eps, dps=dps)


__all__ = ["M", "TwistSolution", "twist_defect", "paper_bounds", "delta_phi_at", "F"]

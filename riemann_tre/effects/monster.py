r"""The Monster flip (Eq. 7, Sup. Sec. V): the twist :math:`\epsilon` of a skateboard turned
once about its transverse axis.

.. math::

    \tilde F(u) = \int_{x_i}^{u}\omega = F(x_i) - F(u), \qquad
    x_i = \cos^2\psi_i = \begin{cases} 0 & c > 0 \text{ (rotating)}\\ |\beta| & c < 0
    \text{ (oscillating)}\end{cases}

and :math:`\epsilon` solves :math:`\tilde F(\sin^2\epsilon) = 2\pi`. :math:`\tilde F` increases,
so the solution is unique when :math:`F(x_i) > 2\pi`. Two regions (``c > 0``): below and
above :math:`|\beta|` (the paper's approximation of :math:`\epsilon` in each is in
``paper_checks.formulas``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import flint
import mpmath

from riemann_tre.core.errors import DomainError, NoSolutionError
from riemann_tre.core.numbers import arb_to_mpf, to_arb
from riemann_tre.core.precision import (
    GUARD_DIGITS,
    dps_to_bits,
    resolve_dps,
    working_dps,
    working_prec,
)
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals.carlson import BETA, F_arb, carlson_constants, regime
from riemann_tre.integrals.gfunction import DoubleG, FastPathDeferred
from riemann_tre.integrals.roots import Root, solve_F, solve_F_fast, twist_angle


@dataclass(frozen=True)
class MonsterSolution:
    r"""The twist :math:`\epsilon` of the Monster flip, :math:`u = \sin^2\epsilon` and its
    region, ``"u < |beta|"`` or ``"u > |beta|"`` (approximations of :math:`\epsilon` come from
    plug-ins, :mod:`riemann_tre.effects.annotations`)."""

    params: Parameters
    epsilon: Result
    u: Result
    region: str  # "u < |beta|" or "u > |beta|"


def _start(p: Parameters) -> Any:
    return 0 if regime(p) == "rotating" else BETA


def _monster_reference(p: Parameters, dps: int) -> tuple[Root, str]:
    """The original solution: existence and region decided in Arb at 20 digits, then
    :func:`riemann_tre.integrals.roots.solve_F`. Raises :class:`NoSolutionError`."""
    with working_dps(20):
        Fi = F_arb(p, _start(p))
        if not Fi > 2 * flint.arb.pi():
            raise NoSolutionError(
                f"no Monster flip: the largest precession F(x_i) = "
                f"{mpmath.nstr(arb_to_mpf(Fi)[0], 8)} <= 2 pi for a = {p.a_in}, b = {p.b_in}, "
                f"c = {p.c_in}"
            )
        absb = abs(p.beta)

        def target() -> flint.arb:
            return F_arb(p, _start(p)) - 2 * flint.arb.pi()

        # for |beta| >= 1 (c >= b) the whole interval (0, 1) lies below |beta|
        below = p.regime == "rotating" and (
            absb >= 1 or F_arb(p, to_arb(p.c_in) / to_arb(p.b_in)) < target())
    if below:
        root = solve_F(p, target, 0, min(absb, mpmath.mpf(1)), "sqrt", dps=dps)
        region = "u < |beta|"
    else:
        with working_dps(20):
            lo = absb * (1 + mpmath.mpf(10) ** -15)
        root = solve_F(p, target, lo, 1, "log", dps=dps)
        region = "u > |beta|"
    return root, region


def _monster_fast(p: Parameters, dps: int) -> tuple[Root, str] | None:
    r"""The target :math:`F(x_i) - 2\pi` once at the working precision, the region from
    double precision, and a certified root (:func:`roots.solve_F_fast`); ``None`` defers to
    :func:`_monster_reference`. A certified root proves existence and region (as in
    :func:`riemann_tre.effects.tre._twist_fast`)."""
    with working_prec(dps_to_bits(dps + GUARD_DIGITS)):
        yb = F_arb(p, _start(p)) - 2 * flint.arb.pi()
        if not (yb.is_finite() and yb > 0):
            return None
        yf = float(yb.mid())
    try:
        G = DoubleG(p, yf, "sqrt")
        below, v0 = False, None
        if regime(p) == "rotating" and abs(G.beta) >= 1:
            below = True  # c >= b: the whole interval (0, 1) lies below |beta|
            v0 = min(math.pi * math.sqrt(G.a * G.c), 0.9)
        elif regime(p) == "rotating":
            Fb = G.F(abs(G.beta))
            if not (math.isfinite(Fb) and abs(Fb - yf) > 1e-6):
                return None
            below = Fb < yf
            # the small-ac asymptote eps ~ pi sqrt(ac) of this region as the start
            v0 = min(math.pi * math.sqrt(G.a * G.c), 0.9 * math.sqrt(abs(G.beta)))
    except (FastPathDeferred, ValueError, ZeroDivisionError, OverflowError):
        return None
    with working_prec(64):
        absb = abs(carlson_constants(p).beta)
        lo = absb * (1 + flint.arb(2) ** -50)
    if below:
        hi = absb if absb < 1 else flint.arb(1)
        root = solve_F_fast(p, yb, 0, hi, "sqrt", dps, v0)
        return None if root is None else (root, "u < |beta|")
    root = solve_F_fast(p, yb, lo, 1, "log", dps)
    return None if root is None else (root, "u > |beta|")


def monster_flip(p: Parameters, *, dps: int | None = None) -> MonsterSolution:
    r"""Solve :math:`\tilde F(\sin^2\epsilon) = 2\pi` (Eq. 7).

    Raises
    ------
    DomainError
        On the separatrix (:math:`\tilde F` diverges at :math:`x_i = 0`).
    NoSolutionError
        When :math:`F(x_i) \le 2\pi`.
    """
    if regime(p) == "separatrix":
        raise DomainError("the Monster flip integral diverges on the separatrix c = 0")
    dps = resolve_dps(dps)
    fast = _monster_fast(p, dps)
    root, region = fast if fast is not None else _monster_reference(p, dps)
    return MonsterSolution(p, twist_angle(root, dps), root.u, region)

"""Sub-commands on the cycles and loops of the Riemann surface: ``period``, ``residue`` and
``monodromy`` (registered in :data:`riemann_tre.cli.registry.REGISTRY` on import)."""

from __future__ import annotations

import argparse
from typing import Any

from riemann_tre.cli.options import (
    abc,
    add_abc,
    bounded_int,
    flatten,
    limit_help,
    number,
    params,
    table,
)
from riemann_tre.cli.registry import Output, command
from riemann_tre.core.result import json_number

ABC = ("a", "b", "c")  # echoed in the JSON output; the tables never showed them


def _num(x: Any, dps: int) -> Any:
    return json_number(x, dps)


def _err(x: Any) -> str:
    import mpmath

    return str(mpmath.nstr(x, 3))


def _field(out: Any, name: str) -> Any:
    """``out[name]`` of a dict result, ``out.name`` of a named one (``None`` when absent).

    The loops return dicts today and named dataclasses (``ULoop``, ``CLoop``) on the branch
    that names the results; both are read the same way until the merge."""
    if isinstance(out, dict):
        return out.get(name)
    return getattr(out, name, None)


def _out(d: dict[str, Any]) -> Output:
    return Output(d, table(flatten({k: v for k, v in d.items() if k not in ABC})))


# --- period ---------------------------------------------------------------------------------
def _args_period(sp: argparse.ArgumentParser) -> None:
    add_abc(sp)
    sp.add_argument("--cycle", choices=["delta", "delta-tilde", "basis"], default="delta",
                    help="delta: the circle round beta and 0 (default); delta-tilde: the "
                         "figure-eight of radius |beta|/2 round beta; basis: the periods of "
                         "delta and sigma (checked by path integration, or for |c/b| < 1e-12 "
                         "by Carlson's duplication)")
    sp.add_argument("--radius", type=number, metavar="R",
                    help="radius of the circle (default: inside the annulus the cycle needs)")


def _agree(x: Any, y: Any, dps: int) -> int:
    import mpmath

    from riemann_tre.core.precision import working_dps

    with working_dps(dps + 20):
        if x == y:
            return dps
        return int(max(0, min(dps, -mpmath.log10(abs(x - y) / max(abs(y), 1e-300)))))


@command("period", "periods of omega over delta, delta-tilde or the homology basis",
         args=_args_period)
def run_period(ns: argparse.Namespace) -> Output:
    import mpmath

    from riemann_tre.core.errors import DomainError
    from riemann_tre.core.precision import working_dps
    from riemann_tre.geometry.cycles import default_delta_radius, delta_tilde
    from riemann_tre.integrals.periods import (
        chain_period,
        circle_period_trapezoid,
        delta_period,
        sigma_path_in_reach,
        sigma_period,
        sigma_period_by_path,
        sigma_period_duplication,
    )

    p = params(ns)
    dps = ns.dps
    d: dict[str, Any] = abc(ns)
    if ns.cycle == "delta":
        with working_dps(dps):
            r = ns.radius or mpmath.nstr(default_delta_radius(p), dps + 5)
            if ns.radius and not abs(p.beta) < mpmath.mpf(ns.radius) < min(1, abs(p.alpha)):
                raise DomainError(f"--radius {ns.radius} must satisfy |beta| < R < "
                                  "min(1, |alpha|) for delta to enclose beta and 0 only")
        v = circle_period_trapezoid(p, r, dps=dps)
        chk = delta_period(p, dps=dps)
        d |= {"cycle": "delta", "radius": str(r), "value": _num(v.value, dps),
              "error": _err(v.error), "check": _num(chk.value, dps),
              "agree_digits": _agree(v.value, chk.value, dps), "dps": dps}
    elif ns.cycle == "delta-tilde":
        if ns.radius is None:
            with working_dps(dps):
                r = mpmath.nstr(abs(p.beta) / 2, dps + 5)
        else:
            r = ns.radius
        v = chain_period(p, delta_tilde(p, r), dps=dps)
        chk = circle_period_trapezoid(p, r, turns=2, dps=dps)
        with working_dps(dps + 10):
            ag = dps if abs(v.value - chk.value) < mpmath.mpf(10) ** -dps else 0
        d |= {"cycle": "delta-tilde", "radius": str(r), "value": _num(v.value, dps),
              "error": _err(v.error), "check": _num(chk.value, dps),
              "agree_digits": ag, "dps": dps}
    else:
        dl, sg = delta_period(p, dps=dps), sigma_period(p, dps=dps)
        # the check: path integration, or for |beta| < 1e-12 (out of the path route's reach)
        # Carlson's duplication against the AGM of sigma_period
        if sigma_path_in_reach(p):
            name, chk = "sigma_by_path", sigma_period_by_path(p, dps=dps)
        else:
            name, chk = "sigma_by_duplication", sigma_period_duplication(p, dps=dps)
        d |= {"cycle": "basis", "value": {"delta": _num(dl.value, dps),
                                          "sigma": _num(sg.value, dps)},
              "error": _err(max(dl.error, sg.error)),
              "check": {name: _num(chk.value, dps)},
              "agree_digits": _agree(sg.value, chk.value, dps), "dps": dps}
    return _out(d)


# --- residue --------------------------------------------------------------------------------
def _args_residue(sp: argparse.ArgumentParser) -> None:
    add_abc(sp, c_required=False)
    sp.add_argument("--at", choices=["0", "inf"], default="0",
                    help="0: the pole x = 0 of the separatrix c = 0 (default); inf: the point "
                         "at infinity of the upper sheet")


@command("residue", "residues of omega at the pole x = 0 (c = 0) or at infinity",
         args=_args_residue)
def run_residue(ns: argparse.Namespace) -> Output:
    from riemann_tre.integrals.residues import (
        residue_at_infinity,
        residue_at_pole,
        residue_at_pole_exact,
    )

    p = params(ns)
    d: dict[str, Any] = abc(ns)
    if ns.at == "0":
        r = residue_at_pole(p, dps=ns.dps)
        d |= {"at": "0", "sheet": "upper", "value": _num(r.value, ns.dps),
              "exact": str(residue_at_pole_exact()), "error": _err(r.error)}
    else:
        r = residue_at_infinity(p, -1, dps=ns.dps)
        d |= {"at": "inf", "branch": "y ~ -i x^2 (upper sheet, upper half plane)",
              "value": _num(r.value, ns.dps), "exact": "i", "error": _err(r.error)}
    d["dps"] = ns.dps
    return _out(d)


# --- monodromy ------------------------------------------------------------------------------
def _args_monodromy(sp: argparse.ArgumentParser) -> None:
    add_abc(sp)
    sp.add_argument("--loop", choices=["u", "c"], default="u",
                    help="u: continue F(u) round |u| = R (default); c: continue the periods "
                         "while c turns once round 0")
    sp.add_argument("--radius", type=number, metavar="R",
                    help="loop radius (u-loop: required, 0 < R < min(1, |alpha|); c-loop: the "
                         "circle of delta, default inside its annulus)")
    sp.add_argument("--turns", type=bounded_int("--turns"), default=1, metavar="N",
                    help=limit_help("--turns", "u-loop: number of turns (default 1)"))
    sp.add_argument("--steps", type=bounded_int("--steps"), default=8, metavar="N",
                    help=limit_help("--steps", "c-loop: continuation steps (default 8)"))


@command("monodromy", "continuation of F round a u-loop, or of the periods round a c-loop",
         args=_args_monodromy)
def run_monodromy(ns: argparse.Namespace) -> Output:
    from riemann_tre.core.errors import ParameterError
    from riemann_tre.integrals.monodromy import c_loop, u_loop

    p = params(ns)
    d: dict[str, Any] = abc(ns)
    if ns.loop == "u":
        if ns.radius is None:
            raise ParameterError("--loop u needs --radius R (0 < R < min(1, |alpha|))")
        out = u_loop(p, ns.radius, turns=ns.turns, dps=ns.dps)
        d |= {"loop": "u", "radius": ns.radius, "turns": ns.turns,
              "jump": _num(_field(out, "jump"), ns.dps), "end_sheet": _field(out, "end_sheet"),
              "error": _err(_field(out, "error"))}
        if _field(out, "period") is not None:
            d["period"] = _num(_field(out, "period"), ns.dps)
            d["difference"] = _num(_field(out, "difference"), 5)
            d["log_return"] = _num(_field(out, "log_return"), 5)
        elif _field(out, "closed_form") is not None:
            d["closed_form"] = _num(_field(out, "closed_form"), ns.dps)
            d["difference"] = _num(_field(out, "difference"), 5)
    else:
        cl = c_loop(p, steps=ns.steps, dps=ns.dps, radius=ns.radius)
        d |= {"loop": "c", "matrix": _field(cl, "matrix"), "predicted": _field(cl, "predicted"),
              "residual": _err(_field(cl, "residual")),
              "intersection_sigma_delta": _field(cl, "intersection_sigma_delta"),
              "max_step": _err(_field(cl, "max_step"))}
    d["dps"] = ns.dps
    return _out(d)

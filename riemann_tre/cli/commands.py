"""Sub-commands of ``riemann-tre`` beyond F and dphi (registered on import by :mod:`.cli`)."""

from __future__ import annotations

import argparse
from fractions import Fraction
from typing import Any

from riemann_tre.cli.main import _abc, _flatten, _number, _params, _table, command
from riemann_tre.core.result import json_number


def _num(x: Any, dps: int) -> Any:
    return json_number(x, dps)


# --- body -----------------------------------------------------------------------------------
@command("body", "a body of Table 1, or principal moments (+ momentum / angular velocity)")
def _cmd_body(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("name", nargs="?", help="racket, book, phone, wingnut or skateboard")
    sp.add_argument("--inertia", nargs=3, type=_number, metavar="I", help="three moments")
    g = sp.add_mutually_exclusive_group()
    g.add_argument("--momentum", nargs=3, type=_number, metavar="L", help="J in body axes")
    g.add_argument("--omega", nargs=3, type=_number, metavar="W", help="angular velocity")


def _run_body(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from riemann_tre.core.errors import ParameterError
    from riemann_tre.mechanics import body as bodies

    if (ns.name is None) == (ns.inertia is None):
        raise ParameterError("give either a body NAME or --inertia I1 I2 I3")
    b = bodies.body(ns.name) if ns.name else bodies.Body.from_moments(*ns.inertia)
    d: dict[str, Any] = {"name": b.name, "a": _frac(b.a, ns.dps), "b": _frac(b.b, ns.dps),
                         "ab": _frac(b.ab, ns.dps), "physical": bool(b.physical)}
    if ns.inertia:
        d["axes"] = {"x": int(b.axes[0]), "y": int(b.axes[1]), "z": int(b.axes[2])}
    vec = ns.momentum or ns.omega
    if vec is not None:
        from riemann_tre.mechanics.euler import period

        if ns.name:
            raise ParameterError("--momentum/--omega need --inertia (the moments fix the units)")
        c = (bodies.c_from_momentum(b, vec) if ns.momentum else bodies.c_from_omega(b, vec))
        d["c"] = _frac(c, ns.dps)
        p = b.parameters(c)
        d["regime"] = p.regime
        J = vec if ns.momentum else [Fraction(w) * Fraction(I) for w, I in zip(vec, ns.inertia)]
        per = period(b, J, dps=ns.dps)
        d["period"] = _num(per.T.value, ns.dps)
        d["dphi"] = _num(per.dphi.value, ns.dps)
        d["dpsi"] = _num(per.dpsi.value, ns.dps)
    return d, _table(_flatten(d))


def _frac(q: Any, dps: int) -> str:
    import mpmath

    with mpmath.workdps(dps + 5):
        return str(json_number(mpmath.mpf(q.numerator) / q.denominator, dps))


_cmd_body.run = _run_body  # type: ignore[attr-defined]


# --- twist / flip / monster -----------------------------------------------------------------
@command("twist", "the tennis racket effect: eps_S with Delta phi(eps_S) = 2 pi (Theorem 1)")
def _cmd_twist(sp: argparse.ArgumentParser) -> None:
    _abc(sp)


def _run_twist(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from riemann_tre.effects.tre import twist_defect

    sol = twist_defect(_params(ns), dps=ns.dps)
    d = sol.to_json(ns.dps)
    rows = [("epsilon", d["epsilon"]), ("u", d["u"]), ("region", d["region"])]
    rows += [(k, f"{v['holds']}  ({v['statement']})") for k, v in d["bounds"].items()]
    return d, _table(rows)


_cmd_twist.run = _run_twist  # type: ignore[attr-defined]


@command("flip", "the Dzhanibekov effect: Delta phi(c) = int_0^1 omega for c > 0")
def _cmd_flip(sp: argparse.ArgumentParser) -> None:
    _abc(sp)


def _run_flip(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from riemann_tre.effects.dzhanibekov import flip_precession, log_constant, paper_approximation

    p = _params(ns)
    r = flip_precession(p, dps=ns.dps)
    import mpmath

    with mpmath.workdps(ns.dps + 10):
        turns = r.value / (2 * mpmath.pi)
        L = log_constant(ns.a, ns.b, dps=ns.dps)
        d = {"dphi": _num(r.value, ns.dps), "error": mpmath.nstr(r.error, 3),
             "approx": _num(paper_approximation(p, dps=ns.dps).value, ns.dps),
             "turns": _num(turns, ns.dps), "L": _num(L.value, ns.dps), "dps": ns.dps}
    return d, _table(_flatten(d))


_cmd_flip.run = _run_flip  # type: ignore[attr-defined]


@command("monster", "the Monster flip: eps with tilde Delta phi(eps) = 2 pi (Eq. 8)")
def _cmd_monster(sp: argparse.ArgumentParser) -> None:
    _abc(sp)


def _run_monster(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    import mpmath

    from riemann_tre.effects.monster import monster_flip

    sol = monster_flip(_params(ns), dps=ns.dps)
    d = {"epsilon": _num(sol.epsilon.value, ns.dps), "error": mpmath.nstr(sol.epsilon.error, 3),
         "approx": _num(sol.approx, ns.dps), "region": sol.region, "dps": ns.dps}
    return d, _table(_flatten(d))


_cmd_monster.run = _run_monster  # type: ignore[attr-defined]


# --- periods, residues, monodromy -----------------------------------------------------------
@command("period", "periods of omega over delta, delta-tilde or the homology basis")
def _cmd_period(sp: argparse.ArgumentParser) -> None:
    _abc(sp)
    sp.add_argument("--cycle", choices=["delta", "delta-tilde", "basis"], default="delta")
    sp.add_argument("--radius", type=_number, help="radius of the circle (default: inside the "
                    "annulus the cycle needs)")


def _run_period(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    import mpmath

    from riemann_tre.core.errors import DomainError
    from riemann_tre.core.precision import working_dps
    from riemann_tre.geometry.cycles import default_delta_radius, delta_tilde
    from riemann_tre.integrals.periods import (
        chain_period,
        circle_period_trapezoid,
        delta_period,
        sigma_period,
        sigma_period_by_path,
    )

    p = _params(ns)
    dps = ns.dps

    def agree(x: Any, y: Any) -> int:
        with mpmath.workdps(dps + 20):
            if x == y:
                return dps
            return int(max(0, min(dps, -mpmath.log10(abs(x - y) / max(abs(y), 1e-300)))))

    if ns.cycle == "delta":
        with working_dps(dps):
            r = ns.radius or mpmath.nstr(default_delta_radius(p), dps + 5)
        if ns.radius and not abs(p.beta) < mpmath.mpf(ns.radius) < min(1, abs(p.alpha)):
            raise DomainError(f"--radius {ns.radius} must satisfy |beta| < R < min(1, |alpha|) "
                              "for delta to enclose beta and 0 only")
        v = circle_period_trapezoid(p, r, dps=dps)
        chk = delta_period(p, dps=dps)
        d = {"cycle": "delta", "radius": str(r), "value": _num(v.value, dps),
             "error": mpmath.nstr(v.error, 3), "check": _num(chk.value, dps),
             "agree_digits": agree(v.value, chk.value), "dps": dps}
    elif ns.cycle == "delta-tilde":
        if ns.radius is None:
            with working_dps(dps):
                r = mpmath.nstr(abs(p.beta) / 2, dps + 5)
        else:
            r = ns.radius
        v = chain_period(p, delta_tilde(p, r), dps=dps)
        chk = circle_period_trapezoid(p, r, turns=2, dps=dps)
        with mpmath.workdps(dps + 10):
            ag = dps if abs(v.value - chk.value) < mpmath.mpf(10) ** -dps else 0
        d = {"cycle": "delta-tilde", "radius": str(r), "value": _num(v.value, dps),
             "error": mpmath.nstr(v.error, 3), "check": _num(chk.value, dps),
             "agree_digits": ag, "dps": dps}
    else:
        dl, sg = delta_period(p, dps=dps), sigma_period(p, dps=dps)
        sg_path = sigma_period_by_path(p, dps=dps)
        d = {"cycle": "basis", "value": {"delta": _num(dl.value, dps),
                                         "sigma": _num(sg.value, dps)},
             "error": mpmath.nstr(max(dl.error, sg.error), 3),
             "check": {"sigma_by_path": _num(sg_path.value, dps)},
             "agree_digits": agree(sg.value, sg_path.value), "dps": dps}
    return d, _table(_flatten(d))


_cmd_period.run = _run_period  # type: ignore[attr-defined]


@command("residue", "residues of omega at the pole x = 0 (c = 0) or at infinity")
def _cmd_residue(sp: argparse.ArgumentParser) -> None:
    _abc(sp, c_required=False)
    sp.add_argument("--at", choices=["0", "inf"], default="0")


def _run_residue(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    import mpmath

    from riemann_tre.integrals.residues import (
        residue_at_infinity,
        residue_at_pole,
        residue_at_pole_exact,
    )

    p = _params(ns)
    if ns.at == "0":
        r = residue_at_pole(p, dps=ns.dps)
        d = {"at": "0", "sheet": "upper", "value": _num(r.value, ns.dps),
             "exact": str(residue_at_pole_exact()), "error": mpmath.nstr(r.error, 3)}
    else:
        r = residue_at_infinity(p, -1, dps=ns.dps)
        d = {"at": "inf", "branch": "y ~ -i x^2 (upper sheet, upper half plane)",
             "value": _num(r.value, ns.dps), "exact": "i", "error": mpmath.nstr(r.error, 3)}
    d["dps"] = ns.dps
    return d, _table(_flatten(d))


_cmd_residue.run = _run_residue  # type: ignore[attr-defined]


@command("monodromy", "continuation of F round a u-loop, or of the periods round a c-loop")
def _cmd_monodromy(sp: argparse.ArgumentParser) -> None:
    _abc(sp)
    sp.add_argument("--loop", choices=["u", "c"], default="u")
    sp.add_argument("--radius", type=_number, help="loop radius (u-loop: required)")
    sp.add_argument("--turns", type=int, default=1)
    sp.add_argument("--steps", type=int, default=8, help="c-loop steps")


def _run_monodromy(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    import mpmath

    from riemann_tre.core.errors import ParameterError
    from riemann_tre.integrals.monodromy import c_loop, u_loop

    p = _params(ns)
    if ns.loop == "u":
        if ns.radius is None:
            raise ParameterError("--loop u needs --radius R (0 < R < min(1, |alpha|))")
        out = u_loop(p, ns.radius, turns=ns.turns, dps=ns.dps)
        d = {"loop": "u", "radius": ns.radius, "turns": ns.turns,
             "jump": _num(out.jump, ns.dps), "end_sheet": out.end_sheet,
             "error": mpmath.nstr(out.error, 3)}
        if out.period is not None:
            d["period"] = _num(out.period, ns.dps)
            d["difference"] = _num(out.difference, 5)
            d["log_return"] = _num(out.log_return, 5)
        elif out.closed_form is not None:
            d["closed_form"] = _num(out.closed_form, ns.dps)
            d["difference"] = _num(out.difference, 5)
    else:
        cl = c_loop(p, steps=ns.steps, dps=ns.dps, radius=ns.radius)
        d = {"loop": "c", "matrix": cl.matrix, "predicted": cl.predicted,
             "residual": mpmath.nstr(cl.residual, 3),
             "intersection_sigma_delta": cl.intersection_sigma_delta,
             "max_step": mpmath.nstr(cl.max_step, 3)}
    d["dps"] = ns.dps
    return d, _table(_flatten(d))


_cmd_monodromy.run = _run_monodromy  # type: ignore[attr-defined]


@command("hbound", "sup of |h|, |h1|, |h2| over (|beta|, u0) against the bounds of Sup. Sec. III")
def _cmd_hbound(sp: argparse.ArgumentParser) -> None:
    _abc(sp)
    sp.add_argument("--u0", type=_number, default="0.5", help="u0 in (0, 1) (default 1/2)")
    sp.add_argument("--grid", type=int, default=33, help="log-grid points before refinement")


def _run_hbound(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from riemann_tre.hfunction.scan import scan_bounds

    scan = scan_bounds(_params(ns), ns.u0, dps=min(ns.dps, 30), grid=ns.grid)
    d: dict[str, Any] = {"u0": ns.u0, "dps": scan.dps}
    for w in ("h", "h1", "h2"):
        sup = scan.sup(w)
        assert sup is not None
        d[f"max_{w}"] = _num(sup.value, 12)
        d[f"u_{w}"] = _num(sup.at, 12)
        d[f"where_{w}"] = sup.where
    d["M"] = _num(scan.bound_h, 12)
    d["bound_h1"] = _num(scan.bound_h1, 12)
    d["bound_h2"] = _num(scan.bound_h2, 12)
    d["holds"] = {"h": scan.holds_h, "h1": scan.holds_h1, "h2": scan.holds_h2}
    return d, _table(_flatten(d))


_cmd_hbound.run = _run_hbound  # type: ignore[attr-defined]


# --- check ----------------------------------------------------------------------------------
@command("check", "the verification report of the paper: every claim, with its verdict")
def _cmd_check(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("--select", help="run the claims whose id matches this glob or text")
    sp.add_argument("--format", choices=["table", "json", "md"], default="table")
    sp.add_argument("--out", help="directory for report.json and report.md")
    sp.add_argument("--strict", action="store_true", help="exit 3 when a claim fails")
    sp.add_argument("--no-progress", action="store_true")


def _run_check(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    import json
    import sys

    from paper_checks import REGISTRY

    rep = REGISTRY.run(ns.dps, ns.select, progress=not ns.no_progress and sys.stderr.isatty())
    if ns.out:
        for path in rep.write(ns.out):
            print(f"wrote {path}", file=sys.stderr)
    data = rep.to_json()
    if ns.format == "json" or ns.json:
        text = json.dumps(data, indent=2)
    elif ns.format == "md":
        text = rep.to_markdown()
    else:
        text = rep.to_table()
    code = 1 if rep.crashed else (3 if ns.strict and rep.any_fails else 0)
    data["_exit"] = code
    data["_text"] = text
    return data, text


_cmd_check.run = _run_check  # type: ignore[attr-defined]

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
from riemann_tre.core.result import enclosing, enclosing_all, with_relative

ABC = ("a", "b", "c")  # echoed in the JSON output; the tables never showed them


def _err(x: Any) -> str:
    """A diagnostic that is itself a size (a residual, a step): 3 significant digits."""
    import mpmath

    return str(mpmath.nstr(x, 3))


def _put(d: dict[str, Any], key: str, x: Any, err: Any, dps: int,
         err_key: str | None = None) -> None:
    """The decimal contract (:func:`~riemann_tre.core.result.enclosing`): ``d[key]`` is ``x``
    with the digits ``err`` supports (at most ``dps``), ``d[err_key]`` (default ``key +
    "_error"``) the error, rounded up, that bounds the distance from that decimal to the
    true value."""
    d[key], d[err_key or f"{key}_error"] = enclosing(x, err, dps)


def _of(x: Any) -> tuple[Any, Any]:
    """``(value, error)`` of a :class:`~riemann_tre.core.result.Result`, ``(x, None)`` for a
    bare number."""
    if hasattr(x, "error") and hasattr(x, "value"):
        return x.value, x.error
    return x, None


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


def _agree(x: Any, ex: Any, y: Any, ey: Any, dps: int) -> dict[str, Any]:
    """How a value ``x`` (error ``ex``) and its check ``y`` (error ``ey``) agree.

    ``agree_digits``: the significant digits on which they agree, counted only as far as
    both errors support digits (so 0 when either value is no larger than its error: two
    values lost in their errors agree on no digit); ``consistent``: whether they agree within
    their errors, ``|x - y| <= ex + ey``."""
    import mpmath

    from riemann_tre.core.precision import digits_from_error, working_dps

    with working_dps(dps + 20):
        x, y = mpmath.mpmathify(x), mpmath.mpmathify(y)
        ex, ey = abs(mpmath.mpmathify(ex)), abs(mpmath.mpmathify(ey))
        diff = abs(x - y)
        consistent = bool(diff <= ex + ey)
        if abs(x) <= ex or abs(y) <= ey:
            digits = 0
        else:
            digits = min(dps, digits_from_error(x, ex) if ex else dps,
                         digits_from_error(y, ey) if ey else dps)
            if diff > 0:
                digits = min(digits, int(max(0, -mpmath.log10(diff / abs(y)))))
    return {"agree_digits": int(digits), "consistent": consistent}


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
        d |= {"cycle": "delta", "radius": str(r)}
        _put(d, "value", v.value, v.error, dps, "error")
        _put(d, "check", chk.value, chk.error, dps)
        d |= {**_agree(v.value, v.error, chk.value, chk.error, dps), "dps": dps}
    elif ns.cycle == "delta-tilde":
        if ns.radius is None:
            with working_dps(dps):
                r = mpmath.nstr(abs(p.beta) / 2, dps + 5)
        else:
            r = ns.radius
        v = chain_period(p, delta_tilde(p, r), dps=dps)
        chk = circle_period_trapezoid(p, r, turns=2, dps=dps)
        d |= {"cycle": "delta-tilde", "radius": str(r)}
        _put(d, "value", v.value, v.error, dps, "error")
        _put(d, "check", chk.value, chk.error, dps)
        d |= {**_agree(v.value, v.error, chk.value, chk.error, dps), "dps": dps}
    else:
        dl, sg = delta_period(p, dps=dps), sigma_period(p, dps=dps)
        # the check: path integration, or for |beta| < 1e-12 (out of the path route's reach)
        # Carlson's duplication against the AGM of sigma_period
        if sigma_path_in_reach(p):
            name, chk = "sigma_by_path", sigma_period_by_path(p, dps=dps)
        else:
            name, chk = "sigma_by_duplication", sigma_period_duplication(p, dps=dps)
        (pd, ps), err = enclosing_all([dl.value, sg.value], max(dl.error, sg.error), dps)
        pc, chk_err = enclosing(chk.value, chk.error, dps)
        d |= {"cycle": "basis", "value": {"delta": pd, "sigma": ps}, "error": err,
              "check": {name: pc}, "check_error": chk_err,
              **_agree(sg.value, sg.error, chk.value, chk.error, dps), "dps": dps}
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
        value, err = enclosing(r.value, r.error, ns.dps)
        d |= {"at": "0", "sheet": "upper", "value": value,
              "exact": str(residue_at_pole_exact()), "error": err}
    else:
        r = residue_at_infinity(p, -1, dps=ns.dps)
        value, err = enclosing(r.value, r.error, ns.dps)
        d |= {"at": "inf", "branch": "y ~ -i x^2 (upper sheet, upper half plane)",
              "value": value, "exact": "i", "error": err}
    d["dps"] = ns.dps
    return _out(d)


def _u_loop_fields(p: Any, out: Any, ns: argparse.Namespace) -> dict[str, Any]:
    """The numbers of a u-loop (:func:`~riemann_tre.integrals.monodromy.u_loop`) under the
    decimal contract, each with its error: ``jump`` (``error``), ``period``,
    ``difference`` and ``log_return`` (outside ``|beta|``) or ``closed_form`` and
    ``difference`` (inside), the differences to 5 digits at most.

    A field the loop gives without its own error gets the error of what it is formed from:
    the period's from :func:`~riemann_tre.integrals.periods.delta_period`, ``2(F(0) - F(r))``
    from the two values of :func:`~riemann_tre.integrals.carlson.F`, a sum the errors of its
    terms; each plus the rounding of the working precision (``dps + 10`` digits)."""
    import mpmath

    from riemann_tre.core.precision import working_dps

    dps, turns = ns.dps, ns.turns
    d: dict[str, Any] = {}
    jump, jump_err = _of(_field(out, "jump"))
    if jump_err is None:
        jump_err = _field(out, "error")
    d["jump"], d["error"] = enclosing(jump, jump_err, dps)
    d["end_sheet"] = _field(out, "end_sheet")
    if _field(out, "period") is not None:
        from riemann_tre.integrals.periods import delta_period

        per, per_err = _of(_field(out, "period"))
        if per_err is None:
            per_err = delta_period(p, dps=dps).error
        with working_dps(dps + 10):
            size = abs(jump) + turns * abs(per)
            diff_err = with_relative(jump_err + turns * per_err, size, dps + 8)
        _put(d, "period", per, per_err, dps)
        for key in ("difference", "log_return"):
            v, e = _of(_field(out, key))
            _put(d, key, v, diff_err if e is None else e, 5)
    elif _field(out, "closed_form") is not None:
        cf, cf_err = _of(_field(out, "closed_form"))
        if cf_err is None:  # the loop's own rigorous error (the integral over [0, r] in Arb)
            cf_err = _field(out, "closed_form_error")
        if cf_err is None:
            if cf == 0:  # an even number of turns: exactly 0
                cf_err = mpmath.mpf(0)
            else:
                from riemann_tre.integrals.carlson import F

                f0, fr = F(p, 0, dps=dps), F(p, ns.radius, dps=dps)
                with working_dps(dps + 10):
                    cf_err = with_relative(2 * (f0.error + fr.error),
                                           2 * (abs(f0.value) + abs(fr.value)), dps + 8)
        _put(d, "closed_form", cf, cf_err, dps)
        v, e = _of(_field(out, "difference"))
        if e is None:
            e = _field(out, "difference_error")
        with working_dps(dps + 10):
            diff_err = with_relative(jump_err + cf_err, abs(jump) + abs(cf), dps + 8)
        _put(d, "difference", v, diff_err if e is None else e, 5)
    return d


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
        d |= {"loop": "u", "radius": ns.radius, "turns": ns.turns}
        d |= _u_loop_fields(p, out, ns)
    else:
        cl = c_loop(p, steps=ns.steps, dps=ns.dps, radius=ns.radius)
        d |= {"loop": "c", "matrix": _field(cl, "matrix"), "predicted": _field(cl, "predicted"),
              "residual": _err(_field(cl, "residual")),
              "intersection_sigma_delta": _field(cl, "intersection_sigma_delta"),
              "max_step": _err(_field(cl, "max_step"))}
    d["dps"] = ns.dps
    return _out(d)

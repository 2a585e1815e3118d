"""The library's sub-commands of ``riemann-tre`` (registered in
:data:`riemann_tre.cli.registry.REGISTRY` on import).

Named bodies (``riemann-tre body racket``) come from the entry-point group
``riemann_tre.bodies`` (:func:`riemann_tre.mechanics.body.body`); the bounds printed next to the
twist defect and the approximations next to the flips from the group
``riemann_tre.annotations`` (:mod:`riemann_tre.effects.annotations`, :func:`annotation_fields`):
the library knows no printed value.
"""

from __future__ import annotations

import argparse
from fractions import Fraction
from typing import Any

from riemann_tre.cli.options import (
    LIMITS,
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
from riemann_tre.core.result import enclosing, fraction_enclosing, with_relative

RAD = "rad"
#: Significant digits of the numbers compared in the plug-ins' bounds and of ``hbound``.
SHORT = 12


def _value(x: Any) -> Any:
    """The number of a :class:`~riemann_tre.core.result.Result` or a bare number (both occur
    until the branch that returns Results everywhere is merged)."""
    return getattr(x, "value", x)


def _pair(x: Any, err: Any, dps: int) -> tuple[Any, str]:
    """The decimal contract (:func:`~riemann_tre.core.result.enclosing`): ``x`` with the digits
    ``err`` supports (at most ``dps``) and the error, rounded up, that bounds the distance
    from that decimal to the true value (the rounding included)."""
    return enclosing(x, err, dps)


def _of(x: Any, dps: int) -> tuple[Any, Any]:
    """``(value, error)`` of a :class:`~riemann_tre.core.result.Result`; a bare number counts
    as good to ``dps`` significant digits (its error ``|x| 10^-dps``)."""
    if hasattr(x, "error"):
        return x.value, x.error
    return x, with_relative(0, x, dps)


def _put(d: dict[str, Any], key: str, x: Any, err: Any, dps: int,
         err_key: str | None = None) -> None:
    """``d[key]`` and ``d[err_key]`` (default ``key + "_error"``) from :func:`_pair`."""
    d[key], d[err_key or f"{key}_error"] = _pair(x, err, dps)


def _out(d: dict[str, Any], units: dict[str, str] | None = None,
         hide: tuple[str, ...] = ()) -> Output:
    """The JSON object ``d`` (with its ``units``) and its table without the keys ``hide``."""
    if units:
        d["units"] = units
    return Output(d, table(flatten({k: v for k, v in d.items() if k not in hide}, units)))


#: Echoed in the JSON output only (the table of these commands never showed them).
ABC = ("a", "b", "c")
#: Keys of the JSON output that the tables of flip, monster and hbound leave out.
HIDE = (*ABC, "approx_formula")


# --- F, dphi --------------------------------------------------------------------------------
def _args_F(sp: argparse.ArgumentParser) -> None:
    add_abc(sp)
    sp.add_argument("--u", type=number, required=True, metavar="U",
                    help="lower end of the integral, max(0, beta) <= u <= 1")


@command("F", "F(u) = int_u^1 omega (Eq. 5), by Carlson/Arb", args=_args_F)
def run_F(ns: argparse.Namespace) -> Output:
    from riemann_tre.integrals.carlson import F

    r = F(params(ns), ns.u, dps=ns.dps)
    d = {"quantity": "F(u)", **abc(ns), "u": ns.u, **r.to_json()}
    return _out(d, {"value": RAD, "error": RAD})


def _args_dphi(sp: argparse.ArgumentParser) -> None:
    add_abc(sp)
    sp.add_argument("--eps", type=number, required=True, metavar="EPS",
                    help="twist defect in [0, pi/2], in radians")


@command("dphi", "Delta phi(eps) = F(sin^2 eps) (Eq. 2 = Eq. 3)", args=_args_dphi)
def run_dphi(ns: argparse.Namespace) -> Output:
    from riemann_tre.effects.deltaphi import delta_phi

    r = delta_phi(params(ns), ns.eps, dps=ns.dps)
    d = {"quantity": "Delta phi(eps)", **abc(ns), "eps": ns.eps, **r.to_json()}
    return _out(d, {"eps": RAD, "value": RAD, "error": RAD})


# --- body -----------------------------------------------------------------------------------
def _args_body(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("name", nargs="?", help="a named body (the installed catalogues; with "
                    "paper_checks: racket, book, phone, wingnut or skateboard of Table 1)")
    sp.add_argument("--inertia", nargs=3, type=number, metavar="I",
                    help="three principal moments of inertia, any order (e.g. kg m^2)")
    g = sp.add_mutually_exclusive_group()
    g.add_argument("--momentum", nargs=3, type=number, metavar="L",
                   help="angular momentum J in the body axes of --inertia (e.g. kg m^2/s)")
    g.add_argument("--omega", nargs=3, type=number, metavar="W",
                   help="angular velocity in the body axes of --inertia, in rad/s")


def _frac(d: dict[str, Any], key: str, q: Any, dps: int) -> None:
    """The exact rational ``q`` at ``dps`` digits in ``d[key]``, the distance of that decimal
    from ``q`` (rounded up) in ``d[key + "_error"]``."""
    d[key], d[f"{key}_error"] = fraction_enclosing(Fraction(q), dps)


@command("body", "a named body, or principal moments (+ momentum / angular velocity)",
         args=_args_body)
def run_body(ns: argparse.Namespace) -> Output:
    from riemann_tre.core.errors import ParameterError
    from riemann_tre.mechanics import body as bodies

    if ns.name is not None and not ns.name.strip():
        raise ParameterError(f"the body NAME must not be empty; allowed: "
                             f"{', '.join(bodies.body_names()) or '(no catalogue installed)'}")
    if (ns.name is None) == (ns.inertia is None):
        raise ParameterError("give either a body NAME or --inertia I1 I2 I3")
    vec = ns.momentum or ns.omega
    if vec is not None and ns.name:
        raise ParameterError("--momentum/--omega need --inertia (the moments fix the units)")
    b = bodies.body(ns.name) if ns.name else bodies.Body.from_moments(*ns.inertia)
    d: dict[str, Any] = {"name": b.name}
    for key, q in (("a", b.a), ("b", b.b), ("ab", b.ab)):
        _frac(d, key, q, ns.dps)
    d["physical"] = bool(b.physical)
    units: dict[str, str] = {}
    if ns.inertia:
        d["axes"] = {"x": int(b.axes[0]), "y": int(b.axes[1]), "z": int(b.axes[2])}
    if vec is not None:
        from riemann_tre.mechanics.euler import period

        c = (bodies.c_from_momentum(b, vec) if ns.momentum else bodies.c_from_omega(b, vec))
        _frac(d, "c", c, ns.dps)
        p = b.parameters(c)
        d["regime"] = p.regime
        J = vec if ns.momentum else [Fraction(w) * Fraction(I) for w, I in zip(vec, ns.inertia)]
        per = period(b, J, dps=ns.dps)
        for key, r in (("period", per.T), ("dphi", per.dphi), ("dpsi", per.dpsi)):
            _put(d, key, r.value, r.error, ns.dps)
        units = {"period": "s", "period_error": "s", "dphi": RAD, "dphi_error": RAD,
                 "dpsi": RAD, "dpsi_error": RAD}
    return _out(d, units)


# --- twist / flip / monster -----------------------------------------------------------------
def annotation_fields(effect: str, p: Any, sol: Any, dps: int) -> dict[str, Any]:
    """The installed plug-ins' annotation of ``sol``, as JSON-ready fields.

    From :func:`riemann_tre.effects.annotations.annotate`: ``bounds`` (``name ->
    {"statement", "holds", "value", "value_error", "bound", "bound_error"}``, the numbers to
    12 digits with the errors of the decimal contract, a number of a plug-in counting as good
    to ``dps`` digits; always present), ``approx`` and ``approx_error`` (at most ``dps``
    digits) and ``approx_formula`` (only when a plug-in gives an approximation)."""
    import mpmath

    from riemann_tre.effects.annotations import annotate

    ann = annotate(effect, p, sol, dps)
    bounds: dict[str, Any] = {}
    for name, b in ann.bounds.items():
        entry: dict[str, Any] = {"statement": b.statement, "holds": b.holds}
        for k, v in (("value", b.value), ("bound", b.bound)):
            if isinstance(v, mpmath.mpf | mpmath.mpc) or hasattr(v, "error"):
                _put(entry, k, *_of(v, dps), SHORT)
            else:
                entry[k] = v
        bounds[name] = entry
    fields: dict[str, Any] = {"bounds": bounds}
    if ann.approx is not None:
        _put(fields, "approx", *_of(ann.approx, dps), dps)
        fields["approx_formula"] = ann.approx_formula
    return fields


def _annotated(d: dict[str, Any], fields: dict[str, Any], after: str) -> dict[str, Any]:
    """``d`` with the plug-in ``fields`` of :func:`annotation_fields`: non-empty ``bounds``
    before ``dps``, ``approx`` and ``approx_error`` right after the key ``after`` and
    ``approx_formula`` at the end."""
    if fields["bounds"]:
        d = _insert_before(d, "dps", "bounds", fields["bounds"])
    if "approx" in fields:
        out: dict[str, Any] = {}
        for k, v in d.items():
            out[k] = v
            if k == after:
                out["approx"] = fields["approx"]
                out["approx_error"] = fields["approx_error"]
        d = {**out, "approx_formula": fields["approx_formula"]}
    return d


@command("twist", "the tennis racket effect: eps_S with Delta phi(eps_S) = 2 pi (Theorem 1)",
         args=add_abc)
def run_twist(ns: argparse.Namespace) -> Output:
    from riemann_tre.effects.tre import twist_defect

    p = params(ns)
    sol = twist_defect(p, dps=ns.dps)
    d = {**abc(ns), **sol.to_json(ns.dps)}
    ann = annotation_fields("twist", p, sol, ns.dps)
    bounds = ann.pop("bounds")
    d = _insert_before(d, "evidence", "bounds", bounds)
    if "approx" in ann:
        d = _annotated(d, {"bounds": {}, **ann}, "epsilon_error")
    d["units"] = _units(d, {"epsilon": RAD, "epsilon_error": RAD})
    rows = [("epsilon", f"{d['epsilon']} {RAD}"), ("epsilon_error", f"{d['epsilon_error']} "
                                                                     f"{RAD}"),
            ("u", d["u"]), ("u_error", d["u_error"]), ("region", d["region"])]
    if "approx" in d:
        rows[2:2] = [("approx", f"{d['approx']} {RAD}"),
                     ("approx_error", f"{d['approx_error']} {RAD}")]
    rows += [(k, f"{v['holds']}  ({v['statement']})") for k, v in bounds.items()]
    return Output(d, table(rows))


def _insert_before(d: dict[str, Any], key: str, new: str, value: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        if k == key:
            out[new] = value
        out[k] = v
    out.setdefault(new, value)
    return out


@command("flip", "the Dzhanibekov effect: Delta phi(c) = int_0^1 omega for c > 0", args=add_abc)
def run_flip(ns: argparse.Namespace) -> Output:
    import mpmath

    from riemann_tre.core.precision import working_dps
    from riemann_tre.effects.dzhanibekov import flip_precession, log_constant

    p = params(ns)
    r = flip_precession(p, dps=ns.dps)
    L = log_constant(ns.a, ns.b, dps=ns.dps)
    d: dict[str, Any] = abc(ns)
    _put(d, "dphi", r.value, r.error, ns.dps, "error")
    with working_dps(ns.dps + 10):
        # dphi / 2 pi at dps + 20 digits: the error of dphi scaled, plus the rounding
        turns = r.value / (2 * mpmath.pi)
        turns_err = with_relative(r.error / 6, turns, ns.dps + 15)
    _put(d, "turns", turns, turns_err, ns.dps)
    _put(d, "L", L.value, L.error, ns.dps)
    d["dps"] = ns.dps
    d = _annotated(d, annotation_fields("flip", p, r, ns.dps), "error")
    return _out(d, _units(d, {"dphi": RAD, "error": RAD}), hide=HIDE)


@command("monster", "the Monster flip: eps with tilde Delta phi(eps) = 2 pi (Eq. 8)",
         args=add_abc)
def run_monster(ns: argparse.Namespace) -> Output:
    from riemann_tre.effects.monster import monster_flip

    p = params(ns)
    sol = monster_flip(p, dps=ns.dps)
    d: dict[str, Any] = abc(ns)
    _put(d, "epsilon", sol.epsilon.value, sol.epsilon.error, ns.dps, "error")
    d |= {"region": sol.region, "dps": ns.dps}
    d = _annotated(d, annotation_fields("monster", p, sol, ns.dps), "error")
    return _out(d, _units(d, {"epsilon": RAD, "error": RAD}), hide=HIDE)


def _units(d: dict[str, Any], units: dict[str, str]) -> dict[str, str]:
    """``units`` and, when a plug-in gave an approximation, ``approx`` (and its error) in
    radians."""
    return {**units, "approx": RAD, "approx_error": RAD} if "approx" in d else units


# --- hbound ---------------------------------------------------------------------------------
def _args_hbound(sp: argparse.ArgumentParser) -> None:
    add_abc(sp)
    sp.add_argument("--u0", type=number, default="0.5", metavar="U0",
                    help="right end of the interval (|beta|, u0), 0 < u0 < 1 (default 1/2)")
    sp.add_argument("--grid", type=bounded_int("--grid"), default=33, metavar="N",
                    help=limit_help("--grid", "log-grid points before refinement (default 33)"))


@command("hbound", "sup of |h|, |h1|, |h2| over (|beta|, u0) against the bounds of Sup. Sec. III",
         args=_args_hbound)
def run_hbound(ns: argparse.Namespace) -> Output:
    from riemann_tre.hfunction.bounds import M, bound_h1, bound_h2
    from riemann_tre.hfunction.scan import scan_bounds

    scan = scan_bounds(params(ns), ns.u0, dps=ns.dps, grid=ns.grid)
    d: dict[str, Any] = {**abc(ns), "u0": ns.u0, "dps": scan.dps}
    for w in ("h", "h1", "h2"):
        sup = scan.sup(w)
        assert sup is not None
        # a located sup, refined at the working precision, with its estimated error (the
        # evaluation's and the location's, hfunction.scan.Sup.error); its location u_w to
        # half the digits (a maximum's location is known to about half the digits of its
        # value; the error of that decimal is its rounding)
        err = sup.error if sup.error is not None else with_relative(0, sup.value, scan.dps)
        _put(d, f"max_{w}", sup.value, err, ns.dps)
        _put(d, f"u_{w}", sup.at, 0, max(SHORT, ns.dps // 2))
        d[f"where_{w}"] = sup.where
    for key, r in (("M", M(ns.u0, dps=ns.dps)), ("bound_h1", bound_h1(ns.u0, dps=ns.dps)),
                   ("bound_h2", bound_h2(ns.u0, dps=ns.dps))):  # closed forms, at --dps
        _put(d, key, r.value, r.error, ns.dps)
    d["scan_method"] = scan.method
    d["holds"] = {"h": scan.holds_h, "h1": scan.holds_h1, "h2": scan.holds_h2}
    return _out(d, hide=HIDE)


# The commands on the cycles and loops of the surface register on import.
from riemann_tre.cli import surface_commands as _surface_commands  # noqa: E402, F401

__all__ = ["LIMITS", "annotation_fields"]

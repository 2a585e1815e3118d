"""One renderer per result type: what a command prints of the object the API returned.

A command of ``riemann-tre`` parses its options, asks :mod:`riemann_tre.api` for one object
(a :class:`~riemann_tre.core.result.Result`, a :class:`~riemann_tre.api.results.Period`, a
:class:`~riemann_tre.api.results.Twist`, ...) and hands it to :func:`render`, which picks the
renderer of its type (:data:`RENDERERS`). A renderer writes the JSON object (``--json``), and
from it the rows of the text table (the default) and of the Markdown table (``--markdown``).
Every number is printed under the decimal contract (:func:`~riemann_tre.core.result.enclosing`):
the digits its error supports, at most the result's ``dps``, and an error, rounded up, that
bounds the distance from the printed decimal to the true value. Nothing here computes: the
route, the check and the agreement of a number come with the object.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any

from riemann_tre.api.body import Body
from riemann_tre.api.results import (
    Continuation,
    Flip,
    HBound,
    MonsterFlip,
    Period,
    PeriodBasis,
    Residue,
    Twist,
)
from riemann_tre.cli.options import flatten, table
from riemann_tre.cli.registry import Output
from riemann_tre.core.result import (
    Result,
    enclosing,
    enclosing_all,
    fraction_enclosing,
    with_relative,
)

__all__ = ["RAD", "RENDERERS", "SHORT", "annotation_fields", "markdown", "render"]

RAD = "rad"
#: Significant digits of the numbers compared in the plug-ins' bounds.
SHORT = 12
#: Echoed in the JSON output only (the tables of these commands never showed them).
ABC = ("a", "b", "c")
#: Keys of the JSON output that the tables of flip, monster and hbound leave out.
HIDE = (*ABC, "approx_formula")

Renderer = Callable[..., Output]
#: ``type -> renderer``; :func:`render` looks the type of its object up here.
RENDERERS: dict[type, Renderer] = {}


def renders(kind: type) -> Callable[[Renderer], Renderer]:
    """Register the decorated function as the renderer of ``kind``."""

    def deco(f: Renderer) -> Renderer:
        RENDERERS[kind] = f
        return f

    return deco


def render(obj: Any, head: dict[str, Any], **kw: Any) -> Output:
    """The :class:`~riemann_tre.cli.registry.Output` of ``obj``: ``head`` (the options echoed,
    such as ``a``, ``b``, ``c``) followed by the fields of ``obj``'s renderer."""
    for kind in type(obj).__mro__:
        if kind in RENDERERS:
            return RENDERERS[kind](obj, head, **kw)
    raise TypeError(f"no renderer for {type(obj).__name__}")


def markdown(rows: list[tuple[str, Any]]) -> str:
    """The rows of a text table as a two-column Markdown table (``|`` escaped)."""
    def cell(x: Any) -> str:
        return str(x).replace("|", "\\|")

    return "\n".join(["| quantity | value |", "|---|---|",
                      *(f"| {cell(k)} | {cell(v)} |" for k, v in rows)])


def output(d: dict[str, Any], rows: list[tuple[str, Any]]) -> Output:
    """The JSON object ``d`` with its text and Markdown tables of ``rows``."""
    return Output(d, table(rows), markdown=markdown(rows))


def _out(d: dict[str, Any], units: dict[str, str] | None = None,
         hide: tuple[str, ...] = ()) -> Output:
    """The JSON object ``d`` (with its ``units``), its tables without the keys ``hide``."""
    if units:
        d["units"] = units
    return output(d, flatten({k: v for k, v in d.items() if k not in hide}, units))


def _put(d: dict[str, Any], key: str, r: Result, err_key: str | None = None,
         digits: int | None = None) -> None:
    """``d[key]``: the value of ``r`` with the digits its error supports (at most ``digits``,
    default ``r.dps``); ``d[err_key]`` (default ``key + "_error"``) the error of the decimal
    contract."""
    d[key], d[err_key or f"{key}_error"] = enclosing(r.value, r.error,
                                                     r.dps if digits is None else digits)


def _err(x: Any) -> str:
    """A diagnostic that is itself a size (a residual, a step): 3 significant digits."""
    import mpmath

    return str(mpmath.nstr(x, 3))


# --- numbers --------------------------------------------------------------------------------
@renders(Result)
def result(r: Result, head: dict[str, Any], units: dict[str, str] | None = None) -> Output:
    """A :class:`~riemann_tre.core.result.Result` (``F``, ``dphi``): its
    :meth:`~riemann_tre.core.result.Result.to_json` after ``head``."""
    return _out({**head, **r.to_json()}, units)


# --- periods, residues, monodromy -----------------------------------------------------------
@renders(Period)
def period(per: Period, head: dict[str, Any]) -> Output:
    """``cycle``, ``radius``, ``value`` and ``error``, ``check`` and ``check_error``,
    ``agree_digits``, ``consistent``, ``dps``."""
    d: dict[str, Any] = {**head, "cycle": per.cycle, "radius": per.radius}
    _put(d, "value", per.value, "error")
    _put(d, "check", per.check)
    d |= {"agree_digits": per.agreement.digits, "consistent": per.agreement.consistent,
          "dps": per.dps}
    return _out(d, hide=ABC)


@renders(PeriodBasis)
def basis(pb: PeriodBasis, head: dict[str, Any]) -> Output:
    """The periods of delta and sigma with one shared error, sigma's check by its route
    (``sigma_by_path`` or ``sigma_by_duplication``) and its agreement."""
    dl, sg = pb.delta, pb.sigma
    dps = pb.dps
    (pd, ps), err = enclosing_all([dl.value, sg.value.value], max(dl.error, sg.value.error), dps)
    pc, chk_err = enclosing(sg.check.value, sg.check.error, dps)
    d = {**head, "cycle": "basis", "value": {"delta": pd, "sigma": ps}, "error": err,
         "check": {f"sigma_by_{sg.check_route}": pc}, "check_error": chk_err,
         "agree_digits": sg.agreement.digits, "consistent": sg.agreement.consistent,
         "dps": dps}
    return _out(d, hide=ABC)


@renders(Residue)
def residue(res: Residue, head: dict[str, Any]) -> Output:
    """``at``, the point (``sheet`` or ``branch``), ``value``, ``exact``, ``error``, ``dps``."""
    value, err = enclosing(res.value.value, res.value.error, res.value.dps)
    d = {**head, "at": res.at, res.where[0]: res.where[1], "value": value, "exact": res.exact,
         "error": err, "dps": res.value.dps}
    return _out(d, hide=ABC)


@renders(Continuation)
def continuation(c: Continuation, head: dict[str, Any]) -> Output:
    """A u-loop: ``jump`` and ``error``, ``end_sheet``, then ``period``, ``difference``,
    ``log_return`` (outside ``|beta|``) or ``closed_form``, ``difference`` (inside), each with
    its error."""
    d: dict[str, Any] = {**head, "loop": "u", "radius": c.radius, "turns": c.turns}
    _put(d, "jump", c.jump, "error")
    d["end_sheet"] = c.end_sheet
    for key in ("period", "closed_form", "difference", "log_return"):
        r = getattr(c, key)
        if r is not None:
            _put(d, key, r)
    d["dps"] = c.jump.dps
    return _out(d, hide=ABC)


def c_loop(cl: Any, head: dict[str, Any], dps: int) -> Output:
    """A c-loop (:class:`~riemann_tre.integrals.monodromy.CLoop`): the integer matrix, its
    prediction, the residual and the largest step (3 digits: sizes, not values)."""
    d = {**head, "loop": "c", "matrix": cl.matrix, "predicted": cl.predicted,
         "residual": _err(cl.residual), "intersection_sigma_delta": cl.intersection_sigma_delta,
         "max_step": _err(cl.max_step), "dps": dps}
    return _out(d, hide=ABC)


# --- the effects ----------------------------------------------------------------------------
def _of(x: Any, dps: int) -> tuple[Any, Any]:
    """``(value, error)`` of a :class:`~riemann_tre.core.result.Result`; a bare number counts
    as good to ``dps`` significant digits (its error ``|x| 10^-dps``)."""
    if hasattr(x, "error"):
        return x.value, x.error
    return x, with_relative(0, x, dps)


def annotation_fields(ann: Any, dps: int) -> dict[str, Any]:
    """What the installed plug-ins say about a solution
    (:class:`~riemann_tre.effects.annotations.Annotation`, the ``annotation`` of
    :class:`~riemann_tre.api.results.Twist`, :class:`~riemann_tre.api.results.Flip` and
    :class:`~riemann_tre.api.results.MonsterFlip`), as JSON-ready fields: ``bounds`` (``name
    -> {"statement", "holds", "value", "value_error", "bound", "bound_error"}``, the numbers to
    12 digits with the errors of the decimal contract, a number of a plug-in counting as good
    to ``dps`` digits; always present), ``approx`` and ``approx_error`` (at most ``dps``
    digits) and ``approx_formula`` (only when a plug-in gives an approximation)."""
    import mpmath

    bounds: dict[str, Any] = {}
    for name, b in ann.bounds.items():
        entry: dict[str, Any] = {"statement": b.statement, "holds": b.holds}
        for k, v in (("value", b.value), ("bound", b.bound)):
            if isinstance(v, mpmath.mpf | mpmath.mpc) or hasattr(v, "error"):
                entry[k], entry[f"{k}_error"] = enclosing(*_of(v, dps), SHORT)
            else:
                entry[k] = v
        bounds[name] = entry
    fields: dict[str, Any] = {"bounds": bounds}
    if ann.approx is not None:
        fields["approx"], fields["approx_error"] = enclosing(*_of(ann.approx, dps), dps)
        fields["approx_formula"] = ann.approx_formula
    return fields


def _insert_before(d: dict[str, Any], key: str, new: str, value: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        if k == key:
            out[new] = value
        out[k] = v
    out.setdefault(new, value)
    return out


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


def _units(d: dict[str, Any], units: dict[str, str]) -> dict[str, str]:
    """``units`` and, when a plug-in gave an approximation, ``approx`` (and its error) in
    radians."""
    return {**units, "approx": RAD, "approx_error": RAD} if "approx" in d else units


@renders(Twist)
def twist(tw: Twist, head: dict[str, Any]) -> Output:
    """``epsilon``, ``u``, ``region``, the plug-ins' ``bounds`` and ``approx``, ``evidence``."""
    sol = tw.solution
    dps = sol.epsilon.dps
    d = {**head, **sol.to_json(dps)}
    ann = annotation_fields(tw.annotation, dps)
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
    return output(d, rows)


@renders(Flip)
def flip(fl: Flip, head: dict[str, Any]) -> Output:
    """``dphi`` and ``error``, ``turns``, ``L`` (the constant of the asymptote), ``dps`` and
    the plug-ins' ``approx``."""
    dps = fl.precession.dps
    d: dict[str, Any] = dict(head)
    _put(d, "dphi", fl.precession, "error")
    _put(d, "turns", fl.turns)
    if fl.log_constant is not None:
        _put(d, "L", fl.log_constant)
    d["dps"] = dps
    d = _annotated(d, annotation_fields(fl.annotation, dps), "error")
    return _out(d, _units(d, {"dphi": RAD, "error": RAD}), hide=HIDE)


@renders(MonsterFlip)
def monster(mf: MonsterFlip, head: dict[str, Any]) -> Output:
    """``epsilon`` and ``error``, ``region``, ``dps`` and the plug-ins' ``approx``."""
    eps = mf.solution.epsilon
    d: dict[str, Any] = dict(head)
    _put(d, "epsilon", eps, "error")
    d |= {"region": mf.solution.region, "dps": eps.dps}
    d = _annotated(d, annotation_fields(mf.annotation, eps.dps), "error")
    return _out(d, _units(d, {"epsilon": RAD, "error": RAD}), hide=HIDE)


@renders(HBound)
def hbound(hb: HBound, head: dict[str, Any]) -> Output:
    """``max_w``, ``u_w`` and ``where_w`` of each h-function, the bounds ``M``, ``bound_h1``,
    ``bound_h2``, the scan's method and whether each bound ``holds``."""
    d: dict[str, Any] = {**head, "dps": hb.scan.dps}
    for w, sup in hb.sups.items():
        _put(d, f"max_{w}", sup)
        _put(d, f"u_{w}", hb.locations[w])
        d[f"where_{w}"] = hb.scan.sup(w).where  # type: ignore[arg-type, union-attr]
    for key, r in (("M", hb.M), ("bound_h1", hb.bound_h1), ("bound_h2", hb.bound_h2)):
        _put(d, key, r)
    d["scan_method"] = hb.scan.method
    d["holds"] = hb.holds
    return _out(d, hide=HIDE)


# --- bodies ---------------------------------------------------------------------------------
def _frac(d: dict[str, Any], key: str, q: Any, dps: int) -> None:
    """The exact rational ``q`` at ``dps`` digits in ``d[key]``, the distance of that decimal
    from ``q`` (rounded up) in ``d[key + "_error"]``."""
    d[key], d[f"{key}_error"] = fraction_enclosing(Fraction(q), dps)


@renders(Body)
def body(b: Body, head: dict[str, Any], dps: int, axes: bool = False,
         motion: Any = None) -> Output:
    """``name``, ``a``, ``b``, ``ab`` (exact rationals at ``dps`` digits), ``physical``, the
    ``axes`` of the input moments (with ``axes``) and, for a body in a state, ``c``,
    ``regime`` and the ``period``, ``dphi``, ``dpsi`` of its ``motion``
    (:meth:`riemann_tre.api.body.Body.period`)."""
    d: dict[str, Any] = {**head, "name": b.name}
    for key, q in (("a", b.a), ("b", b.b), ("ab", b.ab)):
        _frac(d, key, q, dps)
    d["physical"] = b.physical
    units: dict[str, str] = {}
    if axes:
        d["axes"] = {"x": int(b.axes[0]), "y": int(b.axes[1]), "z": int(b.axes[2])}
    if b.c is not None:
        _frac(d, "c", b.c, dps)
        d["regime"] = b.regime
    if motion is not None:
        for key, r in (("period", motion.T), ("dphi", motion.dphi), ("dpsi", motion.dpsi)):
            _put(d, key, r, digits=dps)
        units = {"period": "s", "period_error": "s", "dphi": RAD, "dphi_error": RAD,
                 "dpsi": RAD, "dpsi_error": RAD}
    return _out(d, units)

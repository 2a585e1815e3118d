r"""A generic exact prover: decide identities, signs and limits with sympy, never by numerics.

Every decision is a :class:`Step` whose ``outcome`` is exactly one of

``"proven"``
    sympy established the statement exactly: a difference reduced to the integer ``0``,
    a derivative equals the integrand exactly, a limit was computed exactly, or a sign
    was established by sympy's assumption system (``is_positive`` etc.) on an exact
    expression.
``"not proven"``
    sympy exhibited a counter-example (a point of the stated domain where the claimed
    identity / inequality fails, evaluated from an exact expression) or an exact nonzero
    difference. The counter-example is given in ``details``.
``"undecided"``
    sympy could not decide. Numerical evidence (high-precision spot checks) is reported in
    ``details`` but never upgrades the outcome.

Domains are encoded exactly by rational parametrisations with *positive* sympy symbols
(:data:`p`, :data:`q`, :data:`s`, :data:`t`, :data:`w`, :data:`v`): for instance
:math:`x=p^2`, :math:`\beta=p^2-q^2` with :math:`p,q>0` is a bijection onto
:math:`\{x>\max(0,\beta)\}`; :math:`u=1/(1+t)`, :math:`t>0` is a bijection onto
:math:`0<u<1`. Proving an identity on such a parametrised superset of the stated domain
proves it on the domain. :func:`combine` aggregates steps into a :class:`Proof`.

The module imports only sympy and the standard library; it knows no paper statement (those
are in ``paper_checks``).

Examples
--------
>>> prove_equal(sp.sin(z) ** 2 + sp.cos(z) ** 2, 1).outcome
'proven'
>>> machin = prove_equal(4 * sp.atan(sp.Rational(1, 5)) - sp.atan(sp.Rational(1, 239)),
...                      sp.pi / 4, points=[{}])
>>> machin.outcome  # true, but simplify does not reduce it: numerics never upgrade
'undecided'
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import sympy as sp

__all__ = [
    "NOT_PROVEN",
    "OUTCOMES",
    "PROVEN",
    "SPOT_DPS",
    "SPOT_TOL",
    "UNDECIDED",
    "Proof",
    "Step",
    "apply_subs",
    "combine",
    "fmt_point",
    "p",
    "prove_equal",
    "prove_limit",
    "prove_sign",
    "q",
    "reduce_to_zero",
    "s",
    "sign_of",
    "spot_values",
    "t",
    "v",
    "w",
    "z",
]

PROVEN = "proven"
NOT_PROVEN = "not proven"
UNDECIDED = "undecided"
OUTCOMES = (PROVEN, NOT_PROVEN, UNDECIDED)

#: digits used for numerical spot checks / counter-example evaluation
SPOT_DPS = 50
#: a spot-check value larger than this (in absolute value) is a counter-example
SPOT_TOL = sp.Float("1e-30", SPOT_DPS)

#: positive symbols for exact parametrisations of domains
p, q, s, t, w, v = sp.symbols("p q s t w v", positive=True)
#: a real symbol for examples and generic use
z = sp.Symbol("z", real=True)


@dataclass(frozen=True)
class Step:
    """One elementary decision.

    Attributes
    ----------
    label : str
        What was decided, e.g. ``"dF/dx == f"``.
    outcome : str
        ``"proven"``, ``"not proven"`` or ``"undecided"``.
    details : str
        How: the reduction used, the counter-example, or the numerical evidence.
    expression : str
        The sympy expression that was reduced.
    """

    label: str
    outcome: str
    details: str
    expression: str


@dataclass(frozen=True)
class Proof:
    """Several steps aggregated by :func:`combine`.

    Attributes
    ----------
    outcome : str
        ``"not proven"`` if any step is, ``"proven"`` if all are, else ``"undecided"``.
    details : str
        One line ``[outcome] label: details`` per step, then the notes.
    expression : str
        The reduced expressions, one per line.
    """

    outcome: str
    details: str
    expression: str


def apply_subs(expr: sp.Expr, subs: Mapping[sp.Symbol, sp.Expr] | None) -> sp.Expr:
    """``expr`` with the exact parametrisation ``subs`` applied simultaneously."""
    expr = sp.sympify(expr)
    if subs:
        expr = expr.subs(dict(subs), simultaneous=True)
    return expr


def fmt_point(point: Mapping[sp.Symbol, sp.Expr]) -> str:
    """A point ``{symbol: value}`` as text, e.g. ``{p=3/5, q=1/7}``."""
    return "{" + ", ".join(f"{k}={val}" for k, val in point.items()) + "}"


def reduce_to_zero(expr: sp.Expr) -> tuple[sp.Expr, str]:
    """Try exact reductions of ``expr`` to ``0``.

    Returns the (possibly) reduced expression and a description of the method.  Only exact,
    assumption-respecting transformations are used (no ``force=True``).  The last strategy
    uses that a *real* expression ``E`` with ``exp(E) == 1`` vanishes.
    """
    expr = sp.sympify(expr)
    if expr == 0:
        return sp.Integer(0), "identically 0"
    best = expr
    strategies: list[tuple[str, Callable[[sp.Expr], sp.Expr]]] = [
        ("simplify", sp.simplify),
        ("expand_log + simplify", lambda e: sp.simplify(sp.expand_log(e, deep=True))),
        ("radsimp(together) + simplify", lambda e: sp.simplify(sp.radsimp(sp.together(e)))),
        ("trigsimp", sp.trigsimp),
    ]
    for how, func in strategies:
        try:
            red = func(best)
        except Exception:  # pragma: no cover - defensive: a sympy strategy may fail
            continue
        if red == 0:
            return sp.Integer(0), how
        if sp.count_ops(red) < sp.count_ops(best):
            best = red
    if best.has(sp.log) and best.is_real is True:
        try:
            if sp.simplify(sp.exp(best)) == 1:
                return sp.Integer(0), "E real and simplify(exp(E)) == 1, hence E = 0"
        except Exception:  # pragma: no cover
            pass
    return best, "no exact reduction to 0"


def spot_values(
    expr: sp.Expr, points: Sequence[Mapping[sp.Symbol, sp.Expr]], dps: int = SPOT_DPS
) -> list[tuple[Mapping[sp.Symbol, sp.Expr], sp.Expr]]:
    """``expr`` evaluated (``evalf`` at ``dps`` digits, from the exact expression) at each point."""
    out = []
    for pt in points:
        val = sp.N(sp.sympify(expr).subs(dict(pt)), dps)
        out.append((pt, val))
    return out


def prove_equal(
    lhs: sp.Expr,
    rhs: sp.Expr,
    *,
    subs: Mapping[sp.Symbol, sp.Expr] | None = None,
    points: Sequence[Mapping[sp.Symbol, sp.Expr]] = (),
    assumptions: str = "",
    label: str = "lhs == rhs",
) -> Step:
    """Decide ``lhs == rhs`` exactly.

    Parameters
    ----------
    lhs, rhs : sympy expressions
        The two sides; ``rhs`` is typically the claimed formula.
    subs : mapping, optional
        Exact parametrisation of the domain applied to ``lhs - rhs`` before reduction.
    points : sequence of mappings
        Exact points (in the variables left after ``subs``) for the numerical spot check.
    assumptions : str
        Human-readable statement of the domain / parametrisation.
    label : str
        Name of the sub-claim.

    Returns
    -------
    Step
        ``proven`` if ``lhs - rhs`` reduces to ``0``; ``not proven`` if it is nonzero at a
        spot point (counter-example); ``undecided`` otherwise.

    Examples
    --------
    >>> prove_equal(sp.log(z**2), 2 * sp.log(z), subs={z: t}).outcome  # z = t > 0
    'proven'
    >>> prove_equal(sp.exp(sp.pi * sp.sqrt(163)), 640320**3 + 744, points=[{}]).outcome
    'not proven'
    """
    diff = apply_subs(sp.sympify(lhs) - sp.sympify(rhs), subs)
    reduced, how = reduce_to_zero(diff)
    expr_str = f"{label}: ({sp.sympify(lhs)}) - ({sp.sympify(rhs)})"
    if subs:
        expr_str += f"  with {dict(subs)}"
    if reduced == 0:
        return Step(
            label, PROVEN, f"difference reduced to 0 exactly ({how}); {assumptions}", expr_str
        )
    vals = spot_values(diff, points)
    if reduced.is_zero is False:
        ce = "".join(
            f"; counter-example: at {fmt_point(pt)} lhs - rhs = {sp.N(val, 20)}"
            for pt, val in vals[:1]
        )
        return Step(
            label,
            NOT_PROVEN,
            f"difference is exactly nonzero (sympy: is_zero is False): {reduced}{ce}; "
            f"{assumptions}",
            expr_str,
        )
    for pt, val in vals:
        if abs(val) > SPOT_TOL:
            return Step(
                label,
                NOT_PROVEN,
                f"counter-example: at {fmt_point(pt)} the difference lhs - rhs = "
                f"{sp.N(val, 20)} (evalf, {SPOT_DPS} digits, from the exact expression) "
                f"is nonzero; reduced difference: {reduced}; {assumptions}",
                expr_str,
            )
    if vals:
        worst = max(abs(val) for _, val in vals)
        return Step(
            label,
            UNDECIDED,
            f"sympy did not reduce the difference to 0 (reduced form: {reduced}); numeric "
            f"evidence only (does not upgrade): max |lhs - rhs| = {sp.N(worst, 5)} at "
            f"{len(vals)} points, {SPOT_DPS} digits; {assumptions}",
            expr_str,
        )
    return Step(
        label,
        UNDECIDED,
        f"sympy did not reduce the difference to 0 ({reduced}); {assumptions}",
        expr_str,
    )


SIGN_PROPS: dict[str, tuple[str, Callable[[sp.Expr], bool]]] = {
    ">0": ("is_positive", lambda z: z > 0),
    "<0": ("is_negative", lambda z: z < 0),
    ">=0": ("is_nonnegative", lambda z: z >= 0),
    "<=0": ("is_nonpositive", lambda z: z <= 0),
}


def sign_of(expr: sp.Expr, relation: str) -> bool | None:
    """Exact sign decision by sympy's assumption system on several equivalent forms."""
    attr = SIGN_PROPS[relation][0]
    forms = [expr]
    try:
        forms.append(sp.simplify(expr))
        tog = sp.factor(sp.together(expr))
        forms.append(tog)
    except Exception:  # pragma: no cover
        tog = None
    for form in forms:
        res = getattr(form, attr)
        if res is not None:
            return bool(res)
    if tog is not None:
        num, den = sp.fraction(tog)
        sn = 1 if num.is_positive else (-1 if num.is_negative else 0)
        sd = 1 if den.is_positive else (-1 if den.is_negative else 0)
        if sn and sd:
            sign = sn * sd
            return {">0": sign > 0, "<0": sign < 0, ">=0": sign > 0, "<=0": sign < 0}[relation]
    return None


def prove_sign(
    expr: sp.Expr,
    relation: str,
    *,
    subs: Mapping[sp.Symbol, sp.Expr] | None = None,
    points: Sequence[Mapping[sp.Symbol, sp.Expr]] = (),
    assumptions: str = "",
    label: str = "sign",
) -> Step:
    """Decide ``expr <relation> 0`` (relation in ``>0, <0, >=0, <=0``) on a domain.

    ``proven`` when sympy's assumption system establishes the sign of the exact
    (parametrised) expression; ``not proven`` when an exact spot point violates it;
    ``undecided`` otherwise. The arguments are those of :func:`prove_equal`.

    Examples
    --------
    >>> prove_sign(1 + z**2, ">0").outcome
    'proven'
    >>> prove_sign(z - 1, ">0", points=[{z: 0}]).outcome
    'not proven'
    """
    e = apply_subs(expr, subs)
    expr_str = f"{label}: ({sp.sympify(expr)}) {relation}"
    if subs:
        expr_str += f"  with {dict(subs)}"
    decided = sign_of(e, relation)
    if decided is True:
        return Step(
            label, PROVEN, f"sympy established ({e}) {relation} exactly; {assumptions}", expr_str
        )
    test = SIGN_PROPS[relation][1]
    vals = spot_values(e, points)
    for pt, val in vals:
        if val.is_real and abs(val) > SPOT_TOL and not test(val):
            return Step(
                label,
                NOT_PROVEN,
                f"counter-example: at {fmt_point(pt)} the expression equals "
                f"{sp.N(val, 20)}, violating '{relation}'; {assumptions}",
                expr_str,
            )
    if decided is False:
        return Step(
            label,
            NOT_PROVEN,
            f"sympy's assumptions show ({e}) {relation} is false; {assumptions}",
            expr_str,
        )
    ev = ", ".join(f"{fmt_point(pt)} -> {sp.N(val, 8)}" for pt, val in vals)
    return Step(
        label,
        UNDECIDED,
        f"sign not established exactly; numeric evidence only: {ev}; {assumptions}",
        expr_str,
    )


def prove_limit(
    expr: sp.Expr,
    var: sp.Symbol,
    point: sp.Expr,
    direction: str,
    claimed: sp.Expr,
    *,
    assumptions: str = "",
    label: str = "limit",
) -> Step:
    """Compute ``limit(expr, var -> point, direction)`` exactly and compare with ``claimed``.

    Examples
    --------
    >>> prove_limit(sp.sin(z) / z, z, 0, "+", 1).outcome
    'proven'
    """
    try:
        lim = sp.limit(expr, var, point, direction)
    except Exception as exc:  # pragma: no cover
        return Step(label, UNDECIDED, f"sympy.limit failed: {exc}", str(expr))
    if lim.has(sp.Limit):
        return Step(label, UNDECIDED, f"sympy.limit returned unevaluated {lim}", str(expr))
    step = prove_equal(lim, claimed, assumptions=assumptions, label=label)
    return Step(
        label,
        step.outcome,
        f"sympy.limit({expr}, {var} -> {point}{direction}) = {lim}; " + step.details,
        f"limit of {expr} at {var} -> {point}{direction}, compared with {claimed}",
    )


def combine(steps: Sequence[Step], notes: str = "") -> Proof:
    """Aggregate sub-claims: any ``not proven`` wins, then ``undecided``, else ``proven``.

    Parameters
    ----------
    steps : sequence of Step
    notes : str, optional
        Appended to the details (e.g. a corrected statement found along the way).

    Returns
    -------
    Proof

    Examples
    --------
    >>> pr = combine([prove_equal(sp.sin(z) ** 2 + sp.cos(z) ** 2, 1, label="pythagoras")])
    >>> pr.outcome, pr.details
    ('proven', '[proven] pythagoras: difference reduced to 0 exactly (simplify); ')
    """
    outcomes = [st.outcome for st in steps]
    if NOT_PROVEN in outcomes:
        outcome = NOT_PROVEN
    elif all(o == PROVEN for o in outcomes):
        outcome = PROVEN
    else:
        outcome = UNDECIDED
    details = "\n".join(f"[{st.outcome}] {st.label}: {st.details}" for st in steps)
    if notes:
        details += "\n" + notes
    expression = "\n".join(st.expression for st in steps)
    return Proof(outcome, details, expression)


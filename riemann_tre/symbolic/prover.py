r"""Exact (sympy) checks of the closed-form identities of the tennis-racket paper.

Paper: P. Mardešić, L. Van Damme, G. J. Gutierrez Guillen, D. Sugny,
"Geometric Origin of the Tennis Racket Effect" (main text and supplement).

Every check is a function ``check_<name>()`` returning a :class:`SymbolicCheck` whose
``outcome`` is exactly one of

``"proven"``
    sympy established the statement exactly: a difference reduced to the integer ``0``,
    a derivative equals the integrand exactly, a limit was computed exactly, or a sign
    was established by sympy's assumption system (``is_positive`` etc.) on an exact
    expression.
``"not proven"``
    sympy exhibited a counter-example (a point of the stated domain where the claimed
    identity / inequality fails, evaluated from an exact expression) or an exact nonzero
    difference.  The counter-example is given in ``details``.
``"undecided"``
    sympy could not decide.  Numerical evidence (high-precision spot checks) is reported in
    ``details`` but never upgrades the outcome.

Parameters follow the paper: :math:`a>0`, :math:`0<b<1`, :math:`-b<c<a`,
:math:`\alpha=-a/b`, :math:`\beta=-c/b` and

.. math:: \omega=\frac1b\,\frac{1-bx}{\sqrt{x(x-\beta)(1-x)(x-\alpha)}}\,dx .

Domains are encoded exactly by rational parametrisations with *positive* sympy symbols
(for instance :math:`x=p^2`, :math:`\beta=p^2-q^2` with :math:`p,q>0` is a bijection onto
:math:`\{x>\max(0,\beta)\}`; :math:`u=1/(1+t)`, :math:`t>0` is a bijection onto
:math:`0<u<1`).  Proving an identity on such a parametrised superset of the stated domain
proves it on the domain.  Each check accepts the *claimed* expression as an optional
argument (defaulting to the formula printed in the paper), so that deliberately wrong
variants can be pushed through exactly the same machinery.

The module imports only sympy, mpmath and the standard library.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import mpmath
import sympy as sp

__all__ = [
    "ALL_CHECKS",
    "NOT_PROVEN",
    "OUTCOMES",
    "PROVEN",
    "UNDECIDED",
    "SymbolicCheck",
    "check_antiderivative",
    "check_change_of_variables",
    "check_dzhanibekov_g",
    "check_euler_reduction",
    "check_h1_intermediate_bound",
    "check_h2_majorant_integral",
    "check_h_prime_formula",
    "check_h_prime_t_bound",
    "check_k_series_leading_coefficient",
    "check_monster_flip_integral",
    "check_r_sign_equivalence",
    "check_residues_c0",
    "check_t_limit_and_monotone",
    "check_theorem1_upper_bound",
    "check_two_branch_identity",
    "k_series",
    "k_series_coefficients",
    "run_all",
]

PROVEN = "proven"
NOT_PROVEN = "not proven"
UNDECIDED = "undecided"
OUTCOMES = (PROVEN, NOT_PROVEN, UNDECIDED)

#: digits used for numerical spot checks / counter-example evaluation
_SPOT_DPS = 50
#: a spot-check value larger than this (in absolute value) is a counter-example
_SPOT_TOL = sp.Float("1e-30", _SPOT_DPS)


@dataclass(frozen=True)
class SymbolicCheck:
    """Result of one symbolic check.

    Attributes
    ----------
    name : str
        Short identifier, e.g. ``"two_branch_identity"``.
    statement : str
        The statement as printed in the paper, with its location.
    outcome : str
        ``"proven"``, ``"not proven"`` or ``"undecided"``.
    details : str
        What was done; for ``"not proven"`` the counter-example (and, where found, the
        corrected statement); for ``"undecided"`` the numerical evidence.
    expression : str
        The sympy expression(s) that were reduced.
    """

    name: str
    statement: str
    outcome: str
    details: str
    expression: str


@dataclass(frozen=True)
class _Step:
    """One elementary sub-claim of a check."""

    label: str
    outcome: str
    details: str
    expression: str


# ---------------------------------------------------------------------------------------
# symbols
# ---------------------------------------------------------------------------------------
a, b = sp.symbols("a b", positive=True)
c = sp.Symbol("c", real=True)
x = sp.Symbol("x", real=True)
u = sp.Symbol("u", real=True)
beta = sp.Symbol("beta", real=True)
psi, theta, eps = sp.symbols("psi theta epsilon", real=True)
# positive parametrisation symbols
p, q, s, t, w, v = sp.symbols("p q s t w v", positive=True)

ALPHA = -a / b
BETA = -c / b


def _omega_density(var: sp.Expr, alpha: sp.Expr = ALPHA, beta_: sp.Expr = BETA) -> sp.Expr:
    r"""Density of :math:`\omega` (paper Eq. (3)).

    :math:`(1/b)(1-bx)/\sqrt{x(x-\beta)(1-x)(x-\alpha)}`.
    """
    return (1 / b) * (1 - b * var) / sp.sqrt(var * (var - beta_) * (1 - var) * (var - alpha))


# ---------------------------------------------------------------------------------------
# generic machinery
# ---------------------------------------------------------------------------------------
def _apply(expr: sp.Expr, subs: Mapping[sp.Symbol, sp.Expr] | None) -> sp.Expr:
    expr = sp.sympify(expr)
    if subs:
        expr = expr.subs(dict(subs), simultaneous=True)
    return expr


def _fmt_point(point: Mapping[sp.Symbol, sp.Expr]) -> str:
    return "{" + ", ".join(f"{k}={val}" for k, val in point.items()) + "}"


def _reduce(expr: sp.Expr) -> tuple[sp.Expr, str]:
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


def _numeric_values(
    expr: sp.Expr, points: Sequence[Mapping[sp.Symbol, sp.Expr]], dps: int = _SPOT_DPS
) -> list[tuple[Mapping[sp.Symbol, sp.Expr], sp.Expr]]:
    out = []
    for pt in points:
        val = sp.N(sp.sympify(expr).subs(dict(pt)), dps)
        out.append((pt, val))
    return out


def _prove_equal(
    lhs: sp.Expr,
    rhs: sp.Expr,
    *,
    subs: Mapping[sp.Symbol, sp.Expr] | None = None,
    points: Sequence[Mapping[sp.Symbol, sp.Expr]] = (),
    assumptions: str = "",
    label: str = "lhs == rhs",
) -> _Step:
    """Decide ``lhs == rhs`` exactly.

    Parameters
    ----------
    lhs, rhs : sympy expressions
        The two sides; ``rhs`` is typically the claimed (printed) formula.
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
    _Step
        ``proven`` if ``lhs - rhs`` reduces to ``0``; ``not proven`` if it is nonzero at a
        spot point (counter-example); ``undecided`` otherwise.
    """
    diff = _apply(sp.sympify(lhs) - sp.sympify(rhs), subs)
    reduced, how = _reduce(diff)
    expr_str = f"{label}: ({sp.sympify(lhs)}) - ({sp.sympify(rhs)})"
    if subs:
        expr_str += f"  with {dict(subs)}"
    if reduced == 0:
        return _Step(
            label, PROVEN, f"difference reduced to 0 exactly ({how}); {assumptions}", expr_str
        )
    vals = _numeric_values(diff, points)
    if reduced.is_zero is False:
        ce = "".join(
            f"; counter-example: at {_fmt_point(pt)} lhs - rhs = {sp.N(val, 20)}"
            for pt, val in vals[:1]
        )
        return _Step(
            label,
            NOT_PROVEN,
            f"difference is exactly nonzero (sympy: is_zero is False): {reduced}{ce}; "
            f"{assumptions}",
            expr_str,
        )
    for pt, val in vals:
        if abs(val) > _SPOT_TOL:
            return _Step(
                label,
                NOT_PROVEN,
                f"counter-example: at {_fmt_point(pt)} the difference lhs - rhs = "
                f"{sp.N(val, 20)} (evalf, {_SPOT_DPS} digits, from the exact expression) "
                f"is nonzero; reduced difference: {reduced}; {assumptions}",
                expr_str,
            )
    if vals:
        worst = max(abs(val) for _, val in vals)
        return _Step(
            label,
            UNDECIDED,
            f"sympy did not reduce the difference to 0 (reduced form: {reduced}); numeric "
            f"evidence only (does not upgrade): max |lhs - rhs| = {sp.N(worst, 5)} at "
            f"{len(vals)} points, {_SPOT_DPS} digits; {assumptions}",
            expr_str,
        )
    return _Step(
        label,
        UNDECIDED,
        f"sympy did not reduce the difference to 0 ({reduced}); {assumptions}",
        expr_str,
    )


_SIGN_PROPS: dict[str, tuple[str, Callable[[sp.Expr], bool]]] = {
    ">0": ("is_positive", lambda z: z > 0),
    "<0": ("is_negative", lambda z: z < 0),
    ">=0": ("is_nonnegative", lambda z: z >= 0),
    "<=0": ("is_nonpositive", lambda z: z <= 0),
}


def _sign_of(expr: sp.Expr, relation: str) -> bool | None:
    """Exact sign decision by sympy's assumption system on several equivalent forms."""
    attr = _SIGN_PROPS[relation][0]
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


def _prove_sign(
    expr: sp.Expr,
    relation: str,
    *,
    subs: Mapping[sp.Symbol, sp.Expr] | None = None,
    points: Sequence[Mapping[sp.Symbol, sp.Expr]] = (),
    assumptions: str = "",
    label: str = "sign",
) -> _Step:
    """Decide ``expr <relation> 0`` (relation in ``>0, <0, >=0, <=0``) on a domain.

    ``proven`` when sympy's assumption system establishes the sign of the exact
    (parametrised) expression; ``not proven`` when an exact spot point violates it;
    ``undecided`` otherwise.
    """
    e = _apply(expr, subs)
    expr_str = f"{label}: ({sp.sympify(expr)}) {relation}"
    if subs:
        expr_str += f"  with {dict(subs)}"
    decided = _sign_of(e, relation)
    if decided is True:
        return _Step(
            label, PROVEN, f"sympy established ({e}) {relation} exactly; {assumptions}", expr_str
        )
    test = _SIGN_PROPS[relation][1]
    vals = _numeric_values(e, points)
    for pt, val in vals:
        if val.is_real and abs(val) > _SPOT_TOL and not test(val):
            return _Step(
                label,
                NOT_PROVEN,
                f"counter-example: at {_fmt_point(pt)} the expression equals "
                f"{sp.N(val, 20)}, violating '{relation}'; {assumptions}",
                expr_str,
            )
    if decided is False:
        return _Step(
            label,
            NOT_PROVEN,
            f"sympy's assumptions show ({e}) {relation} is false; {assumptions}",
            expr_str,
        )
    ev = ", ".join(f"{_fmt_point(pt)} -> {sp.N(val, 8)}" for pt, val in vals)
    return _Step(
        label,
        UNDECIDED,
        f"sign not established exactly; numeric evidence only: {ev}; {assumptions}",
        expr_str,
    )


def _prove_limit(
    expr: sp.Expr,
    var: sp.Symbol,
    point: sp.Expr,
    direction: str,
    claimed: sp.Expr,
    *,
    assumptions: str = "",
    label: str = "limit",
) -> _Step:
    """Compute ``limit(expr, var -> point, direction)`` exactly and compare with ``claimed``."""
    try:
        lim = sp.limit(expr, var, point, direction)
    except Exception as exc:  # pragma: no cover
        return _Step(label, UNDECIDED, f"sympy.limit failed: {exc}", str(expr))
    if lim.has(sp.Limit):
        return _Step(label, UNDECIDED, f"sympy.limit returned unevaluated {lim}", str(expr))
    step = _prove_equal(lim, claimed, assumptions=assumptions, label=label)
    return _Step(
        label,
        step.outcome,
        f"sympy.limit({expr}, {var} -> {point}{direction}) = {lim}; " + step.details,
        f"limit of {expr} at {var} -> {point}{direction}, compared with {claimed}",
    )


def _combine(name: str, statement: str, steps: Sequence[_Step], notes: str = "") -> SymbolicCheck:
    """Aggregate sub-claims: any ``not proven`` wins, then ``undecided``, else ``proven``."""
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
    return SymbolicCheck(name, statement, outcome, details, expression)


# common domain parametrisations -------------------------------------------------------
_PQ_TEXT = (
    "domain x > max(0, beta) encoded exactly by x = p**2, beta = p**2 - q**2 with p, q > 0 "
    "(p = sqrt(x), q = sqrt(x - beta)); beta of either sign"
)
_PQ_POINTS: list[dict[sp.Symbol, sp.Expr]] = [
    {p: sp.Rational(3, 5), q: sp.Rational(1, 7)},
    {p: sp.Rational(1, 3), q: sp.Rational(2, 3)},
    {p: sp.Rational(9, 10), q: sp.Rational(1, 2)},
]
_S_POINTS = [{s: sp.Rational(1, 3)}, {s: sp.Rational(4, 5)}, {s: sp.Rational(1, 10)}]
_T_POINTS = [{t: sp.Rational(1, 3)}, {t: sp.Integer(2)}, {t: sp.Rational(7, 2)}]


# ---------------------------------------------------------------------------------------
# 1. antiderivative
# ---------------------------------------------------------------------------------------
def check_antiderivative(antiderivative: sp.Expr | None = None) -> SymbolicCheck:
    r"""Antiderivative of the two-branch-point density (main text, heuristic proof).

    .. math:: \frac{d}{dx}\,2\ln\bigl(\sqrt x+\sqrt{x-\beta}\bigr)=\frac{1}{\sqrt{x(x-\beta)}},
              \qquad x>\max(0,\beta).

    Parameters
    ----------
    antiderivative : sympy expression in ``x`` and ``beta``, optional
        Claimed antiderivative; default is the paper's :math:`2\ln(\sqrt x+\sqrt{x-\beta})`.

    Notes
    -----
    Assumptions: ``beta`` real (either sign), ``x > max(0, beta)``; encoded by
    :math:`x=p^2`, :math:`\beta=p^2-q^2`, :math:`p,q>0`.
    """
    F = antiderivative if antiderivative is not None else 2 * sp.log(sp.sqrt(x) + sp.sqrt(x - beta))
    f = 1 / sp.sqrt(x * (x - beta))
    step = _prove_equal(
        sp.diff(F, x),
        f,
        subs={x: p**2, beta: p**2 - q**2},
        points=_PQ_POINTS,
        assumptions=_PQ_TEXT,
        label="dF/dx == 1/sqrt(x(x-beta))",
    )
    return _combine(
        "antiderivative",
        r"Main text (heuristic proof of Th. 1): \int_u^1 dx/\sqrt{x(x-\beta)} = "
        r"2\ln(\sqrt{x-\beta}+\sqrt{x})|_u^1, i.e. d/dx 2\ln(\sqrt x+\sqrt{x-\beta}) = "
        r"1/\sqrt{x(x-\beta)} for x > max(0, \beta).",
        [step],
    )


# ---------------------------------------------------------------------------------------
# 2. two-branch identity
# ---------------------------------------------------------------------------------------
def check_two_branch_identity(closed_form: sp.Expr | None = None) -> SymbolicCheck:
    r"""Two-branch identity (main text before Eq. (5); Sup. Sec. III).

    .. math:: \int_u^1\Bigl(\frac{1}{\sqrt{x(x-\beta)}}-\frac1x\Bigr)dx
              =2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-\beta/u}},\qquad |\beta|<u<1 .

    Proof by the fundamental theorem of calculus: (i) the derivative of
    :math:`A(x)=2\ln(\sqrt x+\sqrt{x-\beta})-\ln x` equals the integrand exactly on
    :math:`x>\max(0,\beta)` (which contains :math:`[u,1]`, the integrand being continuous
    there); (ii) :math:`A(1)-A(u)-\text{RHS}` reduces to 0 exactly.

    Parameters
    ----------
    closed_form : sympy expression in ``u`` and ``beta``, optional
        Claimed right-hand side (default: the printed one).
    """
    rhs = (
        closed_form
        if closed_form is not None
        else 2 * sp.log((1 + sp.sqrt(1 - beta)) / (1 + sp.sqrt(1 - beta / u)))
    )

    def A(X: sp.Expr) -> sp.Expr:
        return 2 * sp.log(sp.sqrt(X) + sp.sqrt(X - beta)) - sp.log(X)

    integrand = 1 / sp.sqrt(x * (x - beta)) - 1 / x
    st1 = _prove_equal(
        sp.diff(A(x), x),
        integrand,
        subs={x: p**2, beta: p**2 - q**2},
        points=_PQ_POINTS,
        assumptions=_PQ_TEXT,
        label="A'(x) == integrand (FTC)",
    )
    st2 = _prove_equal(
        A(sp.Integer(1)) - A(u),
        rhs,
        subs={u: p**2, beta: p**2 - q**2},
        points=_PQ_POINTS,
        assumptions="u > max(0, beta) (contains |beta| < u < 1, both signs of beta) encoded "
        "by u = p**2, beta = p**2 - q**2, p, q > 0",
        label="A(1) - A(u) == claimed closed form",
    )
    return _combine(
        "two_branch_identity",
        r"Main text (before Eq. (5)) and Sup. Sec. III: \int_u^1 (1/\sqrt{x(x-\beta)} - 1/x) dx"
        r" = 2\ln((1+\sqrt{1-\beta})/(1+\sqrt{1-\beta/u})) for |\beta| < u < 1.",
        [st1, st2],
    )


# ---------------------------------------------------------------------------------------
# 3. h2 majorant integral
# ---------------------------------------------------------------------------------------
def check_h2_majorant_integral(
    closed_form: sp.Expr | None = None, bound: sp.Expr | None = None
) -> SymbolicCheck:
    r"""Majorant of :math:`h_2` (Sup. Sec. III; also Sup. Sec. IV).

    .. math:: \int_u^1\frac{1-\sqrt{1-x}}{x\sqrt{1-x}}\,dx=2\ln\bigl(1+\sqrt{1-u}\bigr)
              \le 2\ln 2,\qquad 0<u<1 .

    Steps: :math:`A(x)=-2\ln(1+\sqrt{1-x})` has :math:`A'=` integrand on :math:`0<x<1`
    (:math:`x=1-s^2`); the integral is improper at :math:`x=1` (integrable
    :math:`(1-x)^{-1/2}`), so it equals :math:`\lim_{x\to1^-}A(x)-A(u)`; the closed form is
    strictly decreasing in :math:`u` (derivative :math:`<0`) with limit :math:`2\ln2` at
    :math:`u\to0^+`; and directly :math:`2-(1+\sqrt{1-u})>0` (``ln`` increasing).

    Parameters
    ----------
    closed_form : sympy expression in ``u``, optional
        Claimed value of the integral (default :math:`2\ln(1+\sqrt{1-u})`).
    bound : sympy expression, optional
        Claimed bound (default :math:`2\ln 2`).
    """
    rhs = closed_form if closed_form is not None else 2 * sp.log(1 + sp.sqrt(1 - u))
    bnd = bound if bound is not None else 2 * sp.log(2)
    A = -2 * sp.log(1 + sp.sqrt(1 - x))
    integrand = (1 - sp.sqrt(1 - x)) / (x * sp.sqrt(1 - x))
    s_text = "0 < x < 1 encoded by x = 1 - s**2, s > 0 (s = sqrt(1-x))"
    st1 = _prove_equal(
        sp.diff(A, x),
        integrand,
        subs={x: 1 - s**2},
        points=_S_POINTS,
        assumptions=s_text,
        label="A'(x) == integrand",
    )
    lim1 = sp.limit(A, x, 1, "-")
    st2 = _prove_equal(
        lim1 - A.subs(x, u),
        rhs,
        subs={u: 1 - s**2},
        points=_S_POINTS,
        assumptions=f"lim_(x->1-) A = {lim1} (sympy.limit); u = 1 - s**2, s > 0",
        label="lim_(x->1-) A(x) - A(u) == claimed closed form",
    )
    st3 = _prove_sign(
        sp.diff(rhs, u),
        "<0",
        subs={u: 1 - s**2},
        points=_S_POINTS,
        assumptions="u = 1 - s**2, s > 0",
        label="d/du closed form < 0 (monotone)",
    )
    st4 = _prove_limit(rhs, u, 0, "+", bnd, label="lim_(u->0+) closed form == bound")
    # direct: bound - closed form > 0 on 0<u<1 ; 0<u<1 <=> s = sqrt(1-u) = 1/(1+t), t > 0
    arg_bound = sp.exp(bnd / 2)  # ln increasing: compare the arguments of 2 ln(.)
    st5 = _prove_sign(
        arg_bound - (1 + sp.sqrt(1 - u)),
        ">0",
        subs={u: 1 - 1 / (1 + t) ** 2},
        points=_T_POINTS,
        assumptions="0 < u < 1 encoded by u = 1 - 1/(1+t)**2, t > 0; "
        "2 ln(1+sqrt(1-u)) < bound <=> 1+sqrt(1-u) < exp(bound/2)",
        label="closed form < bound on 0<u<1",
    )
    return _combine(
        "h2_majorant_integral",
        r"Sup. Sec. III (bound of h_2): \int_u^1 (1-\sqrt{1-x})/(x\sqrt{1-x}) dx = "
        r"[-2\ln(1+\sqrt{1-x})]_u^1 = 2\ln(1+\sqrt{1-u}) \le 2\ln 2 for 0<u<1.",
        [st1, st2, st3, st4, st5],
    )


# ---------------------------------------------------------------------------------------
# 4. h'(u)
# ---------------------------------------------------------------------------------------
def check_h_prime_formula(h_prime: sp.Expr | None = None) -> SymbolicCheck:
    r"""Derivative of :math:`h=\sqrt{ab}\,F+\ln u` (Sup. Sec. III).

    With :math:`F(u)=\int_u^1\omega`, the Leibniz rule gives :math:`F'(u)=-\omega(u)/du`,
    hence

    .. math:: h'(u)=\frac1u-\frac{1}{\sqrt{u(u+c/b)}}\frac{1-bu}{\sqrt{(1-u)(1+ub/a)}},
              \qquad \max(0,\beta)<u<1,

    using :math:`u-\alpha=(a/b)(1+ub/a)` and :math:`\sqrt{ab}/(b\sqrt{a/b})=1`.

    Parameters
    ----------
    h_prime : sympy expression in ``u, a, b, c``, optional
        Claimed derivative (default: the printed formula).

    Notes
    -----
    Assumptions: ``a, b > 0``, ``c`` real, ``max(0, beta) < u < 1``; encoded exactly by
    ``u = 1/(1+t)``, ``c = b (w - u)`` with ``t, w > 0`` (so ``u + c/b = w > 0``).
    """
    claimed = (
        h_prime
        if h_prime is not None
        else (1 / u - (1 - b * u) / (sp.sqrt(u * (u + c / b)) * sp.sqrt((1 - u) * (1 + u * b / a))))
    )
    h = sp.sqrt(a * b) * sp.Integral(_omega_density(x), (x, u, 1)) + sp.log(u)
    hp = sp.diff(h, u)  # Leibniz rule: exact, no integration performed
    step = _prove_equal(
        hp,
        claimed,
        subs={c: b * (w - 1 / (1 + t)), u: 1 / (1 + t)},
        points=[
            {
                a: sp.Rational(1254, 100),
                b: sp.Rational(6, 100),
                t: sp.Integer(3),
                w: sp.Rational(1, 5),
            },
            {a: sp.Integer(2), b: sp.Rational(1, 2), t: sp.Rational(1, 2), w: sp.Rational(3, 2)},
        ],
        assumptions="a, b > 0; u = 1/(1+t), c = b*(w - u), t, w > 0 (i.e. 0<u<1, u > beta)",
        label="d/du [sqrt(ab) F(u) + ln u] == claimed h'(u)",
    )
    return _combine(
        "h_prime_formula",
        r"Sup. Sec. III: h'_{a,b,c}(u) = 1/u - (1/\sqrt{u(u+c/b)}) (1-bu)/\sqrt{(1-u)(1+ub/a)},"
        r" h = \sqrt{ab}F + \ln u, F(u) = \int_u^1 \omega.",
        [step],
        notes=f"sympy Leibniz derivative: h'(u) = {hp}",
    )


# ---------------------------------------------------------------------------------------
# 5. t(u)
# ---------------------------------------------------------------------------------------
_T_FUNC = (1 / u) * (1 - (1 - u) ** sp.Rational(-1, 2))


def check_t_limit_and_monotone(
    t_func: sp.Expr | None = None, limit_value: sp.Expr | None = None
) -> SymbolicCheck:
    r"""Properties of :math:`t(u)=\frac1u\bigl(1-(1-u)^{-1/2}\bigr)` (Sup. Sec. III, Prop. 1).

    Claims: :math:`\lim_{u\to0^+}t(u)=-1/2` and :math:`t` is strictly decreasing on
    :math:`(0,1)`.  Exact sign argument: with :math:`s=\sqrt{1-u}\in(0,1)`,
    :math:`t=-1/(s(1+s))` and :math:`t'(u)=-(2s+1)/(2s^3(1+s)^2)<0`.

    Parameters
    ----------
    t_func : sympy expression in ``u``, optional
        Function to test (default the paper's :math:`t`).
    limit_value : sympy expression, optional
        Claimed limit at :math:`0^+` (default :math:`-1/2`).
    """
    tf = t_func if t_func is not None else _T_FUNC
    lim = limit_value if limit_value is not None else sp.Rational(-1, 2)
    st1 = _prove_limit(tf, u, 0, "+", lim, label="lim_(u->0+) t(u) == claimed")
    st2 = _prove_sign(
        sp.diff(tf, u),
        "<0",
        subs={u: 1 - s**2},
        points=_S_POINTS,
        assumptions="0 < u < 1 covered by u = 1 - s**2, s > 0",
        label="t'(u) < 0 (strictly decreasing)",
    )
    closed = sp.simplify(_apply(tf, {u: 1 - s**2}))
    return _combine(
        "t_limit_and_monotone",
        r"Sup. Sec. III, proof of Prop. 1: t(u) = (1/u)(1-(1-u)^{-1/2}) satisfies "
        r"lim_{u->0} t(u) = -1/2 and t is strictly decreasing (so t(u) < -1/2 on (0,1)).",
        [st1, st2],
        notes=f"with s = sqrt(1-u): t = {closed}",
    )


# ---------------------------------------------------------------------------------------
# 6. r(u) sign equivalence
# ---------------------------------------------------------------------------------------
def _r_func() -> sp.Expr:
    return 1 / u - 1 / (sp.sqrt(u * (u + q)) * sp.sqrt(1 - u))


def _normalise_condition(cond: sp.Basic) -> tuple[sp.Expr, bool]:
    """Return ``(L, strict)`` with the condition equivalent to ``L > 0`` / ``L >= 0``."""
    if isinstance(cond, (sp.StrictGreaterThan, sp.GreaterThan)):
        return sp.expand(cond.lhs - cond.rhs), isinstance(cond, sp.StrictGreaterThan)
    if isinstance(cond, (sp.StrictLessThan, sp.LessThan)):
        return sp.expand(cond.rhs - cond.lhs), isinstance(cond, sp.StrictLessThan)
    raise TypeError(f"unsupported condition {cond!r}")


def _holds(val: sp.Expr, strict: bool) -> bool | None:
    val = sp.simplify(val) if not val.is_Rational else val
    if val == 0:
        return not strict
    num = sp.N(val, _SPOT_DPS)
    if abs(num) < _SPOT_TOL:
        return None
    return bool(num > 0)


def check_r_sign_equivalence(claimed_condition: sp.Basic | None = None) -> SymbolicCheck:
    r"""Sign of :math:`r(u)=\frac1u-\frac{1}{\sqrt{u(u+q)}\sqrt{1-u}}`, :math:`q=|c/b|>0`.

    Printed (Sup. Sec. III, case :math:`c>0`):
    :math:`r(u)\le0\Leftrightarrow u^2+qu-q>0` on :math:`0<u<1`.

    Exact factorisation (proven here): with :math:`P=u(u+q)(1-u)`,

    .. math:: r(u)=-\frac{u^2+qu-q}{\sqrt P\,(\sqrt P+u)},

    the denominator being positive, so :math:`r\le0\Leftrightarrow u^2+qu-q\ge0` and
    :math:`r<0\Leftrightarrow u^2+qu-q>0`.  The printed strict inequality differs from the
    correct condition exactly at the root :math:`u_*=(\sqrt{q^2+4q}-q)/2\in(0,1)`, where
    :math:`r(u_*)=0`.

    Parameters
    ----------
    claimed_condition : sympy relational in ``u`` and ``q``, optional
        Condition claimed equivalent to :math:`r(u)\le0` (default: printed
        ``u**2 + q*u - q > 0``).
    """
    Q = u**2 + q * u - q
    claimed = claimed_condition if claimed_condition is not None else sp.StrictGreaterThan(Q, 0)
    r = _r_func()
    sqrtP = sp.sqrt(u * (u + q)) * sp.sqrt(1 - u)
    factor = 1 / (sqrtP * (sqrtP + u))
    dom = {u: 1 / (1 + t)}
    dom_text = "q > 0, 0 < u < 1 encoded by u = 1/(1+t), t > 0"
    pts = [{q: sp.Rational(1, 100), t: sp.Integer(3)}, {q: sp.Integer(2), t: sp.Rational(1, 2)}]
    st1 = _prove_equal(
        r,
        -Q * factor,
        subs=dom,
        points=pts,
        assumptions=dom_text,
        label="r(u) == -(u^2+qu-q)/(sqrtP (sqrtP+u))",
    )
    st2 = _prove_sign(
        factor, ">0", subs=dom, points=pts, assumptions=dom_text, label="1/(sqrtP (sqrtP+u)) > 0"
    )
    # correct condition: r <= 0  <=>  Q >= 0   (given st1, st2)
    L, strict = _normalise_condition(claimed)
    ratio = sp.simplify(L / Q)
    ustar = (sp.sqrt(q**2 + 4 * q) - q) / 2
    if ratio.free_symbols <= {q} and ratio.is_positive:
        if not strict:
            st3 = _Step(
                "claimed condition == (u^2+qu-q >= 0)",
                PROVEN,
                f"claimed L = ({ratio})*(u^2+qu-q) with positive factor and '>=': "
                "identical to the exact condition r <= 0 <=> u^2+qu-q >= 0",
                f"{claimed}",
            )
        else:
            # 0 < u* < 1: both sides non-negative, compare squares
            st_in = _prove_sign((q**2 + 4 * q) - q**2, ">0", label="u* > 0  <=> q^2+4q > q^2")
            st_in1 = _prove_sign(
                (2 + q) ** 2 - (q**2 + 4 * q), ">0", label="u* < 1  <=> (2+q)^2 > q^2+4q"
            )
            st_q0 = _prove_equal(Q.subs(u, ustar), 0, label="Q(u*) == 0")
            # r(u*) = -Q(u*) * factor(u*) = 0 by the proven factorisation (u* in (0,1))
            st_r0 = _prove_equal((-Q * factor).subs(u, ustar), 0, label="r(u*) == 0")
            ok = all(st.outcome == PROVEN for st in (st1, st_in, st_in1, st_r0, st_q0))
            qv = sp.Rational(1, 100)
            st3 = _Step(
                "claimed condition equivalent to r <= 0",
                NOT_PROVEN if ok else UNDECIDED,
                f"counter-example for every q > 0: at u* = {ustar} (in (0,1): {st_in.outcome},"
                f" {st_in1.outcome}) r(u*) = 0 ({st_r0.outcome}, via the factorisation) so "
                f"r(u*) <= 0 holds, but u*^2+q u*-q = 0 ({st_q0.outcome}) so the strict claim "
                f"'{claimed}' fails (e.g. q = {qv}: u* = {sp.radsimp(ustar.subs(q, qv))} = "
                f"{sp.N(ustar.subs(q, qv), 15)}, r(u*) = "
                f"{sp.N(r.subs({q: qv, u: ustar.subs(q, qv)}), 15)} numerically). "
                "Corrected statement: r(u) <= 0 <=> u^2+|c/b|u-|c/b| >= 0 "
                "(equivalently r(u) < 0 <=> u^2+|c/b|u-|c/b| > 0), i.e. "
                "r(u) <= 0 <=> u >= (sqrt(q^2+4q)-q)/2.",
                f"{claimed} vs r(u) <= 0 at u = {ustar}",
            )
    else:
        # generic comparison at exact points (roots of Q and of L, plus rationals)
        mismatch = None
        for qv in (sp.Rational(1, 100), sp.Rational(1, 3), sp.Integer(2)):
            cands = [sp.Rational(k, 10) for k in range(1, 10)]
            for poly in (Q.subs(q, qv), L.subs(q, qv)):
                try:
                    cands += [
                        rt for rt in sp.solve(poly, u) if rt.is_real and 0 < sp.N(rt, _SPOT_DPS) < 1
                    ]
                except Exception:  # pragma: no cover
                    pass
            for uv in cands:
                truth = _holds(Q.subs({q: qv, u: uv}), strict=False)
                got = _holds(L.subs({q: qv, u: uv}), strict=strict)
                if truth is not None and got is not None and truth != got:
                    mismatch = (qv, uv, truth, got)
                    break
            if mismatch:
                break
        if mismatch:
            qv, uv, truth, got = mismatch
            st3 = _Step(
                "claimed condition equivalent to r <= 0",
                NOT_PROVEN,
                f"counter-example: q = {qv}, u = {uv}: r(u) <= 0 is {truth} but the "
                f"claimed condition '{claimed}' is {got}. Exact condition: "
                "r(u) <= 0 <=> u^2+qu-q >= 0.",
                f"{claimed}",
            )
        else:
            st3 = _Step(
                "claimed condition equivalent to r <= 0",
                UNDECIDED,
                "no counter-example at the test points, but equivalence not established exactly",
                f"{claimed}",
            )
    return _combine(
        "r_sign_equivalence",
        r"Sup. Sec. III (proof of Prop. 1, case c>0): r(u) = 1/u - 1/(\sqrt{u(u+|c/b|)}"
        r"\sqrt{1-u}), r(u) \le 0 \Leftrightarrow u^2+|c/b|u-|c/b| > 0 (as printed), 0<u<1.",
        [st1, st2, st3],
    )


# ---------------------------------------------------------------------------------------
# 7. change of variables
# ---------------------------------------------------------------------------------------
def _eq2_integrand(ps: sp.Expr) -> sp.Expr:
    cc = sp.cos(ps) ** 2
    return (1 - b * cc) / sp.sqrt((a + b * cc) * (c + b * cc))


def check_change_of_variables(factor: sp.Expr | None = None) -> SymbolicCheck:
    r"""Eq. (2) -> Eq. (3) by :math:`x=\cos^2\psi` (main text).

    Claims: for :math:`\psi\in(0,\pi/2)`, :math:`|dx|=2\sqrt{x(1-x)}\,d\psi` and

    .. math:: \frac{1-b\cos^2\psi}{\sqrt{(a+b\cos^2\psi)(c+b\cos^2\psi)}}\,d\psi
              =\tfrac12\,\omega\big|_{x=\cos^2\psi}\ (\text{up to orientation}),

    the integrand of Eq. (2) is even in :math:`\psi`, and
    :math:`\cos^2(\pi/2-\epsilon)=\sin^2\epsilon`; hence
    :math:`\Delta\phi=2\int_0^{\pi/2-\epsilon}=2\cdot\tfrac12\int_{\sin^2\epsilon}^1\omega`.

    Parameters
    ----------
    factor : sympy expression, optional
        Claimed factor relating :math:`f\,d\psi` to :math:`\omega` (default ``1/2``).

    Notes
    -----
    Assumptions: ``a, b > 0``; :math:`\psi=\arctan t\in(0,\pi/2)`, ``t > 0``;
    ``c = b (w - cos^2 psi)``, ``w > 0`` (i.e. :math:`c+b\cos^2\psi>0`, oscillating or
    rotating trajectory with real integrand).
    """
    fac = factor if factor is not None else sp.Rational(1, 2)
    X = sp.cos(psi) ** 2
    Xt = 1 / (1 + t**2)  # cos(atan t)^2
    dom = {c: b * (w - Xt)}
    text = "a, b > 0; psi = atan(t), t > 0; c = b*(w - cos(psi)**2), w > 0"
    pts = [
        {
            a: sp.Rational(1254, 100),
            b: sp.Rational(6, 100),
            t: sp.Rational(1, 2),
            w: sp.Rational(1, 1000),
        },
        {a: sp.Integer(3), b: sp.Rational(1, 3), t: sp.Integer(2), w: sp.Rational(2, 5)},
    ]
    dxdpsi = sp.diff(X, psi)
    st1 = _prove_equal(
        (-dxdpsi).subs(psi, sp.atan(t)),
        (2 * sp.sqrt(x * (1 - x))).subs(x, Xt),
        points=_T_POINTS,
        assumptions="psi = atan(t), t > 0",
        label="|dx/dpsi| = -dx/dpsi == 2 sqrt(x(1-x)) on (0, pi/2)",
    )
    lhs = _eq2_integrand(psi).subs(psi, sp.atan(t))
    rhs = fac * (_omega_density(x) * 2 * sp.sqrt(x * (1 - x))).subs(x, Xt)
    st2 = _prove_equal(
        lhs,
        rhs,
        subs=dom,
        points=pts,
        assumptions=text,
        label="f(psi) == factor * omega(x)/dx * |dx/dpsi| at x = cos^2 psi",
    )
    st3 = _prove_equal(
        _eq2_integrand(-psi),
        _eq2_integrand(psi),
        assumptions="psi real",
        label="parity f(-psi) == f(psi)",
    )
    st4 = _prove_equal(
        sp.cos(sp.pi / 2 - eps) ** 2,
        sp.sin(eps) ** 2,
        assumptions="eps real",
        label="cos^2(pi/2 - eps) == sin^2 eps",
    )
    st5 = _prove_equal(2 * fac, 1, label="2 * factor == 1 (Delta phi = int_{sin^2 eps}^1 omega)")
    return _combine(
        "change_of_variables",
        r"Main text, Eqs. (2)-(3): with x = cos^2\psi, (1-b cos^2\psi)/\sqrt{(a+b cos^2\psi)"
        r"(c+b cos^2\psi)} d\psi = \omega/2 up to sign (|dx| = 2\sqrt{x(1-x)} d\psi), so "
        r"\int_{-\pi/2+\epsilon}^{\pi/2-\epsilon} (...) d\psi = \int_{\sin^2\epsilon}^1 \omega.",
        [st1, st2, st3, st4, st5],
    )


# ---------------------------------------------------------------------------------------
# 8. Dzhanibekov g(c)
# ---------------------------------------------------------------------------------------
def check_dzhanibekov_g(closed_form: sp.Expr | None = None) -> SymbolicCheck:
    r"""Dzhanibekov integral (Sup. Sec. IV).

    .. math:: g(c)=\int_0^1\frac{dx}{\sqrt{x(x-\beta)}}
              =2\ln\frac{\sqrt b+\sqrt{b+c}}{\sqrt c},\qquad c>0\ (\beta=-c/b<0).

    The integral is improper at 0 (integrable :math:`x^{-1/2}`); with
    :math:`A=2\ln(\sqrt x+\sqrt{x-\beta})` (derivative checked exactly for ``x > 0``),
    :math:`g=A(1)-\lim_{x\to0^+}A(x)`.

    Parameters
    ----------
    closed_form : sympy expression in ``b, c``, optional
        Claimed value (default: printed formula).
    """
    cp = sp.Symbol("c", positive=True)
    rhs = (
        closed_form
        if closed_form is not None
        else 2 * sp.log((sp.sqrt(b) + sp.sqrt(b + c)) / sp.sqrt(c))
    )
    rhs = rhs.subs(c, cp)
    xp = sp.Symbol("x", positive=True)
    bet = -cp / b
    A = 2 * sp.log(sp.sqrt(xp) + sp.sqrt(xp - bet))
    pts = [
        {b: sp.Rational(972, 10000), cp: sp.Rational(1, 1000), xp: sp.Rational(1, 3)},
        {b: sp.Rational(1, 2), cp: sp.Integer(2), xp: sp.Rational(4, 5)},
    ]
    st1 = _prove_equal(
        sp.diff(A, xp),
        1 / sp.sqrt(xp * (xp - bet)),
        points=pts,
        assumptions="b, c, x > 0",
        label="A'(x) == 1/sqrt(x(x-beta))",
    )
    lim0 = sp.limit(A, xp, 0, "+")
    st2 = _prove_equal(
        A.subs(xp, 1) - lim0,
        rhs,
        points=[{k: v for k, v in pt.items() if k != xp} for pt in pts],
        assumptions=f"b, c > 0; lim_(x->0+) A = {lim0} (sympy.limit)",
        label="A(1) - A(0+) == claimed g(c)",
    )
    return _combine(
        "dzhanibekov_g",
        r"Sup. Sec. IV: g(c) = \int_0^1 dx/\sqrt{x(x-\beta)} = 2\ln((\sqrt b+\sqrt{b+c})/"
        r"\sqrt c) for c > 0.",
        [st1, st2],
    )


# ---------------------------------------------------------------------------------------
# 9. Monster flip
# ---------------------------------------------------------------------------------------
def check_monster_flip_integral(closed_form: sp.Expr | None = None) -> SymbolicCheck:
    r"""Monster-flip two-branch integral (Sup. Sec. V).

    .. math:: \int_0^u\frac{dx}{\sqrt{x(x-\beta)}}
              =2\ln\Bigl(\sqrt{1+u/|\beta|}+\sqrt{u/|\beta|}\Bigr),\qquad \beta<0,\ u>0 .

    Parameters
    ----------
    closed_form : sympy expression in ``u`` and ``s`` (:math:`s=|\beta|`), optional
        Claimed value (default: printed formula).
    """
    rhs = (
        closed_form if closed_form is not None else 2 * sp.log(sp.sqrt(1 + u / s) + sp.sqrt(u / s))
    )
    xp = sp.Symbol("x", positive=True)
    A = 2 * sp.log(sp.sqrt(xp) + sp.sqrt(xp + s))  # beta = -s
    pts = [
        {s: sp.Rational(1, 60), xp: sp.Rational(1, 3)},
        {s: sp.Integer(2), xp: sp.Rational(1, 7)},
    ]
    st1 = _prove_equal(
        sp.diff(A, xp),
        1 / sp.sqrt(xp * (xp + s)),
        points=pts,
        assumptions="beta = -s, s > 0, x > 0",
        label="A'(x) == 1/sqrt(x(x-beta))",
    )
    lim0 = sp.limit(A, xp, 0, "+")
    st2 = _prove_equal(
        A.subs(xp, w) - lim0,
        rhs.subs(u, w),
        points=[
            {s: sp.Rational(1, 60), w: sp.Rational(1, 3)},
            {s: sp.Integer(2), w: sp.Rational(9, 10)},
        ],
        assumptions=f"beta = -s, s > 0, u = w > 0; lim_(x->0+) A = {lim0}",
        label="A(u) - A(0+) == claimed closed form",
    )
    return _combine(
        "monster_flip_integral",
        r"Sup. Sec. V: \int_0^u dx/\sqrt{x(x-\beta)} = 2\ln(\sqrt{1+u/|\beta|}+\sqrt{u/|\beta|})"
        r" for \beta < 0 (c > 0).",
        [st1, st2],
    )


# ---------------------------------------------------------------------------------------
# 10. residues for c = 0
# ---------------------------------------------------------------------------------------
def _residues_c0() -> dict[str, sp.Expr]:
    r"""Exact residues of :math:`\omega|_{c=0}` on the curve :math:`y^2=(1-x)(x-\alpha)`.

    ``omega = (1/b)(1-bx) dx/(x y)``.  Over ``x = 0``: ``y = ±sqrt(a/b)``.  Over ``x = inf``
    (``x = 1/t``): ``y = sigma*i*x*sqrt((1-1/x)(1-alpha/x))``, ``sigma = ±1``.
    """
    y0 = sp.sqrt((1 - x) * (x - ALPHA))  # principal branch, positive at x = 0
    om0 = (1 / b) * (1 - b * x) / (x * y0)
    res = {"x=0, y>0": sp.residue(om0, x, 0), "x=0, y<0": sp.residue(-om0, x, 0)}
    tt = sp.Symbol("t_inf")
    for sigma, key in ((1, "x=inf, y~+ix"), (-1, "x=inf, y~-ix")):
        X = 1 / tt
        y = sigma * sp.I * X * sp.sqrt((1 - tt) * (1 - ALPHA * tt))
        pulled = (1 / b) * (1 - b * X) / (X * y) * sp.diff(X, tt)
        res[key] = sp.residue(sp.together(pulled), tt, 0)
    return res


def check_residues_c0(residue_at_zero: sp.Expr | None = None) -> SymbolicCheck:
    r"""Residues of :math:`\omega` at the pole created for :math:`c=0` (main text).

    For :math:`c=0` (:math:`\beta=0`), :math:`\omega=\frac1b\frac{(1-bx)\,dx}{x\,y}` on the
    genus-0 curve :math:`y^2=(1-x)(x-\alpha)`.  Claims checked:

    * :math:`\operatorname{Res}_{x=0}\omega=1/\sqrt{ab}` on the sheet :math:`y(0)>0`
      (and :math:`-1/\sqrt{ab}` on the other);
    * over :math:`x=\infty` the two points have :math:`y\sim\sigma i x`, and
      :math:`\operatorname{Res}=-\sigma i` (computed with :math:`x=1/t`:
      :math:`\omega=-(t-b)\,dt/(b\,\sigma i\,t\sqrt{(1-t)(1-\alpha t)})`), i.e. the residues
      at infinity are :math:`\mp i`, independent of :math:`a,b`;
    * the sum of all four residues on the compact curve is 0.

    Parameters
    ----------
    residue_at_zero : sympy expression, optional
        Claimed residue at ``x = 0`` on the sheet ``y(0) > 0`` (default ``1/sqrt(ab)``).
    """
    claimed0 = residue_at_zero if residue_at_zero is not None else 1 / sp.sqrt(a * b)
    res = _residues_c0()
    pts = [{a: sp.Rational(1254, 100), b: sp.Rational(6, 100)}]
    st1 = _prove_equal(
        res["x=0, y>0"],
        claimed0,
        points=pts,
        assumptions="a, b > 0",
        label="Res_(x=0, y(0)>0) omega == claimed",
    )
    st2 = _prove_equal(
        res["x=0, y<0"],
        -claimed0,
        points=pts,
        assumptions="a, b > 0",
        label="Res_(x=0, y(0)<0) omega == -claimed",
    )
    st3 = _prove_equal(
        res["x=inf, y~+ix"],
        -sp.I,
        points=pts,
        assumptions="a, b > 0",
        label="Res at infinity (y ~ +i x) == -i",
    )
    st4 = _prove_equal(
        res["x=inf, y~-ix"],
        sp.I,
        points=pts,
        assumptions="a, b > 0",
        label="Res at infinity (y ~ -i x) == +i",
    )
    st5 = _prove_equal(
        sum(res.values()),
        0,
        points=pts,
        assumptions="a, b > 0",
        label="sum of the 4 residues on the compact curve == 0",
    )
    # branch / sheet bookkeeping, numerically (information only)
    with mpmath.workdps(30):
        av, bv = mpmath.mpf("12.54"), mpmath.mpf("0.06")
        al = -av / bv

        def y_plus(z: mpmath.mpc) -> mpmath.mpc:
            return 1j * z * mpmath.sqrt(1 - 1 / z) * mpmath.sqrt(1 - al / z)

        lower = y_plus(mpmath.mpc("0.5", "-1e-25"))
        upper = y_plus(mpmath.mpc("0.5", "1e-25"))
        exact = mpmath.sqrt((1 - mpmath.mpf("0.5")) * (mpmath.mpf("0.5") - al))
        R = 2 * abs(al)

        def integrand(th: mpmath.mpf) -> mpmath.mpc:
            z = R * mpmath.expj(th)
            return (1 / bv) * (1 - bv * z) / (z * y_plus(z)) * z  # dz = i z dth

        circ = mpmath.quad(
            integrand, [0, mpmath.pi / 2, mpmath.pi, 3 * mpmath.pi / 2, 2 * mpmath.pi]
        ) / (2 * mpmath.pi)
    notes = (
        "Exact residues: " + "; ".join(f"{k}: {val}" for k, val in res.items()) + ".\n"
        "Sheet bookkeeping (numeric, a=12.54, b=0.06): the branch y_+ = i x sqrt(1-1/x) "
        "sqrt(1-alpha/x), holomorphic on C minus [alpha,1] with y_+ ~ +i x at infinity, has "
        f"boundary value y_+(0.5 - i0) = {mpmath.nstr(lower, 12)} = +sqrt((1-x)(x-alpha)) = "
        f"{mpmath.nstr(exact, 12)} on the lower edge and {mpmath.nstr(upper, 12)} on the "
        "upper edge. Hence, with the cut from alpha to 1 pushed into the upper half plane, "
        "the sheet containing (0, +sqrt(a/b)) contains infinity_+ (y ~ +i x): sum of its "
        "residues = 1/sqrt(ab) - i (= 1/sqrt(ab) + i if the cut is pushed into the lower "
        "half plane); it is not 0 because the sheet is not compact (the jump across the cut "
        "carries the rest). Over both sheets (the compact curve) the sum is exactly 0. "
        f"Check: (1/2 pi i) * contour integral of omega on |x| = {mpmath.nstr(R, 6)} with "
        f"y_+ = {mpmath.nstr(circ, 15)} (expected -Res_inf = +i). Note: the residue of "
        "omega at infinity is +-i, not -+1/sqrt(ab); the 'pole at infinity' argument of the "
        "heuristic proof applies to dx/x (residues 1 at 0 and -1 at infinity)."
    )
    return _combine(
        "residues_c0",
        r"Main text: for c = 0 the branch points \beta and 0 merge into a pole of \omega; "
        r"Res_{x=0} \omega = 1/\sqrt{ab} on the sheet where \sqrt{(1-x)(x-\alpha)} > 0 at x = 0;"
        r" residues over x = \infty and their sum.",
        [st1, st2, st3, st4, st5],
        notes=notes,
    )


# ---------------------------------------------------------------------------------------
# 11. k-series
# ---------------------------------------------------------------------------------------
def _central(n: int) -> sp.Rational:
    """:math:`\\binom{2n}{n}/4^n`, the coefficients of :math:`(1-z)^{-1/2}`."""
    return sp.Rational(sp.binomial(2 * n, n), 4**n)


def _g_coefficients(n_terms: int) -> list[sp.Expr]:
    r"""Coefficients :math:`g_n` of :math:`x^n` in :math:`(1-bx)/(b\sqrt{(1-x)(x-\alpha)})`.

    Uses :math:`\sqrt{(1-x)(x-\alpha)}=\sqrt{a/b}\sqrt{1-x}\sqrt{1+bx/a}` (positive at 0):
    :math:`g_n=(e_n-b\,e_{n-1})/\sqrt{ab}`, :math:`e_n=\sum_k C_{n-k}C_k(-b/a)^k`.
    """
    e = [
        sp.Add(*[_central(n - k) * _central(k) * (-b / a) ** k for k in range(n + 1)])
        for n in range(n_terms)
    ]
    return [sp.expand((e[n] - (b * e[n - 1] if n else 0)) / sp.sqrt(a * b)) for n in range(n_terms)]


def k_series_coefficients(n_terms: int) -> list[sp.Expr]:
    r"""Exact coefficients of :math:`\beta^n` in :math:`k(\beta)=\operatorname{Res}_{x=0}\omega`.

    On the annulus :math:`|\beta|<|x|<\min(1,|\alpha|)`,
    :math:`\omega=\frac1b\frac{(1-bx)\,dx}{x\sqrt{1-\beta/x}\sqrt{(1-x)(x-\alpha)}}` and

    .. math:: k(\beta)=\sum_{n\ge0}\binom{2n}{n}\Bigl(\frac\beta4\Bigr)^n g_n ,

    where :math:`g_n` is the coefficient of :math:`x^n` in
    :math:`(1-bx)/(b\sqrt{(1-x)(x-\alpha)})` (branch positive at 0).  Main text / Sup.
    Sec. III (:math:`k_{a,b,c}=\frac1{2\pi i}\int_\delta\omega`).

    Parameters
    ----------
    n_terms : int
        Number of coefficients (``n = 0 .. n_terms-1``).

    Returns
    -------
    list of sympy.Expr
        ``[binom(2n,n)/4**n * g_n(a, b) for n in range(n_terms)]`` in the module symbols
        ``a, b`` (positive).
    """
    if n_terms < 0:
        raise ValueError("n_terms must be >= 0")
    g = _g_coefficients(n_terms)
    return [sp.expand(_central(n) * g[n]) for n in range(n_terms)]


def k_series(
    a: float | str | mpmath.mpf,
    b: float | str | mpmath.mpf,
    c: float | str | mpmath.mpf,
    n_terms: int,
    dps: int = 30,
) -> mpmath.mpf:
    r"""Partial sum :math:`\sum_{n<N}\binom{2n}{n}(\beta/4)^n g_n` at ``dps`` digits.

    Parameters
    ----------
    a, b, c : number or str
        Body parameters (``a > 0``, ``0 < b < 1``, ``-b < c < a``); strings are parsed by
        mpmath at full precision.
    n_terms : int
        Number of terms :math:`N`.
    dps : int
        Decimal digits (local ``mpmath.workdps``; the global precision is not touched).

    Returns
    -------
    mpmath.mpf
        The partial sum (the series converges for :math:`|\beta|<\min(1,|\alpha|)`).

    Raises
    ------
    ValueError
        If :math:`|\beta|\ge\min(1,|\alpha|)` (no annulus / divergent series).
    """
    with mpmath.workdps(dps + 15):
        A, B, C = mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(c)
        bet = -C / B
        alp = -A / B
        if not abs(bet) < min(mpmath.mpf(1), abs(alp)):
            raise ValueError("k-series needs |beta| < min(1, |alpha|)")
        cen = [mpmath.mpf(1)]
        for j in range(1, n_terms + 1):
            cen.append(cen[-1] * (2 * j - 1) / (2 * j))
        ratio = -B / A
        pw = [mpmath.mpf(1)]
        for _ in range(1, n_terms + 1):
            pw.append(pw[-1] * ratio)
        e = [mpmath.fsum(cen[n - k] * cen[k] * pw[k] for k in range(n + 1)) for n in range(n_terms)]
        norm = 1 / mpmath.sqrt(A * B)
        total = mpmath.mpf(0)
        bpow = mpmath.mpf(1)
        for n in range(n_terms):
            g_n = (e[n] - (B * e[n - 1] if n else 0)) * norm
            total += cen[n] * bpow * g_n
            bpow *= bet  # cen[n] = binom(2n,n)/4**n already holds the 4**-n
    with mpmath.workdps(dps):
        return +total


def check_k_series_leading_coefficient(coefficient0: sp.Expr | None = None) -> SymbolicCheck:
    r"""Leading coefficient of the k-series: :math:`k(0)=1/\sqrt{ab}` (main text, Sup. III).

    Also verified exactly: the closed-form :math:`g_n` (``n <= 3``) agree with sympy's series
    of :math:`(1-bx)/(b\sqrt{(1-x)(x-\alpha)})`; the binomial coefficients of
    :math:`(1-z)^{-1/2}` are :math:`\binom{2n}{n}/4^n` (``n <= 5``); the :math:`x^{-1}`
    coefficient of the truncated Laurent product equals the truncated k-series (order 3);
    coefficient 0 coincides with the residue of check ``residues_c0``.

    Parameters
    ----------
    coefficient0 : sympy expression, optional
        Claimed coefficient of :math:`\beta^0` (default ``1/sqrt(ab)``).
    """
    claimed = coefficient0 if coefficient0 is not None else 1 / sp.sqrt(a * b)
    coeffs = k_series_coefficients(4)
    pts = [{a: sp.Rational(1254, 100), b: sp.Rational(6, 100)}]
    steps = [
        _prove_equal(
            coeffs[0],
            claimed,
            points=pts,
            assumptions="a, b > 0",
            label="coefficient of beta^0 == claimed",
        )
    ]
    G = (1 - b * x) / (b * sp.sqrt((1 - x) * (x - ALPHA)))
    ser = sp.series(G, x, 0, 4).removeO()
    g = _g_coefficients(4)
    for n in range(4):
        steps.append(
            _prove_equal(
                ser.coeff(x, n),
                g[n],
                points=pts,
                assumptions="a, b > 0",
                label=f"g_{n} closed form == sympy series coefficient",
            )
        )
    z = sp.Symbol("z")
    ser_z = sp.series((1 - z) ** sp.Rational(-1, 2), z, 0, 6).removeO()
    steps.append(
        _prove_equal(
            sp.Add(*[(ser_z.coeff(z, n) - _central(n)) ** 2 for n in range(6)]),
            0,
            label="(1-z)^(-1/2) coefficients == binom(2n,n)/4^n, n <= 5",
        )
    )
    S1 = sp.Add(*[_central(n) * beta**n * x ** (-n) for n in range(4)])
    S2 = sp.Add(*[g[m] * x**m for m in range(4)])
    lead = sp.expand(S1 * S2).coeff(x, 0)
    steps.append(
        _prove_equal(
            lead,
            sp.Add(*[coeffs[n] * beta**n for n in range(4)]),
            label="x^-1 coefficient of truncated Laurent product == k partial",
        )
    )
    with mpmath.workdps(25):
        ks = k_series("12.54", "0.06", "1e-3", 30, 25)
        inv_sqrt_ab = 1 / mpmath.sqrt(mpmath.mpf("12.54") * mpmath.mpf("0.06"))
    notes = (
        f"k_series_coefficients(4) = {coeffs}\n"
        f"numeric: k_series(12.54, 0.06, 1e-3, 30 terms) = {mpmath.nstr(ks, 20)} "
        f"(1/sqrt(ab) = {mpmath.nstr(inv_sqrt_ab, 20)})"
    )
    return _combine(
        "k_series_leading_coefficient",
        r"Main text / Sup. Sec. III: k(\beta) = Res_{x=0} \omega (Laurent series on "
        r"|\beta|<|x|<min(1,|\alpha|)) = \sum_n binom(2n,n)(\beta/4)^n g_n; k(0) = 1/\sqrt{ab}.",
        steps,
        notes=notes,
    )


# ---------------------------------------------------------------------------------------
# 12. Euler's system -> Eq. (1)
# ---------------------------------------------------------------------------------------
def check_euler_reduction(
    dpsi_dphi: sp.Expr | None = None,
    c_formula: sp.Expr | None = None,
    dpsi_dphi_squared: sp.Expr | None = None,
) -> SymbolicCheck:
    r"""Eq. (1) from Euler's system (Sup. Sec. II).

    From :math:`\dot\phi=J(\sin^2\psi/I_y+\cos^2\psi/I_x)`,
    :math:`\dot\psi=J(1/I_z-\sin^2\psi/I_y-\cos^2\psi/I_x)\cos\theta`,
    :math:`a=I_y/I_z-1`, :math:`b=1-I_y/I_x`, :math:`c=2I_yH/J^2-1`,
    :math:`H=\sum_k J_k^2/(2I_k)`, :math:`J_x=-J\sin\theta\cos\psi`,
    :math:`J_y=J\sin\theta\sin\psi`, :math:`J_z=J\cos\theta`:

    * :math:`d\psi/d\phi=\dot\psi/\dot\phi=(a+b\cos^2\psi)\cos\theta/(1-b\cos^2\psi)`;
    * :math:`c=a-\sin^2\theta(a+b\cos^2\psi)`, hence
      :math:`\cos^2\theta=(c+b\cos^2\psi)/(a+b\cos^2\psi)`;
    * :math:`(d\psi/d\phi)^2=(a+b\cos^2\psi)(c+b\cos^2\psi)/(1-b\cos^2\psi)^2`;
    * consistency: with :math:`\dot\theta=J(1/I_y-1/I_x)\sin\theta\sin\psi\cos\psi`,
      :math:`dc/dt=0` along the flow.

    Parameters
    ----------
    dpsi_dphi, c_formula, dpsi_dphi_squared : sympy expressions, optional
        Claimed formulas in ``a, b, c, theta, psi`` (module symbols; default: printed).
    """
    Ix, Iy, Iz, J = sp.symbols("I_x I_y I_z J", positive=True)
    C2 = sp.cos(psi) ** 2
    claimed1 = dpsi_dphi if dpsi_dphi is not None else (a + b * C2) * sp.cos(theta) / (1 - b * C2)
    claimed2 = c_formula if c_formula is not None else a - sp.sin(theta) ** 2 * (a + b * C2)
    claimed3 = (
        dpsi_dphi_squared
        if dpsi_dphi_squared is not None
        else ((a + b * C2) * (c + b * C2) / (1 - b * C2) ** 2)
    )
    phys = {a: Iy / Iz - 1, b: 1 - Iy / Ix}
    thdot = J * (1 / Iy - 1 / Ix) * sp.sin(theta) * sp.sin(psi) * sp.cos(psi)
    phidot = J * (sp.sin(psi) ** 2 / Iy + sp.cos(psi) ** 2 / Ix)
    psidot = J * (1 / Iz - sp.sin(psi) ** 2 / Iy - sp.cos(psi) ** 2 / Ix) * sp.cos(theta)
    Jx = -J * sp.sin(theta) * sp.cos(psi)
    Jy = J * sp.sin(theta) * sp.sin(psi)
    Jz = J * sp.cos(theta)
    H = Jx**2 / (2 * Ix) + Jy**2 / (2 * Iy) + Jz**2 / (2 * Iz)
    c_phys = 2 * Iy * H / J**2 - 1
    text = "I_x, I_y, I_z, J > 0; theta, psi real; a, b expressed through the I's"
    pts = [
        {
            Ix: 3,
            Iy: 2,
            Iz: sp.Rational(1, 2),
            J: sp.Rational(7, 5),
            theta: sp.Rational(1, 3),
            psi: sp.Rational(2, 5),
        },
        {Ix: 10, Iy: 9, Iz: 1, J: 1, theta: sp.Rational(5, 4), psi: sp.Rational(-7, 3)},
    ]

    def eq(lhs: sp.Expr, rhs: sp.Expr, label: str) -> _Step:
        return _prove_equal(lhs, rhs, points=pts, assumptions=text, label=label)

    st1 = eq(psidot / phidot, claimed1.subs(phys), "psi'/phi' == dpsi/dphi (claimed)")
    st2 = eq(c_phys, claimed2.subs(phys), "2 I_y H/J^2 - 1 == c (claimed formula)")
    cos2 = (c + b * C2) / (a + b * C2)
    st3 = eq(
        sp.cos(theta) ** 2,
        cos2.subs(c, c_phys).subs(phys),
        "cos^2 theta == (c+b cos^2 psi)/(a+b cos^2 psi)",
    )
    st4 = eq(
        (psidot / phidot) ** 2, claimed3.subs(c, c_phys).subs(phys), "(dpsi/dphi)^2 == claimed"
    )
    dcdt = sp.diff(c_phys, theta) * thdot + sp.diff(c_phys, psi) * psidot
    st5 = eq(dcdt, sp.Integer(0), "dc/dt == 0 along Euler's system")
    return _combine(
        "euler_reduction",
        r"Sup. Sec. II: d\psi/d\phi = (a+b cos^2\psi) cos\theta/(1-b cos^2\psi), "
        r"c = a - sin^2\theta (a+b cos^2\psi), hence Eq. (1): (d\psi/d\phi)^2 = "
        r"(a+b cos^2\psi)(c+b cos^2\psi)/(1-b cos^2\psi)^2.",
        [st1, st2, st3, st4, st5],
    )


# ---------------------------------------------------------------------------------------
# extra checks: statements of the paper that turned out to be wrong
# ---------------------------------------------------------------------------------------
def check_h_prime_t_bound(bound: sp.Expr | None = None) -> SymbolicCheck:
    r"""The bound :math:`\frac1u\bigl(1-K(u)\bigr)\le t(u)` (Sup. Sec. III, Prop. 1, c<=0).

    Printed chain: :math:`h'(u)\le\frac1u\bigl(1-K(u)\bigr)\le t(u)` with
    :math:`K=(1-bu)/\sqrt{(1-u)(1+ub/a)}` and :math:`t=\frac1u(1-(1-u)^{-1/2})`.
    The second inequality is checked here on :math:`0<u<1`, :math:`a>0`, :math:`0<b<1`.
    In fact :math:`K<(1-u)^{-1/2}` because :math:`(1+ub/a)-(1-bu)^2=bu(1/a+2-bu)>0`, so
    the inequality holds in the *reverse* direction, strictly, everywhere.

    Parameters
    ----------
    bound : sympy expression in ``u`` (and ``a, b``), optional
        Claimed upper bound of :math:`(1-K)/u` (default: :math:`t(u)`).
    """
    bnd = bound if bound is not None else _T_FUNC
    K = (1 - b * u) / sp.sqrt((1 - u) * (1 + u * b / a))
    lhs = (1 - K) / u
    dom = {u: 1 / (1 + t), b: 1 / (1 + v)}
    text = "a > 0, 0 < b < 1, 0 < u < 1 encoded by b = 1/(1+v), u = 1/(1+t), v, t > 0"
    pts = [{a: 1, v: 1, t: 1}, {a: sp.Rational(1254, 100), v: sp.Rational(47, 3), t: 9}]
    st1 = _prove_sign(
        bnd - lhs, ">=0", subs=dom, points=pts, assumptions=text, label="bound - (1-K)/u >= 0"
    )
    rev = _prove_sign(
        b * u * (1 / a + 2 - b * u),
        ">0",
        subs=dom,
        assumptions=text,
        label="(1+ub/a) - (1-bu)^2 = bu(1/a+2-bu) > 0",
    )
    lim0 = sp.limit(lhs, u, 0, "+")
    notes = (
        f"Reverse inequality: {rev.outcome} ({rev.details}); hence K(u) < (1-u)^(-1/2) and "
        "(1/u)(1-K(u)) > t(u) on 0<u<1. Moreover lim_(u->0+) (1-K)/u = "
        f"{sp.simplify(lim0)} > -1/2, and for c = 0 one has h'(u) = (1-K(u))/u exactly, so "
        "'h'(u) <= -1/2 on ]|c/b|, u0[' is false near u = 0 (racket a=12.54, b=0.06: limit "
        f"{sp.N(lim0.subs({a: sp.Rational(1254, 100), b: sp.Rational(6, 100)}), 6)}). "
        "Corrected argument: for c <= 0, h'(u) <= (1-K(u))/u, which is bounded on (0, u0]; "
        "g'(u) = h'(u) f(u) - 1 < 0 then follows from f <= exp(-2 pi sqrt(ab) + M) for ab "
        "large enough."
    )
    return _combine(
        "h_prime_t_bound",
        r"Sup. Sec. III (proof of Prop. 1, c \le 0): h'(u) \le (1/u)(1-(1-bu)/"
        r"\sqrt{(1-u)(1+ub/a)}) \le t(u), t(u) = (1/u)(1-(1-u)^{-1/2}); hence h' \le -1/2.",
        [st1],
        notes=notes,
    )


def check_theorem1_upper_bound(exponent: sp.Expr | None = None) -> SymbolicCheck:
    r"""Upper bound of Theorem 1 versus Proposition 1 (main text Th. 1, Sup. Sec. III).

    Proposition 1 / Eq. (inequality): :math:`u_S=f(u_S)=e^{-2\pi\sqrt{ab}+h(u_S)}` with
    :math:`|h|<M`.  Hence :math:`\sin\epsilon_S=\sqrt{u_S}=e^{-\pi\sqrt{ab}+h/2}`.  Theorem 1
    prints :math:`\epsilon_S<\arcsin[e^{-\pi\sqrt{ab}-m/2}]`, i.e.
    :math:`\sin\epsilon_S<e^{E}` with :math:`E=-\pi\sqrt{ab}-m/2`; the check decides whether
    :math:`-\pi\sqrt{ab}+h/2<E` for every admissible :math:`h\in(-M,M)`.

    Parameters
    ----------
    exponent : sympy expression in ``M`` and ``a, b``, optional
        Claimed exponent :math:`E` (default: printed :math:`-\pi\sqrt{ab}-M/2`).
    """
    M = sp.Symbol("M", positive=True)
    E = exponent if exponent is not None else -sp.pi * sp.sqrt(a * b) - M / 2
    h = -M + 2 * M * v / (1 + v)  # bijection v in (0, inf) -> h in (-M, M)
    actual = -sp.pi * sp.sqrt(a * b) + h / 2
    st = _prove_sign(
        E - actual,
        ">0",
        points=[{a: sp.Rational(1254, 100), b: sp.Rational(6, 100), M: 4, v: 1}],
        assumptions="h in (-M, M) encoded by h = -M + 2Mv/(1+v), v > 0",
        label="claimed exponent E > exponent of sin(eps_S)",
    )
    corrected = _prove_sign(
        -sp.pi * sp.sqrt(a * b) + M / 2 - actual, ">0", label="corrected E = -pi sqrt(ab) + M/2"
    )
    notes = (
        f"Corrected bound: eps_S < arcsin[exp(-pi sqrt(ab) + m/2)] -> {corrected.outcome}"
        f" ({corrected.details}). The printed '-m/2' contradicts u_S > exp(-2 pi sqrt(ab) "
        "- M) from Eq. (inequality) of the supplement."
    )
    return _combine(
        "theorem1_upper_bound",
        r"Main text, Theorem 1: \epsilon_S < \arcsin[\exp(-\pi\sqrt{ab} - m/2)] (from Prop. 1: "
        r"u_S < e^{-2\pi\sqrt{ab}+M(u_0)}).",
        [st],
        notes=notes,
    )


def check_h1_intermediate_bound(bound: sp.Expr | None = None) -> SymbolicCheck:
    r"""Intermediate bound used for :math:`h_1` (Sup. Sec. III).

    Printed: :math:`\bigl|\int_u^1(\frac1{\sqrt{x(x-\beta)}}-\frac1x)dx\bigr|\le
    2\ln\frac{1+\sqrt{1+|\beta|}}{1+\sqrt{1-|\beta|}}` for :math:`|\beta|<u<1`.  Using the
    closed form of check ``two_branch_identity``, the check looks for the sign of
    bound :math:`-|I(u)|` at exact points of the domain (both signs of :math:`\beta`).

    Parameters
    ----------
    bound : sympy expression in ``beta`` (``|beta|`` via ``Abs``), optional
        Claimed bound (default: printed).
    """
    bnd = (
        bound
        if bound is not None
        else 2 * sp.log((1 + sp.sqrt(1 + sp.Abs(beta))) / (1 + sp.sqrt(1 - sp.Abs(beta))))
    )
    integral = 2 * sp.log((1 + sp.sqrt(1 - beta)) / (1 + sp.sqrt(1 - beta / u)))
    # beta > 0 case: beta = p**2 - q**2 > 0, u = p**2 ; we only need exact spot points
    pts = [
        {beta: sp.Rational(1, 100), u: sp.Rational(1, 50)},
        {beta: sp.Rational(-1, 100), u: sp.Rational(1, 50)},
        {beta: sp.Rational(1, 10), u: sp.Rational(1, 2)},
    ]
    st = _prove_sign(
        bnd - sp.Abs(integral),
        ">=0",
        points=pts,
        assumptions="|beta| < u < 1 (exact rational points)",
        label="bound - |I(u)| >= 0",
    )
    notes = (
        "Sharp statement: for beta > 0, I(u) = 2 ln((1+sqrt(1-beta))/(1+sqrt(1-beta/u))) "
        "increases to 2 ln(1+sqrt(1-beta)) < 2 ln 2 as u -> beta+; for beta < 0, |I(u)| < "
        "2 ln((1+sqrt 2)/(1+sqrt(1+|beta|))) < 2 ln((1+sqrt 2)/2). Hence the final bound "
        "|I| <= 2 ln(1+sqrt 2) used for h_1 is true (even |I| < 2 ln 2), but the intermediate "
        "bound 2 ln((1+sqrt(1+|beta|))/(1+sqrt(1-|beta|))) (which tends to 0 with beta) is not."
    )
    return _combine(
        "h1_intermediate_bound",
        r"Sup. Sec. III: |\int_u^1 (1/\sqrt{x(x-\beta)} - 1/x) dx| \le 2\ln((1+\sqrt{1+|\beta|})"
        r"/(1+\sqrt{1-|\beta|})) \le 2\ln(1+\sqrt 2) for |\beta| < u < 1.",
        [st],
        notes=notes,
    )


# ---------------------------------------------------------------------------------------
# registry
# ---------------------------------------------------------------------------------------
ALL_CHECKS: dict[str, Callable[[], SymbolicCheck]] = {
    "antiderivative": check_antiderivative,
    "two_branch_identity": check_two_branch_identity,
    "h2_majorant_integral": check_h2_majorant_integral,
    "h_prime_formula": check_h_prime_formula,
    "t_limit_and_monotone": check_t_limit_and_monotone,
    "r_sign_equivalence": check_r_sign_equivalence,
    "change_of_variables": check_change_of_variables,
    "dzhanibekov_g": check_dzhanibekov_g,
    "monster_flip_integral": check_monster_flip_integral,
    "residues_c0": check_residues_c0,
    "k_series_leading_coefficient": check_k_series_leading_coefficient,
    "euler_reduction": check_euler_reduction,
    # additional checks of statements found to be wrong in the paper
    "h_prime_t_bound": check_h_prime_t_bound,
    "theorem1_upper_bound": check_theorem1_upper_bound,
    "h1_intermediate_bound": check_h1_intermediate_bound,
}


def run_all() -> list[SymbolicCheck]:
    """Run every check of :data:`ALL_CHECKS` in order.

    Returns
    -------
    list of SymbolicCheck
    """
    return [func() for func in ALL_CHECKS.values()]


if __name__ == "__main__":  # pragma: no cover
    t0 = time.perf_counter()
    for chk in run_all():
        print(f"{chk.name:32s} {chk.outcome}")
    print(f"total {time.perf_counter() - t0:.2f} s")

r"""What the symbolic claims share: the domain parametrisations, the printed formulas used by
more than one claim, and :func:`conclude`, which turns a proof into a
:class:`riemann_tre.claims.Verdict`.

A symbolic claim's verdict is ``holds`` when the generic prover (:mod:`riemann_tre.symbolic.prover`)
establishes the statement exactly, ``fails`` when it finds a counter-example or an exact nonzero
difference, and ``undecided`` otherwise (numerical evidence never upgrades a verdict). The
prover's own words (``proven`` / ``not proven`` / ``undecided``) stay in ``computed`` and in the
details of each step.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from riemann_tre.claims import Verdict, VerdictKind
from riemann_tre.symbolic.curve import beta, u
from riemann_tre.symbolic.prover import NOT_PROVEN, PROVEN, UNDECIDED, Step, combine, p, q, s, t

#: The prover's outcome -> the verdict of the claim.
VERDICT_OF: dict[str, VerdictKind] = {PROVEN: "proved", NOT_PROVEN: "fails", UNDECIDED: "undecided"}

psi, theta, eps = sp.symbols("psi theta epsilon", real=True)

PQ_TEXT = (
    "domain x > max(0, beta) encoded exactly by x = p**2, beta = p**2 - q**2 with p, q > 0 "
    "(p = sqrt(x), q = sqrt(x - beta)); beta of either sign"
)
PQ_POINTS: list[dict[sp.Symbol, sp.Expr]] = [
    {p: sp.Rational(3, 5), q: sp.Rational(1, 7)},
    {p: sp.Rational(1, 3), q: sp.Rational(2, 3)},
    {p: sp.Rational(9, 10), q: sp.Rational(1, 2)},
]
S_POINTS = [{s: sp.Rational(1, 3)}, {s: sp.Rational(4, 5)}, {s: sp.Rational(1, 10)}]
T_POINTS = [{t: sp.Rational(1, 3)}, {t: sp.Integer(2)}, {t: sp.Rational(7, 2)}]

#: Main text before Eq. (5), Sup. Sec. III, as printed:
#: int_u^1 (1/sqrt(x(x-beta)) - 1/x) dx = 2 ln((1+sqrt(1-beta))/(1+sqrt(1-beta/u))).
TWO_BRANCH_PRINTED = 2 * sp.log((1 + sp.sqrt(1 - beta)) / (1 + sp.sqrt(1 - beta / u)))
#: Sup. Sec. III, proof of Prop. 1, as printed: t(u) = (1/u)(1 - (1-u)^(-1/2)).
T_FUNC = (1 / u) * (1 - (1 - u) ** sp.Rational(-1, 2))


def conclude(name: str, statement: str, steps: Sequence[Step], notes: str = "") -> Verdict:
    """The verdict of a symbolic claim from its steps.

    ``printed`` is the statement with its location, ``computed`` the prover's outcome
    (``"sympy: proven"`` ...), ``details`` one line per step then ``notes``; ``evidence`` holds
    the claim's ``name``, the prover's ``outcome`` and the reduced sympy ``expression``.
    """
    proof = combine(steps, notes)
    return Verdict(VERDICT_OF[proof.outcome], printed=statement,
                   computed=f"sympy: {proof.outcome}", tolerance="exact (symbolic)",
                   details=proof.details,
                   region=({"domain": "the statement's, symbolically (exact reduction, no "
                                      "sampling)"} if proof.outcome == PROVEN else None),
                   evidence={"name": name, "outcome": proof.outcome,
                             "expression": proof.expression})


def brief(v: Verdict) -> Verdict:
    """A symbolic verdict as a registered claim reports it: details cut at 1500 characters,
    no statement (the registry's claim carries it) and no expression."""
    return Verdict(v.verdict, computed=v.computed, tolerance=v.tolerance,
                   details=v.details[:1500], region=v.region)

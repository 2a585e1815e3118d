r"""Exact (sympy) checks of the closed forms and inequalities of Sup. Sec. III (the bounds on
:math:`h` and the proof of Proposition 1), including the three printed statements that turn
out to be wrong (``h_prime_t_bound``, ``theorem1_upper_bound``, ``h1_intermediate_bound``) and
the one printed with a strict inequality that should be wide (``r_sign_equivalence``).

Each ``check_<name>()`` returns a :class:`~riemann_tre.claims.Verdict` built by
``conclude``; the optional argument is the claimed expression
(default: as printed).
"""

from __future__ import annotations

import sympy as sp

from riemann_tre.claims import Verdict
from riemann_tre.symbolic.curve import a, b, beta, c, omega_density, u, x
from riemann_tre.symbolic.prover import (
    NOT_PROVEN,
    PROVEN,
    SPOT_DPS,
    SPOT_TOL,
    UNDECIDED,
    Step,
    apply_subs,
    prove_equal,
    prove_limit,
    prove_sign,
    q,
    s,
    t,
    v,
    w,
)

from ._common import S_POINTS, T_FUNC, T_POINTS, TWO_BRANCH_PRINTED, conclude

__all__ = [
    "check_delta_tilde_zero",
    "check_h1_intermediate_bound",
    "check_h2_majorant_integral",
    "check_h_prime_formula",
    "check_h_prime_t_bound",
    "check_lemma_k_holomorphic",
    "check_r_sign_equivalence",
    "check_t_limit_and_monotone",
    "check_theorem1_upper_bound",
]


# ---------------------------------------------------------------------------------------
# 3. h2 majorant integral
# ---------------------------------------------------------------------------------------
def check_h2_majorant_integral(
    closed_form: sp.Expr | None = None, bound: sp.Expr | None = None
) -> Verdict:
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
    st1 = prove_equal(
        sp.diff(A, x),
        integrand,
        subs={x: 1 - s**2},
        points=S_POINTS,
        assumptions=s_text,
        label="A'(x) == integrand",
    )
    lim1 = sp.limit(A, x, 1, "-")
    st2 = prove_equal(
        lim1 - A.subs(x, u),
        rhs,
        subs={u: 1 - s**2},
        points=S_POINTS,
        assumptions=f"lim_(x->1-) A = {lim1} (sympy.limit); u = 1 - s**2, s > 0",
        label="lim_(x->1-) A(x) - A(u) == claimed closed form",
    )
    st3 = prove_sign(
        sp.diff(rhs, u),
        "<0",
        subs={u: 1 - s**2},
        points=S_POINTS,
        assumptions="u = 1 - s**2, s > 0",
        label="d/du closed form < 0 (monotone)",
    )
    st4 = prove_limit(rhs, u, 0, "+", bnd, label="lim_(u->0+) closed form == bound")
    # direct: bound - closed form > 0 on 0<u<1 ; 0<u<1 <=> s = sqrt(1-u) = 1/(1+t), t > 0
    arg_bound = sp.exp(bnd / 2)  # ln increasing: compare the arguments of 2 ln(.)
    st5 = prove_sign(
        arg_bound - (1 + sp.sqrt(1 - u)),
        ">0",
        subs={u: 1 - 1 / (1 + t) ** 2},
        points=T_POINTS,
        assumptions="0 < u < 1 encoded by u = 1 - 1/(1+t)**2, t > 0; "
        "2 ln(1+sqrt(1-u)) < bound <=> 1+sqrt(1-u) < exp(bound/2)",
        label="closed form < bound on 0<u<1",
    )
    return conclude(
        "h2_majorant_integral",
        r"Sup. Sec. III (bound of h_2): \int_u^1 (1-\sqrt{1-x})/(x\sqrt{1-x}) dx = "
        r"[-2\ln(1+\sqrt{1-x})]_u^1 = 2\ln(1+\sqrt{1-u}) \le 2\ln 2 for 0<u<1.",
        [st1, st2, st3, st4, st5],
    )


# ---------------------------------------------------------------------------------------
# 4. h'(u)
# ---------------------------------------------------------------------------------------
def check_h_prime_formula(h_prime: sp.Expr | None = None) -> Verdict:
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
    h = sp.sqrt(a * b) * sp.Integral(omega_density(x), (x, u, 1)) + sp.log(u)
    hp = sp.diff(h, u)  # Leibniz rule: exact, no integration performed
    step = prove_equal(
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
    return conclude(
        "h_prime_formula",
        r"Sup. Sec. III: h'_{a,b,c}(u) = 1/u - (1/\sqrt{u(u+c/b)}) (1-bu)/\sqrt{(1-u)(1+ub/a)},"
        r" h = \sqrt{ab}F + \ln u, F(u) = \int_u^1 \omega.",
        [step],
        notes=f"sympy Leibniz derivative: h'(u) = {hp}",
    )


# ---------------------------------------------------------------------------------------
# 5. t(u)
# ---------------------------------------------------------------------------------------

def check_t_limit_and_monotone(
    t_func: sp.Expr | None = None, limit_value: sp.Expr | None = None
) -> Verdict:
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
    tf = t_func if t_func is not None else T_FUNC
    lim = limit_value if limit_value is not None else sp.Rational(-1, 2)
    st1 = prove_limit(tf, u, 0, "+", lim, label="lim_(u->0+) t(u) == claimed")
    st2 = prove_sign(
        sp.diff(tf, u),
        "<0",
        subs={u: 1 - s**2},
        points=S_POINTS,
        assumptions="0 < u < 1 covered by u = 1 - s**2, s > 0",
        label="t'(u) < 0 (strictly decreasing)",
    )
    closed = sp.simplify(apply_subs(tf, {u: 1 - s**2}))
    return conclude(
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
    num = sp.N(val, SPOT_DPS)
    if abs(num) < SPOT_TOL:
        return None
    return bool(num > 0)


def check_r_sign_equivalence(claimed_condition: sp.Basic | None = None) -> Verdict:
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
    st1 = prove_equal(
        r,
        -Q * factor,
        subs=dom,
        points=pts,
        assumptions=dom_text,
        label="r(u) == -(u^2+qu-q)/(sqrtP (sqrtP+u))",
    )
    st2 = prove_sign(
        factor, ">0", subs=dom, points=pts, assumptions=dom_text, label="1/(sqrtP (sqrtP+u)) > 0"
    )
    # correct condition: r <= 0  <=>  Q >= 0   (given st1, st2)
    L, strict = _normalise_condition(claimed)
    ratio = sp.simplify(L / Q)
    ustar = (sp.sqrt(q**2 + 4 * q) - q) / 2
    if ratio.free_symbols <= {q} and ratio.is_positive:
        if not strict:
            st3 = Step(
                "claimed condition == (u^2+qu-q >= 0)",
                PROVEN,
                f"claimed L = ({ratio})*(u^2+qu-q) with positive factor and '>=': "
                "identical to the exact condition r <= 0 <=> u^2+qu-q >= 0",
                f"{claimed}",
            )
        else:
            # 0 < u* < 1: both sides non-negative, compare squares
            st_in = prove_sign((q**2 + 4 * q) - q**2, ">0", label="u* > 0  <=> q^2+4q > q^2")
            st_in1 = prove_sign(
                (2 + q) ** 2 - (q**2 + 4 * q), ">0", label="u* < 1  <=> (2+q)^2 > q^2+4q"
            )
            st_q0 = prove_equal(Q.subs(u, ustar), 0, label="Q(u*) == 0")
            # r(u*) = -Q(u*) * factor(u*) = 0 by the proven factorisation (u* in (0,1))
            st_r0 = prove_equal((-Q * factor).subs(u, ustar), 0, label="r(u*) == 0")
            ok = all(st.outcome == PROVEN for st in (st1, st_in, st_in1, st_r0, st_q0))
            qv = sp.Rational(1, 100)
            st3 = Step(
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
                        rt for rt in sp.solve(poly, u) if rt.is_real and 0 < sp.N(rt, SPOT_DPS) < 1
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
            st3 = Step(
                "claimed condition equivalent to r <= 0",
                NOT_PROVEN,
                f"counter-example: q = {qv}, u = {uv}: r(u) <= 0 is {truth} but the "
                f"claimed condition '{claimed}' is {got}. Exact condition: "
                "r(u) <= 0 <=> u^2+qu-q >= 0.",
                f"{claimed}",
            )
        else:
            st3 = Step(
                "claimed condition equivalent to r <= 0",
                UNDECIDED,
                "no counter-example at the test points, but equivalence not established exactly",
                f"{claimed}",
            )
    return conclude(
        "r_sign_equivalence",
        r"Sup. Sec. III (proof of Prop. 1, case c>0): r(u) = 1/u - 1/(\sqrt{u(u+|c/b|)}"
        r"\sqrt{1-u}), r(u) \le 0 \Leftrightarrow u^2+|c/b|u-|c/b| > 0 (as printed), 0<u<1.",
        [st1, st2, st3],
    )




# ---------------------------------------------------------------------------------------
# extra checks: statements of the paper that turned out to be wrong
# ---------------------------------------------------------------------------------------
def check_h_prime_t_bound(bound: sp.Expr | None = None) -> Verdict:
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
    bnd = bound if bound is not None else T_FUNC
    K = (1 - b * u) / sp.sqrt((1 - u) * (1 + u * b / a))
    lhs = (1 - K) / u
    dom = {u: 1 / (1 + t), b: 1 / (1 + v)}
    text = "a > 0, 0 < b < 1, 0 < u < 1 encoded by b = 1/(1+v), u = 1/(1+t), v, t > 0"
    pts = [{a: 1, v: 1, t: 1}, {a: sp.Rational(1254, 100), v: sp.Rational(47, 3), t: 9}]
    st1 = prove_sign(
        bnd - lhs, ">=0", subs=dom, points=pts, assumptions=text, label="bound - (1-K)/u >= 0"
    )
    rev = prove_sign(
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
    return conclude(
        "h_prime_t_bound",
        r"Sup. Sec. III (proof of Prop. 1, c \le 0): h'(u) \le (1/u)(1-(1-bu)/"
        r"\sqrt{(1-u)(1+ub/a)}) \le t(u), t(u) = (1/u)(1-(1-u)^{-1/2}); hence h' \le -1/2.",
        [st1],
        notes=notes,
    )


def check_theorem1_upper_bound(exponent: sp.Expr | None = None) -> Verdict:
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
    st = prove_sign(
        E - actual,
        ">0",
        points=[{a: sp.Rational(1254, 100), b: sp.Rational(6, 100), M: 4, v: 1}],
        assumptions="h in (-M, M) encoded by h = -M + 2Mv/(1+v), v > 0",
        label="claimed exponent E > exponent of sin(eps_S)",
    )
    corrected = prove_sign(
        -sp.pi * sp.sqrt(a * b) + M / 2 - actual, ">0", label="corrected E = -pi sqrt(ab) + M/2"
    )
    notes = (
        f"Corrected bound: eps_S < arcsin[exp(-pi sqrt(ab) + m/2)] -> {corrected.outcome}"
        f" ({corrected.details}). The printed '-m/2' contradicts u_S > exp(-2 pi sqrt(ab) "
        "- M) from Eq. (inequality) of the supplement."
    )
    return conclude(
        "theorem1_upper_bound",
        r"Main text, Theorem 1: \epsilon_S < \arcsin[\exp(-\pi\sqrt{ab} - m/2)] (from Prop. 1: "
        r"u_S < e^{-2\pi\sqrt{ab}+M(u_0)}).",
        [st],
        notes=notes,
    )


def check_h1_intermediate_bound(bound: sp.Expr | None = None) -> Verdict:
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
    integral = TWO_BRANCH_PRINTED  # proven by check_two_branch_identity
    # beta > 0 case: beta = p**2 - q**2 > 0, u = p**2 ; we only need exact spot points
    pts = [
        {beta: sp.Rational(1, 100), u: sp.Rational(1, 50)},
        {beta: sp.Rational(-1, 100), u: sp.Rational(1, 50)},
        {beta: sp.Rational(1, 10), u: sp.Rational(1, 2)},
    ]
    st = prove_sign(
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
    return conclude(
        "h1_intermediate_bound",
        r"Sup. Sec. III: |\int_u^1 (1/\sqrt{x(x-\beta)} - 1/x) dx| \le 2\ln((1+\sqrt{1+|\beta|})"
        r"/(1+\sqrt{1-|\beta|})) \le 2\ln(1+\sqrt 2) for |\beta| < u < 1.",
        [st],
        notes=notes,
    )




# ---------------------------------------------------------------------------------------
# The Lemma of Sup. Sec. III: k(v) = F(v^2), and int over delta-tilde of omega = 0
# ---------------------------------------------------------------------------------------
#: R(v) = (v^2 - beta)(1 - v^2)(v^2 - alpha): omega at x = v^2 is (1/b)(1 - bx)dx/(v sqrt(R)).
R_V = (v**2 + c / b) * (1 - v**2) * (v**2 + a / b)
K_PRIME = -(2 / b) * (1 - b * v**2) / sp.sqrt(R_V)
_LEMMA_PTS = [{a: sp.Rational(1254, 100), b: sp.Rational(6, 100), c: sp.Rational(1, 100),
               v: sp.Rational(1, 5)},
              {a: sp.Rational(292, 100), b: sp.Rational(97, 1000), c: sp.Rational(-1, 20),
               v: sp.Rational(1, 9)}]


def _k_steps() -> list[Step]:
    r"""The two exact facts behind the Lemma: :math:`\frac{d}{dv}F(v^2) = -2v\,\omega(v^2) =
    K'(v) = -\frac{2}{b}\frac{1 - bv^2}{\sqrt{R(v)}}` (the factor :math:`v = \sqrt x` of the
    square root cancels; for :math:`v > 0`, then on any domain by the identity theorem), and
    the zeros of :math:`R`: :math:`v^2 \in \{\beta, 1, \alpha\}`, of moduli squared
    :math:`|\beta|, 1, a/b`."""
    st1 = prove_equal(-2 * v * omega_density(v**2), K_PRIME, points=_LEMMA_PTS,
                      assumptions="v > 0, a, b > 0, c real",
                      label="d/dv F(v^2) = -2 v omega(v^2) = -(2/b)(1 - b v^2)/sqrt(R(v)), "
                            "R = (v^2 - beta)(1 - v^2)(v^2 - alpha)")
    z = sp.Symbol("z")
    roots = sp.roots(sp.Poly(sp.expand(R_V.subs(v, z)), z))
    moduli = sorted({sp.simplify(sp.Abs(sp.expand(r**2))) for r in roots}, key=str)  # |r|^2 = |r^2|
    want = sorted({sp.Abs(c) / b, sp.Integer(1), a / b}, key=str)
    same = len(roots) == 6 and all(sp.simplify(m - n) == 0 for m, n in zip(moduli, want))
    st2 = Step("the zeros of R: v = +-sqrt(beta), +-1, +-sqrt(alpha), |v|^2 = |beta|, 1, a/b",
               PROVEN if same else UNDECIDED,
               f"sympy roots of R (a degree-6 polynomial in v): {sorted(map(str, roots))}; "
               f"moduli squared {list(map(str, moduli))}", str(R_V))
    return [st1, st2]


def check_lemma_k_holomorphic() -> Verdict:
    r"""Sup. Sec. III, Lemma: for :math:`c > 0` there is a holomorphic :math:`k` on
    :math:`D = \{|v| < \sqrt{|\beta|}\}` with :math:`F(v^2) = k(v)`.

    With the two facts of ``_k_steps``: the zeros of :math:`R` lie on :math:`|v| =
    \sqrt{|\beta|}`, :math:`1`, :math:`\sqrt{a/b}`, so none is in :math:`D` iff :math:`|\beta|
    \le 1` (:math:`c \le b`; :math:`c < a` in the domain); then :math:`R` has a holomorphic
    square root on the simply connected :math:`D` that is positive on :math:`(0,
    \sqrt{|\beta|})`, :math:`k(v) = F(0) - \int_0^v K'` is holomorphic on :math:`D` and equals
    :math:`F(v^2)` there (same derivative, and :math:`F(0) = \int_0^1\omega` converges: the
    ends are :math:`x^{-1/2}` and :math:`(1-x)^{-1/2}` singularities). For :math:`b < c < a` the
    disc contains :math:`v = 1`, where :math:`R(1) = 0` while :math:`1 - b \ne 0`:
    :math:`K'(v)^2 = 4(1 - bv^2)^2/(b^2 R(v))` is unbounded near :math:`v = 1`, so no
    holomorphic :math:`k` exists (checked exactly at :math:`a = 3, b = 1/2, c = 1`)."""
    steps = _k_steps()
    pt = {a: sp.Integer(3), b: sp.Rational(1, 2), c: sp.Integer(1)}
    r1 = sp.simplify(R_V.subs(pt).subs(v, 1))
    num = sp.simplify((1 - b * v**2).subs(pt).subs(v, 1))
    inside = sp.simplify((sp.Abs(c) / b).subs(pt) - 1) > 0
    bad = r1 == 0 and num != 0 and bool(inside)
    steps.append(Step("c > b: D contains v = 1, a zero of R where 1 - b v^2 != 0",
                      NOT_PROVEN if bad else UNDECIDED,
                      f"counterexample a = 3, b = 1/2, c = 1 (|beta| = 2): R(1) = {r1}, "
                      f"1 - b = {num}, so K'(v)^2 = 4 (1 - b v^2)^2/(b^2 R(v)) -> infinity as "
                      "v -> 1 inside D: k is not holomorphic at v = 1", str(R_V.subs(pt))))
    return conclude("lemma_k_holomorphic", "Sup. Sec. III, Lemma: k(v) = F(v^2) holomorphic "
                    "on |v| < sqrt|beta| (c > 0)", steps,
                    notes="Holds for 0 < c <= b (|beta| <= 1: the zeros of R are outside D), "
                          "which contains Theorem 1's c range and every body of the paper's "
                          "figures; fails for b < c < a, where D contains the branch point "
                          "v = 1 (x = 1).")


def check_delta_tilde_zero() -> Verdict:
    r"""Main text and Sup. Sec. III: a cycle :math:`\tilde\delta` winding twice around
    :math:`x = 0` only has :math:`\int_{\tilde\delta}\omega = 0`.

    Under :math:`x = v^2` two turns of :math:`x` around :math:`0` are one closed turn of
    :math:`v` around :math:`0`, and :math:`\omega = K'(v)\,dv` up to sign (``_k_steps``):
    the factor :math:`1/\sqrt x` is gone. Inside the :math:`v`-loop lies no zero of :math:`R`
    (they are the square roots of the branch points :math:`\beta, 1, \alpha`, which
    :math:`\tilde\delta` does not encircle), so :math:`R` has a holomorphic square root there,
    :math:`K'` is holomorphic, and the integral is 0 by Cauchy's theorem, for every body and
    either sign of :math:`c`."""
    return conclude("delta_tilde_zero", "int over delta-tilde (twice around x = 0 only) of "
                    "omega = 0", _k_steps(),
                    notes="x = v^2 maps the two turns to one closed v-loop with no zero of R "
                          "inside; K' is holomorphic there (a holomorphic sqrt(R) exists on the "
                          "simply connected inside, R != 0), so the integral is 0 (Cauchy).")

r"""Exact (sympy) checks of the closed forms of the main text and of Sup. Secs. IV, V.

Paper: P. Mardešić, L. Van Damme, G. J. Gutierrez Guillen, D. Sugny, "Geometric Origin of
the Tennis Racket Effect" (main text and supplement).

Each ``check_<name>()`` decides one printed statement with the generic prover
(:mod:`riemann_tre.symbolic.prover`) and returns a :class:`~riemann_tre.claims.Verdict`
(``conclude``). Each takes the *claimed* expression as an
optional argument
(defaulting to the formula printed in the paper), so that deliberately wrong variants go
through exactly the same machinery.
"""

from __future__ import annotations

import mpmath
import sympy as sp

from riemann_tre.claims import Verdict
from riemann_tre.core.precision import working_dps
from riemann_tre.symbolic.curve import ALPHA, a, b, beta, c, omega_density, u, x
from riemann_tre.symbolic.prover import p, prove_equal, q, s, t, w
from riemann_tre.symbolic.series import (
    central_binomial,
    g_coefficients,
    k_series,
    k_series_coefficients,
)

from ._common import PQ_POINTS, PQ_TEXT, T_POINTS, TWO_BRANCH_PRINTED, conclude, eps, psi

__all__ = [
    "check_antiderivative",
    "check_change_of_variables",
    "check_dzhanibekov_g",
    "check_monster_change_of_variables",
    "check_k_series_leading_coefficient",
    "check_monster_flip_integral",
    "check_residues_c0",
    "check_two_branch_identity",
    "residues_c0",
]


# ---------------------------------------------------------------------------------------
# 1. antiderivative
# ---------------------------------------------------------------------------------------
def check_antiderivative(antiderivative: sp.Expr | None = None) -> Verdict:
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
    step = prove_equal(
        sp.diff(F, x),
        f,
        subs={x: p**2, beta: p**2 - q**2},
        points=PQ_POINTS,
        assumptions=PQ_TEXT,
        label="dF/dx == 1/sqrt(x(x-beta))",
    )
    return conclude(
        "antiderivative",
        r"Main text (heuristic proof of Th. 1): \int_u^1 dx/\sqrt{x(x-\beta)} = "
        r"2\ln(\sqrt{x-\beta}+\sqrt{x})|_u^1, i.e. d/dx 2\ln(\sqrt x+\sqrt{x-\beta}) = "
        r"1/\sqrt{x(x-\beta)} for x > max(0, \beta).",
        [step],
    )


# ---------------------------------------------------------------------------------------
# 2. two-branch identity
# ---------------------------------------------------------------------------------------
def check_two_branch_identity(closed_form: sp.Expr | None = None) -> Verdict:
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
    rhs = closed_form if closed_form is not None else TWO_BRANCH_PRINTED

    def A(X: sp.Expr) -> sp.Expr:
        return 2 * sp.log(sp.sqrt(X) + sp.sqrt(X - beta)) - sp.log(X)

    integrand = 1 / sp.sqrt(x * (x - beta)) - 1 / x
    st1 = prove_equal(
        sp.diff(A(x), x),
        integrand,
        subs={x: p**2, beta: p**2 - q**2},
        points=PQ_POINTS,
        assumptions=PQ_TEXT,
        label="A'(x) == integrand (FTC)",
    )
    st2 = prove_equal(
        A(sp.Integer(1)) - A(u),
        rhs,
        subs={u: p**2, beta: p**2 - q**2},
        points=PQ_POINTS,
        assumptions="u > max(0, beta) (contains |beta| < u < 1, both signs of beta) encoded "
        "by u = p**2, beta = p**2 - q**2, p, q > 0",
        label="A(1) - A(u) == claimed closed form",
    )
    return conclude(
        "two_branch_identity",
        r"Main text (before Eq. (5)) and Sup. Sec. III: \int_u^1 (1/\sqrt{x(x-\beta)} - 1/x) dx"
        r" = 2\ln((1+\sqrt{1-\beta})/(1+\sqrt{1-\beta/u})) for |\beta| < u < 1.",
        [st1, st2],
    )




# ---------------------------------------------------------------------------------------
# 7. change of variables
# ---------------------------------------------------------------------------------------
def _eq2_integrand(ps: sp.Expr) -> sp.Expr:
    cc = sp.cos(ps) ** 2
    return (1 - b * cc) / sp.sqrt((a + b * cc) * (c + b * cc))


def check_change_of_variables(factor: sp.Expr | None = None) -> Verdict:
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
    st1 = prove_equal(
        (-dxdpsi).subs(psi, sp.atan(t)),
        (2 * sp.sqrt(x * (1 - x))).subs(x, Xt),
        points=T_POINTS,
        assumptions="psi = atan(t), t > 0",
        label="|dx/dpsi| = -dx/dpsi == 2 sqrt(x(1-x)) on (0, pi/2)",
    )
    lhs = _eq2_integrand(psi).subs(psi, sp.atan(t))
    rhs = fac * (omega_density(x) * 2 * sp.sqrt(x * (1 - x))).subs(x, Xt)
    st2 = prove_equal(
        lhs,
        rhs,
        subs=dom,
        points=pts,
        assumptions=text,
        label="f(psi) == factor * omega(x)/dx * |dx/dpsi| at x = cos^2 psi",
    )
    st3 = prove_equal(
        _eq2_integrand(-psi),
        _eq2_integrand(psi),
        assumptions="psi real",
        label="parity f(-psi) == f(psi)",
    )
    st4 = prove_equal(
        sp.cos(sp.pi / 2 - eps) ** 2,
        sp.sin(eps) ** 2,
        assumptions="eps real",
        label="cos^2(pi/2 - eps) == sin^2 eps",
    )
    st5 = prove_equal(2 * fac, 1, label="2 * factor == 1 (Delta phi = int_{sin^2 eps}^1 omega)")
    return conclude(
        "change_of_variables",
        r"Main text, Eqs. (2)-(3): with x = cos^2\psi, (1-b cos^2\psi)/\sqrt{(a+b cos^2\psi)"
        r"(c+b cos^2\psi)} d\psi = \omega/2 up to sign (|dx| = 2\sqrt{x(1-x)} d\psi), so "
        r"\int_{-\pi/2+\epsilon}^{\pi/2-\epsilon} (...) d\psi = \int_{\sin^2\epsilon}^1 \omega.",
        [st1, st2, st3, st4, st5],
    )


def check_monster_change_of_variables() -> Verdict:
    r"""Eq. (7) by :math:`x = \cos^2\psi` on :math:`\psi \in (\pi/2, \pi)` (main text).

    Eq. (7) integrates from :math:`\psi_i = \pi/2` (:math:`c > 0`) or :math:`\psi_i = \pi/2 +
    \arcsin\sqrt{-c/b}` (:math:`c < 0`, the turning point) to :math:`\pi/2 + \epsilon`, all in
    :math:`(\pi/2, \pi)`, where :math:`x = \cos^2\psi` increases (:math:`dx/d\psi = 2\sqrt{x(1-x)}
    > 0`). With :math:`\psi = \pi/2 + \arctan t`, :math:`t > 0` (so :math:`x = t^2/(1+t^2)`) and
    :math:`c = b(w - \cos^2\psi)`, :math:`w > 0` (a real integrand):
    :math:`f\,d\psi = \tfrac12\,\omega` there, and the end points map to
    :math:`\cos^2\psi_i \in \{0, \beta\}` and :math:`\cos^2(\pi/2 + \epsilon) = \sin^2\epsilon`.
    The monotone substitution then gives :math:`2\int_{\psi_i}^{\pi/2+\epsilon} f\,d\psi =
    \int_{\cos^2\psi_i}^{\sin^2\epsilon}\omega` (both improper at :math:`\psi_i` for
    :math:`c < 0` in the same integrable way)."""
    ps = sp.pi / 2 + sp.atan(t)
    X = t**2 / (1 + t**2)  # cos(pi/2 + atan t)^2 = sin(atan t)^2
    st1 = prove_equal(sp.cos(ps) ** 2, X, points=T_POINTS, assumptions="t > 0",
                      label="cos^2(pi/2 + atan t) == t^2/(1 + t^2)")
    st2 = prove_equal(sp.diff(sp.cos(psi) ** 2, psi).subs(psi, ps),
                      (2 * sp.sqrt(x * (1 - x))).subs(x, X), points=T_POINTS,
                      assumptions="psi = pi/2 + atan(t), t > 0",
                      label="dx/dpsi == +2 sqrt(x(1-x)) > 0 on (pi/2, pi)")
    pts = [{a: sp.Rational(882, 100), b: sp.Rational(78, 1000), t: sp.Rational(1, 2),
            w: sp.Rational(1, 1000)},
           {a: sp.Integer(3), b: sp.Rational(1, 3), t: sp.Integer(2), w: sp.Rational(2, 5)}]
    st3 = prove_equal(_eq2_integrand(ps),
                      sp.Rational(1, 2) * (omega_density(x) * 2 * sp.sqrt(x * (1 - x))).subs(x, X),
                      subs={c: b * (w - X)}, points=pts,
                      assumptions="a, b > 0; psi = pi/2 + atan(t), t > 0; c = b*(w - "
                                  "cos(psi)**2), w > 0",
                      label="f(psi) == (1/2) omega(x)/dx * dx/dpsi at x = cos^2 psi")
    cn = sp.Symbol("c_n", positive=True)  # c = -c_n < 0
    st4 = prove_equal(sp.cos(sp.pi / 2 + sp.asin(sp.sqrt(cn / b))) ** 2, cn / b,
                      assumptions="c = -c_n < 0, c_n < b",
                      label="cos^2(psi_i) == beta = -c/b at psi_i = pi/2 + asin(sqrt(-c/b))")
    st5 = prove_equal(sp.cos(sp.pi / 2 + eps) ** 2, sp.sin(eps) ** 2, assumptions="eps real",
                      label="cos^2(pi/2 + eps) == sin^2 eps")
    return conclude(
        "monster_change_of_variables",
        "Main text, Eq. (7): 2 int_{psi_i}^{pi/2+eps} (1 - b cos^2)/sqrt((a + b cos^2)(c + b "
        "cos^2)) dpsi = int_{cos^2 psi_i}^{sin^2 eps} omega",
        [st1, st2, st3, st4, st5],
        notes="psi_i = pi/2 (rotating, c > 0: x_i = 0) and pi/2 + arcsin(sqrt|beta|) "
              "(oscillating, c < 0: x_i = |beta| = beta, the turning point), as printed after "
              "Eq. (7); cos^2(pi/2) = 0 is exact.")


# ---------------------------------------------------------------------------------------
# 8. Dzhanibekov g(c)
# ---------------------------------------------------------------------------------------
def check_dzhanibekov_g(closed_form: sp.Expr | None = None) -> Verdict:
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
    st1 = prove_equal(
        sp.diff(A, xp),
        1 / sp.sqrt(xp * (xp - bet)),
        points=pts,
        assumptions="b, c, x > 0",
        label="A'(x) == 1/sqrt(x(x-beta))",
    )
    lim0 = sp.limit(A, xp, 0, "+")
    st2 = prove_equal(
        A.subs(xp, 1) - lim0,
        rhs,
        points=[{k: v for k, v in pt.items() if k != xp} for pt in pts],
        assumptions=f"b, c > 0; lim_(x->0+) A = {lim0} (sympy.limit)",
        label="A(1) - A(0+) == claimed g(c)",
    )
    return conclude(
        "dzhanibekov_g",
        r"Sup. Sec. IV: g(c) = \int_0^1 dx/\sqrt{x(x-\beta)} = 2\ln((\sqrt b+\sqrt{b+c})/"
        r"\sqrt c) for c > 0.",
        [st1, st2],
    )


# ---------------------------------------------------------------------------------------
# 9. Monster flip
# ---------------------------------------------------------------------------------------
def check_monster_flip_integral(closed_form: sp.Expr | None = None) -> Verdict:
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
    st1 = prove_equal(
        sp.diff(A, xp),
        1 / sp.sqrt(xp * (xp + s)),
        points=pts,
        assumptions="beta = -s, s > 0, x > 0",
        label="A'(x) == 1/sqrt(x(x-beta))",
    )
    lim0 = sp.limit(A, xp, 0, "+")
    st2 = prove_equal(
        A.subs(xp, w) - lim0,
        rhs.subs(u, w),
        points=[
            {s: sp.Rational(1, 60), w: sp.Rational(1, 3)},
            {s: sp.Integer(2), w: sp.Rational(9, 10)},
        ],
        assumptions=f"beta = -s, s > 0, u = w > 0; lim_(x->0+) A = {lim0}",
        label="A(u) - A(0+) == claimed closed form",
    )
    return conclude(
        "monster_flip_integral",
        r"Sup. Sec. V: \int_0^u dx/\sqrt{x(x-\beta)} = 2\ln(\sqrt{1+u/|\beta|}+\sqrt{u/|\beta|})"
        r" for \beta < 0 (c > 0).",
        [st1, st2],
    )


# ---------------------------------------------------------------------------------------
# 10. residues for c = 0
# ---------------------------------------------------------------------------------------
def residues_c0() -> dict[str, sp.Expr]:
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


def check_residues_c0(residue_at_zero: sp.Expr | None = None) -> Verdict:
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
    res = residues_c0()
    pts = [{a: sp.Rational(1254, 100), b: sp.Rational(6, 100)}]
    st1 = prove_equal(
        res["x=0, y>0"],
        claimed0,
        points=pts,
        assumptions="a, b > 0",
        label="Res_(x=0, y(0)>0) omega == claimed",
    )
    st2 = prove_equal(
        res["x=0, y<0"],
        -claimed0,
        points=pts,
        assumptions="a, b > 0",
        label="Res_(x=0, y(0)<0) omega == -claimed",
    )
    st3 = prove_equal(
        res["x=inf, y~+ix"],
        -sp.I,
        points=pts,
        assumptions="a, b > 0",
        label="Res at infinity (y ~ +i x) == -i",
    )
    st4 = prove_equal(
        res["x=inf, y~-ix"],
        sp.I,
        points=pts,
        assumptions="a, b > 0",
        label="Res at infinity (y ~ -i x) == +i",
    )
    st5 = prove_equal(
        sum(res.values()),
        0,
        points=pts,
        assumptions="a, b > 0",
        label="sum of the 4 residues on the compact curve == 0",
    )
    # branch / sheet bookkeeping, numerically (information only)
    with working_dps(30, guard=0):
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
    return conclude(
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
def check_k_series_leading_coefficient(coefficient0: sp.Expr | None = None) -> Verdict:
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
        prove_equal(
            coeffs[0],
            claimed,
            points=pts,
            assumptions="a, b > 0",
            label="coefficient of beta^0 == claimed",
        )
    ]
    G = (1 - b * x) / (b * sp.sqrt((1 - x) * (x - ALPHA)))
    ser = sp.series(G, x, 0, 4).removeO()
    g = g_coefficients(4)
    for n in range(4):
        steps.append(
            prove_equal(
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
        prove_equal(
            sp.Add(*[(ser_z.coeff(z, n) - central_binomial(n)) ** 2 for n in range(6)]),
            0,
            label="(1-z)^(-1/2) coefficients == binom(2n,n)/4^n, n <= 5",
        )
    )
    S1 = sp.Add(*[central_binomial(n) * beta**n * x ** (-n) for n in range(4)])
    S2 = sp.Add(*[g[m] * x**m for m in range(4)])
    lead = sp.expand(S1 * S2).coeff(x, 0)
    steps.append(
        prove_equal(
            lead,
            sp.Add(*[coeffs[n] * beta**n for n in range(4)]),
            label="x^-1 coefficient of truncated Laurent product == k partial",
        )
    )
    with working_dps(25, guard=0):
        ks = k_series("12.54", "0.06", "1e-3", 30, 25)
        inv_sqrt_ab = 1 / mpmath.sqrt(mpmath.mpf("12.54") * mpmath.mpf("0.06"))
    notes = (
        f"k_series_coefficients(4) = {coeffs}\n"
        f"numeric: k_series(12.54, 0.06, 1e-3, 30 terms) = {mpmath.nstr(ks, 20)} "
        f"(1/sqrt(ab) = {mpmath.nstr(inv_sqrt_ab, 20)})"
    )
    return conclude(
        "k_series_leading_coefficient",
        r"Main text / Sup. Sec. III: k(\beta) = Res_{x=0} \omega (Laurent series on "
        r"|\beta|<|x|<min(1,|\alpha|)) = \sum_n binom(2n,n)(\beta/4)^n g_n; k(0) = 1/\sqrt{ab}.",
        steps,
        notes=notes,
    )

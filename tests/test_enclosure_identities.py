"""Sympy proofs of the rewritten identities the prover's enclosures rely on (issue 19, part 3).

All symbols are free (positive where the domain requires). Each test states the identity and
where it is used. The Carlson form of F (boxes.F, tail.h_eta) is not proved symbolically
(differentiating the R_F/R_J form is hard): it is checked numerically at 3 points, with mpmath
at 40 digits, against the defining quadrature of omega (test_carlson_form_of_F_numerically).
Inequalities used by the bounds (x|d| <= 1, |d| <= beta'/(2x^2), int |d| <= 2 ln 2, the
[1/2, 1] tail bound 4(sqrt 2 + 1/2), the monotonicity claims of i_+ and i_-) are not
identities and are not proved here.
"""

from __future__ import annotations

import mpmath
import sympy as sp

a, b, x, u, eta, eps, t, s, w, B = sp.symbols("a b x u eta epsilon t s w B", positive=True)
beta = sp.Symbol("beta", real=True)
rho = sp.Symbol("rho", positive=True)


def zero(expr: sp.Expr) -> bool:
    return sp.simplify(sp.expand(expr)) == 0


N = 1 - b * x
D2 = (1 - x) * (1 + b * x / a)
D2_eta = (1 - x) * (1 + eta * x)


# ---- (g - 1)/x without cancellation (boxes.g_minus_1_over_x, tail.Q_eta) -------------------
def test_square_free_numerator_in_a() -> None:
    r""":math:`N^2 - D^2 = x((1 - 2b - b/a) + x(b^2 + b/a))`."""
    assert zero(N**2 - D2 - x * ((1 - 2 * b - b / a) + x * (b**2 + b / a)))


def test_g_minus_1_as_a_quotient() -> None:
    r""":math:`g - 1 = N/D - 1 = (N^2 - D^2)/(D(N + D))` for every D > 0 (D a free symbol)."""
    Nn, D = sp.symbols("N D", positive=True)
    assert sp.simplify(Nn / D - 1 - (Nn**2 - D**2) / (D * (Nn + D))) == 0


def test_Q_closed_form_in_a() -> None:
    r"""Hence :math:`(g-1)/x = ((1-2b-b/a) + x(b^2+b/a))/(D(N+D))`: the numerator of the
    difference, reduced modulo :math:`D^2 - (1-x)(1+bx/a)` (D a free symbol), vanishes."""
    Dd = sp.Symbol("D", positive=True)
    num = (1 - 2 * b - b / a) + x * (b**2 + b / a)
    diff = sp.together((N / Dd - 1) / x - num / (Dd * (N + Dd)))
    top = sp.numer(diff)
    assert sp.rem(sp.expand(top), Dd**2 - sp.expand(D2), Dd) == 0


def test_square_free_numerator_in_eta() -> None:
    r""":math:`N^2 - D_\eta^2 = x((1 - 2b - \eta) + x(b^2 + \eta))` (tail.Q_eta); the
    numerator :math:`x(b^2 + b\eta)` of the known bug is not an identity."""
    good = x * ((1 - 2 * b - eta) + x * (b**2 + eta))
    bad = x * ((1 - 2 * b - eta) + x * (b**2 + b * eta))
    assert zero(N**2 - D2_eta - good)
    assert not zero(N**2 - D2_eta - bad)
    # and it is the a-form with b/a = eta
    assert zero(good.subs(eta, b / a) - x * ((1 - 2 * b - b / a) + x * (b**2 + b / a)))


# ---- omega and the prefactors of the Carlson form (boxes.F, tail.h_eta) ---------------------
def test_omega_as_g_over_sqrt_ab() -> None:
    r""":math:`\omega = \frac1b\frac{1-bx}{\sqrt{x(x-\beta)(1-x)(x-\alpha)}} =
    \frac{g(x)}{\sqrt{ab}\sqrt{x(x-\beta)}}`, :math:`\alpha = -a/b` (squares; both > 0)."""
    alpha = -a / b
    X = sp.Symbol("X", positive=True)  # x(x - beta) > 0
    lhs2 = (1 - b * x) ** 2 / (b**2 * X * (1 - x) * (x - alpha))
    rhs2 = ((1 - b * x) ** 2 / D2) / (a * b * X)
    assert zero(sp.together(lhs2 - rhs2))


def test_sqrt_ab_C() -> None:
    r""":math:`\sqrt{ab}\,C = b\sqrt{\frac{1-u}{(1-\beta)(1+\eta)}}`,
    :math:`C = \sqrt{(1-u)/((1-\beta)(1-\alpha))}`, :math:`\alpha = -a/b`, :math:`\eta = b/a`
    (squares; both sides > 0 for u < 1, beta < 1)."""
    om = sp.Symbol("om", positive=True)  # 1 - u
    ob = sp.Symbol("ob", positive=True)  # 1 - beta
    alpha = -a / b
    lhs2 = a * b * om / (ob * (1 - alpha))
    rhs2 = (b**2 * om / (ob * (1 + eta))).subs(eta, b / a)
    assert zero(sp.together(lhs2 - rhs2))


def test_q_alpha() -> None:
    r""":math:`q_\alpha = \frac{u - \alpha}{1 - \alpha} = \frac{1 + \eta u}{1 + \eta}`,
    :math:`\alpha = -1/\eta`."""
    alpha = -1 / eta
    assert zero(sp.together((u - alpha) / (1 - alpha) - (1 + eta * u) / (1 + eta)))


def test_carlson_form_of_F_numerically() -> None:
    r"""Not proved symbolically: :math:`F(u) = C[\frac{2(1-b)}{b}R_F(q_0,q_\beta,q_\alpha) +
    \frac23(1-u)R_J(q_0,q_\beta,q_\alpha,1)]` checked at 3 points at 40 digits against the
    defining integral :math:`\int_u^1\omega` (tanh-sinh after :math:`x = 1 - y^2`; mpmath's own
    R_F, R_J)."""
    with mpmath.workdps(40):
        for A, Bb, c, U in [("12.54", "0.06", "1e-3", "0.25"), ("3", "0.5", "-0.1", "0.3"),
                            ("100", "0.9", "0", "0.01")]:
            A, Bb, c, U = (mpmath.mpf(v) for v in (A, Bb, c, U))
            al, be = -A / Bb, -c / Bb

            def om_y(y: mpmath.mpf, Bb=Bb, be=be, al=al) -> mpmath.mpf:
                # omega with x = 1 - y^2 (dx = -2y dy, sqrt(1 - x) = y cancelled)
                X = 1 - y * y
                return 2 * (1 - Bb * X) / Bb / mpmath.sqrt(X * (X - be) * (X - al))

            quad = mpmath.quad(om_y, [0, mpmath.sqrt(1 - U) / 2, mpmath.sqrt(1 - U)])
            q0, qb, qa = U, (U - be) / (1 - be), (U - al) / (1 - al)
            C = mpmath.sqrt((1 - U) / ((1 - be) * (1 - al)))
            carlson = C * (2 * (1 - Bb) / Bb * mpmath.elliprf(q0, qb, qa)
                           + 2 * (1 - U) / 3 * mpmath.elliprj(q0, qb, qa, 1))
            assert abs(quad - carlson) < mpmath.mpf(10) ** -35 * abs(quad)


# ---- h1's closed integral and the antiderivative (boxes.h_corner, dzh_h) ---------------------
def test_antiderivative_of_dx_over_sqrt_x_x_minus_beta() -> None:
    r""":math:`\frac{d}{dx}2\ln(\sqrt x + \sqrt{x-\beta}) = 1/\sqrt{x(x-\beta)}`
    (with :math:`x - \beta = w^2`, w > 0, any real beta)."""
    bet = x - w**2
    F_ = 2 * sp.log(sp.sqrt(x) + sp.sqrt(x - beta))
    d = sp.diff(F_, x).subs(beta, bet)
    assert zero(sp.simplify(d - 1 / (sp.sqrt(x) * w)))


def test_closed_form_of_int_d() -> None:
    r""":math:`\int_u^1\big(\frac{1}{\sqrt{x(x-\beta)}} - \frac1x\big)dx =
    2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-\beta/u}}`: the right side vanishes at u = 1 and its
    u-derivative is minus the integrand (with :math:`1 - \beta/u = s^2`, s > 0)."""
    R = 2 * sp.log((1 + sp.sqrt(1 - beta)) / (1 + sp.sqrt(1 - beta / u)))
    assert sp.simplify(R.subs(u, 1)) == 0
    dR = sp.diff(R, u)
    integrand = 1 / (u * s) - 1 / u  # sqrt(u(u - beta)) = u sqrt(1 - beta/u) = u s
    assert zero(sp.simplify(dR.subs(beta, u * (1 - s**2)) + integrand))


def test_dzhanibekov_log_term() -> None:
    r""":math:`g(c) = \int_0^1\frac{dx}{\sqrt{x(x+c/b)}} = 2\ln\frac{\sqrt b+\sqrt{b+c}}{\sqrt c}`
    (Sup. Sec. IV), from the antiderivative at 1 and 0."""
    c = sp.Symbol("c", positive=True)
    bp = c / b
    anti = lambda y: 2 * sp.log(sp.sqrt(y) + sp.sqrt(y + bp))  # noqa: E731
    val = anti(1) - anti(0)
    target = 2 * sp.log((sp.sqrt(b) + sp.sqrt(b + c)) / sp.sqrt(c))
    assert zero(sp.expand_log(sp.simplify(val - target), force=True))


# ---- um.py: u^2 (h'' + h'^2) ------------------------------------------------------------------
def test_u2_hpp_plus_hp2() -> None:
    r"""With :math:`h' = 1/u - g(u)/\sqrt{u(u+\varepsilon)}` (c > 0), :math:`\rho = \varepsilon/u`,
    :math:`w = g/\sqrt{1+\rho}`: :math:`uh' = 1 - w` and :math:`u^2(h''+h'^2) = -(1-w)w -
    \frac{u g'}{\sqrt{1+\rho}} - \frac{g\rho}{2(1+\rho)^{3/2}}` (g a free function)."""
    g = sp.Function("g")
    hp = 1 / u - g(u) / sp.sqrt(u * (u + eps))
    r = eps / u
    ww = g(u) / sp.sqrt(1 + r)
    assert zero(sp.simplify(u * hp - (1 - ww)))
    lhs = u**2 * (sp.diff(hp, u) + hp**2)
    rhs = -(1 - ww) * ww - u * sp.diff(g(u), u) / sp.sqrt(1 + r) - g(u) * r / (
        2 * (1 + r) ** sp.Rational(3, 2))
    assert zero(sp.simplify((lhs - rhs).subs(eps, rho * u)))


def test_hprime_forms() -> None:
    r""":math:`\frac1u - \frac{g}{\sqrt{u(u-\beta)}} = \frac1u(1 - g/\sqrt{1 - \beta/u})`
    (boxes.h_prime), u > 0, with :math:`1 - \beta/u = s^2`."""
    G = sp.Symbol("G")
    lhs = 1 / u - G / sp.sqrt(u * (u - beta))
    rhs = (1 - G / sp.sqrt(1 - beta / u)) / u
    assert zero(sp.simplify((lhs - rhs).subs(beta, u * (1 - s**2))))


def test_g_log_derivative() -> None:
    r""":math:`(\ln g)' = \frac{1}{2(1-x)} - \frac{b}{1-bx} - \frac{b/a}{2(1+bx/a)}`
    (um.g_log_derivative) :math:`= -\frac{b}{1-bx} + \frac{1}{2(1-x)} - \frac{b}{2(a+bx)}`
    (flip L2)."""
    g = (1 - b * x) / sp.sqrt(D2)
    d = sp.diff(sp.log(g), x)
    um_form = 1 / (2 * (1 - x)) - b / (1 - b * x) - (b / a) / (2 * (1 + b * x / a))
    l2_form = -b / (1 - b * x) + 1 / (2 * (1 - x)) - b / (2 * (a + b * x))
    assert zero(sp.together(d - um_form))
    assert zero(sp.together(um_form - l2_form))


# ---- flip.py lemmas ---------------------------------------------------------------------------
def test_L1_two_branch_T() -> None:
    r"""(L1) :math:`T(u) = \int_0^u dx/\sqrt{x(x+|\beta|)} = 2\,\mathrm{asinh}\sqrt{u/|\beta|}`
    (c > 0) and :math:`\int_\beta^u dx/\sqrt{x(x-\beta)} = 2\,\mathrm{acosh}\sqrt{u/\beta}`
    (c < 0): derivatives, and T = 0 at the lower end."""
    Tp = 2 * sp.asinh(sp.sqrt(u / B))
    assert zero(sp.simplify(sp.diff(Tp, u) - 1 / sp.sqrt(u * (u + B))))
    assert Tp.subs(u, 0) == 0
    Tm = 2 * sp.acosh(sp.sqrt(u / B))
    # u > beta = B: u = B (1 + w^2)
    dTm = sp.simplify(sp.diff(Tm, u).subs(u, B * (1 + w**2)))
    assert zero(sp.simplify(dTm - 1 / sp.sqrt(B * (1 + w**2) * B * w**2)))
    assert sp.simplify(Tm.subs(u, B)) == 0


def test_L1_I_of_u() -> None:
    r"""(L1) :math:`I(u) = \int_{x_i}^u\sqrt{x/(x-\beta)}dx = u\,i_\pm(\rho)`, :math:`\rho =
    |\beta|/u`: :math:`i_+ = \sqrt{1+\rho} - \rho\,\mathrm{asinh}(\rho^{-1/2})` (c > 0, I(0) = 0)
    and :math:`i_- = \sqrt{1-\rho} + \rho\,\mathrm{acosh}(\rho^{-1/2})` (c < 0, I(beta) = 0);
    and the derivatives :math:`i_\pm'` quoted in L1."""
    ip = lambda r: sp.sqrt(1 + r) - r * sp.asinh(1 / sp.sqrt(r))  # noqa: E731
    Ip = u * ip(B / u)
    assert zero(sp.simplify(sp.diff(Ip, u) - sp.sqrt(u / (u + B))))
    assert sp.limit(Ip, u, 0, "+") == 0
    im = lambda r: sp.sqrt(1 - r) + r * sp.acosh(1 / sp.sqrt(r))  # noqa: E731
    Im = u * im(B / u)
    dIm = sp.diff(Im, u).subs(u, B * (1 + w**2))
    assert zero(sp.simplify(dIm - sp.sqrt((1 + w**2) / w**2)))
    assert sp.simplify(Im.subs(u, B)) == 0
    assert zero(sp.simplify(sp.diff(ip(rho), rho) - (1 / sp.sqrt(1 + rho)
                                                     - sp.asinh(1 / sp.sqrt(rho)))))
    # i_-' on 0 < rho < 1: rho = 1/(1 + w^2)
    dim = sp.diff(im(rho), rho) - (sp.acosh(1 / sp.sqrt(rho)) - 1 / sp.sqrt(1 - rho))
    assert zero(sp.simplify(dim.subs(rho, 1 / (1 + w**2))))


def test_L1_htilde_decomposition() -> None:
    r"""(L1) the integrand of :math:`\sqrt{ab}\tilde F - T`:
    :math:`\frac{g - 1}{\sqrt{x(x-\beta)}} = Q(x)\sqrt{x/(x-\beta)}`, Q = (g - 1)/x (x > 0,
    x - beta = w^2)."""
    G = sp.Symbol("G")
    lhs = (G - 1) / sp.sqrt(x * (x - beta))
    rhs = (G - 1) / x * sp.sqrt(x / (x - beta))
    assert zero(sp.simplify((lhs - rhs).subs(beta, x - w**2)))


def test_L2_kappa_g_terms() -> None:
    r"""(L2) :math:`(\ln g)' - \kappa_g` is a sum of three terms, each a product of
    non-negative factors on :math:`0 \le x < 1`, :math:`0 < b < 1`:
    :math:`\frac{b}{1-b} - \frac{b}{1-bx} = \frac{b^2(1-x)}{(1-b)(1-bx)}`,
    :math:`\frac{1}{2(1-x)} - \frac12 = \frac{x}{2(1-x)}`,
    :math:`\frac{b}{2a} - \frac{b}{2(a+bx)} = \frac{b^2x}{2a(a+bx)}`."""
    assert zero(sp.together(b / (1 - b) - b / (1 - b * x)
                            - b**2 * (1 - x) / ((1 - b) * (1 - b * x))))
    assert zero(sp.together(1 / (2 * (1 - x)) - sp.Rational(1, 2) - x / (2 * (1 - x))))
    assert zero(sp.together(b / (2 * a) - b / (2 * (a + b * x))
                            - b**2 * x / (2 * a * (a + b * x))))
    kappa = sp.Rational(1, 2) - b / (1 - b) - b / (2 * a)
    dlog = -b / (1 - b * x) + 1 / (2 * (1 - x)) - b / (2 * (a + b * x))
    terms = (b**2 * (1 - x) / ((1 - b) * (1 - b * x)) + x / (2 * (1 - x))
             + b**2 * x / (2 * a * (a + b * x)))
    assert zero(sp.together(dlog - kappa - terms))


def test_L3_substitution_and_limit() -> None:
    r"""(L3) with :math:`x = |\beta|t`: :math:`\frac{g(x)dx}{\sqrt{x(x+|\beta|)}} =
    \frac{g(|\beta|t)dt}{\sqrt{t(t+1)}}`, and :math:`K(0^+) = \int_0^1\frac{dt}{\sqrt{t(t+1)}}
    = 2\ln(1+\sqrt2)`."""
    G = sp.Symbol("G")
    lhs = G * B / sp.sqrt(B * t * (B * t + B))
    assert zero(sp.simplify(lhs - G / sp.sqrt(t * (t + 1))))
    anti = 2 * sp.asinh(sp.sqrt(t))  # an antiderivative of 1/sqrt(t(t + 1))
    assert zero(sp.simplify(sp.diff(anti, t) - 1 / sp.sqrt(t * (t + 1))))
    K0 = anti.subs(t, 1) - anti.subs(t, 0)
    assert zero(sp.simplify(K0.rewrite(sp.log) - 2 * sp.log(1 + sp.sqrt(2))))


def test_L4_c_star() -> None:
    r"""(L4) :math:`g\sqrt{1-x} = (1-bx)/\sqrt{1+bx/a}`, so :math:`g \le (1-x)^{-1/2}`;
    :math:`C_* = \int_0^1 dt/\sqrt{t(1-t^2)} = \frac12 B(\frac14,\frac12) =
    \Gamma(\frac14)\Gamma(\frac12)/(2\Gamma(\frac34))` (flip.c_star) via :math:`t^2 = v`."""
    g = (1 - b * x) / sp.sqrt(D2)
    assert zero(sp.simplify(g * sp.sqrt(1 - x) - (1 - b * x) / sp.sqrt(1 + b * x / a)))
    v = sp.Symbol("v", positive=True)
    # t = sqrt(v): dt/sqrt(t (1 - t^2)) = v^(-3/4) (1 - v)^(-1/2) dv / 2
    tt = sp.sqrt(v)
    jac = sp.diff(tt, v) / sp.sqrt(tt * (1 - tt**2))
    assert zero(sp.simplify(jac - v ** sp.Rational(-3, 4) * (1 - v) ** sp.Rational(-1, 2) / 2))
    # the Euler integral of B(1/4, 1/2) (v^(p-1) (1-v)^(q-1), p = 1/4, q = 1/2) over 2, and
    # B(p, q) = Gamma(p) Gamma(q)/Gamma(p + q), as flip.c_star computes it
    code = sp.gamma(sp.Rational(1, 4)) * sp.gamma(sp.Rational(1, 2)) / sp.gamma(
        sp.Rational(3, 4)) / 2
    assert zero(sp.gammasimp(sp.beta(sp.Rational(1, 4), sp.Rational(1, 2)).rewrite(sp.gamma)
                             / 2 - code))
    with mpmath.workdps(30):  # the Euler integral itself, numerically (t = s^2, y-split)
        val = mpmath.quad(lambda q: 2 / mpmath.sqrt(1 - q**4), [0, mpmath.sqrt(0.5)]) + \
            mpmath.quad(lambda y: 2 / mpmath.sqrt((1 - y * y) * (2 - y * y)),
                        [0, mpmath.sqrt(0.5)])
        assert abs(val - mpmath.beta(0.25, 0.5) / 2) < mpmath.mpf(10) ** -25


def test_L5_domega_da() -> None:
    r"""(L5) :math:`\partial\omega/\partial a = -\omega/(2(a + bx))`, :math:`\alpha = -a/b`."""
    X = sp.Symbol("X", positive=True)  # x (x - beta) (1 - x)
    om = (1 - b * x) / (b * sp.sqrt(X * (x + a / b)))
    assert zero(sp.simplify(sp.diff(om, a) + om / (2 * (a + b * x))))

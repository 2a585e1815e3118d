"""Tests that kill the value-changing mutants of the certified layer (issue 19, part 4).

``benchmarks/mutation_score.py`` runs a one-token mutation sampler over the enclosures of
``riemann_tre.certify`` (and the Carlson / Landen evaluators); every mutant that changed a value
of an enclosure (a coefficient, a sign, an exponent, the corner taken for a monotone bound, a
remainder term) and survived the other tests is killed here.

Provenance of every known answer (none comes from ``riemann_tre``):

* the definitions of Sup. Sec. III and Eq. (3), (5), evaluated by mpmath tanh-sinh quadrature
  inside ``mpmath.workdps(...)`` (20 to 40 digits; the square-root end point x = 1 removed by
  x = 1 - s^2): :math:`g(x) = (1-bx)/\\sqrt{(1-x)(1+bx/a)}`,
  :math:`\\eta = b/a`, :math:`Q = (g-1)/x`, :math:`h_2(u) = \\int_u^1 Q`,
  :math:`F(u) = \\int_u^1\\omega`,
  :math:`\\omega = (1/b)(1-bx)/\\sqrt{x(x-\\beta)(1-x)(x-\\alpha)}`,
  :math:`h = \\sqrt{ab}F + \\ln u`, :math:`h_1 = h - h_2`; Carlson's :math:`R_F`, :math:`R_J`
  from their defining integrals; derivatives by ``mpmath.diff`` of these;
* closed forms: :math:`M(u_0) = 2\\ln(1+\\sqrt2)/\\sqrt{1-u_0} + 2\\ln 2`,
  :math:`c_T = b e^{-2\\pi\\sqrt{ab} - M(u_0)}`, :math:`Q(0) = 1/2 - b - \\eta/2` (Taylor),
  :math:`\\int_u^1 d = 2\\ln\\frac{1+\\sqrt{1-\\beta}}{1+\\sqrt{1-\\beta/u}}`,
  :math:`T(u) = 2\\,\\mathrm{asinh}\\sqrt{u/|\\beta|}` or
  :math:`2\\,\\mathrm{acosh}\\sqrt{u/\\beta}`,
  :math:`C_* = B(1/4, 1/2)/2`, Dzhanibekov :math:`J(c) = \\int (c + b\\cos^2\\psi)^{-3/2}`;
* roots: the zero of :math:`G'` (u_m) by ``mpmath.findroot`` on the quadrature of the
  definition; for the Krawczyk problems, the sign change of :math:`\\Phi` (from the
  definitions) across the certified interval;
* the bodies of the paper (Sup. Sec. I, Table 1; Fig. 8, Fig. 9) and the domains of the
  statements (Sup. Sec. III, V), for the chart domains.

Each test asks that an enclosure of a small box (or of an exact point) **contains** the value
of the definition at a point of the box and is **tight** (a radius bound), so that a wrong
coefficient moves it off the value.
"""

from __future__ import annotations

from fractions import Fraction as Q

import flint
import mpmath
import pytest

from riemann_tre.certify import boxes as bx
from riemann_tre.certify import flip, krawczyk, um
from riemann_tre.certify import tail as tl
from riemann_tre.certify.registry import build
from riemann_tre.core.precision import working_dps

arb = flint.arb
DPS = 40  # digits of the mpmath references


# ------------------------------------------------------------------------------ references
def mp(q) -> mpmath.mpf:
    q = Q(q)
    return mpmath.mpf(q.numerator) / q.denominator


def g_ref(x, b, eta):
    """g(x) = (1 - bx)/sqrt((1 - x)(1 + eta x)), eta = b/a (Sup. Sec. III)."""
    return (1 - b * x) / mpmath.sqrt((1 - x) * (1 + eta * x))


def _pts(lo, hi, scale):
    """Break points lo, lo + scale, lo + 2 scale, lo + 4 scale, ... below hi, then hi."""
    pts, s = [lo], scale
    while lo + s < hi:
        pts.append(lo + s)
        s *= 2
    return [*pts, hi]


def quad1(k, u, scale):
    """int_u^1 k(x, sqrt(1 - x))/sqrt(1 - x) dx: tanh-sinh on [u, m] (break points geometric
    in ``scale``, for the singularities at the lower end) and, on [m, 1], m = max(u, 1/2),
    the substitution x = 1 - s^2 that removes the square-root singularity at x = 1."""
    one = mpmath.mpf(1)
    m = max(u, one / 2)
    total = mpmath.mpf(0)
    if u < m:
        total += mpmath.quad(lambda x: k(x, mpmath.sqrt(1 - x)) / mpmath.sqrt(1 - x),
                             _pts(u, m, scale))
    return total + mpmath.quad(lambda t: 2 * k(1 - t * t, t), [0, mpmath.sqrt(1 - m)])


def kg(x, b, eta):
    """sqrt(1 - x) g(x) = (1 - bx)/sqrt(1 + eta x)."""
    return (1 - b * x) / mpmath.sqrt(1 + eta * x)


def h2_ref(u, b, eta):
    """h2(u) = int_u^1 (g - 1)/x dx."""
    return quad1(lambda x, s: (kg(x, b, eta) - s) / x, u, max(u, mpmath.mpf(1) / 64))


def _scale(u, beta):
    return max(u - max(beta, 0), abs(beta), mpmath.mpf(10) ** -30)


def sabF_eta_ref(u, b, eta, beta):
    """sqrt(ab) F(u) = int_u^1 g(x)/sqrt(x (x - beta)) dx (omega times sqrt(ab), with
    x - alpha = (1 + eta x)/eta), valid at eta = 0 (a = infinity)."""
    return quad1(lambda x, s: kg(x, b, eta) / mpmath.sqrt(x * (x - beta)), u, _scale(u, beta))


def F_ref(a, b, c, u):
    """F(u) = int_u^1 omega, omega = (1/b)(1 - bx)/sqrt(x (x - beta)(1 - x)(x - alpha))."""
    alpha, beta = -a / b, -c / b
    return quad1(lambda x, s: (1 - b * x) / (b * mpmath.sqrt(x * (x - beta) * (x - alpha))),
                 u, _scale(u, beta))


def h_ref(a, b, c, u):
    """h(u) = sqrt(ab) F(u) + ln u (Eq. 5)."""
    return mpmath.sqrt(a * b) * F_ref(a, b, c, u) + mpmath.log(u)


def hprime_ref(a, b, c, u):
    """h'(u) = 1/u - sqrt(ab) omega(u)/du (F' = -omega/du)."""
    alpha, beta = -a / b, -c / b
    w = (1 - b * u) / (b * mpmath.sqrt(u * (u - beta) * (1 - u) * (u - alpha)))
    return 1 / u - mpmath.sqrt(a * b) * w


def M_ref(u0):
    return 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(1 - u0) + 2 * mpmath.log(2)


def rf_ref(x, y, z):
    """R_F = (1/2) int_0^inf dt / sqrt((t+x)(t+y)(t+z))."""
    return mpmath.quad(lambda t: 1 / mpmath.sqrt((t + x) * (t + y) * (t + z)),
                       [0, 1, 10, mpmath.inf]) / 2


def rj_ref(x, y, z, p):
    """R_J = (3/2) int_0^inf dt / ((t+p) sqrt((t+x)(t+y)(t+z)))."""
    return 3 * mpmath.quad(lambda t: 1 / ((t + p) * mpmath.sqrt((t + x) * (t + y) * (t + z))),
                           [0, 1, 10, mpmath.inf]) / 2


def meets(ball: flint.arb, ref, tol=1e-18) -> bool:
    """The ball is finite and meets [ref - tol, ref + tol] (ref from mpmath at DPS digits)."""
    with working_dps(DPS):
        return ball.is_finite() and bool(ball.overlaps(arb(mpmath.nstr(ref, DPS), tol)))


def E(q) -> flint.arb:
    return bx.exact(Q(q))


# ------------------------------------------------------------------------------ Q, g
@pytest.mark.parametrize("b, eta, x", [("1/2", "1/3", "9/10"), ("3/50", "9/2500000", "1/2"),
                                       ("1/100", "1", "2/5"), ("1/5", "0", "1/3")])
def test_Q_and_g_contain_the_definition(b, eta, x):
    # b < 1 and eta > 0: the case that caught Q_eta's b*eta for eta (issue 19)
    with mpmath.workdps(DPS):
        B, H, X = mp(b), mp(eta), mp(x)
        g = g_ref(X, B, H)
        q = (g - 1) / X
    with working_dps(30):
        e = tl.Q_eta(E(x), E(b), E(eta))
        assert e.rad() < 1e-30 and meets(e, q)
        if Q(eta) > 0:
            a = E(Q(b) / Q(eta))
            for ball, ref in ((bx.g_minus_1_over_x(E(x), a, E(b)), q), (bx.g(E(x), a, E(b)), g)):
                assert ball.rad() < 1e-30 and meets(ball, ref)


@pytest.mark.parametrize("b, eta", [("1/10", "1/2"), ("3/5", "0")])
def test_Q_at_zero_is_the_taylor_coefficient(b, eta):
    # g = 1 + (1/2 - b - eta/2) x + O(x^2)
    with mpmath.workdps(DPS):
        ref = mp(Q(1, 2) - Q(b) - Q(eta) / 2)
    with working_dps(30):
        assert meets(tl.Q_eta(arb(0), E(b), E(eta)), ref)


# ------------------------------------------------------------------------------ M, c_T, tau
@pytest.mark.parametrize("u0", ["1/2", "1/4", "9/10"])
def test_M_and_c_T_closed_forms(u0):
    a, b = Q("12.54"), Q("0.06")
    with mpmath.workdps(DPS):
        m = M_ref(mp(u0))
        cT = mp(b) * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(mp(a) * mp(b)) - m)
    with working_dps(30):
        assert meets(bx.M(E(u0)), m)
        assert meets(bx.c_T(E(a), E(b), E(u0)) / cT, 1, 1e-25)
        assert meets(bx.c_of_s(E("-1/3"), E(a), E(b), E(u0)) / cT, mpmath.mpf(-1) / 3, 1e-25)


def test_u_of_tau():
    beta_abs, u0, tau = Q(1, 10**6), Q(1, 2), Q(3, 10)
    with mpmath.workdps(DPS):
        u = mp(beta_abs) ** (1 - mp(tau)) * mp(u0) ** mp(tau)
    with working_dps(30):
        uu, lnu, rho_inv = bx.u_of_tau(E(tau), E(beta_abs), E(u0))
        assert meets(uu, u, 1e-30) and meets(lnu, mpmath.log(u))
        assert meets(rho_inv, u / mp(beta_abs), 1e-20)
        assert rho_inv.rad() < 1e-20


# ------------------------------------------------------------------------------ R_F, R_J
def test_monotone_carlson_enclosures_take_both_corners():
    lo, hi = (Q(1, 5), Q(1, 2), Q(3, 4)), (Q(3, 10), Q(3, 5), Q(1))
    with mpmath.workdps(30):
        rf = [rf_ref(*map(mp, c)) for c in (lo, hi)]
        rj = [rj_ref(*map(mp, c), 1) for c in (lo, hi)]
        rf_in = rf_ref(mp("0.25"), mp("0.55"), mp("0.9"))
    with working_dps(20):
        bs = [bx.ball((l_, h_)) for l_, h_ in zip(lo, hi)]
        ef, ej = bx.rf_enclosure(*bs), bx.rj_enclosure(*bs, arb(1))
        for e, (top, bot) in ((ef, rf), (ej, rj)):
            # the enclosure is the hull of the two corners: both ends are values (up to the
            # 30-bit radius of the input balls)
            assert meets(arb(e.upper()), top, 1e-8) and meets(arb(e.lower()), bot, 1e-8)
        assert meets(ef, rf_in, 1e-12)



def test_carlson_enclosures_at_a_box_starting_at_zero():
    """boxes.py ``_ends`` (``arb(0) if lo < 0 else arb(lo)``): the ball of [0, 1e-5] reaches
    below 0 by the rounding of its radius, and its lower end must be clamped to 0, not moved:
    the enclosures' top is R_F(0, y, z), R_J(0, y, z, 1) (DLMF 19.16.1-2 by mpmath; with
    ``arb(1)`` the top was the value at x = 1 and missed them)."""
    with mpmath.workdps(30):
        rf0 = rf_ref(mp(0), mp("0.5"), mp("0.75"))
        rj0 = rj_ref(mp(0), mp("0.5"), mp("0.75"), 1)
    with working_dps(20):
        x = bx.ball((Q(0), Q(1, 100000)))
        assert x.lower() < 0  # the case of the clamp
        y, z = bx.ball((Q(1, 2), Q(1, 2))), bx.ball((Q(3, 4), Q(3, 4)))
        assert meets(bx.rf_enclosure(x, y, z), rf0, 1e-12)
        assert meets(bx.rj_enclosure(x, y, z, arb(1)), rj0, 1e-12)

# ------------------------------------------------------------------------------ F, h, h'
@pytest.mark.parametrize("a, b, c, u", [("12.54", "0.06", "1e-6", "1/8"),
                                        ("12.54", "0.06", "-1e-6", "1/8"),
                                        ("3", "0.3", "0", "0.4"),
                                        ("2", "0.5", "0.01", "0")])
def test_F_and_h_at_exact_points(a, b, c, u):
    with mpmath.workdps(DPS):
        A, B, C, U = mp(a), mp(b), mp(c), mp(u)
        Fv = F_ref(A, B, C, U)
    with working_dps(30):
        e = bx.F(E(a), E(b), E(c), E(u))
        assert e.rad() < 1e-25 and meets(e, Fv, 1e-18)
        # u - beta formed by the caller
        e2 = bx.F(E(a), E(b), E(c), E(u), u_minus_beta=E(Q(u) + Q(c) / Q(b)))
        assert e2.rad() < 1e-25 and meets(e2, Fv, 1e-18)
        if Q(u) > 0:
            with mpmath.workdps(DPS):
                hv = mpmath.sqrt(A * B) * Fv + mpmath.log(U)
            eh = bx.h(E(a), E(b), E(c), E(u))
            assert eh.rad() < 1e-25 and meets(eh, hv, 1e-18)


def test_h_on_a_small_box_contains_an_inner_point():
    a, b, c = Q("12.54"), Q("0.06"), Q("2e-7")
    with mpmath.workdps(DPS):
        hv = h_ref(mp(a), mp(b), mp(c), mp("0.3"))
    with working_dps(20):
        e = bx.h(E(a), E(b), E(c), bx.ball((Q("0.2999"), Q("0.3001"))))
        assert e.rad() < 1e-3 and meets(e, hv)


@pytest.mark.parametrize("c", ["1e-5", "-1e-5"])
def test_h_prime_with_and_without_rho(c):
    a, b, u = Q("12.54"), Q("0.06"), Q(1, 1000)
    with mpmath.workdps(DPS):
        ref = hprime_ref(mp(a), mp(b), mp(c), mp(u))
    with working_dps(30):
        e = bx.h_prime(E(a), E(b), E(c), E(u))
        assert e.rad() < 1e-20 and meets(e, ref, 1e-20)
        rho = E(abs(Q(c)) / Q(b) / u)
        e2 = bx.h_prime(E(a), E(b), E(c), E(u), rho=rho)
        assert e2.rad() < 1e-20 and meets(e2, ref, 1e-20)


# ------------------------------------------------------------------------------ tail: h_eta
@pytest.mark.parametrize("b, eta, beta, u", [("1/2", "1/3", "0", "1/4"),
                                             ("3/50", "0", "-1e-6", "1/100"),
                                             ("3/50", "1/10", "1e-6", "1/3"),
                                             ("1/5", "0", "0", "1/2")])
def test_h_eta_at_exact_points(b, eta, beta, u):
    with mpmath.workdps(DPS):
        ref = sabF_eta_ref(mp(u), mp(b), mp(eta), mp(beta)) + mpmath.log(mp(u))
    with working_dps(30):
        e = tl.h_eta(E(b), E(eta), E(beta), E(u))
        assert e.rad() < 1e-25 and meets(e, ref, 1e-18)
        e2 = tl.h_eta(E(b), E(eta), E(beta), E(u), u_minus_beta=E(Q(u) - Q(beta)))
        assert e2.rad() < 1e-25 and meets(e2, ref, 1e-18)


@pytest.mark.parametrize("b, eta, lo, hi, u", [("1/2", "1/3", "1/5", "41/200", "0.2025"),
                                               ("3/50", "0", "0", "1/1000", "0"),
                                               ("1/10", "1/4", "0", "1/1000", "0.0005")])
def test_h2_enclosures_contain_an_inner_point(b, eta, lo, hi, u):
    with mpmath.workdps(DPS):
        ref = h2_ref(mp(u), mp(b), mp(eta))
    with working_dps(20):
        e = tl.h2_eta(E(b), E(eta), Q(lo), Q(hi))
        assert e.rad() < 2e-3 and meets(e, ref)
        if Q(eta) > 0:
            e2 = bx.h2_enclosure(E(Q(b) / Q(eta)), E(b), Q(lo), Q(hi))
            assert e2.rad() < 2e-3 and meets(e2, ref)


@pytest.mark.parametrize("b, eta, X", [("1/2", "1/3", "1/64"), ("3/50", "0", "1/8"),
                                       ("9/10", "2", "1/2")])
def test_tail_bounds_bound_the_integral(b, eta, X):
    with mpmath.workdps(20):
        Bv, Hv, Xv = mp(b), mp(eta), mp(X)
        true = quad1(lambda x, s: abs(kg(x, Bv, Hv) - s) / x**2, Xv, Xv)
    with working_dps(20):
        ts = [tl.tail_bound_eta(E(b), E(eta), E(X))]
        if Q(eta) > 0:
            ts.append(bx.tail_bound(E(Q(b) / Q(eta)), E(b), E(X)))
        for t in ts:
            assert t.lower() >= arb(mpmath.nstr(true, 20)) and t.upper() < true + 12


# ------------------------------------------------------------------------------ corner
@pytest.mark.parametrize("sgn", [1, -1])
@pytest.mark.parametrize("part", ["h", "h1"])
def test_corner_enclosures_contain_h_and_h1(sgn, part):
    # u <= X with |beta| < u: h(u) by quadrature; h1 = h - h2
    a, b, X = Q(40), Q(1, 2), Q(1, 2**12)
    beta_abs, u = Q(1, 10**7), Q(1, 10**4)
    c = -sgn * Q(b) * beta_abs  # beta = sgn |beta|
    with mpmath.workdps(DPS):
        A, B, C, U = mp(a), mp(b), mp(c), mp(u)
        hv = h_ref(A, B, C, U)
        ref = hv if part == "h" else hv - h2_ref(U, B, B / A)
    with working_dps(20):
        rho = E(beta_abs / u)
        e1 = bx.h_corner(E(a), E(b), None, rho, E(Q(1, 2)), E(X), beta=E(sgn * beta_abs),
                         part=part)
        e2 = tl.h_corner_eta(E(b), E(b / a), E(sgn * beta_abs), rho, E(X), part=part)
        for e in (e1, e2):
            assert e.rad() < 1e-3 and meets(e, ref)


def test_h_corner_with_the_s_coordinate():
    a, b, u0, X = Q("12.54"), Q("0.06"), Q(1, 2), Q(1, 2**12)
    s, u = Q(-1, 2), Q(1, 10**4)
    with mpmath.workdps(DPS):
        A, B = mp(a), mp(b)
        c = mp(s) * B * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(A * B) - M_ref(mp(u0)))
        hv = h_ref(A, B, c, mp(u))
        rho = abs(c / B) / mp(u)
    with working_dps(20):
        e = bx.h_corner(E(a), E(b), E(s), arb(mpmath.nstr(rho, 30)), E(u0), E(X))
        assert e.rad() < 1e-3 and meets(e, hv)


# ------------------------------------------------------------------------------ Dzhanibekov h
@pytest.mark.parametrize("lo, hi, c", [("1/100", "1/100", "1/100"), ("0", "1e-6", "1e-6")])
def test_dzh_h(lo, hi, c):
    a, b = Q("2.92"), Q("0.097")
    with mpmath.workdps(DPS):
        A, B, C = mp(a), mp(b), mp(c)
        ref = (mpmath.sqrt(A * B) * F_ref(A, B, C, mpmath.mpf(0))
               - 2 * mpmath.log((mpmath.sqrt(B) + mpmath.sqrt(B + C)) / mpmath.sqrt(C)))
    with working_dps(20):
        e = bx.dzh_h(E(a), E(b), Q(lo), Q(hi))
        assert e.rad() < 4e-3 and meets(e, ref)


# ------------------------------------------------------------------------------ beta_cap
@pytest.mark.parametrize("T, u0, K", [(Q(1000), Q(1, 2), None), (Q(50), Q(1, 4), Q(3))])
def test_beta_cap_is_the_largest_power_of_ten_above_the_bound(T, u0, K):
    with mpmath.workdps(DPS):
        m = mp(K) if K is not None else M_ref(mp(u0))
        bound = mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(mp(T)) - m)
    B = tl.beta_cap(T, u0, K)
    assert mp(B) >= bound > mp(B) / 10


# ------------------------------------------------------------------------------ um
def test_g_log_derivative_gprime_and_s2():
    a, b, x, eps = Q("12.54"), Q("0.06"), Q(1, 7), Q(1, 10**5)
    with mpmath.workdps(DPS):
        A, B, X, EPS = mp(a), mp(b), mp(x), mp(eps)
        eta = B / A
        gp = mpmath.diff(lambda t: g_ref(t, B, eta), X)
        gl = gp / g_ref(X, B, eta)

        def hp(u):
            return hprime_ref(A, B, B * EPS, u)

        s2 = X**2 * (mpmath.diff(hp, X) + hp(X) ** 2)
    with working_dps(30):
        assert meets(um.g_log_derivative(E(x), E(a), E(b)), gl, 1e-25)
        assert meets(um.gprime(E(x), E(a), E(b)), gp, 1e-25)
        assert meets(um.s2_hpp_hp2(E(a), E(b), E(eps), E(x)), s2, 1e-20)


def test_newton_u_m_is_the_zero_of_G_prime():
    a, b, c = Q("12.54"), Q("0.06"), Q("1e-8")
    with mpmath.workdps(30):
        A, B, C = mp(a), mp(b), mp(c)
        sab = mpmath.sqrt(A * B)

        def Gp(t):
            u = mpmath.exp(t)
            return mpmath.exp(-2 * mpmath.pi * sab + h_ref(A, B, C, u)) * hprime_ref(A, B, C, u) - 1

        um_ref = mpmath.exp(mpmath.findroot(Gp, mpmath.log(mpmath.mpf("3.5e-5"))))
        hp = hprime_ref(A, B, C, um_ref)
    e = um.newton_u_m("12.54", "0.06", "1e-8")
    assert mp(e.lo) < um_ref < mp(e.hi) and e.hi - e.lo < Q(1, 10**12)
    assert meets(e.ball, um_ref, 1e-20)
    assert meets(e.ratio_to_beta, um_ref / (C / B), 1e-12)
    assert meets(e.hprime, hp, 1e-8)


def test_newton_u_m_encloses_h_over_its_interval(monkeypatch):
    # every enclosure of h over a ball U that the interval Newton step uses (for G'') must
    # contain h at the midpoint of U: u - beta = u + |beta| for c > 0
    a, b, c = Q("12.54"), Q("0.06"), Q("1e-8")
    real_h, seen = bx.h, []

    def spy(A, B, C, U, **kw):
        out = real_h(A, B, C, U, **kw)
        if not U.is_exact() and U.rad() > 0:
            seen.append((arb(U.mid()), out))
        return out

    monkeypatch.setattr(um.bx, "h", spy)
    um.newton_u_m("12.54", "0.06", "1e-8")
    assert seen
    for mid, out in seen[:2]:
        with mpmath.workdps(30):
            ref = h_ref(mp(a), mp(b), mp(c), mpmath.mpf(mid.str(40, radius=False)))
        assert meets(out, ref, 1e-12)


# ------------------------------------------------------------------------------ builders
RAC = {"a": "12.54", "b": "0.06"}
U0 = Q(1, 2)


def pt(**kw) -> dict:
    """An exact point box of a chart."""
    return {k: (Q(v), Q(v)) for k, v in kw.items()}


def c_ref(s, a=RAC["a"], b=RAC["b"], u0=U0):
    """c = s b exp(-2 pi sqrt(ab) - M(u0))."""
    A, B = mp(a), mp(b)
    return mp(s) * B * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(A * B) - M_ref(mp(u0)))


def G_minus_prime_ref(a, b, c, u):
    """-G'(u) = 1 - exp(-2 pi sqrt(ab) + h(u)) h'(u)."""
    return 1 - mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(a * b) + h_ref(a, b, c, u)) * hprime_ref(
        a, b, c, u)


def _check(ineq, chart, box, ref, *, tol=1e-15, rad=1e-12, upper=True):
    with working_dps(30):
        v = ineq.at_point(chart, box)
        assert v.rad() < rad and meets(v, ref, tol), (ineq.id, chart, v, ref)
        if upper:
            w = ineq.upper(chart, box)
            assert w.rad() < rad and meets(w, ref, tol), (ineq.id, chart, w, ref)


def test_h_bound_far_corner_and_c_charts():
    with mpmath.workdps(30):
        A, B = mp(RAC["a"]), mp(RAC["b"])
        c = c_ref("1/2")
        far = abs(h_ref(A, B, c, mp("1/4"))) - M_ref(mp(U0))
        cn = c_ref("-1/2")
        u = abs(cn / B) / mp("1/2")
        corner = abs(h_ref(A, B, cn, u)) - M_ref(mp(U0))
        cc = abs(h_ref(A, B, mp("1e-7"), mp("1/4"))) - 3
    ineq = build("h_bound")
    _check(ineq, "far", pt(**RAC, s="1/2", u="1/4"), far)
    _check(ineq, "corner", pt(**RAC, s="-1/2", rho="1/2"), corner, upper=False)
    with working_dps(20):
        w = ineq.upper("corner", pt(**RAC, s="-1/2", rho="1/2"))
        assert w.rad() < 0.2 and meets(w, corner)
    ineq = build("h_bound", {"c": "1e-7", "K": "3"})
    _check(ineq, "far", pt(**RAC, c="1e-7", u="1/4"), cc)


def test_hprime_inequalities_on_the_log_chart():
    s, tau = Q(1, 2), Q(1, 3)
    with mpmath.workdps(30):
        A, B = mp(RAC["a"]), mp(RAC["b"])
        cn, cp = c_ref(-s), c_ref(s)
        ba = abs(cn / B)
        u = ba ** (1 - mp(tau)) * mp(U0) ** mp(tau)
        neg = hprime_ref(A, B, cn, u) + mpmath.mpf(1) / 2
        r = 1 / u - 1 / (mpmath.sqrt(u * (u + ba)) * mpmath.sqrt(1 - u))
        le_r = hprime_ref(A, B, cp, u) - r
        us = mpmath.sqrt(ba) ** (1 - mp(tau)) * mp(U0) ** mp(tau)
        sq = hprime_ref(A, B, cp, us)
        at_u0 = hprime_ref(A, B, cp, mp(U0))
        t = mpmath.sqrt(ba)
        equiv = (hprime_ref(A, B, cp, t) / (1 / t - 1 / mpmath.sqrt(t * (t + ba)))
                 - mpmath.mpf(1) / 2)
    _check(build("hprime_c_neg"), "log", pt(**RAC, s=-s, tau=tau), neg, rad=1e-8)
    _check(build("hprime_le_r"), "log", pt(**RAC, s=s, tau=tau), le_r, rad=1e-8)
    _check(build("hprime_nonpos_sqrt"), "log", pt(**RAC, s=s, tau=tau), sq, rad=1e-8)
    _check(build("hprime_at_u0"), "c", pt(**RAC, s=s), at_u0)
    _check(build("hprime_equiv_sqrt"), "c", pt(**RAC, s=s), equiv, tol=1e-10, rad=1e-8)


@pytest.mark.parametrize("cid, sign", [("thm1_upper", -1), ("thm1_upper_corrected", 1)])
def test_F_at_the_bounds_of_theorem_1(cid, sign):
    with mpmath.workdps(30):
        A, B = mp(RAC["a"]), mp(RAC["b"])
        c = c_ref("1/2")
        u = mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(A * B) + sign * M_ref(mp(U0)))
        ref = F_ref(A, B, c, u) - 2 * mpmath.pi
        f_u0 = F_ref(A, B, c, mp(U0)) - 2 * mpmath.pi
    _check(build(cid), "c", pt(**RAC, s="1/2"), ref)
    _check(build("f_u0"), "c", pt(**RAC, s="1/2"), f_u0)
    # B = exp(-2 pi sqrt(ab) + M) > 1 (ab = 1/100): F(min(B, 1)) - 2 pi = -2 pi
    small = build("thm1_upper_corrected", {"a": 1, "b": "0.01"})
    with working_dps(20):
        assert meets(small.upper("c", pt(a=1, b="0.01", s="1/2")), -2 * mpmath.pi, 1e-15)


@pytest.mark.parametrize("s", ["1/2", "-1/2"])
def test_thm1_lower_is_two_pi_minus_F_at_beta(s):
    with mpmath.workdps(30):
        A, B = mp(RAC["a"]), mp(RAC["b"])
        c = c_ref(s)
        ref = 2 * mpmath.pi - F_ref(A, B, c, abs(c / B))
    ineq = build("thm1_lower", {"X": Q(1, 2**12)})
    with working_dps(20):
        for f in (ineq.at_point, ineq.upper):
            v = f("c", pt(**RAC, s=s))
            assert v.rad() < 0.05 and meets(v, ref), (v, ref)


def test_h1_and_h2_bounds():
    with mpmath.workdps(30):
        A, B = mp(RAC["a"]), mp(RAC["b"])
        bound = 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(1 - mp(U0))
        c, u = c_ref("1/2"), mp("1/4")
        far = abs(h_ref(A, B, c, u) - h_ref(A, B, 0, u)) - bound
        ur = abs(c / B) / mp("1/2")
        corner = abs(h_ref(A, B, c, ur) - h2_ref(ur, B, B / A)) - bound
        h2 = abs(h2_ref(u, B, B / A)) - 2 * mpmath.log(2)
        beta = -c / B
        K = 2 * mpmath.log((1 + mpmath.sqrt(1 - beta)) / (1 + mpmath.sqrt(1 - beta / u)))
        step = abs(h_ref(A, B, c, u) - h_ref(A, B, 0, u)) - abs(K) / mpmath.sqrt(1 - mp(U0))
    _check(build("h1_bound"), "far", pt(**RAC, s="1/2", u="1/4"), far, tol=1e-12, rad=1e-10)
    with working_dps(20):
        v = build("h1_bound").upper("corner", pt(**RAC, s="1/2", rho="1/2"))
        assert v.rad() < 0.2 and meets(v, corner)
    _check(build("h2_bound"), "u", pt(**RAC, u="1/4"), h2, rad=1e-10)
    _check(build("h1_step"), "far", pt(**RAC, s="1/2", u="1/4"), step, tol=1e-12, rad=1e-10)


def test_dzh_h_bound_at_a_point():
    a, b, c = Q("2.92"), Q("0.097"), Q(1, 100)
    with mpmath.workdps(30):
        A, B, C = mp(a), mp(b), mp(c)
        ref = abs(mpmath.sqrt(A * B) * F_ref(A, B, C, mpmath.mpf(0))
                  - 2 * mpmath.log((mpmath.sqrt(B) + mpmath.sqrt(B + C)) / mpmath.sqrt(C)))
        ref -= 2 * mpmath.log(2)
    _check(build("dzh_h_bound"), "c", pt(a=a, b=b, c=c), ref)


def test_g_charts_and_the_majorant():
    with mpmath.workdps(DPS):
        A, B, X = mp(RAC["a"]), mp(RAC["b"]), mp("1/4")
        eta = B / A
        mgl = -mpmath.diff(lambda t: mpmath.log(g_ref(t, B, eta)), X)
        q = abs((g_ref(X, B, eta) - 1) / X) - mpmath.mpf(3) / 4
        bm, th = mp("3/50"), mp("1/2")
        e2 = 2 * (1 - bm) * th
        r = mpmath.sqrt(1 - X)
        near = -(g_ref(X, bm, e2) - 1) / X - 1 / (r * (1 + r))
        y = mp("1/2")
        x1 = 1 - y * y
        far = 2 * y - 1 - y * g_ref(x1, bm, e2)
    _check(build("g_increasing"), "x", pt(**RAC, x="1/4"), mgl, tol=1e-20)
    _check(build("hprime_minus_approx"), "x", pt(**RAC, x="1/4"), q, tol=1e-20)
    maj = build("h2_majorant")
    _check(maj, "near", pt(b="3/50", theta="1/2", x="1/4"), near, tol=1e-20)
    _check(maj, "far", pt(b="3/50", theta="1/2", y="1/2"), far, tol=1e-20)


# ------------------------------------------------------------------------------ tail builders
def test_tail_builders_at_points():
    # region ab_min = 10: B = 1e-10 (so points of the corner chart are quadrature-friendly)
    reg = {"ab_min": 10}
    b, eta, u = Q(3, 50), Q(1, 10**4), Q(1, 4)
    with mpmath.workdps(30):
        Bv, H, U = mp(b), mp(eta), mp(u)
        m = M_ref(mp(U0))
        beta = mp("-1e-11")
        far = abs(sabF_eta_ref(U, Bv, H, beta) + mpmath.log(U)) - m
        uc = abs(beta) / mp("1/2")
        corner = abs(sabF_eta_ref(uc, Bv, H, beta) + mpmath.log(uc)) - m
        h2 = abs(h2_ref(U, Bv, H)) - 2 * mpmath.log(2)
        bound = 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(1 - mp(U0))
        h1c = abs(sabF_eta_ref(uc, Bv, H, beta) + mpmath.log(uc) - h2_ref(uc, Bv, H)) - bound
    ineq = build("h_bound_tail", reg)
    _check(ineq, "far", pt(b=b, eta=eta, beta="-1e-11", u=u), far, tol=1e-15)
    with working_dps(20):
        v = ineq.upper("corner", pt(b=b, eta=eta, beta="-1e-11", rho="1/2"))
        assert v.rad() < 0.2 and meets(v, corner)
        v = build("h1_bound_tail", reg).upper("corner", pt(b=b, eta=eta, beta="-1e-11",
                                                              rho="1/2"))
        assert v.rad() < 0.2 and meets(v, h1c)
    _check(build("h2_bound_tail", reg), "u", pt(b=b, eta=eta, u=u), h2, rad=1e-10)


def test_h1_bound_tail_far_is_above_the_majorant_with_the_exact_integral():
    # |h1| <= |beta|/(1 - |beta|/X) (int_X^1 |g - 1|/x^2 + 1/X): the enclosure's explicit bound
    # must not be below this value with the exact integral (ab_min = 1/10: B = 1/100, X = 1/50)
    reg = {"ab_min": Q(1, 10), "X": Q(1, 50), "u0": Q(1, 2)}
    ineq = build("h1_bound_tail", reg)
    b, eta = Q(3, 50), Q(1, 100)
    box = {"b": (b, b), "eta": (eta, eta), "beta": (-Q(1, 100), Q(1, 100)),
           "u": (Q(1, 50), Q(1, 2))}
    with mpmath.workdps(20):
        Bv, H, X, bm = mp(b), mp(eta), mp("1/50"), mp("1/100")
        integral = quad1(lambda x, s: abs(kg(x, Bv, H) - s) / x**2, X, X)
        major = bm / (1 - bm / X) * (integral + 1 / X)
        bound = 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(1 - mp(U0))
    with working_dps(20):
        v = ineq.upper("far", box)
        assert v.lower() >= arb(mpmath.nstr(major - bound, 20)) and v.upper() < major - bound + 1


def test_um_tail_charts():
    b, eta, x, eps = Q(1, 10), Q(1, 10**4), Q(1, 4), Q(1, 10**12)
    with mpmath.workdps(DPS):
        Bv, H = mp(b), mp(eta)
        A = Bv / H
        mgl = -mpmath.diff(lambda t: mpmath.log(g_ref(t, Bv, H)), mp(x))
        hp = hprime_ref(A, Bv, Bv * mp(eps), mp(U0))
        m = M_ref(mp(U0))
        # 1 - exp(M + h(eps))(1 - g(eps)/sqrt 2): -G'(|beta|) at s = 1
        E_ = mp(eps)
        hb = sabF_eta_ref(E_, Bv, H, -E_) + mpmath.log(E_)
        beta_q = 1 - mpmath.exp(m + hb) * (1 - g_ref(E_, Bv, H) / mpmath.sqrt(2))
    ineq = build("um_tail", {"ab_min": 100, "X": Q(1, 2**12)})  # small X: a tight corner
    _check(ineq, "g", pt(b=b, eta=eta, x=x), mgl, tol=1e-20)
    _check(ineq, "u0", pt(b=b, eta=eta, eps=eps), hp, tol=1e-20)
    with working_dps(20):
        v = ineq.at_point("beta", pt(b=b, eta=eta, eps=eps))
        assert v.rad() < 0.05 and meets(v, beta_q)


def test_Gprime_at_beta_at_a_point():
    with mpmath.workdps(30):
        A, B = mp(RAC["a"]), mp(RAC["b"])
        c = c_ref("1/2")
        ref = G_minus_prime_ref(A, B, c, c / B)
    ineq = build("Gprime_at_beta", {"X": Q(1, 2**12)})
    with working_dps(20):
        v = ineq.at_point("c", pt(**RAC, s="1/2"))
        w = ineq.upper("c", pt(**RAC, s="1/2"))
        for e in (v, w):
            assert e.rad() < 0.3 and meets(e, ref), (e, ref)


# ------------------------------------------------------------------------------ flip
SK = {"a": "8.82", "b": "0.078"}


def htilde_ref(a, b, sign, u, beta_abs):
    """h~(u) = sqrt(ab) int_{x_i}^u omega - T(u), x_i = 0 (c > 0) or beta (c < 0)."""
    c = sign * b * beta_abs
    xi = mpmath.mpf(0) if sign > 0 else beta_abs
    T = (2 * mpmath.asinh(mpmath.sqrt(u / beta_abs)) if sign > 0
         else 2 * mpmath.acosh(mpmath.sqrt(u / beta_abs)))
    return mpmath.sqrt(a * b) * (F_ref(a, b, c, xi) - F_ref(a, b, c, u)) - T


def i_ref(sign, r):
    """i_+(rho) = sqrt(1 + rho) - rho asinh(rho^-1/2), i_-(rho) = sqrt(1 - rho) + rho acosh(.)."""
    if sign > 0:
        return mpmath.sqrt(1 + r) - r * mpmath.asinh(1 / mpmath.sqrt(r))
    return mpmath.sqrt(1 - r) + r * mpmath.acosh(1 / mpmath.sqrt(r))


def test_flip_constants_and_lemma_pieces():
    a, b = Q(SK["a"]), Q(SK["b"])
    with mpmath.workdps(30):
        A, B = mp(a), mp(b)
        cstar = mpmath.beta(mpmath.mpf(1) / 4, mpmath.mpf(1) / 2) / 2
        kb = mpmath.sqrt(A * B) * (F_ref(A, B, B / 2, 0) - F_ref(A, B, B / 2, mpmath.mpf(1) / 2))
        qs = [abs((g_ref(x, B, B / A) - 1) / x) for x in mpmath.linspace(mpmath.mpf(1) / 100,
                                                                       mpmath.mpf(1) / 4, 25)]
        ip = {r: i_ref(1, mp(r)) for r in ("1/5", "1/2")}
        im = {r: i_ref(-1, mp(r)) for r in ("1/10", "3/10", "1/2", "9/10")}
    with working_dps(20):
        assert meets(flip.c_star(), cstar, 1e-15)
        assert meets(flip.K_below(E(a), E(b), Q(1, 2)), kb, 1e-15)
        assert meets(flip.K_below(E(a), E(b), Q(0)), 2 * mpmath.log(1 + mpmath.sqrt(2)), 1e-15)
        qsup = flip.q_sup(E("1/4"), E(a), E(b))
        assert max(qs) <= mpmath.mpf(qsup.upper().str(20, radius=False)) <= max(qs) * 1.2
        # _i_upper: exact at a point, and an upper bound (within 0.02) on an interval
        assert meets(flip._i_upper("rot", Q(1, 5), Q(1, 2)), ip["1/5"], 1e-15)
        assert flip._i_upper("rot", Q(0), Q(1, 2)) == 1  # i_+(0) = 1
        crude = flip._i_upper("osc", Q(0), Q(1))  # no end inside (0, 1): the bound 2
        assert crude.is_finite() and 1.2 < crude.upper() <= 2
        for r in ("1/10", "1/2", "9/10"):
            assert meets(flip._i_upper("osc", Q(r), Q(r)), im[r], 1e-15)
        for r1, r2, slack in (("1/10", "3/10", "0.02"), ("1/2", "9/10", "0.02"),
                              ("1/10", "1/2", "0.2")):
            up = mpmath.mpf(flip._i_upper("osc", Q(r1), Q(r2)).upper().str(20, radius=False))
            top = max(i_ref(-1, x) for x in mpmath.linspace(mp(r1), mp(r2), 9))
            assert top - mpmath.mpf("1e-15") <= up <= top + mpmath.mpf(slack), (r1, r2, up)
        assert flip._i_upper("osc", Q(1), Q(1)) == 0 and flip._i_upper("osc", Q(0), Q(0)) == 1


@pytest.mark.parametrize("chart, sign", [("rot", 1), ("osc", -1)])
def test_monster_htilde_at_points_and_its_bound(chart, sign):
    a, b = Q(SK["a"]), Q(SK["b"])
    with mpmath.workdps(30):
        A, B = mp(a), mp(b)
        u, r = mp("1/4"), mp("1/2")
        hv = htilde_ref(A, B, sign, u, r * u)
        corner = max(abs(htilde_ref(A, B, sign, mp(uu), mp(rr) * mp(uu)))
                     for uu in ("1/8", "1/4") for rr in ("1/4", "1/2"))
        far = htilde_ref(A, B, sign, mp("3/4"), mp("1/8"))
    ineq = build("monster_htilde")
    with working_dps(20):
        v = ineq.at_point(chart, pt(**SK, u="1/4", rho="1/2"))
        assert v.rad() < 1e-10 and meets(v, abs(hv) - mpmath.mpf(1) / 4, 1e-12)
        box = {**pt(**SK), "u": (Q(1, 8), Q(1, 4)), "rho": (Q(1, 4), Q(1, 2))}
        up = mpmath.mpf(ineq.upper(chart, box).upper().str(20, radius=False)) + mpmath.mpf(1) / 4
        assert corner <= up <= 3 * corner
        full = build("monster_htilde_full")
        v = full.at_point("far_" + chart, pt(**SK, u="3/4", beta="1/8"))
        assert v.rad() < 1e-10 and meets(v, abs(far) - 2, 1e-12)
        box = {**pt(**SK), "u": (Q(1, 2), Q(3, 4)), "beta": (Q(1, 16), Q(1, 8))}
        up = mpmath.mpf(full.upper("far_" + chart, box).upper().str(20, radius=False)) + 2
        assert abs(far) <= up <= 3 * abs(far) + mpmath.mpf("0.05")


def test_monster_below_builders():
    with mpmath.workdps(30):
        A, B = mp(SK["a"]), mp(SK["b"])

        def K(a_, b_, beta):
            c = b_ * beta
            return mpmath.sqrt(a_ * b_) * (F_ref(a_, b_, c, 0) - F_ref(a_, b_, c, beta))

        nb = K(A, B, mpmath.mpf(1) / 2) - 2 * mpmath.pi * mpmath.sqrt(A * B)
        b9 = mp("0.0012")
        sm = K(mp("1/5") / b9, b9, mpmath.mpf(1) / 2) - 2 * mpmath.pi * mpmath.sqrt(mp("1/10"))
        univ = (mpmath.beta(mpmath.mpf(1) / 4, mpmath.mpf(1) / 2) / 2 - 2 * mpmath.pi)
        fig8 = 2 * mpmath.pi - F_ref(mp(50), mp("0.0629"), mp("1e-9"), mp("1e-9") / mp("0.0629"))
        eps0 = abs(mpmath.asin(mpmath.sqrt(mp("1e-9") / mp("0.0629"))) - mp("1.26e-4")) - mp("5e-7")
        ab = abs((mpmath.log(1 + mpmath.sqrt(2)) / mpmath.pi) ** 2 - mp("0.079")) - mp("0.0005")
    with working_dps(20):
        ineq = build("monster_no_below")
        assert meets(ineq.at_point("beta", pt(**SK, beta="1/2")), nb, 1e-12)
        box = {**pt(**SK), "beta": (Q(1, 4), Q(1, 2))}
        assert meets(ineq.upper("beta", box), nb, 1e-12)
        ineq = build("monster_below_needs_small_ab")
        box = {"ab": (Q(1, 10), Q(1, 5)), "beta": (Q(0), Q(1, 2))}
        assert meets(ineq.upper("ab_beta", box), sm, 1e-12)
        assert meets(build("monster_below_universal").upper("ab", pt(ab_min=1)), univ, 1e-15)
        assert meets(build("fig8_above_eps0").at_point("a", pt(a=50, b="0.0629", c="1e-9")),
                     fig8, 1e-12)
        v = build("fig8_eps0").at_point("point", pt(b="0.0629", c="1e-9", printed="1.26e-4",
                                                    half="5e-7"))
        assert meets(v, eps0, 1e-15)
        v = build("sup5_ab_value").at_point("point", pt(printed="0.079", half="0.0005"))
        assert meets(v, ab, 1e-15)


def test_to_fraction_and_u_of_tau_near_tau_zero():
    assert bx.to_fraction(arb(12)) == 12 and bx.to_fraction(arb(3) / 4) == Q(3, 4)
    assert bx.to_fraction(arb(-5) * 2**70) == -5 * 2**70
    # tau in [0, 1/1000]: rho^-1 = (u0/|beta|)^tau in [1, 1.0139]; the ball stays that tight
    with mpmath.workdps(30):
        top = (mp(U0) / mp("1e-6")) ** mp("1/1000")
    with working_dps(20):
        _, _, rho_inv = bx.u_of_tau(bx.ball((Q(0), Q(1, 1000))), E("1e-6"), E(U0))
        assert rho_inv.lower() <= 1 and meets(arb(rho_inv.upper()), top, 1e-6)


# ------------------------------------------------------------------------------ Krawczyk
def _root(f, lo, hi):
    """The zero of f between lo and hi (a sign change), by the secant method from the ends."""
    x0, x1 = (v if isinstance(v, mpmath.mpf) else mp(v) for v in (lo, hi))
    f0, f1 = f(x0), f(x1)
    assert f0 * f1 < 0
    for _ in range(30):
        x0, x1 = x1, x1 - f1 * (x1 - x0) / (f1 - f0)
        f0, f1 = f1, f(x1)
        if abs(x1 - x0) < mpmath.mpf(10) ** -20 * abs(x1):
            return x1
    raise AssertionError("no convergence")


def omega_ref(a, b, c, x):
    """omega/dx = (1/b)(1 - bx)/sqrt(x (x - beta)(1 - x)(x - alpha)) (Eq. 3)."""
    alpha, beta = -a / b, -c / b
    return (1 - b * x) / (b * mpmath.sqrt(x * (x - beta) * (1 - x) * (x - alpha)))


def test_krawczyk_operator_formula():
    # K(X) = m - y Phi(m) + (1 - y Phi'(X))(X - m) for Phi = x^2 - 2 on [7/5, 3/2], y = 5/14:
    # m = 29/20, 1 - y Phi'(X) = [-1/14, 0], X - m = [-1/20, 1/20]
    pb = krawczyk.Problem("sqrt2", "x", "", "", lambda x: x * x - 2, lambda x: 2 * x,
                          lambda: 0.0, Q(0), None)
    with working_dps(20):
        K = krawczyk.krawczyk_operator(pb, (Q(7, 5), Q(3, 2)), Q(5, 14))
        m = Q(29, 20)
        centre = m - Q(5, 14) * (m * m - 2)
        # (up to the 30-bit radius of Arb's balls)
        assert meets(arb(K.lower()), mp(centre - Q(1, 280)), 1e-9)
        assert meets(arb(K.upper()), mp(centre + Q(1, 280)), 1e-9)


def test_krawczyk_boxes_bracket_the_roots_of_the_definitions():
    # the certified interval X (relative width 2e-10) must hold a sign change of Phi, Phi from
    # the definitions by quadrature; and K(X), inside X, must be much narrower
    with mpmath.workdps(22):
        A, B, C = mp("8.82"), mp("0.078"), mp("1/1000")
        F0 = F_ref(A, B, C, 0)
        Ar, Br, Cr = mp("12.54"), mp("0.06"), mp("1e-6")
        Ad, Bd = mp("2.92"), mp("0.097")
        Bt, Ct = mp("0.0629"), mp("1e-9")
        cases = [("monster", {"a": "8.82", "b": "0.078", "c": "1/1000"},
                  lambda u: F0 - F_ref(A, B, C, u) - 2 * mpmath.pi),
                 ("twist", {"a": "12.54", "b": "0.06", "c": "1e-6"},
                  lambda u: F_ref(Ar, Br, Cr, u) - 2 * mpmath.pi),
                 ("dzhanibekov", {"a": "2.92", "b": "0.097", "N": 1},
                  lambda c: F_ref(Ad, Bd, c, 0) - 2 * mpmath.pi),
                 ("twist_a", {"b": "0.0629", "c": "1e-9", "at": "0"},
                  lambda a: F_ref(a, Bt, Ct, 0) - 2 * mpmath.pi)]
        for name, params, phi in cases:
            sol = krawczyk.krawczyk(name, params, dps=20)
            lo, hi = sol.box
            assert phi(mp(lo)) * phi(mp(hi)) < 0, name
            narrow = 1 if name == "dzhanibekov" else 1000  # its Phi' is a wide enclosure
            assert lo < sol.lo < sol.hi < hi and sol.hi - sol.lo < (hi - lo) / narrow, name


def test_krawczyk_derivative_enclosures_contain_the_derivative():
    with mpmath.workdps(30):
        A, B, C = mp("8.82"), mp("0.078"), mp("1/1000")
        dmon = omega_ref(A, B, C, mp("0.46"))  # Phi = F(x_i) - F(u): Phi' = omega/du
        Ad, Bd, c = mp("2.92"), mp("0.097"), mp("0.04")
        # Delta phi(c) = int w (c + b cos^2)^(-1/2) dpsi, w = (1 - b cos^2)/sqrt(a + b cos^2)
        half = [-mpmath.pi / 2, 0, mpmath.pi / 2]
        ddzh = -mpmath.quad(lambda p: (1 - Bd * mpmath.cos(p) ** 2)
                            / mpmath.sqrt(Ad + Bd * mpmath.cos(p) ** 2)
                            * (c + Bd * mpmath.cos(p) ** 2) ** mpmath.mpf(-1.5), half) / 2
        J = mpmath.quad(lambda p: (c + Bd * mpmath.cos(p) ** 2) ** mpmath.mpf(-1.5), half)
        Bt, Ct, a = mp("0.0629"), mp("1e-9"), mp("38")

        def dF_da(u):  # d omega/da = -omega/(2(a + bx))
            return -quad1(lambda x, s: (1 - Bt * x) / (Bt * mpmath.sqrt(
                x * (x + Ct / Bt) * (x + a / Bt)) * 2 * (a + Bt * x)), u, max(u, Ct / Bt))

        dta, dta_b = dF_da(mpmath.mpf(0)), dF_da(Ct / Bt)
    with working_dps(20):
        pm = krawczyk.PROBLEMS["monster"]({"a": "8.82", "b": "0.078", "c": "1/1000"})
        tw = krawczyk.PROBLEMS["twist"]({"a": "8.82", "b": "0.078", "c": "1/1000"})
        for pb, ref in ((pm, dmon), (tw, -dmon)):
            d = pb.dphi(E("0.46"))
            assert d.rad() < 1e-12 and meets(d, ref, 1e-12)
        pd = krawczyk.PROBLEMS["dzhanibekov"]({"a": "2.92", "b": "0.097", "N": 1})
        assert meets(krawczyk._J(E("0.097"), E("0.04")), J, 1e-12)
        d = pd.dphi(bx.ball((Q(399, 10000), Q(401, 10000))))
        assert meets(d, ddzh) and d.rad() < abs(ddzh) / 10
        for at, ref in (("0", dta), ("beta", dta_b)):
            pa = krawczyk.PROBLEMS["twist_a"]({"b": "0.0629", "c": "1e-9", "at": at})
            d = pa.dphi(bx.ball((Q(3799, 100), Q(3801, 100))))
            assert meets(d, ref) and d.rad() < abs(ref) / 50
            with mpmath.workdps(30):
                ref_phi = F_ref(a, Bt, Ct, 0 if at == "0" else Ct / Bt) - 2 * mpmath.pi
            assert meets(pa.phi(E(38)), ref_phi, 1e-12)


def test_h_prime_on_the_separatrix_with_rho():
    # c = 0: beta = 0, r = sign(beta) rho = 0 whatever rho is
    a, b, u = Q("12.54"), Q("0.06"), Q(1, 1000)
    with mpmath.workdps(DPS):
        ref = hprime_ref(mp(a), mp(b), mpmath.mpf(0), mp(u))
    with working_dps(30):
        e = bx.h_prime(E(a), E(b), arb(0), E(u), rho=arb(0))
        assert e.rad() < 1e-20 and meets(e, ref, 1e-20)


# ------------------------------------------------------------------------------ domains
ONE, ZERO = Q(1), Q(0)


def test_paper_bodies_and_regions():
    # Sup. Sec. I (Table 1): the racket a = 12.54, b = 0.06; the skate board 8.82, 0.078;
    # Fig. 9: 12.65, 0.0012; Fig. 8: b = 0.0629, c = 1e-9
    from riemann_tre.certify.inequalities import RACKET_REGION, parse_region

    assert bx.RACKET == (Q("12.54"), Q("0.06")) and flip.SKATEBOARD == (Q("8.82"), Q("0.078"))
    assert flip.FIG9 == (Q("12.65"), Q("0.0012"))
    assert flip.FIG8 == {"b": Q("0.0629"), "c": Q("1e-9")}
    assert RACKET_REGION == {"a": Q("12.54"), "b": Q("0.06"), "u0": Q(1, 2)}
    R = parse_region({"a": ("12", "13"), "b": "1/10:1/5"}, RACKET_REGION)
    assert R == {"a": (Q(12), Q(13)), "b": (Q(1, 10), Q(1, 5)), "u0": (Q(1, 2), Q(1, 2))}


def _dom(cid, region=None):
    return {c.name: c.domain for c in build(cid, region).charts}


def test_chart_domains_are_the_stated_domains():
    a, b = (Q("12.54"),) * 2, (Q("0.06"),) * 2
    u0, X, smin = Q(1, 2), Q(1, 10), Q(1, 1000)
    ab = {"a": a, "b": b}
    assert _dom("h_bound") == {"far": {**ab, "s": (-ONE, ONE), "u": (X, u0)},
                               "corner": {**ab, "s": (-ONE, ONE), "rho": (ZERO, ONE)}}
    # an interval of c keeps both charts; one c gives the single chart u in [|c/b|, u0]
    cc = (Q("1e-7"), Q("2e-7"))
    assert _dom("h_bound", {"c": "1e-7:2e-7"}) == {
        "far": {**ab, "c": cc, "u": (X, u0)}, "corner": {**ab, "c": cc, "rho": (ZERO, ONE)}}
    assert _dom("h_bound", {"c": "1e-7"}) == {
        "far": {**ab, "c": (Q("1e-7"),) * 2, "u": (Q("1e-7") / Q("0.06"), u0)}}
    assert _dom("hprime_c_neg") == {"log": {**ab, "s": (-ONE, -smin), "tau": (ZERO, ONE)}}
    for cid in ("hprime_le_r", "hprime_nonpos_sqrt"):
        assert _dom(cid) == {"log": {**ab, "s": (smin, ONE), "tau": (ZERO, ONE)}}
    for cid in ("thm1_upper", "thm1_upper_corrected", "f_u0", "thm1_lower"):
        assert _dom(cid) == {"c": {**ab, "s": (-ONE, ONE)}}
    assert _dom("h1_bound") == {"far": {**ab, "s": (-ONE, ONE), "u": (X, u0)},
                                "corner": {**ab, "s": (-ONE, ONE), "rho": (ZERO, ONE)}}
    assert _dom("h2_bound") == {"u": {**ab, "u": (ZERO, u0)}}
    assert _dom("dzh_h_bound") == {"c": {"a": (Q("2.92"),) * 2, "b": (Q("0.097"),) * 2,
                                         "c": (ZERO, Q(1, 10))}}
    for cid in ("Gprime_at_beta", "hprime_at_u0", "hprime_equiv_sqrt"):
        assert _dom(cid) == {"c": {**ab, "s": (ZERO, ONE)}}
    for cid in ("g_increasing", "hprime_minus_approx"):
        assert _dom(cid) == {"x": {**ab, "x": (ZERO, u0)}}
    assert _dom("h1_step") == {"far": {**ab, "s": (smin, ONE), "u": (X, u0)},
                               "neg": {**ab, "s": (-ONE, -smin), "u": (X, u0)}}
    b3 = (Q(3, 50),) * 2
    assert _dom("h2_majorant") == {
        "near": {"b": b3, "theta": (ZERO, Q(10, 11)), "x": (ZERO, Q(1, 2))},
        "far": {"b": b3, "theta": (ZERO, Q(10, 11)), "y": (ZERO, Q(3, 4))}}
    # the tail: eta = b/a in [0, b^2/T], beta in [-B, B], B = 1e-87 for T = 1000, u0 = 1/2
    B = Q(1, 10**87)
    tail = {"b": b3, "eta": (ZERO, Q(9, 2500) / 1000), "beta": (-B, B)}
    for cid in ("h_bound_tail", "h1_bound_tail"):
        assert _dom(cid) == {"far": {**tail, "u": (X, u0)}, "corner": {**tail, "rho": (ZERO, ONE)}}
    assert _dom("h2_bound_tail") == {"u": {"b": b3, "eta": tail["eta"], "u": (ZERO, u0)}}
    bb = (Q(1, 1000), Q(49, 100))
    et = (ZERO, Q(49, 100) ** 2 / 1000)
    assert _dom("um_tail") == {"g": {"b": bb, "eta": et, "x": (ZERO, u0)},
                               "beta": {"b": bb, "eta": et, "eps": (ZERO, B)},
                               "u0": {"b": bb, "eta": et, "eps": (ZERO, B)}}
    sk = {"a": (Q("8.82"),) * 2, "b": (Q("0.078"),) * 2}
    ht = {**sk, "u": (ZERO, u0), "rho": (ZERO, ONE)}
    assert _dom("monster_htilde") == {"rot": ht, "osc": ht}
    far = {**sk, "u": (Q(1, 2), ONE), "beta": (ZERO, Q(1, 4))}
    assert _dom("monster_htilde_full") == {"near_rot": ht, "near_osc": ht, "far_rot": far,
                                           "far_osc": far}
    nb = {"beta": {**sk, "beta": (ZERO, ONE)}, "c_ge_b": {**sk, "beta": (ONE, ONE)}}
    assert _dom("monster_no_below") == nb and _dom("monster_below_small_ab") == nb
    assert _dom("monster_below_needs_small_ab") == {
        "ab_beta": {"ab": (Q("0.0788"), Q(1, 5)), "beta": (ZERO, ONE)}}
    assert _dom("monster_below_universal") == {"ab": {"ab_min": (ONE, ONE)}}
    assert _dom("fig8_above_eps0") == {"a": {"a": (ZERO, Q(120)), "b": (Q("0.0629"),) * 2,
                                             "c": (Q("1e-9"),) * 2}}


def test_thm1_lower_bound_on_boxes_of_s():
    # upper() on a box of s must be >= the value at every s of it, and tight at |s| = max
    with mpmath.workdps(30):
        A, B = mp(RAC["a"]), mp(RAC["b"])
        ref = {s: 2 * mpmath.pi - F_ref(A, B, c_ref(s), abs(c_ref(s) / B))
               for s in ("1", "1/2", "-1", "-1/2")}
    ineq = build("thm1_lower", {"X": Q(1, 2**12)})
    with working_dps(20):
        for lo, hi, tight in (("1/2", "1", "1"), ("-1", "-1/2", "-1")):
            box = {**pt(**RAC), "s": (Q(lo), Q(hi))}
            up = mpmath.mpf(ineq.upper("c", box).upper().str(20, radius=False))
            assert ref[lo] <= up + mpmath.mpf("1e-10") and ref[hi] <= up + mpmath.mpf("1e-10")
            assert up < ref[tight] + mpmath.mpf("0.1"), (lo, hi, up, ref)


def test_F_at_the_corrected_bound_between_one_and_two():
    # ab = 3/10: B = exp(-2 pi sqrt(ab) + M(1/2)) = 1.55 > 1: F(min(B, 1)) - 2 pi = -2 pi
    ineq = build("thm1_upper_corrected", {"a": 1, "b": "3/10"})
    with working_dps(20):
        assert meets(ineq.upper("c", pt(a=1, b="3/10", s="1/2")), -2 * mpmath.pi, 1e-15)


def test_h_bound_corner_at_a_point_with_c_positive():
    with mpmath.workdps(30):
        A, B = mp(RAC["a"]), mp(RAC["b"])
        c = c_ref("1/2")
        u = abs(c / B) / mp("1/2")
        ref = abs(h_ref(A, B, c, u)) - M_ref(mp(U0))
    _check(build("h_bound"), "corner", pt(**RAC, s="1/2", rho="1/2"), ref, upper=False)


def test_monster_htilde_full_near_charts_and_edges():
    a, b = Q(SK["a"]), Q(SK["b"])
    with mpmath.workdps(30):
        A, B = mp(a), mp(b)
        near = {sg: abs(htilde_ref(A, B, sg, mp("1/4"), mp("1/8"))) - 2 for sg in (1, -1)}
        # u = 1: F(1) = 0, h~(1) = sqrt(ab) F(x_i) - T(1)
        one = {sg: abs(htilde_ref(A, B, sg, mpmath.mpf(1), mp("1/8"))) for sg in (1, -1)}
    full = build("monster_htilde_full")
    with working_dps(20):
        for chart, sg in (("rot", 1), ("osc", -1)):
            v = full.at_point("near_" + chart, pt(**SK, u="1/4", rho="1/2"))
            assert v.rad() < 1e-10 and meets(v, near[sg], 1e-12)
            w = full.upper("near_" + chart, {**pt(**SK), "u": (Q(1, 4), Q(1, 4)),
                                             "rho": (Q(1, 2), Q(1, 2))})
            assert w.is_finite() and w.upper() >= v.lower()
            box = {**pt(**SK), "u": (Q(3, 4), ONE), "beta": (Q(1, 16), Q(1, 8))}
            up = mpmath.mpf(full.upper("far_" + chart, box).upper().str(20, radius=False)) + 2
            assert one[sg] <= up <= 3 * one[sg] + mpmath.mpf("0.05"), (chart, up, one[sg])
        # u2 = 0: the box is the point u = 0, where h~ = 0
        assert meets(build("monster_htilde").upper("rot", {**pt(**SK), "u": (ZERO, ZERO),
                                                           "rho": (ZERO, ONE)}), -0.25, 1e-15)


def test_physical_coordinates_of_chart_points():
    # the reported physical point of a chart point: c = +-b rho u, c = +-b beta, c = b beta
    with working_dps(20):
        for chart, sg in (("rot", 1), ("osc", -1)):
            ph = build("monster_htilde").physical(chart, pt(**SK, u="1/4", rho="1/2"))
            assert meets(ph["c"], sg * mp(SK["b"]) / 8, 1e-15)
            ph = build("monster_htilde_full").physical("far_" + chart,
                                                       pt(**SK, u="3/4", beta="1/8"))
            assert meets(ph["c"], sg * mp(SK["b"]) / 8, 1e-15)
            ph = build("monster_htilde_full").physical("near_" + chart,
                                                       pt(**SK, u="1/4", rho="1/2"))
            assert meets(ph["c"], sg * mp(SK["b"]) / 8, 1e-15)
        ph = build("monster_no_below").physical("beta", pt(**SK, beta="1/2"))
        assert meets(ph["c"], mp(SK["b"]) / 2, 1e-15)
        assert meets(ph["2 pi sqrt(ab)"], 2 * mpmath.pi * mpmath.sqrt(mp("8.82") * mp("0.078")))
        ph = build("monster_below_needs_small_ab").physical("ab_beta", pt(ab="1/10", beta="1/2"))
        assert meets(ph["a"], mp("1/10") / mp("0.0012"), 1e-12)
        assert meets(ph["c"], mp("0.0012") / 2, 1e-15)
        # h_bound: u = |c/b|/rho on the corner, u - beta = |beta|(1/rho + sign(c))
        ph = build("h_bound", {"c": "1e-7:2e-7"}).physical("corner",
                                                           pt(**RAC, c="1e-7", rho="1/2"))
        beta_abs = mp("1e-7") / mp("0.06")
        assert meets(ph["u"], 2 * beta_abs, 1e-25) and meets(ph["u - beta"], 3 * beta_abs, 1e-25)


def test_krawczyk_domains_and_parameters():
    from riemann_tre.certify.krawczyk import PROBLEMS, _beta_max, _iv

    assert _iv(("1", "2")) == (1, 2) and _iv("1/2:3/4") == (Q(1, 2), Q(3, 4))
    # beta = -c/b, its largest value over the box
    assert _beta_max({"b": (Q(1, 10), Q(1, 5)), "c": (Q(-1, 100), Q(-1, 200))}) == Q(1, 10)
    assert _beta_max({"b": (Q(1, 10), Q(1, 5)), "c": (Q(1, 100), Q(1, 50))}) == Q(-1, 20)
    neg = PROBLEMS["monster"]({"a": "8.82", "b": "0.078", "c": "-1/1000"})
    assert (neg.lower, neg.upper) == (Q(1, 1000) / Q("0.078"), 1)
    for name, params in (("monster", {"a": "8.82", "b": "0.078", "c": "1/1000"}),
                         ("twist", {"a": "12.54", "b": "0.06", "c": "1e-6"})):
        pb = PROBLEMS[name](params)
        assert (pb.lower, pb.upper) == (0, 1)  # u = sin^2 eps in (max(0, beta), 1)
    for name, params in (("dzhanibekov", {"a": "2.92", "b": "0.097", "N": 1}),
                         ("twist_a", {"b": "0.0629", "c": "1e-9"})):
        pb = PROBLEMS[name](params)
        assert (pb.lower, pb.upper) == (0, None)  # c > 0, a > 0
    box = krawczyk.krawczyk("dzhanibekov", {"a": "2.91:2.93", "b": "0.097", "N": 1})
    assert _iv(box.certificate().data["params"]["a"]) == (Q("2.91"), Q("2.93"))


def test_monster_with_c_negative_brackets_the_root():
    # x_i = beta: Phi(u) = F(beta) - F(u) - 2 pi
    with mpmath.workdps(22):
        A, B, C = mp("8.82"), mp("0.078"), mp("-1/1000")
        Fb = F_ref(A, B, C, -C / B)
        sol = krawczyk.krawczyk("monster", {"a": "8.82", "b": "0.078", "c": "-1/1000"}, dps=20)
        lo, hi = sol.box
        f_lo, f_hi = (Fb - F_ref(A, B, C, mp(x)) - 2 * mpmath.pi for x in (lo, hi))
        assert f_lo * f_hi < 0


def test_corner_sum_is_the_decomposition_of_sup_sec_III():
    # h = h2(X) + [0, X] Q + int_u^1 d + [-E, E], int_u^1 d = 2 ln((1 + sqrt(1 - beta))/(1 +
    # sqrt(1 - r))), r = sign(beta) rho, E = 2 ln 2 X sup|Q| + |beta|/(1 - |beta|/X) tail:
    # for exact inputs both ends are closed forms
    beta, rho, X, Qv, h2X, tail = Q(1, 100), Q(1, 2), Q(1, 4), Q(1, 2), Q(1), Q(3)
    with mpmath.workdps(30):
        K = 2 * mpmath.log((1 + mpmath.sqrt(1 - mp(beta))) / (1 + mpmath.sqrt(1 - mp(rho))))
        Ev = (2 * mpmath.log(2) * mp(X) * mp(Qv)
              + mp(beta) / (1 - mp(beta) / mp(X)) * mp(tail))
        lo, hi = h2X + K - Ev, h2X + mp(X) * mp(Qv) + K + Ev
        lo1, hi1 = K - Ev, K + Ev
    with working_dps(20):
        e = bx.corner_sum(E(beta), E(rho), E(X), E(Qv), E(h2X), E(tail))
        assert meets(arb(e.lower()), lo, 1e-8) and meets(arb(e.upper()), hi, 1e-8)
        e = bx.corner_sum(E(-beta), E(rho), E(X), E(Qv), E(h2X), E(tail), part="h1")
        with mpmath.workdps(30):
            K2 = 2 * mpmath.log((1 + mpmath.sqrt(1 + mp(beta))) / (1 + mpmath.sqrt(1 + mp(rho))))
            lo1, hi1 = K2 - Ev, K2 + Ev
        assert meets(arb(e.lower()), lo1, 1e-8) and meets(arb(e.upper()), hi1, 1e-8)


def test_tail_bound_from_one_half_is_the_closed_form():
    # on [1/2, 1]: int |g - 1|/x^2 <= 4 (sqrt 2 + 1/2), and no dyadic piece is left
    with mpmath.workdps(30):
        ref = 4 * (mpmath.sqrt(2) + mpmath.mpf(1) / 2)
    with working_dps(20):
        assert meets(bx.tail_bound(E(12), E("1/10"), E("1/2")), ref, 1e-15)
        assert meets(tl.tail_bound_eta(E("1/10"), E("1/100"), E("1/2")), ref, 1e-15)

"""Tests that kill the value-changing mutants of the Carlson / Landen evaluators (issue 19, part 4).

``benchmarks/mutation_score.py`` runs a one-token mutation sampler over
``riemann_tre.integrals.agm`` and ``riemann_tre.integrals.carlson``; every mutant that changed
a value (or the rigour of an enclosure) and survived the other tests is killed here.

Provenance of every known answer (none comes from ``riemann_tre``): Carlson's
:math:`R_F(x,y,z) = \\tfrac12\\int_0^\\infty dt/\\sqrt{(t+x)(t+y)(t+z)}` and
:math:`R_J(x,y,z,p) = \\tfrac32\\int_0^\\infty dt/((t+p)\\sqrt{(t+x)(t+y)(t+z)})` (DLMF 19.16.1,
19.16.2), and :math:`F(u) = \\int_u^1\\omega`,
:math:`\\omega = (1/b)(1-bx)/\\sqrt{x(x-\\beta)(1-x)(x-\\alpha)}` (Eq. 5), evaluated by mpmath
tanh-sinh quadrature at 40-50 digits (the helpers in a private ``mpmath.MPContext``, which
leaves mpmath's global precision alone), with :math:`t = s^2` when :math:`x = 0` and
:math:`x = 1 - s^2` for :math:`F` (the integrands are then smooth). Where a ball has wide
radii, its true range comes from monotonicity in each input and quadrature at the corners.
"""

from __future__ import annotations

import types
from decimal import Decimal
from fractions import Fraction

import flint
import mpmath
import pytest

from riemann_tre.core.errors import DomainError
from riemann_tre.core.precision import working_dps
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals import agm, carlson

arb = flint.arb
DPS = 40  # digits of the mpmath references
# a private mpmath context: the references never touch mpmath's global precision
_MP = mpmath.MPContext()
_MP.dps = DPS


def _decimal(q: Fraction) -> str:
    """The exact decimal of a dyadic fraction."""
    return str(Decimal(q.numerator) / Decimal(q.denominator))


def _rf_rj_reference(x: str, y: str, z: str, p: str) -> tuple[str, str]:
    """R_F(x, y, z), R_J(x, y, z, p) from their defining integrals (mpmath quadrature), as
    decimal strings (to be read as balls at the working precision)."""
    mp = _MP
    x, y, z, p = (mp.mpf(v) for v in (x, y, z, p))
    if x == 0:  # t = s^2: R_F = int_0^oo ds / sqrt((s^2 + y)(s^2 + z))
        f = lambda s: 1 / mp.sqrt((s * s + y) * (s * s + z))  # noqa: E731
        pts = [0, mp.sqrt(y), mp.sqrt(z), 1, mp.inf]
        rf = mp.quad(f, pts)
        rj = 3 * mp.quad(lambda s: f(s) / (s * s + p), pts)
    else:
        f = lambda t: 1 / mp.sqrt((t + x) * (t + y) * (t + z))  # noqa: E731
        pts = [0, 1, mp.inf]
        rf = mp.quad(f, pts) / 2
        rj = 3 * mp.quad(lambda t: f(t) / (t + p), pts) / 2
    return mp.nstr(rf, DPS), mp.nstr(rj, DPS)


@pytest.mark.parametrize("xyzp", [("0.3", "0.35", "0.8", "1"), ("0.2", "0.5", "0.6", "1")])
def test_landen_tail_bound_covers_a_coarse_target(xyzp):
    """agm.py ``eta`` (the tail bound B^2/C^2 + B^2/(2X^2)): with a coarse ``target`` (12 bits)
    at 60 digits the truncation error dominates the rounding, so G must still contain R_F."""
    x, y, z, p = xyzp
    rf, _ = _rf_rj_reference(x, y, z, p)
    with working_dps(60):
        rf = arb(rf)
        ax, ay, az, ap = (arb(v) for v in xyzp)
        got = agm._landen(ax, ay - ax, az - ax, ap - ax, az - ay, ap - az, ap - ay, target=12)
        assert got is not None
        G = got[0]
        assert G.contains(rf)
        assert G.rad() < arb((1, -12)) * rf


@pytest.mark.parametrize("xyzp", [("0", "0.001", "0.0011", "10"),
                                  ("0", "0.0001", "0.00011", "100")])
def test_rf_rj_when_the_angle_sum_is_near_minus_half_pi(xyzp):
    """agm.py ``m_ball = (S_lo - argZ) / two_pi``: for x = 0, y ~ z << p the angle sum S is
    near -pi/2, so a wrong sign there leaves no single integer m (``None``)."""
    rf, rj = _rf_rj_reference(*xyzp)
    with working_dps(30):
        # the quadrature is good to ~1e-38: a ball of relative radius 1e-35 around it
        rf, rj = (arb(v) for v in (rf, rj))
        rf, rj = (arb(v.mid(), 1e-35 * v.mid()) for v in (rf, rj))
        got = agm.rf_rj_arb(*(arb(v) for v in xyzp))
        assert got is not None
        assert got[0].overlaps(rf) and got[1].overlaps(rj)
        assert got[0].rad() < 1e-25 * rf and got[1].rad() < 1e-25 * rj


def _F_reference(alpha, beta, b, u) -> str:
    """F(u) = int_u^1 omega for the roots alpha, beta and b (mpmath quadrature, x = 1 - s^2)."""
    mp = _MP
    alpha, beta, b, u = (mp.mpf(v) for v in (alpha, beta, b, u))

    def om(x):
        return (1 - b * x) / (b * mp.sqrt(x * (x - beta) * (x - alpha)))

    return mp.nstr(mp.quad(lambda s: 2 * om(1 - s * s), [0, mp.sqrt(1 - u)]), DPS)


def _constants(alpha: arb, beta: arb, b: arb) -> types.SimpleNamespace:
    """The pieces of ``carlson.CarlsonConstants`` that ``agm.F_ball`` reads, from balls."""
    one_alpha, one_beta = 1 - alpha, 1 - beta
    return types.SimpleNamespace(alpha=alpha, beta=beta, b=b, one_alpha=one_alpha,
                                 one_beta=one_beta, prod=one_beta * one_alpha,
                                 k1=2 * (1 - b) / b)


@pytest.mark.parametrize("which", ["alpha", "b"])
def test_F_ball_mean_value_bound_of_a_parameter_radius(which):
    """agm.py ``F_ball`` (midpoint mode, u near 1): the radius of ``alpha`` (resp. ``b``) is
    carried by dF/dalpha <= F/(2(u - alpha)) (resp. |dF/db| = J/b^2), both tight at
    u = 1 - 2^-10; the ball must contain F at both ends of the parameter ball and be no wider
    than 1.5 times the half spread (``rho`` with 3 for 2, ``b_lo2`` with a cube, move it)."""
    r = mpmath.mpf(2) ** -20
    alpha, beta, b = mpmath.mpf(-50), mpmath.mpf(-1) / 64, mpmath.mpf(1) / 4
    u = 1 - mpmath.mpf(2) ** -10
    if which == "alpha":
        ends = [_F_reference(alpha + s * r, beta, b, u) for s in (-1, 1)]
    else:
        ends = [_F_reference(alpha, beta, b + s * r, u) for s in (-1, 1)]
    with working_dps(30):
        ra = arb(r) if which == "alpha" else 0
        rb = arb(r) if which == "b" else 0
        k = _constants(arb(-50, ra), arb(-1) / 64, arb(arb(1) / 4, rb))
        ball = agm.F_ball(k, arb(u))
        assert ball is not None
        lo, hi = (arb(v) for v in ends)
        assert ball.contains(lo) and ball.contains(hi)
        assert ball.rad() < 1.5 * abs(hi - lo).upper() / 2


OSC = Parameters("12.54", "0.06", "-0.001")  # alpha = -209, beta = 1/60 (oscillating)


def _F_osc_reference(one_u: str) -> mpmath.mpf:
    """F(u) of OSC at u = 1 - one_u by x = 1 - s^2 (s up to sqrt(one_u))."""
    with mpmath.workdps(DPS + 10):
        a, b, c = mpmath.mpf("12.54"), mpmath.mpf("0.06"), mpmath.mpf("-0.001")
        alpha, beta = -a / b, -c / b

        def g(s):
            x = 1 - s * s
            return 2 * (1 - b * x) / (b * mpmath.sqrt(x * (x - beta) * (x - alpha)))

        return mpmath.quad(g, [0, mpmath.sqrt(mpmath.mpf(one_u))])


def test_F_next_to_one_with_more_nines_than_digits():
    """carlson.py ``u_balls``: 1 - u formed exactly (``to_arb(1 - fu)``) for u = 0.9...9 with
    40 nines at 20 digits, where 1 - u from the ball would cancel."""
    ref = _F_osc_reference("1e-40")
    r = carlson.F(OSC, "0." + "9" * 40, dps=20)
    assert abs(r.value - ref) <= r.error + ref * mpmath.mpf(10) ** -30
    assert r.error < ref * mpmath.mpf(10) ** -19



def test_omega_density_matches_its_closed_form():
    """carlson.py ``_density_ball``: (1 - bu) / (b sqrt(u (u - beta)(1 - u)(u - alpha))) at
    u = 3/10 for OSC, from the closed form with alpha = -a/b, beta = -c/b."""
    with mpmath.workdps(DPS):
        a, b, c, u = (mpmath.mpf(v) for v in ("12.54", "0.06", "-0.001", "0.3"))
        alpha, beta = -a / b, -c / b
        ref = (1 - b * u) / (b * mpmath.sqrt(u * (u - beta) * (1 - u) * (u - alpha)))
        ref = mpmath.nstr(ref, DPS)
    with working_dps(30):
        w = carlson.omega_density_arb(OSC, "0.3")
        assert w.overlaps(arb(ref)) and w.rad() < 1e-28 * w.mid()


def test_check_u_refuses_a_u_just_below_beta():
    """carlson.py ``DomainInfo.lo_float`` (a float strictly above the lower end beta = 1/60):
    the float u = 0.01666666666 is below beta by 4e-11 relative, inside the 1e-9 float margin,
    and must be refused (decided exactly), while u just above beta is accepted."""
    with pytest.raises(DomainError):
        carlson.check_u(OSC, 0.01666666666)
    carlson.check_u(OSC, 0.01666666667)


def test_check_u_at_integers_and_below_the_float_range():
    """carlson.py ``_clearly_inside`` (the integer shortcut accepts u = 1 only),
    ``_exact_lower_end`` (0 outside the oscillating regime) and the 60-digit decision for
    inputs without an exact fraction (mpf, arb): u = 2 and u = 3/2 are refused; u = 1e-400
    (0.0 as a float, so decided exactly) is inside (0, 1) for c > 0."""
    for u in (2, mpmath.mpf(1.5), arb(1.5)):
        with pytest.raises(DomainError):
            carlson.check_u(OSC, u)
    carlson.check_u(OSC, 1)
    rot = Parameters("12.54", "0.06", "0.001")  # beta = -1/60: the lower end is 0
    carlson.check_u(rot, "1e-400")
    with pytest.raises(DomainError):
        carlson.check_u(rot, "-1e-400")


def test_F_climbs_in_precision_next_to_beta():
    """carlson.py ``F``: at u = beta + 1e-30 (exact) the 20-digit ball of u contains beta, and F
    must climb (``working_dps(dps + extra)``) to meet 20 digits. Reference: x = beta + (1 -
    beta) sin^2(theta), dx / sqrt((x - beta)(1 - x)) = 2 dtheta, theta from asin(sqrt(delta /
    (1 - beta))) to pi/2."""
    with mpmath.workdps(DPS + 10):
        a, b, c = mpmath.mpf("12.54"), mpmath.mpf("0.06"), mpmath.mpf("-0.001")
        alpha, beta = -a / b, -c / b
        delta = mpmath.mpf(10) ** -30

        def f(t):
            x = beta + (1 - beta) * mpmath.sin(t) ** 2
            return 2 * (1 - b * x) / (b * mpmath.sqrt(x * (x - alpha)))

        t0 = mpmath.asin(mpmath.sqrt(delta / (1 - beta)))
        ref = mpmath.quad(f, [t0, mpmath.pi / 4, mpmath.pi / 2])
    r = carlson.F(OSC, Fraction(1, 60) + Fraction(1, 10**30), dps=20)
    assert abs(r.value - ref) <= r.error + ref * mpmath.mpf(10) ** -30
    assert r.error < ref * mpmath.mpf(10) ** -19


def test_gap_half_period_climbs_when_beta_is_next_to_one():
    """carlson.py ``gap_half_period``: for c = -0.05 9...9 (beta = 1 - 1.7e-17) the
    20-digit attempt cancels and must climb (``working_dps(dps + extra)``). Reference:
    S = int_0^beta omega, by x = beta sin^2(theta) (dx / sqrt(x (beta - x)) = 2 dtheta), with
    break points where 1 - x is small."""
    c = "-0.05" + "9" * 16
    with mpmath.workdps(DPS + 10):
        a, b = mpmath.mpf("12.54"), mpmath.mpf("0.06")
        alpha, beta = -a / b, -mpmath.mpf(c) / b

        def f(t):
            x = beta * mpmath.sin(t) ** 2
            return 2 * (1 - b * x) / (b * mpmath.sqrt((1 - x) * (x - alpha)))

        h = mpmath.pi / 2
        pts = [0, h / 2] + [h - mpmath.mpf(10) ** -k for k in range(1, 24)] + [h]
        ref = mpmath.quad(f, pts)
    r = carlson.gap_half_period(Parameters("12.54", "0.06", c), dps=20)
    assert abs(r.value - ref) <= r.error + ref * mpmath.mpf(10) ** -30
    assert r.error < ref * mpmath.mpf(10) ** -19


def test_delta_phi_double_against_the_definition():
    """carlson.py ``delta_phi_double``: Delta phi(eps) = F(sin^2 eps) (Eq. 3) in double
    precision at eps = 0.1, 0.5 for a = 12.54, b = 0.06, c = 0.001 (rotating)."""
    import numpy as np

    refs = []
    with mpmath.workdps(30):
        a, b, c = mpmath.mpf("12.54"), mpmath.mpf("0.06"), mpmath.mpf("0.001")
        alpha, beta = -a / b, -c / b
        for eps in ("0.1", "0.5"):
            u = mpmath.sin(mpmath.mpf(eps)) ** 2

            def g(s):
                x = 1 - s * s
                return 2 * (1 - b * x) / (b * mpmath.sqrt(x * (x - beta) * (x - alpha)))

            refs.append(float(mpmath.quad(g, [0, mpmath.sqrt(1 - u)])))
    got = carlson.delta_phi_double(12.54, 0.06, 0.001, [0.1, 0.5])
    assert np.allclose(got, refs, rtol=1e-12, atol=0)


# The second-order (cross) terms of F_ball's mean-value bound. Each ball below has
# independent radii for the roots alpha, beta and for b, and a range known from monotonicity:
# omega = (1/b - x)/sqrt(x (x - beta)(1 - x)(x - alpha)) > 0 on [u, 1] grows with alpha and
# beta (the factors x - alpha, x - beta shrink), and F = J/b - K with J = int_u^1 dx/sqrt(P)
# and K = int_u^1 x dx/sqrt(P) independent of b, so dF/db = -J/b^2 < 0 and dF/du = -omega < 0.
# The range of F over the box is therefore [F at (alpha_lo, b_hi, u_hi), F at (alpha_hi, b_lo,
# u_lo)], both ends by quadrature in a private mpmath context (no global precision is touched).


def _F_corner(alpha, beta, b, u) -> str:
    """F(u) = int_u^1 omega (Eq. 5) for the independent roots alpha, beta and b, by tanh-sinh
    quadrature with x = 1 - s^2 (the integrand is then smooth at 1), as a decimal string."""
    mp = _MP
    alpha, beta, b, u = (mp.mpf(Fraction(v).numerator) / Fraction(v).denominator
                         for v in (alpha, beta, b, u))

    def om(x):
        return (1 - b * x) / (b * mp.sqrt(x * (x - beta) * (x - alpha)))

    return mp.nstr(mp.quad(lambda s: 2 * om(1 - s * s), [0, mp.sqrt(1 - u)]), DPS)


def _box_range(alpha, ra, beta, b, rb, u, ru) -> tuple[arb, arb]:
    """The exact range of F over the box (module comment above), as balls of 40 digits."""
    lo = _F_corner(Fraction(alpha) - Fraction(ra), beta, Fraction(b) + Fraction(rb),
                   Fraction(u) + Fraction(ru))
    hi = _F_corner(Fraction(alpha) + Fraction(ra), beta, Fraction(b) - Fraction(rb),
                   Fraction(u) - Fraction(ru))
    return arb(lo), arb(hi)


def _dyadic(q: Fraction | int, r: Fraction | int = 0) -> arb:
    """The exact ball q +- r (dyadic q and r: no rounding)."""
    q, r = Fraction(q), Fraction(r)
    return arb(float(q), float(r))


@pytest.mark.parametrize("case", [
    # M = sup F <= (F_m + E_b + E_u)/(1 - rho): with r_u = 0 and wide alpha and b, the
    # term M rho carries r_alpha r_b (line `M = (Fm.upper() + E_b + E_u) / (1 - rho)`;
    # with -E_b the ball ends 0.28 of the range below F(alpha_hi, b_lo))
    dict(alpha=-50, ra=25, b=Fraction(1, 4), rb=Fraction(7, 64), u=1 - Fraction(1, 2**10),
         ru=0, width=8),
    # J_sup = (J_m + E_uJ)/(1 - rho) bounds J = int dx/y at u_m: with b near 1 and wide b and
    # u, E_b = r_b J_sup/b_lo^2 must not lose r_b E_uJ/b^2 (line `J_sup = (Jm.upper() +
    # E_uJ) / (1 - rho)`; with -E_uJ the ball ends 0.08 of the range below F(u_lo, b_lo)).
    # E_uJ = r_u sup(1/y) = r_u omega b/(1 - bu) (`E_uJ = (u.rad() * w * k.b ...`): with
    # u.rad() / w (omega < 1 here) the ball is 131 times the range, not 1.6
    dict(alpha=-50, ra=0, b=Fraction(31, 32), rb=Fraction(3, 128), u=Fraction(61, 64),
         ru=Fraction(3, 256), width=3),
])
def test_F_ball_cross_terms_of_two_radii(case):
    """agm.py ``F_ball`` (midpoint mode, mean-value bound): a box with two wide radii must
    contain F at both ends of its range (monotonicity; ends by quadrature). The enclosure is
    wide (6.6 and 1.6 times the range, measured) but every first- and second-order term is
    needed, and no term may be inflated: its width is at most ``width`` times the range."""
    beta = Fraction(-1, 64)
    lo, hi = _box_range(case["alpha"], case["ra"], beta, case["b"], case["rb"], case["u"],
                        case["ru"])
    with working_dps(30):
        k = _constants(_dyadic(case["alpha"], case["ra"]), _dyadic(beta),
                       _dyadic(case["b"], case["rb"]))
        ball = agm.F_ball(k, _dyadic(case["u"], case["ru"]))
        assert ball is not None
        assert ball.contains(lo) and ball.contains(hi)
        assert 2 * ball.rad() < case["width"] * (hi - lo).lower()


def test_F_ball_declines_a_wide_u_ball_at_the_lower_end():
    """agm.py ``_landen`` (``m_ball`` not finite): for a = 1, b = 1/2, c = -1/5 (alpha = -2,
    beta = 2/5) at 320 digits (above CROSSOVER_BITS, so that carlson.F_ball tries Landen
    first), the ball u = [103/256, 7/16] next to beta made the angle's integer m a NaN and
    ``round`` raised ValueError (a bug, found probing the mutant of ``flip = not Z.real > 0``).
    Landen must decline (None) and Carlson's route enclose F at both ends (quadrature)."""
    alpha, beta, b = Fraction(-2), Fraction(2, 5), Fraction(1, 2)
    ends = [arb(_F_corner(alpha, beta, b, u)) for u in (Fraction(103, 256), Fraction(7, 16))]
    with working_dps(320):
        assert flint.ctx.prec >= agm.CROSSOVER_BITS
        k = _constants(arb(-2), arb(2) / 5, arb(1) / 2)
        u = _dyadic(Fraction(215, 512), Fraction(9, 512))
        got = agm.F_ball(k, u)
        assert got is None or (got.contains(ends[0]) and got.contains(ends[1]))
        ball = carlson.F_ball(k, u)
        assert ball.contains(ends[0]) and ball.contains(ends[1])


def test_landen_angle_when_Z_straddles_the_positive_real_axis():
    """agm.py ``flip = not Z.real > 0 and ...``: the angle of Z is taken as arg(-Z) + pi only
    when Z may lie on the negative real axis. With start values of 1/10 relative radius
    (x = 0, y = 61/1024, z - y = 2^-13, p - z = 2^-20; each difference its own ball) the ball
    of Z straddles the positive real axis (Re Z about 0.2, Im Z in [-0.033, 0.033]); flipping
    there gives an angle ball of width 2 pi and ``_landen`` declines. It must not decline: the
    inputs are admissible for certain. The enclosures are wide (no digit of R_F) but must
    contain R_F(0, y, z) and R_J(0, y, z, p) at the centre (quadrature, DLMF 19.16.1-2).
    For exact inputs Z stays inside the open fourth quadrant (arg Z in (-pi/2, 0) on 20000
    random inputs over 15 decades), so only such wide balls reach this branch."""
    y, zy, pz = Fraction(61, 1024), Fraction(1, 2**13), Fraction(1, 2**20)
    z, p = y + zy, y + zy + pz
    rf, rj = _rf_rj_reference("0", *(_decimal(v) for v in (y, z, p)))
    with working_dps(20):
        def ball(q: Fraction) -> arb:
            v = _dyadic(q)
            return arb(v, (v / 10).upper())

        got = agm._landen(arb(0), ball(y), ball(z), ball(p), ball(zy), ball(pz), ball(p - y))
        assert got is not None
        G, rhoH = got
        rho = _dyadic(p).sqrt() * _dyadic(pz).sqrt() * _dyadic(p - y).sqrt() / 2
        assert G.contains(arb(rf)) and rhoH.contains(arb(rj) * rho / 3)


def _no_agm_step(*args):
    """Stands for ``carlson.complete_rf_rj`` declining (its ``None``), to reach the routes
    taken then."""
    return None


def test_F_at_beta_when_the_complete_agm_declines(monkeypatch):
    """carlson.py ``F_ball`` at u = beta (``q0, qb = acb(u), acb(0) if at_beta ...``): when
    the one-AGM complete integrals decline (``None``: an argument not certainly positive),
    Carlson's R_F, R_J with q_beta = 0 must give F(beta) = int_beta^1 omega (Eq. 5), here for
    OSC (beta = 1/60) against quadrature of the definition by x = beta + (1 - beta)
    sin^2(theta) (dx / sqrt((x - beta)(1 - x)) = 2 dtheta: both ends analytic) (``acb(1)``
    for q_beta missed it)."""
    monkeypatch.setattr(carlson, "complete_rf_rj", _no_agm_step)
    with mpmath.workdps(DPS):
        a, b = mpmath.mpf("12.54"), mpmath.mpf("0.06")
        alpha, beta = -a / b, mpmath.mpf("0.001") / b

        def f(t):
            x = beta + (1 - beta) * mpmath.sin(t) ** 2
            return 2 * (1 - b * x) / (b * mpmath.sqrt(x * (x - alpha)))

        ref = mpmath.nstr(mpmath.quad(f, [0, mpmath.pi / 2]), DPS)
    with working_dps(30):
        ball = carlson.F_arb(OSC, Fraction(1, 60))
        assert ball.contains(arb(ref)) or abs(ball - arb(ref)) < arb("1e-25")
        assert ball.rad() < 1e-20


def test_gap_half_period_when_the_complete_agm_declines(monkeypatch):
    """carlson.py ``gap_half_period_arb`` (``rf_real(zero, pa, p1), rj_real(zero, pa, p1,
    arb(1))``, the route taken when the one-AGM complete integrals decline): S = int_0^beta
    omega over the gap of OSC, against quadrature by x = beta sin^2(theta) (``arb(2)`` for R_J's
    fourth argument missed it)."""
    monkeypatch.setattr(carlson, "complete_rf_rj", _no_agm_step)
    with mpmath.workdps(DPS):
        a, b = mpmath.mpf("12.54"), mpmath.mpf("0.06")
        alpha, beta = -a / b, mpmath.mpf("0.001") / b

        def f(t):
            x = beta * mpmath.sin(t) ** 2
            return 2 * (1 - b * x) / (b * mpmath.sqrt((1 - x) * (x - alpha)))

        ref = mpmath.quad(f, [0, mpmath.pi / 2])
    with working_dps(30):
        ball = carlson.gap_half_period_arb(OSC)
        assert ball.contains(arb(mpmath.nstr(ref, DPS))) \
            or abs(ball - arb(mpmath.nstr(ref, DPS))) < arb("1e-25")
        assert ball.rad() < 1e-20

"""Euler's equations (Sup. Sec. II): symbolic Eq. (1), time integration, closed-form period."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from riemann_tre import DomainError, ParameterError
from riemann_tre.integrals.carlson import F
from riemann_tre.mechanics import euler as eulermod
from riemann_tre.mechanics.body import Body, body, c_from_momentum
from riemann_tre.mechanics.eq1 import derive_eq1
from riemann_tre.mechanics.euler import integrate_body, period, return_time

# (moments in input order, J0 in the same order, regime): both regimes, a permuted input order
# and the skateboard of Sup. Sec. I. The first two are tests/reference/generate_reference.py's
# PER_CASES.
CASES = [
    ((3, 2, 1), ("0.1", "1.0", "0.3"), "rotating"),
    ((3, 2, 1), ("1.0", "0.2", "0.1"), "oscillating"),
    ((3, 2, 1), ("0.1", "0.3", "1.0"), "rotating"),
    (("0.012", "0.123", "0.113"), ("0.5", "-0.2", "1"), "rotating"),
    (("0.012", "0.123", "0.113"), ("0.05", "1", "0.3"), "oscillating"),
]


def landau_lifshitz_T(I, J, dps):
    """Landau & Lifshitz, Mechanics Sec. 37 (independent closed form, mpmath.ellipk).

    Their ordering I1 < I2 < I3 is (I_z, I_y, I_x); M1, M2, M3 = J_z, J_y, J_x. For
    M^2 > 2E I2 (the paper's c < 0) T = 4K(k) sqrt(I1 I2 I3/((I3-I2)(M^2-2E I1))),
    k^2 = (I2-I1)(2E I3-M^2)/((I3-I2)(M^2-2E I1)); otherwise suffixes 1 and 3 interchanged.
    """
    with mpmath.workdps(dps + 10):
        bd = Body.from_moments(*I)
        Ix, Iy, Iz = (mpmath.mpf(v.numerator) / v.denominator for v in bd.moments)
        Jx, Jy, Jz = (mpmath.mpf(v) for v in bd.to_principal(J))
        I1, I2, I3, M1, M2, M3 = Iz, Iy, Ix, Jz, Jy, Jx
        MM, E2 = M1**2 + M2**2 + M3**2, M1**2 / I1 + M2**2 / I2 + M3**2 / I3
        if MM > E2 * I2:
            k2 = (I2 - I1) * (E2 * I3 - MM) / ((I3 - I2) * (MM - E2 * I1))
            T = 4 * mpmath.ellipk(k2) * mpmath.sqrt(I1 * I2 * I3 / ((I3 - I2) * (MM - E2 * I1)))
        else:
            k2 = (I3 - I2) * (MM - E2 * I1) / ((I2 - I1) * (E2 * I3 - MM))
            T = 4 * mpmath.ellipk(k2) * mpmath.sqrt(I1 * I2 * I3 / ((I2 - I1) * (E2 * I3 - MM)))
        return +T


def rel(x, y):
    return abs(x - y) / abs(y)


def test_all_is_pinned():
    assert sorted(eulermod.__all__) == sorted(
        ["PeriodResult", "ReturnTime", "Trajectory", "integrate_body", "period", "return_time"]
    )


# Symbolic ----------------------------------------------------------------------------------
def test_derive_eq1_verified():
    d = derive_eq1()
    assert d.verified
    assert all(sp.S(v) == 0 for v in d.checks.values())
    assert len(d.checks) >= 11
    s = d.symbols
    a, b, c, th, ps = s["a"], s["b"], s["c"], s["theta"], s["psi"]
    C2 = sp.cos(ps) ** 2
    # the printed forms of Sup. Sec. II
    assert sp.simplify(d.dpsi_dphi - (a + b * C2) * sp.cos(th) / (1 - b * C2)) == 0
    assert sp.simplify(d.c_expr - (a - sp.sin(th) ** 2 * (a + b * C2))) == 0
    assert sp.simplify(d.dpsi_dphi_squared - (a + b * C2) * (c + b * C2) / (1 - b * C2) ** 2) == 0


# Closed-form period ------------------------------------------------------------------------
@pytest.mark.parametrize("I,J,regime", CASES)
def test_period_matches_landau_lifshitz(I, J, regime):
    # Independent closed form (mpmath.ellipk, Landau-Lifshitz) at 30 and 60 digits.
    for dps in (30, 60):
        r = period(I, J, dps=dps)
        assert r.regime == regime and r.T.rigorous
        assert r.T.error < mpmath.mpf(10) ** -dps * r.T.value
        with mpmath.workdps(dps + 5):
            assert rel(r.T.value, landau_lifshitz_T(I, J, dps)) < mpmath.mpf(10) ** (2 - dps)


def test_period_precision_ladder():
    I, J = CASES[3][:2]
    vals = [period(I, J, dps=d) for d in (15, 30, 60, 120)]
    with mpmath.workdps(130):
        for lo, hi in zip(vals, vals[1:], strict=False):
            for q in ("T", "dphi"):
                x, y = getattr(lo, q), getattr(hi, q)
                assert abs(x.value - y.value) <= x.error + y.error
                assert abs(x.value - y.value) < mpmath.mpf(10) ** (-x.dps) * abs(y.value)


def quad_T_dphi(I, J, dps):
    """T and dphi by tanh-sinh in t, x = u0 + (1 - u0) sin^2 t (independent of Carlson).

    The substitution removes the two square-root endpoint factors of P(x), leaving a smooth
    integrand: int_{u0}^1 R(x) dx/sqrt(P) = int_0^{pi/2} 2 R(x)/sqrt(Q(x)) dt with Q the other
    two factors.
    """
    bd = Body.from_moments(*I)
    c = c_from_momentum(bd, J)
    with mpmath.workdps(dps + 10):
        q = lambda v: mpmath.mpf(v.numerator) / v.denominator  # noqa: E731
        a, b, cc, Iy = q(bd.a), q(bd.b), q(c), q(bd.Iy)
        alpha, beta = -a / b, -cc / b
        u0 = beta if c < 0 else mpmath.mpf(0)
        other = (lambda x: x * (x - alpha)) if c < 0 else (lambda x: (x - beta) * (x - alpha))
        x_of = lambda t: u0 + (1 - u0) * mpmath.sin(t) ** 2  # noqa: E731
        K = mpmath.quad(lambda t: 2 / mpmath.sqrt(other(x_of(t))), [0, mpmath.pi / 2])
        Phi = mpmath.quad(lambda t: 2 * (1 - b * x_of(t)) / (b * mpmath.sqrt(other(x_of(t)))),
                          [0, mpmath.pi / 2])
        Jm = mpmath.sqrt(sum(mpmath.mpf(v) ** 2 for v in J))
        return +(2 * Iy / (Jm * b) * K), +(2 * Phi)


@pytest.mark.parametrize("I,J,regime", CASES)
def test_period_and_dphi_vs_quadrature(I, J, regime):
    r = period(I, J, dps=40)
    T, dphi = quad_T_dphi(I, J, 40)
    with mpmath.workdps(50):
        assert rel(r.T.value, T) < mpmath.mpf(10) ** -38
        assert rel(r.dphi.value, dphi) < mpmath.mpf(10) ** -38


def test_dphi_is_twice_F0_of_elliptic_module_when_rotating():
    # Identity: dphi = 2 F(0) = 2 int_0^1 omega, with riemann_tre.integrals.carlson.F (its own
    # code).
    for I, J, regime in CASES:
        if regime != "rotating":
            continue
        r = period(I, J, dps=30)
        f = F(r.parameters, 0, dps=30)
        with mpmath.workdps(40):
            assert abs(r.dphi.value - 2 * f.value) < 2 * f.error + r.dphi.error + mpmath.mpf(
                10) ** -30


def test_period_is_invariant_under_axis_relabelling():
    r1 = period((3, 2, 1), ("0.1", "1.0", "0.3"), dps=30)
    r2 = period((1, 3, 2), ("0.3", "0.1", "1.0"), dps=30)
    assert r1.T.value == r2.T.value and r1.dphi.value == r2.dphi.value


def test_dpsi_sign_follows_J_z():
    r_plus = period((3, 2, 1), ("0.1", "0.3", "1.0"))
    r_minus = period((3, 2, 1), ("0.1", "0.3", "-1.0"))
    assert abs(r_plus.dpsi.value - 2 * mpmath.pi) < 1e-15
    assert r_minus.dpsi.value + r_plus.dpsi.value == 0
    assert period((3, 2, 1), ("1.0", "0.2", "0.1")).dpsi.value == 0


def test_small_oscillation_limit_about_x():
    # Known answer (linearised Euler equations about the x-axis): T -> 2 pi / (J sqrt((1/I_y -
    # 1/I_x)(1/I_z - 1/I_x))) and dphi -> 2 pi (1 - b)/sqrt(b (a + b)) as c -> -b.
    I, J = (3, 2, 1), ("1", "1e-8", "1e-8")
    r = period(I, J, dps=30)
    bd = Body.from_moments(*I)
    a, b = float(bd.a), float(bd.b)
    T0 = 2 * np.pi / (1 * np.sqrt((1 / 2 - 1 / 3) * (1 - 1 / 3)))
    assert rel(float(r.T.value), T0) < 1e-12
    assert rel(float(r.dphi.value), 2 * np.pi * (1 - b) / np.sqrt(b * (a + b))) < 1e-12


def test_separatrix_and_stationary_rotations_raise():
    # b J_x^2 = a J_z^2 with a = 1, b = 1/4: J = (2, 5, 1) has c = 0 exactly.
    bd = Body.from_moments(Fraction(4, 3), 1, Fraction(1, 2))
    assert (bd.a, bd.b) == (1, Fraction(1, 4))
    assert c_from_momentum(bd, (2, 5, 1)) == 0
    with pytest.raises(DomainError, match="separatrix"):
        period(bd, (2, 5, 1))
    with pytest.raises(DomainError, match="separatrix"):
        period((3, 2, 1), (0, 1, 0))
    with pytest.raises(DomainError, match="principal axis x"):
        period((3, 2, 1), (1, 0, 0))
    with pytest.raises(DomainError, match="principal axis z"):
        period((3, 2, 1), (0, 0, 2))
    with pytest.raises(ParameterError, match="non-zero"):
        period((3, 2, 1), (0, 0, 0))
    with pytest.raises(ParameterError, match="three moments"):
        period((3, 2), (1, 0, 0))


@settings(max_examples=25, deadline=None)
@given(st.fractions(min_value=Fraction(11, 10), max_value=20, max_denominator=100),
       st.fractions(min_value=Fraction(1, 20), max_value=Fraction(19, 20), max_denominator=100),
       st.tuples(*[st.integers(-9, 9)] * 3))
def test_period_property_vs_landau_lifshitz(ratio_y, ratio_x, J):
    # Random body I_z = 1, I_y = ratio_y, I_x = I_y / ratio_x and random J: 20 digits.
    I = (ratio_y / ratio_x, ratio_y, 1)
    bd = Body.from_moments(*I)
    if J == (0, 0, 0):
        return
    c = c_from_momentum(bd, J)
    if c in (0, -bd.b, bd.a):
        return
    r = period(bd, J, dps=20)
    assert rel(r.T.value, landau_lifshitz_T(I, J, 20)) < mpmath.mpf(10) ** -18


# Time integration ----------------------------------------------------------------------------
@pytest.mark.parametrize("I,J,regime", CASES)
def test_period_vs_scipy_return_time(I, J, regime):
    # Independent: first return of J(t) located by DOP853 event detection (rtol 1e-13).
    r = period(I, J, dps=20)
    m = return_time(I, J)
    assert rel(m.T, float(r.T.value)) < 1e-10
    assert rel(m.dphi, float(r.dphi.value)) < 1e-10
    assert abs(m.dpsi - float(r.dpsi.value)) < 1e-9


@pytest.mark.parametrize("I,J,regime", CASES)
def test_integration_over_one_period(I, J, regime):
    r = period(I, J, dps=20)
    T = float(r.T.value)
    tr = integrate_body(I, J, T, n_points=401)
    bd = tr.body
    J0 = np.array([float(v) for v in bd.to_principal(J)])
    Jn = np.linalg.norm(J0)
    assert np.allclose(tr.J[0], J0, rtol=0, atol=1e-15 * Jn)
    assert np.max(np.abs(tr.J[-1] - J0)) < 1e-9 * Jn  # back at the start after T
    assert abs(tr.phi[-1] - float(r.dphi.value)) < 1e-9
    assert abs(tr.psi[-1] - tr.psi[0] - float(r.dpsi.value)) < 1e-9
    assert tr.drift["J^2"] < 1e-10 and tr.drift["2H"] < 1e-10
    # the integrated psi is atan2(J_y, -J_x) unwrapped, theta = arccos(J_z/J)
    psi_geo = np.unwrap(np.arctan2(tr.J[:, 1], -tr.J[:, 0]))
    assert np.max(np.abs(psi_geo - psi_geo[0] - (tr.psi - tr.psi[0]))) < 1e-8
    assert np.allclose(np.cos(tr.theta), tr.J[:, 2] / Jn, atol=1e-12)
    # input-order columns
    assert np.allclose(tr.J_input()[0], [float(v) for v in J])
    # phi increases monotonically (phi' = J(sin^2/I_y + cos^2/I_x) > 0)
    assert np.all(np.diff(tr.phi) > 0)


def test_angle_rates_match_sup_sec_II():
    # theta', phi', psi' of the integration (finite differences of the dense samples) against
    # the printed system of Sup. Sec. II.
    I, J = (3, 2, 1), ("0.1", "1.0", "0.3")
    tr = integrate_body(I, J, 2.0, n_points=2001, rtol=1e-13)
    Ix, Iy, Iz = 3.0, 2.0, 1.0
    Jm = np.linalg.norm(tr.J[0])
    t, th, ph, ps = tr.t, tr.theta, tr.phi, tr.psi
    s2, c2 = np.sin(ps) ** 2, np.cos(ps) ** 2
    rates = {
        "theta": Jm * (1 / Iy - 1 / Ix) * np.sin(th) * np.sin(ps) * np.cos(ps),
        "phi": Jm * (s2 / Iy + c2 / Ix),
        "psi": Jm * (1 / Iz - s2 / Iy - c2 / Ix) * np.cos(th),
    }
    for name, y in (("theta", th), ("phi", ph), ("psi", ps)):
        fd = np.gradient(y, t, edge_order=2)
        assert np.max(np.abs(fd[5:-5] - rates[name][5:-5])) < 1e-5, name


def test_mpmath_return_time_25_digits():
    # mpmath.odefun (Taylor) at dps=25 against the Carlson closed form: >= 20 digits.
    I, J = (3, 2, 1), ("1.0", "0.2", "0.1")
    r = period(I, J, dps=30)
    m = return_time(I, J, method="mpmath", dps=25)
    with mpmath.workdps(40):
        assert rel(m.T, r.T.value) < mpmath.mpf(10) ** -20
        assert rel(m.dphi, r.dphi.value) < mpmath.mpf(10) ** -20
        assert abs(m.dpsi - r.dpsi.value) < mpmath.mpf(10) ** -20


def test_mpmath_integration_closes_after_one_period():
    I, J = ("0.012", "0.123", "0.113"), ("0.5", "-0.2", "1")
    r = period(I, J, dps=30)
    tr = integrate_body(I, J, r.T.value, method="mpmath", dps=25, n_points=3)
    bd = tr.body
    with mpmath.workdps(40):
        J0 = [mpmath.mpf(v) for v in bd.to_principal(J)]
        assert max(abs(tr.J[-1][k] - J0[k]) for k in range(3)) < mpmath.mpf(10) ** -22
        assert rel(tr.phi[-1], r.dphi.value) < mpmath.mpf(10) ** -22
        assert abs(tr.psi[-1] - tr.psi[0] - r.dpsi.value) < mpmath.mpf(10) ** -22
        assert tr.drift["J^2"] < mpmath.mpf(10) ** -25
    # and the double-precision integration agrees with it to ~1e-10
    ts = integrate_body(I, J, float(r.T.value), n_points=3)
    assert np.allclose(ts.phi, [float(v) for v in tr.phi], rtol=1e-10, atol=1e-12)


def test_racket_half_period_is_one_flip():
    # Table 1's racket (a = 12.54, b = 0.06) on a rotating trajectory near the separatrix
    # (b J_x^2 slightly below a J_z^2). The rotation by pi about z maps the orbit to itself, so
    # after T/2 psi has advanced by exactly pi (one flip, psi: -pi/2 -> pi/2 as in Eq. 2) and
    # phi by dphi/2 = F(0) = int_0^1 omega, the Dzhanibekov Delta phi of Sup. Sec. IV.
    rk = body("racket")
    J = rk.from_principal((Fraction(-1), Fraction(1, 3), Fraction(7, 100)))
    c = c_from_momentum(rk, J)
    assert 0 < c < Fraction(1, 100)
    r = period(rk, J, dps=20)
    T = float(r.T.value)
    tr = integrate_body(rk, J, T / 2, n_points=201)
    assert abs(tr.psi[-1] - tr.psi[0] - np.pi) < 1e-9
    f0 = float(F(r.parameters, 0, dps=20).value)
    assert abs(tr.phi[-1] - f0) < 1e-9
    assert abs(float(r.dphi.value) - 2 * f0) < 1e-14
    # J(T/2) is the image of J0 under the rotation by pi about z
    Jp = np.array([float(v) for v in rk.to_principal(J)])
    assert np.max(np.abs(tr.J[-1] - Jp * np.array([-1, -1, 1]))) < 1e-9


def test_integration_argument_errors():
    with pytest.raises(ParameterError, match="method"):
        integrate_body((3, 2, 1), (1, 1, 1), 1.0, method="rk4")
    with pytest.raises(ParameterError, match="dps applies"):
        integrate_body((3, 2, 1), (1, 1, 1), 1.0, dps=30)
    with pytest.raises(ParameterError, match="t_final must be > 0"):
        integrate_body((3, 2, 1), (1, 1, 1), 0)
    with pytest.raises(ParameterError, match="rtol"):
        integrate_body((3, 2, 1), (1, 1, 1), 1.0, rtol=1e-20)
    with pytest.raises(ParameterError, match="increasing"):
        integrate_body((3, 2, 1), (1, 1, 1), 1.0, t_eval=[0.5, 0.1])
    with pytest.raises(ParameterError, match="t_eval must lie"):
        integrate_body((3, 2, 1), (1, 1, 1), 1.0, t_eval=[0.5, 2.0])
    with pytest.raises(DomainError, match="z-axis"):
        integrate_body((3, 2, 1), (0, 0, 1), 1.0)
    with pytest.raises(ParameterError, match="non-zero"):
        integrate_body((3, 2, 1), (0, 0, 0), 1.0)

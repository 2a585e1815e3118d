"""The reduced phase space (psi, dpsi/dphi) of Eq. (1) and Fig. 2."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from riemann_tre import ParameterError, Parameters
from riemann_tre.mechanics import phase_space as ps
from riemann_tre.mechanics.body import Body, c_from_momentum
from riemann_tre.mechanics.euler import integrate_body, period
from riemann_tre.mechanics.phase_space import (
    boundary,
    c_from_point,
    dpsi_dphi,
    fixed_points,
    phase_trajectory,
    separatrix,
)

A, B = 12.0, 0.05  # Fig. 2


def test_all_is_pinned():
    assert sorted(ps.__all__) == sorted(
        ["FixedPoint", "PhaseCurve", "boundary", "c_from_point", "dpsi_dphi", "fixed_points",
         "phase_trajectory", "separatrix"]
    )


@settings(max_examples=80, deadline=None)
@given(st.floats(0.1, 50), st.floats(0.01, 0.95), st.floats(-1, 1), st.floats(-3, 3))
def test_c_from_point_inverts_eq1(a, b, c_frac, psi):
    # Identity: c(psi, v(psi; c)) = c on both branches, wherever v is real.
    c = c_frac * (a if c_frac > 0 else b) * 0.999
    v = dpsi_dphi(a, b, c, psi)
    if np.isnan(v):
        assert c + b * np.cos(psi) ** 2 < 0
        return
    for s in (1, -1):
        assert abs(c_from_point(a, b, psi, s * v) - c) < 1e-12 * (1 + a)


def test_oscillating_loop_from_a_point():
    cur = phase_trajectory((A, B), 0.1, 0.3)
    assert cur.regime == "oscillating" and cur.c < 0 and cur.branch == 0
    assert cur.psi[0] == cur.psi[-1] and cur.v[0] == cur.v[-1] == 0  # closed
    psi_m = np.arccos(np.sqrt(-cur.c / B))  # turning points: cos^2 psi = beta
    assert np.max(np.abs(cur.psi)) <= psi_m + 1e-15
    assert np.allclose(c_from_point(A, B, cur.psi, cur.v, strict=False), cur.c, atol=1e-12)
    # a loop around pi for a point near pi
    cur2 = phase_trajectory((A, B), np.pi + 0.1, 0.3)
    assert abs((cur2.psi.min() + cur2.psi.max()) / 2 - np.pi) < 1e-12
    assert abs(cur2.c - cur.c) < 1e-15


def test_rotating_branch_from_a_point():
    cur = phase_trajectory((A, B), np.pi / 2, -1.0)
    assert cur.regime == "rotating" and cur.branch == -1
    assert np.all(cur.v < 0) and not np.any(np.isnan(cur.v))
    assert cur.psi[0] == -np.pi and cur.psi[-1] == np.pi
    # c from Eq. (c-of-point) at cos(psi0) = 0: c = v0^2 / a
    assert abs(cur.c - 1 / A) < 1e-15
    assert np.allclose(c_from_point(A, B, cur.psi, cur.v), cur.c, atol=1e-12)
    m = cur.mirror()
    assert m.branch == 1 and np.all(m.v > 0) and m.v0 == 1.0


def test_from_parameters_with_and_without_grid():
    p = Parameters("12", "0.05", "-0.01")
    cur = phase_trajectory(p)
    assert cur.regime == "oscillating" and abs(cur.c + 0.01) < 1e-17
    grid = np.linspace(-np.pi, np.pi, 9)
    g = phase_trajectory(p, grid)
    # NaN exactly where c + b cos^2 psi < 0
    assert np.array_equal(np.isnan(g.v), -0.01 + 0.05 * np.cos(grid) ** 2 < 0)
    with pytest.raises(ParameterError, match="pass p = \\(a, b\\)"):
        phase_trajectory(p, 0.0, 0.1)
    with pytest.raises(ParameterError, match="initial point"):
        phase_trajectory((A, B), 0.0)
    with pytest.raises(ParameterError, match="n must be"):
        phase_trajectory((A, B), 0.0, 0.1, n=2)


def test_separatrix_is_c_zero_and_has_slope_sqrt_ab():
    psi = np.linspace(-3, 3, 61)
    assert np.allclose(separatrix(A, B, psi), np.abs(dpsi_dphi(A, B, 0.0, psi)), atol=1e-15)
    # Known answer: v ~ sqrt(ab) |psi - pi/2| at the saddle (linearisation of Eq. 1)
    d = 1e-6
    assert abs(separatrix(A, B, np.pi / 2 + d) / d - np.sqrt(A * B)) < 1e-6
    # it reaches sqrt((a+b) b)/(1-b) at psi = 0
    assert abs(separatrix(A, B, 0.0) - np.sqrt((A + B) * B) / (1 - B)) < 1e-15


def test_boundary_is_c_equals_a():
    psi = np.linspace(-3, 3, 31)
    assert np.allclose(boundary(A, B, psi), dpsi_dphi(A, B, A, psi), rtol=1e-14)


def test_fixed_points():
    fps = fixed_points(A, B)
    assert [(round(f.psi / (np.pi / 2)), f.kind) for f in fps] == [
        (-2, "centre"), (-1, "saddle"), (0, "centre"), (1, "saddle"), (2, "centre")]
    assert all(f.v == 0 for f in fps)
    centre = next(f for f in fps if f.psi == 0)
    saddle = next(f for f in fps if f.kind == "saddle")
    assert centre.stable and not saddle.stable
    assert (centre.axis, saddle.axis) == ("x", "y") and (centre.c, saddle.c) == (-B, 0.0)
    assert abs(saddle.rate - np.sqrt(A * B)) < 1e-15
    # A point next to the saddle is (numerically) on the separatrix; one at a centre has c = -b.
    assert abs(c_from_point(A, B, np.pi / 2, 0.0)) < 1e-30
    with pytest.raises(ParameterError, match="outside"):
        c_from_point(A, B, 0.0, 0.0)


def test_centre_frequency_matches_the_body_period():
    # Independent: dphi over one small oscillation from the Carlson closed form (euler.period)
    # tends to 2 pi / rate, rate = sqrt(b(a+b))/(1-b), as c -> -b.
    bd = Body.from_moments(3, 2, 1)
    r = period(bd, ("1", "1e-7", "1e-7"), dps=20)
    centre = fixed_points(float(bd.a), float(bd.b), -0.1, 0.1)[0]
    assert abs(float(r.dphi.value) - 2 * np.pi / centre.rate) < 1e-10


@pytest.mark.parametrize("J", [("0.1", "1.0", "0.3"), ("1.0", "0.2", "0.1")])
def test_time_integration_stays_on_its_level_curve(J):
    # Identity across modules: along a solution of Euler's equations the point
    # (psi, dpsi/dphi = psi'/phi') has c(psi, v) = 2 I_y H/J^2 - 1 (Eq. 1 is a first integral).
    bd = Body.from_moments(3, 2, 1)
    c = float(c_from_momentum(bd, J))
    tr = integrate_body(bd, J, 10.0, n_points=101)
    Jx, Jy, Jz = tr.J.T
    Jm = np.linalg.norm(tr.J[0])
    s = (Jy**2 / 2 + Jx**2 / 3) / (Jx**2 + Jy**2)
    v = Jz * (1 - s) / (Jm * s)  # psi'/phi' with I_z = 1
    assert np.allclose(c_from_point(float(bd.a), float(bd.b), tr.psi, v), c, atol=1e-10)


def test_bad_inputs():
    with pytest.raises(ParameterError, match="a must be > 0"):
        dpsi_dphi(0, B, 0, 0.0)
    with pytest.raises(ParameterError, match="0 < b < 1"):
        separatrix(A, 1.5, 0.0)
    with pytest.raises(ParameterError, match="sign"):
        dpsi_dphi(A, B, 0, 0.0, sign=2)
    with pytest.raises(ParameterError, match="outside -b < c < a"):
        c_from_point(A, B, 0.0, 100.0)
    assert np.isnan(c_from_point(A, B, [0.0, 0.0], [0.1, 100.0], strict=False)[1])
    with pytest.raises(ParameterError, match="psi_min <= psi_max"):
        fixed_points(A, B, 1.0, 0.0)

"""The twist map of Fig. 7 (riemann_tre.mechanics.twist_map): elliptic-integral grid against the
Euler ODE."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from riemann_tre import ParameterError
from riemann_tre.integrals.carlson import F_double
from riemann_tre.mechanics import twist_map as tw
from riemann_tre.mechanics.twist_map import (
    flight_time,
    initial_c,
    phase_curve,
    separatrix_v,
    twist_grid,
    twist_ode,
)

RACKET = (12.54, 0.06)  # Table S1
BOOK = (1.11, 0.31)

# (psi0, v0) sample points: both regimes, both signs of v0, turning points (v0 = 0), a wide
# spread of psi0 (several periods), rotations that cross several saddles.
SAMPLES = [
    (0.3, 0.2), (0.3, -0.2), (-1.0, 0.5), (-1.0, -0.5), (2.0, 0.3), (2.0, -0.3),
    (1.2, 0.0), (-1.4, 0.0), (3.5, 0.0), (0.7, 0.9), (0.7, -0.9), (-2.5, 1.3), (-2.5, -1.3),
    (1.57, 0.5), (1.57, -0.5), (-1.2, 0.8), (0.0, 2.0), (0.0, -2.0), (4.0, 1.0), (-7.0, -0.7),
    (1.5, 0.05), (-0.2, 0.87), (0.1, -1.1), (5.5, 3.0),
]


def test_all_is_pinned():
    assert sorted(tw.__all__) == sorted(
        ["flight_time", "initial_c", "phase_curve", "separatrix_v", "twist_grid", "twist_ode"]
    )


@pytest.mark.parametrize("body", [RACKET, BOOK], ids=["racket", "book"])
def test_grid_matches_ode_at_sample_points(body):
    # Two independent methods: Carlson + vector Newton against DOP853 on the Euler angles.
    a, b = body
    psi0 = np.array([p for p, _ in SAMPLES])
    v0 = np.array([v for _, v in SAMPLES])
    c = initial_c(a, b, psi0, v0)
    keep = c < a
    psi0, v0, c = psi0[keep], v0[keep], c[keep]
    assert len(psi0) >= 20
    assert np.any(c < 0) and np.any(c > 0)  # both regimes
    assert np.any((c < 0) & (v0 > 0)) and np.any((c < 0) & (v0 < 0))
    assert np.any((c > 0) & (v0 > 0)) and np.any((c > 0) & (v0 < 0))
    grid = twist_grid(a, b, psi0, v0)
    ode = np.array([twist_ode(a, b, p, v) for p, v in zip(psi0, v0)])
    assert np.max(np.abs(grid - ode)) < 1e-7


def test_grid_matches_ode_on_a_meshgrid():
    a, b = RACKET
    P, V = np.meshgrid(np.linspace(-3.0, 3.0, 5), np.linspace(-1.7, 1.7, 5))
    grid = twist_grid(a, b, P, V)
    assert grid.shape == P.shape
    for i, j in [(0, 0), (1, 3), (2, 2), (3, 1), (4, 4), (2, 0)]:
        assert abs(grid[i, j] - twist_ode(a, b, P[i, j], V[i, j])) < 1e-7


@settings(max_examples=25, deadline=None)
@given(st.floats(0.2, 20), st.floats(0.02, 0.9), st.floats(-4, 4), st.floats(-1.5, 1.5))
def test_grid_matches_ode_random(a, b, psi0, s):
    # v0 in units of the separatrix height at psi = 0; the ODE error grows like
    # exp(2 pi sqrt(ab)) near the separatrix, so the bodies are kept moderate.
    if a * b > 2:
        a = 2 / b
    v0 = s * np.sqrt(b * (a + b)) / (1 - b)
    if not initial_c(a, b, psi0, v0) < a:
        return
    g = float(twist_grid(a, b, psi0, v0))
    o = twist_ode(a, b, psi0, v0, rtol=1e-12)
    assert abs(g - o) < 1e-7 * (1 + abs(o))


def test_symmetric_tre_configuration_theorem1():
    # Theorem 1 / Eq. (2): from psi0 = -pi/2 + eps_S, F(sin^2 eps_S) = 2 pi, the racket ends at
    # psi_f = pi/2 - eps_S (symmetry), so Delta psi = pi - 2 eps_S. eps_S lies within the
    # bounds of Proposition 1 (Sup. Sec. III), u_S < exp(-2 pi sqrt(ab) + M): the upper bound
    # printed in Theorem 1 has -m/2 where Proposition 1 gives +m/2, and eps_S exceeds it here.
    a, b = 40.0, 0.8
    c = 1e-30
    m = 2 * np.log(1 + np.sqrt(2)) / np.sqrt(0.5) + 2 * np.log(2)  # M(1/2) ~ 3.879
    assert abs(c) < b * np.exp(-2 * np.pi * np.sqrt(a * b) - m)
    eps = brentq(lambda e: F_double(a, b, c, np.sin(e) ** 2) - 2 * np.pi, 1e-14, 1.0,
                 xtol=1e-300, rtol=1e-15)
    assert np.arcsin(np.sqrt(c / b)) < eps < np.arcsin(np.exp(-np.pi * np.sqrt(a * b) + m / 2))
    psi0 = -np.pi / 2 + eps
    x0 = np.cos(psi0) ** 2
    v0 = np.sqrt((a + b * x0) * (c + b * x0)) / (1 - b * x0)
    d = float(twist_grid(a, b, psi0, v0))
    assert abs(d - (np.pi - 2 * eps)) < 1e-9
    assert abs(d - np.pi) < 1e-6  # the TRE: an almost perfect half-turn


def test_twist_tends_to_pi_for_asymmetric_bodies():
    # Near the separatrix, psi0 = -pi/2 + 0.05: the defect pi - |Delta psi| falls towards the
    # initial offset 0.05 as ab grows (the final offset eps_f ~ exp(-sqrt(ab) dphi) vanishes).
    defects = []
    for a, b in [(2.0, 0.2), (12.54, 0.06), (20.0, 0.5), (60.0, 0.9)]:
        psi0 = -np.pi / 2 + 0.05
        x0 = np.cos(psi0) ** 2
        v0 = 1.0001 * np.sqrt((a + b * x0) * b * x0) / (1 - b * x0)  # just outside: rotating
        defects.append(np.pi - float(twist_grid(a, b, psi0, v0)))
    assert all(d2 < d1 for d1, d2 in zip(defects, defects[1:]))
    assert defects[-1] < 0.05 + 1e-6


def test_small_oscillations_give_small_twist():
    # Near the centre psi = 0 (c ~ -b): harmonic motion of frequency sqrt(b(a+b))/(1-b)
    # (Sup. Sec. II), so Delta psi = r0 (cos(2 pi Omega) - 1) + O(r0^3).
    a, b = RACKET
    omega = np.sqrt(b * (a + b)) / (1 - b)
    for r0 in (1e-3, 1e-2):
        d = float(twist_grid(a, b, r0, 0.0))
        assert abs(d) <= 2 * r0
        assert abs(d - r0 * (np.cos(2 * np.pi * omega) - 1)) < 5 * r0**3
        assert abs(d - twist_ode(a, b, r0, 0.0)) < 1e-9


def test_fixed_points_do_not_move():
    a, b = RACKET
    d = twist_grid(a, b, np.array([0.0, np.pi / 2, -np.pi / 2, np.pi]), np.zeros(4))
    assert np.all(np.abs(d) < 1e-12)


def test_full_periods():
    # Identities: one rotating period F(0) turns psi by exactly pi; one oscillating period
    # 4 Q = 2 F(beta) brings psi back, half of it sends psi to -psi.
    a, b = RACKET
    psi0, v0 = 0.4, 1.2
    c = float(initial_c(a, b, psi0, v0))
    assert c > 0
    assert abs(float(twist_grid(a, b, psi0, v0, dphi=F_double(a, b, c, 0.0))) - np.pi) < 1e-12
    assert abs(float(twist_grid(a, b, psi0, -v0, dphi=F_double(a, b, c, 0.0))) + np.pi) < 1e-12
    psi0, v0 = 0.4, 0.3
    c = float(initial_c(a, b, psi0, v0))
    assert c < 0
    period = 2 * F_double(a, b, c, -c / b)
    assert abs(float(twist_grid(a, b, psi0, v0, dphi=period))) < 1e-10
    assert abs(float(twist_grid(a, b, psi0, v0, dphi=period / 2)) + 2 * psi0) < 1e-10


def test_flow_property():
    # Identity: 2 pi = pi + pi along a rotating trajectory (the velocity at the intermediate
    # point from Eq. 1, sign kept).
    a, b = RACKET
    psi0, v0 = -0.3, 0.95
    c = float(initial_c(a, b, psi0, v0))
    assert c > 0
    half = float(twist_grid(a, b, psi0, v0, dphi=np.pi))
    psi1 = psi0 + half
    x1 = np.cos(psi1) ** 2
    v1 = np.sqrt((a + b * x1) * (c + b * x1)) / (1 - b * x1)
    full = float(twist_grid(a, b, psi0, v0))
    assert abs(half + float(twist_grid(a, b, psi1, v1, dphi=np.pi)) - full) < 1e-11


def test_symmetries():
    # Eq. (1) is pi-periodic in psi and invariant under (psi, v) -> (-psi, -v).
    a, b = BOOK
    rng = np.random.default_rng(7)
    psi0 = rng.uniform(-1.5, 1.5, 50)
    v0 = rng.uniform(-1, 1, 50)
    d = twist_grid(a, b, psi0, v0)
    assert np.allclose(twist_grid(a, b, psi0 + np.pi, v0), d, atol=1e-11)
    assert np.allclose(twist_grid(a, b, -psi0, -v0), -d, atol=1e-11)
    assert np.array_equal(twist_grid(a, b, psi0, v0, absolute=True), np.abs(d))


def test_outside_phase_space():
    a, b = RACKET
    vmax = (a + b) / (1 - b)  # c = a at psi = 0
    assert np.isnan(twist_grid(a, b, 0.0, 1.01 * vmax))
    with pytest.raises(ParameterError):
        twist_ode(a, b, 0.0, 1.01 * vmax)
    with pytest.raises(ParameterError):
        twist_grid(-1.0, b, 0.0, 0.1)
    with pytest.raises(ParameterError):
        twist_grid(a, 1.5, 0.0, 0.1)


def test_large_grid_in_one_call():
    a, b = RACKET
    P, V = np.meshgrid(np.linspace(-np.pi, np.pi, 300), np.linspace(-2, 2, 300))
    d = twist_grid(a, b, P, V, absolute=True)
    assert d.shape == (300, 300)
    assert np.all(np.isfinite(d))
    assert d.max() > 3.0  # rotations twist by more than pi


def test_phase_curves_are_level_sets():
    a, b = 12.0, 0.05  # Fig. 2
    for c in (-0.04, -0.01, 0.02, 0.3):
        psi, v = phase_curve(a, b, c, 200)
        assert np.allclose(initial_c(a, b, psi, v), c, atol=1e-12)
    psi = np.linspace(-3, 3, 50)
    assert np.allclose(initial_c(a, b, psi, separatrix_v(a, b, psi)), 0.0, atol=1e-14)
    psi, v = phase_curve(a, b, -0.02, 101)
    assert abs(psi[0] - psi[-1]) < 1e-15 and abs(v[0] - v[-1]) < 1e-15  # closed loop
    with pytest.raises(ParameterError):
        phase_curve(a, b, -0.1)


def test_flight_time_is_half_of_F():
    # Eq. (2) with x = cos^2 psi: int_0^psi g = F(cos^2 psi) / 2, checked by quadrature.
    from scipy.integrate import quad

    a, b, c = 12.54, 0.06, 0.01
    for psi in (0.3, 1.2, -0.8):
        g = quad(lambda s: (1 - b * np.cos(s) ** 2)
                 / np.sqrt((a + b * np.cos(s) ** 2) * (c + b * np.cos(s) ** 2)), 0, psi,
                 epsabs=1e-14, epsrel=1e-13)[0]
        assert abs(float(flight_time(a, b, c, psi)) - g) < 1e-12

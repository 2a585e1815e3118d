"""The three effects against independent methods: the psi-quadrature reference values, the time
integration of Euler's equations, and a bisection on the psi integral of Eq. (7)."""

from __future__ import annotations

import json
from pathlib import Path

import mpmath
import numpy as np
import pytest
from helpers import agree

from riemann_tre import DomainError, NoSolutionError, Parameters
from riemann_tre.effects.dzhanibekov import flip_precession, h0, log_constant
from riemann_tre.effects.monster import monster_flip
from riemann_tre.effects.tre import M, twist_defect
from riemann_tre.mechanics.euler import integrate_body

REF = json.loads((Path(__file__).parent / "reference" / "reference_values.json").read_text())


@pytest.mark.parametrize("case", REF["cases"]["eps_S"], ids=lambda c: f"{c['a']}-{c['c']}")
def test_twist_defect_matches_reference(case):
    s = twist_defect(Parameters(case["a"], case["b"], case["c"]), dps=50)
    assert agree(s.epsilon.value, case["eps_S"], 48)
    assert s.epsilon.rigorous


@pytest.mark.parametrize("dps", [15, 60, 300])
def test_twist_precision_ladder_follows_a_tiny_answer(dps):
    """ab = 1e4: eps_S ~ 1e-130; the digits are relative, at every precision."""
    p = Parameters("20000", "0.5", "0")
    top = twist_defect(p, dps=320).epsilon.value
    got = twist_defect(p, dps=dps).epsilon
    assert agree(got.value, top, dps)
    with mpmath.workdps(20):
        assert mpmath.mpf(10) ** -140 < top < mpmath.mpf(10) ** -120


def test_twist_against_time_integration_of_euler_equations():
    """Start at psi0 = -pi/2 + eps_S and integrate the rigid body in time (scipy DOP853): when
    phi has advanced by 2 pi, psi must be at pi/2 - eps_S."""
    a, b, c = "12.54", "0.06", "-1e-3"
    p = Parameters(a, b, c)
    eps = float(twist_defect(p, dps=20).epsilon.value)
    Iy = 1.0
    Iz, Ix = Iy / (1 + float(a)), Iy / (1 - float(b))
    psi0 = -np.pi / 2 + eps
    x0 = np.cos(psi0) ** 2
    cos_t = np.sqrt((float(c) + float(b) * x0) / (float(a) + float(b) * x0))
    sin_t = np.sqrt(1 - cos_t**2)
    J0 = [-sin_t * np.cos(psi0), sin_t * np.sin(psi0), cos_t]
    traj = integrate_body((Ix, Iy, Iz), J0, 40.0, rtol=1e-12, n_points=4001)
    phi = np.asarray(traj.phi, dtype=float)
    psi = np.asarray(traj.psi, dtype=float)
    k = int(np.searchsorted(phi - phi[0], 2 * np.pi))
    assert 0 < k < len(phi)
    # interpolate psi at the time where phi - phi0 = 2 pi
    f = (2 * np.pi - (phi[k - 1] - phi[0])) / (phi[k] - phi[k - 1])
    psi_f = psi[k - 1] + f * (psi[k] - psi[k - 1])
    assert abs(psi_f - psi[0] - (np.pi - 2 * eps)) < 2e-5


def test_no_twist_is_a_clear_error():
    with pytest.raises(NoSolutionError, match="no symmetric twist"):
        twist_defect(Parameters("1", "0.5", "0.4"))


@pytest.mark.parametrize("case", REF["cases"]["dzhanibekov"], ids=lambda c: c["c"])
def test_flip_precession_matches_reference(case):
    r = flip_precession(Parameters(case["a"], case["b"], case["c"]), dps=50)
    assert agree(r.value, case["value"], 49)


def test_flip_log_constant_is_the_limit():
    """L = lim_{c->0} [sqrt(ab) Delta phi + ln c]: from the separatrix (h0) and, independently,
    from Delta phi at c = 1e-40 (where the remainder O(c ln c) is below 1e-37)."""
    L = log_constant("2.92", "0.097", dps=30)
    p = Parameters("2.92", "0.097", "1e-40")
    d = flip_precession(p, dps=40)
    with mpmath.workdps(50):
        assert abs(p.sqrt_ab * d.value + mpmath.log(p.c) - L.value) < 1e-30
        # the paper's constant 2 ln 2 + ln 4b is a different number (the b -> 0 value of h0)
        assert abs(L.value - (mpmath.log(4 * p.b) + 2 * mpmath.log(2))) > 0.2
    assert h0("2.92", "0.097", dps=30).error < 1e-30


def test_flip_needs_rotation():
    with pytest.raises(DomainError, match="c > 0"):
        flip_precession(Parameters("2.92", "0.097", "-1e-3"))


def _eq8_bisection(a: str, b: str, c: str) -> mpmath.mpf:
    """Independent: bisection in eps on the psi quadrature of Eq. (7) (rotating case)."""
    with mpmath.workdps(25):
        A, B, C = mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(c)

        def tilde_dphi(eps: mpmath.mpf) -> mpmath.mpf:
            g = lambda s: (1 - B * mpmath.cos(s) ** 2) / mpmath.sqrt(  # noqa: E731
                (A + B * mpmath.cos(s) ** 2) * (C + B * mpmath.cos(s) ** 2))
            return 2 * mpmath.quad(g, [mpmath.pi / 2, mpmath.pi / 2 + eps])

        lo, hi = mpmath.mpf(0), mpmath.pi / 2
        for _ in range(45):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if tilde_dphi(mid) < 2 * mpmath.pi else (lo, mid)
        return (lo + hi) / 2


@pytest.mark.parametrize("a,b,c,region", [
    ("8.82", "0.078", "1e-3", "u > |beta|"),
    ("12.65", "0.0012", "1e-6", "u < |beta|"),
])
def test_monster_flip_against_eq8_bisection(a, b, c, region):
    sol = monster_flip(Parameters(a, b, c), dps=20)
    assert sol.region == region
    assert agree(sol.epsilon.value, _eq8_bisection(a, b, c), 11)


def test_monster_errors():
    with pytest.raises(DomainError, match="separatrix"):
        monster_flip(Parameters("8.82", "0.078", "0"))
    with pytest.raises(NoSolutionError, match="no Monster flip"):
        monster_flip(Parameters("1", "0.5", "0.4"))


def test_M_closed_form():
    """M(1/2) = 2 sqrt 2 ln(1 + sqrt 2) + 2 ln 2 (closed form), printed as 3.879."""
    r = M("0.5", dps=40)
    assert r.rigorous and r.error < mpmath.mpf(10) ** -40
    with mpmath.workdps(60):
        ref = 2 * mpmath.sqrt(2) * mpmath.asinh(1) + 2 * mpmath.log(2)
        assert abs(r.value - ref) <= r.error  # the returned error bounds the actual error


@pytest.mark.parametrize("a,b,c", [("12.65", "0.0012", "0.0015"), ("0.2", "0.01", "0.02")])
def test_solutions_when_beta_is_below_minus_one(a, b, c):
    """Regression: c >= b puts |beta| >= 1, so all of (0, 1) lies below |beta| (this crashed).
    The twist is checked by the independent psi quadrature of Eq. (2)."""
    from riemann_tre.effects.deltaphi import delta_phi_eq2

    p = Parameters(a, b, c)
    s = twist_defect(p, dps=20)
    assert s.region == "below |beta|"
    with mpmath.workdps(30):
        assert abs(delta_phi_eq2(p, s.epsilon.value, dps=20).value - 2 * mpmath.pi) < 1e-18
    from paper_checks.formulas import paper_bounds

    bd = paper_bounds(p, s.u.value, s.epsilon.value, dps=20)
    assert bd["theorem1_lower"].holds is False  # eps0 does not exist for |beta| > 1


def test_monster_when_beta_is_below_minus_one():
    sol = monster_flip(Parameters("12.65", "0.0012", "0.0015"), dps=20)
    assert sol.region == "u < |beta|"
    assert agree(sol.epsilon.value, _eq8_bisection("12.65", "0.0012", "0.0015"), 11)

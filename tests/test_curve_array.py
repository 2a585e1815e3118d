"""The numpy branch of the curve (curve.principal_y_array) is the mpmath one (principal_y):
one sheet convention for the pictures and the integrals."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest

from riemann_tre import Parameters
from riemann_tre.geometry.curve import cuts, principal_y, principal_y_array, quartic

CASES = [("12.54", "0.06", "-1e-3"), ("12.54", "0.06", "0.01"), ("2.92", "0.0972", "0"),
         ("1.11", "0.31", "-0.2"), ("20", "0.5", "-1e-12")]


def _points(p: Parameters, rng: np.random.Generator, n: int) -> np.ndarray:
    alpha = float(p.alpha)
    re = np.concatenate([rng.uniform(1.5 * alpha, 2.0, n), rng.uniform(-0.3, 1.2, n)])
    im = rng.uniform(1e-3, 3.0, 2 * n) * rng.choice([-1, 1], 2 * n)
    return re + 1j * im


@pytest.mark.parametrize("abc", CASES)
def test_numpy_branch_is_the_mpmath_branch(abc):
    p = Parameters(*abc)
    x = _points(p, np.random.default_rng(7), 40)
    got = principal_y_array(p, x)
    with mpmath.workdps(30):  # a reference at 30 digits (the test is outside the library)
        want = np.array([complex(principal_y(p, mpmath.mpc(z))) for z in x])
        P = np.array([complex(quartic(p, mpmath.mpc(z))) for z in x])
    assert np.allclose(got, want, rtol=1e-12, atol=0)
    assert np.allclose(got**2, P, rtol=1e-11)  # y^2 = P(x), Eq. 4


@pytest.mark.parametrize("abc", CASES)
def test_both_sides_of_every_cut(abc):
    # just above and below each cut the two versions take the same (opposite) limits
    p = Parameters(*abc)
    alpha, beta = float(p.alpha), float(p.beta)
    for e0, e1 in cuts(p):
        lo, hi = sorted((float(e0), float(e1)))
        if lo == hi:
            continue
        lo, hi = max(lo, 2 * alpha - 1), min(hi, 3.0)
        xs = np.linspace(lo, hi, 9)[1:-1]
        for side in (1e-9, -1e-9):
            z = xs + 1j * side
            got = principal_y_array(p, z)
            with mpmath.workdps(30):
                want = np.array([complex(principal_y(p, mpmath.mpc(v))) for v in z])
            assert np.allclose(got, want, rtol=1e-6, atol=1e-12)
        up, down = principal_y_array(p, xs + 1e-12j), principal_y_array(p, xs - 1e-12j)
        assert np.allclose(up, -down, rtol=1e-5, atol=1e-9)  # y changes sign across a cut
    # on the real interval (max(0, beta), 1) the upper sheet has Y > 0
    x = np.linspace(max(0.0, beta), 1.0, 12)[1:-1]
    y = principal_y_array(p, x)
    assert np.all(y.real > 0) and np.all(y.imag == 0)


def test_complex_beta():
    # during a loop of c the parameter beta is complex; both versions take it alike
    p = Parameters("12.54", "0.06", "-1e-3")
    beta = 0.02 * np.exp(0.7j)
    x = _points(p, np.random.default_rng(11), 20)
    got = principal_y_array(p, x, beta=beta)
    with mpmath.workdps(30):
        want = np.array([complex(principal_y(p, mpmath.mpc(z), beta=mpmath.mpc(beta)))
                         for z in x])
    assert np.allclose(got, want, rtol=1e-12)

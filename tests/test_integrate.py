"""Path integration of forms against the Carlson closed form and against closed-form integrals."""

from __future__ import annotations

import mpmath
import pytest
from helpers import agree

from riemann_tre import Parameters, PrecisionError
from riemann_tre.geometry.paths import Circle, Segment
from riemann_tre.integrals.carlson import F, gap_half_period
from riemann_tre.integrals.quadrature import Form, dx_over_x, integrate, omega


@pytest.mark.parametrize("dps", [15, 30, 60])
@pytest.mark.parametrize("c,u", [("-0.001", "0.3"), ("0.001", "0.3"), ("0.01", "0.0001")])
def test_path_integral_equals_carlson_closed_form(dps, c, u):
    """Two independent methods (tanh-sinh on the surface; Carlson R_F, R_J in Arb) agree to
    the requested digits: precision ladder 15/30/60."""
    p = Parameters("12.54", "0.06", c)
    quad = integrate(p, omega(p), Segment(u, 1), dps=dps)
    closed = F(p, u, dps=dps)
    assert agree(quad.value, closed.value, dps)
    tol = mpmath.mpf(10) ** (-dps) * abs(closed.value)
    assert quad.error < tol and closed.error < tol


def test_dx_over_x_gives_log():
    """Closed form: int_u^1 dx/x = -ln u, on a path that is not the straight segment."""
    p = Parameters("12.54", "0.06", "0.001")
    path = Segment("0.2", ("0.2", "0.3")) + Segment(("0.2", "0.3"), 1)
    r = integrate(p, dx_over_x(), path, dps=40)
    with mpmath.workdps(50):
        assert abs(r.value + mpmath.log(mpmath.mpf("0.2"))) < mpmath.mpf(10) ** -40


def test_rational_form_residue():
    """Residue theorem for a rational form: the circle integral of dx/(x^2 + 1/4) around i/2."""
    p = Parameters("12.54", "0.06", "0.001")
    form = Form(lambda x: 1 / (x * x + mpmath.mpf(1) / 4), False, (0.5j, -0.5j), "test")
    r = integrate(p, form, Circle(("0", "0.5"), "0.25"), dps=30)
    with mpmath.workdps(40):
        assert abs(r.value - 2j * mpmath.pi / 1j) < mpmath.mpf(10) ** -30


def test_period_over_a_circle_is_2i_times_the_gap_integral():
    """The cycle delta collapsed on the cut: its period is 2i S (S by Carlson, Eq. S-carlson)."""
    for c in ("0.001", "-0.001"):
        p = Parameters("12.54", "0.06", c)
        circ = integrate(p, omega(p), Circle(0, "0.5"), dps=40)
        S = gap_half_period(p, dps=40)
        with mpmath.workdps(60):
            assert agree(circ.value, 2j * S.value, 40)


def test_precision_error_is_raised_not_returned():
    # An integrand with a near-singularity that tanh-sinh cannot resolve at the default level.
    p = Parameters("12.54", "0.06", "0.001")
    form = Form(lambda x: 1 / (x - mpmath.mpf("0.5") - mpmath.mpf(10) ** -12 * 1j), False,
                (), "near-pole")
    with pytest.raises(PrecisionError, match="exceeds the tolerance"):
        integrate(p, form, Segment("0.1", "0.9"), dps=30)

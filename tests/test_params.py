"""Parameters: validation, branch points, regimes, exactness of decimal inputs."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest

from riemann_tre import ParameterError, Parameters


def test_regimes_and_branch_points_order():
    osc, rot, sep = (Parameters("12.54", "0.06", c) for c in ("-0.001", "0.001", 0))
    assert (osc.regime, rot.regime, sep.regime) == ("oscillating", "rotating", "separatrix")
    with mpmath.workdps(30):
        for p in (osc, rot, sep):
            bp = p.branch_points()
            assert bp[0] < bp[1] <= bp[2] < bp[3] == 1
        # alpha = -a/b and beta = -c/b exactly (closed form, Eq. 4)
        assert osc.alpha == mpmath.mpf("-12.54") / mpmath.mpf("0.06")
        assert osc.beta == mpmath.mpf("0.001") / mpmath.mpf("0.06")


def test_decimal_inputs_are_exact_at_every_precision():
    p = Parameters("12.54", "0.06", "-1e-3")
    with mpmath.workdps(200):
        assert abs(p.a - mpmath.mpf(1254) / 100) < mpmath.mpf(10) ** -198
    q = Parameters(Fraction(1254, 100), Fraction(6, 100), Fraction(-1, 1000))
    with mpmath.workdps(200):
        assert abs(q.beta - p.beta) < mpmath.mpf(10) ** -195


@pytest.mark.parametrize(
    "a,b,c,fragment",
    [
        (0, "0.5", 0, "a must be > 0"),
        (-1, "0.5", 0, "a must be > 0"),
        (1, 0, 0, "0 < b < 1"),
        (1, 1, 0, "0 < b < 1"),
        (1, "0.5", "-0.5", "-b < c < a"),
        (1, "0.5", 1, "-b < c < a"),
        ("x", "0.5", 0, "a must be a real number"),
        (1, "0.5", "nan", "finite"),
        (1, "0.5", True, "real number"),
    ],
)
def test_bad_parameters_are_named(a, b, c, fragment):
    with pytest.raises(ParameterError, match=fragment.replace("(", r"\(")):
        Parameters(a, b, c)

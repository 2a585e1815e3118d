"""Paths and continuation of y with sheet tracking (convention of riemann_tre.geometry.curve)."""

from __future__ import annotations

import mpmath
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from riemann_tre import BranchPointError, DomainError, Parameters
from riemann_tre.geometry.curve import LOWER, UPPER, lift, principal_y, quartic
from riemann_tre.geometry.paths import Arc, Circle, Path, Segment
from riemann_tre.geometry.sheets import continue_stepwise, end_sheet, sheet_pieces


def test_upper_sheet_is_positive_on_the_integration_interval():
    for c in ("-0.001", "0.001"):
        p = Parameters("12.54", "0.06", c)
        for x in ("0.02", "0.5", "0.999"):
            y = principal_y(p, mpmath.mpf(x))
            assert mpmath.im(y) == 0 and y > 0
            assert abs(y**2 - quartic(p, mpmath.mpf(x))) < 1e-14
            assert lift(p, mpmath.mpf(x), LOWER) == -y


def test_y_squared_is_P_off_the_real_axis():
    p = Parameters("2.92", "0.0972", "0.01")
    for x in (mpmath.mpc(0.3, 0.2), mpmath.mpc(-5, -1), mpmath.mpc(-0.05, 0.001)):
        assert abs(principal_y(p, x) ** 2 - quartic(p, x)) < 1e-13 * abs(quartic(p, x))


def test_composition_checks_continuity():
    with pytest.raises(DomainError, match="do not join"):
        Segment(0, 1) + Segment(2, 3)
    path = Segment("0.5", "0.5j") + Segment("0.5j", -1)
    assert isinstance(path, Path) and len(path) == 2
    rev = path.reverse()
    assert rev.start_point == -1 and rev.end_point == mpmath.mpf("0.5")


def test_path_through_a_branch_point_is_refused_but_may_end_there():
    p = Parameters("12.54", "0.06", "0.001")
    with pytest.raises(BranchPointError, match="passes within"):
        sheet_pieces(p, Segment("-0.5", "0.5"))  # through 0 and beta
    parts = sheet_pieces(p, Segment("0.5", 1))
    assert parts[-1].singular_end == "one"


def test_separatrix_pole_may_not_be_touched():
    p = Parameters("12.54", "0.06", 0)
    with pytest.raises(BranchPointError):
        sheet_pieces(p, Segment(0, "0.5"))


@pytest.mark.parametrize("c,radius,expected", [
    ("0.001", "0.5", UPPER),   # delta: around beta and 0 -> same sheet
    ("0.001", "0.005", LOWER),  # once around 0 only -> other sheet
    ("-0.001", "0.5", UPPER),
    ("-0.001", "0.01", LOWER),  # around 0 only (beta = 0.0167 outside)
])
def test_circles_change_sheet_as_the_branch_points_inside_say(c, radius, expected):
    p = Parameters("12.54", "0.06", c)
    circle = Circle(0, radius, start="0.25")  # start off the cuts
    assert end_sheet(p, circle) == expected
    _, stepwise = continue_stepwise(p, circle, steps=400)
    assert stepwise == expected


def test_paths_may_not_start_inside_a_cut():
    p = Parameters("12.54", "0.06", "-0.001")  # cut [0, beta] = [0, 0.0167]
    with pytest.raises(DomainError, match="inside a cut"):
        sheet_pieces(p, Circle(0, "0.01"))


def test_two_turns_around_one_branch_point_return():
    p = Parameters("12.54", "0.06", "0.001")
    assert end_sheet(p, Circle(0, "0.005", turns=2)) == UPPER


@settings(max_examples=25, deadline=None)
@given(
    a=st.floats(0.5, 50), b=st.floats(0.01, 0.9), cfrac=st.floats(-0.9, 0.9),
    r_in=st.floats(0.1, 0.9), start=st.floats(0.01, 0.49),
)
def test_continuation_agrees_with_stepwise_root_chasing(a, b, cfrac, r_in, start):
    """Property: around two branch points a loop returns to its sheet, around one it changes
    sheet; the cut-counting continuation agrees with naive small-step root chasing."""
    c = cfrac * b if cfrac < 0 else cfrac * min(a, b)
    p = Parameters(a, b, c)
    beta = abs(float(p.beta))
    # the circles below enclose {0} or {0, beta} only when beta is the branch point nearest 0
    # after it (|alpha| = a/b may be smaller: a = 1/2, b = 3/4, c = -0.66 has |alpha| = 0.67 <
    # beta = 0.875, and the "inner" circle of radius 0.77 encloses alpha too)
    assume(1e-3 <= beta < min(1, abs(float(p.alpha))))
    # Circle centred on 0 enclosing {0} only, or {0, beta}
    outer = beta + (min(1, abs(float(p.alpha))) - beta) * r_in
    for radius, inside in ((beta * r_in, 1), (outer, 2)):
        if radius >= 1 or radius <= 0:
            continue
        circle = Arc(0, radius, start, start + 1)
        expected = UPPER if inside == 2 else LOWER
        assert end_sheet(p, circle) == expected
        assert continue_stepwise(p, circle, steps=2000)[1] == expected


def test_sympy_curve_is_the_numeric_quartic():
    """The exact representation (sympy) and the numeric one (mpmath) are the same polynomial."""
    from riemann_tre.geometry.curve import sympy_curve

    cur = sympy_curve()
    p = Parameters("12.54", "0.06", "-0.001")
    import sympy as sp

    vals = {cur["a"]: sp.Rational("12.54"), cur["b"]: sp.Rational("0.06"),
            cur["c"]: sp.Rational("-0.001"), cur["x"]: sp.Rational(3, 10)}
    exact = sp.N(cur["P"].subs(vals), 40)
    with mpmath.workdps(40):
        assert abs(mpmath.mpf(str(exact)) - quartic(p, mpmath.mpf("0.3"))) < 1e-35

"""Rigid bodies: moments -> (a, b, c), cuboids (Sup. Sec. I), Table 1, axis mapping."""

from __future__ import annotations

import itertools
from fractions import Fraction

import mpmath
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from paper_checks.printed import (
    SKATEBOARD_MOMENTS,
    TABLE1,
    TABLE1_BODIES,
    skateboard_from_moments,
)
from riemann_tre import ParameterError, Parameters
from riemann_tre.mechanics import body as bodymod
from riemann_tre.mechanics.body import (
    Body,
    BodyCatalogue,
    ab_from_rounded_moments,
    body,
    body_names,
    c_from_energy,
    c_from_momentum,
    c_from_omega,
    exact,
)

pos_rational = st.fractions(min_value=Fraction(1, 100), max_value=100, max_denominator=1000)


def test_all_is_pinned():
    assert sorted(bodymod.__all__) == sorted(
        ["BODIES_GROUP", "Body", "BodyCatalogue", "ab_from_rounded_moments", "body",
         "body_names", "c_from_energy", "c_from_momentum", "c_from_omega", "exact"]
    )


def test_the_library_holds_no_printed_table():
    # Table 1 and the skateboard moments are paper knowledge (paper_checks.printed).
    import inspect

    src = inspect.getsource(bodymod)
    for printed in ("12.54", "0.0972", "2.97", "TABLE1", "SKATEBOARD", "TableRow"):
        assert printed not in src


def test_exact_conversions():
    assert exact("0.113") == Fraction(113, 1000)
    assert exact("1e-3") == Fraction(1, 1000)
    assert exact(0.5) == Fraction(1, 2)
    assert exact(mpmath.mpf(3) / 4) == Fraction(3, 4)
    for bad in (True, "x", float("nan"), float("inf"), 1j, None):
        with pytest.raises(ParameterError):
            exact(bad)


def test_moments_in_any_order_and_axis_mapping():
    # Known answer: the sorted moments and the permutation that sorts them.
    for perm in itertools.permutations(range(3)):
        vals = [(3, 2, 1)[k] for k in perm]  # vals[i] = moment given at input index i
        bd = Body.from_moments(*vals)
        assert bd.moments == (3, 2, 1)
        for label, i in zip("xyz", bd.axes, strict=True):
            assert vals[i] == {"x": 3, "y": 2, "z": 1}[label]
            assert bd.axis_labels[i] == label
        assert bd.input_moments == tuple(Fraction(v) for v in vals)
        assert bd.a == 1 and bd.b == Fraction(1, 3)  # a = 2/1 - 1, b = 1 - 2/3


def test_skateboard_moments_give_a_different_a_than_table1():
    # Exact arithmetic on the printed moments of Sup. Sec. I: a = 0.113/0.012 - 1 = 101/12,
    # b = 1 - 0.113/0.123 = 10/123. Table 1 prints a = 8.82, b = 0.078 (documented mismatch).
    sk = skateboard_from_moments()
    assert sk.moments == tuple(exact(s) for s in SKATEBOARD_MOMENTS)
    assert sk.a == Fraction(101, 12) and sk.b == Fraction(10, 123)
    assert abs(float(sk.a) - 8.82) > 0.4
    assert abs(float(sk.b) - 0.078) > 0.003
    assert round(float(sk.ab), 2) == 0.68  # Table 1 prints 0.69
    assert sk.physical  # 0.123 <= 0.113 + 0.012
    # ... but Table 1 lies inside the exact ranges allowed by the rounding of the moments
    r = ab_from_rounded_moments(*SKATEBOARD_MOMENTS)
    assert r["a"][0] < exact("8.82") < r["a"][1]
    assert r["b"][0] < exact("0.078") < r["b"][1]
    assert r["ab"][0] < exact("0.69") < r["ab"][1]
    assert r["a"] == (Fraction(8), Fraction(1135, 115) - 1)


def test_rounded_moment_ranges_are_attained():
    # Identity: the ends of the a- and b-ranges are attained by moments in the intervals.
    r = ab_from_rounded_moments("3.0", "2.0", "1.0")
    assert r["a"] == (Fraction(195, 105) - 1, Fraction(205, 95) - 1)
    assert r["b"] == (1 - Fraction(205, 295), 1 - Fraction(195, 305))
    lo, hi = r["ab"]
    for x, y, z in itertools.product(*[(v - Fraction(1, 20), v, v + Fraction(1, 20))
                                      for v in (Fraction(3), Fraction(2), Fraction(1))]):
        assert lo <= (y / z - 1) * (1 - y / x) <= hi
    with pytest.raises(ParameterError, match="overlap"):
        ab_from_rounded_moments("0.12", "0.12", "0.01")


@pytest.mark.parametrize(
    "dims", [(1, 2, 3), ("0.05", "0.2", "0.8"), (Fraction(1, 3), Fraction(1, 2), 7)]
)
def test_cuboid_closed_forms_match_moment_route(dims):
    # Closed forms of Sup. Sec. I, checked against the moments (not used by the implementation).
    h, l, L = (exact(d) for d in dims)  # noqa: E741
    m = Fraction(2)
    bd = Body.from_cuboid(*dims, mass=2)
    assert bd.moments == (m * (L**2 + l**2) / 12, m * (L**2 + h**2) / 12, m * (h**2 + l**2) / 12)
    assert bd.a == (L**2 - l**2) / (h**2 + l**2)
    assert bd.b == (l**2 - h**2) / (L**2 + l**2)
    assert bd.axes == (0, 1, 2)  # x along h, y along l, z along L
    assert bd.physical


@settings(max_examples=60, deadline=None)
@given(pos_rational, pos_rational, pos_rational)
def test_cuboid_property(h, l, L):  # noqa: E741
    if len({h, l, L}) < 3:
        with pytest.raises(ParameterError, match="distinct"):
            Body.from_cuboid(h, l, L)
        return
    bd = Body.from_cuboid(h, l, L)
    s, m, g = sorted((h, l, L))
    assert bd.a == (g**2 - m**2) / (s**2 + m**2)
    assert bd.b == (m**2 - s**2) / (g**2 + m**2)
    assert bd.physical  # a real mass distribution satisfies the triangle inequality
    # the smallest edge carries the largest moment (x normal to the large face)
    assert (h, l, L)[bd.axes[0]] == s and (h, l, L)[bd.axes[2]] == g


@pytest.mark.parametrize(
    "args,fragment",
    [
        ((1, 1, 2), "pairwise distinct"),
        ((1, 2, 0), "> 0"),
        ((-1, 2, 3), "> 0"),
        (("a", 2, 3), "real number"),
    ],
)
def test_bad_moments(args, fragment):
    with pytest.raises(ParameterError, match=fragment):
        Body.from_moments(*args)


def test_bad_cuboids_and_ab():
    with pytest.raises(ParameterError, match="distinct"):
        Body.from_cuboid(1, 1, 2)
    with pytest.raises(ParameterError, match="edges must be > 0"):
        Body.from_cuboid(0, 1, 2)
    with pytest.raises(ParameterError, match="mass"):
        Body.from_cuboid(1, 2, 3, mass=0)
    with pytest.raises(ParameterError, match="a must be > 0"):
        Body.from_ab(0, "0.5")
    with pytest.raises(ParameterError, match="0 < b < 1"):
        Body.from_ab(1, 1)
    with pytest.raises(ParameterError, match="I_x > I_y > I_z"):
        Body(Fraction(1), Fraction(2), Fraction(3))


def test_physical_flag():
    assert Body.from_moments(3, 2, 1.5).physical
    assert Body.from_moments(3, 2, 1).physical  # equality: a flat body
    assert not Body.from_moments(5, 2, 1).physical


def test_table1_as_printed():
    rows = [(r.printed_name, r.a, r.b, r.printed_ab) for r in TABLE1.values()]
    assert rows == [
        ("Racket", "12.54", "0.06", "0.75"),
        ("Book", "1.11", "0.31", "0.34"),
        ("Mobile phone", "2.97", "0.198", "0.59"),
        ("Wing nut", "2.92", "0.0972", "0.28"),
        ("Skate board", "8.82", "0.078", "0.69"),
    ]
    for r in TABLE1.values():
        # the printed ab is the printed a times the printed b, rounded to two decimals
        assert abs(r.ab() - exact(r.printed_ab)) <= Fraction(5, 1000)
        bd = body(r.key)
        assert (bd.a, bd.b) == (exact(r.a), exact(r.b))
        assert bd.physical


def test_body_names_and_parameters_are_exact():
    p = body("racket").parameters("-1e-3")
    q = Parameters("12.54", "0.06", "-1e-3")
    assert (p.a_in, p.b_in, p.c_in) == ("12.54", "0.06", "-1e-3")
    with mpmath.workdps(60):
        assert p.beta == q.beta and p.alpha == q.alpha
    assert body("Mobile phone").name == "phone"
    with pytest.raises(ParameterError, match="racket, book, phone, wingnut, skateboard"):
        body("frisbee")


def test_named_bodies_come_from_the_installed_entry_point():
    # pyproject.toml: [project.entry-points."riemann_tre.bodies"] table1 = ...TABLE1_BODIES
    from importlib.metadata import entry_points

    (ep,) = [e for e in entry_points(group=bodymod.BODIES_GROUP) if e.name == "table1"]
    assert ep.load() is TABLE1_BODIES
    assert body_names() == ["racket", "book", "phone", "wingnut", "skateboard"]
    assert body(" Tennis-Racket ").name == "racket"  # alias, case and separators ignored


class _EP:
    def __init__(self, name, obj):
        self.name, self.value, self._obj = name, f"fake:{name}", obj

    def load(self):
        return self._obj


def test_body_catalogues_are_merged_and_checked(monkeypatch):
    import importlib.metadata as md

    spoon = BodyCatalogue({"spoon": lambda: Body.from_moments(3, 2, 1, name="spoon")},
                          {"teaspoon": "spoon"})
    monkeypatch.setattr(md, "entry_points", lambda group: [_EP("a", spoon)])
    assert body_names() == ["spoon"]
    assert body("TeaSpoon").moments == (3, 2, 1)
    with pytest.raises(ParameterError, match="unknown body 'racket'; allowed: spoon"):
        body("racket")
    monkeypatch.setattr(md, "entry_points", lambda group: [])
    with pytest.raises(ParameterError, match="no body catalogue installed"):
        body("racket")
    monkeypatch.setattr(md, "entry_points", lambda group: [_EP("bad", {"spoon": 1})])
    with pytest.raises(TypeError, match="not a riemann_tre.mechanics.body.BodyCatalogue"):
        body("spoon")


def test_c_from_energy_known_values():
    bd = Body.from_moments(3, 2, 1)
    J = 5
    assert c_from_energy(bd, Fraction(J**2, 2 * 2), J) == 0  # H = J^2/(2 I_y): separatrix
    assert c_from_energy(bd, Fraction(J**2, 2 * 3), J) == -bd.b  # rotation about x
    assert c_from_energy(bd, Fraction(J**2, 2 * 1), J) == bd.a  # rotation about z
    with pytest.raises(ParameterError, match="outside the physical range"):
        c_from_energy(bd, 100, J)
    with pytest.raises(ParameterError, match="non-zero"):
        c_from_energy(bd, 1, 0)


def test_c_from_momentum_uses_the_axis_mapping():
    bd = Body.from_moments(1, 3, 2)  # input order: z, x, y
    assert c_from_momentum(bd, (0, 1, 0)) == -bd.b  # along x
    assert c_from_momentum(bd, (0, 0, 7)) == 0  # along y
    assert c_from_momentum(bd, (1, 0, 0)) == bd.a  # along z
    # agrees with c_from_energy for |J| = 13 and H = sum J_k^2/(2 I_k)
    Jv = (3, 4, 12)
    H = sum(Fraction(j * j, 2) / i for j, i in zip(Jv, (1, 3, 2), strict=True))
    assert c_from_momentum(bd, Jv) == c_from_energy(bd, H, 13)
    # Omega route: J_k = I_k Omega_k
    W = (Fraction(3), Fraction(4, 3), Fraction(6))
    assert c_from_omega(bd, W) == c_from_momentum(bd, Jv)
    with pytest.raises(ParameterError, match="non-zero"):
        c_from_momentum(bd, (0, 0, 0))
    with pytest.raises(ParameterError, match="3 components"):
        c_from_momentum(bd, (1, 2))


@settings(max_examples=60, deadline=None)
@given(st.permutations([0, 1, 2]), pos_rational, pos_rational, pos_rational,
       st.tuples(*[st.integers(-20, 20)] * 3))
def test_c_is_invariant_under_relabelling(perm, i1, i2, i3, J):
    if len({i1, i2, i3}) < 3 or J == (0, 0, 0):
        return
    I = (i1, i2, i3)
    b1 = Body.from_moments(*I)
    b2 = Body.from_moments(*[I[k] for k in perm])
    c1 = c_from_momentum(b1, J)
    c2 = c_from_momentum(b2, [J[k] for k in perm])
    assert c1 == c2
    assert -b1.b <= c1 <= b1.a


# --- how a body shows its exact numbers (issue 21) -----------------------------------------------
# The one text of a rational is riemann_tre.core.display.exact_text (the sweeps store it, the
# bodies pass a, b, c on with it); the tables and str() show short_text. Their known answers
# come from the standard library: Fraction(text) parses the text back, CPython's repr(float) is
# the shortest decimal that round-trips (David Gay's algorithm) and decimal.Decimal rounds
# exactly (ROUND_HALF_EVEN), independently of the code under test.
import math  # noqa: E402
from decimal import ROUND_HALF_EVEN, Context, Decimal  # noqa: E402

from riemann_tre.core.display import exact_text, number, short_text  # noqa: E402
from riemann_tre.sweep.exact import exact_text as sweep_exact_text  # noqa: E402


def _significant(text: str) -> str:
    return text.lstrip("-").partition("e")[0].replace(".", "").strip("0") or "0"


def _decimal_rounded(q: Fraction, places: int) -> Decimal:
    """q rounded to ``places`` significant digits by the decimal module (exact operands)."""
    ctx = Context(prec=places, rounding=ROUND_HALF_EVEN)
    return ctx.divide(Decimal(q.numerator), Decimal(q.denominator))


@settings(max_examples=200, deadline=None)
@given(st.integers(-10**30, 10**30), st.integers(0, 60), st.integers(0, 60),
       st.sampled_from([1, 1, 3, 7, 9]))
def test_exact_text_is_exact(n, twos, fives, other):
    q = Fraction(n, 2**twos * 5**fives * other)
    text = exact_text(q)
    assert Fraction(text) == q
    assert ("/" in text) == (q.denominator % 3 == 0 or q.denominator % 7 == 0)
    assert sweep_exact_text(q) == text  # the sweeps store the same text (one function)
    if "/" not in text and "e" not in text:
        assert Fraction(Decimal(text)) == q  # Decimal reads a string exactly
        assert not ("." in text and text.endswith("0"))  # no trailing zeros


def test_exact_text_notation():
    assert [exact_text(Fraction(t)) for t in ("0.06", "-1e-9", "12.5", "1e-7", "1e21", "125e19",
                                              "-209", "0", "1/60")] == [
        "0.06", "-1e-9", "12.5", "0.0000001", "1e21", "1.25e21", "-209", "0",
        "1/60"]


@settings(max_examples=300, deadline=None)
@given(st.floats(allow_nan=False, allow_infinity=False).filter(lambda x: x != 0))
def test_short_text_of_a_double_round_trips_in_the_fewest_digits(x):
    q = Fraction(x)
    text = short_text(q)
    assert float(text) == x  # round-trips
    # correctly rounded: within half a unit of its last digit of the exact value
    sig = _significant(text)
    assert Decimal(text) == _decimal_rounded(q, len(sig))
    # as short as CPython's shortest round-trip repr (one more digit only at a power of two,
    # where the double's rounding interval is lopsided and repr may round the other way)
    power_of_two = abs(math.frexp(x)[0]) == 0.5
    assert len(sig) <= len(_significant(repr(x))) + power_of_two


def test_a_body_built_from_floats_shows_short_decimals():
    """Issue 21: ``Body`` from floats showed ``c`` as a 70-digit fraction. The table shows the
    shortest correctly rounded decimal that round-trips; the object keeps the exact rational."""
    from riemann_tre import Body as FrontBody

    racket = FrontBody.from_ab(12.54, 0.06).with_state(momentum=(-0.1231, -0.9924, 0.0085))
    c = racket.c
    assert isinstance(c, Fraction) and len(str(c.denominator)) > 40  # exact inside
    html = racket._repr_html_()
    assert "<code>12.54</code>" in html and "<code>0.06</code>" in html  # a, b: the doubles typed
    shown = number(c)
    assert float(shown) == float(c)
    assert Decimal(shown) == _decimal_rounded(c, len(_significant(shown)))  # c, correctly rounded
    assert len(_significant(shown)) <= 17 and f"<code>{shown}</code>" in html
    assert all(len(t) < 30 for t in __import__("re").findall(r"[0-9/.e-]{20,}", html))
    assert str(racket.rigid) == ("Body(I_x=1.0638297872340426, I_y=1, I_z=0.07385524372230429; "
                                 "a=12.54, b=0.06)")
    # exact inputs stay exact in the text: short decimals and short fractions as they are
    exact_racket = FrontBody.from_ab("12.54", "0.06")
    assert str(exact_racket.rigid) == "Body(I_x=50/47, I_y=1, I_z=50/677; a=12.54, b=0.06)"
    assert number(Fraction(-97, 315)) == "-97/315"


def test_short_text_outside_the_doubles_and_for_non_doubles():
    third = Fraction(10**400, 3)  # no double: rounded to 15 digits
    assert short_text(third) == "3.33333333333333e399"
    assert short_text(1 / third) == "3e-400"
    # a rational that is not a double: correctly rounded, the fewest digits that round-trip
    q = Fraction(1, 3) + Fraction(1, 10**30)
    text = short_text(q)
    assert float(text) == float(q) and Decimal(text) == _decimal_rounded(q, len(_significant(text)))

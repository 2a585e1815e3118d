"""Periods, residues, intersection numbers and monodromy (the geometric core)."""

from __future__ import annotations

import mpmath
import pytest
from helpers import agree

from riemann_tre import DomainError, Parameters
from riemann_tre.geometry.curve import LOWER, UPPER
from riemann_tre.geometry.cycles import (
    delta,
    delta_tilde,
    homology_basis,
    intersection_number,
    sigma,
)
from riemann_tre.integrals.carlson import F
from riemann_tre.integrals.monodromy import c_loop, c_loop_arb, u_loop, u_loop_arb
from riemann_tre.integrals.periods import (
    chain_period,
    circle_period_trapezoid,
    delta_period,
    delta_period_by_path,
    delta_period_limit,
    delta_period_uniform,
    k_coefficient,
    sigma_path_in_reach,
    sigma_period,
    sigma_period_by_path,
    sigma_period_duplication,
)
from riemann_tre.integrals.residues import (
    residue_at_infinity,
    residue_at_infinity_exact,
    residue_at_pole,
    residue_sum,
)
from riemann_tre.symbolic.series import k_series

RACKET = ("12.54", "0.06")


@pytest.mark.parametrize("dps", [15, 30, 60])
@pytest.mark.parametrize("c", ["0.001", "-0.001", "1e-9"])
def test_three_routes_to_the_delta_period_agree(dps, c):
    """tanh-sinh on the circle, periodic trapezoid, Carlson 2iS: three independent methods."""
    p = Parameters(*RACKET, c)
    closed = delta_period(p, dps=dps).value
    trap = circle_period_trapezoid(p, "0.2", dps=dps).value
    path = delta_period_by_path(p, "0.2", dps=dps).value
    assert agree(trap, closed, dps) and agree(path, closed, dps)


@pytest.mark.parametrize("c", ["0.001", "-0.001"])
def test_sigma_period_two_ways(c):
    p = Parameters(*RACKET, c)
    assert agree(sigma_period_by_path(p, dps=40).value, sigma_period(p, dps=40).value, 40)


@pytest.mark.parametrize("c", ["-1e-8", "1e-8", "-1e-12"])
def test_sigma_period_by_path_for_small_c(c):
    """The path route below |beta| = 1e-3, against the AGM closed form. (The segment from 1
    back to beta ended at 1 + (beta - 1), beta rounded at the absolute precision of 1, which the
    snapping check refused; for c > 0 the start x = 0 was taken for beta, |beta| away.)"""
    p = Parameters(*RACKET, c)
    assert sigma_path_in_reach(p)
    path, closed = sigma_period_by_path(p, dps=15), sigma_period(p, dps=15)
    assert abs(path.value - closed.value) <= path.error + closed.error


def test_segment_end_points_are_the_given_points():
    from riemann_tre.geometry.paths import Segment

    with mpmath.workdps(25):
        beta = mpmath.mpf(1) / 6 * mpmath.mpf("1e-18")
        assert Segment(1, beta).end_point == beta  # not 1 + (beta - 1)
        assert Segment(beta, 1).start_point == beta


def _pari_sigma(a: str, b: str, c: str, digits: int) -> mpmath.mpf:
    """2 F(max(0, beta)) by PARI/GP's intnum on a grid graded away from the lower end
    (tests/reference/tre_pari.gp; no Carlson function, nothing of riemann_tre)."""
    from fractions import Fraction
    from pathlib import Path

    cypari2 = pytest.importorskip("cypari2", reason="cypari2 (PARI/GP) is not installed")
    gp = cypari2.Pari()
    gp(f"default(realprecision, {digits + 20})")
    gp(f'read("{(Path(__file__).parent / "reference" / "tre_pari.gp").as_posix()}")')
    def rat(x: str) -> str:
        f = Fraction(x)
        return f"({f.numerator}/{f.denominator})"

    B, al, be = rat(b), f"(-{rat(a)}/{rat(b)})", f"(-{rat(c)}/{rat(b)})"
    got = gp(f"2 * tre_F({B}, {al}, {be}, max(0, {be}), 1, abs({be}))")
    return mpmath.mpf(str(got).replace(" E", "E"))


@pytest.mark.parametrize("c", ["-1e-30", "1e-30", "-1e-100", "1e-100"])
def test_sigma_period_at_tiny_c_two_algorithms_and_pari(c):
    """For |beta| far below the path route's reach, the AGM (sigma_period) and Carlson's
    duplication (sigma_period_duplication) against PARI's intnum, 40 digits, errors covering."""
    p = Parameters(*RACKET, c)
    assert not sigma_path_in_reach(p)
    dup, agm = sigma_period_duplication(p, dps=40), sigma_period(p, dps=40)
    with mpmath.workdps(70):
        ref = _pari_sigma(*RACKET, c, 50)
        assert abs(dup.value - ref) <= dup.error + mpmath.mpf(10) ** -60 * ref
        assert abs(agm.value - ref) <= agm.error + mpmath.mpf(10) ** -60 * ref
    assert dup.rigorous and dup.error <= mpmath.mpf(10) ** -40 * abs(dup.value)


def test_sigma_period_duplication_near_minus_b_and_on_the_separatrix():
    # c = -b + 1e-20: 1 - beta cancels; the climb gives the digits (against the AGM route)
    p = Parameters(*RACKET, "-0.05999999999999999999")
    dup, agm = sigma_period_duplication(p, dps=30), sigma_period(p, dps=30)
    with mpmath.workdps(60):
        assert abs(dup.value - agm.value) <= dup.error + agm.error
    with pytest.raises(DomainError, match="separatrix"):
        sigma_period_duplication(Parameters(*RACKET, "0"), dps=15)


def test_delta_tilde_integral_vanishes_and_one_turn_does_not():
    p = Parameters(*RACKET, "0.01")
    two = chain_period(p, delta_tilde(p, "0.05"), dps=30).value
    with pytest.raises(DomainError, match="other sheet"):  # one turn is not a closed cycle
        circle_period_trapezoid(p, "0.05", turns=1, dps=30)
    assert abs(two) < 1e-30


def test_period_tends_to_residue_value_linearly_in_c():
    diffs = []
    for c in ("1e-6", "1e-8", "1e-10"):
        p = Parameters(*RACKET, c)
        with mpmath.workdps(40):
            diffs.append(abs(delta_period(p, dps=30).value - 2j * mpmath.pi / p.sqrt_ab) / p.c)
    with mpmath.workdps(30):
        assert abs(diffs[-1] / diffs[-2] - 1) < 1e-3  # O(c) with a fixed constant


def test_k_against_symbolic_series():
    """k = period/(2 pi i) against the Laurent-series residue (symbolic coefficients)."""
    p = Parameters(*RACKET, "0.001")
    k = k_coefficient(p, dps=30).value
    series = k_series("12.54", "0.06", "0.001", 40, 30)
    assert agree(k, series, 25)


def test_intersection_numbers_from_geometry():
    for c in ("0.001", "-0.001"):
        p = Parameters(*RACKET, c)
        d, s = homology_basis(p)
        assert intersection_number(p, s, d) == 1
        assert intersection_number(p, d, s) == -1
        assert intersection_number(p, d, d) == 0
        assert d.is_closed(p) and s.is_closed(p)
    q = Parameters(*RACKET, "0.01")
    assert intersection_number(q, delta_tilde(q, "0.05"), sigma(q)) == 0


def test_cycle_radius_errors():
    p = Parameters(*RACKET, "0.01")
    with pytest.raises(DomainError, match="enclose beta"):
        delta(p, "0.1")
    with pytest.raises(DomainError, match="not beta"):
        delta_tilde(p, "0.5")
    with pytest.raises(DomainError, match="c > 0"):
        delta_tilde(Parameters(*RACKET, "-0.01"), "0.05")


def test_residues_at_pole_and_infinity_and_their_sum():
    p = Parameters(*RACKET, "0")
    r0 = residue_at_pole(p, UPPER, dps=30).value
    with mpmath.workdps(40):
        assert agree(mpmath.re(r0), 1 / p.sqrt_ab, 30)  # closed form 1/sqrt(ab)
    with mpmath.workdps(40):  # (negation rounds to the working precision)
        assert agree(residue_at_pole(p, LOWER, dps=30).value, -r0, 29)
    for branch in (1, -1):
        v = residue_at_infinity(p, branch, dps=30).value
        assert abs(v - residue_at_infinity_exact(branch)) < 1e-30
    assert abs(residue_sum(p, dps=20).sum) < 1e-20
    q = Parameters(*RACKET, "0.001")  # off the separatrix only the two points at infinity
    assert abs(residue_sum(q, dps=20).sum) < 1e-20
    with pytest.raises(DomainError, match="separatrix"):
        residue_at_pole(q)


def test_u_loop_jump_is_minus_the_period_and_log_corrected_F_returns():
    p = Parameters(*RACKET, "0.001")
    out = u_loop(p, "0.3", dps=30)
    assert abs(out.difference) < 1e-28 and abs(out.log_return) < 1e-28
    assert out.end_sheet == UPPER


def test_u_loop_inside_beta_needs_two_turns():
    p = Parameters(*RACKET, "0.01")
    one = u_loop(p, "0.05", turns=1, dps=30)
    two = u_loop(p, "0.05", turns=2, dps=30)
    assert one.end_sheet == LOWER and abs(one.difference) < 1e-28
    assert abs(one.jump) > 1
    assert two.end_sheet == UPPER and abs(two.jump) < 1e-28


@pytest.mark.parametrize("c, r, turns", [("0.001", "0.3", 1), ("-0.001", "0.3", 1),
                                         ("1e-8", "0.01", 2), ("-0.03", "0.9", 1)])
def test_u_loop_arb_encloses_minus_the_period(c, r, turns):
    """The certified jump outside |beta| against turns times minus the Carlson period (a
    closed form, another route) and the sheet-tracking tanh-sinh loop of u_loop."""
    p = Parameters(*RACKET, c)
    j = u_loop_arb(p, r, turns, dps=40)
    per = delta_period(p, dps=40)
    ref = u_loop(p, r, turns, dps=30)
    with mpmath.workdps(50):
        assert j.rigorous and j.error < mpmath.mpf("1e-39") * abs(j.value)
        assert abs(j.value + turns * per.value) <= j.error + turns * per.error
        assert abs(j.value - ref.jump) < mpmath.mpf("1e-28")


def test_u_loop_arb_inside_beta_one_and_two_turns():
    """Inside |beta| (c > 0): one turn is 2(F(0) - F(r)) (Carlson F: the collapsed loop), two
    turns enclose 0 (the delta-tilde period)."""
    p = Parameters(*RACKET, "0.01")
    one, two = u_loop_arb(p, "0.05", 1, dps=30), u_loop_arb(p, "0.05", 2, dps=30)
    f0, fr = F(p, 0, dps=35).value, F(p, "0.05", dps=35).value
    with mpmath.workdps(40):
        closed = 2 * (f0 - fr)
        assert abs(one.value - closed) <= one.error + mpmath.mpf("1e-34")
        assert abs(two.value) <= two.error < mpmath.mpf("1e-30")


@pytest.mark.parametrize("c, r, words", [("0.001", "1.5", "0 < r < min"),
                                         ("0.006", "0.1", "not separated from |beta|"),
                                         ("-0.01", "0.05", "c > 0 only")])
def test_u_loop_arb_refuses_a_bad_loop(c, r, words):
    with pytest.raises(DomainError, match=words):
        u_loop_arb(Parameters(*RACKET, c), r, dps=20)


@pytest.mark.parametrize("c", ["0.001", "-0.002"])
def test_c_loop_monodromy_is_the_squared_picard_lefschetz_twist(c):
    out = c_loop(Parameters(*RACKET, c), steps=8, dps=15)
    assert out.matrix == out.predicted == [[1, 0], [-2, 1]]
    assert out.residual < 1e-12
    assert out.max_step < 0.5  # no step jumped by a whole period


@pytest.mark.parametrize("c", ["0.001", "-0.002", "1e-30", "-0.05"])
def test_c_loop_arb_certifies_the_step_by_step_matrix(c):
    """The certified matrix (closed-form continuation, Arb) against the step-by-step
    continuation of c_loop (tanh-sinh, 8 steps; an independent route) and the prediction from
    the geometric intersection numbers."""
    p = Parameters(*RACKET, c)
    cert = c_loop_arb(p, dps=30)
    assert cert.matrix == cert.predicted == [[1, 0], [-2, 1]]
    assert all(e.rad() < 1e-25 for row in cert.entries for e in row)
    if c in ("0.001", "-0.002"):
        assert c_loop(p, steps=8, dps=15).matrix == cert.matrix


def test_c_loop_arb_refuses_the_separatrix_and_a_radius_inside_beta():
    with pytest.raises(DomainError, match="c != 0"):
        c_loop_arb(Parameters(*RACKET, 0), dps=20)
    with pytest.raises(DomainError, match="separate the branch points"):
        c_loop_arb(Parameters(*RACKET, "0.01"), dps=20, radius="0.1")  # |beta| = 1/6


def test_delta_period_uniform_encloses_every_period_of_its_range():
    """One enclosure for all |c/b| <= 1e-6: it contains the Carlson period (a closed form,
    another route) at c = +-b 1e-6, +-b 1e-9 and the residue value 2 pi i/sqrt(ab) at c = 0."""
    u = delta_period_uniform(*RACKET, "1e-6", dps=30)
    pts = [delta_period(Parameters(*RACKET, c), dps=30).value
           for c in ("6e-8", "-6e-8", "6e-11", "-6e-11")]
    with mpmath.workdps(40):
        pts.append(2j * mpmath.pi / mpmath.sqrt(mpmath.mpf("12.54") * mpmath.mpf("0.06")))
        for v in pts:
            assert abs(v - u.value) <= u.error
    with pytest.raises(DomainError, match="beta_max"):
        delta_period_uniform(*RACKET, "0.3", dps=20)


def test_delta_period_limit_is_2_pi_i_over_sqrt_ab():
    """The c -> 0 limit of the delta period is the residue value 2 pi i/sqrt(ab) (closed form;
    ab = 12.54 * 0.06 = 0.7524 exactly) and the period approaches it linearly in |c|."""
    rates = []
    for c in ("-1e-4", "-1e-6"):
        lim = delta_period_limit(Parameters("12.54", "0.06", c), dps=30)
        with mpmath.workdps(40):
            assert abs(lim.limit - 2j * mpmath.pi / mpmath.sqrt(mpmath.mpf("0.7524"))) < 1e-30
            assert lim.difference == lim.period.value - lim.limit
        rates.append(lim.rate)
    assert rates[1] < rates[0] * 10  # |difference| / |c| stays bounded (up to logarithms)


def test_sigma_by_path_next_to_c_equal_minus_b_agrees_with_carlson():
    # Found by tests/test_api_hypothesis.py: 1 - beta = 2.9e-12; sigma built from a rounded
    # beta was 8.5e-20 off while claiming 8.6e-21. Independent route: 2 F(beta), Carlson in Arb.
    from fractions import Fraction

    from riemann_tre.integrals.periods import sigma_period, sigma_period_by_path

    p = Parameters(Fraction(1, 1000), Fraction(1, 10),
                   Fraction(-314508331797491, 3145083317984000))
    r, s = sigma_period_by_path(p, dps=20), sigma_period(p, dps=20)
    with mpmath.workdps(40):
        assert abs(mpmath.mpf(r.value) - mpmath.mpf(s.value)) <= r.error + s.error

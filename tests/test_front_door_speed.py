"""The thinner front door (issue 23, "thin in time as well") returns the same bits.

The conversions of the front door were rewritten for speed (:func:`riemann_tre.core.numbers.
ball_result` without mpmath's ``mpf_add``, the cache of the Carlson constants found by the
identity of the parameters, :class:`riemann_tre.core.result.Result` built without
``object.__setattr__``). These tests recompute the returned numbers independently and ask for
equality of every bit, value and error:

* the ball of :math:`F` (Eq. F-carlson of :mod:`riemann_tre.integrals.carlson`) in raw
  python-flint from the decimal text of ``a, b, c, u``, with the operations of the library's
  evaluation in the same order (Arb's results depend on the order of the roundings);
* the midpoint and radius of a ball as a :class:`Result` by mpmath's high-level arithmetic at
  ``prec + 32`` bits (the definition the low-level code replaces: the midpoint rounded to
  nearest, the radius plus half an ulp of the midpoint plus its own rounding).

No timing is asserted here (``benchmarks/bench_core.py --front-door`` measures it).
"""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import flint
import mpmath
import pytest

from riemann_tre import Surface
from riemann_tre.core.errors import PrecisionError
from riemann_tre.core.numbers import ball_result
from riemann_tre.core.precision import working_dps, working_prec
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals import agm
from riemann_tre.integrals.carlson import gap_half_period_arb

GUARD = 10  # the guard digits of every working precision (core.precision.GUARD_DIGITS)


def _bits(dps: int) -> int:
    return int(mpmath.libmp.dps_to_prec(dps + GUARD))


def _reference_result(ball: flint.arb, bits: int) -> tuple[Any, Any] | None:
    """``(value, error)`` of a real ball as the front door must return it, by mpmath's
    high-level arithmetic at ``bits + 32`` bits; ``None`` for a ball that is not finite."""
    if not ball.is_finite():
        return None
    (m, e), (rm, re_) = ball.mid().man_exp(), ball.rad().man_exp()
    with mpmath.workprec(bits + 32):
        w = bits + 32
        mid = mpmath.mpf((int(m), int(e)))  # rounded to nearest at w bits
        rad = mpmath.mpf((int(rm), int(re_)))
        rad = rad + (mpmath.ldexp(abs(mid), -w) + mpmath.ldexp(rad, 1 - w))
        return mid, rad


def _meets(value: Any, error: Any, dps: int) -> bool:
    with mpmath.workprec(4 * _bits(dps)):
        return bool(error <= mpmath.mpf(10) ** -dps * max(1, abs(value)))


def _raw_F_ball(a: str, b: str, c: str, u: str, bits: int) -> flint.arb:
    """F(u) of Eq. F-carlson in python-flint at ``bits`` bits from the decimal text, the
    operations in the order of ``carlson.F_ball`` (constants, then the Moebius reduction)."""
    acb = flint.acb
    old = flint.ctx.prec
    flint.ctx.prec = bits
    try:
        A, B, C = flint.arb(a), flint.arb(b), flint.arb(c)
        alpha, beta = -A / B, -C / B
        one_alpha, one_beta = 1 - alpha, 1 - beta
        prod = one_beta * one_alpha
        k1 = 2 * (1 - B) / B
        U = flint.arb(u)
        one_u = 1 - U
        if one_u.rel_accuracy_bits() < bits - 8:  # cancellation: 1 - u formed exactly
            q = 1 - Fraction(u)
            one_u = flint.arb(q.numerator) / q.denominator
        qa = (U - alpha) / one_alpha
        Cf = (one_u / prod).sqrt()
        q0, qb = acb(U), acb((U - beta) / one_beta)
        return Cf * (k1 * acb.elliptic_rf(q0, qb, acb(qa)).real
                     + 2 * one_u / 3 * acb.elliptic_rj(q0, qb, acb(qa), acb(1)).real)
    finally:
        flint.ctx.prec = old


def _decimal(rng: random.Random, lo: float, hi: float, digits: int = 6) -> str:
    return f"{rng.uniform(lo, hi):.{digits}g}"


def _random_body(rng: random.Random) -> tuple[str, str, str]:
    a, b = _decimal(rng, 0.2, 40), _decimal(rng, 0.01, 0.95)
    fa, fb = float(a), float(b)
    c = (_decimal(rng, -0.9 * fb, 0.9 * min(fa, fb)) if rng.random() < 0.8
         else f"{-fb * 0.5:.3e}")
    return a, b, c


@pytest.mark.parametrize("dps", [15, 50])
def test_surface_F_is_raw_arb_to_the_bit(dps):
    """Surface.F over 200 random bodies and points ``u`` (decimal text, oscillating and
    rotating): value and error equal, bit for bit, those formed from the raw python-flint
    ball (where that ball meets the tolerance at the first precision: elsewhere the library
    climbs, which this reference does not follow)."""
    bits = _bits(dps)
    assert bits < agm.CROSSOVER_BITS  # Carlson's duplication, not the Landen route
    rng = random.Random(2300 + dps)
    compared = 0
    for _ in range(200):
        a, b, c = _random_body(rng)
        s = Surface(a, b, c)
        lo = max(0.0, -float(c) / float(b))
        u = _decimal(rng, lo + (1 - lo) * 1e-3, 1 - (1 - lo) * 1e-3, rng.choice([3, 8, 17]))
        ref = _reference_result(_raw_F_ball(a, b, c, u, bits), bits)
        if ref is None or not _meets(*ref, dps):
            continue
        got = s.F(u, dps=dps)
        assert (got.value, got.error) == ref, (a, b, c, u)
        assert got.value._mpf_ == ref[0]._mpf_ and got.error._mpf_ == ref[1]._mpf_
        assert (got.dps, got.method, got.rigorous, got.extra) == (dps, "carlson-arb", True, {})
        compared += 1
        # the same numbers again from another Parameters object with the same inputs (the
        # cache found by the inputs, not by identity) and once more from the same object
        again = Surface(Parameters(a, b, c)).F(u, dps=dps)
        assert (again.value, again.error) == ref and s.F(u, dps=dps) == got
    assert compared >= 150


@pytest.mark.parametrize("dps", [15, 50])
def test_delta_period_is_its_ball_to_the_bit(dps):
    """Surface.period('delta') = 2i S with the error 2 r: S's ball from the library's Arb
    evaluation (unchanged arithmetic), its conversion recomputed by mpmath's high-level
    arithmetic, over 150 random oscillating and rotating bodies."""
    bits = _bits(dps)
    rng = random.Random(4600 + dps)
    compared = 0
    for _ in range(150):
        a, b, c = _random_body(rng)
        if float(c) == 0:
            continue
        p = Parameters(a, b, c)
        with working_prec(bits):
            ref = _reference_result(gap_half_period_arb(p), bits)
        if ref is None or not _meets(*ref, dps):
            continue
        got = Surface(a, b, c).period("delta", dps=dps)
        with mpmath.workprec(bits):
            want = (2j * ref[0], 2 * ref[1])
        assert (got.value, got.error) == want, (a, b, c)
        assert got.rigorous and got.dps == dps
        compared += 1
    assert compared >= 120


def test_ball_result_is_the_high_level_definition():
    """ball_result over 2000 random balls at four precisions, balls made at lower, equal and
    higher precisions than mpmath's (a midpoint with more bits than ``prec + 32`` is rounded),
    radii from 0 to far beyond the tolerance: the same value and error as mpmath's high-level
    arithmetic, and a PrecisionError exactly when that radius exceeds the tolerance (decided
    here in exact rationals)."""
    from riemann_tre.core.result import exact_fraction_of

    rng = random.Random(23)
    refused = accepted = 0
    for dps in (5, 15, 50, 300):
        with working_dps(dps):
            bits = mpmath.mp.prec
            for _ in range(500):
                with working_prec(rng.choice([53, bits, 3 * bits + 64])):
                    mid = flint.arb(rng.uniform(-9, 9)) * flint.arb(3) ** rng.randint(-200, 200)
                    if rng.random() < 0.05:
                        mid = flint.arb(0)
                scale = rng.choice([0, 1e-30, 1e-3, 0.3, 0.9, 1.1, 3, 1e6])
                tol = flint.arb(10) ** -dps * max(1, abs(mid.mid()))
                ball = flint.arb(mid.mid(), (tol * scale).mid()) if scale else mid.mid()
                ref = _reference_result(ball, bits)
                assert ref is not None
                value, error = ref
                fits = exact_fraction_of(error) <= Fraction(1, 10**dps) * max(
                    Fraction(1), abs(exact_fraction_of(value)))
                try:
                    got = ball_result(ball, dps, "test", {"k": 1})
                except PrecisionError:
                    assert not fits, (dps, ball)
                    refused += 1
                    continue
                assert fits, (dps, ball)
                assert got.value._mpf_ == value._mpf_ and got.error._mpf_ == error._mpf_
                assert (got.dps, got.method, got.rigorous, got.extra) == (dps, "test", True,
                                                                          {"k": 1})
                accepted += 1
    assert refused > 200 and accepted > 1000


def test_result_is_still_a_frozen_dataclass():
    """Result built by its own __init__ keeps the dataclass behaviour: frozen, equal and
    hashed without ``extra``, ``replace``, a fresh ``extra`` dict by default, and pickling."""
    import dataclasses
    import pickle

    r = Result(mpmath.mpf(1), mpmath.mpf("1e-20"), 15, "m", True, {"n": 3})
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.value = 2
    plain = Result(mpmath.mpf(1), mpmath.mpf("1e-20"), 15, "m", True)
    assert r == plain and hash(r) == hash(plain) and plain.extra == {}
    assert plain.extra is not Result(1, 0, 5, "x").extra
    assert dataclasses.replace(r, dps=20).dps == 20 and dataclasses.replace(r, dps=20).extra == {
        "n": 3}
    assert pickle.loads(pickle.dumps(r)) == r
    assert [f.name for f in dataclasses.fields(Result)] == [
        "value", "error", "dps", "method", "rigorous", "extra"]
    assert Result(1, 0, 5, "x").rigorous is False


def _raw_F_above(a: str, b: str, c: str, u: Any, bits: int) -> flint.arb:
    """F at the exact dyadic ``u`` (an mpf) in raw python-flint, as :func:`_raw_F_ball`."""
    man, exp = u.man_exp
    acb = flint.acb
    old = flint.ctx.prec
    flint.ctx.prec = bits
    try:
        A, B, C = flint.arb(a), flint.arb(b), flint.arb(c)
        alpha, beta = -A / B, -C / B
        U = flint.arb((int(man), int(exp))) * (-1 if u < 0 else 1)
        qa, qb = (U - alpha) / (1 - alpha), (U - beta) / (1 - beta)
        Cf = ((1 - U) / ((1 - beta) * (1 - alpha))).sqrt()
        return Cf * (2 * (1 - B) / B * acb.elliptic_rf(acb(U), acb(qb), acb(qa)).real
                     + 2 * (1 - U) / 3 * acb.elliptic_rj(acb(U), acb(qb), acb(qa), acb(1)).real)
    finally:
        flint.ctx.prec = old


@pytest.mark.parametrize("dps", [15, 50])
def test_twist_encloses_the_root_by_raw_arb(dps):
    """Surface.twist over 40 random bodies of the three regimes: raw python-flint, at twice
    the working precision, finds F(u - e) > 2 pi > F(u + e) at the ends of the returned
    enclosure of u_S (F decreases: the root lies inside), and asin(sqrt(u)) in Arb lies within
    the returned error of eps_S."""
    from riemann_tre.core.errors import NoSolutionError

    rng = random.Random(9100 + dps)
    bits = 2 * _bits(dps)
    checked: dict[str, int] = {"osc": 0, "rot": 0, "sep": 0}
    for _ in range(40):
        a, b = _decimal(rng, 0.5, 30, 4), _decimal(rng, 0.05, 0.9, 4)
        kind = rng.choice(["osc", "rot", "sep"])
        r = f"{10 ** rng.uniform(-12, -5 if kind == 'osc' else -0.5):.3e}"
        c = {"osc": f"-{float(b) * float(r):.4e}", "rot": f"{float(b) * float(r):.4e}",
             "sep": "0"}[kind]
        try:
            tw = Surface(a, b, c).twist(dps=dps)
        except NoSolutionError:
            continue
        u, e = tw.u.value, tw.u.error
        with mpmath.workprec(4 * bits):
            lo, hi = u - e, u + e  # exact at this precision
        old = flint.ctx.prec
        flint.ctx.prec = bits
        try:
            two_pi = 2 * flint.arb.pi()
            assert _raw_F_above(a, b, c, lo, bits) - two_pi > 0, (a, b, c)
            assert _raw_F_above(a, b, c, hi, bits) - two_pi < 0, (a, b, c)
            eps = _raw_ball(u).sqrt().asin()
            err = _raw_ball(tw.epsilon.error)
            assert abs(eps - _raw_ball(tw.epsilon.value)) + eps.rad() < err
        finally:
            flint.ctx.prec = old
        checked[kind] += 1
    assert min(checked.values()) >= 3 and sum(checked.values()) >= 20, checked


def _raw_ball(x: Any) -> flint.arb:
    man, exp = x.man_exp
    return flint.arb((int(man), int(exp))) * (-1 if x < 0 else 1)


def test_twist_bits_with_the_cached_bracket_and_the_exponent_test():
    """The twist's bracket end is cached per parameters and its tolerance decided from the
    binary exponents first: over 30 random bodies (twice each: cold and cached), value and
    error are those of the root finder started from a bracket end computed afresh at 64 bits
    and of twist_angle, bit for bit."""
    from riemann_tre.core.errors import NoSolutionError
    from riemann_tre.effects.tre import _two_pi, twist_defect
    from riemann_tre.integrals.carlson import carlson_constants
    from riemann_tre.integrals.roots import solve_F_fast, twist_angle

    rng = random.Random(77)
    compared = 0
    for _ in range(30):
        a, b = _decimal(rng, 0.5, 30, 4), _decimal(rng, 0.05, 0.9, 4)
        c = rng.choice(["0", f"-{float(b) * 10 ** rng.uniform(-12, -6):.4e}"])
        p = Parameters(a, b, c)
        try:
            first = twist_defect(p, dps=15)
        except NoSolutionError:
            continue
        again = twist_defect(Parameters(a, b, c), dps=15)
        with working_prec(64):
            k = carlson_constants(p)
            lo = ((-4 * flint.arb.pi() * (k.a * k.b).sqrt() - 50).exp() if c == "0"
                  else abs(k.beta) * (1 + flint.arb(2) ** -50))
        root = solve_F_fast(p, _two_pi, lo, 1, "log", 15)
        if root is None:  # deferred to the reference iteration: not this path
            continue
        eps = twist_angle(root, 15)
        for got in (first, again):
            assert got.epsilon.value._mpf_ == eps.value._mpf_
            assert got.epsilon.error._mpf_ == eps.error._mpf_
            assert got.u.value._mpf_ == root.u.value._mpf_ and got.region == "above |beta|"
        compared += 1
    assert compared >= 15


# ------------------------------------------------------------------------------------------
# The exponent-only tolerance tests of the fast paths, against their definitions in exact
# rationals (a one-token mutant of either, a looser spare factor, survived the other tests:
# they change which balls take the fast path, not any value)
# ------------------------------------------------------------------------------------------
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from riemann_tre.core.numbers import _below_tolerance  # noqa: E402
from riemann_tre.effects.tre import _clearly_within  # noqa: E402


@settings(max_examples=3000, deadline=None)
@given(m=st.integers(-2**60, 2**60) | st.integers(0, 60).map(lambda j: 2**j),
       e=st.integers(-300, 60), k=st.integers(-8, 4),
       rm=st.sampled_from([0, 1]) | st.integers(1, 30).map(lambda j: 2**j - 1)
       | st.integers(0, 2**30),
       dps=st.integers(1, 3) | st.integers(1, 60), bits=st.sampled_from([0, 8, 40, 120]),
       ulp=st.booleans())
def test_below_tolerance_is_what_it_says(m, e, k, rm, dps, bits, ulp):
    """True only if twice the radius ball_result forms, 2 r + |mid| 2^(1 - bits) (the second
    term with ``bits``), is within 10^-dps max(1, |mid|): the factor 2 to spare it promises.
    Radii are drawn about the tolerance (2^k times it), midpoints and radius mantissas near
    powers of two, where a looser test would err."""
    mid = Fraction(m) * Fraction(2) ** e
    tol = Fraction(1, 10**dps) * max(1, abs(mid))
    re_ = (tol * Fraction(2) ** k / max(rm, 1)).numerator.bit_length() - (
        tol * Fraction(2) ** k / max(rm, 1)).denominator.bit_length()
    rad = Fraction(rm) * Fraction(2) ** re_
    formed = 2 * rad + (abs(mid) * Fraction(2) ** (1 - bits) if bits else 0)
    if _below_tolerance(m, e, rm, re_, dps, bits if ulp else 0):
        assert 2 * (formed if ulp else 2 * rad) <= tol


def test_below_tolerance_takes_the_fast_path_on_a_small_ball():
    assert _below_tolerance(3, 0, 1, -200, 30, 200)  # 3 +/- 2^-200 at 30 digits
    assert not _below_tolerance(3, 0, 1, -90, 30, 200)  # 2^-90 = 8e-28 is not 1e-30 * 3
    with working_prec(200):
        assert _clearly_within(mpmath.ldexp(1, -140), mpmath.mpf(1), 30)  # 7e-43 vs 1e-30
        assert not _clearly_within(mpmath.ldexp(1, -90), mpmath.mpf(1), 30)


@settings(max_examples=3000, deadline=None)
@given(vm=st.integers(1, 2**60), ve=st.integers(-300, 60), k=st.integers(-10, 4),
       dps=st.integers(1, 60), em=st.integers(1, 2**30))
def test_clearly_within_is_what_it_says(vm, ve, k, dps, em):
    """True only if 4 error <= 10^-dps |value| (its factor 4 to spare), for errors drawn
    about the tolerance."""
    value = Fraction(vm) * Fraction(2) ** ve
    target = Fraction(1, 10**dps) * value * Fraction(2) ** k / em
    ee = target.numerator.bit_length() - target.denominator.bit_length()
    error = Fraction(em) * Fraction(2) ** ee
    with working_prec(200):  # both exact: em 2^ee and vm 2^ve
        err_mpf, value_mpf = mpmath.ldexp(em, ee), mpmath.ldexp(vm, ve)
        ok = _clearly_within(err_mpf, value_mpf, dps)
        assert _clearly_within(mpmath.mpf(0), value_mpf, dps)
    if ok:
        assert 4 * error <= Fraction(1, 10**dps) * value

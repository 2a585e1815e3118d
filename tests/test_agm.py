"""The ascending Landen route (riemann_tre.integrals.agm) against independent evaluations.

Known answers come from (1) python-flint's Carlson R_F and R_J (Arb's duplication algorithm,
a different method with its own rigorous bounds), evaluated here from the closed form
Eq. F-carlson without the library's dispatch, and (2) the psi-quadrature reference values of
tests/reference/reference_values.json (generated without riemann_tre). Both are compared as
Arb balls: the two enclosures must intersect and the midpoints must agree to the digits asked
for; the Landen radius must not exceed 10 times Carlson's.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import flint
import mpmath
import pytest
from helpers import agree

from riemann_tre import Parameters
from riemann_tre.core.errors import PrecisionError
from riemann_tre.core.numbers import to_arb
from riemann_tre.core.precision import working_dps
from riemann_tre.integrals import agm, carlson

arb, acb = flint.arb, flint.acb
REF = json.loads((Path(__file__).parent / "reference" / "reference_values.json").read_text())


def carlson_ball(k, u):
    """Eq. F-carlson by Arb's R_F and R_J (the independent route)."""
    qa = (u - k.alpha) / k.one_alpha
    C = ((1 - u) / k.prod).sqrt()
    q0, qb = acb(u), acb((u - k.beta) / k.one_beta)
    return C * (k.k1 * acb.elliptic_rf(q0, qb, acb(qa)).real
                + 2 * (1 - u) / 3 * acb.elliptic_rj(q0, qb, acb(qa), acb(1)).real)


def compare(p, u, dps):
    """Landen and Carlson balls at ``dps`` digits: intersecting, same digits, radius <= 10x."""
    with working_dps(dps):
        k = carlson.carlson_constants(p)
        ub = to_arb(u)
        ours, ref = agm.F_ball(k, ub), carlson_ball(k, ub)
        assert ours is not None, "the Landen sequence did not start"
        assert ours.overlaps(ref)
        assert ref.rad() > 0
        ratio = float((ours.rad() / ref.rad()).mid())
        # the same digits: where Carlson gives dps digits, so does Landen (near the branch
        # point both lose the digits that the rounded u - beta carries)
        tol = arb(10) ** (-dps) * abs(ref.mid())
        if ref.rad() < tol / 10:
            assert abs(ours.mid() - ref.mid()) < tol and ours.rad() < tol
    assert ratio <= 10, f"Landen radius {ratio:.3g} x Carlson's"
    return ratio


OSC = Parameters("12.54", "0.06", "-0.001")     # beta = 1/60
ROT = Parameters("12.54", "0.06", "0.001")      # beta = -1/60
SEP = Parameters("3", "0.2", "0")
NEAR_B = Parameters("1", "0.5", "-0.49")        # beta = 0.98: B/A near 1, slow start
WIDE = Parameters("1", "0.5", "0.9")            # |beta| = 1.8 > 1: all of (0, 1) is below
B_NEAR_1 = Parameters("7.55", "0.9987", "-0.00027")  # k1 = 2(1-b)/b small: the R_J part rules


@pytest.mark.parametrize("dps", [60, 250, 1000, 3000])
@pytest.mark.parametrize("p, u", [
    (OSC, "0.3"), (OSC, "0.999"), (OSC, Fraction(1, 60) + Fraction(1, 10**30)),
    (OSC, Fraction(1, 60) + Fraction(1, 10**4)), (OSC, "0.99999999999999999999"),
    (ROT, "0.3"), (ROT, "1e-40"), (ROT, "0.99999999999999999999"),
    (NEAR_B, "0.985"), (NEAR_B, Fraction(49, 50) + Fraction(1, 10**25)),
    (WIDE, "0.5"), (WIDE, "1e-30"), (SEP, "0.5"), (SEP, "1e-30"),
    (B_NEAR_1, "0.76"), (B_NEAR_1, "0.9998"), (B_NEAR_1, "0.99999999999999999999"),
], ids=lambda v: str(v)[:22])
def test_same_digits_as_carlson_on_a_ladder(p, u, dps):
    compare(p, u, dps)


def test_random_parameters_against_carlson():
    """A fixed pseudo-random sample over both signs of c (and c near -b), b up to 0.999 and
    u anywhere in the interval, at 40-120 digits."""
    import random

    rng = random.Random(20261216)
    done = 0
    while done < 40:
        a, b = 10 ** rng.uniform(-2, 3), rng.uniform(0.001, 0.999)
        c = rng.choice([-1, 1]) * b * 10 ** rng.uniform(-12, 0) * 0.999
        lo = max(0.0, -c / b)
        if c >= a or lo >= 1:
            continue
        u = lo + (1 - lo) * rng.choice([rng.random(), 1e-6 * rng.random(), 1 - rng.random() ** 8])
        if not lo < u < 1:
            continue
        compare(Parameters(repr(a), repr(b), repr(c)), repr(u), rng.choice([40, 120]))
        done += 1


def test_same_digits_as_carlson_at_10000_digits():
    compare(OSC, "0.3", 10000)


@pytest.mark.parametrize("case", REF["cases"]["F"], ids=lambda c: f"{c['c']}-{c['u'][:8]}")
def test_F_matches_psi_quadrature_reference(case):
    p = Parameters(case["a"], case["b"], case["c"])
    digits = min(50, case["digits_verified"])
    try:
        r = carlson.F_landen(p, case["u"], dps=digits)
    except PrecisionError:  # u at 1 or at the branch point: the sequence does not start
        pytest.skip("end point")
    assert r.method == "landen-arb" and r.rigorous
    assert agree(r.value, case["value"], digits - 1)
    assert r.error < mpmath.mpf(10) ** (-digits) * abs(r.value)


@pytest.mark.parametrize("xyz", [
    ("0.3", "0.35", "0.8"), ("0", "0.35", "0.8"), ("0.9", "0.91", "0.95"), ("0.1", "0.1", "0.9"),
    ("0.1", "0.11", "0.12"), ("1e-20", "0.5", "0.999"),
])
def test_rf_rj_against_arb(xyz):
    """The general R_F, R_J (differences formed by subtraction) against Arb's."""
    with working_dps(80):
        x, y, z = (arb(v) for v in xyz)
        rf, rj = agm.rf_rj_arb(x, y, z, 1)
        RF = acb.elliptic_rf(acb(x), acb(y), acb(z)).real
        RJ = acb.elliptic_rj(acb(x), acb(y), acb(z), acb(1)).real
        assert rf.overlaps(RF) and rj.overlaps(RJ)
        assert rf.rad() < arb(10) ** -80 * RF and rj.rad() < arb(10) ** -78 * RJ


def test_rf_rj_complete_closed_forms():
    """Complete cases (x = 0): R_F(0, 1, 2) = Gamma(1/4)^2 / (4 sqrt(2 pi)) (DLMF 19.20.2),
    and R_J(0, 1, 2, 3) by the complete AGM of DLMF 19.8.6-19.8.8 (carlson.complete_rf_rj)."""
    with working_dps(200):
        rf, rj = agm.rf_rj_arb(arb(0), arb(1), arb(2), arb(3))
        assert rf.overlaps(arb("0.25").gamma() ** 2
                           / (4 * (2 * arb.pi()).sqrt()))
        rf_c, rj_c = carlson.complete_rf_rj(arb(1), arb(2), arb(3))
        assert rj.overlaps(rj_c) and rf.overlaps(rf_c)
        assert rf.rad() < arb(10) ** -200 and rj.rad() < arb(10) ** -198


def test_rf_rj_rejects_what_it_cannot_do():
    with working_dps(30):
        assert agm.rf_rj_arb(arb("0.3"), arb("0.5"), arb("0.8"), arb("0.6")) is None  # p < z
        # y = z: A = B, the ascending step makes no progress (never the case for F)
        assert agm.rf_rj_arb(arb("0.2"), arb("0.2"), arb("0.2"), arb(1)) is None


def test_no_start_at_the_end_points():
    """At u = 1 (all of A, B, C vanish) and at the branch point the sequence does not
    start: F_ball says so and carlson.F falls back to Carlson."""
    with working_dps(300):
        k = carlson.carlson_constants(OSC)
        assert agm.F_ball(k, arb(1)) is None
        assert agm.F_ball(k, k.beta) is None
    with pytest.raises(PrecisionError):
        carlson.F_landen(OSC, 1, dps=300)
    assert carlson.F(OSC, 1, dps=300).value == 0


def test_a_ball_argument_keeps_a_narrow_radius():
    """The root finders pass u = exp(t) balls: the radius stays within 10x of Carlson's."""
    with working_dps(1000):
        k = carlson.carlson_constants(OSC)
        u = arb("0.3").log().exp()
        ours, ref = agm.F_ball(k, u), carlson_ball(k, u)
        assert ours.overlaps(ref) and ours.rad() <= 10 * ref.rad()


def test_the_hook_dispatches_above_the_crossover(monkeypatch):
    calls = []
    real = agm.F_ball

    def spy(k, u):
        calls.append(flint.ctx.prec)
        return real(k, u)

    monkeypatch.setattr(agm, "F_ball", spy)
    lo = carlson.F(OSC, "0.3", dps=50)
    assert calls == []
    hi = carlson.F(OSC, "0.3", dps=400)
    assert calls and min(calls) >= agm.CROSSOVER_BITS
    assert agree(lo.value, hi.value, 49)
    monkeypatch.setattr(agm, "CROSSOVER_BITS", 10**9)
    off = carlson.F(OSC, "0.3", dps=400)
    assert len(calls) == 1
    assert agree(off.value, hi.value, 399)
    assert hi.error <= 10 * off.error


def test_twist_defect_same_digits_with_and_without_the_hook(monkeypatch):
    from riemann_tre.effects.tre import twist_defect

    on = twist_defect(ROT, dps=600)
    monkeypatch.setattr(agm, "CROSSOVER_BITS", 10**9)
    off = twist_defect(ROT, dps=600)
    assert agree(on.epsilon.value, off.epsilon.value, 599)

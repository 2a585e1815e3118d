"""Hypothesis over the numerical API (Issue 11): every public quantity, at random parameters and
at offsets 10^-k (k up to 25) from every end point, is within its reported error of the same
quantity at ``2 dps + 10`` digits, prints no digit that the higher-precision run contradicts, and
the identities between quantities hold within the sum of the reported errors.

The reference of each check is the library's own value at ``2 dps + 10`` digits: a different
working precision (different Arb roundings, different tanh-sinh node sets), so an error that is
understated at ``dps`` shows up as a difference larger than the error. The identities compare
independent methods (path integral by tanh-sinh against Carlson's closed form; the u-loop jump
against the closed-form period; the certified root against ``F``).

The default part is fast (about a thousand examples); the part marked ``slow`` brings the total
to more than 10^4 parameter sets.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any

import mpmath
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from riemann_tre.core.errors import DomainError, NoSolutionError, PrecisionError
from riemann_tre.core.precision import working_dps
from riemann_tre.core.result import Result, enclosing_string
from riemann_tre.effects.deltaphi import delta_phi
from riemann_tre.effects.dzhanibekov import h0, log_constant
from riemann_tre.effects.tre import twist_defect
from riemann_tre.geometry.params import Parameters
from riemann_tre.geometry.paths import Segment
from riemann_tre.hfunction.h import h
from riemann_tre.integrals.carlson import F, gap_half_period, omega_density_arb
from riemann_tre.integrals.monodromy import u_loop
from riemann_tre.integrals.periods import sigma_period, sigma_period_by_path
from riemann_tre.integrals.quadrature import integrate, omega

#: A refusal is an allowed outcome at an edge (it is never a wrong number).
REFUSED = (PrecisionError, NoSolutionError)
OFFSETS = st.integers(1, 25).map(lambda k: Fraction(1, 10**k))


def _decimal(lo_exp: int, hi_exp: int) -> st.SearchStrategy[Fraction]:
    """A log-uniform positive decimal with 6 significant digits."""
    return st.tuples(st.integers(100000, 999999), st.integers(lo_exp, hi_exp)).map(
        lambda t: Fraction(t[0], 10**5) * Fraction(10) ** t[1])


@st.composite
def parameters(draw: Any, c_kind: str | None = None) -> Parameters:
    """``(a, b, c)`` with ``c`` generic or at 10^-k from ``-b`` or from 0 (either side)."""
    a = draw(_decimal(-3, 3))
    b = draw(st.one_of(_decimal(-4, -1).filter(lambda x: x < 1),
                       OFFSETS.map(lambda d: 1 - d)))
    kind = c_kind or draw(st.sampled_from(["generic", "-b", "0-", "0+", "0"]))
    if kind == "generic":
        c = -b + (min(a, Fraction(2)) + b) * draw(st.fractions(0, 1).filter(lambda x: 0 < x < 1))
    elif kind == "-b":
        c = -b + b * draw(OFFSETS)
    elif kind == "0-":
        c = -b * draw(OFFSETS)
    elif kind == "0+":
        c = min(a, 1) * draw(OFFSETS)
    else:
        c = Fraction(0)
    if not -b < c < a:
        c = Fraction(0)
    return Parameters(a, b, c)


@st.composite
def parameters_and_u(draw: Any) -> tuple[Parameters, Fraction]:
    """``(p, u)`` with ``u`` generic or at 10^-k from 1 or from ``max(0, beta)``."""
    p = draw(parameters())
    lo = max(Fraction(0), -Fraction(p.c_in) / Fraction(p.b_in))
    kind = draw(st.sampled_from(["generic", "1", "lo"]))
    if kind == "generic":
        t = draw(st.fractions(0, 1).filter(lambda x: 0 < x < 1))
    elif kind == "1":
        t = 1 - draw(OFFSETS)
    else:
        t = draw(OFFSETS)
    return p, lo + (1 - lo) * t


PI2 = "1.57079632679489661923132169163975144209858469968755291048747229615390820974944592307816"


@st.composite
def parameters_and_eps(draw: Any) -> tuple[Parameters, str]:
    """``(p, eps)`` with ``eps`` a decimal string: generic, or pi/2 - 10^-k, or 10^-k above the
    lower end ``arcsin sqrt(max(0, beta))`` (rounded up to 70 digits)."""
    p = draw(parameters())
    kind = draw(st.sampled_from(["generic", "pi/2", "lo"]))
    k = draw(st.integers(1, 25))
    with working_dps(80, guard=0):
        lo = mpmath.asin(mpmath.sqrt(max(0, p.beta)))
        hi = mpmath.mpf(PI2)
        if kind == "generic":
            e = lo + (hi - lo) * mpmath.mpf(draw(st.integers(1, 999))) / 1000
        elif kind == "pi/2":
            e = max(hi - mpmath.mpf(10) ** -k, (lo + hi) / 2)
        else:
            e = lo + mpmath.mpf(10) ** -k + mpmath.mpf(10) ** -75
            if e >= hi:
                e = (lo + hi) / 2
        return p, mpmath.nstr(e, 70, strip_zeros=False)


def _printed_is_consistent(r: Result, ref: Result) -> bool:
    """The decimal contract (:func:`~riemann_tre.core.result.enclosing`): the decimal printed
    for ``r`` is within the error printed with it of the reference (plus the reference's own
    error). A near-tie (``...02`` printed for ``...0250000002``) is covered by the printed
    error, which includes the rounding of the decimal."""
    s, e = enclosing_string(r.value, r.error, r.dps)
    with working_dps(2 * r.dps + 20):
        if s.startswith("("):
            return True  # complex values: the value check below covers them
        return abs(mpmath.mpf(s) - ref.value) <= mpmath.mpf(e) + ref.error


def check_against_higher_precision(fn: Callable[[int], Result], dps: int) -> str:
    """Run ``fn`` at ``dps`` and ``2 dps + 10``; assert that the error covers the difference and
    that no printed digit is contradicted. Returns ``"ok"``, ``"refused"`` or
    ``"reference refused"``."""
    try:
        r = fn(dps)
    except REFUSED:
        return "refused"
    try:
        ref = fn(2 * dps + 10)
    except PrecisionError:
        return "reference refused"  # no number to compare with (never a wrong digit)
    with working_dps(2 * dps + 20):
        diff = abs(mpmath.mpmathify(r.value) - mpmath.mpmathify(ref.value))
        assert diff <= r.error + ref.error, (
            f"understated error: |v(dps) - v(2dps+10)| = {mpmath.nstr(diff, 3)} > "
            f"{mpmath.nstr(r.error, 3)} ({r.method})")
    assert _printed_is_consistent(r, ref), f"contradicted digits: {r} vs {ref}"
    return "ok"


COMMON = dict(deadline=None, suppress_health_check=list(HealthCheck), derandomize=False)
DPS = st.sampled_from([5, 15, 30])


# --- fast default part ---------------------------------------------------------------------
@settings(max_examples=300, **COMMON)
@given(parameters_and_u(), DPS)
def test_F_within_its_error(pu, dps):
    p, u = pu
    check_against_higher_precision(lambda d: F(p, u, dps=d), dps)


@settings(max_examples=300, **COMMON)
@given(parameters_and_eps(), DPS)
def test_delta_phi_within_its_error(pe, dps):
    p, eps = pe
    try:
        check_against_higher_precision(lambda d: delta_phi(p, eps, dps=d), dps)
    except DomainError:
        assert p.c == 0 and eps.startswith("0.00")  # only eps ~ 0 on the separatrix


@settings(max_examples=200, **COMMON)
@given(parameters_and_u(), DPS)
def test_h_within_its_error(pu, dps):
    p, u = pu
    if u == 0:
        return
    check_against_higher_precision(lambda d: h(p, u, dps=d), dps)


@settings(max_examples=100, **COMMON)
@given(parameters(), DPS)
def test_gap_half_period_within_its_error(p, dps):
    check_against_higher_precision(lambda d: gap_half_period(p, dps=d), dps)


@settings(max_examples=60, **COMMON)
@given(parameters(c_kind="0"), DPS)
def test_h0_and_log_constant_within_their_errors(p, dps):
    check_against_higher_precision(lambda d: h0(p.a_in, p.b_in, dps=d), dps)
    check_against_higher_precision(lambda d: log_constant(p.a_in, p.b_in, dps=d), dps)


def _twist_check(p: Parameters, dps: int) -> None:
    # c next to -b included: twist_defect climbs its working precision there (issue 11)
    try:
        s = twist_defect(p, dps=dps)
    except REFUSED:
        return
    check_against_higher_precision(lambda d: twist_defect(p, dps=d).epsilon, dps)
    # identity: F(u_S) = 2 pi within F's error plus |F'(u_S)| times the error of u_S
    f = F(p, s.u.value, dps=dps)
    with working_dps(dps):
        density = omega_density_arb(p, s.u.value)
        if not density.is_finite():
            # u_S within its error of the branch point x = 1 (c next to -b), where F' is
            # unbounded: the linearised identity has no finite slope; eps_S is checked above
            # against the computation at 2 dps + 10
            return
        slope = abs(mpmath.mpf(density.mid().str(dps + 5, radius=False)))
        assert abs(f.value - 2 * mpmath.pi) <= f.error + slope * s.u.error * 2 + \
            mpmath.mpf(10) ** -dps


@settings(max_examples=60, **COMMON)
@given(parameters(), st.sampled_from([15, 30]))
def test_twist_defect_within_its_error_and_F_of_u_S_is_2pi(p, dps):
    _twist_check(p, dps)


# --- identities between independent methods (path integrals are slow: few examples) ------------
def _within_sum(x: Result, y: Result) -> bool:
    with working_dps(max(x.dps, y.dps) + 10):
        return abs(mpmath.mpmathify(x.value) - mpmath.mpmathify(y.value)) <= x.error + y.error


@settings(max_examples=8, **COMMON)
@given(parameters_and_u())
def test_path_integral_equals_carlson_F(pu):
    p, u = pu
    # The documented convention of integrate: an end within the rounding level 10^-(dps + 8)
    # (10^-28 at dps 20; tested from 10^-26 on)
    # (relative) of a branch point IS that branch point (sigma is built from a rounded beta).
    lo = max(Fraction(0), -Fraction(p.c_in) / Fraction(p.b_in))
    assume(u - lo > lo * Fraction(1, 10**26))
    try:
        r = integrate(p, omega(p), Segment(u, 1), dps=20)
    except REFUSED + (DomainError,):
        return  # refused (too close to a branch point for tanh-sinh), never wrong
    assert _within_sum(r, F(p, u, dps=20))


@settings(max_examples=5, **COMMON)
@given(parameters(c_kind="generic"))
def test_sigma_by_path_is_2F_beta(p):
    if p.c == 0:
        return
    try:
        r = sigma_period_by_path(p, dps=20)
    except REFUSED + (DomainError,):
        return
    assert _within_sum(r, sigma_period(p, dps=20))


def test_u_loop_jump_is_minus_the_period():
    p = Parameters("12.54", "0.06", "-0.001")
    out = u_loop(p, "0.3", dps=20)
    assert abs(out.difference) <= out.error + mpmath.mpf(10) ** -20


# --- the slow part: >= 10^4 parameter sets in all ------------------------------------------------
@pytest.mark.slow
@settings(max_examples=3000, **COMMON)
@given(parameters_and_u(), DPS)
def test_F_within_its_error_many(pu, dps):
    p, u = pu
    check_against_higher_precision(lambda d: F(p, u, dps=d), dps)


@pytest.mark.slow
@settings(max_examples=3000, **COMMON)
@given(parameters_and_eps(), DPS)
def test_delta_phi_within_its_error_many(pe, dps):
    test_delta_phi_within_its_error.hypothesis.inner_test(pe, dps)


@pytest.mark.slow
@settings(max_examples=2000, **COMMON)
@given(parameters_and_u(), DPS)
def test_h_within_its_error_many(pu, dps):
    test_h_within_its_error.hypothesis.inner_test(pu, dps)


@pytest.mark.slow
@settings(max_examples=1000, **COMMON)
@given(parameters(), DPS)
def test_gap_half_period_within_its_error_many(p, dps):
    check_against_higher_precision(lambda d: gap_half_period(p, dps=d), dps)


@pytest.mark.slow
@settings(max_examples=400, **COMMON)
@given(parameters(c_kind="0"), DPS)
def test_h0_and_log_constant_within_their_errors_many(p, dps):
    test_h0_and_log_constant_within_their_errors.hypothesis.inner_test(p, dps)


@pytest.mark.slow
@settings(max_examples=400, **COMMON)
@given(parameters(), st.sampled_from([15, 30]))
def test_twist_defect_many(p, dps):
    _twist_check(p, dps)


@pytest.mark.slow
@settings(max_examples=40, **COMMON)
@given(parameters_and_u())
def test_path_integral_equals_carlson_F_many(pu):
    test_path_integral_equals_carlson_F.hypothesis.inner_test(pu)

"""Tests of riemann_tre.symbolic.prover: exact sympy checks of the paper's closed-form identities.

Every check is pinned to the outcome sympy actually reaches.  Outcomes other than "proven"
are explained next to the test.  Deliberately wrong variants are pushed through the same
checker (the checks take the claimed expression as an argument) and must not be "proven".
"""

from __future__ import annotations

import time

import mpmath
import pytest
import sympy as sp

from riemann_tre.symbolic import prover as S
from riemann_tre.symbolic.prover import (
    NOT_PROVEN,
    OUTCOMES,
    PROVEN,
    UNDECIDED,
    a,
    b,
    beta,
    c,
    s,
    u,
    x,
)

# ---------------------------------------------------------------------------------------
# one test per check, pinned outcome
# ---------------------------------------------------------------------------------------
EXPECTED = {
    "antiderivative": PROVEN,
    "two_branch_identity": PROVEN,
    "h2_majorant_integral": PROVEN,
    "h_prime_formula": PROVEN,
    "t_limit_and_monotone": PROVEN,
    # printed "r <= 0 <=> u^2+qu-q > 0" is wrong at the root u* of u^2+qu-q, where r(u*)=0;
    # the correct statement is r <= 0 <=> u^2+qu-q >= 0 (see test_r_sign_corrected_is_proven)
    "r_sign_equivalence": NOT_PROVEN,
    "change_of_variables": PROVEN,
    "dzhanibekov_g": PROVEN,
    "monster_flip_integral": PROVEN,
    "residues_c0": PROVEN,
    "k_series_leading_coefficient": PROVEN,
    "euler_reduction": PROVEN,
    # extra checks of statements of the paper found to be wrong:
    # (1/u)(1-K(u)) <= t(u) holds in the reverse direction, strictly, for all 0<u<1
    "h_prime_t_bound": NOT_PROVEN,
    # Th. 1 prints exp(-pi sqrt(ab) - m/2); Prop. 1 gives exp(-pi sqrt(ab) + m/2)
    "theorem1_upper_bound": NOT_PROVEN,
    # the intermediate bound 2 ln((1+sqrt(1+|b|))/(1+sqrt(1-|b|))) fails e.g. beta=1/100
    "h1_intermediate_bound": NOT_PROVEN,
}


def _assert_well_formed(chk: S.SymbolicCheck, name: str) -> None:
    assert isinstance(chk, S.SymbolicCheck)
    assert chk.name == name
    assert chk.outcome in OUTCOMES
    assert chk.statement and chk.details and chk.expression


def test_registry_matches_expectations() -> None:
    assert set(S.ALL_CHECKS) == set(EXPECTED)


def test_antiderivative() -> None:
    chk = S.check_antiderivative()
    _assert_well_formed(chk, "antiderivative")
    assert chk.outcome == PROVEN


def test_two_branch_identity() -> None:
    chk = S.check_two_branch_identity()
    _assert_well_formed(chk, "two_branch_identity")
    assert chk.outcome == PROVEN


def test_h2_majorant_integral() -> None:
    chk = S.check_h2_majorant_integral()
    _assert_well_formed(chk, "h2_majorant_integral")
    assert chk.outcome == PROVEN


def test_h_prime_formula() -> None:
    chk = S.check_h_prime_formula()
    _assert_well_formed(chk, "h_prime_formula")
    assert chk.outcome == PROVEN


def test_t_limit_and_monotone() -> None:
    chk = S.check_t_limit_and_monotone()
    _assert_well_formed(chk, "t_limit_and_monotone")
    assert chk.outcome == PROVEN


def test_r_sign_equivalence_as_printed_is_not_proven() -> None:
    # Not proven: at u* = (sqrt(q^2+4q)-q)/2 in (0,1), r(u*) = 0 <= 0 but u*^2+qu*-q = 0,
    # so the printed strict '> 0' fails; the factorisation and the corrected statement are
    # established exactly (see details).
    chk = S.check_r_sign_equivalence()
    _assert_well_formed(chk, "r_sign_equivalence")
    assert chk.outcome == NOT_PROVEN
    assert "Corrected statement" in chk.details
    assert ">= 0" in chk.details


def test_change_of_variables() -> None:
    chk = S.check_change_of_variables()
    _assert_well_formed(chk, "change_of_variables")
    assert chk.outcome == PROVEN


def test_dzhanibekov_g() -> None:
    chk = S.check_dzhanibekov_g()
    _assert_well_formed(chk, "dzhanibekov_g")
    assert chk.outcome == PROVEN


def test_monster_flip_integral() -> None:
    chk = S.check_monster_flip_integral()
    _assert_well_formed(chk, "monster_flip_integral")
    assert chk.outcome == PROVEN


def test_residues_c0() -> None:
    chk = S.check_residues_c0()
    _assert_well_formed(chk, "residues_c0")
    assert chk.outcome == PROVEN
    res = S._residues_c0()
    assert sp.simplify(res["x=0, y>0"] - 1 / sp.sqrt(a * b)) == 0
    assert res["x=inf, y~+ix"] == -sp.I
    assert res["x=inf, y~-ix"] == sp.I


def test_k_series_leading_coefficient() -> None:
    chk = S.check_k_series_leading_coefficient()
    _assert_well_formed(chk, "k_series_leading_coefficient")
    assert chk.outcome == PROVEN


def test_euler_reduction() -> None:
    chk = S.check_euler_reduction()
    _assert_well_formed(chk, "euler_reduction")
    assert chk.outcome == PROVEN


def test_h_prime_t_bound_is_not_proven() -> None:
    # Not proven: K(u) < (1-u)^(-1/2) exactly, so (1/u)(1-K) > t(u) everywhere (a printed
    # inequality of the proof of Prop. 1 with the wrong direction).
    chk = S.check_h_prime_t_bound()
    _assert_well_formed(chk, "h_prime_t_bound")
    assert chk.outcome == NOT_PROVEN
    assert "counter-example" in chk.details
    assert "Reverse inequality: proven" in chk.details


def test_theorem1_upper_bound_is_not_proven() -> None:
    # Not proven: the printed exponent -pi sqrt(ab) - m/2 contradicts u_S > e^{-2pi sqrt(ab)-M}.
    chk = S.check_theorem1_upper_bound()
    _assert_well_formed(chk, "theorem1_upper_bound")
    assert chk.outcome == NOT_PROVEN
    assert "-> proven" in chk.details  # the corrected +m/2 bound is proven


def test_h1_intermediate_bound_is_not_proven() -> None:
    # Not proven: counter-example beta = 1/100, u = 1/50 (the final 2 ln(1+sqrt 2) is fine).
    chk = S.check_h1_intermediate_bound()
    _assert_well_formed(chk, "h1_intermediate_bound")
    assert chk.outcome == NOT_PROVEN
    assert "beta=1/100" in chk.details


# ---------------------------------------------------------------------------------------
# deliberately wrong variants through the same machinery
# ---------------------------------------------------------------------------------------
def test_wrong_antiderivative_not_proven() -> None:
    wrong = sp.log(sp.sqrt(x) + sp.sqrt(x - beta))  # factor 2 dropped
    chk = S.check_antiderivative(antiderivative=wrong)
    assert chk.outcome == NOT_PROVEN
    assert "exactly nonzero" in chk.details and "counter-example" in chk.details
    wrong2 = 2 * sp.log(sp.sqrt(x) + sp.sqrt(x + beta))  # sign of beta flipped
    assert S.check_antiderivative(antiderivative=wrong2).outcome != PROVEN


def test_wrong_two_branch_not_proven() -> None:
    wrong = 2 * sp.log((1 + sp.sqrt(1 - beta)) / (1 + sp.sqrt(1 + beta / u)))
    assert S.check_two_branch_identity(closed_form=wrong).outcome == NOT_PROVEN
    wrong2 = -2 * sp.log((1 + sp.sqrt(1 - beta)) / (1 + sp.sqrt(1 - beta / u)))
    assert S.check_two_branch_identity(closed_form=wrong2).outcome == NOT_PROVEN


def test_wrong_h2_majorant_not_proven() -> None:
    assert (
        S.check_h2_majorant_integral(closed_form=2 * sp.log(1 - sp.sqrt(1 - u) + 2)).outcome
        == NOT_PROVEN
    )
    assert S.check_h2_majorant_integral(bound=sp.log(2)).outcome == NOT_PROVEN


def test_wrong_h_prime_not_proven() -> None:
    wrong = 1 / u + (1 - b * u) / (sp.sqrt(u * (u + c / b)) * sp.sqrt((1 - u) * (1 + u * b / a)))
    assert S.check_h_prime_formula(h_prime=wrong).outcome == NOT_PROVEN
    wrong2 = 1 / u - (1 - b * u) / (sp.sqrt(u * (u - c / b)) * sp.sqrt((1 - u) * (1 + u * b / a)))
    assert S.check_h_prime_formula(h_prime=wrong2).outcome == NOT_PROVEN


def test_wrong_t_variants_not_proven() -> None:
    assert S.check_t_limit_and_monotone(limit_value=sp.Rational(1, 2)).outcome == NOT_PROVEN
    increasing = (1 / u) * (1 - sp.sqrt(1 - u))  # = 1/(1+sqrt(1-u)): increasing on (0,1)
    assert (
        S.check_t_limit_and_monotone(t_func=increasing, limit_value=sp.Rational(1, 2)).outcome
        == NOT_PROVEN
    )


def test_r_sign_corrected_is_proven_and_wrong_variant_not() -> None:
    q = S.q
    corrected = sp.GreaterThan(u**2 + q * u - q, 0)
    assert S.check_r_sign_equivalence(claimed_condition=corrected).outcome == PROVEN
    flipped = sp.StrictGreaterThan(u**2 - q * u - q, 0)
    chk = S.check_r_sign_equivalence(claimed_condition=flipped)
    assert chk.outcome == NOT_PROVEN
    assert "counter-example" in chk.details


def test_wrong_change_of_variables_factor_not_proven() -> None:
    assert S.check_change_of_variables(factor=sp.Integer(1)).outcome == NOT_PROVEN


def test_wrong_dzhanibekov_and_monster_not_proven() -> None:
    wrong_g = 2 * sp.log((sp.sqrt(b) + sp.sqrt(b + c)) / sp.sqrt(b))
    assert S.check_dzhanibekov_g(closed_form=wrong_g).outcome == NOT_PROVEN
    wrong_m = 2 * sp.log(sp.sqrt(1 + u / s) - sp.sqrt(u / s))
    assert S.check_monster_flip_integral(closed_form=wrong_m).outcome == NOT_PROVEN


def test_wrong_residue_and_k0_not_proven() -> None:
    assert S.check_residues_c0(residue_at_zero=sp.sqrt(a / b)).outcome == NOT_PROVEN
    assert S.check_k_series_leading_coefficient(coefficient0=1 / sp.sqrt(a)).outcome == NOT_PROVEN


def test_wrong_euler_not_proven() -> None:
    C2 = sp.cos(S.psi) ** 2
    wrong = (a - b * C2) * sp.cos(S.theta) / (1 - b * C2)
    assert S.check_euler_reduction(dpsi_dphi=wrong).outcome == NOT_PROVEN
    wrong_c = a + sp.sin(S.theta) ** 2 * (a + b * C2)
    assert S.check_euler_reduction(c_formula=wrong_c).outcome == NOT_PROVEN


def test_theorem1_corrected_exponent_is_proven() -> None:
    M = sp.Symbol("M", positive=True)
    corrected = -sp.pi * sp.sqrt(a * b) + M / 2
    assert S.check_theorem1_upper_bound(exponent=corrected).outcome == PROVEN


# ---------------------------------------------------------------------------------------
# the generic machinery: all three outcomes are reachable
# ---------------------------------------------------------------------------------------
def test_prove_equal_three_outcomes() -> None:
    assert S._prove_equal(sp.sin(x) ** 2 + sp.cos(x) ** 2, 1).outcome == PROVEN
    # Machin's formula: true, but sympy's simplify does not reduce it -> undecided, the
    # numerical agreement is only reported.
    machin = S._prove_equal(
        4 * sp.atan(sp.Rational(1, 5)) - sp.atan(sp.Rational(1, 239)), sp.pi / 4, points=[{}]
    )
    assert machin.outcome == UNDECIDED
    assert "numeric evidence only" in machin.details
    # e^(pi sqrt 163) is not an integer (differs by ~7.5e-13): a counter-example
    ram = S._prove_equal(sp.exp(sp.pi * sp.sqrt(163)), sp.Integer(640320) ** 3 + 744, points=[{}])
    assert ram.outcome == NOT_PROVEN


# ---------------------------------------------------------------------------------------
# k-series
# ---------------------------------------------------------------------------------------
def _direct_residue(av: str, bv: str, cv: str, dps: int) -> mpmath.mpc:
    """(1/2 pi i) * contour integral of omega over |x| = r, |beta| < r < min(1, |alpha|)."""
    with mpmath.workdps(dps):
        A, B, C = mpmath.mpf(av), mpmath.mpf(bv), mpmath.mpf(cv)
        al, be = -A / B, -C / B
        r = mpmath.sqrt(abs(be) * min(mpmath.mpf(1), abs(al)))
        assert abs(be) < r < min(1, abs(al))

        def f(th: mpmath.mpf) -> mpmath.mpc:
            z = r * mpmath.expj(th)
            dens = (
                (1 / B)
                * (1 - B * z)
                / (mpmath.sqrt(1 - be / z) * z * mpmath.sqrt((1 - z) * (z - al)))
            )
            return dens * 1j * z  # dz = i z dtheta

        nodes = [k * mpmath.pi / 4 for k in range(9)]
        return mpmath.quad(f, nodes) / (2j * mpmath.pi)


def test_k_series_against_direct_residue() -> None:
    dps = 30
    direct = _direct_residue("12.54", "0.06", "1e-3", dps)
    series = S.k_series("12.54", "0.06", "1e-3", n_terms=40, dps=dps)
    assert isinstance(series, mpmath.mpf)
    with mpmath.workdps(dps):
        assert abs(direct.imag) < mpmath.mpf(10) ** (-25)
        assert abs(series - direct.real) < mpmath.mpf(10) ** (-25) * abs(series)
    assert mpmath.mp.dps == 15  # global precision untouched


def test_k_series_coefficients_match_numeric_partial_sum() -> None:
    coeffs = S.k_series_coefficients(6)
    assert len(coeffs) == 6
    assert sp.simplify(coeffs[0] - 1 / sp.sqrt(a * b)) == 0
    av, bv, cv = sp.Rational(1254, 100), sp.Rational(6, 100), sp.Rational(1, 1000)
    bet = -cv / bv
    exact = sum(cf.subs({a: av, b: bv}) * bet**n for n, cf in enumerate(coeffs))
    num = S.k_series("12.54", "0.06", "1e-3", n_terms=6, dps=40)
    with mpmath.workdps(40):
        assert abs(mpmath.mpf(sp.N(exact, 45)) - num) < mpmath.mpf(10) ** (-35)


def test_k_series_rejects_no_annulus() -> None:
    with pytest.raises(ValueError):
        S.k_series(1, 0.5, 0.6, 10)  # |beta| = 1.2 >= 1


# ---------------------------------------------------------------------------------------
# run_all
# ---------------------------------------------------------------------------------------
def test_run_all_fast_and_pinned() -> None:
    t0 = time.perf_counter()
    results = S.run_all()
    elapsed = time.perf_counter() - t0
    assert elapsed < 20.0
    assert [r.name for r in results] == list(S.ALL_CHECKS)
    for r in results:
        assert r.outcome == EXPECTED[r.name], (r.name, r.details)

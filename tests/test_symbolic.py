"""The generic sympy prover (riemann_tre.symbolic.prover), the k-series (symbolic.series), the
sympy curve (symbolic.curve), and the paper's symbolic claims built on them (paper_checks.symbolic).

Every claim is pinned to the outcome sympy actually reaches.  Outcomes other than "proven"
are explained next to the test.  Deliberately wrong variants are pushed through the same
checker (the checks take the claimed expression as an argument) and must not be "proven".
"""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp

import paper_checks.symbolic as S
from paper_checks.symbolic._common import TWO_BRANCH_PRINTED, VERDICT_OF, psi, theta
from paper_checks.symbolic.main_text import residues_c0
from riemann_tre.claims import Verdict
from riemann_tre.integrals.kernel import kernel_integral_formula
from riemann_tre.symbolic import prover as P
from riemann_tre.symbolic.curve import ALPHA, a, b, beta, c, omega_density, u, x
from riemann_tre.symbolic.prover import NOT_PROVEN, OUTCOMES, PROVEN, UNDECIDED, q, s
from riemann_tre.symbolic.series import k_series, k_series_coefficients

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
    "monster_change_of_variables": PROVEN,
    "monster_flip_integral": PROVEN,
    "residues_c0": PROVEN,
    "k_series_leading_coefficient": PROVEN,
    "delta_tilde_zero": PROVEN,
    "euler_reduction": PROVEN,
    "reduced_phase_space_saddles": PROVEN,
    # extra checks of statements of the paper found to be wrong:
    # (1/u)(1-K(u)) <= t(u) holds in the reverse direction, strictly, for all 0<u<1
    "h_prime_t_bound": NOT_PROVEN,
    # Th. 1 prints exp(-pi sqrt(ab) - m/2); Prop. 1 gives exp(-pi sqrt(ab) + m/2)
    "theorem1_upper_bound": NOT_PROVEN,
    # the intermediate bound 2 ln((1+sqrt(1+|b|))/(1+sqrt(1-|b|))) fails e.g. beta=1/100
    "h1_intermediate_bound": NOT_PROVEN,
    # the Lemma's disc |v| < sqrt|beta| contains the branch point v = 1 when c > b
    "lemma_k_holomorphic": NOT_PROVEN,
}


class _Chk:
    """A symbolic verdict seen through the prover's words."""

    def __init__(self, v: Verdict) -> None:
        self.verdict = v
        self.name = v.evidence["name"]
        self.outcome = v.evidence["outcome"]
        self.details = v.details
        self.statement = v.printed
        self.expression = v.evidence["expression"]


def _run(func, **kw) -> _Chk:
    return _Chk(func(**kw))


def _assert_well_formed(chk: _Chk, name: str) -> None:
    assert isinstance(chk.verdict, Verdict)
    assert chk.name == name
    assert chk.outcome in OUTCOMES
    assert chk.verdict.verdict == VERDICT_OF[chk.outcome]
    assert chk.verdict.computed == f"sympy: {chk.outcome}"
    assert chk.statement and chk.details and chk.expression


def test_registry_matches_expectations() -> None:
    assert set(S.SYMBOLIC_CLAIMS) == set(EXPECTED)


def test_antiderivative() -> None:
    chk = _run(S.check_antiderivative)
    _assert_well_formed(chk, "antiderivative")
    assert chk.outcome == PROVEN


def test_two_branch_identity() -> None:
    chk = _run(S.check_two_branch_identity)
    _assert_well_formed(chk, "two_branch_identity")
    assert chk.outcome == PROVEN


def test_h2_majorant_integral() -> None:
    chk = _run(S.check_h2_majorant_integral)
    _assert_well_formed(chk, "h2_majorant_integral")
    assert chk.outcome == PROVEN


def test_h_prime_formula() -> None:
    chk = _run(S.check_h_prime_formula)
    _assert_well_formed(chk, "h_prime_formula")
    assert chk.outcome == PROVEN


def test_t_limit_and_monotone() -> None:
    chk = _run(S.check_t_limit_and_monotone)
    _assert_well_formed(chk, "t_limit_and_monotone")
    assert chk.outcome == PROVEN


def test_r_sign_equivalence_as_printed_is_not_proven() -> None:
    # Not proven: at u* = (sqrt(q^2+4q)-q)/2 in (0,1), r(u*) = 0 <= 0 but u*^2+qu*-q = 0,
    # so the printed strict '> 0' fails; the factorisation and the corrected statement are
    # established exactly (see details).
    chk = _run(S.check_r_sign_equivalence)
    _assert_well_formed(chk, "r_sign_equivalence")
    assert chk.outcome == NOT_PROVEN
    assert "Corrected statement" in chk.details
    assert ">= 0" in chk.details


def test_change_of_variables() -> None:
    chk = _run(S.check_change_of_variables)
    _assert_well_formed(chk, "change_of_variables")
    assert chk.outcome == PROVEN


def test_dzhanibekov_g() -> None:
    chk = _run(S.check_dzhanibekov_g)
    _assert_well_formed(chk, "dzhanibekov_g")
    assert chk.outcome == PROVEN


def test_monster_flip_integral() -> None:
    chk = _run(S.check_monster_flip_integral)
    _assert_well_formed(chk, "monster_flip_integral")
    assert chk.outcome == PROVEN


def test_residues_c0() -> None:
    chk = _run(S.check_residues_c0)
    _assert_well_formed(chk, "residues_c0")
    assert chk.outcome == PROVEN
    res = residues_c0()
    assert sp.simplify(res["x=0, y>0"] - 1 / sp.sqrt(a * b)) == 0
    assert res["x=inf, y~+ix"] == -sp.I
    assert res["x=inf, y~-ix"] == sp.I


def test_k_series_leading_coefficient() -> None:
    chk = _run(S.check_k_series_leading_coefficient)
    _assert_well_formed(chk, "k_series_leading_coefficient")
    assert chk.outcome == PROVEN


def test_lemma_k_holomorphic_fails_beyond_c_equal_b() -> None:
    chk = _run(S.check_lemma_k_holomorphic)
    _assert_well_formed(chk, "lemma_k_holomorphic")
    assert chk.outcome == NOT_PROVEN
    assert "[proven] d/dv F(v^2)" in chk.details and "a = 3, b = 1/2, c = 1" in chk.details


def test_delta_tilde_zero_is_proven() -> None:
    chk = _run(S.check_delta_tilde_zero)
    _assert_well_formed(chk, "delta_tilde_zero")
    assert chk.outcome == PROVEN


def test_k_prime_is_the_derivative_of_the_library_F() -> None:
    """K'(v) = d/dv F(v^2) of the Lemma's proof, against a numerical derivative of the
    library's incomplete integral (Carlson in Arb: another route than the sympy identity)
    inside the Lemma's disc (c > 0, u = v^2 < |beta|); and |K'| ~ (1 - v)^(-1/2) at the
    counterexample's v -> 1."""
    import mpmath

    from paper_checks.symbolic.sup3 import K_PRIME
    from riemann_tre import Parameters
    from riemann_tre.integrals.carlson import F
    from riemann_tre.symbolic.prover import v as vs

    for (aa, bb, cc), vv in ((("12.54", "0.06", "0.01"), "0.3"),
                             (("2.92", "0.097", "0.05"), "0.5")):
        p = Parameters(aa, bb, cc)
        with mpmath.workdps(50):
            h, t = mpmath.mpf("1e-12"), mpmath.mpf(vv)  # central difference: error O(h^2)
            num = (F(p, (t + h) ** 2, dps=45).value - F(p, (t - h) ** 2, dps=45).value) / (2 * h)
            k = K_PRIME.subs({a: sp.Rational(aa), b: sp.Rational(bb), c: sp.Rational(cc),
                              vs: sp.Rational(vv)})
            assert abs(num - mpmath.mpf(sp.N(k, 30))) < mpmath.mpf("1e-20")
    bad = {a: 3, b: sp.Rational(1, 2), c: 1}
    growth = [abs(sp.N(K_PRIME.subs(bad).subs(vs, 1 - sp.Rational(1, 10**k)), 20))
              * sp.sqrt(sp.Rational(1, 10**k)) for k in (4, 8)]
    assert abs(growth[0] / growth[1] - 1) < 1e-3  # sqrt(1 - v) K'(v) tends to a constant


def test_euler_reduction() -> None:
    chk = _run(S.check_euler_reduction)
    _assert_well_formed(chk, "euler_reduction")
    assert chk.outcome == PROVEN


def test_h_prime_t_bound_is_not_proven() -> None:
    # Not proven: K(u) < (1-u)^(-1/2) exactly, so (1/u)(1-K) > t(u) everywhere (a printed
    # inequality of the proof of Prop. 1 with the wrong direction).
    chk = _run(S.check_h_prime_t_bound)
    _assert_well_formed(chk, "h_prime_t_bound")
    assert chk.outcome == NOT_PROVEN
    assert "counter-example" in chk.details
    assert "Reverse inequality: proven" in chk.details


def test_theorem1_upper_bound_is_not_proven() -> None:
    # Not proven: the printed exponent -pi sqrt(ab) - m/2 contradicts u_S > e^{-2pi sqrt(ab)-M}.
    chk = _run(S.check_theorem1_upper_bound)
    _assert_well_formed(chk, "theorem1_upper_bound")
    assert chk.outcome == NOT_PROVEN
    assert "-> proven" in chk.details  # the corrected +m/2 bound is proven


def test_h1_intermediate_bound_is_not_proven() -> None:
    # Not proven: counter-example beta = 1/100, u = 1/50 (the final 2 ln(1+sqrt 2) is fine).
    chk = _run(S.check_h1_intermediate_bound)
    _assert_well_formed(chk, "h1_intermediate_bound")
    assert chk.outcome == NOT_PROVEN
    assert "beta=1/100" in chk.details


# ---------------------------------------------------------------------------------------
# deliberately wrong variants through the same machinery
# ---------------------------------------------------------------------------------------
def test_wrong_antiderivative_not_proven() -> None:
    wrong = sp.log(sp.sqrt(x) + sp.sqrt(x - beta))  # factor 2 dropped
    chk = _run(S.check_antiderivative, antiderivative=wrong)
    assert chk.outcome == NOT_PROVEN
    assert "exactly nonzero" in chk.details and "counter-example" in chk.details
    wrong2 = 2 * sp.log(sp.sqrt(x) + sp.sqrt(x + beta))  # sign of beta flipped
    assert _run(S.check_antiderivative, antiderivative=wrong2).outcome != PROVEN


def test_wrong_two_branch_not_proven() -> None:
    wrong = 2 * sp.log((1 + sp.sqrt(1 - beta)) / (1 + sp.sqrt(1 + beta / u)))
    assert _run(S.check_two_branch_identity, closed_form=wrong).outcome == NOT_PROVEN
    wrong2 = -2 * sp.log((1 + sp.sqrt(1 - beta)) / (1 + sp.sqrt(1 - beta / u)))
    assert _run(S.check_two_branch_identity, closed_form=wrong2).outcome == NOT_PROVEN


def test_wrong_h2_majorant_not_proven() -> None:
    assert (
        _run(S.check_h2_majorant_integral, closed_form=2 * sp.log(1 - sp.sqrt(1 - u) + 2)).outcome
        == NOT_PROVEN
    )
    assert _run(S.check_h2_majorant_integral, bound=sp.log(2)).outcome == NOT_PROVEN


def test_wrong_h_prime_not_proven() -> None:
    wrong = 1 / u + (1 - b * u) / (sp.sqrt(u * (u + c / b)) * sp.sqrt((1 - u) * (1 + u * b / a)))
    assert _run(S.check_h_prime_formula, h_prime=wrong).outcome == NOT_PROVEN
    wrong2 = 1 / u - (1 - b * u) / (sp.sqrt(u * (u - c / b)) * sp.sqrt((1 - u) * (1 + u * b / a)))
    assert _run(S.check_h_prime_formula, h_prime=wrong2).outcome == NOT_PROVEN


def test_wrong_t_variants_not_proven() -> None:
    assert _run(S.check_t_limit_and_monotone, limit_value=sp.Rational(1, 2)).outcome == NOT_PROVEN
    increasing = (1 / u) * (1 - sp.sqrt(1 - u))  # = 1/(1+sqrt(1-u)): increasing on (0,1)
    assert (
        _run(S.check_t_limit_and_monotone, t_func=increasing, limit_value=sp.Rational(1, 2)).outcome
        == NOT_PROVEN
    )


def test_r_sign_corrected_is_proven_and_wrong_variant_not() -> None:
    corrected = sp.GreaterThan(u**2 + q * u - q, 0)
    assert _run(S.check_r_sign_equivalence, claimed_condition=corrected).outcome == PROVEN
    flipped = sp.StrictGreaterThan(u**2 - q * u - q, 0)
    chk = _run(S.check_r_sign_equivalence, claimed_condition=flipped)
    assert chk.outcome == NOT_PROVEN
    assert "counter-example" in chk.details


def test_wrong_change_of_variables_factor_not_proven() -> None:
    assert _run(S.check_change_of_variables, factor=sp.Integer(1)).outcome == NOT_PROVEN


def test_wrong_dzhanibekov_and_monster_not_proven() -> None:
    wrong_g = 2 * sp.log((sp.sqrt(b) + sp.sqrt(b + c)) / sp.sqrt(b))
    assert _run(S.check_dzhanibekov_g, closed_form=wrong_g).outcome == NOT_PROVEN
    wrong_m = 2 * sp.log(sp.sqrt(1 + u / s) - sp.sqrt(u / s))
    assert _run(S.check_monster_flip_integral, closed_form=wrong_m).outcome == NOT_PROVEN


def test_wrong_residue_and_k0_not_proven() -> None:
    assert _run(S.check_residues_c0, residue_at_zero=sp.sqrt(a / b)).outcome == NOT_PROVEN
    wrong_k0 = _run(S.check_k_series_leading_coefficient, coefficient0=1 / sp.sqrt(a))
    assert wrong_k0.outcome == NOT_PROVEN


def test_wrong_euler_not_proven() -> None:
    C2 = sp.cos(psi) ** 2
    wrong = (a - b * C2) * sp.cos(theta) / (1 - b * C2)
    assert _run(S.check_euler_reduction, dpsi_dphi=wrong).outcome == NOT_PROVEN
    wrong_c = a + sp.sin(theta) ** 2 * (a + b * C2)
    assert _run(S.check_euler_reduction, c_formula=wrong_c).outcome == NOT_PROVEN


def test_theorem1_corrected_exponent_is_proven() -> None:
    M = sp.Symbol("M", positive=True)
    corrected = -sp.pi * sp.sqrt(a * b) + M / 2
    assert _run(S.check_theorem1_upper_bound, exponent=corrected).outcome == PROVEN


# ---------------------------------------------------------------------------------------
# the generic machinery: all three outcomes are reachable
# ---------------------------------------------------------------------------------------
def test_prove_equal_three_outcomes() -> None:
    assert P.prove_equal(sp.sin(x) ** 2 + sp.cos(x) ** 2, 1).outcome == PROVEN
    # Machin's formula: true, but sympy's simplify does not reduce it -> undecided, the
    # numerical agreement is only reported.
    machin = P.prove_equal(
        4 * sp.atan(sp.Rational(1, 5)) - sp.atan(sp.Rational(1, 239)), sp.pi / 4, points=[{}]
    )
    assert machin.outcome == UNDECIDED
    assert "numeric evidence only" in machin.details
    # e^(pi sqrt 163) is not an integer (differs by ~7.5e-13): a counter-example
    ram = P.prove_equal(sp.exp(sp.pi * sp.sqrt(163)), sp.Integer(640320) ** 3 + 744, points=[{}])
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
    series = k_series("12.54", "0.06", "1e-3", n_terms=40, dps=dps)
    assert isinstance(series, mpmath.mpf)
    with mpmath.workdps(dps):
        assert abs(direct.imag) < mpmath.mpf(10) ** (-25)
        assert abs(series - direct.real) < mpmath.mpf(10) ** (-25) * abs(series)
    assert mpmath.mp.dps == 15  # global precision untouched


def test_k_series_coefficients_match_numeric_partial_sum() -> None:
    coeffs = k_series_coefficients(6)
    assert len(coeffs) == 6
    assert sp.simplify(coeffs[0] - 1 / sp.sqrt(a * b)) == 0
    av, bv, cv = sp.Rational(1254, 100), sp.Rational(6, 100), sp.Rational(1, 1000)
    bet = -cv / bv
    exact = sum(cf.subs({a: av, b: bv}) * bet**n for n, cf in enumerate(coeffs))
    num = k_series("12.54", "0.06", "1e-3", n_terms=6, dps=40)
    with mpmath.workdps(40):
        assert abs(mpmath.mpf(sp.N(exact, 45)) - num) < mpmath.mpf(10) ** (-35)


def test_k_series_rejects_no_annulus() -> None:
    with pytest.raises(ValueError):
        k_series(1, 0.5, 0.6, 10)  # |beta| = 1.2 >= 1


# ---------------------------------------------------------------------------------------
# run_all
# ---------------------------------------------------------------------------------------
def test_run_all_in_registry_order_and_pinned() -> None:
    results = [_Chk(v) for v in S.run_all()]
    assert [r.name for r in results] == list(S.SYMBOLIC_CLAIMS)
    for r in results:
        assert r.outcome == EXPECTED[r.name], (r.name, r.details)


# ---------------------------------------------------------------------------------------
# the sympy curve, the kernel formula and the split between library and paper
# ---------------------------------------------------------------------------------------
def test_sympy_curve_and_omega_are_the_numeric_ones() -> None:
    """symbolic.curve's P(x) and omega density against the library's numeric quartic and
    omega (independent code, mpmath at 40 digits), both signs of c."""
    from riemann_tre import Parameters
    from riemann_tre.geometry.curve import quartic as quartic_numeric
    from riemann_tre.symbolic.curve import quartic

    for cv in ("-0.001", "0.002"):
        vals = {a: sp.Rational("12.54"), b: sp.Rational("0.06"), c: sp.Rational(cv),
                x: sp.Rational(3, 10)}
        pn = Parameters("12.54", "0.06", cv)
        with mpmath.workdps(40):
            P_num = quartic_numeric(pn, mpmath.mpf("0.3"))
            dens_num = (1 - mpmath.mpf("0.06") * mpmath.mpf("0.3")) / (
                mpmath.mpf("0.06") * mpmath.sqrt(P_num))
            assert abs(mpmath.mpf(str(sp.N(quartic().subs(vals), 45))) - P_num) < 1e-35
            dens = mpmath.mpf(str(sp.N(omega_density(x).subs(vals), 45)))
            assert abs(dens - dens_num) < mpmath.mpf(10) ** -35 * abs(dens_num)
    assert ALPHA == -a / b


def test_library_kernel_is_the_proven_printed_formula() -> None:
    """integrals.kernel, evaluated with sympy's sqrt and log, is exactly the printed closed form
    that check_two_branch_identity proves: the numbers of hfunction/roots/tre rest on a proof."""
    lib = kernel_integral_formula(beta, u, sqrt=sp.sqrt, log=sp.log)
    assert sp.simplify(lib - TWO_BRANCH_PRINTED) == 0 and lib == TWO_BRANCH_PRINTED
    assert _run(S.check_two_branch_identity, closed_form=lib).outcome == PROVEN


def test_brief_is_what_a_registered_claim_reports() -> None:
    """A registered claim reports a symbolic verdict without statement and expression, with its
    details cut at 1500 characters (the text of riemann-tre check)."""
    v = S.check_residues_c0()
    assert len(v.details) > 1500
    r = S.brief(v)
    assert (r.verdict, r.computed, r.tolerance) == ("proved", "sympy: proven", "exact (symbolic)")
    assert r.details == v.details[:1500] and r.printed is None and r.evidence == {}


def test_prover_decides_signs_and_limits() -> None:
    z = P.z
    assert P.prove_sign(1 + z**2, ">0").outcome == PROVEN
    assert P.prove_sign(z - 1, ">0", points=[{z: 0}]).outcome == NOT_PROVEN
    assert P.prove_sign(sp.sin(z), ">=0", points=[{z: 1}]).outcome == UNDECIDED
    assert P.prove_limit(sp.sin(z) / z, z, 0, "+", 1).outcome == PROVEN
    assert P.prove_limit(sp.sin(z) / z, z, 0, "+", 2).outcome == NOT_PROVEN
    pr = P.combine([P.prove_equal(z, z), P.prove_sign(sp.sin(z), ">=0")], notes="n")
    assert pr.outcome == UNDECIDED and pr.details.endswith("\nn")


def test_the_library_knows_no_paper_statement() -> None:
    """The generic prover, the series and the curve carry no claim (the paper's are in
    paper_checks.symbolic)."""
    import riemann_tre.symbolic.curve as curve
    import riemann_tre.symbolic.series as series

    for mod in (P, series, curve):
        assert not [n for n in vars(mod) if n.startswith("check_") or n == "ALL_CHECKS"]

"""The fast paths give the digits of the reference paths (issue 6, "Speed at the limit").

* the cached Arb parameters and the float pre-check of the domain (``elliptic``) change nothing;
* the fast certified root finder (double start, Halley ladder, Taylor-model interval Newton
  certificate) against the original iteration, kept as ``roots._solve_reference``: same
  digits, same error, a bracket that holds the root; and that it is the fast path that ran;
* ``tre.twist_defect`` and ``monster.monster_flip`` against their reference paths, with and
  without scipy for the double-precision start, down to answers far below the double range;
* ``paper_checks.formulas.paper_bounds`` (in Arb) against the printed formulas in mpmath;
* the vectorised double-precision ``delta_phi_double`` and ``twist_defect_double`` against
  the arbitrary-precision functions (about 1e-12 relative);
* the command line imports no numpy, scipy, sympy or matplotlib for ``F`` and ``twist``.

No timing is asserted here: ``benchmarks/suite.py`` says how fast.
"""

from __future__ import annotations

import math
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import flint
import mpmath
import numpy as np
import pytest
from helpers import agree, rel_diff

from riemann_tre import DomainError, NoSolutionError, ParameterError, Parameters
from riemann_tre.core import numbers as N
from riemann_tre.core.precision import working_dps, working_prec
from riemann_tre.effects import monster as MO
from riemann_tre.effects import tre as T
from riemann_tre.effects.deltaphi import check_eps, delta_phi
from riemann_tre.effects.tre import twist_defect, twist_defect_double
from riemann_tre.integrals import carlson as E
from riemann_tre.integrals import gfunction as G_
from riemann_tre.integrals import roots as R
from riemann_tre.integrals.carlson import BETA, F, delta_phi_double

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def reference_only(monkeypatch):
    """Inside the test, ``solve_F`` runs the original iteration only (the references below
    must not use the fast path they check)."""
    monkeypatch.setattr(R, "solve_F_fast", lambda *args, **kwargs: None)


# --- elliptic: caches and the domain pre-check ------------------------------------------------
def _F_uncached(p: Parameters, u: str) -> flint.arb:
    """Eq. F-carlson written out from fresh balls (what F_arb did before the cache)."""
    a, b, c = N.to_arb(p.a_in), N.to_arb(p.b_in), N.to_arb(p.c_in)
    alpha, beta = -a / b, -c / b
    uu = N.to_arb(u)
    one_u = 1 - uu
    q0, qa, qb = uu, (uu - alpha) / (1 - alpha), (uu - beta) / (1 - beta)
    C = (one_u / ((1 - beta) * (1 - alpha))).sqrt()
    return C * (2 * (1 - b) / b * E.rf_real(q0, qb, qa)
                + 2 * one_u / 3 * E.rj_real(q0, qb, qa, flint.arb(1)))


@pytest.mark.parametrize("dps", [15, 50, 200])
@pytest.mark.parametrize("abc", [("12.54", "0.06", "-0.001"), (Fraction(2, 3), 0.25, "1e-5"),
                                 (mpmath.mpf("2.92"), "0.0972", 0)])
def test_cached_parameters_give_bit_identical_F(abc, dps):
    p = Parameters(*abc)
    for _ in range(2):  # the second call uses the cache
        with working_dps(dps):
            got, ref = E.F_arb(p, "0.3"), _F_uncached(p, "0.3")
            assert got.mid() == ref.mid() and got.rad() == ref.rad()


def test_cache_distinguishes_precisions_and_inputs():
    p, q = Parameters("12.54", "0.06", "-0.001"), Parameters("12.54", "0.06", "-0.0010001")
    assert F(p, "0.3", dps=20).value != F(q, "0.3", dps=20).value
    lo, hi = F(p, "0.3", dps=20).value, F(p, "0.3", dps=60).value
    assert agree(lo, hi, 20) and rel_diff(lo, hi) > 0  # not the 60-digit value rounded


@pytest.mark.parametrize("u", ["0.016666666666666666666666666666666666666666666666666666666666",
                               "0.0166666666666666666666666666666666666666666666666666666666667",
                               "0.01666666666666666666666666666666667", "0.0166666", "0.0167",
                               0.016666666666666666, 1, 0, "1", "1.0000000000001", "0.99999",
                               Fraction(1, 60), Fraction(1, 59), mpmath.mpf("0.5"), "1e-400",
                               "-0.1", "nan", "0x10", "1_0", True, 2.0])
@pytest.mark.parametrize("c", ["-0.001", "0.001", "0"])
def test_domain_precheck_decides_as_the_60_digit_check(u, c):
    """The float pre-check only ever accepts; whatever it accepts, the exact check accepts."""
    p = Parameters("12.54", "0.06", c)
    info = E.domain_info(p)

    def slow() -> object:
        with mpmath.workdps(60):
            try:
                uu = N.to_mpf(u, "u")
            except ParameterError:
                return ParameterError
            ok = info.lo <= uu <= 1 and not (info.regime == "separatrix" and uu == 0)
        return None if ok else DomainError

    expected = slow()
    if E._clearly_inside(info, u):
        assert expected is None
    if expected is None:
        E.check_u(p, u)
    else:
        with pytest.raises(expected):
            E.check_u(p, u)


@pytest.mark.parametrize("eps", ["0.1", "0.12", "0.1296", 0.13, "1.5707963", "1.5708", "0",
                                 "1e-9", Fraction(1, 7), "3"])
def test_eps_precheck_only_accepts_what_the_60_digit_check_accepts(eps):
    p = Parameters("12.54", "0.06", "-0.001")  # arcsin sqrt(beta) = 0.12940...
    from riemann_tre.effects.deltaphi import _eps_clearly_inside

    with mpmath.workdps(60):
        e = N.to_mpf(eps)
        ok = bool((0 <= e <= mpmath.pi / 2) and mpmath.sin(e) ** 2 >= p.beta)
    if _eps_clearly_inside(p, eps):
        assert ok
    if ok:
        check_eps(p, eps)
    else:
        with pytest.raises(DomainError):
            check_eps(p, eps)


def test_precision_contexts_restore_on_error():
    old_mp, old_flint = mpmath.mp.prec, flint.ctx.prec
    with pytest.raises(ZeroDivisionError):
        with working_dps(200):
            assert mpmath.mp.dps == 210 and flint.ctx.prec == mpmath.mp.prec
            raise ZeroDivisionError
    with pytest.raises(ZeroDivisionError):
        with working_prec(300):
            assert mpmath.mp.prec == 300 and flint.ctx.prec == 300
            raise ZeroDivisionError
    assert (mpmath.mp.prec, flint.ctx.prec, mpmath.mp.dps) == (old_mp, old_flint, 15)


def test_complete_integrals_by_agm_enclose_arb_carlson():
    """complete_rf_rj (one AGM) against Arb's R_F(0, y, z) and R_J(0, y, z, p)."""
    rng = np.random.default_rng(19)
    for dps in (20, 80, 400):
        with working_dps(dps):
            for _ in range(25):
                y, z, p = (flint.arb(float(10 ** rng.uniform(lo, hi)))
                           for lo, hi in ((-14, 2), (-3, 2), (-3, 3)))
                got = E.complete_rf_rj(y, z, p)
                assert got is not None
                rf = flint.acb.elliptic_rf(flint.acb(0), flint.acb(y), flint.acb(z)).real
                rj = flint.acb.elliptic_rj(flint.acb(0), flint.acb(y), flint.acb(z),
                                           flint.acb(p)).real
                assert got[0].overlaps(rf) and got[1].overlaps(rj)
                ulp = flint.arb(2) ** -int(flint.ctx.prec)
                assert all(v.rad() < 10**4 * ulp * abs(v) for v in got)
            assert E.complete_rf_rj(flint.arb(0), flint.arb(1), flint.arb(1)) is None


@pytest.mark.parametrize("dps", [15, 60, 300])
@pytest.mark.parametrize("abc", [("12.54", "0.06", "-0.001"), ("2.92", "0.0972", "0.01"),
                                 ("20", "0.5", "-1e-12"), ("12.54", "0.06", "0")])
def test_complete_closed_forms_agree_with_carlson(abc, dps):
    """S, F(beta) and F(0) (complete: AGM) against Carlson's duplication (Arb)."""
    p = Parameters(*abc)
    k_reg = E.regime(p)
    with working_dps(dps):
        k = E.carlson_constants(p)
        zero, one = flint.arb(0), flint.arb(1)
        r1, r2 = (k.beta, zero) if k_reg == "rotating" else (zero, k.beta)
        D = ((1 - r2) * (r2 - k.alpha)).sqrt()
        pa, p1 = (r1 - k.alpha) / (r2 - k.alpha), (1 - r1) / (1 - r2)
        S = (2 * (1 - k.b * r2) / (k.b * D) * E.rf_real(zero, pa, p1)
             + 2 * (r2 - r1) / (3 * D) * E.rj_real(zero, pa, p1, one))
        assert E.gap_half_period_arb(p).overlaps(S)
        if k_reg != "separatrix":
            u = k.beta if k_reg == "oscillating" else zero
            qb = zero if k_reg == "oscillating" else (u - k.beta) / k.one_beta
            qa = (u - k.alpha) / k.one_alpha
            Fc = (((1 - u) / k.prod).sqrt()
                  * (k.k1 * E.rf_real(u, qb, qa) + 2 * (1 - u) / 3 * E.rj_real(u, qb, qa, one)))
            got = E.F_arb(p, BETA if k_reg == "oscillating" else 0)
            assert got.overlaps(Fc)
            assert got.rad() <= 4 * Fc.rad() + abs(Fc) * flint.arb(2) ** (8 - int(flint.ctx.prec))


# --- the certified root finder -------------------------------------------------------------------
ROOT_CASES = [  # (a, b, c, lo, hi, variable, y)
    ("20", "0.5", "-1e-12", "1e-11", "1", "log", "2pi"),
    ("12.54", "0.06", "-0.001", "0.0166666666666667", "1", "log", "2pi"),
    ("20000", "0.5", "0", "1e-600", "1", "log", "2pi"),  # u ~ 1e-273: asymptotic start
    ("2.92", "0.0972", "0.01", "0", "0.10288065843621399", "sqrt", "2pi"),  # below |beta|
    ("12.54", "0.06", "-0.001", "0.0166666666666667", "1", "log", "1.5"),
    ("0.1", "0.5", "0.001", "0.0020000000000001", "1", "log", "0.3"),
]


def _y(spec: str) -> object:
    return (lambda: 2 * flint.arb.pi()) if spec == "2pi" else spec


@pytest.mark.parametrize("dps", [15, 50, 120, 400])
@pytest.mark.parametrize("case", ROOT_CASES, ids=lambda c: "-".join(c[:3] + (c[5],)))
def test_fast_root_finder_agrees_with_the_reference(case, dps):
    a, b, c, lo, hi, var, y = case
    p = Parameters(a, b, c)
    fast = R.solve_F_fast(p, _y(y), lo, hi, var, dps)
    assert fast is not None, "the fast path deferred"
    ref = R._solve_reference(p, _y(y), lo, hi, var, dps)
    assert agree(fast.u.value, ref.u.value, dps + 1)
    assert agree(fast.u.error, ref.u.error, 12)  # the same error: |u| 10**-(dps+2)
    assert fast.u.rigorous and fast.u.method == ref.u.method
    lo_b, hi_b = fast.bracket
    assert lo_b < ref.u.value < hi_b
    # the bracket holds the root: F - y changes sign across it (at a higher precision)
    with working_dps(dps + 20):
        yb = _y(y)() if callable(_y(y)) else N.to_arb(y)
        assert E.F_arb(p, lo_b) - yb > 0 > E.F_arb(p, hi_b) - yb


def test_solve_F_uses_the_fast_path_and_raises_without_a_root():
    p = Parameters("12.54", "0.06", "-0.001")
    r = R.solve_F(p, "2", "0.0166666666666667", "1", "log", dps=30)
    assert r.iterations < 10
    with pytest.raises(NoSolutionError):
        R.solve_F(p, "100", "0.0166666666666667", "1", "log", dps=30)
    with pytest.raises(ValueError):
        R.solve_F(p, "2", "0.1", "1", "cube", dps=30)


TWIST_CASES = [
    ("20", "0.5", "-1e-12"), ("12.54", "0.06", "-0.001"), ("12.54", "0.06", "0.001"),
    ("2.92", "0.0972", "0.01"), ("1.0", "0.06", "0.05"), ("20000", "0.5", "0"),
    ("20000", "0.5", "-1e-290"), ("20000", "0.5", "1e-290"), ("80000", "0.5", "0"),
    ("0.1", "0.5", "1e-9"), ("8.82", "0.078", "0"),
]


@pytest.mark.parametrize("dps", [15, 60, 300])
@pytest.mark.parametrize("abc", TWIST_CASES, ids="-".join)
def test_twist_fast_path_agrees_with_the_reference(abc, dps, reference_only):
    p = Parameters(*abc)
    fast = T._twist_fast(p, dps)
    assert fast is not None
    root, region = fast
    ref, ref_region = T._twist_reference(p, dps)
    assert region == ref_region
    assert agree(root.u.value, ref.u.value, dps + 1)
    assert agree(root.u.error, ref.u.error, 12)


@pytest.mark.parametrize("abc", [("1", "0.5", "0.4"), ("3000", "0.5", "1e-40"),
                                 ("3000", "0.5", "-1e-40")], ids="-".join)
def test_no_twist_is_still_the_reference_error(abc):
    p = Parameters(*abc)
    assert T._twist_fast(p, 30) is None
    with pytest.raises(NoSolutionError, match="no symmetric twist"):
        twist_defect(p)


@pytest.mark.parametrize("abc", [("20", "0.5", "-1e-12"), ("2.92", "0.0972", "0.01"),
                                 ("20000", "0.5", "0")], ids="-".join)
def test_twist_without_scipy_gives_the_same_digits(abc, monkeypatch):
    """The command line does not import scipy: the double start then comes from Arb at 53
    bits, and the certified answer is the same."""
    p = Parameters(*abc)
    with_scipy = twist_defect(p, dps=80)
    monkeypatch.setitem(sys.modules, "scipy.special", None)
    G = G_.DoubleG(p, 2 * math.pi, "log")
    assert G._rf is None
    without = twist_defect(p, dps=80)
    assert agree(with_scipy.epsilon.value, without.epsilon.value, 81)
    assert with_scipy.region == without.region


@pytest.mark.parametrize("dps", [15, 60, 250])
@pytest.mark.parametrize("abc", [("8.82", "0.078", "1e-3"), ("12.65", "0.0012", "1e-6"),
                                 ("8.82", "0.078", "-1e-3"), ("2.92", "0.0972", "0.01")],
                         ids="-".join)
def test_monster_fast_path_agrees_with_the_reference(abc, dps, reference_only):
    p = Parameters(*abc)
    fast = MO._monster_fast(p, dps)
    assert fast is not None
    ref = MO._monster_reference(p, dps)
    assert fast[1] == ref[1]
    assert agree(fast[0].u.value, ref[0].u.value, dps + 1)
    assert agree(fast[0].u.error, ref[0].u.error, 12)


def _paper_bounds_mpmath(p: Parameters, u: object, eps: object, u0: object) -> dict:
    """The bounds as they were computed before (mpmath, the printed formulas)."""
    sab = p.sqrt_ab
    absc_b = abs(p.c) / p.b
    def M_mp(v: object) -> object:  # the printed closed form, in mpmath
        return 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(1 - N.to_mpf(v)) + 2 * mpmath.log(2)

    m_half, Mu0 = M_mp("0.5"), M_mp(u0)
    return {
        "theorem1_hypothesis": p.b * mpmath.exp(-2 * mpmath.pi * sab - m_half),
        "theorem1_lower": mpmath.asin(mpmath.sqrt(absc_b)),
        "theorem1_upper": mpmath.asin(mpmath.exp(-mpmath.pi * sab - m_half / 2)),
        "proposition1_hypothesis": p.b * mpmath.exp(-2 * mpmath.pi * sab - Mu0),
        "proposition1_lower": absc_b,
        "proposition1_upper": mpmath.exp(-2 * mpmath.pi * sab + Mu0),
        "proposition1_interval": mpmath.mpmathify(u0),
    }


@pytest.mark.parametrize("u0", ["0.5", "0.3", Fraction(1, 4)])
@pytest.mark.parametrize("dps", [15, 80])
def test_paper_bounds_in_arb_match_the_printed_formulas(u0, dps):
    p = Parameters("20", "0.5", "-1e-12")
    from paper_checks.formulas import paper_bounds

    s = twist_defect(p, dps=dps)
    bounds = paper_bounds(p, s.u.value, s.epsilon.value, u0, dps=dps)
    with working_dps(dps):
        ref = _paper_bounds_mpmath(p, s.u.value, s.epsilon.value, u0)
        for key, bound in ref.items():
            assert agree(bounds[key].bound, bound, dps + 5), key
        hyp = bounds.theorem1_hypothesis
        assert hyp.holds == (abs(p.c) < hyp.bound)
        assert bounds["proposition1_lower"].holds == (abs(p.c) / p.b < s.u.value)
    assert list(bounds) == list(ref)  # the mapping keeps the paper's order


def test_M_at_each_precision_bounds_its_error():
    """M(1/2) = 2 sqrt2 asinh(1) + 2 ln 2 (closed form); the Arb cache is per precision, so a
    call at 80 digits after one at 40 is not served the 40-digit ball."""
    a, b = T.M("0.5", dps=40), T.M("0.5", dps=80)
    with mpmath.workdps(100):
        ref = 2 * mpmath.sqrt(2) * mpmath.asinh(1) + 2 * mpmath.log(2)
        assert abs(b.value - ref) <= b.error < mpmath.mpf(10) ** -80
        assert abs(a.value - ref) <= a.error < mpmath.mpf(10) ** -40
    assert a.error > b.error


# --- vectorised double precision ---------------------------------------------------------------
def test_delta_phi_double_matches_arbitrary_precision():
    a, b = 12.54, 0.06
    for c in (-1e-3, 1e-3, 0.0):
        eps = np.array([1e-6, 0.01, 0.2, 0.7, 1.5, 1.5707963267948966])
        if c < 0:
            eps = np.arcsin(np.sqrt(-c / b)) + np.array([1e-9, 1e-3, 0.1, 0.5, 1.0, 1.3])
        got = delta_phi_double(a, b, c, eps)
        for e, g in zip(eps, got):
            ref = float(delta_phi(Parameters(a, b, c), float(e), dps=25).value)
            assert abs(g - ref) <= 1e-12 * abs(ref) + 1e-14, (c, e)


def test_delta_phi_double_is_nan_outside_the_domain():
    got = delta_phi_double(12.54, 0.06, [-1e-3, 0.0, 1e-3, 1e-3], [0.1, 0.0, -0.1, 1.6])
    assert np.isnan(got).all()
    assert math.isfinite(delta_phi_double(12.54, 0.06, 1e-3, 0.0))  # rotating: u = 0 is fine
    assert np.ndim(delta_phi_double(12.54, 0.06, 1e-3, 0.2)) == 0


def _double_cases() -> list[tuple[float, float, float]]:
    rng = np.random.default_rng(6)
    out = [(20.0, 0.5, -1e-12), (12.54, 0.06, -1e-3), (12.54, 0.06, 1e-3), (2.92, 0.0972, 0.01),
           (1.0, 0.06, 0.05), (20000.0, 0.5, 0.0), (40000.0, 0.5, 0.0), (20000.0, 0.5, 1e-290),
           (20000.0, 0.5, -1e-290), (0.1, 0.5, 1e-9), (12.65, 0.0012, 1e-6), (8.82, 0.078, 0.0),
           (1.0, 0.5, 0.4), (3000.0, 0.5, 1e-40)]
    for _ in range(20):
        b = float(rng.uniform(0.01, 0.9))
        out.append((float(rng.uniform(0.05, 200)), b,
                    float(b * 10 ** rng.uniform(-14, -0.5) * rng.choice([-1, 1]))))
    return out


def test_twist_defect_double_matches_arbitrary_precision():
    cases = _double_cases()
    a, b, c = (np.array(x) for x in zip(*cases))
    got = twist_defect_double(a, b, c)
    assert got.shape == a.shape
    n_roots = 0
    for (ai, bi, ci), g in zip(cases, got):
        try:
            ref = twist_defect(Parameters(ai, bi, ci), dps=25).epsilon.value
        except NoSolutionError:
            assert np.isnan(g), (ai, bi, ci)
            continue
        n_roots += 1
        tol = 1e-12 * max(1.0, math.sqrt(ai * bi) / 10)
        assert abs(g - float(ref)) <= tol * float(ref), (ai, bi, ci, g, ref)
    assert n_roots >= 15


def test_twist_defect_double_broadcasts_and_rejects_bad_parameters():
    got = twist_defect_double(12.54, 0.06, np.array([[-1e-3, 1e-3], [0.5, 13.0]]))
    assert got.shape == (2, 2) and np.isfinite(got[0]).all() and np.isnan(got[1]).all()
    assert np.isnan(twist_defect_double(-1.0, 0.5, 0.0))
    assert np.ndim(twist_defect_double(20, 0.5, -1e-12)) == 0


def test_F_at_beta_and_the_fast_check_still_reject_the_separatrix_pole():
    with pytest.raises(DomainError, match="pole"):
        F(Parameters("12.54", "0.06", "0"), BETA)
    with pytest.raises(DomainError, match="separatrix"):
        F(Parameters("12.54", "0.06", "0"), 0)


# --- the command line stays light ----------------------------------------------------------------
@pytest.mark.parametrize("args", [["F", "--a", "12.54", "--b", "0.06", "--c", "0.001", "--u",
                                   "0.3"],
                                  ["twist", "--a", "20", "--b", "0.5", "--c=-1e-12", "--dps",
                                   "200"]])
def test_cli_imports_no_heavy_package(args):
    code = ("import sys, io, contextlib\n"
            "from riemann_tre.cli.main import main\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            f"    assert main({args!r}) == 0\n"
            "heavy = {m.split('.')[0] for m in sys.modules} & "
            "{'numpy', 'scipy', 'sympy', 'matplotlib'}\n"
            "print(sorted(heavy))\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}, timeout=120,
                         check=True)
    assert out.stdout.strip() == "[]"


def test_halley_step_is_the_same_for_floats_and_arrays():
    """The one safeguarded step serves both drivers: elementwise on arrays it gives exactly
    the scalar result (Halley, Newton fallback, bisection fallback)."""
    cases = [  # t, g, d1, R, lo, hi
        (0.0, -0.1, -1.0, 0.2, -5.0, 5.0),  # Halley: 0 - 0.1/(1 - 0.01)
        (0.0, -0.1, -1.0, 20.0, -5.0, 5.0),  # denominator 0 < 1/2: Newton
        (0.0, -0.1, -1.0, math.nan, -5.0, 5.0),  # no curvature: Newton
        (0.0, -10.0, -1.0, 0.0, -1.0, 1.0),  # leaves the bracket: midpoint
    ]
    scalar = [R.halley_step(*case) for case in cases]
    assert scalar[0] == -0.1 / (1 - 0.5 * 0.1 * 0.2)
    assert scalar[1] == scalar[2] == -0.1 and scalar[3] == 0.0
    arrays = [np.array(col) for col in zip(*cases)]
    with np.errstate(invalid="ignore"):
        vec = R.halley_step(*arrays, np.where, np.isfinite)
    assert vec.tolist() == scalar


# --- the front door's conversions (issue 23: "thin in time as well") ----------------------------
def _exact(x: flint.arb) -> tuple[Fraction, Fraction]:
    """Midpoint and radius of a ball as exact rationals (from their binary mantissas)."""
    (m, e), (rm, re_) = x.mid().man_exp(), x.rad().man_exp()
    return Fraction(int(m)) * Fraction(2) ** int(e), Fraction(int(rm)) * Fraction(2) ** int(re_)


def test_the_exponent_test_of_the_tolerance_agrees_with_exact_rationals():
    """``ball_meets_tolerance`` and ``ball_result`` decide the binary exponents first; the
    verdict must be the definition's, r <= 10^-dps max(1, |m|), evaluated here in exact
    rationals (an independent evaluation), for balls on both sides of the tolerance and far
    from 1 in size (a ball within 2^-30 of the tolerance may go either way: it is left out)."""
    import random

    from riemann_tre.core.result import exact_fraction_of

    rng = random.Random(23)
    checked = 0
    for dps in (5, 15, 50, 300):
        with working_dps(dps):
            for _ in range(300):
                mid = flint.arb(rng.uniform(-9, 9)) * flint.arb(2) ** rng.randint(-400, 400)
                tol = Fraction(1, 10**dps) * max(Fraction(1), abs(_exact(mid)[0]))
                rad = tol * Fraction(rng.choice([1, 3, 7, 9]), rng.choice([1, 2, 4, 8, 16]))
                ball = flint.arb(mid.mid(), flint.arb(rad.numerator) / rad.denominator)
                m, r = _exact(ball)
                t = Fraction(1, 10**dps) * max(Fraction(1), abs(m))
                if abs(r - t) <= t / 2**30:
                    continue
                assert N.ball_meets_tolerance(ball, dps) == (r <= t), (dps, ball)
                try:
                    res = N.ball_result(ball, dps, "test")
                except N.PrecisionError:
                    res = None
                if res is not None:  # its error covers the radius and the midpoint's rounding
                    err = exact_fraction_of(res.error)
                    assert err >= r + abs(exact_fraction_of(res.value) - m)
                    assert err <= t * (1 + Fraction(1, 2**20))
                else:
                    assert r > t / 2, (dps, ball)  # refused only what misses, or nearly
                checked += 1
    assert checked > 1000


def test_cached_conversions_follow_the_precision():
    """The parsed decimal text is cached, but a ball read at 53 bits is not reused at 50
    digits: the enclosure of 1/10 narrows with the precision."""
    wide = N.to_arb("0.1")
    with working_dps(50):
        narrow = N.to_arb("0.1")
    assert narrow.rad() < flint.arb(10) ** -50 < wide.rad()
    for ball in (wide, narrow):
        m, r = _exact(ball)
        assert abs(m - Fraction(1, 10)) <= r
    assert N.exact_fraction("0.1") == Fraction(1, 10) and N.exact_fraction("pi") is None
    assert N.exact_fraction("0.1") is N.exact_fraction("0.1")  # parsed once

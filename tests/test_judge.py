"""The independent checker (riemann_tre.judge, issue 19): its isolation, its definitions against
independent evaluations, the binding of a certificate to its statement, and proofs that a bug
in the prover cannot carry through it.

Known answers here come from mpmath quadrature of the paper's definitions (Eq. (3), (5), Sup.
Sec. III) and from sympy; the judge's own output is never the reference."""

from __future__ import annotations

import ast
import json
import subprocess
import sys
import sysconfig
from fractions import Fraction
from pathlib import Path

import flint
import mpmath
import pytest

from riemann_tre.certify import boxes as bx
from riemann_tre.certify.bnb import prove
from riemann_tre.certify.registry import build
from riemann_tre.core.precision import working_prec
from riemann_tre.judge import check
from riemann_tre.judge import omega as om
from riemann_tre.judge import verify as judge

JUDGE = Path(judge.__file__).parent
arb = flint.arb


# ------------------------------------------------------------------------------------------
# Isolation: the trusted base is python-flint, the standard library and the judge itself
# ------------------------------------------------------------------------------------------
def _imports(path: Path) -> set[str]:
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.add(node.module)
    return out


def test_the_judge_imports_only_flint_the_stdlib_and_itself():
    # and riemann_tre.lock, the process-wide precision lock (standard library only)
    assert _imports(JUDGE.parent / "lock.py") == {"__future__", "threading"}
    stdlib = sys.stdlib_module_names
    for f in sorted(JUDGE.glob("*.py")):
        for mod in _imports(f):
            top = mod.split(".")[0]
            ok = (top in stdlib or top == "flint" or mod == "riemann_tre.judge"
                  or mod.startswith("riemann_tre.judge.") or mod == "riemann_tre.lock")
            assert ok, f"{f.name} imports {mod}"
    assert sysconfig.get_paths()  # the stdlib list above is the running interpreter's


BLOCK = ("import sys\n"
         "for m in ['riemann_tre.certify.boxes', 'riemann_tre.certify.tail',"
         " 'riemann_tre.certify.inequalities', 'riemann_tre.certify.steps', "
         "'riemann_tre.certify.flip', 'riemann_tre.certify.um', 'riemann_tre.certify.bnb', "
         "'riemann_tre.certify.krawczyk', 'riemann_tre.certify.checker', "
         "'riemann_tre.integrals', 'riemann_tre.hfunction']:\n"
         "    sys.modules[m] = None  # unimportable\n")


def _certs(tmp_path: Path, cids: list[tuple[str, dict | None]]) -> list[Path]:
    out = []
    for i, (cid, region) in enumerate(cids):
        cert = prove(build(cid, region), max_leaves=2000).certificate()
        out.append(Path(cert.save(str(tmp_path / f"{i}_{cid}.cert.json"))))
    return out


def test_verify_runs_with_the_prover_unimportable(tmp_path):
    files = _certs(tmp_path, [("h_bound", None), ("thm1_upper", None), ("h2_bound_tail", None)])
    code = BLOCK + (
        "from riemann_tre.cli.main import main\n"
        f"rc = main(['verify', {str(tmp_path)!r}])\n"
        "loaded = [k for k in sys.modules if k.startswith('riemann_tre.certify.') and "
        "sys.modules[k] is not None and k != 'riemann_tre.certify.cli']\n"
        "assert not loaded, loaded\n"
        "sys.exit(rc)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.count("certificate stands") == len(files)
    assert "trusted base: riemann_tre.judge" in r.stdout
    assert f"{len(files)} of {len(files)} certificates stand" in r.stdout


# ------------------------------------------------------------------------------------------
# The definitions against independent evaluations
# ------------------------------------------------------------------------------------------
def _S_mpmath(u, b, eta, beta):
    """sqrt(ab) F(u) = int_u^1 (1 - bx) dx / sqrt(x (x - beta)(1 - x)(1 + eta x)) by tanh-sinh
    at the caller's precision plus 20 digits, after x = 1 - t^2 (the end x = 1 made smooth; an
    end at a branch point u in {0, beta} stays an integrable singularity tanh-sinh handles)."""
    with mpmath.extradps(20):
        def f(t):
            x = 1 - t * t
            return 2 * (1 - b * x) / mpmath.sqrt(x * (x - beta) * (1 + eta * x))

        return +mpmath.quad(f, [0, mpmath.sqrt(1 - u)])


@pytest.mark.parametrize("u, b, eta, beta", [
    ("3/10", "3/50", "3/50 / 627/50", "1/1000 / 3/50"),    # the racket, c = -0.001
    ("3/10", "3/50", "3/50 / 627/50", "-1/1000 / 3/50"),   # c = +0.001
    ("1/100", "1/2", "0", "0"),                             # a = infinity, the separatrix
    ("9/10", "99/100", "7", "-1/2"),
])
def test_S_is_sqrt_ab_F_by_quadrature(u, b, eta, beta):
    def q(text):  # "p / q" of two rationals, exactly
        parts = [Fraction(t) for t in text.split(" / ")]
        return parts[0] / parts[1] if len(parts) == 2 else parts[0]

    vals = [q(v) for v in (u, b, eta, beta)]
    with mpmath.workdps(40):
        true = _S_mpmath(*(mpmath.mpf(v.numerator) / v.denominator for v in vals))
    with working_prec(128):
        val = om.S(*(om.exact(v) for v in vals))
        assert val.rad() < 1e-25
        assert abs(val - arb(mpmath.nstr(true, 40))) < 1e-25


def test_S_at_the_branch_ends():
    # lower="beta": u = beta > 0; lower="zero": u = 0 > beta. Both integrable singular ends.
    with mpmath.workdps(40):
        b, eta, beta = mpmath.mpf("0.06"), mpmath.mpf("0.06") / mpmath.mpf("12.54"), mpmath.mpf(
            "0.2")
        at_beta = _S_mpmath(beta, b, eta, beta)
        at_zero = _S_mpmath(mpmath.mpf(0), b, eta, -beta)
    with working_prec(128):
        B, E, BE = (arb(mpmath.nstr(x, 40)) for x in (b, eta, beta))
        v1 = om.S(BE, B, E, BE, lower="beta")
        v2 = om.S(arb(0), B, E, -BE, lower="zero")
        assert abs(v1 - arb(mpmath.nstr(at_beta, 40))) < 1e-25
        assert abs(v2 - arb(mpmath.nstr(at_zero, 40))) < 1e-25


def _h_mpmath(u, b, eta, beta):
    return _S_mpmath(u, b, eta, beta) + mpmath.log(u)


@pytest.mark.parametrize("beta", ["1e-5", "-1e-5", "0"])
def test_the_corner_encloses_h_near_the_coalescence(beta):
    """corner_h1 + corner_h2 over rho in [0, 1] must contain h(u) at every u in (|beta|, X]:
    checked at points u = |beta|/rho against the quadrature of the definition."""
    from riemann_tre.judge.claims_h import corner_h

    X = Fraction(1, 10)
    b, eta = Fraction(3, 50), Fraction(3, 50) / Fraction("12.54")
    with working_prec(64):
        bb = om.exact(Fraction(beta)) if beta != "0" else arb(0)
        enc = corner_h(X, om.exact(b), om.exact(eta), bb, arb(0).union(arb(1)))
    assert enc.is_finite() and enc.rad() < 0.75  # the closed form alone spans ln 4 over rho
    with mpmath.workdps(30):
        B, E, BE = mpmath.mpf(b.numerator) / b.denominator, mpmath.mpf(
            eta.numerator) / eta.denominator, mpmath.mpf(beta)
        us = [abs(BE) * k for k in (1.0001, 1.5, 10, 100)] if BE else [1e-8, 1e-4, 0.05]
        for u in us + [mpmath.mpf(1) / 10]:
            if u > mpmath.mpf(1) / 10:
                continue
            val = _h_mpmath(mpmath.mpf(u), B, E, BE)
            assert enc.lower() <= arb(mpmath.nstr(val, 25)) <= enc.upper(), (u, val, enc)


@pytest.mark.parametrize("a, b", [("1/500", "2/5"), ("1/100", "1/4"), ("1/300", "1/3")])
def test_the_monotone_corner_encloses_h_at_small_a(a, b):
    """claims_h.corner_h_mono (bodies near a -> 0, G <= 1 on [0, X]) contains h at points
    u = |beta|/rho of its boxes (quadrature of the definition, _h_mpmath), and its lower end
    is the infimum h2(0+) + 2 ln(2/(1 + sqrt 2)) of lemma A0 up to the box's own spread: the
    sharpness that decides the cells near a -> 0."""
    from riemann_tre.judge.claims_h import corner_h_mono

    X = Fraction(1, 10)
    A, B = Fraction(a), Fraction(b)
    eta = B / A
    cT = float(B) * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(float(A * B)) - float(
        om.M(om.exact(Fraction(1, 2))).mid()))
    boxes = [((0, 2**-20), (Fraction(1, 2), Fraction(1))),      # c >= 0 tiny: the infimum
             ((-1, 0), (Fraction(0), Fraction(1))),             # c <= 0: h1 >= 0
             ((2**-10, 2**-9), (Fraction(1, 2), Fraction(3, 4)))]
    for (s0, s1), rho in boxes:
        s_lo, s_hi = Fraction(s0), Fraction(s1)
        with working_prec(64):
            cT_ball = om.c_T(om.exact(A), om.exact(B), om.exact(Fraction(1, 2)))
            beta = -om.hull(s_lo, s_hi) * cT_ball / om.exact(B)
            sign = -1 if s_lo >= 0 else (1 if s_hi <= 0 else 0)
            enc = corner_h_mono(X, om.exact(B), om.exact(eta), beta, om.hull(*rho), sign)
        assert enc.is_finite()
        with mpmath.workdps(30):
            Bm = mpmath.mpf(B.numerator) / B.denominator
            Em = mpmath.mpf(eta.numerator) / eta.denominator
            for s in (s_lo, (s_lo + s_hi) / 2, s_hi):
                for r in (rho[0], (rho[0] + rho[1]) / 2, rho[1]):
                    if s == 0 or r in (0, 1):  # u = |beta|/rho > |beta|: rho < 1
                        continue
                    be = -mpmath.mpf(s.numerator) / s.denominator * cT / Bm
                    u = abs(be) / (mpmath.mpf(r.numerator) / r.denominator)
                    if not u <= mpmath.mpf(X.numerator) / X.denominator:
                        continue
                    val = _h_mpmath(u, Bm, Em, be)
                    assert enc.lower() <= arb(mpmath.nstr(val, 25)) <= enc.upper(), (s, r, val)
            if s_hi == Fraction(2**-20):
                h2_0 = 2 * mpmath.log(2) - mpmath.log(1 + Em) - 2 * Bm * mpmath.atan(
                    mpmath.sqrt(Em)) / mpmath.sqrt(Em)
                inf_h = h2_0 + 2 * mpmath.log(2 / (1 + mpmath.sqrt(2)))
                assert abs(float(enc.lower()) - float(inf_h)) < 1e-3, (enc, inf_h)


def test_lemma_A0_h2_at_zero_by_sympy():
    """Lemma A0 (docs/realbodies.md): h2(0+) = int_0^1 (G - 1)/x dx = 2 ln 2 - ln(1 + eta)
    - 2 b arctan(sqrt eta)/sqrt eta. The two antiderivatives, differentiated by sympy, and
    the closed form against quadrature of the definition."""
    import sympy as sp

    x, e, b = sp.symbols("x eta b", positive=True)
    R = (1 - x) * (1 + e * x)
    A1 = -sp.log(2 + (e - 1) * x + 2 * sp.sqrt(R))  # of (1/sqrt(R) - 1)/x
    A2 = sp.asin((2 * e * x - e + 1) / (e + 1)) / sp.sqrt(e)  # of 1/sqrt(R)
    for anti, integrand in ((A1, (1 / sp.sqrt(R) - 1) / x), (A2, 1 / sp.sqrt(R))):
        for pt in (sp.Rational(1, 3), sp.Rational(7, 10)):
            for ev in (sp.Rational(1, 2), 7, 300):
                d = (sp.diff(anti, x) - integrand).subs({x: pt, e: ev})
                assert abs(sp.N(d, 30)) < 1e-25
        d = sp.simplify(sp.diff(anti, x) - integrand)
        assert d == 0 or abs(sp.N(d.subs({x: sp.Rational(1, 5), e: 3}), 30)) < 1e-25
    # the ends: A1(1) - A1(0) = ln 4 - ln(1 + eta); A2(1) - A2(0) = 2 arctan(sqrt eta)/sqrt eta
    assert sp.simplify(A1.subs(x, 1) - A1.subs(x, 0) - (sp.log(4) - sp.log(1 + e))) == 0
    for ev in (sp.Rational(1, 7), 3, 250):
        diff2 = (A2.subs(x, 1) - A2.subs(x, 0) - 2 * sp.atan(sp.sqrt(e)) / sp.sqrt(e)).subs(e, ev)
        assert abs(sp.N(diff2, 30)) < 1e-25
    # the prover's cap on int_X^1 g d in boxes.h_corner_mono: int x^(-5/2) (1 - x)^(-1/2)
    X = sp.symbols("X", positive=True)
    A3 = -2 * sp.sqrt(1 - x) * (1 + 2 * x) / (3 * x ** sp.Rational(3, 2))
    assert sp.simplify(sp.diff(A3, x) - x ** sp.Rational(-5, 2) / sp.sqrt(1 - x)) == 0
    assert sp.simplify(A3.subs(x, 1) - A3.subs(x, X)
                       - 2 * sp.sqrt(1 - X) * (1 + 2 * X) / (3 * X ** sp.Rational(3, 2))) == 0
    with mpmath.workdps(30):
        for bb, ee in (("0.25", "250"), ("0.3", "1"), ("0.49", "49")):
            B, E = mpmath.mpf(bb), mpmath.mpf(ee)
            def q(t, B=B, E=E):
                return ((1 - B * t) / mpmath.sqrt((1 - t) * (1 + E * t)) - 1) / t

            quad = mpmath.quad(q, [0, 1e-6, 1e-3, 0.5, 1])
            closed = 2 * mpmath.log(2) - mpmath.log(1 + E) - 2 * B * mpmath.atan(
                mpmath.sqrt(E)) / mpmath.sqrt(E)
            assert abs(quad - closed) < 1e-15


def test_G_prime_is_the_derivative():
    # G'(x) by the quotient rule written out by hand, at points, in mpmath
    b, eta = mpmath.mpf("0.3"), mpmath.mpf("0.01")

    def G(x):
        return (1 - b * x) / mpmath.sqrt((1 - x) * (1 + eta * x))

    with mpmath.workdps(30):
        for x in ("0", "0.05", "0.4"):
            d = mpmath.diff(G, mpmath.mpf(x))
            with working_prec(64):
                enc = om.G_prime(Fraction(x), Fraction(x), arb("0.3"), arb("0.01"), pieces=1)
            assert abs(enc - arb(mpmath.nstr(d, 25))) < 1e-12


def test_the_closed_forms_of_the_corner_by_sympy():
    """The antiderivatives behind omega.corner_h1 and its remainder E, differentiated."""
    import sympy as sp

    x, w, B = sp.symbols("x w B", positive=True)
    for beta, at in ((B, B + w), (-B, w)):  # both signs of beta; x = at has x, x - beta > 0
        two_branch = 2 * sp.log(sp.sqrt(x) + sp.sqrt(x - beta))
        e_anti = sp.sqrt(x) * sp.sqrt(x - beta) - x + beta * sp.log(sp.sqrt(x) + sp.sqrt(x - beta))
        for anti, integrand in ((two_branch, 1 / (sp.sqrt(x) * sp.sqrt(x - beta))),
                                (e_anti, sp.sqrt(x) / sp.sqrt(x - beta) - 1)):
            diff = (sp.diff(anti, x) - integrand).subs(x, at)
            assert sp.simplify(sp.radsimp(sp.together(diff))) == 0
    # the substitution of omega.S: x = u + (1-u) sin^2(pi t/2)
    t, u = sp.symbols("t u", positive=True)
    X = u + (1 - u) * sp.sin(sp.pi * t / 2) ** 2
    jac = sp.diff(X, t)
    claimed = sp.pi * sp.sqrt(1 - u) * sp.sin(sp.pi * t / 2)  # = jac / sqrt(1 - X)
    assert sp.simplify(jac - claimed * sp.sqrt(1 - u) * sp.cos(sp.pi * t / 2)) == 0
    assert sp.simplify((1 - X) - (1 - u) * sp.cos(sp.pi * t / 2) ** 2) == 0


# ------------------------------------------------------------------------------------------
# Binding: a certificate proves the statement it names, on the region it names
# ------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def h_cert():
    return prove(build("h_bound")).certificate().data


def test_a_certificate_carries_the_checkers_statement_and_hash(h_cert):
    R = judge._box(h_cert["region"])
    assert h_cert["statement"] == judge.statement("h_bound", R)
    assert h_cert["hash"] == judge.canonical_hash("h_bound", R)
    assert "a = 627/50" in h_cert["statement"] and h_cert["reference"].startswith("Sup. Sec. III")
    v = check(h_cert)
    assert v.code == 0 and "claim: h_bound" in str(v) and "trusted base" in str(v)


def _moved_to_a13(d):
    d = json.loads(json.dumps(d))
    d["region"]["a"] = ["13", "13"]
    for c in d["charts"]:
        c["domain"]["a"] = ["13", "13"]
    for lf in d["leaves"]:
        lf["box"]["a"] = ["13", "13"]
        lf["upper"] = "-1e-30"  # weakened stored bounds: the checker does not read them
    return d


def test_an_edited_region_or_statement_is_refused(h_cert):
    d = _moved_to_a13(h_cert)
    assert check(d).code == 2  # the statement still names a = 627/50
    d["statement"] = d["statement"].replace("a = 627/50", "a = 13")
    assert check(d).code == 2  # the hash is the racket's
    d["hash"] = judge.canonical_hash("h_bound", judge._box(d["region"]))
    assert check(d).code == 0  # now an honest proof of the a = 13 statement, and says so
    assert "a = 13" in check(d).statement
    e = json.loads(json.dumps(h_cert))
    e["statement"] += " (and more)"
    assert check(e).code == 2


def test_a_registered_name_binds_the_region(tmp_path, h_cert):
    from riemann_tre.cli.verify import verify_report

    d = _moved_to_a13(h_cert)
    d["statement"] = d["statement"].replace("a = 627/50", "a = 13")
    d["hash"] = judge.canonical_hash("h_bound", judge._box(d["region"]))
    d["name"] = "h_bound_racket"  # the report's certificate of the racket
    p = tmp_path / "h_bound_racket.cert.json"
    p.write_text(json.dumps(d))
    data, text, code = verify_report([str(p)])
    assert code == 2 and "refused: the registered certificate 'h_bound_racket'" in text
    d.pop("name")
    p.write_text(json.dumps(d))
    assert verify_report([str(p)])[2] == 0


def test_the_tiling_is_exact(h_cert):
    d = json.loads(json.dumps(h_cert))
    lf = d["leaves"][0]
    box = lf["box"]
    wide = next(k for k, (lo, hi) in box.items() if lo != hi)
    lo, hi = (Fraction(v) for v in box[wide])
    box[wide] = [str(lo), str((lo + hi) / 2)]  # half a leaf missing: a gap
    assert check(d).code == 2
    d["leaves"].append(json.loads(json.dumps(d["leaves"][0])))  # a duplicate: an overlap
    assert check(d).code == 2


# ------------------------------------------------------------------------------------------
# A bug in the prover does not become a proof
# ------------------------------------------------------------------------------------------
def test_a_prover_bug_that_proves_a_false_bound_is_caught(monkeypatch):
    """sup |h| over the racket's domain is about 2.648 (ext.h_sup_racket), so |h| <= 2.5 is
    false. A prover whose h enclosure is halved 'proves' it; the checker refuses the proof."""
    real_h, real_corner = bx.h, bx.h_corner
    monkeypatch.setattr(bx, "h", lambda *a, **k: real_h(*a, **k) / 2)
    monkeypatch.setattr(bx, "h_corner", lambda *a, **k: real_corner(*a, **k) / 2)
    p = prove(build("h_bound", {"K": "5/2"}), max_leaves=500)
    assert p.status == "proved"  # the buggy prover
    cert = p.certificate().data
    monkeypatch.undo()
    monkeypatch.setattr(judge, "MAX_SPLITS", 64)  # a false statement: it cannot succeed
    v = check(cert)
    assert v.code == 3, str(v)


def test_the_old_Q_eta_bug_does_not_pass(monkeypatch):
    """The certificate of the counterexample 'h2 majorant fails just below the threshold' at
    b = 1/2 was written with the wrong Q_eta (x (b^2 + b eta)); the checker judges its point by
    its own enclosure of the definition, where the inequality holds (lhs - rhs < 0)."""
    from riemann_tre.certify import tail

    def old_Q_eta(x, b, eta):
        N = 1 - b * x
        D = ((1 - x) * (1 + eta * x)).sqrt()
        return ((1 - 2 * b - eta) + x * (b * b + b * eta)) / (D * (N + D))

    monkeypatch.setattr(tail, "Q_eta", old_Q_eta)
    p = prove(build("h2_majorant", {"b": "0.5", "theta_max": "11/10"}), max_leaves=20000)
    monkeypatch.undo()
    if p.status != "fails":
        pytest.skip(f"the buggy prover no longer reaches a counterexample ({p.status})")
    cert = p.certificate().data
    if "h2_majorant" not in judge.specs():
        pytest.skip("the checker's spec of h2_majorant is not written yet")
    v = check(cert)
    assert v.code != 0 or not _really_fails(cert), str(v)


def _really_fails(cert):
    """The majorant's lower half at the counterexample point, by mpmath at 40 digits:
    1 - g(x) - ((1-x)^(-1/2) - 1) > 0 ?"""
    pt = {k: Fraction(v) for k, v in cert["counterexample"]["point"].items()}
    with mpmath.workdps(40):
        b = mpmath.mpf(pt["b"].numerator) / pt["b"].denominator
        eta = 2 * (1 - b) * mpmath.mpf(pt["theta"].numerator) / pt["theta"].denominator
        x = (mpmath.mpf(pt["x"].numerator) / pt["x"].denominator if "x" in pt
             else 1 - (mpmath.mpf(pt["y"].numerator) / pt["y"].denominator) ** 2)
        g = (1 - b * x) / mpmath.sqrt((1 - x) * (1 + eta * x))
        return 1 - g - (1 / mpmath.sqrt(1 - x) - 1) > 0


# ------------------------------------------------------------------------------------------
# Lemmas the checker's verdicts rest on, machine-checked (docs/certify.md, Lemmas)
# ------------------------------------------------------------------------------------------
def test_lemma_L2_term_by_term_by_sympy():
    """(ln G)' = -b/(1-bx) + 1/(2(1-x)) - eta/(2(1+eta x)) >= kappa = 1/2 - b/(1-b) - eta/2
    on [0, 1): each of the three differences is a product of non-negative factors
    (0 < b < 1, eta >= 0, x = X/(1+X) in [0, 1))."""
    import sympy as sp

    Bp, E, X = sp.symbols("B E X", nonnegative=True)
    b, x = 1 / (1 + Bp), X / (1 + X)        # 0 < b <= 1/(1+0) with B > 0; 0 <= x < 1
    G = (1 - b * x) / sp.sqrt((1 - x) * (1 + E * x))
    dlog = sp.diff(sp.log(G), X) / sp.diff(x, X)
    assert sp.simplify(dlog - (-b / (1 - b * x) + 1 / (2 * (1 - x)) - E / (2 * (1 + E * x)))) == 0
    for term, floor in ((-b / (1 - b * x), -b / (1 - b)), (1 / (2 * (1 - x)), sp.Rational(1, 2)),
                        (-E / (2 * (1 + E * x)), -E / 2)):
        diff = sp.factor(sp.together(term - floor))
        num, den = sp.fraction(diff)
        assert sp.expand(num).is_nonnegative is not False and all(
            t.is_nonnegative for t in sp.Add.make_args(sp.expand(num))), (term, diff)
        assert all(t.is_nonnegative for t in sp.Add.make_args(sp.expand(den))), (term, diff)


def test_the_krawczyk_monotonicity_derivatives_by_sympy():
    """The signs behind the uniqueness of every Krawczyk root on its whole domain:
    d omega/du > 0 in the integrand variable (F decreases in u, F~ increases), the Dzhanibekov
    integrand (1 - b cos^2)/sqrt((a + b cos^2)(c + b cos^2)) decreases in c, and
    d omega/da = -omega/(2(a + bx)) (lemma L5), omega > 0."""
    import sympy as sp

    a, b, x, c, C2 = sp.symbols("a b x c C2", positive=True)  # C2 = cos^2 psi
    w = (1 - b * C2) / sp.sqrt((a + b * C2) * (c + b * C2))
    dw = sp.diff(w, c)
    assert sp.simplify(dw + w / (2 * (c + b * C2))) == 0  # = -w/(2(c + b cos^2)) < 0
    beta = sp.Symbol("beta", real=True)
    omega = (1 - b * x) / (b * sp.sqrt(x * (x - beta) * (1 - x) * (x + a / b)))
    assert sp.simplify(sp.diff(omega, a) + omega / (2 * (a + b * x))) == 0

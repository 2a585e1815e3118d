"""The certified layer: enclosures against independent routes, proofs, counterexamples, the
checker against tampered certificates, and the prove / verify commands.

Provenance of the reference values:

* h = h1 + h2 by tanh-sinh quadrature (``hfunction.h1``, ``hfunction.h2``): a second method,
  independent of the Carlson form used by the enclosures;
* u_S from ``effects.tre.twist_defect`` (Newton in log u on the library's F);
* h'(0+) on the separatrix: the closed form b + b/(2a) - 1/2 (Taylor expansion of
  g(u) = 1 + u(1/2 - b - b/(2a)) + O(u^2) in h'(u) = (1 - g(u))/u at c = 0).
"""

from __future__ import annotations

import copy
import json
from fractions import Fraction as Q

import flint
import mpmath
import pytest

from riemann_tre import ParameterError, Parameters
from riemann_tre.certify import boxes as bx
from riemann_tre.certify import checker
from riemann_tre.certify.bnb import prove
from riemann_tre.certify.certificate import Certificate, dec_down, dec_up
from riemann_tre.certify.inequalities import parse_region
from riemann_tre.certify.newton import newton_u_s
from riemann_tre.certify.registry import build
from riemann_tre.core.precision import working_dps
from riemann_tre.effects.tre import twist_defect
from riemann_tre.hfunction import h as hf
from riemann_tre.hfunction.bounds import m as hfm

A, B = bx.RACKET
U0 = Q(1, 2)


def _c_T() -> Q:
    with working_dps(30):
        return bx.to_fraction(bx.c_T(bx.exact(A), bx.exact(B), bx.exact(U0)).mid())


def _contains(ball, x, rel: float = 1e-15) -> bool:
    """The enclosure meets x (a reference value accurate to ``rel``, relatively)."""
    with working_dps(30):
        ref = flint.arb(mpmath.nstr(x, 25), abs(float(x)) * rel + 1e-30)
        return bool(ball.overlaps(ref))


def _mp(q: Q) -> mpmath.mpf:
    return mpmath.mpf(q.numerator) / q.denominator


def _h_quad(c: Q, u: Q) -> mpmath.mpf:
    p = Parameters(A, B, c)
    return hf.h1(p, u, dps=20).value + hf.h2(p, u, dps=20).value


# --------------------------------------------------------------------------- enclosures
def test_ball_contains_the_whole_interval():
    with working_dps(15):
        b = bx.ball((Q(1, 3), Q(2, 3)))
        assert b.contains(bx.exact(Q(1, 3))) and b.contains(bx.exact(Q(2, 3)))
        assert b.contains(bx.exact(Q(1, 2)))
    with pytest.raises(ValueError):
        bx.ball((Q(1), Q(0)))


def test_M_closed_form():
    # m = 2 sqrt(2) ln(1 + sqrt 2) + 2 ln 2 (closed form of M(1/2))
    with mpmath.workdps(30):
        ref = 2 * mpmath.sqrt(2) * mpmath.log(1 + mpmath.sqrt(2)) + 2 * mpmath.log(2)
    with working_dps(20):
        assert _contains(bx.M(bx.exact(U0)), ref)


@pytest.mark.parametrize("s", [Q(-1), Q(-1, 10), Q(0), Q(1, 3), Q(1)])
@pytest.mark.parametrize("u", [Q(1, 10), Q(1, 4), Q(1, 2)])
def test_h_enclosure_over_a_box_contains_quadrature(s, u):
    c = s * _c_T()
    with working_dps(15):
        a, b = bx.exact(A), bx.exact(B)
        box = bx.h(a, b, bx.exact(c), bx.ball((u * Q(9, 10), u)))
    assert _contains(box, _h_quad(c, u))


@pytest.mark.parametrize("s", [Q(-1), Q(-1, 3), Q(1, 7), Q(1)])
@pytest.mark.parametrize("ratio", [Q(10001, 10000), Q(2), Q(50)])
def test_corner_enclosure_contains_quadrature(s, ratio):
    c = s * _c_T()
    beta_abs = abs(c / B)
    u = beta_abs * ratio  # rho = 1/ratio
    with working_dps(15):
        a, b, u0 = bx.exact(A), bx.exact(B), bx.exact(U0)
        enc = bx.h_corner(a, b, bx.exact(s), bx.exact(1 / ratio), u0, bx.exact(Q(1, 100)))
    assert enc.is_finite()
    assert _contains(enc, _h_quad(c, u))


@pytest.mark.parametrize("u", [Q(1, 10**6), Q(1, 1000), Q(1, 100)])
def test_corner_enclosure_on_the_separatrix(u):
    with working_dps(15):
        a, b, u0 = bx.exact(A), bx.exact(B), bx.exact(U0)
        enc = bx.h_corner(a, b, bx.exact(Q(0)), bx.exact(Q(0)), u0, bx.exact(Q(1, 100)))
    assert _contains(enc, hf.h2(Parameters(A, B, 0), u, dps=20).value)


def test_h_prime_enclosure_contains_reference():
    c = -_c_T() / 2
    for u in (Q(1, 1000), Q(1, 20), Q(3, 10)):
        with working_dps(15):
            enc = bx.h_prime(bx.exact(A), bx.exact(B), bx.exact(c), bx.exact(u))
        assert _contains(enc, hf.h_prime(Parameters(A, B, c), u, dps=20).value)


def test_tail_bound_exceeds_quadrature():
    X = Q(1, 100)
    with working_dps(15):
        bound = bx.tail_bound(bx.exact(A), bx.exact(B), bx.exact(X))
    g = lambda x: (1 - B * x) / mpmath.sqrt((1 - x) * (1 + B * x / A))  # noqa: E731
    with mpmath.workdps(20):
        ref = mpmath.quad(lambda x: abs(g(x) - 1) / x**2, [float(X), 0.5, 1])
    assert bound > 0 and float(bound.lower()) > float(ref)


def test_decimal_rounding_is_outward():
    with working_dps(15):
        x = bx.exact(Q(1, 3))
        assert Q(dec_up(x, 5)) >= Q(1, 3) >= Q(dec_down(x, 5))
        assert Q(dec_up(-x, 5)) >= Q(-1, 3) >= Q(dec_down(-x, 5))


# --------------------------------------------------------------------------- proofs
def test_h_bound_racket_is_proved_and_its_certificate_stands():
    # The statement of Sup. Sec. III for the racket, on the whole c range of Theorem 1.
    proof = prove(build("h_bound"))
    assert proof.status == "proved"
    cert = proof.certificate()
    assert cert.verify() == 0
    assert {lf["chart"] for lf in cert.data["leaves"]} == {"far", "corner"}


def test_h_bound_tight_constant_and_a_false_constant():
    # sup |h| ~ h(0+) + 2 ln 2 at c -> 0-, u = |beta| (Sup. Sec. III decomposition):
    # the certified bound 2.65 holds, 2.6 is false with a certified counterexample
    # whose value is confirmed by quadrature.
    ok = prove(build("h_bound", {"K": "2.65", "X": "1/1000"}))
    assert ok.status == "proved"
    ineq = build("h_bound", {"K": "2.6", "X": "1/1000"})
    bad = prove(ineq)
    assert bad.status == "fails"
    with working_dps(15):
        phys = ineq.physical(bad.counterexample.chart, bad.counterexample.box)
    c = Q(phys["c"].mid().str(30, radius=False))
    beta_abs = abs(c / B)
    u = Q(phys["u"].mid().str(30, radius=False))
    assert u > beta_abs
    assert abs(_h_quad(c, u)) > mpmath.mpf("2.6")


def test_hprime_le_minus_half_is_false():
    # Proposition 1, c <= 0: "h'(u) <= -1/2". Closed form at c = 0: h'(0+) = b + b/(2a) - 1/2.
    assert B + B / (2 * A) - Q(1, 2) > -Q(1, 2)
    ineq = build("hprime_c_neg")
    proof = prove(ineq)
    assert proof.status == "fails"
    pt = {k: v[0] for k, v in proof.counterexample.box.items()}
    c = pt["s"] * _c_T()
    beta_abs = abs(c / B)
    with mpmath.workdps(30):
        tau = _mp(pt["tau"])
        u_s = mpmath.nstr(_mp(beta_abs) ** (1 - tau) * _mp(U0) ** tau, 25)
    assert hf.h_prime(Parameters(A, B, c), u_s, dps=20).value > -0.5
    assert proof.certificate().verify() == 0


@pytest.mark.parametrize("cid", ["hprime_le_r", "hprime_nonpos_sqrt"])
def test_c_positive_steps_are_false(cid):
    # Proposition 1, c > 0: "h' <= r" (reversed: g <= (1-u)^(-1/2) gives h' >= r) and
    # "h' <= 0 for u >= sqrt|c/b|"; the counterexample is confirmed by the library's h'.
    ineq = build(cid)
    proof = prove(ineq)
    assert proof.status == "fails" and proof.certificate().verify() == 0
    with working_dps(20):
        phys = ineq.physical(proof.counterexample.chart, proof.counterexample.box)
        c = bx.to_fraction(phys["c"].mid())
        u = phys["u"].mid().str(25, radius=False)
    p = Parameters(A, B, c)
    hp = hf.h_prime(p, u, dps=20).value
    if cid == "hprime_nonpos_sqrt":
        assert hp > 0
    else:
        with mpmath.workdps(30):
            uu, bb = mpmath.mpf(u), _mp(c / B)
            r = 1 / uu - 1 / (mpmath.sqrt(uu * (uu + bb)) * mpmath.sqrt(1 - uu))
        assert hp > r


def test_theorem1_upper_bound_as_printed_is_false():
    proof = prove(build("thm1_upper"))
    assert proof.status == "fails"
    s = proof.counterexample.box["s"][0]
    # independent: the library's u_S at a c of the range exceeds exp(-2 pi sqrt(ab) - m)
    for ss in (s, Q(-1, 2), Q(1, 3)):
        if ss == 0:
            continue
        sol = twist_defect(Parameters(A, B, ss * _c_T()), dps=20)
        with mpmath.workdps(30):
            bound = mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(A * B) - hfm(dps=25).value)
        assert sol.u.value > bound


@pytest.mark.parametrize("cid", ["thm1_upper_corrected", "thm1_lower", "f_u0"])
def test_theorem1_corrected_bounds_are_proved(cid):
    proof = prove(build(cid))
    assert proof.status == "proved"
    assert proof.certificate().verify() == 0


def test_corrected_bounds_agree_with_the_solution():
    # the proved statements, checked at one c against the library's independent u_S
    c = -_c_T() / 3
    sol = twist_defect(Parameters(A, B, c), dps=20)
    with mpmath.workdps(30):
        up = mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(A * B) + hfm(dps=25).value)
    assert _mp(abs(c / B)) < sol.u.value < up


def test_newton_u_s_matches_library_solution():
    c = Q(-1, 10**6)
    enc = newton_u_s(A, B, c)
    ref = twist_defect(Parameters(A, B, c), dps=25).u.value
    assert enc.lo < Q(mpmath.nstr(ref, 25)) < enc.hi
    assert float(enc.hi - enc.lo) < 1e-15


def test_ab_ladder_region_in_a():
    # a as a box coordinate: the bound over a whole interval of a (b fixed)
    proof = prove(build("h_bound", {"a": ("12.54", "50")}))
    assert proof.status == "proved" and proof.certificate().verify() == 0


def test_region_parsing():
    r = parse_region({"a": "1:2"}, {"a": "3", "b": Q(1, 2)})
    assert r == {"a": (Q(1), Q(2)), "b": (Q(1, 2), Q(1, 2))}
    with pytest.raises(KeyError):
        parse_region({"zz": "1"}, {"a": "3"})


# --------------------------------------------------------------------------- the checker
@pytest.fixture(scope="module")
def tight_cert() -> Certificate:
    cert = prove(build("h_bound", {"a": ("12.54", "200")})).certificate()
    assert cert.n_leaves > 10
    return cert


def test_checker_accepts_the_untampered_certificate(tight_cert):
    assert checker.check(copy.deepcopy(tight_cert.data)).code == 0


def test_checker_rejects_a_changed_enclosure(tight_cert):
    d = copy.deepcopy(tight_cert.data)
    d["leaves"][3]["upper"] = "-1e+3"  # claims a better bound than the re-evaluation gives
    assert checker.check(d).code == 3
    d = copy.deepcopy(tight_cert.data)
    d["leaves"][0]["upper"] = "1e-3"  # a bound that does not pass the test
    assert checker.check(d).code == 3


def test_checker_finds_a_one_leaf_gap(tight_cert):
    d = copy.deepcopy(tight_cert.data)
    del d["leaves"][len(d["leaves"]) // 2]
    res = checker.check(d)
    assert res.code == 2 and "gap" in str(res)


def test_checker_rejects_overlapping_leaves(tight_cert):
    d = copy.deepcopy(tight_cert.data)
    d["leaves"].append(copy.deepcopy(d["leaves"][0]))
    assert checker.check(d).code == 2


def test_checker_rejects_a_widened_domain(tight_cert):
    d = copy.deepcopy(tight_cert.data)
    d["region"]["a"] = ["12", "13"]  # the region claimed is wider than the leaves cover
    assert checker.check(d).code == 2
    d = copy.deepcopy(tight_cert.data)
    d["charts"][0]["domain"]["s"] = ["-2", "1"]
    assert checker.check(d).code == 2


def test_checker_rejects_a_moved_counterexample():
    cert = prove(build("hprime_c_neg")).certificate()
    d = copy.deepcopy(cert.data)
    d["counterexample"]["point"]["tau"] = "1/4"  # h'(u) < -1/2 there
    assert checker.check(d).code == 3
    d["counterexample"]["point"]["tau"] = "2"  # outside the chart
    assert checker.check(d).code == 2


def test_checker_rejects_malformed_files(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text("{not json")
    assert checker.check_file(str(p)).code == 2
    p.write_text(json.dumps({"format": "riemann_tre-certificate/1", "claim": "nope"}))
    assert checker.check_file(str(p)).code == 2


def test_certificate_round_trip_html_and_plot(tmp_path, tight_cert):
    path = tight_cert.save(str(tmp_path / "c.json"))
    again = Certificate.load(path)
    assert again.verify() == 0
    html = again._repr_html_()
    assert "<table>" in html and "h_bound" in html and "u &isin;" in html
    import matplotlib

    matplotlib.use("Agg")
    ax = again.plot("far", dims=("a", "u"))
    assert len(ax.patches) == sum(lf["chart"] == "far" for lf in again.data["leaves"])


# --------------------------------------------------------------------------- commands
def test_prove_and_verify_commands(tmp_path, capsys):
    from riemann_tre.certify import cli
    from riemann_tre.cli.main import main

    out = tmp_path / "h.json"
    code = cli.run_prove("h_bound", region=["X=1/20"], out=str(out), max_leaves=1000,
                         progress=False)
    assert code == 0 and out.exists()
    assert "independent checker: certificate stands" in capsys.readouterr().out
    assert main(["verify", str(out)]) == 0
    d = json.loads(out.read_text())
    d["leaves"].pop()
    out.write_text(json.dumps(d))
    assert main(["verify", str(out)]) == 2
    assert main(["verify", str(out), "--fast"]) == 2
    assert cli.run_prove("thm1_upper", out=str(tmp_path / "t.json"), progress=False) == 1
    capsys.readouterr()
    assert main(["verify", str(tmp_path / "t.json")]) == 0
    text = capsys.readouterr().out
    assert "counterexample (c): a = 627/50, b = 3/50, s = 0" in text
    assert "q = [5.9266883699" in text and "> 0 there (the checker's value)" in text
    assert main(["prove", "no_such_claim", "--no-progress"]) == 2  # one line, the known ids


def test_prove_claim_at_one_c_and_a_false_constant():
    from riemann_tre.certify.api import prove_claim

    for c in ("-1/100", "0", "1/1000"):
        cert = prove_claim("h_bound", "12.54", "0.06", c, u=("beta", "1/2"))
        assert cert.verdict == "proved" and cert.verify() == 0
    # |h| <= 1 is false at c = -1/100 (h ~ 1.1 at u = 0.3 by quadrature)
    cert = prove_claim("h_bound", "12.54", "0.06", "-1/100", K="1")
    assert cert.verdict == "fails" and cert.verify() == 0
    u = Q(cert.data["counterexample"]["point"]["u"])
    assert abs(_h_quad(Q(-1, 100), u)) > 1
    with pytest.raises(ValueError):
        prove_claim("thm1_upper", "12.54", "0.06", "0")


def test_h1_h2_bounds_racket_and_h2_fails_for_small_ab():
    for cid in ("h1_bound", "h2_bound"):
        p = prove(build(cid))
        assert p.status == "proved" and p.certificate().verify() == 0
    # b = 1/2, ab = 0.001: h2(0+) < -2 ln 2 (quadrature of the h2 integral confirms it)
    ineq = build("h2_bound", {"a": "1/500", "b": "1/2"})
    p = prove(ineq)
    assert p.status == "fails"
    u = p.counterexample.box["u"][0]
    val = hf.h2(Parameters(Q(1, 500), Q(1, 2), 0), _mp(u) if u else 0, dps=15).value
    assert abs(val) > 2 * mpmath.log(2)


@pytest.mark.parametrize("lo,hi,c", [("1/100", "1/50", "3/200"), ("0", "1/10**6", "1e-8"),
                                     ("0", "1/10**6", "1e-16")])
def test_dzhanibekov_h_enclosure_contains_the_library_value(lo, hi, c):
    # reference: sqrt(ab) * Delta phi (effects.dzhanibekov, Carlson at u = 0) - g(c) closed form
    from riemann_tre.effects.dzhanibekov import flip_precession

    a, b = Q("2.92"), Q("0.097")
    p = Parameters(a, b, c)
    with mpmath.workdps(40):
        ref = p.sqrt_ab * flip_precession(p, dps=30).value - 2 * mpmath.log(
            (mpmath.sqrt(p.b) + mpmath.sqrt(p.b + p.c)) / mpmath.sqrt(p.c))
    lo_q = Q(lo) if "**" not in lo else Q(0)
    hi_q = Q(1, 10**6) if "**" in hi else Q(hi)
    with working_dps(15):
        enc = bx.dzh_h(bx.exact(a), bx.exact(b), lo_q, hi_q)
    assert _contains(enc, ref, rel=1e-12)


def _dzh_piece(a: Q, b: Q, u: Q, p: Q) -> mpmath.mpf:
    """int_u^1 (g(x) - 1) dx / sqrt(x (x + p)) by mpmath quadrature of the definition (g of
    Sup. Sec. III; at x -> 0 the cancellation-free (g - 1)/x, at p = 0 the weight 1/x)."""
    A, B, P = _mp(a), _mp(b), _mp(p)
    eta = B / A

    def f(x):
        D = mpmath.sqrt((1 - x) * (1 + eta * x))
        q = ((1 - 2 * B - eta) + x * (B * B + eta)) / (D * (1 - B * x + D))  # (g - 1)/x
        return q if P == 0 else q * mpmath.sqrt(x / (x + P))

    pts = sorted({_mp(u), *([P] if 0 < P < 1 and P > _mp(u) else []), mpmath.mpf(1)})
    return mpmath.quad(f, pts)


@pytest.mark.parametrize("a, b, c", [
    ((Q(7, 2), Q(4)), (Q(1, 100), Q(1, 80)), (Q(0), Q(1, 10))),  # g >= 1 on the whole box
    ((Q(1, 30), Q(1, 28)), (Q(2, 5), Q(41, 100)), (Q(1, 1000), Q(1, 500))),  # g - 1 changes sign
])
def test_dzhanibekov_h_enclosure_ends_are_its_corner_integrals(a, b, c):
    # reference: quadrature of int (g - 1) w_p at the corner bodies (a_hi, b_lo) (upper end)
    # and (a_lo, b_hi) (lower end), with p = c/b at c_lo/b_hi or c_hi/b_lo on the side where
    # g - 1 > 0 or < 0; s = max(0, -(1 - 2b - b/a)/(b^2 + b/a)) the sign change of g - 1. A
    # wrong corner, a wrong end of p or of s moves an end by far more than the tolerance.
    def J(a_, b_, p_pos, p_neg):
        A = 1 - 2 * b_ - b_ / a_
        s = Q(0) if A >= 0 else -A / (b_ * b_ + b_ / a_)
        if s == 0:
            return _dzh_piece(a_, b_, Q(0), p_pos)
        return (_dzh_piece(a_, b_, s, p_pos) + _dzh_piece(a_, b_, Q(0), p_neg)
                - _dzh_piece(a_, b_, s, p_neg))

    with mpmath.workdps(30):
        top = J(a[1], b[0], c[0] / b[1], c[1] / b[0])
        bot = J(a[0], b[1], c[1] / b[0], c[0] / b[1])
    with working_dps(15):
        e = bx.dzh_h(bx.ball(a), bx.ball(b), *c)
    # the balls of the box reach beyond its rational ends by ~1e-9 relatively (30-bit radii)
    assert abs(float(e.upper()) - float(top)) < 1e-7
    assert abs(float(e.lower()) - float(bot)) < 1e-7
    assert float(bot) < float(top)


def test_dzhanibekov_bound_is_proved_for_the_wing_nut():
    p = prove(build("dzh_h_bound"))
    assert p.status == "proved" and p.certificate().verify() == 0


def test_u0_one_hundredth_fails_for_the_racket_and_large_u0_is_vacuous():
    # f(u0) < u0 iff F(u0) < 2 pi; the library's u_S (0.0151 at c = -1e-6) exceeds 1/100
    p = prove(build("f_u0", {"u0": "1/100"}))
    assert p.status == "fails" and p.certificate().verify() == 0
    assert twist_defect(Parameters(A, B, "-1e-6"), dps=20).u.value > 0.01
    # u0 = 9/10: exp(-2 pi sqrt(ab) + M(u0)) > 1, the corrected upper bound holds trivially
    p = prove(build("thm1_upper_corrected", {"u0": "9/10"}))
    assert p.status == "proved"


def test_surface_prove_delegates_to_the_certified_layer():
    # The front door gives the same certificates as the layer: |h| <= M(1/2) holds at the
    # racket (proved above with its provenance), Theorem 1's printed upper bound is false.
    from riemann_tre import Surface

    s = Surface("12.54", "0.06", "-1/1000000")
    cert = s.prove("h_bound", u=("beta", "1/2"))
    assert cert.verdict == "proved" and cert.verify() == 0
    assert cert.data["region"]["c"] == ["-1/1000000", "-1/1000000"]
    assert s.prove("thm1_upper").verdict == "fails"
    with pytest.raises(ParameterError):
        s.prove("h_bound", u=("0", "1/2"))

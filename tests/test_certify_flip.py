"""Certified Monster flip, Fig. 8 and Dzhanibekov solutions (riemann_tre.certify.flip, .krawczyk).

Every proof is of a statement checked here by an independent method (tanh-sinh quadrature of
Eq. (3) or of the psi integrals in mpmath, closed forms); every counterexample is re-evaluated
by quadrature; tampered certificates are rejected."""

from __future__ import annotations

import copy
import json
from fractions import Fraction

import mpmath
import pytest

from riemann_tre.certify import boxes as bx
from riemann_tre.certify import flip
from riemann_tre.certify.bnb import prove
from riemann_tre.certify.checker import check
from riemann_tre.certify.krawczyk import PROBLEMS, krawczyk
from riemann_tre.certify.krawczyk import check as kcheck
from riemann_tre.certify.registry import build, ids
from riemann_tre.core.precision import working_dps


# ------------------------------------------------------------------ independent references
def omega_integral(a, b, c, lo, hi, dps=30):
    """int_lo^hi omega by tanh-sinh in mpmath (x = lo + (hi - lo) s^2 near the lower end and
    x = hi - (hi - lo) s^2 near the upper end, which removes the 1/sqrt singularities)."""
    with mpmath.workdps(dps):
        a, b, c, lo, hi = (mpmath.mpf(Fraction(v).numerator) / Fraction(v).denominator
                           for v in (a, b, c, lo, hi))
        beta, alpha = -c / b, -a / b

        def w(x, xmb, omx):  # x, x - beta and 1 - x formed without cancellation
            return (1 - b * x) / (b * mpmath.sqrt(x * xmb * omx * (x - alpha)))

        L = hi - lo
        h = mpmath.sqrt(0.5)
        s1 = mpmath.quad(lambda s: w(lo + L * s * s, (lo - beta) + L * s * s,
                                     (1 - lo) - L * s * s) * 2 * L * s, [0, h])
        s2 = mpmath.quad(lambda s: w(hi - L * s * s, (hi - beta) - L * s * s,
                                     (1 - hi) + L * s * s) * 2 * L * s, [0, h])
        return s1 + s2


def psi_precession(a, b, c, dps=30):
    """Delta phi = int_{-pi/2}^{pi/2} (1 - b cos^2)/sqrt((a + b cos^2)(c + b cos^2)) dpsi."""
    with mpmath.workdps(dps):
        a, b, c = (mpmath.mpf(Fraction(v).numerator) / Fraction(v).denominator for v in (a, b, c))

        def f(p):
            k = b * mpmath.cos(p) ** 2
            return (1 - k) / mpmath.sqrt((a + k) * (c + k))

        return 2 * mpmath.quad(f, [0, mpmath.pi / 4, mpmath.pi / 2])


def mid(sol):
    return Fraction(bx.to_fraction(sol.ball.mid()))


TWO_PI = 2 * mpmath.pi


# ------------------------------------------------------------------ Krawczyk
@pytest.mark.parametrize("params", [
    {"a": "8.82", "b": "0.078", "c": "1/1000"},      # skate board, rotating
    {"a": "8.82", "b": "0.078", "c": "-1/1000"},     # skate board, oscillating
    {"a": "12.65", "b": "0.0012", "c": "1e-6"},      # Fig. 9 body: the solution lies below |beta|
])
def test_monster_solution_matches_quadrature(params):
    sol = krawczyk("monster", params)
    assert sol.certificate().verify() == 0
    a, b, c = (Fraction(params[k]) for k in "abc")
    xi = Fraction(0) if c > 0 else -c / b
    with mpmath.workdps(30):  # tilde F(u) = int_{x_i}^u omega = 2 pi at the enclosed u
        assert abs(omega_integral(a, b, c, xi, mid(sol)) - TWO_PI) < 1e-15
    if params["b"] == "0.0012":
        assert sol.hi < abs(c / b)


def test_twist_solution_agrees_with_interval_newton():
    from riemann_tre.certify.newton import newton_u_s

    sol = krawczyk("twist", {"a": "12.54", "b": "0.06", "c": "-1e-6"})
    e = newton_u_s("12.54", "0.06", "-1e-6")
    assert sol.ball.overlaps(e.ball) and sol.certificate().verify() == 0


def test_dzhanibekov_c_N_by_psi_quadrature():
    for N in (1, 3):
        sol = krawczyk("dzhanibekov", {"a": "2.92", "b": "0.097", "N": N})
        with mpmath.workdps(30):
            assert abs(psi_precession("2.92", "0.097", mid(sol)) - TWO_PI * N) < 1e-12


def test_J_closed_form_against_quadrature():
    from riemann_tre.certify.krawczyk import _J

    b, c = Fraction("0.097"), Fraction(1, 100)
    with working_dps(20):
        J = _J(bx.exact(b), bx.exact(c))
    with mpmath.workdps(25):
        ref = mpmath.quad(lambda p: (c.numerator / mpmath.mpf(c.denominator)
                                     + mpmath.mpf("0.097") * mpmath.cos(p) ** 2) ** -1.5,
                          [-mpmath.pi / 2, 0, mpmath.pi / 2])
    assert abs(float(J.mid()) - float(ref)) < 1e-9 * float(ref)


def test_fig8_a_end_and_a_eps0():
    end = krawczyk("twist_a", {"b": "0.0629", "c": "1e-9", "at": "0"})
    e0 = krawczyk("twist_a", {"b": "0.0629", "c": "1e-9", "at": "beta"})
    with mpmath.workdps(30):  # F_a(0) = 2 pi and F_a(|beta|) = 2 pi by quadrature
        assert abs(omega_integral(mid(end), "0.0629", "1e-9", 0, 1) - TWO_PI) < 1e-12
        beta = Fraction("1e-9") / Fraction("0.0629")
        assert abs(omega_integral(mid(e0), "0.0629", "1e-9", beta, 1) - TWO_PI) < 1e-12
    assert 120 < e0.lo < e0.hi < end.lo  # eps > eps0 up to a = 142.9 > 120; the curve ends later


def test_krawczyk_tampered_certificates_rejected(tmp_path):
    cert = krawczyk("dzhanibekov", {"a": "2.92", "b": "0.097", "N": 1}).certificate()
    assert cert.verify() == 0
    d = copy.deepcopy(cert.data)
    d["params"]["a"] = "3"            # another body: K(X) leaves X
    assert kcheck(d)[0] == 3
    d = copy.deepcopy(cert.data)
    d["box"] = ["1/20", "1/10"]       # an interval without the root
    assert kcheck(d)[0] == 3
    d = copy.deepcopy(cert.data)
    d["K"][1] = d["K"][0]             # an enclosure changed
    assert kcheck(d)[0] == 3
    d = copy.deepcopy(cert.data)
    del d["y"]
    assert kcheck(d)[0] == 2
    d = copy.deepcopy(cert.data)
    d["box"] = ["-1/10", "1/10"]      # outside the domain c > 0
    assert kcheck(d)[0] == 2
    # the general checker (riemann-tre verify) accepts the format
    assert check(cert.data).code == 0
    from riemann_tre.certify.checker import check_file

    path = tmp_path / "k.json"
    path.write_text(json.dumps(cert.data))
    assert check_file(str(path)).code == 0


def test_problems_known():
    assert set(PROBLEMS) == {"monster", "twist", "dzhanibekov", "twist_a"}
    with pytest.raises(KeyError):
        krawczyk("nope", {})


# ------------------------------------------------------------------ branch and bound
def test_builders_registered():
    assert set(flip.FLIP_BUILDERS) <= set(ids())


def test_htilde_bound_proved_and_lower_counterexample_by_quadrature():
    p = prove(build("monster_htilde", {"K": "0.45"}))
    assert p.status == "proved" and check(p.certificate().data).code == 0
    low = prove(build("monster_htilde", {"K": "0.3"}))
    assert low.status == "fails" and check(low.certificate().data).code == 0
    pt = low.counterexample
    u, rho = pt.box["u"][0], pt.box["rho"][0]
    a, b = flip.SKATEBOARD
    beta_abs = rho * u
    sign = 1 if pt.chart == "rot" else -1
    c = sign * b * beta_abs
    xi = Fraction(0) if sign > 0 else beta_abs
    with mpmath.workdps(30):  # h~ = sqrt(ab) tilde F(u) - T(u), tilde F by quadrature
        sab = mpmath.sqrt(mpmath.mpf(a.numerator) / a.denominator * b.numerator / b.denominator)
        T = 2 * (mpmath.asinh(1 / mpmath.sqrt(mpmath.mpf(rho.numerator) / rho.denominator))
                 if sign > 0 else mpmath.acosh(1 / mpmath.sqrt(mpmath.mpf(rho.numerator)
                                                                / rho.denominator)))
        ht = sab * omega_integral(a, b, c, xi, u) - T
        assert abs(ht) > 0.3


def test_htilde_enclosure_contains_sampled_values():
    """The box bound (lemma L1) dominates |h~| computed at points of the box."""
    ineq = build("monster_htilde", {"K": "0"})
    for chart in ("rot", "osc"):
        Q = Fraction
        for (u1, u2), (r1, r2) in [((Q(1, 4), Q(1, 2)), (Q(0), Q(1))),
                                   ((Q(0), Q(1, 8)), (Q(1, 4), Q(3, 4)))]:
            box = {"a": ineq.region["a"], "b": ineq.region["b"], "u": (u1, u2), "rho": (r1, r2)}
            with working_dps(15):
                up = ineq.upper(chart, box)
                for i in range(1, 4):
                    for j in range(1, 4):
                        pt = dict(box, u=(u1 + (u2 - u1) * i / 4,) * 2,
                                  rho=(r1 + (r2 - r1) * j / 4,) * 2)
                        assert ineq.at_point(chart, pt) <= up


def test_i_minus_upper_bound_dominates_samples():
    for r1, r2 in [(Fraction(0), Fraction(1, 2)), (Fraction(1, 5), Fraction(2, 5)),
                   (Fraction(1, 2), Fraction(1)), (Fraction(0), Fraction(1))]:
        with working_dps(15):
            up = float(flip._i_upper("osc", r1, r2).upper())
        for k in range(1, 20):
            r = float(r1 + (r2 - r1) * k / 20)
            assert (mpmath.sqrt(1 - r) + r * mpmath.acosh(1 / mpmath.sqrt(r))) <= up


def test_no_flip_below_beta_skateboard_and_fig9_counterexample():
    p = prove(build("monster_no_below"))
    assert p.status == "proved" and check(p.certificate().data).code == 0
    q = prove(build("monster_no_below", {"a": "12.65", "b": "0.0012"}))
    assert q.status == "fails"
    beta = q.counterexample.box["beta"][0]
    a, b = Fraction("12.65"), Fraction("0.0012")
    with mpmath.workdps(30):  # tilde F(|beta|) > 2 pi by quadrature: a solution below |beta|
        assert omega_integral(a, b, b * beta, 0, beta) > TWO_PI


def test_sec5_ab_bound_counterexample_by_quadrature():
    p = prove(build("monster_below_needs_small_ab"))
    assert p.status == "fails" and check(p.certificate().data).code == 0
    ab, beta = p.counterexample.box["ab"][0], p.counterexample.box["beta"][0]
    b = Fraction("0.0012")
    assert ab > Fraction("0.0787083")  # above the printed bound [ln(1 + sqrt 2)/pi]^2
    with mpmath.workdps(30):
        assert omega_integral(ab / b, b, b * beta, 0, beta) > TWO_PI


def test_universal_constant_and_its_sharpness():
    with mpmath.workdps(30):
        ref = mpmath.quad(lambda t: 1 / mpmath.sqrt(t * (1 - t * t)), [0, 0.5, 1])
    with working_dps(20):
        C = flip.c_star()
    assert abs(float(C.mid()) - float(ref)) < 1e-15
    assert prove(build("monster_below_universal")).status == "proved"
    assert prove(build("monster_below_universal", {"ab_min": "0.17416"})).status == "proved"
    assert prove(build("monster_below_universal", {"ab_min": "0.1741"})).status == "fails"


def test_fig8_statements():
    p = prove(build("fig8_above_eps0"))
    assert p.status == "proved"
    cert = p.certificate()
    assert cert.verify() == 0
    # widening the domain is rejected (the charts no longer match the region)
    d = copy.deepcopy(cert.data)
    d["region"]["a"] = ["0", "150"]
    assert check(d).code == 2
    d = copy.deepcopy(cert.data)
    d["leaves"].pop()
    assert check(d).code == 2
    d = copy.deepcopy(cert.data)
    d["leaves"][0]["upper"] = "-1000"
    assert check(d).code == 3
    # beyond a = 142.95 (eps = eps0 there, test above) the statement fails
    assert prove(build("fig8_above_eps0", {"a": ("120", "150")})).status == "fails"
    e = prove(build("fig8_eps0"))
    assert e.status == "proved"
    with mpmath.workdps(30):  # the printed 1.26e-4 is the 3-digit rounding
        assert mpmath.nstr(mpmath.asin(mpmath.sqrt(mpmath.mpf("1e-9") / mpmath.mpf("0.0629"))),
                           3) == "0.000126"
    assert prove(build("fig8_eps0", {"printed": "1.27e-4"})).status == "fails"


def test_sup5_ab_value():
    assert prove(build("sup5_ab_value")).status == "proved"
    assert prove(build("sup5_ab_value", {"printed": "0.078"})).status == "fails"


def test_htilde_full_interval_and_counterexample_by_quadrature():
    p = prove(build("monster_htilde_full"))
    assert p.status == "proved" and check(p.certificate().data).code == 0
    low = prove(build("monster_htilde_full", {"K": "1.2"}), max_leaves=2000)
    assert low.status == "fails"
    pt = low.counterexample
    assert pt.chart.startswith("far_")
    u, beta_abs = pt.box["u"][0], pt.box["beta"][0]
    a, b = flip.SKATEBOARD
    sign = 1 if pt.chart == "far_rot" else -1
    xi = Fraction(0) if sign > 0 else beta_abs
    with mpmath.workdps(30):
        sab = mpmath.sqrt(mpmath.mpf(a.numerator) / a.denominator * b.numerator / b.denominator)
        t = mpmath.sqrt(mpmath.mpf(u.numerator * beta_abs.denominator)
                        / (u.denominator * beta_abs.numerator))
        T = 2 * (mpmath.asinh(t) if sign > 0 else mpmath.acosh(t))
        ht = sab * omega_integral(a, b, sign * b * beta_abs, xi, u) - T
    assert ht > 1.2


def test_htilde_full_far_enclosure_contains_sampled_values():
    ineq = build("monster_htilde_full", {"K": "0"})
    Q = Fraction
    for chart in ("far_rot", "far_osc"):
        for (u1, u2), (b1, b2) in [((Q(1, 2), Q(1)), (Q(0), Q(1, 4))),
                                   ((Q(3, 4), Q(7, 8)), (Q(1, 16), Q(1, 8)))]:
            box = {"a": ineq.region["a"], "b": ineq.region["b"], "u": (u1, u2), "beta": (b1, b2)}
            with working_dps(15):
                up = ineq.upper(chart, box)
                for i in range(0, 5):
                    for j in range(1, 5):
                        pt = dict(box, u=(u1 + (u2 - u1) * i / 4,) * 2,
                                  beta=(b1 + (b2 - b1) * j / 4,) * 2)
                        assert ineq.at_point(chart, pt) <= up


def test_krawczyk_over_a_parameter_box():
    box = krawczyk("dzhanibekov", {"a": "2.91:2.93", "b": "0.097", "N": 1})
    cert = box.certificate()
    assert cert.verify() == 0 and cert.data["params"]["a"] == "291/100:293/100"
    for a in ("2.91", "2.92", "2.93"):  # each body's own c_1 lies in the box's enclosure
        pt = krawczyk("dzhanibekov", {"a": a, "b": "0.097", "N": 1})
        assert box.lo < pt.lo and pt.hi < box.hi
    d = copy.deepcopy(cert.data)
    d["params"]["a"] = "2:4"  # a widened parameter box is not covered by the stored proof
    assert kcheck(d)[0] == 3

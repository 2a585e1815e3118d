"""The front door (``Surface``, ``Body``) against answers from outside the code under test.

Provenance of the expected values:

* exact rational arithmetic on the inputs (``alpha = -a/b``, ``beta = -c/b``, Eq. 4; ``c`` of
  Eq. 1 along a principal axis);
* direct mpmath tanh-sinh quadrature of the integrand of omega with the endpoint square roots
  removed by hand (``x = 1 - s^2``, ``x = t^2``), nothing of the library involved;
* closed forms: ``int_u^1 dx/x = -ln u``; ``Res_{inf_eps} omega = -i eps`` and, on the
  separatrix, ``Res_0 omega = +-1/sqrt(ab)`` (main text after Fig. 3); the ``c -> 0`` limit
  ``2 pi i / sqrt(ab)`` of the period; the Lemma of Sup. Sec. III (zero period of
  delta-tilde); Picard-Lefschetz for the u-loop; ``|<sigma, delta>| = 1`` for a basis of the
  first homology of a torus;
* the defining equations of the effects (``Delta phi(eps_S) = 2 pi``, Eq. 2-3; ``F(x_i) -
  F(sin^2 eps) = 2 pi``, Eq. 7), evaluated by a different function than the solver's;
* the period of the free rigid body in Jacobi's form, Landau & Lifshitz, Mechanics, Sec. 37:
  ``T = 4 K(k) sqrt(I1 I2 I3 / ((I3 - I2)(M^2 - 2 E I1)))``, evaluated with ``mpmath.ellipk``.
"""

from __future__ import annotations

from fractions import Fraction
from html import escape

import mpmath
import pytest

from riemann_tre import Body, DomainError, ParameterError, Parameters, Surface
from riemann_tre.api import CLoop, Cycle, Flip, MonsterFlip, ResidueSum, Twist, ULoop
from riemann_tre.effects.tre import TwistSolution
from riemann_tre.geometry.paths import Segment
from tests.helpers import agree

RACKET = ("12.54", "0.06")  # a, b of the racket (Table 1)
OSC = Surface(*RACKET, "-1e-3")  # beta = 1/60
ROT = Surface(*RACKET, "0.01")  # beta = -1/6


def omega_quad(a, b, c, lo, hi, dps):
    """int_lo^hi omega by mpmath alone, split at the midpoint: x = lo + t^2 below it and
    x = 1 - s^2 above (``hi = 1``), so no singular end is left for tanh-sinh; when ``lo`` is
    the branch point 0 or beta, its factor of P is t^2 exactly."""

    def num(v):
        v = Fraction(v) if isinstance(v, Fraction) else v
        return mpmath.mpf(v.numerator) / v.denominator if isinstance(v, Fraction) else mpmath.mpf(v)

    with mpmath.workdps(dps + 15):
        a, b, c, lo, hi = (num(v) for v in (a, b, c, lo, hi))
        alpha, beta = -a / b, -c / b

        def f(x):
            return (1 - b * x) / b

        def near_one(s):  # x = 1 - s^2, dx = -2 s ds, sqrt(1 - x) = s
            x = 1 - s * s
            return 2 * f(x) / mpmath.sqrt(x * (x - beta) * (x - alpha))

        def near_lo(t):  # x = lo + t^2, dx = 2 t dt
            x = lo + t * t
            f0 = t * t if lo == 0 else x
            fb = t * t if lo == beta else x - beta
            return 2 * t * f(x) / mpmath.sqrt(f0 * fb * (1 - x) * (x - alpha))

        assert hi == 1
        mid = (lo + hi) / 2
        return (mpmath.quad(near_lo, [0, mpmath.sqrt(mid - lo)])
                + mpmath.quad(near_one, [0, mpmath.sqrt(1 - mid)]))


# --- parameters, branch points, cuts -----------------------------------------------------------
def test_decimal_strings_are_exact_and_floats_are_their_binary_value():
    s = Surface("0.1", "0.3", "-0.01")
    assert s.alpha == Fraction(-1, 3) and s.beta == Fraction(1, 30)
    assert s.ab == Fraction(3, 100)
    f = Surface(0.1, 0.3, -0.01)
    assert f.alpha == -Fraction(0.1) / Fraction(0.3) != Fraction(-1, 3)


def test_branch_points_and_cuts_follow_the_sign_of_c():
    assert OSC.branch_points == (Fraction(-209), Fraction(1, 60), 0, 1)
    assert OSC.branch_points.ordered() == (Fraction(-209), 0, Fraction(1, 60), 1)
    assert ROT.branch_points.ordered() == (Fraction(-209), Fraction(-1, 6), 0, 1)
    cuts = {c.name: (c.start, c.end) for c in ROT.cuts}
    assert cuts == {"0-beta": (0, Fraction(-1, 6)), "alpha-(-inf)": (Fraction(-209), -mpmath.inf),
                    "1-(+inf)": (1, mpmath.inf)}
    assert Surface(*RACKET).regime == "separatrix" and Surface(*RACKET).beta == 0
    assert (OSC.regime, ROT.regime) == ("oscillating", "rotating")


def test_surface_validates_and_accepts_parameters():
    with pytest.raises(ParameterError, match="c must satisfy"):
        Surface("12.54", "0.06", "13")
    with pytest.raises(ParameterError, match="b must satisfy"):
        Surface("1", "1.5")
    with pytest.raises(ParameterError):
        Surface(Parameters(*RACKET), "0.1")
    assert Surface(Parameters(*RACKET, "-1e-3")) == OSC
    assert OSC.with_c("0.01") == ROT and hash(OSC.with_c("0.01")) == hash(ROT)
    assert repr(OSC) == "Surface('12.54', '0.06', '-1e-3')"


# --- F, integrate ---------------------------------------------------------------------------
def test_F_against_direct_quadrature():
    for s, u in ((OSC, "0.3"), (ROT, "0.05"), (Surface("2.92", "0.097", "1e-6"), "0.5")):
        r = s.F(u, dps=25)
        ref = omega_quad(s.params.a_in, s.params.b_in, s.params.c_in, u, 1, 25)
        assert r.rigorous and agree(r.value, ref, 24)
    assert OSC.F(1, dps=20).value == 0  # the empty integral


def test_integrate_omega_and_dx_over_x():
    r = OSC.integrate(Segment("0.3", 1), dps=25)
    assert agree(r.value, omega_quad(*RACKET, "-1e-3", "0.3", 1, 25), 24)
    ln = OSC.integrate(Segment("0.3", 1), form="dx/x", dps=25)
    with mpmath.workdps(40):
        assert agree(ln.value, -mpmath.log(mpmath.mpf("0.3")), 24)
    with pytest.raises(ParameterError, match="form must be"):
        OSC.integrate(Segment("0.3", 1), form="dx/z")


def test_h_is_sqrt_ab_F_plus_log_u():
    """Eq. 5, with F from the direct quadrature."""
    with mpmath.workdps(45):
        ref = (mpmath.sqrt(mpmath.mpf("12.54") * mpmath.mpf("0.06"))
               * omega_quad(*RACKET, "-1e-3", "0.3", 1, 25) + mpmath.log(mpmath.mpf("0.3")))
    assert agree(OSC.h("0.3", dps=25).value, ref, 23)


# --- cycles and periods -----------------------------------------------------------------------
def test_cycles_close_and_form_a_basis():
    d, sg = OSC.cycle("delta"), OSC.cycle("sigma")
    assert isinstance(d, Cycle) and d.radius == OSC.default_radius() == "0.129"
    assert d.closed() and sg.closed()
    assert abs(sg.intersection(d)) == 1  # a basis of H_1 of the torus
    dt = ROT.cycle("delta-tilde")
    assert Fraction(dt.radius) < abs(ROT.beta) and dt.closed()
    assert [sheet for _, sheet in dt.sheets()] == [1, -1, 1]  # one sheet change per crossing
    with pytest.raises(DomainError, match="c > 0"):
        OSC.cycle("delta-tilde")
    with pytest.raises(ParameterError, match="unknown cycle"):
        OSC.cycle("epsilon")  # type: ignore[arg-type]


def test_default_radii_lie_in_their_annuli():
    assert ROT.default_radius("delta-tilde") == "0.0833"  # |beta|/2 = 1/12
    wide = Surface("2", "0.5", "1.5")  # c > b: |beta| = 3, all of (0, 1) lies inside it
    with pytest.raises(DomainError, match="no room for delta"):
        wide.default_radius("delta")
    assert wide.default_u() == "0.5"
    cramped = Surface("0.5", "0.9", "-0.6")  # beta = 2/3 > |alpha| = 5/9: no delta, c < 0
    with pytest.raises(DomainError):
        cramped.default_u()
    assert cramped._repr_png_() is None  # nothing to draw; the HTML table remains
    assert "5/9" in cramped._repr_html_()


def test_a_cycle_belongs_to_its_surface():
    with pytest.raises(DomainError, match="lies on"):
        ROT.period(OSC.cycle("delta"))
    with pytest.raises(DomainError, match="lies on"):
        ROT.integrate(OSC.cycle("sigma"))
    with pytest.raises(DomainError, match="different surfaces"):
        ROT.cycle("sigma").intersection(OSC.cycle("delta"))


def test_three_routes_to_the_delta_period_agree():
    closed = OSC.period("delta", dps=20)
    trap = OSC.period("delta", method="trapezoid", dps=20)
    path = OSC.period(OSC.cycle("delta", "0.4"), dps=20)
    assert closed.rigorous
    for r in (trap, path):
        assert abs(r.value - closed.value) < mpmath.mpf(10) ** -19
    with mpmath.workdps(30):
        assert agree(OSC.k(dps=20).value, closed.value / (2j * mpmath.pi), 19)


def test_delta_period_tends_to_the_residue_of_the_separatrix():
    near = Surface(*RACKET, "-1e-14").period("delta", dps=20).value
    with mpmath.workdps(30):
        limit = 2j * mpmath.pi / mpmath.sqrt(mpmath.mpf("12.54") * mpmath.mpf("0.06"))
        assert abs(near - limit) < mpmath.mpf(10) ** -11
    on = Surface(*RACKET).period("delta", dps=20).value
    with mpmath.workdps(30):
        assert agree(on, limit, 19)


def test_sigma_period_is_twice_F_from_beta():
    closed = OSC.period("sigma", dps=20)
    path = OSC.period("sigma", method="path", dps=20)
    assert abs(path.value - closed.value) < mpmath.mpf(10) ** -18
    lo = omega_quad(*RACKET, "-1e-3", Fraction(1, 60), 1, 20)  # the complete integral
    with mpmath.workdps(30):
        assert agree(closed.value, 2 * lo, 18)


def test_sigma_as_a_cycle_follows_the_precision_asked():
    """The chain of sigma starts at the rounded beta; at 45 digits it must be made again."""
    sg = OSC.cycle("sigma")
    closed = OSC.period("sigma", dps=45)
    by_cycle = OSC.period(sg, dps=45)
    by_integrate = OSC.integrate(sg, dps=45)
    for r in (by_cycle, by_integrate):
        assert abs(r.value - closed.value) < mpmath.mpf(10) ** -43


def test_delta_tilde_has_zero_period():
    """Lemma of Sup. Sec. III: twice round 0 only, the period vanishes."""
    for method in ("trapezoid", "path"):
        assert abs(ROT.period("delta-tilde", method=method, dps=15).value) < 1e-14
    with pytest.raises(ParameterError, match="no closed form"):
        ROT.period("delta-tilde", method="closed-form")


def test_residues():
    res = OSC.residues(dps=15)
    assert isinstance(res, ResidueSum) and set(res.residues) == {"inf+", "inf-"}
    assert abs(res.residues["inf+"].value + 1j) < 1e-14
    assert abs(res.residues["inf-"].value - 1j) < 1e-14
    sep = Surface(*RACKET).residues(dps=15)
    with mpmath.workdps(30):
        r0 = 1 / mpmath.sqrt(mpmath.mpf("12.54") * mpmath.mpf("0.06"))
    assert abs(sep.residues["0+"].value - r0) < 1e-14
    assert abs(sep.residues["0-"].value + r0) < 1e-14
    assert abs(sep.sum) < 1e-13


def test_named_results_are_the_library_ones():
    """The front door returns the library's dataclasses (no copies of them in the api)."""
    from riemann_tre.integrals import monodromy, residues

    assert ResidueSum is residues.ResidueSum
    assert ULoop is monodromy.ULoop and CLoop is monodromy.CLoop
    assert type(OSC.u_loop("0.3", dps=15)) is monodromy.ULoop
    assert type(OSC.residues(dps=15)) is residues.ResidueSum


# --- monodromy -------------------------------------------------------------------------------
def test_u_loop_picard_lefschetz():
    out = OSC.u_loop("0.3", dps=15)
    assert isinstance(out, ULoop) and out.end_sheet == 1
    per = OSC.period("delta", dps=15).value
    assert abs(out.jump + per) < 1e-13  # F jumps by minus the period of delta
    one, two = ROT.u_loop("0.05", dps=15), ROT.u_loop("0.05", turns=2, dps=15)
    assert one.end_sheet == -1 and two.end_sheet == 1
    with mpmath.workdps(30):
        ref = 2 * (omega_quad(*RACKET, "0.01", 0, 1, 20) - omega_quad(*RACKET, "0.01", "0.05", 1,
                                                                      20))
    assert abs(one.jump - ref) < 1e-13
    assert abs(two.jump) < 1e-13  # no logarithm below |beta|


@pytest.mark.slow
def test_c_loop_matrix_is_the_predicted_one():
    out = OSC.c_loop(steps=8, dps=15)
    assert isinstance(out, CLoop) and out.matrix == out.predicted and out.residual < 1e-6
    assert abs(out.intersection_sigma_delta) == 1


# --- the effects -----------------------------------------------------------------------------
def test_twist_solves_its_defining_equation():
    tw = Surface(*RACKET, "-1e-12").twist(dps=20)
    assert isinstance(tw, Twist) and isinstance(tw.solution, TwistSolution)
    assert tw.region == "above |beta|" and tw.epsilon.rigorous
    dphi = Surface(*RACKET, "-1e-12").delta_phi(tw.epsilon.value, dps=20)
    with mpmath.workdps(30):
        assert abs(dphi.value - 2 * mpmath.pi) < mpmath.mpf(10) ** -17


def test_monster_solves_eq8():
    for c, start in (("1e-6", 0), ("-1e-6", "beta")):
        s = Surface("8.82", "0.078", c)
        m = s.monster(dps=20)
        assert isinstance(m, MonsterFlip)
        with mpmath.workdps(30):
            u = mpmath.sin(m.epsilon.value) ** 2
        F_start, F_u = s.F(start, dps=25).value, s.F(u, dps=25).value
        with mpmath.workdps(30):
            assert abs(F_start - F_u - 2 * mpmath.pi) < mpmath.mpf(10) ** -17


def test_flip_is_the_integral_from_0_to_1():
    s = Surface("2.92", "0.097", "1e-3")
    fl = s.flip(dps=20)
    assert isinstance(fl, Flip) and fl.precession.rigorous
    ref = omega_quad("2.92", "0.097", "1e-3", 0, 1, 20)
    assert agree(fl.precession.value, ref, 19)
    with mpmath.workdps(30):
        assert agree(fl.turns.value, ref / (2 * mpmath.pi), 19)
    with pytest.raises(DomainError, match="rotating"):
        OSC.flip()


# --- Body -------------------------------------------------------------------------------------
def landau_lifshitz_period(Ix, Iy, Iz, J, dps=30):
    """T of the body-frame motion (Landau & Lifshitz, Sec. 37), I3 > I2 > I1 and for
    M^2 < 2 E I2 the roles of I1 and I3 exchanged."""
    with mpmath.workdps(dps):
        Jx, Jy, Jz = (mpmath.mpf(Fraction(v).numerator) / Fraction(v).denominator for v in J)
        I1, I2, I3 = (mpmath.mpf(v) for v in (Iz, Iy, Ix))
        M2 = Jx**2 + Jy**2 + Jz**2
        E2 = Jx**2 / I3 + Jy**2 / I2 + Jz**2 / I1
        if M2 < E2 * I2:
            I1, I3 = I3, I1
        m = (I2 - I1) * (E2 * I3 - M2) / ((I3 - I2) * (M2 - E2 * I1))
        return 4 * mpmath.ellipk(m) * mpmath.sqrt(I1 * I2 * I3 / ((I3 - I2) * (M2 - E2 * I1)))


def test_body_c_along_the_principal_axes():
    """Eq. 1: J along y gives c = 0, along x c = -b, along z c = a (exact)."""
    assert Body((3, 2, 1), momentum=(0, 5, 0)).c == 0
    assert Body((3, 2, 1), momentum=(7, 0, 0)).c == -Fraction(1, 3)
    assert Body((1, 3, 2), momentum=(2, 0, 0)).c == 1  # input order: I_z = 1 comes first
    assert Body((3, 2, 1)).c is None and Body((3, 2, 1)).regime is None


def test_body_omega_is_momentum_over_inertia():
    by_j = Body(("0.012", "0.123", "0.113"), momentum=("0.012", "0.0123", "0.113"))
    by_w = Body(("0.012", "0.123", "0.113"), omega=(1, "0.1", 1))
    assert by_j.c == by_w.c and by_j.surface() == by_w.surface()
    assert by_w.angular_momentum() == tuple(Fraction(x) for x in ("0.012", "0.0123", "0.113"))
    with pytest.raises(ParameterError, match="not both"):
        Body((3, 2, 1), momentum=(1, 0, 0), omega=(1, 0, 0))


def test_body_surface_is_the_surface_of_its_a_b_c():
    body = Body((3, 2, 1), momentum=("1.0", "0.2", "0.1"))
    s = body.surface()
    assert (s.a, s.b, s.c) == (body.a, body.b, body.c) == (1, Fraction(1, 3), Fraction(-97, 315))
    assert body.surface(c="0.1") == Surface(1, Fraction(1, 3), "0.1")
    with pytest.raises(ParameterError, match="no state"):
        Body((3, 2, 1)).surface()


@pytest.mark.parametrize("J", [("1.0", "0.2", "0.1"), ("0.1", "0.2", "1.0")])
def test_body_period_against_jacobi(J):
    per = Body((3, 2, 1), momentum=J).period(dps=25)
    assert agree(per.T.value, landau_lifshitz_period(3, 2, 1, J), 24)


# --- rich display -----------------------------------------------------------------------------
def test_html_reprs_show_the_numbers():
    html = OSC._repr_html_()
    assert "1/60" in html and "-209" in html and "oscillating" in html and "<table>" in html
    assert "upper sheet" in OSC.cycle("sigma")._repr_html_()
    assert "lower sheet" in ROT.cycle("delta-tilde")._repr_html_()
    body = Body((3, 2, 1), momentum=("1.0", "0.2", "0.1"))._repr_html_()
    assert "-97/315" in body and "oscillating" in body
    twist = Surface(*RACKET, "-1e-12").twist(dps=15)
    tw = twist._repr_html_()
    assert "theorem1_upper" in tw and "above |beta|" in tw
    assert list(twist.bounds)[:2] == ["theorem1_hypothesis", "theorem1_lower"]
    for name, b in twist.bounds.items():  # each bound of the paper's plug-in, with its verdict
        assert f"{name}</th><td><code>holds = {b.holds}: {escape(b.statement)}" in tw
    assert "Res at inf+" in OSC.residues(dps=15)._repr_html_()
    assert "turns" in ROT.flip(dps=15)._repr_html_()
    assert "end sheet" in OSC.u_loop(dps=15)._repr_html_()
    assert "Res at 0+" in Surface(*RACKET).residues(dps=15)._repr_html_()
    assert "approximation" in Surface("8.82", "0.078", "1e-6").monster(dps=15)._repr_html_()


@pytest.mark.slow
def test_png_reprs():
    pytest.importorskip("matplotlib")
    png = ROT._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert OSC.cycle("delta")._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
    assert OSC.cycle("sigma")._repr_png_() is None
    ax = ROT.plot("0.05")  # u < |beta|: the cycle is delta-tilde, on both sheets
    gids = {str(a.get_gid()) for a in ax.get_children()}
    assert any(g.startswith("cycle:delta-tilde:upper") for g in gids)
    assert any(g.startswith("cycle:delta-tilde:lower") for g in gids)
    import matplotlib.pyplot as plt

    plt.close(ax.figure)


@pytest.mark.slow
def test_every_drawing_method_draws():
    """Surface.plot_sheets / plot_domain / picture and the figure door reach the renderers of
    the split figures package (two panels each, PNG bytes out)."""
    pytest.importorskip("matplotlib")
    import matplotlib.pyplot as plt

    from riemann_tre.api import figures

    sheets = OSC.plot_sheets(n=9)
    assert [ax.name for ax in sheets.axes] == ["3d", "3d"]
    domain = ROT.plot_domain(n=16)
    assert len(domain.axes) >= 2 and figures.png(domain, dpi=20)[:4] == b"\x89PNG"
    assert OSC.picture("0.3", dpi=30)._repr_png_()[:4] == b"\x89PNG"
    assert figures.show(OSC.plot("0.3"), dpi=30)._repr_png_()[:4] == b"\x89PNG"
    ax = figures.phase_space(12, "0.05")
    assert figures.figure_of(ax) is ax.figure
    for fig in (sheets, domain, ax.figure):
        plt.close(fig)


# Surface.krawczyk: the certified one-variable solutions, checked against the library's own
# solvers (mpmath/Arb Newton on the incomplete integral, another route than the Krawczyk
# operator on certify.boxes' Carlson enclosures) and against the defining equation.
def test_krawczyk_twist_encloses_the_twist_solver():
    s = Surface("12.54", "0.06", "-1/1000000")
    sol = s.krawczyk("twist")
    u = s.twist(dps=30).solution.u.value
    assert sol.lo < Fraction(mpmath.nstr(u, 35)) < sol.hi
    assert sol.certificate().verify() == 0


def test_krawczyk_monster_encloses_the_monster_solver():
    s = Surface("8.82", "0.078", "1/1000")
    sol = s.krawczyk("monster", dps=40)
    u = s.monster(dps=40).solution.u.value
    assert sol.lo < Fraction(mpmath.nstr(u, 40)) < sol.hi


def test_krawczyk_dzhanibekov_solves_its_equation():
    # the unknown is c: the surface's own c is ignored, N is given
    sol = Surface("2.92", "0.097", "1/100").krawczyk("dzhanibekov", N=1)
    from riemann_tre.effects.dzhanibekov import flip_precession

    c = (sol.lo + sol.hi) / 2
    dphi = flip_precession(Parameters("2.92", "0.097", c), dps=30)
    # Delta phi is decreasing with |d Delta phi/dc| < 1e3 here: width 1e-10 -> < 1e-6 off
    assert abs(dphi.value - 2 * mpmath.pi) < mpmath.mpf("1e-6")
    assert sol.hi - sol.lo < Fraction(1, 10**9)


@pytest.mark.parametrize("problem, kw, words", [
    ("nonsense", {}, "allowed: monster, twist, dzhanibekov, twist_a"),
    ("dzhanibekov", {}, "needs N"),
    ("twist", {"b": "0.5:0.4"}, "empty interval"),
    ("twist_a", {"at": "1"}, "at must be"),
])
def test_krawczyk_bad_input_is_a_parameter_error(problem, kw, words):
    with pytest.raises(ParameterError, match=words):
        Surface("12.54", "0.06", "1/1000000").krawczyk(problem, **kw)

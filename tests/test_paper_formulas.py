"""The paper's formulas as printed live in ``paper_checks.formulas`` (issue 9), and reach the
library's output only through the ``riemann_tre.annotations`` plug-ins.

Known answers: closed forms evaluated independently in mpmath at higher precision (the
identity ln(1 + sqrt 2) = asinh(1) for the bound on ab of Sup. Sec. V).
"""

from __future__ import annotations

import pathlib

import mpmath
import pytest

from paper_checks import formulas as pf
from riemann_tre import ParameterError, Parameters
from riemann_tre.effects import annotations as ann

#: Names and printed formulas that moved out of the library; they must not come back.
MOVED = ("paper_bounds", "PaperBounds", "ab_bound_below", "paper_approximation",
         "flip_approximation", "monster_approximation", "twist_bounds", "TWIST_BOUNDS",
         "ln(4b/c) + 2 ln 2", "2\\ln 2]\\,/\\sqrt{ab}", "Sup. Eq. epsi",
         "approximation (Sup. Sec. V)", "\\pi\\sqrt{ac}$", "sqrt(|beta|)/2 exp")


def test_the_library_does_not_know_the_printed_formulas():
    root = pathlib.Path(__file__).parents[1] / "riemann_tre"
    found = [(f.relative_to(root).as_posix(), name) for f in sorted(root.rglob("*.py"))
             for name in MOVED if name in f.read_text()]
    assert found == []


def test_ab_bound_below_is_asinh1_squared_over_pi_squared():
    r = pf.ab_bound_below(dps=40)
    with mpmath.workdps(60):
        ref = (mpmath.asinh(1) / mpmath.pi) ** 2
        assert abs(r.value - ref) <= r.error < mpmath.mpf(10) ** -40
    assert mpmath.nstr(r.value, 2) == "0.079"  # "of the order of 0.079"


@pytest.mark.parametrize("c", ["1e-8", "0.05", "1e-300"])
def test_flip_approximation_is_the_printed_closed_form(c):
    p = Parameters("2.92", "0.097", c)
    r = pf.flip_approximation(p, dps=30)
    with mpmath.workdps(60):
        a, b, cc = (mpmath.mpf(x) for x in ("2.92", "0.097", c))
        ref = (mpmath.log(4 * b / cc) + 2 * mpmath.log(2)) / mpmath.sqrt(a * b)
        assert abs(r.value - ref) <= r.error < mpmath.mpf(10) ** -30 * abs(ref)


@pytest.mark.parametrize("c,region", [("1e-6", "u > |beta|"), ("-1e-6", "u > |beta|"),
                                      ("1e-5", "u < |beta|")])
def test_monster_approximation_is_the_printed_closed_form(c, region):
    p = Parameters("8.82", "0.078", c)
    r = pf.monster_approximation(p, region, dps=30)
    with mpmath.workdps(60):
        a, b, cc = (mpmath.mpf(x) for x in ("8.82", "0.078", c))
        ref = (mpmath.pi * mpmath.sqrt(a * cc) if region == "u < |beta|" else
               mpmath.sqrt(abs(cc) / b) / 2 * mpmath.exp(mpmath.pi * mpmath.sqrt(a * b)))
        assert abs(r.value - ref) <= r.error < mpmath.mpf(10) ** -30 * abs(ref)
    with pytest.raises(ParameterError):
        pf.monster_approximation(p, "above", dps=15)


def test_merge_joins_bounds_and_keeps_the_last_approximation():
    one = ann.Annotation(bounds={"x": ann.Check("x < 1", True, 0, 1)}, approx=2,
                         approx_formula="two")
    two = ann.Annotation(bounds={"y": ann.Check("y < 1", False, 3, 1)})
    three = ann.Annotation(approx=3, approx_formula="three")
    m = ann.merge([one, two, three])
    assert list(m.bounds) == ["x", "y"] and (m.approx, m.approx_formula) == (3, "three")
    assert ann.merge([]) == ann.Annotation()
    with pytest.raises(ValueError, match="unknown effect"):
        ann.plugins("wobble")


def test_the_paper_plugins_are_installed_and_answer():
    from riemann_tre.effects.monster import monster_flip

    assert len(ann.plugins("twist")) == len(ann.plugins("flip")) == 1
    p = Parameters("8.82", "0.078", "-1e-6")
    sol = monster_flip(p, dps=20)
    a = ann.annotate("monster", p, sol, 20)
    assert a.bounds == {} and a.approx_formula == pf.MONSTER_FORMULAS[sol.region][0]
    assert a.approx.value == pf.monster_approximation(p, sol.region, dps=20).value


def test_api_results_read_the_plugins():
    from riemann_tre import Surface

    fl = Surface("2.92", "0.097", "1e-8").flip(dps=15)
    assert fl.approx == pf.flip_approximation(fl.surface.params, dps=15).value
    assert "approximation" in fl._repr_html_()
    mo = Surface("12.65", "0.0012", "1e-5").monster(dps=15)
    assert mo.region == "u < |beta|" and mo.approx == pf.monster_approximation(
        mo.params, "u < |beta|", dps=15).value


def test_figures_draw_an_approximation_only_when_given():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    import riemann_tre.figures as fg

    cur = fg.flip_curve("2.92", "0.097", [1e-12, 1e-8])
    assert cur.approx is None and mpmath.isnan(cur.offset)
    fig = fg.flip_curve_figure(cur)
    gids = {ln.get_gid() for ax in fig.axes for ln in ax.get_lines()}
    assert "dphi" in gids and "approximation" not in gids and "error:approximation" not in gids
    plt.close(fig)
    mc = fg.monster_curve("12.65", "0.0012", [1e-8, 1e-6])
    assert mc.approx is None
    fig = fg.monster_figure([[mc]], [None])
    gids = {ln.get_gid() for ax in fig.axes for ln in ax.get_lines()}
    assert "eps:c>0" in gids and "approx:c>0" not in gids
    plt.close(fig)

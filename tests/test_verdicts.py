"""The certified atlas of real bodies (issue 22): cells, the tiny campaign, the judge, the map,
the report's claims with and without the folder.

Known answers: the verdicts are re-judged by the independent checker (riemann_tre.judge), and
cross-checked against mpmath quadrature of the definition of F (Eq. 3 / the form omega of the
paper) at bodies of the cells; the geometry of the cells against the exact definitions
x = a/(1 + a), y = b (a + 2)."""

from __future__ import annotations

import copy
import json
import random
from fractions import Fraction as Q
from pathlib import Path
from typing import Any

import mpmath
import pytest

from riemann_tre.core.errors import ParameterError
from riemann_tre.core.precision import working_dps
from riemann_tre.judge import check
from riemann_tre.sweep import boundary as VB
from riemann_tre.sweep import counterexamples as CX
from riemann_tre.sweep import verdict_maps as VM
from riemann_tre.sweep import verdicts as V

TINY: dict[str, Any] = dict(base=4, min_side=Q(1, 4), edge_min=Q(1, 4), max_leaves=60,
                            engine="serial", progress=False)


def F_quad(a: Q, b: Q, c: Q, u: Q) -> mpmath.mpf:
    """F(u) = int_u^1 (1/b)(1 - bx)/sqrt(x (x - beta)(1 - x)(x - alpha)) dx by tanh-sinh
    quadrature of the definition (alpha = -a/b, beta = -c/b)."""
    def mp(v: Q) -> mpmath.mpf:
        return mpmath.mpf(v.numerator) / v.denominator

    with working_dps(30):
        B, U, d, L = mp(b), mp(u), mp(u + c / b), mp(1 - u)  # d = u - beta >= 0, exactly
        al = -mp(a) / B

        def w(t: mpmath.mpf) -> mpmath.mpf:  # x = u + t: x - beta = t + d, 1 - x = L - t
            x = U + t
            return (1 - B * x) / (B * mpmath.sqrt(x * (t + d) * (L - t) * (x - al)))

        return +mpmath.quad(w, [0, L / 2, L])


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("atlas")
    V.run_verdicts("thm1_lower", root, **TINY)
    V.run_verdicts("f_u0", root, **{**TINY, "edge_min": Q(1, 8)})
    return root


# -- geometry ---------------------------------------------------------------------------------
def test_cell_box_holds_every_body_of_the_cell() -> None:
    rng = random.Random(22)
    for _ in range(200):
        x0 = Q(rng.randrange(1, 60), 64)
        y0 = Q(rng.randrange(1, 60), 64)
        cell = V.Cell(x0, x0 + Q(1, 64), y0, y0 + Q(1, 64))
        box = V.cell_box(cell)
        x = cell.x0 + (cell.x1 - cell.x0) * Q(rng.randrange(0, 101), 100)
        y = cell.y0 + (cell.y1 - cell.y0) * Q(rng.randrange(0, 101), 100)
        a = x / (1 - x)  # the inverse of x = a/(1 + a)
        b = y / (a + 2)  # and of y = b (a + 2)
        assert V.to_xy(a, b) == (x, y)
        assert V.in_cell(cell, a, b)
        assert box["a"][0] <= a <= box["a"][1] and box["b"][0] <= b <= box["b"][1]
        assert b <= 1 / (a + 2)  # a real body (y <= 1)


def test_refinement_tiles_and_edges() -> None:
    c = V.Cell(Q(1, 4), Q(1, 2), Q(1, 4), Q(1, 2))
    kids = V.children(c, Q(1, 64))
    assert len(kids) == 4 and sum(k.area for k in kids) == c.area
    strip = V.Cell(Q(1, 4), Q(1, 4) + Q(1, 64), Q(1, 4), Q(1, 2))  # long and thin: halved across
    kids = V.children(strip, Q(1, 64))
    assert len(kids) == 2 and all(k.x0 == strip.x0 and k.x1 == strip.x1 for k in kids)
    edge = V.Cell(Q(0), Q(1, 4), Q(1, 4), Q(1, 2))
    assert edge.edges == ("a = 0",)
    kids = V.children(edge, Q(1, 64))
    assert [k.x0 for k in kids] == [0, Q(1, 8)] and kids[0].edges and not kids[1].edges
    assert V.children(V.Cell(Q(0), Q(1, 64), Q(1, 4), Q(1, 2)), Q(1, 64)) == []
    with pytest.raises(ValueError):
        V.cell_box(edge)


# -- the tiny campaign ------------------------------------------------------------------------
def test_tiny_campaign_certificates_stand(tiny: Path) -> None:
    index = V.load_index(tiny, "thm1_lower")
    assert index is not None
    sm = index["summary"]
    assert sm["covers"] == "1"  # the final cells tile the square
    assert sm["count"]["proved"] == 6 and sm["count"]["fails"] == 0
    assert sm["area_exact"]["proved"] == "3/8"  # x in [1/4, 3/4], y in [1/4, 1]
    for r in index["cells"]:
        if r["verdict"] != "proved":
            assert r["reason"].startswith("edge")
            continue
        data = json.loads((tiny / "thm1_lower" / r["certificate"]).read_text())
        assert check(data).code == 0  # the independent checker, again
        cell = V.Cell.from_json(r)
        box = V.cell_box(cell)
        assert [Q(v) for v in data["region"]["a"]] == list(box["a"])
        # F(|c/b|) > 2 pi at a body of the cell and c = +-c_T/2 (mpmath quadrature)
        xm, ym = (cell.x0 + cell.x1) / 2, (cell.y0 + cell.y1) / 2
        a = xm / (1 - xm)
        b = ym / (a + 2)
        m = 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(0.5) + 2 * mpmath.log(2)
        cT = float(b) * float(mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(float(a * b)) - m))
        for s in (-1, 1):
            c = Q(s * cT / 2)
            assert F_quad(a, b, c, abs(c / b)) > 2 * mpmath.pi


def test_tiny_campaign_fails_with_a_body_of_the_cell(tiny: Path) -> None:
    index = V.load_index(tiny, "f_u0")
    assert index is not None
    fails = [r for r in index["cells"] if r["verdict"] == "fails"]
    assert fails, "f_u0 fails for small ab (F(1/2) > 2 pi there)"
    for r in fails:
        data = json.loads((tiny / "f_u0" / r["certificate"]).read_text())
        assert check(data).code == 0
        pt = data["counterexample"]["point"]
        a, b = Q(pt["a"]), Q(pt["b"])
        assert V.in_cell(V.Cell.from_json(r), a, b)
        # the known answer: F(1/2) > 2 pi there, by quadrature (c = s c_T; s = 0 at the midpoint)
        assert Q(pt["s"]) == 0
        assert F_quad(a, b, Q(0), Q(1, 2)) > 2 * mpmath.pi


def test_an_edited_certificate_is_refused(tiny: Path) -> None:
    index = V.load_index(tiny, "thm1_lower")
    assert index is not None
    r = next(r for r in index["cells"] if r["verdict"] == "proved")
    data = json.loads((tiny / "thm1_lower" / r["certificate"]).read_text())
    wider = copy.deepcopy(data)
    wider["region"]["a"][1] = str(Q(wider["region"]["a"][1]) * 2)  # another region
    assert check(wider).code == 2
    leaf = copy.deepcopy(data)
    box = leaf["leaves"][0]["box"]
    box["s"][0] = "-1/2"  # the leaves no longer tile the chart
    assert check(leaf).code != 0
    # the index bound to a certificate of another cell's box is refused by the report
    edited = copy.deepcopy(index)
    other = next(x for x in edited["cells"] if x["verdict"] == "proved" and x["key"] != r["key"])
    other["certificate"] = r["certificate"]
    problems, _ = V.bind(tiny, edited, "thm1_lower")
    assert problems and "not the statement's on the cell's box" in problems[0]


def test_resume_computes_nothing_and_another_config_is_refused(tiny: Path) -> None:
    seen: list[str] = []
    index = V.run_verdicts("thm1_lower", tiny, on_record=lambda r: seen.append(r["key"]), **TINY)
    assert seen == [] and index["summary"]["count"]["proved"] == 6
    with pytest.raises(ParameterError, match="base"):
        V.run_verdicts("thm1_lower", tiny, **{**TINY, "base": 8})
    with pytest.raises(ParameterError, match="unknown statement"):
        V.run_verdicts("nope", tiny)


# -- the map ----------------------------------------------------------------------------------
def test_the_map_draws_with_the_boundary_and_the_bodies(tiny: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = VM.draw_folder(tiny, "f_u0", str(tiny / "map.png"), dpi=50)
    ax_xy, ax_ab, ax_c = fig.axes[:3]
    assert any(ln.get_label() == "$b = 1/(a + 2)$" for ln in ax_ab.get_lines())
    names = {t.get_text() for t in ax_ab.texts}
    assert {"racket", "book", "wingnut"} <= names  # Table 1 through the entry points
    hatches = {p.get_hatch() for p in ax_xy.patches}
    assert {"////", "xx", None} <= hatches  # fails, undecided, proved readable in grey
    assert (tiny / "map.png").stat().st_size > 5_000
    plt.close(fig)
    from riemann_tre.figures.verdicts import verdict_map

    fig = verdict_map(tiny, "thm1_lower")
    assert len(fig.axes) == 3
    plt.close(fig)
    with pytest.raises(ParameterError, match="no atlas"):
        VM.draw_folder(tiny, "h_bound")


def test_a_statement_without_a_c_range_draws_two_panels_and_its_whole_title() -> None:
    """The Monster flip's every c > 0 has no c slice: two panels, not a blank third; the
    statement is the title in full (wrapped), not cut at a fixed length."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cell = V.Cell(Q(1, 2), Q(3, 4), Q(1, 2), Q(3, 4))
    index = {"config": {"statement": "monster_no_below"},
             "cells": [{**cell.to_json(), "key": cell.key, "verdict": "proved"}]}
    fig = VM.draw_verdicts(index, bodies=[])
    assert len(fig.axes) == 2
    title = fig._suptitle.get_text().replace("\n", " ")
    assert title == "monster_no_below: " + V.STATEMENTS["monster_no_below"].says
    plt.close(fig)
    fig = VM.draw_verdicts({**index, "config": {"statement": "f_u0"}}, bodies=[])
    assert len(fig.axes) == 3
    plt.close(fig)


def test_cli_refuses_bad_input(tiny: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from riemann_tre.cli.main import main

    for argv, msg in ((["atlas", "verdicts", "--store", str(tiny)], "--statement"),
                      (["atlas", "verdicts", "--statement", "f_u0", "--min-side", "2"],
                       "--min-side"),
                      (["atlas", "twist-defect", "--out", "x.png"], "--store"),
                      (["atlas", "verdicts", "--statement", "tre_boundary", "--store",
                        str(tiny / "tb"), "--refine", "31", "--serial"], "refine")):
        assert main(argv) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and msg in err[0]


# -- the report -------------------------------------------------------------------------------
def test_claims_with_and_without_the_folder(tiny: Path, tmp_path: Path) -> None:
    from paper_checks.claims_realbodies import atlas_verdict

    v = atlas_verdict("thm1_lower", "T.", folder=tiny)
    assert v.verdict == "proved" and v.scope and "37.500 % of the normalised" in v.scope
    assert "For every rigid body with" in v.details
    assert len(v.evidence["undecided_cells"]) == v.evidence["summary"]["count"]["undecided"]
    assert v.evidence["rejudged"] and all(code == 0 for _, code in v.evidence["rejudged"])
    f = atlas_verdict("f_u0", "T.", folder=tiny)
    assert f.verdict == "fails" and f.corrected and f.evidence["counterexamples"]
    n = atlas_verdict("thm1_lower", "T.", folder=tmp_path)
    assert n.verdict == "undecided" and str(n.computed).startswith("not computed; run riemann-tre "
                                                              "atlas verdicts")


def test_twist_bounds_against_the_definition() -> None:
    """eps_S of interval Newton against F(sin^2 eps_S) = 2 pi by quadrature of omega."""
    a, b, c = Q("1.11"), Q("0.31"), Q("1e-4")
    from paper_checks.claims_realbodies import twist_bounds

    t = twist_bounds(a, b, c)
    assert t.ratio_lower > 1 and t.ratio_upper > 1
    e, err = t.text("eps_S", 12)
    u = Q(mpmath.nstr(mpmath.sin(mpmath.mpf(e)) ** 2, 25))
    assert abs(F_quad(a, b, c, u) - 2 * mpmath.pi) < 1e-9


# -- the boundary F(|c/b|) = 2 pi -------------------------------------------------------------
def test_the_judge_states_tre_boundary_from_its_definition() -> None:
    """The checker's F(|beta|) (judge.claims_realbodies.F_at_beta) against tanh-sinh quadrature
    of omega, both signs of c, at exact bodies."""
    import flint

    from riemann_tre.judge.claims_realbodies import F_at_beta
    from riemann_tre.judge.verify import precision

    for a, b, beta in ((Q(2), Q(1, 5), Q(1, 8)), (Q(2), Q(1, 5), Q(-1, 8)),
                       (Q(1, 3), Q(1, 4), Q(1, 2)), (Q(50), Q(1, 100), Q(-1, 1000))):
        with precision(64):
            ball = F_at_beta(flint.arb(a.numerator) / a.denominator,
                             flint.arb(b.numerator) / b.denominator, beta)
        ref = F_quad(a, b, -b * beta, abs(beta))
        assert abs(mpmath.mpf(ball.mid().str(20, radius=False)) - ref) <= (
            float(ball.rad()) + 1e-12)


def test_tre_boundary_certificates_and_the_cell_enclosure() -> None:
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.registry import build

    cell = V.Cell(Q(1, 2), Q(9, 16), Q(1, 2), Q(9, 16))
    box = V.cell_box(cell)
    yes = prove(build("tre_boundary", {**box, "beta": Q(-1, 1000), "side": 1}), max_leaves=60)
    no = prove(build("tre_boundary", {**box, "beta": Q(-3, 4), "side": -1}), max_leaves=60)
    assert yes.status == no.status == "proved"
    for p in (yes, no):
        data = p.certificate().data
        assert check(data).code == 0
        flipped = copy.deepcopy(data)
        flipped["region"]["side"] = ["-1", "-1"] if data["region"]["side"][0] == "1" else [
            "1", "1"]
        assert check(flipped).code == 2  # another statement than the certificate's
    rec = VB.boundary_cell(cell.to_json(), max_leaves=60, refine=1)
    xm, ym = (cell.x0 + cell.x1) / 2, (cell.y0 + cell.y1) / 2
    a = xm / (1 - xm)
    b = ym / (a + 2)
    for name, sgn in VB.SIGNS.items():
        lo, hi = rec[name]["t_lo"], rec[name]["t_hi"]
        assert lo is not None
        assert F_quad(a, b, sgn * b * Q(lo) * -1, Q(lo)) > 2 * mpmath.pi
        if hi is not None:
            assert Q(lo) < Q(hi)
            assert F_quad(a, b, sgn * b * Q(hi) * -1, Q(hi)) < 2 * mpmath.pi


def test_a_cell_near_a_0_is_proved_through_the_boundary(tmp_path: Path) -> None:
    """Near a -> 0 the corner chart of thm1_lower fits no X; the cell is proved by
    tre_boundary at beta = +-1/48 >= e^{-M(1/2)} (lemma RB), and the report binds it."""
    cell = V.Cell(Q(1, 256), Q(1, 128), Q(1, 2), Q(9, 16))
    rec = V.run_cell("thm1_lower", cell.to_json(), 40)
    assert rec["verdict"] == "proved" and rec["via"].startswith("tre_boundary")
    assert float(mpmath.exp(-(2 * mpmath.log(1 + mpmath.sqrt(2)) * mpmath.sqrt(2)
                               + 2 * mpmath.log(2)))) < 1 / 48  # e^{-M(1/2)} < 1/48
    for data in rec["certificate_data"].values():
        assert check(data).code == 0
    fold = tmp_path / "thm1_lower"
    (fold / "cells").mkdir(parents=True)
    for fn, data in rec.pop("certificate_data").items():
        (fold / fn).write_text(json.dumps(data))
    index = {"cells": [rec]}
    assert V.bind(tmp_path, index, "thm1_lower") == ([], 2)
    rec2 = copy.deepcopy(rec)
    rec2["certificates"] = rec["certificates"][:1] * 2
    assert V.bind(tmp_path, {"cells": [rec2]}, "thm1_lower")[0]


def _dzh_h_quad(a: Q, b: Q, c: Q) -> mpmath.mpf:
    """The Dzhanibekov h(c) = sqrt(ab) F_c(0) - 2 ln((sqrt b + sqrt(b + c))/sqrt c) (Sup. Sec.
    IV), F by :func:`F_quad` (quadrature of the definition) at u = 0."""
    with working_dps(30):
        B, C = mpmath.mpf(b.numerator) / b.denominator, mpmath.mpf(c.numerator) / c.denominator
        return (mpmath.sqrt(mpmath.mpf(a.numerator) / a.denominator * B) * F_quad(a, b, c, Q(0))
                - 2 * mpmath.log((mpmath.sqrt(B) + mpmath.sqrt(B + C)) / mpmath.sqrt(C)))


def test_dzh_cells_fail_at_their_corner_and_hold_where_g_exceeds_1() -> None:
    """dzh_h_bound: a cell near the border of the false region (a ~ 1/60) fails at its corner
    (x0, y1) (the probe; the search's midpoints miss it), the point a body of the cell where
    quadrature gives |h(c)| > 2 ln 2; a cell with g >= 1 (1 - 2b - b/a >= 0) is proved in one
    leaf, its box bound being the corner values."""
    cell = V.Cell(Q(1, 64), Q(1, 32), Q(13, 32), Q(7, 16))
    rec = V.run_cell("dzh_h_bound", cell.to_json(), 60)
    assert rec["verdict"] == "fails" and rec["judge"] == 0
    a, b, c = (Q(rec["point"][k]) for k in "abc")
    assert V.in_cell(cell, a, b) and (a, b) == (Q(1, 63), Q(7, 16) / (Q(1, 63) + 2))
    assert 0 < c <= Q(1, 10) and abs(_dzh_h_quad(a, b, c)) > 2 * mpmath.log(2)
    assert check(rec["certificate_data"]).code == 0
    ok = V.Cell(Q(7, 16), Q(15, 32), Q(9, 32), Q(5, 16))  # a in [7/9, 15/17]: 1 - 2b - b/a > 0
    rec = V.run_cell("dzh_h_bound", ok.to_json(), 60)
    assert rec["verdict"] == "proved" and rec["leaves"] == 1


# -- the page's tables, generated from the folder (benchmarks/bench_verdicts.py --fill) -------
def test_the_page_tables_come_from_the_folder(tiny: Path, tmp_path: Path) -> None:
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "bench_verdicts", Path(__file__).parents[1] / "benchmarks" / "bench_verdicts.py")
    assert spec is not None and spec.loader is not None
    B = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(B)
    table = B.results_table(tiny)
    row = next(ln for ln in table.splitlines() if ln.startswith("| `thm1_lower`"))
    assert "37.500 % (6 cells, 3/8)" in row  # x in [1/4, 3/4], y in [1/4, 1], as above
    assert "| `h_bound` | not computed |" in table
    # every task of records.jsonl is counted, not only the final cells
    lines = (tiny / "f_u0" / "records.jsonl").read_text().splitlines()
    cost = B.tasks_cost(tiny, "f_u0")
    index = V.load_index(tiny, "f_u0")
    assert index is not None and cost["tasks"] == len(lines) > index["summary"]["cells"]
    assert "`f_u0` fails on" in B.false_part(tiny)
    page = tmp_path / "page.md"
    page.write_text("# T\n\nRESULTS_TABLE\n\nCOST\n")
    B.fill(page, {"RESULTS_TABLE": "one", "COST": "two"})
    B.fill(page, {"RESULTS_TABLE": "three"})  # again: between the markers, once
    text = page.read_text()
    assert text.count("<!-- atlas:RESULTS_TABLE -->") == 1 and "three" in text
    assert "one" not in text and "two" in text and "\nRESULTS_TABLE\n" not in text


def test_the_theorem_excepts_the_wide_edge_cells(tiny: Path, tmp_path: Path) -> None:
    """An edge cell wider than edge_min (not halved for want of a proof next to it) holds
    bodies of the theorem's range a/(1 + a) in [e, 1 - e], b (a + 2) in [e, 1]: the theorem
    excepts it, as it does the undecided cells inside."""
    import shutil

    from paper_checks.claims_realbodies import atlas_verdict

    v = atlas_verdict("thm1_lower", "T.", folder=tiny)
    assert "except" not in v.details  # edge_min = 1/4: the edge cells are that thin
    shutil.copytree(tiny / "thm1_lower", tmp_path / "thm1_lower")
    p = tmp_path / "thm1_lower" / "index.json"
    index = json.loads(p.read_text())
    index["config"]["edge_min"] = "1/8"  # the same cells: now 1/4 is wider than edge_min
    p.write_text(json.dumps(index))
    v = atlas_verdict("thm1_lower", "T.", folder=tmp_path)
    n = index["summary"]["count"]["undecided"]
    assert f"except the {n} undecided cells listed ({n} of them edge cells wider than 1/8)" in (
        v.details)


def test_h_bound_near_a_zero_is_decided_both_ways():
    """Near a -> 0 (eta = b/a large) the monotone corner decides h_bound: a true cell
    (eta <= 55, margin >= 0.69 by benchmarks/h_bound_margins.py) is proved, a cell with
    eta ~ 1000 fails with a counterexample body of the cell, both confirmed by the
    independent checker in the task; lemma A0's closed form says the same about that body:
    -(h2(0+) + 2 ln(2/(1 + sqrt 2))) > M(1/2) there."""
    true_cell = V.Cell(Q(1, 128), Q(1, 64), Q(27, 32), Q(7, 8))
    rec = V.run_cell("h_bound", true_cell.to_json(), 300)
    assert rec["verdict"] == "proved" and rec["judge"] == 0, rec.get("reason")
    false_cell = V.Cell(Q(1, 2048), Q(1, 1024), Q(15, 16), Q(1))
    rec = V.run_cell("h_bound", false_cell.to_json(), 300)
    assert rec["verdict"] == "fails" and rec["judge"] == 0, rec.get("reason")
    assert rec.get("probe") is True  # found by the statement's probes (c -> 0+, rho -> 1)
    a, b = Q(rec["point"]["a"]), Q(rec["point"]["b"])
    assert V.in_cell(false_cell, a, b)
    assert check(rec["certificate_data"]).code == 0
    with mpmath.workdps(30):
        eta = mpmath.mpf(b.numerator * a.denominator) / (b.denominator * a.numerator)
        bb = mpmath.mpf(b.numerator) / b.denominator
        h2_0 = (2 * mpmath.log(2) - mpmath.log(1 + eta)
                - 2 * bb * mpmath.atan(mpmath.sqrt(eta)) / mpmath.sqrt(eta))
        m = 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(mpmath.mpf(1) / 2) + 2 * mpmath.log(2)
        assert -(h2_0 + 2 * mpmath.log(2 / (1 + mpmath.sqrt(2)))) > m


# -- counterexamples are motions: -b < c < a (Eq. 1) ------------------------------------------
def test_a_counterexample_must_be_a_motion_of_its_body() -> None:
    """c = 2 I_y H/J^2 - 1 lies in (-b, a) for every state of the body (Eq. 1, claim
    sup2.c_range): a point with c >= a is no motion. The charts give c as ``c``, as
    ``beta`` = c/b, or as ``s`` = c/c_T with c_T = b exp(-2 pi sqrt(ab) - M(1/2))."""
    assert CX.is_motion({"a": "1/10", "b": "1/3", "c": "1/20"})
    assert not CX.is_motion({"a": "1/10", "b": "1/3", "c": "1/10"})  # c = a: the stable axis
    assert CX.c_of_point({"a": "1/4", "b": "1/3", "beta": "1/2"}) == Q(1, 6)
    assert not CX.is_motion({"a": "1/4", "b": "1/3", "beta": "1"})  # c = b > a
    # s = 1 at a = 1e-6, b = 1/2: c_T = b e^{-M} ~ 0.0103 > a; at a = 1: c_T ~ 3e-4 < a
    assert not CX.is_motion({"a": "1/1000000", "b": "1/2", "s": "1", "rho": "1/2"})
    assert CX.is_motion({"a": "1", "b": "1/3", "s": "1", "rho": "1/2"})
    assert CX.is_motion({"a": "1/1000000", "b": "1/2", "s": "-1", "rho": "1/2"})


def test_a_dzhanibekov_counterexample_is_moved_below_c_equal_a() -> None:
    """At a = 1/4095 the Dzhanibekov bound fails as c -> 0 (h(c) < -2 ln 2), while the c-chart
    reaches 1/10 > a: the cell's counterexample is a motion (c < a), confirmed by the checker,
    and h < -2 ln 2 there by quadrature of the definition (Sup. Sec. IV)."""
    cell = V.Cell(Q(1, 4096), Q(1, 2048), Q(1, 128), Q(1, 64))
    rec = V.run_cell("dzh_h_bound", cell.to_json(), 300)
    assert rec["verdict"] == "fails" and rec["judge"] == 0
    a, b, c = (Q(rec["point"][k]) for k in ("a", "b", "c"))
    assert 0 < c < a and V.in_cell(cell, a, b)
    with mpmath.workdps(30):
        A, B, C = mpmath.mpf(a.numerator) / a.denominator, mpmath.mpf(b.numerator) / \
            b.denominator, mpmath.mpf(c.numerator) / c.denominator
        p = C / B

        def integrand(t):  # x = t^2: (g - 1) w_p dx, g = (1 - bx)/sqrt((1 - x)(1 + bx/a))
            x = t * t
            g = (1 - B * x) / mpmath.sqrt((1 - x) * (1 + B * x / A))
            return 2 * t * (g - 1) / mpmath.sqrt(x * (x + p))

        h = mpmath.quad(integrand, [0, mpmath.sqrt(p), 0.5, 0.9, 0.99, 1])
    assert h < -2 * mpmath.log(2)

"""Thresholds T(b) (issue 22.1): the claims on cells of (ab, b), the campaign, its folder, the
table, the report's claims.

Known answers: the quantities at single points from mpmath quadrature of their definitions
(S(u) = int_u^1 G dx / sqrt(x (x - beta)), Eq. (3), (5), with a = ab/b, c = s c_T), the judge's
claims on cells against its claims on (a, b) at the same physical point, and a table reader fed
records whose thresholds follow by hand.
"""

from __future__ import annotations

import json
from fractions import Fraction as Q
from pathlib import Path

import mpmath
import pytest

from riemann_tre.certify.thresholds import BUILDERS
from riemann_tre.core.errors import ParameterError
from riemann_tre.core.precision import working_dps
from riemann_tre.judge import check
from riemann_tre.judge import claims_ab as jab
from riemann_tre.judge.verify import precision, specs
from riemann_tre.sweep import thresholds as th


def _M(u0: float) -> mpmath.mpf:
    return 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(1 - u0) + 2 * mpmath.log(2)


def _S(u, b, a, beta):
    """S(u) = sqrt(ab) F(u) from its definition (mpmath quadrature, x = u + (1-u) sin^2 t)."""
    eta = b / a

    def f(t):  # G dx = (1 - bx)/sqrt(1 + eta x) * 2 sqrt(1 - u) sin t dt
        x = u + (1 - u) * mpmath.sin(t) ** 2
        if u == beta:  # x - beta = (1 - u) sin^2 t: the branch point at the lower end
            return (1 - b * x) / mpmath.sqrt(1 + eta * x) * 2 / mpmath.sqrt(x)
        w = 2 * mpmath.sqrt(1 - u) * mpmath.sin(t)
        return (1 - b * x) / mpmath.sqrt(1 + eta * x) * w / mpmath.sqrt(x * (x - beta))

    return mpmath.quad(f, [0, mpmath.pi / 4, mpmath.pi / 2])


def _physical(p, b, s):
    """a = ab/b, beta = -c/b with c = s c_T (Theorem 1's scale, u0 = 1/2), at 30 digits."""
    a = p / b
    beta = -s * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(p) - _M(mpmath.mpf(1) / 2))
    return a, beta


POINTS = [("3/2", "1/5", "-1/2", "1/4"), ("40", "7/10", "3/4", "1/3"), ("1/50", "1/20", "1", "1/5"),
          ("5", "1/2000", "1/2", "1/3"), ("2", "1999/2000", "-1", "1/4")]  # the edge cells


@pytest.mark.parametrize("p, b, s, u", POINTS)
def test_h_and_F_at_points_are_the_definitions(p, b, s, u):
    """h = S + ln u at a far-chart point and F(u0) - 2 pi, from the prover's and the judge's
    claims on cells, against mpmath quadrature of S (30 digits)."""
    with working_dps(30):
        P, B, S_, U = (mpmath.mpf(Q(x).numerator) / Q(x).denominator for x in (p, b, s, u))
        a, beta = _physical(P, B, S_)
        h_ref = _S(U, B, a, beta) + mpmath.log(U)
        f_ref = _S(mpmath.mpf(1) / 2, B, a, beta) / mpmath.sqrt(P) - 2 * mpmath.pi
    pt = {"ab": (Q(p),) * 2, "b": (Q(b),) * 2, "s": (Q(s),) * 2, "u": (Q(u),) * 2}
    edge = ("0", "1/1000") if Q(b) < Q(1, 1000) else ("999/1000", "1") if Q(b) > Q(
        999, 1000) else (b, b)  # points of the edge cells, in a region that ends at 0 or 1
    reg = {"ab": (p, p), "b": edge, "X": "1/10"}
    with working_dps(20):
        hq = BUILDERS["h_bound_ab"](reg).at_point("far", pt)
        M = float(_M(0.5))
        assert abs(float(hq.mid()) - (abs(float(h_ref)) - M)) < 1e-12
        fq = BUILDERS["f_u0_ab"]({"ab": (p, p), "b": edge}).at_point(
            "c", {k: v for k, v in pt.items() if k != "u"})
        assert abs(float(fq.mid()) - float(f_ref)) < 1e-12
    R = {"ab": (Q(p),) * 2, "b": tuple(map(Q, edge)), "u0": (Q(1, 2),) * 2,
         "X": (Q(1, 10),) * 2}
    with precision(128):
        jh = specs()["h_bound_ab"].point(R, "far", pt)
        jf = specs()["f_u0_ab"].point({k: v for k, v in R.items() if k != "X"}, "c",
                                      {k: v for k, v in pt.items() if k != "u"})
        assert jh.rad() < 1e-25 and jf.rad() < 1e-25
    with working_dps(30):
        assert abs(_mp(jh) - (abs(h_ref) - _M(mpmath.mpf(1) / 2))) < 1e-25
        assert abs(_mp(jf) - f_ref) < 1e-25


def _mp(x) -> mpmath.mpf:
    return mpmath.mpf(x.mid().str(40, radius=False))


def test_judge_on_cells_is_its_claims_on_a_b_at_a_equals_ab_over_b():
    """The judge's *_ab claims at a point are its claims of claims_h at a = p/b, c = s c_T:
    the same enclosures of the same physical point (the ball of claims_h's c_T differs only by
    rounding), for every claim and chart."""
    p, b, s = Q(7, 3), Q(3, 10), Q(-2, 5)
    a = p / b
    cell = {"ab": (p, p), "b": (b, b), "u0": (Q(1, 2),) * 2}
    ab = {"a": (a, a), "b": (b, b), "u0": (Q(1, 2),) * 2}
    cases = [("h_bound", "far", {"u": Q(1, 3)}), ("h_bound", "corner", {"rho": Q(1, 2)}),
             ("h1_bound", "far", {"u": Q(1, 4)}), ("h1_bound", "corner", {"rho": Q(3, 4)}),
             ("h2_bound", "u", {"u": Q(1, 5)}), ("thm1_lower", "c", {}), ("f_u0", "c", {}),
             ("thm1_upper_corrected", "c", {})]
    with precision(96):
        for cid, chart, extra in cases:
            x = {"X": (Q(1, 10),) * 2} if cid in ("h_bound", "h1_bound", "thm1_lower") else {}
            pt = {"s": (s, s), **{k: (v, v) for k, v in extra.items()}}
            if cid == "h2_bound":
                pt = {k: v for k, v in pt.items() if k != "s"}
            if cid == "thm1_lower":  # claims_h forms u - beta = |beta| - beta: nan for c < 0
                pt["s"] = (-s, -s)  # (c < 0: test_thm1_lower_at_a_point_is_the_definition)
            mine = specs()[f"{cid}_ab"].point({**cell, **x}, chart,
                                              {"ab": (p, p), "b": (b, b), **pt})
            theirs = specs()[cid].point({**ab, **x}, chart, {"a": (a, a), "b": (b, b), **pt})
            assert mine.overlaps(theirs), (cid, chart, mine, theirs)
            assert abs(mine - theirs) < 1e-20, (cid, chart)


@pytest.mark.parametrize("s", ["-2/5", "1/3"])
def test_thm1_lower_at_a_point_is_the_definition(s):
    """q = 2 pi - F(|c/b|) at a point of the judge's thm1_lower_ab, both signs of c (c < 0:
    u = |c/b| = beta is the branch point), against mpmath quadrature of S."""
    p, b = Q(7, 3), Q(3, 10)
    with working_dps(30):
        P, B, S_ = (mpmath.mpf(x.numerator) / x.denominator for x in (p, b, Q(s)))
        a, beta = _physical(P, B, S_)
        ref = 2 * mpmath.pi - _S(abs(beta), B, a, beta) / mpmath.sqrt(P)
    R = {"ab": (p, p), "b": (b, b), "u0": (Q(1, 2),) * 2, "X": (Q(1, 10),) * 2}
    with precision(128):
        q = specs()["thm1_lower_ab"].point(R, "c", {"ab": (p, p), "b": (b, b),
                                                    "s": (Q(s), Q(s))})
        assert q.rad() < 1e-20
    with working_dps(30):
        assert abs(_mp(q) - ref) < 1e-20


def test_the_edge_tails_are_the_tails_of_claims_h():
    """The judge's *_tail_edge claims at a point are claims_h's tails at the same point
    (b inside ]0, 1[), and reach the edges b = 0 and b = 1, where h2 tends to its limit
    2 ln 2 - 2b + O(eta) at u = 0 (the closed form int_0^1 ((1-bx)(1-x)^(-1/2) - 1)/x dx)."""
    R_in = {"b": (Q(1, 1000), Q(1, 100)), "ab_min": (Q(1000),) * 2, "u0": (Q(1, 2),) * 2,
            "X": (Q(1, 10),) * 2, "K": (Q(0),) * 2}
    R_edge = {k: v for k, v in R_in.items() if k != "K"} | {"b": (Q(0), Q(1, 100))}
    pts = [("far", {"b": Q(1, 200), "eta": Q(1, 10**7), "beta": Q(-1, 10**90), "u": Q(1, 3)}),
           ("corner", {"b": Q(1, 200), "eta": Q(0), "beta": Q(1, 10**89), "rho": Q(1, 2)})]
    with precision(64):
        for name in ("h_bound_tail", "h1_bound_tail"):
            for chart, pt in pts:
                box = {k: (v, v) for k, v in pt.items()}
                mine = specs()[f"{name}_edge"].point(R_edge, chart, box)
                theirs = specs()[name].point(R_in, chart, box)
                assert abs(mine.mid() - theirs.mid()) < 1e-15, (name, chart)  # same ball
                assert abs(mine.rad() - theirs.rad()) < 1e-15, (name, chart)
    u = Q(1, 1000)
    for b, R2 in ((Q(0), {"b": (Q(0), Q(1, 100))}), (Q(1), {"b": (Q(999, 1000), Q(1))})):
        R2 |= {"ab_min": (Q(1000),) * 2, "u0": (Q(1, 2),) * 2}
        with precision(96):
            q = specs()["h2_bound_tail_edge"].point(R2, "u", {"b": (b, b), "eta": (Q(0),) * 2,
                                                             "u": (u, u)})
        with working_dps(30):  # h2 at a = infinity (eta = 0): S at beta = 0, plus ln u
            U = mpmath.mpf(1) / 1000
            ref = abs(_S(U, int(b), mpmath.inf, 0) + mpmath.log(U)) - 2 * mpmath.log(2)
            assert abs(_mp(q) - ref) < 1e-20, (b, q, ref)


def test_d_without_cancellation_is_the_definition():
    """judge.claims_ab.d_of encloses 1/sqrt(x(x - beta)) - 1/x (mpmath) over an interval."""
    with precision(128):
        for beta in (Q(1, 1000), Q(-1, 30), Q(0)):
            lo, hi = Q(1, 10), Q(1, 2)
            d = jab.d_of(lo, hi, jab.om.exact(beta))
            assert d.is_finite()
            for x in (lo, Q(1, 7), Q(3, 10), hi):
                X, Bt = mpmath.mpf(x.numerator) / x.denominator, mpmath.mpf(beta.numerator) / \
                    beta.denominator
                ref = 1 / mpmath.sqrt(X * (X - Bt)) - 1 / X
                assert float(d.lower()) - 1e-30 <= float(ref) <= float(d.upper()) + 1e-30
            if beta:  # small where beta is: |d| <= |beta| / x^2 on [lo, hi]
                assert float(abs(d).upper()) <= 1.2 * abs(float(beta)) / float(lo) ** 2


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    """A tiny campaign: two b cells, the ladder 30, 100, 300, 1000, two statements."""
    d = tmp_path_factory.mktemp("thresholds")
    seen: list[dict] = []
    table = th.run_thresholds(d, ["thm1.lower_bound", "sup3.h2_bound"],
                              b_cuts=["1/10", "1/5", "3/10"], ladder=["30", "100", "300", "1000"],
                              max_leaves=200, engine="serial", progress=False,
                              on_record=seen.append)
    return d, table, seen


def test_tiny_campaign_gives_judged_certificates(folder):
    from riemann_tre.cli.verify import verify_report

    d, table, seen = folder
    files = sorted((d / "certs").glob("*.cert.json"))
    # per b cell: 2 tails and 3 ladder cells of each of thm1_lower_ab, h2_bound_ab
    assert len(files) == len(seen) == 2 * (2 + 3 + 3)
    assert verify_report([str(d / "certs")])[2] == 0
    for st in ("thm1.lower_bound", "sup3.h2_bound"):
        assert [r.threshold for r in table.rows[st]] == ["30", "30"]
        assert all(r.below == "bottom" and r.tail == "proved" for r in table.rows[st])
    # resuming does no work
    again: list[dict] = []
    th.run_thresholds(d, ["thm1.lower_bound"], b_cuts=["1/10", "1/5", "3/10"],
                      ladder=["30", "100", "300", "1000"], max_leaves=200, engine="serial",
                      progress=False, on_record=again.append)
    assert again == []
    with pytest.raises(ParameterError, match="another ladder"):
        th.run_thresholds(d, b_cuts=["1/10", "1/5", "3/10"], ladder=["100", "1000"],
                          max_leaves=200, engine="serial", progress=False)


def test_an_edited_certificate_is_refused(folder, tmp_path):
    from riemann_tre.cli.verify import verify_report

    d, _, _ = folder
    src = d / "certs" / "thm1_lower_ab_b1d10-1d5_ab30-100.cert.json"
    data = json.loads(src.read_text())
    assert check(data).code == 0
    wider = json.loads(src.read_text())
    wider["region"]["ab"] = ["3", "100"]  # a cell the leaves do not prove
    bad = tmp_path / "wider.cert.json"
    bad.write_text(json.dumps(wider))
    assert verify_report([str(bad)])[2] == 2
    moved = json.loads(src.read_text())
    moved["leaves"][0]["box"]["ab"] = ["31", "100"]  # a gap in the tiling
    (tmp_path / "moved.cert.json").write_text(json.dumps(moved))
    assert check(moved).code == 2


def _records(path: Path, plan: dict, recs: list[dict]) -> None:
    path.mkdir(parents=True, exist_ok=True)
    (path / "records.jsonl").write_text("\n".join(json.dumps(x) for x in [plan, *recs]) + "\n")


def test_the_table_reader(tmp_path):
    """Thresholds from hand-made records: the lowest ladder point of the unbroken proved run
    from the top, the highest over the statement's inequalities, none without the tail."""
    plan = {"format": th.FORMAT, "claims": ["prop1.bounds"], "b_cuts": ["1/10", "1/5", "1/2"],
            "ladder": ["1", "10", "100", "1000"], "max_leaves": 5}

    def rec(cid, b, ab, status, **kw):
        return {"claim": cid, "b": b, "ab": ab, "status": status, "leaves": 1, "seconds": 0.0,
                "file": None, **kw}

    b1, b2 = ["1/10", "1/5"], ["1/5", "1/2"]
    recs = [rec("h_bound_tail", b1, None, "proved"), rec("h_bound_tail", b2, None, "undecided")]
    for b in (b1, b2):
        recs += [rec("thm1_upper_corrected_ab", b, ["100", "1000"], "proved"),
                 rec("thm1_upper_corrected_ab", b, ["10", "100"], "proved"),
                 rec("thm1_upper_corrected_ab", b, ["1", "10"], "proved")]
    recs += [rec("thm1_lower_ab", b1, ["100", "1000"], "proved"),
             rec("thm1_lower_ab", b1, ["10", "100"], "fails", counterexample={"ab": "5"}),
             rec("thm1_lower_ab", b2, ["100", "1000"], "proved")]
    _records(tmp_path, plan, recs)
    t = th.read_table(tmp_path)
    r1, r2 = t.rows["prop1.bounds"]
    assert (r1.threshold, r1.below, r1.below_claim, r1.counterexample) == (
        "100", "fails", "thm1_lower_ab", {"ab": "5"})
    assert (r1.proved_cells, r1.failed_cells) == (4, 1)
    assert (r2.threshold, r2.tail) == (None, "undecided")  # no tail, no threshold
    assert "T = 100" in t.text() and "none (tail not proved)" in t.text()
    with pytest.raises(ParameterError, match="no thresholds campaign"):
        th.read_table(tmp_path / "missing")


def test_the_claims_with_and_without_the_folder(folder, tmp_path, monkeypatch):
    from paper_checks import claims_thresholds as ct

    d, _, _ = folder
    v = ct.threshold_verdict("thm1.lower_bound", d)
    assert v.verdict == "proved" and v.scope and "1/10 <= b <= 3/10" in v.scope
    assert "for every 1/10 <= b <= 1/5 and every ab >= 30: proved" in v.computed
    # what is not covered: below the ladder's lowest point 30, on both cells
    assert "not studied below the ladder's lowest point: 1/10 <= b <= 1/5: ab < 30; " \
           "1/5 <= b <= 3/10: ab < 30" in v.scope
    assert all(code == 0 for _, code in v.evidence["rejudged"])
    none = ct.threshold_verdict("thm1.lower_bound", tmp_path / "nothing")
    assert none.verdict == "undecided" and "not computed; run `riemann-tre thresholds" in (
        none.computed or "")
    monkeypatch.setenv(ct.ATLAS_ENV, str(tmp_path / "atlas"))
    assert ct.thresholds_dir() == tmp_path / "atlas" / "thresholds"
    # a certificate that no longer covers its cell: the claim says so, it does not prove
    cert = d / "certs" / "thm1_lower_ab_b1d10-1d5_ab100-300.cert.json"
    keep = cert.read_text()
    try:
        data = json.loads(keep)
        data["region"]["ab"] = ["100", "200"]
        cert.write_text(json.dumps(data))
        assert ct.threshold_verdict("thm1.lower_bound", d).verdict == "undecided"
    finally:
        cert.write_text(keep)


def test_the_command_refuses_bad_input(tmp_path, capsys):
    from riemann_tre.cli.main import main

    assert main(["thresholds", "--out", str(tmp_path / "x"), "--b-cuts", "1/2,1/3",
                 "--serial"]) == 2
    assert "increasing" in capsys.readouterr().err
    assert main(["thresholds", "--out", str(tmp_path / "x"), "--ladder", "1,10", "--serial"]) == 2


def test_cells_refuse_bad_regions():
    with pytest.raises(ValueError):
        BUILDERS["h_bound_ab"]({"ab": ("0", "1"), "b": ("1/10", "1/5")})
    with pytest.raises(ValueError):  # b = 0 only as the end of an interval
        BUILDERS["h_bound_ab"]({"ab": ("1", "2"), "b": ("0", "0")})
    with precision(64), pytest.raises(ValueError):
        specs()["h_bound_ab"].charts({"ab": (Q(1), Q(2)), "b": (Q(1), Q(1)),
                                      "u0": (Q(1, 2),) * 2, "X": (Q(1, 10),) * 2})
    with pytest.raises(ValueError):
        BUILDERS["h2_bound_tail_edge"]({"b": ("1/2", "3/2")})


def test_b_cells_in_words():
    from paper_checks.claims_thresholds import b_text

    assert b_text(("0", "1/1000")) == "0 < b <= 1/1000"  # the limit b -> 0, not b = 0
    assert b_text(("999/1000", "1")) == "999/1000 <= b < 1"
    assert b_text(["1/10", "1/5"]) == "1/10 <= b <= 1/5"


def test_the_page_tables_come_from_the_folder(tmp_path):
    """markdown_tables from hand-made records: T(b) per cell with the letter of what stops it
    (F with the certified point, U, B, N; lemma L-h2 on an edge cell whose tail is undecided),
    and the summary's counts, all from the records."""
    from paper_checks.claims_thresholds import markdown_tables, not_covered, statement_rows

    plan = {"format": th.FORMAT, "claims": ["sup3.h2_bound"], "b_cuts": ["0", "1/1000", "999/1000"],
            "ladder": ["1", "10", "1000"], "max_leaves": 5}

    def rec(cid, b, ab, status, **kw):
        return {"claim": cid, "b": b, "ab": ab, "status": status, "leaves": 3, "seconds": 0.0,
                "file": None, **kw}

    e, m = ["0", "1/1000"], ["1/1000", "999/1000"]
    _records(tmp_path, plan, [
        rec("h2_bound_tail_edge", e, None, "undecided"), rec("h2_bound_tail", m, None, "proved"),
        rec("h2_bound_ab", m, ["10", "1000"], "proved"),
        rec("h2_bound_ab", m, ["1", "10"], "fails",
            counterexample={"ab": "11/10", "b": "99/100", "u": "1/8"})])
    _, rows, lemma = statement_rows("sup3.h2_bound", tmp_path)
    # L-h2 at b = 1/1000: b + b^2/(2 ab) <= 2 ln 2 from ab = 1 on (the ladder's lowest point);
    # at b = 999/1000 only from ab = 1.29 on: the ladder point 10, not below the certificates
    assert [r.b for r in lemma] == [("0", "1/1000")] and lemma[0].threshold == "1"
    assert (rows[1].threshold, rows[1].below) == ("10", "fails")
    t = markdown_tables(tmp_path)
    table = t["TABLE"].replace(" | none", "")
    assert "| 0 < b <= 1/1000 | 1 L |" in table and "| 1/1000 <= b <= 999/1000 | 10 F |" in table
    assert "| `thr.sup3.h2_bound` | 2 of 2 | 1, 10 | 0 | 12 | F 1, L 1 |" in t["SUMMARY"]
    assert "ab = 11/10, b = 99/100, u = 1/8" in t["COUNTEREXAMPLES"]
    assert "false just below T" in not_covered(rows) and "ab < 10" in not_covered(rows)
    # the other statements have no records: no threshold anywhere
    assert "| `thr.thm1.lower_bound` | 0 of 2 | - |" in t["SUMMARY"]

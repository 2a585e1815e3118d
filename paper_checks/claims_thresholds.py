r"""'For ab large enough' made explicit: certified thresholds T(b) (issue 22, part 1).

Theorem 1, Proposition 1 and Sup. Sec. III state their bounds "for ab large enough". The
campaign ``riemann-tre thresholds`` (:mod:`riemann_tre.sweep.thresholds`) proves, for each such
statement, a threshold :math:`T(b)`, piecewise constant on a partition of
:math:`b \in [0, 1]` with exact rational breakpoints (16 cells of :math:`[1/1000, 999/1000]`
and the edge cells :math:`[0, 1/1000]`, :math:`[999/1000, 1]`, boxes that contain the limits
:math:`b \to 0`, :math:`b \to 1`): for every :math:`0 < b < 1` in a cell
:math:`[b_i, b_{i+1}]` and every :math:`ab \ge T_i` (:math:`a = \infty` included) the statement
holds on Theorem 1's whole c range (:math:`|c| \le b e^{-2\pi\sqrt{ab} - M(1/2)}`,
:math:`u_0 = 1/2`). Each cell :math:`[b_i, b_{i+1}] \times [p_k, p_{k+1}]` of the ladder of ab
is a certificate (ab and b are box coordinates of its charts) and the tail :math:`ab \ge 1000`
another; the independent checker confirmed every one when it was written.

This module **reads** the campaign's folder: ``$RIEMANN_TRE_ATLAS_DIR/thresholds`` (default
``atlas/thresholds``). It binds each certificate of the table to its cell (the file exists,
its claim and region are the cell's, and the checker's statement, hash and charts match;
:func:`riemann_tre.judge.verify.check` with ``leaves=False``) and re-judges a few in full
(``riemann-tre verify atlas/thresholds/certs`` judges them all). Without the folder each claim
says "not computed" and how to compute it; ``riemann-tre check`` never runs the campaign.
:func:`markdown_tables` writes the tables of ``docs/thresholds.md`` from the folder.
"""

from __future__ import annotations

import json
import os
from fractions import Fraction
from pathlib import Path
from typing import Any

from riemann_tre.claims import Verdict

from . import REGISTRY

claim = REGISTRY.claim

#: The environment variable naming the atlas folder (default ``atlas/``); the thresholds live
#: in its subfolder ``thresholds``.
ATLAS_ENV = "RIEMANN_TRE_ATLAS_DIR"
SUBFOLDER = "thresholds"
#: Certificates per statement re-judged in full by the report.
REJUDGE = 2
RUN = "riemann-tre thresholds --out {folder} --workers 1"


def thresholds_dir() -> Path:
    """``$RIEMANN_TRE_ATLAS_DIR/thresholds`` (default ``atlas/thresholds``)."""
    return Path(os.environ.get(ATLAS_ENV, "atlas")) / SUBFOLDER


def bind(folder: Path, statement: str, rows: list[Any]) -> tuple[list[str], int, list[Path]]:
    """Problems binding the rows' certificates to their cells (empty: none), the number
    bound, and the files: every certificate exists, is one of the statement's claims on the
    row's b cell, and is bound by the checker to its statement; for each row with a threshold
    T, the proved certificates of each inequality cover ab in [T, 1000] without a gap, and the
    tail's is there."""
    from riemann_tre.judge import check
    from riemann_tre.sweep.thresholds import STATEMENTS, TAIL_TOP, tail_claim

    st = STATEMENTS[statement]
    problems, n, files = [], 0, []
    for row in rows:
        spans: dict[str, list[tuple[Fraction, Fraction]]] = {c: [] for c in st.cells}
        tail = False
        for rel in row.certificates:
            path = folder / rel
            if not path.is_file():
                problems.append(f"{rel}: missing")
                continue
            data = json.loads(path.read_text())
            reg = data.get("region", {})
            cid = data.get("claim")
            tail_id = tail_claim(st.tail, row.b)
            if cid not in (*st.cells, tail_id) or [Fraction(x) for x in reg.get(
                    "b", ["0", "0"])] != [Fraction(x) for x in row.b]:
                problems.append(f"{rel}: not a certificate of {statement} on the cell b in "
                                f"[{row.b[0]}, {row.b[1]}]")
                continue
            if check(data, leaves=False).code != 0:
                problems.append(f"{rel}: the checker does not bind it to its statement")
                continue
            n += 1
            files.append(path)
            if data.get("verdict") == "proved":
                if cid == tail_id:
                    tail = True
                else:
                    lo, hi = (Fraction(x) for x in reg["ab"])
                    spans[cid].append((lo, hi))
        if row.threshold is None or getattr(row, "lemma", False):
            continue
        if not tail:
            problems.append(f"b in [{row.b[0]}, {row.b[1]}]: no proved tail certificate")
        for cid, sp in spans.items():
            at = Fraction(row.threshold)
            for lo, hi in sorted(sp):
                if lo <= at < hi:
                    at = hi
            if at != Fraction(TAIL_TOP):
                problems.append(f"b in [{row.b[0]}, {row.b[1]}]: the certificates of {cid} "
                                f"do not cover ab in [{row.threshold}, {TAIL_TOP}]")
    return problems, n, files


#: Lemma L-h2 (machine-checked: every pointwise step by sympy in tests/test_lemma_h2.py, which
#: also re-checks its condition on each b cell it decides; the two steps below in :func:`h2_lemma`).
H2_LEMMA = ("L-h2: for 0 < b < 1, a > 0 and 0 < u < 1, -(b + eta/2) < h2(u) < 2 ln 2 (eta = "
            "b/a), so |h2| < 2 ln 2 on (0, 1) whenever b + b/(2a) <= 2 ln 2, i.e. ab >= "
            "b^2/(2 (2 ln 2 - b)). Proof: 1 - bx < 1 <= sqrt(1 + eta x) gives g < (1 - x)^(-1/2) "
            "on (0, 1), so h2(u) < int_0^1 ((1 - x)^(-1/2) - 1)/x dx = 2 ln 2; (1 - x)^(-1/2) >= "
            "1 and (1 + t)^(-1/2) >= 1 - t/2 give g >= (1 - bx)(1 - eta x/2) >= 1 - (b + "
            "eta/2) x, so h2(u) >= -(b + eta/2)(1 - u).")


def h2_lemma() -> bool:
    """The steps of :data:`H2_LEMMA` that are not one-line comparisons, by sympy: the integral
    is 2 ln 2, and 1 - (1 + t)(1 - t/2)^2 = t^2 (3 - t)/4 (so (1 + t)^(-1/2) >= 1 - t/2 for
    0 <= t <= 3 by squaring; for t >= 2 the right side is <= 0)."""
    import sympy as sp

    x, t = sp.symbols("x t", positive=True)
    integral = sp.integrate(((1 - x) ** sp.Rational(-1, 2) - 1) / x, (x, 0, 1))
    poly = sp.expand(1 - (1 + t) * (1 - t / 2) ** 2 - t ** 2 * (3 - t) / 4)
    return bool(sp.simplify(integral - 2 * sp.log(2)) == 0 and poly == 0)


def h2_lemma_threshold(b_hi: str, ladder: list[str]) -> str | None:
    """The lowest ladder point p with b + b^2/(2p) <= 2 ln 2 at b = ``b_hi`` (then at every
    b <= b_hi of the cell and every ab >= p), by an Arb comparison; ``None`` if none."""
    import flint

    from riemann_tre.core.precision import working_dps

    with working_dps(30):
        two_ln2 = 2 * flint.arb(2).log()
        b = Fraction(b_hi)
        for p in ladder:
            lhs = flint.arb(b.numerator) / b.denominator * (1 + flint.arb(
                b.numerator) / b.denominator / (2 * (flint.arb(Fraction(p).numerator)
                                                    / Fraction(p).denominator)))
            if lhs < two_ln2:
                return p
    return None


def b_text(b: tuple[str, str] | list[str]) -> str:
    """A b cell in words: ``0 < b <= 1/1000`` (the limit b -> 0), ``1/10 <= b <= 1/5``,
    ``999/1000 <= b < 1`` (the limit b -> 1)."""
    lo, hi = Fraction(b[0]), Fraction(b[1])
    left = "0 < b" if lo == 0 else f"{_q(lo)} <= b"
    return f"{left} < 1" if hi == 1 else f"{left} <= {_q(hi)}"


def _q(x: Fraction | str) -> str:
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def statement_rows(statement: str, folder: Path) -> tuple[Any, list[Any], list[Any]]:
    """The table of the folder, the statement's rows (one per b cell) and those decided by
    lemma L-h2 (``sup3.h2_bound`` only, where the lemma gives a lower ladder point than the
    certificates; such a row has ``below == "lemma"``)."""
    from riemann_tre.sweep.thresholds import read_table

    table = read_table(folder, [statement])
    rows = table.rows.get(statement, [])
    lemma_rows = []
    if statement == "sup3.h2_bound" and h2_lemma():
        for r in rows:
            t = h2_lemma_threshold(r.b[1], list(table.plan["ladder"]))
            if t is not None and (r.threshold is None or Fraction(t) < Fraction(r.threshold)):
                r.cert_threshold = r.threshold  # type: ignore[attr-defined]
                r.threshold, r.below, r.lemma = t, "lemma", True  # type: ignore[attr-defined]
                lemma_rows.append(r)
    return table, rows, lemma_rows


def _why(r: Any) -> str:
    """What ends the row's ladder below T, in words."""
    if r.below == "fails":
        return (f"below it {r.below_claim} fails (certified point "
                + ", ".join(f"{k} = {v}" for k, v in (r.counterexample or {}).items())
                + "): T(b) is sharp up to one ladder step there")
    if r.below == "lemma":
        alone = getattr(r, "cert_threshold", None)
        return ("by lemma L-h2 (b + b^2/(2 ab) <= 2 ln 2 there; the certificates alone "
                + ("give no threshold)" if alone is None else f"give T = {alone})"))
    return {"undecided": f"below it {r.below_claim} is undecided",
            "bottom": "T is the ladder's lowest point (nothing is claimed below it)",
            "not run": "the ladder below was not run"}[r.below]


def at_threshold(r: Any, cells: tuple[str, ...], ladder: list[str]) -> str:
    """The file name of the certificate that starts the row's proved run at T: the ladder
    interval [T, next] of the inequality that sets T (the tail's when T is the top)."""
    from riemann_tre.sweep.thresholds import _cert_name

    names = {Path(c).name for c in r.certificates}
    if r.threshold == ladder[-1]:
        hit = [n for n in names if n.endswith("_tail.cert.json")]
        return hit[0] if hit else "-"
    nxt = ladder[ladder.index(r.threshold) + 1]
    for cid in ([r.below_claim] if r.below_claim in cells else []) + list(cells):
        name = _cert_name(cid, tuple(r.b), (r.threshold, nxt))
        if name in names:
            return name
    return "-"


def not_covered(rows: list[Any]) -> str:
    """Where the statement is not proved: ab below T(b) on each cell (why), and the cells
    without a threshold."""
    none = [b_text(r.b) for r in rows if r.threshold is None]
    by: dict[str, list[str]] = {}
    for r in rows:
        if r.threshold is not None:
            by.setdefault(r.below, []).append(f"{b_text(r.b)}: ab < {r.threshold}")
    words = {"fails": "false just below T (a certified counterexample in the ladder step "
                      "below T)", "undecided": "undecided below T",
             "bottom": "not studied below the ladder's lowest point",
             "lemma": "below the ladder point where lemma L-h2 applies",
             "not run": "not run below T"}
    out = [f"{words[k]}: " + "; ".join(v) for k, v in by.items()]
    if none:
        out.append("no threshold (the tail ab >= 1000 is not proved) on " + "; ".join(none))
    return ". ".join(out)


def threshold_verdict(statement: str, folder: Path | None = None) -> Verdict:
    """The verdict of one statement's thresholds (module docstring)."""
    from riemann_tre.judge import check
    from riemann_tre.sweep.thresholds import STATEMENTS

    folder = folder if folder is not None else thresholds_dir()
    st = STATEMENTS[statement]
    if not (folder / "records.jsonl").is_file():
        return Verdict("undecided", computed=f"not computed; run `{RUN.format(folder=folder)}`",
                       tolerance="certified thresholds (riemann_tre.sweep.thresholds)",
                       details=f"No thresholds campaign in {folder} ({ATLAS_ENV}/{SUBFOLDER}).")
    table, rows, lemma_rows = statement_rows(statement, folder)
    if not rows:
        return Verdict("undecided", computed=f"the campaign in {folder} does not cover "
                       f"{statement}; run `{RUN.format(folder=folder)} --claim {statement}`",
                       tolerance="certified thresholds")
    problems, n_bound, files = bind(folder, statement, rows)
    # the first and the last certificate of the table, in full
    judged = [] if problems else [
        (str(p.relative_to(folder)), check(json.loads(p.read_text())).code)
        for p in (files[:1] + files[-1:])[:REJUDGE]]
    bad = [k for k, code in judged if code != 0]
    if problems or bad:
        return Verdict("undecided", computed=f"the thresholds in {folder} do not stand: "
                       + "; ".join(problems[:3] + [f"{k}: the checker refuses it" for k in bad]),
                       tolerance="certificate check")
    done = [r for r in rows if r.threshold is not None]
    plan = table.plan
    lines, cex = [], []
    for r in rows:
        if r.threshold is None:
            lines.append(f"{b_text(r.b)}: no threshold (tail {r.tail})")
            continue
        proof = ("" if r.below == "lemma" else f" ({len(r.certificates)} certificates; at T: "
                 f"{at_threshold(r, st.cells, plan['ladder'])})")
        lines.append(f"for every {b_text(r.b)} and every ab >= {r.threshold}: proved{proof}; "
                     f"{_why(r)}")
        if r.below == "fails":
            cex.append({"b": list(r.b), "claim": r.below_claim, "point": r.counterexample})
    b_all = (plan["b_cuts"][0], plan["b_cuts"][-1])
    common: dict[str, Any] = dict(
        tolerance="certified: every ladder cell [b_i, b_{i+1}] x [p_k, p_{k+1}] of ab and the "
                  "tail ab >= 1000 (a = infinity included) are Arb branch-and-bound "
                  "certificates confirmed by the independent checker when written; here "
                  f"{n_bound} bound to their cells and {len(judged)} re-judged in full",
        region={"b": list(b_all), "ab": ["T(b)", "infinity"], "c": ["-c_T", "c_T"],
                "u0": ["1/2", "1/2"]},
        leaves=sum(r.leaves for r in rows), certificate=str(folder / "certs"),
        evidence={"thresholds": {f"[{r.b[0]}, {r.b[1]}]": r.threshold for r in rows},
                  "counterexamples": cex, "rejudged": judged, "folder": str(folder),
                  "ladder": plan["ladder"], "not_covered": not_covered(rows)})
    tail_txt = (" In the tail, |h| < M(1/2) on [|c/b|, 1/2] (h_bound_tail) and "
                "e^(-2 pi sqrt(1000) + M(1/2)) < 1/2 give F(|c/b|) > 2 pi > F(1/2) and "
                "F(e^(-2 pi sqrt(ab) + M)) < 2 pi; uniqueness from F' < 0 (prop1.uniqueness)."
                if st.via_h else "")
    if not done:
        return Verdict("undecided", computed="; ".join(lines), **common)
    edges = (" (the cells ending at b = 0 or b = 1 are boxes that contain the limits b -> 0, "
             "b -> 1: they prove the statement for every body with b in the cell, 0 < b < 1)"
             if Fraction(b_all[0]) == 0 or Fraction(b_all[1]) == 1 else "")
    lo_txt = "0 <" if Fraction(b_all[0]) == 0 else f"{b_all[0]} <="
    hi_txt = "< 1" if Fraction(b_all[1]) == 1 else f"<= {b_all[1]}"
    scope = (f"{lo_txt} b {hi_txt}{edges}, ab >= T(b) of the table ({len(done)} of "
             f"{len(rows)} b cells with a threshold), u0 = 1/2. Not covered: "
             f"{not_covered(rows)}")
    if lemma_rows:
        common["evidence"]["lemma"] = H2_LEMMA
    top = max(Fraction(r.threshold) for r in done)
    reach = (f"The largest T(b) is {_q(top)}" + (
        " < 1, so the statement reaches real bodies (ab < 1 for all of them, b <= 1/(a + 2)) "
        "where ab >= T(b)." if top < 1 and len(done) == len(rows) else
        "; no real body has ab >= 1 (b <= 1/(a + 2))."))
    return Verdict("proved", computed="; ".join(lines),
                   details=f"Theorem (certified thresholds). {st.text}, for every (a, b) with "
                           f"b and ab as in the table. T(b) is the lowest point of the ladder "
                           f"{', '.join(plan['ladder'])} from which every ladder cell up to "
                           f"1000 and the tail are proved.{tail_txt} {reach}",
                   scope=scope, **common)


# ----------------------------------------------------------------------------------------
# The tables of docs/thresholds.md, generated from the folder
# ----------------------------------------------------------------------------------------
#: One letter per reason what stops T(b) lower (the tables' legend).
CODES = {"fails": "F", "undecided": "U", "bottom": "B", "lemma": "L", "not run": "N"}


def markdown_tables(folder: Path | None = None) -> dict[str, str]:
    """The tables of ``docs/thresholds.md`` from a campaign folder: ``SUMMARY`` (per
    statement: b covered, the range of T(b), certificates, leaves), ``TABLE`` (T(b) per b cell
    and statement, with what stops it lower) and ``COUNTEREXAMPLES`` (the certified points
    just below T). Only what the folder holds; nothing is typed."""
    from riemann_tre.sweep.thresholds import STATEMENTS

    folder = folder if folder is not None else thresholds_dir()
    rows = {st: statement_rows(st, folder)[1] for st in STATEMENTS}
    summary = ["| statement | b cells with a threshold | T(b): min, max | certificates "
               "| leaves | below T (cells) |", "|---|---|---|---:|---:|---|"]
    for st, rs in rows.items():
        ts = [Fraction(r.threshold) for r in rs if r.threshold is not None]
        why: dict[str, int] = {}
        for r in rs:
            if r.threshold is not None:
                why[r.below] = why.get(r.below, 0) + 1
        span = f"{_q(min(ts))}, {_q(max(ts))}" if ts else "-"
        summary.append(f"| `thr.{st}` | {len(ts)} of {len(rs)} | {span} | "
                       f"{sum(len(r.certificates) for r in rs)} | {sum(r.leaves for r in rs)} | "
                       + ", ".join(f"{CODES[k]} {v}" for k, v in sorted(why.items())) + " |")
    names = list(rows)
    first = rows[names[0]]
    table = ["| b | " + " | ".join(f"`{n}`" for n in names) + " |",
             "|---|" + "---|" * len(names)]
    for i, r0 in enumerate(first):
        cells = []
        for n in names:
            r = rows[n][i]
            cells.append("none" if r.threshold is None else f"{r.threshold} {CODES[r.below]}")
        table.append(f"| {b_text(r0.b)} | " + " | ".join(cells) + " |")
    cex = []
    for n, rs in rows.items():
        for r in rs:
            if r.below == "fails" and r.counterexample:
                pt = ", ".join(f"{k} = {v}" for k, v in r.counterexample.items())
                cex.append(f"| `{n}` | {b_text(r.b)} | {r.threshold} | `{r.below_claim}` | {pt} |")
    cex_md = (["| statement | b cell | T(b) | fails below T | certified point |",
               "|---|---|---|---|---|", *cex] if cex else ["No certified counterexample."])
    return {"HEADLINE": headline(rows), "SUMMARY": "\n".join(summary),
            "TABLE": "\n".join(table), "COUNTEREXAMPLES": "\n".join(cex_md)}


def headline(rows: dict[str, list[Any]]) -> str:
    """One sentence from the rows: the largest T(b) of each statement and over all of them,
    when every b cell of every statement has a threshold."""
    worst = {st: max((Fraction(r.threshold) for r in rs if r.threshold is not None),
                     default=None) for st, rs in rows.items()}
    missing = [st for st, rs in rows.items() if any(r.threshold is None for r in rs)]
    if missing or not worst:
        return ("Not every b cell has a threshold (" + ", ".join(f"`thr.{m}`" for m in missing)
                + "): no uniform threshold.")
    top = max(v for v in worst.values() if v is not None)
    each = ", ".join(f"`thr.{st}` {_q(v)}" for st, v in worst.items() if v is not None)
    lemma = [f"`thr.{st}` on " + ", ".join(b_text(r.b) for r in rs if r.below == "lemma")
             for st, rs in rows.items() if any(r.below == "lemma" for r in rs)]
    return (f"**Uniform thresholds.** Every statement holds for every 0 < b < 1 and every "
            f"ab >= {_q(top)} (max T(b) of each: {each}"
            + ("; by lemma L-h2: " + "; ".join(lemma) if lemma else "") + "). " + (
                f"As {_q(top)} < 1, this reaches real bodies (ab < 1 for every body, "
                f"b <= 1/(a + 2)): every body with ab >= {_q(top)} satisfies all of them."
                if top < 1 else "No real body has ab >= 1 (b <= 1/(a + 2))."))


def _claim(statement: str, text: str) -> None:
    def check_(dps: int) -> Verdict:
        return threshold_verdict(statement)

    check_.__name__ = f"thresholds_{statement.replace('.', '_')}"
    claim(f"thr.{statement}", "Issue 22.1: 'for ab large enough' made explicit", text)(check_)


#: "every b of the campaign": the cells of B_CUTS cover 0 < b < 1 (the edge cells are the
#: limits b -> 0 and b -> 1); each verdict's scope names what its folder covers.
_EVERY = "for every 0 < b < 1 and every ab >= T(b)"
for _st, _text in (
        ("sup3.h_bound_M", f"|h| <= M(1/2) on (|c/b|, 1/2] {_EVERY}, T certified and piecewise "
                           "constant in b."),
        ("prop1.fixed_point_inequality", "exp(-2 pi sqrt(ab) - M) < f(u) < exp(-2 pi sqrt(ab) "
                                         f"+ M) on (|c/b|, 1/2] {_EVERY}."),
        ("sup3.h1_bound", f"|h1| <= 2 ln(1 + sqrt 2)/sqrt(1 - 1/2) on (|c/b|, 1/2] {_EVERY}."),
        ("sup3.h2_bound", f"|h2| <= 2 ln 2 on (0, 1/2] {_EVERY}."),
        ("thm1.existence_uniqueness", "eps_S exists and is unique, u_S in (|c/b|, 1/2), "
                                      f"{_EVERY}."),
        ("thm1.lower_bound", f"arcsin sqrt|c/b| < eps_S {_EVERY}."),
        ("prop1.bounds", f"|c/b| < u_S < exp(-2 pi sqrt(ab) + M(1/2)) {_EVERY}."),
):
    _claim(_st, _text)

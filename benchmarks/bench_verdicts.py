"""Throughput of the certified atlas of real bodies (issue 22): leaves per second, serial
against 1 and 2 local workers, and the cost of each statement.

Run from a clone of the repository, with the project installed::

    python benchmarks/bench_verdicts.py                 # h_bound on 8 x 8 cells, 3 rounds
    python benchmarks/bench_verdicts.py --statement thm1_lower --base 8 --rounds 1
    python benchmarks/bench_verdicts.py --atlas atlas/  # + the cost of a computed atlas

**Throughput.** One small atlas (``--statement``, ``--base`` x ``--base`` cells, refined to
``1/base``: each cell is proved, judged by the independent checker and written) computed into
a fresh folder three ways in each round, in another order each round: ``serial``
(``engine="serial"``: this process), ``1 worker`` and ``2 workers`` (a local cluster of
single-threaded worker processes, :func:`riemann_tre.sweep.workers.local_cluster`, started and
warmed before the clock, passed as ``client``). Leaves per second are the cells' proved leaves
over the wall time; the ratios against ``serial`` are the medians of the rounds' paired
ratios (the machine is shared: judge speed by ratios of the same run only).

**Cost per statement** (``--atlas DIR``): for each statement the atlas folder holds, its cells,
leaves, the CPU seconds of its cells (prover and checker, summed over the tasks) and from them
the wall time on 1, 8 and 128 workers, *extrapolated* from the parallel efficiency measured
here on 2 (a cell is one task; with more workers than cells of a refinement round the rounds
bound the time, which the extrapolation ignores).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path
from typing import Any


def one_run(statement: str, base: int, folder: Path, engine: str, client: Any = None
            ) -> dict[str, float]:
    from riemann_tre.sweep.verdicts import run_verdicts

    t0 = time.perf_counter()
    ix = run_verdicts(statement, folder, base=base, min_side=Fraction(1, base),
                      edge_min=Fraction(1, base), max_leaves=200, engine=engine,
                      client=client, progress=False)
    wall = time.perf_counter() - t0
    sm = ix["summary"]
    return {"wall": wall, "leaves": sm["leaves"], "cells": sm["cells"],
            "cpu": sm["cpu_seconds"], "leaves_per_s": sm["leaves"] / wall}


def throughput(statement: str, base: int, rounds: int) -> dict[str, Any]:
    from distributed import Client

    from riemann_tre.sweep.verdicts import _warm
    from riemann_tre.sweep.workers import local_cluster

    _warm(statement)
    rows: dict[str, list[dict[str, float]]] = {"serial": [], "1 worker": [], "2 workers": []}
    with local_cluster(1) as c1, Client(c1) as k1, local_cluster(2) as c2, Client(c2) as k2:
        k1.run(_warm, statement)
        k2.run(_warm, statement)
        ways = [("serial", "serial", None), ("1 worker", "dask", k1), ("2 workers", "dask", k2)]
        for r in range(rounds):
            for name, engine, client in ways[r % 3:] + ways[:r % 3]:
                with tempfile.TemporaryDirectory() as tmp:
                    rows[name].append(one_run(statement, base, Path(tmp), engine, client))
    out: dict[str, Any] = {}
    for name, rs in rows.items():
        out[name] = {k: statistics.median(x[k] for x in rs) for k in rs[0]}
        out[name]["speedup_vs_serial"] = statistics.median(
            s["wall"] / x["wall"] for s, x in zip(rows["serial"], rs))
    return out


def tasks_cost(folder: Path, statement: str) -> dict[str, Any]:
    """What a statement's campaign cost: every task of ``records.jsonl`` (the final cells, the
    cells refined since, and the earlier runs of cells decided again), as counts, CPU seconds
    (prover and checker, ``time.thread_time`` in the task) and leaves (the boundary's: those
    of the certificates it kept, not of the proofs it tried and dropped)."""
    p = folder / statement / "records.jsonl"
    tasks, cpu, leaves = 0, 0.0, 0
    for line in p.read_text().splitlines() if p.exists() else []:
        try:
            r = json.loads(line)
        except ValueError:  # a line cut by an interruption
            continue
        tasks += 1
        cpu += float(r.get("seconds", 0.0))
        leaves += int(r.get("leaves", 0))
        for name in ("c<0", "c>0"):  # the boundary's records: the leaves of its certificates
            for tag in ("lo", "hi"):
                fn = (r.get(name) or {}).get(f"certificate_{tag}")
                if fn and (folder / statement / fn).is_file():
                    data = json.loads((folder / statement / fn).read_text())
                    leaves += int(data.get("stats", {}).get("leaves", 0))
    return {"tasks": tasks, "cpu_seconds": round(cpu, 2), "leaves": leaves}


def atlas_cost(folder: Path, efficiency2: float) -> list[dict[str, Any]]:
    """The cost of each statement of a computed atlas (:func:`tasks_cost`: every task run, not
    only the final cells), extrapolated to 1, 8, 128 workers."""
    from riemann_tre.sweep.boundary import BOUNDARY
    from riemann_tre.sweep.verdicts import STATEMENTS, load_index

    out = []
    for st in [*STATEMENTS, BOUNDARY]:
        ix = load_index(folder, st)
        if ix is None and not (folder / st / "records.jsonl").exists():
            continue
        if ix is None:  # stopped before its index: its cost so far
            ix = {"cells": [], "wall_seconds_this_run": "partial"}
            sm: dict[str, Any] = {"cells": "partial", "area": None}
        else:
            sm = ix.get("summary", {"cells": len(ix["cells"]), "area": None})
        cost = tasks_cost(folder, st)
        cpu = cost["cpu_seconds"]
        row = {"statement": st, "cells": sm["cells"], **cost, "area": sm["area"],
               "wall_this_run": ix.get("wall_seconds_this_run")}
        for n in (1, 8, 128):
            row[f"extrapolated_wall_{n}"] = round(cpu / (n * (efficiency2 if n > 1 else 1)), 1)
        out.append(row)
    return out


# ----------------------------------------------------------------------------------------
# The tables of docs/realbodies.md, generated from the folder (--fill)
# ----------------------------------------------------------------------------------------
def _pct(q: Fraction) -> str:
    return f"{100 * float(q):.3f} %"


def _qs(q: Fraction) -> str:
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def partial(folder: Path, statement: str) -> dict[str, Any] | None:
    """A campaign stopped before its index was written: from ``records.jsonl``, the proved
    cells (never refined, so they do not overlap: their area is a lower bound of the final
    one) and the fails records with their certified counterexamples; ``None`` without
    records."""
    p = folder / statement / "records.jsonl"
    if not p.exists():
        return None
    recs: dict[str, dict[str, Any]] = {}
    for line in p.read_text().splitlines():
        try:
            r = json.loads(line)
        except ValueError:
            continue
        recs[r["key"]] = r
    proved = [r for r in recs.values() if r["verdict"] == "proved"]
    area = sum(((Fraction(r["x"][1]) - Fraction(r["x"][0]))
                * (Fraction(r["y"][1]) - Fraction(r["y"][0])) for r in proved), Fraction(0))
    return {"tasks": len(recs), "proved": len(proved), "proved_area": area,
            "fails": [r for r in recs.values() if r["verdict"] == "fails"],
            "undecided": sum(1 for r in recs.values() if r["verdict"] == "undecided")}


def results_table(folder: Path) -> str:
    """Per statement: final cells, and the area proved / fails / undecided, exact and in %."""
    from riemann_tre.sweep.verdicts import STATEMENTS, load_index, summary

    lines = ["| statement | cells | proved | fails | undecided (of it: edge strips) "
             "| undecided cells inside |",
             "|---|---:|---|---|---|---:|"]
    for st in STATEMENTS:
        ix = load_index(folder, st)
        if ix is None:
            pa = partial(folder, st)
            lines.append(f"| `{st}` | not computed | | | | |" if pa is None else
                         f"| `{st}` | partial: {pa['tasks']} cells decided, no index (stopped) "
                         f"| at least {_pct(pa['proved_area'])} ({pa['proved']} cells, "
                         f"{_qs(pa['proved_area'])}) | {len(pa['fails'])} cells with a "
                         f"certified counterexample | {pa['undecided']} undecided records "
                         "(refined cells included) | |")
            continue
        sm = summary(ix)
        ex = {k: Fraction(v) for k, v in sm["area_exact"].items()}
        edge = sum((Fraction(r["x"][1]) - Fraction(r["x"][0]))
                   * (Fraction(r["y"][1]) - Fraction(r["y"][0])) for r in ix["cells"]
                   if r["verdict"] == "undecided"
                   and str(r.get("reason", "")).startswith("edge"))
        inner = sum(1 for r in ix["cells"] if r["verdict"] == "undecided"
                    and not str(r.get("reason", "")).startswith("edge"))
        cell = [f"{_pct(ex[k])} ({sm['count'][k]} cells, {_qs(ex[k])})"
                for k in ("proved", "fails", "undecided")]
        lines.append(f"| `{st}` | {sm['cells']} | {cell[0]} | {cell[1]} | {cell[2]}; edge "
                     f"{_pct(Fraction(edge))} | {inner} |")
    return "\n".join(lines)


def false_part(folder: Path, k: int = 3) -> str:
    """The statements with ``fails`` cells: their area and ``k`` certified counterexamples
    (the bodies of the certificates, exact, with the checker's value of the claim's q > 0)."""
    from riemann_tre.sweep.verdicts import STATEMENTS, load_index, summary

    out = []
    for st in STATEMENTS:
        ix = load_index(folder, st)
        pa = partial(folder, st) if ix is None else None
        if pa is not None and pa["fails"]:
            pts = [", ".join(f"{n} = {v}" for n, v in r.get("point", {}).items())
                   + f" (cell `{r['key']}`, `{st}/{r['certificate']}`; checker: "
                   f"{r.get('judge_says', '')})" for r in pa["fails"][:k]]
            out.append(f"* `{st}` (partial campaign, {pa['tasks']} cells decided): "
                       f"{len(pa['fails'])} cells fail so far. Certified counterexamples: "
                       + "; ".join(pts) + ".")
        if ix is None:
            continue
        fails = [r for r in ix["cells"] if r["verdict"] == "fails"]
        if not fails:
            continue
        sm = summary(ix)
        pick = fails[:1] + fails[len(fails) // 2:len(fails) // 2 + 1] + fails[-1:]
        pts = []
        for r in pick[:k]:
            pt = ", ".join(f"{n} = {v}" for n, v in r.get("point", {}).items())
            pts.append(f"{pt} (cell `{r['key']}`, `{st}/{r['certificate']}`; checker: "
                       f"{r.get('judge_says', '')})")
        out.append(f"* `{st}` fails on {sm['count']['fails']} cells, "
                   f"{_pct(Fraction(sm['area_exact']['fails']))} of the domain. Certified "
                   "counterexamples (s = c/c_T): " + "; ".join(pts) + ".")
    return "\n".join(out) if out else "No statement has a failing cell."


def boundary_table(folder: Path, y_slice: Fraction = Fraction(1, 2)) -> str:
    """The certified band of |c/b| holding F(|c/b|) = 2 pi: counts over the grid, and the
    cells of the slice y = ``y_slice``."""
    import math

    from riemann_tre.sweep.boundary import BOUNDARY, SIGNS
    from riemann_tre.sweep.verdicts import Cell, load_index

    ix = load_index(folder, BOUNDARY)
    if ix is None:
        return "Not computed (`riemann-tre atlas verdicts --statement tre_boundary`)."
    cells = ix["cells"]
    lines = [f"{len(cells)} interior cells of the {ix['config']['base']} x "
             f"{ix['config']['base']} grid; for each sign of c:", ""]
    m = 2 * math.log(1 + math.sqrt(2)) / math.sqrt(0.5) + 2 * math.log(2)
    for name in SIGNS:
        lo = [r for r in cells if r[name]["t_lo"]]
        both = [r for r in lo if r[name]["t_hi"]]
        ratios = sorted(float(Fraction(r[name]["t_hi"]) / Fraction(r[name]["t_lo"]))
                        for r in both)
        # Theorem 1's range |c/b| <= exp(-2 pi sqrt(ab) - m) at the cell's smallest ab lies
        # below the certified t_lo where the existence is proved
        inside = sum(1 for r in lo if Fraction(r[name]["t_lo"]) >= math.exp(
            -2 * math.pi * math.sqrt(float(Fraction(r["a"][0]) * Fraction(r["b"][0]))) - m))
        lines.append(f"* {name}: existence proved at some |c/b| = t_lo on {len(lo)} cells, "
                     f"absence at some t_hi on {len(both)}; t_hi/t_lo from "
                     f"{ratios[0]:.3g} to {ratios[-1]:.3g} (median "
                     f"{ratios[len(ratios) // 2]:.3g})" if ratios else
                     f"* {name}: existence proved on {len(lo)} cells, absence on none")
        lines[-1] += (f"; Theorem 1's range exp(-2 pi sqrt(ab) - m) <= t_lo on {inside} of "
                      f"the {len(lo)} (floats, at the cell's smallest ab).")
    lines += ["", f"Along the slice y = b(a + 2) = {_qs(y_slice)} (the twist exists for "
              "|c/b| < t_lo, not for |c/b| > t_hi, for every body of the cell):", "",
              "| a | b | c < 0: [t_lo, t_hi] | c > 0: [t_lo, t_hi] |", "|---|---|---|---|"]
    for r in cells:
        c = Cell.from_json(r)
        if not c.y0 <= y_slice <= c.y1 or c.y1 == y_slice:
            continue
        band = [f"[{r[n]['t_lo'] or '-'}, {r[n]['t_hi'] or '-'}]" for n in SIGNS]
        lines.append(f"| [{r['a'][0]}, {r['a'][1]}] | [{r['b'][0]}, {r['b'][1]}] | {band[0]} "
                     f"| {band[1]} |")
    return "\n".join(lines)


def ratios_table() -> str:
    """eps_S against Theorem 1's lower bound L and the corrected upper bound U at Table 1's
    bodies, c = s c_T (the sample of the report's ``real.tre_upper_corrected``): Arb balls of
    interval Newton, printed by the decimal contract."""
    import math

    from paper_checks.claims_realbodies import RATIO_S, twist_bounds
    from riemann_tre.sweep.verdict_maps import table1_bodies

    m = 2 * math.log(1 + math.sqrt(2)) / math.sqrt(1 / 2) + 2 * math.log(2)
    lines = ["| body | a | b | s = c/c_T | eps_S | eps_S/L | U/eps_S |",
             "|---|---|---|---:|---|---|---|"]
    for name, a, b in table1_bodies():
        cT = float(b) * math.exp(-2 * math.pi * math.sqrt(float(a * b)) - m)
        for sv in RATIO_S:
            c = Fraction(float(Fraction(sv)) * cT)  # an exact binary rational, |c| < c_T
            t = twist_bounds(a, b, c)
            cells = []
            for key, dps in (("eps_S", 12), ("ratio_lower", 8), ("ratio_upper", 8)):
                v, e = t.text(key, dps)
                cells.append(f"{v} (+- {e})")
            lines.append(f"| {name} | {_qs(a)} | {_qs(b)} | {sv} | " + " | ".join(cells)
                         + " |")
    return "\n".join(lines)


#: The report's claims of the atlas (paper_checks.claims_realbodies), by statement.
CLAIMS = {"thm1_lower": "real.tre_exists", "thm1_upper_corrected": "real.tre_upper_corrected",
          "thm1_upper": "real.tre_upper_printed", "h_bound": "real.h_bound",
          "f_u0": "real.f_u0", "dzh_h_bound": "real.dzh_h_bound",
          "monster_no_below": "real.monster_no_below",
          "monster_below_small_ab": "real.monster_below_small_ab"}


def theorems(folder: Path) -> str:
    """What the report states from the folder: each claim's verdict as ``riemann-tre check``
    gives it (binding every certificate and re-judging a few), its theorem or counterexample,
    and the cells it leaves undecided."""
    import os

    import paper_checks

    old = os.environ.get("RIEMANN_TRE_ATLAS_DIR")
    os.environ["RIEMANN_TRE_ATLAS_DIR"] = str(folder)
    out = []
    try:
        for st, cid in CLAIMS.items():
            v = paper_checks.REGISTRY[cid].check(15)
            head = f"* **`{cid}`**, {v.verdict} (certificates `{folder.name}/{st}/cells/`)"
            if v.verdict == "proved":
                out.append(f"{head}. {v.details}" + (f" Assuming: {', '.join(v.assumptions)}."
                                                     if v.assumptions else ""))
                und = v.evidence.get("undecided_in_the_theorem's_range", [])
                if und:
                    out.append(f"  Undecided inside its range: {', '.join(f'`{k}`' for k in und)}.")
            elif v.verdict == "fails":
                out.append(f"{head}. {v.details} {v.computed}. Corrected: {v.corrected}")
            else:
                out.append(f"{head}. {v.computed}")
    finally:
        if old is None:
            os.environ.pop("RIEMANN_TRE_ATLAS_DIR", None)
        else:
            os.environ["RIEMANN_TRE_ATLAS_DIR"] = old
    return "\n".join(out)


def cost_table(folder: Path, tp: dict[str, Any] | None) -> str:
    """Every task's CPU seconds and leaves per statement, the measured throughput, and the
    wall time extrapolated to 1, 8, 128 workers from the efficiency measured on 2."""
    eff2 = tp["2 workers"]["speedup_vs_serial"] / 2 if tp else 1.0
    rows = atlas_cost(folder, eff2)
    lines = ["| statement | tasks run | final cells | CPU s | leaves | wall of the last run, s "
             "| 1 worker | 8 workers | 128 workers |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    tot = {"tasks": 0, "cpu_seconds": 0.0, "leaves": 0}
    for r in rows:
        for k in tot:
            tot[k] += r[k]
        lines.append(f"| `{r['statement']}` | {r['tasks']} | {r['cells']} | "
                     f"{r['cpu_seconds']:.1f} | {r['leaves']} | {r['wall_this_run']} | "
                     f"{r['extrapolated_wall_1']} s | "
                     f"{r['extrapolated_wall_8']} s | {r['extrapolated_wall_128']} s |")
    cpu = tot["cpu_seconds"]
    lines.append(f"| all | {tot['tasks']} | | {cpu:.1f} | {tot['leaves']} | | {cpu:.0f} s | "
                 f"{cpu / (8 * eff2):.0f} s | {cpu / (128 * eff2):.1f} s |")
    if tp:
        lines += ["", "Throughput measured by `python benchmarks/bench_verdicts.py` "
                  f"(`{tp.get('statement', 'h_bound')}` on {tp.get('base', 8)} x "
                  f"{tp.get('base', 8)} cells, medians of {tp.get('rounds', 3)} rounds):", "",
                  "| engine | wall s | leaves/s | x serial |", "|---|---:|---:|---:|"]
        for name in ("serial", "1 worker", "2 workers"):
            r = tp[name]
            lines.append(f"| {name} | {r['wall']:.2f} | {r['leaves_per_s']:.1f} | "
                         f"{r['speedup_vs_serial']:.2f} |")
        lines += ["", f"Parallel efficiency on 2 workers: {eff2:.2f}; the columns 8 and 128 "
                  "divide the CPU seconds by (workers x that efficiency)."]
    return "\n".join(lines)


def fill(doc: Path, parts: dict[str, str]) -> None:
    """Write each part between ``<!-- atlas:NAME -->`` and ``<!-- /atlas:NAME -->`` in ``doc``
    (a bare placeholder line ``NAME`` is replaced by the markers the first time)."""
    text = doc.read_text()
    for name, body in parts.items():
        start, end = f"<!-- atlas:{name} -->", f"<!-- /atlas:{name} -->"
        block = f"{start}\n{body}\n{end}"
        if start in text:
            i, j = text.index(start), text.index(end) + len(end)
            text = text[:i] + block + text[j:]
        elif f"\n{name}\n" in text:
            text = text.replace(f"\n{name}\n", f"\n{block}\n", 1)
    doc.write_text(text)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--statement", default="h_bound")
    p.add_argument("--base", type=int, default=8)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--atlas", type=Path, default=None, help="a computed atlas folder")
    p.add_argument("--json", type=Path, default=None)
    p.add_argument("--reuse", type=Path, default=None,
                   help="the --json of an earlier run: its throughput, not measured again")
    p.add_argument("--fill", type=Path, nargs="+", default=None,
                   help="write the tables of the atlas (--atlas) into these pages "
                        "(docs/realbodies.md, docs/performance.md: each part whose "
                        "placeholder or markers the page has)")
    ns = p.parse_args(argv)
    if ns.reuse is not None:
        res: dict[str, Any] = {"throughput": json.loads(ns.reuse.read_text())["throughput"]}
    else:
        res = {"throughput": throughput(ns.statement, ns.base, ns.rounds)}
        res["throughput"].update(statement=ns.statement, base=ns.base, rounds=ns.rounds)
    tp = res["throughput"]
    print(f"{'engine':<10} {'wall s':>8} {'leaves/s':>9} {'cells':>6} {'cpu s':>7} "
          f"{'x serial':>9}")
    for name in ("serial", "1 worker", "2 workers"):
        r = tp[name]
        print(f"{name:<10} {r['wall']:8.2f} {r['leaves_per_s']:9.1f} {r['cells']:6.0f} "
              f"{r['cpu']:7.2f} {r['speedup_vs_serial']:9.2f}")
    eff2 = tp["2 workers"]["speedup_vs_serial"] / 2
    print(f"parallel efficiency on 2 workers (vs serial): {eff2:.2f}")
    if ns.atlas is not None:
        res["atlas"] = atlas_cost(ns.atlas, eff2)
        for row in res["atlas"]:
            print(json.dumps(row))
        if ns.fill:
            parts = {"RESULTS_TABLE": results_table(ns.atlas),
                     "FALSE_PART": false_part(ns.atlas), "BOUNDARY": boundary_table(ns.atlas),
                     "COST": cost_table(ns.atlas, tp), "RATIOS": ratios_table(),
                     "THEOREMS": theorems(ns.atlas)}
            for page in ns.fill:
                fill(page, parts)
    if ns.json is not None:
        ns.json.write_text(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

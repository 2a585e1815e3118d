"""Throughput of the thresholds campaign (issue 22.1): leaves per second, serial against 1 and
2 local workers, and the cost of each statement's campaign.

Run from a clone of the repository, with the project installed::

    python benchmarks/bench_thresholds.py                          # 3 rounds, small campaign
    python benchmarks/bench_thresholds.py --rounds 1 --folder atlas/thresholds  # + the costs
    python benchmarks/bench_thresholds.py --rounds 0 --folder atlas/thresholds \
        --fill docs/thresholds.md      # the tables of the page, from the folder (no timing)

**Throughput.** One small campaign (``sup3.h_bound_M`` and ``sup3.h2_bound`` on the b cells
1/10, 1/5, 3/10, 2/5 and the ladder 0.1 ... 1000: every proof judged by the independent
checker and written) computed into a fresh folder three ways in each round, in another order
each round: ``serial`` (this process), ``1 worker`` and ``2 workers`` (a local cluster of
single-threaded worker processes, :func:`riemann_tre.sweep.workers.local_cluster`, started and
warmed before the clock, passed as ``client``). Leaves per second are the proved leaves over
the wall time; the ratios against ``serial`` are the medians of the rounds' paired ratios (the
machine is shared: judge speed by ratios of the same run only).

**Cost per statement** (``--folder DIR``, a computed campaign): for each statement, its proofs,
leaves and the seconds of its proofs (prover and checker, as the tasks measured them, wall
time of each task on the loaded machine) -- proofs shared by two statements (``h_bound_ab``,
the tails) count for both -- and from the campaign's total the wall time on 1, 8 and 128
workers, *extrapolated* from the parallel efficiency measured here on 2 (a proof is one task;
the ladder of one (claim, b cell) runs from its top down, one proof after the other, so with
more workers than chains the longest chain bounds the time, which the extrapolation ignores).
``--rounds 0`` measures no throughput (and extrapolates nothing).

**The page** (``--fill docs/thresholds.md``, with ``--folder``): the tables of
:func:`paper_checks.claims_thresholds.markdown_tables` and the cost table, written between
the markers ``<!-- thr:NAME -->`` and ``<!-- /thr:NAME -->`` of the page.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

CLAIMS = ["sup3.h_bound_M", "sup3.h2_bound"]
B_CUTS = ["1/10", "1/5", "3/10", "2/5"]
LADDER = ["0.1", "0.3", "1", "3", "10", "30", "100", "300", "1000"]


def _warm() -> None:
    from riemann_tre.judge.verify import specs
    from riemann_tre.sweep.thresholds import prove_one

    specs()
    prove_one("h2_bound_ab", ("1/10", "1/5"), ("100", "300"), 50)


def one_run(folder: Path, engine: str, client: Any = None) -> dict[str, float]:
    from riemann_tre.sweep.thresholds import _Folder, run_thresholds

    t0 = time.perf_counter()
    run_thresholds(folder, CLAIMS, b_cuts=B_CUTS, ladder=LADDER, max_leaves=500, engine=engine,
                   client=client, progress=False)
    wall = time.perf_counter() - t0
    fold = _Folder(folder)
    fold.open(None)
    leaves = sum(r["leaves"] for r in fold.records.values())
    return {"wall": wall, "leaves": leaves, "proofs": len(fold.records),
            "task_seconds": sum(r["seconds"] for r in fold.records.values()),
            "leaves_per_s": leaves / wall}


def throughput(rounds: int) -> dict[str, Any]:
    from distributed import Client

    from riemann_tre.sweep.workers import local_cluster

    _warm()
    rows: dict[str, list[dict[str, float]]] = {"serial": [], "1 worker": [], "2 workers": []}
    with local_cluster(1) as c1, Client(c1) as k1, local_cluster(2) as c2, Client(c2) as k2:
        k1.run(_warm)
        k2.run(_warm)
        ways = [("serial", "serial", None), ("1 worker", "dask", k1), ("2 workers", "dask", k2)]
        for r in range(rounds):
            for name, engine, client in ways[r % 3:] + ways[:r % 3]:
                with tempfile.TemporaryDirectory() as tmp:
                    rows[name].append(one_run(Path(tmp), engine, client))
    out: dict[str, Any] = {}
    for name, rs in rows.items():
        out[name] = {k: statistics.median(x[k] for x in rs) for k in rs[0]}
        out[name]["speedup_vs_serial"] = statistics.median(
            s["wall"] / x["wall"] for s, x in zip(rows["serial"], rs))
    return out


def campaign_cost(folder: Path, efficiency2: float | None) -> dict[str, Any]:
    """Per statement: proofs, leaves, task seconds; the campaign's total extrapolated."""
    from riemann_tre.sweep.thresholds import STATEMENTS, _Folder

    fold = _Folder(folder)
    plan = fold.open(None)
    recs = list(fold.records.values())
    out: dict[str, Any] = {"statements": []}
    for name in plan["claims"]:
        st = STATEMENTS[name]
        mine = [r for r in recs if r["claim"] in (*st.cells, st.tail, f"{st.tail}_edge")]
        out["statements"].append({
            "statement": name, "proofs": len(mine), "leaves": sum(r["leaves"] for r in mine),
            "task_seconds": round(sum(r["seconds"] for r in mine), 1),
            "undecided": sum(r["status"] == "undecided" for r in mine),
            "undecided_seconds": round(sum(r["seconds"] for r in mine
                                           if r["status"] == "undecided"), 1)})
    total = sum(r["seconds"] for r in recs)
    out["total"] = {"proofs": len(recs), "leaves": sum(r["leaves"] for r in recs),
                    "task_seconds": round(total, 1)}
    for n in (1, 8, 128):
        if efficiency2 is not None:
            out["total"][f"extrapolated_wall_{n}"] = round(total / (n * (efficiency2 if n > 1
                                                                         else 1)), 1)
    by_claim: dict[str, dict[str, float]] = {}
    for r in recs:
        c = by_claim.setdefault(r["claim"], {"proofs": 0, "leaves": 0, "task_seconds": 0.0,
                                             "proved": 0, "fails": 0, "undecided": 0})
        c["proofs"] += 1
        c["leaves"] += r["leaves"]
        c["task_seconds"] += r["seconds"]
        c[r["status"]] += 1
    out["claims"] = by_claim
    return out


def cost_table(cost: dict[str, Any]) -> str:
    """The campaign's cost as a Markdown table: per inequality (claim of the certificates),
    proofs by verdict, leaves and task seconds, and the total."""
    lines = ["| claim | proofs (proved / fails / undecided) | leaves | task seconds |",
             "|---|---|---:|---:|"]
    for name, c in sorted(cost["claims"].items()):
        lines.append(f"| `{name}` | {c['proofs']} ({c['proved']} / {c['fails']} / "
                     f"{c['undecided']}) | {c['leaves']} | {c['task_seconds']:.1f} |")
    t = cost["total"]
    lines.append(f"| **total** | {t['proofs']} | {t['leaves']} | {t['task_seconds']:.1f} |")
    return "\n".join(lines)


def fill(doc: Path, parts: dict[str, str]) -> None:
    """Write each part between ``<!-- thr:NAME -->`` and ``<!-- /thr:NAME -->`` in ``doc``."""
    text = doc.read_text()
    for name, body in parts.items():
        start, end = f"<!-- thr:{name} -->", f"<!-- /thr:{name} -->"
        if start not in text or end not in text:
            raise SystemExit(f"{doc}: no markers {start} ... {end}")
        i, j = text.index(start), text.index(end) + len(end)
        text = text[:i] + f"{start}\n{body}\n{end}" + text[j:]
    doc.write_text(text)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--folder", type=Path, default=None, help="a computed thresholds campaign")
    p.add_argument("--json", type=Path, default=None)
    p.add_argument("--fill", type=Path, default=None,
                   help="write the tables of the folder (--folder) into this page "
                        "(docs/thresholds.md)")
    ns = p.parse_args(argv)
    res: dict[str, Any] = {}
    eff2 = None
    if ns.rounds > 0:
        res["throughput"] = throughput(ns.rounds)
        print(f"{'engine':<10} {'wall s':>8} {'leaves/s':>9} {'proofs':>7} {'task s':>7} "
              f"{'x serial':>9}")
        for name, r in res["throughput"].items():
            print(f"{name:<10} {r['wall']:8.2f} {r['leaves_per_s']:9.1f} {r['proofs']:7.0f} "
                  f"{r['task_seconds']:7.2f} {r['speedup_vs_serial']:9.2f}")
        eff2 = res["throughput"]["2 workers"]["speedup_vs_serial"] / 2
        print(f"parallel efficiency on 2 workers (vs serial): {eff2:.2f}")
    if ns.folder is not None:
        res["campaign"] = campaign_cost(ns.folder, eff2)
        for row in res["campaign"]["statements"]:
            print(json.dumps(row))
        print(json.dumps(res["campaign"]["total"]))
        if ns.fill is not None:
            from paper_checks.claims_thresholds import markdown_tables

            fill(ns.fill, {**markdown_tables(ns.folder),
                           "COST": cost_table(res["campaign"])})
    if ns.json is not None:
        ns.json.write_text(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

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


def atlas_cost(folder: Path, efficiency2: float) -> list[dict[str, Any]]:
    """The cost of each statement of a computed atlas, extrapolated to 1, 8, 128 workers."""
    from riemann_tre.sweep.verdicts import STATEMENTS, load_index

    out = []
    for st in STATEMENTS:
        ix = load_index(folder, st)
        if ix is None:
            continue
        sm = ix["summary"]
        cpu = sm["cpu_seconds"]
        row = {"statement": st, "cells": sm["cells"], "leaves": sm["leaves"],
               "cpu_seconds": cpu, "area": sm["area"],
               "wall_this_run": ix.get("wall_seconds_this_run")}
        for n in (1, 8, 128):
            row[f"extrapolated_wall_{n}"] = round(cpu / (n * (efficiency2 if n > 1 else 1)), 1)
        out.append(row)
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--statement", default="h_bound")
    p.add_argument("--base", type=int, default=8)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--atlas", type=Path, default=None, help="a computed atlas folder")
    p.add_argument("--json", type=Path, default=None)
    ns = p.parse_args(argv)
    res: dict[str, Any] = {"throughput": throughput(ns.statement, ns.base, ns.rounds)}
    print(f"{'engine':<10} {'wall s':>8} {'leaves/s':>9} {'cells':>6} {'cpu s':>7} "
          f"{'x serial':>9}")
    for name, r in res["throughput"].items():
        print(f"{name:<10} {r['wall']:8.2f} {r['leaves_per_s']:9.1f} {r['cells']:6.0f} "
              f"{r['cpu']:7.2f} {r['speedup_vs_serial']:9.2f}")
    eff2 = res["throughput"]["2 workers"]["speedup_vs_serial"] / 2
    print(f"parallel efficiency on 2 workers (vs serial): {eff2:.2f}")
    if ns.atlas is not None:
        res["atlas"] = atlas_cost(ns.atlas, eff2)
        for row in res["atlas"]:
            print(json.dumps(row))
    if ns.json is not None:
        ns.json.write_text(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

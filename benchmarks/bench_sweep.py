"""Throughput of sweeps and proof campaigns on Dask: serial against 1 and 2 local workers.

Run from a clone of the repository, with the project installed::

    pip install -e .
    python benchmarks/bench_sweep.py                      # 10^4 points at 50 digits, ~5 min
    python benchmarks/bench_sweep.py --points 2000 --rounds 3          # quicker
    python benchmarks/bench_sweep.py --scaling            # + cost per point vs dps, atlas estimates

**Sweep.** A grid of ``--points`` eps_S points (default 10^4) at ``--dps`` digits (default 50)
over (a, b, c_norm), computed five ways, each into a fresh Zarr store:

* ``raw``: :func:`riemann_tre.sweep.engine.compute_chunk` over the engine's chunks in this
  process, no store: the cost of the points themselves;
* ``serial``: :func:`~riemann_tre.sweep.run_sweep` with ``engine="serial"`` (adds the store);
* ``2 processes``: two plain warmed processes (a ``ProcessPoolExecutor``) computing the same
  chunks, no engine and no store: what two processes get out of this machine at best;
* ``1 worker``, ``2 workers``: a local cluster of single-threaded worker processes
  (:func:`riemann_tre.sweep.workers.local_cluster`, started before the clock, as a running
  cluster would be), warm; the first sweep on the fresh workers is timed once as ``cold``.

All run in one process, which is warmed first (a 4-point sweep: the imports of zarr and xarray,
the constants of the precision), ``--rounds`` times (default 5), each round in another order;
the tables give medians, and each ratio is the median of the rounds' paired ratios.

This machine's two cores change speed, each on its own, by up to 1.8x for seconds at a time
(``docs/performance.md``), which moves a single wall-clock ratio by tens of per cent. So each
target is judged three ways: the wall times; the wall times *at equal core speed*, i.e. each
run's wall time per CPU second of its points (their thread time in the tasks, which the
engine reports as ``SweepReport.cpu_seconds``: a slow core makes both slower); and, for the
overhead, the engine's CPU outside the points (the workers' CPU outside their tasks, this
process's CPU with the scheduler and the store) against the points' own CPU.

**Campaign.** The proof of ``h_bound`` (|h| <= M(1/2)) over a box of bodies, serial
(:func:`riemann_tre.certify.bnb.prove`) against :func:`riemann_tre.sweep.campaign.prove_campaign`
on 1 and 2 warmed workers, in leaves per second, with a check that the leaves are the serial
search's, in the same rounds.

**Scaling** (``--scaling``): the cost per point of eps_S at 50, 100, 200, 500 and 1000 digits on
a sample of the twist-defect atlas (resolution 8, its three panels; median of the rounds), the
fitted exponent of ``cost ~ dps^p``, the cost per point of the Fig. 7 map (double precision),
and from these and the measured parallel efficiency the time the atlases would take on N
workers (``docs/performance.md``).

Targets (issue 12): 2 workers >= 1.7x serial on 2 cores; the engine overhead under 10 % of a
point's cost at 50 digits; 2 workers beat serial on the campaign.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import os
import statistics
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from riemann_tre.sweep.engine import format_duration

CAMPAIGN_REGION = {"a": "5:50", "b": "0.05:0.5"}  # 1601 leaves


def _cpu_here() -> float:
    t = os.times()
    return t.user + t.system


def _cpu_workers(client: Any) -> float:
    def cpu() -> float:
        import psutil

        t = psutil.Process().cpu_times()
        return float(t.user + t.system)

    return float(sum(client.run(cpu).values()))


def _cpu_pool(pool: Any) -> float:
    import psutil

    return float(sum(sum(psutil.Process(pid).cpu_times()[:2]) for pid in pool._processes))


def _pool_warm(dps: int) -> None:
    from riemann_tre.sweep import Grid
    from riemann_tre.sweep.engine import compute_chunk

    compute_chunk("eps_S", Grid.parse(["a=3,30", "b=0.5", "c_norm=-0.5,0.5"]).columns(), dps)


def _pool_chunk(cols: dict[str, Any], dps: int) -> float:
    """A plain process's task: the points of one chunk, no engine, no store; its thread time."""
    from riemann_tre.sweep.engine import compute_chunk

    t0 = time.thread_time()
    compute_chunk("eps_S", cols, dps)
    return time.thread_time() - t0


def _median(xs: list[float]) -> float:
    return statistics.median(xs)


Row = dict[str, float]


def sweep_bench(points: int, dps: int, rounds: int, tmp: Path) -> dict[str, Any]:
    import distributed

    from riemann_tre.sweep import Grid, run_sweep
    from riemann_tre.sweep.engine import compute_chunk, default_chunk
    from riemann_tre.sweep.store import Layout
    from riemann_tre.sweep.workers import local_cluster

    side = max(2, round((points / 4) ** 0.5))
    grid = Grid.parse([f"a=2:2000:{side}:log", f"b=0.05:0.9:{side}", "c_norm=-0.9,-0.1,0.1,0.9"])
    n = len(grid)
    chunk = default_chunk(n)
    layout = Layout.of(grid.shape, chunk)  # the engine's tasks: blocks of at most chunk points
    chunks = [grid.columns(*layout.span(i)) for i in range(len(layout))]
    # warm this process as the workers are warmed: imports, per-precision constants, the store
    run_sweep("eps_S", Grid.parse(["a=3,30", "b=0.5", "c_norm=-0.5,0.5"]), tmp / "warm.zarr",
              dps=dps, engine="serial", progress=False)
    runs = iter(range(10**6))

    def timed(fn: Any, workers: Any = None) -> Row:
        """Wall and CPU seconds of ``fn()``, which returns the CPU of the points themselves."""
        cw = workers() if workers else 0.0
        c, t = _cpu_here(), time.perf_counter()
        points_cpu = fn()
        wall, here = time.perf_counter() - t, _cpu_here() - c
        return {"wall": wall, "here": here, "workers": (workers() - cw) if workers else 0.0,
                "points": points_cpu}

    def raw() -> float:
        t0 = time.thread_time()
        for cols in chunks:
            compute_chunk("eps_S", cols, dps)
        return time.thread_time() - t0

    def sweep(**kw: Any) -> Any:
        return lambda: run_sweep("eps_S", grid, tmp / f"s{next(runs)}.zarr", dps=dps,
                                 chunk=chunk, progress=False, **kw).cpu_seconds

    ctx = multiprocessing.get_context("spawn")
    with (local_cluster(1) as lc1, distributed.Client(lc1) as c1,
          local_cluster(2) as lc2, distributed.Client(lc2) as c2,
          ProcessPoolExecutor(2, mp_context=ctx, initializer=_pool_warm,
                              initargs=(dps,)) as pool):
        list(pool.map(_pool_warm, [dps, dps]))  # both processes started and warm

        def plain() -> float:
            return sum(pool.map(_pool_chunk, chunks, [dps] * len(chunks)))

        configs = {
            "raw": (raw, None),
            "serial": (sweep(engine="serial"), None),
            "2 processes": (plain, lambda: _cpu_pool(pool)),
            "1 worker": (sweep(client=c1), lambda: _cpu_workers(c1)),
            "2 workers": (sweep(client=c2), lambda: _cpu_workers(c2)),
        }
        # the first sweep on the fresh workers (imports, warm-up inside the clock), once
        cold = {"1 worker": timed(*configs["1 worker"]), "2 workers": timed(*configs["2 workers"])}
        table: dict[str, list[Row]] = {k: [] for k in configs}
        names = list(configs)
        for r in range(rounds):  # each round in another order: no configuration always first
            for name in names[r % len(names):] + names[:r % len(names)]:
                table[name].append(timed(*configs[name]))
    return {"n": n, "dps": dps, "chunk": chunk, "tasks": len(layout), "block": layout.block,
            "rounds": rounds, "table": table, "cold": cold}


def campaign_bench(rounds: int) -> dict[str, Any]:
    import distributed

    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.registry import build
    from riemann_tre.sweep.campaign import prove_campaign
    from riemann_tre.sweep.workers import local_cluster

    def boxes(p: Any) -> list[Any]:
        return sorted((lf.chart, sorted(lf.box.items())) for lf in p.leaves)

    ref = prove(build("h_bound", CAMPAIGN_REGION))
    ref_boxes = boxes(ref)
    table: dict[str, list[tuple[float, float, float, int, bool]]] = {
        "serial (certify.bnb)": [], "1 worker": [], "2 workers": []}
    with (local_cluster(1) as lc1, distributed.Client(lc1) as c1,
          local_cluster(2) as lc2, distributed.Client(lc2) as c2):
        clients = {"1 worker": c1, "2 workers": c2}
        for c in clients.values():
            prove_campaign("h_bound", {"a": "10:20"}, client=c)  # warm the workers
        names = list(table)
        for r in range(rounds):
            for name in names[r % 3:] + names[:r % 3]:
                cl = clients.get(name)
                cw, c, t = (_cpu_workers(cl) if cl else 0.0), _cpu_here(), time.perf_counter()
                pr = (prove_campaign("h_bound", CAMPAIGN_REGION, client=cl) if cl else
                      prove(build("h_bound", CAMPAIGN_REGION)))
                table[name].append((time.perf_counter() - t, _cpu_here() - c,
                                    (_cpu_workers(cl) - cw) if cl else 0.0, pr.n_leaves,
                                    boxes(pr) == ref_boxes))
    return {"table": table, "rounds": rounds}


def scaling_bench(dps_list: list[int], rounds: int) -> dict[str, Any]:
    from riemann_tre.sweep.atlas import atlas_panels
    from riemann_tre.sweep.engine import compute_chunk

    sample = atlas_panels("twist-defect", 8)
    cols = [p.grid.columns() for p in sample]
    n = sum(len(p.grid) for p in sample)
    compute_chunk("eps_S", cols[0], dps_list[0])  # imports
    for d in dps_list:
        compute_chunk("eps_S", {k: v[:2] for k, v in cols[0].items()}, d)  # constants at d
    runs: dict[int, list[float]] = {d: [] for d in dps_list}
    ok = 0
    for r in range(rounds):  # rounds in rotated order; the median of each precision's rounds
        for d in dps_list[r % len(dps_list):] + dps_list[:r % len(dps_list)]:
            c0 = time.thread_time()
            ok = sum(int((compute_chunk("eps_S", c, d).status == 0).sum()) for c in cols)
            runs[d].append((time.thread_time() - c0) / n)
    cost = {d: _median(v) for d, v in runs.items()}
    xs = [math.log(d) for d in dps_list]
    ys = [math.log(cost[d]) for d in dps_list]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    p = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    fig7 = atlas_panels("fig7", 200, a=12.54, b=0.06)[0]
    fig7_runs = []
    for _ in range(rounds):
        c0 = time.thread_time()
        compute_chunk("twist_psi", fig7.grid.columns(), 15)
        fig7_runs.append((time.thread_time() - c0) / len(fig7.grid))
    return {"n": n, "ok": ok, "cost": cost, "spread": {d: (min(v), max(v)) for d, v in
                                                        runs.items()},
            "exponent": p, "fig7_cost": _median(fig7_runs)}


def _ratio(num: list[float], den: list[float]) -> tuple[float, str]:
    """The median of the paired ratios num[r] / den[r] of the rounds, and all of them."""
    rs = [x / y for x, y in zip(num, den)]
    return _median(rs), " ".join(f"{x:.2f}" for x in rs)


def print_sweep(sw: dict[str, Any]) -> float:
    """Print the sweep's tables; return the 2-worker parallel efficiency against ``raw`` at
    equal core speed (for the atlas estimates)."""
    n, table = sw["n"], sw["table"]
    wall = {k: [r["wall"] for r in rows] for k, rows in table.items()}
    print(f"\neps_S sweep: {n} points at {sw['dps']} digits, {sw['tasks']} tasks of at most "
          f"{sw['chunk']} points (blocks {sw['block']}), {sw['rounds']} rounds (medians; wall "
          "min-max over the rounds)")
    print(f"| {'engine':16s} | {'wall s':>7s} | {'min-max':>11s} | {'points/s':>8s} | "
          f"{'vs serial':>9s} | {'CPU s here':>10s} | {'CPU s workers':>13s} | "
          f"{'CPU s points':>12s} |")
    print(f"|{'-' * 18}|{'-' * 9}|{'-' * 13}|{'-' * 10}|{'-' * 11}|{'-' * 12}|{'-' * 15}|"
          f"{'-' * 14}|")

    def line(name: str, rows: list[Row], vs: str) -> None:
        w = [r["wall"] for r in rows]
        med = {k: _median([r[k] for r in rows]) for k in rows[0]}
        wtxt = f"{med['workers']:13.2f}" if med["workers"] else f"{'-':>13s}"
        print(f"| {name:16s} | {med['wall']:7.2f} | {min(w):5.2f}-{max(w):5.2f} | "
              f"{n / med['wall']:8.0f} | {vs:>9s} | {med['here']:10.2f} | {wtxt} | "
              f"{med['points']:12.2f} |")

    for name, rows in table.items():
        line(name, rows, f"{_ratio(wall['serial'], wall[name])[0]:.2f}x")
    for name, row in sw["cold"].items():
        line(f"{name} cold", [row], "-")
    # Each run's wall time per CPU second of its points: the points' own CPU time is the
    # yardstick of how fast the cores were during that run (this machine's cores change speed
    # by up to 1.8x for seconds at a time, each on its own), so these ratios compare the
    # engines at equal core speed.
    per = {k: [r["wall"] / r["points"] for r in rows] for k, rows in table.items()}
    speedup2, each = _ratio(wall["serial"], wall["2 workers"])
    norm2, each_n = _ratio(per["serial"], per["2 workers"])
    ceiling, each_c = _ratio(wall["serial"], wall["2 processes"])
    norm_c, _ = _ratio(per["serial"], per["2 processes"])
    def judge(how: str, text: str, met: bool) -> None:
        print(f"  {how + ':':21s} {text}: {'met' if met else 'missed'}")

    print("2 workers / serial (target >= 1.7x):")
    judge("wall time", f"{speedup2:.2f}x (rounds {each})", speedup2 >= 1.7)
    judge("at equal core speed", f"{norm2:.2f}x (rounds {each_n})", norm2 >= 1.7)
    print(f"  the machine's ceiling, 2 plain processes (no engine, no store): {ceiling:.2f}x "
          f"(rounds {each_c}), {norm_c:.2f}x at equal core speed")
    o_wall, each_o = _ratio(wall["1 worker"], wall["raw"])
    o_norm, each_on = _ratio(per["1 worker"], per["raw"])
    print("engine overhead per point, 1 worker against raw (target < 10%):")
    judge("wall time", f"{o_wall - 1:+.1%} (ratios {each_o})", o_wall - 1 < 0.10)
    judge("at equal core speed", f"{o_norm - 1:+.1%} (ratios {each_on})", o_norm - 1 < 0.10)
    for name in ("1 worker", "2 workers"):
        rows = table[name]
        pts = sum(r["points"] for r in rows)
        wk = (sum(r["workers"] for r in rows) - pts) / pts
        cl = sum(r["here"] for r in rows) / pts
        print(f"  CPU, {name}: {wk + cl:+.1%} of the points' own CPU (workers outside the "
              f"tasks {wk:+.1%}, client with scheduler and store {cl:+.1%}): "
              f"{'met' if wk + cl < 0.10 else 'missed'}")
    for name, row in sw["cold"].items():
        print(f"cold, {name}: the first sweep on fresh workers took "
              f"{row['wall'] - _median(wall[name]):+.2f} s over the warm median "
              "(imports and warm-up: per worker, not per point)")
    return _ratio(per["raw"], [2 * x for x in per["2 workers"]])[0]


def print_campaign(cp: dict[str, Any]) -> None:
    table = cp["table"]
    wall = {k: [r[0] for r in rows] for k, rows in table.items()}
    print(f"\nproof campaign h_bound on {CAMPAIGN_REGION}, {cp['rounds']} rounds (medians)")
    print(f"| {'engine':20s} | {'wall s':>7s} | {'min-max':>11s} | {'leaves':>6s} | "
          f"{'leaves/s':>8s} | {'vs serial':>9s} | {'CPU s here':>10s} | "
          f"{'CPU s workers':>13s} | same leaves |")
    print(f"|{'-' * 22}|{'-' * 9}|{'-' * 13}|{'-' * 8}|{'-' * 10}|{'-' * 11}|{'-' * 12}|"
          f"{'-' * 15}|{'-' * 13}|")
    for name, rows in table.items():
        w = wall[name]
        med_w = _median(w)
        here, wk = _median([r[1] for r in rows]), _median([r[2] for r in rows])
        leaves = rows[0][3]
        same = all(r[4] for r in rows) and all(r[3] == leaves for r in rows)
        wtxt = f"{wk:13.2f}" if wk else f"{'-':>13s}"
        print(f"| {name:20s} | {med_w:7.2f} | {min(w):5.2f}-{max(w):5.2f} | {leaves:6d} | "
              f"{leaves / med_w:8.0f} | {_ratio(wall['serial (certify.bnb)'], w)[0]:8.2f}x | "
              f"{here:10.2f} | {wtxt} | {'yes' if same else 'NO':11s} |")
    r2, each = _ratio(wall["serial (certify.bnb)"], wall["2 workers"])
    print(f"campaign 2 workers / serial: {r2:.2f}x (rounds {each}; target > 1: "
          f"{'met' if r2 > 1 else 'missed'})")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--points", type=int, default=10_000)
    ap.add_argument("--dps", type=int, default=50)
    ap.add_argument("--rounds", type=int, default=5,
                    help="rounds of every configuration, each round in another order "
                         "(the ratios are medians of the rounds' ratios)")
    ap.add_argument("--no-sweep", action="store_true")
    ap.add_argument("--no-campaign", action="store_true")
    ap.add_argument("--scaling", action="store_true",
                    help="cost per point vs dps on an atlas sample, and atlas estimates")
    ap.add_argument("--efficiency", type=float, default=None,
                    help="parallel efficiency for the estimates (default: the measured "
                         "2-worker speedup over raw at equal core speed, / 2)")
    ns = ap.parse_args(argv)
    import logging

    logging.getLogger("distributed").setLevel(logging.ERROR)  # no shutdown chatter in the table
    if hasattr(sys.stdout, "reconfigure"):
        sys.stdout.reconfigure(line_buffering=True)  # each table as it is ready, also in a pipe
    tmp = Path(tempfile.mkdtemp())
    print(f"bench_sweep: {os.cpu_count()} CPUs, load average "
          f"{' '.join(f'{x:.1f}' for x in os.getloadavg())}")
    efficiency = 0.0
    if not ns.no_sweep:
        efficiency = print_sweep(sweep_bench(ns.points, ns.dps, ns.rounds, tmp))
    if not ns.no_campaign:
        print_campaign(campaign_bench(ns.rounds))
    if ns.scaling:
        sc = scaling_bench([50, 100, 200, 500, 1000], ns.rounds)
        print(f"\neps_S cost per point on the twist-defect atlas at resolution 8 "
              f"({sc['n']} points, {sc['ok']} with a solution; median of {ns.rounds} rounds)")
        print("| dps  | CPU ms per point | min-max over the rounds |")
        print("|------|------------------|-------------------------|")
        for d, c in sc["cost"].items():
            lo, hi = sc["spread"][d]
            print(f"| {d:4d} | {1e3 * c:16.2f} | {1e3 * lo:10.2f}-{1e3 * hi:<12.2f} |")
        print(f"fit CPU cost ~ dps^p over 50..1000 digits: p = {sc['exponent']:.2f}")
        print(f"Fig. 7 map (double precision): {1e6 * sc['fig7_cost']:.1f} us CPU per point")
        eff = ns.efficiency or efficiency or 0.85
        how = ("given" if ns.efficiency else "measured: 2 workers against raw at equal core "
               "speed" if efficiency else
               "assumed: run the sweep part or pass --efficiency")
        c1000 = sc["cost"][1000]
        n_atlas = 3 * 160 * 160
        print(f"\nestimates from the CPU cost per point, parallel efficiency {eff:.2f} ({how}):")
        if os.getloadavg()[0] > (os.cpu_count() or 1) and not ns.efficiency:
            print("(the machine is loaded: a measured efficiency means little; "
                  "pass --efficiency from an idle run)")
        print(f"| {'workers':>7s} | {'twist-defect atlas, 3 x 160^2 points, 1000 digits':>50s} | "
              f"{'Fig. 7 map 2000^2':>17s} |")
        print(f"|{'-' * 9}|{'-' * 52}|{'-' * 19}|")
        for w in (1, 2, 8, 32, 128):
            e = 1.0 if w == 1 else eff
            print(f"| {w:7d} | {format_duration(n_atlas * c1000 / (w * e)):>50s} | "
                  f"{format_duration(4e6 * sc['fig7_cost'] / (w * e)):>17s} |")


if __name__ == "__main__":
    main()

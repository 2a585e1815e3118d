"""Throughput of sweeps and proof campaigns on Dask: serial against 1 and 2 local workers.

Run from a clone of the repository, with the project installed::

    pip install -e .
    python benchmarks/bench_sweep.py                      # 10^4 points at 50 digits, ~2 min
    python benchmarks/bench_sweep.py --points 2000        # quicker
    python benchmarks/bench_sweep.py --scaling            # + cost per point vs dps, atlas estimates

**Sweep.** A grid of ``--points`` eps_S points (default 10^4) at ``--dps`` digits (default 50)
over (a, b, c_norm), computed five ways, each into a fresh Zarr store, all in one run:

* ``raw``: :func:`riemann_tre.sweep.engine.compute_chunk` over the engine's chunks in this
  process, no store: the cost of the points themselves;
* ``serial``: :func:`~riemann_tre.sweep.run_sweep` with ``engine="serial"`` (adds the store);
* ``N workers cold`` and ``warm`` (N = 1, 2): a local cluster of single-threaded worker processes
  (:func:`riemann_tre.sweep.workers.local_cluster`, started before the clock, as a running
  cluster would be); *cold* is the first sweep on the fresh workers (they import the library
  and warm up inside the clock), *warm* a second sweep on the same workers.

This process is warmed first (a 4-point sweep: the imports of zarr and xarray, the constants of
the precision), so that ``raw`` and ``serial`` start as warm as the warm workers. Besides the wall
times the table gives the CPU seconds of this process and of the workers (psutil): on a shared
machine the wall times follow the load, the CPU times much less. The engine's per-point overhead
is ``(t_1worker - t_raw) / t_raw``, warm (and cold), in wall time and in CPU time (the workers'
CPU against the raw run's).

**Campaign.** The proof of ``h_bound`` (|h| <= M(1/2)) over a box of bodies, serial
(:func:`riemann_tre.certify.bnb.prove`) against :func:`riemann_tre.sweep.campaign.prove_campaign`
on 1 and 2 warmed workers, in leaves per second, with a check that the leaves are the serial
search's.

**Scaling** (``--scaling``): the cost per point of eps_S at 50, 100, 200, 500 and 1000 digits on
a sample of the twist-defect atlas (resolution 8, its three panels), the fitted exponent of
``cost ~ dps^p``, the cost per point of the Fig. 7 map (double precision), and from these and the
measured parallel efficiency the time the atlases would take on N workers
(``docs/performance.md``).

Targets (issue 12): 2 workers >= 1.7x serial on 2 cores; the engine overhead under 10 % of a
point's cost at 50 digits; 2 workers beat serial on the campaign.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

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


def sweep_bench(points: int, dps: int, tmp: Path) -> dict[str, Any]:
    import distributed

    from riemann_tre.sweep import Grid, run_sweep
    from riemann_tre.sweep.engine import compute_chunk, default_chunk
    from riemann_tre.sweep.workers import local_cluster

    side = max(2, round((points / 4) ** 0.5))
    grid = Grid.parse([f"a=2:2000:{side}:log", f"b=0.05:0.9:{side}", "c_norm=-0.9,-0.1,0.1,0.9"])
    n = len(grid)
    chunk = default_chunk(n, 2)
    # warm this process as the workers are warmed: imports, per-precision constants, the store
    run_sweep("eps_S", Grid.parse(["a=3,30", "b=0.5", "c_norm=-0.5,0.5"]), tmp / "warm.zarr",
              dps=dps, engine="serial", progress=False)
    rows: list[tuple[str, float, float, float | None]] = []  # name, wall, cpu here, cpu workers

    t, c = time.perf_counter(), _cpu_here()
    for i in range(0, n, chunk):
        compute_chunk("eps_S", grid.columns(i, min(n, i + chunk)), dps)
    rows.append(("raw (no store)", time.perf_counter() - t, _cpu_here() - c, None))

    t, c = time.perf_counter(), _cpu_here()
    run_sweep("eps_S", grid, tmp / "serial.zarr", dps=dps, engine="serial", chunk=chunk,
              progress=False)
    rows.append(("serial", time.perf_counter() - t, _cpu_here() - c, None))

    for w in (1, 2):
        with local_cluster(w) as lc, distributed.Client(lc) as client:
            for state in ("cold", "warm"):
                cw, c, t = _cpu_workers(client), _cpu_here(), time.perf_counter()
                run_sweep("eps_S", grid, tmp / f"w{w}{state}.zarr", dps=dps, client=client,
                          chunk=chunk, progress=False)
                rows.append((f"{w} worker{'s' if w > 1 else ''} {state}",
                             time.perf_counter() - t, _cpu_here() - c,
                             _cpu_workers(client) - cw))
    return {"n": n, "dps": dps, "chunk": chunk, "rows": rows}


def campaign_bench() -> dict[str, Any]:
    import distributed

    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.inequalities import build
    from riemann_tre.sweep.campaign import prove_campaign
    from riemann_tre.sweep.workers import local_cluster

    def boxes(p: Any) -> list[Any]:
        return sorted((lf.chart, sorted(lf.box.items())) for lf in p.leaves)

    t, c = time.perf_counter(), _cpu_here()
    ref = prove(build("h_bound", CAMPAIGN_REGION))
    rows: list[tuple[str, float, float, float | None, int, bool]] = [
        ("serial (certify.bnb)", time.perf_counter() - t, _cpu_here() - c, None, ref.n_leaves,
         True)]
    for w in (1, 2):
        with local_cluster(w) as lc, distributed.Client(lc) as client:
            prove_campaign("h_bound", {"a": "10:20"}, client=client)  # warm the workers
            cw, c, t = _cpu_workers(client), _cpu_here(), time.perf_counter()
            pr = prove_campaign("h_bound", CAMPAIGN_REGION, client=client)
            rows.append((f"{w} worker{'s' if w > 1 else ''}", time.perf_counter() - t,
                         _cpu_here() - c, _cpu_workers(client) - cw, pr.n_leaves,
                         boxes(pr) == boxes(ref)))
    return {"rows": rows}


def scaling_bench(dps_list: list[int]) -> dict[str, Any]:
    from riemann_tre.sweep.atlas import atlas_panels
    from riemann_tre.sweep.engine import compute_chunk

    sample = atlas_panels("twist-defect", 8)
    cols = [p.grid.columns() for p in sample]
    n = sum(len(p.grid) for p in sample)
    compute_chunk("eps_S", cols[0], dps_list[0])  # imports
    cost, wall = {}, {}
    for d in dps_list:
        compute_chunk("eps_S", {k: v[:2] for k, v in cols[0].items()}, d)  # constants at d
        t, c0 = time.perf_counter(), time.thread_time()
        ok = 0
        for c in cols:
            ok += int((compute_chunk("eps_S", c, d).status == 0).sum())
        cost[d], wall[d] = (time.thread_time() - c0) / n, (time.perf_counter() - t) / n
    xs = [math.log(d) for d in dps_list]
    ys = [math.log(cost[d]) for d in dps_list]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    p = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    fig7 = atlas_panels("fig7", 200, a=12.54, b=0.06)[0]
    c0 = time.thread_time()
    compute_chunk("twist_psi", fig7.grid.columns(), 15)
    fig7_cost = (time.thread_time() - c0) / len(fig7.grid)
    return {"n": n, "ok": ok, "cost": cost, "wall": wall, "exponent": p, "fig7_cost": fig7_cost}


def _fmt_s(s: float) -> str:
    if s < 120:
        return f"{s:.0f} s"
    if s < 7200:
        return f"{s / 60:.0f} min"
    if s < 2 * 86400:
        return f"{s / 3600:.1f} h"
    return f"{s / 86400:.1f} d"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--points", type=int, default=10_000)
    ap.add_argument("--dps", type=int, default=50)
    ap.add_argument("--no-sweep", action="store_true")
    ap.add_argument("--no-campaign", action="store_true")
    ap.add_argument("--scaling", action="store_true",
                    help="cost per point vs dps on an atlas sample, and atlas estimates")
    ap.add_argument("--efficiency", type=float, default=None,
                    help="parallel efficiency for the estimates (default: the measured "
                         "2-worker speedup / 2)")
    ns = ap.parse_args(argv)
    import logging

    logging.getLogger("distributed").setLevel(logging.ERROR)  # no shutdown chatter in the table
    if hasattr(sys.stdout, "reconfigure"):
        sys.stdout.reconfigure(line_buffering=True)  # each table as it is ready, also in a pipe
    tmp = Path(tempfile.mkdtemp())
    print(f"bench_sweep: {os.cpu_count()} CPUs, load average "
          f"{' '.join(f'{x:.1f}' for x in os.getloadavg())}")
    speedup2 = 0.0
    if not ns.no_sweep:
        sw = sweep_bench(ns.points, ns.dps, tmp)
        n, rows = sw["n"], sw["rows"]
        t = {name: (wall, cpu, wcpu) for name, wall, cpu, wcpu in rows}
        t_raw, cpu_raw = t["raw (no store)"][0], t["raw (no store)"][1]
        t_ser = t["serial"][0]
        print(f"\neps_S sweep: {n} points at {ns.dps} digits, {sw['chunk']} points per task")
        print(f"| {'engine':16s} | {'wall s':>7s} | {'points/s':>8s} | {'vs serial':>9s} | "
              f"{'CPU s here':>10s} | {'CPU s workers':>13s} |")
        print(f"|{'-' * 18}|{'-' * 9}|{'-' * 10}|{'-' * 11}|{'-' * 12}|{'-' * 15}|")
        for name, wall, cpu, wcpu in rows:
            wtxt = f"{wcpu:13.2f}" if wcpu is not None else f"{'-':>13s}"
            print(f"| {name:16s} | {wall:7.2f} | {n / wall:8.0f} | {t_ser / wall:8.2f}x | "
                  f"{cpu:10.2f} | {wtxt} |")
        speedup2 = t_ser / t["2 workers warm"][0]
        cold2 = t_ser / t["2 workers cold"][0]
        print(f"2 workers warm / serial: {speedup2:.2f}x (target >= 1.7x: "
              f"{'met' if speedup2 >= 1.7 else 'missed'}); cold {cold2:.2f}x")
        for state in ("warm", "cold"):
            wall, _, wcpu = t[f"1 worker {state}"]
            o_wall, o_cpu = (wall - t_raw) / t_raw, ((wcpu or 0.0) - cpu_raw) / cpu_raw
            print(f"engine overhead per point, 1 worker {state} vs raw: wall {o_wall:+.1%}, "
                  f"worker CPU {o_cpu:+.1%} (target < 10%: "
                  f"{'met' if max(o_wall, o_cpu) < 0.10 else 'missed'})")
    if not ns.no_campaign:
        cp = campaign_bench()
        t_s = cp["rows"][0][1]
        print(f"\nproof campaign h_bound on {CAMPAIGN_REGION}")
        print(f"| {'engine':20s} | {'wall s':>7s} | {'leaves':>6s} | {'leaves/s':>8s} | "
              f"{'vs serial':>9s} | {'CPU s here':>10s} | {'CPU s workers':>13s} | "
              "same leaves |")
        print(f"|{'-' * 22}|{'-' * 9}|{'-' * 8}|{'-' * 10}|{'-' * 11}|{'-' * 12}|{'-' * 15}|"
              f"{'-' * 13}|")
        for name, sec, cpu, wcpu, leaves, same in cp["rows"]:
            wtxt = f"{wcpu:13.2f}" if wcpu is not None else f"{'-':>13s}"
            print(f"| {name:20s} | {sec:7.2f} | {leaves:6d} | {leaves / sec:8.0f} | "
                  f"{t_s / sec:8.2f}x | {cpu:10.2f} | {wtxt} | {'yes' if same else 'NO':11s} |")
        r2 = t_s / cp["rows"][2][1]
        print(f"campaign 2 workers / serial: {r2:.2f}x (target > 1: "
              f"{'met' if r2 > 1 else 'missed'})")
    if ns.scaling:
        sc = scaling_bench([50, 100, 200, 500, 1000])
        print(f"\neps_S cost per point on the twist-defect atlas at resolution 8 "
              f"({sc['n']} points, {sc['ok']} with a solution)")
        print("| dps  | CPU ms per point | wall ms per point |")
        print("|------|------------------|-------------------|")
        for d, c in sc["cost"].items():
            print(f"| {d:4d} | {1e3 * c:16.2f} | {1e3 * sc['wall'][d]:17.2f} |")
        print(f"fit CPU cost ~ dps^p over 50..1000 digits: p = {sc['exponent']:.2f}")
        print(f"Fig. 7 map (double precision): {1e6 * sc['fig7_cost']:.1f} us CPU per point")
        eff = ns.efficiency or (speedup2 / 2 if speedup2 else 0.85)
        how = ("given" if ns.efficiency else "measured, 2 workers" if speedup2 else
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
            print(f"| {w:7d} | {_fmt_s(n_atlas * c1000 / (w * e)):>50s} | "
                  f"{_fmt_s(4e6 * sc['fig7_cost'] / (w * e)):>17s} |")


if __name__ == "__main__":
    main()

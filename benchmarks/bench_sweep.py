"""Throughput of a sweep on Dask: serial against 1 and 2 local workers, in one run.

A grid of ``--points`` eps_S points (default 10^4) at ``--dps`` digits (default 50) over
(a, b, c_norm) is computed four ways, each into a fresh Zarr store:

* ``raw``: :func:`riemann_tre.sweep.engine.compute_chunk` on the whole grid in this process,
  no store (the cost of the points themselves);
* ``serial``: :func:`~riemann_tre.sweep.run_sweep` with ``engine="serial"`` (adds the store);
* ``1 worker`` and ``2 workers``: a ``LocalCluster`` of single-threaded worker processes
  (started before the clock, as a running cluster would be).

It prints points per second, each as a ratio to ``serial``, and the engine's per-point
overhead ``(t_1worker - t_raw) / t_raw``; then a proof campaign
(:mod:`riemann_tre.sweep.campaign`) in leaves per second, serial against 1 and 2 workers.
Targets (issue 12): 2 workers >= 1.7x serial on 2 cores; the overhead under 10 %. Run from a
checkout with the project installed (``pip install -e .``)::

    python benchmarks/bench_sweep.py [--points 10000] [--dps 50]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=10_000)
    ap.add_argument("--dps", type=int, default=50)
    ns = ap.parse_args(argv)

    import distributed

    from riemann_tre.sweep import Grid, run_sweep
    from riemann_tre.sweep.engine import compute_chunk, default_chunk

    side = max(2, round((ns.points / 4) ** 0.5))
    grid = Grid.parse([f"a=2:2000:{side}:log", f"b=0.05:0.9:{side}", "c_norm=-0.9,-0.1,0.1,0.9"])
    n = len(grid)
    tmp = Path(tempfile.mkdtemp())
    rows = []

    t = time.perf_counter()
    compute_chunk("eps_S", grid.columns(), ns.dps)
    t_raw = time.perf_counter() - t
    rows.append(("raw (no store)", t_raw))

    t = time.perf_counter()
    run_sweep("eps_S", grid, tmp / "serial.zarr", dps=ns.dps, engine="serial",
              chunk=default_chunk(n, 2), progress=False)
    t_serial = time.perf_counter() - t
    rows.append(("serial", t_serial))

    for w in (1, 2):
        with distributed.LocalCluster(n_workers=w, threads_per_worker=1, processes=True,
                                      dashboard_address=":0") as lc, distributed.Client(lc) as c:
            c.run(lambda: __import__("riemann_tre.effects.tre"))  # warm the workers' imports
            t = time.perf_counter()
            run_sweep("eps_S", grid, tmp / f"w{w}.zarr", dps=ns.dps, client=c,
                      chunk=default_chunk(n, 2), progress=False)
            rows.append((f"{w} worker{'s' if w > 1 else ''}", time.perf_counter() - t))

    print(f"eps_S sweep, {n} points at {ns.dps} digits")
    print(f"{'engine':16s} {'seconds':>9s} {'points/s':>10s} {'vs serial':>10s}")
    for name, sec in rows:
        print(f"{name:16s} {sec:9.2f} {n / sec:10.0f} {t_serial / sec:9.2f}x")
    t_one = dict(rows)["1 worker"]
    print(f"engine overhead per point (1 worker vs raw): {(t_one - t_raw) / t_raw:+.1%}")

    # A proof campaign: |h| <= M(1/2) over a box of bodies (a, b), leaves per second.
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.inequalities import build
    from riemann_tre.sweep.campaign import prove_campaign

    region = {"a": "5:50", "b": "0.05:0.1"}
    t = time.perf_counter()
    ref = prove(build("h_bound", region))
    t_ser = time.perf_counter() - t
    crow = [("serial (certify.bnb)", t_ser, ref.n_leaves)]
    for w in (1, 2):
        with distributed.LocalCluster(n_workers=w, threads_per_worker=1, processes=True,
                                      dashboard_address=":0") as lc, distributed.Client(lc) as c:
            c.run(lambda: __import__("riemann_tre.certify.inequalities"))
            t = time.perf_counter()
            pr = prove_campaign("h_bound", region, client=c)
            crow.append((f"{w} worker{'s' if w > 1 else ''}", time.perf_counter() - t,
                         pr.n_leaves))
    print(f"\nproof campaign h_bound on {region}")
    print(f"{'engine':22s} {'seconds':>8s} {'leaves':>7s} {'leaves/s':>9s} {'vs serial':>10s}")
    for name, sec, n in crow:
        print(f"{name:22s} {sec:8.2f} {n:7d} {n / sec:9.0f} {t_ser / sec:9.2f}x")


if __name__ == "__main__":
    main()

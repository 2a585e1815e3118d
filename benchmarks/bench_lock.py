"""The cost of the precision lock (issue 20) on the 50-digit eps_S sweep.

Run from a clone of the repository, with the project installed::

    python benchmarks/bench_lock.py                    # 2000 points, 50 digits, 9 rounds
    python benchmarks/bench_lock.py --points 500 --rounds 5
    python benchmarks/bench_lock.py --threads           # threaded workers against serial
    python benchmarks/bench_lock.py --threads --points 4000 --dps 100

Every ``working_dps`` / ``working_prec`` block takes the process-wide re-entrant lock
(:data:`riemann_tre.lock.PRECISION_LOCK`) through ``riemann_tre.core.precision._acquire`` and
``_release``. This benchmark runs the same serial sweep (:func:`riemann_tre.sweep.run_sweep`,
``engine="serial"``, into a fresh Zarr store each time) with the lock and with those two
replaced by no-ops, in the same process, in interleaved rounds (each round runs both, in
alternating order), and reports the median of the rounds' paired ratios locked / unlocked, of
the wall time and of the points' CPU time (``SweepReport.cpu_seconds``, the thread time of the
evaluations). Both stores are checked to be equal. It also counts the lock's acquisitions per
point and times one uncontended acquire + release, which bound the cost from below without
the noise of the machine. Target: under 2 %.

``--threads`` measures what the lock is for instead (issue 20, part 1): one eps_S sweep
(default 4000 points at 100 digits: both regimes, the separatrix, ``c`` from ``-1e-6`` to
``1e-6``) run serially, on an in-process ``LocalCluster(processes=False,
threads_per_worker=2)``, and on an external ``dask scheduler`` with one ``dask worker
--nthreads 2`` started here on 127.0.0.1 (stopped by their pids at the end); it counts the
points whose stored columns (text, error, value, value_error, status, label, message) differ
from the serial store's, bit for bit. As a control that the comparison can see the failure
the lock prevents, the in-process threaded sweep runs once more with the lock replaced by
no-ops (``--no-control`` skips it).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import threading
import time
from pathlib import Path
from typing import Any


def _noop(*args: Any, **kwargs: Any) -> bool:
    return True


def _set(pair: tuple[Any, Any]) -> None:
    """Install ``pair`` as ``riemann_tre.core.precision``'s ``(_acquire, _release)``."""
    import riemann_tre.core.precision as prec

    setattr(prec, "_acquire", pair[0])  # noqa: B010 -- a monkeypatch of a module's globals
    setattr(prec, "_release", pair[1])  # noqa: B010


def main(argv: list[str] | None = None) -> dict[str, Any]:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--points", type=int, default=None, help="default 2000 (--threads: 4000)")
    ap.add_argument("--dps", type=int, default=None, help="default 50 (--threads: 100)")
    ap.add_argument("--rounds", type=int, default=9)
    ap.add_argument("--threads", action="store_true",
                    help="compare threaded Dask workers with the serial store instead")
    ap.add_argument("--no-control", action="store_true",
                    help="with --threads: skip the unlocked control run")
    ns = ap.parse_args(argv)
    if ns.threads:
        return threads(ns.points or 4000, ns.dps or 100, not ns.no_control)
    ns.points, ns.dps = ns.points or 2000, ns.dps or 50

    import numpy as np

    import riemann_tre.core.precision as prec
    from riemann_tre.sweep import Grid, run_sweep

    side = max(2, round((ns.points / 4) ** 0.5))
    grid = Grid.parse([f"a=2:2000:{side}:log", f"b=0.05:0.9:{side}",
                       "c_norm=-0.9,-0.1,0.1,0.9"])
    n = len(grid)
    tmp = Path(tempfile.mkdtemp())
    runs = iter(range(10**6))
    real = (prec._acquire, prec._release)

    def sweep(locked: bool) -> tuple[float, float, Any]:
        _set(real if locked else (_noop, _noop))
        try:
            t0 = time.perf_counter()
            rep = run_sweep("eps_S", grid, tmp / f"s{next(runs)}.zarr", dps=ns.dps,
                            engine="serial", progress=False)
            return time.perf_counter() - t0, rep.cpu_seconds, rep.dataset
        finally:
            _set(real)

    sweep(True)  # warm: imports, the constants of the precision, the store
    wall: dict[bool, list[float]] = {True: [], False: []}
    cpu: dict[bool, list[float]] = {True: [], False: []}
    stores: dict[bool, Any] = {}
    for r in range(ns.rounds):
        for locked in ((True, False) if r % 2 == 0 else (False, True)):
            w, c, ds = sweep(locked)
            wall[locked].append(w)
            cpu[locked].append(c)
            stores[locked] = ds
    equal = all((stores[True][v].values == stores[False][v].values).all()
                for v in ("text", "status")) and all(
        np.array_equal(stores[True][v].values, stores[False][v].values, equal_nan=True)
        for v in ("value", "value_error", "error"))

    # acquisitions per point, and one uncontended acquire + release
    count = [0]
    acq = real[0]

    def counting(*args: Any, **kwargs: Any) -> bool:
        count[0] += 1
        return bool(acq(*args, **kwargs))

    _set((counting, real[1]))
    try:
        run_sweep("eps_S", grid, tmp / "count.zarr", dps=ns.dps, engine="serial",
                  progress=False)
    finally:
        _set(real)
    per_point = count[0] / n
    lock = threading.RLock()
    k = 200_000
    t0 = time.perf_counter()
    for _ in range(k):
        lock.acquire()
        lock.release()
    pair = (time.perf_counter() - t0) / k

    r_wall = [a / b for a, b in zip(wall[True], wall[False])]
    r_cpu = [a / b for a, b in zip(cpu[True], cpu[False])]
    med_w, med_c = statistics.median(r_wall), statistics.median(r_cpu)
    point_cpu = statistics.median(cpu[False]) / n
    floor = per_point * pair / point_cpu
    print(f"bench_lock: eps_S sweep, {n} points at {ns.dps} digits, serial engine, "
          f"{ns.rounds} interleaved rounds")
    print(f"  wall s, locked:   median {statistics.median(wall[True]):.3f} "
          f"(min {min(wall[True]):.3f}, max {max(wall[True]):.3f})")
    print(f"  wall s, no-op:    median {statistics.median(wall[False]):.3f} "
          f"(min {min(wall[False]):.3f}, max {max(wall[False]):.3f})")
    print(f"  locked / no-op, wall:      median of paired ratios {med_w - 1:+.2%} "
          f"(rounds {' '.join(f'{x - 1:+.1%}' for x in r_wall)})")
    print(f"  locked / no-op, point CPU: median of paired ratios {med_c - 1:+.2%} "
          f"(rounds {' '.join(f'{x - 1:+.1%}' for x in r_cpu)})")
    print(f"  lock acquisitions per point: {per_point:.0f}; one uncontended acquire + release "
          f"{1e9 * pair:.0f} ns; a point {1e3 * point_cpu:.2f} ms of CPU -> floor "
          f"{floor:.3%}")
    print(f"  stores equal with and without the lock: {'yes' if equal else 'NO'}")
    print(f"  target < 2 %: {'met' if med_w - 1 < 0.02 and med_c - 1 < 0.02 else 'missed'}")
    return {"wall_ratio": med_w, "cpu_ratio": med_c, "per_point": per_point, "pair": pair,
            "floor": floor, "equal": equal, "n": n}


#: The columns compared bit for bit (the float ones as their bytes: NaN equals NaN).
COLUMNS = ("text", "error", "value", "value_error", "status", "label", "message")


def differing(d1: Any, d2: Any) -> int:
    """Points at which any of :data:`COLUMNS` differs between two stores, bit for bit."""
    import numpy as np

    bad = np.zeros(d1["status"].shape, dtype=bool)
    for v in COLUMNS:
        x, y = d1[v].values, d2[v].values
        if x.dtype.kind == "f":
            x, y = x.view(np.uint64), y.view(np.uint64)
        bad |= x != y
    return int(bad.sum())


def threads(points: int, dps: int, control: bool) -> dict[str, Any]:
    """The threaded sweeps against the serial one (see the module's docstring)."""
    from distributed import Client, LocalCluster

    import riemann_tre.core.precision as prec
    from riemann_tre.sweep import Grid, run_sweep

    side = max(2, round((points / 10) ** 0.5))
    grid = Grid.parse([f"a=2:2000:{side}:log", f"b=0.05:0.9:{side}",
                       "c=-1e-6,-1e-9,-1e-12,-1e-20,-1e-40,0,1e-40,1e-20,1e-9,1e-6"])
    n = len(grid)
    tmp = Path(tempfile.mkdtemp())
    out: dict[str, Any] = {"n": n, "dps": dps}

    def timed(name: str, **kw: Any) -> Any:
        t0 = time.perf_counter()
        rep = run_sweep("eps_S", grid, tmp / f"{name}.zarr", dps=dps, progress=False, **kw)
        out[f"{name}_wall"] = time.perf_counter() - t0
        out[f"{name}_cpu"] = rep.cpu_seconds
        return rep.dataset

    serial = timed("serial", engine="serial")
    st = serial["status"].values
    print(f"bench_lock --threads: eps_S sweep, {n} points at {dps} digits "
          f"({int((st == 0).sum())} ok, {int((st == 1).sum())} no solution, "
          f"{int((st >= 2).sum())} refused or failed); serial {out['serial_wall']:.1f} s")
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                      dashboard_address=None) as lc, Client(lc) as c:
        assert list(c.nthreads().values()) == [2]
        out["local"] = differing(timed("local", client=c), serial)
        print(f"  LocalCluster(processes=False, threads_per_worker=2): {out['local']} of {n} "
              f"points differ from serial ({out['local_wall']:.1f} s)")
        if control:
            real = (prec._acquire, prec._release)
            _set((_noop, _noop))  # the workers are threads of this process: they see it
            try:
                out["control"] = differing(timed("control", client=c), serial)
            finally:
                _set(real)
            print(f"  the same, lock replaced by no-ops (control): {out['control']} of {n} "
                  f"points differ ({out['control_wall']:.1f} s)")
    out["external"] = _external(lambda addr: differing(timed("external", scheduler=addr),
                                                       serial))
    print(f"  dask scheduler + dask worker --nthreads 2 (external): {out['external']} of {n} "
          f"points differ from serial ({out['external_wall']:.1f} s)")
    cpu = sum(v for k, v in out.items() if k.endswith("_cpu"))
    print(f"  CPU of the points, all runs: {cpu:.0f} s; bit for bit: "
          f"{'yes' if out['local'] == out['external'] == 0 else 'NO'}")
    return out


def _external(job: Any) -> Any:
    """Run ``job(address)`` against a ``dask scheduler`` and one ``dask worker --nthreads 2``
    on localhost (:func:`riemann_tre.sweep.workers.external_cluster`)."""
    from distributed import Client

    from riemann_tre.sweep.workers import external_cluster

    with external_cluster(2) as addr:
        with Client(addr, timeout=5) as c:
            assert list(c.nthreads().values()) == [2]
        return job(addr)


if __name__ == "__main__":
    main()

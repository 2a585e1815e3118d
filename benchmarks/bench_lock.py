"""The cost of the precision lock (issue 20) on the 50-digit eps_S sweep.

Run from a clone of the repository, with the project installed::

    python benchmarks/bench_lock.py                    # 2000 points, 50 digits, 9 rounds
    python benchmarks/bench_lock.py --points 500 --rounds 5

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
    ap.add_argument("--points", type=int, default=2000)
    ap.add_argument("--dps", type=int, default=50)
    ap.add_argument("--rounds", type=int, default=9)
    ns = ap.parse_args(argv)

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


if __name__ == "__main__":
    main()

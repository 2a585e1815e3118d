r"""Run a sweep: chunks of points as tasks on Dask (``dask.distributed``), or serially.

With no address a :class:`~distributed.LocalCluster` sized to the machine is started (one
single-threaded worker process per core: the kernels hold the GIL, and every numerical call
holds the process-wide precision lock, :data:`riemann_tre.lock.PRECISION_LOCK`);
``scheduler="tcp://HOST:PORT"`` or ``client=Client(...)`` runs on an existing cluster. Workers
with several threads give the same store, bit for bit, as a serial run (the lock makes the
calls correct), but their threads compute one at a time: the parallelism is the number of
worker processes. Every worker first evaluates one point of the sweep (a worker plugin,
:mod:`riemann_tre.sweep.workers`: the imports and the constants cached per precision are paid
once per worker, not in its first task). Each task evaluates one block of the grid (whole rows
of its trailing axes, at most ``chunk`` points: :class:`~riemann_tre.sweep.store.Layout`) and
returns it as the store's numpy arrays; the client writes the block, which is one Zarr chunk of
the gridded store, and marks it done, so that a sweep that is interrupted, or loses a worker
(Dask re-runs the lost tasks), resumes where it stopped.

Examples
--------
>>> import tempfile, os
>>> from riemann_tre.sweep import Grid, run_sweep
>>> store = os.path.join(tempfile.mkdtemp(), "eps.zarr")
>>> rep = run_sweep("eps_S", Grid.parse(["a=10,100", "b=0.5", "c=-1e-12"]), store,
...                 dps=20, engine="serial", progress=False)
>>> rep.computed, rep.skipped
(1, 0)
>>> pt = rep.dataset.sel(a=10.0, b=0.5, c=-1e-12)
>>> print(pt["text"].item(), f"{pt['error'].item():.2g}", pt["label"].item())
0.0010616085101017669593 1.5e-24 above |beta|
>>> print(pt["a_exact"].item(), pt["c_exact"].item())  # where it was computed
10 -1e-12
>>> print(rep.dataset["message"].sel(a=100.0, b=0.5, c=-1e-12).item()[:40])
no symmetric twist: Delta phi is at most
"""

from __future__ import annotations

import functools
import math
import os
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from riemann_tre.core.errors import ParameterError
from riemann_tre.core.precision import resolve_dps
from riemann_tre.sweep import store as st
from riemann_tre.sweep.exact import number
from riemann_tre.sweep.grid import Grid
from riemann_tre.sweep.quantities import QUANTITIES, ChunkResult, check_axes, params_of

#: Points per task when the caller does not say: :func:`default_chunk`, about 32 tasks per
#: sweep between these bounds. It depends on the grid only, never on the number of workers
#: (the chunk size is part of the store's identity, so that a store resumes on any cluster):
#: 32 tasks keep up to 8 workers busy to the last few per cent, and a task of at least 64
#: points (about 0.1 s of CPU for eps_S at 50 digits) keeps Dask's per-task cost (a few
#: milliseconds) and the store's per-chunk write (10-35 ms) small; a large sweep has tasks of
#: 4096 points (several seconds) and so thousands of tasks, for any number of workers.
MIN_CHUNK, MAX_CHUNK = 64, 4096
#: Tasks per sweep that :func:`default_chunk` aims at.
TASKS_PER_SWEEP = 32
#: A sweep with more points than this to compute prints an estimate of its time first, from
#: a calibration of a few points (:func:`calibrate`).
ESTIMATE_POINTS = 100_000

@dataclass
class SweepReport:
    """What a run did: how many chunks it computed and skipped, where it ran, the store, and
    ``cpu_seconds``, the CPU time of the point evaluations of the chunks computed in this run,
    summed over the workers (each task's thread time: what the points cost, without the
    engine; the benchmark compares it with the workers' and the client's CPU).

    ``dataset`` is the store as an :class:`xarray.Dataset` (:func:`~.store.open_sweep`), read
    when first asked for: a caller that only needs the store pays nothing for it."""

    computed: int
    skipped: int
    dashboard: str | None
    store: str
    cpu_seconds: float = 0.0
    #: the estimate printed before a long sweep (:func:`estimate`), or None
    estimate: dict[str, Any] | None = None

    @functools.cached_property
    def dataset(self) -> Any:
        return st.open_sweep(self.store)


def compute_chunk(quantity: str, cols: dict[str, Any], dps: int) -> ChunkResult:
    """Evaluate one chunk of points."""
    return QUANTITIES[quantity].evaluate(cols, dps)


def chunk_task(quantity: str, cols: dict[str, Any], dps: int) -> tuple[dict[str, Any], float]:
    """Evaluate one chunk and pack it as the store's arrays (the task a worker runs); returns
    the arrays and the CPU seconds (thread time) the evaluation took."""
    q = QUANTITIES[quantity]
    t0 = time.thread_time()
    packed = st.pack(q.evaluate(cols, dps), dps, q.fields)
    return packed, time.thread_time() - t0


def warm_up(quantity: str, cols: dict[str, Any], dps: int) -> None:
    """Evaluate ``cols`` once and forget the result (run on every worker before its first
    task; best effort: a failure here is left for the tasks to report)."""
    try:
        compute_chunk(quantity, cols, dps)
    except Exception:  # warming only: the real tasks raise what this would
        pass


def validate(quantity: str, grid: Grid, dps: int) -> None:
    """Refuse a bad sweep before any work: unknown quantity, wrong axes, a point outside the
    parameter domain (``a > 0``, ``0 < b < 1``, ``-b < c < a``), checked at the exact points."""
    if quantity not in QUANTITIES:
        raise ParameterError(f"unknown quantity {quantity!r}; allowed: {', '.join(QUANTITIES)}")
    q = QUANTITIES[quantity]
    check_axes(q, grid.names)
    body = [n for n in ("a", "b", "c", "c_norm") if n in grid.names]
    # The domain is a product of intervals in a and b and an interval in c for each (a, b):
    # checking the corners of the grid's box is checking every point.
    ranges = {n: (str(grid.axis(n).exact[0]), str(grid.axis(n).exact[-1])) for n in body}
    for a in ranges.get("a", ("1", "1")):
        for b in ranges.get("b", ("0.5", "0.5")):
            pt: dict[str, Any] = {"a": number(a), "b": number(b)}
            for c_name in ("c", "c_norm"):
                if c_name not in ranges:
                    continue
                for c in ranges[c_name]:
                    try:
                        params_of({**pt, c_name: number(c)}, dps)
                    except ParameterError as exc:
                        raise ParameterError(f"grid point (a={a}, b={b}, {c_name}={c}) is "
                                             f"outside the domain: {exc}") from None
            if not any(n in ranges for n in ("c", "c_norm")):
                params_of({**pt, "c": 0}, dps)


def default_chunk(n_points: int) -> int:
    """Points per task: about :data:`TASKS_PER_SWEEP` tasks, between :data:`MIN_CHUNK` and
    :data:`MAX_CHUNK` points; a function of the grid's size alone (not of the workers)."""
    return max(MIN_CHUNK, min(MAX_CHUNK, math.ceil(n_points / TASKS_PER_SWEEP)))


def _chunks(grid: Grid, layout: st.Layout, todo: list[int]
            ) -> Iterator[tuple[int, dict[str, Any]]]:
    for i in todo:  # a block is a contiguous run of points in C order
        yield i, grid.columns(*layout.span(i))


def calibrate(quantity: str, grid: Grid, dps: int, budget: float = 0.05,
              most: int = 1024) -> tuple[float, int]:
    """CPU seconds per point of ``quantity`` on ``grid``, and the points it was measured on:
    one point untimed (imports, the constants of the precision), then samples spread evenly
    over the grid (the cost varies over it), doubled from 4 points until they take
    ``budget`` seconds of CPU or reach ``most`` points."""
    import numpy as np

    n = len(grid)
    compute_chunk(quantity, grid.columns(0, 1), dps)
    k = 4
    while True:
        idx = np.unique(np.linspace(0, n - 1, min(k, n)).round().astype(np.int64))
        cols = grid.take(idx)
        t0 = time.thread_time()
        compute_chunk(quantity, cols, dps)
        spent = time.thread_time() - t0
        if spent >= budget or len(idx) >= min(most, n):
            return spent / len(idx), len(idx)
        k *= 2


def format_duration(s: float) -> str:
    """A duration for people: ``"4.2 s"``, ``"75 s"``, ``"12 min"``, ``"3.5 h"``, ``"2.1 d"``
    (the engine's estimates and ``benchmarks/bench_sweep.py``'s tables).

    >>> [format_duration(s) for s in (4.24, 75, 720, 12600, 181440)]
    ['4.2 s', '75 s', '12 min', '3.5 h', '2.1 d']
    """
    if s < 10:
        return f"{s:.1f} s"
    if s < 120:
        return f"{s:.0f} s"
    if s < 7200:
        return f"{s / 60:.0f} min"
    if s < 2 * 86400:
        return f"{s / 3600:.1f} h"
    return f"{s / 86400:.1f} d"


def estimate(per_point: float, sample: int, points: int, processes: int) -> dict[str, Any]:
    """The estimate of a sweep's time: CPU seconds and wall seconds on ``processes`` worker
    processes (threads of one process compute one at a time: the precision lock), with the
    line the engine prints."""
    cpu = per_point * points
    wall = cpu / max(1, processes)
    plural = "es" if processes != 1 else ""
    line = (f"riemann-tre sweep: {points} points to compute at about {1e3 * per_point:.3g} ms "
            f"of CPU each (calibrated on {sample} points): {format_duration(cpu)} of CPU, about "
            f"{format_duration(wall)} on {processes} worker process{plural}")
    return {"per_point_seconds": per_point, "sample": sample, "points": points,
            "processes": processes, "cpu_seconds": cpu, "wall_seconds": wall, "line": line}


def run_sweep(quantity: str, grid: Grid, store: str | Path, *, dps: int | None = None,
              engine: str = "dask", client: Any = None, scheduler: str | None = None,
              workers: int | None = None, chunk: int | None = None, progress: bool = True,
              max_chunks: int | None = None) -> SweepReport:
    """Compute ``quantity`` on every point of ``grid`` at ``dps`` digits into the Zarr ``store``.

    Parameters
    ----------
    quantity : str
        A key of ``riemann_tre.sweep.quantities.QUANTITIES``.
    grid : Grid
    store : path
        A Zarr folder. If it holds this very sweep (same store format, quantity, grid, dps and
        chunk size), only the chunks not yet done are computed; otherwise a store that exists
        is refused, naming the fields that differ.
    engine : {"dask", "serial"}
    client, scheduler, workers
        A ``distributed.Client`` to use; or the address of a running scheduler; or the number
        of local worker processes (default: the number of cores).
    chunk : int, optional
        Points per task at most (default: the store's own when it exists, else
        :func:`default_chunk`, which depends on the grid alone: a store resumes on any
        number of workers). A task is a block of whole rows of the grid's trailing axes
        (:class:`~riemann_tre.sweep.store.Layout`), so it may hold fewer.
    progress : bool
        A progress bar (``tqdm.auto``: the terminal or Jupyter).
    max_chunks : int, optional
        Stop after this many tasks (an interruption on purpose; rerun to finish).

    A sweep with more than :data:`ESTIMATE_POINTS` points to compute first prints an estimate
    of its time to standard error (:func:`calibrate`, :func:`estimate`; also in the report).
    Every point is computed at its exact coordinates (:mod:`riemann_tre.sweep.grid`).
    """
    dps = resolve_dps(dps)
    grid = grid.at_dps(dps)  # a log axis's points are the decimals at the working precision
    validate(quantity, grid, dps)
    if engine not in ("dask", "serial"):
        raise ParameterError(f"engine must be 'dask' or 'serial', got {engine!r}")
    n_workers = workers if workers is not None else (os.cpu_count() or 1)
    if n_workers < 1:
        raise ParameterError(f"workers must be >= 1, got {n_workers}")
    path = Path(store)
    if chunk is None:  # resuming keeps the store's chunk; a new store gets the grid's default
        chunk = _stored_chunk(path) or default_chunk(len(grid))
    if chunk < 1:
        raise ParameterError(f"chunk must be >= 1, got {chunk}")
    if path.exists():
        diff = st.differences(path, quantity, grid, dps, chunk)
        if diff:
            raise ParameterError(f"{path} holds another sweep: {'; '.join(diff)} differ(s); "
                                 "choose a new store or remove it")
    else:
        st.create(path, quantity, grid, dps, chunk)
    layout = st.Layout.of(grid.shape, chunk)
    done = st.done_chunks(path)
    todo = [i for i, d in enumerate(done) if not d]
    skipped = len(done) - len(todo)
    if max_chunks is not None:
        todo = todo[:max_chunks]
    n_todo = sum(layout.points(i) for i in todo)
    calib = calibrate(quantity, grid, dps) if n_todo > ESTIMATE_POINTS else None
    report = SweepReport(len(todo), skipped, None, str(path))

    def announce(processes: int) -> None:
        if calib is not None:
            report.estimate = estimate(calib[0], calib[1], n_todo, processes)
            print(report.estimate["line"], file=sys.stderr, flush=True)

    bar = _bar(len(todo), progress, quantity)
    writer = st.Writer(path, layout, QUANTITIES[quantity].fields)
    cpu: list[float] = []
    try:
        if engine == "serial" or not todo:
            announce(1)
            for i, cols in _chunks(grid, layout, todo):
                packed, seconds = chunk_task(quantity, cols, dps)
                writer.write(i, packed)
                cpu.append(seconds)
                bar.update(1)
        else:
            report.dashboard = _run_dask(quantity, grid, layout, dps, todo, bar, writer, client,
                                         scheduler, n_workers, path.name, cpu, announce)
    finally:
        bar.close()
    report.cpu_seconds = sum(cpu)
    return report


def _stored_chunk(path: Path) -> int | None:
    """The chunk size of the store at ``path``, if it is a store that says."""
    if not path.exists():
        return None
    try:
        chunk = st.read_attrs(path).get("chunk")
    except ParameterError:
        return None
    return int(chunk) if isinstance(chunk, int) and chunk >= 1 else None


def _bar(total: int, enabled: bool, desc: str) -> Any:
    from tqdm.auto import tqdm

    return tqdm(total=total, disable=not enabled, desc=desc, unit="chunk")


def _run_dask(quantity: str, grid: Grid, layout: st.Layout, dps: int, todo: list[int], bar: Any,
              writer: st.Writer, client: Any, scheduler: str | None, n_workers: int,
              name: str, cpu: list[float], announce: Any) -> str | None:
    from distributed import as_completed

    from riemann_tre.sweep.workers import connect, dashboard_of, warm, worker_processes

    if client is None:  # the bar says what the first seconds are spent on
        bar.set_description_str("starting cluster" if scheduler is None else
                                "connecting to the scheduler")
    with connect(client, scheduler, n_workers) as c:
        # one point of this sweep on every worker first: imports and per-precision constants
        warm(c, f"riemann-tre-warm-{quantity}-{dps}", warm_up, quantity, grid.columns(0, 1),
             dps)
        bar.set_description_str(quantity)
        announce(worker_processes(c))
        futures = {}
        for i, cols in _chunks(grid, layout, todo):
            fut = c.submit(chunk_task, quantity, cols, dps, pure=False,
                           key=f"sweep-{quantity}-{name}-{i}-{os.getpid()}")
            futures[fut] = i
        for fut in as_completed(futures):
            packed, seconds = fut.result()
            writer.write(futures[fut], packed)
            cpu.append(seconds)
            bar.update(1)
        return dashboard_of(c)

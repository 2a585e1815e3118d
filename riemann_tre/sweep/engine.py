r"""Run a sweep: chunks of points as tasks on Dask (``dask.distributed``), or serially.

With no address a :class:`~distributed.LocalCluster` sized to the machine is started (one
single-threaded worker process per core: the kernels hold the GIL, and mpmath's context is not
thread-safe); ``scheduler="tcp://HOST:PORT"`` or ``client=Client(...)`` runs on an existing
cluster. Every worker first evaluates one point of the sweep (a worker plugin,
:mod:`riemann_tre.sweep.workers`: the imports and the constants cached per precision are paid
once per worker, not in its first task). Each task evaluates one chunk and returns it as the
store's numpy arrays; the client writes the chunk's region of the Zarr store and marks it
done, so that a sweep that is interrupted, or loses a worker (Dask re-runs the lost tasks),
resumes where it stopped.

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
>>> print(pt["text"].item(), pt["label"].item())
0.0010616085101017669593 above |beta|
>>> print(rep.dataset["message"].sel(a=100.0, b=0.5, c=-1e-12).item()[:40])
no symmetric twist: Delta phi is at most
"""

from __future__ import annotations

import functools
import math
import os
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from riemann_tre.core.errors import ParameterError
from riemann_tre.core.precision import resolve_dps
from riemann_tre.sweep import store as st
from riemann_tre.sweep.grid import Grid
from riemann_tre.sweep.quantities import QUANTITIES, ChunkResult, check_axes, params_of

#: Points per task when the caller does not say: enough that Dask's per-task cost (a few
#: milliseconds) and the store's per-chunk write (10-35 ms, loaded machine: one zarr chunk per
#: variable) stay small against a task (64 points of eps_S at 50 digits take about 0.1 s of
#: CPU, 625 points about 1 s), few enough (eight tasks per worker) that the last task leaves
#: the other workers idle a few per cent at most.
MIN_CHUNK, MAX_CHUNK = 64, 4096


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
    parameter domain (``a > 0``, ``0 < b < 1``, ``-b < c < a``)."""
    if quantity not in QUANTITIES:
        raise ParameterError(f"unknown quantity {quantity!r}; allowed: {', '.join(QUANTITIES)}")
    q = QUANTITIES[quantity]
    check_axes(q, grid.names)
    body = [n for n in ("a", "b", "c", "c_norm") if n in grid.names]
    # The domain is a product of intervals in a and b and an interval in c for each (a, b):
    # checking the corners of the grid's box is checking every point.
    ranges = {n: (grid.axis(n).values[0], grid.axis(n).values[-1]) for n in body}
    for a in ranges.get("a", (1.0, 1.0)):
        for b in ranges.get("b", (0.5, 0.5)):
            for c_name in ("c", "c_norm"):
                if c_name not in ranges:
                    continue
                for c in ranges[c_name]:
                    try:
                        params_of({"a": a, "b": b, c_name: c}, dps)
                    except ParameterError as exc:
                        raise ParameterError(f"grid point (a={a}, b={b}, {c_name}={c}) is "
                                             f"outside the domain: {exc}") from None
            if not any(n in ranges for n in ("c", "c_norm")):
                params_of({"a": a, "b": b, "c": 0.0}, dps)


def default_chunk(n_points: int, workers: int) -> int:
    return max(MIN_CHUNK, min(MAX_CHUNK, math.ceil(n_points / (8 * max(1, workers)))))


def _chunks(grid: Grid, chunk: int, todo: list[int]) -> Iterator[tuple[int, dict[str, Any]]]:
    n = len(grid)
    for i in todo:
        yield i, grid.columns(i * chunk, min(n, (i + 1) * chunk))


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
        A Zarr folder. If it holds this very sweep (same quantity, grid, dps and chunk size),
        only the chunks not yet done are computed; otherwise a store that exists is refused.
    engine : {"dask", "serial"}
    client, scheduler, workers
        A ``distributed.Client`` to use; or the address of a running scheduler; or the number
        of local worker processes (default: the number of cores).
    chunk : int, optional
        Points per task (default :func:`default_chunk`).
    progress : bool
        A progress bar (``tqdm.auto``: the terminal or Jupyter).
    max_chunks : int, optional
        Stop after this many chunks (an interruption on purpose; rerun to finish).
    """
    dps = resolve_dps(dps)
    validate(quantity, grid, dps)
    if engine not in ("dask", "serial"):
        raise ParameterError(f"engine must be 'dask' or 'serial', got {engine!r}")
    n_workers = workers if workers is not None else (os.cpu_count() or 1)
    if n_workers < 1:
        raise ParameterError(f"workers must be >= 1, got {n_workers}")
    if chunk is None:
        chunk = default_chunk(len(grid), n_workers)
    if chunk < 1:
        raise ParameterError(f"chunk must be >= 1, got {chunk}")
    path = Path(store)
    if path.exists():
        if not st.matches(path, quantity, grid, dps, chunk):
            raise ParameterError(f"{path} holds another sweep; choose a new store or remove it")
    else:
        st.create(path, quantity, grid, dps, chunk)
    done = st.done_chunks(path)
    todo = [i for i, d in enumerate(done) if not d]
    skipped = len(done) - len(todo)
    if max_chunks is not None:
        todo = todo[:max_chunks]
    bar = _bar(len(todo), progress, quantity)
    writer = st.Writer(path, chunk, dps, QUANTITIES[quantity].fields)
    dashboard: str | None = None
    cpu: list[float] = []
    try:
        if engine == "serial" or not todo:
            for i, cols in _chunks(grid, chunk, todo):
                packed, seconds = chunk_task(quantity, cols, dps)
                writer.write(i, packed)
                cpu.append(seconds)
                bar.update(1)
        else:
            dashboard = _run_dask(quantity, grid, chunk, dps, todo, bar, writer, client,
                                  scheduler, n_workers, path.name, cpu)
    finally:
        bar.close()
    return SweepReport(len(todo), skipped, dashboard, str(path), sum(cpu))


def _bar(total: int, enabled: bool, desc: str) -> Any:
    from tqdm.auto import tqdm

    return tqdm(total=total, disable=not enabled, desc=desc, unit="chunk")


def _run_dask(quantity: str, grid: Grid, chunk: int, dps: int, todo: list[int], bar: Any,
              writer: st.Writer, client: Any, scheduler: str | None, n_workers: int,
              name: str, cpu: list[float]) -> str | None:
    from distributed import as_completed

    from riemann_tre.sweep.workers import connect, warm

    with connect(client, scheduler, n_workers) as c:
        # one point of this sweep on every worker first: imports and per-precision constants
        warm(c, f"riemann-tre-warm-{quantity}-{dps}", warm_up, quantity, grid.columns(0, 1),
             dps)
        futures = {}
        for i, cols in _chunks(grid, chunk, todo):
            fut = c.submit(chunk_task, quantity, cols, dps, pure=False,
                           key=f"sweep-{quantity}-{name}-{i}-{os.getpid()}")
            futures[fut] = i
        for fut in as_completed(futures):
            packed, seconds = fut.result()
            writer.write(futures[fut], packed)
            cpu.append(seconds)
            bar.update(1)
        return getattr(c, "dashboard_link", None)

r"""The Dask side of sweeps and campaigns: the local cluster, its settings, the worker warm-up.

Imported only when a sweep or a campaign runs on Dask (it imports ``distributed``).

Where the engine's time went (measured in ``docs/performance.md``, section *Sweeps and proof
campaigns on Dask*): a worker process spent 11-16 % of its CPU outside the tasks, mostly in
Dask's statistical profiler (it samples every thread's stack every 10 ms, holding the GIL); the
nannies' memory monitors ran in the client's process every 100 ms; the first task on a fresh
worker paid the imports and the precision-dependent constants; the client re-opened the Zarr
group and converted lists of strings for every chunk. The clusters the engine starts
itself therefore run with :data:`LOCAL_CLUSTER_CONFIG`; every worker, also of a cluster given
by address or ``Client``, is warmed once by :class:`WarmUp` (a worker plugin, so that a worker
that the nanny restarts is warmed too); chunks come back as numpy arrays
(:func:`riemann_tre.sweep.store.pack`) and are written through one open
:class:`riemann_tre.sweep.store.Writer`.
"""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import time
import types
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import dask.config
from distributed import Client, LocalCluster
from distributed.diagnostics.plugin import WorkerPlugin

from riemann_tre.core.errors import ParameterError

#: Dask settings of the clusters the engine starts itself: no statistical profiler (the
#: kernels hold the GIL; sampling their stacks every 10 ms cost several per cent of a worker),
#: the event-loop and system monitors at a tenth of their default rate, and the nannies'
#: memory monitor (it runs in the client's process, one per worker) every second instead of
#: every 100 ms: an idle 2-worker cluster then costs the client 1.4 % of a core instead of
#: 2.3 %. A cluster given by address keeps its own settings (set these in its
#: ``distributed.yaml`` for the same effect).
LOCAL_CLUSTER_CONFIG: dict[str, Any] = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "200ms",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
}


def local_cluster(n_workers: int) -> LocalCluster:
    """A :class:`~distributed.LocalCluster` of ``n_workers`` single-threaded worker processes
    (the kernels hold the GIL, and mpmath's context is not thread-safe), with
    :data:`LOCAL_CLUSTER_CONFIG`; refused first, with what to add, where its worker processes
    would re-run the calling script (:func:`check_main_guard`)."""
    check_main_guard()
    with dask.config.set(LOCAL_CLUSTER_CONFIG):  # the nannies keep the config they start with
        return LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                            dashboard_address=":0")


def check_main_guard() -> None:
    """Refuse to start local worker processes from a script's import-time code.

    Dask starts the local cluster's workers with multiprocessing's ``spawn``: each worker
    process first re-runs the script that started it (as ``__mp_main__``), so that a script
    calling :func:`~riemann_tre.sweep.engine.run_sweep` (or an atlas or a proof campaign) at
    its top level would start a cluster again in every worker, and Dask reports only "Nanny
    failed to start". This finds the line of the main script that is running, and raises
    :class:`~riemann_tre.core.errors.ParameterError` saying what to add when that line is not
    under ``if __name__ == "__main__":`` (also inside a worker re-running such a script).
    Nothing is refused where nothing is re-run: Jupyter, ``python -c``, the interactive
    interpreter, ``python -m package`` (its ``__main__``), the ``fork`` start method, or a
    call whose script line cannot be read."""
    import multiprocessing
    import sys

    if dask.config.get("distributed.worker.multiprocessing-method", "spawn") == "fork":
        return
    main = sys.modules.get("__main__")
    path = getattr(main, "__file__", None)
    spec = getattr(main, "__spec__", None)
    if main is None or path is None or str(getattr(spec, "name", "")).endswith("__main__"):
        return
    if getattr(multiprocessing.current_process(), "_inheriting", False):
        raise ParameterError(_trap(path, None))  # a worker re-running the script
    frame: types.FrameType | None = sys._getframe(1)
    while frame is not None and not (frame.f_globals is vars(main)
                                     and frame.f_code.co_name == "<module>"):
        frame = frame.f_back
    if frame is not None and not _guarded(path, frame.f_lineno):
        raise ParameterError(_trap(path, frame.f_lineno))


def _trap(path: str, line: int | None) -> str:
    where = f"{path}, line {line}," if line is not None else path
    return ("a local Dask cluster starts worker processes that re-run the script that starts "
            f"it, and {where} runs when the script is imported: put the script's work under "
            "'if __name__ == \"__main__\":' (or pass engine=\"serial\", client= or "
            "scheduler=)")


def _guarded(path: str, line: int) -> bool:
    """Whether ``line`` of the script ``path`` lies in the body of an ``if __name__ ==
    "__main__":`` (at any depth); True when the source cannot be read (no refusal on a
    guess)."""
    import ast

    try:
        with open(path, encoding="utf-8") as f:
            tree = ast.parse(f.read())
    except (OSError, SyntaxError, ValueError):
        return True

    def is_main_test(t: ast.expr) -> bool:
        if not (isinstance(t, ast.Compare) and len(t.ops) == 1
                and isinstance(t.ops[0], ast.Eq)):
            return False
        sides = [t.left, t.comparators[0]]
        return (any(isinstance(x, ast.Name) and x.id == "__name__" for x in sides)
                and any(isinstance(x, ast.Constant) and x.value == "__main__" for x in sides))

    for node in ast.walk(tree):
        if isinstance(node, ast.If) and node.body and is_main_test(node.test):
            last = node.body[-1]
            if node.body[0].lineno <= line <= (last.end_lineno or last.lineno):
                return True
    return False


@contextlib.contextmanager
def connect(client: Any = None, scheduler: str | None = None,
            workers: int | None = None) -> Iterator[Client]:
    """The client to run on: ``client`` itself; or one connected to ``scheduler``; or one of
    a new :func:`local_cluster` of ``workers`` processes (default: the number of cores).
    What this opens it closes."""
    if client is not None:
        yield client
        return
    if scheduler is not None:
        with Client(scheduler) as c:
            yield c
        return
    with local_cluster(workers or os.cpu_count() or 1) as lc, Client(lc) as c:
        yield c


def dashboard_of(client: Any) -> str | None:
    """The link to the scheduler's dashboard, or ``None`` when it has none.

    ``Client.dashboard_link`` builds a link whenever the scheduler runs its HTTP server (the
    health and metrics routes), also for ``dask scheduler --no-dashboard`` or a scheduler
    without bokeh, where the link's page does not exist. The scheduler is therefore asked
    whether it started the dashboard (it imports ``distributed.dashboard.scheduler`` for that
    and only for that); any doubt gives no link."""

    def started(dask_scheduler: Any = None) -> bool:  # runs on the scheduler (by value)
        import sys

        return "distributed.dashboard.scheduler" in sys.modules

    try:
        services = client.scheduler_info(n_workers=0).get("services", {})
        if "dashboard" not in services or not client.run_on_scheduler(started):
            return None
        link = client.dashboard_link
    except Exception:  # an old distributed, a closing client, a scheduler that refuses
        return None
    return str(link) if link else None


def worker_processes(client: Any) -> int:
    """How many worker processes the cluster has: the sweep's parallelism (the threads of one
    process compute one at a time, holding :data:`riemann_tre.lock.PRECISION_LOCK`)."""
    try:
        workers = client.scheduler_info(n_workers=-1).get("workers", {})
    except Exception:
        return 1
    return max(1, len(workers))


class WarmUp(WorkerPlugin):
    """Run ``fn(*args)`` once on every worker, now and on each worker that joins later.

    The engine warms its workers with one evaluation of the sweep's quantity (the imports,
    the constants cached per precision) and a campaign with the construction of its
    inequality, so that the first task on a worker costs what the others cost."""

    def __init__(self, fn: Any, *args: Any) -> None:
        self.fn, self.args = fn, args

    def setup(self, worker: Any) -> None:
        self.fn(*self.args)


def warm(client: Client, name: str, fn: Any, *args: Any) -> None:
    """Register :class:`WarmUp` ``(fn, *args)`` under ``name`` (waits until every current
    worker has run it)."""
    client.register_plugin(WarmUp(fn, *args), name=name)


@contextlib.contextmanager
def external_cluster(nthreads: int = 2, *, logs: str | os.PathLike[str] | None = None,
                     timeout: float = 90) -> Iterator[str]:
    """A ``dask scheduler`` and one ``dask worker --nthreads N`` started as subprocesses on a
    free localhost port (no dashboard, the statistical profiler off as in the engine's own
    clusters); yields the scheduler's address once the worker has joined, and stops both by
    their pids afterwards. What ``--scheduler ADDR`` meets on a real deployment, for the
    thread-safety tests and benchmarks (issue 20). ``logs``: a folder for their stderr."""
    dask_cli = Path(sys.executable).with_name("dask")
    if not dask_cli.exists():
        raise ParameterError(f"the dask command is not installed beside {sys.executable}")
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = int(sock.getsockname()[1])
    addr = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, "DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED": "False"}
    files = ([open(Path(logs) / "scheduler.log", "w"), open(Path(logs) / "worker.log", "w")]
             if logs is not None else [])
    err: list[Any] = files or [subprocess.DEVNULL, subprocess.DEVNULL]
    procs: list[subprocess.Popen[bytes]] = []
    try:
        procs.append(subprocess.Popen(
            [str(dask_cli), "scheduler", "--host", "127.0.0.1", "--port", str(port),
             "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=err[0], env=env))
        procs.append(subprocess.Popen(
            [str(dask_cli), "worker", addr, "--nthreads", str(nthreads), "--nworkers", "1",
             "--no-nanny", "--host", "127.0.0.1", "--no-dashboard", "--death-timeout", "60"],
            stdout=subprocess.DEVNULL, stderr=err[1], env=env))
        deadline = time.monotonic() + timeout
        while True:
            try:
                with Client(addr, timeout=5) as c:
                    c.wait_for_workers(1, timeout=max(1.0, deadline - time.monotonic()))
                break
            except OSError:
                if time.monotonic() > deadline or any(p.poll() is not None for p in procs):
                    raise
                time.sleep(0.5)
        yield addr
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in reversed(procs):
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=15)
        for f in files:
            f.close()

r"""Proof campaigns: the branch and bound of :mod:`riemann_tre.certify` distributed on Dask.

The client keeps the queue of undecided boxes; each task takes a few boxes to a worker (the
inequality is rebuilt there from its claim id and region, which are small and exact, once per
worker process) and runs the branch and bound on them *locally*, up to a budget (of boxes and
of CPU time): it returns the leaves it decided -- ``proved`` with its certified upper bound,
``fails`` with a certified counterexample point, ``undecided`` for a point that cannot be
split -- and the boxes still open, which the client hands out again. A box costs a few
milliseconds and a Dask task several (most of it on the client), so that a task deciding one
round of boxes spent most of its time in Dask (149 leaves per second on two workers against
524 serially); a task of :data:`DEFAULT_SECONDS` makes the cost per task a few per cent.

Every box is decided by the very rule of the serial :func:`~riemann_tre.certify.bnb.prove`
(its upper bound, its midpoint, the same bisection), which depends on the box only: a proved
campaign has exactly the leaves of the serial search, in another order. The leaves make the
same kind of :class:`~riemann_tre.certify.bnb.Proof`, so the certificate is written and
judged by the very same independent checker (:mod:`riemann_tre.judge`, ``riemann-tre verify``).
Arb balls travel as their exact end points.

Examples
--------
>>> from riemann_tre.sweep.campaign import prove_campaign
>>> proof = prove_campaign("h_bound", {"a": "10:20"}, engine="serial")
>>> proof.status, proof.n_leaves, proof.certificate().verify()
('proved', 6, 0)
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from typing import Any

import flint

from riemann_tre.core.errors import ParameterError

#: Open boxes handed to a task at most (fewer when the queue is short, so that every worker
#: gets some). Many boxes per task: most tasks end because their boxes are all decided, and
#: each task costs the client a few milliseconds (``docs/performance.md``).
DEFAULT_BATCH = 256
#: Boxes a task decides at most before it returns the ones still open.
DEFAULT_BUDGET = 4096
#: CPU seconds a task may take before it returns the boxes still open: 1 s makes Dask's cost
#: per task (measured at 28 ms of client time per submission on the loaded machine, less idle;
#: the client shares the cores with the workers) a few per cent.
DEFAULT_SECONDS = 1.0

Box = dict[str, tuple[Any, Any]]


Ends = tuple[tuple[int, int], tuple[int, int]]


def _ends(x: flint.arb) -> Ends:
    """The exact end points of a ball as (mantissa, exponent) pairs (Arb's decimal strings
    are valid enclosures but may lose the sign: ``[+/- 5.34]`` for a ball inside (-5.34, 0))."""
    (m0, e0), (m1, e1) = x.lower().man_exp(), x.upper().man_exp()
    return (int(m0), int(e0)), (int(m1), int(e1))  # plain ints travel to and from workers


def _ball(ends: Ends) -> flint.arb:
    """A ball that contains the interval between the two exact end points."""
    from riemann_tre.core.precision import working_prec

    (m0, e0), (m1, e1) = ends
    with working_prec(max(abs(m0).bit_length(), abs(m1).bit_length()) + 8):
        lo = flint.arb(m0) * flint.arb(2) ** e0
        hi = flint.arb(m1) * flint.arb(2) ** e1
        return lo.union(hi)


#: A leaf as it travels back: (status, chart, box or point, exact end points of its ball).
LeafOut = tuple[str, str, Any, Ends]

_INEQ: dict[tuple[str, str], Any] = {}


def _inequality(claim_id: str, region: dict[str, Any]) -> Any:
    """The inequality of ``claim_id`` on ``region``, built once per process."""
    import json

    from riemann_tre.certify.registry import build

    key = (claim_id, json.dumps(region, sort_keys=True, default=str))
    got = _INEQ.get(key)
    if got is None:
        if len(_INEQ) > 64:
            _INEQ.clear()
        got = _INEQ[key] = build(claim_id, region)
    return got


def explore(claim_id: str, region: dict[str, Any], items: list[tuple[str, Box]],
            budget: int = DEFAULT_BUDGET, cap: int | None = None,
            seconds: float | None = None) -> tuple[list[LeafOut], list[tuple[str, Box]], int]:
    """Branch and bound on ``items`` (``(chart, box)`` pairs) until ``budget`` boxes are
    decided or have taken ``seconds`` of CPU time, a counterexample or an unsplittable point
    is found, or the leaves and open boxes reach ``cap`` (the task a worker runs; it decides
    one box at least). Where it stops changes which boxes come back open, never a box's verdict.

    Returns ``(leaves, still_open, evaluations)``. Each box is decided as
    :func:`riemann_tre.certify.bnb.prove` decides it: ``proved`` if the certified upper bound
    of ``q`` is negative, ``fails`` if ``q`` is positive at the midpoint, else bisected by
    :func:`~riemann_tre.certify.bnb.split_box`; ``evaluations`` counts as it counts.
    """
    from riemann_tre.certify.bnb import midpoint, split_box
    from riemann_tre.core.precision import working_dps

    ineq = _inequality(claim_id, region)
    queue = deque(items)
    leaves: list[LeafOut] = []
    evals = decided = 0
    stop = None if seconds is None else time.thread_time() + seconds  # CPU: not the load
    with working_dps(ineq.dps):
        while queue and (decided == 0 or (decided < budget and (
                cap is None or len(leaves) + len(queue) < cap) and (
                stop is None or time.thread_time() < stop))):
            name, box = queue.popleft()
            decided += 1
            ub = ineq.upper(name, box)
            evals += 1
            if ub < 0:
                leaves.append(("proved", name, box, _ends(ub)))
                continue
            pt = midpoint(box)
            val = ineq.at_point(name, pt)
            evals += 1
            if val > 0:
                leaves.append(("fails", name, pt, _ends(val)))
                break
            if all(lo == hi for lo, hi in box.values()):
                leaves.append(("undecided", name, box, _ends(ub)))
                break
            n_split = sum(1 for lo, hi in box.values() if hi > lo)
            evals += 2 * n_split if n_split > 1 else 0
            queue.extend((name, b) for b in split_box(ineq, name, box,
                                                       ineq.chart(name).domain))
    return leaves, list(queue), evals


def explore_blob(claim_id: str, region: dict[str, Any], blob: bytes, budget: int,
                 cap: int | None, seconds: float | None) -> bytes:
    """:func:`explore` on pickled boxes, its result pickled (the task a worker runs).

    Dask walks every argument of a task looking for futures; the boxes of a batch (dicts of
    tuples of fractions) took it tens of milliseconds per task on the client, which shares the
    machine's cores with the workers. A blob is opaque to it."""
    import pickle

    return pickle.dumps(explore(claim_id, region, pickle.loads(blob), budget, cap, seconds),
                        protocol=pickle.HIGHEST_PROTOCOL)


def prove_campaign(claim_id: str, region: dict[str, Any] | None = None, *,
                   engine: str = "dask", client: Any = None, scheduler: str | None = None,
                   workers: int | None = None, batch: int = DEFAULT_BATCH,
                   budget: int = DEFAULT_BUDGET, seconds: float | None = DEFAULT_SECONDS,
                   max_leaves: int = 20000,
                   progress: Callable[[int, int], None] | None = None) -> Any:
    """Prove ``claim_id`` on ``region`` with the boxes decided on Dask workers.

    Parameters
    ----------
    claim_id, region
        As for :func:`riemann_tre.certify.registry.build`.
    engine : {"dask", "serial"}
        ``"serial"`` runs the same tasks in this process (the reference the tests compare
        with).
    client, scheduler, workers
        As for :func:`riemann_tre.sweep.engine.run_sweep`.
    batch : int
        Open boxes handed to one task at most.
    budget, seconds : int, float or None
        Boxes a task decides (subdividing locally), and seconds it may take (``None``: no
        limit), before it returns the boxes still open.
    max_leaves : int
        Stop (verdict ``"undecided"``) when the leaves and the open boxes exceed this.
    progress : callable, optional
        Called as ``progress(decided, pending)`` after each task's result, as
        :func:`riemann_tre.certify.bnb.prove` calls it (leaves decided, boxes still open).

    Returns
    -------
    Proof
        A :class:`~riemann_tre.certify.bnb.Proof`; ``.certificate()`` writes and checks it
        as for the serial :func:`~riemann_tre.certify.bnb.prove`.
    """
    from riemann_tre.certify.bnb import Leaf, Proof

    region = dict(region or {})
    ineq = _inequality(claim_id, region)  # refuses a bad claim or region before any work
    if not 1 <= batch <= 10_000:
        raise ParameterError(f"batch must be in 1..10000, got {batch}")
    if not 1 <= budget <= 1_000_000:
        raise ParameterError(f"budget must be in 1..1000000, got {budget}")
    if seconds is not None and not seconds > 0:
        raise ParameterError(f"seconds must be positive or None, got {seconds}")
    if engine not in ("dask", "serial"):
        raise ParameterError(f"engine must be 'dask' or 'serial', got {engine!r}")
    t0 = time.perf_counter()
    queue: deque[tuple[str, Box]] = deque((c.name, dict(c.domain)) for c in ineq.charts)
    leaves: list[Any] = []
    state: dict[str, Any] = {"status": "proved", "cex": None, "evals": 0, "pending": 0}

    def absorb(out: tuple[list[LeafOut], list[tuple[str, Box]], int]) -> None:
        found, still_open, evals = out
        state["evals"] += evals
        if state["status"] != "proved":
            return
        for status, name, box, ends in found:
            if status == "proved":
                leaves.append(Leaf(name, box, _ball(ends), "proved"))
            elif status == "fails":
                state["status"] = "fails"
                state["cex"] = Leaf(name, box, _ball(ends), "counterexample")
            else:
                state["status"] = "undecided"
                leaves.append(Leaf(name, box, _ball(ends), "undecided"))
        queue.extend(still_open)
        if (state["status"] == "proved"
                and len(leaves) + len(queue) + state["pending"] > max_leaves):
            state["status"] = "undecided"
        if progress is not None:
            progress(len(leaves), len(queue) + state["pending"])

    def take(n_workers: int) -> tuple[list[tuple[str, Box]], int]:
        """The next task: a share of the open boxes, and how far it may subdivide."""
        k = max(1, min(batch, len(queue) // (2 * n_workers)))
        items = [queue.popleft() for _ in range(min(k, len(queue)))]
        return items, max_leaves - len(leaves) - len(queue) - state["pending"]

    if engine == "serial":
        while queue and state["status"] == "proved":
            items, cap = take(1)
            absorb(explore(claim_id, region, items, budget, cap, seconds))
    else:
        _run_dask(claim_id, region, queue, take, absorb, state, (budget, seconds), client,
                  scheduler, workers)
    if state["status"] == "undecided":
        leaves.extend(Leaf(n, b, flint.arb(0, "inf"), "undecided") for n, b in queue)
    return Proof(ineq, str(state["status"]), leaves, state["cex"], time.perf_counter() - t0,
                 state["evals"], max_leaves,
                 extra={"engine": engine, "batch": batch, "budget": budget,
                        "seconds": seconds})


def _run_dask(claim_id: str, region: dict[str, Any], queue: deque[tuple[str, Box]],
              take: Any, absorb: Any, state: dict[str, Any],
              limits: tuple[int, float | None], client: Any, scheduler: str | None,
              workers: int | None) -> None:
    import pickle

    from distributed import as_completed

    from riemann_tre.sweep.workers import connect, warm

    with connect(client, scheduler, workers) as c:
        warm(c, f"riemann-tre-campaign-{claim_id}", _inequality, claim_id, region)
        running = as_completed()
        n_workers = max(1, len(c.scheduler_info().get("workers", {})))
        sizes: dict[Any, int] = {}

        def submit() -> None:
            while queue and len(sizes) < 2 * n_workers and state["status"] == "proved":
                items, cap = take(n_workers)
                blob = pickle.dumps(items, protocol=pickle.HIGHEST_PROTOCOL)
                fut = c.submit(explore_blob, claim_id, region, blob, limits[0], cap,
                               limits[1], pure=False)
                sizes[fut.key] = len(items)
                state["pending"] += len(items)
                running.add(fut)

        submit()
        for fut in running:
            state["pending"] -= sizes.pop(fut.key)
            absorb(pickle.loads(fut.result()))
            if state["status"] != "proved":
                for other in list(running.futures):
                    other.cancel()
                break
            submit()

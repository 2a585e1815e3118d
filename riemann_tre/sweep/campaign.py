r"""Proof campaigns: the branch and bound of :mod:`riemann_tre.certify` distributed on Dask.

The client keeps the queue of undecided boxes; each task decides a batch of boxes on a worker
(the inequality is rebuilt there from its claim id and region, which are small and exact) and
returns, per box, ``proved`` with its certified upper bound, ``fails`` with a certified
counterexample point, or ``split`` with the two halves, which the client submits again. The
leaves found make the same kind of :class:`~riemann_tre.certify.bnb.Proof` as the serial
search, so the certificate is written and re-checked by the very same
:mod:`~riemann_tre.certify.checker` (``riemann-tre verify``). Arb balls travel as Arb's own
decimal ball strings, which enclose the balls they print.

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
from typing import Any

import flint

from riemann_tre.core.errors import ParameterError

#: Boxes per task: a box costs a few milliseconds, a Dask task about one.
DEFAULT_BATCH = 16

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


def decide_batch(claim_id: str, region: dict[str, Any], items: list[tuple[str, Box]]
                 ) -> list[tuple[str, str, Any, Ends | None, int]]:
    """Decide each ``(chart, box)``: ``(status, chart, box or halves or point, ball, evals)``
    with status ``proved``, ``fails``, ``undecided`` (a point that cannot be split) or
    ``split`` (the task a worker runs)."""
    from riemann_tre.certify.bnb import midpoint, split_box
    from riemann_tre.certify.inequalities import build
    from riemann_tre.core.precision import working_dps

    ineq = build(claim_id, region)
    out: list[tuple[str, str, Any, Ends | None, int]] = []
    with working_dps(ineq.dps):
        for name, box in items:
            ub = ineq.upper(name, box)
            if ub < 0:
                out.append(("proved", name, box, _ends(ub), 1))
                continue
            pt = midpoint(box)
            val = ineq.at_point(name, pt)
            if val > 0:
                out.append(("fails", name, pt, _ends(val), 2))
            elif all(lo == hi for lo, hi in box.values()):
                out.append(("undecided", name, box, _ends(ub), 2))
            else:
                n_split = sum(1 for lo, hi in box.values() if hi > lo)
                halves = split_box(ineq, name, box, ineq.chart(name).domain)
                out.append(("split", name, halves, None, 2 + (2 * n_split if n_split > 1
                                                              else 0)))
    return out


def prove_campaign(claim_id: str, region: dict[str, Any] | None = None, *,
                   engine: str = "dask", client: Any = None, scheduler: str | None = None,
                   workers: int | None = None, batch: int = DEFAULT_BATCH,
                   max_leaves: int = 20000) -> Any:
    """Prove ``claim_id`` on ``region`` with the boxes decided on Dask workers.

    Returns a :class:`~riemann_tre.certify.bnb.Proof` (``.certificate()`` writes and checks
    it as for the serial :func:`~riemann_tre.certify.bnb.prove`). ``engine="serial"`` decides
    the same batches in this process (the reference the tests compare with).
    """
    from riemann_tre.certify.bnb import Leaf, Proof
    from riemann_tre.certify.inequalities import build

    region = dict(region or {})
    ineq = build(claim_id, region)  # refuses a bad claim or region before any work
    if not 1 <= batch <= 10_000:
        raise ParameterError(f"batch must be in 1..10000, got {batch}")
    if engine not in ("dask", "serial"):
        raise ParameterError(f"engine must be 'dask' or 'serial', got {engine!r}")
    t0 = time.perf_counter()
    queue: deque[tuple[str, Box]] = deque((c.name, dict(c.domain)) for c in ineq.charts)
    leaves: list[Any] = []
    state: dict[str, Any] = {"status": "proved", "cex": None, "evals": 0, "pending": 0}

    def absorb(results: list[tuple[str, str, Any, Ends | None, int]]) -> None:
        for status, name, box, ball, evals in results:
            state["evals"] += evals
            if state["status"] != "proved":
                continue
            if status == "proved" and ball is not None:
                leaves.append(Leaf(name, box, _ball(ball), "proved"))
            elif status == "fails" and ball is not None:
                state["status"], state["cex"] = "fails", Leaf(name, box, _ball(ball),
                                                              "counterexample")
            elif status == "undecided" and ball is not None:
                state["status"] = "undecided"
                leaves.append(Leaf(name, box, _ball(ball), "undecided"))
            elif len(leaves) + len(queue) + state["pending"] + 2 > max_leaves:
                state["status"] = "undecided"
                leaves.append(Leaf(name, dict(box[0]) | {}, flint.arb(0, "inf"), "undecided"))
                leaves.append(Leaf(name, box[1], flint.arb(0, "inf"), "undecided"))
            else:
                queue.extend((name, b) for b in box)

    def take() -> list[tuple[str, Box]]:
        return [queue.popleft() for _ in range(min(batch, len(queue)))]

    if engine == "serial":
        while queue and state["status"] == "proved":
            absorb(decide_batch(claim_id, region, take()))
    else:
        _run_dask(claim_id, region, queue, take, absorb, state, client, scheduler, workers)
    if state["status"] == "undecided":
        leaves.extend(Leaf(n, b, flint.arb(0, "inf"), "undecided") for n, b in queue)
    return Proof(ineq, str(state["status"]), leaves, state["cex"], time.perf_counter() - t0,
                 state["evals"], max_leaves, extra={"engine": engine, "batch": batch})


def _run_dask(claim_id: str, region: dict[str, Any], queue: deque[tuple[str, Box]],
              take: Any, absorb: Any, state: dict[str, Any], client: Any,
              scheduler: str | None, workers: int | None) -> None:
    import os

    from distributed import Client, LocalCluster, as_completed

    own_cluster = own_client = None
    if client is None:
        if scheduler is not None:
            client = own_client = Client(scheduler)
        else:
            own_cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1,
                                       threads_per_worker=1, processes=True,
                                       dashboard_address=":0")
            client = own_client = Client(own_cluster)
    try:
        running = as_completed()
        n_workers = max(1, len(client.scheduler_info().get("workers", {})))

        def submit() -> None:
            while queue and state["pending"] < 2 * n_workers:
                items = take()
                state["pending"] += len(items)
                fut = client.submit(decide_batch, claim_id, region, items, pure=False)
                fut.n_items = len(items)
                running.add(fut)

        submit()
        for fut in running:
            state["pending"] -= fut.n_items
            absorb(fut.result())
            if state["status"] != "proved":
                for other in list(running.futures):
                    other.cancel()
                break
            submit()
    finally:
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()

r"""The boundary :math:`F(|c/b|) = 2\pi` of the real-body atlas: where the TRE twist exists.

For each sign of :math:`c` and each interior cell of a ``base`` x ``base`` grid of the
normalised square (:mod:`riemann_tre.sweep.verdicts`), :func:`boundary_cell` brackets the
threshold :math:`t_*(a, b)` of :math:`t = |c/b|` (the twist exists for :math:`t < t_*`, not
above, by lemma RB: :mod:`riemann_tre.certify.realbodies`) between the largest :math:`t_{lo}`
of :data:`T_GRID` where claim ``tre_boundary`` proves :math:`F(t) > 2\pi` for every body of
the cell and the smallest :math:`t_{hi}` where it proves :math:`F(t) < 2\pi`, each
certificate confirmed by the independent checker; :func:`run_boundary` runs the cells as tasks
on the campaign engine, resumable, into ``FOLDER/tre_boundary/`` (the atlas's folder layout).
:mod:`riemann_tre.sweep.verdicts` uses ``_side_proof`` for the existence statement near
:math:`a \to 0`.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Mapping
from fractions import Fraction
from pathlib import Path
from typing import Any

from riemann_tre.core.errors import ParameterError
from riemann_tre.sweep.verdicts import (
    DEFAULT_DIR,
    FORMAT,
    Cell,
    _base_cells,
    _Folder,
    _q,
    cell_box,
)

__all__ = ["BOUNDARY", "SIGNS", "T_GRID", "boundary_cell", "run_boundary"]

#: The id of the boundary's atlas (``run_boundary``; not one of
#: :data:`riemann_tre.sweep.verdicts.STATEMENTS`).
BOUNDARY = "tre_boundary"
#: The values of ``t = |c/b|`` tried first, ascending: 2^-20 .. 1/2 .. 1 - 2^-10.
T_GRID: tuple[Fraction, ...] = tuple(
    [Fraction(1, 2**k) for k in range(20, 0, -1)] + [1 - Fraction(1, 2**k) for k in range(2, 11)])
SIGNS = {"c<0": 1, "c>0": -1}  # the sign of beta = -c/b


def _side_proof(box: Mapping[str, tuple[Fraction, Fraction]], beta: Fraction, side: int,
                max_leaves: int) -> dict[str, Any] | None:
    """The certificate of ``tre_boundary`` at ``beta`` and ``side`` on the box, if proved and
    confirmed by the independent checker."""
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.registry import build
    from riemann_tre.judge import check

    proof = prove(build("tre_boundary", {**box, "beta": beta, "side": side}),
                  max_leaves=max_leaves)
    if proof.status != "proved":
        return None
    cert = proof.certificate().data
    return cert if check(cert).code == 0 else None


def boundary_cell(cell_json: Mapping[str, Any], max_leaves: int = 200, refine: int = 3
                  ) -> dict[str, Any]:
    r"""Enclose the threshold :math:`t_*(a, b)` of :math:`|c/b|` (module
    :mod:`riemann_tre.certify.realbodies`) over one cell, for each sign of :math:`c`: the
    largest ``t_lo`` of :data:`T_GRID` (then bisected ``refine`` times) where
    :math:`F(t) > 2\pi` is proved for every body of the cell, and the smallest ``t_hi`` where
    :math:`F(t) < 2\pi` is; ``t_hi`` is ``None`` when no :math:`t \le 1 - 2^{-10}` has the
    twist absent. Returns the record with both certificates' JSON."""
    cell = Cell.from_json(cell_json)
    box = cell_box(cell)
    rec: dict[str, Any] = {"key": cell.key, **cell.to_json(),
                           "a": [_q(v) for v in box["a"]], "b": [_q(v) for v in box["b"]]}
    t0 = time.thread_time()
    certs: dict[str, Any] = {}
    for name, sgn in SIGNS.items():
        lo: tuple[Fraction, Any] | None = None
        hi: tuple[Fraction, Any] | None = None
        # two bisections of the grid (F(t) decreases in t, lemma RB): the largest t where the
        # twist is proved to exist, then the smallest above it where it is proved absent
        i, j = -1, len(T_GRID)
        while j - i > 1:
            mid = (i + j) // 2
            got = _side_proof(box, sgn * T_GRID[mid], 1, max_leaves)
            if got is not None:
                i, lo = mid, (T_GRID[mid], got)
            else:
                j = mid
        i, j = i, len(T_GRID)
        while j - i > 1:
            mid = (i + j) // 2
            got = _side_proof(box, sgn * T_GRID[mid], -1, max_leaves)
            if got is not None:
                j, hi = mid, (T_GRID[mid], got)
            else:
                i = mid
        for _ in range(refine if lo is not None and hi is not None else 0):
            assert lo is not None and hi is not None
            t = (lo[0] + hi[0]) / 2
            got = _side_proof(box, sgn * t, 1, max_leaves)
            if got is not None:
                lo = (t, got)
                continue
            got = _side_proof(box, sgn * t, -1, max_leaves)
            if got is None:
                break
            hi = (t, got)
        side: dict[str, Any] = {"t_lo": _q(lo[0]) if lo else None,
                                "t_hi": _q(hi[0]) if hi else None}
        for tag, found in (("lo", lo), ("hi", hi)):
            if found is not None:
                fn = f"cells/{cell.key}_{'minus' if sgn > 0 else 'plus'}_{tag}.json"
                side[f"certificate_{tag}"] = fn
                certs[fn] = found[1]
        rec[name] = side
    rec["seconds"] = round(time.thread_time() - t0, 4)
    rec["certificate_data"] = certs
    return rec


def _boundary_blob(cell_json: dict[str, Any], max_leaves: int, refine: int) -> bytes:
    import pickle

    return pickle.dumps(boundary_cell(cell_json, max_leaves, refine),
                        protocol=pickle.HIGHEST_PROTOCOL)


def run_boundary(folder: str | os.PathLike[str] | None = None, *, base: int = 8,
                 max_leaves: int = 200, refine: int = 3, engine: str = "dask",
                 client: Any = None, scheduler: str | None = None, workers: int | None = None,
                 progress: bool = True) -> dict[str, Any]:
    r"""Enclose the boundary :math:`F(|c/b|) = 2\pi` on every interior cell of the
    ``base`` x ``base`` grid (:func:`boundary_cell`, with ``refine`` bisections of each band),
    into ``folder/tre_boundary/`` (one task per cell; resumable as
    :func:`~riemann_tre.sweep.verdicts.run_verdicts`). Returns the index."""
    if not 2 <= base <= 256:
        raise ParameterError(f"base must be in 2..256, got {base}")
    if not 0 <= refine <= 30:
        raise ParameterError(f"refine must be in 0..30, got {refine}")
    root = Path(folder if folder is not None else
                os.environ.get("RIEMANN_TRE_ATLAS_DIR", DEFAULT_DIR))
    config = {"format": FORMAT, "statement": "tre_boundary", "claim": "tre_boundary",
              "base": base, "max_leaves": max_leaves, "refine": refine,
              "t_grid": [_q(t) for t in T_GRID]}
    fold = _Folder(root, "tre_boundary")
    fold.open(config)
    cells = [c for c in _base_cells(base) if not c.edges]
    todo = [c for c in cells if c.key not in fold.records]
    t0 = time.perf_counter()
    from tqdm.auto import tqdm

    bar = tqdm(total=len(todo), unit="cell", desc="tre_boundary", disable=not progress)

    def record(rec: dict[str, Any]) -> None:
        certs = rec.pop("certificate_data", {})
        for fn, data in certs.items():
            (fold.dir / fn).write_text(json.dumps(data, indent=1))
        fold.add(rec)
        bar.update(1)

    try:
        if engine == "serial":
            for c in todo:
                record(boundary_cell(c.to_json(), max_leaves, refine))
        else:
            import pickle

            from distributed import as_completed

            from riemann_tre.sweep.workers import connect

            with connect(client, scheduler, workers) as cl:
                futs = [cl.submit(_boundary_blob, c.to_json(), max_leaves, refine, pure=False)
                        for c in todo]
                for fut in as_completed(futs):
                    record(pickle.loads(fut.result()))
    finally:
        bar.close()
    index = {"config": config, "cells": [fold.records[c.key] for c in sorted(cells)],
             "wall_seconds_this_run": round(time.perf_counter() - t0, 2)}
    (fold.dir / "index.json").write_text(json.dumps(index, indent=1))
    return index

"""The ``sweep``, ``atlas`` and ``prove`` commands: argument set-up and run functions for the CLI
registry (``prove`` is :mod:`riemann_tre.certify.cli`'s, with the options of a proof campaign on
Dask, which the certified layer may not import)."""

from __future__ import annotations

import argparse
import os
import sys
from typing import Any

from riemann_tre.core.errors import ParameterError


def configure_sweep(p: argparse.ArgumentParser) -> None:
    from riemann_tre.sweep.quantities import QUANTITIES

    p.add_argument("quantity", choices=sorted(QUANTITIES), help="what to compute at each point")
    p.add_argument("--grid", nargs="+", required=True, metavar="AXIS",
                   help="axes NAME=LO:HI:N[:log] or NAME=V1,V2,... (a, b, c or c_norm, u, eps, "
                        "psi0, v0, as the quantity needs)")
    _engine_options(p)
    p.add_argument("--store", required=True, metavar="PATH.zarr",
                   help="the Zarr store; rerunning on it resumes an interrupted sweep")
    p.add_argument("--chunk", type=int, default=None,
                   help="points per task at most, in blocks of whole rows of the last axes "
                        "(default: the store's own when resuming, else about 32 tasks, "
                        "64..4096 points, whatever the workers)")


def _engine_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scheduler", metavar="ADDR", default=None,
                   help="address of a running Dask scheduler (tcp://HOST:PORT); default: a "
                        "local cluster on this machine")
    p.add_argument("--workers", type=int, default=None,
                   help="local worker processes (default: one per core)")
    p.add_argument("--serial", action="store_true", help="compute in this process, no Dask")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _run_kwargs(ns: argparse.Namespace) -> dict[str, Any]:
    if ns.workers is not None and not 1 <= ns.workers <= 1024:
        raise ParameterError(f"--workers must be in 1..1024, got {ns.workers}")
    return {"engine": "serial" if ns.serial else "dask", "scheduler": ns.scheduler,
            "workers": ns.workers, "progress": not ns.no_progress}


def run_sweep_command(ns: argparse.Namespace) -> dict[str, Any]:
    """Run ``riemann-tre sweep``; returns the summary that the CLI prints."""
    import numpy as np

    from riemann_tre.sweep.engine import run_sweep
    from riemann_tre.sweep.grid import Grid

    grid = Grid.parse(ns.grid)
    rep = run_sweep(ns.quantity, grid, ns.store, dps=ns.dps, chunk=ns.chunk, **_run_kwargs(ns))
    if rep.dashboard:
        print(f"dashboard: {rep.dashboard}", file=sys.stderr)
    st = rep.dataset["status"].values
    return {"quantity": ns.quantity, "store": rep.store, "points": int(st.size),
            "ok": int(np.sum(st == 0)), "no_solution": int(np.sum(st == 1)),
            "refused": int(np.sum(st == 2)), "failed": int(np.sum(st == 3)),
            "missing": int(np.sum(st == -1)),
            "chunks_computed": rep.computed, "chunks_skipped": rep.skipped, "dps": ns.dps,
            "cpu_seconds_points": round(rep.cpu_seconds, 3)}


def configure_prove(p: argparse.ArgumentParser) -> None:
    """The arguments of ``prove`` (:func:`riemann_tre.certify.cli.configure_prove`) and the
    engine's: ``--workers N`` or ``--scheduler ADDR`` run it as a proof campaign on Dask
    (:func:`riemann_tre.sweep.campaign.prove_campaign`: the same leaves, certificate and
    independent checker as the serial search)."""
    from riemann_tre.certify.cli import configure_prove as configure_certified

    configure_certified(p)
    g = p.add_argument_group("proof campaign on Dask (default: the serial search)")
    g.add_argument("--workers", type=int, default=None,
                   help="decide the boxes on a local cluster of this many worker processes")
    g.add_argument("--scheduler", metavar="ADDR", default=None,
                   help="decide the boxes on the workers of a running Dask scheduler "
                        "(tcp://HOST:PORT)")


def prove_command(ns: argparse.Namespace) -> tuple[dict[str, Any], str, int]:
    """Run ``riemann-tre prove``: serially (:func:`riemann_tre.certify.cli.prove_report`), or
    as a campaign with ``--workers``/``--scheduler`` (:func:`campaign_report`). Returns the
    JSON summary, the text summary and the exit code: 0 proved, 1 fails, 4 undecided, 3 when
    the independent checker does not confirm a proof or a disproof."""
    from riemann_tre.certify.cli import prove_report

    if ns.workers is None and ns.scheduler is None:
        return prove_report(ns.claim_id, ns.region, ns.out, ns.max_leaves, ns.progress)
    return campaign_report(ns.claim_id, ns.region, ns.out, ns.max_leaves, ns.progress,
                           workers=ns.workers, scheduler=ns.scheduler)


def campaign_report(claim_id: str, region: list[str] | dict[str, Any] | None = None,
                    out: str | None = None, max_leaves: int = 20000, progress: bool = True,
                    *, workers: int | None = None, scheduler: str | None = None,
                    client: Any = None) -> tuple[dict[str, Any], str, int]:
    """Prove ``claim_id`` on ``region`` as a proof campaign on Dask, write the certificate and
    have the independent checker (:mod:`riemann_tre.judge`) judge every proof and disproof;
    the summary and exit code of :func:`riemann_tre.certify.cli.prove_report`, which runs it
    with the campaign as its search."""
    from riemann_tre.certify.cli import prove_report
    from riemann_tre.sweep.campaign import prove_campaign

    if workers is not None and not 1 <= workers <= 1024:
        raise ParameterError(f"--workers must be in 1..1024, got {workers}")

    def run(cid: str, reg: dict[str, Any], leaves: int, update: Any) -> Any:
        return prove_campaign(cid, reg, client=client, scheduler=scheduler, workers=workers,
                              max_leaves=leaves, progress=update)

    n = workers or os.cpu_count() or 1
    where = (f"the workers of {scheduler}" if scheduler else "a client's workers" if client
             else f"{n} local worker process{'es' if n != 1 else ''}")
    return prove_report(claim_id, region, out, max_leaves, progress, run=run, where=where,
                        extra={"campaign": {"workers": workers, "scheduler": scheduler}})


def configure_atlas(p: argparse.ArgumentParser) -> None:
    from riemann_tre.sweep.atlas import ATLASES
    from riemann_tre.sweep.boundary import BOUNDARY
    from riemann_tre.sweep.verdicts import STATEMENTS

    p.add_argument("name", choices=sorted([*ATLASES, "verdicts"]),
                   help="which atlas (verdicts: the certified atlas of real bodies, "
                        "riemann_tre.sweep.verdicts)")
    p.add_argument("--store", default=None, metavar="DIR",
                   help="folder of the atlas's sweeps (computed if missing, resumed if partial); "
                        "verdicts: the atlas folder (default $RIEMANN_TRE_ATLAS_DIR or atlas/)")
    p.add_argument("--out", default=None, metavar="FIG",
                   help="the figure file (.png, .pdf, .svg); required except for verdicts")
    p.add_argument("--resolution", type=int, default=None,
                   help="points per axis (default per atlas: twist-defect 160, monster 120, "
                        "fig7 2000; at most 4000)")
    p.add_argument("--a", type=float, default=None, help="a of the body (fig7)")
    p.add_argument("--b", type=float, default=None, help="b of the body (fig7, monster)")
    g = p.add_argument_group("verdicts (the certified atlas of real bodies)")
    g.add_argument("--statement", choices=[*STATEMENTS, BOUNDARY], default=None,
                   help="the statement whose verdict map to compute (or resume) and draw; "
                        f"{BOUNDARY}: the certified boundary F(|c/b|) = 2 pi on the base grid")
    g.add_argument("--base", type=int, default=16,
                   help="the first grid is BASE x BASE cells of the normalised square (2..256)")
    g.add_argument("--min-side", default="1/128", metavar="Q",
                   help="refine undecided cells while their longer side exceeds Q (exact)")
    g.add_argument("--edge-min", default="1/4096", metavar="Q",
                   help="halve the cells at a = 0, b = 0, a = infinity down to this width")
    g.add_argument("--max-leaves", type=int, default=300,
                   help="leaves of one cell's proof before it is refined instead (1..1000000)")
    g.add_argument("--retry-undecided", action="store_true",
                   help="decide again the cells a resumed folder left undecided for want of a "
                        "proof")
    g.add_argument("--refine", type=int, default=3,
                   help=f"{BOUNDARY}: bisections of each cell's band [t_lo, t_hi] (0..30)")
    g.add_argument("--c-slice", default="1/2", metavar="Y",
                   help="the slice y = b(a + 2) = Y of the c panel (exact, in (0, 1])")
    _engine_options(p)


def run_atlas_command(ns: argparse.Namespace) -> dict[str, Any]:
    """Run ``riemann-tre atlas``: compute (or resume) the sweeps, then draw from the stores;
    ``atlas verdicts``: compute (or resume) the certified cells of one statement, then draw
    the verdict map if ``--out`` is given (:mod:`riemann_tre.sweep.verdicts`)."""
    if ns.name == "verdicts":
        return _run_verdicts_command(ns)
    if ns.store is None or ns.out is None:
        raise ParameterError(f"atlas {ns.name} needs --store DIR and --out FIG")
    from riemann_tre.sweep.atlas import compute_atlas, draw_atlas

    compute_atlas(ns.name, ns.store, resolution=ns.resolution, dps=ns.dps, a=ns.a, b=ns.b,
                  **_run_kwargs(ns))
    fig = draw_atlas(ns.store)
    try:
        fig.savefig(ns.out, dpi=300, metadata={"Software": None} if ns.out.endswith(".png")
                    else None)
    except OSError as exc:
        raise ParameterError(f"cannot write {ns.out}: {exc.strerror}") from None
    return {"atlas": ns.name, "store": ns.store, "figure": ns.out, "dps": ns.dps}


def _exact_option(name: str, text: str) -> Any:
    from fractions import Fraction

    try:
        q = Fraction(str(text).strip())
    except (ValueError, ZeroDivisionError):
        raise ParameterError(f"{name} must be an exact rational in (0, 1] such as 1/128, got "
                             f"{text!r}") from None
    if not 0 < q <= 1:
        raise ParameterError(f"{name} must lie in (0, 1], got {text!r}")
    return q


def _run_verdicts_command(ns: argparse.Namespace) -> dict[str, Any]:
    from riemann_tre.sweep.boundary import BOUNDARY, run_boundary
    from riemann_tre.sweep.verdict_maps import draw_folder
    from riemann_tre.sweep.verdicts import run_verdicts

    if ns.statement is None:
        raise ParameterError("atlas verdicts needs --statement ID (see --help for the ids)")
    kw = _run_kwargs(ns)
    if ns.statement == BOUNDARY:
        ix = run_boundary(ns.store, base=ns.base, max_leaves=ns.max_leaves, refine=ns.refine,
                          engine=kw["engine"],
                          scheduler=kw["scheduler"], workers=kw["workers"],
                          progress=kw["progress"])
        out = {"atlas": "verdicts", "statement": BOUNDARY, "cells": len(ix["cells"]),
               "cpu_seconds": round(sum(r.get("seconds", 0) for r in ix["cells"]), 2)}
        if ns.out is not None:
            import matplotlib

            matplotlib.use("Agg")
            draw_folder(ns.store, BOUNDARY, ns.out)
            out["figure"] = ns.out
        return out
    index = run_verdicts(ns.statement, ns.store, base=ns.base,
                         min_side=_exact_option("--min-side", ns.min_side),
                         edge_min=_exact_option("--edge-min", ns.edge_min),
                         max_leaves=ns.max_leaves, engine=kw["engine"],
                         scheduler=kw["scheduler"], workers=kw["workers"],
                         progress=kw["progress"], retry_undecided=ns.retry_undecided)
    out = {"atlas": "verdicts", "statement": ns.statement,
           "folder": str(ns.store or "$RIEMANN_TRE_ATLAS_DIR or atlas/"),
           "cells": index["summary"]["cells"],
           **{f"area_{k}": round(v, 6) for k, v in index["summary"]["area"].items()},
           "cpu_seconds": index["summary"]["cpu_seconds"]}
    if ns.out is not None:
        import matplotlib

        matplotlib.use("Agg")
        draw_folder(ns.store, ns.statement, ns.out,
                    c_slice=_exact_option("--c-slice", ns.c_slice))
        out["figure"] = ns.out
    return out


def configure_thresholds(p: argparse.ArgumentParser) -> None:
    """Arguments of ``riemann-tre thresholds`` (:mod:`riemann_tre.sweep.thresholds`)."""
    from riemann_tre.sweep.thresholds import STATEMENTS

    p.add_argument("--claim", nargs="+", default=None, metavar="ID", choices=list(STATEMENTS),
                   help="the report's claims to give a threshold T(b) (default: all): "
                        + ", ".join(STATEMENTS))
    p.add_argument("--out", required=True, metavar="DIR",
                   help="the campaign's folder (certs/*.cert.json and records.jsonl); rerunning "
                        "on it resumes; the report reads RIEMANN_TRE_ATLAS_DIR/thresholds")
    p.add_argument("--max-leaves", type=int, default=2000,
                   help="leaves of one proof (one b cell, one ladder interval) before it is "
                        "undecided")
    p.add_argument("--b-cuts", default=None, metavar="B0,B1,...",
                   help="the b partition, exact rationals in [0, 1] (default: 18 cells: 16 of "
                        "[1/1000, 999/1000], finer towards both ends, and the edge cells "
                        "[0, 1/1000], [999/1000, 1])")
    p.add_argument("--ladder", default=None, metavar="P0,P1,...,1000",
                   help="the ladder of ab, exact rationals ending at 1000 (default: 0.001, "
                        "0.003, 0.01, ..., 300, 1000)")
    _engine_options(p)


def run_thresholds_command(ns: argparse.Namespace) -> dict[str, Any]:
    """Run ``riemann-tre thresholds``: the campaign, then its table of T(b)."""
    from riemann_tre.sweep.thresholds import B_CUTS, LADDER, run_thresholds

    kw = _run_kwargs(ns)
    table = run_thresholds(ns.out, ns.claim,
                           b_cuts=ns.b_cuts.split(",") if ns.b_cuts else B_CUTS,
                           ladder=ns.ladder.split(",") if ns.ladder else LADDER,
                           max_leaves=ns.max_leaves, engine=kw["engine"],
                           scheduler=kw["scheduler"], workers=kw["workers"],
                           progress=kw["progress"])
    out: dict[str, Any] = {"folder": ns.out, "proofs": table.records,
                           "certificates": f"{ns.out}/certs (riemann-tre verify)"}
    for claim, rows in table.rows.items():
        out[claim] = "; ".join(f"b in [{r.b[0]}, {r.b[1]}]: T = {r.threshold}" for r in rows)
    return out

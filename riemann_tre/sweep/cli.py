"""The ``sweep`` and ``atlas`` commands: argument set-up and run functions for the CLI registry."""

from __future__ import annotations

import argparse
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


def configure_atlas(p: argparse.ArgumentParser) -> None:
    from riemann_tre.sweep.atlas import ATLASES

    p.add_argument("name", choices=sorted(ATLASES), help="which atlas")
    p.add_argument("--store", required=True, metavar="DIR",
                   help="folder of the atlas's sweeps (computed if missing, resumed if partial)")
    p.add_argument("--out", required=True, metavar="FIG", help="the figure file (.png, .pdf, .svg)")
    p.add_argument("--resolution", type=int, default=None,
                   help="points per axis (default per atlas: twist-defect 160, monster 120, "
                        "fig7 2000; at most 4000)")
    p.add_argument("--a", type=float, default=None, help="a of the body (fig7)")
    p.add_argument("--b", type=float, default=None, help="b of the body (fig7, monster)")
    _engine_options(p)


def run_atlas_command(ns: argparse.Namespace) -> dict[str, Any]:
    """Run ``riemann-tre atlas``: compute (or resume) the sweeps, then draw from the stores."""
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

"""Sweeps over parameter grids on Dask, stored as xarray datasets in Zarr; atlases drawn from them.

See :mod:`riemann_tre.sweep.engine` (running), :mod:`~riemann_tre.sweep.grid` (grids),
:mod:`~riemann_tre.sweep.quantities` (what can be swept), :mod:`~riemann_tre.sweep.store` (the
store) and :mod:`~riemann_tre.sweep.atlas` (the atlases).
"""

from typing import Any

__all__ = ["QUANTITIES", "Axis", "Grid", "SweepReport", "open_sweep", "run_sweep"]

_HOME = {"QUANTITIES": "quantities", "Axis": "grid", "Grid": "grid", "SweepReport": "engine",
         "open_sweep": "store", "run_sweep": "engine"}


def __getattr__(name: str) -> Any:  # lazy: the CLI lists the quantities without numpy
    if name in _HOME:
        import importlib

        return getattr(importlib.import_module(f"riemann_tre.sweep.{_HOME[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

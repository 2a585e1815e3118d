"""Sweeps over parameter grids on Dask, stored as xarray datasets in Zarr; atlases drawn from them.

See :mod:`riemann_tre.sweep.engine` (running), :mod:`~riemann_tre.sweep.grid` (grids),
:mod:`~riemann_tre.sweep.quantities` (what can be swept), :mod:`~riemann_tre.sweep.store` (the
store) and :mod:`~riemann_tre.sweep.atlas` (the atlases).
"""

from riemann_tre.sweep.engine import SweepReport, run_sweep
from riemann_tre.sweep.grid import Axis, Grid
from riemann_tre.sweep.quantities import QUANTITIES
from riemann_tre.sweep.store import open_sweep

__all__ = ["QUANTITIES", "Axis", "Grid", "SweepReport", "open_sweep", "run_sweep"]

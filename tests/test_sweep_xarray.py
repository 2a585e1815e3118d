"""Issue 21 (xarray): sweep stores are gridded datasets that xarray reads as they are.

The layout is checked on a real small sweep (eps_S at 20 digits, interrupted so that missing
points are in it too) through ``xr.open_zarr`` itself, with warnings as errors; the blocks of the
tasks against numpy's own C-order indexing; selection, ``where``/``mean`` and a plot against
numpy computations on the same arrays.
"""

from __future__ import annotations

import itertools
import warnings
from fractions import Fraction

import numpy as np
import pytest

import riemann_tre
from riemann_tre.sweep import Grid, run_sweep
from riemann_tre.sweep import store as st
from riemann_tre.sweep.quantities import QUANTITIES, STATUS_NAMES

xr = pytest.importorskip("xarray")

GRID = ["a=5:400:4:log", "b=0.06,0.5", "c=-1e-6,0,1e-9"]  # 24 points, a = 400 has none


@pytest.fixture(scope="module")
def partial(tmp_path_factory):
    """The sweep stopped after 3 of its 4 blocks of (1, 2, 3) points."""
    path = tmp_path_factory.mktemp("xr") / "p.zarr"
    run_sweep("eps_S", Grid.parse(GRID), path, dps=20, engine="serial", chunk=6,
              progress=False, max_chunks=3)
    return path


@pytest.fixture(scope="module")
def full(tmp_path_factory):
    path = tmp_path_factory.mktemp("xr") / "f.zarr"
    run_sweep("eps_S", Grid.parse(["a=5:50:5", "b=0.06,0.3", "c=-1e-9,0,1e-9"]), path,
              dps=20, engine="serial", progress=False)
    return path


@pytest.mark.parametrize("shape", [(6, 2, 3), (1, 7), (5,), (3, 1, 4, 2), (2, 2000)])
def test_blocks_tile_the_grid_in_c_order(shape):
    # Reference: numpy's C-order numbering of the grid's points.
    flat = np.arange(int(np.prod(shape))).reshape(shape)
    for chunk in (1, 2, 3, 5, 7, 8, 24, 4096, 10**6):
        lay = st.Layout.of(shape, chunk)
        seen = np.zeros(flat.size, dtype=int)
        for i in range(len(lay)):
            start, stop = lay.span(i)
            got = flat[lay.region(i)].ravel()
            np.testing.assert_array_equal(got, np.arange(start, stop))  # contiguous, in order
            assert 1 <= stop - start <= chunk
            seen[got] += 1
        assert (seen == 1).all(), (shape, chunk)  # every point in exactly one block
        # and a block holds more than half of the chunk (or the whole grid)
        assert 2 * int(np.prod(lay.block)) > min(chunk, flat.size) or lay.block == shape


def test_store_is_a_gridded_cf_dataset(partial):
    assert (partial / ".zmetadata").exists()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no "unconsolidated metadata" or other warning
        ds = xr.open_zarr(partial)
    assert ds["value"].dims == ("a", "b", "c") and dict(ds.sizes) == {"a": 4, "b": 2, "c": 3}
    assert set(ds.data_vars) == set(QUANTITIES["eps_S"].fields)  # no bookkeeping among them
    assert {"a", "b", "c", "a_exact", "b_exact", "c_exact"} <= set(ds.coords)
    assert ds["b_exact"].values.tolist() == ["0.06", "0.5"]
    assert [Fraction(t) for t in ds["c_exact"].values] == [Fraction(-1, 10**6), 0,
                                                            Fraction(1, 10**9)]
    assert ds["a"].values[[0, -1]].tolist() == [5.0, 400.0]
    for name in list(ds.data_vars) + ["a", "b", "c", "a_exact"]:
        assert ds[name].attrs.get("long_name"), name
    for name in ("a", "b", "c", "value", "value_error", "text", "error"):
        assert "units" in ds[name].attrs, name
    assert ds["value"].attrs["units"] == "rad"  # eps_S is an angle
    # status: an integer (no _FillValue for xarray to mask), with its CF flags
    status = ds["status"]
    assert status.dtype == np.int8 and "_FillValue" not in status.encoding
    meanings = status.attrs["flag_meanings"].split()
    assert dict(zip(status.attrs["flag_values"], meanings)) == {
        k: v.replace(" ", "_") for k, v in STATUS_NAMES.items()}
    # the missing block (a = 400) reads as missing, the others as computed
    assert (status.values[-1] == -1).all() and (status.values[:-1] >= 0).all()
    assert np.isnan(ds["value"].values[-1]).all() and (ds["text"].values[-1] == "").all()
    assert ds["text"].dtype.kind == "U"  # strings as strings, not objects
    # the bookkeeping: a group xarray does not read, and the identity of the sweep
    attrs = st.read_attrs(partial)
    assert attrs["chunk"] == 6 and attrs["block"] == [1, 2, 3] and attrs["format"] == 3
    assert st.done_chunks(partial).tolist() == [True, True, True, False]
    assert ds.attrs["quantity"] == "eps_S" and ds.attrs["dps"] == 20


def test_open_sweep_is_that_dataset(partial):
    assert riemann_tre.open_sweep is st.open_sweep
    ds = riemann_tre.open_sweep(partial)
    ref = xr.open_zarr(partial).load()
    xr.testing.assert_identical(ds.drop_attrs(deep=False), ref.drop_attrs(deep=False))
    assert ds.attrs["complete"] == 0
    with pytest.raises(riemann_tre.ParameterError, match="not a sweep store"):
        riemann_tre.open_sweep(partial.parent / "nothing.zarr")


def test_sel_where_groupby_and_plot_on_a_real_sweep(full):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ds = riemann_tre.open_sweep(full)
    raw = ds["value"].values  # (a, b, c), NaN where there is no solution
    a = ds["a"].values
    # nearest selection: the a closest to 12.54 (numpy's argmin of the distance)
    k = int(np.argmin(np.abs(a - 12.54)))
    line = ds["value"].sel(a=12.54, method="nearest")
    assert float(line["a"]) == a[k] and line.dims == ("b", "c")
    np.testing.assert_array_equal(line.values, raw[k])
    # where status == 0, the mean over c: numpy's nanmean of the ok values
    ok = np.where(ds["status"].values == 0, raw, np.nan)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN slices
        want = np.nanmean(ok, axis=2)
    got = ds.where(ds["status"] == 0).mean("c")
    np.testing.assert_allclose(got["value"].values, want, rtol=1e-15, equal_nan=True)
    # groupby over b: the mean of each b's ok values
    by_b = ds["value"].where(ds["status"] == 0).groupby("b").mean(...)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        np.testing.assert_allclose(by_b.values, [np.nanmean(ok[:, j]) for j in range(2)],
                                   rtol=1e-15)
    # the plot draws the selected values (a 2-D selection: a QuadMesh over (c, b))
    fig, ax = plt.subplots()
    try:
        mesh = ds["value"].sel(a=12.54, method="nearest").plot(ax=ax)
        np.testing.assert_array_equal(np.ma.filled(mesh.get_array(), np.nan).ravel(),
                                      raw[k].ravel())
        assert "eps_S" in ax.figure.axes[-1].get_ylabel()  # the colour bar names it
        one = ds["value"].sel(a=12.54, b=0.06, method="nearest").plot(ax=ax)
        np.testing.assert_array_equal(one[0].get_ydata(), raw[k, 0])
        assert "[rad]" in ax.get_ylabel()  # units from the CF attributes
    finally:
        plt.close(fig)


def test_every_quantity_has_cf_units():
    for q in QUANTITIES.values():
        assert q.units in ("1", "rad") and q.long_name
    for name, (long_name, units) in st.AXES.items():
        assert long_name and units in ("1", "rad"), name
    assert set(itertools.chain.from_iterable(q.axes for q in QUANTITIES.values())) | {
        "c_norm"} <= set(st.AXES)


def test_a_flat_store_of_format_2_still_opens_on_its_grid(tmp_path):
    # A store as format 2 wrote it (one dimension "point" in C order, the exact points as
    # NAME_exact, the grid in the attributes), built here with zarr by hand.
    import json

    import zarr

    path = tmp_path / "old.zarr"
    g = zarr.open_group(str(path), mode="w-", zarr_format=2)
    values = np.arange(6, dtype=float)
    for name, data in (("value", values), ("status", np.zeros(6, dtype=np.int8)),
                       ("done", np.ones(1, dtype=bool))):
        arr = g.create_array(name, shape=data.shape, chunks=data.shape, dtype=data.dtype)
        arr[:] = data
        arr.attrs["_ARRAY_DIMENSIONS"] = ["chunk" if name == "done" else "point"]
    for name, exact in (("a", ["1", "2", "3"]), ("b", ["0.5", "0.6"]), ("c", ["0"])):
        arr = g.create_array(f"{name}_exact", shape=(len(exact),), chunks=(len(exact),),
                             dtype="<U3")
        arr[:] = exact
        arr.attrs["_ARRAY_DIMENSIONS"] = [name]
    g.attrs.update({"format": 2, "quantity": "twist_psi", "dps": 15, "chunk": 6,
                    "grid": json.dumps(["a=1:3:3", "b=0.5,0.6", "c=0"]),
                    "axes": json.dumps(["a", "b", "c"])})
    ds = riemann_tre.open_sweep(path)
    assert ds["value"].dims == ("a", "b", "c") and ds.attrs["complete"] == 1
    np.testing.assert_array_equal(ds["value"].values, values.reshape(3, 2, 1))  # C order
    assert ds["b_exact"].values.tolist() == ["0.5", "0.6"] and ds["a"].values.tolist() == [
        1.0, 2.0, 3.0]

"""Issue 20, part 1: sweeps on threaded Dask workers give the serial store, bit for bit.

Every numerical call holds the process-wide precision lock (:mod:`riemann_tre.lock`), so the
threads of a worker compute one at a time and cannot interleave their precisions. Compared
here: an in-process ``LocalCluster(processes=False, threads_per_worker=2)`` and an external
``dask scheduler`` with one ``dask worker --nthreads 2`` (the set-up of the issue's wrong
values), each against the serial store, in text, error and every other column.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from helpers import same_store

from riemann_tre.sweep import Grid, run_sweep
from riemann_tre.sweep import engine as eng

distributed = pytest.importorskip("distributed")

#: 6 x 4 x 5 = 120 points at 100 digits: both regimes, the separatrix, points with no solution
GRID = ["a=2:2000:6:log", "b=0.05,0.3,0.6,0.9", "c=-1e-6,-1e-12,0,1e-12,1e-6"]
DPS = 100
CHUNK = 10  # 12 blocks of (1, 2, 5) points: both threads of a worker busy most of the time


same = same_store


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    path = tmp_path_factory.mktemp("serial") / "s.zarr"
    ds = run_sweep("eps_S", Grid.parse(GRID), path, dps=DPS, engine="serial", chunk=CHUNK,
                   progress=False).dataset
    st = ds["status"].values
    assert (st == 0).sum() >= 60 and (st == 1).sum() >= 1  # both kinds of points
    return ds


class Bar:
    """Records what the progress bar was told."""

    def __init__(self, total, enabled, desc):
        self.descriptions, self.n = [desc], 0

    def set_description_str(self, s):
        self.descriptions.append(s)

    def update(self, k):
        self.n += k

    def close(self):
        pass


@pytest.fixture
def bars(monkeypatch):
    made = []

    def make(total, enabled, desc):
        made.append(Bar(total, enabled, desc))
        return made[-1]

    monkeypatch.setattr(eng, "_bar", make)
    return made


def test_threaded_local_cluster_equals_serial(tmp_path, serial):
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as lc, distributed.Client(lc) as c:
        assert list(c.nthreads().values()) == [2]
        rep = run_sweep("eps_S", Grid.parse(GRID), tmp_path / "t.zarr", dps=DPS, client=c,
                        chunk=CHUNK, progress=False)
        assert rep.computed == 12
        same(rep.dataset, serial)


def test_failing_point_on_a_threaded_worker(tmp_path):
    # a quantity that raises an unexpected exception at one point (registered in this
    # process, which the in-process workers share): that point fails, its chunk does not
    from fractions import Fraction

    from riemann_tre.sweep import quantities as qs

    def fn(pt, dps):
        if Fraction(pt["a"]) == 2:
            raise KeyError("a bug")
        return qs._eps_s(pt, dps)

    qs.QUANTITIES["boom_threads"] = qs.Quantity("boom_threads", ("a", "b", "c"), "raises",
                                                True, qs._pointwise(fn))
    try:
        with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                      dashboard_address=None) as lc, \
                distributed.Client(lc) as c:
            ds = run_sweep("boom_threads", Grid.parse(["a=1,2,4", "b=0.5", "c=-1e-12"]),
                           tmp_path / "f.zarr", dps=20, client=c, chunk=3,
                           progress=False).dataset
    finally:
        del qs.QUANTITIES["boom_threads"]
    assert ds["status"].values.ravel().tolist() == [0, 3, 0]
    assert ds["message"].values.ravel()[1] == "KeyError: 'a bug'"


@pytest.fixture(scope="module")
def external(tmp_path_factory):
    """``dask scheduler`` (no dashboard) and one ``dask worker --nthreads 2`` on 127.0.0.1,
    as subprocesses on free ports (:func:`riemann_tre.sweep.workers.external_cluster`);
    stopped (by their own pids) at the end."""
    from riemann_tre.sweep.workers import external_cluster

    if not Path(sys.executable).with_name("dask").exists():
        pytest.skip("the dask command is not installed")
    with external_cluster(2, logs=tmp_path_factory.mktemp("dask"), timeout=60) as addr:
        with distributed.Client(addr, timeout=5) as c:
            assert list(c.nthreads().values()) == [2]
        yield addr


def test_external_threaded_worker_equals_serial(tmp_path, serial, external, bars):
    rep = run_sweep("eps_S", Grid.parse(GRID), tmp_path / "x.zarr", dps=DPS,
                    scheduler=external, chunk=CHUNK, progress=True)
    assert rep.computed == 12
    same(rep.dataset, serial)
    assert rep.dashboard is None  # the scheduler runs without a dashboard
    assert bars[-1].descriptions[:3] == ["eps_S", "connecting to the scheduler", "eps_S"]
    assert bars[-1].n == 12


def test_cli_prints_no_dashboard_for_a_scheduler_without_one(tmp_path, external):
    out = subprocess.run([sys.executable, "-m", "riemann_tre", "sweep", "eps_S", "--grid",
                          "a=5:50:4", "b=0.06", "c=-1e-9", "--dps", "30", "--store",
                          str(tmp_path / "c.zarr"), "--scheduler", external, "--no-progress"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "dashboard:" not in out.stderr and "ok                  4" in out.stdout


def test_progress_bar_says_starting_cluster(tmp_path, bars):
    rep = run_sweep("eps_S", Grid.parse(["a=5,50", "b=0.06", "c=-1e-9"]), tmp_path / "l.zarr",
                    dps=20, workers=1, progress=True)
    assert rep.computed == 1
    assert bars[-1].descriptions == ["eps_S", "starting cluster", "eps_S"]

"""Sweeps on Dask against the same sweep computed serially; resumption; refusal of bad grids."""

from __future__ import annotations

import os
import signal
import threading
import time

import numpy as np
import pytest
from helpers import same_store

from riemann_tre import NoSolutionError, ParameterError, Parameters
from riemann_tre.effects.tre import twist_defect
from riemann_tre.sweep import Grid, open_sweep, run_sweep
from riemann_tre.sweep import store as st
from riemann_tre.sweep.atlas import compute_atlas, draw_atlas, real_body_b_max

distributed = pytest.importorskip("distributed")

GRID = ["a=5:400:6:log", "b=0.06,0.5", "c=-1e-6,0,1e-9"]


same = same_store


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    path = tmp_path_factory.mktemp("serial") / "s.zarr"
    return run_sweep("eps_S", Grid.parse(GRID), path, dps=25, engine="serial", chunk=6,
                     progress=False).dataset


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as lc, distributed.Client(lc) as c:
        yield c


def test_grid_parse_and_points():
    g = Grid.parse(["a=1:3:3", "b=0.1,0.2", "c=-1e-3:-1e-9:4:log"])
    assert g.shape == (3, 2, 4) and len(g) == 24
    c = g.axis("c").values
    assert c[0] == -1e-3 and c[-1] == -1e-9 and np.all(np.diff(c) > 0)
    assert g.point(23) == {"a": "3", "b": "0.2", "c": "-1e-9"}  # the exact points


@pytest.mark.parametrize("spec", ["a=", "a=3:1:4", "a=1:1:3", "a=1:2:0", "a=1:2:3:cubic",
                                  "a=-1:1:3:log", "a=2,1", "a=1_0", "a=３", "a=nan", "1a=2",
                                  "a=1:2:3:log:x", "a=1:2:1e3"])
def test_bad_axes_refused(spec):
    with pytest.raises(ParameterError):
        Grid.parse([spec])


@pytest.mark.parametrize("grid, why", [
    (["a=1,2", "b=0.5", "c=-0.6"], "outside the domain"),  # c <= -b
    (["a=1,2", "b=0.5,1.0", "c=0"], "outside the domain"),  # b = 1
    (["a=1,2", "b=0.5"], "needs the axes"),
    (["a=1", "b=0.5", "c=0", "c_norm=0"], "needs the axes"),
])
def test_bad_grid_refused_before_any_work(tmp_path, grid, why):
    path = tmp_path / "x.zarr"
    with pytest.raises(ParameterError, match=why):
        run_sweep("eps_S", Grid.parse(grid), path, dps=20, engine="serial", progress=False)
    assert not path.exists()


def test_points_match_direct_calls_and_statuses(serial):
    # Each stored point is the library's twist_defect at that point (its exact coordinates,
    # stored with it), or its refusal.
    for a in serial["a"].values[::2]:
        for b in serial["b"].values:
            for c in serial["c"].values:
                pt = serial.sel(a=a, b=b, c=c)
                exact = [pt[f"{n}_exact"].item() for n in "abc"]
                try:
                    s = twist_defect(Parameters(*exact), dps=25)
                except NoSolutionError as exc:
                    assert int(pt["status"]) == 1 and str(pt["message"].item()) == str(exc)[:160]
                    continue
                assert int(pt["status"]) == 0
                assert float(pt["value"]) == float(s.epsilon.value)
                assert pt["label"].item() == s.region
    assert set(np.unique(serial["status"].values)) <= {0, 1}
    assert (serial["status"].values == 0).sum() > 0


def test_two_workers_equal_serial(tmp_path, serial, cluster):
    rep = run_sweep("eps_S", Grid.parse(GRID), tmp_path / "d.zarr", dps=25, client=cluster,
                    chunk=6, progress=False)
    assert rep.computed == 6 and rep.skipped == 0  # blocks of (1, 2, 3) points
    same(rep.dataset, serial)
    assert rep.cpu_seconds > 0  # the tasks' thread time, summed on the client
    # every worker was warmed once by the engine's plugin (it stays for workers that join)
    plugins = cluster.run(lambda dask_worker: sorted(dask_worker.plugins))
    assert all("riemann-tre-warm-eps_S-25" in names for names in plugins.values())


def test_own_local_cluster_runs_without_the_profiler():
    # The statistical profiler samples the worker's stacks every 10 ms (measured: an idle
    # worker used 4.8 % of a core with Dask's defaults, 1.1 % with these settings).
    from riemann_tre.sweep.workers import LOCAL_CLUSTER_CONFIG, local_cluster

    def setting(key):
        import dask.config

        return dask.config.get(key)

    with local_cluster(1) as lc, distributed.Client(lc) as c:
        got = c.run(setting, "distributed.worker.profile.enabled")
        tick = c.run(setting, "distributed.admin.tick.interval")
    assert list(got.values()) == [False]
    assert list(tick.values()) == [LOCAL_CLUSTER_CONFIG["distributed.admin.tick.interval"]]


def test_report_cpu_is_the_points_thread_time(tmp_path):
    # the serial run's thread time covers the points' evaluation and more (the store)
    t0 = time.thread_time()
    rep = run_sweep("eps_S", Grid.parse(GRID), tmp_path / "c.zarr", dps=25, engine="serial",
                    chunk=6, progress=False)
    assert 0 < rep.cpu_seconds <= time.thread_time() - t0


def test_packed_chunk_has_the_store_dtypes():
    from riemann_tre.sweep.engine import chunk_task

    g = Grid.parse(["a=10,100", "b=0.5", "c=-1e-12"])
    out, seconds = chunk_task("eps_S", g.columns(), 20)
    assert seconds > 0
    assert set(out) == {"value", "value_error", "text", "error", "status", "label", "message"}
    assert out["status"].dtype == np.int8 and out["value"].dtype == np.float64
    assert out["text"].dtype == np.dtype("<U32") and out["message"].dtype == np.dtype("<U160")
    assert out["status"].tolist() == [0, 1]  # a = 100: no symmetric twist


def test_resume_recomputes_nothing_stored(tmp_path, serial):
    path = tmp_path / "r.zarr"
    g = Grid.parse(GRID)
    first = run_sweep("eps_S", g, path, dps=25, engine="serial", chunk=6, progress=False,
                      max_chunks=3)
    assert first.computed == 3 and not first.dataset.attrs["complete"]
    assert (first.dataset["status"].values == -1).sum() == 36 - 18
    assert (first.dataset["status"].values[3:] == -1).all()  # blocks of a = 5.. 28.85 done
    # block i of (1, 2, 3) points is the Zarr chunk i.0.0 of every variable, written once
    before = {i: (path / "text" / f"{i}.0.0").stat().st_mtime_ns for i in range(3)}
    second = run_sweep("eps_S", g, path, dps=25, engine="serial", chunk=6, progress=False)
    assert (second.computed, second.skipped) == (3, 3)
    assert {i: (path / "text" / f"{i}.0.0").stat().st_mtime_ns for i in range(3)} == before
    third = run_sweep("eps_S", g, path, dps=25, engine="serial", chunk=6, progress=False)
    assert (third.computed, third.skipped) == (0, 6)
    same(open_sweep(path), serial)


def test_store_of_another_sweep_refused(tmp_path):
    path = tmp_path / "o.zarr"
    run_sweep("eps_S", Grid.parse(["a=10", "b=0.5", "c=0"]), path, dps=20, engine="serial",
              progress=False)
    with pytest.raises(ParameterError, match=r"another sweep: dps \(stored 20, asked 21\)"):
        run_sweep("eps_S", Grid.parse(["a=10", "b=0.5", "c=0"]), path, dps=21,
                  engine="serial", progress=False)


def _done(path):
    try:
        return int(st.done_chunks(path).sum())
    except (KeyError, OSError, ValueError):  # the store is still being created
        return 0


def test_killed_worker_sweep_completes(tmp_path, serial):
    path = tmp_path / "k.zarr"
    out: dict = {}
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as lc, distributed.Client(lc) as c:
        pids = list(c.run(os.getpid).values())

        def go():
            out["rep"] = run_sweep("eps_S", Grid.parse(GRID), path, dps=25, client=c,
                                   chunk=1, progress=False)

        th = threading.Thread(target=go)
        th.start()
        t0 = time.monotonic()
        while time.monotonic() - t0 < 60 and _done(path) < 2:
            time.sleep(0.02)
        at_kill = _done(path)
        os.kill(pids[0], signal.SIGKILL)  # the nanny restarts it; Dask re-runs its tasks
        th.join(timeout=240)
    assert not th.is_alive()
    assert 2 <= at_kill < 36  # killed mid-run
    assert _done(path) == 36  # every chunk (of one point) written
    assert out["rep"].dataset.attrs["complete"]
    same(out["rep"].dataset, serial)


def test_double_precision_map_and_atlas_drawn_from_store(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    data = compute_atlas("fig7", tmp_path / "f7", resolution=12, a=12.54, b=0.06,
                         engine="serial", progress=False)
    assert set(data[0].data_vars) == {"value", "error", "status"}
    from riemann_tre.mechanics.twist_map import twist_grid

    ds = data[0]
    psi0, v0 = np.meshgrid(ds["psi0"].values, ds["v0"].values, indexing="ij")
    np.testing.assert_array_equal(ds["value"].isel(a=0, b=0).values,
                                  twist_grid(12.54, 0.06, psi0, v0))
    fig = draw_atlas(tmp_path / "f7")
    assert len(fig.axes) == 2  # the map and its colour bar
    with pytest.raises(ParameterError, match=r"an atlas folder, not a sweep store: open one "
                                             r"of its stores \(map.zarr\)"):
        open_sweep(tmp_path / "f7")


def test_twist_atlas_small(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    data = compute_atlas("twist-defect", tmp_path / "td", resolution=3, dps=20,
                         engine="serial", progress=False)
    assert [float(d["c_norm"].values[0]) for d in data] == [0.0, -1.0, 1.0]
    fig = draw_atlas(tmp_path / "td")
    assert len(fig.axes) == 4
    # The real-body edge: I_x = I_y + I_z, with I_y = 1, I_z = 1/(1+a), I_x = 1/(1-b).
    a = np.array([0.5, 3.0, 100.0])
    b = real_body_b_max(a)
    np.testing.assert_allclose(1 / (1 - b), 1 + 1 / (1 + a), rtol=1e-14)


def boxes(p):
    return sorted((lf.chart, sorted(lf.box.items())) for lf in p.leaves)


@pytest.mark.parametrize("budget, batch, seconds", [(1, 1, None), (5, 3, None),
                                                     (10_000, 16, None), (10_000, 4, 1e-9)])
def test_campaign_tasks_with_any_budget_tile_as_the_serial_search(budget, batch, seconds):
    # The reference is the serial branch and bound of certify.bnb (an independent loop):
    # subdividing locally up to a budget and returning the open boxes changes the order of
    # the search, not its leaves.
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.registry import build
    from riemann_tre.sweep.campaign import prove_campaign

    region = {"a": "1:40"}
    ref = prove(build("h_bound", region))
    got = prove_campaign("h_bound", region, engine="serial", budget=budget, batch=batch,
                         seconds=seconds)
    assert ref.status == got.status == "proved"
    assert boxes(got) == boxes(ref) and got.evaluations == ref.evaluations
    assert got.certificate().verify() == 0


def test_campaign_stops_undecided_at_max_leaves():
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.registry import build
    from riemann_tre.sweep.campaign import explore, prove_campaign

    region = {"a": "1:40"}
    full = prove(build("h_bound", region)).n_leaves
    cut = prove_campaign("h_bound", region, engine="serial", max_leaves=full // 2)
    assert cut.status == "undecided"
    assert any(lf.status == "undecided" for lf in cut.leaves)
    # a task decides one box at least, whatever its cap (no campaign can stall)
    leaves, still_open, evals = explore("h_bound", region, [("far", dict(
        build("h_bound", region).chart("far").domain))], budget=5, cap=0)
    assert len(leaves) + len(still_open) >= 1 and evals >= 1


def test_proof_campaign_on_two_workers_gives_a_certificate_that_stands(cluster):
    # The distributed branch and bound against the serial one (certify.bnb.prove): the same
    # verdict and the same tiling, and the same checker accepts its certificate.
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.checker import check
    from riemann_tre.certify.registry import build
    from riemann_tre.sweep.campaign import prove_campaign

    region = {"a": "1:100"}
    serial = prove(build("h_bound", region))
    dist = prove_campaign("h_bound", region, client=cluster, batch=4)
    assert (dist.status, serial.status) == ("proved", "proved")
    assert boxes(dist) == boxes(serial)
    assert check(dist.certificate().data).code == 0
    # tasks that stop at a small budget hand their open boxes back, to both workers
    small = prove_campaign("h_bound", region, client=cluster, batch=2, budget=3)
    assert small.status == "proved" and boxes(small) == boxes(serial)
    assert small.evaluations == serial.evaluations  # every box evaluated once, as serially
    # a false statement: a certified counterexample, found on the workers too
    fails = prove_campaign("thm1_upper", client=cluster)
    assert fails.status == "fails" and fails.certificate().verify() == 0

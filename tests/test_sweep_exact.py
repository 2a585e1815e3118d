"""Issue 20 for sweeps: every point computed at the exact point typed, stored with it, and
stored numbers whose errors bound the true value; the engine's edges (resuming on any number
of workers, refusals that name the field, one failing point, the estimate of a long sweep)."""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest

from riemann_tre import ParameterError, Parameters
from riemann_tre.core.errors import RiemannTREError
from riemann_tre.core.result import Result, enclosing, exact_fraction_of
from riemann_tre.effects.tre import twist_defect
from riemann_tre.sweep import Grid, run_sweep
from riemann_tre.sweep import engine as eng
from riemann_tre.sweep import quantities as qs
from riemann_tre.sweep import store as st
from riemann_tre.sweep.exact import exact_text, number


def test_exact_text_round_trips():
    for q in (Fraction(3, 50), Fraction(-1, 10**9), Fraction(1, 3), Fraction(0), Fraction(5),
              Fraction(125, 10), Fraction(10**30), Fraction(-7, 2**70), Fraction(1, 10**400)):
        t = exact_text(q)
        assert Fraction(t) == q and (("/" in t) == (q.denominator % 3 == 0)), t
    assert exact_text(Fraction(1, 10**9)) == "1e-9" and exact_text(Fraction(3, 50)) == "0.06"


def test_grid_points_are_exact():
    g = Grid.parse(["a=5:6:4", "b=0.06,0.1", "c=-1e-3:-1e-9:4:log"], dps=30)
    assert g.axis("a").exact.tolist() == ["5", "16/3", "17/3", "6"]  # LO + k (HI - LO)/(N - 1)
    assert g.axis("b").exact.tolist() == ["0.06", "0.1"]  # the decimals typed, not doubles
    c = g.axis("c").exact.tolist()
    assert c[0] == "-0.001" and c[-1] == "-1e-9"  # the ends as typed
    assert c[1:3] == ["-0.00001", "-0.0000001"]  # 10^-5, 10^-7: decimals at the precision
    # the interior of a log axis is its decimal at the working precision (dps digits)
    lg = Grid.parse(["a=5:400:4:log"], dps=40).axis("a").exact.tolist()
    assert all(len(t.replace(".", "").lstrip("0")) <= 40 for t in lg)
    x = Fraction(lg[1])
    assert abs(float(x) - 5 * (80 ** (1 / 3))) < 1e-12
    assert Grid.parse(["a=5:400:4:log"], dps=40).at_dps(20).axis("a").exact[1] != lg[1]
    with pytest.raises(ParameterError, match="coincide"):
        Grid.parse(["a=1:1.000000001:50:log"], dps=5)
    with pytest.raises(ParameterError):
        Grid.parse(["a=1e99999"])


def _api_eps(a, b, c, dps):
    return twist_defect(Parameters(number(a), number(b), number(c)), dps=dps).epsilon


def test_stored_value_is_the_single_point_value_at_the_typed_decimals(tmp_path):
    # Issue 20: `sweep eps_S --grid a=5:50:4 b=0.06 c=-1e-9 --dps 30` stored eps_S at the
    # double nearest 0.06 (0.33320952695563025581746386522); `twist` at 0.06 gives
    # 0.333209526955630244575710...
    rep = run_sweep("eps_S", Grid.parse(["a=5:50:4", "b=0.06", "c=-1e-9"]), tmp_path / "e.zarr",
                    dps=30, engine="serial", progress=False)
    ds = rep.dataset
    assert ds["b_exact"].values.tolist() == ["0.06"] and ds["c_exact"].values.tolist() == ["-1e-9"]
    for a in ("5", "20", "35", "50"):
        pt = ds.sel(a=float(a)).isel(b=0, c=0)
        assert pt["a_exact"].item() == a
        r = _api_eps(a, "0.06", "-1e-9", 30)
        text, err = enclosing(r.value, r.error, 30)
        assert pt["text"].item() == text
        assert float(pt["error"]) >= float(err) and Fraction(float(pt["error"])) >= Fraction(err)
        assert float(pt["value"]) == float(r.value)
    five = ds.sel(a=5.0).isel(b=0, c=0)
    assert five["text"].item().startswith("0.33320952695563024457")
    # the same point through the command line
    out = subprocess.run([sys.executable, "-m", "riemann_tre", "twist", "--a", "5", "--b",
                          "0.06", "--c", "-1e-9", "--dps", "30", "--json"],
                         capture_output=True, text=True, timeout=120, check=True)
    cli = json.loads(out.stdout)
    gap = abs(Fraction(cli["epsilon"]) - Fraction(five["text"].item()))
    assert gap <= Fraction(cli["epsilon_error"]) + Fraction(float(five["error"]))
    assert gap < Fraction(1, 10**29)  # the double-b value was 1.1e-17 away


def test_rational_and_log_points_are_computed_exactly(tmp_path):
    g = Grid.parse(["a=5:6:4", "b=0.06", "c=-1e-6:-1e-12:3:log"], dps=25)
    ds = run_sweep("eps_S", g, tmp_path / "r.zarr", dps=25, engine="serial",
                   progress=False).dataset
    for i, a in enumerate(ds["a_exact"].values):
        for k, c in enumerate(ds["c_exact"].values):
            r = _api_eps(str(a), "0.06", str(c), 25)
            assert ds["text"].values[i, 0, k] == enclosing(r.value, r.error, 25)[0]
    assert ds["a_exact"].values[1] == "16/3"


BOUND_CASES = [
    ("eps_S", ["a=0.5:400:5:log", "b=0.06,0.5", "c=-1e-6,-1e-12,0,1e-9"]),
    ("u_S", ["a=5,12.54", "b=0.06", "c=-0.001,-1e-9,0,1e-9,0.001"]),
    ("dphi", ["a=12.54", "b=0.06", "c=-0.001,0.001", "eps=0.01:1.5707:4"]),
    ("dzh_dphi", ["a=2.92,12.54", "b=0.097", "c=1e-12,1e-6,0.01"]),
    ("dzh_L", ["a=0.3:30:3:log", "b=0.02,0.097,0.9"]),
    ("monster_eps", ["a=0.5,5", "b=0.06", "c=-0.05,-1e-6,1e-6,0.3"]),
    ("h_margin", ["a=12.54", "b=0.06", "c=-0.001,0.001", "u=0.1:0.9:3"]),
    ("eps_S", ["a=3,30", "b=0.5", "c_norm=-0.9,0.5"]),
]


def _high(quantity, pt, dps):
    """The quantity at 2 dps + 20 digits, at the exact point (the stored coordinates)."""
    fn = {"eps_S": qs._eps_s, "u_S": qs._u_s, "dphi": qs._dphi, "dzh_dphi": qs._dzh_dphi,
          "dzh_L": qs._dzh_L, "monster_eps": qs._monster_eps, "h_margin": qs._h_margin}[quantity]
    if "c_norm" in pt:  # c = c_norm c_max is defined at the sweep's precision
        from riemann_tre.core.precision import working_dps

        with working_dps(dps + 10):
            c = qs._c_of(pt, dps)
        pt = {k: v for k, v in pt.items() if k != "c_norm"} | {"c": c}
    return fn(pt, 2 * dps + 20)[0]


@pytest.mark.parametrize("quantity, spec", BOUND_CASES)
def test_text_and_value_columns_bound_the_true_value(tmp_path, quantity, spec):
    dps = 30
    ds = run_sweep(quantity, Grid.parse(spec), tmp_path / "b.zarr", dps=dps, engine="serial",
                   progress=False).dataset
    names = list(ds["status"].dims)
    status = ds["status"].values
    assert (status == 0).sum() > 0 and not (status == 3).any()
    checked = 0
    for idx in zip(*np.nonzero(status == 0)):
        pt = {n: number(str(ds[f"{n}_exact"].values[i])) for n, i in zip(names, idx)}
        truth = _high(quantity, pt, dps)
        x, dx = exact_fraction_of(truth.value), exact_fraction_of(abs(truth.error))
        text, err = ds["text"].values[idx], Fraction(float(ds["error"].values[idx]))
        value = Fraction(float(ds["value"].values[idx]))
        verr = Fraction(float(ds["value_error"].values[idx]))
        assert abs(Fraction(str(text)) - x) <= err + dx, (pt, text, err)
        assert abs(value - x) <= verr + dx, (pt, value, verr)
        assert verr >= abs(value - Fraction(str(text))) - err  # no bound tighter than the data
        checked += 1
    assert checked == (status == 0).sum()


def test_error_columns_are_rounded_up():
    import mpmath

    exact = mpmath.mpf(1) / 3
    r = Result(exact, mpmath.mpf("1e-25"), 20, "test", True)
    value, verr, text, err = qs.stored(r)
    x = exact_fraction_of(exact)
    assert abs(Fraction(text) - x) + exact_fraction_of(r.error) <= Fraction(err)
    assert Fraction(verr) >= abs(Fraction(value) - x) + exact_fraction_of(r.error)
    for q in (Fraction(1, 10), Fraction(3, 10), Fraction(2, 3), Fraction(1, 10**400)):
        up = qs.up_double(q)
        assert Fraction(up) >= q and Fraction(np.nextafter(up, 0)) < q


@pytest.fixture
def boom(monkeypatch):
    """A quantity that raises an unexpected exception type at a = 2."""

    def fn(pt, dps):
        if Fraction(pt["a"]) == 2:
            raise ZeroDivisionError("a bug at a = 2")
        if Fraction(pt["a"]) == 3:
            raise qs.NoSolutionError("none here")
        return qs._eps_s(pt, dps)

    q = qs.Quantity("boom", ("a", "b", "c"), "raises at a = 2", True, qs._pointwise(fn))
    monkeypatch.setitem(qs.QUANTITIES, "boom", q)
    return "boom"


def test_one_failing_point_is_that_points_failure(tmp_path, boom):
    rep = run_sweep(boom, Grid.parse(["a=1,2,3,4", "b=0.5", "c=-1e-12"]), tmp_path / "f.zarr",
                    dps=20, engine="serial", progress=False, chunk=4)
    ds = rep.dataset
    assert ds["status"].values.ravel().tolist() == [0, 3, 1, 0]
    assert ds["message"].values.ravel()[1] == "ZeroDivisionError: a bug at a = 2"
    assert np.isnan(ds["value"].values.ravel()[1]) and ds["text"].values.ravel()[1] == ""
    good = _api_eps("4", "0.5", "-1e-12", 20)
    assert ds["text"].values.ravel()[3] == enclosing(good.value, good.error, 20)[0]
    assert issubclass(qs.NoSolutionError, RiemannTREError)


def test_default_chunk_does_not_depend_on_workers(tmp_path, monkeypatch):
    g = Grid.parse(["a=2:2000:50:log", "b=0.05:0.9:40", "c=0"])  # 2000 points
    assert eng.default_chunk(len(g)) == 64
    assert eng.default_chunk(10**4) == 313 and eng.default_chunk(10**7) == 4096
    small = Grid.parse(["a=2:20:30", "b=0.5", "c=0,1e-9"])  # 60 points, chunk 5
    path = tmp_path / "w.zarr"
    first = run_sweep("eps_S", small, path, dps=20, engine="serial", progress=False,
                      workers=2, chunk=5, max_chunks=4)
    assert first.computed == 4  # of 15 blocks of (2, 1, 2) points
    # resumed with another worker count and no chunk given: the store's own chunk is kept
    monkeypatch.setattr(eng.os, "cpu_count", lambda: 64)
    second = run_sweep("eps_S", small, path, dps=20, engine="serial", progress=False,
                       workers=1)
    assert (second.computed, second.skipped) == (11, 4)
    assert st.read_attrs(path)["chunk"] == 5
    # a new store: the default chunk is the same whatever the workers or the cores
    for w in (1, 3, None):
        p = tmp_path / f"n{w}.zarr"
        run_sweep("eps_S", small, p, dps=20, engine="serial", progress=False, workers=w,
                  max_chunks=0)
        assert st.read_attrs(p)["chunk"] == eng.default_chunk(len(small))


def test_refusal_names_the_field_that_differs(tmp_path):
    path = tmp_path / "o.zarr"
    g = Grid.parse(["a=10,20", "b=0.5", "c=0"])
    run_sweep("eps_S", g, path, dps=20, engine="serial", progress=False, chunk=1)
    with pytest.raises(ParameterError, match=r"chunk \(stored 1, asked 2\)"):
        run_sweep("eps_S", g, path, dps=20, engine="serial", progress=False, chunk=2)
    with pytest.raises(ParameterError, match=r"quantity \(stored eps_S, asked u_S\)"):
        run_sweep("u_S", g, path, dps=20, engine="serial", progress=False)
    with pytest.raises(ParameterError, match=r"grid \(stored .*a=10,20.*asked .*a=10,30"):
        run_sweep("eps_S", Grid.parse(["a=10,30", "b=0.5", "c=0"]), path, dps=20,
                  engine="serial", progress=False)
    assert st.differences(path, "eps_S", g, 20, 1) == []


def test_long_sweep_prints_an_estimate_first(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(eng, "ESTIMATE_POINTS", 30)
    g = Grid.parse(["a=2:200:10:log", "b=0.1,0.5", "c=0,1e-9"])  # 40 points
    rep = run_sweep("eps_S", g, tmp_path / "t.zarr", dps=30, engine="serial", progress=False)
    err = capsys.readouterr().err
    assert "riemann-tre sweep: 40 points to compute at about" in err and "1 worker process" in err
    assert rep.estimate is not None and rep.estimate["points"] == 40
    assert rep.estimate["cpu_seconds"] > 0 and rep.estimate["sample"] >= 4
    # a short sweep says nothing
    run_sweep("eps_S", Grid.parse(["a=2", "b=0.1", "c=0"]), tmp_path / "s.zarr", dps=30,
              engine="serial", progress=False)
    assert "points to compute" not in capsys.readouterr().err


def test_calibration_of_a_huge_grid_is_short():
    import time

    g = Grid.parse(["a=0.1:10000:1000:log", "b=0.005:0.995:1000", "c_norm=-1,0,1"])  # 3e6
    t0 = time.process_time()
    per, sample = eng.calibrate("eps_S", g, 50)
    assert time.process_time() - t0 < 5 and per > 0 and 4 <= sample <= 1024
    est = eng.estimate(per, sample, len(g), 8)
    assert est["wall_seconds"] == pytest.approx(est["cpu_seconds"] / 8)
    f7 = Grid.parse(["a=12.54", "b=0.06", "psi0=-3.14:3.14:2000", "v0=-1:1:2000"])
    per7, n7 = eng.calibrate("twist_psi", f7, 15)
    assert per7 > 0 and n7 >= 4


def test_cli_summary_counts_failures(tmp_path, boom, capsys):
    import argparse

    from riemann_tre.sweep.cli import run_sweep_command

    ns = argparse.Namespace(quantity=boom, grid=["a=1,2", "b=0.5", "c=-1e-12"],
                            store=str(tmp_path / "c.zarr"), dps=20, chunk=None, serial=True,
                            scheduler=None, workers=None, no_progress=True)
    out = run_sweep_command(ns)
    assert (out["ok"], out["failed"]) == (1, 1)
    assert "dashboard" not in capsys.readouterr().err

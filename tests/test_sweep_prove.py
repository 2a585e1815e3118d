"""Issue 21 (xarray part): proof campaigns from the command line, and the Dask engine from a plain
script.

``riemann-tre prove ... --workers N`` runs :func:`riemann_tre.sweep.campaign.prove_campaign`;
its leaves are compared with the serial branch and bound of :mod:`riemann_tre.certify.bnb` (an
independent loop) and its certificate is judged by :mod:`riemann_tre.judge`, the checker that
shares no code with the prover. A script that starts a local cluster at import time is refused
with the line to guard, before any worker starts.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest

from riemann_tre import ParameterError

distributed = pytest.importorskip("distributed")


def _leaves(cert: dict) -> list:
    return sorted((lf["chart"], sorted((k, tuple(v)) for k, v in lf["box"].items()))
                  for lf in cert["leaves"])


def test_cli_campaign_on_one_worker_has_the_serial_leaves_and_stands(tmp_path):
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.registry import build
    from riemann_tre.judge import check

    out = tmp_path / "h.cert.json"
    r = subprocess.run([sys.executable, "-m", "riemann_tre", "prove", "h_bound", "--region",
                        "a=10:20", "--workers", "1", "--out", str(out), "--no-progress"],
                       capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "h_bound: proved" in r.stdout and "on 1 local worker process)" in r.stdout
    assert "independent checker: certificate stands" in r.stdout
    cert = json.loads(out.read_text())
    serial = prove(build("h_bound", {"a": "10:20"})).certificate().data
    assert _leaves(cert) == _leaves(serial) and cert["verdict"] == "proved"
    assert check(cert).code == 0  # the independent checker, again, on the file


@pytest.fixture(scope="module")
def threads():
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as lc, distributed.Client(lc) as c:
        yield c


def test_campaign_exit_codes_follow_the_checker(tmp_path, threads, monkeypatch):
    import riemann_tre.judge as judge
    from riemann_tre.sweep.cli import campaign_report

    # a false statement: a certified counterexample, confirmed by the checker -> exit 1
    data, text, code = campaign_report("thm1_upper", out=str(tmp_path / "f.json"),
                                       progress=False, client=threads)
    assert (code, data["status"], data["checker"]["code"]) == (1, "fails", 0)
    assert "counterexample" in text and "a client's workers" in text

    # a proof the checker does not confirm -> exit 3 (the checker replaced by one that refuses)
    class Refused:
        code, lines = 3, ["leaf 0 does not stand"]

        def __str__(self) -> str:
            return "certificate does not stand"

    monkeypatch.setattr(judge, "check", lambda data: Refused())
    data, text, code = campaign_report("h_bound", {"a": "10:20"}, str(tmp_path / "p.json"),
                                       progress=False, client=threads)
    assert (code, data["status"]) == (3, "proved")
    assert "does not stand (leaf 0 does not stand)" in text


def test_cli_campaign_refusals_exit_2(tmp_path):
    r = subprocess.run([sys.executable, "-m", "riemann_tre", "prove", "h_bound", "--workers",
                        "0", "--no-progress"], capture_output=True, text=True, timeout=120,
                       cwd=tmp_path)
    assert r.returncode == 2, r.stderr[-2000:]
    assert r.stderr.strip().splitlines() == [
        "riemann-tre prove: argument --workers: --workers must be an integer in [1, 1024], got 0"]
    from riemann_tre.sweep.cli import campaign_report

    for args, why in [(("nope",), "unknown claim 'nope'"),
                      (("h_bound", ["a"]), "--region expects KEY=LO:HI"),
                      (("h_bound", None, None, 0), "--max-leaves must be in")]:
        with pytest.raises(ParameterError, match=why):
            campaign_report(*args, workers=1)  # refused before any cluster starts


UNGUARDED = """\
from riemann_tre.sweep import Grid, run_sweep

rep = run_sweep("eps_S", Grid.parse(["a=5,50", "b=0.06", "c=-1e-9"]), "s.zarr", dps=20,
                workers=1, progress=False)
print("computed", rep.computed)
"""
GUARDED = """\
from riemann_tre.sweep import Grid, run_sweep

if __name__ == "__main__":
    rep = run_sweep("eps_S", Grid.parse(["a=5,50", "b=0.06", "c=-1e-9"]), "s.zarr", dps=20,
                    workers=1, progress=False)
    print("computed", rep.computed)
"""


def _script(tmp_path, guarded: bool) -> subprocess.CompletedProcess:
    path = tmp_path / "script.py"
    path.write_text(GUARDED if guarded else UNGUARDED)
    return subprocess.run([sys.executable, str(path)], capture_output=True, text=True,
                          timeout=300, cwd=tmp_path)


def test_plain_script_without_the_guard_is_told_what_to_add(tmp_path):
    r = _script(tmp_path, guarded=False)
    assert r.returncode == 1
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("riemann_tre.core.errors.ParameterError: a local Dask cluster")
    assert "script.py, line 3," in last and "'if __name__ == \"__main__\":'" in last
    assert "Nanny failed" not in r.stderr and "computed" not in r.stdout  # before any worker


def test_guarded_script_is_not_refused(tmp_path, monkeypatch):
    # Each script run as __main__ in this process, with run_sweep replaced by the engine's
    # check before it starts a local cluster: the frames are the main module's, so the guard
    # is looked up as for a real script. (A cluster started from a guarded main module: the
    # CLI test above.)
    import types

    from riemann_tre.sweep.workers import check_main_guard

    def run_sweep(*args, **kw):
        check_main_guard()
        return types.SimpleNamespace(computed=0)

    for guarded, src in ((True, GUARDED), (False, UNGUARDED)):
        path = tmp_path / f"main_{guarded}.py"
        path.write_text(src)
        main = types.ModuleType("__main__")
        main.__file__ = str(path)
        monkeypatch.setitem(sys.modules, "__main__", main)
        monkeypatch.setattr("riemann_tre.sweep.run_sweep", run_sweep, raising=False)
        code = compile(src, str(path), "exec")
        if guarded:
            exec(code, vars(main))
        else:
            with pytest.raises(ParameterError, match="main_False.py, line 3,"):
                exec(code, vars(main))


def test_guard_found_in_the_source(tmp_path):
    from riemann_tre.sweep.workers import _guarded

    src = textwrap.dedent("""\
        import x                      # 1
        x.run()                       # 2
        def main():                   # 3
            x.run()                   # 4
        if __name__ == "__main__":    # 5
            main()                    # 6
            try:                      # 7
                x.run()               # 8
            finally:                  # 9
                pass                  # 10
        else:                         # 11
            x.run()                   # 12
        if "__main__" == __name__:    # 13
            x.run()                   # 14
        if __name__ != "__main__":    # 15
            x.run()                   # 16
        """)
    p = tmp_path / "m.py"
    p.write_text(src)
    assert [line for line in range(1, 17) if _guarded(str(p), line)] == [6, 7, 8, 9, 10, 14]
    assert _guarded(str(tmp_path / "missing.py"), 3)  # unreadable: no refusal on a guess

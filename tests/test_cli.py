"""The command line: JSON contract, tables, and one-line errors with exit status 2."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from riemann_tre.cli.main import main


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "riemann_tre", *args], capture_output=True,
                          text=True, timeout=300)


def test_F_json_contract(capsys):
    assert main(["F", "--a", "12.54", "--b", "0.06", "--c", "-0.001", "--u", "0.3", "--dps",
                 "40", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["dps"] == 40 and d["rigorous"] is True
    # psi-quadrature reference, tests/reference/reference_values.json (F, c = -1e-3, u = 0.3)
    assert d["value"].startswith("2.707514197390662849308423558688076895591")
    assert float(d["error"]) < 1e-40


def test_negative_values_after_options(capsys):
    assert main(["twist", "--a", "20", "--b", "0.5", "--c", "-1e-12", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["epsilon"].startswith("5.83217712202430901516")  # reference_values.json
    assert d["bounds"]["theorem1_upper"]["holds"] is False


@pytest.mark.parametrize("args,fragment", [
    (["F", "--a", "0", "--b", "0.5", "--c", "0", "--u", "0.5"], "a must be > 0"),
    (["F", "--a", "1", "--b", "0.5", "--u", "0.5"], "required: --c"),
    (["F", "--a", "1", "--b", "0.5", "--c", "2", "--u", "0.5"], "-b < c < a"),
    (["F", "--a", "1", "--b", "0.5", "--c", "0.1", "--u", "7"], "outside the real domain"),
    (["dphi", "--a", "1", "--b", "0.5", "--c", "-0.1", "--eps", "0.01"], "outside the domain"),
    (["body", "spoon"], "unknown body"),
    (["body", "--inertia", "1", "-2", "3"], "must be > 0"),
    (["F", "--a", "x", "--b", "0.5", "--c", "0", "--u", "0.5"], "expected a real number"),
    (["F", "--a", "1", "--b", "0.5", "--c", "0", "--u", "0.5", "--dps", "3"], "--dps must be"),
    (["twist", "--a", "1", "--b", "0.5", "--c", "0.4"], "no symmetric twist"),
    (["period", "--a", "1", "--b", "0.5", "--c", "0.1", "--radius", "0.01"], "--radius"),
])
def test_bad_input_is_one_line_on_stderr_with_status_2(capsys, args, fragment):
    assert main(args) == 2
    out = capsys.readouterr()
    assert out.out == ""
    lines = out.err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0]


def test_body_with_momentum(capsys):
    assert main(["body", "--inertia", "3", "2", "1", "--momentum", "0.1", "1.0", "0.3",
                 "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["regime"] == "rotating" and d["physical"] is True
    # Landau-Lifshitz period of this body and momentum (tests/reference/reference_values.json)
    assert d["period"].startswith("25.5199404073121449")


def test_check_command_runs_as_a_process(tmp_path):
    r = run("check", "--select", "fig8*", "--out", str(tmp_path), "--format", "json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert {c["id"] for c in d["claims"]} == {"fig8.decrease", "fig8.eps0", "fig8.eps_above_eps0"}
    assert (tmp_path / "report.json").exists() and (tmp_path / "report.md").exists()
    strict = run("check", "--select", "thm1.upper_bound", "--strict")
    assert strict.returncode == 3 and "FAILS" in strict.stdout


@pytest.mark.parametrize("args,key", [
    (["period", "--a", "12.54", "--b", "0.06", "--c", "0.001"], "agree_digits"),
    (["residue", "--a", "12.54", "--b", "0.06", "--c", "0"], "value"),
    (["monodromy", "--a", "12.54", "--b", "0.06", "--c", "0.001", "--loop", "u", "--radius",
      "0.3", "--dps", "15"], "difference"),
    (["flip", "--a", "2.92", "--b", "0.097", "--c", "1e-8"], "turns"),
    (["monster", "--a", "8.82", "--b", "0.078", "--c", "1e-3"], "region"),
])
def test_commands_give_their_keys(capsys, args, key):
    assert main([*args, "--json"]) == 0
    assert key in json.loads(capsys.readouterr().out)


def test_hbound_keys(capsys):
    assert main(["hbound", "--a", "12.54", "--b", "0.06", "--c", "-5e-7", "--u0", "0.5",
                 "--grid", "9", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    for k in ("max_h", "max_h1", "max_h2", "u_h", "M", "bound_h1", "bound_h2", "holds"):
        assert k in d
    assert d["M"].startswith("3.8791953")  # 2 sqrt2 ln(1 + sqrt2) + 2 ln 2

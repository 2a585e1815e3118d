"""The command line: JSON contract, tables, and one-line errors with exit status 2."""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction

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
    ref = Fraction("2.7075141973906628493084235586880768955908476858276")
    assert d["value"].startswith("2.707514197390662849308423558688076895591")
    # the decimal contract: the error covers the rounding of the printed 40 digits
    assert abs(Fraction(d["value"]) - ref) <= Fraction(d["error"]) < Fraction("1e-39")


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
    (["period", "--a", "1", "--b", "0.5", "--c", "0.1", "--radius", "0.01"], "radius 0.01"),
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


# --- negative values: argparse reads them (no hand-written joining of tokens) -----------------
def test_negative_components_of_omega(capsys):
    # Known answer: J = I * Omega = (-3, 2, -3); c = I_y sum J_k^2/I_k / |J|^2 - 1
    # = 2 (3 + 2 + 9)/22 - 1 = 3/11 (exact).
    assert main(["body", "--inertia", "3", "2", "1", "--omega", "-1", "1", "-3", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["c"].startswith("0.27272727272727272727")
    # Omega -> -Omega and a reflection Omega_x -> -Omega_x are symmetries of Euler's
    # equations: the same c and the same period (an identity, not a snapshot).
    assert main(["body", "--inertia", "3", "2", "1", "--omega", "1", "-1", "3", "--json"]) == 0
    e = json.loads(capsys.readouterr().out)
    assert main(["body", "--inertia", "3", "2", "1", "--omega", "1", "1", "-3", "--json"]) == 0
    f = json.loads(capsys.readouterr().out)
    assert d["c"] == e["c"] == f["c"] and d["period"] == e["period"] == f["period"]
    assert d["units"]["period"] == "s" and d["units"]["dphi"] == "rad"


@pytest.mark.parametrize("spelling", [["--c", "-1e-12"], ["--c=-1e-12"], ["--c", "-1E-12"],
                                      ["--c", "-0.000000000001"], ["--c", "-.000000000001"]])
def test_every_spelling_of_a_negative_c(capsys, spelling):
    assert main(["F", "--a", "20", "--b", "0.5", *spelling, "--u", "0.5", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert mpmath_equal(d["c"], "-1e-12")


def mpmath_equal(x: str, y: str) -> bool:
    from fractions import Fraction

    return Fraction(x) == Fraction(y)


def test_no_hand_written_argv_rewriting():
    import riemann_tre.cli.main as m

    assert not hasattr(m, "_join_negative_values")


# --- malformed numbers, limits: exit 2 and one line --------------------------------------------
BASE_F = ["F", "--a", "12.54", "--b", "0.06", "--c", "-0.001", "--u", "0.3"]


@pytest.mark.parametrize("args,fragment", [
    (["F", "--a", "1_000", "--b", "0.06", "--c", "0", "--u", "0.5"], "no '_'"),
    (["F", "--a", "１２", "--b", "0.06", "--c", "0", "--u", "0.5"], "ASCII digits"),
    (["F", "--a", "١٢", "--b", "0.06", "--c", "0", "--u", "0.5"], "ASCII digits"),  # Arabic-Indic
    (["F", "--a", "12", "--b", "0.06", "--c", "-1_0e-3", "--u", "0.5"], "no '_'"),
    (["F", "--a", "12", "--b", "0.06", "--c", "-inf", "--u", "0.5"], "finite"),
    (["F", "--a", "nan", "--b", "0.06", "--c", "0", "--u", "0.5"], "finite"),
    (["F", "--a", "12", "--b", "0.06", "--c", "0", "--u", "0x1"], "expected a real number"),
    (["F", "--a", "12", "--b", "1/0", "--c", "0", "--u", "0.5"], "non-zero denominator"),
    (["F", "--a", "1e1001", "--b", "0.06", "--c", "0", "--u", "0.5"], "exponent of at most"),
    (["F", "--a", "1" * 1200, "--b", "0.06", "--c", "0", "--u", "0.5"], "at most 1100"),
    ([*BASE_F, "--dps", "1001"], "[5, 1000]"),
    ([*BASE_F, "--dps", "4300"], "[5, 1000]"),
    ([*BASE_F, "--dps", "99999999999999999999"], "[5, 1000]"),
    ([*BASE_F, "--dps", "1_0"], "[5, 1000]"),
    ([*BASE_F, "--dps", "３０"], "[5, 1000]"),
    ([*BASE_F, "--dps", "30.0"], "[5, 1000]"),
    (["body", ""], "must not be empty"),
    (["body", "--inertia", "1e-99999999", "2", "3"], "exponent of at most 1000"),
    (["monodromy", "--a", "12.54", "--b", "0.06", "--c", "0.001", "--loop", "c", "--steps", "0"],
     "--steps must be an integer in [1, 256]"),
    (["monodromy", "--a", "12.54", "--b", "0.06", "--c", "0.001", "--loop", "c", "--steps",
      "-1"], "--steps must be an integer in [1, 256], got -1"),
    (["monodromy", "--a", "12.54", "--b", "0.06", "--c", "0.001", "--radius", "0.3", "--turns",
      "0"], "--turns must be an integer in [1, 10]"),
    (["monodromy", "--a", "12.54", "--b", "0.06", "--c", "0.001", "--radius", "0.3", "--turns",
      "1000"], "--turns must be an integer in [1, 10]"),
    (["hbound", "--a", "12.54", "--b", "0.06", "--c", "-5e-7", "--grid", "1000000"],
     "--grid must be an integer in [3, 500]"),
    (["check", "--select", "no-such-claim"], "matches no claim"),
    (["animate", "--frames", "100000"], "--frames must be an integer in [2, 600]"),
    (["F", "--a", "1", "--b", "0.5", "--c", "0", "--u", "0.5", "--unknown", "3"],
     "unrecognized arguments"),
    (["nonesuch"], "invalid choice"),
])
def test_malformed_input_is_one_line_with_status_2(capsys, args, fragment):
    assert main(args) == 2
    out = capsys.readouterr()
    assert out.out == ""
    lines = out.err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], out.err


@pytest.mark.parametrize("cmd", ["check", "figures", "animate"])
def test_out_into_a_folder_that_cannot_be_written(capsys, tmp_path, cmd):
    blocker = tmp_path / "file"
    blocker.write_text("")
    target = blocker / "sub"  # a folder below a regular file: cannot be created
    args = {"check": ["check", "--select", "table1.ab", "--out", str(target)],
            "figures": ["figures", "--select", "fig2", "--out", str(target)],
            "animate": ["animate", "--frames", "2", "--out", str(target / "a.gif")]}[cmd]
    assert main(args) == 2
    out = capsys.readouterr()
    assert out.out == "" and len(out.err.strip().splitlines()) == 1
    assert "cannot write" in out.err and not target.exists()


def test_u_next_to_one_is_computed_or_refused_in_one_line(capsys):
    # 1 - u = 1e-50: F(u) ~ c (1 - u)^(1/2) is tiny; computing it must not crash.
    u = "0." + "9" * 50
    code = main(["F", "--a", "12.54", "--b", "0.06", "--c", "-0.001", "--u", u, "--json"])
    out = capsys.readouterr()
    assert code in (0, 2) and "Traceback" not in out.err
    if code == 2:
        assert "--dps" in out.err and out.out == ""


def test_version_and_help(capsys):
    from riemann_tre.cli.main import _version

    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"riemann-tre {_version()}"
    assert main(["F", "--help"]) == 0
    assert "--dps" in capsys.readouterr().out


def test_every_option_has_help():
    import argparse

    from riemann_tre.cli.main import build_parser

    parser = build_parser()
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    assert len(sub.choices) >= 13
    for name, sp in sub.choices.items():
        for action in sp._actions:
            assert action.help, f"riemann-tre {name} {action.option_strings or action.dest}"
    for opt, (lo, hi) in __import__("riemann_tre.cli.options").cli.options.LIMITS.items():
        helps = [a.help for sp in sub.choices.values() for a in sp._actions
                 if opt in a.option_strings
                 and getattr(a.type, "__name__", "") == opt.lstrip("-")]  # the bounded ints
        assert helps and all(f"[{lo}, {hi}]" in h for h in helps), opt


# --- what the JSON output carries --------------------------------------------------------------
ABC_CASES = [
    ["F", "--a", "12.54", "--b", "0.06", "--c", "-0.001", "--u", "0.3"],
    ["dphi", "--a", "12.54", "--b", "0.06", "--c", "-0.001", "--eps", "0.3"],
    ["twist", "--a", "12.54", "--b", "0.06", "--c", "-0.001"],
    ["flip", "--a", "2.92", "--b", "0.097", "--c", "1e-8"],
    ["monster", "--a", "8.82", "--b", "0.078", "--c", "1e-3"],
    ["period", "--a", "12.54", "--b", "0.06", "--c", "0.001"],
    ["residue", "--a", "12.54", "--b", "0.06", "--at", "inf"],
    ["monodromy", "--a", "12.54", "--b", "0.06", "--c", "0.001", "--radius", "0.3"],
    ["hbound", "--a", "12.54", "--b", "0.06", "--c", "-5e-7", "--grid", "5"],
]


@pytest.mark.parametrize("args", ABC_CASES, ids=[a[0] for a in ABC_CASES])
def test_a_b_c_are_echoed_in_every_json_output(capsys, args):
    assert main([*args, "--dps", "15", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    typed = dict(zip(args[1::2], args[2::2]))
    assert (d["a"], d["b"], d["c"]) == (typed["--a"], typed["--b"], typed.get("--c", "0"))


def test_units_and_the_twist_error_are_shown(capsys):
    assert main(["twist", "--a", "20", "--b", "0.5", "--c", "-1e-12"]) == 0
    text = capsys.readouterr().out
    assert "rad" in text.splitlines()[0] and text.splitlines()[1].startswith("epsilon_error")
    assert main(["flip", "--a", "2.92", "--b", "0.097", "--c", "1e-8", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["units"]["dphi"] == "rad" and "ln(4b/c)" in d["approx_formula"]


def test_hbound_computes_at_the_dps_asked(capsys):
    assert main(["hbound", "--a", "12.54", "--b", "0.06", "--c", "-5e-7", "--grid", "5",
                 "--dps", "40", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["dps"] == 40  # was clamped to 30


def _without_annotations(monkeypatch):
    """The library alone: no plug-in of the group ``riemann_tre.annotations`` is found."""
    import importlib.metadata as md

    import riemann_tre.effects.annotations as ann

    real = md.entry_points
    monkeypatch.setattr(md, "entry_points",
                        lambda **kw: [] if kw.get("group") == ann.GROUP else real(**kw))
    return real


def test_twist_bounds_come_from_the_paper_plugin(capsys, monkeypatch):
    from riemann_tre.effects.annotations import GROUP

    argv = ["twist", "--a", "20", "--b", "0.5", "--c", "-1e-12", "--json"]
    assert main(argv) == 0
    with_plugin = json.loads(capsys.readouterr().out)
    real = _without_annotations(monkeypatch)
    assert main(argv) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["bounds"] == {}  # without the plug-in the library prints no printed bound
    assert with_plugin["bounds"] != {}
    assert {k: v for k, v in with_plugin.items() if k != "bounds"} == \
        {k: v for k, v in d.items() if k != "bounds"}  # the rest is the same
    eps = {e.name: e.value for e in real(group=GROUP)}
    assert eps["twist"] == "paper_checks.cli:twist_annotation"


@pytest.mark.parametrize("cmd,c", [("flip", "1e-8"), ("monster", "1e-6"), ("monster", "-1e-6")])
def test_approximations_come_from_the_paper_plugin(capsys, monkeypatch, cmd, c):
    argv = [cmd, "--a", "8.82", "--b", "0.078", "--c", c, "--json"]
    assert main(argv) == 0
    with_plugin = json.loads(capsys.readouterr().out)
    assert "approx" in with_plugin and "approx_formula" in with_plugin
    assert with_plugin["units"]["approx"] == "rad"
    _without_annotations(monkeypatch)
    assert main(argv) == 0
    d = json.loads(capsys.readouterr().out)
    assert "approx" not in d and "approx_formula" not in d and "approx" not in d["units"]
    hidden = {"approx", "approx_error", "approx_formula"}
    assert Fraction(with_plugin["approx_error"]) > 0 and with_plugin["units"]["approx_error"] \
        == "rad"
    assert {k: v for k, v in with_plugin.items() if k not in hidden | {"units"}} == \
        {k: v for k, v in d.items() if k != "units"}
    assert main(argv[:-1]) == 0
    assert "approx" not in capsys.readouterr().out


# --- the registry and its plug-ins -------------------------------------------------------------
def test_registry_imports_no_command_module_and_the_library_not_the_paper():
    import ast
    import pathlib

    code = ("import sys, riemann_tre.cli.registry, riemann_tre.cli.commands; "
            "print(sorted(m for m in sys.modules if m.startswith(('riemann_tre.cli.main', "
            "'paper_checks'))))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "[]", r.stdout + r.stderr
    root = pathlib.Path(__file__).parents[1] / "riemann_tre"
    for f in root.rglob("*.py"):
        for node in ast.walk(ast.parse(f.read_text())):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            assert not any(n.split(".")[0] == "paper_checks" for n in names), f


def test_check_and_figures_are_plugins():
    from riemann_tre.cli.main import commands

    reg = commands()
    assert reg["check"].source == reg["figures"].source == "paper_checks.cli"
    assert reg["F"].source == "riemann_tre.cli.commands"


def test_plugin_loading_is_checked(monkeypatch):
    import riemann_tre.cli.registry as registry
    from riemann_tre.cli.registry import Command, CommandRegistry, Output

    class EP:
        def __init__(self, name, obj):
            self.name, self.value, self.obj = name, f"x:{name}", obj

        def load(self):
            return self.obj

    hello = Command("hello", "say hello", lambda sp: None,
                    lambda ns: Output({"hello": 1}, "hello"), source="x")
    reg = CommandRegistry()
    monkeypatch.setattr(registry, "entry_points", lambda group: [EP("hello", hello)])
    assert reg.load_plugins() == ["hello"] and reg["hello"] is hello
    assert reg.load_plugins() == []  # loaded once
    with pytest.raises(ValueError, match="duplicate"):
        reg.add(hello)
    monkeypatch.setattr(registry, "entry_points", lambda group: [EP("bad", object())])
    with pytest.raises(TypeError, match="not a riemann_tre.cli.registry.Command"):
        CommandRegistry().load_plugins()
    monkeypatch.setattr(registry, "entry_points", lambda group: [EP("other", hello)])
    with pytest.raises(ValueError, match="names command 'hello'"):
        CommandRegistry().load_plugins()


def test_check_says_which_claims_ignore_dps(capsys):
    from paper_checks.cli import uses_dps

    def exact(dps):
        return 1

    def numeric(dps):
        return dps + 1

    def nested(dps):
        return (lambda: dps)()

    assert not uses_dps(exact) and uses_dps(numeric) and uses_dps(nested)
    assert main(["check", "--select", "table1.ab", "--dps", "20", "--no-progress"]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert first.startswith("--dps 20 is passed to each claim; 1 of 1") and "table1.ab" in first


def test_no_command_is_one_line(capsys):
    assert main([]) == 2
    out = capsys.readouterr()
    assert out.out == "" and len(out.err.strip().splitlines()) == 1
    assert "a COMMAND is required" in out.err and "twist" in out.err


# --- one front door: the CLI prints what the API returns (issue 23) ------------------------------
# Each command asks riemann_tre.api for one object and renders it. These tests ask the API the
# same question and compare the numbers and their digits: the API's own printed form
# (core.result.enclosing, what str(Result) and the HTML tables print) against the JSON of the
# command. Not a known-answer test: the known answers of these numbers are in
# tests/test_api.py, test_periods.py, ... (quadrature, closed forms, PARI/GP); this one fails
# when the two doors choose differently (a route, a radius, a default, the digits printed).
RACKET = ("12.54", "0.06")


def _cli(capsys, *argv: str) -> dict:
    assert main([*argv, "--dps", "15", "--json"]) == 0
    return json.loads(capsys.readouterr().out)


@pytest.fixture
def rendered(monkeypatch):
    """The objects the commands hand to their renderers, in order (so that a costly command
    is computed once: its object is compared with the API's question instead of recomputed)."""
    from riemann_tre.cli import render

    seen: list = []
    real, real_c = render.render, render.c_loop
    monkeypatch.setattr(render, "render", lambda obj, *a, **k: seen.append(obj) or real(
        obj, *a, **k))
    monkeypatch.setattr(render, "c_loop", lambda obj, *a, **k: seen.append(obj) or real_c(
        obj, *a, **k))
    return seen


def _printed(r) -> tuple:
    """The API's printed value and error of a Result (str(Result) prints the same)."""
    from riemann_tre.core.result import enclosing, enclosing_string

    text, err = enclosing_string(r.value, r.error, r.dps)
    assert str(r).startswith(f"{text} (+/- {err}")
    return enclosing(r.value, r.error, r.dps)


RACKET_ARGS = ("--a", "12.54", "--b", "0.06")


def test_cli_and_api_period_and_check(capsys, rendered):
    from riemann_tre import Surface
    from riemann_tre.api.surface import PERIOD_ROUTES

    s = Surface(*RACKET, "0.001")
    d = _cli(capsys, "period", *RACKET_ARGS, "--c", "0.001")
    per = s.checked_period("delta", dps=15)  # computed again: the same numbers
    assert (d["value"], d["error"]) == _printed(per.value)
    assert (d["check"], d["check_error"]) == _printed(per.check)
    assert (d["radius"], d["agree_digits"], d["consistent"]) == (
        per.radius, per.agreement.digits, per.agreement.consistent)
    d = _cli(capsys, "period", *RACKET_ARGS, "--c", "0.001", "--cycle", "delta-tilde")
    got = rendered[-1]  # the command's object: the routes and radius of the API's defaults
    assert (got.cycle, got.radius, got.dps) == ("delta-tilde", s.default_radius("delta-tilde"),
                                               15)
    assert (got.route, got.check_route) == PERIOD_ROUTES["delta-tilde"]
    assert (d["value"], d["error"], d["check"]) == (*_printed(got.value), _printed(got.check)[0])
    d = _cli(capsys, "period", *RACKET_ARGS, "--c", "-1e-30", "--cycle", "basis")
    pb = Surface(*RACKET, "-1e-30").basis(dps=15)
    assert d["value"]["sigma"] == _printed(pb.sigma.value)[0]
    assert d["check"] == {"sigma_by_duplication": _printed(pb.sigma.check)[0]}
    assert d["agree_digits"] == pb.sigma.agreement.digits == 15


def test_cli_and_api_residue_and_monodromy(capsys, rendered):
    from riemann_tre import Surface
    from riemann_tre.api.surface import C_LOOP_STEPS

    d = _cli(capsys, "residue", *RACKET_ARGS, "--at", "inf")
    res = Surface(*RACKET).residue("inf", dps=15)
    assert (d["value"], d["error"], d["exact"]) == (*_printed(res.value), res.exact)
    for radius, turns in (("0.3", "1"), ("0.05", "1")):  # outside and inside |beta| = 1/6
        d = _cli(capsys, "monodromy", *RACKET_ARGS, "--c", "0.01", "--radius", radius,
                 "--turns", turns)
        c = rendered[-1]
        assert (c.radius, c.turns, c.jump.dps) == (radius, int(turns), 15)
        assert (d["jump"], d["error"]) == _printed(c.jump)
        for key in ("period", "closed_form", "difference", "log_return"):
            r = getattr(c, key)
            assert (key in d) == (r is not None)
            if r is not None:
                assert (d[key], d[f"{key}_error"]) == _printed(r)
    assert C_LOOP_STEPS == 12  # one default for both doors (the CLI's was 8)
    d = _cli(capsys, "monodromy", *RACKET_ARGS, "--c", "0.01", "--loop", "c", "--steps", "1")
    cl = rendered[-1]
    assert (cl.steps, d["matrix"], d["predicted"]) == (1, cl.matrix, cl.predicted)


def test_cli_and_api_effects(capsys):
    from riemann_tre import Surface

    d = _cli(capsys, "twist", "--a", "20", "--b", "0.5", "--c", "-1e-12")
    tw = Surface("20", "0.5", "-1e-12").twist(dps=15)
    assert (d["epsilon"], d["epsilon_error"]) == _printed(tw.epsilon)
    assert (d["u"], d["u_error"], d["region"]) == (*_printed(tw.u), tw.region)
    assert {k: v["holds"] for k, v in d["bounds"].items()} == {
        k: b.holds for k, b in tw.bounds.items()}
    d = _cli(capsys, "flip", "--a", "2.92", "--b", "0.097", "--c", "1e-8")
    fl = Surface("2.92", "0.097", "1e-8").flip(dps=15)
    assert (d["dphi"], d["error"]) == _printed(fl.precession)
    assert (d["turns"], d["turns_error"]) == _printed(fl.turns)
    assert (d["L"], d["L_error"]) == _printed(fl.log_constant)
    assert d["approx"] == _printed(fl.annotation.approx)[0]
    d = _cli(capsys, "monster", "--a", "8.82", "--b", "0.078", "--c", "1e-3")
    mf = Surface("8.82", "0.078", "1e-3").monster(dps=15)
    assert (d["epsilon"], d["error"], d["region"]) == (*_printed(mf.epsilon), mf.region)


def test_cli_and_api_numbers_hbound_and_body(capsys, rendered):
    from riemann_tre import Body, Surface
    from riemann_tre.api.surface import SCAN_GRID
    from riemann_tre.core.result import fraction_enclosing

    s = Surface(*RACKET, "-0.001")
    d = _cli(capsys, "F", *RACKET_ARGS, "--c", "-0.001", "--u", "0.3")
    assert (d["value"], d["error"]) == _printed(s.F("0.3", dps=15))
    d = _cli(capsys, "dphi", *RACKET_ARGS, "--c", "-0.001", "--eps", "0.3")
    assert (d["value"], d["error"]) == _printed(s.delta_phi("0.3", dps=15))
    d = _cli(capsys, "hbound", *RACKET_ARGS, "--c", "-5e-7", "--grid", "3")
    hb = rendered[-1]
    assert (hb.u0, hb.dps, hb.scan.params.c_in) == ("0.5", 15, "-5e-7")
    for w in ("h", "h1", "h2"):
        assert (d[f"max_{w}"], d[f"max_{w}_error"]) == _printed(hb.sups[w])
        assert d[f"u_{w}"] == _printed(hb.locations[w])[0]
    assert (d["M"], d["holds"]) == (_printed(hb.M)[0], hb.holds)
    assert SCAN_GRID == 33 and f"default {SCAN_GRID}" in _help("hbound")
    d = _cli(capsys, "body", "--inertia", "3", "2", "1", "--momentum", "0.1", "1.0", "0.3")
    b = Body(("3", "2", "1"), momentum=("0.1", "1.0", "0.3"))
    assert (d["c"], d["c_error"]) == fraction_enclosing(b.c, 15)
    assert d["regime"] == b.regime
    assert (d["period"], d["period_error"]) == _printed(b.period(dps=15).T)


def _help(cmd: str) -> str:
    from riemann_tre.cli.main import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return sub.choices[cmd].format_help()  # type: ignore[union-attr]


def test_markdown_is_the_table(capsys):
    argv = ["F", "--a", "12.54", "--b", "0.06", "--c", "-0.001", "--u", "0.3", "--dps", "15"]
    assert main(argv) == 0
    rows = [line.split(None, 1) for line in capsys.readouterr().out.splitlines()]
    assert main([*argv, "--markdown"]) == 0
    md = capsys.readouterr().out.splitlines()
    assert md[:2] == ["| quantity | value |", "|---|---|"]
    assert [line.strip("| ").split(" | ") for line in md[2:]] == [[k, v] for k, v in rows]
    assert main([*argv, "--markdown", "--json"]) == 2  # one format at a time


def test_the_command_modules_import_no_mathematics():
    """What the import-linter contract says, checked where the tests run: no command module
    imports a mathematics layer (imports inside functions included)."""
    import ast
    from pathlib import Path

    import riemann_tre.cli

    forbidden = ("geometry", "integrals", "symbolic", "mechanics", "hfunction", "effects")
    for path in Path(riemann_tre.cli.__file__).parent.glob("*.py"):
        if path.name == "figures.py":  # animate: the named bodies of mechanics (see pyproject)
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            for name in names:
                parts = name.split(".")
                assert not (parts[0] == "riemann_tre" and len(parts) > 1
                            and parts[1] in forbidden), (path.name, name)

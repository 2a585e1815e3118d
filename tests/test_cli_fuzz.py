"""Hypothesis over the command line: generated invocations of every command.

Each invocation runs in-process through ``main(argv)`` under a wall-clock guard (SIGALRM) and
must end with status 0 or 2; with 2, exactly one line on stderr and nothing on stdout (no
partial output); never a traceback; with ``--json`` and status 0, one JSON object. The
invocations mix valid values (small ``--dps``, parameters inside their domains, near their
ends), boundary values, huge and tiny numbers, malformed numbers of every kind (``1_000``,
Unicode digits, ``inf``, hexadecimal, empty text), missing and unknown options.

The default suite runs :data:`FAST_EXAMPLES` invocations; the ``slow`` test runs
:data:`SLOW_EXAMPLES` more (``pytest -m slow tests/test_cli_fuzz.py``, or with
``RIEMANN_TRE_SLOW=1``). The heavy commands (``check``, ``figures``, ``animate``) are given at
least one invalid value, or a cheap selection, so that an invocation stays short.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import signal
from collections.abc import Iterator

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from riemann_tre.cli.main import main

FAST_EXAMPLES = 150
SLOW_EXAMPLES = 2200
#: Seconds one invocation may take (the largest valid work at the generated --dps is a few s).
TIME_LIMIT = 60


class Hang(Exception):
    """An invocation exceeded :data:`TIME_LIMIT`."""


@contextlib.contextmanager
def time_limit(seconds: int) -> Iterator[None]:
    def on_alarm(signum: int, frame: object) -> None:
        raise Hang(f"no result within {seconds} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def run(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with time_limit(TIME_LIMIT), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


# --- values ----------------------------------------------------------------------------------
MALFORMED = ["1_000", "1__0", "_1", "３", "１２.５", "١٢", "۴", "०.५", "inf", "-inf", "nan",
             "Infinity", "", " ", "-", "+", ".", "e5", "1e", "1e+", "1.2.3", "0x1F", "1j",
             "1,5", "--", "1/0", "1e1001", "-1e-1001", "1e99999999", "9" * 1200, "١e5",
             "1e-99999999", "0b101", "1.0.", "½", "²", "𝟙", "1 2", "a", "NaN", "-nan"]
BOUNDARY = ["0", "-0", "1", "-1", "1e-1000", "-1e-1000", "1e1000", "-1e1000", "0.5", "1e-30",
            "-1e-30", "0." + "9" * 50, "1." + "0" * 40 + "1", "3/4", "+.5", "1e-300"]
#: Integers for the work parameters: small valid ones and every kind of refused one (the
#: largest valid values are left out: they are allowed, and take long by design).
INTS = ["0", "-1", "1", "2", "3", "11", "257", "501", "601", "2001", "1000000",
        "99999999999999999999", "1_0", "３", "1.5", "", "-0", "+2", "1e3", "0x10"]
DPS = ["4", "5", "6", "10", "15", "20", "1001", "4300", "99999999999999999999", "1_0", "３０",
       "-5", "30.0", "", "1e3", "x"]


def decimal(lo_exp: int, hi_exp: int, signed: bool = False) -> st.SearchStrategy[str]:
    mant = st.integers(1, 9999)
    exp = st.integers(lo_exp, hi_exp)
    sign = st.sampled_from(["", "-"]) if signed else st.just("")
    return st.builds(lambda s, m, e: f"{s}{m}e{e - 3}", sign, mant, exp)


a_val = st.one_of(decimal(-1, 2), st.sampled_from(["12.54", "2.92", "8.82", "20"]))
b_val = st.one_of(st.builds(lambda m: f"0.{m:04d}", st.integers(1, 9999)),
                  st.sampled_from(["0.06", "0.5", "0.097", "0.078"]))
c_val = st.one_of(decimal(-30, 0, signed=True), st.sampled_from(["0", "-0.001", "1e-8",
                                                                  "0.001", "-1e-12"]))
unit_val = st.one_of(st.builds(lambda m: f"0.{m:04d}", st.integers(0, 9999)),
                     st.sampled_from(["0", "1", "0." + "9" * 50, "1e-20", "0.5"]))
eps_val = st.one_of(unit_val, st.sampled_from(["1.5707963267948966", "1.5707963", "3"]))


def num(valid: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    """Mostly valid, sometimes boundary, sometimes malformed."""
    return st.one_of(valid, valid, valid, st.sampled_from(BOUNDARY), st.sampled_from(MALFORMED))


def integer(valid: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    return st.one_of(valid, valid, st.sampled_from(INTS))


# --- invocations -----------------------------------------------------------------------------
ABC = {"--a": a_val, "--b": b_val, "--c": c_val}
SPEC: dict[str, dict[str, st.SearchStrategy[str]]] = {
    "F": {**ABC, "--u": unit_val},
    "dphi": {**ABC, "--eps": eps_val},
    "twist": ABC,
    "flip": ABC,
    "monster": ABC,
    "hbound": {**ABC, "--u0": unit_val, "--grid": st.sampled_from(["3", "5", "7"])},
    "period": {**ABC, "--cycle": st.sampled_from(["delta", "delta-tilde", "basis", "sigma"]),
               "--radius": unit_val},
    "residue": {**ABC, "--at": st.sampled_from(["0", "inf", "1"])},
    "monodromy": {**ABC, "--loop": st.sampled_from(["u", "c", "v"]), "--radius": unit_val,
                  "--turns": st.sampled_from(["1", "2"]), "--steps": st.sampled_from(["1", "2",
                                                                                      "4"])},
    "body": {"--inertia": st.just("3"), "--momentum": st.just("3"), "--omega": st.just("3")},
}
INT_OPTIONS = {"--grid", "--turns", "--steps", "--frames", "--fps", "--dpi"}
CHOICE_OPTIONS = {"--cycle", "--at", "--loop", "--format"}
SMALL_DPS = st.sampled_from(["5", "8", "10", "15"])


@st.composite
def computing(draw: st.DrawFn) -> list[str]:
    """An invocation of a computing command (valid or not)."""
    cmd = draw(st.sampled_from(sorted(SPEC)))
    argv = [cmd]
    if cmd == "body":
        if draw(st.booleans()):
            argv.append(draw(st.sampled_from(["racket", "Wing Nut", "skate", "", "spoon",
                                              "３", "-1"])))
        if draw(st.booleans()) or len(argv) == 1:
            argv += ["--inertia", *draw(st.lists(num(decimal(-3, 3)), min_size=3, max_size=3))]
        which = draw(st.sampled_from([None, "--momentum", "--omega"]))
        if which:
            argv += [which, *draw(st.lists(num(decimal(-3, 1, signed=True)), min_size=2,
                                           max_size=4))]
    else:
        for opt, valid in SPEC[cmd].items():
            if draw(st.integers(0, 9)) == 0:
                continue  # a missing option (required or not)
            if opt in INT_OPTIONS:
                val = draw(integer(valid))
            elif opt in CHOICE_OPTIONS:
                val = draw(valid)
            else:
                val = draw(num(valid))
            argv += [f"{opt}={val}"] if draw(st.integers(0, 4)) == 0 else [opt, val]
    return argv


@st.composite
def heavy(draw: st.DrawFn) -> list[str]:
    """``check``, ``figures``, ``animate``: a cheap selection or at least one invalid value."""
    cmd = draw(st.sampled_from(["check", "figures", "animate"]))
    tmp = draw(st.sampled_from(["{tmp}/out", "{tmp}/file/below", "/proc/no/such/dir"]))
    if cmd == "check":
        argv = ["check", "--select", draw(st.sampled_from(
            ["table1.ab", "table1.*", "captions.wingnut_b", "no.such", "", "[", "*nothing*"])),
            "--no-progress"]
        if draw(st.booleans()):
            argv += ["--format", draw(st.sampled_from(["table", "json", "md", "html"]))]
        if draw(st.booleans()):
            argv += ["--out", tmp]
        if draw(st.booleans()):
            argv.append("--strict")
        return argv
    if cmd == "figures":
        bad = draw(st.sampled_from(["select", "dpi", "format", "out"]))
        unwritable = draw(st.sampled_from(["{tmp}/file/below", "/proc/no/such/dir"]))
        argv = ["figures", "--out", unwritable]
        argv += ["--select", draw(st.sampled_from(["fig1", "fig2,nope", ",", "FIG2"]))
                 if bad == "select" else "fig2"]
        if bad == "dpi":
            argv += ["--dpi", draw(st.sampled_from(["0", "9", "1201", "1_00", "３00", "-5"]))]
        if bad == "format":
            argv += ["--format", draw(st.sampled_from(["gif", "jpg", ""]))]
        return argv
    bad = draw(st.sampled_from(["frames", "fps", "body", "c", "out"]))
    argv = ["animate", "--out", draw(st.sampled_from(["{tmp}/file/below",
                                                      "/proc/no/such/dir"])) + "/a.gif"]
    if bad == "frames":
        argv += ["--frames", draw(st.sampled_from(["0", "1", "601", "1e3", "-2", "１０"]))]
    if bad == "fps":
        argv += ["--fps", draw(st.sampled_from(["0", "101", "2.5", "_1"]))]
    if bad == "body":
        argv += ["--body", draw(st.sampled_from(["spoon", "", "   ", "racket2"]))]
    if bad == "c":
        argv += ["--c", draw(st.sampled_from(MALFORMED))]
    return argv


@st.composite
def invocation(draw: st.DrawFn) -> list[str]:
    argv = draw(st.one_of(computing(), computing(), computing(), heavy()))
    if draw(st.integers(0, 5)) == 0:
        argv += ["--dps", draw(st.sampled_from(DPS))]
    else:
        argv += ["--dps", draw(SMALL_DPS)]
    if draw(st.booleans()):
        argv.append("--json")
    extra = draw(st.integers(0, 19))
    if extra == 0:
        argv.append(draw(st.sampled_from(["--bogus", "--a", "-x", "extra", "--dps", "--json=1",
                                          "--help"])))
    elif extra == 1:
        argv = [draw(st.sampled_from(["", "nonesuch", "f", "--version", "-h", "CHECK"])),
                *argv[1:]]
    elif extra == 2 and argv[0] in SPEC:  # truncated (not the heavy commands: bare
        argv = argv[: draw(st.integers(0, len(argv)))]  # `check` runs the whole report)
    return argv


def check_invocation(argv: list[str], tmp: str) -> None:
    argv = [a.replace("{tmp}", tmp) for a in argv]
    code, out, err = run(argv)
    strict = argv[:1] == ["check"] and "--strict" in argv
    assert code in ((0, 2, 3) if strict else (0, 2)), (argv, code, err)  # 3: a claim fails
    assert "Traceback" not in err and "Traceback" not in out, (argv, err)
    if code == 2:
        assert out == "", (argv, out)  # no partial output
        lines = err.strip().splitlines()
        assert len(lines) == 1 or argv[:1] in ([], [""]) or "help" in err, (argv, err)
    else:
        assert out.strip(), argv
        if "--json" in argv and not {"--help", "-h", "--version"} & set(argv):
            json.loads(out)


@pytest.fixture(scope="module")
def workdir(tmp_path_factory: pytest.TempPathFactory) -> str:
    d = tmp_path_factory.mktemp("fuzz")
    (d / "file").write_text("a file, so that file/below cannot be a folder")
    return str(d)


def _run_slow(config: pytest.Config) -> bool:
    return "slow" in (config.getoption("markexpr") or "") or bool(
        os.environ.get("RIEMANN_TRE_SLOW"))


@settings(max_examples=FAST_EXAMPLES, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                 HealthCheck.function_scoped_fixture])
@given(argv=invocation())
def test_cli_survives_generated_input(workdir: str, argv: list[str]) -> None:
    check_invocation(argv, workdir)


@pytest.mark.slow
def test_cli_survives_thousands_of_generated_inputs(workdir: str,
                                                    request: pytest.FixtureRequest) -> None:
    if not _run_slow(request.config):
        pytest.skip("the long fuzz run: pytest -m slow tests/test_cli_fuzz.py "
                    "(or RIEMANN_TRE_SLOW=1)")
    seen = []

    @settings(max_examples=SLOW_EXAMPLES, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(argv=invocation())
    def inner(argv: list[str]) -> None:
        seen.append(argv)
        check_invocation(argv, workdir)

    inner()
    assert len(seen) >= 2000
    assert {a[0] for a in seen if a} >= {*SPEC, "check", "figures", "animate"}


@pytest.mark.parametrize("c", ["-1e-30", "1e-30", "-1e-1000", "1e-1000", "-3e-25"])
def test_period_basis_at_tiny_c_computes(workdir: str, c: str) -> None:
    """The generator once left these out (the path check took 7-60 s, then refused): now the
    sigma period is checked by Carlson's duplication below |beta| = 1e-12, and the two
    routes agree to every digit printed."""
    argv = ["period", "--a", "12.54", "--b", "0.06", "--c", c, "--cycle", "basis",
            "--dps", "15", "--json"]
    check_invocation(argv, workdir)
    code, out, _ = run(argv)
    got = json.loads(out)
    assert code == 0 and got["agree_digits"] == 15
    assert got["check"]["sigma_by_duplication"] == got["value"]["sigma"]


def test_the_generator_reaches_every_command_and_malformed_kind() -> None:
    # The strategy itself: every command and the malformed spellings are generated.
    from hypothesis import find

    for cmd in (*SPEC, "check", "figures", "animate"):
        find(invocation(), lambda a, c=cmd: bool(a) and a[0] == c)
    for bad in ("1_000", "３", "١٢", "inf"):
        find(invocation(), lambda a, b=bad: b in a, settings=settings(max_examples=5000))

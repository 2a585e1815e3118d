"""The decimal contract of issue 20 (part 2), command by command: every (value, error) pair a
``riemann-tre`` command prints encloses the true value, ``|printed - true| <= printed error``,
the rounding of the printed decimal included, and every printed decimal that is not an echo of
the input, a location or a diagnostic comes with an error.

``true`` is the same quantity recomputed through the Python API at ``dps + 20`` digits (not
``2 dps + 20``: the slow commands would not fit the time of the test), with that reference's
own error added to the allowance. The inputs cover both signs of ``c`` and the edges
``u -> 1``, ``u -> |beta|``, ``eps -> pi/2``, ``c -> -b``, ``c -> 0``.

The regular test runs a small derandomized sample. ``python tests/test_decimal_contract.py
--n 10000 [--workers 2]`` (or ``pytest -m slow``, 10^4 inputs) draws a fresh sample and prints
the number of inputs, of refused inputs, of pairs checked and of printed values outside their
printed errors (the target is 0).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import sys
import time
from collections.abc import Callable, Iterator
from fractions import Fraction
from typing import Any

import mpmath
import pytest
from hypothesis import HealthCheck, given, seed, settings
from hypothesis import strategies as st

from riemann_tre.cli.main import main

#: The commands whose main value's error is the key ``error``.
MAIN_ERROR = {"flip": "dphi", "monster": "epsilon", "monodromy": "jump"}
#: Printed decimals that need no error: echoes of the input, locations, diagnostics.
NO_ERROR = {"a", "b", "c", "u", "u0", "radius", "residual", "max_step", "u_h", "u_h1", "u_h2",
            "exact", "name", "eps", "quantity", "method", "region", "regime", "cycle",
            "loop", "at", "sheet", "branch", "where_h", "where_h1", "where_h2", "statement",
            "approx_formula"}
FAST = ["F", "dphi", "twist", "flip", "monster", "period", "body"]
SLOW = ["period-basis", "residue", "monodromy", "hbound"]


# --------------------------------------------------------------------------------------------
# Inputs
# --------------------------------------------------------------------------------------------
def _dec(q: Fraction, digits: int = 60) -> str:
    """A rational as a decimal string with ``digits`` significant digits (exact when short)."""
    if q.denominator == 1 or len(str(q)) < 40:
        return f"{q.numerator}/{q.denominator}" if q.denominator != 1 else str(q.numerator)
    with mpmath.workdps(digits + 10):
        return mpmath.nstr(mpmath.mpf(q.numerator) / q.denominator, digits)


@st.composite
def curves(draw: Any, sign: int | None = None) -> tuple[Fraction, Fraction, Fraction]:
    """``(a, b, c)`` with ``-b < c < a``, ``c != 0`` unless drawn as the edge ``c = 0``: both
    signs, ``c -> -b`` and ``c -> 0`` with ``10^-k`` steps."""
    a = Fraction(draw(st.sampled_from(["12.54", "8.82", "20", "1", "0.3", "2.92", "100",
                                       "1e4"])))
    b = Fraction(draw(st.sampled_from(["0.06", "0.078", "0.5", "0.097", "0.9", "0.01"])))
    kind = draw(st.sampled_from(["neg", "pos", "to-minus-b", "to-zero", "zero"]
                                if sign is None else (["neg", "to-minus-b"] if sign < 0
                                                      else ["pos"])))
    k = draw(st.integers(1, 40))
    m = Fraction(draw(st.integers(1, 9)))
    if kind == "neg":
        c = -b * m / 10
    elif kind == "pos":
        c = min(b, a) * m / 10
    elif kind == "to-minus-b":
        c = -b + b * Fraction(1, 10**k)
    elif kind == "to-zero":
        c = draw(st.sampled_from([-1, 1])) * m * Fraction(1, 10**k) * b / 10
    else:
        c = Fraction(0)
    return a, b, c


def _abc(a: Fraction, b: Fraction, c: Fraction) -> list[str]:
    return ["--a", _dec(a), "--b", _dec(b), "--c", _dec(c)]


@st.composite
def invocations(draw: Any, commands: list[str]) -> tuple[str, list[str], dict[str, Any]]:
    """A command, its argv (without ``--json``) and what the reference needs."""
    cmd = draw(st.sampled_from(commands))
    dps = draw(st.sampled_from([5, 8, 15, 20, 30]))
    if cmd == "flip":
        a, b, c = draw(curves(sign=1))
    elif cmd == "monster":
        a, b, c = draw(curves())
    else:
        a, b, c = draw(curves())
    info: dict[str, Any] = {"a": a, "b": b, "c": c, "dps": dps}
    argv = [cmd, *_abc(a, b, c)]
    if cmd == "F":
        beta = -c / b
        k = draw(st.integers(1, 30))
        edge = draw(st.sampled_from(["mid", "to-1", "to-beta"]))
        low = max(Fraction(0), beta)
        if edge == "to-1":
            u = 1 - Fraction(1, 10**k)
        elif edge == "to-beta" and low > 0:
            u = low + (1 - low) * Fraction(1, 10**k)
        else:
            u = low + (1 - low) * Fraction(draw(st.integers(1, 99)), 100)
        if not low < u <= 1:
            u = (low + 1) / 2
        info["u"] = _dec(u)
        argv += ["--u", info["u"]]
    elif cmd == "dphi":
        k = draw(st.integers(1, 40))
        if draw(st.booleans()):  # eps -> pi/2
            with mpmath.workdps(90):
                eps = mpmath.nstr(mpmath.pi / 2 - mpmath.mpf(10) ** -k, 70)
        else:
            with mpmath.workdps(90):
                lo = mpmath.asin(mpmath.sqrt(max(0, -c / b))) if c < 0 else mpmath.mpf(0)
                eps = mpmath.nstr(lo + (mpmath.pi / 2 - lo) * draw(st.integers(1, 99)) / 100,
                                  40)
        info["eps"] = eps
        argv += ["--eps", eps]
    elif cmd == "period-basis":
        argv = ["period", *_abc(a, b, c), "--cycle", "basis"]
    elif cmd == "residue":
        at = draw(st.sampled_from(["0", "inf"]))
        argv = ["residue", "--a", _dec(a), "--b", _dec(b), "--at", at]
        info |= {"c": Fraction(0), "at": at}
    elif cmd == "monodromy":
        r = Fraction(draw(st.sampled_from(["0.5", "0.3", "0.01", "1e-6", "0.9"])))
        info["radius"] = _dec(r)
        argv += ["--radius", info["radius"]]
    elif cmd == "hbound":
        argv += ["--grid", "5"]
    elif cmd == "body":
        ii = sorted(draw(st.lists(st.integers(1, 50), min_size=3, max_size=3, unique=True)))
        w = [Fraction(draw(st.integers(-20, 20)), 10) for _ in range(3)]
        if not any(w):
            w[0] = Fraction(1)
        info |= {"inertia": ii, "omega": w}
        argv = ["body", "--inertia", *map(str, ii), "--omega", *map(_dec, w)]
    return cmd, [*argv, "--dps", str(dps)], info


# --------------------------------------------------------------------------------------------
# Printed pairs and references
# --------------------------------------------------------------------------------------------
def pairs(cmd: str, d: dict[str, Any], path: tuple[str, ...] = ()) -> Iterator[
        tuple[tuple[str, ...], Any, str]]:
    """Every ``(path, printed value, printed error)`` of an output; raises when a printed
    decimal has no error."""
    main_key = MAIN_ERROR.get(cmd.split("-")[0], "value") if not path else "value"
    for k, v in d.items():
        if k in ("units", "dps", "agree_digits", "consistent", "holds", "axes", "evidence",
                 "physical", "end_sheet", "turns_of_loop", "matrix", "predicted",
                 "intersection_sigma_delta", "iterations") or k.endswith("error"):
            continue
        if k == "turns" and cmd == "monodromy":
            continue
        if k == "bounds":
            for name, entry in v.items():
                yield from pairs(cmd, entry, (*path, "bounds", name))
            continue
        err = d.get(f"{k}_error", d.get("error") if k == main_key else None)
        if err is None:
            if k in NO_ERROR or not _is_number(v):
                continue
            raise AssertionError(f"{cmd}: printed {'.'.join((*path, k))} = {v} without an error")
        for sub, leaf in _leaves(v):
            yield (*path, k, *sub), leaf, err


def _is_number(v: Any) -> bool:
    if isinstance(v, dict):
        return any(_is_number(x) for x in v.values())
    if isinstance(v, str):
        try:
            Fraction(v)
        except ValueError:
            return False
        return True
    return False


def _leaves(v: Any) -> Iterator[tuple[tuple[str, ...], Any]]:
    """A printed value: a string, ``{"re", "im"}`` or a dict of those."""
    if isinstance(v, dict) and set(v) != {"re", "im"}:
        for k, x in v.items():
            for sub, leaf in _leaves(x):
                yield (k, *sub), leaf
    else:
        yield (), v


def references(cmd: str, info: dict[str, Any]) -> dict[tuple[str, ...], tuple[Any, Any]]:
    """``path -> (value, error)`` of the quantities of ``cmd`` at ``dps + 20`` digits."""
    from riemann_tre.geometry.params import Parameters

    R = info["dps"] + 20
    p = Parameters(info["a"], info["b"], info["c"])
    out: dict[tuple[str, ...], tuple[Any, Any]] = {}

    def put(path: tuple[str, ...], r: Any) -> None:
        out[path] = (r.value, r.error) if hasattr(r, "error") else (r, None)

    if cmd == "F":
        from riemann_tre.integrals.carlson import F

        put(("value",), F(p, info["u"], dps=R))
    elif cmd == "dphi":
        from riemann_tre.effects.deltaphi import delta_phi

        put(("value",), delta_phi(p, info["eps"], dps=R))
    elif cmd == "twist":
        from riemann_tre.effects.annotations import annotate
        from riemann_tre.effects.tre import twist_defect

        s = twist_defect(p, dps=R)
        put(("epsilon",), s.epsilon)
        put(("u",), s.u)
        for name, chk in annotate("twist", p, s, R).bounds.items():
            put(("bounds", name, "value"), chk.value)
            put(("bounds", name, "bound"), chk.bound)
    elif cmd == "flip":
        from riemann_tre.effects.annotations import annotate
        from riemann_tre.effects.dzhanibekov import flip_precession, log_constant

        r = flip_precession(p, dps=R)
        put(("dphi",), r)
        with mpmath.workdps(R + 10):
            out[("turns",)] = (r.value / (2 * mpmath.pi), r.error)
        put(("L",), log_constant(info["a"], info["b"], dps=R))
        ann = annotate("flip", p, r, R)
        if ann.approx is not None:
            put(("approx",), ann.approx)
    elif cmd == "monster":
        from riemann_tre.effects.annotations import annotate
        from riemann_tre.effects.monster import monster_flip

        ms = monster_flip(p, dps=R)
        put(("epsilon",), ms.epsilon)
        ann = annotate("monster", p, ms, R)
        if ann.approx is not None:
            put(("approx",), ann.approx)
    elif cmd == "period":
        from riemann_tre.integrals.periods import delta_period

        dl = delta_period(p, dps=R)
        put(("value",), dl)
        put(("check",), dl)
    elif cmd == "period-basis":
        from riemann_tre.integrals.periods import delta_period, sigma_period

        put(("value", "delta"), delta_period(p, dps=R))
        sg = sigma_period(p, dps=R)
        put(("value", "sigma"), sg)
        put(("check", "sigma_by_path"), sg)
        put(("check", "sigma_by_duplication"), sg)
    elif cmd == "residue":
        from riemann_tre.integrals.residues import residue_at_infinity, residue_at_pole

        put(("value",), residue_at_pole(p, dps=R) if info["at"] == "0"
            else residue_at_infinity(p, -1, dps=R))
    elif cmd == "monodromy":
        from riemann_tre.integrals.carlson import F
        from riemann_tre.integrals.monodromy import u_loop
        from riemann_tre.integrals.periods import delta_period

        lp = u_loop(p, info["radius"], dps=R)
        out[("jump",)] = (lp.jump, lp.error)
        if lp.period is not None:
            put(("period",), delta_period(p, dps=R))
            out[("difference",)] = out[("log_return",)] = (mpmath.mpf(0), mpmath.mpf(0))
        if lp.closed_form is not None:
            f0, fr = F(p, 0, dps=R), F(p, info["radius"], dps=R)
            with mpmath.workdps(R + 10):
                out[("closed_form",)] = (2 * (f0.value - fr.value), 2 * (f0.error + fr.error))
            out[("difference",)] = (mpmath.mpf(0), mpmath.mpf(0))
    elif cmd == "hbound":
        from riemann_tre.hfunction.bounds import M, bound_h1, bound_h2
        from riemann_tre.hfunction.scan import scan_bounds

        u0 = "0.5"
        scan = scan_bounds(p, u0, dps=R, grid=5)
        for w in ("h", "h1", "h2"):
            sup = scan.sup(w)
            assert sup is not None
            out[(f"max_{w}",)] = (sup.value, None)
        put(("M",), M(u0, dps=R))
        put(("bound_h1",), bound_h1(u0, dps=R))
        put(("bound_h2",), bound_h2(u0, dps=R))
    elif cmd == "body":
        from riemann_tre.mechanics import body as bodies
        from riemann_tre.mechanics.euler import period

        bd = bodies.Body.from_moments(*info["inertia"])
        cq = bodies.c_from_omega(bd, info["omega"])
        for key, q in (("a", bd.a), ("b", bd.b), ("ab", bd.ab), ("c", cq)):
            out[(key,)] = (Fraction(q), 0)
        J = [w * i for w, i in zip(info["omega"], info["inertia"])]
        per = period(bd, J, dps=R)
        put(("period",), per.T)
        put(("dphi",), per.dphi)
        put(("dpsi",), per.dpsi)
    return out


def _frac(x: Any) -> Fraction:
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int):
        return Fraction(x)
    from riemann_tre.core.result import exact_fraction_of

    return exact_fraction_of(x)


def outside(printed: Any, err: str, true: Any, true_err: Any) -> bool:
    """Whether ``|printed - true| > err + true_err`` (exactly, in rationals; a complex by its
    modulus)."""
    bound = Fraction(err) + (_frac(abs(mpmath.mpmathify(true_err))) if true_err else 0)
    if isinstance(printed, dict):
        t = mpmath.mpmathify(true)
        dr = Fraction(printed["re"]) - _frac(mpmath.re(t))
        di = Fraction(printed["im"]) - _frac(mpmath.im(t))
        return dr * dr + di * di > bound * bound
    t = true if isinstance(true, Fraction) else mpmath.mpmathify(true)
    if isinstance(t, mpmath.mpc):
        return abs(Fraction(printed) - _frac(t.real)) > bound or abs(_frac(t.imag)) > bound
    return abs(Fraction(printed) - _frac(t)) > bound


def run_cli(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main([*argv, "--json"])
    return rc, out.getvalue(), err.getvalue()


class Tally:
    def __init__(self) -> None:
        self.inputs = self.refused = self.pairs = 0
        self.bad: list[str] = []

    def check(self, cmd: str, argv: list[str], info: dict[str, Any]) -> None:
        self.inputs += 1
        rc, out, err = run_cli(argv)
        if rc != 0:
            assert rc == 2 and out == "" and len(err.strip().splitlines()) == 1, (argv, err)
            self.refused += 1
            return
        d = json.loads(out)
        printed = list(pairs(cmd, d))
        try:
            refs = references(cmd, info)
        except Exception:  # noqa: BLE001 - the reference refuses at dps + 20: nothing to check
            self.refused += 1
            return
        for path, value, e in printed:
            if path not in refs:
                continue
            true, true_err = refs[path]
            if true_err is None:  # a number without its own error: good to dps + 20 digits
                true_err = abs(mpmath.mpmathify(true)) * mpmath.mpf(10) ** -(info["dps"] + 15)
            self.pairs += 1
            if outside(value, e, true, true_err):
                self.bad.append(f"{' '.join(argv)}: {'.'.join(path)} = {value} +/- {e}, "
                                f"true {mpmath.nstr(true, info['dps'] + 10)}")


def sample(commands: list[str], n: int, tally: Tally, rnd: int | None) -> Callable[[], None]:
    @settings(max_examples=n, deadline=None, database=None, derandomize=rnd is None,
              suppress_health_check=list(HealthCheck))
    @given(invocations(commands))
    def body(inv: tuple[str, list[str], dict[str, Any]]) -> None:
        tally.check(*inv)

    return body if rnd is None else seed(rnd)(body)


# --------------------------------------------------------------------------------------------
# Tests
# --------------------------------------------------------------------------------------------
def test_issue_example_dphi_next_to_pi_over_2():
    """The example of issue 20: dphi at eps = pi/2 - 10^-3 (70 digits) printed 30 digits with
    an error of 5.06e-41, 3e-33 away from the value; the printed error now covers it."""
    with mpmath.workdps(90):
        eps = mpmath.nstr(mpmath.pi / 2 - mpmath.mpf(10) ** -3, 70)
    t = Tally()
    t.check("dphi", ["dphi", "--a", "12.54", "--b", "0.06", "--c", "-0.001", "--eps", eps,
                     "--dps", "30"], {"a": Fraction("12.54"), "b": Fraction("0.06"),
                                      "c": Fraction("-0.001"), "eps": eps, "dps": 30})
    assert t.pairs == 1 and not t.bad, t.bad


def test_values_below_their_errors_print_0_and_agree_on_no_digit():
    rc, out, _ = run_cli(["period", "--a", "1e999", "--b", "0.06", "--c", "0.001"])
    d = json.loads(out)
    assert rc == 0 and d["value"] == {"re": "0", "im": "0"} and d["agree_digits"] == 0
    assert d["consistent"] is True


def test_small_sample_of_every_command():
    """A derandomized sample: fast commands 140 inputs, slow ones 8."""
    t = Tally()
    sample(FAST, 140, t, None)()
    sample(SLOW, 8, t, None)()
    assert t.inputs >= 148 and t.pairs > 148
    assert not t.bad, "\n".join(t.bad[:10])


@pytest.mark.slow
@pytest.mark.skipif(not os.environ.get("RIEMANN_TRE_CONTRACT_10K"),
                    reason="10^4 inputs (about half an hour): RIEMANN_TRE_CONTRACT_10K=1")
def test_ten_thousand_inputs():
    t = run(10_000, 1, int(time.time()))
    assert not t.bad, "\n".join(t.bad[:10])


def run(n: int, workers: int, rnd: int) -> Tally:
    """``n`` fresh inputs (99 % fast commands, 1 % slow), in ``workers`` processes."""
    if workers > 1:
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(workers) as ex:
            parts = list(ex.map(run, [n // workers + (i < n % workers) for i in range(workers)],
                                [1] * workers, [rnd + 7919 * i for i in range(workers)]))
        t = Tally()
        for q in parts:
            t.inputs += q.inputs
            t.refused += q.refused
            t.pairs += q.pairs
            t.bad += q.bad
        return t
    t = Tally()
    slow = max(1, n // 100)
    sample(FAST, n - slow, t, rnd)()
    sample(SLOW, slow, t, rnd + 1)()
    return t


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--seed", type=int, default=None)
    args = ap.parse_args()
    start = time.time()
    tally = run(args.n, args.workers, args.seed if args.seed is not None else int(start))
    print(f"inputs {tally.inputs}, refused {tally.refused}, pairs checked {tally.pairs}, "
          f"outside their printed errors {len(tally.bad)}, {time.time() - start:.0f} s")
    for line in tally.bad[:20]:
        print(" ", line)
    sys.exit(1 if tally.bad else 0)


# --------------------------------------------------------------------------------------------
# Against an independent reference: benchmarks/decimal_contract_sample.py
# --------------------------------------------------------------------------------------------
def _sample_module() -> Any:
    import importlib.util
    from pathlib import Path

    path = Path(__file__).parents[1] / "benchmarks" / "decimal_contract_sample.py"
    spec = importlib.util.spec_from_file_location("decimal_contract_sample", path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("decimal_contract_sample", mod)  # its dataclasses look it up
    spec.loader.exec_module(mod)
    return mod


def test_result_rows_print_the_digits_their_error_supports():
    """core.display.result_rows printed every one of the ``dps`` digits beside the ball's
    radius: F(1/2) of the racket at 20 digits as 1.9520448444610298782 with an error of
    2.72e-30, 7.9e-21 from the value (the old rows failed on 30 of 30 inputs of the sample).
    The reference is Arb's acb.integral of the integrand of F as the paper defines it
    (riemann_tre.judge.omega.S, the independent checker), at 80 digits."""
    from riemann_tre import Surface
    from riemann_tre.core.display import result_rows
    from riemann_tre.judge.verify import precision

    S = _sample_module()
    for a, b, c, u in (("12.54", "0.06", "-0.001", "0.5"), ("12.54", "0.06", "-0.001", "0.9"),
                       ("8.82", "0.078", "0.0001", "0.3")):
        r = Surface(a, b, c).F(u, dps=20)
        (_, v), (_, e) = result_rows("F", r)
        with precision(300):
            ref = S.Body(Fraction(a), Fraction(b), Fraction(c)).F(Fraction(u))
            assert S.verdict(v, e.split()[0], ref) == "in", (v, e, ref.str(40))


def test_sample_of_every_writer_against_an_independent_reference():
    """About 200 inputs of benchmarks/decimal_contract_sample.py (derandomized, at most 20
    digits; the script itself runs 10^4 and more with a fresh seed): the CLI's JSON and
    text, the Result's str/repr/LaTeX/JSON, the display helpers, the notebook tables and the
    sweep stores' text and value columns, each printed value against Arb's enclosure of the
    quantity from its definition at 3 dps + 20 digits: none outside its printed error, none
    printed without one."""
    S = _sample_module()
    t = S.run(150, None, sweep_share=0.3, quick=True)
    assert sum(t.inputs.values()) >= 150 and sum(t.pairs.values()) >= 150
    assert {"cli-json", "cli-text", "sweep-text", "sweep-value"} <= set(t.pairs)
    assert sum(t.outside.values()) == 0 and sum(t.unpaired.values()) == 0, \
        "\n".join(t.examples[:10])

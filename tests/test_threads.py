"""Numerical calls from several threads at once (issue 20): mpmath and python-flint keep their
precision in process-global state, which riemann_tre.lock.PRECISION_LOCK guards. The same
calls made serially are the known answer: every threaded result must equal it exactly (value
and error, digit for digit)."""

from __future__ import annotations

import random
import sys
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from fractions import Fraction

import mpmath

from riemann_tre import Surface
from riemann_tre.certify import boxes as bx
from riemann_tre.core.precision import working_dps


def _F(c: str, u: str, dps: int) -> str:
    r = Surface("12.54", "0.06", c).F(u, dps=dps)
    return f"F {mpmath.nstr(r.value, dps + 5)} {mpmath.nstr(r.error, 5)}"


def _eps(c: str, dps: int) -> str:
    tw = Surface("12.54", "0.06", c).twist(dps=dps)
    return f"eps {mpmath.nstr(tw.epsilon.value, dps + 5)} {mpmath.nstr(tw.epsilon.error, 5)}"


def _period(c: str, dps: int) -> str:
    r = Surface("12.54", "0.06", c).period("delta", dps=dps)
    return f"T {mpmath.nstr(r.value, dps + 5)} {mpmath.nstr(r.error, 5)}"


def _enclosure(dps: int) -> str:
    with working_dps(dps):
        e = bx.h(*map(bx.ball, [(Fraction("12.54"),) * 2, (Fraction("0.06"),) * 2,
                                (Fraction(-1, 10**6),) * 2, (Fraction(1, 4), Fraction(1, 2))]))
        return f"h {e.str(dps, radius=True)}"


@contextmanager
def _switching() -> Iterator[None]:
    """Threads switch every microsecond (CPython's default is 5 ms), so that calls interleave
    inside their precision blocks: without the lock this test fails (seen: 1-3 of 120 results
    differ, or a PrecisionError, in every one of six runs)."""
    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    try:
        yield
    finally:
        sys.setswitchinterval(old)


def _run(tasks: list[tuple], workers: int) -> list[str]:
    def one(t: tuple) -> str:
        f: Callable[..., str] = t[0]
        return f(*t[1:])

    with _switching(), ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(one, tasks))


def _tasks() -> list[tuple]:
    rnd = random.Random(20)
    dpss = [15, 30, 50, 100, 300]
    out = []
    for i in range(120):
        dps = dpss[i % len(dpss)]
        c = rnd.choice(["-0.001", "0.001", "-1e-9", "0.0005"])
        kind = i % 4
        if kind == 0:
            out.append((_F, c, rnd.choice(["0.3", "0.05", "0.9"]), dps))
        elif kind == 1:
            out.append((_eps, c, min(dps, 100)))
        elif kind == 2:
            out.append((_period, c, min(dps, 100)))
        else:
            out.append((_enclosure, dps))
    return out


def test_eight_threads_agree_exactly_with_serial_calls():
    tasks = _tasks()
    serial = [f(*args) for f, *args in tasks]
    assert _run(tasks, 8) == serial
    assert mpmath.mp.dps == 15  # nothing leaked


def test_the_checker_in_threads():
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.registry import build
    from riemann_tre.judge import check

    certs = [prove(build(cid)).certificate().data for cid in ("h_bound", "f_u0", "thm1_lower")]
    serial = [str(check(d)) for d in certs]
    f_serial = _F("-0.001", "0.3", 40)
    tasks = [(lambda d: str(check(d)), d) for d in certs * 2] + [(_F, "-0.001", "0.3", 40)] * 6
    got = _run(tasks, 4)
    assert got == serial * 2 + [f_serial] * 6

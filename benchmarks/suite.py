"""The benchmark suite of riemann_tre: every public quantity, at every precision, in one run.

Run::

    python benchmarks/suite.py [--quick] [--full]
        [--dps 15 50 100 300 1000] [--budget 0.4] [--only TEXT] [--no-double] [--no-cli]
        [--no-check] [--json FILE]

For each quantity and each precision it times, interleaved (so that the load of the machine
falls on all of them alike), and reports the medians:

* ``lib``   -- the public riemann_tre function (validation, guard digits, rigorous error,
  ``Result`` objects included);
* ``raw``   -- a minimal hand-written python-flint evaluation of the same closed form (Carlson
  R_F, R_J in Arb; for the complete integrals -- the periods, k, F(0) -- the same AGM loop as
  the library, without its tail bound; for the roots Newton's method with precision doubling
  from a double-precision start by scipy's Carlson functions; no validation, no
  certification); a second table shows the complete integrals by python-flint's Carlson
  functions too;
* ``plain`` -- plain mpmath: ``mpmath.quad`` on the raw integrand, ``mpmath.findroot`` on that
  for the roots (up to 300 digits unless ``--full``).

``lib/raw`` is the overhead of the toolkit (the target is at most 2 from 50 digits up),
``plain/lib`` its speed-up over the obvious mpmath code. ``digits`` are the correct
significant digits of each method against the library at 30 more digits. Then the
double-precision (numpy) paths in points per second, and the command line: import time,
start-up, and the wall time of the whole ``riemann-tre check`` report. ``--quick`` is a smoke
run (15 and 50 digits, short budgets, no plain baseline above 50 digits, no ``check``).

Nothing here is asserted by the test suite (tests/test_fast_paths.py checks the digits).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import flint  # noqa: E402
import mpmath  # noqa: E402
import numpy as np  # noqa: E402
from flint import acb, arb  # noqa: E402
from scipy.special import elliprf, elliprj  # noqa: E402

from riemann_tre import Parameters  # noqa: E402
from riemann_tre.effects.deltaphi import delta_phi  # noqa: E402
from riemann_tre.effects.dzhanibekov import flip_precession  # noqa: E402
from riemann_tre.effects.monster import monster_flip  # noqa: E402
from riemann_tre.effects.tre import twist_defect, twist_defect_double  # noqa: E402
from riemann_tre.hfunction.h import h  # noqa: E402
from riemann_tre.integrals.carlson import F, F_double, delta_phi_double  # noqa: E402
from riemann_tre.integrals.periods import delta_period, k_coefficient, sigma_period  # noqa: E402
from riemann_tre.mechanics.twist_map import twist_grid  # noqa: E402

# --- the cases ------------------------------------------------------------------------------
#: (a, b, c) of the racket-like oscillating trajectory used for F, Delta phi, the periods, h.
OSC = ("12.54", "0.06", "-0.001")
U = "0.3"
EPS = "0.3"
H_GRID = ("0.02", "0.04", "0.08", "0.15", "0.3", "0.5")
#: eps_S of Theorem 1 (bench_core.py's case: eps_S = 5.8e-5).
TWIST = ("20", "0.5", "-1e-12")
#: a rotating trajectory for the Dzhanibekov flip (Table 1, phone-like).
FLIP = ("2.92", "0.0972", "0.01")
#: the Monster flip (skateboard-like), region u > |beta|.
MONSTER = ("8.82", "0.078", "0.001")


def bits(dps: int) -> int:
    """The working precision of riemann_tre for ``dps`` digits (dps + 10 guard digits)."""
    return int(mpmath.libmp.dps_to_prec(dps + 10))


# --- raw python-flint: the closed forms, hand-written -----------------------------------------
def _raw_F_ball(A: arb, B: arb, C: arb, u: arb, at_beta: bool = False) -> arb:
    """Eq. F-carlson of riemann_tre.integrals.carlson, written out."""
    al, be = -A / B, -C / B
    one_u = 1 - u
    q0, qa = acb(u), acb((u - al) / (1 - al))
    qb = acb(0) if at_beta else acb((u - be) / (1 - be))
    K = (one_u / ((1 - be) * (1 - al))).sqrt()
    return K * (2 * (1 - B) / B * acb.elliptic_rf(q0, qb, qa).real
                + 2 * one_u / 3 * acb.elliptic_rj(q0, qb, qa, acb(1)).real)


class _Prec:
    """Set flint's precision for a raw evaluation and restore it."""

    def __init__(self, prec: int) -> None:
        self.prec = prec

    def __enter__(self) -> None:
        self.old = flint.ctx.prec
        flint.ctx.prec = self.prec

    def __exit__(self, *exc: object) -> None:
        flint.ctx.prec = self.old


def raw_F(dps: int, abc: Sequence[str] = OSC, u: str = U) -> arb:
    with _Prec(bits(dps)):
        A, B, C = (arb(x) for x in abc)
        return _raw_F_ball(A, B, C, arb(u))


def raw_dphi(dps: int) -> arb:
    with _Prec(bits(dps)):
        A, B, C = (arb(x) for x in OSC)
        return _raw_F_ball(A, B, C, arb(EPS).sin() ** 2)


def _raw_agm_rf_rj(y: arb, z: arb, p: arb) -> tuple[arb, arb]:
    """R_F(0, y, z), R_J(0, y, z, p) by the AGM of DLMF 19.8.6-8 (no tail bound)."""
    tol = arb((1, -flint.ctx.prec))
    a, g, pn = z.sqrt(), y.sqrt(), p.sqrt()
    Q, S = arb(1), arb(1)
    while True:
        ag = a * g
        p2 = pn * pn
        den = p2 + ag
        Q = Q * ((p2 - ag) / den) / 2
        pn = den / (2 * pn)
        S += Q
        a, g = (a + g) / 2, ag.sqrt()
        if abs((a - g).mid()) <= tol * a.mid() and abs(Q.mid()) <= tol * abs(S.mid()):
            break
    pi = arb.pi()
    return pi / (2 * a), 3 * pi * S / (4 * p * a)


def _raw_S(A: arb, B: arb, C: arb, rotating: bool, agm: bool = True) -> arb:
    al, be = -A / B, -C / B
    zero = arb(0)
    r1, r2 = (be, zero) if rotating else (zero, be)
    D = ((1 - r2) * (r2 - al)).sqrt()
    pa, p1 = (r1 - al) / (r2 - al), (1 - r1) / (1 - r2)
    if agm:
        rf, rj = _raw_agm_rf_rj(pa, p1, arb(1))
    else:
        rf = acb.elliptic_rf(acb(0), acb(pa), acb(p1)).real
        rj = acb.elliptic_rj(acb(0), acb(pa), acb(p1), acb(1)).real
    return 2 * (1 - B * r2) / (B * D) * rf + 2 * (r2 - r1) / (3 * D) * rj


def _raw_F_complete(A: arb, B: arb, C: arb, u: arb, y: arb) -> arb:
    """F from a branch point: R_F(0, y, qa), R_J(0, y, qa, 1) by the AGM."""
    al = -A / B
    one_u = 1 - u
    qa = (u - al) / (1 - al)
    K = (one_u / ((1 + C / B) * (1 - al))).sqrt()
    rf, rj = _raw_agm_rf_rj(y, qa, arb(1))
    return K * (2 * (1 - B) / B * rf + 2 * one_u / 3 * rj)


def raw_delta_period(dps: int, agm: bool = True) -> acb:
    with _Prec(bits(dps)):
        A, B, C = (arb(x) for x in OSC)
        return acb(0, 2 * _raw_S(A, B, C, False, agm))


def raw_sigma_period(dps: int, agm: bool = True) -> arb:
    with _Prec(bits(dps)):
        A, B, C = (arb(x) for x in OSC)
        if agm:
            be = -C / B
            return 2 * _raw_F_complete(A, B, C, be, be)
        return 2 * _raw_F_ball(A, B, C, -C / B, at_beta=True)


def raw_k(dps: int, agm: bool = True) -> arb:
    with _Prec(bits(dps)):
        A, B, C = (arb(x) for x in OSC)
        return _raw_S(A, B, C, False, agm) / arb.pi()


def raw_flip(dps: int, agm: bool = True) -> arb:
    with _Prec(bits(dps)):
        A, B, C = (arb(x) for x in FLIP)
        if agm:
            return _raw_F_complete(A, B, C, arb(0), (C / B) / (1 + C / B))
        return _raw_F_ball(A, B, C, arb(0))


def raw_h_grid(dps: int) -> list[arb]:
    with _Prec(bits(dps)):
        A, B, C = (arb(x) for x in OSC)
        s = (A * B).sqrt()
        out = []
        for x in H_GRID:
            u = arb(x)
            out.append(s * _raw_F_ball(A, B, C, u) + u.log())
        return out


def _double_start_log(abc: Sequence[str], y: float) -> float:
    """ln u of the double-precision solution of F(u) = y (Newton in ln u, scipy Carlson)."""
    A, B, C = (float(x) for x in abc)
    al, be = -A / B, -C / B

    def Fd(u: float) -> float:
        q0, qb, qa = u, (u - be) / (1 - be), (u - al) / (1 - al)
        K = math.sqrt((1 - u) / ((1 - be) * (1 - al)))
        return K * (2 * (1 - B) / B * float(elliprf(q0, qb, qa))
                    + 2 * (1 - u) / 3 * float(elliprj(q0, qb, qa, 1.0)))

    lo = math.log(abs(be)) if be else -1e300
    s = max(1.386 - math.sqrt(A * B) * y, lo + 1e-9)
    for _ in range(60):
        u = math.exp(s)
        step = (Fd(u) - y) / (-(1 - B * u) / B * math.sqrt(u / ((u - be) * (1 - u) * (u - al))))
        s = max(s - step, 0.5 * (s + lo))
        if abs(step) < 1e-13 * max(1.0, abs(s)):
            break
    return s


def _raw_newton_log(abc: Sequence[str], y: Callable[[], arb], s0: float, dps: int) -> arb:
    """Newton in ln u with precision doubling (from 52 bits) on the closed form; returns
    ln u as a ball at the working precision."""
    W = bits(dps)
    precs = [W]
    while precs[-1] > 104:
        precs.append((precs[-1] + 1) // 2)
    precs.reverse()
    if len(precs) > 1 and precs[0] <= 64:
        precs = precs[1:]
    t = arb(s0)
    with _Prec(W):
        for P in precs:
            flint.ctx.prec = P
            A, B, C = (arb(x) for x in abc)
            al, be = -A / B, -C / B
            u = t.exp()
            d = -(1 - B * u) / B * (u / ((u - be) * (1 - u) * (u - al))).sqrt()
            t = (t - (_raw_F_ball(A, B, C, u) - y()) / d).mid()
        return t


def raw_eps_S(dps: int) -> arb:
    s0 = _double_start_log(TWIST, 2 * math.pi)
    t = _raw_newton_log(TWIST, lambda: 2 * arb.pi(), s0, dps)
    with _Prec(bits(dps)):
        return (t / 2).exp().asin()


def raw_monster(dps: int) -> arb:
    with _Prec(bits(dps)):
        A, B, C = (arb(x) for x in MONSTER)
        y = _raw_F_complete(A, B, C, arb(0), (C / B) / (1 + C / B)) - 2 * arb.pi()
    s0 = _double_start_log(MONSTER, float(y.mid()))
    t = _raw_newton_log(MONSTER, lambda: y, s0, dps)
    with _Prec(bits(dps)):
        return (t / 2).exp().asin()


# --- plain mpmath: quad on the raw integrand, findroot on that ----------------------------------
def _density(abc: Sequence[str]) -> Callable[[Any], Any]:
    a, b, c = (mpmath.mpf(x) for x in abc)
    al, be = -a / b, -c / b
    return lambda x: (1 - b * x) / (b * mpmath.sqrt(x * (x - be) * (1 - x) * (x - al)))


def plain_F(dps: int, abc: Sequence[str] = OSC, u: Any = U, lo: Any = None) -> Any:
    with mpmath.workdps(dps + 10):
        u = mpmath.mpf(u)
        return mpmath.quad(_density(abc), [u, 1] if lo is None else [u, lo, 1])


def plain_dphi(dps: int) -> Any:
    """Eq. (2) as printed: the psi integral."""
    with mpmath.workdps(dps + 10):
        a, b, c = (mpmath.mpf(x) for x in OSC)
        e = mpmath.mpf(EPS)

        def g(psi: Any) -> Any:
            k = b * mpmath.cos(psi) ** 2
            return (1 - k) / mpmath.sqrt((a + k) * (c + k))

        return 2 * mpmath.quad(g, [0, mpmath.pi / 2 - e])


def _plain_S(dps: int) -> Any:
    with mpmath.workdps(dps + 10):
        a, b, c = (mpmath.mpf(x) for x in OSC)
        al, be = -a / b, -c / b
        f = lambda x: (1 - b * x) / (b * mpmath.sqrt(-(x * (x - be) * (1 - x) * (x - al))))  # noqa: E731
        return mpmath.quad(f, [0, be])


def plain_delta_period(dps: int) -> Any:
    with mpmath.workdps(dps + 10):
        return 2j * _plain_S(dps)


def plain_sigma_period(dps: int) -> Any:
    with mpmath.workdps(dps + 10):
        be = -mpmath.mpf(OSC[2]) / mpmath.mpf(OSC[1])
        return 2 * mpmath.quad(_density(OSC), [be, 1])


def plain_k(dps: int) -> Any:
    with mpmath.workdps(dps + 10):
        return _plain_S(dps) / mpmath.pi


def plain_flip(dps: int) -> Any:
    with mpmath.workdps(dps + 10):
        be = abs(mpmath.mpf(FLIP[2]) / mpmath.mpf(FLIP[1]))
        return mpmath.quad(_density(FLIP), [0, be, 1])


def plain_h_grid(dps: int) -> list[Any]:
    with mpmath.workdps(dps + 10):
        sab = mpmath.sqrt(mpmath.mpf(OSC[0]) * mpmath.mpf(OSC[1]))
        f = _density(OSC)
        return [sab * mpmath.quad(f, [mpmath.mpf(x), 1]) + mpmath.log(mpmath.mpf(x))
                for x in H_GRID]


def plain_eps_S(dps: int) -> Any:
    s0 = _double_start_log(TWIST, 2 * math.pi)
    with mpmath.workdps(dps + 10):
        f = _density(TWIST)

        def G(s: Any) -> Any:
            u = mpmath.exp(s)
            return mpmath.quad(f, [u, mpmath.sqrt(u), 1]) - 2 * mpmath.pi

        s = mpmath.findroot(G, mpmath.mpf(s0))
        return mpmath.asin(mpmath.exp(s / 2))


def plain_monster(dps: int) -> Any:
    with mpmath.workdps(dps + 10):
        f = _density(MONSTER)
        be = abs(mpmath.mpf(MONSTER[2]) / mpmath.mpf(MONSTER[1]))
        y0 = float(mpmath.quad(f, [0, be, 1]) - 2 * mpmath.pi)  # only for the start
    s0 = _double_start_log(MONSTER, y0)
    with mpmath.workdps(dps + 10):
        # int_0^u omega = 2 pi
        s = mpmath.findroot(lambda s: mpmath.quad(f, [0, be, mpmath.exp(s)]) - 2 * mpmath.pi,
                            mpmath.mpf(s0))
        return mpmath.asin(mpmath.exp(s / 2))


# --- the library ------------------------------------------------------------------------------
P_OSC, P_TWIST, P_FLIP, P_MONSTER = (Parameters(*x) for x in (OSC, TWIST, FLIP, MONSTER))


def lib_h_grid(dps: int) -> list[Any]:
    return [h(P_OSC, x, dps=dps).value for x in H_GRID]


@dataclass
class Case:
    name: str
    call: str
    lib: Callable[[int], Any]
    raw: Callable[[int], Any]
    plain: Callable[[int], Any]
    points: int = 1  # evaluations per call (h on a grid)


CASES = [
    Case("F(u)", "elliptic.F(p, '0.3')", lambda d: F(P_OSC, U, dps=d).value, raw_F, plain_F),
    Case("Delta phi(eps)", "deltaphi.delta_phi(p, '0.3')",
         lambda d: delta_phi(P_OSC, EPS, dps=d).value, raw_dphi, plain_dphi),
    Case("delta_period", "periods.delta_period(p)", lambda d: delta_period(P_OSC, dps=d).value,
         raw_delta_period, plain_delta_period),
    Case("sigma_period", "periods.sigma_period(p)", lambda d: sigma_period(P_OSC, dps=d).value,
         raw_sigma_period, plain_sigma_period),
    Case("k_coefficient", "periods.k_coefficient(p)",
         lambda d: k_coefficient(P_OSC, dps=d).value, raw_k, plain_k),
    Case("eps_S", "tre.twist_defect(q)", lambda d: twist_defect(P_TWIST, dps=d).epsilon.value,
         raw_eps_S, plain_eps_S),
    Case("Dzhanibekov dphi", "dzhanibekov.flip_precession(r)",
         lambda d: flip_precession(P_FLIP, dps=d).value, raw_flip, plain_flip),
    Case("Monster eps", "monster.monster_flip(s)",
         lambda d: monster_flip(P_MONSTER, dps=d).epsilon.value, raw_monster, plain_monster),
    Case(f"h(u), {len(H_GRID)} points", "hfunction.h(p, u) on a grid", lib_h_grid, raw_h_grid,
         plain_h_grid, points=len(H_GRID)),
]


# --- measuring ---------------------------------------------------------------------------------
def interleaved(fns: Sequence[Callable[[], Any] | None], budget: float, max_runs: int = 400,
                min_runs: int = 5) -> list[float | None]:
    """Median wall times of ``fns``, called in turn (one round = one call of each) until the
    budget is spent, so that a busy machine slows all of them alike."""
    times: list[list[float]] = [[] for _ in fns]
    for f in fns:  # warm up: imports, caches of constants
        if f is not None:
            f()
    t_end = time.perf_counter() + budget
    for n in range(1, max_runs + 1):
        for i, f in enumerate(fns):
            if f is None:
                continue
            t0 = time.perf_counter()
            f()
            times[i].append(time.perf_counter() - t0)
        if n >= min_runs and time.perf_counter() > t_end:
            break
    return [statistics.median(t) if t else None for t in times]


def once(f: Callable[[], Any], repeat: int) -> float:
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def to_mp(x: Any) -> Any:
    """An mpmath number (or list) from a flint ball, an mpmath number or a Result value."""
    if isinstance(x, list):
        return [to_mp(v) for v in x]
    if isinstance(x, acb):
        return mpmath.mpc(to_mp(x.real), to_mp(x.imag))
    if isinstance(x, arb):
        m, e = x.mid().man_exp()
        return mpmath.ldexp(mpmath.mpf(int(m)), int(e))
    return x


def digits(x: Any, ref: Any, dps: int) -> int:
    """Correct significant digits of ``x`` against ``ref`` (capped at ``dps``; lists: min)."""
    if isinstance(x, list):
        return min(digits(v, r, dps) for v, r in zip(x, ref))
    with mpmath.workdps(dps + 60):
        x, ref = to_mp(x), to_mp(ref)
        err = abs(mpmath.mpmathify(x) - mpmath.mpmathify(ref))
        if err == 0:
            return dps
        return max(0, min(dps, int(mpmath.floor(-mpmath.log10(err / abs(ref))))))


@dataclass
class Row:
    quantity: str
    dps: int
    lib: float
    raw: float
    plain: float | None
    d_lib: int
    d_raw: int
    d_plain: int | None
    points: int = 1
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def ratio(self) -> float:
        return self.lib / self.raw


def fmt_t(t: float | None) -> str:
    if t is None:
        return "-"
    if t < 1e-3:
        return f"{t * 1e6:.0f} us"
    if t < 1:
        return f"{t * 1e3:.2f} ms"
    return f"{t:.2f} s"


def _bind(f: Callable[[int], Any], dps: int) -> Callable[[], Any]:
    return lambda: f(dps)


def _bind2(f: Callable[[int, bool], Any], dps: int, flag: bool) -> Callable[[], Any]:
    return lambda: f(dps, flag)


def run_precision_table(dps_list: Sequence[int], budget: float, plain_max: int,
                        plain_repeat: int, only: str | None = None) -> list[Row]:
    rows: list[Row] = []
    print("\n## Arbitrary precision: library vs raw python-flint vs plain mpmath\n")
    print("lib = the public function; raw = hand-written python-flint closed form (roots: "
          "Newton with\nprecision doubling from a double start); plain = mpmath.quad "
          "(+ findroot). Medians; digits\nagainst the library at dps + 30.\n")
    head = (f"| {'quantity':<20} | {'dps':>4} | {'lib':>9} | {'raw':>9} | {'lib/raw':>7} | "
            f"{'plain':>9} | {'plain/lib':>9} | {'digits lib/raw/plain':>20} |")
    print(head)
    print("|" + "|".join("-" * (len(c)) for c in head.split("|")[1:-1]) + "|")
    for case in CASES:
        if only and only.lower() not in case.name.lower():
            continue
        for dps in dps_list:
            ref = case.lib(dps + 30)
            lib_v, raw_v = case.lib(dps), case.raw(dps)
            t_lib, t_raw = interleaved([_bind(case.lib, dps), _bind(case.raw, dps)],
                                       budget, max_runs=400 if dps < 300 else 60)
            assert t_lib is not None and t_raw is not None
            t_plain = d_plain = None
            if dps <= plain_max:
                pv = case.plain(dps)
                t_plain = once(_bind(case.plain, dps), plain_repeat if dps <= 100 else 1)
                d_plain = digits(pv, ref, dps)
            row = Row(case.name, dps, t_lib, t_raw, t_plain, digits(lib_v, ref, dps),
                      digits(raw_v, ref, dps), d_plain, case.points)
            rows.append(row)
            dig = f"{row.d_lib}/{row.d_raw}/{'-' if d_plain is None else d_plain}"
            pl = "-" if t_plain is None else f"{t_plain / t_lib:.0f}x"
            print(f"| {case.name:<20} | {dps:>4} | {fmt_t(t_lib):>9} | {fmt_t(t_raw):>9} | "
                  f"{row.ratio:>7.2f} | {fmt_t(t_plain):>9} | {pl:>9} | {dig:>20} |",
                  flush=True)
    return rows


def run_complete_carlson(dps_list: Sequence[int], budget: float) -> None:
    """The complete integrals by python-flint's Carlson functions, for comparison."""
    print("\n## Complete integrals: the library (AGM) vs python-flint's R_F, R_J (Carlson)\n")
    print(f"| {'quantity':<20} | {'dps':>4} | {'lib':>9} | {'raw AGM':>9} | "
          f"{'raw Carlson':>11} | {'Carlson/lib':>11} |")
    print(f"|{'-' * 22}|{'-' * 6}|{'-' * 11}|{'-' * 11}|{'-' * 13}|{'-' * 13}|")
    items: list[tuple[str, Callable[[int], Any], Callable[[int, bool], Any]]] = [
        ("delta_period", lambda d: delta_period(P_OSC, dps=d), raw_delta_period),
        ("sigma_period", lambda d: sigma_period(P_OSC, dps=d), raw_sigma_period),
        ("Dzhanibekov dphi", lambda d: flip_precession(P_FLIP, dps=d), raw_flip)]
    for name, lib, raw in items:
        for dps in dps_list:
            t_lib, t_agm, t_car = interleaved(
                [_bind(lib, dps), _bind2(raw, dps, True), _bind2(raw, dps, False)], budget,
                max_runs=400 if dps < 300 else 60)
            assert t_lib is not None and t_agm is not None and t_car is not None
            print(f"| {name:<20} | {dps:>4} | {fmt_t(t_lib):>9} | {fmt_t(t_agm):>9} | "
                  f"{fmt_t(t_car):>11} | {t_car / t_lib:>10.1f}x |", flush=True)


# --- double precision ---------------------------------------------------------------------------
def run_double(n: int, grid: int, budget: float) -> list[dict[str, Any]]:
    print(f"\n## Double precision (numpy, vectorised): throughput on {n} points\n")
    rng = np.random.default_rng(0)
    a, b, c = 12.54, 0.06, -0.001
    beta = -c / b
    u = beta + (1 - beta) * rng.random(n)
    eps = np.arcsin(np.sqrt(u))
    A = rng.uniform(1.0, 100.0, n)
    B = rng.uniform(0.01, 0.9, n)
    C = -B * 10.0 ** rng.uniform(-12, -1, n) * np.where(rng.random(n) < 0.5, 1, -1)
    psi = np.linspace(-np.pi, np.pi, grid)
    v = np.linspace(-2.0, 2.0, grid)
    PSI, V = np.meshgrid(psi, v)
    out = []
    print(f"| {'function':<44} | {'time':>9} | {'points/s':>10} | {'max rel. err vs arb':>20} |")
    print(f"|{'-' * 46}|{'-' * 11}|{'-' * 12}|{'-' * 22}|")

    def acc(fd: Callable[[int], float], fa: Callable[[int], Any], k: int = 12) -> float:
        worst = 0.0
        for i in np.linspace(0, n - 1, k).astype(int):
            ref = float(fa(int(i)))
            worst = max(worst, abs(fd(int(i)) - ref) / abs(ref))
        return worst

    items: list[tuple[str, Callable[[], Any], int, float | None]] = []
    Fv = F_double(a, b, c, u)
    items.append(("elliptic.F_double(a, b, c, u)", lambda: F_double(a, b, c, u), n,
                  acc(lambda i: Fv[i], lambda i: F(Parameters(a, b, c), float(u[i]),
                                                   dps=20).value)))
    Dv = delta_phi_double(a, b, c, eps)
    items.append(("elliptic.delta_phi_double(a, b, c, eps)",
                  lambda: delta_phi_double(a, b, c, eps), n,
                  acc(lambda i: Dv[i], lambda i: delta_phi(Parameters(a, b, c), float(eps[i]),
                                                           dps=20).value)))
    Ev = twist_defect_double(A, B, C)

    def eps_ref(i: int) -> Any:
        return twist_defect(Parameters(float(A[i]), float(B[i]), float(C[i])), dps=20).epsilon.value

    good = np.flatnonzero(np.isfinite(Ev))
    worst = 0.0
    for i in good[np.linspace(0, good.size - 1, 12).astype(int)]:
        worst = max(worst, abs(Ev[i] - float(eps_ref(int(i)))) / Ev[i])
    items.append((f"tre.twist_defect_double(a, b, c) [{good.size} with a root]",
                  lambda: twist_defect_double(A, B, C), n, worst))
    items.append((f"twist.twist_grid(a, b, psi0, v0), {grid} x {grid}",
                  lambda: twist_grid(a, b, PSI, V), grid * grid, None))
    for name, f, npts, err in items:
        t = interleaved([f], budget, max_runs=20, min_runs=3)[0]
        assert t is not None
        e = "-" if err is None else f"{err:.1e}"
        print(f"| {name:<44} | {fmt_t(t):>9} | {npts / t:>10.3g} | {e:>20} |", flush=True)
        out.append({"function": name, "seconds": t, "points": npts, "points_per_s": npts / t,
                    "max_rel_err": err})
    return out


# --- command line -------------------------------------------------------------------------------
def _run(cmd: list[str], repeat: int = 1, timeout: float = 600) -> tuple[float, str, str]:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    ts, res = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        res = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True,
                             timeout=timeout, check=False)
        ts.append(time.perf_counter() - t0)
    assert res is not None
    return statistics.median(ts), res.stdout, res.stderr


def _importtime(stderr: str) -> tuple[float, list[tuple[float, str]]]:
    """Total import time (top-level imports) and the largest packages, in seconds."""
    tops = []
    for line in stderr.splitlines():
        if not line.startswith("import time:") or "|" not in line:
            continue
        _, cum, name = (x for x in line.split("|"))
        if name.startswith(" ") and not name.startswith("  "):  # top level: one space
            try:
                tops.append((int(cum) / 1e6, name.strip()))
            except ValueError:
                pass
    return sum(t for t, _ in tops), sorted(tops, reverse=True)[:6]


def run_cli(check: bool, repeat: int) -> dict[str, Any]:
    py = sys.executable
    print("\n## Command line\n")
    out: dict[str, Any] = {}
    t_py, _, _ = _run([py, "-c", "pass"], repeat)
    runs = [_importtime(_run([py, "-X", "importtime", "-m", "riemann_tre", "--help"])[2])
            for _ in range(max(3, repeat))]
    imp, top = sorted(runs, key=lambda r: r[0])[len(runs) // 2]  # the median run
    t_help, _, _ = _run([py, "-m", "riemann_tre", "--help"], repeat)
    t_F, _, _ = _run([py, "-m", "riemann_tre", "F", "--a", "12.54", "--b", "0.06", "--c",
                      "0.001", "--u", "0.3"], repeat)
    t_tw, _, _ = _run([py, "-m", "riemann_tre", "twist", "--a", "20", "--b", "0.5", "--c",
                       "-1e-12", "--dps", "1000"], repeat)
    probe = ("import sys; from riemann_tre.cli.main import main; import io, contextlib; "
             "contextlib.redirect_stdout(io.StringIO()).__enter__(); "
             "main(['twist', '--a', '20', '--b', '0.5', '--c', '-1e-12', '--dps', '1000']); "
             "sys.stderr.write(' '.join(sorted({m.split('.')[0] for m in sys.modules} & "
             "{'numpy', 'scipy', 'sympy', 'matplotlib'})))")
    _, _, heavy = _run([py, "-c", probe])
    rows = [("python -c pass (interpreter start)", t_py),
            ("import time of `riemann_tre --help` (-X importtime, median)", imp),
            ("riemann-tre --help (wall)", t_help),
            ("riemann-tre F --a 12.54 --b 0.06 --c 0.001 --u 0.3 (wall)", t_F),
            ("riemann-tre twist --a 20 --b 0.5 --c -1e-12 --dps 1000 (wall)", t_tw)]
    for name, t in rows:
        print(f"  {name:<62} {t:7.3f} s")
    print(f"  heavy packages imported by `twist`: {heavy.strip() or 'none'}")
    print("  largest imports: " + ", ".join(f"{n} {t * 1e3:.0f} ms" for t, n in top))
    out.update({"python_start": t_py, "import_time": imp, "help": t_help, "F": t_F,
                "twist_1000": t_tw, "heavy_modules_twist": heavy.strip()})
    if check:
        t_chk, so, se = _run([py, "-m", "riemann_tre", "check", "--no-progress"], 1, 1800)
        last = [ln for ln in so.splitlines() if ln.strip()][-1:] or [se.strip()[-200:]]
        print(f"  {'riemann-tre check --no-progress (wall, default precision)':<62} "
              f"{t_chk:7.3f} s   [{last[0][:70]}]")
        out["check"] = t_chk
    return out


# --- summary ------------------------------------------------------------------------------------
def summary(rows: list[Row], cli: dict[str, Any]) -> None:
    print("\n## Targets\n")
    worst: dict[str, tuple[float, int]] = {}
    for r in rows:
        if r.dps >= 50 and (r.quantity not in worst or r.ratio > worst[r.quantity][0]):
            worst[r.quantity] = (r.ratio, r.dps)
    for q, (ratio, dps) in worst.items():
        ok = "met" if ratio <= 2 else "NOT met"
        print(f"  {q:<22} lib/raw <= 2 from 50 digits up: worst {ratio:.2f} at {dps} "
              f"digits -> {ok}")
    bad = [r for r in rows if r.d_lib < r.dps]
    print(f"  every library value has all its digits: {'yes' if not bad else bad}")
    e1000 = [r for r in rows if r.quantity == "eps_S" and r.dps == 1000]
    if e1000:
        t = e1000[0].lib
        print(f"  eps_S at 1000 digits < 10 ms: {t * 1e3:.2f} ms -> "
              f"{'met' if t < 0.01 else 'NOT met'}")
    if "import_time" in cli:
        print(f"  CLI import time < 0.5 s: {cli['import_time']:.3f} s -> "
              f"{'met' if cli['import_time'] < 0.5 else 'NOT met'}; "
              f"F command {cli['F']:.3f} s, twist at 1000 digits {cli['twist_1000']:.3f} s "
              f"(interpreter alone {cli['python_start']:.3f} s)")
    if "check" in cli:
        print(f"  riemann-tre check < 60 s: {cli['check']:.1f} s -> "
              f"{'met' if cli['check'] < 60 else 'NOT met'}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dps", type=int, nargs="*", default=None)
    ap.add_argument("--quick", action="store_true", help="smoke run: 15 and 50 digits")
    ap.add_argument("--full", action="store_true", help="plain mpmath also above 300 digits")
    ap.add_argument("--budget", type=float, default=None, help="seconds per timing")
    ap.add_argument("--no-cli", action="store_true", help="skip the command-line timings")
    ap.add_argument("--no-check", action="store_true", help="skip the `check` report timing")
    ap.add_argument("--only", help="only the quantities whose name contains this text")
    ap.add_argument("--no-double", action="store_true", help="skip the numpy throughput")
    ap.add_argument("--json", help="write all measurements to this file")
    ns = ap.parse_args(argv)
    dps_list = ns.dps or ([15, 50] if ns.quick else [15, 50, 100, 300, 1000])
    budget = ns.budget if ns.budget is not None else (0.1 if ns.quick else 0.4)
    plain_max = 10**9 if ns.full else (50 if ns.quick else 300)
    print(f"riemann_tre benchmark suite -- python {sys.version.split()[0]}, python-flint "
          f"{flint.__version__}, mpmath {mpmath.__version__} ({mpmath.libmp.BACKEND}), numpy "
          f"{np.__version__}; {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.2f}")
    t0 = time.perf_counter()
    rows = run_precision_table(dps_list, budget, plain_max, 1 if ns.quick else 3, ns.only)
    if not ns.only:
        run_complete_carlson(dps_list, budget / 2)
    dbl = [] if ns.no_double else run_double(2000 if ns.quick else 100_000,
                                              100 if ns.quick else 500, budget)
    cli = {} if ns.no_cli else run_cli(not (ns.quick or ns.no_check), 1 if ns.quick else 5)
    summary(rows, cli)
    print(f"\n(suite ran in {time.perf_counter() - t0:.0f} s)")
    if ns.json:
        Path(ns.json).write_text(json.dumps({
            "precision": [r.__dict__ | {"ratio": r.ratio} for r in rows], "double": dbl,
            "cli": cli}, indent=2, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Speed and accuracy of the core quantities, as ratios measured in one run.

Run:  python benchmarks/bench_core.py [--dps 15 50 100 300 1000] [--quick]

For each precision it times, next to each other,

* F(u)             -- riemann_tre.integrals.carlson.F (Carlson R_F, R_J in Arb) vs the raw
                      python-flint evaluation of the same closed form vs plain mpmath.quad on
                      the raw integrand;
* period over delta -- closed form (riemann_tre.integrals.periods.delta_period), the general
                      path integral by the periodic trapezoid rule, and plain mpmath.quad
                      around the circle;
* eps_S            -- riemann_tre.effects.tre.twist_defect vs mpmath.findroot on mpmath.quad;

and reports medians, ratios, and the digits that are right (against a 60-digits-higher run of
the closed form).

``--front-door`` (issue 23) times the front door, :class:`riemann_tre.api.surface.Surface`,
against the raw Arb evaluation of the same number written directly in python-flint at
``dps + 10`` digits, interleaved (one batch of each per round, CPU time of this process: the
load of the shared machine falls on all alike) and reports the median of the per-round ratios:

* ``Surface.F``       -- against R_F + R_J of Eq. F-carlson with the Moebius reduction, the
                         parameters read from their decimal text at every call;
* ``Surface.period``  -- the closed form 2iS against R_F + R_J of Eq. S-carlson;
* ``Surface.twist``   -- eps_S against Newton's method on F(u) = 2 pi in raw Arb (R_F + R_J
                         and the density of omega), then ``asin(sqrt(u))``: what a user with
                         python-flint writes, without the certificate of existence and
                         uniqueness that the front door adds. Two raw baselines:

                         ``eps_S`` (the ratio to meet): raw Newton in ``ln u`` from the front
                         door's own first guess ``1.386 - 2 pi sqrt(ab)`` (Eq. 5's asymptote),
                         steps at 53 bits until one is below 10^-12, then at ``dps + 10``
                         digits until one is below 10^-(dps + 5). This is the fair baseline:
                         the same start, the same precision ladder a user would write, and the
                         raw code pays for its own evaluations as the front door does (the
                         front door: three 53-bit F in its double-precision Halley start, one
                         F at the working precision in its certificate; the raw Newton at 15
                         and 50 digits: three 53-bit F, then two (15) or three (50) at
                         ``dps + 10``; the counts are printed). Measured (CPU time, one
                         interleaved run): the three 53-bit F of the front door's start cost
                         about a third of its time at 15 digits (with scipy loaded, which
                         replaces them, the front door took 340 us instead of 500 us).

                         ``eps_S=`` (a cost reference): exactly the front door's
                         evaluations in raw Arb, three Newton steps at 53 bits and one at
                         ``dps + 10`` digits (the answer to about 30 digits: converged at
                         15, not at 50).

                         ``eps_S*`` (the earlier baseline, kept for comparison): the same raw
                         Newton started at the front door's certified root rounded to a double,
                         a start it did not pay for (two evaluations at ``dps + 10`` digits
                         against the front door's four): it measures the certificate and the
                         double-precision start together, which no raw code of the same
                         answer can skip.

At 1000 and 10,000 digits (``--dps 1000 10000``; eps_S up to 1000 digits) the same
comparison gives the front door against raw Carlson, where the front door's Landen route
must keep its lead (``benchmarks/bench_agm.py`` measures the balls alone: 3.65x at 1000
digits, 18.6x at 10,000; this comparison, conversions and all, gave 3.2x and 19x before
issue 23's front-door changes and 3.4x and 18.9x after, in one run each). No number here is
asserted by the test suite.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from collections.abc import Callable
from functools import partial
from typing import Any

import flint
import mpmath

from riemann_tre import Parameters
from riemann_tre.effects.tre import twist_defect
from riemann_tre.geometry.cycles import default_delta_radius
from riemann_tre.integrals.carlson import F, F_arb
from riemann_tre.integrals.periods import circle_period_trapezoid, delta_period

P = Parameters("12.54", "0.06", "-0.001")
U = "0.3"


def median_time(fn: Callable[[], Any], budget: float = 0.5, max_runs: int = 200) -> float:
    times: list[float] = []
    t_end = time.perf_counter() + budget
    while len(times) < 3 or (time.perf_counter() < t_end and len(times) < max_runs):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def digits(x: Any, ref: Any) -> int:
    with mpmath.workdps(1200):
        x, ref = mpmath.mpmathify(x), mpmath.mpmathify(ref)
        if x == ref:
            return 9999
        return max(0, int(-mpmath.log10(abs(x - ref) / abs(ref))))


def raw_flint_F(dps: int) -> Any:
    old = flint.ctx.prec
    flint.ctx.dps = dps + 10
    try:
        return F_arb(P, U)
    finally:
        flint.ctx.prec = old


def plain_quad_F(dps: int) -> Any:
    with mpmath.workdps(dps):
        a, b, c = P.a, P.b, P.c
        al, be = -a / b, -c / b
        u = mpmath.mpf(U)
        return mpmath.quad(lambda x: (1 - b * x) / (b * mpmath.sqrt(x * (x - be) * (1 - x) *
                                                                  (x - al))), [u, 1])


def plain_quad_period(dps: int, radius: str) -> Any:
    from riemann_tre.geometry.curve import principal_y

    with mpmath.workdps(dps):
        b = P.b
        r = mpmath.mpf(radius)

        def f(t: Any) -> Any:
            z = r * mpmath.expjpi(2 * t)
            return (1 - b * z) / b / principal_y(P, z) * 2j * mpmath.pi * z

        return mpmath.quad(f, [0, 0.25, 0.5, 0.75, 1])


def section(title: str) -> None:
    print(f"\n## {title}\n")
    print(f"{'dps':>5} {'method':<34} {'median':>11} {'ratio':>9} {'digits':>7}")


def row(dps: int, name: str, t: float, base: float, d: int) -> None:
    print(f"{dps:>5} {name:<34} {t * 1e3:>9.3f}ms {t / base:>9.2f} {min(d, dps):>7}")


# --- the front door against raw Arb (issue 23) ---------------------------------------------------
def _raw_constants(a: str, b: str, c: str) -> tuple[Any, ...]:
    A, B, C = flint.arb(a), flint.arb(b), flint.arb(c)
    return A, B, C, -A / B, -C / B


def raw_F(dps: int, a: str = "12.54", b: str = "0.06", c: str = "-0.001",
          u: Any = "0.3") -> Any:
    """F(u) of Eq. F-carlson in python-flint at ``dps + 10`` digits, from the decimal text."""
    acb = flint.acb
    old = flint.ctx.prec
    flint.ctx.dps = dps + 10
    try:
        _, B, _, al, be = _raw_constants(a, b, c)
        U = flint.arb(u) if isinstance(u, str) else u
        qa, qb = (U - al) / (1 - al), (U - be) / (1 - be)
        C = ((1 - U) / ((1 - be) * (1 - al))).sqrt()
        return C * (2 * (1 - B) / B * acb.elliptic_rf(acb(U), acb(qb), acb(qa)).real
                    + 2 * (1 - U) / 3 * acb.elliptic_rj(acb(U), acb(qb), acb(qa), acb(1)).real)
    finally:
        flint.ctx.prec = old


def raw_delta(dps: int, a: str = "12.54", b: str = "0.06", c: str = "-0.001") -> Any:
    """The period 2iS over delta (Eq. S-carlson, c < 0: the gap [0, beta]) in python-flint."""
    acb = flint.acb
    old = flint.ctx.prec
    flint.ctx.dps = dps + 10
    try:
        _, B, _, al, be = _raw_constants(a, b, c)
        r1, r2 = flint.arb(0), be
        D = ((1 - r2) * (r2 - al)).sqrt()
        pa, p1 = (r1 - al) / (r2 - al), (1 - r1) / (1 - r2)
        S = (2 * (1 - B * r2) / (B * D) * acb.elliptic_rf(acb(0), acb(pa), acb(p1)).real
             + 2 * (r2 - r1) / (3 * D) * acb.elliptic_rj(acb(0), acb(pa), acb(p1), acb(1)).real)
        return acb(0, 2 * S)
    finally:
        flint.ctx.prec = old


def raw_twist(dps: int, start: float, a: str = "20", b: str = "0.5", c: str = "-1e-12") -> Any:
    """eps_S by Newton's method on F(u) = 2 pi in python-flint from the double root
    ``start``: F' = -(1 - b u)/(b sqrt(P(u))); steps until one is below 10^-(dps + 5)."""
    old = flint.ctx.prec
    flint.ctx.dps = dps + 10
    try:
        _, B, _, al, be = _raw_constants(a, b, c)
        two_pi = 2 * flint.arb.pi()
        u = flint.arb(start)
        tol = flint.arb(10) ** (-dps - 5)
        for _ in range(50):
            f = raw_F(dps, a, b, c, u) - two_pi
            density = (1 - B * u) / (B * (u * (u - be) * (1 - u) * (u - al)).sqrt())
            step = f / density  # u_new = u - f / F'(u) = u + f / density
            u = (u + step).mid()
            if abs(step) < tol * u:
                break
        return u.sqrt().asin()
    finally:
        flint.ctx.prec = old


RAW_EVALUATIONS: dict[int, int] = {}


def raw_twist_own_start(dps: int, a: str = "20", b: str = "0.5", c: str = "-1e-12",
                        steps: tuple[int, int] | None = None) -> Any:
    """eps_S by raw Newton in ``t = ln u`` (G' = -u x density, no elliptic integral) from the
    front door's own first guess ``t = 1.386 - 2 pi sqrt(ab)``: at 53 bits while the steps
    exceed 10^-12, then at ``dps + 10`` digits until one is below 10^-(dps + 5); records the
    number of F evaluations in :data:`RAW_EVALUATIONS`. ``steps = (n53, nwork)``: exactly so
    many steps at each precision instead (a cost baseline, not a converged answer)."""
    old = flint.ctx.prec
    n = 0
    try:
        t: Any = 1.386 - 2 * math.pi * math.sqrt(float(a) * float(b))
        for stage, (prec, tol) in enumerate(((53, 1e-12), (None, None))):
            if prec is None:
                flint.ctx.dps = dps + 10
                tol_b = flint.arb(10) ** (-dps - 5)
            else:
                flint.ctx.prec = prec
                tol_b = flint.arb(tol)
            _, B, _, al, be = _raw_constants(a, b, c)
            two_pi = 2 * flint.arb.pi()
            t = flint.arb(t)
            for _ in range(50 if steps is None else steps[stage]):
                u = t.exp()
                f = raw_F_here(a, b, c, u) - two_pi
                n += 1
                dG = -u * (1 - B * u) / (B * (u * (u - be) * (1 - u) * (u - al)).sqrt())
                step = f / dG
                t = (t - step).mid()
                if steps is None and abs(step) < tol_b * abs(t):
                    break
        if steps is None:
            RAW_EVALUATIONS[dps] = n
        return t.exp().sqrt().asin()
    finally:
        flint.ctx.prec = old


def raw_F_here(a: str, b: str, c: str, U: Any) -> Any:
    """F(U) of Eq. F-carlson in python-flint at the current precision (as :func:`raw_F`)."""
    acb = flint.acb
    _, B, _, al, be = _raw_constants(a, b, c)
    qa, qb = (U - al) / (1 - al), (U - be) / (1 - be)
    C = ((1 - U) / ((1 - be) * (1 - al))).sqrt()
    return C * (2 * (1 - B) / B * acb.elliptic_rf(acb(U), acb(qb), acb(qa)).real
                + 2 * (1 - U) / 3 * acb.elliptic_rj(acb(U), acb(qb), acb(qa), acb(1)).real)


def front_door(dps_list: list[int], rounds: int = 9, budget: float = 0.05) -> dict[str, Any]:
    """Median per-round ratios front door / raw Arb (CPU time), with the digits each gives."""
    from riemann_tre import Surface

    s = Surface("12.54", "0.06", "-0.001")
    q = Surface("20", "0.5", "-1e-12")
    start = float(q.twist(dps=15).u.value)
    pairs = {
        "F": (lambda d: s.F("0.3", dps=d), lambda d: raw_F(d)),
        "delta period": (lambda d: s.period("delta", dps=d), lambda d: raw_delta(d)),
        "eps_S": (lambda d: q.twist(dps=d), lambda d: raw_twist_own_start(d)),
        "eps_S=": (lambda d: q.twist(dps=d), lambda d: raw_twist_own_start(d, steps=(3, 1))),
        "eps_S*": (lambda d: q.twist(dps=d), lambda d: raw_twist(d, start)),
    }
    out: dict[str, Any] = {}
    print(f"\n## the front door against raw Arb (CPU time, median of {rounds} interleaved "
          "rounds; eps_S=: the front door's 3 + 1 evaluations in raw Arb; eps_S*: raw Newton "
          "from the certified root, a start it did not pay for)\n")
    print(f"{'dps':>5} {'quantity':<14} {'front door':>11} {'raw Arb':>11} {'ratio':>7}")
    for dps in dps_list:
        for name, (front, raw) in pairs.items():
            if (dps > 1000 and name.startswith("eps_S")) or (dps > 50 and name == "eps_S="):
                continue  # raw Newton at 10^4 digits: minutes; eps_S=: the 15/50-digit count
            front(dps), raw(dps)  # warm the caches of both (constants, conversions)
            n = 1
            t0 = time.process_time()
            while time.process_time() - t0 < budget / 4:
                front(dps)
                n += 1
            ratios, tf, tr = [], [], []
            for _ in range(rounds):
                t0 = time.process_time()
                for _ in range(n):
                    front(dps)
                t1 = time.process_time()
                for _ in range(n):
                    raw(dps)
                t2 = time.process_time()
                tf.append((t1 - t0) / n)
                tr.append((t2 - t1) / n)
                ratios.append((t1 - t0) / max(t2 - t1, 1e-9))
            ratio = statistics.median(ratios)
            out[f"{name}@{dps}"] = ratio
            note = ""
            if name == "eps_S":
                front_n = q.twist(dps=dps).evidence["iterations"]
                note = f"  (F evaluations: front door {front_n}, raw {RAW_EVALUATIONS[dps]})"
            print(f"{dps:>5} {name:<14} {statistics.median(tf) * 1e3:>9.3f}ms "
                  f"{statistics.median(tr) * 1e3:>9.3f}ms {ratio:>7.3g}"
                  f"{f' (raw / front door {1 / ratio:.3g}x)' if ratio < 1 else ''}{note}")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dps", type=int, nargs="*", default=[15, 50, 100, 300, 1000])
    ap.add_argument("--quick", action="store_true", help="skip plain quadrature above 100 digits")
    ap.add_argument("--front-door", action="store_true",
                    help="only the front door against raw Arb (at 15 and 50 digits by default)")
    ns = ap.parse_args(argv)
    if ns.front_door:
        front_door(ns.dps if ns.dps != [15, 50, 100, 300, 1000] else [15, 50])
        return 0
    print(f"python-flint {flint.__version__}, mpmath {mpmath.__version__} "
          f"({mpmath.libmp.BACKEND}); F at (a, b, c, u) = (12.54, 0.06, -0.001, 0.3)")

    section("F(u)")
    for dps in ns.dps:
        ref = F(P, U, dps=dps + 60).value
        t_raw = median_time(partial(raw_flint_F, dps))
        t_lib = median_time(partial(F, P, U, dps=dps))
        row(dps, "raw python-flint closed form", t_raw, t_raw, digits(
            raw_flint_F(dps).mid().str(dps + 5, radius=False), ref))
        row(dps, "riemann_tre.integrals.carlson.F", t_lib, t_raw,
            digits(F(P, U, dps=dps).value, ref))
        if not (ns.quick and dps > 100):
            t_q = median_time(partial(plain_quad_F, dps), budget=0.2, max_runs=3)
            row(dps, "plain mpmath.quad (raw integrand)", t_q, t_raw,
                digits(plain_quad_F(dps), ref))
            print(f"{'':>5} -> F is {t_q / t_lib:.0f}x faster than plain mpmath.quad")

    with mpmath.workdps(30):
        radius = mpmath.nstr(default_delta_radius(P), 20)  # geometric mean of |beta| and 1
    section(f"period over delta (circle of radius {radius})")
    for dps in ns.dps:
        ref = delta_period(P, dps=dps + 60).value
        t_c = median_time(partial(delta_period, P, dps=dps))
        row(dps, "closed form 2iS (Carlson/Arb)", t_c, t_c, digits(delta_period(P, dps=dps).value,
                                                                   ref))
        if dps <= 300 or not ns.quick:
            t_t = median_time(partial(circle_period_trapezoid, P, radius, dps=dps),
                              budget=0.3, max_runs=5)
            row(dps, "path integral, periodic trapezoid", t_t, t_c,
                digits(circle_period_trapezoid(P, radius, dps=dps).value, ref))
        if not (ns.quick and dps > 100):
            t_q = median_time(partial(plain_quad_period, dps, radius), budget=0.2,
                              max_runs=3)
            got = plain_quad_period(dps, radius)
            row(dps, "plain mpmath.quad on the circle", t_q, t_c, digits(got, ref))

    section("eps_S (Theorem 1), a = 20, b = 0.5, c = -1e-12")
    q = Parameters("20", "0.5", "-1e-12")
    for dps in ns.dps:
        ref = twist_defect(q, dps=dps + 60).epsilon.value
        t_e = median_time(partial(twist_defect, q, dps=dps))
        row(dps, "riemann_tre.effects.tre.twist_defect", t_e, t_e,
            digits(twist_defect(q, dps=dps).epsilon.value, ref))
    return 0


if __name__ == "__main__":
    sys.exit(main())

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
the closed form). No number here is asserted by the test suite.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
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


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dps", type=int, nargs="*", default=[15, 50, 100, 300, 1000])
    ap.add_argument("--quick", action="store_true", help="skip plain quadrature above 100 digits")
    ns = ap.parse_args(argv)
    print(f"python-flint {flint.__version__}, mpmath {mpmath.__version__} "
          f"({mpmath.libmp.BACKEND}); F at (a, b, c, u) = (12.54, 0.06, -0.001, 0.3)")

    section("F(u)")
    for dps in ns.dps:
        ref = F(P, U, dps=dps + 60).value
        t_raw = median_time(lambda dps=dps: raw_flint_F(dps))
        t_lib = median_time(lambda dps=dps: F(P, U, dps=dps))
        row(dps, "raw python-flint closed form", t_raw, t_raw, digits(
            raw_flint_F(dps).mid().str(dps + 5, radius=False), ref))
        row(dps, "riemann_tre.integrals.carlson.F", t_lib, t_raw,
            digits(F(P, U, dps=dps).value, ref))
        if not (ns.quick and dps > 100):
            t_q = median_time(lambda dps=dps: plain_quad_F(dps), budget=0.2, max_runs=3)
            row(dps, "plain mpmath.quad (raw integrand)", t_q, t_raw,
                digits(plain_quad_F(dps), ref))
            print(f"{'':>5} -> F is {t_q / t_lib:.0f}x faster than plain mpmath.quad")

    with mpmath.workdps(30):
        radius = mpmath.nstr(default_delta_radius(P), 20)  # geometric mean of |beta| and 1
    section(f"period over delta (circle of radius {radius})")
    for dps in ns.dps:
        ref = delta_period(P, dps=dps + 60).value
        t_c = median_time(lambda dps=dps: delta_period(P, dps=dps))
        row(dps, "closed form 2iS (Carlson/Arb)", t_c, t_c, digits(delta_period(P, dps=dps).value,
                                                                   ref))
        if dps <= 300 or not ns.quick:
            t_t = median_time(lambda dps=dps: circle_period_trapezoid(P, radius, dps=dps),
                              budget=0.3, max_runs=5)
            row(dps, "path integral, periodic trapezoid", t_t, t_c,
                digits(circle_period_trapezoid(P, radius, dps=dps).value, ref))
        if not (ns.quick and dps > 100):
            t_q = median_time(lambda dps=dps: plain_quad_period(dps, radius), budget=0.2,
                              max_runs=3)
            got = plain_quad_period(dps, radius)
            row(dps, "plain mpmath.quad on the circle", t_q, t_c, digits(got, ref))

    section("eps_S (Theorem 1), a = 20, b = 0.5, c = -1e-12")
    q = Parameters("20", "0.5", "-1e-12")
    for dps in ns.dps:
        ref = twist_defect(q, dps=dps + 60).epsilon.value
        t_e = median_time(lambda dps=dps: twist_defect(q, dps=dps))
        row(dps, "riemann_tre.effects.tre.twist_defect", t_e, t_e,
            digits(twist_defect(q, dps=dps).epsilon.value, ref))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Cost of the incomplete integrals by the ascending Landen sequence against Carlson's route.

Run:  PYTHONPATH=. python benchmarks/bench_agm.py [--dps 100 300 ... 100000] [--budget S]
      [--carlson-max 10000] [--json FILE] [--png docs/agm_cost.png] [--quick]

For every precision, interleaved (one call of each per round, so that the load of the shared
machine falls on all alike; the ratio is the median of the per-round ratios):

* ``F landen``   -- :func:`riemann_tre.integrals.agm.F_ball` (the ball, at the working precision);
* ``F carlson``  -- the same closed form by python-flint's Carlson R_F and R_J (what
  :func:`riemann_tre.integrals.carlson.F_ball` does below the crossover);
* ``F lib``      -- the public :func:`riemann_tre.integrals.carlson.F` (with the hook);
* ``eps_S``      -- :func:`riemann_tre.effects.tre.twist_defect` with the hook, and with it
  switched off (``CROSSOVER_BITS`` raised) up to ``--carlson-max`` digits;
* ``periods``    -- :func:`riemann_tre.integrals.periods.sigma_period` and ``delta_period``
  (complete integrals: one AGM loop already);
* ``AGM`` and ``mul`` -- one ``arb.agm`` and one multiplication at the same precision: the
  limit of any quadratically convergent method.

Times are CPU seconds of this process by default (``--clock wall`` for wall-clock time): on
the shared two-core machine the other processes inflate wall-clock times at random.

The slopes are least-squares fits of log(time) against log(digits) from 1000 digits up.
Nothing here is asserted by the test suite (``tests/test_agm.py`` checks the digits).
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from collections.abc import Callable
from typing import Any

import flint

from riemann_tre.core.precision import working_dps
from riemann_tre.effects.tre import twist_defect
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals import agm, carlson
from riemann_tre.integrals.periods import delta_period, sigma_period

P = Parameters("12.54", "0.06", "-0.001")
U = "0.3"
OFF = 10**12  # CROSSOVER_BITS that switches the hook off
#: The clock: CPU time of this process (default; the machine is shared, and the load of the
#: other processes inflates wall-clock times by 2-5x and at random) or wall-clock time.
CLOCK: Callable[[], float] = time.process_time


def _carlson_ball(k: Any, u: flint.arb) -> flint.arb:
    """Eq. F-carlson by python-flint's R_F and R_J (the route below the crossover)."""
    acb = flint.acb
    qa = (u - k.alpha) / k.one_alpha
    C = ((1 - u) / k.prod).sqrt()
    q0, qb = acb(u), acb((u - k.beta) / k.one_beta)
    return C * (k.k1 * acb.elliptic_rf(q0, qb, acb(qa)).real
                + 2 * (1 - u) / 3 * acb.elliptic_rj(q0, qb, acb(qa), acb(1)).real)


def interleaved(fns: dict[str, Callable[[], Any]], budget: float, min_rounds: int = 3
                ) -> dict[str, float]:
    """Median time of each function, one call of each per round (in a rotating order), until
    ``budget`` seconds; ``"a/first"``: the median of the per-round ratios to the first."""
    times: dict[str, list[float]] = {k: [] for k in fns}
    for f in fns.values():  # warm caches (constants, carlson_constants)
        f()
    clock = CLOCK
    t_end = time.perf_counter() + budget
    rounds = 0
    items = list(fns.items())
    while rounds < min_rounds or time.perf_counter() < t_end:
        # rotate the order every round: the first call of a round tends to be the slowest
        for name, f in items[rounds % len(items):] + items[:rounds % len(items)]:
            t0 = clock()
            f()
            times[name].append(clock() - t0)
        rounds += 1
    out = {k: statistics.median(v) for k, v in times.items()}
    names = list(fns)
    for a in names:  # the ratio against the first entry, as the median of per-round ratios
        out[f"{a}/{names[0]}"] = statistics.median(
            x / y for x, y in zip(times[a], times[names[0]], strict=True))
    out["rounds"] = rounds
    return out


def _timed_hook(fn: Callable[[], Any], bits: int) -> Callable[[], Any]:
    def run() -> Any:
        old = agm.CROSSOVER_BITS
        agm.CROSSOVER_BITS = bits
        try:
            return fn()
        finally:
            agm.CROSSOVER_BITS = old
    return run


def measure(dps: int, budget: float, carlson_max: int) -> dict[str, Any]:
    row: dict[str, Any] = {"dps": dps}
    with working_dps(dps):
        k = carlson.carlson_constants(P)
        u = flint.arb(U)
        x, y = flint.arb(2).sqrt(), flint.arb(3).sqrt()
        fns: dict[str, Callable[[], Any]] = {"F landen": lambda: agm.F_ball(k, u)}
        if dps <= carlson_max:
            fns["F carlson"] = lambda: _carlson_ball(k, u)
        fns["AGM"] = lambda: x.agm(y)
        fns["mul"] = lambda: x * y
        got = interleaved(fns, budget)
    row.update(got)
    one = 1 if dps > 30000 else 3
    eps: dict[str, Callable[[], Any]] = {"eps_S": lambda: twist_defect(P, dps=dps)}
    if dps <= carlson_max:
        eps["eps_S carlson"] = _timed_hook(lambda: twist_defect(P, dps=dps), OFF)
    row.update(interleaved(eps, budget, min_rounds=one))
    lib: dict[str, Callable[[], Any]] = {"F lib": lambda: carlson.F(P, U, dps=dps)}
    if dps <= carlson_max:
        lib["F lib carlson"] = _timed_hook(lambda: carlson.F(P, U, dps=dps), OFF)
    lib["sigma period"] = lambda: sigma_period(P, dps=dps)
    lib["delta period"] = lambda: delta_period(P, dps=dps)
    row.update(interleaved(lib, budget, min_rounds=one))
    return row


def slope(rows: list[dict[str, Any]], key: str, lo: int = 1000) -> float | None:
    pts = [(math.log(r["dps"]), math.log(r[key])) for r in rows if key in r and r["dps"] >= lo]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


CURVES = ["F landen", "F carlson", "eps_S", "eps_S carlson", "sigma period", "delta period",
          "AGM", "mul"]


def plot(rows: list[dict[str, Any]], path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5))
    styles = {"F landen": "o-", "F carlson": "o--", "eps_S": "s-", "eps_S carlson": "s--",
              "sigma period": "^-", "delta period": "v-", "AGM": "k.-", "mul": "k.:"}
    for key in CURVES:
        pts = [(r["dps"], r[key]) for r in rows if key in r]
        if not pts:
            continue
        sl = slope(rows, key)
        label = key + (f" (slope {sl:.2f})" if sl is not None else "")
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], styles[key], label=label)
    ax.set_xlabel("decimal digits")
    ax.set_ylabel("seconds per call (median CPU time, interleaved)")
    ax.set_title(f"F(u), eps_S and the periods, a,b,c = {P.a_in}, {P.b_in}, {P.c_in}, u = {U}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dps", type=int, nargs="+",
                    default=[100, 300, 1000, 3000, 10000, 30000, 100000])
    ap.add_argument("--budget", type=float, default=1.5, help="seconds per table cell")
    ap.add_argument("--carlson-max", type=int, default=10000)
    ap.add_argument("--json", default=None)
    ap.add_argument("--png", default=None)
    ap.add_argument("--quick", action="store_true", help="100, 1000 digits, short budget")
    ap.add_argument("--clock", choices=["cpu", "wall"], default="cpu")
    args = ap.parse_args(argv)
    global CLOCK
    CLOCK = time.process_time if args.clock == "cpu" else time.perf_counter
    if args.quick:
        args.dps, args.budget = [100, 1000], 0.3
    rows = []
    print(f"a, b, c = {P.a_in}, {P.b_in}, {P.c_in}; u = {U}; CROSSOVER_BITS = "
          f"{agm.CROSSOVER_BITS}; clock: {args.clock}")
    head = ("digits", "F landen", "F carlson", "ratio", "F lib", "eps_S", "eps_S carl.",
            "ratio", "sigma per.", "delta per.", "AGM", "mul")
    print(" | ".join(f"{h:>11}" for h in head))

    def fmt(r: dict[str, Any], key: str) -> str:
        v = r.get(key)
        if v is None:
            return f"{'-':>11}"
        return f"{v * 1e3:9.3g}ms" if "/" not in key else f"{v:10.1f}x"

    for dps in args.dps:
        r = measure(dps, args.budget, args.carlson_max)
        rows.append(r)
        print(" | ".join([f"{dps:>11}", fmt(r, "F landen"), fmt(r, "F carlson"),
                          fmt(r, "F carlson/F landen"), fmt(r, "F lib"), fmt(r, "eps_S"),
                          fmt(r, "eps_S carlson"), fmt(r, "eps_S carlson/eps_S"),
                          fmt(r, "sigma period"), fmt(r, "delta period"), fmt(r, "AGM"),
                          fmt(r, "mul")]), flush=True)
    print("slopes (log t / log digits, from 1000 digits):",
          ", ".join(f"{k} {s:.2f}" for k in CURVES if (s := slope(rows, k)) is not None))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=1)
    if args.png:
        plot(rows, args.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())

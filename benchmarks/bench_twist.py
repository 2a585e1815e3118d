"""Benchmark of the twist map of Fig. 7: the vectorised grid against per-trajectory ODEs.

Times :func:`riemann_tre.mechanics.twist_map.twist_grid` on an ``n x n`` grid of initial conditions
``(psi0, dpsi/dphi|0)`` (racket, Table S1) and :func:`riemann_tre.mechanics.twist_map.twist_ode`
(``solve_ivp``, DOP853, ``rtol = 1e-10``) on a random subset of the grid points, extrapolates
the ODE cost to the whole grid and prints the speed ratio and the largest difference on the
subset. With ``--reference`` the subset is also integrated at ``rtol = 1e-13``, which shows
whether the difference is the ODE's error or the grid's.

Run from a checkout with the project installed (``pip install -e .``)::

    python benchmarks/bench_twist.py [--reference]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from riemann_tre.mechanics.twist_map import initial_c, twist_grid, twist_ode


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", type=float, default=12.54)
    ap.add_argument("--b", type=float, default=0.06)
    ap.add_argument("--n", type=int, default=500, help="grid size n x n")
    ap.add_argument("--subset", type=int, default=200, help="ODE trajectories")
    ap.add_argument("--repeat", type=int, default=3, help="grid timings (best is kept)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--reference", action="store_true", help="also integrate at rtol=1e-13")
    args = ap.parse_args(argv)
    a, b, n = args.a, args.b, args.n

    psi = np.linspace(-np.pi, np.pi, n)
    v = np.linspace(-2.0, 2.0, n)
    P, V = np.meshgrid(psi, v)
    twist_grid(a, b, P[:2, :2], V[:2, :2])  # warm up imports
    times = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        G = twist_grid(a, b, P, V)
        times.append(time.perf_counter() - t0)
    t_grid = min(times)

    rng = np.random.default_rng(args.seed)
    flat = np.flatnonzero(np.isfinite(G))
    pick = rng.choice(flat, size=min(args.subset, flat.size), replace=False)
    t0 = time.perf_counter()
    ode = np.array([twist_ode(a, b, P.flat[i], V.flat[i], rtol=1e-10) for i in pick])
    t_ode = time.perf_counter() - t0
    per_point = t_ode / pick.size
    t_ode_grid = per_point * G.size
    diff = np.abs(G.flat[pick] - ode)
    c = initial_c(a, b, P.flat[pick], V.flat[pick])

    print(f"body a = {a}, b = {b}; grid {n} x {n} = {G.size} points, "
          f"psi0 in [-pi, pi], dpsi/dphi|0 in [-2, 2]")
    print(f"twist_grid: {t_grid:.3f} s  ({1e6 * t_grid / G.size:.2f} us/point, "
          f"best of {args.repeat})")
    print(f"twist_ode (DOP853, rtol=1e-10): {1e3 * per_point:.2f} ms/point on {pick.size} "
          f"random points -> {t_ode_grid:.0f} s extrapolated to the grid")
    print(f"speed ratio: {t_ode_grid / t_grid:.0f}x")
    print(f"max |grid - ODE| on the subset: {diff.max():.2e} "
          f"(median {np.median(diff):.1e}; at c = {c[np.argmax(diff)]:.3g})")
    if args.reference:
        ref = np.array([twist_ode(a, b, P.flat[i], V.flat[i], rtol=1e-13, atol=1e-15)
                        for i in pick])
        print(f"max |grid - ODE(rtol=1e-13)|: {np.abs(G.flat[pick] - ref).max():.2e}; "
              f"max |ODE(1e-10) - ODE(1e-13)|: {np.abs(ode - ref).max():.2e}")


if __name__ == "__main__":
    main()

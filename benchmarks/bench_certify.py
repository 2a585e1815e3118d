"""Cost of the certified proofs: time and leaf counts, as ratios in one run.

Run:  python benchmarks/bench_certify.py [--quick]

1. The target: |h| <= M(1/2) on (|beta|, 1/2] for the racket (a = 12.54, b = 0.06) over the
   whole c range of Theorem 1 (target < 10 s on 2 cores), proof + independent check.
2. How sharp the constant can be made: |h| <= K for K from m = 3.879 down to 2.65 (the true
   sup is 2.648...), with the corner split X: leaves and time per K.
3. The region grows: a in [12.54, 12.54 * 2^k] (b = 0.06), i.e. ab up to 0.75 * 2^k, in one
   chart coordinate: leaves and time per k, and the ratio to the single racket point.
4. A ladder of ab (b = 1/2) with contiguous intervals: where the bound is proved, where it
   fails (certified counterexample), where it is undecided within 400 leaves.

No number here is asserted by the test suite.
"""

from __future__ import annotations

import argparse
import time
from fractions import Fraction

from riemann_tre.certify.bnb import prove
from riemann_tre.certify.checker import check
from riemann_tre.certify.registry import build


def run(cid: str, region: dict | None = None, max_leaves: int = 20000
        ) -> tuple[str, int, float, float]:
    t0 = time.perf_counter()
    proof = prove(build(cid, region), max_leaves=max_leaves)
    t1 = time.perf_counter()
    code = check(proof.certificate().data).code if proof.status != "undecided" else -1
    t2 = time.perf_counter()
    status = proof.status if code in (0, -1) else f"{proof.status} (checker {code})"
    return status, proof.n_leaves, t1 - t0, t2 - t1


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()

    print("1. |h| <= M(1/2), racket, whole c range of Theorem 1")
    st, n, tp, tc = run("h_bound")
    base = tp
    print(f"   {st}: {n} leaves, prove {tp * 1e3:.1f} ms, check {tc * 1e3:.1f} ms "
          f"(target 10 s: {'met' if tp + tc < 10 else 'MISSED'})")

    print("2. |h| <= K (racket): leaves and time as K approaches sup |h| = 2.648")
    Ks = ["3.879", "3", "2.8", "2.7", "2.66", "2.65"]
    for K in Ks[:3] if args.quick else Ks:
        for X in ("1/10", "1/100", "1/1000"):
            st, n, tp, tc = run("h_bound", {"K": K, "X": X}, max_leaves=3000)
            print(f"   K = {K:6s} X = {X:7s}: {st:9s} {n:5d} leaves  prove {tp:6.2f} s  "
                  f"check {tc:6.2f} s  ({tp / base:8.0f} x the racket proof)")

    print("3. the region grows: a in [12.54, 12.54 * 2^k], b = 0.06")
    for k in range(0, 5 if args.quick else 13):
        hi = Fraction("12.54") * 2**k
        st, n, tp, tc = run("h_bound", {"a": (Fraction("12.54"), hi)})
        print(f"   ab up to {float(hi) * 0.06:8.2f}: {st:9s} {n:5d} leaves  prove {tp:6.3f} s  "
              f"check {tc:6.3f} s  ({tp / base:6.0f} x)")

    print("4. ladder of ab, b = 1/2, contiguous intervals (max 400 leaves each)")
    ladder = ["0.001", "0.003", "0.01", "0.03", "0.1", "0.3", "1", "3", "10", "30", "100",
              "300", "1000"]
    for lo, hi in zip(ladder, ladder[1:]):
        reg = {"a": (Fraction(lo) * 2, Fraction(hi) * 2), "b": "1/2"}
        st, n, tp, tc = run("h_bound", reg, max_leaves=400)
        print(f"   ab in [{lo:>5s}, {hi:>5s}]: {st:9s} {n:4d} leaves  {tp + tc:6.2f} s")


if __name__ == "__main__":
    main()

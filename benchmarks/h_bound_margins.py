r"""The true margin of ``h_bound`` at the undecided cells of an atlas (issue 22, H-hb step 1).

For each undecided cell of ``FOLDER/h_bound/index.json``, at its four corners and its centre
(a corner on ``x = 0`` is moved to ``x = 2^-12``, the edge strip's side), this measures

* ``lim``: the infimum of :math:`h` reached as :math:`c \to 0^+` and :math:`u \downarrow |c/b|`,
  :math:`h_2(0) + 2\ln(2/(1+\sqrt2))`, with the closed form
  :math:`h_2(0) = 2\ln 2 - \ln(1 + \eta) - 2b\arctan(\sqrt\eta)/\sqrt\eta`, :math:`\eta = b/a`
  (docs/realbodies.md, lemma A0);
* ``grid``: the extreme values of :math:`h` over a grid of :math:`s = c/c_T` (both signs,
  :math:`|s|` from 1 down to :math:`2^{-40}`) and :math:`u \in\, ]|c/b|, 1/2]` (a log grid), each
  an Arb ball of the Carlson form at exact points (:func:`riemann_tre.certify.boxes.h`);
* the margin :math:`M(1/2) - \sup|h|` (negative: the statement is false at that body);
* ``corner``: the lower end of the corner enclosure the branch and bound works with
  (:func:`riemann_tre.certify.boxes.h_corner`, ``X = 1/40``) on the small box
  :math:`s \in [2^{-21}, 2^{-20}]`, :math:`\rho \in [1/2, 1]` at the centre's exact
  :math:`(a, b)`, against the true values there: the width the search cannot split away.

``python benchmarks/h_bound_margins.py [--atlas atlas] [--json out.json]``; floats in the
table, Arb balls underneath. Evidence, not a proof: the proofs are the certificates.
"""

from __future__ import annotations

import argparse
import json
import math
from fractions import Fraction
from pathlib import Path

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.core.precision import working_dps

arb = flint.arb
EDGE = Fraction(1, 4096)
S_GRID = [Fraction(1, 2**k) for k in (0, 1, 3, 6, 10, 15, 20, 30, 40)]
RHO_GRID = [Fraction(k, 16) for k in range(1, 16)] + [Fraction(255, 256), Fraction(4095, 4096)]


def h2_zero(a: Fraction, b: Fraction) -> float:
    """The closed form of h2(0) (lemma A0), in floats."""
    eta = float(b / a)
    return (2 * math.log(2) - math.log1p(eta)
            - 2 * float(b) * math.atan(math.sqrt(eta)) / math.sqrt(eta))


def extremes(a: Fraction, b: Fraction) -> tuple[float, float]:
    """min and max of h over the grid (float ends of Arb balls)."""
    lo, hi = math.inf, -math.inf
    A, B = bx.exact(a), bx.exact(b)
    u0 = bx.exact(Fraction(1, 2))
    for sgn in (1, -1):
        for s in S_GRID:
            c = bx.c_of_s(bx.exact(sgn * s), A, B, u0)
            babs = abs(c / B)
            us = [babs / bx.exact(r) for r in RHO_GRID]
            us += [bx.exact(Fraction(1, 2**k)) for k in range(1, 40)]
            for u in us:
                if not (u > babs and u <= u0):
                    continue
                umb = u + c / B
                v = bx.h(A, B, c, u, u_minus_beta=umb)
                if v.is_finite():
                    lo, hi = min(lo, float(v.mid())), max(hi, float(v.mid()))
    return lo, hi


def points(r: dict) -> list[tuple[str, Fraction, Fraction]]:
    x0, x1 = max(Fraction(r["x"][0]), EDGE), Fraction(r["x"][1])
    y0, y1 = max(Fraction(r["y"][0]), EDGE), Fraction(r["y"][1])
    x1 = min(x1, 1 - EDGE)
    out = []
    for name, x, y in (("x0y0", x0, y0), ("x0y1", x0, y1), ("x1y0", x1, y0), ("x1y1", x1, y1),
                       ("mid", (x0 + x1) / 2, (y0 + y1) / 2)):
        a = x / (1 - x)
        out.append((name, a, y / (a + 2)))
    return out


def corner_lower(a: Fraction, b: Fraction) -> float:
    """Lower end of the corner enclosure on a small box at the exact (a, b)."""
    A, B = bx.exact(a), bx.exact(b)
    s = bx.ball((Fraction(1, 2**21), Fraction(1, 2**20)))
    rho = bx.ball((Fraction(1, 2), Fraction(1)))
    v = bx.h_corner(A, B, s, rho, bx.exact(Fraction(1, 2)), bx.exact(Fraction(1, 40)))
    return float(v.lower()) if v.is_finite() else -math.inf


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--atlas", default="atlas")
    ap.add_argument("--json", default=None)
    ap.add_argument("--all-points", action="store_true", help="print every point")
    args = ap.parse_args()
    index = json.loads((Path(args.atlas) / "h_bound" / "index.json").read_text())
    m = 2 * math.log(1 + math.sqrt(2)) / math.sqrt(0.5) + 2 * math.log(2)
    k0 = 2 * math.log(2 / (1 + math.sqrt(2)))
    rows = []
    with working_dps(30):
        for r in index["cells"]:
            if r["verdict"] != "undecided" or (Fraction(r["x"][1]) > Fraction(1, 2)):
                continue  # the undecided cells at a -> infinity and b -> 0 are edge strips
            for name, a, b in points(r):
                lo, hi = extremes(a, b)
                lim = h2_zero(a, b) + k0
                sup = max(hi, -min(lo, lim))
                rows.append({"cell": r["key"], "reason": r.get("reason", ""), "point": name,
                             "a": float(a), "b": float(b), "eta": float(b / a),
                             "inf_grid": lo, "inf_limit": lim, "sup_grid": hi,
                             "margin": m - sup,
                             "corner_lower": corner_lower(a, b) if name == "mid" else None})
    for row in rows:
        if args.all_points or row["point"] == "mid":
            cl = "" if row["corner_lower"] is None else f" corner_lo {row['corner_lower']:8.3f}"
            print(f"{row['cell']:28s} {row['point']:4s} a {row['a']:.3e} b {row['b']:.4f} "
                  f"eta {row['eta']:9.2f} inf {min(row['inf_grid'], row['inf_limit']):7.3f} "
                  f"sup {row['sup_grid']:6.3f} margin {row['margin']:7.3f}{cl}")
    cells = {}
    for row in rows:
        cells.setdefault(row["cell"], []).append(row["margin"])
    neg = sum(1 for v in cells.values() if max(v) < 0)
    mixed = sum(1 for v in cells.values() if min(v) < 0 <= max(v))
    pos = sum(1 for v in cells.values() if min(v) >= 0)
    print(f"{len(cells)} cells: margin < 0 at all 5 points {neg}, mixed {mixed}, "
          f">= 0 at all 5 points {pos}; smallest positive margin "
          f"{min((x for v in cells.values() for x in v if x >= 0), default=float('nan')):.4f}")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()

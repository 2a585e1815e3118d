r"""Why the Dzhanibekov bound ``dzh_h_bound`` is undecided on atlas cells (issue 22).

For a sample of the atlas's undecided cells, two numbers side by side:

* **the margin**: the true :math:`\max_{0 < c \le 1/10} |h(c)| - 2\ln 2` at the cell's four
  corners and its centre, from mpmath quadrature of the definition at 30 digits,
  :math:`h(c) = \int_0^1 Q(x)\sqrt{x/(x + p)}\,dx`, :math:`p = c/b`, :math:`Q = (G - 1)/x` in
  the cancellation-free form :math:`((1 - 2b - \eta) + x(b^2 + \eta))/(D(N + D))`
  (:math:`N = 1 - bx`, :math:`D = \sqrt{(1-x)(1+\eta x)}`, :math:`\eta = b/a`), maximised over
  :math:`c = 10^{-1} 2^{-k/2}`, :math:`k = 0..80`, and the limit :math:`c \to 0`
  (:math:`h_2(0) = \int_0^1 Q`); which side is tight (``+``: :math:`h \to 2\ln 2`, ``-``);
* **the enclosures**: the branch and bound of the cell (the campaign's 300 leaves) and, on its
  undecided leaves, the c interval, the upper end of the prover's bound of
  :math:`q = |h| - 2\ln 2` and the true :math:`q` at the leaf's midpoint (the excess is the
  enclosure's overestimate).

``python benchmarks/dzh_margins.py [--atlas DIR] [--sample N] [--seed S] [--leaves L]``;
evidence only (the quadrature is not an enclosure). Writes a Markdown table to stdout. The
table of docs/realbodies.md ("The Dzhanibekov bound") is ``--sample 16`` on the first
campaign's folder and the code of 564b8a7 (``git show 564b8a7:atlas/dzh_h_bound/index.json``
into ``DIR/dzh_h_bound/index.json``: the rerun left no cell undecided for want of a proof);
with today's corner-body enclosure the search proves those cells in one leaf.
"""

from __future__ import annotations

import argparse
import json
import random
from fractions import Fraction
from pathlib import Path

import mpmath

TWO_LN2 = 2 * mpmath.log(2)


def h_quad(a: Fraction, b: Fraction, c: Fraction | int) -> mpmath.mpf:
    """:math:`h(c)` by quadrature of the definition (:math:`c = 0`: the limit
    :math:`h_2(0)`)."""
    A, B = mpmath.mpf(a.numerator) / a.denominator, mpmath.mpf(b.numerator) / b.denominator
    eta = B / A
    p = mpmath.mpf(Fraction(c).numerator) / Fraction(c).denominator / B

    def f(x: mpmath.mpf) -> mpmath.mpf:
        D = mpmath.sqrt((1 - x) * (1 + eta * x))
        Q = ((1 - 2 * B - eta) + x * (B * B + eta)) / (D * (1 - B * x + D))
        return Q if p == 0 else Q * mpmath.sqrt(x / (x + p))

    pts = [0, 1] if p == 0 or p >= 1 else [0, p, 1]
    return mpmath.quad(f, pts)


def margin(a: Fraction, b: Fraction) -> tuple[mpmath.mpf, str, mpmath.mpf]:
    r"""(:math:`\max_c |h(c)| - 2\ln 2`, the tight side, the c of the maximum) at one body."""
    best, side, at = None, "", mpmath.mpf(0)
    for k in [*range(81), None]:
        c = Fraction(0) if k is None else Fraction(mpmath.nstr(
            mpmath.mpf(1) / 10 / mpmath.sqrt(2) ** k, 25))
        v = h_quad(a, b, c)
        q = abs(v) - TWO_LN2
        if best is None or q > best:
            best, side, at = q, "+" if v > 0 else "-", mpmath.mpf(c.numerator) / c.denominator
    assert best is not None
    return best, side, at


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--atlas", default="atlas")
    ap.add_argument("--sample", type=int, default=24)
    ap.add_argument("--seed", type=int, default=22)
    ap.add_argument("--leaves", type=int, default=300)
    ap.add_argument("--no-bnb", action="store_true", help="margins only")
    ns = ap.parse_args()
    mpmath.mp.dps = 30
    from riemann_tre.sweep.verdicts import Cell, cell_box

    idx = json.loads((Path(ns.atlas) / "dzh_h_bound" / "index.json").read_text())
    und = [r for r in idx["cells"] if r["verdict"] == "undecided"
           and str(r.get("reason", "")).startswith("no proof")]
    random.Random(ns.seed).shuffle(und)
    print("| cell | a | b | max_c abs(h) - 2 ln 2 at the corners and centre (side, c of the max)"
          " | leaves: c widths of the undecided ones | prover's ub of q - true q (mid) |")
    print("|---|---|---|---|---|---|")
    for r in sorted(und[:ns.sample], key=lambda r: (Fraction(r["x"][0]), Fraction(r["y"][0]))):
        cell = Cell.from_json(r)
        box = cell_box(cell)
        pts = []
        for x, y in ((cell.x0, cell.y0), (cell.x1, cell.y0), (cell.x0, cell.y1),
                     (cell.x1, cell.y1), ((cell.x0 + cell.x1) / 2, (cell.y0 + cell.y1) / 2)):
            a = x / (1 - x)
            pts.append(margin(a, y / (a + 2)))
        marg = ", ".join(f"{mpmath.nstr(q, 3)} ({s}, {mpmath.nstr(c, 2)})" for q, s, c in pts)
        lv, ex = "", ""
        if not ns.no_bnb:
            from riemann_tre.certify.bnb import prove
            from riemann_tre.certify.registry import build
            from riemann_tre.core.precision import working_dps

            pr = prove(build("dzh_h_bound", {**box, "c_max": "1/10"}), max_leaves=ns.leaves)
            und_l = [lf for lf in pr.leaves if lf.status == "undecided"]
            ws = sorted(float(lf.box["c"][1] - lf.box["c"][0]) for lf in und_l)
            lv = (f"{pr.status}, {pr.n_leaves} proved, {len(und_l)} pending; c widths "
                  f"{ws[0]:.1e}..{ws[-1]:.1e}" if ws else f"{pr.status}, {pr.n_leaves} leaves")
            exs = []
            for lf in und_l[:6]:
                mid = {k: (lo + hi) / 2 for k, (lo, hi) in lf.box.items()}
                tq = abs(h_quad(mid["a"], mid["b"], mid["c"])) - TWO_LN2
                with working_dps(15):
                    bd = pr.inequality.upper(lf.chart, lf.box)
                ub = float(bd.upper()) if bd.is_finite() else float("inf")
                exs.append(f"[{float(lf.box['c'][0]):.1e}, {float(lf.box['c'][1]):.1e}]: "
                           f"{ub - float(tq):.2g}")
            ex = "; ".join(exs)
        print(f"| `{cell.key}` | {float(box['a'][0]):.3g}..{float(box['a'][1]):.3g} | "
              f"{float(box['b'][0]):.3g}..{float(box['b'][1]):.3g} | {marg} | {lv} | {ex} |",
              flush=True)


if __name__ == "__main__":
    main()

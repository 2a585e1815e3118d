r"""The certificate checker: re-evaluate every leaf with Arb, check the tiling, no search.

Kept small and separate from the search (:mod:`.bnb`) so that it can be read in one sitting.
It trusts only the enclosure functions of :mod:`.inequalities` / :mod:`.boxes` (rebuilt
from the claim id and the region written in the certificate) and exact rational arithmetic.

Exit codes of :func:`check` (and of ``riemann-tre verify``):

* ``0`` -- the certificate stands (a proof: every leaf passes and the leaves tile every
  chart; a disproof: the counterexample point lies in its chart and q > 0 there);
* ``3`` -- a leaf (or the counterexample) fails its re-evaluation;
* ``2`` -- malformed: unreadable, unknown claim, charts that are not the claim's charts for
  the stated region (e.g. a widened domain), leaves outside their chart, overlapping leaves,
  or leaves that do not cover their chart (a gap).

The tiling test: leaves are boxes inside the chart, pairwise with disjoint interiors, whose
volumes (in the chart's non-degenerate coordinates, exactly in rationals) add up to the
chart's volume; a finite union of closed boxes of full volume is the whole closed box.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from riemann_tre.certify import registry
from riemann_tre.certify.boxes import to_fraction
from riemann_tre.core.precision import working_dps

OK, LEAF_FAILS, MALFORMED = 0, 3, 2

__all__ = ["CheckResult", "check", "check_file"]


@dataclass
class CheckResult:
    """``code`` (0 / 3 / 2) and the reasons, one line each."""

    code: int
    messages: list[str] = field(default_factory=list)

    def __str__(self) -> str:
        head = {OK: "certificate stands", LEAF_FAILS: "a leaf fails",
                MALFORMED: "malformed or not covering"}[self.code]
        return "\n".join([head, *self.messages])


def _box(d: dict[str, list[str]]) -> dict[str, tuple[Fraction, Fraction]]:
    return {k: (Fraction(lo), Fraction(hi)) for k, (lo, hi) in d.items()}


def _inside(box: dict[str, tuple[Fraction, Fraction]],
            dom: dict[str, tuple[Fraction, Fraction]]) -> bool:
    return box.keys() == dom.keys() and all(
        dom[k][0] <= lo <= hi <= dom[k][1] for k, (lo, hi) in box.items())


def _tiles(leaves: list[dict[str, tuple[Fraction, Fraction]]],
           dom: dict[str, tuple[Fraction, Fraction]]) -> str | None:
    """None when ``leaves`` tile ``dom``; else the reason."""
    wide = [k for k, (lo, hi) in dom.items() if hi > lo]

    def vol(b: dict[str, tuple[Fraction, Fraction]]) -> Fraction:
        v = Fraction(1)
        for k in wide:
            v *= b[k][1] - b[k][0]
        return v

    for b in leaves:
        if any(b[k][1] <= b[k][0] for k in wide):
            return f"a leaf is flat in a coordinate of the chart: {b}"
    # sort along the coordinate in which the leaves are thinnest (relative to the chart), so
    # that the scan for overlaps stops early
    def thinness(k: str) -> Fraction:
        return sum(((b[k][1] - b[k][0]) / (dom[k][1] - dom[k][0]) for b in leaves), Fraction(0))

    key = min(wide, key=thinness) if wide else None
    order = sorted(range(len(leaves)), key=lambda i: leaves[i][key][0] if key else 0)
    for n, i in enumerate(order):
        bi = leaves[i]
        for j in order[n + 1:]:
            bj = leaves[j]
            if key is not None and bj[key][0] >= bi[key][1]:
                break
            if all(bi[k][0] < bj[k][1] and bj[k][0] < bi[k][1] for k in wide):
                return f"two leaves overlap: {bi} and {bj}"
    total = sum((vol(b) for b in leaves), Fraction(0))
    if total != vol(dom):
        return f"the leaves cover {float(total / vol(dom)):.6g} of the chart: a gap"
    return None


def check(data: dict[str, Any]) -> CheckResult:
    """Check a certificate dictionary (see :mod:`.certificate` for the format).

    Examples
    --------
    >>> from riemann_tre.certify.bnb import prove
    >>> cert = prove(registry.build("thm1_upper_corrected")).certificate()
    >>> check(cert.data).code
    0
    >>> cert.data["leaves"].pop()  # doctest: +ELLIPSIS
    {...}
    >>> print(check(cert.data))  # doctest: +ELLIPSIS
    malformed or not covering
    ...a gap
    """
    from riemann_tre.certify import krawczyk

    if isinstance(data, dict) and data.get("format") == krawczyk.FORMAT:
        return CheckResult(*krawczyk.check(data))  # an existence-and-uniqueness certificate
    try:
        if data.get("format") != "riemann_tre-certificate/1":
            return CheckResult(MALFORMED, [f"unknown format {data.get('format')!r}"])
        region = {k: (v[0], v[1]) for k, v in data["region"].items()}
        ineq = registry.build(data["claim"], region)
        charts = {c["name"]: _box(c["domain"]) for c in data["charts"]}
        leaves = [(lf["chart"], _box(lf["box"]), lf) for lf in data["leaves"]]
        dps = int(data["dps"])
        verdict = data["verdict"]
    except (KeyError, TypeError, ValueError, ZeroDivisionError) as exc:
        return CheckResult(MALFORMED, [f"unreadable certificate: {exc!r}"])
    expected = {c.name: dict(c.domain) for c in ineq.charts}
    if charts != expected:
        return CheckResult(MALFORMED, ["the charts are not those of the claim on its region "
                                       f"(expected {expected}, got {charts})"])
    msgs: list[str] = []
    with working_dps(dps):
        if verdict == "fails":
            cex = data.get("counterexample") or {}
            try:
                pt = {k: (Fraction(v), Fraction(v)) for k, v in cex["point"].items()}
                name, lower = cex["chart"], Fraction(cex["lower"])
            except (KeyError, TypeError, ValueError) as exc:
                return CheckResult(MALFORMED, [f"bad counterexample: {exc!r}"])
            if name not in expected or not _inside(pt, expected[name]):
                return CheckResult(MALFORMED, ["the counterexample is outside its chart"])
            val = ineq.at_point(name, pt)
            if not (lower > 0 and val > 0 and to_fraction(val.lower()) >= lower):
                return CheckResult(LEAF_FAILS, [f"counterexample not confirmed: q = {val}"])
            return CheckResult(OK, [f"counterexample confirmed: q = {val} > 0 at {cex['point']}"])
        if verdict != "proved":
            return CheckResult(MALFORMED, [f"verdict {verdict!r} is not a proof or a disproof"])
        for name, box, _ in leaves:
            if name not in expected or not _inside(box, expected[name]):
                return CheckResult(MALFORMED, [f"leaf outside its chart: {name} {box}"])
        for name in expected:
            why = _tiles([b for n, b, _ in leaves if n == name], expected[name])
            if why:
                return CheckResult(MALFORMED, [f"chart {name}: {why}"])
        for name, box, lf in leaves:
            try:
                stored = Fraction(lf["upper"])
            except (KeyError, ValueError):
                return CheckResult(MALFORMED, [f"leaf without a numeric upper bound: {lf}"])
            ub = ineq.upper(name, box)
            if not (stored < 0 and ub < 0 and to_fraction(ub.upper()) <= stored):
                msgs.append(f"leaf {name} {lf['box']}: re-evaluated upper bound "
                            f"{ub.upper()} vs stored {lf['upper']}")
                return CheckResult(LEAF_FAILS, msgs)
    return CheckResult(OK, [f"{len(leaves)} leaves re-evaluated; they tile "
                            f"{len(expected)} chart(s)"])


def check_file(path: str) -> CheckResult:
    """:func:`check` on a JSON file (2 when the file cannot be read)."""
    try:
        with open(path) as fh:
            data = json.load(fh)
    except (OSError, ValueError) as exc:
        return CheckResult(MALFORMED, [f"cannot read {path}: {exc}"])
    if not isinstance(data, dict):
        return CheckResult(MALFORMED, ["not a JSON object"])
    return check(data)

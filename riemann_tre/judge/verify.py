"""Judge a certificate: bind it to its statement, check the tiling, prove every leaf again.

The verdict is the checker's own: it rebuilds the statement and the charts of the claim from
the certificate's region with its specs (:mod:`.claims_h`, :mod:`.claims_steps`,
:mod:`riemann_tre.judge.claims_flip`), refuses a certificate whose statement, charts or
canonical hash differ from them, checks that the leaves tile every chart exactly
(:mod:`.tiling`) and proves ``q < 0`` on every leaf with its own enclosures (:mod:`.omega`),
bisecting a leaf where its enclosure is too wide. A ``fails`` certificate is judged by the
checker's value of ``q`` at the counterexample point. The prover's stored bounds are not
trusted (they are only compared).

Exit codes: ``0`` the certificate stands; ``3`` a leaf or the counterexample fails; ``2`` the
certificate is malformed, unknown, or does not prove the statement it names.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

import flint

from riemann_tre.judge.spec import SPECS, Box, Interval, Region, Spec
from riemann_tre.judge.tiling import inside, tiling_gap
from riemann_tre.lock import PRECISION_LOCK

OK, FAILS, MALFORMED = 0, 3, 2
LEAF_PREC, POINT_PREC = 64, 128
MAX_SPLITS = 1024  # bisections per certificate before a leaf is declared unproved

__all__ = ["FAILS", "MALFORMED", "OK", "Verdict", "canonical_hash", "check", "check_file",
           "specs", "statement", "trusted_base"]


@dataclass
class Verdict:
    """The checker's verdict: ``code`` (0 / 3 / 2) and what it says, one line each."""

    code: int
    claim: str = "?"
    statement: str = ""
    region: dict[str, list[str]] = field(default_factory=dict)
    verdict: str = "?"
    lines: list[str] = field(default_factory=list)
    #: the trusted base the verdict rests on (``None``: this checker's, :func:`trusted_base`)
    base: str | None = None

    def __str__(self) -> str:
        head = {OK: "certificate stands", FAILS: "certificate fails",
                MALFORMED: "certificate refused"}[self.code]
        reg = ", ".join(f"{k} = {v[0]}" if v[0] == v[1] else f"{k} in [{v[0]}, {v[1]}]"
                        for k, v in self.region.items())
        out = [head, f"claim: {self.claim}", f"statement: {self.statement}",
               f"region: {reg}", f"verdict: {self.verdict}", *self.lines,
               f"trusted base: {self.base or trusted_base()}"]
        return "\n".join(out)


@contextmanager
def precision(bits: int) -> Iterator[None]:
    """python-flint's working precision for one block (restored after it), holding the
    process-wide precision lock (:mod:`riemann_tre.lock`) so that other threads' work does not
    interleave with it."""
    with PRECISION_LOCK:
        old = flint.ctx.prec
        flint.ctx.prec = bits
        try:
            yield
        finally:
            flint.ctx.prec = old


def specs() -> dict[str, Spec]:
    """Every claim the checker states (its claim modules register on first use)."""
    from riemann_tre.judge import claims_flip, claims_h, claims_steps  # noqa: F401

    return SPECS



def _fraction(x: Any) -> Fraction:
    if not isinstance(x, str | int) or isinstance(x, bool):
        raise ValueError(f"an exact rational as a string was expected, got {x!r}")
    return Fraction(x)


def _box(d: Any) -> dict[str, Interval]:
    out = {}
    for k, v in d.items():
        lo, hi = _fraction(v[0]), _fraction(v[1])
        if lo > hi:
            raise ValueError(f"empty interval for {k}: [{lo}, {hi}]")
        out[str(k)] = (lo, hi)
    return out


def _text(q: Fraction) -> str:
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def _region_json(region: Region) -> dict[str, list[str]]:
    return {k: [_text(lo), _text(hi)] for k, (lo, hi) in sorted(region.items())}


def statement(claim: str, region: Region) -> str:
    """The checker's statement of ``claim`` on ``region`` (``KeyError`` if unknown)."""
    return specs()[claim].statement(region)


def canonical_hash(claim: str, region: Region) -> str:
    """SHA-256 of the canonical inequality: claim, reference, statement, region and charts
    as the checker states them."""
    spec = specs()[claim]
    charts = {n: _region_json(d) for n, d in sorted(spec.charts(region).items())}
    blob = json.dumps({"claim": claim, "reference": spec.reference,
                       "statement": spec.statement(region), "region": _region_json(region),
                       "charts": charts}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()


def trusted_base() -> str:
    """The checker's modules with their line counts (the one module outside the subpackage it
    imports, the precision lock, included), and Arb's version."""
    here = Path(__file__).parent
    files = sorted(here.glob("*.py")) + [here.parent / "lock.py"]
    n = sum(len(f.read_text().splitlines()) for f in files)
    return (f"riemann_tre.judge ({len(files) - 1} modules) + riemann_tre.lock, {n} lines; "
            "python-flint "
            f"{getattr(flint, '__version__', '?')} (Arb/FLINT "
            f"{getattr(flint, '__FLINT_VERSION__', '?')}) + the Python standard library")


def _upper(spec: Spec, region: Region, chart: str, box: Box) -> flint.arb:
    try:
        return spec.upper(region, chart, box)
    except (ValueError, ZeroDivisionError, ArithmeticError):
        return flint.arb(0, "inf")


def _prove_leaf(spec: Spec, region: Region, chart: str, box: Box, dom: Box,
                budget: list[int]) -> bool:
    """``q < 0`` on ``box``: the spec's bound, bisected (widest relative side first) until
    every piece is decided, within the certificate's shared ``budget`` of bisections."""
    todo = [dict(box)]
    while todo:
        b = todo.pop()
        ub = _upper(spec, region, chart, b)
        if ub < 0:
            continue
        wide = [k for k in b if b[k][1] > b[k][0]]
        if not wide or budget[0] <= 0:
            return False
        budget[0] -= 1
        k = max(wide, key=lambda k: (b[k][1] - b[k][0]) / (dom[k][1] - dom[k][0]))
        mid = (b[k][0] + b[k][1]) / 2
        todo += [{**b, k: (b[k][0], mid)}, {**b, k: (mid, b[k][1])}]
    return True


def check(data: Any, leaves: bool = True) -> Verdict:
    """Judge a certificate dictionary (formats ``riemann_tre-certificate/1`` and
    ``riemann_tre-krawczyk/1``); ``leaves=False`` stops after the statement, hash, chart and
    tiling tests (code 0 then means only that the certificate is bound to its statement)."""
    if isinstance(data, dict) and data.get("format") == "riemann_tre-krawczyk/1":
        from riemann_tre.judge.krawczyk import check_krawczyk

        return check_krawczyk(data)
    v = Verdict(MALFORMED)
    try:
        if data.get("format") != "riemann_tre-certificate/1":
            v.lines.append(f"unknown format {data.get('format')!r}")
            return v
        v.claim, v.verdict = str(data["claim"]), str(data["verdict"])
        region = _box(data["region"])
        v.region = _region_json(region)
        known = specs()
        if v.claim not in known:
            v.lines.append(f"the checker has no statement of the claim {v.claim!r}")
            return v
        spec = known[v.claim]
        expected = spec.charts(region)
        v.statement = spec.statement(region)
        given = {str(c["name"]): _box(c["domain"]) for c in data["charts"]}
        boxes = [(str(lf["chart"]), _box(lf["box"])) for lf in data["leaves"]]
    except (KeyError, TypeError, ValueError, AttributeError, ZeroDivisionError) as exc:
        v.lines.append(f"unreadable certificate or region: {exc!r}")
        return v
    if data.get("statement") != v.statement:
        v.lines.append("the certificate's statement is not the claim's on its region: "
                       f"{data.get('statement')!r}")
        return v
    if data.get("hash") != canonical_hash(v.claim, region):
        v.lines.append("the certificate's hash is not the canonical inequality's")
        return v
    if given != expected:
        v.lines.append(f"the charts are not the claim's on its region (expected {expected})")
        return v
    if not leaves:
        v.code = OK
        v.lines.append("bound to its statement (statement, hash and charts are the checker's)")
        return v
    if v.verdict == "fails":
        return _judge_counterexample(spec, region, expected, data, v)
    if v.verdict != "proved":
        v.lines.append(f"verdict {v.verdict!r} is neither a proof nor a disproof")
        return v
    for name, dom in expected.items():
        gap = tiling_gap([b for n, b in boxes if n == name], dom)
        if gap:
            v.lines.append(f"chart {name}: {gap}")
            return v
    if any(n not in expected for n, _ in boxes):
        v.lines.append("a leaf names a chart the claim does not have")
        return v
    budget = [MAX_SPLITS]
    with precision(LEAF_PREC):
        for name, box in boxes:
            if not _prove_leaf(spec, region, name, box, expected[name], budget):
                v.code = FAILS
                v.lines.append(f"leaf {name} {_region_json(box)}: q < 0 not proved by the "
                               "checker")
                return v
    v.code = OK
    v.lines.append(f"{len(boxes)} leaves tile {len(expected)} chart(s); q < 0 proved on each "
                   f"by the checker's enclosures ({MAX_SPLITS - budget[0]} bisections)")
    return v


def _judge_counterexample(spec: Spec, region: Region, charts: dict[str, dict[str, Interval]],
                          data: dict[str, Any], v: Verdict) -> Verdict:
    try:
        cex = data["counterexample"]
        name = str(cex["chart"])
        pt = {str(k): (_fraction(x), _fraction(x)) for k, x in cex["point"].items()}
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        v.lines.append(f"bad counterexample: {exc!r}")
        return v
    if name not in charts or not inside(pt, charts[name]):
        v.lines.append("the counterexample is not a point of its chart")
        return v
    with precision(POINT_PREC):
        try:
            q = spec.point(region, name, pt)
        except (ValueError, ZeroDivisionError, ArithmeticError):
            q = flint.arb(0, "inf")
        txt = q.str(12, radius=True)
    where = ", ".join(f"{k} = {_text(lo)}" for k, (lo, _) in pt.items())
    v.lines.append(f"counterexample ({name}): {where}")
    if q > 0:
        v.code = OK
        v.lines.append(f"q = {txt} > 0 there (the checker's value): the statement is false")
    else:
        v.code = FAILS
        v.lines.append(f"q = {txt} there (the checker's value): not a certified counterexample")
    return v


def check_file(path: str, leaves: bool = True) -> Verdict:
    """:func:`check` on a JSON file (exit code 2 when it cannot be read)."""
    try:
        data = json.loads(Path(path).read_text())
    except (OSError, ValueError) as exc:
        return Verdict(MALFORMED, lines=[f"cannot read {path}: {exc}"])
    if not isinstance(data, dict):
        return Verdict(MALFORMED, lines=["not a JSON object"])
    return check(data, leaves)

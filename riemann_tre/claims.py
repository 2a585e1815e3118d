"""Claims and verdicts: a paper-agnostic registry of checkable statements and its reports.

A claim is a plain function returning a :class:`Verdict`. The registry runs them (with a
progress bar on a terminal), turns crashes into ``crashed`` entries instead of stopping, and
renders the results as a table, JSON or Markdown. The statements and their checks live in
``paper_checks``; this module knows nothing of the paper.
"""

from __future__ import annotations

import fnmatch
import json
import sys
import time
import traceback
from collections.abc import Callable
from contextvars import ContextVar
from dataclasses import dataclass, field
from typing import Any, Literal

VerdictKind = Literal["proved", "fails", "evidence", "undecided", "holds"]
#: The four verdict levels:
#:
#: * ``proved`` -- certified over the region stated in the verdict (interval arithmetic or
#:   exact symbolic computation), with its leaves and certificate where there is one;
#: * ``fails`` -- a certified counterexample (the point is given) or an exact disproof;
#: * ``evidence`` -- numerical only (the verdict says on what grid, and why no proof);
#: * ``undecided`` -- neither (a vague statement without a scale, or no decision reached).
LEVELS: tuple[str, ...] = ("proved", "fails", "evidence", "undecided")
#: Older verdict names kept as synonyms while the claims are re-judged: "holds" is numerical
#: evidence (``Verdict.level`` maps it to "evidence"; the registry still reports it as given).
SYNONYMS: dict[str, str] = {"holds": "evidence"}
VERDICTS: tuple[str, ...] = ("proved", "holds", "evidence", "fails", "undecided")


@dataclass
class Verdict:
    """The outcome of one claim.

    Attributes
    ----------
    verdict : {"proved", "fails", "evidence", "undecided"} or "holds"
        One of :data:`LEVELS`; "holds" is the older name of "evidence" (:data:`SYNONYMS`).
    printed : str or None
        The value or statement as printed in the paper.
    computed : str or None
        What the computation gives (with its verified digits where it is a number).
    digits : int or None
        Verified significant digits of ``computed`` (second method or higher precision).
    tolerance : str
        The tolerance used and why.
    details : str
        The evidence in words: grid, numbers, method.
    corrected : str or None
        For a failing claim, the corrected statement where one can be derived.
    evidence : dict
        Machine-readable numbers behind the verdict.
    region : dict or None
        For ``proved`` (and certified ``fails``): the region the certificate covers, as
        ``{key: [lo, hi]}`` strings.
    leaves : int or None
        The number of leaves of the certificate.
    certificate : str or None
        The path of the certificate file, when one was written.
    scope : str or None
        For ``proved``: ``None`` when the proof covers the statement's whole domain; else the
        part it covers, in words (listed bodies, ladders of ab, a range of b), shown with the
        verdict (``proved [scope: ...]``) and counted apart.
    assumptions : tuple of str
        For ``proved``: the hand-proved lemmas the proof rests on that no machine checked
        (named as in ``docs/certify.md``); shown as ``proved, assuming ...`` and counted apart.
    """

    verdict: VerdictKind
    printed: str | None = None
    computed: str | None = None
    digits: int | None = None
    tolerance: str = ""
    details: str = ""
    corrected: str | None = None
    evidence: dict[str, Any] = field(default_factory=dict)
    region: dict[str, Any] | None = None
    leaves: int | None = None
    certificate: str | None = None
    scope: str | None = None
    assumptions: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict must be one of {VERDICTS}, got {self.verdict!r}")
        self.assumptions = tuple(self.assumptions)

    @property
    def label(self) -> str:
        """The verdict as the report shows it: ``proved``, ``proved [scope: ...]``,
        ``proved, assuming ...`` or the level."""
        if self.verdict != "proved":
            return self.verdict
        out = "proved"
        if self.assumptions:
            out += ", assuming " + ", ".join(self.assumptions)
        if self.scope:
            out += f" [scope: {self.scope}]"
        return out

    @property
    def level(self) -> str:
        """The verdict level (:data:`LEVELS`), with the synonyms resolved."""
        return SYNONYMS.get(self.verdict, self.verdict)


@dataclass(frozen=True)
class Claim:
    id: str
    section: str
    statement: str
    check: Callable[[int], Verdict]


@dataclass
class ClaimResult:
    claim: Claim
    verdict: Verdict | None
    seconds: float
    error: str | None = None  # traceback text when the check crashed

    @property
    def status(self) -> str:
        return "crashed" if self.verdict is None else self.verdict.verdict

    def to_json(self) -> dict[str, Any]:
        v = self.verdict
        out: dict[str, Any] = {
            "id": self.claim.id,
            "section": self.claim.section,
            "statement": self.claim.statement,
            "verdict": self.status,
            "printed": v.printed if v else None,
            "computed": v.computed if v else None,
            "digits": v.digits if v else None,
            "tolerance": v.tolerance if v else None,
            "details": v.details if v else self.error,
            "corrected": v.corrected if v else None,
            "evidence": _jsonable(v.evidence) if v else {},
            "seconds": round(self.seconds, 3),
            "level": v.level if v else "crashed",
            "region": _jsonable(v.region) if v else None,
            "leaves": v.leaves if v else None,
            "certificate": v.certificate if v else None,
            "scope": v.scope if v else None,
            "assumptions": list(v.assumptions) if v else [],
        }
        return out


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_jsonable(v) for v in x]
    if isinstance(x, bool | int | str) or x is None:
        return x
    if isinstance(x, float):
        return x
    try:
        import mpmath

        if isinstance(x, mpmath.mpc):
            return {"re": mpmath.nstr(x.real, 15), "im": mpmath.nstr(x.imag, 15)}
        return mpmath.nstr(mpmath.mpmathify(x), 15)
    except (TypeError, ValueError):
        return str(x)


#: The id of the claim that :meth:`Registry.run` is running (``None`` outside a run): what a
#: certificate written during the run proves (``paper_checks._proofs.save_certificate``).
CURRENT_CLAIM: ContextVar[str | None] = ContextVar("CURRENT_CLAIM", default=None)


class Registry:
    """An ordered collection of claims with unique ids."""

    def __init__(self) -> None:
        self._claims: dict[str, Claim] = {}

    def claim(self, id: str, section: str, statement: str) -> Callable[
        [Callable[[int], Verdict]], Callable[[int], Verdict]
    ]:
        """Decorator registering ``check(dps) -> Verdict`` under ``id``."""

        def deco(fn: Callable[[int], Verdict]) -> Callable[[int], Verdict]:
            if id in self._claims:
                raise ValueError(f"duplicate claim id {id!r}")
            self._claims[id] = Claim(id, section, statement, fn)
            return fn

        return deco

    def __iter__(self) -> Any:
        return iter(self._claims.values())

    def __len__(self) -> int:
        return len(self._claims)

    def __getitem__(self, id: str) -> Claim:
        return self._claims[id]

    def ids(self) -> list[str]:
        return list(self._claims)

    def select(self, pattern: str | None) -> list[Claim]:
        """Claims whose id matches a glob (or contains the text) ``pattern``."""
        if not pattern:
            return list(self)
        return [c for c in self if fnmatch.fnmatch(c.id, pattern) or pattern in c.id]

    def run(self, dps: int, pattern: str | None = None, progress: bool = False) -> Report:
        from tqdm.auto import tqdm

        claims = self.select(pattern)
        results = []
        bar = tqdm(claims, desc="claims", unit="claim", disable=not progress, file=sys.stderr,
                   leave=False)
        for c in bar:
            bar.set_postfix_str(c.id[:40], refresh=False)
            t0 = time.perf_counter()
            token = CURRENT_CLAIM.set(c.id)
            try:
                v = c.check(dps)
                results.append(ClaimResult(c, v, time.perf_counter() - t0))
            except Exception:  # a crash is reported, never hidden
                results.append(
                    ClaimResult(c, None, time.perf_counter() - t0, traceback.format_exc())
                )
            finally:
                CURRENT_CLAIM.reset(token)
        bar.close()
        return Report(dps, results)


@dataclass
class Report:
    dps: int
    results: list[ClaimResult]

    def counts(self) -> dict[str, int]:
        """Claims per verdict level: "proved", "evidence", "fails", "undecided", "crashed" (the
        older word "holds" counts as evidence)."""
        out = {k: 0 for k in ("proved", "evidence", "fails", "undecided", "crashed")}
        for r in self.results:
            out[SYNONYMS.get(r.status, r.status)] += 1
        return out

    def proof_counts(self) -> dict[str, int]:
        """The ``proved`` verdicts split: on the statement's whole domain without assumptions
        (``full``), on a part of it (``scoped``), resting on an unchecked lemma
        (``assuming``; a scoped proof with assumptions counts in both)."""
        proved = [r.verdict for r in self.results if r.verdict and r.verdict.verdict == "proved"]
        return {"full": sum(not v.scope and not v.assumptions for v in proved),
                "scoped": sum(bool(v.scope) for v in proved),
                "assuming": sum(bool(v.assumptions) for v in proved)}

    def summary(self) -> str:
        """One line: the counts per level, with the proofs split as :meth:`proof_counts`."""
        c, p = self.counts(), self.proof_counts()
        parts = [f"{n} {k}" for k, n in c.items()]
        parts[0] += (f" ({p['full']} on the whole stated domain, {p['scoped']} scoped, "
                     f"{p['assuming']} assuming a lemma)")
        return ", ".join(parts)

    @property
    def crashed(self) -> bool:
        return any(r.verdict is None for r in self.results)

    @property
    def any_fails(self) -> bool:
        return any(r.status == "fails" for r in self.results)

    def to_json(self) -> dict[str, Any]:
        return {"dps": self.dps, "counts": self.counts(), "proof_counts": self.proof_counts(),
                "claims": [r.to_json() for r in self.results]}

    def to_table(self, width: int = 60) -> str:
        rows = [("id", "verdict", "statement / key numbers")]
        for r in self.results:
            v = r.verdict
            key = v.computed if v and v.computed else (r.error or "").strip().splitlines()[-1:]
            key_s = key if isinstance(key, str) else " ".join(key)
            text = _short(r.claim.statement, width)
            status = r.status if r.status in ("holds", "proved", "evidence") else r.status.upper()
            if v and v.verdict == "proved" and (v.scope or v.assumptions):
                status += " (scoped)" if v.scope and not v.assumptions else " (assuming)"
                key_s = f"{v.label.removeprefix('proved')[2:]}; {key_s}"
            rows.append((r.claim.id, status, f"{text} | {_short(key_s, 70)}"))
        w0 = max(len(a) for a, _, _ in rows)
        w1 = max(len(b) for _, b, _ in rows)
        lines = [f"{a.ljust(w0)}  {b.ljust(w1)}  {c}" for a, b, c in rows]
        lines.append("")
        lines.append(self.summary() + f"  (dps = {self.dps})")
        return "\n".join(lines)

    def to_markdown(self) -> str:
        out = [f"# Verification report (dps = {self.dps})", ""]
        out.append(self.summary())
        out += ["", "| id | section | verdict | printed | computed |", "|---|---|---|---|---|"]
        for r in self.results:
            v = r.verdict
            label = _md(v.label if v else r.status)
            out.append(f"| `{r.claim.id}` | {r.claim.section} | **{label}** | "
                       f"{_md(v.printed if v else '')} | {_md(v.computed if v else '')} |")
        out.append("")
        for r in self.results:
            v = r.verdict
            out += [f"## `{r.claim.id}` — {r.status}", "", f"*{r.claim.section}.* "
                    f"{r.claim.statement}", ""]
            if v is None:
                out += ["```", r.error or "", "```", ""]
                continue
            if v.label != v.verdict:
                out.append(f"- **Verdict:** {v.label}")
            for label, val in (("Printed", v.printed), ("Computed", v.computed),
                               ("Verified digits", v.digits), ("Tolerance", v.tolerance),
                               ("Evidence", v.details), ("Corrected statement", v.corrected),
                               ("Certified region", _region_md(v.region)),
                               ("Leaves", v.leaves), ("Certificate", v.certificate)):
                if val not in (None, ""):
                    out.append(f"- **{label}:** {val}")
            out.append("")
        return "\n".join(out)

    def write(self, directory: str) -> list[str]:
        """Write ``report.json`` and ``report.md`` into ``directory``; return the paths."""
        import os

        os.makedirs(directory, exist_ok=True)
        pj, pm = os.path.join(directory, "report.json"), os.path.join(directory, "report.md")
        with open(pj, "w") as fh:
            json.dump(self.to_json(), fh, indent=2)
        with open(pm, "w") as fh:
            fh.write(self.to_markdown())
        return [pj, pm]

    def _repr_html_(self) -> str:
        rows = "".join(
            f"<tr><td><code>{r.claim.id}</code></td><td><b>{r.status}</b></td>"
            f"<td>{_html(r.claim.statement)}</td>"
            f"<td>{_html(r.verdict.computed if r.verdict else '')}</td></tr>"
            for r in self.results
        )
        return ("<table><tr><th>id</th><th>verdict</th><th>statement</th><th>computed</th>"
                f"</tr>{rows}</table>")


def _region_md(region: dict[str, Any] | None) -> str | None:
    if not region:
        return None
    # an interval [lo, hi]; anything else (a point, a condition such as |c| <= c_T) as given
    return ", ".join(f"{k} in [{v[0]}, {v[1]}]" if isinstance(v, list | tuple) and len(v) == 2
                     else f"{k} = {v}" for k, v in region.items())


def _short(s: str, n: int) -> str:
    s = " ".join(str(s).split())
    return s if len(s) <= n else s[: n - 1] + "…"


def _md(s: Any) -> str:
    return "" if s is None else str(s).replace("|", "\\|").replace("\n", " ")


def _html(s: Any) -> str:
    import html

    return html.escape("" if s is None else str(s))

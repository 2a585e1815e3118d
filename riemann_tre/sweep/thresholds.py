r"""Thresholds T(b): "for ab large enough" made explicit, certified (issue 22, part 1).

For each statement that the paper makes "for ab large enough" (the report's claim ids, see
:data:`STATEMENTS`), :func:`run_thresholds` proves a piecewise constant threshold: for each
cell :math:`[b_i, b_{i+1}]` of an exact partition of :math:`[0, 1]` (:data:`B_CUTS`; the
cells :math:`[0, 1/1000]` and :math:`[999/1000, 1]` contain the limits :math:`b \to 0` and
:math:`b \to 1`, where every enclosure is continuous, so a bound over them holds for every
body with :math:`0 < b \le 1/1000` or :math:`999/1000 \le b < 1`), the smallest point
:math:`T_i` of an exact ladder of ab (:data:`LADDER`) such that

* every ladder interval :math:`[p_k, p_{k+1}] \subset [T_i, 1000]` is proved on the whole
  cell :math:`\{ab \in [p_k, p_{k+1}],\ b \in [b_i, b_{i+1}]\}` for every inequality of the
  statement (the claims ``*_ab`` of :mod:`riemann_tre.certify.thresholds`, whose charts have
  ``ab`` and ``b`` as box coordinates and Theorem 1's whole c range as ``s = c/c_T in
  [-1, 1]``), and
* the tail :math:`ab \ge 1000` (``a = infinity`` included) is proved for every b of the cell
  (``h_bound_tail``, ``h1_bound_tail``, ``h2_bound_tail`` of :mod:`riemann_tre.certify.steps`
  in :math:`\eta = b/a`, their ``_edge`` versions (:mod:`riemann_tre.certify.thresholds`)
  on the edge cells; for the bounds on :math:`u_S`, :math:`|h| < M(1/2)` in the tail and
  the exact :math:`e^{-2\pi\sqrt{1000} + M(1/2)} < 1/2` give them, as in the report).

The ladder is searched from the top down: the first interval that is not proved ends the run
(``fails``: a certified counterexample, so :math:`T(b)` lies above that point and the
threshold is sharp up to one ladder step; ``undecided``: the branch and bound ran out of
leaves, also after the corner chart was made shorter, :data:`CORNER_SPLITS`).

Every proof and disproof is a certificate that the independent checker
(:mod:`riemann_tre.judge`) confirms before it is kept; one it does not confirm counts as
undecided. The folder (``FOLDER``) holds ``certs/*.cert.json`` (``riemann-tre verify
FOLDER/certs``) and ``records.jsonl``: the plan on its first line, then one record per
finished proof, appended as it arrives, so that an interrupted campaign resumes where it
stopped (on any number of workers). :func:`read_table` turns a folder back into the table of
T(b). Tasks are single proofs (a cell and a ladder interval) on the campaign engine's Dask
cluster (:mod:`.workers`), or in this process (``engine="serial"``); the ladders of different
claims and b cells run in parallel, each from its top down.

Examples
--------
>>> import tempfile
>>> d = tempfile.mkdtemp()
>>> table = run_thresholds(d, claims=["thm1.lower_bound"], b_cuts=["1/10", "1/5"],
...                        ladder=["100", "300", "1000"], engine="serial", progress=False)
>>> table.rows["thm1.lower_bound"][0].threshold
'100'
"""

from __future__ import annotations

import json
import re
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

from riemann_tre.core.errors import ParameterError

__all__ = ["B_CUTS", "CORNER_SPLITS", "LADDER", "STATEMENTS", "Row", "Statement", "Table",
           "prove_one", "read_table", "run_thresholds"]

FORMAT = "riemann_tre-thresholds/1"
#: The ladder of ab (the report's, :mod:`paper_checks.claims_certified`).
LADDER = ("0.001", "0.003", "0.01", "0.03", "0.1", "0.3", "1", "3", "10", "30", "100", "300",
          "1000")
#: The b partition: [1/1000, 999/1000] in 16 cells, finer towards both ends, and the edge
#: cells [0, 1/1000] and [999/1000, 1] (the limits b -> 0 and b -> 1, boxes that contain
#: them: :mod:`riemann_tre.certify.thresholds`).
B_CUTS = ("0", "1/1000", "1/100", "1/20", "1/10", "1/5", "3/10", "2/5", "1/2", "3/5", "7/10",
          "4/5", "17/20", "9/10", "19/20", "49/50", "99/100", "999/1000", "1")
#: Ends of the corner chart tried in turn for the charted claims (the report's choice, and a
#: shorter one where the corner's remainder does not shrink with the boxes at small ab).
CORNER_SPLITS = ("1/10", "1/40")
CHARTED = ("h_bound_ab", "h1_bound_ab", "thm1_lower_ab")
TAIL_TOP = "1000"


@dataclass(frozen=True)
class Statement:
    """A statement of the paper made "for ab large enough": its inequalities on cells, the
    tail proof that covers ab >= 1000, and the sentence the table states."""

    claim: str
    cells: tuple[str, ...]
    tail: str
    text: str
    via_h: bool = False  # the tail follows from |h| < M(1/2) (bounds on u_S)


#: The report's claim ids and what each needs.
STATEMENTS: dict[str, Statement] = {s.claim: s for s in (
    Statement("sup3.h_bound_M", ("h_bound_ab",), "h_bound_tail",
              "|h(u)| <= M(1/2) = 3.879 for |c/b| < u <= 1/2 and |c| <= b exp(-2 pi sqrt(ab) "
              "- M(1/2))"),
    Statement("prop1.fixed_point_inequality", ("h_bound_ab",), "h_bound_tail",
              "exp(-2 pi sqrt(ab) - M(1/2)) < f(u) < exp(-2 pi sqrt(ab) + M(1/2)) for |c/b| < "
              "u <= 1/2 (f = exp(-2 pi sqrt(ab) + h), so this is |h| < M(1/2))"),
    Statement("sup3.h1_bound", ("h1_bound_ab",), "h1_bound_tail",
              "|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - 1/2) for |c/b| < u <= 1/2 and |c| <= b "
              "exp(-2 pi sqrt(ab) - M(1/2))"),
    Statement("sup3.h2_bound", ("h2_bound_ab",), "h2_bound_tail",
              "|h2(u)| <= 2 ln 2 for 0 < u <= 1/2"),
    Statement("thm1.existence_uniqueness", ("thm1_lower_ab", "f_u0_ab"), "h_bound_tail",
              "for every 0 < |c| <= b exp(-2 pi sqrt(ab) - M(1/2)), F(u) = 2 pi has exactly "
              "one solution u_S = sin^2 eps_S, in ]|c/b|, 1/2[ (F(|c/b|) > 2 pi > F(1/2); F "
              "strictly decreasing)", via_h=True),
    Statement("thm1.lower_bound", ("thm1_lower_ab",), "h_bound_tail",
              "arcsin sqrt|c/b| < eps_S (u_S > |c/b|) for 0 < |c| <= b exp(-2 pi sqrt(ab) - "
              "M(1/2))", via_h=True),
    Statement("prop1.bounds", ("thm1_lower_ab", "thm1_upper_corrected_ab"), "h_bound_tail",
              "|c/b| < u_S < exp(-2 pi sqrt(ab) + M(1/2)), i.e. arcsin sqrt|c/b| < eps_S < "
              "arcsin exp(-pi sqrt(ab) + m/2) (the corrected upper bound), for 0 < |c| <= b "
              "exp(-2 pi sqrt(ab) - M(1/2))", via_h=True),
)}


def _q(x: Fraction | str) -> str:
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def _safe(text: str) -> str:
    return re.sub(r"[^0-9A-Za-z.]+", "_", text.replace("/", "d"))


def _cert_name(cid: str, b: tuple[str, str], ab: tuple[str, str] | None) -> str:
    where = f"b{_safe(b[0])}-{_safe(b[1])}" + (f"_ab{_safe(ab[0])}-{_safe(ab[1])}" if ab
                                                 else "_tail")
    return f"{cid}_{where}.cert.json"


def tail_claim(tail: str, b: tuple[str, str] | list[str]) -> str:
    """The tail proof of a b cell: ``tail`` (:mod:`riemann_tre.certify.steps`, 0 < b < 1), or
    its ``_edge`` version where the cell ends at b = 0 or b = 1."""
    return f"{tail}_edge" if Fraction(b[0]) == 0 or Fraction(b[1]) == 1 else tail


def _key(cid: str, b: Iterable[str], ab: Iterable[str] | None) -> str:
    return json.dumps([cid, list(b), list(ab) if ab is not None else None])


def prove_one(cid: str, b: tuple[str, str], ab: tuple[str, str] | None,
              max_leaves: int) -> dict[str, Any]:
    """One task: ``cid`` on the cell ``b`` x ``ab`` (``ab=None``: the tail claim on ``b``),
    the branch and bound of :func:`riemann_tre.certify.bnb.prove` (for the charted claims
    again with the shorter corner charts of :data:`CORNER_SPLITS` while undecided), and the
    independent checker on the certificate.

    Returns the record: ``status`` (``proved`` / ``fails`` / ``undecided``; a verdict the
    checker does not confirm is ``undecided``), ``leaves``, ``seconds`` (wall) and
    ``cpu_seconds`` (this process's CPU time: the cost on a loaded machine), ``X``, the
    counterexample point, and ``certificate`` (the JSON dictionary, or ``None``)."""
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.thresholds import BUILDERS
    from riemann_tre.judge import check

    t0, c0 = time.perf_counter(), time.process_time()
    splits: tuple[str | None, ...] = CORNER_SPLITS if cid in CHARTED else (None,)
    rec: dict[str, Any] = {"claim": cid, "b": list(b), "ab": list(ab) if ab else None}
    leaves = 0
    for X in splits:
        region: dict[str, Any] = {"b": b}
        if ab is not None:
            region["ab"] = ab
        if X is not None:
            region["X"] = X
        if cid in BUILDERS:
            ineq = BUILDERS[cid](region)
        else:
            from riemann_tre.certify.registry import build

            ineq = build(cid, region)
        proof = prove(ineq, max_leaves=max_leaves)
        leaves += proof.n_leaves
        status, cert, code = proof.status, None, None
        if status != "undecided":
            cert = proof.certificate().data
            code = check(cert).code
            if code != 0:
                status, cert = "undecided", None
        rec.update(status=status, X=X, judge=code)
        if status == "fails" and proof.counterexample is not None:
            rec["counterexample"] = {k: _q(lo) for k, (lo, _) in
                                     proof.counterexample.box.items()}
            rec["q"] = [str(proof.counterexample.bound.lower()),
                        str(proof.counterexample.bound.upper())]
        if status != "undecided":
            break
    rec.update(leaves=leaves, seconds=round(time.perf_counter() - t0, 3),
               cpu_seconds=round(time.process_time() - c0, 3), certificate=cert)
    return rec


# ----------------------------------------------------------------------------------------
# The folder
# ----------------------------------------------------------------------------------------
class _Folder:
    """``records.jsonl`` (plan first, then records) and ``certs/``."""

    def __init__(self, root: Path) -> None:
        self.root, self.certs = root, root / "certs"
        self.path = root / "records.jsonl"
        self.records: dict[str, dict[str, Any]] = {}

    def open(self, plan: dict[str, Any] | None) -> dict[str, Any]:
        """Read what is there; with ``plan``, start a new folder or check that it is the
        folder's (resuming)."""
        if self.path.exists():
            lines = [json.loads(x) for x in self.path.read_text().splitlines() if x.strip()]
            if not lines or lines[0].get("format") != FORMAT:
                raise ParameterError(f"{self.path}: not a thresholds campaign")
            have = lines[0]
            for rec in lines[1:]:
                self.records[_key(rec["claim"], rec["b"], rec["ab"])] = rec
            if plan is not None:
                for k in ("ladder", "b_cuts", "max_leaves"):
                    if have.get(k) != plan.get(k):
                        raise ParameterError(
                            f"{self.root} holds a campaign with another {k} ({have.get(k)}); "
                            f"use a new folder")
            return have
        if plan is None:
            raise ParameterError(f"{self.root}: no thresholds campaign (records.jsonl); run "
                                 "`riemann-tre thresholds --out DIR`")
        self.certs.mkdir(parents=True, exist_ok=True)
        self.path.write_text(json.dumps(plan) + "\n")
        return plan

    def add(self, rec: dict[str, Any]) -> dict[str, Any]:
        cert = rec.pop("certificate", None)
        rec["file"] = None
        if cert is not None:
            name = _cert_name(rec["claim"], tuple(rec["b"]), tuple(rec["ab"]) if rec["ab"]
                              else None)
            cert["name"] = name.removesuffix(".cert.json")
            self.certs.mkdir(parents=True, exist_ok=True)
            (self.certs / name).write_text(json.dumps(cert, indent=1))
            rec["file"] = f"certs/{name}"
        with self.path.open("a") as fh:
            fh.write(json.dumps(rec) + "\n")
        self.records[_key(rec["claim"], rec["b"], rec["ab"])] = rec
        return rec


# ----------------------------------------------------------------------------------------
# The campaign
# ----------------------------------------------------------------------------------------
def _plan(claims: list[str], b_cuts: list[str], ladder: list[str], max_leaves: int
          ) -> dict[str, Any]:
    return {"format": FORMAT, "claims": claims, "b_cuts": b_cuts, "ladder": ladder,
            "max_leaves": max_leaves, "u0": "1/2", "tail_from": TAIL_TOP}


def _check_cuts(name: str, cuts: list[str], lo: Fraction | None = None,
                hi: Fraction | None = None) -> list[str]:
    try:
        vals = [Fraction(x) for x in cuts]
    except (ValueError, ZeroDivisionError):
        raise ParameterError(f"{name}: exact rationals expected, got {cuts}") from None
    if len(vals) < 2 or any(x >= y for x, y in zip(vals, vals[1:])):
        raise ParameterError(f"{name} must be at least two increasing points, got {cuts}")
    if lo is not None and not vals[0] >= lo or hi is not None and not vals[-1] <= hi:
        raise ParameterError(f"{name} must lie in [{lo}, {hi}], got {cuts}")
    return [_q(x) for x in vals]


def run_thresholds(folder: str | Path, claims: Iterable[str] | None = None, *,
                   b_cuts: Iterable[str] = B_CUTS, ladder: Iterable[str] = LADDER,
                   max_leaves: int = 2000, engine: str = "dask", client: Any = None,
                   scheduler: str | None = None, workers: int | None = None,
                   progress: bool = True,
                   on_record: Callable[[dict[str, Any]], None] | None = None) -> Table:
    r"""Prove the thresholds of ``claims`` into ``folder`` (resuming what is there).

    Parameters
    ----------
    folder : path
        The campaign's folder (``records.jsonl``, ``certs/``).
    claims : report claim ids, optional
        Keys of :data:`STATEMENTS` (default: all).
    b_cuts, ladder : exact rationals
        The b partition (in [0, 1]: a cell ending at 0 or 1 is the limit b -> 0 or b -> 1)
        and the ab ladder (above 0; its top is where the tail starts, 1000).
    max_leaves : int
        Leaves of one proof before it is undecided.
    engine, client, scheduler, workers
        ``"dask"`` (a :class:`distributed.Client`, a scheduler address, or a local cluster of
        ``workers`` processes, :func:`riemann_tre.sweep.workers.connect`) or ``"serial"``.
    progress : bool
        A progress bar in leaves.
    on_record : callable, optional
        Called with every new record.

    Returns
    -------
    Table
        :func:`read_table` of the folder.
    """
    names = list(STATEMENTS) if claims is None else list(claims)
    bad = [c for c in names if c not in STATEMENTS]
    if bad or not names:
        raise ParameterError(f"unknown claim {', '.join(bad) or '(none)'}; allowed: "
                             f"{', '.join(STATEMENTS)}")
    cuts = _check_cuts("b_cuts", list(b_cuts), Fraction(0), Fraction(1))
    lad = _check_cuts("ladder", list(ladder), Fraction(0))
    if Fraction(lad[0]) == 0:
        raise ParameterError("the ladder must start above 0")
    if Fraction(lad[-1]) != Fraction(TAIL_TOP):
        raise ParameterError(f"the ladder must end at {TAIL_TOP}, where the tail starts")
    if not 1 <= max_leaves <= 1_000_000:
        raise ParameterError(f"max_leaves must be in 1..1000000, got {max_leaves}")
    if engine not in ("dask", "serial"):
        raise ParameterError(f"engine must be 'dask' or 'serial', got {engine!r}")
    fold = _Folder(Path(folder))
    plan = fold.open(_plan(sorted(set(names)), cuts, lad, max_leaves))
    plan["claims"] = sorted(set(plan["claims"]) | set(names))
    cells = sorted({c for n in names for c in STATEMENTS[n].cells})
    tails = sorted({STATEMENTS[n].tail for n in names})
    bcells = list(zip(cuts, cuts[1:]))
    steps = list(zip(lad, lad[1:]))[::-1]  # from the top down
    # one chain per (claim, b cell): the ladder from its top down, stopped at the first
    # interval that is not proved; the tails are chains of one proof
    chains: list[list[tuple[str, tuple[str, str], tuple[str, str] | None]]] = []
    chains += [[(tail_claim(t, bc), bc, None)] for t in tails for bc in bcells]
    chains += [[(c, bc, st) for st in steps] for c in cells for bc in bcells]

    from tqdm.auto import tqdm

    bar = tqdm(total=None, unit="leaf", desc="thresholds", disable=not progress)
    count = [0]

    def record(rec: dict[str, Any]) -> None:
        fold.add(rec)
        count[0] += 1
        bar.update(int(rec.get("leaves", 0)))
        bar.set_postfix_str(f"{count[0]} proofs, {rec['claim']} b {rec['b'][0]}..{rec['b'][1]}")
        if on_record is not None:
            on_record(rec)

    def next_task(chain: list[Any]) -> Any:
        """The chain's next proof to run, or ``None`` when it is finished."""
        for task in chain:
            rec = fold.records.get(_key(*task))
            if rec is None:
                return task
            if rec["status"] != "proved":
                return None
        return None

    try:
        _run(chains, next_task, record, max_leaves, engine, client, scheduler, workers)
    finally:
        bar.close()
    # the plan's claims grow with every run on the folder
    lines = fold.path.read_text().splitlines()
    lines[0] = json.dumps(plan)
    fold.path.write_text("\n".join(lines) + "\n")
    return read_table(folder)


def _run(chains: list[Any], next_task: Callable[[list[Any]], Any],
         record: Callable[[dict[str, Any]], None], max_leaves: int, engine: str, client: Any,
         scheduler: str | None, workers: int | None) -> None:
    if engine == "serial":
        for chain in chains:
            while (task := next_task(chain)) is not None:
                cid, b, ab = task
                record(prove_one(cid, b, ab, max_leaves))
        return
    from distributed import as_completed

    from riemann_tre.sweep.workers import connect, worker_processes

    with connect(client, scheduler, workers) as c:
        running = as_completed()
        owner: dict[Any, int] = {}
        width = 2 * worker_processes(c)
        pending = list(range(len(chains)))  # chains with no task in flight

        def submit() -> None:
            while pending and len(owner) < width:
                i = pending.pop(0)
                task = next_task(chains[i])
                if task is None:
                    continue
                fut = c.submit(prove_one, *task, max_leaves, pure=False)
                owner[fut.key] = i
                running.add(fut)

        submit()
        for fut in running:
            i = owner.pop(fut.key)
            record(fut.result())
            pending.insert(0, i)  # finish a chain before starting new ones
            submit()


# ----------------------------------------------------------------------------------------
# The table
# ----------------------------------------------------------------------------------------
@dataclass
class Row:
    """One b cell of one statement: ``threshold`` (a ladder point, or ``None`` when even the
    tail is not proved), what ended the run below it (``below``: ``fails`` with the
    counterexample, ``undecided``, ``not run``, or ``bottom`` when the whole ladder is proved),
    and the certificates."""

    b: tuple[str, str]
    threshold: str | None
    tail: str
    below: str
    below_claim: str | None = None
    counterexample: dict[str, str] | None = None
    certificates: list[str] = field(default_factory=list)
    leaves: int = 0
    seconds: float = 0.0
    proved_cells: int = 0
    failed_cells: int = 0
    undecided_cells: int = 0


@dataclass
class Table:
    """T(b) per statement (:func:`read_table`)."""

    folder: str
    plan: dict[str, Any]
    rows: dict[str, list[Row]]
    records: int

    def text(self) -> str:
        """The table as text: one line per statement and b cell."""
        out = []
        for claim, rows in self.rows.items():
            out.append(f"{claim}: {STATEMENTS[claim].text}")
            for r in rows:
                t = "none (tail not proved)" if r.threshold is None else r.threshold
                extra = ""
                if r.below == "fails" and r.counterexample:
                    extra = (f"; {r.below_claim} fails at "
                             + ", ".join(f"{k} = {v}" for k, v in r.counterexample.items()))
                elif r.below == "undecided":
                    extra = f"; {r.below_claim} undecided below"
                out.append(f"  b in [{r.b[0]}, {r.b[1]}]: T = {t}, tail {r.tail}"
                           f"{extra} ({len(r.certificates)} certificates, {r.leaves} leaves)")
        return "\n".join(out)


def exp_below_half() -> bool:
    r""":math:`e^{-2\pi\sqrt{1000} + M(1/2)} < 1/2`, in Arb: with :math:`|h| < M(1/2)` in the
    tail it gives :math:`f(1/2) < 1/2` and :math:`e^{-2\pi\sqrt{ab} + M} < 1/2` for every
    :math:`ab \ge 1000`."""
    import flint

    from riemann_tre.certify import boxes as bx
    from riemann_tre.core.precision import working_dps

    with working_dps(30):
        e = (-2 * flint.arb.pi() * bx.exact(Fraction(TAIL_TOP)).sqrt()
             + bx.M(bx.exact(Fraction(1, 2)))).exp()
        return bool(e < bx.exact(Fraction(1, 2)))


def read_table(folder: str | Path, claims: Iterable[str] | None = None) -> Table:
    """The thresholds T(b) of a campaign folder, per statement and b cell.

    ``T_i`` is the lowest ladder point from which every ladder interval up to the top is
    proved for every inequality of the statement, and the tail is proved; a statement whose
    tail is not proved on a cell has no threshold there (``None``)."""
    fold = _Folder(Path(folder))
    plan = fold.open(None)
    recs = fold.records
    lad, cuts = plan["ladder"], plan["b_cuts"]
    steps = list(zip(lad, lad[1:]))[::-1]
    names = [c for c in (claims or plan["claims"]) if c in STATEMENTS]
    tail_ok = exp_below_half()
    rows: dict[str, list[Row]] = {}
    for name in names:
        st = STATEMENTS[name]
        out = []
        for bc in zip(cuts, cuts[1:]):
            trec = recs.get(_key(tail_claim(st.tail, bc), bc, None))
            tail = trec["status"] if trec else "not run"
            if st.via_h and tail == "proved" and not tail_ok:
                tail = "undecided"
            row = Row(bc, None, tail, "not run")
            if trec is not None:
                row.leaves += trec["leaves"]
                row.seconds += trec["seconds"]
                if trec.get("file"):
                    row.certificates.append(trec["file"])
            lows, below = [], []
            for cid in st.cells:
                k = 0
                for lo, hi in steps:
                    rec = recs.get(_key(cid, bc, (lo, hi)))
                    if rec is None:
                        below.append((cid, "not run", None))
                        break
                    row.leaves += rec["leaves"]
                    row.seconds += rec["seconds"]
                    if rec.get("file"):
                        row.certificates.append(rec["file"])
                    if rec["status"] != "proved":
                        below.append((cid, rec["status"], rec.get("counterexample")))
                        row.failed_cells += rec["status"] == "fails"
                        row.undecided_cells += rec["status"] == "undecided"
                        break
                    row.proved_cells += 1
                    k += 1
                else:
                    below.append((cid, "bottom", None))
                lows.append(lad[len(lad) - 1 - k])
            if tail == "proved":
                row.threshold = max(lows, key=Fraction)
                # what stops the statement lower: the inequality with the highest threshold
                worst = [b for b, lo in zip(below, lows) if Fraction(lo) == Fraction(
                    row.threshold)]
                order = {"fails": 0, "undecided": 1, "not run": 2, "bottom": 3}
                cid, why, cex = min(worst, key=lambda w: order[w[1]])
                row.below, row.below_claim, row.counterexample = why, cid, cex
            out.append(row)
        rows[name] = out
    return Table(str(folder), plan, rows, len(recs))

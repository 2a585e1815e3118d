r"""The certified atlas of real bodies: every cell of the physical domain gets a verdict.

**The physical domain.** With :math:`I_z < I_y < I_x`, :math:`a = I_y/I_z - 1`,
:math:`b = 1 - I_y/I_x` (Eq. 1), the only triangle inequality that can fail is
:math:`I_x \le I_y + I_z`, i.e. :math:`b \le 1/(a + 2)`: the real bodies are
:math:`\{a > 0,\ 0 < b \le 1/(a + 2)\}` (so :math:`ab < 1`: Theorem 1's "ab large enough", an
asymptotic statement, says by itself nothing about any real body; the explicit thresholds of
:mod:`riemann_tre.certify.thresholds` do). In the **normalised coordinates**

.. math:: x = \frac{a}{1 + a} \in (0, 1), \qquad y = b\,(a + 2) \in (0, 1]

the domain is the unit square (:math:`a = x/(1 - x)`, :math:`b = y/(a + 2)`); the real-body
boundary :math:`b = 1/(a + 2)` is the side :math:`y = 1`, the limits :math:`a \to 0`
(:math:`I_y = I_z`), :math:`b \to 0` (:math:`I_x = I_y`) and :math:`a \to \infty`
(:math:`I_z \to 0`) the sides :math:`x = 0`, :math:`y = 0`, :math:`x = 1`. Areas below are
areas in :math:`(x, y)`.

**Cells.** A cell is a rectangle :math:`[x_0, x_1] \times [y_0, y_1]` with exact rational
corners. Since :math:`a` increases with :math:`x` and :math:`b = y/(a + 2)` increases with
:math:`y` and decreases with :math:`a`, every body of the cell lies in the box
:math:`a \in [x_0/(1-x_0), x_1/(1-x_1)]`, :math:`b \in [y_0/(a_1 + 2), y_1/(a_0 + 2)]`
(:func:`cell_box`, exact): a certificate of a claim of :mod:`riemann_tre.certify` on that box
(with :math:`a` and :math:`b` as box coordinates of its charts) proves it for every body of
the cell. A **fails** verdict needs a certified counterexample whose :math:`(a, b)` is a body
of the cell (checked exactly, :func:`in_cell`); one outside the cell leaves it undecided. A cell
touching :math:`x = 0`, :math:`y = 0` or :math:`x = 1` contains a limit that the enclosures do
not reach (:math:`a = 0` merges the branch points :math:`\alpha` and :math:`0`, :math:`b = 0`
and :math:`a = \infty` are not numbers of a box) and is undecided ("edge"); it is halved towards
its edge down to the width ``edge_min``, so the undecided edge strips are that thin.

**Campaign.** :func:`run_verdicts` starts from a ``base`` x ``base`` grid; a cell that is not
proved is quartered while its longer side exceeds ``min_side`` (a ``fails`` cell only when it
touches a proved one: that locates the boundary, not the inside of a false region; an
undecided cell whose siblings were all undecided too is not refined again, nor an edge cell
whose last interior strip was undecided). Every cell
is one task on the campaign engine's Dask cluster (:mod:`.workers`; ``engine="serial"`` runs
the same tasks here): the branch and bound of :func:`riemann_tre.certify.bnb.prove` with at
most ``max_leaves`` leaves, then the independent checker :func:`riemann_tre.judge.verify.check` on
the certificate; a verdict the checker does not confirm is undecided. The client writes each
certificate to ``FOLDER/STATEMENT/cells/`` and appends its record to ``records.jsonl``, so an
interrupted campaign resumes where it stopped, on any number of workers; ``index.json`` holds
the configuration, every final cell with its verdict, box and certificate, and the areas.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

from riemann_tre.core.errors import ParameterError

__all__ = ["DEFAULT_DIR", "STATEMENTS", "Cell", "Statement", "bind", "cell_box", "children",
           "in_cell", "load_index", "rejudge", "run_cell", "run_verdicts", "summary", "to_xy",
           "undecided_cells"]

#: The folder of the atlas when none is given (``RIEMANN_TRE_ATLAS_DIR`` overrides it).
DEFAULT_DIR = "atlas"
FORMAT = "riemann_tre-verdicts/1"
U0 = Fraction(1, 2)


@dataclass(frozen=True)
class Statement:
    """One statement of the atlas: the claim of :mod:`riemann_tre.certify` proved on each
    cell's box, with the extra region keys, and what it says for a body (the theorem's text)."""

    id: str
    claim: str
    extra: Mapping[str, str]
    reference: str
    says: str
    c_range: str
    has_c: bool = True
    #: further region keys tried in turn when the search is undecided (the corner split ``X``
    #: of the charted claims: any ``X`` gives a complete proof of the same statement)
    retries: tuple[Mapping[str, str], ...] = ()
    #: when the claim is not proved: prove it through :data:`VIA_BETA` and lemma RB (the
    #: existence statement only, see ``_via_boundary``)
    via_boundary: bool = False
    #: when the search is undecided: look for a counterexample at the cell's corners, with
    #: this chart coordinate at ``hi / 2^k`` (see ``counterexamples.probe_corners``)
    corner_probe: str | None = None
    #: chart points (besides ``a``, ``b``) tried as counterexamples at two bodies of each cell
    #: before the search (``counterexamples.probe_points``): where the statement fails only in
    #: a thin part of the chart (``h_bound`` at a -> 0: c -> 0+, u just above ``|c/b|``),
    #: which the midpoints of a breadth-first search within ``max_leaves`` do not reach
    probes: tuple[Mapping[str, Any], ...] = ()
    #: the claim takes the region keys ``y_min``, ``y_max`` = the cell's sides :math:`y_0, y_1`:
    #: it claims only the bodies of the box with :math:`y_0 \le b(a + 2) \le y_1`, the cell,
    #: not those of the box below or above it (near :math:`a \to \infty` the box reaches
    #: from about :math:`y_0/2` to :math:`2 y_1`)
    cell_y_min: bool = False


_CT = "|c| <= c_T = b exp(-2 pi sqrt(ab) - m), m = M(1/2) = 3.879 (Theorem 1's hypothesis)"

_MF = ("c > 0 (c >= b included; for c < 0, u >= |c/b| by definition; a counterexample is a "
       "motion: c < a)")

#: The statements of the atlas, by id (the id is the claim's, except where said).
STATEMENTS: dict[str, Statement] = {s.id: s for s in (
    Statement("thm1_lower", "thm1_lower", {}, "Theorem 1, Eq. (4); Proposition 1 (existence)",
              "F(|c/b|) > 2 pi: the equation Delta phi(eps) = 2 pi has exactly one solution "
              "eps_S, and eps_S > arcsin sqrt|c/b| (F decreases strictly from F(|c/b|) to "
              "F(1) = 0, Eq. 3)", _CT, retries=({"X": "1/40"},), via_boundary=True),
    Statement("thm1_upper_corrected", "thm1_upper_corrected", {},
              "Proposition 1; Theorem 1 corrected",
              "u_S < exp(-2 pi sqrt(ab) + m), i.e. eps_S < arcsin min(1, exp(-pi sqrt(ab) + "
              "m/2)) (the corrected upper bound)", _CT),
    Statement("thm1_upper", "thm1_upper", {}, "Theorem 1, Eq. (4) as printed",
              "eps_S < arcsin exp(-pi sqrt(ab) - m/2) (the upper bound as printed)", _CT),
    Statement("h_bound", "h_bound", {}, "Sup. Sec. III, Eq. (5)",
              "|h_{a,b,c}(u)| <= M(1/2) = 3.879 for every u in ]|c/b|, 1/2]", _CT,
              retries=({"X": "1/40"},),
              # lemma A0 (docs/realbodies.md): near a -> 0 the infimum of h is approached as
              # c -> 0+ with u -> |c/b|+ (rho -> 1), so that is where to look
              probes=tuple({"chart": "corner", "s": Fraction(sg, 2**k), "rho": r}
                           for sg, k, r in ((1, 16, Fraction(15, 16)),
                                            (1, 12, Fraction(15, 16)),
                                            (-1, 2, Fraction(1, 2)),
                                            # nearer the limit: for margins ~ -1e-3 at the border
                                            (1, 30, 1 - Fraction(1, 2**12))))),
    Statement("f_u0", "f_u0", {}, "Proposition 1 (existence: f(u0) < u0)",
              "F(1/2) < 2 pi: the solution u_S = sin^2 eps_S lies below u0 = 1/2 "
              "(Proposition 1's interval ]|c/b|, u0[)", _CT),
    Statement("dzh_h_bound", "dzh_h_bound", {"c_max": "1/10"}, "Sup. Sec. IV, Eq. (6)",
              "|h(c)| <= 2 ln 2 with h(c) = sqrt(ab) Delta phi(c) - 2 ln((sqrt b + sqrt(b + c))"
              "/sqrt c) (Eq. (6), the Dzhanibekov flip)",
              "0 < c <= 1/10 (a counterexample is a motion: c < a)", corner_probe="c"),
    Statement("monster_no_below", "monster_no_below", {},
              "Main text, Monster flip (last sentence); Sup. Sec. V",
              "no Monster flip lies in the region u = sin^2 eps < |c/b|: sqrt(ab) F~(u) < 2 pi "
              "for every u < |c/b|, so every Monster flip has eps >= arcsin sqrt|c/b| > "
              "sqrt|c/b| (the main text's 'constrained by eps >= sqrt|beta|')", _MF,
              has_c=False, cell_y_min=True),
    Statement("monster_below_small_ab", "monster_below_small_ab", {},
              "Sup. Sec. V (ab <= [ln(1 + sqrt 2)]^2/pi^2 = 0.0787)",
              "a Monster flip below |c/b| requires ab <= [ln(1 + sqrt 2)/pi]^2 = 0.0787: every "
              "body with ab above it has no Monster flip with u = sin^2 eps < |c/b| (vacuous for "
              "the bodies with ab <= 0.0787)", _MF, has_c=False, cell_y_min=True),
)}


# ----------------------------------------------------------------------------------------
# Cells
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True, order=True)
class Cell:
    """The rectangle ``[x0, x1] x [y0, y1]`` of the normalised coordinates (module docstring)."""

    x0: Fraction
    x1: Fraction
    y0: Fraction
    y1: Fraction

    @property
    def key(self) -> str:
        """A file-name-safe exact name, e.g. ``x1-16_1-8_y3-16_1-4``."""
        def t(q: Fraction) -> str:
            return f"{q.numerator}-{q.denominator}"
        return f"x{t(self.x0)}_{t(self.x1)}_y{t(self.y0)}_{t(self.y1)}"

    @property
    def area(self) -> Fraction:
        return (self.x1 - self.x0) * (self.y1 - self.y0)

    @property
    def edges(self) -> tuple[str, ...]:
        """The sides of the domain it touches where the enclosures do not reach."""
        return tuple(e for e, on in (("a = 0", self.x0 == 0), ("a = infinity", self.x1 == 1),
                                     ("b = 0", self.y0 == 0)) if on)

    def to_json(self) -> dict[str, list[str]]:
        return {"x": [_q(self.x0), _q(self.x1)], "y": [_q(self.y0), _q(self.y1)]}

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> Cell:
        return cls(Fraction(d["x"][0]), Fraction(d["x"][1]), Fraction(d["y"][0]),
                   Fraction(d["y"][1]))


def _q(x: Fraction) -> str:
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def to_xy(a: Fraction, b: Fraction) -> tuple[Fraction, Fraction]:
    """The normalised coordinates ``(a/(1 + a), b (a + 2))`` of a body, exactly."""
    return a / (1 + a), b * (a + 2)


def cell_box(cell: Cell) -> dict[str, tuple[Fraction, Fraction]]:
    r"""The exact box of :math:`(a, b)` that holds every body of ``cell`` (module docstring).

    >>> cell_box(Cell(Fraction(1, 2), Fraction(3, 4), Fraction(1, 2), Fraction(1)))
    {'a': (Fraction(1, 1), Fraction(3, 1)), 'b': (Fraction(1, 10), Fraction(1, 3))}
    """
    if not (0 < cell.x0 < cell.x1 < 1 and 0 < cell.y0 < cell.y1 <= 1):
        raise ValueError(f"not an interior cell of the domain: {cell}")
    a0, a1 = cell.x0 / (1 - cell.x0), cell.x1 / (1 - cell.x1)
    return {"a": (a0, a1), "b": (cell.y0 / (a1 + 2), cell.y1 / (a0 + 2))}


def in_cell(cell: Cell, a: Fraction, b: Fraction) -> bool:
    """Whether the body ``(a, b)`` lies in ``cell`` (exact)."""
    if not (a > 0 and b > 0):
        return False
    x, y = to_xy(a, b)
    return cell.x0 <= x <= cell.x1 and cell.y0 <= y <= cell.y1


def _quarters(c: Cell) -> list[Cell]:
    """Four quarters; a cell more than twice as long as wide is halved across its length."""
    xm, ym = (c.x0 + c.x1) / 2, (c.y0 + c.y1) / 2
    w, h = c.x1 - c.x0, c.y1 - c.y0
    xs = [(c.x0, c.x1)] if h > 2 * w else [(c.x0, xm), (xm, c.x1)]
    ys = [(c.y0, c.y1)] if w > 2 * h else [(c.y0, ym), (ym, c.y1)]
    return [Cell(x0, x1, y0, y1) for x0, x1 in xs for y0, y1 in ys]


def children(cell: Cell, edge_min: Fraction) -> list[Cell]:
    """How a cell is refined: an edge cell is halved towards each edge it touches while its
    width there exceeds ``edge_min`` (``[]`` when it may not be); any other cell is quartered
    (halved across its length when it is more than twice as long as wide)."""
    if not cell.edges:
        return _quarters(cell)
    out = [cell]
    if (cell.x0 == 0 or cell.x1 == 1) and cell.x1 - cell.x0 > edge_min:
        xm = (cell.x0 + cell.x1) / 2
        out = [Cell(x0, x1, c.y0, c.y1) for c in out for x0, x1 in ((c.x0, xm), (xm, c.x1))]
    if cell.y0 == 0 and cell.y1 - cell.y0 > edge_min:
        ym = (cell.y0 + cell.y1) / 2
        out = [Cell(c.x0, c.x1, y0, y1) for c in out for y0, y1 in ((c.y0, ym), (ym, c.y1))]
    return [] if out == [cell] else out


def _touch(p: Cell, q: Cell) -> bool:
    """Two cells share a piece of side of positive length."""
    ox = min(p.x1, q.x1) - max(p.x0, q.x0)
    oy = min(p.y1, q.y1) - max(p.y0, q.y0)
    return (ox == 0 and oy > 0) or (oy == 0 and ox > 0)


# ----------------------------------------------------------------------------------------
# One cell (the task a worker runs)
# ----------------------------------------------------------------------------------------
def run_cell(statement: str, cell_json: Mapping[str, Any], max_leaves: int
             ) -> dict[str, Any]:
    """Decide one cell: the branch and bound of the statement's claim on the cell's box, then
    the independent checker on its certificate. Returns the cell's record (with the
    certificate's JSON under ``certificate_data`` for proved and fails verdicts)."""
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.registry import build
    from riemann_tre.judge import check
    from riemann_tre.sweep.counterexamples import (
        into_cell,
        into_motion,
        is_motion,
        probe_corners,
        probe_points,
    )

    st = STATEMENTS[statement]
    cell = Cell.from_json(cell_json)
    rec: dict[str, Any] = {"key": cell.key, **cell.to_json(), "verdict": "undecided",
                           "leaves": 0, "seconds": 0.0}
    if cell.edges:
        rec["reason"] = f"edge: the cell reaches {' and '.join(cell.edges)}"
        return rec
    box = cell_box(cell)
    rec["a"], rec["b"] = [_q(v) for v in box["a"]], [_q(v) for v in box["b"]]
    t0 = time.thread_time()
    own = {"y_min": _q(cell.y0), "y_max": _q(cell.y1)} if st.cell_y_min else {}
    proof = probe_points(st, box, cell)
    if proof is not None:
        rec["probe"] = True
    elif st.corner_probe is not None:  # the first corner before the search: a failing cell
        proof = probe_corners(build(st.claim, {**box, **st.extra}), cell, st.corner_probe,
                              corners=1)  # is cheap
    for extra in ({}, *st.retries) if proof is None else ():
        proof = prove(build(st.claim, {**box, **st.extra, **own, **extra}),
                      max_leaves=max_leaves)
        if proof.status != "undecided":
            break
    assert proof is not None
    if proof.status == "undecided" and st.corner_probe is not None:
        proof = probe_corners(proof.inequality, cell, st.corner_probe) or proof
    rec["leaves"] = proof.n_leaves
    if proof.status == "undecided" and st.via_boundary:
        via = _via_boundary(box, max_leaves, cell.key)
        if via is not None:
            rec.update(verdict="proved", via=VIA_TEXT, leaves=via[0],
                       certificates=list(via[1]), certificate_data=via[1],
                       seconds=round(time.thread_time() - t0, 4))
            return rec
    if proof.status == "undecided":
        rec["reason"] = (f"no proof within {max_leaves} leaves"
                         + (" (each corner split)" if st.retries else ""))
        rec["seconds"] = round(time.thread_time() - t0, 4)
        return rec
    if proof.status == "fails" and proof.counterexample is not None:
        into_cell(proof, cell)
        into_motion(proof)
    cert = proof.certificate().data
    if proof.status == "fails":
        pt = cert["counterexample"]["point"]
        a, b = Fraction(pt["a"]), Fraction(pt["b"])
        if not in_cell(cell, a, b):
            rec["reason"] = (f"the counterexample (a = {_q(a)}, b = {_q(b)}) lies in the "
                             "cell's box, not in the cell")
            rec["seconds"] = round(time.thread_time() - t0, 4)
            return rec
        if not is_motion(pt):
            rec["reason"] = ("the only counterexample found has c >= a: no motion of the body "
                             "(-b < c < a, Eq. 1); none found with c < a")
            rec["seconds"] = round(time.thread_time() - t0, 4)
            return rec
        rec["point"] = {k: str(v) for k, v in pt.items()}
        if "physical" in cert["counterexample"]:
            rec["physical"] = cert["counterexample"]["physical"]
    verdict = check(cert)
    rec["seconds"] = round(time.thread_time() - t0, 4)
    rec["judge"] = verdict.code
    rec["judge_says"] = verdict.lines[-1] if verdict.lines else ""
    if verdict.code != 0:
        rec["reason"] = f"the independent checker did not confirm it: {rec['judge_says']}"
        return rec
    rec["verdict"] = proof.status
    rec["certificate"] = f"cells/{cell.key}.json"
    rec["certificate_data"] = cert
    return rec


#: :math:`|\beta| \le e^{-M(1/2)} = 0.02067 < 1/48` on Theorem 1's range, for every body.
VIA_BETA = Fraction(1, 48)
VIA_TEXT = ("tre_boundary at beta = +-1/48 >= e^{-M(1/2)} >= |c/b| (both signs of c), with "
            "lemma RB (F(|c/b|) decreases in |c/b|)")


def _via_boundary(box: Mapping[str, tuple[Fraction, Fraction]], max_leaves: int, key: str
                  ) -> tuple[int, dict[str, Any]] | None:
    r"""Theorem 1's existence statement ``thm1_lower`` on a box, the other way:
    :math:`F(1/48) > 2\pi` at :math:`\beta = \pm 1/48` (claim ``tre_boundary``, both signs).
    On Theorem 1's range :math:`|\beta| = |s|\,e^{-2\pi\sqrt{ab} - M(1/2)} \le e^{-M(1/2)}
    < 1/48` (checked here in Arb), and :math:`F(|\beta|)` decreases in :math:`|\beta|` for
    each sign (lemma RB, :mod:`riemann_tre.certify.realbodies`), so
    :math:`F(|c/b|) \ge F(1/48) > 2\pi`: the statement of ``thm1_lower``. Returns the leaves
    and the two certificates, or ``None``."""
    from riemann_tre.certify.boxes import M, exact
    from riemann_tre.core.precision import working_dps
    from riemann_tre.sweep.boundary import _side_proof  # the boundary's module imports this one

    with working_dps(20):
        assert (-M(exact(U0))).exp() < exact(VIA_BETA)  # the cap holds on the whole range
    certs: dict[str, Any] = {}
    leaves = 0
    for sgn, tag in ((1, "minus"), (-1, "plus")):
        got = _side_proof(box, sgn * VIA_BETA, 1, max_leaves)
        if got is None:
            return None
        leaves += int(got["stats"]["leaves"])
        certs[f"cells/via_{key}_{tag}.json"] = got
    return leaves, certs


def _run_cell_blob(statement: str, cell_json: dict[str, Any], max_leaves: int) -> bytes:
    """:func:`run_cell` with its result pickled (opaque to Dask's walk over the arguments)."""
    import pickle

    return pickle.dumps(run_cell(statement, cell_json, max_leaves),
                        protocol=pickle.HIGHEST_PROTOCOL)


def _warm(statement: str) -> None:
    from riemann_tre.certify.registry import build

    build(STATEMENTS[statement].claim, STATEMENTS[statement].extra or None)


# ----------------------------------------------------------------------------------------
# The campaign
# ----------------------------------------------------------------------------------------
@dataclass
class _Folder:
    root: Path
    statement: str
    records: dict[str, dict[str, Any]] = field(default_factory=dict)

    @property
    def dir(self) -> Path:
        return self.root / self.statement

    def open(self, config: dict[str, Any], retry: bool = False) -> None:
        (self.dir / "cells").mkdir(parents=True, exist_ok=True)
        cfg = self.dir / "config.json"
        if cfg.exists():
            old = json.loads(cfg.read_text())
            diff = sorted(k for k in set(old) | set(config) if old.get(k) != config.get(k))
            if diff:
                raise ParameterError(f"{self.dir} holds another atlas (differs in "
                                     f"{', '.join(diff)}); choose another folder")
        else:
            cfg.write_text(json.dumps(config, indent=1))
        rec = self.dir / "records.jsonl"
        if rec.exists():
            for line in rec.read_text().splitlines():
                try:
                    r = json.loads(line)
                except ValueError:  # a line cut by an interruption
                    continue
                if r.get("certificate") and not (self.dir / r["certificate"]).exists():
                    continue
                if any(not (self.dir / f).exists() for f in r.get("certificates", [])):
                    continue
                if retry and str(r.get("reason", "")).startswith("no proof"):
                    continue  # decided again (a later version may prove it)
                self.records[r["key"]] = r

    def add(self, rec: dict[str, Any]) -> None:
        data = rec.pop("certificate_data", None)
        if data is not None and "certificates" in rec:  # several files: {name: certificate}
            for fn, d in data.items():
                (self.dir / fn).write_text(json.dumps(d, indent=1))
        elif data is not None:
            tmp = self.dir / (rec["certificate"] + ".tmp")
            tmp.write_text(json.dumps(data, indent=1))
            os.replace(tmp, self.dir / rec["certificate"])
        with open(self.dir / "records.jsonl", "a") as fh:
            fh.write(json.dumps(rec) + "\n")
        self.records[rec["key"]] = rec


def _base_cells(base: int) -> list[Cell]:
    return [Cell(Fraction(i, base), Fraction(i + 1, base), Fraction(j, base),
                 Fraction(j + 1, base)) for i in range(base) for j in range(base)]


def _next_round(cells: list[Cell], final: list[Cell], records: Mapping[str, dict[str, Any]],
                min_side: Fraction, edge_min: Fraction, family: dict[str, list[str]]
                ) -> tuple[list[Cell], list[Cell]]:
    """(the cells that stay, the children of the ones that are refined); ``final``: the cells
    that stayed in earlier rounds; ``family``: a cell's key -> its siblings' keys (itself
    included), updated with the new children. An undecided cell is not refined again when it
    and all its siblings were undecided without a proof ("no progress": the enclosures, not
    the size of the cell, are what fails there)."""
    proved = [c for c in cells + final if records[c.key]["verdict"] == "proved"]

    def stuck(c: Cell) -> bool:
        sib = family.get(c.key, [])
        return bool(sib) and all(
            records[k]["verdict"] == "undecided"
            and str(records[k].get("reason", "")).startswith("no proof") for k in sib)

    stay, nxt = [], []
    for c in cells:
        v = records[c.key]["verdict"]
        kids: list[Cell] = []
        if c.edges:
            # not towards the edge again when the strip cut off last time was not proved for
            # want of a proof: the next strip, nearer the edge, is harder
            sib = [records[k] for k in family.get(c.key, []) if k != c.key]
            if not any(str(r.get("reason", "")).startswith("no proof") for r in sib):
                kids = children(c, edge_min)
        elif v != "proved" and max(c.x1 - c.x0, c.y1 - c.y0) > min_side and (
                (v == "undecided" and not stuck(c)) or (
                    v == "fails" and any(_touch(c, p) for p in proved))):
            kids = children(c, edge_min)
        if kids:
            nxt += kids
            keys = [k.key for k in kids]
            family.update({k: keys for k in keys})
        else:
            stay.append(c)
    return stay, nxt


def run_verdicts(statement: str, folder: str | os.PathLike[str] | None = None, *,
                 base: int = 16, min_side: Any = Fraction(1, 128),
                 edge_min: Any = Fraction(1, 4096), max_leaves: int = 400,
                 engine: str = "dask", client: Any = None, scheduler: str | None = None,
                 workers: int | None = None, progress: bool = True,
                 retry_undecided: bool = False,
                 on_record: Callable[[dict[str, Any]], None] | None = None) -> dict[str, Any]:
    """Run (or resume) the atlas of ``statement`` into ``folder`` and return its index.

    Parameters
    ----------
    statement : str
        A key of :data:`STATEMENTS`.
    folder : path, optional
        The atlas folder (default ``RIEMANN_TRE_ATLAS_DIR`` or ``atlas/``); the statement's
        cells go to ``folder/statement/``.
    base : int
        The first grid is ``base`` x ``base`` cells (2..256).
    min_side, edge_min : exact rationals
        Cells are refined while their longer side exceeds ``min_side``; edge cells while their
        width towards the edge exceeds ``edge_min``.
    max_leaves : int
        Leaves of one cell's branch and bound before it is left undecided (and refined).
    engine, client, scheduler, workers
        As for :func:`riemann_tre.sweep.campaign.prove_campaign` (one task per cell).
    progress : bool
        A progress bar in leaves (``tqdm``), with the cells done.
    retry_undecided : bool
        Decide again the cells a resumed folder left undecided for want of a proof.
    on_record : callable, optional
        Called with every new record (tests, notebooks).

    Returns
    -------
    dict
        The index (also written to ``folder/statement/index.json``): configuration, the final
        cells with their verdicts, and :func:`summary`.
    """
    if statement not in STATEMENTS:
        raise ParameterError(f"unknown statement {statement!r}; allowed: "
                             f"{', '.join(STATEMENTS)}")
    if not 2 <= base <= 256:
        raise ParameterError(f"base must be in 2..256, got {base}")
    min_side, edge_min = Fraction(min_side), Fraction(edge_min)
    if not (0 < min_side <= 1 and 0 < edge_min <= 1):
        raise ParameterError("min_side and edge_min must lie in (0, 1]")
    if not 1 <= max_leaves <= 1_000_000:
        raise ParameterError(f"max_leaves must be in 1..1000000, got {max_leaves}")
    if engine not in ("dask", "serial"):
        raise ParameterError(f"engine must be 'dask' or 'serial', got {engine!r}")
    root = Path(folder if folder is not None else
                os.environ.get("RIEMANN_TRE_ATLAS_DIR", DEFAULT_DIR))
    st = STATEMENTS[statement]
    config = {"format": FORMAT, "statement": statement, "claim": st.claim,
              "extra": dict(st.extra), "retries": [dict(r) for r in st.retries],
              "u0": _q(U0), "base": base, "min_side": _q(min_side),
              "edge_min": _q(edge_min), "max_leaves": max_leaves}
    if st.cell_y_min:
        config["cell_y_min"] = True
    fold = _Folder(root, statement)
    fold.open(config, retry=retry_undecided)
    t0 = time.perf_counter()
    final: list[Cell] = []
    family: dict[str, list[str]] = {}
    cells = _base_cells(base)
    from tqdm.auto import tqdm

    bar = tqdm(total=None, unit="leaf", desc=statement, disable=not progress)
    done = [0, 0]

    def record(rec: dict[str, Any]) -> None:
        fold.add(rec)
        done[0] += 1
        done[1] += int(rec.get("leaves", 0))
        bar.update(int(rec.get("leaves", 0)))
        bar.set_postfix_str(f"{done[0]} cells")
        if on_record is not None:
            on_record(rec)

    try:
        with _executor(engine, client, scheduler, workers, statement) as run_many:
            while cells:
                todo = [c for c in cells if c.key not in fold.records]
                run_many([(statement, c.to_json(), max_leaves) for c in todo], record)
                stay, cells = _next_round(cells, final, fold.records, min_side, edge_min, family)
                final += stay
    finally:
        bar.close()
    index = {"config": config, "cells": [fold.records[c.key] for c in sorted(final)],
             "wall_seconds_this_run": round(time.perf_counter() - t0, 2)}
    index["summary"] = summary(index)
    (fold.dir / "index.json").write_text(json.dumps(index, indent=1))
    return index


class _executor:
    """``run_many(tasks, record)``: every task through :func:`run_cell`, serially or on Dask,
    ``record`` called in the client for each result as it arrives."""

    def __init__(self, engine: str, client: Any, scheduler: str | None, workers: int | None,
                 statement: str) -> None:
        self.engine, self.args, self.statement = engine, (client, scheduler, workers), statement
        self._cm: Any = None

    def __enter__(self) -> Callable[[list[tuple[Any, ...]],
                                     Callable[[dict[str, Any]], None]], None]:
        if self.engine == "serial":
            def serial(tasks: list[tuple[Any, ...]], record: Callable[[dict[str, Any]], None]
                       ) -> None:
                for t in tasks:
                    record(run_cell(*t))
            return serial
        from riemann_tre.sweep.workers import connect, warm

        self._cm = connect(*self.args)
        c = self._cm.__enter__()
        warm(c, f"riemann-tre-verdicts-{self.statement}", _warm, self.statement)

        def dask(tasks: list[tuple[Any, ...]], record: Callable[[dict[str, Any]], None]
                 ) -> None:
            import pickle

            from distributed import as_completed

            futs = [c.submit(_run_cell_blob, *t, pure=False) for t in tasks]
            for fut in as_completed(futs):
                record(pickle.loads(fut.result()))
        return dask

    def __exit__(self, *exc: Any) -> None:
        if self._cm is not None:
            self._cm.__exit__(*exc)


# ----------------------------------------------------------------------------------------
# Reading an atlas
# ----------------------------------------------------------------------------------------
def summary(index: Mapping[str, Any]) -> dict[str, Any]:
    """Areas (in the normalised coordinates; the domain has area 1) and counts of the
    verdicts, the undecided cells listed by reason, and the CPU seconds of the cells."""
    area = {"proved": Fraction(0), "fails": Fraction(0), "undecided": Fraction(0)}
    count = {"proved": 0, "fails": 0, "undecided": 0}
    edge = Fraction(0)
    secs = 0.0
    leaves = 0
    for r in index["cells"]:
        c = Cell.from_json(r)
        area[r["verdict"]] += c.area
        count[r["verdict"]] += 1
        secs += float(r.get("seconds", 0.0))
        leaves += int(r.get("leaves", 0))
        if r["verdict"] == "undecided" and str(r.get("reason", "")).startswith("edge"):
            edge += c.area
    total = sum(area.values(), Fraction(0))
    return {"cells": len(index["cells"]), "count": count,
            "area": {k: float(v) for k, v in area.items()},
            "area_exact": {k: _q(v) for k, v in area.items()},
            "undecided_edge_area": float(edge), "covers": _q(total),
            "cpu_seconds": round(secs, 2), "leaves": leaves}


def load_index(folder: str | os.PathLike[str] | None, statement: str) -> dict[str, Any] | None:
    """The index of ``statement`` in the atlas ``folder`` (``None`` if it has none)."""
    root = Path(folder if folder is not None else
                os.environ.get("RIEMANN_TRE_ATLAS_DIR", DEFAULT_DIR))
    p = root / statement / "index.json"
    if not p.exists():
        return None
    data: dict[str, Any] = json.loads(p.read_text())
    return data


#: How many certificates per statement :func:`rejudge` judges in full.
REJUDGE = 3


def bind(folder: str | os.PathLike[str], index: dict[str, Any], statement: str
         ) -> tuple[list[str], int]:
    """The problems of binding the index's certificates to their cells (empty: none), and
    the number of certificates bound: each proved or fails cell's certificate file exists,
    states the statement's claim with the cell's verdict on exactly the cell's box
    (:func:`cell_box`), and the independent checker binds it to that statement
    (:func:`riemann_tre.judge.verify.check` with ``leaves=False``: statement, hash, charts)."""
    from riemann_tre.judge import check
    from riemann_tre.sweep.counterexamples import is_motion

    st = STATEMENTS[statement]
    problems: list[str] = []
    n = 0
    for r in index["cells"]:
        if r["verdict"] == "undecided":
            continue
        cell = Cell.from_json(r)
        if r.get("via"):
            problems += _bind_via(Path(folder) / statement, r, cell)
            n += len(r.get("certificates", []))
            continue
        path = Path(folder) / statement / str(r.get("certificate", ""))
        if not r.get("certificate") or not path.is_file():
            problems.append(f"cell {cell.key}: {r['verdict']} without its certificate file")
            continue
        data = json.loads(path.read_text())
        box = cell_box(cell)
        reg = data.get("region", {})
        if st.cell_y_min:
            box = {**box, "y_min": (cell.y0, cell.y0), "y_max": (cell.y1, cell.y1)}
        if data.get("claim") != st.claim or data.get("verdict") != r["verdict"] or any(
                [Fraction(v) for v in reg.get(k, ["0", "0"])] != list(box[k]) for k in box):
            problems.append(f"cell {cell.key}: the certificate is not the statement's on the "
                            "cell's box")
            continue
        if check(data, leaves=False).code != 0:
            problems.append(f"cell {cell.key}: the checker does not bind the certificate to "
                            "its statement")
            continue
        if r["verdict"] == "fails" and not is_motion(data["counterexample"]["point"]):
            problems.append(f"cell {cell.key}: the counterexample has c >= a, no motion of the "
                            "body")
            continue
        n += 1
    return problems, n


def _bind_via(d: Path, r: Mapping[str, Any], cell: Cell) -> list[str]:
    """A cell proved through :func:`_via_boundary`: two ``tre_boundary`` certificates, side 1,
    at beta = +1/48 and -1/48, on exactly the cell's box, bound by the checker."""
    from riemann_tre.judge import check

    box = cell_box(cell)
    betas = set()
    for fn in r.get("certificates", []):
        p = d / fn
        if not p.is_file():
            return [f"cell {cell.key}: proved via the boundary without {fn}"]
        data = json.loads(p.read_text())
        reg = data.get("region", {})
        if (data.get("claim") != "tre_boundary" or data.get("verdict") != "proved"
                or reg.get("side") != ["1", "1"] or any(
                    [Fraction(v) for v in reg.get(k, ["0", "0"])] != list(box[k]) for k in "ab")
                or check(data, leaves=False).code != 0):
            return [f"cell {cell.key}: {fn} is not tre_boundary (side 1) on the cell's box"]
        betas.add(Fraction(reg["beta"][0]))
    if betas != {VIA_BETA, -VIA_BETA}:
        return [f"cell {cell.key}: the boundary certificates are not at beta = +-1/48"]
    return []


def rejudge(folder: str | os.PathLike[str], index: dict[str, Any], statement: str, k: int = REJUDGE
            ) -> list[tuple[str, int]]:
    """Judge ``k`` certificates in full (the first and last proved, the first fails)."""
    from riemann_tre.judge import check

    proved = [r for r in index["cells"] if r["verdict"] == "proved" and not r.get("via")]
    via = [r for r in index["cells"] if r.get("via")]
    fails = [r for r in index["cells"] if r["verdict"] == "fails"]
    out = []
    for r in via[:1]:
        for fn in r["certificates"]:
            data = json.loads((Path(folder) / statement / fn).read_text())
            out.append((f"{r['key']} ({fn})", check(data).code))
    pick = (proved[:1] + fails[:1] + proved[-1:])[:k]
    for r in pick:
        data = json.loads((Path(folder) / statement / r["certificate"]).read_text())
        out.append((r["key"], check(data).code))
    return out


def undecided_cells(index: Mapping[str, Any]) -> Iterable[dict[str, Any]]:
    """Every undecided cell of an index (each with its reason)."""
    return (r for r in index["cells"] if r["verdict"] == "undecided")

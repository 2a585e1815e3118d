r"""Proof certificates: JSON anyone can re-check, and the
:class:`~riemann_tre.certify.certificate.Certificate` object.

Format ``riemann_tre-certificate/1`` (all end points are exact rationals written ``"p/q"``;
bounds are decimal strings rounded **outward**, so a re-evaluation must land inside them):

.. code-block:: text

    {"format": "riemann_tre-certificate/1",
     "claim": "h_bound", "statement": "... (the checker's statement, with the region)",
     "reference": "Sup. Sec. III, ...", "hash": "<SHA-256 of the canonical inequality>",
     "prover_statement": "...", "quantity": "|h(u)| - M(u0)",
     "test": "q < 0 on every leaf: the leaf's certified upper bound of q is < 0",
     "verdict": "proved" | "fails" | "undecided",
     "region": {"a": ["627/50", "627/50"], ...},
     "charts": [{"name": "far", "meaning": "...", "domain": {"s": ["-1", "1"], ...}}, ...],
     "leaves": [{"chart": "far", "box": {...}, "upper": "-1.0530626", "test": "upper < 0"}],
     "counterexample": null | {"chart": ..., "point": {"s": "-3001/4000", ...},
                               "lower": "0.0312", "upper": "0.0313", "test": "lower > 0"},
     "dps": 15, "stats": {"leaves": 2, "evaluations": 2, "seconds": 0.002},
     "versions": {"riemann_tre": ..., "python-flint": ..., "flint": ..., "python": ...}}

:mod:`riemann_tre.judge` (``riemann-tre verify``) judges it with enclosures of its own and
refuses it when the statement or the hash is not the checker's for the region;
:mod:`.checker` (``verify --fast``) re-evaluates it with the prover's enclosures. The report's
certificates also carry ``name`` and ``paper_claim``, which ``verify`` compares with the
registered certificates of the plug-ins (entry point group ``riemann_tre.certificates``).
"""

from __future__ import annotations

import json
import math
import platform
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx

FORMAT = "riemann_tre-certificate/1"
TEST_UPPER = "upper < 0"
TEST_LOWER = "lower > 0"

__all__ = ["FORMAT", "Certificate", "binding", "dec_down", "dec_up", "fraction_str",
           "versions"]


def fraction_str(q: Fraction) -> str:
    """``"p/q"`` (or ``"p"`` for an integer): the exact text of a rational end point."""
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def _dec(q: Fraction, digits: int, up: bool) -> str:
    """``q`` rounded to ``digits`` significant digits, up (towards +inf) or down."""
    if q == 0:
        return "0"
    e = math.floor(math.log10(abs(q)))
    while Fraction(10) ** e > abs(q):  # log10 of a float may be one off
        e -= 1
    while Fraction(10) ** (e + 1) <= abs(q):
        e += 1
    n = q / Fraction(10) ** (e - digits + 1)
    k = math.ceil(n) if up else math.floor(n)
    sign, t = ("-" if k < 0 else ""), str(abs(k))
    e += len(t) - digits  # a carry (9.99 -> 10.0) adds a digit
    return f"{sign}{t[0]}.{t[1:]}e{e:+d}"


def dec_up(x: flint.arb, digits: int = 17) -> str:
    """A decimal string :math:`\\ge` every point of the ball ``x`` (outward rounding)."""
    return _dec(bx.to_fraction(x.upper()), digits, True)


def dec_down(x: flint.arb, digits: int = 17) -> str:
    """A decimal string :math:`\\le` every point of the ball ``x``."""
    return _dec(bx.to_fraction(x.lower()), digits, False)


def versions() -> dict[str, str]:
    """Library versions recorded in a certificate."""
    try:
        from importlib.metadata import version

        rt = version("riemann_tre")
    except Exception:  # pragma: no cover - not installed
        rt = "unknown"
    return {"riemann_tre": rt, "python-flint": getattr(flint, "__version__", "unknown"),
            "flint": getattr(flint, "__FLINT_VERSION__", "unknown"),
            "python": platform.python_version()}


def binding(claim: str, region: dict[str, tuple[Fraction, Fraction]]) -> dict[str, str]:
    """What binds a certificate to its statement: the independent checker's statement of
    ``claim`` on ``region``, the paper's reference and the SHA-256 of the canonical inequality
    (:func:`riemann_tre.judge.verify.canonical_hash`), which ``riemann-tre verify`` recomputes;
    an empty dict when the checker does not know the claim (then ``verify`` refuses it)."""
    from riemann_tre.judge import verify as judge

    try:
        spec = judge.specs()[claim]
        return {"statement": spec.statement(region), "reference": spec.reference,
                "hash": judge.canonical_hash(claim, region)}
    except (KeyError, ValueError):
        return {}


def _box_json(box: dict[str, tuple[Fraction, Fraction]]) -> dict[str, list[str]]:
    return {k: [fraction_str(lo), fraction_str(hi)] for k, (lo, hi) in box.items()}


@dataclass
class Certificate:
    """A proof certificate: the JSON dictionary ``data`` and what to do with it.

    Examples
    --------
    >>> from riemann_tre.certify.registry import build
    >>> from riemann_tre.certify.bnb import prove
    >>> cert = prove(build("f_u0")).certificate()
    >>> cert.verdict, cert.verify()
    ('proved', 0)
    """

    data: dict[str, Any]

    @classmethod
    def from_proof(cls, proof: Any) -> Certificate:
        """The certificate of a :class:`~.bnb.Proof` (the format sits below the prover and
        does not import it)."""
        ineq = proof.inequality
        leaves = [{"chart": lf.chart, "box": _box_json(lf.box),
                   "upper": dec_up(lf.bound) if lf.bound.is_finite() else "inf",
                   "test": TEST_UPPER if lf.status == "proved" else "undecided"}
                  for lf in proof.leaves]
        cex = None
        if proof.counterexample is not None:
            lf = proof.counterexample
            cex = {"chart": lf.chart, "point": {k: fraction_str(lo) for k, (lo, _) in
                                                lf.box.items()},
                   "lower": dec_down(lf.bound), "upper": dec_up(lf.bound), "test": TEST_LOWER}
            if ineq.physical is not None:
                from riemann_tre.core.precision import working_dps

                with working_dps(ineq.dps):
                    phys = ineq.physical(lf.chart, lf.box)
                    cex["physical"] = {k: v.str(12, radius=False) for k, v in phys.items()}
        data = {
            "format": FORMAT, "claim": ineq.id, **binding(ineq.id, ineq.region),
            "prover_statement": ineq.statement, "quantity": ineq.quantity,
            "test": "q < 0 on every leaf: the leaf's certified upper bound of q is < 0; a "
                    "counterexample is a point where the certified lower bound of q is > 0",
            "verdict": {"proved": "proved", "fails": "fails"}.get(proof.status, "undecided"),
            "region": _box_json(ineq.region),
            "charts": [{"name": c.name, "meaning": c.meaning, "domain": _box_json(c.domain)}
                       for c in ineq.charts],
            "leaves": leaves, "counterexample": cex, "dps": ineq.dps,
            "stats": {"leaves": proof.n_leaves, "evaluations": proof.evaluations,
                      "seconds": round(proof.seconds, 4), "max_leaves": proof.max_leaves},
            "versions": versions(),
        }
        return cls(data)

    # -- I/O ---------------------------------------------------------------------------------
    def to_json(self) -> str:
        return json.dumps(self.data, indent=1)

    def save(self, path: str) -> str:
        with open(path, "w") as fh:
            fh.write(self.to_json())
        return path

    @classmethod
    def load(cls, path: str) -> Certificate:
        with open(path) as fh:
            return cls(json.load(fh))

    # -- accessors ---------------------------------------------------------------------------
    @property
    def claim(self) -> str:
        return str(self.data.get("claim"))

    @property
    def verdict(self) -> str:
        return str(self.data.get("verdict"))

    @property
    def n_leaves(self) -> int:
        return len(self.data.get("leaves", []))

    def verify(self) -> int:
        """Judge with the independent checker (:func:`riemann_tre.judge.verify.check`): 0
        stands, 3 a leaf fails, 2 malformed or not bound to its statement. (The prover's own
        re-evaluation is :func:`.checker.check`, ``riemann-tre verify --fast``.)"""
        from riemann_tre.judge import check as judge

        return judge(self.data).code

    # -- display -----------------------------------------------------------------------------
    def _repr_html_(self) -> str:
        import html

        d = self.data
        reg = "".join(f"<tr><td>{html.escape(k)}</td><td>[{v[0]}, {v[1]}]</td></tr>"
                      for k, v in d["region"].items())
        rows = []
        for lf in d["leaves"][:200]:
            box = ", ".join(f"{k} &isin; [{v[0]}, {v[1]}]" for k, v in lf["box"].items()
                            if v[0] != v[1])
            rows.append(f"<tr><td>{html.escape(lf['chart'])}</td><td>{box}</td>"
                        f"<td>{html.escape(lf['upper'])}</td><td>{lf['test']}</td></tr>")
        more = (f"<p>... {len(d['leaves']) - 200} more leaves</p>"
                if len(d["leaves"]) > 200 else "")
        cex = ""
        if d.get("counterexample"):
            c = d["counterexample"]
            pt = ", ".join(f"{k} = {v}" for k, v in c["point"].items())
            cex = (f"<p><b>Counterexample</b> ({c['chart']}): {pt}; q &isin; "
                   f"[{c['lower']}, {c['upper']}]</p>")
        return (f"<p><b>{html.escape(d['claim'])}</b>: <b>{d['verdict']}</b> &mdash; "
                f"{html.escape(d.get('statement') or d.get('prover_statement', ''))}"
                f"<br>q = {html.escape(d['quantity'])}</p>"
                f"<table><tr><th>region</th><th>interval</th></tr>{reg}</table>{cex}"
                f"<table><tr><th>chart</th><th>leaf</th><th>upper bound of q</th>"
                f"<th>test</th></tr>{''.join(rows)}</table>{more}")

    def plot(self, chart: str | None = None, dims: tuple[str, str] | None = None,
             ax: Any = None) -> Any:
        """The leaves of one chart over its domain (two coordinates), coloured by the upper
        bound of q; matplotlib is imported here only."""
        import matplotlib.pyplot as plt
        from matplotlib.patches import Rectangle

        charts = {c["name"]: c for c in self.data["charts"]}
        name = chart or next(iter(charts))
        dom = charts[name]["domain"]
        wide = [k for k, (lo, hi) in dom.items() if Fraction(lo) != Fraction(hi)]
        dx, dy = dims or ((wide + wide)[:2] if wide else tuple(dom)[:2])
        if ax is None:
            _, ax = plt.subplots(figsize=(5, 4))
        ups = [float(lf["upper"]) for lf in self.data["leaves"]
               if lf["chart"] == name and lf["upper"] != "inf"]
        lo_u, hi_u = (min(ups), max(ups)) if ups else (0.0, 1.0)
        cmap = plt.get_cmap("viridis")
        for lf in self.data["leaves"]:
            if lf["chart"] != name:
                continue
            (x0, x1), (y0, y1) = ([float(Fraction(v)) for v in lf["box"][k]] for k in (dx, dy))
            undecided = lf["upper"] == "inf" or lf["test"] != TEST_UPPER
            t = 0.0 if undecided else (float(lf["upper"]) - lo_u) / ((hi_u - lo_u) or 1.0)
            ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, edgecolor="k", lw=0.3,
                                   facecolor="red" if undecided else cmap(t)))
        (X0, X1), (Y0, Y1) = ([float(Fraction(v)) for v in dom[k]] for k in (dx, dy))
        ax.set_xlim(X0, X1)
        ax.set_ylim(Y0, Y1)
        ax.set_xlabel(dx)
        ax.set_ylabel(dy)
        ax.set_title(f"{self.claim} ({name}): {self.verdict}, "
                     f"{sum(lf['chart'] == name for lf in self.data['leaves'])} leaves")
        return ax

"""The proof runner the certified claim modules share: a claim's inequality proved by
:func:`riemann_tre.certify.bnb.prove`, its certificate judged by the independent checker
(:mod:`riemann_tre.judge`, which shares no code with the prover) and written to
``RIEMANN_TRE_CERT_DIR`` when that is set, and the verdict that follows.

Kept apart from the claim modules (it registers nothing), so that importing one of them first
does not meet another half-initialised.
"""

from __future__ import annotations

import os
from fractions import Fraction
from typing import Any

from riemann_tre.certify.bnb import Proof, prove
from riemann_tre.certify.registry import build
from riemann_tre.claims import CURRENT_CLAIM, Verdict
from riemann_tre.judge import check


def save_certificate(cert: Any, filename: str) -> str | None:
    """Write ``cert`` as ``filename`` in ``RIEMANN_TRE_CERT_DIR``; ``None`` when it is unset.

    The certificate is named (``name``: the file name without ``.cert.json`` /
    ``.krawczyk.json``) and says which claim of the report it was written for
    (``paper_claim``); ``riemann-tre verify`` compares it with the registered certificate of
    that name (:mod:`paper_checks.registered`)."""
    d = os.environ.get("RIEMANN_TRE_CERT_DIR")
    if not d:
        return None
    cert.data["name"] = filename.removesuffix(".cert.json").removesuffix(".krawczyk.json")
    cert.data["paper_claim"] = CURRENT_CLAIM.get()
    os.makedirs(d, exist_ok=True)
    return str(cert.save(os.path.join(d, filename)))


def region_str(region: dict[str, tuple[Fraction, Fraction]]) -> dict[str, list[str]]:
    """A region's exact end points as strings, as a verdict reports them."""
    return {k: [str(lo), str(hi)] for k, (lo, hi) in region.items()}


def save_proof(proof: Proof, name: str) -> tuple[str | None, int]:
    """The proof's certificate saved as ``NAME.cert.json`` (see :func:`save_certificate`), and
    the independent checker's exit code for it (:func:`riemann_tre.judge.check`)."""
    cert = proof.certificate()
    return save_certificate(cert, f"{name}.cert.json"), check(cert.data).code


def _charts(proof: Proof) -> str:
    parts = []
    for c in proof.inequality.charts:
        n = sum(1 for lf in proof.leaves if lf.chart == c.name)
        dom = ", ".join(f"{k} in [{lo}, {hi}]" for k, (lo, hi) in c.domain.items() if hi > lo)
        parts.append(f"chart {c.name} ({c.meaning}; {dom}): {n} leaves")
    return "; ".join(parts)


def certified(cid: str, region: dict[str, Any] | None, name: str, note: str = "",
               corrected: str | None = None, max_leaves: int = 20000) -> Verdict:
    """The verdict of inequality ``cid`` (:func:`riemann_tre.certify.registry.build`) on
    ``region``: proved, a certified counterexample (fails, with ``corrected``), or undecided
    after ``max_leaves`` leaves or when the checker rejects the certificate (saved as
    ``name``)."""
    ineq = build(cid, region)
    proof = prove(ineq, max_leaves=max_leaves)
    path, code = save_proof(proof, name)
    if code != 0:
        return Verdict("undecided", computed=f"the checker rejected the certificate (code {code})",
                       tolerance="certificate check", details=note)
    reg = region_str(ineq.region)
    common = dict(tolerance="certified: Arb enclosures on every leaf (upper bound of q < 0), "
                            "leaves tiling every chart, judged by the independent checker "
                            "(riemann_tre.judge)",
                  region=reg, leaves=proof.n_leaves, certificate=path)
    if proof.status == "proved":
        return Verdict("proved", computed=f"q = {ineq.quantity} < 0 proved on {_charts(proof)} "
                                          f"({proof.seconds:.2f} s)",
                       details=f"{ineq.statement}. {note}", **common)  # type: ignore[arg-type]
    if proof.status == "fails":
        cert = proof.certificate().data["counterexample"]
        phys = cert.get("physical") or {}
        return Verdict("fails", computed=f"certified counterexample in chart {cert['chart']} at "
                                         f"{cert['point']}: q = {ineq.quantity} in "
                                         f"[{cert['lower']}, {cert['upper']}] > 0"
                                         + (f"; physical point {phys}" if phys else ""),
                       details=f"{ineq.statement}. {note}", corrected=corrected,
                       evidence={"counterexample": cert},
                       **common)  # type: ignore[arg-type]
    return Verdict("undecided", computed=f"undecided after {proof.n_leaves} leaves "
                                         f"(max {max_leaves})", details=note,
                   **common)  # type: ignore[arg-type]


__all__ = ["certified", "region_str", "save_certificate", "save_proof"]

"""The ``prove`` and ``verify`` commands (to be wired into ``riemann-tre`` by the CLI registry).

Interface::

    riemann-tre prove CLAIM_ID [--region KEY=LO:HI ...] [--out CERT.json] [--max-leaves N]
    riemann-tre verify CERT.json

``prove`` exits 0 when the claim is proved, 1 when it is false (a certified counterexample),
4 when undecided within ``--max-leaves``; it writes the certificate (``--out``, default
``CLAIM_ID.cert.json``) in every case. ``verify`` exits 0 when the certificate stands, 3 when
a leaf fails, 2 when the file is malformed or its leaves do not cover its domain.

Each command is a ``configure_*(parser)`` / ``run_*(...)`` pair; :func:`main` runs them
stand-alone (``python -m riemann_tre.certify.cli prove h_bound``).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from typing import Any

PROVED, FALSE, UNDECIDED = 0, 1, 4

__all__ = ["configure_prove", "configure_verify", "main", "prove_report", "run_prove",
           "run_verify", "verify_report"]


def configure_prove(p: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the arguments of ``prove`` to ``p``."""
    # the claim ids are checked when the command runs (prove_report), so that building the
    # parser of every command does not load the prover (verify runs without it)
    p.add_argument("claim_id", help="the inequality to prove (an unknown id lists the known ones)")
    p.add_argument("--region", action="append", default=[], metavar="KEY=LO:HI",
                   help="override a region key (a, b, u0, X, K, s_min): a point or LO:HI, "
                        "exact decimals or p/q; repeatable")
    p.add_argument("--out", default=None, help="certificate path (default CLAIM_ID.cert.json)")
    p.add_argument("--max-leaves", type=int, default=20000, dest="max_leaves",
                   help="stop undecided after this many leaves (1..10000000, default 20000)")
    p.add_argument("--no-progress", action="store_false", dest="progress",
                   help="no progress bar")
    return p


def configure_verify(p: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the arguments of ``verify`` to ``p``."""
    p.add_argument("certificate", help="a certificate JSON written by prove")
    return p


def _region(items: Sequence[str] | dict[str, Any] | None) -> dict[str, Any]:
    from riemann_tre.core.errors import ParameterError

    if items is None:
        return {}
    if isinstance(items, dict):
        return dict(items)
    out: dict[str, Any] = {}
    for it in items:
        key, sep, val = it.partition("=")
        if not sep:
            raise ParameterError(f"--region expects KEY=LO:HI or KEY=VALUE, got {it!r}")
        out[key.strip()] = val.strip()
    return out


def prove_report(claim_id: str, region: Sequence[str] | dict[str, Any] | None = None,
                 out: str | None = None, max_leaves: int = 20000, progress: bool = True
                 ) -> tuple[dict[str, Any], str, int]:
    """Prove ``claim_id`` on ``region`` and write the certificate.

    Returns the JSON summary, the text summary and the exit code (0 proved, 1 fails, 4
    undecided)."""
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.inequalities import build
    from riemann_tre.core.errors import ParameterError

    if not 1 <= max_leaves <= 10_000_000:
        raise ParameterError(f"--max-leaves must be in 1..10000000, got {max_leaves}")
    from riemann_tre.certify.inequalities import ids

    if claim_id not in ids():
        raise ParameterError(f"unknown claim {claim_id!r}; known: {', '.join(ids())}")
    ineq = build(claim_id, _region(region))
    bar: Any = None
    update = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=None, unit="leaf", desc=claim_id, file=sys.stderr)

        def update(done: int, pending: int) -> None:
            if done != bar.n:  # redraw when a leaf is decided (tqdm rate-limits the drawing)
                bar.set_postfix(pending=pending, refresh=False)
                bar.update(done - bar.n)

    try:
        proof = prove(ineq, max_leaves=max_leaves, progress=update)
    finally:
        if bar is not None:
            bar.close()
    cert = proof.certificate()
    try:
        path = cert.save(out or f"{claim_id}.cert.json")
    except OSError as exc:
        raise ParameterError(f"cannot write the certificate {out}: {exc.strerror}") from None
    lines = [f"{claim_id}: {proof.status} ({proof.n_leaves} leaves, {proof.evaluations} "
             f"evaluations, {proof.seconds:.2f} s); certificate: {path}",
             f"  {ineq.statement}"]
    data: dict[str, Any] = {"claim": claim_id, "status": proof.status,
                            "statement": ineq.statement, "leaves": proof.n_leaves,
                            "evaluations": proof.evaluations, "certificate": str(path)}
    if proof.counterexample is not None:
        c = cert.data["counterexample"]
        data["counterexample"] = c
        lines.append(f"  counterexample ({c['chart']}): {c['point']}; q in [{c['lower']}, "
                     f"{c['upper']}]" + (f"; physical {c['physical']}" if c.get("physical")
                                         else ""))
    return data, "\n".join(lines), {"proved": PROVED, "fails": FALSE}.get(proof.status,
                                                                          UNDECIDED)


def verify_report(path: str) -> tuple[dict[str, Any], str, int]:
    """Check a certificate file: the JSON summary, the checker's verdict, exit 0 / 3 / 2."""
    from riemann_tre.certify.checker import check_file

    res = check_file(path)
    return {"certificate": path, "code": res.code, "verdict": str(res)}, f"{path}: {res}", res.code


def run_prove(claim_id: str, region: Sequence[str] | dict[str, Any] | None = None,
              out: str | None = None, max_leaves: int = 20000, progress: bool = True) -> int:
    """Prove ``claim_id`` on ``region``, write the certificate, print a summary; exit code."""
    _, text, code = prove_report(claim_id, region, out, max_leaves, progress)
    print(text)
    return code


def run_verify(path: str) -> int:
    """Check a certificate file; print the checker's verdict; exit 0 / 3 / 2."""
    _, text, code = verify_report(path)
    print(text)
    return code


def main(argv: Sequence[str] | None = None) -> int:
    """Stand-alone entry point with the two sub-commands."""
    parser = argparse.ArgumentParser(prog="riemann_tre.certify.cli")
    sub = parser.add_subparsers(dest="cmd", required=True)
    configure_prove(sub.add_parser("prove", help="prove a claim and write its certificate"))
    configure_verify(sub.add_parser("verify", help="re-check a certificate"))
    args = parser.parse_args(argv)
    if args.cmd == "prove":
        return run_prove(args.claim_id, args.region, args.out, args.max_leaves, args.progress)
    return run_verify(args.certificate)


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())

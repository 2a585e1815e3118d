"""The ``prove`` command (wired into ``riemann-tre`` by the CLI registry).

Interface::

    riemann-tre prove CLAIM_ID [--region KEY=LO:HI ...] [--out CERT.json] [--max-leaves N]

``prove`` exits 0 when the claim is proved, 1 when it is false (a certified counterexample),
4 when undecided within ``--max-leaves``, 3 when the independent checker
(:mod:`riemann_tre.judge`, run on every proof and disproof) does not confirm the prover; it
writes the certificate (``--out``, default ``CLAIM_ID.cert.json``) in every case. ``verify``
is :mod:`riemann_tre.cli.verify` (the independent checker, which needs no module of the
prover).

It is a ``configure_prove(parser)`` / ``run_prove(...)`` pair; :func:`main` runs it
stand-alone (``python -m riemann_tre.certify.cli prove h_bound``).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from typing import Any

PROVED, FALSE, UNDECIDED, NOT_CONFIRMED = 0, 1, 4, 3

__all__ = ["configure_prove", "leaf_bar", "main", "prove_report", "run_prove"]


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
                 out: str | None = None, max_leaves: int = 20000, progress: bool = True,
                 *, run: Callable[..., Any] | None = None, where: str | None = None,
                 extra: dict[str, Any] | None = None) -> tuple[dict[str, Any], str, int]:
    """Prove ``claim_id`` on ``region`` and write the certificate.

    ``run(claim_id, region, max_leaves, progress)`` searches (default: the serial branch and
    bound :func:`riemann_tre.certify.bnb.prove`; ``riemann_tre.sweep.cli`` passes the Dask
    campaign, with ``where`` it ran and ``extra`` for the JSON summary). Returns the JSON
    summary, the text summary and the exit code (0 proved, 1 fails, 4 undecided, 3 when the
    independent checker does not confirm a proof or a disproof)."""
    from riemann_tre.certify.registry import ids
    from riemann_tre.core.errors import ParameterError

    if not 1 <= max_leaves <= 10_000_000:
        raise ParameterError(f"--max-leaves must be in 1..10000000, got {max_leaves}")
    if claim_id not in ids():
        raise ParameterError(f"unknown claim {claim_id!r}; known: {', '.join(ids())}")
    bar, update = leaf_bar(claim_id, progress)
    try:
        proof = (run or _serial)(claim_id, _region(region), max_leaves, update)
    finally:
        if bar is not None:
            bar.close()
    cert = proof.certificate()
    try:
        path = cert.save(out or f"{claim_id}.cert.json")
    except OSError as exc:
        raise ParameterError(f"cannot write the certificate {out}: {exc.strerror}") from None
    statement = cert.data.get("statement", proof.inequality.statement)
    on = f" on {where}" if where else ""
    lines = [f"{claim_id}: {proof.status} ({proof.n_leaves} leaves, {proof.evaluations} "
             f"evaluations, {proof.seconds:.2f} s{on}); certificate: {path}",
             f"  {statement}"]
    data: dict[str, Any] = {"claim": claim_id, "status": proof.status,
                            "statement": statement, "leaves": proof.n_leaves,
                            "evaluations": proof.evaluations, "certificate": str(path),
                            **(extra or {})}
    code = {"proved": PROVED, "fails": FALSE}.get(proof.status, UNDECIDED)
    if proof.status in ("proved", "fails"):  # the independent checker's verdict on it
        from riemann_tre.judge import check

        judged = check(cert.data)
        data["checker"] = {"code": judged.code, "lines": judged.lines}
        lines.append(f"  independent checker: {str(judged).splitlines()[0]}"
                     + ("" if judged.code == 0 else f" ({'; '.join(judged.lines)})"))
        if judged.code != 0:
            code = NOT_CONFIRMED
    if proof.counterexample is not None:
        c = cert.data["counterexample"]
        data["counterexample"] = c
        lines.append(f"  counterexample ({c['chart']}): {c['point']}; q in [{c['lower']}, "
                     f"{c['upper']}]" + (f"; physical {c['physical']}" if c.get("physical")
                                         else ""))
    return data, "\n".join(lines), code


def _serial(claim_id: str, region: dict[str, Any], max_leaves: int, progress: Any) -> Any:
    from riemann_tre.certify.bnb import prove
    from riemann_tre.certify.registry import build

    return prove(build(claim_id, region), max_leaves=max_leaves, progress=progress)


def leaf_bar(desc: str, enabled: bool) -> tuple[Any, Any]:
    """A progress bar of decided leaves on stderr and its ``progress(done, pending)`` updater
    (``(None, None)`` when not ``enabled``)."""
    if not enabled:
        return None, None
    from tqdm.auto import tqdm

    bar = tqdm(total=None, unit="leaf", desc=desc, file=sys.stderr)

    def update(done: int, pending: int) -> None:
        if done != bar.n:  # redraw when a leaf is decided (tqdm rate-limits the drawing)
            bar.set_postfix(pending=pending, refresh=False)
            bar.update(done - bar.n)

    return bar, update


def run_prove(claim_id: str, region: Sequence[str] | dict[str, Any] | None = None,
              out: str | None = None, max_leaves: int = 20000, progress: bool = True) -> int:
    """Prove ``claim_id`` on ``region``, write the certificate, print a summary; exit code."""
    _, text, code = prove_report(claim_id, region, out, max_leaves, progress)
    print(text)
    return code


def main(argv: Sequence[str] | None = None) -> int:
    """Stand-alone entry point of ``prove`` (``verify`` is :mod:`riemann_tre.cli.verify`)."""
    parser = argparse.ArgumentParser(prog="riemann_tre.certify.cli")
    sub = parser.add_subparsers(dest="cmd", required=True)
    configure_prove(sub.add_parser("prove", help="prove a claim and write its certificate"))
    args = parser.parse_args(argv)
    return run_prove(args.claim_id, args.region, args.out, args.max_leaves, args.progress)


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())

"""The registered certificates of the report: what each certificate ``check --certify`` writes
must prove (entry point group ``riemann_tre.certificates``, read by ``riemann-tre verify``).

``certificates.json`` beside this file maps each certificate's name to the fields that fix its
statement: the prover's claim id and the exact region for a branch-and-bound certificate, the
problem and its exact parameters for a Krawczyk certificate. ``verify`` refuses a certificate
that carries a registered name but other fields: a proof for ``a = 13`` named
``h_bound_racket`` does not prove the racket's statement. The file is a list of statements,
not of results; ``tests/test_judge_report.py`` checks that it is exactly what the report
writes. After changing a claim's region, regenerate it from a fresh run::

    riemann-tre check --certify DIR && python -m paper_checks.registered DIR
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

FILE = Path(__file__).with_name("certificates.json")
#: The fields of a certificate that fix what it proves, by format.
FIELDS = {"riemann_tre-certificate/1": ("claim", "region"),
          "riemann_tre-krawczyk/1": ("problem", "params")}

__all__ = ["FIELDS", "FILE", "certificates", "entry", "main"]


def certificates() -> dict[str, dict[str, Any]]:
    """``{name: {field: value}}`` of every registered certificate."""
    data: dict[str, dict[str, Any]] = json.loads(FILE.read_text())
    return data


def entry(cert: dict[str, Any]) -> dict[str, Any]:
    """The registered fields of a certificate dictionary."""
    return {k: cert[k] for k in FIELDS[cert["format"]]}


def main(argv: list[str] | None = None) -> int:
    """Write ``certificates.json`` from a folder written by ``check --certify``."""
    (folder,) = argv if argv is not None else sys.argv[1:]
    out = {}
    for f in sorted(Path(folder).glob("*.json")):
        cert = json.loads(f.read_text())
        out[cert["name"]] = entry(cert)
    lines = [f" {json.dumps(k)}: {json.dumps(v, sort_keys=True)}" for k, v in sorted(out.items())]
    FILE.write_text("{\n" + ",\n".join(lines) + "\n}\n")  # one certificate a line
    print(f"{len(out)} certificates registered in {FILE}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

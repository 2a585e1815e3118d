"""``riemann-tre verify CERT.json|DIR ...``: judge certificates with the independent checker.

The verdict is :mod:`riemann_tre.judge`'s: its own statement of the claim on the certificate's
region (a certificate whose statement, charts or canonical hash differ is refused), the exact
tiling of every chart, and ``q < 0`` re-proved on every leaf with its own enclosures; a
``fails`` certificate by the checker's value at the counterexample. A certificate that names a
registered certificate of a plug-in (entry point group :data:`CERTIFICATES_GROUP`; the paper's
report registers every certificate ``check --certify`` writes) must prove exactly the
registered claim on the registered region: a proof for ``a = 13`` is not the racket's.
``--fast`` re-evaluates instead with the prover's own enclosures
(:mod:`riemann_tre.certify.checker`), after the checker's statement, hash and chart tests.

Exit status: 0 every certificate stands; 3 one fails; 2 one is malformed or refused.
"""

from __future__ import annotations

import argparse
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any

from riemann_tre.core.errors import ParameterError

#: Entry-point group of registered certificates: each loads to a callable returning
#: ``{name: {field: value}}``, the fields a certificate of that name must carry (for the
#: paper's report, ``paper_checks.registered``).
CERTIFICATES_GROUP = "riemann_tre.certificates"

__all__ = ["CERTIFICATES_GROUP", "configure_verify", "registered", "verify_report"]


def configure_verify(p: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the arguments of ``verify`` to ``p``."""
    p.add_argument("certificate", nargs="+",
                   help="certificate JSON files written by prove or check --certify, or "
                        "folders of them")
    p.add_argument("--fast", action="store_true",
                   help="re-evaluate with the prover's own enclosures instead of the "
                        "independent checker (shared code: not a proof check)")
    return p


def registered() -> dict[str, dict[str, Any]]:
    """The registered certificates of every installed plug-in, by name."""
    out: dict[str, dict[str, Any]] = {}
    for ep in entry_points(group=CERTIFICATES_GROUP):
        out.update(ep.load()())
    return out


def _files(paths: list[str]) -> list[Path]:
    files: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found = sorted(p.glob("*.json"))
            if not found:
                raise ParameterError(f"{p}: a folder without certificate files (*.json)")
            files += found
        elif p.is_file():
            files.append(p)
        else:
            raise ParameterError(f"{p}: no such certificate file or folder")
    return files


def _binding(data: dict[str, Any], reg: dict[str, dict[str, Any]]) -> tuple[int, str]:
    """(0, note) when the certificate is the registered one it names, or names none;
    (2, reason) when a registered field (the claim and region, or the Krawczyk problem and
    parameters) differs."""
    name = data.get("name")
    if name is None:
        return 0, "registered as: none (a certificate of the statement it carries)"
    if name not in reg:
        return 0, f"registered as: {name!r} is not a registered certificate"
    for key, want in reg[name].items():
        if data.get(key) != want:
            return 2, (f"refused: the registered certificate {name!r} has {key} = {want}; "
                       f"this one has {data.get(key)!r}")
    return 0, f"registered as: {name} (written for {data.get('paper_claim')})"


def _one(path: Path, fast: bool, reg: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """One certificate: the checker's verdict (or, with ``fast``, the prover's re-evaluation
    after the checker's binding tests), then the registered-certificate test."""
    import json

    from riemann_tre.judge import verify as judge

    v = judge.check_file(str(path)) if not fast else _fast(path)
    lines = list(v.lines)
    if v.claim != "?":
        code, note = _binding(json.loads(path.read_text()), reg)
        lines.append(note)
        v.code = max(v.code, code) if code else v.code
    v.lines = lines
    text = str(v).splitlines()
    return {"certificate": str(path), "code": v.code, "claim": v.claim,
            "statement": v.statement, "region": v.region, "verdict": v.verdict,
            "lines": lines, "text": "\n".join(text[:1] + [f"file: {path}"] + text[1:])}


def _fast(path: Path) -> Any:
    """``--fast``: the checker's statement and hash tests, then the prover's re-evaluation."""
    from riemann_tre.certify.checker import check_file
    from riemann_tre.judge import verify as judge

    v = judge.check_file(str(path), leaves=False)
    if v.code != judge.OK:
        return v
    res = check_file(str(path))
    v.code = res.code
    v.lines = list(res.messages)
    v.base = ("the prover's own enclosures, riemann_tre.certify (--fast: not the independent "
              "checker), python-flint and riemann_tre.core")
    return v


def verify_report(paths: list[str] | str, fast: bool = False) -> tuple[dict[str, Any], str, int]:
    """Judge the certificates at ``paths``: the JSON summary, the text, the exit code."""
    files = _files([paths] if isinstance(paths, str) else list(paths))
    reg = registered()
    results = [_one(f, fast, reg) for f in files]
    codes = {r["code"] for r in results}
    code = 2 if 2 in codes else 3 if 3 in codes else 0
    stands = sum(r["code"] == 0 for r in results)
    text = "\n\n".join(r["text"] for r in results)
    if len(results) > 1:
        text += f"\n\n{stands} of {len(results)} certificates stand"
    data = {"certificates": [{k: v for k, v in r.items() if k != "text"} for r in results],
            "code": code}
    return data, text, code

"""The time to verify every certificate the report writes, with the independent checker.

Run:  python benchmarks/bench_verify.py [DIR]
      python benchmarks/bench_verify.py --trusted-base

Writes the report's certificates (``riemann-tre check --certify DIR``, into a temporary folder
unless DIR is given and already holds them), then judges every file with the independent
checker (:mod:`riemann_tre.judge`) and, as the baseline of the same run, with the prover's own
enclosures (``verify --fast``, :mod:`riemann_tre.certify.checker`). Target (issue 19): all of
them in under 5 minutes on 2 cores. Prints per certificate the checker's time and the
bisections it needed, and the totals with their ratio to the fast re-evaluation,
in wall-clock and in CPU time of the process (on a shared machine the wall time is mostly
the wait for a core).

``--trusted-base`` prints instead the checker's trusted base as ``docs/certify.md`` tabulates
it: every module of ``riemann_tre/judge/`` and each ``riemann_tre`` module outside it that the
checker imports, with its lines in all and its lines of code (lines that hold a token other
than a comment, a docstring or a blank, by :mod:`tokenize` and :mod:`ast`).

No number here is asserted by the test suite.
"""

from __future__ import annotations

import ast
import io
import json
import subprocess
import sys
import tempfile
import time
import tokenize
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def code_lines(path: Path) -> tuple[int, int]:
    """Lines in all, and lines of code: those holding a token that is not a comment, a blank
    or a docstring (the first string statement of a module, class or function)."""
    src = path.read_text()
    doc: set[int] = set()
    for node in ast.walk(ast.parse(src)):
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            first = node.body[0] if node.body else None
            if (isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant)
                    and isinstance(first.value.value, str)):
                doc.update(range(first.lineno, (first.end_lineno or first.lineno) + 1))
    skip = {tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE, tokenize.INDENT, tokenize.DEDENT,
            tokenize.ENDMARKER}
    code: set[int] = set()
    for t in tokenize.generate_tokens(io.StringIO(src).readline):
        if t.type not in skip:  # a multi-line token (a string) counts on every line it spans
            code.update(range(t.start[0], t.end[0] + 1))
    return len(src.splitlines()), len(code - doc)


def trusted_base() -> list[Path]:
    """The modules of ``riemann_tre/judge/`` and the ``riemann_tre`` modules outside it that
    they import (found by walking their import statements)."""
    pkg = ROOT / "riemann_tre"
    todo = sorted((pkg / "judge").glob("*.py"))
    seen: list[Path] = []
    while todo:
        f = todo.pop(0)
        if f in seen:
            continue
        seen.append(f)
        for node in ast.walk(ast.parse(f.read_text())):
            names = [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level \
                else [a.name for a in node.names] if isinstance(node, ast.Import) else []
            for name in names:
                if name.startswith("riemann_tre."):
                    base = ROOT / Path(*name.split("."))
                    dep = base.with_suffix(".py") if base.with_suffix(".py").exists() \
                        else base / "__init__.py"
                    if dep.exists() and dep not in seen:
                        todo.append(dep)
    return seen


def print_trusted_base() -> int:
    """The table of :func:`trusted_base` with :func:`code_lines` and the totals."""
    total = code = 0
    for f in trusted_base():
        n, c = code_lines(f)
        total, code = total + n, code + c
        print(f"{str(f.relative_to(ROOT)):<42} {n:6d} {c:6d}")
    print(f"{'total':<42} {total:6d} {code:6d}")
    return 0


def main(argv: list[str]) -> int:
    if argv[:1] == ["--trusted-base"]:
        return print_trusted_base()
    from riemann_tre.certify.checker import check_file as fast_check
    from riemann_tre.judge import check_file

    folder = Path(argv[0]) if argv else Path(tempfile.mkdtemp(prefix="tre_certs_"))
    if not any(folder.glob("*.json")):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "riemann_tre.cli.main", "check", "--certify",
                        str(folder), "--format", "json"], check=True, stdout=subprocess.DEVNULL)
        print(f"check --certify {folder}: {time.perf_counter() - t0:.1f} s")
    files = sorted(folder.glob("*.json"))
    total = fast_total = cpu = fast_cpu = 0.0
    rows, bad = [], []
    for f in files:
        t0, c0 = time.perf_counter(), time.process_time()
        v = check_file(str(f))
        t1, c1 = time.perf_counter(), time.process_time()
        fast = fast_check(str(f)).code if "certificate/1" in f.read_text()[:200] else None
        t2, c2 = time.perf_counter(), time.process_time()
        total += t1 - t0
        fast_total += t2 - t1
        cpu += c1 - c0
        fast_cpu += c2 - c1
        rows.append((f.name, v.code, t1 - t0, c1 - c0, v.lines[-1] if v.lines else ""))
        if v.code != 0 or fast not in (0, None):
            bad.append(f.name)
    for name, code, sec, csec, line in sorted(rows, key=lambda r: -r[3]):
        print(f"{sec:8.2f} s wall {csec:8.2f} s cpu  code {code}  {name}  {line[:60]}")
    # wall time on a shared machine is mostly waiting for a core: the CPU time of this
    # process is the cost of the check itself
    print(f"\n{len(files)} certificates: independent checker {total:.1f} s wall, {cpu:.1f} s cpu "
          f"(target < 300 s), prover's re-evaluation {fast_total:.1f} s wall, {fast_cpu:.1f} s "
          f"cpu, ratio {cpu / max(fast_cpu, 1e-9):.1f}x in cpu")
    print(json.dumps({"certificates": len(files), "judge_seconds": round(total, 2),
                      "judge_cpu_seconds": round(cpu, 2), "fast_seconds": round(fast_total, 2),
                      "fast_cpu_seconds": round(fast_cpu, 2), "not_standing": bad}))
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

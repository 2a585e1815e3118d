"""The time to verify every certificate the report writes, with the independent checker.

Run:  python benchmarks/bench_verify.py [DIR]

Writes the report's certificates (``riemann-tre check --certify DIR``, into a temporary folder
unless DIR is given and already holds them), then judges every file with the independent
checker (:mod:`riemann_tre.judge`) and, as the baseline of the same run, with the prover's own
enclosures (``verify --fast``, :mod:`riemann_tre.certify.checker`). Target (issue 19): all of
them in under 5 minutes on 2 cores. Prints per certificate the checker's time and the
bisections it needed, and the totals with their ratio to the fast re-evaluation.

No number here is asserted by the test suite.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def main(argv: list[str]) -> int:
    from riemann_tre.certify.checker import check_file as fast_check
    from riemann_tre.judge import check_file

    folder = Path(argv[0]) if argv else Path(tempfile.mkdtemp(prefix="tre_certs_"))
    if not any(folder.glob("*.json")):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "riemann_tre.cli.main", "check", "--certify",
                        str(folder), "--format", "json"], check=True, stdout=subprocess.DEVNULL)
        print(f"check --certify {folder}: {time.perf_counter() - t0:.1f} s")
    files = sorted(folder.glob("*.json"))
    total = fast_total = 0.0
    rows, bad = [], []
    for f in files:
        t0 = time.perf_counter()
        v = check_file(str(f))
        t1 = time.perf_counter()
        fast = fast_check(str(f)).code if "certificate/1" in f.read_text()[:200] else None
        t2 = time.perf_counter()
        total += t1 - t0
        fast_total += t2 - t1
        rows.append((f.name, v.code, t1 - t0, v.lines[-1] if v.lines else ""))
        if v.code != 0 or fast not in (0, None):
            bad.append(f.name)
    for name, code, sec, line in sorted(rows, key=lambda r: -r[2]):
        print(f"{sec:8.2f} s  code {code}  {name}  {line[:70]}")
    print(f"\n{len(files)} certificates: independent checker {total:.1f} s (target < 300 s), "
          f"prover's re-evaluation {fast_total:.1f} s, ratio {total / max(fast_total, 1e-9):.1f}x")
    print(json.dumps({"certificates": len(files), "judge_seconds": round(total, 2),
                      "fast_seconds": round(fast_total, 2), "not_standing": bad}))
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

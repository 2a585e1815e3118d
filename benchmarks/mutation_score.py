"""Mutation score of the certified layer's enclosures (issue 19, part 4).

Runs the one-token mutation sampler ``/work/shared/tools/mutation_sample.py`` over the modules
of ``riemann_tre.certify`` (and the Carlson / Landen evaluators of ``riemann_tre.integrals``),
one module at a time, logging one JSON line per mutant to ``results_<tag>_<module>.jsonl``, and
prints a score table (made / killed / surviving) from those files.

The sampler edits each module in place: run this ONLY in a scratch clone, never in a working
tree (``git clone -q /work/main /tmp/mut && cd /tmp/mut``, then copy any uncommitted file under
test from the working tree). The clone's package must be the one imported: this script sets
``PYTHONPATH`` to the clone for every run (the venv has the working tree installed editable).

Usage, from the scratch clone, with the venv's python::

    python benchmarks/mutation_score.py run --tag before [MODULE ...]   # the sampler
    python benchmarks/mutation_score.py recheck --tag after --from before [MODULE ...]
    python benchmarks/mutation_score.py table before after

``run`` makes every mutant of the sampler (default modules: :data:`MODULES`) and runs the
module's test globs on it (a module with two globs runs the sampler's loop here);
``--first GLOB`` runs the matching test files before the others (the same tests kill the same
mutants, sooner: ``--first 'tests/test_certify_[fm]*.py'`` for ``flip.py``), ``--resume``
continues an interrupted run from its results file. ``recheck`` re-applies only the mutants
that survived the ``--from`` run (the sampler's own candidate rule, read from its source) and
runs ``tests/test_certify_mutants.py`` on each (``--tests`` to change): since a survivor
passed every other test, a mutant killed by the new file is exactly a mutant the re-run sampler
kills; the killed mutants of the ``--from`` run are carried over. ``table`` prints, per module, the
mutants made / killed / surviving of each tag, then the survivors of the last tag.
"""

from __future__ import annotations

import argparse
import ast
import glob
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

SAMPLER = Path("/work/shared/tools/mutation_sample.py")
CERT_TESTS = "tests/test_*cert*.py"
# test_agm, test_elliptic, test_integrate, test_known_carlson, test_known_closed_forms (and
# test_known_pari); test_periods (40 s a run) is left out to keep a mutant under 20 s
INTEGRAL_TESTS = "tests/test_[aeik][gln][mlot]*.py"
MODULES = {
    "riemann_tre/certify/tail.py": CERT_TESTS,
    "riemann_tre/certify/um.py": CERT_TESTS,
    "riemann_tre/certify/boxes.py": CERT_TESTS,
    "riemann_tre/certify/krawczyk.py": CERT_TESTS,
    "riemann_tre/certify/inequalities.py": CERT_TESTS,
    "riemann_tre/certify/steps.py": CERT_TESTS,
    # test_flip_mutants.py holds the tests that kill flip's survivors (not in the glob)
    "riemann_tre/certify/flip.py": (CERT_TESTS, "tests/test_flip_mutants.py"),
    "riemann_tre/integrals/carlson.py": INTEGRAL_TESTS,
    "riemann_tre/integrals/agm.py": INTEGRAL_TESTS,
}


def _env() -> dict[str, str]:
    # one pytest process per mutant (the suite's default is -n auto: two workers per mutant
    # would take both cores of the shared machine, and -x stops sooner without xdist)
    return {**os.environ, "PYTHONPATH": os.getcwd(),
            "PYTEST_ADDOPTS": (os.environ.get("PYTEST_ADDOPTS", "") + " -n 0").strip()}


def _results(tag: str, module: str) -> Path:
    return Path(f"results_{tag}_{Path(module).stem}.jsonl")


def _check_clone() -> None:
    if Path.cwd().resolve() == Path("/work/main"):
        sys.exit("refusing to mutate the working tree: run this in a scratch clone")
    code = "import riemann_tre, sys; sys.stdout.write(riemann_tre.__file__)"
    where = subprocess.run([sys.executable, "-c", code], env=_env(), capture_output=True,
                           text=True, check=True).stdout
    if not Path(where).resolve().is_relative_to(Path.cwd().resolve()):
        sys.exit(f"riemann_tre is imported from {where}, not from this clone")


def run(tag: str, modules: list[str], first: str | None = None, resume: bool = False) -> None:
    """The sampler over each module, one at a time.

    ``first`` (a glob) or ``resume`` run the sampler's loop here instead (same candidates, same
    skipped lines, same rows): the test files matching ``first`` run before the others (a
    mutant is killed by the same tests, sooner), and ``resume`` keeps the rows already in the
    results file and makes only the mutants not yet there.
    """
    _check_clone()
    for mod in modules:
        tests = MODULES.get(mod, CERT_TESTS)
        globs = (tests,) if isinstance(tests, str) else tests
        if first is None and not resume and len(globs) == 1:
            with _results(tag, mod).open("w") as out:
                subprocess.run([sys.executable, str(SAMPLER), sys.executable, "--tests",
                                globs[0], mod], stdout=out, env=_env(), check=True)
            continue
        head = sorted(glob.glob(first)) if first else []
        files = head + [f for f in sorted({f for g in globs for f in glob.glob(g)})
                        if f not in head]
        f = _results(tag, mod)
        done = {json.loads(x)["line"] for x in f.read_text().splitlines() if x} \
            if resume and f.exists() else set()
        src = Path(mod).read_text()
        lines = src.splitlines(keepends=True)
        with f.open("a" if resume else "w") as out:
            for line, col, old, new in _candidates()(src):
                text = lines[line - 1]
                if line in done or text.lstrip().startswith(_SKIPPED):
                    continue
                row = {"module": mod, "line": line, "was": text.strip()[:120],
                       "now": (text[:col] + new + text[col + len(old):]).strip()[:120]}
                row["killed"] = _killed(mod, lines, line, text[:col] + new
                                        + text[col + len(old):], files)
                out.write(json.dumps({k: row[k] for k in ("module", "line", "killed", "was",
                                                          "now")}) + "\n")
                out.flush()


#: Lines the sampler never mutates (its main loop's rule).
_SKIPPED = ("def ", "class ", "raise ", "import ", "from ")


def _killed(mod: str, lines: list[str], line: int, mutated: str, files: list[str]) -> bool:
    """Write the mutant (line ``line`` replaced by ``mutated``), run ``files`` with ``-x``,
    restore the module; killed when pytest fails or times out (the sampler's rule)."""
    backup = mod + ".orig"
    shutil.copy(mod, backup)
    try:
        Path(mod).write_text("".join(lines[:line - 1] + [mutated] + lines[line:]))
        p = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p",
                            "no:cacheprovider", *files], capture_output=True, text=True,
                           timeout=600, env=_env())
        return p.returncode != 0
    except subprocess.TimeoutExpired:
        return True
    finally:
        shutil.move(backup, mod)


def _candidates():
    """The sampler's ``candidates`` function (and its ``SWAP`` table), from its source."""
    tree = ast.parse(SAMPLER.read_text())
    keep = [n for n in tree.body if isinstance(n, ast.Import | ast.ImportFrom)
            or (isinstance(n, ast.FunctionDef) and n.name == "candidates")
            or (isinstance(n, ast.Assign) and any(getattr(t, "id", "") == "SWAP"
                                                  for t in n.targets))]
    ns: dict = {}
    exec(compile(ast.Module(body=keep, type_ignores=[]), str(SAMPLER), "exec"), ns)
    return ns["candidates"]


def recheck(tag: str, base: str, modules: list[str], tests: str) -> None:
    """Re-apply the survivors of ``base`` and run ``tests`` on each."""
    _check_clone()
    candidates = _candidates()
    files = sorted(glob.glob(tests))
    for mod in modules:
        rows = [json.loads(x) for x in _results(base, mod).read_text().splitlines() if x]
        src = Path(mod).read_text()
        lines = src.splitlines(keepends=True)
        by_line = {ln: (col, old, new) for ln, col, old, new in candidates(src)}
        with _results(tag, mod).open("w") as out:
            for row in rows:
                if not row["killed"]:
                    col, old, new = by_line[row["line"]]
                    text = lines[row["line"] - 1]
                    mutated = text[:col] + new + text[col + len(old):]
                    assert mutated.strip()[:120] == row["now"], (mod, row["line"])
                    row = {**row, "killed": _killed(mod, lines, row["line"], mutated, files)}
                out.write(json.dumps(row) + "\n")
                out.flush()


def table(tags: list[str]) -> None:
    """Made / killed / surviving per module and tag; then the survivors of the last tag."""
    head = f"{'module':<34}" + "".join(f"{t + ' made/killed/surv':>28}" for t in tags)
    print(head)
    last: list[dict] = []
    for mod in MODULES:
        cells = []
        for t in tags:
            f = _results(t, mod)
            if not f.exists():
                cells.append(f"{'-':>28}")
                continue
            rows = [json.loads(x) for x in f.read_text().splitlines() if x]
            k = sum(r["killed"] for r in rows)
            cells.append(f"{f'{len(rows)}/{k}/{len(rows) - k}':>28}")
            if t == tags[-1]:
                last += [r for r in rows if not r["killed"]]
        print(f"{mod:<34}" + "".join(cells))
    print(f"\nsurvivors ({tags[-1]}):")
    for r in last:
        print(f"  {Path(r['module']).name}:{r['line']}: {r['was']}  ->  {r['now']}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--tag", default="before")
    r.add_argument("--first", help="a glob of test files to run before the others")
    r.add_argument("--resume", action="store_true",
                   help="keep the rows already made, make the rest")
    r.add_argument("modules", nargs="*")
    c = sub.add_parser("recheck")
    c.add_argument("--tag", default="after")
    c.add_argument("--from", dest="base", default="before")
    c.add_argument("--tests", default="tests/test_certify_mutants.py")
    c.add_argument("modules", nargs="*")
    t = sub.add_parser("table")
    t.add_argument("tags", nargs="*", default=["before", "after"])
    a = ap.parse_args()
    if a.cmd == "run":
        run(a.tag, a.modules or list(MODULES), a.first, a.resume)
    elif a.cmd == "recheck":
        recheck(a.tag, a.base, a.modules or list(MODULES), a.tests)
    else:
        table(a.tags)


if __name__ == "__main__":
    main()

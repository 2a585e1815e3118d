"""The notebooks in notebooks/ run top to bottom without errors (small settings), and are stored
without outputs."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
NAMES = ["01_surface_and_cycles", "02_periods_residues_monodromy",
         "03_h_function_and_theorem1", "04_dzhanibekov_and_monster", "05_verification_report",
         "06_physics_from_euler_to_twist", "07_sweeps_with_xarray", "08_every_rigid_body"]
#: The physics notebook presents the mechanics layer itself (Euler's equations, Eq. 1, the
#: phase space and the twist map), whose functions have no front-door wrapper.
#: The real-body atlas notebook reads the atlas's verdicts and draws their maps, which have no
#: front-door wrapper either (riemann_tre.sweep.verdicts, riemann_tre.figures.verdicts), and
#: compares eps_S with the paper's bounds (paper_checks.claims_realbodies.twist_bounds).
LAYER_IMPORTS = {"06_physics_from_euler_to_twist": {"riemann_tre.mechanics"},
                 "08_every_rigid_body": {"riemann_tre.sweep", "riemann_tre.figures.verdicts",
                                         "paper_checks.claims_realbodies"}}


def test_the_notebooks_exist():
    assert [p.stem for p in NOTEBOOKS] == NAMES


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_stored_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None, path.name
    src = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
    assert "RIEMANN_TRE_FAST" in src


_IMPORT = re.compile(r"^\s*(?:from|import)\s+((?:riemann_tre|paper_checks)[\w.]*)",
                     re.MULTILINE)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebooks_use_the_front_door(path):
    """The notebooks reach the library through ``riemann_tre`` (Surface, Body, the errors) and
    ``riemann_tre.api`` (the figure door), not through the modules of its layers; the paper
    through ``paper_checks`` (its claims) and ``paper_checks.figures`` (its figure recipes)."""
    nb = nbformat.read(path, as_version=4)
    src = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
    allowed = {"riemann_tre", "riemann_tre.api", "paper_checks", "paper_checks.figures"}
    assert set(_IMPORT.findall(src)) <= allowed | LAYER_IMPORTS.get(path.stem, set()), path.name
    # the paper's figures are redrawn by its recipes, not re-assembled from the samplers
    assert not re.search(r"figures\.(twist|flip|monster)_curve\(", src), path.name


#: The numbered equations of the paper's main text: the order of its seven
#: ``\begin{equation}`` environments in the LaTeX source (labels eqder, eqdeltaphi, omega, eqth,
#: eqF, eqdzh, monstereq; the theorem and the ``$$`` displays are not numbered). The
#: supplement's equations follow; the notebooks cite those by section.
PAPER_EQUATIONS = {"dpsi/dphi": 1, "Delta phi": 2, "omega": 3, "Theorem 1 bounds": 4,
                   "F = (h - ln u)/sqrt(ab)": 5, "Dzhanibekov": 6, "Monster flip": 7}
_CITE = re.compile(r"Eqs?\.\s*\(?(\d+)\)?(?:\s*(?:and|-|,)\s*\(?(\d+)\)?)?")


def _text(path):
    nb = nbformat.read(path, as_version=4)
    return "\n".join(c.source for c in nb.cells)


def test_equation_numbers_are_the_papers():
    """Issue 21: notebook 01 called omega "Eq. 3", the API page "Eq. 4"; notebook 04 called
    the Monster flip "Eq. 8", which the main text does not have. One numbering, the paper's."""
    texts = {p.stem[:2]: _text(p) for p in NOTEBOOKS}
    for tag, text in texts.items():
        for m in _CITE.finditer(text):
            numbers = [int(n) for n in m.groups() if n]
            assert max(numbers) <= len(PAPER_EQUATIONS), (tag, m.group(0))
    omega = re.compile(r"form (?:\$\\omega\$ of Eq\. \(?|\(Eq\. )(\d)")
    found = [int(n) for t in texts.values() for n in omega.findall(t)]
    assert found and set(found) == {PAPER_EQUATIONS["omega"]}, found  # 01 and 06
    monster = [int(n) for n in re.findall(r"(?:solv\w+|where) Eq\. \(?(\d)", texts["04"])]
    monster += [int(n) for n in re.findall(r"= 2\\pi\$ \(Eq\. (\d)\)", texts["04"])]
    assert len(monster) >= 3 and set(monster) == {PAPER_EQUATIONS["Monster flip"]}, monster


_ANY_IMPORT = re.compile(r"^\s*(?:from|import)\s+([A-Za-z_]\w*)", re.MULTILINE)


def _requirement_names(reqs):
    return {re.split(r"[\s<>=!~;\[]", r, maxsplit=1)[0].lower().replace("_", "-") for r in reqs}


def test_the_notebooks_extra_installs_what_they_import():
    """``pip install ".[notebooks]"`` (issue 21) brings every module the notebooks import, with
    the project's own dependencies: each third-party import is mapped to its distribution by
    ``importlib.metadata.packages_distributions`` (the installed metadata, not a list kept
    here), and the extra has a Jupyter front end and the kernel."""
    import tomllib
    from importlib.metadata import packages_distributions

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extra = _requirement_names(project["optional-dependencies"]["notebooks"])
    provided = _requirement_names(project["dependencies"]) | extra | {"riemann-tre"}
    assert {"ipykernel", "ipywidgets"} <= extra and extra & {"jupyterlab", "notebook"}
    dists = packages_distributions()
    imported = set()
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        imported |= set(_ANY_IMPORT.findall(
            "\n".join(c.source for c in nb.cells if c.cell_type == "code")))
    third_party = {m for m in imported - set(sys.stdlib_module_names)
                   if m not in ("riemann_tre", "paper_checks")}
    assert "ipywidgets" in third_party and "IPython" in third_party  # the check sees them
    missing = {m: dists.get(m) for m in third_party
               if not {d.lower().replace("_", "-") for d in dists.get(m, [])} & provided}
    assert not missing, missing


@pytest.fixture
def kernel_env(monkeypatch):
    """The kernel inherits the environment: small settings, the inline backend (as in Jupyter
    and the docs build, docs/conf.py), and the checkout on the path."""
    monkeypatch.setenv("RIEMANN_TRE_FAST", "1")
    monkeypatch.setenv("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    path = os.environ.get("PYTHONPATH", "")
    parts = [str(ROOT)] + [str(Path(p).resolve()) for p in path.split(os.pathsep) if p]
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(dict.fromkeys(parts)))


_RUNNER = """
import re, sys, nbformat, nbclient
path = sys.argv[1]
nb = nbformat.read(path, as_version=4)
client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                 resources={"metadata": {"path": sys.argv[2]}})
client.execute()  # raises CellExecutionError on the first failing cell
errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
          if o.get("output_type") == "error"]
if errors:
    raise SystemExit("error outputs: %r" % errors)
# Every plot is shown as an image: a cell with plt.show() has a PNG output, and no output is
# the text of a Figure (what a non-interactive backend such as Agg shows instead).
for i, c in enumerate(nb.cells):
    if c.cell_type != "code":
        continue
    outs = c.get("outputs", [])
    texts = [o.get("text", "") + o.get("data", {}).get("text/plain", "") for o in outs
             if "image/png" not in o.get("data", {})]
    if any(re.match(r"<\\w*Figure size", t) for t in texts):  # Figure, PaperFigure
        raise SystemExit("cell %d shows a Figure as text only: %r" % (i, texts))
    if "plt.show()" in c.source and not any("image/png" in o.get("data", {}) for o in outs):
        raise SystemExit("cell %d: plt.show() showed no image" % i)
"""


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs(path, kernel_env):
    # In a child process with a hard timeout: the kernel client then shares no event loop or
    # ZMQ state with the rest of the test session (in-process, one run hung after other tests).
    r = subprocess.run([sys.executable, "-c", _RUNNER, str(path), str(path.parent)],
                       capture_output=True, text=True, timeout=600, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, r.stderr[-3000:]


def test_the_gif_door_throws_the_body_in_its_state(tmp_path):
    """``riemann_tre.api.figures.throw_gif`` (notebook 06) is
    :func:`riemann_tre.figures.animation.animate` for the mechanics body of a front-door Body,
    on the trajectory of its state; a body without a state is thrown on the separatrix."""
    pytest.importorskip("matplotlib")
    from PIL import Image

    from riemann_tre import Body
    from riemann_tre.api import figures
    from riemann_tre.figures.animation import animate

    racket = Body.from_ab("12.54", "0.06", name="racket")
    thrown = racket.with_state(momentum=("-0.1231", "-0.9924", "0.0085"))
    assert thrown.c is not None and thrown.c < 0
    kw = {"frames": 3, "fps": 4, "dpi": 20, "size": 2.0, "pause": 0}
    door = figures.throw_gif(thrown, tmp_path / "door.gif", **kw)
    direct = animate(thrown.rigid, tmp_path / "direct.gif", c=thrown.c, **kw)
    separatrix = figures.throw_gif(racket, tmp_path / "sep.gif", **kw)
    assert door.read_bytes() == direct.read_bytes()
    assert separatrix.read_bytes() != door.read_bytes()
    with Image.open(door) as im:
        assert im.n_frames == 3

"""The paper's plug-ins for ``riemann-tre`` (entry points in ``pyproject.toml``).

* commands (group ``riemann_tre.commands``): :data:`CHECK` (``riemann-tre check``, the
  verification report) and :data:`FIGURES` (``riemann-tre figures``, the paper's figures);
* the paper's statements about the library's solutions (group ``riemann_tre.annotations``,
  :mod:`riemann_tre.effects.annotations`): the bounds of Theorem 1 and Proposition 1 as printed
  (:func:`twist_annotation`, shown by ``riemann-tre twist``) and the approximations of the
  Dzhanibekov precession and of the Monster flip (:func:`flip_annotation`,
  :func:`monster_annotation`, shown by ``riemann-tre flip`` and ``riemann-tre monster``),
  all evaluated by :mod:`paper_checks.formulas`;
* the bodies of Table 1 (group ``riemann_tre.bodies``): :data:`paper_checks.printed.TABLE1_BODIES`.

Importing this module is cheap: the claims, sympy and matplotlib are imported by the commands
that use them.
"""

from __future__ import annotations

import argparse
import dis
import inspect
import os
from collections.abc import Callable
from typing import Any

from riemann_tre.cli.options import bounded_int, limit_help
from riemann_tre.cli.registry import Command, Output


def writable_dir(path: str) -> str:
    """``path`` made if needed and checked writable (``OSError`` otherwise), before any work."""
    os.makedirs(path, exist_ok=True)
    if not os.path.isdir(path):
        raise NotADirectoryError(20, "not a directory", path)
    if not os.access(path, os.W_OK):
        raise PermissionError(13, "cannot write into the folder", path)
    return path


# --- check ----------------------------------------------------------------------------------
def uses_dps(check: Callable[..., Any]) -> bool:
    """Whether the claim function ``check(dps)`` reads its argument ``dps`` at all (in its body
    or in a function nested in it); a claim that does not is exact or at fixed precision."""
    for ins in dis.get_instructions(check):
        if ins.argval == "dps" and ins.opname.startswith(("LOAD_FAST", "LOAD_DEREF",
                                                          "LOAD_CLOSURE", "STORE_DEREF")):
            return True
    return False


def _args_check(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("--select", metavar="PATTERN",
                    help="run the claims whose id matches this glob or contains this text")
    sp.add_argument("--format", choices=["table", "json", "md"], default="table",
                    help="output format (default table; --json is --format json)")
    sp.add_argument("--out", metavar="DIR", help="directory for report.json and report.md")
    sp.add_argument("--strict", action="store_true", help="exit 3 when a claim fails")
    sp.add_argument("--no-progress", action="store_true",
                    help="no progress bar on stderr (it is shown only on a terminal)")
    sp.add_argument("--certify", metavar="DIR", default=None,
                    help="also write the certificate of every certified claim (cert.*) to DIR "
                         "(re-check each with riemann-tre verify DIR/NAME.cert.json)")


#: Where the certified claims write their certificates (``check --certify DIR``).
CERT_DIR = "RIEMANN_TRE_CERT_DIR"


def _run_check(ns: argparse.Namespace) -> Output:
    import json
    import os
    import sys

    from paper_checks import REGISTRY
    from riemann_tre.core.errors import ParameterError

    if ns.select is not None and not ns.select.strip():
        raise ParameterError("--select must not be empty (leave it out to run every claim)")
    if ns.out:
        writable_dir(ns.out)
    selected = REGISTRY.select(ns.select)
    if not selected:
        raise ParameterError(f"--select {ns.select!r} matches no claim id (e.g. "
                             f"{', '.join(REGISTRY.ids()[:3])})")
    ignoring = [c.id for c in selected if not uses_dps(c.check)]
    if ns.certify:
        writable_dir(ns.certify)
    old = os.environ.get(CERT_DIR)
    if ns.certify:
        os.environ[CERT_DIR] = ns.certify  # read by paper_checks.claims_certified
    try:
        rep = REGISTRY.run(ns.dps, ns.select,
                           progress=not ns.no_progress and sys.stderr.isatty())
    finally:
        if ns.certify:
            if old is None:
                del os.environ[CERT_DIR]
            else:
                os.environ[CERT_DIR] = old
    if ns.out:
        for path in rep.write(ns.out):
            print(f"wrote {path}", file=sys.stderr)
    data = rep.to_json()
    data["dps_ignored_by"] = ignoring
    header = (f"--dps {ns.dps} is passed to each claim; {len(ignoring)} of {len(selected)} "
              "are exact or at fixed precision and ignore it: "
              f"{', '.join(ignoring) if ignoring else '(none)'}\n"
              "The certified claims (cert.*) run their Arb branch and bound in this report: "
              "'proved' and 'fails' there are certified over the stated region"
              + (f"; certificates in {ns.certify}" if ns.certify else
                 " (--certify DIR writes the certificates)") + ".")
    if ns.format == "json" or ns.json:
        text = json.dumps(data, indent=2)
    elif ns.format == "md":
        title, _, rest = rep.to_markdown().partition("\n")
        text = f"{title}\n\n{header}\n{rest}"
    else:
        text = f"{header}\n\n{rep.to_table()}"
    code = 1 if rep.crashed else (3 if ns.strict and rep.any_fails else 0)
    return Output(data, text, exit_code=code, preformatted=True)


#: ``riemann-tre check``.
CHECK = Command("check", "the verification report of the paper: every claim, with its verdict",
                _args_check, _run_check, source=__name__)


# --- figures --------------------------------------------------------------------------------
FORMATS = ("png", "pdf", "svg")


def figure_recipes() -> dict[str, Callable[..., Any]]:
    """The paper's figures by file name (:data:`paper_checks.figures.FIGURES`)."""
    from paper_checks.figures import FIGURES

    return dict(FIGURES)


def save_figure_function() -> Callable[..., Any]:
    """The library's deterministic ``save_figure`` (:mod:`riemann_tre.figures.style`)."""
    from riemann_tre.figures.style import save_figure

    return save_figure


def selected_names(select: str | None, names: list[str] | None = None) -> list[str]:
    """The figure names chosen by ``--select`` (comma-separated; all when ``None``) among
    ``names`` (default: those of :func:`figure_recipes`).

    Raises
    ------
    ParameterError
        An unknown name; the message lists the allowed ones.
    """
    from riemann_tre.core.errors import ParameterError

    if names is None:
        names = list(figure_recipes())
    if select is None:
        return list(names)
    chosen = [s.strip() for s in select.split(",") if s.strip()]
    bad = [s for s in chosen if s not in names]
    if bad or not chosen:
        raise ParameterError(
            f"unknown figure {', '.join(map(repr, bad)) or repr(select)}; allowed: "
            f"{', '.join(names)}"
        )
    return list(dict.fromkeys(chosen))


#: The names of the paper's figures, in the order of :data:`paper_checks.figures.FIGURES`
#: (for the help text, without importing matplotlib; ``tests/test_figures.py`` checks that the
#: help names every recipe).
FIGURE_NAMES = ("fig1", "fig_bodies", "fig_flip_sequence", "fig_euler_angles", "fig2", "fig3",
                "fig3_3d", "fig3_domain", "fig7", "fig8", "fig_dzhanibekov", "fig9", "fig10")


def _args_figures(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("--out", default="figures", metavar="DIR",
                    help="output directory (default: figures)")
    sp.add_argument("--select", metavar="NAME", help="comma-separated figure names (default: "
                    f"all of {', '.join(FIGURE_NAMES)})")
    sp.add_argument("--format", choices=FORMATS, default="png", help="file format (png)")
    sp.add_argument("--dpi", type=bounded_int("--dpi"), default=200, metavar="N",
                    help=limit_help("--dpi", "raster resolution (default 200)"))


def _run_figures(ns: argparse.Namespace) -> Output:
    import matplotlib.pyplot as plt

    save_figure = save_figure_function()
    recipes = figure_recipes()
    names = selected_names(ns.select, list(recipes))
    writable_dir(ns.out)
    files = []
    for name in names:
        recipe = recipes[name]
        kw = {"dps": ns.dps} if "dps" in inspect.signature(recipe).parameters else {}
        fig = recipe(**kw)
        try:
            path = save_figure(fig, os.path.join(ns.out, f"{name}.{ns.format}"), dpi=ns.dpi)
        finally:
            plt.close(fig)
        files.append(str(path))
    return Output({"files": files}, "\n".join(files))


#: ``riemann-tre figures``.
FIGURES = Command("figures", "write the paper's figures (Fig. 2, 3, 7, 8, Dzhanibekov, 9, 10) "
                  "to files", _args_figures, _run_figures, source=__name__)


# --- annotations: the paper's bounds and approximations next to the solutions ----------------
def twist_annotation(p: Any, sol: Any, dps: int) -> Any:
    """Each bound of Theorem 1 and Proposition 1 as printed (``u0 = 1/2``,
    :func:`paper_checks.formulas.paper_bounds`) at the solution ``sol`` of
    :func:`riemann_tre.effects.tre.twist_defect`, at ``dps`` digits (the ``bounds`` of
    ``riemann-tre twist`` and of ``Surface.twist()``)."""
    from paper_checks.formulas import paper_bounds
    from riemann_tre.effects.annotations import Annotation

    return Annotation(bounds=dict(paper_bounds(p, sol.u.value, sol.epsilon.value, "0.5",
                                               dps=dps)))


def flip_annotation(p: Any, sol: Any, dps: int) -> Any:
    """The paper's approximation of the Dzhanibekov precession
    (:func:`paper_checks.formulas.flip_approximation`; the ``approx`` of ``riemann-tre flip``)."""
    from paper_checks.formulas import FLIP_FORMULA, flip_approximation
    from riemann_tre.effects.annotations import Annotation

    return Annotation(approx=flip_approximation(p, dps=dps), approx_formula=FLIP_FORMULA)


def monster_annotation(p: Any, sol: Any, dps: int) -> Any:
    """The paper's approximation of the Monster flip in the region of ``sol``
    (:func:`paper_checks.formulas.monster_approximation`; the ``approx`` of
    ``riemann-tre monster``)."""
    from paper_checks.formulas import MONSTER_FORMULAS, monster_approximation
    from riemann_tre.effects.annotations import Annotation

    return Annotation(approx=monster_approximation(p, sol.region, dps=dps),
                      approx_formula=MONSTER_FORMULAS[sol.region][0])

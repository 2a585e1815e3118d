"""The documentation site works offline and shows what was typed (issue 21).

CI checks the real build: ``docs/check_links.py`` fails it on any remote script or style and
on raw TeX (``tests/test_check_links.py`` tests that checker on hand-made pages). These tests
are fast and build no site from the real sources: they read the settings of ``docs/conf.py``
without importing it (the test extra has no Sphinx), check the page titles of the sources, and,
where Sphinx and myst-nb are installed, build one small page with a notebook that holds widget
state under those settings.
"""

from __future__ import annotations

import ast
import importlib.util
import json
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _settings() -> dict[str, Any]:
    """The literal assignments of docs/conf.py (``name = <literal>``), without running it."""
    out: dict[str, Any] = {}
    for node in ast.parse((DOCS / "conf.py").read_text()).body:
        targets = ([node.target] if isinstance(node, ast.AnnAssign) else
                   node.targets if isinstance(node, ast.Assign) else [])
        value = getattr(node, "value", None)
        for t in targets:
            if isinstance(t, ast.Name) and value is not None:
                try:
                    out[t.id] = ast.literal_eval(value)
                except ValueError:
                    out[t.id] = value
    return out


def test_conf_loads_nothing_from_a_cdn():
    conf = _settings()
    # myst-nb's default loads require.js and the widget manager from two CDNs on every page of
    # a notebook that holds widget state
    assert conf["nb_ipywidgets_js"] == {}
    assert "sphinx-mathjax-offline" in conf["extensions"]  # MathJax from _static
    assert "mathjax_path" not in conf  # (the offline extension sets it to its local copy)
    for name in ("html_js_files", "html_css_files"):
        for entry in conf.get(name, []):
            path = entry[0] if isinstance(entry, tuple | list) else entry
            assert not re.match(r"(https?:)?//", path), (name, path)
            assert (DOCS / "_static" / path).exists(), path
    assert "sphinx.ext.intersphinx" not in conf["extensions"]  # would fetch inventories


def test_conf_keeps_the_text_as_typed_and_the_notebooks_at_full_quality():
    conf = _settings()
    assert conf["smartquotes"] is False  # "--dps" stays "--dps", not an en dash
    src = (DOCS / "conf.py").read_text()
    assert not re.search(r"""environ(\.setdefault\(|\[)\s*["']RIEMANN_TRE_FAST""", src)


def _headings(text: str) -> list[str]:
    return [line for line in text.splitlines() if re.match(r"#{1,6} ", line)]


def test_page_titles_hold_no_mathematics():
    """A page title is in the sidebar of every page; with ``$h$`` it showed ``\\(h\\)`` on the
    pages without MathJax. (Section headings with mathematics appear only on their own page,
    which loads MathJax.)"""
    titles = {}
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        cells = json.loads(nb.read_text())["cells"]
        md = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
        titles[nb.name] = _headings(md)[0]
    for page in sorted(DOCS.glob("*.md")):
        heads = _headings(page.read_text())
        if heads:
            titles[page.name] = heads[0]
    assert titles["03_h_function_and_theorem1.ipynb"] == "# 3. The function *h* and Theorem 1"
    for name, title in titles.items():
        assert title.startswith("# ") and "$" not in title and "\\(" not in title, (name, title)


_NOTEBOOK = {
    "cells": [{"cell_type": "markdown", "id": "a1", "metadata": {},
               "source": ["# A page\n", "\n", "Run with --dps 30 and --certify DIR; "
                          "the value 'proved' and $x^2$.\n"]},
              {"cell_type": "code", "id": "a2", "metadata": {}, "execution_count": 1,
               "source": ["1 + 1"],
               "outputs": [{"output_type": "execute_result", "execution_count": 1,
                            "metadata": {}, "data": {"text/plain": ["2"]}}]}],
    "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                "language": "python"},
                 "widgets": {"application/vnd.jupyter.widget-state+json": {
                     "version_major": 2, "version_minor": 0,
                     "state": {"k1": {"model_name": "FloatSliderModel",
                                      "model_module": "@jupyter-widgets/controls",
                                      "model_module_version": "2.0.0", "state": {}}}}}},
    "nbformat": 4, "nbformat_minor": 5,
}


@pytest.mark.skipif(importlib.util.find_spec("myst_nb") is None
                    or importlib.util.find_spec("sphinx") is None,
                    reason="the docs extra (Sphinx, myst-nb) is not installed")
def test_a_notebook_with_widget_state_builds_offline_and_as_typed(tmp_path):
    """One page built with the site's settings: a notebook holding widget state (as the
    executed interactive cells do) gets no remote script, and ``--dps`` stays as typed.
    (myst-nb's default would load two CDN scripts there; ``tests/test_check_links.py`` shows
    that the checker reports such pages.)"""
    from myst_nb.core.config import NbParserConfig

    cdn = NbParserConfig().ipywidgets_js
    assert cdn and all(re.match(r"https://", url) for url in cdn)  # what the setting removes
    conf = _settings()
    src = tmp_path / "src"
    src.mkdir()
    (src / "index.ipynb").write_text(json.dumps(_NOTEBOOK))
    check = importlib.util.spec_from_file_location("check_links", DOCS / "check_links.py")
    assert check is not None and check.loader is not None
    checker = importlib.util.module_from_spec(check)
    check.loader.exec_module(checker)

    (src / "conf.py").write_text("\n".join([
        'extensions = ["myst_nb", "sphinx-mathjax-offline"]',
        'nb_execution_mode = "off"',
        f"smartquotes = {conf['smartquotes']!r}",
        f"nb_ipywidgets_js = {conf['nb_ipywidgets_js']!r}",
        'myst_enable_extensions = ["dollarmath"]',
    ]) + "\n")
    site = tmp_path / "site"
    r = subprocess.run([sys.executable, "-m", "sphinx", "-q", "-b", "html", "-d",
                        str(tmp_path / "doctrees"), str(src), str(site)],
                       capture_output=True, text=True, timeout=300, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, r.stderr[-2000:]
    pages = checker.read_site(site)
    assert checker.not_offline(site, pages) == []
    assert checker.raw_tex(site, pages) == []
    html = (site / "index.html").read_text()
    assert "--dps 30" in html and "--certify DIR" in html and "'proved'" in html
    assert "\u2013" not in html and "\u2018" not in html  # no en dash, no curly quote
    assert "widget-state+json" in html  # the page holds the state, and loads nothing for it


@pytest.mark.skipif(importlib.util.find_spec("sphinx") is None,
                    reason="the docs extra (Sphinx) is not installed")
@pytest.mark.parametrize(("code", "stdout", "written"), [
    (1, "# Verification report\n\n| id | verdict |\n", True),  # a claim fails: shown
    (0, "| id | verdict |\n", True),
    (1, "", False),  # a crash (a traceback, exit 1): the build must fail, not show nothing
    (2, "| id |\n", False),
])
def test_the_report_page_is_never_silently_empty(tmp_path, monkeypatch, code, stdout, written):
    """``riemann-tre check`` exits with 1 when a claim fails and when it crashes; the site's
    report page came out empty (the title only) after a crash in ``claims._region_md``."""
    import types

    spec = importlib.util.spec_from_file_location("site_conf", DOCS / "conf.py")
    assert spec is not None and spec.loader is not None
    conf = importlib.util.module_from_spec(spec)
    monkeypatch.setattr(sys, "path", list(sys.path))  # conf.py puts the checkout on it
    monkeypatch.setenv("MPLBACKEND", os.environ.get("MPLBACKEND", "Agg"))  # and sets this
    spec.loader.exec_module(conf)
    monkeypatch.setattr(conf, "HERE", tmp_path)
    done = subprocess.CompletedProcess([], code, stdout=stdout, stderr="Traceback ...")
    monkeypatch.setattr(conf.subprocess, "run", lambda *a, **k: done)
    app = types.SimpleNamespace(builder=types.SimpleNamespace(name="html"))
    report = tmp_path / "_generated" / "report.md"
    if written:
        conf._report(app)
        assert "| id |" in report.read_text()
    else:
        with pytest.raises(RuntimeError, match="riemann-tre check failed"):
            conf._report(app)
        assert not report.exists()

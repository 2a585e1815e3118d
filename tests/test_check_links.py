"""``docs/check_links.py`` finds the broken links of a built site (on a small hand-made site)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _checker():  # docs/ is not a package: load the script by its path
    spec = importlib.util.spec_from_file_location("check_links", ROOT / "docs" / "check_links.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _site(tmp_path: Path, links: str) -> Path:
    (tmp_path / "_static").mkdir()
    (tmp_path / "_static" / "style.css").write_text("")
    (tmp_path / "api").mkdir()
    (tmp_path / "api" / "mod.html").write_text(
        '<h1 id="module-mod">mod</h1><dt id="mod.f">f</dt><a name="old-anchor"></a>'
        '<a href="../index.html#top">up</a>')
    (tmp_path / "index.html").write_text(f'<p id="top"></p>{links}')
    return tmp_path


def test_good_links_pass(tmp_path: Path) -> None:
    check = _checker()
    site = _site(tmp_path, '<link href="_static/style.css"><a href="api/mod.html#mod.f">f</a>'
                           '<a href="api/mod.html#old-anchor">a</a><a href="#top">t</a>'
                           '<a href="https://www.sphinx-doc.org/en/master/">s</a>'
                           '<a href="mailto:someone@example.org">m</a>')
    assert check.broken_links(site, check.read_site(site)) == []
    assert check.main([str(site)]) == 0


def test_broken_links_are_reported(tmp_path: Path) -> None:
    check = _checker()
    site = _site(tmp_path, '<a href="api/mod.html#mod.g">missing anchor</a>'
                           '<a href="api/gone.html">missing page</a>'
                           '<img src="_images/fig.png"><a href="#nowhere">x</a>'
                           '<a href="https://example.org:99999/">bad port</a>')
    problems = check.broken_links(site, check.read_site(site))
    assert sorted(p.split(" (")[1] for p in problems) == [
        "malformed URL)", "no anchor #mod.g)", "no anchor #nowhere)", "no file fig.png)",
        "no file gone.html)"]
    assert check.main([str(site)]) == 1

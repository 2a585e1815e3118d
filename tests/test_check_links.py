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
    (tmp_path / "_static").mkdir(parents=True, exist_ok=True)
    (tmp_path / "_static" / "style.css").write_text("")
    (tmp_path / "api").mkdir(exist_ok=True)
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


def test_a_remote_script_or_style_is_reported(tmp_path: Path) -> None:
    """Issue 21: the widget pages loaded require.js and the widget manager from CDNs. Every
    way a page can make the browser fetch from another host is reported; links to follow are
    not resources."""
    check = _checker()
    remote = [
        '<script src="https://cdnjs.cloudflare.com/ajax/libs/require.js/2.3.4/require.min.js">'
        '</script>',
        '<script src="_static/x.js" data-jupyter-widgets-cdn="https://cdn.jsdelivr.net/npm/">'
        '</script>',
        '<link rel="stylesheet" href="//fonts.example.org/css?family=X">',
        '<img src="http://example.org/logo.png">',
        '<iframe src="https://www.example.org/embed"></iframe>',
        '<style>@import url("https://fonts.example.org/a.css");</style>',
        '<div style="background: url(https://example.org/bg.png)"></div>',
        '<script>var s = document.createElement("script"); '
        's.src = "https://cdn.example.org/lib.js";</script>',
    ]
    for html in remote:
        site = _site(tmp_path / str(remote.index(html)), html)
        problems = check.not_offline(site, check.read_site(site))
        assert len(problems) == 1 and problems[0].endswith("(remote)"), (html, problems)
        assert check.main([str(site)]) == 1
    css_site = _site(tmp_path / "css", '<link rel="stylesheet" href="_static/style.css">')
    (css_site / "_static" / "style.css").write_text('@import "//cdn.example.org/theme.css";')
    assert len(check.not_offline(css_site, check.read_site(css_site))) == 1
    local = _site(tmp_path / "local", '<script src="_static/x.js"></script>'
                                      '<link rel="stylesheet" href="_static/style.css">'
                                      '<link rel="canonical" href="https://example.org/">'
                                      '<a href="https://www.sphinx-doc.org/">Sphinx</a>'
                                      '<script>var see = "https://example.org/page";</script>'
                                      '<script type="application/vnd.jupyter.widget-state+json">'
                                      '{"state": {}}</script>')
    (local / "_static" / "x.js").write_text("")
    assert check.not_offline(local, check.read_site(local)) == []
    assert check.main([str(local)]) == 0


def test_raw_tex_without_mathjax_is_reported(tmp_path: Path) -> None:
    r"""Issue 21: a page title with ``$h$`` showed ``\(h\)`` in the sidebar of the pages that
    load no MathJax. TeX in code, ``pre`` and scripts is not shown as mathematics."""
    check = _checker()
    raw = _site(tmp_path / "raw", '<div class="sphinxsidebar"><a href="#top">3. The function '
                                  '<span class="math">\\(h\\)</span></a></div>')
    assert len(check.raw_tex(raw, check.read_site(raw))) == 1
    assert check.main([str(raw)]) == 1
    (raw / "_static" / "mathjax").mkdir()  # the same site, now with MathJax
    (raw / "_static" / "mathjax" / "tex-chtml.js").write_text("")
    typeset = _site(tmp_path / "raw", '<script src="_static/mathjax/tex-chtml.js"></script>'
                                      '<p><span class="math">\\(h\\)</span></p>')
    assert check.raw_tex(typeset, check.read_site(typeset)) == []
    code = _site(tmp_path / "code", '<pre>\\(h\\)</pre><code>\\[x\\]</code>'
                                    '<script>var tex = "\\\\(h\\\\)";</script><p>h and x</p>')
    assert check.raw_tex(code, check.read_site(code)) == []

r"""Check every link of the built HTML site: each local target exists, each anchor is defined.

Sphinx's ``linkcheck`` builder checks local *files* and external URLs, but reports the in-page
anchors (``#equation-f-carlson``, ``#module-riemann_tre.api``) that every cross-reference becomes
as "unchecked"; ``-n`` checks that a cross-reference has a target when it is resolved, not that
the page and the anchor it points to are there in the output. This script reads the HTML that
was written and checks, for every ``href`` and ``src``:

* a relative link (``page.html#anchor``, ``_static/x.css``, ``../_images/fig.png``): the file
  exists in the site and, when there is a fragment, the target page defines that ``id``;
* an external ``http(s)`` URL: it is well-formed (there is no network to fetch it; see
  ``docs/conf.py`` for ``RIEMANN_TRE_LINKCHECK_EXTERNAL``).

It also checks that the site works offline and shows its mathematics (issue 21):

* no page loads anything from another host: no ``script``, ``img``, ``iframe``, ``link`` (but
  ``rel="canonical"`` or ``"alternate"``), media or ``object`` element has an ``http(s)://`` or
  ``//host`` URL in any attribute (``src``, ``href``, ``data-jupyter-widgets-cdn``, ...), no
  inline script names a remote ``.js`` or ``.css`` file, no inline style or style sheet of the
  site imports or uses a remote ``url()``; links for the reader to follow (``<a href>``) are
  not resources and stay allowed;
* no page shows raw TeX: a page whose text (outside scripts, styles, code and ``pre``) holds
  ``\(`` or ``\[`` must load MathJax (a page title with ``$h$`` is in the sidebar of every
  page, and shows as ``\(h\)`` on the pages without mathematics).

Usage (after ``python -m sphinx -b html docs docs/_build/html``)::

    python docs/check_links.py docs/_build/html

Exit status 0 when every link is good and nothing is remote or raw, 1 with one line per
problem otherwise.
"""

from __future__ import annotations

import re
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

_HOST = re.compile(r"[A-Za-z0-9-]+(\.[A-Za-z0-9-]+)+")


#: Elements whose URLs the browser fetches by itself (links to follow, ``<a>``, are not).
_RESOURCE_TAGS = {"script", "link", "img", "iframe", "source", "video", "audio", "track",
                  "embed", "object", "input", "image", "use"}
_NOT_FETCHED_LINKS = {"canonical", "alternate"}
_REMOTE = re.compile(r"^\s*(?:https?:)?//|https?://", re.IGNORECASE)
_REMOTE_CSS = re.compile(r"@import\s+(?:url\()?\s*[\"']?\s*(?:https?:)?//"
                         r"|url\(\s*[\"']?\s*(?:https?:)?//", re.IGNORECASE)
_REMOTE_FILE_IN_SCRIPT = re.compile(
    r"[\"'](?:https?:)?//[^\"'\s]+\.(?:m?js|css)(?:\?[^\"']*)?[\"']", re.IGNORECASE)
_RAW_TEX = re.compile(r"\\\(|\\\[")
_HIDDEN = {"script", "style", "pre", "code", "textarea"}


class _Page(HTMLParser):
    """The ids a page defines, the links it makes, the remote resources it loads, and whether
    it shows raw TeX."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[str] = []
        self.remote: list[str] = []
        self.mathjax = False
        self.raw_tex: list[str] = []  # bits of visible text with \( or \[
        self._stack: list[str] = []
        self._hidden = 0
        self._in: str | None = None  # "script" or "style" while inside one

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        values = dict(attrs)
        for name, value in attrs:
            if value is None:
                continue
            if name == "id" or (name == "name" and tag == "a"):
                self.ids.add(value)
            elif (name == "href" and tag in ("a", "link")) or (name == "src" and tag in (
                    "img", "script", "iframe", "source", "video", "audio")):
                self.links.append(value)
        rel = set((values.get("rel") or "").lower().split())
        if tag in _RESOURCE_TAGS and not (tag == "link" and rel & _NOT_FETCHED_LINKS):
            for name, value in attrs:
                if value and name not in ("integrity", "crossorigin") and _REMOTE.search(value):
                    self.remote.append(f"<{tag} {name}={value!r}>")
        style = values.get("style")
        if style and _REMOTE_CSS.search(style):
            self.remote.append(f"<{tag} style={style!r}>")
        if tag == "script" and "mathjax" in (values.get("src") or "").lower():
            self.mathjax = True
        if tag in ("script", "style"):
            self._in = tag
        if tag in _HIDDEN:
            self._hidden += 1
        if tag not in _VOID:
            self._stack.append(tag)

    def handle_endtag(self, tag: str) -> None:
        if tag in _VOID or tag not in self._stack:
            return
        while self._stack:
            top = self._stack.pop()
            if top in _HIDDEN:
                self._hidden -= 1
            if top == tag:
                break
        if tag in ("script", "style"):
            self._in = None

    def handle_data(self, data: str) -> None:
        css = _REMOTE_CSS.search(data) if self._in == "style" else None
        if css:
            self.remote.append(f"<style> {css.group(0)}...")
        elif self._in == "script":
            m = _REMOTE_FILE_IN_SCRIPT.search(data)
            if m:
                self.remote.append(f"<script> {m.group(0)}")
        elif not self._hidden and _RAW_TEX.search(data):
            self.raw_tex.append(data.strip()[:80])


_VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
         "track", "wbr"}


def well_formed_url(url: str) -> bool:
    """Whether an external ``http(s)`` URL has a host name with a dot, a valid port, no blanks.

    >>> well_formed_url("https://docs.python.org/3/library/re.html#re.sub")
    True
    >>> well_formed_url("https://example.org:99999/"), well_formed_url("http://exa mple.org")
    (False, False)
    """
    parts = urlsplit(url)
    try:
        parts.port  # noqa: B018 (raises ValueError on a malformed port)
    except ValueError:
        return False
    return (parts.scheme in ("http", "https") and bool(_HOST.fullmatch(parts.hostname or ""))
            and not re.search(r"\s", url))


def read_site(site: Path) -> dict[Path, _Page]:
    """Every HTML page under ``site``, by resolved path."""
    pages: dict[Path, _Page] = {}
    for path in sorted(site.rglob("*.html")):
        page = _Page()
        page.feed(path.read_text(encoding="utf-8", errors="replace"))
        pages[path.resolve()] = page
    return pages


def broken_links(site: Path, pages: dict[Path, _Page]) -> list[str]:
    """One line ``page: link (why)`` per broken link of the ``pages`` of ``site``."""
    problems = []
    for path, page in pages.items():
        where = path.relative_to(site.resolve())
        for link in page.links:
            parts = urlsplit(link)
            if parts.scheme in ("http", "https"):
                if not well_formed_url(link):
                    problems.append(f"{where}: {link} (malformed URL)")
                continue
            if parts.scheme or parts.netloc:  # mailto:, data:, javascript:, //host: not ours
                continue
            target = (path.parent / unquote(parts.path)).resolve() if parts.path else path
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                problems.append(f"{where}: {link} (no file {target.name})")
            elif parts.fragment and target.suffix == ".html":
                ids = pages[target].ids if target in pages else set()
                if unquote(parts.fragment) not in ids:
                    problems.append(f"{where}: {link} (no anchor #{parts.fragment})")
    return problems


def not_offline(site: Path, pages: dict[Path, _Page]) -> list[str]:
    """One line ``page: resource (remote)`` per resource a page or a style sheet of the site
    loads from another host."""
    problems = [f"{path.relative_to(site.resolve())}: {what} (remote)"
                for path, page in pages.items() for what in page.remote]
    for css in sorted(site.rglob("*.css")):
        m = _REMOTE_CSS.search(css.read_text(encoding="utf-8", errors="replace"))
        if m:
            problems.append(f"{css.relative_to(site)}: {m.group(0)}... (remote)")
    return problems


def raw_tex(site: Path, pages: dict[Path, _Page]) -> list[str]:
    """One line per page that shows TeX it does not typeset (it loads no MathJax)."""
    return [f"{path.relative_to(site.resolve())}: {page.raw_tex[0]!r} (raw TeX, no MathJax)"
            for path, page in pages.items() if page.raw_tex and not page.mathjax]


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__)
        return 2
    site = Path(argv[0])
    if not (site / "index.html").exists():
        print(f"{site}: no index.html (build the site first)")
        return 2
    pages = read_site(site)
    problems = broken_links(site, pages)
    offline = not_offline(site, pages)
    tex = raw_tex(site, pages)
    for line in problems + offline + tex:
        print(line)
    links = [link for page in pages.values() for link in page.links]
    external = sum(1 for link in links if urlsplit(link).scheme in ("http", "https"))
    print(f"{len(problems)} broken of {len(links)} links in {len(pages)} pages "
          f"({external} external, checked for form only); {len(offline)} remote resources; "
          f"{len(tex)} pages with raw TeX")
    return 1 if problems or offline or tex else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

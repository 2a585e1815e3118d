"""Check every link of the built HTML site: each local target exists, each anchor is defined.

Sphinx's ``linkcheck`` builder checks local *files* and external URLs, but reports the in-page
anchors (``#equation-f-carlson``, ``#module-riemann_tre.api``) that every cross-reference becomes
as "unchecked"; ``-n`` checks that a cross-reference has a target when it is resolved, not that
the page and the anchor it points to are there in the output. This script reads the HTML that
was written and checks, for every ``href`` and ``src``:

* a relative link (``page.html#anchor``, ``_static/x.css``, ``../_images/fig.png``): the file
  exists in the site and, when there is a fragment, the target page defines that ``id``;
* an external ``http(s)`` URL: it is well-formed (there is no network to fetch it; see
  ``docs/conf.py`` for ``RIEMANN_TRE_LINKCHECK_EXTERNAL``).

Usage (after ``python -m sphinx -b html docs docs/_build/html``)::

    python docs/check_links.py docs/_build/html

Exit status 0 when every link is good, 1 with one line per broken link otherwise.
"""

from __future__ import annotations

import re
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

_HOST = re.compile(r"[A-Za-z0-9-]+(\.[A-Za-z0-9-]+)+")


class _Page(HTMLParser):
    """The ids a page defines and the links it makes."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        for name, value in attrs:
            if value is None:
                continue
            if name == "id" or (name == "name" and tag == "a"):
                self.ids.add(value)
            elif (name == "href" and tag in ("a", "link")) or (name == "src" and tag in (
                    "img", "script", "iframe", "source", "video", "audio")):
                self.links.append(value)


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
    for line in problems:
        print(line)
    links = [link for page in pages.values() for link in page.links]
    external = sum(1 for link in links if urlsplit(link).scheme in ("http", "https"))
    print(f"{len(problems)} broken of {len(links)} links in {len(pages)} pages "
          f"({external} external, checked for form only)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

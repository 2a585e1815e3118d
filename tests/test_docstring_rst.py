"""Every docstring is valid reStructuredText, as the documentation site reads it.

The site (``docs/``, built with ``sphinx -W -n`` in ``.ci/run``) fails on any docutils warning
in a docstring: an undefined substitution (a bare ``|c|`` instead of ``:math:`|c|```), an unknown
target (``r_`` read as a link), a list or a block quote that ends without a blank line, a title
underline that is too short. This test finds those in seconds, object by object, without Sphinx:
each public module's docstring as it is, and each public function's, class's, method's and
property's docstring as numpydoc hands it to Sphinx. Sphinx's own roles and the ``math``
directive's options are registered as stand-ins; cross-references are not resolved here (the
``-n`` build does that).

Skipped when the ``docs`` extra (numpydoc, docutils) is not installed.
"""

from __future__ import annotations

import importlib
import inspect
import io
import pkgutil
import warnings
from collections.abc import Iterator
from types import ModuleType
from typing import Any

import pytest

docutils_core = pytest.importorskip("docutils.core")
docscrape_sphinx = pytest.importorskip("numpydoc.docscrape_sphinx")

from docutils import nodes  # noqa: E402
from docutils.parsers.rst import directives, roles  # noqa: E402
from docutils.parsers.rst.directives.body import MathBlock  # noqa: E402

# The roles the docstrings use: Sphinx's Python domain, math (sphinx.ext.mathjax) and :eq:.
SPHINX_ROLES = ("func", "class", "mod", "data", "meth", "attr", "exc", "obj", "math", "eq",
                "doc", "ref", "term", "any", "py:func", "py:class", "py:mod")


class _SphinxMath(MathBlock):
    """docutils' ``math`` directive with the options Sphinx adds (``:label:``, ``:nowrap:``)."""

    option_spec = {**MathBlock.option_spec, "label": directives.unchanged,
                   "nowrap": directives.flag}


def _register() -> None:
    for name in SPHINX_ROLES:
        roles.register_generic_role(name, nodes.literal)
    directives.register_directive("math", _SphinxMath)


def _modules(package: str) -> Iterator[ModuleType]:
    root = importlib.import_module(package)
    yield root
    for info in pkgutil.walk_packages(root.__path__, package + "."):
        if any(part.startswith("_") for part in info.name.split(".")):
            continue
        yield importlib.import_module(info.name)


def _documented(module: ModuleType) -> Iterator[tuple[str, Any]]:
    """The public functions, classes, methods and properties defined in ``module``."""
    for name, obj in vars(module).items():
        if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
            continue
        if not (inspect.isfunction(obj) or inspect.isclass(obj)):
            continue
        yield f"{module.__name__}.{name}", obj
        if inspect.isclass(obj):
            for mname, member in vars(obj).items():
                if not mname.startswith("_") and (inspect.isfunction(member)
                                                  or isinstance(member, property)):
                    yield f"{module.__name__}.{name}.{mname}", member


def _problems(text: str) -> str:
    stream = io.StringIO()
    docutils_core.publish_doctree(text, settings_overrides={
        "report_level": 2, "halt_level": 5, "warning_stream": stream})
    return stream.getvalue()


def _docstrings(package: str) -> Iterator[tuple[str, str]]:
    for module in _modules(package):
        doc = inspect.getdoc(module)
        if doc:
            yield module.__name__, doc  # numpydoc leaves module docstrings as they are
        for qualname, obj in _documented(module):
            if not inspect.getdoc(obj):
                continue
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # numpydoc's notes on non-standard sections
                yield qualname, str(docscrape_sphinx.get_doc_object(
                    obj, config={"show_class_members": False}))


def test_the_checker_sees_the_errors_the_site_failed_on() -> None:
    """The four kinds of docutils errors the site's build reported once are found here."""
    _register()
    assert "Undefined substitution" in _problems("for :math:`x` with |c| < 1")
    assert "Unknown target name" in _problems("with the radius r_ of the ball")
    assert "Title underline too short" in _problems("Fast path\n--------\ntext")
    assert "without a blank line" in _problems("* item one\n* item two\ncontinued")
    # ... and Sphinx's constructs are not mistaken for errors.
    assert _problems(".. math::\n   :label: eq1\n\n   x\n\n:func:`g` of :math:`|c|`") == ""


@pytest.mark.parametrize("package", ["riemann_tre", "paper_checks"])
def test_every_docstring_is_valid_rst(package: str) -> None:
    _register()
    bad = {name: problems for name, text in _docstrings(package)
           if (problems := _problems(text))}
    assert not bad, "\n".join(f"{name}:\n{problems}" for name, problems in bad.items())

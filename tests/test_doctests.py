"""The examples in the docstrings and the README run and give what they print."""

from __future__ import annotations

import doctest
import importlib
import pkgutil
import sys
from pathlib import Path

import mpmath
import pytest

import riemann_tre

MODULES = sorted(m.name for m in pkgutil.walk_packages(riemann_tre.__path__, "riemann_tre.")
                 if m.name not in ("riemann_tre.__main__",))


@pytest.mark.parametrize("name", MODULES)
def test_module_doctests(name):
    mod = importlib.import_module(name)
    res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    mpmath.mp.dps = 15
    if "matplotlib.pyplot" in sys.modules:  # the examples' figures do not outlive them
        sys.modules["matplotlib.pyplot"].close("all")
    assert res.failed == 0


def test_readme_examples():
    readme = Path(__file__).resolve().parent.parent / "README.md"
    res = doctest.testfile(str(readme), module_relative=False,
                           optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert res.failed == 0

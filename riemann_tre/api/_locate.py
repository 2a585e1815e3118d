"""Find a public function by name in the first of several modules that defines it.

The front door calls public functions whose module may change while the layers are being
reorganised (the figures package is split into ``surface``, ``samplers``, ... ; ``hfunction``
into ``h``, ``bounds``, ``scan``). The public names stay; :func:`locate` looks them up, so the
door works before and after such a split. It is used for those two families only.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from typing import Any


def locate(name: str, modules: Sequence[str]) -> Callable[..., Any]:
    """``modules[i].name`` for the first module that exists and defines ``name``.

    Raises
    ------
    ImportError
        No listed module defines ``name``.

    Examples
    --------
    >>> locate("sqrt", ["riemann_tre.no_such_module", "math"])(4.0)
    2.0
    """
    for module in modules:
        try:
            mod = importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name != module:
                raise
            continue
        if hasattr(mod, name):
            return getattr(mod, name)
    raise ImportError(f"none of {', '.join(modules)} defines {name!r}")

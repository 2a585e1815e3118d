"""The paper: its printed values, one claim function per statement, and its CLI plug-ins.

``REGISTRY`` holds every claim of "Geometric Origin of the Tennis Racket Effect" that the
toolkit checks; ``riemann-tre check`` runs it. The claim modules of :data:`PAPER_ORDER` are
imported, in the order of the paper, the first time ``REGISTRY`` is used: importing the package
itself stays cheap, so that the entry points of :mod:`paper_checks.cli` (``check``,
``figures``, the bodies of Table 1, the printed bounds of ``twist``) cost nothing to the other
commands of ``riemann-tre``.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from riemann_tre.claims import Registry

    REGISTRY: Registry

#: Claim modules in the order of the paper (the registry keeps registration order).
PAPER_ORDER = ("claims_model", "claims_surface", "claims_tre", "claims_hbounds", "claims_flip",
               "claims_monster", "claims_certified", "claims_certified_flip",
               "claims_thresholds", "claims_realbodies")


def __getattr__(name: str) -> Any:
    if name == "REGISTRY":
        from riemann_tre.claims import Registry

        registry = Registry()
        globals()["REGISTRY"] = registry  # the claim modules register into it on import
        try:
            for mod in PAPER_ORDER:
                importlib.import_module(f"{__name__}.{mod}")
        except BaseException:
            del globals()["REGISTRY"]
            raise
        return registry
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = ["REGISTRY", "PAPER_ORDER"]

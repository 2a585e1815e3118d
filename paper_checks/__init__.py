"""The paper: its printed values and one claim function per statement.

``REGISTRY`` holds every claim of "Geometric Origin of the Tennis Racket Effect" that the
toolkit checks; ``riemann-tre check`` runs it. Importing this package registers the claims of
each module of :data:`PAPER_ORDER`, in the order of the paper.
"""

from __future__ import annotations

import importlib

from riemann_tre.claims import Registry

REGISTRY = Registry()

#: Claim modules in the order of the paper (the registry keeps registration order).
PAPER_ORDER = ("claims_model", "claims_surface", "claims_tre", "claims_hbounds", "claims_flip",
               "claims_monster", "claims_certified")
for _name in PAPER_ORDER:
    importlib.import_module(f"{__name__}.{_name}")

__all__ = ["REGISTRY", "PAPER_ORDER"]

"""The paper: its printed values and one claim function per statement.

``REGISTRY`` holds every claim of "Geometric Origin of the Tennis Racket Effect" that the
toolkit checks; ``riemann-tre check`` runs it. Importing this package registers the claims of
each module below, in the order of the paper.
"""

from __future__ import annotations

from riemann_tre.claims import Registry

REGISTRY = Registry()

from . import (  # noqa: E402,F401  (registration order = order of the paper)
    claims_flip,
    claims_hbounds,
    claims_model,
    claims_monster,
    claims_surface,
    claims_tre,
)

__all__ = ["REGISTRY"]

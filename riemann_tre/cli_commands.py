"""Sub-commands of ``riemann-tre`` beyond F and dphi (registered on import by :mod:`.cli`)."""

from __future__ import annotations

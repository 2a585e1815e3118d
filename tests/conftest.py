"""Test configuration: every test starts and ends at mpmath's and flint's default precision."""

from __future__ import annotations

import flint
import mpmath
import pytest


@pytest.fixture(autouse=True)
def _reset_precision():
    mpmath.mp.dps = 15
    flint.ctx.prec = 53
    yield
    assert mpmath.mp.prec == 53, "a test or the library leaked an mpmath precision change"
    assert flint.ctx.prec == 53, "a test or the library leaked a flint precision change"
    mpmath.mp.dps = 15
    flint.ctx.prec = 53

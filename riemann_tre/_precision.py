"""Working precision: the only module that touches ``mpmath.mp`` and ``flint.ctx``.

Every public numerical function takes ``dps`` (decimal digits wanted in the answer) and runs
its arithmetic inside :func:`working_dps`, which adds guard digits and restores the previous
precision of both mpmath and python-flint on exit, so that nothing leaks between calls.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager

import flint
import mpmath

from .errors import ParameterError

#: Digits returned when a caller does not ask for a precision.
DEFAULT_DPS = 30
#: Guard digits added to every working precision (rounding in Carlson's duplication, the
#: cancellation in ``1 - x`` and ``x - beta`` near the branch points).
GUARD_DIGITS = 10
#: The smallest precision a user may ask for.
MIN_DPS = 5


def resolve_dps(dps: int | None) -> int:
    """Return the requested number of digits, validated; ``None`` means :data:`DEFAULT_DPS`."""
    if dps is None:
        return DEFAULT_DPS
    if isinstance(dps, bool) or not isinstance(dps, int):
        raise ParameterError(f"dps must be an integer >= {MIN_DPS}, got {dps!r}")
    if dps < MIN_DPS:
        raise ParameterError(f"dps must be an integer >= {MIN_DPS}, got {dps}")
    return dps


@contextmanager
def working_dps(dps: int | None, guard: int = GUARD_DIGITS) -> Iterator[int]:
    """Run the block at ``dps + guard`` digits in mpmath and python-flint.

    Yields the working precision in digits. Both libraries' previous precisions are restored
    on exit, even when the block raises.
    """
    work = resolve_dps(dps) + guard
    old_flint = flint.ctx.prec
    with mpmath.workdps(work):
        flint.ctx.prec = mpmath.mp.prec
        try:
            yield work
        finally:
            flint.ctx.prec = old_flint


def digits_from_error(value: object, error: object) -> int:
    """Number of correct significant decimal digits implied by an absolute ``error`` bound."""
    mag = abs(mpmath.mpmathify(value))
    err = abs(mpmath.mpmathify(error))
    if err == 0:
        return mpmath.mp.dps
    if mag == 0:
        return 0
    return max(0, int(math.floor(float(mpmath.log10(mag / err)))))


def decimal_string(x: object, dps: int) -> str:
    """``x`` as a decimal string with ``dps`` significant digits (mpmath's shortest form)."""
    return mpmath.nstr(mpmath.mpmathify(x), dps, strip_zeros=False, min_fixed=-4, max_fixed=6)

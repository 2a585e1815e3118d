"""Working precision: the only module that touches ``mpmath.mp`` and ``flint.ctx``.

Every public numerical function takes ``dps`` (decimal digits wanted in the answer) and runs
its arithmetic inside :func:`working_dps`, which adds guard digits and restores the previous
precision of both mpmath and python-flint on exit, so that nothing leaks between calls.
"""

from __future__ import annotations

import math

import flint
import mpmath

from riemann_tre.core.errors import ParameterError
from riemann_tre.lock import PRECISION_LOCK

_acquire, _release = PRECISION_LOCK.acquire, PRECISION_LOCK.release

#: Digits returned when a caller does not ask for a precision.
DEFAULT_DPS = 30
#: Guard digits added to every working precision (rounding in Carlson's duplication, the
#: cancellation in ``1 - x`` and ``x - beta`` near the branch points).
GUARD_DIGITS = 10
#: The smallest precision a user may ask for.
MIN_DPS = 5
#: Digits at which exact inputs are validated and compared (domain and regime decisions:
#: ``c < 0``, ``-b < c < a``, ``max(0, beta) <= u <= 1``), whatever precision the caller asked.
VALIDATION_DPS = 60


def resolve_dps(dps: int | None) -> int:
    """Return the requested number of digits, validated; ``None`` means :data:`DEFAULT_DPS`."""
    if dps is None:
        return DEFAULT_DPS
    if isinstance(dps, bool) or not isinstance(dps, int):
        raise ParameterError(f"dps must be an integer >= {MIN_DPS}, got {dps!r}")
    if dps < MIN_DPS:
        raise ParameterError(f"dps must be an integer >= {MIN_DPS}, got {dps}")
    return dps


class _Precision:
    """What :class:`working_dps` and :class:`working_prec` share: take the process-wide
    precision lock (:data:`riemann_tre.lock.PRECISION_LOCK`, re-entrant: a nested block in the
    same thread does not wait, another thread waits for the outermost block to end), set
    mpmath's and flint's precision on entry, restore both and release the lock on exit (even
    when the block raises). Numerical calls are therefore safe from several threads; they run
    one at a time (processes run in parallel)."""

    __slots__ = ("_old_mp", "_old_flint")

    def _set(self, bits: int, dps: int) -> None:
        _acquire()
        try:
            ctx = mpmath.mp
            self._old_mp = _save(ctx)
            self._old_flint = flint.ctx.prec
            _set_bits(ctx, bits, dps)
            flint.ctx.prec = bits
        except BaseException:
            _release()
            raise

    def __exit__(self, *exc: object) -> None:
        try:
            _restore(mpmath.mp, self._old_mp)
            flint.ctx.prec = self._old_flint
        finally:
            _release()


class working_dps(_Precision):  # noqa: N801 -- used like a function: ``with working_dps(dps) as work:``
    """Run the block at ``dps + guard`` digits in mpmath and python-flint.

    Yields the working precision in digits. Both libraries' previous precisions are restored
    on exit, even when the block raises.

    A small class rather than a generator-based context manager: it is entered several times
    per numerical call, and this form costs about a microsecond (``mpmath.workdps`` plus
    ``contextlib.contextmanager`` cost four).
    """

    __slots__ = ("work",)

    def __init__(self, dps: int | None, guard: int = GUARD_DIGITS) -> None:
        self.work = resolve_dps(dps) + guard

    def __enter__(self) -> int:
        self._set(_bits_of_dps(self.work), self.work)
        return self.work


# mpmath's ``prec``/``dps`` setters recompute the other one with float arithmetic (a
# microsecond each); these helpers set and restore the context's exact state instead
# (``prec``, ``dps`` and the rounding pair), with the public setters as the fallback.
_FAST_CTX = all(hasattr(mpmath.mp, n) for n in ("_prec", "_dps", "_prec_rounding"))
_BITS: dict[int, int] = {}


def _bits_of_dps(dps: int) -> int:
    got = _BITS.get(dps)
    if got is None:
        got = _BITS[dps] = int(mpmath.libmp.dps_to_prec(dps))
    return got


def _save(ctx: object) -> tuple[int, int]:
    if _FAST_CTX:
        return ctx._prec, ctx._dps  # type: ignore[attr-defined]
    return ctx.prec, ctx.dps  # type: ignore[attr-defined]


def _set_bits(ctx: object, bits: int, dps: int) -> None:
    """Set ``prec = bits`` and ``dps = dps`` (exactly what ``ctx.dps = dps`` does when ``bits``
    is ``dps_to_prec(dps)``)."""
    if _FAST_CTX:
        ctx._prec = ctx._prec_rounding[0] = bits  # type: ignore[attr-defined]
        ctx._dps = dps  # type: ignore[attr-defined]
    else:
        ctx.prec = bits  # type: ignore[attr-defined]
        if bits == _bits_of_dps(dps):
            ctx.dps = dps  # type: ignore[attr-defined]


def _restore(ctx: object, state: tuple[int, int]) -> None:
    if _FAST_CTX:
        ctx._prec = ctx._prec_rounding[0] = state[0]  # type: ignore[attr-defined]
        ctx._dps = state[1]  # type: ignore[attr-defined]
    else:
        ctx.prec = state[0]  # type: ignore[attr-defined]


class working_prec(_Precision):  # noqa: N801 -- used like a function, as working_dps
    """Run the block at exactly ``bits`` bits in mpmath and python-flint (no guard added).

    For the precision ladders of the root finders (:mod:`riemann_tre.integrals.roots`), whose
    stages are
    counted in bits; restores both previous precisions on exit.
    """

    __slots__ = ("bits",)

    def __init__(self, bits: int) -> None:
        self.bits = max(int(bits), 2)

    def __enter__(self) -> int:
        self._set(self.bits, int(mpmath.libmp.prec_to_dps(self.bits)))
        return self.bits


# ----------------------------------------------------------------------------------------
# Named closeness tolerances (at the precision in force), one per purpose
# ----------------------------------------------------------------------------------------
def same_point_tolerance() -> mpmath.mpf:
    r"""Two points (of a path, a chain) are the same point: closer than
    :math:`10^{-(\mathrm{dps} - G)}` at the current working precision, i.e. to the digits the
    caller asked for (``G`` = :data:`GUARD_DIGITS`)."""
    return mpmath.mpf(10) ** (-(mpmath.mp.dps - GUARD_DIGITS))


def branch_clearance() -> mpmath.mpf:
    r"""How close a path may come to a branch point: :math:`10^{-\lfloor\mathrm{dps}/3\rfloor}`
    at the current precision. Closer, tanh-sinh cannot resolve the :math:`1/\sqrt{x}`
    singularity at the working precision, so the path is refused rather than integrated to
    wrong digits."""
    return mpmath.mpf(10) ** (-(mpmath.mp.dps // 3))


def loop_clearance(dps: int) -> mpmath.mpf:
    r"""How close a loop :math:`|u| = r` may pass to a branch point when it is continued at
    ``dps`` digits: :math:`10^{\lfloor -\mathrm{dps}/2\rfloor}` (half the digits: the
    continuation near a branch point loses about half of them)."""
    return mpmath.mpf(10) ** (-dps // 2)


def dps_to_bits(dps: int) -> int:
    """The binary precision mpmath uses for ``dps`` decimal digits."""
    return _bits_of_dps(dps)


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

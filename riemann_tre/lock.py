"""The process-wide lock over the global precision of mpmath and python-flint.

Both libraries keep their working precision in process-global state (``mpmath.mp``,
``flint.ctx.prec``), so two threads that compute at once would interleave their precisions
(issue 20: a threaded Dask worker stored wrong values with confident errors). Every block that
sets a precision holds :data:`PRECISION_LOCK` for its whole duration: the outermost
``riemann_tre.core.precision.working_dps`` / ``working_prec`` block, and the independent
checker's :func:`riemann_tre.judge.verify.precision`. The lock is re-entrant, so nested
blocks in one thread do not wait; other threads wait until the outermost block ends, which
makes numerical calls from several threads correct (they run one at a time; processes run in
parallel). It imports the standard library only, so that the checker may share it.
"""

from __future__ import annotations

import threading

#: Held while a thread computes at a precision it set (re-entrant).
PRECISION_LOCK = threading.RLock()

__all__ = ["PRECISION_LOCK"]

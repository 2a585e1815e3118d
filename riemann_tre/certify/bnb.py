r"""Branch and bound over boxes.

:func:`prove` decides :math:`q < 0` on every chart of an :class:`~.inequalities.Inequality`:
a box is a **proved leaf** when the certified upper bound of :math:`q` on it is negative; at
every undecided box the exact midpoint is evaluated, and a midpoint where :math:`q > 0` for
certain is a **certified counterexample** (the search stops: the statement is false);
otherwise the box is bisected at the exact rational midpoint of one coordinate: the one
whose two halves have the smaller worse bound (tried for every coordinate). The search is
breadth first, so the leaves of a finished proof tile every chart.

A :class:`Proof` becomes a :class:`~.certificate.Certificate` (the format sits below the
prover: it imports nothing of it).
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import flint

from riemann_tre.certify.certificate import Certificate
from riemann_tre.certify.inequalities import BoxT, Inequality, Interval
from riemann_tre.core.precision import working_dps

arb = flint.arb

__all__ = ["Leaf", "Proof", "prove"]


@dataclass
class Leaf:
    """A decided (or, when the search stops early, undecided) box of one chart.

    ``status`` is ``"proved"`` (``bound`` = certified upper bound of q, < 0),
    ``"counterexample"`` (``box`` is a point, ``bound`` = the ball of q there, > 0) or
    ``"undecided"``."""

    chart: str
    box: dict[str, Interval]
    bound: flint.arb
    status: str


@dataclass
class Proof:
    """The outcome of :func:`prove`: ``status`` is ``"proved"``, ``"fails"`` or ``"undecided"``."""

    inequality: Inequality
    status: str
    leaves: list[Leaf]
    counterexample: Leaf | None
    seconds: float
    evaluations: int
    max_leaves: int
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def n_leaves(self) -> int:
        return sum(1 for lf in self.leaves if lf.status == "proved")

    def certificate(self) -> Certificate:
        """The :class:`~.certificate.Certificate` of this proof."""
        return Certificate.from_proof(self)


def midpoint(box: BoxT) -> dict[str, Interval]:
    return {k: ((lo + hi) / 2,) * 2 for k, (lo, hi) in box.items()}


def _halves(box: BoxT, k: str) -> tuple[dict[str, Interval], dict[str, Interval]]:
    lo, hi = box[k]
    mid = (lo + hi) / 2
    left, right = dict(box), dict(box)
    left[k], right[k] = (lo, mid), (mid, hi)
    return left, right


def split_box(ineq: Inequality, name: str, box: BoxT, domain: BoxT
           ) -> tuple[dict[str, Interval], dict[str, Interval]]:
    """Bisect ``box``. With one splittable coordinate, at its midpoint; with several, along
    the coordinate whose halves have the smallest worse upper bound of q (ties: the widest
    relative to the domain) -- two trial evaluations per coordinate, which pays for itself
    when the coordinates matter unequally (e.g. a wide interval of ``a``)."""
    cand = [k for k, (lo, hi) in box.items() if hi > lo]
    if not cand:
        raise ValueError("cannot split a point")
    if len(cand) == 1:
        return _halves(box, cand[0])
    best, key_best = None, None
    for k in cand:
        halves = _halves(box, k)
        ub = [ineq.upper(name, h) for h in halves]
        worst = max(float(u.upper()) if u.is_finite() else float("inf") for u in ub)
        lo, hi = box[k]
        dlo, dhi = domain[k]
        key = (worst, -float((hi - lo) / (dhi - dlo)))
        if key_best is None or key < key_best:
            best, key_best = halves, key
    assert best is not None
    return best


def prove(ineq: Inequality, *, max_leaves: int = 20000,
          progress: Callable[[int, int], None] | None = None) -> Proof:
    r"""Branch and bound until every box of every chart of ``ineq`` is decided.

    Parameters
    ----------
    ineq : Inequality
        From :func:`~.registry.build`.
    max_leaves : int
        Stop (verdict ``"undecided"``) when proved plus pending boxes exceed this.
    progress : callable, optional
        ``progress(done, pending)`` after every box (the CLI passes a tqdm updater).

    Returns
    -------
    Proof
        ``"proved"`` with leaves tiling every chart, ``"fails"`` with a certified
        counterexample, or ``"undecided"`` with the pending boxes as undecided leaves.

    Examples
    --------
    >>> from riemann_tre.certify.registry import build
    >>> p = prove(build("h_bound"))
    >>> p.status, p.n_leaves > 0
    ('proved', True)
    >>> prove(build("thm1_upper")).status
    'fails'
    """
    t0 = time.perf_counter()
    leaves: list[Leaf] = []
    queue: deque[tuple[str, dict[str, Interval]]] = deque(
        (c.name, dict(c.domain)) for c in ineq.charts)
    n_eval = 0
    status, cex = "proved", None
    with working_dps(ineq.dps):
        while queue:
            name, box = queue.popleft()
            ub = ineq.upper(name, box)
            n_eval += 1
            if ub < 0:
                leaves.append(Leaf(name, box, ub, "proved"))
            else:
                pt = midpoint(box)
                val = ineq.at_point(name, pt)
                n_eval += 1
                if val > 0:
                    cex = Leaf(name, pt, val, "counterexample")
                    status = "fails"
                    break
                if len(leaves) + len(queue) + 2 > max_leaves or all(
                        lo == hi for lo, hi in box.values()):
                    leaves.append(Leaf(name, box, ub, "undecided"))
                    status = "undecided"
                    break
                n_split = sum(1 for lo, hi in box.values() if hi > lo)
                n_eval += 2 * n_split if n_split > 1 else 0
                queue.extend((name, b) for b in split_box(ineq, name, box,
                                                           ineq.chart(name).domain))
            if progress is not None:
                progress(len(leaves), len(queue))
        if status == "undecided":
            leaves.extend(Leaf(n, b, arb(0, "inf"), "undecided") for n, b in queue)
    return Proof(ineq, status, leaves, cex, time.perf_counter() - t0, n_eval, max_leaves)

r"""Branch and bound over boxes, and interval Newton for :math:`u_S`.

:func:`prove` decides :math:`q < 0` on every chart of an :class:`~.inequalities.Inequality`:
a box is a **proved leaf** when the certified upper bound of :math:`q` on it is negative; at
every undecided box the exact midpoint is evaluated, and a midpoint where :math:`q > 0` for
certain is a **certified counterexample** (the search stops: the statement is false);
otherwise the box is bisected at the exact rational midpoint of one coordinate: the one
whose two halves have the smaller worse bound (tried for every coordinate). The search is
breadth first, so the leaves of a finished proof tile every chart.

:func:`newton_u_s` encloses the solution :math:`u_S` of :math:`F(u) = 2\pi` (Proposition 1)
by the interval Newton operator :math:`N(U) = m - \Phi(m)/\Phi'(U)`: :math:`N(U) \subset
\mathrm{int}\,U` proves that :math:`U` holds exactly one root; since :math:`F` is strictly
decreasing on its whole domain (:math:`F' < 0`, Eq. 3), that root is the only one.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.certify.inequalities import BoxT, Inequality, Interval
from riemann_tre.core.errors import PrecisionError
from riemann_tre.core.precision import working_dps

arb = flint.arb

__all__ = ["Leaf", "Proof", "UsEnclosure", "newton_u_s", "prove"]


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

    def certificate(self) -> Any:
        """The :class:`~.certificate.Certificate` of this proof."""
        from riemann_tre.certify.certificate import Certificate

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
        From :func:`~.inequalities.build`.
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
    >>> from riemann_tre.certify.inequalities import build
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


# ----------------------------------------------------------------------------------------
# Interval Newton for u_S
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class UsEnclosure:
    r"""A certified enclosure of :math:`u_S`: ``lo < u_S < hi``, unique in the whole domain."""

    lo: Fraction
    hi: Fraction
    ball: flint.arb
    iterations: int


def newton_u_s(a: Any, b: Any, c: Any, *, dps: int = 20, rel: str = "1e-6") -> UsEnclosure:
    r"""Existence and uniqueness of :math:`u_S` (:math:`F_{a,b,c}(u_S) = 2\pi`) by interval Newton.

    A floating fixed-point iteration :math:`t \leftarrow -2\pi\sqrt{ab} + h(e^t)` (the map
    :math:`f` of Proposition 1 in :math:`t = \ln u`) gives an approximation :math:`\tilde u`;
    on :math:`U = \tilde u\,[1 - \delta, 1 + \delta]` the operator
    :math:`N(U) = \tilde u - (F(\tilde u) - 2\pi)/F'(U)` with
    :math:`F'(U) \ni -(1-bu)/(b\sqrt{u(u-\beta)(1-u)(u-\alpha)})` is evaluated in Arb;
    :math:`N(U) \subset \mathrm{int}\,U` proves a root in :math:`U`, unique in :math:`U`, and
    unique on the whole domain since :math:`F` is strictly decreasing.

    Parameters
    ----------
    a, b, c : exact rationals (int, Fraction or decimal string)
    dps : int
    rel : str
        The relative half-width :math:`\delta` of :math:`U`.

    Raises
    ------
    PrecisionError
        When the inclusion :math:`N(U) \subset \mathrm{int}\,U` cannot be shown.

    Examples
    --------
    >>> e = newton_u_s("12.54", "0.06", "-1e-6")
    >>> print(e.ball.str(12, radius=False), e.lo < e.hi)
    0.0150789652083 True
    """
    A, B, C = (bx.exact(bx.frac(v)) for v in (a, b, c))
    with working_dps(dps):
        beta = -C / B
        alpha = -A / B
        sab = (A * B).sqrt()
        two_pi = 2 * arb.pi()
        lo_dom = max(0.0, float(beta.mid()))
        t = float((-two_pi * sab).mid())
        import math

        for _ in range(60):
            u = max(math.exp(t), lo_dom * (1 + 1e-12) + 1e-300)
            hv = bx.h(A, B, C, arb(u))
            t_new = float((-two_pi * sab + hv).mid())
            if abs(t_new - t) < 1e-13:
                t = t_new
                break
            t = t_new
        ut = bx.exact(Fraction(math.exp(t)))
        d = bx.exact(bx.frac(rel))
        U = (ut * (1 - d)).union(ut * (1 + d))
        if not (U - beta > 0):
            raise PrecisionError("u_S: the Newton box reaches the branch point beta")
        for it in range(1, 8):
            P = U * (U - beta) * (1 - U) * (U - alpha)
            dF = -(1 - B * U) / (B * P.sqrt())
            m = arb(U.mid())
            N = m - (bx.F(A, B, C, m) - two_pi) / dF
            if N.lower() > U.lower() and N.upper() < U.upper():
                return UsEnclosure(bx.to_fraction(N.lower()), bx.to_fraction(N.upper()), N, it)
            U = U.intersection(N) if U.overlaps(N) else N
        raise PrecisionError("u_S: interval Newton did not contract; widen rel or raise dps")

r"""Enclosures in the coordinate :math:`\eta = b/a`: the tail :math:`ab \to \infty` as one box.

The integrand factor of Sup. Sec. III,

.. math::

    g(x) = \frac{1 - bx}{\sqrt{(1-x)(1 + \eta x)}}, \qquad \eta = \frac{b}{a},

depends on :math:`a` only through :math:`\eta`, and so do :math:`h_2` and, once the
prefactor :math:`\sqrt{ab}` is taken inside the Carlson form, :math:`h = \sqrt{ab}\,F + \ln u`
(Eq. 5): with :math:`\alpha = -a/b = -1/\eta`,

.. math::

    \sqrt{ab}\,C = b\sqrt{\frac{1-u}{(1-\beta)(1+\eta)}}, \qquad
    q_\alpha = \frac{u-\alpha}{1-\alpha} = \frac{1 + \eta u}{1 + \eta},

both finite at :math:`\eta = 0` (:math:`a = \infty`). For a fixed :math:`b`, the box
:math:`\eta \in [0, b^2/T]` is the whole tail :math:`ab \ge T` **including its limit**; on it
Theorem 1's hypothesis :math:`|c| \le b\,e^{-2\pi\sqrt{ab} - M(u_0)}` gives
:math:`|\beta| \le e^{-2\pi\sqrt T - M(u_0)}`, so the box
:math:`\beta \in [-B, B]` with a rational :math:`B \ge e^{-2\pi\sqrt T - M(u_0)}` contains the
tail's whole :math:`c` range (a superset: a proof on it covers the tail). Every function here
is the :mod:`.boxes` function of the same name with :math:`b/a` replaced by :math:`\eta`
(and :math:`\beta` given instead of :math:`c`); the enclosure arguments are those of
:mod:`.boxes` (monotone :math:`R_F`, :math:`R_J`; the corner decomposition of
:func:`.boxes.h_corner`).

>>> from fractions import Fraction as Q
>>> from riemann_tre.certify.boxes import ball, exact, h
>>> with working_dps(15):
...     a, b, u = exact(Q(1000)), exact(Q(1, 2)), exact(Q(1, 4))
...     direct = h(a, b, arb(0), u)
...     via_eta = h_eta(b, b / a, arb(0), u)
>>> bool(direct.overlaps(via_eta)), bool(abs(direct - via_eta) < 1e-12)
(True, True)
"""

from __future__ import annotations

from fractions import Fraction

import flint

from riemann_tre.certify.boxes import corner_sum, dyadic_tail, exact, rf_enclosure, rj_enclosure
from riemann_tre.core.precision import working_dps

arb = flint.arb

__all__ = ["Q_eta", "beta_cap", "h2_eta", "h_corner_eta", "h_eta", "tail_bound_eta",
           "working_dps"]


def Q_eta(x: flint.arb, b: flint.arb, eta: flint.arb) -> flint.arb:
    r""":math:`(g(x) - 1)/x = \frac{(1 - 2b - \eta) + x(b^2 + \eta)}{D(N + D)}`,
    :math:`N = 1 - bx`, :math:`D = \sqrt{(1-x)(1+\eta x)}` (:func:`.boxes.g_minus_1_over_x`
    with :math:`b/a = \eta`; valid at :math:`x = 0` and at :math:`\eta = 0`)."""
    N = 1 - b * x
    D = ((1 - x) * (1 + eta * x)).sqrt()
    return ((1 - 2 * b - eta) + x * (b * b + eta)) / (D * (N + D))


def h_eta(b: flint.arb, eta: flint.arb, beta: flint.arb, u: flint.arb, *,
          u_minus_beta: flint.arb | None = None) -> flint.arb:
    r"""An enclosure of :math:`h = \sqrt{ab}\,F(u) + \ln u` over the balls, in the
    coordinates :math:`(b, \eta, \beta, u)` (module docstring; :math:`\eta = 0` allowed).
    Not finite when a ball reaches a branch point."""
    umb = u - beta if u_minus_beta is None else u_minus_beta.nonnegative_part()
    q0, qb, qa = u, umb / (1 - beta), (1 + eta * u) / (1 + eta)
    if not (q0 >= 0 and qb >= 0 and qa > 0) or (q0.lower() == 0 and qb.lower() == 0):
        return arb(0, "inf")
    # sqrt(ab) C [2(1-b)/b R_F + 2/3 (1-u) R_J] with sqrt(ab) C = b sqrt(...): b taken inside
    pre = ((1 - u).nonnegative_part() / ((1 - beta) * (1 + eta))).sqrt()  # u <= 1 (domain)
    return pre * (2 * (1 - b) * rf_enclosure(q0, qb, qa)
                  + 2 * b * (1 - u) / 3 * rj_enclosure(q0, qb, qa, arb(1))) + u.log()


def h2_eta(b: flint.arb, eta: flint.arb, lo: Fraction, hi: Fraction) -> flint.arb:
    r""":math:`h_2(u)` for :math:`u \in [lo, hi]` (:func:`.boxes.h2_enclosure` in
    :math:`\eta`): the mean-value form :math:`h_2(hi) + [0, hi - lo]\cdot Q([lo, hi])`, for
    :math:`lo > 0` intersected with :math:`h_{b,\eta,\beta=0}` over the ball."""
    zero = arb(0)
    L, H = exact(lo), exact(hi)
    mvf = h_eta(b, eta, zero, H) + zero.union(H - L) * Q_eta(L.union(H), b, eta)
    return mvf if lo == 0 else mvf.intersection(h_eta(b, eta, zero, L.union(H)))


def tail_bound_eta(b: flint.arb, eta: flint.arb, X: flint.arb) -> flint.arb:
    r"""An upper bound on :math:`\int_X^1 |g - 1|\,x^{-2}dx`, :math:`0 < X \le 1/2`
    (:func:`.boxes.tail_bound` in :math:`\eta`; the bound on :math:`[1/2, 1]` uses
    :math:`0 \le 1 - bx \le 1 \le 1 + \eta x`)."""
    return dyadic_tail(X, lambda piece: Q_eta(piece, b, eta))


def h_corner_eta(b: flint.arb, eta: flint.arb, beta: flint.arb, rho: flint.arb, X: flint.arb,
                 *, part: str = "h") -> flint.arb:
    r"""An enclosure of :math:`h(u)` (or of :math:`h_1` with ``part="h1"``) for every point
    with :math:`b, \eta, \beta, \rho = |\beta|/u` in the balls and :math:`|\beta| < u \le X`:
    the decomposition and the remainder of :func:`.boxes.h_corner`, with :math:`\eta` for
    :math:`b/a`. Infinite when :math:`0 < b < 1`, :math:`\eta \ge 0`, :math:`|\beta| < X` are
    not certain."""
    if not (b > 0 and b < 1 and eta >= 0 and X > 0):
        return arb(0, "inf")
    bmax = arb(abs(beta).upper())
    if not (bmax < X):
        return arb(0, "inf")
    zero = arb(0)
    Q = Q_eta(zero.union(X), b, eta)
    return corner_sum(beta, rho, X, Q, h_eta(b, eta, zero, X), tail_bound_eta(b, eta, X), part)


def beta_cap(T: Fraction, u0: Fraction, K: Fraction | None = None) -> Fraction:
    r"""A rational :math:`B = 10^{-k} \ge e^{-2\pi\sqrt T - M(u_0)}` (the largest such power
    of ten): :math:`|\beta| \le B` for every :math:`ab \ge T` in Theorem 1's range (with
    ``K``: :math:`e^{-2\pi\sqrt T - K}` instead).

    >>> beta_cap(Fraction(1000), Fraction(1, 2)) == Fraction(1, 10**87)  # bound 1.06e-88
    True
    """
    from riemann_tre.certify.boxes import M

    with working_dps(30):
        m = exact(K) if K is not None else M(exact(u0))
        e = (-2 * arb.pi() * exact(T).sqrt() - m).exp()
        k = int(-float((e.upper().log() / arb(10).log()).upper()))
        while not (exact(Fraction(1, 10**k)) >= e):
            k -= 1
    return Fraction(1, 10**k)

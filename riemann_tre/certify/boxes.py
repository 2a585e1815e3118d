r"""Exact rational boxes and Arb enclosures valid over a whole box (Sup. Sec. III).

A box is a mapping ``name -> (lo, hi)`` with ``fractions.Fraction`` end points; it is
turned into Arb balls by :func:`ball` (the union of the two exact end points, so the ball
contains the whole closed interval). Every function below takes Arb balls and returns a ball
that contains the value of the function **at every point of the input balls**: python-flint's
``acb.elliptic_rf`` / ``acb.elliptic_rj`` (Carlson's :math:`R_F`, :math:`R_J`), ``sqrt`` and
``log`` all propagate input radii rigorously. Wide boxes give wide (but valid) enclosures; the
branch and bound of :mod:`riemann_tre.certify.bnb` subdivides until they are narrow enough.

Formulas (main text Eq. (3), (5); Sup. Sec. III)
--------------------------------------------------
With :math:`\alpha = -a/b`, :math:`\beta = -c/b`,

.. math::

    F(u) = C\Big[\tfrac{2(1-b)}{b}R_F(q_0,q_\beta,q_\alpha)
           + \tfrac23(1-u)R_J(q_0,q_\beta,q_\alpha,1)\Big],\quad
    q_r = \frac{u-r}{1-r},\quad C = \sqrt{\frac{1-u}{(1-\beta)(1-\alpha)}}

(the Carlson form of :mod:`riemann_tre.integrals.carlson`, here with ball arguments),
:math:`h = \sqrt{ab}\,F + \ln u` (Eq. 5), :math:`g(x) = (1-bx)/\sqrt{(1-x)(1+bx/a)}`,
:math:`h'(u) = \frac1u\big(1 - g(u)/\sqrt{1-\beta/u}\big)` (Sup. Sec. III),
:math:`M(u_0) = 2\ln(1+\sqrt2)/\sqrt{1-u_0} + 2\ln 2` and the Theorem 1 / Proposition 1 scale
:math:`c_T = b\,e^{-2\pi\sqrt{ab}-M(u_0)}`.

Normalised coordinates
----------------------
* :math:`s = c/c_T \in [-1, 1]` (:func:`c_of_s`): the hypothesis of Theorem 1 is a fixed box.
* :math:`\tau \in [0,1]` with :math:`u = |\beta|^{1-\tau}u_0^{\tau}` (:func:`u_of_tau`): a log
  scale between :math:`|\beta|` and :math:`u_0`, exact in :math:`\ln u`; :math:`u - \beta` is
  formed as :math:`|\beta|(\rho^{-1} \mp 1)` so that its sign is never lost to the width of a
  ball.
* :math:`\rho = |\beta|/u \in [0, 1]` (:func:`h_corner`): the blow-up of the corner
  :math:`c \to 0`, :math:`u \to 0`, where :math:`h` depends on the direction of approach.

>>> from fractions import Fraction as Q
>>> with working_dps(15):
...     e = h(*map(ball, [(Q(1254, 100),) * 2, (Q(6, 100),) * 2, (Q(0),) * 2,
...                       (Q(1, 4), Q(1, 2))]))
>>> bool(e > 0 and e < 2)
True
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.core.precision import working_dps

arb = flint.arb
acb = flint.acb

__all__ = [
    "Box",
    "F",
    "M",
    "RACKET",
    "ball",
    "c_T",
    "corner_sum",
    "c_of_s",
    "dyadic_tail",
    "dzh_h",
    "exact",
    "frac",
    "g",
    "g_minus_1_over_x",
    "h",
    "h2_at_zero",
    "h2_enclosure",
    "h_corner",
    "h_corner_mono",
    "h_prime",
    "rf_enclosure",
    "rj_enclosure",
    "tail_bound",
    "to_fraction",
    "u_of_tau",
    "working_dps",
]

Box = Mapping[str, tuple[Fraction, Fraction]]

#: The tennis racket of the paper (Sup. Sec. I): a = 12.54, b = 0.06, exactly.
RACKET = (Fraction("12.54"), Fraction("0.06"))


def frac(x: Any) -> Fraction:
    """An exact rational from an int, a Fraction, a decimal string or a ``"p/q"`` string."""
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int) and not isinstance(x, bool):
        return Fraction(x)
    if isinstance(x, str):
        return Fraction(x.strip())
    raise TypeError(f"exact rational expected (int, Fraction or string), got {x!r}")


def exact(q: Fraction) -> flint.arb:
    """The Arb ball of the rational ``q`` (exact when ``q`` is dyadic, else one ulp wide)."""
    return arb(q.numerator) / q.denominator


def to_fraction(x: flint.arb) -> Fraction:
    """The exact value of an exact ball (radius 0), e.g. ``x.upper()``, as a Fraction."""
    if not x.is_exact():
        raise ValueError(f"not an exact ball: {x}")
    fm, fe = x.man_exp()
    m, e = int(fm), int(fe)
    return Fraction(m) * 2**e if e >= 0 else Fraction(m, 2**-e)


def ball(iv: tuple[Fraction, Fraction]) -> flint.arb:
    """A ball containing the closed interval ``[lo, hi]`` of exact rationals."""
    lo, hi = iv
    if lo > hi:
        raise ValueError(f"empty interval [{lo}, {hi}]")
    return exact(lo) if lo == hi else exact(lo).union(exact(hi))


def M(u0: flint.arb) -> flint.arb:
    r""":math:`M(u_0) = \frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}} + 2\ln 2` (Sup. Sec. III).

    >>> with working_dps(15):
    ...     print(M(exact(Fraction(1, 2))).str(10, radius=False))
    3.879195322
    """
    two = arb(2)
    return 2 * (1 + two.sqrt()).log() / (1 - u0).sqrt() + 2 * two.log()


def c_T(a: flint.arb, b: flint.arb, u0: flint.arb) -> flint.arb:
    r"""The scale :math:`c_T = b\,e^{-2\pi\sqrt{ab} - M(u_0)}` of Theorem 1 and Eq. (condgamma)."""
    return b * (-2 * arb.pi() * (a * b).sqrt() - M(u0)).exp()


def c_of_s(s: flint.arb, a: flint.arb, b: flint.arb, u0: flint.arb) -> flint.arb:
    """:math:`c = s\\,c_T(a, b, u_0)`: the normalised c coordinate, :math:`s \\in [-1, 1]`."""
    return s * c_T(a, b, u0)


def u_of_tau(tau: flint.arb, beta_abs: flint.arb, u0: flint.arb
             ) -> tuple[flint.arb, flint.arb, flint.arb]:
    r"""The log-scale coordinate: :math:`u = |\beta|^{1-\tau}u_0^\tau`.

    Returns ``(u, ln u, rho_inv)`` with :math:`\rho^{-1} = u/|\beta| = (u_0/|\beta|)^\tau \ge 1`
    (computed as an exponential of a non-negative ball, so it is never below 1)."""
    L = (u0 / beta_abs).log()
    rho_inv = (tau * L).exp()
    rho_inv = rho_inv.union(arb(1)) if rho_inv.lower() < 1 else rho_inv
    lnu = beta_abs.log() + tau * L
    return lnu.exp(), lnu, rho_inv


def g(x: flint.arb, a: flint.arb, b: flint.arb) -> flint.arb:
    r""":math:`g(x) = (1-bx)/\sqrt{(1-x)(1+bx/a)}`, the factor of :math:`\omega` (Sup. Sec. III;
    the paper's :math:`1 + xa/b` is a misprint for :math:`1 + xb/a`)."""
    return (1 - b * x) / ((1 - x) * (1 + b * x / a)).sqrt()


def g_minus_1_over_x(x: flint.arb, a: flint.arb, b: flint.arb) -> flint.arb:
    r""":math:`(g(x) - 1)/x = \frac{(1 - 2b - b/a) + x(b^2 + b/a)}{D(N + D)}`,
    :math:`N = 1 - bx`, :math:`D = \sqrt{(1-x)(1+bx/a)}` (no cancellation; valid at x = 0)."""
    N = 1 - b * x
    D = ((1 - x) * (1 + b * x / a)).sqrt()
    return ((1 - 2 * b - b / a) + x * (b * b + b / a)) / (D * (N + D))


def _ends(x: flint.arb) -> tuple[flint.arb, flint.arb]:
    """The end points of a ball of non-negative values. Its lower end may lie below 0 (Arb
    keeps radii to 30 bits: the ball of [0, 1e-5] reaches -8.7e-15), where R_F and R_J are
    complex; the arguments are non-negative, so the lower end is clamped to 0."""
    lo = x.lower()
    return (arb(0) if lo < 0 else arb(lo)), arb(x.upper())


def rf_enclosure(x: flint.arb, y: flint.arb, z: flint.arb) -> flint.arb:
    r"""An enclosure of :math:`R_F(x, y, z)` over balls of non-negative arguments.

    :math:`R_F` is decreasing in each argument (its integrand
    :math:`((t+x)(t+y)(t+z))^{-1/2}` is), so it is enclosed between its values at the upper
    and the lower corners of the box; Arb's ball evaluation alone returns an infinite ball
    for wide arguments."""
    lo = [_ends(v) for v in (x, y, z)]
    top = acb.elliptic_rf(*(acb(v[0]) for v in lo)).real
    bot = acb.elliptic_rf(*(acb(v[1]) for v in lo)).real
    return top.union(bot)


def rj_enclosure(x: flint.arb, y: flint.arb, z: flint.arb, p: flint.arb) -> flint.arb:
    """An enclosure of :math:`R_J(x, y, z, p)` over balls (decreasing in each argument)."""
    lo = [_ends(v) for v in (x, y, z, p)]
    top = acb.elliptic_rj(*(acb(v[0]) for v in lo)).real
    bot = acb.elliptic_rj(*(acb(v[1]) for v in lo)).real
    return top.union(bot)


def F(a: flint.arb, b: flint.arb, c: flint.arb, u: flint.arb,
      u_minus_beta: flint.arb | None = None) -> flint.arb:
    r"""An enclosure of :math:`F_{a,b,c}(u) = \int_u^1\omega` (Eq. 5) over the balls.

    ``u_minus_beta`` (optional) is a ball for :math:`u - \beta` computed without cancellation
    (e.g. :math:`|\beta|(\rho^{-1}-1)`); without it :math:`u - (-c/b)` is formed directly.
    The result is not finite when a ball reaches a branch point (:math:`q_r \le 0`)."""
    beta, alpha = -c / b, -a / b
    # u - beta >= 0 is known when the caller forms it (from rho^{-1} >= 1): only the rounding
    # of the ball's radius can put its lower end below 0
    umb = u + c / b if u_minus_beta is None else u_minus_beta.nonnegative_part()
    q0, qb, qa = u, umb / (1 - beta), (u - alpha) / (1 - alpha)
    if not (q0 >= 0 and qb >= 0 and qa > 0) or (q0.lower() == 0 and qb.lower() == 0):
        return arb(0, "inf")
    C = ((1 - u) / ((1 - beta) * (1 - alpha))).sqrt()
    return C * (2 * (1 - b) / b * rf_enclosure(q0, qb, qa)
                + 2 * (1 - u) / 3 * rj_enclosure(q0, qb, qa, arb(1)))


def h(a: flint.arb, b: flint.arb, c: flint.arb, u: flint.arb, *,
      ln_u: flint.arb | None = None, u_minus_beta: flint.arb | None = None) -> flint.arb:
    r"""An enclosure of :math:`h_{a,b,c}(u) = \sqrt{ab}\,F(u) + \ln u` (Eq. 5) over the balls."""
    lnu = u.log() if ln_u is None else ln_u
    return (a * b).sqrt() * F(a, b, c, u, u_minus_beta) + lnu


def h_prime(a: flint.arb, b: flint.arb, c: flint.arb, u: flint.arb,
            rho: flint.arb | None = None) -> flint.arb:
    r"""An enclosure of :math:`h'(u) = \frac1u - \frac{g(u)}{\sqrt{u(u - \beta)}}` (Sup. Sec. III),
    written :math:`\frac1u\big(1 - g(u)/\sqrt{1 - r}\big)` with :math:`r = \beta/u`
    (``rho`` = :math:`|\beta|/u` may be given to avoid the dependency on :math:`u`)."""
    beta = -c / b
    r = beta / u if rho is None else rho * _sign_ball(beta)
    one_r = (1 - r) if rho is None else (1 - r).nonnegative_part()  # rho <= 1 by definition
    return (1 - g(u, a, b) / one_r.sqrt()) / u


def _sign_ball(x: flint.arb) -> flint.arb:
    """A ball containing sign(y) for every y in ``x``."""
    if x > 0:
        return arb(1)
    if x < 0:
        return arb(-1)
    if x.is_zero():
        return arb(0)
    lo = -1 if x.lower() < 0 else 0
    hi = 1 if x.upper() > 0 else 0
    return arb(lo).union(arb(hi))


def h2_enclosure(a: flint.arb, b: flint.arb, lo: Fraction, hi: Fraction) -> flint.arb:
    r"""An enclosure of :math:`h_2(u) = \int_u^1 \frac{g-1}{x}dx` for :math:`u \in [lo, hi]`,
    :math:`0 \le lo`: the mean-value form :math:`h_2(u) = h_2(hi) + \int_u^{hi} Q \in h_2(hi)
    + [0, hi - lo]\cdot Q([lo, hi])`, :math:`Q = (g-1)/x`; for :math:`lo > 0` intersected with
    :func:`h` at :math:`c = 0` over the ball :math:`[lo, hi]` (:math:`h_2 = h_{a,b,0}`,
    :math:`h_1 \equiv 0` on the separatrix), which the mean-value form beats on wide
    intervals (over :math:`u \in [1/4, 1/2]` at :math:`b = 1/10`, :math:`a = \infty`: a
    radius of 0.099 against 0.79)."""
    zero = arb(0)
    L, H = exact(lo), exact(hi)
    mvf = h(a, b, zero, H) + zero.union(H - L) * g_minus_1_over_x(L.union(H), a, b)
    return mvf if lo == 0 else mvf.intersection(h(a, b, zero, ball((lo, hi))))


def dzh_h(a: flint.arb, b: flint.arb, lo: Fraction, hi: Fraction) -> flint.arb:
    r"""An enclosure of the Dzhanibekov :math:`h(c) = \sqrt{ab}\,\Delta\phi(c) - g(c)`,
    :math:`g(c) = 2\ln\frac{\sqrt b + \sqrt{b + c}}{\sqrt c}`, for every body of the balls
    ``a``, ``b`` and every :math:`c \in [lo, hi]`, :math:`0 \le lo` (Sup. Sec. IV, with
    :math:`\Delta\phi = F(0)`; :math:`c = 0` is the limit :math:`h_2(0)`), :math:`a > 0`,
    :math:`0 < b < 1`.

    **Form.** :math:`g(c) = \int_0^1 dx/\sqrt{x(x+p)}`, :math:`p = c/b`, so
    :math:`h(c) = \int_0^1 (g_x - 1)\,w_p`, :math:`w_p = (x(x+p))^{-1/2}`, :math:`g_x` =
    :func:`g`. Two monotonicities make the range over a box a few point values, with no
    dependency between the two logarithmic terms (whose difference the old enclosure
    formed over the whole box, a width of about :math:`2\ln(hi/lo)`):

    * :math:`g_x = (1 - bx)(1-x)^{-1/2}(1 + bx/a)^{-1/2}` increases in :math:`a` and decreases
      in :math:`b` at every :math:`x`, so :math:`g^- \le g_x \le g^+`, :math:`g^\pm` the
      :math:`g` of the corner bodies :math:`(a_{hi}, b_{lo})` and :math:`(a_{lo}, b_{hi})`;
    * :math:`g^\pm - 1 = x Q` has the sign of :math:`A + Bx` (:func:`g_minus_1_over_x`,
      :math:`A = 1 - 2b - b/a`, :math:`B = b^2 + b/a > 0`): negative on :math:`[0, s)` and
      positive on :math:`(s, 1)`, :math:`s = \max(0, -A/B) < 1` (:math:`A + B = (1-b)^2`);
      and :math:`w_p` decreases in :math:`p \in [p_{lo}, p_{hi}] = [lo/b_{hi}, hi/b_{lo}]`.

    Hence :math:`h \le I^+(s^+, p_{lo}) + I^+(0, p_{hi}) - I^+(s^+, p_{hi})` and
    :math:`h \ge I^-(s^-, p_{hi}) + I^-(0, p_{lo}) - I^-(s^-, p_{lo})`, with
    :math:`I(u, p) = \int_u^1 (g - 1)w_p` of a corner body: the Carlson form of :func:`F`
    minus :math:`2\ln\frac{1 + \sqrt{1+p}}{\sqrt u + \sqrt{u+p}}` (:math:`p > 0`),
    :func:`h` at :math:`c = 0` (:math:`p = 0 < u`), :func:`h2_enclosure` at :math:`u = 0`
    (:math:`p = u = 0`: :math:`h_2(0)`). At a point box the two bounds are the value.
    Where :math:`s^+ = 0` (:math:`A \ge 0`: :math:`g \ge 1`) the upper bound is
    :math:`I^+(0, p_{lo}) \le h_2^+(0)`, the limit :math:`c \to 0` at one body.
    """
    if not (a > 0 and b > 0 and b < 1):
        return arb(0, "inf")
    a_lo, a_hi = arb(a.lower()), arb(a.upper())
    b_lo, b_hi = arb(b.lower()), arb(b.upper())
    L, H = exact(lo), exact(hi)
    p_lo = arb(0) if lo == 0 else arb((L / b_hi).lower())
    p_hi = arb((H / b_lo).upper())
    up = _dzh_side(a_hi, b_lo, p_lo, p_hi)
    dn = _dzh_side(a_lo, b_hi, p_hi, p_lo)
    if not (up.is_finite() and dn.is_finite()):
        return arb(0, "inf")
    return arb(dn.lower()).union(arb(up.upper()))


def _dzh_side(a: flint.arb, b: flint.arb, p_pos: flint.arb, p_neg: flint.arb) -> flint.arb:
    r""":math:`I(s, p_{pos}) + I(0, p_{neg}) - I(s, p_{neg})` of :func:`dzh_h` at the exact
    body ``(a, b)``: the integral of :math:`(g - 1)w_p` with :math:`p = p_{pos}` where
    :math:`g > 1` (:math:`x > s`) and :math:`p = p_{neg}` where :math:`g < 1`."""
    A_, B_ = to_fraction(a), to_fraction(b)
    A = 1 - 2 * B_ - B_ / A_
    s = Fraction(0) if A >= 0 else -A / (B_ * B_ + B_ / A_)
    if s == 0:
        return _dzh_I(a, b, Fraction(0), p_pos)
    return (_dzh_I(a, b, s, p_pos) + _dzh_I(a, b, Fraction(0), p_neg)
            - _dzh_I(a, b, s, p_neg))


def _dzh_I(a: flint.arb, b: flint.arb, u: Fraction, p: flint.arb) -> flint.arb:
    r""":math:`I(u, p) = \int_u^1 (g(x) - 1)\,dx/\sqrt{x(x+p)}` at one body, :math:`p \ge 0`
    exact, :math:`0 \le u < 1` (see :func:`dzh_h`)."""
    zero = arb(0)
    U = exact(u)
    if p.is_zero():
        if u == 0:  # h2(0) = h2(X) + int_0^X Q, X = 2^-40 (mean value; a width ~ 1e-12)
            return h2_enclosure(a, b, Fraction(0), Fraction(1, 2**40))
        return h(a, b, zero, U)
    c = p * b
    S = (a * b).sqrt() * F(a, b, c, U, u_minus_beta=U + p)
    return S - 2 * ((1 + (1 + p).sqrt()) / (U.sqrt() + (U + p).sqrt())).log()


def tail_bound(a: flint.arb, b: flint.arb, X: flint.arb) -> flint.arb:
    r"""An upper bound on :math:`\int_X^1 |g(x) - 1|\,x^{-2}\,dx` for :math:`0 < X \le 1/2`.

    On the pieces :math:`[x_k, x_{k+1}] = [2^kX, 2^{k+1}X]` below :math:`1/2`,
    :math:`|g-1|/x^2 = |Q|/x` with :math:`Q = (g-1)/x` enclosed on the piece
    (:func:`g_minus_1_over_x`), so the piece contributes at most
    :math:`\sup|Q|\,\ln(x_{k+1}/x_k)`; on :math:`[1/2, 1]`,
    :math:`|g-1|/x^2 \le 4(g + 1)` and :math:`\int_{1/2}^1 g \le \int_{1/2}^1(1-x)^{-1/2}
    = \sqrt2` (as :math:`0 \le 1 - bx \le 1 \le 1 + bx/a` for :math:`0 < b < 1`), whence
    :math:`4(\sqrt2 + 1/2)`.
    """
    return dyadic_tail(X, lambda piece: g_minus_1_over_x(piece, a, b))


def dyadic_tail(X: flint.arb, Q_on: Callable[[flint.arb], flint.arb]) -> flint.arb:
    r"""The bound of :func:`tail_bound` from any enclosure ``Q_on(piece)`` of
    :math:`(g-1)/x` on a piece :math:`[x_k, x_{k+1}]` (in :math:`a` or in :math:`\eta = b/a`):
    :math:`4(\sqrt2 + 1/2) + \sum_k \sup|Q|\,\ln(x_{k+1}/x_k)` over the pieces
    :math:`[2^kX, 2^{k+1}X]` below :math:`1/2`."""
    half = arb(1) / 2
    total = 4 * (arb(2).sqrt() + half)
    lo = X
    while lo < half:
        hi = 2 * lo
        hi = half if not (hi < half) else hi
        total += arb(abs(Q_on(lo.union(hi))).upper()) * (hi / lo).log()
        lo = hi
    return arb(total.upper())


def h_corner(a: flint.arb, b: flint.arb, s: flint.arb | None, rho: flint.arb, u0: flint.arb,
             X: flint.arb, *, beta: flint.arb | None = None, part: str = "h") -> flint.arb:
    r"""An enclosure of :math:`h(u)` over the corner chart :math:`|\beta| < u \le X`.

    The chart's coordinates are :math:`s = c/c_T` and :math:`\rho = |\beta|/u \in [0, 1]`
    (:math:`\rho = 0` exactly on the separatrix :math:`c = 0`). The enclosure holds for every
    :math:`(a, b, c, u)` with :math:`a, b, s, \rho` in the balls and :math:`u \le X`, by the
    decomposition :math:`h = h_2 + \int_u^1 d + \int_u^1 d\,(g - 1)` with
    :math:`d(x) = 1/\sqrt{x(x-\beta)} - 1/x` (Sup. Sec. III):

    * :math:`h_2(u) = h_2(X) + \int_u^X \frac{g-1}{x}dx \in h_2(X) + [0, X]\cdot Q`, with
      :math:`Q \ni (g-1)/x` on :math:`[0, X]` (:func:`g_minus_1_over_x`) and
      :math:`h_2(X) = h_{a,b,0}(X)` (:math:`h_1 \equiv 0` on the separatrix);
    * :math:`\int_u^1 d = 2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-r}}`, :math:`r = \beta/u
      = -\mathrm{sign}(s)\rho` (closed form, Sup. Sec. III);
    * :math:`|\int_u^X d\,(g-1)| \le \sup_{[0,X]}|Q|\cdot X\int_u^X|d| \le 2\ln 2\,X\sup|Q|`
      (:math:`d` has one sign; :math:`\int_u^X |d| \le 2\ln 2` for either sign of c);
    * :math:`|\int_X^1 d\,(g-1)| \le \frac{|\beta|}{1-|\beta|/X}\int_X^1\frac{|g-1|}{x^2}dx`,
      from :math:`|d(x)| \le |\beta|/(x^2(1-|\beta|/x))`; the integral is bounded by
      :func:`tail_bound`.

    ``part="h1"`` returns the enclosure of :math:`h_1 = \int_u^1 d + \int_u^1 d\,(g-1)` alone
    (the same bounds without the :math:`h_2` term).

    ``beta`` (a ball of :math:`\beta = -c/b`) replaces the coordinate ``s`` when the chart
    uses :math:`c` itself (then ``s`` is ignored and :math:`r = \mathrm{sign}(\beta)\rho`).

    Returns an infinite ball when the hypotheses (:math:`0 < b < 1`, :math:`|\beta| < X`)
    are not certain.
    """
    if not (b > 0 and b < 1 and a > 0 and X > 0):
        return arb(0, "inf")
    if beta is None:
        assert s is not None
        beta = -c_of_s(s, a, b, u0) / b
    bmax = arb(abs(beta).upper())
    if not (bmax < X):
        return arb(0, "inf")
    zero = arb(0)
    Q = g_minus_1_over_x(zero.union(X), a, b)
    return corner_sum(beta, rho, X, Q, h(a, b, zero, X), tail_bound(a, b, X), part)


def corner_sum(beta: flint.arb, rho: flint.arb, X: flint.arb, Q: flint.arb, h2_X: flint.arb,
               tail: flint.arb, part: str = "h") -> flint.arb:
    r"""The corner decomposition of :func:`h_corner`, from its chart's pieces.

    ``Q`` encloses :math:`(g-1)/x` on :math:`[0, X]`, ``h2_X`` is :math:`h_2(X)` on the
    separatrix and ``tail`` bounds :math:`\int_X^1 |g-1|/x^2\,dx`; any chart that encloses
    these three (in :math:`a` or in :math:`\eta = b/a`) gets the same bound on :math:`h`
    (or on :math:`h_1` with ``part="h1"``). The caller has checked :math:`|\beta| < X`.
    """
    zero = arb(0)
    bmax = arb(abs(beta).upper())
    h2 = h2_X + zero.union(X) * Q
    r = _sign_ball(beta) * rho
    # |r| <= 1 (rho <= 1): only the rounding of the radius can make 1 - r negative
    K = 2 * ((1 + (1 - beta).sqrt()) / (1 + (1 - r).nonnegative_part().sqrt())).log()
    qmax = arb(abs(Q).upper())
    E = 2 * arb(2).log() * X * qmax + bmax / (1 - bmax / X) * tail
    h1 = K + arb(0, E.upper())
    return h1 if part == "h1" else h2 + h1


#: The point below which :func:`h_corner_mono` bounds :math:`h_2(0^+)` by the mean value form.
MONO_DELTA = Fraction(1, 2**24)


def h_corner_mono(a: flint.arb, b: flint.arb, beta: flint.arb, rho: flint.arb,
                  X: Fraction, sign: int = 0) -> flint.arb:
    r"""An enclosure of :math:`h(u)` over the corner chart :math:`|\beta| < u \le X` where
    :math:`g \le 1` on :math:`[0, X]` (large :math:`\eta = b/a`: the bodies near
    :math:`a \to 0`, where :func:`h_corner`'s remainder :math:`2\ln 2\,X\sup|Q|` grows like
    :math:`\eta X`).

    With :math:`u = |\beta|/\rho`, the box gives :math:`u \in [u_{lo}, u_{hi}]`,
    :math:`u_{lo} = |\beta|_{min}/\rho_{max}`, :math:`u_{hi} = \min(X, |\beta|_{max}/\rho_{min})`.
    Write :math:`h = h_2 + \int_u^X g\,d + \int_X^1 g\,d`, :math:`d = 1/\sqrt{x(x-\beta)} - 1/x`
    (Sup. Sec. III):

    * :math:`g \le 1` on :math:`[0, X]` iff the numerator :math:`N(x) = (1 - 2b - b/a)
      + x(b^2 + b/a)` of :math:`(g-1)/x` (:func:`g_minus_1_over_x`) is :math:`\le 0` there;
      :math:`N` is linear, so :math:`N(0) \le 0` and :math:`N(X) \le 0` are checked. Then
      :math:`h_2' = (1 - g)/u \ge 0`: :math:`h_2(u) \in [h_2(u_{lo}), h_2(u_{hi})]`, each end
      :func:`h` at :math:`c = 0` at one point; for :math:`u_{lo} < \delta` =
      :data:`MONO_DELTA`, :math:`h_2(u) \ge h_2(0^+) = h_2(\delta) + \int_0^\delta Q \ge
      h_2(\delta) + \delta\min_{[0,\delta]} Q`;
    * :math:`0 < g \le 1` on :math:`[0, X]` (:math:`0 < b < 1`) and :math:`d` has the sign of
      :math:`\beta`: :math:`\int_u^X g\,d` lies between 0 and :math:`\int_u^X d =
      2\ln\frac{1+\sqrt{1-\beta/X}}{1+\sqrt{1-r}}`, :math:`r = \beta/u = \mathrm{sign}(\beta)\rho`;
    * :math:`\int_X^1 g\,d = h_{a,b,c}(X) - h_{a,b,0}(X)` (:func:`h` twice, :math:`c = -b\beta`),
      of the sign of :math:`\beta` (:math:`g > 0`).

    At :math:`c \to 0^+`, :math:`u \downarrow |\beta|` the lower end tends to the infimum
    :math:`h_2(0^+) + 2\ln(2/(1+\sqrt2))` of :math:`h` itself (docs/realbodies.md, lemma A0): the
    enclosure is sharp where the statement is decided. ``sign`` (1, -1, or 0 for unknown) is
    a sign of :math:`\beta` known from the chart's exact box (a ball of :math:`\beta` from
    :math:`s \in [0, s_1]` reaches below 0 by a rounding); the end values of
    :math:`\int_u^X d`, increasing in :math:`r` and decreasing in :math:`\beta`, are taken
    at the corners of the box. Infinite when a hypothesis
    (:math:`0 < b < 1`, :math:`a > 0`, :math:`|\beta| < X`, :math:`g \le 1` on :math:`[0, X]`)
    is not certain.
    """
    Xb = exact(X)
    if not (b > 0 and b < 1 and a > 0 and X > 0):
        return arb(0, "inf")
    if sign > 0:
        beta = beta.nonnegative_part()
    elif sign < 0:
        beta = -((-beta).nonnegative_part())
    babs = abs(beta)
    bmax = arb(babs.upper())
    if not (bmax < Xb):
        return arb(0, "inf")
    eta = b / a
    n0 = 1 - 2 * b - eta
    if not (n0 <= 0 and n0 + Xb * (b * b + eta) <= 0):
        return arb(0, "inf")
    zero, one = arb(0), arb(1)
    bmin = babs.lower()
    rmax = min(arb(rho.upper()), one)  # rho <= 1 on the chart
    rmin = arb(rho.lower()) if rho.lower() > 0 else zero
    u_lo = zero if (bmin <= 0 or not rmax > 0) else arb((arb(bmin) / rmax).lower())
    u_hi = Xb if not rmin > 0 else arb((bmax / rmin).upper())
    if not u_hi < Xb:
        u_hi = Xb
    # the least h2 on the box: h2(0+) in closed form (lemma A0; its width is the true spread
    # over the box, where the Carlson form at a tiny u multiplies it by about ln(1/u)/2)
    low = h2_at_zero(a, b)
    if not u_lo < exact(MONO_DELTA):
        at_lo = h(a, b, zero, u_lo)
        low = at_lo if at_lo.lower() > low.lower() else low
    h2 = arb(low.lower()).union(arb(h(a, b, zero, u_hi).upper()))
    # r = beta/u = sign(beta) rho: its range from the signs beta can take
    r_lo = -rmax if beta.lower() < 0 else rmin
    r_hi = rmax if beta.upper() > 0 else -rmin

    def K(be: flint.arb, r: flint.arb) -> flint.arb:  # int_u^X d at one corner
        return 2 * ((1 + (1 - be / Xb).sqrt()) / (1 + (1 - r).nonnegative_part().sqrt())).log()

    k_lo = K(arb(beta.upper()), r_lo)
    k_hi = K(arb(beta.lower()), r_hi)
    lo_end, hi_end = k_lo.lower(), k_hi.upper()
    near = (lo_end if lo_end < 0 else zero).union(hi_end if hi_end > 0 else zero)
    far = h(a, b, -b * beta, Xb) - h(a, b, zero, Xb)
    # |d| <= |beta|/(x^2 (1 - |beta|/X)) on [X, 1] and g <= 1/sqrt((1 - x) eta x):
    # |far| <= |beta| / (1 - |beta|/X) / sqrt(eta) * int_X^1 x^(-5/2) (1 - x)^(-1/2) dx, the
    # integral 2 sqrt(1 - X) (1 + 2X) / (3 X^(3/2)) (sympy in the tests); no dependency on a
    cap = bmax / (1 - bmax / Xb) / arb(eta.lower()).sqrt() * (
        2 * (1 - Xb).sqrt() * (1 + 2 * Xb) / (3 * Xb * Xb.sqrt()))
    cap = arb(cap.upper())
    far = far.intersection((-cap).union(cap)) if far.overlaps((-cap).union(cap)) else arb(0, "inf")
    if beta.lower() >= 0:
        far = far.nonnegative_part()
    elif beta.upper() <= 0:
        far = -((-far).nonnegative_part())
    return h2 + near + far


def h2_at_zero(a: flint.arb, b: flint.arb) -> flint.arb:
    r""":math:`h_2(0^+) = \int_0^1 \frac{g(x) - 1}{x}dx = 2\ln 2 - \ln(1 + \eta) -
    \frac{2b\arctan\sqrt\eta}{\sqrt\eta}`, :math:`\eta = b/a > 0` (lemma A0 of
    docs/realbodies.md: the antiderivatives :math:`-\ln(2 + (\eta - 1)x + 2\sqrt R)` of
    :math:`(R^{-1/2} - 1)/x` and :math:`\arcsin((2\eta x - \eta + 1)/(\eta + 1))/\sqrt\eta` of
    :math:`R^{-1/2}`, :math:`R = (1 - x)(1 + \eta x)`, checked by sympy). Infinite unless
    :math:`a > 0` and :math:`0 < b < 1` are certain."""
    if not (a > 0 and b > 0 and b < 1):
        return arb(0, "inf")
    eta = b / a
    se = eta.sqrt()
    return 2 * arb(2).log() - (1 + eta).log() - 2 * b * se.atan() / se

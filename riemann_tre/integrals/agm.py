r"""The incomplete integrals of :math:`\omega` by an ascending Landen (AGM) sequence, in Arb.

Carlson's duplication (:mod:`riemann_tre.integrals.carlson`) converges linearly (each step
divides the spread of the arguments by 4), so its cost grows much faster than that of one
multiplication :math:`M(n)` at :math:`n` digits (measured: time :math:`\propto n^{2.1}` against
:math:`n^{1.3}` for :math:`M(n)`), and the third-kind :math:`R_J` that the factor
:math:`(1-bx)` of :math:`\omega` brings into :math:`F(u) = \int_u^1\omega` (Eq. 5) dominates
it. This module evaluates the same two
integrals with a quadratically convergent sequence: about :math:`\log_2 n` steps of a few
square roots each, then one :math:`\operatorname{asinh}` and one argument of a complex number,
so the cost grows like :math:`M(n)\log n`, as one AGM does.

Which transformation, and why
-----------------------------
With :math:`x \le y \le z < p` (sorted) and :math:`t + x = s^2`,

.. math::

    R_F(x,y,z) = G(A,B;X) = \int_X^\infty\frac{ds}{\sqrt{(s^2+A^2)(s^2+B^2)}},\qquad
    R_J(x,y,z,p) = 3H(A,B,C;X) = 3\int_X^\infty\frac{ds}{(s^2+C^2)\sqrt{(s^2+A^2)(s^2+B^2)}},

:math:`X^2 = x`, :math:`B^2 = y-x`, :math:`A^2 = z-x`, :math:`C^2 = p-x`. The substitution
:math:`X = (x - ab/x)/2` (the Gauss/Landen map behind the AGM, DLMF 19.8.ii, 19.22.ii) gives
:math:`G(A,B;X) = 2G(a,b;x)` with the *ascending* step

.. math::

    a = A + \sqrt{A^2-B^2},\quad b = B^2/a,\quad c = C + \sqrt{C^2-B^2},\quad
    x = X + \sqrt{X^2+B^2},

(so :math:`A = (a+b)/2`, :math:`B = \sqrt{ab}`, :math:`C = (c^2+ab)/(2c)`), and for the third
kind (splitting :math:`1/(s^2+c^2)` into the parts even and odd under the deck involution
:math:`s \mapsto -ab/s`; the odd part integrates to an :math:`R_C`)

.. math::

    H(A,B,C;X) = \frac{16c^4}{c^4-B^4}\Bigl[H(a,b,c;x)
                 - \frac{G(A,B;X) - R_C(X^2+A^2, X^2+C^2)}{4c^2}\Bigr].

The ascending direction was chosen over the descending Gauss transformation (the AGM itself,
:math:`A, B \to M`) because every quantity stays real and positive and no difference of
nearly equal numbers is ever formed: the lower limit moves monotonically
(:math:`x > X \ge 0`), the differences :math:`A^2-B^2 = 4As`, :math:`C - A`, :math:`C - B`
have cancellation-free recurrences, and the start needs only :math:`p > z` and
:math:`p > y` (here :math:`p = 1` and :math:`1 - z = (1-u)/(1-\alpha) > 0`). The descending
direction sends the lower limit around the circle (:math:`x \mapsto M\cot 2\theta`), through
0 and :math:`\pm\infty`. Fukushima's half/double-argument methods and Bulirsch's ``el3`` are
series or Landen schemes tuned for double precision; the complex-AGM elliptic logarithm of
Cremona and Thongjunthug (J. Number Theory 2013) gives the first kind only, and the third
kind then needs Weierstrass :math:`\sigma` or theta functions (Arb's cost 58-100 ms at
10,000 digits). The ascending Landen sequence gives both kinds from one sequence.

One transcendental function for all steps
-----------------------------------------
Unrolled, the third kind is a sum of one :math:`R_C = \arctan(d_n/s_n)/d_n` per step
(:math:`d_n^2 = C_n^2-A_n^2`, :math:`s_n^2 = X_n^2+A_n^2`). Normalised by
:math:`\rho_n = C_nd_nt_n/2` (:math:`t_n^2 = C_n^2-B_n^2`, the residue of the differential at
:math:`s = iC_n`), and with the exact identities :math:`d_{n+1}t_{n+1} = 2C_{n+1}d_n` and
:math:`\rho_{n+1} = C_{n+1}^2d_n`, the recurrence becomes
:math:`\hat H_n = 2\hat H_{n+1} - \tfrac12 d_nG_n + \tfrac12\varphi_n`,
:math:`\varphi_n = \arctan(d_n/s_n)`: the angles come with the dyadic weights
:math:`2^n`, so

.. math::

    \rho_0H_0 = \tfrac12 S + 2^{N-1}\kappa\theta_H\bigl(d_NG^0_N - \varphi_N\bigr)
                + 2^{N-1}\varphi_N - \tfrac12 G_0\sum_{n<N}d_n,\qquad
    S = \sum_{n<N}2^n\varphi_n - 2^N\varphi_N
      = \arg\Bigl(\bar g_0\prod_{n<N}w_n^{2^{n+1}}\Bigr) + 2\pi m,

with :math:`g_n = s_n + id_n` and :math:`w_n = 1 + i\tau_n \propto g_n\bar g_{n+1}`: one
complex argument instead of :math:`N` arctangents. :math:`\tau_n` and the increments
:math:`d_{n+1} - 2d_n` have closed forms without cancellation (``_landen``), so the
input radii are not amplified by the :math:`2^N` of the weights. The integer :math:`m` is
fixed by the same sum in 64-bit Arb arithmetic (it is accepted only when that enclosure
leaves a single candidate).

Tail bound (rigorous)
---------------------
At the last level :math:`N`, for :math:`s \ge X_N`:
:math:`s^2 \le s^2+B_N^2 \le s^2(1+B_N^2/X_N^2)`, so :math:`G_N = \theta_GG^0_N` and
:math:`H_N = \theta_HH^0_N` with :math:`\theta_G, \theta_H \in [\lambda, 1]`,
:math:`\lambda = (1+B_N^2/X_N^2)^{-1/2}`, where

.. math::

    G^0_N = \frac{\operatorname{asinh}(A_N/X_N)}{A_N},\qquad
    H^0_N = \frac{1}{C_N^2}\Bigl[G^0_N - \frac{\varphi_N}{d_N}\Bigr]

are the integrals with :math:`B_N = 0`. With :math:`\kappa = t_N/C_N =
\sqrt{1-B_N^2/C_N^2}`, :math:`1 - \kappa\lambda \le \eta = B_N^2/C_N^2 + B_N^2/(2X_N^2)`,
so :math:`\theta_G, \kappa\theta_H \in [1-\eta, 1]`; the evaluation carries these as balls
(and :math:`\varphi_N \in [0, \pi/2]` where it only multiplies :math:`1-\kappa\theta_H`).
Since :math:`B_{n+1}/X_{n+1} \le (B_n/X_n)(B_n/2a_{n+1})`, :math:`\eta` squares at every
step; the loop stops when :math:`2^N\eta < 2^{-w-9}` at the working precision :math:`w`
(the precision asked for plus ``_guard`` bits). Everything else is ball arithmetic, so
the result is a rigorous enclosure.

Application to Eq. :eq:`F-carlson` of :mod:`.carlson`
-----------------------------------------------------
:math:`F(u) = C[k_1R_F(q_0,q_\beta,q_\alpha) + \tfrac23(1-u)R_J(q_0,q_\beta,q_\alpha,1)]`. For
``c < 0`` (:math:`0 < \beta \le u`) the smallest argument is :math:`q_\beta`, for ``c >= 0``
it is :math:`q_0 = u`, and all the differences are closed forms in :math:`1-u`
(``_start``), exact up to one rounding. Away from the lower end :func:`F_ball` runs the
sequence on the exact midpoints of the parameter balls and adds a mean-value bound for their
radii (near :math:`u = 1` the two kinds cancel about :math:`\log_2(X^2/C^2)` bits, which ball
arithmetic would otherwise multiply the input radii by); the radius then stays within a few
times Carlson's (``tests/test_agm.py``).

Above :data:`CROSSOVER_BITS` the library's :func:`riemann_tre.integrals.carlson.F_ball`
(and so ``F``, ``delta_phi``, ``twist_defect``, ``monster_flip``, ``h``) calls :func:`F_ball`,
and falls back to Carlson when it returns ``None``. Measured (``benchmarks/bench_agm.py``,
``docs/performance.md``, CPU time): break-even near 170-200 digits; 3-3.6 times faster than
Carlson at 1000 digits, about 19 at 10,000; about 20 AGMs' worth of arithmetic per
evaluation (the time grows like digits^1.4, Carlson's like digits^2.0).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import flint

from riemann_tre.core.precision import working_prec
from riemann_tre.integrals.constants import CarlsonConstants, density_ball

if TYPE_CHECKING:
    pass

arb = flint.arb
acb = flint.acb

#: Working precision (bits) from which :func:`riemann_tre.integrals.carlson.F_ball` uses
#: this module instead of Carlson's duplication. The measured break-even is near 170-200
#: digits (``benchmarks/bench_agm.py``); 1000 bits (about 290 digits, where Landen is 1.4-1.9
#: times faster) keeps the bit-identical Carlson results up to 200 digits.
CROSSOVER_BITS = 1000

_MAX_STEPS = 200


def _guard(prec: int) -> int:
    """Guard bits: the rounding errors of :math:`\\approx 25 N` operations, plus margin."""
    return 2 * prec.bit_length() + 16


def _landen(X2: flint.arb, B2: flint.arb, A2: flint.arb, C2: flint.arb, AB: flint.arb,
            CA: flint.arb, CB: flint.arb, target: int | None = None, exact: bool = False
            ) -> tuple[flint.arb, flint.arb] | None:
    r"""``(G, rho_0 H)`` at the current precision from the start values (module docstring).

    ``X2, B2, A2, C2`` are :math:`X^2, B^2, A^2, C^2` and ``AB, CA, CB`` the differences
    :math:`A^2-B^2, C^2-A^2, C^2-B^2` (passed separately so that they carry no cancellation).
    Returns ``(G, rho H, rho)`` with :math:`\rho = C d t/2`, or ``None`` unless the inputs are
    certainly admissible (:math:`X^2, B^2 \ge 0`, the differences :math:`> 0`).

    ``target``: the bits wanted (default: the working precision); the tail is cut below
    :math:`2^{-target}`. ``exact``: the inputs carry rounding radii only (the midpoint mode of
    :func:`F_ball`), so :math:`D_N = d_N - \sum d_n` may be formed by subtraction (it loses
    :math:`N` bits to cancellation, within the guard bits) instead of from its increments.
    """
    if not (X2 >= 0 and B2 >= 0 and AB > 0 and CA > 0 and CB > 0):
        return None
    wp = flint.ctx.prec if target is None else target
    X, A, C = X2.sqrt(), A2.sqrt(), C2.sqrt()
    d, t = CA.sqrt(), CB.sqrt()
    sn = (X2 + A2).sqrt()
    g0 = acb(sn, -d)  # conj(g_0)
    d0, s0 = d, sn
    CmA = CA / (C + A)
    D = d  # D_n = d_n - sum_{k<n} d_k, accumulated from positive increments
    if exact:
        D = -d
    taus: list[flint.arb] = []
    n = 0
    while True:
        # stop when eta = B^2/C^2 + B^2/(2 X^2) < 2^-(wp + n + 8) (checked by exact scalings)
        lim = arb((1, -(wp + n + 10)))
        if X2 > 0 and B2 < lim * C2 and B2 < lim * X2:
            break
        if n >= _MAX_STEPS:
            return None
        s = AB.sqrt()
        a = A + s
        b = B2 / a
        c = C + t
        c2 = c * c
        x = X + (X2 + B2).sqrt()
        x2 = x * x
        cma = CmA + CmA * (C + A) / (t + s)  # c - a = (C - A) + (t - s)
        tn = ((cma + 2 * s) * (c + b)).sqrt()  # t_{n+1}^2 = (c - b)(c + b)
        q = d / tn
        b2 = b * b
        dn = 2 * c * q  # d_{n+1} t_{n+1} = 2 c d_n
        if exact:
            D -= dn  # D accumulates -sum d_k; d_N is added at the end
        else:  # d_{n+1} - 2 d_n = 2 d_n b^2 / (t_{n+1}(c + t_{n+1})), no cancellation
            D += 2 * q * b2 / (c + tn)
        a2 = a * a
        x2a2 = x2 + a2
        sn1 = x2a2.sqrt()
        # tau_n = Im(g_n conj g_{n+1}) / Re(g_n conj g_{n+1}); the imaginary part
        # d_n s_{n+1} - s_n d_{n+1} = -(d_n/t_{n+1}) s_{n+1}^2 b^2 (x^2 + c^2) / (x^2 (t_{n+1}
        # s_{n+1} + 2 c s_n)), from s_n = s_{n+1} sqrt(x^2 + b^2) / (2x): no cancellation
        taus.append(-(q * x2a2 * b2 * (x2 + c2))
                    / (x2 * (tn * sn1 + 2 * c * sn) * (sn * sn1 + dn * d)))
        AB = 4 * A * s
        A, A2, B2, C, C2, CmA, t, d, X, X2, sn = a, a2, b2, c, c2, cma, tn, dn, x, x2, sn1
        n += 1
    if exact:
        D += 2 * d  # D was -sum_{k<=N} d_k: now d_N - sum_{k<N} d_k
    eta = B2 / C2 + B2 / (2 * X2)
    G0 = ((A + sn) / X).log() / A  # asinh(A/X), with s_N = sqrt(X^2 + A^2) at hand
    # S = arg(conj(g_0) prod_n w_n^(2^(n+1))) + 2 pi m
    re, im = arb(1), arb(0)
    for tau in reversed(taus):  # T = T^2 (1 + i tau), in real arithmetic (two products)
        re, im = (re - im) * (re + im), 2 * re * im
        re, im = re - im * tau, im + re * tau
    Z = acb(re, im) ** 2 * g0
    flip = not Z.real > 0 and not (Z.imag > 0 or Z.imag < 0)
    argZ = (-Z).arg() + arb.pi() if flip else Z.arg()
    with working_prec(64):
        S_lo = -(d0 / s0).atan()
        for k, tau in enumerate(taus):
            S_lo += (2 ** (k + 1)) * tau.atan()
        two_pi = 2 * arb.pi()
        m_ball = (S_lo - argZ) / two_pi
        if not m_ball.is_finite():  # wide input balls: arg Z undefined, no integer to choose
            return None
        m = round(float(m_ball.mid()))
        if not abs(m_ball - m) < arb("0.49"):  # the only integer within the enclosure
            return None
    S = argZ + 2 * arb.pi() * m
    half = arb((1, n - 1))  # 2^(N-1)
    one_minus = arb(0, eta.upper())  # 1 - kappa theta_H, theta_G - kappa theta_H: in [-eta, eta]
    th = 1 + one_minus  # theta_G in [1 - eta, 1]
    rhoH = (S / 2 + half * one_minus * (arb.pi() / 2)
            + half * G0 * (th * D + one_minus * d))
    G = 2 * half * th * G0
    return G, rhoH


def rf_rj_arb(x: Any, y: Any, z: Any, p: Any) -> tuple[flint.arb, flint.arb] | None:
    r""":math:`R_F(x,y,z)` and :math:`R_J(x,y,z,p)` for :math:`0 \le x \le y \le z < p` by the
    ascending Landen sequence, as Arb balls at the current precision (guard bits inside).

    ``None`` unless the ordering holds for certain. The differences are formed by subtraction
    here; :func:`F_ball` passes closed forms instead.

    Examples
    --------
    >>> from riemann_tre.core.precision import working_dps
    >>> with working_dps(20):
    ...     x, y, z = flint.arb("0.3"), flint.arb("0.35"), flint.arb("0.8")
    ...     rf, rj = rf_rj_arb(x, y, z, 1)
    ...     print(rf.str(20, radius=False), rj.str(20, radius=False))
    ...     print(rf.overlaps(acb.elliptic_rf(x, y, z).real),  # Arb's duplication
    ...           rj.overlaps(acb.elliptic_rj(x, y, z, 1).real))
    1.4831507125925447999 1.9826195784976050194
    True True
    """
    prec = flint.ctx.prec
    with working_prec(prec + _guard(prec)):
        x, y, z, p = (v if isinstance(v, arb) else arb(v) for v in (x, y, z, p))
        got = _landen(x.nonnegative_part(), (y - x).nonnegative_part(), z - x, p - x, z - y,
                      p - z, p - y)
        if got is None:
            return None
        G, rhoH = got
        rho = (p - x).sqrt() * (p - z).sqrt() * (p - y).sqrt() / 2
        return G, 3 * rhoH / rho


_Seven = tuple[flint.arb, flint.arb, flint.arb, flint.arb, flint.arb, flint.arb, flint.arb]


def _start(k: Any, u: flint.arb) -> _Seven | None:
    """The seven start values of ``_landen`` for Eq. :eq:`F-carlson` at ``u``."""
    alpha, beta = k.alpha, k.beta
    one_u = 1 - u
    one_a = k.one_alpha
    if beta > 0:  # oscillating: x = q_beta, y = q_0 = u, z = q_alpha
        one_b = k.one_beta
        X2 = (u - beta) / one_b
        B2 = beta * one_u / one_b
        CA = one_u / one_a
        C2 = one_u / one_b
        A2 = (beta - alpha) * CA / one_b
        AB = -alpha * CA
        CB = one_u
    elif beta < 0 or beta.is_zero():  # rotating (and the separatrix): x = u, y = q_beta
        one_b = k.one_beta
        X2 = u
        B2 = -beta * one_u / one_b
        CA = one_u / one_a
        A2 = -alpha * CA
        AB = (beta - alpha) * CA / one_b
        C2 = one_u
        CB = one_u / one_b
    else:
        return None
    return X2, B2, A2, C2, AB, CA, CB


def _value(k: Any, u: flint.arb, target: int | None = None, exact: bool = False
           ) -> tuple[flint.arb, flint.arb] | None:
    r"""Eq. :eq:`F-carlson` by ``_landen`` at the current precision, and the first-kind
    part :math:`J = \int_u^1 dx/y = 2C R_F` (``k``: the balls ``alpha, beta, one_alpha,
    one_beta, prod, k1`` of :class:`.constants.CarlsonConstants`)."""
    st = _start(k, u)
    if st is None:
        return None
    got = _landen(*st, target=target, exact=exact)
    if got is None:
        return None
    G, rhoH = got
    _, _, _, C2, _, CA, CB = st
    rho = C2.sqrt() * CA.sqrt() * CB.sqrt() / 2
    one_u = 1 - u
    Cp = (one_u / k.prod).sqrt()
    return Cp * (k.k1 * G + 2 * one_u * rhoH / rho), 2 * Cp * G


class _Mid:
    """The parameter pieces of :class:`.constants.CarlsonConstants` rebuilt from the exact
    midpoints of ``alpha``, ``beta`` and ``b`` (at the current precision)."""

    __slots__ = ("alpha", "beta", "one_alpha", "one_beta", "prod", "k1")

    def __init__(self, k: Any) -> None:
        alpha, beta, b = k.alpha.mid(), k.beta.mid(), k.b.mid()
        self.alpha, self.beta = alpha, beta
        self.one_alpha, self.one_beta = 1 - alpha, 1 - beta
        self.prod = self.one_beta * self.one_alpha
        self.k1 = 2 * (1 - b) / b


def _log2_ratio(X2: flint.arb, C2: flint.arb) -> int:
    r"""About :math:`\log_2(X^2/C^2)`, within one (0 when a midpoint is not positive)."""
    if not (X2.mid() > 0 and C2.mid() > 0):
        return 0
    (mx, ex), (mc, ec) = X2.mid().man_exp(), C2.mid().man_exp()
    return int(ex) + int(mx).bit_length() - int(ec) - int(mc).bit_length()


#: :func:`F_ball` evaluates at the midpoints of the parameters and adds a derivative bound
#: unless :math:`X^2 < 2^{-4}C^2` (``u`` near the lower end, where ball arithmetic is tight).
_MID_FROM = -4


def F_ball(k: CarlsonConstants, u: flint.arb) -> flint.arb | None:
    r""":math:`F(u)` (Eq. :eq:`F-carlson`) as a ball at the current precision, by
    ``_landen``; ``None`` when the start values are not certainly admissible (``u`` at
    1 or at the lower end; the caller then uses Carlson's route).

    Near :math:`u = 1` (:math:`C^2 \ll X^2`) the third-kind part is a difference of two terms
    of size :math:`1/X` that leaves :math:`C^2/X^3`: about :math:`\log_2(X^2/C^2)` bits cancel,
    and in ball arithmetic the radii of the inputs would be amplified as much. There the
    sequence runs on the exact midpoints :math:`\alpha_m, \beta_m, b_m, u_m` with that many
    more guard bits, and the inputs' radii are propagated by the mean value theorem with
    rigorous bounds of the partial derivatives over the box of the input balls
    (:math:`\omega > 0` on :math:`[u, 1]`):

    .. math::

        0 \le \partial_\alpha F = \int_u^1\frac{\omega}{2(x-\alpha)} \le \frac{F}{2(u-\alpha)},
        \quad 0 \le \partial_\beta F \le \frac{F}{2(u-\beta)},\quad
        |\partial_b F| = \frac{1}{b^2}\int_u^1\frac{dx}{y} \le \frac{F}{b(1-b)},\quad
        \partial_u F = -\omega(u),

    so :math:`|F - F_m| \le M\rho + r_u\sup\omega` with
    :math:`\rho = \frac{r_\alpha}{2(u-\alpha)} + \frac{r_\beta}{2(u-\beta)} + \frac{r_b}{b(1-b)}`
    and :math:`M = \sup F \le (F_m + r_u\sup\omega)/(1-\rho)` over the box.
    """
    prec = flint.ctx.prec
    guard = _guard(prec)
    with working_prec(64):  # the choice, and the error bounds, in 64-bit ball arithmetic
        lower = k.beta if k.beta > 0 else arb(0)
        lr = _log2_ratio(u - lower, 1 - u)  # X^2 / C^2 = (u - max(0, beta)) / (1 - u)
        if lr >= _MID_FROM:
            rho = k.alpha.rad() / (2 * (u - k.alpha)) + k.beta.rad() / (2 * (u - k.beta))
            w = density_ball(k, u)  # omega(u) over the box; 1/y = omega b / (1 - b u)
            if not (rho < arb("0.5") and w.is_finite() and k.b < 1):
                return None
            rho, E_u = rho.upper(), (u.rad() * w).upper()
            E_uJ = (u.rad() * w * k.b / (1 - k.b * u)).upper()
            b_lo2 = k.b.lower() ** 2
    if lr < _MID_FROM:
        with working_prec(prec + guard):
            got = _value(k, u, prec + 8)
        return got[0] if got is not None and got[0].is_finite() else None
    with working_prec(prec + guard + max(lr, 0) + 8):
        got = _value(_Mid(k), u.mid(), prec + 8, exact=True)
        if got is None or not (got[0].is_finite() and got[1].is_finite()):
            return None
        Fm, Jm = got
        with working_prec(64):
            J_sup = (Jm.upper() + E_uJ) / (1 - rho)
            E_b = k.b.rad() * J_sup / b_lo2
            M = (Fm.upper() + E_b + E_u) / (1 - rho)
            err = (M * rho + E_b + E_u).upper()
        return Fm + arb(0, err)

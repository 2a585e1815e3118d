r"""The Laurent series of :math:`k(\beta) = \operatorname{Res}_{x=0}\omega` (Sup. Sec. III).

On the annulus :math:`|\beta| < |x| < \min(1, |\alpha|)` the form of Eq. (3) reads
:math:`\omega = \frac1b\frac{(1-bx)\,dx}{x\sqrt{1-\beta/x}\sqrt{(1-x)(x-\alpha)}}`, so

.. math:: k(\beta) = \frac{1}{2\pi i}\int_\delta\omega
          = \sum_{n\ge0}\binom{2n}{n}\Bigl(\frac\beta4\Bigr)^n g_n ,

where :math:`g_n` is the coefficient of :math:`x^n` in
:math:`(1-bx)/(b\sqrt{(1-x)(x-\alpha)})` (branch positive at 0). :func:`k_series_coefficients`
gives the coefficients exactly (sympy), :func:`k_series` the partial sum at a given precision.

Examples
--------
>>> k_series_coefficients(2)
[1/(sqrt(a)*sqrt(b)), -sqrt(b)/(2*sqrt(a)) + 1/(4*sqrt(a)*sqrt(b)) - sqrt(b)/(4*a**(3/2))]

The racket (a, b, c) = (12.54, 0.06, 0.001), 30 terms; the leading term is
:math:`1/\sqrt{ab} = 1.1529...`:

>>> mpmath.nstr(k_series("12.54", "0.06", "1e-3", 30, dps=20), 20)
'1.1486941086406094895'
"""

from __future__ import annotations

from typing import Any

import mpmath
import sympy as sp

from riemann_tre.core.precision import working_dps
from riemann_tre.symbolic.curve import a, b

__all__ = ["central_binomial", "g_coefficients", "k_series", "k_series_coefficients"]


def central_binomial(n: int) -> sp.Rational:
    r""":math:`\binom{2n}{n}/4^n`, the coefficient of :math:`z^n` in :math:`(1-z)^{-1/2}`.

    >>> [central_binomial(n) for n in range(4)]
    [1, 1/2, 3/8, 5/16]
    """
    return sp.Rational(sp.binomial(2 * n, n), 4**n)


def g_coefficients(n_terms: int) -> list[sp.Expr]:
    r"""Coefficients :math:`g_n` of :math:`x^n` in :math:`(1-bx)/(b\sqrt{(1-x)(x-\alpha)})`.

    Uses :math:`\sqrt{(1-x)(x-\alpha)}=\sqrt{a/b}\sqrt{1-x}\sqrt{1+bx/a}` (positive at 0):
    :math:`g_n=(e_n-b\,e_{n-1})/\sqrt{ab}`, :math:`e_n=\sum_k C_{n-k}C_k(-b/a)^k` with
    :math:`C_k` = :func:`central_binomial`.

    >>> g_coefficients(1)
    [1/(sqrt(a)*sqrt(b))]
    """
    e = [
        sp.Add(*[central_binomial(n - k) * central_binomial(k) * (-b / a) ** k
                 for k in range(n + 1)])
        for n in range(n_terms)
    ]
    return [sp.expand((e[n] - (b * e[n - 1] if n else 0)) / sp.sqrt(a * b)) for n in range(n_terms)]


def k_series_coefficients(n_terms: int) -> list[sp.Expr]:
    r"""Exact coefficients of :math:`\beta^n` in :math:`k(\beta)=\operatorname{Res}_{x=0}\omega`.

    Parameters
    ----------
    n_terms : int
        Number of coefficients (``n = 0 .. n_terms-1``).

    Returns
    -------
    list of sympy.Expr
        ``[binom(2n,n)/4**n * g_n(a, b) for n in range(n_terms)]`` in the symbols ``a, b``
        (positive) of :mod:`riemann_tre.symbolic.curve`.

    Raises
    ------
    ValueError
        If ``n_terms < 0``.
    """
    if n_terms < 0:
        raise ValueError("n_terms must be >= 0")
    g = g_coefficients(n_terms)
    return [sp.expand(central_binomial(n) * g[n]) for n in range(n_terms)]


def k_series(a: Any, b: Any, c: Any, n_terms: int, dps: int = 30) -> mpmath.mpf:
    r"""Partial sum :math:`\sum_{n<N}\binom{2n}{n}(\beta/4)^n g_n` at ``dps`` digits.

    Parameters
    ----------
    a, b, c : number or str
        Body parameters (``a > 0``, ``0 < b < 1``, ``-b < c < a``); strings are parsed by
        mpmath at the working precision.
    n_terms : int
        Number of terms :math:`N`.
    dps : int
        Decimal digits of the arithmetic (inside :func:`~riemann_tre.core.precision.working_dps`
        with 15 guard digits; the global precision is not touched).

    Returns
    -------
    mpmath.mpf
        The partial sum, rounded to ``dps`` digits. It is a truncation, not a certified value:
        the series converges geometrically for :math:`|\beta|<\min(1,|\alpha|)` and the
        neglected tail is not bounded here.

    Raises
    ------
    ValueError
        If :math:`|\beta|\ge\min(1,|\alpha|)` (no annulus / divergent series).
    """
    with working_dps(dps, guard=15):
        A, B, C = mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(c)
        bet = -C / B
        alp = -A / B
        if not abs(bet) < min(mpmath.mpf(1), abs(alp)):
            raise ValueError("k-series needs |beta| < min(1, |alpha|)")
        cen = [mpmath.mpf(1)]
        for j in range(1, n_terms + 1):
            cen.append(cen[-1] * (2 * j - 1) / (2 * j))
        ratio = -B / A
        pw = [mpmath.mpf(1)]
        for _ in range(1, n_terms + 1):
            pw.append(pw[-1] * ratio)
        e = [mpmath.fsum(cen[n - k] * cen[k] * pw[k] for k in range(n + 1)) for n in range(n_terms)]
        norm = 1 / mpmath.sqrt(A * B)
        total = mpmath.mpf(0)
        bpow = mpmath.mpf(1)
        for n in range(n_terms):
            g_n = (e[n] - (B * e[n - 1] if n else 0)) * norm
            total += cen[n] * bpow * g_n
            bpow *= bet  # cen[n] = binom(2n,n)/4**n already holds the 4**-n
    with working_dps(dps, guard=0):
        return +total



r"""Residues of :math:`\omega`: at the pole :math:`x = 0` of the separatrix and at infinity.

On the separatrix :math:`c = 0` the branch points :math:`\beta` and :math:`0` merge and
:math:`\omega = \frac{1}{b}\frac{(1-bx)\,dx}{x\sqrt{(1-x)(x-\alpha)}}` has simple poles over
:math:`x = 0`, with residues :math:`\pm 1/\sqrt{ab}` on the two sheets (main text, after Fig. 3).

Over :math:`x = \infty` (not a branch point, :math:`\deg P = 4`) there are two points,
:math:`y \approx \varepsilon\, i x^2` with :math:`\varepsilon = \pm 1`, where
:math:`\omega \approx \frac{-b x}{b\,\varepsilon i x^2}dx = \frac{i\varepsilon}{x}dx`, so
:math:`\operatorname{Res}_{\infty_\varepsilon}\omega = -i\varepsilon` (for every ``a, b, c``).
A circle :math:`|x| = R` enclosing all branch points, started on the upper sheet at
:math:`x = iR`, goes once round :math:`\infty_{-}` (the upper sheet has
:math:`Y \approx -i x^2` in the upper half plane) and
:math:`\oint_{|x|=R}\omega = -2\pi i\,\operatorname{Res}_{\infty_-}\omega`.

Examples
--------
On the separatrix of the racket the numeric residue at 0 is :math:`1/\sqrt{ab}` with
:math:`ab = 0.7524`, and the residue at infinity is :math:`i` whatever ``c``:

>>> import mpmath
>>> from riemann_tre.geometry.params import Parameters
>>> r = residue_at_pole(Parameters("12.54", "0.06", "0"), dps=20)
>>> print(mpmath.nstr(r.value.real, 20), residue_at_pole_exact())
1.1528574397767910928 1/(sqrt(a)*sqrt(b))
>>> from riemann_tre.core.precision import working_dps
>>> with working_dps(20):
...     print(mpmath.nstr(1 / mpmath.sqrt(mpmath.mpf("0.7524")), 20))
1.1528574397767910928
>>> r = residue_at_infinity(Parameters("12.54", "0.06", "0.001"), -1, dps=20)
>>> print(mpmath.nstr(r.value.imag, 15), bool(abs(r.value - 1j) <= r.error))
1.0 True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mpmath

from riemann_tre.core.display import html_table, number, with_error
from riemann_tre.core.errors import DomainError
from riemann_tre.core.precision import resolve_dps, working_dps
from riemann_tre.core.result import Result, with_relative
from riemann_tre.geometry.curve import LOWER, UPPER
from riemann_tre.geometry.params import Parameters
from riemann_tre.geometry.paths import Circle
from riemann_tre.integrals.quadrature import integrate, omega


def residue_at_pole_exact() -> Any:
    """The residue at ``x = 0`` for ``c = 0`` on the upper sheet, by sympy: ``1/sqrt(a b)``."""
    import sympy as sp

    x = sp.Symbol("x")
    a, b = sp.symbols("a b", positive=True)
    alpha = -a / b
    # upper sheet: y = x sqrt((1 - x)(x - alpha)) with the root positive at x = 0
    density = (1 - b * x) / (b * x * sp.sqrt((1 - x) * (x - alpha)))
    return sp.simplify(sp.residue(density, x, 0))


def residue_at_pole(p: Parameters, sheet: int = UPPER, *, dps: int | None = None) -> Result:
    r"""Numeric residue at the pole ``x = 0`` (``c = 0`` only): :math:`\frac{1}{2\pi i}\oint`
    over a small circle, by the periodic trapezoidal rule."""
    if p.regime != "separatrix":
        raise DomainError(
            f"x = 0 is a pole of omega only on the separatrix c = 0 (got c = {p.c_in})"
        )
    dps = resolve_dps(dps)
    from riemann_tre.integrals.periods import circle_period_trapezoid

    with working_dps(dps):
        radius = min(mpmath.mpf(1), abs(p.alpha)) / 2
    r = circle_period_trapezoid(p, radius, dps=dps)
    with working_dps(dps):
        v = sheet * r.value / (2j * mpmath.pi)
        return Result(v, r.error / (2 * mpmath.pi), dps, "circle integral / 2 pi i", False)


def residue_at_infinity_exact(branch: int) -> complex:
    r""":math:`\operatorname{Res}_{\infty_\varepsilon}\omega = -i\varepsilon` (module docstring)."""
    if branch not in (1, -1):
        raise ValueError("branch must be +1 (y ~ +i x^2) or -1 (y ~ -i x^2)")
    return -1j * branch


def residue_at_infinity(p: Parameters, branch: int, *, dps: int | None = None) -> Result:
    r"""Numeric residue at :math:`\infty_\varepsilon` (``branch`` = :math:`\varepsilon`):
    :math:`-\frac{1}{2\pi i}\oint_{|x|=R}\omega` on a circle enclosing every branch point,
    started at :math:`x = iR` on the sheet where :math:`y \approx \varepsilon i x^2`."""
    if branch not in (1, -1):
        raise ValueError("branch must be +1 (y ~ +i x^2) or -1 (y ~ -i x^2)")
    dps = resolve_dps(dps)
    with working_dps(dps):
        R = 2 * max(mpmath.mpf(1), abs(p.alpha))
    sheet = UPPER if branch == -1 else LOWER
    r = integrate(p, omega(p), Circle(0, R, start="0.25"), sheet, dps=dps)
    with working_dps(dps):
        v = -r.value / (2j * mpmath.pi)
        return Result(v, r.error / (2 * mpmath.pi), dps, "big circle / (-2 pi i)", False)


@dataclass(frozen=True)
class ResidueSum:
    r"""The residues of omega (``"inf+"``, ``"inf-"``, and ``"0+"``, ``"0-"`` on the
    separatrix), their sum (0 by the residue theorem) and the sum of their errors; a notebook
    shows them as a table (``_repr_html_``).

    Examples
    --------
    On the separatrix of the racket, the residues at :math:`\infty_\pm` are :math:`\mp i` and
    those over 0 are :math:`\pm 1/\sqrt{ab} = \pm 1/\sqrt{0.7524}` (module docstring):

    >>> r = residue_sum(Parameters("12.54", "0.06", "0"), dps=20)
    >>> for k, v in r.residues.items():
    ...     print(k, mpmath.nstr(mpmath.chop(v.value, 1e-18), 15))
    inf+ (0.0 - 1.0j)
    inf- (0.0 + 1.0j)
    0+ 1.15285743977679
    0- -1.15285743977679
    >>> bool(abs(r.sum) <= r.error), "Res at 0+" in r._repr_html_()
    (True, True)
    """

    residues: dict[str, Result]
    sum: Any
    error: Any

    def _repr_html_(self) -> str:
        rows: list[tuple[str, Any]] = [(f"Res at {k}", number(r, r.dps))
                                       for k, r in self.residues.items()]
        rows.append(("sum", with_error(self.sum, self.error, 3)))
        return html_table(rows, caption="residues of \u03c9")


def residue_sum(p: Parameters, *, dps: int | None = None) -> ResidueSum:
    """All residues of omega on the surface (numeric) and their sum, which must vanish."""
    res = {"inf+": residue_at_infinity(p, 1, dps=dps), "inf-": residue_at_infinity(p, -1, dps=dps)}
    if p.regime == "separatrix":
        res["0+"] = residue_at_pole(p, UPPER, dps=dps)
        res["0-"] = residue_at_pole(p, LOWER, dps=dps)
    with working_dps(resolve_dps(dps)):
        total = mpmath.fsum(r.value for r in res.values())
        # the residues' errors and the rounding of the sum at this precision (dps + guard
        # digits; bounded by the sum of the terms' sizes, whatever fsum's order)
        err = with_relative(mpmath.fsum(r.error for r in res.values()),
                            mpmath.fsum(abs(r.value) for r in res.values()), resolve_dps(dps) + 8)
    return ResidueSum(res, total, err)

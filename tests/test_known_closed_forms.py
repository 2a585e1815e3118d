r"""Known answers in closed form on the separatrix :math:`c = 0`.

At :math:`c = 0` (:math:`\beta = 0`) the curve degenerates and :math:`\omega` is elementary:
with :math:`A = a/b` (:math:`\alpha = -A`) and :math:`Q(x) = (1-x)(x+A) = A + (1-A)x - x^2`,

.. math::

    \omega = \Big(\frac1b\,\frac{1}{x\sqrt Q} - \frac{1}{\sqrt Q}\Big)dx,

and the two standard integrals (e.g. Gradshteyn-Ryzhik 2.266 and 2.261; the discriminant is
:math:`(1-A)^2 + 4A = (1+A)^2`)

.. math::

    \int_u^1\frac{dx}{x\sqrt Q} = \frac{1}{\sqrt A}\Big[\ln\frac{2A + (1-A)u + 2\sqrt{A\,Q(u)}}{u}
        - \ln(1+A)\Big],\qquad
    \int_u^1\frac{dx}{\sqrt Q} = \frac\pi2 - \arcsin\frac{2u - 1 + A}{1 + A}

give :math:`F(u) = \int_u^1\omega` (Eqs. 2-3) in closed form. Since
:math:`\sqrt{ab}/(b\sqrt A) = 1`, the limit
:math:`h(0^+) = \lim_{u\to0}[\sqrt{ab}F(u) + \ln u]` (Sup. Sec. III and IV, the constant
:math:`h_0` of the Dzhanibekov asymptote) is

.. math::

    h_0 = \ln\frac{4a}{a+b} - 2\sqrt{ab}\,\arctan\sqrt{b/a},

(:math:`\frac\pi2 + \arcsin\frac{1-A}{1+A} = 2\arctan\sqrt{b/a}`), which tends to
:math:`2\ln 2` as :math:`b \to 0`. And the half period over the closed gap is the residue
value :math:`S = \pi/\sqrt{ab}`. The closed forms are evaluated with mpmath's elementary
functions only; the library's values come from Carlson/Arb (:math:`F`, :math:`S`), tanh-sinh
quadrature (:func:`~riemann_tre.hfunction.h.h_limit_zero`) and the tiny-:math:`u` expansion
(:func:`~riemann_tre.effects.dzhanibekov.h0`).
"""

from __future__ import annotations

import mpmath
import pytest
from helpers import agree

from riemann_tre import Parameters
from riemann_tre.effects.dzhanibekov import h0
from riemann_tre.hfunction.h import h_limit_zero
from riemann_tre.integrals.carlson import F, gap_half_period

AB = [("12.54", "0.06"), ("2.92", "0.097"), ("100", "0.5"), ("0.04", "0.5"), ("10", "0.99")]


def _F_separatrix(a: str, b: str, u: str) -> mpmath.mpf:
    """F(u) at c = 0 from the elementary integrals of the module docstring."""
    a_, b_, u_ = mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(u)
    A = a_ / b_
    Q = (1 - u_) * (u_ + A)
    i1 = (mpmath.log((2 * A + (1 - A) * u_ + 2 * mpmath.sqrt(A * Q)) / u_)
          - mpmath.log(1 + A)) / mpmath.sqrt(A)
    i2 = mpmath.pi / 2 - mpmath.asin((2 * u_ - 1 + A) / (1 + A))
    return i1 / b_ - i2


def _h0(a: str, b: str) -> mpmath.mpf:
    a_, b_ = mpmath.mpf(a), mpmath.mpf(b)
    return mpmath.log(4 * a_ / (a_ + b_)) - 2 * mpmath.sqrt(a_ * b_) * mpmath.atan(
        mpmath.sqrt(b_ / a_))


@pytest.mark.parametrize("ab", AB, ids=lambda v: "-".join(v))
@pytest.mark.parametrize("u", ["1e-12", "0.01", "0.3", "0.9", "0.999"])
def test_F_on_the_separatrix_in_closed_form(ab, u):
    with mpmath.workdps(70):
        expected = _F_separatrix(*ab, u)
        got = F(Parameters(*ab, 0), u, dps=50)
        assert agree(got.value, expected, 50)
        assert abs(got.value - expected) <= got.error + mpmath.mpf(10) ** -65 * expected


@pytest.mark.parametrize("ab", AB, ids=lambda v: "-".join(v))
def test_h0_in_closed_form(ab):
    """The Dzhanibekov constant h0 (Carlson at tiny u, corrected) and h(0+) = h2(0) (quadrature)
    against ln(4a/(a+b)) - 2 sqrt(ab) arctan sqrt(b/a)."""
    with mpmath.workdps(50):
        expected = _h0(*ab)
        r = h0(*ab, dps=30)
        assert agree(r.value, expected, 29)
        assert abs(r.value - expected) <= r.error + mpmath.mpf(10) ** -40
        assert agree(h_limit_zero(Parameters(*ab, 0), dps=30).value, expected, 29)


def test_h0_tends_to_2ln2():
    """The paper's constant 2 ln 2 is the b -> 0 limit: from the closed form,
    ln(4a/(a+b)) = 2 ln 2 - b/a + O(b^2) and 2 sqrt(ab) arctan sqrt(b/a) = 2b + O(b^2), so
    h0 = 2 ln 2 - b (2 + 1/a) + O(b^2); checked on the library at b = 1e-6."""
    a, b = "12.54", "1e-6"
    with mpmath.workdps(40):
        r = h0(a, b, dps=30).value
        first = 2 * mpmath.log(2) - mpmath.mpf(b) * (2 + 1 / mpmath.mpf(a))
        assert abs(r - first) < 1e-11
        assert agree(r, _h0(a, b), 29)


@pytest.mark.parametrize("ab", AB, ids=lambda v: "-".join(v))
def test_gap_half_period_at_the_separatrix_is_the_residue_value(ab):
    """S = pi/sqrt(ab) at c = 0 (the gap closes on the pole x = 0, residue 1/sqrt(ab))."""
    with mpmath.workdps(60):
        s = gap_half_period(Parameters(*ab, 0), dps=50)
        assert agree(s.value, mpmath.pi / mpmath.sqrt(mpmath.mpf(ab[0]) * mpmath.mpf(ab[1])), 50)

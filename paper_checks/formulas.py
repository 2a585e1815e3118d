r"""The paper's formulas as printed, evaluated rigorously, for the claims, the CLI plug-ins and
the figure recipes.

These are statements of the paper, not library mathematics (``riemann_tre`` never imports
them; a test keeps their names out of it):

* :func:`paper_bounds` (:class:`PaperBounds`): Theorem 1 and Proposition 1 as printed,
  evaluated at a solution of :func:`riemann_tre.effects.tre.twist_defect` (shown by
  ``riemann-tre twist``, drawn over Fig. 8);
* :func:`flip_approximation`: Sup. Eq. (phiapp) for the Dzhanibekov precession (shown by
  ``riemann-tre flip``, drawn in the Dzhanibekov figure);
* :func:`monster_approximation`: Sup. Eqs. (epsi1), (epsi2) for the Monster flip (shown by
  ``riemann-tre monster``, drawn in Figs. 9 and 10), and :func:`ab_bound_below`, the bound on
  :math:`ab` of Sup. Sec. V;
* :func:`theorem_c`, the family of :math:`c` inside the hypothesis of Theorem 1 /
  Proposition 1, and :func:`paper_kernel_bound`, the intermediate bound printed in Sup.
  Sec. III (false for :math:`c < 0`), for :mod:`paper_checks.claims_hbounds`.

The plug-ins that put them next to the library's solutions are in :mod:`paper_checks.cli`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import flint
import mpmath

from riemann_tre.core.errors import DomainError, ParameterError
from riemann_tre.core.numbers import arb_to_mpf, ball_result, to_arb
from riemann_tre.core.precision import resolve_dps, working_dps, working_prec
from riemann_tre.core.result import Result
from riemann_tre.effects.annotations import Check
from riemann_tre.geometry.params import Parameters, to_mpf
from riemann_tre.hfunction.h import exact
from riemann_tre.integrals.carlson import carlson_constants, params_arb
from riemann_tre.integrals.kernel import M_arb

__all__ = ["BOUND_NAMES", "FLIP_FORMULA", "MONSTER_FORMULAS", "Bound", "PaperBounds",
           "ab_bound_below", "bounds_at", "flip_approximation", "monster_approximation",
           "paper_bounds", "paper_kernel_bound", "theorem_c"]


def theorem_c(b: Any, u0: Any = Fraction(1, 2), factor: Any = Fraction(1, 10),
              sign: int = -1) -> Callable[[Any], Any]:
    r"""The family :math:`c(ab) = \mathrm{sign}\cdot\mathrm{factor}\cdot b\,
    e^{-2\pi\sqrt{ab} - M(u_0)}` inside the hypothesis :math:`|c| < b e^{-2\pi\sqrt{ab}-M(u_0)}`
    of Theorem 1 / Proposition 1 (``factor < 1``).

    The returned callable takes :math:`ab` and returns ``c`` as an exact ``Fraction`` (the
    binary value of a 40-digit evaluation), so that every later computation sees the same ``c``.

    Examples
    --------
    >>> c = theorem_c("0.06")(Fraction("0.7524"))
    >>> float(c)
    -5.327100765448386e-07
    """
    from riemann_tre.hfunction.bounds import M  # (numpy: kept off the CLI plug-ins' path)

    if sign not in (-1, 1):
        raise ParameterError("sign must be -1 or 1")
    Mu0 = M(u0, dps=40).value

    def c_of_ab(ab: Any) -> Any:
        with working_dps(40):
            ab_m, b_m = to_mpf(ab, "ab"), to_mpf(b, "b")
            c = sign * to_mpf(factor) * b_m * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(ab_m) - Mu0)
            return exact(c)

    return c_of_ab


def paper_kernel_bound(p: Parameters, *, dps: int | None = None) -> Result:
    r"""The paper's intermediate bound
    :math:`2\ln\frac{1+\sqrt{1+|\beta|}}{1+\sqrt{1-|\beta|}}` on :math:`|\int_u^1 d|`
    (Sup. Sec. III, before :math:`\le 2\ln(1+\sqrt2)`), as printed.

    For :math:`c < 0` it is :math:`O(\beta)` while :math:`\int_\beta^1 d = 2\ln(1+\sqrt{1-\beta})
    \to 2\ln 2`: this intermediate inequality is false (the final :math:`2\ln(1+\sqrt2)` is true).

    Examples
    --------
    >>> mpmath.nstr(paper_kernel_bound(Parameters("12.54", "0.06", "-0.001"), dps=15).value, 15)
    '0.0166676312994523'
    """
    dps = resolve_dps(dps)
    with working_dps(dps):
        a, b, c = params_arb(p)
        ab = abs(c / b)
        if ab > 1:
            raise DomainError("|beta| > 1")
        ball = 2 * ((1 + (1 + ab).sqrt()) / (1 + (1 - ab).sqrt())).log()
        return ball_result(ball, dps, "closed-form")


# --- Theorem 1 and Proposition 1 as printed (main text) --------------------------------------
#: One inequality of the paper evaluated at a solution (the library's
#: :class:`riemann_tre.effects.annotations.Check`: ``statement``, ``holds``, ``value``,
#: ``bound``).
Bound = Check

#: The bounds of :class:`PaperBounds`, in the order of the paper.
BOUND_NAMES = ("theorem1_hypothesis", "theorem1_lower", "theorem1_upper",
               "proposition1_hypothesis", "proposition1_lower", "proposition1_upper",
               "proposition1_interval")


@dataclass(frozen=True)
class PaperBounds(Mapping[str, Check]):
    """The bounds of Theorem 1 and Proposition 1 at a solution, by name (also a read-only
    mapping ``name -> Bound`` in the order of the paper, :data:`BOUND_NAMES`)."""

    theorem1_hypothesis: Check
    theorem1_lower: Check
    theorem1_upper: Check
    proposition1_hypothesis: Check
    proposition1_lower: Check
    proposition1_upper: Check
    proposition1_interval: Check

    def __getitem__(self, name: str) -> Check:
        if name not in BOUND_NAMES:
            raise KeyError(name)
        bound: Check = getattr(self, name)
        return bound

    def __iter__(self) -> Iterator[str]:
        return iter(BOUND_NAMES)

    def __len__(self) -> int:
        return len(BOUND_NAMES)


def paper_bounds(p: Parameters, u: Any, eps: Any, u0: Any = "0.5", *,
                 dps: int | None = None) -> PaperBounds:
    r"""Each bound of Theorem 1 and Proposition 1, as printed, evaluated at a solution
    :math:`(u_S, \epsilon_S)` = ``(u, eps)``:

    * Theorem 1: :math:`\arcsin\sqrt{|c/b|} < \epsilon_S < \arcsin\exp(-\pi\sqrt{ab} - m/2)`,
      under :math:`|c| < b\exp(-2\pi\sqrt{ab} - m)`, :math:`m = M(1/2)`;
    * Proposition 1: :math:`|c/b| < u_S < \exp(-2\pi\sqrt{ab} + M(u_0))` under
      :math:`|c| < b\exp(-2\pi\sqrt{ab} - M(u_0))`, and :math:`u_S \in (|c/b|, u_0)`.

    The bounds are evaluated in Arb at ``dps`` digits (default: the current mpmath precision;
    each transcendental once) and returned as mpmath numbers rounded from the ball midpoints;
    the comparisons are made between those numbers.

    Examples
    --------
    >>> from riemann_tre.effects.tre import twist_defect
    >>> p = Parameters("12.54", "0.06", "-1e-12")
    >>> s = twist_defect(p, dps=15)
    >>> bd = paper_bounds(p, s.u.value, s.epsilon.value, dps=15)
    >>> bd.theorem1_upper.holds, bd["proposition1_upper"].holds  # Theorem 1 as printed fails
    (False, True)
    >>> mpmath.nstr(bd.theorem1_upper.bound, 6)
    '0.00942272'
    """
    if dps is not None:
        with working_dps(resolve_dps(dps)):
            return paper_bounds(p, u, eps, u0)
    u, eps = mpmath.mpmathify(u), mpmath.mpmathify(eps)
    with working_prec(mpmath.mp.prec):
        k = carlson_constants(p)
        pi = flint.arb.pi()
        sab = (k.a * k.b).sqrt()
        absc = abs(k.c)
        absc_b = absc / k.b
        m_half = M_arb("0.5")
        Mu0 = m_half if isinstance(u0, str) and u0 == "0.5" else M_arb(u0)
        two_pi_sab = -2 * pi * sab
        vals = [absc, absc_b,
                ((-pi * sab - m_half / 2).exp()).asin(),  # theorem 1, upper
                # theorem 1, lower: arcsin sqrt|c/b|, capped at pi/2 when |beta| >= 1
                (absc_b.sqrt().asin() if absc_b < 1 else pi / 2),
                k.b * (two_pi_sab - m_half).exp(),  # theorem 1, hypothesis
                k.b * (two_pi_sab - Mu0).exp(),  # proposition 1, hypothesis
                (two_pi_sab + Mu0).exp(),  # proposition 1, upper
                to_arb(u0)]
        absc, absc_b, th1_upper, th1_lower, th1_bound, prop_bound, prop_upper, u0_m = (
            arb_to_mpf(v)[0] for v in vals)
    return PaperBounds(
        Bound("|c| < b exp(-2 pi sqrt(ab) - m)", absc < th1_bound, absc, th1_bound),
        Bound("arcsin sqrt|c/b| < eps_S", th1_lower < eps, eps, th1_lower),
        Bound("eps_S < arcsin exp(-pi sqrt(ab) - m/2)", eps < th1_upper, eps, th1_upper),
        Bound("|c| < b exp(-2 pi sqrt(ab) - M(u0))", absc < prop_bound, absc, prop_bound),
        Bound("|c/b| < u_S", absc_b < u, u, absc_b),
        Bound("u_S < exp(-2 pi sqrt(ab) + M(u0))", u < prop_upper, u, prop_upper),
        Bound("u_S in (|c/b|, u0)", absc_b < u < u0_m, u, u0_m),
    )


def bounds_at(sol: Any, u0: Any = "0.5") -> PaperBounds:
    r""":func:`paper_bounds` at a :class:`~riemann_tre.effects.tre.TwistSolution`, at the digits
    of its :math:`\epsilon_S`.

    >>> from riemann_tre.effects.tre import twist_defect
    >>> bounds_at(twist_defect(Parameters("20", "0.5", "-1e-12"), dps=20)).theorem1_lower.holds
    True
    """
    return paper_bounds(sol.params, sol.u.value, sol.epsilon.value, u0, dps=sol.epsilon.dps)


# --- the approximations of Sup. Secs. IV-VI ---------------------------------------------------
#: The formula of :func:`flip_approximation` in words (the ``approx_formula`` of
#: ``riemann-tre flip``).
FLIP_FORMULA = "(ln(4b/c) + 2 ln 2)/sqrt(ab) (Sup. Sec. IV and VI)"


def flip_approximation(p: Parameters, *, dps: int | None = None) -> Result:
    r"""The Dzhanibekov precession as the paper approximates it (Sup. Sec. IV and VI, Eq.
    phiapp), :math:`\Delta\phi \simeq \frac{1}{\sqrt{ab}}[\ln(4b/c) + 2\ln 2]`, in Arb from the
    exact ``a, b, c`` (``c > 0``).

    It replaces the constant :math:`h_0` of the exact asymptote
    (:func:`riemann_tre.effects.dzhanibekov.log_constant`) by its value :math:`2\ln 2` at
    :math:`b \to 0`.

    >>> print(flip_approximation(Parameters("2.92", "0.097", "1e-8"), dps=12))
    35.4380307352 (+/- 4.08e-21, closed form, arb)
    """
    dps = resolve_dps(dps)
    with working_dps(dps):
        a, b, c = p.arb()
        v = ((4 * b / c).log() + 2 * flint.arb(2).log()) / (a * b).sqrt()
        return ball_result(v, dps, "closed form, arb")


#: The approximations of the Monster flip by region of :func:`monster_approximation`: the
#: formula in words (``approx_formula`` of ``riemann-tre monster``) and in TeX (Figs. 9, 10).
MONSTER_FORMULAS = {
    "u < |beta|": ("pi sqrt(ac) (Sup. Eq. epsi1)", r"$\pi\sqrt{ac}$"),
    "u > |beta|": ("sqrt(|beta|)/2 exp(pi sqrt(ab))", r"$\sqrt{|\beta|}\,e^{\pi\sqrt{ab}}/2$"),
}


def monster_approximation(p: Parameters, region: str, *, dps: int | None = None) -> Result:
    r"""The twist of the Monster flip as the paper approximates it in ``region`` (that of the
    solution, :attr:`riemann_tre.effects.monster.MonsterSolution.region`), in Arb from the
    exact ``a, b, c``:

    * ``"u < |beta|"``: :math:`\epsilon \simeq \pi\sqrt{ac}` (Sup. Eq. epsi1, ``c > 0``);
    * ``"u > |beta|"``: :math:`\epsilon \simeq \frac{\sqrt{|\beta|}}{2}e^{\pi\sqrt{ab}}`
      (Sup. Eq. epsi2).

    >>> print(monster_approximation(Parameters("8.82", "0.078", "1e-6"), "u > |beta|", dps=12))
    0.0242427684981 (+/- 5.12e-24, closed form, arb)
    >>> print(monster_approximation(Parameters("12.65", "0.0012", "1e-5"), "u < |beta|", dps=12))
    0.0353341896290 (+/- 2.36e-24, closed form, arb)
    """
    if region not in MONSTER_FORMULAS:
        raise ParameterError(f"unknown region {region!r}; allowed: {', '.join(MONSTER_FORMULAS)}")
    dps = resolve_dps(dps)
    with working_dps(dps):
        a, b, c = p.arb()
        if region == "u < |beta|":
            v = flint.arb.pi() * (a * c).sqrt()
        else:
            v = abs(c / b).sqrt() / 2 * (flint.arb.pi() * (a * b).sqrt()).exp()
        return ball_result(v, dps, "closed form, arb")


def ab_bound_below(*, dps: int | None = None) -> Result:
    r"""The printed constraint of Sup. Sec. V for the region :math:`u < |\beta|`:
    :math:`ab \le [\ln(1 + \sqrt 2)/\pi]^2 \approx 0.0787` (rigorous, Arb).

    >>> print(ab_bound_below(dps=10))   # "of the order of 0.079"
    0.07870826107 (+/- 7.05e-22, closed form, arb)
    """
    dps = resolve_dps(dps)
    with working_dps(dps):
        v = ((1 + flint.arb(2).sqrt()).log() / flint.arb.pi()) ** 2
        return ball_result(v, dps, "closed form, arb")

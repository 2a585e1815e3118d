r"""The front door: :class:`~riemann_tre.api.surface.Surface`, the Riemann surface of
:math:`\omega` for one ``(a, b, c)``.

.. math::

    \omega = \frac{1}{b}\,\frac{1 - b x}{\sqrt{x(x-\beta)(1-x)(x-\alpha)}}\,dx, \qquad
    \alpha = -a/b,\quad \beta = -c/b \qquad\text{(Eq. 4)}.

A :class:`Surface` is a thin object over the functions of the library: each method calls one
public function (named in its docstring) with the surface's
:class:`~riemann_tre.geometry.params.Parameters` and returns what it returns -- a
:class:`~riemann_tre.core.result.Result` or a named dataclass, all of which show themselves
in Jupyter (``_repr_html_``; the surface and its cycles also as the picture of Fig. 3,
``_repr_png_``). The parameters are kept exactly as given: ``Surface("12.54", "0.06",
"-1e-3")`` means 12.54 at every precision, and the branch points are exact rationals.

Examples
--------
>>> import mpmath
>>> s = Surface("12.54", "0.06", "-1e-3")
>>> s
Surface('12.54', '0.06', '-1e-3')
>>> s.regime, s.alpha, s.beta
('oscillating', Fraction(-209, 1), Fraction(1, 60))
>>> r = s.F("0.3", dps=20)
>>> print(mpmath.nstr(r.value, 20), r.rigorous)
2.7075141973906628493 True

The period over :math:`\delta` by the closed form :math:`2iS` (rigorous) and by tanh-sinh
along the circle :math:`|x| = 0.129` on the upper sheet:

>>> delta = s.cycle("delta")
>>> delta.radius, delta.closed()
('0.129', True)
>>> print(mpmath.nstr(s.period("delta", dps=20).value, 20))
(0.0 + 7.2702950449629282756j)
>>> print(mpmath.nstr(s.period(delta, dps=20).value.imag, 20))
7.2702950449629282756
"""

from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING, Any, Literal, NamedTuple

import mpmath

from riemann_tre.api.cycles import Cycle
from riemann_tre.api.display import Picture, png_of
from riemann_tre.api.results import (
    Agreement,
    Continuation,
    Flip,
    HBound,
    MonsterFlip,
    Period,
    PeriodBasis,
    Residue,
    Twist,
    turns_of,
)
from riemann_tre.core.display import html_table, number
from riemann_tre.core.errors import DomainError, ParameterError
from riemann_tre.core.precision import working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.curve import UPPER
from riemann_tre.geometry.cycles import Chain
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals import carlson as _carlson  # loaded with the cycles anyway
from riemann_tre.mechanics.body import exact

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from riemann_tre.certify.certificate import Certificate
    from riemann_tre.geometry.paths import Path, Piece
    from riemann_tre.hfunction.scan import BoundScan
    from riemann_tre.integrals.monodromy import CLoop, ULoop
    from riemann_tre.integrals.quadrature import Form
    from riemann_tre.integrals.residues import ResidueSum

CycleName = Literal["delta", "delta-tilde", "sigma", "gamma"]
PeriodMethod = Literal["closed-form", "trapezoid", "path", "duplication"]

#: Steps of the c-loop continuation by default (:meth:`Surface.c_loop` and ``riemann-tre
#: monodromy --loop c``, which printed 8 before issue 23; the library's
#: :func:`~riemann_tre.integrals.monodromy.c_loop` has 12): the integer matrix is the same for
#: every number of steps; more steps give a smaller residual and a smaller largest step.
C_LOOP_STEPS = 12
#: Log-grid points of the h-function scan (:meth:`Surface.scan_h`, :meth:`Surface.hbound`).
SCAN_GRID = 33
#: The routes of :meth:`Surface.checked_period`: ``cycle -> (value's method, check's
#: method)`` of :meth:`Surface.period`. The circles are integrated at the radius asked and
#: checked against a route that does not depend on it; sigma's closed form (one AGM) is
#: checked by path integration, or for :math:`|\beta| < 10^{-12}` (out of the path's reach,
#: :func:`riemann_tre.integrals.periods.sigma_path_in_reach`) by Carlson's duplication.
PERIOD_ROUTES: dict[str, tuple[PeriodMethod, PeriodMethod]] = {
    "delta": ("trapezoid", "closed-form"),
    "delta-tilde": ("path", "trapezoid"),
    "sigma": ("closed-form", "path"),
}


class BranchPoints(NamedTuple):
    r"""The four finite branch points of :math:`\omega`, exact (:math:`\infty` is not one:
    :math:`\deg P = 4`)."""

    alpha: Fraction
    beta: Fraction
    zero: Fraction
    one: Fraction

    def ordered(self) -> tuple[Fraction, Fraction, Fraction, Fraction]:
        r""":math:`\alpha < m_1 \le m_2 < 1` with :math:`(m_1, m_2)` = ``sorted(beta, 0)``."""
        m1, m2 = sorted((self.beta, self.zero))
        return (self.alpha, m1, m2, self.one)


class Cut(NamedTuple):
    """A cut of the sheet convention of :mod:`riemann_tre.geometry.curve`: a segment between
    two branch points or a ray to infinity (``end = +/-inf``)."""

    start: Fraction
    end: Fraction | float
    name: str


class Surface:
    r"""The two-sheet Riemann surface of :math:`\omega` (Eq. 4) for the parameters ``(a, b, c)``.

    Parameters
    ----------
    a, b, c : int, str, Fraction, float or mpmath number, or a Parameters as ``a``
        :math:`a > 0`, :math:`0 < b < 1`, :math:`-b < c < a` (Eq. 1); decimal strings are
        exact. ``c`` defaults to 0 (the separatrix).

    Raises
    ------
    ParameterError
        Parameters outside their range.

    Examples
    --------
    >>> s = Surface("12.54", "0.06", "0.01")
    >>> s.regime, s.branch_points.ordered()
    ('rotating', (Fraction(-209, 1), Fraction(-1, 6), Fraction(0, 1), Fraction(1, 1)))
    >>> [c.name for c in s.cuts]
    ['0-beta', 'alpha-(-inf)', '1-(+inf)']
    """

    __slots__ = ("params",)

    def __init__(self, a: Any, b: Any = None, c: Any = 0) -> None:
        if isinstance(a, Parameters):
            if b is not None:
                raise ParameterError("give either a Parameters or (a, b, c), not both")
            self.params = a
        else:
            if b is None:
                raise ParameterError("Surface needs a and b (and c, default 0)")
            self.params = Parameters(a, b, c)

    # Parameters ----------------------------------------------------------------------------
    @property
    def a(self) -> Fraction:
        """``a`` exactly (the rational the input denotes)."""
        return exact(self.params.a_in, "a")

    @property
    def b(self) -> Fraction:
        return exact(self.params.b_in, "b")

    @property
    def c(self) -> Fraction:
        return exact(self.params.c_in, "c")

    @property
    def ab(self) -> Fraction:
        """The product :math:`ab` that governs the twist (Theorem 1)."""
        return self.a * self.b

    @property
    def alpha(self) -> Fraction:
        r""":math:`\alpha = -a/b`, exact."""
        return -self.a / self.b

    @property
    def beta(self) -> Fraction:
        r""":math:`\beta = -c/b`, exact."""
        return -self.c / self.b

    @property
    def regime(self) -> str:
        """``"oscillating"`` (``c < 0``), ``"separatrix"`` (``c = 0``) or ``"rotating"``."""
        return self.params.regime

    @property
    def branch_points(self) -> BranchPoints:
        r"""The branch points :math:`\alpha, \beta, 0, 1`, exact
        (:meth:`~riemann_tre.api.surface.BranchPoints.ordered` sorts them)."""
        return BranchPoints(self.alpha, self.beta, Fraction(0), Fraction(1))

    @property
    def cuts(self) -> tuple[Cut, Cut, Cut]:
        r"""The cuts :math:`[0, \beta]`, :math:`(-\infty, \alpha]`, :math:`[1, \infty)`
        (:func:`riemann_tre.geometry.curve.cuts`, with exact ends)."""
        inf = float("inf")
        return (Cut(Fraction(0), self.beta, "0-beta"), Cut(self.alpha, -inf, "alpha-(-inf)"),
                Cut(Fraction(1), inf, "1-(+inf)"))

    def with_c(self, c: Any) -> Surface:
        """The same body ``(a, b)`` on another trajectory ``c``."""
        return Surface(self.params.with_c(c))

    # The integral F and paths -------------------------------------------------------------
    def F(self, u: Any, *, dps: int | None = None) -> Result:
        r""":math:`F(u) = \int_u^1\omega` (Eq. 5), rigorous
        (:func:`riemann_tre.integrals.carlson.F`); ``u = "beta"`` gives the complete integral."""
        return _carlson.F(self.params, u, dps=dps)

    def delta_phi(self, eps: Any, *, dps: int | None = None) -> Result:
        r""":math:`\Delta\phi(\epsilon) = F(\sin^2\epsilon)` (Eq. 3,
        :func:`riemann_tre.effects.deltaphi.delta_phi`)."""
        from riemann_tre.effects.deltaphi import delta_phi

        return delta_phi(self.params, eps, dps=dps)

    def integrate(self, path: Path | Piece | Chain, sheet: int = UPPER, *,
                  form: str | Form = "omega", dps: int | None = None) -> Result:
        r"""Integrate a form along a path lifted to the surface from ``sheet``
        (:func:`riemann_tre.integrals.quadrature.integrate`; a cycle: every piece).

        Parameters
        ----------
        path : Path, Piece (``Segment``, ``Arc``, ``Circle``) or Cycle
        sheet : {+1, -1}
            Sheet at the start (ignored for a cycle, whose pieces carry their sheets).
        form : {"omega", "dx/y", "dx/x"} or Form
        dps : int, optional

        Examples
        --------
        >>> from riemann_tre.geometry.paths import Segment
        >>> s = Surface("12.54", "0.06", "-1e-3")
        >>> print(mpmath.nstr(s.integrate(Segment("0.3", 1), dps=20).value, 20))
        2.7075141973906628493
        """
        from riemann_tre.integrals import quadrature as q

        forms = {"omega": lambda: q.omega(self.params), "dx/y": q.dx_over_y,
                 "dx/x": q.dx_over_x}
        if isinstance(form, str):
            if form not in forms:
                raise ParameterError(f"form must be one of {', '.join(forms)} or a Form, "
                                     f"got {form!r}")
            the_form = forms[form]()
        else:
            the_form = form
        if isinstance(path, Chain):
            from riemann_tre.core.precision import resolve_dps

            self._own(path)
            dps = resolve_dps(dps)
            chain = path.at(dps) if isinstance(path, Cycle) else path
            parts = [q.integrate(self.params, the_form, piece, sh, dps=dps)
                     for piece, sh in chain.pieces]
            with working_dps(dps):
                total = mpmath.fsum(r.value for r in parts)
                err = mpmath.fsum(r.error for r in parts)
            return Result(total, err, dps, parts[0].method, False, {"cycle": path.name})
        return q.integrate(self.params, the_form, path, sheet, dps=dps)

    # Cycles and periods -------------------------------------------------------------------
    def default_radius(self, cycle: CycleName = "delta") -> str:
        r"""A radius for :math:`\delta` inside :math:`|\beta| < u < \min(1, |\alpha|)` (their
        geometric mean, :func:`riemann_tre.geometry.cycles.default_delta_radius`) or for
        :math:`\tilde\delta` (:math:`\min(|\beta|, 1, |\alpha|)/2`), as a short exact decimal
        string.

        Examples
        --------
        >>> Surface("12.54", "0.06", "-1e-3").default_radius()
        '0.129'
        """
        from riemann_tre.geometry.cycles import default_delta_radius

        top = min(Fraction(1), abs(self.alpha))
        absb = abs(self.beta)
        if cycle == "delta-tilde":
            lo, hi = Fraction(0), min(absb, top)
            if self.regime != "rotating" or absb == 0:
                raise DomainError("delta-tilde is defined for c > 0 (u < |beta| then lies in "
                                  "(0, 1))")
        elif cycle in ("delta", "gamma"):
            lo, hi = absb, top
            if not lo < hi:
                raise DomainError(f"no room for delta: |beta| = {number(absb)} >= "
                                  f"min(1, |alpha|) = {number(top)}")
        else:
            raise ParameterError(f"no radius for the cycle {cycle!r}")
        with working_dps(30):
            r = (default_delta_radius(self.params) if cycle != "delta-tilde"
                 else mpmath.mpf(hi.numerator) / hi.denominator / 2)
            for digits in (3, 6, 12, 25):
                text = mpmath.nstr(r, digits)
                if lo < Fraction(text) < hi:
                    return str(text)
        raise DomainError("could not place a radius strictly inside the annulus")

    def cycle(self, name: CycleName = "delta", u: Any = None) -> Cycle:
        r"""A cycle of Fig. 3 on this surface (:mod:`riemann_tre.geometry.cycles`).

        Parameters
        ----------
        name : {"delta", "delta-tilde", "sigma", "gamma"}
            :math:`\delta` (the circle :math:`|x| = u` round :math:`\beta` and 0, upper sheet),
            :math:`\tilde\delta` (round 0 only, twice; ``c > 0``), :math:`\sigma` (the real
            cycle over :math:`[\max(0,\beta), 1]`) or the path :math:`\gamma` from ``u`` to 1.
        u : number, optional
            The radius (default :meth:`default_radius`).
        """
        from riemann_tre.geometry import cycles

        if name == "sigma":
            with working_dps(30):
                return Cycle.of(cycles.sigma(self.params), self)
        makers = {"delta": cycles.delta, "delta-tilde": cycles.delta_tilde,
                  "gamma": cycles.gamma}
        if name not in makers:
            raise ParameterError(f"unknown cycle {name!r}; one of delta, delta-tilde, sigma, "
                                 "gamma")
        radius = self.default_radius(name) if u is None else u
        with working_dps(30):
            return Cycle.of(makers[name](self.params, radius), self, radius)

    def period(self, cycle: CycleName | Cycle = "delta", *, dps: int | None = None,
               method: PeriodMethod | None = None, u: Any = None) -> Result:
        r"""The period :math:`\oint\omega` over a cycle by one route
        (:mod:`riemann_tre.integrals.periods`); :meth:`checked_period` gives it with an
        independent check.

        Parameters
        ----------
        cycle : {"delta", "delta-tilde", "sigma"} or Cycle
        method : {"closed-form", "trapezoid", "path", "duplication"}, optional
            ``"closed-form"`` (default for :math:`\delta` and :math:`\sigma`): Carlson in Arb,
            rigorous -- :math:`2iS` (:func:`~riemann_tre.integrals.periods.delta_period`) and
            :math:`2F(\max(0,\beta))` by one AGM
            (:func:`~riemann_tre.integrals.periods.sigma_period`); ``"duplication"``
            (:math:`\sigma` only): the same by Carlson's duplication
            (:func:`~riemann_tre.integrals.periods.sigma_period_duplication`), rigorous;
            ``"trapezoid"`` (default for :math:`\tilde\delta`): the periodic trapezoidal rule
            on the circle; ``"path"``: tanh-sinh along the lifted chain.
        u : number, optional
            Radius of the circle for the trapezoid and path methods (default
            :meth:`default_radius`); for :math:`\delta`, :math:`|\beta| < u <
            \min(1, |\alpha|)`.

        Raises
        ------
        DomainError
            A radius of :math:`\delta` outside its annulus.
        """
        from riemann_tre.integrals import periods

        if isinstance(cycle, Chain):
            self._own(cycle)
            return (cycle if isinstance(cycle, Cycle) else Cycle.of(cycle, self, u)).period(dps=dps)
        if cycle not in ("delta", "delta-tilde", "sigma"):
            raise ParameterError(f"unknown cycle {cycle!r}; one of delta, delta-tilde, sigma")
        if method is None:
            method = "trapezoid" if cycle == "delta-tilde" else "closed-form"
        if method not in ("closed-form", "trapezoid", "path", "duplication"):
            raise ParameterError("method must be closed-form, trapezoid, path or duplication, "
                                 f"got {method!r}")
        p = self.params
        if cycle == "sigma":
            if method == "trapezoid":
                raise ParameterError("sigma is not a circle: use closed-form, duplication or "
                                     "path")
            if method == "closed-form":
                return periods.sigma_period(p, dps=dps)
            if method == "duplication":
                return periods.sigma_period_duplication(p, dps=dps)
            return periods.sigma_period_by_path(p, dps=dps)
        if method == "duplication":
            raise ParameterError(f"duplication is a route of sigma, not of {cycle}")
        if method == "closed-form":
            if cycle == "delta-tilde":
                raise ParameterError("delta-tilde has no closed form here: use trapezoid or path")
            return periods.delta_period(p, dps=dps)
        radius = self.default_radius(cycle) if u is None else self._radius(cycle, u)
        if method == "trapezoid":
            return periods.circle_period_trapezoid(p, radius, 2 if cycle == "delta-tilde" else 1,
                                                   dps=dps)
        return self.cycle(cycle, radius).period(dps=dps)

    def _radius(self, cycle: str, u: Any) -> Any:
        r"""``u`` itself, once it is known to be a radius of ``cycle``: for :math:`\delta`,
        :math:`|\beta| < u < \min(1, |\alpha|)` (compared exactly), so that the circle
        encloses :math:`\beta` and 0 only."""
        if cycle == "delta":
            r = exact(u, "radius")
            if not abs(self.beta) < r < min(Fraction(1), abs(self.alpha)):
                raise DomainError(f"the radius {u} of delta must satisfy |beta| < R < "
                                  "min(1, |alpha|), for delta to enclose beta and 0 only")
        return u

    def checked_period(self, cycle: Literal["delta", "delta-tilde", "sigma"] = "delta", *,
                       radius: Any = None, dps: int | None = None) -> Period:
        r"""The period over ``cycle`` by one route and by an independent one, and how well they
        agree (the routes: :data:`~riemann_tre.api.surface.PERIOD_ROUTES`, each a method of
        :meth:`period`).

        :math:`\delta`: the periodic trapezoid on the circle of ``radius`` against the
        closed form :math:`2iS`; :math:`\tilde\delta`: tanh-sinh along the lifted
        figure-eight against the trapezoid on its two turns; :math:`\sigma`: the closed form
        against path integration (Carlson's duplication for :math:`|\beta| < 10^{-12}`).
        ``radius`` defaults to :meth:`default_radius`.

        Examples
        --------
        >>> per = Surface("12.54", "0.06", "0.001").checked_period(dps=20)
        >>> per.radius, per.check_route, per.agreement.digits, per.agreement.consistent
        ('0.129', 'closed-form', 20, True)
        """
        from riemann_tre.core.precision import resolve_dps
        from riemann_tre.integrals.periods import sigma_path_in_reach

        if cycle not in PERIOD_ROUTES:
            raise ParameterError(f"unknown cycle {cycle!r}; one of {', '.join(PERIOD_ROUTES)}")
        dps = resolve_dps(dps)
        route, check_route = PERIOD_ROUTES[cycle]
        r: Any = None
        if cycle == "sigma":
            if not sigma_path_in_reach(self.params):
                check_route = "duplication"
        else:
            r = self.default_radius(cycle) if radius is None else self._radius(cycle, radius)
        value = self.period(cycle, dps=dps, method=route, u=r)
        check = self.period(cycle, dps=dps, method=check_route, u=r)
        return Period(cycle, None if r is None else str(r), value, route, check, check_route,
                      Agreement.between(value, check, dps), dps)

    def basis(self, *, dps: int | None = None) -> PeriodBasis:
        r"""The periods over the homology basis :math:`(\delta, \sigma)`: both closed forms,
        :math:`\sigma` with its independent check (:meth:`checked_period`)."""
        from riemann_tre.core.precision import resolve_dps

        dps = resolve_dps(dps)
        delta = self.period("delta", dps=dps)
        return PeriodBasis(delta, self.checked_period("sigma", dps=dps), dps)

    def _own(self, chain: Chain) -> None:
        """Refuse a :class:`Cycle` made on another surface (its pieces assume other cuts)."""
        other = getattr(chain, "surface", None)
        if other is not None and other != self:
            raise DomainError(f"this cycle lies on {other!r}, not on {self!r}")

    def k(self, *, dps: int | None = None) -> Result:
        r""":math:`k = \frac{1}{2\pi i}\oint_\delta\omega`, the coefficient of :math:`-\ln u` in
        :math:`F` (:func:`riemann_tre.integrals.periods.k_coefficient`)."""
        from riemann_tre.integrals.periods import k_coefficient

        return k_coefficient(self.params, dps=dps)

    def residues(self, *, dps: int | None = None) -> ResidueSum:
        r"""The residues of :math:`\omega` on the surface (at :math:`\infty_\pm`, and at the
        pole over 0 on the separatrix) and their sum, which vanishes
        (:func:`riemann_tre.integrals.residues.residue_sum`, a
        :class:`~riemann_tre.integrals.residues.ResidueSum`).

        Examples
        --------
        On the separatrix the pole over 0 has the residues :math:`\pm 1/\sqrt{ab}`:

        >>> r = Surface("12.54", "0.06").residues(dps=20)
        >>> list(r.residues)
        ['inf+', 'inf-', '0+', '0-']
        >>> print(mpmath.nstr(r.residues["0+"].value.real, 15))
        1.15285743977679
        >>> print(mpmath.nstr(1 / mpmath.sqrt(mpmath.mpf("12.54") * mpmath.mpf("0.06")), 15))
        1.15285743977679
        """
        from riemann_tre.integrals.residues import residue_sum

        return residue_sum(self.params, dps=dps)

    def residue(self, at: Literal["0", "inf"] = "0", *, dps: int | None = None) -> Residue:
        r"""One residue of :math:`\omega` with its closed form: at the pole :math:`x = 0` of the
        separatrix (upper sheet; :func:`riemann_tre.integrals.residues.residue_at_pole`,
        exactly :math:`1/\sqrt{ab}`), or at the point at infinity of the upper sheet where
        :math:`y \sim -ix^2` (:func:`~riemann_tre.integrals.residues.residue_at_infinity`,
        exactly :math:`i`)."""
        from riemann_tre.core.precision import resolve_dps
        from riemann_tre.integrals import residues

        dps = resolve_dps(dps)
        if at == "0":
            r = residues.residue_at_pole(self.params, dps=dps)
            return Residue("0", r, str(residues.residue_at_pole_exact()), ("sheet", "upper"))
        if at == "inf":
            r = residues.residue_at_infinity(self.params, -1, dps=dps)
            return Residue("inf", r, "i",
                           ("branch", "y ~ -i x^2 (upper sheet, upper half plane)"))
        raise ParameterError(f"a residue at {at!r}: allowed are 0 and inf")

    # Monodromy ------------------------------------------------------------------------------
    def u_loop(self, radius: Any = None, turns: int = 1, *, dps: int | None = None) -> ULoop:
        r"""Continue :math:`F` ``turns`` times round :math:`|u| = r` (Picard-Lefschetz;
        :func:`riemann_tre.integrals.monodromy.u_loop`); default ``r``: the radius of
        :math:`\delta`."""
        from riemann_tre.integrals.monodromy import u_loop

        r = self.default_radius("delta") if radius is None else radius
        return u_loop(self.params, r, turns, dps=dps)

    def continuation(self, radius: Any = None, turns: int = 1, *,
                     dps: int | None = None) -> Continuation:
        r""":meth:`u_loop` with every number a :class:`~riemann_tre.core.result.Result` and
        its check (a :class:`~riemann_tre.api.results.Continuation`): outside :math:`|\beta|`
        the jump against minus ``turns`` periods over :math:`\delta` (Picard-Lefschetz),
        inside it against :math:`2(F(0) - F(r))` (one turn) or 0 (an even number)."""
        from riemann_tre.core.precision import resolve_dps
        from riemann_tre.integrals.periods import delta_period

        dps = resolve_dps(dps)
        r = self.default_radius("delta") if radius is None else radius
        out = self.u_loop(r, turns, dps=dps)
        method = "tanh-sinh along the loop"
        jump = Result(out.jump, out.error, dps, method, False)
        period = difference = log_return = closed_form = None
        if out.period is not None:
            per = delta_period(self.params, dps=dps)  # cached: the route of u_loop's period
            period = Result(out.period, out.period_error, dps, per.method, per.rigorous)
            difference = Result(out.difference, out.difference_error, 5,
                                "jump + turns * period", False)
            log_return = Result(out.log_return, out.log_return_error, 5,
                                "F + k ln u, end - start", False)
        elif out.closed_form is not None:
            closed_form = Result(out.closed_form, out.closed_form_error, dps,
                                 "2 int_0^r omega in Arb" if turns == 1 else "exact: delta-tilde",
                                 True)
            difference = Result(out.difference, out.difference_error, 5, "jump - closed form",
                                False)
        return Continuation(r, turns, jump, out.end_sheet, period, difference, log_return,
                            closed_form, out)

    def c_loop(self, steps: int = C_LOOP_STEPS, *, radius: Any = None,
               dps: int | None = None) -> CLoop:
        r"""Continue the periods :math:`(\Pi_\delta, \Pi_\sigma)` while ``c`` turns once round 0:
        the integer monodromy matrix against the Picard-Lefschetz prediction
        (:func:`riemann_tre.integrals.monodromy.c_loop`)."""
        from riemann_tre.integrals.monodromy import c_loop

        return c_loop(self.params, steps, dps=dps, radius=radius)

    # h and the three effects ------------------------------------------------------------------
    def h(self, u: Any, *, dps: int | None = None) -> Result:
        r""":math:`h(u) = \sqrt{ab}\,F(u) + \ln u` (Eq. 5), rigorous
        (:func:`riemann_tre.hfunction.h.h`)."""
        from riemann_tre.hfunction.h import h

        return h(self.params, u, dps=dps)

    def h1(self, u: Any, *, dps: int | None = None) -> Result:
        r""":math:`h_1(u)` of Sup. Sec. III by its own quadrature
        (:func:`riemann_tre.hfunction.h.h1`)."""
        from riemann_tre.hfunction.h import h1

        return h1(self.params, u, dps=dps)

    def h2(self, u: Any, *, dps: int | None = None) -> Result:
        r""":math:`h_2(u)` of Sup. Sec. III by its own quadrature
        (:func:`riemann_tre.hfunction.h.h2`); :math:`h = h_1 + h_2`."""
        from riemann_tre.hfunction.h import h2

        return h2(self.params, u, dps=dps)

    def scan_h(self, u0: Any = "0.5", *, grid: int = SCAN_GRID,
               dps: int | None = None) -> BoundScan:
        r"""Locate :math:`\sup|h|`, :math:`\sup|h_1|`, :math:`\sup|h_2|` over
        :math:`(\max(0,\beta), u_0)` against the bounds of Sup. Sec. III
        (:func:`riemann_tre.hfunction.scan.scan_bounds`, a
        :class:`~riemann_tre.hfunction.scan.BoundScan`)."""
        from riemann_tre.hfunction.scan import scan_bounds

        return scan_bounds(self.params, u0, grid=grid, dps=dps)

    def hbound(self, u0: Any = "0.5", *, grid: int = SCAN_GRID,
               dps: int | None = None) -> HBound:
        r"""The suprema of :math:`|h|, |h_1|, |h_2|` over :math:`(\max(0, \beta), u_0)`
        (:meth:`scan_h`) as Results with their estimated errors and locations, against the
        bounds of Sup. Sec. III as closed forms at ``dps`` digits
        (:func:`riemann_tre.hfunction.bounds.M`, :func:`~riemann_tre.hfunction.bounds.bound_h1`,
        :func:`~riemann_tre.hfunction.bounds.bound_h2`); an
        :class:`~riemann_tre.api.results.HBound`."""
        from riemann_tre.core.precision import resolve_dps
        from riemann_tre.core.result import with_relative
        from riemann_tre.hfunction import bounds

        dps = resolve_dps(dps)
        scan = self.scan_h(u0, grid=grid, dps=dps)
        sups: dict[str, Result] = {}
        locations: dict[str, Result] = {}
        for w in ("h", "h1", "h2"):
            sup = scan.sup(w)
            assert sup is not None
            err = sup.error if sup.error is not None else with_relative(0, sup.value, scan.dps)
            sups[w] = Result(sup.value, err, dps, scan.method.get(w, "scan"), False)
            locations[w] = Result(sup.at, 0, max(12, dps // 2), "located", False)
        return HBound(u0, scan, sups, locations, bounds.M(u0, dps=dps),
                      bounds.bound_h1(u0, dps=dps), bounds.bound_h2(u0, dps=dps), dps)

    def prove(self, claim: str, *, u: tuple[Any, Any] | None = None,
              whole_c_range: bool = False, max_leaves: int = 20000,
              **region: Any) -> Certificate:
        r"""Prove an inequality of the paper for this body by Arb branch and bound
        (:func:`riemann_tre.certify.api.prove_claim`) and return its
        :class:`~riemann_tre.certify.certificate.Certificate` (``.verdict``, ``.verify()``).

        ``"h_bound"`` is proved at this surface's ``c`` (or, with ``whole_c_range=True``, on the
        whole range :math:`|c| \le b e^{-2\pi\sqrt{ab} - M(u_0)}` of Theorem 1); the other
        claims are stated on Theorem 1's range and take this surface's ``(a, b)``.
        ``u = ("beta", u0)`` sets :math:`u_0`.

        >>> cert = Surface("12.54", "0.06", "-1/1000000").prove("h_bound", u=("beta", "1/2"))
        >>> cert.verdict, cert.verify()
        ('proved', 0)
        """
        from riemann_tre.certify.api import prove_claim

        c: Any = "theorem1" if whole_c_range or claim != "h_bound" else self.c
        return prove_claim(claim, self.a, self.b, c, u=u, max_leaves=max_leaves, **region)

    def krawczyk(self, problem: str, *, dps: int = 30, **params: Any) -> Any:
        r"""Existence and uniqueness of a one-variable solution of the paper at this body, by
        the Krawczyk test in Arb (:func:`riemann_tre.certify.krawczyk.krawczyk`); returns its
        :class:`~riemann_tre.certify.krawczyk.KrawczykSolution` (``.ball`` encloses the unique
        zero, ``.certificate().verify()`` re-checks it, ``riemann-tre verify`` reads it).

        ``problem`` (its unknown in brackets): ``"twist"`` (:math:`u_S`, :math:`F(u_S) =
        2\pi`, Theorem 1), ``"monster"`` (:math:`u`, :math:`\tilde F(u) = 2\pi`, Eq. (7)),
        ``"dzhanibekov"`` (:math:`c_N` with :math:`\Delta\phi(c_N) = 2\pi N`, Eq. (6): give
        ``N``), ``"twist_a"`` (:math:`a` where Fig. 8's curve ends, ``at="0"``, or meets
        :math:`\epsilon_0`, ``at="beta"``). This surface's exact ``a, b, c`` are the parameters,
        but for the problem's unknown; a keyword overrides one, also by an exact interval
        ``"lo:hi"`` (then one zero for every parameter of the box).

        >>> s = Surface("8.82", "0.078", "1/1000").krawczyk("monster")
        >>> print(s.ball.str(10, radius=False), s.certificate().verify())
        0.4608055013 0
        >>> c1 = Surface("2.92", "0.097", "1/100").krawczyk("dzhanibekov", N=1)
        >>> print(c1.ball.str(6, radius=False))  # the c that flips after one turn
        0.0400627
        """
        from riemann_tre.certify.krawczyk import PROBLEMS, krawczyk

        unknown = {"twist": "u", "monster": "u", "dzhanibekov": "c", "twist_a": "a"}
        if problem not in PROBLEMS:
            raise ParameterError(f"unknown Krawczyk problem {problem!r}; allowed: "
                                 f"{', '.join(PROBLEMS)}")
        given = {k: v for k, v in (("a", self.a), ("b", self.b), ("c", self.c))
                 if k != unknown.get(problem)}
        given.update(params)
        if problem == "dzhanibekov" and "N" not in given:
            raise ParameterError("the dzhanibekov problem needs N, the number of turns "
                                 "before the flip (N=1, 2, ...)")
        try:
            return krawczyk(problem, given, dps=dps)
        except ParameterError:
            raise
        except ValueError as exc:  # a malformed parameter of the problem
            raise ParameterError(f"{problem}: {exc}") from None

    def twist(self, *, dps: int | None = None) -> Twist:
        r"""The tennis racket effect: :math:`\epsilon_S` with :math:`\Delta\phi(\epsilon_S) =
        2\pi` (:func:`riemann_tre.effects.tre.twist_defect`), with the bounds that installed
        plug-ins give at it (``paper_checks``: Theorem 1 / Proposition 1 as printed)."""
        from riemann_tre.effects.tre import twist_defect

        return Twist(twist_defect(self.params, dps=dps))

    def flip(self, *, dps: int | None = None) -> Flip:
        r"""The Dzhanibekov effect (``c > 0``): the precession :math:`\Delta\phi(c) = F(0)`,
        the number of turns before a flip and the constant :math:`L_{a,b}` of its asymptote
        (:mod:`riemann_tre.effects.dzhanibekov`)."""
        from riemann_tre.effects.dzhanibekov import flip_precession, log_constant

        r = flip_precession(self.params, dps=dps)
        L = log_constant(self.params.a_in, self.params.b_in, dps=r.dps)
        return Flip(self, r, turns_of(r), L)

    def monster(self, *, dps: int | None = None) -> MonsterFlip:
        r"""The Monster flip (Eq. 7): the twist :math:`\epsilon` of one turn about the
        transverse axis (:func:`riemann_tre.effects.monster.monster_flip`)."""
        from riemann_tre.effects.monster import monster_flip

        return MonsterFlip(monster_flip(self.params, dps=dps))

    # Pictures ---------------------------------------------------------------------------------
    def default_u(self) -> str:
        r"""The ``u`` of :meth:`plot`: the radius of :math:`\delta` when :math:`\delta` exists,
        else that of :math:`\tilde\delta`."""
        try:
            return self.default_radius("delta")
        except DomainError:
            return self.default_radius("delta-tilde")

    def plot(self, u: Any = None, ax: Axes | None = None, *,
             orientation: Literal["vertical", "horizontal"] = "horizontal",
             **kw: Any) -> Axes:
        r"""Fig. 3 for this surface: both sheets, the branch points, the cuts, the cycle
        through ``u`` (:math:`\delta` for :math:`|\beta| < u`, else :math:`\tilde\delta`) and
        :math:`\gamma` (:func:`riemann_tre.figures.surface.plot_riemann_surface`, through
        :mod:`riemann_tre.api.figures`). Not to scale; the topology is exact. Returns the Axes.
        """
        from riemann_tre.api import figures

        return figures.surface(self.params, self.default_u() if u is None else u, ax,
                               orientation, **kw)

    def plot_png(self, u: Any = None, dpi: int = 80) -> bytes:
        """PNG bytes of :meth:`plot` (what ``_repr_png_`` returns)."""
        from riemann_tre.api import figures

        return png_of(lambda: figures.figure_of(self.plot(u)), dpi)

    def picture(self, u: Any = None, dpi: int = 80) -> Picture:
        """:meth:`plot` for a notebook cell: shown as PNG (a Surface itself shows its table,
        which Jupyter prefers to the PNG)."""
        from riemann_tre.api import figures

        return Picture(lambda: figures.figure_of(self.plot(u)), dpi, f"Fig. 3 of {self!r}")

    def plot_sheets(self, n: int = 61) -> Any:
        r""":math:`\mathrm{Re}\,y` and :math:`\mathrm{Im}\,y` over the :math:`x`-plane on both
        sheets (a Figure of two 3-d panels; the seams are the cuts)."""
        from riemann_tre.api import figures

        return figures.sheets_3d(self.params, n)

    def plot_domain(self, n: int = 300) -> Any:
        """Domain colouring of ``y`` on each sheet (a Figure; the hue jumps by pi across every
        cut)."""
        from riemann_tre.api import figures

        return figures.domain_coloring(self.params, n)

    def _repr_png_(self) -> bytes | None:
        try:
            u = self.default_u()
        except DomainError:  # |beta| >= min(1, |alpha|) with c < 0: no cycle to draw
            return None
        return self.plot_png(u)

    def _repr_html_(self) -> str:
        bp = self.branch_points
        rows: list[tuple[str, Any]] = [
            ("a", number(self.a)), ("b", number(self.b)), ("c", number(self.c)),
            ("ab", number(self.ab)), ("regime", self.regime),
            ("\u03b1 = -a/b", number(bp.alpha)), ("\u03b2 = -c/b", number(bp.beta)),
            ("branch points", ", ".join(number(x) for x in bp.ordered())),
            ("cuts", "[0, \u03b2], (-\u221e, \u03b1], [1, +\u221e)"),
        ]
        return html_table(rows, caption=f"Riemann surface of \u03c9: {self!r}")

    def __repr__(self) -> str:
        p = self.params
        return f"Surface({p.a_in!r}, {p.b_in!r}, {p.c_in!r})"

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Surface):
            return NotImplemented
        return (self.a, self.b, self.c) == (other.a, other.b, other.c)

    def __hash__(self) -> int:
        return hash((self.a, self.b, self.c))


r"""Named results of the effects behind :class:`~riemann_tre.api.surface.Surface`, with rich
reprs.

The library's own named results are returned as they are, and show themselves in Jupyter where
they are defined: :class:`~riemann_tre.integrals.residues.ResidueSum` (``Surface.residues``),
:class:`~riemann_tre.integrals.monodromy.ULoop` and
:class:`~riemann_tre.integrals.monodromy.CLoop` (``Surface.u_loop``, ``Surface.c_loop``). The
solutions of the effects (:class:`~riemann_tre.effects.tre.TwistSolution`,
:class:`~riemann_tre.effects.monster.MonsterSolution`) are wrapped, not copied: every attribute
of the solution is reachable on the wrapper (``twist.epsilon``, ``twist.region``), and the
wrapper adds the HTML table a notebook shows. :class:`Flip` gathers the two results of the
Dzhanibekov effect (the library has no single object for them).

What installed plug-ins say about a solution (:mod:`riemann_tre.effects.annotations`; with
``paper_checks``: the bounds of Theorem 1 / Proposition 1 as printed, the paper's
approximations of the flips) is each result's ``annotation``, shown as further rows of its
table; ``Twist.bounds`` and ``MonsterFlip.approx`` / ``Flip.approx`` read it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any, Protocol

from riemann_tre.core.display import html_table
from riemann_tre.core.result import Result, enclosing_string, with_relative

if TYPE_CHECKING:
    from riemann_tre.effects.annotations import Annotation, Check
    from riemann_tre.geometry.params import Parameters
    from riemann_tre.hfunction.scan import BoundScan
    from riemann_tre.integrals.monodromy import ULoop


class OnSurface(Protocol):
    """What a named result needs of the :class:`~riemann_tre.api.surface.Surface` it was
    computed on: its parameters (the results sit below the surface: they do not import it)."""

    @property
    def params(self) -> Parameters: ...


def _value(x: Any) -> Any:
    """The number of a :class:`~riemann_tre.core.result.Result`, or ``x`` itself."""
    return getattr(x, "value", x)


def _shown(x: Any, digits: int, dps: int) -> str:
    """``x`` under the decimal contract (:func:`~riemann_tre.core.result.enclosing`) with at
    most ``digits`` digits, as ``value +/- error``: a Result with its error, a number of a
    plug-in as good to ``dps`` digits, anything else as it is."""
    import mpmath

    if isinstance(x, Result):
        v, e = enclosing_string(x.value, x.error, min(digits, x.dps))
    elif isinstance(x, mpmath.mpf | mpmath.mpc):
        v, e = enclosing_string(x, with_relative(0, x, dps), digits)
    else:
        return str(x)
    return f"{v} \u00b1 {e}"


def _result_rows(label: str, r: Result, digits: int | None = None) -> list[tuple[str, Any]]:
    """Table rows for one :class:`~riemann_tre.core.result.Result` under the decimal contract:
    the value with the digits its error supports (at most ``digits``, default its ``dps``) and
    the error that bounds the distance from that decimal to the true value, with the kind of
    error and the method."""
    kind = "rigorous bound" if r.rigorous else "estimate"
    v, e = enclosing_string(r.value, r.error, r.dps if digits is None else min(digits, r.dps))
    return [(label, v), (f"{label} error", f"{e} ({kind}, {r.method})")]


def _annotation_rows(ann: Annotation, dps: int) -> list[tuple[str, Any]]:
    """The rows of a table for what the plug-ins say: one per bound, one for the approximation
    (every number with its error; a plug-in's bare number counts as good to ``dps`` digits)."""
    rows: list[tuple[str, Any]] = []
    for name, b in ann.bounds.items():
        rows.append((name, f"holds = {b.holds}: {b.statement} ({_shown(b.value, 6, dps)} "
                           f"against {_shown(b.bound, 6, dps)})"))
    if ann.approx is not None:
        text = _shown(ann.approx, 10, dps)
        rows.append(("approximation", f"{text} ({ann.approx_formula})" if ann.approx_formula
                     else text))
    return rows


class _Wrapped:
    """A solution of the library with every attribute forwarded (``self.solution``)."""

    __slots__ = ("_annotation", "solution")
    #: The effect of :mod:`riemann_tre.effects.annotations` the solution belongs to.
    effect = ""

    def __init__(self, solution: Any) -> None:
        object.__setattr__(self, "solution", solution)

    @property
    def annotation(self) -> Annotation:
        """What the installed plug-ins say about the solution
        (:func:`riemann_tre.effects.annotations.annotate` at the digits of the solution;
        computed once)."""
        try:
            ann: Annotation = object.__getattribute__(self, "_annotation")
        except AttributeError:
            from riemann_tre.effects.annotations import annotate

            s = self.solution
            ann = annotate(self.effect, s.params, s, s.epsilon.dps)
            object.__setattr__(self, "_annotation", ann)
        return ann

    def __getattr__(self, name: str) -> Any:
        return getattr(object.__getattribute__(self, "solution"), name)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is read-only")

    def __eq__(self, other: object) -> bool:
        return type(other) is type(self) and other.solution == self.solution

    def __hash__(self) -> int:
        return hash(self.solution)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.solution!r})"


class Twist(_Wrapped):
    r"""The symmetric twist :math:`\epsilon_S` (:class:`riemann_tre.effects.tre.TwistSolution`:
    ``epsilon``, ``u``, ``region``, ``evidence``, ``params``), shown as a table of the solution
    and of each bound the installed plug-ins give at it (statement, verdict, value against
    bound).

    Examples
    --------
    For the racket near the separatrix Theorem 1's upper bound, as printed, fails while
    Proposition 1's holds (the ``paper_checks`` plug-in reports it):

    >>> from riemann_tre import Surface
    >>> tw = Surface("12.54", "0.06", "-1e-12").twist(dps=15)
    >>> tw.region, tw.bounds["theorem1_upper"].holds, tw.bounds["proposition1_upper"].holds
    ('above |beta|', False, True)
    >>> "holds = False: eps_S &lt; arcsin exp(-pi sqrt(ab) - m/2)" in tw._repr_html_()
    True
    """

    effect = "twist"

    @property
    def bounds(self) -> dict[str, Check]:
        r"""The bounds of the plug-ins at :math:`\epsilon_S`, by name (empty without one)."""
        return dict(self.annotation.bounds)

    def _repr_html_(self) -> str:
        s = self.solution
        rows: list[tuple[str, Any]] = [*_result_rows("\u03b5_S", s.epsilon),
                                       ("u_S = sin\u00b2 \u03b5_S", _shown(s.u, 15, 15)),
                                       ("region", s.region),
                                       *_annotation_rows(self.annotation, s.epsilon.dps)]
        return html_table(rows, caption="tennis racket effect (Theorem 1)")


class MonsterFlip(_Wrapped):
    r"""The Monster flip (:class:`riemann_tre.effects.monster.MonsterSolution`: ``epsilon``,
    ``u``, ``region``, ``params``) with the approximation the installed plug-ins give
    (``approx``, ``None`` without one)."""

    effect = "monster"

    @property
    def approx(self) -> Any:
        r"""The plug-ins' approximation of :math:`\epsilon` (its number: the value of their
        Result), or ``None``; the whole Result is ``annotation.approx``."""
        return _value(self.annotation.approx)

    def _repr_html_(self) -> str:
        s = self.solution
        rows: list[tuple[str, Any]] = [*_result_rows("\u03b5", s.epsilon),
                                       ("u = sin\u00b2 \u03b5", _shown(s.u, 15, 15)),
                                       ("region", s.region),
                                       *_annotation_rows(self.annotation, s.epsilon.dps)]
        return html_table(rows, caption="Monster flip (Eq. 7)")


@dataclass(frozen=True)
class Flip:
    r"""The Dzhanibekov effect on a rotating trajectory (Eq. 6, Sup. Sec. IV).

    Attributes
    ----------
    surface : Surface
    precession : Result
        :math:`\Delta\phi(c) = F(0) = \int_0^1\omega` between two flips (rigorous).
    turns : Result
        :math:`\Delta\phi/2\pi`, the turns about the intermediate axis during one flip
        (:func:`turns_of`: the error of the precession scaled, plus the rounding).
    log_constant : Result or None
        :math:`L_{a,b} = \ln(4b) + h_0` of the asymptote :math:`\Delta\phi \approx
        -\ln c + L_{a,b}` (:func:`riemann_tre.effects.dzhanibekov.log_constant`).

    What the installed plug-ins say about :math:`\Delta\phi` is :attr:`annotation` (with
    ``paper_checks``: the paper's approximation, :attr:`approx`).
    """

    surface: OnSurface
    precession: Result
    turns: Result
    log_constant: Result | None = None

    @cached_property
    def annotation(self) -> Annotation:
        """:func:`riemann_tre.effects.annotations.annotate` of the precession (computed once)."""
        from riemann_tre.effects.annotations import annotate

        return annotate("flip", self.surface.params, self.precession, self.precession.dps)

    @property
    def approx(self) -> Any:
        r"""The plug-ins' approximation of :math:`\Delta\phi` (its number: the value of their
        Result), or ``None``; the whole Result is ``annotation.approx``."""
        return _value(self.annotation.approx)

    def _repr_html_(self) -> str:
        rows = [*_result_rows("\u0394\u03c6", self.precession),
                ("turns \u0394\u03c6/2\u03c0", _shown(self.turns, 15, self.turns.dps)),
                *_annotation_rows(self.annotation, self.precession.dps)]
        return html_table(rows, caption=f"Dzhanibekov flip on {self.surface!r}")


def turns_of(precession: Result) -> Result:
    r""":math:`\Delta\phi/2\pi` from the precession :math:`\Delta\phi` (Eq. 6): the value at
    ``dps + 10`` working digits, its error the precession's scaled by :math:`1/6 > 1/2\pi`
    plus the rounding of the division (relative :math:`10^{-(dps + 15)}`), so that the error
    bounds the distance to the true number of turns."""
    import mpmath

    from riemann_tre.core.precision import working_dps

    dps = precession.dps
    with working_dps(dps + 10):
        turns = precession.value / (2 * mpmath.pi)
        err = with_relative(precession.error / 6, turns, dps + 15)
    return Result(turns, err, dps, precession.method, precession.rigorous)


# --- the results of the commands: a number, how it was checked, and how well they agree ------
@dataclass(frozen=True)
class Agreement:
    r"""How a value and its independent check agree.

    Attributes
    ----------
    digits : int
        The significant digits on which they agree, counted only as far as both errors
        support digits (0 when either value is no larger than its error: two values lost in
        their errors agree on no digit), at most ``dps``.
    consistent : bool
        Whether they agree within their errors, :math:`|x - y| \le e_x + e_y`.
    """

    digits: int
    consistent: bool

    @classmethod
    def between(cls, value: Result, check: Result, dps: int) -> Agreement:
        """The agreement of ``value`` and ``check`` at ``dps`` digits (compared at ``dps +
        20`` working digits)."""
        import mpmath

        from riemann_tre.core.precision import digits_from_error, working_dps

        with working_dps(dps + 20):
            x, y = mpmath.mpmathify(value.value), mpmath.mpmathify(check.value)
            ex, ey = abs(mpmath.mpmathify(value.error)), abs(mpmath.mpmathify(check.error))
            diff = abs(x - y)
            consistent = bool(diff <= ex + ey)
            if abs(x) <= ex or abs(y) <= ey:
                digits = 0
            else:
                digits = min(dps, digits_from_error(x, ex) if ex else dps,
                             digits_from_error(y, ey) if ey else dps)
                if diff > 0:
                    digits = min(digits, int(max(0, -mpmath.log10(diff / abs(y)))))
        return cls(int(digits), consistent)


@dataclass(frozen=True)
class Period:
    r"""A period :math:`\oint\omega` over a cycle with its independent check
    (:meth:`~riemann_tre.api.surface.Surface.checked_period`).

    Attributes
    ----------
    cycle : str
        ``"delta"``, ``"delta-tilde"`` or ``"sigma"``.
    radius : str or None
        The radius of the circle (``None`` for :math:`\sigma`), exact as used.
    value : Result
        The period by the route of :attr:`route`.
    route, check_route : str
        The methods of :meth:`~riemann_tre.api.surface.Surface.period` that gave
        :attr:`value` and :attr:`check`.
    check : Result
        The same period by the independent route.
    agreement : Agreement
    dps : int
    """

    cycle: str
    radius: str | None
    value: Result
    route: str
    check: Result
    check_route: str
    agreement: Agreement
    dps: int

    def _repr_html_(self) -> str:
        rows: list[tuple[str, Any]] = [("cycle", self.cycle)]
        if self.radius is not None:
            rows.append(("radius", self.radius))
        rows += [*_result_rows(f"period ({self.route})", self.value),
                 *_result_rows(f"check ({self.check_route})", self.check),
                 ("agree digits", str(self.agreement.digits)),
                 ("consistent", str(self.agreement.consistent))]
        return html_table(rows, caption=f"period over {self.cycle}")


@dataclass(frozen=True)
class PeriodBasis:
    r"""The periods over the homology basis :math:`(\delta, \sigma)`
    (:meth:`~riemann_tre.api.surface.Surface.basis`): both closed forms, and the
    :math:`\sigma` period by an independent route (its ``sigma``, a :class:`Period`)."""

    delta: Result
    sigma: Period
    dps: int

    def _repr_html_(self) -> str:
        s = self.sigma
        rows = [*_result_rows("\u03b4", self.delta), *_result_rows("\u03c3", s.value),
                *_result_rows(f"\u03c3 check ({s.check_route})", s.check),
                ("agree digits", str(s.agreement.digits)),
                ("consistent", str(s.agreement.consistent))]
        return html_table(rows, caption="periods over the basis (\u03b4, \u03c3)")


@dataclass(frozen=True)
class Residue:
    r"""A residue of :math:`\omega` (:meth:`~riemann_tre.api.surface.Surface.residue`) and
    its exact value (the check: a closed form).

    Attributes
    ----------
    at : str
        ``"0"`` (the pole over 0 on the separatrix, upper sheet) or ``"inf"`` (the point at
        infinity where :math:`y \sim -ix^2`).
    value : Result
    exact : str
        The closed form (``1/sqrt(a*b)`` by sympy, or ``i``).
    where : tuple of (str, str)
        Which point: ``("sheet", "upper")`` or ``("branch", ...)``.
    """

    at: str
    value: Result
    exact: str
    where: tuple[str, str]

    def _repr_html_(self) -> str:
        rows = [("at", self.at), self.where, *_result_rows("residue", self.value),
                ("exact", self.exact)]
        return html_table(rows, caption=f"residue of \u03c9 at {self.at}")


@dataclass(frozen=True)
class Continuation:
    r"""The continuation of :math:`F` round :math:`|u| = r` with every number a
    :class:`~riemann_tre.core.result.Result`
    (:meth:`~riemann_tre.api.surface.Surface.continuation`, from
    :class:`~riemann_tre.integrals.monodromy.ULoop`).

    Outside :math:`|\beta|`: :attr:`period` (the closed form :math:`2iS`), :attr:`difference`
    (jump + turns * period, 0 by Picard-Lefschetz) and :attr:`log_return`; inside:
    :attr:`closed_form` (:math:`2(F(0) - F(r))` or 0) and :attr:`difference`. The checks
    (:attr:`difference`, :attr:`log_return`) carry 5 digits at most (``dps = 5``): they test
    that a number vanishes. An error the loop gives for a field is kept; a field without one
    gets the error of what it is formed from, plus the rounding of ``dps + 10`` digits.
    """

    radius: Any
    turns: int
    jump: Result
    end_sheet: int
    period: Result | None
    difference: Result | None
    log_return: Result | None
    closed_form: Result | None
    loop: ULoop

    def _repr_html_(self) -> str:
        rows: list[tuple[str, Any]] = [("loop", f"|u| = {self.radius}, {self.turns} turn(s)"),
                                       *_result_rows("jump of F", self.jump),
                                       ("end sheet", f"{self.end_sheet:+d}")]
        for name in ("period", "log_return", "closed_form", "difference"):
            r = getattr(self, name)
            if r is not None:
                rows += _result_rows(name.replace("_", " "), r)
        return html_table(rows, caption="monodromy of F in u")


@dataclass(frozen=True)
class HBound:
    r"""The suprema of :math:`|h|, |h_1|, |h_2|` over :math:`(\max(0, \beta), u_0)` against
    the bounds of Sup. Sec. III (:meth:`~riemann_tre.api.surface.Surface.hbound`).

    Attributes
    ----------
    scan : BoundScan
        The scan (:func:`riemann_tre.hfunction.scan.scan_bounds`).
    sups : dict
        ``which -> Result``: each located sup, refined at the working precision, with its
        estimated error (:attr:`riemann_tre.hfunction.scan.Sup.error`; a sup without one
        counts as good to the scan's digits).
    locations : dict
        ``which -> Result``: where each sup is reached, to half the digits (at least 12; a
        maximum's location is known to about half the digits of its value).
    M, bound_h1, bound_h2 : Result
        The bounds :math:`M(u_0)`, :math:`2\ln(1+\sqrt2)/\sqrt{1-u_0}`, :math:`2\ln 2`:
        closed forms in Arb at ``dps`` digits.
    """

    u0: Any
    scan: BoundScan
    sups: dict[str, Result]
    locations: dict[str, Result]
    M: Result
    bound_h1: Result
    bound_h2: Result
    dps: int

    @property
    def holds(self) -> dict[str, bool | None]:
        """``which -> sup <= bound`` (from the scan)."""
        s = self.scan
        return {"h": s.holds_h, "h1": s.holds_h1, "h2": s.holds_h2}

    def _repr_html_(self) -> str:
        rows: list[tuple[str, Any]] = [("u0", str(self.u0))]
        for w, r in self.sups.items():
            rows += _result_rows(f"sup |{w}|", r)
            rows.append((f"at u ({w})", f"{_shown(self.locations[w], 12, self.dps)} "
                                        f"[{self.scan.sup(w).where}]"))  # type: ignore[arg-type, union-attr]
        rows += [*_result_rows("M(u0)", self.M), *_result_rows("bound h1", self.bound_h1),
                 *_result_rows("bound h2", self.bound_h2),
                 ("holds", ", ".join(f"{k}: {v}" for k, v in self.holds.items()))]
        return html_table(rows, caption="h-function bounds (Sup. Sec. III)")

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
from typing import TYPE_CHECKING, Any

from riemann_tre.core.display import html_table
from riemann_tre.core.result import Result, enclosing_string, with_relative

if TYPE_CHECKING:
    from riemann_tre.api.surface import Surface
    from riemann_tre.effects.annotations import Annotation, Check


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
        return html_table(rows, caption="Monster flip (Eq. 8)")


@dataclass(frozen=True)
class Flip:
    r"""The Dzhanibekov effect on a rotating trajectory (Eq. 7, Sup. Sec. IV).

    Attributes
    ----------
    surface : Surface
    precession : Result
        :math:`\Delta\phi(c) = F(0) = \int_0^1\omega` between two flips (rigorous).
    turns : Result
        :math:`\Delta\phi/2\pi`, the turns about the intermediate axis during one flip.

    What the installed plug-ins say about :math:`\Delta\phi` is :attr:`annotation` (with
    ``paper_checks``: the paper's approximation, :attr:`approx`).
    """

    surface: Surface
    precession: Result
    turns: Result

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

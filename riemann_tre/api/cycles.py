r"""Cycles of a :class:`~riemann_tre.api.surface.Surface` that know their surface.

:class:`Cycle` is a :class:`riemann_tre.geometry.cycles.Chain` (the same frozen data: pieces,
name, description) that also keeps the surface it lives on, so that it can integrate
:math:`\omega` over itself, intersect another cycle, and show itself in a notebook: an HTML
table of its pieces and sheets, and the picture of Fig. 3 with the cycle drawn.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from fractions import Fraction
from typing import TYPE_CHECKING, Any, Protocol

import mpmath

from riemann_tre.core.display import number
from riemann_tre.core.errors import DomainError
from riemann_tre.core.precision import working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.cycles import Chain
from riemann_tre.geometry.paths import Arc, Segment

if TYPE_CHECKING:
    from riemann_tre.geometry.params import Parameters


class OnSurface(Protocol):
    """What a :class:`Cycle` needs of the :class:`~riemann_tre.api.surface.Surface` it lies
    on: its parameters and its picture (cycles sit below the surface: they do not import
    it)."""

    @property
    def params(self) -> Parameters: ...

    def plot_png(self, u: Any = None, dpi: int = 80) -> bytes: ...

#: The names :meth:`~riemann_tre.api.surface.Surface.cycle` accepts, with the paper's symbol.
CYCLE_NAMES = {"delta": "\u03b4", "delta-tilde": "\u03b4\u0303", "sigma": "\u03c3",
               "gamma": "\u03b3"}


@dataclass(frozen=True)
class Cycle(Chain):
    r"""A chain of lifted paths on a given surface (a cycle when it closes).

    Attributes
    ----------
    pieces, name, description
        As :class:`~riemann_tre.geometry.cycles.Chain`.
    surface : Surface
        The surface it lies on.
    radius : number or None
        The radius of :math:`\delta` or :math:`\tilde\delta` (the point ``u`` of
        :math:`\gamma`), exact as given; ``None`` for :math:`\sigma`.

    Examples
    --------
    On a rotating trajectory (:math:`\beta = -1/6`) the circle :math:`\tilde\delta` of radius
    :math:`|\beta|/2` crosses the cut :math:`[\beta, 0]` once per turn (at :math:`x = \beta/2`)
    and changes sheet there; it closes only after two turns:

    >>> from riemann_tre import Surface
    >>> s = Surface("12.54", "0.06", "0.01")
    >>> dt = s.cycle("delta-tilde")
    >>> for part, sheet in dt.sheets():
    ...     print(f"{sheet:+d}  {part}")
    +1  arc |x - 0| = 0.0833, 0.0 -> 0.5 turns
    -1  arc |x - 0| = 0.0833, 0.5 -> 1.5 turns
    +1  arc |x - 0| = 0.0833, 1.5 -> 2.0 turns
    >>> dt.closed()
    True

    :math:`(\delta, \sigma)` is a basis of the homology of the torus:

    >>> s.cycle("sigma").intersection(s.cycle("delta"))
    1
    """

    surface: OnSurface | None = field(default=None, compare=False, repr=False)
    radius: Any = field(default=None, compare=False)

    @classmethod
    def of(cls, chain: Chain, surface: OnSurface, radius: Any = None) -> Cycle:
        """Attach ``surface`` to a chain of :mod:`riemann_tre.geometry.cycles`."""
        data = {f.name: getattr(chain, f.name) for f in fields(chain)}
        return cls(**data, surface=surface, radius=radius)

    def _surface(self) -> OnSurface:
        if self.surface is None:
            raise ValueError("this cycle was made without a surface")
        return self.surface

    def at(self, dps: int | None = None) -> Chain:
        r"""The chain with its end points at the working precision of ``dps`` digits.

        :math:`\sigma` starts at the branch point :math:`\beta` for ``c < 0``, a number that is
        rounded when the chain is made; it is made again here, so that a path integral at
        ``dps`` digits starts exactly (to that precision) at the branch point. The circles
        keep their radius as given and are returned unchanged.
        """
        if self.name != "sigma":
            return self
        from riemann_tre.geometry.cycles import sigma

        with working_dps(dps):
            return sigma(self._surface().params)

    def period(self, *, dps: int | None = None) -> Result:
        r""":math:`\oint\omega` over this chain by tanh-sinh path integration (an estimate;
        :meth:`~riemann_tre.api.surface.Surface.period` gives the rigorous closed forms)."""
        from riemann_tre.integrals.periods import chain_period

        s = self._surface()
        return chain_period(s.params, self.at(dps), dps=dps)

    def intersection(self, other: Chain) -> int:
        r"""The intersection number :math:`\langle \text{self}, \text{other}\rangle`, from the
        geometry (:func:`riemann_tre.geometry.cycles.intersection_number`)."""
        from riemann_tre.geometry.cycles import intersection_number

        s = self._surface()
        if isinstance(other, Cycle) and other.surface is not None and other.surface != s:
            raise DomainError(f"the cycles lie on different surfaces: {s!r}, {other.surface!r}")
        with working_dps(30):
            return intersection_number(s.params, self, other)

    def closed(self) -> bool:
        """Whether the chain ends where it starts, on the same sheet."""
        with working_dps(30):
            return self.is_closed(self._surface().params)

    def sheets(self) -> list[tuple[str, int]]:
        """``(piece, sheet)`` for each part on one sheet (split at the cut crossings)."""
        with working_dps(30):
            return [(_describe(sp.piece), sp.sheet)
                    for sp in self.sheeted(self._surface().params)]

    # Jupyter ------------------------------------------------------------------------------
    def _repr_html_(self) -> str:
        from riemann_tre.core.display import html_table

        sheet_name = {1: "upper", -1: "lower"}
        rows: list[tuple[str, Any]] = [("description", self.description)]
        if self.radius is not None:
            rows.append(("radius" if self.name != "gamma" else "u", str(self.radius)))
        rows += [(f"part {i + 1}", f"{what} on the {sheet_name[sh]} sheet")
                 for i, (what, sh) in enumerate(self.sheets())]
        rows.append(("closed", str(self.closed())))
        symbol = CYCLE_NAMES.get(self.name, self.name)
        return html_table(rows, caption=f"{symbol} on {self._surface()!r}")

    def _repr_png_(self) -> bytes | None:
        if self.name not in ("delta", "delta-tilde", "gamma") or self.radius is None:
            return None  # sigma: the table says it all
        return self._surface().plot_png(self.radius)

    def __str__(self) -> str:
        return f"{self.name}: {self.description}"


def _describe(piece: Any) -> str:
    def n(z: Any) -> str:
        if isinstance(z, Fraction | int | str):
            return number(Fraction(z))
        return str(mpmath.nstr(mpmath.mpmathify(z), 6))

    if isinstance(piece, Segment):
        return f"segment {n(piece.start_point)} -> {n(piece.end_point)}"
    if isinstance(piece, Arc):
        return (f"arc |x - {n(piece.center)}| = {n(piece.radius)}, "
                f"{n(piece.start)} -> {n(piece.stop)} turns")
    return type(piece).__name__

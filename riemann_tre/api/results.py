r"""Named results of the :class:`~riemann_tre.api.surface.Surface` methods, with rich reprs.

The library functions behind :meth:`Surface.residues`, :meth:`Surface.u_loop` and
:meth:`Surface.c_loop` return dictionaries; here they become frozen dataclasses with named
fields. The solutions of the effects (:class:`~riemann_tre.effects.tre.TwistSolution`,
:class:`~riemann_tre.effects.monster.MonsterSolution`) are wrapped, not copied: every
attribute of the solution is reachable on the wrapper (``twist.epsilon``, ``twist.bounds``),
and the wrapper adds the HTML table a notebook shows.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import mpmath

from riemann_tre.api.display import html_table, number, result_rows
from riemann_tre.core.precision import resolve_dps
from riemann_tre.core.result import Result

if TYPE_CHECKING:
    from riemann_tre.api.surface import Surface


def _get(out: Any, key: str, default: Any = None) -> Any:
    """``out[key]`` for a mapping, ``out.key`` otherwise (the library may return either)."""
    if isinstance(out, Mapping):
        return out.get(key, default)
    return getattr(out, key, default)


def _value(x: Any, dps: int) -> str:
    if x is None:
        return "-"
    if isinstance(x, Result):
        return number(x, dps)
    return str(mpmath.nstr(x, dps))


@dataclass(frozen=True)
class Residues:
    r"""The residues of :math:`\omega` (:func:`riemann_tre.integrals.residues.residue_sum`).

    Attributes
    ----------
    residues : dict of str to Result
        ``"inf+"``, ``"inf-"`` (at :math:`\infty_\pm`, exactly :math:`\mp i`) and, on the
        separatrix, ``"0+"``, ``"0-"`` (:math:`\pm 1/\sqrt{ab}`).
    total : mpmath number
        Their sum (zero by the residue theorem, to the error).
    error : mpmath.mpf
        Sum of the errors (estimates).
    dps : int

    Examples
    --------
    >>> import mpmath
    >>> from riemann_tre import Surface
    >>> r = Surface("12.54", "0.06").residues(dps=20)   # the separatrix: a pole over x = 0
    >>> for k, v in r.residues.items():
    ...     print(k, mpmath.nstr(mpmath.chop(v.value, 1e-18), 15))
    inf+ (0.0 - 1.0j)
    inf- (0.0 + 1.0j)
    0+ 1.15285743977679
    0- -1.15285743977679
    >>> print(mpmath.nstr(1 / mpmath.sqrt(mpmath.mpf("12.54") * mpmath.mpf("0.06")), 15))
    1.15285743977679
    """

    residues: dict[str, Result]
    total: Any
    error: Any
    dps: int

    @classmethod
    def of(cls, out: Any, surface: Surface, dps: int | None) -> Residues:
        return cls(dict(_get(out, "residues")), _get(out, "sum"), _get(out, "error"),
                   resolve_dps(dps))

    def __getitem__(self, key: str) -> Result:
        return self.residues[key]

    def _repr_html_(self) -> str:
        rows: list[tuple[str, Any]] = [(f"Res at {k}", _value(r, self.dps))
                                       for k, r in self.residues.items()]
        rows.append(("sum", f"{mpmath.nstr(self.total, 3)} (error {mpmath.nstr(self.error, 3)})"))
        return html_table(rows, caption="residues of \u03c9")


@dataclass(frozen=True)
class ULoop:
    r"""Continuation of :math:`F` round :math:`|u| = r`
    (:func:`riemann_tre.integrals.monodromy.u_loop`).

    Attributes
    ----------
    radius, turns
        The loop.
    jump : mpmath number
        :math:`F(re^{2\pi i\,turns}) - F(r)`, integrated along the loop.
    error : mpmath.mpf
        Estimated error of ``jump``.
    end_sheet : int
        The sheet the continuation ends on.
    period, log_return : mpmath number or None
        For :math:`r > |\beta|`: :math:`\oint_\delta\omega` and the change of :math:`F + k\ln u`
        (0 by Picard-Lefschetz).
    closed_form : mpmath number or None
        For :math:`r < |\beta|`: :math:`2(F(0) - F(r))` (one turn) or 0 (even turns).
    difference : mpmath number or None
        ``jump`` minus its prediction.
    """

    radius: Any
    turns: int
    jump: Any
    error: Any
    end_sheet: int
    period: Any = None
    log_return: Any = None
    closed_form: Any = None
    difference: Any = None
    dps: int = 30

    @classmethod
    def of(cls, out: Any, surface: Surface, dps: int | None) -> ULoop:
        keys = ("radius", "turns", "jump", "error", "end_sheet", "period", "log_return",
                "closed_form", "difference")
        return cls(**{k: _get(out, k) for k in keys}, dps=resolve_dps(dps))

    def _repr_html_(self) -> str:
        d = self.dps
        rows: list[tuple[str, Any]] = [
            ("loop", f"|u| = {self.radius}, {self.turns} turn(s)"),
            ("jump of F", _value(self.jump, d)), ("error", _value(self.error, 3)),
            ("end sheet", f"{self.end_sheet:+d}"),
        ]
        for name in ("period", "log_return", "closed_form", "difference"):
            v = getattr(self, name)
            if v is not None:
                rows.append((name.replace("_", " "), _value(v, d if name != "difference" else 3)))
        return html_table(rows, caption="monodromy of F in u")


@dataclass(frozen=True)
class CLoop:
    r"""Monodromy of the periods while ``c`` turns once round 0
    (:func:`riemann_tre.integrals.monodromy.c_loop`).

    Attributes
    ----------
    matrix : list of list of int
        The monodromy matrix on :math:`(\Pi_\delta, \Pi_\sigma)`, rounded from ``raw``.
    predicted : list of list of int
        :math:`T^2` of Picard-Lefschetz from the geometric intersection numbers.
    raw : list of list
        The real solution before rounding; ``residual`` its distance to the integers.
    intersection_sigma_delta : int
    max_step : mpmath.mpf
        The largest change of a period between two steps, relative to :math:`|\Pi_\delta|`.
    steps : int
    radius : mpmath number
    periods_start, periods_end : tuple
        :math:`(\Pi_\delta, \Pi_\sigma)` before and after the loop.
    """

    matrix: list[list[int]]
    predicted: list[list[int]]
    raw: Any
    residual: Any
    intersection_sigma_delta: int
    max_step: Any
    steps: int
    radius: Any
    periods_start: Any
    periods_end: Any
    dps: int = 30

    @classmethod
    def of(cls, out: Any, surface: Surface, dps: int | None) -> CLoop:
        keys = ("matrix", "predicted", "raw", "residual", "intersection_sigma_delta",
                "max_step", "steps", "radius", "periods_start", "periods_end")
        return cls(**{k: _get(out, k) for k in keys}, dps=resolve_dps(dps))

    @property
    def agrees(self) -> bool:
        """Whether the computed matrix is the predicted one."""
        return bool(self.matrix == self.predicted)

    def _repr_html_(self) -> str:
        rows: list[tuple[str, Any]] = [
            ("matrix", str(self.matrix)), ("predicted (Picard-Lefschetz)", str(self.predicted)),
            ("residual", _value(self.residual, 3)), ("max step", _value(self.max_step, 3)),
            ("<\u03c3, \u03b4>", str(self.intersection_sigma_delta)),
            ("steps", str(self.steps)), ("radius", _value(self.radius, 8)),
        ]
        return html_table(rows, caption="monodromy of the periods in c")


class _Wrapped:
    """A solution of the library with every attribute forwarded (``self.solution``)."""

    __slots__ = ("solution",)

    def __init__(self, solution: Any) -> None:
        object.__setattr__(self, "solution", solution)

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
    ``epsilon``, ``u``, ``region``, ``bounds``, ``evidence``, ``params``)."""

    def _repr_html_(self) -> str:
        s = self.solution
        rows: list[tuple[str, Any]] = [*result_rows("\u03b5_S", s.epsilon),
                                       ("u_S = sin\u00b2 \u03b5_S", number(s.u)),
                                       ("region", s.region)]
        for name, b in s.bounds.items():
            holds = b.get("holds") if isinstance(b, Mapping) else None
            statement = b.get("statement", "") if isinstance(b, Mapping) else ""
            rows.append((name, f"holds = {holds}: {statement}"))
        return html_table(rows, caption="tennis racket effect (Theorem 1)")


class MonsterFlip(_Wrapped):
    r"""The Monster flip (:class:`riemann_tre.effects.monster.MonsterSolution`: ``epsilon``,
    ``u``, ``region``, ``approx``)."""

    def _repr_html_(self) -> str:
        s = self.solution
        rows: list[tuple[str, Any]] = [*result_rows("\u03b5", s.epsilon),
                                       ("u = sin\u00b2 \u03b5", number(s.u)),
                                       ("region", s.region),
                                       ("approximation (Sup. Sec. V)", _value(s.approx, 10))]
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
    """

    surface: Surface
    precession: Result
    turns: Result

    def _repr_html_(self) -> str:
        rows = [*result_rows("\u0394\u03c6", self.precession),
                ("turns \u0394\u03c6/2\u03c0", number(self.turns))]
        return html_table(rows, caption=f"Dzhanibekov flip on {self.surface!r}")

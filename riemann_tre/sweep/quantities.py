r"""The quantities a sweep can compute, one registry entry each.

A quantity names the axes it needs, its definition (stored with the data) and a function that
evaluates one *chunk* of points (one array per axis) at ``dps`` digits. Every point gets a value,
an error and a status, so that a point without a solution or outside a function's domain never
stops the sweep:

==========  ===============================================================================
status      meaning
==========  ===============================================================================
0 ok        ``value`` is the quantity, ``error`` bounds its absolute error (see ``rigorous``)
1 none      the equation has no solution at this point
            (:class:`~riemann_tre.core.errors.NoSolutionError`)
2 refused   the library refused the point (outside the quantity's domain, precision not met);
            the message says why
3 failed    an unexpected exception at this point (a bug, not a refusal): the message is its
            type and text; the chunk's other points are kept
-1          not computed yet (only in a store whose sweep was interrupted)
==========  ===============================================================================

Every point is computed at its exact coordinates (:func:`riemann_tre.sweep.exact.number`: the
decimal typed, the rational of a linear axis), never at a double. ``text`` is the value with
the digits its error supports and ``error`` a bound on ``|text - true value|``, the rounding of
the decimal included (:func:`riemann_tre.core.result.enclosing`, read as a double rounded up).
``value`` is a double-precision *display copy* of the value, and ``value_error`` bounds
``|value - true value|`` (the rounding to a double plus the error, rounded up).

The axis ``c_norm`` may replace ``c``: :math:`c = c_\mathrm{norm}\, b\, e^{-2\pi\sqrt{ab} - m}`,
:math:`m = M(1/2)`, the hypothesis of Theorem 1 being :math:`|c_\mathrm{norm}| < 1`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Any

import mpmath

from riemann_tre.core.errors import NoSolutionError, RiemannTREError
from riemann_tre.core.numbers import to_mpf
from riemann_tre.core.precision import working_dps
from riemann_tre.core.result import Result, enclosing, exact_fraction_of
from riemann_tre.geometry.params import Parameters
from riemann_tre.sweep.exact import fraction, number

if TYPE_CHECKING:  # numpy loads with the first evaluation (the CLI builds its parser without)
    import numpy as np

OK, NO_SOLUTION, REFUSED, FAILED, MISSING = 0, 1, 2, 3, -1
STATUS_NAMES = {OK: "ok", NO_SOLUTION: "no solution", REFUSED: "refused", FAILED: "failed",
                MISSING: "missing"}
#: Characters kept of a refusal message in the store.
MESSAGE_CHARS = 160


@dataclass
class ChunkResult:
    """The results of one chunk, one entry per point."""

    value: np.ndarray  # float64 (NaN where not ok): a display copy of the value
    text: list[str]  # the value as a decimal string with the digits its error supports
    error: np.ndarray  # float64: bounds |text - true value| (rounded up)
    status: np.ndarray  # int8
    label: list[str]  # a region or other tag ("" if none)
    message: list[str]
    value_error: np.ndarray | None = None  # float64: bounds |value - true value| (rounded up)

    @classmethod
    def empty(cls, n: int) -> ChunkResult:
        import numpy as np

        return cls(np.full(n, np.nan), [""] * n, np.full(n, np.nan), np.zeros(n, dtype=np.int8),
                   [""] * n, [""] * n, np.full(n, np.nan))


@dataclass(frozen=True)
class Quantity:
    """A sweepable quantity."""

    name: str
    axes: tuple[str, ...]  # required axes ("c" may be given as "c_norm")
    definition: str
    rigorous: bool
    evaluate: Callable[[dict[str, np.ndarray], int], ChunkResult]
    #: The stored variables: a double-precision map keeps no decimal text, label or message
    #: (a 2000 x 2000 grid of 160-character messages would take 2.5 GB).
    fields: tuple[str, ...] = ("value", "value_error", "text", "error", "status", "label",
                               "message")
    #: CF ``units`` of the value ("1": a pure number, "rad": an angle) and its ``long_name``
    #: (default: the name)
    units: str = "1"
    long_name: str = ""

    def __post_init__(self) -> None:
        if not self.long_name:
            object.__setattr__(self, "long_name", self.name)


def c_max(a: Any, b: Any, dps: int) -> mpmath.mpf:
    r""":math:`b\,e^{-2\pi\sqrt{ab} - M(1/2)}`, the bound of Theorem 1's hypothesis on ``|c|``."""
    from riemann_tre.effects.tre import M

    m = M("0.5", dps=dps + 10).value
    with working_dps(dps + 10):
        a, b = mpmath.mpf(a), mpmath.mpf(b)
        return b * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(a * b) - m)


def _c_of(pt: dict[str, Any], dps: int) -> Any:
    """The point's ``c``: exact from ``c``; from ``c_norm`` the product ``c_norm * c_T(a, b)``,
    which is transcendental and is rounded to ``dps + 10`` digits (a relative change of at most
    ``10^-(dps + 10)`` of ``c``; the stored error is that of the quantity at this ``c``: the
    closing sample of issue 20, which formed ``c_norm * c_T`` in Arb, found no value outside
    it)."""
    if "c" in pt:
        return pt["c"]
    if "c_norm" in pt:
        if fraction(str(pt["c_norm"])) == 0:
            return 0
        with working_dps(dps + 10):
            return to_mpf(pt["c_norm"]) * c_max(pt["a"], pt["b"], dps)
    return 0


def params_of(pt: dict[str, Any], dps: int) -> Parameters:
    """The :class:`~riemann_tre.geometry.params.Parameters` of a point (``c`` from ``c`` or
    ``c_norm``); the coordinates are exact (decimal strings or Fractions, see
    :func:`riemann_tre.sweep.exact.number`)."""
    return Parameters(pt["a"], pt["b"], _c_of(pt, dps))


def up_double(q: Fraction) -> float:
    """The smallest double >= ``q >= 0`` (``inf`` beyond the double range)."""
    try:
        f = float(q)
    except OverflowError:
        return math.inf
    if Fraction(f) < q:
        f = math.nextafter(f, math.inf)
    return f


def stored(r: Result) -> tuple[float, float, str, float]:
    """The stored columns of a result: ``value`` (the nearest double, a display copy),
    ``value_error`` (bounds ``|value - true|``), ``text`` and ``error`` (bounds
    ``|text - true|``), both bounds exact and rounded up (issue 20)."""
    text, err_text = enclosing(r.value, r.error, r.dps)
    error = up_double(Fraction(err_text))
    x = exact_fraction_of(r.value)
    value = float(r.value)
    if math.isfinite(value):
        value_error = up_double(abs(Fraction(value) - x) + exact_fraction_of(abs(r.error)))
    else:
        value_error = math.inf
    return value, value_error, str(text), error


def _pointwise(fn: Callable[[dict[str, Any], int], tuple[Result, str]]
               ) -> Callable[[dict[str, np.ndarray], int], ChunkResult]:
    """Evaluate ``fn`` point by point at the exact coordinates, mapping the library's
    refusals to a status and any other exception to that point's failure (status 3)."""

    def evaluate(cols: dict[str, np.ndarray], dps: int) -> ChunkResult:
        n = len(next(iter(cols.values())))
        out = ChunkResult.empty(n)
        assert out.value_error is not None
        for i in range(n):
            pt = {k: number(str(v[i])) for k, v in cols.items()}
            try:
                r, label = fn(pt, dps)
                value, value_error, text, error = stored(r)
            except NoSolutionError as exc:
                out.status[i], out.message[i] = NO_SOLUTION, str(exc)[:MESSAGE_CHARS]
                continue
            except RiemannTREError as exc:
                out.status[i], out.message[i] = REFUSED, str(exc)[:MESSAGE_CHARS]
                continue
            except Exception as exc:  # a bug at one point: record it, keep the others
                out.status[i] = FAILED
                out.message[i] = failure_message(exc)
                continue
            out.value[i], out.value_error[i], out.text[i], out.error[i] = (value, value_error,
                                                                           text, error)
            out.label[i] = label
        return out

    return evaluate


def failure_message(exc: BaseException) -> str:
    """What the store keeps of an unexpected exception: its type and text."""
    return f"{type(exc).__name__}: {exc}"[:MESSAGE_CHARS]


def _eps_s(pt: dict[str, float], dps: int) -> tuple[Result, str]:
    from riemann_tre.effects.tre import twist_defect

    s = twist_defect(params_of(pt, dps), dps=dps)
    return s.epsilon, s.region


def _u_s(pt: dict[str, float], dps: int) -> tuple[Result, str]:
    from riemann_tre.effects.tre import twist_defect

    s = twist_defect(params_of(pt, dps), dps=dps)
    return s.u, s.region


def _dphi(pt: dict[str, float], dps: int) -> tuple[Result, str]:
    from riemann_tre.effects.deltaphi import delta_phi

    return delta_phi(params_of(pt, dps), pt["eps"], dps=dps), ""


def _dzh_dphi(pt: dict[str, float], dps: int) -> tuple[Result, str]:
    from riemann_tre.effects.dzhanibekov import flip_precession

    return flip_precession(params_of(pt, dps), dps=dps), ""


def _dzh_L(pt: dict[str, float], dps: int) -> tuple[Result, str]:
    from riemann_tre.effects.dzhanibekov import log_constant

    Parameters(pt["a"], pt["b"], 0)  # validates (a, b)
    return log_constant(pt["a"], pt["b"], dps=dps), ""


def _monster_eps(pt: dict[str, float], dps: int) -> tuple[Result, str]:
    from riemann_tre.effects.monster import monster_flip

    s = monster_flip(params_of(pt, dps), dps=dps)
    return s.epsilon, s.region


def _h_margin(pt: dict[str, float], dps: int) -> tuple[Result, str]:
    from riemann_tre.hfunction.h import h

    p = params_of(pt, dps)
    r = h(p, pt["u"], dps=dps)
    from riemann_tre.effects.tre import M

    m = M("0.5", dps=dps)
    with working_dps(dps):
        return Result(m.value - abs(r.value), r.error + m.error, dps, "M(1/2) - |h(u)|",
                      r.rigorous), ""


def _doubles(col: np.ndarray) -> np.ndarray:
    """The doubles nearest the exact texts of a column (each distinct text converted once)."""
    import numpy as np

    uniq, inv = np.unique(col, return_inverse=True)
    return np.array([float(fraction(str(t))) for t in uniq], dtype=float)[inv]


def _twist_psi(cols: dict[str, np.ndarray], dps: int) -> ChunkResult:
    import numpy as np

    from riemann_tre.mechanics.twist_map import twist_grid

    a, b = cols["a"], cols["b"]
    n = len(a)
    out = ChunkResult.empty(n)
    psi0, v0 = _doubles(cols["psi0"]), _doubles(cols["v0"])
    # twist_grid is vectorised over the initial conditions of one body: group by (a, b).
    for ab in sorted({(str(x), str(y)) for x, y in zip(a, b)}):
        sel = (a == ab[0]) & (b == ab[1])
        try:
            Parameters(number(ab[0]), number(ab[1]), 0)
            # double precision by definition (the quantity's definition says so)
            v = twist_grid(float(fraction(ab[0])), float(fraction(ab[1])), psi0[sel], v0[sel])
        except RiemannTREError as exc:
            out.status[sel] = REFUSED
            for i in np.flatnonzero(sel):
                out.message[i] = str(exc)[:MESSAGE_CHARS]
            continue
        except Exception as exc:  # a bug for this body: its points fail, the others stay
            out.status[sel] = FAILED
            for i in np.flatnonzero(sel):
                out.message[i] = failure_message(exc)
            continue
        out.value[sel] = v
    bad = ~np.isfinite(out.value) & (out.status == OK)
    out.status[bad] = REFUSED
    return out


QUANTITIES: dict[str, Quantity] = {q.name: q for q in (
    Quantity("eps_S", ("a", "b", "c"), "symmetric twist defect eps_S: Delta phi(eps_S) = 2 pi "
             "(Eq. 2, Theorem 1), radians", True, _pointwise(_eps_s), units="rad",
             long_name="symmetric twist defect eps_S"),
    Quantity("u_S", ("a", "b", "c"), "u_S = sin^2 eps_S: F(u_S) = 2 pi (Proposition 1)", True,
             _pointwise(_u_s), long_name="u_S = sin^2 eps_S"),
    Quantity("dphi", ("a", "b", "c", "eps"), "Delta phi(eps) = F(sin^2 eps) (Eq. 2-3), radians",
             True, _pointwise(_dphi), units="rad", long_name="Delta phi(eps)"),
    Quantity("dzh_dphi", ("a", "b", "c"), "Dzhanibekov Delta phi(c) = F(0), c > 0 (Eq. 6), "
             "radians", True, _pointwise(_dzh_dphi), units="rad",
             long_name="Dzhanibekov Delta phi(c)"),
    Quantity("dzh_L", ("a", "b"), "L = ln 4b + h0, the exact constant of the Dzhanibekov "
             "asymptote sqrt(ab) Delta phi = L - ln c + o(1)", False, _pointwise(_dzh_L),
             long_name="Dzhanibekov constant L"),
    Quantity("monster_eps", ("a", "b", "c"), "Monster-flip eps: F~(sin^2 eps) = 2 pi (Eq. 7), "
             "radians", True, _pointwise(_monster_eps), units="rad",
             long_name="Monster-flip eps"),
    Quantity("h_margin", ("a", "b", "c", "u"), "M(1/2) - |h(u)|, h = sqrt(ab) F(u) + ln u "
             "(Eq. 5, Sup. Sec. III): >= 0 where the bound of Theorem 1 holds", True,
             _pointwise(_h_margin), long_name="M(1/2) - |h(u)|"),
    Quantity("twist_psi", ("a", "b", "psi0", "v0"), "Delta psi after Delta phi = 2 pi from "
             "(psi0, dpsi/dphi = v0) (Fig. 7), radians; double precision, error not bounded "
             "(about 1e-13 away from the separatrix)", False, _twist_psi,
             fields=("value", "error", "status"), units="rad",
             long_name="Delta psi at Delta phi = 2 pi"),
)}


def check_axes(q: Quantity, names: tuple[str, ...]) -> None:
    """Raise :class:`~riemann_tre.core.errors.ParameterError` unless ``names`` are exactly
    ``q``'s axes."""
    from riemann_tre.core.errors import ParameterError

    want = set(q.axes)
    got = set(names)
    if "c" in want and "c_norm" in got:
        got = (got - {"c_norm"}) | {"c"}
    if got != want or ("c" in names and "c_norm" in names):
        raise ParameterError(f"quantity {q.name} needs the axes {', '.join(q.axes)} (c may be "
                             f"given as c_norm), got {', '.join(names)}")

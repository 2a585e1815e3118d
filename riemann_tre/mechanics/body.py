r"""Rigid bodies: principal moments of inertia :math:`\to (a, b, c)` (main text, Sup. Sec. I, II).

Conventions
-----------
The principal axes are labelled so that :math:`I_x > I_y > I_z` (the paper's convention
:math:`I_z < I_y < I_x`): :math:`z` is the axis of smallest moment (the handle of the racket),
:math:`y` the intermediate, unstable axis and :math:`x` the axis of largest moment. Moments may
be given in any order; the :class:`Body` keeps the *axis mapping* ``axes = (i_x, i_y, i_z)``,
the input index that became :math:`x`, :math:`y` and :math:`z`, and vectors given "in the body
axes of the input ordering" are mapped with it.

.. math::

    a = \frac{I_y}{I_z} - 1 > 0, \qquad b = 1 - \frac{I_y}{I_x} \in (0, 1), \qquad
    c = \frac{2 I_y H}{J^2} - 1 \in [-b, a],

with :math:`H = \sum_k J_k^2/(2 I_k)` and :math:`J = |\mathbf J|` (Sup. Sec. II). A body is
*physical* (a real mass distribution) when the triangle inequality :math:`I_x \le I_y + I_z`
holds.

Every number is kept exact (``fractions.Fraction``; decimal strings such as ``"0.123"``
mean exactly 123/1000), so ``a``, ``b`` and ``c`` are exact rationals and the high-precision
layers see the value the user typed, not the nearest double.

Named bodies (``body("racket")``) come from catalogues that other distributions install
through the entry-point group :data:`BODIES_GROUP`: the library holds no printed data (Table 1
of the paper and the skateboard moments of Sup. Sec. I live in ``paper_checks.printed``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from decimal import Decimal
from fractions import Fraction
from numbers import Rational
from typing import Any

import mpmath

from riemann_tre.core.display import exact_text as exact_text_of
from riemann_tre.core.display import short_text
from riemann_tre.core.errors import ParameterError
from riemann_tre.geometry.params import Parameters

__all__ = [
    "BODIES_GROUP",
    "Body",
    "BodyCatalogue",
    "ab_from_rounded_moments",
    "body",
    "body_names",
    "c_from_energy",
    "c_from_momentum",
    "c_from_omega",
    "exact",
]

AXIS_LABELS = ("x", "y", "z")


def exact(x: Any, name: str = "value") -> Fraction:
    """Convert ``x`` to the exact rational it denotes.

    Decimal strings (``"0.123"``, ``"1e-3"``, ``"3/4"``), integers, fractions and
    ``decimal.Decimal`` are converted exactly; a ``float`` or an ``mpmath.mpf`` becomes the
    binary number it stores. Anything else, non-finite values and booleans raise
    :class:`~riemann_tre.core.errors.ParameterError`.

    Examples
    --------
    >>> exact("0.113")
    Fraction(113, 1000)
    >>> exact(0.5)
    Fraction(1, 2)
    """
    if isinstance(x, bool):
        raise ParameterError(f"{name} must be a real number, got {x!r}")
    try:
        if isinstance(x, Fraction):
            return x
        if isinstance(x, Rational):
            return Fraction(int(x.numerator), int(x.denominator))
        if isinstance(x, str):
            return Fraction(x.strip())
        if isinstance(x, Decimal):
            if not x.is_finite():
                raise ParameterError(f"{name} must be finite, got {x!r}")
            return Fraction(x)
        if isinstance(x, mpmath.mpf):
            if not mpmath.isfinite(x):
                raise ParameterError(f"{name} must be finite, got {x!r}")
            num, den = mpmath.libmp.to_rational(x._mpf_)  # man_exp would drop the sign
            return Fraction(int(num), int(den))
        if isinstance(x, (complex, mpmath.mpc)):
            raise ParameterError(f"{name} must be real, got {x!r}")
        f = float(x)  # numpy scalars and other real numbers
    except ParameterError:
        raise
    except (TypeError, ValueError, ZeroDivisionError, OverflowError) as exc:
        raise ParameterError(f"{name} must be a real number, got {x!r}") from exc
    if f != f or f in (float("inf"), float("-inf")):
        raise ParameterError(f"{name} must be finite, got {x!r}")
    return Fraction(f)


def _display(q: Fraction) -> str | Fraction:
    """A terminating rational as its exact decimal string
    (:func:`riemann_tre.core.display.exact_text`); otherwise the fraction itself."""
    text = exact_text_of(q)
    return q if "/" in text else text


def _vector(v: Sequence[Any], name: str) -> tuple[Fraction, Fraction, Fraction]:
    try:
        comps = list(v)
    except TypeError as exc:
        raise ParameterError(f"{name} must be a vector of 3 real components, got {v!r}") from exc
    if len(comps) != 3:
        raise ParameterError(f"{name} must have 3 components, got {len(comps)}: {v!r}")
    out = tuple(exact(c, f"{name}[{i}]") for i, c in enumerate(comps))
    if all(c == 0 for c in out):
        raise ParameterError(f"{name} must be a non-zero vector, got {v!r}")
    return out  # type: ignore[return-value]


@dataclass(frozen=True)
class Body:
    r"""A rigid body with principal moments :math:`I_x > I_y > I_z > 0` (exact rationals).

    Build it with :meth:`from_moments` (any order), :meth:`from_cuboid` or :meth:`from_ab`
    rather than directly.

    Attributes
    ----------
    Ix, Iy, Iz : Fraction
        The principal moments, largest to smallest.
    axes : tuple of int
        ``(i_x, i_y, i_z)``: the index of the input moment that became :math:`x`, :math:`y`,
        :math:`z`. Vectors "in the input ordering" are mapped with it.
    name : str or None

    Examples
    --------
    >>> s = Body.from_moments("0.012", "0.123", "0.113", name="skate")
    >>> s.axes, s.axis_labels
    ((1, 2, 0), ('z', 'x', 'y'))
    >>> s.a, s.b
    (Fraction(101, 12), Fraction(10, 123))
    """

    Ix: Fraction
    Iy: Fraction
    Iz: Fraction
    axes: tuple[int, int, int] = (0, 1, 2)
    name: str | None = None

    def __post_init__(self) -> None:
        for label in AXIS_LABELS:
            attr = "I" + label
            object.__setattr__(self, attr, exact(getattr(self, attr), attr))
        if not self.Iz > 0:
            raise ParameterError(f"moments of inertia must be > 0, got I_z = {self.Iz}")
        if not self.Ix > self.Iy > self.Iz:
            raise ParameterError(
                "principal moments must satisfy I_x > I_y > I_z (distinct), got "
                f"I_x = {self.Ix}, I_y = {self.Iy}, I_z = {self.Iz}"
            )
        if sorted(self.axes) != [0, 1, 2]:
            raise ParameterError(f"axes must be a permutation of (0, 1, 2), got {self.axes!r}")
        object.__setattr__(self, "axes", tuple(int(i) for i in self.axes))

    # Constructors -----------------------------------------------------------------------
    @classmethod
    def from_moments(cls, I1: Any, I2: Any, I3: Any, name: str | None = None) -> Body:
        """A body from three principal moments in any order.

        Parameters
        ----------
        I1, I2, I3 : number
            Principal moments (exact decimal strings are honoured). They must be positive and
            pairwise distinct: equal moments make the body symmetric, where ``a`` or ``b``
            vanishes and there is no tennis racket effect.
        name : str, optional

        Raises
        ------
        ParameterError
            A moment that is not a positive real number, or two equal moments.
        """
        vals = [exact(v, f"I{i + 1}") for i, v in enumerate((I1, I2, I3))]
        for i, v in enumerate(vals):
            if not v > 0:
                raise ParameterError(f"moments of inertia must be > 0, got I{i + 1} = {v}")
        for i in range(3):
            for j in range(i + 1, 3):
                if vals[i] == vals[j]:
                    raise ParameterError(
                        f"moments must be pairwise distinct (an asymmetric body), got "
                        f"I{i + 1} = I{j + 1} = {short_text(vals[i])}"
                    )
        o = sorted(range(3), key=lambda k: vals[k], reverse=True)
        return cls(vals[o[0]], vals[o[1]], vals[o[2]], (o[0], o[1], o[2]), name)

    @classmethod
    def from_cuboid(cls, h: Any, l: Any, L: Any, mass: Any = 1, name: str | None = None) -> Body:  # noqa: E741
        r"""A homogeneous rectangular cuboid (Sup. Sec. I).

        The moment about the axis along one edge is :math:`m(d_2^2 + d_3^2)/12` with
        :math:`d_2, d_3` the other two edges. For the paper's ordering :math:`h < l < L`:

        .. math::

            I_x = \tfrac{m}{12}(L^2 + l^2),\quad I_y = \tfrac{m}{12}(L^2 + h^2),\quad
            I_z = \tfrac{m}{12}(h^2 + l^2),

        i.e. :math:`x` is normal to the large face, :math:`y` lies in it perpendicular to the
        longest side and :math:`z` is along the longest side. The edges may be given in any
        order; the input ordering of the body is (axis along ``h``, along ``l``, along ``L``).

        Raises
        ------
        ParameterError
            A non-positive edge or mass, or two equal edges.
        """
        dims = [exact(v, n) for v, n in ((h, "h"), (l, "l"), (L, "L"))]
        m = exact(mass, "mass")
        for v, n in zip(dims, ("h", "l", "L"), strict=True):
            if not v > 0:
                raise ParameterError(f"cuboid edges must be > 0, got {n} = {short_text(v)}")
        if not m > 0:
            raise ParameterError(f"mass must be > 0, got mass = {short_text(m)}")
        if len(set(dims)) < 3:
            raise ParameterError(
                "cuboid edges must be pairwise distinct (otherwise two moments are equal), got "
                f"h, l, L = {', '.join(short_text(d) for d in dims)}"
            )
        d2 = [d * d for d in dims]
        moments = [m * (d2[1] + d2[2]) / 12, m * (d2[0] + d2[2]) / 12, m * (d2[0] + d2[1]) / 12]
        return cls.from_moments(moments[0], moments[1], moments[2], name=name or "cuboid")

    @classmethod
    def from_ab(cls, a: Any, b: Any, name: str | None = None) -> Body:
        r"""The body with given :math:`a > 0`, :math:`0 < b < 1`, normalised to :math:`I_y = 1`:
        :math:`I_z = 1/(1 + a)`, :math:`I_x = 1/(1 - b)`.

        Raises
        ------
        ParameterError
            ``a <= 0`` or ``b`` outside ``(0, 1)``.
        """
        A, B = exact(a, "a"), exact(b, "b")
        if not A > 0:
            raise ParameterError(f"a must be > 0 (a = I_y/I_z - 1), got a = {a}")
        if not 0 < B < 1:
            raise ParameterError(f"b must satisfy 0 < b < 1 (b = 1 - I_y/I_x), got b = {b}")
        return cls(1 / (1 - B), Fraction(1), 1 / (1 + A), (0, 1, 2), name)

    # Derived quantities -----------------------------------------------------------------
    @property
    def moments(self) -> tuple[Fraction, Fraction, Fraction]:
        """``(I_x, I_y, I_z)``, largest first."""
        return (self.Ix, self.Iy, self.Iz)

    @property
    def input_moments(self) -> tuple[Fraction, Fraction, Fraction]:
        """The moments in the order they were given."""
        return self.from_principal(self.moments)

    @property
    def axis_labels(self) -> tuple[str, str, str]:
        """For each input index, the principal-axis label (``'x'``, ``'y'`` or ``'z'``)."""
        labels = ["", "", ""]
        for label, i in zip(AXIS_LABELS, self.axes, strict=True):
            labels[i] = label
        return tuple(labels)  # type: ignore[return-value]

    @property
    def a(self) -> Fraction:
        r""":math:`a = I_y/I_z - 1` (exact)."""
        return self.Iy / self.Iz - 1

    @property
    def b(self) -> Fraction:
        r""":math:`b = 1 - I_y/I_x` (exact)."""
        return 1 - self.Iy / self.Ix

    @property
    def ab(self) -> Fraction:
        """The product :math:`ab` that controls the twist defect (Theorem 1)."""
        return self.a * self.b

    @property
    def physical(self) -> bool:
        r"""Triangle inequality :math:`I_x \le I_y + I_z` of a real mass distribution."""
        return self.Ix <= self.Iy + self.Iz

    def parameters(self, c: Any = 0) -> Parameters:
        """The validated :class:`~riemann_tre.geometry.params.Parameters` ``(a, b, c)`` of this
        body.

        ``a`` and ``b`` are passed exactly (as decimal strings when they terminate).
        """
        cc = exact(c, "c") if not isinstance(c, str) else c
        if isinstance(cc, Fraction):
            cc = _display(cc)
        return Parameters(_display(self.a), _display(self.b), cc)

    def to_principal(self, v: Sequence[Any]) -> tuple[Any, Any, Any]:
        """Components ``(v_x, v_y, v_z)`` of a vector given in the input ordering."""
        vv = list(v)
        if len(vv) != 3:
            raise ParameterError(f"a body vector must have 3 components, got {v!r}")
        return (vv[self.axes[0]], vv[self.axes[1]], vv[self.axes[2]])

    def from_principal(self, v: Sequence[Any]) -> tuple[Any, Any, Any]:
        """The inverse of :meth:`to_principal`: ``(v_x, v_y, v_z)`` back to the input ordering."""
        out: list[Any] = [None, None, None]
        for k, i in enumerate(self.axes):
            out[i] = v[k]
        return (out[0], out[1], out[2])

    def __str__(self) -> str:
        """The moments as short decimals (:func:`riemann_tre.core.display.short_text`: exact
        when short, else the shortest correctly rounded decimal that round-trips; the body keeps
        the exact rationals) and ``a``, ``b`` to six digits."""
        nm = f"{self.name}: " if self.name else ""
        return (
            f"Body({nm}I_x={short_text(self.Ix)}, I_y={short_text(self.Iy)}, "
            f"I_z={short_text(self.Iz)}; a={float(self.a):.6g}, b={float(self.b):.6g})"
        )


# Trajectory parameter c -----------------------------------------------------------------------
def _check_c(body: Body, c: Fraction, what: str) -> Fraction:
    if not -body.b <= c <= body.a:
        raise ParameterError(
            f"{what} gives c = {float(c):.6g}, outside the physical range "
            f"[-b, a] = [{float(-body.b):.6g}, {float(body.a):.6g}] "
            "(J^2/(2 I_x) <= H <= J^2/(2 I_z))"
        )
    return c


def c_from_energy(body: Body, H: Any, J: Any) -> Fraction:
    r""":math:`c = 2 I_y H / J^2 - 1` (Eq. 1, Sup. Sec. II), exact.

    Parameters
    ----------
    body : Body
    H : number
        Rotational energy, :math:`J^2/(2I_x) \le H \le J^2/(2I_z)`.
    J : number
        Modulus of the angular momentum, non-zero.

    Raises
    ------
    ParameterError
        ``J = 0`` or ``(H, J)`` outside the physical range (``c`` not in ``[-b, a]``).
    """
    HH, JJ = exact(H, "H"), exact(J, "J")
    if JJ == 0:
        raise ParameterError("J must be non-zero (c = 2 I_y H/J^2 - 1 is undefined at J = 0)")
    return _check_c(body, 2 * body.Iy * HH / (JJ * JJ) - 1, f"H = {H}, J = {J}")


def c_from_momentum(body: Body, Jvec: Sequence[Any]) -> Fraction:
    r""":math:`c = I_y \sum_k J_k^2/I_k \,/\, |\mathbf J|^2 - 1`, exact.

    ``Jvec`` is the angular momentum in the body axes *of the input ordering* of ``body``
    (mapped to :math:`(J_x, J_y, J_z)` with ``body.axes``).

    Examples
    --------
    >>> b = Body.from_moments(3, 2, 1)
    >>> c_from_momentum(b, (0, 1, 0)), c_from_momentum(b, (1, 0, 0)), c_from_momentum(b, (0, 0, 1))
    (Fraction(0, 1), Fraction(-1, 3), Fraction(1, 1))
    """
    Jx, Jy, Jz = body.to_principal(_vector(Jvec, "J"))
    J2 = Jx * Jx + Jy * Jy + Jz * Jz
    twoH = Jx * Jx / body.Ix + Jy * Jy / body.Iy + Jz * Jz / body.Iz
    return _check_c(body, body.Iy * twoH / J2 - 1, f"J = {tuple(Jvec)!r}")


def c_from_omega(body: Body, Wvec: Sequence[Any]) -> Fraction:
    r"""``c`` from the angular velocity :math:`\boldsymbol\Omega` in the input ordering,
    via :math:`J_k = I_k\Omega_k` and :func:`c_from_momentum`."""
    W = body.to_principal(_vector(Wvec, "Omega"))
    J = tuple(I * w for I, w in zip(body.moments, W, strict=True))
    return c_from_momentum(body, body.from_principal(J))


# Named bodies -----------------------------------------------------------------------------------
#: Entry-point group of body catalogues; each entry point loads to a :class:`BodyCatalogue`.
BODIES_GROUP = "riemann_tre.bodies"


@dataclass(frozen=True)
class BodyCatalogue:
    """Named bodies provided by a distribution (entry-point group :data:`BODIES_GROUP`).

    Attributes
    ----------
    bodies : mapping of str to callable
        Canonical name -> a function of no argument returning the :class:`Body`.
    aliases : mapping of str to str
        Other spellings -> canonical name.
    """

    bodies: Mapping[str, Callable[[], Body]]
    aliases: Mapping[str, str] = field(default_factory=dict)


def _key(name: str) -> str:
    return str(name).strip().lower().replace(" ", "").replace("_", "").replace("-", "")


def _catalogues() -> list[BodyCatalogue]:
    from importlib.metadata import entry_points

    out = []
    for ep in sorted(entry_points(group=BODIES_GROUP), key=lambda e: e.name):
        cat = ep.load()
        if not isinstance(cat, BodyCatalogue):
            raise TypeError(f"entry point {ep.name} = {ep.value!r} of group {BODIES_GROUP!r} "
                            "is not a riemann_tre.mechanics.body.BodyCatalogue")
        out.append(cat)
    return out


def body_names() -> list[str]:
    """The canonical names of the installed named bodies, in catalogue order."""
    return [n for cat in _catalogues() for n in cat.bodies]


def body(name: str) -> Body:
    """The named body ``name`` of an installed catalogue (case, blanks, ``_`` and ``-``
    ignored).

    With ``paper_checks`` installed the names are the rows of Table 1 of the paper:
    ``racket``, ``book``, ``phone``, ``wingnut``, ``skateboard`` (printed ``a`` and ``b``).

    Raises
    ------
    ParameterError
        An unknown name; the message lists the allowed ones.
    """
    key = _key(name)
    cats = _catalogues()
    for cat in cats:
        table = {_key(n): f for n, f in cat.bodies.items()}
        k = {_key(a): _key(t) for a, t in cat.aliases.items()}.get(key, key)
        if k in table:
            return table[k]()
    allowed = ", ".join(n for cat in cats for n in cat.bodies) or "(no body catalogue installed)"
    raise ParameterError(f"unknown body {name!r}; allowed: {allowed}")


def _half_ulp(s: str) -> Fraction:
    """Half a unit in the last printed decimal place of a decimal string such as ``"0.012"``."""
    t = s.strip().lower()
    mant, _, e = t.partition("e")
    frac = mant.partition(".")[2]
    return Fraction(1, 2) * Fraction(10) ** (-len(frac) + (int(e) if e else 0))


def ab_from_rounded_moments(
    Ix: str, Iy: str, Iz: str
) -> dict[str, tuple[Fraction, Fraction]]:
    r"""The exact ranges of :math:`a`, :math:`b`, :math:`ab` allowed by rounded printed moments.

    Each printed moment ``s`` stands for the interval ``s +/- half a unit of its last digit``
    (``"0.012"`` is :math:`[0.0115, 0.0125]`). :math:`a = I_y/I_z - 1` and
    :math:`b = 1 - I_y/I_x` are monotone in each moment, so the ranges are exact:

    .. math::

        a \in \Big[\frac{I_y^-}{I_z^+} - 1,\ \frac{I_y^+}{I_z^-} - 1\Big],\qquad
        b \in \Big[1 - \frac{I_y^+}{I_x^-},\ 1 - \frac{I_y^-}{I_x^+}\Big].

    Parameters
    ----------
    Ix, Iy, Iz : str
        The moments as printed (decimal strings, largest first).

    Returns
    -------
    dict
        ``{"a": (lo, hi), "b": (lo, hi), "ab": (lo, hi)}`` as exact fractions.

    Examples
    --------
    The skateboard moments printed in Sup. Sec. I of the paper:

    >>> r = ab_from_rounded_moments("0.123", "0.113", "0.012")
    >>> [round(float(v), 4) for v in r["a"]], [round(float(v), 4) for v in r["b"]]
    ([8.0, 8.8696], [0.0735, 0.0891])
    """
    lo, hi = [], []
    for name, s in (("I_x", Ix), ("I_y", Iy), ("I_z", Iz)):
        if not isinstance(s, str):
            raise ParameterError(f"{name} must be the printed decimal string, got {s!r}")
        v, h = exact(s, name), _half_ulp(s)
        if not v - h > 0:
            raise ParameterError(f"{name} = {s} does not determine a positive moment")
        lo.append(v - h)
        hi.append(v + h)
    if not (lo[0] > hi[1] and lo[1] > hi[2]):
        raise ParameterError(
            f"the rounding intervals of I_x, I_y, I_z = {Ix}, {Iy}, {Iz} overlap: the order "
            "I_x > I_y > I_z is not determined"
        )
    a = (lo[1] / hi[2] - 1, hi[1] / lo[2] - 1)
    b = (1 - hi[1] / lo[0], 1 - lo[1] / hi[0])
    # ab = (I_y/I_z - 1)(1 - I_y/I_x) increases with I_x and decreases with I_z; in I_y it is a
    # concave quadratic with vertex (I_x + I_z)/2: minimum at an end of the I_y interval,
    # maximum at the vertex clamped to the interval.
    def f(y: Fraction, x: Fraction, z: Fraction) -> Fraction:
        return (y / z - 1) * (1 - y / x)

    ab_lo = min(f(lo[1], lo[0], hi[2]), f(hi[1], lo[0], hi[2]))
    y_star = min(max((hi[0] + lo[2]) / 2, lo[1]), hi[1])
    ab = (ab_lo, f(y_star, hi[0], lo[2]))
    return {"a": a, "b": b, "ab": ab}

r"""The front door for a rigid body: :class:`~riemann_tre.api.body.Body`, moments of
inertia and a state.

.. math::

    a = \frac{I_y}{I_z} - 1, \qquad b = 1 - \frac{I_y}{I_x}, \qquad
    c = \frac{2 I_y H}{J^2} - 1 \qquad\text{(Eq. 1, Sup. Sec. II)},

with :math:`I_x > I_y > I_z` (the moments may be given in any order). A :class:`Body` wraps
:class:`riemann_tre.mechanics.body.Body` (kept as :attr:`Body.rigid`) and, when a state is given
(the angular momentum ``momentum`` or the angular velocity ``omega`` in the body axes of the
input ordering), the trajectory parameter ``c``; :meth:`Body.surface` is then the Riemann
surface of that motion. Everything is exact (decimal strings are rationals).

Examples
--------
>>> body = Body((3, 2, 1), momentum=("1.0", "0.2", "0.1"))
>>> body.a, body.b, body.c, body.regime
(Fraction(1, 1), Fraction(1, 3), Fraction(-97, 315), 'oscillating')
>>> body.surface()
Surface('1', Fraction(1, 3), Fraction(-97, 315))
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from riemann_tre.api.surface import Surface
from riemann_tre.core.display import html_table, number
from riemann_tre.core.errors import ParameterError
from riemann_tre.mechanics import body as mechanics

if TYPE_CHECKING:
    from riemann_tre.mechanics.euler import PeriodResult


class Body:
    r"""A rigid body, optionally in a given state of motion.

    Parameters
    ----------
    inertia : sequence of 3 numbers, or a :class:`riemann_tre.mechanics.body.Body`
        Principal moments of inertia, in any order, pairwise distinct.
    momentum : sequence of 3 numbers, optional
        Angular momentum :math:`\mathbf J` in the body axes of the input ordering.
    omega : sequence of 3 numbers, optional
        Angular velocity :math:`\boldsymbol\Omega` instead (:math:`J_k = I_k\Omega_k`).
    name : str, optional

    Raises
    ------
    ParameterError
        Bad moments, both ``momentum`` and ``omega``, or a state outside the physical range.

    Examples
    --------
    >>> Body(("0.012", "0.123", "0.113")).ab
    Fraction(505, 738)
    >>> Body((3, 2, 1), omega=(0, 1, 0)).regime
    'separatrix'
    """

    __slots__ = ("rigid", "momentum", "omega", "_c")

    def __init__(self, inertia: Sequence[Any] | mechanics.Body, momentum: Sequence[Any] | None
                 = None, *, omega: Sequence[Any] | None = None, name: str | None = None) -> None:
        if isinstance(inertia, mechanics.Body):
            self.rigid = inertia
        else:
            moments = list(inertia)
            if len(moments) != 3:
                raise ParameterError(f"inertia must have 3 principal moments, got {inertia!r}")
            self.rigid = mechanics.Body.from_moments(moments[0], moments[1], moments[2], name)
        if momentum is not None and omega is not None:
            raise ParameterError("give the state as momentum or as omega, not both")
        self.momentum = None if momentum is None else tuple(momentum)
        self.omega = None if omega is None else tuple(omega)
        c: Fraction | None = None
        if self.momentum is not None:
            c = mechanics.c_from_momentum(self.rigid, self.momentum)
        elif self.omega is not None:
            c = mechanics.c_from_omega(self.rigid, self.omega)
        self._c = c

    @classmethod
    def from_cuboid(cls, h: Any, l: Any, L: Any, mass: Any = 1, *,  # noqa: E741
                    momentum: Sequence[Any] | None = None, omega: Sequence[Any] | None = None,
                    name: str | None = None) -> Body:
        """A homogeneous cuboid with edges ``h, l, L`` (Sup. Sec. I); the input ordering of
        vectors is (axis along ``h``, along ``l``, along ``L``)."""
        rigid = mechanics.Body.from_cuboid(h, l, L, mass, name=name)
        return cls(rigid, momentum, omega=omega)

    @classmethod
    def named(cls, name: str, *, momentum: Sequence[Any] | None = None,
              omega: Sequence[Any] | None = None) -> Body:
        """A named body of an installed catalogue (entry-point group ``riemann_tre.bodies``;
        with ``paper_checks``: the rows of Table 1, :func:`body_names`), case, blanks, ``_``
        and ``-`` ignored (:func:`riemann_tre.mechanics.body.body`).

        Raises
        ------
        ParameterError
            An unknown name; the message lists the allowed ones.
        """
        return cls(mechanics.body(name), momentum, omega=omega)

    @classmethod
    def from_ab(cls, a: Any, b: Any, *, name: str | None = None) -> Body:
        """The body with the given ``a``, ``b`` (normalised to :math:`I_y = 1`)."""
        return cls(mechanics.Body.from_ab(a, b, name=name))

    # Derived quantities -------------------------------------------------------------------
    @property
    def name(self) -> str | None:
        return self.rigid.name

    @property
    def moments(self) -> tuple[Fraction, Fraction, Fraction]:
        """``(I_x, I_y, I_z)``, largest first (exact)."""
        return self.rigid.moments

    @property
    def axes(self) -> tuple[int, int, int]:
        """The input index that became the x, y and z axis."""
        return self.rigid.axes

    @property
    def a(self) -> Fraction:
        return self.rigid.a

    @property
    def b(self) -> Fraction:
        return self.rigid.b

    @property
    def ab(self) -> Fraction:
        return self.rigid.ab

    @property
    def physical(self) -> bool:
        r"""Triangle inequality :math:`I_x \le I_y + I_z` of a real mass distribution."""
        return bool(self.rigid.physical)

    @property
    def c(self) -> Fraction | None:
        """The trajectory parameter of the state (``None`` without a state)."""
        return self._c

    @property
    def regime(self) -> str | None:
        if self._c is None:
            return None
        return "oscillating" if self._c < 0 else ("rotating" if self._c > 0 else "separatrix")

    def with_state(self, momentum: Sequence[Any] | None = None, *,
                   omega: Sequence[Any] | None = None) -> Body:
        """The same body in another state."""
        return Body(self.rigid, momentum, omega=omega)

    def surface(self, c: Any = None) -> Surface:
        r"""The Riemann surface of :math:`\omega` for this body on the trajectory of its state
        (or on the trajectory ``c``), with exact ``a, b, c``
        (:meth:`riemann_tre.mechanics.body.Body.parameters`)."""
        if c is None:
            if self._c is None:
                raise ParameterError("this body has no state: give momentum= or omega=, or "
                                     "surface(c=...)")
            c = self._c
        return Surface(self.rigid.parameters(c))

    def angular_momentum(self) -> tuple[Fraction, Fraction, Fraction]:
        """:math:`\\mathbf J` of the state in the input ordering (exact)."""
        if self.momentum is not None:
            J = self.momentum
        elif self.omega is not None:
            inputs = self.rigid.input_moments
            J = tuple(mechanics.exact(w, "omega") * I for w, I in zip(self.omega, inputs,
                                                                       strict=True))
        else:
            raise ParameterError("this body has no state: give momentum= or omega=")
        return tuple(mechanics.exact(x, "J") for x in J)  # type: ignore[return-value]

    def period(self, *, dps: int | None = None) -> PeriodResult:
        r"""The period :math:`T` of the body-frame motion and :math:`\Delta\phi`,
        :math:`\Delta\psi` per period, rigorous (:func:`riemann_tre.mechanics.euler.period`).

        Examples
        --------
        >>> import mpmath
        >>> per = Body((3, 2, 1), momentum=("1.0", "0.2", "0.1")).period(dps=20)
        >>> print(mpmath.nstr(per.T.value, 20), per.T.rigorous)
        18.852738350650678902 True

        (Landau and Lifshitz, *Mechanics*, Sec. 37: :math:`T = 4K(k)\sqrt{I_1I_2I_3/((I_3 -
        I_2)(M^2 - 2EI_1))}` gives the same; see ``tests/test_api.py``.)
        """
        from riemann_tre.mechanics.euler import period

        return period(self.rigid, self.angular_momentum(), dps=dps)

    # Display ------------------------------------------------------------------------------
    def _repr_html_(self) -> str:
        Ix, Iy, Iz = self.moments
        rows: list[tuple[str, Any]] = [
            ("I_x > I_y > I_z", f"{number(Ix)} > {number(Iy)} > {number(Iz)}"),
            ("axes (x, y, z) = input index", str(self.axes)),
            ("a = I_y/I_z - 1", number(self.a)), ("b = 1 - I_y/I_x", number(self.b)),
            ("ab", number(self.ab)), ("physical", str(self.physical)),
        ]
        if self.momentum is not None:
            rows.append(("J", ", ".join(str(x) for x in self.momentum)))
        if self.omega is not None:
            rows.append(("\u03a9", ", ".join(str(x) for x in self.omega)))
        if self._c is not None:
            rows += [("c = 2 I_y H/J\u00b2 - 1", number(self._c)), ("regime", str(self.regime))]
        return html_table(rows, caption=f"rigid body {self.name}" if self.name else "rigid body")

    def __repr__(self) -> str:
        args = ", ".join(str(x.numerator) if x.denominator == 1 else repr(number(x))
                         for x in self.rigid.input_moments)
        state = ""
        if self.momentum is not None:
            state = f", momentum={self.momentum!r}"
        elif self.omega is not None:
            state = f", omega={self.omega!r}"
        nm = f", name={self.name!r}" if self.name else ""
        return f"Body(({args}){state}{nm})"


def body_names() -> list[str]:
    """The names of the installed named bodies, in catalogue order
    (:func:`riemann_tre.mechanics.body.body_names`)."""
    return mechanics.body_names()

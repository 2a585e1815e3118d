"""Numbers as printed in the paper, each with its location. Only claims compare against these;
no computation in ``riemann_tre`` reads them."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from riemann_tre.mechanics.body import Body, BodyCatalogue, exact

#: Main text, before Theorem 1: m = M(1/2) ~ 3.879.
M_HALF = "3.879"
#: Sup. Sec. V: the bound (ln(1 + sqrt 2)/pi)^2 "of the order of 0.079".
AB_BOUND_MONSTER = "0.079"
#: Fig. 8 caption: c = 1e-9, b = 0.0629, eps0 = 1.26e-4; text: eps > eps0 for a <= 120.
FIG8 = {"c": "1e-9", "b": "0.0629", "eps0": "1.26e-4", "a_max": "120"}
#: Dzhanibekov figure caption: a = 2.92, b = 0.097.
FIG_DZH = {"a": "2.92", "b": "0.097"}
#: Fig. 9 caption: a = 12.65, b = 0.0012, ab < 0.079.
FIG9 = {"a": "12.65", "b": "0.0012"}
#: Fig. 10 caption: a = 8.82, b = 0.0078.
FIG10 = {"a": "8.82", "b": "0.0078"}
#: Fig. 2 caption: a = 12, b = 0.05.
FIG2 = {"a": "12", "b": "0.05"}
#: Sup. Sec. II: racket a = 12.53, b = 0.063; skateboard a = 8.82, b = 0.078.
SUP2_RACKET = {"a": "12.53", "b": "0.063"}
#: Main text, Monster flip: eps = 30 degrees needs c ~ 1e-3 for a standard skate board; the
#: maximum value of c is of the order of 10.
MONSTER_SKATE = {"eps_deg": "30", "c": "1e-3", "c_max_order": "10"}


# Table 1 and the skateboard of Sup. Sec. I --------------------------------------------------
@dataclass(frozen=True)
class TableRow:
    """One row of Table 1 of the paper, as printed (decimal strings)."""

    key: str
    printed_name: str
    a: str
    b: str
    printed_ab: str
    source: str = "Table 1"

    def body(self) -> Body:
        """The body with the printed ``a`` and ``b``
        (:meth:`~riemann_tre.api.body.Body.from_ab`)."""
        return Body.from_ab(self.a, self.b, name=self.key)

    def ab(self) -> Fraction:
        """The exact product of the printed ``a`` and ``b`` (to compare with ``printed_ab``)."""
        return exact(self.a) * exact(self.b)


#: Table 1 of the paper, rows in printed order.
TABLE1: dict[str, TableRow] = {
    r.key: r
    for r in (
        TableRow("racket", "Racket", "12.54", "0.06", "0.75"),
        TableRow("book", "Book", "1.11", "0.31", "0.34"),
        TableRow("phone", "Mobile phone", "2.97", "0.198", "0.59"),
        TableRow("wingnut", "Wing nut", "2.92", "0.0972", "0.28"),
        TableRow("skateboard", "Skate board", "8.82", "0.078", "0.69"),
    )
}

#: (I_x, I_y, I_z) of the skateboard in kg m^2, Sup. Sec. I (as printed). Not consistent with
#: Table 1: the moments give a = 101/12 ~ 8.417, b = 10/123 ~ 0.0813, Table 1 prints 8.82 and
#: 0.078 (claim ``table1.skateboard_moments``); nothing here reconciles them.
SKATEBOARD_MOMENTS: tuple[str, str, str] = ("0.123", "0.113", "0.012")


def skateboard_from_moments() -> Body:
    """The skateboard of Sup. Sec. I from :data:`SKATEBOARD_MOMENTS` (a = 101/12, b = 10/123)."""
    return Body.from_moments(*SKATEBOARD_MOMENTS, name="skateboard (Sup. Sec. I moments)")


#: The rows of Table 1 as named bodies of ``riemann_tre.mechanics.body.body`` (entry point
#: ``table1`` of the group ``riemann_tre.bodies``).
TABLE1_BODIES = BodyCatalogue(
    {key: row.body for key, row in TABLE1.items()},
    {"mobilephone": "phone", "skate": "skateboard", "tennisracket": "racket"},
)

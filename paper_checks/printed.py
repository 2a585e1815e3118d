"""Numbers as printed in the paper, each with its location. Only claims compare against these;
no computation in ``riemann_tre`` reads them."""

from __future__ import annotations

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

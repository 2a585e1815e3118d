r"""The inequalities of the supplement's proof steps for :func:`riemann_tre.certify.bnb.prove`,
added to ``BUILDERS`` (merged by :mod:`~riemann_tre.certify.registry`): the tail :math:`ab \ge T`
(:math:`a = \infty` included) in :math:`\eta = b/a` (enclosures of :mod:`.tail`), the
:math:`c > 0` maximum :math:`u_m` (:mod:`.um`), the step bounding :math:`h_1` and the majorant
of :math:`h_2` (Sup. Sec. III).
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.certify import tail as tl
from riemann_tre.certify import um
from riemann_tre.certify.inequalities import (
    RACKET_REGION,
    BoxT,
    Chart,
    Inequality,
    Interval,
    ab_dims,
    balls,
    parse_region,
    physical,
)

arb = flint.arb

# ----------------------------------------------------------------------------------------
# The tail ab >= T (a = infinity included) in the coordinate eta = b/a
# ----------------------------------------------------------------------------------------
def _tail_region(region: Mapping[str, Any] | None) -> tuple[dict[str, Interval], Fraction,
                                                             Fraction]:
    R = parse_region(region, {"b": Fraction(3, 50), "ab_min": Fraction(1000),
                              "u0": Fraction(1, 2), "X": Fraction(1, 10), "K": Fraction(0)})
    for k in ("ab_min", "u0", "X", "K"):
        if R[k][0] != R[k][1]:
            raise ValueError(f"{k} must be one point")
    (b_lo, b), T = R["b"], R["ab_min"][0]
    if not (0 < b_lo and b < 1 and T > 0):
        raise ValueError("need 0 < b < 1 and ab_min > 0")
    K, u0 = R["K"][0], R["u0"][0]
    if not (0 < u0 < 1 or (u0 == 1 and K > 0)) or K < 0:
        raise ValueError("need 0 < u0 < 1 (u0 = 1 only with K > 0) and K >= 0")
    # eta = b/a <= b^2/(ab) <= b_max^2/T: a box containing the tail of every b of the box
    return R, b * b / T, tl.beta_cap(T, u0, K if K > 0 else None)


def _h_bound_tail(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h(u)| \le M(u_0)` on :math:`|\beta| < u \le u_0` for **every**
    :math:`ab \ge T` (``ab_min``, default 1000) and :math:`b` in the box ``b``, in Theorem 1's
    :math:`c` range: the tail of the ab ladder, :math:`a = \infty` included (:mod:`.tail`).

    With the region key ``K > 0``: :math:`|h| \le K` instead, and the :math:`c` range
    :math:`|c| \le b e^{-2\pi\sqrt{ab} - K}` (``u0 = 1`` allowed). With :math:`K \le M(0^+)
    = 2\ln(1+\sqrt2) + 2\ln 2` and ``u0 = 1`` one proof serves **every**
    :math:`u_0 \in\, ]0, 1[`: :math:`M(u_0) > K` and Theorem 1's range for :math:`M(u_0)` lies
    inside the one for :math:`K`.

    Charts, with :math:`\eta = b/a \in [0, b^2/T]` and :math:`\beta \in [-B, B]`,
    :math:`B = 10^{-k} \ge e^{-2\pi\sqrt T - M(u_0)}` (:func:`.tail.beta_cap`), a box that
    contains every :math:`\beta = -c/b` with :math:`|c| \le b e^{-2\pi\sqrt{ab} - M(u_0)}`
    and :math:`ab \ge T`:

    * ``far``: :math:`u \in [X, u_0]`, enclosure :func:`.tail.h_eta`;
    * ``corner``: :math:`\rho = |\beta|/u \in [0, 1]` for :math:`u \le X`,
      enclosure :func:`.tail.h_corner_eta`.
    """
    R, eta_max, B = _tail_region(region)
    one, zero = Fraction(1), Fraction(0)
    dims = {"b": R["b"], "eta": (zero, eta_max), "beta": (-B, B)}
    far = Chart("far", {**dims, "u": (R["X"][0], R["u0"][0])},
                "a = b/eta, c = -b*beta, u = u")
    corner = Chart("corner", {**dims, "rho": (zero, one)},
                   "a = b/eta, c = -b*beta, u = |beta|/rho, u <= X")
    X = R["X"][0]

    def q(chart: str, box: BoxT) -> flint.arb:
        Bl = balls(box)
        Bl["eta"] = Bl["eta"].nonnegative_part()  # eta >= 0 in the chart; only rounding dips
        u0 = bx.ball(R["u0"])
        if chart == "far":
            hv = tl.h_eta(Bl["b"], Bl["eta"], Bl["beta"], Bl["u"])
        else:
            hv = tl.h_corner_eta(Bl["b"], Bl["eta"], Bl["beta"], Bl["rho"], bx.exact(X))
        return abs(hv) - (bx.exact(R["K"][0]) if R["K"][0] > 0 else bx.M(u0))

    bnd = f"K = {R['K'][0]}" if R["K"][0] > 0 else "M(u0)"
    b_txt = (f"b = {R['b'][0]}" if R["b"][0] == R["b"][1]
             else f"b in [{R['b'][0]}, {R['b'][1]}]")
    return Inequality("h_bound_tail", f"|h(u)| <= {bnd} for |c/b| < u <= u0 = {R['u0'][0]}, "
                      f"every ab >= {R['ab_min'][0]} (a = infinity included) and {b_txt}, and "
                      f"|c/b| <= {B} (which contains the range |c| <= b exp(-2 pi sqrt(ab) - "
                      f"{bnd.split(' =')[0]}) for all those ab)", f"|h(u)| - {bnd.split(' =')[0]}",
                      R, (far, corner), q, q)


def _h2_bound_tail(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h_2(u)| \le 2\ln 2` on :math:`]0, u_0]` for every :math:`ab \ge T` at one
    :math:`b` (:math:`h_2` depends on :math:`a` only through :math:`\eta = b/a`). One chart
    ``u``: :math:`(b, \eta \in [0, b^2/T], u \in [0, u_0])`, enclosure :func:`.tail.h2_eta`."""
    R, eta_max, _ = _tail_region(region)
    zero = Fraction(0)
    chart = Chart("u", {"b": R["b"], "eta": (zero, eta_max), "u": (zero, R["u0"][0])},
                  "a = b/eta, u = u (any c)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        Bl = balls(box)
        Bl["eta"] = Bl["eta"].nonnegative_part()  # eta >= 0 in the chart
        lo, hi = box["u"]
        return abs(tl.h2_eta(Bl["b"], Bl["eta"], lo, hi)) - 2 * arb(2).log()

    return Inequality("h2_bound_tail", f"|h2(u)| <= 2 ln 2 for 0 < u <= u0 and every ab >= "
                      f"{R['ab_min'][0]} (a = infinity included) at b = {R['b'][0]}",
                      "|h2(u)| - 2 ln 2", R, (chart,), q, q)


# ----------------------------------------------------------------------------------------
# c > 0: the maximum u_m of G = f - id (Proposition 1's proof; riemann_tre.certify.um)
# ----------------------------------------------------------------------------------------
def _g_increasing(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`g'(x) > 0` on :math:`[0, u_0]`, :math:`g = (1-bx)/\sqrt{(1-x)(1+bx/a)}`
    (c-independent), as :math:`q = -g'/g < 0` (:func:`.um.g_log_derivative`; :math:`g > 0`
    for :math:`0 < b < 1`). One chart ``x``."""
    R = parse_region(region, RACKET_REGION)
    chart = Chart("x", {**ab_dims(R), "x": (Fraction(0), R["u0"][0])}, "x = x (any c)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        return -um.g_log_derivative(B["x"], B["a"], B["b"])

    return Inequality("g_increasing", "g'(x) > 0 on [0, u0], g(x) = (1-bx)/sqrt((1-x)(1+bx/a)) "
                      "(Proposition 1, proof, case c > 0: with it h'' + h'^2 < 0 where h' > 0)",
                      "-g'(x)/g(x)", R, (chart,), q, q)


def _Gprime_at_beta(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`G'(|\beta|) > 0` for :math:`0 < c \le c_T`, :math:`G = f - \mathrm{id}`:
    with :math:`|\beta| = s\,e^{-2\pi\sqrt{ab} - M(u_0)}`,
    :math:`G'(|\beta|) = \frac{e^{M(u_0) + h(|\beta|)}}{s}\big(1 - g(|\beta|)/\sqrt2\big) - 1`.

    One chart ``c``: :math:`s \in [0, 1]` (:math:`s = 0` as the limit); ``upper`` uses
    :math:`1/s \ge 1/s_{hi}` on the box, :math:`h(|\beta|)` from :func:`.boxes.h_corner` at
    :math:`\rho = 1`."""
    R = parse_region(region, {**RACKET_REGION, "X": Fraction(1, 10)})
    X = bx.exact(R["X"][0])
    chart = Chart("c", {**ab_dims(R), "s": (Fraction(0), Fraction(1))},
                  "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = |c/b|")

    def val(box: BoxT, s_div: flint.arb) -> flint.arb:
        B = balls(box)
        a, b, u0 = physical(B, R)
        hb = bx.h_corner(a, b, B["s"], arb(1), u0, X)
        eps = bx.c_of_s(B["s"], a, b, u0) / b
        k = 1 - bx.g(eps, a, b) / arb(2).sqrt()
        if not k > 0:
            return arb(0, "inf")
        return 1 - (bx.M(u0) + hb).exp() * k / s_div

    def upper(chart_name: str, box: BoxT) -> flint.arb:
        return val(box, bx.exact(box["s"][1]))

    def at_point(chart_name: str, box: BoxT) -> flint.arb:
        if box["s"][0] == 0:
            return arb(-1)  # c = 0 is not a point of the statement (c > 0)
        return val(box, bx.exact(box["s"][0]))

    return Inequality("Gprime_at_beta", "G'(|c/b|) > 0, G(u) = exp(-2 pi sqrt(ab) + h(u)) - u, "
                      "for 0 < c <= b exp(-2 pi sqrt(ab) - M(u0)) (Proposition 1, proof, c > 0: "
                      "G increases from |c/b|)", "-G'(|c/b|)", R, (chart,), upper, at_point)


def _hprime_at_u0(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`h'(u_0) < 0` for :math:`0 \le c \le c_T` (so :math:`G'(u_0) < 0`). One chart
    ``c``: :math:`s \in [0, 1]`, :math:`h'(u_0) = (1 - g(u_0)/\sqrt{1 + |\beta|/u_0})/u_0`."""
    R = parse_region(region, RACKET_REGION)
    chart = Chart("c", {**ab_dims(R), "s": (Fraction(0), Fraction(1))},
                  "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = u0")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        a, b, u0 = physical(B, R)
        eps = bx.c_of_s(B["s"], a, b, u0) / b
        return (1 - bx.g(u0, a, b) / (1 + eps / u0).sqrt()) / u0

    return Inequality("hprime_at_u0", "h'(u0) < 0 for 0 <= c <= b exp(-2 pi sqrt(ab) - M(u0)) "
                      "(so G'(u0) < 0)", "h'(u0)", R, (chart,), q, q)


def _hprime_equiv_sqrt(region: Mapping[str, Any] | None) -> Inequality:
    r"""The ratio of :math:`h'` to the printed equivalent :math:`A(u) = 1/u -
    1/\sqrt{u(u+|\beta|)}` at the right end :math:`u = \sqrt{|\beta|}` of the interval of
    the statement, for :math:`0 < c \le c_T`: :math:`h'/A \le K` (``K``, default 1/2).

    With :math:`t = \sqrt{|\beta|}`: :math:`A(t) = 1/(\sqrt{1+t}(1+\sqrt{1+t}))` and
    :math:`h'(t) = A(t) - Q(t)/\sqrt{1+t}`, :math:`Q = (g-1)/x`
    (:func:`.boxes.g_minus_1_over_x`), so :math:`h'/A - 1 = -Q(t)(1+\sqrt{1+t})`: analytic
    at :math:`t = 0`. One chart ``c``: :math:`s \in [0, 1]` (:math:`s = 0`: the limit
    :math:`c \to 0^+`, where :math:`h'/A \to 1 - 2\kappa`, :math:`\kappa = 1/2 - b - b/(2a)`).
    """
    R = parse_region(region, {**RACKET_REGION, "K": Fraction(1, 2)})
    chart = Chart("c", {**ab_dims(R), "s": (Fraction(0), Fraction(1))},
                  "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)), u = sqrt(|c/b|)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        a, b, u0 = physical(B, R)
        t = (bx.c_of_s(B["s"], a, b, u0) / b).nonnegative_part().sqrt()
        ratio = 1 - bx.g_minus_1_over_x(t, a, b) * (1 + (1 + t).sqrt())
        return ratio - bx.ball(R["K"])

    return Inequality("hprime_equiv_sqrt", f"h'(u)/(1/u - 1/sqrt(u(u + |c/b|))) <= {R['K'][0]} "
                      "at u = sqrt|c/b|, for 0 < c <= b exp(-2 pi sqrt(ab) - M(u0)) and in the "
                      "limit c -> 0+ (the negation of 'h' is equivalent to 1/u - 1/sqrt(u(u + "
                      "|c/b|)) on [|c/b|, sqrt|c/b|]')", "h'/A - K at u = sqrt|c/b|", R,
                      (chart,), q, q)


def _hprime_minus_approx(region: Mapping[str, Any] | None) -> Inequality:
    r"""The corrected asymptotics: :math:`|h'(u) - (1/u - 1/\sqrt{u(u+|\beta|)})| \le K`
    (``K``, default 3/4) for **every** :math:`c > 0` and :math:`0 < u \le u_0`.

    Exactly, :math:`h' - A = -Q(u)\sqrt{u/(u+|\beta|)}` with :math:`Q = (g-1)/x`, and
    :math:`\sqrt{u/(u+|\beta|)} < 1`, so it suffices that :math:`|Q| \le K` on
    :math:`[0, u_0]`: one chart ``x`` (c-independent), :math:`q = |Q(x)| - K`."""
    R = parse_region(region, {**RACKET_REGION, "K": Fraction(3, 4)})
    chart = Chart("x", {**ab_dims(R), "x": (Fraction(0), R["u0"][0])}, "u = x (any c > 0)")

    def q(chart_name: str, box: BoxT) -> flint.arb:
        B = balls(box)
        return abs(bx.g_minus_1_over_x(B["x"], B["a"], B["b"])) - bx.ball(R["K"])

    return Inequality("hprime_minus_approx", f"|h'(u) - (1/u - 1/sqrt(u(u + |c/b|)))| <= "
                      f"{R['K'][0]} for every c > 0 and 0 < u <= u0 (corrected form of the "
                      "c > 0 asymptotics)", "|(g(x) - 1)/x| - K", R, (chart,), q, q)


def _h1_step(region: Mapping[str, Any] | None) -> Inequality:
    r"""The step of the :math:`h_1` bound (Sup. Sec. III): :math:`|h_1(u)| \le
    \frac{1}{\sqrt{1-u_0}}\big|\int_u^1 d\big|`, :math:`d = 1/\sqrt{x(x-\beta)} - 1/x`,
    :math:`\int_u^1 d = 2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-\beta/u}}`, for
    :math:`|\beta| < u \le u_0`, :math:`|c| \le c_T`.

    Charts ``far`` / ``neg``: :math:`(a, b, s, u)`, :math:`s \in [s_{min}, 1]` /
    :math:`[-1, -s_{min}]`, :math:`u \in [X, u_0]` (``X`` default 1/10, ``s_min`` 1/1000): a
    search region inside the stated one (the corner :math:`u < X` and :math:`|s| < s_{min}`
    are not searched), so this builder can only disprove the statement on the whole domain.
    :math:`h_1 = \sqrt{ab}(F_c - F_0)`; evaluated at 30 digits (the difference is of the
    order of :math:`|\beta|`)."""
    R = parse_region(region, {**RACKET_REGION, "X": Fraction(1, 10),
                              "s_min": Fraction(1, 1000)})
    one, smin = Fraction(1), R["s_min"][0]
    far = Chart("far", {**ab_dims(R), "s": (smin, one), "u": (R["X"][0], R["u0"][0])},
                "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)) > 0, u = u")
    neg = Chart("neg", {**ab_dims(R), "s": (-one, -smin), "u": (R["X"][0], R["u0"][0])},
                "c = s*b*exp(-2*pi*sqrt(ab) - M(u0)) < 0, u = u")

    def q(chart: str, box: BoxT) -> flint.arb:
        B = balls(box)
        a, b, u0 = physical(B, R)
        c = bx.c_of_s(B["s"], a, b, u0)
        u = B["u"]
        h1 = (a * b).sqrt() * (bx.F(a, b, c, u) - bx.F(a, b, arb(0), u))
        beta = -c / b
        K = 2 * ((1 + (1 - beta).sqrt()) / (1 + (1 - beta / u).sqrt())).log()
        return abs(h1) - abs(K) / (1 - u0).sqrt()

    return Inequality("h1_step", "|h1(u)| <= (1/sqrt(1 - u0)) |int_u^1 (1/sqrt(x(x - beta)) - "
                      "1/x) dx| for |c/b| < u <= u0 and |c| <= b exp(-2 pi sqrt(ab) - M(u0)) "
                      "(Sup. Sec. III, step of the h1 bound)",
                      "|h1(u)| - |int_u^1 d|/sqrt(1 - u0)", R, (far, neg), q, q, dps=30)


def _h2_majorant(region: Mapping[str, Any] | None) -> Inequality:
    r"""The majorant of the :math:`h_2` bound (Sup. Sec. III),
    :math:`|g(x) - 1| \le (1 - \sqrt{1-x})/\sqrt{1-x}` on :math:`]0, 1[`, for
    :math:`a \ge a_{min}(b) = b/(2(1-b)\theta_{max})`.

    The upper half :math:`g - 1 \le (1-x)^{-1/2} - 1` is exact (:math:`1 - bx \le 1 \le
    \sqrt{1 + bx/a}`); the lower half :math:`1 - g \le (1-x)^{-1/2} - 1` is proved on two
    charts in :math:`(b, \theta)`, :math:`b/a = \eta = 2(1-b)\theta`,
    :math:`\theta \in [0, \theta_{max}]` (``theta_max`` default 10/11; :math:`\theta = 0` is
    :math:`a = \infty`; :math:`\theta = 1` is the exact threshold :math:`a = b/(2(1-b))`,
    where the two sides agree to first order at :math:`x = 0`):

    * ``near``: :math:`x \in [0, 1/2]`, divided by :math:`x`:
      :math:`q = -Q(x) - 1/(\sqrt{1-x}(1 + \sqrt{1-x}))`, :math:`Q = (g-1)/x`;
    * ``far``: :math:`y = \sqrt{1-x} \in [0, 3/4]` (:math:`x \ge 7/16`), multiplied by
      :math:`y`: :math:`q = 2y - 1 - y\,g`, :math:`y g = (1 - b(1-y^2))/\sqrt{1+\eta(1-y^2)}`.
    """
    R = parse_region(region, {"b": Fraction(3, 50), "theta_max": Fraction(10, 11)})
    zero = Fraction(0)
    dims = {"b": R["b"], "theta": (zero, R["theta_max"][0])}
    near = Chart("near", {**dims, "x": (zero, Fraction(1, 2))}, "a = b/(2(1-b) theta), x = x")
    far = Chart("far", {**dims, "y": (zero, Fraction(3, 4))},
                "a = b/(2(1-b) theta), x = 1 - y^2")

    def q(chart: str, box: BoxT) -> flint.arb:
        B = balls(box)
        b = B["b"]
        eta = (2 * (1 - b) * B["theta"]).nonnegative_part()
        if chart == "near":
            x = B["x"]
            r = (1 - x).sqrt()
            return -tl.Q_eta(x, b, eta) - 1 / (r * (1 + r))
        y = B["y"]
        x1 = 1 - y * y
        return 2 * y - 1 - (1 - b * x1) / (1 + eta * x1).sqrt()

    return Inequality("h2_majorant", "|1 - bx - sqrt((1-x)(1-x/alpha))|/sqrt((1-x)(1-x/alpha)) <= "
                      "(1 - sqrt(1-x))/sqrt(1-x) on ]0, 1[ for a >= b/(2(1-b) theta_max) "
                      "(Sup. Sec. III, majorant of h2)", "1 - g(x) - ((1-x)^(-1/2) - 1), scaled",
                      R, (near, far), q, q)


def _h1_bound_tail(region: Mapping[str, Any] | None) -> Inequality:
    r""":math:`|h_1(u)| \le 2\ln(1+\sqrt2)/\sqrt{1-u_0}` on :math:`]|\beta|, u_0]` for every
    :math:`ab \ge T` and :math:`b` in the box ``b``, Theorem 1's :math:`c` range (the boxes
    of ``h_bound_tail``).

    * ``far`` (:math:`u \in [X, u_0]`): :math:`h_1 = \int_u^1 d\,g`, :math:`d` of one sign
      with :math:`|d| \le |\beta|/(x^2(1 - |\beta|/X))`, and :math:`g \le 1 + |g - 1|`, so
      :math:`|h_1| \le \frac{|\beta|}{1 - |\beta|/X}\big(\int_X^1 \frac{|g-1|}{x^2} +
      \frac1X\big)` (:func:`.tail.tail_bound_eta`): an explicit bound, no subtraction;
    * ``corner``: :func:`.tail.h_corner_eta` with ``part="h1"``.
    """
    R, eta_max, B = _tail_region(region)
    one, zero = Fraction(1), Fraction(0)
    dims = {"b": R["b"], "eta": (zero, eta_max), "beta": (-B, B)}
    far = Chart("far", {**dims, "u": (R["X"][0], R["u0"][0])}, "a = b/eta, c = -b*beta, u = u")
    corner = Chart("corner", {**dims, "rho": (zero, one)},
                   "a = b/eta, c = -b*beta, u = |beta|/rho, u <= X")
    X = bx.exact(R["X"][0])

    def q(chart: str, box: BoxT) -> flint.arb:
        Bl = balls(box)
        Bl["eta"] = Bl["eta"].nonnegative_part()  # eta >= 0 in the chart
        u0 = bx.ball(R["u0"])
        bound = 2 * (1 + arb(2).sqrt()).log() / (1 - u0).sqrt()
        if chart == "far":
            bmax = arb(abs(Bl["beta"]).upper())
            if not (bmax < X):
                return arb(0, "inf")
            v = bmax / (1 - bmax / X) * (tl.tail_bound_eta(Bl["b"], Bl["eta"], X) + 1 / X)
            return v - bound
        hv = tl.h_corner_eta(Bl["b"], Bl["eta"], Bl["beta"], Bl["rho"], X, part="h1")
        return abs(hv) - bound

    return Inequality("h1_bound_tail", f"|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0) for |c/b| < u "
                      f"<= u0, every ab >= {R['ab_min'][0]} (a = infinity included), b in "
                      f"[{R['b'][0]}, {R['b'][1]}] and |c/b| <= {B}",
                      "|h1(u)| - 2 ln(1 + sqrt 2)/sqrt(1 - u0)", R, (far, corner), q, q)


def _um_tail(region: Mapping[str, Any] | None) -> Inequality:
    r"""The three inequalities behind the uniqueness of :math:`u_m` (:mod:`.um`) for **every**
    :math:`ab \ge T` and :math:`b` in the box ``b`` (default :math:`[1/1000, 49/100]`), and
    every :math:`0 < c \le b e^{-2\pi\sqrt{ab} - M(u_0)}` (boxes of ``h_bound_tail``,
    :math:`\varepsilon = |\beta| \in [0, B]`):

    * ``g``: :math:`q = -g'/g` on :math:`x \in [0, u_0]` (in :math:`(b, \eta)`);
    * ``beta``: :math:`q = 1 - e^{M(u_0) + h(\varepsilon)}(1 - g(\varepsilon)/\sqrt2)`, an
      upper bound of :math:`-G'(|\beta|)` since :math:`s = c/c_T \le 1`
      (:func:`.tail.h_corner_eta` at :math:`\rho = 1`);
    * ``u0``: :math:`q = h'(u_0) = (1 - g(u_0)/\sqrt{1 + \varepsilon/u_0})/u_0`.
    """
    reg = {"b": (Fraction(1, 1000), Fraction(49, 100)), **(region or {})}
    R, eta_max, B = _tail_region(reg)
    zero = Fraction(0)
    dims = {"b": R["b"], "eta": (zero, eta_max)}
    u0q = R["u0"][0]
    charts = (Chart("g", {**dims, "x": (zero, u0q)}, "a = b/eta, x = x"),
              Chart("beta", {**dims, "eps": (zero, B)}, "a = b/eta, c = b*eps, u = eps"),
              Chart("u0", {**dims, "eps": (zero, B)}, "a = b/eta, c = b*eps, u = u0"))
    X = bx.exact(R["X"][0])

    def g_eta(x: flint.arb, b: flint.arb, eta: flint.arb) -> flint.arb:
        return (1 - b * x) / ((1 - x) * (1 + eta * x)).sqrt()

    def q(chart: str, box: BoxT) -> flint.arb:
        Bl = balls(box)
        b, eta = Bl["b"], Bl["eta"].nonnegative_part()
        u0 = bx.ball(R["u0"])
        if chart == "g":
            x = Bl["x"]
            return -(1 / (2 * (1 - x)) - b / (1 - b * x) - eta / (2 * (1 + eta * x)))
        eps = Bl["eps"].nonnegative_part()
        if chart == "beta":
            hb = tl.h_corner_eta(b, eta, -eps, arb(1), X)
            k = 1 - g_eta(eps, b, eta) / arb(2).sqrt()
            if not k > 0:
                return arb(0, "inf")
            # |beta| = s e^(-2 pi sqrt(ab) - m), m the exponent of the stated c range
            m = bx.exact(R["K"][0]) if R["K"][0] > 0 else bx.M(u0)
            return 1 - (m + hb).exp() * k
        return (1 - g_eta(u0, b, eta) / (1 + eps / u0).sqrt()) / u0

    return Inequality("um_tail", f"g' > 0 on [0, u0], G'(|c/b|) > 0 and h'(u0) < 0 for every "
                      f"ab >= {R['ab_min'][0]} (a = infinity included), b in [{R['b'][0]}, "
                      f"{R['b'][1]}] and 0 < c/b <= {B} (the uniqueness of u_m, certify.um)",
                      "-g'/g, -G'(|c/b|), h'(u0)", R, charts, q, q)


STEP_BUILDERS = {
    "h_bound_tail": _h_bound_tail,
    "h2_bound_tail": _h2_bound_tail,
    "h1_bound_tail": _h1_bound_tail,
    "um_tail": _um_tail,
    "g_increasing": _g_increasing,
    "Gprime_at_beta": _Gprime_at_beta,
    "hprime_at_u0": _hprime_at_u0,
    "hprime_equiv_sqrt": _hprime_equiv_sqrt,
    "hprime_minus_approx": _hprime_minus_approx,
    "h1_step": _h1_step,
    "h2_majorant": _h2_majorant,
}
BUILDERS = STEP_BUILDERS

__all__ = ["BUILDERS", "STEP_BUILDERS"]

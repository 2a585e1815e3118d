r"""The checker's statements of Sup. Sec. III and Theorem 1 (h, h1, h2, the bounds on u_S).

Each claim is written from the paper's definitions with :mod:`.omega`. Coordinates, as in the
certificates: :math:`s = c/c_T` with :math:`c_T = b e^{-2\pi\sqrt{ab} - M(u_0)}` (Theorem 1's
hypothesis is :math:`s \in [-1, 1]`), :math:`\rho = |\beta|/u \in [0, 1]` on the corner
:math:`u \le X` (:math:`\rho = 0` stands for the whole separatrix :math:`c = 0`), and for the
tail :math:`ab \ge T` the coordinates :math:`\eta = b/a \in [0, b_{max}^2/T]` and
:math:`\beta \in [-B, B]`, :math:`B` the smallest power of ten
:math:`\ge e^{-2\pi\sqrt T - M(u_0)}`, which contain every :math:`(a, c)` of the tail.

Covering: every :math:`u \in\, ]|\beta|, u_0]` has :math:`u \ge X` (chart ``far``) or
:math:`u \le X`, i.e. :math:`\rho = |\beta|/u \in [0, 1)` (chart ``corner``).
"""

from __future__ import annotations

from fractions import Fraction

import flint

from riemann_tre.judge import omega as om
from riemann_tre.judge.spec import Box, Interval, Region, Spec, point_of, register

arb = flint.arb
ONE, ZERO = Fraction(1), Fraction(0)
LN2 = "2 ln 2"


def _q(x: Fraction) -> str:
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def where(R: Region, keys: tuple[str, ...]) -> str:
    """``"a = 627/50, b in [1/1000, 999/1000], ..."``: the region as the statement names it."""
    out = []
    for k in keys:
        if k in R:
            lo, hi = R[k]
            out.append(f"{k} = {_q(lo)}" if lo == hi else f"{k} in [{_q(lo)}, {_q(hi)}]")
    return ", ".join(out)


def balls(box: Box) -> dict[str, flint.arb]:
    return {k: om.hull(lo, hi) for k, (lo, hi) in box.items()}


def sign_times(beta: flint.arb, rho: flint.arb) -> flint.arb:
    r"""A ball containing :math:`\mathrm{sign}(\beta)\rho` for every :math:`\beta, \rho` in the
    balls (:math:`r = \beta/u` on the corner)."""
    if beta > 0:
        return rho
    if beta < 0:
        return -rho
    m = arb(abs(rho).upper())
    return (-m).union(m) if not beta.is_zero() else arb(0)


def h_interval(lo: Fraction, hi: Fraction, b: flint.arb, eta: flint.arb, beta: flint.arb,
               *, beta_zero_end: bool = False) -> flint.arb:
    r""":math:`h(u) = S(u) + \ln u` for every :math:`u \in [lo, hi]`: the mean-value form of
    :func:`.omega.S_interval` intersected with the monotone form
    :math:`[S(hi) + \ln lo, S(lo) + \ln hi]` (:math:`S` decreases: its integrand is positive),
    which also holds where the derivative is unbounded (:math:`u \to 1`, or
    :math:`lo = \beta` with ``beta_zero_end``)."""
    Lo, Hi = om.exact(lo), om.exact(hi)
    s_hi = om.S(Hi, b, eta, beta)
    s_lo = om.S(Lo, b, eta, beta, lower="beta") if beta_zero_end else om.S(Lo, b, eta, beta)
    mono = (s_hi + Lo.log()).union(s_lo + Hi.log())
    if lo == hi or beta_zero_end or hi == 1:
        return mono
    mvf = om.S_interval(lo, hi, b, eta, beta, plus_log=True)
    if not mvf.is_finite():
        return mono
    # two enclosures of the same values: disjoint balls would mean one is wrong, so no bound
    return mvf.intersection(mono) if mvf.overlaps(mono) else arb(0, "inf")


def h1_interval(lo: Fraction, hi: Fraction, b: flint.arb, eta: flint.arb,
                beta: flint.arb) -> flint.arb:
    r""":math:`h_1(u) = S(u) - S|_{\beta=0}(u)` for every :math:`u \in [lo, hi]`,
    :math:`h_1' = -G\,d`, :math:`d = 1/\sqrt{x(x-\beta)} - 1/x`:
    :math:`h_1(u) \in h_1(hi) + [0, hi - lo]\cdot (G d)([lo, hi])`."""
    Hi = om.exact(hi)
    v = om.S(Hi, b, eta, beta) - om.S(Hi, b, eta, arb(0))
    if lo == hi:
        return v
    x = om.hull(lo, hi)
    d = 1 / (x * (x - beta)).sqrt() - 1 / x
    return v + arb(0).union(om.exact(hi - lo)) * om.G(x, b, eta) * d


def h2_interval(lo: Fraction, hi: Fraction, b: flint.arb, eta: flint.arb) -> flint.arb:
    r""":math:`h_2(u) = \int_u^1 (G-1)/x` for every :math:`u \in [lo, hi]`, :math:`lo \ge 0`:
    :math:`h_2(hi) + [0, hi - lo]\cdot Q`, :math:`Q = (G - 1)/x \in G'([0, hi])` (mean value
    theorem), and for :math:`lo > 0` also the direct ball of :math:`Q` on :math:`[lo, hi]`."""
    Hi = om.exact(hi)
    v = om.S(Hi, b, eta, arb(0)) + Hi.log()
    Q = om.G_prime(ZERO, hi, b, eta)
    if lo > 0:
        x = om.hull(lo, hi)
        direct = (om.G(x, b, eta) - 1) / x
        Q = Q.intersection(direct) if Q.overlaps(direct) else arb(0, "inf")
    return v + arb(0).union(om.exact(hi - lo)) * Q


def corner_h(X: Fraction, b: flint.arb, eta: flint.arb, beta: flint.arb, rho: flint.arb,
             part: str = "h") -> flint.arb:
    """:math:`h` (or :math:`h_1`) on the corner :math:`|\\beta| < u \\le X`, :math:`\\rho` in its
    ball (:func:`.omega.corner_h1` + :func:`.omega.corner_h2`)."""
    h1 = om.corner_h1(X, b, eta, beta, sign_times(beta, rho))
    return h1 if part == "h1" else h1 + om.corner_h2(X, b, eta)


#: Below this point :func:`corner_h_mono` bounds :math:`h_2(0^+)` by the mean value form.
MONO_DELTA = Fraction(1, 2**24)


def corner_h_mono(X: Fraction, b: flint.arb, eta: flint.arb, beta: flint.arb,
                  rho: flint.arb, sign: int = 0) -> flint.arb:
    r""":math:`h(u)` on the corner :math:`|\beta| < u \le X`, :math:`u = |\beta|/\rho`, where
    :math:`G \le 1` on :math:`[0, X]` (large :math:`\eta`, bodies near :math:`a \to 0`); a
    non-finite ball where that, :math:`|\beta|_{max} < X \le 1/2` or :math:`0 < b < 1` is not
    certain. ``sign``: a sign of :math:`\beta` known from the chart's exact box (0: none).

    The sign of :math:`G - 1` is the sign of the numerator :math:`(1 - 2b - \eta) +
    x(b^2 + \eta)` of :func:`.omega.Q`, linear in :math:`x`: :math:`\le 0` at :math:`x = 0`
    and :math:`x = X` gives :math:`0 < G \le 1` on :math:`[0, X]`. Then, with
    :math:`h = h_2 + \int_u^X G\,d + \int_X^1 G\,d`, :math:`d = 1/\sqrt{x(x-\beta)} - 1/x`:

    * :math:`h_2' = (1 - G)/u \ge 0`: :math:`h_2(u)` lies between its values at the least and
      the largest :math:`u` of the box, :math:`S|_{\beta=0}(u) + \ln u`; below
      :math:`\delta` = :data:`MONO_DELTA`, :math:`h_2(u) \ge h_2(0^+) = h_2(\delta) +
      \int_0^\delta Q \ge h_2(\delta) + \delta\,\min G'([0, \delta])` (mean value theorem);
    * :math:`d` has the sign of :math:`\beta` and :math:`0 < G \le 1`: :math:`\int_u^X G\,d`
      lies between 0 and :math:`\int_u^X d = 2\ln(1 + \sqrt{1-\beta/X}) - 2\ln(1 +
      \sqrt{1 - r})`, :math:`r = \beta/u` (as in :func:`.omega.corner_h1`), increasing in
      :math:`r`, decreasing in :math:`\beta`: its range from the corners of the box;
    * :math:`\int_X^1 G\,d = S(X) - S|_{\beta=0}(X)`, of the sign of :math:`\beta`.
    """
    Xb = om.exact(X)
    if not (b > 0 and b < 1 and eta >= 0 and X <= Fraction(1, 2)):
        return arb(0, "inf")
    if sign > 0:
        beta = beta.nonnegative_part()
    elif sign < 0:
        beta = -((-beta).nonnegative_part())
    bmax = arb(abs(beta).upper())
    if not bmax < Xb:
        return arb(0, "inf")
    n0 = 1 - 2 * b - eta
    if not (n0 <= 0 and n0 + Xb * (b * b + eta) <= 0):
        return arb(0, "inf")
    zero, one = arb(0), arb(1)
    bmin = abs(beta).lower()
    rmax = one if rho.upper() > 1 else arb(rho.upper())
    rmin = arb(rho.lower()) if rho.lower() > 0 else zero
    u_lo = zero if (bmin <= 0 or not rmax > 0) else arb((arb(bmin) / rmax).lower())
    u_hi = arb((bmax / rmin).upper()) if rmin > 0 else Xb
    u_hi = Xb if not u_hi < Xb else u_hi

    def h2_at(u: flint.arb) -> flint.arb:
        return om.S(u, b, eta, zero) + u.log()

    if u_lo < om.exact(MONO_DELTA):
        D = om.exact(MONO_DELTA)
        low = h2_at(D) + D * arb(om.G_prime(ZERO, MONO_DELTA, b, eta).lower())
    else:
        low = h2_at(u_lo)
    h2 = arb(low.lower()).union(arb(h2_at(u_hi).upper()))
    r_lo = -rmax if beta.lower() < 0 else rmin
    r_hi = rmax if beta.upper() > 0 else -rmin

    def near(be: flint.arb, r: flint.arb) -> flint.arb:
        one_r = (1 - r).nonnegative_part()  # |r| <= 1
        return 2 * (1 + (1 - be / Xb).sqrt()).log() - 2 * (1 + one_r.sqrt()).log()

    k_lo, k_hi = near(arb(beta.upper()), r_lo), near(arb(beta.lower()), r_hi)
    lo_end, hi_end = k_lo.lower(), k_hi.upper()
    mid = (lo_end if lo_end < 0 else zero).union(hi_end if hi_end > 0 else zero)
    far = om.S(Xb, b, eta, beta) - om.S(Xb, b, eta, zero)
    if beta.lower() >= 0:
        far = far.nonnegative_part()
    elif beta.upper() <= 0:
        far = -((-far).nonnegative_part())
    return h2 + mid + far


def h_at(u: flint.arb, b: flint.arb, eta: flint.arb, beta: flint.arb,
         u_minus_beta: flint.arb) -> flint.arb:
    """:math:`h(u)` at one point (tight), :math:`u - \\beta` given without cancellation."""
    if u_minus_beta.is_zero():
        return om.S(u, b, eta, beta, lower="beta") + u.log()
    return om.S(u, b, eta, beta, u_minus_beta=u_minus_beta) + u.log()


# ----------------------------------------------------------------------------------------
# |h| <= M(u0) (or K) and |h1| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0), at (a, b)
# ----------------------------------------------------------------------------------------
def _ab_c(R: Region, B: dict[str, flint.arb]) -> tuple[flint.arb, flint.arb, flint.arb,
                                                       flint.arb, flint.arb]:
    a, b = B["a"], B["b"]
    u0 = om.hull(*R["u0"])
    c = B["c"] if "c" in B else B["s"] * om.c_T(a, b, u0)
    return a, b, b / a, -c / b, u0


def _h_single_far(R: Region) -> Fraction | None:
    """``|c/b|`` when the region asks for one exact ``c != 0`` at one ``b`` and no ``X``: then
    one chart ``far`` with ``u in [|c/b|, u0]``."""
    if "c" in R and "X" not in R and R["c"][0] == R["c"][1] != 0 and R["b"][0] == R["b"][1]:
        return abs(R["c"][0] / R["b"][0])
    return None


def _h_charts(R: Region) -> dict[str, dict[str, Interval]]:
    ab = {"a": R["a"], "b": R["b"]}
    cdim = {"c": R["c"]} if "c" in R else {"s": (-ONE, ONE)}
    u0 = point_of(R, "u0")
    single = _h_single_far(R)
    if single is not None:
        if not single < u0:
            raise ValueError("|c/b| >= u0: the domain is empty")
        return {"far": {**ab, **cdim, "u": (single, u0)}}
    X = point_of(R, "X")
    if not 0 < X <= u0:
        raise ValueError("need 0 < X <= u0")
    return {"far": {**ab, **cdim, "u": (X, u0)}, "corner": {**ab, **cdim, "rho": (ZERO, ONE)}}


def _h_value(R: Region, chart: str, box: Box, part: str, at_point: bool) -> flint.arb:
    B = balls(box)
    a, b, eta, beta, u0 = _ab_c(R, B)
    if chart == "far":
        lo, hi = box["u"]
        single = _h_single_far(R)
        if part == "h1":
            return h1_interval(lo, hi, b, eta, beta)
        zero_end = single is not None and lo == single and beta > 0
        return h_interval(lo, hi, b, eta, beta, beta_zero_end=zero_end)
    X = point_of(R, "X")
    if at_point and not beta.is_zero() and not B["rho"].is_zero():
        babs = abs(beta)
        u = babs / B["rho"]
        if not (u <= u0 and u > babs):
            return arb(0, "inf")  # not a point of the domain: never a counterexample
        umb = babs * (1 / B["rho"] + (1 if beta < 0 else -1))
        if part == "h1":
            return h_at(u, b, eta, beta, umb) - (om.S(u, b, eta, arb(0)) + u.log())
        return h_at(u, b, eta, beta, umb)
    v = corner_h(X, b, eta, beta, B["rho"], part)
    if part == "h":
        clo, chi = box["c" if "c" in box else "s"]
        mono = corner_h_mono(X, b, eta, beta, B["rho"],
                             sign=-1 if clo >= 0 else (1 if chi <= 0 else 0))
        if mono.is_finite():
            # two enclosures of the same values: disjoint would mean one is wrong
            v = (mono.intersection(v) if mono.overlaps(v) else arb(0, "inf")) \
                if v.is_finite() else mono
    return v


def _h_bound_of(R: Region) -> flint.arb:
    return om.exact(point_of(R, "K")) if "K" in R else om.M(om.hull(*R["u0"]))


def _h_statement(R: Region) -> str:
    bound = f"K = {_q(point_of(R, 'K'))}" if "K" in R else "M(u0)"
    crange = ("c in the region" if "c" in R else
              "|c| <= b exp(-2 pi sqrt(ab) - M(u0))")
    return (f"|h_{{a,b,c}}(u)| <= {bound} for |c/b| < u <= u0 and {crange}, h = sqrt(ab) F(u) "
            f"+ ln u (Eq. (5), Sup. Sec. III); {where(R, ('a', 'b', 'c', 'u0', 'X'))}")


register(Spec(
    "h_bound", "Sup. Sec. III, Eq. (5); Theorem 1", _h_statement, _h_charts,
    lambda R, ch, box: abs(_h_value(R, ch, box, "h", False)) - _h_bound_of(R),
    lambda R, ch, pt: abs(_h_value(R, ch, pt, "h", True)) - _h_bound_of(R)))


def _h1_bound(u0: flint.arb) -> flint.arb:
    return 2 * (1 + arb(2).sqrt()).log() / (1 - u0).sqrt()


register(Spec(
    "h1_bound", "Sup. Sec. III",
    lambda R: ("|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0) for |c/b| < u <= u0 and |c| <= b "
               "exp(-2 pi sqrt(ab) - M(u0)), h1 = h - h2 (Sup. Sec. III); "
               f"{where(R, ('a', 'b', 'u0', 'X'))}"),
    _h_charts,
    lambda R, ch, box: abs(_h_value(R, ch, box, "h1", False)) - _h1_bound(om.hull(*R["u0"])),
    lambda R, ch, pt: abs(_h_value(R, ch, pt, "h1", True)) - _h1_bound(om.hull(*R["u0"]))))


# ----------------------------------------------------------------------------------------
# |h2| <= 2 ln 2 on ]0, u0] at (a, b)
# ----------------------------------------------------------------------------------------
def _h2_q(R: Region, ch: str, box: Box) -> flint.arb:
    B = balls(box)
    lo, hi = box["u"]
    return abs(h2_interval(lo, hi, B["b"], B["b"] / B["a"])) - 2 * arb(2).log()


register(Spec(
    "h2_bound", "Sup. Sec. III",
    lambda R: ("|h2(u)| <= 2 ln 2 for 0 < u <= u0, h2(u) = int_u^1 (g(x) - 1)/x dx "
               f"(Sup. Sec. III); {where(R, ('a', 'b', 'u0'))}"),
    lambda R: {"u": {"a": R["a"], "b": R["b"], "u": (ZERO, point_of(R, "u0"))}},
    _h2_q, _h2_q))


# ----------------------------------------------------------------------------------------
# Theorem 1 / Proposition 1: u_S through F at explicit points (F decreases)
# ----------------------------------------------------------------------------------------
def _c_chart(R: Region) -> dict[str, dict[str, Interval]]:
    point_of(R, "u0")
    return {"c": {"a": R["a"], "b": R["b"], "s": (-ONE, ONE)}}


def _F_at_bound(R: Region, box: Box, sign: int, lower_bound: bool) -> flint.arb:
    r""":math:`F(B) - 2\pi`, :math:`B = e^{-2\pi\sqrt{ab} + \mathrm{sign}\,M(u_0)}`,
    :math:`|\beta| = |s| e^{-2\pi\sqrt{ab} - M}`, so :math:`B - \beta = B + s e^{-2\pi\sqrt{ab}
    - M} \ge 0`. Where :math:`B \ge 1` the bound :math:`u_S < B` is trivially true
    (:math:`F(\min(B, 1)) - 2\pi = -2\pi`).

    Over a box with :math:`B \le 1/10`, :math:`F = (h - \ln u)/\sqrt{ab}` (Eq. 5) gives
    :math:`F(B) - 2\pi = (h(B) - \mathrm{sign}\,M)/\sqrt{ab}` with :math:`h(B)` from the
    corner at :math:`\rho = |\beta|/B = |s|e^{(\mathrm{sign} - 1)M}`: one enclosure whatever
    the size of :math:`B` (the integral from :math:`B = 10^{-45}` costs Arb many subdivisions)."""
    Bl = balls(box)
    a, b, u0 = Bl["a"], Bl["b"], om.hull(*R["u0"])
    sab = (a * b).sqrt()
    base = (-2 * arb.pi() * sab - om.M(u0)).exp()
    u = (-2 * arb.pi() * sab + sign * om.M(u0)).exp()
    two_pi = 2 * arb.pi()
    if u > 1:
        return -two_pi
    X = Fraction(1, 10)
    if not lower_bound and u < om.exact(X):
        rho = abs(Bl["s"]) * ((sign - 1) * om.M(u0)).exp()
        hB = corner_h(X, b, b / a, -Bl["s"] * base, rho)
        return (hB - sign * om.M(u0)) / sab
    if not u < 1 or (sign > 0 and not lower_bound):
        if lower_bound:
            return arb(0, "inf")
        # F decreases: F(min(B, 1)) <= F(lower end of the ball of B), a point, which keeps
        # acb.integral's lower end exact when a is an interval (B ranges with it); for
        # sign > 0, B >= e^(2M)|beta| keeps the lower end above beta
        u = arb(u.lower())
    umb = u + Bl["s"] * base
    if sign < 0:
        umb = umb.nonnegative_part()
    return om.S(u, b, b / a, -Bl["s"] * base, u_minus_beta=umb) / sab - two_pi


def _F_spec(cid: str, sign: int, text: str) -> Spec:
    return Spec(cid, "Theorem 1, Eq. (4); Proposition 1",
                lambda R: (f"{text} for |c| <= b exp(-2 pi sqrt(ab) - M(u0)); "
                           f"{where(R, ('a', 'b', 'u0'))}"),
                _c_chart,
                lambda R, ch, box: _F_at_bound(R, box, sign, False),
                lambda R, ch, pt: _F_at_bound(R, pt, sign, True))


register(_F_spec("thm1_upper", -1, "eps_S < arcsin(exp(-pi sqrt(ab) - m/2)), i.e. F(exp(-2 pi "
                 "sqrt(ab) - M(u0))) < 2 pi (Theorem 1, Eq. (4), upper bound as printed)"))
register(_F_spec("thm1_upper_corrected", 1, "u_S < exp(-2 pi sqrt(ab) + M(u0)), i.e. F(exp(-2 "
                 "pi sqrt(ab) + M(u0))) < 2 pi (Proposition 1; Theorem 1 corrected: eps_S < "
                 "arcsin(exp(-pi sqrt(ab) + m/2)))"))


def _f_u0_q(R: Region, ch: str, box: Box) -> flint.arb:
    Bl = balls(box)
    a, b, u0 = Bl["a"], Bl["b"], om.hull(*R["u0"])
    beta = -Bl["s"] * om.c_T(a, b, u0) / b
    return om.S(u0, b, b / a, beta) / (a * b).sqrt() - 2 * arb.pi()


register(Spec(
    "f_u0", "Proposition 1 (existence)",
    lambda R: ("f(u0) < u0, i.e. F(u0) < 2 pi, for |c| <= b exp(-2 pi sqrt(ab) - M(u0)) "
               f"(Proposition 1, existence); {where(R, ('a', 'b', 'u0'))}"),
    _c_chart, _f_u0_q, _f_u0_q))


def _thm1_lower_q(R: Region, box: Box, at_point: bool) -> flint.arb:
    r""":math:`q = 2\pi - F(|\beta|) = -(h(|\beta|) + M(u_0) - \ln|s|)/\sqrt{ab}`, from
    :math:`\ln|\beta| = \ln|s| - 2\pi\sqrt{ab} - M(u_0)`; over a box :math:`-\ln|s| \ge
    -\ln\max|s|`; at :math:`c = 0` the statement :math:`u_S > 0` holds (q := -1)."""
    Bl = balls(box)
    a, b, u0 = Bl["a"], Bl["b"], om.hull(*R["u0"])
    beta = -Bl["s"] * om.c_T(a, b, u0) / b
    smax = max(abs(box["s"][0]), abs(box["s"][1]))
    if smax == 0:
        return arb(-1)
    if at_point:
        babs = abs(beta)
        hb = h_at(babs, b, b / a, beta, babs - beta)
        return -(hb + om.M(u0) - om.exact(smax).log()) / (a * b).sqrt()
    hb = corner_h(point_of(R, "X"), b, b / a, beta, arb(1))
    return -(hb + om.M(u0) - om.exact(smax).log()) / (a * b).sqrt()


register(Spec(
    "thm1_lower", "Theorem 1, Eq. (4); Proposition 1 (existence)",
    lambda R: ("u_S > |c/b|, i.e. F(|c/b|) > 2 pi, f(|beta|) > |beta| and eps_S > arcsin "
               "sqrt|c/b|, for 0 < |c| <= b exp(-2 pi sqrt(ab) - M(u0)) (Theorem 1; "
               f"Proposition 1, existence); {where(R, ('a', 'b', 'u0', 'X'))}"),
    _c_chart,
    lambda R, ch, box: _thm1_lower_q(R, box, False),
    lambda R, ch, pt: _thm1_lower_q(R, pt, True)))


# ----------------------------------------------------------------------------------------
# The tail ab >= T (a = infinity included), in (b, eta = b/a, beta)
# ----------------------------------------------------------------------------------------
def beta_cap(T: Fraction, m: flint.arb) -> Fraction:
    r"""The smallest power of ten :math:`B = 10^{-k} \ge e^{-2\pi\sqrt T - m}`."""
    e = (-2 * arb.pi() * om.exact(T).sqrt() - m).exp()
    k = int(-float((e.upper().log() / arb(10).log()).upper()))
    while not (om.exact(Fraction(1, 10**k)) >= e):
        k -= 1
    while om.exact(Fraction(1, 10**(k + 1))) >= e:
        k += 1
    return Fraction(1, 10**k)


def _tail_m(R: Region) -> flint.arb:
    K = point_of(R, "K")
    return om.exact(K) if K > 0 else om.M(om.exact(point_of(R, "u0")))


def _tail_dims(R: Region, with_beta: bool = True) -> dict[str, Interval]:
    T, u0, K = point_of(R, "ab_min"), point_of(R, "u0"), point_of(R, "K")
    b_lo, b_hi = R["b"]
    if not (0 < b_lo and b_hi < 1 and T > 0 and K >= 0 and (0 < u0 < 1 or (u0 == 1 and K > 0))):
        raise ValueError("need 0 < b < 1, ab_min > 0, K >= 0, 0 < u0 < 1 (u0 = 1 with K > 0)")
    dims = {"b": R["b"], "eta": (ZERO, b_hi * b_hi / T)}
    if with_beta:
        B = beta_cap(T, _tail_m(R))
        dims["beta"] = (-B, B)
    return dims


def _tail_charts(R: Region) -> dict[str, dict[str, Interval]]:
    d = _tail_dims(R)
    return {"far": {**d, "u": (point_of(R, "X"), point_of(R, "u0"))},
            "corner": {**d, "rho": (ZERO, ONE)}}


def _tail_value(R: Region, chart: str, box: Box, part: str) -> flint.arb:
    Bl = balls(box)
    b, eta, beta = Bl["b"], Bl["eta"].nonnegative_part(), Bl["beta"]
    if chart == "far":
        lo, hi = box["u"]
        return (h1_interval(lo, hi, b, eta, beta) if part == "h1"
                else h_interval(lo, hi, b, eta, beta))
    return corner_h(point_of(R, "X"), b, eta, beta, Bl["rho"], part)


def _tail_where(R: Region) -> str:
    return where(R, ("b", "ab_min", "u0", "X", "K"))


def _tail_range(R: Region) -> str:
    m = "K" if point_of(R, "K") > 0 else "M(u0)"
    return (f"every ab >= ab_min (a = infinity included) and every |c| <= b exp(-2 pi sqrt(ab) "
            f"- {m}) (contained in |c/b| <= {_q(beta_cap(point_of(R, 'ab_min'), _tail_m(R)))})")


register(Spec(
    "h_bound_tail", "Theorem 1 (for ab large enough); Sup. Sec. III",
    lambda R: (f"|h(u)| <= {'K' if point_of(R, 'K') > 0 else 'M(u0)'} for |c/b| < u <= u0, "
               f"{_tail_range(R)}, every b of the region (Sup. Sec. III, Eq. (5)); "
               f"{_tail_where(R)}"),
    _tail_charts,
    lambda R, ch, box: abs(_tail_value(R, ch, box, "h")) - _tail_m(R),
    lambda R, ch, pt: abs(_tail_value(R, ch, pt, "h")) - _tail_m(R)))

register(Spec(
    "h1_bound_tail", "Sup. Sec. III (for ab large enough)",
    lambda R: (f"|h1(u)| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0) for |c/b| < u <= u0, {_tail_range(R)}, "
               f"every b of the region (Sup. Sec. III); {_tail_where(R)}"),
    _tail_charts,
    lambda R, ch, box: abs(_tail_value(R, ch, box, "h1")) - _h1_bound(om.hull(*R["u0"])),
    lambda R, ch, pt: abs(_tail_value(R, ch, pt, "h1")) - _h1_bound(om.hull(*R["u0"]))))


def _h2_tail_q(R: Region, ch: str, box: Box) -> flint.arb:
    Bl = balls(box)
    lo, hi = box["u"]
    return abs(h2_interval(lo, hi, Bl["b"], Bl["eta"].nonnegative_part())) - 2 * arb(2).log()


register(Spec(
    "h2_bound_tail", "Sup. Sec. III (for ab large enough)",
    lambda R: ("|h2(u)| <= 2 ln 2 for 0 < u <= u0, every ab >= ab_min (a = infinity included) "
               f"and every b of the region (Sup. Sec. III); {_tail_where(R)}"),
    lambda R: {"u": {**_tail_dims(R, with_beta=False), "u": (ZERO, point_of(R, "u0"))}},
    _h2_tail_q, _h2_tail_q))

# the same claims on cells of (ab, b) (the thresholds T(b) of issue 22)
from riemann_tre.judge import claims_ab  # noqa: E402, F401

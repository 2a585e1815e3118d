r"""Monodromy: continuation of :math:`F(u)` around loops in ``u`` and of the periods around a
loop of the parameter ``c`` (Picard-Lefschetz).

u-loop (main text after Fig. 3; Sup. Sec. III)
----------------------------------------------
Continue :math:`F(u) = \int_u^1\omega` while :math:`u = r e^{2\pi i t}`. Since
:math:`dF/du = -\omega/du`, the jump after the loop is :math:`-\int_{\text{loop}}\omega`, computed
by integrating along the loop with sheet tracking. For :math:`|\beta| < r < 1` the loop is the
cycle :math:`\delta`: the jump is :math:`-\oint_\delta\omega = -2\pi i k`, so
:math:`F(u) + k\ln u` returns (Picard-Lefschetz: :math:`\gamma \mapsto \gamma - \delta` for the
counter-clockwise :math:`\delta`, i.e. :math:`\gamma + \delta` for the clockwise one). For
:math:`r < |\beta|` (``c > 0``) one turn ends on the other sheet, with jump
:math:`2(F(0) - F(r))` that vanishes as :math:`r \to 0` (no logarithm); two turns give
:math:`-\oint_{\tilde\delta}\omega = 0`, so :math:`F(v^2)` is single-valued in ``v`` (Lemma,
Sup. Sec. III).

c-loop
------
Let :math:`c(t) = c_0 e^{2\pi i t}`, so :math:`\beta(t)` circles 0 once. The period over
:math:`\delta` (a circle of radius :math:`\rho`, :math:`|\beta| < \rho < \min(1,|\alpha|)`) is
continued trivially. The path of :math:`\sigma` from the branch point :math:`e(t)`
(:math:`0` for :math:`c_0 > 0`, :math:`\beta(t)` for :math:`c_0 < 0`) to 1 is deformed
continuously so that it never meets a cut: along the ray of angle :math:`t` turns (opposite to
:math:`\beta` when :math:`c_0 > 0`, through it when :math:`c_0 < 0`) out to radius :math:`\rho`,
clockwise along :math:`|x| = \rho` back to angle 0, then along :math:`[\rho, 1]`. At
:math:`t = 1` the path has gained one clockwise turn round :math:`\delta`. The monodromy matrix
``M`` (on the period vector :math:`(\Pi_\delta, \Pi_\sigma)`) is recovered by solving
:math:`\Pi(1) = M\,\Pi(0)` over the integers.

The Picard-Lefschetz formula for a curve (complex dimension :math:`n = 1`; Arnold, Gusein-Zade,
Varchenko) is :math:`T(\gamma) = \gamma + (-1)^{n(n+1)/2}\langle\gamma,\delta\rangle\delta
= \gamma - \langle\gamma,\delta\rangle\delta` for one simple loop of a Morse parameter. One turn
of ``c`` about 0 is a *full* twist of the colliding pair :math:`\beta, 0`: the local model
:math:`y^2 = x(x-\beta) = (x - \beta/2)^2 - \beta^2/4` has the Morse parameter
:math:`\varepsilon = \beta^2/4`, which turns twice. The prediction is therefore
:math:`T^2(\gamma) = \gamma - 2\langle\gamma,\delta\rangle\delta`.

Examples
--------
Continued once round :math:`|u| = 0.3` (outside :math:`|\beta| = 1/60`), :math:`F` comes back
changed by minus the period over :math:`\delta`, on the sheet it started from:

>>> import mpmath
>>> from riemann_tre.geometry.params import Parameters, alpha_beta
>>> out = u_loop(Parameters("12.54", "0.06", "0.001"), "0.3", dps=15)
>>> print(mpmath.nstr(out.jump.imag, 12), mpmath.nstr(out.period.imag, 12), out.end_sheet)
-7.21745794585 7.21745794585 1
>>> bool(abs(out.difference) < 1e-20)
True
>>> "end sheet" in out._repr_html_()
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import flint
import mpmath

from riemann_tre.core.display import SHOWN_DIGITS, html_table, number, with_error
from riemann_tre.core.errors import DomainError, PrecisionError
from riemann_tre.core.numbers import arb_to_mpf, ball_result, pow10_neg, to_arb
from riemann_tre.core.precision import loop_clearance, resolve_dps, working_dps
from riemann_tre.core.result import Result, with_relative
from riemann_tre.geometry.cycles import default_delta_radius, delta, intersection_number, sigma
from riemann_tre.geometry.params import Parameters, alpha_beta
from riemann_tre.geometry.paths import Arc, Path, Segment
from riemann_tre.integrals.periods import (
    circle_integral_arb,
    circle_period_trapezoid,
    delta_period,
)
from riemann_tre.integrals.quadrature import integrate, omega


@dataclass(frozen=True)
class ULoop:
    r"""The continuation of :math:`F` round :math:`|u| = r`
    (:func:`~riemann_tre.integrals.monodromy.u_loop`).

    ``period``, ``log_return`` are set outside :math:`|\beta|` (``r > |beta|``),
    ``closed_form`` inside it (one or an even number of turns), with ``closed_form_error``
    (a rigorous bound: :func:`inner_jump_closed_form`) and ``difference_error`` (the jump's
    ``error`` plus ``closed_form_error``); ``difference`` is the Picard-Lefschetz test (0 up
    to the error) whenever a prediction exists, else ``None``.
    A notebook shows it as a table (``_repr_html_``).
    """

    radius: Any
    turns: int
    jump: Any
    error: Any
    end_sheet: int
    period: Any = None
    difference: Any = None
    log_return: Any = None
    closed_form: Any = None
    closed_form_error: Any = None
    difference_error: Any = None
    period_error: Any = None
    log_return_error: Any = None

    def _repr_html_(self) -> str:
        rows: list[tuple[str, Any]] = [
            ("loop", f"|u| = {self.radius}, {self.turns} turn(s)"),
            ("jump of F", with_error(self.jump, self.error)),
            ("end sheet", f"{self.end_sheet:+d}"),
        ]
        errors = {"closed_form": self.closed_form_error, "difference": self.difference_error,
                  "period": self.period_error, "log_return": self.log_return_error}
        for name in ("period", "log_return", "closed_form", "difference"):
            v = getattr(self, name)
            if v is not None:  # with its error where the loop has one (the decimal contract)
                err = errors.get(name)
                rows.append((name.replace("_", " "), with_error(v, err) if err is not None
                             else number(v, 3 if name == "difference" else SHOWN_DIGITS)))
        return html_table(rows, caption="monodromy of F in u")


@dataclass(frozen=True)
class CLoop:
    r"""The monodromy of :math:`(\Pi_\delta, \Pi_\sigma)` round a c-loop
    (:func:`~riemann_tre.integrals.monodromy.c_loop`);
    a notebook shows it as a table (``_repr_html_``)."""

    matrix: list[list[int]]
    raw: list[list[Any]]
    residual: Any
    predicted: list[list[int]]
    intersection_sigma_delta: int
    max_step: Any
    steps: int
    radius: Any
    periods_start: tuple[Any, Any]
    periods_end: tuple[Any, Any]

    def _repr_html_(self) -> str:
        rows: list[tuple[str, Any]] = [
            ("matrix", str(self.matrix)), ("predicted (Picard-Lefschetz)", str(self.predicted)),
            ("residual", number(self.residual, 3)), ("max step", number(self.max_step, 3)),
            ("<\u03c3, \u03b4>", str(self.intersection_sigma_delta)),
            ("steps", str(self.steps)), ("radius", number(self.radius, 8)),
        ]
        return html_table(rows, caption="monodromy of the periods in c")


def u_loop(p: Parameters, radius: Any, turns: int = 1, *, dps: int | None = None) -> ULoop:
    r"""Continue :math:`F` once (or ``turns`` times) round :math:`|u| = r` from :math:`u = r`.

    Returns a :class:`ULoop`: ``jump`` (:math:`F(re^{2\pi i\,turns}) - F(r)` by integration
    along the loop),
    ``end_sheet``, and for :math:`r > |\beta|`: ``period`` (closed form
    :math:`\oint_\delta\omega`), ``difference`` = jump + turns * period (0 by Picard-Lefschetz)
    and ``log_return`` = :math:`[F + k\ln u]_{\text{end}} - [F + k\ln u]_{\text{start}}`; for
    :math:`r < |\beta|`: ``closed_form`` = :math:`2(F(0) - F(r))` (one turn) or 0 (two turns).
    """
    dps = resolve_dps(dps)
    with working_dps(dps):
        r = mpmath.mpmathify(radius)
        if not 0 < r < min(mpmath.mpf(1), abs(p.alpha)):
            raise DomainError(f"the loop radius must satisfy 0 < r < min(1, |alpha|), got {radius}")
        if abs(abs(p.beta) - r) < loop_clearance(dps):
            raise DomainError(f"the loop |u| = {radius} passes through the branch point beta")
        # decided before the loop is integrated (issue 20: at c < 0 the loop |u| = 1e-300
        # reached the quadrature and failed there with a ZeroDivisionError)
        if r < abs(p.beta) and p.regime != "rotating":
            raise DomainError(f"inside |beta| the loop is defined for c > 0 only (|u| = {radius} "
                              f"< |beta| = {mpmath.nstr(abs(p.beta), 8)} with c <= 0)")
    loop = Arc(0, radius, 0, turns)
    along = integrate(p, omega(p), loop, dps=dps)
    out: dict[str, Any] = {"radius": radius, "turns": turns}
    with working_dps(dps):
        jump = -along.value
        out["jump"], out["error"], out["end_sheet"] = jump, along.error, along.extra["end_sheet"]
        if r > abs(p.beta):
            per = delta_period(p, dps=dps)
            k = per.value / (2j * mpmath.pi)
            out["period"], out["period_error"] = per.value, per.error
            out["difference"] = jump + turns * per.value
            out["log_return"] = jump + k * 2j * mpmath.pi * turns
            # both sums: the errors of their terms and the rounding of the sum at this precision
            with working_dps(dps + 10):
                size = abs(jump) + turns * abs(per.value)
                err = with_relative(along.error + turns * per.error, size, dps + 8)
            out["difference_error"] = out["log_return_error"] = err
        else:
            # One turn collapses onto [0, r] travelled on both sheets: jump = 2 (F(0) - F(r)),
            # formed as 2 int_0^r omega in closed form (no cancellation of F(0) and F(r));
            # an even number of turns is a multiple of delta-tilde, whose period is 0.
            cf = None
            if turns == 1:
                cf = inner_jump_closed_form(p, radius, dps=dps)
            elif turns % 2 == 0:
                cf = Result(mpmath.mpf(0), mpmath.mpf(0), dps, "exact: delta-tilde", True)
            if cf is not None:
                out["closed_form"], out["closed_form_error"] = cf.value, cf.error
                out["difference"] = jump - cf.value
                out["difference_error"] = along.error + cf.error
    return ULoop(**out)


def inner_jump_closed_form(p: Parameters, radius: Any, *, dps: int | None = None) -> Result:
    r"""The jump :math:`2(F(0) - F(r)) = 2\int_0^r\omega` of one turn of the u-loop inside
    :math:`|\beta|` (``c > 0``, :math:`0 < r < |\beta|`), in closed form and rigorous (Arb).

    The difference :math:`F(0) - F(r)` of two values of size 1 loses every digit when it is
    of size :math:`\sqrt r` (issue 20: at :math:`r = 10^{-300}` it gave :math:`3.7\cdot
    10^{-40}`, rounding noise, for :math:`3.57\cdot10^{-149}`). Here the integral over
    :math:`[0, r]` is reduced directly: :math:`x = r/(1+s)` sends :math:`s \in [0, \infty)`
    onto :math:`(0, r]` and the branch point 0 to :math:`s = \infty`; with
    :math:`q_e = 1 - r/e` for :math:`e \in \{\beta, \alpha, 1\}` (all in :math:`(0, 2)`),
    :math:`x - e = -e\,(s + q_e)/(1+s)` and

    .. math::

        \int_0^r \frac{1 - bx}{b}\frac{dx}{y} = \sqrt{\frac{r}{\alpha\beta}}
        \Bigl[\frac{2}{b}R_F(q_\beta, q_\alpha, q_1)
              - \frac{2r}{3}R_J(q_\beta, q_\alpha, q_1, 1)\Bigr],

    every argument formed without cancellation, so the ball keeps its relative precision
    at any :math:`r`. The error is the ball's radius (a bound).

    >>> from riemann_tre.geometry.params import Parameters
    >>> r = inner_jump_closed_form(Parameters("12.54", "0.06", "0.001"), "1e-300", dps=20)
    >>> print(mpmath.nstr(r.value, 15), r.rigorous)
    3.57199813184547e-149 True
    """
    from riemann_tre.core.numbers import ball_meets_tolerance
    from riemann_tre.integrals.carlson import rf_real, rj_real

    dps = resolve_dps(dps)
    if p.regime != "rotating":
        raise DomainError("the jump inside |beta| is defined for c > 0 only")
    ball = None
    for extra in (5, dps + 10):
        with working_dps(dps + extra):
            a, b, c = p.arb()
            alpha, beta = alpha_beta(a, b, c)
            R = to_arb(radius)
            if not (R > 0 and R < abs(beta) and R < 1 and R < abs(alpha)):
                raise DomainError(f"the radius must satisfy 0 < r < min(|beta|, 1, |alpha|), "
                                  f"got {radius}")
            one = flint.arb(1)
            qb, qa, q1 = one - R / beta, one - R / alpha, one - R
            rf, rj = rf_real(qb, qa, q1), rj_real(qb, qa, q1, one)
            scale = (R / (alpha * beta)).sqrt()
            ball = 2 * scale * (2 / b * rf - 2 * R / 3 * rj)
            if ball_meets_tolerance(ball, dps + 2) and bool(ball > 0):
                break
    assert ball is not None
    with working_dps(dps):
        # relative: the value is of size sqrt(r), far below 1, and every digit is wanted
        mid, rad = arb_to_mpf(ball)
        rad += abs(mid) * mpmath.ldexp(1, 3 - mpmath.mp.prec)  # rounding of the midpoint
        if not rad <= abs(mid) * pow10_neg(dps):
            raise PrecisionError(f"2 int_0^r omega: the Arb radius {mpmath.nstr(rad, 3)} "
                                 f"exceeds the tolerance for {dps} digits")
        return Result(mid, rad, dps, "2 int_0^r omega, carlson-arb (R_F, R_J)", True,
                      {"radius": radius})


def u_loop_arb(p: Parameters, radius: Any, turns: int = 1, *,
               dps: int | None = None) -> Result:
    r"""The jump :math:`F(re^{2\pi i\,turns}) - F(r)` of :func:`u_loop`, certified: an Arb
    enclosure (``acb.integral``) of :math:`-\int_0^{2\pi\,turns}\omega(x(\theta))\,x'(\theta)
    \,d\theta` along :math:`x = re^{i\theta}`.

    The continuation along the loop is written in closed form, so no sheet has to be tracked:
    :math:`\sqrt{x(x-\beta)} = x\sqrt{1 - \beta/x}` for :math:`r > |\beta|` (then
    :math:`\operatorname{Re}(1 - \beta/x) > 0` on the loop) and :math:`\sqrt r\,e^{i\theta/2}
    \sqrt{x - \beta}` for :math:`r < |\beta|`, :math:`c > 0` (then
    :math:`\operatorname{Re}(x - \beta) > 0`); :math:`\sqrt{1-x}` and :math:`\sqrt{x - \alpha}`
    have positive real parts for :math:`r < \min(1, |\alpha|)`. Each factor is Arb's principal
    root with the ``analytic`` flag (a non-finite ball when a cut would be touched), and all
    are positive at :math:`\theta = 0`, the sheet on which :math:`F(u) = \int_u^1\omega` is
    real. The radius must be exact and separated from :math:`|\beta|` (certified).

    >>> from riemann_tre.geometry.params import Parameters
    >>> p = Parameters("12.54", "0.06", "0.001")
    >>> j = u_loop_arb(p, "0.3", dps=20)
    >>> per = delta_period(p, dps=20)
    >>> print(mpmath.nstr(j.value.imag, 12), j.rigorous)
    -7.21745794585 True
    >>> bool(abs(j.value + per.value) <= j.error + per.error)  # the jump is minus the period
    True
    """
    dps = resolve_dps(dps)
    with working_dps(dps + 5):
        a, b, c = p.arb()
        alpha, beta = -a / b, -c / b
        R = to_arb(radius)
        if not (R > 0 and R < 1 and R < abs(alpha)):
            raise DomainError(f"the loop radius must satisfy 0 < r < min(1, |alpha|), got {radius}")
        outside = bool(R > abs(beta))
        if not outside and not bool(R < abs(beta)):
            raise DomainError(f"the loop |u| = {radius} is not separated from |beta| (certified)")
        if not outside and not bool(c > 0):
            raise DomainError("inside |beta| the loop is defined for c > 0 only")
        ball = -circle_integral_arb(b, alpha, beta, R, turns, outside=outside)
        return ball_result(ball, dps, "acb.integral along |x| = r (closed-form continuation)",
                           {"radius": radius, "turns": turns, "outside_beta": outside})


@dataclass(frozen=True)
class CLoopCertified:
    r"""The c-loop monodromy with certified integer entries (:func:`c_loop_arb`): ``entries``
    are the Arb balls that each contain exactly one integer, the entry of ``matrix``."""

    matrix: list[list[int]]
    entries: list[list[Any]]
    predicted: list[list[int]]
    intersection_sigma_delta: int
    radius: Any
    jump: Result
    periods: tuple[Result, Result]


def c_loop_arb(p: Parameters, *, dps: int | None = None, radius: Any = None) -> CLoopCertified:
    r"""The monodromy of :math:`(\Pi_\delta, \Pi_\sigma)` round the c-loop of :func:`c_loop`,
    with its integers certified.

    Along the c-loop the continuation is in closed form (module docstring for the paths): with
    :math:`\beta(t) = \beta_0 e^{2\pi it}` and :math:`x = s e^{2\pi it}` on the ray,
    :math:`x(x - \beta(t)) = s(s - \beta_0)e^{4\pi it}`, so :math:`\sqrt{x(x-\beta(t))} =
    \sqrt{s(s - \beta_0)}\,e^{2\pi it}`, which at :math:`t = 1` is the value it started with;
    on :math:`|x| = \rho` it is :math:`x\sqrt{1 - \beta(t)/x}` (principal,
    :math:`|\beta(t)/x| < 1`), which meets the ray's value at :math:`s = \rho`; the other
    factor does not depend on :math:`t`. The path never meets a branch point, so at
    :math:`t = 1` half of :math:`\sigma` is :math:`\int_e^1\omega` plus one clockwise turn of
    :math:`|x| = \rho` on the principal sheet: :math:`\Pi_\sigma(1) = \Pi_\sigma + 2J` with
    :math:`J` the u-loop jump at radius :math:`\rho` (:func:`u_loop_arb`, certified), and
    :math:`\Pi_\delta(1) = \Pi_\delta`. The entries of ``matrix`` solve :math:`\Pi(1) =
    M\,\Pi(0)` in Arb (:math:`\Pi_\delta` is imaginary and :math:`\Pi_\sigma` real for real
    ``c``) and are certified integers when each ball holds exactly one.

    >>> from riemann_tre.geometry.params import Parameters
    >>> out = c_loop_arb(Parameters("12.54", "0.06", "0.001"), dps=20)
    >>> out.matrix, out.matrix == out.predicted
    ([[1, 0], [-2, 1]], True)
    """
    from riemann_tre.core.numbers import mpf_to_arb
    from riemann_tre.integrals.periods import sigma_period

    if p.regime == "separatrix":
        raise DomainError("the c-loop needs c != 0 (it turns c around 0 at radius |c|)")
    dps = resolve_dps(dps)
    with working_dps(dps):
        rho = mpmath.mpmathify(radius) if radius is not None else default_delta_radius(p)
    jump = u_loop_arb(p, rho, dps=dps)
    if not jump.extra["outside_beta"]:
        raise DomainError(f"the radius must separate the branch points: |beta| < rho < "
                          f"min(1, |alpha|), got {radius}")
    pd, ps = delta_period(p, dps=dps), sigma_period(p, dps=dps)

    def ball(r: Result) -> flint.acb:
        v = mpmath.mpc(r.value)
        return flint.acb(flint.arb(mpf_to_arb(v.real), mpf_to_arb(r.error)),
                         flint.arb(mpf_to_arb(v.imag), mpf_to_arb(r.error)))

    with working_dps(dps):
        D, S, J = ball(pd), ball(ps), ball(jump)
        S1 = S + 2 * J
        # Pi(1) = M Pi(0) with Pi_delta in iR, Pi_sigma in R: M[0] = (1, 0) (delta continues
        # to itself); M[1] = (Im S1 / Im D, Re S1 / Re S): each ball must hold one integer.
        entries = [[flint.arb(1), flint.arb(0)], [S1.imag / D.imag, S1.real / S.real]]
        matrix = []
        for row in entries:
            ints = []
            for e in row:
                n = e.unique_fmpz()
                if n is None:
                    raise PrecisionError(f"the c-loop entry {e} does not hold one integer")
                ints.append(int(n))
            matrix.append(ints)
    dl, sg = delta(p, rho), sigma(p)
    n_sd, n_dd = intersection_number(p, sg, dl), intersection_number(p, dl, dl)
    predicted = [[1 - 2 * n_dd, 0], [-2 * n_sd, 1]]
    return CLoopCertified(matrix, entries, predicted, n_sd, rho, jump, (pd, ps))


def _sigma_path(p: Parameters, beta_t: Any, t: Any, rho: Any, rotating: bool) -> Path:
    """The deformed half of sigma at parameter ``t`` of the c-loop (module docstring)."""
    direction = mpmath.expjpi(2 * t)
    start = 0 if rotating else beta_t
    r0 = 0 if rotating else abs(beta_t)
    pieces: list[Any] = [Segment(start, rho * direction)] if r0 < rho else []
    if t != 0:
        pieces.append(Arc(0, rho, t, 0))
    pieces.append(Segment(rho, 1))
    return Path(pieces)


def c_loop(p: Parameters, steps: int = 12, *, dps: int | None = None,
           radius: Any = None) -> CLoop:
    r"""Continue :math:`(\Pi_\delta, \Pi_\sigma)` while :math:`c` turns once round 0.

    Returns a :class:`CLoop`: ``matrix`` (the integer monodromy matrix), ``raw`` (the real
    solution before
    rounding), ``residual`` (max distance to the nearest integers), ``predicted`` (from the
    intersection numbers and Picard-Lefschetz, squared for the full twist), ``max_step`` (the
    largest change of a period between consecutive steps, relative to :math:`|\Pi_\delta|`:
    small values show the continuation never jumped by a period) and the periods.
    """
    if p.regime == "separatrix":
        raise DomainError("the c-loop needs c != 0 (it turns c around 0 at radius |c|)")
    dps = resolve_dps(dps)
    rotating = p.regime == "rotating"
    with working_dps(dps):
        rho = mpmath.mpmathify(radius) if radius is not None else default_delta_radius(p)
        if not abs(p.beta) < rho < min(1, abs(p.alpha)):
            raise DomainError(
                f"the radius must separate the branch points: |beta| < rho < min(1, |alpha|), "
                f"got {radius}"
            )
        beta0 = p.beta
    history = []
    for j in range(steps + 1):
        with working_dps(dps):
            t = mpmath.mpf(j) / steps
            beta_t = beta0 * mpmath.expjpi(2 * t)
        pd = circle_period_trapezoid(p, rho, dps=dps, beta=beta_t).value
        half = integrate(p, omega(p), _sigma_path(p, beta_t, t, rho, rotating), dps=dps,
                         beta=beta_t).value
        with working_dps(dps):
            history.append((t, pd, 2 * half))
    with working_dps(dps):
        (_, d0, s0), (_, d1, s1) = history[0], history[-1]
        A = mpmath.matrix([[mpmath.re(d0), mpmath.re(s0)], [mpmath.im(d0), mpmath.im(s0)]])
        raw = []
        for target in (d1, s1):
            sol = mpmath.lu_solve(A, mpmath.matrix([mpmath.re(target), mpmath.im(target)]))
            raw.append([sol[0], sol[1]])
        matrix = [[int(mpmath.nint(v)) for v in row] for row in raw]
        residual = max(abs(v - mpmath.nint(v)) for row in raw for v in row)
        scale = abs(d0)
        max_step = max(
            max(abs(h2[1] - h1[1]), abs(h2[2] - h1[2])) / scale
            for h1, h2 in zip(history, history[1:])
        )
        # Prediction: T^2(gamma) = gamma - 2 <gamma, delta> delta, with <.,.> from geometry.
        dl, sg = delta(p, rho), sigma(p)
        n_sd = intersection_number(p, sg, dl)
        n_dd = intersection_number(p, dl, dl)
        predicted = [[1 - 2 * n_dd, 0], [-2 * n_sd, 1]]
        return CLoop(matrix=matrix, raw=raw, residual=residual, predicted=predicted,
                     intersection_sigma_delta=n_sd, max_step=max_step, steps=steps,
                     radius=rho, periods_start=(d0, s0), periods_end=(d1, s1))

"""Regressions of the last CLI fuzz failures (issue 20, part 3, and ``hbound --dps``).

Every known answer comes from an independent route: mpmath quadrature of the integral written
out here (no library code), the leading term of a closed form, or the Carlson closed form of
the delta period against the refusal of the trapezoid.
"""

from __future__ import annotations

import contextlib
import io
import time

import mpmath
import pytest

from riemann_tre.cli.main import main
from riemann_tre.core.errors import ConvergenceError, DomainError
from riemann_tre.geometry.params import Parameters
from riemann_tre.hfunction.scan import scan_bounds
from riemann_tre.integrals.monodromy import c_loop, inner_jump_closed_form, u_loop
from riemann_tre.integrals.periods import circle_period_trapezoid, delta_period

RACKET = ("12.54", "0.06")
#: Seconds one refused call may take on a loaded 2-core machine (it took about 60 s of CPU).
REFUSAL_SECONDS = 20


def _cli(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(list(argv))
    return code, out.getvalue(), err.getvalue()


def _abc(a: str, b: str, c: str) -> tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf]:
    return mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(c)


def _inner_jump_reference(a: str, b: str, c: str, r: str, dps: int = 60) -> mpmath.mpf:
    r"""2 int_0^r omega by mpmath at ``dps`` digits, with x = r t^2 (analytic on [0, 1]) and
    the factor sqrt(r) taken out (mpmath's tolerance is absolute)."""
    with mpmath.workdps(dps):
        A, B, C = _abc(a, b, c)
        R = mpmath.mpf(r)
        al, be = -A / B, -C / B

        def f(t: mpmath.mpf) -> mpmath.mpf:
            x = R * t * t
            return 2 * (1 / B - x) / mpmath.sqrt((x - be) * (x - al) * (1 - x))

        return 2 * mpmath.sqrt(R) * mpmath.quad(f, [0, 1])


# --- 1. monodromy --loop u --radius 1e-300 at c < 0: ZeroDivisionError ---------------------
def test_u_loop_tiny_radius_c_negative_is_refused_in_one_line() -> None:
    code, out, err = _cli("monodromy", "--a", *RACKET[:1], "--b", RACKET[1], "--c", "-0.001",
                          "--loop", "u", "--radius", "1e-300")
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "c > 0" in err
    with pytest.raises(DomainError, match="c > 0"):
        u_loop(Parameters(*RACKET, "-0.001"), "1e-300")


# --- 3. the closed form inside |beta| without cancellation ---------------------------------
@pytest.mark.parametrize("r", ["1e-300", "1e-20", "0.01", "0.0166"])
def test_inner_jump_closed_form_against_mpmath(r: str) -> None:
    p = Parameters(*RACKET, "0.001")
    cf = inner_jump_closed_form(p, r, dps=40)
    ref = _inner_jump_reference(*RACKET, "0.001", r)
    assert cf.rigorous and cf.error <= abs(ref) * mpmath.mpf(10) ** -40
    assert abs(cf.value - ref) <= cf.error + abs(ref) * mpmath.mpf(10) ** -45


def test_u_loop_1e_300_closed_form_is_the_jump() -> None:
    """The issue: closed_form 3.67e-40 (rounding noise of F(0) - F(r)) where the jump is
    3.57e-149; now both agree with the leading term 4 sqrt(r)/(b sqrt(alpha beta))."""
    p = Parameters(*RACKET, "0.001")
    out = u_loop(p, "1e-300", dps=30)
    with mpmath.workdps(50):
        a, b, c = _abc(*RACKET, "0.001")
        lead = 4 * mpmath.sqrt(mpmath.mpf("1e-300")) / (b * mpmath.sqrt((a / b) * (c / b)))
        # the next term is O(r) relative: far below 30 digits
        assert abs(out.closed_form - lead) <= out.closed_form_error + abs(lead) * 1e-40
        assert out.closed_form_error <= abs(lead) * mpmath.mpf(10) ** -30
        assert abs(out.difference) <= out.difference_error
        assert abs(out.jump - lead) <= out.error
        assert abs(out.difference) < abs(lead) * 1e-6  # Picard-Lefschetz holds


# --- 2. refusals that took a minute --------------------------------------------------------
@pytest.mark.parametrize("argv", [
    ("period", "--c", "-0.05999999999994"),
    ("monodromy", "--c", "-0.05999999999994", "--loop", "c", "--steps", "4"),
    ("period", "--c", "-0.001", "--cycle", "delta", "--radius", "0.0166666666666666666667"),
])
def test_thin_annulus_is_refused_at_once(argv: tuple[str, ...]) -> None:
    t0 = time.process_time()
    code, out, err = _cli(argv[0], "--a", RACKET[0], "--b", RACKET[1], *argv[1:])
    assert time.process_time() - t0 < REFUSAL_SECONDS
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "trapezoid" in err and "closed form" in err


def test_thin_annulus_closed_form_still_available() -> None:
    """The refusal is of the trapezoid only: the Carlson closed form of the delta period at
    c within 1e-12 of -b is fast and agrees with the expansion of the integral over the gap
    [0, beta] computed by mpmath (2i int_0^beta (1-bx)/(b sqrt|P|) dx, x = beta sin^2)."""
    c = "-0.05999999999994"
    p = Parameters(*RACKET, c)
    t0 = time.process_time()
    with pytest.raises(ConvergenceError, match="would need"):
        circle_period_trapezoid(p, "0.9999999999995", dps=30)
    with pytest.raises(ConvergenceError):
        c_loop(p, steps=4, dps=30)
    per = delta_period(p, dps=30)
    assert time.process_time() - t0 < REFUSAL_SECONDS
    with mpmath.workdps(60):
        a, b, cc = _abc(*RACKET, c)
        al, be = -a / b, -cc / b

        def f(th: mpmath.mpf) -> mpmath.mpf:  # x = beta sin^2 th: dx/sqrt(x(beta-x)) = 2 dth
            x = be * mpmath.sin(th) ** 2
            return 2 * (1 - b * x) / (b * mpmath.sqrt((x - al) * (1 - x)))

        ref = 2 * mpmath.quad(f, mpmath.linspace(0, mpmath.pi / 2, 9))
        assert abs(per.value.imag - ref) <= per.error + abs(ref) * mpmath.mpf(10) ** -28


def test_trapezoid_in_reach_still_converges() -> None:
    """Away from the edges the trapezoid is unchanged and agrees with the closed form."""
    p = Parameters(*RACKET, "-0.001")
    v = circle_period_trapezoid(p, "0.018", dps=30)
    chk = delta_period(p, dps=30)
    assert abs(v.value - chk.value) <= v.error + chk.error


# --- 4. hbound --dps: the scan honours the digits ------------------------------------------
def test_hbound_scan_interior_sup_has_the_digits_asked_for() -> None:
    """Rotating racket, c = 5.33e-7: sup|h| is interior. Reference: mpmath solves
    h'(u) = 1/u - sqrt(ab) omega(u) = 0 and integrates h(u*) = sqrt(ab) int_u*^1 omega
    + ln u* at 60 digits; the scan at 40 digits used to agree to about 16."""
    c = "5.33e-7"
    s = scan_bounds(Parameters(*RACKET, c), "0.5", dps=40, grid=9, which=("h",))
    assert s.sup_h is not None and s.sup_h.where == "interior"
    with mpmath.workdps(60):
        a, b, cc = _abc(*RACKET, c)
        al, be = -a / b, -cc / b

        def om(x: mpmath.mpf) -> mpmath.mpf:
            return (1 - b * x) / (b * mpmath.sqrt(x * (x - be) * (x - al) * (1 - x)))

        us = mpmath.findroot(lambda u: 1 / u - mpmath.sqrt(a * b) * om(u), mpmath.mpf("0.00318"))

        def g(t: mpmath.mpf) -> mpmath.mpf:  # x = 1 - t^2
            x = 1 - t * t
            return 2 * (1 - b * x) / (b * mpmath.sqrt(x * (x - be) * (x - al)))

        ref = mpmath.sqrt(a * b) * mpmath.quad(g, mpmath.linspace(0, mpmath.sqrt(1 - us), 9))
        ref += mpmath.log(us)
        assert abs(s.sup_h.value - ref) < mpmath.mpf(10) ** -38
        assert s.sup_h.error is not None and abs(s.sup_h.value - ref) <= s.sup_h.error + 1e-45
        # M(u0) = 2 ln(1 + sqrt 2)/sqrt(1 - u0) + 2 ln 2, at the requested digits
        M = 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(mpmath.mpf(1) / 2) + 2 * mpmath.log(2)
        assert abs(s.bound_h - M) <= s.bound_errors["h"] <= mpmath.mpf(10) ** -39

"""Independent high-precision reference values for the tennis-racket-effect paper.

Run:  python tests/reference/generate_reference.py   (writes reference_values.json here)

Method (deliberately independent of any Carlson / closed-form elliptic evaluation):
everything is a direct tanh-sinh quadrature (mpmath.quad); F(u) and Delta phi are integrated
in the *angle* variable of Eq. (2) of the paper, not in the x-plane, and nothing uses
elliprf/elliprj/ellippi/python-flint (mpmath.ellipk only in the Landau-Lifshitz period).

With x = cos^2(psi) and phi = pi/2 - psi (so x = sin^2 phi) one has
    omega = (1/b)(1-bx) dx / sqrt(x(x-beta)(1-x)(x-alpha)),  alpha=-a/b, beta=-c/b,
    int_u^1 omega = 2 int_0^{arccos sqrt u} g(psi) dpsi = 2 int_{arcsin sqrt u}^{pi/2} g dphi,
    g = (1 - b sin^2 phi) / sqrt((a + b sin^2 phi)(c + b sin^2 phi)).
(Because dx = -2 sqrt(x(1-x)) dpsi and (x-beta)(x-alpha) = (c+bx)(a+bx)/b^2.)  This identity
was verified numerically against a plain x-plane tanh-sinh integral at 40 working digits:
agreement to 22-23 digits (key "x_plane_check"; plain tanh-sinh over a 1/sqrt endpoint
singularity only reaches ~sqrt(eps) because of rounded nodes, which is why every integrand
used below is free of endpoint singularities).

F(u) is computed by two different substitutions / splittings:
  A  hyperbolic substitution sin(phi) = k sinh(tau) (c>0) or k cosh(tau) (c<0), k = sqrt(|c|/b),
     which gives c + b sin^2 phi = |c| cosh^2 / sinh^2 and
     dphi/sqrt(c+b sin^2 phi) = dtau/(sqrt(b) cos phi):
     the (near-)singularity at c + b sin^2 phi = 0 disappears.  Used on [phi0, (phi0+pi/2)/2],
     plain phi-quadrature on the rest (integrand analytic there).
  B  c<0: phi = phi* + t^2 with sin^2 phi* = |beta| (c + b sin^2 phi = b sin(t^2) sin(2phi*+t^2)),
     c>0: plain phi-quadrature on a geometric grid k*2^j graded towards the complex branch point
     phi ~ +-i k; split point phi0 + (pi/2-phi0)/3 instead of the midpoint.
Each value is computed with A and B at 70 and 90 digits; digits_verified is the minimum
pairwise agreement (capped at the 50 digits reported).  The segment integral uses the
sin^2-substitution given in the brief (tanh-sinh) and, as second method, the periodic
trapezoidal rule.  eps_S: Newton (mpmath.findroot) in s = ln u, checked by bisection.
The rigid-body period uses Landau-Lifshitz Sec. 37 with mpmath.ellipk, checked by an
independent quadrature of dt = dM2/|dM2/dt| and by integrating Euler's equations.
"""

import json
import os
import time

import mpmath as mp
from mpmath import mpf

HERE = os.path.dirname(os.path.abspath(__file__))
NDIG = 50
PRECS = (70, 90)


def P(s):
    return mpf(s)


def quad(f, pts):
    v, e = mp.quad(f, pts, error=True, maxdegree=10)
    assert abs(e) <= abs(v) * mp.mpf(10) ** (-(mp.mp.dps - 8)) + mp.mpf(10) ** (-mp.mp.dps), (v, e)
    return v


def g_phi(phi, a, b, c):
    s2 = mp.sin(phi) ** 2
    return (1 - b * s2) / mp.sqrt((a + b * s2) * (c + b * s2))


def F_A(a, b, c, u):
    """int_u^1 omega, method A (hyperbolic substitution + midpoint split)."""
    k = mp.sqrt(abs(c) / b)
    phi0 = mp.asin(mp.sqrt(u))
    phim = (phi0 + mp.pi / 2) / 2
    ar = mp.asinh if c > 0 else mp.acosh
    t0, tm = ar(mp.sqrt(u) / k), ar(mp.sin(phim) / k)
    hyp = mp.sinh if c > 0 else mp.cosh

    def G(t):
        s = k * hyp(t)
        s2 = s * s
        return (1 - b * s2) / (mp.sqrt(b) * mp.sqrt(a + b * s2) * mp.sqrt((1 - s) * (1 + s)))

    n = max(1, int(mp.ceil(tm - t0)))
    low = quad(G, mp.linspace(t0, tm, n + 1))
    high = quad(lambda p: g_phi(p, a, b, c), [phim, mp.pi / 2])
    return 2 * (low + high)


def F_B(a, b, c, u):
    """int_u^1 omega, method B (t^2 substitution resp. graded grid, 1/3 split)."""
    phi0 = mp.asin(mp.sqrt(u))
    phim = phi0 + (mp.pi / 2 - phi0) / 3
    if c < 0:
        ps = mp.asin(mp.sqrt(-c / b))

        def G(t):
            t2 = t * t
            phi = ps + t2
            s2 = mp.sin(phi) ** 2
            sinc = mp.sin(t2) / t2 if t2 != 0 else mpf(1)
            return 2 * (1 - b * s2) / mp.sqrt((a + b * s2) * b * sinc * mp.sin(2 * ps + t2))

        low = quad(G, [mp.sqrt(phi0 - ps), mp.sqrt(phim - ps)])
    else:
        k = mp.sqrt(c / b)
        pts, p = [phi0], max(phi0, k)
        if p > phi0:
            pts.append(p)
        while 2 * p < phim:
            p *= 2
            pts.append(p)
        pts.append(phim)
        low = quad(lambda q: g_phi(q, a, b, c), pts)
    high = quad(lambda q: g_phi(q, a, b, c), [phim, mp.pi / 2])
    return 2 * (low + high)


def agree(x, y):
    d = abs(x - y)
    return 99.0 if d == 0 else float(-mp.log10(d / abs(x)))


def verified(fn_by_method, ndig=NDIG):
    """Evaluate fn(method, dps) for A/B at 70/90 digits; return value string and agreement."""
    vals = {}
    for m in ("A", "B"):
        for d in PRECS:
            with mp.workdps(d):
                vals[m + str(d)] = fn_by_method(m)
    ref = vals["A90"]
    ag = {k + "_vs_A90": round(agree(ref, v), 1) for k, v in vals.items() if k != "A90"}
    dv = int(min(min(ag.values()), ndig))
    with mp.workdps(PRECS[-1]):
        return mp.nstr(ref, ndig), dv, ag, ref


def F_case(a, b, c, u):
    def fn(m):
        A, B, C, U = P(a), P(b), P(c), P(u)
        return (F_A if m == "A" else F_B)(A, B, C, U)

    return verified(fn)


def segment(a, b, c):
    def fn(m):
        A, B, C = P(a), P(b), P(c)
        beta = -C / B
        m1, m2 = min(beta, 0), max(beta, 0)
        L = m2 - m1
        def f(th):
            return (
                    (1 - B * (m1 + L * mp.sin(th) ** 2))
                    / mp.sqrt((1 - m1 - L * mp.sin(th) ** 2) * (m1 + L * mp.sin(th) ** 2 + A / B))
                )
        if m == "A":
            I = quad(f, [0, mp.pi / 2])
        else:  # trapezoid on the pi-periodic even integrand: int_0^{pi/2} = (1/2) int_0^pi
            N, old = 16, None
            while True:
                I = mp.pi / (2 * N) * mp.fsum(f(mp.pi * j / N) for j in range(N))
                if old is not None and abs(I - old) < abs(I) * mp.eps * 100:
                    break
                old, N = I, 2 * N
                assert N < 2**16
        return 2 * I / B

    return verified(fn)


def dFds(a, b, c, s):
    u = mp.exp(s)
    return -u * (1 - b * u) / mp.sqrt(u * (1 - u) * (c + b * u) * (a + b * u))


def eps_case(a, b, c):
    out = {"a": a, "b": b, "c": c}
    res = {}
    for d in PRECS:
        with mp.workdps(d):
            A, B, C = P(a), P(b), P(c)
            beta, two_pi, sab = -C / B, 2 * mp.pi, mp.sqrt(A * B)
            F_beta, F_0 = F_A(A, B, C, abs(beta)), (F_A(A, B, C, mpf(0)) if C > 0 else None)
            if F_beta <= two_pi:
                res[d] = None
                out["F_at_abs_beta"] = mp.nstr(F_beta, 20)
                if F_0 is not None:
                    out["F_at_0"] = mp.nstr(F_0, 20)
                continue
            s0 = -2 * mp.pi * sab
            s = mp.findroot(
                lambda s, A=A, B=B, C=C, t=two_pi: F_A(A, B, C, mp.exp(s)) - t,
                s0,
                solver="newton",
                df=lambda s, A=A, B=B, C=C: dFds(A, B, C, s),
            )
            res[d] = s
    if res[PRECS[-1]] is None:
        out["solution"] = None
        out["note"] = (
            "no solution of F(u)=2pi in the TRE region |beta|<u<1 "
            "(F is strictly decreasing there and F(|beta|) <= 2pi)"
        )
        if "F_at_0" in out and mp.mpf(out["F_at_0"]) > 2 * mp.pi:
            out["note"] += "; a solution exists in the region 0<u<|beta| (not TRE), not computed"
        return out
    with mp.workdps(60):  # second method: plain bisection in s with F_B
        A, B, C = P(a), P(b), P(c)
        lo, hi = mp.log(abs(-C / B)), mpf(0)  # F(e^lo) > 2pi > F(e^hi) = 0
        while hi - lo > abs(lo) * mp.mpf(10) ** -56:
            mid = (lo + hi) / 2
            if F_B(A, B, C, mp.exp(mid)) > 2 * mp.pi:
                lo = mid
            else:
                hi = mid
        s_bis = (lo + hi) / 2
    with mp.workdps(PRECS[-1]):
        s90, s70 = res[90], res[70]
        A, B, C = P(a), P(b), P(c)
        sab = mp.sqrt(A * B)
        uS = mp.exp(s90)
        epsS = mp.asin(mp.sqrt(uS))
        mth = 2 * mp.sqrt(2) * mp.log(1 + mp.sqrt(2)) + 2 * mp.log(2)  # m = M(1/2)
        lo_b = mp.asin(mp.sqrt(abs(C) / B))
        up_main = mp.asin(mp.exp(-mp.pi * sab - mth / 2))
        up_sup = mp.asin(min(1, mp.exp(-mp.pi * sab + mth / 2)))
        ag = {
            "newton70_vs_newton90": round(agree(uS, mp.exp(s70)), 1),
            "bisection60_FB_vs_newton90": round(agree(uS, mp.exp(s_bis)), 1),
        }
        out.update(
            {
                "solution": "TRE region |beta| < u_S < 1 (unique: F strictly decreasing)",
                "eps_S": mp.nstr(epsS, NDIG),
                "u_S": mp.nstr(uS, NDIG),
                "ln_u_S": mp.nstr(s90, NDIG),
                "digits_verified": int(min(min(ag.values()), NDIG)),
                "agreement_u_S": ag,
                "u0_start": mp.nstr(mp.exp(-2 * mp.pi * sab), 20),
                "theorem_hypothesis_|c|<b*exp(-2pi*sqrt(ab)-m)": bool(
                    abs(C) < B * mp.exp(-2 * mp.pi * sab - mth)
                ),
                "arcsin_sqrt_abs_c_over_b": mp.nstr(lo_b, 20),
                "arcsin_exp(-pi*sqrt(ab)-m/2)": mp.nstr(up_main, 20),
                "arcsin_exp(-pi*sqrt(ab)+m/2)": mp.nstr(up_sup, 20),
                "within_main_text_bounds_Eq_eqth": bool(lo_b < epsS < up_main),
                "within_supplement_bounds_(|c/b|<u_S<exp(-2pi*sqrt(ab)+m))": bool(
                    lo_b < epsS < up_sup
                ),
                "above_exp(-pi*sqrt(ab)-m/2)": bool(epsS > up_main),
                "provenance": "Newton in s=ln u on F_A at 70/90 digits from s0=-2pi sqrt(ab); "
                "bisection in s on F_B at 60 digits",
            }
        )
    return out


def period_case(I, J):
    """Landau-Lifshitz Sec.37 with their ordering I1<I2<I3.

    I1=Iz, I2=Iy, I3=Ix; M1=Jz, M2=Jy, M3=Jx."""

    def fn(m):
        Ix, Iy, Iz = (P(s) for s in I)
        Jx, Jy, Jz = (P(s) for s in J)
        I1, I2, I3, M1, M2, M3 = Iz, Iy, Ix, Jz, Jy, Jx
        MM, E2 = M1**2 + M2**2 + M3**2, M1**2 / I1 + M2**2 / I2 + M3**2 / I3  # M^2, 2E
        if m == "A":
            if MM > E2 * I2:  # L&L (37.10): rotation about the I3 axis
                k2 = (I2 - I1) * (E2 * I3 - MM) / ((I3 - I2) * (MM - E2 * I1))
                return 4 * mp.ellipk(k2) * mp.sqrt(I1 * I2 * I3 / ((I3 - I2) * (MM - E2 * I1)))
            # M^2 < 2E I2: suffixes 1 and 3 interchanged (rotation about the I1 axis)
            k2 = (I3 - I2) * (MM - E2 * I1) / ((I2 - I1) * (E2 * I3 - MM))
            return 4 * mp.ellipk(k2) * mp.sqrt(I1 * I2 * I3 / ((I2 - I1) * (E2 * I3 - MM)))
        # B: T = 4 int_0^{M2max} dM2 / |dM2/dt|, dM2/dt = K13 M1 M3, M2 = sqrt(Y) sin(theta)
        K13 = 1 / I1 - 1 / I3
        p1, q1 = (E2 - MM / I3) / K13, (1 / I2 - 1 / I3) / K13
        p3, q3 = (MM / I1 - E2) / K13, (1 / I1 - 1 / I2) / K13
        Y, qj, po, qo = (p1 / q1, q1, p3, q3) if p1 / q1 < p3 / q3 else (p3 / q3, q3, p1, q1)
        def f(th):
            return 1 / (K13 * mp.sqrt(qj * (po - qo * Y * mp.sin(th) ** 2)))
        return 4 * quad(f, [0, mp.pi / 2])

    val, dv, ag, ref = verified(fn)
    return {
        "I": list(I),
        "J": list(J),
        "value": val,
        "digits_verified": dv,
        "agreement": ag,
        "ode_check": ode_period(I, J, ref),
        "formula": "Landau-Lifshitz Mechanics Sec.37 with I1=Iz<I2=Iy<I3=Ix, M1=Jz, M2=Jy, M3=Jx; "
        "if M^2>2E*I2: T=4K(k) sqrt(I1I2I3/((I3-I2)(M^2-2E I1))), "
        "k^2=(I2-I1)(2E I3-M^2)/((I3-I2)(M^2-2E I1)); else suffixes 1<->3 swapped: "
        "T=4K(k) sqrt(I1I2I3/((I2-I1)(2E I3-M^2))), k^2=(I3-I2)(M^2-2E I1)/((I2-I1)(2E I3-M^2)); "
        "K=mpmath.ellipk(k^2)",
        "branch": branch(I, J),
        "provenance": "A: ellipk formula; "
        "B: quadrature of dt = dM2/(K13|M1 M3|) with M2=M2max sin(theta)",
    }


def branch(I, J):
    (Ix, Iy, Iz), (Jx, Jy, Jz) = [[mpf(v) for v in t] for t in (I, J)]
    MM, E2 = Jx**2 + Jy**2 + Jz**2, Jx**2 / Ix + Jy**2 / Iy + Jz**2 / Iz
    if MM > E2 * Iy:
        return ("M^2 > 2E*I2: L&L formula as printed "
                "(orbit around the largest-moment axis x; paper's c<0)")
    return ("M^2 < 2E*I2: L&L suffixes 1<->3 interchanged "
            "(orbit around the smallest-moment axis z; paper's c>0)")


def ode_period(I, J, Tref):
    import numpy as np
    from scipy.integrate import solve_ivp

    Iv = np.array([float(s) for s in I])
    J0 = np.array([float(s) for s in J])
    def rhs(t, y):
        return np.cross(y, y / Iv)
    v0 = rhs(0, J0)
    def ev(t, y):
        return float(np.dot(y - J0, v0))  # = 0 at t=0, first upward crossing at t=T
    ev.direction = 1
    sol = solve_ivp(
        rhs, (0, 3 * float(Tref)), J0, method="DOP853", rtol=1e-13, atol=1e-15, events=ev
    )
    T_scipy = min(t for t in sol.t_events[0] if t > 1e-6)  # skip the trivial root at t=0
    with mp.workdps(30):  # Taylor-series ODE solver, then root of (J(t)-J0).J'(0)
        Ivm = [P(s) for s in I]
        J0m = [P(s) for s in J]

        def F(t, y):
            w = [y[i] / Ivm[i] for i in range(3)]
            return [y[1] * w[2] - y[2] * w[1], y[2] * w[0] - y[0] * w[2], y[0] * w[1] - y[1] * w[0]]

        sol_mp = mp.odefun(F, 0, J0m)
        v0m = F(0, J0m)
        T_mp = mp.findroot(
            lambda t: mp.fsum((sol_mp(t)[i] - J0m[i]) * v0m[i] for i in range(3)), mp.mpf(T_scipy)
        )
        T_mp_s = mp.nstr(T_mp, 25)
    return {
        "T_scipy_DOP853_rtol1e-13": repr(float(T_scipy)),
        "digits_agree_scipy": round(agree(Tref, mp.mpf(T_scipy)), 1),
        "T_mpmath_odefun_dps30": T_mp_s,
        "digits_agree_odefun": round(agree(Tref, T_mp), 1),
    }


def x_plane_check(a, b, c, u):
    # low-precision sanity check of the x <-> psi identity.  Plain tanh-sinh in x only reaches
    # ~sqrt(eps) because of the 1/sqrt endpoint singularities (rounded nodes), hence dps 40.
    with mp.workdps(40):
        A, B, C, U = P(a), P(b), P(c), P(u)
        al, be = -A / B, -C / B
        v = mp.quad(
            lambda x: (1 - B * x) / (B * mp.sqrt(x * (x - be) * (1 - x) * (x - al))), [U, 1]
        )
        w = F_A(A, B, C, U)
        return {
            "a": a,
            "b": b,
            "c": c,
            "u": u,
            "x_plane_dps40": mp.nstr(v, 30),
            "psi_2int_dps40": mp.nstr(w, 30),
            "digits_agree": round(agree(w, v), 1),
        }


F_CASES = [
    ("12.54", "0.06", "-1e-3", "0.3"),
    ("12.54", "0.06", "1e-3", "0.3"),
    ("12.54", "0.06", "1e-3", "1e-4"),
    ("2.92", "0.0972", "0.01", "0.5"),
    ("1.11", "0.31", "-0.2", "0.9"),
    ("8.82", "0.078", "-0.05", "0.7"),
    ("100", "0.5", "1e-20", "1e-10"),
    # u = 0.0166666666666666666666666666666666666667 + 1e-6 (exact decimal sum)
    ("12.54", "0.06", "-1e-3", "0.0166676666666666666666666666666666666667"),
]
DZ_CASES = [("2.92", "0.097", c) for c in ("1e-2", "1e-4", "1e-8", "1e-16")] + [
    ("12.54", "0.06", "1e-6")
]
SEG_CASES = [
    ("12.54", "0.06", "1e-3"),
    ("12.54", "0.06", "-1e-3"),
    ("2.92", "0.0972", "0.01"),
    ("1.11", "0.31", "-0.2"),
    ("100", "0.5", "1e-20"),
]
EPS_CASES = [
    ("20", "0.5", "-1e-12"),
    ("20", "0.5", "1e-12"),
    ("100", "0.5", "1e-30"),
    ("120", "0.0629", "1e-9"),
    ("60", "0.0629", "1e-9"),
]
PER_CASES = [(("3", "2", "1"), ("0.1", "1.0", "0.3")), (("3", "2", "1"), ("1.0", "0.2", "0.1"))]


def main():
    t_start = time.time()
    out = {
        "generator": f"tests/reference/generate_reference.py "
        f"(mpmath {mp.__version__}, tanh-sinh quadrature)",
        "method": __doc__.strip(),
        "cases": {"F": [], "dzhanibekov": [], "segment": [], "eps_S": [], "period": []},
    }
    cs = out["cases"]
    prov = ("psi-variable quadrature, methods A (hyperbolic subst.) and "
            "B (t^2 subst./graded grid) at 70 and 90 digits")
    for a, b, c, u in F_CASES:
        val, dv, ag, _ = F_case(a, b, c, u)
        e = {
            "a": a,
            "b": b,
            "c": c,
            "u": u,
            "value": val,
            "digits_verified": dv,
            "agreement": ag,
            "provenance": prov,
        }
        if u.startswith("0.01666766"):
            e["u_expr"] = "0.0166666666666666666666666666666666666667 + 1e-6"
        cs["F"].append(e)
    for a, b, c in DZ_CASES:
        val, dv, ag, _ = F_case(a, b, c, "0")
        cs["dzhanibekov"].append(
            {
                "a": a,
                "b": b,
                "c": c,
                "u": "0",
                "value": val,
                "digits_verified": dv,
                "agreement": ag,
                "provenance": "F(0)=int_0^1 omega; " + prov,
            }
        )
    for a, b, c in SEG_CASES:
        val, dv, ag, ref = segment(a, b, c)
        with mp.workdps(90):
            lim = 2 * mp.pi / mp.sqrt(P(a) * P(b))
            cs["segment"].append(
                {
                    "a": a,
                    "b": b,
                    "c": c,
                    "value": val,
                    "digits_verified": dv,
                    "agreement": ag,
                    "two_S": mp.nstr(2 * ref, NDIG),
                    "two_pi_over_sqrt_ab": mp.nstr(lim, NDIG),
                    "provenance": "x=m1+(m2-m1)sin^2(theta): A tanh-sinh on [0,pi/2], "
                    "B periodic trapezoid, each at 70 and 90 digits",
                }
            )
    for a, b, c in EPS_CASES:
        cs["eps_S"].append(eps_case(a, b, c))
    for I, J in PER_CASES:
        cs["period"].append(period_case(I, J))
    out["x_plane_check"] = [x_plane_check(*F_CASES[i]) for i in (0, 3, 4, 6, 7)]
    out["run_time_seconds"] = round(time.time() - t_start, 1)
    with open(os.path.join(HERE, "reference_values.json"), "w") as fh:
        json.dump(out, fh, indent=1)
    print("wrote reference_values.json in {:.1f} s".format(out["run_time_seconds"]))


if __name__ == "__main__":
    main()

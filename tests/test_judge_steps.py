"""The independent checker's specs of the proof steps (:mod:`riemann_tre.judge.claims_steps`).

(1) the prover's certificates of every claim, on the regions the report uses, get the verdict
they claim from the checker; (2) a checker whose q is perturbed past the truth refuses them;
(3) sympy proves every closed form the specs rely on; (4) the specs' point values agree with
the definitions evaluated by mpmath quadrature (no code of ``riemann_tre`` involved)."""

from __future__ import annotations

import dataclasses
import time
from fractions import Fraction as F
from typing import Any

import flint
import mpmath
import pytest
import sympy as sp

from riemann_tre.certify.bnb import prove
from riemann_tre.certify.registry import build
from riemann_tre.judge import verify as V
from riemann_tre.judge.spec import SPECS, Spec

RACKET = {"a": F("12.54"), "b": F("0.06")}

CASES: list[tuple[str, dict[str, Any] | None, str]] = [
    ("hprime_c_neg", None, "fails"),
    ("hprime_le_r", None, "fails"),
    ("hprime_nonpos_sqrt", None, "fails"),
    ("dzh_h_bound", None, "proved"),
    ("dzh_h_bound", {"a": "12.54", "b": "0.06"}, "proved"),
    ("dzh_h_bound", {"a": "2000", "b": "0.9"}, "proved"),
    ("g_increasing", None, "proved"),
    ("g_increasing", {"a": (F(1, 60), F(1, 6)), "b": "0.06"}, "fails"),
    ("Gprime_at_beta", None, "proved"),
    ("Gprime_at_beta", {"a": (F(1, 6), F(5, 3)), "b": "0.06"}, "proved"),
    ("hprime_at_u0", None, "proved"),
    ("hprime_at_u0", {"a": (F(1, 500), F(1, 50)), "b": "0.5"}, "fails"),
    ("hprime_equiv_sqrt", None, "proved"),
    ("hprime_minus_approx", None, "proved"),
    ("hprime_minus_approx", {"a": (F(1, 5), F(2)), "b": "0.5"}, "fails"),
    ("h1_step", None, "fails"),
    ("h2_majorant", {"b": ("1/100", "99/100")}, "proved"),
    ("h2_majorant", {"b": "0.5", "theta_max": "11/10"}, "fails"),
    ("h2_majorant", {"b": "0.99", "theta_max": "10/9"}, "fails"),
    ("um_tail", {"b": ("1/1000", "49/100")}, "proved"),
]
_CERTS: dict[int, dict[str, Any]] = {}


def cert(i: int) -> dict[str, Any]:
    """The prover's certificate of ``CASES[i]``, bound to the checker's statement and hash
    (as the prover will once it writes them)."""
    if i not in _CERTS:
        cid, reg, _ = CASES[i]
        d = prove(build(cid, reg), max_leaves=4000).certificate().data
        R = V._box(d["region"])
        d["statement"], d["hash"] = V.statement(cid, R), V.canonical_hash(cid, R)
        _CERTS[i] = d
    return _CERTS[i]


# ----------------------------------------------------------------------------------------
# (1) the prover's certificates stand
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("i", range(len(CASES)), ids=[f"{c}-{k}" for c, _, k in CASES])
def test_prover_certificate_stands(i: int) -> None:
    d = cert(i)
    assert d["verdict"] == CASES[i][2]
    t = time.perf_counter()
    v = V.check(d)
    assert time.perf_counter() - t < 5
    assert v.code == V.OK, str(v)
    if d["verdict"] == "fails":
        assert any("> 0 there" in line for line in v.lines), str(v)
    else:
        assert "q < 0 proved on each" in v.lines[-1]


def test_h2_majorant_below_half_counterexample_is_genuine() -> None:
    """b = 1/2, theta = 33/32 (a = 16/33), x = 7/512: |g - 1| exceeds the majorant by
    4.55e-5 (mpmath, from the definitions); the checker's scaled q is 3.329e-3 > 0."""
    d = cert(CASES.index(("h2_majorant", {"b": "0.5", "theta_max": "11/10"}, "fails")))
    pt = d["counterexample"]["point"]
    with mpmath.workdps(30):
        b, th, x = (mp(pt[k]) for k in ("b", "theta", "x"))
        g = (1 - b * x) / mpmath.sqrt((1 - x) * (1 + 2 * (1 - b) * th * x))
        excess = abs(g - 1) - (1 / mpmath.sqrt(1 - x) - 1)
    assert 4.5e-5 < excess < 4.6e-5
    q = point("h2_majorant", d, "near", pt)
    assert close(q, excess / x, 1e-20)


# ----------------------------------------------------------------------------------------
# (2) mutations of the checker itself
# ----------------------------------------------------------------------------------------
def _shift(cid: str, delta: F) -> Spec:
    s = SPECS[cid]
    e = flint.arb(delta.numerator) / delta.denominator
    return dataclasses.replace(s, upper=lambda R, c, b: s.upper(R, c, b) + e,
                               point=lambda R, c, p: s.point(R, c, p) + e)


@pytest.mark.parametrize("cid, i, delta", [
    ("hprime_minus_approx", 13, F(1, 50)),   # K = 3/4 tightened to 73/100 < sup |Q| = 0.7395
    ("g_increasing", 6, F(1, 2)),            # g'/g >= 0.44 on [0, 1/2]: "g'/g > 1/2" is false
    ("h2_majorant", 16, F(1, 1000)),         # margin (1 - b)(1 - theta) = 9.1e-4 at b = 99/100
    ("dzh_h_bound", 3, F(1)),                # 2 ln 2 tightened to 2 ln 2 - 1 < |h|
    ("h2_majorant", 17, F(-1, 100)),         # the counterexample's q = 3.3e-3 pushed below 0
    ("h1_step", 15, F(-1, 10000)),           # q = 1.2e-5 pushed below 0
])
def test_perturbed_checker_refuses(cid: str, i: int, delta: F,
                                   monkeypatch: pytest.MonkeyPatch) -> None:
    d = cert(i)
    assert V.check(d).code == V.OK
    monkeypatch.setitem(SPECS, cid, _shift(cid, delta))
    assert V.check(d).code == V.FAILS


def test_forged_disproof_of_a_true_claim_is_refused() -> None:
    """A 'fails' certificate of the proved g_increasing, with no leaves and a point where
    q = -0.60: the checker must judge the point (and refuse it)."""
    d = {**cert(6), "verdict": "fails", "leaves": [],
         "counterexample": {"chart": "x", "point": {"a": "627/50", "b": "3/50", "x": "1/4"}}}
    assert V.check(d).code == V.FAILS


def test_refused_when_charts_differ() -> None:
    d = dict(cert(6))
    d["charts"] = [{**c, "domain": {**c["domain"], "x": ["0", "1/4"]}} for c in d["charts"]]
    assert V.check(d).code == V.MALFORMED


# ----------------------------------------------------------------------------------------
# (3) sympy: the closed forms of claims_steps
# ----------------------------------------------------------------------------------------
x, b, eta, p, u, y, t, s, h, m, P = sp.symbols("x b eta p u y t s h m P", positive=True)
Gs = sp.Symbol("G")


def zero(e: sp.Expr) -> bool:
    return sp.simplify(e) == 0


def test_L1_Q_rational_form() -> None:
    N, D = 1 - b * x, sp.Symbol("D", positive=True)
    assert zero((N - D) / (x * D) - (N**2 - D**2) / (x * D * (N + D)))
    assert sp.expand(N**2 - (1 - x) * (1 + eta * x)
                     - (x * (1 - 2 * b - eta) + x**2 * (b**2 + eta))) == 0
    G = (1 - b * x) / sp.sqrt((1 - x) * (1 + eta * x))
    Dx = sp.sqrt((1 - x) * (1 + eta * x))
    Q = ((1 - 2 * b - eta) + x * (b**2 + eta)) / (Dx * (1 - b * x + Dx))
    assert zero(sp.diff(G, x).subs(x, 0) - Q.subs(x, 0))
    for v in (F(1, 7), F(1, 2)):  # and the identity itself at exact points
        assert zero(((G - 1) / x - Q).subs({x: v, b: F(3, 50), eta: F(1, 3)}))


def test_L2_L3_and_the_logarithms() -> None:
    assert zero(sp.diff(2 * sp.log(sp.sqrt(x) + sp.sqrt(x + p)), x) - 1 / sp.sqrt(x * (x + p)))
    # L3 with x = 1 - y^2, y = sqrt(1 - x) > 0
    X = 1 - y**2
    assert zero((1 / y - 1) / X - 1 / (y * (1 + y)))
    # Sup. Sec. IV: int_0^1 dx/sqrt(x(x + c/b)) = 2 ln((sqrt b + sqrt(b + c))/sqrt c)
    c = sp.Symbol("c", positive=True)
    lhs = 2 * sp.log(1 + sp.sqrt(1 + c / b)) - 2 * sp.log(sp.sqrt(c / b))
    assert zero(sp.exp(lhs) - ((sp.sqrt(b) + sp.sqrt(b + c)) / sp.sqrt(c))**2)
    # h1 step: [2 ln(sqrt x + sqrt(x - beta)) - ln x]_u^1, beta = u(1 - t^2) (t = sqrt(1 - beta/u))
    beta = u * (1 - t**2)
    F_ = lambda z: 2 * sp.log(sp.sqrt(z) + sp.sqrt(z - beta)) - sp.log(z)  # noqa: E731
    assert zero(sp.diff(F_(x), x) - (1 / sp.sqrt(x * (x - beta)) - 1 / x))
    assert zero(sp.exp(F_(u)) - (1 + t)**2)


def test_dzh_box_monotonicities() -> None:
    # the facts _dzh_h's bound over a box rests on (with a > 0, 0 < b < 1, 0 < x < 1):
    # d ln G/db = -x/(1 - bx) - x/(2a(1 + bx/a)) < 0, d ln G/da = bx/(2a^2(1 + bx/a)) > 0 (each
    # term of one sign), d w_p/dp = -w_p/(2(x + p)) < 0, and A + B = (1 - b)^2 > 0 (so the sign
    # change s = -A/B of G - 1 lies below 1)
    a = sp.Symbol("a", positive=True)
    G = (1 - b * x) / sp.sqrt((1 - x) * (1 + b * x / a))
    assert zero(sp.diff(sp.log(G), b) - (-x / (1 - b * x) - x / (2 * a * (1 + b * x / a))))
    assert zero(sp.diff(sp.log(G), a) - b * x / (2 * a**2 * (1 + b * x / a)))
    w = 1 / sp.sqrt(x * (x + p))
    assert zero(sp.diff(w, p) + w / (2 * (x + p)))
    assert sp.expand((1 - 2 * b - eta) + (b**2 + eta) - (1 - b)**2) == 0


def test_Gprime_at_beta_form() -> None:
    eps = s * sp.exp(-2 * sp.pi * sp.sqrt(P) - m)
    f = sp.exp(-2 * sp.pi * sp.sqrt(P) + h)
    hp = 1 / eps - Gs / sp.sqrt(eps * (eps + eps))  # u = |beta|, u - beta = 2|beta|
    assert zero(f * hp - sp.exp(m + h) * (1 - Gs / sp.sqrt(2)) / s)


def test_asymptotic_forms() -> None:
    def hp(uu: sp.Expr, e: sp.Expr) -> sp.Expr:
        return 1 / uu - Gs / sp.sqrt(uu * (uu + e))

    def A(uu: sp.Expr, e: sp.Expr) -> sp.Expr:
        return 1 / uu - 1 / sp.sqrt(uu * (uu + e))

    assert zero(hp(t, t**2) / A(t, t**2) - (1 - (Gs - 1) / t * (1 + sp.sqrt(1 + t))))
    e = sp.Symbol("e", positive=True)
    assert zero(hp(u, e) - A(u, e) + (Gs - 1) / u * sp.sqrt(u / (u + e)))


def test_majorant_far_form() -> None:
    X = 1 - y**2
    G = (1 - b * X) / sp.sqrt((1 - X) * (1 + eta * X))
    assert zero(sp.expand(y * (1 - G - (1 / y - 1))) - (2 * y - 1 - (1 - b * X)
                                                        / sp.sqrt(1 + eta * X)))


# ----------------------------------------------------------------------------------------
# (4) known answers: the definitions by mpmath quadrature
# ----------------------------------------------------------------------------------------
@pytest.fixture(autouse=True)
def _digits() -> Any:
    with mpmath.workdps(30):
        yield


def mp(q: Any) -> mpmath.mpf:
    q = F(q)
    return mpmath.mpf(q.numerator) / q.denominator


def g_def(xx: Any, bb: Any, e: Any) -> Any:
    return (1 - bb * xx) / mpmath.sqrt((1 - xx) * (1 + e * xx))


def point(cid: str, d: dict[str, Any], chart: str, pt: dict[str, str]) -> flint.arb:
    R = V._box(d["region"])
    with V.precision(V.POINT_PREC):
        return SPECS[cid].point(R, chart, {k: (F(v), F(v)) for k, v in pt.items()})


def eps_T(a: Any, bb: Any) -> Any:
    M = 2 * mpmath.log(1 + mpmath.sqrt(2)) / mpmath.sqrt(0.5) + 2 * mpmath.log(2)
    return mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(a * bb) - M)


def close(ball: flint.arb, val: Any, tol: float) -> bool:
    with V.precision(V.POINT_PREC):
        return bool(abs(ball - flint.arb(mpmath.nstr(val, 30))) < tol)


def test_known_dzh_h() -> None:
    d = cert(3)
    a, bb = mp("2.92"), mp("0.097")
    with mpmath.workdps(30):
        for c in (F(1, 100), F(1, 10)):
            beta, C = -mp(c) / bb, mp(c)
            S = mpmath.quad(lambda z, be=beta: g_def(z, bb, bb / a) / mpmath.sqrt(z * (z - be)),
                            [0, 1])
            hc = S - 2 * mpmath.log((mpmath.sqrt(bb) + mpmath.sqrt(bb + C)) / mpmath.sqrt(C))
            assert close(point("dzh_h_bound", d, "c", {"a": "73/25", "b": "97/1000", "c": str(c)}),
                         abs(hc) - 2 * mpmath.log(2), 1e-10)
        h20 = mpmath.quad(lambda z: (g_def(z, bb, bb / a) - 1) / z, [0, 1])
    assert close(point("dzh_h_bound", d, "c", {"a": "73/25", "b": "97/1000", "c": "0"}),
                 abs(h20) - 2 * mpmath.log(2), 1e-10)


def _dzh_piece(a: F, b: F, u: F, p: F) -> Any:
    """int_u^1 (g - 1) dx/sqrt(x (x + p)) by mpmath quadrature (g_def; p = 0: weight 1/x)."""
    A, B, P = mp(a), mp(b), mp(p)

    def f(z: Any) -> Any:
        return (g_def(z, B, B / A) - 1) * (1 / z if P == 0 else 1 / mpmath.sqrt(z * (z + P)))

    return mpmath.quad(f, sorted({mp(u), *([P] if mp(u) < P < 1 else []), mpmath.mpf(1)}))


@pytest.mark.parametrize("box", [
    {"a": (F(7, 2), F(4)), "b": (F(1, 100), F(1, 80)), "c": (F(0), F(1, 10))},
    {"a": (F(1, 30), F(1, 28)), "b": (F(2, 5), F(41, 100)), "c": (F(1, 1000), F(1, 500))},
])
def test_known_dzh_h_over_a_box(box: dict[str, tuple[F, F]]) -> None:
    # reference: quadrature at the corner bodies (the checker's bound is attained there: the
    # upper end at (a_hi, b_lo), the lower at (a_lo, b_hi), p = c/b at its ends by the sign
    # of g - 1, which changes at s = -(1 - 2b - b/a)/(b^2 + b/a) when that is > 0)
    from riemann_tre.judge.claims_steps import _dzh_h

    def J(a: F, b: F, p_pos: F, p_neg: F) -> Any:
        A = 1 - 2 * b - b / a
        if A >= 0:
            return _dzh_piece(a, b, F(0), p_pos)
        s = -A / (b * b + b / a)
        return (_dzh_piece(a, b, s, p_pos) + _dzh_piece(a, b, F(0), p_neg)
                - _dzh_piece(a, b, s, p_neg))

    (a0, a1), (b0, b1), (c0, c1) = box["a"], box["b"], box["c"]
    with mpmath.workdps(30):
        top, bot = J(a1, b0, c0 / b1, c1 / b0), J(a0, b1, c1 / b0, c0 / b1)
    with V.precision(V.POINT_PREC):
        e = _dzh_h(box)
    # the ball [bot, top] keeps its radius to 30 bits: its ends move outwards by ~1e-9 of it
    assert abs(float(e.upper()) - float(top)) < 1e-8
    assert abs(float(e.lower()) - float(bot)) < 1e-8
    assert float(bot) < float(top)


def test_known_Gprime_at_beta_and_h1_step() -> None:
    a, bb = mp("12.54"), mp("0.06")
    with mpmath.workdps(30):
        e = eps_T(a, bb) / 2  # s = 1/2, c > 0: beta = -e
        S = mpmath.quad(lambda z: g_def(z, bb, bb / a) / mpmath.sqrt(z * (z + e)), [e, 2 * e, 1])
        hb = S + mpmath.log(e)
        hp = 1 / e - g_def(e, bb, bb / a) / mpmath.sqrt(2 * e * e)
        gp = mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(a * bb) + hb) * hp - 1
    pt = {"a": "627/50", "b": "3/50", "s": "1/2"}
    assert close(point("Gprime_at_beta", cert(8), "c", pt), -gp, 1e-8)
    with mpmath.workdps(30):  # the h1_step counterexample
        beta, uu = -eps_T(a, bb) * mp("1001/2000"), mp("3/10")
        h1 = mpmath.quad(lambda z: (1 / mpmath.sqrt(z * (z - beta)) - 1 / z)
                         * g_def(z, bb, bb / a), [uu, 1])
        dint = mpmath.quad(lambda z: 1 / mpmath.sqrt(z * (z - beta)) - 1 / z, [uu, 1])
        q = abs(h1) - abs(dint) / mpmath.sqrt(0.5)
    assert q > 1e-5
    pt = {"a": "627/50", "b": "3/50", "s": "1001/2000", "u": "3/10"}
    assert close(point("h1_step", cert(15), "far", pt), q, 1e-15)


def test_known_hprime_points() -> None:
    a, bb = mp("12.54"), mp("0.06")
    pt = {"a": "627/50", "b": "3/50", "s": "-3001/4000", "tau": "3/4"}
    with mpmath.workdps(30):
        beta = eps_T(a, bb) * mp("3001/4000")  # c < 0
        uu = beta ** mp("1/4") * mp("0.5") ** mp("3/4")
        hp = 1 / uu - g_def(uu, bb, bb / a) / mpmath.sqrt(uu * (uu - beta))
    assert close(point("hprime_c_neg", cert(0), "log", pt), hp + mpmath.mpf(1) / 2, 1e-20)
    with mpmath.workdps(30):
        tt = mpmath.sqrt(eps_T(a, bb))  # s = 1: u = sqrt|beta|
        ratio = (1 / tt - g_def(tt, bb, bb / a) / mpmath.sqrt(tt * (tt + tt**2))) / (
            1 / tt - 1 / mpmath.sqrt(tt * (tt + tt**2)))
    pt = {"a": "627/50", "b": "3/50", "s": "1"}
    assert close(point("hprime_equiv_sqrt", cert(12), "c", pt), ratio - mpmath.mpf(1) / 2, 1e-20)
    pt0 = {"a": "627/50", "b": "3/50", "s": "0"}  # the limit c -> 0+: 1 - 2 G'(0) = 2b + b/a
    assert close(point("hprime_equiv_sqrt", cert(12), "c", pt0), 2 * bb + bb / a - 0.5, 1e-25)

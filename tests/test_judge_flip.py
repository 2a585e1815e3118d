"""The independent checker on the Monster-flip, Fig. 8 and Krawczyk certificates (issue 19).

(1) the prover's certificates of :mod:`riemann_tre.certify.flip` and
:mod:`riemann_tre.certify.krawczyk` get their verdicts from :mod:`riemann_tre.judge`;
(2) perturbed certificates are refused or fail; (3) sympy proofs of the closed forms the specs
of :mod:`riemann_tre.judge.claims_flip` / :mod:`riemann_tre.judge.krawczyk` rely on;
(4) mpmath quadrature of the paper's definitions against the specs' point values.
"""

from __future__ import annotations

import copy
import json
from fractions import Fraction
from functools import cache
from typing import Any

import mpmath as mp
import pytest
import sympy as sp

from riemann_tre.certify.bnb import prove
from riemann_tre.certify.krawczyk import krawczyk
from riemann_tre.certify.registry import build
from riemann_tre.judge import verify as V
from riemann_tre.judge.krawczyk import check_krawczyk, statement_of

SKATE, FIG9 = {"a": "8.82", "b": "0.078"}, {"a": "12.65", "b": "0.0012"}

# claim, region, the verdict the prover gives (regions of paper_checks/claims_certified_flip.py)
BNB: list[tuple[str, dict[str, Any] | None, str]] = [
    ("monster_htilde", {"K": "0.45"}, "proved"),
    ("monster_htilde", {"K": "0.3"}, "fails"),
    ("monster_htilde_full", None, "proved"),
    ("monster_htilde_full", {"K": "1.2"}, "fails"),
    ("monster_no_below", None, "proved"),
    ("monster_no_below", FIG9, "fails"),
    ("monster_no_below", {"a": ("8", "9"), "b": ("0.07", "0.08")}, "proved"),
    ("monster_below_needs_small_ab", None, "fails"),
    ("monster_below_needs_small_ab", {"ab": ("0.07871", "0.07873"), "beta_hi": "1/500"}, "fails"),
    ("monster_below_needs_small_ab", {"ab": ("0.2", "0.3")}, "proved"),
    ("monster_below_universal", {"ab_min": "1"}, "proved"),
    ("monster_below_universal", {"ab_min": "0.17416"}, "proved"),
    ("monster_below_universal", {"ab_min": "0.1741"}, "fails"),
    ("fig8_above_eps0", None, "proved"),
    ("fig8_above_eps0", {"a": ("0", "150")}, "fails"),
    ("fig8_eps0", None, "proved"),
    ("sup5_ab_value", None, "proved"),
]

KRAW: list[tuple[str, dict[str, Any]]] = [
    ("monster", {**SKATE, "c": "1e-3"}), ("monster", {**SKATE, "c": "-1e-3"}),
    ("monster", {**FIG9, "c": "1e-6"}), ("monster", {"a": "8.82", "b": "0.0078", "c": "-1e-6"}),
    ("monster", {"a": "8.82:8.83", "b": "0.078", "c": "-1e-3:-0.9e-3"}),
    ("twist", {"a": "12.54", "b": "0.06", "c": "1e-8"}),
    ("twist", {"a": "12.54", "b": "0.06", "c": "-1e-8"}),
    ("dzhanibekov", {"a": "2.92", "b": "0.097", "N": 1}),
    ("dzhanibekov", {"a": "2.92", "b": "0.097", "N": 10}),
    ("dzhanibekov", {"a": "2.91:2.93", "b": "0.097", "N": 1}),
    ("twist_a", {"b": "0.0629", "c": "1e-9", "at": "0"}),
    ("twist_a", {"b": "0.0629", "c": "1e-9", "at": "beta"}),
]


@cache
def _bnb(i: int) -> str:
    cid, region, _ = BNB[i]
    d = prove(build(cid, region), max_leaves=3000).certificate().data
    R = V._box(d["region"])  # bind it as the prover will: the checker's statement and hash
    d["statement"], d["hash"] = V.statement(cid, R), V.canonical_hash(cid, R)
    return json.dumps(d)


@cache
def _kraw(i: int) -> str:
    problem, params = KRAW[i]
    return json.dumps(krawczyk(problem, params).certificate().data)


def bnb(i: int) -> dict[str, Any]:
    return json.loads(_bnb(i))


def kraw(i: int) -> dict[str, Any]:
    return json.loads(_kraw(i))


# ----------------------------------------------------------------------------------------
# (1) the prover's certificates get their verdicts
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("i", range(len(BNB)), ids=[f"{c}-{r}" for c, r, _ in BNB])
def test_bnb_certificates_stand(i: int) -> None:
    d = bnb(i)
    assert d["verdict"] == BNB[i][2]
    v = V.check(d)
    assert v.code == V.OK, str(v)
    if d["verdict"] == "fails":  # the counterexample, by the checker's own value of q
        spec = V.specs()[d["claim"]]
        cex = d["counterexample"]
        pt = {k: (Fraction(x), Fraction(x)) for k, x in cex["point"].items()}
        with V.precision(V.POINT_PREC):
            assert spec.point(V._box(d["region"]), cex["chart"], pt) > 0


@pytest.mark.parametrize("i", range(len(KRAW)), ids=[f"{p}-{r}" for p, r in KRAW])
def test_krawczyk_certificates_stand(i: int) -> None:
    d = kraw(i)
    v = V.check(d)
    assert v.code == V.OK, str(v)
    assert v.claim == KRAW[i][0] and "exactly one zero" in v.lines[0]
    assert d["statement"] == statement_of(d)  # the prover writes the checker's statement
    assert check_krawczyk(d).code == V.OK


# ----------------------------------------------------------------------------------------
# (2) perturbed certificates are refused or fail
# ----------------------------------------------------------------------------------------
def _restated(d: dict) -> dict:
    """``d`` with the checker's statement of its (edited) params: an honest certificate of
    the edited problem, judged on its numbers."""
    return {**d, "statement": statement_of(d)}


def test_perturbed_krawczyk() -> None:
    d = kraw(0)
    lo, hi = Fraction(d["box"][0]), Fraction(d["box"][1])
    moved = copy.deepcopy(d)
    moved["box"] = [str(hi), str(2 * hi - lo)]
    assert V.check(moved).code == V.FAILS
    for y in (Fraction(d["y"]) * 3, -Fraction(d["y"]), Fraction(0)):
        assert V.check({**d, "y": str(y)}).code == V.FAILS
    assert V.check({**d, "params": {**d["params"], "c": "1/900"}}).code == V.MALFORMED
    assert V.check(_restated({**d, "params": {**d["params"], "c": "1/900"}})).code == V.FAILS
    assert V.check({**d, "K": ["0.1", "0.2"]}).code == V.FAILS
    assert V.check({**d, "params": {**d["params"], "c": "0"}}).code == V.MALFORMED
    assert V.check({**d, "problem": "nope"}).code == V.MALFORMED
    assert V.check({**d, "box": [d["box"][1], d["box"][0]]}).code == V.MALFORMED
    assert V.check({**d, "statement": "F = 2 pi"}).code == V.MALFORMED
    dz = kraw(8)
    assert V.check(_restated({**dz, "params": {**dz["params"], "N": "9"}})).code == V.FAILS
    ta = kraw(11)
    assert V.check(_restated({**ta, "params": {**ta["params"], "at": "0"}})).code == V.FAILS


def test_perturbed_bnb() -> None:
    d = bnb(0)  # monster_htilde, proved with K = 0.45: the same leaves do not prove K = 0.3
    R = V._box(d["region"])
    R2 = {**R, "K": (Fraction(3, 10), Fraction(3, 10))}
    e = {**d, "region": V._region_json(R2), "statement": V.statement(d["claim"], R2),
         "hash": V.canonical_hash(d["claim"], R2)}
    assert V.check(e).code == V.FAILS
    assert V.check({**d, "statement": d["statement"] + " "}).code == V.MALFORMED
    bad = copy.deepcopy(d)
    bad["charts"][0]["domain"]["u"] = ["0", "1/4"]
    assert V.check(bad).code == V.MALFORMED
    gap = copy.deepcopy(d)
    gap["leaves"] = gap["leaves"][1:]
    assert V.check(gap).code == V.MALFORMED
    f = bnb(1)  # monster_htilde K = 0.3 fails: a moved counterexample (rho = 0) is not one
    f["counterexample"]["point"]["rho"] = "0"
    assert V.check(f).code == V.FAILS
    f["counterexample"]["point"]["u"] = "1/20"
    f["counterexample"]["point"]["rho"] = "1/2"
    assert V.check(f).code == V.FAILS
    g = bnb(14)  # fig8_above_eps0 on [0, 150] fails beyond a = 142.9, not at a = 100
    g["counterexample"]["point"]["a"] = "100"
    assert V.check(g).code == V.FAILS


# ----------------------------------------------------------------------------------------
# (3) sympy: the closed forms
# ----------------------------------------------------------------------------------------
x, u, p, b, eta, a, c, t = sp.symbols("x u p b eta a c t", positive=True)


def _zero(e: sp.Expr) -> bool:
    return sp.simplify(e) == 0


def test_sympy_two_branch_and_I() -> None:
    # T(u): c > 0 (beta = -p) and c < 0 (beta = p, u > p)
    assert _zero(sp.diff(2 * sp.asinh(sp.sqrt(u / p)), u) - 1 / sp.sqrt(u * (u + p)))
    q = sp.symbols("q", positive=True)  # u = p + q > p
    e = sp.diff(2 * sp.acosh(sp.sqrt(u / p)), u).subs(u, p + q) - 1 / sp.sqrt((p + q) * q)
    assert _zero(e)
    # I(u) = u i_pm(p/u): derivatives sqrt(u/(u +- p)), I(x_i) = 0
    rho = p / u
    ip = u * (sp.sqrt(1 + rho) - rho * sp.asinh(1 / sp.sqrt(rho)))
    im = u * (sp.sqrt(1 - rho) + rho * sp.acosh(1 / sp.sqrt(rho)))
    assert _zero(sp.diff(ip, u) - sp.sqrt(u / (u + p)))
    assert _zero(sp.diff(im, u).subs(u, p + q) - sp.sqrt((p + q) / q))
    assert sp.limit(ip, u, 0, "+") == 0 and _zero(im.subs(u, p))
    # acosh y <= ln 2y, f = r ln(2/sqrt r) increasing on [0, 1]
    r = sp.symbols("r", positive=True)
    fr = sp.diff(r * sp.log(2 / sp.sqrt(r)), r)
    assert _zero(fr - (sp.log(2) - sp.log(r) / 2 - sp.Rational(1, 2)))


def test_sympy_Q_kappa_and_forms() -> None:
    N, D2 = 1 - b * x, (1 - x) * (1 + eta * x)
    assert sp.expand(N**2 - D2 - (x * (1 - 2 * b - eta) + x**2 * (b**2 + eta))) == 0
    D = sp.sqrt(D2)
    G = N / D
    Qf = (1 - 2 * b - eta + (b**2 + eta) * x) / (D * (N + D))
    for vals in ({x: sp.Rational(1, 3), b: sp.Rational(1, 10), eta: sp.Rational(1, 7)},
                 {x: sp.Rational(9, 10), b: sp.Rational(3, 4), eta: 2}):
        assert abs(sp.N(((G - 1) / x - Qf).subs(vals), 50)) < 1e-40
    assert _zero(sp.diff(sp.log(G), x) - (-b / (1 - b * x) + 1 / (2 * (1 - x))
                                            - eta / (2 * (1 + eta * x))))
    # sqrt(ab) omega (Eq. 3, alpha = -a/b, beta = -c/b) = G dx/sqrt(x (x - beta)), eta = b/a
    be = -c / b
    om3 = (1 - b * x) / (b * sp.sqrt(x * (x - be) * (1 - x) * (x + a / b)))
    omG = (N / sp.sqrt((1 - x) * (1 + b * x / a))) / sp.sqrt(x * (x - be))
    assert _zero(sp.sqrt(a * b) * om3 - omG)
    # L5 / twist_a: d omega/da = -omega/(2(a + bx))
    om5 = (1 - b * x) / sp.sqrt(b * x * (x - be) * (1 - x) * (a + b * x))
    assert _zero(om5 - om3) and _zero(sp.diff(om5, a) + om5 / (2 * (a + b * x)))
    # Dzhanibekov: d/dc (x + c/b)^(-1/2), and G dx/sqrt(x) at x = sin^2(pi t/2)
    assert _zero(sp.diff((x + c / b) ** sp.Rational(-1, 2), c)
                 + (x + c / b) ** sp.Rational(-3, 2) / (2 * b))
    s_, k_ = sp.symbols("s k", positive=True)  # s = sin(pi t/2), k = cos(pi t/2) = sqrt(1 - s^2)
    Gs = (1 - b * s_**2) / (sp.sqrt(1 - s_**2) * sp.sqrt(1 + eta * s_**2))  # G(x), x = s^2 < 1
    lhs = (Gs * 2 * s_ * k_ / s_).subs(k_, sp.sqrt(1 - s_**2))  # G dx/sqrt(x) per d(pi t/2)
    assert _zero(lhs - 2 * (1 - b * s_**2) / sp.sqrt(1 + eta * s_**2))
    # L4: t = s^2, s = sin(theta): dt/sqrt(t (1 - t^2)) = 2 dtheta/sqrt(1 + s^2)
    T4 = s_**2 * (1 - s_**2) * (1 + s_**2)
    e = 2 * s_ * k_ / (s_ * k_ * sp.sqrt(1 + s_**2))  # sqrt(T4) = s k sqrt(1 + s^2)
    assert sp.expand(T4 - (s_ * sp.sqrt(1 - s_**2) * sp.sqrt(1 + s_**2)) ** 2) == 0
    assert _zero(e - 2 / sp.sqrt(1 + s_**2))
    # L3: x = p t
    assert _zero((p / sp.sqrt(p * t * (p * t + p))) - 1 / sp.sqrt(t * (t + 1)))


# ----------------------------------------------------------------------------------------
# (4) mpmath quadrature of the definitions vs the specs' point values
# ----------------------------------------------------------------------------------------
def _omega(A: Any, B: Any, C: Any) -> Any:
    al, be = -A / B, -C / B
    return lambda X: (1 - B * X) / (B * mp.sqrt(X * (X - be) * (1 - X) * (X - al)))


def _point(cid: str, region: dict[str, Any] | None, chart: str, pt: dict[str, str]) -> Any:
    i = [i for i, r in enumerate(BNB) if r[0] == cid and r[1] == region][0]
    R = V._box(bnb(i)["region"])
    with V.precision(V.POINT_PREC):
        return V.specs()[cid].point(R, chart, {k: (Fraction(v),) * 2 for k, v in pt.items()})


@mp.workdps(30)
def test_known_answers_mpmath() -> None:
    A, B = mp.mpf("8.82"), mp.mpf("0.078")
    for chart, sgn in (("rot", 1), ("osc", -1)):  # h~ = sqrt(ab) int_{x_i}^u omega - T(u)
        U, rho = mp.mpf(3) / 8, mp.mpf(1) / 3
        beta_abs = U * rho
        xi = 0 if sgn > 0 else beta_abs
        w = _omega(A, B, sgn * B * beta_abs)
        ht = mp.sqrt(A * B) * mp.quad(w, [xi, U]) - mp.quad(
            lambda X, s=sgn * beta_abs: 1 / mp.sqrt(X * (X + s)), [xi, U])
        q = _point("monster_htilde", {"K": "0.45"}, chart, {"a": "441/50", "b": "39/500",
                                                            "u": "3/8", "rho": "1/3"})
        assert abs(q.mid() + mp.mpf("0.45") - abs(ht)) < 1e-12
    # no flip below |beta|: sqrt(ab) F~(p) - 2 pi sqrt(ab), Fig. 9's body, p = 1/2
    A9, B9 = mp.mpf("12.65"), mp.mpf("0.0012")
    K = mp.sqrt(A9 * B9) * mp.quad(_omega(A9, B9, B9 / 2), [0, mp.mpf(1) / 2])
    q = _point("monster_no_below", FIG9, "beta", {"a": "253/20", "b": "3/2500", "beta": "1/2"})
    assert abs(q.mid() - (K - 2 * mp.pi * mp.sqrt(A9 * B9))) < 1e-12
    # Fig. 8: 2 pi - F_a(c/b) at a = 100
    b8, c8 = mp.mpf("0.0629"), mp.mpf("1e-9")
    F = mp.quad(_omega(100, b8, c8), [c8 / b8, mp.mpf(1) / 2, 1])
    q = _point("fig8_above_eps0", None, "a", {"a": "100", "b": "629/10000", "c": "1/1000000000"})
    assert abs(q.mid() - (2 * mp.pi - F)) < 1e-10
    # L4's constant: C* = int_0^1 dt/sqrt(t (1 - t^2)) = B(1/4, 1/2)/2
    from riemann_tre.judge.claims_flip import c_star
    Cs = mp.quad(lambda T: 1 / mp.sqrt(T * (1 - T * T)), [0, 1])
    assert abs(Cs - mp.beta(mp.mpf(1) / 4, mp.mpf(1) / 2) / 2) < 1e-12
    assert abs(c_star().mid() - Cs) < 1e-11


@mp.workdps(30)
def test_known_answers_krawczyk() -> None:
    """Phi, Phi' of the Dzhanibekov problem against the psi-integral of Sup. Sec. IV."""
    from riemann_tre.judge.krawczyk import problem_of

    A, B, C = mp.mpf("2.92"), mp.mpf("0.097"), mp.mpf("0.04")

    def dphi(cc: Any) -> Any:
        return mp.quad(lambda s: (1 - B * mp.cos(s) ** 2) / mp.sqrt(
            (A + B * mp.cos(s) ** 2) * (cc + B * mp.cos(s) ** 2)), [-mp.pi / 2, 0, mp.pi / 2])

    with V.precision(128):
        _, _, _, _, phi, d = problem_of("dzhanibekov", {"a": "73/25", "b": "97/1000", "N": "1"})
        c0 = Fraction(1, 25)
        assert abs(phi(c0, c0).mid() - (dphi(C) - 2 * mp.pi)) < 1e-12
        assert abs(d(c0, c0).mid() - mp.diff(dphi, C)) < 1e-8
        # the Monster flip's certified root solves int_0^u omega = 2 pi (skate board, c = 1e-3)
        v = V.check(kraw(0))
        assert v.code == V.OK
    lo, hi = (mp.mpf(s) for s in v.lines[0].split("in [")[-1].split("]")[0].split(", "))
    w = _omega(mp.mpf("8.82"), mp.mpf("0.078"), mp.mpf("1e-3"))
    root = mp.findroot(lambda U: mp.quad(w, [0, U]) - 2 * mp.pi, (lo + hi) / 2)
    assert lo - 1e-18 <= root <= hi + 1e-18

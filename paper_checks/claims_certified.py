r"""Certified verdicts (interval branch and bound, :mod:`riemann_tre.certify`) for Sup. Sec. III.

Each claim runs :func:`riemann_tre.certify.bnb.prove` on the whole region the statement is
made for, re-checks the certificate with the independent checker, and reports ``proved``
(the region, the number of leaves), ``fails`` (the certified counterexample point) or
``undecided``. When the environment variable ``RIEMANN_TRE_CERT_DIR`` is set, the
certificates are written there and their paths reported.

Real bodies. With :math:`I_z < I_y < I_x`, :math:`a = I_y/I_z - 1`, :math:`b = 1 - I_y/I_x`,
the only triangle inequality that can fail is :math:`I_x \le I_y + I_z`, i.e.
:math:`b \le 1/(2 + a)`; hence :math:`ab \le a/(2+a) < 1` for **every** real body. The racket
(:math:`b = 0.06 \le 1/14.54 = 0.0688`) is one; "ab large enough" is never a real body.
"""

from __future__ import annotations

import re
from fractions import Fraction
from typing import Any

import flint

from riemann_tre.certify import boxes as bx
from riemann_tre.certify import um
from riemann_tre.certify.bnb import Proof, prove
from riemann_tre.certify.newton import newton_u_s
from riemann_tre.certify.registry import build
from riemann_tre.claims import Verdict, VerdictKind
from riemann_tre.core.precision import working_dps
from riemann_tre.judge import check

from . import REGISTRY
from ._proofs import certified, region_str, save_proof
from ._util import ball, down, frac, jball, up

claim = REGISTRY.claim
arb = flint.arb
A, B = bx.RACKET
RACKET_NOTE = ("The racket a = 12.54, b = 0.06 is a real body (b <= 1/(2 + a) = "
               f"{frac(1 / (2 + Fraction(A)), 4)}, the "
               "triangle inequality I_x <= I_y + I_z).")


def h_bound_racket(dps: int) -> Verdict:
    return certified("h_bound", None, "h_bound_racket",
                      note="Whole c range of Theorem 1, both signs and c = 0; u from |c/b| to "
                           "1/2 (the corner c -> 0, u -> 0 by the blow-up rho = |c/b|/u). "
                           + RACKET_NOTE)


@claim("ext.h_sup_racket", "Sup. Sec. III (how sharp M(1/2) is)",
       "For the racket on Theorem 1's c range, sup |h| over (|beta|, 1/2] lies in "
       "[2.64, 2.65]: the bound m = 3.879 holds with a margin of 1.2.")
def h_sup_racket(dps: int) -> Verdict:
    v = certified("h_bound", {"K": "2.65", "X": "1/1000"}, "h_sup_racket",
                   note=RACKET_NOTE)
    # the lower end: h at u = |beta| exactly (q_beta = 0), c = -c_T/10, by the Carlson form
    with working_dps(15):
        a, b, u0 = bx.exact(A), bx.exact(B), bx.exact(Fraction(1, 2))
        c = bx.c_of_s(bx.exact(Fraction(-1, 10)), a, b, u0)
        hb = bx.h(a, b, c, -c / b, u_minus_beta=bx.arb(0))
        lower = float(hb.lower())
    if v.verdict == "proved" and lower >= 2.64:
        v.computed = (f"sup |h| <= 2.65 proved ({v.leaves} leaves); h(|beta|) at c = -c_T/10 "
                      f"is {ball(hb, 8)} (Arb ball), so sup |h| in [2.64, 2.65]. "
                      f"{v.computed}")
    else:  # the upper end is not proved, or the lower end is not reached at this point
        v.verdict = "undecided"
    return v


LADDER = ["0.001", "0.003", "0.01", "0.03", "0.1", "0.3", "1", "3", "10", "30", "100", "300",
          "1000"]


_LADDERS: dict[tuple[str, tuple[str, ...]], tuple[dict[str, list[str]], int]] = {}
BS = ("0.06", "0.5")


#: Where the corner chart of the charted inequalities ends (``X``: ``|c/b| < u <= X``, the far
#: chart takes ``[X, u0]``): the default first, then a smaller one. Any X gives a complete proof;
#: for small ab, where ``|c/b|`` reaches 0.015, the corner's remainder at X = 1/10 does not
#: shrink with the boxes (b = 1/2, ab in [0.01, 0.03]: undecided at 2000 leaves, proved in 7 at
#: X = 1/40).
CORNER_SPLITS = (None, "1/40")
CHARTED = ("h_bound", "h1_bound", "thm1_lower")


def _ladder_one(cid: str, bs: tuple[str, ...] = BS) -> tuple[dict[str, list[str]], int]:
    """The status of ``cid`` on every ladder interval of ab (b = 0.06 and 1/2, a a box
    coordinate, at most 400 leaves each, certificates re-checked), once per session; an
    inconclusive interval of a charted inequality is searched again with the next corner split
    of :data:`CORNER_SPLITS`."""
    if (cid, bs) not in _LADDERS:
        per_b: dict[str, list[str]] = {}
        total = 0
        for b in bs:
            sts = []
            for lo, hi in zip(LADDER, LADDER[1:]):
                st = "undecided"
                for X in CORNER_SPLITS if cid in CHARTED else (None,):
                    reg: dict[str, Any] = {"a": (Fraction(lo) / Fraction(b),
                                                 Fraction(hi) / Fraction(b)), "b": b}
                    if X is not None:
                        reg["X"] = X
                    p = prove(build(cid, reg), max_leaves=400)
                    total += p.n_leaves
                    st = p.status
                    if st != "undecided" and check(p.certificate().data).code != 0:
                        st = "undecided"
                    if st != "undecided":
                        break
                sts.append(st)
            per_b[b] = sts
        _LADDERS[cid, bs] = (per_b, total)
    return _LADDERS[cid, bs]


def _ladder_run(cids: tuple[str, ...], bs: tuple[str, ...] = BS
                ) -> tuple[dict[str, list[tuple[str, str, str]]], int]:
    """Every ladder interval: ``proved`` when all of ``cids`` are, ``fails`` when one has a
    certified counterexample, else ``undecided``."""
    runs = [_ladder_one(cid, bs) for cid in cids]
    per_b: dict[str, list[tuple[str, str, str]]] = {}
    for b in bs:
        status = []
        for i, (lo, hi) in enumerate(zip(LADDER, LADDER[1:])):
            sts = [r[0][b][i] for r in runs]
            st = ("fails" if "fails" in sts else
                  "proved" if all(x == "proved" for x in sts) else "undecided")
            status.append((lo, hi, st))
        per_b[b] = status
    return per_b, sum(r[1] for r in runs)


def tail_proof(cid: str, region: dict[str, Any]) -> tuple[str, int]:
    """A tail proof (``h_bound_tail``, ``h2_bound_tail``, ...) on ``region``, its certificate
    re-checked: ``(status, leaves)``."""
    name = cid + re.sub(r"[^0-9A-Za-z]+", "_", repr(sorted(region.items())))
    p, _, code = _proof(cid, name.rstrip("_"), region, max_leaves=3000)
    return ("proved" if p.status == "proved" and code == 0 else p.status), p.n_leaves


def exp_below(T: str, u0: Fraction) -> bool:
    r""":math:`e^{-2\pi\sqrt T + M(u_0)} < u_0`, certified: :math:`f(u_0) < u_0` for every
    :math:`ab \ge T` once :math:`|h| < M(u_0)`."""
    with working_dps(30):
        e = (-2 * arb.pi() * bx.exact(Fraction(T)).sqrt() + bx.M(bx.exact(u0))).exp()
        return bool(e < bx.exact(u0))


def _tail_txt() -> str:
    """The tail's box in words, with exp(-2 pi sqrt(1000) - m) enclosed in Arb."""
    with working_dps(20):
        t = (-2 * arb.pi() * arb(1000).sqrt() - bx.M(bx.exact(Fraction(1, 2)))).exp()
    return ("the tail ab >= 1000 as one box in eta = b/a in [0, b^2/1000] (a = infinity "
            "included: h depends on a only through eta once sqrt(ab) is taken inside the "
            "Carlson form, certify.tail), with |c/b| in [0, 1e-87] (1e-87 >= exp(-2 pi "
            f"sqrt(1000) - m) = {ball(t, 3)}): a box containing Theorem 1's c range for every "
            "ab >= 1000")


REAL_AB = ("No real body has ab >= 1 (b <= 1/(2+a) gives ab < 1); b = 1/2 is never a real "
           "body, b = 0.06 only for ab <= 0.88: 'ab large enough' by itself says nothing about a "
           "real body (the thresholds T(b) of the thr.* claims do).")

def _ladder(cids: tuple[str, ...], tail_kind: str, what: str) -> Verdict:
    r"""The ladder of ``cids`` and its tail: ``tail_kind`` ``"h"`` (|h| < M(1/2), from
    ``h_bound_tail``; with the exact :func:`exp_below` it also gives existence and both bounds
    of Proposition 1 in the tail) or ``"h2"`` (``h2_bound_tail``)."""
    per_b, total = _ladder_run(cids)
    rows, thresholds, tails = [], {}, {}
    tail_cid = {"h2": "h2_bound_tail", "h1": "h1_bound_tail"}.get(tail_kind, "h_bound_tail")
    for b, status in per_b.items():
        t_st, t_n = tail_proof(tail_cid, {"b": b})
        if tail_kind == "h" and not exp_below(LADDER[-1], Fraction(1, 2)):
            t_st = "undecided"
        total += t_n
        tails[b] = t_st
        k = len(status)
        while k > 0 and status[k - 1][2] == "proved":
            k -= 1
        # the lower end of the run of proved intervals that reaches the top of the ladder
        thr = LADDER[0] if k == 0 else status[k - 1][1]
        if k == len(status):
            thr = LADDER[-1]
        thresholds[b] = thr
        top = "infinity" if t_st == "proved" else LADDER[-1]
        rows.append(f"b = {b}: " + ", ".join(f"[{lo}, {hi}] {st}" for lo, hi, st in status)
                    + f", [{LADDER[-1]}, infinity] {t_st} ({t_n} leaves) => {what} proved "
                    f"for ab in [{thr}, {top}]")
    w_st, w_n = tail_proof(tail_cid, {"b": ("1/1000", "999/1000")})
    total += w_n
    wide = (f"; the tail for every b in [1/1000, 999/1000] at once (b a box coordinate): "
            f"{w_st} ({w_n} leaves)")
    ok_tails = all(t == "proved" for t in tails.values())
    via = ("" if tail_kind != "h" or cids == ("h_bound",) else
           " In the tail, existence and the bounds follow from |h| < M(1/2) on [|c/b|, 1/2] "
           "(corner chart rho in [0, 1] includes u = |c/b|): f(|c/b|)/|c/b| = e^(h(|c/b|) + "
           "M)/s > 1, f(u0) < e^(-2 pi sqrt(ab) + M) <= e^(-2 pi sqrt(1000) + M) < 1/2 "
           "(certified), u_S = f(u_S) in ]e^(-2 pi sqrt(ab) - M), e^(-2 pi sqrt(ab) + M)[; "
           "uniqueness from F' < 0.")
    return Verdict("proved" if ok_tails else "undecided",
                   computed="; ".join(rows) + wide,
                   tolerance="certified on each ab interval (a a box coordinate, b fixed; at "
                             "most 400 leaves each, with the corner chart ending at u = 1/10 or, "
                             "where that is inconclusive, 1/40; certificates re-checked) and on "
                             "the tail; fails = certified counterexample",
                   details="'For ab large enough' made explicit: the smallest ladder point "
                           "from which every interval is proved, for the whole c range of "
                           f"Theorem 1 (u0 = 1/2), and {_tail_txt()}.{via} Covered: b = 0.06 and "
                           "b = 1/2 on the whole ladder; other b only in the tail ab >= 1000 "
                           "(b in [1/1000, 999/1000]) where said. " + REAL_AB,
                   region={f"ab (b = {b})": [t, "infinity" if tails[b] == "proved" else "1000"]
                           for b, t in thresholds.items()},
                   leaves=total, evidence={"thresholds": thresholds, "tails": tails},
                   scope="ab >= 1000 for b in [1/1000, 999/1000] (the tail, a = infinity "
                         "included); below ab = 1000 only b = 0.06 and b = 1/2, from ab = "
                         + " and ".join(f"{t} (b = {b})" for b, t in thresholds.items())
                         + "; not b near 0 or 1")


def h1_bound_racket(dps: int) -> Verdict:
    return certified("h1_bound", None, "h1_bound_racket", note=RACKET_NOTE)


def h2_bound_racket(dps: int) -> Verdict:
    return certified("h2_bound", None, "h2_bound_racket", note=RACKET_NOTE)


def hprime(dps: int) -> Verdict:
    return certified("hprime_c_neg", None, "hprime_c_neg",
                      note="Searched on s = c/c_T in [-1, -1/1000], u on a log scale between "
                           "|c/b| and 1/2. Independently, h'(0+) = b + b/(2a) - 1/2 > -1/2 on "
                           "the separatrix. " + RACKET_NOTE,
                      corrected="h' < 0 is not needed: F' = -(1-bu)/(b sqrt(P(u))) < 0, so F "
                                "is strictly decreasing and the solution of F = 2 pi is unique.")


@claim("cert.prop1_hprime_le_r", "Sup. Sec. III, proof of Proposition 1, c > 0",
       "h'(u) <= r(u) = 1/u - 1/(sqrt(u(u + |c/b|)) sqrt(1 - u)) on ]|c/b|, u0[ for c > 0.")
def hprime_le_r(dps: int) -> Verdict:
    return certified("hprime_le_r", None, "hprime_le_r",
                      note="Searched on s = c/c_T in [1/1000, 1], u on a log scale between "
                           "|c/b| and 1/2. The inequality is reversed: g(u) <= 1/sqrt(1-u) "
                           "gives h'(u) >= r(u). " + RACKET_NOTE,
                      corrected="h'(u) >= r(u) (g <= (1-u)^(-1/2) for 0 < b < 1).")


@claim("cert.prop1_hprime_nonpos_sqrt", "Sup. Sec. III, proof of Proposition 1, c > 0",
       "h'(u) <= 0 if u >= sqrt|c/b| (for c > 0, |c/b| -> 0), on [sqrt|c/b|, u0].")
def hprime_nonpos_sqrt(dps: int) -> Verdict:
    return certified("hprime_nonpos_sqrt", None, "hprime_nonpos_sqrt",
                      note="Searched on s = c/c_T in [1/1000, 1], u on a log scale between "
                           "sqrt|c/b| and 1/2. With g(u) = 1 + kappa u + O(u^2), kappa = 1/2 - "
                           "b - b/(2a) < 1/2, h'(sqrt|beta|) ~ (1/2 - kappa) > 0 for every small "
                           "c > 0: the sign changes near u = sqrt(|beta|/(2 kappa)), not at "
                           "sqrt|beta|. " + RACKET_NOTE,
                      corrected="h' changes sign near u = sqrt(|c/b|/(2 kappa)), kappa = 1/2 - b "
                                "- b/(2a) (leading order as c -> 0+).")


def thm1_upper(dps: int) -> Verdict:
    return certified("thm1_upper", None, "thm1_upper",
                      note="u_S < B iff F(B) < 2 pi, F being strictly decreasing. "
                           + RACKET_NOTE,
                      corrected="eps_S < arcsin(exp(-pi sqrt(ab) + m/2)) (Proposition 1's "
                                "u_S < exp(-2 pi sqrt(ab) + M(u0))): claim "
                                "cert.thm1_upper_corrected.")


def thm1_upper_corrected(dps: int) -> Verdict:
    return certified("thm1_upper_corrected", None, "thm1_upper_corrected", note=RACKET_NOTE)


@claim("cert.prop1_existence", "Proposition 1, existence: f(|beta|) > |beta|, f(u0) < u0",
       "For the racket and every 0 < |c| <= b exp(-2 pi sqrt(ab) - m): f(|beta|) > |beta| "
       "(i.e. u_S > |c/b|, Theorem 1's lower bound) and f(u0) < u0.")
def existence(dps: int) -> Verdict:
    lo = certified("thm1_lower", None, "thm1_lower", note=RACKET_NOTE)
    hi = certified("f_u0", None, "f_u0", note=RACKET_NOTE)
    ok = lo.verdict == hi.verdict == "proved"
    return Verdict("proved" if ok else "undecided",
                   computed=f"f(|beta|) > |beta|: {lo.verdict} ({lo.computed}); "
                            f"f(u0) < u0: {hi.verdict} ({hi.computed})",
                   tolerance=lo.tolerance, details=f"{lo.details} {hi.details}",
                   region=lo.region, leaves=(lo.leaves or 0) + (hi.leaves or 0),
                   certificate=", ".join(p for p in (lo.certificate, hi.certificate) if p)
                   or None)


def unique(dps: int) -> Verdict:
    ex = existence(dps)
    encl = []
    for s in (Fraction(-1, 2), Fraction(1, 2)):
        with working_dps(20):
            c = bx.c_of_s(bx.exact(s), bx.exact(A), bx.exact(B), bx.exact(Fraction(1, 2)))
            cq = bx.to_fraction(c.mid())
        e = newton_u_s(A, B, cq)
        encl.append(f"c = {frac(cq, 6)}: u_S in {ball(e.ball, 10)} (interval Newton, "
                    f"{e.iterations} step)")
    return Verdict("proved" if ex.verdict == "proved" else "undecided",
                   computed=f"existence: {ex.verdict} (F(|c/b|) > 2 pi > F(1/2), both "
                            f"certified); uniqueness: F' = -(1-bu)/(b sqrt P(u)) < 0 on the "
                            f"whole domain (0 < b < 1, P > 0); " + "; ".join(encl),
                   tolerance=ex.tolerance,
                   details="Intermediate value theorem on the certified inequalities of "
                           "cert.prop1_existence, and strict monotonicity of F (so eps_S = "
                           "arcsin sqrt(u_S) is unique on ]0, pi/2]). Interval Newton at two "
                           "sample c shows the solution enclosed to ~1e-16. " + RACKET_NOTE,
                   region=ex.region, leaves=ex.leaves, certificate=ex.certificate)


#: The bodies of ``sup4.h_bound`` (and of the composition in ``eq6.dzhanibekov_form``).
SUP4_BODIES = (("2.92", "0.097"), ("12.54", "0.06"), ("2.97", "0.198"), ("1.11", "0.31"),
               ("200", "0.5"), ("2000", "0.9"))
_DZH: list[tuple[str, str, str, int, str]] = []
#: What the proofs of sup4.h_bound and eq6.dzhanibekov_form cover ("ab large enough" names no
#: body; the proofs are per body).
SUP4_SCOPE = ("the six listed (a, b), of which (200, 0.5) and (2000, 0.9) are not real bodies, "
              "and c in [0, 1/10]")


def dzh_h_proofs() -> list[tuple[str, str, str, int, str]]:
    r"""``(a, b, status, leaves, where)`` of the certified :math:`|h_{IV}(c)| \le 2\ln 2` on
    :math:`c \in [0, 1/10]` for each body of :data:`SUP4_BODIES` (certificates re-checked;
    once per session: ``sup4.h_bound`` and ``eq6.dzhanibekov_form`` share them)."""
    if not _DZH:
        for a, b in SUP4_BODIES:
            p = prove(build("dzh_h_bound", {"a": a, "b": b}), max_leaves=2000)
            code = check(p.certificate().data).code if p.status != "undecided" else None
            st = p.status if code in (0, None) else "undecided"
            where = (f" at c = {p.counterexample.box['c'][0]}" if p.counterexample is not None
                     else "")
            _DZH.append((a, b, st, p.n_leaves, where))
    return _DZH


def sup4_h_bound(dps: int) -> Verdict:
    rows, leaves, verdicts = [], 0, []
    for a, b, st, n, where in dzh_h_proofs():
        verdicts.append(st)
        leaves += n
        real = Fraction(b) <= 1 / (2 + Fraction(a))
        rows.append(f"(a, b) = ({a}, {b}) [{'real body' if real else 'not a real body'}]: "
                    f"{st}{where} ({n} leaves)")
    v: VerdictKind = ("fails" if "fails" in verdicts
                      else "proved" if all(x == "proved" for x in verdicts) else "undecided")
    return Verdict(v, printed="|h(c)| <= 2 ln 2", computed="; ".join(rows),
                   tolerance="certified on c in [0, 1/10] (c = 0 as the limit) per body",
                   details="h as corrected (sqrt(ab) Delta phi - g(c); the printed definition "
                           "carries an extra 1/sqrt(ab), claim sup4.h_definition). Bodies of "
                           "claim sup4.h_bound; a real body needs b <= 1/(2 + a).",
                   region={"c": ["0", "1/10"], "bodies": [f"{a},{b}" for a, b in SUP4_BODIES]},
                   leaves=leaves, scope=SUP4_SCOPE)


def eq7_bounded() -> tuple[bool, list[str], int]:
    r"""Eq. (6)'s :math:`h_6(c) = \sqrt{ab}\,\Delta\phi + \ln c` is bounded on
    :math:`(0, 1/10]`, per body: :math:`h_6 = h_{IV} + g(c) + \ln c` (the definitions) and
    :math:`g(c) + \ln c = 2\ln(\sqrt b + \sqrt{b + c})` (``sup4.g_closed_form``), so
    :math:`|h_6| \le 2\ln 2 + \sup_{[0, 1/10]} |2\ln(\sqrt b + \sqrt{b+c})|` with the
    certified :math:`|h_{IV}| \le 2\ln 2` of :func:`dzh_h_proofs` and the second term an Arb
    enclosure over the whole ball :math:`c \in [0, 1/10]`. Returns (all proved, rows, leaves)."""
    rows, ok, leaves = [], True, 0
    for a, b, st, n, _ in dzh_h_proofs():
        leaves += n
        if st != "proved":
            ok = False
            rows.append(f"({a}, {b}): |h_IV| <= 2 ln 2 {st}, no bound")
            continue
        with working_dps(30):
            B = bx.exact(Fraction(b))
            E = 2 * (B.sqrt() + (B + bx.ball((Fraction(0), Fraction(1, 10)))).sqrt()).log()
            K = 2 * flint.arb(2).log() + abs(E)
        k_up = up(K, 7)  # the upper end, rounded up (7 digits: 6 decimals, 1 <= K < 10)
        rows.append(f"({a}, {b}): |h_6| <= 2 ln 2 + sup |2 ln(sqrt b + sqrt(b + c))| "
                    f"<= {k_up}")
    return ok, rows, leaves


def _u_s_racket() -> flint.arb:
    """u_S of the racket at c = -1e-6 (interval Newton, certify.newton)."""
    return newton_u_s(A, B, Fraction(-1, 10**6)).ball


def general_u0(dps: int) -> Verdict:
    rows, worst, leaves, fails = [], None, 0, []
    for u0 in ("1/100", "1/10", "1/4", "3/4", "9/10", "99/100"):
        parts = []
        for cid in ("h_bound", "thm1_lower", "f_u0", "thm1_upper_corrected"):
            reg: dict[str, Any] = {"u0": u0}
            if cid in ("h_bound", "thm1_lower"):
                reg["X"] = min(Fraction(u0), Fraction(1, 10))
            p = prove(build(cid, reg), max_leaves=2000)
            code = check(p.certificate().data).code if p.status != "undecided" else None
            st = p.status if code in (0, None) else "undecided"
            leaves += p.n_leaves
            parts.append(f"{cid} {st}")
            if st == "fails":
                fails.append((u0, cid))
                worst = p.certificate().data["counterexample"]
        rows.append(f"u0 = {u0}: " + ", ".join(parts))
    v: VerdictKind = "fails" if fails else "proved"
    us = ball(_u_s_racket(), 3)
    return Verdict(v, computed="; ".join(rows)
                   + (f". Counterexample ({fails[0]}): {worst}" if worst else ""),
                   tolerance="certified per u0 on the whole c range (c = s c_T(u0))",
                   details="At u0 = 1/100, f(u0) < u0 is false: F(u0) > 2 pi, i.e. u_S > u0 "
                           f"(u_S = {us} at c = -1e-6, interval Newton), so the solution is "
                           "not in ]|c/b|, u0[. This contradicts the racket instance only: the "
                           "paper's statement is 'for ab large enough' (ab = 0.75 here). "
                           + RACKET_NOTE,
                   corrected=f"For the racket, u0 must exceed u_S ({us} at c = -1e-6); the "
                             "certified "
                             "u0 in {1/10, 1/4, 3/4, 9/10, 99/100} all work.",
                   region={"u0": ["1/100", "99/100"]}, leaves=leaves)


# ----------------------------------------------------------------------------------------
# Proposition 1's proof, c > 0: the maximum u_m of G = f - id (riemann_tre.certify.um)
# ----------------------------------------------------------------------------------------
_PROOFS: dict[tuple[str, str], tuple[Proof, str | None, int]] = {}


def _proof(cid: str, name: str, region: dict[str, Any] | None = None,
           max_leaves: int = 4000) -> tuple[Proof, str | None, int]:
    """``prove`` once per (claim id, region) and session; the certificate saved and checked."""
    key = (cid, repr(sorted((region or {}).items())))
    if key not in _PROOFS:
        p = prove(build(cid, region), max_leaves=max_leaves)
        path, code = save_proof(p, name)
        _PROOFS[key] = (p, path, code)
    return _PROOFS[key]


def _ok(*items: tuple[Proof, str | None, int]) -> bool:
    return all(p.status == "proved" and code == 0 for p, _, code in items)


def _paths(*items: tuple[Proof, str | None, int]) -> str | None:
    return ", ".join(p for _, p, _ in items if p) or None


_UM_SAMPLES: list[str] = []


def _um_samples() -> list[str]:
    if _UM_SAMPLES:
        return _UM_SAMPLES
    out = _UM_SAMPLES
    for s in ("1", "1/100", "1/10000", "1/100000000"):
        with working_dps(20):
            c = bx.c_of_s(bx.exact(Fraction(s)), bx.exact(A), bx.exact(B),
                          bx.exact(Fraction(1, 2)))
            cq = bx.to_fraction(arb(c.mid()))
            eps = cq / B
            e = um.newton_u_m(A, B, cq)
            root = ball(e.ball / bx.exact(eps).sqrt(), 4)
        out.append(f"s = {s} (c = {frac(cq, 4)}): u_m in {ball(e.ball, 8)}, u_m/|c/b| = "
                   f"{ball(e.ratio_to_beta, 5)}, u_m/sqrt|c/b| = {root}, "
                   f"h'(u_m) = {ball(e.hprime, 6)}")
    return out


C_POS = ("Sup. Sec. III, proof of Proposition 1, c > 0")
UM_NOTE = ("Here G(u) = f(u) - u, f = exp(-2 pi sqrt(ab) + h) (the paper's g); g(x) = (1-bx)/"
           "sqrt((1-x)(1+bx/a)). Exact identity (certify.um): u^2 (h'' + h'^2) = -(1-w) w - "
           "u g'(u)/sqrt(1+rho) - g rho/(2 (1+rho)^(3/2)), w = g/sqrt(1+rho), rho = |c/b|/u, "
           "so h'' + h'^2 < 0 wherever h' > 0 once g' > 0, and G'' = f (h'' + h'^2) < 0 there; "
           "where h' <= 0, G' = f h' - 1 <= -1. ")


def _um_parts() -> tuple[tuple[Proof, str | None, int], ...]:
    return (_proof("g_increasing", "g_increasing"), _proof("Gprime_at_beta", "Gprime_at_beta"),
            _proof("hprime_at_u0", "hprime_at_u0"))


@claim("cert.prop1_um_unique", C_POS,
       "There is a unique u_m with g'(u_m) = 0 (g = f - id): g increases on [|c/b|, u_m[ and "
       "decreases strictly on ]u_m, u0[, for every 0 < c <= b exp(-2 pi sqrt(ab) - m) "
       "(racket, u0 = 1/2).")
def um_unique(dps: int) -> Verdict:
    parts = _um_parts()
    names = ("g' > 0 on [0, 1/2]", "G'(|c/b|) > 0", "h'(1/2) < 0")
    ok = _ok(*parts)
    rows = [f"racket: {n}: {p.status} ({p.n_leaves} leaves)"
            for n, (p, _, _) in zip(names, parts)]
    per_b, n_lad = _ladder_run(("g_increasing", "Gprime_at_beta", "hprime_at_u0"), ("0.06",))
    lad = per_b["0.06"]
    k = len(lad)
    while k > 0 and lad[k - 1][2] == "proved":
        k -= 1
    thr = LADDER[0] if k == 0 else lad[k - 1][1]
    t_st, t_n = tail_proof("um_tail", {"b": ("1/1000", "49/100")})
    rows.append("b = 0.06 ladder: " + ", ".join(f"[{lo}, {hi}] {st}" for lo, hi, st in lad)
                + f" => the three proved for ab in [{thr}, 1000]")
    rows.append(f"tail ab >= 1000, every b in [1/1000, 49/100] (eta = b/a box, a = infinity "
                f"included): {t_st} ({t_n} leaves)")
    return Verdict("proved" if ok else "undecided",
                   computed="; ".join(rows) + ". Interval Newton on G' (unique zero in each "
                            "box): " + "; ".join(_um_samples()),
                   tolerance="certified: the three inequalities on their whole regions (c in "
                             "(0, c_T] as s = c/c_T in [0, 1], s = 0 as the limit), "
                             "certificates re-checked",
                   details=UM_NOTE + "Hence G' is strictly decreasing on every interval where "
                           "G' > -1, positive at |c/b|, and <= -1 at u0: exactly one zero u_m, "
                           "G' > 0 before and < 0 after (certify.um docstring). The paper's "
                           "argument (h' <= r, h' <= 0 for u >= sqrt|c/b|, h' ~ 1/u - "
                           "1/sqrt(u(u+|c/b|))) is not used: its steps fail (claims "
                           "cert.prop1_hprime_le_r, cert.prop1_hprime_nonpos_sqrt, "
                           "cert.prop1_cpos_equivalent). 'fails' on the ladder means the "
                           "route fails there (g' < 0 near 0 when 1/2 - b - b/(2a) < 0, i.e. "
                           "small a), not the statement; b = 1/2 is outside the route "
                           "(g'(0) < 0 for every a) and not covered. " + RACKET_NOTE + " "
                           + REAL_AB,
                   region={"racket": "a = 12.54, b = 0.06", "s = c/c_T": ["0", "1"],
                           "u": ["|c/b|", "1/2"], "ab (b = 0.06)": [thr, "1000"],
                           "ab (b in [1/1000, 49/100])": ["1000", "infinity"]},
                   leaves=sum(p.n_leaves for p, _, _ in parts) + n_lad + t_n,
                   certificate=_paths(*parts))


@claim("cert.prop1_hprime_um_bounds", C_POS + ", Eq. (eqder)",
       "A zero u_m of g' satisfies h'(u_m) e^{h(u_m)} = e^{2 pi sqrt(ab)}, hence "
       "e^{2 pi sqrt(ab) - M(u0)} < h'(u_m) < e^{2 pi sqrt(ab) + M(u0)} (racket, u0 = 1/2, "
       "0 < c <= b exp(-2 pi sqrt(ab) - m)).")
def hprime_um_bounds(dps: int) -> Verdict:
    hb = _proof("h_bound", "h_bound_racket")
    parts = _um_parts()
    ok = _ok(hb, *parts)
    with working_dps(20):
        e2 = (2 * arb.pi() * (bx.exact(A) * bx.exact(B)).sqrt()).exp()
        m = bx.M(bx.exact(Fraction(1, 2)))
        lo, hi = down(e2 / m.exp(), 6), up(e2 * m.exp(), 6)  # rounded outwards
    return Verdict("proved" if ok else "undecided",
                   computed=f"|h| < M(1/2) on (|c/b|, 1/2]: {hb[0].status} ({hb[0].n_leaves} "
                            f"leaves, whole c range); u_m exists and is unique "
                            f"(cert.prop1_um_unique); so h'(u_m) = e^(2 pi sqrt(ab) - h(u_m)) "
                            f"lies in ]{lo}, {hi}[. Interval Newton: "
                            + "; ".join(_um_samples()),
                   tolerance="certified: G'(u_m) = 0 <=> h'(u_m) f(u_m) = 1 <=> h'(u_m) = "
                             "e^(2 pi sqrt(ab) - h(u_m)) (exact), with the certified strict "
                             "bound |h| < M(1/2)",
                   details="The bound follows from |h| < M alone and so holds wherever |h| < "
                           "M is proved (cert.h_bound_racket; for other (a, b): sup3.h_bound_M)."
                           " " + RACKET_NOTE,
                   region=region_str(hb[0].inequality.region),
                   leaves=hb[0].n_leaves + sum(p.n_leaves for p, _, _ in parts),
                   certificate=_paths(hb, *parts))


@claim("cert.prop1_um_near_beta", C_POS,
       "For ab large enough, Eq. (eqder) shows that u_m belongs to a small neighbourhood of "
       "u = |c/b| when |c/b| << 1.")
def um_near_beta(dps: int) -> Verdict:
    return Verdict("undecided", computed="; ".join(_um_samples()),
                   tolerance="no scale is given for 'small neighbourhood': the measured "
                             "ratios are reported, not judged",
                   details="u_m -> 0 with c (absolutely), but u_m/|c/b| grows like s^(-1/2) "
                           "(s = c/c_T) while u_m/sqrt|c/b| tends to a constant (about 0.087 for "
                           "the racket, an estimate from the samples): u_m lies between |c/b| "
                           "and sqrt|c/b|, asymptotically at a fixed fraction of sqrt|c/b|, not "
                           "near |c/b| in relative terms. Racket, u0 = 1/2; each u_m is an "
                           "interval Newton enclosure (certify.um.newton_u_m). " + RACKET_NOTE)


@claim("cert.prop1_cpos_equivalent", C_POS,
       "In [|c/b|, sqrt|c/b|], h'(u) is equivalent for |c/b| << 1 to 1/u - 1/sqrt(u(u + "
       "|c/b|)), a strictly decreasing function tending to +infinity when u and c go to 0.")
def cpos_equivalent(dps: int) -> Verdict:
    neg = _proof("hprime_equiv_sqrt", "hprime_equiv_sqrt")
    cor = _proof("hprime_minus_approx", "hprime_minus_approx")
    with working_dps(20):
        a, b = bx.exact(A), bx.exact(B)
        lim = 2 * b + b / a  # 1 - 2 kappa: h'/A at u = sqrt|beta| as c -> 0+
        c1 = bx.c_of_s(arb(1), a, b, bx.exact(Fraction(1, 2)))
        t = (c1 / b).sqrt()
        at_ct = 1 - bx.g_minus_1_over_x(t, a, b) * (1 + (1 + t).sqrt())
    ok = _ok(neg)
    return Verdict("fails" if ok else "undecided",
                   printed="h' ~ 1/u - 1/sqrt(u(u + |c/b|)) on [|c/b|, sqrt|c/b|]",
                   computed=f"the negation is proved: at u = sqrt|c/b|, h'/(1/u - 1/sqrt(u(u + "
                            f"|c/b|))) <= 1/2 for every 0 < c <= c_T and in the limit c -> 0+ "
                            f"({neg[0].n_leaves} leaf); the ratio is {ball(at_ct, 8)} at c = c_T "
                            f"and tends to 1 - 2 kappa = 2b + b/a = {ball(lim, 8)} as c -> 0+, "
                            f"not to 1. Corrected bound: {cor[0].status} ({cor[0].n_leaves} "
                            f"leaves)",
                   tolerance="certified: ratio = 1 - Q(t)(1 + sqrt(1 + t)), t = sqrt|c/b|, "
                             "Q = (g-1)/x, enclosed over the whole c range including t = 0",
                   details="The equivalence holds near u = |c/b| but not uniformly up to "
                           "sqrt|c/b|: h' - A = -Q(u) sqrt(u/(u + |c/b|)) ~ -kappa is of the "
                           "order of A itself (A(sqrt|c/b|) -> 1/2). The rest of the sentence "
                           "is exact: A(u) = (1/u)(1 - (1 + |c/b|/u)^(-1/2)) is a product of "
                           "two positive decreasing functions, and A(|c/b|) = (1 - 2^(-1/2))"
                           "/|c/b| -> +infinity. " + RACKET_NOTE,
                   corrected="|h'(u) - (1/u - 1/sqrt(u(u + |c/b|)))| <= sup_[0,u0] |(g-1)/x| "
                             "<= 3/4 for every c > 0 and 0 < u <= 1/2 (proved, racket): the "
                             "equivalence holds where A >> 1, i.e. for u = o(sqrt|c/b|).",
                   region=region_str(neg[0].inequality.region),
                   leaves=neg[0].n_leaves + cor[0].n_leaves, certificate=_paths(neg, cor),
                   evidence={"ratio_at_c_T": jball(at_ct, 10), "ratio_limit": jball(lim, 10)})


@claim("cert.prop1_g_um_positive", C_POS,
       "g(u_m) > 0 and g'(u) < 0 on ]u_m, u0], which gives the uniqueness of u_S (racket, "
       "0 < c <= b exp(-2 pi sqrt(ab) - m)).")
def g_um_positive(dps: int) -> Verdict:
    lo = _proof("thm1_lower", "thm1_lower")
    parts = _um_parts()
    ok = _ok(lo, *parts)
    return Verdict("proved" if ok else "undecided",
                   computed=f"f(|c/b|) > |c/b|, i.e. G(|c/b|) > 0: {lo[0].status} "
                            f"({lo[0].n_leaves} leaves, both signs of c); G strictly increasing "
                            f"on [|c/b|, u_m] and G' < 0 on ]u_m, u0]: cert.prop1_um_unique "
                            f"({'proved' if _ok(*parts) else 'undecided'}); hence G(u_m) > "
                            f"G(|c/b|) > 0 (G = f - id is the paper's g)",
                   tolerance="certified inequalities on the whole c range, combined exactly",
                   details=UM_NOTE + "Then G has exactly one zero in ]u_m, u0[ (G(u0) < 0 is "
                           "f(u0) < u0, cert.prop1_existence) and none in ]|c/b|, u_m]: u_S is "
                           "unique. " + RACKET_NOTE,
                   region={"s = c/c_T": ["0", "1"], "u": ["|c/b|", "1/2"], "a": [str(A)] * 2,
                           "b": [str(B)] * 2},
                   leaves=lo[0].n_leaves + sum(p.n_leaves for p, _, _ in parts),
                   certificate=_paths(lo, *parts))


# ----------------------------------------------------------------------------------------
# The verdicts of the statements of claims_hbounds / claims_tre / claims_flip, by proof (one
# claim per statement: those modules return these, no cert.* twin is registered)
# ----------------------------------------------------------------------------------------
def _with_racket(v: Verdict, cid: str, name: str, region: dict[str, Any] | None = None) -> Verdict:
    """Add the racket proof of ``cid`` (its certificate is written) to a ladder verdict."""
    p, path, code = _proof(cid, name, region)
    st = "proved" if p.status == "proved" and code == 0 else p.status
    v.computed = (f"racket (a = 12.54, b = 0.06, whole c range of Theorem 1): {st} "
                  f"({p.n_leaves} leaves); " + (v.computed or ""))
    v.leaves = (v.leaves or 0) + p.n_leaves
    v.certificate = path
    if st != "proved":
        v.verdict = "undecided"
    return v


def verdict_h_bound() -> Verdict:
    r"""sup3.h_bound_M: :math:`|h| \le M(1/2)` on :math:`(|\beta|, 1/2]`, ab large enough."""
    v = _ladder(("h_bound",), "h", "|h| <= M(1/2)")
    return _with_racket(v, "h_bound", "h_bound_racket")


def verdict_fixed_point() -> Verdict:
    r"""prop1.fixed_point_inequality:
    :math:`e^{-2\pi\sqrt{ab} - M} < f(u) < e^{-2\pi\sqrt{ab} + M}` on :math:`(|\beta|, u_0]` is
    :math:`|h(u)| < M(u_0)` there (:math:`f = e^{-2\pi\sqrt{ab} + h}`)."""
    v = _ladder(("h_bound",), "h", "|h| < M(1/2), i.e. the inequality,")
    v = _with_racket(v, "h_bound", "h_bound_racket")
    v.details = ("f(u) = exp(-2 pi sqrt(ab) + h(u)), so the inequality is |h(u)| < M(u0) "
                 "(strict: every leaf has q < 0), the statement of sup3.h_bound_M. "
                 + v.details)
    return v


def verdict_h2_bound() -> Verdict:
    r"""sup3.h2_bound: :math:`|h_2| \le 2\ln 2` on :math:`(0, 1/2]`, ab large enough."""
    v = _ladder(("h2_bound",), "h2", "|h2| <= 2 ln 2")
    return _with_racket(v, "h2_bound", "h2_bound_racket")


def verdict_h1_bound() -> Verdict:
    """sup3.h1_bound: the ladder of ab, the tail, and the racket."""
    v = _ladder(("h1_bound",), "h1", "|h1| <= 2 ln(1 + sqrt 2)/sqrt(1 - u0)")
    v = _with_racket(v, "h1_bound", "h1_bound_racket")
    half = (v.evidence or {}).get("thresholds", {}).get("0.5", "?")
    v.details = ("The statement names no ab: covered are b = 0.06 and b = 1/2 on the ladder "
                 "from the threshold given, and every b in [1/1000, 999/1000] for ab >= 1000; "
                 f"not covered: b = 1/2 below ab = {half} (undecided there), other b below "
                 "ab = 1000, c outside Theorem 1's range, u0 other than 1/2. " + v.details)
    return v


def _g_tail() -> str:
    r""":math:`\int_{1/2}^1 g(x)/x^2\,dx` for the racket, :math:`g = (1-bx)/\sqrt{(1-x)(1+bx/a)}`,
    enclosed by Arb's ``acb.integral`` in :math:`x = 1 - t^2` (which removes the root at 1)."""
    with working_dps(20):
        a, b = bx.exact(A), bx.exact(B)

        def f(t: flint.acb, analytic: bool) -> flint.acb:
            root = (1 + b * (1 - t * t) / a).sqrt(analytic=analytic)
            return 2 * (1 - b + b * t * t) / ((1 - t * t) ** 2 * root)

        return ball(flint.acb.integral(f, 0, 1 / arb(2).sqrt()).real, 3)


def verdict_h1_step() -> Verdict:
    """sup3.h1_proof_step: a certified counterexample."""
    return certified("h1_step", None, "h1_step",
                      note="Searched for u in [1/10, 1/2] and 1/1000 <= |c/c_T| <= 1. h1 = "
                           "int_u^1 d g dx with d of one sign, so |h1| = int |d| g and the step "
                           "claims that the |d|-weighted mean of g on [u, 1] is at most "
                           "1/sqrt(1 - u0) = sqrt 2; but g is unbounded near x = 1 (the majorant "
                           "1/sqrt(1-u0) holds only on ]0, u0]) and for u near u0 the weight "
                           f"sits on [u0, 1]: at u = u0 = 1/2, int_{{1/2}}^1 g/x^2 = {_g_tail()} > "
                           "sqrt 2 "
                           "= sqrt 2 int_{1/2}^1 1/x^2. '1 + xa/b' is also a misprint for "
                           "'1 + xb/a'. " + RACKET_NOTE,
                      corrected="|h1(u)| = int_u^1 |d| g dx <= (sup_[u,1] g) |int_u^1 d| is "
                                "useless (g is unbounded); the final bound |h1| <= 2 ln(1 + "
                                "sqrt 2)/sqrt(1 - u0) is nevertheless true for the racket "
                                "(proved, sup3.h1_bound) because |int_u^1 d| is tiny there.")


def verdict_h2_majorant() -> Verdict:
    """sup3.h2_majorant: proved for a >= (11/10) b/(2(1-b)), b in [1/100, 99/100]; false
    beyond the threshold a = b/(2(1-b))."""
    pr, path, code = _proof("h2_majorant", "h2_majorant", {"b": ("1/100", "99/100")})
    cx = {b: _proof("h2_majorant", f"h2_majorant_below_{b}", {"b": b, "theta_max": t})
          for b, t in (("0.5", "11/10"), ("0.99", "10/9"))}
    ok = pr.status == "proved" and code == 0
    fails = {b: p for b, (p, _, c) in cx.items() if p.status == "fails" and c == 0}
    rows = [f"b = {b}, a = b/(2(1-b) theta), theta = "
            f"{p.counterexample.box['theta'][0] if p.counterexample else '?'}, "
            f"x = {p.counterexample.box['x'][0] if p.counterexample else '?'}: q = "
            f"{ball(p.counterexample.bound, 6) if p.counterexample else '?'} > 0"
            for b, p in fails.items()]
    return Verdict("proved" if ok and len(fails) == 2 else "undecided",
                   computed=f"proved for every b in [1/100, 99/100] and a >= (11/10) b/(2(1-b)) "
                            f"(theta = b/(2(1-b)a) in [0, 10/11], a = infinity included; "
                            f"{pr.n_leaves} leaves); false just below the threshold, certified "
                            f"counterexamples: " + "; ".join(rows),
                   tolerance="certified (two charts: x in [0, 1/2] divided by x, y = sqrt(1-x) "
                             "in [0, 3/4] multiplied by y; the other half of |.| is exact)",
                   details="The lower half 1 - g <= (1-x)^(-1/2) - 1 at x -> 0 reads "
                           "1/2 - b - b/(2a) >= -1/2, i.e. a >= b/(2(1-b)): 'ab large enough' "
                           "is ab >= b^2/(2(1-b)), not uniform in b (it diverges as b -> 1). "
                           "The upper half g - 1 <= (1-x)^(-1/2) - 1 holds for every a, b "
                           "(1 - bx <= 1 <= sqrt(1 + bx/a)). Not covered: b < 1/100 or "
                           "b > 99/100, and a in [b/(2(1-b)), (11/10) b/(2(1-b))[. Real bodies "
                           "(b <= 1/(2+a)) have b/(2(1-b)) <= 1/(2(1+a)) < a: the majorant holds "
                           "for every real body with b >= 1/100.",
                   corrected="valid for a >= b/(2(1 - b)) (proved for a >= 1.1 b/(2(1-b)), "
                             "b in [1/100, 99/100]).",
                   region={"b": ["1/100", "99/100"], "theta = b/(2(1-b)a)": ["0", "10/11"],
                           "x": ["0", "1"]},
                   leaves=pr.n_leaves, certificate=path,
                   scope="b in [1/100, 99/100] and a >= (11/10) b/(2(1-b))")


def verdict_existence() -> Verdict:
    """thm1.existence_uniqueness."""
    v = _ladder(("thm1_lower", "f_u0"), "h", "existence and uniqueness of u_S in ]|c/b|, u0[")
    u = unique(0)
    v.computed = f"racket: {u.verdict} ({u.computed}); " + (v.computed or "")
    v.details = ("Existence: f(|c/b|) > |c/b| (F(|c/b|) > 2 pi) and f(u0) < u0 (F(u0) < 2 pi) "
                 "proved on each ladder interval, then the intermediate value theorem; "
                 "uniqueness: F' = -(1-bu)/(b sqrt P(u)) < 0 (prop1.uniqueness). " + v.details)
    v.certificate = u.certificate
    v.leaves = (v.leaves or 0) + (u.leaves or 0)
    if u.verdict != "proved":
        v.verdict = "undecided"
    return v


def verdict_lower() -> Verdict:
    r"""thm1.lower_bound: :math:`u_S > |c/b|` iff :math:`F(|c/b|) > 2\pi`."""
    v = _ladder(("thm1_lower",), "h", "arcsin sqrt|c/b| < eps_S")
    return _with_racket(v, "thm1_lower", "thm1_lower")


def verdict_prop_bounds() -> Verdict:
    r"""prop1.bounds: :math:`|c/b| < u_S < e^{-2\pi\sqrt{ab} + M(u_0)}`."""
    v = _ladder(("thm1_lower", "thm1_upper_corrected"), "h",
                "|c/b| < u_S < exp(-2 pi sqrt(ab) + M)")
    v = _with_racket(v, "thm1_upper_corrected", "thm1_upper_corrected")
    v.details = ("u_S < B iff F(B) < 2 pi (F strictly decreasing); where B = exp(-2 pi sqrt(ab) "
                 "+ M) >= 1 the upper bound is vacuous (u_S < 1). " + v.details)
    return v


def verdict_uniqueness() -> Verdict:
    """prop1.uniqueness: F' < 0, checked exactly with sympy (positive reparametrisation)."""
    import sympy as sp

    A_, Bp, U = sp.symbols("A B_ U", positive=True)
    b = 1 / (1 + Bp)            # 0 < b < 1
    u = 1 / (1 + U)             # 0 < u < 1
    one_minus_bu = sp.factor(sp.together(1 - b * u))
    alpha = -A_ / b
    factors = {"1 - b u": one_minus_bu, "1 - u": sp.factor(sp.together(1 - u)),
               "u - alpha": sp.factor(sp.together(u - alpha)), "u": u}
    signs = {k: bool(sp.simplify(f).is_positive) for k, f in factors.items()}
    ok = all(signs.values())
    return Verdict("proved" if ok else "undecided",
                   computed="F'(u) = -(1 - bu)/(b sqrt(u (u - beta)(1 - u)(u - alpha))) with "
                            + ", ".join(f"{k} > 0: {v}" for k, v in signs.items())
                            + " (sympy, b = 1/(1+B), u = 1/(1+U), B, U, a > 0) and u - beta > 0 "
                              "on the domain u > max(0, beta): F is strictly decreasing, so "
                              "F(u) = 2 pi has at most one solution",
                   tolerance="exact (symbolic)",
                   details="For every a > 0, 0 < b < 1, -b < c < a and u in ]max(0, beta), 1[, "
                           "both signs of c and any ab: the whole domain of the statement (and "
                           "more). The paper's route (h' <= -1/2 for c <= 0; u_m for c > 0) is "
                           "not needed; its c <= 0 step fails "
                           "(prop1.proof_hprime_le_minus_half).",
                   region={"a": ["0", "infinity"], "b": ["0", "1"], "c": ["-b", "a"],
                           "u": ["max(0, beta)", "1"]}, leaves=None)


def verdict_hprime_le_minus_half() -> Verdict:
    """prop1.proof_hprime_le_minus_half: certified counterexample."""
    return hprime(0)


def verdict_upper_printed() -> Verdict:
    """thm1.upper_bound (as printed): certified counterexample."""
    return thm1_upper(0)


def verdict_general_u0() -> Verdict:
    """thm1.general_u0: any u0 in ]0, 1[ with M(u0), for ab large enough."""
    rac = general_u0(0)
    w_st, w_n = tail_proof("h_bound_tail", {"b": ("1/1000", "999/1000"), "u0": "1", "K": "3"})
    ok = w_st == "proved"
    with working_dps(20):
        rows = []
        for u0 in ("1/100", "1/2", "99/100"):
            U = bx.exact(Fraction(u0))
            T = ((bx.M(U) - U.log()) / (2 * arb.pi())) ** 2
            rows.append(f"u0 = {u0}: T(u0) = {ball(T, 5)}")
            if u0 == "1/100":
                T_small = ball(T, 2)
        m0 = ball(bx.M(arb(0)), 4)
    return Verdict("proved" if ok else "undecided",
                   computed=f"|h| < 3 < M(0+) = 2 ln(1 + sqrt 2) + 2 ln 2 = {m0} on ]|c/b|, 1] "
                            f"for every b in [1/1000, 999/1000], ab >= 1000 (a = infinity "
                            f"included) and |c/b| <= e^(-2 pi sqrt(1000) - 3): {w_st} ({w_n} "
                            f"leaves). Hence, for every u0 in ]0, 1[ and ab >= max(1000, T(u0)), "
                            f"T(u0) = ((M(u0) - ln u0)/(2 pi))^2: " + "; ".join(rows)
                            + f". Racket instances (ab = 0.75): {rac.computed}",
                   tolerance="certified (one tail proof serves every u0), then exact: M(u0) > 3 "
                             "and e^(-2 pi sqrt(ab) + M(u0)) < u0 for ab > T(u0)",
                   details="For u0 in ]0, 1[: |h| < 3 < M(u0) on ]|c/b|, u0] and Theorem 1's "
                           "range for M(u0) lies inside |c/b| <= e^(-2 pi sqrt(ab) - 3); so "
                           "f(|c/b|) > |c/b|, u_S = f(u_S) < e^(-2 pi sqrt(ab) + M(u0)) < u0 when "
                           "ab > T(u0), and u_S is unique (F' < 0). 'ab large enough' cannot be "
                           "uniform in u0 (T(u0) -> infinity as u0 -> 0 or 1). Racket: u0 = 1/100 "
                           f"fails (T(1/100) = {T_small} > ab = 0.75, certified: u_S = "
                           f"{ball(_u_s_racket(), 3)} > u0 at c = -1e-6), "
                           "consistent with the threshold. Not covered: b outside "
                           "[1/1000, 999/1000], ab < 1000 except the racket rows. " + REAL_AB,
                   region={"u0": ["0", "1"], "b": ["1/1000", "999/1000"],
                           "ab": ["max(1000, T(u0))", "infinity"]},
                   scope="b in [1/1000, 999/1000], ab >= max(1000, T(u0))",
                   leaves=w_n + (rac.leaves or 0),
                   evidence={"racket": rac.computed})


def verdict_sup4() -> Verdict:
    """sup4.h_bound: the certified proof on c in (0, 1/10] for six bodies."""
    return sup4_h_bound(0)



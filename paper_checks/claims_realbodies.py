r"""For every rigid body: the paper's statements on the whole real-body domain (issue 22).

Every real body has :math:`0 < b \le 1/(a + 2)` (the triangle inequality
:math:`I_x \le I_y + I_z`), so :math:`ab < 1`: Theorem 1's "for ab large enough", an asymptotic
statement, says by itself nothing about any real body (the explicit thresholds of
:mod:`paper_checks.claims_thresholds`, T(b) <= 3/10, cover the real bodies with ab >= T(b)).
The certified atlas (:mod:`riemann_tre.sweep.verdicts`, ``riemann-tre atlas verdicts``) cuts
the domain, in the normalised coordinates :math:`x = a/(1 + a)`,
:math:`y = b(a + 2)` (the unit square), into cells with exact corners and gives each a verdict
with a certificate that the independent checker (:mod:`riemann_tre.judge`) confirmed when the
cell was decided. This module **reads** that atlas (the folder ``RIEMANN_TRE_ATLAS_DIR``,
default ``atlas/``); it does not compute it, so ``riemann-tre check`` stays fast. For each
statement it

* binds every certificate to its cell: the file exists, its claim is the statement's, its
  region's :math:`(a, b)` box is exactly the box of the cell (which holds every body of the
  cell), and the checker confirms that the certificate states the claim on that region
  (statement, hash and charts; :func:`riemann_tre.judge.verify.check` with ``leaves=False``);
* re-judges a few certificates in full with the independent checker (all of them:
  ``riemann-tre verify FOLDER/STATEMENT/cells/*.json``);
* states the theorem for the proved cells, with the undecided part measured (its area and
  every undecided cell listed in the verdict's evidence) and, where the statement is false
  for real bodies, a certified counterexample body.

Without the folder a claim says "not computed" and how to compute it.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

from riemann_tre.claims import Verdict

from . import REGISTRY

claim = REGISTRY.claim

#: The environment variable naming the atlas folder (default ``atlas/``).
ATLAS_ENV = "RIEMANN_TRE_ATLAS_DIR"
RUN = ("riemann-tre atlas verdicts --statement {st} --store {folder} --workers 1 "
       "(add --out map.png for the verdict map)")


def atlas_dir() -> Path:
    """The atlas folder: ``$RIEMANN_TRE_ATLAS_DIR`` or ``atlas/``."""
    return Path(os.environ.get(ATLAS_ENV, "atlas"))


def _q(x: Fraction) -> str:
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def _domain_words(cfg: dict[str, Any]) -> str:
    e = Fraction(cfg["edge_min"])
    a_min, a_max = e / (1 - e), (1 - e) / e
    return (f"every rigid body with {float(a_min):.4g} <= a <= {float(a_max):.4g} (a/(1 + a) in "
            f"[{_q(e)}, {_q(1 - e)}]) and {_q(e)} <= b (a + 2) <= 1 (i.e. ({_q(e)})/(a + 2) <= b "
            "<= 1/(a + 2))")


def atlas_verdict(statement: str, theorem: str, *, corrected: str | None = None,
                  folder: Path | None = None, assumptions: tuple[str, ...] = ()) -> Verdict:
    """The verdict of one statement of the atlas (see the module docstring)."""
    from riemann_tre.sweep.verdicts import STATEMENTS, bind, load_index, rejudge, summary

    folder = folder if folder is not None else atlas_dir()
    st = STATEMENTS[statement]
    index = load_index(folder, statement)
    if index is None:
        return Verdict("undecided",
                       computed=f"not computed; run {RUN.format(st=statement, folder=folder)}",
                       tolerance="certified atlas (riemann_tre.sweep.verdicts)",
                       details=f"No atlas of {statement} in {folder} ({ATLAS_ENV}).")
    sm = summary(index)
    problems, n_bound = bind(folder, index, statement)
    judged = rejudge(folder, index, statement)
    bad = [k for k, code in judged if code != 0]
    if problems or bad:
        return Verdict("undecided", computed=f"the atlas in {folder} does not stand: "
                       + "; ".join(problems[:3] + [f"cell {k}: the checker refuses it"
                                                   for k in bad]),
                       tolerance="certificate check")
    cfg = index["config"]
    und = [r for r in index["cells"] if r["verdict"] == "undecided"]
    und_inner = [r for r in und if not str(r.get("reason", "")).startswith("edge")]
    listed = [{"cell": {"x": r["x"], "y": r["y"]}, "a": r.get("a"), "b": r.get("b"),
               "reason": r.get("reason", "")} for r in und]
    fails = [r for r in index["cells"] if r["verdict"] == "fails"]
    area = sm["area"]
    measured = (f"proved on {sm['count']['proved']} cells ({100 * area['proved']:.3f} % of the "
                f"normalised domain), fails on {sm['count']['fails']} cells "
                f"({100 * area['fails']:.3f} %), undecided on {sm['count']['undecided']} cells "
                f"({100 * area['undecided']:.3f} %: {100 * sm['undecided_edge_area']:.3f} % in "
                f"the edge strips a -> 0, b -> 0, a -> infinity, {len(und_inner)} cells inside)")
    evidence: dict[str, Any] = {"summary": sm, "undecided_cells": listed,
                                "certificates_bound": n_bound, "rejudged": judged,
                                "folder": str(folder / statement)}
    common: dict[str, Any] = dict(
        tolerance="certified: each cell's certificate (Arb branch and bound on the cell's exact "
                  "(a, b) box) confirmed by the independent checker when decided; here bound to "
                  f"its cell ({n_bound} certificates) and {len(judged)} re-judged in full",
        region={"x = a/(1+a)": ["0", "1"], "y = b(a+2)": ["0", "1"], "c": st.c_range},
        leaves=sm["leaves"], certificate=str(folder / statement / "index.json"),
        evidence=evidence)
    words = _domain_words(cfg)
    # the theorem's rectangle [e, 1 - e] x [e, 1] minus every undecided cell that reaches into
    # it: the inner ones and the edge cells wider than e (not halved further for want of a
    # proof in the strip next to them)
    e = Fraction(cfg["edge_min"])
    und_in = [r for r in und if min(Fraction(r["x"][1]), 1 - e) > max(Fraction(r["x"][0]), e)
              and Fraction(r["y"][1]) > max(Fraction(r["y"][0]), e)]
    evidence["undecided_in_the_theorem's_range"] = [r["key"] for r in und_in]
    except_txt = (f", except the {len(und_in)} undecided cells listed "
                  f"({len(und_in) - len(und_inner)} of them edge cells wider than {_q(e)})"
                  if und_in else "")
    if fails:
        f0 = fails[0]
        pt = f0.get("point", {})
        where = ", ".join(f"{k} = {v}" for k, v in pt.items())
        evidence["counterexamples"] = [{"cell": r["key"], "point": r.get("point"),
                                        "physical": r.get("physical")} for r in fails]
        return Verdict("fails", computed=f"{measured}. First certified counterexample: the body "
                                         f"{where} (cell {f0['key']}, a real body of it)",
                       details=f"{theorem} For every real body: false. {st.says}.",
                       corrected=(corrected or f"{st.says} holds for the bodies of the "
                                  f"{sm['count']['proved']} proved cells") + ".", **common)
    via = [r for r in index["cells"] if r.get("via")]
    if via:  # lemma RB is machine-checked (tests/test_lemma_rb.py): no assumption to name
        measured += (f"; {len(via)} of the proved cells through the boundary: {via[0]['via']} "
                     "(lemma RB, machine-checked by sympy: docs/realbodies.md)")
    if sm["count"]["proved"] == 0:
        return Verdict("undecided", computed=measured, **common)
    scope = (f"{words}{except_txt}: {100 * area['proved']:.3f} % of the normalised real-body "
             f"domain proved, {100 * area['undecided']:.3f} % undecided (listed)")
    return Verdict("proved", computed=measured,
                   details=f"Theorem (certified atlas). For {words}{except_txt}, and every c "
                           f"with {st.c_range}: {st.says}. {theorem}",
                   scope=scope, assumptions=assumptions, **common)


@claim("real.tre_exists", "Theorem 1, Proposition 1 (every real body)",
       "For every real body (0 < b <= 1/(a + 2)) and every c with |c| <= b exp(-2 pi sqrt(ab) "
       "- m): eps_S exists, is unique and exceeds arcsin sqrt|c/b|.")
def tre_exists(dps: int) -> Verdict:
    return atlas_verdict("thm1_lower", "Existence: F(|c/b|) > 2 pi on every cell, and F decreases "
                         "strictly from there to F(1) = 0 (F' = -omega < 0, Eq. 3), so "
                         "Delta phi(eps) = F(sin^2 eps) = 2 pi has exactly one solution eps_S, "
                         "and eps_S > arcsin sqrt|c/b|.")


@claim("real.tre_upper_corrected", "Proposition 1; Theorem 1 corrected (every real body)",
       "For every real body and every |c| <= b exp(-2 pi sqrt(ab) - m): eps_S < arcsin min(1, "
       "exp(-pi sqrt(ab) + m/2)).")
def tre_upper_corrected(dps: int) -> Verdict:
    v = atlas_verdict("thm1_upper_corrected", "With real.tre_exists: eps_S lies in [L, U], "
                      "L = arcsin sqrt|c/b|, U = arcsin min(1, exp(-pi sqrt(ab) + m/2)); U = "
                      "pi/2 (no information) wherever ab <= (m/(2 pi))^2 = 0.381.")
    return _with_ratios(v)


@claim("real.tre_upper_printed", "Theorem 1, Eq. (4) as printed (every real body)",
       "For every real body and every |c| < b exp(-2 pi sqrt(ab) - m): eps_S < arcsin exp(-pi "
       "sqrt(ab) - m/2).")
def tre_upper_printed(dps: int) -> Verdict:
    return atlas_verdict("thm1_upper", "The printed upper bound.",
                         corrected="eps_S < arcsin min(1, exp(-pi sqrt(ab) + m/2)) (the sign of "
                                   "m/2 corrected: real.tre_upper_corrected)")


@claim("real.h_bound", "Sup. Sec. III, Eq. (5) (every real body)",
       "For every real body, every |c| <= b exp(-2 pi sqrt(ab) - m) and every u in ]|c/b|, 1/2]: "
       "|h_{a,b,c}(u)| <= M(1/2) = 3.879.")
def h_bound_all(dps: int) -> Verdict:
    return atlas_verdict("h_bound", "The bound of Sup. Sec. III with u0 = 1/2, for real bodies "
                         "(the supplement proves it only 'for ab large enough'). Near a -> 0 "
                         "it cannot hold: sup |h| >= ln(1 + eta) + 2b arctan(sqrt eta)/sqrt eta "
                         "- 4 ln 2 + 2 ln(1 + sqrt 2), eta = b/a (lemma A0, docs/realbodies.md), "
                         "which exceeds M(1/2) once ln(1 + eta) + 2b arctan(sqrt eta)/sqrt eta "
                         "> 4.889 (eta >~ 115 to 132).",
                         corrected="|h_{a,b,c}(u)| <= M(1/2) holds for the bodies of the proved "
                                   "cells (atlas/h_bound/index.json); it fails near a -> 0, "
                                   "where eta = b/a is large (lemma A0)")


@claim("real.f_u0", "Proposition 1, existence: f(u0) < u0 (every real body)",
       "For every real body and every |c| <= b exp(-2 pi sqrt(ab) - m): F(1/2) < 2 pi, i.e. "
       "u_S < u0 = 1/2 (the solution lies in Proposition 1's interval ]|c/b|, u0[).")
def f_u0_all(dps: int) -> Verdict:
    return atlas_verdict("f_u0", "Proposition 1 places u_S in ]|c/b|, u0[ 'for ab large "
                         "enough'.", corrected="u_S lies in ]|c/b|, 1[ for every real body "
                         "(real.tre_exists); below u0 = 1/2 only on the proved cells")


@claim("real.dzh_h_bound", "Sup. Sec. IV, Eq. (6) (every real body)",
       "For every real body and every 0 < c <= 1/10: |h(c)| <= 2 ln 2, h(c) = sqrt(ab) Delta "
       "phi(c) - 2 ln((sqrt b + sqrt(b + c))/sqrt c).")
def dzh_all(dps: int) -> Verdict:
    return atlas_verdict("dzh_h_bound", "The Dzhanibekov bound, proved in the supplement 'for "
                         "ab large enough'.", corrected=_dzh_corrected(atlas_dir()))


def _dzh_corrected(folder: Path) -> str | None:
    """Where the Dzhanibekov bound holds, read from the folder: the smallest ``X`` such that
    every cell at ``x >= X`` (besides the edge strips) is proved; ``None`` without one."""
    from riemann_tre.sweep.verdicts import load_index

    index = load_index(folder, "dzh_h_bound")
    if index is None:
        return None
    cells = index["cells"]
    bad = [Fraction(r["x"][1]) for r in cells if r["verdict"] != "proved"
           and not str(r.get("reason", "")).startswith("edge")]
    if not bad:
        return None
    X = max(bad)
    a_X = X / (1 - X)
    below = sum(1 for r in cells if r["verdict"] == "proved" and Fraction(r["x"][1]) <= X)
    return (f"|h(c)| <= 2 ln 2 for 0 < c <= 1/10 holds for every body of the atlas's range "
            f"({_domain_words(index['config'])}) with a >= {_q(a_X)} = {float(a_X):.4g} "
            f"(x = a/(1 + a) >= {_q(X)}), and on {below} proved cells below it; every failing "
            f"cell lies in a <= {_q(a_X)}")


def _ab_of(r: dict[str, Any], corner: int) -> Fraction:
    """ab = x y/(2 - x) at the lower (0) or upper (1) corner of a cell (increasing in x, y)."""
    x, y = Fraction(r["x"][corner]), Fraction(r["y"][corner])
    return x * y / (2 - x)


def _ab_boundary(v: Verdict, statement: str, folder: Path | None = None) -> Verdict:
    """Where the proved / fails boundary lies in ab (the printed bound 0.0787 and lemma L4's
    (C*/2 pi)^2 = 0.17416 for comparison): the largest ab of a certified counterexample body,
    the smallest ab of a proved cell (not a vacuous one), the ab range of the undecided cells
    inside the domain."""
    from riemann_tre.sweep.verdicts import load_index

    index = load_index(folder if folder is not None else atlas_dir(), statement)
    if index is None:
        return v
    cells = index["cells"]
    cex = [Fraction(r["point"]["a"]) * Fraction(r["point"]["b"]) for r in cells
           if r["verdict"] == "fails" and r.get("point")]
    low = Fraction(1, 10**9) if statement == "monster_no_below" else Fraction(
        "0.0787")  # a proved cell of the printed condition below its bound is vacuous
    proved = [_ab_of(r, 0) for r in cells if r["verdict"] == "proved" and _ab_of(r, 1) > low]
    und = [r for r in cells if r["verdict"] == "undecided"
           and not str(r.get("reason", "")).startswith("edge")]
    parts = []
    if cex:
        parts.append(f"the largest ab of a certified counterexample body: {float(max(cex)):.5f}")
    if proved:
        parts.append(f"the smallest ab of a body of a proved cell: {float(min(proved)):.5f}")
    if und:
        parts.append(f"undecided cells inside the domain span ab in "
                     f"[{float(min(_ab_of(r, 0) for r in und)):.4f}, "
                     f"{float(max(_ab_of(r, 1) for r in und)):.4f}]")
    if parts:
        import flint

        from riemann_tre.certify.flip import c_star
        from riemann_tre.core.precision import working_dps

        with working_dps(15):
            pi = flint.arb.pi()
            printed = float((((1 + flint.arb(2).sqrt()).log()) / pi) ** 2)
            l4 = float((c_star() / (2 * pi)) ** 2)
        v.computed = (f"{v.computed}. The boundary in ab = xy/(2 - x): " + "; ".join(parts)
                      + f" (the printed bound [ln(1 + sqrt 2)/pi]^2 = {printed:.5f}; lemma L4's "
                      f"(C*/2 pi)^2 = {l4:.5f}: no body with ab above it has a flip below "
                      "|c/b|)")
        v.evidence["ab_boundary"] = {"max_counterexample_ab": float(max(cex)) if cex else None,
                                     "min_proved_ab": float(min(proved)) if proved else None}
    return v


@claim("real.monster_no_below", "Main text, Monster flip (last sentence); Sup. Sec. V "
       "(every real body)",
       "For every real body and every c > 0 there is no Monster flip with u = sin^2 eps < |c/b| "
       "('MFE cannot be realized in the second region u < |beta|'), so every Monster flip has "
       "eps >= arcsin sqrt|c/b| > sqrt|c/b|.")
def monster_no_below_all(dps: int) -> Verdict:
    v = atlas_verdict("monster_no_below", "Each proved cell: sqrt(ab) F~(p) < 2 pi sqrt(ab) for "
                      "every p = c/b in (0, 1] and every body of the cell (the bodies of its "
                      "(a, b) box with y0 <= b (a + 2) <= y1; lemma L6 of "
                      "certify.flip, machine-checked; p = 1 covers c >= b), so F~(u) < 2 pi for "
                      "every u < |c/b|.",
                      corrected="for every rigid body of the proved cells (roughly: above the "
                                "ab boundary given; all of Table 1's bodies) and every c > 0, no "
                                "Monster flip has u = sin^2 eps < |c/b|, so every Monster flip "
                                "has eps >= arcsin sqrt|c/b| > sqrt|c/b| (and for c >= b there "
                                "is none at all); the same for every body with ab >= 0.17416 > "
                                "(C*/2 pi)^2 (cert.monster_below_universal, lemma L4). Below the "
                                "boundary some c > 0 gives a flip with u < |c/b| (certified "
                                "bodies; Sup. Sec. V's own Fig. 9)")
    return _ab_boundary(v, "monster_no_below")


@claim("real.monster_below_small_ab", "Sup. Sec. V, 'ab <= [ln(1 + sqrt 2)]^2/pi^2' "
       "(every real body)",
       "A Monster flip below |c/b| requires ab <= [ln(1 + sqrt 2)]^2/pi^2 = 0.0787: every real "
       "body with ab above it has no Monster flip with u < |c/b|, for any c > 0.")
def monster_below_small_ab_all(dps: int) -> Verdict:
    v = atlas_verdict("monster_below_small_ab", "The printed necessary condition, over real "
                      "bodies (vacuous on the cells whose bodies all have ab <= 0.0787).",
                      corrected="a flip below |c/b| requires ab < the boundary of "
                                "real.monster_no_below (certified cell by cell), and ab < "
                                "(C*/2 pi)^2 = 0.17415 for every body (lemma L4); the printed "
                                "0.0787 is where the approximation g = 1 puts it (Sup. Sec. V's "
                                "step 5 is valid for that approximation only)")
    return _ab_boundary(v, "monster_below_small_ab")


# ----------------------------------------------------------------------------------------
# How far the bounds of Theorem 1 are from eps_S (evidence: at sample points). The bounds are
# the paper's (the corrected upper bound), so they live here, not in the library.
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class TwistBounds:
    r"""At one body and one exact :math:`c`: Arb balls of :math:`\epsilon_S` (interval Newton,
    :func:`riemann_tre.certify.newton.newton_u_s`), of Theorem 1's lower bound
    :math:`L = \arcsin\sqrt{|c/b|}`, of the corrected upper bound
    :math:`U = \arcsin\min(1, e^{-\pi\sqrt{ab} + m/2})`, and of the ratios
    :math:`\epsilon_S/L` and :math:`U/\epsilon_S` (each ball contains its true value)."""

    a: Fraction
    b: Fraction
    c: Fraction
    eps_S: Any
    lower: Any
    upper: Any
    ratio_lower: Any
    ratio_upper: Any

    def text(self, key: str, dps: int = 15) -> tuple[str, str]:
        """The ball ``key`` printed by the decimal contract
        (:func:`riemann_tre.core.result.enclosing`): the decimal and an error bounding its
        distance to the true value."""
        import mpmath

        from riemann_tre.certify.boxes import to_fraction
        from riemann_tre.core.precision import working_dps
        from riemann_tre.core.result import enclosing

        x = getattr(self, key)
        lo, hi = to_fraction(x.lower()), to_fraction(x.upper())
        with working_dps(dps + 10):
            mid = mpmath.mpmathify((lo + hi) / 2)
            err = mpmath.mpmathify((hi - lo) / 2) + mpmath.mpf(10) ** (-(dps + 5)) * (
                1 + abs(mid))
            printed, e = enclosing(mid, err, dps)
        return str(printed), e


def twist_bounds(a: Any, b: Any, c: Any, *, dps: int = 20) -> TwistBounds:
    r""":class:`TwistBounds` at the exact body :math:`(a, b)` and :math:`c` (:math:`c \ne 0`,
    :math:`u_S` from interval Newton, certified unique since :math:`F` decreases).

    >>> t = twist_bounds("12.54", "0.06", "-1e-6")
    >>> bool(t.ratio_lower > 1) and bool(t.ratio_upper > 1)
    True
    """
    import flint

    from riemann_tre.certify.boxes import exact, frac
    from riemann_tre.certify.newton import newton_u_s
    from riemann_tre.core.precision import working_dps
    from riemann_tre.sweep.verdicts import U0

    A, B, C = frac(a), frac(b), frac(c)
    enc = newton_u_s(A, B, C, dps=dps)
    with working_dps(dps):
        arb = flint.arb
        u = exact(enc.lo).union(exact(enc.hi))
        eps = u.sqrt().asin()
        low = abs(exact(C) / exact(B)).sqrt().asin()
        m = 2 * (1 + arb(2).sqrt()).log() / (1 - exact(U0)).sqrt() + 2 * arb(2).log()
        e = (-arb.pi() * (exact(A) * exact(B)).sqrt() + m / 2).exp()
        if e > 1:
            up = arb(1).asin()
        elif e < 1:
            up = e.asin()
        else:  # the ball of e reaches 1: U lies between arcsin of its lower end and pi/2
            up = arb(e.lower()).asin().union(arb(1).asin())
        return TwistBounds(A, B, C, eps, low, up, eps / low, up / eps)


#: The sample of ``_with_ratios``: Table 1's bodies (printed a, b) at c = s c_T.
RATIO_S = ("-99/100", "-1/10", "1/10", "99/100")


def _with_ratios(v: Verdict) -> Verdict:
    """Add how far the bounds are from eps_S at Table 1's bodies (evidence: sample points,
    each ratio an Arb enclosure printed by the decimal contract)."""
    import math

    from riemann_tre.sweep.verdict_maps import table1_bodies

    rows: list[dict[str, Any]] = []
    lo, hi = math.inf, 0.0
    m = 2 * math.log(1 + math.sqrt(2)) / math.sqrt(1 / 2) + 2 * math.log(2)
    for name, a, b in table1_bodies():
        cT = float(b) * math.exp(-2 * math.pi * math.sqrt(float(a * b)) - m)
        for s in RATIO_S:
            c = Fraction(float(Fraction(s)) * cT)  # an exact binary rational with |c| < c_T
            t = twist_bounds(a, b, c)
            e, ee = t.text("eps_S", 12)
            rl, rle = t.text("ratio_lower", 8)
            ru, rue = t.text("ratio_upper", 8)
            rows.append({"body": name, "a": _q(a), "b": _q(b), "s = c/c_T": s, "c": float(c),
                         "eps_S": [e, ee], "eps_S/L": [rl, rle], "U/eps_S": [ru, rue]})
            lo, hi = min(lo, float(rl)), max(hi, float(ru))
    v.evidence["bound_ratios"] = rows
    v.computed = (f"{v.computed}. How far the bounds are (evidence at {len(rows)} sample points, "
                  f"Table 1's bodies, c = s c_T, s in {{{', '.join(RATIO_S)}}}): eps_S/L from "
                  f"{lo:.3g}, U/eps_S up to {hi:.3g} (each an Arb enclosure, in the evidence)")
    return v


__all__ = ["ATLAS_ENV", "atlas_dir", "atlas_verdict"]

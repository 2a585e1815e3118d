"""One parametrised test over the claims registry: every claim runs, and its verdict is pinned,
so that a change of verdict (a fix, a regression, a new finding) is noticed and explained."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from paper_checks import REGISTRY
from riemann_tre.claims import Verdict

# The verdicts as computed (not as hoped): a failing claim is a statement of the paper that the
# numbers contradict; its Verdict carries the evidence and the corrected statement.
PINNED = {
    "table1.ab": "proved",
    "table1.skateboard_moments": "fails",
    "sup2.racket_parameters": "fails",
    "sup1.cuboid": "proved",
    "eq1.euler": "proved",
    "sup2.c_range": "proved",
    "captions.wingnut_b": "evidence",
    "eq3.change_of_variables": "proved",
    "main.residue": "proved",
    "main.two_branch_antiderivative": "proved",
    "main.two_branch_identity": "proved",
    "main.dx_over_x_period": "proved",
    "main.picard_lefschetz_u_loop": "proved",
    "main.delta_tilde_zero": "proved",
    "sup3.lemma": "fails",
    "main.period_limit": "proved",
    "ext.picard_lefschetz_c_loop": "proved",
    "main.m_value": "proved",
    "thm1.existence_uniqueness": "proved",
    "thm1.lower_bound": "proved",
    "thm1.upper_bound": "fails",
    "prop1.bounds": "proved",
    "prop1.fixed_point_inequality": "proved",
    "prop1.proof_hprime_le_minus_half": "fails",
    "prop1.uniqueness": "proved",
    "thm1.limit": "proved",
    "main.twist_defect_asymptotic": "undecided",
    "fig2.saddles_pi_apart": "proved",
    "sup6.symmetry_not_restrictive": "proved",
    "thm1.general_u0": "proved",
    "fig8.decrease": "proved",
    "fig8.eps0": "proved",
    "fig8.eps_above_eps0": "proved",
    "sup3.h2_majorant_integral": "proved",
    "sup3.h_prime_formula": "proved",
    "sup3.t_function": "proved",
    "sup3.r_equivalence": "fails",
    "sup3.h1_intermediate_bound": "fails",
    "sup3.h_bound_M": "proved",
    "sup3.h2_bound": "proved",
    "sup3.h1_bound": "proved",
    "sup3.h1_proof_step": "fails",
    "sup3.h2_majorant": "proved",
    "sup4.g_closed_form": "proved",
    "eq6.dzhanibekov_form": "proved",
    "sup4.h_bound": "proved",
    "sup4.h_definition": "fails",
    "sup6.dzhanibekov_approximation": "undecided",
    "eq7.monster_integral": "proved",
    "sup5.two_branch_integral": "proved",
    "sup5.ab_bound_value": "proved",
    "sup5.region_below_needs_small_ab": "fails",
    "main.monster_no_region_below": "fails",
    "sup5.eps_approx_below": "undecided",
    "sup5.eps_approx_above": "fails",
    "main.skateboard_30_degrees": "undecided",
    "main.skateboard_c_max": "undecided",
    "main.monster_eps_ge_sqrt_beta": "proved",
    "fig9.ab": "proved",
    "captions.fig10_b": "undecided",
    # certified (riemann_tre.certify): proofs on whole regions, certified counterexamples
    "ext.h_sup_racket": "proved",
    "cert.prop1_hprime_le_r": "fails",
    "cert.prop1_hprime_nonpos_sqrt": "fails",
    "cert.prop1_existence": "proved",
    "cert.prop1_um_unique": "proved",
    "cert.prop1_hprime_um_bounds": "proved",
    "cert.prop1_um_near_beta": "undecided",
    "cert.prop1_cpos_equivalent": "fails",
    "cert.prop1_g_um_positive": "proved",
    # certified Monster flip, Figs. 7 and 8, Dzhanibekov solutions (claims_certified_flip)
    "cert.sup5_htilde_bound": "proved",
    "cert.monster_below_universal": "proved",
    "cert.monster_no_below_skateboard": "proved",
    "cert.monster_flip_solutions": "proved",
    "cert.dzhanibekov_turns": "proved",
    "fig7.monster_band": "undecided",
    "sup5.eq_M": "fails",
    # "for ab large enough" for every b (issue 22.1), read from atlas/thresholds/
    "thr.sup3.h_bound_M": "proved",
    "thr.prop1.fixed_point_inequality": "proved",
    "thr.sup3.h1_bound": "proved",
    "thr.sup3.h2_bound": "proved",
    "thr.thm1.existence_uniqueness": "proved",
    "thr.thm1.lower_bound": "proved",
    "thr.prop1.bounds": "proved",
    # the real-body atlas (issue 22.2), read from atlas/STATEMENT/
    "real.tre_exists": "proved",
    "real.tre_upper_corrected": "proved",
    "real.tre_upper_printed": "fails",
    "real.h_bound": "fails",  # near a -> 0, b/a large (lemma A0, docs/realbodies.md)
    "real.f_u0": "fails",
    "real.dzh_h_bound": "fails",
    "real.monster_no_below": "fails",
    "real.monster_below_small_ab": "fails",
}


#: The proved claims whose proof covers part of the statement's domain (listed bodies,
#: ladders of ab, a range of b), and those that rest on a hand-proved lemma (docs/certify.md).
SCOPED = {"thm1.existence_uniqueness", "thm1.lower_bound", "prop1.bounds",
          "prop1.fixed_point_inequality", "thm1.limit", "thm1.general_u0", "sup3.h_bound_M",
          "sup3.h2_bound", "sup3.h1_bound", "sup3.h2_majorant", "eq6.dzhanibekov_form",
          "sup4.h_bound", "sup6.symmetry_not_restrictive", "cert.monster_flip_solutions",
          "cert.dzhanibekov_turns", "thr.sup3.h_bound_M", "thr.prop1.fixed_point_inequality",
          "thr.sup3.h1_bound", "thr.sup3.h2_bound", "thr.thm1.existence_uniqueness",
          "thr.thm1.lower_bound", "thr.prop1.bounds", "real.tre_exists",
          "real.tre_upper_corrected"}
ASSUMING: dict[str, tuple[str, ...]] = {}  # every lemma is machine-checked (L6 replaced L3)
CERT_DIR = "RIEMANN_TRE_CERT_DIR"
ATLAS_DIR = "RIEMANN_TRE_ATLAS_DIR"


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """The whole report at 30 digits, its certificates written to a fresh folder
    (``report.cert_dir``), as ``riemann-tre check --certify DIR`` does."""
    folder = tmp_path_factory.mktemp("certificates")
    # the computed atlas of the repository (the thr.* and real.* claims read it), wherever
    # pytest runs from
    os.environ.setdefault(ATLAS_DIR, str(Path(__file__).resolve().parents[1] / "atlas"))
    old = os.environ.get(CERT_DIR)
    os.environ[CERT_DIR] = str(folder)
    try:
        rep = REGISTRY.run(30)
    finally:
        if old is None:
            del os.environ[CERT_DIR]
        else:
            os.environ[CERT_DIR] = old
    rep.cert_dir = folder  # type: ignore[attr-defined]
    return rep


def test_scopes_and_assumptions_are_pinned(report):
    proved = {r.claim.id: r.verdict for r in report.results if r.status == "proved"}
    assert {k for k, v in proved.items() if v.scope} == SCOPED
    assert {k: v.assumptions for k, v in proved.items() if v.assumptions} == ASSUMING
    counts = report.proof_counts()
    assert counts == {"full": len(proved) - len(SCOPED | set(ASSUMING)), "scoped": len(SCOPED),
                      "assuming": len(ASSUMING)}
    assert "[scope: " in proved["sup4.h_bound"].label
    for k, lemmas in ASSUMING.items():
        assert proved[k].label.startswith("proved, assuming " + ", ".join(lemmas))


# A prover module set to None in sys.modules cannot be imported: the checker must not need it.
_NO_PROVER = ("import sys\n"
              "for m in ('boxes', 'tail', 'inequalities', 'steps', 'flip', 'um', 'bnb', "
              "'krawczyk', 'checker', 'api', 'certificate'):\n"
              "    sys.modules['riemann_tre.certify.' + m] = None\n"
              "from riemann_tre.cli.main import main\n")


def test_every_certificate_of_the_report_stands_with_the_prover_unimportable(report):
    files = sorted(report.cert_dir.glob("*.json"))
    assert len(files) >= 50
    code = _NO_PROVER + f"sys.exit(main(['verify', {str(report.cert_dir)!r}]))\n"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert f"{len(files)} of {len(files)} certificates stand" in r.stdout
    assert r.stdout.count("registered as: ") == len(files)
    assert "is not a registered certificate" not in r.stdout


def test_the_registered_certificates_are_the_reports(report):
    """paper_checks/certificates.json is exactly what the report writes (regenerate it with
    ``python -m paper_checks.registered DIR`` after a region changes)."""
    from paper_checks.registered import certificates, entry

    written = {}
    for f in report.cert_dir.glob("*.json"):
        d = json.loads(f.read_text())
        written[d["name"]] = entry(d)
    assert written == certificates()


def test_an_edited_certificate_of_the_report_is_refused(report, tmp_path):
    from riemann_tre.cli.verify import verify_report

    d = json.loads((report.cert_dir / "h_bound_racket.cert.json").read_text())
    d["region"]["a"] = ["13", "13"]
    (tmp_path / "edited.json").write_text(json.dumps(d))
    assert verify_report([str(tmp_path / "edited.json")])[2] == 2
    d = json.loads((report.cert_dir / "h_bound_racket.cert.json").read_text())
    d["statement"] = d["statement"].replace("<= M(u0)", "<= M(u0)/2")
    (tmp_path / "edited.json").write_text(json.dumps(d))
    assert verify_report([str(tmp_path / "edited.json")])[2] == 2


def test_every_claim_is_pinned():
    assert set(REGISTRY.ids()) == set(PINNED)


@pytest.mark.parametrize("claim_id", list(PINNED))
def test_claim_verdict_is_pinned(report, claim_id):
    (res,) = [r for r in report.results if r.claim.id == claim_id]
    assert res.verdict is not None, res.error
    assert isinstance(res.verdict, Verdict)
    assert res.status == PINNED[claim_id], res.verdict.computed
    if res.status == "fails":
        assert res.verdict.computed, "a failing claim must show its numbers"
    assert res.verdict.tolerance, "every claim states its tolerance"


def test_report_json_schema(report):
    data = json.loads(json.dumps(report.to_json()))
    assert data["dps"] == 30
    keys = {"id", "section", "statement", "verdict", "printed", "computed", "digits", "details"}
    for c in data["claims"]:
        assert keys <= set(c)
        assert c["verdict"] in ("proved", "evidence", "fails", "undecided")
        assert c["level"] in ("proved", "fails", "evidence", "undecided")
        if c["verdict"] == "proved":  # certified (leaves, certificate) or exact symbolic
            assert c["region"] and "leaves" in c and "certificate" in c
            assert c["leaves"] is not None or c["tolerance"].startswith("exact")
    md = report.to_markdown()
    assert "# Verification report" in md and "thm1.upper_bound" in md


def test_crash_is_reported_not_raised():
    from riemann_tre.claims import Registry

    reg = Registry()

    @reg.claim("x.boom", "nowhere", "a check that crashes")
    def boom(dps: int) -> Verdict:
        raise RuntimeError("boom")

    rep = reg.run(15)
    assert rep.crashed and rep.results[0].status == "crashed"
    assert "RuntimeError: boom" in (rep.results[0].error or "")
    with pytest.raises(ValueError, match="verdict must be"):
        Verdict("maybe")


def test_progress_goes_through_tqdm_on_stderr(capsys, monkeypatch):
    # The bar is tqdm.auto's (terminal and Jupyter alike), on stderr, never on stdout.
    import tqdm.auto

    from riemann_tre.claims import Registry

    reg = Registry()
    for i in range(3):
        reg.claim(f"x.c{i}", "nowhere", "a claim that holds")(lambda dps: Verdict("evidence"))
    made = []
    real = tqdm.auto.tqdm

    def spy(*args, **kw):
        bar = real(*args, **kw)
        made.append(kw)
        return bar

    monkeypatch.setattr(tqdm.auto, "tqdm", spy)
    rep = reg.run(15, progress=True)
    assert [r.status for r in rep.results] == ["evidence"] * 3
    assert made and made[0]["disable"] is False and made[0]["file"] is __import__("sys").stderr
    out = capsys.readouterr()
    assert out.out == "" and "claims:" in out.err and "/3 " in out.err
    reg.run(15, progress=False)
    assert capsys.readouterr().err == ""


def test_importing_the_package_does_not_load_the_claims():
    # paper_checks/__init__ builds REGISTRY on first use: the CLI plug-ins stay cheap.
    import subprocess
    import sys

    code = ("import sys, paper_checks.cli, paper_checks.printed; "
            "print(any(m.startswith('paper_checks.claims_') for m in sys.modules), "
            "'sympy' in sys.modules); from paper_checks import REGISTRY; print(len(REGISTRY))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    first, second = r.stdout.split("\n")[:2]
    assert first == "False False" and int(second) == len(PINNED)


def test_verdict_levels_and_synonym():
    assert Verdict("evidence").level == "evidence"
    assert Verdict("proved", region={"a": ["1", "2"]}, leaves=3).level == "proved"


def test_eq7_bound_is_the_closed_form_rounded_up():
    """eq6.dzhanibekov_form's bound per body, 2 ln 2 + sup |2 ln(sqrt b + sqrt(b + c))| over
    c in [0, 1/10], against the closed form (the function increases in c: its sup of |.| is at
    an end point), and above |h_6| = |sqrt(ab) Delta phi + ln c| at sample c."""
    import re

    import mpmath

    from paper_checks.claims_certified import eq7_bounded
    from riemann_tre import Parameters
    from riemann_tre.effects.dzhanibekov import flip_precession

    ok, rows, _ = eq7_bounded()
    assert ok
    for row in rows:
        a, b, k = re.match(r"\(([\d.]+), ([\d.]+)\): .*<= ([\d.]+)$", row).groups()
        with mpmath.workdps(30):
            bm = mpmath.mpf(b)
            ends = [2 * mpmath.log(mpmath.sqrt(bm) + mpmath.sqrt(bm + c)) for c in (0, 0.1)]
            ref = 2 * mpmath.log(2) + max(abs(e) for e in ends)
        assert ref <= mpmath.mpf(k) < ref + mpmath.mpf("2e-6"), (row, ref)
        for c in ("1e-3", "1e-9"):
            p = Parameters(a, b, c)
            with mpmath.workdps(30):
                h7 = p.sqrt_ab * flip_precession(p, dps=20).value + mpmath.log(p.c)
            assert abs(h7) < mpmath.mpf(k)


def test_half_turn_from_every_initial_angle_at_the_krawczyk_c():
    """sup6.symmetry_not_restrictive's proof: at the certified c* (Delta phi(c*) = 2 pi) the
    initial rate 1/f(psi0) turns psi by pi in Delta phi = 2 pi from any psi0; the double-
    precision twist map (an ODE route, independent of the integral) agrees."""
    import numpy as np

    from riemann_tre.certify.krawczyk import krawczyk
    from riemann_tre.mechanics.twist_map import twist_grid

    a, b = 12.54, 0.06
    c = float(krawczyk("dzhanibekov", {"a": "12.54", "b": "0.06", "N": 1}).ball.mid())
    psi0 = np.array([-1.4, -0.7, 0.0, 0.3, 1.2])
    cos2 = np.cos(psi0) ** 2
    v0 = np.sqrt((a + b * cos2) * (c + b * cos2)) / (1 - b * cos2)  # 1/f(psi0), Eq. (1)
    assert np.allclose(np.abs(twist_grid(a, b, psi0, v0)), np.pi, atol=1e-6)


def _texts(x):
    """Every string of a verdict's field (evidence is nested dicts and lists)."""
    if isinstance(x, str):
        yield x
    elif isinstance(x, dict):
        for v in x.values():
            yield from _texts(v)
    elif isinstance(x, list | tuple):
        for v in x:
            yield from _texts(v)


def test_the_reports_numbers_show_only_the_digits_their_errors_support(report):
    """Issue 20, the decimal contract in the report: every ``v +/- e`` of every claim's texts
    and every ``{value, error}`` of its evidence has no more digits than ``e`` supports
    (tests/test_report_numbers.py checks the values of the cheap claims against independent
    evaluations), and no number is printed in Arb's ``[m +/- r]`` form, which shows digits of
    the midpoint that the radius does not support."""
    import re

    from test_report_numbers import NUM, check_digits, numbers

    seen = 0
    for r in report.results:
        v = r.verdict
        if v is None:
            continue
        texts = [t for f in (v.printed, v.computed, v.details, v.corrected, v.tolerance)
                 for t in _texts(f)]
        for t in texts:
            assert not re.search(rf"\[{NUM} \+/- {NUM}\]", t), (r.claim.id, t[:300])
            for val, err in numbers(t):
                check_digits(val, err)
                seen += 1
        for d in _dicts(v.evidence):
            check_digits(d["value"], d["error"])
            seen += 1
    assert seen >= 200, seen


def _dicts(x):
    """The ``{"value", "error"}`` dicts nested in ``x``."""
    if isinstance(x, dict):
        if set(x) == {"value", "error"} and isinstance(x["value"], str):
            yield x
        else:
            for v in x.values():
                yield from _dicts(v)
    elif isinstance(x, list | tuple):
        for v in x:
            yield from _dicts(v)

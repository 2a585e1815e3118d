"""PARI/GP reference values for the h-function tests (writes pari_reference.json here).

Run:  python tests/reference/generate_pari_reference.py      (needs cypari2; about a minute)

Everything is computed by the GP code of tre_pari.gp at 60 digits: h = sqrt(ab) F + ln u with
F by ``intnum`` (endpoint markers [x, -1/2], graded grid), h1 and h2 by ``intnum`` of their
integrands (Sup. Sec. III), and each supremum over the interval ]|beta|, u0[ (ends taken as
limits) by its own locator: the candidates are the ends and the zeros of the closed-form
derivative (h' = 1/u - sqrt(ab) (1 - bu)/(b sqrt(P(u))), h1' = -d g, h2' = -(g - 1)/u),
found as sign changes on a fine grid and refined with ``solve`` (for the sup of h' itself,
the zeros of its ``derivnum``). Nothing here calls
riemann_tre's integrals, Carlson functions or scans.

Only the *inputs* come from riemann_tre: the family c(ab) = -b e^(-2 pi sqrt(ab) - m)/10 of
Theorem 1 is ``theorem_c``'s exact Fraction (the binary value of a 40-digit evaluation), which
is recorded as "p/q" so the tests can check that they use the same c.
"""

from __future__ import annotations

import json
import time
from fractions import Fraction
from pathlib import Path

import cypari2

HERE = Path(__file__).parent
DIGITS = 60
GRID = 400


def _q(x) -> str:
    f = Fraction(x)
    return f"{f.numerator}/{f.denominator}"


def main() -> None:
    from riemann_tre.hfunction.h import theorem_c  # the inputs only (see the docstring)

    pari = cypari2.Pari()
    pari.allocatemem(2 * 10**8, silent=True)
    pari(f"default(realprecision, {DIGITS})")
    pari(f'read("{(HERE / "tre_pari.gp").as_posix()}")')

    def sup(which: str, a, b, c, u0="1/2") -> dict:
        s, v, at, kind = pari(f'tre_sup("{which}", {_q(a)}, {_q(b)}, {_q(c)}, {_q(u0)}, {GRID})')
        return {"which": which, "sup": str(s), "signed": str(v), "at": str(at),
                "where": ["lower end", "interior", "upper end"][int(kind)]}

    def case(name: str, a, b, c, whiches, u0="1/2") -> dict:
        return {"name": name, "a": _q(a), "b": _q(b), "c": _q(c), "u0": _q(u0),
                "sups": {w: sup(w, a, b, c, u0) for w in whiches}}

    t0 = time.time()
    cases = []
    a_r, b_r = Fraction("12.54"), Fraction("0.06")
    c_thm = theorem_c("0.06")(a_r * b_r)
    cases.append(case("racket_theorem_c", a_r, b_r, c_thm, ("h", "h1", "h2")))
    cases.append(case("racket_minus_theorem_c", a_r, b_r, -c_thm, ("h", "h1", "h2")))
    half = Fraction(1, 2)
    for ab in ("0.5", "5", "50", "1000"):
        abq = Fraction(ab)
        cases.append(case(f"b_half_theorem_c_ab{ab}", abq / half, half,
                          theorem_c("0.5")(ab), ("h",)))
        cases.append(case(f"b_half_separatrix_ab{ab}", abq / half, half, 0, ("h2",)))
    for ab in ("0.002", "0.005"):
        b9 = Fraction("0.9")
        cases.append(case(f"b_0.9_theorem_c_ab{ab}", Fraction(ab) / b9, b9,
                          theorem_c("0.9")(ab), ("h",)))
    # sup of h'(u) (closed form, signed) for the racket at c = -1e-8 over ]beta, 1/2]
    a, b, c = a_r, b_r, Fraction("-1e-8")
    m, at, kind = pari(f"tre_maxf(u -> tre_dh(\"h\", {_q(a)}, {_q(b)}, {_q(c)}, u), "
                       f"{_q(-c / b)}, 1/2, 0, {GRID})")
    cases.append({"name": "racket_h_prime_c-1e-8", "a": _q(a), "b": _q(b), "c": _q(c),
                  "u0": "1/2", "sups": {"h'": {"which": "h'", "sup": str(m), "signed": str(m),
                                               "at": str(at), "where": ["lower end", "interior",
                                                                        "upper end"][int(kind)]}}})
    out = {
        "generator": "tests/reference/generate_pari_reference.py (PARI/GP "
                     f"{pari.version()} through cypari2, tre_pari.gp)",
        "method": __doc__,
        "digits": DIGITS,
        "grid": GRID,
        "cases": cases,
        "run_time_seconds": round(time.time() - t0, 1),
    }
    (HERE / "pari_reference.json").write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()

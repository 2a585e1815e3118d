"""The decimal contract of issue 20 measured on a fresh hypothesis sample, writer by writer.

Every decimal the toolkit writes comes with an error that bounds its distance to the true
value, the rounding of the decimal included. This script draws inputs with hypothesis (both
signs of ``c``, the edges ``u -> 1``, ``u -> |beta|``, ``eps -> pi/2``, ``c -> -b``, ``c -> 0``,
``dps`` from 5 to 50), has each writer print its decimals and errors, and counts the printed
values outside their printed errors against a reference computed **by an independent route at
three times the digits** (``3 dps + 20``): Arb's rigorous ``acb.integral`` of the integrand
as the paper defines it, the quantities stated in :mod:`riemann_tre.judge.omega` (the
independent checker, which shares no code with the library's Carlson / AGM closed forms, root
finders or quadrature), roots by interval Newton on that integral, and the closed-form bounds
and approximations of ``paper_checks`` restated here in Arb. The reference is a ball; a
printed value is *outside* when ``|printed - mid| - rad > printed error`` (certainly outside),
*undecided* when the ball straddles the printed error (counted apart; with ``rad`` about
``10^(-3 dps)`` it does not happen in practice).

The writers (one *input* is one invocation of one writer on one point, or one point of a sweep
store):

* ``cli-json`` and ``cli-text``: ``riemann-tre F | dphi | twist | flip | monster | period``
  (``--cycle delta`` and ``basis``) ``| hbound``, ``--json`` and the text table; every
  printed value with its ``_error`` or ``error`` (twist's bounds, the approximations, hbound's
  closed forms and, where they sit at ``u = beta``, its maxima included);
* ``result-*``: the API's ``Result`` of ``Surface.F`` and ``Surface.delta_phi``, as ``str``,
  ``repr``, ``_repr_latex_`` and ``to_json``, and the table helpers of
  :mod:`riemann_tre.core.display` on it (``result_rows``, ``number``);
* ``html``: the notebook tables (``_repr_html_``) of ``Twist``, ``Flip``, ``MonsterFlip``,
  ``Period`` and ``PeriodBasis``: every ``v ± e`` and every row with its ``error`` row;
* ``sweep-text`` and ``sweep-value``: stores of ``eps_S``, ``u_S``, ``dphi``, ``dzh_dphi``,
  ``monster_eps``, ``h_margin`` and ``dzh_L`` (serial engine) on hypothesis grids (lists of
  decimals, linear axes of rationals ``p/q``, log axes, ``c_norm``), ``text`` with ``error``
  and the float64 ``value`` with ``value_error``, each at the point's stored exact
  coordinates (``NAME_exact``).

The residue, monodromy and body commands have no independent route here (the
residues and the u-loop are covered by ``tests/test_decimal_contract.py`` against the library
at ``dps + 20``). Printed numbers that come without an error (other than echoes of the input)
are counted too (``unpaired``).

Run from a clone of the repository, with the project installed (one process; about 10^4
inputs in 20-40 minutes of one core)::

    python benchmarks/decimal_contract_sample.py                    # 10^4 inputs, fresh seed
    python benchmarks/decimal_contract_sample.py --n 200 --seed 1   # a quick look

It prints the counts per writer and the first violations, and exits 1 when a printed value
lies outside its printed error. ``tests/test_decimal_contract.py`` runs
:func:`run` on 200 inputs.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import re
import sys
import tempfile
import time
from collections import Counter
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

import flint
from hypothesis import HealthCheck, given, seed, settings
from hypothesis import strategies as st

from riemann_tre.judge import omega
from riemann_tre.judge.verify import precision

arb, acb = flint.arb, flint.acb

#: The printed keys that need no error: echoes of the input, names, diagnostics.
NO_ERROR = {"a", "b", "c", "u", "u0", "eps", "radius", "dps", "agree_digits", "iterations",
            "quantity", "method", "region", "cycle", "statement", "approx_formula"}


# --------------------------------------------------------------------------------------------
# The references: the paper's quantities from their definitions, in Arb
# --------------------------------------------------------------------------------------------
def bits_for(dps: int) -> int:
    """Working bits of a reference for a writer at ``dps`` digits: ``3 dps + 20`` digits."""
    return math.ceil((3 * dps + 20) * math.log2(10)) + 32


def ball(q: Fraction | int) -> flint.arb:
    return omega.exact(Fraction(q))


@dataclass
class Body:
    """One surface ``(a, b, c)``, exact, with its balls at the working precision."""

    a: Fraction
    b: Fraction
    c: Fraction | flint.arb  # a ball for the points of a c_norm axis

    def __post_init__(self) -> None:
        self.A, self.B = ball(self.a), ball(self.b)
        self.C = self.c if isinstance(self.c, arb) else ball(self.c)
        self.eta = ball(self.b / self.a)
        self.beta = -self.C / self.B
        self.sab = ball(self.a * self.b).sqrt()

    @property
    def rotating(self) -> bool:
        return bool(self.C > 0)

    def u_minus_beta(self, u: Fraction | flint.arb) -> flint.arb:
        if isinstance(u, Fraction) and isinstance(self.c, Fraction):
            return ball(u + self.c / self.b)  # exact: no cancellation
        return (u if isinstance(u, arb) else ball(u)) - self.beta

    def S(self, u: Fraction | flint.arb | str) -> flint.arb:
        """``S(u) = sqrt(ab) F(u)`` (``u = "beta"`` or ``"zero"``: the branch point or 0)."""
        if u in ("beta", "zero"):
            assert isinstance(u, str)
            return omega.S(arb(0), self.B, self.eta, self.beta, lower=u)
        assert not isinstance(u, str)
        U = u if isinstance(u, arb) else ball(u)
        return omega.S(U, self.B, self.eta, self.beta, u_minus_beta=self.u_minus_beta(u))

    def F(self, u: Any) -> flint.arb:
        return self.S(u) / self.sab

    def lower(self) -> str:
        """The lower end of F's real interval: ``"zero"`` (c > 0) or ``"beta"`` (c < 0)."""
        return "zero" if self.rotating else "beta"

    def dS(self, u: flint.arb) -> flint.arb:
        """``S'(u) = -G(u)/sqrt(u (u - beta))``, for a ball ``u``."""
        return -omega.G(u, self.B, self.eta) / (u * (u - self.beta)).sqrt()

    def root(self, target: flint.arb, start: Fraction, offset: str | None = None
             ) -> flint.arb | None:
        """The ``u`` with ``S(u) = target`` (``offset``: ``S(offset) - S(u) = target``) in
        ``(max(0, beta), 1)``, by Newton from ``start`` and one interval Newton step that
        proves the root in a small ball (``S`` is monotone there: the root is unique); None
        when Newton does not settle (counted as no reference)."""
        if offset is not None:  # S(offset) - S(u) = target: S(u) = S(offset) - target
            target = self.S(offset) - target
        lo = arb(0) if self.rotating else self.beta
        prec = flint.ctx.prec
        x = ball(start).mid()
        for _ in range(60):
            step = (self.S(x) - target) / self.dS(x)
            nx = (x - step).mid()
            if not (nx > lo and nx < 1):  # damped back into the interval
                nx = ((x + (lo.upper() if nx <= lo else arb(1))) / 2).mid()
            done = abs(nx - x) < x * arb(2) ** (-prec + 40)  # the integral's own tolerance
            x = nx
            if done:
                break
        else:
            return None
        for k in range(prec // 2, 4, -8):  # the smallest ball the interval Newton step proves
            X = x + arb(0, arb(2) ** -k * abs(x))
            if not (X > lo and X < 1):
                continue
            N = x - (self.S(x) - target) / self.dS(X)
            if N.lower() > X.lower() and N.upper() < X.upper():
                return N
        return None


def eps_of(u: flint.arb) -> flint.arb:
    return u.sqrt().asin()


def M(u0: Fraction) -> flint.arb:
    return omega.M(ball(u0))


def gap(body: Body) -> flint.arb:
    r"""The half period over the gap between 0 and beta: :math:`\int_{m_1}^{m_2} G\,dx/
    \sqrt{|x(x-\beta)|}/\sqrt{ab}` with :math:`x = m_1 + (m_2 - m_1)\sin^2(\pi t/2)`, which
    turns the integrand into :math:`\pi G(x)`; :math:`\oint_\delta\omega = 2i` times it (at
    ``c = 0``: :math:`2\pi i/\sqrt{ab}`)."""
    m1 = arb(0) if not body.rotating else body.beta
    m2 = body.beta if not body.rotating else arb(0)
    pi = arb.pi()
    # 1 - x = (1 - m2) + (m2 - m1) cos^2: no cancellation as beta -> 1 (c -> -b)
    one_m2 = (ball(1 + body.c / body.b) if isinstance(body.c, Fraction) else 1 - body.beta) \
        if not body.rotating else arb(1)

    def f(t: flint.acb, analytic: bool) -> flint.acb:
        s, co = (pi * t / 2).sin(), (pi * t / 2).cos()
        x = m1 + (m2 - m1) * s * s
        one_x = one_m2 + (m2 - m1) * co * co
        return pi * (1 - body.B * x) / (one_x * (1 + body.eta * x)).sqrt(analytic=analytic)

    return omega.integral01(f) / body.sab


def h0(body: Body) -> flint.arb:
    r""":math:`h_2(0) = \int_0^1 Q\,dx`, :math:`Q = (G - 1)/x` at :math:`\beta = 0` (the
    cancellation-free form of :func:`riemann_tre.judge.omega.Q`), with :math:`x =
    \sin^2(\pi t/2)`: :math:`\pi\sin(\pi t/2)\,((1-2b-\eta) + x(b^2+\eta))/(\sqrt{1+\eta x}
    (N + D))`, analytic on :math:`[0, 1]`. The Dzhanibekov constant is
    :math:`L = \ln 4b + h_2(0)`: :math:`\sqrt{ab}F(0) = -\ln|\beta| + 2\ln 2 + h_2(0) + o(1)`
    as :math:`c \to 0^+`."""
    pi = arb.pi()
    b, eta = body.B, body.eta

    def f(t: flint.acb, analytic: bool) -> flint.acb:
        s = (pi * t / 2).sin()
        x = s * s
        r = (1 + eta * x).sqrt(analytic=analytic)
        D = (pi * t / 2).cos() * r  # sqrt(1 - x), analytic at t = 1
        return pi * s * ((1 - 2 * b - eta) + x * (b * b + eta)) / (r * ((1 - b * x) + D))

    return omega.integral01(f)


# --------------------------------------------------------------------------------------------
# Printed values against balls
# --------------------------------------------------------------------------------------------
def frac(x: flint.arb) -> tuple[Fraction, Fraction]:
    """The midpoint and radius of a finite ball, exactly."""
    m, e = x.mid().man_exp()
    r, f = x.rad().man_exp()
    return Fraction(int(m)) * Fraction(2) ** int(e), Fraction(int(r)) * Fraction(2) ** int(f)


def verdict(printed: Any, err: str, ref: Any) -> str:
    """``"in"``, ``"out"`` or ``"undecided"``: ``printed`` (a decimal string, or ``{"re",
    "im"}``) against the ball ``ref`` (an arb, or an acb for a complex) with the printed
    error ``err``; a complex by the modulus of its difference."""
    e = Fraction(err)
    if not ref.is_finite():
        return "undecided"
    if isinstance(ref, acb):
        re_, im_ = (printed["re"], printed["im"]) if isinstance(printed, dict) else (printed,
                                                                                     "0")
        (mr, rr), (mi, ri) = frac(ref.real), frac(ref.imag)
        dr, di = abs(Fraction(re_) - mr), abs(Fraction(im_) - mi)
        zero = Fraction(0)
        lo2 = max(dr - rr, zero) ** 2 + max(di - ri, zero) ** 2
        hi2 = (dr + rr) ** 2 + (di + ri) ** 2
        return "out" if lo2 > e * e else ("in" if hi2 <= e * e else "undecided")
    m, r = frac(ref)
    d = abs(Fraction(printed) - m)
    return "out" if d - r > e else ("in" if d + r <= e else "undecided")


def accurate(r: Any, dps: int) -> bool:
    """Whether a reference ball is finite and has ``2 dps + 10`` correct digits relative to
    its midpoint (None, a missing reference, counts as accurate)."""
    if r is None:
        return True
    if not r.is_finite():
        return False
    size = abs(r)
    rad = (r.real.rad() + r.imag.rad()) if isinstance(r, acb) else r.rad()
    return bool(rad <= size.upper() * arb(10) ** -(2 * dps + 10))


def is_number(v: Any) -> bool:
    if isinstance(v, dict):
        return bool(v) and all(is_number(x) for x in v.values())
    if not isinstance(v, str):
        return False
    try:
        Fraction(v)
    except (ValueError, ZeroDivisionError):
        return False
    return True


# --------------------------------------------------------------------------------------------
# Reading what the writers print
# --------------------------------------------------------------------------------------------
def json_pairs(d: dict[str, Any], main: str, path: tuple[str, ...] = ()
               ) -> tuple[list[tuple[tuple[str, ...], Any, str]], list[str]]:
    """``(path, printed, error)`` of a command's JSON object, and the printed numbers without
    an error (``main`` is the key whose error is ``error``)."""
    out: list[tuple[tuple[str, ...], Any, str]] = []
    unpaired: list[str] = []
    for k, v in d.items():
        if k == "error" or k.endswith("_error") or k in ("units", "evidence"):
            continue
        if k in NO_ERROR and f"{k}_error" not in d:
            continue
        if k == "bounds":
            for name, entry in v.items():
                o, u = json_pairs(entry, "", (*path, "bounds", name))
                out += o
                unpaired += u
            continue
        err = d.get(f"{k}_error", d.get("error") if k == main else None)
        if err is None:
            if is_number(v) or (isinstance(v, dict) and any(is_number(x) for x in v.values())):
                unpaired.append(".".join((*path, k)))
            continue
        if isinstance(v, dict) and set(v) != {"re", "im"}:
            for sub, leaf in v.items():
                out.append(((*path, k, sub), leaf, err))
        else:
            out.append(((*path, k), v, err))
    return out, unpaired


_COMPLEX = re.compile(r"^\(?(\S+) ([+-]) (\S+)j\)?$")


def parse_number(s: str) -> Any:
    """A printed number: a decimal, ``(re + imj)`` / ``re + imj``, or a JSON object."""
    s = s.strip()
    if s.startswith("{"):
        return json.loads(s)
    m = _COMPLEX.match(s)
    if m:
        return {"re": m.group(1), "im": ("-" if m.group(2) == "-" else "") + m.group(3)}
    return s


def text_table(out: str) -> dict[str, Any]:
    """The text table of a command (``key   value [unit]`` lines) as a dict."""
    d: dict[str, Any] = {}
    for line in out.splitlines():
        parts = re.split(r"\s{2,}", line.strip(), maxsplit=1)
        if len(parts) != 2:
            continue
        k, v = parts
        v = re.sub(r" rad$", "", v.strip())
        d[k] = parse_number(v)
    return d


def latex_plain(s: str) -> str:
    r"""``1.5 \times 10^{-30}`` as ``1.5e-30``."""
    return re.sub(r"\s*\\times 10\^\{(-?\d+)\}", r"e\1", s.strip())


def result_writers(r: Any) -> dict[str, tuple[Any, str]]:
    """``writer -> (printed, error)`` of a ``Result``'s str, repr, LaTeX and JSON."""
    out: dict[str, tuple[Any, str]] = {}
    m = re.match(r"^(.*) \(\+/- (\S+), .*\)$", str(r), re.S)
    assert m, str(r)
    out["str"] = (parse_number(m.group(1)), m.group(2))
    m = re.match(r"^Result\('(.*?)', error='(.*?)'", repr(r))
    assert m, repr(r)
    out["repr"] = (parse_number(m.group(1)), m.group(2))
    m = re.match(r"^\$(.*) \\pm (.*)\$$", r._repr_latex_())
    assert m, r._repr_latex_()
    v = latex_plain(m.group(1))
    mc = re.match(r"^(\S+) ([+-]) (\S+)\\,i$", v)
    out["latex"] = ({"re": mc.group(1), "im": ("-" if mc.group(2) == "-" else "") + mc.group(3)}
                    if mc else v, latex_plain(m.group(2)))
    j = r.to_json()
    out["to_json"] = (j["value"], j["error"])
    from riemann_tre.core.display import number, result_rows

    (_, v), (_, e) = result_rows("x", r)  # the rows of a notebook table
    out["rows"] = (parse_number(v), e.split()[0])
    v, _, e = number(r).partition(" \u00b1 ")  # a table cell, 15 digits at most
    out["number"] = (parse_number(v), e)
    return out


_PM = re.compile(r"(\([-0-9.e]+ [+-] [-0-9.e]+j\)|[-0-9.e]+) ± ([0-9.e+-]+)")


def html_pairs(h: str) -> list[tuple[str, Any, str]]:
    """``(label, printed, error)`` of a notebook table: each row with a following ``LABEL
    error`` row, and every ``v ± e`` (labelled ``LABEL#k``)."""
    import html as html_mod

    rows = [(html_mod.unescape(k), html_mod.unescape(v)) for k, v in
            re.findall(r"<th[^>]*>(.*?)</th><td><code>(.*?)</code>", h)]
    out = []
    for i, (k, v) in enumerate(rows):
        if i + 1 < len(rows) and rows[i + 1][0] == f"{k} error":
            out.append((k, parse_number(v), rows[i + 1][1].split()[0]))
        for j, (pv, pe) in enumerate(_PM.findall(v)):
            out.append((f"{k}#{j}", parse_number(pv), pe))
    return out


# --------------------------------------------------------------------------------------------
# Inputs
# --------------------------------------------------------------------------------------------
A_VALUES = ["12.54", "8.82", "20", "1", "0.3", "2.92", "100", "1e4", "5", "50"]
B_VALUES = ["0.06", "0.078", "0.5", "0.097", "0.9", "0.01", "0.3"]
DPS = [5, 8, 15, 20, 30, 50]


def dec(q: Fraction) -> str:
    """An exact rational as the command line takes it: its decimal, else ``p/q``."""
    from riemann_tre.core.display import exact_text

    return exact_text(q)


@st.composite
def curves(draw: Any, sign: int | None = None) -> tuple[Fraction, Fraction, Fraction]:
    """``(a, b, c)``: both signs, ``c -> -b`` and ``c -> 0`` by powers of ten, ``c = 0``."""
    a = Fraction(draw(st.sampled_from(A_VALUES)))
    b = Fraction(draw(st.sampled_from(B_VALUES)))
    kinds = ["neg", "pos", "to-minus-b", "to-zero", "zero"]
    if sign is not None:
        kinds = ["neg", "to-minus-b", "to-zero-neg"] if sign < 0 else ["pos", "to-zero-pos"]
    kind = draw(st.sampled_from(kinds))
    k = draw(st.integers(1, 40))
    m = Fraction(draw(st.integers(1, 9)))
    if kind == "neg":
        c = -b * m / 10
    elif kind == "pos":
        c = min(b, a) * m / 10
    elif kind == "to-minus-b":
        c = -b + b * Fraction(1, 10**k)
    elif kind.startswith("to-zero"):
        s = {"to-zero-neg": -1, "to-zero-pos": 1}.get(kind) or draw(st.sampled_from([-1, 1]))
        c = s * m * Fraction(1, 10**k) * b / 10
    else:
        c = Fraction(0)
    return a, b, c


@dataclass
class Input:
    command: str
    a: Fraction
    b: Fraction
    c: Fraction
    dps: int
    u: Fraction | None = None
    eps: str | None = None
    u0: str | None = None


COMMANDS = ["F", "dphi", "twist", "flip", "monster", "period", "period-basis"]


@st.composite
def inputs(draw: Any, quick: bool = False) -> Input:
    """One command's input (``quick``: at most 20 digits and no hbound, for the test suite)."""
    cmd = draw(st.sampled_from(COMMANDS if quick else COMMANDS * 7 + ["hbound"]))  # 2 s each
    dps = draw(st.sampled_from([d for d in DPS if d <= 20] if quick else DPS))
    a, b, c = draw(curves(sign=1 if cmd == "flip" else None))
    if cmd in ("period-basis",) and c == 0:
        c = b / 10
    inp = Input(cmd, a, b, c, dps)
    if cmd == "hbound":
        inp.u0 = draw(st.sampled_from(["0.5", "0.9", "0.3"]))
    if cmd == "F":
        beta = -c / b
        low = max(Fraction(0), beta)
        k = draw(st.integers(1, 30))
        edge = draw(st.sampled_from(["mid", "to-1", "to-beta"]))
        if edge == "to-1":
            u = 1 - Fraction(1, 10**k)
        elif edge == "to-beta" and low > 0:
            u = low + (1 - low) * Fraction(1, 10**k)
        else:
            u = low + (1 - low) * Fraction(draw(st.integers(1, 99)), 100)
        inp.u = u if low < u <= 1 else (low + 1) / 2
    elif cmd == "dphi":
        k = draw(st.integers(1, 40))
        with precision(400):
            if draw(st.booleans()):  # eps -> pi/2
                e = arb.pi() / 2 - arb(10) ** -k
            else:
                lo = ball(max(Fraction(0), -c / b)).sqrt().asin() if c < 0 else arb(0)
                e = lo + (arb.pi() / 2 - lo) * draw(st.integers(1, 99)) / 100
            inp.eps = e.mid().str(draw(st.sampled_from([20, 40, 70])), radius=False)
    return inp


# --------------------------------------------------------------------------------------------
# The references of each command's printed values
# --------------------------------------------------------------------------------------------
def eps_ball(text: str) -> flint.arb:
    return ball(Fraction(text))


def references(inp: Input, start: Fraction) -> dict[str, Any]:
    """``key -> ball`` of the values the command prints (the keys of its JSON, ``.``-joined);
    ``start``: the printed root ``u`` (where Newton starts; the ball is proved by interval
    Newton, whatever the start)."""
    body = Body(inp.a, inp.b, inp.c)
    out: dict[str, Any] = {}
    two_pi = 2 * arb.pi()
    if inp.command == "F":
        assert inp.u is not None
        u: Any = inp.u
        if u == max(Fraction(0), -inp.c / inp.b):
            u = body.lower()
        out["value"] = body.F(u)
    elif inp.command == "dphi":
        assert inp.eps is not None
        out["value"] = body.F(eps_ball(inp.eps).sin() ** 2)
    elif inp.command == "twist":
        uS = body.root(two_pi * body.sab, start)
        if uS is None:
            return out
        eS = eps_of(uS)
        out["epsilon"], out["u"] = eS, uS
        m = M(Fraction(1, 2))
        absc = abs(body.C)
        absc_b = absc / body.B
        th1 = body.B * (-2 * arb.pi() * body.sab - m).exp()
        stmts = {"theorem1_hypothesis": (absc, th1),
                 "theorem1_lower": (eS, absc_b.sqrt().asin()),
                 "theorem1_upper": (eS, (-arb.pi() * body.sab - m / 2).exp().asin()),
                 "proposition1_hypothesis": (absc, th1),
                 "proposition1_lower": (uS, absc_b),
                 "proposition1_upper": (uS, (-2 * arb.pi() * body.sab + m).exp()),
                 "proposition1_interval": (uS, ball(Fraction(1, 2)))}
        for name, (v, bd) in stmts.items():
            out[f"bounds.{name}.value"], out[f"bounds.{name}.bound"] = v, bd
    elif inp.command == "flip":
        f0 = body.F("zero")
        out["dphi"] = f0
        out["turns"] = f0 / two_pi
        out["L"] = (4 * body.B).log() + h0(body)
        out["approx"] = ((4 * body.B / body.C).log() + 2 * arb(2).log()) / body.sab
    elif inp.command == "monster":
        uM = body.root(two_pi * body.sab, start, offset="zero" if body.rotating else "beta")
        if uM is None:
            return out
        out["epsilon"], out["u"] = eps_of(uM), uM
        beta_abs = abs(body.beta)
        out["approx:u < |beta|"] = arb.pi() * (body.A * body.C).sqrt() if body.rotating else None
        out["approx:u > |beta|"] = beta_abs.sqrt() / 2 * (arb.pi() * body.sab).exp()
    elif inp.command == "period":
        per = acb(0, 2 * gap(body))
        out["value"] = out["check"] = per
    elif inp.command == "hbound":
        assert inp.u0 is not None
        u0 = Fraction(inp.u0)
        out["M"] = M(u0)
        out["bound_h1"] = 2 * (1 + arb(2).sqrt()).log() / (1 - ball(u0)).sqrt()
        out["bound_h2"] = 2 * arb(2).log()
        if not body.rotating and inp.c != 0:  # the maxima where they sit at u = beta
            beta = -inp.c / inp.b
            h = body.S("beta") + ball(beta).log()
            flat = Body(inp.a, inp.b, Fraction(0))
            h2 = flat.S(beta) + ball(beta).log()
            for w, v in (("h", h), ("h1", h - h2), ("h2", h2)):
                out[f"lower end:max_{w}"], out[f"lower end:u_{w}"] = abs(v), ball(beta)
    elif inp.command == "period-basis":
        out["value.delta"] = acb(0, 2 * gap(body))
        sigma = 2 * body.F(body.lower())
        for k in ("value.sigma", "check.sigma_by_path", "check.sigma_by_duplication"):
            out[k] = sigma
    return out


def argv_of(inp: Input) -> list[str]:
    abc = ["--a", dec(inp.a), "--b", dec(inp.b), "--c", dec(inp.c)]
    if inp.command == "period-basis":
        return ["period", *abc, "--cycle", "basis", "--dps", str(inp.dps)]
    argv = [inp.command, *abc]
    if inp.u is not None:
        argv += ["--u", dec(inp.u)]
    if inp.eps is not None:
        argv += ["--eps", inp.eps]
    if inp.u0 is not None:
        argv += ["--u0", inp.u0]
    return [*argv, "--dps", str(inp.dps)]


MAIN = {"flip": "dphi", "monster": "epsilon"}


def run_cli(argv: list[str]) -> tuple[int, str, str]:
    from riemann_tre.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(argv)
    return rc, out.getvalue(), err.getvalue()


# --------------------------------------------------------------------------------------------
# The tally
# --------------------------------------------------------------------------------------------
@dataclass
class Tally:
    inputs: Counter[str] = field(default_factory=Counter)
    pairs: Counter[str] = field(default_factory=Counter)
    refused: Counter[str] = field(default_factory=Counter)
    no_reference: Counter[str] = field(default_factory=Counter)
    undecided: Counter[str] = field(default_factory=Counter)
    outside: Counter[str] = field(default_factory=Counter)
    unpaired: Counter[str] = field(default_factory=Counter)
    crashed: Counter[str] = field(default_factory=Counter)  # this script's own failures
    examples: list[str] = field(default_factory=list)
    undecided_examples: list[str] = field(default_factory=list)

    def judge(self, writer: str, where: str, printed: Any, err: str, ref: Any) -> None:
        if ref is None or not ref.is_finite():  # Arb could not enclose it: no reference
            self.no_reference[writer] += 1
            return
        self.pairs[writer] += 1
        if err == "inf":  # an infinite bound holds
            return
        v = "out" if err == "nan" else verdict(printed, err, ref)
        if v == "undecided":
            self.undecided[writer] += 1
            if len(self.undecided_examples) < 20:
                self.undecided_examples.append(f"[{writer}] {where}: printed {printed} +/- "
                                               f"{err}, reference {ref.str(30)}")
        elif v == "out":
            self.outside[writer] += 1
            if len(self.examples) < 50:
                r = ref if isinstance(ref, arb) else ref
                self.examples.append(f"[{writer}] {where}: printed {printed} +/- {err}, "
                                     f"reference {r.str(30)}")

    def merge(self, other: Tally) -> None:
        for k in ("inputs", "pairs", "refused", "no_reference", "undecided", "outside",
                  "unpaired", "crashed"):
            getattr(self, k).update(getattr(other, k))
        self.examples += other.examples
        self.undecided_examples += other.undecided_examples

    def report(self) -> str:
        writers = sorted(set(self.inputs) | set(self.pairs))
        lines = [f"{'writer':<12} {'inputs':>7} {'refused':>7} {'pairs':>7} {'no ref':>7} "
                 f"{'undec.':>7} {'unpaired':>8} {'OUTSIDE':>8}"]
        for w in writers:
            lines.append(f"{w:<12} {self.inputs[w]:>7} {self.refused[w]:>7} "
                         f"{self.pairs[w]:>7} {self.no_reference[w]:>7} "
                         f"{self.undecided[w]:>7} {self.unpaired[w]:>8} {self.outside[w]:>8}")
        tot = [sum(getattr(self, k).values()) for k in ("inputs", "refused", "pairs",
                                                         "no_reference", "undecided",
                                                         "unpaired", "outside")]
        lines.append(f"{'all':<12} {tot[0]:>7} {tot[1]:>7} {tot[2]:>7} {tot[3]:>7} "
                     f"{tot[4]:>7} {tot[5]:>8} {tot[6]:>8}")
        lines.append(f"checks that crashed (this script's failures, not the writers'): "
                     f"{sum(self.crashed.values())}")
        return "\n".join(lines)


def check_command(inp: Input, t: Tally) -> None:
    """Both CLI writers and the API's writers of one input."""
    argv = argv_of(inp)
    rc, out, err = run_cli([*argv, "--json"])
    t.inputs["cli-json"] += 1
    t.inputs["cli-text"] += 1
    if rc != 0:
        t.refused["cli-json"] += 1
        t.refused["cli-text"] += 1
        return
    d = json.loads(out)
    main = MAIN.get(inp.command, "value")
    jp, unpaired = json_pairs(d, main)
    t.unpaired["cli-json"] += len(unpaired)
    for key in unpaired:
        t.examples.append(f"[cli-json] {' '.join(argv)}: {key} printed without an error")
    rc2, text, _ = run_cli(argv)
    tp: list[tuple[tuple[str, ...], Any, str]] = []
    if rc2 == 0 and inp.command != "twist":  # twist's text shows its bounds as booleans
        tp, _u = json_pairs(text_table(text), main)
    elif rc2 == 0:
        td = text_table(text)
        tp = [((k,), td[k], td[f"{k}_error"]) for k in ("epsilon", "u")
              if k in td and f"{k}_error" in td]
    api = api_pairs(inp)
    start = Fraction(1, 2)
    for extra in range(4):  # more bits where the input needs them (eps within 1e-40 of pi/2)
        with precision(bits_for(inp.dps) << extra):
            if inp.command == "twist":
                start = Fraction(d["u"])
            elif inp.command == "monster":
                start = frac(ball(Fraction(d["epsilon"])).sin() ** 2)[0]
            refs = references(inp, start)
        if all(accurate(r, inp.dps) for r in refs.values()):
            break
    with precision(bits_for(inp.dps) << extra):
        for writer, pairs_ in (("cli-json", jp), ("cli-text", tp)):
            for path, printed, e in pairs_:
                key = ".".join(path)
                if inp.command == "monster" and key == "approx":
                    key = f"approx:{d['region']}"
                if inp.command == "hbound" and key[:2] in ("ma", "u_"):
                    key = f"{d.get('where_' + key.split('_')[-1])}:{key}"
                t.judge(writer, f"{' '.join(argv)} {key}", printed, e, refs.get(key))
        for writer in {w for w, *_ in api}:
            t.inputs[writer] += 1
        for writer, key, printed, e in api:
            t.judge(writer, f"{' '.join(argv)} {key}", printed, e, refs.get(key))


#: notebook labels of the API tables -> the JSON keys of the same value
HTML_KEYS = {
    "twist": {"ε_S": "epsilon", "u_S = sin² ε_S#0": "u",
              **{f"{n}#0": f"bounds.{n}.value" for n in (
                  "theorem1_hypothesis", "theorem1_lower", "theorem1_upper",
                  "proposition1_hypothesis", "proposition1_lower", "proposition1_upper",
                  "proposition1_interval")},
              **{f"{n}#1": f"bounds.{n}.bound" for n in (
                  "theorem1_hypothesis", "theorem1_lower", "theorem1_upper",
                  "proposition1_hypothesis", "proposition1_lower", "proposition1_upper",
                  "proposition1_interval")}},
    "flip": {"Δφ": "dphi", "turns Δφ/2π#0": "turns", "approximation#0": "approx"},
    "monster": {"ε": "epsilon", "u = sin² ε#0": "u"},
    "period": {"period (trapezoid)": "value", "check (closed-form)": "check"},
    "period-basis": {"δ": "value.delta", "σ": "value.sigma",
                     "σ check (path)": "check.sigma_by_path",
                     "σ check (duplication)": "check.sigma_by_duplication"},
}


def api_pairs(inp: Input) -> list[tuple[str, str, Any, str]]:
    """``(writer, key, printed, error)`` of the API's objects for ``inp`` (none when the API
    refuses)."""
    from riemann_tre import Surface
    from riemann_tre.core.errors import RiemannTREError

    out: list[tuple[str, str, Any, str]] = []
    if inp.command == "hbound":  # the CLI's numbers are the API's; its table is not read
        return out
    s = Surface(dec(inp.a), dec(inp.b), dec(inp.c))
    try:
        if inp.command in ("F", "dphi"):
            r = s.F(dec(inp.u), dps=inp.dps) if inp.u is not None else s.delta_phi(
                inp.eps, dps=inp.dps)
            for w, (v, e) in result_writers(r).items():
                out.append((f"result-{w}", "value", v, e))
            return out
        obj: Any = {"twist": s.twist, "flip": s.flip, "monster": s.monster}.get(inp.command)
        if obj is not None:
            obj = obj(dps=inp.dps)
        elif inp.command == "period":
            obj = s.checked_period("delta", dps=inp.dps)
        else:
            obj = s.basis(dps=inp.dps)
        region = getattr(getattr(obj, "solution", None), "region", None)
        for label, printed, e in html_pairs(obj._repr_html_()):
            key = HTML_KEYS[inp.command].get(label)
            if inp.command == "monster" and label == "approximation#0":
                key = f"approx:{region}"
            if key is not None:
                out.append(("html", key, printed, e))
    except RiemannTREError:
        pass
    return out


# --------------------------------------------------------------------------------------------
# Sweep stores
# --------------------------------------------------------------------------------------------
SWEEPS = ["eps_S", "u_S", "dphi", "dzh_dphi", "monster_eps", "h_margin", "dzh_L"]


@st.composite
def sweeps(draw: Any, quick: bool = False) -> tuple[str, list[str], int]:
    """A quantity, a grid (axis specs) and ``dps``: lists of decimals, linear axes of
    rationals, log axes, ``c_norm`` (``quick``: at most 20 digits, 2 values an axis)."""
    def listed(name: str, values: list[str]) -> str:  # an axis's values increase
        return f"{name}=" + ",".join(sorted(dict.fromkeys(values), key=Fraction))

    q = draw(st.sampled_from(SWEEPS))
    dps = draw(st.sampled_from([d for d in DPS if d <= 20] if quick else DPS))
    most = 2 if quick else 3
    if draw(st.booleans()):
        a = listed("a", draw(st.lists(st.sampled_from(A_VALUES), min_size=1, max_size=most)))
    else:
        a = f"a={draw(st.sampled_from(['1', '2', '5']))}:{draw(st.sampled_from(['20', '300']))}:" \
            f"{draw(st.integers(2, 4))}:log"
    if draw(st.booleans()):
        b = listed("b", draw(st.lists(st.sampled_from(B_VALUES), min_size=1, max_size=2)))
    else:
        b = f"b=0.05:0.9:{draw(st.integers(2, 4))}"  # rationals such as 0.05 + 0.85/3
    specs = [a, b]
    if q == "dzh_L":
        return q, specs, dps
    sign = {"dzh_dphi": 1}.get(q)
    if q in ("eps_S", "u_S", "monster_eps") and draw(st.booleans()):
        specs.append(listed("c_norm", draw(st.lists(st.sampled_from(
            ["-0.9", "-0.1", "0.1", "0.9", "-0.5", "0.3"]), min_size=1, max_size=most))))
    else:
        # |c| < 0.01 <= b: every point in the domain
        ks = draw(st.lists(st.integers(3, 40), min_size=1, max_size=most, unique=True))
        signs = [1] if sign == 1 else [-1, 1]
        cs = [f"{'-' if draw(st.sampled_from(signs)) < 0 else ''}{draw(st.integers(1, 9))}e-{k}"
              for k in ks]
        specs.append(listed("c", cs))
    if q == "dphi":
        specs.append(listed("eps", draw(st.lists(st.sampled_from(
            ["0.3", "0.7", "1.2", "1.5", "1.5707963", "1.57079632679"]), min_size=1,
            max_size=2))))
    if q == "h_margin":
        specs.append(listed("u", draw(st.lists(st.sampled_from(
            ["0.5", "0.1", "0.9", "0.99", "0.001"]), min_size=1, max_size=2))))
    return q, specs, dps


def sweep_reference(q: str, pt: dict[str, str], text: str) -> Any:
    """The ball of quantity ``q`` at the stored exact point ``pt`` (``text``: the stored
    decimal, the start of Newton for the roots)."""
    a, b = Fraction(pt["a"]), Fraction(pt["b"])
    if "c_norm" in pt:
        A, B = ball(a), ball(b)
        cn = Fraction(pt["c_norm"])
        c: Any = ball(cn) * B * (-2 * arb.pi() * (A * B).sqrt() - M(Fraction(1, 2))).exp()
    else:
        c = Fraction(pt.get("c", "0"))
    body = Body(a, b, c)
    two_pi = 2 * arb.pi()
    if q in ("eps_S", "u_S"):
        start = Fraction(text) if q == "u_S" else frac(ball(Fraction(text)).sin() ** 2)[0]
        uS = body.root(two_pi * body.sab, start)
        return None if uS is None else (uS if q == "u_S" else eps_of(uS))
    if q == "monster_eps":
        start = frac(ball(Fraction(text)).sin() ** 2)[0]
        uM = body.root(two_pi * body.sab, start, offset="zero" if body.rotating else "beta")
        return None if uM is None else eps_of(uM)
    if q == "dphi":
        return body.F(ball(Fraction(pt["eps"])).sin() ** 2)
    if q == "dzh_dphi":
        return body.F("zero")
    if q == "dzh_L":
        return (4 * body.B).log() + h0(body)
    if q == "h_margin":
        u = Fraction(pt["u"])
        return M(Fraction(1, 2)) - abs(body.S(u) + ball(u).log())
    raise KeyError(q)


def check_sweep(q: str, specs: list[str], dps: int, t: Tally, tmp: Path) -> None:
    import numpy as np

    from riemann_tre.core.errors import RiemannTREError
    from riemann_tre.sweep import Grid, run_sweep

    try:
        grid = Grid.parse(specs)
        path = tmp / f"s{sum(t.inputs.values())}_{time.monotonic_ns()}.zarr"
        ds = run_sweep(q, grid, path, dps=dps, engine="serial", progress=False).dataset
    except RiemannTREError as exc:
        t.refused["sweep-grid"] += 1
        t.inputs["sweep-grid"] += 1
        t.undecided_examples.append(f"[sweep-grid] {q} {specs}: {exc}")
        return
    names = list(ds["status"].dims)
    exact = {n: ds[f"{n}_exact"].values for n in names}
    status = ds["status"].values
    text, err = ds["text"].values, ds["error"].values
    value, verr = ds["value"].values, ds["value_error"].values
    for idx in np.ndindex(status.shape):
        t.inputs["sweep-text"] += 1
        t.inputs["sweep-value"] += 1
        if status[idx] != 0:
            t.refused["sweep-text"] += 1
            t.refused["sweep-value"] += 1
            continue
        pt = {n: str(exact[n][i]) for n, i in zip(names, idx)}
        where = f"sweep {q} dps={dps} {pt}"
        for extra in range(4):
            with precision(bits_for(dps) << extra):
                ref = sweep_reference(q, pt, str(text[idx]))
            if accurate(ref, dps):
                break
        with precision(bits_for(dps) << extra):
            t.judge("sweep-text", where, str(text[idx]), _exact_float(err[idx]), ref)
            t.judge("sweep-value", where, _exact_float(value[idx]), _exact_float(verr[idx]),
                    ref)


def _exact_float(x: float) -> str:
    """A double as the exact rational it is (``"inf"``, ``"nan"`` when not finite)."""
    if not math.isfinite(x):
        return "nan" if math.isnan(x) else "inf"
    q = Fraction(float(x))
    return f"{q.numerator}/{q.denominator}"


# --------------------------------------------------------------------------------------------
# The sample
# --------------------------------------------------------------------------------------------
def run(n: int, rnd: int | None, sweep_share: float = 0.25, tally: Tally | None = None,
        quick: bool = False) -> Tally:
    """About ``n`` inputs: ``(1 - sweep_share) n`` command inputs (each read by the JSON, the
    text and the API writers: about four inputs each) and sweep points making up the rest;
    ``rnd`` None: derandomized; ``quick``: see :func:`inputs` and :func:`sweeps`."""
    t = tally or Tally()
    n_cmd = max(1, round(n * (1 - sweep_share) / 3))
    n_sweep = max(1, round(n * sweep_share / 6))  # a grid holds about 6 points
    tmp = Path(tempfile.mkdtemp())

    def sampled(strategy: Any, count: int, fn: Any) -> None:
        @settings(max_examples=count, deadline=None, database=None,
                  derandomize=rnd is None, suppress_health_check=list(HealthCheck))
        @given(strategy)
        def body(x: Any) -> None:
            fn(x)

        (body if rnd is None else seed(rnd)(body))()

    def guarded(writer: str, what: str, fn: Any, *args: Any) -> None:
        try:
            fn(*args)
        except Exception as exc:  # noqa: BLE001 - a crash of this script is counted, not raised
            t.crashed[writer] += 1
            t.inputs[writer] += 1
            t.examples.append(f"[{writer}] {what}: the check crashed: "
                              f"{type(exc).__name__}: {exc}")

    def one_cmd(inp: Input) -> None:
        guarded("check-crash", " ".join(argv_of(inp)), check_command, inp, t)

    def one_sweep(x: tuple[str, list[str], int]) -> None:
        guarded("check-crash", f"sweep {x}", check_sweep, *x, t, tmp)

    sampled(inputs(quick), n_cmd, one_cmd)
    sampled(sweeps(quick), n_sweep, one_sweep)
    return t


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--n", type=int, default=10_000, help="inputs, about (default 10^4)")
    ap.add_argument("--seed", type=int, default=None, help="default: the time (fresh)")
    ap.add_argument("--sweep-share", type=float, default=0.25,
                    help="the share of sweep points among the inputs (default 0.25)")
    ns = ap.parse_args(argv)
    rnd = ns.seed if ns.seed is not None else int(time.time())
    start = time.time()
    t = run(ns.n, rnd, ns.sweep_share)
    print(f"decimal contract sample: seed {rnd}, {time.time() - start:.0f} s")
    print(t.report())
    for line in t.examples[:30]:
        print(" ", line)
    if t.undecided_examples:
        print("undecided (the reference ball straddles the printed error) and refused grids:")
    for line in t.undecided_examples[:20]:
        print(" ", line)
    return 1 if sum(t.outside.values()) or sum(t.crashed.values()) else 0


if __name__ == "__main__":
    sys.exit(main())

"""Option types and limits shared by every ``riemann-tre`` command, and the text formatting.

Every numeric option is parsed here, once, with the same rules:

* a real number is plain ASCII decimal text (``12.54``, ``-1e-12``, ``+.5``, ``3/4``); digit
  group separators (``1_000``), non-ASCII digits (``３``, Arabic-Indic digits), ``inf`` and
  ``nan`` are refused, as are more than :data:`MAX_NUMBER_CHARS` characters and decimal
  exponents beyond :data:`MAX_EXPONENT` (exact rational arithmetic on such numbers would not
  finish);
* ``--dps`` is an integer in ``[MIN_DPS, MAX_DPS]``;
* a work parameter (``--turns``, ``--steps``, ``--grid``, ...) is an integer in a documented
  range (:data:`LIMITS`), so that no input can start unbounded work.

A refused value exits with status 2 and one line on stderr naming the option, the value and
what is allowed.
"""

from __future__ import annotations

import argparse
import json
import re
from collections.abc import Callable, Sequence
from typing import Any

from riemann_tre.core.precision import MIN_DPS

__all__ = ["LIMITS", "MAX_DPS", "MAX_EXPONENT", "MAX_NUMBER_CHARS", "MIN_DPS", "bounded_int",
           "dps", "number"]

#: The largest ``--dps`` any command accepts. Above it the slowest commands (``residue``,
#: ``period``) take minutes, and Python's 4300-digit limit on int <-> str conversion is near.
MAX_DPS = 1000
#: The longest numeric argument, in characters.
MAX_NUMBER_CHARS = 1100
#: The largest decimal exponent (in absolute value) written in a numeric argument (``1e-1000``
#: is accepted, ``1e-1001`` refused).
MAX_EXPONENT = 1000

#: Inclusive ranges of the integer work parameters, by option name.
LIMITS: dict[str, tuple[int, int]] = {
    "--turns": (1, 10),
    "--steps": (1, 256),
    "--grid": (3, 500),
    "--dpi": (10, 1200),
    "--frames": (2, 600),
    "--fps": (1, 100),
    "--workers": (1, 1024),
    "--chunk": (1, 1_000_000),
    "--resolution": (2, 4000),
    "--max-leaves": (1, 10_000_000),
}

# ASCII only: \d would accept every Unicode digit.
_DECIMAL = r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_NUMBER_RE = re.compile(rf"(?P<num>{_DECIMAL})(?:/(?P<den>[0-9]+))?", re.ASCII)
_EXP_RE = re.compile(r"[eE]([+-]?[0-9]+)$", re.ASCII)

#: What argparse must read as a value, not as an option: anything that starts like a negative
#: number (``-1``, ``-1e-12``, ``-.5``, and the malformed ``-1_000``, ``-３``, ``-inf``, which
#: then get their own error message from :func:`number`).
NEGATIVE_NUMBER = re.compile(r"^-(?:\.?\d|inf|nan)", re.IGNORECASE)


def _refuse(what: str, text: str, allowed: str) -> argparse.ArgumentTypeError:
    shown = text if len(text) <= 40 else text[:37] + "..."
    return argparse.ArgumentTypeError(f"{what}: {allowed}, got {shown!r}")


def number(text: str) -> str:
    """A real number kept as its exact (stripped) decimal text.

    Raises
    ------
    argparse.ArgumentTypeError
        Anything but plain ASCII decimal (or ``p/q``) text of at most :data:`MAX_NUMBER_CHARS`
        characters and a decimal exponent of at most :data:`MAX_EXPONENT`.

    Examples
    --------
    >>> number(" -1e-12 "), number("3/4")
    ('-1e-12', '3/4')
    >>> number("1_000")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: expected a real number: ASCII digits, no '_' (...), got '1_000'
    """
    t = text.strip()
    if len(t) > MAX_NUMBER_CHARS:
        raise _refuse("expected a real number", t, f"at most {MAX_NUMBER_CHARS} characters")
    m = _NUMBER_RE.fullmatch(t)
    if m is None:
        low = t.lower().lstrip("+-")
        if low in ("inf", "infinity", "nan"):
            raise _refuse("expected a finite real number", t, "inf and nan are not allowed")
        raise _refuse("expected a real number", t,
                      "ASCII digits, no '_' (e.g. 1000, -1e-12, 0.25)")
    e = _EXP_RE.search(m["num"])
    digits = m["num"].lower().partition("e")[0].lstrip("+-").replace(".", "").lstrip("0")
    if e is not None and digits and abs(int(e.group(1))) > MAX_EXPONENT:
        raise _refuse("expected a real number", t,
                      f"a decimal exponent of at most {MAX_EXPONENT} in absolute value")
    if m["den"] is not None and int(m["den"]) == 0:
        raise _refuse("expected a real number", t, "a non-zero denominator")
    return t


def dps(text: str) -> int:
    """``--dps``: an integer in ``[MIN_DPS, MAX_DPS]``."""
    allowed = f"--dps must be an integer in [{MIN_DPS}, {MAX_DPS}]"
    t = text.strip()
    if not re.fullmatch(r"[+-]?[0-9]+", t, re.ASCII) or len(t) > 12:
        raise argparse.ArgumentTypeError(f"{allowed}, got {t[:40]!r}")
    v = int(t)
    if not MIN_DPS <= v <= MAX_DPS:
        raise argparse.ArgumentTypeError(f"{allowed}, got {v}")
    return v


def bounded_int(option: str) -> Callable[[str], int]:
    """The parser of the integer work parameter ``option`` (range from :data:`LIMITS`)."""
    lo, hi = LIMITS[option]

    def parse(text: str) -> int:
        t = text.strip()
        allowed = f"{option} must be an integer in [{lo}, {hi}]"
        if not re.fullmatch(r"[+-]?[0-9]+", t, re.ASCII) or len(t) > 12:
            raise argparse.ArgumentTypeError(f"{allowed}, got {t[:40]!r}")
        v = int(t)
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"{allowed}, got {v}")
        return v

    parse.__name__ = option.lstrip("-")  # argparse names the type in its messages
    return parse


def limit_help(option: str, text: str) -> str:
    """``text`` followed by the documented range of ``option``."""
    lo, hi = LIMITS[option]
    return f"{text} (integer in [{lo}, {hi}])"


def add_abc(sp: argparse.ArgumentParser, c_required: bool = True) -> None:
    """The parameters ``--a --b --c`` of the curve (main text, Eq. 1)."""
    sp.add_argument("--a", type=number, required=True, metavar="A",
                    help="a = I_y/I_z - 1 > 0")
    sp.add_argument("--b", type=number, required=True, metavar="B",
                    help="b = 1 - I_y/I_x in (0, 1)")
    sp.add_argument("--c", type=number, required=c_required, default="0", metavar="C",
                    help="c = 2 I_y H / J^2 - 1 in (-b, a)" + ("" if c_required
                                                                 else " (default 0)"))


def surface(ns: argparse.Namespace) -> Any:
    """The :class:`~riemann_tre.api.surface.Surface` of ``--a --b --c`` (validated: a
    :class:`~riemann_tre.core.errors.ParameterError` names the value out of its range)."""
    from riemann_tre.api.surface import Surface

    return Surface(ns.a, ns.b, ns.c)


def abc(ns: argparse.Namespace) -> dict[str, str]:
    """``{"a": ..., "b": ..., "c": ...}`` as typed, for the JSON output."""
    return {"a": ns.a, "b": ns.b, "c": ns.c}


def table(rows: Sequence[tuple[str, Any]]) -> str:
    """Two aligned columns."""
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"{k.ljust(width)}  {v}" for k, v in rows)


def flatten(d: dict[str, Any], units: dict[str, str] | None = None) -> list[tuple[str, Any]]:
    """The rows of a JSON object for :func:`table` (complex as ``x + yj``, units appended)."""
    units = units or {}
    out = []
    for k, v in d.items():
        if k == "units":
            continue
        if isinstance(v, dict) and set(v) == {"re", "im"}:
            im = v["im"]
            sign, mag = ("-", im[1:]) if im.startswith("-") else ("+", im)
            val: Any = f"{v['re']} {sign} {mag}j"
        elif isinstance(v, dict | list):
            val = json.dumps(v)
        else:
            val = v
        out.append((k, f"{val} {units[k]}" if k in units else val))
    return out

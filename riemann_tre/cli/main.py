"""The ``riemann-tre`` command.

Every sub-command takes ``--dps N`` (default 30) and ``--json``. With ``--json`` it prints one
JSON object on stdout: high-precision numbers as decimal strings with the requested digits,
complex numbers as ``{"re": ..., "im": ...}``, together with ``dps`` and the error. Bad input
exits with status 2 and one line on stderr naming the value and what is allowed. Heavy
libraries (sympy, scipy, matplotlib) are imported only by the commands that need them.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from typing import Any, NoReturn

from riemann_tre.core.errors import RiemannTREError
from riemann_tre.core.precision import MIN_DPS


class UsageError(Exception):
    """Bad command-line input (exit status 2)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, status 2, no usage dump
        raise UsageError(f"{self.prog}: {message}")


def _dps(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        msg = f"--dps must be an integer >= {MIN_DPS}, got {text!r}"
        raise argparse.ArgumentTypeError(msg) from None
    if v < MIN_DPS:
        raise argparse.ArgumentTypeError(f"--dps must be an integer >= {MIN_DPS}, got {v}")
    return v


def _number(text: str) -> str:
    """A real number kept as its exact decimal text."""
    import mpmath

    try:
        v = mpmath.mpf(text)
    except (ValueError, TypeError):
        raise argparse.ArgumentTypeError(f"expected a real number, got {text!r}") from None
    if not mpmath.isfinite(v):
        raise argparse.ArgumentTypeError(f"expected a finite real number, got {text!r}")
    return text.strip()


Handler = Callable[[argparse.Namespace], tuple[dict[str, Any], str]]
COMMANDS: dict[str, tuple[Callable[[argparse.ArgumentParser], None], Handler, str]] = {}


def command(name: str, help: str) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Register ``configure`` (adds arguments) under ``name``; its ``.run`` is the handler."""

    def deco(configure: Callable[..., Any]) -> Callable[..., Any]:
        COMMANDS[name] = (configure, lambda ns: configure.run(ns), help)  # type: ignore[attr-defined]
        return configure

    return deco


def _abc(sp: argparse.ArgumentParser, c_required: bool = True) -> None:
    sp.add_argument("--a", type=_number, required=True, help="a = I_y/I_z - 1 > 0")
    sp.add_argument("--b", type=_number, required=True, help="b = 1 - I_y/I_x in (0, 1)")
    sp.add_argument("--c", type=_number, required=c_required, default="0",
                    help="c = 2 I_y H / J^2 - 1 in (-b, a)")


def _params(ns: argparse.Namespace) -> Any:
    from riemann_tre.geometry.params import Parameters

    return Parameters(ns.a, ns.b, ns.c)


def _table(rows: Sequence[tuple[str, Any]]) -> str:
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"{k.ljust(width)}  {v}" for k, v in rows)


def _flatten(d: dict[str, Any]) -> list[tuple[str, Any]]:
    out = []
    for k, v in d.items():
        if isinstance(v, dict) and set(v) == {"re", "im"}:
            im = v["im"]
            sign, mag = ("-", im[1:]) if im.startswith("-") else ("+", im)
            out.append((k, f"{v['re']} {sign} {mag}j"))
        elif isinstance(v, dict | list):
            out.append((k, json.dumps(v)))
        else:
            out.append((k, v))
    return out


# --- commands ------------------------------------------------------------------------------
@command("F", "F(u) = int_u^1 omega (Eq. 5), by Carlson/Arb")
def _cmd_F(sp: argparse.ArgumentParser) -> None:
    _abc(sp)
    sp.add_argument("--u", type=_number, required=True, help="max(0, beta) <= u <= 1")


def _run_F(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from riemann_tre.integrals.carlson import F

    r = F(_params(ns), ns.u, dps=ns.dps)
    d = {"quantity": "F(u)", "a": ns.a, "b": ns.b, "c": ns.c, "u": ns.u, **r.to_json()}
    return d, _table(_flatten(d))


_cmd_F.run = _run_F  # type: ignore[attr-defined]


@command("dphi", "Delta phi(eps) = F(sin^2 eps) (Eq. 2 = Eq. 3)")
def _cmd_dphi(sp: argparse.ArgumentParser) -> None:
    _abc(sp)
    sp.add_argument("--eps", type=_number, required=True, help="twist defect in [0, pi/2]")


def _run_dphi(ns: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from riemann_tre.effects.deltaphi import delta_phi

    r = delta_phi(_params(ns), ns.eps, dps=ns.dps)
    d = {"quantity": "Delta phi(eps)", "a": ns.a, "b": ns.b, "c": ns.c, "eps": ns.eps,
         **r.to_json()}
    return d, _table(_flatten(d))


_cmd_dphi.run = _run_dphi  # type: ignore[attr-defined]


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="riemann-tre", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, (configure, _, help_text) in COMMANDS.items():
        sp = sub.add_parser(name, help=help_text, description=help_text)
        sp.add_argument("--dps", type=_dps, default=30, help="decimal digits (default 30)")
        sp.add_argument("--json", action="store_true", help="one JSON object on stdout")
        configure(sp)
    return parser


def _register_more() -> None:
    # Commands defined in other modules register themselves on import.
    from riemann_tre.cli import commands, figures  # noqa: F401


def _join_negative_values(argv: Sequence[str]) -> list[str]:
    """``--c -1e-12`` -> ``--c=-1e-12``: argparse takes ``-1e-12`` for an option otherwise."""
    out: list[str] = []
    for tok in argv:
        if out and out[-1].startswith("--") and "=" not in out[-1] and tok.startswith("-"):
            try:
                float(tok)
            except ValueError:
                pass
            else:
                out[-1] = f"{out[-1]}={tok}"
                continue
        out.append(tok)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    _register_more()
    parser = build_parser()
    argv = _join_negative_values(sys.argv[1:] if argv is None else argv)
    try:
        ns = parser.parse_args(argv)
        if ns.command is None:
            parser.print_help()
            return 2
        _, handler, _ = COMMANDS[ns.command]
        data, text = handler(ns)
    except UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except RiemannTREError as exc:
        print(f"riemann-tre {getattr(ns, 'command', '')}: {exc}", file=sys.stderr)
        return 2
    code = int(data.pop("_exit", 0))
    raw = data.pop("_text", None)  # a command that formats its own output (check)
    print(raw if raw is not None else (json.dumps(data, indent=2) if ns.json else text))
    return code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

"""The ``riemann-tre`` command.

Every sub-command takes ``--dps N`` (default 30, at most :data:`~riemann_tre.cli.options.MAX_DPS`),
``--json`` and ``--markdown``. With ``--json`` it prints one JSON object on stdout: high-precision
numbers as decimal strings with the requested digits, complex numbers as ``{"re": ..., "im": ...}``,
together with ``a``, ``b``, ``c``, ``dps`` and the error. Bad input exits with status 2 and one
line on stderr naming the value and what is allowed; nothing is printed on stdout then. Heavy
libraries (sympy, scipy, matplotlib) are imported only by the commands that need them.

A command parses its options, asks :mod:`riemann_tre.api` for one object and prints it with
the renderer of the object's type (:mod:`riemann_tre.cli.render`): the JSON object, a text
table or (``--markdown``) a Markdown table. What is computed, by which route and checked
against what is the API's; the command line only parses and prints (an import-linter contract
keeps :mod:`riemann_tre.cli` off the mathematical layers).

The commands come from one registry (:mod:`riemann_tre.cli.registry`): the library's own
(:mod:`riemann_tre.cli.commands`, :mod:`riemann_tre.cli.figures`) and the plug-ins of the
entry-point group ``riemann_tre.commands`` (``check`` and ``figures`` from ``paper_checks``).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import NoReturn

from riemann_tre.cli import options
from riemann_tre.cli.registry import REGISTRY, CommandRegistry
from riemann_tre.core.errors import PrecisionError, RiemannTREError


class UsageError(Exception):
    """Bad command-line input (exit status 2)."""


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line with status 2 and for which every token
    that starts like a negative number (``-1``, ``-1e-12``, ``-.5``) is a value: no option of
    ``riemann-tre`` looks like a number, so nothing is ambiguous (argparse's own rule, with
    its pattern widened from ``-1`` and ``-.5`` to every numeric spelling)."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self._negative_number_matcher = options.NEGATIVE_NUMBER

    def error(self, message: str) -> NoReturn:  # one line, status 2, no usage dump
        raise UsageError(f"{self.prog}: {message}")


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("riemann_tre")
    except PackageNotFoundError:  # pragma: no cover - running from a source tree
        return "unknown"


def commands() -> CommandRegistry:
    """The registry with the built-in commands and the installed plug-ins loaded."""
    from riemann_tre.cli import commands as _commands  # noqa: F401  (register on import)
    from riemann_tre.cli import figures as _figures  # noqa: F401
    from riemann_tre.cli import work_commands as _work  # noqa: F401

    REGISTRY.load_plugins()
    return REGISTRY


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The parser of ``riemann-tre`` with one sub-parser per registered command.

    With ``only``, the options of that command alone are configured (the others keep their
    names and help): configuring a command may import what it computes with, and
    ``riemann-tre verify`` runs the independent checker without loading the mathematics."""
    limits = ", ".join(f"{k} in [{lo}, {hi}]" for k, (lo, hi) in options.LIMITS.items())
    parser = _Parser(
        prog="riemann-tre",
        description="The complex geometry of the tennis racket effect, at arbitrary precision. "
                    "`riemann-tre COMMAND --help` describes each command.",
        epilog=f"Numbers are plain ASCII decimals (12.54, -1e-12, .5, 3/4; no '_', no other "
               f"digits, decimal exponents up to {options.MAX_EXPONENT}); --dps in "
               f"[{options.MIN_DPS}, {options.MAX_DPS}]; {limits}. Angles are in radians, "
               "times in seconds (with SI moments and momenta). Bad input: exit status 2 and "
               "one line on stderr.")
    parser.add_argument("--version", action="version", version=f"riemann-tre {_version()}",
                        help="print the version and exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for cmd in commands():
        sp = sub.add_parser(cmd.name, help=cmd.help, description=cmd.help)
        sp.add_argument("--dps", type=options.dps, default=30,
                        help=f"decimal digits of the results (default 30, at most "
                             f"{options.MAX_DPS})")
        fmt = sp.add_mutually_exclusive_group()
        fmt.add_argument("--json", action="store_true", help="print one JSON object on stdout")
        fmt.add_argument("--markdown", action="store_true",
                         help="print the table as Markdown (the commands that print tables)")
        if only is None or cmd.name == only:
            cmd.configure(sp)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``riemann-tre`` with ``argv`` (default ``sys.argv[1:]``); return the exit status."""
    args = list(sys.argv[1:] if argv is None else argv)
    # the command is the first word (the options before it are the top level's: --help,
    # --version); configure only it
    parser = build_parser(args[0] if args and args[0] in commands().names() else None)
    name = ""
    try:
        try:
            ns = parser.parse_args(args)
        except SystemExit as exc:  # --help, --version: argparse printed and exits
            return exc.code if isinstance(exc.code, int) else 0
        if ns.command is None:
            raise UsageError("riemann-tre: a COMMAND is required (riemann-tre --help lists "
                             f"them: {', '.join(REGISTRY.names())})")
        name = ns.command
        out = REGISTRY[name].run(ns)
    except UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except PrecisionError as exc:
        more = min(options.MAX_DPS, 2 * ns.dps)
        hint = (f"; retry with a higher --dps (e.g. --dps {more})" if more > ns.dps else "")
        print(f"riemann-tre {name}: {_one_line(exc)}{hint}", file=sys.stderr)
        return 2
    except RiemannTREError as exc:
        print(f"riemann-tre {name}: {_one_line(exc)}", file=sys.stderr)
        return 2
    except OSError as exc:  # --out into a folder that cannot be written, ...
        where = f"cannot write {exc.filename}: " if exc.filename else ""
        print(f"riemann-tre {name}: {where}{exc.strerror or _one_line(exc)}", file=sys.stderr)
        return 2
    if out.preformatted:
        text = out.text
    elif ns.json:
        text = json.dumps(out.data, indent=2)
    elif ns.markdown and out.markdown is not None:
        text = out.markdown
    else:
        text = out.text
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:  # the reader went away (riemann-tre check | head): not an error
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second failure
    return out.exit_code


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

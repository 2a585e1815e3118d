"""The one registry of ``riemann-tre`` sub-commands, and the plug-in entry points.

A command is a :class:`Command`: a name, a help line, a function that adds its arguments to an
:class:`argparse.ArgumentParser` and a function that runs it and returns an :class:`Output`.
The library's commands register themselves with :func:`command` when their module is imported;
other distributions add commands through the entry-point group :data:`COMMANDS_GROUP`, each
entry point naming a :class:`Command` object (``paper_checks`` registers ``check`` and
``figures`` that way, so that the library never imports the paper)::

    [project.entry-points."riemann_tre.commands"]
    check = "paper_checks.cli:CHECK"

This module imports nothing of the commands: ``main`` and the command modules import it, and
not each other.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from typing import Any

#: Entry-point group of plug-in commands; each entry point loads to a :class:`Command`.
COMMANDS_GROUP = "riemann_tre.commands"


@dataclass
class Output:
    """What a command produces.

    Attributes
    ----------
    data : dict
        The JSON object printed with ``--json``.
    text : str
        The human-readable output printed otherwise.
    exit_code : int
        The process exit status (0 unless the command says otherwise).
    preformatted : bool
        Print ``text`` in every case (the command chose its format itself, as ``check`` does
        with ``--format``).
    markdown : str or None
        The Markdown printed with ``--markdown`` (``None``: the command has none, and
        ``text`` is printed).
    """

    data: dict[str, Any]
    text: str
    exit_code: int = 0
    preformatted: bool = False
    markdown: str | None = None


Configure = Callable[[argparse.ArgumentParser], None]
Run = Callable[[argparse.Namespace], Output]


@dataclass(frozen=True)
class Command:
    """One sub-command: ``configure`` adds its arguments, ``run`` computes its output."""

    name: str
    help: str
    configure: Configure
    run: Run
    source: str = field(default="riemann_tre", compare=False)


class CommandRegistry:
    """Ordered commands by name; built-in ones first, then the plug-ins."""

    def __init__(self) -> None:
        self._commands: dict[str, Command] = {}

    def add(self, cmd: Command) -> Command:
        """Register ``cmd``; a second command of the same name is an error."""
        if cmd.name in self._commands:
            raise ValueError(f"duplicate riemann-tre command {cmd.name!r} "
                             f"({self._commands[cmd.name].source} and {cmd.source})")
        self._commands[cmd.name] = cmd
        return cmd

    def __getitem__(self, name: str) -> Command:
        return self._commands[name]

    def __contains__(self, name: object) -> bool:
        return name in self._commands

    def __iter__(self) -> Iterator[Command]:
        return iter(self._commands.values())

    def __len__(self) -> int:
        return len(self._commands)

    def names(self) -> list[str]:
        return list(self._commands)

    def load_plugins(self, group: str = COMMANDS_GROUP) -> list[str]:
        """Add the :class:`Command` objects of the entry points of ``group`` not yet known.

        Returns the names added. An entry point that does not load to a :class:`Command` is an
        error (a broken plug-in should be noticed, not skipped).
        """
        added = []
        for ep in sorted(entry_points(group=group), key=lambda e: e.name):
            if ep.name in self._commands:
                continue
            obj = ep.load()
            if not isinstance(obj, Command):
                raise TypeError(f"entry point {ep.name} = {ep.value!r} of group {group!r} is "
                                f"not a riemann_tre.cli.registry.Command")
            if obj.name != ep.name:
                raise ValueError(f"entry point {ep.name!r} names command {obj.name!r}")
            self.add(obj)
            added.append(ep.name)
        return added


#: The commands of ``riemann-tre``.
REGISTRY = CommandRegistry()


def command(name: str, help: str, *, args: Configure) -> Callable[[Run], Run]:
    """Register the decorated ``run(ns) -> Output`` as command ``name`` of :data:`REGISTRY`,
    with ``args(parser)`` adding its arguments."""

    def deco(run: Run) -> Run:
        REGISTRY.add(Command(name, help, args, run, source=run.__module__))
        return run

    return deco

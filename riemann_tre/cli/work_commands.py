"""Commands for long work: ``prove`` and ``verify`` (the certified layer) and ``sweep`` and
``atlas`` (Dask sweeps). Their argument set-up and work live with their layers
(:mod:`riemann_tre.certify.cli`, :mod:`riemann_tre.sweep.cli`); this module registers them."""

from __future__ import annotations

import argparse
import importlib
from collections.abc import Callable
from typing import Any

from riemann_tre.cli.options import LIMITS, bounded_int, number, table
from riemann_tre.cli.registry import Output, command


def _validated(sp: argparse.ArgumentParser) -> None:
    """Give the options that the layers declare as plain ``int``/``float`` the CLI's parsers:
    integers in their documented range (:data:`~riemann_tre.cli.options.LIMITS`), numbers as
    plain ASCII decimals (``int("1_000")`` and ``float("３")`` would pass otherwise)."""
    for action in sp._actions:
        opt = next((o for o in action.option_strings if o in LIMITS), None)
        if opt is not None and action.type is int:
            lo, hi = LIMITS[opt]
            action.type = bounded_int(opt)
            action.help = f"{action.help} (integer in [{lo}, {hi}])"
        elif action.type is float:
            action.type = _float


def _float(text: str) -> float:
    return float(number(text))


def _register(name: str, help: str, layer: str, configure: str,
              run: Callable[[Any, argparse.Namespace], Output]) -> None:
    """Register command ``name`` whose argument set-up is ``layer.configure`` (imported when the
    parser is built) and whose work is ``run(module, ns)``."""

    def args(sp: argparse.ArgumentParser) -> None:
        getattr(importlib.import_module(layer), configure)(sp)
        _validated(sp)

    def go(ns: argparse.Namespace) -> Output:
        return run(importlib.import_module(layer), ns)

    command(name, help, args=args)(go)


def _report(data: tuple[dict[str, Any], str, int]) -> Output:
    return Output(data[0], data[1], exit_code=data[2])


def _summary(d: dict[str, Any]) -> Output:
    return Output(d, table(list(d.items())))


_register("prove", "prove an inequality of the paper over its whole region (Arb branch and "
          "bound, serially or on Dask) and write a certificate; exit 0 proved, 1 fails, 4 "
          "undecided, 3 not confirmed by the independent checker",
          "riemann_tre.sweep.cli", "configure_prove", lambda m, ns: _report(m.prove_command(ns)))
_register("verify", "judge certificates with the independent checker (riemann_tre.judge); exit "
          "0 they stand, 3 one fails, 2 one is malformed or not the statement it names",
          "riemann_tre.cli.verify", "configure_verify",
          lambda m, ns: _report(m.verify_report(ns.certificate, ns.fast)))
_register("sweep", "a quantity over a grid of parameters, on Dask, into a resumable Zarr store",
          "riemann_tre.sweep.cli", "configure_sweep",
          lambda m, ns: _summary(m.run_sweep_command(ns)))
_register("atlas", "compute (or resume) an atlas's sweeps and draw it from the stores",
          "riemann_tre.sweep.cli", "configure_atlas",
          lambda m, ns: _summary(m.run_atlas_command(ns)))
_register("thresholds", "prove the thresholds T(b) of 'for ab large enough' (certified, on Dask, resumable) into a folder", "riemann_tre.sweep.cli", "configure_thresholds", lambda m, ns: _summary(m.run_thresholds_command(ns)))  # noqa: E501

"""Commands for long work: ``prove`` and ``verify`` (the certified layer) and ``sweep`` and
``atlas`` (Dask sweeps). Their argument set-up and work live with their layers
(:mod:`riemann_tre.certify.cli`, :mod:`riemann_tre.sweep.cli`); this module registers them."""

from __future__ import annotations

import argparse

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


def _args_prove(sp: argparse.ArgumentParser) -> None:
    from riemann_tre.certify.cli import configure_prove

    configure_prove(sp)
    _validated(sp)


@command("prove", "prove an inequality of the paper over its whole region (Arb branch and "
         "bound) and write a certificate; exit 0 proved, 1 fails, 4 undecided", args=_args_prove)
def run_prove(ns: argparse.Namespace) -> Output:
    from riemann_tre.certify.cli import prove_report

    data, text, code = prove_report(ns.claim_id, ns.region, ns.out, ns.max_leaves, ns.progress)
    return Output(data, text, exit_code=code)


def _args_verify(sp: argparse.ArgumentParser) -> None:
    from riemann_tre.certify.cli import configure_verify

    configure_verify(sp)
    _validated(sp)


@command("verify", "re-check a certificate without the search; exit 0 it stands, 3 a leaf "
         "fails, 2 malformed or not covering", args=_args_verify)
def run_verify(ns: argparse.Namespace) -> Output:
    from riemann_tre.certify.cli import verify_report

    data, text, code = verify_report(ns.certificate)
    return Output(data, text, exit_code=code)


def _args_sweep(sp: argparse.ArgumentParser) -> None:
    from riemann_tre.sweep.cli import configure_sweep

    configure_sweep(sp)
    _validated(sp)


@command("sweep", "a quantity over a grid of parameters, on Dask, into a resumable Zarr store",
         args=_args_sweep)
def run_sweep(ns: argparse.Namespace) -> Output:
    from riemann_tre.sweep.cli import run_sweep_command

    d = run_sweep_command(ns)
    return Output(d, table(list(d.items())))


def _args_atlas(sp: argparse.ArgumentParser) -> None:
    from riemann_tre.sweep.cli import configure_atlas

    configure_atlas(sp)
    _validated(sp)


@command("atlas", "compute (or resume) an atlas's sweeps and draw it from the stores",
         args=_args_atlas)
def run_atlas(ns: argparse.Namespace) -> Output:
    from riemann_tre.sweep.cli import run_atlas_command

    d = run_atlas_command(ns)
    return Output(d, table(list(d.items())))

"""Sub-commands on the cycles and loops of the Riemann surface: ``period``, ``residue`` and
``monodromy`` (registered in :data:`riemann_tre.cli.registry.REGISTRY` on import).

Each handler parses, asks the :class:`~riemann_tre.api.surface.Surface` for one object and
renders it (:mod:`riemann_tre.cli.render`): the route of a period and its independent check are
:meth:`~riemann_tre.api.surface.Surface.checked_period`'s, the errors of a u-loop's numbers
:meth:`~riemann_tre.api.surface.Surface.continuation`'s."""

from __future__ import annotations

import argparse

from riemann_tre.cli.commands import renderers
from riemann_tre.cli.options import abc, add_abc, bounded_int, limit_help, number, surface
from riemann_tre.cli.registry import Output, command


# --- period ---------------------------------------------------------------------------------
def _args_period(sp: argparse.ArgumentParser) -> None:
    add_abc(sp)
    sp.add_argument("--cycle", choices=["delta", "delta-tilde", "basis"], default="delta",
                    help="delta: the circle round beta and 0 (default); delta-tilde: the "
                         "figure-eight of radius |beta|/2 round beta; basis: the periods of "
                         "delta and sigma (checked by path integration, or for |c/b| < 1e-12 "
                         "by Carlson's duplication)")
    sp.add_argument("--radius", type=number, metavar="R",
                    help="radius of the circle (default: inside the annulus the cycle needs)")


@command("period", "periods of omega over delta, delta-tilde or the homology basis",
         args=_args_period)
def run_period(ns: argparse.Namespace) -> Output:
    s = surface(ns)
    if ns.cycle == "basis":
        return renderers().render(s.basis(dps=ns.dps), abc(ns))
    return renderers().render(s.checked_period(ns.cycle, radius=ns.radius, dps=ns.dps), abc(ns))


# --- residue --------------------------------------------------------------------------------
def _args_residue(sp: argparse.ArgumentParser) -> None:
    add_abc(sp, c_required=False)
    sp.add_argument("--at", choices=["0", "inf"], default="0",
                    help="0: the pole x = 0 of the separatrix c = 0 (default); inf: the point "
                         "at infinity of the upper sheet")


@command("residue", "residues of omega at the pole x = 0 (c = 0) or at infinity",
         args=_args_residue)
def run_residue(ns: argparse.Namespace) -> Output:
    return renderers().render(surface(ns).residue(ns.at, dps=ns.dps), abc(ns))


# --- monodromy ------------------------------------------------------------------------------
def _args_monodromy(sp: argparse.ArgumentParser) -> None:
    from riemann_tre.api.surface import C_LOOP_STEPS

    add_abc(sp)
    sp.add_argument("--loop", choices=["u", "c"], default="u",
                    help="u: continue F(u) round |u| = R (default); c: continue the periods "
                         "while c turns once round 0")
    sp.add_argument("--radius", type=number, metavar="R",
                    help="loop radius (u-loop: required, 0 < R < min(1, |alpha|); c-loop: the "
                         "circle of delta, default inside its annulus)")
    sp.add_argument("--turns", type=bounded_int("--turns"), default=1, metavar="N",
                    help=limit_help("--turns", "u-loop: number of turns (default 1)"))
    sp.add_argument("--steps", type=bounded_int("--steps"), default=C_LOOP_STEPS, metavar="N",
                    help=limit_help("--steps", "c-loop: continuation steps (default "
                                               f"{C_LOOP_STEPS})"))


@command("monodromy", "continuation of F round a u-loop, or of the periods round a c-loop",
         args=_args_monodromy)
def run_monodromy(ns: argparse.Namespace) -> Output:
    from riemann_tre.core.errors import ParameterError

    s = surface(ns)
    if ns.loop == "u":
        if ns.radius is None:
            raise ParameterError("--loop u needs --radius R (0 < R < min(1, |alpha|))")
        return renderers().render(s.continuation(ns.radius, ns.turns, dps=ns.dps), abc(ns))
    cl = s.c_loop(ns.steps, radius=ns.radius, dps=ns.dps)
    return renderers().c_loop(cl, abc(ns), ns.dps)

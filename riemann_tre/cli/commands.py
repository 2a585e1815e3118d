"""The library's sub-commands of ``riemann-tre`` (registered in
:data:`riemann_tre.cli.registry.REGISTRY` on import).

Named bodies (``riemann-tre body racket``) come from the entry-point group
``riemann_tre.bodies`` (:meth:`riemann_tre.api.body.Body.named`); the bounds printed next to
the twist defect and the approximations next to the flips from the group
``riemann_tre.annotations`` (:mod:`riemann_tre.effects.annotations`, rendered by
:func:`riemann_tre.cli.render.annotation_fields`): the library knows no printed value.

Each handler parses, calls :mod:`riemann_tre.api` and renders what it returns
(:func:`riemann_tre.cli.render.render`); none computes.
"""

from __future__ import annotations

import argparse
from types import ModuleType

from riemann_tre.cli.options import (
    LIMITS,
    abc,
    add_abc,
    bounded_int,
    limit_help,
    number,
    surface,
)
from riemann_tre.cli.registry import Output, command

RAD = "rad"  # the unit of angles (riemann_tre.cli.render.RAD)


def renderers() -> ModuleType:
    """:mod:`riemann_tre.cli.render`, imported when a command runs: it imports the API and the
    mathematics, which ``riemann-tre verify`` (the independent checker alone) must not load."""
    from riemann_tre.cli import render

    return render


# --- F, dphi --------------------------------------------------------------------------------
def _args_F(sp: argparse.ArgumentParser) -> None:
    add_abc(sp)
    sp.add_argument("--u", type=number, required=True, metavar="U",
                    help="lower end of the integral, max(0, beta) <= u <= 1")


@command("F", "F(u) = int_u^1 omega (Eq. 5), by Carlson/Arb", args=_args_F)
def run_F(ns: argparse.Namespace) -> Output:
    return renderers().render(surface(ns).F(ns.u, dps=ns.dps),
                              {"quantity": "F(u)", **abc(ns), "u": ns.u},
                              units={"value": RAD, "error": RAD})


def _args_dphi(sp: argparse.ArgumentParser) -> None:
    add_abc(sp)
    sp.add_argument("--eps", type=number, required=True, metavar="EPS",
                    help="twist defect in [0, pi/2], in radians")


@command("dphi", "Delta phi(eps) = F(sin^2 eps) (Eq. 2 = Eq. 3)", args=_args_dphi)
def run_dphi(ns: argparse.Namespace) -> Output:
    return renderers().render(surface(ns).delta_phi(ns.eps, dps=ns.dps),
                              {"quantity": "Delta phi(eps)", **abc(ns), "eps": ns.eps},
                              units={"eps": RAD, "value": RAD, "error": RAD})


# --- body -----------------------------------------------------------------------------------
def _args_body(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("name", nargs="?", help="a named body (the installed catalogues; with "
                    "paper_checks: racket, book, phone, wingnut or skateboard of Table 1)")
    sp.add_argument("--inertia", nargs=3, type=number, metavar="I",
                    help="three principal moments of inertia, any order (e.g. kg m^2)")
    g = sp.add_mutually_exclusive_group()
    g.add_argument("--momentum", nargs=3, type=number, metavar="L",
                   help="angular momentum J in the body axes of --inertia (e.g. kg m^2/s)")
    g.add_argument("--omega", nargs=3, type=number, metavar="W",
                   help="angular velocity in the body axes of --inertia, in rad/s")


@command("body", "a named body, or principal moments (+ momentum / angular velocity)",
         args=_args_body)
def run_body(ns: argparse.Namespace) -> Output:
    from riemann_tre.api.body import Body, body_names
    from riemann_tre.core.errors import ParameterError

    if ns.name is not None and not ns.name.strip():
        raise ParameterError(f"the body NAME must not be empty; allowed: "
                             f"{', '.join(body_names()) or '(no catalogue installed)'}")
    if (ns.name is None) == (ns.inertia is None):
        raise ParameterError("give either a body NAME or --inertia I1 I2 I3")
    if (ns.momentum or ns.omega) is not None and ns.name:
        raise ParameterError("--momentum/--omega need --inertia (the moments fix the units)")
    b = (Body.named(ns.name) if ns.name else
         Body(ns.inertia, ns.momentum, omega=ns.omega))
    motion = b.period(dps=ns.dps) if b.c is not None else None
    return renderers().render(b, {}, dps=ns.dps, axes=ns.inertia is not None, motion=motion)


# --- twist / flip / monster -----------------------------------------------------------------
# The bounds printed next to the twist defect and the approximations next to the flips are
# what the installed plug-ins say (riemann_tre.effects.annotations), carried by the API's
# Twist, Flip and MonsterFlip as their ``annotation``.
@command("twist", "the tennis racket effect: eps_S with Delta phi(eps_S) = 2 pi (Theorem 1)",
         args=add_abc)
def run_twist(ns: argparse.Namespace) -> Output:
    return renderers().render(surface(ns).twist(dps=ns.dps), abc(ns))


@command("flip", "the Dzhanibekov effect: Delta phi(c) = int_0^1 omega for c > 0", args=add_abc)
def run_flip(ns: argparse.Namespace) -> Output:
    return renderers().render(surface(ns).flip(dps=ns.dps), abc(ns))


@command("monster", "the Monster flip: eps with tilde Delta phi(eps) = 2 pi (Eq. 7)",
         args=add_abc)
def run_monster(ns: argparse.Namespace) -> Output:
    return renderers().render(surface(ns).monster(dps=ns.dps), abc(ns))


# --- hbound ---------------------------------------------------------------------------------
def _args_hbound(sp: argparse.ArgumentParser) -> None:
    from riemann_tre.api.surface import SCAN_GRID

    add_abc(sp)
    sp.add_argument("--u0", type=number, default="0.5", metavar="U0",
                    help="right end of the interval (|beta|, u0), 0 < u0 < 1 (default 1/2)")
    sp.add_argument("--grid", type=bounded_int("--grid"), default=SCAN_GRID, metavar="N",
                    help=limit_help("--grid", "log-grid points before refinement (default "
                                              f"{SCAN_GRID})"))


@command("hbound", "sup of |h|, |h1|, |h2| over (|beta|, u0) against the bounds of Sup. Sec. III",
         args=_args_hbound)
def run_hbound(ns: argparse.Namespace) -> Output:
    hb = surface(ns).hbound(ns.u0, grid=ns.grid, dps=ns.dps)
    return renderers().render(hb, {**abc(ns), "u0": ns.u0})


# The commands on the cycles and loops of the surface register on import.
from riemann_tre.cli import surface_commands as _surface_commands  # noqa: E402, F401

__all__ = ["LIMITS"]

r"""The Arb constants of one parameter set at one precision, where every closed form of F starts.

:class:`CarlsonConstants` holds the balls of ``a, b, c``, ``alpha, beta`` (Eq. 4) and the
parameter-only pieces of Carlson's form (:mod:`.carlson`) and of the Landen sequence
(:mod:`.agm`); :func:`carlson_constants` builds them once per (exact inputs, precision).
Both closed forms import them from here, so that neither needs the other's module for them.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import flint
import mpmath

from riemann_tre.core.numbers import remember
from riemann_tre.geometry.params import Parameters, alpha_beta

__all__ = ["CarlsonConstants", "carlson_constants", "density_ball", "params_arb"]


def _param_key(p: Parameters) -> tuple[Any, ...] | None:
    """A hashable key for the exact inputs of ``p`` (``None`` if they are not hashable)."""
    key = (type(p.a_in), p.a_in, type(p.b_in), p.b_in, type(p.c_in), p.c_in)
    try:
        hash(key)
    except TypeError:
        return None
    return key


class CarlsonConstants:
    """The Arb balls of ``a, b, c`` and of the parameter-only pieces of Eq. :eq:`F-carlson` at
    one precision. Built once per (parameters, precision) by :func:`carlson_constants`:
    parsing three decimal strings and the five operations below cost as much as an elliptic
    integral at low precision. Each ball is the result of exactly the operations
    ``F_arb`` used to repeat at every call, so the values are bit for bit the same."""

    __slots__ = ("a", "b", "c", "alpha", "beta", "one_alpha", "one_beta", "prod", "k1")

    def __init__(self, p: Parameters) -> None:
        a, b, c = p.arb()
        self.a, self.b, self.c = a, b, c
        self.alpha, self.beta = alpha_beta(a, b, c)
        self.one_alpha, self.one_beta = 1 - self.alpha, 1 - self.beta
        self.prod = self.one_beta * self.one_alpha
        self.k1 = 2 * (1 - b) / b


_CONSTS: dict[Any, CarlsonConstants] = {}


def _cached(cache: dict[Any, Any], p: Parameters, build: Callable[[Parameters], Any],
            *extra: Any) -> Any:
    """``build(p)``, remembered in ``cache`` per exact inputs of ``p`` (and ``extra``).

    The same ``Parameters`` object is found first by its identity (a key of ints, checked
    with ``is``: the entry holds ``p``, so its id cannot be reused meanwhile); another object
    with the same inputs by the key of its inputs, which costs a tuple and its hash more."""
    fast = (id(p), *extra)
    hit = cache.get(fast)
    if hit is not None and hit[0] is p:
        return hit[1]
    pk = _param_key(p)
    if pk is None:
        return build(p)
    key = (pk, *extra) if extra else pk
    got = cache.get(key)
    if got is None:
        got = remember(cache, key, build(p))
    remember(cache, fast, (p, got))
    return got


def carlson_constants(p: Parameters) -> CarlsonConstants:
    """:class:`CarlsonConstants` of ``p`` at the current flint (and mpmath) precision, cached."""
    # mpmath's precision is part of the key: to_arb rounds mpmath inputs at mpmath's precision
    got: CarlsonConstants = _cached(_CONSTS, p, CarlsonConstants, flint.ctx.prec, mpmath.mp.prec)
    return got


def params_arb(p: Parameters) -> tuple[flint.arb, flint.arb, flint.arb]:
    """``(a, b, c)`` as Arb balls from the exact inputs."""
    k = carlson_constants(p)
    return k.a, k.b, k.c


def density_ball(k: CarlsonConstants, u: flint.arb) -> flint.arb:
    """The density ``(1 - b u) / (b sqrt(P(u)))`` of omega (Eq. 3) at the ball ``u``, from
    :class:`CarlsonConstants` (:func:`.carlson.omega_density_arb` from the parameters)."""
    P = u * (u - k.beta) * (1 - u) * (u - k.alpha)
    return (1 - k.b * u) / (k.b * P.sqrt())

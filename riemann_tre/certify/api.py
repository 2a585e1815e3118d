"""One call from parameters to a certificate: what ``Surface(...).prove(...)`` delegates to.

>>> cert = prove_claim("h_bound", "12.54", "0.06", "-1/1000000", u=("beta", "1/2"))
>>> cert.verdict, cert.verify()
('proved', 0)
>>> prove_claim("h_bound", "12.54", "0.06", c="theorem1").data["region"]["u0"]
['1/2', '1/2']
"""

from __future__ import annotations

from typing import Any

from riemann_tre.certify.bnb import prove
from riemann_tre.certify.certificate import Certificate
from riemann_tre.certify.registry import build
from riemann_tre.core.errors import ParameterError

__all__ = ["prove_claim"]

#: Claims whose region may be given a single c (others are stated on Theorem 1's c range).
_TAKES_C = ("h_bound",)


def prove_claim(claim_id: str, a: Any, b: Any, c: Any = "theorem1", *,
                u: tuple[Any, Any] | None = None, max_leaves: int = 20000,
                **region: Any) -> Certificate:
    r"""Prove ``claim_id`` for the body ``(a, b)`` and return its
    :class:`~riemann_tre.certify.certificate.Certificate`.

    Parameters
    ----------
    claim_id : str
        One of :func:`~riemann_tre.certify.registry.ids`.
    a, b : exact rationals (int, Fraction, decimal or ``"p/q"`` string), or ``(lo, hi)``
    c : exact rational, ``(lo, hi)``, or ``"theorem1"`` (default)
        ``"theorem1"``: the whole range :math:`|c| \le b e^{-2\pi\sqrt{ab} - M(u_0)}`;
        otherwise (``h_bound`` only) the given value or interval of :math:`c`.
    u : (lower, upper), optional
        ``lower`` must be ``"beta"`` (the claims start at :math:`|c/b|`); ``upper`` is
        :math:`u_0`.
    **region
        Further region keys (``X``, ``K``, ``s_min``).
    """
    reg: dict[str, Any] = {"a": a, "b": b, **region}
    if u is not None:
        lo, hi = u
        if not (isinstance(lo, str) and lo.lower() in ("beta", "|beta|")):
            raise ParameterError("the lower end of u must be 'beta' (|c/b|)")
        reg["u0"] = hi
    if not (isinstance(c, str) and c == "theorem1"):
        if claim_id not in _TAKES_C:
            raise ParameterError(f"{claim_id} is stated on Theorem 1's c range; use c='theorem1'")
        reg["c"] = c
    return prove(build(claim_id, reg), max_leaves=max_leaves).certificate()

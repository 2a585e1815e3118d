r"""Eq. (1) derived from Euler's equations (Sup. Sec. II), symbolically with sympy.

The conventions (space axis :math:`Z` along :math:`\mathbf J`, body components
:math:`J_x = -J\sin\theta\cos\psi`, :math:`J_y = J\sin\theta\sin\psi`,
:math:`J_z = J\cos\theta`) and the system :eq:`euler-angles` are those of
:mod:`riemann_tre.mechanics.euler`; :func:`derive_eq1` checks that the system follows from
:math:`d\mathbf J/dt = \mathbf J\times\boldsymbol\Omega` and the kinematics, and derives

.. math::

    \Big(\frac{d\psi}{d\phi}\Big)^2 = \frac{(a + b\cos^2\psi)(c + b\cos^2\psi)}
    {(1 - b\cos^2\psi)^2} \qquad \text{(Eq. 1)}.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

__all__ = ["Eq1Derivation", "derive_eq1"]


@dataclass(frozen=True)
class Eq1Derivation:
    r"""The derivation of Eq. (1) from Euler's equations (Sup. Sec. II), with its checks.

    Attributes
    ----------
    symbols : dict
        The sympy symbols: ``I_x, I_y, I_z, J, a, b, c, theta, psi``.
    theta_dot, phi_dot, psi_dot : sympy.Expr
        The system :eq:`euler-angles` as printed.
    dpsi_dphi : sympy.Expr
        :math:`(a + b\cos^2\psi)\cos\theta/(1 - b\cos^2\psi)`.
    c_expr : sympy.Expr
        :math:`c = a - \sin^2\theta\,(a + b\cos^2\psi)`.
    cos2_theta : sympy.Expr
        :math:`(c + b\cos^2\psi)/(a + b\cos^2\psi)`.
    dpsi_dphi_squared : sympy.Expr
        The right-hand side of Eq. (1) squared,
        :math:`(a + b\cos^2\psi)(c + b\cos^2\psi)/(1 - b\cos^2\psi)^2`.
    checks : dict of str to sympy.Expr
        Each difference that must vanish, simplified.
    verified : bool
        True only when every entry of ``checks`` simplified to exactly 0.
    """

    symbols: dict[str, sp.Symbol]
    theta_dot: sp.Expr
    phi_dot: sp.Expr
    psi_dot: sp.Expr
    dpsi_dphi: sp.Expr
    c_expr: sp.Expr
    cos2_theta: sp.Expr
    dpsi_dphi_squared: sp.Expr
    checks: dict[str, sp.Expr]
    verified: bool


def derive_eq1() -> Eq1Derivation:
    r"""Derive Eq. (1) of the main text from Euler's equations (Sup. Sec. II), symbolically.

    Steps, each checked by ``sympy.simplify`` to an exact 0:

    1. ``theta_dot``, ``phi_dot``, ``psi_dot`` of :eq:`euler-angles` follow from the body
       equations :eq:`euler-body` and the kinematics :math:`\boldsymbol\Omega\cdot\mathbf Z =
       \dot\phi + \dot\psi\cos\theta`, :math:`\Omega_z = \dot\phi\cos\theta + \dot\psi`;
       conversely the chain rule applied to :math:`\mathbf J(\theta, \psi)` with these rates
       reproduces :math:`\mathbf J\times\boldsymbol\Omega` (all three components: this fixes the
       sign convention).
    2. With :math:`I_x = I_y/(1-b)`, :math:`I_z = I_y/(1+a)`:
       :math:`d\psi/d\phi = \dot\psi/\dot\phi = (a + b\cos^2\psi)\cos\theta/(1 - b\cos^2\psi)`.
    3. :math:`c = 2I_yH/J^2 - 1 = a - \sin^2\theta(a + b\cos^2\psi)`, hence
       :math:`\cos^2\theta = (c + b\cos^2\psi)/(a + b\cos^2\psi)`.
    4. Eq. (1): :math:`(d\psi/d\phi)^2 = (a+b\cos^2\psi)(c+b\cos^2\psi)/(1-b\cos^2\psi)^2`.
    5. The time element :eq:`time-element` used by :func:`~riemann_tre.mechanics.euler.period`.

    Returns
    -------
    Eq1Derivation

    Examples
    --------
    >>> d = derive_eq1()
    >>> d.verified
    True
    >>> d.dpsi_dphi
    (a + b*cos(psi)**2)*cos(theta)/(-b*cos(psi)**2 + 1)
    """
    Ix, Iy, Iz, J = sp.symbols("I_x I_y I_z J", positive=True)
    a, b, c = sp.symbols("a b c", real=True)
    th, ps = sp.symbols("theta psi", real=True)
    sin, cos = sp.sin, sp.cos

    Jv = sp.Matrix([-J * sin(th) * cos(ps), J * sin(th) * sin(ps), J * cos(th)])
    Om = sp.Matrix([Jv[0] / Ix, Jv[1] / Iy, Jv[2] / Iz])
    dJ = Jv.cross(Om)  # body frame: dJ/dt = J x Omega
    Zb = Jv / J  # the space axis Z seen in the body frame

    theta_dot = J * (1 / Iy - 1 / Ix) * sin(th) * sin(ps) * cos(ps)
    phi_dot = J * (sin(ps) ** 2 / Iy + cos(ps) ** 2 / Ix)
    psi_dot = J * (1 / Iz - sin(ps) ** 2 / Iy - cos(ps) ** 2 / Ix) * cos(th)

    checks: dict[str, sp.Expr] = {}
    # 1. kinematics: Omega = phi' Z + theta' N + psi' z, N perpendicular to Z and z
    phi_k = (Om.dot(Zb) - cos(th) * Om[2]) / sin(th) ** 2
    checks["phi_dot (kinematics)"] = sp.simplify(phi_k - phi_dot)
    checks["psi_dot (kinematics)"] = sp.simplify(Om[2] - phi_k * cos(th) - psi_dot)
    checks["theta_dot (dJ_z/dt)"] = sp.simplify(-dJ[2] / (J * sin(th)) - theta_dot)
    chain = Jv.diff(th) * theta_dot + Jv.diff(ps) * psi_dot - dJ
    for k, label in enumerate("xyz"):
        checks[f"dJ_{label}/dt = (J x Omega)_{label}"] = sp.simplify(chain[k])

    # 2.-4. in the parameters a, b, c
    sub = {Ix: Iy / (1 - b), Iz: Iy / (1 + a)}
    C2 = cos(ps) ** 2
    dpsi_dphi = (a + b * C2) * cos(th) / (1 - b * C2)
    checks["dpsi/dphi"] = sp.simplify((psi_dot / phi_dot).subs(sub) - dpsi_dphi)
    H = (Jv[0] ** 2 / Ix + Jv[1] ** 2 / Iy + Jv[2] ** 2 / Iz) / 2
    c_expr = a - sin(th) ** 2 * (a + b * C2)
    c_of_angles = (2 * Iy * H / J**2 - 1).subs(sub)
    checks["c = a - sin^2(theta)(a + b cos^2 psi)"] = sp.simplify(c_of_angles - c_expr)
    cos2_theta = (c + b * C2) / (a + b * C2)
    checks["cos^2 theta"] = sp.simplify(cos2_theta.subs(c, c_expr) - cos(th) ** 2)
    rhs_sq = (a + b * C2) * (c + b * C2) / (1 - b * C2) ** 2
    checks["Eq. (1) squared"] = sp.simplify(dpsi_dphi**2 - rhs_sq.subs(c, c_expr))

    # 5. time element with x = cos^2 psi
    x = C2
    P = x * (x + c_expr / b) * (1 - x) * (x + a / b)
    dxdt = sp.diff(x, ps) * psi_dot
    checks["(dx/dt)^2 = 4 (J b/I_y)^2 P(x)"] = sp.simplify(
        (dxdt**2).subs(sub) - 4 * (J * b / Iy) ** 2 * P
    )
    checks["dphi/dt = (J/I_y)(1 - b x)"] = sp.simplify(phi_dot.subs(sub) - J / Iy * (1 - b * x))

    verified = all(sp.S(v) == 0 for v in checks.values())
    symbols = {"I_x": Ix, "I_y": Iy, "I_z": Iz, "J": J, "a": a, "b": b, "c": c,
               "theta": th, "psi": ps}
    return Eq1Derivation(symbols, theta_dot, phi_dot, psi_dot, dpsi_dphi, c_expr, cos2_theta,
                         rhs_sq, checks, verified)

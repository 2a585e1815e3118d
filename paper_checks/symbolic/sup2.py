r"""Exact (sympy) check of Eq. (1) from Euler's equations (Sup. Sec. II).

``check_euler_reduction()`` returns a :class:`~riemann_tre.claims.Verdict` built by
``conclude``; its optional arguments are the claimed formulas
(default: as printed).
"""

from __future__ import annotations

import sympy as sp

from riemann_tre.claims import Verdict
from riemann_tre.symbolic.curve import a, b, c
from riemann_tre.symbolic.prover import Step, prove_equal

from ._common import conclude, psi, theta

__all__ = ["check_euler_reduction"]


# ---------------------------------------------------------------------------------------
# 12. Euler's system -> Eq. (1)
# ---------------------------------------------------------------------------------------
def check_euler_reduction(
    dpsi_dphi: sp.Expr | None = None,
    c_formula: sp.Expr | None = None,
    dpsi_dphi_squared: sp.Expr | None = None,
) -> Verdict:
    r"""Eq. (1) from Euler's system (Sup. Sec. II).

    From :math:`\dot\phi=J(\sin^2\psi/I_y+\cos^2\psi/I_x)`,
    :math:`\dot\psi=J(1/I_z-\sin^2\psi/I_y-\cos^2\psi/I_x)\cos\theta`,
    :math:`a=I_y/I_z-1`, :math:`b=1-I_y/I_x`, :math:`c=2I_yH/J^2-1`,
    :math:`H=\sum_k J_k^2/(2I_k)`, :math:`J_x=-J\sin\theta\cos\psi`,
    :math:`J_y=J\sin\theta\sin\psi`, :math:`J_z=J\cos\theta`:

    * :math:`d\psi/d\phi=\dot\psi/\dot\phi=(a+b\cos^2\psi)\cos\theta/(1-b\cos^2\psi)`;
    * :math:`c=a-\sin^2\theta(a+b\cos^2\psi)`, hence
      :math:`\cos^2\theta=(c+b\cos^2\psi)/(a+b\cos^2\psi)`;
    * :math:`(d\psi/d\phi)^2=(a+b\cos^2\psi)(c+b\cos^2\psi)/(1-b\cos^2\psi)^2`;
    * consistency: with :math:`\dot\theta=J(1/I_y-1/I_x)\sin\theta\sin\psi\cos\psi`,
      :math:`dc/dt=0` along the flow.

    Parameters
    ----------
    dpsi_dphi, c_formula, dpsi_dphi_squared : sympy expressions, optional
        Claimed formulas in ``a, b, c, theta, psi`` (module symbols; default: printed).
    """
    Ix, Iy, Iz, J = sp.symbols("I_x I_y I_z J", positive=True)
    C2 = sp.cos(psi) ** 2
    claimed1 = dpsi_dphi if dpsi_dphi is not None else (a + b * C2) * sp.cos(theta) / (1 - b * C2)
    claimed2 = c_formula if c_formula is not None else a - sp.sin(theta) ** 2 * (a + b * C2)
    claimed3 = (
        dpsi_dphi_squared
        if dpsi_dphi_squared is not None
        else ((a + b * C2) * (c + b * C2) / (1 - b * C2) ** 2)
    )
    phys = {a: Iy / Iz - 1, b: 1 - Iy / Ix}
    thdot = J * (1 / Iy - 1 / Ix) * sp.sin(theta) * sp.sin(psi) * sp.cos(psi)
    phidot = J * (sp.sin(psi) ** 2 / Iy + sp.cos(psi) ** 2 / Ix)
    psidot = J * (1 / Iz - sp.sin(psi) ** 2 / Iy - sp.cos(psi) ** 2 / Ix) * sp.cos(theta)
    Jx = -J * sp.sin(theta) * sp.cos(psi)
    Jy = J * sp.sin(theta) * sp.sin(psi)
    Jz = J * sp.cos(theta)
    H = Jx**2 / (2 * Ix) + Jy**2 / (2 * Iy) + Jz**2 / (2 * Iz)
    c_phys = 2 * Iy * H / J**2 - 1
    text = "I_x, I_y, I_z, J > 0; theta, psi real; a, b expressed through the I's"
    pts = [
        {
            Ix: 3,
            Iy: 2,
            Iz: sp.Rational(1, 2),
            J: sp.Rational(7, 5),
            theta: sp.Rational(1, 3),
            psi: sp.Rational(2, 5),
        },
        {Ix: 10, Iy: 9, Iz: 1, J: 1, theta: sp.Rational(5, 4), psi: sp.Rational(-7, 3)},
    ]

    def eq(lhs: sp.Expr, rhs: sp.Expr, label: str) -> Step:
        return prove_equal(lhs, rhs, points=pts, assumptions=text, label=label)

    st1 = eq(psidot / phidot, claimed1.subs(phys), "psi'/phi' == dpsi/dphi (claimed)")
    st2 = eq(c_phys, claimed2.subs(phys), "2 I_y H/J^2 - 1 == c (claimed formula)")
    cos2 = (c + b * C2) / (a + b * C2)
    st3 = eq(
        sp.cos(theta) ** 2,
        cos2.subs(c, c_phys).subs(phys),
        "cos^2 theta == (c+b cos^2 psi)/(a+b cos^2 psi)",
    )
    st4 = eq(
        (psidot / phidot) ** 2, claimed3.subs(c, c_phys).subs(phys), "(dpsi/dphi)^2 == claimed"
    )
    dcdt = sp.diff(c_phys, theta) * thdot + sp.diff(c_phys, psi) * psidot
    st5 = eq(dcdt, sp.Integer(0), "dc/dt == 0 along Euler's system")
    return conclude(
        "euler_reduction",
        r"Sup. Sec. II: d\psi/d\phi = (a+b cos^2\psi) cos\theta/(1-b cos^2\psi), "
        r"c = a - sin^2\theta (a+b cos^2\psi), hence Eq. (1): (d\psi/d\phi)^2 = "
        r"(a+b cos^2\psi)(c+b cos^2\psi)/(1-b cos^2\psi)^2.",
        [st1, st2, st3, st4, st5],
    )



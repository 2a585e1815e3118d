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

__all__ = ["check_euler_reduction", "check_reduced_phase_space_saddles"]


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




# ---------------------------------------------------------------------------------------
# The reduced phase space of Fig. 2: the saddles and the separatrix
# ---------------------------------------------------------------------------------------
def check_reduced_phase_space_saddles() -> Verdict:
    r"""Fig. 2 (main text): in the plane :math:`(\psi, v = d\psi/d\phi)` the trajectories are
    the level sets of the first integral read off Eq. (1),

    .. math:: C(\psi, v) = \frac{v^2(1 - b\cos^2\psi)^2}{a + b\cos^2\psi} - b\cos^2\psi = c,

    its fixed points are the critical points of :math:`C`: :math:`v = 0` and
    :math:`\sin 2\psi = 0` (the flow is :math:`g\,(\partial C/\partial v, -\partial
    C/\partial\psi)` with :math:`g = (a + b\cos^2\psi)/(2(1 - b\cos^2\psi)^2) > 0`, since
    :math:`\psi' = v`). At :math:`\psi = \pi/2 + k\pi` the Hessian has determinant
    :math:`-4b/a < 0` (saddles: the unstable points, on the level :math:`c = 0`), at
    :math:`\psi = k\pi` a positive one (centres, :math:`c = -b`); consecutive saddles are
    :math:`\pi` apart. On :math:`c = 0`, :math:`v^2 = b\cos^2\psi\,(a + b\cos^2\psi)/(1 -
    b\cos^2\psi)^2` vanishes only where :math:`\cos\psi = 0`, so its branch :math:`v > 0` on
    :math:`(\pi/2, 3\pi/2)` is one trajectory with no fixed point, ending at the two saddles:
    the separatrix connects them."""
    v = sp.Symbol("v", real=True)
    k2 = sp.cos(psi) ** 2
    C = v**2 * (1 - b * k2) ** 2 / (a + b * k2) - b * k2
    st1 = prove_equal((C + b * k2) * (a + b * k2) / (1 - b * k2) ** 2,
                      v**2, assumptions="0 < b < 1, a > 0",
                      label="C(psi, v) = c <=> v^2 = (a + b cos^2)(c + b cos^2)/(1 - b cos^2)^2 "
                            "(Eq. 1 squared)")
    grad_v = sp.diff(C, v)
    st2 = prove_equal((a + b * k2) / (2 * (1 - b * k2) ** 2) * grad_v, v,
                      label="g dC/dv = v = psi' with g = (a + b cos^2)/(2(1 - b cos^2)^2) > 0: "
                            "the flow is g (dC/dv, -dC/dpsi), fixed where v = 0 and dC/dpsi = 0")
    st3 = prove_equal(sp.diff(C, psi).subs(v, 0), b * sp.sin(2 * psi),
                      label="dC/dpsi at v = 0 = b sin(2 psi): zero iff psi = k pi/2")
    hess = sp.Matrix([[sp.diff(C, psi, 2), sp.diff(C, psi, v)],
                      [sp.diff(C, v, psi), sp.diff(C, v, 2)]]).subs(v, 0)
    det_saddle = sp.simplify(hess.det().subs(psi, sp.pi / 2))
    det_centre = sp.simplify(hess.det().subs(psi, 0))
    st4 = prove_equal(det_saddle, -4 * b / a,
                      label="det Hessian at (pi/2, 0) = -4b/a < 0: a saddle")
    st5 = prove_equal(det_centre, 4 * b * (1 - b) ** 2 / (a + b),
                      label="det Hessian at (0, 0) = 4b(1-b)^2/(a+b) > 0: a centre")
    st6 = prove_equal(C.subs({v: 0, psi: sp.pi / 2}), 0,
                      label="C(pi/2, 0) = 0: the saddles lie on the separatrix c = 0")
    st7 = prove_equal(sp.cos(psi + sp.pi) ** 2, k2,
                      label="cos^2(psi + pi) = cos^2 psi: C is pi-periodic in psi, so the "
                            "saddles psi = pi/2 + k pi are pi apart")
    v2 = (b * k2) * (a + b * k2) / (1 - b * k2) ** 2
    st8 = prove_equal(C.subs(v, sp.sqrt(v2)), 0,
                      label="on c = 0, v^2 = b cos^2 (a + b cos^2)/(1 - b cos^2)^2, zero only "
                            "at cos psi = 0 (a + b cos^2 > 0)")
    return conclude("reduced_phase_space_saddles", "Fig. 2: consecutive unstable fixed points "
                    "pi apart, connected by the separatrix c = 0", [st1, st2, st3, st4, st5, st6,
                                                                    st7, st8],
                    notes="Fixed points of the flow on the level curves of C are its critical "
                          "points; a non-degenerate critical point with negative Hessian "
                          "determinant is a saddle (unstable), positive a centre.")

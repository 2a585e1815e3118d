r"""An animated GIF of the tennis racket effect: a racket thrown about its intermediate axis.

What is drawn
-------------
The body axes follow the paper (Fig. 1, main text): :math:`z` along the handle (smallest
moment), :math:`y` in the plane of the head (intermediate, unstable axis), :math:`x` normal to
the head (largest moment). The two faces of the head are coloured differently (vermillion on
the :math:`+x` side, sky blue on the :math:`-x` side), so that the half turn of the head about
the handle is visible while the handle makes one full turn about the angular momentum.

Where the motion comes from
---------------------------
1. Initial condition: the symmetric TRE trajectory of Theorem 1,
   :math:`\psi_0 = -\pi/2 + \epsilon_S` with :math:`\epsilon_S` from
   :func:`riemann_tre.effects.tre.twist_defect` for the body's ``(a, b)`` and the chosen ``c``, and
   :math:`\cos\theta_0 = +\sqrt{(c + b\cos^2\psi_0)/(a + b\cos^2\psi_0)}` (Sup. Sec. II; the
   ``+`` sign makes :math:`d\psi/d\phi > 0`). The angular momentum in the body axes is
   :math:`\mathbf J_0 = J(-\sin\theta_0\cos\psi_0, \sin\theta_0\sin\psi_0, \cos\theta_0)`,
   :math:`J = 1`.
2. Motion: Euler's equations integrated in time by
   :func:`riemann_tre.mechanics.euler.integrate_body` (DOP853, ``rtol = 1e-12``), which also
   integrates the Euler angles :math:`\phi(t)`, :math:`\psi(t)` (continuous) and gives
   :math:`\theta = \arccos(J_z/J)`. The throw lasts until
   :math:`\Delta\phi = 2\pi` (located on a cubic spline of :math:`\phi(t)`; then the frames are
   integrated again exactly at their times), where :math:`\psi` has reached
   :math:`\pi/2 - \epsilon_S`.
3. Orientation: from the Euler angles of Sup. Sec. II with the space axis :math:`Z` along
   :math:`\mathbf J`. The paper's components :math:`J_x = -J\sin\theta\cos\psi`,
   :math:`J_y = J\sin\theta\sin\psi`, :math:`J_z = J\cos\theta` are those of the
   :math:`z`-:math:`y`-:math:`z` convention, so the body-to-space rotation is

   .. math::

       R(t) = R_Z(\phi)\,R_Y(\theta)\,R_Z(\psi),

   which satisfies :math:`R^{\mathsf T}\mathbf e_Z = \mathbf J/J` and
   :math:`R^{\mathsf T}\dot R = [\boldsymbol\Omega]_\times` (checked in the tests).

On the page the space axis :math:`Z` (the angular momentum, dashed) is drawn horizontally, as
for a racket spun end over end; faces turned towards the viewer show their own colour.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from riemann_tre.core.errors import ParameterError
from riemann_tre.effects.tre import twist_defect
from riemann_tre.figures.style import RED, paper_style  # (also selects Agg when headless)
from riemann_tre.geometry.params import Parameters
from riemann_tre.mechanics.body import Body
from riemann_tre.mechanics.euler import integrate_body

__all__ = ["Throw", "animate", "body_figure", "euler_angles_figure", "euler_rotation",
           "flip_sequence_figure", "throw"]

#: Colours of the two faces of the head (+x and -x sides) and of the handle.
FRONT = "#D55E00"
BACK = "#56B4E9"
HANDLE = "#6B4226"


def euler_rotation(phi: Any, theta: Any, psi: Any) -> np.ndarray:
    r"""Body-to-space rotation :math:`R_Z(\phi)R_Y(\theta)R_Z(\psi)` (vectorised, shape
    ``(..., 3, 3)``): the Euler angles of Sup. Sec. II with :math:`Z` along :math:`\mathbf J`.

    Examples
    --------
    >>> R = euler_rotation(0.3, 1.1, -0.4)
    >>> Jb = R.T @ np.array([0.0, 0.0, 1.0])  # J / |J| in the body axes
    >>> bool(np.allclose(Jb, [-np.sin(1.1) * np.cos(-0.4), np.sin(1.1) * np.sin(-0.4),
    ...                       np.cos(1.1)]))
    True
    """
    f, t, s = (np.asarray(v, dtype=float) for v in (phi, theta, psi))

    def rz(x: np.ndarray) -> np.ndarray:
        c, n = np.cos(x), np.sin(x)
        o, i = np.zeros_like(x), np.ones_like(x)
        return np.stack([np.stack([c, -n, o], -1), np.stack([n, c, o], -1),
                         np.stack([o, o, i], -1)], -2)

    def ry(x: np.ndarray) -> np.ndarray:
        c, n = np.cos(x), np.sin(x)
        o, i = np.zeros_like(x), np.ones_like(x)
        return np.stack([np.stack([c, o, n], -1), np.stack([o, i, o], -1),
                         np.stack([-n, o, c], -1)], -2)

    out: np.ndarray = rz(f) @ ry(t) @ rz(s)
    return out


@dataclass(frozen=True)
class Throw:
    r"""The symmetric TRE throw of a body, sampled at the animation frames.

    Attributes
    ----------
    body : Body
    params : Parameters
        ``(a, b, c)`` of the throw.
    epsilon : float
        The twist defect :math:`\epsilon_S` of Theorem 1
        (:func:`riemann_tre.effects.tre.twist_defect`).
    psi0, theta0 : float
        Initial Euler angles, :math:`\psi_0 = -\pi/2 + \epsilon_S`.
    J0 : tuple of float
        Initial angular momentum in the principal axes, :math:`|\mathbf J_0| = 1`.
    t, phi, theta, psi : ndarray
        Frame times (from 0 to the time of :math:`\Delta\phi = 2\pi`) and Euler angles.
    R : ndarray, shape (frames, 3, 3)
        Body-to-space rotations, :func:`euler_rotation`.
    J : ndarray, shape (frames, 3)
        Angular momentum in the principal axes.
    drift : dict
        Relative drift of :math:`|\mathbf J|^2` and :math:`2H` (integration evidence).
    """

    body: Body
    params: Parameters
    epsilon: float
    psi0: float
    theta0: float
    J0: tuple[float, float, float]
    t: np.ndarray
    phi: np.ndarray
    theta: np.ndarray
    psi: np.ndarray
    R: np.ndarray
    J: np.ndarray
    drift: dict[str, Any] = field(default_factory=dict, compare=False)

    @property
    def twist(self) -> float:
        r""":math:`\Delta\psi` over the throw (:math:`\pi - 2\epsilon_S` for the symmetric
        trajectory)."""
        return float(self.psi[-1] - self.psi[0])


#: What :func:`throw` and :func:`animate` accept as the thrown body.
BodyLike = Body | Parameters | tuple[Any, Any, Any]


def _resolve_body(body: BodyLike, c: Any) -> tuple[Body, Any]:
    """``(Body, c)`` from a Body (and ``c``), a :class:`Parameters` or an ``(a, b, c)`` triple
    (then the body is :meth:`~riemann_tre.api.body.Body.from_ab` and ``c`` must not be given)."""
    if isinstance(body, Body):
        return body, ("0" if c is None else c)
    if isinstance(body, tuple) and len(body) == 3:
        body = Parameters(*body)
    if isinstance(body, Parameters):
        if c is not None:
            raise ParameterError("give c either in the parameters (a, b, c) or as c, not both")
        return Body.from_ab(body.a_in, body.b_in), body.c_in
    raise ParameterError(f"body must be a Body, Parameters or an (a, b, c) triple, got {body!r}")


def throw(body: BodyLike, c: Any = None, frames: int = 60, *, dps: int = 15) -> Throw:
    r"""The symmetric TRE throw (module docstring) sampled at ``frames`` equally spaced times
    from 0 to :math:`\Delta\phi = 2\pi`.

    Parameters
    ----------
    body : Body, Parameters or (a, b, c)
        A :class:`~riemann_tre.mechanics.body.Body` (then ``c`` is the trajectory), or the
        parameters ``(a, b, c)`` of the throw (the body is
        :meth:`~riemann_tre.api.body.Body.from_ab`).
    c : number, optional
        The trajectory, :math:`-b < c < a`, for a Body; ``0`` (default) is the separatrix, for
        which a symmetric twist always exists.
    frames : int
        At least 2.
    dps : int
        Digits of :math:`\epsilon_S`.

    Raises
    ------
    NoSolutionError
        No symmetric twist for this ``c`` (:func:`riemann_tre.effects.tre.twist_defect`).
    """
    from scipy.interpolate import CubicSpline
    from scipy.optimize import brentq

    if isinstance(frames, bool) or not isinstance(frames, int) or frames < 2:
        raise ParameterError(f"frames must be an integer >= 2, got {frames!r}")
    b, c = _resolve_body(body, c)
    p = b.parameters(c)
    sol = twist_defect(p, dps=dps)
    eps = float(sol.epsilon.value)
    A, B, C = float(b.a), float(b.b), float(p.c_in)
    psi0 = -np.pi / 2 + eps
    x0 = np.cos(psi0) ** 2
    cos_t = np.sqrt(max(0.0, (C + B * x0) / (A + B * x0)))
    theta0 = float(np.arccos(cos_t))
    Jp = (-np.sin(theta0) * np.cos(psi0), np.sin(theta0) * np.sin(psi0), cos_t)
    J_in = b.from_principal(Jp)
    # phi' = (J/I_y)(1 - b cos^2 psi) >= (1 - b)/I_y for J = 1: this bounds the throw's length
    t_bound = 2 * np.pi * float(b.Iy) / (1 - B) * 1.001
    coarse = integrate_body(b, J_in, t_bound, n_points=801)
    tc = np.asarray(coarse.t, dtype=float)
    spline = CubicSpline(tc, np.asarray(coarse.phi, dtype=float))
    t_end = float(brentq(lambda s: float(spline(s)) - 2 * np.pi, 0.0, float(tc[-1]),
                         xtol=1e-14))
    tr = integrate_body(b, J_in, t_end, t_eval=list(np.linspace(0.0, t_end, frames)))
    phi = np.asarray(tr.phi, dtype=float)
    theta = np.asarray(tr.theta, dtype=float)
    psi = np.asarray(tr.psi, dtype=float)
    return Throw(b, p, eps, float(psi0), theta0, (float(Jp[0]), float(Jp[1]), float(Jp[2])),
                 np.asarray(tr.t, dtype=float), phi, theta, psi,
                 euler_rotation(phi, theta, psi), np.asarray(tr.J, dtype=float), tr.drift)


# --- geometry in the body frame -----------------------------------------------------------
@dataclass(frozen=True)
class _Shape:
    faces: list[np.ndarray]  # polygons (k, 3) of the closed part, body frame
    normals: list[np.ndarray]  # outward normals of the faces
    colours: list[str | None]  # None: coloured by the visible side (FRONT / BACK)
    lines: list[np.ndarray]  # polylines (k, 3)
    line_styles: list[dict[str, Any]]
    tip: np.ndarray  # a point whose trail is drawn


def _pad(faces: list[np.ndarray]) -> list[np.ndarray]:
    """Give every polygon the same number of vertices (repeating its last one): mplot3d pads
    ragged polygon lists with uninitialised memory, which can overflow in its projection."""
    n = max(len(f) for f in faces)
    return [np.vstack([f, np.repeat(f[-1:], n - len(f), axis=0)]) for f in faces]


def _racket() -> _Shape:
    """A tennis racket: handle along -z, flat elliptic head in the y-z plane (normal x)."""
    zc, ry, rz = 0.20, 0.125, 0.165  # head centre and semi-axes (m)
    ang = np.linspace(0.0, 2 * np.pi, 49)[:-1]
    rim = np.column_stack([np.zeros_like(ang), ry * np.sin(ang), zc - rz * np.cos(ang)])
    faces: list[np.ndarray] = [rim, rim[::-1].copy()]
    normals: list[np.ndarray] = [np.array([1.0, 0, 0]), np.array([-1.0, 0, 0])]
    colours: list[str | None] = [None, None]
    # handle: a box of cross-section 2w x 2h from z = z0 to z = z1
    w, h, z0, z1 = 0.016, 0.013, -0.45, -0.06
    corners = np.array([[sx * h, sy * w, z] for z in (z0, z1) for sy in (-1, 1)
                        for sx in (-1, 1)])

    def quad(i: int, j: int, k: int, m: int) -> np.ndarray:
        return corners[[i, j, k, m]]

    box = [(quad(0, 1, 3, 2), [0, 0, -1.0]), (quad(4, 6, 7, 5), [0, 0, 1.0]),
           (quad(0, 4, 5, 1), [0, -1.0, 0]), (quad(2, 3, 7, 6), [0, 1.0, 0]),
           (quad(0, 2, 6, 4), [-1.0, 0, 0]), (quad(1, 5, 7, 3), [1.0, 0, 0])]
    for poly, nrm in box:
        faces.append(poly)
        normals.append(np.array(nrm))
        colours.append(HANDLE)
    lines: list[np.ndarray] = [np.vstack([rim, rim[:1]])]
    styles: list[dict[str, Any]] = [dict(color="0.15", lw=2.6)]
    # throat: from the top of the handle to the rim at +-35 degrees from the bottom
    for sgn in (-1, 1):
        a0 = np.deg2rad(35.0)
        end = np.array([0.0, sgn * ry * np.sin(a0), zc - rz * np.cos(a0)])
        lines.append(np.vstack([[0.0, sgn * w, z1], end]))
        styles.append(dict(color="0.15", lw=2.2))
    # strings: a few mains (along z) and crosses (along y) inside the ellipse
    for yy in np.linspace(-0.8, 0.8, 7) * ry:
        half = rz * np.sqrt(1 - (yy / ry) ** 2)
        lines.append(np.array([[0.0, yy, zc - half], [0.0, yy, zc + half]]))
        styles.append(dict(color="0.3", lw=0.6))
    for zz in np.linspace(-0.8, 0.8, 9) * rz:
        half = ry * np.sqrt(1 - (zz / rz) ** 2)
        lines.append(np.array([[0.0, -half, zc + zz], [0.0, half, zc + zz]]))
        styles.append(dict(color="0.3", lw=0.6))
    return _Shape(_pad(faces), normals, colours, lines, styles, np.array([0.0, 0.0, zc + rz]))


def _box(b: Body) -> _Shape:
    """A homogeneous cuboid with the body's moments (edges from the moments when physical)."""
    Ix, Iy, Iz = (float(v) for v in b.moments)
    e2 = np.array([Iy + Iz - Ix, Ix + Iz - Iy, Ix + Iy - Iz])  # proportional to edge^2
    e = np.sqrt(np.maximum(e2, 0.0))
    e = np.maximum(e / e.max(), 0.06) * 0.8  # longest edge 0.8; flat bodies keep a thickness
    hx, hy, hz = e / 2
    corners = np.array([[sx * hx, sy * hy, sz * hz] for sz in (-1, 1) for sy in (-1, 1)
                        for sx in (-1, 1)])

    def quad(i: int, j: int, k: int, m: int) -> np.ndarray:
        return corners[[i, j, k, m]]

    faces = [quad(1, 5, 7, 3), quad(0, 2, 6, 4), quad(0, 1, 3, 2), quad(4, 6, 7, 5),
             quad(0, 4, 5, 1), quad(2, 3, 7, 6)]
    normals = [np.array(v, dtype=float) for v in ([1, 0, 0], [-1, 0, 0], [0, 0, -1],
                                                   [0, 0, 1], [0, -1, 0], [0, 1, 0])]
    colours: list[str | None] = [FRONT, BACK, "0.8", "0.8", "0.7", "0.7"]
    # the edges are those of the (depth-sorted) faces: no extra lines over hidden parts
    return _Shape(faces, normals, colours, [], [], np.array([0.0, 0.0, hz]))


# display coordinates: space Z (the angular momentum) to the right, space X, Y across
_P = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


class _Scene:
    r"""The thrown body on a 3D axes, drawn at any frame of a :class:`Throw`: faces (the head's
    two sides in their own colours when seen), rim and strings, the axis of
    :math:`\mathbf J` (dashed, to the right) and the trail of the head's tip."""

    def __init__(self, ax: Any, M: np.ndarray, drawn: _Shape, elev: float, azim: float, *,
                 j_label: bool = True, j_axis: bool = True) -> None:
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        self.drawn = drawn
        e, a_ = np.deg2rad(elev), np.deg2rad(azim)
        self.camera = np.array([np.cos(e) * np.cos(a_), np.cos(e) * np.sin(a_), np.sin(e)])
        self.M = M  # body -> display, per frame
        ax.view_init(elev=elev, azim=azim)
        ax.set_box_aspect((1, 1, 1), zoom=1.3)
        ax.computed_zorder = False  # faces sorted among themselves; strings and rim on top
        lim = 0.42
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_zlim(-lim, lim)
        ax.set_axis_off()
        if j_axis:
            (axis_line,) = ax.plot([-0.5, 0.5], [0, 0], [0, 0], color="0.35", lw=0.8,
                                   ls=(0, (5, 3)), zorder=0)
            axis_line.set_gid("J-axis")
        if j_axis and j_label:
            ax.text(0.5, 0.0, 0.03, r"$\mathbf{J}$", color="0.25", fontsize=9)
        self.polys = Poly3DCollection(list(drawn.faces), edgecolors="0.2", linewidths=0.4,
                                      zorder=2)
        ax.add_collection3d(self.polys)
        self.lines = [ax.plot([], [], [], zorder=3, **st)[0] for st in drawn.line_styles]
        (self.trail,) = ax.plot([], [], [], color="0.6", lw=0.8, zorder=1)
        self.tips = np.einsum("nij,j->ni", self.M, drawn.tip)

    def show(self, k: int) -> None:
        Mk = self.M[k]
        verts, cols = [], []
        for f, nrm, col in zip(self.drawn.faces, self.drawn.normals, self.drawn.colours):
            v = f @ Mk.T
            seen = float((Mk @ nrm) @ self.camera) > 0
            if col is None:  # a face of the head: its own colour when seen
                if not seen:
                    continue
                col = FRONT if nrm[0] > 0 else BACK
            verts.append(v)
            cols.append(col)
        self.polys.set_verts(verts)
        self.polys.set_facecolor(cols)
        for ln, pl in zip(self.lines, self.drawn.lines):
            q = pl @ Mk.T
            ln.set_data_3d(q[:, 0], q[:, 1], q[:, 2])
        tr = self.tips[: k + 1]
        self.trail.set_data_3d(tr[:, 0], tr[:, 1], tr[:, 2])


def _readout(th: Throw, k: int) -> str:
    """The Euler angles of frame ``k`` in the paper's symbols."""
    return (rf"$\phi = {np.degrees(th.phi[k]):.0f}^\circ$, "
            rf"$\psi = {np.degrees(th.psi[k]):.0f}^\circ$, "
            rf"$\theta = {np.degrees(th.theta[k]):.0f}^\circ$")


def _display(th: Throw) -> np.ndarray:
    return np.einsum("ij,njk->nik", _P, th.R)  # body -> display, per frame


def _shape_for(th: Throw, shape: str | None) -> _Shape:
    if shape not in (None, "racket", "box"):
        raise ParameterError(f"shape must be 'racket' or 'box', got {shape!r}")
    if shape is None:
        shape = "racket" if th.body.name == "racket" else "box"
    return _racket() if shape == "racket" else _box(th.body)


#: The default view: from above the plane of J and the initial handle, so that the head's face
#: is seen edge-on neither at the start nor at the end and its turn shows.
ELEV, AZIM = 28.0, -62.0


def animate(body: BodyLike, out: str | os.PathLike[str] = "tre.gif",
            frames: int = 60, fps: int = 20, *, c: Any = None, dps: int = 15,
            dpi: int = 160, size: float = 5.0, elev: float = ELEV,
            azim: float = AZIM, shape: str | None = None, pause: float = 1.0) -> Path:
    r"""Write a GIF of the tennis racket effect (module docstring) and return its path.

    Parameters
    ----------
    body : Body, Parameters or (a, b, c)
        As in :func:`throw`.
    out : path
        Output file, ending in ``.gif``.
    frames, fps : int
        Number of frames (equally spaced in time over :math:`\Delta\phi = 2\pi`) and frames
        per second.
    c : number, optional
        The trajectory for a Body (default the separatrix ``0``), see :func:`throw`.
    dps : int
        Digits of :math:`\epsilon_S`.
    dpi, size : number
        Resolution and size (inches) of the square frames (default 800 x 800 pixels).
    elev, azim : float
        Viewing angles (degrees) of the 3D axes.
    shape : {"racket", "box"}, optional
        ``"racket"`` draws a tennis racket; ``"box"`` the homogeneous cuboid with the body's
        moments (the two faces normal to :math:`x` coloured). Default: ``"racket"`` for a body
        named ``racket``, else ``"box"``.
    pause : float
        Seconds the last frame stays (the GIF holds it, then loops).

    Returns
    -------
    pathlib.Path
    """
    import matplotlib.pyplot as plt
    from matplotlib.animation import PillowWriter

    path = Path(out)
    if path.suffix.lower() != ".gif":
        raise ParameterError(f"the animation is a GIF: out must end in .gif, got {str(out)!r}")
    if isinstance(fps, bool) or not isinstance(fps, int) or fps < 1:
        raise ParameterError(f"fps must be a positive integer, got {fps!r}")
    if not pause >= 0:
        raise ParameterError(f"pause must be >= 0 seconds, got {pause!r}")
    th = throw(body, c, frames, dps=dps)
    drawn = _shape_for(th, shape)

    with paper_style():
        fig = plt.figure(figsize=(size, size))
        ax: Any = fig.add_axes((0.0, 0.0, 1.0, 0.9), projection="3d")
        scene = _Scene(ax, _display(th), drawn, elev, azim)
        name = th.body.name or "body"
        fig.text(0.5, 0.965, f"tennis racket effect: {name}, $c = {th.params.c_in}$",
                 ha="center", va="center", fontsize=12)
        fig.text(0.5, 0.925, rf"$\psi_0 = -\pi/2 + \epsilon_S$, $\epsilon_S = {th.epsilon:.4f}$;"
                 r" one turn $\Delta\phi = 2\pi$", ha="center", va="center", fontsize=10)
        label = fig.text(0.03, 0.03, "", fontsize=11)
        fig.text(0.97, 0.03, "+x face", color=FRONT, ha="right", fontsize=10,
                 fontweight="bold")
        fig.text(0.97, 0.075, "-x face", color=BACK, ha="right", fontsize=10,
                 fontweight="bold")

        writer = PillowWriter(fps=fps)
        with writer.saving(fig, str(path), dpi):
            for k in range(frames):
                scene.show(k)
                label.set_text(_readout(th, k))
                writer.grab_frame()
            for _ in range(int(round(pause * fps))):  # the pause: the last frame again
                writer.grab_frame()
        plt.close(fig)
    return path


def flip_sequence_figure(body: BodyLike, c: Any = None, panels: int = 6, *, dps: int = 15,
                         elev: float = ELEV, azim: float = AZIM,
                         shape: str | None = None) -> Any:
    r"""Frames of the throw as one figure: ``panels`` views equally spaced in time over
    :math:`\Delta\phi = 2\pi` (those of :func:`animate`), labelled (a), (b), ... with the
    Euler angles of each.

    Examples
    --------
    >>> from riemann_tre.mechanics.body import Body
    >>> fig = flip_sequence_figure(Body.from_ab("12.54", "0.06", name="racket"), panels=3)
    >>> for ax in fig.axes:  # the handle turns once while the head turns by pi - 2 eps_S
    ...     print(ax.get_title(loc="left").replace("\n", "  "))
    (a)  $\phi = 0^\circ$  $\psi = -83^\circ$
    (b)  $\phi = 180^\circ$  $\psi = 0^\circ$
    (c)  $\phi = 360^\circ$  $\psi = 83^\circ$
    """
    from riemann_tre.figures.style import FULL, label_panels, new_figure

    if isinstance(panels, bool) or not isinstance(panels, int) or not 2 <= panels <= 12:
        raise ParameterError(f"panels must be an integer in [2, 12], got {panels!r}")
    th = throw(body, c, panels, dps=dps)
    drawn = _shape_for(th, shape)
    with paper_style():
        fig = new_figure((FULL, FULL / panels + 0.45))
        axes = [fig.add_subplot(1, panels, k + 1, projection="3d") for k in range(panels)]
        for k, ax in enumerate(axes):
            scene = _Scene(ax, _display(th), drawn, elev, azim, j_label=(k == panels - 1))
            scene.show(k)
            scene.trail.set_visible(False)  # six points make no trail
            phi, psi = (np.degrees(v[k]) for v in (th.phi, th.psi))
            ax.set_title(rf"$\phi = {phi:.0f}^\circ$" + "\n" + rf"$\psi = {psi:.0f}^\circ$",
                         fontsize=7)
        label_panels(axes)
    return fig


def body_figure(bodies: Sequence[tuple[Body, str]], titles: Sequence[str], *,
                elev: float = 22.0, azim: float = -58.0) -> Any:
    r"""Sketches of bodies with their principal axes: :math:`x` (largest moment, normal to the
    racket's head), :math:`y` (intermediate, the unstable axis), :math:`z` (smallest, along the
    handle), as in Fig. 1 of the paper. ``bodies`` are ``(Body, shape)`` pairs, ``shape`` one of
    ``"racket"`` or ``"box"`` (the homogeneous cuboid with the body's moments).

    Examples
    --------
    >>> from riemann_tre.mechanics.body import Body
    >>> fig = body_figure([(Body.from_ab("12.54", "0.06"), "racket")], ["racket"])
    >>> sorted(a.get_text() for a in fig.findobj() if (a.get_gid() or "").startswith("axis:"))
    ['$x$', '$y$', '$z$']
    """
    from riemann_tre.figures.style import COLUMN, FULL, label_panels, new_figure

    if len(bodies) != len(titles) or not bodies:
        raise ParameterError("body_figure needs one title per body and at least one body")
    n = len(bodies)
    eye = np.eye(3)[None]
    with paper_style():
        fig = new_figure((COLUMN, 2.6) if n == 1 else (FULL, FULL / n + 0.4))
        axes = [fig.add_subplot(1, n, k + 1, projection="3d") for k in range(n)]
        for ax, (b, shape), title in zip(axes, bodies, titles):
            if shape not in ("racket", "box"):
                raise ParameterError(f"shape must be 'racket' or 'box', got {shape!r}")
            drawn = _racket() if shape == "racket" else _box(b)
            _Scene(ax, eye, drawn, elev, azim, j_axis=False).show(0)
            moments = [float(v) for v in b.moments]
            for i, (name, colour) in enumerate(zip("xyz", ("k", "0.25", "0.45"))):
                v = 0.36 * np.eye(3)[i]
                ax.quiver(0, 0, 0, *v, color=colour, lw=0.9, arrow_length_ratio=0.15,
                          zorder=4)
                t = ax.text(*(1.12 * v), f"${name}$", fontsize=9, zorder=5)
                t.set_gid(f"axis:{name}")
            ax.set_title(title + "\n" + rf"$I_x : I_y : I_z = {moments[0] / moments[1]:.2f}"
                         rf" : 1 : {moments[2] / moments[1]:.2f}$", fontsize=7)
        if n > 1:
            label_panels(axes)
    return fig


def euler_angles_figure(phi: float = 0.7, theta: float = 0.9, psi: float = 0.8) -> Any:
    r"""The Euler angles of Sup. Sec. II: space axes :math:`X, Y, Z` (:math:`Z` along
    :math:`\mathbf J`, grey), the body axes :math:`x, y, z` (black) of
    :math:`R = R_Z(\phi)R_Y(\theta)R_Z(\psi)` (:func:`euler_rotation`) and the line of nodes
    :math:`N = R_Z(\phi)\,\mathbf e_Y` (dotted), with the three angles as arcs: :math:`\phi`
    from :math:`Y` to :math:`N` about :math:`Z`, :math:`\theta` from :math:`Z` to :math:`z`
    about :math:`N`, :math:`\psi` from :math:`N` to :math:`y` about :math:`z`.

    Examples
    --------
    >>> fig = euler_angles_figure()
    >>> sorted(a.get_gid() for a in fig.findobj() if (a.get_gid() or "").startswith("arc:"))
    ['arc:phi', 'arc:psi', 'arc:theta']
    """
    from riemann_tre.figures.style import COLUMN, new_figure

    R = euler_rotation(phi, theta, psi)
    e = np.eye(3)
    node = euler_rotation(phi, 0.0, 0.0) @ e[1]

    def arc(f: Any, n: int = 40) -> np.ndarray:
        return np.array([f(t) for t in np.linspace(0.0, 1.0, n)])

    arcs = {
        "phi": (arc(lambda t: 0.45 * euler_rotation(t * phi, 0.0, 0.0) @ e[1]), r"$\phi$"),
        "theta": (arc(lambda t: 0.5 * euler_rotation(phi, t * theta, 0.0) @ e[2]),
                  r"$\theta$"),
        "psi": (arc(lambda t: 0.55 * euler_rotation(phi, theta, t * psi) @ e[1]), r"$\psi$"),
    }
    with paper_style():
        fig = new_figure((COLUMN, 2.7))
        ax: Any = fig.add_subplot(1, 1, 1, projection="3d")
        ax.view_init(elev=20, azim=30)
        ax.set_box_aspect((1, 1, 1), zoom=1.25)
        ax.set_axis_off()
        for lim in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
            lim(-0.8, 0.8)
        for i, name in enumerate("XYZ"):
            v = 0.9 * e[i]
            ax.quiver(0, 0, 0, *v, color="0.55", lw=0.8, arrow_length_ratio=0.08)
            t = ax.text(*(1.08 * v), f"${name}$" + (r" $(\mathbf{J})$" if name == "Z" else ""),
                        color="0.4", fontsize=8)
            t.set_gid(f"axis:{name}")
        for i, name in enumerate("xyz"):
            v = 0.8 * (R @ e[i])
            ax.quiver(0, 0, 0, *v, color="k", lw=1.1, arrow_length_ratio=0.1)
            t = ax.text(*(1.1 * v), f"${name}$", fontsize=8)
            t.set_gid(f"axis:{name}")
        ax.plot(*np.column_stack([-0.8 * node, 0.8 * node]), color="k", lw=0.8,
                ls=(0, (1, 1.5)))
        ax.text(*(0.88 * node), "$N$", fontsize=8)
        for key, (pts, label) in arcs.items():
            (ln,) = ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], color=RED, lw=1.2)
            ln.set_gid(f"arc:{key}")
            mid = pts[len(pts) // 2] * 1.15
            ax.text(*mid, label, color=RED, fontsize=9)
        ax.set_title(r"Euler angles, $R = R_Z(\phi)\,R_Y(\theta)\,R_Z(\psi)$", fontsize=8)
    return fig

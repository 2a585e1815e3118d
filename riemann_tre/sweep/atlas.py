r"""Atlases: sweeps over whole parameter planes, stored, then drawn from the stored data.

``twist-defect``
    :math:`\epsilon_S` over the :math:`(a, b)` plane on the separatrix (:math:`c = 0`) and at
    :math:`c = \mp c_\max`, :math:`c_\max = b\,e^{-2\pi\sqrt{ab} - m}` (the edge of Theorem 1's
    hypothesis), with the bodies that exist marked. Principal moments of a real body satisfy
    the triangle inequalities; with :math:`I_z < I_y < I_x` only :math:`I_x \le I_y + I_z`
    binds, and with :math:`I_y/I_z = 1 + a`, :math:`I_y/I_x = 1 - b` it reads

    .. math:: b \le \frac{1}{a + 2} \quad(\text{so } ab < 1 \text{ for every real body}).

``monster``
    The Monster-flip solution :math:`\epsilon` of Eq. (7) over :math:`(a, c)` at one ``b``, on
    both sides of the separatrix, coloured by where it lies (below or above :math:`|\beta|`) and
    blank where there is none.

``fig7``
    The twist :math:`|\Delta\psi|` after :math:`\Delta\phi = 2\pi` over the initial conditions
    :math:`(\psi_0, d\psi/d\phi|_0)` of one body (Fig. 7), at any resolution (2000 x 2000 by
    default), with the line :math:`|\Delta\psi| = \pi` and the separatrix.

Each atlas is a few sweeps, one per panel, in sub-stores of one folder; drawing reads only the
stores, so an atlas can be computed on a cluster and drawn anywhere.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from riemann_tre.core.errors import ParameterError

if TYPE_CHECKING:  # numpy, the grid and the engine load with the first atlas, not with the CLI
    from riemann_tre.sweep.grid import Grid

#: The largest resolution (points per axis) an atlas accepts.
MAX_RESOLUTION = 4000


@dataclass(frozen=True)
class Panel:
    key: str
    quantity: str
    grid: Grid
    title: str


@dataclass(frozen=True)
class Atlas:
    name: str
    description: str
    default_resolution: int
    panels: Callable[[int, dict[str, float]], list[Panel]]
    draw: Callable[[list[Panel], list[Any]], Any]
    needs: tuple[str, ...] = ()


def real_body_b_max(a: Any) -> Any:
    r"""The largest ``b`` a real body with this ``a`` can have: :math:`1/(a + 2)` (see above)."""
    import numpy as np

    return 1.0 / (np.asarray(a, dtype=float) + 2.0)


def _twist_panels(n: int, _: dict[str, float]) -> list[Panel]:
    from riemann_tre.sweep.grid import Grid

    ab = [f"a=0.1:10000:{n}:log", f"b=0.005:0.995:{n}"]
    return [Panel(key, "eps_S", Grid.parse(ab + [f"c_norm={cn}"]), title)
            for key, cn, title in (("separatrix", "0", r"$c = 0$"),
                                   ("minus_cmax", "-1", r"$c = -c_{\max}$"),
                                   ("plus_cmax", "1", r"$c = +c_{\max}$"))]


def _monster_panels(n: int, par: dict[str, float]) -> list[Panel]:
    from riemann_tre.sweep.grid import Grid

    b = par["b"]
    a = f"a=0.05:200:{n}:log"
    return [Panel("rotating", "monster_eps",
                  Grid.parse([a, f"b={b}", f"c=1e-12:{0.5 * b}:{n}:log"]), r"$c > 0$ (rotating)"),
            Panel("oscillating", "monster_eps",
                  Grid.parse([a, f"b={b}", f"c={-0.99 * b}:-1e-12:{n}:log"]),
                  r"$c < 0$ (oscillating)")]


def _fig7_panels(n: int, par: dict[str, float]) -> list[Panel]:
    import numpy as np

    a, b = par["a"], par["b"]
    # the separatrix's largest rate (at psi = 0): v = sqrt((a + b) b) / (1 - b)
    from riemann_tre.sweep.grid import Grid

    vmax = 2 * float(np.sqrt((a + b) * b) / (1 - b))
    g = Grid.parse([f"a={a}", f"b={b}", f"psi0={-np.pi}:{np.pi}:{n}",
                    f"v0={-vmax}:{vmax}:{n}"])
    return [Panel("map", "twist_psi", g, rf"$a = {a:g}$, $b = {b:g}$")]


def _draw_twist(panels: list[Panel], data: list[Any]) -> Any:
    import matplotlib.pyplot as plt
    import numpy as np

    fig, axes = plt.subplots(1, len(panels), figsize=(7.0, 2.6), sharey=True,
                             constrained_layout=True)
    for k, (ax, pan, ds) in enumerate(zip(axes, panels, data)):
        a, b = ds["a"].values, ds["b"].values
        eps = ds["value"].isel(c_norm=0).values.T  # (b, a)
        with np.errstate(divide="ignore", invalid="ignore"):
            z = np.log10(eps)
        im = ax.pcolormesh(a, b, z, shading="nearest", cmap="viridis")
        ax.plot(a, real_body_b_max(a), "w-", lw=1.2)
        ax.fill_between(a, real_body_b_max(a), b[-1], facecolor="none", edgecolor="0.85",
                        hatch="//", lw=0)
        ax.set_xscale("log")
        ax.set_title(f"({chr(97 + k)}) {pan.title}", fontsize=8)
        ax.set_xlabel(r"$a$")
        ax.tick_params(labelsize=7)
    axes[0].set_ylabel(r"$b$")
    cb = fig.colorbar(im, ax=axes, shrink=0.9)
    cb.set_label(r"$\log_{10}\epsilon_S$ (blank: no solution)", fontsize=7)
    cb.ax.tick_params(labelsize=7)
    axes[0].text(0.03, 0.04, "hatched: no real body\n" r"($b > 1/(a+2)$)", fontsize=7,
                 transform=axes[0].transAxes, color="k",
                 bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8})
    return fig


def _draw_monster(panels: list[Panel], data: list[Any]) -> Any:
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.colors import ListedColormap

    fig, axes = plt.subplots(1, len(panels), figsize=(7.0, 2.8), constrained_layout=True)
    cmap = ListedColormap(["0.85", "0.55", "0.2"])
    for k, (ax, pan, ds) in enumerate(zip(axes, panels, data)):
        a, c = ds["a"].values, ds["c"].values
        lab = ds["label"].isel(b=0).values.T
        st = ds["status"].isel(b=0).values.T
        code = np.where(st != 0, 0, np.where(np.char.startswith(lab.astype(str), "u <"), 1, 2))
        ax.pcolormesh(a, np.abs(c), code, shading="nearest", cmap=cmap, vmin=-0.5, vmax=2.5)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$a$")
        ax.set_ylabel(r"$|c|$")
        ax.set_title(f"({chr(97 + k)}) {pan.title}, $b = {float(ds['b'].values[0]):g}$",
                     fontsize=8)
        ax.tick_params(labelsize=7)
    from matplotlib.patches import Patch

    handles = [Patch(facecolor=cmap(i), label=t) for i, t in
               enumerate(["no solution", r"$u < |\beta|$", r"$u > |\beta|$"])]
    axes[-1].legend(handles=handles, fontsize=7, loc="lower right")
    return fig


def _draw_fig7(panels: list[Panel], data: list[Any]) -> Any:
    import matplotlib.pyplot as plt
    import numpy as np

    from riemann_tre.mechanics.twist_map import separatrix_v

    ds = data[0]
    a, b = float(ds["a"].values[0]), float(ds["b"].values[0])
    psi0, v0 = ds["psi0"].values, ds["v0"].values
    z = np.abs(ds["value"].isel(a=0, b=0).values.T)  # (v0, psi0)
    fig, ax = plt.subplots(figsize=(3.4, 2.8), constrained_layout=True)
    im = ax.pcolormesh(psi0, v0, z, shading="nearest", cmap="gray_r", vmin=0, vmax=np.pi,
                       rasterized=True)
    ax.contour(psi0, v0, z, levels=[np.pi], colors="w", linewidths=0.8)
    for s in (1, -1):
        ax.plot(psi0, s * separatrix_v(a, b, psi0), "k--", lw=0.8)
    ax.set_xlabel(r"$\psi_0$")
    ax.set_ylabel(r"$d\psi/d\phi|_0$")
    ax.set_title(panels[0].title + r", white: $|\Delta\psi| = \pi$, dashed: separatrix",
                 fontsize=7)
    ax.tick_params(labelsize=7)
    cb = fig.colorbar(im, ax=ax)
    cb.set_label(r"$|\Delta\psi|$ at $\Delta\phi = 2\pi$", fontsize=7)
    cb.ax.tick_params(labelsize=7)
    return fig


ATLASES: dict[str, Atlas] = {a.name: a for a in (
    Atlas("twist-defect", "eps_S over (a, b) at c = 0 and c = -+c_max, real bodies marked", 160,
          _twist_panels, _draw_twist),
    Atlas("monster", "Monster-flip regions over (a, c) at one b, both signs of c", 120,
          _monster_panels, _draw_monster, needs=("b",)),
    Atlas("fig7", "the Fig. 7 twist map of one body (a, b)", 2000, _fig7_panels, _draw_fig7,
          needs=("a", "b")),
)}


def atlas_panels(name: str, resolution: int | None = None, **params: float) -> list[Panel]:
    """The panels (sweeps) of atlas ``name``; refuses unknown names and missing parameters."""
    if name not in ATLASES:
        raise ParameterError(f"unknown atlas {name!r}; allowed: {', '.join(ATLASES)}")
    at = ATLASES[name]
    n = at.default_resolution if resolution is None else resolution
    if not 2 <= n <= MAX_RESOLUTION:
        raise ParameterError(f"resolution must be in 2..{MAX_RESOLUTION}, got {n}")
    missing = [k for k in at.needs if params.get(k) is None]
    if missing:
        raise ParameterError(f"atlas {name} needs {', '.join('--' + k for k in missing)}")
    return at.panels(n, params)


def compute_atlas(name: str, store: str | Path, *, resolution: int | None = None,
                  dps: int | None = None, a: float | None = None, b: float | None = None,
                  **run: Any) -> list[Any]:
    """Run (or resume) the sweeps of atlas ``name`` into the folder ``store``; return the data.

    ``run`` goes to :func:`~riemann_tre.sweep.engine.run_sweep` (engine, client, workers...).
    The atlas's name, resolution and parameters are kept in ``store/atlas.json`` for drawing.
    """
    from riemann_tre.sweep.engine import run_sweep

    params = {k: v for k, v in (("a", a), ("b", b)) if v is not None}
    panels = atlas_panels(name, resolution, **params)
    root = Path(store)
    meta = {"atlas": name, "resolution": resolution or ATLASES[name].default_resolution,
            "params": params}
    spec = root / "atlas.json"
    if spec.exists() and json.loads(spec.read_text()) != meta:
        raise ParameterError(f"{root} holds another atlas ({spec.read_text().strip()}); "
                             "choose a new folder")
    try:
        root.mkdir(parents=True, exist_ok=True)
        spec.write_text(json.dumps(meta))
    except OSError as exc:
        raise ParameterError(f"cannot write the atlas store {root}: {exc.strerror}") from None
    if run.get("engine", "dask") == "serial" or run.get("client") is not None:
        return [run_sweep(p.quantity, p.grid, root / f"{p.key}.zarr", dps=dps, **run).dataset
                for p in panels]
    from riemann_tre.sweep.workers import connect

    # one cluster for all the panels (a local one takes seconds to start); the chunk size
    # does not depend on the workers, so the stores resume on any cluster
    with connect(None, run.get("scheduler"), run.get("workers")) as client:
        return [run_sweep(p.quantity, p.grid, root / f"{p.key}.zarr", dps=dps, client=client,
                          **run).dataset for p in panels]


def draw_atlas(store: str | Path) -> Any:
    """Draw the atlas stored in the folder ``store`` (no computation); returns the Figure."""
    from riemann_tre.sweep.store import open_sweep

    root = Path(store)
    try:
        meta = json.loads((root / "atlas.json").read_text())
    except (OSError, ValueError):
        raise ParameterError(f"{root} holds no atlas (no readable atlas.json)") from None
    panels = atlas_panels(meta["atlas"], meta["resolution"], **meta["params"])
    data = [open_sweep(root / f"{p.key}.zarr") for p in panels]
    fig = ATLASES[meta["atlas"]].draw(panels, data)
    if meta["atlas"] != "twist-defect":
        return fig
    # the colour scale: half of it for log10 eps_S in [-1, 0.2], where the real bodies lie
    # (else they are one flat colour next to the -100 of large ab); the key off the data
    import numpy as np
    from matplotlib.colors import TwoSlopeNorm
    from matplotlib.patches import Patch

    meshes = [m for ax in fig.axes for m in ax.collections if m.get_array() is not None
              and ax.get_label() != "<colorbar>"]
    values = np.concatenate([np.ravel(np.ma.filled(m.get_array(), np.nan)) for m in meshes])
    finite = values[np.isfinite(values)]
    low = min(-2.0, float(finite.min())) if finite.size else -2.0
    norm = TwoSlopeNorm(vmin=low, vcenter=-1.0, vmax=0.2)
    for m in meshes:
        m.set_norm(norm)
    bars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
    for ax in bars:
        cb = ax._colorbar
        cb.update_normal(meshes[-1])
        ticks = sorted({float(np.ceil(low / 2) * 2), 0.5 * (low - 1.0) // 1, -1.0, -0.5, 0.0})
        cb.set_ticks(ticks, labels=[f"{t:g}" for t in ticks])
        cb.set_label(r"$\log_{10}\epsilon_S$ (blank: no solution)", fontsize=7)
    for ax in fig.axes:
        for t in list(ax.texts):
            if t.get_text().startswith("hatched"):
                t.remove()
    key = Patch(facecolor="white", edgecolor="0.6", hatch="//",
                label=r"no real body: $b > 1/(a + 2)$, above the white line")
    leg = fig.legend(handles=[key], loc="outside lower center", fontsize=7, frameon=False)
    leg.set_gid("atlas-key")
    return fig

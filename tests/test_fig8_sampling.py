"""Fig. 8 is drawn without kinks: the sampler refines the curve until no drawn vertex turns by
more than ``MAX_TURN`` degrees in display coordinates, and the saturated bound says so."""

from __future__ import annotations

import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from paper_checks import figures as pf  # noqa: E402
from riemann_tre.core.errors import ParameterError  # noqa: E402
from riemann_tre.figures import samplers  # noqa: E402
from riemann_tre.figures.effects import twist_curve_figure  # noqa: E402


def _display_turns(fig):
    """The largest turning angle (degrees) of each drawn eps_S branch, at the vertices inside
    the axes, in the figure's display (pixel) coordinates."""
    fig.canvas.draw()
    ax = fig.axes[0]
    out = {}
    for ln in ax.get_lines():
        gid = ln.get_gid() or ""
        if not gid.startswith("eps:"):
            continue
        xy = ax.transData.transform(np.column_stack([ln.get_xdata(), ln.get_ydata()]))
        turns = samplers.turning_angles(xy[:, 0], xy[:, 1])
        x0, y0, x1, y1 = ax.bbox.extents
        v = xy[1:-1]
        inside = (v[:, 0] >= x0) & (v[:, 0] <= x1) & (v[:, 1] >= y0) & (v[:, 1] <= y1)
        out[gid] = float(turns[inside].max()) if np.any(inside) else 0.0
    return out


def test_turning_angles_known_answers():
    # a straight line does not turn; a square's corners turn by 90 degrees; a zig-zag of
    # slope +-1 turns by 90 degrees at each vertex (elementary geometry)
    assert np.allclose(samplers.turning_angles(np.arange(5.0), 2 * np.arange(5.0)), 0)
    sq = samplers.turning_angles(np.array([0.0, 1, 1, 0, 0]), np.array([0.0, 0, 1, 1, 0]))
    assert np.allclose(sq, 90)
    zz = samplers.turning_angles(np.arange(4.0), np.array([0.0, 1, 0, 1]))
    assert np.allclose(zz, 90)
    assert np.allclose(samplers.turning_angles(np.array([0.0, 1, 2]), np.array([0.0, 0, 1])), 45)


def test_fig8_has_no_kinks():
    fig = pf.fig8(n=12)
    try:
        turns = _display_turns(fig)
    finally:
        plt.close(fig)
    assert set(turns) == {"eps:above", "eps:below"}
    for gid, t in turns.items():
        assert t < samplers.MAX_TURN, (gid, t)


def test_the_unrefined_samples_do_kink():
    """The same 12 samples without refinement turn by more than the threshold (so the test
    above measures something), and the refinement adds samples."""
    grid = np.linspace(2.0, 200.0, 12)
    raw = samplers.twist_curve("0.0629", "1e-9", grid)
    refined = samplers.twist_curve("0.0629", "1e-9", n=12)
    assert len(refined.a) > len(raw.a)
    assert set(raw.a) <= set(refined.a)  # refinement only inserts samples
    fig = twist_curve_figure(raw)
    try:
        turns = _display_turns(fig)
    finally:
        plt.close(fig)
    assert max(turns.values()) > samplers.MAX_TURN


def test_refinement_respects_the_cap_and_the_arguments():
    cur = samplers.twist_curve("0.0629", "1e-9", n=6, max_points=12)
    assert len(cur.a) <= 12
    with pytest.raises(ParameterError):
        samplers.twist_curve("0.0629", "1e-9", n=6, max_turn=0)


def test_saturated_bound_says_so():
    """Proposition 1's bound arcsin min(1, exp(-pi sqrt(ab) + m/2)) is pi/2 exactly for
    a <= (m / (2 pi))^2 / b (closed form, m = M(1/2)); its legend entry states the range."""
    from riemann_tre.effects.tre import M

    fig = pf.fig8(n=12)
    try:
        labels = {ln.get_gid(): ln.get_label() for ln in fig.axes[0].get_lines()}
    finally:
        plt.close(fig)
    label = labels["proposition1-upper"]
    found = re.search(r"saturated: \$= \\pi/2\$, no bound, for \$a \\leq (\d+)\$", label)
    assert found, label
    a_sat = (float(M("0.5")) / (2 * np.pi)) ** 2 / 0.0629
    assert 2 <= int(found.group(1)) <= a_sat + 0.5
    assert "saturated" not in labels["theorem1-upper"]

"""The paper's figures (paper_checks.figures.FIGURES), the samplers behind them, the
figures/animate CLI and the TRE animation."""

from __future__ import annotations

import functools
import itertools
import json
import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from PIL import Image  # noqa: E402

import riemann_tre.figures as fg  # noqa: E402  (the library's renderers)
from paper_checks import figures as pf  # noqa: E402  (the paper's recipes)
from paper_checks.cli import selected_names  # noqa: E402
from riemann_tre import DomainError, ParameterError, Parameters  # noqa: E402
from riemann_tre.cli.main import main  # noqa: E402
from riemann_tre.figures.animation import animate, euler_rotation, throw  # noqa: E402
from riemann_tre.mechanics.body import Body  # noqa: E402

NAMES = ["fig1", "fig_bodies", "fig_flip_sequence", "fig_euler_angles", "fig2", "fig3",
         "fig3_3d", "fig3_domain", "fig7", "fig8", "fig_dzhanibekov", "fig9", "fig10"]
#: small sample counts that keep every figure fast in the tests
FAST = {"fig1": {}, "fig_bodies": {}, "fig_flip_sequence": {}, "fig_euler_angles": {},
        "fig2": {},
        "fig3": {"n_samples": 30}, "fig3_3d": {"n": 12}, "fig3_domain": {"n": 30},
        "fig7": {"n": 30, "levels": 8}, "fig8": {"n": 12}, "fig_dzhanibekov": {"n": 8},
        "fig9": {"n": 8}, "fig10": {"n": 6}}
RED = fg.RED.lower()
BLUE = fg.BLUE.lower()


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _gid(fig_or_ax, gid: str) -> list:
    return [a for a in fig_or_ax.findobj() if a.get_gid() == gid]


def _one(ax, gid: str):
    found = _gid(ax, gid)
    assert len(found) == 1, (gid, found)
    return found[0]


def _hex(artist) -> str:
    return matplotlib.colors.to_hex(artist.get_color())


# --- every figure ----------------------------------------------------------------------------
def test_figure_names():
    assert list(pf.FIGURES) == NAMES
    assert set(FAST) == set(NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_every_figure_renders(name):
    fig = pf.FIGURES[name](**FAST[name])
    assert isinstance(fig, Figure)
    assert fig.axes
    png = fg.figure_png(fig, dpi=40)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


# --- Fig. 8 ----------------------------------------------------------------------------------
def test_fig8_structure():
    fig = pf.FIGURES["fig8"](**FAST["fig8"])
    ax = fig.axes[0]
    assert ax.get_yscale() == "log"
    eps0 = _one(ax, "eps0")
    assert np.allclose(eps0.get_ydata(), 1.26e-4, rtol=2e-3)  # the caption's eps0
    assert _hex(eps0) == BLUE
    above, below = _one(ax, "eps:above"), _one(ax, "eps:below")  # at least two curves
    assert len(ax.get_lines()) >= 3
    a_sw = float(_one(ax, "a-switch").get_xdata()[0])
    a_max = float(_one(ax, "a-max").get_xdata()[0])
    assert 142 < a_sw < 144 and 170 < a_max < 172
    assert _one(ax, "no-solution") is not None
    ya, yb = np.asarray(above.get_ydata()), np.asarray(below.get_ydata())
    assert np.all(ya >= 1.26e-4 * (1 - 1e-3)) and np.all(yb <= 1.26e-4 * (1 + 1e-3))
    assert np.all(np.asarray(above.get_xdata()) <= a_sw + 1e-9)
    assert np.all(np.asarray(below.get_xdata()) >= a_sw - 1e-9)
    assert _one(ax, "theorem1-upper") is not None and _one(ax, "proposition1-upper") is not None


def test_twist_curve_data():
    cur = fg.twist_curve("0.0629", "1e-9", [5, 60, 120, 150, 185])  # Fig. 8's b and c
    # the two transitions are located, three points approach a_max
    assert cur.region == ("above |beta|",) * 3 + ("switch",) + ("below |beta|",) * 4 + ("none",)
    assert 142 < cur.a_switch < 144 and 170 < cur.a_max < 172
    fin = np.isfinite(cur.eps)
    assert np.all(np.diff(cur.eps[fin]) < 0)  # eps goes to zero when a increases
    a120 = cur.a <= 120
    assert np.all(cur.eps[a120] > cur.eps0)  # "eps > eps0 for a <= 120" (Sup. Sec. VI)
    # in Theorem 1's region the printed upper bound is violated and Proposition 1's holds
    upper, corrected = pf.printed_bounds(cur)
    th1 = np.array(cur.region) == "above |beta|"
    assert np.all(cur.eps[th1] > upper.y[th1])
    ok = np.isfinite(corrected.y)
    assert np.array_equal(ok, cur.solved) and ok.sum() == 7
    assert np.all(cur.eps[ok] < corrected.y[ok])
    # the printed bound is arcsin exp(-pi sqrt(ab) - m/2), m = M(1/2) ~ 3.879 (closed form)
    from riemann_tre.effects.tre import M

    m = float(M("0.5"))
    a = cur.a[ok]
    assert np.allclose(upper.y[ok], np.arcsin(np.exp(-np.pi * np.sqrt(a * 0.0629) - m / 2)),
                       rtol=1e-12)
    assert np.allclose(corrected.y[ok], np.arcsin(np.minimum(1, np.exp(
        -np.pi * np.sqrt(a * 0.0629) + m / 2))), rtol=1e-12)


# --- the Dzhanibekov figure -----------------------------------------------------------------
def test_dzhanibekov_structure():
    fig = pf.FIGURES["fig_dzhanibekov"](**FAST["fig_dzhanibekov"])
    ax, res = fig.axes[0], fig.axes[1]
    assert ax.get_xscale() == "log"
    approx = _one(ax, "approximation")
    assert _hex(approx) == RED  # the paper's red
    asym = _one(ax, "asymptote")
    assert asym.get_linestyle() not in ("-", "solid")  # dashed
    exact = _one(ax, "dphi")
    c = np.asarray(exact.get_xdata())
    assert c.min() == pytest.approx(1e-12) and np.all(np.diff(exact.get_ydata()) < 0)
    e_app = np.asarray(_one(res, "error:approximation").get_ydata())
    e_asy = np.asarray(_one(res, "error:asymptote").get_ydata())
    assert abs(e_asy[0]) < 1e-6  # the exact asymptote converges as c -> 0
    # the paper's approximation does not: it tends to (2 ln 2 - h0)/sqrt(ab), with h0 in closed
    # form ln(4a/(a+b)) - 2 sqrt(ab) arctan sqrt(b/a) (a = 2.92, b = 0.097: 0.421969)
    a, b = 2.92, 0.097
    h0 = np.log(4 * a / (a + b)) - 2 * np.sqrt(a * b) * np.arctan(np.sqrt(b / a))
    assert e_app[0] == pytest.approx((2 * np.log(2) - h0) / np.sqrt(a * b), abs=1e-8)


def test_flip_curve_offset():
    cur = fg.flip_curve("2.92", "0.097", [1e-14, 1e-12], approximation=pf.FLIP_APPROXIMATION)
    assert cur.offset == pytest.approx(
        (np.log(4 * 0.097) + 2 * np.log(2) - cur.L) / np.sqrt(2.92 * 0.097), rel=1e-9)
    assert np.allclose(cur.dphi, cur.asymptote, rtol=1e-9)


# --- Figs. 9 and 10 --------------------------------------------------------------------------
def test_fig9_region_below():
    fig = pf.FIGURES["fig9"](**FAST["fig9"])
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    eps, approx, eps0 = _one(ax, "eps:c>0"), _one(ax, "approx:c>0"), _one(ax, "eps0")
    assert _hex(eps) == "#000000" and _hex(approx) == RED and _hex(eps0) == BLUE
    assert np.all(np.asarray(eps.get_ydata()) < np.asarray(eps0.get_ydata()))  # eps < eps0
    cur = fg.monster_curve("12.65", "0.0012", [1e-8, 1e-6],
                           approximation=pf.MONSTER_APPROXIMATION)
    assert set(cur.region) == {"u < |beta|"}
    assert np.allclose(cur.approx, np.pi * np.sqrt(12.65 * cur.c), rtol=1e-12)
    assert np.all(np.abs(cur.approx / cur.eps - 1) < 0.05)


def test_fig10_regions():
    fig = pf.FIGURES["fig10"](**FAST["fig10"])
    left, right, ratio_left, ratio_right = fig.axes
    # the ratio panels: the caption's b is ~16% off for c < 0, Table 1's within ~1% at small |c|
    r = np.asarray(_one(ratio_left, "ratio:c<0").get_ydata())
    assert np.all(np.abs(r[np.isfinite(r)] - 1) > 0.1)
    r = np.asarray(_one(ratio_right, "ratio:c<0").get_ydata())
    assert abs(r[0] - 1) < 0.01
    for ax in (left, right):
        for gid in ("eps:c>0", "eps:c<0", "approx:c>0", "approx:c<0", "eps0"):
            assert _one(ax, gid) is not None
    # b = 0.078 (Table 1): both signs in the region eps > eps0
    for ax in (right,):
        e0 = np.asarray(_one(ax, "eps0").get_ydata())
        for key in ("c>0", "c<0"):
            y = np.asarray(_one(ax, f"eps:{key}").get_ydata())
            fin = np.isfinite(y)
            assert np.all(y[fin] > e0[fin])
    assert _one(right, "no-solution") is not None
    # b = 0.0078 (the caption): c > 0 lands in the other region
    cpos = fg.monster_curve("8.82", "0.0078", [1e-8, 1e-6])
    cneg = fg.monster_curve("8.82", "0.0078", [-1e-8, -1e-6])
    assert set(cpos.region) == {"u < |beta|"} and np.all(cpos.eps < cpos.eps0)
    assert set(cneg.region) == {"u > |beta|"} and np.all(cneg.eps > cneg.eps0)
    sk = fg.monster_curve("8.82", "0.078", [1e-8], approximation=pf.MONSTER_APPROXIMATION)
    assert set(sk.region) == {"u > |beta|"}
    assert abs(float(sk.approx[0] / sk.eps[0]) - 1) < 0.01


CURVE_GIDS = ("eps:", "approx:", "eps0", "ratio:")


def _display_path(line):
    return line.get_transform().transform_path(line.get_path())


def _coincide(l1, l2, r) -> bool:
    """Drawn on top of each other: the same abscissae, and everywhere (where both are drawn)
    less than a line width apart on the page."""
    p1, p2 = _display_path(l1).vertices, _display_path(l2).vertices
    if p1.shape != p2.shape:
        return False
    ok = np.all(np.isfinite(p1), axis=1) & np.all(np.isfinite(p2), axis=1)
    if not np.array_equal(np.isfinite(p1).all(axis=1), np.isfinite(p2).all(axis=1)):
        return False
    gap = np.max(np.hypot(*(p1[ok] - p2[ok]).T)) if np.any(ok) else np.inf
    return bool(gap < r.points_to_pixels(min(l1.get_linewidth(), l2.get_linewidth())))


@pytest.mark.parametrize("name", ["fig9", "fig10"])
def test_monster_legends_off_the_curves_one_entry_per_visible_curve(name):
    from matplotlib.lines import Line2D

    fig = pf.FIGURES[name](**FAST[name])
    fig.draw_without_rendering()
    r = fig.canvas.get_renderer()
    curves = [ln for ln in fig.findobj(Line2D) if (ln.get_gid() or "").startswith(CURVE_GIDS)]
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    assert legends
    for leg in legends:  # no legend box on a curve of any panel
        box = leg.get_window_extent(r)
        for ln in curves:
            assert not _display_path(ln).intersects_bbox(box, filled=False), ln.get_gid()
    for ax in fig.axes:
        lines = [ln for ln in ax.get_lines() if (ln.get_gid() or "").startswith(("eps", "approx"))]
        if not lines:
            continue
        shown = [ln for ln in lines if not ln.get_label().startswith("_")]
        # curves of one kind (colour): each entry one that can be told apart from the others
        # (an approximation may lie on its exact curve: another colour, and the ratio panel)
        kind = {ln: ln.get_gid().split(":")[0] for ln in lines}
        for a, b in itertools.combinations(shown, 2):
            assert kind[a] != kind[b] or not _coincide(a, b, r), (a.get_gid(), b.get_gid())
        for ln in lines:  # every curve drawn has its entry, or lies under one that has
            assert ln in shown or any(kind[s] == kind[ln] and _coincide(ln, s, r)
                                      for s in shown), ln.get_gid()
        texts = [t.get_text() for leg in legends for t in leg.get_texts()]
        for ln in shown:
            assert ln.get_label() in texts


def test_fig10_table1_panel_has_one_entry_for_the_coinciding_signs():
    fig = pf.FIGURES["fig10"](**FAST["fig10"])
    right = fig.axes[1]
    labels = [ln.get_label() for ln in right.get_lines() if not ln.get_label().startswith("_")]
    # b = 0.078: eps and the approximation of c > 0 and c < 0 lie on top of each other
    assert sum("coincide" in lab for lab in labels) == 2 and len(labels) == 3, labels


def test_monster_curve_rejects_bad_c():
    with pytest.raises(ParameterError):
        fg.monster_curve("8.82", "0.078", [1e-6, -1e-6])
    with pytest.raises(DomainError):
        fg.monster_curve("12.65", "0.0012", [2e-3])


# --- saving ----------------------------------------------------------------------------------
def test_png_bytes_are_deterministic(tmp_path):
    paths = []
    for k in range(2):  # two independent renders and saves
        fig = pf.FIGURES["fig8"](**FAST["fig8"])
        paths.append(fg.save_figure(fig, tmp_path / f"f{k}.png", dpi=60))
        plt.close(fig)
    assert paths[0].read_bytes() == paths[1].read_bytes()


# --- notebook display helpers ----------------------------------------------------------------
def test_display_helpers():
    v = fg.SurfaceView(Parameters("12.54", "0.06", "-1e-3"), "0.3", dpi=40)
    assert v._repr_png_()[:4] == b"\x89PNG"
    assert "SurfaceView" in repr(v)
    fig = pf.fig2()
    view = fg.show(fig, dpi=40)
    assert view._repr_png_()[:4] == b"\x89PNG"
    assert fig.number not in plt.get_fignums()  # detached from pyplot: displayed once
    from riemann_tre.integrals.carlson import F

    r = F(Parameters("12.54", "0.06", "-1e-3"), "0.3", dps=15)
    html = fg.show_result(r, "F(0.3)")._repr_html_()
    assert "F(0.3)" in html and r.method in html and "rigorous" in html


# --- the figures CLI -------------------------------------------------------------------------
@pytest.fixture
def fast_figures(monkeypatch):
    for name in NAMES:
        monkeypatch.setitem(pf.FIGURES, name, functools.partial(pf.FIGURES[name], **FAST[name]))


def test_cli_figures_writes_all(tmp_path, capsys, fast_figures):
    out = tmp_path / "figs"
    assert main(["figures", "--out", str(out), "--dpi", "40", "--dps", "15", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    want = [str(out / f"{n}.png") for n in NAMES]
    assert data == {"files": want}
    assert sorted(p.name for p in out.iterdir()) == sorted(f"{n}.png" for n in NAMES)
    for p in out.iterdir():
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 1000


def test_cli_figures_svg(tmp_path, capsys, fast_figures):
    assert main(["figures", "--out", str(tmp_path), "--select", "fig2, fig8", "--format",
                 "svg", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data == {"files": [str(tmp_path / "fig2.svg"), str(tmp_path / "fig8.svg")]}
    assert b"<svg" in (tmp_path / "fig8.svg").read_bytes()[:1000]


def test_cli_figures_select(tmp_path, capsys, fast_figures):
    assert main(["figures", "--out", str(tmp_path), "--select", "fig9,fig2", "--format", "pdf",
                 "--dpi", "40"]) == 0
    lines = capsys.readouterr().out.split()
    assert lines == [str(tmp_path / "fig9.pdf"), str(tmp_path / "fig2.pdf")]
    assert (tmp_path / "fig9.pdf").read_bytes()[:4] == b"%PDF"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig2.pdf", "fig9.pdf"]


def test_cli_figures_unknown_name(tmp_path, capsys):
    assert main(["figures", "--out", str(tmp_path), "--select", "fig11"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "fig11" in err and all(n in err for n in NAMES)
    assert not list(tmp_path.iterdir())
    with pytest.raises(ParameterError):
        selected_names("fig2,nope")
    assert selected_names(None) == NAMES
    assert main(["figures", "--format", "jpg"]) == 2


# --- the animation ---------------------------------------------------------------------------
#: the racket and the book of Table 1 (a, b as printed)
RACKET = Body.from_ab("12.54", "0.06", name="racket")
BOOK = Body.from_ab("1.11", "0.31", name="book")


def test_throw_is_the_symmetric_tre():
    th = throw(RACKET, "0", 9)
    assert th.psi[0] == pytest.approx(-np.pi / 2 + th.epsilon, abs=1e-12)
    assert th.psi[-1] == pytest.approx(np.pi / 2 - th.epsilon, abs=1e-8)  # Delta psi = pi - 2eps
    assert th.phi[-1] == pytest.approx(2 * np.pi, abs=1e-9)  # one turn of the handle
    assert th.twist == pytest.approx(np.pi - 2 * th.epsilon, abs=1e-8)
    # Z is along J: R^T e_Z = J / |J| in the body axes
    Jb = np.einsum("nji,j->ni", th.R, [0.0, 0.0, 1.0])
    assert np.allclose(Jb, th.J / np.linalg.norm(th.J, axis=1)[:, None], atol=1e-9)
    assert max(th.drift.values()) < 1e-9


def test_rotation_has_the_body_angular_velocity():
    th = throw(RACKET, "-1e-3", 801)
    dt = th.t[1] - th.t[0]
    Rdot = (th.R[2:] - th.R[:-2]) / (2 * dt)
    Om = th.J[1:-1] / np.array([float(v) for v in th.body.moments])
    S = np.einsum("nji,njk->nik", th.R[1:-1], Rdot)  # R^T Rdot = [Omega]_x
    got = np.stack([S[:, 2, 1], S[:, 0, 2], S[:, 1, 0]], axis=1)
    assert np.allclose(got, Om, atol=1e-4 * np.abs(Om).max())
    assert np.allclose(S + np.transpose(S, (0, 2, 1)), 0, atol=1e-4)
    R = euler_rotation(th.phi, th.theta, th.psi)
    assert np.allclose(np.einsum("nij,nkj->nik", R, R), np.eye(3), atol=1e-12)


def test_animate_writes_the_frames(tmp_path):
    out = animate(RACKET, tmp_path / "tre.gif", frames=5, fps=10, dpi=30, size=3)
    with Image.open(out) as im:
        assert im.format == "GIF" and im.n_frames == 5
        assert im.info.get("duration") == 100
        im.seek(4)
        assert im.info.get("duration") == 100 + 1000  # the last frame pauses 1 s by default


def test_animation_is_800_pixels_by_default(tmp_path):
    out = animate(RACKET, tmp_path / "big.gif", frames=2, pause=0)
    with Image.open(out) as im:
        assert im.size[0] >= 800 and im.size[1] >= 800
    with pytest.raises(ParameterError):
        animate(RACKET, tmp_path / "x.gif", frames=2, pause=-1)


def test_flip_sequence_follows_the_throw():
    from riemann_tre.figures.animation import flip_sequence_figure

    fig = flip_sequence_figure(RACKET, "0", panels=4)
    th = throw(RACKET, "0", 4)
    titles = [ax.get_title(loc="left") for ax in fig.axes]
    assert [t[:3] for t in titles] == ["(a)", "(b)", "(c)", "(d)"]
    for t, phi, psi in zip(titles, th.phi, th.psi):  # the readout is the throw's Euler angles
        assert f"\\phi = {np.degrees(phi):.0f}^" in t and f"\\psi = {np.degrees(psi):.0f}^" in t
    with pytest.raises(ParameterError):
        flip_sequence_figure(RACKET, panels=1)


def test_animate_other_body_and_errors(tmp_path):
    out = animate(BOOK, tmp_path / "book.gif", frames=3, dpi=25, size=2.5)
    with Image.open(out) as im:
        assert im.n_frames == 3
    with pytest.raises(ParameterError):
        animate(RACKET, tmp_path / "x.png", frames=3)
    with pytest.raises(ParameterError):
        animate(RACKET, tmp_path / "x.gif", frames=3, shape="teapot")
    with pytest.raises(ParameterError):
        throw(RACKET, "0", 1)
    with pytest.raises(ParameterError):
        throw("teapot")  # a name is not a body: names are the CLI's (Table 1 is the paper's)
    with pytest.raises(ParameterError):
        throw(("1.11", "0.31", "0"), "0")  # c given twice


def test_throw_takes_parameters():
    # (a, b, c) or Parameters: the body of Body.from_ab, the same throw as the named body
    by_body = throw(BOOK, "1e-3", 4)
    for spec in (("1.11", "0.31", "1e-3"), Parameters("1.11", "0.31", "1e-3")):
        th = throw(spec, frames=4)
        assert th.params == by_body.params and th.epsilon == by_body.epsilon
        assert np.allclose(th.R, by_body.R, atol=1e-12)


def test_cli_animate(tmp_path, capsys):
    out = tmp_path / "a.gif"
    assert main(["animate", "--out", str(out), "--frames", "3", "--dps", "15", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["files"] == [str(out)] and data["frames"] == 3
    with Image.open(out) as im:
        assert im.n_frames == 3
    assert main(["animate", "--body", "teapot", "--out", str(tmp_path / "b.gif")]) == 2
    assert "teapot" in capsys.readouterr().err


def test_twist_atlas_colour_scale_resolves_the_real_bodies_and_its_key_is_off_the_data(
        tmp_path):
    from riemann_tre.sweep.atlas import compute_atlas, draw_atlas

    compute_atlas("twist-defect", tmp_path / "td", resolution=2, dps=15, engine="serial",
                  progress=False)
    fig = draw_atlas(tmp_path / "td")
    fig.draw_without_rendering()
    r = fig.canvas.get_renderer()
    panels = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    meshes = [m for ax in panels for m in ax.collections if m.get_array() is not None]
    assert meshes
    for m in meshes:
        # log10 eps_S from -1 to 0.2 (the real bodies) spans half of the colour map, not a
        # sliver at its top as on a linear scale down to the -100 of large ab
        lo, hi = float(m.norm(-1.0)), float(m.norm(0.2))
        assert hi - lo >= 0.45, (lo, hi)
    key = _one(fig, "atlas-key").get_window_extent(r)
    for ax in panels:
        assert not key.overlaps(ax.get_window_extent(r))
        assert not [t for t in ax.texts if t.get_text().startswith("hatched")]


def test_cli_figures_help_lists_every_figure(capsys):
    """Issue 21: the help named 9 of the 13 figures the command writes."""
    assert main(["figures", "--help"]) == 0
    words = set(re.findall(r"\w+", capsys.readouterr().out))
    missing = [name for name in pf.FIGURES if name not in words]
    assert not missing, missing

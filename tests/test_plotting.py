"""The figure renderers (riemann_tre.figures): each figure renders, with the right structure."""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import mpmath  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from hypothesis import HealthCheck, assume, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from matplotlib.path import Path as MplPath  # noqa: E402

import riemann_tre.figures as pl  # noqa: E402
from riemann_tre import DomainError, ParameterError, Parameters  # noqa: E402
from riemann_tre.figures import (  # noqa: E402
    DisplayScale,
    plot_domain_coloring,
    plot_phase_space,
    plot_riemann_surface,
    plot_sheets_3d,
    plot_twist_map,
    save_figure,
    surface_figure,
    twist_map_figure,
)
from riemann_tre.figures.maps import sheet_values  # noqa: E402
from riemann_tre.geometry.curve import LOWER, UPPER, principal_y  # noqa: E402

P_POSSIBLE = Parameters("12.54", "0.06", "-1e-3")  # oscillating, beta = 1/60
P_IMPOSSIBLE = Parameters("12.54", "0.06", "0.01")  # rotating, beta = -1/6
LABELS = {"alpha": r"$\alpha$", "beta": r"$\beta$", "zero": "$0$", "one": "$1$"}


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _by_gid(ax, prefix: str) -> list:
    return [a for a in ax.findobj() if (a.get_gid() or "").startswith(prefix)]


def _one(ax, gid: str):
    found = [a for a in ax.findobj() if a.get_gid() == gid]
    assert len(found) == 1, (gid, found)
    return found[0]


def _xy(artist) -> np.ndarray:
    return np.column_stack([artist.get_xdata(), artist.get_ydata()]).astype(float)


def test_all_is_pinned():
    assert sorted(pl.__all__) == sorted(
        ["BLUE", "COLUMN", "FULL", "GREY_MARGIN", "MIN_FONT", "label_panels", "lightness",
         "OKABE_ITO", "PaperFigure", "RED", "STYLE", "STYLE_NAME", "DisplayScale", "FigureView",
         "FlipCurve", "MonsterCurve", "ReferenceCurve", "ResultView", "SurfaceView",
         "TwistCurve", "domain_coloring_figure", "figure_png", "flip_curve",
         "flip_curve_figure", "monster_curve", "monster_figure", "paper_style",
         "phase_space_figure", "plot_domain_coloring", "plot_flip_curve",
         "plot_monster_curves", "plot_phase_space", "plot_riemann_surface", "plot_sheets_3d",
         "plot_twist_curve", "plot_twist_map", "save_figure", "sheets_3d_figure", "show",
         "show_result", "surface_figure", "twist_curve", "twist_curve_figure",
         "twist_map_figure"]
    )
    for name in pl.__all__:
        assert hasattr(pl, name), name


def test_modules_stay_small_and_paper_free():
    # issue 9: no module over ~600 lines; the library's figures never import the paper
    import pathlib

    root = pathlib.Path(pl.__file__).parent
    for path in root.glob("*.py"):
        text = path.read_text()
        assert text.count("\n") <= 620, path.name
        assert "paper_checks" not in text.replace("``paper_checks.figures``", ""), path.name
        assert "TABLE1" not in text and "paper_bounds" not in text, path.name


def test_backend_is_non_interactive():
    assert matplotlib.get_backend().lower() == "agg"


# --- the display coordinate ---------------------------------------------------------------
def test_display_scale_is_monotone_and_invertible():
    pts = [-209.0, -1e-9, 0.0, 1e-4, 1.0]
    s = DisplayScale.from_points(pts)
    assert np.allclose(s(np.array(pts)), np.arange(5))
    x = np.concatenate([-np.logspace(-12, 4, 300)[::-1], [0.0], np.logspace(-12, 1, 300)])
    d = s(x)
    assert np.all(np.diff(d) > 0)
    assert np.allclose(s.inverse(d), x, rtol=1e-9, atol=1e-15)
    y = np.linspace(-3, 3, 41)
    assert np.allclose(s.im(-y), -s.im(y))
    assert np.allclose(s.im_inverse(s.im(y)), y, rtol=1e-6, atol=1e-12)


def test_sheet_values_are_the_curve_convention():
    # The grids of the pictures use curve.principal_y_array (the one convention).
    p = P_POSSIBLE
    s = DisplayScale.from_points([float(p.alpha), float(p.beta), 0.0, 1.0])
    rng = np.random.default_rng(3)
    dre = rng.uniform(-0.5, 3.5, 30)
    dim = rng.uniform(0.05, 1.5, 30) * rng.choice([-1, 1], 30)
    got = sheet_values(p, s, dre, dim, UPPER)
    x = s.to_x(dre, dim)
    want = np.array([complex(principal_y(p, mpmath.mpc(z))) for z in x])
    assert np.allclose(got, want, rtol=1e-10)
    assert np.allclose(sheet_values(p, s, dre, dim, LOWER), -want, rtol=1e-10)


# --- Fig. 3 ----------------------------------------------------------------------------
def test_fig3_possible_structure():
    ax = plot_riemann_surface(P_POSSIBLE, "0.3")
    for sheet in ("upper", "lower"):
        markers = _by_gid(ax, "branch-point:")
        keys = sorted(m.get_gid().split(":")[1] for m in markers if m.get_gid().endswith(sheet))
        assert keys == sorted(LABELS)  # four branch points on each sheet
        for key, text in LABELS.items():
            assert _one(ax, f"label:{key}:{sheet}").get_text() == text
        assert len(_by_gid(ax, "cut:")) == 6  # [0, beta] and two rays, on both sheets
        assert _one(ax, f"sheet:{sheet}") is not None
    assert len(_by_gid(ax, "connector:")) == 4
    # delta lies on the upper sheet only, drawn on that sheet's layer
    parts = _by_gid(ax, "cycle:")
    assert parts and all(a.get_gid().startswith("cycle:delta:upper") for a in parts)
    upper, lower = _one(ax, "sheet:upper"), _one(ax, "sheet:lower")
    poly = MplPath(upper.get_xy())
    for a in parts:
        assert np.all(poly.contains_points(_xy(a)))
        assert a.get_zorder() > upper.get_zorder() > lower.get_zorder()
    # delta encloses the display images of beta and 0, not alpha or 1
    loop = MplPath(np.concatenate([_xy(a) for a in parts]))
    for key, inside in [("beta", True), ("zero", True), ("alpha", False), ("one", False)]:
        pt = _xy(_one(ax, f"branch-point:{key}:upper"))
        assert bool(loop.contains_points(pt)[0]) is inside
    g = _one(ax, "gamma")
    assert matplotlib.colors.to_hex(g.get_color()) == pl.BLUE.lower()
    assert _one(ax, "u-marker").get_marker() == "x"
    assert not _by_gid(ax, "pole")


def test_fig3_vertical_has_alpha_at_bottom_and_horizontal_upper_sheet_on_top():
    ax = plot_riemann_surface(P_POSSIBLE, "0.3")
    ys = [float(_xy(_one(ax, f"branch-point:{k}:upper"))[0, 1])
          for k in ("alpha", "zero", "beta", "one")]
    assert ys == sorted(ys)  # alpha < 0 < beta < 1 from bottom to top
    ax = plot_riemann_surface(P_POSSIBLE, "0.3", orientation="horizontal")
    xs = [float(_xy(_one(ax, f"branch-point:{k}:lower"))[0, 0])
          for k in ("alpha", "zero", "beta", "one")]
    assert xs == sorted(xs)
    up = _one(ax, "sheet:upper").get_xy()[:, 1].mean()
    lo = _one(ax, "sheet:lower").get_xy()[:, 1].mean()
    assert up > lo
    with pytest.raises(ParameterError):
        plot_riemann_surface(P_POSSIBLE, "0.3", orientation="diagonal")


def test_fig3_impossible_delta_tilde_visits_both_sheets():
    ax = plot_riemann_surface(P_IMPOSSIBLE, "0.05")
    parts = _by_gid(ax, "cycle:")
    sheets = [a.get_gid().split(":")[2] for a in parts]
    assert all(a.get_gid().startswith("cycle:delta-tilde:") for a in parts)
    assert sheets == ["upper", "lower", "upper"]  # one sheet change per turn round 0
    assert _one(ax, "label:delta-tilde").get_text() == r"$\widetilde{\delta}$"
    # the lower-sheet part is labelled too, dashed, and each change of sheet is marked on both
    assert _one(ax, "label:delta-tilde:lower").get_text() == r"$\widetilde{\delta}$"
    for a in parts:
        sheet = a.get_gid().split(":")[2]
        poly = MplPath(_one(ax, f"sheet:{sheet}").get_xy())
        assert np.all(poly.contains_points(_xy(a)))
        assert (a.get_linestyle() == "-") is (sheet == "upper")
    assert len(_by_gid(ax, "sheet-change:")) == 4  # two changes, each on both sheets


def test_fig3_tiny_beta_keeps_four_points_apart():
    ax = plot_riemann_surface(Parameters("12.54", "0.06", "-6e-11"), "1e-4")  # beta = 1e-9
    ys = sorted(float(_xy(_one(ax, f"branch-point:{k}:upper"))[0, 1])
                for k in ("alpha", "zero", "beta", "one"))
    assert min(np.diff(ys)) > 0.5  # display units: all visibly separated


def test_fig3_separatrix_shows_the_pole():
    ax = plot_riemann_surface(Parameters("12.54", "0.06", "0"), "0.3")
    assert len(_by_gid(ax, "pole:")) == 2
    assert not _by_gid(ax, "branch-point:beta")
    assert len(_by_gid(ax, "branch-point:")) == 4  # alpha and 1 on both sheets


def test_fig3_bad_u():
    with pytest.raises(DomainError):
        plot_riemann_surface(P_POSSIBLE, "0.01")  # inside the cut [0, beta]
    with pytest.raises(DomainError):
        plot_riemann_surface(P_POSSIBLE, "1.5")


def test_surface_figure_two_panels():
    fig = surface_figure(P_POSSIBLE, P_IMPOSSIBLE, "0.3", "0.05")
    assert len(fig.axes) == 2
    left, right = fig.axes
    assert left.get_title(loc="left").startswith("(a)  twist possible")
    assert right.get_title(loc="left").startswith("(b)  twist impossible")
    assert _by_gid(left, "cycle:delta:") and _by_gid(right, "cycle:delta-tilde:")
    # the same sheet geometry in both panels: equal sheets, equal data spans, equal footers
    fig.draw_without_rendering()
    for name in ("upper", "lower"):
        a, b = (_one(ax, f"sheet:{name}").get_window_extent() for ax in (left, right))
        assert a.width == pytest.approx(b.width, rel=1e-6)
        assert a.height == pytest.approx(b.height, rel=1e-6)
    fa, fb = (_one(ax, "footer").get_window_extent() for ax in (left, right))
    assert fa.y1 == pytest.approx(fb.y1, abs=0.5)


# --- companions ----------------------------------------------------------------------------
@pytest.mark.parametrize("part", ["re", "im"])
def test_sheets_3d(part):
    ax = plot_sheets_3d(P_POSSIBLE, part, n=15)
    assert ax.name == "3d"
    assert len(_by_gid(ax, "surface:")) == 2
    assert len(_by_gid(ax, "seam:")) == 6
    with pytest.raises(ParameterError):
        plot_sheets_3d(P_POSSIBLE, "abs")


def test_sheets_3d_told_apart_in_colour_and_grey_and_every_curve_explained():
    from matplotlib.colors import rgb_to_hsv, to_rgb

    fig = pl.sheets_3d_figure(P_POSSIBLE, n=12)
    fig.draw_without_rendering()
    faces = {}
    for sheet in ("upper", "lower"):
        surfs = _by_gid(fig, f"surface:{sheet}")
        assert len(surfs) == 2
        faces[sheet] = np.asarray(surfs[0].get_facecolor())[:, :3].mean(axis=0)
    hue = {k: float(rgb_to_hsv(v)[0]) for k, v in faces.items()}
    gap = abs(hue["upper"] - hue["lower"])
    assert min(gap, 1 - gap) > 0.2  # two hues, not two blues
    assert abs(pl.lightness(faces["upper"]) - pl.lightness(faces["lower"])) >= pl.GREY_MARGIN
    leg = _one(fig, "sheets-legend")
    texts = [t.get_text() for t in leg.get_texts()]
    assert any("upper sheet" in t for t in texts) and any("lower sheet" in t for t in texts)
    seams = _by_gid(fig, "seam:")
    assert seams
    seam_entries = [h for h, t in zip(leg.legend_handles, texts) if "seam" in t]
    assert len(seam_entries) == 1
    assert all(to_rgb(s.get_color()) == to_rgb(seam_entries[0].get_color()) for s in seams)
    patches = [h for h, t in zip(leg.legend_handles, texts) if t.startswith(("upper", "lower"))]
    got = sorted(tuple(np.round(to_rgb(h.get_facecolor()[:3]), 3)) for h in patches)
    want = sorted(tuple(np.round(v, 3)) for v in faces.values())
    assert got == want  # the legend's colours are the surfaces' colours
    for ax in fig.axes:  # no labels in the scene, where the seams would cross them
        if ax.name == "3d":
            assert not [t for t in ax.texts if t.get_text().strip()]


def test_domain_coloring():
    ax = plot_domain_coloring(P_IMPOSSIBLE, LOWER, n=40)
    im = _one(ax, "domain-coloring:lower")
    arr = im.get_array()
    assert arr.shape == (40, 40, 3) and np.all(np.isfinite(arr))
    assert len(_by_gid(ax, "branch-point:")) == 4
    with pytest.raises(ParameterError):
        plot_domain_coloring(P_IMPOSSIBLE, 0)


def _hue_jumps(rgb):
    """The largest change of hue (in turns, circular) between horizontally adjacent pixels."""
    from matplotlib.colors import rgb_to_hsv

    h = rgb_to_hsv(np.clip(rgb, 0, 1))[..., 0]
    d = np.abs(np.diff(h, axis=1))
    return np.minimum(d, 1 - d).max(axis=1)


@pytest.mark.parametrize("p", [P_IMPOSSIBLE, P_POSSIBLE, Parameters("12.54", "0.06", "-6e-11")])
def test_domain_coloring_has_no_sharp_edges_off_the_cuts(p):
    # off the real axis (where the cuts are) the colours change smoothly: at most 0.1 of a
    # turn of hue between neighbouring pixels of a 240 x 240 picture, 0.4 away from the axis
    # (with one imaginary scale for a real axis compressed near alpha, the hue jumped by 0.2
    # to 0.5 of a turn along the whole vertical line through alpha, which looks like a cut)
    for sheet in (UPPER, LOWER):
        ax = plot_domain_coloring(p, sheet, n=240)
        im = _one(ax, "domain-coloring:" + ("upper" if sheet == UPPER else "lower"))
        rgb = np.asarray(im.get_array())
        y0, y1 = im.get_extent()[2:]
        rows = np.linspace(y0, y1, rgb.shape[0])
        off_axis = np.abs(rows) > 0.4
        assert _hue_jumps(rgb)[off_axis].max() < 0.1
        # the real axis has its jumps: the cuts (the hue turns by half a cycle across them)
        assert _hue_jumps(np.swapaxes(rgb, 0, 1)).max() > 0.3
        plt.close(ax.figure)


def test_domain_coloring_keys_off_the_wheel_and_the_picture():
    from matplotlib.text import Text

    fig = pl.domain_coloring_figure(P_IMPOSSIBLE, n=40)
    fig.draw_without_rendering()
    r = fig.canvas.get_renderer()
    wheels = [a for a in fig.findobj() if a.get_gid() == "hue-key"]
    bars = [a for a in fig.findobj() if a.get_gid() == "brightness-key"]
    assert len(wheels) == 2 and len(bars) == 2  # a hue and a brightness key per sheet
    pictures = [ax for ax in fig.axes if _by_gid(ax, "domain-coloring:")]
    page = fig.bbox
    for key in wheels:
        ring = key.get_window_extent(r)
        labels = [t for t in key.findobj(Text) if t.get_text() and t.get_visible()
                  and t in key.get_xticklabels()]
        assert len(labels) == 4
        for t in labels:  # pi and the other labels beside the wheel, not on it
            bb = t.get_window_extent(r)
            assert not bb.overlaps(ring), t.get_text()
            assert not any(bb.overlaps(ax.get_window_extent(r)) for ax in pictures)
            assert page.x0 <= bb.x0 and bb.x1 <= page.x1, t.get_text()


# --- Fig. 2 --------------------------------------------------------------------------------
def test_phase_space():
    ax = plot_phase_space(12.0, 0.05)  # Fig. 2's a, b
    sep = _by_gid(ax, "separatrix")
    assert len(sep) == 2
    assert matplotlib.colors.to_hex(sep[0].get_color()) == pl.OKABE_ITO["vermillion"].lower()
    osc = _by_gid(ax, "trajectory:oscillating")
    rot = _by_gid(ax, "trajectory:rotating")
    assert osc and rot
    assert all(matplotlib.colors.to_hex(a.get_color()) == pl.BLUE.lower() for a in osc)
    assert all(matplotlib.colors.to_hex(a.get_color()) == "#000000" for a in rot)
    assert ax.get_xlabel() == r"$\psi$" and ax.get_ylabel() == r"$d\psi/d\phi$"


# --- Fig. 7 --------------------------------------------------------------------------------
def test_twist_map_levels():
    for levels in (5, 12):
        ax = plot_twist_map(12.54, 0.06, n=30, levels=levels)
        cs = _one(ax, "twist-contours")
        assert len(cs.levels) == levels + 1
        assert cs.levels[0] == 0.0
    with pytest.raises(ParameterError):
        plot_twist_map(12.54, 0.06, n=10, levels=0)


def test_fig7_zoom():
    zoom = ((-1.9, -1.2), (0.0, 0.3))
    fig = twist_map_figure(12.54, 0.06, zoom, n=30, levels=8)
    main, zoomed = fig.axes[0], fig.axes[1]  # then the two colour bars
    rect = _one(main, "zoom-rectangle")
    assert np.allclose(rect.get_xy(), (-1.9, 0.0))
    assert np.isclose(rect.get_width(), 0.7) and np.isclose(rect.get_height(), 0.3)
    assert np.allclose(zoomed.get_xlim(), zoom[0]) and np.allclose(zoomed.get_ylim(), zoom[1])
    assert len(_one(zoomed, "twist-contours").levels) == 9


def test_fig7_pi_is_a_band_edge_and_the_separatrix_shows_in_grey():
    from riemann_tre.mechanics.twist_map import separatrix_v, twist_grid

    fig = twist_map_figure(12.54, 0.06, n=40, levels=16)
    main, zoomed, cbar = fig.axes[0], fig.axes[1], fig.axes[2]
    for ax in (main, zoomed):
        edges = np.asarray(_one(ax, "twist-contours").levels)
        assert edges.size == 17 and edges[0] == 0.0
        assert np.min(np.abs(edges - np.pi)) < 1e-12  # pi, the TRE level, is a band edge
    ticks = cbar.get_yticks()
    assert np.pi in ticks or np.any(np.isclose(ticks, np.pi))
    assert all(np.min(np.abs(edges - t)) < 1e-9 for t in ticks)  # ticks on band edges
    # in grey: along the separatrix, on the bands either side of it, the line (vermillion on
    # a black casing) differs from the band by at least GREY_MARGIN in L*
    cs = _one(main, "twist-contours")
    sep = _by_gid(main, "separatrix")[0]
    casing = [pe._gc["foreground"] for pe in sep.get_path_effects() if hasattr(pe, "_gc")
              and "foreground" in pe._gc]
    inks = [sep.get_color()] + casing
    psi = np.linspace(-np.pi, np.pi, 61)
    for side in (0.97, 1.03):
        v = side * separatrix_v(12.54, 0.06, psi)
        z = twist_grid(12.54, 0.06, psi, v, absolute=True)
        bands = cs.cmap(cs.norm(np.clip(z, 0, edges[-1] - 1e-9)))
        for rgb in bands:
            contrast = max(abs(pl.lightness(ink) - pl.lightness(rgb[:3])) for ink in inks)
            assert contrast >= pl.GREY_MARGIN, (inks, rgb)
    # the casing is what does it: vermillion alone is lost on some band of the map
    all_bands = [cs.cmap(cs.norm(0.5 * (lo + hi))) for lo, hi in zip(edges[:-1], edges[1:])]
    assert min(abs(pl.lightness(sep.get_color()) - pl.lightness(c[:3])) for c in all_bands) \
        < pl.GREY_MARGIN


# --- saving --------------------------------------------------------------------------------
@pytest.mark.parametrize("suffix", ["png", "pdf", "svg"])
def test_save_figure_is_deterministic(tmp_path, suffix):
    fig = surface_figure(P_POSSIBLE, P_IMPOSSIBLE, "0.3", "0.05")
    p1 = save_figure(fig, tmp_path / f"a.{suffix}", dpi=50)
    p2 = save_figure(fig, tmp_path / f"b.{suffix}", dpi=50)
    assert p1.read_bytes() == p2.read_bytes()
    assert p1.stat().st_size > 1000


# --- Fig. 3 labels never collide (issue 14) -------------------------------------------------
LABEL_CASES = [("12.54", "0.06", "-1e-3", "0.3"), ("12.54", "0.06", "0.01", "0.05"),
               ("12.54", "0.06", "-6e-11", "1e-4"), ("12.54", "0.06", "0", "0.3"),
               ("1.11", "0.31", "-0.2", "0.9"), ("2.92", "0.0972", "0.05", "0.2"),
               ("100", "0.5", "-1e-6", "0.5"), ("1.11", "0.31", "0.2", "0.5")]


@pytest.mark.parametrize("orientation", ["vertical", "horizontal"])
@pytest.mark.parametrize("abcu", LABEL_CASES)
def test_fig3_labels_do_not_collide(abcu, orientation):
    import itertools

    from matplotlib.text import Text

    ax = plot_riemann_surface(Parameters(*abcu[:3]), abcu[3], orientation=orientation)
    fig = ax.figure
    fig.draw_without_rendering()
    r = fig.canvas.get_renderer()
    texts = [t for t in ax.findobj(Text) if (t.get_gid() or "").startswith("label:")]
    assert len(texts) >= 8
    for s, t in itertools.combinations(texts, 2):  # no two labels overlap
        assert not s.get_window_extent(r).overlaps(t.get_window_extent(r)), (s.get_gid(),
                                                                              t.get_gid())
    for sheet in ("upper", "lower"):  # the labels of a sheet lie wholly on it
        poly = _one(ax, f"sheet:{sheet}")
        path = poly.get_transform().transform_path(poly.get_path())
        for t in texts:
            gid = t.get_gid()
            if gid.endswith(":" + sheet) and not gid.startswith("label:sheet"):
                bb = t.get_window_extent(r)
                corners = [[bb.x0, bb.y0], [bb.x1, bb.y0], [bb.x0, bb.y1], [bb.x1, bb.y1]]
                assert path.contains_points(corners).all(), gid


# --- Fig. 3: label boxes clear of every curve and marker (issue 21) -------------------------
#: curves a label's box must not meet, and markers it must not cover (gid prefixes)
CURVES = ("cycle:", "gamma", "cut:", "connector:")
MARKERS = ("branch-point:", "sheet-change:", "u-marker", "pole:")


def _label_box(t, r):
    patch = t.get_bbox_patch()
    return (patch if patch is not None else t).get_window_extent(r)


def _sheet_of_label(gid: str) -> str:
    return "lower" if gid.endswith(":lower") else "upper"


def label_collisions(ax) -> list[str]:
    """Every collision of a Fig. 3 label with another label, with a curve or a marker drawn
    above its sheet, or with its sheet's edge, from the renderer's boxes (matplotlib's own
    path-box intersection, nothing of the placement code)."""
    import itertools

    from matplotlib.lines import Line2D
    from matplotlib.text import Text
    from matplotlib.transforms import Bbox

    fig = ax.figure
    fig.draw_without_rendering()
    r = fig.canvas.get_renderer()
    labels = [t for t in ax.findobj(Text) if (t.get_gid() or "").startswith("label:")]
    boxes = {t.get_gid(): _label_box(t, r) for t in labels}
    out = [f"{s} / {t}" for s, t in itertools.combinations(boxes, 2)
           if boxes[s].overlaps(boxes[t])]
    lines = [ln for ln in ax.findobj(Line2D) if ln.get_gid()]
    for t in labels:
        gid = t.get_gid()
        if gid.startswith("label:sheet"):
            continue  # beside the sheets, checked against the other labels only
        sheet = _one(ax, f"sheet:{_sheet_of_label(gid)}")
        box = boxes[gid]
        spath = sheet.get_transform().transform_path(sheet.get_path())
        corners = [[box.x0, box.y0], [box.x1, box.y0], [box.x0, box.y1], [box.x1, box.y1]]
        if not spath.contains_points(corners).all():
            out.append(f"{gid} / edge of {sheet.get_gid()}")
        for ln in lines:
            if ln.get_zorder() <= sheet.get_zorder():
                continue  # under the label's sheet: hidden there
            lg = ln.get_gid()
            path = ln.get_transform().transform_path(ln.get_path())
            if lg.startswith(CURVES) and path.intersects_bbox(box, filled=False):
                out.append(f"{gid} / {lg}")
            if lg.startswith(MARKERS):
                x, y = path.vertices[0]
                h = r.points_to_pixels(ln.get_markersize()) / 2
                if Bbox.from_extents(x - h, y - h, x + h, y + h).overlaps(box):
                    out.append(f"{gid} / {lg}")
    return out


@st.composite
def surfaces(draw):
    """(a, b, c, u) of a drawable Fig. 3: a twist-possible cycle delta (|beta| < u < 1) or,
    on a rotating trajectory, delta-tilde (u < |beta|)."""
    a = draw(st.floats(0.3, 300.0))
    b = draw(st.floats(0.005, 0.95))
    rotating = draw(st.booleans())
    f = draw(st.floats(1e-6, 0.98))
    c = b * f if rotating else -b * f
    c = float(f"{c:.3g}")
    assume(-b < c < a and c != 0)
    p = Parameters(repr(a), repr(b), repr(c))
    beta, top = abs(float(p.beta)), min(1.0, abs(float(p.alpha)))  # u < min(1, |alpha|)
    tilde = rotating and beta > 0.02 and draw(st.booleans())
    lo, hi = (0.0, min(beta, top)) if tilde else (beta, top)
    assume(hi - lo > 0.02)
    g = draw(st.floats(0.15, 0.85))
    u = float(f"{lo + g * (hi - lo):.3g}")
    assume(lo < u < hi)
    return repr(a), repr(b), repr(c), repr(u)


@pytest.mark.parametrize("orientation", ["horizontal", "vertical"])
@settings(max_examples=int(os.environ.get("FIG3_EXAMPLES", "6")), deadline=None,
          suppress_health_check=[HealthCheck.filter_too_much])
@given(abcu=surfaces())
def test_fig3_label_boxes_clear_of_curves_and_markers(orientation, abcu):
    ax = plot_riemann_surface(Parameters(*abcu[:3]), abcu[3], orientation=orientation,
                              n_samples=40)
    assert label_collisions(ax) == [], abcu
    plt.close(ax.figure)


@pytest.mark.parametrize("orientation", ["horizontal", "vertical"])
@pytest.mark.parametrize("abcu", [("12.54", "0.06", "-1e-3", "0.3"),
                                  ("12.54", "0.06", "0.01", "0.05")])
def test_fig3_of_the_paper_clear_of_collisions(orientation, abcu):
    # the racket of Figs. 3 and 7: before issue 21, the "0" label's box cut the delta and the
    # delta-tilde loops and the lower delta-tilde label sat on the change-of-sheet ring
    ax = plot_riemann_surface(Parameters(*abcu[:3]), abcu[3], orientation=orientation)
    assert label_collisions(ax) == []


def test_label_collisions_are_found():
    # the check can fail: a label put on the loop and on a branch point is reported
    ax = plot_riemann_surface(P_POSSIBLE, "0.3", orientation="horizontal", n_samples=40)
    zero = _one(ax, "label:zero:upper")
    ax.figure.draw_without_rendering()
    placer = next(a for a in ax.get_children() if type(a).__name__ == "_LabelPlacer")
    placer.set_visible(False)  # keep the label where it is put below
    zero.xyann = (0.0, 0.0)
    found = label_collisions(ax)
    assert "label:zero:upper / branch-point:zero:upper" in found


def test_surface_view_saves_at_any_dpi(tmp_path):
    from PIL import Image

    from riemann_tre.figures.views import SurfaceView

    v = SurfaceView(P_POSSIBLE, "0.3")
    for dpi in (80, 450):
        v.savefig(tmp_path / f"s{dpi}.png", dpi=dpi)
        with Image.open(tmp_path / f"s{dpi}.png") as im:
            assert abs(im.size[0] - pl.COLUMN * dpi) < 1  # one column wide at that dpi
    v.savefig(tmp_path / "s.pdf")
    pdf = (tmp_path / "s.pdf").read_bytes()
    assert b"/Type3" not in pdf and b"STIX" in pdf
    assert not plt.get_fignums()  # closed after saving

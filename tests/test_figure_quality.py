"""Publication quality of every figure, read from the saved files (issue 14): journal sizes,
text of at least 7 pt, one font family, TrueType fonts in PDF, text as text in SVG, (a)/(b)
labels on multi-panel figures, and curves that stay apart in grey."""

from __future__ import annotations

import itertools
import json
import re
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.colors import to_rgb  # noqa: E402
from PIL import Image  # noqa: E402

import riemann_tre.figures as fg  # noqa: E402
from paper_checks.figures import FIGURES  # noqa: E402
from riemann_tre import Parameters  # noqa: E402

#: small sample counts that keep every figure fast
FAST = {"fig1": {}, "fig_bodies": {}, "fig_flip_sequence": {}, "fig_euler_angles": {},
        "fig2": {},
        "fig3": {"n_samples": 30}, "fig3_3d": {"n": 12}, "fig3_domain": {"n": 30},
        "fig7": {"n": 30, "levels": 8}, "fig8": {"n": 12}, "fig_dzhanibekov": {"n": 8},
        "fig9": {"n": 8}, "fig10": {"n": 6}}
WIDTHS = (fg.COLUMN, fg.FULL)
SVG = "{http://www.w3.org/2000/svg}"
#: curves that each caption tells apart (gids; every pair must differ in grey)
DISTINGUISHED = {
    "fig2": ["trajectory:oscillating", "trajectory:rotating", "separatrix"],
    "fig3": ["cycle:", "gamma"],
    "fig3_3d": ["surface:upper", "surface:lower"],
    "fig8": ["eps:above", "eps:below", "eps0"],
    "fig_dzhanibekov": ["dphi", "approximation", "asymptote"],
    "fig9": ["eps:c>0", "approx:c>0", "eps0"],
    "fig10": ["eps:c>0", "approx:c>0", "eps0"],
}


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    """Each figure rendered once and saved as PNG (at 100 dpi), SVG and PDF."""
    out = tmp_path_factory.mktemp("quality")
    plt.close("all")  # figures other tests left open would count against max_open_warning
    files, figs = {}, {}
    for name, recipe in FIGURES.items():
        fig = recipe(**FAST[name])
        files[name] = {ext: fg.save_figure(fig, out / f"{name}.{ext}", dpi=100)
                       for ext in ("png", "svg", "pdf")}
        figs[name] = fig
    yield files, figs
    plt.close("all")


def test_every_figure_is_checked():
    assert set(FAST) == set(FIGURES)


@pytest.mark.parametrize("name", list(FAST))
def test_journal_size_from_the_files(saved, name):
    files, _ = saved
    with Image.open(files[name]["png"]) as im:
        dpi = im.info["dpi"][0]
        w_in, h_in = im.size[0] / dpi, im.size[1] / dpi
    assert min(abs(w_in - w) for w in WIDTHS) < 0.02, (name, w_in)
    assert 1.5 < h_in < 9.0
    root = ET.parse(files[name]["svg"]).getroot()
    w_pt = float(root.get("width").removesuffix("pt"))
    assert w_pt / 72 == pytest.approx(w_in, abs=0.02)  # the same page in SVG


def _texts(svg_path):
    """(sizes of the tspans or of the text itself, font families) of every SVG text."""
    root = ET.parse(svg_path).getroot()
    out = []
    for t in root.iter(f"{SVG}text"):
        parts = [t] + list(t.iter(f"{SVG}tspan"))
        sizes, fams = [], set()
        for el in parts:
            style = el.get("style") or ""
            m = (re.search(r"font-size:\s*([0-9.]+)px", style)
                 or re.search(r"font:\s*[^;]*?([0-9.]+)px", style))
            if m:
                sizes.append(float(m.group(1)))
            f = re.search(r"font-family:\s*'([^']+)'", style)
            if f:
                fams.add(f.group(1))
        if sizes:
            out.append((sizes, fams))
    return out


@pytest.mark.parametrize("name", list(FAST))
def test_text_size_and_one_family_from_the_svg(saved, name):
    files, _ = saved
    texts = _texts(files[name]["svg"])
    assert len(texts) >= 5  # text kept as text (svg.fonttype "none"), not glyph outlines
    for sizes, fams in texts:
        # SVG user units are points (the page is 72 units per inch); the base size of each
        # text is its largest part, sub- and superscripts are mathtext's 0.7 of it
        assert max(sizes) >= fg.MIN_FONT - 1e-6, (name, sizes)
        assert min(sizes) >= 0.7 * fg.MIN_FONT - 1e-6, (name, sizes)
        # one family for text and mathematics (STIXSizeOneSym etc. are STIX's large glyphs)
        assert all(f.startswith("STIX") for f in fams), (name, fams)


@pytest.mark.parametrize("name", list(FAST))
def test_pdf_fonts_are_truetype(saved, name):
    files, _ = saved
    pdf = files[name]["pdf"].read_bytes()
    assert b"/Type3" not in pdf
    assert b"/CIDFontType2" in pdf or b"/TrueType" in pdf  # Type 42 (TrueType) embedding


@pytest.mark.parametrize("name", list(FAST))
def test_multi_panel_figures_are_labelled(saved, name):
    _, figs = saved
    fig = figs[name]
    panels = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"
              and not ax.get_gid() == "hue-key" and ax.get_position().width > 0.2]
    if len(panels) < 2:
        return
    labels = sorted(a.get_gid() for a in fig.findobj() if (a.get_gid() or "").startswith(
        "panel-label:"))
    assert labels == [f"panel-label:{chr(97 + k)}" for k in range(len(labels))]
    assert len(labels) >= 2


def _lightness_of(artist) -> float:
    """L* of a line; of a shaded surface, the mean over its faces."""
    if hasattr(artist, "get_color"):
        return fg.lightness(to_rgb(artist.get_color()))
    faces = artist.get_facecolor()
    return float(np.mean([fg.lightness(to_rgb(c[:3])) for c in faces]))


@pytest.mark.parametrize("name", sorted(DISTINGUISHED))
def test_distinguished_curves_differ_in_grey(saved, name):
    _, figs = saved
    fig = figs[name]
    light = {}
    for prefix in DISTINGUISHED[name]:
        found = [a for a in fig.findobj() if (a.get_gid() or "").startswith(prefix)]
        assert found, (name, prefix)
        vals = {round(_lightness_of(a), 1) for a in found}
        assert len(vals) == 1, (name, prefix, vals)  # one grey per role
        light[prefix] = vals.pop()
    for (p, lp), (q, lq) in itertools.combinations(light.items(), 2):
        assert abs(lp - lq) >= fg.GREY_MARGIN, (name, p, q, lp, lq)


def test_lightness_known_values():
    # CIE L*: black 0, white 100, mid grey 0.5 (sRGB) -> 53.39 (CIE 1976 definition)
    assert fg.lightness("k") == pytest.approx(0.0, abs=1e-9)
    assert fg.lightness("w") == pytest.approx(100.0, abs=1e-6)
    assert fg.lightness((0.5, 0.5, 0.5)) == pytest.approx(53.39, abs=0.01)


def _page_texts(fig):
    """The texts a reader sees: figure texts, titles, axis labels, legends and (2D)
    annotations."""
    out = list(fig.texts)
    for ax in fig.axes:
        out += [ax.title, ax._left_title, ax._right_title]
        if ax.name != "3d" and ax.axison:
            out += [ax.xaxis.label, ax.yaxis.label] + list(ax.texts)
        leg = ax.get_legend()
        if leg is not None:
            out += list(leg.get_texts())
    return [t for t in out if t.get_visible() and t.get_text().strip()]


@pytest.mark.parametrize("name", list(FAST))
def test_every_text_is_on_the_page(saved, name):
    # nothing runs off the printed page (a title too long for one column would)
    _, figs = saved
    fig = figs[name]
    r = fig.canvas.get_renderer()
    page = fig.bbox
    for t in _page_texts(fig):
        bb = t.get_window_extent(r)
        # 2 px (0.02 in at 100 dpi) of slack: the descent boxes of mathtext glyphs
        assert bb.x0 >= page.x0 - 2 and bb.x1 <= page.x1 + 2, (name, t.get_text(), bb, page)
        assert bb.y0 >= page.y0 - 2 and bb.y1 <= page.y1 + 2, (name, t.get_text(), bb, page)


# --- the paper style as a matplotlib style; a plain savefig gives the journal result (21) -----
def _pdf_facts(path):
    """(page width and height in inches, font names, font sizes in points, Type 3 used?) read
    from the PDF file itself: the MediaBox, every /BaseFont and every ``Tf`` operator of the
    (deflated) content streams."""
    data = path.read_bytes()
    box = [float(v) for v in re.search(rb"/MediaBox \[\s*([^\]]+)\]", data).group(1).split()]
    fonts = {re.sub(rb"^[A-Z]{6}\+", b"", f).decode()
             for f in re.findall(rb"/BaseFont /([^\s/>\]]+)", data)}
    streams = [_inflate(m.group(1))
               for m in re.finditer(rb"stream\r?\n(.*?)\r?\nendstream", data, re.S)]
    sizes = {float(s) for st in streams for s in re.findall(rb"/F\d+ ([0-9.]+) Tf", st)}
    return ((box[2] - box[0]) / 72, (box[3] - box[1]) / 72), fonts, sizes, b"/Type3" in data


def _inflate(raw: bytes) -> bytes:
    """A stream's bytes, deflated if they are (the font files are, too: no Tf in them)."""
    import zlib

    try:
        return zlib.decompress(raw)
    except zlib.error:
        return raw


def _assert_journal_pdf(path, width):
    (w, h), fonts, sizes, type3 = _pdf_facts(path)
    assert w == pytest.approx(width, abs=1e-3)  # the page is the figure: a journal width
    assert not type3  # Type 42 (TrueType), no Type 3 bitmaps of the glyphs
    assert fonts and all(f.startswith("STIX") for f in fonts), fonts  # one family
    assert sizes, "no text in the content streams"
    # text of at least 7 pt; sub- and superscripts are mathtext's 0.7 of their base
    assert max(sizes) <= 12 and min(sizes) >= 0.7 * fg.MIN_FONT - 1e-6, sorted(sizes)
    assert sum(s >= fg.MIN_FONT for s in sizes) >= 1


def test_style_ships_with_the_package_and_matplotlib_finds_it():
    import subprocess
    import sys
    import tomllib
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    data = tomllib.loads((root / "pyproject.toml").read_text())
    assert "paper.mplstyle" in data["tool"]["setuptools"]["package-data"]["riemann_tre"]
    # a fresh interpreter, nothing of riemann_tre imported first: the dotted style name works
    code = ("import json, matplotlib; matplotlib.use('Agg'); import matplotlib.pyplot as plt; "
            "plt.style.use('riemann_tre.paper'); r = matplotlib.rcParams; "
            "print(json.dumps([r['pdf.fonttype'], r['font.serif'], r['mathtext.fontset'], "
            "r['font.size'], list(r['figure.figsize']), r['svg.fonttype']]))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert json.loads(out) == [42, ["STIXGeneral"], "stix", 8.0, [fg.COLUMN, 2.55], "none"]
    assert fg.STYLE_NAME == "riemann_tre.paper"
    assert fg.STYLE["pdf.fonttype"] == 42 and fg.STYLE["font.serif"] == ["STIXGeneral"]


def test_plain_savefig_of_a_figure_function_is_the_journal_result(tmp_path):
    # outside any style context, with matplotlib's defaults (DejaVu, Type 3): the figures the
    # library returns still save in the paper style, at any dpi
    with matplotlib.rc_context(matplotlib.rcParamsDefault):
        assert matplotlib.rcParams["pdf.fonttype"] == 3
        fig = fg.plot_phase_space(12.0, 0.05).figure  # ticks are made at draw time
        fig.savefig(tmp_path / "phase.pdf")
        _assert_journal_pdf(tmp_path / "phase.pdf", fg.COLUMN)
        for dpi in (37, 600):
            fig.savefig(tmp_path / f"phase{dpi}.png", dpi=dpi)
            with Image.open(tmp_path / f"phase{dpi}.png") as im:
                assert abs(im.size[0] - fg.COLUMN * dpi) < 1  # the page at that dpi
        ax = fg.plot_riemann_surface(Parameters("12.54", "0.06", "-1e-3"), "0.3",
                                     orientation="horizontal", n_samples=30)
        ax.figure.savefig(tmp_path / "surface.pdf")
        _assert_journal_pdf(tmp_path / "surface.pdf", fg.COLUMN)
        plt.close("all")


def test_user_plot_under_the_style_is_the_journal_result(tmp_path):
    with matplotlib.rc_context(matplotlib.rcParamsDefault), plt.style.context(fg.STYLE_NAME):
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1], label=r"$\epsilon_S$")
        ax.set_xlabel(r"$a = I_y/I_z - 1$")
        ax.legend()
        fig.savefig(tmp_path / "user.pdf")
        plt.close(fig)
    _assert_journal_pdf(tmp_path / "user.pdf", fg.COLUMN)


def test_the_unstyled_default_fails_the_journal_check(tmp_path):
    # the check above can fail: matplotlib's own defaults give Type 3 DejaVu at 6.4 in
    with matplotlib.rc_context(matplotlib.rcParamsDefault):
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        fig.savefig(tmp_path / "plain.pdf")
        plt.close(fig)
    (w, _), fonts, _, type3 = _pdf_facts(tmp_path / "plain.pdf")
    assert type3 and w == pytest.approx(6.4) and any(f.startswith("DejaVu") for f in fonts)

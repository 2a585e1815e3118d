"""Image comparison of the stable figures against committed baselines (tests/baseline).

The baselines are low-resolution renders of the pure-geometry figures (Fig. 2, the phase
space; Fig. 3, the Riemann surface). They pin the look: a change that moves a curve, a branch
point or a label shows up as an RMS difference. Regenerate them deliberately with
``python tests/test_image_baselines.py`` after an intended change of the figures.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402
from matplotlib.testing.compare import compare_images  # noqa: E402

from paper_checks.figures import FIGURES  # noqa: E402
from riemann_tre.figures import save_figure  # noqa: E402

BASELINE = Path(__file__).parent / "baseline"
STABLE = ("fig2", "fig3")
DPI = 50
#: RMS tolerance on 0-255 grey levels: font hinting and antialiasing differ slightly between
#: FreeType builds; a moved curve or label gives an RMS of several units.
TOL = 2.0


def render(name: str, path: Path) -> Path:
    import matplotlib.pyplot as plt

    fig = FIGURES[name]()
    save_figure(fig, path, dpi=DPI)
    plt.close(fig)
    return path


@pytest.mark.parametrize("name", STABLE)
def test_figure_matches_baseline(tmp_path, name):
    expected = BASELINE / f"{name}.png"
    actual = render(name, tmp_path / f"{name}.png")
    result = compare_images(str(expected), str(actual), tol=TOL, in_decorator=True)
    assert result is None, f"{name}: RMS {result['rms']:.2f} > {TOL} (diff: {result['diff']})"


if __name__ == "__main__":  # regenerate the baselines
    BASELINE.mkdir(exist_ok=True)
    for n in STABLE:
        print(render(n, BASELINE / f"{n}.png"), file=sys.stderr)

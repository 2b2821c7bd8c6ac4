"""Figure functions: rows in, a matplotlib Figure out (saved by :func:`save_figure`).

- :mod:`~aepromp.plots.style`: colours, palettes, intervals over seeds, shared axes;
- :mod:`~aepromp.plots.skeleton`: the pose drawing, pose strips and GIFs;
- one module per section: :mod:`~aepromp.plots.data`, :mod:`~aepromp.plots.realism`,
  :mod:`~aepromp.plots.autoencoders`, :mod:`~aepromp.plots.prediction` (and the basis sweep,
  timing, pictures and calibration modules; :mod:`~aepromp.plots.estimates` holds the rules
  of the comparison figures), :mod:`~aepromp.plots.generation`.

Every figure is legible at its native size in the report: at most :data:`MAX_WIDTH_PX` wide
at the configured dpi of 150 (:data:`REFERENCE_DPI`), no wider than :data:`MAX_ASPECT`, text
of at least :data:`aepromp.plots.style.MIN_FONT_PT` (:func:`legibility_problems`).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import seaborn as sns  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.text import Text  # noqa: E402
from matplotlib.transforms import Bbox  # noqa: E402

from .style import MIN_FONT_PT  # noqa: E402

sns.set_theme(context="paper", style="whitegrid")

log = logging.getLogger(__name__)
#: The widest figure (px) at :data:`REFERENCE_DPI`, the default config's ``figures.dpi``.
MAX_WIDTH_PX, REFERENCE_DPI = 2400, 150
#: The largest width : height of a figure.
MAX_ASPECT = 4.0
#: The PNG text key under which :func:`save_figure` records :func:`legibility`.
LEGIBILITY_KEY = "aepromp:legibility"


def saved_box(fig: Figure, dpi: float) -> Bbox:
    """The region (inches) that ``savefig(bbox_inches="tight")`` saves of ``fig`` at ``dpi``:
    its tight bounding box with the pad. Drawing ``fig`` once computes it; saving with this
    box then draws it once more, where ``"tight"`` would draw twice."""
    fig.set_dpi(dpi)
    fig.canvas.draw()
    box = fig.get_tightbbox(fig.canvas.get_renderer())
    return box.padded(float(plt.rcParams["savefig.pad_inches"]))


def legibility(fig: Figure, dpi: float = REFERENCE_DPI, box: Bbox | None = None) -> dict:
    """The size of ``fig`` as saved at ``dpi`` (``width_in``, ``height_in``: inches of the
    :func:`saved_box`, or of ``box`` if given) and its smallest visible text
    (``min_font_pt``)."""
    box = saved_box(fig, dpi) if box is None else box
    sizes = [
        text.get_fontsize()
        for text in fig.findobj(Text)
        if text.get_visible() and text.get_text().strip() and text.figure is not None
    ]
    return {"width_in": round(box.width, 3), "height_in": round(box.height, 3),
            "min_font_pt": float(min(sizes, default=MIN_FONT_PT))}  # fmt: skip


def legibility_problems(measured: dict[str, float]) -> list[str]:
    """What makes a figure of :func:`legibility` ``measured`` illegible (empty if nothing)."""
    problems = []
    width_px = measured["width_in"] * REFERENCE_DPI
    if width_px > MAX_WIDTH_PX:
        problems.append(f"{width_px:.0f} px wide at {REFERENCE_DPI} dpi (at most {MAX_WIDTH_PX})")
    if measured["width_in"] > MAX_ASPECT * measured["height_in"]:
        ratio = measured["width_in"] / measured["height_in"]
        problems.append(f"{ratio:.1f}:1 wide (at most {MAX_ASPECT:g}:1)")
    if measured["min_font_pt"] < MIN_FONT_PT:
        problems.append(f"text of {measured['min_font_pt']:g} pt (at least {MIN_FONT_PT:g})")
    return problems


def save_figure(fig: Figure, path: str | Path, dpi: int = 150) -> None:
    """Save ``fig`` to ``path`` (parents created) with deterministic metadata and, for a PNG,
    its :func:`legibility` under :data:`LEGIBILITY_KEY` (a warning names what is
    illegible), then close it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    metadata, box = {}, "tight"
    if path.suffix == ".png":
        box = saved_box(fig, dpi)
        # the draw of saved_box placed the axes (constrained layout): keep that placement,
        # whose bounding box ``box`` is, instead of placing them again while saving
        fig.set_layout_engine("none")
        measured = legibility(fig, dpi, box)
        for problem in legibility_problems(measured):
            log.warning("%s: %s", path, problem)
        metadata = {"Software": None, LEGIBILITY_KEY: json.dumps(measured, sort_keys=True)}
    fig.savefig(path, dpi=dpi, bbox_inches=box, metadata=metadata)
    plt.close(fig)

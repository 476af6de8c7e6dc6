"""Redraw the README's example figures in ``docs/`` with the offline defaults.

    python tools/make_readme_figures.py [../shared/bench/cases]

- ``docs/house-completed.png`` (a whole-object prompt: the auto guide picks clip-art) and
  ``docs/snowman-completed.png`` (a partial freehand drawing: the auto guide picks the
  doodle guide): each bundled example, its completion as ``--preview`` draws it (new
  strokes in red) and the output SVG as it is;
- ``docs/jittery-input.png`` (when the bench is there): the same prompt on the bench's
  ``qd_house`` partial and on its jittery variant;
- ``docs/blank-canvas.png``: text to sketch, ``--blank 512x512`` with a ``--style``, the
  output SVG as it is.

Each completion is ``autosketch complete``'s with its defaults: the default preset and
seed, the auto guide (offline: doodle or clip-art, ``pip install -e '.[clipart]'``) and
the analytic critic.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from autosketch import blank_svg, read_svg
from autosketch.examples import example_path, example_prompt
from autosketch.pipeline import SketchPipeline
from autosketch.raster.preview import encode_png, render_sketch
from autosketch.sketch import Sketch

DOCS = Path(__file__).resolve().parents[1] / "docs"
BENCH = Path(__file__).resolve().parents[2] / "shared" / "bench" / "cases"
NEW_STROKES = (0.85, 0.1, 0.1)  # the preview's red
GAP_GREY = 0.85
HOUSE_PANEL_PX = 384
JITTER_PANEL_PX = 320
JITTER_PROMPT = "a house and a tree"
BLANK_PROMPT, BLANK_STYLE, BLANK_SIZE = "a cat sitting on a mat", "thin grey pencil, 1.5 px", 512


def complete(sketch: Sketch, prompt: str, style: str | None = None) -> Sketch:
    return SketchPipeline.from_names()(sketch, prompt, style=style).sketch


def blank_figure() -> None:
    """``docs/blank-canvas.png``: the prompt alone, drawn on a blank canvas in a given style."""
    done = complete(blank_svg(BLANK_SIZE, BLANK_SIZE), BLANK_PROMPT, BLANK_STYLE)
    (DOCS / "blank-canvas.png").write_bytes(encode_png(render_sketch(done, HOUSE_PANEL_PX)))


def side_by_side(panels: list[np.ndarray], gap: int) -> np.ndarray:
    """Panels (H, W, 3) in a row with grey gaps between them: (H, sum W + gaps, 3)."""
    height = max(p.shape[0] for p in panels)
    bar = np.full((height, gap, 3), GAP_GREY, np.float32)
    row = []
    for index, panel in enumerate(panels):
        padded = np.ones((height, panel.shape[1], 3), np.float32)
        padded[: panel.shape[0]] = panel
        row += [padded] if index == 0 else [bar, padded]
    return np.concatenate(row, axis=1)


def main(bench: Path) -> None:
    for name in ("house", "snowman"):
        drawing = read_svg(example_path(name))
        done = complete(drawing, example_prompt(name))
        panels = [
            render_sketch(drawing, HOUSE_PANEL_PX),
            render_sketch(done, HOUSE_PANEL_PX, generated_color=NEW_STROKES),
            render_sketch(done, HOUSE_PANEL_PX),
        ]
        (DOCS / f"{name}-completed.png").write_bytes(encode_png(side_by_side(panels, 12)))
    case = bench / "qd_house"
    if case.is_dir():
        panels = [
            render_sketch(complete(read_svg(path), JITTER_PROMPT), JITTER_PANEL_PX, generated_color=NEW_STROKES)
            for path in (case / "partial.svg", case / "variants" / "partial_jittery.svg")
        ]
        (DOCS / "jittery-input.png").write_bytes(encode_png(side_by_side(panels, 10)))
    blank_figure()


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else BENCH)

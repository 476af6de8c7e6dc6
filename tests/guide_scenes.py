"""Drawings for the guide's drawer tests: polylines on a 256-pixel canvas as a guide request,
and a doodle guide whose one-doodle library draws nothing near them."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from autosketch.guide import guide_config
from autosketch.guide.base import GuideRequest
from autosketch.guide.plan import make_plan
from autosketch.raster.preview import render_sketch
from autosketch.sketch import Sketch, Stroke, ViewBox

SIZE = 256
# The pipeline's input-mask threshold.
INK_THRESHOLD = 0.25


def scene_request(strokes, prompt: str) -> GuideRequest:
    """The request a guide gets for ``strokes`` ((P, 2) polylines, 3 px wide) and ``prompt``,
    its plan made as the pipeline makes it."""
    lines = tuple(Stroke.from_polyline(np.asarray(s, dtype=float), width=3.0) for s in strokes)
    render = render_sketch(Sketch(ViewBox(0, 0, SIZE, SIZE), lines), SIZE)
    mask = (1.0 - render.mean(axis=-1)) > INK_THRESHOLD
    return GuideRequest(prompt, render, mask, plan=make_plan(prompt, mask))


def far_doodle_guide(tmp_path: Path, category: str):
    """The doodle guide with one doodle of ``category``, a box in the bottom-right corner: a
    stroke of it in the guide is the fit's, not a drawer's."""
    library = tmp_path / f"{category}.ndjson"
    far = [[230, 250, 250, 230], [200, 200, 250, 250]]
    library.write_text(json.dumps({"word": category, "key_id": "1", "drawing": [far]}) + "\n")
    return guide_config("doodle", library=library, semantic=False).build()

"""The doodle guide alone against the clip-art guide alone on the bench's Quick, Draw! cases.

The guide's image is scored as ``tools/doodle_guide_eval.py bench`` scores it (its ink off
the input's against the held-out strokes): what the doodle guide gives stage 1 must be
closer to what the artist drew than clip-art's on every case, at the issue's bar for the
mean chamfer. The bundled library does not hold the bench's drawings.
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from autosketch.guide.config import ClipartGuideConfig, DoodleGuideConfig
from autosketch.svg.parse import read_svg
from bench_cases import shared_case

QUICKDRAW_CASES = ("qd_bicycle", "qd_butterfly", "qd_cat", "qd_house", "qd_tree")
# The bar: the doodle guide's mean chamfer at most 8 % of the canvas diagonal.
MEAN_CHAMFER_MAX = 0.08
TOOL = Path(__file__).resolve().parents[1] / "tools" / "doodle_guide_eval.py"


# The guide's modes when the mirror and the shape drawer draw every planned part.
DRAWER_MODES = (
    "copies your own strokes",
    "draws the parts' shapes",
    "copies your own strokes and draws the parts' shapes",
)


def _scorer():
    spec = importlib.util.spec_from_file_location("doodle_guide_eval", TOOL)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.score


@pytest.mark.bench
@pytest.mark.slow
def test_the_doodle_guide_alone_beats_clipart_on_every_quickdraw_case():
    score = _scorer()
    guides = {"doodle": DoodleGuideConfig(use_cache=False).build(), "clipart": ClipartGuideConfig().build()}
    rows = {}
    for name in QUICKDRAW_CASES:
        case = shared_case(name)
        prompt = json.loads((case / "meta.json").read_text())["prompt"]
        partial, heldout = read_svg(case / "partial.svg"), read_svg(case / "heldout.svg")
        rows[name] = {kind: score(guide, partial, heldout, prompt)[0] for kind, guide in guides.items()}
    for name, row in rows.items():
        doodle, clipart = row["doodle"], row["clipart"]
        # It completes the drawing: a fit to it, or its own strokes mirrored and its parts'
        # shapes (the butterfly's wing and antennae), never a doodle drawn whole beside it.
        assert doodle["mode"] == "completes the drawing" or doodle["mode"] in DRAWER_MODES, name
        if clipart["mode"] == "refused":  # clip-art draws nothing of it (a part's icon must be named)
            assert doodle["f1_3"] > 0.0, (name, row)
        else:
            assert doodle["chamfer"] < clipart["chamfer"] and doodle["f1_3"] > clipart["f1_3"], (name, row)
    assert np.mean([row["doodle"]["chamfer"] for row in rows.values()]) <= MEAN_CHAMFER_MAX

"""The ink of a render (``raster.preview.ink_mask``): a pale hand's lines are ink too."""

from __future__ import annotations

import numpy as np

from autosketch.optimize.maps import completion_maps
from autosketch.raster.preview import INK_DARKNESS, ink_mask, ink_threshold


def _lines(darkness: float) -> np.ndarray:
    """A white 64 x 64 render with two lines of ``darkness`` (one row, one column)."""
    render = np.ones((64, 64, 3), np.float32)
    render[20, 5:60] = render[5:60, 40] = 1.0 - darkness
    return render


def test_a_dark_drawings_ink_is_what_is_darker_than_a_quarter():
    render = _lines(0.9)
    render[30, 10] = 0.9  # a faint speck of anti-aliasing
    assert ink_threshold(render) == INK_DARKNESS
    mask = ink_mask(render)
    assert mask[20, 30] and mask[30, 40] and not mask[30, 10]


def test_a_pale_drawings_lines_are_its_ink():
    render = _lines(0.2)  # a 0.6-unit light grey pencil: no pixel reaches 0.25
    assert ink_threshold(render) < 0.2
    mask = ink_mask(render)
    assert mask.sum() == 55 + 55 - 1 and not mask[0, 0]
    assert not ink_mask(np.ones((8, 8, 3), np.float32)).any()  # blank paper has none


def test_stage_one_asks_for_a_pale_guides_new_lines():
    render = _lines(0.2)
    guide = render.copy()
    guide[50, 5:30] = 0.8  # a new line in the user's own grey
    maps = completion_maps(guide, render, ink_threshold=ink_threshold(render))
    assert (maps.new_ink[50, 8:27] > maps.ink_threshold).all()
    assert maps.distance_to_guide[50, 15] == 0

"""The own-strokes drawer for "more" of a part the drawing repeats (``guide/repeat.py``):
copies of the user's own windows on the grid they stand on."""

from __future__ import annotations

import numpy as np

from autosketch.guide.clipart import estimate_line_width
from autosketch.guide.mirror import OWN_STROKES
from autosketch.guide.repeat import repeat_part
from guide_scenes import far_doodle_guide, scene_request


def _rect(x0: float, y0: float, x1: float, y1: float, gap: float = 0.0) -> np.ndarray:
    """A closed rectangle, stopping ``gap`` short of where it started (a pen's join)."""
    return np.array([[x0 + gap, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0 + gap]], dtype=float)


def _window(x: float, y: float) -> list[np.ndarray]:
    """A window 24 wide and 30 tall at (x, y) (its top left), split by a middle bar."""
    return [_rect(x, y, x + 24, y + 30, gap=1.5), np.array([[x + 12, y], [x + 12, y + 30]], dtype=float)]


# A block of flats: four floors (y 40-90-140-190-240), windows at x 60, 116, 172 on the
# lower three, the top floor empty.
FLATS = [
    _rect(40, 40, 216, 240),
    *(np.array([[40, y], [216, y]], dtype=float) for y in (90, 140, 190)),
    *(s for y in (100, 150, 200) for x in (60, 116, 172) for s in _window(x, y)),
]


def _request(prompt: str, strokes=FLATS):
    request = scene_request(strokes, prompt)
    return request, estimate_line_width(request.input_mask, request.input_render)


def test_three_more_windows_go_on_the_empty_floor_as_copies_of_the_users():
    request, width = _request("top floor is still empty - three more windows up there please")
    (item,) = request.plan.items
    assert item.sibling and item.count == 3
    done = repeat_part(request.input_render, request.input_mask, item.box, 3, width)
    assert done is not None
    assert sorted(round(x) for x, _ in done.slots) == [72, 128, 184]  # the columns
    assert all(abs(y - 65) <= 2 for _, y in done.slots)  # one floor up: the top floor
    assert done.added[:90].any() and not done.added[90:].any()  # nowhere else
    assert done.image[done.added].mean() < 0.5 and done.image[~done.added].min() == 1.0  # the user's grey


def test_another_window_fills_the_gap_in_a_row_first():
    gapped = FLATS[:4] + [s for y in (100, 150, 200) for x in (60, 116, 172) if (x, y) != (116, 150)
                          for s in _window(x, y)]  # fmt: skip
    request, width = _request("add another window", gapped)
    (item,) = request.plan.items
    done = repeat_part(request.input_render, request.input_mask, item.box, 1, width)
    assert done is not None and [(round(x), round(y)) for x, y in done.slots] == [(128, 165)]


def test_nothing_is_repeated_when_the_drawing_repeats_no_part():
    request, width = _request("add three more windows", [_rect(40, 40, 216, 240)])
    assert repeat_part(request.input_render, request.input_mask, request.plan.items[0].box, 3, width) is None
    blank = np.zeros_like(request.input_mask)
    assert repeat_part(np.ones_like(request.input_render), blank, (0, 0, 256, 256), 3, width) is None
    flats, width = _request("add three more windows")
    assert repeat_part(flats.input_render, flats.input_mask, (0, 0, 256, 256), 0, width) is None  # none asked


def test_the_doodle_guide_copies_the_windows_and_fits_no_doodle_for_them(tmp_path):
    guide = far_doodle_guide(tmp_path, "house")
    request = scene_request(FLATS, "three more windows on the top floor")
    result = guide.generate(request)
    assert result.details["mode"] == "copies your own strokes"
    (copied,) = result.details["siblings"]
    assert copied["what"] == "windows" and len(copied["copies_at_px"]) == 3
    assert result.plan.items[0].source.startswith(OWN_STROKES)
    new_ink = (result.image.mean(axis=-1) < 0.5) & ~request.input_mask
    assert new_ink[:90].sum() > 0.9 * new_ink.sum() > 0

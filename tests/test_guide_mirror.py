"""The own-strokes drawer: a sibling part mirrored from the user's own ink to where the plan
puts it, and the doodle guide leaving that part to it."""

from __future__ import annotations

import numpy as np

from autosketch.guide.clipart import estimate_line_width
from autosketch.guide.freespace import dilate
from autosketch.guide.mirror import NEAR_WIDTHS, OWN_STROKES, mirror_sibling, near_radius
from guide_scenes import far_doodle_guide, scene_request

BODY_X = 128.0


def _wing(side: float) -> np.ndarray:
    """A closed wing, an egg left (side -1) or right (+1) of the body line, fixed to it."""
    t = np.linspace(0, 2 * np.pi, 80)
    return np.column_stack([BODY_X + side * (48 + 46 * np.cos(t)), 110 + 60 * np.sin(t) + 10 * np.cos(t)])


BUTTERFLY = [_wing(-1.0), np.array([[BODY_X, 40.0], [BODY_X, 190.0]])]


def test_the_mirror_line_is_the_drawings_symmetry_and_adds_the_other_wing():
    request = scene_request(BUTTERFLY, "add the right wing")
    (item,) = request.plan.items
    assert item.sibling and item.what == "right wing"
    width = estimate_line_width(request.input_mask, request.input_render)
    done = mirror_sibling(request.input_render, request.input_mask, item.box, width)
    # About the body (within the two line widths a line is redrawn within), not a wing's own middle.
    assert done is not None and abs(done.axis - BODY_X) <= NEAR_WIDTHS * width
    # The artist's right wing, as near as a mirror line within two widths of the body puts it.
    truth = dilate(scene_request([_wing(1.0)], "x").input_mask, int(np.ceil(2 * NEAR_WIDTHS * width)))
    added = done.added
    assert (added & truth).sum() >= 0.9 * added.sum() and added.sum() >= 0.6 * scene_request(
        [_wing(1.0)], "x"
    ).input_mask.sum()
    assert not added[:, : int(BODY_X) - 4].any()  # nothing drawn again on the left
    assert done.image[added].mean() < 0.5 and done.image[~added].min() == 1.0  # the user's grey, on white


def test_no_mirror_when_no_vertical_line_is_a_symmetry_that_adds_the_part():
    # A diagonal: every mirror of it crosses it at one point, fixed to almost nothing.
    request = scene_request([np.array([[40.0, 40.0], [200.0, 200.0]])], "add the other wing")
    width = estimate_line_width(request.input_mask, request.input_render)
    assert mirror_sibling(request.input_render, request.input_mask, request.plan.items[0].box, width) is None


def test_the_doodle_guide_mirrors_a_sibling_and_fits_no_doodle_for_it(tmp_path):
    # The library's only butterfly has its right wing elsewhere: the guide draws the mirror.
    guide = far_doodle_guide(tmp_path, "butterfly")
    request = scene_request(BUTTERFLY, "add the right wing of the butterfly")
    result = guide.generate(request)
    assert result.details["mode"] == "copies your own strokes"
    (sibling,) = result.details["siblings"]
    assert sibling["what"] == "right wing" and abs(sibling["axis_px"] - BODY_X) <= 2 * NEAR_WIDTHS
    assert result.plan.items[0].source.startswith(OWN_STROKES)
    new_ink = (result.image.mean(axis=-1) < 0.5) & ~request.input_mask
    assert new_ink[:, int(BODY_X) + 10 :].sum() > 0.8 * new_ink.sum() > 0


def test_a_mirrored_sibling_is_drawn_whole_across_the_lines_it_crosses():
    # A bicycle's back wheel and a frame that runs up to where the front wheel goes: the
    # mirrored wheel is a whole ring up to the frame, not what of it lies clear of it.
    t = np.linspace(0, 2 * np.pi, 80)
    wheel = np.column_stack([60 + 30 * np.cos(t), 160 + 30 * np.sin(t)])
    frame = [np.array([[99.0, 160.0], [128.0, 120.0], [157.0, 160.0]]), np.array([[128.0, 120.0], [128.0, 40.0]])]
    request = scene_request([wheel, *frame], "add the missing front wheel")
    (item,) = request.plan.items
    width = estimate_line_width(request.input_mask, request.input_render)
    done = mirror_sibling(request.input_render, request.input_mask, item.box, width)
    assert done is not None
    # Where the ring passes the frame's end, within a redrawn line's reach of it, it is drawn too.
    reach = near_radius(request.input_mask.shape, width)
    assert (done.added & dilate(request.input_mask, reach)).any()
    assert done.added.sum() >= 0.9 * scene_request([wheel], "x").input_mask.sum()  # the whole ring
    assert not (done.added & request.input_mask).any()  # never over the user's own ink

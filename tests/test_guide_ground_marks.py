"""A drawing's ground marks are peeled off; what stands on them is the drawing new objects go beside."""

from __future__ import annotations

import numpy as np

from autosketch.guide.freespace import Box, ink_bbox
from autosketch.guide.ground_marks import peel_ground, without_ground_marks, without_sky
from autosketch.guide.layout import (
    DRAWN_MAIN,
    DRAWN_SKY,
    GROUND,
    OVER,
    SKY,
    LayoutItem,
    layout_objects,
    main_thing,
    sky_thing,
)
from autosketch.guide.prompt import ABOVE, DRAWING, LEFT_OF, NEXT_TO, ON, RIGHT_OF


def _things_box(mask: np.ndarray) -> Box | None:
    return ink_bbox(without_ground_marks(mask))


def _figure_on_a_ground_line() -> np.ndarray:
    """A stick figure (x 60-100, y 50-200) standing on a ground line across the canvas."""
    mask = np.zeros((256, 256), bool)
    mask[50:70, 70:90] = True  # head
    mask[70:200, 79:82] = True  # body down to the line
    for k in range(40):  # legs, splayed to x 60 and 100 at the line
        mask[160 + k, 80 - k // 2 : 82 - k // 2] = mask[160 + k, 79 + k // 2 : 81 + k // 2] = True
    mask[200:203, 10:246] = True  # the ground line, touching the feet
    return mask


def test_a_ground_line_is_peeled_and_the_figure_on_it_stays_whole():
    mask = _figure_on_a_ground_line()
    box = _things_box(mask)
    assert box is not None and 55 <= box.x0 <= 66 and 95 <= box.x1 <= 105  # the figure's columns
    assert box.y0 == 50 and box.y1 >= 199  # its head to its feet
    assert without_ground_marks(mask)[70:200, 79:82].all()  # its body untouched


def test_a_wide_thing_on_a_line_of_its_own_hardly_longer_than_it_stands_on_it():
    mask = np.zeros((256, 256), bool)
    rows, cols = np.mgrid[:256, :256]
    mask |= (np.abs(np.hypot((cols - 128) / 100.0, (rows - 170) / 40.0) - 1.0) * 40 < 3) & (rows < 171)  # a shell
    mask[170:173, 28:229] = True  # its flat underside
    mask[190:196, 14:242] = True  # the line it stands on: apart from it, barely longer
    ground = peel_ground(mask)[1]
    assert ground is not None and 188 <= ground <= 192
    box = ink_bbox(without_ground_marks(mask))
    assert box.y1 <= 175  # the shell, without the line
    mask[172:190, 30:33] = True  # a leg joins the line to the shell: one piece, a thing's outline
    assert ink_bbox(without_ground_marks(mask)).y1 >= 195


def test_a_ground_line_over_ripples_drawn_under_most_of_it_is_peeled_with_them():
    mask = _figure_on_a_ground_line()
    for x in range(14, 230, 48):  # ripples under the line in two rows, neither a line of its own
        mask[212:215, x : x + 16] = mask[228:231, x + 24 : x + 40] = True
    ground = peel_ground(mask)[1]
    assert ground is not None and 198 <= ground <= 204  # the line, not the ripples under it
    box = _things_box(mask)
    assert box is not None and 55 <= box.x0 <= 66 and 95 <= box.x1 <= 105 and box.y1 <= 204  # the figure alone


def test_waves_under_a_boat_are_peeled_and_a_long_box_is_no_ground_line():
    mask = np.zeros((256, 256), bool)
    x = np.arange(5, 251)
    for base in (200, 215, 230):  # three waves across the canvas, 4 px up and down
        rows = (base + 4 * np.sin(x / 8)).astype(int)
        for dy in range(3):
            mask[rows + dy, x] = True
    mask[150:153, 80:180] = mask[120:152, 80:83] = mask[120:152, 177:180] = True  # a hull
    mask[60:150, 128:131] = True  # the mast
    box = _things_box(mask)
    assert box == Box(80.0, 60.0, 180.0, 153.0)
    # A long box lying alone: its lower edge is its own, not a ground line.
    bar = np.zeros((256, 256), bool)
    bar[100:103, 20:236] = bar[130:133, 20:236] = bar[100:133, 20:23] = bar[100:133, 233:236] = True
    assert _things_box(bar) == Box(20.0, 100.0, 236.0, 133.0)
    # A drawing that is only a line keeps it.
    line = np.zeros((256, 256), bool)
    line[200:203, 10:246] = True
    assert _things_box(line) == Box(10.0, 200.0, 246.0, 203.0)


def test_a_dog_next_to_a_figure_on_a_ground_line_stands_beside_the_figure():
    mask = _figure_on_a_ground_line()
    items = [LayoutItem("dog", 1.1, 0.35, GROUND)]
    (box,) = layout_objects(items, [(0, NEXT_TO, DRAWING)], mask, margin=5, gap=8, min_side=16).boxes
    assert box.x0 >= 100 and box.x0 - 100 < 30  # right by the figure, not at the canvas's far side
    assert abs(box.y1 - 200) <= 2  # standing on the line


def test_over_a_named_drawing_is_close_over_its_columns_and_in_the_sky_is_high():
    mask = _figure_on_a_ground_line()
    bird = [LayoutItem("bird", 1.3, 0.1, SKY)]
    (over,) = layout_objects(bird, [(0, OVER, DRAWING)], mask, margin=5, gap=8, min_side=16).boxes
    assert 60 <= (over.x0 + over.x1) / 2 <= 100 and over.y1 <= 50 and over.y1 > 50 - 25
    (sky,) = layout_objects(bird, [(0, ABOVE, DRAWING)], mask, margin=5, gap=8, min_side=16).boxes
    assert sky.y0 < over.y0 and sky.y1 <= 50


def _sun_over_hills() -> np.ndarray:
    """A sun (x 20-80, y 20-80) over a hill and a flower standing on a ground line."""
    mask = _figure_on_a_ground_line()
    mask[:200] = False  # keep only the ground line
    yy, xx = np.mgrid[:256, :256]
    mask |= np.abs(np.hypot(xx - 50, yy - 50) - 30) < 1.5  # the sun's disc
    mask |= np.abs(np.hypot(xx - 128, yy - 260) - 110) < 1.5  # a hill rising from the ground
    mask[170:200, 200:202] = True  # a flower's stem
    return mask


def test_a_cloud_next_to_the_drawn_sun_goes_beside_the_sun_not_the_scene():
    mask = _sun_over_hills()
    sun = sky_thing(without_ground_marks(mask), 5)
    assert sun is not None and sun.x1 <= 82 and sun.y1 <= 82
    cloud = [LayoutItem("cloud", 1.6, 0.3, SKY)]
    (box,) = layout_objects(cloud, [(0, NEXT_TO, DRAWN_SKY)], mask, margin=5, gap=8, min_side=16).boxes
    assert box.x0 >= 80 and box.x0 - 80 < 30  # right beside the sun
    assert box.y0 < 80 and box.y1 > 20  # at its height


def _place_setting() -> np.ndarray:
    """A table's edge across the canvas (y 100), a plate (an ellipse at x 150, y 175) and a
    knife (x 230-234, y 140-210) under it."""
    mask = np.zeros((256, 256), bool)
    mask[99:102, :] = True
    yy, xx = np.mgrid[:256, :256]
    mask |= np.abs(np.hypot((xx - 150) / 60.0, (yy - 175) / 20.0) - 1.0) < 0.04
    mask[140:210, 230:235] = True
    return mask


def test_on_a_named_drawn_thing_is_on_the_scenes_main_piece_not_on_the_line_across_it():
    mask = _place_setting()
    plate = main_thing(mask, 5)
    assert plate is not None and plate.x0 >= 85 and plate.x1 <= 215 and plate.y0 >= 150  # no edge, no knife
    assert main_thing(mask[150:], 5) is not None  # the plate and the knife: the plate
    one = np.zeros((256, 256), bool)
    one[100:150, 100:150] = True
    assert main_thing(one, 5) is None  # one piece and no line across: the drawing itself
    apple = [LayoutItem("apple", 1.0, 0.25, GROUND)]
    (box,) = layout_objects(apple, [(0, "on", DRAWN_MAIN)], mask, margin=5, gap=8, min_side=16).boxes
    assert box.y0 > 102 and box.y1 <= 160 and 90 < box.center[0] < 210  # between the edge and the plate, over it


def test_what_is_drawn_apart_in_the_sky_is_no_part_of_the_thing():
    ink = np.zeros((256, 256), bool)
    yy, xx = np.mgrid[:256, :256]
    ink |= np.abs(np.hypot(xx - 40, yy - 40) - 15) < 1.5  # a sun, top left
    ink[30:33, 200:220] = True  # a bird, top right
    ink[120:240, 120:126] = True  # a trunk
    ink[236:240, 60:200] = True  # its island
    kept = without_sky(ink)
    assert not kept[:60].any() and kept[120:240].sum() == ink[120:240].sum()  # the sun and the bird go
    alone = ink & (yy > 100)
    assert (without_sky(alone) == alone).all()  # one thing: nothing goes
    bird = np.zeros_like(ink)
    bird[60:90, 80:170] = np.abs(np.hypot((xx[60:90, 80:170] - 125) / 45.0, (yy[60:90, 80:170] - 75) / 15.0) - 1) < 0.1
    bird[236:240, :] = True  # over a ground line across the canvas: the bird is the thing, no sky
    assert (without_sky(bird) == bird).all()
    sun = without_sky(ink & (yy < 60))  # a sun and a bird: the sun (the most drawn) is the thing
    assert sun[:, :100].sum() == (ink & (yy < 60))[:, :100].sum() and not sun[:, 150:].any()


def test_on_the_drawn_thing_on_the_left_is_on_the_largest_piece_on_that_side():
    mask = np.zeros((256, 256), bool)
    yy, xx = np.mgrid[:256, :256]
    for cx, cy, rx, ry in ((60, 190, 50, 14), (190, 170, 40, 12), (150, 120, 25, 8)):  # three lily pads
        mask |= np.abs(np.hypot((xx - cx) / rx, (yy - cy) / ry) - 1.0) < 0.08
    mask[70:73, 5:251] = True  # the far shore, with a reed standing on it
    mask[40:71, 60:62] = True
    frog = [LayoutItem("frog", 0.4, 0.15)]
    (box,) = layout_objects(frog, [(0, ON, DRAWN_MAIN), (DRAWN_MAIN, LEFT_OF, DRAWING)], mask, margin=4, gap=6,
                            min_side=12).boxes  # fmt: skip
    assert box.x0 >= 10 and box.x1 <= 110 and 150 <= box.y1 <= 192  # on the left pad
    (box,) = layout_objects(frog, [(0, ON, DRAWN_MAIN), (DRAWN_MAIN, RIGHT_OF, DRAWING)], mask, margin=4, gap=6,
                            min_side=12).boxes  # fmt: skip
    assert box.x0 >= 150 and 130 <= box.y1 <= 172  # on the right one

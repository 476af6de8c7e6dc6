"""Placing a new object on, under or in a drawn thing by its ink, not its bounding box
(``autosketch.guide.layout``: ``Envelope``, ``free_space(enclosures=True)``)."""

from __future__ import annotations

import numpy as np

from autosketch.guide.freespace import Box
from autosketch.guide.layout import (
    DRAWN_MAIN,
    FREE,
    GROUND,
    HELD_BY,
    OVER,
    SKY,
    LayoutItem,
    envelope,
    figure_in,
    layout_objects,
)
from autosketch.guide.prompt import BELOW, DRAWING, IN, ON

SIZE = 256


def _house() -> np.ndarray:
    """A roof from the canvas's top (apex x 128, y 10) down to the eaves (y 90), walls to the
    ground (y 240): open under the roof, so its inside is free space."""
    ink = np.zeros((SIZE, SIZE), bool)
    for x in range(20, 237):
        y = int(10 + 80 * abs(x - 128) / 108)
        ink[y : y + 3, x] = True
    ink[90:240, 40:43] = ink[90:240, 214:217] = True
    ink[238:241, 20:237] = True
    return ink


def _tree() -> np.ndarray:
    """A crown (a ring, centre x 128, y 90, radius 70) on a trunk (x 124-132) to the ground."""
    yy, xx = np.mgrid[:SIZE, :SIZE]
    ink = np.abs(np.hypot(xx - 128, yy - 90) - 70) < 2
    ink[160:245, 124:132] = True
    return ink


def test_the_envelope_is_the_highest_and_lowest_ink_of_each_column():
    ink = _tree()
    outline = envelope(ink, Box(0, 0, SIZE, SIZE))
    assert outline.top[128] == 19 and outline.low[128] == 244  # the crown's top, the trunk's foot
    assert outline.low[80] < 160 and np.isnan(outline.top[5])  # under the crown's side; no ink
    rest, inked = outline.over(np.array([100.0]), np.array([160.0]), lowest=False)
    assert rest[0] == 19 and inked[0]


def test_a_thing_on_a_sloping_roof_rests_on_it_not_inside_the_house():
    cat = [LayoutItem("cat", 1.5, 0.2, GROUND)]
    (box,) = layout_objects(cat, [(0, ON, DRAWING)], _house(), margin=5, gap=8, min_side=16).boxes
    roof_at = 10 + 80 * abs(box.center[0] - 128) / 108  # the roof's row under the cat's middle
    assert box.y1 <= roof_at + 1 and box.y1 >= roof_at - 40  # on the roof line, just above it


def test_a_thing_under_a_tree_is_under_its_crown_beside_the_trunk():
    bench = [LayoutItem("bench", 2.0, 0.12, GROUND)]
    (box,) = layout_objects(bench, [(0, BELOW, DRAWING)], _tree(), margin=5, gap=8, min_side=16).boxes
    assert box.y0 >= 160 - 1 and 58 < box.center[0] < 198  # below the crown, within its columns
    assert box.x1 <= 124 or box.x0 >= 132  # beside the trunk


def test_a_thing_in_a_drawn_thing_may_go_inside_what_it_encloses():
    bird = [LayoutItem("bird", 1.2, 0.15, SKY)]
    (box,) = layout_objects(bird, [(0, IN, DRAWN_MAIN)], _tree(), margin=5, gap=8, min_side=16).boxes
    assert np.hypot(box.center[0] - 128, box.center[1] - 90) < 70  # inside the crown's ring


def _stick_figure() -> np.ndarray:
    """A head (centre x 128, y 60, radius 22), a body down to y 160, arms to (90, 130) and
    (166, 130), legs to the ground (y 220)."""
    yy, xx = np.mgrid[:SIZE, :SIZE]
    ink = np.abs(np.hypot(xx - 128, yy - 60) - 22) < 2
    ink[82:160, 127:130] = True
    for t in np.linspace(0.0, 1.0, 200):
        for x1, y1, x2, y2 in ((128, 100, 90, 130), (128, 100, 166, 130), (128, 160, 104, 220), (128, 160, 152, 220)):
            ink[int(y1 + t * (y2 - y1)), int(x1 + t * (x2 - x1))] = True
    return ink


def test_a_figures_hands_are_its_reach_sideways_below_the_head():
    hands = envelope(_stick_figure(), Box(0, 0, SIZE, SIZE)).hands
    assert [(x, y) for x, y in hands] == [(90.0, 129.0), (166.0, 130.0)]  # the arms' tips


def _raising(ink: np.ndarray) -> np.ndarray:
    """The stick figure with its right arm raised beside its head, to (178, 40)."""
    ink = ink.copy()
    ink[100:131, 128:167] = False
    for t in np.linspace(0.0, 1.0, 200):
        ink[int(100 - 60 * t), int(128 + 50 * t)] = True
    return ink


def test_a_figure_with_a_hand_raised_beside_its_head_holds_things_up_in_it():
    hands = envelope(_raising(_stick_figure()), Box(0, 0, SIZE, SIZE)).hands
    assert [(x, y) for x, y in hands] == [(178.0, 40.0)]


def test_a_caps_peak_beside_the_head_is_no_raised_hand():
    ink = _stick_figure()
    ink[56:60, 100:146] = True  # a cap's peak, out past the head's right
    ink[60:63, 96:100] = True  # and its back, a little past the left
    hands = envelope(ink, Box(0, 0, SIZE, SIZE)).hands
    assert [(x, y) for x, y in hands] == [(90.0, 129.0), (166.0, 130.0)]  # still the arms' tips


def test_a_figure_drawn_on_a_mountain_top_is_the_holder_not_the_mountain():
    yy, xx = np.mgrid[:SIZE, :SIZE]
    ink = np.abs(np.hypot(xx - 128, yy - 80) - 10) < 1.5  # a small head (radius 10) at (128, 80)
    ink[90:130, 127:129] = True  # its body
    for t in np.linspace(0.0, 1.0, 200):  # arms and legs
        for x1, y1, x2, y2 in ((128, 100, 110, 115), (128, 100, 146, 115), (128, 130, 118, 170), (128, 130, 138, 170)):
            ink[int(y1 + t * (y2 - y1)), int(x1 + t * (x2 - x1))] = True
    for t in np.linspace(0.0, 1.0, 400):  # the slopes from the feet (y 170) to the canvas's foot
        ink[int(170 + 80 * t), int(128 - 120 * t)] = ink[int(170 + 80 * t), int(128 + 120 * t)] = True
    figure = figure_in(ink, Box(8, 70, 249, 251))
    assert figure.x0 >= 70 and figure.x1 <= 186 and figure.y1 < 240  # around the figure, not the slopes
    flag = [LayoutItem("flag", 0.6, 0.3, FREE, against_drawn=True)]
    (box,) = layout_objects(flag, [(0, HELD_BY, DRAWING)], ink, margin=4, gap=6, min_side=12).boxes
    assert box.y1 < 160 and 60 < box.center[0] < 196  # at the figure's hands, not down a slope


def test_a_held_thing_rises_from_the_hand_and_a_bag_hangs_from_it():
    figure = _stick_figure()
    balloon = [LayoutItem("balloon", 0.8, 0.2, FREE)]
    (box,) = layout_objects(balloon, [(0, HELD_BY, DRAWING)], figure, margin=5, gap=8, min_side=16).boxes
    assert min(np.hypot(box.center[0] - x, box.y1 - 130) for x in (90, 166)) < 20  # its bottom at a hand
    bag = [LayoutItem("bag", 1.0, 0.2, FREE, hangs=True)]
    (box,) = layout_objects(bag, [(0, HELD_BY, DRAWING)], figure, margin=5, gap=8, min_side=16).boxes
    assert min(np.hypot(box.center[0] - x, box.y0 - 130) for x in (90, 166)) < 20  # its top at a hand


def test_a_figure_in_the_rain_holds_at_her_own_hand_an_umbrella_sized_against_her():
    ink = _stick_figure()
    # Rain all round her, its outermost drops at the height of her hands (x 15 and 241).
    for x, y in ((15, 95), (240, 105), (60, 20), (200, 30), (30, 200), (225, 190)):
        ink[y : y + 8, x : x + 2] = True
    umbrella = [LayoutItem("umbrella", 1.0, 0.3, FREE, against_drawn=True)]
    (box,) = layout_objects(umbrella, [(0, HELD_BY, DRAWING)], ink, margin=5, gap=8, min_side=16).boxes
    assert min(np.hypot(box.center[0] - x, box.y1 - 130) for x in (90, 166)) < box.height / 2  # grip by her hand
    assert 50 < box.center[0] < 206  # not out by a raindrop
    assert abs(box.height - 0.3 * (222 - 38)) < 4  # a share of her height, not of the rain's spread


def test_a_thing_on_a_desk_rests_on_its_top_not_level_with_the_cup_on_it():
    ink = np.zeros((SIZE, SIZE), bool)
    ink[150:153, 40:216] = True  # the desk's top
    ink[150:240, 44:47] = ink[150:240, 209:212] = True  # its legs
    ink[110:150, 190:193] = ink[110:150, 207:210] = ink[148:150, 190:210] = True  # a cup on it
    laptop = [LayoutItem("laptop", 1.2, 0.25, GROUND)]
    (box,) = layout_objects(laptop, [(0, ON, DRAWN_MAIN)], ink, margin=5, gap=8, min_side=16).boxes
    assert 145 <= box.y1 <= 150 and box.x1 < 190  # down on the desk, beside the cup


def test_under_a_mushroom_whose_cap_spans_its_ground_line_is_under_the_cap_on_the_line():
    ink = np.zeros((SIZE, SIZE), bool)
    yy, xx = np.mgrid[:SIZE, :SIZE]
    ink |= (np.abs(np.hypot((xx - 128) / 115, (yy - 120) / 80) - 1) < 0.02) & (yy <= 120)  # the cap's dome
    ink[119:122, 13:243] = True  # its rim
    ink[120:200, 110:113] = ink[120:200, 143:146] = True  # the stem, standing on the line
    ink[199:202, 8:250] = True  # the ground line, under the whole cap: the peel keeps it
    mouse = [LayoutItem("mouse", 1.3, 0.12, GROUND)]
    (box,) = layout_objects(mouse, [(0, BELOW, DRAWN_MAIN)], ink, margin=5, gap=8, min_side=16).boxes
    assert box.y0 > 121 and box.y1 <= 199 and box.y1 > 199 - 10  # under the cap, standing on the line
    assert box.x1 <= 110 or box.x0 >= 146  # beside the stem


def test_above_a_named_thing_is_above_its_ink_not_inside_its_box():
    clouds = [LayoutItem("cloud", 1.6, 0.15, SKY)]
    (box,) = layout_objects(clouds, [(0, OVER, DRAWN_MAIN)], _house(), margin=5, gap=8, min_side=16).boxes
    roof_at = min(10 + 80 * abs(x - 128) / 108 for x in (box.x0, box.x1))
    assert box.y1 <= roof_at  # over the roof, not in the open house under it


def test_a_thing_under_a_bed_goes_in_the_space_its_legs_and_the_floor_wall_off():
    ink = np.zeros((SIZE, SIZE), bool)
    ink[150:154, 40:216] = True  # the frame
    ink[100:240, 40:44] = ink[120:240, 212:216] = True  # the legs, down to the floor
    ink[238:241, 10:246] = True  # the floor
    slipper = [LayoutItem("slipper", 2.5, 0.08, GROUND)]
    (box,) = layout_objects(slipper, [(0, BELOW, DRAWN_MAIN)], ink, margin=5, gap=8, min_side=16).boxes
    assert box.x0 > 44 and box.x1 < 212 and box.y0 > 154  # between the legs, under the frame

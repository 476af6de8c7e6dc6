"""The shape drawer: a part drawn as its simple shape where the drawn whole's outline puts
it (wheels in the arches, legs down to the ground, a handle on the side, a crown on top),
the count honoured, nothing outside the plan's box, and the doodle guide leaving those
parts to it."""

from __future__ import annotations

import numpy as np
import pytest

from autosketch.guide.clipart import estimate_line_width
from autosketch.guide.drawn_wheels import drawn_wheels
from autosketch.guide.freespace import Box, ink_bbox
from autosketch.guide.part_shapes import (
    EYES_APART_WIDTHS,
    PART_SHAPES,
    ROOM_WIDTHS,
    SHAPE_SOURCE,
    SHAPES,
    count_of,
    draw_shapes,
    shape_of,
)
from autosketch.guide.plan import PART, PlanItem, make_plan
from autosketch.guide.shape_outline import Outline
from guide_scenes import far_doodle_guide, scene_request


def _shapes(strokes, prompt: str):
    request = scene_request(strokes, prompt)
    width = estimate_line_width(request.input_mask, request.input_render)
    return request, draw_shapes(request.plan, request.input_mask, width)


def _ring_centre(stroke: np.ndarray) -> tuple[float, float, float]:
    centre = stroke.mean(axis=0)
    return float(centre[0]), float(centre[1]), float(np.hypot(*(stroke - centre).T).mean())


# A car body seen from the side: roof, bonnet and boot, and an underside with two arches
# (x 60-100 and 160-200) where its wheels go.
CAR = [
    [[40, 150], [40, 120], [80, 120], [100, 90], [170, 90], [190, 120], [220, 120], [220, 150], [200, 150]],
    [[200, 150], [195, 135], [180, 128], [165, 135], [160, 150], [100, 150]],
    [[100, 150], [95, 135], [80, 128], [65, 135], [60, 150], [40, 150]],
]


def test_wheels_sit_in_the_arches_of_the_underside():
    request, (plan, drawn) = _shapes(CAR, "add the two wheels of the car")
    (part,) = drawn
    assert part.shape == "wheel" and plan.items[0].source == f"{SHAPE_SOURCE} (wheel)"
    assert len(part.strokes) == 2  # "two wheels"
    centres = sorted(_ring_centre(s) for s in part.strokes)
    # Each in its arch (a line width or two off its middle), centred on the underside line.
    for (x, y, r), arch in zip(centres, ((60, 100), (160, 200)), strict=True):
        assert abs(x - sum(arch) / 2) <= 4 and abs(y - 150) <= 4
        assert r < (arch[1] - arch[0]) / 2  # it clears its arch


def test_a_missing_wheel_is_as_big_as_the_drawn_one_at_the_frames_other_end():
    t = np.linspace(0, 2 * np.pi, 60)
    wheel = np.column_stack([60 + 30 * np.cos(t), 160 + 30 * np.sin(t)])
    frame = [[60, 160], [190, 160], [150, 110], [90, 110], [60, 160]]
    _, (plan, drawn) = _shapes([wheel, frame], "add the missing front wheel")
    (part,) = drawn
    ((x, y, r),) = [_ring_centre(s) for s in part.strokes]
    # At the other end (the frame's end, or mirrored across the drawing: the nearer), level
    # with the drawn one and as big, clear of it.
    assert 150 <= x <= 195 and abs(y - 160) <= 6 and abs(r - 30) <= 5 and x - 60 >= 2 * r


def test_a_drawn_wheel_is_found_on_a_large_canvas_at_its_size():
    # 2048 pixels across: the Hough transform looks at the ink 256 across and scales back.
    size = 2048
    ys, xs = np.mgrid[:size, :size]
    ink = np.abs(np.hypot(xs - 500, ys - 1400) - 240) < 8  # a wheel, under a frame
    ink[1100:1116, 500:1600] = True
    ink[1100:1400, 500:516] = True
    box = ink_bbox(ink)
    assert box is not None
    ((x, y, r), *_) = drawn_wheels(Outline(ink, box, 16.0))
    assert abs(x - 500) <= 16 and abs(y - 1400) <= 16 and abs(r - 240) <= 24


def test_back_legs_stand_under_the_body_beside_the_drawn_legs_down_to_the_ground():
    body = [[40, 100], [200, 100], [200, 140], [40, 140], [40, 100]]
    front = [[50, 140], [50, 220]]  # a drawn pair's leg reaches the ground at y 220
    _, (plan, drawn) = _shapes([body, front], "give the horse its back legs")
    (part,) = drawn
    assert part.shape == "legs" and len(part.strokes) == 2  # a pair: "back legs"
    for leg in part.strokes:
        (x0, y0), (x1, y1) = leg[0], leg[-1]
        assert 60 < x0 < 200 and abs(x1 - x0) < 1  # under the body, beside the drawn leg
        assert abs(y0 - 141) <= 4 and abs(y1 - 221) <= 4  # from the underside to the ground


def test_legs_stand_down_to_the_ground_line_a_body_floats_over():
    shell = [[40, 150], [60, 110], [128, 95], [196, 110], [216, 150], [40, 150]]
    ground = [[20, 205], [236, 205]]
    _, (_, (legs,)) = _shapes([shell, ground], "give the turtle four legs")
    assert len(legs.strokes) == 4
    for leg in legs.strokes:
        assert leg[:, 1].min() >= 140 and 200 <= leg[:, 1].max() <= 206  # from its underside to the line


def test_four_legs_under_a_long_body_and_the_count_the_words_give():
    body = [[40, 100], [200, 100], [200, 140], [40, 140], [40, 100]]
    _, (plan, drawn) = _shapes([body], "give the cow legs")
    assert len(drawn[0].strokes) == 4
    _, (plan, drawn) = _shapes([body], "give the cow three legs")
    assert len(drawn[0].strokes) == 3


def test_a_cups_handle_is_a_loop_on_its_right_side():
    cup = [[80, 100], [90, 180], [150, 180], [160, 100]]
    _, (plan, drawn) = _shapes([cup], "add a handle to the cup")
    ((loop,),) = [p.strokes for p in drawn]
    assert loop[:, 0].min() >= 150 and loop[:, 0].max() > 170  # out from the right side
    assert abs(loop[0, 1] - loop[-1, 1]) > 20  # fixed to the side at two heights


# A round pot (x 70-170, y 90-190) with a lid knob, and a loop on one side of it.
POT = [[[70 + 50 + 50 * np.cos(a), 140 + 50 * np.sin(a)] for a in np.linspace(0, 2 * np.pi, 60)],
       [[110, 90], [120, 80], [130, 90]]]  # fmt: skip
LEFT_LOOP = [[72, 120], [45, 118], [40, 140], [45, 162], [72, 160]]
RIGHT_LOOP = [[168, 120], [195, 118], [200, 140], [195, 162], [168, 160]]


@pytest.mark.parametrize("loop, free", [(LEFT_LOOP, 1), (RIGHT_LOOP, -1)])
def test_a_teapots_spout_leaves_the_side_its_handle_is_not_on_and_rises_to_its_top(loop, free):
    _, (plan, drawn) = _shapes(POT + [loop], "add a spout to the teapot")
    ((tube,),) = [p.strokes for p in drawn if p.shape == "spout"]
    side = 170 if free > 0 else 70
    assert np.all((tube[:, 0] - 120) * free > 30)  # on the free side's edge, not the handle's
    assert np.max((tube[:, 0] - side) * free) > 25  # reaching out
    assert tube[:, 1].min() < 115 < 135 < tube[[0, -1], 1].min()  # from the lower half up to the top


def test_a_handle_goes_opposite_a_drawn_spout():
    spout = [[168, 150], [200, 110], [205, 100], [200, 98], [190, 112], [166, 170]]
    _, (plan, drawn) = _shapes(POT + [spout], "add a handle to the teapot")
    ((loop,),) = [p.strokes for p in drawn if p.shape == "handle"]
    assert loop[:, 0].max() <= 90 and loop[:, 0].min() < 62  # on the left, out of the pot


def _blob(cx: float, cy: float, r: float) -> np.ndarray:
    """A doodled wheel: a lumpy ring, not a true circle."""
    t = np.linspace(0, 2 * np.pi, 40)
    lumps = 1 + 0.12 * np.sin(3 * t)
    return np.column_stack([cx + r * lumps * np.cos(t), cy + r * 1.1 * lumps * np.sin(t)])


def test_a_frame_joins_two_doodled_wheels_and_handlebars_rise_over_the_front_one():
    wheels = [_blob(50, 150, 35), _blob(200, 150, 35)]
    _, (plan, drawn) = _shapes(wheels, "connect the two wheels with a frame and add handlebars")
    shapes = {p.shape: p.strokes for p in drawn}
    assert set(shapes) == {"frame", "handlebars"}
    joints = np.concatenate(shapes["frame"])
    assert np.isclose(joints[:, 0].min(), 50, atol=2) and np.isclose(joints[:, 0].max(), 200, atol=2)  # hub to hub
    assert joints[:, 1].min() < 150 - 30  # the tubes reach up to about the wheels' tops
    (bars,) = shapes["handlebars"]
    assert bars[:, 0].min() > 125 and bars[:, 1].min() < joints[:, 1].min()  # over the front, above the frame


def test_no_frame_without_a_pair_of_wheels():
    box = [[60, 100], [200, 100], [200, 160], [60, 160], [60, 100]]
    _, (plan, drawn) = _shapes([box], "add a frame")
    assert not [p for p in drawn if p.shape == "frame"]


def _oval(cx: float, cy: float, rx: float, ry: float) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, 60)
    return np.column_stack([cx + rx * np.cos(t), cy + ry * np.sin(t)])


def test_steam_rises_over_a_cup_a_string_hangs_from_a_balloon_and_a_trunk_stands_under_a_crown():
    cup = [[80, 120], [90, 200], [150, 200], [160, 120], [80, 120]]
    _, (_, (wisps,)) = _shapes([cup], "add steam rising from the cup")
    assert wisps.shape == "steam" and len(wisps.strokes) == 3
    assert all(w[:, 1].max() < 120 and 90 <= w[:, 0].mean() <= 150 for w in wisps.strokes)  # above its middle
    _, (_, (string,)) = _shapes([_oval(128, 90, 45, 55)], "give the balloon a string")
    ((hanging,),) = [string.strokes]
    assert hanging[0, 1] >= 140 and hanging[-1, 1] > 200  # from its bottom, down
    _, (_, (trunk,)) = _shapes([_oval(128, 90, 70, 50)], "add a trunk under the crown")
    assert len(trunk.strokes) == 2 and all(t[:, 1].min() >= 135 and t[:, 1].max() > 220 for t in trunk.strokes)
    _, (plan, drawn) = _shapes([_oval(128, 120, 70, 40)], "add a trunk to the elephant")
    assert not drawn  # an elephant's trunk is no tree's


def test_a_guitars_neck_rises_from_the_middle_of_its_body_and_a_giraffes_is_no_such_box():
    body = _oval(128, 190, 45, 50)  # a guitar's body, its top at y 140
    _, (_, (neck,)) = _shapes([body], "finish the guitar with its neck")
    assert neck.shape == "neck" and len(neck.strokes) == 2  # the neck and its head
    shaft, head = neck.strokes
    assert shaft[:, 1].max() == pytest.approx(140, abs=4) and shaft[:, 1].min() < 60  # up from the top
    assert abs(shaft[:, 0].mean() - 128) < 4 and np.ptp(head[:, 0]) > np.ptp(shaft[:, 0])  # centred, a wider head
    _, (_, drawn) = _shapes([body], "give the giraffe a long neck")
    assert not drawn  # a giraffe's neck goes below its head: no instrument's box


def test_ears_stand_on_the_head_and_long_ears_are_longer():
    rabbit = [_oval(128, 90, 30, 30), _oval(128, 170, 55, 50)]  # a head on a wider body
    _, (_, (ears,)) = _shapes(rabbit, "give the rabbit two ears")
    _, (_, (long_ears,)) = _shapes(rabbit, "give the rabbit two long ears")
    for ear in ears.strokes:
        assert ear[:, 0].min() >= 98 and ear[:, 0].max() <= 158  # on the head, not the body's width
    tall = [np.ptp(e[:, 1]) for e in ears.strokes]
    assert all(np.ptp(e[:, 1]) > 1.5 * t for e, t in zip(long_ears.strokes, tall, strict=True))


def test_smoke_rises_horns_stand_and_one_horn_stands_in_the_middle():
    head = _oval(128, 140, 60, 50)
    _, (_, (smoke,)) = _shapes([head], "add some smoke")
    assert smoke.shape == "steam" and all(w[:, 1].max() < 90 for w in smoke.strokes)
    _, (_, (horns,)) = _shapes([head], "give the goat two horns")
    assert horns.shape == "ears" and len(horns.strokes) == 2
    _, (_, (horn,)) = _shapes([head], "give the horse one horn")
    ((spike,),) = [horn.strokes]
    assert abs(spike[:, 0].mean() - 128) < 6  # a unicorn's, in the middle


def test_a_windmills_sails_are_blades_round_its_hub_and_a_boats_a_triangle():
    mill = [[100, 220], [110, 100], [146, 100], [156, 220], [100, 220]]
    _, (_, (sails,)) = _shapes([mill], "add four sails to the windmill")
    assert sails.shape == "blades" and len(sails.strokes) == 4
    tips = [s[2] for s in sails.strokes]  # each blade's far corner: out on all four sides of the hub
    assert {np.sign(t[0] - 128) for t in tips} == {-1.0, 1.0} and {np.sign(t[1] - 100) for t in tips} == {-1.0, 1.0}
    hull = [[60, 160], [196, 160], [176, 190], [80, 190], [60, 160]]
    _, (_, (sail,)) = _shapes([hull], "add a sail to the boat")
    assert sail.shape == "roof" and sail.strokes[0][:, 1].min() < 120  # a triangle standing on the hull


def test_a_scoop_of_ice_cream_sits_on_the_cones_rim():
    cone = [[100, 120], [156, 120], [128, 210], [100, 120]]
    _, (_, (ball,)) = _shapes([cone], "put a scoop of ice cream on the cone")
    ((edge,),) = [ball.strokes]
    assert edge[:, 1].max() <= 126 and edge[:, 1].min() < 70  # on the rim, rising above it
    assert 56 <= np.ptp(edge[:, 0]) <= 72 and abs(edge[:, 0].mean() - 128) < 3  # a little wider than the rim


def test_a_candles_flame_rises_from_its_top_a_rockets_leaves_its_tail():
    candle = [[110, 120], [110, 220], [146, 220], [146, 120], [110, 120]]
    holder = _oval(128, 222, 50, 8)  # wider than the candle: its top, not its holder, says where
    _, (_, (flame,)) = _shapes([candle, holder], "add a flame to the candle")
    ((leaf,),) = [flame.strokes]
    assert leaf[:, 1].max() < 120 and abs(leaf[:, 0].mean() - 128) < 3 and np.ptp(leaf[:, 0]) < 36
    rocket = [[118, 60], [128, 40], [138, 60], [138, 160], [118, 160], [118, 60]]
    _, (_, (exhaust,)) = _shapes([rocket], "add a flame to the rocket")
    assert exhaust.strokes[0][:, 1].min() >= 155  # out of its tail, below


def test_hair_stands_on_the_head_and_wings_rise_from_the_body_swept_away_from_the_head():
    figure = [_oval(128, 80, 35, 40), [[128, 120], [128, 200]]]
    _, (_, (hair,)) = _shapes(figure, "give the girl some hair")
    assert len(hair.strokes) >= 3 and all(h[0, 1] <= 50 and h[-1, 1] < 40 for h in hair.strokes)  # up off its top
    bird = [_oval(120, 150, 50, 30), _oval(185, 120, 18, 18)]
    _, (_, (wings,)) = _shapes(bird, "add wings to the bird")
    assert len(wings.strokes) == 2
    for wing in wings.strokes:
        assert wing[:, 1].max() <= 125 and wing[:, 0].min() < wing[0, 0] - 10  # on its back, swept left
        assert 70 <= wing[0, 0] <= 170


def test_a_fence_stands_on_the_ground_line_beside_the_house_and_a_shell_sits_on_the_snails_back():
    house = [[60, 120], [60, 200], [140, 200], [140, 120], [100, 80], [60, 120]]
    ground = [[10, 200], [246, 200]]
    _, (plan, (fence,)) = _shapes([house, ground], "draw a fence next to the house")
    assert fence.shape == "fence" and len(fence.strokes) >= 4  # pickets and rails
    points = np.concatenate(fence.strokes)
    assert points[:, 0].min() > 140 and points[:, 1].max() == pytest.approx(199, abs=3)  # right of it, on the line
    assert 200 - points[:, 1].min() < 60  # lower than the house
    foot = [[40, 200], [200, 200], [200, 186], [60, 192], [40, 200]]  # a low body, flat underneath
    head = [[200, 186], [210, 170], [215, 150]]  # the head rises at the right end
    _, (plan, (shell,)) = _shapes([foot, head], "give the snail a shell")
    ((spiral,),) = [shell.strokes]
    assert spiral[:, 1].max() <= 202 and spiral[:, 1].min() < 160  # sitting on its back
    assert spiral[:, 0].mean() < 130  # behind the middle, away from the head


def test_an_eye_moves_off_a_line_drawn_where_it_would_go():
    face = _oval(128, 128, 70, 80)
    ribs = [[[100, 60], [100, 200]], [[156, 60], [156, 200]]]  # a pumpkin's ribs through the eye spots
    _, (_, (eyes,)) = _shapes([face, *ribs], "give it two eyes")
    for eye in eyes.strokes:
        assert np.min(np.abs(eye[:, 0][:, None] - np.array([100.0, 156.0])[None, :])) > 2  # touching neither rib


def test_eyes_go_on_the_main_piece_when_nothing_is_enclosed_not_on_the_twig_beside_it():
    body = [[90, 60], [80, 120], [90, 180], [150, 180], [160, 120], [150, 60]]  # an owl open at the top
    twig = [[210, 180], [225, 150], [240, 140]]
    _, (_, (eyes,)) = _shapes([body, twig], "give the owl two eyes")
    for eye in eyes.strokes:
        assert eye[:, 0].min() > 80 and eye[:, 0].max() < 160  # both inside the body's columns


def test_a_head_left_open_at_a_join_is_still_the_head():
    t = np.linspace(0.15, 2 * np.pi - 0.15, 60)  # a gel pen's head: its ring stops short of closing
    head = np.column_stack([128 + 30 * np.cos(t), 80 + 30 * np.sin(t)])
    body = _oval(128, 170, 55, 55)
    _, (_, (eyes,)) = _shapes([head, body], "give it two eyes")
    for eye in eyes.strokes:
        assert eye[:, 1].min() > 50 and eye[:, 1].max() < 110 and eye[:, 0].min() > 98  # in the head


def test_two_eyes_moved_off_thick_lines_stay_apart_on_their_own_sides():
    # A pumpkin in crayon: 8 px lines, ribs where the eyes would go, the only clear spots near
    # them toward the middle. Stage 2 closes gaps under a line width, so the eyes keep two.
    width, ink = 8.0, np.zeros((256, 256), bool)
    rows, cols = np.mgrid[:256, :256]
    ring = np.hypot((cols - 128) / 50.0, (rows - 140) / 60.0)
    ink |= np.abs(ring - 1.0) * 60 < width / 2
    for x in (101, 155):  # the ribs, just outside the eye spots: the clear spots nearest are inward
        ink |= (np.abs(cols - x) < width / 2) & (ring < 1.0)
    box = ink_bbox(ink)
    item = PlanItem("eyes", PART, "the drawing", "in", 2, (box.x0, box.y0, box.x1, box.y1))
    left, right = (e[:, 0] for e in SHAPES["eyes"][0](Outline(ink, box, width), 2, item))
    assert left.max() < 128 < right.min()  # each on its side of the middle
    assert right.min() - left.max() >= (EYES_APART_WIDTHS + 1) * width  # edge to edge, the pen's width drawn


@pytest.mark.parametrize("count", ["1000000", "99999999999999999999"])
def test_an_absurd_count_draws_as_many_as_the_outline_holds(count):
    body = [[40, 100], [200, 100], [200, 140], [40, 140], [40, 100]]
    request, (plan, drawn) = _shapes([body], f"give the cow {count} legs")
    assert plan.items[0].count == int(count)  # the plan says what was asked
    width = estimate_line_width(request.input_mask, request.input_render)
    assert 1 <= len(drawn[0].strokes) <= 162 / (ROOM_WIDTHS * width) + 1  # a line and two widths of paper apart


def test_a_crown_sits_on_the_trunk_inside_its_box():
    trunk = [[128, 230], [128, 170], [110, 150]], [[128, 170], [146, 150]]
    request, (plan, drawn) = _shapes(trunk, "add the leafy crown of the tree")
    (crown,) = drawn[0].strokes
    x0, y0, x1, y1 = plan.items[0].box
    assert crown[:, 0].min() >= x0 and crown[:, 0].max() <= x1 and crown[:, 1].min() >= y0 and crown[:, 1].max() <= y1
    assert crown[:, 1].mean() < 170 and abs(crown[:, 0].mean() - 128) < 10  # above the trunk, over it


def test_a_tail_curls_out_from_the_rear_the_end_away_from_the_head():
    body = [[40, 130], [40, 60], [90, 60], [100, 100], [210, 100], [210, 160], [40, 160], [40, 130]]
    _, (plan, drawn) = _shapes([body], "give the dog a tail")
    ((tail,),) = [p.strokes for p in drawn]
    assert tail[0, 0] >= 205 and tail[-1, 0] > 230  # fixed to the right end, out from it
    assert tail[-1, 1] < tail[0, 1] and 100 <= tail[0, 1] <= 130  # from its back, up


def _ring(x: float, y: float, r: float) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, 80)
    return np.column_stack([x + r * np.cos(t), y + r * np.sin(t)])


SNOWMAN = [_ring(128, 90, 30), _ring(128, 170, 50)]


def test_a_face_goes_on_the_head_the_top_ball_not_the_whole_snowman():
    _, (plan, drawn) = _shapes(SNOWMAN, "give the snowman a face with a nose")
    assert [p.shape for p in drawn] == ["face", "nose"]
    for part in drawn:
        for s in part.strokes:  # inside the top ball (centre 128, 90; radius 30)
            assert np.hypot(s[:, 0] - 128, s[:, 1] - 90).max() < 30


def test_a_hat_sits_on_the_head_and_arms_reach_out_from_the_sides():
    _, (plan, drawn) = _shapes(SNOWMAN, "give the snowman a hat and two arms")
    shapes = {p.shape: p.strokes for p in drawn}
    brim, crown = shapes["hat"]
    assert abs(brim[:, 1].mean() - 60) <= 6 and crown[:, 1].min() < 50  # on the top of the head, rising
    assert brim[:, 0].max() - brim[:, 0].min() > 60  # a little wider than the head
    left, right = sorted(shapes["arms"], key=lambda a: a[:, 0].mean())
    assert left[-1, 0] < 78 and right[-1, 0] > 178  # out past the sides, one each way


HOUSE = [[[60, 120], [60, 220], [196, 220], [196, 120], [60, 120]], [[112, 220], [112, 170], [144, 170], [144, 220]],
         [[46, 122], [128, 56], [210, 122]]]  # fmt: skip


def test_windows_go_in_the_walls_clear_of_the_door_and_a_chimney_on_the_roof():
    request, (plan, drawn) = _shapes(HOUSE, "add two windows and a chimney")
    shapes = {p.shape: p.strokes for p in drawn}
    assert len(shapes["windows"]) == 2
    for square in shapes["windows"]:
        x0, y0 = square.min(axis=0)
        x1, y1 = square.max(axis=0)
        assert 60 < x0 < x1 < 196 and 120 < y0 < y1 < 220  # in the walls
        assert not (x1 > 112 and x0 < 144 and y1 > 170)  # not over the door
    left, right = (square[:, 1].mean() for square in shapes["windows"])
    assert abs(left - right) < 2  # level: one row
    (chimney,) = shapes["chimney"]
    assert chimney[:, 0].mean() > 128 and chimney[:, 1].min() < 80  # on the right slope, rising


def test_a_part_waits_for_the_doodle_when_a_shapeless_part_goes_the_same_way():
    head = [[150, 20], [210, 20], [210, 70], [150, 70], [150, 20]]
    _, (plan, drawn) = _shapes([head], "draw the cat's neck and four legs")
    assert not drawn and all(i.source == "plan" for i in plan.items)  # legs hang from a neck still to draw
    clock = np.column_stack([128 + 80 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                             128 + 80 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    _, (plan, drawn) = _shapes([clock], "add the clock hands and the frame")
    assert [p.shape for p in drawn] == ["hands"]  # inside the face: nothing to wait for


@pytest.mark.parametrize("prompt, shape", [("give the face a smiling mouth", "mouth"), ("add a roof", "roof"),
                                           ("add a door", "door"), ("add two eyes", "eyes"),
                                           ("add the ears", "ears"), ("add the antennae", "antennae"),
                                           ("add a tail", "tail"), ("add a nose", "nose"),
                                           ("add the whiskers", "whiskers"), ("add a hat", "hat"),
                                           ("add three buttons", "buttons"), ("give it a face", "face"),
                                           ("add two windows", "windows"), ("add a chimney", "chimney"),
                                           ("add a spout", "spout"), ("add steam", "steam"),
                                           ("give it some hair", "hair"),
                                           ("add a string", "string"), ("add a trunk", "trunk")])  # fmt: skip
def test_every_shape_draws_inside_its_box(prompt, shape):
    face = np.column_stack([128 + 60 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                            140 + 70 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    _, (plan, drawn) = _shapes([face], prompt)
    (part,) = drawn
    assert part.shape == shape and part.strokes
    x0, y0, x1, y1 = part.item.box
    for s in part.strokes:
        assert s[:, 0].min() >= x0 - 1e-6 and s[:, 0].max() <= x1 + 1e-6
        assert s[:, 1].min() >= y0 - 1e-6 and s[:, 1].max() <= y1 + 1e-6


def test_the_words_file_names_only_known_shapes_and_a_figures_hand_is_no_clocks():
    assert set(PART_SHAPES.values()) <= set(SHAPES)
    request = scene_request(CAR, "add a hand")
    assert all(shape_of(i) is None for i in request.plan.items)


def test_count_of_a_singular_part_is_one():
    request = scene_request(CAR, "add a wheel")
    (item,) = request.plan.items
    assert count_of(item, Box(0, 0, 10, 5)) == 1


def test_the_doodle_guide_draws_the_shapes_and_fits_no_doodle_for_them(tmp_path):
    guide = far_doodle_guide(tmp_path, "car")
    request = scene_request(CAR, "add the two wheels of the car")
    result = guide.generate(request)
    assert result.details["mode"] == "draws the parts' shapes"
    assert result.details["shapes"] == [{"what": "wheels", "shape": "wheel", "strokes": 2}]
    new_ink = (result.image.mean(axis=-1) < 0.5) & ~request.input_mask
    assert new_ink[130:200, 50:110].any() and new_ink[130:200, 150:210].any()
    assert not new_ink[190:, 225:].any()  # the library's far-away doodle is not drawn


# A rocket flying up and to the right: a tilted oval body, its nose at the top right.
_T = np.linspace(0, 2 * np.pi, 80)
_ROCKET = np.column_stack(
    [128 + 60 * np.cos(_T) * np.cos(-np.pi / 4) - 22 * np.sin(_T) * np.sin(-np.pi / 4),
     128 + 60 * np.cos(_T) * np.sin(-np.pi / 4) + 22 * np.sin(_T) * np.cos(-np.pi / 4)]
)  # fmt: skip


def test_a_rockets_fins_and_flame_go_at_its_lower_end():
    _, (plan, drawn) = _shapes([_ROCKET], "add the fins and the exhaust flame of the rocket")
    shapes = {part.shape: part for part in drawn}
    assert set(shapes) == {"fins", "flame"}, plan
    tail = np.array([128 - 60 * np.cos(np.pi / 4), 128 + 60 * np.sin(np.pi / 4)])  # lower left end
    fins = shapes["fins"].strokes
    assert len(fins) == 2  # one each side of the body
    for fin in fins:
        assert np.hypot(*(fin.mean(axis=0) - tail)) < 50  # at the tail, not the nose
    # On opposite sides of the axis (the diagonal x + y = 256).
    assert np.sign(fins[0].mean(axis=0).sum() - 256) != np.sign(fins[1].mean(axis=0).sum() - 256)
    (flame,) = shapes["flame"].strokes
    assert flame[:, 0].mean() < tail[0] and flame[:, 1].mean() > tail[1]  # out past the tail


def test_a_level_body_takes_its_tail_fin_at_its_thinner_end():
    # A fish-like body, thick at the left (the head), tapering to the right: its tail fin
    # is a fan out of the thin end; a plane's one tail fin stands on top of its tail.
    x = np.linspace(40, 180, 60)
    half = 40 * (1 - (x - 40) / 160) + 4
    body = np.concatenate([np.column_stack([x, 128 - half]), np.column_stack([x, 128 + half])[::-1]])
    _, (plan, drawn) = _shapes([body], "add a tail fin to the fish")
    (part,) = drawn
    (fin,) = part.strokes  # one fin
    assert fin[:, 0].max() > 190 and fin[:, 1].min() < 120 and fin[:, 1].max() > 136  # out past it, a fan
    _, (plan, drawn) = _shapes([body], "add a tail fin to the plane")
    ((fin,),) = [part.strokes for part in drawn]
    assert fin[:, 0].mean() > 110 and fin[:, 0].max() <= 195 and fin[:, 1].min() < 128 - 10  # on top, swept back


def test_a_clock_gets_the_numbers_its_dial_lacks_at_their_hours():
    dial = np.column_stack([128 + 90 * np.cos(_T), 128 + 90 * np.sin(_T)])
    twelve = [[[120, 52], [124, 48], [124, 66]], [[130, 50], [136, 48], [138, 56], [130, 66], [140, 66]]]
    _, (plan, drawn) = _shapes([dial, *twelve], "add the numbers to the clock")
    (part,) = drawn
    assert part.shape == "numbers"
    centres = [s.mean(axis=0) for s in part.strokes]
    # 3, 6 and 9 at the right, bottom and left, three quarters out; the drawn 12 is left be.
    spots = {"3": (195, 128), "6": (128, 195), "9": (61, 128)}
    for name, spot in spots.items():
        assert any(np.hypot(*(c - spot)) < 15 for c in centres), name
    assert not any(c[1] < 80 for c in centres)


def _ring(cx: float, cy: float, r: float) -> np.ndarray:
    return np.column_stack([cx + r * np.cos(_T), cy + r * np.sin(_T)])


@pytest.mark.parametrize("prompt, count", [("add the rays of the sun", 8), ("add twelve rays to the sun", 12)])
def test_a_suns_rays_point_out_all_round_clear_of_its_disc(prompt, count):
    _, (plan, drawn) = _shapes([_ring(128, 128, 50)], prompt)
    (part,) = drawn
    assert part.shape == "rays" and len(part.strokes) == count
    for ray in part.strokes:
        near, far = np.hypot(*(ray[[0, -1]] - 128).T)
        assert 50 < near < far < 100  # off the rim, pointing out
    angles = sorted(np.arctan2(*(ray[0] - 128)[::-1]) for ray in part.strokes)
    assert np.allclose(np.diff(angles), 2 * np.pi / count, atol=0.05)  # evenly round


def test_a_flowers_petals_ring_its_heart_on_its_stem():
    stem = np.array([[128.0, 112.0], [128.0, 240.0]])
    _, (plan, drawn) = _shapes([_ring(128, 90, 22), stem], "give the flower its petals")
    (part,) = drawn
    assert part.shape == "petals" and len(part.strokes) == 6
    for petal in part.strokes:
        gaps = np.hypot(*(petal - (128, 90)).T)
        assert gaps.min() < 22 + 6 and 22 + 10 < gaps.max() < 22 + 40  # from the rim, out


def test_spots_go_in_every_half_of_a_shell_and_stripes_across_a_body():
    shell, line = _ring(128, 140, 70), np.array([[128.0, 70.0], [128.0, 210.0]])
    _, (plan, drawn) = _shapes([shell, line], "add spots to the ladybug")
    (part,) = drawn
    centres = np.array([s.mean(axis=0) for s in part.strokes])
    assert len(centres) == 5 and (centres[:, 0] < 128).any() and (centres[:, 0] > 128).any()
    assert (np.hypot(*(centres - (128, 140)).T) < 70 - 6).all()  # inside, clear of the shell
    body = np.array([[40, 100], [200, 100], [210, 140], [200, 170], [40, 170], [30, 135], [40, 100]], float)
    _, (plan, drawn) = _shapes([body], "add three stripes to the zebra")
    (part,) = drawn
    assert part.shape == "stripes" and len(part.strokes) == 3
    for stripe in part.strokes:
        (x0, y0), (x1, y1) = stripe[0], stripe[-1]
        assert x0 == x1 and 100 < min(y0, y1) < 115 and 155 < max(y0, y1) < 170  # upright, across it


def test_a_heads_body_lies_level_beside_it_and_its_legs_and_tail_hang_from_the_body():
    head = _ring(190, 70, 28)
    _, (plan, drawn) = _shapes([head], "draw the cat's body, four legs and tail attached to the head")
    shapes = {part.shape: part.strokes for part in drawn}
    assert set(shapes) == {"body", "legs", "tail"}, plan
    (trunk,) = shapes["body"]
    x0, y0 = trunk.min(axis=0)
    x1, y1 = trunk.max(axis=0)
    assert x0 < 190 - 60 and x1 - x0 > y1 - y0 and y0 > 70  # out to the roomier left, level, below
    legs = shapes["legs"]
    assert len(legs) == 4
    for leg in legs:
        assert x0 <= leg[:, 0].mean() <= x1 and leg[:, 1].min() >= y0  # under the body, not the head
    (tail,) = shapes["tail"]
    assert tail[:, 0].mean() < x0 + (x1 - x0) / 4  # at the rear, away from the head
    # Upright wholes get a figure's trunk: a line down from the head.
    _, (plan, drawn) = _shapes([head], "give the man a body")
    (part,) = drawn
    (line,) = part.strokes
    assert np.ptp(line[:, 0]) < 2 and line[:, 1].min() >= 70 + 28 - 4 and np.ptp(line[:, 1]) > 28


def test_a_drawn_wheel_with_a_hub_is_the_rim_and_the_new_one_goes_at_the_forks_end():
    # A thin-lined bicycle: a back wheel with a small hub ring, a frame from the hub to a
    # fork that ends where the front hub goes (x 200). The hub ring is as round as the rim
    # but short: the wheel is the rim, and its twin's hub is the fork's end, not the
    # drawing mirrored across its box.
    rim, hub = _ring(61, 171, 40), _ring(61, 171, 5)
    frame = np.array([[61.0, 171.0], [120.0, 171.0], [150.0, 110.0], [200.0, 171.0]])
    _, (plan, drawn) = _shapes([rim, hub, frame], "add the missing front wheel")
    (part,) = drawn
    ((x, y, r),) = [_ring_centre(s) for s in part.strokes]
    assert abs(r - 40) <= 5 and abs(x - 200) <= 6 and abs(y - 171) <= 6


@pytest.mark.parametrize(
    "prompt, shape",
    [
        ("add leaves to the tree", "crown"),  # a tree's leaves are its crown
        ("give the cat paws", "legs"),
        ("give the pig a snout", "nose"),
        ("put a helmet on the knight", "hat"),
        ("give the king a crown", "royal_crown"),  # a king's crown is worn, no tree's
        ("add portholes to the ship", "portholes"),  # round windows
        ("add a smokestack to the ship", "chimney"),
        ("give the lion a mane", "mane"),
    ],
)
def test_a_word_for_a_known_part_draws_its_shape(prompt, shape):
    ink = np.zeros((256, 256), bool)
    ink[80:180, 60:200] = True
    (item,) = make_plan(prompt, ink).items
    assert shape_of(item) == shape, prompt


# A ladder's two rails, leaning in towards the top, drawn from a roof line across the scene
# (so they are one piece with it) beside a window: no rungs yet.
LADDER = [
    [[10, 40], [246, 40]],
    [[106, 40], [92, 230]],
    [[148, 40], [160, 230]],
    [[190, 100], [230, 100], [230, 140], [190, 140], [190, 100]],
]


def test_rungs_run_between_the_two_rails_evenly_as_far_apart_as_the_ladder_is_wide():
    _, (plan, drawn) = _shapes(LADDER, "this ladder has no rungs yet, add them")
    (part,) = drawn
    assert part.shape == "rungs"
    rows = sorted(float(s[:, 1].mean()) for s in part.strokes)
    assert len(rows) >= 3 and all(40 < y < 230 for y in rows)
    gaps = np.diff(rows)
    assert np.ptp(gaps) < 2 and 0.5 * 56 < gaps.mean() < 56  # even, under the ladder's width apart
    for s in part.strokes:  # each from one rail to the other at its row, level
        y = float(s[:, 1].mean())
        left, right = 106 + (92 - 106) * (y - 40) / 190, 148 + (160 - 148) * (y - 40) / 190
        assert abs(s[:, 0].min() - left) < 3 and abs(s[:, 0].max() - right) < 3 and np.ptp(s[:, 1]) < 1


def test_three_rungs_when_the_prompt_counts_them():
    _, (plan, drawn) = _shapes(LADDER, "add three rungs to the ladder")
    assert len(drawn[0].strokes) == 3


SOFA = [
    [[70, 90], [190, 90], [190, 170], [70, 170], [70, 90]],  # back and seat
    [[70, 140], [190, 140]],
    [[80, 170], [80, 185]],
    [[180, 170], [180, 185]],  # legs
]


def test_armrests_stand_at_both_ends_of_the_sofa_lower_than_its_back():
    _, (plan, drawn) = _shapes(SOFA, "the sofa needs two armrests, one at each end")
    (part,) = drawn
    assert part.shape == "armrests" and len(part.strokes) == 2
    left, right = sorted(part.strokes, key=lambda s: s[:, 0].mean())
    assert left[:, 0].min() < 70 < left[:, 0].max() and right[:, 0].min() < 190 < right[:, 0].max()
    for arm in (left, right):
        assert arm[:, 1].min() > 90 + 5 and abs(arm[:, 1].max() - 170) < 4  # below the back's top, down to the seat


def test_a_hammers_head_goes_across_the_top_of_its_handle():
    handle = [[[120, 110], [120, 230], [132, 230], [132, 110], [120, 110]], [[20, 200], [80, 200]]]
    _, (plan, drawn) = _shapes(handle, "draw the head of the hammer")
    (part,) = drawn
    assert part.shape == "tool_head"
    (block,) = part.strokes
    assert block[:, 1].max() <= 112 and block[:, 1].min() < 100  # on the handle's top end
    assert block[:, 0].min() < 110 and block[:, 0].max() > 142 and abs(block[:, 0].mean() - 126) < 4  # across it


def test_a_palm_trees_leaves_are_fronds_arching_out_of_its_top():
    trunk = [[[120, 230], [124, 170], [134, 110]], [[60, 232], [200, 232]]]
    _, (plan, drawn) = _shapes(trunk, "my palm tree has no leaves")
    (part,) = drawn
    assert part.shape == "fronds" and len(part.strokes) >= 5
    for frond in part.strokes:
        assert np.hypot(*(frond[0] - [134, 110])) < 4  # out of the trunk's top
        assert frond[:, 1].min() < frond[-1, 1]  # rising, then drooping
    assert min(f[-1, 0] for f in part.strokes) < 100 and max(f[-1, 0] for f in part.strokes) > 170  # both ways


def test_a_curly_tail_loops_and_is_shorter_than_a_plain_one():
    body = [[40, 130], [40, 60], [90, 60], [100, 100], [210, 100], [210, 160], [40, 160], [40, 130]]
    _, (_, plain) = _shapes([body], "give the pig a tail")
    _, (_, curly) = _shapes([body], "give the pig a curly tail")
    (straight,), (curl,) = plain[0].strokes, curly[0].strokes
    assert curl[0, 0] >= 205 and np.ptp(curl[:, 0]) < np.ptp(straight[:, 0])  # from the rear, short
    assert (np.diff(curl[:, 0]) < 0).any()  # it turns back on itself: a loop


def test_a_lamps_shade_goes_over_the_top_of_its_stem_not_on_the_tables_leg():
    table = [[[30, 170], [220, 170]], [[40, 170], [40, 240]], [[210, 170], [210, 240]]]
    stem = [[[126, 168], [126, 100]], [[131, 168], [131, 100]], [[110, 168], [128, 155], [146, 168]]]
    _, (plan, drawn) = _shapes(table + stem, "put a shade on the lamp")
    (part,) = drawn
    assert part.shape == "shade"
    (outline,) = part.strokes
    assert abs(outline[:, 0].mean() - 128.5) < 4  # over the stem, not the legs
    assert outline[:, 1].min() < 100 < outline[:, 1].max() < 168  # round the stem's top, above the table
    assert np.ptp(outline[:, 0]) > 30  # wider than the stem: a shade


# A castle: two towers (tops at y 90 and 75) and a lower wall between them with a flag pole.
CASTLE = [
    [[40, 220], [40, 90], [80, 90], [80, 220]],
    [[170, 220], [170, 75], [212, 75], [212, 220]],
    [[80, 125], [170, 125]],
    [[125, 125], [125, 80]],
    [[10, 222], [246, 222]],
]


def test_roofs_for_both_towers_go_one_on_each_towers_top():
    _, (plan, drawn) = _shapes(CASTLE, "both towers of the castle need pointy roofs")
    (part,) = drawn
    assert part.shape == "roof" and len(part.strokes) == 2
    left, right = sorted(part.strokes, key=lambda s: s[:, 0].mean())
    assert abs(left[:, 0].mean() - 60) < 6 and abs(left[:, 1].max() - 90) < 4  # on the left tower
    assert abs(right[:, 0].mean() - 191) < 6 and abs(right[:, 1].max() - 75) < 4  # on the right one
    assert all(s[:, 1].min() < s[:, 1].max() - 25 for s in (left, right))  # pointed


def test_a_crown_on_a_figure_is_a_kings_and_on_a_trunk_a_trees():
    head = np.column_stack([128 + 25 * np.cos(np.linspace(0, 2 * np.pi, 60)),
                            80 + 25 * np.sin(np.linspace(0, 2 * np.pi, 60))])  # fmt: skip
    figure = [head, [[128, 105], [128, 180]], [[128, 180], [110, 230]], [[128, 180], [146, 230]]]
    _, (_, worn) = _shapes(figure, "put a crown on her head")
    assert worn[0].shape == "royal_crown"
    (band,) = worn[0].strokes
    assert band[:, 1].max() < 80 and abs(band[:, 0].mean() - 128) < 6  # on top of the head
    trunk = [[128, 230], [128, 170], [110, 150]], [[128, 170], [146, 150]]
    _, (_, leafy) = _shapes(trunk, "add a crown")
    assert leafy[0].shape == "crown"


def test_a_chimney_stands_on_the_lower_end_of_the_top_a_locomotives_boiler():
    engine = [[[30, 180], [30, 130], [150, 130], [150, 90], [210, 90], [210, 180], [30, 180]]]
    _, (_, drawn) = _shapes(engine, "my steam engine needs a smokestack")
    (stack,) = drawn[0].strokes
    assert stack[:, 0].mean() < 120 and stack[:, 1].max() <= 131  # on the boiler, not the cab


def test_antlers_branch_up_from_the_head_and_a_pineapples_leaves_fan_up_from_its_top():
    head = np.column_stack([150 + 20 * np.cos(np.linspace(0, 2 * np.pi, 60)),
                            70 + 20 * np.sin(np.linspace(0, 2 * np.pi, 60))])  # fmt: skip
    deer = [head, [[140, 88], [110, 140], [60, 140], [60, 200]], [[110, 140], [110, 200]]]
    _, (_, drawn) = _shapes(deer, "can you give the deer some antlers?")
    assert drawn[0].shape == "antlers" and len(drawn[0].strokes) == 6  # two beams, two tines each
    beams = sorted(drawn[0].strokes[::3], key=lambda s: s[-1, 0])
    assert beams[0][-1, 0] < beams[0][0, 0] and beams[1][-1, 0] > beams[1][0, 0]  # out to each side
    assert all(b[-1, 1] < 50 and 120 < b[0, 0] < 180 for b in beams)  # up from the head
    fruit = np.column_stack([128 + 40 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                             170 + 55 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    _, (_, leaves) = _shapes([fruit], "how about the spiky leaves on top of the pineapple?")
    assert leaves[0].shape == "tuft" and len(leaves[0].strokes) == 5
    assert all(s[:, 1].max() <= 121 and s[:, 1].min() < 100 for s in leaves[0].strokes)  # up from its top


def test_a_crabs_claws_reach_up_and_out_from_both_upper_sides_of_its_body():
    body = np.column_stack([128 + 45 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                            170 + 22 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    legs = [[[85, 175], [60, 190]], [[171, 175], [196, 190]], [[10, 230], [246, 230]]]
    _, (_, drawn) = _shapes([body, *legs], "finish the crab - draw its two big claws")
    (part,) = drawn
    assert part.shape == "pincers" and len(part.strokes) == 4  # an arm and a claw each side
    claws = sorted(part.strokes[1::2], key=lambda s: s[:, 0].mean())
    assert claws[0][:, 0].mean() < 83 and claws[1][:, 0].mean() > 173  # out past the body's sides
    assert all(c[:, 1].mean() < 148 for c in claws)  # up, above the body's top
    assert all(np.hypot(*(c[0] - c[-1])) > 2 for c in claws)  # open: a claw, not a ring


def test_headphones_arch_over_the_head_with_a_cup_at_each_side():
    head = np.column_stack([128 + 30 * np.cos(np.linspace(0, 2 * np.pi, 60)),
                            90 + 30 * np.sin(np.linspace(0, 2 * np.pi, 60))])  # fmt: skip
    bust = [head, [[128, 120], [128, 140]], [[60, 230], [80, 140], [176, 140], [196, 230]]]  # a neck joins them
    _, (_, drawn) = _shapes(bust, "she's listening to music - put a pair of headphones on her")
    (part,) = drawn  # one headset: "a pair of" headphones is one thing
    assert part.shape == "headphones" and len(part.strokes) == 3
    band, *cups = part.strokes
    assert band[:, 1].min() < 60 and band[:, 1].max() <= 92  # over the top of the head
    cups = sorted(cups, key=lambda c: c[:, 0].mean())
    assert cups[0][:, 0].mean() < 98 and cups[1][:, 0].mean() > 158  # at its sides
    assert all(55 < c[:, 1].mean() < 125 for c in cups)  # at ear height


def test_an_octopus_eight_legs_line_its_whole_underside():
    head = [np.column_stack([128 + 45 * np.cos(np.linspace(np.pi, 2 * np.pi, 40)),
                             110 + 45 * np.sin(np.linspace(np.pi, 2 * np.pi, 40))])]  # fmt: skip
    weed = [[[20, 240], [25, 200], [18, 180]], [[5, 245], [250, 245]]]
    _, (_, drawn) = _shapes([*head, *weed], "give the octopus its eight legs")
    (part,) = drawn
    xs = sorted(s[:, 0].mean() for s in part.strokes)
    assert part.shape == "legs" and len(xs) == 8
    assert xs[0] > 83 and xs[-1] < 173 and xs[-1] - xs[0] > 45  # across the head's width, not in one bar


def test_a_traffic_lights_three_lamps_stack_in_its_housing_and_a_bare_trees_limbs_rise_from_its_trunk():
    housing = [[[110, 30], [146, 30], [146, 130], [110, 130], [110, 30]], [[128, 130], [128, 230]]]
    _, (_, drawn) = _shapes(housing, "why does this traffic light have no lights? it needs all three")
    (part,) = drawn
    assert part.shape == "lights" and len(part.strokes) == 3
    centres = sorted(s.mean(axis=0)[1] for s in part.strokes)
    assert all(30 < y < 130 for y in centres) and centres[1] - centres[0] > 20  # stacked inside it
    trunk = [[[118, 240], [120, 140]], [[138, 240], [136, 140]], [[20, 240], [236, 240]]]
    _, (_, bare) = _shapes(trunk, "this tree is only a trunk. draw its bare winter branches")
    (limbs,) = bare
    assert limbs.shape == "branches" and len(limbs.strokes) == 12  # four limbs, two twigs each
    assert all(s[:, 1].max() <= 142 for s in limbs.strokes)  # out of the top of the trunk


def test_a_missing_top_bun_is_a_dome_on_the_burger():
    patty = [[40, 150], [216, 150], [216, 180], [40, 180], [40, 150]]
    burger = [patty, [[45, 165], [211, 165]], [[40, 180], [216, 180], [200, 200], [56, 200], [40, 180]]]
    _, (_, drawn) = _shapes(burger, "where's the top bun?")
    (part,) = drawn
    assert part.shape == "dome"
    (cap,) = part.strokes
    assert cap[:, 1].max() < 150 and cap[:, 0].min() < 60 and cap[:, 0].max() > 196  # over the whole top


def test_a_brooms_bristles_fan_down_from_its_handle_and_a_rocker_runs_under_the_chairs_legs():
    broom = [
        [[150, 20], [135, 150]],
        [[128, 150], [142, 150], [142, 162], [128, 162], [128, 150]],
        [[10, 240], [246, 240]],
    ]
    _, (_, drawn) = _shapes(broom, "finish the broom, it has no bristles")
    (part,) = drawn
    assert part.shape == "bristles" and len(part.strokes) >= 4  # a binding and three bristles or more
    assert all(s[:, 1].max() > 160 for s in part.strokes[1:])  # down from the handle's lower end
    chair = [
        [[80, 60], [80, 170]],
        [[80, 130], [150, 130], [150, 170]],
        [[80, 170], [80, 230]],
        [[150, 170], [150, 230]],
    ]
    _, (_, rocking) = _shapes(
        [*chair, [[5, 230], [250, 230]]], "make it a rocking chair - it needs the curved rocker under its legs"
    )
    (runner,) = rocking[0].strokes
    assert rocking[0].shape == "rocker" and runner[:, 0].min() < 80 and runner[:, 0].max() > 150  # past both legs
    assert runner[0, 1] < runner[len(runner) // 2, 1] > runner[-1, 1]  # curved down in the middle, up at the ends


def test_a_fire_engines_ladder_lies_on_its_lower_roof_not_the_cab():
    engine = [[[20, 100], [170, 100], [170, 180], [20, 180], [20, 100]],
              [[170, 70], [230, 70], [230, 180], [170, 180]]]  # fmt: skip
    _, (_, drawn) = _shapes(engine, "the fire engine needs its ladder on the roof")
    (part,) = drawn
    assert part.shape == "ladder" and len(part.strokes) > 6  # two rails, two posts, rungs
    everything = np.concatenate(part.strokes)
    assert everything[:, 1].max() <= 101 and everything[:, 0].max() < 175  # on the body's roof, behind the cab


def test_a_rackets_strings_cross_its_head_and_a_violins_run_down_its_neck():
    head = np.column_stack([110 + 40 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                            90 + 50 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    racket = [head, [[110, 140], [110, 230]]]
    _, (_, drawn) = _shapes(racket, "the tennis racket is missing its strings")
    (part,) = drawn
    upright = [s for s in part.strokes if s[0, 0] == s[-1, 0]]
    level = [s for s in part.strokes if s[0, 1] == s[-1, 1]]
    assert part.shape == "mesh" and len(upright) >= 3 and len(level) >= 3  # both ways
    assert all(np.hypot((s[:, 0] - 110) / 40, (s[:, 1] - 90) / 50).max() < 1.0 for s in part.strokes)  # inside it
    neck = [[[122, 20], [122, 110]], [[134, 20], [134, 110]]]
    body = np.column_stack([128 + 45 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                            170 + 55 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    note = [[[220, 30], [220, 60]], [[214, 60], [220, 60]]]
    _, (_, violin) = _shapes([*neck, body, *note], "the violin has no strings. add the four strings")
    (strings,) = violin
    xs = sorted(s[0, 0] for s in strings.strokes)
    assert strings.shape == "strings_along" and len(xs) == 4  # one item: the repeat is the same strings
    assert 112 < xs[0] < xs[-1] < 144 and all(s[:, 1].min() < 70 and s[:, 1].max() > 180 for s in strings.strokes)


def test_spikes_stand_in_a_zigzag_along_the_back_away_from_the_head():
    head = np.column_stack([70 + 25 * np.cos(np.linspace(0, 2 * np.pi, 60)),
                            120 + 25 * np.sin(np.linspace(0, 2 * np.pi, 60))])  # fmt: skip
    belly = [[88, 138], [150, 160], [200, 150], [235, 110]]  # from the head up to the rump: no ground line
    _, (_, drawn) = _shapes([head, belly], "hedgehog needs its spikes")
    (part,) = drawn
    assert part.shape == "spikes" and len(part.strokes) >= 1
    back = np.concatenate(part.strokes)
    assert back[:, 0].min() >= 65 and back[:, 0].max() > 200  # from the head's top to the rear
    assert back[:, 1].max() <= 152  # above the belly, never under it
    assert np.all(np.diff(back[:, 0]) > 0)  # walked along the back, head to rear
    rises = np.sign(np.diff(back[:, 1]))
    assert np.count_nonzero(rises[1:] != rises[:-1]) >= 10  # a zigzag: five teeth or more
    assert np.ptp(back[:10, 1]) > 5  # each tooth stands out of the back, not a wavy line


def test_spokes_run_from_the_hub_to_the_rim_and_bars_from_a_cages_top_to_its_floor():
    rim = np.column_stack([128 + 70 * np.cos(np.linspace(0, 2 * np.pi, 120)),
                           110 + 70 * np.sin(np.linspace(0, 2 * np.pi, 120))])  # fmt: skip
    _, (_, drawn) = _shapes([rim, [[100, 230], [128, 110], [156, 230]]], "the wheel is missing its spokes")
    (part,) = drawn
    assert part.shape == "spokes" and len(part.strokes) == 8
    for spoke in part.strokes:  # out from the hub, short of the rim
        reach = np.hypot(*(spoke - [128, 110]).T)
        assert reach.min() < 20 and 50 < reach.max() < 70
    dome = np.column_stack([128 + 50 * np.cos(np.linspace(np.pi, 2 * np.pi, 60)),
                            90 + 50 * np.sin(np.linspace(np.pi, 2 * np.pi, 60))])  # fmt: skip
    cage = [dome, [[78, 90], [178, 90]], [[70, 200], [186, 200], [180, 212], [76, 212], [70, 200]]]
    _, (_, drawn) = _shapes(cage, "the bird cage doesn't have any bars yet")
    (part,) = drawn
    assert part.shape == "bars" and len(part.strokes) >= 5
    for bar in part.strokes:  # upright, from the dome's band down to the tray
        assert abs(bar[0, 0] - bar[-1, 0]) < 1 and 80 <= bar[0, 1] <= 95 and 195 <= bar[-1, 1] <= 206


def test_a_roof_on_a_pointed_front_lies_over_its_gable_with_eaves_past_the_walls():
    house = [[100, 100], [128, 70], [156, 100], [156, 160], [100, 160], [100, 100]]  # a birdhouse's front
    pole = [[126, 160], [126, 230]]
    flower = [[200, 230], [200, 200]]  # beside it, no part of the house
    _, (_, drawn) = _shapes([house, pole, flower], "roof for the birdhouse?")
    (part,) = drawn
    assert part.shape == "roof"
    roof = np.concatenate(part.strokes)
    top = roof[np.argmin(roof[:, 1])]
    assert 120 <= top[0] <= 136 and 55 <= top[1] < 70  # just over the gable's point
    assert roof[:, 0].min() < 100 and 156 < roof[:, 0].max() < 175  # eaves past the walls, not to the flower
    assert roof[:, 1].max() <= 110  # along the gable, not down the walls


def test_wings_of_a_long_body_seen_from_above_spread_from_both_its_sides():
    thorax = np.column_stack([128 + 10 * np.cos(np.linspace(0, 2 * np.pi, 40)),
                              80 + 12 * np.sin(np.linspace(0, 2 * np.pi, 40))])  # fmt: skip
    body = [thorax, [[124, 92], [124, 190], [132, 190], [132, 92]], [[10, 200], [40, 150]]]  # and a reed
    _, (_, drawn) = _shapes(body, "draw the dragonfly's 4 wings")
    (part,) = drawn
    assert part.shape == "wings" and len(part.strokes) == 4
    sides = sorted(np.sign(s[:, 0].mean() - 128) for s in part.strokes)
    assert sides == [-1, -1, 1, 1]  # two out of each side
    for wing in part.strokes:  # rooted at the body's side, reaching well out, level-ish
        assert np.abs(wing[:, 0] - 128).max() > 40 and 60 <= wing[:, 1].mean() <= 120


def test_glasses_eyebrows_a_moustache_and_a_beard_go_on_the_face_and_a_beak_on_its_front():
    face = np.column_stack([128 + 40 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                            100 + 40 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    man = [face, [[128, 140], [128, 220]], [[128, 220], [105, 250]], [[128, 220], [151, 250]]]
    shapes = {}
    for prompt in ("give the man glasses", "give him some eyebrows", "he needs a moustache", "add a beard"):
        _, (_, drawn) = _shapes(man, prompt)
        (part,) = drawn
        shapes[part.shape] = np.concatenate(part.strokes)
    assert set(shapes) == {"glasses", "eyebrows", "moustache", "beard"}
    inside = {k: bool(np.all(np.hypot(v[:, 0] - 128, v[:, 1] - 100) < 40)) for k, v in shapes.items()}
    assert inside == {"glasses": True, "eyebrows": True, "moustache": True, "beard": False}
    assert shapes["eyebrows"][:, 1].max() < shapes["glasses"][:, 1].mean() < shapes["moustache"][:, 1].min()
    assert shapes["beard"][:, 1].max() > 145 and np.ptp(shapes["beard"][:, 0]) > 60  # round under the chin
    head = np.column_stack([190 + 18 * np.cos(np.linspace(0, 2 * np.pi, 50)),
                            90 + 18 * np.sin(np.linspace(0, 2 * np.pi, 50))])  # fmt: skip
    bird = [head, [[176, 118], [100, 125], [70, 150], [120, 170], [185, 130]], [[110, 170], [110, 200]]]
    _, (_, drawn) = _shapes(bird, "the bird needs its beak")
    (part,) = drawn
    assert part.shape == "beak"
    tip = part.strokes[0][1]
    assert tip[0] > 208 and 80 <= tip[1] <= 110  # out of the head's front, away from the body


def test_a_flowers_stem_hangs_to_the_ground_a_fruits_stalk_rises_and_a_mast_stands_on_the_hull():
    head = np.column_stack([128 + 20 * np.cos(np.linspace(0, 2 * np.pi, 50)),
                            80 + 20 * np.sin(np.linspace(0, 2 * np.pi, 50))])  # fmt: skip
    _, (_, drawn) = _shapes([head, [[10, 230], [246, 230]]], "the flower needs a stem")
    (part,) = drawn
    stem = np.concatenate(part.strokes)
    assert part.shape == "stem" and stem[:, 1].min() <= 102 and stem[:, 1].max() >= 225  # head to the ground
    assert np.abs(stem[:, 0] - 128).max() < 12
    _, (_, drawn) = _shapes([head], "give the apple a stem")
    (part,) = drawn
    assert part.shape == "stalk" and np.concatenate(part.strokes)[:, 1].max() <= 62  # on its top, short
    hull = [[60, 150], [196, 150], [176, 180], [80, 180], [60, 150]]
    _, (_, drawn) = _shapes([hull], "the boat needs a mast")
    (part,) = drawn
    mast = np.concatenate(part.strokes)
    assert part.shape == "mast" and mast[:, 1].min() < 110 and abs(mast[:, 0].mean() - 128) < 10


def test_a_scarf_goes_round_the_neck_where_the_figure_is_narrowest():
    head = np.column_stack([128 + 22 * np.cos(np.linspace(0, 2 * np.pi, 50)),
                            80 + 22 * np.sin(np.linspace(0, 2 * np.pi, 50))])  # fmt: skip
    body = np.column_stack([128 + 40 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                            142 + 40 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    _, (_, drawn) = _shapes([head, body], "give the snowman a scarf")
    (part,) = drawn
    assert part.shape == "scarf" and len(part.strokes) == 2
    band, end = part.strokes
    assert 92 <= band[:, 1].mean() <= 112  # where the two balls meet
    assert np.ptp(band[:, 0]) < 60 and end[:, 1].max() > band[:, 1].max() + 15  # round the neck, its end hanging


def test_portholes_are_round_a_comb_stands_on_the_head_and_a_rug_lies_under_the_chair():
    hull = np.column_stack([128 + 90 * np.cos(np.linspace(0, 2 * np.pi, 120)),
                            130 + 35 * np.sin(np.linspace(0, 2 * np.pi, 120))])  # fmt: skip
    _, (_, drawn) = _shapes([hull], "draw the submarine's portholes, all three of them")
    (part,) = drawn
    assert part.shape == "portholes" and len(part.strokes) == 3
    for ring in part.strokes:  # round: every point as far from its middle
        reach = np.hypot(*(ring - (ring.min(axis=0) + ring.max(axis=0)) / 2).T)
        assert np.ptp(reach) < 0.1 * reach.mean() and abs(ring[:, 1].mean() - 130) < 20
    head = np.column_stack([128 + 30 * np.cos(np.linspace(0, 2 * np.pi, 60)),
                            120 + 30 * np.sin(np.linspace(0, 2 * np.pi, 60))])  # fmt: skip
    _, (_, drawn) = _shapes([head, [[128, 150], [128, 220]]], "rooster's missing the comb on his head")
    (part,) = drawn
    comb = np.concatenate(part.strokes)
    assert part.shape == "comb" and comb[:, 1].min() < 80 and comb[:, 1].max() <= 95  # standing on its top
    chair = [[80, 120], [80, 200], [176, 200], [176, 120], [80, 120]]
    legs = [[[85, 200], [85, 215]], [[171, 200], [171, 215]]]
    _, (_, drawn) = _shapes([chair, *legs, [[10, 215], [246, 215]]], "can you put a rug under the armchair?")
    (part,) = drawn
    rug = np.concatenate(part.strokes)
    assert part.shape == "rug" and np.ptp(rug[:, 0]) > 96 and np.ptp(rug[:, 1]) < 30  # wide, flat
    assert abs(rug[:, 1].mean() - 215) < 6  # on the floor under it


def test_a_lid_rests_on_the_rim_under_a_handle_arching_over_it():
    rim = [[95, 100], [160, 100]]
    body = [[95, 100], [80, 200], [175, 200], [160, 100]]
    handle = np.column_stack([128 + 22 * np.cos(np.linspace(np.pi, 2 * np.pi, 30)),
                              100 + 40 * np.sin(np.linspace(np.pi, 2 * np.pi, 30))])  # fmt: skip
    spout = [[170, 150], [215, 105]]
    _, (_, drawn) = _shapes([rim, body, handle, spout], "the kettle needs its lid")
    (part,) = drawn
    lid = np.concatenate(part.strokes)
    assert part.shape == "dome" and 90 <= lid[:, 1].max() <= 100 and lid[:, 1].min() > 60  # on the rim, under the arch
    assert lid[:, 0].min() >= 90 and lid[:, 0].max() <= 165  # as wide as the rim, not out to the spout


def test_a_horses_mane_runs_down_its_neck_not_its_whole_back():
    body = np.column_stack([110 + 50 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                            150 + 25 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    neck = [[150, 135], [175, 80], [200, 80], [205, 95], [180, 100], [165, 140]]  # up to the head, right
    legs = [[[80, 172], [80, 215]], [[140, 172], [140, 215]]]
    trough = [[215, 190], [250, 190], [250, 215], [215, 215], [215, 190]]
    _, (_, drawn) = _shapes([body, neck, *legs, trough], "the horse by the water trough needs a mane")
    (part,) = drawn
    mane = np.concatenate(part.strokes)
    assert part.shape == "neck_mane"
    assert mane[:, 0].min() > 120 and mane[:, 0].max() < 210  # on the neck, not over the back or the trough
    assert mane[:, 1].max() < 140  # above the body


def test_a_roosters_comb_stands_on_its_small_head_not_on_its_big_body():
    head = np.column_stack([80 + 10 * np.cos(np.linspace(0, 2 * np.pi, 40)),
                            70 + 10 * np.sin(np.linspace(0, 2 * np.pi, 40))])  # fmt: skip
    body = np.column_stack([130 + 50 * np.cos(np.linspace(0, 2 * np.pi, 80)),
                            140 + 40 * np.sin(np.linspace(0, 2 * np.pi, 80))])  # fmt: skip
    neck = [[85, 79], [95, 110]]
    _, (_, drawn) = _shapes([head, body, neck, [[120, 180], [120, 220]]], "rooster's missing the comb on his head")
    comb = np.concatenate(drawn[0].strokes)
    assert comb[:, 0].min() >= 68 and comb[:, 0].max() <= 92 and comb[:, 1].max() <= 62  # on the head's top


def test_a_swans_neck_and_head_rise_from_the_front_of_its_body():
    t = np.linspace(0, np.pi, 40)
    body = [np.column_stack([128 + 60 * np.cos(t), 150 + 25 * np.sin(t)]),
            [[68, 150], [120, 140], [188, 150]], [[188, 150], [200, 128]]]  # fmt: skip  # the tail tips up on the right
    _, (plan, drawn) = _shapes(body, "how do i finish the swan - it needs the long curvy neck and head")
    assert {i.belongs_to for i in plan.items} == {"the swan"}  # "it", after the dash: the swan
    (part,) = drawn  # the neck and the head: one shape, drawn once
    assert part.shape == "bird_neck"
    neck = part.strokes[0]
    assert neck[0, 0] < 100 and neck[:, 1].min() < 110  # from the front (left), rising well over the body


def test_a_sharks_fin_stands_on_its_back_and_a_pandas_ears_are_round():
    t = np.linspace(0, 2 * np.pi, 80)
    shark = [np.column_stack([128 + 90 * np.cos(t), 140 + 25 * np.sin(t)])]
    _, (_, drawn) = _shapes(shark, "shark isnt scary at all without the fin on its back. add it")
    (part,) = drawn
    assert part.shape == "dorsal_fin"
    (fin,) = part.strokes
    assert fin[:, 1].min() < 105 and 60 < fin[:, 0].mean() < 196  # up off the back's middle
    head = [np.column_stack([128 + 40 * np.cos(t), 100 + 40 * np.sin(t)])]
    _, (_, drawn) = _shapes(head, "the panda has no ears?? give him his round ones")
    (part,) = drawn
    assert part.shape == "ears" and len(part.strokes) == 2
    for ear in part.strokes:  # half discs: as tall as half their width, not a pointed triangle
        assert 0.35 < np.ptp(ear[:, 1]) / np.ptp(ear[:, 0]) < 0.65

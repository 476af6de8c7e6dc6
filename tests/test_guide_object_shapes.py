"""Parts of everyday objects (``guide/object_shapes.py``): a die's pips, a padlock's shackle,
scissors' finger rings, a light bulb's screw base; and the auto guide drawing such a part
before the clip-art layout places the prompt's new objects."""

from __future__ import annotations

import numpy as np

from autosketch.guide.auto import AutoGuide
from autosketch.guide.config import AutoGuideConfig
from guide_scenes import scene_request
from test_guide_part_shapes import _shapes


def _ring(cx: float, cy: float, r: float) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, 60)
    return np.column_stack([cx + r * np.cos(t), cy + r * np.sin(t)])


# A die standing on a ground line (its front face x 70-170, y 100-200), its top and side faces.
DIE = [
    [[70, 200], [70, 100], [170, 100], [170, 200]],
    [[70, 100], [100, 70], [200, 70], [170, 100]],
    [[200, 70], [200, 170], [170, 200]],
    [[10, 200], [246, 200]],
]


def test_five_pips_go_on_the_dies_front_face_as_a_five():
    _, (_, drawn) = _shapes(DIE, "the front of the dice should have 5 dots on it")
    (part,) = drawn
    assert part.shape == "pips" and len(part.strokes) == 5
    centres = sorted((round(float(x)), round(float(y))) for x, y in (s.mean(axis=0) for s in part.strokes))
    assert all(70 < x < 170 and 100 < y < 200 for x, y in centres)  # the front face, not the top
    assert any(abs(x - 120) <= 6 and abs(y - 150) <= 6 for x, y in centres)  # one in the middle
    assert len({x for x, _ in centres}) == 3 and len({y for _, y in centres}) == 3  # and four corners


LOCK = [[[70, 120], [186, 120], [186, 220], [70, 220], [70, 120]], _ring(128, 160, 8)]


def test_a_padlocks_shackle_is_an_arch_on_its_top_drawn_once_when_named_twice():
    _, (_, drawn) = _shapes(LOCK, "the padlock has no shackle, can u add the loop on top")
    (part,) = drawn
    (arch,) = part.strokes
    assert part.shape == "arch"
    assert arch[:, 1].max() <= 122 and arch[:, 1].min() < 70  # standing on its top, rising
    assert abs(arch[0, 0] - arch[-1, 0]) > 40 and abs(arch[:, 0].mean() - 128) < 5  # two legs, centred


def test_scissors_rings_go_past_the_end_where_the_blades_cross():
    blades = [[[110, 130], [240, 90]], [[110, 140], [240, 180]], [[100, 128], [120, 142]]]
    _, (_, drawn) = _shapes(blades, "scissors with no handles?? add the finger holes")
    (part,) = drawn
    assert part.shape == "finger_rings" and len(part.strokes) == 2
    ys = sorted(s[:, 1].mean() for s in part.strokes)
    assert all(s[:, 0].max() < 115 for s in part.strokes)  # left of the crossing, not at the open tips
    assert ys[0] < 135 < ys[1]  # one either side of the middle


def test_a_bulbs_screw_base_hangs_under_its_neck_as_wide_as_it():
    t = np.linspace(0.25 * np.pi, 2.75 * np.pi, 80)
    glass = np.column_stack([128 + 50 * np.cos(t), 100 + 50 * np.sin(t)])  # open at the bottom
    neck = [[[110, 140], [110, 170]], [[146, 140], [146, 170]]]
    _, (plan, drawn) = _shapes([glass, *neck], "finish the light bulb, it needs the screw part at the botom")
    (part,) = drawn
    assert part.shape == "screw_base" and plan.items[0].belongs_to == "the light bulb"
    points = np.concatenate(part.strokes)
    assert points[:, 1].min() >= 168 and points[:, 1].max() < 230  # under the neck
    assert abs(points[:, 0].min() - 109) <= 3 and abs(points[:, 0].max() - 147) <= 3  # as wide as it


def test_the_auto_guide_draws_a_shaped_part_and_lays_out_a_new_object():
    request = scene_request(LOCK, "give the padlock its shackle and put a key next to it")
    result = AutoGuide(AutoGuideConfig()).generate(request)
    assert result.details["backend"] == "clipart"
    assert [s["shape"] for s in result.details["shapes"]] == ["arch"]
    assert [o["phrase"] for o in result.details["objects"]] == ["key"]  # no icon for the shackle
    sources = {i.what: i.source for i in result.plan.items}
    assert sources["shackle"].startswith("a drawn shape") and sources["key"].startswith("clip-art icon")
    new_ink = (result.image.mean(axis=-1) < 0.5) & ~request.input_mask
    assert new_ink[:118, 90:166].sum() > 50  # the shackle over the lock


def test_a_keys_teeth_hang_under_its_shaft_away_from_its_bow():
    key = [_ring(60, 128, 28), [[88, 122], [220, 122], [220, 134], [88, 134]]]
    _, (_, drawn) = _shapes(key, "this key has no teeth, it won't open anything")
    (part,) = drawn
    (bit,) = part.strokes
    assert part.shape == "key_teeth"
    assert bit[:, 0].min() > 140 and bit[:, 0].max() < 220  # at the shaft's far end, short of its tip
    assert bit[:, 1].min() >= 132 and 140 < bit[:, 1].max() < 160  # hanging under it
    assert len({round(float(y)) for y in bit[:, 1]}) >= 3  # notched: teeth of two lengths


def test_a_unicorns_horn_is_one_cone_leaning_forward_from_the_top_of_its_head():
    head = _ring(190, 70, 25)
    body = [[60, 120], [170, 120], [170, 160], [60, 160], [60, 120]]
    neck = [[150, 120], [175, 90]]
    _, (_, drawn) = _shapes([head, body, neck], "a unicorn without its horn is just a horse lol, add the horn")
    (part,) = drawn
    cone, *bands = part.strokes
    assert part.shape == "horn" and len(bands) == 3
    root, tip = (cone[0] + cone[-1]) / 2, cone[len(cone) // 2]
    assert abs(root[1] - 45) < 6 and root[0] > 190  # on the head's top, in front of its middle
    assert tip[1] < root[1] - 15 and tip[0] > root[0]  # rising, leaning forward (away from the body)


def test_a_camels_humps_stand_on_its_level_back_and_a_steeple_on_the_tower():
    body = [[60, 120], [180, 120], [180, 160], [60, 160], [60, 120]]
    neck_head = [[180, 120], [200, 70], [225, 70], [225, 85], [205, 85], [188, 130]]
    legs = [[[70, 160], [70, 220]], [[170, 160], [170, 220]]]
    _, (_, drawn) = _shapes([body, neck_head, *legs], "camel with no humps is just a weird horse. give it its 2 humps")
    (part,) = drawn
    (domes,) = part.strokes
    assert part.shape == "humps"
    assert domes[:, 0].min() >= 60 and domes[:, 0].max() <= 180  # on the back, not the neck
    assert domes[:, 1].max() <= 122 and domes[:, 1].min() < 105  # rising from it
    tower, nave = [[60, 90], [100, 90], [100, 220], [60, 220], [60, 90]], [[100, 140], [220, 140], [220, 220]]
    _, (_, drawn) = _shapes([tower, nave], "finish the church, the tower needs its steeple with a cross on top")
    spire, cross = (d for d in drawn)
    assert (spire.shape, cross.shape) == ("spire", "cross")
    (roof,) = spire.strokes
    assert roof[:, 0].min() >= 55 and roof[:, 0].max() <= 105 and roof[:, 1].min() < 60  # on the tower alone
    assert min(s[:, 1].min() for s in cross.strokes) < roof[:, 1].min() - 5  # the cross over its tip


def test_a_hook_hangs_from_the_free_end_of_the_line_the_drawing_hangs():
    jib = [[20, 40], [236, 40]]
    tower = [[50, 40], [50, 230]]
    cable = [[180, 40], [180, 120]]  # hangs from the jib, its end free
    _, (plan, drawn) = _shapes([jib, tower, cable, [[10, 230], [246, 230]]], "the crane needs a hook on its cable")
    (part,) = drawn
    assert part.shape == "hook"
    (j,) = part.strokes
    assert np.hypot(*(j[0] - (180, 120))) < 4  # from the cable's end
    assert j[:, 1].max() > 125 and j[:, 0].min() < 176  # down, and curled round to one side


def test_a_tap_stands_on_the_middle_of_the_basins_rim_and_bends_over_it():
    basin = [[60, 120], [196, 120], [180, 170], [76, 170], [60, 120]]
    _, (_, drawn) = _shapes([basin], "the sink needs a tap")
    (part,) = drawn
    assert part.shape == "tap"
    pipe = part.strokes[0]
    assert abs(pipe[0, 0] - 128) < 4 and abs(pipe[0, 1] - 120) < 4  # from the rim's middle
    assert pipe[:, 1].min() < 100 and pipe[-1, 0] > 135  # up, then over toward its spout


def test_a_fans_three_blades_turn_round_the_middle_of_its_guard():
    guard = [_ring(128, 110, 70), _ring(128, 110, 6), [[128, 180], [128, 230]]]
    _, (_, drawn) = _shapes(guard, "fan's got no blades haha. it needs 3")
    (part,) = drawn
    assert part.shape == "fan_blades" and len(part.strokes) == 3  # a fan's three
    for blade in part.strokes:
        reach = np.hypot(blade[:, 0] - 128, blade[:, 1] - 110)
        assert reach.min() < 12 and 40 < reach.max() < 70  # from the hub, inside the guard


def test_a_balances_two_pans_hang_from_its_beams_ends():
    beam, post = [[50, 60], [206, 60]], [[128, 60], [128, 220]]
    base = [[100, 220], [156, 220]]
    _, (_, drawn) = _shapes([beam, post, base], "scales r no good without both pans hanging off the beam, add them")
    (part,) = drawn
    assert part.shape == "pans"
    dishes = [s for s in part.strokes if np.ptp(s[:, 1]) < 40 and len(s) > 4]
    centres = sorted(float(d[:, 0].mean()) for d in dishes)
    assert len(centres) == 2 and abs(centres[0] - 50) < 8 and abs(centres[1] - 206) < 8  # under each end
    assert all(d[:, 1].min() > 80 for d in dishes)  # hanging below the beam


def test_a_pianos_keys_divide_its_keybed_white_and_black():
    case = [[[40, 60], [216, 60], [216, 200], [40, 200], [40, 60]]]
    keybed = [[[40, 120], [216, 120]], [[40, 140], [216, 140]]]  # a long flat space across the front
    _, (_, drawn) = _shapes([*case, *keybed], "can you add the keys to the piano? black and white ones")
    (part,) = drawn
    assert part.shape == "piano_keys" and len(part.strokes) > 8
    lines = np.concatenate(part.strokes)
    assert lines[:, 1].min() >= 118 and lines[:, 1].max() <= 142  # within the keybed
    blacks = [s for s in part.strokes if s[:, 1].max() < 132]
    assert len(blacks) >= 3 and all(s[:, 1].min() < 124 for s in blacks)  # short, from its top


def test_an_hourglasss_sand_lies_in_its_glass_level_thread_and_heap():
    t = np.linspace(0, 1, 40)
    wall = 30 * np.abs(np.cos(np.pi * t)) + 6  # the glass pinches to a neck at its middle
    glass = [np.column_stack([128 - wall, 40 + 160 * t]), np.column_stack([128 + wall, 40 + 160 * t]),
             [[92, 40], [164, 40]], [[92, 200], [164, 200]]]  # fmt: skip
    _, (plan, drawn) = _shapes(glass, "hourglass has no sand in it?? draw the sand runing through")
    assert [i.what for i in plan.items] == ["sand"]  # named twice, one thing
    (part,) = drawn
    assert part.shape == "sand" and len(part.strokes) == 3
    level, thread, heap = part.strokes
    assert level[:, 1].max() < 120 and level[:, 0].min() >= 92 and level[:, 0].max() <= 164  # up in the top bulb
    assert abs(thread[:, 0] - 128).max() < 2 and heap[:, 1].max() > 190  # through the neck, onto the bottom

"""Legs splayed out of a sprawler's body (``guide/leg_shapes.py``): a spider's, an ant's."""

from __future__ import annotations

import numpy as np
import pytest

from autosketch.guide.prompt import NEXT_TO, part_place
from test_guide_part_shapes import _shapes


def _ring(cx: float, cy: float, r: float) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, 60)
    return np.column_stack([cx + r * np.cos(t), cy + r * np.sin(t)])


# A spider hanging by its thread: a small head over a larger abdomen.
SPIDER = [[[128, 0], [128, 90]], _ring(128, 100, 12), _ring(128, 140, 26)]


@pytest.mark.parametrize("prompt, count", [("give the spider its legs", 8), ("draw all 8 legs on the spider please", 8),
                                           ("give the bug six legs", 6)])  # fmt: skip
def test_a_spiders_legs_leave_both_sides_of_its_body_bent_at_a_raised_knee(prompt, count):
    _, (_, drawn) = _shapes(SPIDER, prompt)
    (part,) = drawn
    assert part.shape == "legs" and len(part.strokes) == count
    left = [s for s in part.strokes if s[-1, 0] < 128]
    assert len(left) == count // 2  # half a side
    for leg in part.strokes:
        root, foot = leg[0], leg[-1]
        assert 95 < root[1] < 160 and abs(root[0] - 128) < 30  # out of the body, not the thread
        assert abs(foot[0] - 128) > abs(root[0] - 128) + 20  # reaching out sideways
        assert leg[:, 1].min() < (root[1] + foot[1]) / 2 - 10  # the knee raised
    feet = sorted(s[-1, 1] for s in left)
    assert feet[-1] - feet[0] > 30  # fanned, front to back: not one straight row


def test_an_ants_legs_leave_its_underside_when_it_is_seen_from_the_side():
    ant = [_ring(70, 140, 16), _ring(112, 140, 14), [[128, 140], [140, 120], [170, 115], [210, 125], [212, 150],
                                                    [170, 162], [135, 155], [128, 140]], [[0, 200], [256, 200]]]  # fmt: skip
    _, (_, drawn) = _shapes(ant, "give the ant its legs")
    (part,) = drawn
    assert len(part.strokes) == 6
    for leg in part.strokes:
        assert leg[0, 1] > 140 and leg[-1, 1] == pytest.approx(200, abs=3)  # from its underside to the ground
    leans = [leg[-1, 0] - leg[0, 0] for leg in sorted(part.strokes, key=lambda s: s[0, 0])]
    assert leans[0] < 0 < leans[-1]  # the front legs forward, the back ones back


def test_a_sprawlers_legs_go_beside_it():
    assert part_place("legs", "the spider") == NEXT_TO and part_place("legs", "the table") != NEXT_TO


def test_tentacles_hang_wavy_from_the_bodys_bottom_short_of_its_ground():
    t = np.linspace(np.pi, 2 * np.pi, 40)
    bell = [np.column_stack([128 + 50 * np.cos(t), 110 + 40 * np.sin(t)]), [[78, 110], [178, 110]]]
    floor = [[5, 240], [250, 240]]
    _, (_, drawn) = _shapes([*bell, floor], "my jellyfish needs 5 wiggly tentacles hanging down")
    (part,) = drawn
    assert part.shape == "tentacles" and len(part.strokes) == 5
    for tentacle in part.strokes:
        assert tentacle[0, 1] >= 105 and tentacle[:, 1].max() < 238  # from the bell, short of the floor
        assert np.ptp(tentacle[:, 0]) > 2  # it sways


def test_a_tripod_stands_three_legs_from_under_the_things_middle_to_its_ground():
    tube = [[[60, 120], [200, 80], [206, 100], [66, 140], [60, 120]]]
    ground = [[10, 230], [246, 230]]
    _, (_, drawn) = _shapes([*tube, ground], "telescope needs a tripod to stand on")
    (part,) = drawn
    assert part.shape == "tripod" and len(part.strokes) == 3
    tops = {tuple(np.round(s[0]).astype(int)) for s in part.strokes}
    assert len(tops) == 1  # one apex under the tube's middle
    feet = sorted(float(s[-1, 0]) for s in part.strokes)
    assert feet[0] < 110 < 150 < feet[-1] and max(s[-1, 1] for s in part.strokes) >= 226  # spread, on the ground

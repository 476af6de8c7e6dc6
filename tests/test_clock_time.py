"""The clock time a prompt names (``guide/clock_time.py``) and the hands that show it."""

from __future__ import annotations

import numpy as np
import pytest

from autosketch.guide.clock_time import DISPLAY_TIME, clock_time, hand_angles
from autosketch.guide.plan import plan_lines
from guide_scenes import scene_request
from test_guide_part_shapes import _shapes


@pytest.mark.parametrize(
    "prompt, time",
    [
        ("the clock has no hands. can you set it to ten past ten?", (10, 10)),
        ("add hands showing a quarter to five", (4, 45)),
        ("twenty-five past six", (6, 25)),
        ("twenty five past six", (6, 25)),
        ("give it hands at half past three", (3, 30)),
        ("make it six o'clock", (6, 0)),
        ("hands at noon", (12, 0)),
        ("set it to ten thirty", (10, 30)),
        ("set it to 3:45", (3, 45)),
        ("at 15:30", (3, 30)),
        ("at 4 pm", (4, 0)),
        ("ten to one", (12, 50)),
        ("five minutes past nine", (9, 5)),
        ("give the clock its hands", None),
        ("it has two hands and three numbers", None),
        ("give it to two kids", None),
    ],
)
def test_a_prompt_names_a_clock_time(prompt, time):
    assert clock_time(prompt) == time


def test_the_hands_point_at_the_hour_and_minute():
    hour, minute = np.degrees(hand_angles((3, 30)))
    assert minute == pytest.approx(180.0)  # down at the 6
    assert hour == pytest.approx(105.0)  # half-way from the 3 to the 4
    assert np.degrees(hand_angles((12, 0))) == pytest.approx((0.0, 0.0))


def _dial() -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, 80)
    return np.column_stack([128 + 80 * np.cos(t), 128 + 80 * np.sin(t)])


@pytest.mark.parametrize("prompt, time", [("add the hands, set it to half past three", (3, 30)),
                                          ("add the clock hands", DISPLAY_TIME)])  # fmt: skip
def test_a_clocks_hands_show_the_prompts_time(prompt, time):
    _, (plan, drawn) = _shapes([_dial()], prompt)
    (hands,) = [p for p in drawn if p.shape == "hands"]
    hour_hand, minute_hand = sorted(hands.strokes, key=lambda s: float(np.hypot(*(s[-1] - s[0]))))
    for stroke, angle in zip((hour_hand, minute_hand), hand_angles(time), strict=True):
        assert stroke[0] == pytest.approx((128, 128), abs=2)  # from the dial's centre
        dx, dy = stroke[-1] - stroke[0]
        assert np.arctan2(dx, -dy) % (2 * np.pi) == pytest.approx(angle, abs=0.05)
        assert 20 < np.hypot(dx, dy) < 70  # inside the rim (radius 80)


def test_the_plan_line_says_the_time():
    request = scene_request([_dial()], "the clock has no hands, set it to ten past ten")
    assert any("hands" in line and "at 10:10" in line for line in plan_lines(request.plan.as_dict()))

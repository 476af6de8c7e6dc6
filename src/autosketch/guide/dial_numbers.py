"""A clock's numbers and hands: digits drawn as pen strokes round the dial, each at its
hour, and two hands out from its centre at the prompt's time.

The dial is the largest space the drawing's ink encloses (``Outline.dial``), else the
drawing's box; an hour h sits at ``NUMBER_RING`` of the dial's radius from its centre,
h * 30 degrees clockwise from the top, ``DIGIT_HEIGHT`` of the radius tall. Unless the
prompt counts them ("twelve numbers"), the numbers are the four a quick drawing carries:
12, 3, 6 and 9. An hour whose spot on the dial holds ink is drawn already (a drawn "12")
and is left out. The hands show the time the prompt names (``PlanItem.time``, read by
``guide/clock_time.py``), else three o'clock (``clock_time.DISPLAY_TIME``).
"""

from __future__ import annotations

import numpy as np

from autosketch.guide.clock_time import DISPLAY_TIME, hand_angles
from autosketch.guide.plan import PlanItem
from autosketch.guide.shape_outline import Outline, line

# A digit's strokes in a unit box (x right, y down, 0 to 1), as a pen draws them.
DIGITS: dict[str, tuple[tuple[tuple[float, float], ...], ...]] = {
    "0": (tuple((0.5 + 0.45 * np.sin(t), 0.5 - 0.5 * np.cos(t)) for t in np.linspace(0, 2 * np.pi, 17)),),
    "1": (((0.25, 0.2), (0.55, 0.0), (0.55, 1.0)),),
    "2": (((0.1, 0.25), (0.3, 0.02), (0.7, 0.02), (0.9, 0.25), (0.85, 0.45), (0.1, 1.0), (0.9, 1.0)),),
    "3": (((0.1, 0.1), (0.5, 0.0), (0.85, 0.2), (0.45, 0.48), (0.9, 0.72), (0.5, 1.0), (0.1, 0.9)),),
    "4": (((0.7, 1.0), (0.7, 0.0), (0.05, 0.7), (0.95, 0.7)),),
    "5": (((0.9, 0.0), (0.15, 0.0), (0.1, 0.45), (0.6, 0.4), (0.9, 0.7), (0.6, 1.0), (0.1, 0.9)),),
    "6": (
        (
            (0.8, 0.05),
            (0.4, 0.1),
            (0.1, 0.6),
            (0.2, 0.95),
            (0.6, 1.0),
            (0.9, 0.75),
            (0.7, 0.5),
            (0.3, 0.5),
            (0.12, 0.65),
        ),
    ),  # fmt: skip
    "7": (((0.05, 0.0), (0.95, 0.0), (0.35, 1.0)),),
    "8": (
        (
            (0.5, 0.5),
            (0.15, 0.25),
            (0.5, 0.0),
            (0.85, 0.25),
            (0.5, 0.5),
            (0.1, 0.75),
            (0.5, 1.0),
            (0.9, 0.75),
            (0.5, 0.5),
        ),
    ),  # fmt: skip
    "9": (
        (
            (0.2, 0.95),
            (0.6, 0.9),
            (0.9, 0.4),
            (0.8, 0.05),
            (0.4, 0.0),
            (0.1, 0.25),
            (0.3, 0.5),
            (0.7, 0.5),
            (0.88, 0.35),
        ),
    ),  # fmt: skip
}
# A digit is this share of the dial's radius tall, and as wide as half its height (two
# digits side by side for 10 to 12): the numbers on a drawn clock stay clear of its hands.
DIGIT_HEIGHT = 0.22
DIGIT_ASPECT = 0.55
# The numbers' centres lie on this share of the dial's radius: inside the rim, by more
# than a digit's half height.
NUMBER_RING = 0.75
# The hours a quick drawing of a clock numbers.
QUARTERS = (12, 3, 6, 9)
# The hands' lengths as shares of the dial's radius: the minute hand stops a quarter of a
# digit short of the numbers' inner edge (NUMBER_RING less half a digit's height), the hour
# hand two thirds as long, as clocks draw them.
MINUTE_HAND = NUMBER_RING - DIGIT_HEIGHT * 0.75
HOUR_HAND = MINUTE_HAND * 2 / 3


def hands(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A clock's two hands out from its dial's centre (``Outline.dial``) at the time the
    prompt names (``item.time``), else at ``DISPLAY_TIME``."""
    b = o.dial().box
    cx, cy, radius = (b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, min(b.width, b.height) / 2
    hour, minute = hand_angles(item.time or DISPLAY_TIME)
    return [line((cx, cy), (cx + length * radius * np.sin(angle), cy - length * radius * np.cos(angle)))
            for angle, length in ((hour, HOUR_HAND), (minute, MINUTE_HAND))]  # fmt: skip


def numbers(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.dial().box
    cx, cy = (b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2
    radius = min(b.width, b.height) / 2
    hours = range(1, 13) if item.count is not None and item.count >= 12 else QUARTERS
    tall = DIGIT_HEIGHT * radius
    strokes = []
    for hour in hours:
        angle = np.deg2rad(30.0 * hour)
        x, y = cx + NUMBER_RING * radius * np.sin(angle), cy - NUMBER_RING * radius * np.cos(angle)
        text = str(hour)
        wide = DIGIT_ASPECT * tall
        left = x - wide * len(text) / 2
        glyphs = [
            np.asarray(stroke, dtype=np.float64) * [wide * 0.9, tall] + [left + k * wide, y - tall / 2]
            for k, digit in enumerate(text)
            for stroke in DIGITS[digit]
        ]
        if not _inked(o, x, y, wide * len(text), tall):
            strokes.extend(glyphs)
    return strokes


def _inked(o: Outline, x: float, y: float, wide: float, tall: float) -> bool:
    """Whether the spot (a box ``wide`` x ``tall`` centred on x, y) holds the drawing's ink."""
    h, w = o.ink.shape
    x0, x1 = int(max(x - wide / 2, 0)), int(min(x + wide / 2 + 1, w))
    y0, y1 = int(max(y - tall / 2, 0)), int(min(y + tall / 2 + 1, h))
    return bool(x1 > x0 and y1 > y0 and o.ink[y0:y1, x0:x1].any())

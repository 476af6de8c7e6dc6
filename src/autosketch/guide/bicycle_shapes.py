"""A bicycle's frame and handlebars, laid between the two wheels a drawing holds.

The wheels are the drawn rings (``drawn_wheels``), else the drawing's two largest pieces
of ink when they are round blobs of about one size side by side (a doodled wheel is
rarely a true circle). With the rear hub R, the front hub F (the right wheel, unless
only the left one has ink above it: a drawn fork), their distance d along the ground and
the wheels' radius r, the frame is the classic diamond, every point a share of d or r:

- the bottom bracket (the pedals' axle) ``BRACKET_AT`` of the way from R to F, a little
  below the hubs;
- the seat ``SEAT_AT`` of the way, and the head tube's top ``HEAD_AT``, both ``TUBE_RISE``
  r above the hubs;
- the rear triangle R-seat-bracket, the front triangle seat-head-bracket and the fork
  from the head down to F.

The handlebars rise from the head (the highest ink over the front wheel when a frame is
drawn, else the frame's head) and sweep back a third of r.
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import find_objects, label

from autosketch.guide.drawn_wheels import drawn_wheels
from autosketch.guide.shape_outline import Outline, line

# Along the ground from the rear hub to the front one (shares of d): the bottom bracket a
# little behind the middle, the seat behind it, the head tube's top near the front wheel.
BRACKET_AT, SEAT_AT, HEAD_AT = 0.45, 0.35, 0.82
# The seat and the head stand this many wheel radii above the hubs (a frame's tubes reach
# about the wheels' tops), the bracket a tenth of a radius below them.
TUBE_RISE, BRACKET_DROP = 1.1, 0.1
# The handlebars' stem rises this share of r; the bars sweep back a third of r.
STEM_RISE, BAR_SWEEP = 0.35, 1 / 3
# Two pieces of ink are a pair of wheels when each is about round (its box's sides within
# this ratio) and about as big as the other (their larger sides within it): a doodled
# wheel wobbles, but a wheel is no long box.
ROUND_RATIO = 1.6


Wheel = tuple[float, float, float]  # hub x, hub y, radius (pixels)


def wheel_pair(o: Outline) -> tuple[Wheel, Wheel] | None:
    """(rear, front) wheels of the drawing, None when it holds no pair."""
    rings = _distinct(drawn_wheels(o), o.line_width)
    pair = rings[:2] if len(rings) >= 2 else _round_blobs(o)
    if pair is None or len(pair) < 2:
        return None
    left, right = sorted(pair[:2])
    # The front wheel is the right one, unless only the left has ink above it (a fork).
    rear, front = (right, left) if _ink_above(o, left) and not _ink_above(o, right) else (left, right)
    return rear, front


def frame(o: Outline) -> list[np.ndarray]:
    """The diamond frame between the drawing's wheels (none without a pair)."""
    pair = wheel_pair(o)
    if pair is None:
        return []
    rear, front = pair
    points = _frame_points(rear, front)
    r_hub, seat, bracket, head, f_hub = (points[k] for k in ("rear", "seat", "bracket", "head", "front"))
    return [line(r_hub, seat, bracket, r_hub), line(seat, head, bracket), line(head, f_hub)]


def handlebars(o: Outline) -> list[np.ndarray]:
    """Handlebars over the front wheel: a stem up from the head and bars swept back."""
    pair = wheel_pair(o)
    if pair is None:
        return []
    rear, front = pair
    head = _drawn_head(o, rear, front) or _frame_points(rear, front)["head"]
    r = (rear[2] + front[2]) / 2
    back = 1.0 if rear[0] > front[0] else -1.0
    top = (head[0], head[1] - STEM_RISE * r)
    bar = (head[0] + back * BAR_SWEEP * r, top[1] - BAR_SWEEP * r / 3)
    return [line(head, top, bar)]


def _frame_points(rear: Wheel, front: Wheel) -> dict[str, tuple[float, float]]:
    """The frame's joints (pixels): the hubs, the bracket, the seat and the head."""
    r = (rear[2] + front[2]) / 2
    hub_y = (rear[1] + front[1]) / 2

    def along(share: float, rise: float) -> tuple[float, float]:
        return rear[0] + share * (front[0] - rear[0]), hub_y - rise * r

    return {
        "rear": (rear[0], rear[1]),
        "front": (front[0], front[1]),
        "bracket": along(BRACKET_AT, -BRACKET_DROP),
        "seat": along(SEAT_AT, TUBE_RISE),
        "head": along(HEAD_AT, TUBE_RISE),
    }


def _drawn_head(o: Outline, rear: Wheel, front: Wheel) -> tuple[float, float] | None:
    """The top of a drawn frame's front: the highest ink above the front wheel, between its
    hub and the middle of the frame; None when nothing is drawn above the wheel."""
    x, y, r = front
    lo, hi = sorted((x, (x + rear[0]) / 2))
    band = o.ink[: int(max(y - r - o.line_width, 0)), int(max(lo, 0)) : int(np.ceil(hi)) + 1]
    rows, cols = np.nonzero(band)
    if not rows.size:
        return None
    k = int(np.argmin(rows))
    return float(cols[k] + int(max(lo, 0))), float(rows[k])


def _ink_above(o: Outline, wheel: Wheel) -> bool:
    """Whether ink lies over the wheel's columns above its top (a fork, handlebars)."""
    x, y, r = wheel
    top = int(max(y - r - 2 * o.line_width, 0))
    return bool(o.ink[:top, int(max(x - r, 0)) : int(np.ceil(x + r)) + 1].any())


def _distinct(rings: list[Wheel], line_width: float) -> list[Wheel]:
    """The rings, each kept only when its hub is a wheel's radius or more from those kept."""
    kept: list[Wheel] = []
    for ring in rings:
        if all(np.hypot(ring[0] - k[0], ring[1] - k[1]) >= max(k[2], line_width) for k in kept):
            kept.append(ring)
    return kept


def _round_blobs(o: Outline) -> list[Wheel] | None:
    """The drawing's two largest pieces of ink as wheels (box centre, half its mean side)
    when both are round and of a size, side by side; else None."""
    pieces, count = label(o.ink, structure=np.ones((3, 3), dtype=bool))
    if count < 2:
        return None
    boxes = sorted(
        ((s[1].stop - s[1].start, s[0].stop - s[0].start, s) for s in find_objects(pieces) if s is not None),
        key=lambda b: -b[0] * b[1],
    )[:2]
    wheels = []
    for width, height, s in boxes:
        if max(width, height) > ROUND_RATIO * min(width, height):
            return None
        wheels.append(((s[1].start + s[1].stop) / 2, (s[0].start + s[0].stop) / 2, (width + height) / 4))
    (xa, _, ra), (xb, _, rb) = wheels
    if max(ra, rb) > ROUND_RATIO * min(ra, rb) or abs(xa - xb) < ra + rb:
        return None
    return wheels

"""Parts laid on a drawn frame of straight lines: a ladder's rungs between its two rails, a
sofa's armrests at its two ends, a tool's head across the top of its handle.

The straight lines are found as a person sees them: the long straight segments of the
ink's centre line (a probabilistic Hough transform of its skeleton, ``straight_lines``).

- ``rungs``: bars between the two rails, the longest pair of near-upright lines
  (``RAIL_LEAN`` off vertical at most) that run side by side over most of their length
  (``RAIL_OVERLAP``) no further apart than their length; spaced ``RUNG_SPACING`` of the
  rails' distance apart (a climber's step is about a ladder's width), or as many as the
  prompt counts, none nearer an end than half a spacing. With no such pair, across the
  drawing's box between its ink's leftmost and rightmost column in each rung's row;
- ``armrests``: a rounded block at each end of B (or the side the prompt names, or the
  roomier side for one), ``ARMREST_WIDTH`` of B wide, a third of it over the end, from
  ``ARMREST_TOP`` of B's height down to the lowest ink at that end (the seat's bottom, not
  the legs inset under it);
- ``tool_head``: a block across the top end of the handle (the longest near-upright
  straight line, else the drawing's most elongated piece), ``HEAD_LENGTH`` of the handle
  long across it and ``HEAD_DEPTH`` of it deep along it;
- ``shade``: a lamp's shade over the top of its stem (found as a handle is), a trapezoid
  ``SHADE_DEPTH`` of the stem deep and ``SHADE_WIDTH`` of it wide at its rim (half that at its
  top), the stem's top ``SHADE_OVER`` of its depth up inside it (the bulb in the shade);
- ``bristles``: a broom's, up to ``BRISTLES`` lines fanned ``BRISTLE_FAN`` either side of
  the handle (found as for a tool's head) out of its lower end, ``BRISTLE_LENGTH`` of it
  long, their ends ``BRISTLE_GAP_WIDTHS`` line widths apart or more, bound by a line across;
- ``rocker``: a rocking chair's runner, one curve under the main piece from
  ``ROCKER_OVERHANG`` of its width past either side, through the bottom of its legs in the
  middle and rising ``ROCKER_RISE`` of its width at the ends;
- ``ladder``: a fire engine's, lying on its lower roof (from the end of the top away from
  the cab to where the cab rises) over ``LADDER_SPAN`` of its length at most: two rails ``LADDER_HEIGHT`` of that apart,
  rungs as far apart as the rails, on two short posts.
"""

from __future__ import annotations

import numpy as np
from skimage.morphology import skeletonize
from skimage.transform import probabilistic_hough_line

from autosketch.guide.freespace import pieces
from autosketch.guide.plan import PlanItem
from autosketch.guide.shape_outline import Outline, arc, line, quadratic

# A rail leans at most this far off upright (radians): a ladder stood against a wall.
RAIL_LEAN = np.radians(30.0)
# Two rails run side by side over at least this share of the shorter one's height.
RAIL_OVERLAP = 0.6
# A rail is at least this share of the drawing's height long: no window frame's edge.
RAIL_SHARE = 0.4
# Rungs are this share of the rails' distance apart: a climber's step is about a ladder's width.
RUNG_SPACING = 0.8
# A straight segment of the centre line is at least this many line widths long, with gaps
# of at most this many bridged (a techpen's crossing overshoots, a sketchy line's breaks).
SEGMENT_WIDTHS = 6.0
SEGMENT_GAP_WIDTHS = 2.0
# An armrest is this share of B's width wide and starts this share of B's height down from
# its top (an armrest is lower than the back it stands beside).
ARMREST_WIDTH = 0.12
ARMREST_TOP = 0.35
# A hammer's head is about 0.6 of its handle long across and a fifth of it deep.
HEAD_LENGTH = 0.6
HEAD_DEPTH = 0.2
# A lamp's shade: about half as deep as its stem is long and nearly as wide at its rim, with
# the stem's top two thirds of the way up inside it.
SHADE_DEPTH = 0.45
SHADE_WIDTH = 0.8
SHADE_OVER = 2 / 3
# A handle is at least this many times as long as it is thick (a hammer's is about eight),
# stands at most this far off upright (radians) when drawn as a straight line, and its two
# edges' tops lie within this many line widths of each other (a handle drawn as a bar).
HANDLE_ELONGATION = 5.0
# A broom's head: up to seven bristles fanned 30 degrees either side of the handle, a third
# of its length long (a broom's head is about a third of its handle), their ends at least
# this many line widths apart (a line and two of paper: thick lines draw fewer).
BRISTLES = 7
BRISTLE_FAN = np.radians(30.0)
BRISTLE_LENGTH = 0.35
BRISTLE_GAP_WIDTHS = 3.0
# A rocker runs a sixth of the chair's width past each side and rises an eighth of it there.
ROCKER_OVERHANG = 1 / 6
ROCKER_RISE = 1 / 8
# A fire engine's ladder covers three quarters of its length, its rails a twentieth of
# that apart, on posts two line widths tall.
LADDER_SPAN = 0.75
LADDER_HEIGHT = 0.05
LADDER_POSTS_WIDTHS = 2.0
HANDLE_LEAN = np.radians(45.0)
HANDLE_EDGES_WIDTHS = 12.0


def straight_lines(o: Outline, seed: int = 0) -> list[tuple[np.ndarray, np.ndarray]]:
    """The long straight segments of the ink's centre line: [(start, end)] (2,) pixels each
    (x, y), start the upper end; fixed by ``seed`` (the transform samples pixels)."""
    skeleton = skeletonize(o.ink)
    length = max(int(SEGMENT_WIDTHS * o.line_width), 4)
    found = probabilistic_hough_line(
        skeleton, threshold=max(length // 2, 2), line_length=length,
        line_gap=max(int(SEGMENT_GAP_WIDTHS * o.line_width), 2), rng=seed,
    )  # fmt: skip
    lines = []
    for (x0, y0), (x1, y1) in found:
        a, z = np.array([x0, y0], float), np.array([x1, y1], float)
        lines.append((a, z) if y0 <= y1 else (z, a))
    return lines


def extended(a: np.ndarray, z: np.ndarray, o: Outline) -> tuple[np.ndarray, np.ndarray]:
    """Segment a-z run on along its own direction at both ends while the ink goes on
    (gaps up to ``SEGMENT_GAP_WIDTHS`` line widths bridged): the transform splits a long
    line drawn with a wobble into pieces."""
    h, w = o.ink.shape
    direction = (z - a) / max(float(np.hypot(*(z - a))), 1e-6)
    step, reach = max(o.line_width / 2, 0.5), int(np.ceil(o.line_width))
    misses = int(np.ceil(SEGMENT_GAP_WIDTHS * o.line_width / step))

    def run(end: np.ndarray, sign: float) -> np.ndarray:
        last, missed, point = end, 0, end.copy()
        while missed <= misses:
            point = point + sign * step * direction
            x, y = int(round(point[0])), int(round(point[1]))
            if not (0 <= x < w and 0 <= y < h):
                break
            if o.ink[max(y - reach, 0) : y + reach + 1, max(x - reach, 0) : x + reach + 1].any():
                last, missed = point, 0
            else:
                missed += 1
        return last

    return run(a, -1.0), run(z, 1.0)


def _rails(o: Outline) -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]] | None:
    """The two rails (left, right): the longest pair of near-upright segments side by side
    (module docstring), None when the drawing has none."""
    upright = []
    for a, z in straight_lines(o):
        dx, dy = z - a
        if abs(np.arctan2(abs(dx), dy)) <= RAIL_LEAN:
            a, z = extended(a, z, o)
            if z[1] - a[1] >= RAIL_SHARE * o.box.height:
                upright.append((a, z))
    best, best_score = None, 0.0
    for i, (a1, z1) in enumerate(upright):
        for a2, z2 in upright[i + 1 :]:
            top, bottom = max(a1[1], a2[1]), min(z1[1], z2[1])
            shorter = min(z1[1] - a1[1], z2[1] - a2[1])
            if bottom - top < RAIL_OVERLAP * shorter:
                continue
            middle = (top + bottom) / 2
            apart = abs(_x_at(a1, z1, middle) - _x_at(a2, z2, middle))
            if not 2 * o.line_width < apart <= shorter:
                continue
            score = bottom - top
            if score > best_score:
                left_first = _x_at(a1, z1, middle) < _x_at(a2, z2, middle)
                best, best_score = ((a1, z1), (a2, z2)) if left_first else ((a2, z2), (a1, z1)), score
    return best


def _x_at(a: np.ndarray, z: np.ndarray, y: float) -> float:
    """The column of segment a-z at row ``y`` (extended past its ends)."""
    if abs(z[1] - a[1]) < 1e-6:
        return float((a[0] + z[0]) / 2)
    return float(a[0] + (z[0] - a[0]) * (y - a[1]) / (z[1] - a[1]))


def rungs(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    rails = _rails(o)
    if rails is None:  # across the drawing's ink, row by row
        b = o.box
        top, bottom = b.y0, b.y1
        spacing = RUNG_SPACING * b.width
    else:
        (a1, z1), (a2, z2) = rails
        top, bottom = max(a1[1], a2[1]), min(z1[1], z2[1])
        middle = (top + bottom) / 2
        spacing = RUNG_SPACING * abs(_x_at(a2, z2, middle) - _x_at(a1, z1, middle))
    count = n if item.count is not None else max(int((bottom - top) // max(spacing, o.line_width)), 1)
    rows = top + (bottom - top) * (np.arange(count) + 0.5) / count
    bars = []
    for y in rows:
        if rails is None:
            cols = np.flatnonzero(o.ink[int(y)])
            if cols.size < 2:
                continue
            left, right = float(cols[0]), float(cols[-1] + 1)
        else:
            left, right = _x_at(*rails[0], y), _x_at(*rails[1], y)
        bars.append(line((left, y), (right, y)))
    return bars


def _end_sides(o: Outline, n: int, item: PlanItem) -> list[int]:
    """The ends an armrest goes on: both for two or more, else the side named, else the
    side with more room on the canvas."""
    words = set(item.what.split())
    if n >= 2 or not words & {"left", "right"} and n != 1:
        return [-1, 1]
    if "left" in words:
        return [-1]
    if "right" in words:
        return [1]
    b = o.box
    return [1 if o.ink.shape[1] - b.x1 >= b.x0 else -1]


def armrests(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    width = ARMREST_WIDTH * b.width
    top = b.y0 + ARMREST_TOP * b.height
    blocks = []
    for sign in _end_sides(o, n, item):
        end = b.x1 if sign > 0 else b.x0
        inner, outer = end - sign * width / 3, end + sign * 2 * width / 3
        bottom = max(o.lowest_at(end - sign * o.line_width), top + b.height / 4)
        r = width / 2
        cx = (inner + outer) / 2
        cap = arc((cx, top + r), (r, r), np.pi, 2 * np.pi, o.step)  # over the top, left to right
        left, right = min(inner, outer), max(inner, outer)
        blocks.append(np.concatenate([line((left, bottom), (left, top + r)), cap,
                                      line((right, top + r), (right, bottom), (left, bottom))]))  # fmt: skip
    return blocks


def _handle_axis(o: Outline) -> tuple[np.ndarray, np.ndarray, float]:
    """The top end of the drawing's handle or stem, its direction up it (unit (2,)) and its
    length, pixels. The handle is the longest straight line at most ``HANDLE_LEAN`` off
    upright, one whose top is in B's top third first (a lamp's stem, not the table's leg
    under it); its top end is the middle of its own and of the tops of the lines beside it
    (within ``HANDLE_EDGES_WIDTHS`` line widths: a handle's other edge). Without such a
    line, the piece of ink longest along its own axis (counted in full when at least
    ``HANDLE_ELONGATION`` times as long as thick, else by that share)."""
    upright = []
    for a, z in straight_lines(o):
        dx, dy = z - a
        if abs(np.arctan2(abs(dx), dy)) <= HANDLE_LEAN:
            upright.append(extended(a, z, o))
    if upright:
        # The handle's top is free, high on the drawing (a table's legs stand under its top).
        high = o.box.y0 + o.box.height / 3
        a, z = max(upright, key=lambda seg: (bool(seg[0][1] <= high), float(np.hypot(*(seg[1] - seg[0])))))
        along = (a - z) / max(float(np.hypot(*(a - z))), 1e-6)
        beside = [top for top, _ in upright if np.hypot(*(top - a)) <= HANDLE_EDGES_WIDTHS * o.line_width]
        return np.mean([a, *beside], axis=0), along, float(np.hypot(*(a - z)))
    labels, boxes = pieces(o.ink, o.join_radius)
    best: tuple[float, np.ndarray, np.ndarray, float] | None = None
    for k in range(len(boxes)):
        ys, xs = np.nonzero((labels == k + 1) & o.ink)
        points = np.stack([xs, ys], axis=1).astype(float)
        centre = points.mean(axis=0)
        _, spread, axes = np.linalg.svd(points - centre, full_matrices=False)
        along = axes[0] if axes[0][1] < 0 else -axes[0]  # pointing up
        reach = (points - centre) @ along
        length = float(reach.max() - reach.min())
        thick = spread[1] if spread.size > 1 else 0.0
        score = length * min(spread[0] / max(thick, 1e-6) / HANDLE_ELONGATION, 1.0)
        if best is None or score > best[0]:
            best = (score, centre + along * reach.max(), along, length)
    assert best is not None  # an outline has ink
    return best[1], best[2], best[3]


def tool_head(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    tip, along, length = _handle_axis(o)
    across = np.array([-along[1], along[0]])
    half, depth = HEAD_LENGTH * length / 2, HEAD_DEPTH * length
    corners = [tip - across * half, tip + across * half, tip + across * half + along * depth,
               tip - across * half + along * depth, tip - across * half]  # fmt: skip
    return [line(*[tuple(c) for c in corners])]


def shade(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    tip, along, length = _handle_axis(o)
    across = np.array([-along[1], along[0]])
    depth, rim = SHADE_DEPTH * length, SHADE_WIDTH * length / 2
    bottom = tip - along * depth * SHADE_OVER
    top = bottom + along * depth
    corners = [bottom - across * rim, top - across * rim / 2, top + across * rim / 2, bottom + across * rim,
               bottom - across * rim]  # fmt: skip
    return [line(*[tuple(c) for c in corners])]


def bristles(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    tip, along, length = _handle_axis(o)
    root = tip - along * length  # the handle's lower end
    reach = BRISTLE_LENGTH * length
    fits = int(2 * reach * np.sin(BRISTLE_FAN) / (BRISTLE_GAP_WIDTHS * o.line_width)) + 1
    count = n if item.count is not None else max(3, min(BRISTLES, fits))
    ends = []
    for angle in np.linspace(-BRISTLE_FAN, BRISTLE_FAN, count):
        c, s = np.cos(angle), np.sin(angle)
        down = -np.array([c * along[0] - s * along[1], s * along[0] + c * along[1]])
        ends.append(root + reach * down)
    across = np.array([-along[1], along[0]])
    half = reach * np.tan(BRISTLE_FAN) / 2
    binding = line(tuple(root - across * half - along * reach / 4), tuple(root + across * half - along * reach / 4))
    return [binding, *[line(tuple(root), tuple(end)) for end in ends]]


def rocker(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.main_piece().box
    over, rise = ROCKER_OVERHANG * b.width, ROCKER_RISE * b.width
    # a quadratic's middle lies halfway between its control point and its ends' middle
    return [quadratic((b.x0 - over, b.y1 - rise), ((b.x0 + b.x1) / 2, b.y1 + rise), (b.x1 + over, b.y1 - rise), o.step)]


def ladder(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    columns = np.arange(int(b.x0), int(np.ceil(b.x1)))
    tops = np.array([o.highest_at(float(x)) for x in columns])
    inked = tops < b.y0 + b.height / 2  # the vehicle's columns, not a ground line's beside it
    columns, tops = columns[inked], tops[inked]
    quarter = max(len(columns) // 4, 1)
    if np.median(tops[-quarter:]) > np.median(tops[:quarter]):  # rows grow down: the right end's roof is lower
        columns, tops = columns[::-1], tops[::-1]
    eighth = max(len(columns) // 8, 1)
    roof = float(np.median(tops[:eighth]))  # the roof's height at its lower end
    higher = np.flatnonzero(tops[eighth:] < roof - LADDER_POSTS_WIDTHS * o.line_width)  # where the cab rises
    roof_length = eighth + (higher[0] if higher.size else len(columns)) - 2 * o.line_width
    span = min(LADDER_SPAN * len(columns), max(float(roof_length), 0.0))
    start = float(columns[0]) + (2 * o.line_width if columns[-1] > columns[0] else -2 * o.line_width - span)
    low = roof - LADDER_POSTS_WIDTHS * o.line_width
    high = low - LADDER_HEIGHT * span
    gap = low - high
    rungs = [line((x, low), (x, high)) for x in np.arange(start + gap / 2, start + span, gap)]
    posts = [line((x, roof), (x, low)) for x in (start + 0.2 * span, start + 0.8 * span)]
    return [line((start, low), (start + span, low)), line((start, high), (start + span, high)), *rungs, *posts]

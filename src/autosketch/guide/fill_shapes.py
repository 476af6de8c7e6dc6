"""Shapes that fill what the drawing encloses: spots (a ladybug's, a cookie's chips, a
pizza's toppings), stripes (a zebra's, a tiger's) and bars (a cage's).

They go in the spaces the ink encloses that are at least ``HEAD_SHARE`` of the drawing's
box (a body, a cookie, both halves of a shell; not an eye), kept ``CLEAR_WIDTHS`` line
widths off its ink; with none enclosed, in the drawing's box.

- ``spots``: ``SPOTS`` small rings (or as many as the prompt counts) spread over the
  space, each as far from the others as the space allows (farthest-point order from the
  spot nearest its middle), ``SPOT_SHARE`` of the space's smaller side across;
- ``stripes``: ``STRIPES`` lines (or as many as counted) across the space's long
  direction, evenly spread along it, each spanning the space where it crosses;
- ``bars``: a cage's or a window's bars, upright lines across the drawing's middle three
  quarters (B's width, inset an eighth each side) every ``BAR_GAP_WIDTHS`` line widths at
  most ``BARS`` apart (or as many as counted), each from the lowest ink of B's top
  ``BAR_TOP`` (a cage's dome, a window's frame) down to the highest ink of its bottom
  ``BAR_TOP`` (its tray, the sill), a line width into each;
- ``mesh``: a racket's strings, lines both ways across the largest space it encloses (its
  head), ``MESH_GAP_WIDTHS`` line widths apart;
- ``strings_along``: an instrument's strings, ``STRINGS`` lines (or as many as counted)
  down its length from below its head (its top ``STRINGS_FROM``) to above its tail piece
  (``STRINGS_TO``), ``STRING_GAP_WIDTHS`` line widths apart round its neck (the median
  column of the ink in B's top third: not the notes drawn beside it).
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import binary_fill_holes, label

from autosketch.guide.freespace import Box, dilate, ink_bbox
from autosketch.guide.plan import PlanItem
from autosketch.guide.shape_outline import HEAD_SHARE, Outline, arc, runs, spread

# The spots and stripes a quick drawing carries, unless the prompt counts them.
SPOTS = 5
STRIPES = 4
# A spot is this share of the space's smaller side across, at least three line widths (a
# smaller ring closes into a dot).
SPOT_SHARE = 0.12
SPOT_MIN_WIDTHS = 3.0
# Spots and stripes keep this many line widths off the drawing's ink.
CLEAR_WIDTHS = 1.5
# A racket's strings are four line widths apart (a line and three of paper between).
MESH_GAP_WIDTHS = 4.0
# An instrument's four strings run from a sixth below its top to an eighth above its
# bottom, two and a half line widths apart (they read as strings, not one thick line).
STRINGS = 4
STRINGS_FROM = 1 / 6
STRINGS_TO = 7 / 8
STRING_GAP_WIDTHS = 2.5
# A cage's bars: as many as fit ``BAR_GAP_WIDTHS`` line widths apart, at most ``BARS`` (a
# quick drawing's cage shows about nine); they hang from the lowest ink in B's top
# ``BAR_TOP`` and stand on the highest in its bottom ``BAR_TOP`` (a dome over, a tray under).
BARS = 9
BAR_GAP_WIDTHS = 3.0
BAR_TOP = 0.45
# Spots are tried on a grid at most this many places across the space.
PLACES_PER_SIDE = 64


def bars(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    a, z = b.x0 + b.width / 8, b.x1 - b.width / 8
    fit = max(int((z - a) // (BAR_GAP_WIDTHS * o.line_width)), 1)
    count = n if item.count is not None else min(BARS, fit)
    top_rows = int(b.y0), int(b.y0 + BAR_TOP * b.height)
    low_rows = int(np.ceil(b.y1 - BAR_TOP * b.height)), int(np.ceil(b.y1))
    lines = []
    for x in spread(a, z, count):
        col = o.ink[:, int(np.clip(x, 0, o.ink.shape[1] - 1))]
        over = np.flatnonzero(col[top_rows[0] : top_rows[1]])
        under = np.flatnonzero(col[low_rows[0] : low_rows[1]])
        start = top_rows[0] + over[-1] + 1 - o.line_width if over.size else b.y0
        end = low_rows[0] + under[0] + o.line_width if under.size else b.y1
        lines.append(np.array([[x, start], [x, end]]))
    return lines


def _room(o: Outline) -> np.ndarray:
    """(H, W) bool: the spaces the ink encloses that are a body's, not an eye's (each at
    least ``HEAD_SHARE`` of B: both halves of a ladybug's shell), else all of B."""
    b = o.box
    holes, count = label(binary_fill_holes(o.ink) & ~o.ink)
    sizes = np.bincount(holes.ravel(), minlength=count + 1)
    large = np.flatnonzero(sizes >= HEAD_SHARE * b.width * b.height)
    room = np.isin(holes, large[large > 0])
    if not room.any():
        room = np.zeros_like(o.ink)
        room[int(max(b.y0, 0)) : int(np.ceil(b.y1)), int(max(b.x0, 0)) : int(np.ceil(b.x1))] = True
    return room


def _clear_of_ink(room: np.ndarray, o: Outline, clear: float) -> np.ndarray:
    """``room`` at least ``clear`` pixels off the ink."""
    return room & ~dilate(o.ink, int(np.ceil(clear)))


def _room_box(room: np.ndarray, o: Outline) -> Box:
    found = ink_bbox(room)
    return found if found is not None else o.box


def spots(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    spaces = _room(o)
    b = _room_box(spaces & ~o.ink, o)
    radius = max(SPOT_SHARE * min(b.width, b.height), SPOT_MIN_WIDTHS * o.line_width) / 2
    room = _clear_of_ink(spaces, o, radius + CLEAR_WIDTHS * o.line_width)
    step = max(1, int(max(b.width, b.height) // PLACES_PER_SIDE))
    ys, xs = np.nonzero(room[::step, ::step])
    if not len(xs):
        return []
    places = np.stack([xs, ys], axis=1).astype(np.float64) * step + 0.5
    count = n if item.count is not None else SPOTS
    middle = places.mean(axis=0)
    chosen = [int(np.argmin(np.hypot(*(places - middle).T)))]
    nearest = np.hypot(*(places - places[chosen[0]]).T)
    while len(chosen) < count:
        k = int(np.argmax(nearest))
        if nearest[k] < 2 * radius + o.line_width:  # no room for another clear of the rest
            break
        chosen.append(k)
        nearest = np.minimum(nearest, np.hypot(*(places - places[k]).T))
    return [arc(tuple(places[k]), (radius, radius), 0.0, 2 * np.pi, o.step) for k in chosen]


def stripes(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    room = _clear_of_ink(_room(o), o, CLEAR_WIDTHS * o.line_width)
    b = _room_box(room, o)
    count = n if item.count is not None else STRIPES
    level = b.width >= b.height  # a body longer than tall: upright stripes across it
    a, z = (b.x0, b.x1) if level else (b.y0, b.y1)
    return _chords(room, spread(a, z, count), level)


def mesh(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    room = _clear_of_ink(_room(o), o, CLEAR_WIDTHS * o.line_width)
    parts, count = label(room)
    if count > 1:  # the head, not the band between a double outline
        room = parts == int(np.argmax(np.bincount(parts.ravel())[1:])) + 1
    b = _room_box(room, o)
    gap = MESH_GAP_WIDTHS * o.line_width
    across = np.arange(b.x0 + gap / 2, b.x1, gap)
    down = np.arange(b.y0 + gap / 2, b.y1, gap)
    return [*_chords(room, list(across), True), *_chords(room, list(down), False)]


def strings_along(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    _, columns = np.nonzero(o.ink[int(b.y0) : int(b.y0 + b.height / 3) + 1])
    middle = float(np.median(columns)) + 0.5 if columns.size else (b.x0 + b.x1) / 2  # the neck: most ink up there
    count = n if item.count is not None else STRINGS
    half = STRING_GAP_WIDTHS * o.line_width * (count - 1) / 2
    y0, y1 = b.y0 + STRINGS_FROM * b.height, b.y0 + STRINGS_TO * b.height
    return [np.array([[x, y0], [x, y1]]) for x in spread(middle - half, middle + half, count)]


def _chords(room: np.ndarray, positions: list[float], level: bool) -> list[np.ndarray]:
    """The longest run of ``room`` across each of ``positions``: an upright line at each x
    when ``level``, else a level line at each y."""
    lines = []
    for at in positions:
        k = int(np.clip(at, 0, (room.shape[1] if level else room.shape[0]) - 1))
        cut = room[:, k] if level else room[k, :]
        spans = runs(cut)
        if not spans:
            continue
        s, e = max(spans, key=lambda r: r[1] - r[0])
        if level:
            lines.append(np.array([[at, s + 0.5], [at, e - 0.5]]))
        else:
            lines.append(np.array([[s + 0.5, at], [e - 0.5, at]]))
    return lines

"""A drawing's ground marks (a ground line, a horizon, waves) and the box of what stands on them.

A line drawn level across the page is no thing: a tree goes *next to the house*, not
next to the house and the ground it stands on, and a bird *above the boat* flies over the
boat, not over the sea. The marks are peeled off the drawing's bottom: in every column the
lowest run of ink, when it is thin. Those runs are a mark when they span at least
``GROUND_SPAN`` of the ink's width within a band of rows no taller than ``GROUND_FLATNESS``
of that span; the peel is kept when ``LONE_SHARE`` of the marks' columns hold no other ink
(each mark over its own columns: a ground line runs on past what stands on it; a long box's
lower edge does not), or when
the marks run under the largest thing left, in no piece of ink with it (a wide turtle on
its line), and more than ``STANDING_SHARE`` of what is left lies above them. A wall standing on the line makes
its column's lowest run tall, so the wall stays. Up to ``MAX_MARKS`` marks are peeled (a
sea's waves); a mark in one piece of ink with a mark peeled below it is the outline of a
thing, not a second wave, and stops the peeling.
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import find_objects, label

from autosketch.guide.freespace import Box, ink_bbox, pieces
from autosketch.guide.shape_outline import runs

# A mark spans at least this share of the drawing's width: a ground line runs under the
# whole scene; a thing's own level edge (a table top, a hull) is part of the thing.
GROUND_SPAN = 0.5
# A line drawn level wobbles by less than this share of its length; a thing standing on it
# is taller than that.
GROUND_FLATNESS = 1 / 8
# At least this share of a mark's columns hold no other ink: a ground line runs on past the
# things standing on it, on one side or both; a flat underside (a snail's foot) ends where
# its body does.
LONE_SHARE = 0.2
# More than this share of what is left lies above the marks (the things stand on them; a
# path may run down in front): a horse's belly line, its legs below it, is no ground.
STANDING_SHARE = 0.5
# Marks peeled off at most: a ground line, or a sea drawn as a few waves.
MAX_MARKS = 3


def without_ground_marks(ink: np.ndarray) -> np.ndarray:
    """(H, W) bool ``ink`` without its ground marks: the lowest marks peeled (up to
    ``MAX_MARKS``) for which ``LONE_SHARE`` of their columns hold nothing else and above
    which lies more than ``STANDING_SHARE`` of what is left; the whole of ``ink`` when
    there are none, or when peeling would leave nothing (a drawing that is only a line)."""
    return peel_ground(ink)[0]


def peel_ground(ink: np.ndarray) -> tuple[np.ndarray, float | None]:
    """``without_ground_marks(ink)`` and the row its things stand on: the top of its lowest
    ground mark (the median over its columns), None when it has none."""
    ink = np.asarray(ink, dtype=bool)
    whole = ink_bbox(ink)
    if whole is None:
        return ink, None
    kept, left, ground, lowest_top = ink, ink, None, None
    highest_mark = float(ink.shape[0])  # the highest of their rows
    pieces, _ = label(ink, structure=np.ones((3, 3), dtype=bool))  # the ink's connected pieces
    peeled_pieces: set[int] = set()  # the pieces the marks peeled so far lie in
    for _ in range(MAX_MARKS):
        peeled = _peel(left, whole)
        if peeled is None or not peeled[0].any():
            break
        removed = left & ~peeled[0]
        own = set(np.unique(pieces[removed]).tolist())
        if own & peeled_pieces:
            break  # one piece with a mark below it: a thing's outline (a body's), not a second wave
        peeled_pieces |= own
        if lowest_top is None:  # the lowest mark's top row, column by column
            columns = np.flatnonzero(removed.any(axis=0))
            lowest_top = float(np.median(np.argmax(removed[:, columns], axis=0)))
        left, highest_mark = peeled[0], min(highest_mark, peeled[1])
        rows = np.flatnonzero(left.any(axis=1))
        above = (highest_mark - rows[0]) / max(rows[-1] + 1 - rows[0], 1)  # the share of what is left above them
        this = removed.any(axis=0)  # this mark's own columns: a body's flat bottom over a wider line is no wave
        lone = (~left[:, this].any(axis=0)).mean() >= LONE_SHARE
        if (lone or _apart_and_under(pieces, removed, left, this)) and above > STANDING_SHARE:
            kept, ground = left, lowest_top
    return kept, ground


def _apart_and_under(pieces: np.ndarray, mark: np.ndarray, left: np.ndarray, columns: np.ndarray) -> bool:
    """Whether the mark runs under the largest thing left (its columns reach past that
    thing's on both sides) and is in no piece of ink with it: a ground line a wide thing
    stands on (a turtle on a line hardly longer than it), not that thing's flat underside."""
    sizes = np.bincount(pieces[left], minlength=int(pieces.max()) + 1)
    sizes[0] = 0
    if not sizes.any():
        return False
    largest = int(np.argmax(sizes))
    if largest in set(np.unique(pieces[mark]).tolist()):
        return False
    under, thing = np.flatnonzero(columns), np.flatnonzero((pieces == largest).any(axis=0))
    return bool(under.size and under[0] <= thing[0] and under[-1] >= thing[-1])


def bottom_line(ink: np.ndarray) -> tuple[np.ndarray, float | None]:
    """(H, W) bool ``ink`` without its lowest mark even where ``peel_ground`` keeps it (a
    mushroom's cap over the whole of its ground line, its stem standing on it: what is
    under a thing is never under the line it stands on), and the mark's top row (the median
    over its columns); ``ink`` and None when its lowest ink is no mark."""
    ink = np.asarray(ink, dtype=bool)
    whole = ink_bbox(ink)
    peeled = None if whole is None else _peel(ink, whole)
    if peeled is None or not peeled[0].any():
        return ink, None
    removed = ink & ~peeled[0]
    columns = np.flatnonzero(removed.any(axis=0))
    return peeled[0], float(np.median(np.argmax(removed[:, columns], axis=0)))


def _peel(ink: np.ndarray, whole: Box) -> tuple[np.ndarray, float] | None:
    """``ink`` without its lowest mark and the mark's row, None when its lowest ink is no mark."""
    columns = np.flatnonzero(ink.any(axis=0))
    if not columns.size:
        return None
    height = ink.shape[0]
    lowest = height - 1 - np.argmax(ink[::-1, columns], axis=0)  # (C,) each column's lowest ink row
    run_top = lowest.copy()
    for k, (x, y) in enumerate(zip(columns, lowest, strict=True)):
        above = np.flatnonzero(~ink[: y + 1, x][::-1])  # rows up from the lowest to the first gap
        run_top[k] = y + 1 - (above[0] if above.size else y + 1)
    span = GROUND_SPAN * whole.width
    thin = (lowest - run_top + 1) <= GROUND_FLATNESS * span
    if thin.sum() < span:
        return None
    band_bottom = float(np.median(lowest[thin]))
    # The mark's runs: thin, their bottoms within the band round the median bottom.
    on_mark = thin & (np.abs(lowest - band_bottom) <= GROUND_FLATNESS * span / 2)
    if on_mark.sum() >= span:
        out = ink.copy()
        for x, top, bottom in zip(columns[on_mark], run_top[on_mark], lowest[on_mark], strict=True):
            out[top : bottom + 1, x] = False
        return out, band_bottom
    # A line over marks drawn under much of it (ripples under a water line, tufts under the
    # grass): its runs are not the lowest in many columns, so the band whose thin runs (of
    # any height in a column) span the most columns, at least the span, is the line (the
    # lowest of equals; the marks under it are shorter), when all under it is thin marks.
    runs = _thin_runs(ink, columns, GROUND_FLATNESS * span)
    if not runs.size:
        return None
    bottoms = np.unique(runs[:, 2])[::-1]
    spans = [np.unique(runs[np.abs(runs[:, 2] - b) <= GROUND_FLATNESS * span / 2, 0]).size for b in bottoms]
    best = int(np.argmax(spans))
    if spans[best] < span:
        return None
    out, under = _without_band(ink, runs, float(bottoms[best]), span)
    return (out & ~under, float(bottoms[best])) if _all_thin(under, span) else None


def _thin_runs(ink: np.ndarray, columns: np.ndarray, thickness: float) -> np.ndarray:
    """(R, 3) int (column, top, bottom) of every run of ink in ``columns`` at most
    ``thickness`` rows tall."""
    found = [(int(x), top, stop - 1) for x in columns for top, stop in runs(ink[:, x]) if stop - top <= thickness]
    return np.array(found, dtype=int).reshape(-1, 3)


def _without_band(ink: np.ndarray, runs: np.ndarray, bottom: float, span: float) -> tuple[np.ndarray, np.ndarray]:
    """``ink`` without the mark whose runs' bottoms lie within ``GROUND_FLATNESS`` of the
    span, halved, of ``bottom``, and what is left wholly below the mark's top (the marks
    drawn under a line: ripples, tufts; or a thing's lower half), (H, W) bool each."""
    within = runs[np.abs(runs[:, 2] - bottom) <= GROUND_FLATNESS * span / 2]
    out = ink.copy()
    for x, top, low in within:
        out[top : low + 1, x] = False
    line_top = np.median(within[:, 1])
    labels, count = label(out, structure=np.ones((3, 3), dtype=bool))
    tops = np.full(count + 1, ink.shape[0])
    np.minimum.at(tops, labels[out], np.nonzero(out)[0])
    return out, out & (tops[labels] > line_top)


def _all_thin(under: np.ndarray, span: float) -> bool:
    """Whether every piece of ``under`` is a mark no taller than ``GROUND_FLATNESS`` of the
    span (ripples, tufts), not a thing (a plane's wing under its fuselage's edge)."""
    labels, _ = label(under, structure=np.ones((3, 3), dtype=bool))
    return all(rows.stop - rows.start <= GROUND_FLATNESS * span for rows, _ in find_objects(labels))


# Pieces of ink this share of the canvas side apart are apart (stage 1's guide clearance):
# closer, they are one thing (a sun's rays with its disc).
SKY_JOIN_SHARE = 0.015


def without_sky(ink: np.ndarray, peeled: bool = False) -> np.ndarray:
    """(H, W) bool ``ink`` without what is drawn apart in its sky: of the ink without its
    ground marks (``peel_ground``, unless ``ink`` is ``peeled`` already: a ground line is no
    thing, a bird over the hills is), the
    pieces (joined within ``SKY_JOIN_SHARE`` of the canvas side) that lie wholly in the upper
    half of its box, are not its most drawn piece and overlap no other piece's box (a sun, a
    bird, a cloud over a palm tree: no part of the thing a part goes on). The whole of
    ``ink`` when that would leave nothing."""
    ink = np.asarray(ink, dtype=bool)
    things = ink if peeled else peel_ground(ink)[0]
    whole = ink_bbox(things)
    if whole is None:
        return ink
    labels, boxes = pieces(things, round(SKY_JOIN_SHARE * min(ink.shape)))
    count = len(boxes)
    if count < 2:
        return ink
    drawn = np.bincount(labels[things], minlength=count + 1)[1:]  # the most drawn piece is the thing
    largest = int(np.argmax(drawn))
    middle = (whole.y0 + whole.y1) / 2.0
    sky = [
        k
        for k, b in enumerate(boxes)
        if k != largest and b.y1 <= middle and not any(j != k and b.overlaps(o) for j, o in enumerate(boxes))
    ]  # fmt: skip
    if not sky or len(sky) == count:
        return ink
    return ink & ~np.isin(labels, [k + 1 for k in sky])

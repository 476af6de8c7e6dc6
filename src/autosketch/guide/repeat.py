"""The own-strokes drawer for "more" of a part the drawing repeats: copies of the user's own.

People draw the windows of a block of flats, the steps of a ladder or the slats of a fence
as one shape repeated on a grid. When the plan asks for more of such a part ("three more
windows", an extra step: ``PlanItem.sibling`` with a ``repeat_cues`` word), the drawing's
pieces (its ink's connected parts, joined across a pen's gaps) are grouped by size: pieces
whose boxes agree within ``SIZE_TOLERANCE`` and that are small against the drawing
(``MAX_PIECE_SHARE``) are one repeated part when there are at least two. Their centres lie
on a grid (the rows and columns of their centres, spaced by the median step between
neighbours); the grid's free slots, one step past it on every side as well as its gaps,
are where a copy may go: inside the drawing's outline (what its ink encloses), clear of
its ink, in the part's plan box. The slots next to most of the part's own copies come
first (a row completed, a new floor above the last), then the nearest. Each copy is the
member nearest its slot, moved there in the user's own grey values: no stroke can be more
in the user's style.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import binary_fill_holes, label

from autosketch.guide.freespace import Box, dilate, ink_bbox

# Two pieces are copies of one part when their widths and heights agree within this share
# (a hand draws the same window within about a tenth; a fifth leaves room for a sill).
SIZE_TOLERANCE = 0.2
# A repeated part is small against the drawing: its box under this share of the drawing's
# (a window of a house, not the house beside a shed).
MAX_PIECE_SHARE = 0.15
# Spaces a closed shape encloses within this many line widths of each other are one shape
# (a window's panes, split by its bars), further apart two (two windows).
PANE_GAP_WIDTHS = 3.0
# Two centres within this share of a piece's size are on one row (column) of the grid.
ALIGN_SHARE = 0.5
# A slot is clear when the ink in its box (grown by a line width) is under this share of
# its area: a stray mark may cross it, a drawn window may not.
CLEAR_SHARE = 0.01


@dataclass(frozen=True, eq=False)
class Repeated:
    """Copies of a repeated part.

    Attributes:
        slots: (x, y) centres of the copies, canvas pixels.
        added: (H, W) bool, the copied ink.
        image: (H, W, 3) float32, the copies in the user's grey values, on white.
    """

    slots: tuple[tuple[float, float], ...]
    added: np.ndarray
    image: np.ndarray


def repeat_part(
    render: np.ndarray, ink: np.ndarray, box: tuple[float, float, float, float], count: int, line_width: float
) -> Repeated | None:
    """``count`` copies of the part the drawing repeats, in its grid's free slots inside
    ``box``; None when the drawing repeats no part or has no free slot.

    Args:
        render: (H, W, 3) float in [0, 1], the input on white.
        ink: (H, W) bool, the input's ink.
        box: the part's plan box (x0, y0, x1, y1), canvas pixels.
        count: how many copies.
        line_width: the input's line width, pixels.
    """
    ink = np.asarray(ink, dtype=bool)
    if count < 1 or not ink.any():
        return None
    group = _repeated_pieces(ink, line_width)
    if group is None:
        return None
    members, boxes = group
    centres = np.array([b.center for b in boxes])
    size = np.median([(b.width, b.height) for b in boxes], axis=0)
    slots = _free_slots(ink, centres, size, box, line_width)
    if not slots:
        return None
    chosen = slots[:count]
    grey = np.ones_like(np.asarray(render, dtype=np.float32))
    added = np.zeros_like(ink)
    for x, y in chosen:
        k = int(np.argmin(np.hypot(*(centres - (x, y)).T)))
        dx, dy = int(round(x - centres[k][0])), int(round(y - centres[k][1]))
        moved = _shift(members[k], dx, dy) & ~ink
        grey[moved] = _shift(np.asarray(render, dtype=np.float32), dx, dy, fill=1.0)[moved]
        added |= moved
    if not added.any():
        return None
    return Repeated(tuple((float(x), float(y)) for x, y in chosen), added, grey)


def _repeated_pieces(ink: np.ndarray, line_width: float) -> tuple[list[np.ndarray], list[Box]] | None:
    """The largest group (two or more) of the drawing's small parts of one size: their
    masks ((H, W) bool each) and boxes; None when there is none. A part is
    a piece of ink apart from the rest, or a closed shape drawn into it (a window in a
    wall): the spaces the ink encloses within ``PANE_GAP_WIDTHS`` line widths of each other
    (a window's panes), with the ink round them."""
    whole = ink_bbox(ink)
    assert whole is not None  # repeat_part asks only of a drawing with ink
    drawing = whole.width * whole.height
    grow = max(int(np.ceil(line_width)), 1)
    best: tuple[list[np.ndarray], list[Box]] = ([], [])
    for masks in (_apart(ink, grow), _closed(ink, grow, line_width, drawing)):
        boxed = ((m, ink_bbox(m)) for m in masks)
        small = [(m, b) for m, b in boxed if b is not None and _small(b, drawing, line_width)]
        for _, a in small:
            alike = [(m, b) for m, b in small if _same_size(a, b)]
            if len(alike) > len(best[0]):
                best = ([m for m, _ in alike], [b for _, b in alike])
    return best if len(best[0]) >= 2 else None


def _apart(ink: np.ndarray, grow: int) -> list[np.ndarray]:
    """The ink's pieces, joined across gaps of ``grow`` pixels."""
    labels, count = label(dilate(ink, grow))
    return [ink & (labels == k) for k in range(1, count + 1)]


def _closed(ink: np.ndarray, grow: int, line_width: float, drawing: float) -> list[np.ndarray]:
    """The closed shapes drawn into the ink: its small enclosed spaces with no ink inside
    (its gaps of up to a line width closed), those within
    ``PANE_GAP_WIDTHS`` line widths of each other one shape, each with the ink round it."""
    join = max(int(np.ceil(line_width / 2)), 1)  # a pen's gaps at the joins of a closed shape, a line width
    closed = dilate(ink, join)
    holes, count = label(binary_fill_holes(closed) & ~closed)
    spaces = [holes == k for k in range(1, count + 1)]
    boxes = [ink_bbox(space) for space in spaces]  # each space holds a pixel: none is None
    centres = [b.center for b in boxes if b is not None]
    small = np.zeros_like(ink)
    for space, b in zip(spaces, boxes, strict=True):
        if b is None or any(b.x0 < x < b.x1 and b.y0 < y < b.y1 for x, y in centres if (x, y) != b.center):
            continue  # it holds other spaces: a floor round its windows, not a pane
        hole = dilate(space, join) & ~ink
        grown = ink_bbox(hole)
        if grown is not None and _small(grown, drawing, line_width):
            small |= hole
    units, count = label(dilate(small, max(int(np.ceil(PANE_GAP_WIDTHS * line_width / 2)), 1)))
    return [ink & dilate(small & (units == k), 2 * grow) for k in range(1, count + 1)]


def _small(b: Box, drawing: float, line_width: float) -> bool:
    """A part's size: under ``MAX_PIECE_SHARE`` of the drawing, more than two line widths across."""
    return b.width * b.height < MAX_PIECE_SHARE * drawing and min(b.width, b.height) > 2 * line_width


def _same_size(a: Box, b: Box) -> bool:
    return (abs(a.width - b.width) <= SIZE_TOLERANCE * max(a.width, b.width)
            and abs(a.height - b.height) <= SIZE_TOLERANCE * max(a.height, b.height))  # fmt: skip


def _lines(values: np.ndarray, tolerance: float) -> np.ndarray:
    """The grid lines (sorted) that ``values`` cluster on, each the mean of its cluster."""
    lines: list[list[float]] = []
    for v in np.sort(values):
        if lines and v - lines[-1][-1] <= tolerance:
            lines[-1].append(float(v))
        else:
            lines.append([float(v)])
    return np.array([np.mean(c) for c in lines])


def _extended(lines: np.ndarray, step: float | None) -> np.ndarray:
    """The grid lines and one step past each end (none without a step)."""
    if step is None:
        return lines
    return np.concatenate([[lines[0] - step], lines, [lines[-1] + step]])


def _step(lines: np.ndarray) -> float | None:
    return float(np.median(np.diff(lines))) if len(lines) > 1 else None


def _free_slots(
    ink: np.ndarray, centres: np.ndarray, size: np.ndarray, box: tuple[float, float, float, float], line_width: float
) -> list[tuple[float, float]]:
    """The grid's free slots (see the module docstring), those beside most copies first."""
    xs = _lines(centres[:, 0], ALIGN_SHARE * size[0])
    ys = _lines(centres[:, 1], ALIGN_SHARE * size[1])
    step_x, step_y = _step(xs), _step(ys)
    if step_x is None and step_y is None:
        return []
    inside = binary_fill_holes(dilate(ink, max(int(np.ceil(line_width)), 1)))
    grown = dilate(ink, max(int(np.ceil(line_width)), 1))
    height, width = ink.shape
    half_w, half_h = size / 2
    slots = []
    for x in _extended(xs, step_x):
        for y in _extended(ys, step_y):
            if np.min(np.hypot(*(centres - (x, y)).T)) < ALIGN_SHARE * min(size):
                continue  # a copy is there
            x0, y0, x1, y1 = int(x - half_w), int(y - half_h), int(np.ceil(x + half_w)), int(np.ceil(y + half_h))
            if x0 < 0 or y0 < 0 or x1 > width or y1 > height:
                continue
            if not (box[0] <= x0 and x1 <= box[2] and box[1] <= y0 and y1 <= box[3]):
                continue
            if not inside[y0:y1, x0:x1].all() or grown[y0:y1, x0:x1].mean() > CLEAR_SHARE:
                continue
            slots.append((float(x), float(y)))
    known = [step for step in (step_x, step_y) if step is not None]
    reach_x = step_x if step_x is not None else known[0]
    reach_y = step_y if step_y is not None else known[0]

    def neighbours(slot: tuple[float, float]) -> tuple[int, float]:
        dx, dy = np.abs(centres[:, 0] - slot[0]), np.abs(centres[:, 1] - slot[1])
        beside = int(((dx <= 1.5 * reach_x) & (dy <= 1.5 * reach_y)).sum())
        return -beside, float(np.min(np.hypot(dx, dy)))

    return sorted(slots, key=neighbours)


def _shift(image: np.ndarray, dx: int, dy: int, fill: float | bool = False) -> np.ndarray:
    """``image`` (H, W, ...) moved by (dx, dy) pixels; what moves in is ``fill``."""
    out = np.full_like(image, fill)
    height, width = image.shape[:2]
    src_y = slice(max(-dy, 0), min(height - dy, height))
    src_x = slice(max(-dx, 0), min(width - dx, width))
    dst_y = slice(max(dy, 0), min(height + dy, height))
    dst_x = slice(max(dx, 0), min(width + dx, width))
    out[dst_y, dst_x] = image[src_y, src_x]
    return out

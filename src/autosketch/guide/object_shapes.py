"""Parts of everyday objects, drawn on the outline as people draw them.

- ``pips``: a die's dots on its largest face (the largest space its ink encloses,
  ``Outline.dial``), in the die's own layout for one to six (a five: four corners and the
  middle), rows of three past six; each a filled dot ``PIP_SHARE`` of the face across,
  drawn as a pen fills one: a spiral in to its centre.
- ``arch``: a padlock's shackle, a bag's handle: an upturned U standing on the top of the
  main piece, ``ARCH_WIDTH`` of its width across and ``ARCH_HEIGHT`` of its height tall.
- ``finger_rings``: scissors' handles: two rings past the drawing's thinner end (where the
  blades cross, not where they open), one either side of its middle.
- ``screw_base``: a light bulb's: a short banded cylinder under the drawing's bottom as
  wide as the ink there (the neck), slanted threads across it, a tapered cap and a tip.
- ``key_teeth``: a key's bit: teeth of two lengths cut into an edge hanging under the
  shaft at its thinner end (away from the bow).
- ``hook``: a J at the free lower end of a line the drawing hangs (a crane's cable, a
  fishing line): the lowest end of its ink with nothing under it whose ink above runs
  straight down; ``HOOK_SHARE`` of the drawing's larger side tall.
- ``pans``: a balance's two pans, hung by strings from the ends of its beam (the longest
  level run of ink in the drawing's upper half) ``PAN_DROP`` of its height below them,
  each a shallow dish ``PAN_SHARE`` of the beam's length across.
- ``piano_keys``: a keyboard's keys across the flattest space the drawing encloses (its
  keybed: the widest for its height), a white key every ``KEY_WIDTHS`` line widths, and
  a short black key over the line between them in the 2-3 groups of a piano's octave.
- ``sand``: an hourglass's: in the largest space its ink encloses (the glass), a level of
  sand across the upper bulb, a thread falling through the neck and a heap on the bottom,
  each reaching the glass's own walls (the ink nearest the middle on either side).
- ``tap``: a basin's tap: a stem up from the middle of its top rim, bent over in a
  gooseneck to a spout, a lever on the stem; ``TAP_SHARE`` of the basin's width tall.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.ndimage import binary_fill_holes, convolve, label
from skimage.morphology import skeletonize

from autosketch.guide.freespace import Box, ink_bbox
from autosketch.guide.plan import PlanItem
from autosketch.guide.shape_outline import OPENING_WIDTHS, Outline, arc, line, quadratic, runs

# A die's pip spots on a 3 x 3 grid of its face (column, row: 0 to 2), for one to six.
PIP_LAYOUTS = {
    1: ((1, 1),),
    2: ((0, 0), (2, 2)),
    3: ((0, 0), (1, 1), (2, 2)),
    4: ((0, 0), (2, 0), (0, 2), (2, 2)),
    5: ((0, 0), (2, 0), (1, 1), (0, 2), (2, 2)),
    6: ((0, 0), (2, 0), (0, 1), (2, 1), (0, 2), (2, 2)),
}
# The grid's lines lie at these shares of the face (a pip's spacing, as dice are made); a
# pip is this share of the face's smaller side across.
PIP_GRID = (0.22, 0.5, 0.78)
PIP_SHARE = 0.12
# A shackle is this share of its lock's width across and of its height tall.
ARCH_WIDTH = 0.55
ARCH_HEIGHT = 0.6
# Scissors' rings: each this share of the drawing's length across, two thirds as tall.
RING_SHARE = 0.28
# A key's bit runs under this share of its length at the shaft's thinner end, stopping this
# share short of the tip; its teeth (this many unless counted) hang this share of the
# key's height below the shaft.
BIT_SHARE = 0.4
TIP_SHARE = 0.04
KEY_TEETH = 3
BIT_DEPTH = 0.35
# A screw base is this share of its bulb's height tall, its threads this many, its cap
# tapering to this share of its width.
SCREW_HEIGHT = 0.25
SCREW_THREADS = 3
CAP_SHARE = 0.5
# A hook is this share of its drawing's larger side tall (a crane's is a small thing at the
# end of a long cable), at least ``OPENING_WIDTHS`` line widths (a legible curl); a line's
# end hangs when its ink above runs down within this many line widths either side (a
# cable, not a corner) over that height and nothing is drawn under it.
HOOK_SHARE = 0.08
HANG_WIDTHS = 1.5
# A balance's pans hang this share of its height below the beam's ends, each this share of
# the beam's length across and a fifth of that deep.
PAN_DROP = 0.35
PAN_SHARE = 0.4
# A piano's white keys are this many line widths wide (at least a line and a gap either
# side), its black keys half as long as the white and in the octave's pattern: after the
# first two and the next three lines of every seven.
KEY_WIDTHS = 4.0
BLACK_AFTER = (0, 1, 3, 4, 5)
# An hourglass's upper sand lies this share of the glass's height down from its top, its
# heap rises this share of it from its bottom.
SAND_LEVEL = 0.3
HEAP_SHARE = 0.25
# A tap is this share of its basin's width tall, its spout reaching this share of that
# forward of the stem; its lever sits halfway up.
TAP_SHARE = 0.25
SPOUT_REACH = 0.6


def pips(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """``n`` pips on the die's largest face (see the module docstring), the ground line it
    stands on (peeled off the outline) closing its bottom face again."""
    if o.ground is not None:
        ink = o.ink.copy()
        rows = slice(max(int(o.ground - 2 * o.line_width), 0), int(np.ceil(o.ground)) + 1)
        ink[rows, int(o.box.x0) : int(np.ceil(o.box.x1))] = True
        o = replace(o, ink=ink)
    b = o.dial().box
    radius = PIP_SHARE * min(b.width, b.height) / 2
    spots = PIP_LAYOUTS.get(n) or tuple((k % 3, k // 3) for k in range(min(n, 9)))
    return [_dot((b.x0 + PIP_GRID[c] * b.width, b.y0 + PIP_GRID[r] * b.height), radius, o) for c, r in spots]


def _dot(centre: tuple[float, float], radius: float, o: Outline) -> np.ndarray:
    """A filled dot as a pen fills one: a spiral in to its centre, a turn per line width."""
    turns = max(int(np.ceil(radius / max(o.line_width, 1.0))), 1)
    t = np.linspace(0.0, 2 * np.pi * turns, max(int(np.ceil(2 * np.pi * radius * turns / o.step)), 8) + 1)
    r = radius * (1.0 - t / t[-1])
    return np.column_stack([centre[0] + r * np.cos(t), centre[1] + r * np.sin(t)])


def arch(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """An upturned U on top of the main piece (see the module docstring)."""
    piece = o.main_piece()
    b = piece.box
    cx, half = (b.x0 + b.x1) / 2, ARCH_WIDTH * b.width / 2
    left, right = piece.highest_at(cx - half), piece.highest_at(cx + half)
    crown = min(left, right) - ARCH_HEIGHT * b.height + half
    top = arc((cx, crown), (half, half), np.pi, 2 * np.pi, o.step)
    return [np.concatenate([line((cx - half, left)), top, line((cx + half, right))])]


def _thinner_end(o: Outline) -> int:
    """-1 when the left quarter of the box holds ink over fewer rows than the right one
    (the thinner end is on the left), else +1."""
    b = o.box
    quarter = max(int(b.width / 4), 1)
    span = []
    for x0, x1 in ((int(b.x0), int(b.x0) + quarter), (int(b.x1) - quarter, int(b.x1))):
        ink_rows = np.flatnonzero(o.ink[:, x0:x1].any(axis=1))
        span.append(float(ink_rows[-1] - ink_rows[0]) if ink_rows.size else 0.0)
    return -1 if span[0] <= span[1] else 1


def finger_rings(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """Two rings past the thinner end of the drawing (see the module docstring)."""
    piece = o.main_piece()
    b = piece.box
    sign = _thinner_end(piece)
    end = b.x0 if sign < 0 else b.x1
    cy = (b.y0 + b.y1) / 2
    rx = RING_SHARE * b.width / 2
    ry = rx * 2 / 3
    cx = end + sign * rx
    return [arc((cx, cy + side * ry * 1.1), (rx, ry), 0.0, 2 * np.pi, o.step) for side in (-1, 1)]


def screw_base(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A light bulb's screw base under the drawing (see the module docstring)."""
    b = o.box
    band = max(int(np.ceil(2 * o.line_width)), 1)
    cols = np.flatnonzero(o.ink[max(int(b.y1) - band, 0) : int(b.y1)].any(axis=0))
    a, z = (float(cols[0]), float(cols[-1] + 1)) if cols.size else (b.x0 + b.width / 3, b.x1 - b.width / 3)
    top, tall = b.y1, SCREW_HEIGHT * b.height
    bottom = top + tall
    pitch = tall / (SCREW_THREADS + 1)
    threads = [line((a, top + pitch * (k + 0.5)), (z, top + pitch * (k + 1))) for k in range(SCREW_THREADS)]
    inset = (z - a) * (1 - CAP_SHARE) / 2
    cap = line((a, bottom), (a + inset, bottom + pitch), (z - inset, bottom + pitch), (z, bottom))
    tip = line(((a + z) / 2, bottom + pitch), ((a + z) / 2, bottom + 1.6 * pitch))
    return [line((a, top), (a, bottom), (z, bottom), (z, top)), *threads, cap, tip]


def key_teeth(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A key's bit: a notched edge under the shaft's thinner end (see the module docstring)."""
    piece = o.main_piece()
    b = piece.box
    sign = _thinner_end(piece)
    far, near = (b.x0, b.x0 + BIT_SHARE * b.width) if sign < 0 else (b.x1, b.x1 - BIT_SHARE * b.width)
    a, z = sorted((far - sign * TIP_SHARE * b.width, near))
    y = piece.lowest_at((a + z) / 2)
    deep, count = BIT_DEPTH * b.height, max(n, KEY_TEETH)
    step = (z - a) / (2 * count)
    points = [(a, y)]
    for k in range(count):
        x = a + 2 * k * step
        depth = deep if k % 2 == 0 else deep / 2  # teeth of two lengths, as a key is cut
        points += [(x, y + depth), (x + step, y + depth), (x + step, y + deep / 4), (x + 2 * step, y + deep / 4)]
    points.append((z, y))
    return [line(*points)]


def hook(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A J hook at the lowest hanging line end (see the module docstring); none when no
    line of the drawing hangs free."""
    b = o.box
    size = max(HOOK_SHARE * max(b.width, b.height), OPENING_WIDTHS * o.line_width)
    end = _hanging_end(o, size)
    if end is None:
        return []
    x, y = end
    r = size / 3
    shank = line((x, y), (x, y + size - 2 * r))
    bend = arc((x - r, y + size - 2 * r), (r, r), 0.0, np.pi, o.step)  # round under, up the far side
    barb = line(tuple(bend[-1]), (x - 2 * r + r / 3, y + size - 3 * r))
    return [np.concatenate([shank, bend[1:], barb[1:]])]


def _hanging_end(o: Outline, size: float) -> tuple[float, float] | None:
    """(x, y) of the lowest end of a line of ``o``'s ink (an end of its skeleton) with no
    ink under it and, over ``size`` above it, ink only within ``HANG_WIDTHS`` line widths
    of its column all the way up: the free end of a hanging line; None when there is none."""
    ink, reach = o.ink, max(int(np.ceil(HANG_WIDTHS * o.line_width)), 1)
    height, width = ink.shape
    skeleton = skeletonize(ink)
    neighbours = convolve(skeleton.astype(np.int8), np.ones((3, 3), dtype=np.int8), mode="constant") - skeleton
    ys, xs = np.nonzero(skeleton & (neighbours == 1))
    for k in np.argsort(-ys, kind="stable"):
        x, y = int(xs[k]), int(ys[k])
        top = max(int(y - size), 0)
        around = ink[top : y + 1, max(x - 3 * reach, 0) : min(x + 3 * reach + 1, width)]
        near = ink[top : y + 1, max(x - reach, 0) : min(x + reach + 1, width)]
        below = ink[y + reach + 1 : min(int(y + size), height), max(x - reach, 0) : min(x + reach + 1, width)]
        if not below.any() and around.sum() == near.sum() and near.any(axis=1).all():
            return float(x), float(y)
    return None


def tap(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A tap on the middle of the basin's top rim (see the module docstring)."""
    piece = o.main_piece()
    b = piece.box
    cx = (b.x0 + b.x1) / 2
    rim = piece.highest_at(cx)
    tall = TAP_SHARE * b.width
    reach = SPOUT_REACH * tall
    stem = line((cx, rim), (cx, rim - tall))
    neck = arc((cx + reach / 2, rim - tall), (reach / 2, reach / 2), np.pi, 2 * np.pi, o.step)
    nozzle = line(tuple(neck[-1]), (cx + reach, rim - tall + reach / 3))
    lever = line((cx, rim - tall / 2), (cx - reach / 2, rim - tall / 2 - reach / 4))
    return [np.concatenate([stem, neck[1:], nozzle[1:]]), lever]


def pans(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A balance's pans hung from its beam's ends (see the module docstring)."""
    b = o.box
    upper = o.ink[int(b.y0) : int(np.ceil(b.y0 + b.height / 2))]
    best: tuple[int, int, int] | None = None  # (length, row, start)
    for row in range(upper.shape[0]):
        for start, stop in runs(upper[row]):
            if best is None or stop - start > best[0]:
                best = (stop - start, row, start)
    if best is None:
        return []
    length, row, start = best
    y = b.y0 + row
    drop, half = PAN_DROP * b.height, PAN_SHARE * length / 2
    strokes = []
    for x in (float(start), float(start + length)):
        rim = y + drop
        dish = arc((x, rim), (half, half / 2.5), 0.0, np.pi, o.step)  # the dish, under its rim
        strokes += [np.concatenate([dish, [[x + half, rim]]]), line((x - half, rim), (x, y), (x + half, rim))]
    return strokes


def piano_keys(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """Keys across the keybed (see the module docstring); none when no flat space is enclosed."""
    holes, count = label(binary_fill_holes(o.ink) & ~o.ink)
    bed: Box | None = None
    for k in range(1, count + 1):
        found = ink_bbox(holes == k)
        if found is None or found.height < OPENING_WIDTHS * o.line_width:
            continue
        if bed is None or found.width / found.height > bed.width / bed.height:
            bed = found
    if bed is None:
        return []
    whites = max(int(bed.width // (KEY_WIDTHS * o.line_width)), 2)
    step = bed.width / whites
    strokes = [line((bed.x0 + k * step, bed.y0), (bed.x0 + k * step, bed.y1)) for k in range(1, whites)]
    for k in range(1, whites):
        if (k - 1) % 7 in BLACK_AFTER:
            x, w = bed.x0 + k * step, step / 3
            strokes.append(line((x - w, bed.y0), (x - w, bed.y0 + bed.height / 2), (x + w, bed.y0 + bed.height / 2),
                                (x + w, bed.y0)))  # fmt: skip
    return strokes


def sand(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """An hourglass's sand in its glass (see the module docstring)."""
    b = o.dial().box
    cx = (b.x0 + b.x1) / 2
    level, bottom = b.y0 + SAND_LEVEL * b.height, b.y1 - 2 * o.line_width
    peak = b.y1 - HEAP_SHARE * b.height
    (la, ra), (lb, rb) = _walls(o, cx, level), _walls(o, cx, bottom)
    top = line((la, level), (ra, level))
    thread = line((cx, (b.y0 + b.y1) / 2), (cx, peak))
    heap = quadratic((lb, bottom), (cx, 2 * peak - bottom), (rb, bottom), o.step)  # a mound, peaking at ``peak``
    return [top, thread, heap]


def _walls(o: Outline, x: float, y: float) -> tuple[float, float]:
    """The columns of the ink nearest column ``x`` on its left and on its right in row ``y``
    (a glass's walls), ``o``'s box sides when there is none."""
    row = o.ink[min(max(int(y), 0), o.ink.shape[0] - 1)]
    cols = np.flatnonzero(row)
    left, right = cols[cols < x - o.line_width], cols[cols > x + o.line_width]
    return (float(left[-1] + 1) if left.size else o.box.x0, float(right[0]) if right.size else o.box.x1)

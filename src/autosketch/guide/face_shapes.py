"""What people add to a drawn face or head: glasses, eyebrows, a moustache, a beard, a beak,
a rooster's comb, and a scarf round the neck.

Each is laid out on the head's box H (w x h: ``Outline.head``, the largest space the ink
encloses near the top of the drawing) where a face's features are drawn: the eyes at
``EYE_ROW`` of h down and ``EYE_OFFSET`` of w either side of the middle (as the shape
drawer's eyes are), the nose below them.

- ``glasses``: a ring round each eye, ``LENS`` of w across, and a bridge between them;
- ``eyebrows``: a short arch over each eye, ``BROW_ROW`` of h down, ``BROW_SPAN`` of w long;
- ``moustache``: two curls out from under the nose, ``MOUSTACHE_ROW`` of h down, each
  ``MOUSTACHE_SPAN`` of w long, drooping at its tip;
- ``beard``: a U from both sides of the head at ``BEARD_TOP`` of h down round under the
  chin, ``BEARD_DROP`` of h below it;
- ``beak``: a pointed triangle out of the head's front, the side of the head away from the
  rest of the drawing (a bird's body), ``BEAK_LENGTH`` of w long and ``BEAK_DEPTH`` of h
  deep at its base, at the eyes' height;
- ``horn``: a unicorn's, one long narrow cone rising from the front of the head's top,
  ``HORN_LENGTH`` of h long, leaning ``HORN_LEAN`` forward, banded by its spiral;
- ``comb``: a rooster's, ``COMB_BUMPS`` rounded bumps standing in a row on the head's top
  outline over ``COMB_SPAN`` of its width, each as tall as it is wide; its head is the
  highest space the ink encloses (``Outline.top_space``: a rooster's head is small);
- ``scarf``: a band round the neck of an upright figure (a snowman, a person: the
  narrowest row of its main piece between ``NECK_ROWS`` of its height down), a line
  width wider than the neck each side and ``SCARF_BAND`` of its height deep, with an end
  hanging ``SCARF_END`` of its height down from its right side.
"""

from __future__ import annotations

import numpy as np

from autosketch.guide.freespace import ink_bbox
from autosketch.guide.plan import PlanItem
from autosketch.guide.shape_outline import Outline, arc, quadratic

# The eyes of a drawn face: two fifths down, a fifth of its width either side of the middle.
EYE_ROW = 0.4
EYE_OFFSET = 0.2
# A lens is a quarter of the face across (two of them and a bridge span most of it).
LENS = 0.26
# Eyebrows: a quarter down, each a sixth of the face long, arching a third of that.
BROW_ROW = 0.26
BROW_SPAN = 0.18
# A moustache under the nose (three fifths down), each half a fifth of the face long.
MOUSTACHE_ROW = 0.63
MOUSTACHE_SPAN = 0.2
# A beard from the cheeks (three fifths down) round a quarter of the face under the chin.
BEARD_TOP = 0.6
BEARD_DROP = 0.25
# A beak a third of the head long, a quarter of it deep where it leaves the head.
BEAK_LENGTH = 0.35
BEAK_DEPTH = 0.25


# A rooster's comb: three bumps over the middle two thirds of its head.
# A unicorn's horn is this share of the head's height long, its base this share of the
# head's width, rooted this share of the width in front of the top's middle, leaning this
# many degrees forward, with this many turns of its spiral drawn across it.
HORN_LENGTH = 0.55
HORN_BASE = 0.16
HORN_ROOT = 0.2
HORN_LEAN = 25.0
HORN_TURNS = 3
COMB_BUMPS = 3
COMB_SPAN = 0.66
# The neck is the narrowest row of an upright figure between these shares of its height
# down (below a head, above the waist); a scarf round it is this share of the height deep,
# its end hanging this share of it.
NECK_ROWS = (0.15, 0.6)
SCARF_BAND = 0.07
SCARF_END = 0.2


def _eye_centres(o: Outline) -> tuple[tuple[float, float], tuple[float, float]]:
    b = o.box
    cx, y = (b.x0 + b.x1) / 2, b.y0 + EYE_ROW * b.height
    return (cx - EYE_OFFSET * b.width, y), (cx + EYE_OFFSET * b.width, y)


def glasses(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    r = max(LENS * o.box.width / 2, 2 * o.line_width)
    (lx, y), (rx, _) = _eye_centres(o)
    lenses = [arc((x, y), (r, r), 0.0, 2 * np.pi, o.step) for x in (lx, rx)]
    if rx - lx > 2 * r:  # the bridge between them
        lenses.append(np.array([[lx + r, y], [rx - r, y]]))
    return lenses


def eyebrows(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    half = BROW_SPAN * b.width / 2
    y = b.y0 + BROW_ROW * b.height
    return [quadratic((x - half, y), (x, y - half * 2 / 3), (x + half, y), o.step) for x, _ in _eye_centres(o)]


def moustache(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx, y, span = (b.x0 + b.x1) / 2, b.y0 + MOUSTACHE_ROW * b.height, MOUSTACHE_SPAN * b.width
    return [
        quadratic((cx, y), (cx + sign * span * 0.6, y - span / 4), (cx + sign * span, y + span / 3), o.step)
        for sign in (-1, 1)
    ]


def beard(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    top, half = b.y0 + BEARD_TOP * b.height, b.width / 2
    depth = b.y1 - top + BEARD_DROP * b.height
    return [arc(((b.x0 + b.x1) / 2, top), (half, depth), 0.0, np.pi, o.step)]


def beak(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    whole = ink_bbox(o.ink) or b
    # The front: away from the rest of the drawing (the body behind the head).
    sign = 1 if (b.x0 + b.x1) / 2 >= (whole.x0 + whole.x1) / 2 else -1
    y = b.y0 + EYE_ROW * b.height + BEAK_DEPTH * b.height / 2
    root = o.side_at(y, sign)
    depth, length = BEAK_DEPTH * b.height, BEAK_LENGTH * b.width
    return [np.array([[root, y - depth / 2], [root + sign * length, y], [root, y + depth / 2]])]


def scarf(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    piece = o.main_piece()
    b = piece.box
    rows = np.arange(int(b.y0 + NECK_ROWS[0] * b.height), int(b.y0 + NECK_ROWS[1] * b.height) + 1)
    cols = piece.ink[rows, int(b.x0) : int(np.ceil(b.x1))]
    inked = cols.any(axis=1)
    if not inked.any():
        return []
    widths = np.where(inked, cols.shape[1] - np.argmax(cols[:, ::-1], axis=1) - np.argmax(cols, axis=1), np.inf)
    y = float(rows[int(np.argmin(widths))])
    left, right = piece.side_at(y, -1) - o.line_width, piece.side_at(y, 1) + o.line_width
    depth = SCARF_BAND * b.height
    top, low = y - depth / 2, y + depth / 2
    band = np.array([[left, top], [right, top], [right, low], [left, low], [left, top]])
    end = right - 2 * o.line_width
    tail = np.array([[end, low], [end + o.line_width, low + SCARF_END * b.height],
                     [end + 3 * o.line_width, low + SCARF_END * b.height], [end + 2 * o.line_width, low]])  # fmt: skip
    return [band, tail]


def comb(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    o = o.top_space()  # the head: the highest space the ink encloses, however small
    b = o.box
    span = COMB_SPAN * b.width
    r = span / (2 * COMB_BUMPS)
    left = (b.x0 + b.x1) / 2 - span / 2
    bumps = []
    for k in range(COMB_BUMPS):
        x = left + r * (2 * k + 1)
        base = min(o.highest_at(x - r), o.highest_at(x + r))
        bumps.append(arc((x, base), (r, 2 * r), np.pi, 2 * np.pi, o.step))
    return [np.concatenate(bumps)]


def horn(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    whole = ink_bbox(o.ink) or b
    sign = 1 if (b.x0 + b.x1) / 2 >= (whole.x0 + whole.x1) / 2 else -1  # the front, as the beak's
    x = (b.x0 + b.x1) / 2 + sign * HORN_ROOT * b.width
    half = HORN_BASE * b.width / 2
    lean = np.deg2rad(HORN_LEAN)
    axis = np.array([sign * np.sin(lean), -np.cos(lean)])
    across = np.array([-axis[1], axis[0]])
    root = np.array([x, o.highest_at(x)])
    tip = root + HORN_LENGTH * b.height * axis
    cone = np.array([root - half * across, tip, root + half * across])
    bands = [
        np.array([base - width * across, base + width * across + 0.4 * width * axis])
        for base, width in (
            (root + (tip - root) * t, half * (1 - t)) for t in np.arange(1, HORN_TURNS + 1) / (HORN_TURNS + 1)
        )
    ]
    return [cone, *bands]

"""The own-strokes drawer: a part the drawing already holds a sibling of, mirrored from the
user's own ink.

People draw paired parts as mirror images of each other: a butterfly's second wing, a
figure's other arm, ear or eye, a bicycle's front wheel across the frame from the back
one. When the plan asks for such a part (``PlanItem.sibling``), the drawing's ink is
reflected about each vertical line through its box. A line is a symmetry of the drawing
that adds the part when its reflection is explained: all of the drawing's ink but a
part's worth (``MIN_NEW_SHARE``) lands either back on the user's own (within
``near_radius`` of it) or, off it, inside the part's plan box; at least
``MIN_ON_OWN`` of it lands on the user's ink (the sibling is fixed to what is drawn), and
what it adds off the user's ink is part-sized (at least ``MIN_NEW_SHARE`` of the ink). Of
those lines, the one that lays the most ink back on the user's own is the drawing's
symmetry line (a body between wings, a face's centre, a frame between wheels). A line
through one part alone (a wing mirrored onto itself) sends the rest of the drawing out
of the box or off the canvas: unexplained, so no candidate. The added ink,
in the user's own line (the render's grey values, mirrored), is the guide for that part:
no stroke can be more in the user's style.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.ndimage import label

from autosketch.guide.doodle_fit import HIT_FRAC
from autosketch.guide.freespace import dilate
from autosketch.guide.plan import KEEP_SHARE, PAIRED_PARTS, Plan
from autosketch.guide.prompt import singular
from autosketch.guide.repeat import repeat_part

# What a mirrored sibling must add, as a share of the drawing's ink: a part smaller than a
# twentieth of what is drawn (an eye of a face is about that) is a detail, not a sibling.
MIN_NEW_SHARE = 0.05
# A mirror line that lays less than this share of the reflected ink on the user's own is
# no symmetry of the drawing: the mirrored ink would float free of it. A fifth: what the
# two sides share may be little more than one line (a butterfly's body) against a wing.
MIN_ON_OWN = 0.2
# A reflected line within this many line widths of the user's, or within the hit radius
# (``doodle_fit.HIT_FRAC`` of the canvas diagonal: two drawings of one shape differ by
# about that), is the same line: the two sides of a hand drawing are never exact mirrors.
NEAR_WIDTHS = 2.0


@dataclass(frozen=True, eq=False)
class Mirrored:
    """A sibling drawn by reflection.

    Attributes:
        axis: the mirror line's x, canvas pixels.
        on_own: the share of the reflected ink that lies on the user's ink.
        added: (H, W) bool, the reflected ink off the user's, inside the part's box.
        image: (H, W, 3) float32, the added ink in the user's grey values, on white.
    """

    axis: float
    on_own: float
    added: np.ndarray
    image: np.ndarray


def mirror_sibling(
    render: np.ndarray, ink: np.ndarray, box: tuple[float, float, float, float], line_width: float
) -> Mirrored | None:
    """The user's drawing mirrored to draw a sibling part inside ``box``, or None when no
    vertical mirror line is a symmetry of the drawing that adds the part there.

    Args:
        render: (H, W, 3) float in [0, 1], the input on white.
        ink: (H, W) bool, the input's ink.
        box: the part's plan box (x0, y0, x1, y1), canvas pixels.
        line_width: the input's line width, pixels.
    """
    ink = np.asarray(ink, dtype=bool)
    height, width = ink.shape
    total = int(ink.sum())
    if total == 0:
        return None
    near = dilate(ink, near_radius(ink.shape, line_width))
    inside = np.zeros_like(ink)
    x0, y0, x1, y1 = (int(round(v)) for v in box)
    inside[max(y0, 0) : max(y1, 0), max(x0, 0) : max(x1, 0)] = True
    columns = np.nonzero(ink.any(axis=0))[0]
    xs = np.arange(width)
    pieces = _pieces(ink)
    best: tuple[int, int, float, np.ndarray] | None = None
    # The mirror line x = k / 2 (pixel centres at +0.5): column x goes to k - 1 - x.
    for k in range(2 * int(columns[0]) + 1, 2 * int(columns[-1]) + 2):
        reflected = _reflect(ink, k, xs)
        landed = int(reflected.sum())
        own = int((reflected & near).sum())
        placed = int((reflected & ~near & inside).sum())
        if not landed or own < MIN_ON_OWN * landed or own + placed < (1.0 - MIN_NEW_SHARE) * total:
            continue
        if best is not None and own <= best[0]:
            continue
        added = _sibling_ink(pieces, k, xs, near, ink) & inside
        if added.sum() >= MIN_NEW_SHARE * total:
            best = (own, k, own / landed, added)
    if best is None:
        return None
    _, k, on_own, added = best
    grey = np.ones_like(np.asarray(render, dtype=np.float32))
    mirrored = _reflect(np.asarray(render, dtype=np.float32), k, xs, fill=1.0)
    grey[added] = mirrored[added]
    return Mirrored(axis=k / 2.0, on_own=round(on_own, 4), added=added, image=grey)


def _pieces(ink: np.ndarray) -> list[np.ndarray]:
    """The ink's pieces: (H, W) bool masks of its connected components (8-connected)."""
    labels, count = label(ink, structure=np.ones((3, 3), bool))
    return [labels == piece for piece in range(1, count + 1)]


def _sibling_ink(pieces: list[np.ndarray], k: int, xs: np.ndarray, near: np.ndarray, ink: np.ndarray) -> np.ndarray:
    """(H, W) bool: the mirror about x = k / 2 of each piece of the user's ink whose mirror
    lands mostly (``KEEP_SHARE``) off the user's ink (``near``): a drawn part whose sibling
    is missing, drawn whole up to the user's lines it crosses (a wheel over its frame). A
    piece whose mirror lands mostly on the ink is shared by the two sides (a face's
    outline): its slivers off the ink are the sides' hand-drawn differences."""
    added = np.zeros_like(near)
    for piece in pieces:
        mirrored = _reflect(piece, k, xs)
        landed = int(mirrored.sum())
        if landed and (mirrored & near).sum() < KEEP_SHARE * landed:
            added |= mirrored
    return added & ~ink


def near_radius(size: tuple[int, ...], line_width: float) -> int:
    """Pixels within which a mirrored line is the user's own (``NEAR_WIDTHS``, ``HIT_FRAC``)."""
    return max(1, int(np.ceil(max(NEAR_WIDTHS * line_width, HIT_FRAC * float(np.hypot(size[0], size[1]))))))


def _reflect(image: np.ndarray, k: int, xs: np.ndarray, fill: float | bool = False) -> np.ndarray:
    """``image`` (H, W, ...) mirrored about the line x = k / 2: column x to column k - 1 - x;
    columns the reflection leaves empty hold ``fill``."""
    target = k - 1 - xs
    valid = (target >= 0) & (target < len(xs))
    out = np.full_like(image, fill)
    out[:, target[valid]] = image[:, xs[valid]]
    return out


# The source a plan item drawn by this drawer is given (``PlanItem.source``).
OWN_STROKES = "your own strokes"


def draw_siblings(plan: Plan, render: np.ndarray, ink: np.ndarray, line_width: float):
    """Each sibling item of ``plan`` that a mirror of the drawing adds (``mirror_sibling``:
    a paired part), else that copies of a part the drawing repeats add (``repeat.repeat_part``:
    "three more windows").

    Returns:
        (plan, layer, report): the plan with those items' ``source`` saying so, their added
        ink on white ((H, W, 3) float32, None when none was drawn), and per item drawn
        its ``what`` and its mirror line and share on the user's ink, or where its copies went.
    """
    items, layers, report = [], [], []
    for item in plan.items:
        if not item.sibling or item.box is None:
            items.append(item)
            continue
        paired = singular(item.what.split()[-1]) in PAIRED_PARTS
        done = mirror_sibling(render, ink, item.box, line_width) if paired else None
        if done is not None:
            items.append(replace(item, source=f"{OWN_STROKES}, mirrored about x = {done.axis:g} px"))
            layers.append(done.image)
            report.append({"what": item.what, "axis_px": done.axis, "on_own": done.on_own,
                           "pixels": int(done.added.sum())})  # fmt: skip
            continue
        copies = repeat_part(render, ink, item.box, item.count or 1, line_width)
        if copies is None:
            items.append(item)
            continue
        items.append(replace(item, source=f"{OWN_STROKES}, repeated {len(copies.slots)} ×"))
        layers.append(copies.image)
        report.append({"what": item.what, "copies_at_px": [[round(x, 1), round(y, 1)] for x, y in copies.slots],
                       "pixels": int(copies.added.sum())})  # fmt: skip
    layer = np.minimum.reduce(layers) if layers else None
    return replace(plan, items=tuple(items)), layer, report

"""Placing clip-art objects in the free space of a canvas, away from the input ink.

Rules (all sizes in pixels, S = the canvas's shorter side):

- *Free space* (``freespace``) is the canvas minus the input ink dilated by ``margin`` (a square
  neighbourhood), minus a border of ``margin``, minus the regions the drawing encloses
  (the inside of a drawn house is not free: only space connected to the canvas edge
  is); a box may not cover anything else, nor come within ``gap`` of a placed box.
- *The drawing* is the box of the input's ink without its ground marks (a ground line,
  waves: ``ground_marks``), what the objects stand beside; the ground line is its lowest
  ink row.
- *Size*: an object's box is ``relative_height × R`` tall, where R is the input
  drawing's height clamped to [0.25 S, 0.6 S], so a tree stands about as tall as the
  house that is drawn and the sun is a third of that; on a blank canvas the tallest
  object stands 0.4 S and the others keep their heights relative to it; the width follows the icon's aspect; no side exceeds 0.5 S. An object (or group) may
  shrink by 15 % steps down to ``min_side``: to fit at all, or to stand in a much
  better place (each step costs ``SHRINK_COST`` × the size given up, against the
  place costs below).
- *Relations* ("X under Y": X's box below Y's, centred; "left of"/"right of": side by
  side, bottoms aligned; "above" and "on"; "next to": right of Y, else left; "in": X's
  box centred on Y's; "X holding Y": Y beside X's upper half, overlapping X's box by a
  quarter of Y's width) make groups that are laid out together, then placed as one
  rectangle; a relation to the existing drawing restricts where the group may go (left
  or right of the middle of the drawing's bounding box, wholly above or below it (``OVER``,
  above what the prompt names: also over its columns); "on":
  above it, over its columns, within 0.3 of its larger side (``UNDERSIDE``: the same
  below it, for legs and wheels); "in": inside its box; ``HELD_BY``: beside it at the
  height of its upper half; beside it, overlapping its rows, for "next to" and the
  others), shrinking it down to ``min_side`` if that is what it takes, else it goes
  elsewhere with a note. A group that fits nowhere at its smallest is split into its
  objects, and its relations are reported as dropped. After placing, a ground object
  that is only *under* others drops down to the ground line if the way is free.
- *Where*, among the allowed places: ground objects (trees, houses, people, animals)
  stand with their bottom on the drawing's lowest ink row (the ground line) and near
  the drawing, and are set down onto the line at the end (``_stand``: the clearance
  from the ink would leave them floating ``margin`` above it); sky objects (sun, moon, clouds, birds, aircraft) go high and away from the
  drawing's centre line, except that one ``OVER`` the drawing keeps close over its
  middle, one *on* it rests on its peak (the column of its highest ink: a star on a
  tree), and one *next to* it (or left or right of it) keeps close beside it at its
  height, in the sky too; others stay near the drawing. A relation to a drawn thing of the sky that the
  prompt names ("a cloud next to the sun") is to ``sky_thing``, not the whole scene; one on,
  in, under or over a drawn thing it names ("an apple on the plate") is to ``main_thing``,
  the scene's largest piece less the lines across it (a table's edge, a horizon), and an
  object sized against that thing (``LayoutItem.against_drawn``) takes its height from it. Places crowding other objects
  cost more; a small seeded jitter breaks ties, so a seed fixes the layout.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.ndimage import binary_fill_holes, label

from autosketch.errors import InputError
from autosketch.guide.freespace import Box, box_sums, fill_box, free_space, ink_bbox, integral, pieces
from autosketch.guide.ground_marks import bottom_line, peel_ground
from autosketch.guide.prompt import (
    ABOVE,
    BELOW,
    BETWEEN,
    BOTTOM_LEFT,
    CORNERS,
    DRAWING,
    HOLDING,
    IN,
    LEFT_OF,
    NEXT_TO,
    ON,
    RIGHT_OF,
    TOP_LEFT,
    TOP_RIGHT,
)

GROUND, SKY, FREE = "ground", "sky", "free"
# Layout kinds besides the prompt's: X HELD_BY Y is Y HOLDING X (X beside Y's upper half,
# overlapping it); X UNDERSIDE Y: just below Y, under its columns (legs, wheels: parts);
# X OVER the drawing: above what the prompt names as drawn, close over its columns ("a
# bird above the boat"; "in the sky" is plain ABOVE: anywhere high); X HANGING from the
# drawing: its top just under the drawing's highest ink over it (socks on a washing line).
HELD_BY, UNDERSIDE, OVER, HANGING = "held_by", "underside", "over", "hanging"
# An anchor besides the prompt's: the drawn thing in the drawing's sky ("a cloud next to the
# drawn sun" in a scene with hills), ``sky_thing``; the whole drawing when there is none.
DRAWN_SKY = -2
# ... and the drawn thing the prompt names that others rest on, in or under ("an apple on the
# plate" laid by a knife and fork under a table's edge): ``main_thing``.
DRAWN_MAIN = -3
# A piece of ink at least this share of the canvas wide and at most SCENE_LINE_FLATNESS as tall
# as it is wide is a line across the scene (a horizon, a table's edge, the ground), no thing.
SCENE_LINE_SHARE = 0.75
SCENE_LINE_FLATNESS = 0.1
# A drawn figure's hands are its ink's furthest reach sideways between these shares of its
# height from its top: below a head (the top fifth, a head a figure's fifth to seventh) and
# above its legs and a skirt's hem (from two thirds down).
HAND_ROWS = (0.2, 0.65)
# A figure drawn into a scene (a climber on a mountain): its head is a space its ink
# encloses, round (no more than this much wider than tall, or taller than wide) and under
# this share of the scene's height; the figure spans this many head heights above the head
# (a raised hand), to each side (its arms) and below it (a body and legs, a head's seven).
HEAD_ROUNDNESS = 1.6
FIGURE_SHARE = 0.25
# ... and at least this share of the scene's area (a thirtieth of its side each way): the
# slit between a cap's peak and an eye is no head.
MIN_HEAD_SHARE = 0.001
FIGURE_HEADS = (2.0, 3.0, 7.0)
# ... and is drawn into the scene when that box is under this share of the scene's: a figure
# that fills its drawing (a batter, a man in the dark) is the drawing itself.
FIGURE_AREA = 0.5
# Beside a figure's head, ink reaching this many times as far to one side as to the other
# is a raised hand (a head or a hat is about as wide each way, within a line or two).
RAISED_REACH = 1.5
# How much a held thing's grip (its bottom, or top if it hangs) away from the nearest hand
# costs, per canvas side: more than a ground object's standing off the ground line (2.0).
HAND_COST = 3.0
_AROUND = "around"  # the anchor of IN, placed for its subject
_INVERSE = {
    LEFT_OF: RIGHT_OF, RIGHT_OF: LEFT_OF, ABOVE: BELOW, BELOW: ABOVE, NEXT_TO: NEXT_TO, ON: BELOW,
    IN: _AROUND, _AROUND: IN, HOLDING: HELD_BY, HELD_BY: HOLDING, BETWEEN: NEXT_TO, UNDERSIDE: ON, OVER: BELOW,
    HANGING: ABOVE,
}  # fmt: skip
_SHRINK = 0.85
# Cost of shrinking an object to ``scale`` is SHRINK_COST × (1 - scale); for scale, a
# ground object standing 0.1 S off the ground line costs 0.2 (see _best_position).
SHRINK_COST = 1.2
# Below this scale an object is shrunk only if it fits nowhere larger (or only there
# honours its relation to the drawing).
_COMFORT_SCALE = 0.5
# Added to a place's cost when it breaks the group's relation to the drawing.
_UNHONOURED_COST = 5.0


@dataclass(frozen=True)
class LayoutItem:
    """An object to place.

    Attributes:
        label: what it is, for messages ("tree").
        aspect: width / height of its ink.
        relative_height: box height as a fraction of the drawing's (clamped) height.
        zone: "ground", "sky" or "free" (see the module docstring).
        hangs: held by a drawn figure, its top is at the hand (a bag, a bucket); else its
            bottom (a balloon's string, an umbrella's handle, a flag's pole).
        against_drawn: ``relative_height`` is a share of the drawn thing it was sized
            against: of the scene's main piece's height where it rests on, in or under it
            (``DRAWN_MAIN``), not of the drawing's.
    """

    label: str
    aspect: float
    relative_height: float
    zone: str = FREE
    against_drawn: bool = False
    hangs: bool = False  # held, it hangs from the hand (a bag); else it rises from it (a balloon)


@dataclass
class Layout:
    """Where each item went (``boxes[i]`` for ``items[i]``) and what could not be honoured;
    ``grips[i]``: the drawn figure's hand (x, y) pixels that holds item i (nearest its grip),
    None for an item nobody drawn holds (empty when nothing is held)."""

    boxes: list[Box]
    notes: list[str] = field(default_factory=list)
    grips: list[tuple[float, float] | None] = field(default_factory=list)


def reference_height(drawing: Box | None, height: int, width: int) -> float:
    """R of the module docstring: the drawing's height clamped to [0.25 S, 0.6 S]."""
    s = min(height, width)
    if drawing is None:
        return 0.4 * s
    return float(np.clip(drawing.height, 0.25 * s, 0.6 * s))


def layout_objects(
    items: list[LayoutItem],
    relations: list[tuple[int, str, int]],
    ink: np.ndarray,
    *,
    margin: float,
    gap: float,
    min_side: float,
    seed: int = 0,
    allowed: np.ndarray | None = None,
) -> Layout:
    """Place ``items`` in the free space of ``ink`` (see the module docstring).

    Args:
        items: the objects, in prompt order.
        relations: (subject, kind, anchor) with indices into ``items``, anchor ``DRAWING``
            (-1) for the existing drawing; kinds from ``autosketch.guide.prompt``.
        ink: (H, W) bool, True on input ink.
        margin: clearance from input ink and the canvas border, pixels.
        gap: clearance between placed objects, pixels.
        min_side: no object's box is shrunk below this on its longer side, pixels.
        seed: fixes the tie-breaking jitter.
        allowed: (H, W) bool, where objects may go (a region), None: anywhere.

    Raises:
        InputError: some object does not fit anywhere, even at its smallest.
    """
    h, w = ink.shape
    s = min(h, w)
    whole = ink_bbox(ink)
    # What the objects go beside (not the ground line under it), and the row things stand on.
    things, ground_row = peel_ground(ink)
    drawing = ink_bbox(things)
    # The column of the drawing's peak, where a thing set on top of it rests (a star on a tree).
    peak_x = None if drawing is None else float(np.flatnonzero(things[int(drawing.y0)]).mean()) + 0.5
    ref = reference_height(drawing, h, w)
    # No object is larger than half the space it may go in: the canvas, or the region.
    space = ink_bbox(allowed) if allowed is not None else None
    room = s if space is None else min(s, space.width, space.height)
    # With no drawing to size them against, the tallest object stands the reference height.
    unit = ref if drawing is not None or not items else ref / max(max(i.relative_height for i in items), 1e-3)
    # A drawn figure holding things is the scene's main piece (not the rain around her).
    held = {a for a, k, b in relations if k == HELD_BY and b == DRAWING}
    # "the lily pad on the left": the main piece is the one on that side (DRAWN_MAIN, side, DRAWING)
    side = next((k for a, k, b in relations if a == DRAWN_MAIN and b == DRAWING), None)
    found = main_piece(things, margin, side) if any(b == DRAWN_MAIN for _, _, b in relations) or held else None
    main, main_ink = (None, things) if found is None else found
    scene = main if main is not None else drawing
    if held and scene is not None:
        main = figure_in(main_ink, scene)  # a climber on his mountain holds it, not the mountain
    on_main = {a for a, _, b in relations if b == DRAWN_MAIN and main is not None}
    holder = main if main is not None else drawing

    def reference(i: int, item: LayoutItem) -> float:
        """The height item i is sized against: what holds it or what it is set by, else R."""
        if item.against_drawn and i in held and holder is not None:
            return holder.height
        if item.against_drawn and i in on_main and main is not None:
            return main.height
        return unit

    sizes = [_item_size(item, reference(i, item), room) for i, item in enumerate(items)]
    notes: list[str] = []
    item_relations = [(a, k, b) for a, k, b in relations if 0 <= a < len(items) and 0 <= b < len(items)]
    drawing_relations: dict[int, str] = {}
    sky = sky_thing(things, margin) if any(b == DRAWN_SKY for _, _, b in relations) else None
    anchors: dict[int, Box] = {}  # the drawn thing a subject is placed against, when not the drawing
    for a, k, b in relations:
        if b in (DRAWING, DRAWN_SKY, DRAWN_MAIN) and 0 <= a < len(items):
            if drawing is None:
                notes.append(f"'{items[a].label}' {k.replace('_', ' ')} the drawing: there is no drawing; ignored")
            else:
                drawing_relations.setdefault(a, k)
                if b == DRAWN_SKY and sky is not None:
                    anchors.setdefault(a, sky)
                if (b == DRAWN_MAIN or a in held) and main is not None:
                    anchors.setdefault(a, main)
    groups = _groups(len(items), item_relations)
    free = free_space(ink, round(margin))
    # In or under a drawn thing the prompt names may be inside what it walls off (a fish in the
    # bowl; slippers under a bed, whose legs and the floor enclose the space under it).
    in_named = {a for a, k, b in relations if k in (IN, BELOW) and b == DRAWN_MAIN}
    free_inside = free_space(ink, round(margin), enclosures=True) if in_named else free
    if allowed is not None:
        free &= allowed
        free_inside = free_inside & allowed
    blocked, blocked_inside = ~free, ~free_inside
    # Things stand on the drawing's ground line, else on its lowest ink (a path may run on
    # down in front of the line: what stands is set on the line, not at the path's end).
    # A bottom line the peel keeps (a mushroom's cap spans it) is still what things stand on
    # when all the rest stands above it (a car's underside is no ground: its wheels go lower).
    above, line_top = bottom_line(ink) if ground_row is None else (ink, None)
    rest = ink_bbox(above)
    if line_top is not None and (rest is None or rest.y1 > line_top + 2.0 * margin):  # as _stand
        line_top = None
    ground_y = next((y for y in (ground_row, line_top) if y is not None), whole.y1 if whole is not None else 0.85 * h)
    rng = np.random.default_rng(seed)
    boxes: list[Box | None] = [None] * len(items)
    # Larger groups first: they are the hardest to fit.
    order = sorted(
        range(len(groups)), key=lambda g: (-len(groups[g]), -max(sizes[i][0] * sizes[i][1] for i in groups[g]))
    )
    queue = [groups[g] for g in order]
    while queue:
        members = queue.pop(0)
        local, dropped = _arrange(members, sizes, item_relations, items, gap)
        notes.extend(dropped)
        anchor = next((anchors[i] for i in members if i in anchors), None)
        target = drawing if anchor is None else anchor
        placed = _place_group(
            members,
            local,
            items,
            blocked_inside if any(i in in_named for i in members) else blocked,
            boxes,
            target,
            None
            if target is None
            else envelope(
                _outlined(main_ink if anchor is main else things, members, drawing_relations, ground_row is None),
                target,
            ),
            peak_x if anchor is None else anchor.center[0],
            drawing_relations,
            ground_y,
            gap,
            margin,
            min_side,
            rng,
            notes,
        )
        if placed is None:
            if len(members) > 1:
                labels = ", ".join(f"'{items[i].label}'" for i in members)
                notes.append(f"{labels} do not fit together; placed separately, their relations dropped")
                queue = [[i] for i in members] + queue
                continue
            item = items[members[0]]
            raise InputError(
                f"no free space for '{item.label}': the canvas has no empty area of at least "
                f"{min_side:.0f}×{min_side:.0f} px away from the drawing. Give a guidance image instead "
                "(the image guide, path=FILE), use the controlnet guide, or ask for fewer objects"
            )
        for i, box in zip(members, placed):
            boxes[i] = box
        _settle(members, boxes, items, item_relations, blocked, ground_y, gap)
    if drawing is not None:
        resting = frozenset(a for a, k in drawing_relations.items() if k == ON)
        hanging = frozenset(a for a, k in drawing_relations.items() if k == HANGING)
        _stand(boxes, items, ink, ground_y, margin, resting, hanging)
    placed = [b for b in boxes if b is not None]
    if not held or holder is None:
        return Layout(placed, notes)
    hands = envelope(main_ink, holder).hands
    return Layout(placed, notes, [_grip(boxes[i], items[i], hands) if i in held else None for i in range(len(items))])


def _grip(box: Box | None, item: LayoutItem, hands: tuple[tuple[float, float], ...]) -> tuple[float, float] | None:
    """The hand nearest a held box's grip (its bottom's middle, its top's when it hangs)."""
    if box is None or not hands:
        return None
    grip = (box.center[0], box.y0 if item.hangs else box.y1)
    return min(hands, key=lambda hand: float(np.hypot(hand[0] - grip[0], hand[1] - grip[1])))


def sky_thing(things: np.ndarray, margin: float) -> Box | None:
    """The box of the drawn thing in the drawing's sky: of the pieces of ``things`` ((H, W)
    bool, the ink without its ground marks; pieces joined within ``margin``: a sun's rays
    with its disc), the largest that lies wholly in the upper half of their box, when
    there are other pieces too; None otherwise."""
    _, boxes = pieces(things, round(margin))
    whole = ink_bbox(things)
    if len(boxes) < 2 or whole is None:
        return None
    middle = (whole.y0 + whole.y1) / 2
    return max((b for b in boxes if b.y1 <= middle), key=lambda b: b.width * b.height, default=None)


@dataclass(frozen=True)
class Envelope:
    """A drawn thing's outline seen from above and below: per canvas column, the row of its
    highest (``top``) and lowest (``low``) ink; NaN in columns it has no ink in. (W,) float64.
    ``hands``: where a figure drawn so holds things, (x, y) pixels: its ink's furthest reach
    to the left and to the right in the rows of ``HAND_ROWS`` of its height (an arm's tip),
    or, when it raises one beside its head (``RAISED_REACH``), that hand alone: a figure
    drawn with a hand up holds a thing up in it."""

    top: np.ndarray
    low: np.ndarray
    hands: tuple[tuple[float, float], ...] = ()

    def over(self, x0: np.ndarray, x1: np.ndarray, lowest: bool) -> tuple[np.ndarray, np.ndarray]:
        """Over each span of columns [x0, x1) (arrays alike): the highest top row (or, with
        ``lowest``, the lowest low row) of the thing's ink there, NaN where it has none, and
        whether the span's middle column has its ink."""
        rows = self.low if lowest else self.top
        w = len(rows)
        x0, x1 = np.broadcast_arrays(np.asarray(x0, dtype=np.float64), np.asarray(x1, dtype=np.float64))
        # The candidates of a layout share a few spans (one per column of corners): each once.
        spans, back = np.unique(np.stack([x0.ravel(), x1.ravel()], axis=1), axis=0, return_inverse=True)
        found = np.full(len(spans), np.nan)
        for k, (a, b) in enumerate(np.clip(spans, 0, w).astype(int)):
            part = rows[a : max(b, a + 1)]
            if np.isfinite(part).any():
                found[k] = np.nanmax(part) if lowest else np.nanmin(part)
        middle = np.clip(((x0 + x1) / 2.0).astype(int), 0, w - 1)
        return found[back.ravel()].reshape(x0.shape), np.isfinite(rows[middle])

    def support(self, left: np.ndarray, bottom: np.ndarray, width: float, reach: float) -> np.ndarray:
        """What a rectangle resting there stands on: the share of the columns under each
        [left, left + width) whose highest ink lies within ``reach`` rows of its ``bottom``
        (arrays alike; a laptop on a desk: all, on the pencil cup beside it: a few)."""
        count = max(int(round(width)), 1)
        cols = np.clip(np.asarray(left, dtype=np.int64)[..., None] + np.arange(count), 0, len(self.top) - 1)
        near = np.abs(self.top[cols] - np.asarray(bottom)[..., None]) <= reach  # NaN: no ink, not near
        return near.mean(axis=-1)


def figure_in(things: np.ndarray, box: Box) -> Box:
    """The box of the figure drawn into the scene in ``box`` (a climber on a mountain top):
    around its head, the highest space the ink encloses that is round (``HEAD_ROUNDNESS``)
    and small against the scene (under ``FIGURE_SHARE`` of its height, over
    ``MIN_HEAD_SHARE`` of its area), from
    ``FIGURE_HEADS`` head heights above the head (a raised hand) to as many below it (the
    legs) and as many to each side (its arms); ``box`` itself when no head is so small."""
    x0, y0, x1, y1 = int(box.x0), int(box.y0), int(np.ceil(box.x1)), int(np.ceil(box.y1))
    inside = np.zeros_like(things)
    inside[y0:y1, x0:x1] = things[y0:y1, x0:x1]
    holes, count = label(binary_fill_holes(inside) & ~inside)
    heads = []
    for k in range(1, count + 1):
        found = ink_bbox(holes == k)
        if found is None or found.height > FIGURE_SHARE * box.height:
            continue
        big_enough = found.width * found.height >= MIN_HEAD_SHARE * box.width * box.height
        if big_enough and 1 / HEAD_ROUNDNESS <= found.width / max(found.height, 1.0) <= HEAD_ROUNDNESS:
            heads.append(found)
    if not heads:
        return box
    head = min(heads, key=lambda b: b.y0)
    size = max(head.height, head.width)
    cx = head.center[0]
    figure = Box(
        max(box.x0, cx - FIGURE_HEADS[1] * size),
        max(box.y0, head.y0 - FIGURE_HEADS[0] * size),
        min(box.x1, cx + FIGURE_HEADS[1] * size),
        min(box.y1, head.y1 + FIGURE_HEADS[2] * size),
    )
    # a figure drawn into a scene is a small part of it; one that fills it is the drawing
    return figure if figure.width * figure.height < FIGURE_AREA * box.width * box.height else box


def envelope(things: np.ndarray, box: Box) -> Envelope:
    """The ``Envelope`` of the ink of ``things`` ((H, W) bool) inside ``box``."""
    h, w = things.shape
    inside = np.zeros_like(things)
    y0, y1 = max(int(box.y0), 0), min(int(np.ceil(box.y1)) + 1, h)
    x0, x1 = max(int(box.x0), 0), min(int(np.ceil(box.x1)) + 1, w)
    inside[y0:y1, x0:x1] = things[y0:y1, x0:x1]
    inked = inside.any(axis=0)
    top = np.where(inked, np.argmax(inside, axis=0), np.nan).astype(np.float64)
    low = np.where(inked, h - 1 - np.argmax(inside[::-1], axis=0), np.nan).astype(np.float64)
    hands: list[tuple[float, float]] = []
    rows = np.flatnonzero(inside.any(axis=1))
    if rows.size:
        a, b = rows[0] + HAND_ROWS[0] * (rows[-1] - rows[0]), rows[0] + HAND_ROWS[1] * (rows[-1] - rows[0])
        band = inside.copy()
        band[: int(np.ceil(a))] = band[int(b) + 1 :] = False
        ys, xs = np.nonzero(band)
        if xs.size:
            for pick in (np.argmin(xs), np.argmax(xs)):
                hands.append((float(xs[pick]), float(ys[pick])))
        raised = _raised_hand(inside, rows[0], a)
        if raised is not None:
            hands = [raised]
    return Envelope(top, low, tuple(hands))


def _raised_hand(inside: np.ndarray, top: int, neck: float) -> tuple[float, float] | None:
    """A hand raised beside the head: in the rows from the top to the ``neck``, the ink of
    the figure (the largest piece, not a star beside it) on one side of the head's middle
    column (the middle of the largest space the ink encloses above the neck, else the median
    of the ink below it) reaches ``RAISED_REACH`` times as far as on the other (a head, a hat, a
    cap's peak is about even); its furthest point then. None when there is none."""
    pieces, count = label(inside, structure=np.ones((3, 3), bool))
    if count > 1:
        sizes = np.bincount(pieces.ravel())[1:]
        inside = pieces == int(np.argmax(sizes)) + 1
    ys, xs = np.nonzero(inside[top : int(np.ceil(neck)) + 1])
    below = np.nonzero(inside[int(np.ceil(neck)) + 1 :])[1]
    if not xs.size or not below.size:
        return None
    # the head's middle: of the largest space the ink encloses whose middle is above the neck
    # (a face), else of the body below it (an arm hanging at one side moves that; a cap's
    # peak is no raised hand)
    holes, count = label(binary_fill_holes(inside) & ~inside)
    faces = [(int(rows.size), float(cols.mean())) for rows, cols in
             (np.nonzero(holes == k) for k in range(1, count + 1)) if rows.mean() <= neck]  # fmt: skip
    middle = max(faces)[1] if faces else float(np.median(below))
    left, right = middle - xs.min(), xs.max() - middle
    if max(left, right) < RAISED_REACH * max(min(left, right), 1.0):
        return None
    k = int(np.argmin(xs)) if left > right else int(np.argmax(xs))
    return float(xs[k]), float(ys[k] + top)


def _outlined(ink: np.ndarray, members: list[int], drawing_relations: dict[int, str], unpeeled: bool) -> np.ndarray:
    """The ink a group's outline is taken from: without its bottom line when the group goes
    under the drawn thing and no ground line was peeled off it (``unpeeled``;
    ``ground_marks.bottom_line``: a mouse under a mushroom stands on the line, under the cap)."""
    if unpeeled and any(drawing_relations.get(i) == BELOW for i in members):
        return bottom_line(ink)[0]
    return ink


def main_thing(things: np.ndarray, margin: float) -> Box | None:
    """The box of the drawn thing others rest on, in or under (``main_piece``), None when the
    drawing is one piece and no line across it."""
    found = main_piece(things, margin)
    return None if found is None else found[0]


def main_piece(things: np.ndarray, margin: float, side: str | None = None) -> tuple[Box, np.ndarray] | None:
    """The drawn thing others rest on, in or under, and its own ink ((H, W) bool): of the
    pieces of ``things`` ((H, W) bool, the ink without its ground marks; pieces joined within
    ``margin``) less the lines across the scene (``SCENE_LINE_SHARE``), the largest box (not
    the tuft of grass under a mushroom's cap, inside that box), of those whose middle is in
    the canvas's ``side`` half when one is named (LEFT_OF, RIGHT_OF: "the lily pad on the
    left") and any is; None when the drawing is one piece and no such line."""
    labels, boxes = pieces(things, round(margin))
    width = things.shape[1]
    kept = [k for k, b in enumerate(boxes)
            if not (b.width >= SCENE_LINE_SHARE * width and b.height <= SCENE_LINE_FLATNESS * b.width)]  # fmt: skip
    if not kept or (len(kept) == len(boxes) and len(kept) < 2):
        return None
    halves = {LEFT_OF: lambda b: b.center[0] < width / 2, RIGHT_OF: lambda b: b.center[0] > width / 2}
    if side in halves:
        kept = [k for k in kept if halves[side](boxes[k])] or kept
    k = max(kept, key=lambda j: boxes[j].width * boxes[j].height)
    return boxes[k], things & (labels == k + 1)


def _stand(
    boxes: list[Box | None],
    items: list[LayoutItem],
    ink: np.ndarray,
    ground_y: float,
    margin: float,
    resting: frozenset[int] = frozenset(),
    hanging: frozenset[int] = frozenset(),
) -> None:
    """Set each ground object that stands within the clearance of the ground line on it,
    each object resting on a drawn thing (``resting``) on that thing's ink, and each object
    hanging from one (``hanging``: socks on a washing line) up against the ink over it.

    The free space keeps every box ``margin`` off the input's ink, so a tree placed on the
    ground line stops that much above it: floating. A ground object whose bottom lies
    within twice the margin above the ground line (placed standing, not up in the air),
    with no ink of the drawing under it before the line (the margin band around the line
    itself aside), is moved down onto the line's top row. A resting object (a laptop on a
    desk) is moved down onto the first ink under it within twice the margin; a hanging one
    up to the lowest ink over its middle third within twice its height (past the clearance
    the free space keeps and what its neighbours took), its top on that ink.
    """
    for i, box in enumerate(boxes):
        if box is not None and i in hanging:
            third = box.width / 3.0
            x0, x1 = int(max(box.x0 + third, 0)), int(min(np.ceil(box.x1 - third), ink.shape[1]))
            y0 = int(max(box.y0 - 2.0 * box.height, 0))
            above = ink[y0 : int(box.y0), x0:x1].any(axis=1)
            if above.any():
                boxes[i] = box.shifted(0.0, float(y0 + np.flatnonzero(above)[-1]) - box.y0)
            continue
        if box is not None and i in resting:
            x0, x1 = int(max(box.x0, 0)), int(min(np.ceil(box.x1), ink.shape[1]))
            below = ink[int(box.y1) : int(box.y1 + 2.0 * margin) + 1, x0:x1].any(axis=1)
            if below.any():
                boxes[i] = box.shifted(0.0, float(int(box.y1) + int(np.argmax(below))) - box.y1)
            continue
        if box is None or items[i].zone != GROUND:
            continue
        drop = ground_y - box.y1
        if not 0.0 < drop <= 2.0 * margin:
            continue
        x0, x1 = int(max(box.x0, 0)), int(min(np.ceil(box.x1), ink.shape[1]))
        below = ink[int(box.y1) : int(np.ceil(ground_y)), x0:x1].any(axis=1)
        top = int(box.y1) + int(np.argmax(below)) if below.any() else int(np.ceil(ground_y))
        if top < ground_y - margin:  # something else is drawn under it
            continue
        boxes[i] = box.shifted(0.0, float(top) - box.y1)


def _settle(
    members: list[int],
    boxes: list[Box | None],
    items: list[LayoutItem],
    relations: list[tuple[int, str, int]],
    blocked: np.ndarray,
    ground_y: float,
    gap: float,
) -> None:
    """Let ground objects that are only *below* others drop towards the ground line.

    Moving such an object down keeps every relation it is in ("under the tree" stays
    under), and puts the man and the dog under the tree on the same ground.
    """
    for i in members:
        box = boxes[i]
        roles = {(k, "subject") for a, k, b in relations if a == i} | {(k, "anchor") for a, k, b in relations if b == i}
        if box is None or items[i].zone != GROUND or not roles or roles - {(BELOW, "subject"), (ABOVE, "anchor")}:
            continue
        occupied = blocked.copy()
        for j, other in enumerate(boxes):
            if other is not None and j != i:
                fill_box(occupied, other, gap / 2.0 - 1.0)  # the box sits about `gap` away already
        table = integral(occupied)
        best = 0.0
        for dy in np.arange(1.0, max(0.0, ground_y - box.y1) + 1.0):
            moved = box.shifted(0.0, float(dy))
            if box_sums(table, np.array(moved.y0), np.array(moved.x0), np.array(moved.y1), np.array(moved.x1)) > 0:
                break
            best = float(dy)
        boxes[i] = box.shifted(0.0, best)


# ---------------------------------------------------------------------------- internals


def _item_size(item: LayoutItem, ref: float, s: float) -> tuple[float, float]:
    """(width, height) in pixels of an item's box before any shrinking."""
    height = item.relative_height * ref
    width = height * max(item.aspect, 1e-3)
    scale = min(1.0, 0.5 * s / max(width, height))
    return width * scale, height * scale


def _groups(n: int, relations: list[tuple[int, str, int]]) -> list[list[int]]:
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a, _, b in relations:
        parent[find(a)] = find(b)
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(i)
    return sorted(groups.values(), key=lambda g: g[0])


def _arrange(
    members: list[int],
    sizes: list[tuple[float, float]],
    relations: list[tuple[int, str, int]],
    items: list[LayoutItem],
    gap: float,
) -> tuple[dict[int, Box], list[str]]:
    """Boxes of a group's members in a local frame, following the relations among them."""
    member_set = set(members)
    edges = [(a, k, b) for a, k, b in relations if a in member_set and b in member_set]
    anchors = {b for _, _, b in edges}
    subjects = {a for a, _, _ in edges}
    roots = [i for i in members if i in anchors and i not in subjects] or members
    root = roots[0]
    local: dict[int, Box] = {root: Box(0.0, 0.0, *sizes[root])}
    notes: list[str] = []
    pending = list(edges)
    progress = True
    while pending and progress:
        progress = False
        for edge in list(pending):
            a, kind, b = edge
            if b in local and a not in local:
                local[a] = _beside(local[b], sizes[a], kind, items[a].zone, list(local.values()), gap)
            elif a in local and b not in local:
                local[b] = _beside(local[a], sizes[b], _INVERSE[kind], items[b].zone, list(local.values()), gap)
            elif a in local and b in local:
                if not _holds(local[a], kind, local[b]):
                    notes.append(
                        f"'{items[a].label}' {kind.replace('_', ' ')} '{items[b].label}' conflicts with the others; dropped"
                    )
            else:
                continue
            pending.remove(edge)
            progress = True
    return local, notes


def _beside(anchor: Box, size: tuple[float, float], kind: str, zone: str, taken: list[Box], gap: float) -> Box:
    """A box of ``size`` placed ``kind`` of ``anchor`` without overlapping ``taken``."""
    w, h = size
    ax, ay = anchor.center
    kind = {ON: ABOVE, BETWEEN: NEXT_TO, UNDERSIDE: BELOW, HANGING: BELOW}.get(kind, kind)
    if kind in (IN, _AROUND):  # centred on the anchor (one inside the other)
        return Box(ax - w / 2.0, ay - h / 2.0, ax + w / 2.0, ay + h / 2.0)
    if kind in (HOLDING, HELD_BY):  # overlapping the anchor: only the others must stay clear
        taken = [t for t in taken if t is not anchor]

    def candidate(kind: str, step: int) -> Box:
        if kind in (HOLDING, HELD_BY):
            # the held thing's centre at the holder's upper quarter, a quarter of its width inside
            right = step % 2 == 0  # this box on the anchor's right, else its left
            away = (step // 2) * (w + gap) * (1 if right else -1)
            if kind == HELD_BY:  # this box is held by the anchor
                y0 = anchor.y0 + anchor.height / 4.0 - h / 2.0
                x0 = anchor.x1 - 0.25 * w if right else anchor.x0 - 0.75 * w
            else:  # this box holds the anchor
                y0 = ay - h / 4.0
                x0 = anchor.x1 - 0.25 * anchor.width if right else anchor.x0 + 0.25 * anchor.width - w
            return Box(x0 + away, y0, x0 + away + w, y0 + h)
        if kind in (LEFT_OF, RIGHT_OF):
            y1 = anchor.y1 if zone != SKY else ay + h / 2.0
            if kind == LEFT_OF:
                x1 = anchor.x0 - gap - step * (w + gap)
                return Box(x1 - w, y1 - h, x1, y1)
            x0 = anchor.x1 + gap + step * (w + gap)
            return Box(x0, y1 - h, x0 + w, y1)
        # above / below: centred, then alternately right and left of centre
        offset = 0.0 if step == 0 else ((step + 1) // 2) * (w + gap) * (1 if step % 2 else -1)
        x0 = ax - w / 2.0 + offset
        if kind == ABOVE:
            return Box(x0, anchor.y0 - gap - h, x0 + w, anchor.y0 - gap)
        return Box(x0, anchor.y1 + gap, x0 + w, anchor.y1 + gap + h)

    kinds = [RIGHT_OF, LEFT_OF] if kind == NEXT_TO else [kind]
    if kind not in (LEFT_OF, RIGHT_OF, ABOVE, BELOW, NEXT_TO, HOLDING, HELD_BY):
        kinds = [RIGHT_OF, LEFT_OF]
    for step in range(16):
        for k in kinds:
            box = candidate(k, step)
            if not any(box.overlaps(t, gap * 0.5) for t in taken):
                return box
    return candidate(kinds[0], 16)


def _holds(a: Box, kind: str, b: Box, tolerance: float = 1.0) -> bool:
    """Whether box ``a`` is ``kind`` of box ``b``."""
    kind = {ON: ABOVE, UNDERSIDE: BELOW, HANGING: BELOW}.get(kind, kind)
    if kind == IN:
        ax, ay = a.center
        return b.x0 <= ax <= b.x1 and b.y0 <= ay <= b.y1
    if kind == HOLDING:
        return _holds(b, HELD_BY, a, tolerance)
    if kind == HELD_BY:
        return a.overlaps(b, tolerance) and b.y0 - tolerance <= a.center[1] <= b.center[1] + tolerance
    if kind == LEFT_OF:
        return a.x1 <= b.x0 + tolerance
    if kind == RIGHT_OF:
        return a.x0 >= b.x1 - tolerance
    if kind == ABOVE:
        return a.y1 <= b.y0 + tolerance
    if kind == BELOW:
        return a.y0 >= b.y1 - tolerance
    return (a.x1 <= b.x0 + tolerance or a.x0 >= b.x1 - tolerance) and a.y0 < b.y1 and b.y0 < a.y1


def _place_group(
    members: list[int],
    local: dict[int, Box],
    items: list[LayoutItem],
    blocked: np.ndarray,
    boxes: list[Box | None],
    drawing: Box | None,
    outline: Envelope | None,
    peak_x: float | None,
    drawing_relations: dict[int, str],
    ground_y: float,
    gap: float,
    margin: float,
    min_side: float,
    rng: np.random.Generator,
    notes: list[str],
) -> list[Box] | None:
    """Member boxes placed on the canvas, or None if the group fits nowhere. A ground
    group may shrink below the comfort scale to stand within twice ``margin`` (the free
    space's clearance) of the ground line rather than float."""
    occupied = blocked.copy()
    for box in boxes:
        if box is not None:
            fill_box(occupied, box, gap)
    table = integral(occupied)
    h, w = blocked.shape
    s = min(h, w)
    x0 = min(b.x0 for b in local.values())
    y0 = min(b.y0 for b in local.values())
    local = {i: b.shifted(-x0, -y0) for i, b in local.items()}
    smallest = min(max(b.width, b.height) for b in local.values())
    zones = {items[i].zone for i in members}
    zone = SKY if zones == {SKY} else (GROUND if GROUND in zones else FREE)
    kind = next((drawing_relations[i] for i in members if i in drawing_relations), None)
    hangs = any(items[i].hangs for i in members)
    others = [b for b in boxes if b is not None]
    best: tuple[float, float, float, float] | None = None  # (cost, scale, x, y)
    best_honoured = best_standing = True
    scale = 1.0
    while smallest * scale >= min_side or scale == 1.0:
        # Below the comfort scale only to honour the relation, or to stand a ground group on
        # the ground rather than hang it in the air.
        if best is not None and best_honoured and best_standing and scale < _COMFORT_SCALE:
            break
        scaled = {i: b.scaled(scale) for i, b in local.items()}
        gw = max(b.x1 for b in scaled.values())
        gh = max(b.y1 for b in scaled.values())
        found = _best_position(
            scaled, gw, gh, table, h, w, drawing, outline, peak_x, kind, zone, hangs, ground_y, others, s, rng, margin
        )
        if found is not None:
            cost, x, y, honoured = found
            cost += SHRINK_COST * (1.0 - scale) + (0.0 if honoured else _UNHONOURED_COST)
            if best is None or cost < best[0]:
                best = (cost, scale, x, y)
                best_honoured = honoured
                best_standing = zone != GROUND or ground_y - (y + gh) <= 2.0 * margin  # as _stand
        scale *= _SHRINK
    if best is None:
        return None
    _, scale, x, y = best
    if kind is not None and not best_honoured:
        labels = ", ".join(f"'{items[i].label}'" for i in members)
        notes.append(f"{labels} cannot go {kind.replace('_', ' ')} the drawing (no room); placed elsewhere")
    return [local[i].scaled(scale).shifted(x, y) for i in members]


def _best_position(
    local: dict[int, Box],
    gw: float,
    gh: float,
    table: np.ndarray,
    h: int,
    w: int,
    drawing: Box | None,
    outline: Envelope | None,
    peak_x: float | None,
    kind: str | None,
    zone: str,
    hangs: bool,
    ground_y: float,
    others: list[Box],
    s: float,
    rng: np.random.Generator,
    clearance: float = 0.0,
) -> tuple[float, float, float, bool] | None:
    """(cost, x, y, drawing relation honoured) of the best top-left corner for a group's
    bounding rectangle, or None if it fits nowhere; ``clearance``: the margin boxes keep
    off the ink (a resting box stands within twice it of its support)."""
    step = max(1, int(s // 128))
    xs = np.arange(0, max(0, int(np.floor(w - gw))) + 1, step, dtype=np.float64)
    ys = np.arange(0, max(0, int(np.floor(h - gh))) + 1, step, dtype=np.float64)
    if gw > w or gh > h or xs.size == 0 or ys.size == 0:
        return None
    px, py = np.meshgrid(xs, ys)  # (Y, X) top-left corners
    valid = np.ones(px.shape, dtype=bool)
    for box in local.values():  # every member box must cover no blocked pixel
        valid &= box_sums(table, py + box.y0, px + box.x0, py + box.y1, px + box.x1) == 0
    if not valid.any():
        return None
    left, top, right, bottom = px, py, px + gw, py + gh
    honoured = True
    if kind is not None and drawing is not None:
        wanted = _drawing_constraint(kind, left, top, right, bottom, drawing, outline)
        if (valid & wanted).any():
            valid &= wanted
        else:
            honoured = False
    cx, cy = (left + right) / 2.0, (top + bottom) / 2.0
    cost = np.zeros(px.shape)
    if drawing is not None:
        dcx, dcy = drawing.center
        dx = np.maximum(0.0, np.maximum(drawing.x0 - right, left - drawing.x1))
        dy = np.maximum(0.0, np.maximum(drawing.y0 - bottom, top - drawing.y1))
        distance = np.hypot(dx, dy) / s
    else:
        dcx, dcy = w / 2.0, h / 2.0
        distance = np.hypot(cx - dcx, cy - dcy) / s
    # What rests on a drawn thing or is held stands there, not on the ground line.
    if kind == ON and peak_x is not None:  # resting on its peak (a star on a tree), down on its ink
        cost += 0.8 * distance + 0.4 * np.abs(cx - peak_x) / s
        if outline is not None:  # on what holds it up across its width, not on a peak beside it
            rest, _ = outline.over(left, right, lowest=False)
            cost += 2.0 * np.nan_to_num(np.abs(rest - bottom), nan=0.0) / s
            cost += 1.0 - outline.support(left, bottom, gw, 2.0 * clearance)
    elif kind in CORNERS:  # as near that corner of the page as the margin lets it
        off_side = left if kind in (TOP_LEFT, BOTTOM_LEFT) else w - right
        off_edge = top if kind in (TOP_LEFT, TOP_RIGHT) else h - bottom
        cost += 2.0 * np.hypot(off_side, off_edge) / s
    elif kind == HELD_BY and outline is not None and outline.hands:  # its grip at a hand
        grip_y = top if hangs else bottom
        reach = np.min([np.hypot(cx - hx, grip_y - hy) for hx, hy in outline.hands], axis=0)
        cost += HAND_COST * reach / s
    elif zone == GROUND:
        cost += 2.0 * np.abs(bottom - ground_y) / s + 0.5 * distance
        if kind == BELOW and drawing is not None:  # under it: under its middle (slippers under a bed)
            cost += 0.4 * np.abs(cx - dcx) / s
    elif kind == HANGING and outline is not None:  # its top at the ink it hangs from
        line, _ = outline.over(left, right, lowest=False)
        cost += 2.0 * np.nan_to_num(np.abs(top - line), nan=float(s)) / s + 0.3 * distance
    elif kind in (OVER, UNDERSIDE) and drawing is not None:  # just over or under it, by its middle
        cost += 0.8 * distance + 0.4 * np.abs(cx - dcx) / s
    elif kind in (NEXT_TO, LEFT_OF, RIGHT_OF) and drawing is not None:  # close beside it, at its height
        cost += 0.8 * distance + 0.4 * np.abs(cy - dcy) / s
    elif zone == SKY:
        cost += 1.5 * top / s - 0.4 * np.minimum(np.abs(cx - dcx) / s, 0.5)
    else:
        cost += 0.8 * distance
    for other in others:  # crowding other objects
        ox_, oy_ = other.center
        d = np.hypot(cx - ox_, cy - oy_) / s
        cost += 0.3 * np.exp(-d / 0.15)
    cost += rng.uniform(0.0, 0.02, size=cost.shape)
    cost[~valid] = np.inf
    k = int(np.argmin(cost))
    return float(cost.flat[k]), float(px.flat[k]), float(py.flat[k]), honoured


def _drawing_constraint(
    kind: str, left, top, right, bottom, drawing: Box, outline: Envelope | None = None
) -> np.ndarray:
    """Where a group's rectangle is ``kind`` of the drawing (arrays of corners -> bool).

    ``drawing`` is the box of what stands on the ground (``ground_marks.peel_ground``).
    Left/right/next to are judged against the drawing's middle, not its edges (a mark the
    peeling keeps may still widen the box). Above/in are judged against its edges; on and
    below against its ink's ``outline`` where given (on: resting on the highest of its ink
    under the rectangle, a cat on a sloping roof; below: under all of its ink over the
    rectangle, a bench under a tree's crown beside the trunk), else its edges, over its
    columns.
    """
    middle = (drawing.x0 + drawing.x1) / 2.0
    reach = 0.3 * max(drawing.width, drawing.height)
    cx = (left + right) / 2.0
    columns = (cx >= drawing.x0) & (cx <= drawing.x1)
    if kind == ON and outline is not None:  # resting on the ink under it, close to it
        rest, inked = outline.over(left, right, lowest=False)
        return inked & (bottom <= rest) & (bottom >= rest - reach)
    if kind == BELOW and outline is not None:  # under the ink over it
        roof, inked = outline.over(left, right, lowest=True)
        return inked & (top >= roof)
    if kind in (OVER, ABOVE) and outline is not None:  # above the ink under it (over it: its columns)
        rest, inked = outline.over(left, right, lowest=False)
        clear = np.where(np.isnan(rest), kind == ABOVE, bottom <= rest)
        return clear & (inked | (kind == ABOVE))
    if kind == ON:  # resting on top: above it, over its columns, close to its top
        return (bottom <= drawing.y0) & (bottom >= drawing.y0 - reach) & columns
    if kind == HANGING and outline is not None:  # hanging from the highest ink over it, just under it
        line, inked = outline.over(left, right, lowest=False)
        return inked & (top >= line) & (top <= line + reach)
    if kind == UNDERSIDE:  # hanging under it: below it, under its columns, close to its bottom
        return (top >= drawing.y1) & (top <= drawing.y1 + reach) & columns
    if kind == HELD_BY:  # beside it, at the height of its upper half (where its hands are, when known)
        cy = (top + bottom) / 2.0
        beside = (right <= middle) | (left >= middle)
        if outline is not None and outline.hands:
            return beside  # the hand's cost puts the grip at a hand: a bag hangs below it
        return beside & (cy >= drawing.y0) & (cy <= drawing.y0 + drawing.height / 2.0)
    if kind == IN:
        return (left >= drawing.x0) & (right <= drawing.x1) & (top >= drawing.y0) & (bottom <= drawing.y1)
    if kind == LEFT_OF:
        return right <= middle
    if kind == RIGHT_OF:
        return left >= middle
    if kind == OVER:  # a bird above the (drawn) boat flies over the boat
        return (bottom <= drawing.y0) & columns
    if kind == ABOVE:
        return bottom <= drawing.y0
    if kind == BELOW:
        return top >= drawing.y1
    if kind in CORNERS:  # a corner of the page: wherever it is free (the cost pulls it into the corner)
        return np.ones(np.shape(left), dtype=bool)
    beside = (right <= middle) | (left >= middle)
    return beside & (top < drawing.y1) & (bottom > drawing.y0)

"""The plan between the prompt and the guide: what to draw, what it belongs to, where, how many.

``make_plan`` reads the prompt (``prompt.parse_prompt``) against the input's own geometry
(the box of its ink and its ground line, the canvas) and returns a ``Plan``: one
``PlanItem`` per thing to draw and a ``Dropped`` for each thing the prompt names that
will not be drawn, with the reason. A guide fills each item inside its box and nothing
else (``Plan.keep``); the run report and the CLI's summary show the plan.

Where a part goes, on the box B of what it belongs to (w × h, its larger side s): B is
the one drawn thing the part goes on (``_Things.owner_box``: the most drawn piece of ink and what
is drawn on it, not the ground line, the sun or the mirror over the sink; a relation picks
between two: "the sink under the mirror"), the item's ``whole``. A part lies against its
whole, so its box is B grown by at most one whole-size toward the side the part goes
(``prompt.PART_PLACES``: legs below, a hat on top, a door in, a tail beside):

- ``below`` (legs, wheels, a body under a head): B's columns widened by s/2 on each
  side, from B's middle down to s below it, or to the ground it stands on when lower;
- ``on`` (a hat, a roof, ears, a crown): the same widths, from s above B down to its
  middle;
- ``in`` (a door, eyes, a mouth): B itself;
- ``next_to`` (a tail, wings, arms, a handle): s to each side of B, over B's rows
  widened by s/4 (a part hangs a little above or below what it is fixed to);
- a part word of no known place takes the prompt's relation ("a sail on the boat": on),
  else it lies against its whole anywhere: B grown by s/4 all round (a part is about a
  quarter of its whole), not s to each side.

"left"/"right" in the part's words ("the right wing") keep the half of that box on that
side of B's centre. A mark (``MARKS``) named "ground" is a band along the
ground line (the ink's lowest row), across the canvas; "finish the X" is one item, X's
rest, in B grown by s all round. New whole objects have no box until their drawer lays
them out (``Plan.placed``). A region (``--region``) overrides every item's box.
All boxes are canvas pixels (x0, y0, x1, y1), clipped to the canvas.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from autosketch.guide.clock_time import clock_time
from autosketch.guide.freespace import Box, ink_bbox, pieces
from autosketch.guide.ground_marks import SKY_JOIN_SHARE, bottom_line, peel_ground, without_sky
from autosketch.guide.layout import SCENE_LINE_SHARE
from autosketch.guide.prompt import (
    ABOVE,
    BELOW,
    DRAWING,
    IN,
    LEFT_OF,
    NEXT_TO,
    ON,
    RIGHT_OF,
    ParsedPrompt,
    Phrase,
    parse_prompt,
    part_place,
    singular,
)
from autosketch.guide.words import word_map, word_set

# The kinds of thing an item is.
PART, OBJECT, MARK, REST = "part", "object", "mark", "rest"
# The place of a mark on the ground (a ground line): a band along the drawing's lowest row.
GROUND = "ground"
# Quick, Draw! categories that name a mark, not a thing: "the ground line" adds strokes to
# the drawing, "a tree" adds an object; a mark is no category to fit or place. Listed in
# data/words.toml (``autosketch.guide.words``).
MARKS = word_set("marks")
# Parts that come in mirror pairs, and words that say a sibling is drawn (data/words.toml).
PAIRED_PARTS = word_set("paired_parts")
SIBLING_CUES = word_set("sibling_cues")
# Words that ask for more of a part the drawing repeats ("three more windows", "an extra
# step"): copies of the user's own (guide/repeat.py).
REPEAT_CUES = word_set("repeat_cues")
# A stroke enters the guide when at least this share of its length lies in an item's
# box: a majority (a stroke crossing a box's edge belongs to the side most of it is on).
KEEP_SHARE = 0.5
# Words that name a side of the whole in a part's phrase ("the right wing").
_SIDE_WORDS = {"left": LEFT_OF, "right": RIGHT_OF}
# Words that mark the ground in a mark's phrase ("the ground line").
_GROUND_WORDS = word_set("ground_words")  # "the ground line", "a road": on the ground
# The part words drawn as a clock's hands ([part_shapes]), which show the time the prompt names.
_PART_SHAPES = word_map("part_shapes")
CLOCK_HANDS = "hands"


@dataclass(frozen=True)
class PlanItem:
    """One thing to draw.

    Attributes:
        what: the prompt's phrase ("front wheel").
        kind: ``part`` of a drawn object, new ``object``, ``mark`` (a ground line) or the
            ``rest`` of a drawn object ("finish the cat").
        belongs_to: what it is part of ("the drawing", "the cat"), None for a new object.
        place: where it goes on what it belongs to (``below``, ``on``, ``in``,
            ``next_to``...; ``ground`` for a ground line), or the prompt's relation.
        count: how many the prompt asks for, None when it does not say.
        box: (x0, y0, x1, y1) canvas pixels, None until a drawer lays a new object out.
        scale: the box's height over the drawing's (None without either).
        source: ``plan`` (from the drawing's geometry), ``region`` (the user's region)
            or the drawer that laid it out.
        copy: which copy of a counted new object this is (1 for the first).
        sibling: the prompt says the drawing holds one like it (a paired part with "the
            other", "the missing", "left"/"right"...: ``paired_parts`` and ``sibling_cues``
            in data/words.toml), so it can be drawn from the user's own strokes.
        time: the clock time (hour, minute) the prompt names for a part ("set it to ten
            past ten": (10, 10)), which a clock's hands show; None when it names none.
        whole: a part's: the box (x0, y0, x1, y1) of the drawn thing it goes on
            (``_Things.owner_box``: the sink, not the mirror over it), whose outline its drawer
            lays it out on; None for other items.
    """

    what: str
    kind: str
    belongs_to: str | None
    place: str | None
    count: int | None = None
    box: tuple[float, float, float, float] | None = None
    scale: float | None = None
    source: str = "plan"
    copy: int = 1
    sibling: bool = False
    time: tuple[int, int] | None = None
    whole: tuple[float, float, float, float] | None = None


@dataclass(frozen=True)
class Dropped:
    """A thing the prompt names that is not drawn, and why ("no icon for 'mat'")."""

    what: str
    why: str


@dataclass(frozen=True)
class Plan:
    """The things to draw (``items``) and those left out (``dropped``).

    ``drawing`` is the input ink's box and ``ground`` its lowest row (canvas pixels; None
    on a blank canvas); ``size`` the canvas (height, width); ``covered`` ((H, W) bool or
    None) the ink another drawer already drew for the plan (a mirrored sibling), which
    no stroke may draw again, and ``taken`` the boxes of the items it drew, where only a
    stroke that lies mostly in one of ``items``' boxes may go.
    """

    items: tuple[PlanItem, ...]
    dropped: tuple[Dropped, ...] = ()
    drawing: tuple[float, float, float, float] | None = None
    ground: float | None = None
    size: tuple[int, int] = (0, 0)
    notes: tuple[str, ...] = field(default=())
    covered: np.ndarray | None = field(default=None, compare=False, repr=False)
    taken: tuple[tuple[float, float, float, float], ...] = ()

    @property
    def boxes(self) -> list[tuple[float, float, float, float]]:
        """The items' boxes, those that have one."""
        return [item.box for item in self.items if item.box is not None]

    def keep(self, strokes: Sequence[np.ndarray]) -> list[bool]:
        """For each stroke ((P, 2) canvas pixels), whether it enters the guide: at least
        ``KEEP_SHARE`` of its points lie in one item's box, or it starts or ends in one (a
        part is fixed to where it goes and may reach past it: a blade from its handle),
        and not ``KEEP_SHARE`` of it lies on ``covered`` (drawn already) nor, unless it
        lies mostly in an item's box, in a ``taken`` box. Every stroke is kept when no
        item has a box (nothing is planned where)."""
        boxes = np.asarray(self.boxes, dtype=np.float64).reshape(-1, 4)
        if not len(boxes):
            return [True] * len(strokes)
        kept = []
        for points in strokes:
            p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
            inside = _inside(p, boxes)
            mostly = bool(len(p)) and float(inside.mean(axis=0).max()) >= KEEP_SHARE
            ends = bool(len(p)) and bool(inside[[0, -1]].any()) and not _mostly_in(p, self.taken)
            kept.append((mostly or ends) and not self._covers(p))
        return kept

    def _covers(self, points: np.ndarray) -> bool:
        """Whether ``KEEP_SHARE`` of the points ((P, 2) canvas pixels) lie on ``covered``."""
        if self.covered is None or not len(points):
            return False
        height, width = self.covered.shape
        xs = np.clip(points[:, 0].astype(int), 0, width - 1)
        ys = np.clip(points[:, 1].astype(int), 0, height - 1)
        return float(self.covered[ys, xs].mean()) >= KEEP_SHARE

    def placed(self, what: str | None, box: Box, source: str) -> Plan:
        """The plan with the first new object ``what`` (None: any) that has no box yet laid
        out at ``box`` by ``source`` (its drawer); a drawer's object the plan did not have
        (its own reading of the prompt) is added."""
        clipped = _clip(box, self.size)
        scale = _scale(Box(*clipped), self.drawing)
        same = [i for i in self.items if what in (None, i.what) and i.kind == OBJECT]
        for k, item in enumerate(self.items):
            if item in same and item.box is None:
                laid = replace(item, box=clipped, scale=scale, source=source)
                return replace(self, items=(*self.items[:k], laid, *self.items[k + 1 :]))
        if same:  # another copy of a counted object ("two birds")
            laid = replace(same[0], box=clipped, scale=scale, source=source, copy=len(same) + 1)
        else:
            laid = PlanItem(what or "object", OBJECT, None, None, None, clipped, scale, source)
        return replace(self, items=(*self.items, laid))

    def with_dropped(self, dropped: Sequence[Dropped]) -> Plan:
        """The plan with ``dropped`` added (a drawer's reasons), each thing once, and the
        items without a box that they name taken out."""
        known = {d.what for d in self.dropped}
        gone = {d.what for d in dropped}
        items = tuple(i for i in self.items if i.box is not None or i.what not in gone)
        return replace(self, items=items, dropped=(*self.dropped, *(d for d in dropped if d.what not in known)))

    def as_dict(self, to_user: Any = None) -> dict[str, Any]:
        """For the run report; boxes in the SVG's user units when ``to_user`` maps (N, 2)
        canvas pixels to them, else in canvas pixels."""

        def box(b: tuple[float, float, float, float] | None) -> list[float] | None:
            if b is None:
                return None
            corners = np.array([[b[0], b[1]], [b[2], b[3]]])
            corners = to_user(corners) if to_user is not None else corners
            return [round(float(v), 2) for v in corners.ravel()]

        return {
            "items": [{"what": i.what, "kind": i.kind, "belongs_to": i.belongs_to, "place": i.place,
                       "count": i.count, "copy": i.copy, "box": box(i.box), "scale": i.scale, "source": i.source,
                       "sibling": i.sibling, "time": None if i.time is None else "{}:{:02d}".format(*i.time)}
                      for i in self.items],  # fmt: skip
            "dropped": [{"what": d.what, "why": d.why} for d in self.dropped],
            "drawing": box(self.drawing),
            "ground": None if self.ground is None or to_user is None else round(
                float(to_user(np.array([[0.0, self.ground]]))[0, 1]), 2),
            "units": "user" if to_user is not None else "px",
            "notes": list(self.notes),
        }  # fmt: skip


def _inside(points: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """(P, B) bool: point p lies in box b ((P, 2) points, (B, 4) boxes x0, y0, x1, y1)."""
    return ((points[:, None, 0] >= boxes[:, 0]) & (points[:, None, 0] <= boxes[:, 2])
            & (points[:, None, 1] >= boxes[:, 1]) & (points[:, None, 1] <= boxes[:, 3]))  # fmt: skip


def _mostly_in(points: np.ndarray, boxes: Sequence[tuple[float, float, float, float]]) -> bool:
    """Whether ``KEEP_SHARE`` of the points lie in one of ``boxes``."""
    if not boxes:
        return False
    return float(_inside(points, np.asarray(boxes, dtype=np.float64)).mean(axis=0).max()) >= KEEP_SHARE


def plan_lines(plan: dict[str, Any]) -> list[str]:
    """The CLI's summary of a plan (``Plan.as_dict``): a line per item, then per dropped thing
    ("4 × legs (part of the cat, below): box 40,90-120,160")."""
    lines = []
    for item in plan["items"]:
        owner = f"part of {item['belongs_to']}" if item["belongs_to"] else "new object"
        where = f", {item['place'].replace('_', ' ')}" if item["place"] else ""
        count = f"{item['count']} × " if item["count"] and item["count"] > 1 and item["kind"] != OBJECT else ""
        if item["kind"] == OBJECT and item["count"] and item["count"] > 1:
            where += f"; {item['copy']} of {item['count']}"
        box = "no box" if item["box"] is None else "box {:g},{:g}-{:g},{:g}".format(*item["box"])
        about = "" if item["kind"] == REST else f" ({owner}{where})"
        at = f" at {item['time']}" if item.get("time") else ""
        lines.append(f"{count}{item['what']}{about}{at}: {box}")
    return lines + [f"{d['what']}: not drawn ({d['why']})" for d in plan["dropped"]]


def make_plan(prompt: str, ink: np.ndarray, region: np.ndarray | None = None) -> Plan:
    """The plan of ``prompt`` on the input whose ink is ``ink`` ((H, W) bool, canvas pixels);
    ``region`` ((H, W) bool or None) overrides every item's box with the region's box."""
    size = (int(ink.shape[0]), int(ink.shape[1]))
    drawing = ink_bbox(np.asarray(ink, dtype=bool))
    parsed = parse_prompt(prompt)
    if drawing is not None:
        parsed = parsed.with_subject_drawn()
    # Marks and a drawing's rest go on the drawn scene, not on a sun or a bird in its sky;
    # parts on the one drawn thing they belong to (``_Things.owner_box``).
    ink = np.asarray(ink, dtype=bool)
    subject = None if drawing is None else ink_bbox(without_sky(ink))
    whole = None if subject is None else (subject.x0, subject.y0, subject.x1, subject.y1)
    ground = None if drawing is None else float(drawing.y1)
    things = None if drawing is None else _Things.of(ink)
    stand = None if things is None else things.stand
    items: list[PlanItem] = []
    dropped: list[Dropped] = []
    for index, phrase in enumerate(parsed.phrases):
        if phrase.drawn:
            continue
        on = whole if phrase.head in MARKS or things is None else things.owner_box(_owner_side(phrase, parsed))
        item = _item(index, phrase, parsed, prompt, on, size, stand)
        if isinstance(item, Dropped):
            dropped.append(item)
        else:
            items.append(item)
    if not items and whole is not None and parsed.verb in _COMPLETING_VERBS:
        items = [_rest(parsed, whole, size)]
    notes: tuple[str, ...] = ()
    if region is not None and np.asarray(region).any():
        area = ink_bbox(np.asarray(region, dtype=bool))
        assert area is not None
        box = (area.x0, area.y0, area.x1, area.y1)
        items = [replace(i, box=box, scale=_scale(Box(*box), drawing), source="region") for i in items]
        notes = ("the region overrides where every item goes",)
    scene = None if drawing is None else (drawing.x0, drawing.y0, drawing.x1, drawing.y1)
    return Plan(tuple(items), tuple(dropped), scene, ground, size, notes)


@dataclass(frozen=True)
class _Things:
    """The drawn things of an input, measured once for all its parts: the pieces of its ink
    less the ground marks (``peel_ground``: a ground line is no thing), what is drawn apart
    in its sky (``without_sky``) and a floor line under it that only its feet touch
    (``_floor``), joined as ``without_sky`` joins them; and the row they stand on.

    Attributes:
        boxes: each piece's box.
        drawn: (K,) int, each piece's ink pixels.
        box: the box of all the ink (the owner when no piece is left).
        stand: the ground line's row, else the floor line's, None when there is neither.
    """

    boxes: tuple[Box, ...]
    drawn: np.ndarray
    box: Box
    stand: float | None

    @classmethod
    def of(cls, ink: np.ndarray) -> _Things:
        """The things of ``ink`` ((H, W) bool, not empty)."""
        peeled, ground = peel_ground(ink)
        things, floor = _floor(without_sky(peeled, peeled=True))
        labels, boxes = pieces(things, round(SKY_JOIN_SHARE * min(ink.shape)))
        drawn = np.bincount(labels[things], minlength=len(boxes) + 1)[1:]
        box = ink_bbox(ink)
        assert box is not None
        return cls(tuple(boxes), drawn, box, ground if ground is not None else floor)

    def owner_box(self, placed: str | None = None) -> tuple[float, float, float, float]:
        """The box of the drawn thing a part goes on: the most drawn piece and every piece
        whose box overlaps its box (a door drawn inside a house, a face on a head), with the
        pieces drawn at least ``HALF_SHARE`` as much and what overlaps them: a jellyfish's
        tentacles go under the jellyfish, not round the seaweed and the bubbles beside it.
        ``placed`` (BELOW, ABOVE, LEFT_OF, RIGHT_OF: "the sink under the mirror") picks, of
        the two most drawn pieces, the one on that side of the other, alone."""
        boxes, drawn = self.boxes, self.drawn
        if not boxes:
            return (self.box.x0, self.box.y0, self.box.x1, self.box.y1)
        order = np.argsort(-drawn, kind="stable")
        main = int(order[0])
        if placed in _OWNER_SIDES and len(order) > 1:
            axis, sign = _OWNER_SIDES[placed]
            main = max(order[:2].tolist(), key=lambda k: sign * boxes[k].center[axis])
            halves = [main]
        else:  # a piece drawn as much as half as the main one may be its other half: a bicycle's wheel
            halves = [k for k in range(len(boxes)) if drawn[k] >= HALF_SHARE * drawn[main]]
        on_it = [b for b in boxes if any(b.overlaps(boxes[k]) for k in halves)]
        return (min(b.x0 for b in on_it), min(b.y0 for b in on_it), max(b.x1 for b in on_it), max(b.y1 for b in on_it))


# A piece of ink with at least this share of the most drawn piece's ink may be the same
# thing's other half (two wheels with no frame yet): half, an even split of the ink.
HALF_SHARE = 0.5
# The side a relation puts its subject on: (axis of Box.center, +1 toward larger values).
_OWNER_SIDES = {BELOW: (1, 1), ABOVE: (1, -1), ON: (1, -1), LEFT_OF: (0, -1), RIGHT_OF: (0, 1)}


def _owner_side(phrase: Phrase, parsed: ParsedPrompt) -> str | None:
    """The side the prompt puts the drawn whole the part belongs to on ("the sink under the
    mirror": below; "the dog on the left"), None when it puts it on none."""
    at = phrase.part_of
    if at is None or at < 0:
        return None
    return next((r.kind for r in parsed.relations if r.subject == at and r.kind in _OWNER_SIDES), None)


def _floor(things: np.ndarray) -> tuple[np.ndarray, float | None]:
    """``things`` without its lowest level line, and that line's row, when the line is what
    makes its widest piece a line across the scene (``SCENE_LINE_SHARE`` of the canvas): a
    floor a TV's legs stand on, which ``peel_ground`` keeps when a picture on the wall is
    over its free ends. A crocodile's long belly line stays: its back spans the scene
    without it. ``things`` and None when there is no such line."""
    rest, row = bottom_line(things)
    if row is None:
        return things, None
    reach = round(SKY_JOIN_SHARE * min(things.shape))
    across = SCENE_LINE_SHARE * things.shape[1]
    spans = max((b.width for b in pieces(things, reach)[1]), default=0.0)
    left = max((b.width for b in pieces(rest, reach)[1]), default=0.0)
    return (rest, row) if spans >= across > left else (things, None)


# Verbs that complete what is drawn ("finish the cat"): a plan of no new thing is its rest.
_COMPLETING_VERBS = frozenset({"complete", "completing", "finish", "finishing", "extend"})


def _item(
    index: int, phrase: Phrase, parsed: ParsedPrompt, prompt: str, whole, size, stand: float | None = None
) -> PlanItem | Dropped:
    """The plan item of the new phrase ``index`` (a part, a mark or a new object) on the box
    ``whole`` of what it goes on; ``stand``: the row the drawing stands on, or None."""
    if phrase.head in MARKS:
        if whole is None:
            return Dropped(phrase.text, "a mark needs a drawing to go on")
        if _GROUND_WORDS & set(phrase.words):
            return PlanItem(phrase.text, MARK, "the drawing", GROUND, phrase.count, _ground_band(whole, size))
        return PlanItem(
            phrase.text, MARK, "the drawing", NEXT_TO, phrase.count, _part_box(whole, NEXT_TO, "", (), size)
        )
    owner = _owner(phrase, parsed)
    if owner is None:
        relation = next((r.kind for r in parsed.relations if r.subject == index), None)
        return PlanItem(phrase.text, OBJECT, None, relation, phrase.count)
    if owner != "the drawing" and not _owner_drawn(phrase, parsed):
        # A part of a new object is drawn with it: the object's item covers it.
        return PlanItem(phrase.text, PART, owner, part_place(phrase.text, _whole_word(phrase, parsed)), phrase.count)
    if whole is None:
        return Dropped(phrase.text, f"it is a part of {owner}, and nothing is drawn")
    place = part_place(phrase.text, _whole_word(phrase, parsed)) or _relation_place(index, parsed)
    box = _part_box(whole, place, prompt, phrase.words, size, stand)
    side = _side(prompt, phrase.words)
    what = phrase.text if side is None else f"{side.split('_')[0]} {phrase.text}"
    paired = singular(phrase.head) in PAIRED_PARTS and (side is not None or _cued(prompt, phrase.words, SIBLING_CUES))
    sibling = paired or _cued(prompt, phrase.words, REPEAT_CUES)
    scale = _scale(Box(*box), Box(*whole))
    time = clock_time(prompt) if _PART_SHAPES.get(phrase.head) == CLOCK_HANDS else None
    return PlanItem(what, PART, owner, place, phrase.count, box, scale, sibling=sibling, time=time, whole=tuple(whole))


# The prompt's relations that say where a part goes on its whole.
_PART_RELATIONS = frozenset({BELOW, ON, IN, NEXT_TO, LEFT_OF, RIGHT_OF})


def _relation_place(index: int, parsed: ParsedPrompt) -> str | None:
    """The place the prompt's relation gives the part ``index`` ("spikes on its back": on),
    None when it gives none."""
    kind = next((r.kind for r in parsed.relations if r.subject == index and r.kind in (*_PART_RELATIONS, ABOVE)), None)
    return ON if kind == ABOVE else kind  # a part "at the top" of its whole is on it


def _cued(prompt: str, words: Sequence[str], cues_from: frozenset[str]) -> bool:
    """Whether one of ``cues_from`` stands up to two words before the part's head word
    ("the other arm", "the missing front wheel", "three more windows")."""
    cues = "|".join(map(re.escape, sorted(cues_from)))
    head = re.escape(words[-1]) if words else "$^"
    return re.search(rf"\b({cues})\b(?:[ -]+[a-z]+){{0,2}}[ -]+{head}\b", prompt.lower()) is not None


def _owner(phrase: Phrase, parsed: ParsedPrompt) -> str | None:
    """What the phrase is part of, in words ("the drawing", "the cat"), None for a whole."""
    if phrase.part_of is None:
        return None
    if phrase.part_of == DRAWING:
        return "the drawing"
    return f"the {parsed.phrases[phrase.part_of].text}"


def _whole_word(phrase: Phrase, parsed: ParsedPrompt) -> str | None:
    """The head word of the phrase a part belongs to ("umbrella"), None for the drawing."""
    return None if phrase.part_of is None or phrase.part_of < 0 else parsed.phrases[phrase.part_of].head


def _owner_drawn(phrase: Phrase, parsed: ParsedPrompt) -> bool:
    """Whether the whole the phrase is part of is already drawn (followed up its own wholes)."""
    seen: set[int] = set()
    at = phrase.part_of
    while at is not None and at != DRAWING and at not in seen:
        seen.add(at)
        if parsed.phrases[at].drawn:
            return True
        at = parsed.phrases[at].part_of
    return at == DRAWING


def _rest(parsed: ParsedPrompt, whole, size) -> PlanItem:
    """ "finish the X": X's rest, anywhere within one whole-size of it."""
    drawn = [p.text for p in parsed.phrases if p.drawn]
    owner = f"the {drawn[0]}" if drawn else "the drawing"
    x0, y0, x1, y1 = whole
    s = max(x1 - x0, y1 - y0, 1.0)
    box = _clip(Box(x0 - s, y0 - s, x1 + s, y1 + s), size)
    return PlanItem(f"the rest of {owner}", REST, owner, None, None, box, None)


def _side(prompt: str, words: Sequence[str]) -> str | None:
    """``left_of``/``right_of`` when the prompt says "left"/"right" just before the part's
    head word ("the right wing", "the left front leg"), else None."""
    if not words:
        return None
    found = re.search(rf"\b(left|right)\b(?:[ -]+[a-z]+)?[ -]+{re.escape(words[-1])}\b", prompt.lower())
    return None if found is None else _SIDE_WORDS[found.group(1)]


def replanned(item: PlanItem, whole: Box, size: tuple[int, int]) -> PlanItem:
    """``item`` planned again on the whole ``whole`` (the drawing's box once another part
    changed it: legs under a body just drawn, not under the head), as ``make_plan`` plans
    a part."""
    on = (whole.x0, whole.y0, whole.x1, whole.y1)
    box = _part_box(on, item.place, item.what, item.what.split(), size)
    return replace(item, box=box, scale=_scale(Box(*box), whole), whole=on)


def _part_box(
    whole, place: str | None, text: str, words: Sequence[str], size, stand: float | None = None
) -> tuple[float, float, float, float]:
    """Where a part going ``place`` on the box ``whole`` lies (the module docstring); a part
    below reaches down to ``stand``, the row the drawing stands on, when that is lower."""
    x0, y0, x1, y1 = whole
    w, h = x1 - x0, y1 - y0
    s = max(w, h, 1.0)
    if place == BELOW:
        box = Box(x0 - s / 2, y0 + h / 2, x1 + s / 2, max(y1 + s, stand if stand is not None else 0.0))
    elif place == ON:
        box = Box(x0 - s / 2, y0 - s, x1 + s / 2, y0 + h / 2)
    elif place == IN:
        box = Box(x0, y0, x1, y1)
    elif place is None:  # against the whole, on no side in particular
        box = Box(x0 - s / 4, y0 - s / 4, x1 + s / 4, y1 + s / 4)
    else:
        box = Box(x0 - s, y0 - s / 4, x1 + s, y1 + s / 4)
    side = _side(text, words)
    centre = (x0 + x1) / 2
    if side == LEFT_OF:
        box = Box(box.x0, box.y0, centre, box.y1)
    elif side == RIGHT_OF:
        box = Box(centre, box.y0, box.x1, box.y1)
    return _clip(box, size)


def _ground_band(whole, size) -> tuple[float, float, float, float]:
    """A band across the canvas along the drawing's lowest row, a tenth of its height thick
    each way (a ground line is drawn at the feet of what stands, not exactly on them)."""
    x0, y0, x1, y1 = whole
    half = max((y1 - y0) / 10, 1.0)
    return _clip(Box(0.0, y1 - half, float(size[1]), y1 + half), size)


def _clip(box: Box, size) -> tuple[float, float, float, float]:
    height, width = size
    x0, x1 = sorted((float(np.clip(box.x0, 0, width)), float(np.clip(box.x1, 0, width))))
    y0, y1 = sorted((float(np.clip(box.y0, 0, height)), float(np.clip(box.y1, 0, height))))
    return (round(x0, 2), round(y0, 2), round(x1, 2), round(y1, 2))


def _scale(box: Box, drawing: Box | tuple | None) -> float | None:
    """The box's height over the drawing's."""
    if drawing is None:
        return None
    d = drawing if isinstance(drawing, Box) else Box(*drawing)
    return round(box.height / d.height, 3) if d.height > 0 else None

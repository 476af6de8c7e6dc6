"""The shape drawer: a part drawn as the simple shape people draw it with, fitted to the
outline of the whole it belongs to.

A wheel is a ring, a leg a line down to the ground, a cup's handle a loop on its side: a
person adding one of these to a drawing draws that shape where the drawing's own outline
says it goes. For each plan item whose part word has a shape (``part_shapes`` in
data/words.toml) and whose place suits it, the shape is laid out on the box B (w × h) of
the drawing's ink, with the item's count (else two of a pair, one of a thing), and kept
to the item's box as a doodle's strokes are (``plan.KEEP_SHARE``): strokes outside the
plan never enter the guide.

- ``wheel``: rings centred on the underside (the lowest ink), in its openings (wheel
  arches: runs of columns whose lowest ink is above the bottom quarter of B), else spread
  along B, each a quarter of B's length for two;
- ``legs``: lines from the underside down to the ground (the lowest ink row), spread
  under the body where the drawing's ink stops short of the ground below B's top third
  (beside its drawn legs; above, a head or a neck), else hanging from the drawing's
  bottom half B's height long (splayed from one point under a narrow figure); a spider's
  or an insect's bent out of its sides (guide/leg_shapes.py); as many as the words say,
  else as the whole has (``leg_counts``), else four under a body longer than tall, else
  two (more than four line the whole underside of the main piece, an octopus's);
- ``handle``: a loop on the side named, else the free side (``side_shapes.free_side``:
  a teapot's spout takes the other), else the side with more room, from the side's
  outline at a sixth of B's height down to below its middle; placed below (an
  umbrella's), a hooked shaft from the middle of the underside, as long as B is tall;
- ``crown``: a scalloped oval on top of the drawing, its lower edge at the drawing's
  middle (a tree's top half is its crown's), as wide as B's larger side;
- ``mouth``: a smile in B's lower third; ``eyes``: two dots in B's upper half;
  ``ears``: two triangles on the top outline; ``roof``: a triangle over B's top (two or
  more: a pointed one on each tower, ``_towers``); ``hands``: a clock's two hands from
  B's centre; ``door``: an open rectangle standing
  on the ground under B's middle; ``antennae``: two feelers from the top of the middle;
  ``tail``: a curl out from the rear (the end whose top is lower: a head is the higher
  end), up from a sixth below its back; ``nose``: a hooked tick in B's middle;
  ``whiskers``: three a side below it; ``hat``: a brim and a crown on the top of the
  head (the drawing's top sixth), a little wider than it; ``arms``: sticks out and up
  from the sides at the shoulders (two fifths down B), a third of B long; ``buttons``:
  three dots down the middle; ``lights``: three lamps stacked in the space the drawing
  encloses (a traffic light's housing); ``face``: two eyes and a smile; ``windows``: squares in
  B's middle band inside what the drawing encloses, clear of its ink (a door);
  ``chimney``: an open box on the top outline three quarters across;
  ``royal_crown``: a band with three points on the head (the word "crown" on a drawing with
  a head, no grower's: ``_worn``); ``headphones``: a band over the head from ear to ear
  and a cup at each side of it; ``spout``: a tube
  out of the lower half of the side no handle is on (``side_shapes.spout``); ``pincers``:
  a crab's claws up and out from both upper sides of its body (``side_shapes``); ``frame``
  and ``handlebars``: a bicycle's, between its two drawn wheels (``bicycle_shapes``);
  ``steam``, ``hair``, ``wings``, a ``shell``, a ``string`` and a ``trunk`` rise from the
  top or hang from the bottom (``rising_shapes``); a ``fence`` (a mark) stands on the
  ground beside the drawing, on the side with more room (``side_shapes.fence``); a
  ladder's ``rungs`` between its two rails, a sofa's ``armrests`` at its ends and a
  hammer's head (``tool_head``) across the top of its handle and a lamp's ``shade`` over
  the top of its stem (``frame_shapes``); a palm's
  ``fronds`` arching out of its top, a pineapple's leaves as a pointed ``tuft`` and a
  deer's branched ``antlers`` on its head (``radial_shapes``); a curly tail ("curly",
  ``curl_words``) loops out from the rear, smaller than a plain one. A face's parts (a
  mouth, eyes, a nose, whiskers, a face) and the ears go on the drawing's head: the largest
  space its ink encloses in B's top third (``Outline.head``), else its main piece. Words of
  length ("two long ears", "a short tail": ``length_words``) stretch ears, tails, arms, hair
  and a neck.

Every length is a share of B or a number of line widths (``line_width``); the shapes are
sampled every ``SAMPLE_WIDTHS`` line widths. Stage 1 then fits the user's strokes to
them and stage 2 gives them the user's style.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from scipy.ndimage import binary_fill_holes
from skimage.filters import threshold_otsu

from autosketch.guide.axis_shapes import fins, flame
from autosketch.guide.bicycle_shapes import frame, handlebars
from autosketch.guide.body_shape import body, legs_under
from autosketch.guide.dial_numbers import hands, numbers
from autosketch.guide.drawn_wheels import drawn_wheels
from autosketch.guide.face_shapes import beak, beard, comb, eyebrows, glasses, horn, moustache, scarf
from autosketch.guide.fill_shapes import bars, mesh, spots, strings_along, stripes
from autosketch.guide.frame_shapes import armrests, bristles, ladder, rocker, rungs, shade, tool_head
from autosketch.guide.freespace import Box, dilate, ink_bbox
from autosketch.guide.ground_marks import peel_ground, without_sky
from autosketch.guide.leg_shapes import LEG_COUNTS, legs, tentacles, tripod
from autosketch.guide.object_shapes import (
    arch,
    finger_rings,
    hook,
    key_teeth,
    pans,
    piano_keys,
    pips,
    sand,
    screw_base,
    tap,
)
from autosketch.guide.plan import GROUND, KEEP_SHARE, MARK, PART, Plan, PlanItem, replanned
from autosketch.guide.prompt import BELOW, IN, LEFT_OF, NEXT_TO, ON, RIGHT_OF, singular
from autosketch.guide.radial_shapes import antlers, branches, fronds, mane, petals, rays, spokes, tuft
from autosketch.guide.rising_shapes import (
    bird_neck,
    blades,
    dome,
    dorsal_fin,
    fan_blades,
    flame_on_top,
    hair,
    humps,
    mast,
    neck,
    neck_mane,
    scoop,
    shell,
    spikes,
    stalk,
    steam,
    stem,
    string,
    trunk,
    wings,
)
from autosketch.guide.shape_outline import (
    OPENING_WIDTHS,
    Outline,
    arc,
    length_factor,
    line,
    quadratic,
    runs,
    spread,
    upper_hull,
)
from autosketch.guide.side_shapes import fence, free_side, pincers, spout
from autosketch.guide.words import word_map, word_set

# An eye moves at most this share of B's width and height to stand clear of the ink.
EYE_SHIFT = 0.1
# Two eyes' rings are at least this many line widths apart, edge to edge: stage 2 closes
# gaps narrower than one width (two lines that close read as one), so two leave a clear gap.
EYES_APART_WIDTHS = 2.0
# Windows are tried every line width, at most this many places across the drawing's box.
PLACES_PER_SIDE = 128
# A wheel clears its arch by this many line widths on each side (it turns in it).
ARCH_CLEARANCE_WIDTHS = 2.0
# A tower's pointed roof rises this share of the tower's width above its top.
TOWER_ROOF = 0.9
# A drawing whose top rises to a point at least this share of its width above the ends of
# its top (a birdhouse's pentagon front: a gable) takes its roof over that point, this many
# line widths above its edges (one clear line between); a flat top takes a triangle.
GABLE_PITCH = 0.15
GABLE_LIFT_WIDTHS = 1.5
# A gable's edge is no steeper than 60 degrees (tan 60 = 1.73): steeper, it is the wall below.
GABLE_STEEPEST = float(np.tan(np.radians(60.0)))
# A leafy crown spans half again the larger side of the trunk and branches that hold it:
# drawn trees carry a crown wider than the trunk is tall.
CROWN_SPAN = 1.5
# Shapes that hang from a body drawn for the plan, laid on the body's own outline.
HUNG_FROM_BODY = frozenset({"legs", "tail"})
# Shapes set round the drawing, not along one side (``room_for``).
ROUND_SHAPES = frozenset({"rays", "petals", "mane"})
# Shapes drawn on the drawing's head (``Outline.head``), not on its whole box: a face's
# parts, and the ears on top of it (a rabbit's, not across its wider body).
HEAD_SHAPES = frozenset({"mouth", "eyes", "nose", "whiskers", "face", "ears", "antlers", "mane", "glasses", "eyebrows",
                         "moustache", "beard", "beak", "horn"})  # fmt: skip
# A ground line runs this share of the drawing's width past it on each side: the ground
# things stand on is wider than they are.
GROUND_REACH = 0.25
# Words that make a tail curly ("a curly tail": loops, a pig's), its loops this share of
# B's height high (a pig's tail is a small thing against its body) and this many of them.
CURL_WORDS = word_set("curl_words")
# A rug is half again as wide as what stands on it and a twelfth of that deep (seen at a
# low angle), within the ground band.
RUG_SPAN = 1.5
RUG_DEPTH = 1 / 12
# A lamp of a traffic light is this share of its housing's width (or of its share of the
# height, when lower) across: about one radius of housing round each lamp.
LIGHT_SHARE = 0.35
# An ear cup of headphones is this share of the head's width wide (twice as tall).
HEADPHONE_CUP = 0.25
CURL_SIZE = 0.15
CURL_LOOPS = 2
# A steeple is this many times as tall as the top it stands on is wide (the ink in this top
# share of the drawing's height: a tower's); a cross on top is this share of the drawing's
# height tall.
SPIRE_HEIGHT = 1.6
SPIRE_BAND = 0.08
SPIRE_ROOM = 0.6  # at most this share of the room above the top, the rest a cross's
CROSS_SHARE = 0.12
# Shapes that stand on what the plan drew before them (a cross on a steeple just drawn).
ON_DRAWN = frozenset({"cross"})
# A window off its row costs this many times its way along it: windows stand level.
ROW_WEIGHT = 3.0
# Words before a leg word that say it is one pair of a four-legged body's ("back legs").
_PAIR_WORDS = frozenset({"back", "front", "hind", "rear", "fore"})


@dataclass(frozen=True)
class Shaped:
    """A part drawn by this drawer: its plan item and its strokes ((P, 2) canvas pixels)."""

    item: PlanItem
    shape: str
    strokes: tuple[np.ndarray, ...]


# ---------------------------------------------------------------------------- shapes


def _wheels(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    drawn = drawn_wheels(o)
    if drawn:  # the missing ones: as big as the drawn one, at the drawing's other end
        x, y, r = drawn[0]
        new = max(n - len(drawn), 1) if n > 1 else 1
        sign = -1.0 if x > (b.x0 + b.x1) / 2 else 1.0
        other = b.x0 + b.x1 - x
        band = o.ink[int(max(y - r, 0)) : int(y + r) + 1]
        cols = np.flatnonzero(band.any(axis=0))
        cols = cols[(cols - x) * sign > r + o.line_width]
        # A drawn wheel whose hub holds ink is fixed to a frame (a bicycle's): the missing
        # one's hub is at the far end of the ink level with it; else (a car's body round
        # its wheels) it is the drawn one mirrored across B.
        end = float(cols.max() if sign > 0 else cols.min()) if cols.size else other
        reach = int(np.ceil(o.line_width))
        hub = o.ink[int(max(y - reach, 0)) : int(y) + reach + 1, int(max(x - reach, 0)) : int(x) + reach + 1]
        far = end if hub.any() else other
        centres = [x + (far - x) * (k + 1) / new for k in range(new)]
        return [arc((c, y), (r, r), 0.0, 2 * np.pi, o.step) for c in centres]
    xs, low = o.lowest()
    under = low >= b.y1 - b.height / 4
    openings = []
    if under.any():
        first, last = np.flatnonzero(under)[[0, -1]]
        for start, stop in runs(~under[first : last + 1]):
            x0, x1 = xs[first + start], xs[first + stop - 1] + 1
            if x1 - x0 >= OPENING_WIDTHS * o.line_width:
                openings.append((x0, x1))
    if len(openings) >= n:
        chosen = sorted(sorted(openings, key=lambda r: r[0] - r[1])[:n])
        clear = 2 * ARCH_CLEARANCE_WIDTHS * o.line_width
        wheels = [((x0 + x1) / 2, min(max(x1 - x0 - clear, (x1 - x0) / 2), b.height)) for x0, x1 in chosen]
    else:  # spread along B, each a quarter of its length as one of a pair
        wheels = [(x, min(b.width / (2 * max(n, 2)), b.height)) for x in spread(b.x0, b.x1, n)]
    return [arc((x, b.y1), (d / 2, d / 2), 0.0, 2 * np.pi, o.step) for x, d in wheels]


def _handle(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    if item.place == BELOW:  # a hooked shaft from the middle of the underside (an umbrella's)
        x = (b.x0 + b.x1) / 2
        top = o.lowest_at(x)
        end, r = top + b.height, b.height / 6  # a shaft as long as the canopy is tall
        hook = arc((x - r, end), (r, r), 0.0, np.pi, o.step)
        return [np.concatenate([line((x, top)), hook])]
    sign = _side_sign(o, item)
    ya, yb = b.y0 + b.height / 6, b.y0 + b.height * 0.6
    xa = o.side_at(ya, sign)
    xb = o.side_at(yb, sign)
    t = np.linspace(-np.pi / 2, np.pi / 2, max(int(np.ceil(np.pi * (yb - ya) / 2 / o.step)), 8) + 1)
    reach = (yb - ya) * 0.4
    loop_x = xa + (xb - xa) * (t + np.pi / 2) / np.pi + sign * reach * np.cos(t)
    loop_y = (ya + yb) / 2 + (yb - ya) / 2 * np.sin(t)
    return [np.stack([loop_x, loop_y], axis=1)]


def _named_side(item: PlanItem) -> int | None:
    """+1 (right) or -1 (left) when the plan names the item's side ("left handle"), else None."""
    side = item.what.split()[0]
    return {"left": -1, "right": 1}.get(side)


def _side_sign(o: Outline, item: PlanItem) -> int:
    """+1 (right) or -1 (left): the side the prompt names ("the left handle"), else the
    free side (``side_shapes.free_side``: a handle goes opposite a drawn spout), else the
    right (as most handles are drawn) when the canvas has room there for a part a third of
    B's height wide, else the left."""
    named = _named_side(item)
    if named is not None:
        return named
    free = free_side(o)
    if free is not None:
        return free
    return 1 if o.ink.shape[1] - o.box.x1 >= o.box.height / 3 else -1


def _roomy_side(o: Outline, item: PlanItem) -> int:
    """+1 (right) or -1 (left): the side the prompt names, else the side with more canvas."""
    named = _named_side(item)
    if named is not None:
        return named
    return 1 if o.ink.shape[1] - o.box.x1 >= o.box.x0 else -1


def _crown(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    d = CROWN_SPAN * max(b.width, b.height)
    top_x = _top_centre(o)
    rx, ry = d / 2, d / 2
    if item.box is not None:  # as big as its box allows
        rx = min(rx, top_x - item.box[0], item.box[2] - top_x)
        ry = min(ry, (b.y0 + b.height / 2 - item.box[1]) / 2)
    centre = (top_x, b.y0 + b.height / 2 - ry)
    ring = arc(centre, (rx, ry), np.pi / 2, np.pi / 2 + 2 * np.pi, o.step)
    # Scallops: seven bumps out to the oval (a leafy edge, not a circle), dips a tenth in.
    angle = np.arctan2(ring[:, 1] - centre[1], ring[:, 0] - centre[0])
    bump = 0.9 + 0.1 * np.abs(np.sin(3.5 * angle))
    return [np.stack([centre[0] + (ring[:, 0] - centre[0]) * bump, centre[1] + (ring[:, 1] - centre[1]) * bump], 1)]


def _top_columns(o: Outline, share: float) -> np.ndarray:
    """The columns with ink in the top ``share`` of B's rows."""
    b = o.box
    return np.flatnonzero(o.ink[int(b.y0) : int(b.y0 + max(b.height * share, 1.0))].any(axis=0))


def _top_centre(o: Outline) -> float:
    """The middle column of the drawing's top quarter (a trunk's top, a head)."""
    cols = _top_columns(o, 1 / 4)
    return float(cols.mean()) if cols.size else (o.box.x0 + o.box.x1) / 2


def _mouth(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx, y = (b.x0 + b.x1) / 2, b.y0 + b.height * 0.7
    # A doodled smile spans about half the face and sags an eighth of its width.
    u = np.linspace(-1.0, 1.0, max(int(np.ceil(0.5 * b.width / o.step)), 8) + 1)
    return [np.stack([cx + b.width / 4 * u, y + b.width / 8 * (1 - u**2)], axis=1)]


def _eyes(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx, y = (b.x0 + b.x1) / 2, b.y0 + b.height * 0.4
    r = max(b.width / 20, o.line_width)
    # Each eye keeps to its side of the middle, EYES_APART_WIDTHS line widths from the other, edge to edge.
    inner = r + o.line_width / 2 + EYES_APART_WIDTHS * o.line_width / 2
    offset = max(b.width / 5, inner)
    if n == 1:
        return [arc(_clear_spot(o, _one_side(o, item, offset), y, r), (r, r), 0.0, 2 * np.pi, o.step)]
    left, right = (
        _clear_spot(o, cx - offset, y, r, (-np.inf, cx - inner)),
        _clear_spot(o, cx + offset, y, r, (cx + inner, np.inf)),
    )
    return [arc(spot, (r, r), 0.0, 2 * np.pi, o.step) for spot in (left, right)]


def _clear_spot(
    o: Outline, x: float, y: float, r: float, columns: tuple[float, float] = (-np.inf, np.inf)
) -> tuple[float, float]:
    """(x, y), or the nearest point to it within ``EYE_SHIFT`` of B's width and height,
    and within ``columns`` (x range), where a dot of radius ``r`` drawn a line wide touches
    no ink (an eye drawn on a pumpkin's rib would merge into it); (x, y) when there is none."""
    room = ~dilate(o.ink, int(np.ceil(r + o.line_width / 2)))
    b, step = o.box, max(o.line_width, 1.0)
    dx, dy = np.meshgrid(np.arange(-EYE_SHIFT * b.width, EYE_SHIFT * b.width + step, step),
                         np.arange(-EYE_SHIFT * b.height, EYE_SHIFT * b.height + step, step))  # fmt: skip
    cols, rows = (x + dx).astype(int), (y + dy).astype(int)
    inside = (rows >= 0) & (rows < room.shape[0]) & (cols >= 0) & (cols < room.shape[1])
    inside &= (x + dx >= columns[0]) & (x + dx <= columns[1])
    clear = np.zeros_like(inside)
    clear[inside] = room[rows[inside], cols[inside]]
    if not clear.any():
        return x, y
    k = int(np.argmin(np.where(clear, np.hypot(dx, dy), np.inf)))
    return x + float(dx.flat[k]), y + float(dy.flat[k])


def _one_side(o: Outline, item: PlanItem, offset: float) -> float:
    """The column ``offset`` from B's middle toward the item's side (``_side_sign``)."""
    return (o.box.x0 + o.box.x1) / 2 + _side_sign(o, item) * offset


def _ears(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """Two ears on top of the head: pointed, or round half discs on a round-eared animal
    (``round_eared``: a bear's, a panda's, a mouse's) or when the words say "round"."""
    b = o.box
    tall = b.width / 4 * length_factor(item.what)
    words = [singular(w) for w in (*item.what.split(), *_whole_words(item))]
    round_ears = "round" in words or any(w in ROUND_EARED for w in words)
    ears = []
    spans = ((0.1, 0.35), (0.65, 0.9)) if n != 1 else ((0.375, 0.625),)  # one (a unicorn's horn): the middle
    for a, z in spans:
        xa, xz = b.x0 + a * b.width, b.x0 + z * b.width
        ya, yz = o.highest_at(xa), o.highest_at(xz)
        if round_ears:
            r = (xz - xa) / 2
            ears.append(arc(((xa + xz) / 2, (ya + yz) / 2), (r, r), np.pi, 2 * np.pi, o.step))
        else:
            ears.append(line((xa, ya), ((xa + xz) / 2, min(ya, yz) - tall), (xz, yz)))
    return ears


def _roof(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    towers = _towers(o, n) if n >= 2 else []
    if towers:  # a pointed roof on each tower, as tall as the tower is wide
        return [line((x0 - (x1 - x0) / 10, y), ((x0 + x1) / 2, y - TOWER_ROOF * (x1 - x0)), (x1 + (x1 - x0) / 10, y))
                for x0, x1, y in towers]  # fmt: skip
    piece = o.main_piece()  # the house, not the flower beside it
    b = piece.box
    eave = b.width / 10
    xs, tops = piece.highest()
    upper = tops <= b.y0 + b.height / 2  # the top's outline, not a tuft at the foot of its pole
    xs, tops = xs[upper], tops[upper]
    if xs.size >= 2:
        hull_x, hull_y = upper_hull(xs, tops)
        apex = int(np.argmin(hull_y))
        left, right = _eave(hull_x, hull_y, apex, -1), _eave(hull_x, hull_y, apex, 1)
        ends = (hull_y[left], hull_y[right])
        if left < apex < right and min(ends) - hull_y[apex] >= GABLE_PITCH * b.width:
            # A gable drawn already (a pointed front): the roof lies over it, a line width and
            # a half above its two edges, running on past them by the eaves.
            lift = GABLE_LIFT_WIDTHS * o.line_width
            top = np.array([hull_x[apex], hull_y[apex] - lift])
            corners = []
            for x, y in ((hull_x[left], ends[0]), (hull_x[right], ends[1])):
                edge = np.array([x, y - lift]) - top
                corners.append(top + edge * (1 + eave / max(float(np.hypot(*edge)), 1e-9)))
            return [np.array([corners[0], top, corners[1]])]
    return [line((b.x0 - eave, b.y0), ((b.x0 + b.x1) / 2, b.y0 - 0.4 * b.width), (b.x1 + eave, b.y0))]


def _spire(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A steeple: a tall pointed roof, ``SPIRE_HEIGHT`` times as tall as it is wide (at most
    ``SPIRE_ROOM`` of the canvas above it), on the top of the drawing's highest part (the
    ink in the top ``SPIRE_BAND`` of it: a church's tower, not its nave)."""
    piece = o.main_piece()
    b = piece.box
    band = piece.ink[int(b.y0) : int(b.y0 + max(SPIRE_BAND * b.height, 2 * o.line_width)) + 1]
    cols = np.flatnonzero(band.any(axis=0))
    x0, x1 = (float(cols[0]), float(cols[-1] + 1)) if cols.size else (b.x0, b.x1)
    top = b.y0
    tall = min(SPIRE_HEIGHT * (x1 - x0), SPIRE_ROOM * top)  # and room above it for a cross
    return [line((x0, top), ((x0 + x1) / 2, top - tall), (x1, top))]


def _cross(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A cross standing on the drawing's highest point (a steeple's tip, drawn first when the
    plan asks for one), ``CROSS_SHARE`` of its height tall, its bar a third of the way down."""
    piece = o.main_piece()
    b = piece.box
    xs, tops = piece.highest()
    x = float(xs[int(np.argmin(tops))]) if xs.size else (b.x0 + b.x1) / 2
    tall = CROSS_SHARE * b.height
    arm = tall / 3
    return [line((x, b.y0), (x, b.y0 - tall)), line((x - arm, b.y0 - 2 * tall / 3), (x + arm, b.y0 - 2 * tall / 3))]


def _eave(xs: np.ndarray, ys: np.ndarray, apex: int, step: int) -> int:
    """The index of the gable's eave on the side ``step`` (-1 left, +1 right) of the hull
    point ``apex``: the last hull point the edge from the apex reaches before it turns
    steeper than ``GABLE_STEEPEST`` (a wall, not the roof's slope)."""
    k = apex
    while 0 <= k + step < len(xs):
        dx, dy = abs(xs[k + step] - xs[k]), ys[k + step] - ys[k]
        if dy > GABLE_STEEPEST * max(dx, 1e-9):
            break
        k += step
    return k


def _towers(o: Outline, n: int) -> list[tuple[float, float, float]]:
    """The tops of the drawing's ``n`` towers, left to right, (x0, x1, y) each: the columns'
    highest ink rows (but those in B's bottom eighth: a ground line alone) split in two by
    Otsu's threshold (the towers' tops above, a wall's between them below); of the runs of
    columns above it, the ``n`` widest at least ``OPENING_WIDTHS`` line widths wide (no flag
    pole), at their highest ink; [] when fewer."""
    b = o.box
    x0, x1 = int(b.x0), int(b.x1)
    columns = o.ink[:, x0:x1]
    top = np.argmax(columns, axis=0).astype(float)
    has = columns.any(axis=0) & (top < b.y1 - b.height / 8)
    if np.unique(top[has]).size < 2:
        return []
    level = float(threshold_otsu(top[has]))
    wide = [(s, e) for s, e in runs(has & (top <= level)) if e - s >= OPENING_WIDTHS * o.line_width]
    if len(wide) < n:
        return []
    chosen = sorted(sorted(wide, key=lambda r: r[0] - r[1])[:n])
    return [(float(x0 + s), float(x0 + e), float(top[s:e].min())) for s, e in chosen]


def _door(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx, half, top = (b.x0 + b.x1) / 2, b.width / 10, b.y1 - 0.35 * b.height
    return [line((cx - half, b.y1), (cx - half, top), (cx + half, top), (cx + half, b.y1))]


def _portholes(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """Round windows (a ship's, a submarine's), placed as ``_windows`` places squares."""
    return _windows(o, n, item, round_=True)


def _windows(o: Outline, n: int, item: PlanItem, round_: bool = False) -> list[np.ndarray]:
    """Squares (rings, ``round_``) in B's middle band, inside what the drawing encloses when
    it encloses anything (a house's walls, a fuselage), each clear of the ink (a door, a
    wall) and nearest its even share of a row across B's middle four fifths: a sixth of B's
    smaller side, halved while none fits, down to the smallest legible ring."""
    b = o.box
    room = ~dilate(o.ink, max(int(np.ceil(o.line_width)), 1))
    enclosed = binary_fill_holes(o.ink) & ~o.ink
    if enclosed.any():
        room &= enclosed
    side = min(b.width, b.height) / 6
    while side >= OPENING_WIDTHS * o.line_width:
        centres = _row_of_squares(o, room, side, n)
        if centres:
            h = side / 2
            if round_:
                return [arc((x, y), (h, h), 0.0, 2 * np.pi, o.step) for x, y in centres]
            return [line((x - h, y - h), (x + h, y - h), (x + h, y + h), (x - h, y + h), (x - h, y - h))
                    for x, y in centres]  # fmt: skip
        side /= 2
    return []


def _row_of_squares(o: Outline, room: np.ndarray, side: float, n: int) -> list[tuple[float, float]]:
    """The centres of up to ``n`` squares of ``side`` wholly in ``room`` ((H, W) bool), a side
    and a half apart, each nearest its share of the row across B's middle, level with the
    first placed (``_windows``)."""
    b = o.box
    step = max(o.step, max(b.width, b.height) / PLACES_PER_SIDE)
    taken: list[tuple[float, float]] = []
    for want in spread(b.x0 + b.width / 10, b.x1 - b.width / 10, n):
        row = taken[0][1] if taken else b.y0 + 0.55 * b.height  # one row: level with the first
        spots = [(abs(x - want) + ROW_WEIGHT * abs(y - row), x, y)
                 for y in np.arange(b.y0 + 0.3 * b.height, b.y0 + 0.8 * b.height, step)
                 for x in np.arange(b.x0 + side / 2, b.x1 - side / 2, step)
                 if _fits(room, x, y, side) and all(abs(x - tx) > side * 1.5 or abs(y - ty) > side * 1.5
                                                    for tx, ty in taken)]  # fmt: skip
        if not spots:
            continue
        _, x, y = min(spots)
        taken.append((x, y))
    return taken


def _fits(room: np.ndarray, x: float, y: float, side: float) -> bool:
    """Whether the square of ``side`` centred at (x, y) lies wholly in ``room``."""
    h = side / 2
    y0, y1, x0, x1 = int(y - h), int(np.ceil(y + h)) + 1, int(x - h), int(np.ceil(x + h)) + 1
    if y0 < 0 or x0 < 0 or y1 > room.shape[0] or x1 > room.shape[1]:
        return False
    return bool(room[y0:y1, x0:x1].all())


def _chimney(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """An open-bottomed box standing on the top outline three quarters across B (a quarter
    when the left is the lower end: a locomotive's boiler before its cab), a tenth of B
    wide and a sixth tall."""
    b = o.box
    named = _named_side(item)
    left_top, right_top = o.end_tops()
    lower_left = left_top - right_top > b.height / 8  # rows grow downwards: the left's top is lower
    x = b.x0 + (0.28 if named == -1 or (named is None and lower_left) else 0.72) * b.width
    half, tall = b.width / 20, b.height / 6
    left, right = o.highest_at(x - half), o.highest_at(x + half)
    top = min(left, right) - tall
    return [line((x - half, left), (x - half, top), (x + half, top), (x + half, right))]


def _antennae(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx = _top_centre(o)
    top = o.highest_at(cx)
    reach = b.width / 5
    tip = min(top - b.height / 4, b.y0 - b.height / 10)  # above the drawing's top
    bend = top + (tip - top) * 0.7
    return [line((cx, top), (cx + s * reach / 2, bend), (cx + s * reach, tip)) for s in (-1, 1)]


def _face(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """What people draw for "a face": two eyes and a smile."""
    return _eyes(o, 2, item) + _mouth(o, 1, item)


def _tail(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    sign = _tail_sign(o, item)
    # Fixed to the rear a sixth of B below its top there (a back, not a belly).
    rear = (b.x1 if sign > 0 else b.x0) - sign * b.width / 8
    base_y = o.highest_at(rear) + b.height / 6
    base_x = o.side_at(base_y, sign)
    room = (o.ink.shape[1] - base_x if sign > 0 else base_x) - o.line_width  # on the canvas
    stretch = length_factor(item.what)
    if CURL_WORDS & set(item.what.split()):  # a pig's: loops out from the rear
        return [_curl((base_x, base_y), sign, stretch * b.height * CURL_SIZE, o.step)]
    reach, rise = max(min(stretch * b.width / 3, room), o.line_width), stretch * b.height / 3
    # A curve out from the rear, then up.
    return [
        quadratic((base_x, base_y), (base_x + sign * reach, base_y), (base_x + sign * reach, base_y - rise), o.step)
    ]


def _curl(base: tuple[float, float], sign: int, size: float, step: float) -> np.ndarray:
    """A curly tail from ``base`` out to the side ``sign``: ``CURL_LOOPS`` loops of a
    prolate cycloid ``size`` high (a loop's radius half of it), each loop moving out a
    third of its radius."""
    r = size / 2
    turns = 2 * np.pi * CURL_LOOPS
    t = np.linspace(0.0, turns, max(int(np.ceil(turns * r / step)), 16) + 1)
    x = base[0] + sign * (r / 3 * t + r * np.sin(t))
    y = base[1] - r * (1 - np.cos(t))
    return np.stack([x, y], axis=1)


def _tail_sign(o: Outline, item: PlanItem) -> int:
    """The rear's side: the one the prompt names, else the end whose top is lower (the head
    is the higher end of a body seen from the side)."""
    named = _named_side(item)
    if named is not None:
        return named
    left, right = o.end_tops()
    return 1 if right >= left else -1


def _nose(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx, y = (b.x0 + b.x1) / 2, b.y0 + b.height * 0.5
    return [line((cx, y), (cx - b.width / 20, y + b.height / 10), (cx, y + b.height / 10))]


def _whiskers(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx, y = (b.x0 + b.x1) / 2, b.y0 + b.height * 0.62
    return [line((cx + s * b.width / 8, y + k * b.height / 30), (cx + s * b.width * 0.45, y + k * b.height / 12))
            for s in (-1, 1) for k in (-1, 0, 1)]  # fmt: skip


def _head_width(o: Outline) -> tuple[float, float]:
    """(middle, width) of the drawing's top: its ink in the top sixth of B (a head, the top
    ball of a snowman, a face's crown)."""
    b = o.box
    cols = _top_columns(o, 1 / 6)
    if not cols.size:
        return (b.x0 + b.x1) / 2, b.width
    return float(cols[0] + cols[-1] + 1) / 2, float(cols[-1] + 1 - cols[0])


def _hat(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx, head = _head_width(o)
    brim_y = b.y0 + b.height / 24  # sitting just into the top of the head
    brim, crown, tall = 0.65 * head, 0.4 * head, 0.6 * head
    return [line((cx - brim, brim_y), (cx + brim, brim_y)),
            line((cx - crown, brim_y), (cx - crown, brim_y - tall), (cx + crown, brim_y - tall),
                  (cx + crown, brim_y))]  # fmt: skip


def _headphones(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A band over the top of the head (``Outline.head``: the space its ink encloses, else
    the top of the drawing) from ear to ear, and an ear cup at each side of it: an upright
    oval ``HEADPHONE_CUP`` of the head's width wide and twice as tall, at its middle height."""
    head = o.head().box if o.has_head() else None
    b = o.box
    if head is None:
        cx, width = _head_width(o)
        top, middle = b.y0, b.y0 + width / 2
    else:
        cx, width, top, middle = (head.x0 + head.x1) / 2, head.width, b.y0, (head.y0 + head.y1) / 2
    half, cup = width / 2 + o.line_width, HEADPHONE_CUP * width
    band = arc((cx, middle), (half, middle - top + 2 * o.line_width), np.pi, 2 * np.pi, o.step)
    cups = [arc((cx + sign * (half + cup / 4), middle), (cup / 2, cup), 0.0, 2 * np.pi, o.step) for sign in (-1, 1)]
    return [band, *cups]


def _royal_crown(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx, head = _head_width(o)
    base_y = b.y0 + b.height / 24  # sitting just into the top of the head, as a hat does
    half, tall = 0.4 * head, 0.4 * head
    # A band with three points, the middle one the tallest, closed along its base.
    xs = cx + half * np.array([-1.0, -1.0, -0.5, 0.0, 0.5, 1.0, 1.0, -1.0])
    ys = base_y - tall * np.array([0.0, 1.0, 0.55, 1.15, 0.55, 1.0, 0.0, 0.0])
    return [np.stack([xs, ys], axis=1)]


def _arms(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    y = b.y0 + 0.4 * b.height  # below the head, at the shoulders
    reach = b.height / 3 * length_factor(item.what)
    sides = (-1, 1) if n != 1 else (_side_sign(o, item),)
    return [line((o.side_at(y, s), y), (o.side_at(y, s) + s * reach, y - reach / 3)) for s in sides]


def _buttons(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    cx, r = (b.x0 + b.x1) / 2, o.line_width
    count = n if item.count is not None else 3  # a row of three, unless the words say
    return [
        arc((cx, y), (r, r), 0.0, 2 * np.pi, o.step)
        for y in spread(b.y0 + 0.45 * b.height, b.y0 + 0.8 * b.height, count)
    ]


def _lights(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """Lamps (a traffic light's) stacked down the middle of the largest space the drawing
    encloses (``Outline.dial``: its housing), three unless counted, each as wide as
    ``LIGHT_SHARE`` of the space and clear of the next."""
    space = o.dial().box
    count = n if item.count is not None else 3
    r = min(LIGHT_SHARE * space.width, LIGHT_SHARE * space.height / count)
    cx = (space.x0 + space.x1) / 2
    step = space.height / count
    return [arc((cx, space.y0 + (k + 0.5) * step), (r, r), 0.0, 2 * np.pi, o.step) for k in range(count)]


def _fins(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    return fins(o, n, item, _named_side(item))


def _flame(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    if item.place == ON:  # a candle's, rising from its top
        return flame_on_top(o)
    return flame(o, n, item, _named_side(item))


def _ground(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    reach = GROUND_REACH * b.width
    return [line((max(b.x0 - reach, 0.0), b.y1), (min(b.x1 + reach, float(o.ink.shape[1])), b.y1))]


def _rug(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A rug, a mat: a flat oval on the floor under the drawing, centred on it, half again
    its width across and at most a tenth of its height deep each way (the ground band)."""
    b = o.box
    floor = o.ground if o.ground is not None else b.y1
    rx, ry = RUG_SPAN * b.width / 2, max(min(RUG_DEPTH * b.width, b.height / 10 - o.line_width), o.line_width)
    return [arc(((b.x0 + b.x1) / 2, floor), (rx, ry), 0.0, 2 * np.pi, o.step)]


# What each shape draws and the places it suits (the part's place on its whole).
SHAPES: dict[str, tuple[Callable[[Outline, int, PlanItem], list[np.ndarray]], frozenset[str]]] = {
    "wheel": (_wheels, frozenset({BELOW})),
    "legs": (legs, frozenset({BELOW, NEXT_TO})),
    "handle": (_handle, frozenset({NEXT_TO, BELOW, LEFT_OF, RIGHT_OF})),
    "crown": (_crown, frozenset({ON})),
    "mouth": (_mouth, frozenset({IN})),
    "eyes": (_eyes, frozenset({IN})),
    "ears": (_ears, frozenset({ON})),
    "roof": (_roof, frozenset({ON})),
    "hands": (hands, frozenset({IN})),
    "door": (_door, frozenset({IN})),
    "antennae": (_antennae, frozenset({ON})),
    "tail": (_tail, frozenset({NEXT_TO, LEFT_OF, RIGHT_OF})),
    "nose": (_nose, frozenset({IN})),
    "whiskers": (_whiskers, frozenset({IN})),
    "face": (_face, frozenset({IN})),
    "windows": (_windows, frozenset({IN})),
    "portholes": (_portholes, frozenset({IN})),
    "chimney": (_chimney, frozenset({ON})),
    "spout": (lambda o, n, item: spout(o, _side_sign(o, item)), frozenset({NEXT_TO, LEFT_OF, RIGHT_OF})),
    "pincers": (lambda o, n, item: pincers(o), frozenset({NEXT_TO, LEFT_OF, RIGHT_OF, ON})),
    "frame": (lambda o, n, item: frame(o), frozenset({IN, ON, NEXT_TO})),
    "fence": (lambda o, n, item: fence(o, _roomy_side(o, item)), frozenset({NEXT_TO, LEFT_OF, RIGHT_OF})),
    "shell": (lambda o, n, item: shell(o, _tail_sign(o, item)), frozenset({ON, NEXT_TO})),
    "steam": (steam, frozenset({ON, NEXT_TO})),
    "hair": (hair, frozenset({ON})),
    "spikes": (spikes, frozenset({ON})),
    "humps": (humps, frozenset({ON})),
    "spire": (_spire, frozenset({ON})),
    "cross": (_cross, frozenset({ON})),
    "neck_mane": (neck_mane, frozenset({ON, NEXT_TO})),
    "stem": (stem, frozenset({BELOW})),
    "stalk": (stalk, frozenset({ON})),
    "mast": (mast, frozenset({ON})),
    "wings": (wings, frozenset({NEXT_TO, ON})),
    "string": (string, frozenset({BELOW, NEXT_TO})),
    "trunk": (trunk, frozenset({BELOW})),
    "neck": (neck, frozenset({ON})),
    "scoop": (scoop, frozenset({ON})),
    "dome": (dome, frozenset({ON})),
    "lights": (_lights, frozenset({IN})),
    "blades": (blades, frozenset({ON, NEXT_TO})),
    "handlebars": (lambda o, n, item: handlebars(o), frozenset({ON, NEXT_TO})),
    "hat": (_hat, frozenset({ON})),
    "royal_crown": (_royal_crown, frozenset({ON})),
    "headphones": (_headphones, frozenset({ON})),
    "arms": (_arms, frozenset({NEXT_TO, LEFT_OF, RIGHT_OF})),
    "buttons": (_buttons, frozenset({IN})),
    "fins": (_fins, frozenset({NEXT_TO, BELOW, LEFT_OF, RIGHT_OF, ON})),
    "flame": (_flame, frozenset({BELOW, NEXT_TO, LEFT_OF, RIGHT_OF, ON})),
    "numbers": (numbers, frozenset({IN})),
    "ground": (_ground, frozenset({GROUND})),
    "rug": (_rug, frozenset({GROUND})),
    "rays": (rays, frozenset({NEXT_TO, ON, LEFT_OF, RIGHT_OF})),
    "mane": (mane, frozenset({NEXT_TO, ON, LEFT_OF, RIGHT_OF})),
    "petals": (petals, frozenset({NEXT_TO, ON, LEFT_OF, RIGHT_OF})),
    "fronds": (fronds, frozenset({ON})),
    "tuft": (tuft, frozenset({ON})),
    "antlers": (antlers, frozenset({ON})),
    "branches": (branches, frozenset({ON})),
    "rungs": (rungs, frozenset({IN})),
    "armrests": (armrests, frozenset({NEXT_TO, LEFT_OF, RIGHT_OF})),
    "tool_head": (tool_head, frozenset({ON})),
    "shade": (shade, frozenset({ON})),
    "bristles": (bristles, frozenset({BELOW})),
    "rocker": (rocker, frozenset({BELOW})),
    "ladder": (ladder, frozenset({ON})),
    "spots": (spots, frozenset({IN})),
    "stripes": (stripes, frozenset({IN})),
    "mesh": (mesh, frozenset({IN})),
    "bars": (bars, frozenset({IN})),
    "glasses": (glasses, frozenset({ON, IN})),
    "eyebrows": (eyebrows, frozenset({IN, ON})),
    "moustache": (moustache, frozenset({IN})),
    "beard": (beard, frozenset({BELOW, ON, IN})),
    "beak": (beak, frozenset({NEXT_TO, LEFT_OF, RIGHT_OF, ON})),
    "scarf": (scarf, frozenset({IN, ON})),
    "comb": (comb, frozenset({ON})),
    "horn": (horn, frozenset({ON})),
    "spokes": (spokes, frozenset({IN})),
    "strings_along": (strings_along, frozenset({IN})),
    "pips": (pips, frozenset({IN, ON})),
    "arch": (arch, frozenset({ON})),
    "finger_rings": (finger_rings, frozenset({NEXT_TO, IN, LEFT_OF, RIGHT_OF})),
    "screw_base": (screw_base, frozenset({BELOW})),
    "key_teeth": (key_teeth, frozenset({BELOW})),
    "tentacles": (tentacles, frozenset({BELOW})),
    "tripod": (tripod, frozenset({BELOW})),
    "pans": (pans, frozenset({BELOW, NEXT_TO})),
    "sand": (sand, frozenset({IN})),
    "piano_keys": (piano_keys, frozenset({IN, ON, NEXT_TO})),
    "bird_neck": (bird_neck, frozenset({ON, BELOW, NEXT_TO})),
    "fan_blades": (fan_blades, frozenset({ON, NEXT_TO, IN, BELOW})),
    "dorsal_fin": (dorsal_fin, frozenset({ON, NEXT_TO})),
    "hook": (hook, frozenset({IN, BELOW, ON})),
    "tap": (tap, frozenset({ON})),
    "body": (lambda o, n, item: body(o, n, item, _named_side(item)), frozenset({BELOW, NEXT_TO, LEFT_OF, RIGHT_OF})),
}
# The part words and their shape (data/words.toml).
PART_SHAPES = word_map("part_shapes", tuple(SHAPES))
# A whole's part drawn with another shape than the part word's, or ("") with none, left to
# the fitted doodle: a windmill's sails are blades, no boat's triangle (data/words.toml).
WHOLE_PART_SHAPES = word_map("whole_part_shapes", (*SHAPES, ""))
# The marks drawn as a shape (data/words.toml: a fence beside the drawing).
MARK_SHAPES = word_map("mark_shapes", tuple(SHAPES))
# Words before a whole's name that are no part of it ("the palm tree"; data/words.toml).
STOP_WORDS = word_set("stop_words")
GENERIC_PART_WORDS = word_set("generic_part_words")
# Things whose crown is their leaves, not a hat (data/words.toml).
GROWERS = word_set("growers")
# Animals whose ears are round, not pointed (data/words.toml).
ROUND_EARED = word_set("round_eared")
# Parts side by side (legs, rays) are at least this many line widths apart: a line and two
# widths of paper between neighbours, the least gap stage 1's strokes keep apart.
ROOM_WIDTHS = 3.0
# The source a plan item drawn by this drawer is given (``PlanItem.source``).
SHAPE_SOURCE = "a drawn shape"


def shape_of(item: PlanItem) -> str | None:
    """The shape that draws ``item``, None when it is no part, its word has none or its
    place does not suit it (a place none knows suits a shape its whole's name gives); a mark on the ground (a ground line) is a ``ground`` line."""
    if item.kind == MARK and item.box is not None and singular(item.what.split()[-1]) in MARK_SHAPES:
        return MARK_SHAPES[singular(item.what.split()[-1])]
    if item.kind == MARK and item.place == GROUND and item.box is not None:
        return "ground"
    if item.kind != PART or item.box is None or not item.what:
        return None
    words = item.what.split()
    if len(words) > 1 and singular(words[-1]) in GENERIC_PART_WORDS:
        words = words[:-1]  # "the screw part": a screw
    head = singular(words[-1])
    whole = _whole_words(item)
    # this whole's part drawn otherwise (a windmill's sails), by its full name first (a palm tree's leaves)
    keys = [" ".join([*whole[:-1], singular(whole[-1]), head]), f"{singular(whole[-1])} {head}"] if whole else []
    key = next((k for k in keys if k in WHOLE_PART_SHAPES), None)
    named = " ".join([*words[:-1], head])  # "finger holes": a finger hole
    own = PART_SHAPES.get(named) or PART_SHAPES.get(words[-1]) or PART_SHAPES.get(head)
    shape = (WHOLE_PART_SHAPES[key] or None) if key is not None else own
    # a part the whole's name gives a shape knows its own place (a traffic light's lights)
    placed = item.place in SHAPES[shape][1] if shape is not None else False
    if shape is None or not (placed or (key is not None and item.place is None)):
        return None
    return shape


def _whole_words(item: PlanItem) -> list[str]:
    """The words of the whole a part belongs to, without its articles ("the palm tree": palm tree)."""
    return [w for w in (item.belongs_to or "").split() if w not in STOP_WORDS]


def count_of(item: PlanItem, box: Box) -> int:
    """How many of the part: the item's count, else by its word (a pair for a plural; legs:
    as many as the whole has (``leg_counts``: a spider's eight), else four under a body
    longer than tall, unless one pair is named, "back legs")."""
    if item.count is not None:
        return max(int(item.count), 1)
    words = item.what.split()
    plural = singular(words[-1]) != words[-1]
    if not plural:
        return 1
    if PART_SHAPES.get(singular(words[-1])) != "legs" or _PAIR_WORDS & set(words):
        return 2
    counted = [LEG_COUNTS[singular(w)] for w in _whole_words(item) if singular(w) in LEG_COUNTS]
    if counted:
        return counted[-1]
    return 4 if box.width > box.height else 2


def room_for(o: Outline, shape: str = "") -> int:
    """The most parts the outline holds side by side: one per ``ROOM_WIDTHS`` line widths
    of its box's longer side, or of the ring round it for parts set round it (rays,
    petals); closer, they overlap into a blot. "A million legs" draws that many."""
    span = np.pi * (o.box.width + o.box.height) / 2 if shape in ROUND_SHAPES else max(o.box.width, o.box.height)
    return max(1, int(span // (ROOM_WIDTHS * o.line_width)))


def draw_shapes(plan: Plan, ink: np.ndarray, line_width: float) -> tuple[Plan, list[Shaped]]:
    """The plan's parts that have a shape (``shape_of``), drawn on the outline of ``ink``
    ((H, W) bool: the drawing with any sibling already drawn for it) without its ground
    marks (``ground_marks``) and cut to each
    item's box. A body goes first, and the parts of its whole are planned again on the
    drawing with it (``plan.replanned``: legs under the body, not the head). A part on the
    outline waits for the fitted doodle when the plan adds a part without a shape that
    would change the outline (legs under a body still to draw).

    Returns:
        the plan with those items' ``source`` saying so, and the parts drawn.
    """
    # The parts go on the drawn thing, not on the ground line it stands on (a car's wheels
    # on its underside, not round the line).
    ink, ground = peel_ground(ink)
    ink = without_sky(ink, peeled=True)  # nor on a sun or a bird drawn apart over it
    box = ink_bbox(ink)
    if box is None:
        return plan, []
    plan, ink, drawn, trunk = _body_first(plan, ink, float(line_width))
    box = ink_bbox(ink) or box
    pending = [i for i in plan.items if i.source == "plan" or i.source == "region"]
    # A shape on the outline waits while a part without one would change that outline (legs
    # and a tail for a body still to draw); parts inside it (a mouth, a door) never wait.
    reshaped = any(i.kind == PART and shape_of(i) is None and i.place != IN for i in pending)
    outline = Outline(ink, box, float(line_width), ground)
    items = []
    for item in plan.items:
        shape = _worn(shape_of(item) if item in pending else None, item, outline)
        if shape is None or (reshaped and item.place != IN):
            items.append(item)
            continue
        if any(d.shape == shape and d.item.box == item.box for d in drawn):
            # "the padlock has no shackle, add the loop on top": one part named twice, drawn once
            items.append(replace(item, source=f"{SHAPE_SOURCE} ({shape})"))
            continue
        own = _owner_outline(outline, item)
        on, asked = own.head() if shape in HEAD_SHAPES else own, item
        if shape in ON_DRAWN and drawn:
            on = replace(own, ink=own.ink | _stroke_ink([s for d in drawn for s in d.strokes], ink.shape, line_width))
            on = replace(on, box=ink_bbox(on.ink) or on.box)
        if trunk is not None and shape in HUNG_FROM_BODY and item.belongs_to == trunk.item.belongs_to:
            # Legs and a tail hang from the body just drawn: on its outline, the tail at its
            # rear (the end away from the head).
            on = trunk.outline
            asked = replace(item, what=f"{'left' if trunk.rear < 0 else 'right'} {item.what}")
        count = min(count_of(item, on.box), room_for(on, shape))
        under_body = trunk is not None and on is trunk.outline and shape == "legs"
        laid = legs_under(on, count) if under_body else SHAPES[shape][0](on, count, asked)
        strokes = _cut([_dense(s, outline.step) for s in laid], item.box, ink.shape)
        if not strokes:
            items.append(item)
            continue
        item = replace(item, source=f"{SHAPE_SOURCE} ({shape})")
        items.append(item)
        drawn.append(Shaped(item, shape, tuple(strokes)))
    return replace(plan, items=tuple(items)), drawn


def _owner_outline(outline: Outline, item: PlanItem) -> Outline:
    """``outline`` seen from the drawn thing ``item`` goes on (``PlanItem.whole``: the sink
    under a mirror, a jellyfish among bubbles): its ink within that box, grown by the
    outline's ``join_radius`` (a pen's gaps at its edge), and the box of that ink; the
    whole ``outline`` when the item has no such box or it holds no ink."""
    if item.whole is None:
        return outline
    grow = outline.join_radius
    x0, y0, x1, y1 = item.whole
    near = np.zeros_like(outline.ink)
    near[max(int(np.ceil(y0 - grow)), 0) : max(int(np.ceil(y1 + grow)), 0),
         max(int(np.ceil(x0 - grow)), 0) : max(int(np.ceil(x1 + grow)), 0)] = True  # fmt: skip
    box = ink_bbox(outline.ink & near)
    return outline if box is None else replace(outline, ink=outline.ink & near, box=box)


def _worn(shape: str | None, item: PlanItem, outline: Outline) -> str | None:
    """A crown is worn on a drawing with a head that is no grower's (a princess's crown; a
    tree's crown is its leaves): the word "crown" itself, on a whole not in ``growers``."""
    if shape != "crown" or singular(item.what.split()[-1]) != "crown":
        return shape
    whole = _whole_words(item)
    if whole and singular(whole[-1]) in GROWERS:
        return shape
    return "royal_crown" if outline.has_head() else shape


@dataclass(frozen=True)
class _Trunk:
    """A body drawn for the plan: its item, its own outline, and its rear's side (+1 right,
    -1 left: the end away from the head)."""

    item: PlanItem
    outline: Outline
    rear: int


def _body_first(plan: Plan, ink: np.ndarray, line_width: float) -> tuple[Plan, np.ndarray, list[Shaped], _Trunk | None]:
    """The plan's first body drawn (``body_shape``) on ``ink``'s outline, anywhere on the
    canvas (a body is larger than the head it is planned from), the ink with it, the plan
    with the other parts of its whole planned again on that ink, and the body."""
    index = next(
        (k for k, i in enumerate(plan.items) if i.source in ("plan", "region") and shape_of(i) == "body"), None
    )
    if index is None:
        return plan, ink, [], None
    item = plan.items[index]
    head = Outline(ink, ink_bbox(ink), line_width)  # type: ignore[arg-type]
    strokes = _cut([_dense(s, head.step) for s in body(head, 1, item, _named_side(item))], None, ink.shape)
    if not strokes:
        return plan, ink, [], None
    item = replace(item, source=f"{SHAPE_SOURCE} (body)")
    own = _raster(strokes, ink.shape, line_width)
    ink = ink | own
    whole = ink_bbox(ink) or head.box
    size = (int(ink.shape[0]), int(ink.shape[1]))
    items = [
        item if k == index
        else replanned(i, whole, size) if i.kind == PART and i.source == "plan" and i.belongs_to == item.belongs_to
        else i
        for k, i in enumerate(plan.items)
    ]  # fmt: skip
    trunk_box = ink_bbox(own) or whole
    rear = 1 if (trunk_box.x0 + trunk_box.x1) / 2 > (head.box.x0 + head.box.x1) / 2 else -1
    trunk = _Trunk(item, Outline(own, trunk_box, line_width), rear)
    return replace(plan, items=tuple(items)), ink, [Shaped(item, "body", tuple(strokes))], trunk


def _raster(strokes: list[np.ndarray], size: tuple[int, ...], line_width: float) -> np.ndarray:
    """(H, W) bool: ``strokes`` (canvas pixels) drawn a line width wide."""
    mask = np.zeros(size[:2], dtype=bool)
    for stroke in strokes:
        points = _dense(stroke, 0.5)
        cols = np.clip(points[:, 0].astype(int), 0, size[1] - 1)
        rows = np.clip(points[:, 1].astype(int), 0, size[0] - 1)
        mask[rows, cols] = True
    return dilate(mask, int(np.ceil(line_width / 2)))


def _stroke_ink(strokes: list[np.ndarray], shape: tuple[int, ...], line_width: float) -> np.ndarray:
    """(H, W) bool: the pixels the strokes (dense polylines) cover, a line width wide."""
    ink = np.zeros(shape[:2], dtype=bool)
    for stroke in strokes:
        cells = np.round(_dense(stroke, 0.5)).astype(int)
        inside = (cells[:, 0] >= 0) & (cells[:, 0] < shape[1]) & (cells[:, 1] >= 0) & (cells[:, 1] < shape[0])
        ink[cells[inside, 1], cells[inside, 0]] = True
    return dilate(ink, max(int(np.ceil(line_width / 2)), 1))


def _dense(stroke: np.ndarray, step: float) -> np.ndarray:
    """The polyline (P, 2) with points added along each segment, at most ``step`` apart."""
    pieces = [stroke[:1]]
    for a, z in zip(stroke[:-1], stroke[1:], strict=True):
        count = max(int(np.ceil(np.hypot(*(z - a)) / step)), 1)
        pieces.append(a + (z - a) * np.arange(1, count + 1)[:, None] / count)
    return np.concatenate(pieces)


def _cut(strokes: list[np.ndarray], box, size: tuple[int, ...]) -> list[np.ndarray]:
    """Each stroke whole when at least ``plan.KEEP_SHARE`` of it lies in ``box`` (x0, y0,
    x1, y1), as ``Plan.keep`` keeps a doodle's, or when it is a ring whose middle lies in
    the box (half a wheel is no wheel), else its pieces in the box; all within the canvas,
    two points or more each."""
    height, width = size[:2]
    x0, y0, x1, y1 = box if box is not None else (0.0, 0.0, float(width), float(height))
    pieces = []
    for stroke in strokes:
        inside = (stroke[:, 0] >= x0) & (stroke[:, 0] <= x1) & (stroke[:, 1] >= y0) & (stroke[:, 1] <= y1)
        mx, my = stroke.mean(axis=0)
        ring = bool(np.allclose(stroke[0], stroke[-1])) and x0 <= mx <= x1 and y0 <= my <= y1
        if inside.mean() >= KEEP_SHARE or ring:
            inside[:] = True
        inside &= (stroke[:, 0] >= 0) & (stroke[:, 0] <= width) & (stroke[:, 1] >= 0) & (stroke[:, 1] <= height)
        pieces += [stroke[s:e] for s, e in runs(inside) if e - s >= 2]
    return pieces

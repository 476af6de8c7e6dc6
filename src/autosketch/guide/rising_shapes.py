"""Shapes that rise from a drawing's top or hang from its bottom: steam, hair, wings, a
string, a trunk.

On the drawing's box B (w x h) and its line width; every length is a share of B or of
its head (``Outline.head``, for hair), or a number of line widths.

- ``steam``: ``STEAM_WISPS`` wavy lines (or as many as counted) rising from just above
  the middle three fifths of the drawing's top (the columns with ink in B's top quarter:
  a cup's rim), ``STEAM_RISE`` h tall, each swaying a line width and a
  half either way twice on the way up (steam from a cup, a bowl, a pot);
- ``hair``: short strokes standing out of the head's top outline, one every
  ``HAIR_SPACING_WIDTHS`` line widths over its middle ``HAIR_SPAN``, each ``HAIR_LENGTH``
  of the head's height long;
- ``wings``: on a body seen from above (the main piece ``UPRIGHT_BODY`` times as tall as
  wide: a dragonfly), leaves spread from both its sides; else leaves rising from the top of
  the body's middle (the largest space the ink encloses), swept back (to the free side, ``side_shapes.free_side``: away from the
  head), each ``WING_LENGTH`` of the body's longer side long; an aircraft's
  (``aircraft`` in data/words.toml) is one wing swept down and back across its middle;
- ``shell``: a spiral sitting on the body's back, ``SHELL_SPAN`` of B's width across,
  its middle a tenth of B's width toward the rear (a snail's head and stalks go ahead of
  it);
- ``string``: a gentle wave hanging from the drawing's lowest point (a balloon's knot, a
  kite's tail), ``STRING_LENGTH`` h long;
- ``trunk``: two lines down from the bottom of the middle of a crown to the ground, a
  ``TRUNK_WIDTH`` of B's width apart;
- ``flame`` on top (a candle's, a torch's): a teardrop rising from the middle of the
  drawing's top, ``FLAME_WIDTH`` of the top's width across (the columns inked in B's top
  quarter: the candle, not its holder) and ``FLAME_TALL`` times as tall as it is wide;
- ``scoop``: a scoop of ice cream, a wavy-edged ball ``SCOOP_SPAN`` times the top's width
  across, sitting on the middle of the drawing's top (a cone's rim); a ``dome`` (a bun's
  top, a lid): a half oval as wide as the rim (its highest unbroken line of ink
  ``RIM_SHARE`` of B long: under a kettle's handle) and ``DOME_HEIGHT`` of that tall, on it;
- ``blades``: a windmill's sails, four (or as many as counted) long narrow blades spread
  evenly round a hub at the middle of the drawing's top, crossed like an X, each
  ``BLADE_LENGTH`` h long;
- ``spikes``: a zigzag of pointed teeth standing out of the back of the drawing's main
  piece (a hedgehog's spines, a dinosaur's, a cactus's): along the upper hull of its top outline (a line
  laid over its highest ink, as a back is drawn over the legs and belly), from its
  highest point to the other end when that point is in an outer third of B (a head: the
  back runs away from it), else over its middle ``SPIKE_SPAN``; each tooth ``SPIKE_LENGTH`` h long and half
  that wide at its base, and at least ``SPIKE_GAP_WIDTHS`` line widths wide; a horse's
  ``neck_mane``: the same down the ``NECK_SHARE`` of the back nearest the head, on its
  top outline itself (not bridging the neck's hollow);
- ``stem``: a flower's stem, a line down from the lowest ink under the middle of the head
  to the ground line (else ``STEM_LENGTH`` h long), bowing a line width and a half; a
  fruit's ``stalk``: a short curve rising out of the middle of its top, ``STALK_LENGTH`` h
  long and leaning to the right; a boat's ``mast``: a line up from the middle of its top,
  ``MAST_HEIGHT`` h tall;
- ``neck``: an instrument's neck (a guitar's, a violin's), a long box rising from the
  middle of the body's top, ``NECK_WIDTH`` of B's width across and ``NECK_LENGTH`` h
  long (the part's box allowing), with a head ``NECK_HEAD`` times as wide at its end.
"""

from __future__ import annotations

import numpy as np

from autosketch.guide.plan import PlanItem
from autosketch.guide.prompt import singular
from autosketch.guide.shape_outline import Outline, arc, length_factor, line, quadratic, runs, spread, upper_hull
from autosketch.guide.side_shapes import free_side
from autosketch.guide.words import word_set

# Steam: three wisps unless counted, rising half the drawing's height, swaying this many
# line widths either way (a wisp straighter than that reads as a stick).
STEAM_WISPS = 3
STEAM_RISE = 0.5
STEAM_SWAY_WIDTHS = 1.5
# Hair: a stroke every this many line widths (closer, they merge into a blot) over this
# share of the head's top, each this share of the head's height long.
HAIR_SPACING_WIDTHS = 3.0
HAIR_SPAN = 0.7
HAIR_LENGTH = 0.25
# A wing is this share of the body's longer side long and half that wide.
WING_LENGTH = 0.5
# A body at least this many times as tall as wide is seen from above, head up (a
# dragonfly's, a butterfly's): its wings spread from both sides, rooted this share of its
# height down (the thorax, behind the head), each this share of its height long (a
# dragonfly's span is about its length), a pair a side fanned this far either side of level.
UPRIGHT_BODY = 1.5
WING_ROOT = 0.3
SPREAD_WING = 0.5
WING_FAN = np.radians(20.0)
# A shell is this share of the body's length across and winds in this many turns.
SHELL_SPAN = 0.45
SHELL_TURNS = 2.0
# A string hangs this share of the drawing's height (a balloon's is longer than the
# balloon), swaying a line width and a half either way.
STRING_LENGTH = 1.2
# A trunk is this share of the crown's width across and stands down to the ground (the
# canvas's lower edge less a line width), at most this many crown heights long.
TRUNK_WIDTH = 0.18
TRUNK_MAX = 1.0
# A flame on top is this share of the top's width across and this many times as tall.
FLAME_WIDTH = 0.6
FLAME_TALL = 1.6
# A scoop is this many times as wide as the top it sits on (it bulges past a cone's rim).
SCOOP_SPAN = 1.15
# A dome (a bun's top, a lid) is as wide as the top it covers and this share of it tall; it
# rests on the rim, the highest unbroken line of ink a third of the drawing's width long or
# more (a kettle's handle arching over its top is narrower, its spout apart).
DOME_HEIGHT = 0.4
RIM_SHARE = 1 / 3
# A windmill's blade is this share of the mill's height long (its sails span about its
# height) and this share of its length wide.
BLADE_LENGTH = 0.55
BLADE_WIDTH = 0.18
# A long-necked bird's neck rises this many times its body's height above it; its head is
# this share of the body's height across (tall).
BIRD_NECK = 1.2
BIRD_HEAD = 0.12
# A dorsal fin stands this share of its body's height tall on a base this share of its length.
DORSAL_HEIGHT = 0.6
DORSAL_BASE = 0.18
# A fan's blades (three unless counted, as most fans have) reach this share of the way from
# the hub (its guard's middle) to the guard, each this share of its length wide at its tip.
FAN_BLADES = 3
FAN_REACH = 0.8
FAN_BLADE_WIDTH = 0.6
# A neck is this share of the body's width across and this share of its height long (a
# guitar's neck is about as long as its body), ending in a head this many times as wide.
NECK_WIDTH = 0.15
NECK_LENGTH = 1.0
NECK_HEAD = 1.6
# Spikes: each tooth this share of B's height long (a hedgehog's spines are about a fifth
# of its height), its base half as wide and never narrower than this many line widths (a
# narrower tooth's two sides merge into one line); over this share of a back with no head.
SPIKE_LENGTH = 0.18
SPIKE_GAP_WIDTHS = 3.0
SPIKE_SPAN = 0.8
# A camel's humps stand on its back, the longest level stretch of its top (its height
# within this many line widths), over this share of it, as tall as this share of that.
LEVEL_WIDTHS = 2.0
HUMP_SPAN = 0.7
HUMP_HEIGHT = 0.3
# A horse's mane runs down its neck: the third of the back nearest the head, along its
# outline smoothed over this many line widths.
NECK_SHARE = 0.35
SPIKE_SMOOTH_WIDTHS = 4.0
# A stem hangs this share of the flower's height below it when there is no ground to reach
# (a flower's stem is longer than its head); a fruit's stalk rises this share of it; a mast
# stands this share of the hull's height above it (sails are taller than the hull).
STEM_LENGTH = 1.5
STALK_LENGTH = 0.2
MAST_HEIGHT = 1.5
AIRCRAFT = word_set("aircraft")


def steam(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    count = n if item.count is not None else STEAM_WISPS
    rise = STEAM_RISE * b.height
    sway = STEAM_SWAY_WIDTHS * o.line_width
    # The opening steam leaves by: the columns with ink in B's top quarter (a cup's rim,
    # not its saucer or the spoon beside it), their middle three fifths.
    middle, width = _top_span(o)
    a, z = middle - width / 2, middle + width / 2
    wisps = []
    for x in spread(a + (z - a) / 5, z - (z - a) / 5, count):
        bottom = o.highest_at(x) - 2 * o.line_width
        t = np.linspace(0.0, 1.0, max(int(np.ceil(rise / o.step)), 8) + 1)
        wisps.append(np.column_stack([x + sway * np.sin(4 * np.pi * t), bottom - rise * t]))
    return wisps


def hair(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    head = o.head()
    b = head.box
    middle, span = (b.x0 + b.x1) / 2, HAIR_SPAN * b.width
    length = HAIR_LENGTH * b.height * length_factor(item.what)
    count = max(int(span // (HAIR_SPACING_WIDTHS * o.line_width)), 3)
    strokes = []
    for x in spread(middle - span / 2, middle + span / 2, count):
        top = o.highest_at(x)
        lean = (x - middle) / (span / 2) * length / 2  # out from the crown of the head
        strokes.append(np.array([[x, top], [x + lean, top - length]]))
    return strokes


def wings(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    piece = o.main_piece()
    if piece.box.height >= UPRIGHT_BODY * piece.box.width:  # seen from above, head up: out to both sides
        return _spread_wings(piece, max(n, 2) if item.count is not None else 2)
    body = o.dial()  # the largest space the ink encloses: a bird's body, not its head
    b = body.box
    length = WING_LENGTH * max(b.width, b.height)
    middle = (b.x0 + b.x1) / 2
    back = float(free_side(o) or -1)  # away from the head (what sticks out of the body)
    owner = (item.belongs_to or "").split()
    if owner and (owner[-1] in AIRCRAFT or singular(owner[-1]) in AIRCRAFT):
        # One wing swept down and back across the fuselage, from its top to below it.
        top, low = b.y0, b.y1 + length / 3
        return [np.array([(middle - back * length / 4, top), (middle + back * length / 4, low),
                          (middle + back * length / 2, low), (middle, top)])]  # fmt: skip
    leaves = []
    count = max(n, 1)
    for k in range(count):
        x = middle + (k - (count - 1) / 2) * length / 3
        root = np.array([x, body.highest_at(x)])
        tip = root + [back * length / 2, -length * 0.8]  # up and swept back
        upper = quadratic(root, root + [back * length / 8, -length * 0.7], tip, o.step)
        lower = quadratic(tip, root + [back * length * 0.6, -length * 0.1], root, o.step)
        leaves.append(np.concatenate([upper, lower]))
    return leaves


def _spread_wings(piece: Outline, count: int) -> list[np.ndarray]:
    """Wings spread out of both sides of a long body seen from above (a dragonfly's, a
    butterfly's): half of ``count`` a side (the extra one on the right), rooted at the
    body's sides ``WING_ROOT`` of its height down (behind the head), each a leaf
    ``SPREAD_WING`` of the body's height long, fanned from a little forward to back."""
    b = piece.box
    length = SPREAD_WING * b.height
    y = b.y0 + WING_ROOT * b.height
    strokes = []
    for sign, many in ((-1, count // 2), (1, count - count // 2)):
        root = np.array([piece.side_at(y, sign), y])
        for angle in np.linspace(-WING_FAN, WING_FAN, many) if many > 1 else [0.0]:
            along = np.array([sign * np.cos(angle), np.sin(angle)])  # out, and forward (up) or back
            across = np.array([-along[1], along[0]]) * length / 8
            tip = root + along * length
            upper = quadratic(root, root + along * length / 2 + across, tip, piece.step)
            lower = quadratic(tip, root + along * length / 2 - across, root, piece.step)
            strokes.append(np.concatenate([upper, lower]))
    return strokes


def neck_mane(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A horse's mane: spikes down the neck only, the ``NECK_SHARE`` of the back nearest
    the head, on the neck's own outline (its hollow is where the mane grows)."""
    return spikes(o, n, item, NECK_SHARE, over_hollows=False)


def spikes(o: Outline, n: int, item: PlanItem, share: float = 1.0, over_hollows: bool = True) -> list[np.ndarray]:
    o = o.main_piece()  # the animal, not the trough beside it
    b = o.box
    xs, tops = o.highest()
    if xs.size < 2:
        return []
    if over_hollows:
        hull_x, hull_y = upper_hull(xs, tops)
    else:  # the outline itself, smoothed over a few line widths (a hand's wobble is no tooth)
        window = max(int(round(SPIKE_SMOOTH_WIDTHS * o.line_width)), 1)
        padded = np.pad(tops, window // 2, mode="edge")
        hull_x, hull_y = xs, np.convolve(padded, np.ones(window) / window, mode="valid")[: len(xs)]
    peak = float(hull_x[np.argmin(hull_y)])
    if min(peak - b.x0, b.x1 - peak) < b.width / 3:  # highest at one end, a head: the back runs from its top
        a, z = (
            (peak, peak + share * (b.x1 - peak)) if peak - b.x0 < b.width / 2 else (peak - share * (peak - b.x0), peak)
        )
    else:
        margin = (1 - SPIKE_SPAN) * b.width / 2
        a, z = b.x0 + margin, b.x1 - margin
    length = SPIKE_LENGTH * b.height * length_factor(item.what)
    base = max(length / 2, SPIKE_GAP_WIDTHS * o.line_width)
    # The back as a polyline sampled finely, then walked a tooth's base at a time.
    t = np.linspace(a, z, max(int(np.ceil((z - a) / o.step)), 2) + 1)
    back = np.column_stack([t, np.interp(t, hull_x, hull_y)])
    along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(back, axis=0).T))])
    teeth = max(int(along[-1] // base), 1) if item.count is None else max(n, 1)
    marks = np.linspace(0.0, along[-1], 2 * teeth + 1)
    points = np.column_stack([np.interp(marks, along, back[:, 0]), np.interp(marks, along, back[:, 1])])
    tangent = np.gradient(points, axis=0)
    normal = np.column_stack([tangent[:, 1], -tangent[:, 0]])  # the outward (upper) side, y down
    normal /= np.maximum(np.hypot(normal[:, 0], normal[:, 1]), 1e-9)[:, None]
    normal[normal[:, 1] > 0] *= -1  # always pointing up and away from the body
    points[1::2] += normal[1::2] * length
    return [points]


def humps(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """``n`` humps (a camel's) standing on the back: the longest level stretch of the main
    piece's top outline (its highest ink per column within ``LEVEL_WIDTHS`` line widths of
    the stretch's start), domes side by side over ``HUMP_SPAN`` of it, centred, each
    ``HUMP_HEIGHT`` of its length tall over all of them, their feet on the back's ink."""
    piece = o.main_piece()
    xs, tops = piece.highest()
    if xs.size < 2:
        return []
    best = (0, 0)
    start = 0
    for k in range(1, len(xs) + 1):
        if k == len(xs) or abs(tops[k] - tops[start]) > LEVEL_WIDTHS * o.line_width or xs[k] - xs[k - 1] > 1:
            if k - start > best[1] - best[0]:
                best = (start, k)
            start = k
    a, z = float(xs[best[0]]), float(xs[best[1] - 1] + 1)
    span = HUMP_SPAN * (z - a)
    width = span / max(n, 1)
    left = (a + z) / 2 - span / 2
    domes = []
    for k in range(max(n, 1)):
        x0 = left + k * width
        feet = [piece.highest_at(x) for x in (x0, x0 + width)]
        tall = HUMP_HEIGHT * span
        dome = arc((x0 + width / 2, (feet[0] + feet[1]) / 2), (width / 2, tall), np.pi, 2 * np.pi, o.step)
        dome[0, 1], dome[-1, 1] = feet  # standing on the back at both feet
        domes.append(dome)
    return [np.concatenate(domes)]


def shell(o: Outline, rear: int) -> list[np.ndarray]:
    """A spiral shell on the body's back, its middle toward the ``rear`` side (+1 right)."""
    b = o.box
    r = SHELL_SPAN * b.width / 2
    x = (b.x0 + b.x1) / 2 + rear * b.width / 10
    base = o.highest_at(x)
    cx, cy = x, base - r
    t = np.linspace(0.0, 2 * np.pi * SHELL_TURNS, max(int(np.ceil(2 * np.pi * SHELL_TURNS * r / o.step)), 16) + 1)
    radius = r * (1.0 - 0.85 * t / t[-1])  # from the rim in to a small eye
    angle = np.pi / 2 + rear * t  # from the base, winding up the rear side first
    return [np.column_stack([cx + radius * np.cos(angle), cy + radius * np.sin(angle)])]


def string(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    xs, low = o.lowest()
    k = int(np.argmax(low))
    x, y = xs[k], low[k]
    drop = STRING_LENGTH * o.box.height
    room = o.ink.shape[0] - o.line_width - y
    drop = max(min(drop, room), o.line_width)
    t = np.linspace(0.0, 1.0, max(int(np.ceil(drop / o.step)), 8) + 1)
    return [np.column_stack([x + 1.5 * o.line_width * np.sin(2 * np.pi * t), y + drop * t])]


def trunk(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    middle, half = (b.x0 + b.x1) / 2, TRUNK_WIDTH * b.width / 2
    ground = min(o.ink.shape[0] - o.line_width, b.y1 + TRUNK_MAX * b.height)
    return [np.array([[x, o.lowest_at(x)], [x, ground]]) for x in (middle - half, middle + half)]


def _top_span(o: Outline) -> tuple[float, float]:
    """(middle, width) of the columns inked in B's top quarter (a candle's top, a cup's rim)."""
    b = o.box
    top = np.flatnonzero(o.ink[int(b.y0) : int(np.ceil(b.y0 + b.height / 4)), int(b.x0) : int(np.ceil(b.x1))].any(0))
    if not top.size:
        return (b.x0 + b.x1) / 2, b.width
    return b.x0 + (top[0] + top[-1] + 1) / 2, float(top[-1] + 1 - top[0])


def _rim(o: Outline) -> tuple[float, float, float]:
    """(middle, width, row) of the drawing's rim: its highest row holding one unbroken line
    of ink (gaps of a line width aside) at least ``RIM_SHARE`` of B's width long, and that
    line's middle and length (a pot's top, under a kettle's handle arching over it)."""
    b = o.box
    band = o.ink[int(b.y0) : int(np.ceil(b.y1)), int(b.x0) : int(np.ceil(b.x1))]
    gap = max(int(np.ceil(o.line_width)), 1)
    for k, row in enumerate(band):
        # the row's runs of ink, joined across gaps of a line width (a pen's wobble)
        merged: list[list[int]] = []
        for s, e in runs(row):
            if merged and s - merged[-1][1] <= gap:
                merged[-1][1] = e
            else:
                merged.append([s, e])
        widest = max(merged, key=lambda r: r[1] - r[0], default=None)
        if widest is not None and widest[1] - widest[0] >= RIM_SHARE * b.width:
            return b.x0 + (widest[0] + widest[1]) / 2, float(widest[1] - widest[0]), b.y0 + k
    middle, width = _top_span(o)
    return middle, width, o.highest_at(middle)


def flame_on_top(o: Outline) -> list[np.ndarray]:
    middle, width = _top_span(o)
    half = max(FLAME_WIDTH * width / 2, o.line_width)
    tall = FLAME_TALL * 2 * half
    base = o.highest_at(middle) - o.line_width
    t = np.linspace(0.0, 1.0, max(int(np.ceil(tall / o.step)), 8) + 1)
    bulge = half * np.sin(np.pi * t) * (1 - 0.5 * t)  # round below, a point at the tip
    one = np.column_stack([middle + bulge, base - tall * t])
    other = np.column_stack([middle - bulge, base - tall * t])
    return [np.concatenate([one, other[::-1][1:]])]


def scoop(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    middle, width = _top_span(o)
    r = SCOOP_SPAN * width / 2
    base = o.highest_at(middle)
    cy = base - r + o.line_width  # resting in the rim, not floating over it
    t = np.linspace(0.0, 2 * np.pi, max(int(np.ceil(2 * np.pi * r / o.step)), 16) + 1)
    wave = 1.0 - 0.08 * np.abs(np.sin(3.0 * t))  # a soft, lumpy edge: ice cream, not a ring
    return [np.column_stack([middle + r * wave * np.cos(t), cy + r * wave * np.sin(t)])]


def dome(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    middle, width, rim = _rim(o)
    base = rim - o.line_width  # resting on the top, a line clear of it
    half, tall = width / 2, DOME_HEIGHT * width
    cap = arc((middle, base), (half, tall), np.pi, 2 * np.pi, o.step)
    return [np.concatenate([cap, [[middle - half, base]]])]  # closed along its flat bottom


def blades(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    middle, _ = _top_span(o)
    hub = np.array([middle, o.highest_at(middle) + o.line_width])
    count = n if item.count is not None else 4
    length = BLADE_LENGTH * o.box.height
    if item.box is not None:  # as long as the part's box allows above the hub
        length = max(min(length, hub[1] - item.box[1] - o.line_width), 2 * o.line_width)
    strokes = []
    for k in range(count):
        a = np.pi / 4 + 2 * np.pi * k / count  # an X first, as sails are drawn at rest
        along, across = np.array([np.cos(a), -np.sin(a)]), np.array([np.sin(a), np.cos(a)])
        near, tip = hub + along * length * 0.15, hub + along * length
        half = BLADE_WIDTH * length / 2
        strokes.append(np.stack([near, near + across * half, tip + across * half, tip - across * half,
                                 near - across * half, near]))  # fmt: skip
    return strokes


def dorsal_fin(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A fin on the back (a shark's, a dolphin's): a swept triangle standing on the highest
    point of the back within the middle half of the body (its main piece), ``DORSAL_HEIGHT``
    of the body's height tall, its base ``DORSAL_BASE`` of the body's length, its tip swept
    back toward the body's farther end from that point (the tail)."""
    body = o.main_piece()
    b = body.box
    xs, ys = body.highest()
    middle = (xs >= b.x0 + b.width / 4) & (xs <= b.x1 - b.width / 4)
    if not middle.any():
        return []
    k = int(np.argmin(np.where(middle, ys, np.inf)))
    x, y = float(xs[k]), float(ys[k])
    back = 1 if b.x1 - x > x - b.x0 else -1  # the tail: the farther end
    base, tall = DORSAL_BASE * b.width, DORSAL_HEIGHT * b.height
    front, rear = x - back * base / 2, x + back * base / 2
    tip = (x + back * base * 0.6, y - tall)
    lead = quadratic((front, body.highest_at(front)), (x - back * base * 0.1, y - tall * 0.8), tip, o.step)
    trail = quadratic(tip, (x + back * base * 0.35, y - tall * 0.4), (rear, body.highest_at(rear)), o.step)
    return [np.concatenate([lead, trail[1:]])]


def fan_blades(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A fan's (a propeller's) blades round the hub in the middle of the largest space its
    ink encloses (the guard, ``Outline.dial``): each a paddle widening out from the hub."""
    b = o.dial().box
    hub = np.array([(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2])
    count = n if item.count is not None else FAN_BLADES
    length = FAN_REACH * min(b.width, b.height) / 2
    strokes = []
    for k in range(count):
        a = -np.pi / 2 + 2 * np.pi * k / count  # the first straight up
        along, across = np.array([np.cos(a), np.sin(a)]), np.array([-np.sin(a), np.cos(a)])
        half = FAN_BLADE_WIDTH * length / 2
        root, tip = hub + along * 2 * o.line_width, hub + along * length
        edge = [root, tip + across * half, tip + along * half / 2, tip - across * half, root]
        strokes.append(np.array(edge))
    return strokes


def bird_neck(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A long-necked bird's neck and head (a swan's, a goose's): an S rising from the top of
    its body's front end (its main piece; the front is the end whose top is lower: a
    headless bird's tail tips up) ``BIRD_NECK`` times the body's height, its head an oval
    at the top with the beak pointing forward."""
    body = o.main_piece()
    b = body.box
    left, right = body.end_tops()
    sign = -1 if left >= right else 1  # the front: the lower end (y grows down)
    x = b.x0 + b.width / 8 if sign < 0 else b.x1 - b.width / 8
    base = body.highest_at(x)
    tall = BIRD_NECK * b.height
    top = max(base - tall, o.line_width * 4)
    width = NECK_WIDTH * b.width / 2
    middle = (base + top) / 2
    spine = [
        quadratic((x, base), (x - sign * width * 4, (base + middle) / 2), (x, middle), o.step),
        quadratic((x, middle), (x + sign * width * 3, (middle + top) / 2), (x, top), o.step),
    ]
    neck = np.concatenate([spine[0], spine[1][1:]])
    head_r = BIRD_HEAD * b.height
    head = arc((x + sign * head_r, top - head_r / 2), (head_r * 1.3, head_r), 0.0, 2 * np.pi, o.step)
    tip = x + sign * head_r * 3.4
    beak = line((x + sign * head_r * 2.2, top - head_r), (tip, top - head_r / 3), (x + sign * head_r * 2.2, top))
    return [neck, neck + np.array([sign * width, 0.0]), head, beak]


def stem(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    x = (b.x0 + b.x1) / 2
    top = o.lowest_at(x)
    end = o.ground if o.ground is not None and o.ground > top else top + STEM_LENGTH * b.height
    end = min(end, o.ink.shape[0] - o.line_width)
    bow = 1.5 * o.line_width
    return [quadratic((x, top), (x + bow, (top + end) / 2), (x, end), o.step)]


def stalk(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    middle, _ = _top_span(o)
    base = o.highest_at(middle)
    length = STALK_LENGTH * o.box.height
    return [quadratic((middle, base), (middle, base - length * 0.7), (middle + length / 3, base - length), o.step)]


def mast(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    middle, _ = _top_span(o)
    base = o.highest_at(middle)
    ceiling = max(item.box[1] if item.box is not None else 0.0, 0.0) + o.line_width  # the part's box, the canvas
    return [np.array([[middle, base], [middle, max(base - MAST_HEIGHT * o.box.height, ceiling)]])]


def neck(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    middle, _ = _top_span(o)
    half, head = NECK_WIDTH * b.width / 2, NECK_HEAD * NECK_WIDTH * b.width / 2
    base = o.highest_at(middle)
    ceiling = max(item.box[1] if item.box is not None else 0.0, 0.0) + o.line_width  # the part's box, the canvas
    length = max(min(NECK_LENGTH * b.height * length_factor(item.what), base - ceiling - 2 * head), 2 * o.line_width)
    end, tip = base - length, base - length - 2 * head
    return [
        np.array([[middle - half, base], [middle - half, end], [middle + half, end], [middle + half, base]]),
        np.array([[middle - half, end], [middle - head, end - head / 2], [middle - head, tip],
                  [middle + head, tip], [middle + head, end - head / 2], [middle + half, end]]),
    ]  # fmt: skip

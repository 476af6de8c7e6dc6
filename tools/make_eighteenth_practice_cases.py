"""Write an eighteenth held-out practice set of line drawings in two new hands (rollerball, ink brush).

    python tools/make_eighteenth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_eighteenth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports, with the eighth set's ``_slow`` wander, ``_rot`` and
``_chain``, the fourteenth set's ``_rrect``, the sixteenth set's ``_behind``, ``_in_ellipse`` and
``_pt`` and the seventeenth set's ``_corner_overshoot``, ``_normals``, ``_polar`` and ``_grass``),
for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``rollerball`` -- 1.0-unit very dark blue (#1b2a4a) lines at opacity 1.0 from a smooth gel-ink
                    rollerball, drawn fluently and fast: the line is clean, with only a slow wander
                    of about a third of a unit; as the pen speeds up and lifts off, every stroke ends
                    in a small hook, a 1-2 unit flick on in the direction of travel that curls 10-30
                    degrees to one side; at a sharp corner (turning more than 50 degrees) the line
                    runs 0.4-1.1 units on past it before turning; a closed shape is drawn so quickly
                    that it does not quite close (the last 1-3 units of it are left off, a small gap
                    where the end comes round to the start); dots are tiny ticks;
* ``inkbrush``   -- black (#111111) ink at opacity 0.95 from a Japanese-style brush, the line 2.6 units
                    wide and swelling to about 3.2 in the belly of a long stroke (over 40 units) where
                    the brush is pressed down (a second pass 0.3-0.6 units aside along the middle half
                    of the stroke): a long stroke (over 20 units) is put down as a few broad sweeps,
                    split at each sharp corner (turning more than 60 degrees) into separate strokes;
                    curves are simplified into broad arcs (the path thinned to a point every 7-9 units
                    and rounded off by corner cutting, so small wiggles and tight bends go soft); a
                    slow wander of about half a unit; now and then (six in ten strokes over 50 units)
                    a dry-brush break, 3.5-5 units of the path dropped 78-90% of the way along (a short
                    gap of bare paper near the end); every stroke starts with a small blob, the brush
                    touching down, running a unit forward and doubling back before it sweeps off;
                    dots are short fat dabs.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (one standing on the drawing's ground next to something, one held by a figure, one
inside a drawn thing, one placed by "between", one in a count), drawn in the same hand where the
author would put it. The subjects are a front-loading washing machine (its round door), a shark
(its dorsal fin), a panda sitting by a stalk of bamboo (the panda's ears), a skateboard (its four
wheels), a T-shirt (both sleeves), a bulldozer (its blade and push arms), a pram (its folding hood),
a bird bath (a garden gnome on the grass beside it), a chopping board (three carrots on it), a
little girl (a teddy bear in her hand), a crib (a sleeping baby inside it) and a shelf with two
bookends (a row of books between them). The case ids (``eighteenth_01`` ... ``eighteenth_12``) are
opaque, so that a reader of an eval's listing does not learn the subjects from the folder names.
The drawings were authored for this held-out set by a helper who did not read the project's guide
or shape-drawing code (src/), its docs, its tests' expectations, nor any scores or eval results on
the other practice sets, so they carry the author's own idea of each part, not the program's; each
was checked by eye from a rendering of its partial and full drawing.
Deterministic: a fixed seed per case; full.svg is exactly the partial strokes followed by the
held-out strokes.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from make_eighth_practice_cases import _chain, _rot, _slow  # noqa: E402
from make_fourteenth_practice_cases import _rrect  # noqa: E402
from make_seventeenth_practice_cases import _corner_overshoot, _grass, _normals, _polar  # noqa: E402
from make_sixteenth_practice_cases import _behind, _in_ellipse, _pt  # noqa: E402
from make_style_practice_cases import (  # noqa: E402
    _arclen,
    _resample,
    _span,
    _unit,
    arc,
    is_closed,
    line,
    rect,
    ring,
    smooth,
    write_set_from_argv,
)

HANDS = {
    "rollerball": {"width": 1.0, "color": "#1b2a4a", "opacity": 1.0, "step": 1.0},
    "inkbrush": {"width": 2.6, "color": "#111111", "opacity": 0.95, "step": 1.5},
}

HAND_WORDS = {
    "rollerball": "gel-ink rollerball (1.0-unit very dark blue #1b2a4a lines at opacity 1.0: fluent, fast, clean "
                  "strokes, each ending in a small lift-off flick in the direction of travel, a gentle overshoot "
                  "at sharp corners, closed shapes left with a small gap where they do not quite close)",
    "inkbrush": "Japanese-style ink brush (2.6-3.2-unit black #111111 lines at opacity 0.95: broad sweeps, long "
                "strokes split at sharp corners into separate strokes, curves simplified into broad round arcs, "
                "a dry-brush break near the end of some long strokes, a small blob where each stroke starts, "
                "dots as fat dabs)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _lift_off(q: np.ndarray, rng) -> np.ndarray:
    """The rollerball's exit: 1-2 units on in the direction of travel, curling 10-30 degrees aside."""
    d = _unit(q[-1] - q[max(0, len(q) - 4)])
    length = rng.uniform(1.0, 2.0)
    turn = rng.choice([-1.0, 1.0]) * rng.uniform(10.0, 30.0)
    pts = [q[-1] + _rot(d, turn * t) * length * t for t in (0.35, 0.7, 1.0)]
    return np.vstack([q, pts])


def _rollerball(p: np.ndarray, rng) -> list[np.ndarray]:
    q = _resample(p, 0.5) if len(p) > 1 else p
    total = _arclen(q)[-1]
    if total < 3.0:  # a dot: a tiny tick
        c = q.mean(axis=0)
        d = _rot(np.array([1.0, 0.0]), rng.uniform(-40, 40))
        return [line(c - d * 0.5, c + d * 0.5, c + d * 0.5 + _rot(d, 60) * 0.5)]
    closed = is_closed(p)
    q = _resample(_corner_overshoot(p, rng, 0.4, 1.1), 0.5)
    if closed:  # too quick to close: the last 1-3 units left off
        q = _span(q, 0.0, _arclen(q)[-1] - rng.uniform(1.0, 3.0))
    q = q + _slow(q, rng, 0.35, (40.0, 90.0))
    q = _resample(q, HANDS["rollerball"]["step"])
    return [_lift_off(q, rng)]


def _split_sharp(p: np.ndarray, deg: float = 60.0) -> list[np.ndarray]:
    """A long stroke cut at each corner turning more than ``deg`` degrees into separate sweeps."""
    if _arclen(p)[-1] < 20.0 or len(p) < 3:
        return [p]
    cuts = [0]
    for i in range(1, len(p) - 1):
        if np.dot(_unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])) < np.cos(np.radians(deg)):
            cuts.append(i)
    cuts.append(len(p) - 1)
    return [p[a : b + 1] for a, b in zip(cuts[:-1], cuts[1:]) if b > a]


def _chaikin(p: np.ndarray, closed: bool, times: int = 2) -> np.ndarray:
    """Corner cutting: each pass replaces every leg by its quarter and three-quarter points."""
    for _ in range(times):
        if len(p) < 3:
            return p
        a, b = (p, np.roll(p, -1, axis=0)) if closed else (p[:-1], p[1:])
        q = np.empty((2 * len(a), 2))
        q[0::2], q[1::2] = 0.75 * a + 0.25 * b, 0.25 * a + 0.75 * b
        p = np.vstack([q, q[:1]]) if closed else np.vstack([p[:1], q, p[-1:]])
    return p


def _broad(p: np.ndarray, rng, closed: bool) -> np.ndarray:
    """A sweep's curve simplified into broad arcs: a point every 7-9 units, then rounded off."""
    s = _arclen(_resample(p, 0.5))
    total = s[-1]
    if total < 8.0 or len(p) <= 2:
        return _resample(p, 1.5)
    q = _resample(p, 0.5)
    n = max(3 if not closed else 6, int(round(total / rng.uniform(7.0, 9.0))))
    t = np.linspace(0.0, total, n + 1)
    coarse = np.column_stack([np.interp(t, s, q[:, 0]), np.interp(t, s, q[:, 1])])
    if closed:
        coarse = coarse[:-1]
    return _chaikin(coarse, closed)


def _dry_break(q: np.ndarray, rng) -> list[np.ndarray]:
    total = _arclen(q)[-1]
    if total < 50.0 or rng.random() >= 0.6:
        return [q]
    c, g = rng.uniform(0.78, 0.90) * total, rng.uniform(3.5, 5.0)
    return [_span(q, 0.0, c - g / 2), _span(q, c + g / 2, total)]


def _blob(q: np.ndarray, rng) -> np.ndarray:
    """The brush touching down: a unit forward (a little aside) and doubled back before the sweep."""
    d = _unit(q[min(2, len(q) - 1)] - q[0])
    tip = q[0] + _rot(d, rng.choice([-1.0, 1.0]) * rng.uniform(20.0, 50.0)) * 1.0
    return np.vstack([q[:1], tip, q])


def _inkbrush(p: np.ndarray, rng) -> list[np.ndarray]:
    q = _resample(p, 0.5) if len(p) > 1 else p
    total = _arclen(q)[-1]
    if total < 3.0:  # a dot: a short fat dab
        c = q.mean(axis=0)
        d = _rot(np.array([1.0, 0.0]), rng.uniform(-60, 60))
        return [line(c - d * 0.6, c + d * 0.6)]
    closed = is_closed(p)
    out = []
    for sweep in _split_sharp(p):
        b = _broad(sweep, rng, closed and len(_split_sharp(p)) == 1)
        b = _resample(b, 0.5)
        b = b + _slow(b, rng, 0.5, (40.0, 90.0))
        b = _resample(b, HANDS["inkbrush"]["step"])
        length = _arclen(b)[-1]
        pieces = _dry_break(b, rng)
        for k, piece in enumerate(pieces):
            if len(piece) < 2:
                continue
            out.append(_blob(piece, rng) if k == 0 else piece)
        if length > 40.0:  # the pressed belly of the stroke: a second pass a little aside
            belly = _span(b, 0.25 * length, 0.75 * length)
            off = rng.choice([-1.0, 1.0]) * rng.uniform(0.3, 0.6)
            out.append(belly + _normals(belly) * off)
    return out


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "rollerball":
        return _rollerball(p, rng)
    return _inkbrush(p, rng)


# ---------------------------------------------------------------- the twelve cases


def _washer():
    floor = line((8, 236), (248, 236))
    cabinet = _rrect(56, 36, 200, 228, 8)
    panel = line((56, 82), (200, 82))
    drawer = [rect(66, 46, 112, 72), line((78, 64), (100, 64))]
    dial = [ring(176, 59, 12, points=28), line((176, 59), (183, 51))]
    buttons = [ring(132, 59, 4, points=12), ring(146, 59, 4, points=12)]
    screen = rect(120, 44, 158, 52)
    kick = line((56, 218), (200, 218))
    feet = [rect(64, 228, 76, 234), rect(180, 228, 192, 234)]
    basket = line((204, 198), (248, 198), (244, 236), (208, 236), (204, 198))
    weave = [line((206, 210), (246, 210)), line((207, 222), (245, 222))]
    towel = smooth((212, 198), (214, 188), (224, 184), (232, 190), (230, 204), per=5)
    kept = [floor, cabinet, panel, *drawer, *dial, *buttons, screen, kick, *feet, basket, *weave, towel]
    door = ring(128, 152, 52, points=64)
    glass = ring(128, 152, 39, points=52)
    handle = _rrect(169, 138, 176, 166, 3)
    shine = arc(128, 152, 30, 30, 200, 250, points=10)
    hinge = [rect(70, 136, 78, 146), rect(70, 158, 78, 168)]
    return kept, [door, glass, handle, shine, *hinge]


def _shark():
    body = smooth((214, 128), (196, 122), (160, 112), (120, 108), (82, 112), (52, 122), (32, 136), (40, 144),
                  (62, 152), (100, 158), (150, 156), (190, 146), (214, 136), per=7)  # fmt: skip
    tail = line((214, 128), (240, 88), (234, 122), (230, 132), (248, 166), (214, 136))
    belly = smooth((42, 142), (80, 142), (130, 142), (180, 138), (212, 134), per=6)
    pectoral = line((104, 156), (92, 184), (130, 158))
    pelvic = line((170, 150), (166, 162), (180, 148))
    gills = [arc(x, 134, 5, 11, -70, 70, points=8) for x in (74, 81, 88)]
    eye = ring(52, 130, 2.2, points=10)
    mouth = smooth((42, 146), (52, 150), (64, 148), per=5)
    waves = [smooth((8, 30), (20, 24), (32, 30), (44, 24), (56, 30), per=5),
             smooth((150, 22), (162, 16), (174, 22), (186, 16), (198, 22), per=5)]  # fmt: skip
    bubbles = [ring(26, 116, 3, points=12), ring(20, 102, 2, points=10), ring(28, 90, 2.5, points=10)]
    seabed = smooth((6, 236), (60, 230), (120, 238), (190, 230), (250, 236), per=8)
    weed = [smooth((40, 234), (34, 216), (42, 200), (36, 184), per=6),
            smooth((50, 232), (56, 214), (50, 198), per=6),
            smooth((210, 232), (216, 212), (208, 196), (214, 180), per=6)]  # fmt: skip
    kept = [body, tail, belly, pectoral, pelvic, *gills, eye, mouth, *waves, *bubbles, seabed, *weed]
    fin = smooth((112, 109), (120, 92), (128, 76), (138, 64), (140, 80), (144, 96), (154, 111), per=6)
    return kept, [fin]


def _panda():
    ground = line((6, 226), (250, 226))
    head = ring(104, 92, 36, 33, points=56)
    patches = [ring(90, 90, 8, 11, points=20, rot=35), ring(118, 90, 8, 11, points=20, rot=-35)]
    eyes = [_pt(91, 89), _pt(117, 89)]
    nose = line((99, 104), (109, 104), (104, 109), (99, 104))
    mouth = smooth((96, 114), (104, 118), (112, 114), per=4)
    body = smooth((76, 118), (60, 150), (58, 190), (72, 216), (104, 222), (136, 216), (150, 190), (148, 150),
                  (132, 118), per=7)  # fmt: skip
    tummy = smooth((86, 160), (84, 190), (104, 204), (124, 190), (122, 160), per=6)
    arm = smooth((134, 130), (154, 140), (170, 146), (176, 156), (166, 162), (142, 158), per=6)
    far_arm = smooth((74, 130), (60, 150), (64, 168), (78, 166), per=5)
    feet = [ring(78, 214, 14, 10, points=24), ring(132, 214, 14, 10, points=24)]
    pads = [ring(78, 214, 5, 4, points=10), ring(132, 214, 5, 4, points=10)]
    stalk = [line((180, 226), (180, 40)), line((192, 226), (192, 40))]
    nodes = [line((180, y), (192, y)) for y in (76, 120, 168, 200)]
    leaves = [smooth((192, 78), (212, 66), (236, 68), (214, 80), (192, 78), per=5),
              smooth((180, 122), (162, 108), (146, 104), (160, 118), (180, 122), per=5),
              smooth((192, 170), (214, 160), (236, 164), (212, 174), (192, 170), per=5)]  # fmt: skip
    tufts = [_grass(20, 226), _grass(214, 226)]
    kept = [ground, head, *patches, *eyes, nose, mouth, body, tummy, arm, far_arm, *feet, *pads, *stalk, *nodes,
            *leaves, *tufts]  # fmt: skip

    def on_head(x, y):
        return _in_ellipse(x, y, 104, 92, 36, 33)

    ears = []
    for cx, cy in ((76, 64), (132, 64)):
        ears += _behind(ring(cx, cy, 14, points=30), on_head)
        ears += _behind(ring(cx, cy, 7, points=18), on_head)
    return kept, ears


def _skateboard():
    ground = line((6, 178), (250, 178))
    deck = smooth((20, 96), (34, 112), (64, 118), (128, 118), (192, 118), (222, 112), (236, 96), (242, 102),
                  (228, 122), (194, 128), (128, 128), (62, 128), (28, 122), (14, 102), (20, 96), per=5)  # fmt: skip
    stripe = line((70, 123), (186, 123))
    trucks = []
    for x in (68, 188):
        trucks += [rect(x - 14, 128, x + 14, 134), line((x - 18, 134), (x + 18, 134), (x + 10, 146), (x - 10, 146),
                                                        (x - 18, 134))]  # fmt: skip
    speed = [line((2, 104), (12, 104)), line((2, 116), (14, 116)), line((4, 128), (16, 128))]
    pebbles = [arc(140, 178, 6, 4, 180, 360, points=8), arc(238, 178, 5, 3, 180, 360, points=8)]
    kept = [ground, deck, stripe, *trucks, *speed, *pebbles]
    held = []
    for x in (68, 188):
        near = (x - 6, 161)

        def in_near(px, py, c=near):
            return _in_ellipse(px, py, c[0], c[1], 16, 16)

        held += _behind(ring(x + 9, 157, 14, points=32), in_near)  # the far wheel, peeking out behind
        held += [ring(near[0], near[1], 15, points=36), ring(near[0], near[1], 4.5, points=12)]
    return kept, held


def _tshirt():
    body = line((78, 64), (82, 106), (82, 210), (174, 210), (174, 106), (178, 64))
    shoulders = [line((110, 50), (78, 64)), line((146, 50), (178, 64))]
    collar = _chain(arc(128, 50, 18, 16, 180, 0, points=18))
    band = arc(128, 50, 13, 11, 180, 0, points=14)
    hem = line((82, 202), (174, 202))
    pocket = line((142, 96), (162, 96), (162, 118), (152, 124), (142, 118), (142, 96))
    heart = smooth((112, 148), (104, 138), (110, 130), (118, 134), (126, 130), (132, 138), (124, 148), (118, 156),
                   (112, 148), per=4)  # fmt: skip
    hanger = [smooth((128, 34), (128, 26), (134, 22), (138, 28), per=4), line((128, 34), (128, 40))]
    kept = [body, *shoulders, collar, band, hem, pocket, heart, *hanger]
    left = line((78, 64), (42, 96), (62, 120), (82, 104))
    left_cuff = line((49, 103), (68, 116))
    right = line((178, 64), (214, 96), (194, 120), (174, 104))
    right_cuff = line((207, 103), (188, 116))
    return kept, [left, left_cuff, right, right_cuff]


def _bulldozer():
    ground = line((6, 214), (250, 214))
    track = _rrect(66, 178, 206, 212, 16)
    wheels = [ring(x, 195, 11, points=24) for x in (84, 136, 188)]
    hubs = [_pt(x, 195) for x in (84, 136, 188)]
    rollers = [ring(x, 203, 4, points=10) for x in (110, 162)]
    hood = line((78, 178), (78, 132), (150, 132), (150, 178))
    grille = [line((86, 142), (86, 170)), line((94, 142), (94, 170)), line((102, 142), (102, 170))]
    stack = [line((118, 132), (118, 108)), line((124, 132), (124, 108)), line((116, 108), (126, 108))]
    cab = line((150, 178), (150, 84), (200, 84), (200, 178), (150, 178))
    roof = line((144, 84), (206, 84))
    window = rect(158, 94, 192, 128)
    light = ring(150, 80, 3, points=10)
    mound = smooth((210, 214), (224, 200), (238, 198), (250, 206), per=5)
    rocks = [ring(22, 208, 5, 4, points=12), ring(34, 210, 3, points=10)]
    kept = [ground, track, *wheels, *hubs, *rollers, hood, *grille, *stack, cab, roof, window, light, mound, *rocks]
    blade = smooth((40, 130), (30, 148), (27, 172), (31, 194), (42, 211), per=6)
    back = line((40, 130), (50, 132), (44, 150), (42, 172), (45, 192), (52, 208), (42, 211))
    push_arm = [line((45, 190), (70, 190)), line((45, 198), (68, 198))]
    ram = [line((46, 150), (78, 144)), line((46, 158), (78, 152)), line((62, 147), (62, 155))]
    return kept, [blade, back, *push_arm, *ram]


def _pram():
    ground = line((6, 224), (250, 224))
    rim = line((60, 112), (182, 112))
    tub = smooth((60, 112), (62, 138), (78, 156), (120, 162), (162, 156), (178, 138), (182, 112), per=7)
    trim = smooth((66, 132), (120, 138), (176, 132), per=6)
    handle = [line((182, 112), (206, 70)), line((198, 64), (214, 74))]
    legs = [line((94, 160), (82, 194)), line((150, 160), (162, 194)), line((94, 160), (162, 194)),
            line((150, 160), (82, 194))]  # fmt: skip
    wheels = [ring(x, 200, 20, points=40) for x in (82, 162)]
    hubs = [ring(x, 200, 4, points=12) for x in (82, 162)]
    spokes = [line((x + 4 * np.cos(a), 200 + 4 * np.sin(a)), (x + 20 * np.cos(a), 200 + 20 * np.sin(a)))
              for x in (82, 162) for a in np.radians([45, 135, 225, 315])]  # fmt: skip
    blanket = smooth((128, 112), (140, 104), (156, 106), (170, 102), (182, 112), per=5)
    toy = [line((194, 86), (194, 98)), ring(194, 102, 4, points=12)]
    kept = [ground, rim, tub, trim, *handle, *legs, *wheels, *hubs, *spokes, blanket, *toy]
    hood = _chain(arc(106, 112, 46, 46, 180, 290, points=24), line(_polar(106, 112, [(290, 46)])[0], (106, 112)))
    ribs = [line((106, 112), _polar(106, 112, [(a, 46)])[0]) for a in (215, 252)]
    pivot = ring(106, 112, 3, points=10)
    return kept, [hood, *ribs, pivot]


def _gnome():
    ground = line((6, 214), (250, 214))
    bowl = _chain(line((128, 112), (212, 112)), smooth((212, 112), (204, 126), (170, 132), (136, 126),
                                                       (128, 112), per=6))  # fmt: skip
    water = smooth((138, 116), (170, 119), (202, 116), per=5)
    column = [smooth((162, 132), (160, 160), (156, 198), per=5), smooth((178, 132), (180, 160), (184, 198), per=5)]
    base = line((146, 198), (194, 198), (198, 212), (142, 212), (146, 198))
    bird = [
        smooth((188, 110), (192, 98), (204, 96), (210, 102), per=5),
        line((210, 102), (218, 100), (210, 106)),
        smooth((188, 110), (198, 112), (210, 106), per=4),
        _pt(205, 100),
        line((194, 104), (182, 98)),
    ]
    bush = smooth((214, 214), (208, 200), (214, 188), (226, 186), (232, 176), (244, 176), (252, 186), per=6)
    tufts = [_grass(20, 214), _grass(118, 214), _grass(200, 214)]
    flowers = [ring(32, 192, 4, points=12), line((32, 196), (32, 214)), ring(124, 194, 3, points=10),
               line((124, 197), (124, 214))]  # fmt: skip
    kept = [ground, bowl, water, *column, base, *bird, bush, *tufts, *flowers]
    hat = smooth((62, 112), (68, 92), (76, 72), (90, 54), (96, 64), (98, 86), (104, 112), per=5)
    brim = line((58, 112), (108, 112))
    face = smooth((68, 112), (70, 122), (82, 126), (94, 122), (96, 112), per=4)
    nose = ring(82, 120, 4, points=12)
    eyes = [_pt(75, 116), _pt(89, 116)]
    beard = smooth((66, 122), (64, 140), (72, 158), (82, 166), (92, 158), (100, 140), (98, 122), per=5)

    def in_beard(x, y):
        return _in_ellipse(x, y, 82, 140, 17, 26) and y > 122

    coat = _behind(line((66, 136), (54, 198), (110, 198), (98, 136)), in_beard)
    belt = _behind(line((58, 178), (106, 178)), in_beard)
    buckle = rect(76, 174, 88, 182)
    arms = [line((66, 144), (52, 176), (58, 180)), line((98, 144), (112, 176), (106, 180))]
    boots = [line((62, 198), (60, 212), (46, 212), (48, 204), (62, 198)),
             line((102, 198), (104, 212), (118, 212), (116, 204), (102, 198))]  # fmt: skip
    return kept, [hat, brim, face, nose, *eyes, beard, *coat, *belt, buckle, *arms, *boots]


def _carrots():
    board = _rrect(24, 64, 196, 186, 12)
    side = line((30, 186), (30, 193), (190, 193), (190, 186))
    handle = _chain(line((196, 106), (214, 106)), arc(214, 125, 19, 19, -90, 90, points=14), line((214, 144),
                                                                                                 (196, 144)))  # fmt: skip
    hole = ring(218, 125, 6, points=14)
    grain = [smooth((40, 176), (70, 179), (100, 176), per=5), smooth((140, 74), (160, 72), (184, 76), per=5)]
    knife = [line((40, 226), (136, 216)), smooth((136, 216), (128, 207), (60, 214), (40, 226), per=5),
             _rrect(136, 211, 192, 221, 5), _pt(152, 216), _pt(172, 215)]  # fmt: skip
    crumbs = [_pt(210, 200), _pt(220, 206)]
    kept = [board, side, handle, hole, *grain, *knife, *crumbs]

    def carrot(x, y, length, ang):
        d = _rot(np.array([1.0, 0.0]), ang)
        n = np.array([-d[1], d[0]])
        a = np.array([x, y], float)
        body = smooth(a + n * 10, a + d * length * 0.45 + n * 7, a + d * length, a + d * length * 0.45 - n * 7,
                      a - n * 10, a - d * 3, a + n * 10, per=5)  # fmt: skip
        rings = [line(a + d * t * length + n * w, a + d * t * length + n * (w - 5)) for t, w in ((0.3, 8), (0.6, 5))]
        rings.append(line(a + d * 0.45 * length - n * 6.5, a + d * 0.45 * length - n * 2))
        tops = [smooth(a - d * 3, a - d * 12 + n * 4, a - d * 20 + n * 12, per=4), smooth(a - d * 3, a - d * 24, per=4),
                smooth(a - d * 3, a - d * 12 - n * 4, a - d * 20 - n * 12, per=4)]  # fmt: skip
        return [body, *rings, *tops]

    return kept, [*carrot(58, 92, 96, 6), *carrot(62, 126, 104, 0), *carrot(66, 158, 90, -7)]


def _girl():
    ground = line((6, 226), (250, 226))
    head = ring(108, 58, 16, points=32)
    hair = [smooth((90, 62), (88, 44), (100, 36), (116, 36), (126, 46), (126, 62), per=5),
            smooth((92, 48), (104, 48), (114, 42), per=4)]  # fmt: skip
    bunches = [ring(86, 70, 5, 8, points=14, rot=20), ring(130, 70, 5, 8, points=14, rot=-20)]
    eyes = [_pt(102, 58), _pt(114, 58)]
    smile = smooth((102, 65), (108, 69), (114, 65), per=4)
    neck = line((108, 74), (108, 80))
    dress = line((98, 80), (118, 80), (136, 160), (80, 160), (98, 80))
    collar = line((102, 80), (108, 88), (114, 80))
    hem = line((84, 150), (132, 150))
    arm_l = line((98, 84), (84, 118), (80, 136))
    hand_l = ring(79, 140, 4, points=12)
    arm_r = line((118, 84), (136, 116), (148, 138))
    hand_r = ring(150, 142, 4.5, points=12)
    legs = [line((100, 160), (100, 208)), line((116, 160), (116, 208))]
    shoes = [line((100, 208), (90, 212), (90, 216), (102, 216), (102, 208)),
             line((116, 208), (114, 216), (126, 216), (126, 212), (116, 208))]  # fmt: skip
    sun = ring(214, 40, 12, points=24)
    tufts = [_grass(30, 226), _grass(206, 226)]
    kept = [ground, head, *hair, *bunches, *eyes, smile, neck, dress, collar, hem, arm_l, hand_l, arm_r, hand_r,
            *legs, *shoes, sun, *tufts]  # fmt: skip

    def in_hand(x, y):
        return _in_ellipse(x, y, 150, 142, 5, 5)

    bear_head = ring(162, 162, 11, points=28)
    ears = _behind(ring(153, 152, 4, points=12), lambda x, y: _in_ellipse(x, y, 162, 162, 11, 11))
    ears += _behind(ring(171, 152, 4, points=12), lambda x, y: _in_ellipse(x, y, 162, 162, 11, 11))
    snout = ring(162, 166, 4.5, 3.5, points=12)
    face = [_pt(158, 159), _pt(166, 159), _pt(162, 165)]
    bear_body = ring(163, 188, 10, 14, points=28)
    tummy = ring(163, 190, 5, 7, points=16)
    arm_up = _behind(line((154, 174), (148, 146)), in_hand)
    arm_dn = line((172, 176), (178, 190))
    legs_b = [line((157, 199), (154, 212), (160, 212)), line((169, 199), (172, 212), (166, 212))]
    bear = [bear_head, *ears, snout, *face, bear_body, tummy, *arm_up, arm_dn, *legs_b]
    grip = np.array([150.0, 142.0])
    return kept, [(np.asarray(p) - grip) * 1.15 + grip for p in bear]  # a little bigger, hung from her hand


def _crib():
    floor = line((6, 230), (250, 230))
    posts = [line((44, 84), (44, 226)), line((52, 84), (52, 226)), line((204, 84), (204, 226)),
             line((212, 84), (212, 226))]  # fmt: skip
    knobs = [ring(48, 80, 5, points=12), ring(208, 80, 5, points=12)]
    top_rail = [line((52, 108), (204, 108)), line((52, 114), (204, 114))]
    bottom_rail = [line((52, 186), (204, 186)), line((52, 192), (204, 192))]
    slat_x = np.arange(74, 200, 22)
    slats = [line((x, 114), (x, 186)) for x in slat_x]
    mobile = [line((128, 8), (128, 24)), line((96, 24), (160, 24)), line((96, 24), (96, 40)),
              line((128, 24), (128, 46)), line((160, 24), (160, 40))]  # fmt: skip
    stars = [line((x, y - 6), (x + 2, y - 1), (x + 6, y), (x + 2, y + 1), (x, y + 6), (x - 2, y + 1), (x - 6, y),
                  (x - 2, y - 1), (x, y - 6)) for x, y in ((96, 46), (160, 46))]  # fmt: skip
    moon = _chain(arc(128, 54, 8, 8, 60, 300, points=12), arc(132, 54, 6.9, 6.9, 250, 110, points=10))
    kept = [floor, *posts, *knobs, *top_rail, *bottom_rail, *slats, *mobile, *stars, moon]

    def in_front(x, y):  # behind the slats and rails of the crib's near side
        if 108 <= y <= 192 and (y <= 115 or y >= 185):
            return True
        return 114 < y < 186 and bool(np.min(np.abs(slat_x - x)) < 2.5)

    pillow = smooth((56, 184), (58, 176), (70, 174), per=4)
    head = ring(84, 162, 17, points=36)
    curl = smooth((82, 145), (86, 139), (91, 142), (87, 147), per=4)
    eyes = [arc(77, 162, 3.5, 2.5, 0, 180, points=6), arc(91, 162, 3.5, 2.5, 0, 180, points=6)]
    mouth = _pt(84, 171)
    blanket = smooth((100, 184), (102, 168), (118, 152), (146, 144), (174, 146), (194, 160), (198, 184), per=6)
    fold = smooth((101, 172), (116, 164), (134, 164), (142, 172), per=4)
    stripe = smooth((144, 172), (170, 168), (196, 172), per=5)
    zs = [line((108, 88), (116, 88), (108, 96), (116, 96)), line((122, 74), (128, 74), (122, 80), (128, 80))]
    held = [piece for st in (pillow, head, curl, *eyes, blanket, fold, stripe) for piece in _behind(st, in_front)]
    return kept, [*held, mouth, *zs]


def _books():
    shelf = [line((16, 182), (240, 182)), line((16, 190), (240, 190)), line((16, 182), (16, 190)),
             line((240, 182), (240, 190))]  # fmt: skip
    brackets = [line((40, 190), (40, 214), (64, 190)), line((216, 190), (216, 214), (192, 190))]
    ends = [_chain(line((54, 182), (54, 124)), arc(63, 124, 9, 9, 180, 360, points=10), line((72, 124), (72, 182))),
            _chain(line((186, 182), (186, 124)), arc(195, 124, 9, 9, 180, 360, points=10),
                   line((204, 124), (204, 182)))]  # fmt: skip
    studs = [ring(63, 140, 3.5, points=10), ring(195, 140, 3.5, points=10)]
    pot = line((22, 182), (20, 160), (46, 160), (44, 182))
    plant = [smooth((33, 160), (30, 140), (22, 128), per=4), smooth((33, 160), (36, 136), (46, 124), per=4),
             smooth((33, 160), (33, 140), (34, 122), per=4)]  # fmt: skip
    candle = [rect(216, 150, 228, 182), smooth((222, 150), (220, 144), (222, 136), (225, 144), (222, 150), per=4)]
    frame = [rect(92, 34, 164, 90), rect(100, 42, 156, 82), line((106, 76), (120, 58), (132, 70), (140, 62),
                                                                 (150, 76))]  # fmt: skip
    kept = [*shelf, *brackets, *ends, *studs, pot, *plant, *candle, *frame]
    held, x = [], 74.0
    for w, h, bands in ((14, 58, 1), (11, 50, 0), (17, 64, 2), (10, 46, 1), (15, 60, 0), (13, 54, 2), (12, 48, 1)):
        held.append(rect(x, 182 - h, x + w, 182))
        held += [line((x, 182 - h + 7 + 5 * k), (x + w, 182 - h + 7 + 5 * k)) for k in range(bands)]
        if w >= 14:
            held.append(line((x + w / 2, 182 - h + 22), (x + w / 2, 182 - 14)))
        x += w + 0.5
    leaner = line((x + 1, 182), (x + 10, 182), (186, 136), (178, 130), (x + 1, 182))
    return kept, [*held, leaner]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "eighteenth_01": ("rollerball", "part", "washing machine is missing its door, the round one with the glass",
                      3101, _washer),
    "eighteenth_02": ("inkbrush", "new object", "can you put a garden gnome on the grass next to the bird bath?",
                      3201, _gnome),
    "eighteenth_03": ("rollerball", "part", "shark isnt scary at all without the fin on its back. add it", 3102,
                      _shark),
    "eighteenth_04": ("inkbrush", "new object", "3 carrots on the chopping board pls", 3202, _carrots),
    "eighteenth_05": ("inkbrush", "part", "the panda by the bamboo has no ears?? give him his round ones", 3203,
                      _panda),
    "eighteenth_06": ("rollerball", "new object", "shes got nothing to hug. give the little girl a teddy bear", 3103,
                      _girl),
    "eighteenth_07": ("inkbrush", "part", "skateboard needs its 4 wheels", 3204, _skateboard),
    "eighteenth_08": ("rollerball", "part", "tshirt is missing both sleeves, add em", 3104, _tshirt),
    "eighteenth_09": ("inkbrush", "new object", "Draw a baby sleeping inside the cot.", 3205, _crib),
    "eighteenth_10": ("inkbrush", "part", "buldozer with no blade, how's it gonna push anything? put the blade on the "
                      "front", 3206, _bulldozer),
    "eighteenth_11": ("rollerball", "new object", "fill the gap between the bookends with a row of books", 3105,
                      _books),
    "eighteenth_12": ("rollerball", "part", "could you add the pram's folding hood", 3106, _pram),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_eighteenth_practice_cases.py",
        ("eighteenth held-out", "eighteenth held-out"),
        "practice_cases_eighteenth",
    )


if __name__ == "__main__":
    main()

"""Write a sixth held-out practice set of line drawings in two new hands (gel pen, chalk).

    python tools/make_sixth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_sixth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports), for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``gelpen`` -- 2-unit bright violet (#6a28d8) lines, smooth and steady (only a very slow, slight
                drift), strokes that do not quite close (a closed shape is left open by 3-6 units) and
                small gaps at joins (open strokes stop 1-2.5 units short at each end), and now and then
                a skip of the ball partway along a long stroke (a 1.5-2.5 unit gap in the line);
* ``chalk``  -- 6.5-unit mid-grey (#808080) lines at opacity 0.7, each intended stroke drawn as two or
                three rough passes a unit or two off one another (each pass with a grainy jitter on top
                of a drift, the later passes starting and stopping at slightly different places, a
                closed shape's later passes starting somewhere else round it).

Seven cases hold out a part of a drawn object (an elephant's trunk, a bee's wings, a windmill's
sails, a crab's claws, a tractor's wheels, a turtle's legs, the scoop on an ice-cream cone); five
hold out a whole new object the prompt asks for (an apple on a plate, a duck on a pond, a tent by
a campfire, balloons held by a girl, a rainbow over hills), drawn in the same hand where the
author would put it. The drawings were authored for this held-out set by a helper who did not read
the project's guide or shape-drawing code (src/), its docs, nor any scores on the other practice
sets, so they carry the author's own idea of each part, not the program's; each was checked by eye
from a rendering of its partial and full drawing. Deterministic: a fixed seed per case; full.svg
is exactly the partial strokes followed by the held-out strokes.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from make_style_practice_cases import (  # noqa: E402
    _arclen,
    _drift,
    _normals,
    _resample,
    _span,
    arc,
    dot,
    is_closed,
    line,
    ring,
    smooth,
    write_set_from_argv,
)

HANDS = {
    "gelpen": {"width": 2.0, "color": "#6a28d8", "opacity": None, "step": 2.0},
    "chalk": {"width": 6.5, "color": "#808080", "opacity": 0.7, "step": 3.0},
}

HAND_WORDS = {
    "gelpen": "gel pen (2-unit #6a28d8 lines, smooth, strokes that do not quite close, small gaps at joins)",
    "chalk": "chalk (6.5-unit #808080 lines at opacity 0.7, each stroke drawn as two or three rough, slightly "
             "offset passes)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _gelpen(p: np.ndarray, rng) -> list[np.ndarray]:
    """Smooth; closed shapes left a little open, ends stopping short, a rare skip of the ball."""
    step = HANDS["gelpen"]["step"]
    closed = is_closed(p)
    q = _resample(p, 1.0)
    total = _arclen(q)[-1]
    if total >= 12.0:
        if closed:  # the pen lifts just before it gets back round
            q = _span(q, rng.uniform(0.0, 1.5), total - rng.uniform(3.0, 6.0))
        else:  # stops a little short of where it meets the next line
            q = _span(q, rng.uniform(0.8, 2.0), total - rng.uniform(1.0, 2.5))
    q = q + _drift(len(q), rng, 0.4, 50)
    s = _arclen(q)[-1]
    pieces = [q]
    if s > 90.0 and rng.random() < 0.45:  # the ball skips for a moment
        c = s * rng.uniform(0.3, 0.7)
        pieces = [_span(q, 0.0, c), _span(q, c + rng.uniform(1.5, 2.5), s)]
    return [_resample(o, step) for o in pieces]


def _chalk(p: np.ndarray, rng) -> list[np.ndarray]:
    """Two or three rough passes over each stroke, each a little off the others."""
    step = HANDS["chalk"]["step"]
    closed = is_closed(p)
    q = _resample(p, 1.0)
    total = _arclen(q)[-1]
    passes = 3 if rng.random() < 0.4 else 2
    drawn = []
    for k in range(passes):
        o = q
        if k:
            if closed:  # a later pass round a closed shape starts somewhere else on it
                i = int(rng.integers(0, len(q) - 1))
                o = np.vstack([q[i:], q[1 : i + 1]])
            if total > 12.0:
                o = _span(o, rng.uniform(0.0, 4.0), total - rng.uniform(0.0, 4.0))
            off = rng.choice([-1.0, 1.0]) * rng.uniform(1.0, 2.0) + _drift(len(o), rng, 0.7, 20)[:, 0:1]
            o = o + _normals(o) * off
        o = _resample(o, step)
        drawn.append(o + _drift(len(o), rng, 0.6, 8) + rng.uniform(-0.6, 0.6, o.shape))
    return drawn


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "gelpen":
        return _gelpen(p, rng)
    return _chalk(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _dashes(path: np.ndarray, dash: float, gap: float) -> list[np.ndarray]:
    """A path drawn as short dashes (a dotted flight trail)."""
    q = _resample(path, 1.0)
    total = _arclen(q)[-1]
    out, s = [], 0.0
    while s + dash <= total:
        out.append(_span(q, s, s + dash))
        s += dash + gap
    return out


def _above(curve: np.ndarray, ground: list[np.ndarray]) -> np.ndarray:
    """The longest run of ``curve`` above the ground lines (the part not hidden behind them)."""
    ys = []
    for g in ground:
        order = np.argsort(g[:, 0])
        gx, gy = g[order, 0], g[order, 1]
        y = np.interp(curve[:, 0], gx, gy, left=np.inf, right=np.inf)
        ys.append(y)
    visible = curve[:, 1] < np.min(ys, axis=0) - 1.0
    best, run = (0, 0), None
    for i, v in enumerate([*visible, False]):
        if v and run is None:
            run = i
        elif not v and run is not None:
            best = max(best, (run, i), key=lambda r: r[1] - r[0])
            run = None
    return curve[best[0] : best[1]]


# ---------------------------------------------------------------- the twelve cases


def _elephant():
    head = ring(186, 108, 30, start=-90)
    body = smooth((160, 92), (128, 84), (92, 88), (66, 108), (58, 138), (66, 164), (88, 178), (130, 181), (158, 174),
                  (168, 152), (168, 133))  # fmt: skip
    ear = ring(176, 112, 16, 24, rot=10, start=-90)
    eye = dot(198, 100, 2.5, turns=1.5)
    low = body[body[:, 1] > 150]
    low = low[np.argsort(low[:, 0])]

    def belly(x):
        return float(np.interp(x, low[:, 0], low[:, 1]))

    legs = [line((62, belly(62)), (62, 218), (74, 218)), line((74, belly(74)), (74, 222), (95, 222), (95, belly(95))),
            line((136, belly(136)), (136, 222), (157, 222), (157, belly(157))), line((157, 218), (170, 218),
            (169, 146))]  # fmt: skip
    tail = [smooth((60, 124), (50, 140), (48, 160)), line((44, 158), (48, 168), (52, 158))]
    ground = smooth((16, 224), (128, 223), (240, 225))
    trunk = [smooth((214, 96), (226, 116), (230, 146), (230, 176), (238, 192), (248, 190)),
             smooth((206, 130), (214, 150), (216, 178), (224, 198), (240, 200), (248, 190)),
             line((215, 160), (229, 158)), line((216, 174), (230, 173))]  # fmt: skip
    return [head, body, ear, eye, *legs, *tail, ground], trunk


def _bee():
    body = ring(104, 84, 26, 17, start=180)

    def stripe(x):
        h = 17 * np.sqrt(1 - ((x - 104) / 26) ** 2) - 1
        return smooth((x, 84 - h), (x + 3, 84), (x, 84 + h))

    head = ring(138, 80, 11, start=180)
    eye = dot(142, 77, 2.0, turns=1.5)
    smile = arc(141, 84, 4, 3, 20, 160, points=8)
    antennae = [smooth((134, 70), (130, 58), (124, 52), (121, 54)), smooth((142, 70), (146, 58), (152, 54), (155, 57))]
    sting = line((79, 81), (70, 85), (79, 88))
    legs = [line((96, 100), (92, 108)), line((106, 101), (104, 110)), line((116, 99), (116, 108))]
    trail = _dashes(smooth((74, 96), (56, 110), (38, 108), (30, 92), (40, 82), (50, 94), (42, 118)), 8, 8)
    wings = [ring(92, 52, 10, 16, rot=-20, start=90), ring(113, 51, 10, 17, rot=20, start=90),
             line((93, 66), (90, 44)), line((112, 66), (116, 43))]  # fmt: skip
    return [body, stripe(90), stripe(104), stripe(118), head, eye, smile, *antennae, sting, *legs, *trail], wings


def _windmill():
    tower = [line((112, 222), (126, 112)), line((184, 222), (170, 112))]
    cap = [smooth((122, 112), (130, 96), (148, 86), (166, 96), (174, 112)), line((122, 112), (174, 112))]
    hub = ring(148, 100, 5, points=16)
    door = np.vstack([line((140, 222), (140, 206)), arc(148, 206, 8, 8, 180, 360, points=12)[1:],
                      line((156, 206), (156, 222))[1:]])  # fmt: skip
    windows = [line((142, 150), (154, 150), (154, 164), (142, 164), (142, 150)), line((148, 150), (148, 164)),
               line((144, 126), (152, 126), (152, 136), (144, 136), (144, 126))]  # fmt: skip
    ground = smooth((10, 224), (128, 222), (246, 225))
    hills = [smooth((0, 192), (40, 178), (90, 184), (117, 196)), smooth((180, 196), (214, 182), (256, 186))]
    path = [smooth((140, 224), (130, 240), (120, 256)), smooth((156, 224), (166, 240), (176, 256))]
    grass = [line((40, 223), (37, 213)), line((46, 223), (48, 212)), line((214, 224), (211, 214)),
             line((220, 224), (223, 213))]  # fmt: skip
    sails = []
    hx, hy = 148.0, 100.0
    for a in np.radians([45, 135, 225, 315]):
        u = np.array([np.cos(a), np.sin(a)])
        n = np.array([-u[1], u[0]])
        h = np.array([hx, hy])
        sails.append(line(h + u * 6, h + u * 84))
        sails.append(line(h + u * 24, h + u * 24 + n * 13, h + u * 84 + n * 13, h + u * 84))
        sails.append(line(h + u * 54, h + u * 54 + n * 13))
    return [*tower, *cap, hub, door, *windows, ground, *hills, *path, *grass], sails


def _crab():
    body = ring(128, 176, 46, 24, start=180)
    stalks = [line((116, 153), (112, 136)), line((140, 153), (144, 136))]
    eyes = [ring(112, 131, 5, points=16, start=90), ring(144, 131, 5, points=16, start=90), dot(112, 131, 1.5, 1.0),
            dot(144, 131, 1.5, 1.0)]  # fmt: skip
    mouth = arc(128, 174, 10, 6, 20, 160, points=10)
    legs = []
    for s, k, f in (((92, 188), (70, 186), (58, 206)), ((100, 194), (82, 202), (76, 218)),
                    ((86, 180), (62, 172), (46, 188))):  # fmt: skip
        legs.append(line(s, k, f))
        legs.append(line(*[(256 - x, y) for x, y in (s, k, f)]))
    sand = smooth((14, 224), (128, 222), (242, 225))
    pebbles = [ring(34, 232, 7, 3, points=16), ring(214, 234, 9, 4, points=16)]

    def pincer(cx, cy, facing):
        a0, a1 = facing + 25, facing + 335
        jaw = arc(cx, cy, 16, 16, a0, a1, points=30)
        notch = np.array([cx, cy]) + 4 * np.array([np.cos(np.radians(facing)), np.sin(np.radians(facing))])
        return np.vstack([notch, jaw, notch])

    claws = [smooth((90, 162), (74, 148), (66, 128)), pincer(64, 112, -110),
             smooth((166, 162), (182, 148), (190, 128)), pincer(192, 112, -70)]  # fmt: skip
    return [body, *stalks, *eyes, mouth, *legs, sand, *pebbles], claws


def _plate_apple():
    table = line((0, 104), (256, 104))
    plate = [ring(150, 176, 60, 17, start=180), ring(150, 177, 42, 11, start=180)]
    fork = [line((62, 206), (64, 172)), line((55, 172), (73, 172)), line((55, 172), (54, 152)),
            line((61, 172), (61, 152)), line((67, 172), (67, 152)), line((73, 172), (74, 152))]  # fmt: skip
    knife = [line((229, 214), (229, 184), (237, 184), (237, 214), (229, 214)),
             smooth((230, 184), (229, 160), (232, 138), (238, 150), (236, 184))]  # fmt: skip
    napkin = line((40, 214), (48, 144), (86, 144), (80, 214), (40, 214))
    apple = smooth((150, 126), (164, 118), (178, 124), (184, 144), (176, 162), (162, 170), (150, 168), (138, 170),
                   (124, 162), (116, 144), (122, 124), (136, 118), closed=True, per=8)  # fmt: skip
    stem = smooth((150, 126), (151, 116), (154, 108))
    leaf = smooth((153, 114), (160, 104), (172, 104), (164, 113), (153, 114), per=8)
    shine = arc(150, 146, 24, 22, 200, 240, points=8)
    return [table, *plate, napkin, *fork, *knife], [apple, stem, leaf, shine]


def _pond_duck():
    pond = ring(128, 184, 106, 36, start=180)

    def lily(cx, cy, rx, ry):
        return np.vstack([[cx, cy], arc(cx, cy, rx, ry, -60, 260, points=28), [cx, cy]])

    pads = [lily(60, 200, 16, 6), lily(204, 206, 13, 5)]
    ripples = [line((92, 204), (112, 204)), line((150, 212), (170, 212))]
    grass = [line((30, 156), (26, 142)), line((36, 156), (38, 140)), line((42, 157), (46, 145)),
             line((214, 152), (212, 138)), line((220, 152), (224, 140))]  # fmt: skip
    rock = smooth((226, 168), (232, 156), (246, 154), (254, 166), (226, 168), per=8)
    bank = smooth((0, 98), (70, 92), (140, 96), (256, 90))
    body = smooth((152, 129), (140, 142), (120, 148), (100, 146), (86, 138), (94, 158), (112, 172), (140, 176),
                  (162, 168), (172, 150), (168, 128))  # fmt: skip
    head = ring(160, 118, 13, start=90)
    beak = line((172, 114), (186, 118), (172, 123))
    eye = dot(163, 114, 1.8, turns=1.5)
    wing = smooth((112, 152), (126, 164), (146, 162), (154, 150))
    wake = [line((80, 174), (98, 174)), line((166, 178), (182, 178))]
    duck = [p + (0, 16) for p in (body, head, beak, eye, wing, *wake)]  # afloat well inside the pond
    return [pond, *pads, *ripples, *grass, rock, bank], duck


def _tractor():
    cab = line((60, 140), (62, 86), (124, 86), (124, 140))
    roof = line((54, 84), (130, 84))
    window = line((72, 96), (112, 96), (112, 128), (72, 128), (72, 96))
    hood = line((124, 118), (204, 118), (218, 132), (218, 176), (124, 176))
    fender = arc(84, 186, 50, 50, 195, 345, points=24)
    exhaust = [line((192, 118), (192, 90)), line((187, 90), (198, 86))]
    grille = [line((210, 138), (210, 170))]
    ground = smooth((8, 230), (128, 229), (248, 231))
    rear = [ring(84, 186, 42, start=-90), ring(84, 186, 14, points=24, start=-90)]
    treads = [line((84 + 42 * np.cos(a), 186 + 42 * np.sin(a)), (84 + 33 * np.cos(a), 186 + 33 * np.sin(a)))
              for a in np.radians(np.arange(0, 360, 36) + 18)]  # fmt: skip
    front = [ring(186, 204, 24, start=-90), ring(186, 204, 8, points=16, start=-90)]
    return [cab, roof, window, hood, fender, *exhaust, *grille, ground], [*rear, *treads, *front]


def _turtle():
    shell = arc(100, 160, 52, 48, 180, 360, points=36)
    rim = smooth((44, 160), (52, 170), (100, 173), (148, 170), (156, 160))
    rim_top = line((44, 160), (156, 160))
    hexagon = ring(100, 138, 18, 14, points=6)
    spokes = [line((118, 138), (146, 138)), line((82, 138), (54, 138)), line((109, 150), (116, 160)),
              line((91, 150), (84, 160))]  # fmt: skip
    neck = [line((148, 142), (166, 140)), line((154, 160), (168, 156))]
    head = ring(180, 146, 16, 13, start=180)
    eye = dot(186, 142, 2.0, turns=1.0)
    tail = line((46, 156), (30, 164), (46, 164))
    ground = smooth((20, 196), (100, 195), (210, 197))
    grass = [line((220, 196), (216, 184)), line((226, 196), (228, 182))]
    legs = [line((66, 170), (50, 194), (66, 196), (78, 172)), line((82, 172), (82, 187), (94, 187), (94, 173)),
            line((114, 173), (116, 187), (128, 187), (126, 172)), line((134, 171), (146, 196), (162, 194),
            (150, 167))]  # fmt: skip
    return [shell, rim_top, rim, hexagon, *spokes, *neck, head, eye, tail, ground, *grass], legs


def _ice_cream():
    cone = line((148, 150), (182, 234), (216, 150))
    rim = line((146, 150), (218, 150))
    band = line((155, 172), (209, 172))

    def inside(p):  # in the cone, below its plain band
        half = 34 * (234 - p[:, 1]) / 84 - 3
        return (p[:, 1] > 177) & (np.abs(p[:, 0] - 182) < half)

    waffle = []
    for c, d in ((146, 1), (174, 1), (218, -1), (190, -1)):
        t = np.linspace(0, 90, 181)
        p = np.column_stack([c + d * t * 0.7, 160 + t * 0.7])
        keep = p[inside(p)]
        waffle.append(keep[[0, -1]])
    scoop = [smooth((140, 152), (134, 128), (146, 100), (170, 84), (196, 84), (218, 100), (230, 128), (224, 152)),
             smooth((140, 152), (145, 163), (155, 166), (164, 158), (174, 167), (184, 168), (192, 159), (202, 165),
                    (212, 163), (220, 160), (224, 152)),
             arc(180, 126, 36, 30, 200, 245, points=10)]  # fmt: skip
    return [cone, rim, band, *waffle], scoop


def _campfire_tent():
    ground = smooth((0, 220), (128, 218), (256, 221))
    logs = [line((24, 214), (100, 194)), line((28, 194), (104, 214))]
    stones = [ring(16, 213, 9, 6, points=16), ring(112, 213, 9, 6, points=16)]
    flame = smooth((64, 200), (42, 184), (42, 158), (56, 132), (62, 106), (78, 130), (88, 156), (86, 184), (64, 200),
                   per=8)  # fmt: skip
    inner = smooth((64, 194), (54, 180), (56, 162), (64, 146), (73, 164), (74, 182), (64, 194), per=8)
    sparks = [line((40, 110), (36, 100)), line((90, 108), (94, 98)), line((66, 88), (66, 78))]
    tent = [line((132, 220), (166, 128), (200, 220)), line((166, 128), (222, 122)), line((222, 122), (248, 208)),
            line((200, 220), (248, 208)), line((155, 220), (166, 158), (177, 220)), line((166, 128), (166, 98)),
            line((166, 98), (188, 105), (166, 112))]  # fmt: skip
    return [ground, *logs, *stones, flame, inner, *sparks], tent


def _girl_balloons():
    head = ring(90, 106, 22, start=-90)
    bangs = smooth((70, 98), (78, 88), (92, 86), (104, 90), (110, 98))
    tails = [ring(62, 100, 7, 11, start=90), ring(118, 100, 7, 11, start=90)]
    eyes = [dot(82, 104, 1.5, 1.0), dot(98, 104, 1.5, 1.0)]
    smile = arc(90, 113, 8, 5, 20, 160, points=10)
    dress = line((82, 132), (98, 132), (120, 196), (60, 196), (82, 132))
    arms = [line((84, 142), (68, 160), (60, 178)), line((96, 142), (116, 126), (132, 106))]
    legs = [line((80, 196), (80, 226), (72, 226)), line((100, 196), (100, 226), (108, 226))]
    ground = smooth((10, 228), (128, 227), (246, 229))
    grass = [line((180, 228), (177, 218)), line((186, 228), (188, 216)), line((30, 228), (27, 219))]
    balloons, strings = [], []
    for (cx, cy), via in (((122, 40), (128, 84)), ((156, 30), (146, 78)), ((180, 62), (160, 94))):
        balloons.append(ring(cx, cy, 17, 21, start=90))
        balloons.append(line((cx - 3, cy + 25), (cx, cy + 21), (cx + 3, cy + 25), (cx - 3, cy + 25)))
        strings.append(smooth((cx, cy + 25), via, (133, 104)))
    return [head, bangs, *tails, *eyes, smile, dress, *arms, *legs, ground, *grass], [*balloons, *strings]


def _hills_rainbow():
    hills = [smooth((0, 172), (50, 150), (100, 160), (140, 186)), smooth((118, 178), (160, 158), (210, 150),
             (256, 162))]  # fmt: skip
    path = [smooth((96, 256), (116, 230), (106, 208), (124, 184)), smooth((148, 256), (152, 230), (136, 208),
            (134, 186))]  # fmt: skip
    bushes = [smooth((14, 220), (8, 208), (16, 196), (28, 198), (36, 188), (50, 194), (56, 208), (50, 220), (14, 220),
                     per=8),
              smooth((180, 228), (176, 214), (186, 204), (198, 206), (206, 196), (222, 202), (228, 216), (222, 228),
                     (180, 228), per=8)]  # fmt: skip
    rows = [smooth((170, 170), (200, 164), (236, 166)), smooth((160, 184), (200, 178), (246, 180))]
    grass = [line((64, 226), (61, 216)), line((70, 226), (72, 215)), line((234, 236), (231, 226)),
             line((240, 236), (242, 225))]  # fmt: skip
    bows = [_above(arc(128, 180, r, r, 180, 360, points=120), hills[:2]) for r in (98, 86, 74)]
    return [*hills, *path, *bushes, *rows, *grass], bows


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "gelpen_elephant_trunk": ("gelpen", "part", "give the elephant a trunk", 801, _elephant),
    "gelpen_bee_wings": ("gelpen", "part", "this bee needs its wings", 802, _bee),
    "gelpen_windmill_sails": ("gelpen", "part", "add four sails to the windmill", 803, _windmill),
    "gelpen_crab_claws": ("gelpen", "part", "finish the crab - draw its two big claws", 804, _crab),
    "gelpen_plate_apple": ("gelpen", "new object", "put an apple on the plate", 805, _plate_apple),
    "gelpen_pond_duck": ("gelpen", "new object", "draw a duck swimming on the pond", 806, _pond_duck),
    "chalk_tractor_wheels": ("chalk", "part", "the tractor is missing its wheels", 901, _tractor),
    "chalk_turtle_legs": ("chalk", "part", "it needs four legs - draw the turtle's legs", 902, _turtle),
    "chalk_ice_cream_scoop": ("chalk", "part", "put a scoop of ice cream on the cone", 903, _ice_cream),
    "chalk_campfire_tent": ("chalk", "new object", "draw a tent beside the campfire", 904, _campfire_tent),
    "chalk_girl_balloons": ("chalk", "new object", "give the girl three balloons to hold", 905, _girl_balloons),
    "chalk_hills_rainbow": ("chalk", "new object", "add a rainbow over the hills", 906, _hills_rainbow),
}


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_sixth_practice_cases.py",
        ("sixth held-out", "sixth held-out"),
        "practice_cases_sixth",
    )


if __name__ == "__main__":
    main()

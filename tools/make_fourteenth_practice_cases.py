"""Write a fourteenth held-out practice set of line drawings in two new hands (sharpie, silverpoint).

    python tools/make_fourteenth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_fourteenth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports, with the eighth set's ``_slow`` wander and ``_chain``, and
the eleventh set's ``_place``), for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``sharpie``     -- 4-unit black (#111) lines from a permanent marker, drawn in a hurry: the pen
                     does not stop to turn at a sharp corner but cuts across it in a small rounded
                     chord (starting 2-4 units before the corner, at most a third of the shorter
                     side), long straight edges come out slightly bowed to one side (by up to 1.5% of
                     their length, swung from the wrist), every line wanders by about two thirds of a
                     unit, open strokes over 12 units run on 0.5-2.5 units past where they should stop,
                     and closed shapes swing 3-7 units on past their start, drifting 1-2.5 units out
                     off the line; dots (eyes, pips) are tight little spirals the thick line fills in;
* ``silverpoint`` -- 0.6-unit light grey (#868b93) lines at opacity 0.9 from a silver stylus on
                     prepared paper, slow and careful: a fine tremor of a seventh of a unit (every 5-10
                     units) over a slow wander of about a third of a unit, sharp corners kept sharp,
                     closed shapes stopping just short of their start (a gap of 0.5-1.5 units, the hand
                     careful not to go over), and since the metal line is pale and cannot be rubbed
                     out, about two in five of the strokes over 40 units are restated: a second pass
                     0.5-0.9 units beside the first along a middle stretch of it (from 5-25% to 60-95%
                     of its length); no hatching or shading, and dots are tiny rings.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (one standing on the drawing's ground next to something, one held by a figure, one
inside a drawn thing, one placed by "on top of", one in a count), drawn in the same hand where the
author would put it. The subjects are a padlock (its shackle), a block of flats (three windows on
its empty top floor), a garage (a trash can beside it), a pair of scissors (the finger loops), a
dice (five pips on its front face), an open fridge (a milk carton on a shelf), a whale (its spout),
a toothbrush beside a tube of toothpaste (the toothbrush's bristles), a wizard (a magic wand in his
raised hand), a light bulb (its screw base), a pothole in a road (two traffic cones) and a camper
van (a surfboard strapped on its roof rack). The case ids (``fourteenth_01`` ... ``fourteenth_12``)
are opaque, so that a reader of an eval's listing does not learn the subjects from the folder names.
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

from make_eighth_practice_cases import _chain, _slow  # noqa: E402
from make_eleventh_practice_cases import _place  # noqa: E402
from make_style_practice_cases import (  # noqa: E402
    _arclen,
    _normals,
    _resample,
    _span,
    _unit,
    arc,
    dot,
    is_closed,
    line,
    rect,
    ring,
    smooth,
    write_set_from_argv,
)

HANDS = {
    "sharpie": {"width": 4.0, "color": "#111", "opacity": None, "step": 3.0},
    "silverpoint": {"width": 0.6, "color": "#868b93", "opacity": 0.9, "step": 1.0},
}

HAND_WORDS = {
    "sharpie": "sharpie permanent marker (4-unit black lines drawn in a hurry: sharp corners cut across in a small "
               "rounded chord, long straight edges slightly bowed, ends running on a little, closed shapes swinging "
               "past their start, dots as filled-in spirals)",
    "silverpoint": "silverpoint stylus (0.6-unit light grey #868b93 lines at opacity 0.9, slow and careful: a fine "
                   "tremor, sharp corners, closed shapes stopping just short of their start, some long strokes "
                   "restated by a second pass just beside the first, no hatching)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _cut_corners(p: np.ndarray, rng) -> np.ndarray:
    """A hasty pen at a sharp corner: a small rounded chord from 2-4 units before it to as far after."""
    out = [p[0]]
    for i in range(1, len(p) - 1):
        d_in, d_out = _unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])
        short = min(np.linalg.norm(p[i] - p[i - 1]), np.linalg.norm(p[i + 1] - p[i]))
        if short > 6.0 and np.dot(d_in, d_out) < np.cos(np.radians(50)):
            c = min(rng.uniform(2.0, 4.0), short / 3.0)
            a, b = p[i] - d_in * c, p[i] + d_out * c
            t = np.linspace(0.0, 1.0, 6)[:, None]
            out.extend((1 - t) ** 2 * a + 2 * (1 - t) * t * p[i] + t**2 * b)
        else:
            out.append(p[i])
    out.append(p[-1])
    return np.asarray(out)


def _bow_legs(p: np.ndarray, rng) -> np.ndarray:
    """Long straight legs (over 20 units) swung from the wrist: bowed by up to 1.5% of their length."""
    out = [p[0]]
    for a, b in zip(p[:-1], p[1:]):
        d = b - a
        length = np.linalg.norm(d)
        if length > 20.0:
            n = np.array([-d[1], d[0]]) / length
            bow = rng.choice([-1.0, 1.0]) * rng.uniform(0.4, 1.0) * 0.015 * length
            t = np.linspace(0.0, 1.0, 9)[1:, None]
            out.extend(a + d * t + n * bow * 4 * t * (1 - t))
        else:
            out.append(b)
    return np.asarray(out)


def _sharpie(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["sharpie"]["step"]
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    total = _arclen(q)[-1]
    if total < 3.0:  # a touch of the pen
        return [q[[0, -1]] + rng.normal(0.0, 0.2, (2, 2))]
    closed = is_closed(p)
    q = _resample(_bow_legs(_cut_corners(p, rng), rng), 1.0)
    if closed and total > 15.0:  # the loop swings on past its start, drifting out
        more = _span(q, 0.0, rng.uniform(3.0, 7.0))[1:]
        if len(more):
            c = q.mean(axis=0)
            n = _normals(np.vstack([q[-2:], more]))[2:]
            n = n * np.where(np.sum((more + n - c) ** 2, 1) > np.sum((more - c) ** 2, 1), 1.0, -1.0)[:, None]
            fade = np.linspace(0.0, 1.0, len(more))[:, None]
            q = np.vstack([q, more + n * fade * rng.uniform(1.0, 2.5)])
    elif not closed and total > 12.0:  # runs on past the end
        q = _resample(np.vstack([q, q[-1] + _unit(q[-1] - q[-2]) * rng.uniform(0.5, 2.5)]), 1.0)
    q = q + _slow(q, rng, 0.7, (40.0, 90.0))
    return [_resample(q, step)]


def _silverpoint(p: np.ndarray, rng) -> list[np.ndarray]:
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    total = _arclen(q)[-1]
    if is_closed(p) and total > 10.0:  # careful not to go over the start
        q = _span(q, 0.0, total - rng.uniform(0.5, 1.5))
    q = q + _slow(q, rng, 0.35, (30.0, 80.0)) + _slow(q, rng, 0.14, (5.0, 10.0))
    out = [q]
    if total > 40.0 and rng.random() < 0.4:  # a pale line restated beside itself
        s = _arclen(q)[-1]
        again = _resample(_span(q, s * rng.uniform(0.05, 0.25), s * rng.uniform(0.6, 0.95)), 1.0)
        if len(again) > 2:
            side = rng.choice([-1.0, 1.0]) * rng.uniform(0.5, 0.9)
            out.append(again + _normals(again) * side + _slow(again, rng, 0.2, (10.0, 25.0)))
    return out


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "sharpie":
        return _sharpie(p, rng)
    return _silverpoint(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _spot(x, y, r=3.5) -> np.ndarray:
    """A sharpie dot: a tight spiral the thick line fills in."""
    return dot(x, y, r, turns=1.5)


def _pt(x, y, r=1.2) -> np.ndarray:
    """A silverpoint dot: a tiny ring."""
    return ring(x, y, r, points=8)


def _rrect(x0, y0, x1, y1, r) -> np.ndarray:
    """A closed rectangle with rounded corners of radius ``r``."""
    return _chain(
        line((x0 + r, y0), (x1 - r, y0)),
        arc(x1 - r, y0 + r, r, r, -90, 0, points=6),
        line((x1, y0 + r), (x1, y1 - r)),
        arc(x1 - r, y1 - r, r, r, 0, 90, points=6),
        line((x1 - r, y1), (x0 + r, y1)),
        arc(x0 + r, y1 - r, r, r, 90, 180, points=6),
        line((x0, y1 - r), (x0, y0 + r)),
        arc(x0 + r, y0 + r, r, r, 180, 270, points=6),
    )


def _star(cx, cy, r_out, r_in, tilt=-90.0) -> np.ndarray:
    """A closed five-pointed star, its first point at angle ``tilt`` (degrees, y down)."""
    a = np.radians(tilt + np.arange(11) * 36.0)
    r = np.where(np.arange(11) % 2 == 0, r_out, r_in)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


# ---------------------------------------------------------------- the twelve cases


def _padlock():
    body = _rrect(76, 118, 180, 212, 12)
    keyhole = [ring(128, 152, 9, points=18), line((123, 159), (119, 184), (137, 184), (133, 159))]
    rivets = [_spot(90, 132, 2.5), _spot(166, 132, 2.5)]
    shine = line((88, 150), (88, 196))
    kept = [body, *keyhole, *rivets, shine]
    outer = _chain(line((94, 118), (94, 80)), arc(128, 80, 34, 34, 180, 360, points=24), line((162, 80), (162, 118)))
    inner = _chain(line((148, 118), (148, 80)), arc(128, 80, 20, 20, 0, -180, points=18), line((108, 80), (108, 118)))
    return kept, [outer, inner]


def _flats():
    ground = line((6, 226), (250, 226))
    walls = line((60, 226), (60, 44), (196, 44), (196, 226))
    roof = rect(52, 36, 204, 44)
    aerial = [line((172, 36), (172, 14)), line((162, 20), (182, 20)), line((165, 26), (179, 26))]
    ledges = [line((60, 88), (196, 88)), line((60, 134), (196, 134)), line((60, 180), (196, 180))]

    def window(x, y):
        return [
            rect(x, y, x + 24, y + 30),
            line((x + 12, y), (x + 12, y + 30)),
            line((x - 3, y + 33), (x + 27, y + 33)),
        ]

    kept = [ground, walls, roof, *aerial, *ledges]
    for y in (98, 144):
        for x in (76, 116, 156):
            kept += window(x, y)
    kept += window(76, 188) + window(156, 188)
    kept += [line((114, 226), (114, 188), (142, 188), (142, 226)), _pt(137, 208), line((108, 226), (148, 226))]
    held = [s for x in (76, 116, 156) for s in window(x, 52)]
    return kept, held


def _garage():
    ground = line((6, 212), (250, 212))
    roof = line((20, 116), (92, 72), (164, 116))
    walls = [line((32, 110), (32, 212)), line((152, 110), (152, 212))]
    door = rect(50, 138, 134, 212)
    slats = [line((50, y), (134, y)) for y in (152, 166, 180, 194)]
    handle = line((84, 203), (100, 203))
    vent = ring(92, 98, 7, points=16)
    drive = [line((50, 212), (30, 238)), line((134, 212), (154, 238))]
    kept = [ground, roof, *walls, door, *slats, handle, vent, *drive]
    can = line((178, 152), (184, 212), (218, 212), (224, 152), (178, 152))
    lid = line((172, 152), (230, 152), (226, 142), (176, 142), (172, 152))
    knob = line((192, 142), (194, 134), (206, 134), (208, 142))
    ribs = [line((190, 160), (193, 204)), line((201, 160), (201, 204)), line((212, 160), (209, 204))]
    return kept, [can, lid, knob, *ribs]


def _scissors():
    pivot = np.array([116.0, 128.0])
    angle, scale = 18.0, 1.1

    def half(sign):
        blade = _chain(
            smooth((-18, -9), (30, -11), (80, -7), (112, 0), per=10),
            line((112, 0), (-18, 7)),
            line((-18, 7), (-18, -9)),
        )
        ridge = line((8, -4), (72, -3))
        neck = [line((-18, -6), (-31, -8)), line((-18, 6), (-31, 8))]
        loop = [ring(-52, 0, 22, 14, points=40), ring(-52, 0, 14.5, 8, points=30)]
        flip = np.array([1.0, sign])
        kept = _place([blade * flip, ridge * flip], pivot, angle=-sign * angle, scale=scale)
        held = _place([s * flip for s in (*neck, *loop)], pivot, angle=-sign * angle, scale=scale)
        return kept, held

    k1, h1 = half(1.0)
    k2, h2 = half(-1.0)
    screw = [ring(*pivot, 5, points=14), _pt(*pivot, 1.0)]
    return [*k1, *k2, *screw], [*h1, *h2]


def _dice():
    table = line((14, 202), (242, 202))
    front = rect(68, 102, 168, 202)
    top = line((68, 102), (100, 70), (200, 70), (168, 102))
    side = line((200, 70), (200, 170), (168, 202))

    def pip(cx, cy, rx, ry):  # a spot on a face seen at a slant: a squashed spiral
        t = np.linspace(0.0, 3 * np.pi, 37)
        rr = 1.0 - 0.85 * t / t[-1]
        return np.column_stack([cx + rx * rr * np.cos(t), cy + ry * rr * np.sin(t)])

    kept = [table, front, top, side, pip(134, 86, 5.0, 2.4)]
    a, u, v = np.array([168.0, 102.0]), np.array([32.0, -32.0]), np.array([0.0, 100.0])
    for s, t in ((0.3, 0.25), (0.7, 0.75)):
        c = a + u * s + v * t
        kept.append(pip(c[0], c[1] - 2, 2.2, 4.2))
    held = [_spot(x, y) for x, y in ((94, 128), (142, 128), (118, 152), (94, 176), (142, 176))]
    return kept, held


def _fridge():
    floor = line((6, 238), (250, 238))
    box = rect(52, 22, 168, 232)
    split = line((52, 70), (168, 70))
    freezer_handle = line((62, 40), (62, 60))
    inside = rect(60, 78, 160, 224)
    shelves = [line((60, 132), (160, 132)), line((60, 178), (160, 178))]
    drawer = [rect(66, 190, 154, 222), line((98, 198), (122, 198))]
    door = line((168, 78), (214, 92), (214, 226), (168, 232))
    racks = [line((174, 124), (208, 130)), line((174, 170), (208, 174)), line((174, 212), (208, 214))]
    bottle = _chain(line((186, 126), (186, 112), (190, 106), (190, 98)), line((190, 98), (196, 98)),
                    line((196, 98), (196, 106), (200, 112), (200, 128)))  # fmt: skip
    feet = [line((60, 232), (60, 237)), line((160, 232), (160, 237))]
    jar = [rect(120, 108, 146, 132), rect(118, 102, 148, 108)]
    bowl = [smooth((86, 160), (90, 172), (106, 177), (122, 172), (126, 160), per=6), line((84, 160), (128, 160))]
    apples = smooth((90, 160), (94, 152), (102, 154), (106, 150), (114, 153), (120, 160), per=5)
    kept = [floor, box, split, freezer_handle, inside, *shelves, *drawer, door, *racks, bottle, *feet, *jar, *bowl,
            apples]  # fmt: skip
    carton = [
        rect(74, 98, 100, 132),
        line((100, 132), (108, 126), (108, 94), (100, 98)),
        line((74, 98), (80, 88), (96, 88), (100, 98)),
        line((96, 88), (104, 86), (108, 94)),
        line((80, 88), (80, 83), (96, 83), (96, 88)),
        rect(78, 106, 96, 120),
    ]
    return kept, carton


def _whale():
    sea = smooth((4, 182), (40, 176), (80, 184), (120, 177), (160, 184), (200, 177), (252, 183), per=8)
    ripples = [smooth((30, 200), (50, 196), (70, 200), per=6), smooth((150, 204), (174, 199), (196, 204), per=6)]
    body = smooth((40, 150), (44, 116), (70, 94), (110, 90), (150, 100), (184, 118), (206, 128), (196, 142),
                  (160, 160), (110, 170), (64, 166), closed=True, per=8)  # fmt: skip
    tail = _chain(smooth((202, 128), (212, 112), (226, 96), per=6), smooth((226, 96), (226, 108), (220, 120), per=4),
                  smooth((220, 120), (234, 116), (248, 108), per=6), smooth((248, 108), (236, 124), (204, 138), per=6))  # fmt: skip
    mouth = smooth((42, 146), (62, 150), (88, 146), per=6)
    eye = _spot(70, 134, 2.5)
    fin = smooth((104, 160), (112, 176), (128, 184), (126, 170), (118, 158), per=5)
    grooves = [line((60, 156), (84, 158)), line((64, 162), (90, 164))]
    kept = [sea, *ripples, body, tail, mouth, eye, fin, *grooves]
    jets = [smooth((82, 88), (80, 70), (70, 52), (54, 42)), smooth((84, 88), (85, 64), (88, 40)),
            smooth((86, 88), (90, 70), (102, 52), (118, 44))]  # fmt: skip
    drops = [_spot(48, 50, 2.0), _spot(124, 52, 2.0), _spot(60, 28, 2.0), _spot(110, 28, 2.0)]
    return kept, [*jets, *drops]


def _toothbrush():
    table = [line((8, 214), (248, 214)), line((8, 104), (248, 104))]
    brush = smooth((34, 118), (90, 116), (150, 118), (166, 121), (178, 118), (212, 117), (220, 122), (212, 127),
                   (178, 127), (166, 126), (150, 130), (90, 132), (34, 130), (28, 124), closed=True, per=8)  # fmt: skip
    grip = [line((x, 119), (x, 129)) for x in (56, 64, 72)]
    hole = ring(42, 124, 3, points=12)
    tube = _chain(line((36, 166), (44, 166)), smooth((44, 166), (96, 170), (150, 176), per=8),
                  line((150, 176), (150, 196)), smooth((150, 196), (96, 200), (44, 206), per=8),
                  line((44, 206), (36, 206), (36, 166)))  # fmt: skip
    crimp = [line((44, 166), (44, 206)), *[line((38, y), (42, y)) for y in (172, 180, 188, 196)]]
    cap = [rect(150, 178, 170, 194), *[line((x, 178), (x, 194)) for x in (156, 161, 166)]]
    label = smooth((80, 180), (100, 180), (120, 184), per=6)
    blob = smooth((172, 186), (182, 184), (190, 188), (198, 184), (206, 188), (196, 194), (180, 193), (172, 186),
                  per=5)  # fmt: skip
    block = line((178, 118), (178, 100), (212, 98), (212, 117))
    tufts = [line((x, 117), (x, 100 - (x - 178) * 2 / 34)) for x in (184, 190, 196, 202, 207)]
    top = smooth((178, 100), (184, 97), (190, 100), (196, 97), (202, 99), (207, 96), (212, 98), per=4)
    down = np.array([0.0, 26.0])  # the brush lies further back on the table than the tube
    kept = [*table, *[s + down for s in (brush, *grip, hole)], tube, *crimp, *cap, label, blob]
    return kept, [s + down for s in (block, *tufts, top)]


def _wizard():
    ground = smooth((6, 214), (90, 211), (170, 214), (250, 212))
    head = ring(108, 86, 14, points=28)
    hat = line((84, 74), (112, 18), (134, 72))
    brim = smooth((78, 76), (108, 71), (140, 74), per=6)
    hat_star = _spot(110, 52, 2.5)
    eyes = [line((103, 85), (104, 85.5)), line((113, 85), (114, 85.5))]
    beard = smooth((96, 92), (100, 112), (108, 128), (116, 112), (120, 92), per=6)
    robe = line((98, 104), (72, 210), (146, 210), (120, 104))
    belt = line((90, 150), (128, 150))
    arm_down = line((100, 114), (84, 156))
    arm_up = line((118, 112), (146, 120), (160, 98))
    hands = [ring(83, 160, 4, points=10), ring(162, 94, 4.5, points=10)]
    moon = smooth((40, 40), (32, 50), (36, 62), (48, 66), (40, 56), (40, 40), per=5)
    kept = [ground, head, hat, brim, hat_star, *eyes, beard, robe, belt, arm_down, arm_up, *hands, moon]
    wand = line((154, 110), (184, 60))
    star = _star(191, 46, 15, 6.5)
    sparks = [line((210, 32), (218, 25)), line((214, 50), (224, 51)), line((178, 24), (175, 15))]
    return kept, [wand, star, *sparks]


def _bulb():
    glass = smooth((110, 170), (108, 152), (90, 134), (80, 104), (88, 70), (110, 50), (128, 46), (146, 50),
                   (168, 70), (176, 104), (166, 134), (148, 152), (146, 170), per=8)  # fmt: skip
    neck = line((110, 170), (146, 170))
    wires = [line((122, 170), (118, 118)), line((134, 170), (138, 118))]
    coil = smooth((118, 118), (121, 110), (124, 118), (127, 110), (130, 118), (133, 110), (136, 118), (138, 118),
                  per=4)  # fmt: skip
    stem = line((124, 170), (126, 150), (130, 150), (132, 170))
    shine = arc(128, 100, 36, 36, 205, 245, points=10)
    rays = [line((128, 30), (128, 16)), line((82, 48), (72, 38)), line((174, 48), (184, 38)), line((62, 100), (48, 100)),
            line((194, 100), (208, 100))]  # fmt: skip
    kept = [glass, neck, *wires, coil, stem, shine, *rays]
    sides = [line((112, 170), (112, 200)), line((144, 170), (144, 200))]
    threads = [line((112, y), (144, y + 5)) for y in (176, 185, 194)]
    cap = line((112, 200), (120, 212), (136, 212), (144, 200))
    tip = rect(124, 212, 132, 218)
    return kept, [*sides, *threads, cap, tip]


def _cones():
    kerb = [line((4, 132), (252, 132)), line((4, 140), (252, 140))]
    near = line((4, 234), (252, 234))
    dashes = [line((x, 190), (x + 24, 190)) for x in (12, 222)]
    hole = smooth((98, 186), (110, 178), (134, 176), (156, 180), (162, 190), (148, 198), (122, 200), (102, 196),
                  closed=True, per=6)  # fmt: skip
    cracks = [line((103, 195), (101, 204)), line((158, 182), (168, 176)), line((140, 198), (144, 206))]
    inside = smooth((108, 186), (126, 182), (150, 186), per=6)
    sign = [line((210, 132), (210, 92)), line((196, 92), (210, 68), (224, 92), (196, 92)), _spot(210, 85, 1.5)]
    kept = [*kerb, near, *dashes, hole, *cracks, inside, *sign]

    def cone(x, base):
        top, h = base - 48, 48.0

        def edge(y, side):
            return x + side * (3.5 + 12.5 * (y - top) / h)

        return [
            line((edge(base, -1), base), (edge(top, -1), top), (edge(top, 1), top), (edge(base, 1), base)),
            rect(x - 22, base, x + 22, base + 6),
            *[line((edge(y, -1), y), (edge(y, 1), y)) for y in (top + 15, top + 26)],
        ]

    return kept, [*cone(72, 200), *cone(188, 212)]


def _van():
    ground = line((6, 204), (250, 204))
    body = _chain(
        line((40, 96), (40, 176)), line((40, 176), (56, 176)), arc(76, 178, 20, 20, 180, 360, points=14),
        line((96, 178), (160, 178)), arc(180, 178, 20, 20, 180, 360, points=14), line((200, 178), (226, 178)),
        line((226, 178), (226, 134)), smooth((226, 134), (214, 124), (200, 102), (190, 90), per=6),
        line((190, 90), (50, 88)), arc(50, 98, 10, 10, 270, 180, points=6),
    )  # fmt: skip
    wheels = [ring(76, 180, 16, points=30), ring(76, 180, 5, points=12), ring(180, 180, 16, points=30),
              ring(180, 180, 5, points=12)]  # fmt: skip
    windows = [rect(52, 102, 94, 128), rect(102, 102, 144, 128), line((158, 100), (190, 100), (206, 126), (158, 126),
                                                                       (158, 100))]  # fmt: skip
    door = [line((152, 96), (152, 176)), line((162, 140), (172, 140))]
    stripe = line((40, 146), (226, 146))
    lamp = ring(220, 138, 3, points=10)
    bumper = line((222, 168), (232, 168))
    rack = [line((62, 88), (62, 80)), line((178, 89), (178, 81)), line((54, 80), (190, 80))]
    kept = [ground, body, *wheels, *windows, *door, stripe, lamp, bumper, *rack]
    board = smooth((36, 76), (60, 70), (130, 67), (200, 68), (230, 72), (212, 79), (130, 80), (52, 80), (36, 76),
                   per=8)  # fmt: skip
    stringer = line((44, 75), (222, 73))
    fin = smooth((58, 70), (60, 60), (70, 56), (72, 69), per=4)
    straps = [line((84, 82), (84, 66)), line((164, 82), (164, 66))]
    return kept, [board, stringer, fin, *straps]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "fourteenth_01": ("sharpie", "part", "the padlock has no shackle, can u add the loop on top", 2201, _padlock),
    "fourteenth_02": ("silverpoint", "part", "top floor is still empty - three more windows up there please", 2301,
                      _flats),
    "fourteenth_03": ("sharpie", "new object", "trash can next to the garage pls", 2202, _garage),
    "fourteenth_04": ("silverpoint", "part", "scissors with no handles?? add the finger holes", 2302, _scissors),
    "fourteenth_05": ("sharpie", "part", "the front of the dice should have 5 dots on it", 2203, _dice),
    "fourteenth_06": ("silverpoint", "new object", "Put a carton of milk in the fridge.", 2303, _fridge),
    "fourteenth_07": ("sharpie", "part", "make the whale spray water out of its blowhole", 2204, _whale),
    "fourteenth_08": ("silverpoint", "part", "the toothbrush next to the toothpaste doesnt have any bristles", 2304,
                      _toothbrush),
    "fourteenth_09": ("sharpie", "new object", "give the wizard a magic wand!!", 2205, _wizard),
    "fourteenth_10": ("silverpoint", "part", "finish the light bulb, it needs the screw part at the botom", 2305,
                      _bulb),
    "fourteenth_11": ("sharpie", "new object", "two traffic cones by the hole in the road", 2206, _cones),
    "fourteenth_12": ("silverpoint", "new object", "can you strap a surfboard on top of the van", 2306, _van),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_fourteenth_practice_cases.py",
        ("fourteenth held-out", "fourteenth held-out"),
        "practice_cases_fourteenth",
    )


if __name__ == "__main__":
    main()

"""Write a seventh held-out practice set of line drawings in two new hands (technical pen, sketchy pencil).

    python tools/make_seventh_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_seventh

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports), for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``techpen`` -- 1.2-unit black (#111111) technical-pen lines, ruler-straight where straight: each
                 straight edge is ruled as its own line and runs on 1.5-3 units past the corner or
                 join at both ends (so corners cross a little); curves are drawn as slightly
                 polygonal chains of short straight chords (about 8 units each, the vertices a
                 fraction of a unit off the curve), their ends overshooting the same way and a closed
                 curve running on a little past its start;
* ``sketchy`` -- 2.5-unit dark grey (#3a3a3a) soft pencil at opacity 0.8, each intended line drawn as
                 several short overlapping strokes (separate paths, each 15-40 units long, the next
                 starting 3-6 units before the last one ended, each a little off the ideal line,
                 turned a few degrees and slightly bowed), lifting at sharp corners; a closed shape's
                 last stroke overlaps its first; details shorter than 15 units are a single stroke.

Seven cases hold out a part of a drawn object (the two armrests of a sofa, the head of a hammer,
the basket under a hot-air balloon, the rungs of a ladder, a pig's curly tail, the pepperoni on a
pizza, the fronds of a palm tree); five hold out a whole new object the prompt asks for (a laptop
on a desk, a plane in the sky over a city, two slippers under a bed, an umbrella held by a woman in
the rain, a cow beside a barn), drawn in the same hand where the author would put it. The drawings
were authored for this held-out set by a helper who did not read the project's guide or
shape-drawing code (src/), its docs, nor any scores or eval results on the other practice sets,
so they carry the author's own idea of each part, not the program's; each was checked by eye from
a rendering of its partial and full drawing. Deterministic: a fixed seed per case; full.svg is
exactly the partial strokes followed by the held-out strokes.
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
    _resample,
    _span,
    _unit,
    arc,
    is_closed,
    leaf,
    line,
    rect,
    ring,
    smooth,
    write_set_from_argv,
)

HANDS = {
    "techpen": {"width": 1.2, "color": "#111111", "opacity": None, "step": 3.0},
    "sketchy": {"width": 2.5, "color": "#3a3a3a", "opacity": 0.8, "step": 2.0},
}

HAND_WORDS = {
    "techpen": "technical pen (1.2-unit #111111 lines, ruler-straight edges that overshoot corners and joins by "
               "1.5-3 units, curves drawn as slightly polygonal chains)",
    "sketchy": "sketchy pencil (2.5-unit #3a3a3a lines at opacity 0.8, each line drawn as several short "
               "overlapping strokes, slightly off the line and angled a little)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _pieces(p: np.ndarray, corner_deg: float) -> list[tuple[np.ndarray, bool]]:
    """Split an intended stroke at its sharp corners: [(piece, is_loop)], a loop only for a closed
    stroke with no sharp corner anywhere round it."""
    closed = is_closed(p)
    q = p[np.concatenate([[True], np.linalg.norm(np.diff(p, axis=0), axis=1) > 1e-6])]
    if closed:
        q[-1] = q[0]
    n = len(q)
    cos_lim, cos_very = np.cos(np.radians(corner_deg)), np.cos(np.radians(100.0))

    def sharp(i):  # a turn between ruled edges (a long side), or a very sharp point anywhere
        u, v = (q[0] - q[-2], q[1] - q[0]) if closed and i in (0, n - 1) else (q[i] - q[i - 1], q[i + 1] - q[i])
        turn = np.dot(_unit(u), _unit(v))
        return turn < cos_very or (turn < cos_lim and max(np.linalg.norm(u), np.linalg.norm(v)) >= 3.0)

    corners = [i for i in range(1, n - 1) if sharp(i)]
    if closed and len(q) > 2 and sharp(0):
        corners = [0, *corners, n - 1]
    elif closed:
        if not corners:
            return [(q, True)]
        q = np.vstack([q[corners[0] :], q[1 : corners[0] + 1]])  # start the round at a corner
        shift = corners[0]
        corners = [0, *[(c - shift) for c in corners[1:]], len(q) - 1]
    else:
        corners = [0, *corners, n - 1]
    return [(q[a : b + 1], False) for a, b in zip(corners[:-1], corners[1:]) if b > a]


def _extend(q: np.ndarray, head: float, tail: float) -> np.ndarray:
    a = q[0] + _unit(q[0] - q[1]) * head
    b = q[-1] + _unit(q[-1] - q[-2]) * tail
    return np.vstack([a, q, b])


def _techpen(p: np.ndarray, rng) -> list[np.ndarray]:
    """Ruled straight edges, each its own line overshooting both ends; curves as short chords."""
    step = HANDS["techpen"]["step"]
    drawn = []
    for piece, loop in _pieces(p, 30.0):
        q = _resample(piece, 0.5)
        total = _arclen(q)[-1]
        chord = np.linalg.norm(piece[-1] - piece[0])

        def over(length=total):  # a run-on past the corner, shorter on a very short edge
            return rng.uniform(1.5, 3.0) * min(1.0, length / 10.0)

        if not loop and len(piece) >= 2 and total - chord < 0.02 * total + 0.1:  # a straight edge: rule it
            a, b = piece[0], piece[-1]
            d = _unit(b - a)
            n = np.array([-d[1], d[0]])
            a = a + n * rng.uniform(-0.2, 0.2)
            b = b + n * rng.uniform(-0.2, 0.2)
            drawn.append(_resample(np.vstack([a - d * over(), b + d * over()]), step))
            continue
        k = max(8, int(round(total / 8.0)))
        s = np.linspace(0.0, total, k + 1)
        cs = _arclen(q)
        v = np.column_stack([np.interp(s, cs, q[:, 0]), np.interp(s, cs, q[:, 1])])
        v = v + rng.uniform(-0.35, 0.35, v.shape)
        if loop:  # the pen runs on along the first chord past the start
            v[-1] = v[0]
            v = np.vstack([v, v[0] + _unit(v[1] - v[0]) * over()])
            v = np.vstack([v[0] - _unit(v[1] - v[0]) * rng.uniform(0.0, 1.0), v[1:]])
        else:
            v = _extend(v, over(), over())
        drawn.append(_resample(v, step))
    return drawn


def _sketchy(p: np.ndarray, rng) -> list[np.ndarray]:
    """Each line as a run of short overlapping strokes, each a little off the line and turned."""
    step = HANDS["sketchy"]["step"]
    drawn = []
    for piece, loop in _pieces(p, 50.0):
        q = _resample(piece, 1.0)
        if len(q) < 2:
            continue
        total = _arclen(q)[-1]
        if loop:  # the last stroke overlaps the first
            q = np.vstack([q, _span(q, 0.0, rng.uniform(4.0, 8.0))[1:]])
        elif total > 6.0:  # runs on a touch past a corner or an end
            q = _extend(q, rng.uniform(0.0, 2.0), rng.uniform(0.0, 2.0))
        q = _resample(q, 1.0)
        total = _arclen(q)[-1]
        segs, s = [], 0.0
        while True:
            ln = rng.uniform(18.0, 34.0)
            rest = total - s
            if rest <= ln + 12.0:
                if rest > 40.0:
                    h = rest / 2
                    o = rng.uniform(1.5, 3.0)
                    segs += [(s, s + h + o), (s + h - o, total)]
                else:
                    segs.append((s, total))
                break
            segs.append((s, s + ln))
            s += ln - rng.uniform(3.0, 6.0)
        for s0, s1 in segs:
            o = _span(q, s0, s1)
            o = _resample(o, 1.0)
            mid = (o[0] + o[-1]) / 2
            d = _unit(o[-1] - o[0])
            n = np.array([-d[1], d[0]])
            t = np.radians(rng.uniform(-3.5, 3.5))
            c, si = np.cos(t), np.sin(t)
            r = o - mid
            o = mid + np.column_stack([c * r[:, 0] - si * r[:, 1], si * r[:, 0] + c * r[:, 1]])
            u = np.linspace(0.0, 1.0, len(o))[:, None]
            o = o + n * (rng.uniform(-1.3, 1.3) + rng.uniform(-0.9, 0.9) * np.sin(np.pi * u))
            o = _resample(o, step)
            drawn.append(o + _drift(len(o), rng, 0.3, 8) + rng.uniform(-0.25, 0.25, o.shape))
    return drawn


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "techpen":
        return _techpen(p, rng)
    return _sketchy(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _cloud(cx, cy, w, h) -> np.ndarray:
    """A puffy cloud: bumps along the top, a flat-ish bottom."""
    return smooth((cx - w / 2, cy + h * 0.35), (cx - w * 0.45, cy - h * 0.05), (cx - w * 0.25, cy - h * 0.3),
                  (cx - w * 0.05, cy - h * 0.55), (cx + w * 0.2, cy - h * 0.35), (cx + w * 0.4, cy - h * 0.2),
                  (cx + w / 2, cy + h * 0.2), (cx + w * 0.3, cy + h * 0.45), (cx - w * 0.2, cy + h * 0.45),
                  closed=True, per=8)  # fmt: skip


# ---------------------------------------------------------------- the twelve cases


def _sofa():
    back = line((66, 140), (66, 90), (190, 90), (190, 140))
    back_split = line((128, 90), (128, 140))
    seat = rect(66, 140, 190, 160)
    seat_split = line((128, 140), (128, 160))
    base = line((66, 160), (66, 186), (190, 186), (190, 160))
    legs = [line((74, 186), (72, 198)), line((182, 186), (184, 198))]
    floor = line((14, 199), (242, 199))
    pillow = smooth((76, 138), (74, 118), (82, 104), (100, 106), (110, 112), (106, 128), (100, 139))
    arms = [np.vstack([line((66, 186), (40, 186), (40, 114)), arc(53, 114, 13, 11, 180, 360, points=14)[1:],
                       line((66, 114), (66, 186))[1:]]),
            np.vstack([line((190, 186), (216, 186), (216, 114)), arc(203, 114, 13, 11, 0, -180, points=14)[1:],
                       line((190, 114), (190, 186))[1:]]),
            line((45, 186), (44, 198)), line((211, 186), (212, 198))]  # fmt: skip
    return [back, back_split, seat, seat_split, base, *legs, floor, pillow], arms


def _hammer():
    handle = line((122, 160), (122, 100), (134, 100), (134, 160))
    grip = np.vstack([line((119, 160), (119, 212)), arc(128, 212, 9, 9, 180, 0, points=14)[1:],
                      line((137, 212), (137, 160), (119, 160))[1:]])  # fmt: skip
    ridges = [line((119, 176), (137, 176)), line((119, 190), (137, 190)), line((119, 204), (137, 204))]
    table = line((14, 232), (242, 232))
    nails = [line((160, 226), (204, 226), (212, 228), (204, 230), (160, 230)), line((160, 222), (160, 234)),
             line((172, 210), (206, 196), (214, 196), (208, 200), (174, 214)), line((170, 206), (175, 217))]  # fmt: skip
    block = [rect(22, 206, 98, 232), line((30, 214), (62, 214)), line((52, 224), (90, 224))]
    stuck = [line((76, 206), (76, 190)), line((71, 190), (81, 190))]
    head = np.vstack([line((138, 80), (138, 98), (118, 98), (118, 92), (100, 92), (100, 101), (76, 101), (76, 63),
                           (100, 63), (100, 72), (118, 72), (118, 64), (138, 64)),
                      smooth((138, 64), (162, 66), (182, 78), (196, 100))[1:],
                      smooth((196, 100), (180, 88), (160, 81), (138, 80))[1:]])  # fmt: skip
    notch = line((196, 100), (174, 80))
    face = line((84, 63), (84, 101))
    return [handle, grip, *ridges, table, *nails, *block, *stuck], [head, notch, face]


def _balloon():
    envelope = smooth((112, 160), (92, 134), (74, 98), (76, 62), (98, 36), (128, 28), (158, 36), (180, 62),
                      (182, 98), (164, 134), (144, 160))  # fmt: skip
    gores = [smooth((128, 28), (106, 48), (98, 96), (118, 160)), line((128, 28), (128, 160)),
             smooth((128, 28), (150, 48), (158, 96), (138, 160))]  # fmt: skip
    bands = [smooth((84, 118), (128, 128), (172, 118))]
    mouth = line((112, 160), (116, 170), (140, 170), (144, 160), (112, 160))
    clouds = [_cloud(42, 190, 50, 24), _cloud(212, 150, 56, 26)]
    birds = [np.vstack([smooth((196, 40), (202, 34), (209, 38))[:-1], smooth((209, 38), (215, 33), (222, 37))])]
    basket = [line((117, 170), (119, 192)), line((139, 170), (137, 192)), rect(112, 192, 144, 216),
              line((112, 200), (144, 200)), line((123, 192), (123, 216)), line((133, 192), (133, 216))]  # fmt: skip
    return [envelope, *gores, *bands, mouth, *clouds, *birds], basket


def _ladder():
    def rail_x(y, side):
        k = (232 - y) / 192
        return 92 + 16 * k if side < 0 else 164 - 16 * k

    rails = [line((92, 232), (rail_x(47, -1), 47)), line((164, 232), (rail_x(47, 1), 47))]
    gutter = line((6, 38), (250, 38), (250, 46), (6, 46))
    ground = line((6, 233), (250, 233))
    window = [rect(186, 96, 230, 146), line((208, 96), (208, 146)), line((186, 121), (230, 121))]
    bricks = [line((18, 104), (60, 104)), line((18, 114), (60, 114)), line((18, 124), (60, 124)),
              line((30, 104), (30, 114)), line((48, 104), (48, 114)), line((22, 114), (22, 124)),
              line((39, 114), (39, 124)), line((56, 114), (56, 124)),
              line((196, 184), (236, 184)), line((196, 194), (236, 194)), line((206, 184), (206, 194)),
              line((224, 184), (224, 194))]  # fmt: skip
    bucket = [line((28, 204), (32, 232)), line((62, 204), (58, 232)), ring(45, 204, 17, 4, points=24, start=180),
              arc(45, 204, 15, 14, 180, 360, points=14)]  # fmt: skip
    rungs = [line((rail_x(y, -1), y), (rail_x(y, 1), y)) for y in (208, 180, 152, 124, 96, 68)]
    return [*rails, gutter, ground, *window, *bricks, *bucket], rungs


def _desk_laptop():
    top = rect(30, 118, 226, 128)
    pedestal = line((40, 128), (40, 222), (102, 222), (102, 128))
    drawers = [line((40, 160), (102, 160)), line((40, 192), (102, 192))]
    pulls = [line((63, 144), (79, 144)), line((63, 176), (79, 176)), line((63, 207), (79, 207))]
    leg = line((206, 128), (206, 222), (216, 222), (216, 128))
    floor = line((10, 223), (246, 223))
    cup = [line((192, 92), (194, 118), (210, 118), (212, 92)), ring(202, 92, 10, 3, points=24, start=180)]
    pencils = [line((197, 91), (189, 68)), line((203, 90), (204, 64)), line((208, 91), (217, 71))]
    laptop = [line((102, 60), (160, 60), (166, 108), (96, 108), (102, 60)),
              line((107, 66), (155, 66), (159, 102), (103, 102), (107, 66)),
              line((96, 108), (166, 108), (176, 118), (86, 118), (96, 108)),
              line((100, 112), (162, 112)), line((122, 115), (140, 115))]  # fmt: skip
    return [top, pedestal, *drawers, *pulls, leg, floor, *cup, *pencils], laptop


def _city_plane():
    ground = line((6, 224), (250, 224))
    towers = [line((20, 224), (20, 150), (60, 150), (60, 224)), line((60, 224), (60, 98), (104, 98), (104, 224)),
              line((104, 224), (104, 166), (140, 166), (140, 224)), line((140, 224), (140, 122), (186, 122), (186, 224)),
              line((186, 224), (186, 154), (234, 154), (234, 224))]  # fmt: skip
    antenna = line((163, 122), (163, 100))
    floors = [line((60, y), (104, y)) for y in (120, 142, 164, 186)] + [line((186, y), (234, y)) for y in (176, 198)]
    windows = [rect(28, 162, 38, 174), rect(44, 162, 54, 174), rect(28, 190, 38, 202), rect(44, 190, 54, 202),
               rect(150, 134, 160, 148), rect(168, 134, 178, 148), rect(150, 162, 160, 176),
               rect(168, 162, 178, 176)]  # fmt: skip
    door = line((114, 224), (114, 204), (130, 204), (130, 224))
    cloud = _cloud(50, 52, 58, 26)
    plane = [np.vstack([line((114, 46), (182, 46)), arc(182, 52, 10, 6, -90, 90, points=10)[1:],
                        line((182, 58), (120, 58), (104, 46), (114, 46))[1:]]),
             line((108, 47), (98, 26), (110, 26), (124, 46)),
             line((138, 56), (124, 80), (136, 80), (160, 57)),
             line((146, 46), (138, 36), (148, 36), (160, 46)),
             line((109, 53), (100, 62), (108, 62), (118, 56)),
             line((128, 51), (172, 51)), line((182, 49), (188, 50))]  # fmt: skip
    return [ground, *towers, antenna, *floors, *windows, door, cloud], plane


def _pig():
    body = arc(118, 140, 62, 42, 25, 318, points=48)
    head = ring(184, 128, 28, start=120)
    snout = ring(212, 134, 9, 12, points=24, start=90)
    nostrils = [line((209, 130), (209, 136)), line((215, 130), (215, 136))]
    ear = line((171, 104), (164, 81), (187, 99))
    eye = ring(193, 120, 2.0, points=10)
    smile = arc(196, 144, 8, 4, 30, 140, points=8)

    def belly(x):
        return 140 + 42 * np.sqrt(1 - ((x - 118) / 62) ** 2) - 1

    legs = [line((x, belly(x)), (x, 204), (x + 12, 204), (x + 12, belly(x + 12))) for x in (74, 94, 130, 150)]
    mud = smooth((60, 206), (120, 208), (200, 205))
    t = np.linspace(0, 1, 80)
    spin = np.radians(60 + 600 * t)
    rr = 14 - 9 * t
    curl = np.column_stack([38 + rr * np.cos(spin), 112 + rr * np.sin(spin)])
    stem = smooth((57, 130), (51, 128), curl[0])
    tail = np.vstack([stem, curl[1:]])
    return [body, head, snout, *nostrils, ear, eye, smile, *legs, mud], [tail]


def _pizza():
    board = ring(128, 116, 104, start=90)
    handle = np.vstack([line((118, 219), (118, 242)), arc(128, 242, 10, 8, 180, 0, points=10)[1:],
                        line((138, 242), (138, 219))[1:]])  # fmt: skip
    crust = ring(128, 116, 90, start=30)
    sauce = ring(128, 116, 76, start=200)
    cuts = [line((128 + 88 * np.cos(a), 116 + 88 * np.sin(a)), (128 - 88 * np.cos(a), 116 - 88 * np.sin(a)))
            for a in np.radians([0, 60, 120])]  # fmt: skip
    pepperoni = [ring(128 + r * np.cos(a), 116 + r * np.sin(a), 12, start=a * 57 + 90)
                 for a, r in zip(np.radians([30, 90, 150, 210, 270, 330]), (50, 44, 52, 46, 50, 44))]  # fmt: skip
    return [board, handle, crust, sauce, *cuts], pepperoni


def _palm():
    sea = [np.column_stack([x, y + 2.5 * np.sin(x / 10 + ph)]) for x, y, ph in
           ((np.linspace(6, 250, 60), 208, 0.0), (np.linspace(20, 236, 54), 224, 1.3),
            (np.linspace(40, 216, 44), 240, 2.6))]  # fmt: skip
    island = smooth((54, 204), (90, 188), (128, 182), (170, 188), (206, 204))
    trunk = [smooth((118, 186), (122, 150), (134, 114), (150, 86)), smooth((136, 186), (138, 150), (148, 116),
             (160, 90))]  # fmt: skip
    marks = ((128, 172), (130, 156), (134, 140), (139, 124), (145, 108))
    rings_ = [arc(x, y, 9, 3, 0, 180, points=8) for x, y in marks]
    sun = ring(48, 52, 18, start=0)
    gull = np.vstack([smooth((186, 40), (192, 34), (199, 38))[:-1], smooth((199, 38), (205, 33), (212, 37))])
    crown = (155, 86)
    fronds = [leaf(crown, (98, 112), (-6, -20), 6.5), leaf(crown, (108, 62), (4, -14), 6),
              leaf(crown, (160, 36), (-9, -5), 5), leaf(crown, (206, 62), (-4, -16), 6),
              leaf(crown, (212, 112), (6, -20), 6.5)]  # fmt: skip
    return [*sea, island, *trunk, *rings_, sun, gull], fronds


def _bed_slippers():
    headboard = np.vstack([line((34, 222), (34, 96)), arc(40, 96, 6, 6, 180, 360, points=8)[1:],
                           line((46, 96), (46, 222))[1:]])  # fmt: skip
    footboard = np.vstack([line((210, 222), (210, 134)), arc(216, 134, 6, 6, 180, 360, points=8)[1:],
                           line((222, 134), (222, 222))[1:]])  # fmt: skip
    mattress = line((46, 140), (210, 140))
    frame = [line((46, 160), (210, 160)), line((46, 172), (210, 172))]
    pillow = smooth((50, 140), (52, 124), (72, 118), (94, 122), (100, 134), (96, 140), closed=False)
    blanket = smooth((102, 139), (120, 126), (160, 128), (196, 126), (208, 128), (209, 134))
    fold = smooth((102, 139), (100, 146), (104, 156))
    floor = line((8, 223), (248, 223))
    rug = line((60, 236), (196, 236))

    def slipper(x, y, s=1.0):
        return [smooth((x, y), (x + 2 * s, y - 9 * s), (x + 14 * s, y - 12 * s), (x + 30 * s, y - 9 * s),
                       (x + 40 * s, y - 3 * s), (x + 42 * s, y)),
                line((x - 1, y + 1), (x + 43 * s, y + 1)),
                smooth((x + 12 * s, y - 11 * s), (x + 16 * s, y - 4 * s), (x + 24 * s, y - 4 * s),
                       (x + 28 * s, y - 9 * s))]  # fmt: skip

    slippers = [*slipper(94, 220, 1.25), *slipper(144, 213, 1.15)]
    return [headboard, footboard, mattress, *frame, pillow, blanket, fold, floor, rug], slippers


def _woman_umbrella():
    head = ring(108, 92, 14, start=-90)
    hair = smooth((93, 98), (92, 82), (102, 74), (116, 75), (124, 84), (124, 100))
    dress = line((100, 110), (116, 110), (134, 176), (82, 176), (100, 110))
    arm_down = line((102, 118), (88, 150))
    arm_up = line((114, 118), (128, 132), (134, 116))
    legs = [line((99, 176), (99, 214), (92, 214)), line((115, 176), (115, 214), (122, 214))]
    puddle = ring(170, 220, 30, 5, start=180)
    ground = [line((8, 215), (140, 215)), line((200, 215), (248, 215))]
    drops = [line((x, y), (x - 3, y + 9)) for x, y in
             ((20, 40), (40, 90), (18, 130), (52, 160), (30, 196), (214, 40), (232, 92), (206, 120),
              (236, 150), (214, 176), (60, 22), (186, 16), (160, 110), (168, 150))]  # fmt: skip
    dome = arc(136, 72, 62, 38, 180, 360, points=40)
    scallops = [arc(74 + 15.5 * (2 * i + 1), 72, 15.5, 6, 180, 360, points=10) for i in range(4)]
    ribs = [smooth((136, 34), (112, 44), (105, 72)), smooth((136, 34), (160, 44), (167, 72))]
    shaft = np.vstack([line((136, 26), (136, 124)), arc(130, 124, 6, 6, 0, 180, points=8)[1:]])
    return [head, hair, dress, arm_down, arm_up, *legs, puddle, *ground, *drops], [dome, *scallops, *ribs, shaft]


def _barn_cow():
    walls = line((14, 222), (14, 130), (30, 96), (72, 76), (114, 96), (130, 130), (130, 222))
    eave = line((14, 130), (130, 130))
    door = [rect(46, 168, 98, 222), line((46, 168), (98, 222)), line((98, 168), (46, 222))]
    loft = [rect(60, 100, 84, 122), line((72, 100), (72, 122))]
    boards = [line((26, 140), (26, 212)), line((118, 140), (118, 212))]
    ground = line((6, 222), (250, 222))
    grass = [line((138, 222), (135, 212)), line((143, 222), (145, 210)), line((148, 222), (151, 213))]
    cloud = _cloud(196, 56, 60, 26)
    cow = [smooth((168, 158), (200, 154), (226, 158), (234, 174), (230, 194), (200, 197), (174, 195), (166, 178),
                  (168, 158), per=8),
           ring(158, 168, 11, 15, rot=15, start=-90),
           ring(153, 182, 9, 6, points=20, start=0),
           smooth((153, 155), (149, 148), (144, 146)), smooth((162, 155), (166, 148), (171, 147)),
           line((149, 160), (139, 158), (147, 165)),
           ring(154, 167, 1.6, points=8),
           *[line((x, 194), (x, 220), (x + 7, 220), (x + 7, 195)) for x in (174, 186, 212, 224)],
           smooth((234, 166), (242, 178), (242, 196)), line((239, 196), (242, 203), (245, 196)),
           smooth((194, 160), (204, 163), (212, 160), (214, 170), (206, 178), (198, 174), (190, 176), (188, 167),
                  (194, 160), per=8),
           arc(214, 197, 7, 5, 0, 180, points=10)]  # fmt: skip
    return [walls, eave, *door, *loft, *boards, ground, *grass, cloud], cow


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "techpen_sofa_armrests": ("techpen", "part", "the sofa needs two armrests, one at each end", 1001, _sofa),
    "techpen_hammer_head": ("techpen", "part", "draw the head of the hammer", 1002, _hammer),
    "techpen_balloon_basket": ("techpen", "part", "hang a basket under the hot air balloon", 1003, _balloon),
    "techpen_ladder_rungs": ("techpen", "part", "this ladder has no rungs yet, add them", 1004, _ladder),
    "techpen_desk_laptop": ("techpen", "new object", "put a laptop on the desk", 1005, _desk_laptop),
    "techpen_city_plane": ("techpen", "new object", "draw an airplane flying over the city", 1006, _city_plane),
    "sketchy_pig_tail": ("sketchy", "part", "give the pig a curly tail", 1101, _pig),
    "sketchy_pizza_pepperoni": ("sketchy", "part", "add six slices of pepperoni to the pizza", 1102, _pizza),
    "sketchy_palm_fronds": ("sketchy", "part", "my palm tree has no leaves - draw the fronds", 1103, _palm),
    "sketchy_bed_slippers": ("sketchy", "new object", "two slippers under the bed", 1104, _bed_slippers),
    "sketchy_woman_umbrella": ("sketchy", "new object", "she's out in the rain, give her an umbrella to hold", 1105,
                               _woman_umbrella),
    "sketchy_barn_cow": ("sketchy", "new object", "add a cow standing next to the barn", 1106, _barn_cow),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_seventh_practice_cases.py",
        ("seventh held-out", "seventh held-out"),
        "practice_cases_seventh",
    )


if __name__ == "__main__":
    main()

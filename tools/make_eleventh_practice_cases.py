"""Write an eleventh held-out practice set of line drawings in two new hands (computer mouse, oil pastel).

    python tools/make_eleventh_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_eleventh

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports, with the eighth set's ``_slow`` wander and ``_chain``), for
``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``mouse``     -- 2-unit pure black (#000000) lines drawn with a computer mouse in a paint program:
                   every stroke is a chain of short straight segments (the program joins the mouse
                   positions it samples, 3.5-7 units apart, fewer on a small shape), each sampled
                   point a little off the line (a random half-unit jitter over a slow drift of under
                   a unit) and snapped to the whole-unit pixel grid, so the line shows visible kinks;
                   sharp corners overshot by 1.5-3.5 units before the line turns back; circles and
                   other closed shapes come out slightly polygonal and not quite closed (mostly left
                   open by a 2.5-5 unit gap, sometimes running 2-4 units past the start off the
                   line); and now and then (one sampled point in forty) a tiny tremor jump of 1.5-2.5
                   units to one side and back;
* ``oilpastel`` -- 6-unit warm brown (#6b3b1f) lines at opacity 0.85 from a stick of oil pastel: a
                   waxy, broken line (a wander of about a unit and a half, the same whatever the
                   width, over a finer half-unit waver, and long strokes broken by short gaps where
                   the wax skips the paper: past the first 25-60 units, at every 35-80 units of line
                   a 6.5-9 unit lift about half the time, which the round ends of the thick line
                   narrow to a break of up to three units), sharp corners rounded off, closed shapes
                   going round a few units past their start, and rounded, a bit clumsy shapes.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (one standing on the drawing's ground, one held by a figure, one inside a
container, one placed by words such as "on the left", one in a count), drawn in the same hand where
the author would put it. The subjects are animals, the fairground, the kitchen, the garden and the
outdoors. The case ids (``eleventh_01`` ... ``eleventh_12``) are opaque, so that a reader of an
eval's listing does not learn the subjects from the folder names. The drawings were authored for
this held-out set by a helper who did not read the project's guide or shape-drawing code (src/),
its docs, its tests' expectations, nor any scores or eval results on the other practice sets, so
they carry the author's own idea of each part, not the program's; each was checked by eye from a
rendering of its partial and full drawing. Deterministic: a fixed seed per case; full.svg is
exactly the partial strokes followed by the held-out strokes.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from make_eighth_practice_cases import _chain, _slow  # noqa: E402
from make_style_practice_cases import (  # noqa: E402
    _arclen,
    _resample,
    _span,
    _unit,
    arc,
    is_closed,
    leaf,
    line,
    ring,
    smooth,
    write_set_from_argv,
)

HANDS = {
    "mouse": {"width": 2.0, "color": "#000000", "opacity": None, "step": 5.0},
    "oilpastel": {"width": 6.0, "color": "#6b3b1f", "opacity": 0.85, "step": 3.0},
}

HAND_WORDS = {
    "mouse": "computer mouse in a paint program (2-unit #000000 lines made of short straight segments with "
             "visible kinks, corners overshot a little, circles slightly polygonal and not quite closed, "
             "occasional tiny tremor jumps)",
    "oilpastel": "oil pastel (6-unit #6b3b1f lines at opacity 0.85, a waxy broken line that wanders a little and "
                 "skips in short gaps along long strokes, rounded, a bit clumsy shapes)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _normal(v: np.ndarray) -> np.ndarray:
    return np.array([-v[1], v[0]])


def _mouse_samples(piece: np.ndarray, rng, cap: float) -> np.ndarray:
    """The mouse positions a paint program records along one corner-free piece of a stroke."""
    q = _resample(piece, 1.0)
    s = _arclen(q)
    total = s[-1]
    if total < 1e-6:
        return q[:1]
    at = [0.0]
    while True:
        nxt = at[-1] + min(rng.uniform(3.5, 7.0), cap)
        if nxt >= total - 0.4 * cap:
            break
        at.append(nxt)
    at.append(total)
    at = np.asarray(at)
    return np.column_stack([np.interp(at, s, q[:, 0]), np.interp(at, s, q[:, 1])])


def _mouse(p: np.ndarray, rng) -> list[np.ndarray]:
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    closed = is_closed(p)
    total = _arclen(q)[-1]
    cap = max(1.5, total / 7.0)  # a small shape gets at least six or seven segments
    # sharp corners: the mouse runs on past them before turning back
    pieces, cur = [], [p[0]]
    for i in range(1, len(p) - 1):
        d_in, d_out = _unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])
        long_enough = min(np.linalg.norm(p[i] - p[i - 1]), np.linalg.norm(p[i + 1] - p[i])) > 3.0
        if long_enough and np.dot(d_in, d_out) < np.cos(np.radians(50)):
            tip = p[i] + d_in * rng.uniform(1.5, 3.5)
            cur.append(tip)
            pieces.append(np.asarray(cur))
            cur = [tip, p[i] + d_out * 0.6]
        else:
            cur.append(p[i])
    cur.append(p[-1])
    pieces.append(np.asarray(cur))
    if closed and total > 10.0:  # not quite closed
        last = _resample(pieces[-1], 1.0)
        if rng.random() < 0.7:
            miss = min(rng.uniform(2.5, 5.0), 0.2 * total)
            if _arclen(last)[-1] > miss + 1.0:
                pieces[-1] = _span(last, 0.0, _arclen(last)[-1] - miss)
        else:
            first = _resample(pieces[0], 1.0)
            more = _span(first, 0.0, min(rng.uniform(2.0, 4.0), _arclen(first)[-1]))[1:]
            side = _normal(_unit(first[min(3, len(first) - 1)] - first[0])) * rng.choice([-1.0, 1.0])
            more = more + np.linspace(0.4, 1.0, len(more))[:, None] * side * rng.uniform(1.0, 1.6)
            pieces[-1] = np.vstack([pieces[-1], more])
    pts = [pieces[0][:1]]
    for piece in pieces:
        pts.append(_mouse_samples(piece, rng, cap)[1:])
    m = np.vstack(pts)
    m = m + _slow(m, rng, 0.8, (40.0, 100.0)) + rng.normal(0.0, 0.45, m.shape)
    for i in range(1, len(m) - 1):  # a tiny tremor jump, one sampled point off to the side
        if rng.random() < 0.025:
            m[i] += _normal(_unit(m[i + 1] - m[i - 1])) * rng.choice([-1.0, 1.0]) * rng.uniform(1.5, 2.5)
    m = np.round(m)  # the paint program's pixel grid
    keep = np.concatenate([[True], np.any(np.diff(m, axis=0) != 0, axis=1)])
    m = m[keep]
    if len(m) < 2:
        m = np.vstack([m, m + (1.0, 0.0)])
    return [m]


def _round_off(q: np.ndarray, sigma: float, closed: bool) -> np.ndarray:
    """A Gaussian smoothing of a (1-unit spaced) path, which rounds its sharp corners."""
    k = int(3 * sigma)
    w = np.exp(-0.5 * (np.arange(-k, k + 1) / sigma) ** 2)
    w /= w.sum()
    if closed:
        body = q[:-1]
        if len(body) < 2 * k + 2:
            return q
        pad = np.vstack([body[-k:], body, body[:k]])
        out = np.column_stack([np.convolve(pad[:, i], w, mode="valid") for i in range(2)])
        return np.vstack([out, out[:1]])
    if len(q) < 2 * k + 2:
        return q
    pad = np.vstack([np.repeat(q[:1], k, 0), q, np.repeat(q[-1:], k, 0)])
    out = np.column_stack([np.convolve(pad[:, i], w, mode="valid") for i in range(2)])
    out[0], out[-1] = q[0], q[-1]
    return out


def _oilpastel(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["oilpastel"]["step"]
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    closed = is_closed(p)
    total = _arclen(q)[-1]
    q = _round_off(q, 2.0, closed)
    if closed and total > 20.0:  # goes round a little past the start
        q = np.vstack([q, _span(q, 0.0, rng.uniform(3.0, 7.0))[1:]])
    q = q + _slow(q, rng, 1.6, (30.0, 75.0)) + _slow(q, rng, 0.5, (7.0, 14.0))
    total = _arclen(q)[-1]
    spans, a = [], 0.0
    if total > 50.0:  # the wax skips: short lifts along a long stroke
        at = rng.uniform(25.0, 60.0)
        while at < total - 20.0:
            if rng.random() < 0.5:
                spans.append((a, at))
                a = at + rng.uniform(6.5, 9.0)
            at += rng.uniform(35.0, 80.0)
    spans.append((a, total))
    return [_resample(_span(q, s0, s1), step) for s0, s1 in spans if s1 - s0 > 1.0]


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "mouse":
        return _mouse(p, rng)
    return _oilpastel(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _place(strokes, origin, angle=0.0, scale=1.0, flip=False) -> list[np.ndarray]:
    """Strokes drawn in a local frame put on the page at ``origin``, turned by ``angle`` degrees
    (y down) and scaled; ``flip`` mirrors the local x first."""
    c, s = np.cos(np.radians(angle)), np.sin(np.radians(angle))
    out = []
    for p in strokes:
        p = np.asarray(p, float) * scale
        if flip:
            p = p * (-1.0, 1.0)
        out.append(np.asarray(origin, float) + np.column_stack([c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1]]))
    return out


def _tuft(x, y, h=8.0) -> np.ndarray:
    return line((x - 4, y), (x - 2, y - h), (x, y), (x + 2, y - h * 1.1), (x + 4, y))


def _pad(cx, cy, rx, ry, notch=300.0, cut=28.0) -> np.ndarray:
    """A lily pad: an ellipse with a wedge cut out of it to its centre at angle ``notch``."""
    rim = arc(cx, cy, rx, ry, notch + cut / 2, notch + 360 - cut / 2, points=40)
    return np.vstack([rim, [(cx, cy)], rim[:1]])


# ---------------------------------------------------------------- the twelve cases


def _ferris_wheel():
    cx, cy, r = 128.0, 108.0, 82.0
    ground = line((6, 236), (250, 236))
    rim = ring(cx, cy, r, points=44)
    hub = ring(cx, cy, 6, points=12)
    axle = ring(cx, cy, 1.5, points=6)
    legs = [line((cx - 3, cy + 5), (62, 236)), line((cx + 3, cy + 5), (194, 236))]
    brace = line((75, 212), (181, 212))
    cabins = []
    for a in np.radians(np.arange(22.5, 360, 45)):
        x, y = cx + r * np.cos(a), cy + r * np.sin(a)
        cabins.append(line((x, y), (x, y + 4)))
        cabins.append(line((x - 8, y + 4), (x + 8, y + 4), (x + 6, y + 15), (x - 6, y + 15), (x - 8, y + 4)))
    booth = [line((206, 236), (206, 200), (242, 200), (242, 236)), line((200, 201), (224, 184), (248, 201)),
             line((214, 208), (234, 208), (234, 222), (214, 222), (214, 208))]  # fmt: skip
    cloud = smooth((14, 44), (16, 34), (26, 30), (32, 22), (44, 22), (50, 30), (58, 32), (60, 42), (52, 46),
                   (20, 47), (14, 44), per=6)  # fmt: skip
    kept = [ground, rim, hub, axle, *legs, brace, *cabins, *booth, cloud]
    spokes = []
    for a in np.radians(np.arange(0, 360, 45)):
        d = np.array([np.cos(a), np.sin(a)])
        spokes.append(line((cx, cy) + d * 6.5, (cx, cy) + d * (r - 0.5)))
    return kept, spokes


def _penguin_igloo():
    ground = smooth((6, 206), (60, 203), (130, 206), (190, 203), (250, 205))
    cx, cy, rx, ry = 84.0, 205.0, 78.0, 84.0
    dome = arc(cx, cy, rx, ry, 180, 360, points=44)
    door = [arc(cx, cy, 28, 38, 180, 360, points=18), arc(cx, cy, 15, 24, 180, 360, points=12)]

    def half_width(y):
        return rx * np.sqrt(max(0.0, 1 - ((cy - y) / ry) ** 2))

    levels = (205.0, 182.0, 159.0, 138.0)
    rows = []
    for y in levels[1:]:
        w = half_width(y) - 2
        if y > 169:  # broken by the doorway
            g = 28 * np.sqrt(1 - ((cy - y) / 38) ** 2) + 5
            rows.append(smooth((cx - w, y), (cx - (w + g) / 2, y + 2), (cx - g, y + 1)))
            rows.append(smooth((cx + g, y + 1), (cx + (w + g) / 2, y + 2), (cx + w, y)))
        else:
            rows.append(smooth((cx - w, y), (cx, y + 4), (cx + w, y)))
    joints = []
    for (y0, y1), fs in zip(zip(levels[:-1], levels[1:]), ((-0.7, 0.7), (-0.55, 0.0, 0.55), (-0.3, 0.3))):
        w = half_width((y0 + y1) / 2)
        for f in fs:
            joints.append(line((cx + f * w, y0 - 3), (cx + f * w * 1.02, y1 + 4)))
    flakes = [ring(x, y, 1.2, points=6) for x, y in ((24, 40), (70, 66), (130, 30), (186, 52), (232, 28),
                                                      (214, 96), (160, 100), (30, 104))]  # fmt: skip
    kept = [ground, dome, *door, *rows, *joints, *flakes]
    body = smooth((0, -62), (15, -57), (21, -36), (21, -12), (12, -2), (0, 0), (-12, -2), (-21, -12), (-21, -36),
                  (-15, -57), closed=True, per=8)  # fmt: skip
    white = smooth((0, -47), (6, -53), (13, -49), (14, -36), (13, -20), (8, -7), (0, -5), (-8, -7), (-13, -20),
                   (-14, -36), (-13, -49), (-6, -53), closed=True, per=8)  # fmt: skip
    eyes = [ring(-6, -44, 1.2, points=8), ring(6, -44, 1.2, points=8)]
    beak = line((-4.5, -39), (4.5, -39), (0, -31), (-4.5, -39))
    flippers = [leaf((-19, -42), (-30, -18), (-3, 0), 4.5), leaf((19, -42), (30, -18), (3, 0), 4.5)]
    feet = [ring(-8, 0, 8, 3, points=12), ring(9, 0, 8, 3, points=12)]
    penguin = _place([body, white, *eyes, beak, *flippers, *feet], (208, 203), scale=1.4)
    return kept, penguin


def _fisherman():
    water = smooth(*[(x, 192 + (2 if k % 2 else -2)) for k, x in enumerate(range(118, 252, 12))], per=6)
    under = smooth(*[(x, 192 + (2 if k % 2 else -2)) for k, x in enumerate(range(6, 118, 12))], per=6)
    ripples = [line((140, 210), (160, 210)), line((184, 220), (210, 220)), line((56, 224), (80, 224)),
               line((150, 236), (170, 236)), line((214, 204), (236, 204))]  # fmt: skip
    dock = [line((6, 158), (118, 158), (118, 168), (6, 168)), line((30, 168), (30, 212)),
            line((104, 168), (104, 212)), *[line((x, 158), (x, 168)) for x in (26, 48, 70, 92)]]  # fmt: skip
    head = ring(104, 86, 14, points=28)
    hat = [line((86, 79), (122, 77)), line((92, 78), (95, 63), (114, 62), (117, 77))]
    eye = ring(111, 86, 1.2, points=6)
    mouth = line((109, 93), (115, 93))
    body = line((104, 100), (100, 155))
    legs = [line((100, 155), (122, 156), (124, 184), (133, 184)), line((101, 157), (117, 159), (115, 187), (124, 188))]
    arms = [line((103, 112), (114, 132), (128, 128)), line((103, 112), (118, 124), (130, 124))]
    bucket = [line((52, 136), (74, 136), (71, 158), (55, 158), (52, 136)), arc(63, 136, 11, 9, 180, 360, points=12)]
    sun = ring(34, 34, 13, points=28)
    kept = [water, under, *ripples, *dock, head, *hat, eye, mouth, body, *legs, *arms, *bucket, sun]
    rod = line((116, 140), (226, 40))
    reel = ring(121, 140, 3.5, points=10)
    fishing_line = smooth((226, 40), (230, 100), (233, 150), (234, 186))
    bobber = ring(234, 189.5, 3.5, points=10)
    return kept, [rod, reel, fishing_line, bobber]


def _flamingo():
    water = smooth((6, 222), (60, 220), (120, 223), (180, 220), (250, 222))
    ripples = [smooth((24, 234), (40, 232), (56, 234)), smooth((150, 240), (170, 238), (192, 240)),
               smooth((80, 244), (96, 242), (110, 244))]  # fmt: skip
    reeds = [smooth((214, 222), (216, 170), (212, 120)), smooth((230, 222), (228, 160), (236, 112)),
             leaf((216, 200), (196, 150), (-4, 0), 5)]  # fmt: skip
    body = smooth((74, 88), (96, 80), (124, 78), (146, 86), (152, 100), (140, 114), (116, 120), (94, 114),
                  closed=True, per=8)  # fmt: skip
    wing = smooth((96, 94), (116, 90), (136, 98), (124, 106))
    neck = smooth((146, 88), (156, 74), (150, 60), (138, 50), (138, 38), (146, 28))
    head = ring(152, 28, 9, 8, points=20)
    beak = smooth((160, 24), (170, 28), (176, 40), (170, 43), (164, 34), (159, 32), closed=True, per=6)
    eye = ring(153, 25, 1.0, points=6)
    sun = ring(38, 40, 16, points=30)
    kept = [water, *ripples, *reeds, body, wing, neck, head, beak, eye, sun]
    legs = [smooth((110, 118), (112, 142), (113, 164), (109, 172), (110, 196), (111, 221)),
            smooth((124, 117), (128, 140), (131, 162), (127, 170), (128, 196), (129, 221))]  # fmt: skip
    return kept, legs


def _frying_pan():
    rim = ring(100, 132, 74, 40, points=44)
    inner = ring(100, 134, 66, 33, points=40)
    wall = _chain(line((26, 132), (30, 142)), arc(100, 142, 70, 38, 180, 0, points=30), line((170, 142), (174, 132)))
    white = smooth((70, 130), (74, 118), (90, 114), (108, 118), (120, 126), (124, 140), (112, 150), (92, 152),
                   (76, 146), closed=True, per=8)  # fmt: skip
    yolk = ring(98, 132, 10, 9, points=18)
    shine = arc(98, 132, 6, 5, 200, 260, points=5)
    steam = [smooth((70, 86), (66, 76), (72, 66), (68, 56)), smooth((100, 82), (96, 72), (102, 62), (98, 50)),
             smooth((130, 86), (126, 76), (132, 66), (128, 56))]  # fmt: skip
    stove = line((14, 206), (242, 206))
    flames = [line((x - 6, 203), (x, 188), (x + 6, 203)) for x in (62, 84, 106, 128, 150)]
    kept = [rim, inner, wall, white, yolk, shine, *steam, stove, *flames]
    handle = _chain(line((170, 124), (236, 110)), smooth((236, 110), (244, 112), (246, 120), (240, 126)),
                    line((240, 126), (172, 140)))  # fmt: skip
    hole = ring(234, 118, 3, points=10)
    return kept, [handle, hole]


def _chick_egg():
    shell = line((86, 150), (95, 136), (105, 150), (116, 134), (128, 150), (140, 134), (151, 150), (162, 136),
                 (170, 150))  # fmt: skip
    sides = [smooth((86, 150), (86, 168), (92, 190)), smooth((170, 150), (170, 168), (164, 190))]
    nest_rim = smooth((34, 184), (80, 194), (128, 198), (176, 194), (222, 184))
    nest = smooth((34, 184), (46, 208), (88, 224), (128, 228), (168, 224), (210, 208), (222, 184))
    straw = [line((58, 200), (76, 212)), line((96, 206), (112, 216)), line((140, 214), (158, 206)),
             line((176, 212), (194, 200)), line((26, 178), (44, 190)), line((228, 178), (212, 190))]  # fmt: skip
    cap = smooth((186, 182), (190, 164), (204, 156), (220, 160), (228, 174), (222, 178), (216, 172), (210, 180),
                 (202, 174), (194, 182), (186, 182), per=6)  # fmt: skip
    kept = [shell, *sides, nest_rim, nest, *straw, cap]
    body = arc(128, 126, 31, 38, 162, 378, points=30)
    eyes = [ring(117, 112, 1.8, points=8), ring(139, 112, 1.8, points=8)]
    beak = line((122, 121), (128, 117), (134, 121), (128, 128), (122, 121))
    wings = [leaf((99, 134), (84, 118), (-2, 2), 5), leaf((157, 134), (172, 118), (2, 2), 5)]
    tuft = [smooth((126, 89), (122, 80), (118, 76)), smooth((129, 88), (130, 78), (134, 74))]
    return kept, [body, *eyes, beak, *wings, *tuft]


def _dragonfly():
    eyes = [ring(119, 58, 9, points=18), ring(137, 58, 9, points=18)]
    thorax = ring(128, 82, 10, 14, points=22)
    abdomen = smooth((124, 96), (124.5, 130), (125, 172), (128, 186), (131, 172), (131.5, 130), (132, 96), per=8)
    ticks = [line((124.5, y), (131.5, y)) for y in range(107, 178, 11)]
    legs = [line((120, 84), (110, 90), (106, 98)), line((121, 90), (113, 100), (112, 108)),
            line((136, 84), (146, 90), (150, 98)), line((135, 90), (143, 100), (144, 108))]  # fmt: skip
    water = line((6, 214), (250, 214))
    ripples = [line((140, 226), (172, 226)), line((70, 236), (104, 236)), line((186, 242), (214, 242))]
    cattails = [line((24, 246), (28, 128)), ring(27, 156, 6, 15, points=18), line((44, 246), (46, 150)),
                ring(46, 174, 5.5, 13, points=18), line((232, 246), (228, 134)), ring(229, 162, 6, 15, points=18),
                smooth((14, 246), (10, 200), (2, 170)), smooth((242, 246), (246, 204), (254, 180)),
                smooth((36, 246), (32, 214), (38, 190))]  # fmt: skip
    kept = [*eyes, thorax, abdomen, *ticks, *legs, water, *ripples, *cattails]
    wings = []
    for s in (1.0, -1.0):
        for base, tip, bend, w in (((137, 76), (218, 56), (0, -5), 13.0), ((137, 90), (212, 114), (0, 5), 12.0)):
            b = (128 + s * (base[0] - 128), base[1])
            t = (128 + s * (tip[0] - 128), tip[1])
            wings.append(leaf(b, t, bend, w))
            mid = (np.asarray(b) + np.asarray(t)) / 2 + np.asarray(bend) * 1.0
            wings.append(smooth(b, mid, np.asarray(t) + (np.asarray(b) - t) * 0.1))
    return kept, wings


def _squirrel_stump():
    ground = smooth((6, 212), (80, 211), (160, 213), (250, 211))
    stump = [ring(56, 138, 38, 15, points=30), ring(56, 138, 20, 7, points=20),
             smooth((18, 138), (20, 176), (18, 204), (8, 212)), smooth((94, 138), (92, 176), (96, 204), (106, 212)),
             smooth((8, 212), (32, 204), (54, 212), (80, 204), (106, 212)),
             line((38, 162), (40, 196)), line((74, 160), (72, 192))]  # fmt: skip
    body = smooth((146, 130), (166, 128), (182, 146), (190, 172), (184, 198), (164, 210), (140, 206), (130, 184),
                  (134, 152), closed=True, per=8)  # fmt: skip
    haunch = smooth((158, 170), (178, 176), (186, 194), (174, 208))
    foot = smooth((162, 210), (144, 212), (128, 212))
    head = ring(146, 110, 22, 19, points=30)
    ear = leaf((154, 94), (162, 70), (2, 0), 5.5)
    eye = ring(139, 105, 1.6, points=8)
    nose = ring(125, 114, 1.8, points=8)
    arm = smooth((142, 146), (130, 154), (122, 156))
    acorn = [ring(116, 170, 8, 9, points=18), smooth((105, 164), (108, 156), (116, 153), (124, 156), (127, 164),
                                                     (105, 164), per=5), line((116, 153), (117, 146))]  # fmt: skip
    kept = [ground, *stump, body, haunch, foot, head, ear, eye, nose, arm, *acorn]
    tail = smooth((186, 200), (214, 194), (236, 170), (242, 138), (232, 106), (214, 84), (194, 78), (180, 86),
                  (186, 100), (202, 108), (212, 132), (208, 160), (196, 178), (188, 188), per=8)  # fmt: skip
    fur = [smooth((222, 122), (226, 146), (220, 168)), smooth((200, 92), (214, 98), (222, 112))]
    return kept, [tail, *fur]


def _frog_pads():
    shore = smooth((6, 84), (70, 80), (140, 83), (200, 79), (250, 82))
    reeds = [smooth((30, 84), (28, 60), (34, 40)), smooth((40, 84), (42, 64), (38, 48)),
             smooth((212, 80), (210, 56), (216, 38)), smooth((222, 80), (224, 62), (220, 50))]  # fmt: skip
    pads = [_pad(64, 194, 56, 17, notch=290), _pad(136, 134, 28, 9, notch=250), _pad(196, 176, 38, 12, notch=300)]
    petals = [leaf((194, 174), (182, 146), (-3, 0), 7), leaf((198, 174), (198, 140), (0, 0), 7),
              leaf((202, 174), (214, 146), (3, 0), 7)]  # fmt: skip
    ripples = [arc(64, 194, 66, 23, 20, 160, points=18), arc(136, 134, 36, 13, 20, 160, points=12),
               line((100, 104), (130, 104)), line((160, 112), (184, 112)), line((20, 130), (50, 130)),
               line((216, 126), (240, 126)), line((120, 226), (150, 226))]  # fmt: skip
    kept = [shore, *reeds, *pads, *petals, *ripples]
    body = smooth((-18, -4), (-21, -18), (-15, -30), (0, -33), (15, -30), (21, -18), (18, -4), (0, 0), closed=True)
    eyes = [ring(-10, -33, 6, points=14), ring(10, -33, 6, points=14), ring(-10, -34, 1.6, points=6),
            ring(10, -34, 1.6, points=6)]  # fmt: skip
    mouth = arc(0, -22, 10, 4, 20, 160, points=10)
    front = [line((-7, -10), (-9, 0), (-13, 1)), line((-9, 0), (-6, 2)), line((7, -10), (9, 0), (13, 1)),
             line((9, 0), (6, 2))]  # fmt: skip
    back = [smooth((-19, -12), (-29, -14), (-33, -5), (-26, 0)), line((-26, 0), (-36, 1)),
            smooth((19, -12), (29, -14), (33, -5), (26, 0)), line((26, 0), (36, 1))]  # fmt: skip
    frog = _place([body, *eyes, mouth, *front, *back], (62, 192), scale=1.35)
    return kept, frog


def _birdhouse():
    ground = smooth((6, 232), (80, 230), (160, 233), (250, 231))
    tufts = [_tuft(30, 232, 9), _tuft(104, 231, 8), _tuft(176, 232, 9), _tuft(230, 231, 8)]
    front = line((96, 176), (96, 106), (128, 78), (160, 106), (160, 176), (96, 176))
    hole = ring(128, 124, 12, points=24)
    perch = [ring(128, 150, 3, points=8)]
    pole = [line((121, 176), (121, 231)), line((135, 176), (135, 231))]
    birds = [smooth((196, 48), (204, 40), (212, 48), (220, 40), (228, 48)),
             smooth((222, 78), (228, 72), (234, 78), (240, 72), (246, 78))]  # fmt: skip
    sun = ring(38, 40, 15, points=28)
    flower = [line((206, 231), (206, 198)), ring(206, 190, 6, points=14), leaf((206, 216), (220, 208), (0, -3), 4)]
    kept = [ground, *tufts, front, hole, *perch, *pole, *birds, sun, *flower]
    roof = line((72, 114), (128, 58), (184, 114), (176, 122), (128, 76), (80, 122), (72, 114))
    return kept, [roof]


def _birdcage():
    cx, cy, rx, ry = 128.0, 104.0, 50.0, 54.0
    dome = arc(cx, cy, rx, ry, 180, 360, points=36)
    band = ring(cx, cy, rx, 6, points=36)
    loop = ring(cx, cy - ry - 6, 6, points=14)
    chain = line((cx, cy - ry - 12), (cx, 14))
    base_top = ring(cx, 194, 54, 8, points=36)
    tray = _chain(line((74, 194), (78, 208)), arc(cx, 208, 50, 7, 180, 0, points=24), line((178, 208), (182, 194)))
    table = line((14, 222), (242, 222))
    perch = [line((98, 160), (158, 160)), ring(98, 160, 2, points=6), ring(158, 160, 2, points=6)]
    bird = [ring(124, 145, 15, 10, rot=-20, points=24), ring(139, 130, 8, points=18),
            line((146, 127), (153, 130), (146, 133)), ring(141, 128, 1.2, points=6),
            line((112, 149), (98, 170), (106, 170), (117, 153)), arc(124, 144, 9, 5, -10, 150, points=10),
            line((122, 154), (122, 160)), line((129, 153), (129, 160))]  # fmt: skip
    cup = line((146, 186), (162, 186), (160, 194), (148, 194), (146, 186))
    kept = [dome, band, loop, chain, base_top, tray, table, *perch, *bird, cup]
    bars = []
    for phi in np.radians(np.linspace(-90, 90, 9)):
        dx = rx * np.sin(phi)
        bottom = 194 + 8 * np.sqrt(max(0.0, 1 - (dx / 54) ** 2))
        if abs(np.sin(phi)) > 0.99:
            bars.append(line((cx + dx, bottom), (cx + dx, cy)))
            continue
        t = np.radians(np.linspace(0, 90, 12))
        top = np.column_stack([cx + dx * np.cos(t), cy - ry * np.sin(t)])
        bars.append(np.vstack([[(cx + dx, bottom)], top]))
    return kept, bars


def _washing_line():
    ground = smooth((6, 228), (80, 226), (160, 229), (250, 227))
    tufts = [_tuft(60, 228, 9), _tuft(140, 227, 8), _tuft(196, 228, 9)]
    poles = [line((20, 227), (20, 58)), line((6, 66), (34, 66)), line((240, 227), (240, 58)),
             line((226, 66), (254, 66))]  # fmt: skip

    def sag(x):
        return 66 + 22 * (1 - ((x - 130) / 102) ** 2)

    xs = np.linspace(28, 232, 44)
    rope = np.column_stack([xs, [sag(x) for x in xs]])
    shirt = line((-20, 0), (-8, 0), (0, 7), (8, 0), (20, 0), (36, 14), (30, 25), (20, 19), (20, 58), (-20, 58),
                 (-20, 19), (-30, 25), (-36, 14), (-20, 0))  # fmt: skip
    pegs = [line((-13, -7), (-13, 6)), line((13, -7), (13, 6))]
    slope = np.degrees(np.arctan(-44 * (72 - 130) / 102**2))
    tee = _place([shirt, *pegs], (72, sag(72) + 1), angle=slope)
    sun = ring(196, 30, 13, points=26)
    kept = [ground, *tufts, *poles, rope, *tee, sun]
    socks = []
    for x in (132, 170, 208):
        y = sag(x)
        sock = smooth((-9, 0), (-9, 40), (-6, 50), (2, 55), (13, 55), (19, 50), (18, 43), (12, 39), (9, 34), (9, 0),
                      (-9, 0), per=6)  # fmt: skip
        cuff = line((-9, 15), (9, 15))
        peg = line((0, -7), (0, 6))
        socks += _place([sock, cuff, peg], (x, y + 1))
    return kept, socks


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "eleventh_01": ("mouse", "part", "the ferris wheel is missing its spokes, can you fill them in?", 1601,
                    _ferris_wheel),
    "eleventh_02": ("oilpastel", "new object", "pls add a penguin standing on the ice next to the igloo", 1701,
                    _penguin_igloo),
    "eleventh_03": ("mouse", "new object", "he's fishing without a rod?? give him one", 1602, _fisherman),
    "eleventh_04": ("oilpastel", "part", "my flamingo is just hovering there, it needs both its legs", 1702,
                    _flamingo),
    "eleventh_05": ("mouse", "part", "frying pan with no handle, how would you even pick that up", 1603,
                    _frying_pan),
    "eleventh_06": ("oilpastel", "new object", "a baby chick sitting inside the cracked egg", 1703, _chick_egg),
    "eleventh_07": ("mouse", "part", "draw the dragonfly's 4 wings", 1604, _dragonfly),
    "eleventh_08": ("oilpastel", "part", "the squirrel by the stump needs its big bushy tail", 1704,
                    _squirrel_stump),
    "eleventh_09": ("mouse", "new object", "could you put a frog sitting on the lily pad on the left?", 1605,
                    _frog_pads),
    "eleventh_10": ("oilpastel", "part", "roof for the birdhouse?", 1705, _birdhouse),
    "eleventh_11": ("mouse", "part", "the bird cage doesn't have any bars yet", 1606, _birdcage),
    "eleventh_12": ("oilpastel", "new object", "hang three socks on the washing line", 1706, _washing_line),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_eleventh_practice_cases.py",
        ("eleventh held-out", "eleventh held-out"),
        "practice_cases_eleventh",
    )


if __name__ == "__main__":
    main()

"""Write a fifteenth held-out practice set of line drawings in two new hands (graphite stick, biro doodle).

    python tools/make_fifteenth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_fifteenth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports, with the eighth set's ``_slow`` wander and ``_chain``, and
the fourteenth set's ``_rrect``), for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``graphite`` -- 3-unit soft grey (#5f6368) lines at opacity 0.75 from a stick of soft graphite held
                  a little on its side: a slow wander of about four fifths of a unit with a fine
                  grain of jitter (a fifth of a unit at every point, 1.5 units apart) on top, sharp
                  corners softened (a small rounded chord from 1-2 units before the corner, at most a
                  quarter of the shorter side), closed shapes going 2-5 units on past their start,
                  and a grainy, broken edge: along every stroke over 18 units, at every 12-28 units
                  about half the time, a short fleck (3-7 units) where the side of the stick caught
                  the tooth of the paper, laid 0.9-1.4 units to one side of the line (which the
                  translucent line shows as a darker, ragged bulge in its edge); the broad stick keeps
                  the drawings simple, with few small details;
* ``biro``     -- 0.8-unit blue (#1d3fc4) lines at opacity 0.9 from a cheap ballpoint in a quick
                  doodle, loopy and continuous: the pen rarely lifts, so strokes a doodler would
                  draw in one go (a row of windows, both boots, an arm and its dots) are put down as
                  one path, each piece joined to the next by a dragged link that runs on 2.5 units
                  past the end and bows out by a sixth of the gap on its way to the next start (the
                  pen lifts after all where the next start is over 20 units away); at a
                  sharp corner (a turn over 75 degrees between legs over 6 units) the pen does not
                  stop but curls round a small loop (of radius 1.3-2.2 units) outside the corner;
                  closed shapes go round again for 15-30% of their length (at most 40 units),
                  drifting 0.6-1.4 units off the first lap; dots are tiny two-turn scribbles; and
                  every line wanders by half a unit with a fine tremor of an eighth of a unit.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (one standing on the drawing's ground next to something, one held by a figure, one
inside a drawn thing, one placed by "under", one in a count), drawn in the same hand where the
author would put it. The subjects are a camel (its two humps), a starfish (its two missing arms), a
petrol pump (a motorbike parked beside it), a garden spade (its blade), a bear sitting by a beehive
(the bear's ears), a knight (a sword in his raised hand), a cooker (a loaf of bread in its oven), a
hot dog (the sausage and mustard in its bun), a church (the steeple on its tower), a wall coat rack
(a pair of wellies under it), a field (three sheep) and an excavator (its arm and bucket). The case
ids (``fifteenth_01`` ... ``fifteenth_12``) are opaque, so that a reader of an eval's listing does
not learn the subjects from the folder names. The drawings were authored for this held-out set by a
helper who did not read the project's guide or shape-drawing code (src/), its docs, its tests'
expectations, nor any scores or eval results on the other practice sets, so they carry the author's
own idea of each part, not the program's; each was checked by eye from a rendering of its partial
and full drawing.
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
from make_fourteenth_practice_cases import _rrect  # noqa: E402
from make_style_practice_cases import (  # noqa: E402
    _arclen,
    _normals,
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
    "graphite": {"width": 3.0, "color": "#5f6368", "opacity": 0.75, "step": 1.5},
    "biro": {"width": 0.8, "color": "#1d3fc4", "opacity": 0.9, "step": 1.0},
}

HAND_WORDS = {
    "graphite": "soft graphite stick (3-unit grey #5f6368 lines at opacity 0.75: a slow wander with a fine grain, "
                "corners softened, closed shapes running on past their start, a grainy broken edge of short flecks "
                "laid just beside the line, simple shapes)",
    "biro": "biro doodle (0.8-unit blue #1d3fc4 lines at opacity 0.9, quick, loopy and continuous: the pen rarely "
            "lifts, so neighbouring pieces are joined by dragged links, sharp corners turned in small loops, closed "
            "shapes going round again for part of a lap, dots as tiny scribbles)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _soften(p: np.ndarray, rng) -> np.ndarray:
    """A soft stick at a sharp corner: a small rounded chord from 1-2 units before it to as far after."""
    out = [p[0]]
    for i in range(1, len(p) - 1):
        d_in, d_out = _unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])
        short = min(np.linalg.norm(p[i] - p[i - 1]), np.linalg.norm(p[i + 1] - p[i]))
        if short > 4.0 and np.dot(d_in, d_out) < np.cos(np.radians(40)):
            c = min(rng.uniform(1.0, 2.0), short / 4.0)
            a, b = p[i] - d_in * c, p[i] + d_out * c
            t = np.linspace(0.0, 1.0, 5)[:, None]
            out.extend((1 - t) ** 2 * a + 2 * (1 - t) * t * p[i] + t**2 * b)
        else:
            out.append(p[i])
    out.append(p[-1])
    return np.asarray(out)


def _graphite(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["graphite"]["step"]
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    total = _arclen(q)[-1]
    if total < 3.0:  # a touch of the stick
        return [q[[0, -1]] + rng.normal(0.0, 0.2, (2, 2))]
    closed = is_closed(p)
    q = _resample(_soften(p, rng), 1.0)
    if closed and total > 12.0:  # goes on round past the start
        q = np.vstack([q, _span(q, 0.0, rng.uniform(2.0, 5.0))[1:]])
    q = q + _slow(q, rng, 0.8, (35.0, 80.0))
    out = [_resample(q, step)]
    if total > 18.0:  # the side of the stick catching the tooth of the paper
        n = _normals(q)
        s_all = _arclen(q)
        s = rng.uniform(4.0, 12.0)
        while s < s_all[-1] - 4.0:
            if rng.random() < 0.5:
                s1 = min(s + rng.uniform(3.0, 7.0), s_all[-1])
                piece = _span(q, s, s1)
                k = int(np.searchsorted(s_all, (s + s1) / 2))
                side = rng.choice([-1.0, 1.0]) * rng.uniform(0.9, 1.4)
                out.append(_resample(piece + n[min(k, len(n) - 1)] * side, step))
            s += rng.uniform(12.0, 28.0)
    return [o + rng.normal(0.0, 0.2, o.shape) for o in out]


def _scribble(c: np.ndarray, rng) -> np.ndarray:
    """A biro dot: a tiny two-turn scribble round the spot."""
    t = np.linspace(0.0, 4 * np.pi, 25)
    r = np.linspace(1.7, 0.6, len(t)) * rng.uniform(0.85, 1.15)
    a = t + rng.uniform(0, 2 * np.pi)
    return np.column_stack([c[0] + r * np.cos(a), c[1] + 0.85 * r * np.sin(a)])


def _loop_corners(p: np.ndarray, rng) -> np.ndarray:
    """At a sharp corner the biro curls round a small loop outside it instead of stopping."""
    out = [p[0]]
    for i in range(1, len(p) - 1):
        c = p[i]
        d_in, d_out = _unit(c - p[i - 1]), _unit(p[i + 1] - c)
        short = min(np.linalg.norm(c - p[i - 1]), np.linalg.norm(p[i + 1] - c))
        if short > 6.0 and np.dot(d_in, d_out) < np.cos(np.radians(75)):
            r = rng.uniform(1.3, 2.2)
            o = _unit(d_in - d_out)
            loop = smooth(c - d_in * 3.0, c, c + d_in * 1.4 * r, c + o * 2.0 * r, c - d_out * 1.4 * r, c,
                          c + d_out * 3.0, per=5)  # fmt: skip
            out.extend(loop[5:-5])
        else:
            out.append(c)
    out.append(p[-1])
    return np.asarray(out)


def _biro_piece(p: np.ndarray, rng) -> np.ndarray:
    q = _resample(p, 1.0)
    total = _arclen(q)[-1]
    if total < 5.0:
        return _scribble(q.mean(axis=0), rng)
    closed = is_closed(p)
    q = _resample(_loop_corners(p, rng), 1.0)
    if closed and total > 12.0:  # round again for part of a lap
        more = _span(q, 0.0, min(40.0, total * rng.uniform(0.15, 0.3)))[1:]
        if len(more) > 1:
            fade = np.linspace(0.0, 1.0, len(more))[:, None]
            more = more + _normals(more) * fade * rng.choice([-1.0, 1.0]) * rng.uniform(0.6, 1.4)
            q = np.vstack([q, more])
    return q


def _link(a: np.ndarray, b: np.ndarray, rng) -> np.ndarray:
    """The dragged line from the end of one piece (its last two points ``a``) to the start of the
    next (its first two points ``b``): run on 2.5 units, bowed out by a sixth of the gap."""
    end, start = a[-1], b[0]
    gap = np.linalg.norm(start - end)
    if gap < 2.0:
        return line(end, start)
    d0, d1 = _unit(a[-1] - a[-2]), _unit(b[1] - b[0])
    mid = (end + start) / 2
    n = _unit(np.array([-(start - end)[1], (start - end)[0]]))
    bow = rng.choice([-1.0, 1.0]) * gap / 6.0
    return smooth(end, end + d0 * 2.5, mid + n * bow, start - d1 * 2.5, start, per=max(4, int(gap / 3)))


def _biro(stroke, rng) -> list[np.ndarray]:
    pieces = stroke["run"] if isinstance(stroke, dict) else [stroke]
    drawn = [_biro_piece(np.asarray(p, dtype=float), rng) for p in pieces]
    paths = [drawn[0]]
    for nxt in drawn[1:]:
        q = paths[-1]
        if np.linalg.norm(nxt[0] - q[-1]) > 20.0:  # too far to drag: the pen lifts after all
            paths.append(nxt)
        else:
            paths[-1] = np.vstack([q, _link(q[-2:], nxt[:2], rng)[1:-1], nxt])
    out = []
    for q in paths:
        q = _resample(q, 1.0)
        q = q + _slow(q, rng, 0.5, (30.0, 70.0)) + _slow(q, rng, 0.12, (4.0, 9.0))
        out.append(_resample(q, HANDS["biro"]["step"]))
    return out


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke (for the biro, or one run of strokes drawn without lifting) -> the
    polyline(s) this hand puts on paper."""
    if hand == "graphite":
        return _graphite(np.asarray(stroke, dtype=float), rng)
    return _biro(stroke, rng)


# ---------------------------------------------------------------- helpers for the drawings


def run(*strokes) -> dict:
    """Strokes the biro doodler draws in one go, without lifting the pen."""
    return {"run": [np.asarray(s, dtype=float) for s in strokes]}


def _pt(x, y) -> np.ndarray:
    """A biro dot (the hand turns it into a scribble)."""
    return line((x - 0.5, y), (x + 0.5, y))


def _outside(p: np.ndarray, cx, cy, rx, ry) -> np.ndarray:
    """The longest stretch of a closed path ``p`` lying outside the ellipse (cx, cy, rx, ry)."""
    p = _resample(p, 0.5)[:-1]
    out = ((p[:, 0] - cx) / rx) ** 2 + ((p[:, 1] - cy) / ry) ** 2 > 1.0
    k = int(np.argmin(out)) if not out.all() else 0
    p, out = np.roll(p, -k, axis=0), np.roll(out, -k)
    best, cur = (0, 0), None
    for i, o in enumerate(list(out) + [False]):
        if o and cur is None:
            cur = i
        elif not o and cur is not None:
            if i - cur > best[1] - best[0]:
                best = (cur, i)
            cur = None
    return p[best[0] : best[1]]


# ---------------------------------------------------------------- the twelve cases


def _camel():
    ground = line((6, 216), (250, 216))
    dunes = [
        smooth((6, 196), (20, 186), (40, 190), (52, 200), per=6),
        smooth((226, 204), (238, 194), (250, 192), per=5),
    ]
    sun = ring(36, 40, 14, points=28)
    body = smooth((72, 122), (120, 119), (166, 122), (182, 134), (178, 152), (150, 160), (100, 160), (72, 155),
                  (62, 140), closed=True, per=8)  # fmt: skip
    neck = [smooth((168, 123), (186, 118), (196, 100), (200, 80), (206, 66), per=6),
            smooth((181, 142), (198, 130), (210, 108), (215, 86), per=6)]  # fmt: skip
    head = smooth((206, 66), (214, 57), (228, 59), (240, 67), (243, 78), (233, 85), (215, 86), per=6)
    ear = line((210, 61), (208, 52), (215, 57))
    eye = ring(223, 67, 1.5, points=8)
    mouth = line((241, 79), (231, 80))
    legs = [line((80, 156), (77, 186), (80, 214)), line((98, 160), (100, 188), (97, 214)),
            line((150, 160), (152, 188), (149, 214)), line((168, 154), (171, 186), (168, 214))]  # fmt: skip
    feet = [line((74, 214), (86, 214)), line((92, 214), (104, 214)), line((143, 214), (155, 214)),
            line((162, 214), (174, 214))]  # fmt: skip
    tail = smooth((63, 136), (55, 150), (57, 170), per=6)
    tuft = line((53, 168), (57, 176), (61, 168))
    kept = [ground, *dunes, sun, body, *neck, head, ear, eye, mouth, *legs, *feet, tail, tuft]
    humps = [smooth((78, 121), (83, 104), (98, 92), (112, 97), (120, 119), per=7),
             smooth((122, 119), (130, 102), (145, 94), (159, 102), (165, 122), per=7)]  # fmt: skip
    return kept, humps


def _starfish():
    cx, cy = 128.0, 124.0

    def at(r, a):
        return (cx + r * np.cos(np.radians(a)), cy + r * np.sin(np.radians(a)))

    def arm(a):  # from the notch before the arm, round its tip, to the notch after (increasing angle)
        return [at(52, a - 12), at(72, a - 5), at(80, a), at(72, a + 5), at(52, a + 12), at(30, a + 36)]

    # three arms (pointing up, up-right and up-left), the body's edge closed round under them
    pts = [at(30, 162)]
    for a in (198, 270, 342):
        pts += arm(a)
    pts = pts[:-1] + [at(30, 18), at(33, 54), at(34, 90), at(33, 126)]
    body = smooth(*pts, closed=True, per=6)
    middle = ring(cx, cy, 7, points=16)

    def spots(a):
        return [_pt(*at(r, a + w)) for r, w in ((22, 0), (40, -4), (40, 4), (58, 0), (70, 0))]

    seabed = smooth((4, 226), (40, 220), (90, 228), (140, 222), (190, 229), (252, 222), per=8)
    pebbles = [ring(30, 236, 5, 3, points=14), ring(200, 240, 6, 3.5, points=14), ring(216, 236, 3, 2, points=10)]
    weed = [smooth((20, 224), (14, 196), (24, 170), (16, 144), (24, 120), per=6),
            smooth((28, 224), (36, 202), (30, 182), (38, 162), per=6)]  # fmt: skip
    bubbles = [ring(222, 60, 5, points=14), ring(212, 40, 3.5, points=12), ring(226, 22, 2.5, points=10)]
    kept = [body, middle, *spots(198), *spots(270), *spots(342), seabed, *pebbles, *weed, *bubbles]
    arms = smooth(at(30, 18), *arm(54), *arm(126), per=6)
    return kept, [arms, *spots(54), *spots(126)]


def _pump_bike():
    ground = line((6, 206), (250, 206))
    island = rect(28, 194, 104, 206)
    pump = rect(40, 86, 92, 194)
    sign = rect(36, 68, 96, 86)
    drop = smooth((66, 71), (61, 79), (66, 83), (71, 79), (66, 71), per=5)
    display = [rect(50, 98, 82, 122), line((55, 106), (77, 106)), line((55, 114), (70, 114))]
    buttons = [ring(x, 138, 2.5, points=10) for x in (56, 66, 76)]
    holster = rect(92, 128, 100, 146)
    nozzle = line((96, 128), (101, 120), (110, 118))
    hose = smooth((92, 172), (108, 182), (117, 164), (108, 138), (100, 130), per=8)
    kept = [ground, island, pump, sign, drop, *display, *buttons, holster, nozzle, hose]
    wheels = [ring(148, 182, 22, points=40), ring(148, 182, 5, points=12), ring(220, 182, 22, points=40),
              ring(220, 182, 5, points=12)]  # fmt: skip
    guards = [arc(148, 182, 27, 27, 200, 290, points=14), arc(220, 182, 27, 27, 225, 320, points=14)]
    seat = smooth((130, 146), (134, 138), (152, 134), (172, 138), (174, 146), (130, 146), per=5)
    tank = smooth((172, 140), (180, 126), (196, 125), (204, 136), (198, 146), (174, 146), per=5)
    engine = [rect(164, 150, 194, 172), line((170, 150), (170, 172)), line((177, 150), (177, 172)),
              line((184, 150), (184, 172))]  # fmt: skip
    frame = [line((148, 182), (166, 160)), line((150, 176), (140, 146)), line((194, 150), (208, 132))]
    fork = [line((216, 182), (202, 124)), line((222, 180), (208, 124))]
    bars = line((205, 124), (200, 114), (188, 110))
    lamp = ring(214, 134, 6, points=14)
    exhaust = smooth((180, 172), (164, 188), (136, 190), (124, 186), per=6)
    stand = line((178, 172), (186, 204))
    return kept, [*wheels, *guards, seat, tank, *engine, *frame, *fork, bars, lamp, exhaust, stand]


def _spade():
    ground = line((6, 226), (250, 226))
    grip = line((125, 64), (112, 40), (112, 32), (144, 32), (144, 40), (131, 64))
    hole = line((119, 39), (137, 39), (128, 55), (119, 39))
    shaft = [line((125, 64), (125, 152)), line((131, 64), (131, 152))]
    grain = smooth((128, 80), (127, 100), (128, 124), per=4)
    socket = line((121, 170), (125, 152), (131, 152), (135, 170))
    rivet = _pt(128, 160)
    soil = smooth((168, 226), (178, 212), (196, 204), (216, 208), (232, 226), per=6)
    crumbs = [_pt(186, 220), _pt(204, 216), _pt(214, 222), _pt(160, 222), _pt(240, 224)]
    worm = smooth((40, 224), (46, 218), (52, 224), (58, 218), (64, 224), (70, 221), per=5)
    tufts = [line((22, 226), (25, 216), (28, 226), (32, 214), (35, 226)), line((90, 226), (93, 218), (96, 226))]
    kept = [ground, run(grip, hole), *shaft, grain, socket, rivet, soil, *crumbs, worm, *tufts]
    blade = _chain(line((121, 170), (104, 170), (106, 211)),
                   smooth((106, 211), (114, 220), (128, 225), (142, 220), (150, 211), per=6),
                   line((150, 211), (152, 170), (135, 170)))  # fmt: skip
    tread = line((104, 176), (152, 176))
    ridge = line((123, 176), (128, 205), (133, 176))
    return kept, [run(blade, tread, ridge)]


def _bear_hive():
    ground = line((6, 218), (250, 218))
    head = ring(92, 86, 30, 28, points=44)
    muzzle = ring(92, 99, 12, 9, points=24)
    nose = ring(92, 94, 3, 2, points=8)
    mouth = line((92, 96), (92, 102), (87, 105))
    eyes = [ring(81, 80, 1.6, points=6), ring(103, 80, 1.6, points=6)]
    body = smooth((92, 114), (126, 130), (138, 170), (126, 206), (92, 211), (58, 206), (46, 170), (58, 130),
                  closed=True, per=7)  # fmt: skip
    belly = ring(92, 170, 20, 24, points=32)
    arms = [smooth((60, 134), (50, 158), (58, 180), (72, 174), per=6),
            smooth((124, 134), (134, 158), (126, 180), (112, 174), per=6)]  # fmt: skip
    feet = [ring(70, 208, 14, 9, points=24), ring(114, 208, 14, 9, points=24)]
    hive = _chain(line((160, 216), (161, 190)), smooth((161, 190), (165, 160), (180, 139), (194, 134), (208, 139),
                                                      (223, 160), (227, 190), per=6), line((227, 190), (228, 216)))  # fmt: skip
    bands = [smooth((162, 196), (194, 201), (227, 196), per=6), smooth((166, 172), (194, 177), (222, 172), per=6),
             smooth((176, 152), (194, 156), (212, 152), per=6)]  # fmt: skip
    door = arc(194, 217, 9, 8, 180, 360, points=12)
    hive_base = line((154, 217), (234, 217))

    def bee(x, y):
        return [ring(x, y, 7, 4.5, points=18), line((x - 2, y - 4), (x - 2, y + 4)), line((x + 2, y - 4), (x + 2, y + 4)),
                ring(x - 2, y - 9, 4, 5, points=12), ring(x + 4, y - 8, 4, 5, points=12)]  # fmt: skip

    kept = [ground, head, muzzle, nose, mouth, *eyes, body, belly, *arms, *feet, hive, *bands, door, hive_base,
            *bee(220, 104), *bee(160, 100)]  # fmt: skip
    ears = []
    for ex in (70.0, 114.0):
        ears.append(_outside(ring(ex, 63, 11, points=40), 92, 86, 30, 28))
        ears.append(_outside(ring(ex + (92 - ex) * 0.12, 65, 5.5, points=24), 92, 86, 30, 28))
    return kept, ears


def _knight():
    ground = line((6, 224), (250, 224))
    helm = _rrect(108, 30, 148, 78, 10)
    slit = [line((113, 51), (143, 51)), line((128, 55), (128, 70))]
    holes = [_pt(120, 62), _pt(120, 68), _pt(136, 62), _pt(136, 68)]
    plume = smooth((128, 30), (132, 18), (146, 12), (162, 16), (150, 20), (140, 30), per=5)
    tunic = line((106, 84), (150, 84), (158, 160), (98, 160), (106, 84))
    cross = [line((128, 92), (128, 120)), line((117, 102), (139, 102))]
    belt = line((102, 126), (154, 126))
    legs = [line((108, 160), (108, 214), (96, 222), (122, 222), (122, 160)),
            line((134, 160), (134, 222), (160, 222), (148, 214), (148, 160))]  # fmt: skip
    shield = _chain(line((146, 96), (188, 96)), smooth((188, 96), (186, 128), (167, 160), per=6),
                    smooth((167, 160), (148, 128), (146, 96), per=6))  # fmt: skip
    chevron = line((152, 112), (167, 128), (182, 112))
    arm = [line((106, 100), (84, 126), (78, 124), (69, 99)), line((106, 87), (88, 112), (81, 99))]
    fist = ring(75, 92, 7, points=18)
    grass = [line((30, 224), (33, 216), (36, 224)), line((200, 224), (203, 215), (206, 224), (209, 218))]
    kept = [ground, helm, run(*slit), *holes, plume, tunic, run(*cross), belt, run(*legs), run(shield, chevron),
            *arm, fist, *grass]  # fmt: skip
    blade = line((71, 80), (71, 22), (75, 10), (79, 22), (79, 80))
    fuller = line((75, 76), (75, 26))
    guard = _rrect(60, 80, 90, 85, 2)
    grip = line((75, 99), (75, 104))
    pommel = ring(75, 107, 3, points=10)
    return kept, [run(blade, fuller), guard, run(grip, pommel)]


def _oven():
    floor = line((6, 232), (250, 232))
    top = line((40, 40), (216, 40))
    box = line((44, 40), (44, 222), (212, 222), (212, 40))
    panel = line((44, 74), (212, 74))
    knobs = [ring(x, 57, 7, points=16) for x in (68, 96, 124)]
    clock = rect(152, 50, 194, 64)
    door = rect(56, 86, 200, 210)
    handle = [line((76, 98), (180, 98)), line((82, 98), (82, 92)), line((174, 98), (174, 92))]
    window = _rrect(78, 114, 178, 194, 8)
    rack = line((80, 174), (176, 174))
    element = line((88, 186), (96, 182), (104, 186), (112, 182), (120, 186), (128, 182), (136, 186), (144, 182),
                   (152, 186), (160, 182), (168, 186))  # fmt: skip
    feet = [rect(52, 222, 62, 228), rect(194, 222, 204, 228)]
    kept = [floor, top, box, panel, *knobs, clock, door, *handle, window, rack, element, *feet]
    loaf = smooth((98, 173), (95, 160), (104, 147), (128, 141), (152, 147), (161, 160), (158, 173), per=7)
    base = line((98, 173), (158, 173))
    cuts = [line((108, 156), (117, 148)), line((124, 153), (133, 145)), line((140, 155), (148, 148))]
    return kept, [loaf, base, *cuts]


def _hotdog():
    table = line((6, 187), (250, 187))
    bun_front = _chain(smooth((30, 160), (110, 167), (190, 160), per=12),
                       smooth((190, 160), (193, 172), (182, 182), (110, 186), (38, 182), (27, 172), (30, 160),
                              per=6))  # fmt: skip
    bun_back = smooth((31, 158), (34, 146), (52, 137), (110, 134), (168, 137), (186, 146), (189, 158), per=8)
    bottle = _rrect(216, 122, 242, 186, 5)
    cap = [line((220, 122), (224, 110), (234, 110), (238, 122)), line((227, 110), (229, 98), (231, 110))]
    label = [rect(216, 140, 242, 164), smooth((220, 152), (225, 148), (229, 154), (234, 148), (238, 152), per=4)]
    crumbs = [_pt(200, 184), _pt(14, 184), _pt(20, 181)]
    kept = [table, bun_front, bun_back, bottle, run(*cap), *label, *crumbs]
    sausage = _rrect(12, 142, 208, 159, 8.5)
    x = np.linspace(38, 182, 19)
    mustard = smooth(*np.column_stack([x, 147 + 3.5 * np.where(np.arange(19) % 2 == 0, -1, 1)]), per=5)
    return kept, [run(sausage, mustard)]


def _church():
    ground = line((6, 218), (250, 218))
    tower = line((50, 218), (50, 84), (98, 84), (98, 218))
    parapet = line((46, 84), (102, 84))
    belfry = line((64, 120), (64, 104))
    belfry = _chain(belfry, arc(74, 104, 10, 10, 180, 360, points=10), line((84, 104), (84, 120), (64, 120)))
    clock = [ring(74, 144, 9, points=20), line((74, 144), (74, 138), (74, 144), (79, 146))]
    door = _chain(line((62, 218), (62, 196)), arc(74, 196, 12, 12, 180, 360, points=12), line((86, 196), (86, 218)))
    roof = line((98, 116), (206, 116), (224, 150), (98, 150))
    wall = line((214, 150), (214, 218))

    def window(x):
        return _chain(line((x - 7, 198), (x - 7, 174)), arc(x, 174, 7, 8, 180, 360, points=8),
                      line((x + 7, 174), (x + 7, 198), (x - 7, 198)))  # fmt: skip

    windows = [window(x) for x in (122, 156, 190)]
    path = [line((62, 218), (44, 252)), line((86, 218), (104, 252))]

    def stone(x, y):
        return [_chain(line((x - 8, y), (x - 8, y - 12)), arc(x, y - 12, 8, 8, 180, 360, points=8),
                       line((x + 8, y - 12), (x + 8, y))), line((x - 12, y), (x + 12, y))]  # fmt: skip

    kept = [ground, tower, parapet, belfry, *clock, door, roof, wall, *windows, *path, *stone(164, 240),
            *stone(204, 244)]  # fmt: skip
    spire = line((48, 84), (74, 22), (100, 84))
    louvre = line((68, 74), (74, 58), (80, 74), (68, 74))
    cross = [line((74, 22), (74, 4)), line((68, 10), (80, 10))]
    return kept, [spire, louvre, *cross]


def _coat_rack():
    floor = line((6, 222), (250, 222))
    skirting = line((6, 212), (250, 212))
    board = _rrect(46, 54, 210, 66, 3)

    def hook(x):
        return smooth((x, 66), (x, 76), (x + 5, 81), (x + 9, 75), per=4)

    hooks = [hook(x) for x in (70, 110, 150, 190)]
    coat = _chain(smooth((72, 80), (54, 88), (47, 110), (44, 160), (47, 172), per=6), line((47, 172), (96, 172)),
                  smooth((96, 172), (99, 150), (96, 110), (90, 88), (72, 80), per=6))  # fmt: skip
    collar = line((60, 86), (72, 104), (84, 86))
    placket = line((72, 104), (72, 170))
    buttons = [_pt(76, 118), _pt(76, 136), _pt(76, 154)]
    pocket = line((52, 140), (64, 140))
    hat = [smooth((133, 112), (134, 92), (152, 80), (169, 92), (170, 112), (133, 112), per=6),
           line((170, 104), (133, 104)), ring(152, 77, 4, points=12)]  # fmt: skip
    scarf = [line((188, 78), (183, 160), (193, 160), (197, 78)), line((199, 78), (201, 146), (210, 146), (207, 76))]
    fringe = [line((183, 161), (184, 168), (186, 161), (187, 168), (189, 161), (190, 168), (192, 161)),
              line((201, 147), (202, 154), (204, 147), (205, 154), (207, 147), (208, 154), (210, 147))]  # fmt: skip
    kept = [floor, skirting, board, *hooks, run(coat, collar), placket, *buttons, pocket, run(*hat),
            run(scarf[0], fringe[0]), run(scarf[1], fringe[1])]  # fmt: skip

    def boot(x0):
        shape = _chain(line((x0 + 24, 164), (x0, 164), (x0, 200)),
                       smooth((x0, 200), (x0 - 10, 203), (x0 - 16, 211), (x0 - 15, 222), per=5),
                       line((x0 - 15, 222), (x0 + 26, 222), (x0 + 24, 200), (x0 + 24, 164)))  # fmt: skip
        return run(shape, line((x0 + 24, 172), (x0, 172)), line((x0 - 16, 215), (x0 + 25, 215)))

    return kept, [boot(104), boot(150)]


def _sheep():
    far = smooth((6, 96), (50, 84), (110, 92), (170, 78), (250, 88), per=10)
    hill = smooth((6, 124), (70, 110), (130, 122), (190, 106), (250, 116), per=10)
    house = [rect(34, 74, 52, 86), line((32, 74), (43, 65), (54, 74))]
    tree = [line((206, 82), (206, 66)), ring(206, 58, 9, points=20)]
    birds = [smooth((96, 40), (102, 35), (107, 40), (112, 35), (118, 40), per=4),
             smooth((124, 54), (128, 50), (132, 54), (136, 50), (140, 54), per=4)]  # fmt: skip
    tufts = [line((20, 232), (23, 224), (26, 232)), line((110, 240), (113, 231), (116, 240)),
             line((228, 214), (231, 206), (234, 214))]  # fmt: skip
    flowers = [ring(30, 150, 3, points=10), ring(236, 236, 3, points=10), ring(120, 146, 3, points=10)]
    kept = [far, hill, *house, *tree, *birds, *tufts, *flowers]

    def sheep(x, y, s, face, graze=False):
        t = np.linspace(0.0, 2 * np.pi, 97)
        r = 1.0 + 0.1 * np.abs(np.sin(6 * t))
        wool = np.column_stack([x + 24 * s * r * np.cos(t), y + 15 * s * r * np.sin(t)])
        hx, hy = x + face * 25 * s, y + (8 if graze else -6) * s  # a grazing sheep has its head down
        head = ring(hx, hy, 7 * s, 9 * s, points=20, rot=face * (30 if graze else -25))
        ear = line((hx - face * 4 * s, hy - 6 * s), (hx - face * 11 * s, hy - (3 if graze else 9) * s))
        eye = line((hx + face * 1 * s, hy - 2 * s), (hx + face * 2 * s, hy - 2 * s))
        legs = [line((x + dx * s, y + 14 * s), (x + dx * s, y + 28 * s)) for dx in (-14, -6, 6, 14)]
        return [wool, head, ear, eye, *legs]

    return kept, [*sheep(70, 172, 1.0, 1), *sheep(150, 198, 1.15, -1, graze=True), *sheep(208, 146, 0.75, -1)]


def _excavator():
    ground = line((6, 216), (250, 216))
    pile = smooth((196, 216), (210, 204), (232, 199), (252, 206), per=6)
    tracks = _chain(line((52, 184), (150, 184)), arc(150, 198, 14, 14, -90, 90, points=12),
                    line((150, 212), (52, 212)), arc(52, 198, 14, 14, 90, 270, points=12))  # fmt: skip
    rollers = [ring(x, 198, 6, points=12) for x in (56, 79, 102, 125, 146)]
    house = line((40, 182), (40, 148), (112, 148), (112, 98), (140, 98), (152, 118), (152, 182), (40, 182))
    glass = line((118, 104), (137, 104), (146, 122), (118, 122), (118, 104))
    door = line((118, 130), (140, 130))
    stack = line((56, 148), (56, 134), (64, 134), (64, 148))
    grille = line((68, 172), (68, 156), (75, 156), (75, 172), (82, 172), (82, 156))
    kept = [ground, pile, tracks, *rollers, house, glass, door, stack, grille]
    boom = smooth((147, 146), (160, 112), (182, 82), (196, 65), (205, 65), (210, 73), (206, 82), (190, 104),
                  (170, 132), (158, 156), (150, 158), (147, 146), per=5)  # fmt: skip
    stick = line((197, 72), (207, 68), (236, 163), (225, 168), (197, 72))
    bucket = smooth((226, 164), (214, 176), (212, 193), (222, 202), (240, 200), (241, 172), (234, 163), (226, 164),
                    per=5)  # fmt: skip
    teeth = line((212, 191), (206, 196), (214, 197), (210, 202), (220, 202))
    ram = line((150, 174), (172, 117), (177, 119), (155, 176), (150, 174))
    pins = [ring(152, 151, 3, points=10), ring(202, 71, 3, points=10), ring(230, 166, 3, points=10)]
    return kept, [boom, stick, run(bucket, teeth), ram, *pins]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "fifteenth_01": ("graphite", "part", "camel with no humps is just a weird horse. give it its 2 humps", 2401,
                     _camel),
    "fifteenth_02": ("biro", "part", "my starfish is missing two arms, can u finish it", 2501, _starfish),
    "fifteenth_03": ("graphite", "new object", "draw a motorbike parked next to the petrol pump", 2402, _pump_bike),
    "fifteenth_04": ("biro", "part", "spade has no blade?? add the metal bit at the bottom", 2502, _spade),
    "fifteenth_05": ("graphite", "part", "the bear by the beehive has no ears", 2403, _bear_hive),
    "fifteenth_06": ("biro", "new object", "Give the knight a sword, he's holding his hand up for one.", 2503,
                     _knight),
    "fifteenth_07": ("graphite", "new object", "put a loaf of bread baking in the oven", 2404, _oven),
    "fifteenth_08": ("biro", "part", "empty hot dog bun lol. sausage + a squiggle of mustard pls", 2504, _hotdog),
    "fifteenth_09": ("graphite", "part", "finish the church, the tower needs its steeple with a cross on top", 2405,
                     _church),
    "fifteenth_10": ("biro", "new object", "put a pair of wellies under the coat rack", 2505, _coat_rack),
    "fifteenth_11": ("graphite", "new object", "three sheep grazing in the feild", 2406, _sheep),
    "fifteenth_12": ("biro", "part", "the excavator has no arm - draw the arm and the digging bucket", 2506,
                     _excavator),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_fifteenth_practice_cases.py",
        ("fifteenth held-out", "fifteenth held-out"),
        "practice_cases_fifteenth",
    )


if __name__ == "__main__":
    main()

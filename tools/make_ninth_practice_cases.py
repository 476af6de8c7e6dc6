"""Write a ninth held-out practice set of line drawings in two new hands (architect's pen, charcoal stick).

    python tools/make_ninth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_ninth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports), for ``autosketch eval OUT_DIR --no-case-guides``.
The subjects are things around the house, tools, vehicles, buildings, plants and the street.

The hands:

* ``archpen``  -- 1.2-unit near-black (#1b1b1b) fine pen drawn quickly the way an architect sketches:
                  every stroke is broken at its sharp corners into separate legs, each straight leg
                  ruled dead straight (a fraction of a degree off, the faintest bow) and run on past
                  both of its ends -- 2.5-6 units through a corner, 1-3.5 units past a free end, at
                  most a quarter of the leg's length -- so that lines cross at every corner instead
                  of meeting; curved legs are drawn in one smooth sweep that runs a unit or so past
                  its ends, and a closed curve runs 2-4 units on past its start;
* ``charcoal`` -- 4-unit grey (#4d4d4d) charcoal stick at opacity 0.85: a slow 1-unit wander along
                  every line, a fine grain of jitter, and strokes that break where the stick skips
                  on the paper (every 20-50 units along a longer stroke a short gap of paper shows),
                  closed shapes closing with a short overlap; the thick line keeps the drawings
                  simple, with few small details.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (two of them in a count), drawn in the same hand where the author would put it (on
a bench, inside a vase, out of a toaster, between two houses, on the ground on the left of a
flower bed). The case ids (``ninth_01`` ... ``ninth_12``) are opaque, so that a reader of an eval's
listing does not learn the subjects from the folder names. The drawings were authored for this
held-out set by a helper who did not read the project's guide or shape-drawing code (src/), its
docs, its tests' expectations, nor any scores or eval results on the other practice sets, so they
carry the author's own idea of each part, not the program's; each was checked by eye from a
rendering of its partial and full drawing. Deterministic: a fixed seed per case; full.svg is
exactly the partial strokes followed by the held-out strokes.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from make_eighth_practice_cases import _bow, _chain, _slow  # noqa: E402
from make_style_practice_cases import (  # noqa: E402
    _arclen,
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
    "archpen": {"width": 1.2, "color": "#1b1b1b", "opacity": None, "step": 2.0},
    "charcoal": {"width": 4.0, "color": "#4d4d4d", "opacity": 0.85, "step": 2.5},
}

HAND_WORDS = {
    "archpen": "architect's quick pen (1.2-unit #1b1b1b lines, each stroke broken at its corners into dead-straight "
               "legs that run on past the corners so lines cross instead of meeting, smooth quick curves)",
    "charcoal": "charcoal stick (4-unit #4d4d4d lines at opacity 0.85, a slow wander and fine grain, strokes broken "
                "by short gaps where the stick skips, simple shapes with few small details)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _legs(p: np.ndarray, corner_deg: float = 35.0) -> list[tuple[np.ndarray, bool, bool]]:
    """A stroke cut at its sharp corners: (piece, starts at a corner, ends at a corner) for each leg."""
    keep = [0]
    for i in range(1, len(p) - 1):
        a, b = p[i] - p[i - 1], p[i + 1] - p[i]
        if np.linalg.norm(a) < 1e-6 or np.linalg.norm(b) < 1e-6:
            continue
        if np.dot(_unit(a), _unit(b)) < np.cos(np.radians(corner_deg)):
            keep.append(i)
    keep.append(len(p) - 1)
    closed = is_closed(p)
    out = []
    for k, (i, j) in enumerate(zip(keep[:-1], keep[1:])):
        first, last = k == 0, k == len(keep) - 2
        out.append((p[i : j + 1], not first or closed, not last or closed))
    return out


def _straight(q: np.ndarray) -> bool:
    a, b = q[0], q[-1]
    d = b - a
    length = np.linalg.norm(d)
    if length < 1e-6:
        return False
    n = np.array([-d[1], d[0]]) / length
    return bool(np.max(np.abs((q - a) @ n)) < 0.6)


def _archpen(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["archpen"]["step"]
    out = []
    legs = _legs(p)
    for piece, corner0, corner1 in legs:
        if len(piece) < 2 or _arclen(piece)[-1] < 0.5:
            continue
        length = _arclen(piece)[-1]
        if _straight(piece):
            a, b = piece[0], piece[-1]
            mid, half = (a + b) / 2, (b - a) / 2
            turn = np.radians(rng.normal(0.0, 0.4))
            c, s = np.cos(turn), np.sin(turn)
            half = np.array([c * half[0] - s * half[1], s * half[0] + c * half[1]])
            d = _unit(half)
            o0 = min(rng.uniform(2.5, 6.0) if corner0 else rng.uniform(1.0, 3.5), 0.25 * length)
            o1 = min(rng.uniform(2.5, 6.0) if corner1 else rng.uniform(1.0, 3.5), 0.25 * length)
            a2, b2 = mid - half - d * o0, mid + half + d * o1
            q = _bow(a2, b2, rng.uniform(-0.5, 0.5) * min(1.0, length / 40.0), points=max(2, int(length // 6)))
            out.append(q + rng.normal(0.0, 0.08, q.shape))
            continue
        q = _resample(piece, 1.0)
        if len(legs) == 1 and is_closed(p) and length > 10.0:  # a closed curve runs on past its start
            more = _span(q, 0.0, rng.uniform(2.0, 4.0))[1:]
            d = _unit(q[1] - q[0])
            q = np.vstack([q, more + np.array([-d[1], d[0]]) * rng.uniform(0.4, 0.9)])
        else:
            ext = min(rng.uniform(0.5, 1.5), 0.2 * length)
            a = q[0] + _unit(q[0] - q[min(2, len(q) - 1)]) * ext
            b = q[-1] + _unit(q[-1] - q[max(-3, -len(q))]) * ext
            q = np.vstack([a, q, b])
        q = q + _slow(q, rng, 0.35, (40.0, 90.0))
        out.append(_resample(q, step))
    return out


def _charcoal(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["charcoal"]["step"]
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    total = _arclen(q)[-1]
    if is_closed(p) and total > 15.0:  # closes with a short overlap
        q = np.vstack([q, _span(q, 0.0, rng.uniform(1.5, 3.5))[1:]])
    elif total > 6.0:
        b = q[-1] + _unit(q[-1] - q[-2]) * rng.uniform(0.3, 1.5)
        q = np.vstack([q, b])
    q = q + _slow(q, rng, 1.0 if total > 20.0 else 0.4, (30.0, 80.0))
    total = _arclen(q)[-1]
    cuts, pos = [0.0], rng.uniform(20.0, 50.0)
    while total > 30.0 and pos < total - 12.0:
        gap = rng.uniform(4.8, 6.5)  # the round caps eat 4 of it: 1-2.5 units of paper show
        cuts += [pos, pos + gap]
        pos += gap + rng.uniform(20.0, 50.0)
    cuts.append(total)
    out = []
    for s0, s1 in zip(cuts[0::2], cuts[1::2]):
        piece = _resample(_span(q, s0, s1), step)
        out.append(piece + rng.uniform(-0.3, 0.3, piece.shape))
    return out


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "archpen":
        return _archpen(p, rng)
    return _charcoal(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _quad(*pts) -> np.ndarray:
    """A closed four-(or more-)cornered outline through the given corners."""
    return line(*pts, pts[0])


def _arch_y(cx, cy, r, y) -> tuple[float, float]:
    """Where the horizontal line at height ``y`` cuts the circle (left x, right x)."""
    dx = np.sqrt(max(r * r - (y - cy) ** 2, 0.0))
    return cx - dx, cx + dx


# ---------------------------------------------------------------- the twelve cases (archpen)


def _fire_engine():
    ground = line((6, 214), (250, 214))
    wheels = [ring(66, 196, 17), ring(196, 196, 17)]
    hubs = [ring(66, 196, 5, points=14), ring(196, 196, 5, points=14)]
    la, ra = _arch_y(66, 196, 22, 184)
    lb, rb = _arch_y(196, 196, 22, 184)
    sill = _chain(line((26, 184), (la, 184)), arc(66, 196, 22, 22, 213, 327, points=16),
                  line((ra, 184), (lb, 184)), arc(196, 196, 22, 22, 213, 327, points=16),
                  line((rb, 184), (232, 184)))  # fmt: skip
    body = line((28, 184), (28, 118), (178, 118), (178, 184))
    cab = line((178, 118), (178, 106), (210, 106), (230, 140), (230, 184))
    window = _quad((186, 113), (206, 113), (220, 138), (186, 138))
    door = [line((184, 144), (184, 180)), line((210, 144), (210, 180)), line((188, 152), (196, 152))]
    bumper = line((230, 176), (238, 176), (238, 186), (226, 186))
    lamp = rect(224, 150, 230, 158)
    siren = rect(190, 100, 200, 106)
    lockers = [rect(36, 126, 76, 160), rect(82, 126, 122, 160), rect(128, 126, 170, 160)]
    slats = [line((36, y), (76, y)) for y in (134, 142, 150)]
    band = line((28, 168), (178, 168))
    reel = [ring(102, 143, 11), ring(102, 143, 4, points=12)]
    handles = [line((50, 160), (62, 160)), line((142, 160), (156, 160))]
    rails = [line((20, 112), (206, 98)), line((20, 105), (206, 91))]
    rungs = [line((x, 112 - (x - 20) * 14 / 186), (x, 105 - (x - 20) * 14 / 186)) for x in range(32, 200, 12)]
    posts = [line((48, 118), (48, 110)), line((166, 118), (166, 101))]
    return [ground, *wheels, *hubs, sill, body, cab, window, *door, bumper, lamp, siren, *lockers, *slats, band,
            *reel, *handles], [*rails, *rungs, *posts]  # fmt: skip


def _shop():
    ground = line((4, 220), (252, 220))
    curb = line((4, 234), (252, 234))
    cornice = rect(34, 46, 222, 56)
    walls = line((42, 220), (42, 56), (214, 56), (214, 220))
    sign = rect(56, 66, 200, 94)
    letters = [
        arc(86, 80, 9, 9, 45, 315, points=14),  # C
        line((102, 89), (110, 71), (118, 89)), line((105, 83), (115, 83)),  # A
        line((128, 89), (128, 71), (142, 71)), line((128, 80), (139, 80)),  # F
        line((166, 71), (152, 71), (152, 89), (166, 89)), line((152, 80), (163, 80)),  # E
    ]  # fmt: skip
    window = [rect(54, 140, 140, 206), line((97, 140), (97, 206)), line((50, 206), (144, 206))]
    cups = [line((66, 190), (68, 204), (78, 204), (80, 190)), line((112, 192), (114, 204), (124, 204), (126, 192))]
    door = [rect(158, 140, 198, 220), rect(164, 148, 192, 184), line((186, 196), (192, 196))]
    step = line((154, 220), (154, 226), (202, 226), (202, 220))
    top, bot, y0, y1 = (50, 146), (44, 152), 106, 126
    awning = [line((top[0], y0), (top[1], y0)), line((top[0], y0), (bot[0], y1)), line((top[1], y0), (bot[1], y1)),
              line((bot[0], y1), (bot[1], y1))]  # fmt: skip
    k = 8
    xs_top = np.linspace(*top, k + 1)
    xs_bot = np.linspace(*bot, k + 1)
    stripes = [line((xs_top[i], y0), (xs_bot[i], y1)) for i in range(1, k)]
    w = (bot[1] - bot[0]) / k
    scallops = _chain(*[arc(bot[0] + w * (i + 0.5), y1, w / 2, 6, 180, 0, points=8) for i in range(k)])
    return [ground, curb, cornice, walls, sign, *letters, *window, *cups, *door, step], [*awning, *stripes,
                                                                                                 scallops]  # fmt: skip


def _two_houses():
    ground = line((4, 214), (252, 214))
    curb = line((4, 228), (252, 228))
    left = [rect(18, 124, 92, 214), line((10, 126), (55, 82), (100, 126)), rect(30, 140, 52, 162),
            line((41, 140), (41, 162)), rect(62, 172, 80, 214), line((76, 194), (78, 194))]  # fmt: skip
    chimney = line((72, 104), (72, 86), (82, 86), (82, 114))
    right = [rect(164, 98, 238, 214), line((156, 100), (201, 58), (246, 100)),
             rect(174, 110, 194, 130), rect(208, 110, 228, 130), rect(174, 146, 194, 166),
             line((184, 110), (184, 130)), line((218, 110), (218, 130)), line((184, 146), (184, 166)),
             rect(206, 160, 226, 214), line((210, 186), (212, 186)), ring(201, 80, 6, points=16)]  # fmt: skip
    lamp = [_quad((122, 214), (134, 214), (131, 204), (125, 204)), line((128, 204), (128, 98)),
            line((122, 108), (134, 108)), line((120, 98), (136, 98)),
            _quad((122, 98), (118, 80), (138, 80), (134, 98)), line((128, 98), (128, 80)),
            line((114, 80), (128, 70), (142, 80), (114, 80)), line((128, 70), (128, 64))]  # fmt: skip
    return [ground, curb, *left, chimney, *right], lamp


def _traffic_light():
    sidewalk = line((4, 196), (252, 196))
    curb = line((4, 204), (252, 204))
    pole = [line((106, 196), (106, 130)), line((114, 196), (114, 130)), rect(100, 190, 120, 196)]
    housing = rect(92, 44, 128, 130)
    cap = line((90, 44), (110, 36), (130, 44))
    backplate = [line((92, 56), (86, 56), (86, 118), (92, 118)), line((128, 56), (134, 56), (134, 118), (128, 118))]
    button = [rect(116, 150, 126, 164), ring(121, 157, 2, points=10)]
    zebra = [_quad((60 + 36 * i, 212), (84 + 36 * i, 212), (96 + 40 * i, 244), (68 + 40 * i, 244)) for i in range(4)]
    bins = [_quad((196, 196), (190, 156), (222, 156), (216, 196)), line((186, 156), (226, 156)),
            line((200, 164), (202, 190)), line((212, 164), (210, 190))]  # fmt: skip
    lights = [ring(110, 61, 10), ring(110, 87, 10), ring(110, 113, 10)]
    return [sidewalk, curb, *pole, housing, cap, *backplate, *button, *zebra, *bins], lights


def _bridge():
    left_bank = line((4, 118), (26, 118), (58, 206))
    right_bank = line((252, 118), (230, 118), (198, 206))
    deck = [line((20, 104), (236, 104)), line((20, 118), (236, 118))]
    rail = [line((20, 84), (236, 84)), *[line((x, 84), (x, 104)) for x in range(28, 236, 16)]]
    lamps = [
        line((40, 84), (40, 64)),
        ring(40, 60, 4, points=12),
        line((216, 84), (216, 64)),
        ring(216, 60, 4, points=12),
    ]
    water = [line((58, 206), (80, 206)), line((104, 206), (150, 206)), line((176, 206), (198, 206)),
             line((30, 220), (50, 220)), line((62, 220), (76, 220)), line((110, 220), (140, 220)),
             line((180, 220), (196, 220)), line((208, 220), (226, 220)), line((20, 234), (40, 234)),
             line((60, 234), (78, 234)), line((106, 234), (150, 234)), line((170, 234), (196, 234)),
             line((214, 234), (238, 234)), line((44, 246), (70, 246)), line((122, 246), (146, 246)),
             line((196, 246), (222, 246))]  # fmt: skip
    boat = [line((116, 212), (140, 212), (134, 218), (122, 218), (116, 212)), line((128, 212), (128, 196)),
            line((128, 196), (138, 208), (128, 208))]  # fmt: skip
    piers = []
    for x0 in (82, 154):
        piers += [line((x0, 118), (x0 - 2, 212)), line((x0 + 20, 118), (x0 + 22, 212)),
                  line((x0 - 5, 118), (x0 + 25, 118)), line((x0 - 4, 212), (x0 + 24, 212))]  # fmt: skip
        piers += [line((x0 - 1, y), (x0 + 21, y)) for y in (142, 166, 190)]
        piers += [line((x0 + 10, 118), (x0 + 10, 142)), line((x0 + 6, 142), (x0 + 6, 166)),
                  line((x0 + 14, 166), (x0 + 14, 190)), line((x0 + 8, 190), (x0 + 8, 212))]  # fmt: skip
    return [left_bank, right_bank, *deck, *rail, *lamps, *water, *boat], piers


def _workbench():
    floor = line((4, 228), (252, 228))
    top = rect(24, 136, 232, 148)
    legs = [rect(32, 148, 44, 228), rect(212, 148, 224, 228)]
    shelf = [line((44, 196), (212, 196)), line((44, 204), (212, 204))]
    vise = [rect(28, 118, 54, 136), line((28, 127), (12, 127)), line((12, 118), (12, 136)), line((41, 118), (41, 136))]
    board = rect(30, 12, 226, 86)
    hooks = [line((x, 18), (x, 26)) for x in (58, 96, 121, 208)]
    hammer = [line((55, 36), (55, 76), (61, 76), (61, 36)), rect(40, 26, 76, 36)]
    wrench = [arc(96, 34, 10, 10, 300, 600, points=22), line((91, 25), (93, 31), (99, 31), (101, 25)),
              line((93, 44), (93, 74)), line((99, 44), (99, 74)), arc(96, 74, 3, 3, 0, 180, points=6)]  # fmt: skip
    saw = [line((128, 34), (186, 40), (186, 50), (128, 72)), rect(114, 28, 128, 76), rect(118, 38, 124, 66)]
    driver = [rect(204, 26, 212, 48), line((208, 48), (208, 72), (206, 76))]
    box = [rect(118, 104, 196, 136), line((118, 114), (196, 114)), rect(152, 110, 162, 120),
           line((144, 104), (144, 92), (170, 92), (170, 104))]  # fmt: skip
    return [floor, top, *legs, *shelf, *vise, board, *hooks, *hammer, *wrench, *saw, *driver], box


# ---------------------------------------------------------------- the twelve cases (charcoal)


def _broom():
    floor = line((4, 226), (252, 226))
    handle = [line((152, 22), (132, 150)), line((160, 23), (140, 151))]
    loop = ring(157, 14, 5, points=14)
    collar = _quad((126, 150), (146, 152), (146, 166), (124, 164))
    pan = [line((30, 224), (92, 224), (34, 196), (30, 224)), line((32, 206), (12, 190))]
    dust = [ring(96, 220, 1.2, points=6), ring(104, 222, 1.0, points=6), ring(100, 216, 1.0, points=6)]
    head = line((124, 164), (96, 222), (178, 222), (146, 166))
    ties = [smooth((117, 178), (136, 181), (153, 180)), smooth((110, 192), (137, 196), (160, 194))]
    bristles = [line((x0, 198), (x1, 221)) for x0, x1 in ((112, 104), (124, 120), (136, 136), (148, 152),
                                                          (158, 168))]  # fmt: skip
    return [floor, *handle, loop, collar, *pan, *dust], [head, *ties, *bristles]


def _toaster():
    counter = line((4, 198), (252, 198))
    edge = line((4, 210), (252, 210))
    socket = [rect(18, 120, 42, 144), line((26, 128), (26, 134)), line((34, 128), (34, 134))]
    body = smooth((76, 112), (180, 112), (196, 124), (198, 180), (186, 192), (70, 192), (58, 180), (60, 124),
                  closed=True, per=8)  # fmt: skip
    slots = [line((84, 120), (120, 120)), line((136, 120), (172, 120))]
    feet = [line((80, 192), (80, 198)), line((176, 192), (176, 198))]
    dial = ring(128, 164, 8, points=18)
    lever = [line((198, 140), (212, 140)), line((212, 134), (212, 146))]
    shine = [line((72, 134), (72, 150)), line((80, 130), (80, 140))]
    cord = smooth((58, 176), (44, 180), (36, 166), (30, 144))
    slices = []
    for x0 in (86, 138):
        x1 = x0 + 32
        slices.append(_chain(line((x0, 120), (x0, 78)),
                             smooth((x0, 78), (x0 - 6, 66), (x0 - 2, 52), (x0 + 9, 48), (x0 + 16, 53), (x1 - 9, 48),
                                    (x1 + 2, 52), (x1 + 6, 66), (x1, 78)),
                             line((x1, 78), (x1, 120))))  # fmt: skip
    return [counter, edge, *socket, body, *slots, *feet, dial, *lever, *shine, cord], slices


def _vase():
    table = line((14, 204), (242, 204))
    table_edge = [line((14, 204), (14, 216)), line((242, 204), (242, 216)), line((14, 216), (242, 216))]
    window = [rect(186, 18, 244, 84), line((215, 18), (215, 84)), line((186, 51), (244, 51))]
    rim = ring(128, 118, 18, 5, points=28)
    body = _chain(smooth((111, 120), (112, 134), (98, 150), (90, 172), (98, 194), (114, 204)),
                  line((114, 204), (142, 204)),
                  smooth((142, 204), (158, 194), (166, 172), (158, 150), (144, 134), (145, 120)))  # fmt: skip
    band = smooth((94, 164), (128, 170), (162, 164))
    book = [rect(30, 190, 80, 204), line((30, 196), (80, 196))]
    tulips = []
    for (tx, ty), bend in (((94, 58), -8), ((130, 36), 3), ((162, 62), 8)):
        tulips.append(smooth((128 + (tx - 128) * 0.08, 116), ((128 + tx) / 2 + bend, (116 + ty) / 2), (tx, ty + 14)))
        w = 14
        tulips.append(_chain(smooth((tx - w, ty - 8), (tx - w + 1, ty + 6), (tx, ty + 14), (tx + w - 1, ty + 6),
                                    (tx + w, ty - 8)),
                             line((tx + w, ty - 8), (tx + 5, ty - 1), (tx, ty - 14), (tx - 5, ty - 1), (tx - w, ty - 8))))  # fmt: skip
    tulips.append(leaf((122, 114), (80, 90), (-2, -8), 9))
    tulips.append(leaf((136, 114), (174, 96), (2, -8), 8))
    return [table, *table_edge, *window, rim, body, band, *book], tulips


def _rocking_chair():
    floor = line((4, 226), (252, 226))
    back = [line((54, 54), (72, 148)), line((80, 50), (96, 146)), smooth((54, 54), (66, 46), (80, 50)),
            line((62, 80), (86, 76)), line((66, 104), (90, 100))]  # fmt: skip
    seat = line((70, 146), (146, 146), (146, 156), (72, 156))
    arm = [smooth((86, 104), (116, 102), (146, 108)), line((142, 108), (142, 146))]
    legs = [line((78, 156), (76, 210)), line((140, 156), (142, 210))]
    table = [rect(180, 146, 244, 154), line((188, 154), (186, 226)), line((236, 154), (238, 226)),
             line((187, 196), (237, 196))]  # fmt: skip
    book = rect(190, 136, 228, 146)
    cup = [line((206, 136), (208, 120), (224, 120), (226, 136)), smooth((225, 124), (232, 126), (231, 132), (226, 134))]
    rocker = smooth((38, 186), (60, 206), (110, 220), (160, 208), (178, 192))
    return [floor, *back, seat, *arm, *legs, *table, book, *cup], [rocker]


def _bare_tree():
    ground = smooth((6, 216), (70, 212), (128, 216), (190, 213), (250, 216))
    trunk = [
        smooth((96, 218), (110, 206), (114, 160), (112, 114)),
        smooth((160, 218), (144, 206), (140, 160), (142, 114)),
    ]
    roots = [smooth((104, 212), (92, 222), (80, 224)), smooth((150, 212), (164, 222), (178, 224))]
    bark = [smooth((122, 190), (124, 176)), smooth((132, 166), (131, 150)), smooth((120, 140), (122, 128))]
    knot = ring(130, 182, 4, 6, points=14)
    tufts = [line((30, 214), (32, 204)), line((38, 214), (40, 202)), line((212, 215), (214, 204)),
             line((220, 215), (222, 205))]  # fmt: skip
    stone = smooth((200, 214), (204, 206), (216, 204), (222, 214))
    branches = [
        smooth((112, 114), (96, 90), (72, 68), (46, 52)),
        smooth((126, 108), (104, 88), (76, 66)),
        smooth((142, 114), (160, 88), (186, 64), (212, 48)),
        smooth((132, 108), (154, 88), (182, 68)),
        smooth((128, 108), (130, 70), (126, 26)),
        smooth((82, 76), (76, 52), (80, 34)),
        smooth((62, 62), (44, 66), (28, 74)),
        smooth((96, 92), (82, 100), (66, 102)),
        smooth((172, 78), (178, 52), (172, 32)),
        smooth((196, 58), (216, 66), (232, 66)),
        smooth((158, 92), (176, 102), (192, 104)),
        smooth((129, 64), (110, 48), (100, 36)),
        smooth((129, 56), (146, 40), (152, 26)),
    ]
    return [ground, *trunk, *roots, *bark, knot, *tufts, stone], branches


def _flower_bed():
    ground = line((4, 214), (252, 214))
    bed = [rect(116, 176, 244, 214), line((116, 196), (244, 196)), line((180, 176), (180, 196)),
           line((150, 196), (150, 214)), line((212, 196), (212, 214))]  # fmt: skip
    soil = smooth((118, 176), (150, 170), (180, 174), (212, 170), (242, 176))
    flowers = []
    for x, top in ((134, 110), (164, 92), (194, 114), (226, 98)):
        flowers.append(line((x, 172), (x, top + 8)))
        flowers.append(ring(x, top, 6, points=16))
        flowers += [line((x + 9 * np.cos(a), top + 9 * np.sin(a)), (x + 15 * np.cos(a), top + 15 * np.sin(a)))
                    for a in np.radians(np.arange(0, 360, 60) + 30)]  # fmt: skip
    flowers += [leaf((134, 156), (118, 142), (0, -3), 4), leaf((164, 150), (182, 136), (0, -3), 4),
                leaf((194, 160), (210, 146), (0, -3), 4), leaf((226, 150), (240, 136), (0, -3), 4)]  # fmt: skip
    cloud = smooth((30, 56), (34, 42), (50, 40), (58, 30), (76, 32), (84, 44), (80, 56), (30, 56))
    can = [
        _chain(line((28, 212), (32, 156)), line((32, 156), (80, 156)), line((80, 156), (84, 212)),
               line((84, 212), (28, 212))),
        smooth((32, 170), (16, 162), (12, 142), (22, 128), (44, 126), (60, 140), (62, 156)),
        line((82, 196), (108, 150)), line((84, 182), (104, 150)),
        _quad((102, 148), (112, 140), (118, 150), (108, 156)),
        line((32, 176), (82, 176)),
    ]  # fmt: skip
    return [ground, *bed, soil, *flowers, cloud], can


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "ninth_01": ("archpen", "part", "the fire engine needs its ladder on the roof", 1401, _fire_engine),
    "ninth_02": ("charcoal", "part", "finish the broom, it has no bristles", 1501, _broom),
    "ninth_03": ("archpen", "new object", "put a street lamp between the two houses", 1402, _two_houses),
    "ninth_04": ("charcoal", "new object", "two slices of toast popping up out of the toaster", 1502, _toaster),
    "ninth_05": ("archpen", "part", "why does this traffic light have no lights? it needs all three", 1403,
                 _traffic_light),
    "ninth_06": ("charcoal", "new object", "can you put three tulips inside the vase?", 1503, _vase),
    "ninth_07": ("archpen", "part", "the bridge is just floating there. give it a pair of stone pillars standing "
                 "in the river", 1404, _bridge),
    "ninth_08": ("charcoal", "part", "make it a rocking chair - it needs the curved rocker under its legs", 1504,
                 _rocking_chair),
    "ninth_09": ("archpen", "part", "awning over the cafe window", 1405, _shop),
    "ninth_10": ("charcoal", "part", "this tree is only a trunk. draw its bare winter branches", 1505, _bare_tree),
    "ninth_11": ("archpen", "new object", "toolbox on the workbench please", 1406, _workbench),
    "ninth_12": ("charcoal", "new object", "add a watering can on the ground on the left of the flower bed", 1506,
                 _flower_bed),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_ninth_practice_cases.py",
        ("ninth held-out", "ninth held-out"),
        "practice_cases_ninth",
    )


if __name__ == "__main__":
    main()

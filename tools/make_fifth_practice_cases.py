"""Write a fifth held-out practice set of line drawings in two new hands (brush pen, felt-tip).

    python tools/make_fifth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_fifth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports), for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``brushpen`` -- 3.5-unit dark-navy (#1c2a4e) lines, smooth and steady (only a very slow drift, sharp
                  corners a little rounded), each longer stroke ending in a flick: its last 5-8 units are
                  lifted off as a separate short path that runs a few units on past the end and hooks
                  slightly to one side (every path of a hand is written at the hand's one width, so the
                  lift stands in for the brush's taper); closed shapes run a little past their start;
* ``felttip``  -- 5-unit dark-green (#2d5e3c) lines at opacity 0.85, slightly wobbly (a gentle sway
                  across the line every couple of dozen units on top of a slow drift), closed shapes whose
                  end overlaps their start, and some long strokes drawn as two pieces, the second starting
                  back over the end of the first.

Seven cases hold out a part of a drawn object (a rabbit's ears, a table's legs, a guitar's neck, a
lighthouse's lantern top, an owl's eyes, a cactus's arms, a candle's flame); five hold out a whole
new object the prompt asks for (a kite over hills, a mailbox beside a path, a bucket next to a
sandcastle, mountains behind a lake, a bench in a park), drawn in the same hand where the author
would put it. The drawings were authored for this held-out set by a helper who did not read the
project's guide or shape-drawing code (src/), its docs, nor any scores on the other practice sets,
so they carry the author's own idea of each part, not the program's; each was checked by eye from a
rendering of its partial and full drawing. Deterministic: a fixed seed per case; full.svg is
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
    _normals,
    _resample,
    _span,
    _unit,
    arc,
    dot,
    is_closed,
    line,
    ring,
    smooth,
    write_set_from_argv,
)

HANDS = {
    "brushpen": {"width": 3.5, "color": "#1c2a4e", "opacity": None, "step": 2.0},
    "felttip": {"width": 5.0, "color": "#2d5e3c", "opacity": 0.85, "step": 2.5},
}

HAND_WORDS = {
    "brushpen": "brush pen (3.5-unit #1c2a4e lines, smooth and steady, stroke ends lifted off in a short flick)",
    "felttip": "felt-tip (5-unit #2d5e3c lines at opacity 0.85, slightly wobbly, closed shapes overlapping their start)",
}

# ---------------------------------------------------------------- the two new hands


def _eased(q: np.ndarray, closed: bool, k: int = 5) -> np.ndarray:
    """A dense path averaged over k neighbours (a brush rounds a sharp corner a little); ends kept."""
    if len(q) <= k:
        return q
    h = k // 2
    pad = np.vstack([q[-h - 1 : -1], q, q[1 : h + 1]]) if closed else np.vstack([q[:1].repeat(h, 0), q,
                                                                                   q[-1:].repeat(h, 0)])  # fmt: skip
    kernel = np.ones(k) / k
    out = np.column_stack([np.convolve(pad[:, 0], kernel, "valid"), np.convolve(pad[:, 1], kernel, "valid")])
    if not closed:
        out[0], out[-1] = q[0], q[-1]
    return out


def _brushpen(p: np.ndarray, rng) -> list[np.ndarray]:
    """Smooth and steady; a longer stroke ends in a flick lifted off as its own short path."""
    step = HANDS["brushpen"]["step"]
    closed = is_closed(p)
    q = _eased(_resample(p, 1.0), closed)
    if closed:  # the brush comes round a little past where it began
        q = np.vstack([q, _span(q, 0.0, rng.uniform(2.0, 5.0))[1:]])
    q = q + _drift(len(q), rng, 0.5, 40)
    total = _arclen(q)[-1]
    if total < 16.0:  # a dot or a tick: one touch of the brush
        return [_resample(q, step)]
    cut = total - rng.uniform(5.0, 8.0)
    body = _span(q, 0.0, cut)
    tail = _span(q, cut + rng.uniform(0.3, 0.8), total)
    k = max(0, len(q) - 4)
    ahead = _unit(q[-1] - q[k])
    side = np.array([-ahead[1], ahead[0]]) * rng.choice([-1.0, 1.0])
    flick = q[-1] + ahead * rng.uniform(2.0, 4.0) + side * rng.uniform(0.8, 1.8)
    tail = np.vstack([tail, flick])
    return [_resample(body, step), _resample(tail, 1.5)]


def _felttip(p: np.ndarray, rng) -> list[np.ndarray]:
    """Slightly wobbly; closed shapes overlap their start; some long strokes drawn in two pieces."""
    step = HANDS["felttip"]["step"]
    q = _resample(p, 1.0)
    if is_closed(p):  # the pen runs on over the start
        q = np.vstack([q, _span(q, 0.0, rng.uniform(4.0, 9.0))[1:]])
    total = _arclen(q)[-1]
    pieces = [q]
    if total > 150.0 and rng.random() < 0.6:  # lifted partway and put down again a little back
        s = total * rng.uniform(0.35, 0.65)
        pieces = [_span(q, 0.0, s), _span(q, s - rng.uniform(2.0, 4.0), total)]
    drawn = []
    for o in pieces:
        sway = _drift(len(o), rng, 1.0, 12)[:, 0:1]
        o = o + _normals(o) * sway + _drift(len(o), rng, 0.6, 30)
        drawn.append(_resample(o, step))
    return drawn


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "brushpen":
        return _brushpen(p, rng)
    return _felttip(p, rng)


# ---------------------------------------------------------------- the twelve cases


def _rabbit():
    head = ring(128, 112, 34, 30, start=-90)
    body = arc(128, 180, 46, 44, -70, 250, points=40)
    feet = [ring(104, 222, 17, 7, start=180), ring(152, 222, 17, 7)]
    belly = ring(128, 188, 20, 24, start=-90)
    eyes = [dot(114, 104, 3, turns=1.5), dot(142, 104, 3, turns=1.5)]
    nose = line((123, 117), (133, 117), (128, 123), (123, 117))
    mouth = smooth((118, 129), (123, 133), (128, 128), (133, 133), (138, 129))
    whiskers = [line((108, 119), (78, 112)), line((108, 125), (78, 129)), line((148, 119), (178, 112)),
                line((148, 125), (178, 129))]  # fmt: skip
    ground = smooth((24, 231), (128, 232), (232, 230))
    ears = [smooth((113, 86), (104, 58), (100, 30), (108, 16), (118, 26), (123, 56), (125, 83)),
            smooth((111, 70), (108, 46), (110, 30)),
            smooth((133, 83), (138, 56), (146, 28), (157, 20), (160, 34), (151, 62), (144, 86)),
            smooth((141, 70), (146, 46), (153, 32))]  # fmt: skip
    return [head, body, *feet, belly, *eyes, nose, mouth, *whiskers, ground], ears


def _table():
    top = line((50, 130), (74, 104), (214, 104), (190, 130), (50, 130))
    apron = [line((50, 130), (50, 138), (190, 138), (190, 130)), line((190, 138), (214, 112), (214, 104))]
    vase = smooth((100, 118), (97, 104), (103, 92), (102, 82), (116, 82), (115, 92), (121, 104), (118, 118),
                  (100, 118), per=8)  # fmt: skip
    sprigs = [smooth((108, 82), (104, 66), (96, 56)), smooth((111, 82), (114, 62), (122, 52))]
    book = [line((150, 122), (180, 122), (188, 112), (158, 112), (150, 122)), line((150, 122), (150, 126),
            (180, 126), (188, 116), (188, 112))]  # fmt: skip
    rug = ring(134, 210, 112, 20, start=180)
    legs = [line((54, 138), (54, 222), (61, 222), (61, 138)), line((180, 138), (180, 222), (187, 222), (187, 138)),
            line((80, 138), (80, 196), (86, 196), (86, 138)), line((205, 121), (205, 196), (211, 196), (211, 114))]  # fmt: skip
    return [top, *apron, vase, *sprigs, *book, rug], legs


def _guitar():
    outline = [(128, 120), (154, 126), (160, 146), (150, 166), (168, 184), (168, 214), (128, 236), (88, 214),
               (88, 184), (106, 166), (96, 146), (102, 126)]  # fmt: skip
    body = smooth(*[(128 + 1.25 * (x - 128), y) for x, y in outline], closed=True, per=8)
    hole = ring(128, 160, 13, start=-90)
    bridge = line((110, 208), (146, 208), (146, 215), (110, 215), (110, 208))
    strings = [line((x, 208), (x, 121)) for x in (122, 126, 130, 134)]
    neck = [line((118, 121), (118, 42)), line((138, 121), (138, 42))]
    head = line((118, 42), (113, 10), (143, 10), (138, 42), (118, 42))
    pegs = [line((113, 20), (105, 20)), line((115, 32), (107, 32)), line((143, 20), (151, 20)),
            line((141, 32), (149, 32))]  # fmt: skip
    frets = [line((118, y), (138, y)) for y in (64, 86, 106)]
    on_neck = [line((x, 120), (x, 42)) for x in (122, 126, 130, 134)]
    return [body, hole, bridge, *strings], [*neck, head, *pegs, *frets, *on_neck]


def _lighthouse():
    sides = [line((98, 200), (110, 100)), line((158, 200), (146, 100))]
    top_edge = line((110, 100), (146, 100))
    bands = [smooth((102, 166), (128, 170), (154, 166)), smooth((106, 134), (128, 138), (150, 134))]
    door = line((120, 200), (120, 186), (136, 186), (136, 200))
    window = ring(128, 116, 4, 6, points=16, start=-90)
    island = smooth((50, 204), (90, 199), (128, 200), (166, 199), (206, 204))
    rocks = [smooth((58, 203), (70, 190), (86, 188), (96, 199)), smooth((160, 199), (172, 188), (188, 190),
             (198, 203))]  # fmt: skip
    x = np.linspace(12, 244, 70)
    waves = [np.column_stack([x, y + 3 * np.sin(x / 8 + ph)]) for y, ph in ((220, 0.0), (238, 2.0))]
    gallery = line((102, 100), (154, 100), (154, 94), (102, 94), (102, 100))
    rail = line((105, 94), (105, 86), (151, 86), (151, 94))
    lantern = [line((114, 86), (114, 62), (142, 62), (142, 86)), line((128, 86), (128, 62))]
    roof = smooth((110, 62), (118, 50), (128, 44), (138, 50), (146, 62))
    eave = line((110, 62), (146, 62))
    finial = line((128, 44), (128, 34))
    beams = [line((150, 70), (196, 56)), line((150, 78), (196, 90)), line((106, 70), (60, 56)),
             line((106, 78), (60, 90))]  # fmt: skip
    return [*sides, top_edge, *bands, door, window, island, *rocks, *waves], [gallery, rail, *lantern, roof, eave,
                                                                             finial, *beams]  # fmt: skip


def _hills_kite():
    hills = [smooth((0, 182), (50, 160), (100, 167), (128, 181)), smooth((128, 181), (170, 164), (220, 160),
             (256, 172))]  # fmt: skip
    ground = smooth((0, 228), (128, 226), (256, 229))
    grass = [line((30, 228), (27, 216)), line((37, 228), (39, 214)), line((196, 229), (193, 218)),
             line((203, 229), (206, 216)), line((118, 227), (116, 218)), line((124, 227), (127, 217))]  # fmt: skip
    bush = smooth((70, 227), (66, 214), (76, 204), (90, 206), (98, 216), (96, 227), per=8)
    daisies = [line((150, 227), (150, 212)), ring(150, 208, 4, points=14), line((166, 228), (166, 216)),
               ring(166, 212, 4, points=14), line((230, 229), (230, 215)), ring(230, 211, 4, points=14)]  # fmt: skip
    kite = line((164, 26), (194, 56), (166, 104), (134, 56), (164, 26))
    spars = [line((164, 26), (166, 104)), line((134, 56), (194, 56))]
    tail = smooth((166, 104), (176, 122), (164, 138), (176, 154), (168, 170))
    bows = [line((164, 118), (182, 128), (182, 116), (164, 128), (164, 118)),
            line((162, 148), (180, 158), (180, 146), (162, 158), (162, 148))]  # fmt: skip
    string = smooth((158, 74), (126, 104), (96, 134), (70, 160))
    return [*hills, ground, *grass, bush, *daisies], [kite, *spars, tail, *bows, string]


def _path_mailbox():
    horizon = [smooth((0, 118), (40, 114), (98, 117)), smooth((160, 116), (210, 112), (256, 115))]
    cottage = [line((112, 118), (112, 102), (146, 102), (146, 118)), line((107, 104), (129, 88), (151, 104)),
               line((125, 118), (125, 108), (133, 108), (133, 118))]  # fmt: skip
    path = [smooth((60, 256), (96, 196), (116, 148), (124, 120)), smooth((196, 256), (160, 196), (140, 148),
            (134, 120))]  # fmt: skip
    bush = smooth((24, 160), (18, 144), (30, 132), (46, 134), (58, 126), (72, 136), (74, 152), (68, 160), (24, 160),
                  per=8)  # fmt: skip
    grass = [line((40, 210), (37, 198)), line((47, 210), (49, 196)), line((226, 196), (223, 184)),
             line((233, 196), (235, 183))]  # fmt: skip
    box = np.vstack([line((168, 172), (168, 154)), arc(180, 154, 12, 12, 180, 270, points=8)[1:],
                     line((180, 142), (206, 142)), arc(206, 154, 12, 12, 270, 360, points=8)[1:],
                     line((218, 154), (218, 172), (168, 172))])  # fmt: skip
    door = line((208, 143), (208, 172))
    flag = line((178, 150), (178, 124), (194, 124), (194, 134), (178, 134))
    post = [line((188, 172), (188, 228)), line((197, 172), (197, 228))]
    return [*horizon, *cottage, *path, bush, *grass], [box, door, flag, *post]


def _owl():
    body = np.vstack([smooth((90, 82), (84, 120), (90, 160), (106, 184), (128, 190), (150, 184), (166, 160),
                             (172, 120), (166, 82)),
                      line((166, 82), (164, 50), (144, 68))[1:],
                      smooth((144, 68), (128, 65), (112, 68))[1:],
                      line((112, 68), (92, 50), (90, 82))[1:]])  # fmt: skip
    beak = line((122, 110), (134, 110), (128, 124), (122, 110))
    wings = [smooth((94, 116), (100, 150), (118, 174)), smooth((162, 116), (156, 150), (138, 174))]
    belly = [arc(118, 142, 6, 4, 20, 160, points=8), arc(138, 142, 6, 4, 20, 160, points=8),
             arc(128, 156, 6, 4, 20, 160, points=8)]  # fmt: skip
    feet = [line((x, 186), (x + dx, 197)) for x, dx in ((110, -3), (116, 0), (122, 3), (134, -3), (140, 0),
            (146, 3))]  # fmt: skip
    branch = [line((26, 196), (230, 200)), line((26, 208), (230, 211))]
    twig = [line((200, 200), (222, 176)), smooth((222, 176), (236, 168), (242, 160), (230, 162), (222, 176))]
    eyes = [ring(106, 94, 14, start=-90), ring(150, 94, 14, start=-90), dot(108, 96, 5), dot(148, 96, 5)]
    return [body, beak, *wings, *belly, *feet, *branch, *twig], eyes


def _cactus():
    column = np.vstack([line((108, 190), (108, 76)), arc(128, 76, 20, 20, 180, 360)[1:], line((148, 76),
                        (148, 190))[1:]])  # fmt: skip
    ribs = [smooth((119, 188), (118, 110), (122, 62)), smooth((137, 188), (138, 110), (134, 62))]
    spines = [line((112, 100), (106, 96)), line((144, 92), (150, 88)), line((112, 170), (106, 168)),
              line((144, 160), (150, 156)), line((128, 62), (128, 54))]  # fmt: skip
    pot = [line((88, 190), (168, 190), (168, 202), (88, 202), (88, 190)), line((94, 202), (102, 236), (154, 236),
           (162, 202))]  # fmt: skip
    table = line((24, 237), (232, 237))
    left = np.vstack([smooth((108, 158), (88, 158), (74, 150), (70, 134), (70, 104)),
                      arc(78, 104, 8, 8, 180, 360, points=10)[1:],
                      smooth((86, 104), (86, 128), (90, 138), (98, 142), (108, 142))[1:]])  # fmt: skip
    right = np.vstack([smooth((148, 128), (168, 128), (180, 120), (184, 106), (184, 84)),
                       arc(176, 84, 8, 8, 0, -180, points=10)[1:],
                       smooth((168, 84), (168, 104), (164, 110), (158, 114), (148, 114))[1:]])  # fmt: skip
    arm_spines = [line((70, 124), (64, 122)), line((184, 98), (190, 96))]
    return [column, *ribs, *spines, *pot, table], [left, right, *arm_spines]


def _candle():
    sides = [line((110, 96), (110, 190)), line((146, 96), (146, 190))]
    top = ring(128, 96, 18, 5, start=180)
    bottom = arc(128, 190, 18, 5, 0, 180)
    wick = smooth((128, 94), (127, 88), (129, 82))
    drips = [smooth((114, 100), (113, 114), (116, 120), (119, 114), (120, 101)), smooth((138, 101), (139, 108),
             (142, 112), (144, 106), (144, 99))]  # fmt: skip
    saucer = ring(128, 196, 52, 11, start=180)
    handle = smooth((178, 194), (196, 186), (206, 196), (198, 208), (178, 204))
    table = line((20, 224), (236, 224))
    flame = smooth((128, 82), (138, 74), (140, 60), (134, 44), (128, 32), (122, 44), (116, 60), (118, 74), (128, 82),
                   per=8)  # fmt: skip
    inner = smooth((128, 79), (133, 72), (133, 62), (128, 52), (123, 62), (123, 72), (128, 79), per=8)
    glow = [line((106, 52), (96, 47)), line((150, 52), (160, 47)), line((108, 72), (98, 74)),
            line((148, 72), (158, 74))]  # fmt: skip
    return [*sides, top, bottom, wick, *drips, saucer, handle, table], [flame, inner, *glow]


def _sandcastle():
    def tower(x0):
        return line((x0, 152), (x0, 120), (x0 + 6, 120), (x0 + 6, 112), (x0 + 12, 112), (x0 + 12, 120), (x0 + 20, 120),
                    (x0 + 20, 112), (x0 + 26, 112), (x0 + 26, 120), (x0 + 32, 120), (x0 + 32, 152))  # fmt: skip

    wall = line((82, 152), (88, 152), (88, 146), (94, 146), (94, 152), (100, 152), (100, 146), (106, 146), (106, 152),
                (112, 152))  # fmt: skip
    sides = [line((44, 210), (44, 152), (50, 152)), line((144, 152), (150, 152), (150, 210))]
    door = np.vstack([line((88, 210), (88, 190)), arc(97, 190, 9, 9, 180, 360, points=12)[1:], line((106, 190),
                      (106, 210))[1:]])  # fmt: skip
    windows = [line((61, 132), (61, 124), (71, 124), (71, 132), (61, 132)), line((123, 132), (123, 124), (133, 124),
               (133, 132), (123, 132))]  # fmt: skip
    flag = [line((66, 112), (66, 90)), line((66, 90), (82, 95), (66, 100))]
    sand = smooth((0, 212), (128, 211), (256, 213))
    x1, x2 = np.linspace(0, 38, 14), np.linspace(158, 256, 30)
    sea = [np.column_stack([x1, 138 + 2.5 * np.sin(x1 / 7)]), np.column_stack([x2, 138 + 2.5 * np.sin(x2 / 7)])]
    bucket = line((182, 170), (190, 211), (218, 211), (226, 170))
    rim = ring(204, 170, 22, 6, start=180)
    band = smooth((185, 186), (204, 189), (223, 186))
    handle = arc(204, 172, 23, 28, 180, 360, points=20)
    return [tower(50), tower(112), wall, *sides, door, *windows, *flag, sand, *sea], [bucket, rim, band, handle]


def _lake_mountains():
    horizon = line((0, 146), (256, 146))
    lake = ring(128, 180, 104, 28, start=180)
    ripples = [line((86, 170), (110, 170)), line((140, 176), (170, 176)), line((100, 190), (126, 190)),
               line((150, 194), (168, 194))]  # fmt: skip
    reeds = [smooth((30, 222), (28, 196), (24, 176)), smooth((38, 224), (38, 196), (40, 172)),
             smooth((46, 222), (48, 200), (54, 184))]  # fmt: skip
    tails = [ring(24, 174, 3, 7, points=16, rot=-10), ring(40, 170, 3, 7, points=16)]
    shore = [line((182, 226), (180, 216)), line((190, 228), (192, 215)), line((220, 222), (218, 212)),
             line((228, 224), (231, 212))]  # fmt: skip
    peaks = line((0, 120), (36, 84), (66, 112), (108, 54), (146, 104), (184, 68), (218, 110), (238, 92), (256, 106))
    caps = [line((24, 96), (30, 100), (36, 94), (42, 100), (48, 96)),
            line((94, 73), (100, 78), (108, 71), (115, 78), (122, 72)),
            line((172, 80), (178, 85), (185, 79), (191, 85), (196, 80))]  # fmt: skip
    return [horizon, lake, *ripples, *reeds, *tails, *shore], [peaks, *caps]


def _park_bench():
    ground = smooth((0, 200), (128, 198), (256, 201))
    bush = smooth((14, 199), (8, 184), (18, 170), (34, 170), (42, 160), (58, 164), (66, 178), (64, 199), per=8)
    trunk = [line((206, 199), (208, 140)), line((222, 199), (220, 140))]
    crown = smooth((208, 142), (186, 136), (178, 114), (190, 92), (212, 80), (236, 88), (248, 110), (242, 134),
                   (220, 142), per=8)  # fmt: skip
    path = [smooth((150, 256), (158, 226), (166, 201)), smooth((226, 256), (206, 226), (190, 201))]
    grass = [line((96, 199), (93, 189)), line((102, 199), (104, 188)), line((40, 230), (37, 220)),
             line((46, 230), (48, 219))]  # fmt: skip
    seat = line((70, 166), (150, 166), (150, 173), (70, 173), (70, 166))
    backrest = [line((72, 136), (148, 136), (148, 143), (72, 143), (72, 136)), line((72, 150), (148, 150), (148, 157),
                (72, 157), (72, 150))]  # fmt: skip
    posts = [line((80, 143), (80, 150)), line((80, 157), (80, 166)), line((140, 143), (140, 150)),
             line((140, 157), (140, 166))]  # fmt: skip
    legs = [line((78, 173), (76, 199)), line((142, 173), (144, 199))]
    return [ground, bush, *trunk, crown, *path, *grass], [seat, *backrest, *posts, *legs]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "brushpen_rabbit_ears": ("brushpen", "part", "give the rabbit two long ears", 601, _rabbit),
    "brushpen_table_legs": ("brushpen", "part", "the table needs its four legs", 602, _table),
    "brushpen_guitar_neck": ("brushpen", "part", "finish the guitar with its neck and headstock", 603, _guitar),
    "brushpen_lighthouse_top": ("brushpen", "part", "put the lamp room on top of the lighthouse", 604, _lighthouse),
    "brushpen_hills_kite": ("brushpen", "new object", "draw a kite flying over the hills", 605, _hills_kite),
    "brushpen_path_mailbox": ("brushpen", "new object", "add a mailbox beside the path", 606, _path_mailbox),
    "felttip_owl_eyes": ("felttip", "part", "give the owl two big eyes", 701, _owl),
    "felttip_cactus_arms": ("felttip", "part", "add arms to the cactus", 702, _cactus),
    "felttip_candle_flame": ("felttip", "part", "light the candle - draw its flame", 703, _candle),
    "felttip_sandcastle_bucket": ("felttip", "new object", "draw a bucket next to the sandcastle", 704, _sandcastle),
    "felttip_lake_mountains": ("felttip", "new object", "add some mountains behind the lake", 705, _lake_mountains),
    "felttip_park_bench": ("felttip", "new object", "put a bench in the park", 706, _park_bench),
}


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_fifth_practice_cases.py",
        ("fifth held-out", "fifth held-out"),
        "practice_cases_fifth",
    )


if __name__ == "__main__":
    main()

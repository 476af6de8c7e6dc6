"""Write a thirteenth held-out practice set of line drawings in two new hands (watercolour brush, engraver).

    python tools/make_thirteenth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_thirteenth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports, with the eighth set's ``_slow`` wander and ``_chain``, and
the eleventh set's ``_round_off`` smoothing and ``_tuft``), for
``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``watercolour`` -- 5-unit cobalt blue (#2a5caa) lines at opacity 0.7 from a loaded round brush, soft
                     and wobbly: every line is smoothed (its corners rounded off over a couple of
                     units) and wanders slowly by about a unit and a quarter (with a smaller ripple
                     of a third of a unit on top), and the brush puts down more paint where it lands:
                     one SVG path cannot change its width along its length, so each stroke over 4
                     units starts with a short second stroke (5-9 units long) laid over its first
                     stretch a unit or so to one side, fading into it, which reads as a thicker,
                     darker start where the two translucent strokes overlap; eyes and buttons are
                     single dabs of the brush;
* ``engraver``    -- 1.2-unit black (#000) lines from a fine engraving burin, crisp and very regular:
                     straight lines stay straight and corners sharp (no smoothing, a wander of only
                     about a tenth of a unit), and every long curve (a smooth stroke over 45 units
                     that turns through more than 45 degrees with no sharp corner) is doubled by a
                     parallel line 1.5 units inside it (towards the middle of the curve's own
                     points), the inner line of an open curve stopping 2 units short of each end.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (one standing on the drawing's ground next to something, one held by a figure, one
inside a drawn thing, one placed by "above", one in a count), drawn in the same hand where the
author would put it. The subjects are a unicorn, a wall clock, a scarecrow's field, a goat by a
cart, a spider, a mountain climber, a bathtub, a bus, a snowman, a fireplace, a bird's nest and a
key. The case ids (``thirteenth_01`` ... ``thirteenth_12``) are opaque, so that a reader of an
eval's listing does not learn the subjects from the folder names. The drawings were authored for
this held-out set by a helper who did not read the project's guide or shape-drawing code (src/), its
docs, its tests' expectations, nor any scores or eval results on the other practice sets, so they
carry the author's own idea of each part, not the program's; each was checked by eye from a
rendering of its partial and full drawing.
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
from make_eleventh_practice_cases import _round_off, _tuft  # noqa: E402
from make_style_practice_cases import (  # noqa: E402
    _arclen,
    _normals,
    _resample,
    _span,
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
    "watercolour": {"width": 5.0, "color": "#2a5caa", "opacity": 0.7, "step": 2.0},
    "engraver": {"width": 1.2, "color": "#000", "opacity": None, "step": 1.5},
}

HAND_WORDS = {
    "watercolour": "watercolour round brush (5-unit #2a5caa lines at opacity 0.7, soft wobbly smoothed curves, "
                   "each stroke starting thicker and darker where a short second stroke overlaps its first few "
                   "units, dabs for eyes and buttons)",
    "engraver": "engraver's burin (1.2-unit black lines, very regular and crisp, straight lines and sharp "
                "corners, long curves doubled by a parallel line 1.5 units inside)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _watercolour(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["watercolour"]["step"]
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    total = _arclen(q)[-1]
    if total < 3.0:  # a dab of the brush
        return [q[[0, -1]] + rng.normal(0.0, 0.2, (2, 2))]
    closed = is_closed(p)
    q = _round_off(q, 1.6, closed) if len(q) > 12 else q
    q = q + _slow(q, rng, 1.3, (30.0, 70.0)) + _slow(q, rng, 0.35, (8.0, 16.0))
    out = [_resample(q, step)]
    if total > 4.0:  # the loaded brush lands: more paint over the first few units
        k = min(rng.uniform(5.0, 9.0), 0.45 * total)
        start = _resample(_span(q, 0.0, k), 1.0)
        if len(start) > 2:
            fade = np.linspace(1.0, 0.0, len(start))[:, None]
            side = rng.choice([-1.0, 1.0]) * rng.uniform(0.8, 1.4)
            out.append(start + _normals(start) * side * fade)
    return out


def _long_curve(p: np.ndarray) -> bool:
    """A smooth stroke over 45 units that turns through more than 45 degrees with no sharp corner."""
    q = _resample(p, 2.0)
    if len(q) < 4 or _arclen(q)[-1] < 45.0:
        return False
    d = np.diff(q, axis=0)
    d = d[np.linalg.norm(d, axis=1) > 1e-6]
    a = np.arctan2(d[:, 1], d[:, 0])
    turn = np.abs((np.diff(a) + np.pi) % (2 * np.pi) - np.pi)
    return bool(turn.max() < np.radians(30.0) and turn.sum() > np.radians(45.0))


def _engraver(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["engraver"]["step"]
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    q = q + _slow(q, rng, 0.12, (40.0, 90.0))
    out = [_resample(q, step)]
    if _long_curve(p):
        n = _normals(q)
        c = q.mean(axis=0)
        sign = -1.0 if np.linalg.norm(q + n - c, axis=1).mean() > np.linalg.norm(q - c, axis=1).mean() else 1.0
        inner = q + n * 1.5 * sign
        if not is_closed(p):
            inner = _span(inner, 2.0, _arclen(inner)[-1] - 2.0)
        out.append(_resample(inner, step))
    return out


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "watercolour":
        return _watercolour(p, rng)
    return _engraver(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _dab(x, y) -> np.ndarray:
    """A single touch of the brush (an eye, a button)."""
    return line((x, y), (x + 1.0, y + 0.6))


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


def _digit(ch: str, x, y) -> np.ndarray:
    """A small clock numeral, 6 wide and 10 tall, its top left corner at (x, y)."""
    if ch == "1":
        return line((x, y + 2), (x + 2, y), (x + 2, y + 10))
    if ch == "2":
        return _chain(smooth((x, y + 2), (x + 3, y), (x + 6, y + 2), (x + 5, y + 5), (x, y + 10), per=6),
                      line((x, y + 10), (x + 6, y + 10)))  # fmt: skip
    if ch == "3":
        return _chain(smooth((x, y + 1), (x + 3, y), (x + 6, y + 2), (x + 3, y + 5), per=6),
                      smooth((x + 3, y + 5), (x + 6, y + 7), (x + 3, y + 10), (x, y + 9), per=6))  # fmt: skip
    if ch == "6":
        return smooth((x + 5, y), (x + 1, y + 3), (x, y + 7), (x + 3, y + 10), (x + 6, y + 7), (x + 3, y + 5),
                      (x, y + 7), per=6)  # fmt: skip
    return smooth((x + 6, y + 3), (x + 3, y + 5), (x, y + 3), (x + 3, y), (x + 6, y + 3), (x + 5, y + 7),
                  (x + 1, y + 10), per=6)  # fmt: skip


def _ellipse_y(cx, cy, rx, ry, x) -> float:
    """The lower edge of an ellipse at ``x``."""
    return cy + ry * np.sqrt(max(0.0, 1 - ((x - cx) / rx) ** 2))


# ---------------------------------------------------------------- the twelve cases


def _unicorn():
    ground = smooth((8, 216), (90, 213), (170, 216), (248, 214))
    cx, cy, rx, ry = 112.0, 140.0, 50.0, 25.0
    body = ring(cx, cy, rx, ry, points=40)
    neck = [smooth((150, 122), (164, 98), (176, 73)), smooth((158, 152), (176, 126), (190, 101))]
    head = smooth((176, 73), (190, 68), (204, 80), (216, 96), (212, 105), (200, 105), (190, 101))
    ear = line((176, 74), (172, 57), (182, 70))
    eye = _dab(194, 81)
    nostril = _dab(210, 99)
    legs = []
    for x in (74.0, 92.0, 132.0, 148.0):
        top = _ellipse_y(cx, cy, rx, ry, x) - 2
        legs.append(line((x, top), (x + 1, 212), (x + 9, 212), (x + 8, top + 1)))
    tail = [smooth((62, 134), (48, 140), (40, 160), (44, 186)), smooth((62, 138), (54, 156), (56, 178))]
    mane = [smooth((172, 70), (164, 78), (166, 88), (156, 96), (158, 106), (148, 112), (150, 122)),
            smooth((170, 80), (160, 92), (152, 104))]  # fmt: skip
    kept = [ground, body, *neck, head, ear, eye, nostril, *legs, *tail, *mane]

    def left(t):
        return np.array([186 + 20 * t, 70 - 34 * t])

    def right(t):
        return np.array([195 + 11 * t, 73 - 37 * t])

    horn = line(left(0), (206, 36), right(0))
    twist = [line(left(t), right(t + 0.1)) for t in (0.2, 0.45, 0.68)]
    return kept, [horn, *twist]


def _clock():
    c = np.array([128.0, 136.0])
    hanger = ring(128, 60, 6, points=14)
    case = ring(128, 136, 72, points=64)
    face = ring(128, 136, 64, points=60)
    ticks = []
    for h in range(12):
        if h % 3 == 0:
            continue
        a = np.radians(-90 + 30 * h)
        d = np.array([np.cos(a), np.sin(a)])
        ticks.append(line(c + d * 52, c + d * 60))
    numerals = [_digit("1", 119, 84), _digit("2", 125, 84), _digit("3", 174, 131), _digit("6", 125, 178),
                _digit("9", 77, 131)]  # fmt: skip
    kept = [hanger, case, face, *ticks, *numerals]

    def hand(deg, length, half):
        d = np.array([np.cos(np.radians(deg)), np.sin(np.radians(deg))])
        n = np.array([-d[1], d[0]])
        return line(c - d * 8, c + d * 10 + n * half, c + d * length, c + d * 10 - n * half, c - d * 8)

    return kept, [hand(210, 30, 3.5), hand(-30, 46, 2.5), ring(128, 136, 3.5, points=12)]


def _scarecrow():
    ground = smooth((6, 212), (80, 209), (160, 212), (250, 210))
    tufts = [_tuft(24, 211, 13), _tuft(140, 211, 12), _tuft(244, 210, 12)]
    post = [line((92, 86), (92, 211)), line((100, 86), (100, 211))]
    head = ring(96, 70, 16, 18, points=30)
    hat = [line((68, 57), (124, 54)), line((80, 56), (84, 34), (106, 32), (110, 55))]
    eyes = [_dab(89, 67), _dab(103, 67)]
    mouth = line((86, 78), (106, 78))
    stitches = [line((x, 75), (x, 81)) for x in (90, 96, 102)]
    shirt = [line((80, 100), (44, 100), (44, 118), (80, 118)), line((112, 100), (148, 100), (148, 118), (112, 118)),
             line((80, 100), (112, 100)), line((80, 118), (78, 162), (86, 156), (94, 164), (102, 156), (110, 164),
                                               (116, 158), (112, 118))]  # fmt: skip
    patch = rect(100, 132, 110, 144)
    straw = [line((44, 103), (34, 98)), line((44, 109), (31, 110)), line((44, 115), (35, 122)),
             line((148, 103), (158, 98)), line((148, 109), (161, 110)), line((148, 115), (157, 122))]  # fmt: skip
    kept = [ground, *tufts, *post, head, *hat, *eyes, mouth, *stitches, *shirt, patch, *straw]
    stack = _chain(smooth((160, 210), (164, 178), (180, 152), (200, 144), (220, 152), (234, 178), (238, 210)),
                   line((238, 210), (160, 210)))  # fmt: skip
    strands = [smooth((174, 200), (176, 182), (184, 166)), smooth((196, 204), (196, 184), (200, 162)),
               smooth((220, 202), (220, 182), (214, 164)), smooth((186, 150), (194, 156), (204, 152))]  # fmt: skip
    return kept, [stack, *strands]


def _goat_cart():
    ground = line((6, 206), (250, 206))
    box = rect(18, 128, 106, 166)
    planks = [line((18, 141), (106, 141)), line((18, 154), (106, 154))]
    hay = smooth((22, 128), (36, 118), (52, 122), (66, 114), (82, 120), (100, 116), (104, 128))
    wheel = [ring(60, 180, 26, points=40), ring(60, 180, 5, points=12)]
    spokes = [line((60 + 5 * np.cos(a), 180 + 5 * np.sin(a)), (60 + 26 * np.cos(a), 180 + 26 * np.sin(a)))
              for a in np.radians(np.arange(0, 360, 45))]  # fmt: skip
    shaft = line((106, 158), (132, 164))
    body = smooth((150, 132), (180, 126), (206, 128), (214, 140), (210, 156), (190, 164), (160, 164), (144, 154),
                  (144, 140), closed=True, per=8)  # fmt: skip
    legs = [line((x, 161), (x, 205), (x + 5, 205), (x + 5, 162)) for x in (152, 166, 194, 206)]
    neck = [smooth((204, 128), (210, 112), (216, 98)), smooth((214, 146), (226, 130), (232, 118))]
    head = smooth((216, 98), (224, 94), (232, 100), (240, 110), (240, 118), (232, 120), (226, 116))
    beard = smooth((232, 120), (232, 130), (228, 138))
    ear = line((218, 102), (204, 108), (220, 106))
    eye = ring(226, 103, 1.4, points=8)
    tail = line((146, 136), (138, 126), (143, 124))
    kept = [ground, box, *planks, hay, *wheel, *spokes, shaft, body, *legs, *neck, head, beard, ear, eye, tail]
    horns = [
        _chain(smooth((216, 98), (212, 84), (204, 74), (194, 72), per=8),
               smooth((194, 72), (204, 80), (212, 90), (221, 96), per=8)),
        _chain(smooth((222, 96), (220, 82), (212, 70), (202, 66), per=8),
               smooth((202, 66), (212, 74), (220, 84), (226, 95), per=8)),
    ]  # fmt: skip
    ridges = [line((208, 78), (212, 86)), line((214, 76), (219, 82))]
    return kept, [*horns, *ridges]


def _spider():
    web = [line((4, 4), (70, 6)), line((4, 4), (56, 44)), line((4, 4), (8, 70)),
           smooth((30, 5), (24, 20), (6, 28)), smooth((52, 6), (44, 30), (24, 46), (7, 50))]  # fmt: skip
    thread = line((128, 4), (128, 96))
    head = ring(128, 108, 14, 12, points=26)
    abdomen = ring(128, 150, 26, 30, points=40)
    mark = smooth((122, 140), (128, 134), (134, 140), (128, 160), (122, 140), per=6)
    eyes = [_dab(123, 105), _dab(132, 105)]
    kept = [*web, thread, head, abdomen, mark, *eyes]
    legs = []
    for (sx, sy), knee, foot in (((117, 101), (92, 76), (70, 96)), ((115, 106), (82, 92), (58, 122)),
                                 ((115, 112), (84, 118), (60, 152)), ((118, 117), (96, 140), (80, 178))):  # fmt: skip
        legs.append(smooth((sx, sy), knee, foot, per=8))
        legs.append(smooth((256 - sx, sy), (256 - knee[0], knee[1]), (256 - foot[0], foot[1]), per=8))
    return kept, legs


def _climber():
    mountain = line((6, 232), (64, 164), (88, 182), (140, 112), (184, 170), (204, 156), (250, 232))
    snow = line((119, 140), (128, 134), (136, 142), (146, 132), (155, 132))
    cloud = smooth((30, 64), (32, 54), (44, 50), (52, 42), (66, 44), (72, 52), (82, 56), (78, 64), (30, 64),
                   per=6)  # fmt: skip
    figure = [line((133, 113), (140, 90), (147, 113)), line((140, 90), (140, 66)), ring(140, 58, 7, points=18),
              line((140, 72), (126, 86)), line((140, 72), (152, 62), (157, 51))]  # fmt: skip
    birds = [smooth((196, 60), (201, 56), (206, 60), (211, 56), (216, 60), per=4)]
    kept = [mountain, snow, cloud, *figure, *birds]
    pole = line((155, 62), (162, 8))
    flag = _chain(smooth((161.5, 12), (172, 8), (184, 14), (198, 10), per=8), line((198, 10), (198, 30)),
                  smooth((198, 30), (184, 34), (172, 28), (159.5, 32), per=8))  # fmt: skip
    return kept, [pole, flag]


def _bath():
    floor = line((6, 214), (250, 214))
    rim = _chain(arc(32, 124, 6, 6, 90, 270, points=8), line((32, 118), (224, 118)),
                 arc(224, 124, 6, 6, -90, 90, points=8), line((224, 130), (32, 130)))  # fmt: skip
    tub = smooth((38, 130), (42, 168), (72, 194), (184, 194), (214, 168), (218, 130))
    feet = [smooth((66, 192), (60, 204), (54, 212)), smooth((190, 192), (196, 204), (202, 212))]
    tap = [line((236, 214), (236, 80), (212, 80), (212, 92)), line((206, 92), (218, 92))]
    bubbles = [ring(x, y, r, points=14) for x, y, r in ((50, 110, 7), (64, 106, 6), (78, 111, 6), (168, 111, 6),
                                                        (182, 106, 7), (196, 111, 5))]  # fmt: skip
    mat = line((70, 214), (74, 220), (182, 220), (186, 214))
    kept = [floor, rim, tub, *feet, *tap, *bubbles, mat]
    duck = [
        smooth((108, 100), (124, 103), (140, 104), (154, 97), per=8),
        line((154, 97), (147, 117)),
        smooth((108, 100), (102, 108), (104, 117), per=6),
        ring(114, 88, 11, points=22),
        line((103, 86), (92, 91), (104, 93)),
        _dab(111, 85),
        smooth((124, 108), (134, 112), (142, 106), per=6),
    ]
    return kept, duck


def _bus():
    road = line((6, 204), (250, 204))
    body = _chain(
        line((38, 78), (220, 78)), arc(220, 90, 12, 12, -90, 0, points=6), line((232, 90), (232, 176)),
        arc(224, 176, 8, 8, 0, 90, points=4), line((224, 184), (222, 184)), arc(200, 184, 22, 22, 0, -180, points=16),
        line((178, 184), (88, 184)), arc(66, 184, 22, 22, 0, -180, points=16), line((44, 184), (34, 184)),
        arc(34, 176, 8, 8, 90, 180, points=4), line((26, 176), (26, 90)), arc(38, 90, 12, 12, 180, 270, points=6),
    )  # fmt: skip
    wheels = [ring(66, 186, 17, points=30), ring(66, 186, 6, points=12), ring(200, 186, 17, points=30),
              ring(200, 186, 6, points=12)]  # fmt: skip
    screen = rect(210, 88, 228, 132)
    door = [rect(152, 96, 174, 180), line((163, 96), (163, 180))]
    stripe = line((26, 146), (152, 146))
    light = ring(225, 164, 3.5, points=10)
    bumper = line((228, 180), (236, 180))
    sign = rect(210, 82, 228, 86)
    kept = [road, body, *wheels, screen, *door, stripe, light, bumper, sign]
    windows = [rect(x, 94, x + 24, 128) for x in (36, 64, 92, 120)]
    return kept, windows


def _snowman():
    ground = smooth((8, 220), (80, 216), (170, 219), (248, 216))
    balls = [ring(128, 182, 38, 34, points=44), ring(128, 122, 28, 26, points=36), ring(128, 76, 20, 19, points=30)]
    hat = [line((104, 58), (152, 58)), line((112, 57), (114, 30), (142, 30), (144, 57))]
    face = [_dab(121, 71), _dab(135, 71), line((128, 79), (146, 83), (128, 85)), _dab(121, 88), _dab(128, 90),
            _dab(135, 88)]  # fmt: skip
    scarf = [smooth((108, 94), (128, 100), (148, 94)), line((140, 98), (146, 118), (136, 120))]
    buttons = [_dab(128, 112), _dab(128, 126), _dab(128, 140)]
    kept = [ground, *balls, *hat, *face, *scarf, *buttons]
    arms = [
        smooth((102, 116), (82, 104), (58, 88)), line((67, 94), (58, 80)), line((61, 90), (46, 90)),
        smooth((154, 116), (176, 106), (200, 92)), line((190, 98), (198, 83)), line((196, 94), (212, 95)),
    ]  # fmt: skip
    return kept, arms


def _fireplace():
    floor = line((6, 220), (250, 220))
    skirting = [line((6, 206), (46, 206)), line((210, 206), (250, 206))]
    mantel = rect(44, 112, 212, 122)
    sides = [line((60, 122), (60, 214)), line((196, 122), (196, 214))]
    hearth = rect(48, 214, 208, 220)
    opening = _chain(
        line((86, 214), (86, 162)), arc(128, 162, 42, 28, 180, 360, points=24), line((170, 162), (170, 214))
    )
    logs = [rect(98, 202, 158, 212), line((104, 200), (150, 188), (154, 196), (108, 208))]
    flames = [smooth((108, 196), (104, 176), (116, 160), (118, 178), (126, 150), (136, 176), (142, 164), (148, 182),
                     (146, 196), per=6)]  # fmt: skip
    candle = [rect(64, 86, 72, 112), leaf((68, 85), (68, 72), (0, 0), 2.5)]
    vase = smooth((182, 112), (178, 98), (184, 86), (182, 80), (194, 80), (192, 86), (198, 98), (194, 112), per=6)
    kept = [floor, *skirting, mantel, *sides, hearth, opening, *logs, *flames, *candle, vase]
    picture = [
        rect(94, 30, 162, 90),
        rect(100, 36, 156, 84),
        smooth((100, 72), (114, 60), (128, 68), (142, 56), (156, 66), per=8),
        ring(142, 46, 5, points=12),
        line((106, 30), (128, 15), (150, 30)),
        ring(128, 13, 1.5, points=8),
    ]
    return kept, picture


def _nest():
    branch = [smooth((0, 150), (60, 156), (120, 160), (200, 150), (252, 138)),
              smooth((0, 164), (60, 170), (120, 174), (200, 164), (252, 152))]  # fmt: skip
    twig = smooth((200, 152), (214, 122), (222, 96))
    leaves = [leaf((222, 97), (238, 64), (8, 2), 9), leaf((214, 122), (246, 112), (2, -8), 9),
              leaf((36, 155), (18, 122), (-8, 0), 9), leaf((236, 143), (252, 118), (6, 2), 8)]  # fmt: skip
    bowl = smooth((68, 118), (72, 138), (90, 154), (146, 154), (164, 138), (168, 118))
    rim = [smooth((68, 118), (92, 123), (118, 125), (144, 123), (168, 118)),
           smooth((70, 127), (92, 132), (118, 134), (144, 132), (166, 127))]  # fmt: skip
    twigs = [line((80, 140), (104, 148)), line((98, 148), (124, 139)), line((122, 148), (150, 140)),
             line((140, 146), (158, 136))]  # fmt: skip
    kept = [*branch, twig, *leaves, bowl, *rim, *twigs]
    eggs = []
    for cx in (96.0, 118.0, 140.0):
        bottom = 123.0 if cx != 118 else 125.0
        eggs.append(smooth((cx - 10, bottom), (cx - 9, 112), (cx - 4, 104), (cx + 4, 104), (cx + 9, 112),
                           (cx + 10, bottom), per=6))  # fmt: skip
    return kept, eggs


def _key():
    keyring = ring(36, 100, 15, points=32)
    bow = [ring(66, 128, 30, points=48), ring(62, 128, 11, points=24)]
    shaft = [line((95, 122), (214, 122), (214, 134), (95, 134))]
    collar = [rect(96, 118, 104, 138), rect(108, 120, 113, 136)]
    groove = line((118, 128), (206, 128))
    kept = [keyring, *bow, *shaft, *collar, groove]
    teeth = line((158, 134), (158, 150), (165, 150), (167, 143), (175, 143), (177, 156), (186, 156), (188, 146),
                 (196, 146), (198, 158), (207, 158), (209, 148), (214, 148), (214, 134))  # fmt: skip
    return kept, [teeth]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "thirteenth_01": ("watercolour", "part", "a unicorn without its horn is just a horse lol, add the horn", 2001,
                      _unicorn),
    "thirteenth_02": ("engraver", "part", "the clock has no hands. can you set it to ten past ten?", 2101, _clock),
    "thirteenth_03": ("watercolour", "new object", "put a haystack in the field next to the scarecrow", 2002,
                      _scarecrow),
    "thirteenth_04": ("engraver", "part", "the goat standing by the cart is supposed to have horns - the curvy kind",
                      2102, _goat_cart),
    "thirteenth_05": ("watercolour", "part", "draw all 8 legs on the spider please", 2003, _spider),
    "thirteenth_06": ("engraver", "new object", "he made it to the top! give him a flag to hold up", 2103, _climber),
    "thirteenth_07": ("watercolour", "new object", "could there be a rubber duck floating in the bath?", 2004, _bath),
    "thirteenth_08": ("engraver", "part", "add the windows down the side of the bus, four of them", 2104, _bus),
    "thirteenth_09": ("watercolour", "part", "my snowman needs arms (just two sticks is fine)", 2005, _snowman),
    "thirteenth_10": ("engraver", "new object", "hang a framed picture on the wall above the fireplace", 2105,
                      _fireplace),
    "thirteenth_11": ("watercolour", "new object", "can you put three eggs in the nest?", 2006, _nest),
    "thirteenth_12": ("engraver", "part", "this key has no teeth, it won't open anything", 2106, _key),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_thirteenth_practice_cases.py",
        ("thirteenth held-out", "thirteenth held-out"),
        "practice_cases_thirteenth",
    )


if __name__ == "__main__":
    main()

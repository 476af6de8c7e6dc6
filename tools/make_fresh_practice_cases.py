"""Write a second held-out practice set of line drawings in two new hands (crayon, fineliner).

    python tools/make_fresh_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_fresh

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives and stroke-path helpers
this script imports), for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``crayon``    -- 8-unit red-brown (#b5462a) lines at opacity 0.7, jagged (an unsmoothed jitter across
                   the line on top of a slow drift), and some strokes gone over as two nearby passes;
* ``fineliner`` -- 1-unit near-black (#111) lines, each intended stroke broken at its sharp corners and
                   drawn as several short, overlapping, slightly misaligned dashes of about 12-30 units, with
                   small overshoots past the ends and corners.

Eight cases hold out a part of a drawn object (car wheels, snail shell, cat ears, pumpkin face,
chair back legs, lamp shade, bird wings, steam over a cup); four hold out a whole new object the
prompt asks for (a moon above a house, a cloud next to the sun, a fence next to a house, a star on
a christmas tree), drawn in the same hand where the author would put it. The drawings were
authored for this held-out set by a helper who did not read the project's guide or shape-drawing
code (src/) nor any scores on the other practice sets, so they carry the author's own idea of
each part, not the program's. Deterministic: a fixed seed per case; full.svg is exactly the
partial strokes followed by the held-out strokes.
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
    twice,
    write_set_from_argv,
)

HANDS = {
    "crayon": {"width": 8.0, "color": "#b5462a", "opacity": 0.7, "step": 2.5},
    "fineliner": {"width": 1.0, "color": "#111", "opacity": None, "step": 2.0},
}

HAND_WORDS = {
    "crayon": "crayon (8-unit #b5462a lines at opacity 0.7, jagged, some strokes drawn as two nearby passes)",
    "fineliner": "fineliner (1-unit #111 lines drawn as short overlapping sketchy dashes, small overshoots)",
}

# ---------------------------------------------------------------- the two new hands


def _crayon(p: np.ndarray, twice_: bool, rng) -> list[np.ndarray]:
    """Thick and jagged: a slow drift plus an unsmoothed jitter across the line; some strokes twice."""
    step = HANDS["crayon"]["step"]
    q = _resample(p, 1.0)
    if is_closed(p):  # the crayon comes back round a little past where it began
        q = np.vstack([q, _span(q, 0.0, rng.uniform(3.0, 8.0))[1:]])
    passes = [q]
    if twice_:
        s = _arclen(q)[-1]
        second = _span(q, s * rng.uniform(0.0, 0.12), s * rng.uniform(0.82, 1.0))
        off = _drift(len(second), rng, 0.8, 30)[:, 0:1] + rng.choice([-1.0, 1.0]) * rng.uniform(2.2, 3.2)
        passes.append(second + _normals(second) * off)
    drawn = []
    for o in passes:
        o = _resample(o, step)
        jag = _normals(o) * rng.uniform(-1.1, 1.1, (len(o), 1))
        drawn.append(o + jag + _drift(len(o), rng, 1.0, 8))
    return drawn


def _split_at_corners(p: np.ndarray, degrees: float = 50.0) -> list[np.ndarray]:
    """A stroke cut where it turns sharply (a fineliner is lifted at corners)."""
    cuts = [0]
    for i in range(1, len(p) - 1):
        d_in, d_out = _unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])
        if np.dot(d_in, d_out) < np.cos(np.radians(degrees)):
            cuts.append(i)
    cuts.append(len(p) - 1)
    return [p[a : b + 1] for a, b in zip(cuts[:-1], cuts[1:]) if b > a]


def _extend(q: np.ndarray, a: float, b: float) -> np.ndarray:
    """Run a dense path on by a units before its start and b units past its end."""
    s = _arclen(q)
    k0 = min(len(q) - 1, int(np.searchsorted(s, min(3.0, s[-1]))))
    k1 = max(0, int(np.searchsorted(s, max(s[-1] - 3.0, 0.0))) - 1)
    head = q[0] + _unit(q[0] - q[k0]) * a
    tail = q[-1] + _unit(q[-1] - q[k1]) * b
    return _resample(np.vstack([head, q, tail]), 1.0)


def _fineliner(p: np.ndarray, rng) -> list[np.ndarray]:
    """Thin and sketchy: short overlapping dashes along the stroke, small overshoots at ends and corners."""
    step = HANDS["fineliner"]["step"]
    closed_curve = is_closed(p) and len(_split_at_corners(p)) == 1
    pieces = [p] if closed_curve else _split_at_corners(p)
    drawn = []
    for piece in pieces:
        q = _resample(piece, 1.0)
        if closed_curve:  # round once, then a little past the start
            q = np.vstack([q, _span(q, 0.0, rng.uniform(3.0, 7.0))[1:]])
        else:
            q = _extend(q, rng.uniform(0.5, 2.0), rng.uniform(1.5, 3.5))
        total = _arclen(q)[-1]
        s0 = 0.0
        while s0 < total - 0.5:
            s1 = s0 + rng.uniform(12.0, 30.0)
            if s1 > total - 6.0:
                s1 = total
            dash = _resample(_span(q, s0, s1), step)
            t = np.linspace(-0.5, 0.5, len(dash))[:, None]
            off = rng.uniform(-0.7, 0.7) + rng.uniform(-1.4, 1.4) * t  # a little off, and a little askew
            drawn.append(dash + _normals(dash) * off + rng.uniform(-0.2, 0.2, dash.shape))
            if s1 >= total:
                break
            s0 = s1 - rng.uniform(2.0, 5.0)  # the next dash starts back over the end of this one
    return drawn


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    twice_ = isinstance(stroke, dict) and stroke.get("twice", False)
    p = np.asarray(stroke["pts"] if isinstance(stroke, dict) else stroke, dtype=float)
    if hand == "crayon":
        return _crayon(p, twice_, rng)
    return _fineliner(p, rng)


# ---------------------------------------------------------------- a couple more intents


def spiral(cx, cy, r0, r1, turns, start=90.0, points=None) -> np.ndarray:
    """A spiral from radius r0 to r1 over `turns` turns, starting at angle `start` (degrees, y down)."""
    n = points or int(40 * turns)
    t = np.radians(start) + np.linspace(0, 2 * np.pi * turns, n + 1)
    r = np.linspace(r0, r1, n + 1)
    return np.column_stack([cx + r * np.cos(t), cy + r * np.sin(t)])


def star(cx, cy, r_out, r_in, rot=-90.0) -> np.ndarray:
    """A five-pointed star outline, closed, its first point at angle `rot`."""
    a = np.radians(rot + np.arange(11) * 36.0)
    r = np.where(np.arange(11) % 2 == 0, r_out, r_in)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


# ---------------------------------------------------------------- the twelve cases


def _car():
    body = line((36, 192), (34, 170), (64, 162), (84, 132), (150, 132), (170, 162), (186, 166), (190, 192),
                (36, 192))  # fmt: skip
    windows = [line((84, 160), (96, 140), (116, 140), (116, 160), (84, 160)),
               line((124, 160), (124, 140), (144, 140), (158, 160), (124, 160))]  # fmt: skip
    door = line((120, 164), (120, 190))
    light = dot(182, 174, 3, turns=1.5)
    ground = smooth((8, 215), (90, 214), (170, 216), (248, 214))
    wheels = [twice(ring(72, 196, 18)), ring(72, 196, 4, points=12), ring(154, 196, 18), ring(154, 196, 4, points=12)]
    return [body, *windows, door, light, ground], wheels


def _snail():
    body = smooth((90, 209), (124, 201), (162, 199), (180, 190), (182, 172), (192, 162), (205, 168), (208, 186),
                  (204, 206), (186, 213), (124, 213), (90, 209), per=8)  # fmt: skip
    stalks = [line((190, 164), (182, 138)), line((199, 164), (206, 140))]
    eyes = [dot(182, 137, 3, turns=1.5), dot(206, 139, 3, turns=1.5)]
    smile = arc(200, 182, 6, 4, 20, 150)
    ground = smooth((12, 215), (100, 216), (180, 214), (246, 216))
    grass = [line((36, 215), (32, 202)), line((44, 215), (46, 200)), line((226, 215), (230, 203))]
    shell = twice(spiral(138, 166, 5, 34, 2.3, start=-30))
    return [body, *stalks, *eyes, smile, ground, *grass], [shell]


def _cat():
    head = ring(118, 140, 62, 54, start=-90)
    eyes = [ring(96, 126, 8, 11), ring(140, 126, 8, 11)]
    nose = line((112, 148), (124, 148), (118, 156), (112, 148))
    mouth = [smooth((118, 156), (116, 164), (108, 168), (101, 163)), smooth((118, 156), (120, 164), (128, 168),
             (135, 163))]  # fmt: skip
    whiskers = [line((90, 152), (46, 142)), line((90, 160), (42, 162)), line((92, 167), (48, 182)),
                line((146, 152), (190, 142)), line((146, 160), (194, 162)), line((144, 167), (188, 182))]  # fmt: skip
    ears = [twice(line((64, 114), (66, 66), (100, 88))), line((136, 88), (170, 66), (172, 114))]
    return [head, *eyes, nose, *mouth, *whiskers], ears


def _pumpkin():
    outline = ring(128, 164, 74, 56, start=-90)
    ribs = [arc(128, 164, 36, 55, 100, 260, points=20), arc(128, 164, 36, 55, -80, 80, points=20)]
    stem = line((120, 110), (116, 88), (132, 86), (134, 109))
    vine = smooth((134, 100), (150, 92), (162, 98), (156, 108))
    ground = smooth((10, 221), (100, 220), (180, 222), (246, 220))
    eyes = [line((90, 156), (104, 134), (114, 156), (90, 156)), line((142, 156), (152, 134), (166, 156), (142, 156))]
    nose = line((121, 174), (128, 163), (135, 174), (121, 174))
    mouth = np.vstack(
        [smooth((86, 182), (128, 190), (170, 182)),
         line((170, 182), (156, 203), (146, 195), (135, 208), (122, 195), (110, 205), (99, 195), (86, 182))[1:]]
    )  # fmt: skip
    return [outline, *ribs, stem, vine, ground], [*eyes, nose, twice(mouth)]


def _house_moon():
    walls = line((44, 150), (44, 214), (150, 214), (150, 150))
    roof = twice(line((34, 152), (97, 100), (160, 152), (34, 152)))
    chimney = line((126, 128), (126, 106), (140, 106), (140, 140))
    door = line((72, 214), (72, 180), (94, 180), (94, 214))
    window = line((112, 166), (134, 166), (134, 188), (112, 188), (112, 166))
    ground = smooth((6, 216), (120, 215), (200, 217), (250, 215))
    grass = [line((182, 216), (178, 204)), line((190, 216), (192, 202)), line((214, 216), (218, 205))]
    # a crescent opening to the right: the outer rim round the left, the inner rim back
    cx, cy, r = 150, 50, 24
    lower = np.array([cx + r * np.cos(np.radians(60)), cy + r * np.sin(np.radians(60))])
    ci = cx + 14.0  # the inner rim's centre, to the right
    ri = float(np.hypot(lower[0] - ci, lower[1] - cy))
    t_low = float(np.degrees(np.arctan2(lower[1] - cy, lower[0] - ci)))  # ~95: the lower tip, from the inner centre
    moon = np.vstack([arc(cx, cy, r, r, 60, 300, points=32), arc(ci, cy, ri, ri, 360 - t_low, t_low, points=24)[1:]])
    return [walls, roof, chimney, door, window, ground, *grass], [twice(moon)]


def _sun_cloud():
    sun = twice(ring(60, 60, 22))
    rays = [line((60 + 29 * np.cos(a), 60 + 29 * np.sin(a)), (60 + 42 * np.cos(a), 60 + 42 * np.sin(a)))
            for a in np.radians(np.arange(0, 360, 45) + 20)]  # fmt: skip
    hills = [smooth((0, 196), (50, 172), (110, 182), (150, 200)), smooth((128, 192), (170, 178), (220, 174),
             (256, 186))]  # fmt: skip
    ground = smooth((0, 226), (128, 224), (256, 227))
    flower = [line((58, 224), (58, 206)), dot(58, 202, 4, turns=1.5)]
    cloud = smooth((132, 82), (124, 70), (134, 58), (146, 60), (152, 44), (172, 40), (184, 50), (198, 46), (212, 56),
                   (210, 72), (200, 82), (132, 82), closed=True, per=8)  # fmt: skip
    return [sun, *rays, *hills, ground, *flower], [twice(cloud)]


def _chair():
    seat = line((110, 160), (126, 144), (186, 144), (170, 160), (110, 160))
    edge = [line((110, 160), (110, 166), (170, 166), (170, 160)), line((170, 166), (186, 150), (186, 144))]
    back = [line((126, 144), (126, 70)), line((186, 144), (186, 70)), line((126, 70), (186, 70), (186, 84), (126, 84))]
    slats = [line((146, 84), (146, 144)), line((166, 84), (166, 144))]
    front_legs = [line((110, 166), (110, 230), (116, 230), (116, 166)), line((164, 166), (164, 230), (170, 230),
                  (170, 166))]  # fmt: skip
    back_legs = [line((126, 166), (126, 212), (131, 212), (131, 166)), line((181, 155), (181, 212), (186, 212),
                 (186, 150))]  # fmt: skip
    return [seat, *edge, *back, *slats, *front_legs], back_legs


def _lamp():
    table = [line((28, 172), (156, 172), (156, 178), (28, 178), (28, 172)), line((38, 178), (38, 238)),
             line((146, 178), (146, 238))]  # fmt: skip
    base = np.vstack([arc(86, 172, 22, 12, 180, 360), line((108, 172), (64, 172))])
    stem = [line((84, 160), (84, 104)), line((88, 160), (88, 104))]
    cord = smooth((106, 168), (130, 166), (160, 170), (170, 196), (168, 238))
    book = line((118, 172), (118, 160), (148, 160), (148, 172))
    frame = [line((176, 50), (234, 50), (234, 110), (176, 110), (176, 50)), line((182, 104), (198, 76), (210, 94),
             (218, 84), (228, 104))]  # fmt: skip
    shade = [ring(86, 66, 16, 4), line((70, 66), (52, 108)), line((102, 66), (120, 108)),
             arc(86, 108, 34, 6, 0, 180)]  # fmt: skip
    return [*table, base, *stem, cord, book, *frame], shade


def _bird():
    body = ring(158, 98, 34, 14, rot=-12)
    head = ring(194, 80, 12)
    beak = line((205, 76), (220, 81), (205, 86))
    eye = ring(198, 77, 1.5, points=8)
    tail = line((128, 102), (102, 94), (110, 106), (102, 120), (130, 110))
    feet = [line((156, 112), (150, 122)), line((164, 111), (160, 122))]
    hills = smooth((0, 222), (60, 206), (130, 214), (196, 200), (256, 210))
    tree = [line((40, 212), (40, 186)), ring(40, 176, 12)]
    wings = [twice(smooth((142, 90), (130, 62), (114, 36), (146, 48), (166, 66), (176, 86), per=8)),
             smooth((166, 84), (168, 58), (178, 34), (188, 58), (182, 80), per=8)]  # fmt: skip
    return [body, head, beak, eye, tail, *feet, hills, *tree], wings


def _cup():
    rim = ring(110, 130, 38, 8)
    sides = [smooth((72, 130), (75, 166), (92, 190)), smooth((148, 130), (145, 166), (128, 190))]
    bottom = arc(110, 190, 18, 4, 0, 180)
    handle = smooth((146, 144), (166, 142), (171, 158), (160, 172), (140, 174))
    saucer = [ring(110, 196, 60, 11), arc(110, 196, 36, 6, 0, 180)]
    table = line((8, 214), (248, 214))
    spoon = [line((178, 202), (214, 186)), ring(220, 184, 7, 4, rot=-24)]
    steam = [smooth((94, 118), (88, 104), (96, 92), (90, 78), (96, 66)), smooth((110, 116), (116, 100), (108, 86),
             (115, 70), (110, 56)), smooth((126, 118), (132, 104), (124, 92), (130, 78), (126, 68))]  # fmt: skip
    return [rim, *sides, bottom, handle, *saucer, table, *spoon], steam


def _house_fence():
    walls = line((30, 134), (30, 214), (118, 214), (118, 134))
    roof = line((20, 136), (74, 86), (128, 136), (20, 136))
    chimney = line((96, 108), (96, 88), (108, 88), (108, 118))
    door = line((46, 214), (46, 176), (68, 176), (68, 214))
    window = [line((84, 154), (106, 154), (106, 176), (84, 176), (84, 154)), line((95, 154), (95, 176)),
              line((84, 165), (106, 165))]  # fmt: skip
    ground = line((6, 215), (250, 215))
    path = [smooth((48, 216), (40, 232), (30, 250)), smooth((66, 216), (76, 232), (84, 250))]
    pickets = [line((x, 215), (x, 178), (x + 4, 171), (x + 8, 178), (x + 8, 215)) for x in range(142, 240, 15)]
    rails = [line((136, 186), (244, 186)), line((136, 204), (244, 204))]
    return [walls, roof, chimney, door, *window, ground, *path], [*pickets, *rails]


def _xmas_tree():
    tree = line((140, 58), (170, 100), (156, 100), (186, 142), (170, 142), (204, 188), (76, 188), (110, 142),
                (94, 142), (124, 100), (110, 100), (140, 58))  # fmt: skip
    trunk = line((130, 188), (130, 206), (150, 206), (150, 188))
    baubles = [ring(x, y, 4, points=14) for x, y in ((136, 88), (148, 122), (124, 130), (108, 170), (160, 166),
               (136, 156), (184, 180))]  # fmt: skip
    garland = [smooth((116, 110), (140, 118), (160, 108)), smooth((104, 150), (140, 160), (176, 148))]
    gift = [line((34, 206), (34, 182), (66, 182), (66, 206)), line((50, 182), (50, 206)),
            line((50, 182), (40, 172), (44, 182)), line((50, 182), (60, 172), (56, 182))]  # fmt: skip
    floor = line((20, 207), (236, 207))
    return [tree, trunk, *baubles, *garland, *gift, floor], [star(140, 46, 15, 6.5)]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "crayon_car_wheels": ("crayon", "part", "add wheels to the car", 401, _car),
    "crayon_snail_shell": ("crayon", "part", "give the snail a shell", 402, _snail),
    "crayon_cat_ears": ("crayon", "part", "give the cat ears", 403, _cat),
    "crayon_pumpkin_face": ("crayon", "part", "draw a face on the pumpkin", 404, _pumpkin),
    "crayon_house_moon": ("crayon", "new object", "draw a moon above the house", 405, _house_moon),
    "crayon_sun_cloud": ("crayon", "new object", "add a cloud next to the sun", 406, _sun_cloud),
    "fineliner_chair_legs": ("fineliner", "part", "add the two missing legs to the chair", 501, _chair),
    "fineliner_lamp_shade": ("fineliner", "part", "put a shade on the lamp", 502, _lamp),
    "fineliner_bird_wings": ("fineliner", "part", "give the bird wings", 503, _bird),
    "fineliner_cup_steam": ("fineliner", "part", "add some steam coming out of the cup", 504, _cup),
    "fineliner_house_fence": ("fineliner", "new object", "draw a fence next to the house", 505, _house_fence),
    "fineliner_tree_star": ("fineliner", "new object", "put a star on top of the christmas tree", 506, _xmas_tree),
}


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_fresh_practice_cases.py",
        ("held-out fresh", "fresh held-out"),
        "practice_cases_fresh",
    )


if __name__ == "__main__":
    main()

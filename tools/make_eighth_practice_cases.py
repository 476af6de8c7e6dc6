"""Write an eighth held-out practice set of line drawings in two new hands (fountain pen, child's marker).

    python tools/make_eighth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_eighth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports), for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``fountain``  -- 1.8-unit dark brown (#3b2414) fountain-pen lines, smooth and confident (only a very
                   slow, slight drift), long continuous strokes (a whole outline in one path where a
                   person would draw it so), and each stroke's end flicked into a tiny hook (its last
                   2-3 units turn 25-50 degrees to one side); a closed outline runs on a unit or two
                   past its start before the hook;
* ``kidmarker`` -- 4-unit pink (#d23a6e) felt marker at opacity 0.9, drawn the way a child draws:
                   a low-frequency wobble of about 1-2 units along every line, closed shapes that do
                   not close neatly (left open by a 3-8 unit gap, or running 3-8 units past their
                   start a little off the line), open strokes running on a unit or two, proportions
                   a bit off, and each whole drawing turned a few degrees off the level.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (one of them a thing worn by a person), drawn in the same hand where the author
would put it. The case ids (``eighth_01`` ... ``eighth_12``) are opaque, so that a reader of an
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

from make_style_practice_cases import (  # noqa: E402
    _arclen,
    _resample,
    _span,
    _unit,
    arc,
    dot,
    is_closed,
    leaf,
    line,
    rect,
    ring,
    smooth,
    write_set_from_argv,
)

HANDS = {
    "fountain": {"width": 1.8, "color": "#3b2414", "opacity": None, "step": 2.0},
    "kidmarker": {"width": 4.0, "color": "#d23a6e", "opacity": 0.9, "step": 3.0},
}

HAND_WORDS = {
    "fountain": "fountain pen (1.8-unit #3b2414 lines, smooth confident curves, long continuous strokes, each "
                "stroke's end turned into a tiny hook)",
    "kidmarker": "child's marker (4-unit #d23a6e lines at opacity 0.9, a slow 1-2 unit wobble, shapes that do not "
                 "close neatly, proportions a bit off, the drawing slightly tilted)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _rot(v: np.ndarray, deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def _slow(q: np.ndarray, rng, amp: float, wave: tuple[float, float]) -> np.ndarray:
    """A smooth low-frequency wander along a path: two sines per axis over its arc length."""
    s = _arclen(q)[:, None]
    out = np.zeros_like(q)
    for _ in range(2):
        lam = rng.uniform(*wave, 2)
        phase = rng.uniform(0, 2 * np.pi, 2)
        a = rng.uniform(0.5, 1.0, 2) * amp / 2
        out += a * np.sin(2 * np.pi * s / lam + phase)
    return out


def _hook(q: np.ndarray, rng, scale: float = 1.0) -> np.ndarray:
    """The pen's exit flick: 2-3 units past the end, turning 25-50 degrees to one side."""
    d = _unit(q[-1] - q[-2])
    turn = rng.choice([-1.0, 1.0]) * rng.uniform(25.0, 50.0)
    length = rng.uniform(2.0, 3.0) * scale
    pts, p = [], q[-1].copy()
    for k in range(1, 5):
        p = p + _rot(d, turn * k / 4) * length / 4
        pts.append(p.copy())
    return np.vstack([q, pts])


def _fountain(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["fountain"]["step"]
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    total = _arclen(q)[-1]
    if is_closed(p) and total > 12.0:  # runs on a touch past the start
        q = np.vstack([q, _span(q, 0.0, rng.uniform(1.0, 2.0))[1:]])
    q = q + _slow(q, rng, 0.5, (40.0, 90.0))
    q = _hook(q, rng, min(1.0, total / 14.0))
    return [_resample(q, step)]


def _kidmarker(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["kidmarker"]["step"]
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    total = _arclen(q)[-1]
    if is_closed(p) and total > 20.0:
        miss = min(rng.uniform(3.0, 8.0), 0.15 * total)
        if rng.random() < 0.5:  # left open
            q = _span(q, 0.0, total - miss)
        else:  # runs on past the start, drifting off the line
            more = _span(q, 0.0, miss)[1:]
            n = np.array([-1.0, 1.0]) * _unit(more[-1] - q[-1])[::-1] if len(more) else np.zeros(2)
            drift = np.linspace(0.0, 1.0, len(more))[:, None] * n * rng.uniform(1.0, 2.5)
            q = np.vstack([q, more + drift])
    elif total > 8.0:  # open strokes run on a little
        a = q[0] + _unit(q[0] - q[1]) * rng.uniform(0.0, 2.0)
        b = q[-1] + _unit(q[-1] - q[-2]) * rng.uniform(0.5, 2.5)
        q = _resample(np.vstack([a, q, b]), 1.0)
    amp = 1.6 if total > 25.0 else 0.6
    q = q + _slow(q, rng, amp, (28.0, 70.0))
    return [_resample(q, step)]


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "fountain":
        return _fountain(p, rng)
    return _kidmarker(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _bow(a, b, bow: float, points: int = 8) -> np.ndarray:
    """A gently bowed line from a to b, its middle pushed ``bow`` units to its left."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b - a
    n = np.array([d[1], -d[0]]) / max(np.linalg.norm(d), 1e-9)
    t = np.linspace(0, 1, points + 1)[:, None]
    return a + d * t + n * bow * 4 * t * (1 - t)


def _chain(*parts) -> np.ndarray:
    """Join path pieces end to start into one stroke."""
    out = [np.asarray(parts[0], float)]
    for p in parts[1:]:
        out.append(np.asarray(p, float)[1:])
    return np.vstack(out)


def _moved(strokes, scale=1.0, origin=(128.0, 128.0), shift=(0.0, 0.0), tilt=0.0) -> list[np.ndarray]:
    """Strokes scaled about and turned round ``origin`` (degrees, y down), then shifted."""
    o = np.asarray(origin, float)
    c, s = np.cos(np.radians(tilt)), np.sin(np.radians(tilt))
    out = []
    for p in strokes:
        r = (np.asarray(p, float) - o) * scale
        out.append(o + np.column_stack([c * r[:, 0] - s * r[:, 1], s * r[:, 0] + c * r[:, 1]]) + shift)
    return out


def _tilted(deg: float):
    """A child's drawing: the whole page (kept and held-out strokes alike) turned a few degrees."""

    def wrap(drawing):
        def tilted():
            kept, held = drawing()
            return _moved(kept, tilt=deg), _moved(held, tilt=deg)

        tilted.__name__ = drawing.__name__
        return tilted

    return wrap


def _hatch(cx, cy, rx, ry, gap, inset=3.0) -> list[np.ndarray]:
    """Two families of diagonal chords across an ellipse (a criss-cross rind)."""
    out = []
    ax, ay = rx - inset, ry - inset
    for d in ((1.0, 1.0), (1.0, -1.0)):
        d = np.asarray(d) / np.sqrt(2)
        n = np.array([-d[1], d[0]])
        for off in np.arange(-rx - ry, rx + ry, gap):
            p0 = np.array([cx, cy]) + n * off
            # (p0 + t d - c) on the ellipse: a t^2 + b t + k = 0
            u = (p0 - (cx, cy)) / (ax, ay)
            v = d / (ax, ay)
            qa, qb, qc = v @ v, 2 * u @ v, u @ u - 1
            disc = qb * qb - 4 * qa * qc
            if disc <= 0:
                continue
            t0, t1 = (-qb - np.sqrt(disc)) / (2 * qa), (-qb + np.sqrt(disc)) / (2 * qa)
            if t1 - t0 > 8:
                out.append(line(p0 + d * t0, p0 + d * t1))
    return out


# ---------------------------------------------------------------- the twelve cases


def _deer_fox():
    ground = smooth((6, 214), (70, 212), (140, 215), (200, 213), (250, 214))
    tufts = [line((20, 214), (17, 205), (24, 213), (26, 204), (29, 214)),
             line((150, 215), (148, 207), (154, 214), (157, 206), (159, 215))]  # fmt: skip
    body = smooth((62, 138), (90, 128), (118, 128), (132, 138), (134, 152), (122, 162), (96, 164), (70, 160),
                  (58, 149), closed=True, per=10)  # fmt: skip
    neck_head = _chain(smooth((116, 129), (128, 110), (138, 92), (146, 82), (156, 82)),
                       smooth((156, 82), (166, 89), (173, 95), (175, 99)),
                       smooth((175, 99), (164, 103), (150, 106), (142, 116), (134, 136)))  # fmt: skip
    ear = leaf((146, 84), (130, 74), (1, -3), 3.6)
    eye = ring(157, 89, 1.8, points=10)
    nose = ring(174, 97, 1.4, points=8)
    tail = smooth((60, 140), (53, 134), (55, 128))

    def leg(x0, y0, knee, hoof):
        kx, ky = knee
        hx = hoof
        return _chain(smooth((x0, y0), (kx, ky), (hx, 210)), line((hx, 210), (hx + 6, 210)),
                      smooth((hx + 6, 210), (kx + 6, ky), (x0 + 7, y0 - 1)))  # fmt: skip

    legs = [leg(66, 155, (64, 182), 70), leg(80, 162, (80, 186), 84), leg(112, 162, (112, 188), 110),
            leg(124, 158, (126, 186), 126)]  # fmt: skip
    deer = [body, neck_head, ear, eye, nose, tail, *legs]
    fox = [
        # head with both ears, facing left, in one line
        line((178, 138), (188, 130), (192, 124), (190, 108), (199, 121), (206, 107), (208, 124), (210, 134),
             (201, 144), (183, 141), (178, 138)),
        smooth((209, 136), (217, 158), (222, 188), (222, 212), (206, 214), (196, 212), (194, 186), (193, 160),
               (197, 144)),
        line((198, 176), (197, 212)), line((204, 178), (204, 212)),
        smooth((221, 206), (236, 208), (247, 192), (245, 172), (237, 168), (234, 184), (224, 198)),
        smooth((196, 148), (201, 158), (197, 168)),
        ring(191, 130, 1.5, points=8), ring(179, 138, 1.4, points=8),
    ]  # fmt: skip
    fox = _moved(fox, scale=0.62, origin=(214, 214))
    antlers = [
        _chain(smooth((147, 82), (142, 64), (134, 50), (124, 40))),
        smooth((142, 64), (148, 54), (150, 44)),
        smooth((136, 52), (136, 42), (140, 34)),
        _chain(smooth((153, 82), (158, 66), (158, 50), (164, 38))),
        smooth((158, 64), (166, 58), (172, 50)),
        smooth((158, 50), (152, 42), (150, 32)),
    ]
    return [ground, *tufts, *deer, *fox], antlers


def _saw():
    blade = line((182, 96), (30, 106), (30, 132))
    handle = _chain(smooth((182, 92), (204, 84), (226, 92), (236, 120), (232, 150), (222, 168), (198, 172),
                           (182, 166)), line((182, 166), (182, 92)))  # fmt: skip
    hole = smooth((200, 108), (214, 104), (222, 116), (222, 140), (214, 152), (202, 150), (198, 130),
                  closed=True, per=8)  # fmt: skip
    rivets = [ring(190, 104, 2.5, points=12), ring(190, 154, 2.5, points=12)]
    plank = [line((14, 196), (242, 196), (242, 222), (14, 222), (14, 196)),
             smooth((30, 204), (70, 206), (110, 203)), smooth((120, 214), (170, 212), (220, 215)),
             ring(150, 205, 5, 2.5, points=16)]  # fmt: skip
    dust = [ring(60, 190, 1.2, points=6), ring(68, 192, 1.0, points=6), ring(54, 193, 0.9, points=6)]
    a, b = np.array([30.0, 132.0]), np.array([182.0, 160.0])
    d = b - a
    n = np.array([-d[1], d[0]]) / np.linalg.norm(d)  # points down-left: away from the blade
    k = 20
    pts = [a]
    for i in range(k):
        base = a + d * (i + 1) / k
        tip = a + d * (i + 0.3) / k - n * 6.5
        pts += [tip, base]
    teeth = np.asarray(pts)
    return [blade, handle, hole, *rivets, *plank, *dust], [teeth]


def _train():
    rails = [line((6, 204), (250, 204)), *[line((x, 204), (x - 4, 212)) for x in range(18, 250, 22)]]
    boiler = _chain(line((150, 128), (74, 128)), arc(74, 149, 8, 21, 270, 90, points=14),
                    line((74, 170), (150, 170)))  # fmt: skip
    bands = [line((98, 128), (98, 170)), line((130, 128), (130, 170))]
    dome = arc(114, 128, 10, 9, 180, 360, points=12)
    lamp = _chain(line((72, 130), (68, 122)), line((68, 122), (80, 122)), line((80, 122), (77, 130)))
    cab = line((150, 170), (150, 108), (200, 108), (200, 170))
    roof = smooth((144, 110), (172, 100), (206, 110))
    window = rect(160, 118, 188, 140)
    frame = line((52, 170), (206, 170))
    catcher = line((66, 170), (48, 196), (70, 196))
    wheels = [ring(130, 184, 17), ring(170, 184, 17), ring(86, 192, 10), ring(108, 192, 10)]
    hubs = [ring(130, 184, 3, points=10), ring(170, 184, 3, points=10)]
    rod = line((130, 190), (170, 190))
    stack = _chain(line((86, 128), (84, 112)), smooth((84, 112), (78, 102), (74, 92)), line((74, 92), (106, 92)),
                   smooth((106, 92), (101, 102), (97, 112)), line((97, 112), (97, 128)))  # fmt: skip
    return [*rails, boiler, *bands, dome, lamp, cab, roof, window, frame, catcher, *wheels, *hubs, rod], [stack]


def _pineapple():
    body = ring(128, 160, 44, 58, start=-90)
    hatch = _hatch(128, 160, 44, 58, 17)
    ticks = []
    for x, y in ((110, 128), (146, 128), (128, 146), (102, 162), (154, 162), (128, 180), (110, 198), (146, 198)):
        ticks.append(line((x - 2, y + 2), (x + 2, y - 2)))
    table = smooth((20, 224), (128, 221), (236, 224))
    shadow = smooth((86, 219), (128, 222), (170, 219))
    tips = ((86, 84), (98, 60), (114, 40), (130, 26), (146, 42), (160, 62), (172, 86))
    vals = ((112, 96), (118, 86), (124, 82), (136, 82), (140, 86), (146, 96))
    pts = [(110, 104)]
    for i, tip in enumerate(tips):
        pts.append(tip)
        pts.append(vals[i] if i < len(vals) else (148, 104))
    crown = _chain(*[_bow(a, b, 2.0 if i % 2 == 0 else -2.0, points=6) for i, (a, b) in
                     enumerate(zip(pts[:-1], pts[1:]))])  # fmt: skip
    inner = [smooth((122, 98), (120, 78), (116, 62)), smooth((134, 98), (138, 78), (142, 64))]
    return [body, *hatch, *ticks, table, shadow], [crown, *inner]


def _hospital():
    ground = line((6, 224), (250, 224))
    walls = line((36, 224), (36, 132), (100, 132), (100, 106), (156, 106), (156, 132), (220, 132), (220, 224))
    ledge = line((100, 132), (156, 132))
    cross = line((124, 112), (132, 112), (132, 118), (138, 118), (138, 126), (132, 126), (132, 132), (124, 132),
                 (124, 126), (118, 126), (118, 118), (124, 118), (124, 112))  # fmt: skip
    windows = [rect(x, y, x + 18, y + 16) for x in (48, 74, 174, 198) for y in (146, 176)]
    mid_windows = [rect(108, 146, 124, 162), rect(132, 146, 148, 162)]
    door = [line((112, 224), (112, 194), (144, 194), (144, 224)), line((128, 194), (128, 224))]
    canopy = line((104, 192), (152, 192), (148, 184), (108, 184), (104, 192))
    tree = [line((234, 224), (234, 196)), line((240, 224), (240, 196)),
            smooth((234, 197), (224, 190), (226, 174), (237, 166), (249, 174), (250, 190), (240, 197))]  # fmt: skip
    cloud = smooth((20, 70), (24, 58), (38, 56), (46, 46), (62, 50), (68, 60), (64, 70), (20, 70))
    heli = [
        smooth((96, 70), (104, 56), (120, 50), (140, 50), (152, 58), (152, 76), (122, 80), (102, 78), (96, 70),
               per=8),
        smooth((103, 67), (110, 57), (122, 54), (124, 68), (103, 67), per=6),
        line((152, 60), (198, 62), (204, 52), (210, 54), (206, 68), (152, 72)),
        line((202, 50), (212, 66)), line((212, 50), (202, 66)),
        line((126, 50), (126, 42)),
        smooth((72, 42), (126, 40), (182, 38)),
        line((110, 80), (106, 90)), line((138, 80), (142, 90)),
        smooth((90, 85), (96, 90), (154, 90)),
    ]  # fmt: skip
    return [ground, walls, ledge, cross, *windows, *mid_windows, *door, canopy, *tree, cloud], heli


def _dresser():
    floor = line((6, 222), (250, 222))
    top = line((52, 136), (52, 128), (204, 128), (204, 136), (52, 136))
    body = line((60, 136), (60, 208), (196, 208), (196, 136))
    drawers = [line((60, 160), (196, 160)), line((60, 184), (196, 184))]
    knobs = [ring(x, y, 2.6, points=12) for x in (100, 156) for y in (148, 172, 196)]
    legs = [line((66, 208), (64, 221)), line((190, 208), (192, 221))]
    picture = [rect(150, 40, 214, 92), rect(156, 46, 208, 86),
               line((158, 84), (174, 62), (184, 74), (192, 64), (206, 84))]  # fmt: skip
    books = [rect(164, 112, 198, 120), rect(168, 104, 194, 112)]
    pot = [rect(70, 98, 112, 106), line((75, 106), (80, 128), (102, 128), (107, 106))]
    plant = [
        leaf((91, 98), (90, 48), (-4, 0), 6),
        leaf((89, 98), (62, 64), (-6, 6), 6),
        leaf((93, 98), (122, 62), (6, 6), 6),
        leaf((88, 98), (66, 88), (-2, -4), 4.5),
        leaf((94, 98), (118, 86), (2, -4), 4.5),
    ]
    return [floor, top, body, *drawers, *knobs, *legs, *picture, *books], [*pot, *plant]


@_tilted(-4.0)
def _cake():
    plate = ring(128, 204, 94, 16, points=40, start=180)
    cake = line((58, 124), (196, 120), (200, 200), (56, 202), (58, 124))
    frosting = smooth((58, 140), (66, 150), (76, 142), (88, 156), (100, 142), (114, 152), (126, 140), (140, 154),
                      (152, 140), (166, 150), (178, 138), (190, 150), (198, 136))  # fmt: skip
    layer = smooth((57, 172), (128, 168), (199, 170))
    sprinkles = [line((80, 184), (86, 180)), line((110, 188), (114, 182)), line((150, 186), (156, 190)),
                 line((176, 182), (182, 186)), line((96, 162), (100, 158)), line((160, 164), (166, 162))]  # fmt: skip
    balloon = [ring(226, 50, 14, 18, start=90), smooth((226, 68), (230, 90), (222, 116), (228, 140))]
    candles = []
    for x, h in ((78, 34), (108, 38), (140, 32), (168, 36)):
        y0 = 123 - (x - 58) * 4 / 138
        candles.append(rect(x, y0 - h, x + 10, y0))
        candles.append(smooth((x + 5, y0 - h - 3), (x + 1, y0 - h - 11), (x + 5, y0 - h - 20), (x + 9, y0 - h - 11),
                              (x + 5, y0 - h - 3), per=6))  # fmt: skip
    return [plate, cake, frosting, layer, *sprinkles, *balloon], candles


@_tilted(3.0)
def _lion():
    ground = line((10, 222), (246, 222))
    body = ring(108, 162, 60, 30, start=0)
    legs = [line((x, 178), (x - 1, 220), (x + 13, 220), (x + 12, 180)) for x in (62, 86, 126, 148)]
    tail = smooth((49, 156), (34, 148), (26, 128), (30, 112))
    tuft = smooth((30, 112), (22, 104), (28, 94), (38, 98), (36, 110), (30, 112), per=6)
    head = ring(180, 118, 30, start=90)
    ears = [arc(160, 92, 8, 8, 160, 380, points=10), arc(200, 92, 8, 8, 160, 380, points=10)]
    eyes = [dot(170, 112, 2.0, turns=1.5), dot(192, 112, 2.0, turns=1.5)]
    nose = line((176, 124), (186, 124), (181, 130), (176, 124))
    mouth = smooth((172, 134), (176, 138), (181, 134), (186, 138), (190, 134))
    whiskers = [line((166, 128), (150, 124)), line((166, 132), (150, 134)), line((196, 128), (212, 124)),
                line((196, 132), (212, 134))]  # fmt: skip
    sun = [ring(34, 40, 16), line((34, 14), (34, 6)), line((58, 40), (66, 40)), line((52, 22), (58, 16)),
           line((16, 22), (10, 16)), line((52, 58), (58, 64))]  # fmt: skip
    k = 14
    t = np.linspace(0, 2 * np.pi, 6 * k + 1)
    r = 40 + 9 * np.abs(np.sin(k * t / 2))
    mane = np.column_stack([180 + r * np.cos(t - np.pi / 2), 118 + r * np.sin(t - np.pi / 2)])
    return [ground, body, *legs, tail, tuft, head, *ears, *eyes, nose, mouth, *whiskers, *sun], [mane]


@_tilted(-3.0)
def _castle():
    ground = smooth((8, 222), (128, 220), (248, 223))
    wall = line((84, 220), (84, 124), (96, 124), (96, 112), (108, 112), (108, 124), (122, 124), (122, 112),
                (136, 112), (136, 124), (150, 124), (150, 112), (162, 112), (162, 124), (172, 124), (172, 220))  # fmt: skip
    gate = _chain(
        line((110, 220), (110, 180)), arc(128, 180, 18, 18, 180, 360, points=14), line((146, 180), (146, 220))
    )
    bars = [line((122, 164), (122, 220)), line((134, 164), (134, 220))]
    left = rect(44, 88, 86, 220)
    right = rect(170, 80, 214, 220)
    windows = [_chain(line((58, 124), (58, 110)), arc(64, 110, 6, 6, 180, 360, points=8), line((70, 110), (70, 124))),
               _chain(line((186, 120), (186, 104)), arc(192, 104, 6, 6, 180, 360, points=8), line((198, 104), (198, 120))),
               rect(60, 160, 70, 174), rect(186, 158, 196, 172)]  # fmt: skip
    flag = [line((128, 112), (128, 84)), line((128, 84), (146, 90), (128, 96))]
    roofs = [line((38, 90), (64, 34), (92, 90), (38, 90)), line((164, 82), (193, 24), (220, 82), (164, 82))]
    return [ground, wall, gate, *bars, left, right, *windows, *flag], roofs


@_tilted(4.0)
def _princess():
    ground = line((20, 232), (236, 232))
    head = ring(128, 86, 30, start=-90)
    hair = [smooth((100, 76), (104, 60), (118, 54), (138, 54), (152, 60), (158, 76)),
            smooth((100, 76), (94, 100), (92, 124), (98, 140)),
            smooth((158, 76), (164, 100), (166, 124), (160, 140))]  # fmt: skip
    eyes = [dot(118, 84, 2.2, turns=1.5), dot(140, 84, 2.2, turns=1.5)]
    smile = arc(129, 98, 10, 7, 20, 160, points=10)
    cheeks = [ring(112, 98, 3, points=10), ring(146, 98, 3, points=10)]
    dress = line((128, 116), (78, 200), (180, 198), (128, 116))
    belt = line((108, 150), (150, 150))
    arms = [line((116, 134), (88, 156), (82, 150)), line((142, 134), (170, 154), (178, 148))]
    legs = [line((112, 200), (112, 226), (100, 228)), line((146, 198), (146, 226), (158, 228))]
    flowers = [ring(40, 216, 7), line((40, 223), (40, 232)), ring(218, 214, 7), line((218, 221), (218, 232))]
    crown = [line((104, 62), (100, 36), (115, 48), (128, 28), (142, 48), (157, 34), (154, 62), (104, 62)),
             dot(128, 52, 2.0, turns=1.5), dot(112, 56, 1.5, turns=1.2), dot(145, 56, 1.5, turns=1.2)]  # fmt: skip
    return [ground, head, *hair, *eyes, smile, *cheeks, dress, belt, *arms, *legs, *flowers], crown


@_tilted(-3.0)
def _mushroom_mouse():
    ground = smooth((8, 216), (128, 214), (248, 217))
    grass = [line((x, 216), (x + 3, 206), (x + 6, 216)) for x in (12, 38, 236)]
    cap = _chain(smooth((22, 126), (36, 76), (84, 42), (140, 38), (196, 54), (230, 98), (236, 126)),
                 smooth((236, 126), (184, 118), (128, 124), (70, 118), (22, 126)))  # fmt: skip
    spots = [ring(74, 84, 12, 9), ring(128, 62, 10, 8), ring(186, 80, 14, 10), ring(128, 100, 8, 6)]
    stem = smooth((82, 122), (80, 170), (72, 215))
    stem2 = smooth((120, 123), (124, 170), (130, 215))
    door = _chain(line((92, 215), (92, 190)), arc(101, 190, 9, 9, 180, 360, points=10), line((110, 190), (110, 215)))
    mouse = [smooth((214, 212), (212, 190), (196, 176), (178, 182), (160, 200), (166, 210), (214, 212), per=8),
             ring(206, 172, 8, points=14), ring(192, 170, 11, points=16), dot(176, 190, 2.0, turns=1.4), dot(160, 200, 2.2, turns=1.4),
             line((160, 198), (144, 190)), line((160, 202), (142, 206)),
             smooth((214, 206), (230, 206), (236, 190), (246, 194)),
             line((184, 212), (182, 216)), line((202, 212), (203, 216))]  # fmt: skip
    return [ground, *grass, cap, *spots, stem, stem2, door], mouse


@_tilted(3.5)
def _playground():
    ground = smooth((6, 218), (128, 216), (250, 219))
    frame = [line((8, 218), (26, 96), (44, 218)), line((132, 218), (150, 94), (168, 218)), line((18, 96), (158, 94))]
    swings = [line((52, 96), (52, 172)), line((76, 96), (76, 172)), rect(46, 172, 82, 180),
              line((98, 95), (98, 164)), line((122, 95), (122, 164)), rect(92, 164, 128, 172)]  # fmt: skip
    sun = [ring(40, 36, 14), line((40, 14), (40, 6)), line((62, 36), (72, 36)), line((56, 20), (64, 12)),
           line((22, 20), (16, 14)), line((18, 36), (8, 36)), line((56, 52), (64, 60))]  # fmt: skip
    slide = [line((186, 218), (186, 94)), line((202, 218), (202, 94)),
             *[line((186, y), (202, y)) for y in (198, 176, 154, 132)],
             line((182, 114), (208, 114)),
             smooth((202, 114), (218, 140), (232, 176), (242, 202), (254, 208)),
             smooth((202, 128), (214, 150), (226, 184), (234, 212), (252, 216))]  # fmt: skip
    return [ground, *frame, *swings, *sun], slide


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "eighth_01": ("fountain", "part", "can you give the deer some antlers?", 1201, _deer_fox),
    "eighth_02": ("kidmarker", "part", "draw 4 candles on top of the birthday cake", 1301, _cake),
    "eighth_03": ("fountain", "new object", "there should be a helicopter flying above the hospital", 1202,
                  _hospital),
    "eighth_04": ("kidmarker", "new object", "she's a princess, put a crown on her head", 1302, _princess),
    "eighth_05": ("fountain", "part", "this saw blade is missing its teeth", 1203, _saw),
    "eighth_06": ("kidmarker", "part", "what's a lion without a mane? please add one", 1303, _lion),
    "eighth_07": ("fountain", "part", "my steam engine needs a smokestack", 1204, _train),
    "eighth_08": ("kidmarker", "new object", "a little mouse hiding under the mushroom", 1304, _mushroom_mouse),
    "eighth_09": ("fountain", "new object", "put a potted plant on top of the dresser", 1205, _dresser),
    "eighth_10": ("kidmarker", "part", "both towers of the castle need pointy roofs", 1305, _castle),
    "eighth_11": ("fountain", "part", "how about the spiky leaves on top of the pineapple?", 1206, _pineapple),
    "eighth_12": ("kidmarker", "new object", "could you draw a slide next to the swings?", 1306, _playground),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_eighth_practice_cases.py",
        ("eighth held-out", "eighth held-out"),
        "practice_cases_eighth",
    )


if __name__ == "__main__":
    main()

"""Write a sixteenth held-out practice set of line drawings in two new hands (drafting pencil, tablet pen).

    python tools/make_sixteenth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_sixteenth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports, with the eighth set's ``_slow`` wander and ``_chain``, the
twelfth set's ``_visible`` and the fourteenth set's ``_rrect``), for
``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``draftpencil`` -- 0.5-unit dark grey (#3c3c3c) lines at opacity 0.9 from a hard, sharp drafting
                     pencil drawn against a ruler: every straight leg is ruled dead straight (its
                     corners kept sharp and meeting exactly, with only a grain of a tenth of a unit),
                     and since the draughtsman rules even the curves, every curve and circle is put
                     down as a run of short straight chords (5-8 units long, and never fewer than
                     eight to a closed shape, so that a small ring comes out a little polygon); the
                     ruler is laid on past the ends, so the free ends of an open stroke run on 1.5-3.5
                     units straight past where they should stop (construction overshoots), and a closed
                     shape's last leg runs 1.5-3 units on past its start; dots are short ruled ticks;
* ``tabletpen``   -- 2.2-unit violet (#6d28d9) lines, opaque and pressure-free, from a stylus on a
                     drawing tablet with the app's stroke stabiliser on: every line is smoothed as the
                     lazy stabiliser trails the pen (an easing that lags about 2.5 units behind, or a
                     twelfth of the stroke on small shapes), so corners come out rounded and cut on the
                     inside and each stroke ends a little short of where the pen lifted; closed shapes
                     are drawn 2-4 units on past their start so that the trailing line still meets; at
                     touch-down the nib skids on the glass, a tiny 1-1.5 unit hook to one side before
                     the line sets off; there is no tremor, only a slow wander of about two fifths of a
                     unit; dots are single taps.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (one standing on the drawing's ground next to something, one held by a figure, one
inside a drawn thing, one placed by "between", one in a count), drawn in the same hand where the
author would put it. The subjects are a peacock (its tail fan), a jellyfish (five tentacles), a
crocodile (its teeth), a cupcake (the frosting swirl and cherry on top), a woman out shopping (a
shopping bag in her hand), a kangaroo (a joey peeking out of her pouch), a bathroom sink under a
mirror (the sink's tap), a tower crane (the hook on its cable), an old television (its two
antennas), a garden shed (a dog kennel on the grass beside it), two trees (a hammock slung between
them) and a beach with a parasol (two deckchairs). The case ids (``sixteenth_01`` ...
``sixteenth_12``) are opaque, so that a reader of an eval's listing does not learn the subjects from
the folder names. The drawings were authored for this held-out set by a helper who did not read the
project's guide or shape-drawing code (src/), its docs, its tests' expectations, nor any scores or
eval results on the other practice sets, so they carry the author's own idea of each part, not the
program's; each was checked by eye from a rendering of its partial and full drawing.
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
from make_twelfth_practice_cases import _visible  # noqa: E402

HANDS = {
    "draftpencil": {"width": 0.5, "color": "#3c3c3c", "opacity": 0.9, "step": 2.0},
    "tabletpen": {"width": 2.2, "color": "#6d28d9", "opacity": None, "step": 1.5},
}

HAND_WORDS = {
    "draftpencil": "drafting pencil (0.5-unit dark grey #3c3c3c lines at opacity 0.9, ruled against a straight edge: "
                   "straight legs dead straight with sharp corners, curves and circles ruled as runs of short straight "
                   "chords, free ends running on past where they stop in construction overshoots, dots as ticks)",
    "tabletpen": "tablet pen (2.2-unit violet #6d28d9 lines, opaque and pressure-free, with a stroke stabiliser: smooth "
                 "lines that trail the pen, rounded corners cut on the inside, stroke ends a little short, a tiny "
                 "touch-down hook at each start, no tremor, dots as single taps)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _chords(p: np.ndarray, rng) -> np.ndarray:
    """A draughtsman's ruled version of a path: long straight legs and sharp corners kept, every
    stretch of curve replaced by straight chords 5-8 units long (at least eight to a closed shape)."""
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    keep = {0, len(p) - 1}
    for i, s in enumerate(seg):  # the ends of a long straight leg
        if s >= 4.0:
            keep |= {i, i + 1}
    for i in range(1, len(p) - 1):  # sharp corners
        if np.dot(_unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])) < np.cos(np.radians(35)):
            keep.add(i)
    keep = sorted(keep)
    total = _arclen(p)[-1]
    cap = total / 8.0 if is_closed(p) else total / 3.0
    out = [p[0]]
    for a, b in zip(keep[:-1], keep[1:]):
        piece = p[a : b + 1]
        s = _arclen(piece)
        if b - a > 1 and s[-1] > 1.0:  # a curved stretch: rule it in chords
            n = max(1, int(round(s[-1] / min(rng.uniform(5.0, 8.0), max(cap, 1.5)))))
            for t in np.linspace(0.0, s[-1], n + 1)[1:]:
                out.append(np.array([np.interp(t, s, piece[:, 0]), np.interp(t, s, piece[:, 1])]))
        else:
            out.append(p[b])
    return np.asarray(out)


def _draftpencil(p: np.ndarray, rng) -> list[np.ndarray]:
    q = _resample(p, 0.5) if len(p) > 2 else p
    total = _arclen(q)[-1]
    if total < 3.0:  # a dot: a short ruled tick
        c = q.mean(axis=0)
        return [line(c - (0.7, 0.4), c + (0.7, 0.4))]
    q = _chords(p, rng)
    q = q + rng.normal(0.0, 0.1, q.shape)
    if is_closed(p):  # the last leg runs on past the start
        q[-1] = q[0]
        q = np.vstack([q, q[0] + _unit(q[1] - q[0]) * rng.uniform(1.5, 3.0)])
    elif total > 6.0:  # the ruler laid on past both free ends
        q = np.vstack([q[0] - _unit(q[1] - q[0]) * rng.uniform(1.5, 3.5), q,
                       q[-1] + _unit(q[-1] - q[-2]) * rng.uniform(1.5, 3.5)])  # fmt: skip
    return [_resample(q, HANDS["draftpencil"]["step"])]


def _stabilise(q: np.ndarray, lag: float) -> np.ndarray:
    """The lazy stabiliser: each drawn point eases a step towards the pen (points half a unit apart),
    trailing ``lag`` units behind it."""
    alpha = min(1.0, 0.5 / max(lag, 0.5))
    out = [q[0]]
    for pt in q[1:]:
        out.append(out[-1] + alpha * (pt - out[-1]))
    return np.asarray(out)


def _tabletpen(p: np.ndarray, rng) -> list[np.ndarray]:
    q = _resample(p, 0.5)
    total = _arclen(q)[-1]
    if total < 3.0:  # a tap
        c = q.mean(axis=0)
        return [line(c, c + (0.3, 0.2))]
    if is_closed(p):  # on past the start, so the trailing line still closes
        q = np.vstack([q, _span(q, 0.0, rng.uniform(2.0, 4.0))[1:]])
        q = _resample(q, 0.5)
    d = _unit(q[min(4, len(q) - 1)] - q[0])
    side = np.array([-d[1], d[0]]) * rng.choice([-1.0, 1.0])
    size = rng.uniform(1.0, 1.5)
    hook = np.array([q[0] + side * size - d * 0.4 * size, q[0] + side * size * 0.4])
    q = np.vstack([hook, q])  # the nib skidding at touch-down
    q = _resample(q, 0.5)
    q = _stabilise(q, min(2.5, total / 12.0))
    q = q + _slow(q, rng, 0.4, (40.0, 90.0))
    return [_resample(q, HANDS["tabletpen"]["step"])]


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "draftpencil":
        return _draftpencil(p, rng)
    return _tabletpen(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _pt(x, y) -> np.ndarray:
    """A dot (a tick for the drafting pencil, a tap for the tablet pen)."""
    return line((x - 0.5, y), (x + 0.5, y))


def _behind(p: np.ndarray, hidden) -> list[np.ndarray]:
    """The runs of a path not hidden behind something in front (``hidden(x, y)``)."""
    return [r for r in _visible(_resample(p, 0.5), hidden) if _arclen(r)[-1] > 2.0]


def _in_ellipse(x, y, cx, cy, rx, ry) -> bool:
    return ((x - cx) / rx) ** 2 + ((y - cy) / ry) ** 2 < 1.0


def _wave(x0, y0, x1, y1, amp, waves, phase=0.0, per=40) -> np.ndarray:
    """A wavy line from (x0, y0) to (x1, y1), swinging ``amp`` to either side ``waves`` times."""
    t = np.linspace(0.0, 1.0, per)
    a, b = np.array([x0, y0], float), np.array([x1, y1], float)
    d = _unit(b - a)
    n = np.array([-d[1], d[0]])
    return a + (b - a) * t[:, None] + n * (amp * np.sin(2 * np.pi * waves * t + phase))[:, None]


# ---------------------------------------------------------------- the twelve cases


def _peacock():
    ground = line((6, 228), (250, 228))
    body = smooth((128, 142), (146, 152), (154, 174), (144, 194), (124, 198), (108, 186), (108, 162),
                  closed=True, per=7)  # fmt: skip
    neck = [smooth((136, 147), (140, 128), (136, 114), (136, 106), per=6),
            smooth((116, 156), (122, 132), (121, 116), (122, 106), per=6)]  # fmt: skip
    head = ring(129, 99, 9, points=24)
    beak = line((137, 96), (148, 100), (137, 103))
    eye = _pt(132, 97)
    crest = [line((127, 90), (119, 78)), line((129, 90), (129, 76)), line((131, 90), (139, 78))]
    crest_tips = [ring(118, 76, 2, points=8), ring(129, 74, 2, points=8), ring(140, 76, 2, points=8)]
    wing = smooth((114, 160), (132, 160), (146, 174), (138, 190), per=6)
    legs = [line((122, 197), (120, 226)), line((136, 197), (138, 226))]
    feet = [line((112, 228), (120, 226), (127, 228)), line((131, 228), (138, 226), (146, 228))]
    tufts = [line((30, 228), (33, 219), (36, 228)), line((210, 228), (213, 218), (216, 228), (219, 221))]
    kept = [ground, body, *neck, head, beak, eye, *crest, *crest_tips, wing, *legs, *feet, *tufts]

    def hidden(x, y):  # behind the bird
        return (_in_ellipse(x, y, 130, 172, 26, 30) or (114 < x < 142 and 100 < y < 160)
                or _in_ellipse(x, y, 129, 99, 12, 12) or (114 < x < 144 and 70 < y < 92))  # fmt: skip

    cx, cy = 130.0, 172.0
    a = np.radians(np.linspace(182.0, 358.0, 300))
    spokes = 270.0 + np.array([-88, -72, -56, -40, -24, -8, 8, 24, 40, 56, 72, 88])
    r = 94.0 + 10.0 * np.abs(np.cos(np.pi * (np.degrees(a) - 270.0 - 8.0) / 16.0))
    edge = np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])
    fan = [_chain(line((112, 182), edge[0]), edge, line(edge[-1], (150, 182)))]
    for s in spokes:
        c, n = np.cos(np.radians(s)), np.sin(np.radians(s))
        if abs(s - 270.0) < 10.0:  # the middle two feathers' eyes are hidden behind the head
            fan.append(line((cx + 34 * c, cy + 34 * n), (cx + 96 * c, cy + 96 * n)))
            continue
        fan.append(line((cx + 34 * c, cy + 34 * n), (cx + 72 * c, cy + 72 * n)))
        fan.append(ring(cx + 84 * c, cy + 84 * n, 9, 6, points=20, rot=s))
        fan.append(ring(cx + 84 * c, cy + 84 * n, 3, points=10))
    held = [piece for f in fan for piece in _behind(f, hidden)]
    return kept, held


def _jellyfish():
    x = np.linspace(178, 78, 7)
    rim = [arc((x0 + x1) / 2, 122, (x0 - x1) / 2, 6, 0, 180, points=8) for x0, x1 in zip(x[:-1], x[1:])]
    dome = smooth((78, 122), (82, 88), (104, 64), (128, 58), (152, 64), (174, 88), (178, 122), per=8)
    bell = _chain(dome, *rim)
    shine = smooth((92, 100), (96, 82), (110, 70), per=6)
    eyes = [ring(112, 96, 3, points=10), ring(144, 96, 3, points=10)]
    smile = arc(128, 102, 8, 5, 20, 160, points=10)
    bubbles = [ring(204, 62, 5, points=14), ring(214, 42, 3.5, points=12), ring(44, 70, 4, points=12),
               ring(52, 52, 2.5, points=10)]  # fmt: skip
    seabed = smooth((4, 238), (50, 232), (100, 240), (160, 234), (210, 240), (252, 234), per=8)
    rock = smooth((196, 238), (202, 226), (220, 222), (234, 230), (236, 238), per=5)
    weed = [smooth((24, 236), (18, 214), (28, 194), (20, 172), per=6), smooth((34, 236), (40, 220), (34, 204), per=5)]
    kept = [bell, shine, *eyes, smile, *bubbles, seabed, rock, *weed]
    tentacles = [_wave(x0, 128, x0 + dx, 128 + ln, 5, 2.5, ph)
                 for x0, dx, ln, ph in ((92, -8, 78, 0.0), (110, -4, 92, 1.5), (128, 0, 98, 3.0),
                                        (146, 4, 90, 0.8), (164, 8, 76, 2.2))]  # fmt: skip
    return kept, tentacles


def _up(x):  # the crocodile's upper jaw edge
    return 166.0 - (x - 174.0) * 8.0 / 66.0


def _lo(x):  # and the top of its lower jaw
    return 170.0 + (x - 174.0) * 10.0 / 66.0


def _crocodile():
    ground = line((6, 204), (250, 204))
    upper = smooth((12, 188), (40, 172), (80, 160), (120, 154), (160, 152), (176, 144), (186, 136), (196, 140),
                   (204, 150), (230, 152), (244, 156), (245, 162), per=6)  # fmt: skip
    upper = _chain(upper, line((245, 162), (240, _up(240)), (174, _up(174))))
    lower = _chain(line((174, _lo(174)), (240, _lo(240)), (243, 184)),
                   smooth((243, 184), (238, 191), (200, 192), (176, 190), (150, 189), (100, 192), (60, 191),
                          (12, 188), per=6))  # fmt: skip
    eye = [ring(188, 144, 3.5, points=12), line((188, 141), (188, 147))]
    nostril = _pt(236, 155)
    scutes = line(*[(x, 158 - (x - 50) * 0.06 + (-4 if i % 2 else 0)) for i, x in enumerate(range(50, 164, 7))])
    legs = [line((150, 188), (152, 202), (144, 203)), line((162, 187), (166, 202), (158, 203)),
            line((72, 191), (70, 203), (62, 203)), line((88, 191), (90, 203), (82, 203))]  # fmt: skip
    scales = [line((30, 180), (32, 188)), line((44, 176), (46, 189)), line((58, 172), (60, 190))]
    tufts = [line((110, 204), (113, 196), (116, 204)), line((200, 204), (203, 195), (206, 204), (209, 198))]
    sun = ring(40, 44, 14, points=28)
    kept = [ground, upper, lower, *eye, nostril, scutes, *legs, *scales, *tufts, sun]
    top = [(178, _up(178))]
    for x in range(178, 236, 8):
        top += [(x + 4, _up(x + 4) + 5), (x + 8, _up(x + 8))]
    bot = [(180, _lo(180))]
    for x in range(180, 236, 8):
        bot += [(x + 4, _lo(x + 4) - 4.5), (x + 8, _lo(x + 8))]
    return kept, [line(*top), line(*bot)]


def _cupcake():
    table = line((6, 212), (250, 212))
    case = line((84, 152), (172, 152), (160, 210), (96, 210), (84, 152))
    pleats = [line((84 + 88 * t, 152), (96 + 64 * t, 210)) for t in (0.2, 0.4, 0.6, 0.8)]
    plate = smooth((60, 212), (70, 220), (128, 224), (186, 220), (196, 212), per=8)
    crumbs = [_pt(210, 209), _pt(220, 206), _pt(40, 208)]
    heart = smooth((30, 60), (22, 50), (28, 42), (36, 46), (44, 42), (50, 50), (42, 60), (36, 68), (30, 60), per=5)
    kept = [table, case, *pleats, plate, *crumbs, heart]
    swirl = smooth((82, 152), (78, 140), (86, 130), (98, 126), (96, 116), (104, 106), (114, 102), (116, 92),
                   (122, 84), (128, 80), (136, 86), (141, 94), (142, 102), (154, 107), (160, 117), (158, 126),
                   (170, 130), (178, 141), (174, 152), per=5)  # fmt: skip
    tiers = [smooth((98, 126), (128, 133), (158, 126), per=8), smooth((114, 102), (128, 107), (142, 102), per=6)]
    cherry = [ring(128, 71, 8, points=20), smooth((130, 63), (133, 52), (142, 45), per=5)]
    sprinkles = [line((100, 142), (104, 138)), line((150, 140), (155, 143)), line((122, 118), (126, 121)),
                 line((136, 116), (140, 113))]  # fmt: skip
    return kept, [swirl, *tiers, *cherry, *sprinkles]


def _shopper():
    ground = line((6, 230), (250, 230))
    head = ring(108, 52, 14, 15, points=32)
    hair = smooth((94, 50), (96, 34), (110, 30), (122, 36), (124, 50), (128, 64), (124, 72), per=6)
    face = [_pt(103, 52), _pt(113, 52), arc(108, 57, 4, 3, 20, 160, points=6)]
    dress = line((100, 70), (116, 70), (136, 164), (80, 164), (100, 70))
    arm_left = line((100, 78), (84, 104), (70, 96))
    hand_left = ring(66, 94, 4, points=10)
    arm_right = line((116, 78), (138, 106), (157, 126))
    hand_right = ring(160, 130, 4, points=10)
    legs = [line((98, 164), (98, 222)), line((118, 164), (118, 222))]
    shoes = [line((98, 222), (98, 228), (88, 228), (90, 222), (98, 222)),
             line((118, 222), (118, 228), (128, 228), (126, 222), (118, 222))]  # fmt: skip
    slabs = [line((20, 230), (14, 246)), line((70, 230), (66, 246)), line((170, 230), (172, 246)),
             line((220, 230), (224, 246))]  # fmt: skip
    cloud = smooth((180, 50), (184, 38), (198, 36), (206, 28), (222, 32), (228, 42), (224, 52), (180, 50),
                   per=5)  # fmt: skip
    kept = [ground, head, hair, *face, dress, arm_left, hand_left, arm_right, hand_right, *legs, *shoes, *slabs, cloud]
    handle = smooth((150, 158), (152, 142), (160, 133), (168, 142), (170, 158), per=5)
    bag = line((142, 158), (178, 158), (182, 206), (138, 206), (142, 158))
    baguette = [line((172, 158), (180, 128), (188, 130), (180, 158)), line((180, 136), (185, 139))]
    return kept, [handle, bag, *baguette]


def _kangaroo():
    ground = line((6, 230), (250, 230))
    head = smooth((146, 66), (154, 52), (170, 50), (186, 56), (196, 62), (194, 70), (180, 74), (160, 80), (146, 66),
                  closed=True, per=6)  # fmt: skip
    ears = [line((152, 56), (144, 30), (160, 52)), line((160, 52), (160, 28), (168, 51))]
    eye = _pt(170, 60)
    nose = _pt(194, 64)
    body = smooth((148, 74), (166, 84), (172, 110), (172, 150), (164, 186), (150, 206), (120, 210), (102, 196),
                  (100, 160), (116, 120), (136, 88), (146, 74), per=7)  # fmt: skip
    arm = line((168, 98), (182, 112), (186, 112))
    haunch = smooth((104, 168), (120, 160), (136, 172), (140, 196), (130, 210), per=6)
    foot = line((128, 210), (124, 226), (176, 228), (172, 222), (134, 214))
    tail = smooth((102, 190), (80, 204), (56, 216), (26, 226), (32, 222), (60, 208), (84, 194), per=6)
    pouch = smooth((142, 146), (140, 170), (150, 186), (166, 180), (171, 150), per=7)
    rim = smooth((142, 146), (156, 150), (171, 150), per=6)
    bush = smooth((20, 230), (22, 214), (34, 206), (46, 212), (50, 230), per=6)
    kept = [ground, head, *ears, eye, nose, body, arm, haunch, foot, tail, pouch, rim, bush]
    joey = arc(157, 138, 10, 10, 150, 390, points=16)
    joey_ears = [line((150, 131), (146, 119), (154, 128)), line((160, 128), (164, 116), (166, 130))]
    joey_face = [_pt(153, 138), _pt(161, 138), _pt(157, 143)]
    paws = [arc(148, 149, 3, 2.5, 180, 360, points=6), arc(165, 150, 3, 2.5, 180, 360, points=6)]
    return kept, [joey, *joey_ears, *joey_face, *paws]


def _sink():
    floor = line((6, 234), (250, 234))
    skirting = line((6, 226), (250, 226))
    rim = rect(74, 120, 182, 128)
    bowl = smooth((80, 128), (88, 148), (128, 158), (168, 148), (176, 128), per=8)
    pedestal = line((114, 156), (108, 226), (148, 226), (142, 156))
    mirror = _rrect(90, 12, 166, 84, 8)
    glass = _rrect(96, 18, 160, 78, 5)
    shine = [line((104, 46), (122, 28)), line((108, 58), (134, 32))]
    soap = _rrect(160, 113, 176, 120, 3)
    rail = [line((196, 96), (244, 96)), line((200, 96), (200, 90)), line((240, 96), (240, 90))]
    towel = [line((206, 96), (204, 158), (236, 158), (234, 96)), line((204, 146), (236, 146))]
    kept = [floor, skirting, rim, bowl, pedestal, mirror, glass, *shine, soap, *rail, *towel]
    base = rect(120, 112, 136, 120)
    pipe = line((124, 112), (124, 94), (150, 94), (150, 106), (144, 106), (144, 100), (132, 100), (132, 112))
    knobs = [line((104, 120), (104, 108)), line((98, 108), (110, 108)), line((152, 120), (152, 108)),
             line((146, 108), (158, 108))]  # fmt: skip
    return kept, [base, pipe, *knobs]


def _crane():
    ground = line((6, 230), (250, 230))
    mast = line((60, 230), (60, 66), (76, 66), (76, 230))
    lattice = line(*[(60 if i % 2 == 0 else 76, 230 - 16.4 * i) for i in range(11)])
    jib = line((16, 56), (236, 56), (236, 66), (16, 66), (16, 56))
    jib_lattice = line(*[(76 + 10 * i, 66 if i % 2 == 0 else 56) for i in range(17)])
    weight = rect(18, 66, 36, 86)
    apex = line((60, 56), (68, 28), (76, 56))
    ties = [line((68, 28), (236, 56)), line((68, 28), (16, 56))]
    cab = rect(76, 66, 94, 82)
    cab_window = rect(80, 69, 91, 77)
    trolley = rect(176, 66, 190, 72)
    floors = [rect(196, 170, 246, 230), line((196, 190), (246, 190)), line((196, 210), (246, 210)),
              line((212, 170), (212, 230)), line((230, 170), (230, 230))]  # fmt: skip
    kept = [ground, mast, lattice, jib, jib_lattice, weight, apex, *ties, cab, cab_window, trolley, *floors]
    cables = [line((180, 72), (180, 126)), line((186, 72), (186, 126))]
    block = rect(176, 126, 190, 138)
    hook = _chain(line((183, 138), (183, 150)), smooth((183, 150), (190, 156), (189, 166), (180, 169), (173, 163),
                                                         (174, 156), per=6))  # fmt: skip
    return kept, [*cables, block, hook]


def _television():
    floor = line((6, 214), (250, 214))
    box = _rrect(58, 84, 198, 184, 8)
    screen = _rrect(70, 96, 160, 172, 10)
    shine = line((80, 112), (92, 102))
    knobs = [ring(180, 112, 7, points=16), ring(180, 136, 7, points=16)]
    grille = [line((170, y), (190, y)) for y in (154, 160, 166, 172)]
    legs = [line((78, 184), (70, 214)), line((178, 184), (186, 214))]
    plant = [line((220, 214), (216, 190), (240, 190), (236, 214)),
             smooth((228, 190), (220, 172), (212, 160), per=5), smooth((228, 190), (236, 168), (244, 158), per=5),
             smooth((228, 190), (228, 164), (226, 150), per=5)]  # fmt: skip
    picture = [rect(20, 30, 50, 60), line((24, 56), (32, 44), (38, 52), (42, 46), (46, 56))]
    kept = [floor, box, screen, shine, *knobs, *grille, *legs, *plant, *picture]
    dome = _chain(arc(128, 84, 14, 10, 180, 360, points=12), line((142, 84), (114, 84)))
    rods = [line((122, 76), (86, 24)), line((134, 76), (172, 28))]
    tips = [ring(84, 21, 3, points=10), ring(174, 25, 3, points=10)]
    return kept, [dome, *rods, *tips]


def _shed():
    ground = line((6, 214), (250, 214))
    walls = line((30, 214), (30, 124), (120, 124), (120, 214))
    roof = line((22, 128), (75, 84), (128, 128))
    door = rect(60, 150, 90, 214)
    handle = _pt(84, 184)
    window = [rect(36, 136, 54, 152), line((45, 136), (45, 152))]
    fence = [line((206, 214), (206, 166)), line((226, 214), (226, 166)), line((246, 214), (246, 166)),
             line((200, 178), (252, 178)), line((200, 200), (252, 200))]  # fmt: skip
    sun = ring(180, 40, 12, points=24)
    tufts = [line((10, 214), (13, 206), (16, 214)), line((126, 214), (129, 206), (132, 214)),
             line((196, 214), (199, 207), (202, 214))]  # fmt: skip
    kept = [ground, walls, roof, door, handle, *window, *fence, sun, *tufts]
    front = line((140, 214), (140, 180), (164, 156), (188, 180), (188, 214))
    eaves = line((134, 184), (164, 152), (194, 184))
    doorway = _chain(
        line((154, 214), (154, 198)), arc(164, 198, 10, 10, 180, 360, points=12), line((174, 198), (174, 214))
    )
    plate = rect(158, 168, 170, 174)
    return kept, [front, eaves, doorway, plate]


def _hammock():
    ground = smooth((6, 222), (60, 218), (128, 224), (196, 218), (250, 222), per=8)
    trunks = [line((38, 222), (40, 110)), line((54, 222), (52, 110)), line((204, 222), (206, 108)),
              line((220, 222), (218, 108))]  # fmt: skip
    crowns = [smooth((40, 112), (16, 104), (8, 80), (20, 56), (44, 44), (70, 52), (82, 76), (76, 102), (52, 112),
                     per=6),
              smooth((206, 110), (180, 104), (172, 78), (186, 52), (212, 42), (238, 52), (248, 78), (240, 102),
                     (218, 110), per=6)]  # fmt: skip
    knots = [ring(46, 170, 3, 5, points=10), ring(212, 160, 3, 5, points=10)]
    flowers = [ring(100, 226, 3, points=10), ring(150, 228, 3, points=10)]
    kept = [ground, *trunks, *crowns, *knots, *flowers]
    ropes = [line((54, 132), (80, 148)), line((204, 132), (178, 148))]
    bed = [smooth((80, 146), (104, 162), (128, 168), (152, 162), (178, 146), per=8),
           smooth((80, 152), (104, 176), (128, 184), (152, 176), (178, 152), per=8)]  # fmt: skip
    ends = [line((80, 144), (80, 154)), line((178, 144), (178, 154))]
    net = [line((104, 162), (104, 176)), line((128, 168), (128, 184)), line((152, 162), (152, 176))]
    return kept, [*ropes, *bed, *ends, *net]


def _beach():
    sea = line((6, 64), (250, 64))
    waves = [line((30, 78), (38, 74), (46, 78)), line((150, 82), (158, 78), (166, 82)),
             line((100, 72), (106, 69), (112, 72))]  # fmt: skip
    shore = smooth((6, 98), (60, 92), (128, 100), (190, 92), (250, 98), per=8)
    sun = ring(206, 30, 11, points=24)
    rays = [line((206 + 15 * np.cos(t), 30 + 15 * np.sin(t)), (206 + 21 * np.cos(t), 30 + 21 * np.sin(t)))
            for t in np.radians(np.arange(0, 360, 45))]  # fmt: skip
    pole = line((62, 226), (62, 112))
    canopy = _chain(smooth((20, 140), (34, 120), (62, 110), (90, 120), (104, 140), per=8),
                    arc(93.5, 140, 10.5, 5, 0, 180, points=6), arc(72.5, 140, 10.5, 5, 0, 180, points=6),
                    arc(51.5, 140, 10.5, 5, 0, 180, points=6), arc(30.5, 140, 10.5, 5, 0, 180, points=6))  # fmt: skip
    ribs = [line((62, 110), (41, 140)), line((62, 110), (83, 140))]
    ball = [ring(234, 232, 10, points=24), smooth((226, 226), (234, 232), (242, 226), per=4),
            line((234, 222), (234, 242))]  # fmt: skip
    sand = [_pt(40, 240), _pt(110, 244), _pt(180, 246), _pt(150, 130), _pt(236, 140), _pt(20, 200)]
    kept = [sea, *waves, shore, sun, *rays, pole, canopy, *ribs, *ball, *sand]

    def chair(x, g, k=1.3):  # side on, facing left: the long back frame, the rear leg, the arm, the sagging canvas
        def at(dx, dy):
            return (x + k * dx, g + k * dy)

        return [line(at(0, 0), at(40, -54)), line(at(38, 0), at(8, -26)), line(at(-4, -24), at(26, -24)),
                smooth(at(39, -52), at(22, -18), at(6, -8), at(-3, -22), per=6),
                smooth(at(36, -52), at(20, -22), at(6, -13), at(-1, -24), per=6)]  # fmt: skip

    return kept, [*chair(108, 226), *chair(162, 214)]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "sixteenth_01": ("tabletpen", "part", "peacock without its fancy tail is just a sad turkey... add the big fan", 2601,
                     _peacock),
    "sixteenth_02": ("draftpencil", "part", "the sink under the mirror has no tap", 2701, _sink),
    "sixteenth_03": ("tabletpen", "part", "my jellyfish needs 5 wiggly tentacles hanging down", 2602, _jellyfish),
    "sixteenth_04": ("draftpencil", "new object", "add a dog kennel on the grass next to the shed", 2702, _shed),
    "sixteenth_05": ("tabletpen", "part", "give the croc some sharp teeth", 2603, _crocodile),
    "sixteenth_06": ("draftpencil", "part", "crane needs its hook hanging down on the cable", 2703, _crane),
    "sixteenth_07": ("tabletpen", "new object", "she's off to the shops, give her a shopping bag to carry", 2604,
                     _shopper),
    "sixteenth_08": ("draftpencil", "part", "old tv with no aerial - add the 2 antennas on top", 2704, _television),
    "sixteenth_09": ("tabletpen", "part", "cupcake needs frosting!! a big swirl with a cherry on top", 2605, _cupcake),
    "sixteenth_10": ("draftpencil", "new object", "hang a hammock between the two trees", 2705, _hammock),
    "sixteenth_11": ("tabletpen", "new object", "put a baby kangaroo peeking out of mum's pouch", 2606, _kangaroo),
    "sixteenth_12": ("draftpencil", "new object", "two deckchairs on the beach next to the parasol pls", 2706, _beach),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_sixteenth_practice_cases.py",
        ("sixteenth held-out", "sixteenth held-out"),
        "practice_cases_sixteenth",
    )


if __name__ == "__main__":
    main()

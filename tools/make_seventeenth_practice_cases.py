"""Write a seventeenth held-out practice set of line drawings in two new hands (china marker, reed pen).

    python tools/make_seventeenth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_seventeenth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports, with the eighth set's ``_slow`` wander, ``_rot`` and
``_chain``, the fourteenth set's ``_rrect`` and the sixteenth set's ``_behind``, ``_in_ellipse`` and
``_pt``), for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``chinamarker`` -- 1.8-unit near-black (#1e1c1a) lines at opacity 0.85 from a waxy grease pencil
                     (a china marker): the wax skips over the grain of the paper, so the line's edge is
                     broken and grainy (every 0.8 units along the line the path is jostled about a
                     fifth of a unit to either side, the width left as it is) and most long strokes
                     have a tiny gap or two in them (three in the longest) where the wax did not take
                     (2.3-3 units of the path dropped, which under the round cap leaves a break of
                     about a unit); the blunt, worn tip leaves rounded ends that are a touch squared off
                     (a half-unit nub turned to one side at each end); each stroke is put down in one
                     go with the arm, so a straight leg bows gently (up to about 1.2% of its length)
                     and wanders slowly (about half a unit), and at a sharp corner the line runs
                     0.8-1.8 units on past it before turning; a closed shape runs 1-2.5 units on past
                     its start; dots are small waxy smudges;
* ``reedpen``     -- 1.2-unit brown ink (#5a3a1a) lines at opacity 0.9 from a cut bamboo reed pen:
                     the stiff nib cannot follow a curve, so curves come out as runs of short straight
                     facets (3.5-6 units, at least seven to a closed shape) whose corners are nudged a
                     few tenths of a unit, and the nib's fibres make the line a little scratchy (about
                     a fifth of a unit of fine jitter); the reed holds little ink, so a line longer
                     than about 45 units is drawn as two pieces, and one longer than about 115 units
                     as three, each piece starting over the last 1.5-3 units of the one before and
                     laid down a little off it (0.4-0.9 units aside, turned up to 1.5 degrees), which
                     the see-through ink shows as darker overlaps where each fresh dip starts; every
                     stroke (and most fresh pieces) starts with a quick hook, the nib flicked in from
                     1.2-2.2 units behind and to one side of the start; closed shapes run a unit on
                     past their start; dots are short dabs.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (one standing on the drawing's ground next to something, one held by a figure, one
inside a drawn thing, one placed by "between", one in a count), drawn in the same hand where the
author would put it. The subjects are an hourglass (its sand), a scorpion (its curled stinger
tail), a desk fan (its three blades), an upright piano beside a stool (the piano's keys), a swan on
a pond (its neck and head), a pair of balance scales (both pans), a telescope (its tripod), an old
man (a walking stick in his hand), a bowling lane (three pins at its end), an open lunch box (a
sandwich inside it), two round bushes in a garden (a fountain between them) and a wishing well (a
signpost on the ground beside it). The case ids (``seventeenth_01`` ... ``seventeenth_12``) are
opaque, so that a reader of an eval's listing does not learn the subjects from the folder names.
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

from make_eighth_practice_cases import _chain, _rot, _slow  # noqa: E402
from make_fourteenth_practice_cases import _rrect  # noqa: E402
from make_sixteenth_practice_cases import _behind, _in_ellipse, _pt  # noqa: E402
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

HANDS = {
    "chinamarker": {"width": 1.8, "color": "#1e1c1a", "opacity": 0.85, "step": 0.8},
    "reedpen": {"width": 1.2, "color": "#5a3a1a", "opacity": 0.9, "step": 1.0},
}

HAND_WORDS = {
    "chinamarker": "china marker (1.8-unit near-black #1e1c1a waxy grease-pencil lines at opacity 0.85: a grainy, "
                   "broken edge from small sideways jitter, a few tiny gaps in long strokes where the wax skipped, "
                   "blunt rounded ends, each stroke drawn in one go with a gentle bow and a little overshoot at "
                   "corners, dots as smudges)",
    "reedpen": "reed pen (1.2-unit brown ink #5a3a1a lines at opacity 0.9 from a cut bamboo reed: angular facets "
               "instead of smooth curves, a little scratchy, long lines drawn as two or three overlapping, slightly "
               "misaligned pieces where the ink ran out, darker where each piece starts, a quick hook at the start "
               "of strokes, dots as dabs)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _normals(q: np.ndarray) -> np.ndarray:
    d = np.gradient(q, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    return np.column_stack([-d[:, 1], d[:, 0]])


def _corner_overshoot(p: np.ndarray, rng, lo: float, hi: float) -> np.ndarray:
    """At each sharp corner (turning more than 50 degrees) the line runs ``lo``-``hi`` units on past
    it before it turns and comes back onto the next leg."""
    out = [p[0]]
    for i in range(1, len(p) - 1):
        d_in, d_out = _unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])
        if np.dot(d_in, d_out) < np.cos(np.radians(50)):
            out.append(p[i] + d_in * rng.uniform(lo, hi))
            out.append(p[i] + d_out * 0.5)
        else:
            out.append(p[i])
    out.append(p[-1])
    return np.asarray(out)


def _gaps(q: np.ndarray, rng) -> list[np.ndarray]:
    """Where the wax skipped: a long stroke (densely sampled) cut at a place or two (most strokes over
    40 units once, over 100 units once or twice, the longest up to three times), 2.3-3 units of it
    dropped at each (about a unit of bare paper once the round caps are drawn)."""
    total = _arclen(q)[-1]
    if total < 40.0:
        return [q]
    n = int(rng.random() < 0.65) if total < 100.0 else int(rng.integers(1, 3)) + int(total > 220.0)
    if n == 0:
        return [q]
    cuts: list[float] = []
    for _ in range(20 * n):
        if len(cuts) == n:
            break
        s = rng.uniform(0.12 * total, 0.88 * total)
        if all(abs(s - c) > 10.0 for c in cuts):
            cuts.append(s)
    pieces, s0 = [], 0.0
    for c in sorted(cuts):
        g = rng.uniform(2.3, 3.0)
        pieces.append(_span(q, s0, c - g / 2))
        s0 = c + g / 2
    pieces.append(_span(q, s0, total))
    return [p for p in pieces if len(p) > 1]


def _blunt(q: np.ndarray, rng) -> np.ndarray:
    """The worn tip's squared-off ends: a half-unit nub turned to one side at each end."""
    a = _unit(q[1] - q[0])
    b = _unit(q[-1] - q[-2])
    na = np.array([-a[1], a[0]]) * rng.choice([-1.0, 1.0]) * rng.uniform(0.4, 0.6)
    nb = np.array([-b[1], b[0]]) * rng.choice([-1.0, 1.0]) * rng.uniform(0.4, 0.6)
    return np.vstack([q[0] + na, q, q[-1] + nb])


def _chinamarker(p: np.ndarray, rng) -> list[np.ndarray]:
    q = _resample(p, 0.5) if len(p) > 1 else p
    total = _arclen(q)[-1]
    if total < 3.0:  # a dot: a small waxy smudge
        c = q.mean(axis=0)
        return [ring(c[0], c[1], 0.7, 0.5, points=7, rot=rng.uniform(0, 180))]
    closed = is_closed(p)
    q = _corner_overshoot(p, rng, 0.8, 1.8)
    if closed:  # in one go: runs a little on past the start
        q = np.vstack([q, _span(_resample(p, 0.5), 0.0, rng.uniform(1.0, 2.5))[1:]])
    q = _resample(q, 0.5)
    s = _arclen(q)
    if not closed:  # the arm's gentle bow over the whole stroke
        bow = rng.uniform(-1.0, 1.0) * min(1.5, 0.012 * s[-1])
        q = q + _normals(q) * (bow * np.sin(np.pi * s / max(s[-1], 1e-9)))[:, None]
    q = q + _slow(q, rng, 0.5, (30.0, 70.0))
    q = _resample(q, HANDS["chinamarker"]["step"])
    q = q + _normals(q) * rng.normal(0.0, 0.22, (len(q), 1))  # the grainy, broken edge
    return [_blunt(piece, rng) if len(piece) > 2 else piece for piece in _gaps(q, rng)]


def _facets(p: np.ndarray, rng) -> np.ndarray:
    """The stiff reed's version of a path: sharp corners and long straight legs kept, every stretch of
    curve put down as straight facets 3.5-6 units long (at least seven to a closed shape), each new
    corner nudged a few tenths of a unit."""
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    keep = {0, len(p) - 1}
    for i, sg in enumerate(seg):
        if sg >= 3.5:
            keep |= {i, i + 1}
    for i in range(1, len(p) - 1):
        if np.dot(_unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])) < np.cos(np.radians(35)):
            keep.add(i)
    keep = sorted(keep)
    total = _arclen(p)[-1]
    cap = total / 7.0 if is_closed(p) else total / 2.0
    out = [p[0]]
    for a, b in zip(keep[:-1], keep[1:]):
        piece = p[a : b + 1]
        s = _arclen(piece)
        if b - a > 1 and s[-1] > 1.0:
            n = max(1, int(round(s[-1] / min(rng.uniform(3.5, 6.0), max(cap, 1.2)))))
            for t in np.linspace(0.0, s[-1], n + 1)[1:]:
                v = np.array([np.interp(t, s, piece[:, 0]), np.interp(t, s, piece[:, 1])])
                out.append(v + (rng.uniform(-0.35, 0.35, 2) if t < s[-1] else 0.0))
        else:
            out.append(p[b])
    return np.asarray(out)


def _flick(q: np.ndarray, rng) -> np.ndarray:
    """The quick hook at the start: the nib comes in from 1.2-2.2 units behind and to one side."""
    d = _unit(q[min(3, len(q) - 1)] - q[0])
    come = _rot(d, rng.choice([-1.0, 1.0]) * rng.uniform(135.0, 160.0)) * rng.uniform(1.2, 2.2)
    return np.vstack([q[0] + come, q])


def _reedpen(p: np.ndarray, rng) -> list[np.ndarray]:
    q = _resample(p, 0.5) if len(p) > 1 else p
    total = _arclen(q)[-1]
    if total < 3.0:  # a dot: a short dab
        c = q.mean(axis=0)
        d = _rot(np.array([0.0, 1.0]), rng.uniform(-30, 30))
        return [line(c - d * 0.7, c + d * 0.7)]
    f = _facets(p, rng)
    if is_closed(p):  # a unit on past the start
        f = np.vstack([f, f[0] + _unit(f[1] - f[0]) * 1.0])
    f = _resample(f, 0.5)
    total = _arclen(f)[-1]
    k = 1 if total < 45.0 else (2 if total < 115.0 else 3)
    cuts = [0.0] + [total * (i + rng.uniform(-0.12, 0.12)) / k for i in range(1, k)] + [total]
    out = []
    for i in range(k):
        s0 = cuts[i] - (rng.uniform(1.5, 3.0) if i else 0.0)
        piece = _span(f, max(0.0, s0), cuts[i + 1])
        if i:  # the fresh dip: laid down a little off the line
            d = _unit(piece[-1] - piece[0])
            off = np.array([-d[1], d[0]]) * rng.choice([-1.0, 1.0]) * rng.uniform(0.4, 0.9)
            ang = np.radians(rng.uniform(-1.5, 1.5))
            c, s = np.cos(ang), np.sin(ang)
            r = piece - piece[0]
            piece = piece[0] + off + np.column_stack([c * r[:, 0] - s * r[:, 1], s * r[:, 0] + c * r[:, 1]])
        if i == 0 or rng.random() < 0.6:
            piece = _flick(piece, rng)
        piece = _resample(piece, HANDS["reedpen"]["step"])
        out.append(piece + rng.normal(0.0, 0.2, piece.shape))  # the scratchy fibres
    return out


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "chinamarker":
        return _chinamarker(p, rng)
    return _reedpen(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _polar(cx, cy, pts) -> np.ndarray:
    """Points given as (angle in degrees, radius) about (cx, cy), y down."""
    return np.array([(cx + r * np.cos(np.radians(a)), cy + r * np.sin(np.radians(a))) for a, r in pts])


def _grass(x, y, h=7) -> np.ndarray:
    return line((x, y), (x + 2, y - h), (x + 4, y), (x + 6, y - h + 2), (x + 8, y))


# ---------------------------------------------------------------- the twelve cases


def _hourglass():
    table = line((10, 232), (246, 232))
    top = _rrect(74, 28, 182, 40, 4)
    bottom = _rrect(74, 216, 182, 228, 4)
    posts = [line((84, 40), (84, 216)), line((90, 40), (90, 216)), line((166, 40), (166, 216)),
             line((172, 40), (172, 216))]  # fmt: skip
    knobs = [ring(87, 42, 3.5, 2.5, points=12), ring(169, 42, 3.5, 2.5, points=12),
             ring(87, 214, 3.5, 2.5, points=12), ring(169, 214, 3.5, 2.5, points=12)]  # fmt: skip
    left = smooth((102, 40), (98, 62), (104, 90), (121, 118), (125, 128), (121, 138), (104, 166), (98, 194),
                  (102, 216), per=7)  # fmt: skip
    right = left * (-1, 1) + (256, 0)
    shine = smooth((108, 54), (107, 70), (112, 86), per=5)
    finial = line((120, 28), (124, 22), (132, 22), (136, 28))
    kept = [table, top, bottom, *posts, *knobs, left, right, shine, finial]
    surface = smooth((107, 92), (118, 97), (128, 104), (138, 97), (149, 92), per=6)
    stream = line((128, 126), (128, 175))
    heap = smooth((99, 200), (112, 190), (128, 177), (144, 190), (157, 200), per=6)
    grains = [_pt(x, y) for x, y in ((120, 110), (128, 116), (136, 110), (116, 202), (128, 193), (140, 203),
                                     (124, 208), (134, 209), (108, 209), (148, 209))]  # fmt: skip
    return kept, [surface, stream, heap, *grains]


def _old_man():
    ground = line((6, 224), (250, 224))
    hills = smooth((6, 150), (60, 130), (120, 146), (180, 126), (250, 142), per=8)

    def behind_him(x, y):
        return 94 < x < 142 and 76 < y < 170 or _in_ellipse(x, y, 153, 140, 7, 7)

    sun = ring(206, 44, 12, points=24)
    head = ring(112, 62, 14, 15, points=28)
    cap = _chain(arc(111, 58, 15, 12, 180, 360, points=12), line((126, 58), (134, 60), (96, 58)))
    glasses = [ring(114, 64, 3.5, points=10), ring(123, 64, 3.5, points=10), line((117.5, 64), (119.5, 64))]
    moustache = smooth((114, 70), (119, 73), (124, 70), per=4)
    ear = arc(99, 64, 3, 4, 90, 270, points=6)
    coat = line((102, 78), (124, 78), (134, 96), (140, 168), (96, 168), (98, 96), (102, 78))
    buttons = [_pt(126, 110), _pt(128, 128), _pt(130, 146)]
    arm = [line((126, 82), (144, 108), (152, 135)), line((130, 100), (140, 116), (148, 136))]
    hand = ring(153, 140, 4.5, points=12)
    back_arm = line((104, 86), (96, 120), (100, 136))
    legs = [line((106, 168), (104, 216)), line((126, 168), (130, 216))]
    shoes = [line((104, 216), (94, 216), (94, 222), (110, 222), (108, 216)),
             line((130, 216), (128, 222), (146, 222), (144, 216), (130, 216))]  # fmt: skip
    tufts = [_grass(30, 224), _grass(200, 224), _grass(222, 224)]
    kept = [ground, *_behind(hills, behind_him), sun, head, cap, *glasses, moustache, ear, coat, *buttons, *arm, hand,
            back_arm, *legs, *shoes, *tufts]  # fmt: skip
    top, foot = np.array([156.0, 133.0]), np.array([166.0, 214.0])
    d = _unit(foot - top)
    n = np.array([-d[1], d[0]])
    stick = _chain(arc(149, 133, 7, 7, 180, 360, points=10), line(top, foot))
    tip = line(foot + n * 3, foot + n * 3 + d * 8, foot - n * 3 + d * 8, foot - n * 3)
    band = line(top + d * 16 + n * 3, top + d * 16 - n * 3)
    return kept, [stick, tip, band]


def _scorpion():
    ground = line((6, 204), (250, 204))
    body = smooth((88, 166), (110, 158), (140, 158), (166, 162), (178, 172), (166, 182), (140, 186), (110, 186),
                  (88, 182), (82, 174), closed=True, per=6)  # fmt: skip
    head = smooth((90, 164), (76, 164), (66, 170), (68, 180), (90, 184), per=6)
    eyes = [_pt(74, 168), _pt(79, 167)]
    bands = [arc(x, 172, 4, 13, -70, 70, points=8) for x in (104, 120, 136, 152)]
    pincer = [(52, 160), (44, 154), (34, 153), (22, 149), (27, 156), (36, 162), (27, 166), (19, 171), (32, 174),
              (46, 172), (52, 168), (52, 160)]  # fmt: skip
    far_pincer = [(62 + 0.85 * (x - 52), 142 + 0.85 * (y - 164)) for x, y in pincer]
    claws = [line((70, 178), (60, 178), (52, 166)), line(*pincer), line((76, 166), (70, 154), (62, 146)),
             line(*far_pincer)]  # fmt: skip
    legs = [line((x, 184), (x - 6, 192), (x - 12, 204)) for x in (100, 118, 136, 154)]
    far_legs = [line((x, 182), (x - 4, 190), (x - 9, 201)) for x in (109, 127, 145, 163)]
    pebbles = [arc(206, 204, 8, 5, 180, 360, points=10), arc(222, 204, 5, 3, 180, 360, points=8)]
    sun = ring(40, 48, 13, points=26)
    cactus = [line((230, 204), (230, 150)), line((240, 204), (240, 150)), arc(235, 150, 5, 5, 180, 360, points=6),
              line((230, 176), (222, 176), (222, 162)), line((230, 170), (226, 170), (226, 162)),
              arc(224, 162, 2, 2, 180, 360, points=4)]  # fmt: skip
    kept = [ground, body, head, *eyes, *bands, *claws, *legs, *far_legs, *pebbles, sun, *cactus]
    path = smooth((174, 166), (190, 152), (196, 128), (188, 104), (170, 92), (152, 94), (144, 106), per=14)
    s = _arclen(path)
    segs = []
    for k, t in enumerate(np.linspace(0.04, 0.88, 10)):
        i = int(np.searchsorted(s, t * s[-1]))
        d = path[min(i + 1, len(path) - 1)] - path[max(i - 1, 0)]
        ang = np.degrees(np.arctan2(d[1], d[0]))
        segs.append(ring(path[i, 0], path[i, 1], 8.0 - 0.25 * k, 6.5 - 0.25 * k, points=18, rot=ang))
    end = path[int(np.searchsorted(s, 0.96 * s[-1]))]
    bulb = ring(end[0], end[1] + 1, 6.5, 5, points=16, rot=70)
    barb = smooth((end[0] - 2, end[1] + 6), (end[0] - 6, end[1] + 13), (end[0] - 3, end[1] + 20), per=4)
    return kept, [*segs, bulb, barb]


def _bowling():
    lane = [line((40, 252), (90, 112)), line((216, 252), (166, 112))]
    gutters = [line((22, 252), (80, 112)), line((234, 252), (176, 112))]
    pit = line((80, 112), (176, 112))
    mask = [rect(74, 24, 182, 72), line((74, 58), (182, 58)), line((74, 64), (182, 64))]
    foul = line((42, 238), (214, 238))
    arrows = [line((x - 4, 194), (x, 184), (x + 4, 194)) for x in (84, 106, 128, 150, 172)]
    dots = [_pt(x, 214) for x in (96, 118, 138, 160)]
    ball = ring(128, 216, 15, points=32)
    holes = [ring(123, 210, 2.2, points=8), ring(131, 210, 2.2, points=8), ring(127, 218, 2.6, points=8)]
    kept = [*lane, *gutters, pit, *mask, foul, *arrows, *dots, ball, *holes]

    def pin(x, b, h=46.0):
        k = h / 34.0

        def at(dx, dy):
            return (x + 1.15 * k * dx, b - k * dy)

        outline = smooth(at(-3.5, 0), at(-5.5, 8), at(-5, 14), at(-2.2, 21), at(-3, 27), at(-2.4, 32), at(0, 34),
                         at(2.4, 32), at(3, 27), at(2.2, 21), at(5, 14), at(5.5, 8), at(3.5, 0), per=4)  # fmt: skip
        outline = _chain(outline, line(at(3.5, 0), at(-3.5, 0)))
        stripes = [line(at(-2.4, 22.5), at(2.4, 22.5)), line(at(-2.3, 20.5), at(2.3, 20.5))]
        return [outline, *stripes]

    return kept, [*pin(128, 124), *pin(107, 127), *pin(149, 127)]


def _fan():
    table = line((10, 228), (246, 228))
    base = _rrect(82, 208, 174, 226, 8)
    buttons = [rect(100, 212, 110, 218), rect(116, 212, 126, 218), rect(132, 212, 142, 218)]
    neck = [line((122, 162), (120, 208)), line((134, 162), (136, 208))]
    joint = ring(128, 164, 7, points=18)
    guard = ring(128, 100, 60, points=64)
    rim = ring(128, 100, 55, points=60)
    hub = ring(128, 100, 10, points=24)
    cap = ring(128, 100, 4, points=12)
    spokes = [line((128 + 12 * np.cos(a), 100 + 12 * np.sin(a)), (128 + 55 * np.cos(a), 100 + 55 * np.sin(a)))
              for a in np.radians(np.arange(0, 360, 45) + 22.5)]  # fmt: skip
    cord = smooth((174, 220), (196, 226), (214, 240), (240, 244), (254, 240), per=6)
    kept = [table, base, *buttons, *neck, joint, guard, rim, hub, cap, *spokes, cord]

    def blade(theta):
        return smooth(*_polar(128, 100, ((theta - 14, 11), (theta - 30, 28), (theta - 30, 42), (theta - 18, 50),
                                          (theta, 50), (theta + 12, 44), (theta + 14, 28), (theta + 10, 11))),
                      per=6)  # fmt: skip

    return kept, [blade(-90), blade(30), blade(150)]


def _piano():
    floor = line((6, 212), (250, 212))
    lid = line((34, 56), (186, 56), (186, 62), (34, 62), (34, 56))
    sides = [line((40, 62), (40, 210)), line((180, 62), (180, 210))]
    panel = rect(52, 70, 168, 120)
    stand = [line((80, 120), (82, 92), (128, 92), (126, 120)),
             *[line((86, y), (124, y)) for y in (100, 104, 108)]]  # fmt: skip
    fall = line((40, 126), (180, 126))
    cheeks = [rect(40, 126, 50, 152), rect(170, 126, 180, 152)]
    rail = line((50, 152), (170, 152))
    lower = rect(52, 160, 168, 200)
    legs = [line((46, 152), (46, 210)), line((174, 152), (174, 210))]
    pedals = [line((116, 210), (116, 204), (122, 204)), line((134, 204), (140, 204), (140, 210))]
    metronome = [line((140, 56), (148, 20), (158, 20), (166, 56), (140, 56)), line((144, 44), (162, 44)),
                 line((153, 44), (160, 24)), rect(155, 30, 160, 34)]  # fmt: skip
    seat = ring(218, 156, 22, 6, points=28)
    seat_side = arc(218, 160, 22, 6, 0, 180, points=14)
    stool_legs = [line((200, 162), (196, 210)), line((236, 162), (240, 210)), line((218, 166), (218, 208))]
    bar = line((198, 190), (238, 190))
    kept = [floor, lid, *sides, panel, *stand, fall, *cheeks, rail, lower, *legs, *pedals, *metronome, seat, seat_side,
            *stool_legs, bar]  # fmt: skip
    w = 120.0 / 14.0
    whites = [line((50 + w * i, 126), (50 + w * i, 152)) for i in range(1, 14)]
    zig = [(dx, 127 if j % 2 == 0 else 141) for j, dx in enumerate((-2, -1, 0, 1, 2))]
    blacks = [line(*[(50 + w * i + dx, y) for dx, y in zig]) for i in (1, 2, 4, 5, 6, 8, 9, 11, 12, 13)]  # coloured in
    return kept, [*whites, *blacks]


def _lunchbox():
    table = line((6, 226), (250, 226))
    front = rect(46, 160, 180, 218)
    back_edge = line((46, 160), (80, 120), (214, 120), (180, 160))
    side = line((180, 218), (214, 178), (214, 120))
    lid = line((80, 120), (70, 50), (204, 50), (214, 120))
    lid_rim = line((84, 114), (76, 58), (198, 58), (208, 114))
    handle = smooth((112, 50), (116, 38), (136, 34), (156, 38), (160, 50), per=6)
    latch = [rect(106, 160, 120, 170), rect(108, 170, 118, 176)]
    stripe = line((46, 196), (180, 196), (214, 156))
    stars = [line((140, 176), (146, 188), (132, 180), (150, 180), (136, 188), (140, 176)),
             line((64, 176), (68, 184), (58, 179), (70, 179), (60, 184), (64, 176))]  # fmt: skip
    kept = [table, front, back_edge, side, lid, lid_rim, handle, *latch, stripe, *stars]

    def in_front(x, y):  # the front slice of bread
        return (92 < x < 152 and y > 108) or _in_ellipse(x, y, 122, 102, 37, 15)

    def hidden(x, y):  # behind the front wall of the box
        return 46 < x < 180 and y > 160

    def slice_(dx, dy):
        return smooth(*[(x + dx, y + dy) for x, y in ((92, 172), (92, 118), (86, 106), (90, 94), (104, 88), (122, 91),
                                                      (140, 88), (154, 94), (158, 106), (152, 118), (152, 172))],
                      per=5)  # fmt: skip

    back = slice_(8, -7)
    front = slice_(0, 0)
    crust = smooth((98, 172), (98, 115), (93, 105), (96, 97), (106, 94), (122, 97), (138, 94), (148, 98), (151, 106),
                   (146, 115), (146, 172), per=5)  # fmt: skip
    edge = _resample(front, 0.5)
    ss = _arclen(edge)
    out = -_normals(edge)  # the outward side (the slice is drawn clockwise)
    lettuce = edge + out * (3.2 + 1.6 * np.sin(2 * np.pi * ss / 6.5))[:, None]  # the frill peeking out all round
    cheese = line((152, 126), (167, 138), (152, 142))
    held = [piece for st in (back, cheese) for piece in _behind(st, lambda x, y: in_front(x, y) or hidden(x, y))]
    held += _behind(lettuce, hidden)
    held += [piece for st in (front, crust) for piece in _behind(st, hidden)]
    return kept, held


def _swan():
    def body_at(x, y):
        return _in_ellipse(x, y, 146, 160, 62, 20) or (150 < x < 212 and 118 < y < 176)

    water = [*_behind(smooth((6, 176), (50, 172), (100, 178), (160, 174), (210, 178), (250, 174), per=8), body_at),
             line((40, 192), (70, 190)), line((120, 194), (160, 192)), line((190, 206), (230, 204)),
             line((24, 214), (60, 212))]  # fmt: skip
    body = smooth((102, 146), (90, 152), (86, 164), (96, 176), (140, 178), (180, 176), (200, 164), (214, 130),
                  per=7)  # fmt: skip
    wing = smooth((106, 152), (126, 138), (156, 125), (186, 120), (214, 130), (204, 142), (182, 152), (154, 162),
                  (126, 164), (110, 160), (106, 152), per=6)  # fmt: skip
    feathers = [smooth((150, 156), (168, 146), (186, 140), per=4), smooth((172, 148), (190, 138), (206, 134), per=4),
                smooth((128, 158), (146, 150), (162, 146), per=4)]  # fmt: skip
    ripples = [arc(148, 180, 64, 4, 20, 160, points=16)]
    reeds = [smooth((228, 178), (226, 130), (222, 100), per=6), smooth((236, 176), (238, 126), (242, 94), per=6),
             smooth((244, 178), (248, 150), (254, 130), per=6)]  # fmt: skip
    cattails = [ring(222, 96, 3, 8, points=14, rot=-6), ring(242, 90, 3, 8, points=14, rot=6)]
    sun = ring(40, 40, 12, points=24)
    kept = [*water, body, wing, *feathers, *ripples, *reeds, *cattails, sun]
    neck_front = smooth((88, 156), (76, 132), (74, 104), (82, 84), (90, 72), per=7)
    neck_back = smooth((104, 146), (92, 128), (90, 104), (96, 88), (102, 78), per=7)
    head = smooth((90, 72), (88, 62), (96, 56), (106, 60), (104, 70), (102, 78), per=5)
    beak = line((89, 63), (74, 70), (90, 69))
    knob = _pt(90, 62)
    eye = _pt(98, 62)
    return kept, [neck_front, neck_back, head, beak, knob, eye]


def _fountain():
    ground = line((6, 206), (250, 206))
    path = [line((100, 206), (70, 252)), line((156, 206), (186, 252))]
    kept = [ground, *path]
    for x0, x1, ph in ((12, 82, 0.4), (174, 244, 1.3)):
        t = np.linspace(np.pi, 2 * np.pi, 90)
        cx, rx = (x0 + x1) / 2, (x1 - x0) / 2
        r = 1.0 + 0.07 * np.abs(np.sin(5.5 * (t - np.pi) + ph))
        kept.append(np.column_stack([cx + rx * r * np.cos(t), 206 + 50 * r * np.sin(t)]))
        kept += [arc(cx - 13, 176, 7, 6, 200, 300, points=6), arc(cx + 12, 190, 7, 6, 240, 340, points=6)]
    cloud = smooth((150, 40), (154, 28), (168, 26), (176, 18), (192, 22), (198, 32), (194, 42), (150, 40), per=5)
    pebbles = [_pt(112, 224), _pt(140, 236), _pt(128, 216), _pt(94, 240)]
    kept += [cloud, *pebbles]
    rim = ring(128, 184, 40, 7, points=36)
    basin = _chain(line((88, 184), (92, 204)), arc(128, 204, 36, 3, 180, 0, points=12), line((164, 204), (168, 184)))
    column = [line((122, 185), (122, 159)), line((134, 185), (134, 159))]
    bowl = _chain(arc(128, 150, 28, 4, 180, 360, points=14), smooth((156, 150), (144, 159), (128, 161), (112, 159),
                                                                   (100, 150), per=5))  # fmt: skip
    spout = [line((126, 148), (126, 130)), line((130, 148), (130, 130)), ring(128, 127, 3, points=10)]
    jets = [smooth((127, 123), (120, 110), (110, 108), (104, 116), (106, 144), per=6),
            smooth((129, 123), (136, 110), (146, 108), (152, 116), (150, 144), per=6),
            smooth((126, 124), (121, 116), (116, 122), (115, 144), per=5),
            smooth((130, 124), (135, 116), (140, 122), (141, 144), per=5)]  # fmt: skip
    spill = [smooth((100, 152), (96, 164), (95, 180), per=4), smooth((104, 156), (101, 168), (101, 180), per=4),
             smooth((156, 152), (160, 164), (161, 180), per=4),
             smooth((152, 156), (155, 168), (155, 180), per=4)]  # fmt: skip
    drops = [_pt(98, 116), _pt(158, 116), _pt(92, 172), _pt(166, 170)]
    return kept, [rim, basin, *column, bowl, *spout, *jets, *spill, *drops]


def _scales():
    table = line((10, 226), (246, 226))
    foot = line((88, 224), (100, 206), (156, 206), (168, 224), (88, 224))
    plinth = line((106, 206), (112, 198), (144, 198), (150, 206))
    column = [line((124, 198), (124, 70)), line((132, 198), (132, 70))]
    collar = rect(120, 150, 136, 156)
    beam = line((50, 68), (206, 68), (206, 74), (50, 74), (50, 68))
    pivot = ring(128, 71, 5, points=14)
    finial = [line((128, 66), (128, 50)), ring(128, 46, 4, points=12)]
    hooks = [ring(52, 78, 3, points=10), ring(204, 78, 3, points=10)]
    scroll = [arc(112, 214, 4, 4, 90, 360, points=8), arc(144, 214, 4, 4, 180, 450, points=8)]
    kept = [table, foot, plinth, *column, collar, beam, pivot, *finial, *hooks, *scroll]

    def pan(x, y):
        return [line((x, 81), (x - 24, y)), line((x, 81), (x + 24, y)), line((x, 81), (x, y - 4)),
                ring(x, y, 26, 5, points=32), arc(x, y, 26, 12, 0, 180, points=16)]  # fmt: skip

    return kept, [*pan(52, 150), *pan(204, 150)]


def _front(x, y0):
    """The front curve of the well's round wall, ``y0`` at its ends."""
    return y0 + 10.0 * np.sqrt(max(0.0, 1.0 - ((x - 96.0) / 42.0) ** 2))


def _well():
    ground = line((6, 206), (250, 206))
    rim = ring(96, 150, 42, 10, points=40)
    wall = _chain(line((54, 150), (54, 198)), arc(96, 198, 42, 10, 180, 0, points=18), line((138, 198), (138, 150)))
    courses = [arc(96, 166, 42, 10, 0, 180, points=18), arc(96, 182, 42, 10, 0, 180, points=18)]
    joints = [line((x, _front(x, 150)), (x, _front(x, 166))) for x in (72, 110)]
    joints += [line((x, _front(x, 166)), (x, _front(x, 182))) for x in (90, 126, 60)]
    joints += [line((x, _front(x, 182)), (x, _front(x, 198))) for x in (74, 112)]
    posts = [line((62, 148), (62, 84)), line((130, 148), (130, 84))]
    roof = line((44, 90), (96, 52), (148, 90), (44, 90))
    shingles = [line((70, 71), (122, 71)), line((60, 80), (132, 80))]
    axle = line((62, 110), (130, 110))
    crank = line((130, 110), (142, 110), (142, 122), (148, 122))
    rope = line((96, 110), (96, 136))
    bucket = line((89, 136), (103, 136), (101, 146), (91, 146), (89, 136))
    tufts = [_grass(20, 206), _grass(150, 206), _grass(236, 206)]
    flowers = [ring(30, 194, 3, points=10), line((30, 197), (30, 206)), ring(160, 192, 3, points=10),
               line((160, 195), (160, 206))]  # fmt: skip
    kept = [ground, rim, wall, *courses, *joints, *posts, roof, *shingles, axle, crank, rope, bucket, *tufts, *flowers]

    def boards(x, y):
        return (170 < x < 226 and 102 < y < 120) or (164 < x < 222 and 130 < y < 148)

    post = _behind(rect(192, 92, 199, 206), boards)
    right_arm = line((170, 102), (224, 102), (236, 111), (224, 120), (170, 120), (170, 102))
    left_arm = line((222, 130), (166, 130), (154, 139), (166, 148), (222, 148), (222, 130))
    words = [line((176, 111), (182, 109), (186, 113), (190, 109), (202, 112), (214, 110)),
             line((168, 139), (180, 137), (186, 141), (204, 138), (214, 140))]  # fmt: skip
    return kept, [*post, right_arm, left_arm, *words]


def _telescope():
    ground = line((6, 226), (250, 226))
    d = _unit(np.array([120.0, -56.0]))
    n = np.array([-d[1], d[0]])

    def tube(a, length, half):
        a = np.asarray(a, float)
        b = a + d * length
        return line(a + n * half, b + n * half, b - n * half, a - n * half, a + n * half)

    base = np.array([60.0, 146.0])
    eyepiece = tube(base, 14, 4)
    draw_tube = tube(base + d * 14, 26, 7)
    main = tube(base + d * 40, 96, 12)
    shade = tube(base + d * 136, 18, 14)
    lens_end = base + d * 154
    lens = ring(lens_end[0], lens_end[1], 4, 14, points=22, rot=np.degrees(np.arctan2(d[1], d[0])))
    finder_a = base + d * 60 - n * 18
    finder = tube(finder_a, 30, 4)
    finder_feet = [line(finder_a + d * 6 - n * -4, finder_a + d * 6 - n * -6),
                   line(finder_a + d * 24 - n * -4, finder_a + d * 24 - n * -6)]  # fmt: skip
    band = [line(base + d * 80 + n * 12, base + d * 80 - n * 12), line(base + d * 86 + n * 12, base + d * 86 - n * 12)]
    mount_c = base + d * 83 + n * 16
    mount = line(mount_c + (-7, -2), mount_c + (7, -2), mount_c + (6, 10), mount_c + (-6, 10), mount_c + (-7, -2))
    knob = ring(mount_c[0] + 11, mount_c[1] + 4, 3, points=10)
    moon = _chain(arc(208, 40, 14, 14, 60, 300, points=18), arc(218, 40, 12.45, 12.45, 256, 104, points=14))
    stars = [line((x - 3, y), (x + 3, y)) for x, y in ((40, 40), (96, 28), (150, 50), (236, 96), (30, 96))]
    stars += [line((x, y - 3), (x, y + 3)) for x, y in ((40, 40), (96, 28), (150, 50), (236, 96), (30, 96))]
    tufts = [_grass(24, 226), _grass(220, 226)]
    kept = [ground, eyepiece, draw_tube, main, shade, lens, finder, *finder_feet, *band, mount, knob, moon, *stars,
            *tufts]  # fmt: skip
    top = mount_c + (0, 10)
    legs = [line(top, (86, 224)), line(top, (204, 224)), line(top + (2, 0), (156, 214))]
    feet = [line((82, 224), (90, 224)), line((200, 224), (208, 224))]
    tray = line(top + (-26, 46), top + (29, 48), top + (8, 40), top + (-26, 46))
    return kept, [*legs, *feet, tray]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "seventeenth_01": ("reedpen", "part", "hourglass has no sand in it?? draw the sand runing through", 2801,
                       _hourglass),
    "seventeenth_02": ("chinamarker", "new object", "grandpa cant get far without his walking stick, give him one",
                       2901, _old_man),
    "seventeenth_03": ("chinamarker", "part", "Draw the scorpion's tail curled up over its back, with the stinger.",
                       2902, _scorpion),
    "seventeenth_04": ("reedpen", "new object", "set up 3 bowling pins at the end of the lane", 2802, _bowling),
    "seventeenth_05": ("reedpen", "part", "fan's got no blades haha. it needs 3", 2803, _fan),
    "seventeenth_06": ("chinamarker", "part", "can you add the keys to the piano? black and white ones", 2903, _piano),
    "seventeenth_07": ("reedpen", "new object", "pack a sandwich in the lunchbox for me", 2804, _lunchbox),
    "seventeenth_08": ("chinamarker", "part", "how do i finish the swan - it needs the long curvy neck and head",
                       2904, _swan),
    "seventeenth_09": ("chinamarker", "new object", "put a little fountain in between the two bushes", 2905,
                       _fountain),
    "seventeenth_10": ("reedpen", "part", "scales r no good without both pans hanging off the beam, add them", 2805,
                       _scales),
    "seventeenth_11": ("reedpen", "new object", "stick a wooden signpost in the ground next to the well", 2806, _well),
    "seventeenth_12": ("chinamarker", "part", "telescope needs a tripod to stand on", 2906, _telescope),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_seventeenth_practice_cases.py",
        ("seventeenth held-out", "seventeenth held-out"),
        "practice_cases_seventeenth",
    )


if __name__ == "__main__":
    main()

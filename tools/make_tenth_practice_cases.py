"""Write a tenth held-out practice set of line drawings in two new hands (dip pen, tablet stylus).

    python tools/make_tenth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_tenth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports, with the eighth set's ``_slow`` wander and ``_chain``), for
``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``dippen`` -- 1.3-unit blue-black (#1c2340) lines from a steel nib dipped in ink: a scratchy line
                (a fine random jitter of a fifth of a unit over a slow half-unit drift), an ink blot
                where the loaded nib first touches the paper (a filled spot some 3-6 units across at
                the start of every stroke, bigger on longer strokes), sometimes a smaller blot where the pen rests at the end, now
                and then a speck of spattered ink beside a blot, and long strokes broken where the
                ink runs out (after 130-190 units of line the pen is lifted, re-dipped and set down
                again a unit or two on, with a fresh blot);
* ``stylus`` -- 4.5-unit teal (#0d7a6b) lines from a stylus on a drawing tablet with the app's stroke
                stabiliser on: perfectly uniform and smooth (no wobble, no drift), curves slightly
                simplified (the app keeps a curve only to within a unit, then smooths it again, so
                small wiggles and sharp corners come out rounded), closed shapes closed exactly, and
                open strokes ending a unit or two short of where the pen lifted (the stabiliser
                trails the pen).

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (three in a count, one worn, one held, three placed by words such as "inside" or "in
the top right corner"), drawn in the same hand where the author would put it. The subjects are
animals, people and what they wear or hold, food, the outdoors, sports and music. The case ids
(``tenth_01`` ... ``tenth_12``) are opaque, so that a reader of an eval's listing does not learn
the subjects from the folder names. The drawings were authored for this held-out set by a helper
who did not read the project's guide or shape-drawing code (src/), its docs, its tests'
expectations, nor any scores or eval results on the other practice sets, so they carry the
author's own idea of each part, not the program's; each was checked by eye from a rendering of its
partial and full drawing. Deterministic: a fixed seed per case; full.svg is exactly the partial
strokes followed by the held-out strokes.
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
    "dippen": {"width": 1.3, "color": "#1c2340", "opacity": None, "step": 1.5},
    "stylus": {"width": 4.5, "color": "#0d7a6b", "opacity": None, "step": 3.0},
}

HAND_WORDS = {
    "dippen": "dip pen (1.3-unit #1c2340 scratchy lines, an ink blot at the start of each stroke and sometimes at "
              "its end, long strokes broken and restarted where the ink runs out)",
    "stylus": "tablet stylus (4.5-unit #0d7a6b lines, perfectly smooth and uniform, curves slightly simplified and "
              "corners rounded by the stabiliser, open strokes ending a little short)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _blot(c, r: float, rng, inward: bool = True) -> np.ndarray:
    """An ink blot: a tight spiral about ``c`` (rings closer than the line is wide, so it fills),
    from its rim in to ``c`` (where a stroke then sets off) or from ``c`` out to its rim."""
    c = np.asarray(c, float)
    turns = max(1.5, r / 0.75)
    n = int(2 * np.pi * r * turns) + 8
    t = np.linspace(0.0, 1.0, n)
    rr = r * (1 - t) if inward else r * t
    a = rng.uniform(0, 2 * np.pi) + rng.choice([-1.0, 1.0]) * 2 * np.pi * turns * t
    squash = rng.uniform(0.75, 1.0)
    return c + np.column_stack([rr * np.cos(a), squash * rr * np.sin(a)])


def _dippen(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["dippen"]["step"]
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    q = q + _slow(q, rng, 0.5, (30.0, 80.0)) + rng.normal(0.0, 0.2, q.shape)
    total = _arclen(q)[-1]
    pieces, s0 = [], 0.0
    while True:  # a fresh dip lasts 130-190 units of line; then the pen is lifted and re-dipped
        load = rng.uniform(130.0, 190.0)
        if total - s0 <= load + 25.0:
            pieces.append((s0, total))
            break
        pieces.append((s0, s0 + load))
        s0 += load + rng.uniform(1.2, 2.5)
    out = []
    for a, b in pieces:
        seg = _resample(_span(q, a, b), step)
        long_ = b - a > 10.0
        parts = [_blot(seg[0], rng.uniform(0.8, 1.2) + min(1.0, (b - a) / 80.0), rng), seg[1:]]
        if long_ and rng.random() < 0.4:  # the pen rests a moment at the end
            parts.append(_blot(seg[-1], rng.uniform(0.7, 1.3), rng, inward=False)[1:])
        out.append(np.vstack(parts))
        if long_ and rng.random() < 0.12:  # a speck of spattered ink
            ang, d = rng.uniform(0, 2 * np.pi), rng.uniform(3.5, 6.5)
            out.append(_blot(seg[0] + d * np.array([np.cos(ang), np.sin(ang)]), 0.6, rng))
    return out


def _seg_dist(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    L2 = float(ab @ ab)
    if L2 < 1e-12:
        return np.linalg.norm(p - a, axis=1)
    t = np.clip((p - a) @ ab / L2, 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)


def _simplify(p: np.ndarray, tol: float) -> np.ndarray:
    """Ramer-Douglas-Peucker: the fewest of the points that keep the path to within ``tol``."""
    keep = np.zeros(len(p), bool)
    keep[0] = keep[-1] = True
    stack = [(0, len(p) - 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2:
            continue
        d = _seg_dist(p[i + 1 : j], p[i], p[j])
        k = int(np.argmax(d))
        if d[k] > tol:
            m = i + 1 + k
            keep[m] = True
            stack += [(i, m), (m, j)]
    return p[keep]


def _soften(q: np.ndarray, sigma: float, closed: bool) -> np.ndarray:
    """A Gaussian smoothing of a (1-unit spaced) path; ends held for an open one, wrapped for a closed one."""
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


def _stylus(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["stylus"]["step"]
    closed = is_closed(p)
    q = _resample(p, 1.0)
    if len(q) < 2:
        return []
    total = _arclen(q)[-1]
    if closed:
        q[-1] = q[0]
    elif total > 16.0:  # the stabiliser trails the pen: the line stops a little short
        q = _span(q, 0.0, total - rng.uniform(1.0, 2.5))
    q = _simplify(q, 1.0)
    q = _soften(_resample(q, 1.0), 3.0, closed)
    return [_resample(_simplify(q, 0.15), step)]


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "dippen":
        return _dippen(p, rng)
    return _stylus(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _place(strokes, origin, angle=0.0, scale=1.0, flip=False) -> list[np.ndarray]:
    """Strokes drawn in a local frame (x along the thing, y across it) put on the page at ``origin``,
    turned by ``angle`` degrees (y down) and scaled; ``flip`` mirrors the local x first."""
    c, s = np.cos(np.radians(angle)), np.sin(np.radians(angle))
    out = []
    for p in strokes:
        p = np.asarray(p, float) * scale
        if flip:
            p = p * (-1.0, 1.0)
        out.append(np.asarray(origin, float) + np.column_stack([c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1]]))
    return out


def _sides(spine: np.ndarray, widths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    d = np.gradient(spine, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    n = np.column_stack([-d[:, 1], d[:, 0]])
    w = np.asarray(widths, float)[:, None]
    return spine + n * w, spine - n * w


def _tube(spine: np.ndarray, w0: float, w1: float) -> np.ndarray:
    """A tapering tube round a spine, open at the spine's start: down one side, round the tip, back up."""
    spine = _resample(spine, 1.0)
    a, b = _sides(spine, np.linspace(w0, w1, len(spine)))
    tip = spine[-1]
    d = _unit(spine[-1] - spine[-2])
    cap = [tip + d * w1 * 0.9]
    return np.vstack([a, cap, b[::-1]])


def _band(a, b, bend, width, gap=1.1) -> np.ndarray:
    """A dark stripe filled in with a pen: a lens from ``a`` to ``b`` and a zigzag back across it."""
    outline = leaf(a, b, bend, width)
    half = len(outline) // 2
    upper, lower = outline[: half + 1], outline[half:][::-1]
    spine = (upper + lower) / 2
    s = _arclen(spine)
    n = max(2, int(s[-1] / gap))
    t = np.linspace(s[-1], 0.0, n)
    ux, uy = np.interp(t, s, upper[:, 0]), np.interp(t, s, upper[:, 1])
    lx, ly = np.interp(t, s, lower[:, 0]), np.interp(t, s, lower[:, 1])
    zig = np.where(np.arange(n)[:, None] % 2 == 0, np.column_stack([ux, uy]), np.column_stack([lx, ly]))
    return np.vstack([outline, zig])


def _turtle(start, heading, length, curvature) -> np.ndarray:
    """A path from ``start`` setting off at ``heading`` degrees, bending by ``curvature(s)`` (degrees a unit)."""
    p, h = np.asarray(start, float), np.radians(heading)
    out = [p.copy()]
    for s in np.arange(0.0, length, 1.0):
        h += np.radians(curvature(s))
        p = p + np.array([np.cos(h), np.sin(h)])
        out.append(p.copy())
    return np.asarray(out)


def _tuft(x, y, h=8.0) -> np.ndarray:
    return line((x - 4, y), (x - 2, y - h), (x, y), (x + 2, y - h * 1.1), (x + 4, y))


# ---------------------------------------------------------------- the twelve cases


def _zebra():
    ground = smooth((8, 224), (70, 222), (140, 225), (200, 222), (248, 224))
    tufts = [_tuft(24, 224), _tuft(116, 224, 7), _tuft(232, 223)]
    body = smooth((150, 104), (112, 101), (76, 103), (58, 112), (51, 132), (57, 152), (76, 162), (112, 165),
                  (146, 161), (166, 148), (171, 128), (164, 110), closed=True)  # fmt: skip
    neck = [smooth((150, 104), (168, 86), (186, 62)), smooth((170, 130), (186, 108), (203, 86))]
    mane = smooth((186, 58), (178, 58), (166, 70), (154, 86), (145, 100))
    mane_ticks = [line((170 - 5 * k, 66 + 7 * k), (175 - 5 * k, 71 + 7 * k)) for k in range(5)]
    head = smooth((186, 56), (198, 53), (214, 68), (228, 88), (233, 103), (223, 112), (209, 104), (199, 88),
                  (189, 72), closed=True)  # fmt: skip
    ears = [leaf((189, 56), (184, 36), (-2, 0), 3.4), leaf((196, 54), (199, 35), (2, 0), 3.4)]
    eye = ring(204, 72, 1.6, points=10)
    nostril = ring(226, 104, 1.3, points=8)
    mouth = line((222, 110), (215, 108))
    tail = smooth((53, 122), (44, 136), (40, 162))
    tuft = leaf((40, 160), (36, 184), (-2, 0), 3.5)
    legs = []
    for x0, x1, top in ((66, 64, 156), (84, 86, 162), (140, 138, 162), (156, 160, 154)):
        legs.append(line((x0, top), (x1, 222), (x1 + 9, 222), (x0 + 9, top + 2)))
        legs.append(line((x1, 215), (x1 + 9, 215)))
    kept = [ground, *tufts, body, *neck, mane, *mane_ticks, head, *ears, eye, nostril, mouth, tail, tuft, *legs]

    stripes = [_band((149, 108), (153, 150), (2, 0), 3.0), _band((134, 105), (136, 158), (-2, 0), 3.4),
               _band((119, 104), (119, 160), (-3, 0), 3.4), _band((104, 104), (101, 160), (-3, 0), 3.4),
               _band((89, 105), (86, 155), (-3, 0), 3.2),
               _band((56, 124), (80, 114), (0, 3), 2.8), _band((55, 140), (82, 130), (0, 3), 3.0),
               _band((62, 154), (84, 146), (0, 3), 2.6)]  # fmt: skip
    top_a, top_b = np.array([154.0, 101.0]), np.array([183.0, 66.0])
    bot_a, bot_b = np.array([172.0, 124.0]), np.array([199.0, 89.0])
    for t in (0.18, 0.45, 0.72):
        a, b = top_a + (top_b - top_a) * t, bot_a + (bot_b - bot_a) * t
        stripes.append(_band(a + (b - a) * 0.06, b - (b - a) * 0.08, (0, 0), 2.6))
    stripes += [_band((199, 60), (194, 72), (0, 0), 1.6), _band((209, 70), (200, 80), (0, 0), 1.8),
                _band((216, 80), (205, 90), (0, 0), 1.8)]  # fmt: skip
    for x0, x1, top in ((66, 64, 156), (84, 86, 162), (140, 138, 162), (156, 160, 154)):
        for y in (176, 190, 204):
            f = (y - top) / (222 - top)
            xl = x0 + (x1 - x0) * f
            stripes.append(_band((xl + 1.0, y), (xl + 8.0, y + 2.5), (0, 0), 1.8, gap=0.9))
    return kept, stripes


def _octopus():
    sand = smooth((6, 240), (70, 236), (140, 241), (200, 237), (250, 240))
    mantle = arc(128, 92, 52, 60, 158, 382, points=40)
    eyes = [ring(108, 90, 8, 10), ring(148, 90, 8, 10), ring(110, 93, 2.5, points=10), ring(146, 93, 2.5, points=10)]
    smile = arc(128, 106, 9, 5, 20, 160, points=10)
    weed = [smooth((22, 240), (16, 220), (26, 200), (18, 178), (24, 160)),
            smooth((34, 240), (38, 222), (30, 206), (36, 190))]  # fmt: skip
    bubbles = [ring(214, 54, 6), ring(224, 34, 4), ring(210, 18, 3, points=12)]
    shell = [arc(232, 236, 12, 10, 180, 360, points=16), line((232, 236), (230, 228)), line((232, 236), (238, 228))]
    kept = [sand, mantle, *eyes, smile, *weed, *bubbles, *shell]

    legs = []
    for i in range(8):
        x = 84 + i * 12.6
        y = 114 + 5 * np.sin(np.pi * i / 7)
        heading = 90 + (3.5 - i) * 12
        side = 1.0 if i < 4 else -1.0
        length = 74 + 14 * np.sin(i * 1.7 + 0.4)

        def bend(s, length=length, side=side, ph=i * 1.3):
            curl = side * 11.0 * max(0.0, (s - 0.6 * length) / (0.4 * length)) ** 1.5
            return 1.6 * np.sin(2 * np.pi * s / 44 + ph) + curl

        legs.append(_tube(_turtle((x, y), heading, length, bend), 5.0, 1.2))
    return kept, legs


def _fish(cx, cy, length, facing, tilt=0.0):
    """A little fish in a local frame: body, tail fin, eye and a fin."""
    L, h = length, length * 0.3
    body = smooth((L * 0.5, 0), (L * 0.18, -h), (-L * 0.22, -h * 0.72), (-L * 0.5, 0), (-L * 0.22, h * 0.72),
                  (L * 0.18, h), closed=True, per=8)  # fmt: skip
    t = L * 0.32
    tail = line((-L * 0.48, 0), (-L * 0.5 - t, -t * 0.75), (-L * 0.5 - t * 0.7, 0), (-L * 0.5 - t, t * 0.75),
                (-L * 0.48, 0))  # fmt: skip
    eye = ring(L * 0.28, -h * 0.2, max(1.2, L * 0.045), points=10)
    fin = line((-L * 0.02, -h * 0.95), (-L * 0.2, -h * 1.45), (-L * 0.24, -h * 0.78))
    gill = arc(L * 0.12, 0, L * 0.06, h * 0.55, -70, 70, points=8)
    return _place([body, tail, eye, fin, gill], (cx, cy), angle=tilt, flip=facing < 0)


def _fishbowl():
    table = [line((6, 214), (250, 214)), line((6, 222), (250, 222))]
    bowl = arc(128, 130, 80, 80, -60, 240, points=60)
    rim = ring(128, 61, 40, 7, points=32)
    water = smooth((66, 84), (92, 80), (118, 85), (146, 80), (172, 85), (190, 82))
    pebbles = [ring(x, y, 6, 3.5, points=12) for x, y in
               ((92, 200), (106, 203), (122, 201), (138, 203), (154, 201), (168, 197), (100, 193), (130, 195),
                (146, 194), (84, 193), (176, 190), (116, 194))]  # fmt: skip
    plant = [smooth((78, 192), (72, 170), (80, 150), (74, 128)),
             leaf((76, 176), (62, 162), (0, -3), 4), leaf((77, 160), (90, 146), (0, -3), 4),
             leaf((76, 140), (64, 126), (0, -3), 3.5)]  # fmt: skip
    shine = arc(128, 130, 68, 68, 200, 235, points=10)
    kept = [*table, bowl, rim, water, *pebbles, *plant, shine]
    fish = [*_fish(150, 116, 40, -1, tilt=-4), *_fish(112, 148, 32, 1, tilt=6), *_fish(166, 168, 24, -1, tilt=3)]
    return kept, fish


def _headphones():
    head = ring(128, 104, 40, 46, start=-90)
    hair = [smooth((84, 118), (82, 84), (98, 58), (128, 50), (158, 58), (174, 84), (172, 118)),
            smooth((92, 84), (110, 76), (126, 66), (142, 78), (164, 84)),
            smooth((84, 118), (80, 150), (86, 172)), smooth((172, 118), (176, 150), (170, 172))]  # fmt: skip
    eyes = [ring(112, 106, 3, points=10), ring(144, 106, 3, points=10)]
    nose = line((128, 112), (126, 122), (130, 123))
    mouth = arc(128, 130, 11, 6, 20, 160, points=10)
    neck = [line((118, 148), (118, 168)), line((138, 148), (138, 168))]
    shirt = [smooth((118, 166), (90, 172), (62, 186), (48, 212), (44, 246)),
             smooth((138, 166), (166, 172), (194, 186), (208, 212), (212, 246)),
             line((114, 170), (128, 188), (142, 170))]  # fmt: skip
    kept = [head, *hair, *eyes, nose, mouth, *neck, *shirt]
    band = _chain(arc(128, 104, 56, 62, 196, 344, points=30), arc(128, 104, 49, 55, 344, 196, points=30))
    band = np.vstack([band, band[:1]])
    cups = [ring(78, 112, 11, 19), ring(178, 112, 11, 19), arc(84, 112, 5, 14, 270, 450, points=12),
            arc(172, 112, 5, 14, 90, 270, points=12)]  # fmt: skip
    return kept, [band, *cups]


def _hedgehog():
    ground = smooth((8, 210), (80, 208), (160, 211), (248, 209))
    tufts = [_tuft(20, 210), _tuft(124, 210, 6), _tuft(240, 209)]
    leaf_ = [leaf((208, 206), (244, 196), (0, -4), 6), line((212, 205), (240, 197))]
    face = smooth((102, 122), (86, 126), (68, 140), (52, 154), (42, 162), (38, 168), (44, 174), (58, 178),
                  (74, 190), (90, 199))  # fmt: skip
    cheek = smooth((102, 122), (110, 148), (106, 176), (90, 199))
    belly = smooth((90, 199), (122, 204), (162, 205), (202, 196))
    nose = ring(39, 168, 3.4, points=12)
    eye = ring(72, 148, 2.4, points=10)
    ear = arc(92, 134, 5, 6, 180, 360, points=10)
    feet = [arc(104, 205, 7, 5, 0, 180, points=8), arc(180, 204, 7, 5, 0, 180, points=8)]
    kept = [ground, *tufts, *leaf_, face, cheek, belly, nose, eye, ear, *feet]

    cx, cy, rx, ry = 146, 170, 58, 64
    a0, a1 = np.radians(222), np.radians(384)
    n = 22
    pts = []
    for k in range(2 * n + 1):
        t = a0 + (a1 - a0) * k / (2 * n)
        out = 13.0 if k % 2 else 0.0
        lean = (a1 - a0) / (2 * n) * 0.9 if k % 2 else 0.0
        pts.append((cx + (rx + out) * np.cos(t + lean), cy + (ry + out) * np.sin(t + lean)))
    pts = [(102, 122), *pts[1:-1], (202, 196)]
    spines = [line(*pts)]
    for f, m, sweep in ((0.74, 7, (236, 352)), (0.46, 4, (250, 330))):
        for t in np.radians(np.linspace(*sweep, m)):
            p0 = np.array([cx + rx * f * np.cos(t), cy + ry * f * np.sin(t)])
            d = np.array([np.cos(t + 0.6), np.sin(t + 0.6)])
            spines.append(line(p0, p0 + d * 11))
    return kept, spines


def _burger():
    plate = ring(128, 214, 106, 18, points=48)
    plate_in = arc(128, 212, 82, 10, 15, 165, points=20)
    bun = smooth((56, 182), (58, 198), (76, 206), (180, 206), (198, 198), (200, 182), (56, 182), per=6)
    edge = [(x, 156 - 2.5 * (k % 2)) for k, x in enumerate(range(60, 200, 12))]
    under = [(x, 181 + 2.5 * (k % 2)) for k, x in enumerate(range(196, 56, -12))]
    patty = smooth((50, 168), *edge, (206, 168), *under, (50, 168), per=6)
    grill = [line((80, 166), (90, 174)), line((118, 164), (128, 172)), line((156, 166), (166, 174))]
    cheese = line((50, 152), (206, 149), (198, 172), (180, 152), (118, 153), (106, 174), (92, 153), (66, 154),
                  (50, 152))  # fmt: skip
    lettuce = smooth((44, 144), (54, 134), (66, 142), (80, 134), (94, 142), (108, 134), (122, 142), (136, 134),
                     (150, 142), (164, 134), (178, 142), (192, 134), (206, 142), (214, 138))  # fmt: skip
    kept = [plate, plate_in, bun, patty, *grill, cheese, lettuce]
    top = smooth((52, 134), (56, 102), (84, 70), (128, 58), (172, 70), (200, 102), (204, 134), (128, 138), (52, 134),
                 per=8)  # fmt: skip
    seeds = [ring(x, y, 4.5, 2.4, rot=r, points=10) for x, y, r in
             ((98, 88, -20), (126, 78, 0), (156, 86, 20), (112, 106, -10), (142, 104, 10), (176, 104, 30),
              (80, 108, -30))]  # fmt: skip
    return kept, [top, *seeds]


def _sneaker():
    sole = smooth((30, 182), (28, 194), (40, 200), (120, 200), (200, 200), (232, 196), (238, 184), (232, 176),
                  (200, 180), (120, 184), (30, 182), per=8)  # fmt: skip
    tread = [line((x, 200), (x + 4, 193)) for x in range(46, 226, 14)]
    upper = _chain(smooth((32, 182), (28, 150), (34, 120), (42, 110)),
                   smooth((42, 110), (58, 112), (74, 122), (86, 118)),
                   smooth((86, 118), (84, 92), (88, 74), (102, 70), (108, 82), (104, 102)),
                   smooth((104, 102), (170, 146), (204, 158), (226, 168), (234, 178)))  # fmt: skip
    toe = smooth((196, 156), (204, 168), (210, 182))
    heel = smooth((40, 112), (48, 130), (50, 156), (44, 182))
    swash = [smooth((74, 170), (120, 164), (160, 146), (180, 130)), smooth((70, 178), (122, 174), (170, 158),
                                                                          (182, 134))]  # fmt: skip
    a0, a1 = np.array([104.0, 102.0]), np.array([168.0, 144.0])
    b0, b1 = np.array([88.0, 122.0]), np.array([152.0, 162.0])
    panel = smooth(b0 + (-2, -12), b0 + (0, 4), (120, 146), b1 + (0, 4), b1 + (12, 6))
    ts = np.linspace(0.08, 0.92, 5)
    top_row = [a0 + (a1 - a0) * t for t in ts]
    low_row = [b0 + (b1 - b0) * t for t in ts]
    eyelets = [ring(*p, 2.4, points=10) for p in top_row + low_row]
    kept = [sole, *tread, upper, toe, heel, *swash, panel, *eyelets]
    laces = []
    for i in range(4):
        laces.append(line(top_row[i], low_row[i + 1]))
        laces.append(line(low_row[i], top_row[i + 1]))
    knot = (top_row[0] + low_row[0]) / 2 + (-4, -6)
    laces.append(line(low_row[0], knot, top_row[0]))
    laces.append(smooth(knot, (86, 92), (70, 88), (68, 100), (82, 106), knot, per=8))
    laces.append(smooth(knot, (106, 88), (122, 80), (128, 92), (114, 102), knot, per=8))
    laces.append(smooth(knot, (88, 120), (80, 134), (78, 146)))
    laces.append(smooth(knot, (100, 122), (102, 136), (108, 148)))
    return kept, laces


def _noodles():
    table = line((6, 214), (250, 214))
    rim = ring(128, 118, 88, 18, points=48)
    bowl = arc(128, 118, 88, 82, 0, 180, points=36)
    foot = line((100, 196), (104, 210), (152, 210), (156, 196))
    egg = [ring(168, 108, 16, 11), ring(170, 109, 7, 5, points=16)]
    noodles = [smooth((54, 118), (70, 104), (86, 116), (102, 102), (118, 114), (132, 102), (146, 112)),
               smooth((64, 126), (80, 112), (96, 124), (112, 110), (128, 122), (144, 112), (160, 126),
                      (178, 118), (196, 124)),
               smooth((78, 132), (96, 120), (114, 132), (134, 120), (150, 132), (170, 124), (188, 132))]  # fmt: skip
    onion = [ring(84, 124, 3.5, points=10), ring(124, 106, 3.5, points=10), ring(194, 112, 3.5, points=10)]
    kept = [table, rim, bowl, foot, *egg, *noodles, *onion]
    sticks = []
    for (x0, y0), (x1, y1) in (((126, 112), (226, 22)), ((142, 118), (240, 38))):
        p0, p1 = np.array([x0, y0], float), np.array([x1, y1], float)
        n = np.array([-(p1 - p0)[1], (p1 - p0)[0]]) / np.linalg.norm(p1 - p0)
        sticks.append(line(p0 + n * 2.0, p1 + n * 4.0, p1 - n * 4.0, p0 - n * 2.0, p0 + n * 2.0))
    return kept, sticks


def _violin():
    body = smooth((128, 104), (154, 106), (170, 118), (171, 138), (160, 152), (154, 168), (162, 182),
                  (178, 196), (180, 218), (164, 234), (128, 239), (92, 234), (76, 218), (78, 196), (94, 182),
                  (102, 168), (96, 152), (85, 138), (86, 118), (102, 106), closed=True, per=8)  # fmt: skip
    purfling = smooth((128, 110), (152, 112), (164, 122), (165, 138), (154, 150), (148, 168), (156, 184),
                      (172, 198), (173, 217), (160, 229), (128, 233), (96, 229), (83, 217), (84, 198),
                      (100, 184), (108, 168), (102, 150), (91, 138), (92, 122), (104, 112), closed=True, per=8)  # fmt: skip
    fholes = [smooth((106, 160), (102, 168), (108, 180), (104, 194)), smooth((150, 160), (154, 168), (148, 180),
                                                                            (152, 194))]  # fmt: skip
    fdots = [ring(106, 159, 1.5, points=8), ring(104, 195, 1.5, points=8), ring(150, 159, 1.5, points=8),
             ring(152, 195, 1.5, points=8)]  # fmt: skip
    board = smooth((122, 46), (119, 110), (117, 168), (128, 172), (139, 168), (137, 110), (134, 46), (122, 46),
                   per=6)  # fmt: skip
    nut = line((121, 46), (135, 46))
    bridge = line((110, 188), (113, 180), (143, 180), (146, 188))
    tail = smooth((118, 202), (128, 200), (138, 202), (134, 222), (128, 230), (122, 222), (118, 202), per=6)
    pegbox = [line((122, 46), (120, 20)), line((134, 46), (136, 20))]
    pegs = [leaf((120, 28), (106, 26), (0, 0), 2.5), leaf((120, 38), (106, 40), (0, 0), 2.5),
            leaf((136, 26), (150, 24), (0, 0), 2.5), leaf((136, 36), (150, 38), (0, 0), 2.5)]  # fmt: skip
    t = np.linspace(0, 3.2 * np.pi, 60)
    scroll = np.column_stack(
        [128 + (8 - 2.2 * t / np.pi) * np.cos(t + np.pi), 14 + (8 - 2.2 * t / np.pi) * np.sin(t + np.pi)]
    )
    scroll = np.vstack([(120, 20), scroll])
    notes = [_chain(line((204, 58), (204, 30)), line((204, 30), (216, 34))), ring(200, 59, 4.5, 3.2, rot=-20),
             line((222, 92), (222, 66), (238, 62), (238, 86)), ring(218, 93, 4.5, 3.2, rot=-20),
             ring(234, 87, 4.5, 3.2, rot=-20), line((222, 72), (238, 68))]  # fmt: skip
    kept = [body, purfling, *fholes, *fdots, board, nut, bridge, tail, *pegbox, *pegs, scroll, *notes]
    strings = []
    for k in range(4):
        xt, xb, xn = 121 + 4.7 * k, 118 + 6.7 * k, 123.5 + 3 * k
        strings.append(line((xt, 206), (xb, 181), (xn, 46), (xn + (k - 1.5) * 0.6, 40)))
    return kept, strings


def _racket():
    court = line((6, 236), (250, 236))
    frame = ring(0, 0, 58, 46, points=48)
    inner = ring(0, 0, 51, 39, points=48)
    arms = [smooth((48, -24), (74, -12), (104, -7)), smooth((48, 24), (74, 12), (104, 7))]
    throat = arc(6, 0, 46, 40, 35, -35, points=10)
    handle = _chain(line((104, -7), (166, -8)), smooth((166, -8), (172, -10), (176, 0), (172, 10), (166, 8)),
                    line((166, 8), (104, 7)))  # fmt: skip
    grip = [line((118 + 12 * k, -7), (126 + 12 * k, 7)) for k in range(4)]
    racket = _place([frame, inner, *arms, throat, handle, *grip], (86, 94), angle=50)
    ball = [ring(200, 118, 22), arc(176, 118, 14, 20, -62, 62, points=16), arc(224, 118, 14, 20, 118, 242,
                                                                                 points=16)]  # fmt: skip
    shadow = smooth((184, 146), (200, 149), (218, 146))
    kept = [court, *racket, *ball, shadow]
    strings = []
    a, b = 51 - 2.5, 39 - 2.5
    for v in np.arange(-26, 27, 13.0):
        u = a * np.sqrt(max(0.0, 1 - (v / b) ** 2))
        strings.append(line((-u, v), (u, v)))
    for u in np.arange(-36, 37, 12.0):
        v = b * np.sqrt(max(0.0, 1 - (u / a) ** 2))
        strings.append(line((u, -v), (u, v)))
    return kept, _place(strings, (86, 94), angle=50)


def _butterfly_net():
    ground = smooth((6, 224), (80, 220), (160, 224), (250, 221))
    tufts = [_tuft(16, 223), _tuft(104, 222, 7), _tuft(150, 223)]
    flowers = []
    for x, y in ((186, 196), (214, 206), (238, 190)):
        flowers.append(line((x, y + 6), (x + 1, 223)))
        flowers.append(ring(x, y, 3, points=10))
        for a in range(0, 360, 60):
            c = np.array([x, y]) + 7 * np.array([np.cos(np.radians(a)), np.sin(np.radians(a))])
            flowers.append(ring(*c, 3.6, 2.4, rot=a, points=10))
    head = ring(62, 104, 15)
    hair = smooth((47, 102), (50, 88), (62, 84), (76, 90), (78, 100))
    eye = ring(68, 104, 1.4, points=8)
    smile = arc(66, 110, 5, 3, 20, 160, points=8)
    shirt = line((62, 119), (44, 164), (80, 164), (62, 119))
    arm_up = line((66, 128), (78, 126), (90, 117))
    arm_back = line((56, 130), (40, 144), (32, 136))
    legs = [line((54, 164), (44, 192), (30, 214), (22, 214)), line((70, 164), (82, 192), (86, 220), (96, 220))]
    handle = line((86, 122), (150, 62))
    hoop = ring(160, 52, 17, 11, rot=-40, points=32)
    bag = smooth((147, 63), (149, 86), (160, 104), (174, 100), (182, 72), (173, 41))
    net = [smooth((149, 78), (164, 70), (180, 60)), smooth((153, 94), (168, 88), (180, 80)),
           smooth((160, 58), (164, 80), (166, 103))]  # fmt: skip
    ponytail = [smooth((49, 96), (38, 98), (32, 110), (34, 122)), ring(46, 94, 3, points=10)]
    kept = [
        ground,
        *tufts,
        *flowers,
        head,
        hair,
        eye,
        smile,
        shirt,
        arm_up,
        arm_back,
        *legs,
        handle,
        hoop,
        bag,
        *net,
        *ponytail,
    ]
    wings = [
        smooth((0, -2), (-14, -22), (-30, -24), (-30, -8), (-18, 2), (0, 2), per=8),
        smooth((0, -2), (14, -22), (30, -24), (30, -8), (18, 2), (0, 2), per=8),
        smooth((0, 2), (-18, 6), (-22, 20), (-10, 22), (0, 8), per=8),
        smooth((0, 2), (18, 6), (22, 20), (10, 22), (0, 8), per=8),
    ]
    body = ring(0, 2, 3, 14, points=16)
    head_b = ring(0, -14, 3.2, points=10)
    antennae = [smooth((-1, -17), (-6, -26), (-12, -30)), smooth((1, -17), (6, -26), (12, -30))]
    spots = [ring(-19, -13, 4, 3.5, points=10), ring(19, -13, 4, 3.5, points=10), ring(-12, 14, 2.5, points=8),
             ring(12, 14, 2.5, points=8)]  # fmt: skip
    butterfly = _place([*wings, body, head_b, *antennae, *spots], (214, 40), angle=15)
    return kept, butterfly


def _batter():
    ground = smooth((6, 224), (90, 222), (170, 225), (250, 223))
    plate = line((82, 228), (96, 222), (116, 222), (126, 228), (104, 234), (82, 228))
    head = ring(150, 70, 16)
    helmet = _chain(arc(151, 68, 18, 17, 180, 360, points=16), line((169, 68), (133, 68)),
                    line((133, 68), (120, 72)))  # fmt: skip
    ear_flap = ring(156, 72, 5, points=12)
    eye = ring(140, 74, 1.6, points=8)
    torso = smooth((142, 88), (134, 104), (136, 128), (140, 150), (160, 150), (164, 126), (162, 100), (156, 88),
                   closed=True)  # fmt: skip
    arms = [line((142, 98), (156, 118), (174, 92)), line((158, 96), (186, 104), (176, 90))]
    legs = [line((144, 148), (122, 178), (114, 220)), line((158, 148), (176, 184), (186, 220))]
    shoes = [ring(108, 220, 9, 4.5), ring(192, 220, 9, 4.5)]
    ball = [ring(44, 96, 6), line((30, 90), (12, 90)), line((28, 97), (6, 97)), line((30, 104), (16, 104))]
    kept = [ground, plate, head, helmet, ear_flap, eye, torso, *arms, *legs, *shoes, *ball]
    spine = np.array([[0.0, 0.0], [88.0, 0.0]])
    s = np.linspace(0, 1, 60)
    width = np.where(s < 0.35, 2.6, 2.6 + (s - 0.35) / 0.65 * 4.6)
    sp = spine[0] + (spine[1] - spine[0]) * s[:, None]
    up, low = _sides(sp, width)
    bat = np.vstack([up, arc(88, 0, 3, 7.2, -90, 90, points=8)[1:-1], low[::-1], up[:1]])
    knob = ring(-3, 0, 4, points=12)
    return kept, _place([bat, knob], (172, 92), angle=-58)


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "tenth_01": ("dippen", "part", "it's supposed to be a zebra but it has no stripes", 1401, _zebra),
    "tenth_02": ("stylus", "part", "give the octopus its eight legs", 1501, _octopus),
    "tenth_03": ("dippen", "new object", "draw three little fish swimming inside the bowl", 1402, _fishbowl),
    "tenth_04": ("stylus", "new object", "she's listening to music - put a pair of headphones on her", 1502,
                 _headphones),
    "tenth_05": ("dippen", "part", "hedgehog needs its spikes", 1403, _hedgehog),
    "tenth_06": ("stylus", "part", "where's the top bun?", 1503, _burger),
    "tenth_07": ("dippen", "part", "lace up the sneaker and tie a bow", 1404, _sneaker),
    "tenth_08": ("stylus", "new object", "can it have a pair of chopsticks sticking out of the noodles?", 1504,
                 _noodles),
    "tenth_09": ("dippen", "part", "the violin has no strings. add the four strings", 1405, _violin),
    "tenth_10": ("stylus", "part", "the tennis racket is missing its strings", 1505, _racket),
    "tenth_11": ("dippen", "new object", "put a butterfly in the top right corner, just out of reach of her net",
                 1406, _butterfly_net),
    "tenth_12": ("stylus", "new object", "he's got nothing in his hands, give him a baseball bat", 1506, _batter),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_tenth_practice_cases.py",
        ("tenth held-out", "tenth held-out"),
        "practice_cases_tenth",
    )


if __name__ == "__main__":
    main()

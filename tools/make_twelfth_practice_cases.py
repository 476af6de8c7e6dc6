"""Write a twelfth held-out practice set of line drawings in two new hands (whiteboard marker, goose quill).

    python tools/make_twelfth_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_twelfth

Twelve drawings, six in each of two hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_style_practice_cases.py`` writes (whose drawing primitives, stroke-path helpers and
``write_set`` writer this script imports, with the eighth set's ``_slow`` wander, ``_hook`` and
``_chain``, and the eleventh set's ``_round_off`` smoothing and ``_tuft``), for
``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``whiteboard`` -- 3.5-unit red (#c0392b) lines from a whiteboard marker, drawn fast and sure: a
                    smooth line (only a slow wander of about half a unit), sharp corners overshot
                    by 1.5-3 units in a small rounded turn before the line heads off the other way,
                    a small hook where the pen leaves the board (the last 2.5-4 units turning 25-50
                    degrees to one side) and, a third of the time, a smaller one where it lands,
                    closed shapes running 1.5-4 units past their start before the hook, and the
                    marker running a little dry on long strokes: more than half of the strokes over
                    70 units of line are put down as two strokes that overlap by one unit where the
                    ink gave out and the pen was set down again (one SVG path cannot change its
                    opacity along its length, so the dry stretch is the join of the two);
* ``quill``      -- 0.9-unit sepia (#5b3a1a) hairlines from a goose-quill pen, delicate and
                    feathery: every line longer than about 14 units is put down as a run of short
                    strokes (some 10-30 units each, so a small contour takes 2-4 of them and a long
                    one more), each overlapping the last by 1.5-4 units and laid a little to one
                    side of it and a little askew (up to about three quarters of a unit), now and
                    then (one in five) a short stretch gone over a second time just beside the
                    first; closed shapes run a couple of units past their start; curves a bit shaky
                    (a fine tremor of a third of a unit over a slow wander of about half a unit);
                    shading put in with a few short hatching strokes or tiny dots.

Seven cases hold out a part of a drawn object (one of them a scene of two drawn things, the part
belonging to one of them; two ask for the part in a count); five hold out a whole new object the
prompt asks for (one standing on the drawing's ground next to something, one held by a figure, one
inside a drawn thing, one placed by "under", one in a count), drawn in the same hand where the
author would put it. The subjects are machines, the kitchen and the home, the street, the farm and
the garden, a dinosaur, the sea bed and a night walk. The case ids (``twelfth_01`` ...
``twelfth_12``) are opaque, so that a reader of an eval's listing does not learn the subjects from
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

from make_eighth_practice_cases import _chain, _hook, _slow  # noqa: E402
from make_eleventh_practice_cases import _round_off, _tuft  # noqa: E402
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
    "whiteboard": {"width": 3.5, "color": "#c0392b", "opacity": None, "step": 2.5},
    "quill": {"width": 0.9, "color": "#5b3a1a", "opacity": None, "step": 1.5},
}

HAND_WORDS = {
    "whiteboard": "whiteboard marker (3.5-unit #c0392b lines, fast confident strokes, smooth, corners overshot "
                  "a little, small hooks at stroke ends, long strokes broken where the marker runs dry into two "
                  "that overlap by a unit)",
    "quill": "goose-quill pen (0.9-unit #5b3a1a hairlines, delicate, each contour built from several short "
             "overlapping strokes, slightly shaky curves, a little hatching or tiny dots for shading)",
}  # fmt: skip

# ---------------------------------------------------------------- the two new hands


def _normals(q: np.ndarray) -> np.ndarray:
    d = np.gradient(q, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    return np.column_stack([-d[:, 1], d[:, 0]])


def _overshoot(p: np.ndarray, rng) -> np.ndarray:
    """A fast pen at a sharp corner: on past it by 1.5-3 units, then a small rounded turn back."""
    out = [p[0]]
    for i in range(1, len(p) - 1):
        d_in, d_out = _unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])
        short = min(np.linalg.norm(p[i] - p[i - 1]), np.linalg.norm(p[i + 1] - p[i]))
        if short > 5.0 and np.dot(d_in, d_out) < np.cos(np.radians(50)):
            ov = min(rng.uniform(1.5, 3.0), 0.3 * short)
            out += [p[i] + d_in * ov, p[i] + d_in * ov * 0.7 + d_out * ov * 0.6, p[i] + d_out * ov * 1.4]
        else:
            out.append(p[i])
    out.append(p[-1])
    return np.asarray(out)


def _whiteboard(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["whiteboard"]["step"]
    if len(p) < 2:
        return []
    closed = is_closed(p)
    q = _resample(_overshoot(p, rng), 1.0)
    q = _round_off(q, 0.8, closed) if len(q) > 8 else q
    total = _arclen(q)[-1]
    if closed and total > 12.0:  # a fast hand runs on past the start
        q = np.vstack([q, _span(q, 0.0, rng.uniform(1.5, 4.0))[1:]])
    q = q + _slow(q, rng, 0.55, (50.0, 120.0))
    if total > 6.0:
        scale = min(1.3, total / 10.0)
        q = _hook(q, rng, scale)
        if rng.random() < 0.33:  # a smaller tick where the pen lands
            q = _hook(q[::-1], rng, 0.6 * scale)[::-1]
    q = _resample(q, step)
    total = _arclen(q)[-1]
    if total > 70.0 and rng.random() < 0.6:  # runs dry: set down again, overlapping by a unit
        at = total * rng.uniform(0.35, 0.65)
        return [_span(q, 0.0, at + 0.5), _span(q, at - 0.5, total)]
    return [q]


def _quill(p: np.ndarray, rng) -> list[np.ndarray]:
    step = HANDS["quill"]["step"]
    q = _resample(p, 0.5)
    if len(q) < 2:
        return []
    total = _arclen(q)[-1]
    if total < 1.5:  # a dot
        return [q[[0, -1]] + rng.normal(0.0, 0.1, (2, 2))]
    closed = is_closed(p)
    if closed and total > 14.0:  # runs a couple of units past the start
        q = np.vstack([q, _span(q, 0.0, rng.uniform(1.5, 3.0))[1:]])
        total = _arclen(q)[-1]
    q = q + _slow(q, rng, 0.55, (25.0, 60.0)) + _slow(q, rng, 0.3, (5.0, 10.0))
    if total <= 14.0:
        spans = [(0.0, total)]
    else:
        n = max(2, int(np.ceil(total / rng.uniform(18.0, 26.0))))
        cuts = np.linspace(0.0, total, n + 1)
        cuts[1:-1] += rng.uniform(-0.2, 0.2, n - 1) * total / n
        spans = []
        for k in range(n):
            a = cuts[k] - (rng.uniform(1.5, 4.0) if k else 0.0)
            spans.append((max(0.0, a), cuts[k + 1]))
    out = []
    for a, b in spans:
        seg = _resample(_span(q, a, b), 1.0)
        if len(seg) < 2:
            continue
        t = np.linspace(-1.0, 1.0, len(seg))[:, None]
        side = rng.uniform(-0.45, 0.45) + rng.uniform(-0.3, 0.3) * t  # a little aside and askew
        seg = seg + _normals(seg) * side
        out.append(_resample(seg, step))
        length = b - a
        if length > 8.0 and rng.random() < 0.2:  # a stretch gone over again, just beside it
            s0 = rng.uniform(0.0, 0.4) * length
            again = _resample(_span(seg, s0, s0 + rng.uniform(0.4, 0.6) * length), 1.0)
            if len(again) > 2:
                again = again + _normals(again) * rng.choice([-1.0, 1.0]) * rng.uniform(0.6, 1.0)
                out.append(_resample(again, step))
    return out


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    p = np.asarray(stroke, dtype=float)
    if hand == "whiteboard":
        return _whiteboard(p, rng)
    return _quill(p, rng)


# ---------------------------------------------------------------- helpers for the drawings


def _speck(x, y) -> np.ndarray:
    """A tiny dot of a quill's stippling."""
    return line((x, y), (x + 0.5, y + 0.3))


def _stipple(cx, cy, rx, ry, n, seed) -> list[np.ndarray]:
    """``n`` tiny dots scattered over an ellipse, thicker near its middle (a fixed seed: the same dots)."""
    g = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        u, v = g.uniform(-1, 1, 2)
        if u * u + v * v < 1 and g.random() > 0.5 * (u * u + v * v):
            out.append(_speck(cx + u * rx, cy + v * ry))
    return out


def _hatch(a, b, n, length, angle) -> list[np.ndarray]:
    """``n`` short parallel hatching strokes spaced evenly from ``a`` to ``b``, each ``length`` long
    at ``angle`` degrees (y down)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))]) * length
    return [line(a + (b - a) * t, a + (b - a) * t + d) for t in np.linspace(0, 1, n)]


def _octagon(cx, cy, r) -> np.ndarray:
    a = np.radians(np.arange(22.5, 360 + 22.5 + 1, 45))
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


# ---------------------------------------------------------------- the twelve cases


def _robot():
    ground = line((24, 232), (232, 232))
    head = rect(96, 40, 160, 84)
    antenna = [line((128, 40), (128, 26)), ring(128, 21, 4.5, points=14)]
    eyes = [ring(113, 58, 7, points=18), ring(143, 58, 7, points=18)]
    mouth = [rect(112, 70, 144, 78), line((120, 70), (120, 78)), line((128, 70), (128, 78)), line((136, 70), (136, 78))]
    neck = [line((120, 84), (120, 92)), line((136, 84), (136, 92))]
    body = rect(84, 92, 172, 170)
    panel = [rect(102, 104, 154, 130), line((110, 117), (146, 117))]
    dials = [ring(114, 148, 6, points=16), ring(134, 148, 6, points=16), line((148, 142), (158, 142)),
             line((148, 150), (158, 150))]  # fmt: skip
    legs = [rect(100, 170, 118, 214), rect(138, 170, 156, 214)]
    feet = [line((92, 230), (92, 218), (100, 214), (118, 214), (124, 218), (124, 230), (92, 230)),
            line((132, 230), (132, 218), (138, 214), (156, 214), (164, 218), (164, 230), (132, 230))]  # fmt: skip
    kept = [ground, head, *antenna, *eyes, *mouth, *neck, body, *panel, *dials, *legs, *feet]
    left = line((84, 100), (54, 100), (54, 146), (66, 146), (66, 112), (84, 112))
    left_claw = [smooth((55, 146), (48, 156), (51, 166)), smooth((65, 146), (72, 156), (69, 166))]
    right = line((172, 112), (204, 112), (204, 64), (192, 64), (192, 100), (172, 100))
    right_claw = [smooth((193, 64), (186, 54), (189, 44)), smooth((203, 64), (210, 54), (207, 44))]
    return kept, [left, *left_claw, right, *right_claw]


def _kettle():
    counter = line((20, 188), (236, 188))
    rim = ring(128, 96, 27, 6, points=30)
    body = _chain(smooth((101, 96), (94, 124), (80, 160), (76, 186)), line((76, 186), (180, 186)),
                  smooth((180, 186), (176, 160), (162, 124), (155, 96)))  # fmt: skip
    band = smooth((82, 168), (128, 172), (174, 168))
    spout = [smooth((168, 150), (190, 136), (206, 116), (216, 100)), line((216, 100), (224, 98)),
             smooth((224, 98), (216, 120), (200, 146), (178, 170))]  # fmt: skip
    handle = [smooth((98, 108), (92, 74), (110, 50), (146, 50), (164, 74), (158, 108)),
              smooth((106, 104), (102, 78), (116, 60), (140, 60), (154, 78), (150, 104))]  # fmt: skip
    knob_grip = [line((118, 50), (118, 60)), line((138, 50), (138, 60))]
    kept = [counter, rim, body, band, *spout, *handle, *knob_grip]
    lid = np.vstack([arc(128, 97, 31, 17, 180, 360, points=26), line((159, 97), (97, 97))[1:]])
    knob = ring(128, 75, 7, 5, points=16)
    return kept, [lid, knob]


def _stegosaurus():
    ground = smooth((6, 214), (80, 212), (170, 215), (250, 213))
    back = smooth((18, 170), (50, 150), (84, 124), (118, 108), (150, 112), (178, 130), (198, 140))
    outline = _chain(back, smooth((198, 140), (214, 134), (232, 140), (236, 150), (226, 156), (206, 156), (194, 162)))
    belly = smooth((194, 162), (176, 172), (150, 178), (112, 180), (84, 176), (56, 170), (30, 174), (18, 170))
    eye = ring(222, 144, 1.8, points=8)
    mouth = line((224, 152), (234, 150))
    legs = [
        line((112, 180), (116, 206), (130, 206), (132, 180)),
        line((180, 166), (184, 204), (196, 204), (194, 160)),
        line((80, 175), (78, 210), (104, 210), (108, 178)),
        line((150, 178), (148, 210), (172, 210), (176, 170)),
    ]
    spikes = [line((26, 166), (10, 148), (34, 161)), line((38, 158), (30, 136), (46, 153))]
    kept = [ground, outline, belly, eye, mouth, *legs, *spikes]
    q = _resample(back, 1.0)
    s = _arclen(q)
    n = _normals(q)
    plates = []
    for at, h, w in ((50, 18, 8), (74, 26, 10), (100, 32, 12), (128, 32, 12), (154, 26, 10), (178, 18, 8)):
        i = int(np.searchsorted(s, at))
        t = _unit(q[min(i + 1, len(q) - 1)] - q[max(i - 1, 0)])
        up = n[i] if n[i][1] < 0 else -n[i]
        base = q[i]
        plates.append(line(base - t * w, base - t * w * 0.8 + up * h * 0.6, base + up * h + t * w * 0.15,
                           base + t * w * 0.9 + up * h * 0.5, base + t * w))  # fmt: skip
    return kept, plates


def _stop_sign():
    sidewalk = [line((6, 214), (250, 214)), line((6, 228), (250, 228))]
    joints = [line((60, 214), (56, 228)), line((130, 214), (126, 228)), line((200, 214), (196, 228))]
    sign = [_octagon(72, 72, 36), _octagon(72, 72, 30)]
    pole = [line((68, 108), (68, 214)), line((76, 108), (76, 214))]
    x, y = 47.0, 65.0
    letters = [
        smooth((x + 9, y + 2), (x + 5, y), (x + 1, y + 3), (x + 4, y + 7), (x + 9, y + 10), (x + 6, y + 14),
               (x, y + 12)),
        line((x + 12, y), (x + 22, y)), line((x + 17, y), (x + 17, y + 14)),
        ring(x + 30, y + 7, 4.5, 7, points=18),
        line((x + 39, y + 14), (x + 39, y)), smooth((x + 39, y), (x + 47, y + 2), (x + 47, y + 6), (x + 39, y + 8)),
    ]  # fmt: skip
    bin_ = [line((212, 214), (208, 160), (244, 160), (240, 214)), line((204, 160), (248, 160)),
            line((220, 170), (220, 204)), line((232, 170), (232, 204))]  # fmt: skip
    kept = [*sidewalk, *joints, *sign, *pole, *letters, *bin_]
    cx = 146.0
    hydrant = [
        rect(cx - 20, 206, cx + 20, 214),
        line((cx - 13, 206), (cx - 13, 152)),
        line((cx + 13, 206), (cx + 13, 152)),
        rect(cx - 17, 144, cx + 17, 152),
        arc(cx, 144, 14, 13, 180, 360, points=18),
        rect(cx - 4, 125, cx + 4, 131),
        rect(cx - 23, 162, cx - 13, 176),
        rect(cx + 13, 162, cx + 23, 176),
        ring(cx, 174, 6, points=14),
    ]
    return kept, hydrant


def _log_end(x, y, r) -> list[np.ndarray]:
    """A log seen end on: a slightly bumpy bark ring, a growth ring and the heart."""
    t = np.linspace(0, 2 * np.pi, 33)
    rr = r * (1 + 0.05 * np.sin(5 * t + x))
    bark = np.column_stack([x + rr * np.cos(t), y + rr * np.sin(t)])
    return [bark, ring(x, y, r * 0.5, points=14), line((x - 0.5, y), (x + 0.5, y + 0.5))]


def _wheelbarrow():
    ground = smooth((6, 214), (90, 212), (170, 215), (250, 213))
    tufts = [_tuft(30, 214, 9), _tuft(236, 213, 8)]
    tray = line((48, 128), (190, 128), (172, 170), (86, 170), (48, 128))
    rim = line((54, 136), (182, 136))
    wheel = [ring(204, 192, 21, points=36), ring(204, 192, 4, points=12)]
    handles = [line((8, 134), (64, 146)), line((12, 146), (72, 156))]
    bar = line((140, 170), (200, 190))
    leg = line((96, 170), (90, 212), (100, 212))
    kept = [ground, *tufts, tray, rim, *wheel, *handles, bar, leg]
    logs = []
    for x, y in ((80, 114), (108, 114), (136, 114), (164, 114), (94, 89), (122, 89), (150, 89), (122, 64)):
        logs += _log_end(x, y, 14)
    return kept, logs


def _shelves():
    top = rect(24, 110, 232, 120)
    bottom = rect(24, 200, 232, 210)
    brackets = [line((46, 120), (46, 146), (72, 120)), line((210, 120), (210, 146), (184, 120)),
                line((46, 210), (46, 236), (72, 210)), line((210, 210), (210, 236), (184, 210))]  # fmt: skip
    books = [rect(36, 150, 52, 200), rect(52, 158, 66, 200), line((66, 200), (84, 162), (96, 168), (80, 200)),
             line((40, 162), (48, 162)), line((40, 188), (48, 188)), line((55, 168), (63, 168))]  # fmt: skip
    pot = [line((164, 200), (158, 176), (194, 176), (188, 200)), rect(155, 170, 197, 176)]
    plant = [leaf((176, 170), (156, 142), (-4, 0), 6), leaf((176, 170), (178, 136), (0, 0), 6),
             leaf((176, 170), (198, 146), (4, 0), 6)]  # fmt: skip
    frame = [rect(100, 150, 138, 200), rect(106, 156, 132, 194), smooth((110, 188), (116, 174), (122, 182),
                                                                         (128, 168))]  # fmt: skip
    kept = [top, bottom, *brackets, *books, *pot, *plant, *frame]
    jars = []
    for cx in (68.0, 128.0, 188.0):
        jars += [
            smooth((cx - 14, 76), (cx - 17, 86), (cx - 17, 104), (cx - 13, 110), (cx + 13, 110), (cx + 17, 104),
                   (cx + 17, 86), (cx + 14, 76), per=6),
            rect(cx - 15, 66, cx + 15, 76),
            rect(cx - 9, 88, cx + 9, 100),
        ]  # fmt: skip
    return kept, jars


def _rooster():
    ground = smooth((20, 206), (90, 204), (170, 207), (236, 205))
    head = ring(92, 70, 14, points=30)
    beak = line((79, 66), (66, 72), (80, 77))
    eye = ring(90, 66, 1.6, points=8)
    wattle = smooth((82, 80), (78, 92), (84, 98), (90, 90), (88, 82), per=6)
    neck = [smooth((82, 82), (80, 98), (84, 114)), smooth((105, 76), (110, 92), (126, 112), (140, 118))]
    body = smooth((84, 114), (82, 136), (96, 158), (128, 168), (158, 158), (172, 134), (164, 120), (140, 118))
    wing = smooth((108, 128), (130, 122), (152, 132), (142, 148), (118, 146), (108, 128), per=8)
    wing_hatch = _hatch((118, 138), (142, 140), 6, 6, 60)
    tail = [smooth((162, 122), (172, 90), (196, 72), (216, 84), (212, 112)),
            smooth((168, 130), (192, 104), (218, 104), (226, 128), (216, 150)),
            smooth((158, 118), (164, 86), (180, 62), (198, 56)),
            smooth((168, 142), (194, 134), (210, 150), (206, 168))]  # fmt: skip
    legs = [line((116, 166), (112, 200)), line((136, 166), (140, 200))]
    toes = [line((112, 200), (100, 204)), line((112, 200), (120, 205)), line((112, 200), (110, 206)),
            line((140, 200), (130, 205)), line((140, 200), (152, 204)), line((140, 200), (142, 206))]  # fmt: skip
    kept = [ground, head, beak, eye, wattle, *neck, body, wing, *wing_hatch, *tail, *legs, *toes]
    comb = smooth((82, 62), (80, 52), (86, 48), (90, 55), (92, 44), (99, 42), (101, 52), (106, 46), (112, 50),
                  (110, 58), (104, 62), per=6)  # fmt: skip
    return kept, [comb]


def _strawberry():
    outline = smooth((128, 74), (152, 64), (180, 70), (194, 94), (190, 132), (172, 170), (148, 200), (128, 212),
                     (108, 200), (84, 170), (66, 132), (62, 94), (76, 70), (104, 64), closed=True, per=10)  # fmt: skip
    calyx = [leaf((128, 74), (92, 70), (0, 6), 6), leaf((128, 74), (108, 90), (-2, 2), 5),
             leaf((128, 74), (150, 90), (2, 2), 5), leaf((128, 74), (164, 70), (0, 6), 6),
             leaf((128, 74), (128, 58), (0, 0), 4)]  # fmt: skip
    stem = smooth((128, 60), (130, 46), (138, 36))
    q = _resample(outline, 1.0)
    total = _arclen(q)[-1]
    c = np.array([128.0, 130.0])
    shade = [
        c + (_span(q, total * 0.22, total * 0.44) - c) * 0.93,
        c + (_span(q, total * 0.27, total * 0.41) - c) * 0.87,
    ]
    kept = [outline, *calyx, stem, *shade]
    seeds = []
    for row, y in enumerate(range(98, 200, 16)):
        half = {98: 46, 114: 46, 130: 42, 146: 36, 162: 28, 178: 18, 194: 6}[y]
        xs = np.arange(-half, half + 1, 18) + (9 if row % 2 else 0)
        for x in xs:
            if abs(x) <= half:
                seeds.append(ring(128 + x, y, 1.3, 2.2, points=10, rot=x * 0.4))
    return kept, seeds


def _horse_trough():
    ground = smooth((6, 216), (80, 214), (160, 217), (250, 215))
    body = smooth((62, 122), (100, 116), (134, 116), (152, 128), (156, 146), (146, 160), (120, 164), (86, 164),
                  (62, 158), (52, 140), closed=True, per=8)  # fmt: skip
    crest = smooth((132, 117), (150, 94), (166, 70))
    neck = [crest, smooth((154, 134), (168, 112), (184, 94))]
    head = smooth((166, 70), (178, 62), (190, 72), (204, 90), (210, 102), (204, 110), (190, 108), (184, 94))
    ear = line((170, 66), (171, 52), (179, 63))
    eye = ring(182, 78, 1.5, points=8)
    nostril = ring(204, 103, 1.3, points=6)
    mouth = line((207, 108), (199, 107))
    legs = []
    for x, top, bend in ((58, 156, -3), (76, 163, -3), (128, 163, 1), (142, 158, 2)):
        legs.append(_chain(smooth((x, top), (x + bend, 186), (x + 1, 206)), line((x + 1, 206), (x, 212), (x + 10, 212),
                                                                                   (x + 9, 206)),
                           smooth((x + 9, 206), (x + 8 + bend, 186), (x + 9, top + 1))))  # fmt: skip
    tail = [smooth((54, 128), (42, 140), (36, 164), (38, 186)), smooth((54, 132), (46, 150), (44, 176), (48, 190)),
            smooth((53, 130), (38, 150), (30, 174))]  # fmt: skip
    shade = _hatch((92, 158), (124, 160), 7, 5, 110)
    trough = [line((190, 170), (250, 170), (246, 194), (194, 194), (190, 170)), line((200, 194), (200, 215)),
              line((240, 194), (240, 215)), smooth((196, 176), (208, 174), (222, 177), (234, 174), (246, 176)),
              line((194, 184), (246, 184))]  # fmt: skip
    kept = [ground, body, *neck, head, ear, eye, nostril, mouth, *legs, *tail, *shade, *trough]
    q = _resample(crest, 1.0)
    s = _arclen(q)

    def crest_at(f):
        i = min(int(np.searchsorted(s, f * s[-1])), len(q) - 1)
        d = _unit(q[min(i + 2, len(q) - 1)] - q[max(i - 2, 0)])
        return q[i], d, np.array([d[1], -d[0]])  # the point, along the neck, away from it (up and back)

    through = [crest_at(0.0)[0]]
    strands = []
    for k, f in enumerate((0.1, 0.28, 0.46, 0.64, 0.82)):
        p, d, out = crest_at(f)
        tip = p + _unit(-d * 0.5 + out) * (15, 18, 16, 17, 13)[k] + (0, 3)
        root, _, out_r = crest_at(f + 0.09)
        through += [tip, root + out_r * 2.5]
        p2, _, _ = crest_at(f + 0.04)
        strands.append(smooth(p2, p2 + (tip - p2) * 0.5 + d * 1.5, p2 + (tip - p2) * 0.8, per=6))
    through.append(crest_at(0.99)[0])
    mane = [smooth(*through, per=6), *strands]
    forelock = [smooth((170, 66), (176, 70), (179, 80)), smooth((173, 64), (181, 67), (186, 75))]
    return kept, [*mane, *forelock]


def _submarine():
    seabed = smooth((6, 228), (70, 224), (140, 229), (200, 225), (250, 228))
    weed = [smooth((22, 228), (18, 208), (26, 190), (20, 172)), smooth((32, 228), (36, 210), (30, 196)),
            smooth((224, 226), (230, 206), (222, 188), (228, 170)), smooth((236, 227), (232, 212), (238, 200))]  # fmt: skip
    hull = smooth((44, 136), (60, 114), (100, 110), (170, 110), (210, 118), (224, 136), (210, 154), (170, 162),
                  (100, 162), (60, 158), closed=True, per=10)  # fmt: skip
    tower = line((108, 111), (114, 86), (158, 86), (164, 111))
    scope = line((146, 86), (146, 62), (160, 62))
    prop = [line((44, 136), (32, 136)), ring(28, 126, 4, 9, points=14), ring(28, 146, 4, 9, points=14)]
    shade = _hatch((92, 154), (178, 154), 14, 6, 115)
    bubbles = [ring(x, y, r, points=10) for x, y, r in ((24, 108, 3), (30, 92, 2.2), (22, 78, 3.4), (28, 60, 2))]
    fish = [smooth((196, 56), (208, 48), (222, 54), (208, 62), (196, 56), per=6), line((196, 56), (188, 50), (188, 62),
                                                                                      (196, 56))]  # fmt: skip
    dots = _stipple(120, 238, 80, 8, 40, 11)
    kept = [seabed, *weed, hull, tower, scope, *prop, *shade, *bubbles, *fish, *dots]
    portholes = []
    for x in (96.0, 132.0, 168.0):
        portholes += [ring(x, 132, 9, points=22), ring(x, 132, 5.5, points=16)]
    return kept, portholes


def _lantern_walk():
    ground = smooth((6, 220), (80, 218), (160, 221), (250, 219))
    tufts = [_tuft(40, 220, 7), _tuft(196, 220, 7), _tuft(232, 219, 6)]
    moon = np.vstack([arc(210, 44, 18, 18, 60, 300, points=24), arc(220, 44, 14, 16, 250, 110, points=20)[1:]])
    stars = []
    for x, y in ((40, 30), (90, 20), (150, 40), (176, 90), (30, 100)):
        stars += [line((x - 3, y), (x + 3, y)), line((x, y - 3), (x, y + 3))]
    head = ring(100, 66, 12, points=28)
    hat = [line((82, 58), (118, 56)), line((88, 57), (90, 42), (110, 41), (112, 56))]
    coat = line((90, 80), (110, 80), (122, 172), (78, 172), (90, 80))
    buttons = [ring(101, 104, 1.2, points=6), ring(102, 124, 1.2, points=6), ring(103, 144, 1.2, points=6)]
    legs = [line((90, 172), (88, 214), (78, 216)), line((110, 172), (114, 214), (124, 216))]
    arm_l = [smooth((89, 86), (76, 116), (72, 140)), ring(72, 143, 3, points=10)]
    arm_r = [smooth((110, 86), (124, 104), (140, 116)), ring(143, 118, 3, points=10)]
    shade = _hatch((112, 150), (116, 168), 5, 6, 160)
    kept = [ground, *tufts, moon, *stars, head, *hat, coat, *buttons, *legs, *arm_l, *arm_r, *shade]
    lantern = [
        arc(143, 132, 7, 12, 180, 360, points=16),
        line((135, 132), (151, 132), (148, 138), (138, 138), (135, 132)),
        rect(137, 138, 149, 162),
        line((143, 138), (143, 146)),
        leaf((143, 158), (143, 146), (0, 0), 2.5),
        line((134, 162), (152, 162), (150, 167), (136, 167), (134, 162)),
    ]
    glow = [line((128, 150), (124, 150)), line((158, 150), (162, 150)), line((130, 140), (126, 137)),
            line((156, 140), (160, 137))]  # fmt: skip
    return kept, [*lantern, *glow]


def _visible(p: np.ndarray, hidden) -> list[np.ndarray]:
    """The runs of a path that are not behind something (``hidden(x, y)``)."""
    out, cur = [], []
    for pt in p:
        if hidden(*pt):
            if len(cur) > 1:
                out.append(np.asarray(cur))
            cur = []
        else:
            cur.append(pt)
    if len(cur) > 1:
        out.append(np.asarray(cur))
    return out


def _armchair():
    floor = [line((6, 176), (40, 176)), line((216, 176), (250, 176))]
    back = smooth((66, 136), (62, 92), (78, 68), (128, 60), (178, 68), (194, 92), (190, 136))
    arms = [
        smooth((66, 136), (50, 126), (42, 134), (46, 150), (56, 156), (58, 190)),
        smooth((190, 136), (206, 126), (214, 134), (210, 150), (200, 156), (198, 190)),
    ]
    seat = [smooth((58, 158), (90, 148), (128, 146), (166, 148), (198, 158)),
            smooth((58, 172), (128, 168), (198, 172)), line((58, 190), (198, 190))]  # fmt: skip
    cushion = smooth((76, 130), (82, 102), (128, 94), (174, 102), (180, 130))
    legs = [line((64, 190), (62, 206)), line((192, 190), (194, 206)), line((96, 190), (95, 200)),
            line((160, 190), (161, 200))]  # fmt: skip
    shade = _hatch((62, 176), (84, 176), 6, 10, 100) + _hatch((176, 176), (194, 176), 5, 10, 80)
    frame = [rect(112, 14, 144, 40), rect(116, 18, 140, 36)]
    kept = [*floor, back, *arms, *seat, cushion, *legs, *shade, *frame]
    cx, cy, rx, ry = 128.0, 214.0, 106.0, 30.0

    def behind_chair(x, y):
        return 54 < x < 202 and y < 198

    rug = _visible(ring(cx, cy, rx, ry, points=120), behind_chair)
    rug += _visible(ring(cx, cy, rx - 11, ry - 7, points=110), behind_chair)
    fringe = []
    for a in np.radians(np.linspace(160, 200, 7)):
        p = np.array([cx + rx * np.cos(a), cy + ry * np.sin(a)])
        fringe.append(line(p, p + (-7, 0)))
    for a in np.radians(np.linspace(-20, 20, 7)):
        p = np.array([cx + rx * np.cos(a), cy + ry * np.sin(a)])
        fringe.append(line(p, p + (7, 0)))
    return kept, [*rug, *fringe]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "twelfth_01": ("whiteboard", "part", "my robot has no arms lol. can you give him two?", 1801, _robot),
    "twelfth_02": ("quill", "part", "rooster's missing the comb on his head", 1901, _rooster),
    "twelfth_03": ("whiteboard", "new object", "add a fire hydrant on the sidewalk next to the stop sign", 1802,
                   _stop_sign),
    "twelfth_04": ("quill", "part", "could you draw the seeds on my strawberry?", 1902, _strawberry),
    "twelfth_05": ("whiteboard", "part", "the kettle needs its lid", 1803, _kettle),
    "twelfth_06": ("quill", "new object", "it's pitch dark out - give him a lantern to carry", 1903, _lantern_walk),
    "twelfth_07": ("whiteboard", "part", "what's a stegosaurus without the plates along its back?", 1804,
                   _stegosaurus),
    "twelfth_08": ("quill", "part", "the horse by the water trough needs a mane", 1904, _horse_trough),
    "twelfth_09": ("whiteboard", "new object", "fill the wheelbarrow up with logs (firewood)", 1805, _wheelbarrow),
    "twelfth_10": ("quill", "new object", "can you put a rug under the armchair?", 1905, _armchair),
    "twelfth_11": ("whiteboard", "new object", "top shelf is empty, put 3 jars on it", 1806, _shelves),
    "twelfth_12": ("quill", "part", "draw the submarine's portholes, all three of them", 1906, _submarine),
}  # fmt: skip


def main() -> None:
    write_set_from_argv(
        CASES,
        HANDS,
        HAND_WORDS,
        render,
        "make_twelfth_practice_cases.py",
        ("twelfth held-out", "twelfth held-out"),
        "practice_cases_twelfth",
    )


if __name__ == "__main__":
    main()

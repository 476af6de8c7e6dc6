"""Write a held-out practice set of line drawings in three hands (marker, pencil, ballpoint).

    python tools/make_style_practice_cases.py [OUT_DIR]   # default: tools/practice_cases_styles

Twelve drawings, four in each of three hands, written as bench case folders (``partial.svg``,
``heldout.svg``, ``full.svg``, ``meta.json``) in the same format as
``tools/make_practice_cases.py`` writes, for ``autosketch eval OUT_DIR --no-case-guides``.

The hands:

* ``marker``    -- 6-unit black round-capped lines, steady (a slow, slight drift), rounded shapes, few strokes;
* ``pencil``    -- 1.5-unit dark grey (#444) lines with a small random wobble every couple of units,
                   stroke ends that run on past where they should stop, little spurs at sharp corners,
                   and closed shapes whose end runs on past their start;
* ``ballpoint`` -- 2.5-unit blue (#1a3a8a) lines at opacity 0.85, some strokes gone over twice with the
                   second pass slightly off the first, and open gaps where strokes should meet
                   (stroke ends stop short, closed shapes are left open).

Eight cases hold out a part of a drawn object; four hold out a whole new object the prompt asks
for, drawn in the same hand where the author would put it. The drawings were authored for this
held-out set by a helper who did not read the project's guide or shape-drawing code (src/), so
they carry the author's own idea of each part, not the program's. Deterministic: a fixed seed
per case; full.svg is exactly the partial strokes followed by the held-out strokes.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
LICENSE = "CC0-1.0 (authored for this project)"

HANDS = {
    "marker": {"width": 6.0, "color": "#000", "opacity": None, "step": 4.0},
    "pencil": {"width": 1.5, "color": "#444", "opacity": None, "step": 2.5},
    "ballpoint": {"width": 2.5, "color": "#1a3a8a", "opacity": 0.85, "step": 3.0},
}

# ---------------------------------------------------------------- drawing primitives (intent)


def line(*points) -> np.ndarray:
    return np.asarray(points, dtype=float)


def ring(cx, cy, rx, ry=None, points=48, start=0.0, rot=0.0, turn=360.0) -> np.ndarray:
    """An ellipse (or part of one) starting at angle ``start`` (degrees, y down), rotated by ``rot``."""
    ry = rx if ry is None else ry
    t = np.radians(np.linspace(start, start + turn, points + 1))
    x, y = rx * np.cos(t), ry * np.sin(t)
    c, s = np.cos(np.radians(rot)), np.sin(np.radians(rot))
    return np.column_stack([cx + c * x - s * y, cy + s * x + c * y])


def arc(cx, cy, rx, ry, a0, a1, points=24) -> np.ndarray:
    return ring(cx, cy, rx, ry, points=points, start=a0, turn=a1 - a0)


def smooth(*points, closed=False, per=10) -> np.ndarray:
    """A Catmull-Rom curve through the points (a hand's curve through where it means to go)."""
    p = np.asarray(points, dtype=float)
    p = np.vstack([p[-1], p, p[0], p[1]]) if closed else np.vstack([2 * p[0] - p[1], p, 2 * p[-1] - p[-2]])
    out = []
    for i in range(1, len(p) - 2):
        p0, p1, p2, p3 = p[i - 1], p[i], p[i + 1], p[i + 2]
        for t in np.linspace(0, 1, per, endpoint=False):
            out.append(0.5 * ((2 * p1) + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t**2
                              + (-p0 + 3 * p1 - 3 * p2 + p3) * t**3))  # fmt: skip
    out.append(p[-2])
    return np.asarray(out)


def dot(cx, cy, r, turns=2.0) -> np.ndarray:
    """A marker spot: a tight spiral inward, which a thick marker fills in."""
    t = np.linspace(0, 2 * np.pi * turns, int(24 * turns) + 1)
    rr = r * (1 - t / t[-1]) + 1.0
    return np.column_stack([cx + rr * np.cos(t), cy + rr * np.sin(t)])


def twice(points: np.ndarray) -> dict:
    """A stroke the ballpoint hand goes over a second time."""
    return {"pts": points, "twice": True}


# ---------------------------------------------------------------- the hands


def _resample(p: np.ndarray, step: float) -> np.ndarray:
    """Points every ~step units along each segment, keeping the drawn corners."""
    out = [p[0]]
    for a, b in zip(p[:-1], p[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        out.extend(a + (b - a) * t for t in np.linspace(0, 1, n + 1)[1:])
    return np.asarray(out)


def _arclen(p: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))])


def _span(p: np.ndarray, s0: float, s1: float) -> np.ndarray:
    """The part of a (densely sampled) path between arc lengths s0 and s1."""
    s = _arclen(p)
    keep = (s > s0) & (s < s1)
    a = np.array([np.interp(s0, s, p[:, 0]), np.interp(s0, s, p[:, 1])])
    b = np.array([np.interp(s1, s, p[:, 0]), np.interp(s1, s, p[:, 1])])
    return np.vstack([a, p[keep], b])


def _normals(p: np.ndarray) -> np.ndarray:
    d = np.gradient(p, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    return np.column_stack([-d[:, 1], d[:, 0]])


def _drift(n: int, rng, amp: float, every: int) -> np.ndarray:
    """A slow random drift: offsets chosen every `every` points and eased between."""
    k = max(2, n // every + 2)
    knots = rng.uniform(-amp, amp, (k, 2))
    t = np.linspace(0, k - 1, n)
    return np.column_stack([np.interp(t, np.arange(k), knots[:, 0]), np.interp(t, np.arange(k), knots[:, 1])])


def _unit(v):
    return v / max(np.linalg.norm(v), 1e-9)


def _corner_spurs(p: np.ndarray, rng) -> np.ndarray:
    """Pencil: at a sharp corner the line runs a little past it before turning back."""
    out = [p[0]]
    for i in range(1, len(p) - 1):
        d_in, d_out = _unit(p[i] - p[i - 1]), _unit(p[i + 1] - p[i])
        if np.dot(d_in, d_out) < np.cos(np.radians(55)):
            out.append(p[i] + d_in * rng.uniform(2.0, 4.5))
            out.append(p[i] + d_out * 0.3)
        else:
            out.append(p[i])
    out.append(p[-1])
    return np.asarray(out)


def render(stroke, hand: str, rng) -> list[np.ndarray]:
    """One intended stroke -> the polyline(s) this hand puts on paper."""
    twice_ = isinstance(stroke, dict) and stroke.get("twice", False)
    p = np.asarray(stroke["pts"] if isinstance(stroke, dict) else stroke, dtype=float)
    closed = np.linalg.norm(p[0] - p[-1]) < 1.0
    step = HANDS[hand]["step"]
    if hand == "marker":
        q = _resample(p, step)
        return [q + _drift(len(q), rng, 0.6, 6)]
    if hand == "pencil":
        if not closed:
            p = _corner_spurs(p, rng)
        q = _resample(p, step)
        if closed:  # the end runs on past the start
            more = _span(q, 0.0, rng.uniform(6.0, 13.0))[1:]
            q = np.vstack([q, more + _normals(more) * 0.8])
        else:  # both ends run on a little
            a = q[0] + _unit(q[0] - q[1]) * rng.uniform(2.0, 5.0)
            b = q[-1] + _unit(q[-1] - q[-2]) * rng.uniform(2.0, 5.0)
            q = _resample(np.vstack([a, q, b]), step)
        return [q + _drift(len(q), rng, 0.5, 8) + rng.uniform(-0.55, 0.55, q.shape)]
    # ballpoint
    q = _resample(p, 1.0)
    total = _arclen(q)[-1]
    if closed:  # left open: the pen lifts before it gets back to the start
        q = _span(q, rng.uniform(0.0, 2.0), total - rng.uniform(5.0, 10.0))
    else:  # stops short of where it meets the next stroke
        q = _span(q, rng.uniform(1.5, 4.0), total - rng.uniform(1.5, 4.0))
    out = [q]
    if twice_:
        s = _arclen(q)[-1]
        second = _span(q, s * rng.uniform(0.0, 0.15), s * rng.uniform(0.8, 1.0))
        off = _drift(len(second), rng, 1.0, 25)[:, 0:1] + rng.choice([-1.6, 1.6])
        out.append(second + _normals(second) * off)
    drawn = []
    for o in out:
        o = _resample(o, step)
        drawn.append(o + _drift(len(o), rng, 0.5, 10) + rng.uniform(-0.35, 0.35, o.shape))
    return drawn


# ---------------------------------------------------------------- the twelve cases


def _flower():
    center = ring(128, 86, 17)
    stem = smooth((128, 104), (131, 150), (126, 196), (124, 238))
    leaf = smooth((130, 186), (150, 166), (176, 160), (160, 182), (130, 186), per=8)
    ground = smooth((70, 238), (128, 236), (190, 239))
    petals = [ring(128 + 38 * np.cos(np.radians(a)), 86 + 38 * np.sin(np.radians(a)), 21, 11, rot=a, start=180)
              for a in (0, 60, 120, 180, 240, 300)]  # fmt: skip
    return [center, stem, leaf, ground], petals


def _ladybug():
    body = ring(128, 142, 68, 62, start=-90)
    head = arc(128, 82, 30, 24, 195, 345)
    split = line((128, 80), (128, 204))
    antennae = [smooth((118, 60), (108, 42), (96, 36)), smooth((138, 60), (148, 42), (160, 36))]
    legs = [line((64, 120), (46, 110)), line((61, 146), (40, 148)), line((70, 176), (52, 192)),
            line((192, 120), (210, 110)), line((195, 146), (216, 148)), line((186, 176), (204, 192))]  # fmt: skip
    spots = [dot(x, y, r) for x, y, r in
             ((100, 112, 9), (88, 150, 8), (108, 180, 9), (156, 112, 9), (168, 150, 8), (148, 180, 9))]  # fmt: skip
    return [body, head, split, *antennae, *legs], spots


def _teapot():
    body = smooth((120, 100), (168, 112), (182, 150), (164, 192), (120, 200), (76, 192), (58, 150),
                  (72, 112), closed=True)  # fmt: skip
    lid = np.vstack([line((88, 104)), arc(120, 104, 32, 20, 180, 360), line((152, 104), (88, 104))])
    knob = ring(120, 78, 6)
    handle = smooth((64, 124), (38, 122), (30, 152), (48, 176), (66, 178))
    base = line((88, 204), (152, 204))
    spout = smooth((180, 138), (200, 132), (214, 116), (224, 96), (235, 99), (229, 120), (214, 148),
                   (196, 166), (174, 180))  # fmt: skip
    return [body, lid, knob, handle, base], [spout]


def _house_tree():
    walls = line((40, 132), (40, 220), (150, 220), (150, 132))
    roof = line((28, 134), (95, 72), (162, 134), (28, 134))
    door = line((80, 220), (80, 178), (106, 178), (106, 220))
    window = [line((118, 150), (138, 150), (138, 170), (118, 170), (118, 150)), line((128, 150), (128, 170))]
    ground = line((10, 221), (246, 221))
    trunk = [line((188, 220), (190, 164)), line((207, 220), (205, 164))]
    t = np.linspace(0, 2 * np.pi, 90)
    r = 37 + 5 * np.abs(np.sin(3.5 * t))
    crown = np.column_stack([198 + r * np.cos(t + np.pi / 2), 126 + 0.95 * r * np.sin(t + np.pi / 2)])
    return [walls, roof, door, *window, ground], [*trunk, crown]


def _bicycle():
    rear = ring(62, 172, 40)
    rear_hub = ring(62, 172, 4, points=12)
    frame = [line((62, 172), (122, 174)), line((62, 172), (106, 114)), line((106, 114), (122, 174)),
             line((106, 114), (174, 112)), line((174, 112), (122, 174)), line((170, 98), (192, 172))]  # fmt: skip
    bars = smooth((170, 98), (166, 90), (176, 84), (188, 88))
    seat = [line((104, 114), (102, 102)), line((90, 100), (114, 100))]
    crank = [ring(122, 174, 7, points=16), line((122, 174), (130, 190)), line((124, 192), (138, 190))]
    front = ring(192, 172, 40)
    front_hub = ring(192, 172, 4, points=12)
    return [rear, rear_hub, *frame, bars, *seat, *crank], [front, front_hub]


def _face():
    head = ring(128, 134, 70, 88, start=-100)
    ears = [arc(58, 134, 10, 18, 90, 270), arc(198, 134, 10, 18, -90, 90)]
    hair = [smooth((66, 96), (80, 62), (112, 46), (146, 48), (176, 62), (192, 94)),
            smooth((84, 70), (100, 82), (124, 76), (142, 84), (160, 74), (178, 82))]  # fmt: skip
    brows = [arc(100, 110, 17, 8, 205, 335), arc(156, 110, 17, 8, 205, 335)]
    nose = line((128, 124), (120, 154), (133, 156))
    mouth = arc(128, 172, 26, 12, 20, 160)
    eyes = [ring(100, 118, 13, 7), ring(100, 118, 3, points=10), ring(156, 118, 13, 7), ring(156, 118, 3, points=10)]
    return [head, *ears, *hair, *brows, nose, mouth], eyes


def _giraffe():
    body = smooth((82, 124), (150, 112), (174, 126), (172, 152), (160, 162), (90, 164), (72, 150), (74, 132),
                  closed=True)  # fmt: skip
    neck = [line((152, 114), (186, 44)), line((172, 128), (204, 54))]
    head = ring(200, 44, 18, 9, rot=20)
    horns = [line((190, 34), (188, 22)), line((198, 34), (198, 22))]
    eye = ring(202, 40, 1.5, points=8)
    tail = line((74, 136), (60, 172))
    tuft = line((58, 170), (56, 180), (64, 176))
    spots = [ring(110, 138, 8, 6), ring(138, 134, 9, 6), ring(96, 152, 6, 4), ring(156, 146, 6, 5), ring(184, 90, 4, 6)]
    legs = [line((92, 163), (90, 236), (97, 236), (99, 164)), line((108, 164), (110, 236), (117, 236), (115, 164)),
            line((148, 162), (146, 236), (153, 236), (155, 162)), line((162, 160), (166, 236), (173, 236), (169, 158))]  # fmt: skip
    return [body, *neck, head, *horns, eye, tail, tuft, *spots], legs


def _boat_bird():
    hull = line((60, 170), (196, 170), (174, 194), (82, 194), (60, 170))
    mast = line((128, 170), (128, 66))
    sail = line((133, 74), (186, 160), (133, 160))
    flag = line((128, 66), (142, 72), (128, 78))
    x = np.linspace(10, 246, 80)
    water = [np.column_stack([x, y + 3 * np.sin(x / 9 + ph)]) for y, ph in ((192, 0.0), (210, 1.7), (228, 3.1))]
    bird = np.vstack(
        [smooth((74, 48), (84, 38), (96, 40), (102, 50)), smooth((102, 50), (110, 40), (122, 38), (132, 46))[1:]]
    )
    return [hull, mast, sail, flag, *water], [bird]


def _fish():
    top = twice(smooth((70, 128), (110, 92), (160, 88), (204, 124)))
    bottom = smooth((204, 126), (160, 166), (110, 164), (70, 128))
    eye = ring(178, 114, 5, points=16)
    gill = arc(150, 128, 12, 26, -70, 70)
    fin = smooth((112, 94), (124, 72), (150, 80), (150, 90))
    mouth = line((204, 124), (194, 130))
    tail = twice(line((72, 128), (34, 94), (48, 128), (34, 162), (72, 128)))
    return [top, bottom, eye, gill, fin, mouth], [tail]


def _rocket():
    sides = [twice(line((108, 92), (108, 190))), line((148, 92), (148, 190))]
    nose = twice(smooth((108, 92), (114, 62), (128, 36), (142, 62), (148, 92)))
    seam = line((108, 92), (148, 92))
    bottom = line((108, 190), (148, 190))
    window = twice(ring(128, 120, 12))
    flame = line((114, 196), (119, 216), (126, 206), (131, 222), (137, 206), (142, 196))
    fins = [
        twice(line((108, 148), (80, 186), (82, 206), (108, 188))),
        line((148, 148), (176, 186), (174, 206), (148, 188)),
    ]
    return [*sides, nose, seam, bottom, window, flame], fins


def _person_dog():
    head = twice(ring(76, 70, 18))
    body = line((76, 88), (76, 160))
    arms = [line((76, 106), (54, 140)), line((76, 106), (104, 136))]
    legs = [line((76, 160), (60, 224)), line((76, 160), (94, 224))]
    ground = line((14, 226), (242, 226))
    dog_body = twice(ring(178, 186, 34, 14))
    dog_head = ring(218, 164, 14, 11, rot=10, start=-110)
    ear = line((212, 155), (206, 172))
    nose = ring(231, 167, 2, points=8)
    dog_legs = [line((154, 196), (152, 224)), line((166, 198), (166, 224)), line((192, 198), (192, 224)),
                line((204, 196), (206, 224))]  # fmt: skip
    tail = smooth((145, 182), (134, 170), (132, 158))
    return [head, body, *arms, *legs, ground], [dog_body, dog_head, ear, nose, *dog_legs, tail]


def _tree_sun():
    tiers = [twice(line((100, 60), (70, 110), (130, 110), (100, 60))),
             line((100, 92), (60, 150), (140, 150), (100, 92)),
             twice(line((100, 128), (50, 192), (150, 192), (100, 128)))]  # fmt: skip
    trunk = line((92, 192), (92, 222), (108, 222), (108, 192))
    ground = line((14, 223), (242, 223))
    grass = [line((170, 223), (174, 212)), line((178, 223), (178, 210)), line((186, 223), (182, 213)),
             line((26, 223), (30, 213)), line((34, 223), (34, 211))]  # fmt: skip
    sun = twice(ring(200, 54, 20))
    rays = [line((200 + 26 * np.cos(a), 54 + 26 * np.sin(a)), (200 + 38 * np.cos(a), 54 + 38 * np.sin(a)))
            for a in np.radians(np.arange(0, 360, 45) + 10)]  # fmt: skip
    return [*tiers, trunk, ground, *grass], [sun, *rays]


# name: (hand, kind, prompt, seed, drawing)
CASES = {
    "marker_flower_petals": ("marker", "part", "give the flower petals", 101, _flower),
    "marker_ladybug_spots": ("marker", "part", "give the ladybug spots", 102, _ladybug),
    "marker_teapot_spout": ("marker", "part", "add a spout to the teapot", 103, _teapot),
    "marker_house_tree": ("marker", "new object", "add a tree next to the house", 104, _house_tree),
    "pencil_bicycle_front_wheel": ("pencil", "part", "add the missing front wheel", 201, _bicycle),
    "pencil_face_eyes": ("pencil", "part", "give the face two eyes", 202, _face),
    "pencil_giraffe_legs": ("pencil", "part", "give the giraffe four legs", 203, _giraffe),
    "pencil_boat_bird": ("pencil", "new object", "add a bird above the boat", 204, _boat_bird),
    "ballpoint_fish_tail": ("ballpoint", "part", "add a tail fin to the fish", 301, _fish),
    "ballpoint_rocket_fins": ("ballpoint", "part", "add fins to the rocket", 302, _rocket),
    "ballpoint_person_dog": ("ballpoint", "new object", "add a dog next to the person", 303, _person_dog),
    "ballpoint_tree_sun": ("ballpoint", "new object", "add the sun in the sky", 304, _tree_sun),
}

HAND_WORDS = {
    "marker": "marker (6-unit black lines, steady, rounded shapes, few strokes)",
    "pencil": "pencil (1.5-unit #444 lines, small wobble, ends and corners overshot, closed shapes run past their start)",
    "ballpoint": "ballpoint sketch (2.5-unit #1a3a8a lines at opacity 0.85, some strokes drawn twice slightly offset, "
                 "gaps at joins)",
}  # fmt: skip


def polyline(points: np.ndarray, hand: str, hands: dict | None = None) -> str:
    """One drawn stroke as an SVG polyline in ``hand`` (of ``hands``, this script's by default)."""
    h = (hands or HANDS)[hand]
    xy = " ".join(f"{x:.2f},{y:.2f}" for x, y in points)
    opacity = f' stroke-opacity="{h["opacity"]}"' if h["opacity"] is not None else ""
    return (f'<polyline fill="none" stroke="{h["color"]}" stroke-width="{h["width"]}"{opacity} '
            f'stroke-linecap="round" stroke-linejoin="round" points="{xy}"/>')  # fmt: skip


def svg(lines: list[str]) -> str:
    return f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 256 256">{"".join(lines)}</svg>\n'


def rect(x0, y0, x1, y1) -> np.ndarray:
    """A closed rectangle's outline, corner to corner."""
    return line((x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0))


def leaf(base, tip, bend, width) -> np.ndarray:
    """A closed lens-shaped leaf from ``base`` to ``tip``, its spine bowed by ``bend``."""
    base, tip = np.asarray(base, float), np.asarray(tip, float)
    mid = (base + tip) / 2 + np.asarray(bend, float)
    spine = smooth(base, mid, tip, per=14)
    d = np.gradient(spine, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    n = np.column_stack([-d[:, 1], d[:, 0]])
    t = np.linspace(0, 1, len(spine))[:, None]
    w = width * np.sin(np.pi * t) ** 0.8
    upper, lower = spine + n * w, spine - n * w
    return np.vstack([upper, lower[::-1][1:]])


def is_closed(p: np.ndarray) -> bool:
    """Whether a stroke (P, 2) ends where it began (within a unit)."""
    return bool(np.linalg.norm(p[0] - p[-1]) < 1.0)


def write_set_from_argv(cases: dict, hands: dict, hand_words: dict, draw, script: str, names: tuple[str, str],
                        default: str) -> None:  # fmt: skip
    """``write_set`` into the folder the command line names, else ``tools/<default>``."""
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / default
    write_set(out, cases, hands, hand_words, draw, script, names)


def write_set(out: Path, cases: dict, hands: dict, hand_words: dict, draw, script: str, names: tuple[str, str]) -> None:
    """Write each case of ``cases`` (name: (hand, kind, prompt, seed, drawing)) as a bench case
    folder under ``out``, its strokes put on paper by ``draw(stroke, hand, rng)`` in ``hands``;
    ``script`` and the set's ``names`` (in its source and in its note) go into each meta.json."""
    for name, (hand, kind, prompt, seed, drawing) in cases.items():
        partial, heldout = drawing()
        rng = np.random.default_rng(seed)  # the same hand-shake on every run
        kept = [polyline(p, hand, hands) for s in partial for p in draw(s, hand, rng)]
        held = [polyline(p, hand, hands) for s in heldout for p in draw(s, hand, rng)]
        folder = out / name
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "partial.svg").write_text(svg(kept))
        (folder / "heldout.svg").write_text(svg(held))
        (folder / "full.svg").write_text(svg(kept + held))
        what = ("the part the prompt asks for" if kind == "part"
                else "the whole new object the prompt asks for, drawn where the author would put it")  # fmt: skip
        meta = {
            "id": name,
            "source": f"authored for the {names[0]} practice set (tools/{script})",
            "prompt": prompt,
            "viewBox": [0, 0, 256, 256],
            "stroke_width": hands[hand]["width"],
            "n_kept": len(kept),
            "n_heldout": len(held),
            "hand": hand,
            "kind": kind,
            "license": LICENSE,
            "note": (
                f"Authored for the {names[1]} practice set, in the {hand_words[hand]} hand. "
                f"The held-out strokes are {what}, drawn in the same hand before any guide was run on it. "
                "The author did not read the project's guide or shape-drawing code (src/), so the drawing is an "
                "independent idea of how a person draws this."
            ),  # fmt: skip
        }
        (folder / "meta.json").write_text(json.dumps(meta, indent=1) + "\n")
        print(f"{folder}: [{hand}] {prompt} ({len(kept)} kept, {len(held)} held out)")


def main() -> None:
    write_set_from_argv(CASES, HANDS, HAND_WORDS, render, "make_style_practice_cases.py",
                        ("held-out style", "held-out"), "practice_cases_styles")  # fmt: skip


if __name__ == "__main__":
    main()

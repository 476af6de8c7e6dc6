"""Write the hand-authored line-art practice cases of docs/benchmarks.md (issue 29).

    python tools/make_practice_cases.py [OUT_DIR]     # default: tools/practice_cases

Ten drawings authored here, in one hand's line (3-unit round-capped polylines on a
256-unit canvas, a slight wobble), that no library of the project holds: each case is a
bench case folder (``partial.svg``, ``heldout.svg``, ``full.svg``, ``meta.json``) for
``autosketch eval OUT_DIR --no-case-guides``. The held-out strokes are the part the prompt
asks for, drawn as this hand draws it before the guide was run on it. They were written by
the engineer who wrote the shape drawer, so they share its idea of a wheel or a handle: a
practice set, not an acceptance set.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
WIDTH = 3.0
# The hand's wobble: each point moved up to this many units (a steady pen, not a ruler).
WOBBLE = 0.8


def ring(cx: float, cy: float, rx: float, ry: float | None = None, points: int = 40) -> np.ndarray:
    t = np.linspace(0.0, 2 * np.pi, points + 1)
    return np.column_stack([cx + rx * np.cos(t), cy + (ry if ry is not None else rx) * np.sin(t)])


def arc(cx: float, cy: float, r: float, start: float, stop: float, points: int = 16) -> np.ndarray:
    t = np.linspace(np.radians(start), np.radians(stop), points + 1)
    return np.column_stack([cx + r * np.cos(t), cy + r * np.sin(t)])


def line(*points) -> np.ndarray:
    return np.asarray(points, dtype=float)


# name: (prompt, partial strokes, held-out strokes)
CASES = {
    "bus": (
        "add the wheels of the bus",
        [
            line((30, 170), (30, 90), (220, 90), (226, 110), (226, 170), (200, 170)),
            line((170, 170), (90, 170)),
            line((60, 170), (30, 170)),
            *[line((x, 102), (x + 26, 102), (x + 26, 128), (x, 128), (x, 102)) for x in (44, 84, 124, 164)],
        ],
        [ring(75, 172, 14), ring(185, 172, 14)],
    ),
    "mug": (
        "add a handle to the mug",
        [line((80, 90), (84, 190), (160, 190), (164, 90)), line((80, 90), (164, 90))],
        [np.concatenate([line((163, 110)), arc(166, 138, 26, -80, 80), line((162, 166))])],
    ),
    "dog": (
        "give the dog four legs",
        [
            line((60, 110), (190, 110), (196, 150), (56, 150), (60, 110)),
            ring(200, 90, 22),
            line((186, 72), (180, 52), (194, 68)),
            line((210, 70), (220, 52), (218, 74)),
            line((58, 118), (36, 96)),
        ],
        [
            line((72, 150), (70, 200)),
            line((96, 150), (98, 200)),
            line((160, 150), (158, 200)),
            line((184, 150), (186, 200)),
        ],
    ),
    "stick_figure": (
        "give the man two arms",
        [ring(128, 60, 20), line((128, 80), (128, 160)), line((128, 160), (104, 220)), line((128, 160), (152, 220))],
        [line((128, 100), (90, 130)), line((128, 100), (166, 130))],
    ),
    "snowman_hat": (
        "give the snowman a hat",
        [ring(128, 110, 28), ring(128, 185, 45)],
        [line((92, 84), (164, 84)), line((106, 84), (106, 44), (150, 44), (150, 84))],
    ),
    "face_mouth": (
        "give the face a smiling mouth",
        [ring(128, 128, 80, 95), ring(98, 105, 8), ring(158, 105, 8)],
        [arc(128, 130, 42, 25, 155)],
    ),
    "clock": (
        "add the hands of the clock",
        [
            ring(128, 128, 85),
            *[
                line((128 + 72 * np.cos(a), 128 + 72 * np.sin(a)), (128 + 82 * np.cos(a), 128 + 82 * np.sin(a)))
                for a in np.radians(np.arange(0, 360, 30))
            ],
        ],
        [line((128, 128), (128, 68)), line((128, 128), (168, 128))],
    ),
    "tree_crown": (
        "add a leafy crown to the tree",
        [
            line((118, 236), (120, 150), (100, 126)),
            line((138, 236), (136, 150), (158, 124)),
            line((120, 150), (128, 140), (136, 150)),
        ],
        [
            np.concatenate(
                [
                    arc(128 + 62 * np.cos(a), 96 + 48 * np.sin(a), 26, np.degrees(a) - 70, np.degrees(a) + 70, 6)
                    for a in np.radians(np.arange(90, 450, 45))
                ]
            )
        ],
    ),
    "cat_tail": (
        "give the cat a tail",
        [
            ring(80, 90, 28),
            line((60, 70), (62, 48), (76, 62)),
            line((88, 62), (100, 46), (102, 70)),
            line((84, 118), (200, 118), (204, 170), (80, 170), (84, 118)),
            line((96, 170), (96, 200)),
            line((186, 170), (186, 200)),
        ],
        [np.concatenate([line((204, 130)), arc(222, 110, 22, 100, -60, 12)])],
    ),
    "house_roof": (
        "add a roof to the house",
        [
            line((60, 120), (60, 220), (196, 220), (196, 120), (60, 120)),
            line((112, 220), (112, 170), (144, 170), (144, 220)),
        ],
        [line((46, 122), (128, 56), (210, 122))],
    ),
}


def polyline(points: np.ndarray, rng: np.random.Generator) -> str:
    wobbled = points + rng.uniform(-WOBBLE, WOBBLE, points.shape)
    xy = " ".join(f"{x:.2f},{y:.2f}" for x, y in wobbled)
    return (f'<polyline fill="none" stroke="#000" stroke-width="{WIDTH}" stroke-linecap="round" '
            f'stroke-linejoin="round" points="{xy}"/>')  # fmt: skip


def svg(strokes: list[np.ndarray], rng: np.random.Generator) -> str:
    body = "".join(polyline(s, rng) for s in strokes)
    return f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 256 256">{body}</svg>\n'


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "practice_cases"
    for name, (prompt, partial, heldout) in CASES.items():
        folder = out / name
        folder.mkdir(parents=True, exist_ok=True)
        rng = np.random.default_rng(sum(map(ord, name)))  # the same wobble on every run
        (folder / "partial.svg").write_text(svg(partial, rng))
        (folder / "heldout.svg").write_text(svg(heldout, rng))
        (folder / "full.svg").write_text(svg(partial + heldout, np.random.default_rng(sum(map(ord, name)))))
        meta = {"id": name, "source": "authored for the practice set (tools/make_practice_cases.py)",
                "prompt": prompt, "viewBox": [0, 0, 256, 256], "stroke_width": WIDTH,
                "n_kept": len(partial), "n_heldout": len(heldout)}  # fmt: skip
        (folder / "meta.json").write_text(json.dumps(meta, indent=1) + "\n")
        print(f"{folder}: {prompt}")


if __name__ == "__main__":
    main()

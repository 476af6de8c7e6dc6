"""Score an offline guide's image alone (no stage 1 or 2) against held-out strokes.

Usage:
    python tools/doodle_guide_eval.py bench CASES_DIR       # every case of a bench folder
    python tools/doodle_guide_eval.py parts [CASES_JSON]    # hand-prompted leave-one-out cases
    python tools/doodle_guide_eval.py loo [--count 60] [--seed 0]   # "finish drawing the X"
    options: --guide doodle|clipart, --sheet PNG (partial black, held-out green, new ink red),
             --full (score the whole completion, stages 1 and 2, default preset, not the guide alone),
             --no-plan (the guide alone, given no plan: every new stroke of the fit is drawn)

The guide's new ink is its image's ink off the input's (dilated by ``INPUT_MARGIN_PX``).
Leave-one-out cases take one drawing of the bundled Quick, Draw! set out of the guide's
library; its first ``PARTIAL_SHARE`` of strokes (drawing order, as the bench's cases)
are the partial, the rest the held-out strokes. ``parts`` reads [category, index,
prompt] triples whose prompts name the held-out parts, written by looking at each
split (``doodle_part_cases.json``: 25 cases, none of the bench's categories); a fourth
item, the indices of the strokes held out, replaces the drawing-order split
(``doodle_scenario_cases.json``: a bicycle's front wheel, a face's mouth or right eye taken
out, prompted as a new user would). Scores are
the bench's: F1 at 1 % and 3 % of the canvas diagonal and the symmetric chamfer (mean
nearest distance both ways, a fraction of the diagonal); a guide that refuses the prompt
is counted apart and left out of the means. With ``--full`` each case is completed by the
pipeline with that guide (the drawing still left out of its library) and scored as
``autosketch eval`` scores a run (the SVG text read back; F1 at 3 % and at the strict 1 %).
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np
from scipy.ndimage import binary_dilation
from scipy.spatial import cKDTree

from autosketch.errors import NothingToDrawError
from autosketch.guide.base import GuideRequest
from autosketch.guide.config import ClipartGuideConfig, DoodleGuideConfig
from autosketch.guide.doodles import load_library
from autosketch.guide.plan import make_plan
from autosketch.raster.canvas import CanvasTransform
from autosketch.raster.preview import render_sketch
from autosketch.sketch import Sketch, Stroke, ViewBox
from autosketch.svg.parse import read_svg

HERE = Path(__file__).resolve().parent
SIZE = 256  # the default preset's canvas
INK_THRESHOLD = 0.25  # the pipeline's input-mask threshold
INPUT_MARGIN_PX = 2  # the guide redraws the input a pixel or two wider
PARTIAL_SHARE = 0.6  # as the bench's Quick, Draw! cases: the first 60 % of strokes
LINE_WIDTH = 3.0  # the bench's Quick, Draw! line width (user units, 256-unit grid)
VIEWBOX = ViewBox(-8.0, -8.0, 272.0, 272.0)  # the bench's Quick, Draw! viewBox


def sketch_of(strokes) -> Sketch:
    return Sketch(VIEWBOX, tuple(Stroke.from_polyline(s, width=LINE_WIDTH) for s in strokes if len(s) >= 2))


def bench_cases(folder: Path) -> Iterator[tuple]:
    for case in sorted(folder.iterdir()):
        if (case / "meta.json").is_file():
            prompt = json.loads((case / "meta.json").read_text())["prompt"]
            yield case.name, read_svg(case / "partial.svg"), read_svg(case / "heldout.svg"), prompt, None


def split(library, name: str, index: int, prompt: str, held: list[int] | None = None) -> tuple | None:
    """The drawing's first ``PARTIAL_SHARE`` of strokes as the partial, or all but ``held``."""
    strokes = library[name][index].strokes
    keep = max(1, round(PARTIAL_SHARE * len(strokes)))
    taken = set(range(keep, len(strokes))) if held is None else set(held)
    partial = sketch_of([s for k, s in enumerate(strokes) if k not in taken])
    heldout = sketch_of([s for k, s in enumerate(strokes) if k in taken])
    if not partial.strokes or not heldout.strokes:
        return None
    return f"{name}#{index}", partial, heldout, prompt, (name, index)


def part_cases(library, path: Path) -> Iterator[tuple]:
    for name, index, prompt, *held in json.loads(path.read_text()):
        case = split(library, name, index, prompt, *held)
        if case is not None:
            yield case


def loo_cases(library, count: int, seed: int) -> Iterator[tuple]:
    rng = np.random.default_rng(seed)
    for name in rng.choice(sorted(library), size=count, replace=False):
        index = int(rng.integers(len(library[name])))
        case = split(library, str(name), index, f"finish drawing the {name}")
        if case is not None:
            yield case


def points(sketch: Sketch, canvas: CanvasTransform) -> np.ndarray:
    return np.concatenate([canvas.to_pixels(s.resample(1.0 / canvas.scale)) for s in sketch.strokes])


def score(guide, partial: Sketch, heldout: Sketch, prompt: str, planned: bool = True) -> tuple[dict, np.ndarray]:
    """The guide's new ink against the held-out strokes, and a picture of both; the guide is
    given the prompt's plan (``guide.plan.make_plan``) as the pipeline gives it, unless not
    ``planned``."""
    canvas = CanvasTransform.fit(partial.viewbox, SIZE)
    render = render_sketch(partial, SIZE)
    mask = (1.0 - render.mean(axis=-1)) > INK_THRESHOLD
    picture = (render * 255).astype(np.uint8)
    try:
        plan = make_plan(prompt, mask) if planned else None
        result = guide.generate(GuideRequest(prompt, render, mask, plan=plan))
    except NothingToDrawError:
        return {"mode": "refused", "category": "-", "f1_3": 0.0, "f1_1": 0.0, "chamfer": float("nan")}, picture
    ink = (1.0 - result.image.mean(axis=-1)) > INK_THRESHOLD
    ys, xs = np.nonzero(ink & ~binary_dilation(mask, iterations=INPUT_MARGIN_PX))
    new = np.column_stack([xs, ys]) + 0.5
    held = points(heldout, canvas)
    inside = np.all((held >= 0) & (held < (picture.shape[1], picture.shape[0])), axis=1)
    picture[held[inside, 1].astype(int), held[inside, 0].astype(int)] = (0, 170, 0)
    picture[ys, xs] = (230, 0, 0)
    row = {"mode": result.details.get("mode", "-"), "category": result.details.get("category", "-")}
    if not len(new):
        return {**row, "f1_3": 0.0, "f1_1": 0.0, "chamfer": float("nan")}, picture
    diagonal = float(np.hypot(*mask.shape))
    to_held, to_new = cKDTree(held).query(new)[0], cKDTree(new).query(held)[0]
    for key, tolerance in (("f1_3", 0.03), ("f1_1", 0.01)):
        precision, recall = np.mean(to_held <= tolerance * diagonal), np.mean(to_new <= tolerance * diagonal)
        row[key] = 0.0 if precision + recall == 0 else float(2 * precision * recall / (precision + recall))
    row["chamfer"] = float((to_held.mean() + to_new.mean()) / 2 / diagonal)
    return row, picture


def score_full(pipeline, partial: Sketch, heldout: Sketch, prompt: str) -> tuple[dict, np.ndarray]:
    """The whole completion (``pipeline``, its guide as set) against the held-out strokes."""
    from autosketch.eval.scoring import score_svg_text
    from autosketch.svg.write import svg_text

    canvas = CanvasTransform.fit(partial.viewbox, SIZE)
    try:
        result = pipeline(partial, prompt)
    except NothingToDrawError:
        return {"mode": "refused", "category": "-", "f1_3": 0.0, "f1_1": 0.0, "chamfer": float("nan")}, np.zeros(
            (SIZE, SIZE, 3), np.uint8
        )
    scores = score_svg_text(partial, heldout, svg_text(result.sketch))
    guide = result.report.as_dict().get("guide", {})
    render = render_sketch(partial, SIZE)
    picture = (render * 255).astype(np.uint8)
    held = points(heldout, canvas)
    inside = np.all((held >= 0) & (held < SIZE), axis=1)
    picture[held[inside, 1].astype(int), held[inside, 0].astype(int)] = (0, 170, 0)
    mask = (1.0 - render.mean(axis=-1)) > INK_THRESHOLD
    done = (1.0 - render_sketch(result.sketch, SIZE).mean(axis=-1)) > INK_THRESHOLD
    picture[done & ~binary_dilation(mask, iterations=INPUT_MARGIN_PX)] = (230, 0, 0)
    row = {"mode": str(guide.get("mode", "-")), "category": str(guide.get("category", "-"))}
    return {**row, "f1_3": scores["f1"], "f1_1": scores["f1_strict"], "chamfer": scores["chamfer"]}, picture


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("which", choices=("bench", "parts", "loo"))
    parser.add_argument("source", nargs="?", help="bench: the cases folder; parts: the cases file")
    parser.add_argument("--count", type=int, default=60, help="loo: categories drawn")
    parser.add_argument("--seed", type=int, default=0, help="loo: which categories and drawings")
    parser.add_argument("--guide", choices=("doodle", "clipart"), default="doodle")
    parser.add_argument("--sheet", type=Path, help="write a picture of every case here")
    parser.add_argument("--full", action="store_true", help="score the whole completion, not the guide alone")
    parser.add_argument("--no-plan", action="store_true", help="guide alone: give the guide no plan")
    args = parser.parse_args()

    bundled = load_library()
    doodle = DoodleGuideConfig(use_cache=False).build()
    guide = doodle if args.guide == "doodle" else ClipartGuideConfig().build()
    if args.full:
        from autosketch.critic.registry import choose_critic
        from autosketch.pipeline import SketchPipeline

        # This guide, whose library leaves each case's drawing out; the default preset and critic.
        pipeline = SketchPipeline(guide, critic=choose_critic("analytic").critic)
    if args.which == "bench":
        if args.source is None:
            parser.error("bench needs the cases folder")
        cases = bench_cases(Path(args.source))
    elif args.which == "parts":
        cases = part_cases(bundled, Path(args.source or HERE / "doodle_part_cases.json"))
    else:
        cases = loo_cases(bundled, args.count, args.seed)

    rows, pictures = [], []
    for case_id, partial, heldout, prompt, left_out in cases:
        if left_out is not None:  # the drawing is no longer in the library
            name, index = left_out
            doodle.library = {**bundled, name: bundled[name][:index] + bundled[name][index + 1 :]}
            doodle._packs.pop(name, None)
        if args.full:
            row, picture = score_full(pipeline, partial, heldout, prompt)
        else:
            row, picture = score(guide, partial, heldout, prompt, planned=not args.no_plan)
        if left_out is not None:
            doodle.library = bundled
            doodle._packs.pop(left_out[0], None)
        rows.append(row)
        pictures.append((case_id, row, picture))
        print(
            f"{case_id:26s} {row['category'][:14]:14s} {row['mode'][:22]:22s} "
            f"F1@3 {row['f1_3']:.3f} F1@1 {row['f1_1']:.3f} chamfer {row['chamfer']:.3f}",
            flush=True,
        )
    chamfers = np.array([r["chamfer"] for r in rows])
    kept = chamfers[~np.isnan(chamfers)]
    print(
        f"MEAN of {len(rows)} ({int(np.isnan(chamfers).sum())} refused or empty): "
        f"F1@3 {np.mean([r['f1_3'] for r in rows]):.3f} F1@1 {np.mean([r['f1_1'] for r in rows]):.3f} "
        f"chamfer {kept.mean() if len(kept) else float('nan'):.4f}"
    )
    if args.sheet is not None:
        write_sheet(pictures, args.sheet)


def write_sheet(pictures, path: Path, columns: int = 8) -> None:
    from PIL import Image, ImageDraw

    rows = (len(pictures) + columns - 1) // columns
    sheet = Image.new("RGB", (columns * SIZE, rows * SIZE), "white")
    for k, (case_id, row, picture) in enumerate(pictures):
        tile = Image.fromarray(picture)
        ImageDraw.Draw(tile).text((2, 2), f"{case_id} {row['category']} {row['chamfer']:.3f}", fill=(0, 0, 200))
        sheet.paste(tile, ((k % columns) * SIZE, (k // columns) * SIZE))
    sheet.save(path)


if __name__ == "__main__":
    main()

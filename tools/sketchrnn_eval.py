"""Check the sketchrnn guide on held-out Quick, Draw! partials: "finish the <category>".

Usage:
    python tools/sketchrnn_eval.py [--decoders DIR] [--per-category 8] [--full] [--no-stage2]
                                   [--sheet PNG] [--samples 16] [--temperature 0.25]

Cases: for every decoder in DIR (default ``../shared/data/sketchrnn``), the first
``--per-category`` drawings of its category in the bundled Quick, Draw! set (drawings with
at least two strokes); the partial is a drawing's first 60 % of strokes (drawing order,
as the bench's Quick, Draw! cases: ``doodle_guide_eval.split``), drawn in the bench's
line, the held-out strokes the rest. The sketchrnn guide never reads the doodle library,
so these drawings are held out from it; the decoders were trained by Magenta on the full
Quick, Draw! data set, which may hold them (there is no other source of these categories
on this machine: the shared subset is the bundled library).

Scores are the bench's: the symmetric chamfer (a fraction of the canvas diagonal) and F1
at 3 % and at 1 % of it. Without ``--full`` the guide's new ink alone is scored (its image
off the input's ink, as ``doodle_guide_eval`` does); with it each case is completed by
``autosketch.complete(PARTIAL.svg, "finish the <category>", guide="sketchrnn")`` (the
default preset; ``--no-stage2``: no stage-2 rounds) and the output's text is checked to
hold every input element byte for byte; a run that fails is counted apart (its error
printed), not scored. The sheet shows each case's partial (black) with
its held-out strokes (green), the guide and the result.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.ndimage import binary_dilation
from scipy.spatial import cKDTree

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from doodle_guide_eval import INK_THRESHOLD, INPUT_MARGIN_PX, SIZE, points, split  # noqa: E402

from autosketch.data.sketchrnn import cached_decoders  # noqa: E402
from autosketch.guide.base import GuideRequest  # noqa: E402
from autosketch.guide.config import SketchRNNGuideConfig  # noqa: E402
from autosketch.guide.doodles import load_library  # noqa: E402
from autosketch.guide.plan import make_plan  # noqa: E402
from autosketch.raster.canvas import CanvasTransform  # noqa: E402
from autosketch.raster.preview import render_sketch  # noqa: E402
from autosketch.svg.write import svg_text  # noqa: E402

SHARED = HERE.parents[1] / "shared" / "data" / "sketchrnn"
# The elements of a partial's SVG text, each checked to be in the output byte for byte.
ELEMENT = re.compile(r"<(?:path|polyline|line|circle|ellipse|rect|polygon)\b[^>]*>")


def f1_chamfer(new: np.ndarray, held: np.ndarray, diagonal: float) -> dict:
    if not len(new):
        return {"f1_3": 0.0, "f1_1": 0.0, "chamfer": float("nan")}
    to_held, to_new = cKDTree(held).query(new)[0], cKDTree(new).query(held)[0]
    row = {}
    for key, tolerance in (("f1_3", 0.03), ("f1_1", 0.01)):
        precision, recall = np.mean(to_held <= tolerance * diagonal), np.mean(to_new <= tolerance * diagonal)
        row[key] = 0.0 if precision + recall == 0 else float(2 * precision * recall / (precision + recall))
    row["chamfer"] = float((to_held.mean() + to_new.mean()) / 2 / diagonal)
    return row


def guide_only(guide, partial, heldout, prompt: str):
    """The guide's new ink against the held-out strokes; (row, guide image)."""
    canvas = CanvasTransform.fit(partial.viewbox, SIZE)
    render = render_sketch(partial, SIZE)
    mask = (1.0 - render.mean(axis=-1)) > INK_THRESHOLD
    width = float(np.median([s.width for s in partial.strokes])) * canvas.scale
    request = GuideRequest(prompt, render, mask, plan=make_plan(prompt, mask), sketch=partial, line_width_px=width)
    result = guide.generate(request)
    ink = (1.0 - result.image.mean(axis=-1)) > INK_THRESHOLD
    ys, xs = np.nonzero(ink & ~binary_dilation(mask, iterations=INPUT_MARGIN_PX))
    row = f1_chamfer(np.column_stack([xs, ys]) + 0.5, points(heldout, canvas), float(np.hypot(*mask.shape)))
    row["span"] = result.details.get("partial_span")
    return row, result.image


def full_run(folder: Path, partial, heldout, prompt: str, stage2: bool, samples: int, temperature: float):
    """The whole completion from the partial's SVG file; (row, guide image, result render)."""
    import autosketch
    from autosketch.eval.scoring import score_svg_text

    with tempfile.TemporaryDirectory() as scratch:
        source = Path(scratch) / "partial.svg"
        source.write_text(svg_text(partial))
        text = source.read_text()
        options = {} if stage2 else {"style_rounds": 0}
        done = autosketch.complete(
            source, prompt, guide="sketchrnn", folder=folder, samples=samples, temperature=temperature, **options
        )
        output = done.svg_text()
    scores = score_svg_text(partial, heldout, output)
    elements = ELEMENT.findall(text)
    row = {
        "f1_3": scores["f1"],
        "f1_1": scores["f1_strict"],
        "chamfer": scores["chamfer"],
        "byte_exact": bool(elements) and all(e in output for e in elements),
        "span": done.report.guide.get("partial_span"),
    }
    return row, done.guide_image, render_sketch(done.sketch, SIZE)


def tile(partial, heldout, picture: np.ndarray | None) -> np.ndarray:
    """The partial in black with the held-out strokes in green, or ``picture`` (H, W, 3) in [0, 1]."""
    if picture is not None:
        return (np.clip(picture[:SIZE, :SIZE], 0, 1) * 255).astype(np.uint8)
    canvas = CanvasTransform.fit(partial.viewbox, SIZE)
    image = (render_sketch(partial, SIZE) * 255).astype(np.uint8)
    held = points(heldout, canvas)
    inside = np.all((held >= 0) & (held < SIZE), axis=1)
    image[held[inside, 1].astype(int), held[inside, 0].astype(int)] = (0, 170, 0)
    return image


def write_sheet(rows: list, path: Path, per_row: int = 4, cell: int = SIZE // 2) -> None:
    """Cases ``per_row`` to a row, each its tiles side by side (``cell`` px each), labelled."""
    from PIL import Image, ImageDraw

    tiles = len(rows[0][1])
    lines = (len(rows) + per_row - 1) // per_row
    sheet = Image.new("RGB", (per_row * tiles * cell, lines * (cell + 12)), "white")
    draw = ImageDraw.Draw(sheet)
    for k, (label, pictures) in enumerate(rows):
        x, y = (k % per_row) * tiles * cell, (k // per_row) * (cell + 12)
        for c, picture in enumerate(pictures):
            sheet.paste(Image.fromarray(picture).resize((cell, cell)), (x + c * cell, y + 12))
        draw.rectangle([x, y, x + tiles * cell - 1, y + cell + 11], outline=(200, 200, 200))
        draw.text((x + 2, y), label, fill=(0, 0, 200))
    sheet.save(path)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--decoders", type=Path, default=SHARED, help="folder of <category>.gen.json(.gz)")
    parser.add_argument("--per-category", type=int, default=8)
    parser.add_argument("--full", action="store_true", help="complete each case (stages 1 and 2)")
    parser.add_argument("--no-stage2", action="store_true", help="with --full: no stage-2 rounds")
    parser.add_argument("--samples", type=int, default=16)
    parser.add_argument("--temperature", type=float, default=0.25)
    parser.add_argument("--sheet", type=Path, help="write a picture of every case here")
    args = parser.parse_args()

    library = load_library()
    guide = SketchRNNGuideConfig(folder=args.decoders, samples=args.samples, temperature=args.temperature).build()
    names = sorted(cached_decoders(args.decoders))
    results, pictures, failed = [], [], []
    for name in names:
        drawings = [k for k, d in enumerate(library.get(name, ())) if len(d.strokes) >= 2][: args.per_category]
        for index in drawings:
            case = split(library, name, index, f"finish the {name}")
            if case is None:
                continue
            case_id, partial, heldout, prompt, _ = case
            started = time.perf_counter()
            if args.full:
                try:
                    row, guide_image, result = full_run(
                        args.decoders, partial, heldout, prompt, not args.no_stage2, args.samples, args.temperature
                    )
                except Exception as exc:  # a failed run is counted apart, not scored
                    failed.append(f"{case_id}: {type(exc).__name__}: {str(exc)[:160]}")
                    print(f"{case_id:18s} FAILED {failed[-1]}", flush=True)
                    continue
                tiles = [
                    tile(partial, heldout, None),
                    tile(partial, heldout, guide_image),
                    tile(partial, heldout, result),
                ]
            else:
                row, guide_image = guide_only(guide, partial, heldout, prompt)
                tiles = [tile(partial, heldout, None), tile(partial, heldout, guide_image)]
            results.append(row)
            label = f"{case_id} ch {row['chamfer']:.3f} F1 {row['f1_3']:.2f} s {row['span']}"
            pictures.append((label, tiles))
            exact = f" byte-exact {row['byte_exact']}" if "byte_exact" in row else ""
            print(
                f"{case_id:18s} span {row['span']} F1@3 {row['f1_3']:.3f} F1@1 {row['f1_1']:.3f} "
                f"chamfer {row['chamfer']:.4f}{exact} ({time.perf_counter() - started:.1f} s)",
                flush=True,
            )
    chamfers = np.array([r["chamfer"] for r in results])
    kept = chamfers[~np.isnan(chamfers)]
    exact = sum(bool(r.get("byte_exact")) for r in results)
    print(
        f"MEAN of {len(results)} cases ({int(np.isnan(chamfers).sum())} with no new ink): "
        f"chamfer {kept.mean() if len(kept) else float('nan'):.4f} "
        f"F1@3 {np.mean([r['f1_3'] for r in results]):.3f} F1@1 {np.mean([r['f1_1'] for r in results]):.3f}"
        + (f"; input byte-exact in {exact} of {len(results)}; {len(failed)} runs failed" if args.full else "")
    )
    for line in failed:
        print("failed:", line)
    if args.sheet is not None and pictures:
        write_sheet(pictures, args.sheet)


if __name__ == "__main__":
    main()

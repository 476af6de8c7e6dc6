"""The planning figure of docs/how-it-works.md: for bench cases, the input, the plan's boxes,
the guidance image and the completion (new strokes in red), with the default guide.

Usage:
    python tools/make_plan_figure.py CASES_DIR [--cases qd_cat,qd_house] [-o docs/plan-sheet.png]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from autosketch.pipeline import SketchPipeline
from autosketch.raster.canvas import CanvasTransform
from autosketch.raster.preview import render_sketch
from autosketch.svg.parse import read_svg

PANEL = 256  # pixels a panel, the default preset's canvas
CASES = "om_car,om_giraffe,om_cup,om_umbrella,qd_butterfly"
BOX_COLOUR, NEW_COLOUR = (31, 111, 235), (230, 0, 0)
CAPTION = 18  # pixels above each row for the prompt


def rgb(image: np.ndarray) -> Image.Image:
    return Image.fromarray((np.clip(image, 0.0, 1.0) * 255).astype(np.uint8)[..., :3])


def row(pipeline: SketchPipeline, case: Path) -> Image.Image:
    """Input | plan boxes | guide | completion for one case."""
    partial = read_svg(case / "partial.svg")
    prompt = json.loads((case / "meta.json").read_text())["prompt"]
    result = pipeline(partial, prompt)
    canvas = CanvasTransform.fit(partial.viewbox, PANEL)
    before = rgb(render_sketch(partial, PANEL))
    planned = before.copy()
    draw = ImageDraw.Draw(planned)
    for item in result.report.plan["items"] if result.report.plan else []:
        if item["box"] is not None:
            (x0, y0), (x1, y1) = canvas.to_pixels(np.reshape(item["box"], (2, 2)))
            draw.rectangle((x0, y0, x1, y1), outline=BOX_COLOUR, width=2)
            draw.text((x0 + 3, y0 + 2), item["what"], fill=BOX_COLOUR)
    guide = rgb(result.guide_image).resize((PANEL, PANEL))
    done = render_sketch(result.sketch, PANEL, generated_color=(0.9, 0.0, 0.0))
    sheet = Image.new("RGB", (4 * PANEL, PANEL + CAPTION), "white")
    for k, panel in enumerate((before, planned, guide, rgb(done))):
        sheet.paste(panel.resize((PANEL, PANEL)), (k * PANEL, CAPTION))
    ImageDraw.Draw(sheet).text((4, 3), f"{case.name}: {prompt}", fill=(0, 0, 0))
    return sheet


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases_dir", type=Path)
    parser.add_argument("--cases", default=CASES)
    parser.add_argument("-o", "--output", type=Path, default=Path("docs/plan-sheet.png"))
    args = parser.parse_args()
    pipeline = SketchPipeline.from_names(guide="auto")
    rows = [row(pipeline, args.cases_dir / name) for name in args.cases.split(",")]
    sheet = Image.new("RGB", (rows[0].width, sum(r.height for r in rows)), "white")
    for k, image in enumerate(rows):
        sheet.paste(image, (0, k * image.height))
    sheet.save(args.output)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()

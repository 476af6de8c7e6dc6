"""The pictures the vlm guide shows a VLM: the sketch over a labelled grid in its own units.

The grid's lines fall on round numbers of the SVG's user units (``grid_step``) and are
labelled along a white margin at the top and the left, so that a model can read a
place off the picture in the units it must answer in. The sketch's ink is drawn over
the grid in its own colours; the model's strokes, in a self-check round, in red.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from autosketch.raster.canvas import CanvasTransform
from autosketch.raster.preview import HIGHLIGHT, render_sketch
from autosketch.sketch import Sketch, Stroke

# About this many grid lines along the longer side: dense enough to read a place to a few
# percent of the canvas, sparse enough that the labels do not crowd.
GRID_LINES = 10
# Grid steps are 1, 2 or 5 times a power of ten (round numbers a model reads easily).
NICE_STEPS = (1.0, 2.0, 5.0)
# The white margin (px) at the top and left that holds the labels.
LABEL_MARGIN_PX = 40
# Label text size (px).
LABEL_SIZE_PX = 13
# The grid's grey (0-255): light, so the sketch's ink stands out.
GRID_GREY = 215
# The canvas box's outline grey: a little darker than the grid.
BOX_GREY = 150
# The labels' grey.
LABEL_GREY = 90


def grid_step(span: float) -> float:
    """A round step (1, 2 or 5 × 10^k user units) giving about ``GRID_LINES`` lines over ``span``."""
    raw = span / GRID_LINES
    power = 10.0 ** math.floor(math.log10(raw))
    return min((k * power for k in (*NICE_STEPS, 10.0)), key=lambda step: abs(math.log(step / raw)))


def strokes_sketch(sketch: Sketch, strokes: Sequence[np.ndarray], width: float, color=(0.0, 0.0, 0.0)) -> Sketch:
    """``strokes`` ((P, 2) user units each) as a sketch of polylines on ``sketch``'s canvas."""
    lines = tuple(Stroke.from_polyline(s, width=width, color=color, origin="generated") for s in strokes if len(s) >= 2)
    return Sketch(sketch.viewbox, lines)


def gridded_png(sketch: Sketch, size: int, strokes: Sequence[np.ndarray] = (), width: float = 1.0) -> bytes:
    """PNG bytes: ``sketch`` rendered with its longer side ``size`` px over the labelled grid,
    with ``strokes`` (user units) in red over it, ``width`` user units wide."""
    canvas = CanvasTransform.fit(sketch.viewbox, size)
    ink = render_sketch(sketch, size)
    if len(strokes):
        ink = np.minimum(ink, render_sketch(strokes_sketch(sketch, strokes, width, HIGHLIGHT), size))
    picture = _grid(canvas, sketch)
    inside = np.asarray(picture, dtype=np.float32)[LABEL_MARGIN_PX:, LABEL_MARGIN_PX:] / 255.0
    combined = np.minimum(inside, ink)
    pixels = np.asarray(picture).copy()
    pixels[LABEL_MARGIN_PX:, LABEL_MARGIN_PX:] = np.rint(combined * 255.0).astype(np.uint8)
    buffer = io.BytesIO()
    Image.fromarray(pixels, "RGB").save(buffer, "PNG")
    return buffer.getvalue()


def _grid(canvas: CanvasTransform, sketch: Sketch) -> Image.Image:
    """The white picture with the margin, the grid lines, their labels and the canvas box."""
    box = sketch.viewbox
    step = grid_step(max(box.width, box.height))
    image = Image.new("RGB", (canvas.width + LABEL_MARGIN_PX, canvas.height + LABEL_MARGIN_PX), "white")
    draw = ImageDraw.Draw(image)
    font = ImageFont.load_default(size=LABEL_SIZE_PX)
    grid, label = (GRID_GREY,) * 3, (LABEL_GREY,) * 3
    for value in _ticks(box.x, box.x + box.width, step):
        x = LABEL_MARGIN_PX + (value - box.x) * canvas.scale
        draw.line([(x, LABEL_MARGIN_PX), (x, LABEL_MARGIN_PX + canvas.height)], fill=grid)
        draw.text((x, LABEL_MARGIN_PX / 2), f"{value:g}", fill=label, font=font, anchor="mm")
    for value in _ticks(box.y, box.y + box.height, step):
        y = LABEL_MARGIN_PX + (value - box.y) * canvas.scale
        draw.line([(LABEL_MARGIN_PX, y), (LABEL_MARGIN_PX + canvas.width, y)], fill=grid)
        draw.text((LABEL_MARGIN_PX - 3, y), f"{value:g}", fill=label, font=font, anchor="rm")
    corner = (LABEL_MARGIN_PX + canvas.width - 1, LABEL_MARGIN_PX + canvas.height - 1)
    draw.rectangle([(LABEL_MARGIN_PX, LABEL_MARGIN_PX), corner], outline=(BOX_GREY,) * 3)
    return image


def _ticks(start: float, stop: float, step: float) -> list[float]:
    """The multiples of ``step`` in [start, stop]."""
    first = math.ceil(start / step - 1e-9)
    last = math.floor(stop / step + 1e-9)
    return [round(k * step, 10) for k in range(first, last + 1)]

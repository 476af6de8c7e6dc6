"""Fast non-differentiable preview rendering with Skia (skia-python).

Draws the same model the soft rasterizer draws (round caps and joins, ordered "over"
compositing, per-stroke union coverage) plus filled shapes, in document order. Text and
images in the document are not drawn.

Skia draws strokes thinner than about a pixel as modulated hairlines, which under-inks
diagonal lines by up to a quarter; such scenes are rendered supersampled instead.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import skia

from autosketch.limits import MAX_SUPERSAMPLED_PIXELS
from autosketch.raster.canvas import CanvasTransform
from autosketch.sketch import RGB, FilledShape, Sketch, Stroke

# The colour previews draw new (generated) strokes in: the CLI's --preview and Completion.preview_png.
HIGHLIGHT = (0.85, 0.1, 0.1)
# Strokes are drawn at least this many device pixels wide (by supersampling) ...
_MIN_DEVICE_WIDTH = 2.0
# ... but never at more than this many samples per pixel side, nor on a surface of more
# than MAX_SUPERSAMPLED_PIXELS.
_MAX_SUPERSAMPLE = 4


def _path(chains: Sequence[np.ndarray], close: bool) -> skia.Path:
    """A Skia path of cubic chains given in pixels: each (S, 4, 2)."""
    path = skia.Path()
    for chain in chains:
        previous_end = None
        for p0, p1, p2, p3 in chain:
            if previous_end is None or not np.allclose(previous_end, p0, atol=1e-9):
                path.moveTo(*p0)
            path.cubicTo(*p1, *p2, *p3)
            previous_end = p3
        if close:
            path.close()
    return path


def _paint(color: RGB, opacity: float, stroke_width: float | None) -> skia.Paint:
    paint = skia.Paint(AntiAlias=True)
    paint.setColor4f(skia.Color4f(*color, opacity))
    if stroke_width is not None:
        paint.setStyle(skia.Paint.kStroke_Style)
        paint.setStrokeWidth(stroke_width)
        paint.setStrokeCap(skia.Paint.kRound_Cap)
        paint.setStrokeJoin(skia.Paint.kRound_Join)
    return paint


def _draw_stroke(canvas: skia.Canvas, stroke: Stroke, transform: CanvasTransform, color: RGB | None) -> None:
    path = _path([transform.to_pixels(stroke.segments)], close=False)
    canvas.drawPath(path, _paint(color or stroke.color, stroke.opacity, stroke.width * transform.scale))


def _draw_fill(canvas: skia.Canvas, shape: FilledShape, transform: CanvasTransform) -> None:
    path = _path([transform.to_pixels(s) for s in shape.subpaths], close=True)
    path.setFillType(skia.PathFillType.kEvenOdd if shape.even_odd else skia.PathFillType.kWinding)
    canvas.drawPath(path, _paint(shape.color, shape.opacity, None))


def render_strokes(
    strokes: Sequence[Stroke],
    transform: CanvasTransform,
    *,
    fills: Sequence[FilledShape] = (),
    background: RGB = (1.0, 1.0, 1.0),
    generated_color: RGB | None = None,
    input_color: RGB | None = None,
) -> np.ndarray:
    """Render strokes (and fills) in document order.

    ``generated_color`` / ``input_color`` redraw generated / input strokes in one colour
    (the critic's view: input in blue, new in black).

    Items read from a document are drawn in ``element_index`` order (a shape's fill
    before its stroke); new items follow in sequence order.

    Returns:
        image: (H, W, 3) float32 in [0, 1].
    """
    thinnest = min((s.width * transform.scale for s in strokes), default=_MIN_DEVICE_WIDTH)
    factor = _supersampling(thinnest, transform.height * transform.width)
    surface = skia.Surface(transform.width * factor, transform.height * factor)
    canvas = surface.getCanvas()
    canvas.clear(skia.Color4f(*background, 1.0))
    canvas.scale(factor, factor)
    items: list[tuple[tuple[int, int, int], FilledShape | Stroke]] = []
    drawn: list[FilledShape | Stroke] = [*fills, *strokes]
    for order, item in enumerate(drawn):
        is_stroke = isinstance(item, Stroke)
        known = item.element_index is not None
        items.append(((0 if known else 1, item.element_index or 0, order if not known else int(is_stroke)), item))
    for _, item in sorted(items, key=lambda pair: pair[0]):
        if isinstance(item, Stroke):
            recolour = generated_color if item.origin == "generated" else input_color
            _draw_stroke(canvas, item, transform, recolour)
        else:
            _draw_fill(canvas, item, transform)
    rgba = surface.makeImageSnapshot().toarray(colorType=skia.kRGBA_8888_ColorType)
    h, w = transform.height, transform.width
    blocks = rgba[..., :3].reshape(h, factor, w, factor, 3)
    return blocks.mean(axis=(1, 3), dtype=np.float32) / np.float32(255.0)


def _supersampling(thinnest_px: float, pixels: int) -> int:
    """Samples per pixel side that draw the thinnest stroke ``_MIN_DEVICE_WIDTH`` wide, within the caps."""
    wanted = np.ceil(_MIN_DEVICE_WIDTH / max(thinnest_px, 1e-9)) if thinnest_px > 0 else _MAX_SUPERSAMPLE
    affordable = int(np.sqrt(MAX_SUPERSAMPLED_PIXELS / max(pixels, 1)))
    return int(max(1, min(_MAX_SUPERSAMPLE, wanted, affordable)))


def render_sketch(
    sketch: Sketch, size: int, *, generated_color: RGB | None = None, input_color: RGB | None = None
) -> np.ndarray:
    """Render a whole sketch with its longer side ``size`` pixels: (H, W, 3) float32."""
    transform = CanvasTransform.fit(sketch.viewbox, size)
    return render_strokes(
        sketch.strokes, transform, fills=sketch.fills, generated_color=generated_color, input_color=input_color
    )


def encode_png(image: np.ndarray) -> bytes:
    """PNG bytes of an (H, W, 3) or (H, W) float image in [0, 1]."""
    array = np.asarray(image, dtype=np.float32)
    if array.ndim == 2:
        array = np.repeat(array[..., None], 3, axis=-1)
    if array.ndim != 3 or array.shape[-1] != 3:
        raise ValueError(f"image must have shape (H, W, 3) or (H, W), got {array.shape}")
    levels = np.clip(array, 0.0, 1.0)  # one float copy, scaled and rounded in place
    levels *= 255.0
    np.rint(levels, out=levels)
    rgba = np.full(array.shape[:2] + (4,), 255, np.uint8)
    rgba[..., :3] = levels
    image_ = skia.Image.fromarray(np.ascontiguousarray(rgba), colorType=skia.kRGBA_8888_ColorType)
    return bytes(image_.encodeToData(skia.kPNG, 100))


# A pixel is ink when this dark (a line at full strength is near 1), or, in a pale drawing
# (light grey, thin lines), when half as dark as its lines are (their darkness's 90th
# percentile over the pixels they touch, ``FAINT`` and up): its own lines, not the paper.
INK_DARKNESS = 0.25
LINE_PERCENTILE = 90
FAINT = 0.02


def ink_threshold(render: np.ndarray) -> float:
    """The darkness above which a pixel of ``render`` ((H, W, 3) float in [0, 1], on white)
    is ink: ``INK_DARKNESS``, or half its lines' darkness in a pale drawing."""
    darkness = 1.0 - np.asarray(render, dtype=np.float32).mean(axis=-1)
    touched = darkness[darkness > FAINT]
    if not touched.size:
        return INK_DARKNESS
    return min(INK_DARKNESS, float(np.percentile(touched, LINE_PERCENTILE)) / 2)


def ink_mask(render: np.ndarray) -> np.ndarray:
    """(H, W) bool: the ink of ``render`` ((H, W, 3) float in [0, 1], on white)."""
    return (1.0 - np.asarray(render, dtype=np.float32).mean(axis=-1)) > ink_threshold(render)

"""The checks a completion's inputs pass before any work: no model is built or called here.

The CLI, the web app's job gate and batch manifests run these before they queue anything;
the flow runs them again on the sketch it is given.
"""

from __future__ import annotations

import numpy as np

from autosketch.errors import EmptySketchError, InputError
from autosketch.limits import MAX_CANDIDATES, MAX_INPUT_SEGMENTS, MAX_INPUT_STROKES, MAX_PROMPT_CHARS, check_range
from autosketch.raster.canvas import CanvasTransform
from autosketch.sketch import Sketch
from autosketch.style.spec import StyleSpec

# Narrowest median input line (px on the optimisation canvas) stage 1 can match: a line
# of width w < 1 px covers its pixels by w (see raster.soft), so below one 8-bit grey
# level the input draws nothing the guide, the masks or the fit can see.
MIN_VISIBLE_WIDTH_PX = 1 / 255


def check_prompt(prompt: str) -> None:
    """Raise ``InputError`` for a prompt that is not a ``str``, is empty or is overlong."""
    if not isinstance(prompt, str):
        raise InputError(f"the prompt must be a str of words, e.g. 'a cat', got a {type(prompt).__name__}")
    if not prompt or not prompt.strip():
        raise InputError("the prompt is empty; say what the completed sketch should show, e.g. 'a cat'")
    if len(prompt) > MAX_PROMPT_CHARS:
        raise InputError(f"the prompt has {len(prompt)} characters; keep it under {MAX_PROMPT_CHARS}")


def check_candidates(candidates: int) -> None:
    """Raise ``InputError`` for a candidate count outside 1..``MAX_CANDIDATES``."""
    check_range("candidates", candidates, 1, MAX_CANDIDATES)


def check_inputs(sketch: Sketch, prompt: str, canvas_size: int, style: str | None = None) -> StyleSpec | None:
    """Raise a clear error before any work if the sketch, prompt or style cannot be used.

    Args:
        canvas_size: the optimisation canvas's longer side (px; ``CompletionConfig.canvas_size``).

    Returns:
        For a blank canvas (no input strokes), the style new strokes take (``style``
        read by ``StyleSpec.parse``, its default when None); else None.
    """
    check_prompt(prompt)
    if not sketch.input_strokes:
        return StyleSpec.parse(style, sketch.viewbox.diagonal)
    if style is not None:
        raise InputError(
            "a style is for a blank canvas; this sketch's own strokes set the style (draw them in the style you want)"
        )
    segments = sum(s.num_segments for s in sketch.strokes)
    if len(sketch.strokes) > MAX_INPUT_STROKES or segments > MAX_INPUT_SEGMENTS:
        raise InputError(
            f"the sketch has {len(sketch.strokes)} strokes of {segments} segments; completion works on up to "
            f"{MAX_INPUT_STROKES} strokes and {MAX_INPUT_SEGMENTS} segments (simplify or split the drawing)"
        )
    visible = sketch.on_canvas().input_strokes
    if not visible:
        v = sketch.viewbox
        raise EmptySketchError(
            f"no input stroke lies on the canvas (viewBox {v.x:g} {v.y:g} {v.width:g} {v.height:g}); "
            "draw inside the viewBox or fix the viewBox"
        )
    canvas = CanvasTransform.fit(sketch.viewbox, canvas_size)
    width_px = float(np.median([s.width for s in visible])) * canvas.scale
    if width_px < MIN_VISIBLE_WIDTH_PX:
        raise InputError(
            f"the sketch's lines are {width_px:.3g} px wide on the {canvas_size} px canvas, too thin "
            f"to see (under {MIN_VISIBLE_WIDTH_PX:.3g} px); give them a stroke-width of at least "
            f"{MIN_VISIBLE_WIDTH_PX / canvas.scale:.3g} user units"
        )
    return None

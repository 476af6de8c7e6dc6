"""Restyle: stage 2 alone on an earlier output's generated strokes, after the user edited theirs.

A user completes a sketch, then makes their own strokes thicker, fainter or another colour.
``restyle`` reads that SVG (the generated group is recognised by its
``data-autosketch="generated"`` mark), runs the style loop on the generated strokes against
the edited input (no consolidation: they are clean strokes already; the shape guard keeps
their shapes) and gives back the document with its generated group replaced by the restyled
one, everything else verbatim.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from autosketch.adjust.api import MAX_WIDTH_FRACTION, with_unclipped_input
from autosketch.adjust.loop import Stage2Config
from autosketch.errors import InputError
from autosketch.pipeline import SketchPipeline
from autosketch.sketch import Sketch
from autosketch.svg import read_svg
from autosketch.svg.write import svg_bytes, without_generated_groups


@dataclass(frozen=True, eq=False)
class Restyled:
    """A restyled sketch: ``sketch`` (its generated strokes new, its source without the old
    generated group) and a JSON-ready ``report``."""

    sketch: Sketch
    report: dict[str, Any]

    def svg_bytes(self) -> bytes:
        """The document: the input verbatim, one group of the restyled strokes."""
        return svg_bytes(self.sketch)


def restyle(
    source: str | os.PathLike | Sketch,
    prompt: str = "",
    *,
    critic: str = "analytic",
    style_rounds: int | None = None,
    **critic_options: Any,
) -> Restyled:
    """Restyle the generated strokes of ``source`` (a path, SVG text or a ``Sketch``) to its input strokes.

    Args:
        prompt: what the sketch shows (a VLM critic's context; the analytic critic needs none).
        critic: "analytic" (offline), a VLM ("openai:MODEL", "gemini:MODEL") or "auto".
        style_rounds: most stage-2 rounds (default: ``Stage2Config``'s).

    Raises:
        InputError: the SVG has no generated strokes or no input strokes, or its generated
            group was rewritten by another program.
    """
    started = time.perf_counter()
    sketch = source if isinstance(source, Sketch) else read_svg(source)
    # The document loses the generated group (the restyled one replaces it); first, as a group
    # another program rewrote is no longer read as generated, and that is what to say then.
    document = sketch.source and without_generated_groups(sketch.source)
    if not sketch.generated_strokes:
        raise InputError("the SVG has no generated strokes to restyle; complete it first (autosketch complete)")
    if not sketch.input_strokes:
        raise InputError("the SVG has no strokes of yours to take the style from")
    if critic == "none":
        raise InputError("restyle runs the style stage; choose a critic other than 'none'")
    # The engine of that critic (its guide, the auto guide's, is built lazily and never runs here).
    pipeline = SketchPipeline.from_names(critic=critic, **critic_options)
    config = Stage2Config(consolidate=False, **({"max_rounds": style_rounds} if style_rounds is not None else {}))
    # The generated strokes become new ones again (the loop adjusts only strokes not in the document).
    _check_widths(sketch)
    loose = tuple(s.replace(element_index=None) for s in sketch.generated_strokes)
    whole = Sketch(sketch.viewbox, sketch.input_strokes + loose, sketch.fills, document)
    # Stage 2 works on what is on the canvas, as complete's does: a stroke reaching far
    # beyond it costs the loop what its visible part costs; the user's strokes come back whole.
    working = whole.on_canvas()
    if not working.input_strokes:
        raise InputError("none of your strokes lies on the canvas (the viewBox) to take the style from")
    result, engine = pipeline.restyle(working, prompt, config)
    out = with_unclipped_input(result.sketch, whole)
    restyled = out.generated_strokes
    report = {
        "critic": pipeline.critic_choice,
        "strokes": len(restyled),
        "input_width": _median_width(sketch.input_strokes),
        "width_before": _median_width(sketch.generated_strokes),
        "width_after": _median_width(restyled),
        "stopped": result.stopped.value,
        "rounds": result.rounds,
        "seconds": round(time.perf_counter() - started, 3),
        "engine": engine,
    }
    return Restyled(out, report)


def _check_widths(sketch: Sketch) -> None:
    """Refuse a generated stroke wider than adjustment code may make one (``MAX_WIDTH_FRACTION``).

    Restyling hands the generated strokes to stage 2 as its own; one wider than that bound
    (a ``scale(1e6)`` on an edited group) is no stroke stage 2 could have drawn, and every
    measure of how near strokes are grows with the square of such a width.
    """
    widest = max(s.width for s in sketch.generated_strokes)
    limit = MAX_WIDTH_FRACTION * sketch.viewbox.diagonal
    if widest > limit:
        raise InputError(
            f"a generated stroke is {widest:.6g} user units wide, more than {MAX_WIDTH_FRACTION:g} of the canvas "
            f"diagonal ({limit:.6g}); undo that edit of the generated group, or complete the sketch again"
        )


def _median_width(strokes) -> float:
    return round(float(np.median([s.width for s in strokes])), 4)

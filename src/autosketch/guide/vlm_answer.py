"""Reading the vlm guide's answer: ``{"strokes": [[[x, y], ...], ...]}`` in the SVG's user units.

Parsed strictly: the first JSON object with a ``"strokes"`` list (inside a code fence or
after a sentence is fine); every stroke a list of at least ``MIN_POINTS`` points, every
point two finite numbers; at most ``MAX_ANSWER_CHARS`` characters. Points are clamped to the canvas box, and a stroke that
clamping shrinks to nothing is left out. An answer with no strokes or over a limit is a
``VLMResponseError`` with a one-line reason (the guide then asks again, or falls back).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Any

import numpy as np

from autosketch.errors import VLMResponseError
from autosketch.sketch import ViewBox
from autosketch.vlm.answers import first_json, snippet

# Most strokes one answer may hold: the missing parts of a line drawing take tens; more
# is a runaway answer (a hatching, a repeated list), not a guide.
MAX_STROKES = 100
# Most points one stroke may hold: a smooth curve needs a few dozen.
MAX_POINTS_PER_STROKE = 500
# Most points in all: bounds the work of drawing and checking one answer.
MAX_POINTS = 5000
# A polyline needs two points.
MIN_POINTS = 2
# Longest answer read (characters): MAX_POINTS points at about 20 characters each, twice
# over; past it an answer is refused before any JSON is looked for.
MAX_ANSWER_CHARS = 40 * MAX_POINTS


@dataclass(frozen=True)
class Answer:
    """The strokes read from one answer.

    Attributes:
        strokes: (P, 2) float64 arrays in user units, clamped to the canvas.
        clamped_points: how many points lay outside the canvas and were moved onto its edge.
        dropped: strokes left out (clamping shrank them to a point).
    """

    strokes: tuple[np.ndarray, ...]
    clamped_points: int = 0
    dropped: int = 0

    def as_lists(self, digits: int = 2) -> list[list[list[float]]]:
        """The strokes as JSON lists, rounded to ``digits`` decimals (for the report and prompts)."""
        return [[[round(float(x), digits), round(float(y), digits)] for x, y in s] for s in self.strokes]


def parse_strokes(text: str | None, box: ViewBox) -> Answer:
    """The strokes of a VLM's answer, clamped to ``box`` (module docstring).

    Raises:
        VLMResponseError: no such JSON, a malformed stroke or point, no strokes, or a limit broken.
    """
    if text is None or not text.strip():
        raise VLMResponseError('the answer is empty (expected {"strokes": [...]})')
    if len(text) > MAX_ANSWER_CHARS:
        raise VLMResponseError(f"the answer has {len(text)} characters, over the limit of {MAX_ANSWER_CHARS}")
    value = first_json(text, lambda v: isinstance(v, dict) and "strokes" in v)
    strokes = value["strokes"]
    if not isinstance(strokes, list):
        raise VLMResponseError(f'"strokes" is not a list but {type(strokes).__name__} ({snippet(text)})')
    if not strokes:
        raise VLMResponseError("the answer has no strokes")
    if len(strokes) > MAX_STROKES:
        raise VLMResponseError(f"the answer has {len(strokes)} strokes, over the limit of {MAX_STROKES}")
    arrays = [_stroke(s, k) for k, s in enumerate(strokes)]
    total = sum(len(a) for a in arrays)
    if total > MAX_POINTS:
        raise VLMResponseError(f"the answer has {total} points, over the limit of {MAX_POINTS}")
    low = np.array([box.x, box.y])
    high = low + (box.width, box.height)
    clamped = [np.clip(a, low, high) for a in arrays]
    moved = sum(int((c != a).any(axis=1).sum()) for c, a in zip(clamped, arrays, strict=True))
    kept = tuple(c for c in clamped if np.ptp(c, axis=0).max() > 0)
    if not kept:
        raise VLMResponseError("every stroke of the answer lies outside the canvas")
    return Answer(kept, moved, len(clamped) - len(kept))


def _stroke(stroke: Any, index: int) -> np.ndarray:
    """Stroke ``index`` as a (P, 2) array."""
    if not isinstance(stroke, list):
        raise VLMResponseError(f"stroke {index} is not a list of points")
    if not MIN_POINTS <= len(stroke) <= MAX_POINTS_PER_STROKE:
        raise VLMResponseError(
            f"stroke {index} has {len(stroke)} point{'' if len(stroke) == 1 else 's'}; "
            f"a stroke takes {MIN_POINTS} to {MAX_POINTS_PER_STROKE}"
        )
    for point in stroke:
        if not (isinstance(point, list) and len(point) == 2 and all(_finite(v) for v in point)):
            raise VLMResponseError(f"stroke {index} has a point that is not [x, y] of finite numbers: {point!r:.40}")
    return np.asarray(stroke, dtype=np.float64)


def _finite(value: Any) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)

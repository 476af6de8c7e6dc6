"""Checking what adjustment code gives the stroke API: numbers, colours, points, the canvas, segments.

Every check raises ``AdjustmentError`` naming the bad value; ``Frame`` holds the canvas
and the bounds derived from it, ``SegmentBudget`` how many cubic segments a program may
leave (both described in ``adjust.api``).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from autosketch.adjust import ops
from autosketch.adjust.smoothing import DETAIL_STEP_FRAC
from autosketch.errors import AdjustmentError, show

# Widest allowed stroke, as a fraction of the canvas diagonal.
MAX_WIDTH_FRACTION = 0.25
# Control points may lie this many canvas widths (heights) left or right (above or below)
# of the canvas.
POINT_MARGIN = 1.0
# Most cubic segments in one stroke, and in all new strokes together, whatever the
# canvas and the sketch (the hard ceilings; ``SegmentBudget`` is tighter).
MAX_SEGMENTS_PER_STROKE = 1024
MAX_TOTAL_SEGMENTS = 65_536
# Most points ``stroke.samples(count)`` gives.
MAX_SAMPLES = 10_000
# Most new strokes (split can add some); ``run_adjustment(max_strokes=...)`` overrides.
DEFAULT_MAX_STROKES = 4096

Canvas = tuple[float, float, float, float]


def check_number(value: object, what: str) -> float:
    """``value`` as a finite float (bools and non-numbers refused)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise AdjustmentError(f"{what} must be a number, got {show(value)}")
    try:
        number = float(value)
    except OverflowError:
        raise AdjustmentError(f"{what} is too large: {show(value)}") from None
    if not math.isfinite(number):
        raise AdjustmentError(f"{what} must be finite, got {number}")
    return number


def check_color(value: object, what: str = "color") -> tuple[float, float, float]:
    """``value`` (three numbers in [0, 1], or ``"#rrggbb"`` / ``"#rgb"``) as (r, g, b)."""
    if isinstance(value, str):
        text = value.strip().lower()
        digits = text[1:] if text.startswith("#") else ""
        if len(digits) == 3:
            digits = "".join(c * 2 for c in digits)
        if len(digits) != 6 or any(c not in "0123456789abcdef" for c in digits):
            raise AdjustmentError(f"{what} must be (r, g, b) in [0, 1] or '#rrggbb', got {show(value)}")
        return tuple(int(digits[i : i + 2], 16) / 255.0 for i in (0, 2, 4))  # type: ignore[return-value]
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise AdjustmentError(f"{what} must be (r, g, b) in [0, 1] or '#rrggbb', got {show(value)}")
    rgb = tuple(check_number(c, f"{what} component") for c in value)
    if not all(0.0 <= c <= 1.0 for c in rgb):
        raise AdjustmentError(f"{what} components must be in [0, 1], got {show(value)}")
    return rgb  # type: ignore[return-value]


def check_opacity(value: object) -> float:
    """``value`` as an opacity in [0, 1] (outside is an error, not clamped)."""
    number = check_number(value, "opacity")
    if not 0.0 <= number <= 1.0:
        raise AdjustmentError(f"opacity must be in [0, 1], got {number:g} (use min(1.0, max(0.0, value)))")
    return number


class Frame:
    """The canvas and the bounds derived from it."""

    __slots__ = ("x", "y", "width", "height", "diag", "max_width", "low", "high")

    def __init__(self, canvas: Iterable[float]) -> None:
        x, y, w, h = (float(v) for v in canvas)
        if not all(math.isfinite(v) for v in (x, y, w, h)) or w <= 0 or h <= 0:
            raise AdjustmentError(f"canvas must be finite with positive size, got {(x, y, w, h)}")
        self.x, self.y, self.width, self.height = x, y, w, h
        self.diag = math.hypot(w, h)
        self.max_width = MAX_WIDTH_FRACTION * self.diag
        self.low = np.array([x - POINT_MARGIN * w, y - POINT_MARGIN * h])
        self.high = np.array([x + (1 + POINT_MARGIN) * w, y + (1 + POINT_MARGIN) * h])

    def width_value(self, value: object) -> float:
        number = check_number(value, "width")
        if not 0.0 < number <= self.max_width:
            raise AdjustmentError(
                f"width must be > 0 and <= {self.max_width:.4g} ({MAX_WIDTH_FRACTION:g} of the canvas diagonal), "
                f"got {number:g}"
            )
        return number

    def check_segments(self, segments: np.ndarray, what: str) -> np.ndarray:
        """``segments`` (S, 4, 2) if finite, within bounds and not too many; else raise."""
        if segments.ndim != 3 or segments.shape[1:] != (4, 2) or len(segments) == 0:
            raise AdjustmentError(f"{what} must be cubic segments (S >= 1, 4, 2), got shape {segments.shape}")
        if len(segments) > MAX_SEGMENTS_PER_STROKE:
            raise AdjustmentError(
                f"{what} would have {len(segments)} segments; at most {MAX_SEGMENTS_PER_STROKE} are allowed"
            )
        if not np.all(np.isfinite(segments)):
            raise AdjustmentError(f"{what} has non-finite coordinates")
        flat = segments.reshape(-1, 2)
        if np.any(flat < self.low) or np.any(flat > self.high):
            raise AdjustmentError(
                f"{what} has points outside the allowed area x in [{self.low[0]:g}, {self.high[0]:g}], "
                f"y in [{self.low[1]:g}, {self.high[1]:g}] (the canvas and {POINT_MARGIN:g} canvas size around it)"
            )
        return segments

    @property
    def canvas(self) -> Canvas:
        return (self.x, self.y, self.width, self.height)


class SegmentBudget:
    """How many cubic segments a program may leave: in one stroke it changes, and in all.

    - ``per_stroke``: a line once around the canvas (its perimeter, the longest a stroke
      draws without going over itself) at one segment per ``DETAIL_STEP_FRAC`` of the
      diagonal; a stroke may always keep as many as it came with (``stroke_limit``).
    - ``total``: the segments the new strokes came with, plus the input strokes' (a
      restyle may match the input's own density), plus their ink redrawn at the finest
      detail (their length over the detail step, and one per stroke for the rounding:
      what roughen() makes of every one of them).

    Both at most the hard ceilings (MAX_SEGMENTS_PER_STROKE, MAX_TOTAL_SEGMENTS).
    """

    __slots__ = ("per_stroke", "total", "_parts")

    def __init__(self, frame: Frame, new_chains: list[np.ndarray], input_segments: int) -> None:
        step = DETAIL_STEP_FRAC * frame.diag
        perimeter = 2.0 * (frame.width + frame.height)
        self.per_stroke = min(MAX_SEGMENTS_PER_STROKE, math.ceil(perimeter / step))
        received = sum(len(chain) for chain in new_chains)
        detail = math.ceil(sum(ops.chain_length(chain) for chain in new_chains) / step) + len(new_chains)
        self.total = min(MAX_TOTAL_SEGMENTS, received + input_segments + detail)
        self._parts = (received, input_segments, detail)

    def stroke_limit(self, received: int) -> int:
        """Most segments of a changed stroke made from one that had ``received``."""
        return max(self.per_stroke, received)

    def check_stroke(self, count: int, received: int, what: str) -> None:
        """Raise AdjustmentError if a changed stroke of ``count`` segments is over its limit."""
        limit = self.stroke_limit(received)
        if count > limit:
            why = (
                "as many as it came with" if limit > self.per_stroke else
                f"a line once around the canvas at one segment per {DETAIL_STEP_FRAC:g} of its diagonal, "
                "the finest detail the API draws"
            )  # fmt: skip
            raise AdjustmentError(f"{what} would have {count} segments; at most {limit} ({why})")

    def check_total(self, count: int, what: str = "the new strokes") -> None:
        """Raise AdjustmentError if ``count`` segments in all is over the budget."""
        if count > self.total:
            received, input_segments, detail = self._parts
            raise AdjustmentError(
                f"{what} would have {count} segments; at most {self.total} (the {received} they came with, the "
                f"input's {input_segments}, and {detail} to redraw their ink at one segment per "
                f"{DETAIL_STEP_FRAC:g} of the diagonal)"
            )


def check_points(value: object) -> np.ndarray:
    """A user's ``points`` list as (3k + 1, 2) float64 (shape and numbers checked)."""
    if not isinstance(value, (list, tuple)):
        raise AdjustmentError(f"points must be a list of (x, y) pairs, got {show(value)}")
    count = len(value)
    if count < 4 or (count - 1) % 3 != 0:
        raise AdjustmentError(f"points must hold 3*k + 1 (x, y) pairs with k >= 1 (4, 7, 10, ...), got {count}")
    if (count - 1) // 3 > MAX_SEGMENTS_PER_STROKE:
        raise AdjustmentError(f"points would make {(count - 1) // 3} segments; at most {MAX_SEGMENTS_PER_STROKE}")
    out = np.empty((count, 2))
    for i, pair in enumerate(value):
        if not isinstance(pair, (list, tuple)) or len(pair) != 2:
            raise AdjustmentError(f"points[{i}] must be an (x, y) pair, got {show(pair)}")
        out[i, 0] = check_number(pair[0], f"points[{i}] x")
        out[i, 1] = check_number(pair[1], f"points[{i}] y")
    return out


def check_point_list(points: object, what: str, fewest: int = 1) -> np.ndarray:
    """``points`` [(x, y), ...] (``fewest`` .. MAX_SAMPLES of them) as a float array (P, 2)."""
    if not isinstance(points, (list, tuple)) or not fewest <= len(points) <= MAX_SAMPLES:
        raise AdjustmentError(f"{what} needs a list of {fewest} to {MAX_SAMPLES} (x, y) pairs, got {show(points)}")
    array = np.empty((len(points), 2))
    for i, pair in enumerate(points):
        if not isinstance(pair, (list, tuple)) or len(pair) != 2:
            raise AdjustmentError(f"{what}: points[{i}] must be an (x, y) pair, got {show(pair)}")
        array[i] = (check_number(pair[0], f"points[{i}] x"), check_number(pair[1], f"points[{i}] y"))
    return array

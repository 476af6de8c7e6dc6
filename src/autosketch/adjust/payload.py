"""Plain data across the sandbox boundary: the payload adjustment code works on, and its result.

``sketch_payload`` makes the JSON-ready dict a child builds its ``AdjustableSketch``
from; ``derived_strokes`` / ``assemble`` / ``apply_payload`` rebuild the sketch from
what comes back, checking every value again (it comes from untrusted code).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from autosketch.adjust.checks import DEFAULT_MAX_STROKES, Canvas, Frame, SegmentBudget, check_color, check_opacity, show
from autosketch.errors import AdjustmentError, InputError
from autosketch.sketch import Sketch, Stroke, ViewBox

# Version of the payload and result dicts exchanged with the sandbox child.
PAYLOAD_VERSION = 1
# Most entries (keys, items) and nesting of a profile dict passed in or out.
MAX_PLAIN_ITEMS = 10_000
MAX_PLAIN_DEPTH = 8


def plain_data(value: object, what: str = "value", _depth: int = 0, _budget: list[int] | None = None) -> Any:
    """A JSON-ready copy of nested dicts / lists of numbers, strings, bools and None.

    numpy scalars and arrays become Python numbers and lists; a non-finite float becomes
    None (JSON has no NaN). Anything else, or more than MAX_PLAIN_ITEMS entries or
    MAX_PLAIN_DEPTH levels, raises InputError.
    """
    budget = [MAX_PLAIN_ITEMS] if _budget is None else _budget
    budget[0] -= 1
    if budget[0] < 0 or _depth > MAX_PLAIN_DEPTH:
        raise InputError(f"{what} is too large or too deeply nested to pass to adjustment code")
    if isinstance(value, np.ndarray):
        value = value.tolist()
    elif isinstance(value, np.generic):
        value = value.item()
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, int):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, Mapping):
        return {str(k): plain_data(v, what, _depth + 1, budget) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain_data(v, what, _depth + 1, budget) for v in value]
    raise InputError(f"{what} holds a {type(value).__name__}; only numbers, strings, lists and dicts can be passed")


def is_adjustable(stroke: Stroke) -> bool:
    """True for a stroke adjustment code may change: generated and in no document yet."""
    return stroke.origin == "generated" and stroke.element_index is None


def with_unclipped_input(completed: Sketch, document: Sketch) -> Sketch:
    """``completed`` with the document's own strokes in place of their clipped working copies.

    The strokes adjustment may change (``is_adjustable``) are the completion's; every
    other stroke is the document's, in its order, exactly as read.
    """
    if len(completed.strokes) >= len(document.strokes) and all(
        a is b for a, b in zip(document.strokes, completed.strokes)
    ):
        return completed
    kept = [s for s in document.strokes if not is_adjustable(s)]
    return completed.with_strokes(kept + [s for s in completed.strokes if is_adjustable(s)])


def _stroke_dict(stroke: Stroke) -> dict[str, Any]:
    return {
        "segments": stroke.segments.tolist(),
        "width": stroke.width,
        "opacity": stroke.opacity,
        "color": list(stroke.color),
    }


def sketch_payload(
    sketch: Sketch, input_profile: Mapping[str, Any], *, max_strokes: int = DEFAULT_MAX_STROKES
) -> dict[str, Any]:
    """The plain (JSON-ready) data adjustment code works on.

    ``new``: the adjustable strokes (``is_adjustable``), ``input``: every other stroke
    (read-only views), ``profile``: a plain copy of ``input_profile``.

    Raises:
        InputError: ``input_profile`` holds something that is not plain data.
    """
    vb = sketch.viewbox
    return {
        "version": PAYLOAD_VERSION,
        "canvas": [vb.x, vb.y, vb.width, vb.height],
        "profile": plain_data(dict(input_profile), "input_profile"),
        "max_strokes": int(max_strokes),
        "new": [_stroke_dict(s) for s in sketch.strokes if is_adjustable(s)],
        "input": [_stroke_dict(s) for s in sketch.strokes if not is_adjustable(s)],
    }


def _result_stroke(entry: object, index: int, frame: Frame, originals: tuple[Stroke, ...]) -> tuple[int, Stroke]:
    what = f"result stroke {index}"
    if not isinstance(entry, Mapping):
        raise AdjustmentError(f"{what} is not a dict")
    source = entry.get("source")
    if isinstance(source, bool) or not isinstance(source, int) or not 0 <= source < len(originals):
        raise AdjustmentError(f"{what} has no valid source stroke: {show(source)}")
    try:
        segments = np.array(entry["segments"], dtype=np.float64)
    except (KeyError, TypeError, ValueError) as exc:
        raise AdjustmentError(f"{what} has malformed segments: {exc}") from None
    frame.check_segments(segments, what)
    width = frame.width_value(entry.get("width"))
    opacity = check_opacity(entry.get("opacity"))
    color = check_color(entry.get("color"), f"{what} color")
    original = originals[source]
    if np.array_equal(segments, original.segments) and (width, opacity, color) == (
        original.width,
        original.opacity,
        original.color,
    ):
        return source, original  # untouched: the very same object
    return source, Stroke(segments, width=width, opacity=opacity, color=color, origin="generated")


def derived_strokes(
    sketch: Sketch, result: Mapping[str, Any], *, max_strokes: int = DEFAULT_MAX_STROKES
) -> list[list[Stroke]]:
    """What each adjustable stroke of ``sketch`` became in an adjustment's ``result``.

    One list per adjustable stroke (``is_adjustable``, in drawing order): the result
    strokes made from it (``source``), in result order; empty when it was removed or
    merged into another; ``[stroke]`` (the identical object) when it is untouched.
    Everything in ``result`` is checked again (it comes from untrusted code).

    Raises:
        AdjustmentError: the result is malformed or has a bad value (named).
    """
    if not isinstance(result, Mapping) or result.get("version") != PAYLOAD_VERSION:
        raise AdjustmentError(f"the result is not an adjustment result of version {PAYLOAD_VERSION}")
    entries = result.get("strokes")
    if not isinstance(entries, list):
        raise AdjustmentError("the result has no list of strokes")
    if len(entries) > max_strokes:
        raise AdjustmentError(f"the result has {len(entries)} strokes; at most {max_strokes} are allowed")
    frame = Frame(_viewbox_tuple(sketch.viewbox))
    originals = tuple(s for s in sketch.strokes if is_adjustable(s))
    others = sum(s.num_segments for s in sketch.strokes if not is_adjustable(s))
    budget = SegmentBudget(frame, [s.segments for s in originals], others)
    derived: list[list[Stroke]] = [[] for _ in originals]
    total = 0
    for index, entry in enumerate(entries):
        source, stroke = _result_stroke(entry, index, frame, originals)
        if stroke is not originals[source]:
            budget.check_stroke(stroke.num_segments, originals[source].num_segments, f"result stroke {index}")
        total += stroke.num_segments
        budget.check_total(total, "the result")
        derived[source].append(stroke)
    return derived


def assemble(sketch: Sketch, derived: list[list[Stroke]]) -> Sketch:
    """``sketch`` with each adjustable stroke replaced by what it became (``derived_strokes``).

    Every other stroke stays the identical object, in its place. Returns ``sketch``
    itself when every adjustable stroke is untouched.
    """
    originals = tuple(s for s in sketch.strokes if is_adjustable(s))
    if len(derived) != len(originals):
        raise ValueError(f"derived has {len(derived)} entries for {len(originals)} adjustable strokes")
    if all(len(group) == 1 and group[0] is original for group, original in zip(derived, originals)):
        return sketch
    strokes: list[Stroke] = []
    slot = 0
    for stroke in sketch.strokes:
        if is_adjustable(stroke):
            strokes.extend(derived[slot])
            slot += 1
        else:
            strokes.append(stroke)
    return sketch.with_strokes(strokes)


def apply_payload(sketch: Sketch, result: Mapping[str, Any], *, max_strokes: int = DEFAULT_MAX_STROKES) -> Sketch:
    """``sketch`` with its adjustable strokes rebuilt from an adjustment's ``result``.

    Every other stroke stays the identical object, in its place; each result stroke
    takes the place of the stroke it was made from (``source``), in result order; an
    untouched stroke stays the identical object. Returns ``sketch`` itself when nothing
    changed (``derived_strokes`` then ``assemble``).

    Raises:
        AdjustmentError: the result is malformed or has a bad value (named).
    """
    return assemble(sketch, derived_strokes(sketch, result, max_strokes=max_strokes))


def basic_profile(strokes: tuple[Stroke, ...], viewbox: ViewBox) -> dict[str, float]:
    """A minimal style profile of ``strokes``: median width, opacity and length, and count.

    For hosts without ``autosketch.style`` and for tests; usable as the sandbox's
    ``profile_hook="autosketch.adjust.api:basic_profile"`` (``sketch.new_profile()``).
    """
    if not strokes:
        return {"stroke_count": 0}
    return {
        "width": float(np.median([s.width for s in strokes])),
        "opacity": float(np.median([s.opacity for s in strokes])),
        "length": float(np.median([s.length() for s in strokes])),
        "stroke_count": len(strokes),
        "diag": viewbox.diagonal,
    }


def _viewbox_tuple(viewbox: ViewBox) -> Canvas:
    return (viewbox.x, viewbox.y, viewbox.width, viewbox.height)

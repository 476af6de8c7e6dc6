"""The stroke API that stage-2 adjustment code is written against.

Adjustment code (completed by a VLM, or written by the analytic critic) is one function
``adjust_sketch(sketch)``; ``sketch`` is an ``AdjustableSketch``. It may read the input
strokes and the input's style profile, and change only the new strokes: their width,
opacity, colour and control points, or remove, split, merge, smooth, simplify and
straighten them. It runs in the sandbox (``adjust.sandbox``), which sends the sketch
to a fresh process as plain data (``sketch_payload``) and rebuilds the new strokes
from what comes back (``apply_payload``), checking everything again.

Which strokes are new: the generated strokes that are not part of a source document
yet (``origin == "generated"`` and ``element_index is None``, what ``Sketch.with_generated``
makes). Every other stroke, input or an earlier completion's group read back from a
file, is read-only: the output writes those elements back verbatim.

Every value is checked when set, and a bad one raises ``AdjustmentError`` naming it:

- ``width``: a finite number > 0 and <= ``MAX_WIDTH_FRACTION`` of the canvas diagonal;
- ``opacity``: a finite number in [0, 1]; outside that range it is an error, not
  clamped (as everywhere in this package: a clear error beats a silent correction);
- ``color``: three numbers in [0, 1], or a ``"#rrggbb"`` / ``"#rgb"`` string;
- ``points``: 3k + 1 finite (x, y) pairs, 1 <= k <= ``MAX_SEGMENTS_PER_STROKE``, each
  within ``POINT_MARGIN`` canvas sizes of the canvas (a canvas 100 wide at x = 0
  allows x in [-100, 200]).

What a program may draw is bounded by the canvas and by what it was given
(``SegmentBudget``): a stroke it changes has at most as many segments as a line once
around the canvas needs at the API's finest detail (or as it came with), and the new
strokes together at most what they came with, the input's own count, and their ink
redrawn at that detail. (Points are 3 per segment plus one: the same bound.) A program
past either gets an ``AdjustmentError`` and its round is refused.

This module is the sketch (``AdjustableSketch``) and the API's public face; the parts
are ``strokes`` (the stroke views), ``checks`` (values, canvas, budget), ``payload``
(plain data across the sandbox boundary), ``ops`` and ``smoothing`` (the geometry).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from typing import Any

import numpy as np

from autosketch.adjust import ops
from autosketch.adjust.checks import (
    DEFAULT_MAX_STROKES,
    DETAIL_STEP_FRAC,
    MAX_SEGMENTS_PER_STROKE,
    MAX_TOTAL_SEGMENTS,
    MAX_WIDTH_FRACTION,
    POINT_MARGIN,
    Canvas,
    Frame,
    SegmentBudget,
    check_color,
    check_number,
    check_opacity,
    show,
)
from autosketch.adjust.payload import (
    PAYLOAD_VERSION,
    apply_payload,
    assemble,
    basic_profile,
    derived_strokes,
    is_adjustable,
    plain_data,
    sketch_payload,
    with_unclipped_input,
)
from autosketch.adjust.skeleton import API_REFERENCE, SKELETON
from autosketch.adjust.strokes import INPUT_READ_ONLY, InputStroke, NewStroke
from autosketch.errors import AdjustmentError
from autosketch.sketch import Sketch, Stroke

# The log keeps this many messages, each cut to this many characters.
MAX_LOG_MESSAGES = 200
MAX_LOG_MESSAGE_CHARS = 500
# Code that logs or prints more than this many characters in all is stopped.
MAX_OUTPUT_CHARS = 1_000_000

ProfileFn = Callable[[tuple[Stroke, ...]], Mapping[str, Any]]


class AdjustableSketch:
    """What ``adjust_sketch(sketch)`` receives: the new strokes to change, the rest to read.

    Built from plain data (``from_payload``) on either side of the sandbox; ``result()``
    gives the plain data of the new strokes back.
    """

    __slots__ = (
        "_frame", "_profile", "_new", "_input", "_max_strokes", "_profile_fn", "_log", "_dropped", "_output",
        "_received", "_budget",
    )  # fmt: skip

    def __init__(
        self,
        canvas: Iterable[float],
        new_strokes: Iterable[Mapping[str, Any]],
        input_strokes: Iterable[Mapping[str, Any]] = (),
        input_profile: Mapping[str, Any] | None = None,
        *,
        max_strokes: int = DEFAULT_MAX_STROKES,
        profile_fn: ProfileFn | None = None,
    ) -> None:
        """Strokes are payload dicts: ``segments`` (S, 4, 2) nested lists, ``width``,
        ``opacity``, ``color``; ``profile_fn`` measures a tuple of generated ``Stroke``s
        (``new_profile``)."""
        self._frame = Frame(canvas)
        self._profile = plain_data(dict(input_profile or {}), "input_profile")
        self._max_strokes = int(max_strokes)
        self._profile_fn = profile_fn
        self._log: list[str] = []
        self._dropped = 0
        self._output = 0
        self._input = [
            InputStroke(self._frame, *self._stroke_data(d, f"input stroke {i}")) for i, d in enumerate(input_strokes)
        ]
        self._new = [NewStroke(self, i, *self._stroke_data(d, f"new stroke {i}")) for i, d in enumerate(new_strokes)]
        if len(self._new) > self._max_strokes:
            raise AdjustmentError(f"{len(self._new)} new strokes; at most {self._max_strokes} are allowed")
        self._received = [len(s._segments) for s in self._new]  # by source index
        self._budget = SegmentBudget(
            self._frame, [s._segments for s in self._new], sum(len(s._segments) for s in self._input)
        )
        self._check_total(0)

    def _stroke_data(self, data: Mapping[str, Any], what: str) -> tuple[np.ndarray, float, float, tuple]:
        try:
            segments = np.array(data["segments"], dtype=np.float64)
            width, opacity, color = data["width"], data["opacity"], data["color"]
        except (KeyError, TypeError, ValueError) as exc:
            raise AdjustmentError(f"{what} is malformed: {exc}") from None
        if segments.ndim != 3 or segments.shape[1:] != (4, 2) or len(segments) == 0:
            raise AdjustmentError(f"{what} must have segments of shape (S >= 1, 4, 2), got {segments.shape}")
        if not np.all(np.isfinite(segments)):
            raise AdjustmentError(f"{what} has non-finite coordinates")
        width = check_number(width, f"{what} width")
        if width <= 0.0:
            raise AdjustmentError(f"{what} width must be > 0, got {width:g}")
        return segments, width, check_opacity(opacity), check_color(color, f"{what} color")

    @classmethod
    def from_payload(cls, payload: Mapping[str, Any], *, profile_fn: ProfileFn | None = None) -> AdjustableSketch:
        """The sketch described by ``sketch_payload``'s dict."""
        if not isinstance(payload, Mapping) or payload.get("version") != PAYLOAD_VERSION:
            raise AdjustmentError(f"not an adjustment payload of version {PAYLOAD_VERSION}")
        return cls(
            payload["canvas"],
            payload["new"],
            payload["input"],
            payload.get("profile"),
            max_strokes=payload.get("max_strokes", DEFAULT_MAX_STROKES),
            profile_fn=profile_fn,
        )

    @classmethod
    def from_sketch(
        cls, sketch: Sketch, input_profile: Mapping[str, Any] | None = None, *, profile_fn: ProfileFn | None = None
    ) -> AdjustableSketch:
        """The same as ``from_payload(sketch_payload(sketch, input_profile))`` (no sandbox)."""
        return cls.from_payload(sketch_payload(sketch, input_profile or {}), profile_fn=profile_fn)

    # The API adjustment code sees.

    @property
    def input_profile(self) -> dict[str, Any]:
        """The input strokes' style profile (plain numbers); a fresh copy on every read."""
        return plain_data(self._profile, "input_profile")

    @property
    def canvas(self) -> Canvas:
        """(x, y, width, height) of the canvas, user units."""
        return self._frame.canvas

    def new_strokes(self) -> list[NewStroke]:
        """The generated strokes still in the sketch, in drawing order."""
        return list(self._new)

    def input_strokes(self) -> list[InputStroke]:
        """Read-only views of every other stroke (the user's), in drawing order."""
        return list(self._input)

    def remove(self, stroke: NewStroke) -> None:
        """Delete a generated stroke."""
        self._own(stroke, "remove()")
        self._new.remove(stroke)
        stroke._state = "removed"

    def merge(self, first: NewStroke, second: NewStroke) -> NewStroke:
        """Append ``second`` to ``first`` (a straight piece joins them); returns ``first``.

        ``first`` keeps its place, width, opacity and colour; ``second`` is removed.
        """
        self._own(first, "merge()")
        self._own(second, "merge()")
        if first is second:
            raise AdjustmentError("merge() needs two different strokes")
        joined = ops.join_chains(first._segments, second._segments)
        joined = self._check_stroke(joined, first._source, "the merged stroke")
        self._check_total(len(joined) - len(first._segments) - len(second._segments))
        first._segments = joined
        self._new.remove(second)
        second._state = "merged into another stroke"
        return first

    def consolidate(self) -> list[NewStroke]:
        """Redraw the new strokes' ink as the few clean strokes an artist would have drawn.

        Their ink is rendered, its centre lines traced (joined through junctions by good
        continuation) and fitted with cubics (``adjust.consolidate``): the new strokes
        are replaced by strokes that lie within half a line width of the old ink, each
        as wide as its ink is thick. Returns the new strokes (all earlier ones are gone).
        """
        from autosketch.adjust.consolidate import consolidate_chains  # scipy, scikit-image, networkx

        live = list(self._new)
        if not live:
            return []
        artist = self._profile.get("width")
        made = consolidate_chains(
            [s._segments for s in live],
            [s._width for s in live],
            [s._opacity for s in live],
            [s._color for s in live],
            self._frame.canvas,
            artist_width=float(artist) if isinstance(artist, (int, float)) and artist > 0 else None,
        )
        if len(made) > self._max_strokes:
            raise AdjustmentError(f"consolidate() would make {len(made)} new strokes; at most {self._max_strokes}")
        replacements = []
        for stroke in made:
            source = live[stroke.source]._source
            segments = self._check_stroke(stroke.segments, source, "a consolidated stroke")
            width = min(self._frame.max_width, stroke.width)
            replacements.append(NewStroke(self, source, segments, width, stroke.opacity, stroke.color))
        self._check_total(sum(len(r._segments) for r in replacements) - sum(len(s._segments) for s in live))
        for old in live:
            old._state = "consolidated into new strokes"
        self._new = replacements
        return list(self._new)

    def new_profile(self) -> dict[str, Any]:
        """The style profile of the current new strokes (same keys as ``input_profile``)."""
        if self._profile_fn is None:
            raise AdjustmentError("new_profile() is not available in this run (the host gave no profile function)")
        return plain_data(dict(self._profile_fn(self.to_strokes())), "new_profile()")

    def log(self, message: object) -> None:
        """Note something for the run report (``print`` does the same)."""
        self._record(str(message))

    # The host's side.

    def _record(self, text: str) -> None:
        self._output += len(text)
        if self._output > MAX_OUTPUT_CHARS:
            raise AdjustmentError(f"the code printed or logged more than {MAX_OUTPUT_CHARS:,} characters")
        if len(self._log) < MAX_LOG_MESSAGES:
            cut = text if len(text) <= MAX_LOG_MESSAGE_CHARS else text[: MAX_LOG_MESSAGE_CHARS - 3] + "..."
            self._log.append(cut)
        else:
            self._dropped += 1

    def _own(self, stroke: object, what: str) -> None:
        if isinstance(stroke, InputStroke):
            raise AdjustmentError(INPUT_READ_ONLY)
        if not isinstance(stroke, NewStroke) or stroke._owner is not self:
            raise AdjustmentError(f"{what} takes strokes from sketch.new_strokes(), got {show(stroke)}")
        stroke._live()

    def _check_stroke(self, segments: np.ndarray, source: int, what: str) -> np.ndarray:
        """``segments`` for a changed stroke made from payload stroke ``source``, if within
        the canvas and the budget (``Frame.check_segments``, ``SegmentBudget.check_stroke``)."""
        segments = self._frame.check_segments(segments, what)
        self._budget.check_stroke(len(segments), self._received[source], what)
        return segments

    def _check_total(self, extra: int) -> None:
        self._budget.check_total(sum(len(s._segments) for s in self._new) + extra)

    def _split(self, stroke: NewStroke, at: float) -> tuple[NewStroke, NewStroke]:
        if len(self._new) + 1 > self._max_strokes:
            raise AdjustmentError(f"split() would make more than {self._max_strokes} new strokes")
        parts = ops.split_chain(stroke._segments, at)
        if parts is None:
            raise AdjustmentError("cannot split a stroke of zero length")
        halves = tuple(
            NewStroke(self, stroke._source, part, stroke._width, stroke._opacity, stroke._color) for part in parts
        )
        self._check_total(1)
        index = self._new.index(stroke)
        self._new[index : index + 1] = halves
        stroke._state = "split"
        return halves  # type: ignore[return-value]

    @property
    def messages(self) -> list[str]:
        """What the code logged and printed (capped; see MAX_LOG_MESSAGES)."""
        extra = [f"({self._dropped} more messages not kept)"] if self._dropped else []
        return self._log + extra

    def to_strokes(self) -> tuple[Stroke, ...]:
        """The current new strokes as generated ``Stroke``s."""
        return tuple(
            Stroke(s._segments, width=s._width, opacity=s._opacity, color=s._color, origin="generated")
            for s in self._new
        )

    def result(self) -> dict[str, Any]:
        """The new strokes and the log as plain data (what ``apply_payload`` reads)."""
        return {
            "version": PAYLOAD_VERSION,
            "strokes": [
                {
                    "source": s._source,
                    "segments": s._segments.tolist(),
                    "width": s._width,
                    "opacity": s._opacity,
                    "color": list(s._color),
                }
                for s in self._new
            ],
            "log": self.messages,
        }

    def __repr__(self) -> str:
        return f"AdjustableSketch(<{len(self._new)} new strokes>, <{len(self._input)} input strokes>)"


__all__ = [
    "API_REFERENCE",
    "AdjustableSketch",
    "DEFAULT_MAX_STROKES",
    "DETAIL_STEP_FRAC",
    "INPUT_READ_ONLY",
    "InputStroke",
    "MAX_SEGMENTS_PER_STROKE",
    "MAX_TOTAL_SEGMENTS",
    "MAX_WIDTH_FRACTION",
    "NewStroke",
    "POINT_MARGIN",
    "SKELETON",
    "SegmentBudget",
    "apply_payload",
    "assemble",
    "basic_profile",
    "derived_strokes",
    "is_adjustable",
    "plain_data",
    "sketch_payload",
    "with_unclipped_input",
]

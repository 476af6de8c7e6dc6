"""The one data model: ``Stroke``, ``FilledShape`` and ``Sketch`` (numpy, torch-free).

Coordinates are the SVG root's user units (the ``viewBox`` space) after every
transform has been applied; widths are full drawn widths in those units. The
rasterizer maps them to pixels of a render size (``autosketch.raster.canvas``).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from autosketch.geometry.bezier import cubic_bbox, cubic_points, polyline_length, resample_polyline
from autosketch.geometry.clip import clip_chain
from autosketch.limits import MAX_RENDER_SIZE

Origin = Literal["input", "generated"]
RGB = tuple[float, float, float]

# Points sampled per cubic segment when a stroke is flattened for length or resampling.
_FLATTEN_SAMPLES = 16


def _frozen_segments(segments: np.ndarray, what: str) -> np.ndarray:
    arr = np.array(segments, dtype=np.float64)  # a private copy, so freezing it is safe
    if arr.ndim != 3 or arr.shape[1:] != (4, 2) or arr.shape[0] == 0:
        raise ValueError(f"{what} must have shape (S>0, 4, 2), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what} has non-finite coordinates")
    arr.setflags(write=False)
    return arr


def _check_unit(value: float, what: str) -> float:
    value = float(value)
    if not 0.0 <= value <= 1.0:
        raise ValueError(f"{what} must be in [0, 1], got {value}")
    return value


@dataclass(frozen=True, eq=False)
class Stroke:
    """One stroked path: a chain of cubic Bézier segments and how it is drawn.

    Attributes:
        segments: (S, 4, 2) float64 control points, user units, read-only.
        width: full stroke width in user units (> 0).
        opacity: stroke opacity in [0, 1] (stroke-opacity times element opacities).
        color: stroke colour as (r, g, b) in [0, 1].
        origin: ``"input"`` for the user's strokes, ``"generated"`` for ours.
        element_index: document-order index of the SVG element it was read from, or
            None for a stroke that is not in any document yet.
    """

    segments: np.ndarray
    width: float = 1.0
    opacity: float = 1.0
    color: RGB = (0.0, 0.0, 0.0)
    origin: Origin = "input"
    element_index: int | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "segments", _frozen_segments(self.segments, "Stroke.segments"))
        if not (np.isfinite(self.width) and self.width > 0):
            raise ValueError(f"Stroke.width must be a positive finite number, got {self.width}")
        object.__setattr__(self, "width", float(self.width))
        object.__setattr__(self, "opacity", _check_unit(self.opacity, "Stroke.opacity"))
        color = tuple(_check_unit(c, "Stroke.color component") for c in self.color)
        if len(color) != 3:
            raise ValueError(f"Stroke.color must be (r, g, b), got {self.color}")
        object.__setattr__(self, "color", color)
        if self.origin not in ("input", "generated"):
            raise ValueError(f"Stroke.origin must be 'input' or 'generated', got {self.origin!r}")

    @classmethod
    def from_polyline(cls, points: np.ndarray, **attributes) -> Stroke:
        """A stroke of straight pieces through ``points``: (P >= 2, 2)."""
        pts = np.asarray(points, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2:
            raise ValueError(f"points must have shape (P>=2, 2), got {pts.shape}")
        a, b = pts[:-1], pts[1:]
        segs = np.stack([a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b], axis=1)
        return cls(segs, **attributes)

    @property
    def num_segments(self) -> int:
        return int(self.segments.shape[0])

    def points(self, samples_per_segment: int = _FLATTEN_SAMPLES) -> np.ndarray:
        """Points along the stroke: (S * samples_per_segment + 1, 2)."""
        return cubic_points(self.segments, samples_per_segment)

    def length(self) -> float:
        """Arc length in user units (flattened, relative error well under 1e-3); exactly 0
        for a dot (every control point the same: its flattened points differ only by
        rounding)."""
        if not np.ptp(self.segments.reshape(-1, 2), axis=0).any():
            return 0.0
        return polyline_length(self.points())

    def resample(self, step: float) -> np.ndarray:
        """Points every ``step`` user units along the stroke: (Q, 2)."""
        return resample_polyline(self.points(), step)

    def bbox(self) -> tuple[float, float, float, float]:
        """Exact bounds of the centre line: (xmin, ymin, xmax, ymax)."""
        return cubic_bbox(self.segments)

    def replace(self, **changes) -> Stroke:
        """A copy with some attributes changed (value semantics)."""
        return dataclasses.replace(self, **changes)

    def to_d(self, precision: int = 3) -> str:
        """SVG path data of the chain: ``M x y C ...`` (a new M where segments don't meet)."""
        fmt = f"{{:.{precision}f}}"

        def pt(p: np.ndarray) -> str:
            return f"{_trim(fmt.format(p[0]))} {_trim(fmt.format(p[1]))}"

        starts, ends = self.segments[1:, 0], self.segments[:-1, 3]
        # np.allclose(end, start, atol=10**-precision) for every joint at once.
        meets = np.all(np.abs(ends - starts) <= 10.0**-precision + 1e-5 * np.abs(starts), axis=1)
        parts: list[str] = []
        for index, seg in enumerate(self.segments):
            if index == 0 or not meets[index - 1]:
                parts.append(f"M{pt(seg[0])}")
            parts.append(f"C{pt(seg[1])} {pt(seg[2])} {pt(seg[3])}")
        return " ".join(parts)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Stroke):
            return NotImplemented
        return np.array_equal(self.segments, other.segments) and (
            self.width,
            self.opacity,
            self.color,
            self.origin,
            self.element_index,
        ) == (other.width, other.opacity, other.color, other.origin, other.element_index)

    __hash__ = None  # type: ignore[assignment]  # mutable-looking arrays: not hashable

    def __repr__(self) -> str:
        return (
            f"Stroke(<{self.num_segments} segments>, width={self.width:g}, opacity={self.opacity:g}, "
            f"color={self.color}, origin={self.origin!r}, element_index={self.element_index})"
        )


def _trim(number: str) -> str:
    """'1.500' -> '1.5', '2.000' -> '2', '-0.000' -> '0'."""
    if "." in number:
        number = number.rstrip("0").rstrip(".")
    return "0" if number in ("-0", "") else number


@dataclass(frozen=True, eq=False)
class FilledShape:
    """A filled region that is not a stroke (kept in the output and drawn in previews).

    Attributes:
        subpaths: tuple of (S, 4, 2) float64 closed cubic chains, user units.
        color: fill colour (r, g, b) in [0, 1].
        opacity: fill opacity in [0, 1].
        even_odd: True for ``fill-rule: evenodd``, else nonzero.
        element_index: document-order index of the SVG element.
    """

    subpaths: tuple[np.ndarray, ...]
    color: RGB = (0.0, 0.0, 0.0)
    opacity: float = 1.0
    even_odd: bool = False
    element_index: int | None = None

    def __post_init__(self) -> None:
        subpaths = tuple(_frozen_segments(s, "FilledShape subpath") for s in self.subpaths)
        if not subpaths:
            raise ValueError("FilledShape needs at least one subpath")
        object.__setattr__(self, "subpaths", subpaths)
        object.__setattr__(self, "opacity", _check_unit(self.opacity, "FilledShape.opacity"))


@dataclass(frozen=True)
class ViewBox:
    """The root user-space rectangle: x, y, width, height (user units)."""

    x: float
    y: float
    width: float
    height: float

    def __post_init__(self) -> None:
        values = (self.x, self.y, self.width, self.height)
        if not all(np.isfinite(v) for v in values) or self.width <= 0 or self.height <= 0:
            raise ValueError(f"viewBox must be finite with positive size, got {values}")

    @property
    def diagonal(self) -> float:
        return float(np.hypot(self.width, self.height))


@dataclass(frozen=True)
class SVGSource:
    """The original document text, kept so that writing can copy it verbatim."""

    text: str
    encoding: str = "utf-8"


@dataclass(frozen=True, eq=False)
class Sketch:
    """A vector sketch: its canvas, strokes, fills and (if read from a file) its document.

    Attributes:
        viewbox: the canvas rectangle in user units.
        strokes: every stroke, input and generated, in drawing order.
        fills: filled shapes that are not strokes.
        source: the document the sketch was read from, or None.
    """

    viewbox: ViewBox
    strokes: tuple[Stroke, ...] = ()
    fills: tuple[FilledShape, ...] = ()
    source: SVGSource | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "strokes", tuple(self.strokes))
        object.__setattr__(self, "fills", tuple(self.fills))

    @property
    def input_strokes(self) -> tuple[Stroke, ...]:
        return tuple(s for s in self.strokes if s.origin == "input")

    @property
    def generated_strokes(self) -> tuple[Stroke, ...]:
        return tuple(s for s in self.strokes if s.origin == "generated")

    def with_strokes(self, strokes) -> Sketch:
        """A copy whose strokes are ``strokes`` (same canvas, fills and document)."""
        return dataclasses.replace(self, strokes=tuple(strokes))

    def with_generated(self, strokes) -> Sketch:
        """A copy with ``strokes`` appended as new generated strokes (not in the document yet)."""
        new = tuple(s.replace(origin="generated", element_index=None) for s in strokes)
        return self.with_strokes(self.strokes + new)

    def on_canvas(self) -> Sketch:
        """A copy whose strokes are clipped to what can put ink on the canvas (``canvas_runs``).

        A stroke cut by the boundary becomes several strokes with its attributes, and one
        wholly off the canvas is gone. Geometry far beyond the canvas (a line to 1e7 on a
        100-unit canvas) then costs the samplers and rasterizers nothing. The document
        (``source``) is unchanged.
        """
        return self.with_strokes([run for stroke in self.strokes for run in canvas_runs(stroke, self.viewbox)])

    def bbox(self) -> tuple[float, float, float, float] | None:
        """Bounds of all stroke centre lines, or None without strokes."""
        if not self.strokes:
            return None
        boxes = np.array([s.bbox() for s in self.strokes])
        return (
            float(boxes[:, 0].min()),
            float(boxes[:, 1].min()),
            float(boxes[:, 2].max()),
            float(boxes[:, 3].max()),
        )


def canvas_runs(stroke: Stroke, viewbox: ViewBox) -> list[Stroke]:
    """The parts of ``stroke`` that can put ink on ``viewbox``, each a stroke with its attributes.

    The parts of its centre line within its own width of the viewBox (its ink and round caps
    reach half that), found to within one pixel of the largest render: ``[stroke]`` itself
    when it lies wholly inside, ``[]`` when wholly off the canvas. Every sampler's work then
    grows with the canvas, never with how far a stroke reaches (see ``Sketch.on_canvas``).
    """
    v = viewbox
    box = (v.x - stroke.width, v.y - stroke.width, v.x + v.width + stroke.width, v.y + v.height + stroke.width)
    hull = stroke.segments.reshape(-1, 2)  # a cubic lies within its control points' hull
    if _within((*hull.min(axis=0), *hull.max(axis=0)), box):
        return [stroke]
    tolerance = max(stroke.width, max(v.width, v.height) / MAX_RENDER_SIZE)
    return [stroke.replace(segments=run) for run in clip_chain(stroke.segments, box, tolerance)]


def _within(inner: tuple[float, float, float, float], outer: tuple[float, float, float, float]) -> bool:
    """True when box ``inner`` lies inside box ``outer`` (both (xmin, ymin, xmax, ymax))."""
    return inner[0] >= outer[0] and inner[1] >= outer[1] and inner[2] <= outer[2] and inner[3] <= outer[3]

"""``StyleProfile``: how a set of strokes is drawn, per stroke and as distributions.

``StyleProfile.measure(strokes, viewbox)`` measures every stroke of positive length
(a zero-length stroke, a dot, has no extent to measure; the bench skips those too,
``measure.ink.measured``). ``indices`` says which of the given strokes each row is.

Per-stroke arrays, shape (N,) unless said otherwise:

- ``width``: full stroke width, user units (``width_rel``: / canvas diagonal);
- ``opacity``: in [0, 1]; ``color``: (N, 3) rgb in [0, 1];
- ``darkness``: opacity * (1 - max(r, g, b)), 1 for opaque black (``measure.stats``);
- ``length``: arc length, user units (``length_rel``: / canvas diagonal);
- ``curvature``: mean absolute turning per unit length times the canvas diagonal
  (scale-free: 0 for a straight line, diag / r for an arc of radius r);
- ``wobble``: RMS distance from a moving average, % of the diagonal, and
  ``cornerness``: share of the turning done at sharp corners, in [0, 1]: exactly the
  reference scorer's definitions (``bench/score.py``, ported in ``measure.shape``);
- ``tremor``: RMS distance from a 3-point moving average away from sharp corners, % of
  the diagonal: the hand's tremor in ``wobble`` without the corners and the bend of
  small curves (``measure.shape.tremor``);
- ``segments``: cubic segments in the stroke (a property of the representation).

``curvature``, ``wobble``, ``tremor`` and ``cornerness`` are measured on points
``STYLE_STEP_FRAC * diag`` apart (the reference's sampling). A stroke too short to
show them (fewer than ``MIN_CURVATURE_POINTS`` resp. ``MIN_SHAPE_POINTS`` such points)
has NaN there and is left out of their statistics, as the reference leaves it out.

``summary()`` is a dict of plain JSON values; adjustment code reads it as
``sketch.input_profile``. Its keys (stable):

==================  ========================================================
key                 value
==================  ========================================================
``width``           median stroke width, user units (also ``width_q25``,
                    ``width_q75``)
``width_rel``       median width / canvas diagonal
``width_px``        median width in pixels when the canvas is rendered with its
                    longer side ``RENDER_SIZE`` (512) pixels
``opacity``         median opacity (``opacity_q25``, ``opacity_q75``)
``darkness``        median darkness (``darkness_q25``, ``darkness_q75``)
``color``           per-channel median colour, ``[r, g, b]`` in [0, 1]
``length``          median stroke length, user units (``length_q25``,
                    ``length_q75``); ``length_rel``: median / canvas diagonal
``curvature``       median curvature (``curvature_q25``, ``curvature_q75``)
``wobble``          median wobble, % of diagonal (``wobble_q25``, ``wobble_q75``)
``tremor``          median tremor, % of diagonal (``tremor_q25``, ``tremor_q75``)
``cornerness``      median cornerness (``cornerness_q25``, ``cornerness_q75``)
``stroke_count``    number of strokes measured (N)
``ink_length``      total stroke length, user units; ``ink_length_rel``: / diag
``density``         ink length / sqrt(drawing box area), see ``density``
``detail``          strokes per canvas-diagonal of drawing extent, see ``detail``
``segments``        mean cubic segments per stroke
``bbox``            drawing box of these strokes' centre lines,
                    ``[xmin, ymin, xmax, ymax]``, user units
``diag``            canvas (viewBox) diagonal, user units
==================  ========================================================

A median of a shape statistic with no measurable stroke is 0.0 (as in
``measure.stats``); every other value is always finite.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from autosketch.errors import InputError
from autosketch.geometry.bezier import cubic_bbox
from autosketch.measure.ink import INK_STEP_FRAC, measured, stroke_ink
from autosketch.measure.shape import (
    STYLE_STEP_FRAC,
    respaced,
    stroke_cornerness,
    stroke_curvature,
    stroke_tremor,
    stroke_wobble,
)
from autosketch.measure.stats import darkness
from autosketch.sketch import Stroke, ViewBox

# Widths in pixels are given for a render whose longer side is this many pixels.
RENDER_SIZE = 512
# The drawing box's shorter side counts as at least this fraction of its longer side
# in ``density``, so that a drawing of one straight line has a finite density (the
# density of ink spread over a thin band 5 % as wide as it is long).
MIN_BOX_ASPECT = 0.05
# A drawing box diagonal never counts as less than this fraction of the canvas
# diagonal in ``detail`` (one tiny stroke is not "infinitely detailed").
MIN_EXTENT_FRAC = 0.01

# Strokes whose shape (curvature, wobble, tremor, cornerness) is measured, at most: an
# evenly spaced sample of this many (the rest are NaN, as too-short strokes are) puts
# each quantile within about 1/sqrt(1024) ~ 3 % of the statistic's spread, under the
# 0.05 noise floors the comparisons use, and keeps a 20,000-stroke sketch to seconds.
MAX_SHAPE_STROKES = 1024

# Profiles remembered by ``StyleProfile.measure`` (input and new strokes of a few rounds).
_REMEMBERED = 8
_MEASURED: OrderedDict[tuple, tuple[tuple[Stroke, ...], StyleProfile]] = OrderedDict()

# Per-stroke properties that ``values`` / ``quantiles`` accept (colour is (N, 3)).
PER_STROKE = (
    "width",
    "width_rel",
    "opacity",
    "darkness",
    "color",
    "length",
    "length_rel",
    "curvature",
    "wobble",
    "tremor",
    "cornerness",
    "segments",
)
# Properties whose q25 / median / q75 are in the summary.
_QUARTILE_KEYS = ("width", "opacity", "darkness", "length", "curvature", "wobble", "tremor", "cornerness")
# Quantiles reported as ``<key>_q25`` and ``<key>_q75``.
_QUARTILES = (0.25, 0.75)


def _frozen(values, dtype=np.float64) -> np.ndarray:
    array = np.array(values, dtype=dtype)
    array.setflags(write=False)
    return array


@dataclass(frozen=True, eq=False)
class StyleProfile:
    """The measured style of a stroke set (see the module docstring for each field).

    Attributes:
        viewbox: the canvas the strokes were measured on.
        indices: (N,) int, position of each measured stroke in the given sequence.
        width, opacity, darkness, length, curvature, wobble, tremor, cornerness: (N,) float64.
        color: (N, 3) float64 rgb in [0, 1].
        segments: (N,) int64 cubic segments per stroke.
        bbox: (xmin, ymin, xmax, ymax) of the strokes' centre lines, user units.
    """

    viewbox: ViewBox
    indices: np.ndarray
    width: np.ndarray
    opacity: np.ndarray
    color: np.ndarray
    darkness: np.ndarray
    length: np.ndarray
    curvature: np.ndarray
    wobble: np.ndarray
    tremor: np.ndarray
    cornerness: np.ndarray
    segments: np.ndarray
    bbox: tuple[float, float, float, float]

    # ----- measurement -------------------------------------------------------------

    @classmethod
    def measure(cls, strokes: Sequence[Stroke], viewbox: ViewBox) -> StyleProfile:
        """Measure ``strokes`` drawn on ``viewbox``.

        Strokes are immutable, so the profile of the same stroke objects on the same
        canvas is remembered (the last ``_REMEMBERED`` of them): stage 2 measures the
        unchanged input every round.

        Raises:
            InputError: no stroke has positive length (nothing to measure).
        """
        key = (viewbox, tuple(id(s) for s in strokes))
        if key in _MEASURED:
            _MEASURED.move_to_end(key)
            return _MEASURED[key][1]
        profile = cls._measure(strokes, viewbox)
        _MEASURED[key] = (tuple(strokes), profile)  # holding the strokes keeps their ids unique
        while len(_MEASURED) > _REMEMBERED:
            _MEASURED.popitem(last=False)
        return profile

    @classmethod
    def _measure(cls, strokes: Sequence[Stroke], viewbox: ViewBox) -> StyleProfile:
        lengths = [s.length() for s in strokes]
        picked = [(i, s) for i, s in enumerate(strokes) if lengths[i] > 0.0]
        if not picked:
            what = "no strokes" if len(strokes) == 0 else f"{len(strokes)} strokes, none of positive length"
            raise InputError(f"cannot measure a style profile: {what}")
        diag = viewbox.diagonal
        shaped = set(np.linspace(0, len(picked) - 1, min(len(picked), MAX_SHAPE_STROKES)).round().astype(int).tolist())
        unmeasured = (np.nan,) * 4
        shapes = [stroke_shape(stroke, diag) if k in shaped else unmeasured for k, (_, stroke) in enumerate(picked)]
        x0, y0, x1, y1 = cubic_bbox(np.concatenate([stroke.segments for _, stroke in picked]))
        bbox = (float(x0), float(y0), float(x1), float(y1))
        chosen = [stroke for _, stroke in picked]
        return cls(
            viewbox=viewbox,
            indices=_frozen([i for i, _ in picked], np.int64),
            width=_frozen([s.width for s in chosen]),
            opacity=_frozen([s.opacity for s in chosen]),
            color=_frozen([s.color for s in chosen]).reshape(-1, 3),
            darkness=_frozen([darkness(s) for s in chosen]),
            length=_frozen([lengths[i] for i, _ in picked]),
            curvature=_frozen([shape[0] for shape in shapes]),
            wobble=_frozen([shape[1] for shape in shapes]),
            tremor=_frozen([shape[2] for shape in shapes]),
            cornerness=_frozen([shape[3] for shape in shapes]),
            segments=_frozen([s.num_segments for s in chosen], np.int64),
            bbox=bbox,
        )

    # ----- derived values ----------------------------------------------------------

    @property
    def diag(self) -> float:
        """Canvas diagonal, user units."""
        return self.viewbox.diagonal

    @property
    def stroke_count(self) -> int:
        return int(len(self.indices))

    @property
    def width_rel(self) -> np.ndarray:
        """(N,) widths / canvas diagonal."""
        return self.width / self.diag

    @property
    def length_rel(self) -> np.ndarray:
        """(N,) lengths / canvas diagonal."""
        return self.length / self.diag

    @property
    def ink_length(self) -> float:
        """Total stroke length, user units."""
        return float(self.length.sum())

    @property
    def density(self) -> float:
        """Ink length / sqrt(area of the drawing box): scale-free, higher is denser.

        The drawing box is the strokes' centre-line bbox; its shorter side counts as at
        least ``MIN_BOX_ASPECT`` times its longer side. The outline of a square scores
        4, a square with its two diagonals about 6.8.
        """
        w, h = self.bbox[2] - self.bbox[0], self.bbox[3] - self.bbox[1]
        longer = max(w, h)
        w, h = max(w, MIN_BOX_ASPECT * longer), max(h, MIN_BOX_ASPECT * longer)
        area = w * h
        return float(self.ink_length / np.sqrt(area)) if area > 0 else 0.0

    @property
    def detail(self) -> float:
        """Level of detail: strokes per canvas-diagonal of drawing extent.

        ``stroke_count * diag / drawing_box_diagonal``: the strokes there would be if the
        drawing were scaled to span the canvas. Ten strokes filling the canvas score
        about 10; the same ten drawn in a quarter of it, 20. The drawing box diagonal
        counts as at least ``MIN_EXTENT_FRAC * diag``.
        """
        extent = float(np.hypot(self.bbox[2] - self.bbox[0], self.bbox[3] - self.bbox[1]))
        return float(self.stroke_count * self.diag / max(extent, MIN_EXTENT_FRAC * self.diag))

    @property
    def width_px(self) -> np.ndarray:
        """(N,) widths in pixels of a render whose longer side is ``RENDER_SIZE`` pixels."""
        return self.width * RENDER_SIZE / max(self.viewbox.width, self.viewbox.height)

    # ----- access ------------------------------------------------------------------

    def values(self, name: str) -> np.ndarray:
        """The per-stroke array ``name`` (one of ``PER_STROKE``): (N,), colour (N, 3).

        Shape statistics have NaN for strokes too short to measure them.

        Raises:
            InputError: ``name`` is not a per-stroke property.
        """
        if name not in PER_STROKE:
            raise InputError(f"unknown per-stroke property {name!r}; choose one of {', '.join(PER_STROKE)}")
        return np.asarray(getattr(self, name))

    def quantiles(self, name: str, qs: Sequence[float] | float) -> np.ndarray:
        """Quantiles of a per-stroke property over its measured strokes (NaN left out).

        Args:
            name: one of ``PER_STROKE``.
            qs: quantile levels in [0, 1] (a scalar gives a scalar-shaped result).

        Returns:
            ``np.quantile``'s shape: (len(qs),), or (len(qs), 3) for colour; NaN where
            no stroke measures the property.

        Raises:
            InputError: unknown ``name`` or a level outside [0, 1].
        """
        levels = np.asarray(qs, dtype=np.float64)
        if not np.all((levels >= 0.0) & (levels <= 1.0)):
            raise InputError(f"quantile levels must be in [0, 1], got {qs!r}")
        data = self.values(name).astype(np.float64)
        if data.ndim == 2:
            return np.quantile(data, levels, axis=0)
        finite = data[np.isfinite(data)]
        if finite.size == 0:
            return np.full(levels.shape, np.nan)
        return np.quantile(finite, levels)

    def _median(self, name: str) -> float:
        value = float(self.quantiles(name, 0.5))
        return value if np.isfinite(value) else 0.0

    def summary(self) -> dict:
        """Plain JSON numbers (keys in the module docstring)."""
        out: dict = {}
        for key in _QUARTILE_KEYS:
            out[key] = self._median(key)
            for q in _QUARTILES:
                value = float(self.quantiles(key, q))
                out[f"{key}_q{round(q * 100)}"] = value if np.isfinite(value) else 0.0
            if key == "width":
                out["width_rel"] = out["width"] / self.diag
                out["width_px"] = out["width"] * RENDER_SIZE / max(self.viewbox.width, self.viewbox.height)
            if key == "length":
                out["length_rel"] = out["length"] / self.diag
        out["color"] = [float(c) for c in np.median(self.color, axis=0)]
        out.update(
            stroke_count=self.stroke_count,
            ink_length=self.ink_length,
            ink_length_rel=self.ink_length / self.diag,
            density=self.density,
            detail=self.detail,
            segments=float(self.segments.mean()),
            bbox=[float(v) for v in self.bbox],
            diag=self.diag,
        )
        return out

    def __repr__(self) -> str:
        s = self.summary()
        return (
            f"StyleProfile(<{s['stroke_count']} strokes>, width={s['width']:.3g}, opacity={s['opacity']:.3g}, "
            f"curvature={s['curvature']:.3g}, wobble={s['wobble']:.3g}, cornerness={s['cornerness']:.3g}, "
            f"density={s['density']:.3g}, detail={s['detail']:.3g})"
        )


def stroke_shape(stroke: Stroke, diag: float) -> tuple[float, float, float, float]:
    """(curvature, wobble, tremor, cornerness) of one stroke; NaN if too short (a dot of no
    length included: stage 2 can shrink a new stroke to one).

    The stroke is sampled as the bench samples ink (``measure.ink.stroke_ink``) and respaced
    to points ``STYLE_STEP_FRAC * diag`` apart, as the reference does before wobble and
    cornerness.
    """
    if not measured([stroke]):
        return (np.nan, np.nan, np.nan, np.nan)
    points = respaced(stroke_ink(stroke, INK_STEP_FRAC * diag), STYLE_STEP_FRAC * diag)
    return (
        stroke_curvature(points, diag), stroke_wobble(points, diag), stroke_tremor(points, diag),
        stroke_cornerness(points, diag),
    )  # fmt: skip

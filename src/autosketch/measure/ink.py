"""Ink samples: the points along strokes that every bench score is measured on.

The reference scorer's rule (``bench/score.py``, which reads files with svgelements):
a drawn element of length ``L`` is sampled at ``n = max(2, floor(L / step))`` points
``Path(e).point(i / (n - 1))``, its two end points included, with ``step = step_frac *
diag``. svgelements hands each segment a share of the positions in proportion to its
length and places a position inside a segment by the segment's own parameter: Bézier
``t`` for a cubic or quadratic (not its arc length: where a curve speeds up, samples
spread), the angle for an arc, the distance for a line. ``stroke_ink`` does the same
on our segments (lines and quadratics are exact cubics, so their ``t`` is theirs; arcs
are recognised by ``geometry.bezier.circular_arcs``). Keeping the rule, not just the
step, matters: cornerness (see ``measure.stats``) moves by up to 0.2 when samples fall
elsewhere along a polyline, and a median by up to 0.1 (om_giraffe's partial) when
curves are sampled by arc length instead.

What the reference calls a stroke is a drawn element, on the canvas: ``ink_strokes``
gives a sketch's strokes that way.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np

from autosketch.geometry.bezier import bernstein, circular_arcs, cubic_lengths, rotated
from autosketch.sketch import Sketch, Stroke, canvas_runs

# Ink is sampled every INK_STEP_FRAC * diagonal along each stroke (the reference's step).
INK_STEP_FRAC = 0.004
# Fewest samples on a stroke of positive length: its two end points.
MIN_SAMPLES = 2
# Width (user units) of the ink of an element that is filled but not stroked: the SVG
# initial stroke-width, which is what the reference reads for such an element (it
# scores every shape as a stroke; OpenMoji draws some lines as filled outlines).
FILL_INK_WIDTH = 1.0
# Colour and opacity of that ink: the reference's black for a shape without stroke paint.
FILL_INK_COLOR = (0.0, 0.0, 0.0)
FILL_INK_OPACITY = 1.0


def measured(strokes: Iterable[Stroke]) -> list[Stroke]:
    """The strokes that have ink to sample: those of positive length.

    A zero-length stroke (a dot) has no extent to sample; the reference skips such
    elements entirely (they count neither as ink nor as strokes), and so do we.
    """
    return [stroke for stroke in strokes if stroke.length() > 0.0]


def ink_count(length: float, step: float) -> int:
    """Samples the reference takes along a stroke ``length`` long (both in user units)."""
    return max(MIN_SAMPLES, int(length / step))


def stroke_ink(stroke: Stroke, step: float) -> np.ndarray:
    """Samples along one stroke of positive length, by the reference's rule: (n, 2), user units.

    Args:
        stroke: the stroke; its length must be positive (see ``measured``).
        step: the nominal spacing in user units (> 0).
    """
    if not step > 0.0:
        raise ValueError(f"step must be positive, got {step}")
    segments = stroke.segments
    is_arc, centre, sweep = circular_arcs(segments)
    arc_lengths = np.linalg.norm(segments[:, 0] - centre, axis=1) * np.abs(sweep)  # exact, as svgelements'
    lengths = np.where(is_arc, arc_lengths, cubic_lengths(segments))
    length = float(lengths.sum())
    if not length > 0.0:
        raise ValueError(f"cannot sample a zero-length stroke: {stroke!r}")
    count = ink_count(length, step)
    positions = np.arange(count) / (count - 1)
    shares = lengths / length
    ends = np.cumsum(shares)  # running sums, as svgelements adds them
    starts = np.concatenate([[0.0], ends[:-1]])
    # The first segment that ends at or after the position, as svgelements picks it.
    index = np.minimum(np.searchsorted(ends, positions, side="left"), len(segments) - 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        local = np.where(shares[index] > 0.0, (positions - starts[index]) / shares[index], 0.0)
    local = np.clip(local, 0.0, 1.0)
    chosen = segments[index]
    points = np.einsum("nk,nkd->nd", bernstein(local), chosen)
    on_arc = is_arc[index]
    if on_arc.any():
        hub = centre[index][on_arc]
        points[on_arc] = hub + rotated(chosen[on_arc, 0] - hub, local[on_arc] * sweep[index][on_arc])
    points[0], points[-1] = segments[0, 0], segments[-1, 3]
    return points


def ink_points(strokes: Sequence[Stroke], diag: float, step_frac: float = INK_STEP_FRAC) -> np.ndarray:
    """All ink samples of ``strokes``, stroke after stroke: (P, 2), user units.

    Args:
        strokes: the strokes; zero-length ones contribute nothing.
        diag: the canvas diagonal in user units (the scale of every bench score).
        step_frac: sample spacing as a fraction of ``diag``.

    Returns:
        (P, 2) float64; (0, 2) when no stroke has length.
    """
    step = step_frac * diag
    pieces = [stroke_ink(stroke, step) for stroke in measured(strokes)]
    return np.concatenate(pieces) if pieces else np.zeros((0, 2))


def ink_strokes(sketch: Sketch) -> list[Stroke]:
    """A sketch's ink as the reference scorer reads the file: one stroke per drawn element.

    - The strokes read from one element (its subpaths: consecutive strokes with the
      same ``element_index``) are one stroke, their segments one after another: the
      reference samples an element as one path (the jump between subpaths takes no
      samples) and counts it once in each median.
    - An element that is filled but not stroked is its outline (the fill's subpaths),
      drawn FILL_INK_WIDTH wide in opaque black. The width ignores the element's
      transform and any ``stroke-width`` it carries, which the reference would read.
    - Coordinates are taken from the viewBox's top-left corner: the reference reads
      points in the viewport, where svgelements puts the viewBox's origin at (0, 0),
      so two sketches whose viewBoxes start at different places (a bench case's partial
      and its variants) are compared on their canvases.
    - Only what can put ink on the canvas is sampled (``autosketch.sketch.canvas_runs``): an element
      reaching far beyond it (a line to 1e7 on a 256-unit canvas) costs what its part
      on the canvas costs, and one wholly off the canvas is no stroke.

    Strokes that are in no document yet (``element_index`` None) are each their own.
    The order is the document's; strokes and fills without an element come last.

    Returns:
        The strokes of positive length, in canvas coordinates.
    """
    stroked = {stroke.element_index for stroke in sketch.strokes if stroke.element_index is not None}
    outlines = [
        Stroke(
            np.concatenate(fill.subpaths),
            width=FILL_INK_WIDTH,
            opacity=FILL_INK_OPACITY,
            color=FILL_INK_COLOR,
            element_index=fill.element_index,
        )
        for fill in sketch.fills
        if fill.element_index not in stroked
    ]
    groups: list[list[Stroke]] = []
    for stroke in [*sketch.strokes, *outlines]:
        runs = canvas_runs(stroke, sketch.viewbox)
        if not runs:
            continue
        index = stroke.element_index
        if groups and index is not None and groups[-1][0].element_index == index:
            groups[-1].extend(runs)
        else:
            groups.append(runs)
    merged = [
        group[0] if len(group) == 1 else group[0].replace(segments=np.concatenate([s.segments for s in group]))
        for group in groups
    ]
    merged.sort(key=lambda stroke: (stroke.element_index is None, stroke.element_index or 0))  # stable
    origin = np.array([sketch.viewbox.x, sketch.viewbox.y])
    return [stroke.replace(segments=stroke.segments - origin) for stroke in measured(merged)]

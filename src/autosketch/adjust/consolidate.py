"""Consolidation: stage 1's soup of short, overlapping strokes -> the strokes an artist drew.

``consolidate_chains`` renders the new strokes alone (their darkness, each stroke once),
takes their ink, extracts its centre lines (``geometry.centerline``: skeleton, skeleton
graph, spur pruning, good continuation through junctions) and fits cubic Béziers to each
within a quarter of a line width. The centre lines lie inside the ink, so the result
draws what stage 1 drew, in fewer, longer, cleaner strokes (the job StrokeAggregator,
Liu et al. 2018, solves for raw overlapping strokes).

Each new object (``adjust.objects``: a connected group of new strokes) is consolidated
on its own, and every length is derived from its line width ``w`` (its strokes'
length-weighted median width), never from the whole drawing's: a small figure drawn in
thin lines is judged by its own lines, not by a big object's thick ones:

- the ink is rendered with ``PIXELS_PER_WIDTH`` pixels across a line (so a one-pixel
  error is a fraction of a width), the picture's longer side within ``MIN_SIDE`` ..
  ``MAX_SIDE`` pixels (where ``MAX_SIDE`` leaves fewer pixels across a line, every width
  is drawn scaled up to give it that many, and the consolidated widths are scaled back);
- a pixel is ink where it is at least half as dark as one stroke of the new strokes'
  median opacity (a lone stroke keeps its drawn width: its edge is at half coverage;
  strokes much fainter than the rest count only where they overlap others);
- gaps narrower than a line width between inked strokes are closed (the seams of pieces
  laid head to head or side by side; two lines drawn closer than that read as one);
- ink thicker than ``AREA_WIDTHS`` of the artist's lines (the input's width when given)
  is an area, not a line (stage 1 fills a small ring, a window, with a blob): its
  outline is drawn, one line width inside its edge, instead of its medial axis;
- lines of ink no longer than a line width are specks and go, but an object spanning
  more than ``OBJECT_SPAN_WIDTHS`` of its widths (its ink) is never dropped whole;
- each line is split at corners that turn more than ``CORNER_TURN`` across chords
  ``CORNER_WINDOW_WIDTHS`` widths long (found after a Gaussian of one pixel, the pixel
  grid's staircase), each piece is smoothed by a Gaussian of half the ink's thickness
  (the ragged edges of overlapping strokes; the piece's ends stay) and fitted with the
  fewest cubics that stay within ``FIT_TOLERANCE_WIDTHS`` widths of it;
- each line is as wide as its ink is thick (twice the median distance from its centre
  line to the paper), so a bundle of thin strokes becomes one line of the bundle's width.

Numpy, scipy, scikit-image and networkx only (the sandbox child can load it before it
locks down, for adjustment code that calls ``sketch.consolidate()``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from autosketch.adjust import ops, smoothing
from autosketch.adjust.objects import object_groups
from autosketch.adjust.payload import is_adjustable
from autosketch.geometry.bezier import cubic_points, polyline_length
from autosketch.geometry.centerline import centre_lines
from autosketch.sketch import Sketch, Stroke

# Pixels across one line of the new strokes in the picture the centre lines come from.
PIXELS_PER_WIDTH = 4.0
# Bounds of that picture's longer side, pixels (finer than stage 1's canvas; bounded work).
MIN_SIDE = 256
MAX_SIDE = 1024
# A pixel is ink at this share of the darkness of one stroke of the median opacity.
INK_SHARE = 0.5
# Opacities are clamped below 1 before log1p(-a).
MAX_OPACITY = 1.0 - 1e-6
# Samples along a stroke for rendering: at most this many pixels apart.
RENDER_STEP_PX = 0.5
# Ink more than this many artist's line widths thick is an area (its outline is drawn):
# a doubled line is two widths thick, a bundle of three overlapping strokes about three.
AREA_WIDTHS = 3.0
# Lines shorter than this many widths (their own, or the new strokes' line width when
# wider: a dot's own thickness reads less than the stroke that made it) are specks.
SPECK_WIDTHS = 1.0
# An object (a connected group of new strokes) whose ink spans more than this many of its
# own line widths is a mark, never a speck, even when all its ink is one dot (an eye): a
# dab of one stroke's ink is one width across, a mark runs on by half a width or more.
OBJECT_SPAN_WIDTHS = 1.5
# Corners: a turn sharper than this (radians) across chords this many widths long.
CORNER_TURN = math.pi / 4
CORNER_WINDOW_WIDTHS = 2.0
# Each piece between corners is smoothed by a Gaussian of this many widths (its ragged
# edges: half a width is the largest wobble that stays inside the line).
SMOOTH_WIDTHS = 0.5
# Fitted cubics stay within this many widths of the smoothed centre line.
FIT_TOLERANCE_WIDTHS = 0.25
# Most cubic segments for one consolidated piece between corners.
MAX_PIECE_SEGMENTS = 64


@dataclass(frozen=True)
class Raster:
    """Where the picture lies: pixel (row, col)'s centre is at (x0 + (col + 0.5) * pixel, ...)."""

    x0: float
    y0: float
    pixel: float
    height: int
    width: int

    @classmethod
    def fit(
        cls,
        canvas: tuple[float, float, float, float],
        line_width: float,
        around: tuple[np.ndarray, float] | None = None,
    ) -> Raster:
        """The canvas's picture at ``line_width``'s pixel.

        ``around``: (points (P, 2), margin): only the part of that picture within
        ``margin`` (user units, plus a pixel) of the points' box, on the canvas.
        """
        x0, y0, w, h = canvas
        side = max(w, h)
        count = int(np.clip(math.ceil(side * PIXELS_PER_WIDTH / max(line_width, 1e-12)), MIN_SIDE, MAX_SIDE))
        pixel = side / count
        full = (max(1, math.ceil(w / pixel)), max(1, math.ceil(h / pixel)))
        if around is None:
            return cls(x0, y0, pixel, full[1], full[0])
        points, margin = around
        lo = np.floor((points.min(axis=0) - margin - np.array([x0, y0])) / pixel).astype(int) - 1
        hi = np.ceil((points.max(axis=0) + margin - np.array([x0, y0])) / pixel).astype(int) + 1
        lo, hi = np.clip(lo, 0, np.array(full) - 1), np.clip(hi, 1, np.array(full))
        hi = np.maximum(hi, lo + 1)
        return cls(x0 + lo[0] * pixel, y0 + lo[1] * pixel, pixel, int(hi[1] - lo[1]), int(hi[0] - lo[0]))

    def to_pixels(self, points: np.ndarray) -> np.ndarray:
        """User (x, y) -> continuous pixel (x, y) where pixel centres sit at integers."""
        return (points - np.array([self.x0, self.y0])) / self.pixel - 0.5

    def to_user(self, points: np.ndarray) -> np.ndarray:
        return (points + 0.5) * self.pixel + np.array([self.x0, self.y0])


def line_width_of(chains: list[np.ndarray], widths: list[float]) -> float:
    """Length-weighted median width of the strokes (user units)."""
    lengths = np.array([ops.chain_length(c) for c in chains])
    return _weighted_median(widths, lengths) if lengths.sum() > 0 else float(np.median(widths))


def _dense(chain: np.ndarray, step: float) -> np.ndarray:
    """Points along a chain at most ``step`` apart: (P, 2)."""
    rough = cubic_points(chain, 8)
    count = max(2, int(math.ceil(polyline_length(rough) / step)) + 1)
    return ops.even_points(cubic_points(chain, 32), count - 1)


def render_darkness(
    chains: list[np.ndarray], widths: list[float], opacities: list[float], raster: Raster
) -> np.ndarray:
    """Darkness 1 - prod(1 - a_i c_i) of the strokes (each counted once): (H, W) in [0, 1].

    ``c_i`` is stroke i's antialiased coverage: 1 within half its width of its centre
    line, falling to 0 over one pixel.
    """
    clear = np.zeros((raster.height, raster.width))
    for chain, width, opacity in zip(chains, widths, opacities):
        points = raster.to_pixels(_dense(chain, RENDER_STEP_PX * raster.pixel))
        half = 0.5 * width / raster.pixel
        reach = half + 1.0
        lo = np.maximum(np.floor(points.min(axis=0) - reach).astype(int), 0)
        hi = np.minimum(np.ceil(points.max(axis=0) + reach).astype(int), [raster.width - 1, raster.height - 1])
        if np.any(hi < lo):
            continue
        cols, rows = np.meshgrid(np.arange(lo[0], hi[0] + 1), np.arange(lo[1], hi[1] + 1))
        distance = cKDTree(points).query(np.column_stack([cols.ravel(), rows.ravel()]), distance_upper_bound=reach)[0]
        coverage = np.clip(half - distance + 0.5, 0.0, 1.0).reshape(cols.shape)
        clear[lo[1] : hi[1] + 1, lo[0] : hi[0] + 1] += np.log1p(-min(opacity, MAX_OPACITY) * coverage)
    return -np.expm1(clear)


def _disk(radius: int) -> np.ndarray:
    return np.hypot(*np.mgrid[-radius : radius + 1, -radius : radius + 1]) <= radius


def ink_mask(darkness: np.ndarray, opacity: float, line_width_px: float) -> np.ndarray:
    """Where the new strokes draw: (H, W) bool, seams narrower than a line closed."""
    mask = darkness >= INK_SHARE * opacity
    radius = round(0.5 * line_width_px)
    if radius >= 1:
        padded = np.pad(mask, radius + 1)
        mask = ndimage.binary_closing(padded, structure=_disk(radius))[
            radius + 1 : -radius - 1, radius + 1 : -radius - 1
        ]
    return mask


def outline_areas(mask: np.ndarray, depth: np.ndarray, artist_width_px: float) -> np.ndarray:
    """``mask`` with the inside of areas thicker than ``AREA_WIDTHS`` lines cleared.

    What stays of an area is a band one line wide along its edge (its skeleton is the
    area's outline); ink thinner than that is untouched (``mask`` itself is returned when
    there is no area). ``depth``: the mask's distance transform (pixels to the paper).
    """
    core = depth > 0.5 * AREA_WIDTHS * artist_width_px
    if not core.any():
        return mask
    # The inside: everything deeper than one line width that belongs to an area's core.
    grow = max(1, round((0.5 * AREA_WIDTHS - 1.0) * artist_width_px))
    inside = ndimage.binary_dilation(core, structure=_disk(grow)) & (depth > artist_width_px)
    return mask & ~inside


def fit_line(points: np.ndarray, closed: bool, width: float, pixel: float) -> np.ndarray | None:
    """Cubic chain (S, 4, 2) along a centre line in user units (P, 2) drawn ``width`` wide.

    None for a speck (shorter than ``SPECK_WIDTHS`` widths).
    """
    length = polyline_length(points)
    if length < SPECK_WIDTHS * width or len(points) < 2:
        return None
    count = max(2, int(math.ceil(length / pixel)))
    even = ops.even_points(points, count)
    if closed:
        even[-1] = even[0]
    step = length / count
    window = max(1, round(CORNER_WINDOW_WIDTHS * width / step))
    smooth = smoothing.gaussian_filter_line(even, pixel / step, closed)
    corners = smoothing.corner_samples(smooth, window, CORNER_TURN, closed)
    if closed and len(corners):  # open the ring at a corner: it is an end now, and stays put
        even = np.concatenate([np.roll(even[:-1], -corners[0], axis=0), even[corners[0] : corners[0] + 1]])
        cuts, ring = np.append(corners - corners[0], len(even) - 1), False
    else:
        cuts, ring = np.concatenate([[0], corners, [len(even) - 1]]), closed
    sigma = SMOOTH_WIDTHS * width / step
    tolerance = FIT_TOLERANCE_WIDTHS * width
    pieces = [
        _fit_piece(smoothing.gaussian_filter_line(even[a : b + 1], sigma, ring), ring, tolerance)
        for a, b in zip(cuts[:-1], cuts[1:])
        if b > a
    ]
    return np.concatenate(pieces) if pieces else None


def _fit_piece(points: np.ndarray, closed: bool, tolerance: float) -> np.ndarray:
    """The fewest cubics (1, 2, 3, 4, 6, 8, ...) within ``tolerance`` of ``points``."""
    if len(points) < 3:
        return ops.polyline_chain(points[[0, -1]])
    count = 3 if closed else 1
    while True:
        chain = smoothing.fit_chain(points, count, closed)
        if count >= MAX_PIECE_SEGMENTS or ops.deviation(points, cubic_points(chain, 16)) <= tolerance:
            return chain
        count = min(MAX_PIECE_SEGMENTS, count + max(1, count // 2))


@dataclass(frozen=True)
class ConsolidatedStroke:
    """One consolidated stroke and the stage-1 stroke it draws most of (``source``)."""

    segments: np.ndarray  # (S, 4, 2) user units
    width: float
    opacity: float
    color: tuple[float, float, float]
    source: int


def consolidate_chains(
    chains: list[np.ndarray],
    widths: list[float],
    opacities: list[float],
    colors: list[tuple[float, float, float]],
    canvas: tuple[float, float, float, float],
    artist_width: float | None = None,
) -> list[ConsolidatedStroke]:
    """The strokes that draw the ink of ``chains`` as an artist would (module docstring).

    Each new object (``adjust.objects``: a connected group of strokes) is consolidated on
    its own, at its own scale: its line width and opacity, not the whole drawing's, decide
    which gaps close, which branches are spurs, what is a speck and where its ink is.

    Args:
        chains: the strokes' cubic chains, each (S, 4, 2), user units.
        widths, opacities, colors: how each stroke is drawn.
        canvas: (x, y, width, height) of the canvas, user units.
        artist_width: the width of the artist's lines (the input's median width), which
            tells a thick line from an area; None: each object's own.

    Returns:
        The consolidated strokes, longest first. Each is as wide as its ink is thick,
        takes the median opacity and colour of the strokes nearest along it (weighted by
        how much of it each is nearest to), and names the one nearest most of it as its
        ``source``.
    """
    out: list[ConsolidatedStroke] = []
    for members in object_groups(chains, widths):
        made = _consolidate_object(
            [chains[i] for i in members],
            [widths[i] for i in members],
            [opacities[i] for i in members],
            [colors[i] for i in members],
            canvas,
            artist_width,
        )
        out.extend(replace(m, source=int(members[m.source])) for m in made)
    out.sort(key=lambda s: -ops.chain_length(s.segments))
    return out


def _consolidate_object(
    chains: list[np.ndarray],
    widths: list[float],
    opacities: list[float],
    colors: list[tuple[float, float, float]],
    canvas: tuple[float, float, float, float],
    artist_width: float | None,
) -> list[ConsolidatedStroke]:
    """``consolidate_chains`` for the strokes of one object; ``source`` indexes them."""
    own_width = line_width = line_width_of(chains, widths)
    finest = min(line_width, artist_width or line_width)
    # Where MAX_SIDE caps the picture, its pixel is coarser than PIXELS_PER_WIDTH across
    # a line (a thin line would break up or vanish): every width is drawn and read
    # ``scale`` times wider, and the consolidated widths come back divided by it.
    pixel = Raster.fit(canvas, finest).pixel
    scale = max(1.0, PIXELS_PER_WIDTH * pixel / finest)
    widths = [w * scale for w in widths]
    line_width, artist_width = line_width * scale, artist_width and artist_width * scale
    raster = Raster.fit(canvas, finest, around=(np.concatenate(chains).reshape(-1, 2), max(widths) + line_width))
    darkness = render_darkness(chains, widths, opacities, raster)
    mask = ink_mask(darkness, float(np.median(opacities)), line_width / raster.pixel)
    depth = ndimage.distance_transform_edt(mask)
    outlined = outline_areas(mask, depth, (artist_width or line_width) / raster.pixel)
    if outlined is not mask:
        mask, depth = outlined, ndimage.distance_transform_edt(outlined)
    samples = [_dense(c, raster.pixel) for c in chains]
    owner = np.concatenate([np.full(len(s), i) for i, s in enumerate(samples)])
    nearest = cKDTree(np.concatenate(samples))

    def stroke(segments: np.ndarray, width: float) -> ConsolidatedStroke:
        votes = np.bincount(owner[nearest.query(cubic_points(segments, 8))[1]], minlength=len(chains))
        return ConsolidatedStroke(
            segments=segments,
            width=width / scale,
            opacity=_weighted_median(opacities, votes),
            color=tuple(_weighted_median([c[k] for c in colors], votes) for k in range(3)),  # type: ignore[arg-type]
            source=int(np.argmax(votes)),
        )

    out: list[ConsolidatedStroke] = []
    specks: list[tuple[np.ndarray, float]] = []
    for pixels, closed in centre_lines(mask, line_width / raster.pixel, depth):
        rows, cols = np.round(pixels[:, 1]).astype(int), np.round(pixels[:, 0]).astype(int)
        # A centre pixel's depth is half the ink's thickness plus half a pixel.
        width = max(raster.pixel, (2.0 * float(np.median(depth[rows, cols])) - 1.0) * raster.pixel)
        points = raster.to_user(pixels)
        segments = None
        if polyline_length(points) >= SPECK_WIDTHS * max(width, line_width):
            segments = fit_line(points, closed, width, raster.pixel)
        if segments is None:
            specks.append((points, width))  # a speck: no longer than one of the object's lines is wide
        else:
            out.append(stroke(segments, width))
    if not out and mask.any() and _span(chains) + own_width > OBJECT_SPAN_WIDTHS * own_width:
        # The whole object is a dot (an eye): drawn as one dab, never dropped as a speck.
        out.append(stroke(*_dab(specks, mask, depth, raster)))
    return out


def _dab(
    specks: list[tuple[np.ndarray, float]], mask: np.ndarray, depth: np.ndarray, raster: Raster
) -> tuple[np.ndarray, float]:
    """(a straight one-segment chain (1, 4, 2), its width) across the largest speck (from its
    first point to its farthest), or at the ink's deepest pixel where thinning left no line
    (user units)."""
    if specks:
        points, width = max(specks, key=lambda s: s[1] + polyline_length(s[0]))
    else:
        row, col = np.unravel_index(int(np.argmax(depth)), depth.shape)
        points = raster.to_user(np.array([[col, row]], dtype=float))
        width = max(raster.pixel, (2.0 * float(depth[row, col]) - 1.0) * raster.pixel)
    far = points[int(np.argmax(np.linalg.norm(points - points[0], axis=1)))]
    return ops.polyline_chain(np.array([points[0], far])), width


def _span(chains: list[np.ndarray]) -> float:
    """The diagonal of the box around the chains' control points (user units)."""
    points = np.concatenate(chains).reshape(-1, 2)
    return float(np.hypot(*(points.max(axis=0) - points.min(axis=0))))


def _weighted_median(values, weights) -> float:
    values, weights = np.asarray(values, dtype=float), np.asarray(weights, dtype=float)
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order])
    return float(values[order][np.searchsorted(cumulative, 0.5 * cumulative[-1])])


def consolidate_sketch(sketch: Sketch) -> Sketch:
    """``sketch`` with its adjustable new strokes replaced by their consolidation.

    Every other stroke stays the identical object, in its place; the consolidated
    strokes take the place of the first adjustable stroke. The input strokes' median
    width tells lines from areas (``consolidate_chains``'s ``artist_width``).
    """
    new = [s for s in sketch.strokes if is_adjustable(s)]
    if not new:
        return sketch
    vb = sketch.viewbox
    given = sketch.input_strokes
    made = consolidate_chains(
        [s.segments for s in new],
        [s.width for s in new],
        [s.opacity for s in new],
        [s.color for s in new],
        (vb.x, vb.y, vb.width, vb.height),
        artist_width=float(np.median([s.width for s in given])) if given else None,
    )
    strokes = [Stroke(m.segments, width=m.width, opacity=m.opacity, color=m.color, origin="generated") for m in made]
    out: list[Stroke] = []
    for stroke in sketch.strokes:
        if not is_adjustable(stroke):
            out.append(stroke)
        elif strokes:
            out.extend(strokes)
            strokes = []
    return sketch.with_strokes(out)

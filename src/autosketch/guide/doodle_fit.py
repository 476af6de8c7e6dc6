"""Fitting doodles to the user's ink: a vectorised screen of many poses, then trimmed ICP.

ShadowDraw's idea (Lee, Zitnick, Cohen, SIGGRAPH 2011): human doodles of the prompt's
category are moved, scaled and slightly turned until their strokes lie on the user's ink;
a doodle's strokes that lie on nothing are what the user has not drawn yet. A fit scores
how much of the user's ink the doodle explains, less how much of the doodle's matched
strokes lands on nothing.

Two steps keep thousands of doodles within a second:

1. ``screen``: every doodle of a ``DoodlePack`` at every start pose (a ladder of scales ×
   the ink box's anchors, and the box of the doodle's first strokes on the ink's), scored at once with two distance fields (the doodles' own,
   precomputed when packed, and the ink's) instead of nearest-neighbour searches.
2. ``refine``: the best few doodles, each from its best starts, by trimmed ICP (Umeyama
   similarity) and the exact score.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import distance_transform_edt
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from autosketch.guide.prompt import ABOVE, BELOW, IN, NEXT_TO, ON

# A point is explained when it lies within this fraction of the canvas diagonal of the
# other drawing: the bench's hit radius (3 %), since two people's lines of one shape
# differ by about that much.
HIT_FRAC = 0.03
# A doodle stroke with at least this share of its points on the user's ink is matched
# (already drawn); the others are new.
MATCHED_SHARE = 0.5
# ICP: this many iterations from each refined start; each keeps this share of the closest
# correspondences (the rest are the user's strokes that belong to no part of the doodle).
REFINE_ITERATIONS = 10
TRIM = 0.8
# The fit may turn the doodle by at most this much (radians, about 20 degrees): doodles
# of a category are drawn upright.
MAX_ROTATION = 0.35
# Starting scales: the doodle's larger side as this many times the ink's larger side. A
# ladder of ratio sqrt(2) from the ink being the whole doodle to the ink being a quarter
# of its size (a cat's head drawn alone).
START_SCALES = tuple(float(np.sqrt(2.0) ** k) for k in range(5))
# The ink box's anchors the doodle's box is aligned to: centre, sides and corners.
START_ANCHORS = tuple((ax, ay) for ay in (0.5, 0.0, 1.0) for ax in (0.5, 0.0, 1.0))
# Drawing-order starts: people draw a thing's main shape first (a cat's head, then its
# body), so the user's ink may be a doodle's first k strokes; for k = 1 .. this many, a
# start puts the box of those strokes on the ink's box. Nine in ten bundled doodles have
# at most eleven strokes; a doodle with fewer repeats its whole box.
PREFIX_STARTS = 12
# Doodles live on a 256-unit grid. ICP and the exact score resample their strokes every
# ``DOODLE_STEP`` units; the screen, which only estimates shares, every ``SCREEN_STEP``
# units: the hit radius of a doodle drawn at the grid's own size (3 % of 256, rounded to a
# power of two). The doodles' distance fields have cells of that size too, so a field is
# no coarser than the points it stands for.
DOODLE_GRID = 256.0
DOODLE_STEP = 4.0
SCREEN_STEP = 8.0
FIELD_CELLS = int(DOODLE_GRID / SCREEN_STEP)
# Ink points: an even random subsample; ICP and the explained share use this many, the
# screen the first ``SCREEN_INK_POINTS`` of them (a 32-point sample estimates a share to
# about +-9 %: enough to rank poses and doodles for ICP, which uses them all).
MAX_INK_POINTS = 300
SCREEN_INK_POINTS = 32
# The screen ranks every pose by the ink's share near the doodle (cheap), then scores each
# doodle's best this many fully; each refined doodle starts from its best two of those.
SCORED_POSES = 4
REFINED_STARTS = 2
# The screen runs in this many threads (the machine's cores, at most two: past that the
# arrays' memory traffic, not arithmetic, bounds it) when each thread gets at least
# ``THREADED_DOODLES`` doodles; below that a whole screen takes a few milliseconds.
SCREEN_THREADS = min(2, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1)
THREADED_DOODLES = 256


@dataclass(frozen=True, eq=False)
class Ink:
    """The user's ink, as the fitter sees it.

    Attributes:
        points: (M, 2) float64 (x, y) pixel centres, an even random subsample of the ink.
        field: (H, W) float32, each pixel's distance in pixels to the nearest ink pixel.
        diagonal: the canvas diagonal in pixels.
    """

    points: np.ndarray
    field: np.ndarray
    diagonal: float

    @classmethod
    def from_mask(cls, mask: np.ndarray, seed: int = 0) -> Ink:
        """The ink of an (H, W) bool mask with at least one True pixel."""
        ys, xs = np.nonzero(mask)
        pick = np.random.default_rng(seed).choice(len(xs), size=min(MAX_INK_POINTS, len(xs)), replace=False)
        points = np.column_stack([xs[pick], ys[pick]]).astype(np.float64) + 0.5
        field = distance_transform_edt(~mask).astype(np.float32)
        return cls(points, field, float(np.hypot(*mask.shape)))

    @property
    def hit(self) -> float:
        """The hit radius in pixels."""
        return HIT_FRAC * self.diagonal

    def distance(self, points: np.ndarray) -> np.ndarray:
        """(..., 2) canvas points -> (...) distance to the ink in pixels (off the canvas:
        the distance to it added)."""
        height, width = self.field.shape
        inside = np.clip(points, 0.0, (width - 1.0, height - 1.0))
        outside = np.linalg.norm(points - inside, axis=-1)
        cells = inside.astype(np.int32)
        return self.field[cells[..., 1], cells[..., 0]] + outside


@dataclass(frozen=True, eq=False)
class DoodlePack:
    """Doodles resampled and indexed for ``screen`` (build with ``pack``).

    Attributes:
        strokes: per doodle, its strokes as drawn, each (P, 2) in grid units (``refine``
            resamples the few it fits every ``DOODLE_STEP``).
        points: (T, 2) float32, every doodle's points every ``SCREEN_STEP``, doodle after
            doodle (for the screen, as are the arrays below).
        doodle: (T,) the doodle each point belongs to.
        stroke: (T,) the stroke each point belongs to, numbered across the pack.
        stroke_points: (S,) points per stroke.
        doodle_points: (N,) points per doodle.
        low, high: (N, 2) each doodle's box in grid units.
        prefix_low, prefix_high: (N, PREFIX_STARTS, 2) the box of each doodle's first
            k = 1 .. PREFIX_STARTS strokes (its whole box where it has no more).
        fields: (N, FIELD_CELLS, FIELD_CELLS) float32, distance in grid units from each
            cell to the doodle's nearest point.
    """

    strokes: tuple[tuple[np.ndarray, ...], ...]
    points: np.ndarray
    doodle: np.ndarray
    stroke: np.ndarray
    stroke_points: np.ndarray
    doodle_points: np.ndarray
    low: np.ndarray
    high: np.ndarray
    prefix_low: np.ndarray
    prefix_high: np.ndarray
    fields: np.ndarray

    def __len__(self) -> int:
        return len(self.strokes)

    def subset(self, start: int, stop: int) -> DoodlePack:
        """Doodles ``start`` to ``stop`` (exclusive) as a pack of their own."""
        point_starts = np.concatenate([[0], np.cumsum(self.doodle_points)])
        stroke_starts = np.concatenate([[0], np.cumsum([len(s) for s in self.strokes])])
        points = slice(point_starts[start], point_starts[stop])
        first_stroke, last_stroke = stroke_starts[start], stroke_starts[stop]
        return DoodlePack(
            self.strokes[start:stop],
            self.points[points],
            self.doodle[points] - start,
            self.stroke[points] - first_stroke,
            self.stroke_points[first_stroke:last_stroke],
            self.doodle_points[start:stop],
            self.low[start:stop],
            self.high[start:stop],
            self.prefix_low[start:stop],
            self.prefix_high[start:stop],
            self.fields[start:stop],
        )

    def distance(self, points: np.ndarray) -> np.ndarray:
        """(N, ..., 2) grid-unit points, row n in doodle n's frame -> (N, ...) distance to
        it (off the grid: the larger of the x and y distances to it added, a lower bound)."""
        inside = np.clip(points, 0.0, DOODLE_GRID - 1e-3)
        gap = np.abs(points - inside)
        outside = np.maximum(gap[..., 0], gap[..., 1])  # faster than a max over a 2-long axis
        cells = (inside * (1.0 / SCREEN_STEP)).astype(np.int32)
        rows = np.arange(len(points), dtype=np.int32).reshape((-1,) + (1,) * (points.ndim - 2)) * FIELD_CELLS
        flat = (rows + cells[..., 1]) * FIELD_CELLS + cells[..., 0]
        return np.take(self.fields, flat) + outside


@dataclass(frozen=True, eq=False)
class Fit:
    """A doodle placed on the canvas.

    Attributes:
        index: which doodle of the pack.
        strokes: the doodle's strokes in canvas pixels, each (P, 2) (x, y).
        matched: per stroke, True where it lies on the user's ink (already drawn).
        explained: share of the user's ink within the hit radius of the matched strokes.
        stray: share of the matched strokes' points that land on no ink.
        score: explained - stray.
    """

    index: int
    strokes: tuple[np.ndarray, ...]
    matched: tuple[bool, ...]
    explained: float
    stray: float
    score: float


def resample(points: np.ndarray, step: float) -> np.ndarray:
    """Points about ``step`` apart along a polyline (P, 2), ends kept."""
    if len(points) < 2:
        return points
    lengths = np.linalg.norm(np.diff(points, axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(lengths)])
    count = max(2, int(np.ceil(arc[-1] / step)) + 1)
    at = np.linspace(0.0, arc[-1], count)
    return np.column_stack([np.interp(at, arc, points[:, 0]), np.interp(at, arc, points[:, 1])])


def resample_all(strokes: Sequence[np.ndarray], step: float) -> tuple[np.ndarray, np.ndarray]:
    """Every polyline of ``strokes`` (each (P, 2)) resampled as ``resample`` does, at once.

    Returns:
        points (T, 2) and, per point, the index of its stroke (T,), strokes in order.
    """
    sizes = np.array([len(s) for s in strokes])
    raw = np.concatenate(strokes).astype(np.float64)
    starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    gaps = np.linalg.norm(np.diff(raw, axis=0), axis=1)
    gaps[starts[1:] - 1] = 1.0  # between strokes: a unit step no sample falls in
    arc = np.concatenate([[0.0], np.cumsum(gaps)])
    begin, end = arc[starts], arc[starts + sizes - 1]
    counts = np.where(sizes < 2, 1, np.maximum(2, np.ceil((end - begin) / step).astype(int) + 1))
    which = np.repeat(np.arange(len(strokes)), counts)
    rank = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    at = begin[which] + (end - begin)[which] * rank / np.maximum(counts[which] - 1, 1)
    points = np.column_stack([np.interp(at, arc, raw[:, 0]), np.interp(at, arc, raw[:, 1])])
    return points, which


def pack(doodles: Sequence[Sequence[np.ndarray]]) -> DoodlePack:
    """``doodles`` (each a sequence of (P, 2) strokes on the 0-255 grid) made ready to screen."""
    flat = [np.asarray(s, dtype=np.float64) for d in doodles for s in d]
    stroke_doodle = np.repeat(np.arange(len(doodles)), [len(d) for d in doodles])
    strokes = tuple(tuple(np.asarray(s, dtype=np.float64) for s in d) for d in doodles)
    coarse, stroke = resample_all(flat, SCREEN_STEP)
    points = coarse.astype(np.float32)
    doodle = stroke_doodle[stroke]
    counts = np.bincount(doodle, minlength=len(doodles))
    first = np.concatenate([[0], np.cumsum(counts)[:-1]])
    low, high = np.minimum.reduceat(coarse, first), np.maximum.reduceat(coarse, first)
    prefix_low, prefix_high = _prefix_boxes(coarse, stroke, stroke_doodle)
    occupied = np.zeros((len(doodles), FIELD_CELLS, FIELD_CELLS), dtype=bool)
    cells = np.clip(points / SCREEN_STEP, 0, FIELD_CELLS - 1).astype(np.int32)
    occupied[doodle, cells[:, 1], cells[:, 0]] = True
    fields = np.stack([distance_transform_edt(~grid, sampling=SCREEN_STEP) for grid in occupied]).astype(np.float32)
    sizes = np.bincount(stroke, minlength=len(flat))
    return DoodlePack(strokes, points, doodle, stroke, sizes, counts, low, high, prefix_low, prefix_high, fields)


def _prefix_boxes(points, stroke, stroke_doodle) -> tuple[np.ndarray, np.ndarray]:
    """(N, PREFIX_STARTS, 2) low and high corners of each doodle's first k strokes' box,
    from the points (T, 2), their strokes (T,) in order, and each stroke's doodle (S,)."""
    starts = np.flatnonzero(np.diff(stroke, prepend=-1))  # every stroke has a point
    stroke_low, stroke_high = np.minimum.reduceat(points, starts), np.maximum.reduceat(points, starts)
    doodles = np.arange(stroke_doodle[-1] + 1)
    first = np.searchsorted(stroke_doodle, doodles)
    last = np.searchsorted(stroke_doodle, doodles, side="right") - 1
    # Stroke k of each doodle, or its last stroke where it has fewer than k + 1.
    rank = np.minimum(first[:, None] + np.arange(PREFIX_STARTS)[None], last[:, None])
    low = np.minimum.accumulate(stroke_low[rank], axis=1)
    high = np.maximum.accumulate(stroke_high[rank], axis=1)
    return low, high


def similarity(source: np.ndarray, target: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """Umeyama's least-squares (scale, rotation (2, 2), translation (2,)) taking source to target (N, 2)."""
    mu_s, mu_t = source.mean(axis=0), target.mean(axis=0)
    s, t = source - mu_s, target - mu_t
    u, sigma, vt = np.linalg.svd(t.T @ s / len(source))
    d = np.diag([1.0, np.sign(np.linalg.det(u @ vt)) or 1.0])
    rotation = u @ d @ vt
    variance = float((s**2).sum() / len(source))
    scale = float(np.trace(np.diag(sigma) @ d) / variance) if variance > 0 else 1.0
    return scale, rotation, mu_t - scale * rotation @ mu_s


def start_poses(doodles: DoodlePack, ink: Ink) -> tuple[np.ndarray, np.ndarray]:
    """Every doodle's start poses: scales (N, K) and shifts (N, K, 2), K = scales × anchors
    (the doodle's box on the ink's) + ``PREFIX_STARTS`` (its first strokes' box on the ink's)."""
    ink_low, ink_high = ink.points.min(axis=0), ink.points.max(axis=0)
    ink_box = ink_high - ink_low
    extent = np.maximum((doodles.high - doodles.low).max(axis=1), 1e-9)
    ink_extent = max(float(ink_box.max()), 1.0)
    factors = np.repeat(START_SCALES, len(START_ANCHORS))
    anchors = np.tile(np.array(START_ANCHORS), (len(START_SCALES), 1))
    scales = factors[None, :] * ink_extent / extent[:, None]
    doodle_anchor = doodles.low[:, None, :] + (doodles.high - doodles.low)[:, None, :] * anchors[None]
    shifts = (ink_low + ink_box * anchors)[None] - scales[..., None] * doodle_anchor
    prefix_extent = np.maximum((doodles.prefix_high - doodles.prefix_low).max(axis=2), 1e-9)
    prefix_scales = ink_extent / prefix_extent
    prefix_centre = (doodles.prefix_low + doodles.prefix_high) / 2
    prefix_shifts = (ink_low + ink_high) / 2 - prefix_scales[..., None] * prefix_centre
    return np.concatenate([scales, prefix_scales], axis=1), np.concatenate([shifts, prefix_shifts], axis=1)


def screen(doodles: DoodlePack, ink: Ink) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``screen_part`` of every doodle, in ``SCREEN_THREADS`` threads of consecutive doodles
    when there are at least ``THREADED_DOODLES`` (numpy lets go of the GIL in its loops)."""
    threads = min(SCREEN_THREADS, len(doodles) // THREADED_DOODLES)
    if threads < 2:
        return screen_part(doodles, ink)
    bounds = np.linspace(0, len(doodles), threads + 1).astype(int)
    parts = [doodles.subset(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:])]
    with ThreadPoolExecutor(max_workers=threads) as pool:
        done = list(pool.map(lambda part: screen_part(part, ink), parts))
    return tuple(np.concatenate(arrays) for arrays in zip(*done))  # type: ignore[return-value]


def screen_part(doodles: DoodlePack, ink: Ink) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every doodle at every start pose, scored without search.

    The share of the screen's ink points within the hit radius of the doodle ranks every
    pose; each doodle's best ``SCORED_POSES`` poses are then scored as ``Fit.score`` is,
    with distance fields: that share less the share of its matched strokes' points on no
    ink, 0 where no stroke or every stroke is matched (it adds nothing).

    Returns:
        scores (N, K), -1 for the poses not scored; the poses' scales (N, K) and shifts (N, K, 2).
    """
    scales, shifts = start_poses(doodles, ink)
    targets = ink.points[:SCREEN_INK_POINTS].astype(np.float32)
    reach = (ink.hit / scales).astype(np.float32)  # the hit radius in each pose's grid units
    in_doodle = (targets - shifts[:, :, None].astype(np.float32)) * (1.0 / scales[:, :, None, None]).astype(np.float32)
    explained = (doodles.distance(in_doodle) <= reach[..., None]).mean(axis=-1)
    scores = np.full(scales.shape, -1.0)
    rows = np.arange(len(doodles))
    for pose in np.argsort(-explained, axis=1)[:, :SCORED_POSES].T:
        scale, shift = scales[rows, pose], shifts[rows, pose]
        placed = doodles.points * scale[doodles.doodle, None] + shift[doodles.doodle]
        on_ink = ink.distance(placed) <= ink.hit
        share = np.bincount(doodles.stroke, on_ink, minlength=len(doodles.stroke_points)) / doodles.stroke_points
        matched = (share >= MATCHED_SHARE)[doodles.stroke]
        matched_points = np.bincount(doodles.doodle, matched, minlength=len(doodles))
        stray_points = np.bincount(doodles.doodle, matched & ~on_ink, minlength=len(doodles))
        stray = stray_points / np.maximum(matched_points, 1)
        adds = (matched_points > 0) & (matched_points < doodles.doodle_points)
        scores[rows, pose] = np.where(adds, explained[rows, pose] - stray, 0.0)
    return scores, scales, shifts


def refine(doodles: DoodlePack, ink: Ink, screened: tuple[np.ndarray, ...], indices: Sequence[int]) -> list[Fit]:
    """The doodles ``indices``, each fitted by trimmed ICP from its best ``screened`` starts."""
    scores, scales, shifts = screened
    fits = []
    for n in indices:
        strokes = [resample(s, DOODLE_STEP) for s in doodles.strokes[n]]
        points = np.concatenate(strokes)
        owner = np.repeat(np.arange(len(strokes)), [len(s) for s in strokes])
        best = []
        for k in np.argsort(-scores[n])[:REFINED_STARTS]:
            pose = _icp(points, ink.points, scales[n, k], np.eye(2), shifts[n, k], REFINE_ITERATIONS)
            best.append(_score(int(n), points, owner, len(strokes), ink, pose))
        fits.append(max(best, key=_rank))
    return fits


def _rank(fit: Fit) -> float:
    """A refined start's rank: its score, 0 where every stroke is matched (a doodle shrunk
    onto the user's ink adds nothing), as the screen ranks its poses."""
    return 0.0 if all(fit.matched) else fit.score


def fit_doodles(doodles: DoodlePack, ink: Ink, count: int) -> list[Fit]:
    """The ``count`` doodles that screen best, fitted."""
    screened = screen(doodles, ink)
    order = [int(n) for n in np.argsort(-screened[0].max(axis=1))[:count]]
    return refine(doodles, ink, screened, order)


def _apply(points: np.ndarray, scale: float, rotation: np.ndarray, shift: np.ndarray) -> np.ndarray:
    return scale * points @ rotation.T + shift


def _icp(points, ink, scale, rotation, shift, iterations):
    """Trimmed ICP from one pose (ink points pull the doodle onto them): the pose it ends at."""
    for _ in range(iterations):
        placed = _apply(points, scale, rotation, shift)
        gap, nearest = cKDTree(placed).query(ink)
        keep = gap <= np.quantile(gap, TRIM)
        if keep.sum() < 3:
            break
        new_scale, new_rotation, new_shift = similarity(points[nearest[keep]], ink[keep])
        if abs(np.arctan2(new_rotation[1, 0], new_rotation[0, 0])) > MAX_ROTATION or new_scale <= 0:
            break
        scale, rotation, shift = new_scale, new_rotation, new_shift
    return scale, rotation, shift


def _score(index: int, points, owner, count, ink: Ink, pose) -> Fit:
    """How well the doodle at ``pose`` (scale, rotation, shift) explains the ink (``Fit``)."""
    placed = _apply(points, *pose)
    on_ink = ink.distance(placed) <= ink.hit
    matched = np.array([on_ink[owner == k].mean() >= MATCHED_SHARE for k in range(count)])
    strokes = tuple(placed[owner == k] for k in range(count))
    in_matched = matched[owner]
    if not in_matched.any():
        return Fit(index, strokes, tuple(False for _ in range(count)), 0.0, 0.0, 0.0)
    # The user's ink is explained by the strokes the user drew: the matched ones.
    explained = float(np.mean(cKDTree(placed[in_matched]).query(ink.points)[0] <= ink.hit))
    stray = float(np.mean(~on_ink[in_matched]))
    return Fit(index, strokes, tuple(bool(m) for m in matched), explained, stray, explained - stray)


def new_points(fit: Fit) -> np.ndarray:
    """(P, 2) the points of the fit's strokes the user has not drawn (empty when none)."""
    new = [s for s, m in zip(fit.strokes, fit.matched) if not m]
    return np.concatenate(new) if new else np.zeros((0, 2))


def agreement(first: np.ndarray, second: np.ndarray, hit: float) -> float:
    """F1 of two point sets (P, 2), (Q, 2) at distance ``hit``: how much two completions agree."""
    if not len(first) or not len(second):
        return 0.0
    precision = float(np.mean(cKDTree(second).query(first)[0] <= hit))
    recall = float(np.mean(cKDTree(first).query(second)[0] <= hit))
    return 0.0 if precision + recall == 0 else 2 * precision * recall / (precision + recall)


def place_share(fit: Fit, ink_points: np.ndarray, places: Sequence[str], size: tuple[int, int]) -> float:
    """How much of the fit's new ink lies where the prompt's new parts go, in [0, 1].

    Each place is a ``prompt.PART_PLACES`` kind (a cat's legs go below, its ears on, its
    whiskers in, its tail next to), taken against the box of the user's ink (the drawn
    whole or part): below its bottom, above its top, inside it, or beside it, and on the
    canvas (new ink off it is never drawn, so it is in no place). The share is the mean
    over the parts of the share of new points in the part's place, so that a fit adds
    each named part (legs below *and* a tail beside), not one of them. 1 when no place is
    named; 0 when the fit adds nothing.

    Args:
        ink_points: (M, 2) the user's ink points in canvas pixels.
        places: one kind per new part the prompt names ("body, four legs and tail": three).
        size: the canvas (height, width) in pixels.
    """
    if not places:
        return 1.0
    new = new_points(fit)
    if not len(new):
        return 0.0
    low, high = ink_points.min(axis=0), ink_points.max(axis=0)
    x, y = new[:, 0], new[:, 1]
    drawn = np.all((new >= 0.0) & (new < (size[1], size[0])), axis=1)
    regions = {
        BELOW: y > high[1],
        ON: y < low[1],
        ABOVE: y < low[1],
        IN: np.all((new >= low) & (new <= high), axis=1),
        NEXT_TO: (x < low[0]) | (x > high[0]),
    }
    return float(np.mean([(regions[p] & drawn).mean() if p in regions else 1.0 for p in places]))


def consensus(fits: Sequence[Fit], weights: Sequence[float], hit: float) -> list[int]:
    """The fits ranked by how much the others agree with their new strokes, best first
    (ShadowDraw's shadow as a medoid).

    Each fit is weighted by ``weights`` (in the guide: its fit score × its category's
    similarity × ``place_share``); a fit ranks by its own weight times the weighted
    agreement of the others with it, so that one doodle's odd extra (a cat's whiskers)
    loses to what most doodles of the category add (its body). Ties (no two fits agree)
    go to the heavier fit.
    """
    points = [new_points(f) for f in fits]
    support = [
        sum(w * agreement(points[i], points[j], hit) for j, w in enumerate(weights) if j != i) for i in range(len(fits))
    ]
    return sorted(range(len(fits)), key=lambda i: (weights[i] * support[i], weights[i]), reverse=True)


def attach(strokes: Sequence[np.ndarray], mask: np.ndarray, line_width: float, hit: float) -> list[np.ndarray]:
    """The new strokes ((P, 2) canvas pixels) with each part that floats off the drawing
    moved onto it. A part lies against its whole, and a doodle fitted to within ``hit``
    (the hit radius) leaves gaps up to that wide: a group of new strokes (each within
    ``hit`` of the next) lying wholly outside the ink's box (``mask``, (H, W) bool; inside
    it, eyes and buttons float rightly), more than a line width and at most ``hit`` from
    the ink, is moved straight toward its nearest ink until it touches (half a line width
    off: the two lines' edges meet)."""
    ys, xs = np.nonzero(mask)
    if not len(xs) or not len(strokes):
        return list(strokes)
    ink = cKDTree(np.column_stack([xs, ys]) + 0.5)
    low, high = np.array([xs.min(), ys.min()], float), np.array([xs.max() + 1, ys.max() + 1], float)
    moved = [np.asarray(s, dtype=np.float64) for s in strokes]
    for group in _groups(moved, hit):
        points = np.concatenate([moved[k] for k in group])
        if np.any(np.all((points >= low) & (points <= high), axis=1)):
            continue
        gaps, nearest = ink.query(points)
        at = int(np.argmin(gaps))
        if not line_width < gaps[at] <= hit:
            continue
        toward = (ink.data[nearest[at]] - points[at]) / gaps[at]
        shift = toward * (gaps[at] - line_width / 2)
        for k in group:
            moved[k] = moved[k] + shift
    return moved


def _groups(strokes: Sequence[np.ndarray], reach: float) -> list[list[int]]:
    """The strokes in groups, each stroke within ``reach`` of another of its group (the
    connected components of the strokes' points within ``reach``, as ``adjust.objects``
    groups new strokes)."""
    owner = np.concatenate([np.full(len(s), k) for k, s in enumerate(strokes)])
    pairs = cKDTree(np.concatenate(strokes)).query_pairs(reach, output_type="ndarray")
    links = coo_matrix((np.ones(len(pairs)), (owner[pairs[:, 0]], owner[pairs[:, 1]])), (len(strokes),) * 2)
    _, labels = connected_components(links, directed=False)
    return [np.flatnonzero(labels == k).tolist() for k in np.unique(labels)]

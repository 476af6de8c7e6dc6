"""Smoothing, rounding and roughening of cubic chains, and the curve fitting behind them.

Every function takes and returns cubic chains, ``(S, 4, 2)`` float64 arrays in user
units, and never changes its input (``adjust.ops`` has the chains' basics). The stroke
API's ``smooth``, ``round_corners`` and ``roughen``; ``adjust.consolidate`` fits with
the same tools.
"""

from __future__ import annotations

import numpy as np

from autosketch.adjust.ops import deviation, even_points, polyline_chain, rdp, shape_number
from autosketch.geometry.bezier import bernstein, cubic_points, polyline_length
from autosketch.measure.shape import PERCENT, STYLE_STEP_FRAC, stroke_tremor

# Points along the centre line that ``smooth_chain`` filters: 8 per segment, at least
# SMOOTH_SAMPLES and at most MAX_SMOOTH_SAMPLES; it refits with at most
# MAX_SMOOTH_SEGMENTS segments.
SMOOTH_SAMPLES = 256
MAX_SMOOTH_SAMPLES = 2048
MAX_SMOOTH_SEGMENTS = 64
# The Gaussian of ``smooth_chain`` at strength 1 has this standard deviation, as a
# fraction of the stroke's length.
SMOOTH_SIGMA_AT_FULL_STRENGTH = 0.1
# ``smooth_chain`` refits with the fewest segments (1, 2, 4, ...) that stay within this
# fraction of the length of the smoothed line.
SMOOTH_FIT_TOLERANCE = 0.005
# ``roughen_chain`` rescales its noise at most this often, until the tremor is this close
# (relative) to the amount asked for.
ROUGHEN_ITERATIONS = 6
ROUGHEN_TOLERANCE = 0.03
# ... and never moves knots by more than this many times the tremor asked for. Its knots
# are this many shape steps apart: a hand's tremor, like the bench's jittery variants,
# also shows in the coarser wobble measure (about twice its tremor there).
ROUGHEN_KNOT_STEPS = 2
# The finest detail the stroke API draws, as a fraction of the canvas diagonal: one
# segment per roughen() knot, ROUGHEN_KNOT_STEPS style steps apart (the style measures
# sample every STYLE_STEP_FRAC of the diagonal, so finer detail shows in none of them).
DETAIL_STEP_FRAC = ROUGHEN_KNOT_STEPS * STYLE_STEP_FRAC
ROUGHEN_MAX_GAIN = 8.0
# Newton refinements of the sample parameters in each fitted segment.
FIT_ITERATIONS = 4
# A corner turns at least this share of its turn across chords half as long (a curve
# turns half as much there, a corner as much): between the two.
CORNER_SHARPNESS = 0.75
# Ends closer than this fraction of the length make a closed stroke (smoothed around).
CLOSED_TOLERANCE = 1e-9
# ``round_chain`` samples the centre line this many times per rounding radius (a bend of
# that radius then turns 1 / ROUND_SAMPLES_PER_RADIUS radians per sample), at most
# MAX_SMOOTH_SAMPLES samples ...
ROUND_SAMPLES_PER_RADIUS = 4
# ... and relaxes it at most this many passes: a turn of pi spreads over about
# pi * ROUND_SAMPLES_PER_RADIUS samples, which a diffusion reaches in about the square of
# that many passes (13 ** 2), with room to spare ...
ROUND_PASSES = 400
# ... each moving a sample that turns too sharply this share of the way to its
# neighbours' midpoint (half: the most that never overshoots).
ROUND_STEP = 0.5


def _arc_lengths(polyline: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(polyline, axis=0), axis=1))])


def _at(polyline: np.ndarray, arc: np.ndarray, u: np.ndarray) -> np.ndarray:
    return np.column_stack([np.interp(u, arc, polyline[:, 0]), np.interp(u, arc, polyline[:, 1])])


def _fit_piece(q: np.ndarray, k0, k1, t0, t1, span: float) -> np.ndarray:
    """The cubic from k0 (leaving along t0) to k1 (arriving along t1) nearest to points q.

    Least squares for the two handle lengths, with each point's parameter refined by
    Newton steps toward its nearest point on the curve (Schneider's curve fitting). A
    degenerate or implausible solution falls back to handles of a third of the span.
    """
    arc = _arc_lengths(q)
    s = arc / arc[-1] if arc[-1] > 0 else np.linspace(0.0, 1.0, len(q))
    alpha = np.full(2, span / 3.0)
    for _ in range(FIT_ITERATIONS):
        b = bernstein(s)
        a1, a2 = b[:, 1:2] * t0, -b[:, 2:3] * t1
        rest = q - (b[:, :2].sum(axis=1, keepdims=True) * k0 + b[:, 2:].sum(axis=1, keepdims=True) * k1)
        m = np.array([[np.sum(a1 * a1), np.sum(a1 * a2)], [np.sum(a1 * a2), np.sum(a2 * a2)]])
        r = np.array([np.sum(a1 * rest), np.sum(a2 * rest)])
        alpha = np.full(2, span / 3.0)
        if abs(np.linalg.det(m)) > 1e-12 * max(1.0, float(np.abs(m).max())) ** 2:
            solved = np.linalg.solve(m, r)
            if np.all(solved > 1e-6 * span) and np.all(solved < 2.0 * span):
                alpha = solved
        control = np.stack([k0, k0 + alpha[0] * t0, k1 - alpha[1] * t1, k1])
        d1 = 3.0 * np.diff(control, axis=0)
        d2 = 2.0 * np.diff(d1, axis=0)
        t, u = s[:, None], 1.0 - s[:, None]
        miss = b @ control - q
        speed = u * u * d1[0] + 2.0 * u * t * d1[1] + t * t * d1[2]
        bend = u * d2[0] + t * d2[1]
        num = np.sum(miss * speed, axis=1)
        den = np.sum(speed * speed, axis=1) + np.sum(miss * bend, axis=1)
        step = np.divide(num, den, out=np.zeros_like(num), where=np.abs(den) > 1e-12)
        s = np.clip(s - step, 0.0, 1.0)
        s[0], s[-1] = 0.0, 1.0
    return np.stack([k0, k0 + alpha[0] * t0, k1 - alpha[1] * t1, k1])


def fit_chain(polyline: np.ndarray, count: int, closed: bool) -> np.ndarray:
    """``count`` cubic segments through knots evenly spaced along ``polyline`` (P, 2).

    Each knot's tangent is the polyline's direction there (wrapping around when
    ``closed``); each segment fits the points between its knots (``_fit_piece``).
    """
    arc = _arc_lengths(polyline)
    total = arc[-1]
    u = np.linspace(0.0, total, count + 1)
    knots = _at(polyline, arc, u)
    if closed:
        knots[-1] = knots[0]
    probe = min(total / (4.0 * count), 2.0 * total / (len(polyline) - 1))
    if closed:
        ahead, behind = np.mod(u + probe, total), np.mod(u - probe, total)
    else:
        ahead, behind = np.clip(u + probe, 0.0, total), np.clip(u - probe, 0.0, total)
    tangents = _at(polyline, arc, ahead) - _at(polyline, arc, behind)
    tangents /= np.maximum(np.linalg.norm(tangents, axis=1, keepdims=True), 1e-300)
    pieces = []
    for i in range(count):
        inside = (arc > u[i]) & (arc < u[i + 1])
        q = np.concatenate([knots[i : i + 1], polyline[inside], knots[i + 1 : i + 2]])
        pieces.append(_fit_piece(q, knots[i], knots[i + 1], tangents[i], tangents[i + 1], u[i + 1] - u[i]))
    return np.stack(pieces)


def corner_samples(points: np.ndarray, window: int, turn: float, closed: bool) -> np.ndarray:
    """Where an evenly spaced line (P, 2) turns a corner: sample indices, ascending.

    The turn at a sample is the angle between the chords from ``window`` samples back
    and to ``window`` samples ahead; a corner turns more than ``turn`` radians and is the
    sharpest sample within ``window`` of it. A curve of radius R turns only about
    ``window * step / R`` across the chords, and a small jog (two opposite turns) less
    than its offset over the window, so neither reads as a corner. A tight curve (a small
    ring) may turn that much, but it turns in proportion to the chords' length: a corner
    also turns at least ``CORNER_SHARPNESS`` of its turn across chords half as long.
    """
    n = len(points) - 1 if closed else len(points)
    if window < 1 or (not closed and n < 2 * window + 1):
        return np.zeros(0, dtype=int)
    ring = points[:n]
    index = np.arange(n) if closed else np.arange(window, n - window)
    angle = _turn_across(ring, index, window)
    half = _turn_across(ring, index, max(1, window // 2))
    angle = np.where(half >= CORNER_SHARPNESS * angle, angle, 0.0)
    picked: list[int] = []
    for k in np.argsort(-angle, kind="stable"):
        if angle[k] <= turn:
            break
        gaps = np.abs(np.array(picked, dtype=int) - index[k])
        if closed:
            gaps = np.minimum(gaps, n - gaps)
        if not picked or gaps.min() > window:
            picked.append(int(index[k]))
    return np.sort(np.array(picked, dtype=int))


def _turn_across(ring: np.ndarray, index: np.ndarray, window: int) -> np.ndarray:
    """The angle between the chords ``window`` samples back and ahead of each sample of ``index``."""
    n = len(ring)
    here = ring[index % n]
    back = here - ring[(index - window) % n]
    ahead = ring[(index + window) % n] - here
    return np.abs(
        np.mod(np.arctan2(ahead[:, 1], ahead[:, 0]) - np.arctan2(back[:, 1], back[:, 0]) + np.pi, 2 * np.pi) - np.pi
    )


def gaussian_filter_line(points: np.ndarray, sigma: float, closed: bool) -> np.ndarray:
    """Gaussian of ``sigma`` samples along evenly spaced points (P, 2); open ends stay put."""
    radius = min(int(np.ceil(3.0 * sigma)), len(points) - 2)
    if radius < 1:
        return points.copy()
    offsets = np.arange(-radius, radius + 1)
    kernel = np.exp(-0.5 * (offsets / sigma) ** 2)
    kernel /= kernel.sum()
    if closed:
        ring = points[:-1]
        padded = np.concatenate([ring[len(ring) - radius :], ring, ring[:radius]])
    else:
        # Odd reflection at each end keeps the end points fixed.
        left = 2.0 * points[0] - points[radius:0:-1]
        right = 2.0 * points[-1] - points[-2 : -radius - 2 : -1]
        padded = np.concatenate([left, points, right])
    smooth = np.column_stack([np.convolve(padded[:, axis], kernel, "valid") for axis in (0, 1)])
    if closed:
        return np.concatenate([smooth, smooth[:1]])
    smooth[0], smooth[-1] = points[0], points[-1]
    return smooth


def _unshrunk(points: np.ndarray, sigma: float, closed: bool) -> np.ndarray:
    """``gaussian_filter_line`` with a closed line's shrinkage taken back: a Gaussian shrinks
    a ring as it smooths it (its radius by exp(-sigma² / 2 R²): a fifth at full strength, a
    drawn wheel made smaller), so the smoothing of the smoothed ring is added back,
    2 G(x) - G(G(x)). Each wave of the line is kept by g (2 - g) for the Gaussian's g: the
    ring's size to within a few percent, while the fine wobble of tremor (g near 0) is
    still removed."""
    once = gaussian_filter_line(points, sigma, closed)
    if not closed:  # its ends are kept: an open line's bends flatten, it does not shrink
        return once
    return 2.0 * once - gaussian_filter_line(once, sigma, closed)


def _refit(smooth: np.ndarray, sigma: float, closed: bool, tolerance: float) -> np.ndarray:
    """Cubics through a smoothed line (P, 2): the fewest (1, 2, 4, ... at most one per
    two standard deviations, in samples) within ``tolerance`` (user units) of it."""
    n = len(smooth)
    most = int(np.clip(round(n / (2.0 * sigma)), 1, MAX_SMOOTH_SEGMENTS))
    probe = smooth[:: max(1, n // SMOOTH_SAMPLES)]  # the fit is checked at these points
    count = 3 if closed else 1
    while True:
        chain = fit_chain(smooth, count, closed)
        if count >= most or deviation(probe, cubic_points(chain, 32)) <= tolerance:
            return chain
        count = min(2 * count, most)


def smooth_chain(
    segments: np.ndarray, strength: float, corner_turn: float | None = None, corner_window: float = 0.0
) -> np.ndarray:
    """A smoother chain along the same path, ends kept; ``strength`` in [0, 1].

    The centre line is resampled at even steps (8 per segment, 256 to 2048), filtered by a Gaussian
    of standard deviation ``strength * SMOOTH_SIGMA_AT_FULL_STRENGTH * length`` (odd
    reflection at open ends keeps them fixed; a closed stroke is filtered around), its
    shrinkage taken back (``_unshrunk``), and
    refit as cubics through evenly spaced knots (``fit_chain``): the fewest (1, 2, 4, ...
    segments, at most one per two standard deviations) that stay within
    ``SMOOTH_FIT_TOLERANCE`` of the smoothed line. Strength 0 returns the chain unchanged.

    With ``corner_turn`` (radians), the corners that turn more than that across chords
    ``corner_window`` user units long (``corner_samples``) stay where and as sharp as they
    are: the pieces between them are smoothed and refit each with its ends kept.
    """
    flat = cubic_points(segments, 32)
    length = polyline_length(flat)
    if strength <= 0.0 or length == 0.0:
        return segments.copy()
    n = int(np.clip(8 * len(segments), SMOOTH_SAMPLES, MAX_SMOOTH_SAMPLES))
    points = even_points(flat, n)
    closed = bool(np.linalg.norm(points[0] - points[-1]) <= CLOSED_TOLERANCE * length)
    sigma = strength * SMOOTH_SIGMA_AT_FULL_STRENGTH * n  # in samples
    corners = np.zeros(0, dtype=int)
    if corner_turn is not None:
        corners = corner_samples(points, int(round(corner_window / (length / n))), corner_turn, closed)
    if len(corners) == 0:
        return _refit(_unshrunk(points, sigma, closed), sigma, closed, SMOOTH_FIT_TOLERANCE * length)
    if closed:  # open the ring at a corner: it is an end now, and stays put
        points = np.concatenate([np.roll(points[:-1], -corners[0], axis=0), points[corners[0] : corners[0] + 1]])
        corners = np.append(corners - corners[0], n)
    else:
        corners = np.concatenate([[0], corners, [n]])
    pieces = []
    for a, b in zip(corners[:-1], corners[1:]):
        piece = points[a : b + 1]
        piece_tolerance = SMOOTH_FIT_TOLERANCE * polyline_length(piece)
        pieces.append(_refit(_unshrunk(piece, sigma, False), sigma, False, piece_tolerance))
    return np.concatenate(pieces)


def round_chain(segments: np.ndarray, radius: float, drift: float, max_segments: int) -> np.ndarray:
    """The chain with every bend tighter than ``radius`` (user units) rounded, no point
    moving more than ``drift`` (user units); the ends of an open line kept (a closed one
    stays closed), the rest of the line as it was.

    The centre line is sampled every ``radius / ROUND_SAMPLES_PER_RADIUS`` (coarser where
    that would give more than ``max_segments`` or ``MAX_SMOOTH_SAMPLES`` samples); each
    pass moves the samples that turn more than a bend of ``radius`` does (the length
    around the sample over the radius, in radians) half way to their neighbours'
    midpoint, each kept within ``drift`` of where it started, until none does (or
    ``ROUND_PASSES``). A bend that
    cannot open up within ``drift`` (a hairpin) stays as round as that allows. The result
    is straight pieces through the samples, those on straight runs left out (kept: every
    sample that the pieces would otherwise pass further from than a chord turning as much
    as one sample may lies from its arc).
    """
    flat = cubic_points(segments, 32)
    length = polyline_length(flat)
    if length == 0.0 or radius <= 0.0 or drift <= 0.0:
        return segments.copy()
    n = int(np.clip(np.ceil(length / radius * ROUND_SAMPLES_PER_RADIUS), 2, min(max_segments, MAX_SMOOTH_SAMPLES)))
    points = even_points(flat, n)
    closed = bool(np.linalg.norm(points[0] - points[-1]) <= CLOSED_TOLERANCE * length)
    # Every point of the line lies within half a step of a sample: samples keep that much
    # more clear of ``drift``, so that no point of the line moves further.
    reach_limit = drift - 0.5 * length / n
    if reach_limit <= 0.0:
        return segments.copy()
    start = points[:-1].copy() if closed else points.copy()
    line = start.copy()
    inner = slice(None) if closed else slice(1, -1)
    for _ in range(ROUND_PASSES):
        before, after = (np.roll(line, 1, axis=0), np.roll(line, -1, axis=0)) if closed else (line[:-2], line[2:])
        here = line[inner]
        turn = np.abs(
            np.mod(np.arctan2(*(after - here).T[::-1]) - np.arctan2(*(here - before).T[::-1]) + np.pi, 2 * np.pi)
            - np.pi
        )
        # A bend of ``radius`` turns the length around a sample over the radius (samples
        # drawn together by the passes turn less each).
        around = 0.5 * (np.linalg.norm(after - here, axis=1) + np.linalg.norm(here - before, axis=1))
        sharp = turn > around / radius
        if not sharp.any():
            break
        moved = here + ROUND_STEP * (0.5 * (before + after) - here)
        offset = moved - start[inner]
        reach = np.linalg.norm(offset, axis=1, keepdims=True)
        moved = start[inner] + offset * np.minimum(1.0, reach_limit / np.maximum(reach, 1e-300))
        here[sharp] = moved[sharp]  # ``here`` is a view: this moves the samples of ``line``
    if closed:
        line = np.concatenate([line, line[:1]])
    # How far an arc of ``radius`` lies from a chord turning as much as one sample may.
    sagitta = radius * (1.0 - np.cos(0.5 * (length / n) / radius))
    return polyline_chain(line[rdp(line, sagitta)])


def _through(knots: np.ndarray) -> np.ndarray:
    """The uniform Catmull-Rom spline through knots (K + 1, 2) as K cubics (mirrored ends)."""
    padded = np.concatenate([2 * knots[:1] - knots[1:2], knots, 2 * knots[-1:] - knots[-2:-1]])
    p0, p1, p2, p3 = padded[:-3], padded[1:-2], padded[2:-1], padded[3:]
    return np.stack([p1, p1 + (p2 - p0) / 6.0, p2 - (p3 - p1) / 6.0, p2], axis=1)


def roughen_chain(segments: np.ndarray, amount: float, seed: int, diag: float, max_segments: int) -> np.ndarray:
    """The chain with hand tremor added until its tremor is about ``amount`` user units.

    Knots every ``ROUGHEN_KNOT_STEPS * STYLE_STEP_FRAC * diag`` along the line (at most
    ``max_segments`` pieces) move sideways by Gaussian noise (seeded; the ends
    stay) and a Catmull-Rom spline goes through them; the noise is rescaled (up to
    ROUGHEN_ITERATIONS times) until the measured tremor (the profile's, in user units) is
    within ROUGHEN_TOLERANCE of ``amount``, the knots never moving more than
    ROUGHEN_MAX_GAIN times the amount (a tremor much over 0.04 % of the diagonal turns
    most points by more than SHARP_TURN, which the measure leaves out as corners, so it
    comes out smaller than asked). A chain with that much tremor
    already is returned unchanged.
    """
    flat = cubic_points(segments, 32)
    length = polyline_length(flat)
    target = amount

    def measure(chain: np.ndarray) -> float:
        return shape_number(stroke_tremor, chain, diag) * diag / PERCENT

    before = measure(segments)
    if length == 0.0 or target <= before:
        return segments.copy()
    pieces = int(np.clip(np.ceil(length / (ROUGHEN_KNOT_STEPS * STYLE_STEP_FRAC * diag)), 2, max_segments))
    base = even_points(flat, pieces)
    tangents = np.gradient(base, axis=0)
    normals = np.column_stack([-tangents[:, 1], tangents[:, 0]])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-300)
    noise = np.random.default_rng(seed).normal(0.0, 1.0, pieces + 1)
    noise[0] = noise[-1] = 0.0

    def shaken(scale: float) -> np.ndarray:
        return _through(base + normals * (scale * noise)[:, None])

    wanted = np.sqrt(target**2 - before**2)  # the tremor to add (they add like RMS values)
    scale = wanted
    trial = shaken(scale)
    for _ in range(ROUGHEN_ITERATIONS):
        measured = measure(trial)
        added = np.sqrt(max(measured**2 - before**2, 0.0))
        if added <= 0.0 or abs(measured - target) <= ROUGHEN_TOLERANCE * target:
            break
        scale = float(np.clip(scale * wanted / added, wanted / ROUGHEN_MAX_GAIN, wanted * ROUGHEN_MAX_GAIN))
        trial = shaken(scale)
    return trial

"""The wheels a drawing holds already: rings found by a circular Hough transform.

A drawn wheel is a circle centred in the lower half of the drawing's box B whose rim, and
each quarter of it, is mostly ink; a wheel arch (the upper half of a ring) or a corner a
circle touches on two sides is not. The shape drawers give a missing wheel the drawn
one's size and a bicycle's frame the drawn wheels' hubs.
"""

from __future__ import annotations

import numpy as np

from autosketch.guide.freespace import dilate
from autosketch.guide.shape_outline import OPENING_WIDTHS, Outline

# A circle of the drawing is a drawn wheel when at least this share of its rim, and of
# each quarter of it, is ink: a hand-drawn ring closes roughly and wobbles off a true
# circle over the rest; a wheel arch (the upper half of a ring) or a corner that a circle
# touches on two sides is no wheel.
RIM_SHARE = 0.5
# The circles of the Hough transform looked at for a drawn wheel, most ink first; the
# transform sees the ink at most HOUGH_SIDE pixels across (the default canvas) and tries
# at most MAX_RADII radii.
CIRCLES_SEEN = 20
HOUGH_SIDE = 256
MAX_RADII = 64
# A drawn wheel's rim is looked for in this many directions round its Hough circle, out
# to this many times its radius (a hand-drawn wheel is an oval a circle fits inside).
RIM_BINS = 16
RIM_REACH = 2.0


def drawn_wheels(o: Outline) -> list[tuple[float, float, float]]:
    """The wheels drawn already: (x, y, radius) of each circle centred in B's lower half
    whose rim, and each quarter of it (``_all_round``), is at least ``RIM_SHARE`` ink (a circular Hough transform of the ink's centre
    lines, a pixel either side), the longest rim first (a small circle round a junction
    of strokes is mostly ink too, but short)."""
    from skimage.morphology import skeletonize
    from skimage.transform import hough_circle, hough_circle_peaks

    b = o.box
    # On a large canvas the ink is looked at HOUGH_SIDE pixels across (block maxima): the
    # transform's work and memory grow with pixels times radii.
    scale = max(1, int(np.ceil(max(o.ink.shape) / HOUGH_SIDE)))
    small = _block_any(o.ink, scale)
    smallest = max(OPENING_WIDTHS * o.line_width / 2 / scale, 2.0)
    largest = max(b.height / 2 / scale, smallest + 1)
    step = max(o.line_width / 2 / scale, 1.0, (largest - smallest) / MAX_RADII)
    radii = np.arange(smallest, largest, step)
    lines = dilate(skeletonize(small), 1)
    votes = hough_circle(lines, radii)
    # The peaks of each radius on its own: a wheel and its hub share a centre, and the
    # hub's small ring is as much ink as the wheel's, so peaks across radii would keep one.
    found = [(float(v), x, y, float(r)) for k in range(len(radii))
             for v, x, y, r in zip(*hough_circle_peaks(votes[k : k + 1], radii[k : k + 1],
                                                       min_xdistance=int(smallest), min_ydistance=int(smallest),
                                                       threshold=RIM_SHARE, total_num_peaks=CIRCLES_SEEN),
                                   strict=True)]  # fmt: skip
    circles = [(v * r, float(x) * scale, float(y) * scale, r * scale) for v, x, y, r in found
               if y * scale > (b.y0 + b.y1) / 2
               # The radii are tried a step apart: a rim is looked for half a step either side.
               and max(_all_round(lines, x, y, r + d) for d in (-step / 2, 0.0, step / 2)) >= RIM_SHARE]  # fmt: skip
    return [(x, y, _rim_radius(o.ink, x, y, r)) for _, x, y, r in sorted(circles, reverse=True)[:CIRCLES_SEEN]]


def _block_any(mask: np.ndarray, scale: int) -> np.ndarray:
    """(H, W) bool -> (ceil(H / scale), ceil(W / scale)): whether each block holds any True."""
    if scale == 1:
        return mask
    height, width = mask.shape
    padded = np.zeros((-(-height // scale) * scale, -(-width // scale) * scale), dtype=bool)
    padded[:height, :width] = mask
    blocks = padded.reshape(padded.shape[0] // scale, scale, padded.shape[1] // scale, scale)
    return np.asarray(blocks.any(axis=(1, 3)), dtype=bool)


def _all_round(lines: np.ndarray, x: float, y: float, r: float) -> float:
    """The least share of ink over the four quarters of the circle (x, y, r): a wheel's rim
    goes all round its hub; a wheel arch (its upper half) or a corner a circle touches on
    two sides does not."""
    t = np.linspace(0.0, 2 * np.pi, 4 * RIM_BINS, endpoint=False)
    xs = np.clip((x + r * np.cos(t)).astype(int), 0, lines.shape[1] - 1)
    ys = np.clip((y + r * np.sin(t)).astype(int), 0, lines.shape[0] - 1)
    return float(lines[ys, xs].reshape(4, RIM_BINS).mean(axis=1).min())


def _rim_radius(ink: np.ndarray, x: float, y: float, r: float) -> float:
    """The radius of the ring drawn round (x, y): over ``RIM_BINS`` directions, the median
    of the farthest ink within ``RIM_REACH`` r (a hand-drawn wheel is an oval round the
    Hough circle; a spoke or a frame line out of it is one direction in many)."""
    ys, xs = np.nonzero(ink)
    dx, dy = xs + 0.5 - x, ys + 0.5 - y
    dist = np.hypot(dx, dy)
    near = dist <= RIM_REACH * r
    bins = ((np.arctan2(dy[near], dx[near]) + np.pi) / (2 * np.pi) * RIM_BINS).astype(int) % RIM_BINS
    far = np.zeros(RIM_BINS)
    np.maximum.at(far, bins, dist[near])
    return float(max(np.median(far), r / 2))

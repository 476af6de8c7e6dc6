"""Clipping cubic chains to a box: the parts of a stroke that can put ink on the canvas.

A cubic lies inside the convex hull of its control points, so a segment whose control
points all lie inside the box is kept whole, one whose control points all lie beyond one
side of it is dropped, and one that straddles the boundary is halved (de Casteljau) until
its pieces are one of those two, or no longer than ``tolerance``. Work grows with the
number of boundary crossings times log2(segment length / tolerance), never with how far
a segment reaches: a line to (1e7, 1e7) on a 100-unit canvas costs a few dozen halvings.
"""

from __future__ import annotations

import numpy as np

# Halvings of one segment at most: a piece's t0 (a multiple of 2**-depth in [0, 1)) stays
# exact in float64's 52-bit mantissa. Deeper pieces straddling the boundary are dropped.
_MAX_DEPTH = 52


def split_cubics(segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Halve each cubic at t = 1/2 (de Casteljau). segments: (S, 4, 2) -> two (S, 4, 2)."""
    p0, p1, p2, p3 = (segments[:, i] for i in range(4))
    a, b, c = (p0 + p1) / 2, (p1 + p2) / 2, (p2 + p3) / 2
    d, e = (a + b) / 2, (b + c) / 2
    mid = (d + e) / 2
    return np.stack([p0, a, d, mid], axis=1), np.stack([mid, e, c, p3], axis=1)


def clip_chain(segments: np.ndarray, box: tuple[float, float, float, float], tolerance: float) -> list[np.ndarray]:
    """The runs of a cubic chain that lie within ``box`` (up to ``tolerance`` beyond it).

    Args:
        segments: (S, 4, 2) control points of one chain, in order.
        box: (xmin, ymin, xmax, ymax).
        tolerance: pieces straddling the boundary are halved until their control
            polygon's bounding box is no longer than this on either side (> 0).

    Returns:
        The kept runs in chain order, each (S_i, 4, 2); a run ends where a dropped piece
        was. Empty when nothing of the chain lies within the box.
    """
    if not tolerance > 0:
        raise ValueError(f"tolerance must be positive, got {tolerance}")
    lo, hi = np.array(box[:2], np.float64), np.array(box[2:], np.float64)
    pieces = np.asarray(segments, np.float64)
    # Where each piece lies along the chain: its segment, and its t range [t0, t0 + span).
    segment = np.arange(len(pieces))
    t0 = np.zeros(len(pieces))
    span = np.ones(len(pieces))
    kept: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
    for _ in range(_MAX_DEPTH + 1):
        if not len(pieces):
            break
        low, high = pieces.min(axis=1), pieces.max(axis=1)
        inside = np.all((low >= lo) & (high <= hi), axis=1)
        outside = np.any((high < lo) | (low > hi), axis=1)
        small = np.all(high - low <= tolerance, axis=1)
        keep = inside | (small & ~outside)
        kept.append((pieces[keep], segment[keep], t0[keep], span[keep]))
        split = ~(keep | outside)
        first, second = split_cubics(pieces[split])
        half = span[split] / 2
        pieces = np.concatenate([first, second])
        segment = np.concatenate([segment[split], segment[split]])
        t0 = np.concatenate([t0[split], t0[split] + half])
        span = np.concatenate([half, half])
    return _runs(*(np.concatenate(parts) for parts in zip(*kept))) if kept else []


def _runs(pieces: np.ndarray, segment: np.ndarray, t0: np.ndarray, span: np.ndarray) -> list[np.ndarray]:
    """Kept pieces sorted along the chain, cut wherever the piece before was dropped."""
    if not len(pieces):
        return []
    order = np.lexsort((t0, segment))
    pieces, segment, t0, span = pieces[order], segment[order], t0[order], span[order]
    end_segment, end_t = segment[:-1], t0[:-1] + span[:-1]
    follows = ((segment[1:] == end_segment) & (t0[1:] == end_t)) | (
        (segment[1:] == end_segment + 1) & (t0[1:] == 0.0) & (end_t == 1.0)
    )
    return np.split(pieces, np.flatnonzero(~follows) + 1)

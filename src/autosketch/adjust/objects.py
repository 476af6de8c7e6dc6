"""New objects: the connected groups of new strokes, each judged at its own scale.

Stage 1 draws each thing the plan asks for as its own cluster of strokes: a house, a
little figure beside it, a thin line of grass. Stage 2 must keep each of them
recognisable, so every length it decides by (the gap it closes, the spur it prunes, the
speck it drops, how far the guard lets a line move) is measured against the object the
line belongs to, never against the whole drawing: a small figure drawn in thin lines is
judged by its own thin lines, not by the house's thick ones.

Two strokes belong to one object when their inks come within a line width (the wider
of the two) of each other: the gap consolidation closes, two lines closer than that
read as one.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from autosketch.adjust import ops
from autosketch.geometry.bezier import cubic_points

# Samples along each stroke, this many per width of the thinnest stroke (a gap is then
# measured to within a quarter of that width).
SAMPLES_PER_WIDTH = 2.0
# At most this many samples per stroke (bounded work on a hairline across the canvas).
MAX_SAMPLES = 4000


def _samples(chain: np.ndarray, step: float) -> np.ndarray:
    """Points along a cubic chain (S, 4, 2) at most about ``step`` apart: (P, 2)."""
    rough = cubic_points(chain, 16)
    count = int(np.clip(np.ceil(ops.chain_length(chain) / step), 1, MAX_SAMPLES))
    return ops.even_points(rough, count)


def object_groups(chains: list[np.ndarray], widths: list[float]) -> list[np.ndarray]:
    """The strokes of each new object (module docstring), largest object first.

    Args:
        chains: the strokes' cubic chains, each (S, 4, 2), user units.
        widths: their widths, user units.

    Returns:
        One int array of stroke indices per object, ascending; together they hold every
        index once.
    """
    if not chains:
        return []
    widths_arr = np.asarray(widths, dtype=float)
    step = max(float(widths_arr.min()), 1e-9) / SAMPLES_PER_WIDTH
    samples = [_samples(c, step) for c in chains]
    owner = np.concatenate([np.full(len(s), i) for i, s in enumerate(samples)])
    points = np.concatenate(samples)
    # Ink to ink within the wider line's width: centre lines within half of each width
    # plus the wider one (a sample step short at most, added back).
    pairs = cKDTree(points).query_pairs(2.0 * float(widths_arr.max()) + step, output_type="ndarray")
    a, b = owner[pairs[:, 0]], owner[pairs[:, 1]]
    gap = np.linalg.norm(points[pairs[:, 0]] - points[pairs[:, 1]], axis=1)
    wa, wb = widths_arr[a], widths_arr[b]
    near = (a != b) & (gap <= 0.5 * (wa + wb) + np.maximum(wa, wb) + step)
    count = len(chains)
    graph = coo_matrix((np.ones(int(near.sum())), (a[near], b[near])), shape=(count, count))
    _, labels = connected_components(graph, directed=False)
    groups = [np.flatnonzero(labels == k) for k in range(labels.max() + 1)]
    length = [sum(ops.chain_length(chains[i]) for i in g) for g in groups]
    return [groups[k] for k in np.argsort(length, kind="stable")[::-1]]

"""Shapes drawn round a centre: a sun's rays and a flower's petals.

The centre is the drawing's round part: for rays the largest space its ink encloses (a
sun's disc: ``Outline.dial``), for petals its head (the largest enclosed space near its
top: a flower's heart on its stem, ``Outline.head``), else the drawing's box; r is that
box's smaller half side.

- ``rays``: ``RAYS`` straight lines pointing out from the centre (or as many as the prompt
  counts), each starting ``RAY_GAP_WIDTHS`` line widths off the rim and ``RAY_LENGTH`` r
  long;
- ``petals``: ``PETALS`` loops (or as many as counted) round the heart, each an oval
  touching its rim, ``PETAL_LENGTH`` r long and ``PETAL_WIDTH`` r wide.
"""

from __future__ import annotations

import numpy as np

from autosketch.guide.plan import PlanItem
from autosketch.guide.shape_outline import Outline, arc

# The rays and petals a quick drawing carries, unless the prompt counts them.
RAYS = 8
PETALS = 6
# A ray starts this many line widths off the disc's rim (a sun's rays stand clear of it)
# and is this share of the disc's radius long.
RAY_GAP_WIDTHS = 2.0
RAY_LENGTH = 0.6
# A petal is this share of the heart's radius long and wide: six of them ring it, each
# clear of its neighbours (their centres lie 1.6 r out, 1.7 r apart).
PETAL_LENGTH = 1.2
PETAL_WIDTH = 0.9


def _centre(o: Outline) -> tuple[float, float, float]:
    b = o.box
    return (b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, min(b.width, b.height) / 2


def _angles(n: int) -> np.ndarray:
    """``n`` directions evenly round, the first straight up (radians, y down)."""
    return -np.pi / 2 + 2 * np.pi * np.arange(n) / n


def rays(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    cx, cy, r = _centre(o.dial())
    start = r + RAY_GAP_WIDTHS * o.line_width
    count = n if item.count is not None else RAYS
    return [
        np.array([[cx + start * np.cos(a), cy + start * np.sin(a)],
                  [cx + (start + RAY_LENGTH * r) * np.cos(a), cy + (start + RAY_LENGTH * r) * np.sin(a)]])
        for a in _angles(count)
    ]  # fmt: skip


def petals(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    cx, cy, r = _centre(o.head())
    long, wide = PETAL_LENGTH * r / 2, PETAL_WIDTH * r / 2
    count = n if item.count is not None else PETALS
    loops = []
    for a in _angles(count):
        oval = arc((0.0, 0.0), (long, wide), 0.0, 2 * np.pi, o.step)  # along x, then turned to a
        turn = np.array([[np.cos(a), np.sin(a)], [-np.sin(a), np.cos(a)]])
        loops.append(oval @ turn + [cx + (r + long) * np.cos(a), cy + (r + long) * np.sin(a)])
    return loops

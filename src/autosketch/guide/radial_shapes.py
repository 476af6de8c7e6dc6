"""Shapes drawn round a centre: a sun's rays and a flower's petals.

The centre is the drawing's round part: for rays the largest space its ink encloses (a
sun's disc: ``Outline.dial``), for petals its head (the largest enclosed space near its
top: a flower's heart on its stem, ``Outline.head``), else the drawing's box; r is that
box's smaller half side.

- ``rays``: ``RAYS`` straight lines pointing out from the centre (or as many as the prompt
  counts), each starting ``RAY_GAP_WIDTHS`` line widths off the rim and ``RAY_LENGTH`` r
  long;
- ``petals``: ``PETALS`` loops (or as many as counted) round the heart, each an oval
  touching its rim, ``PETAL_LENGTH`` r long and ``PETAL_WIDTH`` r wide;
- ``fronds``: ``FRONDS`` arching leaves (or as many as counted) out of the top of the
  drawing (a palm's trunk: its highest ink), spread over the upper half turn, each rising
  and drooping back down, ``FROND_LENGTH`` of B's height long.
"""

from __future__ import annotations

import numpy as np

from autosketch.guide.plan import PlanItem
from autosketch.guide.shape_outline import Outline, arc, quadratic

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
# A palm's fronds: six, each reaching this share of the palm's height out from its top
# (drawn palms carry a crown about as wide as they are tall), the outermost this far off
# level (radians) and the tips drooping this share of their reach below where they rise to.
FRONDS = 6
FROND_LENGTH = 0.45
FROND_LOWEST = np.radians(15.0)
FROND_DROOP = 0.6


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


def fronds(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    top = int(b.y0)
    rows = o.ink[top : top + max(int(2 * o.line_width), 1) + 1]
    cols = np.flatnonzero(rows.any(axis=0))
    cx = float(cols.mean()) + 0.5 if cols.size else (b.x0 + b.x1) / 2
    length = FROND_LENGTH * b.height
    count = n if item.count is not None else FRONDS
    # Directions across the upper half turn (y down: up is -pi/2), from left to right.
    angles = np.linspace(-np.pi + FROND_LOWEST, -FROND_LOWEST, max(count, 1))
    leaves = []
    for a in angles:
        reach = np.array([np.cos(a), np.sin(a)]) * length
        control = (cx + reach[0], top + reach[1])
        tip = (cx + 1.3 * reach[0], top + reach[1] + FROND_DROOP * length)
        leaves.append(quadratic((cx, float(top)), control, tip, o.step))
    return leaves

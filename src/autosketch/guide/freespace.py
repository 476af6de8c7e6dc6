"""Free space on a canvas: where a clip-art box may go, away from the input ink.

Pixel masks are (H, W) bool arrays, True on ink (or on what is blocked); boxes are
``Box`` rectangles in pixels (x to the right, y down). Free space is the canvas minus
the ink dilated by ``margin`` (a square neighbourhood), minus a border of ``margin``,
minus the regions the ink encloses (the inside of a drawn house: only space connected
to the canvas edge is free). Summed-area tables answer "does this box cover anything
blocked" for many boxes at once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

import numpy as np
from scipy.ndimage import label

# Enclosed regions are found on a grid this many cells on its longer side.
_ENCLOSURE_GRID = 160


@dataclass(frozen=True)
class Box:
    """An axis-aligned rectangle in pixels: x0 <= x1, y0 <= y1 (y down)."""

    x0: float
    y0: float
    x1: float
    y1: float

    @property
    def width(self) -> float:
        return self.x1 - self.x0

    @property
    def height(self) -> float:
        return self.y1 - self.y0

    @property
    def center(self) -> tuple[float, float]:
        return ((self.x0 + self.x1) / 2.0, (self.y0 + self.y1) / 2.0)

    def shifted(self, dx: float, dy: float) -> Box:
        return Box(self.x0 + dx, self.y0 + dy, self.x1 + dx, self.y1 + dy)

    def scaled(self, factor: float) -> Box:
        """Scaled about the origin (for boxes in a group's local frame)."""
        return Box(self.x0 * factor, self.y0 * factor, self.x1 * factor, self.y1 * factor)

    def overlaps(self, other: Box, pad: float = 0.0) -> bool:
        return not (
            self.x1 + pad <= other.x0
            or other.x1 + pad <= self.x0
            or self.y1 + pad <= other.y0
            or other.y1 + pad <= self.y0
        )

    def as_list(self, digits: int = 1) -> list[float]:
        return [round(v, digits) for v in (self.x0, self.y0, self.x1, self.y1)]


def ink_bbox(mask: np.ndarray) -> Box | None:
    """The bounding box of the True pixels (pixel edges), or None if there are none."""
    rows = np.flatnonzero(mask.any(axis=1))
    cols = np.flatnonzero(mask.any(axis=0))
    if rows.size == 0:
        return None
    return Box(float(cols[0]), float(rows[0]), float(cols[-1] + 1), float(rows[-1] + 1))


def dilate(mask: np.ndarray, radius: int) -> np.ndarray:
    """Binary dilation by a (2 radius + 1)² square. mask: (H, W) bool -> (H, W) bool."""
    if radius <= 0:
        return mask.astype(bool, copy=True)
    h, w = mask.shape
    table = integral(mask)
    y0 = np.clip(np.arange(h) - radius, 0, h)
    y1 = np.clip(np.arange(h) + radius + 1, 0, h)
    x0 = np.clip(np.arange(w) - radius, 0, w)
    x1 = np.clip(np.arange(w) + radius + 1, 0, w)
    sums = table[y1][:, x1] - table[y0][:, x1] - table[y1][:, x0] + table[y0][:, x0]
    return sums > 0


def free_space(ink: np.ndarray, margin: int, enclosures: bool = False) -> np.ndarray:
    """True where a box may go: away from the dilated ink and the canvas border, and
    outside the regions the ink encloses (inside them too with ``enclosures``: what goes
    in a drawn thing). ink: (H, W) bool -> (H, W) bool."""
    blocked = dilate(ink, margin)
    if not enclosures:
        blocked |= enclosed(ink)
    if margin > 0:
        blocked[:margin] = blocked[-margin:] = True
        blocked[:, :margin] = blocked[:, -margin:] = True
    return ~blocked


def pieces(ink: np.ndarray, reach: int) -> tuple[np.ndarray, list[Box]]:
    """The pieces of ``ink`` ((H, W) bool), strokes within ``reach`` pixels of each other
    joined: their labels ((H, W) int, 0 off the ink's grown neighbourhood, piece k as k + 1)
    and the box of each piece's own ink, in label order (each piece grows from ink, so
    each has a box)."""
    labels, count = label(dilate(ink, max(int(reach), 1)))
    return labels, [cast(Box, ink_bbox((labels == k) & ink)) for k in range(1, count + 1)]


def enclosed(ink: np.ndarray) -> np.ndarray:
    """True on pixels the ink walls off from the canvas edge (the inside of a drawn box).

    Computed on a coarse grid (ink max-pooled into cells, so gaps narrower than a cell
    count as closed) by flooding from the border through empty cells.
    """
    h, w = ink.shape
    cell = max(1, int(np.ceil(max(h, w) / _ENCLOSURE_GRID)))
    gh, gw = -(-h // cell), -(-w // cell)
    padded = np.zeros((gh * cell, gw * cell), dtype=bool)
    padded[:h, :w] = ink
    walls = cast(np.ndarray, padded.reshape(gh, cell, gw, cell).any(axis=(1, 3)))  # axis given: an array
    outside = np.zeros_like(walls)
    outside[0, :], outside[-1, :], outside[:, 0], outside[:, -1] = (
        ~walls[0, :],
        ~walls[-1, :],
        ~walls[:, 0],
        ~walls[:, -1],
    )
    while True:
        grown = outside.copy()
        grown[1:] |= outside[:-1]
        grown[:-1] |= outside[1:]
        grown[:, 1:] |= outside[:, :-1]
        grown[:, :-1] |= outside[:, 1:]
        grown &= ~walls
        if np.array_equal(grown, outside):
            break
        outside = grown
    inside = ~outside & ~walls
    return np.repeat(np.repeat(inside, cell, axis=0), cell, axis=1)[:h, :w]


def integral(mask: np.ndarray) -> np.ndarray:
    """(H + 1, W + 1) int64 summed-area table of a (H, W) mask."""
    table = np.zeros((mask.shape[0] + 1, mask.shape[1] + 1), dtype=np.int64)
    table[1:, 1:] = np.cumsum(np.cumsum(mask, axis=0, dtype=np.int64), axis=1)
    return table


def box_sums(table: np.ndarray, y0, x0, y1, x1) -> np.ndarray:
    """Number of True pixels in [y0, y1) × [x0, x1) (pixel rows/columns the boxes touch)."""
    h, w = table.shape[0] - 1, table.shape[1] - 1
    r0 = np.clip(np.floor(y0).astype(np.int64), 0, h)
    c0 = np.clip(np.floor(x0).astype(np.int64), 0, w)
    r1 = np.clip(np.ceil(y1).astype(np.int64), 0, h)
    c1 = np.clip(np.ceil(x1).astype(np.int64), 0, w)
    return table[r1, c1] - table[r0, c1] - table[r1, c0] + table[r0, c0]


def fill_box(mask: np.ndarray, box: Box, pad: float) -> None:
    """Set ``mask`` True on ``box`` grown by ``pad`` pixels on every side (clipped to the mask)."""
    h, w = mask.shape
    r0, r1 = max(0, int(np.floor(box.y0 - pad))), min(h, int(np.ceil(box.y1 + pad)))
    c0, c1 = max(0, int(np.floor(box.x0 - pad))), min(w, int(np.ceil(box.x1 + pad)))
    mask[r0:r1, c0:c1] = True

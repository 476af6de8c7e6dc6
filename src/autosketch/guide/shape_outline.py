"""The outline a part is drawn on (the drawing's ink seen from its box B, w x h) and the
primitives the shape drawers lay their strokes out with: arcs, polylines, even spreads.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.ndimage import binary_fill_holes, binary_opening, label

from autosketch.guide.freespace import Box, dilate, ink_bbox
from autosketch.guide.words import word_heights

# An opening in the underside narrower than this many line widths is a gap between two
# strokes, not an arch a wheel sits in: the smallest legible ring is about that wide.
OPENING_WIDTHS = 4.0
# A shape's outline points lie this many line widths apart: the pen's own resolution.
SAMPLE_WIDTHS = 1.0
# Gaps a pen leaves at joins (an outline not quite closed, a felt tip's breaks) are closed
# up to twice this share of the canvas's shorter side: half the clip-art layout's gap
# between separate things (3 %), so things drawn apart stay apart.
JOIN_SHARE = 0.015
# Words that stretch a part's shape along its length ("long ears": ``length_factor``).
LENGTH_WORDS = word_heights("length_words")
# The space a head encloses is at least this share of the drawing's box: an eye's ring or
# the gap in a letter is not a head.
HEAD_SHARE = 0.02


@dataclass(frozen=True)
class Outline:
    """The drawing's ink seen from its box: B and its line width.

    Attributes:
        ink: (H, W) bool.
        box: B, the ink's box (pixel edges).
        line_width: pixels.
        ground: the row the drawing stands on when it has a ground line (``ground_marks``
            peeled it off ``ink``), else None.
    """

    ink: np.ndarray
    box: Box
    line_width: float
    ground: float | None = None

    @property
    def step(self) -> float:
        return max(SAMPLE_WIDTHS * self.line_width, 1.0)

    def lowest(self) -> tuple[np.ndarray, np.ndarray]:
        """(xs, ys): each of B's columns with ink and its lowest ink row, (N,) each."""
        x0, x1 = int(self.box.x0), int(self.box.x1)
        columns = self.ink[:, x0:x1]
        has = columns.any(axis=0)
        low = self.ink.shape[0] - 1 - np.argmax(columns[::-1], axis=0)
        return np.arange(x0, x1)[has].astype(float), low[has].astype(float)

    def highest(self) -> tuple[np.ndarray, np.ndarray]:
        """(xs, ys): each of B's columns with ink and its highest ink row, (N,) each."""
        x0, x1 = int(self.box.x0), int(np.ceil(self.box.x1))
        columns = self.ink[:, x0:x1]
        has = columns.any(axis=0)
        return np.arange(x0, x1)[has].astype(float), np.argmax(columns, axis=0)[has].astype(float)

    def highest_at(self, x: float) -> float:
        """The highest ink row within a line width of column ``x``, B's top when none."""
        lo, hi = int(max(x - self.line_width, 0)), int(min(x + self.line_width + 1, self.ink.shape[1]))
        rows = np.flatnonzero(self.ink[:, lo:hi].any(axis=1))
        return float(rows[0]) if rows.size else self.box.y0

    def lowest_at(self, x: float) -> float:
        """The lowest ink row within a line width of column ``x``, B's bottom when none."""
        lo, hi = int(max(x - self.line_width, 0)), int(min(x + self.line_width + 1, self.ink.shape[1]))
        rows = np.flatnonzero(self.ink[:, lo:hi].any(axis=1))
        return float(rows[-1] + 1) if rows.size else self.box.y1

    def end_tops(self) -> tuple[float, float]:
        """The mean highest ink row over the left and over the right quarter of B."""
        b = self.box
        quarter = b.width / 4
        left = np.mean([self.highest_at(x) for x in np.linspace(b.x0, b.x0 + quarter, 5)])
        right = np.mean([self.highest_at(x) for x in np.linspace(b.x1 - quarter, b.x1, 5)])
        return float(left), float(right)

    def head(self) -> Outline:
        """The drawing's head, where a face's parts go: the largest space its ink encloses
        whose top lies in B's top third (a snowman's top ball, a figure's head, a face's
        outline; gaps at its joins closed: ``join_radius``), at least ``HEAD_SHARE`` of B,
        grown to its outline;
        when it encloses none, its main piece (``main_piece``)."""
        return self._largest_space(self.box.y0 + self.box.height / 3) or self.main_piece()

    def top_space(self) -> Outline:
        """The space the ink encloses whose top is highest (a rooster's small head above its
        body), at least ``OPENING_WIDTHS`` line widths across each way, grown to its outline;
        its main piece when it encloses none."""
        holes, count = label(binary_fill_holes(self.ink) & ~self.ink)
        least = OPENING_WIDTHS * self.line_width
        best: Box | None = None
        for k in range(1, count + 1):
            found = ink_bbox(holes == k)
            if found is not None and min(found.width, found.height) >= least and (best is None or found.y0 < best.y0):
                best = found
        if best is None:
            return self.main_piece()
        grow = self.line_width
        return replace(self, box=Box(best.x0 - grow, best.y0 - grow, best.x1 + grow, best.y1 + grow))

    def has_head(self) -> bool:
        """Whether the drawing encloses a head (``head``): a figure's, not a tree's trunk."""
        return self._largest_space(self.box.y0 + self.box.height / 3) is not None

    def dial(self) -> Outline:
        """The drawing's dial, where a clock's numbers go: the largest space its ink
        encloses anywhere (at least ``HEAD_SHARE`` of B, grown by a line width), else the
        whole drawing (itself)."""
        return self._largest_space(self.box.y1) or self

    @property
    def join_radius(self) -> int:
        """Pixels by which the ink is grown to close the gaps a pen leaves at joins: a line
        width, or ``JOIN_SHARE`` of the canvas's shorter side when more."""
        return int(np.ceil(max(self.line_width, JOIN_SHARE * min(self.ink.shape))))

    def _largest_space(self, top_above: float) -> Outline | None:
        """The largest space the ink encloses whose top is above ``top_above``, or None: as
        drawn or with the gaps a pen leaves at joins closed (``join_radius``), whichever is
        larger (a head left open at a join is larger than the closed tuft of a tail)."""
        found = [
            space
            for space in (self._space_in(self.ink, 0, top_above),
                          self._space_in(dilate(self.ink, self.join_radius), self.join_radius, top_above))
            if space is not None
        ]  # fmt: skip
        return max(found, key=lambda o: o.box.width * o.box.height, default=None)

    def _space_in(self, ink: np.ndarray, grown: int, top_above: float) -> Outline | None:
        b = self.box
        holes, count = label(binary_fill_holes(ink) & ~ink)
        best: Box | None = None
        for k in range(1, count + 1):
            found = ink_bbox(holes == k)
            if found is None or found.y0 > top_above:
                continue
            found = Box(found.x0 - grown, found.y0 - grown, found.x1 + grown, found.y1 + grown)  # as drawn
            if found.width * found.height >= HEAD_SHARE * b.width * b.height and (
                best is None or found.width * found.height > best.width * best.height
            ):
                best = found
        if best is None:
            return None
        grow = self.line_width
        return replace(self, box=Box(best.x0 - grow, best.y0 - grow, best.x1 + grow, best.y1 + grow))

    def main_piece(self) -> Outline:
        """The drawing seen from the box of its largest piece of ink (most ink pixels), its
        pieces joined across the gaps a pen leaves (``join_radius``): the figure, not the
        twig or the tuft of grass beside it. Itself when it has no ink."""
        pieces, count = label(dilate(self.ink, self.join_radius))
        if count <= 1:
            return self
        sizes = np.bincount(pieces[self.ink], minlength=count + 1)
        found = ink_bbox(self.ink & (pieces == int(np.argmax(sizes[1:])) + 1))
        return self if found is None else replace(self, box=found)

    def body(self) -> Outline:
        """The drawing seen from the box of its solid body: its ink filled in and opened by
        a disk ``OPENING_WIDTHS`` line widths across, so that lines (a thread it hangs from,
        a stalk, drawn legs) fall away, the largest piece left and those within
        ``join_radius`` of it (a spider's head and abdomen); itself when nothing is left."""
        radius = max(int(round(OPENING_WIDTHS * self.line_width / 2)), 1)
        disk = np.hypot(*np.mgrid[-radius : radius + 1, -radius : radius + 1]) <= radius
        solid = binary_opening(binary_fill_holes(self.ink), structure=disk)
        pieces, count = label(dilate(solid, self.join_radius))
        if count == 0:
            return self
        sizes = np.bincount(pieces[solid], minlength=count + 1)
        found = ink_bbox(solid & (pieces == int(np.argmax(sizes[1:])) + 1))
        return self if found is None else replace(self, box=found)

    def side_at(self, y: float, sign: int) -> float:
        """The outermost ink column on the side ``sign`` (+1 right, -1 left) of B's middle
        within a line width of row ``y``; B's side when none."""
        lo, hi = int(max(y - self.line_width, 0)), int(min(y + self.line_width + 1, self.ink.shape[0]))
        cols = np.flatnonzero(self.ink[lo:hi].any(axis=0))
        cols = cols[(cols + 0.5 - (self.box.x0 + self.box.x1) / 2) * sign > 0]
        if not cols.size:
            return self.box.x1 if sign > 0 else self.box.x0
        return float(cols[-1] + 1) if sign > 0 else float(cols[0])


def upper_hull(xs: np.ndarray, ys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The upper convex hull (y down: the smallest y) of the points (xs, ys), xs sorted:
    the line a back or a roof is laid over the highest ink with."""
    hull: list[tuple[float, float]] = []
    for p in zip(xs.tolist(), ys.tolist(), strict=True):
        while len(hull) >= 2:
            (ax, ay), (bx, by) = hull[-2], hull[-1]
            if (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax) < 0:  # b lies below the line a-p
                hull.pop()
            else:
                break
        hull.append(p)
    return np.array([h[0] for h in hull]), np.array([h[1] for h in hull])


def length_factor(what: str) -> float:
    """How much a part's words stretch its shape along its length (``length_words`` in
    data/words.toml: "long ears" 2.0), 1.0 when they say nothing of it."""
    return float(np.prod([LENGTH_WORDS.get(word, 1.0) for word in what.split()[:-1]]))


def arc(centre, radii, start: float, stop: float, step: float) -> np.ndarray:
    """(P, 2) points of the ellipse arc from angle ``start`` to ``stop`` (radians, y down)."""
    cx, cy = centre
    rx, ry = radii
    length = abs(stop - start) * max(rx, ry, 1e-6)
    t = np.linspace(start, stop, max(int(np.ceil(length / step)), 8) + 1)
    return np.stack([cx + rx * np.cos(t), cy + ry * np.sin(t)], axis=1)


def quadratic(start, control, end, step: float) -> np.ndarray:
    """(P, 2) points of the quadratic Bézier start-control-end, about ``step`` apart."""
    start, control, end = (np.asarray(p, dtype=np.float64) for p in (start, control, end))
    length = np.hypot(*(control - start)) + np.hypot(*(end - control))
    t = np.linspace(0.0, 1.0, max(int(np.ceil(length / step)), 8) + 1)[:, None]
    return (1 - t) ** 2 * start + 2 * t * (1 - t) * control + t**2 * end


def line(*points) -> np.ndarray:
    return np.asarray(points, dtype=np.float64)


def spread(a: float, b: float, n: int) -> list[float]:
    """``n`` positions evenly spread over [a, b], each in the middle of its share."""
    return [a + (b - a) * (2 * k + 1) / (2 * n) for k in range(n)]


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """The [start, stop) index runs of True in a 1-D bool array."""
    padded = np.concatenate([[False], mask, [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    return list(zip(edges[::2].tolist(), edges[1::2].tolist(), strict=True))

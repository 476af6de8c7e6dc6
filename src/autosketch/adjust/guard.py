"""The shape guard: stage 2 restyles the new strokes; it never redraws them.

Each new object (``adjust.objects``: a connected group of the new strokes stage 2 began
with) is judged at its own scale: its *tolerance* is the canvas's (``tolerance_frac`` of
the diagonal), but no more than ``OBJECT_SHARE`` of the object's own size (its box's
diagonal) and no less than half its line width (a line that moves less stays on its own
ink). After every round of the style loop, whatever the critic's program did, each new
stroke before the round is compared with what the round made of it, both ways, at its
object's tolerance, on samples ``tolerance / SAMPLES_PER_TOLERANCE`` apart (the smallest
tolerance's: a distance is off by at most an eighth of it):

- **moved away**: every sample of what the round made must lie within ``tolerance`` of
  where the new strokes were when stage 2 began (the *anchor*: the consolidated strokes)
  or have its ink within ``tolerance`` of an input line's ink (the two centre lines
  within the tolerance plus half of each line's width: a new line's end may be carried
  on to touch the input's);
- **moved off**: every sample of the stroke before the round must lie within
  ``tolerance`` of some new stroke after it, except where the round cut a piece away: a
  stretch at either end of the stroke (trimmed), a stretch between two new ends (cut
  out), or the whole stroke (removed). A smoothed-away corner or a shifted stretch is
  neither: the line is still there, elsewhere.

A stroke that moved is rolled back: its shape comes back as it was before the round,
drawn with the width, opacity and colour the round gave it (the guard keeps the
content, not the old style); the report gives the distance. Deleting is allowed
(abstraction), up to ``max_deleted_share`` of each object's ink over the whole loop (so
a small figure or a thin line is never deleted whole while the big object is spared);
past that, the object's largest deletions are rolled back until the rest fits.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from autosketch.adjust.consolidate import line_width_of
from autosketch.adjust.objects import object_groups
from autosketch.adjust.payload import is_adjustable
from autosketch.errors import InputError
from autosketch.sketch import Sketch, Stroke

# Samples per tolerance along every stroke the guard measures.
SAMPLES_PER_TOLERANCE = 4.0
# An object's lines may move at most this share of its size: its parts (a head, a limb,
# a window) are about a quarter of it and the gaps between them about a quarter of a
# part, and a line that moves less than that gap does not run into its neighbour.
OBJECT_SHARE = 1.0 / 16.0


def _samples(strokes: list[Stroke], step: float) -> np.ndarray:
    pieces = [s.resample(step) for s in strokes]
    return np.concatenate(pieces) if pieces else np.zeros((0, 2))


def _distances(points: np.ndarray, tree: cKDTree | None) -> np.ndarray:
    """Distance of each point (P, 2) to the tree's nearest point: (P,), inf without a tree."""
    if tree is None or len(points) == 0:
        return np.full(len(points), np.inf)
    return tree.query(points)[0]


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) index of each run of True in a bool array."""
    edges = np.diff(np.concatenate([[0], flags.astype(int), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1))


@dataclass
class ShapeGuard:
    """Holds the anchor of one stage-2 loop and checks its rounds (module docstring).

    Args:
        anchor: the sketch stage 2 starts from (its adjustable strokes are the anchor).
        tolerance_frac: how far a new stroke may move, as a fraction of the canvas diagonal.
        max_deleted_share: the share of the anchor's ink the whole loop may delete.
    """

    anchor: Sketch
    tolerance_frac: float = 0.01
    max_deleted_share: float = 0.25
    deleted: float = field(default=0.0, init=False)  # ink length deleted so far, user units

    def __post_init__(self) -> None:
        if not 0.0 < self.tolerance_frac < 1.0 or not 0.0 <= self.max_deleted_share <= 1.0:
            raise InputError(
                "the shape guard needs 0 < tolerance_frac < 1 and 0 <= max_deleted_share <= 1, "
                f"got {self.tolerance_frac} and {self.max_deleted_share}"
            )
        self.tolerance = self.tolerance_frac * self.anchor.viewbox.diagonal
        new = [s for s in self.anchor.strokes if is_adjustable(s)]
        groups = object_groups([s.segments for s in new], [s.width for s in new])
        self.object_tolerance = np.array([self._object_tolerance([new[i] for i in g]) for g in groups])
        self.step = float(self.object_tolerance.min(initial=self.tolerance)) / SAMPLES_PER_TOLERANCE
        given = list(self.anchor.input_strokes)
        pieces = [s.resample(self.step) for s in new]
        object_of = np.empty(len(new), dtype=int)
        for k, members in enumerate(groups):
            object_of[members] = k
        self._anchor_object = np.repeat(object_of, [len(p) for p in pieces])
        self._anchor = cKDTree(np.concatenate(pieces)) if pieces else None
        lines = _samples(given, self.step)
        self._lines = cKDTree(lines) if len(lines) else None
        self._half_width = 0.5 * float(np.median([s.width for s in given])) if given else 0.0
        self.object_length = np.bincount(object_of, [s.length() for s in new], minlength=len(groups))
        self.object_deleted = np.zeros(len(groups))  # ink length each object lost so far, user units
        self.anchor_length = float(self.object_length.sum())

    def _object_tolerance(self, strokes: list[Stroke]) -> float:
        """How far the lines of the object drawn by ``strokes`` may move (module docstring)."""
        points = np.concatenate([s.points() for s in strokes])
        size = float(np.hypot(*(points.max(axis=0) - points.min(axis=0))))
        half_line = 0.5 * line_width_of([s.segments for s in strokes], [s.width for s in strokes])
        return min(self.tolerance, max(half_line, OBJECT_SHARE * size))

    def _objects(self, strokes: list[Stroke]) -> np.ndarray:
        """The anchor's object each stroke lies on (most of its samples nearest it): (N,) int."""
        if self._anchor is None:
            return np.zeros(len(strokes), dtype=int)
        return np.array(
            [np.bincount(self._anchor_object[self._anchor.query(s.resample(self.step))[1]]).argmax() for s in strokes],
            dtype=int,
        )

    def check(self, before: Sketch, derived: list[list[Stroke]]) -> tuple[list[list[Stroke]], dict[str, Any]]:
        """Roll back what breaks the guard in one round's result.

        Args:
            before: the sketch before the round.
            derived: for each adjustable stroke of ``before``, what the round made of it
                (``payload.derived_strokes``).

        Returns:
            (``derived`` with the rolled-back strokes restored, the round's guard record:
            ``rolled_back`` [{stroke, reason, distance or deleted}], ``deleted`` [{stroke,
            length}], ``deleted_share`` of the anchor's ink so far, ``tolerance``).
        """
        originals = [s for s in before.strokes if is_adjustable(s)]
        groups = [list(g) for g in derived]
        objects = self._objects(originals)
        tolerance = self.object_tolerance[objects] if len(originals) else np.zeros(0)
        rolled: list[dict[str, Any]] = []
        for index, distance in self._moved(originals, groups, tolerance).items():
            groups[index] = [_restored(originals[index], groups[index])]
            rolled.append({"stroke": index, "reason": "moved", "distance": _rounded(distance)})
        if rolled:
            # A stroke merged into one that was rolled back lost its ink with it: it comes back too.
            program = self._losses(originals, [list(g) for g in derived], tolerance)
            for index, lost in self._losses(originals, groups, tolerance).items():
                if lost > program.get(index, 0.0) + self.step:
                    groups[index] = [_restored(originals[index], groups[index])]
                    rolled.append({"stroke": index, "reason": "merged into a rolled-back stroke"})
        losses = self._losses(originals, groups, tolerance)
        budget = self.max_deleted_share * self.object_length - self.object_deleted
        slack = 1e-9 * max(self.anchor_length, 1.0)
        # Past an object's budget, its largest deletions come back first, until the rest fits.
        while over := [i for i in losses if _lost_by(losses, objects, objects[i]) > budget[objects[i]] + slack]:
            index = max(over, key=lambda i: losses[i])
            rolled.append({"stroke": index, "reason": "deleted too much", "deleted": _rounded(losses[index])})
            groups[index] = [_restored(originals[index], groups[index])]
            losses = self._losses(originals, groups, tolerance)
        for index, lost in losses.items():
            self.object_deleted[objects[index]] += lost
        self.deleted = float(self.object_deleted.sum())
        record = {
            "tolerance": _rounded(self.tolerance),
            "rolled_back": rolled,
            "deleted": [{"stroke": i, "length": _rounded(v)} for i, v in sorted(losses.items())],
            "deleted_share": _rounded(self.deleted / self.anchor_length) if self.anchor_length else 0.0,
        }
        return groups, record

    def _after(self, groups: list[list[Stroke]]) -> tuple[cKDTree | None, np.ndarray]:
        """The ink after the round (a tree of its samples) and its strokes' end points (E, 2)."""
        strokes = [s for g in groups for s in g]
        points = _samples(strokes, self.step)
        ends = np.array([p for s in strokes for p in (s.segments[0, 0], s.segments[-1, 3])]).reshape(-1, 2)
        return (cKDTree(points) if len(points) else None), ends

    def _moved(self, originals: list[Stroke], groups: list[list[Stroke]], tolerance: np.ndarray) -> dict[int, float]:
        """Strokes whose shape the round moved past their tolerance (N,), with how far (user units)."""
        tree, ends = self._after(groups)
        end_tree = cKDTree(ends) if len(ends) else None
        moved = {}
        for index, (original, group) in enumerate(zip(originals, groups)):
            changed = [s for s in group if not (s is original or np.array_equal(s.segments, original.segments))]
            if not changed:
                continue
            points = _samples(changed, self.step)
            ink_gap = self._half_width + 0.5 * max(s.width for s in changed)
            reach = np.minimum(_distances(points, self._anchor), _distances(points, self._lines) - ink_gap)
            away = float(np.max(reach))
            points = original.resample(self.step)
            gaps = _distances(points, tree)
            off = 0.0
            for first, last in _runs(gaps > tolerance[index]):
                if first == 0 or last == len(points) - 1:
                    continue  # trimmed or removed
                cut = _distances(points[[first - 1, last + 1]], end_tree)
                if not np.all(cut <= tolerance[index]):
                    off = max(off, float(gaps[first : last + 1].max()))
            if max(away, off) > tolerance[index]:
                moved[index] = max(away, off)
        return moved

    def _losses(self, originals: list[Stroke], groups: list[list[Stroke]], tolerance: np.ndarray) -> dict[int, float]:
        """Per stroke before the round: the length of its ink no stroke after covers within
        its tolerance (N,)."""
        tree, _ = self._after(groups)
        losses = {}
        for index, original in enumerate(originals):
            if any(np.array_equal(s.segments, original.segments) for s in groups[index]):
                continue
            lost = float(np.mean(_distances(original.resample(self.step), tree) > tolerance[index]))
            if lost > 0.0:
                losses[index] = lost * original.length()
        return losses


def _lost_by(losses: dict[int, float], objects: np.ndarray, which: int) -> float:
    """The ink the strokes of object ``which`` lose in ``losses``."""
    return sum(lost for index, lost in losses.items() if objects[index] == which)


def _restored(original: Stroke, group: list[Stroke]) -> Stroke:
    """The original's shape, drawn as the round's longest piece of it is (if any)."""
    if not group:
        return original
    styled = max(group, key=lambda s: s.length())
    if (styled.width, styled.opacity, styled.color) == (original.width, original.opacity, original.color):
        return original
    return original.replace(width=styled.width, opacity=styled.opacity, color=styled.color)


def _rounded(value: float) -> float:
    return float(f"{value:.4g}")

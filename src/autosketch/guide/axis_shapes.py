"""Shapes drawn along the drawing's long axis: a rocket's fins and its exhaust flame.

The axis is the ink's principal direction (the eigenvector of its pixels' covariance with
the larger eigenvalue), its length L the ink's extent along it. The tail of a thing that
flies nose up (``nose_up`` in data/words.toml: a rocket) is the axis end lower on the
page; another body's (a fish, a plane) is at the side the prompt names, else at its
thinner end: a body tapers to its tail. Every length is a share
of L or of the body's width there.

- ``fins``: swept-back triangles on both sides of the body's last ``FIN_ROOT`` of L, each
  reaching out half the body's width beyond it; a plane's one fin ("a tail fin",
  ``aircraft`` in data/words.toml) stands on the upper side, as tall as the fuselage is
  thick (the median over its columns of the ink's height: its wings stick out of a few
  columns only), any other's (a fish's) is a
  triangle out of the tail along the axis;
- ``flame``: a leaf, ``FLAME_LENGTH`` of L long, out of the tail along the axis, as wide
  as the body's end.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from autosketch.guide.plan import PlanItem
from autosketch.guide.prompt import singular
from autosketch.guide.shape_outline import Outline
from autosketch.guide.words import word_set

# A fin's root runs along this share of the body's length from its tail end, and its tip
# trails a twentieth of the length past it: drawn fins sit on the rear third, swept back.
FIN_ROOT = 0.35
FIN_SWEEP = 0.05
# A fin reaches out this share of the body's width beyond its side.
FIN_REACH = 0.5
# The flame is this share of the body's length: shorter than the body, longer than a fin.
FLAME_LENGTH = 0.35
# Things whose tail is the lower end of their axis, and things whose one fin stands on
# top of their tail (a plane's; any other's is a fish's, out of the tail: data/words.toml).
NOSE_UP = word_set("nose_up")
AIRCRAFT = word_set("aircraft")
# A fish's tail fin reaches this share of its body's length out of the tail, and spreads
# this share of it either side of the axis (a fan wider than it is long, as drawn).
CAUDAL_LENGTH = 0.25
CAUDAL_SPREAD = 0.18


@dataclass(frozen=True)
class Axis:
    """The ink's long axis: ``tail`` the axis end at its tail (x, y), ``forward`` the unit
    direction from the tail toward the nose, ``side`` the unit normal pointing up the page
    (or right on an upright axis), ``length`` L (pixels)."""

    tail: np.ndarray
    forward: np.ndarray
    side: np.ndarray
    length: float
    points: np.ndarray  # (N, 2) the ink's pixel centres, x then y

    def station(self, back: float) -> np.ndarray:
        """The axis point ``back`` (a share of L) forward of the tail: (2,)."""
        return self.tail + self.forward * back * self.length

    def half_width(self, back: float, sign: int, band: float) -> float:
        """How far the ink reaches on side ``sign`` of the axis at ``station(back)``, within
        ``band`` pixels along the axis; 0 where it has none there."""
        rel = self.points - self.station(back)
        along, across = rel @ self.forward, rel @ self.side * sign
        near = np.abs(along) <= band
        return float(max(across[near].max(), 0.0)) if near.any() else 0.0


def axis_of(o: Outline, item: PlanItem, named: int | None) -> Axis:
    """The long axis of ``o``'s ink, its tail where the module docstring says: ``named``
    is the side the prompt names (+1 right, -1 left) or None."""
    ys, xs = np.nonzero(o.ink)
    points = np.stack([xs, ys], axis=1).astype(np.float64) + 0.5
    centre = points.mean(axis=0)
    _, vectors = np.linalg.eigh(np.cov((points - centre).T))
    forward = vectors[:, -1]
    if forward[1] > 0 or (forward[1] == 0 and forward[0] > 0):
        forward = -forward  # the nose up the page (or left)
    along = (points - centre) @ forward
    side = np.array([forward[1], -forward[0]])
    if side[1] > 0 or (side[1] == 0 and side[0] < 0):
        side = -side
    axis = Axis(centre + forward * along.min(), forward, side, float(along.max() - along.min()), points)
    whole = (item.belongs_to or "").split()
    if whole and singular(whole[-1]) in NOSE_UP:
        return axis
    flipped = Axis(centre + forward * along.max(), -forward, side, axis.length, points)
    if named is not None:
        return axis if np.sign(axis.tail[0] - centre[0]) == named else flipped
    band = max(o.line_width, 1.0)
    return axis if _thickness(axis, band) <= _thickness(flipped, band) else flipped


def _thickness_down(o: Outline) -> float:
    """The median over B's columns with ink of the ink's height there (top to bottom)."""
    columns = o.ink[:, int(o.box.x0) : int(np.ceil(o.box.x1))]
    has = columns.any(axis=0)
    top = np.argmax(columns, axis=0)
    bottom = columns.shape[0] - np.argmax(columns[::-1], axis=0)
    return float(np.median((bottom - top)[has])) if has.any() else o.line_width


def _thickness(a: Axis, band: float) -> float:
    """The body's width a sixth of its length in from the tail end."""
    return a.half_width(1 / 6, 1, band) + a.half_width(1 / 6, -1, band)


def fins(o: Outline, n: int, item: PlanItem, named: int | None) -> list[np.ndarray]:
    a = axis_of(o, item, named)
    band = max(o.line_width, 1.0)
    whole = (item.belongs_to or "").split()
    if n == 1 and not (whole and singular(whole[-1]) in AIRCRAFT):
        # One fin of a fish (a tail fin): a triangle out of the tail along the axis, its
        # point on the body.
        spread = CAUDAL_SPREAD * a.length
        out = a.station(-CAUDAL_LENGTH)
        return [np.stack([a.tail, out + a.side * spread, out - a.side * spread, a.tail])]
    sides = (1,) if n == 1 else (1, -1)
    strokes = []
    for s in sides:
        front, back = a.station(FIN_ROOT), a.station(0.0)
        front = front + a.side * s * a.half_width(FIN_ROOT, s, band)
        back_reach = a.half_width(0.0, s, band)
        back = back + a.side * s * back_reach
        body = max(a.half_width(FIN_ROOT / 2, s, band), back_reach, o.line_width)
        if n == 1:  # a plane's tail fin: as tall as its fuselage (not its wings) is thick
            body = max(_thickness_down(o) / 2, o.line_width)
        tip = a.station(-FIN_SWEEP) + a.side * s * (body * (1 + 2 * FIN_REACH))
        strokes.append(np.stack([front, tip, back]))
    return strokes


def flame(o: Outline, n: int, item: PlanItem, named: int | None) -> list[np.ndarray]:
    a = axis_of(o, item, named)
    band = max(o.line_width, 1.0)
    half = max(min(a.half_width(0.0, 1, band), a.half_width(0.0, -1, band)), 2 * o.line_width)
    long = FLAME_LENGTH * a.length
    t = np.linspace(0.0, 1.0, max(int(np.ceil(long / o.step)), 8) + 1)
    out = -a.forward[None, :] * (long * t[:, None])
    bulge = (half * np.sin(np.pi * t) * (1 - 0.5 * t))[:, None] * a.side[None, :]
    one, other = a.tail + out + bulge, a.tail + out - bulge
    return [np.concatenate([one, other[::-1][1:]])]

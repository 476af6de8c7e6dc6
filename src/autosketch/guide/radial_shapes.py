"""Shapes drawn round a centre: a sun's rays and a flower's petals.

The centre is the drawing's round part: for rays the largest space its ink encloses (a
sun's disc: ``Outline.dial``), for petals its head (the largest enclosed space near its
top: a flower's heart on its stem, ``Outline.head``), else the drawing's box; r is that
box's smaller half side.

- ``rays`` (and a lion's ``mane``, round its head's box): ``RAYS`` straight lines
  pointing out from the centre (or as many as the prompt counts), each starting
  ``RAY_GAP_WIDTHS`` line widths off the rim and ``RAY_LENGTH`` r long;
- ``petals``: ``PETALS`` loops (or as many as counted) round the heart, each an oval
  touching its rim, ``PETAL_LENGTH`` r long and ``PETAL_WIDTH`` r wide;
- ``fronds``: ``FRONDS`` arching leaves (or as many as counted) out of the top of the
  drawing (a palm's trunk: its highest ink), spread over the upper half turn, each rising
  and drooping back down, ``FROND_LENGTH`` of B's height long;
- ``tuft``: ``TUFT_LEAVES`` pointed leaves (a pineapple's, a carrot's top) rising in a fan
  out of the top of the drawing, each a narrow loop ``TUFT_LENGTH`` of B's height long;
- ``antlers``: a branched antler rising from each side of the head's top, its beam
  curving out and up ``ANTLER_LENGTH`` of the head's larger side long, with two tines
  rising off it;
- ``spokes``: ``SPOKES`` straight lines (or as many as counted) from the hub of a wheel
  (the middle of the largest space its ink encloses: ``Outline.dial``) out to its rim, each
  stopping ``RAY_GAP_WIDTHS`` line widths short of the rim and of the hub's own ring;
- ``branches``: a bare tree's limbs out of the top of its trunk (the drawing's highest
  ink), ``LIMBS`` of them fanned over ``LIMB_FAN`` either side of upright, each
  ``LIMB_LENGTH`` of B's height long with a twig forking off it at each of ``TWIG_AT``.
"""

from __future__ import annotations

import numpy as np

from autosketch.guide.plan import PlanItem
from autosketch.guide.shape_outline import Outline, arc, quadratic

# The rays, spokes and petals a quick drawing carries, unless the prompt counts them.
RAYS = 8
SPOKES = 8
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
# A pineapple's crown of leaves: five, each this share of the fruit's height long and a
# fifth as wide, fanned over this angle either side of upright (radians).
TUFT_LEAVES = 5
TUFT_LENGTH = 0.45
TUFT_FAN = np.radians(50.0)
# A deer's antlers rise about two thirds of its head's size (the head and the top of its
# neck, as its ink encloses them), each with two tines.
ANTLER_LENGTH = 0.7
# A bare tree's limbs: four fanned out of its trunk's top, each about half as long as the
# trunk is tall, a twig forking off each a third of the limb long, leaning out.
LIMBS = 4
LIMB_FAN = np.radians(55.0)
LIMB_LENGTH = 0.55
TWIG_AT = (0.5, 0.8)
TWIG_LENGTH = 0.35
TWIG_TURN = np.radians(30.0)


def _centre(o: Outline) -> tuple[float, float, float]:
    b = o.box
    return (b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, min(b.width, b.height) / 2


def _angles(n: int) -> np.ndarray:
    """``n`` directions evenly round, the first straight up (radians, y down)."""
    return -np.pi / 2 + 2 * np.pi * np.arange(n) / n


def rays(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    return _rays_round(_centre(o.dial()), o, n, item)


def mane(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A lion's mane: rays round its head's box (the head outline ``o`` itself)."""
    return _rays_round(_centre(o), o, n, item)


def _rays_round(centre: tuple[float, float, float], o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    cx, cy, r = centre
    start = r + RAY_GAP_WIDTHS * o.line_width
    return _radial_lines((cx, cy), start, start + RAY_LENGTH * r, n if item.count is not None else RAYS)


def _radial_lines(centre: tuple[float, float], inner: float, outer: float, count: int) -> list[np.ndarray]:
    """``count`` straight lines pointing out from ``centre`` (``_angles``), each from
    ``inner`` to ``outer`` off it, (2, 2) each."""
    cx, cy = centre
    return [np.array([[cx + inner * np.cos(a), cy + inner * np.sin(a)], [cx + outer * np.cos(a), cy + outer * np.sin(a)]])
            for a in _angles(count)]  # fmt: skip


def spokes(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    cx, cy, r = _centre(o.dial())
    gap = RAY_GAP_WIDTHS * o.line_width
    return _radial_lines((cx, cy), gap, max(r - gap, gap + o.line_width), n if item.count is not None else SPOKES)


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
    cx, top = _top_point(o)
    length = FROND_LENGTH * o.box.height
    count = n if item.count is not None else FRONDS
    # Directions across the upper half turn (y down: up is -pi/2), from left to right.
    angles = np.linspace(-np.pi + FROND_LOWEST, -FROND_LOWEST, max(count, 1))
    leaves = []
    for a in angles:
        reach = np.array([np.cos(a), np.sin(a)]) * length
        control = (cx + reach[0], top + reach[1])
        tip = (cx + 1.3 * reach[0], top + reach[1] + FROND_DROOP * length)
        leaves.append(quadratic((cx, top), control, tip, o.step))
    return leaves


def _top_point(o: Outline) -> tuple[float, float]:
    """The drawing's top: the middle of its ink in its highest rows (two line widths deep)."""
    b = o.box
    top = int(b.y0)
    rows = o.ink[top : top + max(int(2 * o.line_width), 1) + 1]
    cols = np.flatnonzero(rows.any(axis=0))
    return (float(cols.mean()) + 0.5 if cols.size else (b.x0 + b.x1) / 2), float(top)


def tuft(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    cx, top = _top_point(o)
    length = TUFT_LENGTH * o.box.height
    count = n if item.count is not None else TUFT_LEAVES
    leaves = []
    for a in -np.pi / 2 + np.linspace(-TUFT_FAN, TUFT_FAN, max(count, 1)):
        tip = np.array([np.cos(a), np.sin(a)]) * length
        side = np.array([-np.sin(a), np.cos(a)]) * length / 10  # half a leaf's width
        base = np.array([cx, top])
        leaves.append(
            np.array([base - side, base + tip * 0.5 - side, base + tip, base + tip * 0.5 + side, base + side])
        )
    return leaves


def antlers(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    size = ANTLER_LENGTH * max(b.width, b.height)
    strokes = []
    for sign, share in ((-1, 0.3), (1, 0.7)):
        x = b.x0 + share * b.width
        base = (x, o.highest_at(x))
        tip = (x + sign * 0.5 * size, base[1] - size)
        beam = quadratic(base, (x + sign * 0.05 * size, base[1] - 0.7 * size), tip, o.step)
        strokes.append(beam)
        for at in (0.45, 0.75):  # tines rising off the beam, leaning out a little
            fork = beam[int(at * (len(beam) - 1))]
            strokes.append(np.array([fork, fork + [sign * 0.12 * size, -0.35 * size]]))
    return strokes


def branches(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    b = o.box
    count = n if item.count is not None else LIMBS
    x = (b.x0 + b.x1) / 2
    base = np.array([x, o.highest_at(x)])
    size = LIMB_LENGTH * b.height
    strokes = []
    for angle in np.linspace(-LIMB_FAN, LIMB_FAN, count):
        direction = np.array([np.sin(angle), -np.cos(angle)])
        tip = base + size * direction
        strokes.append(np.array([base, tip]))
        lean = np.sign(angle) if angle else 1.0
        for at in TWIG_AT:
            fork = base + at * size * direction
            turn = angle + lean * TWIG_TURN
            strokes.append(np.array([fork, fork + TWIG_LENGTH * size * np.array([np.sin(turn), -np.cos(turn)])]))
    return strokes

"""Parts that stick out of a drawing's side: which side is free, a spout, a crab's pincers,
and a fence standing on the ground beside the drawing.

A drawn thing with something already sticking out of one side (a teapot's handle, a
jug's spout) leaves the other side for the next part. Its body is the largest space its
ink encloses (``Outline.dial``; without one, its ink's mean column is the body's middle);
a part sticking out of one side makes the drawing's box B reach further past the body's
middle on that side than on the other.

A crab's pincers (``pincers``) reach up and out from both upper sides of its body (the
largest space its ink encloses, else B), each an arm ``PINCER_REACH`` of the body's width
long ending in an open claw, a ring ``PINCER_SIZE`` of that width across with a gap of
``PINCER_GAP`` facing the way the arm reaches.

Every length is a share of B's height or width, or a line width.
"""

from __future__ import annotations

import numpy as np

from autosketch.guide.shape_outline import Outline, line, quadratic

# B reaches at least this share of its width further past the body's middle on one side
# than on the other before that side counts as taken: a handle or a spout sticks out a
# tenth of the width or more; a hand's wobble moves neither side that far.
SIDE_REACH = 0.1
# A crab's pincer arm reaches this share of its body's width up and out from the body's side,
# a third of the way down it, and ends in a claw this share of the width across, open over
# this angle (radians) to the way the arm reaches.
PINCER_REACH = 0.35
PINCER_SIZE = 0.25
PINCER_GAP = np.radians(70.0)
# A spout leaves the body between these shares of its height from its top (its upper and
# lower edges: the lower half of the body, where the tea is), and its tip rises to the
# body's top (lower, the pot would spill before it pours).
SPOUT_TOP, SPOUT_BOTTOM = 0.5, 0.8
# The tip reaches out this share of the spout's rise beyond the body's side: a spout leans
# out at about 30 degrees from upright.
SPOUT_LEAN = 0.6
# The tip is open this many line widths across: narrower, the two edges merge into one line.
SPOUT_OPENING_WIDTHS = 2.0


def free_side(o: Outline) -> int | None:
    """+1 (right) or -1 (left): the side nothing sticks out of when something sticks out
    of the other (B reaches ``SIDE_REACH`` of its width further past the body's middle
    there), else None."""
    b, body = o.box, o.dial()
    if body is not o:
        middle = (body.box.x0 + body.box.x1) / 2
    else:
        columns = o.ink[:, int(b.x0) : int(np.ceil(b.x1))].sum(axis=0)
        middle = b.x0 + 0.5 + float(np.average(np.arange(columns.size), weights=columns))
    longer_right = (b.x1 - middle) - (middle - b.x0)
    if abs(longer_right) < SIDE_REACH * b.width:
        return None
    return -1 if longer_right > 0 else 1


def spout(o: Outline, sign: int) -> list[np.ndarray]:
    """A teapot's spout on side ``sign`` (+1 right, -1 left): one stroke from the body's
    side up and out to an open tip at the body's top and back down to the side, a tube
    that narrows to its tip."""
    b, body = o.box, o.dial().box  # the pot's body, below its lid: B when it encloses none
    y_top, y_bottom = body.y0 + SPOUT_TOP * body.height, body.y0 + SPOUT_BOTTOM * body.height
    x_top = o.side_at(y_top, sign)
    x_bottom = o.side_at(y_bottom, sign)
    # The body's top on this side: its highest ink a quarter of B in from the side.
    y_tip = o.highest_at(x_top - sign * b.width / 4)
    room = (o.ink.shape[1] - x_top if sign > 0 else x_top) - o.line_width  # on the canvas
    reach = max(min(SPOUT_LEAN * (y_bottom - y_tip), room), o.line_width)
    opening = SPOUT_OPENING_WIDTHS * o.line_width
    tip_inner = np.array([x_top + sign * (reach - opening / 2), y_tip])
    tip_outer = np.array([x_top + sign * (reach + opening / 2), y_tip + opening / 2])
    upper = quadratic(np.array([x_top, y_top]), np.array([x_top + sign * reach * 0.6, y_top]), tip_inner, o.step)
    lower = quadratic(
        tip_outer, np.array([x_bottom + sign * reach * 0.8, y_bottom]), np.array([x_bottom, y_bottom]), o.step
    )
    return [np.concatenate([upper, lower])]


# A garden fence stands this share of the drawing's height (a metre or so against a
# house's three), its pickets half their height apart, its two rails at these shares of
# its height; it runs from two line widths off the drawing's side to the canvas's edge,
# at most as far as the drawing is wide.
FENCE_HEIGHT = 0.3
FENCE_SPACING = 0.5
FENCE_RAILS = (0.3, 0.75)


def fence(o: Outline, sign: int) -> list[np.ndarray]:
    """A picket fence on the ground (the drawing's ground line, else its lowest row) on
    side ``sign`` of it: pickets with pointed tops and two rails across them."""
    b = o.box
    ground = o.ground if o.ground is not None else b.y1
    height = FENCE_HEIGHT * (ground - b.y0)
    start = (b.x1 if sign > 0 else b.x0) + sign * 2 * o.line_width
    edge = o.ink.shape[1] - o.line_width if sign > 0 else o.line_width
    end = start + sign * min(abs(edge - start), b.width)
    spacing = max(FENCE_SPACING * height, 2 * o.line_width)
    count = max(int(abs(end - start) // spacing) + 1, 2)
    xs = np.linspace(start, end, count)
    half, top = spacing / 6, ground - height  # a picket a third of the spacing wide
    pickets = [line((x - half, ground), (x - half, top + half), (x, top), (x + half, top + half), (x + half, ground))
               for x in xs]  # fmt: skip
    rails = [line((xs[0], ground - share * height), (xs[-1], ground - share * height)) for share in FENCE_RAILS]
    return pickets + rails


def pincers(o: Outline) -> list[np.ndarray]:
    body = o.dial().box
    y = body.y0 + body.height / 3
    reach, r = PINCER_REACH * body.width, PINCER_SIZE * body.width / 2
    strokes = []
    for sign in (-1, 1):
        start = np.array([o.side_at(y, sign), y])
        way = np.array([sign, -1.0]) / np.sqrt(2.0)  # up and out
        end = start + way * reach
        centre = end + way * r
        facing = np.arctan2(way[1], way[0])
        t = np.linspace(facing + PINCER_GAP / 2, facing + 2 * np.pi - PINCER_GAP / 2, 24)
        claw = np.stack([centre[0] + r * np.cos(t), centre[1] + r * np.sin(t)], axis=1)
        strokes += [line(tuple(start), tuple(end)), claw]
    return strokes

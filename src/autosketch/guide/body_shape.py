"""A body for a drawn head: the part the other parts (legs, a tail, arms) hang from.

When the drawing is a head and the prompt asks for its body, the body goes below it: an
animal's (by default) is an oval lying level, ``BODY_LENGTH`` times the head's larger
side long and a third as tall (at most ``BODY_HEIGHT`` of the head's height), its top an
eighth of the way up the head, running out to the side the prompt names, else to the
side with more room; the stretch of it inside the head is left out (it joins the head's
outline). A figure's (``upright_bodies`` in data/words.toml: a man, a girl) is a straight
line down from the head's bottom, ``TRUNK_LENGTH`` times its height.

Once the body is drawn, the plan's other parts of the same whole are planned on the
drawing with it (``plan.part_box``): legs under the body, not under the head.
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import binary_fill_holes

from autosketch.guide.freespace import dilate
from autosketch.guide.plan import PlanItem
from autosketch.guide.prompt import singular
from autosketch.guide.shape_outline import Outline, arc, line, runs
from autosketch.guide.words import word_set

# An animal's body is this many times its head's larger side long, a third as tall, and
# at most this many times the head's height tall (a cat's, a dog's, a horse's).
BODY_LENGTH = 2.2
BODY_ASPECT = 3.0
BODY_HEIGHT = 1.2
# The body's near end reaches this share of its length back past the head's middle (the
# neck joins the head's underside, not its far edge); its top is this share of the head's
# height up into it.
BODY_OVERLAP = 0.1
NECK_RISE = 1 / 8
# The body takes at most this share of the room on its side: the rest is the tail's.
BODY_ROOM = 0.75
# Legs stand under the body's middle, this share of its length in from each end, each this
# many times the body's height long.
LEG_INSET = 0.15
LEG_LENGTH = 0.7
# A figure's trunk is this many times its head's height long.
TRUNK_LENGTH = 1.5
# Wholes whose body is a figure's upright trunk (data/words.toml).
UPRIGHT = word_set("upright_bodies")


def body(o: Outline, n: int, item: PlanItem, named: int | None) -> list[np.ndarray]:
    b = o.box
    height, width = o.ink.shape
    whole = (item.belongs_to or "").split()
    if whole and singular(whole[-1]) in UPRIGHT:
        cx = (b.x0 + b.x1) / 2
        return [line((cx, b.y1), (cx, min(b.y1 + TRUNK_LENGTH * b.height, height - o.line_width)))]
    sign = named if named is not None else (1 if width - b.x1 > b.x0 else -1)
    cx = (b.x0 + b.x1) / 2
    room = (width - o.line_width - cx) if sign > 0 else (cx - o.line_width)
    long = min(BODY_LENGTH * max(b.width, b.height), BODY_ROOM * room / (1 - BODY_OVERLAP))
    tall = min(long / BODY_ASPECT, BODY_HEIGHT * b.height)
    middle = (cx + sign * (1 / 2 - BODY_OVERLAP) * long, b.y1 - NECK_RISE * b.height + tall / 2)
    oval = arc(middle, (long / 2, tall / 2), 0.0, 2 * np.pi, o.step)
    head = dilate(binary_fill_holes(o.ink), int(np.ceil(o.line_width)))
    cols = np.clip(oval[:, 0].astype(int), 0, width - 1)
    rows = np.clip(oval[:, 1].astype(int), 0, height - 1)
    outside = ~head[rows, cols]
    if outside.all():
        return [oval]
    # The oval from where it leaves the head round to where it meets it again: one stroke,
    # the longest stretch outside (read from a point inside, so no stretch wraps round).
    start = int(np.argmin(outside))
    ring = np.roll(oval[:-1], -start, axis=0)
    stretches = runs(np.roll(outside[:-1], -start))
    if not stretches:
        return []
    a, z = max(stretches, key=lambda r: r[1] - r[0])
    return [ring[a:z]] if z - a >= 2 else []


def legs_under(o: Outline, n: int) -> list[np.ndarray]:
    """``n`` legs down from the underside of a body whose own outline is ``o``, spread
    under its middle (``LEG_INSET``), ``LEG_LENGTH`` times its height long."""
    b = o.box
    inset = LEG_INSET * b.width
    xs = [b.x0 + inset + (b.width - 2 * inset) * k / max(n - 1, 1) for k in range(n)] if n > 1 else [(b.x0 + b.x1) / 2]
    return [line((x, o.lowest_at(x)), (x, o.lowest_at(x) + LEG_LENGTH * b.height)) for x in xs]

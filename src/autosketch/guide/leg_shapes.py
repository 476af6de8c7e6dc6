"""Legs: under a body, down to its ground, or splayed out of its sides.

- Under a body (an animal's, a table's): lines from the underside down to the ground (the
  lowest ink row), under the longest stretch of the body between drawn legs when the
  drawing has some, else from where the drawing meets its bottom, half its height long.
- More than an animal's four (an octopus's): lining the whole underside.
- A sprawler's (``sprawlers`` in data/words.toml: a spider, an insect, a crab, a lizard):
  half out of each side of its solid body (``Outline.body``), their roots spread down the
  body's upper part, each bent at a knee raised above the line from its root to its foot,
  the front legs reaching forward and up, the back ones back and down; a body lying long
  (seen from the side) has them all out of its underside, leaning forward and back.
- A tripod (a telescope's, a camera's): three legs from one point under the middle of the
  thing down to its ground (else ``TRIPOD_DROP`` times its height down), the two outer
  ones spread ``TRIPOD_SPREAD`` of its width either side, the one behind them shorter
  (its foot further back, higher on the page).
- Tentacles (a jellyfish's, a squid's): wavy lines hanging from the body's bottom, spread
  under it as an octopus's legs are, as long as the body is tall (short of its ground),
  each swaying ``TENTACLE_WAVES`` times from side to side.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from autosketch.guide.body_shape import LEG_INSET
from autosketch.guide.plan import PlanItem
from autosketch.guide.prompt import SPRAWLERS, singular
from autosketch.guide.shape_outline import OPENING_WIDTHS, Outline, line, runs, spread
from autosketch.guide.words import word_counts

# A column whose lowest ink is within this many line widths of the lowest row stands on
# the ground (a drawn leg, or a body resting on it).
GROUND_WIDTHS = 2.0
# An animal's legs: more than this many (an octopus's eight) line the whole underside, at
# least three line widths apart (a line and two of paper between).
ANIMAL_LEGS = 4
LEG_GAP_WIDTHS = 3.0
LEG_COUNTS = word_counts("leg_counts")
# A sprawler's leg reaches this share of its body's larger side out from its root (a
# spider's legs span about twice its body), its knee raised this share of that above the
# straight line to its foot; the roots spread down this stretch of the body's height (the
# front of it: a spider's legs leave its head), the feet fan from this angle above level
# (the front legs) to this angle below it (the back ones).
SPRAWL_REACH = 0.9
KNEE_RISE = 0.35
ROOTS = (0.15, 0.55)
FAN_DEGREES = (-35.0, 65.0)
# A body longer than this many times its height is seen from the side: its legs leave its
# underside, their roots spread under this share of its length (the middle, an insect's
# thorax), leaning forward and back, each reaching this many times the body's height
# down (an ant stands about as high as its body is tall) or to its ground, its knee this
# share of that out from the root, a quarter as raised as above: clear of the body.
SIDE_VIEW = 1.6
KNEE_OUT = 0.4
ROOTS_UNDER = 0.5
SIDE_REACH = 1.2
# A tripod's legs reach this many times its thing's height down when it has no ground, its
# outer feet this share of its width either side of its middle, the back foot this share of
# the legs' drop short.
TRIPOD_DROP = 1.2
TRIPOD_SPREAD = 0.35
TRIPOD_BACK = 0.15
# A tentacle sways this many times from side to side down its length, by this share of its
# length (at least a line width and a half: a wave the pen shows, not a tremor).
TENTACLE_WAVES = 2.0
TENTACLE_SWAY = 0.06


def legs(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """``n`` legs on the outline ``o`` (see the module docstring)."""
    if any(singular(word) in SPRAWLERS for word in (item.belongs_to or "").split()):
        return splayed_legs(o.main_piece(), n)
    if n > ANIMAL_LEGS:  # more than an animal's four line the whole underside (an octopus's)
        return _many_legs(o.main_piece(), n)
    b = o.box
    xs, low = o.lowest()
    standing = low >= b.y1 - GROUND_WIDTHS * o.line_width
    contacts = runs(standing)
    # Drawn legs meet the ground in narrow contacts (a body resting on it, in a wide one);
    # the missing legs go under the body above the ground: its underside below B's top
    # third (above it, a head or a neck), short of the ground by an eighth of B or more.
    legged = any(xs[e - 1] + 1 - xs[s] < b.width / 4 for s, e in contacts)
    body = ~standing & (low > b.y0 + b.height / 3)
    bodies = [(s, e) for s, e in runs(body) if xs[e - 1] + 1 - xs[s] >= OPENING_WIDTHS * o.line_width]
    if legged and bodies:
        s, e = max(bodies, key=lambda r: r[1] - r[0])
        if float(np.mean(b.y1 - low[s:e])) >= b.height / 8:
            return [line((x, o.lowest_at(x)), (x, b.y1)) for x in spread(xs[s], xs[e - 1] + 1, n)]
    # No drawn legs: they hang from where the drawing meets its bottom, half its height long,
    # down to its ground line when it stands on one; more than an animal's four line the
    # whole underside (an octopus's), inset as a body's are (``LEG_INSET``).
    length = b.height / 2
    s, e = max(contacts, key=lambda r: r[1] - r[0])
    a, z = xs[s], xs[e - 1] + 1
    if o.ground is not None and o.ground > b.y1:
        return [line((x, o.lowest_at(x)), (x, o.ground)) for x in spread(a, z, n)]
    if z - a < b.width / 4:  # one point (a figure's torso): splayed from it
        x = (a + z) / 2
        return [line((x, b.y1), (x + length / 3 * (2 * k + 1 - n) / max(n - 1, 1), b.y1 + length)) for k in range(n)]
    return [line((x, o.lowest_at(x)), (x, o.lowest_at(x) + length)) for x in spread(a, z, n)]


def _many_legs(o: Outline, n: int) -> list[np.ndarray]:
    """``n`` legs down from the bottom of the body ``o`` (its main piece), spread under it
    inset as a body's are (``LEG_INSET``), as long as it is tall or down to its ground;
    splayed wider when the body is too narrow for them to stand ``LEG_GAP_WIDTHS`` line
    widths apart (closer, stage 2 reads them as one block)."""
    b = o.box
    inset = LEG_INSET * b.width
    half = max(b.width / 2 - inset, (n - 1) * LEG_GAP_WIDTHS * o.line_width / 2)
    middle = (b.x0 + b.x1) / 2
    end = o.ground if o.ground is not None and o.ground > b.y1 else b.y1 + b.height
    return [line((x, b.y1), (x, end)) for x in spread(middle - half, middle + half, n)]


def tripod(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """A tripod under the thing ``o`` (see the module docstring)."""
    piece = o.main_piece()
    b = piece.box
    cx = (b.x0 + b.x1) / 2
    apex = piece.lowest_at(cx)
    ground = o.ground if o.ground is not None and o.ground > apex else apex + TRIPOD_DROP * b.height
    ground = min(ground, o.ink.shape[0] - o.line_width)
    spread = TRIPOD_SPREAD * b.width
    back = ground - TRIPOD_BACK * (ground - apex)
    return [
        line((cx, apex), (cx - spread, ground)),
        line((cx, apex), (cx + spread, ground)),
        line((cx, apex), (cx, back)),
    ]


def tentacles(o: Outline, n: int, item: PlanItem) -> list[np.ndarray]:
    """``n`` tentacles hanging from the bottom of the body ``o`` (see the module docstring)."""
    body = o.main_piece()
    b = body.box
    end = b.y1 + b.height if body.ground is None else min(b.y1 + b.height, body.ground - body.line_width)
    strokes = []
    for k, straight in enumerate(_many_legs(replace(body, ground=None), n)):
        top, x = float(straight[0, 1]), float(straight[0, 0])
        length = max(end - top, body.line_width)
        t = np.linspace(0.0, 1.0, max(int(np.ceil(length / body.step)), 8) + 1)
        sway = max(TENTACLE_SWAY * length, 1.5 * body.line_width) * np.sin(2 * np.pi * TENTACLE_WAVES * t)
        side = 1 if k % 2 == 0 else -1  # neighbours sway against each other, as they hang in water
        strokes.append(np.column_stack([x + side * sway * t, top + length * t]))
    return strokes


def splayed_legs(o: Outline, n: int) -> list[np.ndarray]:
    """``n`` legs out of the solid body of ``o`` (``Outline.body``), see the module docstring:
    out of its two sides seen from above (the odd one on the left), or, when the body lies
    longer than ``SIDE_VIEW`` times its height (an ant seen from the side), all out of its
    underside, bent forward and back."""
    body = o.body()
    b = body.box
    strokes = []
    if b.width > SIDE_VIEW * b.height:
        middle, half, reach = (b.x0 + b.x1) / 2, ROOTS_UNDER * b.width / 2, SIDE_REACH * b.height
        for x, lean in zip(spread(middle - half, middle + half, n), spread(-1.0, 1.0, n), strict=True):
            y = body.lowest_at(x)
            low = y + reach if o.ground is None or o.ground <= y else min(y + reach, o.ground)
            knee = (x + np.sign(lean) * KNEE_OUT * reach + lean * reach / 4, y - KNEE_RISE * reach / 4)
            strokes.append(line((x, y), knee, (x + lean * reach / 2, low)))
        return strokes
    reach = SPRAWL_REACH * max(b.width, b.height)
    for sign, count in ((-1, (n + 1) // 2), (1, n // 2)):
        roots = spread(b.y0 + ROOTS[0] * b.height, b.y0 + ROOTS[1] * b.height, count)
        fans = np.deg2rad(spread(*FAN_DEGREES, count))
        for y, angle in zip(roots, fans, strict=True):
            x = body.side_at(y, sign)
            foot = np.array([x + sign * reach * np.cos(angle), y + reach * np.sin(angle)])
            knee = (np.array([x, y]) + foot) / 2 - [0.0, KNEE_RISE * reach]
            strokes.append(line((x, y), tuple(knee), tuple(foot)))
    return strokes

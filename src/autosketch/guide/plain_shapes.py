"""Plain shapes for things that no icon or doodle names: a traffic cone, a haystack, a
surfboard, a milk carton, a kennel, a hammock.

A person draws such a thing with a few lines: a cone as a tall trapezium on a flat base,
banded; a haystack as a dome on the ground with a few straws; a surfboard as a long
pointed lens with its centre line; a carton as a box under a gable; a kennel as a hut
under a pitched roof with an arched doorway; a hammock as a sagging bed slung from two
ropes (its box's top corners, where it is tied); a walking stick as a staff under a crook; a bowling pin (a skittle) as
a bottle-shaped outline with two bands round its neck.
``plain_shapes`` in
data/words.toml names each thing's shape; a shape is polylines in a box one unit tall and
as wide as the thing is (x right, y down), which the clip-art layout sizes and places as it does
an icon (``clipart.ClipartGuide``): it stands in for an icon only when none is named by
the phrase itself.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from autosketch.guide.doodle_art import DOODLE_WIDTH, polyline_line_art
from autosketch.guide.doodles import GRID
from autosketch.guide.matching import IconMatch, singular_forms
from autosketch.guide.openmoji import Icon, LineArt
from autosketch.guide.prompt import Phrase
from autosketch.guide.words import word_map

# The match kind, and icon subgroup, a plain shape stands in under (``IconMatch.match``).
PLAIN_MATCH = "plain shape"
# A plain shape matches as an icon's own name does (``matching._EXACT_SCORES``).
PLAIN_SCORE = 1.0
# Points along a curved outline: enough that each segment is under a 64th of the shape.
CURVE_POINTS = 33


def _across(y: float, bottom: tuple[float, float], top: tuple[float, float], base: float, tip: float) -> np.ndarray:
    """The line across a tapering body at height ``y``: its sides run from ``bottom`` (x left,
    x right at height ``base``) to ``top`` (at height ``tip``)."""
    t = (base - y) / (base - tip)
    return np.array([[bottom[0] + t * (top[0] - bottom[0]), y], [bottom[1] + t * (top[1] - bottom[1]), y]])


def _cone() -> list[np.ndarray]:
    """A traffic cone: a trapezium on a flat base plate, two bands round it."""
    base, tip, bottom, top = 0.88, 0.03, (0.12, 0.68), (0.34, 0.46)
    body = np.array([[bottom[0], base], [top[0], tip], [top[1], tip], [bottom[1], base]])
    plate = np.array([[0.0, base], [0.8, base], [0.8, 1.0], [0.0, 1.0], [0.0, base]])
    return [body, plate, *(_across(y, bottom, top, base, tip) for y in (0.35, 0.6))]


def _mound() -> list[np.ndarray]:
    """A haystack, a heap: a dome on the ground, three straws on it."""
    t = np.linspace(0.0, np.pi, CURVE_POINTS)
    dome = np.column_stack([0.7 - 0.7 * np.cos(t), 1.0 - 0.9 * np.sin(t)])
    ground = np.array([[0.0, 1.0], [1.4, 1.0]])
    straws = [np.array(s) for s in (((0.35, 0.75), (0.5, 0.55)), ((0.7, 0.72), (0.75, 0.45)), ((1.0, 0.8), (1.1, 0.6)))]
    return [dome, ground, *straws]


def _board() -> list[np.ndarray]:
    """A surfboard lying level: a long lens, round at its tail (left), pointed at its nose."""
    t = np.linspace(0.0, 1.0, CURVE_POINTS)
    half = 0.5 * np.sin(np.pi * t) ** 0.6 * (1.0 - 0.3 * t)
    x = 5.0 * t
    outline = np.concatenate([np.column_stack([x, 0.5 - half]), np.column_stack([x[::-1], (0.5 + half)[::-1]])])
    return [outline, np.array([[0.3, 0.5], [4.6, 0.5]])]


def _carton() -> list[np.ndarray]:
    """A milk carton: a box under a gable, its sealed ridge on top."""
    box = np.array([[0.0, 0.3], [0.6, 0.3], [0.6, 1.0], [0.0, 1.0], [0.0, 0.3]])
    gable = np.array([[0.0, 0.3], [0.3, 0.08], [0.6, 0.3]])
    return [box, gable, np.array([[0.3, 0.08], [0.3, 0.0]])]


def _hut() -> list[np.ndarray]:
    """A kennel, a hut: walls under a pitched roof that overhangs them, an arched doorway."""
    walls = np.array([[0.1, 0.45], [0.1, 1.0], [1.1, 1.0], [1.1, 0.45]])
    roof = np.array([[0.0, 0.5], [0.6, 0.0], [1.2, 0.5]])
    t = np.linspace(np.pi, 2 * np.pi, CURVE_POINTS)
    arch = np.column_stack([0.6 + 0.22 * np.cos(t), 0.68 + 0.22 * np.sin(t)])
    door = np.concatenate([[[0.38, 1.0]], arch, [[0.82, 1.0]]])
    return [walls, roof, door]


def _hammock() -> list[np.ndarray]:
    """A hammock: two ropes from its box's top corners to a bed that sags between them,
    its near and far edges."""
    t = np.linspace(0.0, 1.0, CURVE_POINTS)
    x = 0.4 + 2.2 * t
    near = np.column_stack([x, 0.55 + 0.4 * np.sin(np.pi * t)])
    far = np.column_stack([x, 0.5 + 0.25 * np.sin(np.pi * t)])
    ropes = [np.array([[0.0, 0.0], [0.4, 0.52]]), np.array([[3.0, 0.0], [2.6, 0.52]])]
    return [near, far, *ropes]


def _crook() -> list[np.ndarray]:
    """A walking stick, a shepherd's crook: a staff standing on its tip, its handle hooked
    over at the top."""
    t = np.linspace(0.0, np.pi, CURVE_POINTS)
    hook = np.column_stack([0.2 - 0.1 * np.cos(t), 0.12 - 0.1 * np.sin(t)])  # over from the staff's top
    staff = np.concatenate([[[0.1, 1.0]], hook, [[0.3, 0.22]]])
    return [staff]


def _skittle() -> list[np.ndarray]:
    """A bowling pin: round head, narrow neck, wide belly, flat foot; two neck bands."""
    t = np.linspace(0.0, 1.0, CURVE_POINTS)
    head = 0.06 + 0.09 * np.sin(np.pi * np.clip(t / 0.3, 0.0, 1.0))  # the top 0.3: the head
    belly = 0.06 + 0.12 * np.sin(np.pi * np.clip((t - 0.3) / 0.8, 0.0, 1.0))  # below: neck to foot
    half = np.where(t < 0.3, head, belly)
    side = np.column_stack([0.2 + half, t])
    outline = np.concatenate([side, np.column_stack([0.2 - half, t])[::-1], side[:1]])
    bands = [np.array([[0.2 - 0.07, y0], [0.2 + 0.07, y0]]) for y0 in (0.33, 0.38)]
    return [outline, *bands]


# Each shape's polylines ((P, 2) each) in its box.
SHAPES: dict[str, Callable[[], list[np.ndarray]]] = {
    "cone": _cone, "mound": _mound, "board": _board, "carton": _carton, "hut": _hut, "hammock": _hammock,
    "crook": _crook, "skittle": _skittle,
}  # fmt: skip
# What each thing is drawn as (data/words.toml).
PLAIN_SHAPES = word_map("plain_shapes", tuple(SHAPES))


def plain_match(phrase: Phrase, found: IconMatch | None) -> IconMatch | None:
    """``found`` when it is named by the phrase itself, else the plain shape of what the
    phrase names (its words, singular; a one-word phrase by its head), else ``found``."""
    if found is not None and found.score >= PLAIN_SCORE:
        return found
    *before, head = phrase.words
    names = [" ".join([*before, form]) for form in (head, *singular_forms(head))]
    name = next((n for n in names if n in PLAIN_SHAPES), None)
    if name is None:
        return found
    icon = Icon(f"shape-{PLAIN_SHAPES[name]}", name, PLAIN_MATCH, PLAIN_MATCH, (), 1 << 30, True)
    return IconMatch(icon, PLAIN_MATCH, PLAIN_SCORE, name, plural=name != " ".join(phrase.words))


def plain_line_art(match: IconMatch) -> LineArt:
    """The line art of a plain shape's match, on the doodles' grid (``GRID`` units tall)."""
    shape = SHAPES[match.icon.hexcode.removeprefix("shape-")]
    return polyline_line_art([points * GRID for points in shape()], DOODLE_WIDTH)

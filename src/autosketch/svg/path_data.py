"""How much work path data is, counted on its text before svgelements parses it.

``path_work`` counts the tokens (numbers and commands: svgelements' parsing), the
subpaths (each becomes a stroke) and the cubic segments (each a svgelements object, a
cubic of ours, and a piece the renderer draws) of ``d`` attributes: one regular
expression pass over the text, then array arithmetic per command, so counting stays
cheap however many commands there are. ``PathWorkCounter`` counts many attributes in
batches, so that many small paths do not each pay the arrays' fixed cost.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from autosketch.svg.units import NUMBER

_NUMBERS = re.compile(NUMBER)
_NUMBER_MARK = "#"  # each number becomes this one character before counting
# Command families and the numbers one segment of each takes (implicit repeats alike);
# the last "family" is the separator between the attributes of one batch.
BOUNDARY = "|"
_FAMILIES = ("Mm", "Zz", "LlTt", "HhVv", "SsQq", "Cc", "Aa", BOUNDARY)
_MOVE, _CLOSE, _ARC, _BOUNDARY = 1, 2, 7, 8  # family codes: index in _FAMILIES plus one (0: none)
_ARITY = np.array([1, 2, 1, 2, 1, 4, 6, 7, 1])  # by family code; 1 where unused, to divide safely
# Characters of path data counted at once: one count's fixed cost (~0.1 ms of array set-up)
# is then about 1 % of the per-character cost (~0.15 us each).
BATCH_CHARS = 1 << 16
# svgelements splits an arc into one cubic per at most 30 degrees of sweep: 12 for a turn.
ARC_CUBICS = 12
_FAMILY_OF_BYTE = np.zeros(256, dtype=np.int8)
for _code, _letters in enumerate(_FAMILIES, start=1):
    _FAMILY_OF_BYTE[[ord(c) for c in _letters]] = _code


@dataclass(frozen=True)
class PathWork:
    """What one path attribute costs: tokens, subpaths and cubic segments."""

    tokens: int
    subpaths: int
    segments: int

    def __add__(self, other: PathWork) -> PathWork:
        return PathWork(self.tokens + other.tokens, self.subpaths + other.subpaths, self.segments + other.segments)


class PathWorkCounter:
    """Totals of path work over many attributes, counted in batches of ``BATCH_CHARS``."""

    def __init__(self) -> None:
        self.total = PathWork(0, 0, 0)
        self._pending: list[str] = []
        self._size = 0

    def add_path(self, d: str) -> bool:
        """Queue ``d``; True when a batch was counted (``total`` may have grown)."""
        self._pending.append(d)
        self._size += len(d)
        return self.flush() if self._size >= BATCH_CHARS else False

    def add_points(self, points: str) -> None:
        self.total += points_work(points)

    def flush(self) -> bool:
        """Count what is queued; True if anything was."""
        if not self._pending:
            return False
        self.total += path_work(BOUNDARY.join(self._pending))
        self._pending, self._size = [], 0
        return True


def path_work(d: str) -> PathWork:
    """The work of path data ``d`` (exact for well-formed data; an arc counts 12 cubics).

    A subpath starts at each moveto and at a drawing command right after a closepath; a
    moveto's extra coordinate pairs are lines; a closepath may add a closing line.
    ``BOUNDARY`` separates attributes: it takes the numbers after it and counts nothing.
    """
    marked, numbers = _NUMBERS.subn(_NUMBER_MARK, d)
    codes = np.frombuffer(marked.encode("ascii", "replace"), dtype=np.uint8)
    family_at = _FAMILY_OF_BYTE[codes]
    commands = np.flatnonzero(family_at)
    if commands.size == 0:
        return PathWork(numbers, 0, 0)
    family = family_at[commands].astype(np.intp)
    owner = np.searchsorted(commands, np.flatnonzero(codes == ord(_NUMBER_MARK)), side="right") - 1
    taken = np.bincount(owner[owner >= 0], minlength=commands.size)  # numbers after each command
    segments = np.maximum(1, taken // _ARITY[family])
    segments[family == _MOVE] = np.maximum(0, taken[family == _MOVE] // 2 - 1)
    segments[family == _ARC] *= ARC_CUBICS
    segments[family == _BOUNDARY] = 0
    following = family[1:]
    restarts = (family[:-1] == _CLOSE) & (following != _MOVE) & (following != _CLOSE) & (following != _BOUNDARY)
    subpaths = int(np.count_nonzero(family == _MOVE) + np.count_nonzero(restarts))
    letters = int(np.count_nonzero(family != _BOUNDARY))
    return PathWork(numbers + letters, subpaths, int(segments.sum()))


def points_work(points: str) -> PathWork:
    """The work of a ``points`` attribute (polyline, polygon): one subpath of lines."""
    numbers = _NUMBERS.subn("", points)[1]
    return PathWork(numbers, 1, numbers // 2)  # a polygon's closing line included

"""A library of human doodles by category (Quick, Draw!, CC BY 4.0) for the doodle guide.

The bundled set is ``data/quickdraw-344x25.ndjson.gz``: 8,582 drawings of 344 categories
(about 25 each) in the dataset's "simplified" format: one JSON object a line, with
``word`` (the category) and ``drawing`` (strokes ``[[x...], [y...]]`` on a 0-255 grid).
Drawings of the bench's cases are not in it, and no library read here (bundled, given
or fetched) yields a drawing whose ``key_id`` is held out for evaluation
(``data.excluded_key_ids``).
"""

from __future__ import annotations

import gzip
import os
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from autosketch.data.ndjson import Drawing, parse_drawing
from autosketch.data.quickdraw import excluded_key_ids
from autosketch.errors import InputError

# The bundled library, inside the package.
BUNDLED = "data/quickdraw-344x25.ndjson.gz"
# Simplified drawings live on a 256-unit grid.
GRID = 256.0


@dataclass(frozen=True, eq=False)
class Doodle:
    """One drawing: its category, its id and its strokes, each (P, 2) on the 0-255 grid."""

    category: str
    key_id: str
    strokes: tuple[np.ndarray, ...]


@lru_cache(maxsize=4)
def load_library(path: str | None = None) -> dict[str, tuple[Doodle, ...]]:
    """Category -> its doodles, from an ndjson(.gz) file (default: the bundled set).

    Raises:
        InputError: the file cannot be read or a line is not a simplified drawing.
    """
    source = Path(path) if path is not None else resources.files("autosketch.guide").joinpath(BUNDLED)
    try:
        data = source.read_bytes()
        lines = (gzip.decompress(data) if str(source).endswith(".gz") else data).decode("utf-8").splitlines()
    except (OSError, ValueError) as exc:
        raise InputError(f"cannot read the doodle library {source}: {exc}") from exc
    library: dict[str, list[Doodle]] = {}
    excluded = excluded_key_ids()
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            drawing = parse_drawing(line)
        except ValueError as exc:
            raise InputError(f"line {number} of the doodle library {source} is not a drawing: it {exc}") from exc
        strokes = doodle_strokes(drawing)
        if strokes and drawing.key_id not in excluded:
            library.setdefault(drawing.word, []).append(Doodle(drawing.word, drawing.key_id, strokes))
    return {name: tuple(doodles) for name, doodles in library.items()}


class CachedLibrary(Mapping[str, tuple[Doodle, ...]]):
    """A library whose categories fetched into the user cache replace the bundled ones,
    each read (its first ``per_category`` drawings) only when first asked for."""

    def __init__(self, bundled: Mapping[str, tuple[Doodle, ...]], cached: Iterable[str], per_category: int) -> None:
        self._bundled = bundled
        self._cached = frozenset(cached)
        self._per_category = per_category
        self._read: dict[str, tuple[Doodle, ...]] = {}
        self._names = sorted(set(bundled) | self._cached)

    def __getitem__(self, name: str) -> tuple[Doodle, ...]:
        if name not in self._cached:
            return self._bundled[name]
        if name not in self._read:
            self._read[name] = cached_doodles(name, self._per_category) or self._bundled.get(name, ())
        return self._read[name]

    def __contains__(self, name: object) -> bool:  # without reading the category
        return name in self._bundled or name in self._cached

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)


def with_cache(library: Mapping[str, tuple[Doodle, ...]], per_category: int) -> Mapping[str, tuple[Doodle, ...]]:
    """``library`` with each category fetched into the user cache (``autosketch data fetch
    quickdraw``) taking its first ``per_category`` cached drawings instead (read lazily)."""
    from autosketch.data import cached_categories

    return CachedLibrary(library, cached_categories(), per_category)


def cached_doodles(name: str, limit: int | None, cache: str | os.PathLike[str] | None = None) -> tuple[Doodle, ...]:
    """The first ``limit`` drawings of a category in the fetch cache (``data.load_category``)."""
    from autosketch.data import load_category

    return tuple(Doodle(name, d.key_id, doodle_strokes(d)) for d in load_category(name, limit, cache=cache))


def doodle_strokes(drawing: Drawing) -> tuple[np.ndarray, ...]:
    """A drawing's strokes, each (P, 2) float64 on the 0-255 grid (empty strokes left out)."""
    return tuple(np.asarray(stroke, dtype=np.float64).T for stroke in drawing.strokes if stroke[0])

"""A library of human doodles by category (Quick, Draw!, CC BY 4.0) for the doodle guide.

The bundled set is ``data/quickdraw-344x25.ndjson.gz``: 8,588 drawings of 344 categories
(about 25 each) in the dataset's "simplified" format: one JSON object a line, with
``word`` (the category) and ``drawing`` (strokes ``[[x...], [y...]]`` on a 0-255 grid).
Drawings of the bench's cases are not in it.
"""

from __future__ import annotations

import gzip
import json
import os
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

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
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
            strokes = tuple(np.asarray(s, dtype=np.float64).T for s in record["drawing"] if len(s[0]) >= 1)
            word, key = str(record["word"]), str(record["key_id"])
        except (ValueError, KeyError, TypeError, IndexError) as exc:
            raise InputError(f"line {number} of the doodle library {source} is not a drawing: {exc}") from exc
        if strokes:
            library.setdefault(word, []).append(Doodle(word, key, strokes))
    return {name: tuple(doodles) for name, doodles in library.items()}


def with_cache(library: dict[str, tuple[Doodle, ...]], per_category: int) -> dict[str, tuple[Doodle, ...]]:
    """``library`` with each category fetched into the user cache (``autosketch data fetch
    quickdraw``) taking its first ``per_category`` cached drawings instead."""
    from autosketch.data import cached_categories

    merged = dict(library)
    for name in cached_categories():
        doodles = cached_doodles(name, per_category)
        if doodles:
            merged[name] = doodles
    return merged


def cached_doodles(name: str, limit: int | None, cache: str | os.PathLike[str] | None = None) -> tuple[Doodle, ...]:
    """The first ``limit`` drawings of a category in the fetch cache (``data.load_category``)."""
    from autosketch.data import load_category

    return tuple(
        Doodle(name, d.key_id, tuple(np.asarray(s, dtype=np.float64).T for s in d.strokes if s[0]))
        for d in load_category(name, limit, cache=cache)
    )

"""One parser of Quick, Draw! "simplified" ndjson lines, for every reader of them (the fetch
cache, the downloader's checks, the doodle guide's libraries).

A line is a JSON object with ``word`` (the category), ``key_id``, ``countrycode``,
``recognized``, ``timestamp`` and ``drawing``, a list of strokes ``[[x...], [y...]]`` on a
0-255 grid.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any

from autosketch.errors import one_line

_NUMBER = (int, float)

Stroke = tuple[tuple[float, ...], tuple[float, ...]]


@dataclass(frozen=True)
class Drawing:
    """One doodle: its category (``word``), the dataset's fields, and its strokes (x's, y's) in the order drawn."""

    word: str
    key_id: str
    countrycode: str
    recognized: bool
    timestamp: str | None
    strokes: tuple[Stroke, ...]


def parse_drawing(line: bytes | str, category: str | None = None) -> Drawing:
    """One line of a category file as a ``Drawing``.

    Raises:
        ValueError: the line is not a drawing (of ``category``, when given); the message
            says why, in a few words.
    """
    try:
        record = json.loads(line)
    except (ValueError, RecursionError):  # JSONDecodeError and UnicodeDecodeError are ValueErrors
        raise ValueError(f"is not JSON ({_preview(line)})") from None
    if not isinstance(record, dict):
        raise ValueError(f"is not a JSON object ({_preview(line)})")
    word = record.get("word")
    if not isinstance(word, str):
        raise ValueError("has no 'word'")
    if category is not None and word != category:
        raise ValueError(f"is a drawing of {one_line(repr(word))}, not of {category!r}")
    drawing = record.get("drawing")
    if not isinstance(drawing, list):
        raise ValueError("has no 'drawing' (a list of strokes)")
    strokes = []
    for number, stroke in enumerate(drawing, 1):
        if not (isinstance(stroke, list) and len(stroke) >= 2 and _coordinates(stroke[0], stroke[1])):
            raise ValueError(f"has a stroke {number} that is not [[x...], [y...]] of numbers of one length")
        strokes.append((tuple(stroke[0]), tuple(stroke[1])))
    timestamp = record.get("timestamp")
    return Drawing(
        word=word,
        key_id=str(record.get("key_id", "")),
        countrycode=str(record.get("countrycode", "")),
        recognized=bool(record.get("recognized", False)),
        timestamp=None if timestamp is None else str(timestamp),
        strokes=tuple(strokes),
    )


def _coordinates(xs: Any, ys: Any) -> bool:
    return (
        isinstance(xs, list)
        and isinstance(ys, list)
        and len(xs) == len(ys)
        and all(type(v) in _NUMBER and math.isfinite(v) for v in xs)
        and all(type(v) in _NUMBER and math.isfinite(v) for v in ys)
    )


def _preview(line: bytes | str, width: int = 40) -> str:
    text = line.decode("utf-8", "replace") if isinstance(line, bytes | bytearray) else line
    text = one_line(text)
    return f"starts {text[:width]!r}" if text else "empty"

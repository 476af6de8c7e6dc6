"""The word tables of the prompt parser and the offline guides, from ``data/words.toml``.

The file is the one place to add a word, a spatial phrase or a part; its comments say how.
The bundled file is read once. Each function here takes one table, checks it and returns it
in the type its module uses; a malformed table raises ``WordTableError`` naming the table
and the key. ``path`` (tests, trials) reads another file instead, afresh each call.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Collection
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

BUNDLED = "data/words.toml"


class WordTableError(ValueError):
    """A word table that is missing or malformed; the message names the file, the table and the key."""


@cache
def _bundled() -> dict[str, Any]:
    return _parse(BUNDLED, resources.files("autosketch.guide").joinpath(BUNDLED).read_text(encoding="utf-8"))


def _parse(source: str, text: str) -> dict[str, Any]:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise WordTableError(f"{source}: not valid TOML: {error}") from None


def _table(name: str, kind: type, path: Path | None) -> tuple[str, Any]:
    """Where table ``name`` is, for messages ("words.toml: [verbs]"), and the table, which
    must be a ``kind`` (list or dict)."""
    if path is None:
        source, data = BUNDLED, _bundled()
    else:
        try:
            source, data = str(path), _parse(str(path), path.read_text(encoding="utf-8"))
        except OSError as error:
            raise WordTableError(f"{path}: {error}") from None
    value = data.get(name)
    if not isinstance(value, kind):
        what = "missing" if value is None else f"a {type(value).__name__}, not a {kind.__name__}"
        raise WordTableError(f"{source}: table {name!r} is {what}")
    return f"{source}: [{name}]", value


def _fail(where: str, key: object, problem: str) -> WordTableError:
    return WordTableError(f"{where} {key!r}: {problem}")


def _word(where: str, word: object) -> str:
    """``word``, if it is a lower-case, single-spaced word or phrase (as the parser's tokens are)."""
    if not isinstance(word, str) or not word or word != " ".join(word.lower().split()):
        raise _fail(where, word, "not a lower-case, single-spaced word or phrase")
    return word


def _positive(where: str, key: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not (math.isfinite(value) and value > 0):
        raise _fail(where, key, f"{value!r} is not a positive finite number")
    return float(value)


def word_list(name: str, path: Path | None = None) -> list[str]:
    """A list of words or phrases, in the file's order."""
    where, table = _table(name, list, path)
    return [_word(where, word) for word in table]


def word_set(name: str, path: Path | None = None) -> frozenset[str]:
    """A list of words, as a set."""
    return frozenset(word_list(name, path))


def word_map(name: str, values: Collection[str] | None = None, path: Path | None = None) -> dict[str, str]:
    """A table of word = word; with ``values``, each value must be one of them."""
    where, table = _table(name, dict, path)
    for key, value in table.items():
        _word(where, key)
        if values is None:
            _word(where, value)
        elif value not in values:
            raise _fail(where, key, f"{value!r} is not one of {', '.join(values)}")
    return dict(table)


def phrase_kinds(name: str, kinds: Collection[str], path: Path | None = None) -> list[tuple[str, str]]:
    """A table of phrase = kind as (phrase, kind) pairs: the kinds in the file's order, the
    longest phrase first within each."""
    table = word_map(name, kinds, path)
    order = list(dict.fromkeys(table.values()))
    return sorted(table.items(), key=lambda item: (order.index(item[1]), -len(item[0].split())))


def word_counts(name: str, path: Path | None = None) -> dict[str, int]:
    """A table of word = positive whole number."""
    where, table = _table(name, dict, path)
    for key, value in table.items():
        _word(where, key)
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise _fail(where, key, f"{value!r} is not a positive whole number")
    return dict(table)


def word_heights(name: str, path: Path | None = None) -> dict[str, float]:
    """A table of word = positive finite number, as floats."""
    where, table = _table(name, dict, path)
    return {_word(where, key): _positive(where, key, value) for key, value in table.items()}


def word_sizes(name: str, zones: Collection[str], path: Path | None = None) -> dict[str, tuple[float, str]]:
    """A table of word = { height = positive number, zone = one of ``zones`` }, as (height, zone)."""
    where, table = _table(name, dict, path)
    sizes = {}
    for key, value in table.items():
        if not isinstance(value, dict) or set(value) != {"height", "zone"}:
            raise _fail(where, key, "not { height = ..., zone = ... }")
        if value["zone"] not in zones:
            raise _fail(where, key, f"zone {value['zone']!r} is not one of {', '.join(zones)}")
        sizes[_word(where, key)] = (_positive(where, key, value["height"]), value["zone"])
    return sizes

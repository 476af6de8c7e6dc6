"""Google's Quick, Draw! doodles: fetched by category into the user cache, read back from it.

The public bucket publishes one file per category, ``BASE_URL/<category>.ndjson`` (the
name URL-quoted: ``The%20Eiffel%20Tower.ndjson``), one drawing a line in the "simplified"
format: a JSON object with ``word`` (the category), ``key_id``, ``countrycode``,
``recognized``, ``timestamp`` and ``drawing``, a list of strokes ``[[x...], [y...]]`` on a
0-255 grid. Licence: CC BY 4.0, the Quick, Draw! dataset by Google.

The cache is ``$AUTOSKETCH_CACHE/quickdraw`` when that variable is set, else
``platformdirs.user_cache_dir("autosketch")/quickdraw``. A category's drawings are
``<category>.ndjson`` there, and ``<category>.meta.json`` says where they came from, how
many bytes and drawings they are and whether they are the whole file.

Fetching is ``data.download``'s; each line is read by ``data.ndjson``.
"""

from __future__ import annotations

import difflib
import os
import stat
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import BinaryIO

from autosketch.data.cache import cache_root
from autosketch.data.categories import CATEGORIES
from autosketch.data.ndjson import Drawing, parse_drawing
from autosketch.errors import InputError, one_line
from autosketch.jsontext import read_json

BASE_URL = "https://storage.googleapis.com/quickdraw_dataset/full/simplified"
CREDIT = "the Quick, Draw! dataset by Google, CC BY 4.0"
# A category's meta file is a few hundred bytes (what a fetch writes); a longer one is not
# ours and is not read whole.
MAX_META_BYTES = 1 << 16
# Drawings held out for evaluation, one key_id a line (a copy of the bench's list).
EXCLUDED = "excluded-key-ids.txt"


@dataclass(frozen=True)
class Fetched:
    """What ``fetch_categories`` left in the cache for one category.

    ``status``: ``downloaded``, ``resumed`` (continued from a part or from fewer cached
    drawings) or ``cached`` (nothing to fetch). ``whole``: the file is the bucket's
    whole file, not its first ``drawings`` lines.
    """

    category: str
    path: Path
    drawings: int
    size: int
    whole: bool
    status: str


# ---------------------------------------------------------------------- names and places


def category_name(name: str) -> str:
    """The dataset's spelling of category ``name`` (case, ``_``, ``-`` and runs of spaces forgiven).

    Raises:
        InputError: not one of the 345 categories; the message names close matches.
    """
    wanted = _key(name)
    by_key = {_key(category): category for category in CATEGORIES}
    if wanted in by_key:
        return by_key[wanted]
    within = [key for key in by_key if wanted and (wanted in key.split() or len(wanted) > 3 and wanted in key)]
    close = list(dict.fromkeys(within + difflib.get_close_matches(wanted, list(by_key), n=3, cutoff=0.6)))[:3]
    hint = (
        f"did you mean {', '.join(repr(by_key[c]) for c in close)}?"
        if close
        else f"`autosketch data list quickdraw --all` lists the {len(CATEGORIES)}"
    )
    raise InputError(f"unknown Quick, Draw! category {one_line(repr(name))}; {hint}")


def _key(name: str) -> str:
    """``name`` compared: lower case, ``_`` and ``-`` as spaces, runs of spaces as one."""
    return " ".join(name.replace("_", " ").replace("-", " ").split()).lower()


def category_url(category: str, base_url: str = BASE_URL) -> str:
    """The address of ``category``'s file under ``base_url`` (the bucket's layout)."""
    return f"{base_url.rstrip('/')}/{urllib.parse.quote(category_name(category))}.ndjson"


def quickdraw_folder(cache: str | os.PathLike[str] | None = None) -> Path:
    """Where the Quick, Draw! categories are cached (under ``cache``, default ``cache_root()``)."""
    return (cache_root() if cache is None else Path(cache)) / "quickdraw"


def category_files(folder: Path, category: str) -> tuple[Path, Path, Path]:
    """(drawings, part, meta) of ``category`` in ``folder``."""
    final = folder / f"{category}.ndjson"
    return final, folder / f"{category}.ndjson.part", folder / f"{category}.meta.json"


# ---------------------------------------------------------------------- reading


@lru_cache(maxsize=1)
def excluded_key_ids() -> frozenset[str]:
    """The ``key_id``s of the drawings held out for evaluation (the bench's and acceptance's,
    ``excluded-key-ids.txt`` beside this module): no doodle library read here yields them."""
    text = resources.files("autosketch.data").joinpath(EXCLUDED).read_text(encoding="utf-8")
    return frozenset(line.strip() for line in text.splitlines() if line.strip() and not line.startswith("#"))


def load_category(
    category: str, limit: int | None = None, *, cache: str | os.PathLike[str] | None = None
) -> Iterator[Drawing]:
    """The cached drawings of ``category``, in the file's order (the first ``limit`` of them).

    Raises:
        InputError: an unknown category, one not in the cache (the message gives the
            command that fetches it), or a cached file with a line that is not a drawing.
    """
    name = category_name(category)
    if limit is not None and limit < 0:
        raise InputError(f"limit must be >= 0, got {limit}")
    path = category_files(quickdraw_folder(cache), name)[0]
    if not path.is_file():
        raise InputError(
            f"the Quick, Draw! category {name!r} is not in the cache ({path.parent}); "
            f"fetch it with: autosketch data fetch quickdraw --categories '{name}'"
        )
    return _read(path, name, limit)


def open_regular(path: Path) -> BinaryIO | None:
    """``path`` opened for reading if it is a regular file (links followed), else None.

    Only regular files are read from the cache: a FIFO under a category's name (``mkfifo
    cat.ndjson``) would block every reader forever, a device never ends. The file is opened
    without blocking and checked as opened, so nothing swapped in after a check is read.
    """
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except OSError:
        return None
    if not stat.S_ISREG(os.fstat(fd).st_mode):
        os.close(fd)
        return None
    os.set_blocking(fd, True)
    return os.fdopen(fd, "rb")


def _read(path: Path, name: str, limit: int | None) -> Iterator[Drawing]:
    if limit == 0:
        return
    count = 0
    excluded = excluded_key_ids()
    opened = open_regular(path)
    if opened is None:
        raise InputError(f"{path} is not a regular file; delete it and fetch the category again")
    with opened as handle:
        for number, line in enumerate(handle, 1):
            try:
                drawing = parse_drawing(line, name)
            except ValueError as exc:
                raise InputError(f"{path}: line {number} {exc}; delete the file and fetch the category again") from None
            if drawing.key_id in excluded:
                continue
            yield drawing
            count += 1
            if limit is not None and count >= limit:
                return


def cached_categories(cache: str | os.PathLike[str] | None = None) -> dict[str, Fetched]:
    """The categories in the cache, by name."""
    folder = quickdraw_folder(cache)
    found = {}
    for category in CATEGORIES:
        final, _, meta = category_files(folder, category)
        state = cached_state(final, meta)
        if state is not None:
            drawings, size, whole = state
            found[category] = Fetched(category, final, drawings, size, whole, "cached")
    return found


def cached_state(final: Path, meta: Path) -> tuple[int, int, bool] | None:
    """(drawings, bytes, whole) of a cached category file, or None when there is none.

    Trusts the meta file only when it names the file's size; else counts the lines and
    takes the file for a prefix (a later fetch of more then resumes from its end).
    """
    drawings = open_regular(final)
    if drawings is None:
        return None
    with drawings:
        size = os.fstat(drawings.fileno()).st_size
        info = _meta(meta) or {}
        drawn, whole = info.get("drawings"), info.get("whole")
        if info.get("bytes") == size and isinstance(drawn, int) and isinstance(whole, bool):
            return drawn, size, whole
        return count_lines(drawings), size, False


def _meta(path: Path) -> dict | None:
    """A category's meta file as a dict, or None when it is missing, not a regular file or not JSON of one."""
    opened = open_regular(path)
    if opened is None:
        return None
    with opened as handle:
        text = handle.read(MAX_META_BYTES + 1)
    try:
        info = read_json(text, str(path)) if len(text) <= MAX_META_BYTES else None
    except InputError:
        return None
    return info if isinstance(info, dict) else None


def count_lines(handle: BinaryIO) -> int:
    count, last = 0, b"\n"
    while chunk := handle.read(1 << 20):
        count += chunk.count(b"\n")
        last = chunk[-1:]
    return count + (last != b"\n")

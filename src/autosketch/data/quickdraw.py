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

How a fetch goes:

* It streams into ``<category>.ndjson.part`` and writes only whole lines, each checked
  to be a drawing of that category first, so the part is always a byte-exact prefix of
  the remote file that ends at a line boundary. The part becomes ``<category>.ndjson``
  (a rename) only when it is done, so the cache never holds a half file.
* ``per_category=N`` stops after the first N drawings (the rest is never downloaded).
  Fetching more later, or the whole file, resumes from the end of what is cached.
* An interrupted download (a dropped connection, a timeout, a 5xx answer) resumes with
  an HTTP ``Range`` request from the part's size, a few times in the same call and
  again in a later one; a server that ignores the range is read from the start.
* The whole file is checked against its size (``Content-Length``, or a ``206``'s
  ``Content-Range`` total): it must arrive complete, and the size must not change
  between requests.
* What is not a drawing of the category (a line that is not JSON, an HTML error or login
  page, another category's file, a file that ends mid-line or has the wrong size) is
  refused with a one-line reason, and its part deleted.

Errors are ``BackendUnavailableError`` (the server cannot be reached, or sends something
unusable) or ``InputError`` (an unknown category, a bad address, an unwritable cache),
each one line that says what to do.
"""

from __future__ import annotations

import contextlib
import difflib
import http.client
import json
import math
import os
import shutil
import stat
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, BinaryIO, NoReturn

from autosketch import __version__
from autosketch.data.categories import CATEGORIES
from autosketch.errors import BackendUnavailableError, InputError, one_line
from autosketch.fileio import OutputWriter
from autosketch.jsontext import read_json

BASE_URL = "https://storage.googleapis.com/quickdraw_dataset/full/simplified"
CACHE_ENV = "AUTOSKETCH_CACHE"
CREDIT = "the Quick, Draw! dataset by Google, CC BY 4.0"
TIMEOUT_S = 30.0  # per connect and per read
# Most bytes of one category file: the bucket's 345 files hold 50 million drawings of about
# 1 kB each, well under 1 GB for the largest; a body past this is no category file (an
# endless one wrote 1.77 GB in a minute) and is refused, its part deleted.
MAX_CATEGORY_BYTES = 1 << 30
# Slowest transfer taken for one in progress, bytes a second over each RATE_WINDOW_S: a
# 56 kbit/s modem's. A server slower than that (one byte every 2 s) is stalled: the attempt
# is interrupted and resumed like a dropped one, so a fetch ends within its retries.
MIN_BYTES_PER_S = 7_000
RATE_WINDOW_S = TIMEOUT_S
RETRIES = 3  # resumes within one call after an interruption
RETRY_WAIT_S = 1.0  # before the first resume; doubled for each next one
CHUNK = 1 << 16
MAX_LINE = 1 << 20  # a drawing is a few kB; a longer "line" is not one
# A category's meta file is a few hundred bytes (what a fetch writes); a longer one is not
# ours and is not read whole.
MAX_META_BYTES = 1 << 16
_RETRIED_STATUS = {429, 500, 502, 503, 504}
_NUMBER = (int, float)
# Drawings held out for evaluation, one key_id a line (a copy of the bench's list).
EXCLUDED = "excluded-key-ids.txt"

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


def cache_root() -> Path:
    """AutoSketch's cache folder: ``$AUTOSKETCH_CACHE``, else platformdirs' user cache folder."""
    override = os.environ.get(CACHE_ENV, "").strip()
    if override:
        return Path(override).expanduser()
    import platformdirs

    return Path(platformdirs.user_cache_dir("autosketch"))


def quickdraw_folder(cache: str | os.PathLike[str] | None = None) -> Path:
    """Where the Quick, Draw! categories are cached (under ``cache``, default ``cache_root()``)."""
    return (cache_root() if cache is None else Path(cache)) / "quickdraw"


def _files(folder: Path, category: str) -> tuple[Path, Path, Path]:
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
    path = _files(quickdraw_folder(cache), name)[0]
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
        final, _, meta = _files(folder, category)
        state = _cached(final, meta)
        if state is not None:
            drawings, size, whole = state
            found[category] = Fetched(category, final, drawings, size, whole, "cached")
    return found


def _cached(final: Path, meta: Path) -> tuple[int, int, bool] | None:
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
        return _count_lines(drawings), size, False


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


def _count_lines(handle: BinaryIO) -> int:
    count, last = 0, b"\n"
    while chunk := handle.read(1 << 20):
        count += chunk.count(b"\n")
        last = chunk[-1:]
    return count + (last != b"\n")


# ---------------------------------------------------------------------- fetching


def fetch_categories(
    categories: Iterable[str],
    per_category: int | None = None,
    *,
    base_url: str = BASE_URL,
    cache: str | os.PathLike[str] | None = None,
    progress: bool = False,
    timeout_s: float = TIMEOUT_S,
    retries: int = RETRIES,
    max_bytes: int = MAX_CATEGORY_BYTES,
) -> list[Fetched]:
    """Download ``categories`` (names; see ``CATEGORIES``) into the cache, in order.

    Args:
        per_category: keep the first N drawings of each (default: the whole file). A
            category already cached with at least that many, or whole, is not fetched.
        base_url: the folder of ``<category>.ndjson`` files: the bucket, or a mirror.
        cache: the cache folder (default ``cache_root()``).
        progress: show a progress bar (rich, on stderr, when it is a terminal).
        timeout_s: seconds to wait for a connection and for each read.
        retries: resumes after an interruption (a dropped or stalled transfer: under
            ``MIN_BYTES_PER_S`` over ``RATE_WINDOW_S``) within this call.
        max_bytes: the most bytes a category file may have (announced or sent).

    Raises:
        InputError: an unknown category (all are checked before any download), a
            ``per_category`` below 1, a base URL that is not http(s), an unwritable cache,
            or an address that answers 404.
        BackendUnavailableError: the server cannot be reached, keeps failing or stalling,
            sends what is not that category's drawings or more than ``max_bytes``.
            Categories fetched before it stay cached.
    """
    names = list(dict.fromkeys(category_name(c) for c in categories))
    if not names:
        raise InputError("no Quick, Draw! categories given")
    if per_category is not None and (isinstance(per_category, bool) or per_category < 1):
        raise InputError(f"per_category must be >= 1, got {per_category}")
    address = urllib.parse.urlsplit(base_url)
    if address.scheme not in ("http", "https") or not address.netloc:
        raise InputError(f"the base URL must be an http:// or https:// address, got {one_line(repr(base_url))}")
    folder = quickdraw_folder(cache)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(
            f"cannot create the cache folder {folder}: {exc.strerror or exc} (set {CACHE_ENV} to use another)"
        ) from None
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn

    console = Console(stderr=True)
    bar = Progress(  # on a terminal only, and gone when done: a log gets the summary, not bar frames
        TextColumn("{task.description}"),
        BarColumn(),
        TextColumn("{task.fields[amount]}"),
        console=console,
        transient=True,
        disable=not (progress and console.is_terminal),
    )
    results = []
    with bar:
        for name in names:
            job = _Job(name, category_url(name, base_url), folder, per_category, timeout_s, max_bytes, bar)
            results.append(job.run(retries))
    return results


class _Interrupted(Exception):
    """The transfer stopped before its end; the part can be resumed."""


class _RateFloor:
    """Interrupts a transfer that stays under ``MIN_BYTES_PER_S`` for a ``RATE_WINDOW_S``."""

    def __init__(self) -> None:
        self.start, self.received = time.monotonic(), 0

    def check(self, count: int) -> None:
        """Count ``count`` bytes more; raise ``_Interrupted`` at the end of a window too slow."""
        self.received += count
        elapsed = time.monotonic() - self.start
        if elapsed < RATE_WINDOW_S:
            return
        if self.received < MIN_BYTES_PER_S * elapsed:
            raise _Interrupted(
                f"the transfer stalled ({self.received:,} bytes in {elapsed:.0f} s, under {MIN_BYTES_PER_S:,} a second)"
            )
        self.start, self.received = time.monotonic(), 0


class _Job:
    """Fetching one category: the part file, the attempts, the checks."""

    def __init__(
        self, name: str, url: str, folder: Path, limit: int | None, timeout_s: float, max_bytes: int, bar: Any
    ) -> None:
        self.name, self.url, self.folder, self.limit, self.timeout_s = name, url, folder, limit, timeout_s
        self.max_bytes = max_bytes
        self.final, self.part, self.meta = _files(folder, name)
        self.total: int | None = None  # the whole file's size, once a server has said it
        self.lines = 0  # whole lines in the part
        self.bar = bar
        self.task: Any = None

    # -------------------------------------------------------------- the attempts

    def run(self, retries: int) -> Fetched:
        cached = _cached(self.final, self.meta)
        if cached is not None and (cached[2] or (self.limit is not None and cached[0] >= self.limit)):
            return Fetched(self.name, self.final, cached[0], cached[1], cached[2], "cached")
        self._file_op(lambda: self._prepare(cached))
        try:
            return self._download(retries)
        finally:
            with contextlib.suppress(OSError):
                if self.part.stat().st_size == 0:  # nothing came: leave no empty part
                    self.part.unlink()

    def _download(self, retries: int) -> Fetched:
        status = "resumed" if self.part.stat().st_size else "downloaded"
        tries = 0
        while True:
            if self.limit is not None and self.lines >= self.limit:  # an earlier, longer part has them
                whole = False
                break
            try:
                whole = self._attempt()
                break
            except _Interrupted as exc:
                tries += 1
                if tries > retries:
                    kept = self.part.stat().st_size if self.part.exists() else 0
                    raise BackendUnavailableError(
                        f"could not finish downloading {self.name!r} from {self.url}: {exc} "
                        f"({tries} {'try' if tries == 1 else 'tries'}); {kept:,} bytes are kept, "
                        "run the same command again to resume"
                    ) from None
                time.sleep(RETRY_WAIT_S * 2 ** (tries - 1))
                status = "resumed"
        size = self.part.stat().st_size
        info = {"source": self.url, "bytes": size, "drawings": self.lines, "whole": whole, "credit": CREDIT}

        def finish() -> None:
            os.replace(self.part, self.final)
            OutputWriter().write(self.meta, (json.dumps(info, indent=1) + "\n").encode("utf-8"), what="cache file")

        self._file_op(finish)
        return Fetched(self.name, self.final, self.lines, size, whole, status)

    def _prepare(self, cached: tuple[int, int, bool] | None) -> None:
        """Make the part the longest prefix on disk, cut at its last whole line; count its lines."""
        part_size = self.part.stat().st_size if self.part.exists() else 0
        if cached is not None and cached[1] > part_size:
            shutil.copyfile(self.final, self.part)  # more drawings than cached: go on from their end
        self.part.touch()
        with self.part.open("rb+") as handle:
            size = handle.seek(0, os.SEEK_END)
            if size:
                handle.seek(max(0, size - MAX_LINE))
                tail = handle.read()
                cut = size - len(tail) + tail.rfind(b"\n") + 1 if b"\n" in tail else 0
                if cut != size:
                    handle.truncate(cut)
            handle.seek(0)
            self.lines = _count_lines(handle)

    def _file_op(self, operation: Any) -> Any:
        try:
            return operation()
        except OSError as exc:
            raise InputError(
                f"cannot write the cache folder {self.folder}: {exc.strerror or exc} (set {CACHE_ENV} to use another)"
            ) from None

    def _attempt(self) -> bool:
        """One request: resume from the part's end. Returns whether the part is the whole file."""
        offset = self.part.stat().st_size
        headers = {"User-Agent": f"autosketch/{__version__}", "Accept-Encoding": "identity"}
        if offset:
            headers["Range"] = f"bytes={offset}-"
        try:
            response = urllib.request.urlopen(urllib.request.Request(self.url, headers=headers), timeout=self.timeout_s)
        except urllib.error.HTTPError as exc:
            with exc:
                if exc.code == 416 and offset:
                    return self._unsatisfiable(offset, _range_total(exc.headers.get("Content-Range")))
                self._http_error(exc.code, exc.reason)
        except urllib.error.URLError as exc:  # no connection: offline, no such host, refused, timed out
            self._unreachable(exc.reason)
        except (http.client.HTTPException, OSError) as exc:  # the connection broke before the headers
            raise _Interrupted(_why(exc)) from None
        with response:
            return self._file_op(lambda: self._receive(response, offset))  # a full disk: one line, not a traceback

    def _receive(self, response: Any, offset: int) -> bool:
        kind = response.headers.get("Content-Type", "")
        if "html" in kind.lower():
            self._refuse(
                f"the server answered with an HTML page ({one_line(kind)}), not drawings: an error or login page?"
            )
        length = _int(response.headers.get("Content-Length"))
        if response.status == 206:
            start, total = _content_range(response.headers.get("Content-Range"))
            if start != offset:  # not the range asked for: start again from the beginning
                self._restart()
                raise _Interrupted(f"the server sent bytes from {start}, not from {offset}")
        else:
            if offset:  # the server ignored the range: the whole file follows
                self._restart()
                offset = 0
            total = length
        self._expect_total(total)
        expected = self.total
        if expected is not None and expected > self.max_bytes:
            self._refuse(f"the server announces {expected:,} bytes, more than a category file's {self.max_bytes:,}")
        self._show(offset)
        received, rest = 0, b""
        rate = _RateFloor()
        with self.part.open("ab") as out:
            while True:
                try:
                    chunk = response.read1(CHUNK)  # what has come, not a whole CHUNK: a trickle is seen
                except (http.client.HTTPException, OSError) as exc:
                    raise _Interrupted(_why(exc)) from None
                if not chunk:
                    break
                received += len(chunk)
                rate.check(len(chunk))
                if offset + received > self.max_bytes:
                    self._refuse(f"the server sent more than a category file's {self.max_bytes:,} bytes")
                lines = (rest + chunk).split(b"\n")
                rest = lines.pop()
                if len(rest) > MAX_LINE:
                    self._refuse(f"line {self.lines + 1} is longer than {MAX_LINE:,} bytes: not a drawing")
                if self._write_lines(out, lines):  # per_category reached
                    out.flush()
                    size = out.tell()
                    self._show(size)
                    return expected is not None and size == expected
                self._show(out.tell())
            if length is not None and received < length:
                at = offset + received
                raise _Interrupted(
                    f"the connection closed after {at:,} of {expected:,} bytes"
                    if expected is not None
                    else f"the connection closed after {at:,} bytes"
                )
            if rest:  # a last line without a newline
                self._check(rest, truncated=True)
                out.write(rest)
                self.lines += 1
            size = out.tell()
        if expected is not None and size != expected:
            self._refuse(f"the file is {size:,} bytes, not the {expected:,} the server announced")
        self._show(size)
        return True

    def _write_lines(self, out: Any, lines: list[bytes]) -> bool:
        """Check and append whole lines; True once ``limit`` drawings are in the part."""
        good = []
        done = False
        for line in lines:
            self._check(line)
            good.append(line + b"\n")
            self.lines += 1
            if self.limit is not None and self.lines >= self.limit:
                done = True
                break
        out.write(b"".join(good))
        return done

    def _check(self, line: bytes, truncated: bool = False) -> None:
        try:
            parse_drawing(line, self.name)
        except ValueError as exc:
            end = " (the file ends mid-line: truncated?)" if truncated else ""
            self._refuse(f"line {self.lines + 1} {exc}{end}")

    def _unsatisfiable(self, offset: int, total: int | None) -> bool:
        """HTTP 416 to ``bytes=offset-``: the part is the whole file, or not a prefix of it."""
        if total is None:  # no size given: start from the beginning
            self._restart()
            return self._attempt()
        self._expect_total(total)
        if total != offset:
            self._refuse(f"the partial download ({offset:,} bytes) is longer than the server's file ({total:,} bytes)")
        return True

    def _expect_total(self, total: int | None) -> None:
        if total is None:
            return
        if self.total is not None and total != self.total:
            self._refuse(f"the file's size changed from {self.total:,} to {total:,} bytes between requests")
        self.total = total

    def _restart(self) -> None:
        self._file_op(lambda: self.part.write_bytes(b""))
        self.lines = 0

    # -------------------------------------------------------------- progress and errors

    def _show(self, size: int) -> None:
        megabytes = f"{size / 1e6:,.1f} MB"
        total: int | None
        if self.limit is not None:
            amount = f"{self.lines:,}/{self.limit:,} drawings, {megabytes}"
            total, done = self.limit, self.lines
        else:
            amount = f"{megabytes} of {self.total / 1e6:,.1f}" if self.total else megabytes
            total, done = self.total, size
        if self.task is None:
            self.task = self.bar.add_task(self.name, total=total, amount=amount)
        self.bar.update(self.task, total=total, completed=done, amount=amount)

    def _refuse(self, reason: str) -> NoReturn:
        with contextlib.suppress(OSError):
            self.part.unlink()
        raise BackendUnavailableError(
            f"refused the download of {self.name!r} from {self.url}: {reason}; it was not kept in the cache"
        )

    def _http_error(self, code: int, reason: object) -> NoReturn:
        what = f"{self.url} answered HTTP {code} {one_line(reason)}".rstrip()
        if code in _RETRIED_STATUS:
            raise _Interrupted(f"HTTP {code} {one_line(reason)}".rstrip())
        if code in (404, 410):
            raise InputError(f"{what}: there is no {self.name!r} file there; check the mirror's address (--base-url)")
        raise BackendUnavailableError(f"{what}; try again later, or fetch from a mirror (--base-url)")

    def _unreachable(self, reason: object) -> NoReturn:
        host = urllib.parse.urlsplit(self.url).netloc
        why = _why(reason) if isinstance(reason, BaseException) else one_line(reason)
        kept = self.part.exists() and self.part.stat().st_size > 0
        raise BackendUnavailableError(
            f"cannot reach {host} to fetch {self.name!r} ({why}): check the internet connection and run the "
            f"command again{' (the partial download resumes)' if kept else ''}, or fetch from a mirror (--base-url)"
        )


def _why(exc: object) -> str:
    if isinstance(exc, TimeoutError):
        return "timed out"
    if isinstance(exc, BaseException):
        text = getattr(exc, "strerror", None) or str(exc) or type(exc).__name__
        return one_line(text)
    return one_line(exc)


def _int(value: str | None) -> int | None:
    try:
        return int(value) if value is not None else None
    except ValueError:
        return None


def _content_range(value: str | None) -> tuple[int | None, int | None]:
    """(first byte, total) of ``bytes first-last/total`` (None where absent or ``*``)."""
    if not value or not value.strip().lower().startswith("bytes"):
        return None, None
    span, _, total = value.strip()[5:].strip().partition("/")
    return _int(span.partition("-")[0].strip() or None), _int(total.strip() or None)


def _range_total(value: str | None) -> int | None:
    return _content_range(value)[1]

"""Fetching Quick, Draw! categories into the cache (``autosketch data fetch quickdraw``).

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
import http.client
import json
import os
import shutil
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Iterable
from pathlib import Path
from typing import Any, NoReturn

from autosketch import __version__
from autosketch.data.cache import CACHE_ENV, made_folder
from autosketch.data.ndjson import parse_drawing
from autosketch.data.quickdraw import (
    BASE_URL,
    CREDIT,
    Fetched,
    cached_state,
    category_files,
    category_name,
    category_url,
    count_lines,
    quickdraw_folder,
)
from autosketch.errors import BackendUnavailableError, InputError, one_line
from autosketch.fileio import OutputWriter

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
_RETRIED_STATUS = {429, 500, 502, 503, 504}


# ---------------------------------------------------------------------- fetching


def check_base_url(base_url: str) -> None:
    """Raises InputError unless ``base_url`` is an http:// or https:// address."""
    address = urllib.parse.urlsplit(base_url)
    if address.scheme not in ("http", "https") or not address.netloc:
        raise InputError(f"the base URL must be an http:// or https:// address, got {one_line(repr(base_url))}")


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
    check_base_url(base_url)
    folder = made_folder(quickdraw_folder(cache))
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
        self.final, self.part, self.meta = category_files(folder, name)
        self.total: int | None = None  # the whole file's size, once a server has said it
        self.lines = 0  # whole lines in the part
        self.bar = bar
        self.task: Any = None

    # -------------------------------------------------------------- the attempts

    def run(self, retries: int) -> Fetched:
        cached = cached_state(self.final, self.meta)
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
            self.lines = count_lines(handle)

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

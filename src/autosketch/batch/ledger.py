"""``results.jsonl`` of a batch's output folder: what is done, one JSON line per finished row.

A batch holds the folder's lock while it runs (a second batch on the same folder is
refused). It starts by rewriting ``results.jsonl`` (atomically) with only the lines of
rows done before with the same key, whose SVG is there and unchanged: those rows are
skipped, every other row runs again, so the file ends with each row once. Lines are
then appended as rows finish, each written and synced whole (the rows that cannot run,
known before any work, all in one write and one sync); a line cut short by a kill is
dropped by the next run. Temporary files a killed run left are removed.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import re
from pathlib import Path
from typing import Any

from autosketch.batch.manifest import Row
from autosketch.errors import InputError
from autosketch.fileio import TEMP_PREFIX, TEMP_SUFFIX, OutputWriter
from autosketch.jsontext import read_json

RESULTS_NAME = "results.jsonl"
LOCK_NAME = ".autosketch-batch.lock"
# OutputWriter's temporary files: its prefix, tempfile's 8 random characters, its suffix.
TEMP_NAME = re.escape(TEMP_PREFIX) + r"\w{8}" + re.escape(TEMP_SUFFIX)
# Every name a batch writes (or removes) in its output folder.
OUTPUT_NAMES = rf"[\w.-]+\.(svg|json)|{re.escape(RESULTS_NAME)}|{re.escape(LOCK_NAME)}|{TEMP_NAME}"


def sha256_file(path: Path) -> str | None:
    """The sha256 of a file's bytes, or None when it cannot be read."""
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return None


class Ledger:
    """The results of one output folder, locked while open (``with Ledger(out, writer) as ledger``)."""

    def __init__(self, out: Path, writer: OutputWriter) -> None:
        self.out = out
        self.path = out / RESULTS_NAME
        self.writer = writer
        self._lock: int | None = None
        self._append: int | None = None

    def __enter__(self) -> Ledger:
        self._lock = os.open(self.out / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            os.close(self._lock)
            raise InputError(
                f"another autosketch batch is writing {self.out}; wait for it or use another --out"
            ) from exc
        return self

    def __exit__(self, *exc_info: object) -> None:
        for fd in (self._append, self._lock):
            if fd is not None:
                os.close(fd)
        self._append = self._lock = None

    def finished(self, rows: list[Row]) -> dict[str, dict[str, Any]]:
        """id -> the earlier line of each runnable row done with the same key, its SVG there and unchanged."""
        wanted = {row.id: row.key for row in rows if row.problem is None}
        found: dict[str, dict[str, Any]] = {}
        for record in self._earlier_records():
            row_id = record.get("id")
            if not isinstance(row_id, str) or record.get("status") != "ok" or wanted.get(row_id) != record.get("key"):
                continue
            if sha256_file(self.out / f"{row_id}.svg") == record.get("svg_sha256"):
                found[row_id] = record
        return found

    def _earlier_records(self) -> list[dict[str, Any]]:
        try:
            lines = self.path.read_bytes().splitlines()
        except FileNotFoundError:
            return []
        except OSError as exc:
            raise InputError(f"cannot read {self.path}: {exc.strerror or exc}") from exc
        records = []
        for line in lines:
            try:
                record = read_json(line, RESULTS_NAME)
            except InputError:
                continue  # a line cut short by a kill
            if isinstance(record, dict):
                records.append(record)
        return records

    def start(self, kept: list[dict[str, Any]]) -> None:
        """Rewrite the file with ``kept`` lines only, remove stale temporaries, open it for appending."""
        self.writer.write(self.path, b"".join(_line(r) for r in kept), what=RESULTS_NAME)
        for entry in os.scandir(self.out):
            if re.fullmatch(TEMP_NAME, entry.name) and entry.is_file(follow_symlinks=False):
                os.unlink(entry.path)
        self._append = os.open(self.path, os.O_WRONLY | os.O_APPEND)

    def append(self, records: list[dict[str, Any]]) -> None:
        """Add a line for each record, written in one call and synced once (nothing for none)."""
        if self._append is None:
            raise RuntimeError("Ledger.append before Ledger.start")
        if records:
            os.write(self._append, b"".join(_line(record) for record in records))
            os.fsync(self._append)


def _line(record: dict[str, Any]) -> bytes:
    return json.dumps(record, allow_nan=False).encode("utf-8") + b"\n"

"""A batch manifest: one JSON object a line, each a sketch to complete.

A row is ``{"id": "cat-1", "svg": "cats/1.svg", "prompt": "a cat", "heldout":
"cats/1-heldout.svg", "options": {"preset": "fast", "seed": 3}}``: paths are relative to
the manifest's folder; ``id`` (default: the SVG's file stem) names the outputs;
``heldout`` (optional) adds scores; ``options`` are ``autosketch.complete``'s keywords.
The driver reads each row's files here, so workers get their text and never a path.
A row that cannot run (bad JSON, a missing file, an empty prompt, a bad option) gets a
``problem`` and is recorded as failed; the others go on.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from autosketch.errors import AutosketchError, InputError, one_line
from autosketch.jsontext import read_json

# The keys of a row; its options are ``autosketch.complete``'s (``pipeline.options.OPTIONS``).
ROW_KEYS = ("id", "svg", "prompt", "heldout", "options")
# An id is a file name on every file system: letters, digits, _ . -, not starting with
# a dot, at most 100 characters (the outputs add ".svg"/".json").
ID_PATTERN = re.compile(r"[A-Za-z0-9_][\w.-]{0,99}", re.ASCII)
# A row is two paths, a prompt (under pipeline.MAX_PROMPT_CHARS) and a few options; a
# longer line is not a row and is refused without reading it whole.
MAX_LINE_BYTES = 64 * 1024


@dataclass(frozen=True)
class Task:
    """What a worker is sent: the SVG text, the prompt, the held-out SVG text and the options."""

    id: str
    svg: bytes
    prompt: str
    heldout: bytes | None
    options: dict[str, Any]


@dataclass(frozen=True)
class Row:
    """One manifest line.

    Attributes:
        line: its line number (from 1).
        id: the name of its outputs (``<id>.svg``, ``<id>.json``).
        task: what a worker runs, or None when ``problem`` is set.
        key: the content hash of the SVG, held-out SVG, prompt and options: the same key
            means the same work (a rerun skips it when its output is there).
        problem: why the row cannot run, one line, or None.
        inputs: the files it names (outputs must never replace one).
    """

    line: int
    id: str
    task: Task | None = None
    key: str = ""
    problem: str | None = None
    inputs: tuple[Path, ...] = field(default=())


def read_manifest(path: str | os.PathLike, defaults: dict[str, Any] | None = None) -> list[Row]:
    """The rows of the manifest at ``path``; ``defaults`` are options for rows that do not set them.

    Raises:
        InputError: the manifest is missing, not a file, or has no row.
    """
    manifest = Path(path)
    if not manifest.is_file():
        raise InputError(f"manifest {manifest} does not exist or is not a file")
    rows: list[Row] = []
    seen: dict[str, int] = {}
    try:
        with manifest.open("rb") as handle:
            for number, raw in enumerate(iter(lambda: handle.readline(MAX_LINE_BYTES + 1), b""), 1):
                if raw.strip():
                    rows.append(_row(number, raw, manifest.parent, defaults or {}, seen))
    except OSError as exc:
        raise InputError(f"cannot read manifest {manifest}: {exc.strerror or exc}") from exc
    if not rows:
        raise InputError(f"manifest {manifest} has no rows (one JSON object a line)")
    return rows


def _row(number: int, raw: bytes, folder: Path, defaults: dict[str, Any], seen: dict[str, int]) -> Row:
    """The row of one line, or a row with its ``problem`` (never raises for bad content)."""
    entry: Any = None
    try:
        if len(raw) > MAX_LINE_BYTES:
            raise InputError(f"the line is longer than {MAX_LINE_BYTES} bytes; a row is two paths, a prompt, options")
        entry = read_json(raw, "the line")
        if not isinstance(entry, dict):
            raise InputError(f"not a JSON object but {type(entry).__name__}")
        unknown = sorted(set(entry) - set(ROW_KEYS))
        if unknown:
            raise InputError(f"unknown key {', '.join(map(repr, unknown))}; a row has {', '.join(ROW_KEYS)}")
        row_id = _row_id(entry)
        if row_id.casefold() in seen:
            raise InputError(f"id {row_id!r} is also line {seen[row_id.casefold()]}'s; give each row its own id")
        seen[row_id.casefold()] = number
        return _checked_row(number, row_id, entry, folder, defaults)
    except AutosketchError as exc:
        given = entry.get("id") if isinstance(entry, dict) else None
        row_id = given if isinstance(given, str) and ID_PATTERN.fullmatch(given) else f"line-{number}"
        return Row(number, row_id, problem=f"line {number}: {one_line(exc)}")


def _row_id(entry: dict[str, Any]) -> str:
    given = entry.get("id")
    if given is None and isinstance(entry.get("svg"), str):
        given = Path(entry["svg"]).stem
    if not isinstance(given, str) or not ID_PATTERN.fullmatch(given):
        raise InputError(f"id must be 1-100 letters, digits, _ . - (not starting with a dot), got {given!r}")
    return given


def _checked_row(number: int, row_id: str, entry: dict[str, Any], folder: Path, defaults: dict[str, Any]) -> Row:
    """A row whose prompt and options are checked and whose files are read."""
    from autosketch.pipeline import check_prompt

    prompt = entry.get("prompt")
    if not isinstance(prompt, str):
        raise InputError(f"prompt must be a string, got {prompt!r}")
    check_prompt(prompt)
    options = dict(defaults)
    given = entry.get("options", {})
    if not isinstance(given, dict):
        raise InputError(f"options must be a JSON object, got {given!r}")
    options.update(given)
    check_options(options)
    svg_path = _path(entry.get("svg"), folder, "svg")
    heldout_path = _path(entry["heldout"], folder, "heldout") if entry.get("heldout") is not None else None
    svg = read_input(svg_path, "svg")
    heldout = read_input(heldout_path, "heldout") if heldout_path is not None else None
    task = Task(row_id, svg, prompt, heldout, options)
    inputs = (svg_path,) if heldout_path is None else (svg_path, heldout_path)
    return Row(number, row_id, task, content_key(task), inputs=inputs)


def _path(value: Any, folder: Path, what: str) -> Path:
    if not isinstance(value, str) or not value.strip():
        raise InputError(f"{what} must be a file path (relative to the manifest's folder), got {value!r}")
    return folder / Path(value).expanduser()


def read_input(path: Path, what: str) -> bytes:
    """The bytes of a row's file, refused before reading when over the SVG reader's size limit."""
    from autosketch.svg.limits import ReadLimits

    limit = ReadLimits().max_bytes
    try:
        if not path.is_file():
            raise InputError(f"{what} file {path} does not exist or is not a file")
        size = path.stat().st_size
        if size > limit:
            raise InputError(f"{what} file {path} has {size} bytes; the SVG reader takes at most {limit}")
        return path.read_bytes()
    except OSError as exc:
        raise InputError(f"cannot read {what} file {path}: {exc.strerror or exc}") from exc


def check_options(options: dict[str, Any]) -> None:
    """Check a row's options as ``autosketch.complete`` would, before any work (no model is built).

    Raises:
        InputError: an unknown option or name, a bad value, or a region that is not a box.
    """
    from autosketch.pipeline.options import read_options
    from autosketch.region import MASK_SUFFIXES

    region = options.get("region")
    if isinstance(region, str) and Path(region).suffix.lower() in MASK_SUFFIXES:
        raise InputError("region must be a box x0,y0,x1,y1 here: a mask is a file, and workers get no files")
    read_options(options)


def content_key(task: Task) -> str:
    """The sha256 of the task's SVG, held-out SVG, prompt and options (not its id)."""
    facts = {
        "svg": hashlib.sha256(task.svg).hexdigest(),
        "heldout": hashlib.sha256(task.heldout).hexdigest() if task.heldout is not None else None,
        "prompt": task.prompt,
        "options": task.options,
    }
    return hashlib.sha256(json.dumps(facts, sort_keys=True).encode("utf-8")).hexdigest()

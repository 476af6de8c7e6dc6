"""Manifest rows of eval's bench cases (``eval.cases``): a batch of known, scored work."""

from __future__ import annotations

import json
import os
from typing import Any

from autosketch.eval.cases import discover_cases


def case_rows(cases_dir: str | os.PathLike, options: dict[str, Any] | None = None) -> list[dict[str, Any]]:
    """One row per runnable case: its ``partial.svg``, ``heldout.svg`` and prompt, absolute paths.

    Raises:
        InputError: ``cases_dir`` holds no case (``eval.cases.discover_cases``).
    """
    rows = []
    for case in discover_cases(cases_dir):
        if case.problem is None:
            row = {"id": case.id, "svg": str(case.partial), "prompt": case.prompt, "options": dict(options or {})}
            rows.append(row | ({"heldout": str(case.heldout)} if case.heldout is not None else {}))
    return rows


def manifest_text(rows: list[dict[str, Any]]) -> str:
    """The JSONL text of ``rows``."""
    return "".join(json.dumps(row) + "\n" for row in rows)

"""Finding what was asked for in a VLM's answer text: the first JSON value, one-line snippets.

Models wrap answers in code fences and add a sentence before or after; ``first_json``
looks inside the fences first, then at the whole text, and takes the first value that
the caller accepts. Nothing here executes anything.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from typing import Any

from autosketch.errors import VLMResponseError

# Only the first this-many '{' / '[' positions are tried as JSON starts (bounded work).
MAX_JSON_STARTS = 200

FENCE = re.compile(r"```[ \t]*([A-Za-z0-9_+-]*)[^\n]*\n(.*?)(?:```|\Z)", re.DOTALL)


def snippet(text: str, limit: int = 80) -> str:
    """``text`` on one line, cut to ``limit`` characters (for error messages)."""
    flat = " ".join(str(text).split())
    return flat if len(flat) <= limit else flat[: limit - 3] + "..."


def first_json(text: str, accept: Callable[[Any], bool], error: type[VLMResponseError] = VLMResponseError) -> Any:
    """The first JSON object or array in ``text`` (fenced blocks first) that ``accept`` takes.

    Raises:
        ``error``: no such value (the message quotes the start of the answer).
    """
    decoder = json.JSONDecoder()
    candidates = [m.group(2) for m in FENCE.finditer(text)] + [text]
    for candidate in candidates:
        starts = [m.start() for m in re.finditer(r"[{\[]", candidate)][:MAX_JSON_STARTS]
        for start in starts:
            try:
                value, _ = decoder.raw_decode(candidate, start)
            except ValueError:
                continue
            if accept(value):
                return value
    raise error(f"the model's answer has no JSON object ({snippet(text)})")

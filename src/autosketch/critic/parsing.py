"""Reading a VLM's answers: the style line, the JSON differences, the python code block.

Models wrap answers in code fences, add a sentence before or after, or answer in a
slightly different shape than asked; these functions accept what a careful reader would
and raise :class:`~autosketch.errors.CriticResponseError` with a one-line reason for the
rest. Nothing here executes the model's code: it is returned as text, and the sandbox in
``autosketch.adjust`` runs it.
"""

from __future__ import annotations

import json
import math
import re
from typing import Any

from autosketch.critic.base import Difference
from autosketch.errors import CriticResponseError
from autosketch.vlm.answers import FENCE, first_json, snippet

__all__ = ["extract_code", "parse_differences", "parse_style_description", "snippet"]

# At most this many differences are kept from one answer (a runaway list is noise).
MAX_DIFFERENCES = 50
# Text values (descriptions, input/new values) are cut to this many characters.
MAX_TEXT = 400
# The style description appended to the prompt is cut to this many characters.
MAX_STYLE_CHARS = 300
_DEF = re.compile(r"^def[ \t]+adjust_sketch[ \t]*\(", re.MULTILINE)
# A top-level line that reads as python rather than prose (for answers without fences).
_CODE_LINE = re.compile(
    r"^(?:[ \t]|#|@|def |class |import |from |return\b|if |for |while |try:|with |"
    r"[A-Za-z_][\w.]*\s*(?:[=(\[]|\+=|-=|\*=|/=))"
)
_SEVERITY_WORDS = {
    "none": 0.0,
    "negligible": 0.05,
    "minor": 0.25,
    "low": 0.25,
    "small": 0.25,
    "slight": 0.25,
    "moderate": 0.5,
    "medium": 0.5,
    "noticeable": 0.5,
    "major": 0.8,
    "high": 0.8,
    "large": 0.8,
    "severe": 1.0,
    "glaring": 1.0,
    "critical": 1.0,
}


# ---------------------------------------------------------------------- style description


def parse_style_description(text: str | None) -> str:
    """The stage-1a style description as one line of prompt-ready words.

    Code fences, surrounding quotes, a leading label ("Style:") and list bullets are
    removed and lines are joined with commas; the result is cut at a word boundary to ``MAX_STYLE_CHARS``.

    Raises:
        CriticResponseError: the answer is empty.
    """
    if text is None or not text.strip():
        raise CriticResponseError("the model's style description is empty")
    body = text.strip()
    fenced = FENCE.search(body)
    if fenced and fenced.group(2).strip():
        body = fenced.group(2)
    parts = [part.strip(" -*•\t").rstrip(",; ") for part in body.splitlines()]
    line = ", ".join(part for part in parts if part)
    line = re.sub(r"^(?:style(?: description)?|description)\s*:\s*", "", line, flags=re.IGNORECASE)
    line = line.strip().strip("\"'`").strip()
    if not line:
        raise CriticResponseError(f"the model's style description has no words ({snippet(text)})")
    if len(line) > MAX_STYLE_CHARS:
        cut = line[:MAX_STYLE_CHARS]
        line = cut[: cut.rfind(" ")] if " " in cut else cut
        line = line.rstrip(" ,;")
    return line


# ---------------------------------------------------------------------- differences


def parse_differences(text: str | None) -> list[Difference]:
    """The style differences in a model's JSON answer.

    Accepted shapes (the first JSON value found, inside code fences or not):
    ``{"differences": [{...}, ...]}`` as asked; a bare list ``[{...}, ...]``; and a
    mapping ``{"thickness": "description", ...}`` (the paper's example format), whose
    values may also be objects with the fields below.

    Each difference needs a non-empty text ``property``; ``description`` (text) is made
    from the values when missing; ``input_value`` / ``new_value`` are numbers or text
    (other JSON becomes compact text); ``severity`` is clamped to [0, 1], words such as
    "low" / "moderate" / "high" map to 0.25 / 0.5 / 0.8, and anything else becomes None.
    An empty list means "no differences". At most ``MAX_DIFFERENCES`` are kept.

    Raises:
        CriticResponseError: no JSON value, or one whose shape or fields are wrong.
    """
    if text is None or not text.strip():
        raise CriticResponseError("the model's answer is empty (expected JSON differences)")
    value = _first_json(text)
    items = _difference_items(value, text)
    return [_difference(item, i) for i, item in enumerate(items[:MAX_DIFFERENCES])]


def _first_json(text: str) -> Any:
    """The first JSON object, or array of objects, in ``text``, fenced blocks first."""

    def differences_shaped(value: Any) -> bool:
        return isinstance(value, dict) or (isinstance(value, list) and all(isinstance(v, dict) for v in value))

    return first_json(text, differences_shaped, CriticResponseError)


def _difference_items(value: Any, text: str) -> list[dict[str, Any]]:
    if isinstance(value, list):
        return value
    key = next((k for k in value if isinstance(k, str) and k.lower() in ("differences", "style_differences")), None)
    if key is not None:
        items = value[key]
        if not isinstance(items, list):
            raise CriticResponseError(
                f'"{key}" in the model\'s answer is not a list but {type(items).__name__} ({snippet(text)})'
            )
        return items
    if "property" in value:  # one difference on its own
        return [value]
    if value and all(isinstance(v, (str, dict)) for v in value.values()):
        return [
            {"property": k, **v} if isinstance(v, dict) else {"property": k, "description": v} for k, v in value.items()
        ]
    raise CriticResponseError(f'the model\'s JSON has no "differences" list ({snippet(text)})')


def _difference(item: Any, index: int) -> Difference:
    if not isinstance(item, dict):
        raise CriticResponseError(f"difference {index} is not a JSON object but {snippet(json.dumps(item), 40)}")
    prop = item.get("property", item.get("name"))
    if not isinstance(prop, str) or not prop.strip():
        raise CriticResponseError(f'difference {index} has no "property" text ({snippet(json.dumps(item), 60)})')
    input_value = _value(item.get("input_value"))
    new_value = _value(item.get("new_value"))
    description = item.get("description")
    if description is None or (isinstance(description, str) and not description.strip()):
        description = f"{prop.strip()}: input {input_value}, new {new_value}"
    elif not isinstance(description, str):
        raise CriticResponseError(f'difference {index} has a "description" that is not text')
    return Difference(
        property=prop.strip()[:MAX_TEXT],
        description=" ".join(description.split())[:MAX_TEXT],
        input_value=input_value,
        new_value=new_value,
        severity=_severity(item.get("severity")),
    )


def _value(value: Any) -> float | str | None:
    if value is None:
        return None
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, (int, float)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, str):
        return value.strip()[:MAX_TEXT]
    return json.dumps(value, separators=(",", ":"))[:MAX_TEXT]


def _severity(value: Any) -> float | None:
    if isinstance(value, bool) or value is None:
        return None
    if isinstance(value, str):
        word = value.strip().lower()
        if word in _SEVERITY_WORDS:
            return _SEVERITY_WORDS[word]
        try:
            value = float(word.rstrip("%")) / (100.0 if word.endswith("%") else 1.0)
        except ValueError:
            return None
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return min(1.0, max(0.0, float(value)))


# ---------------------------------------------------------------------- code


def extract_code(text: str | None) -> str:
    """The python source of ``adjust_sketch`` in a model's answer, as text (never run here).

    The first fenced block (```python, ```py or a bare ```) that defines
    ``adjust_sketch`` wins; an unterminated fence (an answer cut off) runs to the end.
    Without fences, the code starts at the python lines right before
    ``def adjust_sketch(`` and stops at the first line of prose after it.

    Raises:
        CriticResponseError: no code that defines ``adjust_sketch``.
    """
    if text is None or not text.strip():
        raise CriticResponseError("the model's answer is empty (expected a python code block)")
    blocks = [(m.group(1).lower(), m.group(2)) for m in FENCE.finditer(text)]
    for language, body in blocks:
        if language in ("python", "py", "python3", "") and _DEF.search(body):
            return body.strip("\n") + "\n"
    if not blocks or not any(_DEF.search(body) for _, body in blocks):
        bare = _bare_code(text)
        if bare is not None:
            return bare
    if blocks:
        raise CriticResponseError(
            f"the model's code block does not define adjust_sketch(sketch) ({snippet(blocks[0][1])})"
        )
    raise CriticResponseError(f"the model's answer has no python code block ({snippet(text)})")


def _bare_code(text: str) -> str | None:
    match = _DEF.search(text)
    if match is None:
        return None
    lines = text.splitlines()
    first = text.count("\n", 0, match.start())
    start = first
    while start > 0 and (not lines[start - 1].strip() or _CODE_LINE.match(lines[start - 1])):
        start -= 1
    end = first + 1
    while end < len(lines) and (not lines[end].strip() or _CODE_LINE.match(lines[end])):
        end += 1
    code = "\n".join(lines[start:end]).strip("\n")
    return code + "\n"

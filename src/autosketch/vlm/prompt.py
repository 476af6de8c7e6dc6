"""One request to a VLM and one recorded exchange, independent of any wire protocol."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True, eq=False)
class VLMPrompt:
    """One request to a VLM: a system text, one user text and one PNG.

    Attributes:
        step: what the request is for (``"describe_style"``, ``"draw_guide"``...), kept in
            the transcript.
        system: the preamble (sent as the system message / system instruction).
        text: the user message's text.
        image_png: the PNG sent with it.
        expects_json: the answer must be JSON (a backend may switch on its JSON mode).
    """

    step: str
    system: str
    text: str
    image_png: bytes
    expects_json: bool = False


@dataclass
class Exchange:
    """One recorded request/response with a model (an entry of a client's ``transcript``)."""

    step: str
    request: dict[str, Any] = field(default_factory=dict)
    response: Any = None
    seconds: float | None = None
    error: str | None = None

"""What the VLM critics share: the three steps of the critic protocol over a VLM client.

A backend (``OpenAICritic``, ``GeminiCritic``) is :class:`RemoteCritic` over a client of
the shared VLM layer (``autosketch.vlm``: transport, key lookup, bounded retries with
backoff and ``Retry-After``, timeouts, the transcript; the vlm guide uses the same
layer). This module adds what only a critic has: its three prompts and parsers, the
``max_svg_chars`` option, and its errors (:class:`CriticUnavailableError` when the server
keeps failing, ``CriticResponseError`` when an answer cannot be read).
"""

from __future__ import annotations

from typing import Any

from autosketch.critic.base import CritiqueRequest, Difference, StyleRequest
from autosketch.critic.parsing import extract_code, parse_differences, parse_style_description
from autosketch.critic.prompts import adjustment_prompt, differences_prompt, style_prompt
from autosketch.critic.svgcompact import MIN_CHARS
from autosketch.errors import CriticResponseError, InputError, VLMUnavailableError
from autosketch.vlm.client import INSTALL_HINT, VLMClient, client_options

__all__ = [
    "DEFAULT_SVG_CHARS",
    "INSTALL_HINT",
    "CriticUnavailableError",
    "RemoteCritic",
    "check_svg_chars",
    "remote_options",
]

# The longest SVG text a critic is shown by default (a per-stroke summary beyond it).
DEFAULT_SVG_CHARS = 24_000


class CriticUnavailableError(VLMUnavailableError):
    """A VLM critic's server failed (HTTP error, timeout, unreachable) and retrying did not help."""


def check_svg_chars(value: Any) -> int:
    """``max_svg_chars`` checked: an integer of at least ``svgcompact.MIN_CHARS``."""
    if isinstance(value, bool) or not isinstance(value, int) or value < MIN_CHARS:
        raise InputError(f"max_svg_chars must be an integer >= {MIN_CHARS}, got {value!r}")
    return value


# A critic backend's __init__ shows the client's options beside its own (max_svg_chars...).
remote_options = client_options


class RemoteCritic(VLMClient):
    """The critic protocol over a VLM client; a backend also inherits its client class
    (``class OpenAICritic(RemoteCritic, OpenAIClient)``) and sets ``max_svg_chars``."""

    role = "critic"
    unavailable_error = CriticUnavailableError
    response_error = CriticResponseError
    max_svg_chars = DEFAULT_SVG_CHARS

    @property
    def config(self) -> dict[str, Any]:
        return {**super().config, "max_svg_chars": self.max_svg_chars}

    def describe_style(self, request: StyleRequest) -> str:
        """One line of style words for the prompt (stage 1a)."""
        return self.ask(style_prompt(request), parse_style_description)

    def find_differences(self, request: CritiqueRequest) -> list[Difference]:
        """The style differences the model sees between input and new strokes."""
        return self.ask(differences_prompt(request, max_svg_chars=self.max_svg_chars), parse_differences)

    def write_adjustment(self, request: CritiqueRequest, differences: list[Difference]) -> str:
        """The model's completed skeleton, as text: it is run by the sandbox, never here."""
        prompt = adjustment_prompt(request, list(differences), max_svg_chars=self.max_svg_chars)
        return self.ask(prompt, extract_code)

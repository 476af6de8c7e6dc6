"""``gemini:MODEL``: Google's Gemini as the critic.

The wire protocol, key lookup and API version are :mod:`autosketch.vlm.gemini_client`'s;
the three steps and their prompts are :class:`~autosketch.critic.remote.RemoteCritic`'s.
"""

from __future__ import annotations

from typing import Any

from autosketch.critic.remote import DEFAULT_SVG_CHARS, RemoteCritic, check_svg_chars, remote_options
from autosketch.vlm.gemini_client import DEFAULT_MODEL, GeminiClient

__all__ = ["DEFAULT_MODEL", "GeminiCritic"]


class GeminiCritic(RemoteCritic, GeminiClient):
    """The VLM critic over the Gemini API (``models.generate_content``).

    Args:
        model, base_url, api_key, api_version, timeout_s, max_retries, backoff_s,
            max_backoff_s, temperature, max_output_tokens, json_mode: as for
            :class:`~autosketch.vlm.gemini_client.GeminiClient`.
        max_svg_chars: as for :class:`~autosketch.critic.openai_critic.OpenAICritic`.

    Raises:
        BackendUnavailableError: google-genai is missing, or the official endpoint is
            chosen and no key is set.
        InputError: an argument is out of range (named in the message).
    """

    @remote_options
    def __init__(
        self,
        model: str = DEFAULT_MODEL,
        base_url: str | None = None,
        api_key: str | None = None,
        *,
        api_version: str | None = "v1",
        max_svg_chars: int = DEFAULT_SVG_CHARS,
        **options: Any,
    ) -> None:
        self.max_svg_chars = check_svg_chars(max_svg_chars)
        GeminiClient.__init__(self, model, base_url, api_key, api_version=api_version, **options)

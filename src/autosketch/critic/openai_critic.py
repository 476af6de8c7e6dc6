"""``openai:MODEL``: GPT-4o (the paper's VLM), or any OpenAI-compatible server, as the critic.

The wire protocol, key lookup and base URLs are :mod:`autosketch.vlm.openai_client`'s;
the three steps and their prompts are :class:`~autosketch.critic.remote.RemoteCritic`'s.
With ``base_url`` it talks to vLLM, Ollama or LM Studio serving a vision model such as
Qwen-VL (the paper's Qwen run). JSON mode is used for the differences step only.
"""

from __future__ import annotations

from typing import Any

from autosketch.critic.remote import DEFAULT_SVG_CHARS, RemoteCritic, check_svg_chars, remote_options
from autosketch.vlm.openai_client import DEFAULT_MODEL, OpenAIClient

__all__ = ["DEFAULT_MODEL", "OpenAICritic"]


class OpenAICritic(RemoteCritic, OpenAIClient):
    """The paper's VLM critic over the OpenAI chat-completions API.

    Args:
        model, base_url, api_key, image_detail, timeout_s, max_retries, backoff_s,
            max_backoff_s, temperature, max_output_tokens, json_mode: as for
            :class:`~autosketch.vlm.openai_client.OpenAIClient`.
        max_svg_chars: the SVG sent is at most this long; longer sketches become a
            per-stroke summary (``autosketch.critic.svgcompact``).

    Raises:
        BackendUnavailableError: the openai package is missing, or api.openai.com is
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
        image_detail: str | None = None,
        max_svg_chars: int = DEFAULT_SVG_CHARS,
        **options: Any,
    ) -> None:
        self.max_svg_chars = check_svg_chars(max_svg_chars)
        OpenAIClient.__init__(self, model, base_url, api_key, image_detail=image_detail, **options)

"""``openai:MODEL``: GPT-4o, or any OpenAI-compatible server (vLLM, Ollama, LM Studio).

With ``base_url`` the same code talks to vLLM, Ollama or LM Studio serving a vision
model such as Qwen-VL: e.g. ``http://localhost:8000/v1`` (vLLM),
``http://localhost:11434/v1`` (Ollama), ``http://localhost:1234/v1`` (LM Studio).

One request is ``POST {base_url}/chat/completions`` with ``Authorization: Bearer KEY``
and the JSON body::

    {"model": MODEL, "temperature": 0, "max_tokens": 4096,
     "messages": [{"role": "system", "content": PREAMBLE},
                  {"role": "user", "content": [
                      {"type": "image_url", "image_url": {"url": "data:image/png;base64,..."}},
                      {"type": "text", "text": "..."}]}],
     "response_format": {"type": "json_object"}}   # JSON answers, JSON mode only

The key is ``api_key``, else ``OPENAI_API_KEY``. For api.openai.com a missing key is a
``BackendUnavailableError``; a ``base_url`` server gets the placeholder key
``"not-needed"`` when none is set (local servers ignore it). ``OPENAI_BASE_URL`` is used
when no ``base_url`` is given, as the openai SDK itself does.
"""

from __future__ import annotations

import base64
import os
from typing import Any

from autosketch.errors import BackendUnavailableError, InputError
from autosketch.vlm.client import INSTALL_HINT, Failure, VLMClient, client_options
from autosketch.vlm.prompt import VLMPrompt

KEY_VARIABLE = "OPENAI_API_KEY"
BASE_URL_VARIABLE = "OPENAI_BASE_URL"
DEFAULT_MODEL = "gpt-4o"
IMAGE_DETAILS = (None, "low", "high", "auto")


class OpenAIClient(VLMClient):
    """A VLM over the OpenAI chat-completions API.

    Args:
        model: the model name (``gpt-4o``; a compatible server's own name, e.g.
            ``Qwen/Qwen2.5-VL-7B-Instruct`` on vLLM or ``qwen2.5vl:7b`` on Ollama).
        base_url: an OpenAI-compatible server's URL ending in ``/v1``; None for
            api.openai.com (or ``OPENAI_BASE_URL`` when that is set).
        api_key: the key; None reads ``OPENAI_API_KEY``.
        timeout_s, max_retries, backoff_s, max_backoff_s, temperature, max_output_tokens,
            json_mode: :class:`~autosketch.vlm.client.VLMClientConfig` (``max_output_tokens``
            is sent as ``max_tokens``; ``json_mode`` asks for
            ``response_format={"type": "json_object"}`` when the answer is JSON).
        image_detail: the image part's ``detail`` ("low", "high", "auto"); None omits it.

    Raises:
        BackendUnavailableError: the openai package is missing, or api.openai.com is
            chosen and no key is set.
        InputError: an argument is out of range (named in the message).
    """

    backend = "openai"
    default_endpoint = "https://api.openai.com/v1"
    official_hosts = ("api.openai.com",)

    @client_options
    def __init__(
        self,
        model: str = DEFAULT_MODEL,
        base_url: str | None = None,
        api_key: str | None = None,
        *,
        image_detail: str | None = None,
        **options: Any,
    ) -> None:
        super().__init__(model, base_url or os.environ.get(BASE_URL_VARIABLE) or None, **options)
        if image_detail not in IMAGE_DETAILS:
            raise InputError(f"image_detail must be 'low', 'high', 'auto' or None, got {image_detail!r}")
        self.image_detail = image_detail
        openai = _import_openai(self.role)
        self._openai = openai
        key = self._api_key(
            api_key,
            (KEY_VARIABLE,),
            f"an OpenAI API key: set {KEY_VARIABLE} (or pass api_key), "
            "or give the base_url of an OpenAI-compatible server",
        )
        # max_retries=0: VLMClient.ask is the only retry loop (bounded, testable).
        self._client = openai.OpenAI(api_key=key, base_url=self.endpoint, timeout=self.timeout_s, max_retries=0)

    @property
    def config(self) -> dict[str, Any]:
        return {**super().config, "image_detail": self.image_detail, "key_source": self.key_source}

    def request_body(self, prompt: VLMPrompt) -> dict[str, Any]:
        """The chat-completions arguments for ``prompt`` (the JSON body, less the SDK's defaults)."""
        image: dict[str, Any] = {"url": "data:image/png;base64," + base64.b64encode(prompt.image_png).decode("ascii")}
        if self.image_detail is not None:
            image["detail"] = self.image_detail
        body: dict[str, Any] = {
            "model": self.model,
            "messages": [
                {"role": "system", "content": prompt.system},
                {
                    "role": "user",
                    "content": [{"type": "image_url", "image_url": image}, {"type": "text", "text": prompt.text}],
                },
            ],
            "temperature": self.temperature,
        }
        if self.max_output_tokens is not None:
            body["max_tokens"] = self.max_output_tokens
        if self.json_mode and prompt.expects_json:
            body["response_format"] = {"type": "json_object"}
        return body

    def _send(self, prompt: VLMPrompt) -> str | None:
        completion = self._client.chat.completions.create(**self.request_body(prompt))
        choices = getattr(completion, "choices", None) or []
        if not choices:
            raise self.response_error(f"{self.name} ({prompt.step}): the server's answer has no choices")
        message = choices[0].message
        content = getattr(message, "content", None)
        if content is None and getattr(message, "refusal", None):
            raise self.response_error(f"{self.name} ({prompt.step}): the model refused: {message.refusal}")
        return content

    def _classify(self, exc: BaseException) -> Failure | None:
        openai = self._openai
        if isinstance(exc, openai.APIStatusError):
            return self._http_failure(
                exc.status_code,
                _message(exc),
                exc.response.headers,
                key_problem=exc.status_code in (401, 403),
                key_hint=f"check {KEY_VARIABLE}",
            )
        return super()._classify(exc)


def _message(exc: Any) -> str:
    """The error's message from an OpenAI-style body ``{"error": {"message": ...}}``."""
    body = getattr(exc, "body", None)
    if isinstance(body, dict):
        error = body.get("error", body)
        if isinstance(error, dict) and isinstance(error.get("message"), str):
            return error["message"]
        if isinstance(error, str):
            return error
    text = getattr(getattr(exc, "response", None), "text", "") or ""
    return text or str(exc)


def _import_openai(role: str) -> Any:
    try:
        import openai
    except ImportError as exc:
        raise BackendUnavailableError(f"the openai {role} needs the openai package: {INSTALL_HINT}") from exc
    return openai

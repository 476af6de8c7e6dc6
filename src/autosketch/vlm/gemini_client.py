"""``gemini:MODEL``: Google's Gemini through the google-genai SDK.

One request is ``POST {base_url}/{api_version}/models/{MODEL}:generateContent`` with
the header ``x-goog-api-key: KEY`` and the JSON body::

    {"contents": [{"role": "user", "parts": [
         {"inlineData": {"data": "<URL-safe base64 PNG>", "mime_type": "image/png"}},
         {"text": "..."}]}],
     "systemInstruction": {"role": "user", "parts": [{"text": PREAMBLE}]},
     "generationConfig": {"temperature": 0, "maxOutputTokens": 4096,
                          "responseMimeType": "application/json"}}   # JSON answers, JSON mode only

(as google-genai 3.9 writes it, checked against the test double: note the URL-safe
base64 and the snake_case ``mime_type`` inside ``inlineData``: the SDK's own encoding).

``api_version`` is ``v1`` unless told otherwise (pass ``"v1beta"`` for preview models and
features); it is pinned because the SDK's own default moved (google-genai 1.0 used
``v1beta``, 3.x uses ``v1``). None leaves the choice to the SDK and
``GOOGLE_GENAI_API_VERSION``.

The key is ``api_key``, else ``GOOGLE_API_KEY``, else ``GEMINI_API_KEY`` (the SDK's own
order: it prefers ``GOOGLE_API_KEY`` when both are set). For the official endpoint a
missing key is a ``BackendUnavailableError``; a ``base_url`` server (a proxy, a test
double) gets the placeholder key ``"not-needed"`` when none is set, since the SDK
insists on a key. ``GOOGLE_GENAI_USE_VERTEXAI`` is ignored: this is the Gemini API.
"""

from __future__ import annotations

from typing import Any

from autosketch.errors import BackendUnavailableError, InputError
from autosketch.vlm.answers import snippet
from autosketch.vlm.client import INSTALL_HINT, REASON_CHARS, Failure, VLMClient, client_options
from autosketch.vlm.prompt import VLMPrompt

KEY_VARIABLES = ("GOOGLE_API_KEY", "GEMINI_API_KEY")
DEFAULT_MODEL = "gemini-2.0-flash"
# The SDK takes its timeout in milliseconds.
MS_PER_S = 1000


class GeminiClient(VLMClient):
    """A VLM over the Gemini API (``models.generate_content``).

    Args:
        model: the model name (``gemini-2.0-flash``, ``gemini-2.5-pro``...).
        base_url: another server speaking the Gemini API (a proxy); None for
            generativelanguage.googleapis.com.
        api_key: the key; None reads ``GOOGLE_API_KEY``, then ``GEMINI_API_KEY``.
        api_version: the URL's version segment ("v1", "v1beta"); None for the SDK's default.
        timeout_s, max_retries, backoff_s, max_backoff_s, temperature, max_output_tokens,
            json_mode: :class:`~autosketch.vlm.client.VLMClientConfig` (``json_mode`` sets
            ``response_mime_type="application/json"``).

    Raises:
        BackendUnavailableError: google-genai is missing, or the official endpoint is
            chosen and no key is set.
        InputError: an argument is out of range (named in the message).
    """

    backend = "gemini"
    default_endpoint = "https://generativelanguage.googleapis.com"
    official_hosts = ("generativelanguage.googleapis.com",)

    @client_options
    def __init__(
        self,
        model: str = DEFAULT_MODEL,
        base_url: str | None = None,
        api_key: str | None = None,
        *,
        api_version: str | None = "v1",
        **options: Any,
    ) -> None:
        super().__init__(model, base_url, **options)
        if api_version is not None and (not isinstance(api_version, str) or not api_version.strip("/ ")):
            raise InputError(f"api_version must be a version like 'v1' or 'v1beta', got {api_version!r}")
        self.api_version = api_version.strip("/ ") if api_version else None
        genai, types, errors = _import_genai(self.role)
        self._types = types
        self._errors = errors
        key = self._api_key(
            api_key, KEY_VARIABLES, "a Gemini API key: set GEMINI_API_KEY or GOOGLE_API_KEY (or pass api_key)"
        )
        http: dict[str, Any] = {"timeout": max(1, round(self.timeout_s * MS_PER_S))}
        if self.base_url is not None:
            http["base_url"] = self.base_url
        if self.api_version is not None:
            http["api_version"] = self.api_version
        if hasattr(types, "HttpRetryOptions"):  # attempts=1: VLMClient.ask is the only loop
            http["retry_options"] = types.HttpRetryOptions(attempts=1)
        self._client = genai.Client(api_key=key, vertexai=False, http_options=types.HttpOptions(**http))

    @property
    def config(self) -> dict[str, Any]:
        return {**super().config, "api_version": self.api_version, "key_source": self.key_source}

    def _send(self, prompt: VLMPrompt) -> str | None:
        types = self._types
        contents = [
            types.Content(
                role="user",
                parts=[
                    types.Part(inline_data=types.Blob(mime_type="image/png", data=prompt.image_png)),
                    types.Part(text=prompt.text),
                ],
            )
        ]
        config: dict[str, Any] = {"system_instruction": prompt.system, "temperature": self.temperature}
        if self.max_output_tokens is not None:
            config["max_output_tokens"] = self.max_output_tokens
        if self.json_mode and prompt.expects_json:
            config["response_mime_type"] = "application/json"
        response = self._client.models.generate_content(
            model=self.model, contents=contents, config=types.GenerateContentConfig(**config)
        )
        text = response.text
        if text is None:
            raise self.response_error(f"{self.name} ({prompt.step}): the answer has no text ({_why_empty(response)})")
        return text

    def _classify(self, exc: BaseException) -> Failure | None:
        if isinstance(exc, self._errors.APIError):
            status = int(getattr(exc, "code", 0) or 0)
            message = " ".join(str(p) for p in (getattr(exc, "status", None), getattr(exc, "message", None)) if p)
            key_problem = status in (401, 403) or (status == 400 and "api key" in message.lower())
            headers = getattr(getattr(exc, "response", None), "headers", None)
            return self._http_failure(
                status,
                message or snippet(str(exc), REASON_CHARS),
                headers,
                key_problem=key_problem,
                key_hint="check GEMINI_API_KEY / GOOGLE_API_KEY",
            )
        return super()._classify(exc)


def _why_empty(response: Any) -> str:
    """Why a Gemini answer has no text: a blocked prompt or the candidate's finish reason."""
    feedback = getattr(response, "prompt_feedback", None)
    block = getattr(feedback, "block_reason", None)
    if block:
        return f"prompt blocked: {getattr(block, 'value', block)}"
    candidates = getattr(response, "candidates", None) or []
    if not candidates:
        return "no candidates"
    reason = getattr(candidates[0], "finish_reason", None)
    return f"finish reason {getattr(reason, 'value', reason)}" if reason else "empty candidate"


def _import_genai(role: str) -> tuple[Any, Any, Any]:
    try:
        from google import genai
        from google.genai import errors, types
    except ImportError as exc:
        raise BackendUnavailableError(f"the gemini {role} needs the google-genai package: {INSTALL_HINT}") from exc
    return genai, types, errors

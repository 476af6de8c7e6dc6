"""What every VLM client shares: settings, key lookup, bounded retries, the transcript.

A backend (``OpenAIClient``, ``GeminiClient``) implements two methods: ``_send`` turns a
:class:`~autosketch.vlm.prompt.VLMPrompt` into one SDK call and returns the answer's
text, and ``_classify`` says whether an exception from that call is a server failure
worth retrying (HTTP 408/409/429/5xx, a timeout, a dropped connection) or not (any other
HTTP status; a refused connection: nothing listens there, and waiting will not change
that within a run, so the caller's fallback takes over at once). The SDKs' own retries
are switched off so that :meth:`VLMClient.ask` is the only loop: ``1 + max_retries``
attempts with exponential backoff (``backoff_s * 2**k``, capped at ``max_backoff_s``, at
least the server's ``Retry-After`` up to the same cap), then ``unavailable_error`` naming
the endpoint, the model and the last failure.

Every attempt is one entry in ``transcript`` (the fields of
:class:`~autosketch.vlm.prompt.Exchange`, as a dict): the preamble and text sent, the
image's size and SHA-256 instead of its bytes, the answer's text, the seconds it took,
and the error, if any (a transport failure, or why the answer could not be read).

The VLM critics (``autosketch.critic``) and the vlm guide (``autosketch.guide.vlm``) are
both clients of this layer; ``role`` ("critic", "guide") names which in messages.
"""

from __future__ import annotations

import dataclasses
import hashlib
import inspect
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar, TypeVar
from urllib.parse import urlsplit

from autosketch.errors import (
    BackendUnavailableError,
    InputError,
    VLMResponseError,
    VLMUnavailableError,
)
from autosketch.vlm.answers import snippet
from autosketch.vlm.prompt import Exchange, VLMPrompt

INSTALL_HINT = "pip install 'autosketch[vlm]'"
# A placeholder key for servers that need none (vLLM, Ollama, LM Studio): the SDKs insist on one.
PLACEHOLDER_KEY = "not-needed"
RETRY_STATUSES = frozenset({408, 409, 429})
# At most this many further attempts after a failed one (a run must end in bounded time).
MAX_RETRIES_LIMIT = 10
# Longest error text from a server quoted in a failure's reason.
REASON_CHARS = 160

T = TypeVar("T")


@dataclass(frozen=True)
class Failure:
    """What went wrong in one attempt.

    Attributes:
        reason: one line for the user ("HTTP 429: rate limit reached").
        retryable: whether another attempt may succeed.
        status: the HTTP status, if there was a response.
        retry_after: the server's ``Retry-After`` in seconds, if it sent one.
    """

    reason: str
    retryable: bool
    status: int | None = None
    retry_after: float | None = None


def status_failure(status: int, message: str, headers: Any = None, hint: str = "") -> Failure:
    """A ``Failure`` for an HTTP error response (retryable for 408/409/429/5xx)."""
    retry_after = None
    if headers is not None:
        try:
            retry_after = float(headers.get("retry-after"))
        except (TypeError, ValueError, AttributeError):
            retry_after = None
        if retry_after is not None and not (math.isfinite(retry_after) and retry_after >= 0):
            retry_after = None
    retryable = status in RETRY_STATUSES or status >= 500
    reason = f"HTTP {status}" + (f": {snippet(message, REASON_CHARS)}" if message else "")
    if hint and not retryable:
        reason += f" ({hint})"
    return Failure(reason, retryable, status, retry_after)


def transport_failure(exc: BaseException, timeout_s: float) -> Failure | None:
    """A ``Failure`` for a timeout or dropped connection, recognised by the exception's class
    names (the SDKs wrap or re-raise httpx's), or None for anything else."""
    names = {cls.__name__ for cls in type(exc).__mro__}
    if names & {"TimeoutException", "APITimeoutError", "TimeoutError", "ReadTimeout", "ConnectTimeout"}:
        return Failure(f"no answer within the {timeout_s:g} s timeout", True)
    if any(isinstance(cause, ConnectionRefusedError) for cause in _causes(exc)):
        return Failure("connection refused: no server listens at that address (is it running?)", False)
    if names & {"TransportError", "NetworkError", "APIConnectionError", "ConnectionError", "RemoteProtocolError"}:
        return Failure(f"connection failed ({type(exc).__name__}: {snippet(str(exc) or '-', 120)})", True)
    return None


def _causes(exc: BaseException) -> list[BaseException]:
    """``exc`` and the exceptions it was raised from or during, outermost first (each once):
    the SDKs wrap httpx's errors, which wrap the socket's."""
    chain: list[BaseException] = []
    current: BaseException | None = exc
    while current is not None and all(current is not seen for seen in chain):
        chain.append(current)
        current = current.__cause__ or current.__context__
    return chain


def image_digest(png: bytes) -> dict[str, Any]:
    """What the transcript keeps of an image: its type, size and SHA-256 (not the bytes)."""
    return {"mime_type": "image/png", "bytes": len(png), "sha256": hashlib.sha256(png).hexdigest()}


def client_options(init: Callable[..., None]) -> Callable[..., None]:
    """Decorate a backend's ``__init__(self, model, base_url, api_key, *, own..., **options)``.

    ``options`` are :class:`VLMClient`'s keyword options (``timeout_s`` ... ``json_mode``),
    passed on to its constructor. The decorated ``__init__`` shows them in its signature
    (which the registries check options against), after the positional parameters and
    before the backend's own keyword-only ones.
    """
    own = list(inspect.signature(init).parameters.values())
    shared = [p for p in inspect.signature(VLMClient.__init__).parameters.values() if p.kind is p.KEYWORD_ONLY]
    positional = [p for p in own if p.kind is p.POSITIONAL_OR_KEYWORD]
    keyword = [p for p in own if p.kind is p.KEYWORD_ONLY]
    init.__signature__ = inspect.Signature(positional + shared + keyword)  # type: ignore[attr-defined]
    return init


@dataclass(frozen=True)
class VLMClientConfig:
    """The settings every VLM client shares, validated once here.

    Attributes:
        model: the model name the server knows.
        base_url: an http(s) server (an OpenAI-compatible one, a proxy), or None for the
            vendor's own API.
        timeout_s: seconds one request may take; max_retries (0..10) more tries after a
            timeout or a retryable error, waiting backoff_s, doubled each time, at most
            max_backoff_s.
        temperature: sampling temperature in [0, 2]; max_output_tokens: a positive cap or None.
        json_mode: ask for JSON output; None: only on the vendor's own API.
    """

    model: str
    base_url: str | None = None
    timeout_s: float = 60.0
    max_retries: int = 3
    backoff_s: float = 1.0
    max_backoff_s: float = 30.0
    temperature: float = 0.0
    max_output_tokens: int | None = 4096
    json_mode: bool | None = None

    def __post_init__(self) -> None:
        model, base_url = self.model, self.base_url
        if not isinstance(model, str) or not model.strip():
            raise InputError(f"model must be a non-empty name, got {model!r}")
        if base_url is not None and (not isinstance(base_url, str) or not base_url.startswith(("http://", "https://"))):
            raise InputError(f"base_url must be an http:// or https:// URL, got {base_url!r}")
        retries, tokens = self.max_retries, self.max_output_tokens
        if isinstance(retries, bool) or not isinstance(retries, int) or not 0 <= retries <= MAX_RETRIES_LIMIT:
            raise InputError(f"max_retries must be an integer in 0..{MAX_RETRIES_LIMIT}, got {retries!r}")
        temperature = float(self.temperature)
        if not 0.0 <= temperature <= 2.0:
            raise InputError(f"temperature must be in [0, 2], got {self.temperature!r}")
        if tokens is not None and (isinstance(tokens, bool) or not isinstance(tokens, int) or tokens < 1):
            raise InputError(f"max_output_tokens must be a positive integer or None, got {tokens!r}")
        normal = {
            "model": model.strip(),
            "base_url": base_url.rstrip("/") if base_url else None,
            "timeout_s": _seconds(self.timeout_s, "timeout_s", zero=False),
            "backoff_s": _seconds(self.backoff_s, "backoff_s", zero=True),
            "max_backoff_s": _seconds(self.max_backoff_s, "max_backoff_s", zero=True),
            "temperature": temperature,
            "json_mode": None if self.json_mode is None else bool(self.json_mode),
        }
        for name, value in normal.items():
            object.__setattr__(self, name, value)


class VLMClient:
    """Base class of the VLM clients (see the module docstring for retries and transcript).

    Subclasses set ``backend`` and ``default_endpoint`` and implement ``_send`` and
    ``_classify``; ``_api_key`` and ``_http_failure`` are their shared key handling and
    HTTP-error reading. A role (critic, guide) sets ``role`` and the two error types.
    """

    backend = "remote"
    default_endpoint = ""
    official_hosts: tuple[str, ...] = ()
    role = "VLM"
    unavailable_error: ClassVar[type[VLMUnavailableError]] = VLMUnavailableError
    response_error: ClassVar[type[VLMResponseError]] = VLMResponseError

    def __init__(
        self,
        model: str,
        base_url: str | None = None,
        *,
        timeout_s: float = 60.0,
        max_retries: int = 3,
        backoff_s: float = 1.0,
        max_backoff_s: float = 30.0,
        temperature: float = 0.0,
        max_output_tokens: int | None = 4096,
        json_mode: bool | None = None,
    ) -> None:
        settings = VLMClientConfig(
            model,
            base_url,
            timeout_s=timeout_s,
            max_retries=max_retries,
            backoff_s=backoff_s,
            max_backoff_s=max_backoff_s,
            temperature=temperature,
            max_output_tokens=max_output_tokens,
            json_mode=json_mode,
        )
        self.model, self.base_url = settings.model, settings.base_url
        self.timeout_s, self.max_retries = settings.timeout_s, settings.max_retries
        self.backoff_s, self.max_backoff_s = settings.backoff_s, settings.max_backoff_s
        self.temperature, self.max_output_tokens = settings.temperature, settings.max_output_tokens
        # JSON mode by default only on the official endpoint: some compatible servers reject it.
        self.json_mode = self.official if settings.json_mode is None else settings.json_mode
        self.name = f"{self.backend}:{self.model}"
        self.key_source = "none"
        self.transcript: list[dict[str, Any]] = []
        self._sleep: Callable[[float], None] = time.sleep  # tests swap it to record the backoff

    # ------------------------------------------------------------------ config

    @property
    def endpoint(self) -> str:
        """The server this client talks to (its base URL, or the official one)."""
        return self.base_url or self.default_endpoint

    @property
    def official(self) -> bool:
        """True for the vendor's own API (no base URL, or one on the vendor's host)."""
        return self.base_url is None or urlsplit(self.base_url).hostname in self.official_hosts

    @property
    def config(self) -> dict[str, Any]:
        """The constructor arguments, JSON-serialisable, without the key (for the run report)."""
        return {
            "backend": self.backend,
            "model": self.model,
            "base_url": self.base_url,
            "timeout_s": self.timeout_s,
            "max_retries": self.max_retries,
            "backoff_s": self.backoff_s,
            "max_backoff_s": self.max_backoff_s,
            "temperature": self.temperature,
            "max_output_tokens": self.max_output_tokens,
            "json_mode": self.json_mode,
        }

    def _api_key(self, api_key: str | None, variables: tuple[str, ...], missing: str) -> str:
        """The key to send: ``api_key``, else the first of ``variables`` set, else (for a
        ``base_url`` server) the placeholder; sets ``key_source`` to say which.

        Raises:
            BackendUnavailableError: no key for the official endpoint (``missing`` says how to set one).
        """
        key = api_key or next((os.environ[v] for v in variables if os.environ.get(v)), None)
        if not key:
            if self.official:
                raise BackendUnavailableError(f"the {self.name} {self.role} needs {missing}")
            key = PLACEHOLDER_KEY
        if api_key:
            self.key_source = "argument"
        else:
            self.key_source = next((v for v in variables if os.environ.get(v)), "placeholder")
        return key

    def _http_failure(self, status: int, message: str, headers: Any, *, key_problem: bool, key_hint: str) -> Failure:
        """``status_failure`` with a hint: ``key_hint`` for a key problem, the model's name for a 404."""
        hint = key_hint if key_problem else ""
        if status == 404:
            hint = f"is the model {self.model!r} served at {self.endpoint}?"
        return status_failure(status, message, headers, hint)

    # ------------------------------------------------------------------ backend hooks

    def _send(self, prompt: VLMPrompt) -> str | None:
        """One SDK call; the answer's text (None when the model gave no text)."""
        raise NotImplementedError

    def _classify(self, exc: BaseException) -> Failure | None:
        """A ``Failure`` for a server/transport exception from ``_send``, None to let it propagate."""
        return transport_failure(exc, self.timeout_s)

    # ------------------------------------------------------------------ the loop

    def ask(self, prompt: VLMPrompt, parse: Callable[[str | None], T]) -> T:
        """Send ``prompt`` (retrying server failures), record each attempt, parse the answer.

        Raises:
            ``unavailable_error``: every attempt failed, or one failed in a way retrying cannot fix.
            ``response_error``: the answer has no usable text, or ``parse`` raised a ``VLMResponseError``.
        """
        attempts = 1 + self.max_retries
        for attempt in range(1, attempts + 1):
            started = time.monotonic()
            try:
                text = self._send(prompt)
            except VLMResponseError as exc:  # an answer without usable text (refusal, blocked...)
                self._record(prompt, attempt, started, error=str(exc))
                raise
            except Exception as exc:
                failure = self._classify(exc)
                if failure is None:
                    raise
                self._record(prompt, attempt, started, error=failure.reason)
                if not failure.retryable or attempt == attempts:
                    raise self.unavailable_error(
                        f"the {self.name} {self.role} at {self.endpoint} failed after {attempt} "
                        f"attempt{'s' if attempt > 1 else ''} ({prompt.step}): {failure.reason}"
                    ) from exc
                self._sleep(self._delay(attempt, failure))
                continue
            entry = self._record(prompt, attempt, started, response=text)
            try:
                return parse(text)
            except VLMResponseError as exc:
                entry["error"] = str(exc)
                raise self.response_error(f"{self.name} ({prompt.step}): {exc}") from exc
        raise AssertionError("unreachable")  # pragma: no cover  (the loop returns or raises)

    def _delay(self, attempt: int, failure: Failure) -> float:
        """Seconds to wait after failed attempt ``attempt`` (1-based)."""
        delay = self.backoff_s * (2.0 ** (attempt - 1))
        if failure.retry_after is not None:
            delay = max(delay, failure.retry_after)
        return min(delay, self.max_backoff_s)

    def _record(
        self, prompt: VLMPrompt, attempt: int, started: float, *, response: Any = None, error: str | None = None
    ) -> dict[str, Any]:
        exchange = Exchange(
            step=prompt.step,
            request={
                "backend": self.backend,
                "model": self.model,
                "endpoint": self.endpoint,
                "attempt": attempt,
                "system": prompt.system,
                "text": prompt.text,
                "image": image_digest(prompt.image_png),
                "temperature": self.temperature,
                "max_output_tokens": self.max_output_tokens,
                "json_mode": bool(self.json_mode and prompt.expects_json),
            },
            response=response,
            seconds=round(time.monotonic() - started, 4),
            error=error,
        )
        entry = dataclasses.asdict(exchange)
        self.transcript.append(entry)
        return entry


def _seconds(value: float, what: str, *, zero: bool) -> float:
    """``value`` as a finite number of seconds, above 0 (or at least 0 when ``zero``)."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not (math.isfinite(number) and (number >= 0 if zero else number > 0)):
        wanted = "a number of seconds >= 0" if zero else "a positive number of seconds"
        raise InputError(f"{what} must be {wanted}, got {value!r}")
    return number

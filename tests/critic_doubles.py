"""Test doubles for the VLM clients (the critics, the vlm guide): a scripted HTTP server on
127.0.0.1, and wire answers.

``ScriptedServer`` is a ``ThreadingHTTPServer`` on an ephemeral port of 127.0.0.1 that
answers each POST with the next scripted reply queued for its path, a
``(status, body, delay)`` triple (plus headers), and records every request it received
(method, path, headers, raw body, parsed JSON). A path without a scripted reply gets
HTTP 404 with a message that says so, which the critics do not retry, so a test that
scripts too few replies fails clearly. Replies are delayed with an event wait, so
stopping the server cuts any sleep short; the server also stops by itself after
``lifetime_s`` seconds in case a test never closes it.

The answers are shaped like the documented responses of the OpenAI chat-completions
API and the Gemini ``generateContent`` API; they are written here, not recorded from
the real services.
"""

from __future__ import annotations

import json
import threading
from collections import deque
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler
from typing import Any, Self

from local_server import LocalServer


@dataclass
class Reply:
    """One scripted answer: HTTP status, body (dict -> JSON, str/bytes as is), delay in seconds."""

    status: int = 200
    body: Any = None
    delay: float = 0.0
    headers: dict[str, str] = field(default_factory=dict)


@dataclass
class Received:
    """One request the server received."""

    method: str
    path: str
    headers: dict[str, str]
    body: bytes

    @property
    def json(self) -> Any:
        return json.loads(self.body.decode("utf-8"))


class ScriptedServer:
    """A local HTTP server with per-path queues of scripted replies (use it as a context manager)."""

    def __init__(self, lifetime_s: float = 60.0) -> None:
        self.replies: dict[str, deque[Reply]] = {}
        self.received: list[Received] = []
        self._lock = threading.Lock()
        self._stopping = threading.Event()
        self._server = LocalServer(self._handler_class(), lifetime_s, on_stop=self._stopping.set)

    # ------------------------------------------------------------------ lifecycle

    def __enter__(self) -> Self:
        self._server.start()
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.stop()

    def stop(self) -> None:
        self._server.stop()

    @property
    def url(self) -> str:
        return self._server.url

    # ------------------------------------------------------------------ scripting

    def script(self, path: str, *replies: Reply) -> None:
        """Queue ``replies`` for POSTs to ``path`` (answered in order)."""
        with self._lock:
            self.replies.setdefault(path, deque()).extend(replies)

    def requests_to(self, path: str) -> list[Received]:
        return [r for r in self.received if r.path == path]

    def _next_reply(self, path: str) -> Reply:
        with self._lock:
            queue = self.replies.get(path)
            if queue:
                return queue.popleft()
        return Reply(404, {"error": {"message": f"test double: no scripted reply for POST {path}"}})

    def _handler_class(self) -> type[BaseHTTPRequestHandler]:
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, format: str, *args: Any) -> None:
                pass

            def do_POST(self) -> None:
                length = int(self.headers.get("Content-Length") or 0)
                body = self.rfile.read(length) if length else b""
                path = self.path.split("?", 1)[0]
                with server._lock:
                    server.received.append(
                        Received("POST", path, {k.lower(): v for k, v in self.headers.items()}, body)
                    )
                reply = server._next_reply(path)
                if reply.delay and server._stopping.wait(reply.delay):
                    return  # the server is stopping: drop the request
                if isinstance(reply.body, (bytes, bytearray)):
                    payload, kind = bytes(reply.body), "application/octet-stream"
                elif isinstance(reply.body, str):
                    payload, kind = reply.body.encode("utf-8"), "text/plain; charset=utf-8"
                else:
                    payload, kind = json.dumps(reply.body).encode("utf-8"), "application/json"
                try:
                    self.send_response(reply.status)
                    self.send_header("Content-Type", reply.headers.get("Content-Type", kind))
                    self.send_header("Content-Length", str(len(payload)))
                    for name, value in reply.headers.items():
                        if name.lower() != "content-type":
                            self.send_header(name, value)
                    self.end_headers()
                    self.wfile.write(payload)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (a timeout test)

        return Handler


# ---------------------------------------------------------------------- wire answers


def fast_critic(cls: type, model: str, base_url: str, **options: Any) -> Any:
    """``cls(model, base_url=base_url, ...)`` with a 2 s timeout and two quick retries
    (``options`` override them); its backoff waits are recorded (``record_sleeps``)."""
    options = {"timeout_s": 2.0, "max_retries": 2, "backoff_s": 0.01, **options}
    return record_sleeps(cls(model, base_url=base_url, **options))


def record_sleeps(client: Any) -> Any:
    """``client`` (any ``autosketch.vlm`` client: a critic, the vlm guide's) with the backoff
    waits it asks for recorded in ``client.sleeps``, each slept for at most 0.05 s."""
    client.sleeps = []
    real_sleep = client._sleep

    def record(seconds: float) -> None:
        client.sleeps.append(seconds)
        real_sleep(min(seconds, 0.05))

    client._sleep = record
    return client


def openai_answer(text: str | None, model: str = "gpt-4o") -> dict[str, Any]:
    """A chat-completions response whose first choice says ``text``."""
    return {
        "id": "chatcmpl-test-double",
        "object": "chat.completion",
        "created": 1_700_000_000,
        "model": model,
        "choices": [
            {
                "index": 0,
                "message": {"role": "assistant", "content": text, "refusal": None},
                "logprobs": None,
                "finish_reason": "stop",
            }
        ],
        "usage": {"prompt_tokens": 1200, "completion_tokens": 80, "total_tokens": 1280},
    }


def openai_error(status: int, message: str, kind: str = "server_error") -> dict[str, Any]:
    """An OpenAI-style error body."""
    return {"error": {"message": message, "type": kind, "param": None, "code": None}}


def gemini_answer(text: str, model: str = "gemini-2.0-flash") -> dict[str, Any]:
    """A generateContent response whose first candidate says ``text``."""
    return {
        "candidates": [{"content": {"parts": [{"text": text}], "role": "model"}, "finishReason": "STOP", "index": 0}],
        "usageMetadata": {"promptTokenCount": 1200, "candidatesTokenCount": 80, "totalTokenCount": 1280},
        "modelVersion": model,
    }


def gemini_blocked() -> dict[str, Any]:
    """A generateContent response for a blocked prompt (no candidates)."""
    return {"promptFeedback": {"blockReason": "SAFETY"}, "usageMetadata": {"promptTokenCount": 1200}}


def gemini_error(status: int, message: str, state: str) -> dict[str, Any]:
    """A Google-API-style error body."""
    return {"error": {"code": status, "message": message, "status": state}}


# ---------------------------------------------------------------------- sample requests

SKELETON = '''\
def adjust_sketch(sketch):
    """Adjust the new strokes (sketch.new_strokes()) to the input's style."""
    # --- your code here ---
    return sketch
'''


def sample_png() -> bytes:
    """A small real PNG (a blue and a black line on white)."""
    import io

    from PIL import Image, ImageDraw

    image = Image.new("RGB", (32, 32), "white")
    draw = ImageDraw.Draw(image)
    draw.line((2, 2, 20, 20), fill=(0, 0, 255), width=1)
    draw.line((22, 4, 30, 28), fill=(0, 0, 0), width=3)
    buffer = io.BytesIO()
    image.save(buffer, "PNG")
    return buffer.getvalue()


def sample_sketch(n_input: int = 2, n_new: int = 2):
    """A sketch with thin black input strokes and thick grey-ish new ones."""
    import numpy as np

    from autosketch.sketch import Sketch, Stroke, ViewBox

    strokes = []
    for i in range(n_input):
        points = np.array([[10.0, 10.0 + 5 * i], [60.0, 12.0 + 5 * i], [90.0, 40.0]])
        strokes.append(Stroke.from_polyline(points, width=1.5))
    for i in range(n_new):
        strokes.append(
            Stroke.from_polyline(
                np.array([[20.0 + 3 * i, 70.0], [50.0, 90.123456 + i]]), width=4.0, opacity=0.4, origin="generated"
            )
        )
    return Sketch(ViewBox(0, 0, 100, 100), tuple(strokes))


def style_request(prompt: str = "a house and a tree"):
    from autosketch.critic.base import StyleRequest

    return StyleRequest(sketch=sample_sketch(n_new=0), render_png=sample_png(), prompt=prompt)


def critique_request(prompt: str = "a house and a tree, thin black lines", **changes: Any):
    from autosketch.critic.base import CritiqueRequest
    from autosketch.critic.svgcompact import compact_svg

    sketch = sample_sketch()
    fields = {
        "sketch": sketch,
        "render_png": sample_png(),
        "svg": compact_svg(sketch),
        "prompt": prompt,
        "skeleton": SKELETON,
    }
    fields.update(changes)
    return CritiqueRequest(**fields)


DIFFERENCES_ANSWER = """Here is what I found:
```json
{"differences": [
  {"property": "thickness", "description": "New strokes are about 2.7x thicker.",
   "input_value": 1.5, "new_value": 4.0, "severity": 0.9},
  {"property": "opacity", "description": "New strokes are faint.",
   "input_value": 1, "new_value": 0.4, "severity": 3}
]}
```
Hope this helps."""

CODE_ANSWER = """Sure:
```python
def adjust_sketch(sketch):
    for stroke in sketch.new_strokes():
        stroke.set_width(1.5)
        stroke.set_opacity(1.0)
    return sketch
```
This makes the new strokes thin and solid."""


def hostile_code_answer(marker_path: str) -> str:
    """An answer whose code would write a file and run a shell if anyone executed it."""
    return (
        "```python\n"
        "import os, subprocess\n"
        "def adjust_sketch(sketch):\n"
        f"    open({marker_path!r}, 'w').write('pwned')\n"
        "    subprocess.run(['sh', '-c', 'echo pwned'])\n"
        "    os.system('echo pwned')\n"
        "    return sketch\n"
        "```\n"
    )

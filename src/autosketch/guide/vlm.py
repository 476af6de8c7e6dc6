"""The vlm guide: a vision-language model sees the drawing and draws the new parts' strokes.

1. The partial sketch is rendered over a grid labelled in the SVG's user units
   (``vlm_picture``) and sent with the prompt, the canvas box and the plan's lines
   (``vlm_prompt.draw_prompt``); the answer is ``{"strokes": [...]}`` in those units
   (``vlm_answer``). An answer that cannot be used is asked for once more
   (``ANSWER_RETRIES``), told what was wrong.
2. ``rounds`` self-check rounds (default 1): the model sees its strokes drawn in red over
   the sketch and answers them corrected or unchanged; a round whose answer cannot be
   used keeps the strokes before it.
3. The strokes are drawn at the user's line width on white: the guide holds the new
   strokes alone, no copy of the input (stage 1 then has no input line to trace again).

When the server keeps failing, or no answer can be used, the offline guide (the auto
guide's doodle or clip-art choice) draws instead; the report's ``guide.fallback`` and
``why`` say so. The report keeps the model's strokes and every exchange (``exchanges``).
The client is the critics' (``autosketch.vlm``): one transport, key lookup, retry loop.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from autosketch.errors import InputError, NothingToDrawError, VLMResponseError, VLMUnavailableError
from autosketch.guide.base import GuideRequest, GuideResult
from autosketch.guide.plan import plan_lines
from autosketch.guide.vlm_answer import Answer, parse_strokes
from autosketch.guide.vlm_picture import grid_step, gridded_png, strokes_sketch
from autosketch.guide.vlm_prompt import check_prompt, draw_prompt, with_notes
from autosketch.raster.canvas import CanvasTransform
from autosketch.raster.preview import render_sketch
from autosketch.sketch import Sketch, ViewBox
from autosketch.vlm.client import VLMClient
from autosketch.vlm.gemini_client import GeminiClient
from autosketch.vlm.openai_client import OpenAIClient
from autosketch.vlm.prompt import VLMPrompt
from autosketch.vlm.spec import parse_spec

# One more ask after an answer that cannot be used (told what was wrong with it).
ANSWER_RETRIES = 1
# Line width (a fraction of the canvas diagonal) when the request gives none.
DEFAULT_WIDTH_FRACTION = 0.004


class OpenAIGuideClient(OpenAIClient):
    """The OpenAI client in the guide's role (its messages say "guide")."""

    role = "guide"


class GeminiGuideClient(GeminiClient):
    """The Gemini client in the guide's role."""

    role = "guide"


CLIENTS: dict[str, type[VLMClient]] = {"openai": OpenAIGuideClient, "gemini": GeminiGuideClient}


def make_client(spec: str, base_url: str | None = None, **options: Any) -> VLMClient:
    """The guide's client for ``spec`` ("openai:MODEL" or "gemini:MODEL") and its options.

    Raises:
        InputError: a bad name or option value. BackendUnavailableError: no SDK, or no key for
            the vendor's own API.
    """
    kind, model = parse_spec(spec, "vlm")
    return CLIENTS[kind](model, base_url, **options)


class VLMGuide:
    """Draws the guide with a VLM (module docstring); ``offline`` draws when it cannot."""

    name = "vlm"

    def __init__(self, settings: Any, offline: Callable[[GuideRequest], GuideResult]) -> None:
        self.settings = settings
        self.offline = offline
        self.client = make_client(
            settings.vlm,
            settings.vlm_base_url,
            timeout_s=settings.vlm_timeout_s,
            max_retries=settings.vlm_max_retries,
        )

    @property
    def config(self) -> dict[str, Any]:
        """The options and the client's settings, for the run report (no key)."""
        return {**self.settings.as_dict(), "client": self.client.config}

    def generate(self, request: GuideRequest) -> GuideResult:
        """The guide of the VLM's strokes, or the offline guide's when none can be used; the
        request's exchanges are in its details and not kept on the client (the next starts clean)."""
        first = len(self.client.transcript)
        try:
            return self._generate(request, first)
        finally:
            del self.client.transcript[first:]

    def _generate(self, request: GuideRequest, first: int) -> GuideResult:
        if request.sketch is None:
            raise InputError("the vlm guide needs the request's sketch (GuideRequest.sketch)")
        started = time.perf_counter()
        sketch = request.sketch
        canvas = CanvasTransform.fit(sketch.viewbox, max(request.size))
        width = _user_width(request, sketch, canvas)
        try:
            answer, rounds = self._strokes(request, sketch, canvas, width)
        except (VLMUnavailableError, VLMResponseError) as exc:
            return self._fallback(request, str(exc), first)
        drawn = render_sketch(strokes_sketch(sketch, answer.strokes, width), max(request.size))
        height, cols = request.size
        details = {
            "backend": "vlm",
            "vlm": self.client.name,
            "endpoint": self.client.endpoint,
            "strokes": answer.as_lists(),
            "clamped_points": answer.clamped_points,
            "dropped_strokes": answer.dropped,
            "rounds": rounds,
            "line_width_px": round(width * canvas.scale, 3),
            "exchanges": self.client.transcript[first:],
            "seconds": round(time.perf_counter() - started, 3),
        }
        return GuideResult(drawn[:height, :cols].astype(np.float32), details, request.plan)

    def _strokes(
        self, request: GuideRequest, sketch: Sketch, canvas: CanvasTransform, width: float
    ) -> tuple[Answer, list[dict[str, Any]]]:
        """The strokes after the first answer and the self-check rounds, and what each round did.

        Raises:
            VLMUnavailableError: the server failed on the first request.
            VLMResponseError: no usable first answer after ``ANSWER_RETRIES`` more asks.
        """
        size, box = self.settings.vlm_image_size, sketch.viewbox
        step = grid_step(max(box.width, box.height))
        plan = plan_lines(request.plan.as_dict(canvas.to_user)) if request.plan is not None else []
        answer, asks = self._first_answer(draw_prompt(gridded_png(sketch, size), request.prompt, box, step, plan), box)
        rounds: list[dict[str, Any]] = [{"step": "draw", "strokes": len(answer.strokes), "asks": asks}]
        for number in range(1, self.settings.vlm_rounds + 1):
            shown = gridded_png(sketch, size, answer.strokes, width)
            prompt = check_prompt(shown, request.prompt, box, step, answer.as_lists(), plan, number)
            try:
                checked = self.client.ask(prompt, lambda t: parse_strokes(t, box))
            except (VLMUnavailableError, VLMResponseError) as exc:
                rounds.append({"step": "check", "round": number, "kept_previous": str(exc)})
                break
            changed = checked.as_lists() != answer.as_lists()
            rounds.append({"step": "check", "round": number, "strokes": len(checked.strokes), "changed": changed})
            answer = checked
        return answer, rounds

    def _first_answer(self, prompt: VLMPrompt, box: ViewBox) -> tuple[Answer, int]:
        """The first usable answer to ``prompt`` and how many asks it took; each ask after
        the first is told what was wrong with the answers before (at most ``ANSWER_RETRIES``)."""
        notes: list[str] = []
        while True:
            asked = prompt if not notes else dataclasses.replace(prompt, text=with_notes(prompt.text, notes))
            try:
                return self.client.ask(asked, lambda t: parse_strokes(t, box)), len(notes) + 1
            except VLMResponseError as exc:
                notes.append(str(exc))
                if len(notes) > ANSWER_RETRIES:
                    raise

    def _fallback(self, request: GuideRequest, reason: str, first: int) -> GuideResult:
        """The offline guide's result, its report saying why the VLM's was not used.

        Raises:
            NothingToDrawError: the offline guide cannot draw the prompt either (both reasons given).
        """
        try:
            result = self.offline(request)
        except NothingToDrawError as exc:
            raise NothingToDrawError(
                f"the vlm guide ({self.client.name}) gave no usable strokes ({reason}); {exc}"
            ) from exc
        note = f"the vlm guide ({self.client.name}) gave no usable strokes, so the offline guide drew: {reason}"
        short = f"{self.client.name} gave no usable strokes"
        why = f"{short}; {result.details['why']}" if result.details.get("why") else short
        details = {**result.details, "why": why, "fallback": note, "vlm": self.client.name,
                   "exchanges": self.client.transcript[first:]}  # fmt: skip
        return GuideResult(result.image, details, result.plan)


def _user_width(request: GuideRequest, sketch: Sketch, canvas: CanvasTransform) -> float:
    """The new strokes' width in user units: the request's line width, else a thin default."""
    if request.line_width_px is not None and request.line_width_px > 0:
        return float(request.line_width_px) / canvas.scale
    return DEFAULT_WIDTH_FRACTION * sketch.viewbox.diagonal

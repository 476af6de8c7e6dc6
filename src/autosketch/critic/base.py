"""The ``Critic`` protocol: whoever plays the paper's VLM.

A critic (1) describes the input sketch's style, to augment the prompt (stage 1a);
(2) lists the style differences between the input strokes and the new ones; and
(3) writes adjustment code, a completed ``adjust_sketch(sketch)`` function against the
stroke API in ``autosketch.adjust.api`` (stage 2). Every exchange with a model is kept
in ``transcript`` for the run report.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from autosketch.sketch import Sketch
from autosketch.vlm.prompt import Exchange

__all__ = ["Critic", "CritiqueRequest", "Difference", "Exchange", "StyleRequest"]


@dataclass(frozen=True)
class Difference:
    """One style difference between the input strokes and the new strokes.

    Attributes:
        property: what differs: "width", "opacity", "color", "length", "curvature",
            "wobble", "cornerness", "density", "stroke_count" or a free word from a VLM.
        description: one sentence a person can read ("new strokes are 2.1x thicker").
        input_value: the input strokes' value (number or short text), if known.
        new_value: the new strokes' value, if known.
        severity: 0 (negligible) .. 1 (glaring), if known.
    """

    property: str
    description: str
    input_value: float | str | None = None
    new_value: float | str | None = None
    severity: float | None = None

    def as_dict(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in ("property", "description", "input_value", "new_value", "severity")}


@dataclass(frozen=True, eq=False)
class StyleRequest:
    """What a critic sees to describe the input's style (stage 1a).

    Attributes:
        sketch: the partial sketch (its input strokes are the style to describe).
        render_png: PNG bytes of the partial sketch.
        prompt: the user's prompt.
    """

    sketch: Sketch
    render_png: bytes
    prompt: str


class CritiqueRequest:
    """What a critic sees in one stage-2 round.

    Attributes:
        sketch: the intermediate sketch (input strokes plus generated ones).
        render_png: PNG bytes, input strokes in blue and new strokes in black (the paper's).
        svg: the intermediate sketch as SVG text, compacted to fit a model's context.
        prompt: the augmented prompt.
        skeleton: the adjustment-code skeleton to complete.
        round: 1 for the first stage-2 round, 2 for the next...
        notes: what happened in earlier rounds (errors of earlier code...), for the model.

    ``render_png`` and ``svg`` may be given as functions of no arguments: they are then
    made on first read, once (a critic that only measures never pays for them).
    """

    __slots__ = ("sketch", "_render_png", "_svg", "prompt", "skeleton", "round", "notes")

    def __init__(
        self,
        sketch: Sketch,
        render_png: bytes | Callable[[], bytes],
        svg: str | Callable[[], str],
        prompt: str,
        skeleton: str,
        round: int = 1,
        notes: tuple[str, ...] = (),
    ) -> None:
        self.sketch = sketch
        self._render_png = render_png
        self._svg = svg
        self.prompt = prompt
        self.skeleton = skeleton
        self.round = round
        self.notes = notes

    @property
    def render_png(self) -> bytes:
        if callable(self._render_png):
            self._render_png = self._render_png()
        return self._render_png

    @property
    def svg(self) -> str:
        if callable(self._svg):
            self._svg = self._svg()
        return self._svg


@runtime_checkable
class Critic(Protocol):
    """Describes styles, finds differences and writes adjustment code."""

    name: str
    transcript: list[dict[str, Any]]

    def describe_style(self, request: StyleRequest) -> str:
        """A short text description of the input's style, appended to the prompt."""
        ...

    def find_differences(self, request: CritiqueRequest) -> list[Difference]:
        """The style differences between the input strokes and the new strokes."""
        ...

    def write_adjustment(self, request: CritiqueRequest, differences: list[Difference]) -> str:
        """Python source of a completed ``adjust_sketch(sketch)`` (the skeleton filled in)."""
        ...

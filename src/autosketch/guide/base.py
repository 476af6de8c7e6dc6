"""The ``Guide`` protocol: whatever produces stage 1's guidance image.

A guide sees the rendered partial sketch and the (augmented) prompt, and returns a
picture of the *whole* completed sketch, input content included: stage 1 fits
``render(input ∪ new strokes)`` to it. Stage 1 asks only for the guide's ink away from
the input's lines, so a guide may also return the new strokes alone (the vlm guide
does: a copy of the input drawn slightly off its lines would be traced again).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

from autosketch.errors import ShapeError

if TYPE_CHECKING:
    from autosketch.guide.plan import Plan
    from autosketch.sketch import Sketch


@dataclass(frozen=True, eq=False)
class GuideRequest:
    """What a guide is given.

    Attributes:
        prompt: the (augmented) prompt.
        input_render: (H, W, 3) float32 in [0, 1], the partial sketch on white.
        input_mask: (H, W) bool, True where the partial sketch has ink.
        seed: fixes every random choice the guide makes.
        region: (H, W) bool, where new content may go (None: anywhere). Stage 1 ignores
            the guide's content outside it; guides that lay objects out place them in it.
        plan: what to draw and where (``plan.make_plan``), None for no plan: a guide
            draws each item in its box and nothing else.
        sketch: the partial sketch in the SVG's user units (its strokes on the canvas),
            for guides that work in those units (the vlm guide); None when not known.
        line_width_px: the width new strokes will have (the input's median), None when
            not known (a guide then estimates it from ``input_mask``).
    """

    prompt: str
    input_render: np.ndarray
    input_mask: np.ndarray
    seed: int = 0
    region: np.ndarray | None = None
    plan: Plan | None = None
    sketch: Sketch | None = None
    line_width_px: float | None = None

    def __post_init__(self) -> None:
        h, w = self.input_mask.shape[:2]
        if (
            self.input_render.shape != (h, w, 3)
            or self.input_mask.shape != (h, w)
            or (self.region is not None and self.region.shape != (h, w))
        ):
            raise ShapeError(
                f"input_render must be (H, W, 3), input_mask and region (H, W); got "
                f"{self.input_render.shape}, {self.input_mask.shape} and "
                f"{None if self.region is None else self.region.shape}"
            )

    @property
    def size(self) -> tuple[int, int]:
        """(height, width) in pixels."""
        return self.input_mask.shape


@dataclass(frozen=True, eq=False)
class GuideResult:
    """What a guide returns.

    Attributes:
        image: (H, W, 3) float32 in [0, 1], the guidance image at the request's size.
        details: JSON-serialisable facts for the run report (backend, model ids, icons...).
        plan: the request's plan as the guide filled it (new objects laid out, things it
            could not draw dropped), None when the request had none.
    """

    image: np.ndarray
    details: dict[str, Any] = field(default_factory=dict)
    plan: Plan | None = None


@runtime_checkable
class Guide(Protocol):
    """Makes a guidance image. ``name`` is what ``guide_config(name)`` chooses."""

    name: str

    def generate(self, request: GuideRequest) -> GuideResult:
        """The guidance image for ``request`` (same height and width)."""
        ...

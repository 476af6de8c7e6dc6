"""A job's request: its fields, the checks run before it is queued, and the config it runs with.

The same gate as the CLI: the SVG goes through ``read_svg`` (always as document bytes,
never a path) and ``pipeline.check_inputs`` (no model is built for it); a region is a box of four numbers
(never a mask path, which would name a file on the server). A drawing that draws nothing
is a blank canvas, as for the CLI. Text fields must be text UTF-8 can hold (no lone
surrogate such as ``"\ud800"``, which JSON can spell but no document or report can carry).
"""

from __future__ import annotations

from typing import Annotated

from pydantic import AfterValidator, BaseModel, Field

from autosketch.errors import InputError
from autosketch.limits import MAX_SEED
from autosketch.pipeline import CompletionConfig, check_inputs, completion_config
from autosketch.region import Region
from autosketch.sketch import Sketch
from autosketch.svg import read_svg
from autosketch.web.settings import MAX_JOB_ITERATIONS, MAX_JOB_STROKES, PREVIEW_EVERY


def utf8_text(text: str) -> str:
    """``text`` if UTF-8 can encode it.

    Raises:
        ValueError: it holds a lone surrogate (named by its position).
    """
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:
        code = ord(text[exc.start])
        raise ValueError(f"character {exc.start} is a lone surrogate (U+{code:04X}); send UTF-8 text") from None
    return text


Text = Annotated[str, AfterValidator(utf8_text)]


class JobRequest(BaseModel):
    """``POST /api/jobs``: the drawing, the prompt and the knobs of one completion."""

    svg: Text = Field(description="The drawing as SVG text (the page's own strokes and any accepted groups).")
    prompt: Text = Field(description="What the completed sketch should show.")
    seed: int = Field(0, ge=0, le=MAX_SEED, description="Fixes every random choice; 'Try another' takes the next.")
    iterations: int | None = Field(None, description=f"Stage-1 steps, 1..{MAX_JOB_ITERATIONS} (default: the preset's).")
    strokes: int | None = Field(None, description=f"Strokes to optimise, 1..{MAX_JOB_STROKES} (default: the preset's).")
    region: tuple[float, float, float, float] | None = Field(
        None, description="Where the new strokes go: x0, y0, x1, y1 in the SVG's user units."
    )


def job_config(preset_name: str, request: JobRequest) -> CompletionConfig:
    """The preset with the request's knobs, previews every ``PREVIEW_EVERY`` steps.

    Raises:
        InputError: iterations or strokes beyond what one job may ask for.
    """
    for name, value, high in (("iterations", request.iterations, MAX_JOB_ITERATIONS),
                              ("strokes", request.strokes, MAX_JOB_STROKES)):  # fmt: skip
        if value is not None and not 1 <= value <= high:
            raise InputError(f"{name} must be in [1, {high}] for a job of this server, got {value}")
    config = completion_config(preset_name, seed=request.seed, strokes=request.strokes, iterations=request.iterations)
    return config.with_overrides(preview_every=PREVIEW_EVERY)


def read_drawing(svg: str) -> Sketch:
    """The drawing's SVG text as a ``Sketch`` (read as a document, never as a path; one
    that draws nothing is a blank canvas)."""
    return read_svg(svg.encode("utf-8"), blank_ok=True)


def check_job(request: JobRequest, preset_name: str) -> None:
    """Refuse, before it is queued, a job the pipeline would refuse (no model is built).

    Raises:
        AutosketchError: the SVG, prompt, a knob or the region cannot be used (one line).
    """
    sketch = read_drawing(request.svg)
    check_inputs(sketch, request.prompt, job_config(preset_name, request).canvas_size)
    Region.parse(request.region)

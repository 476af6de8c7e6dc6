"""A job's request: its fields, the checks run before it is queued, and the config it runs with.

The same gate as the CLI: the SVG goes through ``read_svg`` (always as document bytes,
never a path) and ``pipeline.check_inputs`` (no model is built for it); a region is a box of four numbers
(never a mask path, which would name a file on the server). A drawing that draws nothing
is a blank canvas, as for the CLI. Text fields must be text UTF-8 can hold (no lone
surrogate such as ``"\ud800"``, which JSON can spell but no document or report can carry).
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, Field, create_model

from autosketch.errors import InputError
from autosketch.pipeline import CompletionConfig, check_inputs, completion_config
from autosketch.pipeline.options import KNOB, OPTIONS, Option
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


class _Drawing(BaseModel):
    svg: Text = Field(description="The drawing as SVG text (the page's own strokes and any accepted groups).")
    prompt: Text = Field(description="What the completed sketch should show.")


def _job_field(option: Option) -> tuple[Any, Any]:
    """A job option's pydantic type and field (None: not given, the server's default then)."""
    kind = option.json or option.type
    return (kind if option.default is not None else kind | None), Field(option.default, description=option.help)


# The options a job may set (``pipeline.options.OPTIONS`` marked ``job``); the server sets the rest.
JOB_OPTIONS = tuple(option for option in OPTIONS if option.job)
# The most a job may ask of the options that bound its cost.
JOB_BOUNDS = {"iterations": MAX_JOB_ITERATIONS, "strokes": MAX_JOB_STROKES}
# ``POST /api/jobs``: the drawing, the prompt and the job options (``job_config`` checks their ranges).
JobRequest: Any = create_model(  # type: ignore[call-overload]
    "JobRequest",
    __base__=_Drawing,
    __doc__="``POST /api/jobs``: the drawing, the prompt and the knobs of one completion.",
    **{option.name: _job_field(option) for option in JOB_OPTIONS},
)


def job_config(preset_name: str, request: Any) -> CompletionConfig:
    """The preset with the knobs of ``request`` (a ``JobRequest``), previews every ``PREVIEW_EVERY`` steps.

    Raises:
        InputError: iterations or strokes beyond what one job may ask for, or a bad knob.
    """
    for name, high in JOB_BOUNDS.items():
        value = getattr(request, name)
        if value is not None and not 1 <= value <= high:
            raise InputError(f"{name} must be in [1, {high}] for a job of this server, got {value}")
    knobs = {o.name: getattr(request, o.name) for o in JOB_OPTIONS if o.role == KNOB}
    config = completion_config(preset_name, **{name: value for name, value in knobs.items() if value is not None})
    return config.with_overrides(preview_every=PREVIEW_EVERY)


def read_drawing(svg: str) -> Sketch:
    """The drawing's SVG text as a ``Sketch`` (read as a document, never as a path; one
    that draws nothing is a blank canvas)."""
    return read_svg(svg.encode("utf-8"), blank_ok=True)


def check_job(request: Any, preset_name: str) -> None:
    """Refuse, before it is queued, a job the pipeline would refuse (no model is built).

    Raises:
        AutosketchError: the SVG, prompt, a knob or the region cannot be used (one line).
    """
    sketch = read_drawing(request.svg)
    check_inputs(sketch, request.prompt, job_config(preset_name, request).canvas_size)
    Region.parse(request.region)

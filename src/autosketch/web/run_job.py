"""One job in a worker process: the completion, its events as JSON-ready data, the result.

Events sent (kind, data): "style" (the critic's description of the drawing's style, as
soon as it is written), "progress" (stage, step, total, loss), "plan" (what the guide
will draw and each item's box in the SVG's user units, ``Plan.as_dict``), "preview" (stage, step and
the new strokes so far: stage 1's as they converge, then stage 2's at each round),
"animation" (the progress GIF's bytes: kept by the supervisor, not streamed), "done" (the
completed SVG and its new group) and "cancelled".
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from autosketch.pipeline import ProgressEvent, SketchPipeline
from autosketch.pipeline.options import RUN
from autosketch.progress import gif_bytes, gif_frame
from autosketch.sketch import Sketch, Stroke
from autosketch.svg import svg_text
from autosketch.svg.write import GROUP_OPEN
from autosketch.web.spec import JOB_OPTIONS, JobRequest, job_config, read_drawing

Send = Callable[[str, dict[str, Any]], None]
# Decimals of the coordinates sent to the page: a thousandth of a user unit.
PRECISION = 3


class JobStopped(Exception):
    """The supervisor asked the running job to stop (cancel or time limit)."""


def stroke_data(stroke: Stroke) -> dict[str, Any]:
    """A stroke as the page draws it: path data and attributes, in the SVG's user units."""
    r, g, b = (round(c * 255) for c in stroke.color)
    return {
        "d": stroke.to_d(PRECISION),
        "color": f"#{r:02x}{g:02x}{b:02x}",
        "width": round(stroke.width, PRECISION),
        "opacity": round(stroke.opacity, PRECISION),
    }


def new_strokes(sketch: Sketch) -> list[dict[str, Any]]:
    """The strokes of ``sketch`` not in its document yet (this job's), as ``stroke_data``."""
    return [stroke_data(s) for s in sketch.strokes if s.element_index is None]


def new_group(written: str) -> str:
    """The group the writer inserted last into ``written`` (it goes before the root closes)."""
    start = written.rfind(GROUP_OPEN)
    return written[start : written.index("</g>", start) + len("</g>")]


def run_job(
    spec: dict[str, Any], preset_name: str, pipeline: SketchPipeline, send: Send, stop: Callable[[], bool]
) -> None:
    """Complete the drawing of ``spec`` (a ``JobRequest``'s data) on the worker's ``pipeline``
    (its engine built once for every job), sending events as it goes.

    Raises:
        AutosketchError: the job cannot be done (its message is the job's error).
        JobStopped: ``stop()`` turned true at an event.
    """
    request = JobRequest.model_validate(spec)
    sketch = read_drawing(request.svg)
    frames = []

    def on_event(event: ProgressEvent) -> None:
        if stop():
            raise JobStopped
        if event.style_description is not None:
            send("style", {"description": event.style_description})
        send("progress", {"stage": event.stage, "step": event.step, "total": event.total, "loss": event.loss})
        if event.plan is not None:
            send("plan", event.plan)
        if event.preview is not None:
            strokes = new_strokes(event.preview)
            send("preview", {"stage": event.stage, "step": event.step, "total": event.total, "strokes": strokes})
            frames.append(gif_frame(event.preview))

    config = job_config(preset_name, request)
    run = {o.name: getattr(request, o.name) for o in JOB_OPTIONS if o.role == RUN}  # the region
    result = pipeline(sketch, request.prompt, on_event=on_event, config=config, **run)
    send("animation", {"gif": gif_bytes([*frames, gif_frame(result.sketch)])})
    written = svg_text(result.sketch)
    strokes = new_strokes(result.sketch)
    report = result.report
    send(
        "done",
        {
            "svg": written,
            "group": new_group(written) if strokes else "",
            "strokes": strokes,
            "seconds": report.timings_s["total"],
            "style_description": report.style_description,
            "report": report.as_dict(),
        },
    )

"""The FastAPI app: the drawing page, the job API (with SSE progress), import and render.

Every user mistake is answered with ``{"detail": "<one line>"}``: 400 for a request not
addressed to this server by one of its names or a bad ``Last-Event-ID``, 413 for a body over
``MAX_BODY_BYTES``, 422 for a request or drawing the pipeline refuses (the same reason
the CLI prints), 429 when the job queue or the drawing readers are full, 404 for an
unknown or expired job.
"""

from __future__ import annotations

import asyncio
import dataclasses
import json
from collections.abc import AsyncIterator, Iterator
from contextlib import asynccontextmanager, contextmanager
from importlib import resources
from typing import Any

from fastapi import FastAPI, HTTPException, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, Field

from autosketch import __version__
from autosketch.backends import backend_configs
from autosketch.errors import AutosketchError, one_line
from autosketch.pipeline import preset
from autosketch.raster.preview import encode_png, render_sketch
from autosketch.sketch import Sketch
from autosketch.svg import svg_text
from autosketch.svg.write import insertion_split
from autosketch.web.board import Job, JobBoard
from autosketch.web.body_limit import BodyLimit
from autosketch.web.gate import ReadGate
from autosketch.web.hosts import LOCAL_NAMES, HostCheck
from autosketch.web.pool import QueueFull, WorkerPool
from autosketch.web.settings import MAX_BODY_BYTES, ServerSettings
from autosketch.web.spec import JobRequest, Text, check_job, read_drawing

# How often an open event stream looks for new events: at most 25 ms added to each frame.
STREAM_POLL_S = 0.025
# Longer side (px) of a PNG download, most and default: 1024 px is a 12 MB float render.
MAX_PNG_SIZE = 1024
STATIC = resources.files("autosketch.web") / "static"


class Drawing(BaseModel):
    """An SVG document sent by the page."""

    svg: Text = Field(description="SVG text.")
    size: int = Field(MAX_PNG_SIZE, ge=16, le=MAX_PNG_SIZE, description="PNG longer side in px (render only).")


def create_app(settings: ServerSettings) -> FastAPI:
    """The app for ``settings``; its worker pool runs while the app does (lifespan).

    Raises:
        AutosketchError: an unknown preset or backend name (before anything starts).
    """
    preset(settings.preset)
    backend_configs(settings.guide, settings.critic, settings.loss, **settings.backend_options())  # names checked now
    board = JobBoard(settings.result_seconds, settings.kept_jobs)
    pool = WorkerPool(settings)
    # Reading a drawing is CPU and memory like a job: as many at once as workers, as many
    # waiting as the job queue.
    gate = ReadGate(settings.workers, settings.queue)

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        pool.start()
        yield
        pool.close()

    app = FastAPI(
        title="AutoSketch",
        version=__version__,
        description="Draw, complete, keep drawing: style-aware vector sketch completion.",
        lifespan=lifespan,
    )
    app.state.read_gate = gate
    app.add_middleware(BodyLimit, limit=MAX_BODY_BYTES)
    app.add_middleware(HostCheck, names=(settings.host, *LOCAL_NAMES, *settings.allowed_hosts))
    app.mount("/static", StaticFiles(directory=str(STATIC)), name="static")

    @app.exception_handler(RequestValidationError)
    async def one_line_validation(request: Request, exc: RequestValidationError) -> JSONResponse:
        if not exc.errors():
            return JSONResponse({"detail": "invalid request"}, 422)
        first = exc.errors()[0]
        where = ".".join(str(part) for part in first.get("loc", ()) if part != "body")
        # Our own validators' reasons as they are, without pydantic's "Value error, " before them.
        reason = str(first["ctx"]["error"]) if first.get("type") == "value_error" else first["msg"]
        return JSONResponse({"detail": one_line(f"{where}: {reason}" if where else reason)}, 422)

    @app.get("/", include_in_schema=False)
    def page() -> FileResponse:
        return FileResponse(str(STATIC / "index.html"))

    @app.get("/api/health")
    async def health() -> dict[str, Any]:
        """The server's state: workers ready and busy, jobs waiting, jobs held by status (answered on
        the event loop, never queued behind requests in the thread pool)."""
        return {"status": "ok", "version": __version__, "preset": settings.preset, **pool.health(),
                "jobs": board.counts()}  # fmt: skip

    @app.post("/api/jobs", status_code=201)
    def submit(request: JobRequest) -> dict[str, Any]:
        """Queue a completion of the drawing; its progress is at ``events``."""
        with reading():
            try:
                check_job(request, settings.preset)
            except AutosketchError as exc:
                raise HTTPException(422, one_line(exc)) from None
        job = Job(request.model_dump())
        try:
            pool.submit(job)
        except QueueFull as exc:
            raise HTTPException(429, str(exc)) from None
        board.add(job)
        return {"id": job.id, "status": job.status, "events": f"/api/jobs/{job.id}/events"}

    @contextmanager
    def reading() -> Iterator[None]:
        """Hold one of the gate's slots for the block, or answer 429."""
        try:
            with gate.enter():
                yield
        except QueueFull as exc:
            raise HTTPException(429, str(exc)) from None

    def find(job_id: str) -> Job:
        job = board.get(job_id)
        if job is None:
            kept = f"the latest {settings.kept_jobs} finished jobs are kept {settings.result_seconds:g} s"
            raise HTTPException(404, f"no job {job_id!r} ({kept})")
        return job

    @app.get("/api/jobs/{job_id}")
    def status(job_id: str) -> dict[str, Any]:
        """The job's status, last progress, and its result (SVG, new group, report) or error."""
        return find(job_id).summary()

    @app.delete("/api/jobs/{job_id}")
    def cancel(job_id: str) -> dict[str, Any]:
        """Cancel the job (a running one stops at its next progress event)."""
        job = find(job_id)
        pool.cancel(job)
        return {"id": job.id, "status": job.status}

    @app.get("/api/jobs/{job_id}/progress.gif", response_class=Response)
    def animation(job_id: str) -> Response:
        """The progress animation of a finished job: each preview frame, then the result (new strokes red)."""
        gif = find(job_id).animation
        if gif is None:
            raise HTTPException(404, f"job {job_id!r} has no progress animation (it is not done)")
        return Response(gif, media_type="image/gif")

    @app.get("/api/jobs/{job_id}/events")
    async def events(job_id: str, request: Request) -> StreamingResponse:
        """Server-Sent Events: queued, started, style, progress, preview, then done, error or cancelled."""
        job = find(job_id)
        start = _resume_at(request.headers.get("last-event-id", ""), len(job.events))
        return StreamingResponse(
            _stream(job, start, request), media_type="text/event-stream", headers={"Cache-Control": "no-cache"}
        )

    @app.post("/api/import")
    def import_svg(drawing: Drawing) -> dict[str, Any]:
        """An SVG file read through the same gate as the CLI: plain paths for the page to show,
        and (for a UTF-8 document) its text split where added strokes go, so that the page
        sends and saves the file's own text with its additions, as the CLI's writer does."""
        with reading():
            sketch = _read(drawing.svg)
        source = None
        if sketch.source is not None and sketch.source.encoding == "utf-8":  # what the page sends
            before, after = insertion_split(sketch.source.text)
            source = {"before": before, "after": after}
        plain = svg_text(dataclasses.replace(sketch, source=None))
        return {"svg": plain, "strokes": len(sketch.strokes), "source": source}

    @app.post("/api/render", response_class=Response)
    def render(drawing: Drawing) -> Response:
        """A PNG of the drawing, ``size`` px on its longer side."""
        with reading():
            png = encode_png(render_sketch(_read(drawing.svg), drawing.size))
        return Response(png, media_type="image/png")

    return app


def _read(svg: str) -> Sketch:
    """The page's SVG text as a ``Sketch``, or 422 with the reader's one-line reason."""
    try:
        return read_drawing(svg)
    except AutosketchError as exc:
        raise HTTPException(422, one_line(exc)) from None


def _resume_at(last_event_id: str, sent: int) -> int:
    """The index of the first event to stream to a client that saw up to ``last_event_id``
    (none: from the first), of a job that has ``sent`` events so far.

    Raises:
        HTTPException: 400, the id is not one of this stream's ids (a decimal index below ``sent``).
    """
    if not last_event_id:
        return 0
    digits = last_event_id.isascii() and last_event_id.isdigit()  # "²".isdigit() too, but int("²") fails
    if not digits or len(last_event_id) > len(str(sent)) or int(last_event_id) >= sent:
        message = f"Last-Event-ID must be the id of an event this stream sent, a number below {sent}"
        raise HTTPException(400, f"{message}; reconnect without it to start over")
    return int(last_event_id) + 1


async def _stream(job: Job, start: int, request: Request) -> AsyncIterator[str]:
    """The job's events from index ``start``; ends after its final event."""
    index = start
    while True:
        finished = job.finished  # read before the events: a final event is then in the list
        for kind, data in job.events[index:]:
            yield f"id: {index}\nevent: {kind}\ndata: {json.dumps(data)}\n\n"
            index += 1
        if finished and index >= len(job.events) or await request.is_disconnected():
            return
        await asyncio.sleep(STREAM_POLL_S)

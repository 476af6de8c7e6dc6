"""The FastAPI app: the drawing page, the job API (with SSE progress), import and render.

Every user mistake is answered with ``{"detail": "<one line>"}``: 413 for a body over
``MAX_BODY_BYTES``, 422 for a request or drawing the pipeline refuses (the same reason
the CLI prints), 429 when the queue is full, 404 for an unknown or expired job.
"""

from __future__ import annotations

import asyncio
import dataclasses
import json
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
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
from autosketch.web.pool import QueueFull, WorkerPool
from autosketch.web.settings import MAX_BODY_BYTES, ServerSettings
from autosketch.web.spec import JobRequest, check_job, read_drawing

# How often an open event stream looks for new events: at most 25 ms added to each frame.
STREAM_POLL_S = 0.025
# Longer side (px) of a PNG download, most and default: 1024 px is a 12 MB float render.
MAX_PNG_SIZE = 1024
STATIC = resources.files("autosketch.web") / "static"


class Drawing(BaseModel):
    """An SVG document sent by the page."""

    svg: str = Field(description="SVG text.")
    size: int = Field(MAX_PNG_SIZE, ge=16, le=MAX_PNG_SIZE, description="PNG longer side in px (render only).")


def create_app(settings: ServerSettings) -> FastAPI:
    """The app for ``settings``; its worker pool runs while the app does (lifespan).

    Raises:
        AutosketchError: an unknown preset or backend name (before anything starts).
    """
    preset(settings.preset)
    backends = backend_configs(settings.guide, settings.critic, settings.loss)
    board = JobBoard(settings.result_seconds)
    pool = WorkerPool(settings)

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
    app.add_middleware(BodyLimit, limit=MAX_BODY_BYTES)
    app.mount("/static", StaticFiles(directory=str(STATIC)), name="static")

    @app.exception_handler(RequestValidationError)
    async def one_line_validation(request: Request, exc: RequestValidationError) -> JSONResponse:
        first = exc.errors()[0] if exc.errors() else {"loc": (), "msg": "invalid request"}
        where = ".".join(str(part) for part in first.get("loc", ()) if part != "body")
        return JSONResponse({"detail": one_line(f"{where}: {first['msg']}" if where else first["msg"])}, 422)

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
        try:
            check_job(request, settings.preset, backends)
        except AutosketchError as exc:
            raise HTTPException(422, one_line(exc)) from None
        job = Job(request.model_dump())
        try:
            pool.submit(job)
        except QueueFull as exc:
            raise HTTPException(429, str(exc)) from None
        board.add(job)
        return {"id": job.id, "status": job.status, "events": f"/api/jobs/{job.id}/events"}

    def find(job_id: str) -> Job:
        job = board.get(job_id)
        if job is None:
            raise HTTPException(404, f"no job {job_id!r} (finished jobs are kept {settings.result_seconds:g} s)")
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
        last = request.headers.get("last-event-id", "")
        start = int(last) + 1 if last.isdigit() else 0
        return StreamingResponse(
            _stream(job, start, request), media_type="text/event-stream", headers={"Cache-Control": "no-cache"}
        )

    @app.post("/api/import")
    def import_svg(drawing: Drawing) -> dict[str, Any]:
        """An SVG file read through the same gate as the CLI: plain paths for the page to show,
        and (for a UTF-8 document) its text split where added strokes go, so that the page
        sends and saves the file's own text with its additions, as the CLI's writer does."""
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
        image = render_sketch(_read(drawing.svg), drawing.size)
        return Response(encode_png(image), media_type="image/png")

    return app


def _read(svg: str) -> Sketch:
    """The page's SVG text as a ``Sketch``, or 422 with the reader's one-line reason."""
    try:
        return read_drawing(svg)
    except AutosketchError as exc:
        raise HTTPException(422, one_line(exc)) from None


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

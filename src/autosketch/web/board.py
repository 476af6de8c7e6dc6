"""``Job`` and ``JobBoard``: each job's state and event log, and the expiry of finished ones.

Worker supervisor threads append events; request handlers read them. A job's events are
kept in order from "queued" to its one final event ("done", "error" or "cancelled"). A job
that ends lets go of what only its run needed: its request (the whole drawing) and the
strokes of its previews (its final event has the result's own); the board keeps a bounded
number of finished jobs for a bounded time.
"""

from __future__ import annotations

import threading
import time
import uuid
from dataclasses import dataclass, field
from typing import Any

# The states a job passes through; the last three are final.
QUEUED, RUNNING, DONE, FAILED, CANCELLED = "queued", "running", "done", "failed", "cancelled"
FINAL_EVENTS = {"done": DONE, "error": FAILED, "cancelled": CANCELLED}


@dataclass(eq=False)
class Job:
    """One completion request and everything it has reported so far.

    Attributes:
        spec: what the worker runs (SVG text, prompt, seed, knobs, region); emptied when
            the job ends.
        events: (kind, data) in order; ``data`` is JSON-ready.
        cancel_requested: set by DELETE; the supervisor stops the job.
    """

    spec: dict[str, Any]
    id: str = field(default_factory=lambda: uuid.uuid4().hex)
    status: str = QUEUED
    events: list[tuple[str, dict[str, Any]]] = field(default_factory=list)
    created: float = field(default_factory=time.monotonic)
    finished_at: float | None = None
    cancel_requested: bool = False
    animation: bytes | None = None  # the progress GIF, once the job has made it

    @property
    def finished(self) -> bool:
        return self.finished_at is not None

    def add(self, kind: str, data: dict[str, Any]) -> None:
        """Record an event; a final one ends the job (later events are dropped)."""
        if self.finished:
            return
        self.events.append((kind, data))
        if kind == "started":
            self.status = RUNNING
        elif kind in FINAL_EVENTS:
            self.status = FINAL_EVENTS[kind]
            self._let_go()
            self.finished_at = time.monotonic()

    def _let_go(self) -> None:
        """Drop what only the run needed: the request's drawing, and the previews' strokes
        (a stream replayed after the end still has every event, in order; "done" has the
        result's strokes)."""
        self.spec = {}
        self.events = [(k, {**d, "strokes": []} if k == "preview" else d) for k, d in self.events]

    def last(self, kind: str) -> dict[str, Any] | None:
        """The data of the latest event of ``kind`` (None if there is none)."""
        return next((data for k, data in reversed(self.events) if k == kind), None)

    def summary(self) -> dict[str, Any]:
        """What ``GET /api/jobs/{id}`` answers: status, last progress, result or error."""
        out: dict[str, Any] = {"id": self.id, "status": self.status, "events": len(self.events)}
        progress = self.last("progress")
        if progress is not None:
            out["progress"] = progress
        if self.status == DONE:
            out["result"] = self.last("done")
        elif self.status == FAILED:
            out["error"] = (self.last("error") or {}).get("message")
        return out


class JobBoard:
    """Jobs by id; a finished job is forgotten ``result_seconds`` after it ends, or sooner
    when more than ``kept`` jobs have finished (the oldest first)."""

    def __init__(self, result_seconds: float, kept: int) -> None:
        self.result_seconds = result_seconds
        self.kept = kept
        self._jobs: dict[str, Job] = {}
        self._lock = threading.Lock()

    def add(self, job: Job) -> None:
        with self._lock:
            self._expire()
            self._jobs[job.id] = job

    def get(self, job_id: str) -> Job | None:
        with self._lock:
            self._expire()
            return self._jobs.get(job_id)

    def counts(self) -> dict[str, int]:
        """Jobs held by status."""
        with self._lock:
            self._expire()
            out: dict[str, int] = {}
            for job in self._jobs.values():
                out[job.status] = out.get(job.status, 0) + 1
            return out

    def _expire(self) -> None:
        now = time.monotonic()
        finished = sorted((j.finished_at, key) for key, j in self._jobs.items() if j.finished_at is not None)
        excess = len(finished) - self.kept
        for rank, (ended, key) in enumerate(finished):
            if rank < excess or now - ended > self.result_seconds:
                del self._jobs[key]

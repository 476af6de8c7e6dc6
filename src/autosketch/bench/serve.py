"""``autosketch bench serve`` and ``serve-load``: the web app measured from outside, over HTTP.

Each starts ``autosketch serve`` as its own process on 127.0.0.1 (a free port), waits
until its workers are warm, measures, and stops it. Needs the ``web`` extra (httpx).
"""

from __future__ import annotations

import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from autosketch.errors import InputError
from autosketch.examples import example_path, example_prompt

# A warm-up of a new worker is ~5 s alone; on a busy 2-core machine several times that.
READY_SECONDS = 180.0
# A job of the bench, start to done, on a machine shared with other work.
JOB_SECONDS = 300.0
# How often the load bench asks /api/health and samples memory: often enough to catch a
# stall of a fraction of a second, rarely enough to be no load itself.
SAMPLE_S = 0.2


def wait_ready(url: str, workers: int, timeout: float = READY_SECONDS) -> None:
    """Return once ``url``'s ``/api/health`` reports ``workers`` ready workers.

    Raises:
        TimeoutError: not within ``timeout`` seconds.
    """
    import httpx

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if httpx.get(f"{url}/api/health", timeout=5).json()["ready"] >= workers:
                return
        except httpx.HTTPError:
            pass
        time.sleep(SAMPLE_S)
    raise TimeoutError(f"the server at {url} had no {workers} ready workers in {timeout:g} s")


@contextmanager
def served(*options: str, workers: int = 1) -> Iterator[tuple[str, int]]:
    """``autosketch serve`` on a free local port: yields (its URL, its process id)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    command = [sys.executable, "-m", "autosketch", "serve", "--port", str(port), "--workers", str(workers), *options]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    try:
        wait_ready(url, workers)
        yield url, process.pid
    finally:
        process.terminate()
        try:
            process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def timed_job(url: str, body: dict[str, Any]) -> dict[str, Any]:
    """Submit a job, read its event stream to the end: seconds to the first preview and to
    done, and the job's run report."""
    import httpx

    started = time.perf_counter()
    answer = httpx.post(f"{url}/api/jobs", json=body, timeout=30)
    if answer.status_code != 201:
        raise InputError(f"the server refused the job ({answer.status_code}): {answer.json()['detail']}")
    first, kind, report = None, "", None
    with httpx.stream("GET", f"{url}{answer.json()['events']}", timeout=JOB_SECONDS) as stream:
        for line in stream.iter_lines():
            if line.startswith("event: "):
                kind = line[len("event: ") :]
            if kind == "preview" and first is None:
                first = time.perf_counter() - started
            if kind in ("error", "cancelled"):
                raise InputError(f"the bench job did not finish: {kind} {line}")
            if kind == "done" and line.startswith("data: "):
                report = json.loads(line[len("data: ") :])["report"]
    done = time.perf_counter() - started
    return {"first_preview_s": first if first is not None else float("nan"), "done_s": done, "report": report}


def timed_cli(example: str, preset_name: str, threads: int, backend_args: tuple[str, ...] = ()) -> dict[str, float]:
    """``autosketch complete`` of the example on ``threads`` torch threads (OMP_NUM_THREADS):
    wall seconds, the pipeline's own (its report) and the threads it ran on."""
    with tempfile.TemporaryDirectory() as folder:
        out, report = Path(folder) / "out.svg", Path(folder) / "report.json"
        command = [sys.executable, "-m", "autosketch", "complete", str(example_path(example)), "-p",
                   example_prompt(example), "-o", str(out), "--report", str(report), "--preset", preset_name, "-q",
                   *backend_args]  # fmt: skip
        started = time.perf_counter()
        subprocess.run(
            command, check=True, stdout=subprocess.DEVNULL, env={**os.environ, "OMP_NUM_THREADS": str(threads)}
        )
        wall = time.perf_counter() - started
        facts = json.loads(report.read_text())
        return {"wall_s": wall, "pipeline_s": facts["timings_s"]["total"], "threads": facts["machine"]["threads"]}


def bench_serve(
    preset_name: str = "fast",
    *,
    example: str = "house",
    repeats: int = 3,
    threads: int = 1,
    backend_args: tuple[str, ...] = (),
) -> dict[str, Any]:
    """The example through the app and through the CLI, both on ``threads`` torch threads.

    The server starts without its warm-up, so its first job builds the engine (the
    backends named by ``backend_args``, ``complete``'s flags); ``repeats`` jobs after it
    run on that engine. ``app_*`` are medians of those later jobs; ``app_first_done_s`` is the
    first job's, and ``first_minus_later_s`` what the build and first calls cost it.
    The CLI runs (medians of ``repeats``) each build their own.
    """
    body = {"svg": example_path(example).read_text(), "prompt": example_prompt(example)}
    if repeats < 1:
        raise InputError(f"repeats must be at least 1, got {repeats}")
    with served("--preset", preset_name, "--threads", str(threads), "--no-warm-up", *backend_args) as (url, _):
        app = [timed_job(url, body) for _ in range(1 + repeats)]
    cli = [timed_cli(example, preset_name, threads, backend_args) for _ in range(repeats)]
    first, later = app[0], app[1:]
    median = {key: statistics.median(run[key] for run in later) for key in ("first_preview_s", "done_s")}
    cli_median = {key: statistics.median(run[key] for run in cli) for key in cli[0]}
    engines = [run["report"]["engine"] for run in app]
    return {
        "preset": preset_name,
        "example": example,
        "repeats": repeats,
        "threads": threads,
        "cli_threads": cli[0]["threads"],
        "app_first_done_s": round(first["done_s"], 2),
        "app_first_preview_s": round(median["first_preview_s"], 2),
        "app_done_s": round(median["done_s"], 2),
        "first_minus_later_s": round(first["done_s"] - median["done_s"], 2),
        "engine_build_s": engines[0]["build_s"],
        "engine_builds": [e["builds"] for e in engines],
        "engine_runs": [e["runs"] for e in engines],
        "cli_wall_s": round(cli_median["wall_s"], 2),
        "cli_pipeline_s": round(cli_median["pipeline_s"], 2),
        # The app's Complete-to-done against the CLI's pipeline time (its imports left out).
        "app_per_cli": round(median["done_s"] / cli_median["pipeline_s"], 2),
    }


def tree_rss_mb(root: int) -> float:
    """Resident memory of process ``root`` and all its descendants, in MB (Linux /proc)."""
    parents: dict[int, int] = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = Path(f"/proc/{entry}/stat").read_text()
            except OSError:
                continue
            parents[int(entry)] = int(stat.rsplit(")", 1)[1].split()[1])
    tree, todo = set(), [root]
    while todo:
        pid = todo.pop()
        tree.add(pid)
        todo += [child for child, parent in parents.items() if parent == pid and child not in tree]
    total_kb = 0
    for pid in tree:
        try:
            status = Path(f"/proc/{pid}/status").read_text()
        except OSError:
            continue
        total_kb += next((int(line.split()[1]) for line in status.splitlines() if line.startswith("VmRSS:")), 0)
    return total_kb / 1e3


def bench_serve_load(
    jobs: int = 20, *, workers: int = 2, queue: int = 8, iterations: int | None = None
) -> dict[str, Any]:
    """``jobs`` submissions at once: how many completed or got 429, whether /api/health kept
    answering, and the peak memory of the server and its workers together."""
    import httpx

    if sys.platform != "linux":
        raise InputError("bench serve-load reads memory from /proc: Linux only")
    body: dict[str, Any] = {"svg": example_path().read_text(), "prompt": example_prompt()}
    if iterations is not None:
        body["iterations"] = iterations
    with served("--queue", str(queue), workers=workers) as (url, pid):
        stop = threading.Event()
        health: list[float | None] = []
        peak = [tree_rss_mb(pid)]

        def watch() -> None:
            while not stop.is_set():
                started = time.perf_counter()
                try:
                    ok = httpx.get(f"{url}/api/health", timeout=5).status_code == 200
                    health.append(time.perf_counter() - started if ok else None)
                except httpx.HTTPError:
                    health.append(None)
                peak[0] = max(peak[0], tree_rss_mb(pid))
                stop.wait(SAMPLE_S)

        watcher = threading.Thread(target=watch, daemon=True)
        watcher.start()
        started = time.perf_counter()
        answers: list[httpx.Response] = []
        senders = [threading.Thread(target=lambda: answers.append(httpx.post(f"{url}/api/jobs", json=body, timeout=60)))
                   for _ in range(jobs)]  # fmt: skip
        for sender in senders:
            sender.start()
        for sender in senders:
            sender.join()
        ids = [a.json()["id"] for a in answers if a.status_code == 201]
        finals = [_final(url, job) for job in ids]
        wall = time.perf_counter() - started
        stop.set()
        watcher.join()
    answered = [t for t in health if t is not None]
    return {
        "jobs": jobs,
        "workers": workers,
        "queue": queue,
        "accepted": len(ids),
        "refused_429": sum(a.status_code == 429 for a in answers),
        "other_answers": sum(a.status_code not in (201, 429) for a in answers),
        "done": finals.count("done"),
        "not_done": len(finals) - finals.count("done"),
        "health_checks": len(health),
        "health_failures": len(health) - len(answered),
        "health_max_ms": round(max(answered) * 1000, 1) if answered else None,
        "peak_rss_mb": round(peak[0], 1),
        "wall_s": round(wall, 1),
    }


def _final(url: str, job_id: str) -> str:
    """The job's final status (polled; bounded by ``JOB_SECONDS``)."""
    import httpx

    deadline = time.monotonic() + JOB_SECONDS
    while time.monotonic() < deadline:
        status = httpx.get(f"{url}/api/jobs/{job_id}", timeout=10).json()["status"]
        if status in ("done", "failed", "cancelled"):
            return status
        time.sleep(SAMPLE_S)
    return "unfinished"

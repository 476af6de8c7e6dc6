"""``autosketch serve``'s API: the gate before the queue, jobs, SSE, limits, cancel, crashes.

The gate tests use the app without its lifespan (no worker runs: a refused request never
reaches one). The job tests run a real server on 127.0.0.1 with real worker processes and
the fast preset at a few iterations.
"""

from __future__ import annotations

import io
import os
import signal
import threading
import time

import httpx
import pytest
from fastapi.testclient import TestClient
from PIL import Image
from typer.testing import CliRunner

from autosketch.cli import app as cli_app
from autosketch.examples import example_path, example_prompt
from autosketch.svg import read_svg
from autosketch.web.app import create_app
from autosketch.web.board import Job, JobBoard
from autosketch.web.settings import MAX_BODY_BYTES, MAX_JOB_ITERATIONS, ServerSettings
from web_server import read_events, running_server

HOUSE = example_path("house").read_text()
PROMPT = example_prompt("house")
# Few steps keep each job to a second or two on 2 cores; a long job is one that a test stops.
QUICK = {"iterations": 6}
LONG = {"iterations": MAX_JOB_ITERATIONS}


@pytest.fixture(scope="module")
def gate():
    """The app's request handling without workers."""
    return TestClient(create_app(ServerSettings(workers=1, queue=1)))


@pytest.mark.parametrize(
    ("svg", "reason"),
    [
        ("<svg", "malformed XML"),
        ("/etc/passwd", "malformed XML"),  # text is a document, never a path on the server
        (
            '<!DOCTYPE svg [<!ENTITY a "aaaa">]><svg xmlns="http://www.w3.org/2000/svg">&a;</svg>',
            "entities are refused",
        ),
        ('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><rect width="5" height="5"/></svg>', "no"),
    ],
)
def test_a_bad_svg_is_422_with_the_one_line_reason(gate, svg, reason):
    answer = gate.post("/api/jobs", json={"svg": svg, "prompt": "a cat"})
    assert answer.status_code == 422
    detail = answer.json()["detail"]
    assert reason.lower() in detail.lower() and "\n" not in detail and "Traceback" not in detail


@pytest.mark.parametrize(
    ("change", "reason"),
    [
        ({"prompt": ""}, "the prompt is empty"),
        ({"prompt": "x" * 2001}, "keep it under 2000"),
        ({"iterations": MAX_JOB_ITERATIONS + 1}, f"iterations must be in [1, {MAX_JOB_ITERATIONS}]"),
        ({"strokes": 0}, "strokes must be in [1, 512]"),
        ({"region": "/etc/mask.png"}, "region"),  # a box of numbers only, never a file
        ({"region": [0, 0, 0, 0]}, "box"),
        ({"seed": -1}, "seed"),
    ],
)
def test_out_of_range_options_are_422_naming_the_option(gate, change, reason):
    answer = gate.post("/api/jobs", json={"svg": HOUSE, "prompt": PROMPT, **change})
    assert answer.status_code == 422
    assert reason in answer.json()["detail"]


def test_a_body_over_the_limit_is_413(gate):
    answer = gate.post("/api/jobs", json={"svg": HOUSE + " " * MAX_BODY_BYTES, "prompt": PROMPT})
    assert answer.status_code == 413
    assert f"over {MAX_BODY_BYTES} bytes" in answer.json()["detail"]


def test_an_unknown_job_is_404(gate):
    assert gate.get("/api/jobs/nope").status_code == 404
    assert gate.delete("/api/jobs/nope").status_code == 404


def test_import_rewrites_a_file_as_plain_paths_and_render_makes_a_png(gate):
    imported = gate.post("/api/import", json={"svg": HOUSE}).json()
    assert imported["strokes"] == 7 and "<title>" not in imported["svg"]
    assert len(read_svg(imported["svg"].encode()).input_strokes) == 7
    # The file's own text, split where added strokes go (as the writer puts its group).
    before, after = imported["source"]["before"], imported["source"]["after"]
    assert before + after == HOUSE and after.lstrip().startswith("</svg>")
    png = gate.post("/api/render", json={"svg": HOUSE, "size": 64})
    assert png.headers["content-type"] == "image/png" and png.content[:8] == b"\x89PNG\r\n\x1a\n"
    assert gate.post("/api/render", json={"svg": "<svg"}).status_code == 422


def test_the_page_and_the_api_docs_are_served(gate):
    assert "Complete" in gate.get("/").text
    assert gate.get("/static/app.js").status_code == 200
    assert "/api/jobs" in gate.get("/openapi.json").json()["paths"]
    assert gate.get("/docs").status_code == 200


def test_a_finished_job_expires_and_a_running_one_does_not():
    board = JobBoard(result_seconds=0.05)
    done, running = Job({}), Job({})
    board.add(done)
    board.add(running)
    running.add("started", {})
    done.add("done", {})
    time.sleep(0.1)
    assert board.get(done.id) is None and board.get(running.id) is running


def test_serve_refuses_a_bad_backend_name_in_one_line():
    result = CliRunner().invoke(cli_app, ["serve", "--guide", "bogus"])
    assert result.exit_code == 2
    assert "unknown guide 'bogus'" in result.output and "Traceback" not in result.output


def test_serve_without_the_web_extra_says_what_to_install(hide_package):
    hide_package("uvicorn")
    result = CliRunner().invoke(cli_app, ["serve"])
    assert result.exit_code == 2 and "pip install -e '.[web]'" in result.output


@pytest.fixture(scope="module")
def server():
    """A real server: one worker, a queue of one."""
    with running_server(ServerSettings(workers=1, queue=1)) as url:
        yield url


def submit(url, **options):
    answer = httpx.post(f"{url}/api/jobs", json={"svg": HOUSE, "prompt": PROMPT, **options}, timeout=30)
    assert answer.status_code == 201, answer.text
    return answer.json()["id"]


def wait_final(url, job_id, timeout=180):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        status = httpx.get(f"{url}/api/jobs/{job_id}", timeout=10).json()
        if status["status"] in ("done", "failed", "cancelled"):
            return status
        time.sleep(0.1)
    raise TimeoutError(job_id)


def done_report(events):
    """The run report of a job's "done" event."""
    return events[-1][1]["report"]


@pytest.mark.slow
def test_an_sse_stream_read_to_done_holds_previews_and_the_completed_svg(server):
    job_id = submit(server, **QUICK)
    assert httpx.get(f"{server}/api/jobs/{job_id}/progress.gif").status_code == 404  # not done yet
    events = read_events(server, job_id)
    kinds = [kind for kind, _ in events]
    assert kinds[:2] == ["queued", "started"] and kinds[-1] == "done"
    assert "style" in kinds and "preview" in kinds and kinds.count("progress") >= QUICK["iterations"]
    stages = [data["stage"] for kind, data in events if kind == "preview"]
    assert "stage1" in stages and stages[-1] == "stage2"  # stage 1 converging, then stage 2's rounds
    # The plan comes first, before any strokes: what goes where, boxes in the SVG's units.
    assert kinds.index("plan") < kinds.index("preview")
    plan = events[kinds.index("plan")][1]
    assert plan["units"] == "user" and plan["items"] and plan == done_report(events)["plan"]
    done = events[-1][1]
    assert done["strokes"] and done["group"].startswith("<g ") and done["group"] in done["svg"]
    assert done["svg"].replace(done["group"] + "\n", "", 1) == HOUSE  # the input verbatim plus one group
    assert len(read_svg(done["svg"].encode()).generated_strokes) == len(done["strokes"])
    assert done["report"]["config"]["stage1"]["iterations"] == QUICK["iterations"]
    gif = Image.open(io.BytesIO(httpx.get(f"{server}/api/jobs/{job_id}/progress.gif").content))
    # Each preview, then the result (the GIF writer merges identical frames in a row: stage 2's
    # last preview is the result).
    assert gif.format == "GIF" and 2 <= gif.n_frames <= kinds.count("preview") + 1


@pytest.mark.slow
def test_a_full_queue_is_429_and_cancel_stops_queued_and_running_jobs(server):
    running = submit(server, **LONG)
    waiting = submit(server, **LONG)
    refused = httpx.post(f"{server}/api/jobs", json={"svg": HOUSE, "prompt": PROMPT}, timeout=30)
    assert refused.status_code == 429 and "the server is busy" in refused.json()["detail"]
    assert httpx.delete(f"{server}/api/jobs/{waiting}").json()["status"] == "cancelled"
    httpx.delete(f"{server}/api/jobs/{running}")
    assert wait_final(server, running, timeout=30)["status"] == "cancelled"
    assert wait_final(server, submit(server, **QUICK))["status"] == "done"  # the worker serves on


@pytest.mark.slow
def test_two_clients_at_once_each_get_their_own_completion(server):
    drawings = [HOUSE, HOUSE.replace('stroke-width="2.5"', 'stroke-width="4"')]
    results = {}

    def client(n):
        with httpx.Client(base_url=server, timeout=30) as http:
            job = http.post("/api/jobs", json={"svg": drawings[n], "prompt": PROMPT, **QUICK}).json()["id"]
            results[n] = read_events(server, job)[-1]

    threads = [threading.Thread(target=client, args=(n,)) for n in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=300)
    for n in range(2):
        kind, done = results[n]
        assert kind == "done" and done["svg"].replace(done["group"] + "\n", "", 1) == drawings[n]


@pytest.mark.slow
def test_a_worker_that_dies_fails_its_job_and_the_server_serves_on(server):
    job = submit(server, **LONG)
    deadline = time.monotonic() + 60
    while httpx.get(f"{server}/api/jobs/{job}").json()["status"] != "running":
        assert time.monotonic() < deadline
        time.sleep(0.05)
    (pid,) = httpx.get(f"{server}/api/health").json()["worker_pids"]
    os.kill(pid, signal.SIGKILL)
    failed = wait_final(server, job, timeout=30)
    assert failed["status"] == "failed" and "killed by SIGKILL" in failed["error"]
    assert httpx.get(f"{server}/api/health").json()["status"] == "ok"
    assert wait_final(server, submit(server, **QUICK))["status"] == "done"


@pytest.mark.slow
def test_a_job_past_the_time_limit_fails_with_a_message():
    with running_server(ServerSettings(workers=1, queue=1, job_seconds=1.0, warm_up=False)) as url:
        failed = wait_final(url, submit(url, **LONG), timeout=60)
    assert failed["status"] == "failed" and "time limit of 1 s" in failed["error"]

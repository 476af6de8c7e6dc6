"""``autosketch serve``'s API: the gate before the queue, jobs, SSE, limits, cancel, crashes.

The gate tests use the app without its lifespan (no worker runs: a refused request never
reaches one). The job tests run a real server on 127.0.0.1 with real worker processes and
the fast preset at a few iterations.
"""

from __future__ import annotations

import io
import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import httpx
import pytest
from fastapi.testclient import TestClient
from PIL import Image
from typer.testing import CliRunner

from autosketch.bench.serve import wait_ready
from autosketch.cli import app as cli_app
from autosketch.examples import example_path, example_prompt
from autosketch.svg import read_svg
from autosketch.web.app import create_app
from autosketch.web.board import Job, JobBoard
from autosketch.web.gate import ReadGate
from autosketch.web.pool import QueueFull
from autosketch.web.settings import MAX_BODY_BYTES, MAX_JOB_ITERATIONS, ServerSettings
from web_server import read_events, running_server

HOUSE = example_path("house").read_text()
PROMPT = example_prompt("house")
# Few steps keep each job to a second or two on 2 cores; a long job is one that a test stops.
QUICK = {"iterations": 6}
LONG = {"iterations": MAX_JOB_ITERATIONS}


# The address the test clients send as their Host: the server's default --host.
LOCAL = "http://127.0.0.1:8000"


@pytest.fixture(scope="module")
def gate():
    """The app's request handling without workers."""
    return TestClient(create_app(ServerSettings(workers=1, queue=1)), base_url=LOCAL)


def new_gate(**settings):
    """A fresh app without workers (for tests that queue jobs or fill the readers)."""
    app = create_app(ServerSettings(workers=1, **settings))
    return app, TestClient(app, base_url=LOCAL)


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


def test_a_chunked_body_over_the_limit_is_413_too(gate):
    def chunks():  # no Content-Length: the size shows only as the body arrives
        for _ in range(3):
            yield b" " * MAX_BODY_BYTES

    answer = gate.post("/api/import", content=chunks(), headers={"content-type": "application/json"})
    assert answer.status_code == 413 and f"over {MAX_BODY_BYTES} bytes" in answer.json()["detail"]


@pytest.mark.parametrize("host", ["attacker.example", "attacker.example:8000", "127.0.0.1.attacker.example", ""])
def test_a_request_addressed_to_another_name_is_refused(gate, host):
    # DNS rebinding: a page of attacker.example, its name now resolving to 127.0.0.1.
    answer = gate.post("/api/jobs", json={"svg": HOUSE, "prompt": PROMPT}, headers={"host": host})
    assert answer.status_code == 400
    detail = answer.json()["detail"]
    assert "DNS rebinding" in detail and "--allow-host" in detail and "\n" not in detail


@pytest.mark.parametrize("host", ["127.0.0.1:8000", "localhost:8000", "LOCALHOST", "[::1]:8000", "localhost:9999"])
def test_the_local_names_are_served_on_any_port(gate, host):
    # Any port: an SSH tunnel or port forward to this server keeps working.
    assert gate.get("/api/health", headers={"host": host}).status_code == 200


def test_a_name_given_with_allow_host_is_served():
    _, client = new_gate(host="0.0.0.0", allowed_hosts=("sketch.lan",))
    assert client.get("/api/health", headers={"host": "sketch.lan:8000"}).status_code == 200
    assert client.get("/api/health", headers={"host": "0.0.0.0:8000"}).status_code == 200
    assert client.get("/api/health", headers={"host": "other.lan:8000"}).status_code == 400


# A lone surrogate: JSON can spell it, UTF-8 cannot hold it.
SURROGATE = "\\ud800"


@pytest.mark.parametrize(
    ("path", "field"), [("/api/jobs", "svg"), ("/api/jobs", "prompt"), ("/api/import", "svg"), ("/api/render", "svg")]
)
def test_a_lone_surrogate_is_422_naming_the_field(gate, path, field):
    fields = {"svg": json.dumps(HOUSE), "prompt": json.dumps(PROMPT)}
    fields[field] = fields[field][:-1] + SURROGATE + '"'
    body = "{" + ", ".join(f'"{name}": {value}' for name, value in fields.items()) + "}"
    answer = gate.post(path, content=body.encode(), headers={"content-type": "application/json"})
    assert answer.status_code == 422
    assert (
        answer.json()["detail"].startswith(f"{field}: character ")
        and "lone surrogate (U+D800)" in answer.json()["detail"]
    )


def queued_job(client):
    """A job accepted into the queue of an app without workers (it waits there)."""
    answer = client.post("/api/jobs", json={"svg": HOUSE, "prompt": PROMPT})
    assert answer.status_code == 201, answer.text
    return answer.json()["id"]


@pytest.mark.parametrize("last", ["\u00b2", "\u00b9\u00b3", "9" * 5000, "1", "-1", "0x0", " 0"])
def test_a_last_event_id_that_is_not_one_of_the_streams_is_400(last):
    _, client = new_gate(queue=1)
    job = queued_job(client)  # one event so far: "queued", id 0
    # Latin-1 on the wire, as Python's clients send it and the server reads it: "²" arrives whole.
    answer = client.get(f"/api/jobs/{job}/events", headers={"last-event-id": last.encode("latin-1")})
    assert answer.status_code == 400 and "a number below 1" in answer.json()["detail"]


def test_a_stream_resumes_after_its_last_event_id():
    _, client = new_gate(queue=1)
    job = queued_job(client)
    assert client.delete(f"/api/jobs/{job}").json()["status"] == "cancelled"
    stream = client.get(f"/api/jobs/{job}/events", headers={"last-event-id": "0"}).text
    assert stream.startswith("id: 1\nevent: cancelled\n") and "queued" not in stream


def test_a_blank_canvas_is_a_job_like_the_cli_s():
    _, client = new_gate(queue=1)
    blank = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 512 512" width="512" height="512">\n</svg>\n'
    queued_job_answer = client.post("/api/jobs", json={"svg": blank, "prompt": "a cat sitting on a mat"})
    assert queued_job_answer.status_code == 201, queued_job_answer.text


def test_reads_past_the_readers_and_their_queue_are_429():
    # One reader (as many as workers) and no waiting room: a second drawing is refused at once.
    app, client = new_gate(queue=0)
    with app.state.read_gate.enter():
        for path in ("/api/jobs", "/api/import", "/api/render"):
            answer = client.post(path, json={"svg": HOUSE, "prompt": PROMPT})
            assert answer.status_code == 429 and "drawings being read" in answer.json()["detail"]
    assert client.post("/api/import", json={"svg": HOUSE}).status_code == 200  # free again


def test_the_read_gate_lets_its_queue_wait_and_refuses_one_more():
    readers = ReadGate(slots=1, queue=1)
    entered = threading.Event()

    def waiter():
        with readers.enter():
            entered.set()

    with readers.enter():
        thread = threading.Thread(target=waiter)
        thread.start()
        deadline = time.monotonic() + 10
        while readers._waiting == 0:  # the waiter is queued
            assert time.monotonic() < deadline
            time.sleep(0.01)
        with pytest.raises(QueueFull), readers.enter():
            pass
        assert not entered.is_set()
    thread.join(timeout=10)
    assert entered.is_set()


def test_a_finished_job_lets_go_of_its_drawing_and_previews():
    job = Job({"svg": HOUSE, "prompt": PROMPT})
    job.add("preview", {"stage": "stage1", "step": 5, "strokes": [{"d": "M0 0 L1 1"}]})
    job.add("done", {"svg": HOUSE, "strokes": [{"d": "M0 0 L1 1"}]})
    assert job.spec == {}
    assert job.events[0] == ("preview", {"stage": "stage1", "step": 5, "strokes": []})
    assert job.summary()["result"]["strokes"] == [{"d": "M0 0 L1 1"}]  # the result stays
    cancelled = Job({"svg": HOUSE})
    cancelled.add("cancelled", {})
    assert cancelled.spec == {}


def test_the_board_keeps_at_most_its_latest_finished_jobs():
    board = JobBoard(result_seconds=600, kept=2)
    running, *finished = [Job({}) for _ in range(4)]
    running.add("started", {})
    board.add(running)
    for job in finished:
        job.add("cancelled", {})
        board.add(job)
    assert board.get(finished[0].id) is None and board.get(running.id) is running
    assert [board.get(job.id) for job in finished[1:]] == finished[1:]


def test_submit_and_cancel_rounds_leave_a_bounded_board():
    # The loop of the report (POST a big drawing, DELETE it), through the app: what it keeps
    # is at most ``kept_jobs`` cancelled jobs, none with its drawing.
    app, client = new_gate(queue=1, kept_jobs=3)
    big = HOUSE.replace("</svg>", "<desc>" + "x" * (MAX_BODY_BYTES // 2) + "</desc></svg>")
    for _ in range(10):
        job = client.post("/api/jobs", json={"svg": big, "prompt": PROMPT}).json()["id"]
        assert client.delete(f"/api/jobs/{job}").json()["status"] == "cancelled"
    assert client.get("/api/health").json()["jobs"] == {"cancelled": 3}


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
    board = JobBoard(result_seconds=0.05, kept=10)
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


def test_serve_on_a_port_in_use_is_one_line_and_exit_2():
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        result = CliRunner().invoke(cli_app, ["serve", "--port", str(port)])
    assert result.exit_code == 2 and "Traceback" not in result.output and "ERROR" not in result.output
    assert result.output.startswith(f"error: cannot listen on 127.0.0.1:{port}: address already in use")
    assert "pick another --port" in result.output and "http://" not in result.output  # no URL that is not served


@pytest.mark.slow
def test_ctrl_c_on_serve_during_a_job_ends_every_process_quietly():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    url = f"http://127.0.0.1:{port}"
    command = [sys.executable, "-m", "autosketch", "serve", "--port", str(port)]
    # Its own process group, as a terminal's job: Ctrl-C sends SIGINT to each of its processes.
    serve = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        wait_ready(url, 1)
        (worker,) = httpx.get(f"{url}/api/health").json()["worker_pids"]
        job = submit(url, **LONG)
        deadline = time.monotonic() + 60
        while httpx.get(f"{url}/api/jobs/{job}").json()["status"] != "running":
            assert time.monotonic() < deadline
            time.sleep(0.05)
        os.killpg(serve.pid, signal.SIGINT)
        out, err = serve.communicate(timeout=60)
    finally:
        if serve.poll() is None:
            os.killpg(serve.pid, signal.SIGKILL)
            serve.wait()
    # 130: the CLI's answer to Ctrl-C (a shell's code for SIGINT), with nothing on stderr.
    assert serve.returncode == 130 and "Traceback" not in err and "leaked" not in err, err
    assert not Path(f"/proc/{worker}").exists() or "Z" in Path(f"/proc/{worker}/stat").read_text().split()[2]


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

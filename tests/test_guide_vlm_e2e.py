"""The vlm guide end to end: the front door and the CLI against a local OpenAI-compatible
server (``critic_doubles.ScriptedServer``) whose scripted answers draw the missing wheels."""

import base64
import json
import re

import pytest
from typer.testing import CliRunner

import autosketch
from autosketch.cli import app
from autosketch.eval.metrics import completion_scores
from autosketch.sketch import Sketch, Stroke
from autosketch.svg import read_svg
from critic_doubles import Reply, openai_answer
from test_guide_vlm import CASE, GOOD, PROMPT, WHEELS

pytest.importorskip("openai")

PATH = "/v1/chat/completions"
# The bar: the new strokes land where the answer drew them.
MIN_F1 = 0.8
# F1's hit radius: 3 % of the canvas diagonal.
TAU_FRAC = 0.03
GROUP = re.compile(r'<g\b[^>]*\bdata-autosketch="generated"[^>]*>.*?</g>\n?', flags=re.S)


@pytest.fixture(autouse=True)
def _placeholder_key(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "x")
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)


def answer_sketch(partial):
    """The answer's strokes as a sketch on the partial's canvas (what the new strokes are scored against)."""
    import numpy as np

    width = partial.input_strokes[0].width
    return Sketch(partial.viewbox, tuple(Stroke.from_polyline(np.array(w), width=width) for w in WHEELS))


def test_the_wheels_the_answer_draws_are_completed_there_in_the_inputs_style_input_kept(server):
    server.script(PATH, Reply(200, openai_answer(GOOD)), Reply(200, openai_answer(GOOD)))
    done = autosketch.complete(
        CASE / "partial.svg", PROMPT, preset="fast", guide="vlm", vlm="openai:any", vlm_base_url=f"{server.url}/v1"
    )

    partial = read_svg(CASE / "partial.svg")
    scores = completion_scores(partial, answer_sketch(partial), done.sketch, tau_frac=TAU_FRAC)
    print(f"F1 at 3 % of the diagonal against the answer's strokes: {scores['f1']:.3f}")
    assert scores["f1"] >= MIN_F1, scores
    assert scores["style_dist"] < 1.0, scores  # the input's line: width, opacity, colour
    widths = {round(s.width, 1) for s in done.new_strokes}
    assert widths == {2.0}, widths
    written = done.svg_text()
    assert GROUP.sub("", written, count=1) == (CASE / "partial.svg").read_text()
    report = done.report.as_dict()
    assert report["guide"]["backend"] == "vlm" and report["guide"]["strokes"] == WHEELS
    draw = server.requests_to(PATH)[0].json["messages"][1]["content"]
    assert base64.b64decode(draw[0]["image_url"]["url"].split(",", 1)[1])[:4] == b"\x89PNG"
    assert PROMPT in draw[1]["text"]


def test_the_cli_with_a_server_answering_prose_completes_offline_with_a_note(server, tmp_path):
    prose = "I would add two round wheels below the car, one at each end."
    server.script(PATH, *[Reply(200, openai_answer(prose))] * 2)
    out, report = tmp_path / "out.svg", tmp_path / "run.json"
    args = ["complete", str(CASE / "partial.svg"), "-p", PROMPT, "-o", str(out), "--guide", "vlm",
            "--guide-vlm", "openai:any", "--guide-base-url", f"{server.url}/v1", "--preset", "fast",
            "--iterations", "20", "--report", str(report), "--quiet"]  # fmt: skip
    result = CliRunner().invoke(app, args)

    assert result.exit_code == 0, result.output
    assert "Traceback" not in result.output
    printed = " ".join(result.stdout.split())  # the console wraps long lines
    assert "note: the vlm guide (openai:any) gave no usable strokes, so the offline guide drew" in printed
    facts = json.loads(report.read_text())["guide"]
    assert facts["backend"] in ("doodle", "clipart") and "no JSON object" in facts["fallback"]
    assert len(facts["exchanges"]) == 2
    assert GROUP.sub("", out.read_text(), count=1) == (CASE / "partial.svg").read_text()


def test_cli_vlm_options_for_a_guide_that_takes_none_are_one_error_line(tmp_path):
    out = tmp_path / "out.svg"
    args = ["complete", str(CASE / "partial.svg"), "-p", PROMPT, "-o", str(out), "--guide", "clipart",
            "--guide-vlm", "openai:any", "--quiet"]  # fmt: skip
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: ") and "--guide-vlm" in lines[0]
    assert not out.exists()


def test_a_batch_row_takes_the_vlm_options(server, tmp_path):
    from autosketch.batch.cases import manifest_text

    server.script(PATH, Reply(200, openai_answer(GOOD)))
    (tmp_path / "car.svg").write_bytes((CASE / "partial.svg").read_bytes())
    options = {"preset": "fast", "iterations": 20, "guide": "vlm", "vlm": "openai:any",
               "vlm_base_url": f"{server.url}/v1", "vlm_rounds": 0}  # fmt: skip
    manifest = tmp_path / "rows.jsonl"
    manifest.write_text(manifest_text([{"id": "car", "svg": "car.svg", "prompt": PROMPT, "options": options}]))
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["batch", str(manifest), "--out", str(out), "-q"])

    assert result.exit_code == 0, result.output
    facts = json.loads((out / "car.json").read_text())["guide"]
    assert facts["backend"] == "vlm" and facts["strokes"] == WHEELS


@pytest.mark.slow
def test_a_served_job_uses_the_servers_vlm_guide(server):
    pytest.importorskip("fastapi")
    import httpx

    from autosketch.web.settings import ServerSettings
    from web_server import read_events, running_server

    server.script(PATH, Reply(200, openai_answer(GOOD)))
    settings = ServerSettings(workers=1, queue=1, warm_up=False, guide="vlm",
                              options={"vlm": "openai:any", "vlm_base_url": f"{server.url}/v1", "vlm_rounds": 0})  # fmt: skip
    with running_server(settings) as url:
        body = {"svg": (CASE / "partial.svg").read_text(), "prompt": PROMPT, "iterations": 20}
        answer = httpx.post(f"{url}/api/jobs", json=body, timeout=30)
        assert answer.status_code == 201, answer.text
        events = read_events(url, answer.json()["id"])
    kind, done = events[-1]
    assert kind == "done", events[-1]
    assert done["report"]["guide"]["backend"] == "vlm" and done["report"]["guide"]["strokes"] == WHEELS
    assert done["strokes"]


def test_serve_names_the_flag_of_a_bad_vlm_option():
    result = CliRunner().invoke(app, ["serve", "--guide", "vlm", "--guide-vlm", "claude:x"])
    assert result.exit_code == 2
    assert "--guide-vlm" in result.output and "Traceback" not in result.output


def test_on_a_blank_canvas_the_vlm_draws_the_prompt_alone(server):
    strokes = {"strokes": [[[100, 300], [200, 200], [300, 300], [100, 300]]]}
    server.script(PATH, Reply(200, openai_answer(json.dumps(strokes))))
    done = autosketch.complete(
        autosketch.blank_svg(400, 400), "a triangle", preset="fast", iterations=20, guide="vlm",
        vlm="openai:any", vlm_base_url=f"{server.url}/v1", vlm_rounds=0,
    )  # fmt: skip
    assert done.report.as_dict()["guide"]["backend"] == "vlm" and done.new_strokes
    xs = [p[0] for s in done.new_strokes for p in s.points()]
    assert min(xs) >= 80 and max(xs) <= 320

"""The engine: backends built once per process, each run with its own state (issue 32).

A reused pipeline must give every run what a fresh one gives: the same strokes for the
same seed, a report with only its own critic exchanges, and counts that say what was
built and how many runs the engine served.
"""

from __future__ import annotations

import httpx
import pytest

from autosketch.examples import example_path, example_prompt
from autosketch.pipeline import PRESETS, SketchPipeline, forget_shared_engines
from autosketch.svg import read_svg
from autosketch.web.settings import ServerSettings
from web_server import read_events, running_server

HOUSE = read_svg(example_path("house"))
PROMPT = example_prompt("house")


def strokes(result):
    return [s.to_d() for s in result.sketch.generated_strokes]


@pytest.mark.slow
def test_two_runs_on_one_pipeline_are_each_what_a_fresh_pipeline_makes():
    forget_shared_engines()
    pipeline = SketchPipeline.from_names(preset="fast", seed=0)
    first, second = pipeline(HOUSE, PROMPT), pipeline(HOUSE, PROMPT)
    assert len(first.report.critic_transcript) == len(second.report.critic_transcript) > 0
    assert second.report.engine["runs"] == 2 and second.report.engine["builds"] == first.report.engine["builds"]
    assert not pipeline.critic.transcript  # nothing of a run stays on the engine
    forget_shared_engines()
    fresh = SketchPipeline.from_names(preset="fast", seed=0)
    assert fresh.engine is not pipeline.engine
    again = fresh(HOUSE, PROMPT)
    assert again.report.engine["builds"] == first.report.engine["builds"] + 1 and again.report.engine["runs"] == 1
    assert strokes(first) == strokes(second) == strokes(again)


def test_equal_names_share_one_engine_and_a_run_s_config_is_its_own():
    forget_shared_engines()
    one = SketchPipeline.from_names(preset="fast", critic="none", seed=3)
    other = SketchPipeline.from_names(preset="fast", critic="none", iterations=2)
    assert one.engine is other.engine and one.config.seed == 3 and other.config.stage1.iterations == 2
    quick = PRESETS["fast"].with_overrides(iterations=2, num_strokes=4)
    result = one(HOUSE, PROMPT, config=quick)
    assert result.report.config["stage1"]["iterations"] == 2 and one.config.stage1.iterations != 2
    assert result.report.engine["runs"] == 1 and result.report.critic_transcript == []
    assert other(HOUSE, PROMPT, config=quick).report.engine["runs"] == 2
    assert SketchPipeline.from_names(preset="fast", critic="analytic").engine is not one.engine


@pytest.mark.slow
def test_three_jobs_through_serve_build_the_backends_once():
    with running_server(ServerSettings(workers=1, queue=3)) as url:
        reports = []
        for _ in range(3):
            answer = httpx.post(f"{url}/api/jobs", json={"svg": HOUSE.source.text, "prompt": PROMPT,
                                                          "iterations": 4}, timeout=30)  # fmt: skip
            assert answer.status_code == 201, answer.text
            events = read_events(url, answer.json()["id"])
            assert events[-1][0] == "done", events[-1]
            reports.append(events[-1][1]["report"])
    assert [r["engine"]["builds"] for r in reports] == [1, 1, 1]
    runs = [r["engine"]["runs"] for r in reports]
    assert runs == sorted(runs) and runs[-1] >= 2 and len(set(runs)) == 3
    assert len({len(r["critic_transcript"]) for r in reports}) == 1  # each job's own exchanges only

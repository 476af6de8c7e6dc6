"""The Python front door: ``autosketch.complete`` and ``SketchPipeline.from_names``."""

from __future__ import annotations

import doctest
import json
from pathlib import Path

import pytest

import autosketch
from autosketch import Completion, CompletionReport, InputError, SketchPipeline, read_svg
from autosketch.examples import example_path, example_prompt

EXAMPLE = example_path("house")
PROMPT = example_prompt("house")
QUICK = {"preset": "fast", "iterations": 8, "seed": 3}  # a few steps: the wiring, not the quality


@pytest.fixture(scope="module")
def done() -> Completion:
    return autosketch.complete(EXAMPLE, PROMPT, **QUICK)


def test_complete_adds_strokes_and_keeps_the_input(done):
    assert isinstance(done.report, CompletionReport)
    assert len(done.new_strokes) > 0
    assert all(s.origin == "generated" for s in done.new_strokes)
    assert done.sketch.input_strokes == read_svg(EXAMPLE).input_strokes
    assert done.svg_text().startswith(Path(EXAMPLE).read_text()[:5])
    json.dumps(done.report.as_dict())  # the report is plain JSON
    assert done.report.prompt == PROMPT and done.report.timings_s["total"] > 0
    assert done.preview_png(64)[:8] == b"\x89PNG\r\n\x1a\n"


def test_complete_takes_a_path_svg_text_or_a_sketch_and_gives_the_same_result(done):
    text = Path(EXAMPLE).read_text()
    from_text = autosketch.complete(text, PROMPT, **QUICK)
    from_sketch = autosketch.complete(read_svg(EXAMPLE), PROMPT, **QUICK)
    assert from_text.svg_text() == done.svg_text() == from_sketch.svg_text()


def test_save_writes_the_svg_and_never_the_input(done, tmp_path):
    out = done.save(tmp_path / "done.svg")
    assert out.read_text() == done.svg_text()
    copy = tmp_path / "house.svg"
    copy.write_text(Path(EXAMPLE).read_text())
    mine = autosketch.complete(copy, PROMPT, **QUICK)
    with pytest.raises(InputError):
        mine.save(copy)
    assert copy.read_text() == Path(EXAMPLE).read_text()


def test_the_front_door_writes_what_the_cli_writes_with_the_same_seed(done, tmp_path):
    from typer.testing import CliRunner

    from autosketch.cli import app

    out = tmp_path / "cli.svg"
    result = CliRunner().invoke(
        app,
        [
            "complete",
            str(EXAMPLE),
            "-p",
            PROMPT,
            "-o",
            str(out),
            "--quiet",
            "--preset",
            "fast",
            "--iterations",
            "8",
            "--seed",
            "3",
        ],
    )
    assert result.exit_code == 0, result.output
    assert out.read_text() == done.svg_text()


def test_from_names_routes_options_to_the_backends_that_take_them(tmp_path):
    from PIL import Image

    png = tmp_path / "guide.png"
    Image.new("RGB", (32, 32), "white").save(png)
    pipe = SketchPipeline.from_names(guide="image", path=png, critic="none", preset="fast")
    assert pipe.guide.name == "image"
    with pytest.raises(InputError, match="no chosen backend takes the option colour"):
        SketchPipeline.from_names(colour="red")
    with pytest.raises(InputError, match="unknown guide 'crayon'"):
        SketchPipeline.from_names(guide="crayon")
    knobs = SketchPipeline.from_names(preset="fast", strokes=7, style_rounds=1, critic="none")
    assert knobs.config.stage1.num_strokes == 7 and knobs.config.stage2.max_rounds == 1
    assert knobs.critic is None and knobs.critic_choice.startswith("none")


@pytest.mark.parametrize("module", ["autosketch.completion", "autosketch.pipeline.flow"])
def test_the_docstring_examples_run(module):
    import importlib

    failures, tried = doctest.testmod(importlib.import_module(module))
    assert tried > 0 and failures == 0

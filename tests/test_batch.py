"""``autosketch batch`` on the local pool: manifest rows, failing rows among good ones, resuming, a SIGKILL."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from autosketch.batch import run_batch
from autosketch.batch.cases import case_rows, manifest_text
from autosketch.batch.ledger import RESULTS_NAME
from autosketch.batch.manifest import read_manifest
from autosketch.cli import app
from autosketch.errors import InputError
from autosketch.svg import read_svg
from bench_cases import FIXTURE_CASES, SHARED_CASES

# Few steps: these tests check the batch, not the completions.
QUICK = {"preset": "fast", "iterations": 5}
# The billion-laughs entity bomb (tests/test_svg_bad_input.py): refused by the SVG reader.
HOSTILE_SVG = (
    '<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY lol "lol"><!ENTITY lol1 "&lol;&lol;&lol;">]>'
    '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><text>&lol1;</text>'
    '<path d="M1 1 L9 9" stroke="#000"/></svg>'
)
runner = CliRunner()


def results(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / RESULTS_NAME).read_text().splitlines()]


def write_manifest(path: Path, rows: list[dict]) -> Path:
    path.write_text(manifest_text(rows))
    return path


@pytest.fixture
def mixed_manifest(tmp_path) -> Path:
    """The two fixture cases, then a missing file, a hostile SVG and an empty prompt."""
    (tmp_path / "bomb.svg").write_text(HOSTILE_SVG)
    good = case_rows(FIXTURE_CASES, QUICK)
    bad = [
        {"id": "missing", "svg": "nowhere.svg", "prompt": "a cat"},
        {"id": "hostile", "svg": "bomb.svg", "prompt": "a cat", "options": QUICK},
        {"id": "empty-prompt", "svg": good[0]["svg"], "prompt": "  ", "options": QUICK},
    ]
    return write_manifest(tmp_path / "rows.jsonl", good[:1] + bad + good[1:])


def test_manifest_rows_say_in_one_line_why_they_cannot_run(tmp_path):
    svg = FIXTURE_CASES / "qd_cat" / "partial.svg"
    lines = [
        json.dumps({"id": "ok", "svg": str(svg), "prompt": "a cat", "options": {"seed": 3}}),
        "{not json",
        json.dumps({"id": "ok", "svg": str(svg), "prompt": "a cat"}),
        json.dumps({"id": "bad/id", "svg": str(svg), "prompt": "a cat"}),
        json.dumps({"id": "knob", "svg": str(svg), "prompt": "a cat", "options": {"iterations": -1}}),
        json.dumps({"id": "name", "svg": str(svg), "prompt": "a cat", "options": {"guide": "nope"}}),
        json.dumps({"id": "mask", "svg": str(svg), "prompt": "a cat", "options": {"region": "m.png"}}),
        json.dumps({"id": "extra", "svg": str(svg), "prompt": "a cat", "colour": "red"}),
        "",
        json.dumps([1, 2]),
    ]
    (tmp_path / "m.jsonl").write_text("\n".join(lines) + "\n")
    rows = read_manifest(tmp_path / "m.jsonl", {"seed": 1, "preset": "fast"})
    ids, problems = [row.id for row in rows], [row.problem for row in rows]
    assert ids == ["ok", "line-2", "ok", "line-4", "knob", "name", "mask", "extra", "line-10"]
    assert problems[0] is None and rows[0].task is not None
    assert rows[0].task.options == {"seed": 3, "preset": "fast"}  # the row's options win over the defaults
    assert rows[0].task.svg == svg.read_bytes()  # the worker gets the text, not the path
    assert problems[1].startswith("line 2: the line is not readable JSON")
    assert "id 'ok' is also line 1's" in problems[2] and "id must be" in problems[3]
    assert "iterations" in problems[4] and "unknown guide 'nope'" in problems[5]
    assert "region must be a box" in problems[6] and "unknown key 'colour'" in problems[7]
    assert "not a JSON object but list" in problems[8]
    assert all("\n" not in p for p in problems[1:])
    assert [row.line for row in rows] == [1, 2, 3, 4, 5, 6, 7, 8, 10]


def test_the_key_changes_with_the_svg_prompt_and_options_not_the_id(tmp_path):
    svg = str(FIXTURE_CASES / "qd_cat" / "partial.svg")
    other = str(FIXTURE_CASES / "om_car" / "partial.svg")
    rows = [
        {"id": "a", "svg": svg, "prompt": "a cat"},
        {"id": "b", "svg": svg, "prompt": "a cat"},
        {"id": "c", "svg": svg, "prompt": "a dog"},
        {"id": "d", "svg": svg, "prompt": "a cat", "options": {"seed": 1}},
        {"id": "e", "svg": other, "prompt": "a cat"},
    ]
    keys = [row.key for row in read_manifest(write_manifest(tmp_path / "m.jsonl", rows))]
    assert keys[0] == keys[1] and len(set(keys)) == 4


def test_failing_rows_are_recorded_with_their_reason_and_the_others_complete(mixed_manifest, tmp_path):
    out = tmp_path / "out"
    before = {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
    result = runner.invoke(app, ["batch", str(mixed_manifest), "--out", str(out), "--jobs", "2", "-q"])
    assert result.exit_code == 1, result.output  # some rows failed
    lines = {r["id"]: r for r in results(out)}
    assert sorted(lines) == ["empty-prompt", "hostile", "missing", "om_car", "qd_cat"]
    for good in ("om_car", "qd_cat"):
        assert lines[good]["status"] == "ok" and lines[good]["error"] is None
        assert 0.0 <= lines[good]["scores"]["f1"] <= 1.0 and lines[good]["timings_s"]["total"] > 0
        assert read_svg(out / f"{good}.svg").generated_strokes
        assert json.loads((out / f"{good}.json").read_text())["batch"]["key"] == lines[good]["key"]
    assert "nowhere.svg does not exist" in lines["missing"]["error"]
    assert "SVGParseError" in lines["hostile"]["error"] and "entit" in lines["hostile"]["error"]
    assert "the prompt is empty" in lines["empty-prompt"]["error"]
    assert not any((out / f"{bad}.svg").exists() for bad in ("missing", "hostile", "empty-prompt"))
    assert "Traceback" not in result.output
    for bad in ("missing", "hostile", "empty-prompt"):
        assert f"failed: {bad}: " in result.output
    assert all(p.read_bytes() == data for p, data in before.items())  # no input written


def test_rows_take_candidates_a_blank_canvas_and_a_style(tmp_path):
    (tmp_path / "blank.svg").write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200"></svg>')
    good = case_rows(FIXTURE_CASES, QUICK)[0]
    rows = [
        {**good, "id": "two", "options": {**QUICK, "candidates": 2}},
        {"id": "blank", "svg": "blank.svg", "prompt": "a tree", "options": {**QUICK, "style": "thick blue"}},
        {"id": "bad-style", "svg": "blank.svg", "prompt": "a tree", "options": {**QUICK, "style": 3}},
    ]
    out = tmp_path / "out"
    result = runner.invoke(app, ["batch", str(write_manifest(tmp_path / "rows.jsonl", rows)), "--out", str(out), "-q"])
    lines = {r["id"]: r for r in results(out)}
    assert lines["two"]["status"] == "ok" and lines["blank"]["status"] == "ok", result.output
    assert len(json.loads((out / "two.json").read_text())["candidates"]) == 2
    assert all(s.color == (0.0, 0.0, 1.0) for s in read_svg(out / "blank.svg").generated_strokes)
    assert "a style is words" in lines["bad-style"]["error"]


def test_a_rerun_skips_done_rows_and_reruns_changed_and_failed_ones(tmp_path):
    rows = case_rows(FIXTURE_CASES, QUICK) + [{"id": "missing", "svg": "nowhere.svg", "prompt": "a cat"}]
    manifest = write_manifest(tmp_path / "m.jsonl", rows)
    out = tmp_path / "out"
    first = run_batch(manifest, out, jobs=2)
    assert (first.ok, len(first.failed), first.skipped) == (2, 1, 0)
    done = {r["id"]: r for r in results(out)}

    again = run_batch(manifest, out, jobs=2)
    assert (again.ok, len(again.failed), again.skipped) == (0, 1, 2)
    lines = results(out)
    assert sorted(r["id"] for r in lines) == ["missing", "om_car", "qd_cat"]  # each row once
    assert [r for r in lines if r["id"] != "missing"] == [done["om_car"], done["qd_cat"]]  # kept, not redone

    rows[0]["options"] = QUICK | {"seed": 1}
    (out / "qd_cat.svg").write_text("<svg/>")  # an output changed by hand is no longer done
    third = run_batch(write_manifest(manifest, rows), out, jobs=2)
    assert (third.ok, third.skipped) == (2, 0)
    assert sorted(r["id"] for r in results(out)) == ["missing", "om_car", "qd_cat"]


def test_bad_commands_are_one_error_line_and_nothing_is_written(tmp_path, mixed_manifest):
    cases = [
        (["batch", str(tmp_path / "none.jsonl"), "--out", str(tmp_path / "o")], "does not exist"),
        (["batch", str(mixed_manifest), "--out", str(tmp_path / "o"), "--jobs", "0"], "jobs must be"),
        (["batch", str(mixed_manifest), "--out", str(tmp_path / "o"), "--executor", "x"], "unknown executor"),
        (["batch", str(mixed_manifest), "--out", str(tmp_path / "o"), "--gpus-per-task", "1"], "ray executor"),
        (["batch", str(mixed_manifest), "--out", str(mixed_manifest)], "is a file"),
    ]
    (tmp_path / "empty.jsonl").write_text("\n\n")
    cases.append((["batch", str(tmp_path / "empty.jsonl"), "--out", str(tmp_path / "o")], "has no rows"))
    for args, message in cases:
        result = runner.invoke(app, args)
        assert result.exit_code == 2, (args, result.output)
        assert result.output.startswith("error: ") and message in result.output, result.output
        assert len(result.output.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_an_output_folder_holding_an_input_is_refused(tmp_path):
    (tmp_path / "qd_cat.svg").write_bytes((FIXTURE_CASES / "qd_cat" / "partial.svg").read_bytes())
    manifest = write_manifest(tmp_path / "m.jsonl", [{"svg": "qd_cat.svg", "prompt": "a cat", "options": QUICK}])
    with pytest.raises(InputError, match="would overwrite the input file"):
        run_batch(manifest, tmp_path)


@pytest.mark.slow
def test_a_batch_killed_mid_run_resumes_without_redoing_or_losing_a_row(tmp_path):
    """SIGKILL the batch (and its workers) once some rows are done; the rerun finishes the rest."""
    cases = SHARED_CASES if SHARED_CASES.is_dir() else FIXTURE_CASES
    # Six rows, so that some are done and some are not when it is killed: the two fixture
    # cases (no ../shared beside the checkout) each stand for three rows of their own id.
    base = case_rows(cases, QUICK)
    rows = (
        [{**row, "id": f"{row['id']}-{k // len(base)}"} for k, row in enumerate(base * 6)][:6]
        if len(base) < 6
        else base[:6]
    )
    manifest = write_manifest(tmp_path / "m.jsonl", rows)
    out = tmp_path / "out"
    command = [sys.executable, "-m", "autosketch", "batch", str(manifest), "--out", str(out), "-j", "2", "-q"]
    process = subprocess.Popen(command, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and process.poll() is None:
        if (out / RESULTS_NAME).is_file() and len((out / RESULTS_NAME).read_bytes().splitlines()) >= 2:
            break
        time.sleep(0.05)
    assert process.poll() is None, "the batch ended before it could be killed"
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    before = (out / RESULTS_NAME).read_bytes().splitlines()
    assert 2 <= len(before) < len(rows)
    for svg in out.glob("*.svg"):  # whatever was written is whole
        assert read_svg(svg).generated_strokes

    resumed = run_batch(manifest, out, jobs=2)
    assert resumed.skipped == len(before) and resumed.ok == len(rows) - len(before) and not resumed.failed
    after = (out / RESULTS_NAME).read_bytes().splitlines()
    assert set(before) <= set(after)  # the lines of the rows done before the kill are kept as they were
    assert sorted(json.loads(line)["id"] for line in after) == sorted(row["id"] for row in rows)
    assert not list(out.glob(".autosketch-*.tmp"))

"""Several candidates (``--candidates K``): one batched rasterizer call, stage 1 for K seeds
at once, the ranking score, the pipeline's alternatives, the CLI's files and the eval's summary."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from autosketch import ViewBox
from autosketch.candidates import CandidateScore, ranked, score_candidate
from autosketch.cli import app
from autosketch.errors import InputError
from autosketch.eval.summary import candidate_ranking
from autosketch.examples import example_path, example_prompt
from autosketch.optimize import stage1 as S
from autosketch.pipeline import SketchPipeline
from autosketch.raster import CanvasTransform, StrokeBatch, rasterize, rasterize_images
from autosketch.sketch import Sketch
from autosketch.svg import read_svg
from line_scene import SIZE, line, line_scene

HOUSE = example_path("house")
PROMPT = example_prompt("house")


def _strokes(n: int, seed: int) -> StrokeBatch:
    g = torch.Generator().manual_seed(seed)
    points = (torch.rand(n, 4, 2, generator=g) * 30 + torch.rand(n, 1, 2, generator=g) * 70).requires_grad_(True)
    widths = torch.full((n,), 2.5, requires_grad=True)
    return StrokeBatch(points, torch.arange(n), widths, torch.full((n,), 0.8), torch.rand(n, 3, generator=g))


def test_rasterizing_several_images_at_once_matches_one_call_per_image():
    one, two = _strokes(5, 0), _strokes(7, 1)
    background = torch.rand(3, SIZE, SIZE)
    points = torch.cat([one.points, two.points]).detach().requires_grad_(True)
    both = StrokeBatch(
        points,
        torch.arange(12),
        torch.cat([one.widths, two.widths]).detach(),
        torch.cat([one.opacities, two.opacities]),
        torch.cat([one.colors, two.colors]),
    )
    images = rasterize_images(both, torch.tensor([0] * 5 + [1] * 7), 2, SIZE, SIZE, background=background)
    alone = [rasterize(b, SIZE, SIZE, background=background) for b in (one, two)]
    assert images.shape == (2, 3, SIZE, SIZE)
    for image, single in zip(images, alone):
        torch.testing.assert_close(image, single)
    # Each stroke's gradient is the one it gets alone.
    weights = torch.rand(2, 3, SIZE, SIZE, generator=torch.Generator().manual_seed(2))
    (images * weights).sum().backward()
    for weight, single in zip(weights, alone):
        (single * weight).sum().backward()
    torch.testing.assert_close(points.grad, torch.cat([one.points.grad, two.points.grad]))


def test_ink_past_an_images_edge_never_spills_into_the_next():
    # A thick stroke along image 0's bottom edge: image 1's top rows must stay white.
    points = torch.tensor([[[10.0, SIZE - 1.0], [40.0, SIZE - 1.0], [60.0, SIZE + 2.0], [90.0, SIZE + 3.0]]])
    batch = StrokeBatch(points, torch.arange(1), torch.tensor([8.0]), torch.tensor([1.0]), torch.zeros(1, 3))
    images = rasterize_images(batch, torch.tensor([0]), 2, SIZE, SIZE)
    assert images[0, :, -2:].min() < 0.1
    assert torch.equal(images[1], torch.ones(3, SIZE, SIZE))


def test_bad_image_indices_are_refused():
    batch = _strokes(3, 0)
    with pytest.raises(InputError, match="image_of_stroke must lie"):
        rasterize_images(batch, torch.tensor([0, 1, 2]), 2, SIZE, SIZE)


@pytest.fixture(scope="module")
def scene():
    return line_scene()


def test_each_candidate_is_the_run_of_its_seed_alone(scene):
    _, maps, background = scene
    config = S.Stage1Config(num_strokes=6, iterations=25, seed=7)
    together = S.optimize_candidates(maps, background, config, 3, input_width_px=2.5)
    assert len(together) == 3
    for k, candidate in enumerate(together):
        alone = S.optimize_strokes(maps, background, S.Stage1Config(num_strokes=6, iterations=25, seed=7 + k),
                                   input_width_px=2.5)  # fmt: skip
        torch.testing.assert_close(candidate.batch.points, alone.batch.points, atol=1e-3, rtol=0)
        torch.testing.assert_close(candidate.batch.widths, alone.batch.widths, atol=1e-4, rtol=0)
    assert not torch.allclose(together[0].batch.points, together[1].batch.points)


def test_candidates_past_the_stroke_limit_run_in_several_batches(scene, monkeypatch):
    _, maps, background = scene
    config = S.Stage1Config(num_strokes=4, iterations=5, seed=1)
    one_batch = S.optimize_candidates(maps, background, config, 3, input_width_px=2.5)
    monkeypatch.setattr(S, "MAX_STROKES", 8)  # two candidates a batch
    split = S.optimize_candidates(maps, background, config, 3, input_width_px=2.5)
    assert len(split) == 3
    assert split[0].loss_curve is split[1].loss_curve and split[2].loss_curve is not split[0].loss_curve
    for a, b in zip(one_batch, split):
        torch.testing.assert_close(a.batch.points, b.batch.points, atol=1e-4, rtol=0)


def test_a_custom_fit_is_applied_to_each_candidate_image(scene):
    _, maps, background = scene
    seen = []

    def fit(image, points):
        seen.append((tuple(image.shape), tuple(points.shape)))
        return image.mean(), {"mean": float(image.detach().mean())}

    config = S.Stage1Config(num_strokes=3, iterations=2)
    S.optimize_candidates(maps, background, config, 2, input_width_px=2.5, loss_fn=fit)
    assert seen == [((3, SIZE, SIZE), (3, 4, 2))] * 4


def test_the_score_rewards_the_guides_line_and_penalises_redraw_then_a_foreign_style(scene):
    vertical, maps, _ = scene
    base = Sketch(ViewBox(0, 0, SIZE, SIZE), [vertical])
    canvas = CanvasTransform.fit(base.viewbox, SIZE)

    def score(*strokes):
        done = base.with_generated(strokes)
        return score_candidate(done, base, maps, canvas)

    on_guide = score(line([[36, 50], [84, 50]]))
    elsewhere = score(line([[40, 80], [88, 80]]))
    redrawn = score(line([[30, 12], [30, 84]]), line([[36, 50], [84, 50]]))
    thick = score(line([[36, 50], [84, 50]], width=8.0))
    assert on_guide.guide_f1 > 0.8 and on_guide.redraw == 0.0 and on_guide.style_distance < 0.05
    assert elsewhere.guide_f1 < 0.2
    assert redrawn.redraw > 0.3 and redrawn.score < on_guide.score
    assert thick.style_distance > 0.2  # a quarter of log(8 / 2.5)
    assert score() == CandidateScore(0.0, 0.0, 0.0)
    assert ranked([elsewhere, on_guide, redrawn]) == [1, 2, 0]
    # The style distance breaks a tie in the shares.
    tied = CandidateScore(on_guide.guide_f1, 0.0, thick.style_distance)
    assert ranked([tied, on_guide]) == [1, 0]


@pytest.fixture(scope="module")
def three():
    pipeline = SketchPipeline.from_names(preset="fast", iterations=20, seed=4)
    return pipeline(read_svg(HOUSE), PROMPT, candidates=3)


def test_the_pipeline_returns_the_best_and_the_others_ranked(three):
    table = three.report.candidates
    assert [c["rank"] for c in table] == [1, 2, 3]
    assert sorted(c["seed"] for c in table) == [4, 5, 6]
    assert [c["score"] for c in table] == sorted((c["score"] for c in table), reverse=True)
    assert [a.rank for a in three.alternatives] == [2, 3]
    assert [a.seed for a in three.alternatives] == [c["seed"] for c in table[1:]]
    assert table[0]["strokes"] == len(three.sketch.generated_strokes)
    for alternative in three.alternatives:
        assert alternative.sketch.generated_strokes
        assert alternative.sketch.input_strokes == three.sketch.input_strokes  # the input, untouched
    assert "ranking" in three.report.timings_s


def test_the_first_candidate_is_the_run_of_the_seed_alone():
    # The others share its guide (made from the run's seed); only stage 1 starts elsewhere.
    config = {"preset": "fast", "iterations": 20, "style_stage": False, "seed": 4}
    batched = SketchPipeline.from_names(**config)(read_svg(HOUSE), PROMPT, candidates=2)
    by_seed = {
        batched.report.candidates[0]["seed"]: batched.sketch,
        batched.alternatives[0].seed: batched.alternatives[0].sketch,
    }
    first = by_seed[4]
    alone = SketchPipeline.from_names(**config)(read_svg(HOUSE), PROMPT)
    assert len(first.generated_strokes) == len(alone.sketch.generated_strokes)
    for a, b in zip(first.generated_strokes, alone.sketch.generated_strokes):
        np.testing.assert_allclose(a.segments, b.segments, atol=0.05)


def test_one_candidate_reports_no_ranking():
    result = SketchPipeline.from_names(preset="fast", iterations=3)(read_svg(HOUSE), PROMPT)
    assert result.report.candidates is None and result.alternatives == ()


def test_the_cli_writes_each_candidate_and_names_the_best(tmp_path):
    runner = CliRunner()
    out, report = tmp_path / "out.svg", tmp_path / "run.json"
    args = ["complete", str(HOUSE), "-p", PROMPT, "-o", str(out), "--preset", "fast", "--iterations", "10", "-q"]
    done = runner.invoke(app, [*args, "--candidates", "3", "--report", str(report)])
    assert done.exit_code == 0, done.output
    assert "best of 3 candidates" in " ".join(done.output.split())
    files = [out, tmp_path / "out.2.svg", tmp_path / "out.3.svg"]
    assert all(read_svg(f).generated_strokes for f in files)
    table = json.loads(report.read_text())["candidates"]
    assert [c["rank"] for c in table] == [1, 2, 3]
    assert json.loads(report.read_text())["outputs"][:3] == [str(f) for f in files]


def test_the_cli_refuses_a_bad_count_or_a_candidate_file_over_the_input(tmp_path):
    runner = CliRunner()
    source = tmp_path / "in.2.svg"
    source.write_bytes(HOUSE.read_bytes())
    args = ["complete", str(source), "-p", PROMPT, "--preset", "fast", "--iterations", "2", "-q"]
    zero = runner.invoke(app, [*args, "-o", str(tmp_path / "x.svg"), "--candidates", "0"])
    assert zero.exit_code == 2 and "candidates" in zero.output and "Traceback" not in zero.output
    over = runner.invoke(app, [*args, "-o", str(tmp_path / "in.svg"), "--candidates", "2"])
    assert over.exit_code == 2 and "in.2.svg" in " ".join(over.output.split())
    assert source.read_bytes() == HOUSE.read_bytes() and not (tmp_path / "in.svg").exists()


def test_the_eval_summary_counts_the_runs_whose_best_beats_the_median():
    def run(case, f1s):
        table = [{"rank": i + 1, "f1": f, "f1_strict": f / 2, "chamfer": 0.1} for i, f in enumerate(f1s)]
        return {"case": case, "setup": "full", "variant": None, "ok": True, "scores": {"candidates": table}}

    results = {"runs": [run("a", [0.9, 0.5, 0.7]), run("b", [0.2, 0.6, 0.4]), run("c", [0.5, 0.5, 0.5])]}
    summary = candidate_ranking(results)
    assert summary["runs"] == 3
    assert summary["best_at_least_median"] == {"f1": 2, "f1_strict": 2}
    assert summary["per_case"]["b"]["f1"]["median"] == 0.4
    assert candidate_ranking({"runs": [run("a", [0.5])] * 0}) is None


@pytest.mark.slow
def test_the_candidates_benchmark_prints_both_timings_and_their_ratio():
    done = CliRunner().invoke(
        app, ["bench", "complete", "--preset", "fast", "--candidates", "2", "--repeats", "1", "--json"]
    )
    assert done.exit_code == 0, done.output
    numbers = json.loads(done.stdout)
    assert numbers["candidates"] == 2 and numbers["one_s"] > 0 and numbers["candidates_s"] > 0
    assert numbers["ratio"] == pytest.approx(numbers["candidates_s"] / numbers["one_s"], abs=0.02)


def test_stage_2_sends_previews_of_the_first_candidate_round_by_round():
    events = []
    pipeline = SketchPipeline.from_names(preset="fast", iterations=5)
    result = pipeline(read_svg(HOUSE), PROMPT, on_event=events.append, candidates=2)
    stage2 = [e for e in events if e.stage == "stage2"]
    shown = [e for e in stage2 if e.preview is not None]
    rounds = len(result.report.stage2["rounds"]) if result.report.candidates[0]["seed"] == 0 else None
    assert shown and all(e.step < pipeline.config.stage2.max_rounds + 1 for e in shown)  # candidate 0's steps
    assert len(shown) <= pipeline.config.stage2.max_rounds + 1
    assert rounds is None or len(shown) == rounds + 1  # each round's start, then the result
    assert max(e.total for e in stage2) == 2 * pipeline.config.stage2.max_rounds

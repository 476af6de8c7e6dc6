"""The end of a run: its report (``CompletionReport``) and its result, from the run's state."""

from __future__ import annotations

import dataclasses
import platform
import time
from typing import Any

import numpy as np
import torch

from autosketch import __version__
from autosketch.adjust.api import with_unclipped_input
from autosketch.optimize.stage1 import candidate_seed
from autosketch.pipeline.events import Candidate, CompletionResult
from autosketch.pipeline.steps import Run
from autosketch.raster.preview import ink_mask, render_sketch
from autosketch.run_report import CompletionReport
from autosketch.sketch import Sketch


def run_result(run: Run, guide_name: str, transcript: list[dict[str, Any]], critic_choice: str,
               engine: dict[str, Any]) -> CompletionResult:  # fmt: skip
    """Step 7: the best candidate, the others, and the report of ``run``.

    Args:
        guide_name: the guide's name; transcript: the critic's exchanges in this run;
        critic_choice: how the critic was chosen; engine: ``EngineUse.as_dict()``.
    """
    assert run.guide_result is not None  # every step ran
    best = run.order[0]
    completed = run.styled[best].sketch
    alternatives = tuple(
        Candidate(with_unclipped_input(run.styled[k].sketch, run.document), candidate_seed(run.config.seed, k), rank,
                  run.scores[k])
        for rank, k in enumerate(run.order[1:], 2)
    )  # fmt: skip
    report = CompletionReport(
        autosketch=__version__,
        prompt=run.prompt,
        augmented_prompt=run.augmented_prompt,
        style_description=run.style_description,
        config=dataclasses.asdict(run.config),
        canvas={"height": run.canvas.height, "width": run.canvas.width, "scale": run.canvas.scale},
        input={"strokes": len(run.sketch.input_strokes), "style": run.line,
               **({"blank": run.blank.as_dict()} if run.blank is not None else {})},
        guide={"name": guide_name, **run.guide_result.details},
        plan=run.plan,
        stage1=_stage1_report(run, best),
        stage2=run.styled[best].report,
        critic_transcript=transcript,
        timings_s=_timings(run, best),
        machine={"python": platform.python_version(), "torch": torch.__version__, "threads": torch.get_num_threads()},
        critic_choice=critic_choice,
        region=None if run.area is None or run.inside is None
        else {**run.area.as_dict(), "inside_share": _inside_share(completed, run.sketch, run.inside)},
        candidates=_candidates_report(run) if run.scores else None,
        engine=engine,
    )  # fmt: skip
    return CompletionResult(with_unclipped_input(completed, run.document), run.guide_result.image, report, alternatives)


def _stage1_report(run: Run, best: int) -> dict[str, Any]:
    stage1 = run.stage1[best]
    return {
        "strokes_optimised": run.config.stage1.num_strokes,
        "strokes_kept": stage1.batch.num_strokes,
        "dropped": stage1.dropped,
        "loss_curve": [round(v, 6) for v in stage1.loss_curve],
    }


def _timings(run: Run, best: int) -> dict[str, float]:
    seconds = {
        "augment": run.timings["augment"],
        "guide": run.timings["guide"],
        "stage1": run.stage1[best].seconds,
        "stage2": run.timings["stage2"],
        **({"ranking": run.timings["ranking"]} if "ranking" in run.timings else {}),
        "total": time.perf_counter() - run.started,
    }
    return {name: round(value, 3) for name, value in seconds.items()}


def _candidates_report(run: Run) -> list[dict[str, Any]]:
    return [
        {"rank": rank, "seed": candidate_seed(run.config.seed, k), "strokes": len(run.styled[k].sketch.generated_strokes),
         **run.scores[k].as_dict()}
        for rank, k in enumerate(run.order, 1)
    ]  # fmt: skip


def _inside_share(sketch: Sketch, before: Sketch, inside: np.ndarray) -> float | None:
    """The share of the ink of the strokes ``sketch`` adds to ``before`` that lies inside
    the region (None without new ink)."""
    new_only = Sketch(sketch.viewbox, sketch.generated_strokes[len(before.generated_strokes) :])
    if not new_only.strokes:
        return None
    height, width = inside.shape
    ink = ink_mask(render_sketch(new_only, max(height, width)))
    ink = ink[:height, :width]
    return round(float((ink & inside).sum() / max(int(ink.sum()), 1)), 4)

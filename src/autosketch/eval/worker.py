"""One eval run in a worker process: its spec, its backends and config, completing and scoring it.

Each run records its scores, the pipeline's timings per stage and ``peak_rss_mb``: the
worker's peak resident memory during that run (reset before it through Linux
``clear_refs``; elsewhere the process's peak so far), without the stage-2 sandbox's child
processes. Workers warm up once (``init_worker``: a tiny completion) so no run pays
first-call costs. ``run_one`` never raises: a failed run records its error.
"""

from __future__ import annotations

import dataclasses
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from autosketch.backends import DEFAULT_CRITIC
from autosketch.critic.registry import NO_CRITIC
from autosketch.errors import AutosketchError, InputError, one_line
from autosketch.eval.cases import Case
from autosketch.eval.register import guide_shift
from autosketch.eval.scoring import score_svg_text
from autosketch.sketch import Sketch

# Lines of a traceback kept in a failed run's record.
TRACEBACK_LINES = 12
# The warm-up completion (``init_worker``): just enough to load and run every stage once.
WARM_UP_STROKES, WARM_UP_ITERATIONS = 4, 3


@dataclass(frozen=True)
class EvalSettings:
    """How every run is set up (the same for all set-ups, so they compare).

    Attributes:
        preset: the completion preset (``paper``, ``default``, ``fast``).
        seed: fixes every random choice of every run.
        critic: the critic of the set-ups with a style stage: "analytic", a VLM
            (``autosketch.critic.make_critic`` names) or "none" (no style stage at all).
        guide: the guide of cases without ``guide.png`` (and of all cases when
            ``case_guides`` is False).
        case_guides: use each case's ``guide.png`` through the image guide.
        iterations, strokes: stage-1 overrides of the preset (None: the preset's).
        threads: torch threads per worker process.
        heldout_region: when given, each run's region (``--region``) is the box of the
            case's held-out strokes widened by this fraction of the canvas's longer side.
        candidates: candidate completions per run (``--candidates``); with more than
            one, the run scores the best and records every candidate's held-out scores.
    """

    preset: str = "default"
    seed: int = 0
    critic: str = DEFAULT_CRITIC
    guide: str = "auto"
    case_guides: bool = True
    iterations: int | None = None
    strokes: int | None = None
    threads: int = 1
    heldout_region: float | None = None
    candidates: int = 1


@dataclass(frozen=True)
class RunSpec:
    """One run: ``setup`` is an ablation name; ``variant`` a variant name or None."""

    case: Case
    setup: str
    variant: str | None
    settings: EvalSettings

    @property
    def label(self) -> str:
        return f"{self.case.id}/{self.run_name}"

    @property
    def run_name(self) -> str:
        return f"variant-{self.variant}" if self.variant else self.setup

    @property
    def partial_path(self) -> Path:
        return self.case.variants[self.variant] if self.variant else self.case.partial


def run_backends(spec: RunSpec, with_critic: bool, shift: tuple[float, float] = (0.0, 0.0)):
    """The run's backends (``backends.backend_configs``): the case's ``guide.png`` moved by
    ``shift`` (``ImageGuide``'s ``shift``) or the settings' guide, and the settings' critic
    when the set-up has one (else none)."""
    from autosketch.backends import backend_configs

    settings = spec.settings
    critic = settings.critic if with_critic else NO_CRITIC
    if settings.case_guides and spec.case.guide is not None:
        return backend_configs("image", critic, path=spec.case.guide, shift=shift)
    return backend_configs(settings.guide, critic)


def variant_guide_shift(spec: RunSpec, variant: Sketch) -> tuple[float, float]:
    """The shift that lines the case's guide up with a variant's input (``register``).

    (0.0, 0.0) for plain runs and for runs without the case's guide.
    """
    from autosketch.svg import read_svg

    if spec.variant is None or not (spec.settings.case_guides and spec.case.guide is not None):
        return 0.0, 0.0
    return guide_shift(read_svg(spec.case.partial), variant)


def guide_label(case: Case, settings: EvalSettings) -> str:
    """Which guide a case's runs use, in words for the report."""
    if settings.case_guides and case.guide is not None:
        return "image (guide.png)"
    return settings.guide


def run_config(spec: RunSpec):
    """The ``CompletionConfig`` of a run and whether it gets the critic."""
    from autosketch.eval.ablations import configure
    from autosketch.pipeline import preset

    settings = spec.settings
    base = dataclasses.replace(preset(settings.preset), seed=settings.seed).with_overrides(
        iterations=settings.iterations, num_strokes=settings.strokes
    )
    return configure(spec.setup, base, settings.critic)


def _reset_peak_rss() -> bool:
    """Reset this process's peak RSS (Linux ``clear_refs``); False where that is impossible."""
    try:
        with open("/proc/self/clear_refs", "w") as handle:
            handle.write("5")
        return True
    except OSError:
        return False


def _peak_rss_mb() -> float:
    try:
        with open("/proc/self/status") as handle:
            for line in handle:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1e3
    except OSError:
        pass
    from autosketch.bench.complete import peak_rss_mb

    return peak_rss_mb()


def failure_record(exc: BaseException) -> dict[str, Any]:
    """``ok: False`` and the error as one line; the last traceback lines too when it is not one of ours."""
    message = one_line(f"{type(exc).__name__}: {exc}")
    record: dict[str, Any] = {"ok": False, "error": message}
    if not isinstance(exc, AutosketchError):
        record["traceback"] = traceback.format_exc().strip().splitlines()[-TRACEBACK_LINES:]
    return record


def run_one(spec: RunSpec) -> dict[str, Any]:
    """Run and score one (case, set-up); never raises (a failure is recorded)."""
    started = time.perf_counter()
    per_run_peak = _reset_peak_rss()
    record: dict[str, Any] = {"case": spec.case.id, "setup": spec.setup, "variant": spec.variant, "run": spec.run_name}
    try:
        record.update(_complete_and_score(spec))
        record["ok"] = True
    except Exception as exc:  # noqa: BLE001 - any failure of one run is recorded; the rest go on
        record.update(failure_record(exc))
    record["task_s"] = round(time.perf_counter() - started, 3)
    record["peak_rss_mb"] = round(_peak_rss_mb(), 1)
    record["peak_rss_scope"] = "run" if per_run_peak else "process"
    return record


def _complete_and_score(spec: RunSpec) -> dict[str, Any]:
    import torch

    from autosketch.pipeline import SketchPipeline
    from autosketch.svg import read_svg, svg_text

    case = spec.case
    if case.problem:
        raise InputError(case.problem)
    partial = read_svg(spec.partial_path)
    heldout = read_svg(case.heldout) if case.heldout is not None else None
    config, with_critic = run_config(spec)
    shift = variant_guide_shift(spec, partial)
    pipeline = SketchPipeline.from_configs(run_backends(spec, with_critic, shift), config)
    margin = spec.settings.heldout_region
    region = heldout_box(heldout, margin) if margin is not None and heldout is not None else None
    result = pipeline(partial, case.prompt, region=region, candidates=spec.settings.candidates)
    svg = svg_text(result.sketch)
    scores = score_svg_text(partial, heldout, svg)
    if result.report.region is not None:
        scores["region_inside"] = result.report.region["inside_share"]
    if result.report.candidates:
        scores["candidates"] = candidate_scores(partial, heldout, result, scores)
    report = result.report
    guide = np.round(np.clip(result.guide_image, 0.0, 1.0) * 255).astype(np.uint8)
    return {
        "scores": scores,
        "guide_shift": [round(v * side, 3) for v, side in zip(shift, (partial.viewbox.width, partial.viewbox.height))],
        "timings_s": report.timings_s,
        "augmented_prompt": report.augmented_prompt,
        "stage2": stage2_summary(report.stage2),
        "threads": torch.get_num_threads(),
        "svg": svg,
        "report": report.as_dict(),
        "guide_image": guide,
    }


# The held-out scores recorded for each candidate of a run with several.
CANDIDATE_SCORES = ("f1", "f1_strict", "chamfer")


def candidate_scores(
    partial: Sketch, heldout: Sketch | None, result: Any, best: dict[str, Any]
) -> list[dict[str, Any]]:
    """Each candidate's ranking (``report.candidates``) with its held-out scores, best first."""
    from autosketch.svg import svg_text

    sketches = [None, *(c.sketch for c in result.alternatives)]
    out = []
    for entry, sketch in zip(result.report.candidates, sketches):
        scores = best if sketch is None else score_svg_text(partial, heldout, svg_text(sketch))
        out.append({**entry, **{name: scores[name] for name in CANDIDATE_SCORES}})
    return out


def heldout_box(heldout: Any, margin: float) -> tuple[float, float, float, float]:
    """The box (x0, y0, x1, y1) of the held-out strokes, widened by ``margin`` of the
    canvas's longer side."""
    points = np.concatenate([s.points() for s in heldout.strokes])
    pad = margin * max(heldout.viewbox.width, heldout.viewbox.height)
    (x0, y0), (x1, y1) = points.min(axis=0) - pad, points.max(axis=0) + pad
    return (float(x0), float(y0), float(x1), float(y1))


def stage2_summary(stage2: dict[str, Any]) -> dict[str, Any]:
    """The pipeline's stage-2 report without its bulky rounds: how many ran, changed, failed."""
    rounds = stage2.get("rounds") or []
    errors = [r["error"] for r in rounds if isinstance(r, dict) and r.get("error")]
    changed = sum(bool(isinstance(r, dict) and (r.get("outcome") or {}).get("changed")) for r in rounds)
    summary = {k: v for k, v in stage2.items() if k != "rounds"}
    return summary | {
        "n_rounds": len(rounds),
        "changed_rounds": changed,
        "failed_rounds": len(errors),
        "first_error": errors[0][:300] if errors else None,
    }


def init_worker(threads: int, critic: str) -> None:
    """Set the worker's torch threads and warm it up, so no run pays first-call costs.

    The warm-up completes the bundled example once (a few strokes and steps, with the
    offline doodle guide matching names word for word, and the critic when the runs have
    one) on an engine of its own; lazy imports and first-call set-up then do not land in
    the first real run's timings. A failing warm-up is ignored: the runs report.
    """
    import torch

    torch.set_num_threads(threads)
    try:
        from autosketch.examples import example_path, example_prompt
        from autosketch.pipeline import SketchPipeline
        from autosketch.svg import read_svg, svg_text

        # The analytic critic stands in for any critic: a warm-up never calls a VLM.
        warm = DEFAULT_CRITIC if critic != NO_CRITIC else NO_CRITIC
        pipeline = SketchPipeline.from_names(guide="doodle", critic=warm, preset="fast", semantic=False,
                                             use_cache=False, strokes=WARM_UP_STROKES, iterations=WARM_UP_ITERATIONS)  # fmt: skip
        svg_text(pipeline(read_svg(example_path("house")), example_prompt("house")).sketch)
    except Exception:  # noqa: BLE001 - the warm-up only saves time; real failures show in the runs
        pass

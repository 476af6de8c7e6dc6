"""The flow's steps, each a function of the run's own state (``Run``) and the engine's parts.

``SketchPipeline.__call__`` calls them in order; each reads what the ones before it wrote
on the ``Run`` and adds its own result. Nothing here keeps anything between runs.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch

from autosketch.adjust import jails
from autosketch.candidates import CandidateScore, ranked, score_candidate
from autosketch.critic.base import Critic, StyleRequest
from autosketch.errors import InputError
from autosketch.guide.base import Guide, GuideRequest, GuideResult
from autosketch.guide.plan import make_plan
from autosketch.optimize.crossing import polyline_tangents
from autosketch.optimize.maps import CompletionMaps, completion_maps
from autosketch.optimize.stage1 import Stage1Event, optimize_candidates
from autosketch.pipeline.config import CompletionConfig
from autosketch.pipeline.events import ProgressEvent
from autosketch.pipeline.style_stage import StyleCritics, Styled, style_candidate
from autosketch.raster.canvas import CanvasTransform
from autosketch.raster.preview import encode_png, ink_mask, ink_threshold, render_sketch
from autosketch.region import Region
from autosketch.sketch import Sketch
from autosketch.style.spec import StyleSpec

# Spacing (px) of the points along existing strokes that the overlap penalty keeps off.
CENTERLINE_STEP_PX = 0.5
# The fixed prompt augmentation of earlier SDS methods (the paper's ablation).
FIXED_AUGMENTATION = "non-photorealistic styles"
# Joins a style description to the prompt ("drawn" also ends the clip-art guide's parsing).
AUGMENTATION_JOIN = ", drawn in"
# Longer side (px) of the render a critic sees when it describes the input's style.
STYLE_RENDER_SIZE = 512


@dataclass(eq=False)
class Run:
    """One run's state: what it was given, then what each step made (None until it ran).

    Attributes:
        document: the sketch as given; sketch: its part on the canvas (what the steps see).
        blank: a blank canvas's style (``checks.check_inputs``), else None.
        emit: the run's progress callback.
        timings: seconds of each step, by the report's names.
    """

    document: Sketch
    sketch: Sketch
    prompt: str
    config: CompletionConfig
    candidates: int
    area: Region | None
    blank: StyleSpec | None
    emit: Callable[[ProgressEvent], None]
    started: float = field(default_factory=time.perf_counter)
    timings: dict[str, float] = field(default_factory=dict)
    canvas: Any = None  # CanvasTransform
    line: dict[str, Any] = field(default_factory=dict)  # the input's width_px, opacity, color
    input_render: Any = None  # (H, W, 3) floats
    mask: Any = None  # (H, W) bool: input ink
    inside: Any = None  # (H, W) bool: the region, or None
    augmented_prompt: str = ""
    style_description: str | None = None
    guide_result: GuideResult | None = None
    plan: dict[str, Any] | None = None
    maps: CompletionMaps | None = None
    stage1: list[Any] = field(default_factory=list)  # one stage-1 run per candidate
    styled: list[Styled] = field(default_factory=list)
    scores: list[CandidateScore] = field(default_factory=list)
    order: list[int] = field(default_factory=lambda: [0])


def prepare_canvas(run: Run) -> None:
    """Step 1: the optimisation canvas, the input's render, ink mask, line style and region."""
    config = run.config
    torch.manual_seed(config.seed)
    run.canvas = CanvasTransform.fit(run.sketch.viewbox, config.canvas_size)
    run.line = _input_style(run.sketch, run.canvas) if run.blank is None else _spec_style(run.blank, run.canvas)
    run.input_render = render_sketch(run.sketch, config.canvas_size)
    run.mask = ink_mask(run.input_render)
    if run.area is not None:
        run.inside = _region_pixels(run.area, run.canvas, run.mask, run.line["width_px"])


def augment_prompt(run: Run, critic: Critic | None) -> None:
    """Step 2 (stage 1a): the prompt plus a description of the input's style (a blank canvas's: its style's)."""
    started = time.perf_counter()
    prompt, mode = run.prompt.strip(), run.config.augmentation
    description: str | None = None
    if run.blank is not None and mode != "none":
        description = run.blank.describe(run.sketch.viewbox.diagonal)
    elif mode == "fixed":
        description = FIXED_AUGMENTATION
    elif mode == "critic" and critic is not None:
        png = encode_png(render_sketch(run.sketch, STYLE_RENDER_SIZE))
        description = critic.describe_style(StyleRequest(run.sketch, png, prompt)).strip() or None
    run.augmented_prompt = f"{prompt}{AUGMENTATION_JOIN} {description}" if description else prompt
    run.style_description = description
    run.timings["augment"] = time.perf_counter() - started


def make_guide(run: Run, guide: Guide) -> None:
    """Step 3: the plan and the guidance image."""
    run.emit(ProgressEvent("guide", 0, 1, style_description=run.style_description))
    started = time.perf_counter()
    plan = make_plan(run.prompt, run.mask, run.inside)
    request = GuideRequest(run.augmented_prompt, run.input_render, run.mask, seed=run.config.seed, region=run.inside,
                           plan=plan, sketch=run.sketch, line_width_px=run.line["width_px"])  # fmt: skip
    run.guide_result = guide.generate(request)
    run.plan = (run.guide_result.plan or plan).as_dict(run.canvas.to_user)
    run.timings["guide"] = time.perf_counter() - started
    run.emit(ProgressEvent("guide", 1, 1, plan=run.plan))


def fit_strokes(run: Run, fit_loss: Callable[..., Any] | None) -> None:
    """Step 4 (stage 1): the maps of the guide and the input, then strokes fitted to them,
    every candidate together."""
    config, canvas, sketch, line = run.config, run.canvas, run.sketch, run.line
    assert run.guide_result is not None  # make_guide ran
    lines = [canvas.to_pixels(s.resample(CENTERLINE_STEP_PX / canvas.scale)) for s in sketch.strokes]
    centerlines = np.concatenate([np.zeros((0, 2))] + lines)
    tangents = np.concatenate([np.zeros((0, 2))] + [polyline_tangents(line) for line in lines])
    run.maps = completion_maps(
        run.guide_result.image,
        run.input_render,
        input_centerlines=centerlines,
        input_tangents=tangents,
        input_half_width_px=line["width_px"] / 2,
        input_aware=config.stage1.input_aware,
        clearance_px=config.stage1.guide_clearance_frac * config.canvas_size,
        line_width_px=line["width_px"] if config.stage1.thin_guide else None,
        region=run.inside,
        ink_threshold=ink_threshold(run.input_render),  # a pale hand's lines, and the guide's copies of them
    )
    background = torch.from_numpy(np.ascontiguousarray(run.input_render.transpose(2, 0, 1)))
    loss_fn = fit_loss(run.maps, run.guide_result.image) if fit_loss else None

    def forward(event: Stage1Event) -> None:
        preview = None if event.batch is None else sketch.with_generated(event.batch.to_strokes(canvas))
        run.emit(ProgressEvent("stage1", event.step, event.total, event.loss, preview))

    run.stage1 = optimize_candidates(
        run.maps,
        background,
        dataclasses.replace(config.stage1, seed=config.seed),
        run.candidates,
        input_width_px=line["width_px"],
        input_opacity=line["opacity"],
        color=line["color"],
        loss_fn=loss_fn,
        on_event=forward,
    )


def style_candidates(run: Run, critics: StyleCritics) -> None:
    """Step 5 (stage 2): each candidate restyled by the critic (a blank canvas: given its style).

    Each candidate runs in a thread of its own: most of a round is spent waiting on its
    sandbox process (or a VLM's answer), so candidates overlap those waits. Only this (the
    calling) thread can catch SIGTERM, so it stops their sandboxes then.
    """
    on = run.config.style_stage
    critics = critics if on else StyleCritics(None)
    blank = run.blank if on else None
    count = len(run.stage1)

    def one(k: int) -> Styled:
        drawn = run.sketch.with_generated(run.stage1[k].batch.to_strokes(run.canvas))
        return style_candidate(drawn, run.augmented_prompt, critics, run.config.stage2, run.emit, k, count, blank)

    with jails.cleanup_on_signals(), ThreadPoolExecutor(max_workers=count) as pool:
        run.styled = list(pool.map(one, range(count)))
    run.timings["stage2"] = sum(done.seconds for done in run.styled)


def rank_candidates(run: Run) -> None:
    """Step 6: with several candidates, each one's score and their order (best first)."""
    if run.candidates == 1:
        return
    started = time.perf_counter()
    assert run.maps is not None  # fit_strokes ran
    run.scores = [score_candidate(done.sketch, run.sketch, run.maps, run.canvas) for done in run.styled]
    run.order = ranked(run.scores)
    run.timings["ranking"] = time.perf_counter() - started


def _input_style(sketch: Sketch, canvas: CanvasTransform) -> dict[str, Any]:
    strokes = sketch.input_strokes
    return {
        "width_px": float(np.median([s.width for s in strokes]) * canvas.scale),
        "opacity": float(np.median([s.opacity for s in strokes])),
        "color": tuple(float(c) for c in np.median(np.array([s.color for s in strokes]), axis=0)),
    }


def _spec_style(spec: StyleSpec, canvas: CanvasTransform) -> dict[str, Any]:
    """``_input_style``'s numbers for a blank canvas: its style's."""
    return {"width_px": spec.width * canvas.scale, "opacity": spec.opacity, "color": spec.color}


def _region_pixels(region: Region, canvas: CanvasTransform, ink: np.ndarray, width_px: float) -> np.ndarray:
    """The region on the canvas, (H, W) bool.

    Raises:
        InputError: it misses the canvas, or the drawing's ink (widened by one line width
            on each side, where no new line can go) covers all of it.
    """
    inside = region.pixels(canvas)
    from scipy.ndimage import binary_dilation

    covered = binary_dilation(ink, iterations=max(1, round(width_px)))
    if not (inside & ~covered).any():
        raise InputError(
            f"the region {region.describe()} is all covered by the drawing's ink; give one with empty space"
        )
    return inside

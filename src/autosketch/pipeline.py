"""``SketchPipeline``: the stages wired together, presets, progress events, the run report."""

from __future__ import annotations

import dataclasses
import platform
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from autosketch import __version__
from autosketch.adjust import jails
from autosketch.adjust.api import is_adjustable, with_unclipped_input
from autosketch.adjust.consolidate import consolidate_sketch
from autosketch.adjust.loop import Stage2Config, adjust_style
from autosketch.candidates import CandidateScore, ranked, score_candidate
from autosketch.critic.base import Critic, StyleRequest
from autosketch.errors import EmptySketchError, InputError
from autosketch.guide.base import Guide, GuideRequest
from autosketch.guide.plan import make_plan
from autosketch.limits import (
    MAX_CANDIDATES,
    MAX_INPUT_SEGMENTS,
    MAX_INPUT_STROKES,
    MAX_PROMPT_CHARS,
    MAX_RENDER_SIZE,
    MAX_SEED,
    check_range,
)
from autosketch.optimize.maps import completion_maps
from autosketch.optimize.stage1 import Stage1Config, Stage1Event, candidate_seed, optimize_candidates
from autosketch.raster.canvas import CanvasTransform
from autosketch.raster.preview import encode_png, render_sketch
from autosketch.region import Region
from autosketch.run_report import CompletionReport
from autosketch.sketch import Sketch
from autosketch.style.spec import StyleSpec

if TYPE_CHECKING:
    from autosketch.backends import BackendConfigs

# A pixel counts as input ink in the guide request's mask above this darkness.
INPUT_MASK_THRESHOLD = 0.25
# Spacing (px) of the points along existing strokes that the overlap penalty keeps off.
CENTERLINE_STEP_PX = 0.5
# The fixed prompt augmentation of earlier SDS methods (the paper's ablation).
FIXED_AUGMENTATION = "non-photorealistic styles"
# Joins a style description to the prompt ("drawn" also ends the clip-art guide's parsing).
AUGMENTATION_JOIN = ", drawn in"
# Longer side (px) of the render a critic sees when it describes the input's style.
STYLE_RENDER_SIZE = 512
# Narrowest median input line (px on the optimisation canvas) stage 1 can match: a line
# of width w < 1 px covers its pixels by w (see raster.soft), so below one 8-bit grey
# level the input draws nothing the guide, the masks or the fit can see.
MIN_VISIBLE_WIDTH_PX = 1 / 255


@dataclass(frozen=True)
class CompletionConfig:
    """How a completion runs. ``canvas_size`` is the optimisation canvas's longer side (px)."""

    canvas_size: int = 256
    stage1: Stage1Config = field(default_factory=Stage1Config)
    stage2: Stage2Config = field(default_factory=Stage2Config)
    style_stage: bool = True  # False: the paper's "first stage only" ablation
    augmentation: str = "critic"  # "critic" (the critic's style description), "fixed" or "none"
    seed: int = 0

    def __post_init__(self) -> None:
        if self.augmentation not in ("critic", "fixed", "none"):
            raise InputError(f"augmentation must be 'critic', 'fixed' or 'none', got {self.augmentation!r}")
        check_range("canvas_size", self.canvas_size, 1, MAX_RENDER_SIZE)
        check_range("seed", self.seed, 0, MAX_SEED)

    def with_overrides(self, **stage1_changes: Any) -> CompletionConfig:
        """A copy with some stage-1 knobs changed (None values are ignored)."""
        changes = {k: v for k, v in stage1_changes.items() if v is not None}
        return dataclasses.replace(self, stage1=dataclasses.replace(self.stage1, **changes))


# Presets are just configs. Timings for each are in the README (bench complete).
PRESETS: dict[str, CompletionConfig] = {
    # The paper's set-up: 512 strokes, 1000 iterations, CLIP's 224 px canvas.
    "paper": CompletionConfig(canvas_size=224, stage1=Stage1Config(num_strokes=512, iterations=1000)),
    # Good results on a 2-core CPU in under a minute.
    "default": CompletionConfig(canvas_size=256, stage1=Stage1Config(num_strokes=96, iterations=300)),
    # Interactive: a few seconds.
    "fast": CompletionConfig(canvas_size=192, stage1=Stage1Config(num_strokes=48, iterations=80, preview_every=20)),
}


def preset(name: str) -> CompletionConfig:
    """The named preset (``paper``, ``default`` or ``fast``)."""
    if name not in PRESETS:
        raise InputError(f"unknown preset {name!r}; choose one of: {', '.join(PRESETS)}")
    return PRESETS[name]


# The knobs ``completion_config`` takes on top of a preset (the CLI's options of the same names).
CONFIG_KNOBS = ("seed", "strokes", "iterations", "init", "overlap_penalty", "style_rounds", "consolidate",
                "style_stage", "fixed_augmentation")  # fmt: skip


def completion_config(
    preset_name: str = "default",
    *,
    seed: int = 0,
    strokes: int | None = None,
    iterations: int | None = None,
    init: str | None = None,
    overlap_penalty: bool | None = None,
    style_rounds: int | None = None,
    consolidate: bool | None = None,
    style_stage: bool = True,
    fixed_augmentation: bool = False,
) -> CompletionConfig:
    """A preset with some knobs changed (None keeps the preset's value).

    Args:
        strokes, iterations, init, overlap_penalty: stage 1's ``num_strokes``,
            ``iterations``, ``init`` ("importance" or "uniform") and ``overlap_penalty``.
        style_rounds, consolidate: stage 2's ``max_rounds`` and ``consolidate``.
        style_stage: False skips stage 2 (the paper's ablation).
        fixed_augmentation: augment the prompt with the fixed "non-photorealistic styles".
    """
    base = preset(preset_name)
    stage2 = dataclasses.replace(
        base.stage2,
        max_rounds=base.stage2.max_rounds if style_rounds is None else style_rounds,
        consolidate=base.stage2.consolidate if consolidate is None else consolidate,
    )
    config = dataclasses.replace(
        base,
        seed=seed,
        stage2=stage2,
        style_stage=style_stage,
        augmentation="fixed" if fixed_augmentation else "critic",
    )
    return config.with_overrides(num_strokes=strokes, iterations=iterations, init=init, overlap_penalty=overlap_penalty)


@dataclass(frozen=True, eq=False)
class ProgressEvent:
    """One progress report: ``stage`` is "guide", "stage1" or "stage2"; ``preview`` a partial
    result (stage 1's strokes every ``preview_every`` steps; stage 2's at each round);
    ``plan`` the plan as the guide filled it (``Plan.as_dict``, user units), on the
    guide's last event: the first thing a user can see of where the new strokes go."""

    stage: str
    step: int
    total: int
    loss: float | None = None
    preview: Sketch | None = None
    plan: dict[str, Any] | None = None


@dataclass(frozen=True, eq=False)
class Candidate:
    """One of several candidate completions: its sketch, seed, rank (1 = best) and score."""

    sketch: Sketch
    seed: int
    rank: int
    score: CandidateScore


@dataclass(frozen=True, eq=False)
class CompletionResult:
    """The completed sketch, the guidance image (H, W, 3) and the run report.

    With several candidates, ``sketch`` is the best one's and ``alternatives`` are the
    others, best first (``report.candidates`` lists every candidate's score).
    """

    sketch: Sketch
    guide_image: np.ndarray
    report: CompletionReport
    alternatives: tuple[Candidate, ...] = ()


@dataclass(frozen=True, eq=False)
class _Styled:
    """One candidate after stage 2: its sketch, stage 2's report and seconds."""

    sketch: Sketch
    report: dict[str, Any]
    seconds: float


def guard_summary(rounds: list[dict[str, Any]]) -> dict[str, Any]:
    """The shape guard over all rounds: strokes rolled back (and why), ink deleted."""
    rolled: list[dict[str, Any]] = []
    share = 0.0
    for number, record in enumerate(rounds, 1):
        guard = record.get("fallback", record).get("guard")
        if guard:
            rolled += [dict(entry, round=number) for entry in guard["rolled_back"]]
            share = guard["deleted_share"]
    return {"rolled_back": rolled, "deleted_share": share}


def check_prompt(prompt: str) -> None:
    """Raise ``InputError`` for a prompt that is not a ``str``, is empty or is overlong."""
    if not isinstance(prompt, str):
        raise InputError(f"the prompt must be a str of words, e.g. 'a cat', got a {type(prompt).__name__}")
    if not prompt or not prompt.strip():
        raise InputError("the prompt is empty; say what the completed sketch should show, e.g. 'a cat'")
    if len(prompt) > MAX_PROMPT_CHARS:
        raise InputError(f"the prompt has {len(prompt)} characters; keep it under {MAX_PROMPT_CHARS}")


def _input_style(sketch: Sketch, canvas: CanvasTransform) -> dict[str, Any]:
    strokes = sketch.input_strokes
    return {
        "width_px": float(np.median([s.width for s in strokes]) * canvas.scale),
        "opacity": float(np.median([s.opacity for s in strokes])),
        "color": tuple(float(c) for c in np.median(np.array([s.color for s in strokes]), axis=0)),
    }


class SketchPipeline:
    """Completes sketches with one guide and one config.

    Build one by name with ``from_names`` (what the CLI, eval and bench do):

        >>> from autosketch import SketchPipeline, read_svg
        >>> from autosketch.examples import example_path
        >>> pipe = SketchPipeline.from_names(guide="clipart", critic="analytic", preset="fast", iterations=2)
        >>> result = pipe(read_svg(example_path("house")), "a house with a tree and the sun")
        >>> len(result.sketch.generated_strokes) > 0
        True
    """

    _optional_components = ("critic", "fallback_critic", "stage1_loss")

    def __init__(
        self,
        guide: Guide,
        config: CompletionConfig | None = None,
        stage1_loss=None,
        critic: Critic | None = None,
        fallback_critic: Critic | None = None,
        critic_choice: str = "",
    ) -> None:
        self.guide = guide
        self.config = config or PRESETS["default"]
        self.stage1_loss = stage1_loss  # optional factory(maps, guide_image) -> loss_fn
        self.critic = critic  # None: no style description and no stage 2
        self.fallback_critic = fallback_critic  # runs when the critic's answer or code fails
        self.critic_choice = critic_choice  # how the critic was chosen, for the report

    @classmethod
    def from_names(
        cls,
        guide: str = "auto",
        critic: str = "analytic",
        loss: str = "pixel",
        preset: str = "default",
        **options: Any,
    ) -> SketchPipeline:
        """A pipeline of the named backends and preset.

        Args:
            guide: "auto" (ControlNet when it can run here, else the vlm guide when
                ``vlm=`` names a VLM, else doodle or clipart), "doodle" or "clipart"
                (offline), "image" (``path=``), "controlnet" (``variant=``,
                ``controlnet=``, ``model=``, ``device=``...) or "vlm" (``vlm="openai:MODEL"``,
                ``vlm_base_url=``, ``vlm_rounds=``).
            critic: "analytic" (offline), "openai:MODEL", "gemini:MODEL", "auto" or "none".
            loss: stage 1's fit: "pixel" (offline), "clip" or "clip-lpips" (``lpips_weights=``).
            preset: "paper", "default" or "fast".
            options: ``completion_config``'s knobs (``seed``, ``strokes``, ``iterations``,
                ...) and the backends' options, each given to every chosen backend
                that takes it (``autosketch.backends.build_backends``).

        Raises:
            InputError: an unknown name or option, or a bad value.
            BackendUnavailableError: a chosen backend's package cannot be imported.
        """
        from autosketch.backends import backend_configs

        knobs = {k: options.pop(k) for k in CONFIG_KNOBS if k in options}
        config = completion_config(preset, **knobs)
        return cls.from_configs(backend_configs(guide, critic, loss, **options), config)

    @classmethod
    def from_configs(cls, backends: BackendConfigs, config: CompletionConfig | None = None) -> SketchPipeline:
        """A pipeline of validated backend settings (``backends.backend_configs``), built here."""
        made = backends.build()
        return cls(
            made.guide,
            config,
            stage1_loss=made.fit_loss,
            critic=made.critic.critic,
            fallback_critic=made.critic.fallback,
            critic_choice=made.critic.note,
        )

    def check_inputs(self, sketch: Sketch, prompt: str, style: str | None = None) -> StyleSpec | None:
        """Raise a clear error before any work if the sketch, prompt or style cannot be used.

        Returns:
            For a blank canvas (no input strokes), the style new strokes take (``style``
            read by ``StyleSpec.parse``, its default when None); else None.
        """
        check_prompt(prompt)
        if not sketch.input_strokes:
            return StyleSpec.parse(style, sketch.viewbox.diagonal)
        if style is not None:
            raise InputError(
                "a style is for a blank canvas; this sketch's own strokes set the style (draw them in the style you want)"
            )
        segments = sum(s.num_segments for s in sketch.strokes)
        if len(sketch.strokes) > MAX_INPUT_STROKES or segments > MAX_INPUT_SEGMENTS:
            raise InputError(
                f"the sketch has {len(sketch.strokes)} strokes of {segments} segments; completion works on up to "
                f"{MAX_INPUT_STROKES} strokes and {MAX_INPUT_SEGMENTS} segments (simplify or split the drawing)"
            )
        visible = sketch.on_canvas().input_strokes
        if not visible:
            v = sketch.viewbox
            raise EmptySketchError(
                f"no input stroke lies on the canvas (viewBox {v.x:g} {v.y:g} {v.width:g} {v.height:g}); "
                "draw inside the viewBox or fix the viewBox"
            )
        canvas = CanvasTransform.fit(sketch.viewbox, self.config.canvas_size)
        width_px = float(np.median([s.width for s in visible])) * canvas.scale
        if width_px < MIN_VISIBLE_WIDTH_PX:
            raise InputError(
                f"the sketch's lines are {width_px:.3g} px wide on the {self.config.canvas_size} px canvas, too thin "
                f"to see (under {MIN_VISIBLE_WIDTH_PX:.3g} px); give them a stroke-width of at least "
                f"{MIN_VISIBLE_WIDTH_PX / canvas.scale:.3g} user units"
            )
        return None

    def __call__(
        self,
        sketch: Sketch,
        prompt: str,
        on_event: Callable[[ProgressEvent], None] | None = None,
        *,
        region: Region | str | tuple[float, float, float, float] | None = None,
        candidates: int = 1,
        style: str | None = None,
    ) -> CompletionResult:
        """Complete ``sketch`` as ``prompt`` asks.

        A sketch without input strokes is a blank canvas: the prompt alone is drawn, in
        ``style`` (words, see ``style.spec``; a thin black pen when None), and stage 2
        cleans the new strokes and gives them that style (there is no hand to imitate).

        Args:
            region: new strokes go inside it when given (a box x0,y0,x1,y1 in the SVG's
                user units or a mask image, see ``Region.parse``).
            candidates: completions to make, all from one guide: stage 1 optimises them
                together from seeds ``seed``, ``seed + 1``, ..., each gets stage 2, and
                ``candidates.score_candidate`` ranks them; the best is the result's ``sketch``.
        """
        blank = self.check_inputs(sketch, prompt, style)
        check_range("candidates", candidates, 1, MAX_CANDIDATES)
        if on_event is not None and not callable(on_event):
            raise InputError(
                f"progress must be a function taking each ProgressEvent, or None, got a {type(on_event).__name__}"
            )
        area = Region.parse(region)
        document, sketch = sketch, sketch.on_canvas()
        emit = on_event or (lambda event: None)
        config = self.config
        started = time.perf_counter()
        torch.manual_seed(config.seed)
        canvas = CanvasTransform.fit(sketch.viewbox, config.canvas_size)
        line = _input_style(sketch, canvas) if blank is None else _spec_style(blank, canvas)
        input_render = render_sketch(sketch, config.canvas_size)
        mask = (1.0 - input_render.mean(axis=-1)) > INPUT_MASK_THRESHOLD
        inside = None if area is None else _region_pixels(area, canvas, mask, line["width_px"])
        t0 = time.perf_counter()
        augmented_prompt, style_description = self._augment(sketch, prompt.strip(), blank)
        augment_s = time.perf_counter() - t0

        emit(ProgressEvent("guide", 0, 1))
        t0 = time.perf_counter()
        plan = make_plan(prompt, mask, inside)
        request = GuideRequest(augmented_prompt, input_render, mask, seed=config.seed, region=inside, plan=plan,
                               sketch=sketch, line_width_px=line["width_px"])  # fmt: skip
        guide_result = self.guide.generate(request)
        plan_report = (guide_result.plan or plan).as_dict(canvas.to_user)
        guide_s = time.perf_counter() - t0
        emit(ProgressEvent("guide", 1, 1, plan=plan_report))

        centerlines = np.concatenate(
            [np.zeros((0, 2))]
            + [canvas.to_pixels(s.resample(CENTERLINE_STEP_PX / canvas.scale)) for s in sketch.strokes]
        )
        maps = completion_maps(
            guide_result.image,
            input_render,
            input_centerlines=centerlines,
            input_half_width_px=line["width_px"] / 2,
            input_aware=config.stage1.input_aware,
            clearance_px=config.stage1.guide_clearance_frac * config.canvas_size,
            line_width_px=line["width_px"] if config.stage1.thin_guide else None,
            region=inside,
        )
        background = torch.from_numpy(np.ascontiguousarray(input_render.transpose(2, 0, 1)))
        loss_fn = self.stage1_loss(maps, guide_result.image) if self.stage1_loss else None

        def forward(event: Stage1Event) -> None:
            preview = None
            if event.batch is not None:
                preview = sketch.with_generated(event.batch.to_strokes(canvas))
            emit(ProgressEvent("stage1", event.step, event.total, event.loss, preview))

        runs = optimize_candidates(
            maps,
            background,
            dataclasses.replace(config.stage1, seed=config.seed),
            candidates,
            input_width_px=line["width_px"],
            input_opacity=line["opacity"],
            color=line["color"],
            loss_fn=loss_fn,
            on_event=forward,
        )
        # Stage 2 of each candidate in a thread of its own: most of a round is spent waiting
        # on its sandbox process (or a VLM's answer), so candidates overlap those waits. Only
        # this (the calling) thread can catch SIGTERM, so it stops their sandboxes then.
        with jails.cleanup_on_signals(), ThreadPoolExecutor(max_workers=len(runs)) as pool:
            styled = list(
                pool.map(
                    lambda k: self._style_stage(
                        sketch.with_generated(runs[k].batch.to_strokes(canvas)),
                        augmented_prompt,
                        emit,
                        k,
                        len(runs),
                        blank,
                    ),
                    range(len(runs)),
                )
            )
        t0 = time.perf_counter()
        scores = [score_candidate(done.sketch, sketch, maps, canvas) for done in styled] if candidates > 1 else []
        order = ranked(scores) if scores else [0]
        rank_s = time.perf_counter() - t0
        best, stage1 = styled[order[0]], runs[order[0]]
        completed, stage2_report = best.sketch, best.report
        report = CompletionReport(
            autosketch=__version__,
            prompt=prompt,
            augmented_prompt=augmented_prompt,
            style_description=style_description,
            config=dataclasses.asdict(config),
            canvas={"height": canvas.height, "width": canvas.width, "scale": canvas.scale},
            input={"strokes": len(sketch.input_strokes), "style": line,
                   **({"blank": blank.as_dict()} if blank is not None else {})},
            guide={"name": self.guide.name, **guide_result.details},
            plan=plan_report,
            stage1={
                "strokes_optimised": config.stage1.num_strokes,
                "strokes_kept": stage1.batch.num_strokes,
                "dropped": stage1.dropped,
                "loss_curve": [round(v, 6) for v in stage1.loss_curve],
            },
            stage2=stage2_report,
            critic_transcript=list(getattr(self.critic, "transcript", [])),
            timings_s={
                "augment": round(augment_s, 3),
                "guide": round(guide_s, 3),
                "stage1": round(stage1.seconds, 3),
                "stage2": round(sum(done.seconds for done in styled), 3),
                **({"ranking": round(rank_s, 3)} if scores else {}),
                "total": round(time.perf_counter() - started, 3),
            },
            machine={
                "python": platform.python_version(),
                "torch": torch.__version__,
                "threads": torch.get_num_threads(),
            },
            critic_choice=self.critic_choice,
            region=None
            if area is None or inside is None
            else {**area.as_dict(), "inside_share": _inside_share(completed, sketch, inside)},
            candidates=[
                {"rank": rank, "seed": candidate_seed(config.seed, k), "strokes": len(styled[k].sketch.generated_strokes),
                 **scores[k].as_dict()}
                for rank, k in enumerate(order, 1)
            ] if scores else None,
        )  # fmt: skip
        alternatives = tuple(
            Candidate(with_unclipped_input(styled[k].sketch, document), candidate_seed(config.seed, k), rank, scores[k])
            for rank, k in enumerate(order[1:], 2)
        )
        return CompletionResult(with_unclipped_input(completed, document), guide_result.image, report, alternatives)

    def _style_stage(self, completed: Sketch, prompt: str, emit: Callable[[ProgressEvent], None], number: int,
                     count: int, blank: StyleSpec | None = None) -> _Styled:  # fmt: skip
        """Stage 2 on candidate ``number`` of ``count`` (its progress steps follow the earlier ones';
        candidate 0's events carry previews: each round's starting sketch, then the result);
        on a blank canvas, ``blank_style_stage``."""

        def preview(sketch: Sketch) -> Sketch | None:
            return sketch if number == 0 else None

        if blank is not None and self.config.style_stage:
            started = time.perf_counter()
            done, report = blank_style_stage(completed, blank, self.config.stage2)
            emit(ProgressEvent("stage2", number + 1, count, preview=preview(done)))
            return _Styled(done, report, time.perf_counter() - started)
        if self.critic is None or not self.config.style_stage:
            return _Styled(completed, {"ran": False}, 0.0)
        rounds = self.config.stage2.max_rounds
        total, offset = rounds * count, rounds * number
        emit(ProgressEvent("stage2", offset, total))
        stage2 = adjust_style(
            completed,
            self.critic,
            prompt,
            self.config.stage2,
            fallback=self.fallback_critic,
            on_round=lambda n, _, current: emit(
                ProgressEvent("stage2", offset + n - 1, total, preview=preview(current))
            ),
        )
        emit(ProgressEvent("stage2", offset + rounds, total, preview=preview(stage2.sketch)))
        report = {
            "ran": True,
            "critic": self.critic.name,
            "consolidation": stage2.consolidation,
            "rounds": stage2.rounds,
            "stopped": stage2.stopped.value,
            "strokes": len(stage2.sketch.generated_strokes),
            "guard": guard_summary(stage2.rounds),
        }
        return _Styled(stage2.sketch, report, stage2.seconds)

    def _augment(self, sketch: Sketch, prompt: str, blank: StyleSpec | None) -> tuple[str, str | None]:
        """Stage 1a: the prompt plus a description of the input's style (a blank canvas's: its style's)."""
        mode = self.config.augmentation
        if blank is not None and mode != "none":
            description = blank.describe(sketch.viewbox.diagonal)
            return f"{prompt}{AUGMENTATION_JOIN} {description}", description
        if mode == "fixed":
            return f"{prompt}{AUGMENTATION_JOIN} {FIXED_AUGMENTATION}", FIXED_AUGMENTATION
        if mode == "none" or self.critic is None:
            return prompt, None
        png = encode_png(render_sketch(sketch, STYLE_RENDER_SIZE))
        description = self.critic.describe_style(StyleRequest(sketch, png, prompt)).strip()
        return (f"{prompt}{AUGMENTATION_JOIN} {description}" if description else prompt), description or None


def _spec_style(spec: StyleSpec, canvas: CanvasTransform) -> dict[str, Any]:
    """``_input_style``'s numbers for a blank canvas: its style's."""
    return {"width_px": spec.width * canvas.scale, "opacity": spec.opacity, "color": spec.color}


def blank_style_stage(sketch: Sketch, spec: StyleSpec, config: Stage2Config) -> tuple[Sketch, dict[str, Any]]:
    """Stage 2 on a blank canvas: stage 1's strokes consolidated into clean strokes (when
    ``config.consolidate``), then given ``spec``'s width, opacity and colour.

    Returns:
        The sketch and stage 2's report (``ran``, ``consolidation``, ``styled_to``).
    """
    consolidation: dict[str, Any] = {"ran": False}
    if config.consolidate and sketch.generated_strokes:
        before = len(sketch.generated_strokes)
        sketch = consolidate_sketch(sketch)
        consolidation = {"ran": True, "strokes_before": before, "strokes_after": len(sketch.generated_strokes)}
    styled = [
        s.replace(width=spec.width, opacity=spec.opacity, color=spec.color) if is_adjustable(s) else s
        for s in sketch.strokes
    ]
    report = {"ran": True, "critic": None, "consolidation": consolidation, "styled_to": spec.as_dict(),
              "strokes": sum(map(is_adjustable, styled))}  # fmt: skip
    return sketch.with_strokes(styled), report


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


def _inside_share(sketch: Sketch, before: Sketch, inside: np.ndarray) -> float | None:
    """The share of the ink of the strokes ``sketch`` adds to ``before`` that lies inside
    the region (None without new ink)."""
    new_only = Sketch(sketch.viewbox, sketch.generated_strokes[len(before.generated_strokes) :])
    if not new_only.strokes:
        return None
    height, width = inside.shape
    ink = (1.0 - render_sketch(new_only, max(height, width)).mean(axis=-1)) > INPUT_MASK_THRESHOLD
    ink = ink[:height, :width]
    return round(float((ink & inside).sum() / max(int(ink.sum()), 1)), 4)

"""``SketchPipeline``: an engine and a default config; calling it runs the flow's numbered steps."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from autosketch.adjust.loop import Stage2Config, Stage2Result, adjust_style
from autosketch.critic.base import Critic
from autosketch.errors import InputError
from autosketch.guide.base import Guide
from autosketch.pipeline.checks import check_candidates, check_inputs
from autosketch.pipeline.config import CONFIG_KNOBS, PRESETS, CompletionConfig, completion_config
from autosketch.pipeline.engine import Engine, shared_engine
from autosketch.pipeline.events import CompletionResult, ProgressEvent
from autosketch.pipeline.report import run_result
from autosketch.pipeline.steps import (
    Run,
    augment_prompt,
    fit_strokes,
    make_guide,
    prepare_canvas,
    rank_candidates,
    style_candidates,
)
from autosketch.pipeline.style_stage import StyleCritics
from autosketch.region import Region
from autosketch.sketch import Sketch
from autosketch.style.spec import StyleSpec

if TYPE_CHECKING:
    from autosketch.backends import BackendConfigs


class SketchPipeline:
    """Completes sketches: an ``Engine`` (the built backends, shared by every run) and a
    default ``CompletionConfig`` (a run may give its own).

    Build one by name with ``from_names`` (what the CLI, eval and bench do); the backends
    of equal names are built once per process:

        >>> from autosketch import SketchPipeline, read_svg
        >>> from autosketch.examples import example_path
        >>> pipe = SketchPipeline.from_names(guide="clipart", critic="analytic", preset="fast", iterations=2)
        >>> result = pipe(read_svg(example_path("house")), "a house with a tree and the sun")
        >>> len(result.sketch.generated_strokes) > 0, result.report.engine["runs"] >= 1
        (True, True)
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
        self.engine = Engine(guide, stage1_loss, critic, fallback_critic, critic_choice)
        self.config = config or PRESETS["default"]

    @classmethod
    def from_engine(cls, engine: Engine, config: CompletionConfig | None = None) -> SketchPipeline:
        """A pipeline over an engine already built (``pipeline.engine.shared_engine``)."""
        pipeline = cls.__new__(cls)
        pipeline.engine = engine
        pipeline.config = config or PRESETS["default"]
        return pipeline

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
                ``vlm_base_url=``, ``vlm_rounds=``); every name is in ``guide.GUIDE_CONFIGS``.
            critic: "analytic" (offline), "openai:MODEL", "gemini:MODEL", "auto" or "none".
            loss: stage 1's fit: "pixel" (offline), "clip" or "clip-lpips" (``lpips_weights=``).
            preset: "paper", "default" or "fast".
            options: ``completion_config``'s knobs (``seed``, ``strokes``, ``iterations``,
                ...) and the backends' options, each given to every chosen backend
                that takes it (``autosketch.backends.backend_configs``).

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
        """A pipeline of validated backend settings (``backends.backend_configs``) on this
        process's engine of them (built on first use: ``shared_engine``)."""
        return cls.from_engine(shared_engine(backends), config)

    @property
    def guide(self) -> Guide:
        return self.engine.guide

    @property
    def critic(self) -> Critic | None:
        return self.engine.critic

    @property
    def critic_choice(self) -> str:
        return self.engine.critic_choice

    def check_inputs(self, sketch: Sketch, prompt: str, style: str | None = None) -> StyleSpec | None:
        """``checks.check_inputs`` on this pipeline's canvas (no model is called)."""
        return check_inputs(sketch, prompt, self.config.canvas_size, style)

    def __call__(
        self,
        sketch: Sketch,
        prompt: str,
        on_event: Callable[[ProgressEvent], None] | None = None,
        *,
        region: Region | str | tuple[float, float, float, float] | None = None,
        candidates: int = 1,
        style: str | None = None,
        config: CompletionConfig | None = None,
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
            config: this run's config (default: the pipeline's).
        """
        engine = self.engine
        run = self._new_run(sketch, prompt, on_event, region, candidates, style, config or self.config)  # 0
        with engine.serving() as use:
            prepare_canvas(run)  # 1. canvas, input render, ink mask, region
            augment_prompt(run, engine.critic)  # 2. stage 1a: the style description
            make_guide(run, engine.guide)  # 3. the plan and the guidance image
            fit_strokes(run, engine.fit_loss)  # 4. stage 1: strokes fitted to the guide
            style_candidates(run, StyleCritics(engine.critic, engine.fallback_critic))  # 5. stage 2
            rank_candidates(run)  # 6. the best of several candidates
            transcript = engine.transcript(use)
        return run_result(run, engine.guide.name, transcript, engine.critic_choice, use.as_dict())  # 7. the report

    @staticmethod
    def _new_run(sketch: Sketch, prompt: str, on_event: Callable[[ProgressEvent], None] | None, region: Any,
                 candidates: int, style: str | None, config: CompletionConfig) -> Run:  # fmt: skip
        """Step 0: the inputs checked, and the run's own state."""
        blank = check_inputs(sketch, prompt, config.canvas_size, style)
        check_candidates(candidates)
        if on_event is not None and not callable(on_event):
            raise InputError(
                f"progress must be a function taking each ProgressEvent, or None, got a {type(on_event).__name__}"
            )
        area = Region.parse(region)
        emit = on_event or (lambda event: None)
        return Run(sketch, sketch.on_canvas(), prompt, config, candidates, area, blank, emit)

    def restyle(self, sketch: Sketch, prompt: str, config: Stage2Config) -> tuple[Stage2Result, dict[str, Any]]:
        """Stage 2 alone on ``sketch``'s new strokes (``autosketch.restyle``), with this engine's critic.

        Returns:
            Stage 2's result and the engine's counts (``EngineUse.as_dict``).

        Raises:
            InputError: the engine has no critic.
        """
        engine = self.engine
        if engine.critic is None:
            raise InputError("restyle runs the style stage; choose a critic other than 'none'")
        with engine.serving() as use:
            result = adjust_style(sketch, engine.critic, prompt, config, fallback=engine.fallback_critic)
        return result, use.as_dict()

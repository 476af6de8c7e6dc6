"""How a completion runs: ``CompletionConfig``, the presets, and a preset with some knobs changed."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from autosketch.adjust.loop import Stage2Config
from autosketch.errors import InputError
from autosketch.limits import MAX_RENDER_SIZE, MAX_SEED, check_range
from autosketch.optimize.stage1 import Stage1Config

# How stage 1a augments the prompt: the critic's style description, the earlier SDS
# methods' fixed words (the paper's ablation), or not at all.
AUGMENTATIONS = ("critic", "fixed", "none")


@dataclass(frozen=True)
class CompletionConfig:
    """How a completion runs. ``canvas_size`` is the optimisation canvas's longer side (px)."""

    canvas_size: int = 256
    stage1: Stage1Config = field(default_factory=Stage1Config)
    stage2: Stage2Config = field(default_factory=Stage2Config)
    style_stage: bool = True  # False: the paper's "first stage only" ablation
    augmentation: str = "critic"  # one of AUGMENTATIONS
    seed: int = 0

    def __post_init__(self) -> None:
        if self.augmentation not in AUGMENTATIONS:
            raise InputError(f"augmentation must be 'critic', 'fixed' or 'none', got {self.augmentation!r}")
        check_range("canvas_size", self.canvas_size, 1, MAX_RENDER_SIZE)
        check_range("seed", self.seed, 0, MAX_SEED)

    def with_overrides(self, **stage1_changes: Any) -> CompletionConfig:
        """A copy with some stage-1 knobs changed (None values are ignored)."""
        changes = {k: v for k, v in stage1_changes.items() if v is not None}
        return dataclasses.replace(self, stage1=dataclasses.replace(self.stage1, **changes))


# Presets are just configs. Timings for each are in docs/benchmarks.md (bench complete).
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

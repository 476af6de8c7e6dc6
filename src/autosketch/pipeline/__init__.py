"""The engine and the flow of a completion, one module a concern:

- ``config``: ``CompletionConfig``, the presets and ``completion_config`` (a preset with knobs changed);
- ``checks``: what the inputs must be, checked before any work and without any model;
- ``engine``: the built backends, once per process (``shared_engine``), and their counts;
- ``steps``: the flow's steps, each a function of the run's own state;
- ``style_stage``: stage 2 of one candidate;
- ``events``: ``ProgressEvent``, ``Candidate``, ``CompletionResult``;
- ``report``: the run report and the result;
- ``flow``: ``SketchPipeline``, whose ``__call__`` runs the steps in order.
"""

from autosketch.pipeline.checks import MIN_VISIBLE_WIDTH_PX, check_candidates, check_inputs, check_prompt
from autosketch.pipeline.config import CONFIG_KNOBS, PRESETS, CompletionConfig, completion_config, preset
from autosketch.pipeline.engine import Engine, forget_shared_engines, shared_engine
from autosketch.pipeline.events import Candidate, CompletionResult, ProgressEvent
from autosketch.pipeline.flow import SketchPipeline
from autosketch.pipeline.steps import AUGMENTATION_JOIN, FIXED_AUGMENTATION
from autosketch.pipeline.style_stage import blank_style_stage, guard_summary

__all__ = [
    "AUGMENTATION_JOIN",
    "CONFIG_KNOBS",
    "FIXED_AUGMENTATION",
    "MIN_VISIBLE_WIDTH_PX",
    "PRESETS",
    "Candidate",
    "CompletionConfig",
    "CompletionResult",
    "Engine",
    "ProgressEvent",
    "SketchPipeline",
    "blank_style_stage",
    "check_candidates",
    "check_inputs",
    "check_prompt",
    "completion_config",
    "forget_shared_engines",
    "guard_summary",
    "preset",
    "shared_engine",
]

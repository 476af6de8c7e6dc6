"""The options of one completion, in one place: names, types, defaults, flags and help.

``OPTIONS`` is read by every face: the CLI's ``complete`` (and ``serve``, for the backends)
makes its flags from it (``cli.options``), ``autosketch.complete`` and batch manifests take
its names as keywords, and the web's job request takes the ones marked ``job``. A new
option is one more ``Option`` here (and the receiver that uses it).

``read_options(values)`` sorts given values into what the engine is built from (the
backends), the run's ``CompletionConfig`` and the run's own arguments, and checks every
value on the way; it builds no model. A name that is not here is an option of a chosen
backend's own config (``steps=`` of the controlnet guide, ``semantic=`` of the doodle
guide): the Python API and manifests take those too, and the backends' configs check them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from autosketch.errors import InputError
from autosketch.guide import GUIDE_CONFIGS
from autosketch.optimize.fit_losses import LOSS_CONFIGS
from autosketch.pipeline.checks import check_candidates
from autosketch.pipeline.config import PRESETS, CompletionConfig, completion_config
from autosketch.region import Region

if TYPE_CHECKING:
    from autosketch.backends import BackendConfigs

# What an option sets: a backend by name, one backend's option, the preset, a knob of
# ``completion_config``, or an argument of the run itself (``SketchPipeline.__call__``).
BACKEND, BACKEND_OPTION, PRESET, KNOB, RUN = "backend", "backend option", "preset", "knob", "run"


@dataclass(frozen=True)
class Option:
    """One option of a completion.

    Attributes:
        name: its keyword (``autosketch.complete``, a manifest row's ``options``, the web's JSON).
        type: the value's type (``bool`` options are flag pairs on the command line).
        default: what it is when not given (None: the preset's, or the backend's own default).
        help: one line for ``--help``.
        role: what it sets (``BACKEND``, ``BACKEND_OPTION``, ``PRESET``, ``KNOB``, ``RUN``).
        flag: its command-line flag (default: ``--`` and the name with dashes).
        negative: a bool option's flag that turns it off (``--no-consolidate``), if any.
        job: a job of ``autosketch serve`` may set it (the server's owner sets the rest).
        json: the value's type in JSON where it is not ``type`` (a region is four numbers there).
    """

    name: str
    type: type
    default: Any
    help: str
    role: str
    flag: str = ""
    negative: str = ""
    job: bool = False
    json: Any = None

    @property
    def cli_flag(self) -> str:
        return self.flag or "--" + self.name.replace("_", "-")


def _names(table: Mapping[str, Any]) -> str:
    return ", ".join(table)


OPTIONS: tuple[Option, ...] = (
    Option("guide", str, "auto", f"Guidance image: {_names(GUIDE_CONFIGS)} (docs/backends.md).", BACKEND),
    Option("critic", str, "analytic", "Style critic: analytic (offline), openai:MODEL, gemini:MODEL, auto or none.",
           BACKEND),
    Option("loss", str, "pixel", f"Fit to the guide: {_names(LOSS_CONFIGS)} (clip-lpips is the paper's).", BACKEND),
    Option("path", Path, None, "PNG/JPEG for --guide image.", BACKEND_OPTION, flag="--guide-image"),
    Option("vlm", str, None, "The VLM that draws the guide: openai:MODEL or gemini:MODEL (--guide vlm or auto).",
           BACKEND_OPTION, flag="--guide-vlm"),
    Option("vlm_base_url", str, None, "OpenAI-compatible server for --guide-vlm (vLLM, Ollama, LM Studio).",
           BACKEND_OPTION, flag="--guide-base-url"),
    Option("vlm_rounds", int, None, "Self-check rounds of --guide-vlm: it sees its strokes and corrects them "
           "(1; 0: off).", BACKEND_OPTION, flag="--guide-rounds"),
    Option("variant", str, None, "ControlNet variant: sdxl (the paper's, default) or sd15.", BACKEND_OPTION,
           flag="--controlnet-variant"),
    Option("controlnet", str, None, "ControlNet id or local folder.", BACKEND_OPTION, flag="--controlnet-model"),
    Option("model", str, None, "Stable Diffusion id or local folder.", BACKEND_OPTION, flag="--base-model"),
    Option("device", str, None, "torch device for model backends (default: cuda if present).", BACKEND_OPTION),
    Option("clip_model", str, None, "CLIP id or local folder (default openai/clip-vit-base-patch32).",
           BACKEND_OPTION),
    Option("lpips_weights", Path, None, "LPIPS weights file (docs/backends.md).", BACKEND_OPTION),
    Option("base_url", str, None, "OpenAI-compatible server for openai:MODEL (vLLM, Ollama, LM Studio).",
           BACKEND_OPTION, flag="--critic-base-url"),
    Option("preset", str, "default", f"{_names(PRESETS)}.", PRESET),
    Option("seed", int, 0, "Fixes every random choice.", KNOB, job=True),
    Option("strokes", int, None, "Strokes to optimise (overrides the preset).", KNOB, job=True),
    Option("iterations", int, None, "Optimisation steps (overrides the preset).", KNOB, job=True),
    Option("init", str, None, "Stroke initialisation: importance (ours) or uniform (the paper's).", KNOB),
    Option("overlap_penalty", bool, None, "Keep new strokes off the input's ink (default: the preset's).", KNOB,
           negative="--no-overlap-penalty"),
    Option("style_rounds", int, None, "Most stage-2 rounds (default 3).", KNOB),
    Option("consolidate", bool, None, "Stage 2 first redraws stage 1's strokes as clean strokes (default: on).",
           KNOB, negative="--no-consolidate"),
    Option("style_stage", bool, True, "Stage 2 (the paper's ablation: off).", KNOB, negative="--no-style-stage"),
    Option("fixed_augmentation", bool, False, "Augment the prompt with the fixed 'non-photorealistic styles' "
           "(ablation).", KNOB),
    Option("candidates", int, 1, "Make K completions (one guide, stage 1 from seeds seed..seed+K-1) and rank "
           "them; the best is the result.", RUN),
    Option("region", str, None, "Where the new strokes go: x0,y0,x1,y1 in the SVG's user units.", RUN, job=True,
           json=tuple[float, float, float, float]),
    Option("style", str, None, 'On a blank canvas: the strokes\' style, e.g. "thin grey pencil, 1.5 px".', RUN),
)  # fmt: skip
BY_NAME: dict[str, Option] = {option.name: option for option in OPTIONS}


def options_of(*roles: str) -> tuple[Option, ...]:
    """The options of the given roles, in ``OPTIONS``' order."""
    return tuple(option for option in OPTIONS if option.role in roles)


def _role(name: str) -> str:
    """The role of option ``name``; a name not in ``OPTIONS`` is a backend's own option."""
    return BY_NAME[name].role if name in BY_NAME else BACKEND_OPTION


def flags(*roles: str) -> dict[str, str]:
    """{name: command-line flag} of the options of ``roles`` (for messages that name a parameter)."""
    return {option.name: option.cli_flag for option in options_of(*roles)}


@dataclass(frozen=True, eq=False)
class CompletionOptions:
    """Given options, checked and sorted (``read_options``).

    Attributes:
        backends: what the engine is built from (nothing is built yet).
        config: the run's ``CompletionConfig``.
        run: the run's own keywords (``candidates``, ``region``, ``style``) that were given.
    """

    backends: BackendConfigs
    config: CompletionConfig
    run: dict[str, Any]


def read_options(values: Mapping[str, Any]) -> CompletionOptions:
    """``values`` (option names to values; None: not given) checked and sorted; no model is built.

    Raises:
        InputError: a bad value, an unknown backend or preset, or an option no chosen
            backend takes (the message lists what each one takes).
    """
    from autosketch.backends import backend_configs

    given = {name: value for name, value in values.items() if value is not None}

    def of(role: str) -> dict[str, Any]:
        return {name: value for name, value in given.items() if _role(name) == role}

    config = completion_config(given.get("preset", BY_NAME["preset"].default), **of(KNOB))
    backends = backend_configs(**of(BACKEND), **of(BACKEND_OPTION))
    run = of(RUN)
    check_candidates(run.get("candidates", 1))
    Region.parse(run.get("region"))
    style = run.get("style")
    if style is not None and not isinstance(style, str):
        raise InputError(f"a style is words such as 'thin grey pencil, 1.5 px', got a {type(style).__name__}")
    return CompletionOptions(backends, config, run)

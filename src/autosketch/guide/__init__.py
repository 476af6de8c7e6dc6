"""Guides make stage 1's guidance image; choose one by name with :func:`guide_config`.

Each guide has one frozen config (``autosketch.guide.config``) that checks its options
once; ``config.build()`` makes the guide and imports its backend only then.

    >>> from autosketch.guide import guide_config
    >>> settings = guide_config("controlnet", variant="sd15", steps=20)
    >>> settings.steps, settings.input_paths()
    (20, ())
"""

from __future__ import annotations

from typing import Any

from autosketch.guide.base import Guide, GuideRequest, GuideResult
from autosketch.guide.config import (
    GUIDE_CONFIGS,
    AutoGuideConfig,
    ClipartGuideConfig,
    ControlNetGuideConfig,
    DoodleGuideConfig,
    ImageGuideConfig,
    SketchRNNGuideConfig,
    VLMGuideConfig,
)
from autosketch.guide.plugins import guide_configs
from autosketch.options import choose_config

GuideConfig = (
    AutoGuideConfig
    | ClipartGuideConfig
    | ImageGuideConfig
    | ControlNetGuideConfig
    | DoodleGuideConfig
    | VLMGuideConfig
    | SketchRNNGuideConfig
)


def guide_config(name: str, **options: Any) -> GuideConfig:
    """The config of the guide called ``name`` (a key of ``GUIDE_CONFIGS``, or a plugin's:
    ``guide.plugins``) with ``options``.

    Raises:
        InputError: an unknown name or option (the message lists the choices), a missing
            required option, or a bad value (named in the message).
    """
    return choose_config(guide_configs(), "guide", name, options)


def make_guide(name: str, **options: Any) -> Guide:
    """The guide called ``name``, built with ``options``: ``guide_config(name, **options).build()``."""
    return guide_config(name, **options).build()


__all__ = [
    "GUIDE_CONFIGS",
    "AutoGuideConfig",
    "ClipartGuideConfig",
    "ControlNetGuideConfig",
    "DoodleGuideConfig",
    "Guide",
    "GuideConfig",
    "GuideRequest",
    "GuideResult",
    "ImageGuideConfig",
    "SketchRNNGuideConfig",
    "VLMGuideConfig",
    "guide_config",
    "make_guide",
]

"""A guide plugin for the tests: building it takes ``BUILD_SECONDS`` (as loading a model does),
and it draws one horizontal line.

``tests/plugins`` on ``PYTHONPATH`` installs it (its ``.dist-info`` declares the entry point
``slow`` of the ``autosketch.guides`` group): ``autosketch serve --guide slow``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from autosketch.guide.base import GuideRequest, GuideResult
from autosketch.options import BackendConfig

# What building the guide takes: long enough to stand out of a job's own time.
BUILD_SECONDS = 2.0
# The line's half thickness (px) and its margin from each side (a share of the width).
HALF_LINE_PX, MARGIN = 1, 1 / 8


class LineGuide:
    """One horizontal line across the middle of the canvas."""

    name = "slow"

    def generate(self, request: GuideRequest) -> GuideResult:
        height, width = request.size
        image = np.ones((height, width, 3), np.float32)
        middle, margin = height // 2, int(width * MARGIN)
        image[middle - HALF_LINE_PX : middle + HALF_LINE_PX, margin : width - margin] = 0.0
        return GuideResult(image=image, details={"build_seconds": BUILD_SECONDS})


@dataclass(frozen=True)
class SlowGuideConfig(BackendConfig):
    """No options; ``build`` sleeps ``BUILD_SECONDS``."""

    name: ClassVar[str] = "slow"

    def build(self) -> LineGuide:
        time.sleep(BUILD_SECONDS)
        return LineGuide()

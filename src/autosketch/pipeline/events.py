"""What a run gives back as it goes and at its end: ``ProgressEvent``, ``Candidate``, ``CompletionResult``."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from autosketch.candidates import CandidateScore
from autosketch.run_report import CompletionReport
from autosketch.sketch import Sketch


@dataclass(frozen=True, eq=False)
class ProgressEvent:
    """One progress report: ``stage`` is "guide", "stage1" or "stage2"; ``preview`` a partial
    result (stage 1's strokes every ``preview_every`` steps; stage 2's at each round);
    ``plan`` the plan as the guide filled it (``Plan.as_dict``, user units), on the
    guide's last event: the first thing a user can see of where the new strokes go;
    ``style_description`` the critic's description of the input's style (stage 1a), on
    the guide's first event, as soon as it is written (None without one)."""

    stage: str
    step: int
    total: int
    loss: float | None = None
    preview: Sketch | None = None
    plan: dict[str, Any] | None = None
    style_description: str | None = None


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

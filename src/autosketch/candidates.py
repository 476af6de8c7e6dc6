"""Ranking candidate completions (``--candidates K``): which of K seeds' results is best.

A candidate's score, higher is better, is two shares in [0, 1] measured on the
optimisation canvas; the style distance breaks ties:

    score = guide_f1 - redraw      (then the lower style_distance)

- ``guide_f1``: F1 of the candidate's new ink against the guide's new ink (``maps.new_ink``,
  what stage 1 was asked to draw), a pixel counting as a hit within GUIDE_HIT_FRAC of the
  canvas diagonal of ink on the other side: does it draw what the guide shows, all of it
  and nothing else?
- ``redraw``: the share of the new ink lying on the input's ink (the overlap penalty's
  signed distance ``maps.distance_to_input`` at or below 0): does it trace over the user?
- ``style_distance``: ``measure.stats.style_distance`` between the new strokes and the
  input's (width, darkness, wobble, cornerness): does it look like the user's hand?

The two shares weigh alike: each is a share of the ink done wrong (missing or stray,
or drawn over the user's). The style distance is not added to them: every candidate has
had stage 2, which gives it the input's style, and what distance is left between
candidates is mostly the noise of medians over a few strokes (wobble and cornerness of
one or two strokes). Added with a weight of one, it decided most rankings on the bench
and picked the candidate furthest from the held-out strokes in three of 13 cases.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from autosketch.measure.stats import style_distance, style_stats
from autosketch.optimize.maps import CompletionMaps, darkness
from autosketch.raster.canvas import CanvasTransform
from autosketch.raster.preview import render_strokes
from autosketch.sketch import Sketch

# A new-ink pixel "lies on" a guide line (and a guide pixel is drawn) within this share of
# the canvas diagonal: the eval's strict hit radius (1 %, ``eval.scoring.STRICT_TAU_FRAC``),
# a line drawn on the guide's line rather than beside it.
GUIDE_HIT_FRAC = 0.01


@dataclass(frozen=True)
class CandidateScore:
    """How well one candidate completes the sketch (module docstring); ``score`` ranks."""

    guide_f1: float
    redraw: float
    style_distance: float

    @property
    def score(self) -> float:
        return self.guide_f1 - self.redraw

    def as_dict(self) -> dict[str, float]:
        return {
            "score": round(self.score, 4),
            "guide_f1": round(self.guide_f1, 4),
            "redraw": round(self.redraw, 4),
            "style_distance": round(self.style_distance, 4),
        }


def score_candidate(completed: Sketch, base: Sketch, maps: CompletionMaps, canvas: CanvasTransform) -> CandidateScore:
    """The score of ``completed``, the sketch ``base`` plus one candidate's new strokes.

    Args:
        completed: ``base`` with the candidate's strokes added (after stage 2).
        base: the sketch being completed (its generated strokes, if any, are not the candidate's).
        maps: stage 1's maps on ``canvas`` (H, W).
        canvas: the optimisation canvas.
    """
    new = completed.generated_strokes[len(base.generated_strokes) :]
    if not new:
        return CandidateScore(guide_f1=0.0, redraw=0.0, style_distance=0.0)
    shape = maps.new_ink.shape
    ink = darkness(render_strokes(new, canvas))[: shape[0], : shape[1]] > maps.ink_threshold
    guide = maps.new_ink > maps.ink_threshold
    hit = GUIDE_HIT_FRAC * float(np.hypot(*shape))
    if not (guide.any() and ink.any()):
        precision = recall = 0.0
    else:
        precision = float(np.mean(maps.distance_to_guide[ink] <= hit))
        recall = float(np.mean(ndimage.distance_transform_edt(~ink)[guide] <= hit))
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    redraw = float(np.mean(maps.distance_to_input[ink] <= 0.0)) if ink.any() else 0.0
    diag = completed.viewbox.diagonal
    distance = style_distance(style_stats(new, diag), style_stats(base.input_strokes, diag))
    return CandidateScore(guide_f1=f1, redraw=redraw, style_distance=0.0 if np.isnan(distance) else distance)


def ranked(scores: list[CandidateScore]) -> list[int]:
    """Candidate indices, best first: by score, then by style distance (then seed order)."""
    return sorted(range(len(scores)), key=lambda i: (-scores[i].score, scores[i].style_distance))

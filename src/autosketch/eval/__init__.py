"""Evaluation: the bench's completion scores, ported onto our ``Sketch`` model.

``score_files`` / ``completion_scores`` give chamfer, recall, precision, F1, redraw,
input preservation and style distance of a completion against a bench case's held-out
strokes, with the reference scorer's definitions (``bench/score.py``).
"""

from autosketch.eval.ink import INK_STEP_FRAC, ink_points, ink_strokes
from autosketch.eval.metrics import (
    PROTOCOL_ADDED_ONLY,
    PROTOCOL_APPENDED,
    PROTOCOL_MARKED,
    TAU_FRAC,
    completion_scores,
    input_verbatim,
    score_files,
)
from autosketch.eval.style_stats import StyleStats, style_distance, style_stats

__all__ = [
    "INK_STEP_FRAC",
    "PROTOCOL_ADDED_ONLY",
    "PROTOCOL_APPENDED",
    "PROTOCOL_MARKED",
    "TAU_FRAC",
    "StyleStats",
    "completion_scores",
    "ink_points",
    "ink_strokes",
    "input_verbatim",
    "score_files",
    "style_distance",
    "style_stats",
]

"""A tiny stage-1 scene shared by the stage-1 and candidate tests: lines on a 96 px canvas."""

from __future__ import annotations

import numpy as np
import torch

from autosketch import Stroke, ViewBox
from autosketch.optimize.maps import CompletionMaps, completion_maps
from autosketch.raster import CanvasTransform, render_strokes

SIZE = 96


def render_lines(strokes) -> np.ndarray:
    """(SIZE, SIZE, 3) render of ``strokes`` on a SIZE-unit canvas."""
    return render_strokes(strokes, CanvasTransform.fit(ViewBox(0, 0, SIZE, SIZE), SIZE))


def line(points, width=2.5) -> Stroke:
    return Stroke.from_polyline(np.asarray(points, float), width=width)


def line_scene() -> tuple[Stroke, CompletionMaps, torch.Tensor]:
    """Input: a vertical line; guide: that line plus a horizontal line touching it.

    Returns the input line, the maps and the input's render as a (3, H, W) background.
    """
    vertical = line([[30, 10], [30, 86]])
    input_render = render_lines([vertical])
    guide = render_lines([vertical, line([[34, 50], [86, 50]])])
    maps = completion_maps(guide, input_render, input_centerlines=vertical.resample(0.5), input_half_width_px=1.25)
    return vertical, maps, torch.from_numpy(input_render.transpose(2, 0, 1).copy())

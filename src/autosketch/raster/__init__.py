"""Rendering: the differentiable soft rasterizer and the Skia preview renderer."""

from autosketch.raster.batch import StrokeBatch
from autosketch.raster.canvas import CanvasTransform
from autosketch.raster.preview import encode_png, render_sketch, render_strokes
from autosketch.raster.soft import RasterStats, SoftRasterizer, rasterize, rasterize_images

__all__ = [
    "CanvasTransform",
    "RasterStats",
    "SoftRasterizer",
    "StrokeBatch",
    "encode_png",
    "rasterize",
    "rasterize_images",
    "render_sketch",
    "render_strokes",
]

"""AutoSketch: complete a partial vector sketch from a text prompt, in its own style."""

from autosketch.errors import (
    AutosketchError,
    BackendUnavailableError,
    EmptySketchError,
    InputError,
    ShapeError,
    SVGLimitError,
    SVGParseError,
)
from autosketch.sketch import FilledShape, Sketch, Stroke, SVGSource, ViewBox
from autosketch.svg import ReadLimits, blank_svg, read_svg, svg_text, write_svg

__version__ = "0.1.0"

# The front door and the pipeline behind it import torch: loaded when first used, so that
# reading and writing SVG stays light.
_LAZY = {
    "complete": "autosketch.completion",
    "Completion": "autosketch.completion",
    "CompletionReport": "autosketch.run_report",
    "SketchPipeline": "autosketch.pipeline",
}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'autosketch' has no attribute {name!r}")


__all__ = [
    "AutosketchError",
    "BackendUnavailableError",
    "Completion",
    "CompletionReport",
    "EmptySketchError",
    "FilledShape",
    "InputError",
    "ReadLimits",
    "SVGLimitError",
    "SVGParseError",
    "SVGSource",
    "ShapeError",
    "Sketch",
    "SketchPipeline",
    "Stroke",
    "ViewBox",
    "blank_svg",
    "complete",
    "read_svg",
    "svg_text",
    "write_svg",
]

"""The front door: ``autosketch.complete(source, prompt)`` and the ``Completion`` it returns."""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from autosketch.pipeline import Candidate, ProgressEvent, SketchPipeline
from autosketch.run_report import CompletionReport
from autosketch.sketch import Sketch, Stroke

# Longer side (px) of ``Completion.preview_png`` (and the CLI's --preview) by default.
PREVIEW_SIZE = 512


@dataclass(frozen=True, eq=False)
class Completion:
    """A completed sketch.

    Attributes:
        sketch: the input strokes, as read, and the new ones (marked generated).
        new_strokes: the strokes this completion added, in drawing order.
        report: what ran and how long it took (``report.as_dict()`` is the JSON report).
        guide_image: the guidance image stage 1 fitted, (H, W, 3) floats in [0, 1].
        source: the input file, when the sketch was read from one (``save`` refuses it).
        alternatives: with ``candidates=K``, the other K - 1 candidates, best first (each
            a ``Candidate``: sketch, seed, rank, score); ``sketch`` is the best one.
    """

    sketch: Sketch
    new_strokes: tuple[Stroke, ...]
    report: CompletionReport
    guide_image: Any
    source: Path | None = None
    alternatives: tuple[Candidate, ...] = ()

    def svg_text(self) -> str:
        """The completed SVG: the input document verbatim plus one group of new strokes."""
        from autosketch.svg import svg_text

        return svg_text(self.sketch)

    def save(self, path: str | os.PathLike) -> Path:
        """Write the completed SVG to ``path`` atomically; never over the input file.

        Raises:
            InputError: ``path`` is the input (or a link to it), a folder, or not writable.
        """
        from autosketch.fileio import OutputWriter
        from autosketch.svg import svg_bytes

        target = Path(path)
        writer = OutputWriter([self.source] if self.source is not None else [])
        writer.check(target, suffix=".svg", what="the output")
        writer.write(target, svg_bytes(self.sketch))
        return target

    def preview_png(self, size: int = PREVIEW_SIZE) -> bytes:
        """A PNG of the completion, ``size`` px on its longer side, new strokes in red."""
        from autosketch.raster.preview import HIGHLIGHT, encode_png, render_sketch

        return encode_png(render_sketch(self.sketch, size, generated_color=HIGHLIGHT))


def _read_source(source: str | os.PathLike | bytes | Sketch) -> tuple[Sketch, Path | None]:
    """The sketch of ``source`` and the file it came from (None for SVG text, bytes or a ``Sketch``)."""
    from autosketch.svg import read_svg
    from autosketch.svg.safe_xml import source_path

    if isinstance(source, Sketch):
        return source, None
    return read_svg(source, blank_ok=True), source_path(source)


def complete(
    source: str | os.PathLike | bytes | Sketch,
    prompt: str,
    *,
    preset: str = "default",
    guide: str = "auto",
    critic: str = "analytic",
    loss: str = "pixel",
    seed: int = 0,
    progress: Callable[[ProgressEvent], None] | None = None,
    region: Any = None,
    candidates: int = 1,
    style: str | None = None,
    **options: Any,
) -> Completion:
    """Complete a partial sketch: add strokes that draw what ``prompt`` asks, in its style.

    Args:
        source: an SVG file's path, SVG text or bytes, or a ``Sketch``; one that draws nothing
            (``autosketch.blank_svg(512, 512)``, an empty SVG) is drawn from the prompt alone.
        prompt: what the completed sketch should show.
        preset: "paper", "default" or "fast".
        guide, critic, loss: the backends by name (defaults: the auto guide, offline the
            doodle or clip-art guide; the analytic critic; the pixel fit; see
            ``SketchPipeline.from_names``).
        seed: fixes every random choice (the same seed gives the CLI's result).
        progress: called with each ``ProgressEvent`` (guide, stage 1 steps, stage 2 rounds).
        region: where the new strokes go: a box ``(x0, y0, x1, y1)`` or "x0,y0,x1,y1" in
            the SVG's user units, or a mask image's path (white: inside); None: anywhere.
        candidates: make this many completions (one guide; stage 1 from seeds ``seed``, ``seed + 1``, ...) and
            keep the best by ``candidates.score_candidate``; the rest are ``alternatives``.
        style: on a blank canvas, the new strokes' style in words ("thin grey pencil,
            1.5 px"; see ``style.spec``); None: a thin black pen.
        options: the other options of ``pipeline.options.OPTIONS`` (the CLI's flags, by
            name): knobs (``strokes``, ``iterations``, ``style_rounds``...) and backend
            options (``path=`` of an image guide, ``device=``, ``base_url=``, ``vlm=`` of the
            vlm guide: ``guide="vlm", vlm="openai:gpt-4o"``...).

    Example:
        >>> import autosketch
        >>> from autosketch.examples import example_path
        >>> done = autosketch.complete(example_path("house"), "a house with a tree and the sun",
        ...                            preset="fast", iterations=2)
        >>> len(done.new_strokes) > 0 and done.svg_text().startswith("<")
        True

    Raises:
        InputError: a bad sketch, prompt, name or option (the message says which).
        BackendUnavailableError: a chosen backend's package or weights are missing.
    """
    from autosketch.pipeline.options import read_options

    chosen = read_options({"preset": preset, "guide": guide, "critic": critic, "loss": loss, "seed": seed,
                           "region": region, "candidates": candidates, "style": style, **options})  # fmt: skip
    sketch, path = _read_source(source)
    pipeline = SketchPipeline.from_configs(chosen.backends, chosen.config)
    result = pipeline(sketch, prompt, on_event=progress, **chosen.run)
    before = {id(s) for s in sketch.strokes}
    new = tuple(s for s in result.sketch.strokes if id(s) not in before and s.origin == "generated")
    return Completion(result.sketch, new, result.report, result.guide_image, path, result.alternatives)

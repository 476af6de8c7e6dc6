"""``--save-progress DIR``: periodic SVG frames and an animated GIF of the optimisation."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from autosketch.fileio import OutputWriter
from autosketch.raster.preview import HIGHLIGHT, render_sketch
from autosketch.sketch import Sketch
from autosketch.svg import svg_bytes

# Frames of the animation: longer side in pixels, and display time per frame.
GIF_SIZE = 320
GIF_FRAME_MS = 120
# The names the recorder writes: frame_NNNN.svg (four or more digits) and the GIF.
WRITES = r"frame_\d{4,}\.svg|progress\.gif"


class ProgressRecorder:
    """Writes ``frame_NNNN.svg`` for every preview and ``progress.gif`` at the end."""

    def __init__(self, folder: str | Path, writer: OutputWriter) -> None:
        """Create ``folder`` and prove it writable; ``writer`` refuses the run's inputs.

        Raises:
            InputError: the folder cannot be made or written, or holds an input by one
                of the names the recorder writes.
        """
        self.writer = writer
        self.folder = writer.folder(folder, writes=WRITES, what="progress folder")
        self.frames: list[np.ndarray] = []

    def add(self, step: int, sketch: Sketch, stage: str = "stage1") -> None:
        """Record the sketch as it is at ``step`` of ``stage`` (stage 1's frames are
        ``frame_NNNN.svg``, a later stage's ``STAGE_NNNN.svg``)."""
        name = f"frame_{step:04d}.svg" if stage == "stage1" else f"{stage}_{step:04d}.svg"
        self.writer.write(self.folder / name, svg_bytes(sketch), what="progress frame")
        self.frames.append(gif_frame(sketch))

    def finish(self) -> Path | None:
        """Write the animated GIF of all frames; returns its path (None without frames)."""
        if not self.frames:
            return None
        path = self.folder / "progress.gif"
        self.writer.write(path, gif_bytes(self.frames), what="progress animation")
        return path


def gif_frame(sketch: Sketch) -> np.ndarray:
    """One frame of the animation: ``sketch`` at ``GIF_SIZE`` px, new strokes in red."""
    return render_sketch(sketch, GIF_SIZE, generated_color=HIGHLIGHT)


def gif_bytes(frames: list[np.ndarray]) -> bytes:
    """An endlessly looping GIF of ``frames`` ((H, W, 3) floats in [0, 1]; at least one)."""
    from PIL import Image

    images = [Image.fromarray(np.round(f * 255).astype(np.uint8)) for f in frames]
    buffer = io.BytesIO()
    images[0].save(buffer, format="GIF", save_all=True, append_images=images[1:], duration=GIF_FRAME_MS, loop=0)
    return buffer.getvalue()

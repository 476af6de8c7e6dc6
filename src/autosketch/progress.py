"""``--save-progress DIR``: periodic SVG frames and an animated GIF of the optimisation."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from autosketch.errors import InputError
from autosketch.fileio import atomic_write_bytes
from autosketch.raster.preview import render_sketch
from autosketch.sketch import Sketch
from autosketch.svg import svg_bytes

# Frames of the animation: longer side in pixels, and display time per frame.
GIF_SIZE = 320
GIF_FRAME_MS = 120
# Generated strokes are drawn in this colour in the animation, to tell them apart.
HIGHLIGHT = (0.85, 0.1, 0.1)


class ProgressRecorder:
    """Writes ``frame_NNNN.svg`` for every preview and ``progress.gif`` at the end."""

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        if self.folder.exists() and not self.folder.is_dir():
            raise InputError(f"--save-progress {self.folder} is a file, not a folder")
        self.folder.mkdir(parents=True, exist_ok=True)
        self.frames: list[np.ndarray] = []

    def add(self, step: int, sketch: Sketch) -> None:
        """Record the sketch as it is at ``step``."""
        atomic_write_bytes(self.folder / f"frame_{step:04d}.svg", svg_bytes(sketch))
        self.frames.append(render_sketch(sketch, GIF_SIZE, generated_color=HIGHLIGHT))

    def finish(self) -> Path | None:
        """Write the animated GIF of all frames; returns its path (None without frames)."""
        from PIL import Image

        if not self.frames:
            return None
        images = [Image.fromarray(np.round(f * 255).astype(np.uint8)) for f in self.frames]
        buffer = io.BytesIO()
        images[0].save(buffer, format="GIF", save_all=True, append_images=images[1:], duration=GIF_FRAME_MS, loop=0)
        path = self.folder / "progress.gif"
        atomic_write_bytes(path, buffer.getvalue())
        return path

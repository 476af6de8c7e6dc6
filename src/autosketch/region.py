"""Where the new strokes may go: a box in the SVG's user units or a mask image.

``Region.parse`` takes what a user gives (``"x0,y0,x1,y1"``, a 4-tuple, a mask file's
path, or a ``Region``); ``Region.pixels`` makes the (H, W) bool mask on the optimisation
canvas. A mask image spans the SVG's viewBox and is stretched to it; a pixel brighter than
``MASK_THRESHOLD`` (of white) is inside, as in inpainting masks.
"""

from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from autosketch.errors import InputError, show
from autosketch.limits import MAX_MASK_PIXELS
from autosketch.raster.canvas import CanvasTransform

# A mask pixel brighter than half of white is inside the region.
MASK_THRESHOLD = 0.5
MASK_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".gif", ".webp")


@dataclass(frozen=True)
class Region:
    """A box (x0, y0, x1, y1) in the SVG's user units, or a mask image file."""

    box: tuple[float, float, float, float] | None = None
    mask: Path | None = None

    def __post_init__(self) -> None:
        if (self.box is None) == (self.mask is None):
            raise InputError("a region is a box (x0,y0,x1,y1) or a mask image, exactly one of them")
        if self.mask is not None and not Path(self.mask).is_file():
            raise InputError(f"the region mask {self.mask} does not exist")
        if self.box is not None:
            x0, y0, x1, y1 = self.box
            if not all(math.isfinite(v) for v in self.box):
                raise InputError(f"the region {self.describe()} has a coordinate that is not a finite number")
            if x1 <= x0 or y1 <= y0:
                raise InputError(f"the region {self.describe()} is empty: it needs x1 > x0 and y1 > y0")

    @classmethod
    def parse(cls, value: Any) -> Region | None:
        """A region from "x0,y0,x1,y1", four numbers, a mask image's path, or a Region (None: none).

        Raises:
            InputError: anything else, or an empty box.
        """
        if value is None or isinstance(value, Region):
            return value
        if isinstance(value, (str, os.PathLike)) and Path(value).suffix.lower() in MASK_SUFFIXES:
            return cls(mask=Path(value))
        parts = value.split(",") if isinstance(value, str) else value
        try:
            numbers = tuple(float(p) for p in parts)
        except (TypeError, ValueError, OverflowError):  # OverflowError: an int past float's range (10**400)
            numbers = ()
        if len(numbers) != 4:
            raise InputError(f"a region is x0,y0,x1,y1 in the SVG's user units or a mask image, got {show(value)}")
        x0, y0, x1, y1 = numbers
        return cls(box=(x0, y0, x1, y1))

    def describe(self) -> str:
        if self.box is not None:
            return "box " + ",".join(f"{v:g}" for v in self.box)
        return f"mask {self.mask}"

    def as_dict(self) -> dict[str, Any]:
        """For the run report."""
        return {"box": list(self.box)} if self.box is not None else {"mask": str(self.mask)}

    def pixels(self, canvas: CanvasTransform) -> np.ndarray:
        """(canvas.height, canvas.width) bool: True inside the region.

        Raises:
            InputError: the mask cannot be read, or the region misses the canvas.
        """
        if self.box is not None:
            (x0, y0), (x1, y1) = canvas.to_pixels(np.array([self.box[:2], self.box[2:]]))
            ys = np.arange(canvas.height)[:, None] + 0.5
            xs = np.arange(canvas.width)[None, :] + 0.5
            inside = (xs >= x0) & (xs <= x1) & (ys >= y0) & (ys <= y1)
        else:
            inside = self._mask_pixels(canvas)
        if not inside.any():
            raise InputError(
                f"the region {self.describe()} lies outside the canvas (its viewBox); give one that overlaps it"
            )
        return inside

    def _mask_pixels(self, canvas: CanvasTransform) -> np.ndarray:
        """The mask image shrunk to the canvas; its size is read from its header and checked
        (``MAX_MASK_PIXELS``) before any pixel is decoded."""
        from PIL import Image, UnidentifiedImageError

        assert self.mask is not None
        too_big = InputError(
            f"the region mask {self.mask} has over {MAX_MASK_PIXELS:,} pixels (a decompression bomb?); "
            "a mask needs no more than the canvas's, scale it down"
        )
        try:
            with warnings.catch_warnings():
                # PIL's own bomb check at open (89 Mpx and up) is ours too, as an error, not a warning.
                warnings.simplefilter("error", Image.DecompressionBombWarning)
                image = Image.open(self.mask)  # reads the header only
        except (Image.DecompressionBombWarning, Image.DecompressionBombError):
            raise too_big from None
        except (OSError, UnidentifiedImageError, ValueError) as exc:
            raise InputError(f"cannot read the region mask {self.mask}: {exc}") from exc
        with image:
            width, height = image.size
            if width * height > MAX_MASK_PIXELS:
                raise too_big
            try:
                grey = image.convert("L").resize((canvas.width, canvas.height), Image.Resampling.BILINEAR)
            except (OSError, ValueError) as exc:
                raise InputError(f"cannot read the region mask {self.mask}: {exc}") from exc
        return np.asarray(grey, dtype=np.float32) / 255.0 > MASK_THRESHOLD
